"""Robustness variants of training shapes, with their ground truth.

Each variant is built by the robustness benchmark's builders
(``benchmarks.robustness``), which carry a vertex map from the source shape;
the variant's template map is ``t2v' = vertex_map[t2v]`` (-1 where the
template point's vertex was removed). A variant is a decimation to a random
2000–4500 vertices (other connectivity and resolution), then, each with its
own probability, Gaussian noise of σ drawn from 0.1% of √area up to a maximum
(0.5% by default), 5 holes, and a cut by a random plane keeping a random share of the vertices
(80–95% by default); last, the service's working copy (:func:`lscnn.working.working_copy`:
windings made consistent, small holes closed), which is what descriptors are
computed on. Everything depends only on the source's name, the copy index and
the seed, so a rerun hits the spectrum cache.
"""

from __future__ import annotations

import zlib
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings
from lscnn.training.data import CACHE_DIR, Item, derived_items
from lscnn.working import working_copy

__all__ = ["variant", "variant_items"]

P_HOLES = 0.3


def variant(
    item: Item,
    copy: int,
    seed: int,
    *,
    p_noise: float = 0.5,
    noise_max: float = 0.5,
    p_cut: float = 0.3,
    cut_min: float = 0.8,
) -> tuple[Shape, np.ndarray]:
    """One variant of ``item``: the shape and its vertex map ``(N,) int`` (-1 = removed).

    ``p_noise`` is the probability of vertex noise, ``noise_max`` its largest σ in
    percent of √area (σ is drawn uniformly from 0.1 to it); ``p_cut`` is the
    probability of a plane cut, which keeps a share of the vertices drawn uniformly
    from ``cut_min`` to 0.95.
    """
    from benchmarks.robustness import add_noise, cut_plane, decimate, punch_holes

    tag = zlib.crc32(f"{item.ref.collection}/{item.ref.name}".encode())
    rng = np.random.default_rng([seed, copy, tag, 7])
    v, f = item.shape.vertices, item.shape.faces
    if f is None:
        raise ValueError(f"expected a triangle mesh, got a point cloud ({item.ref.name})")
    built = decimate(v, f, rng, n_vertices=int(rng.integers(2000, 4500)))
    vmap = built.vertex_map
    steps = []
    if rng.random() < p_noise:  # σ drawn when the step runs, after the other draws
        steps.append(
            lambda b: add_noise(b.vertices, b.faces, rng, float(rng.uniform(0.1, noise_max)))
        )
    if rng.random() < P_HOLES:
        steps.append(lambda b: punch_holes(b.vertices, b.faces, rng, holes=5))
    if rng.random() < p_cut:
        steps.append(
            lambda b: cut_plane(b.vertices, b.faces, rng, float(rng.uniform(cut_min, 0.95)))
        )
    for step in steps:
        nxt = step(built)
        vmap = np.where(vmap >= 0, nxt.vertex_map[np.maximum(vmap, 0)], -1)
        built = nxt
    assert built.faces is not None
    # what the service computes on: windings repaired, holes closed (lscnn.working)
    work = working_copy(Shape(built.vertices, built.faces))
    return work.shape, np.where(vmap >= 0, work.to_work[np.maximum(vmap, 0)], -1)


def variant_items(
    items: Sequence[Item],
    copies: int,
    settings: SpectralSettings,
    *,
    seed: int = 0,
    cache_dir: Path = CACHE_DIR,
    workers: int = 1,
    progress: bool = True,
    p_noise: float = 0.5,
    noise_max: float = 0.5,
    p_cut: float = 0.3,
    cut_min: float = 0.8,
) -> list[Item]:
    """``copies`` variants of each item (:func:`variant`, with ``p_noise``,
    ``noise_max``, ``p_cut`` and ``cut_min``), spectra cached.

    A variant is named ``<name>~v<copy>``; its ``t2v`` is -1 at template
    points whose vertex was removed (:func:`lscnn.training.data.correspondence`
    callers must drop those).
    """
    return derived_items(
        items, copies,
        lambda it, c: variant(
            it, c, seed, p_noise=p_noise, noise_max=noise_max, p_cut=p_cut, cut_min=cut_min
        ),
        "v", settings,
        cache_dir=cache_dir, workers=workers, progress=progress, desc="variants",
    )  # fmt: skip
