"""Benchmark collections (FAUST, FAUST_r, SCAPE_r), splits, ground truth and
cached preprocessing.

Ground truth is expressed through *template points*: every shape has a map
``t2v : (T,)`` from the collection's template points to its own vertices, and
for two shapes X, Y the positive pairs are ``(X.t2v[t], Y.t2v[t])``.

* FAUST registrations share one mesh, so ``t2v`` is the identity over all 6890
  vertices.
* FAUST_r and SCAPE_r use their ``.vts`` files (5000 template points); the
  FAUST_r template is tied to the FAUST one by ``FAUST_r/corres/sampleID.vts``,
  so a FAUST shape paired with a FAUST_r shape uses ``t2v = sampleID``.

Preprocessing (operator, eigenbasis, geometry vectors) runs once per shape and
lands in a :class:`lscnn.spectrum.SpectrumCache` directory, keyed by the
content hash of the mesh and the spectral settings.

Two environment variables, read here only, set the defaults of the training and
evaluation tools (their ``--cache`` flags and ``data_dir`` arguments override them):

* ``LSCNN_DATA``: the folder holding ``FAUST/``, ``FAUST_r/`` and ``SCAPE_r/``
  (default ``../shared/data``, relative to the working directory: the repository root).
* ``LSCNN_TRAINING_CACHE``: the preprocessed spectra of those collections (default
  ``.cache/spectra`` in the working directory). This is not the service's
  ``LSCNN_CACHE_DIR``, which holds uploaded shapes.
"""

from __future__ import annotations

import logging
import os
import zlib
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, replace
from functools import cached_property, partial
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from lscnn.groundtruth import read_vts
from lscnn.io import load_shape
from lscnn.shape import Shape
from lscnn.spectrum import (
    SpectralSettings,
    SpectralShape,
    Spectrum,
    SpectrumCache,
    compute_validated,
)

log = logging.getLogger(__name__)

#: Training, evaluation and export run from a checkout: their default paths are relative
#: to the working directory (the repository root) and each has an option or a variable.
DATA_DIR = Path(os.environ.get("LSCNN_DATA") or "../shared/data")
CACHE_DIR = Path(os.environ.get("LSCNN_TRAINING_CACHE") or ".cache/spectra")
RESULTS_DIR = Path("benchmarks/results")

COLLECTIONS = ("faust", "faust_r", "scape_r")


@dataclass(frozen=True)
class ShapeRef:
    """One benchmark shape on disk."""

    collection: str
    name: str
    path: Path
    vts: Path | None = None
    sym_vts: Path | None = None

    @property
    def subject(self) -> int | None:
        """FAUST subject index (0-based) or None."""
        if self.collection in ("faust", "faust_r"):
            return int(self.name.split("~")[0][-3:]) // 10
        return None


def collection_refs(collection: str, data_dir: Path = DATA_DIR) -> list[ShapeRef]:
    """All shapes of a collection, sorted by name."""
    if collection == "faust":
        return [
            ShapeRef("faust", p.stem, p) for p in sorted((data_dir / "FAUST" / "off").glob("*.off"))
        ]
    folder = {"faust_r": "FAUST_r", "scape_r": "SCAPE_r"}[collection]
    refs = []
    for p in sorted((data_dir / folder / "off").glob("*.off")):
        corres = data_dir / folder / "corres"
        refs.append(
            ShapeRef(collection, p.stem, p, corres / f"{p.stem}.vts", corres / f"{p.stem}.sym.vts")
        )
    return refs


def split(collection: str, part: str, data_dir: Path = DATA_DIR) -> list[ShapeRef]:
    """The paper's splits (``data/README.md``).

    FAUST and FAUST_r: train 000–069 (subjects 1–7), val 070–079 (subject 8),
    test 080–099. SCAPE_r: train mesh000–mesh050, test the last 20 files
    (mesh052–mesh071); its validation split is the last 5 training shapes
    (mesh046–mesh050), which are then left out of ``train``.
    """
    refs = collection_refs(collection, data_dir)
    if collection in ("faust", "faust_r"):
        idx = {r.name: int(r.name[-3:]) for r in refs}
        rng = {"train": range(0, 70), "val": range(70, 80), "test": range(80, 100)}[part]
        return [r for r in refs if idx[r.name] in rng]
    test = refs[-20:]
    rest = [r for r in refs if r not in test]
    if part == "test":
        return test
    if part == "val":
        return rest[-5:]
    if part == "train":
        return rest[:-5]
    if part == "trainval":
        return rest
    raise ValueError(f"expected part in train/val/test, got {part!r}")


def sample_id(data_dir: Path = DATA_DIR) -> NDArray[np.int64]:
    """FAUST_r template point -> FAUST registration vertex."""
    return read_vts(data_dir / "FAUST_r" / "corres" / "sampleID.vts")


@dataclass
class Item:
    """A preprocessed shape: float32 spectrum, geometry vectors and ground truth."""

    ref: ShapeRef
    shape: Shape
    spectrum: Spectrum
    geovec: NDArray[np.float32]
    t2v: NDArray[np.int64]
    t2v_sym: NDArray[np.int64] | None = None

    @property
    def n_vertices(self) -> int:
        return self.shape.n_vertices

    @cached_property
    def scaled_vertices(self) -> NDArray[np.float64]:
        """Coordinates in the normalised (unit area) units of the spectrum."""
        return self.shape.vertices * self.spectrum.scale


def _spectrum_one(args: tuple[Shape, SpectralSettings, str, str]) -> None:
    """Compute one shape's spectrum into the cache at ``cache_dir`` (a pool job)."""
    shape, settings, cache_dir, method = args
    compute = partial(compute_validated, method=method)
    _ = SpectralShape(shape, settings, SpectrumCache(2, cache_dir), compute).spectrum


def preprocess(
    refs: Sequence[ShapeRef],
    settings: SpectralSettings,
    cache_dir: Path = CACHE_DIR,
    workers: int = 1,
    progress: bool = True,
    eigensolver: str = "auto",
) -> None:
    """Fill the spectrum cache for every shape (skipping those already cached).

    ``eigensolver`` = "arpack" fills a reference cache (the key does not
    depend on the solver, so give it its own ``cache_dir``)."""
    cache = SpectrumCache(4, cache_dir)
    shapes = (load_shape(ref.path) for ref in refs)
    jobs = [
        (shape, settings, str(cache_dir), eigensolver)
        for shape in shapes
        if SpectralShape(shape, settings).key not in cache
    ]
    log.info("%d of %d shapes need preprocessing", len(jobs), len(refs))
    _run_jobs(_spectrum_one, jobs, "preprocess", workers, progress)


def _run_jobs(
    fn: Callable[[Any], object], jobs: Sequence[Any], desc: str, workers: int, progress: bool
) -> None:
    """``fn`` over ``jobs`` in this process or a pool, with a progress bar."""
    from tqdm import tqdm

    bar = tqdm(total=len(jobs), desc=desc, unit="shape", disable=not progress)
    if workers <= 1:
        for job in jobs:
            fn(job)
            bar.update()
    else:
        with ProcessPoolExecutor(workers) as pool:
            for _ in pool.map(fn, jobs):
                bar.update()
    bar.close()


def load_items(
    refs: Iterable[ShapeRef],
    settings: SpectralSettings,
    cache_dir: Path = CACHE_DIR,
    data_dir: Path = DATA_DIR,
) -> list[Item]:
    """Load preprocessed shapes (computing what the cache lacks)."""
    cache = SpectrumCache(1, cache_dir)
    sid = sid_sym = None
    items = []
    for ref in refs:
        sshape = SpectralShape(load_shape(ref.path), settings, cache)
        if ref.collection == "faust":
            if sid is None:
                sid, sid_sym = sample_id(data_dir), faust_template_mirror(data_dir)
            t2v: NDArray[np.int64] = sid
            t2v_sym: NDArray[np.int64] | None = sid_sym
        else:
            assert ref.vts is not None
            t2v = read_vts(ref.vts)
            t2v_sym = read_vts(ref.sym_vts) if ref.sym_vts and ref.sym_vts.exists() else None
        items.append(
            Item(
                ref=ref,
                shape=sshape.shape,
                spectrum=sshape.spectrum,
                geovec=sshape.geometry_vectors,
                t2v=t2v,
                t2v_sym=t2v_sym,
            )
        )
    return items


def model_inputs(item: Item, orientation_scales: int, orientation_smooth: int) -> Item:
    """The item with ``geovec`` widened to a model's input: the M geometry
    vectors, then (``orientation_scales`` >= 2) the orientation channels of
    :func:`lscnn.orientation.orientation_features`. ``orientation_scales`` = 0
    returns the item itself."""
    if orientation_scales == 0:
        return item
    from lscnn.orientation import orientation_features

    s = item.spectrum
    o = orientation_features(
        item.shape.vertices,
        item.shape.faces,
        s.evals,
        s.evecs,
        s.mass,
        scales=orientation_scales,
        smooth=orientation_smooth,
    )
    geovec = np.concatenate([item.geovec, o.astype(np.float32)], axis=1)
    return replace(item, geovec=geovec)


def stretch_vertices(
    vertices: NDArray[np.float64], amount: float, rng: np.random.Generator
) -> NDArray[np.float64]:
    """Stretch a shape along three random orthogonal axes (a non-isometric
    deformation, for augmentation).

    Parameters
    ----------
    vertices : (N, 3) float
    amount : float
        The factor along each axis is ``(1 + amount) ** u`` with ``u``
        uniform in [-1, 1], so ``amount = 0.15`` stretches or squeezes each
        axis by up to 15%.
    rng : numpy Generator

    Returns
    -------
    (N, 3) float64, about the centroid, which stays put.
    """
    if not amount > 0:
        raise ValueError(f"expected a stretch amount > 0, got {amount}")
    q, r = np.linalg.qr(rng.standard_normal((3, 3)))
    axes = q * np.sign(np.diag(r))
    factors = (1.0 + amount) ** rng.uniform(-1.0, 1.0, 3)
    c = vertices.mean(axis=0)
    return np.asarray((vertices - c) @ axes @ np.diag(factors) @ axes.T + c, dtype=np.float64)


def _stretched_shape(item: Item, copy: int, amount: float, seed: int) -> Shape:
    tag = zlib.crc32(f"{item.ref.collection}/{item.ref.name}".encode())
    rng = np.random.default_rng([seed, copy, tag])
    return Shape(stretch_vertices(item.shape.vertices, amount, rng), item.shape.faces)


def stretched_items(
    items: Sequence[Item],
    copies: int,
    amount: float,
    settings: SpectralSettings,
    *,
    seed: int = 0,
    cache_dir: Path = CACHE_DIR,
    workers: int = 1,
    progress: bool = True,
) -> list[Item]:
    """``copies`` stretched copies of each shape (:func:`stretch_vertices`),
    with the source's ground truth, their spectra cached like the benchmark's.

    A copy is named ``<name>~s<copy>``; its deformation depends only on the
    source's name, the copy index and ``seed``, so a rerun hits the cache.
    """
    return derived_items(
        items, copies, lambda it, c: (_stretched_shape(it, c, amount, seed), None), "s",
        settings, cache_dir=cache_dir, workers=workers, progress=progress, desc="stretch",
    )  # fmt: skip


def derived_items(
    items: Sequence[Item],
    copies: int,
    make: Callable[[Item, int], tuple[Shape, NDArray[np.int64] | None]],
    tag: str,
    settings: SpectralSettings,
    *,
    cache_dir: Path = CACHE_DIR,
    workers: int = 1,
    progress: bool = True,
    desc: str = "derive",
) -> list[Item]:
    """``copies`` shapes made from each item, their spectra computed once into the cache.

    ``make(item, copy)`` returns the new shape and its vertex map from the source
    (``(N,) int``, -1 where removed), or None when the vertices are the source's own:
    the copy keeps the source's ground truth (``t2v`` and ``t2v_sym``), mapped
    through the vertex map where there is one (``t2v_sym`` is then dropped). A copy
    is named ``<name>~<tag><copy>``.
    """
    if copies < 1:
        raise ValueError(f"expected copies >= 1, got {copies}")
    cache = SpectrumCache(4, cache_dir)
    built = []
    for it in items:
        for c in range(copies):
            shape, vmap = make(it, c)
            built.append((it, c, SpectralShape(shape, settings, cache), vmap))
    todo = [
        (sh.shape, settings, str(cache_dir), "auto") for _, _, sh, _ in built if sh.key not in cache
    ]
    _run_jobs(_spectrum_one, todo, desc, workers, progress)
    return [
        Item(
            ref=replace(src.ref, name=f"{src.ref.name}~{tag}{c}"),
            shape=sh.shape,
            spectrum=sh.spectrum,
            geovec=sh.geometry_vectors,
            t2v=src.t2v if vmap is None else vmap[src.t2v],
            t2v_sym=src.t2v_sym if vmap is None else None,
        )
        for src, c, sh, vmap in built
    ]


def correspondence(a: Item, b: Item) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Positive pairs ``(vertices of a, vertices of b)`` between two shapes.

    Two FAUST registrations: the identity over all vertices. Otherwise the
    template points both shapes share.
    """
    if a.ref.collection == "faust" and b.ref.collection == "faust":
        idx = np.arange(a.n_vertices)
        return idx, idx
    if a.t2v.shape != b.t2v.shape:
        raise ValueError(
            f"template sizes differ: {a.ref.name} {a.t2v.shape} vs {b.ref.name} {b.t2v.shape}"
        )
    return a.t2v, b.t2v


def main() -> None:
    import argparse

    parser = argparse.ArgumentParser(description="Preprocess benchmark shapes into the cache")
    parser.add_argument("--collections", nargs="+", default=list(COLLECTIONS))
    parser.add_argument("--k", type=int, default=300)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--cache", type=Path, default=CACHE_DIR)
    parser.add_argument(
        "--split", default=None, choices=["train", "val", "test"], help="default: all shapes"
    )
    parser.add_argument(
        "--eigensolver",
        default="auto",
        choices=["auto", "arpack"],
        help="arpack: a reference cache for the eigensolver check (use its own --cache)",
    )
    args = parser.parse_args()
    logging.basicConfig(level=logging.INFO)
    refs = [
        r
        for c in args.collections
        for r in (collection_refs(c) if args.split is None else split(c, args.split))
    ]
    preprocess(
        refs,
        SpectralSettings(k=args.k),
        args.cache,
        workers=args.workers,
        eigensolver=args.eigensolver,
    )


def faust_template_mirror(data_dir: Path = DATA_DIR) -> NDArray[np.int64]:
    """Mirrored ground truth on the FAUST registrations, per template point.

    FAUST registrations share their vertex semantics, so the mirror map is
    pose-independent. It is read off pose 000: the FAUST_r twin's
    ``.sym.vts`` gives the mirrored template point's position there; a
    similarity transform (Procrustes on the ``sampleID`` / ``.vts`` pairs)
    carries it into the registration, where the nearest vertex is the
    mirrored match. Returns ``(T,)`` FAUST vertex indices.
    """
    from scipy.spatial import cKDTree

    sid = sample_id(data_dir)
    reg = load_shape(data_dir / "FAUST" / "off" / "tr_reg_000.off").vertices
    rem = load_shape(data_dir / "FAUST_r" / "off" / "tr_reg_000.off").vertices
    vts = read_vts(data_dir / "FAUST_r" / "corres" / "tr_reg_000.vts")
    sym = read_vts(data_dir / "FAUST_r" / "corres" / "tr_reg_000.sym.vts")
    x, y = rem[vts], reg[sid]
    mx, my = x.mean(axis=0), y.mean(axis=0)
    u, s, vt = np.linalg.svd((x - mx).T @ (y - my))
    rot = u @ vt
    scale = s.sum() / np.sum((x - mx) ** 2)
    mapped = (rem[sym] - mx) @ rot * scale + my
    return cKDTree(reg).query(mapped)[1].astype(np.int64)


if __name__ == "__main__":
    main()
