"""Robustness of ``POST /correspond`` over real HTTP: FAUST_r and SCAPE_r test pairs
under mesh and point-cloud perturbations, with the ground truth carried through.

Pairs: the 190 pairs (i < j) of the 20 test shapes of each set (FAUST_r 080-099,
SCAPE_r mesh052-mesh071), a subset of ``--pairs`` of them drawn with
``numpy.random.default_rng(0)`` (the same indices for both sets); source = shape i,
target = shape j. Ground truth at 1000 template points (``.vts``; the same
``default_rng(0)`` draw as ``correspond_faust_r.py``): source vertex ``t2v_i[k]`` ↔
target vertex ``t2v_j[k]``, carried into each variant by the vertex map its builder
keeps (original vertex -> new vertex, -1 if removed).

Variants (each seeded by set, variant, shape and side, so shape j's target variant
is the same in every pair): see :data:`SPECS`. Errors: heat-method geodesic distance
(potpourri3d) from the predicted to the ground-truth target vertex over
sqrt(area of that mesh), on the variant's own target mesh when it is one
connected mesh, else on the clean target mesh (point clouds, ``fragments``) with
the predicted point or vertex taken back to the clean vertex it came from.

Methods: one ``lscnn serve`` for the whole run; for every variant and pair
``method=fmap`` and ``method=nn`` with the server's default model (no ``model``
field: ``default``), ``hks``, ``wks`` and ``lscnn2_oriented`` (meshes only), plus pyFM
in this process (``correspond_speed.py``'s parameters) on the mesh variants of the
first ``--pyfm-pairs`` pairs (0: none).

Resumable: every finished (set, variant, method, pair) lands in ``<out>.jsonl``; a
rerun skips those already there (but retries transport errors and 503s) and
aggregates the file into ``<out>`` (JSON) and ``<out>.png`` (the plot). The key
is (set, variant, method, pair, points, builder version), not the server's code:
after changing the server, rerun with ``--fresh``, or with ``--redo LABEL ...`` to
measure only those methods again (their new rows supersede the old ones, which the
end of the run drops from the file; the other labels' rows stay).

    python -m benchmarks.robustness [--sets faust_r scape_r] [--pairs 40]
        [--variants clean decimate_2k ...] [--methods default hks wks lscnn2_oriented]
        [--pyfm-pairs 10] [--points 1000] [--out benchmarks/results/robustness.json]
        [--fresh] [--redo default/fmap ...] [--plot-only] [--also lscnn2/fmap pyfm ...]
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import statistics
import sys
import time
import zlib
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = ROOT / "benchmarks/results/robustness.json"
SETS = ("faust_r", "scape_r")
MODELS = ("default", "hks", "wks", "lscnn2_oriented", "lscnn2", "lscnn2_fmap")
METHODS = ("fmap", "nn")
SEED = 0
BUILD_VERSION = 1  # part of the resume key: bump when a builder changes
ACC_RADIUS = 0.05
RETRY_STATUSES = (0, 503)  # transient: retried on a rerun

Vertices = NDArray[np.float64]
Faces = NDArray[np.int64]


class Built(NamedTuple):
    """A variant of a shape.

    Attributes
    ----------
    vertices : (N', 3) float64
    faces : (F', 3) int64 or None (a point cloud)
    vertex_map : (N,) int64
        For each original vertex the new vertex it became, -1 if removed.
    origin : (N',) int64
        For each new vertex the original vertex it came from (a copy's source, the
        nearest original vertex for new positions); used where errors are measured
        on the clean mesh.
    """

    vertices: Vertices
    faces: Faces | None
    vertex_map: NDArray[np.int64]
    origin: NDArray[np.int64]


Builder = Callable[[Vertices, Faces, np.random.Generator], Built]


# -- mesh helpers -----------------------------------------------------------------
def mesh_area(vertices: Vertices, faces: Faces) -> float:
    """Total triangle area."""
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    return float(0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum())


def n_components(faces: Faces, n_vertices: int) -> int:
    """Connected components of the vertices that faces reference."""
    from lscnn.limits import count_components

    return count_components(n_vertices, faces)


def _identity(n: int) -> NDArray[np.int64]:
    return np.arange(n, dtype=np.int64)


def _nearest(points: Vertices, queries: Vertices) -> NDArray[np.int64]:
    from scipy.spatial import cKDTree

    return np.asarray(cKDTree(points).query(queries)[1], dtype=np.int64)


def _submesh(vertices: Vertices, faces: Faces, keep_face: NDArray[np.bool_]) -> Built:
    """The faces kept, unreferenced vertices dropped (original order kept)."""
    kept = faces[keep_face]
    used = np.zeros(len(vertices), dtype=bool)
    used[kept.ravel()] = True
    vmap = np.full(len(vertices), -1, dtype=np.int64)
    vmap[used] = np.arange(int(used.sum()))
    return Built(vertices[used], vmap[kept], vmap, np.flatnonzero(used).astype(np.int64))


def _face_patches(faces: Faces, seeds: Iterable[int], size: int) -> list[NDArray[np.int64]]:
    """For each seed face, ``size`` faces grown breadth-first over shared edges."""
    import trimesh
    from scipy.sparse import coo_matrix

    adj = trimesh.graph.face_adjacency(faces=faces)
    n = len(faces)
    g = coo_matrix(
        (np.ones(2 * len(adj)), (np.r_[adj[:, 0], adj[:, 1]], np.r_[adj[:, 1], adj[:, 0]])),
        shape=(n, n),
    ).tocsr()
    out = []
    for seed in seeds:
        seen, queue = {int(seed)}, collections.deque([int(seed)])
        order: list[int] = []
        while queue and len(order) < size:
            f = queue.popleft()
            order.append(f)
            for nb in g.indices[g.indptr[f] : g.indptr[f + 1]]:
                if int(nb) not in seen:
                    seen.add(int(nb))
                    queue.append(int(nb))
        out.append(np.asarray(order, dtype=np.int64))
    return out


def _graph_distances(vertices: Vertices, faces: Faces, sources: Sequence[int]) -> NDArray[Any]:
    """Shortest edge-path lengths from each source to every vertex, (S, N)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    w = np.linalg.norm(vertices[e[:, 0]] - vertices[e[:, 1]], axis=1)
    n = len(vertices)
    g = coo_matrix((w, (e[:, 0], e[:, 1])), shape=(n, n)).tocsr()
    return np.atleast_2d(dijkstra(g, directed=False, indices=list(sources)))


# -- variant builders: (vertices, faces, rng, ...) -> Built --------------------------
def clean(vertices: Vertices, faces: Faces, rng: np.random.Generator) -> Built:
    """The shape itself."""
    n = len(vertices)
    return Built(vertices, faces, _identity(n), _identity(n))


def decimate(
    vertices: Vertices, faces: Faces, rng: np.random.Generator, n_vertices: int = 2000
) -> Built:
    """Quadric decimation (fast_simplification) to about ``n_vertices``; the map
    replays the collapses (vertex i1 collapsed into i0 -> i0's new vertex).

    fast_simplification leaves a few repeated triangles (1-5 on most FAUST_r and
    SCAPE_r shapes at 2000 vertices), which the server rejects (422
    ``degenerate_shape``); only the first copy of each, and no triangle with a
    repeated vertex, is kept (unreferenced vertices dropped, -1 in the map).
    """
    import fast_simplification as fs

    _, _, collapses = fs.simplify(
        vertices, faces.astype(np.int32), target_count=2 * n_vertices, return_collapses=True
    )
    pts, tris, mapping = fs.replay_simplification(vertices, faces.astype(np.int32), collapses)
    tris = np.asarray(tris, dtype=np.int64)
    keep = np.zeros(len(tris), dtype=bool)
    keep[np.unique(np.sort(tris, axis=1), axis=0, return_index=True)[1]] = True
    keep &= (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 0] != tris[:, 2])
    sub = _submesh(np.asarray(pts, dtype=np.float64), tris, keep)
    vmap = sub.vertex_map[np.asarray(mapping, dtype=np.int64)]
    return Built(sub.vertices, sub.faces, vmap, _nearest(vertices, sub.vertices))


def subdivide(vertices: Vertices, faces: Faces, rng: np.random.Generator) -> Built:
    """One midpoint subdivision (trimesh keeps the original vertices first)."""
    import trimesh

    new_v, new_f = trimesh.remesh.subdivide(vertices, faces)
    new_v = np.asarray(new_v, dtype=np.float64)
    return Built(
        new_v,
        np.asarray(new_f, dtype=np.int64),
        _identity(len(vertices)),
        np.r_[_identity(len(vertices)), _nearest(vertices, new_v[len(vertices) :])],
    )


def remesh_isotropic(
    vertices: Vertices, faces: Faces, rng: np.random.Generator, n_vertices: int = 5000
) -> Built:
    """pymeshlab isotropic explicit remeshing, edge length for about ``n_vertices``
    vertices (deterministic; ``rng`` unused). The map is the nearest new vertex."""
    import pymeshlab

    length = float(np.sqrt(2.0 * mesh_area(vertices, faces) / (np.sqrt(3.0) * n_vertices)))
    value = getattr(pymeshlab, "PureValue", None) or pymeshlab.AbsoluteValue
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(vertices, faces.astype(np.int32)))
    ms.meshing_isotropic_explicit_remeshing(iterations=10, targetlen=value(1.04 * length))
    m = ms.current_mesh()
    new_v = np.asarray(m.vertex_matrix(), dtype=np.float64)
    new_f = np.asarray(m.face_matrix(), dtype=np.int64)
    return Built(new_v, new_f, _nearest(new_v, vertices), _nearest(vertices, new_v))


def add_noise(
    vertices: Vertices, faces: Faces, rng: np.random.Generator, percent: float = 0.25
) -> Built:
    """Gaussian noise on every coordinate, σ = ``percent``% of sqrt(area)."""
    sigma = percent / 100.0 * np.sqrt(mesh_area(vertices, faces))
    n = len(vertices)
    new_v = vertices + rng.normal(0.0, sigma, vertices.shape)
    return Built(new_v, faces, _identity(n), _identity(n))


def cut_plane(
    vertices: Vertices, faces: Faces, rng: np.random.Generator, keep: float = 0.75
) -> Built:
    """Cut by a plane with a random normal, offset so that a share ``keep`` of the
    vertices lies on the kept side; faces with all vertices kept remain."""
    normal = rng.normal(size=3)
    normal /= np.linalg.norm(normal)
    height = vertices @ normal
    side = np.asarray(height >= np.quantile(height, 1.0 - keep), dtype=bool)
    return _submesh(vertices, faces, np.asarray(side[faces].all(axis=1), dtype=bool))


def punch_holes(
    vertices: Vertices,
    faces: Faces,
    rng: np.random.Generator,
    holes: int = 10,
    share: float = 0.005,
) -> Built:
    """``holes`` holes, each ``share`` of the faces grown breadth-first from a random
    face (they may overlap); unreferenced vertices dropped."""
    seeds = rng.choice(len(faces), size=holes, replace=False)
    size = max(1, round(share * len(faces)))
    drop = np.zeros(len(faces), dtype=bool)
    for patch in _face_patches(faces, seeds, size):
        drop[patch] = True
    return _submesh(vertices, faces, ~drop)


def add_fragments(
    vertices: Vertices,
    faces: Faces,
    rng: np.random.Generator,
    n_fragments: int = 20,
    fragment_faces: int = 4,
    radius: float = 0.1,
    band: float = 0.015,
) -> Built:
    """One extremity detached plus ``n_fragments`` floating fragments.

    The extremity: one of the 5 farthest-point samples (edge-path distance, from the
    vertex farthest from the centroid; on a human: hands, feet, head), drawn at
    random; the faces of a band of edge-path distance [radius, radius + band] x height
    from it (and any face straddling ``radius``) are deleted, so the ball around it is
    its own component. The fragments: ``fragment_faces`` faces copied from the
    remaining surface around random faces, moved 2-5% of sqrt(area) along their
    normal (plus 0.5% isotropic), appended after the remaining original vertices.
    """
    before = n_components(faces, len(vertices))
    height = float(np.ptp(vertices, axis=0).max())
    start = int(np.argmax(np.linalg.norm(vertices - vertices.mean(axis=0), axis=1)))
    tips, dist = [start], _graph_distances(vertices, faces, [start])[0]
    for _ in range(4):
        nxt = int(np.argmax(np.where(np.isfinite(dist), dist, -1.0)))
        tips.append(nxt)
        dist = np.minimum(dist, _graph_distances(vertices, faces, [nxt])[0])
    cut = None
    for t in rng.permutation(tips):
        d = _graph_distances(vertices, faces, [int(t)])[0][faces]
        r0, r1 = radius * height, (radius + band) * height
        drop = ((d >= r0) & (d < r1)).any(axis=1) | ((d.min(axis=1) < r0) & (d.max(axis=1) >= r0))
        sub = _submesh(vertices, faces, ~drop)
        assert sub.faces is not None
        if n_components(sub.faces, len(sub.vertices)) > before:
            cut = sub
            break
    if cut is None or cut.faces is None:
        raise RuntimeError("no extremity could be detached")
    sub_f = cut.faces
    scale = np.sqrt(mesh_area(vertices, faces))
    seeds = rng.choice(len(sub_f), size=n_fragments, replace=False)
    new_v, new_f, origin = [cut.vertices], [sub_f], [cut.origin]
    n = len(cut.vertices)
    for seed, patch in zip(seeds, _face_patches(sub_f, seeds, fragment_faces), strict=True):
        a, b, c = (cut.vertices[sub_f[seed, k]] for k in range(3))
        normal = np.cross(b - a, c - a)
        normal /= np.linalg.norm(normal)
        offset = normal * rng.uniform(0.02, 0.05) * scale + rng.normal(0.0, 0.005 * scale, 3)
        pv, local = np.unique(sub_f[patch], return_inverse=True)
        new_v.append(cut.vertices[pv] + offset)
        new_f.append(n + local.reshape(-1, 3))
        origin.append(cut.origin[pv])
        n += len(pv)
    out = Built(
        np.concatenate(new_v), np.concatenate(new_f), cut.vertex_map, np.concatenate(origin)
    )
    assert out.faces is not None
    after = n_components(out.faces, len(out.vertices))
    assert after >= before + 1 + n_fragments, (before, after)
    return out


def flip_faces(
    vertices: Vertices, faces: Faces, rng: np.random.Generator, share: float = 0.3
) -> Built:
    """A random ``share`` of the faces with reversed winding."""
    idx = rng.choice(len(faces), size=round(share * len(faces)), replace=False)
    new_f = faces.copy()
    new_f[idx] = new_f[idx][:, ::-1]
    n = len(vertices)
    return Built(vertices, new_f, _identity(n), _identity(n))


def point_cloud(vertices: Vertices, faces: Faces, rng: np.random.Generator) -> Built:
    """The vertices alone."""
    n = len(vertices)
    return Built(vertices, None, _identity(n), _identity(n))


def subsample_points(
    vertices: Vertices, faces: Faces, rng: np.random.Generator, keep: float = 0.5
) -> Built:
    """A point cloud of a random ``keep`` share of the vertices (in their order); a
    vertex not kept maps to the nearest kept point (so the map has no -1)."""
    kept = np.sort(rng.choice(len(vertices), size=round(keep * len(vertices)), replace=False))
    new_v = vertices[kept]
    return Built(new_v, None, _nearest(new_v, vertices), kept.astype(np.int64))


def compose(*steps: Builder) -> Builder:
    """The builders applied in turn, each to the mesh the one before built, with one
    random generator; the vertex maps and origins composed, so the ground truth is
    carried through every step (a vertex removed by any step is -1)."""

    def built(vertices: Vertices, faces: Faces, rng: np.random.Generator) -> Built:
        v, f = vertices, faces
        vmap, origin = _identity(len(v)), _identity(len(v))
        for step in steps:
            b = step(v, f, rng)
            if b.faces is None:
                raise ValueError("compose expects mesh builders, got a point cloud step")
            vmap = np.where(vmap >= 0, b.vertex_map[np.maximum(vmap, 0)], -1)
            origin = origin[b.origin]
            v, f = b.vertices, b.faces
        return Built(v, f, vmap, origin)

    return built


@dataclass(frozen=True)
class VariantSpec:
    """Builders for the source and the target side (None: the clean shape)."""

    source: Builder | None
    target: Builder | None
    text: str
    meshes: bool = True  # both shapes sent as meshes


SPECS: dict[str, VariantSpec] = {
    "clean": VariantSpec(None, None, "both shapes as loaded"),
    "decimate_2k": VariantSpec(
        None,
        partial(decimate, n_vertices=2000),
        "target: fast_simplification quadric decimation to ~2000 vertices; GT by "
        "replaying its collapses (replay_simplification's original -> new map); its "
        "few repeated triangles (which the server rejects) reduced to one copy",
    ),
    "subdivide_20k": VariantSpec(
        None,
        subdivide,
        "target: one midpoint subdivision (trimesh.remesh.subdivide, ~20K vertices, "
        "original vertices first, so GT unchanged)",
    ),
    "remesh_iso": VariantSpec(
        None,
        partial(remesh_isotropic, n_vertices=5000),
        "target: pymeshlab isotropic explicit remeshing (10 iterations, edge length "
        "for ~5000 vertices); GT = the new vertex nearest to the GT vertex's position",
    ),
    "noise_0.25": VariantSpec(
        partial(add_noise, percent=0.25),
        partial(add_noise, percent=0.25),
        "both: Gaussian vertex noise, sigma = 0.25% of sqrt(area) per coordinate, "
        "independent seeds",
    ),
    "noise_0.5": VariantSpec(
        partial(add_noise, percent=0.5),
        partial(add_noise, percent=0.5),
        "both: Gaussian vertex noise, sigma = 0.5% of sqrt(area) per coordinate, independent seeds",
    ),
    "partial_75": VariantSpec(
        partial(cut_plane, keep=0.75),
        None,
        "source: cut by a plane with a random normal keeping 75% of the vertices on "
        "one side, faces with all vertices kept, unreferenced vertices dropped; "
        "template points whose source vertex went are not evaluated",
    ),
    "partial_target_75": VariantSpec(
        None,
        partial(cut_plane, keep=0.75),
        "target: cut by a plane as partial_75 cuts the source; template points whose GT "
        "vertex went are not evaluated",
    ),
    "partial_50": VariantSpec(
        partial(cut_plane, keep=0.5),
        None,
        "source: cut by a plane as partial_75, keeping 50% of the vertices (a scan of "
        "one side); template points whose source vertex went are not evaluated",
    ),
    "holes_10": VariantSpec(
        punch_holes,
        punch_holes,
        "both: 10 holes of 0.5% of the faces each (breadth-first face patches around "
        "random faces, may overlap), unreferenced vertices dropped; template points "
        "whose GT vertex went on either side are not evaluated",
    ),
    "fragments": VariantSpec(
        None,
        add_fragments,
        "target: one extremity (random among 5 farthest-point samples: hands, feet, "
        "head) detached by deleting a band of faces at edge-path distance "
        "[0.1, 0.115] x height from it, plus 20 floating 4-face fragments copied from "
        "the surface and moved 2-5% of sqrt(area) off it, appended after the "
        "original vertices; a prediction on a fragment counts as the vertex it was "
        "copied from (their share is reported)",
    ),
    "flip_30": VariantSpec(None, flip_faces, "target: 30% of the faces with reversed winding"),
    "scan": VariantSpec(
        compose(partial(remesh_isotropic, n_vertices=6000), add_noise, punch_holes, flip_faces),
        compose(
            partial(remesh_isotropic, n_vertices=12000),
            add_noise,
            punch_holes,
            add_fragments,
            flip_faces,
        ),
        "both as a scanner would give them, each step as in its own variant: source "
        "remeshed isotropically to ~6000 vertices, target to ~12000, then on both noise "
        "0.25% of sqrt(area), 10 holes and 30% of the faces flipped, and on the target "
        "also one extremity detached and 20 floating fragments (before the flips); GT "
        "composed through the steps (nearest new vertex for the remeshing)",
    ),
    "pc_both": VariantSpec(
        point_cloud, point_cloud, "both: bare point clouds (PLY, no faces)", meshes=False
    ),
    "mesh_to_pc": VariantSpec(
        None, point_cloud, "source a mesh, target a bare point cloud", meshes=False
    ),
    "pc_half": VariantSpec(
        point_cloud,
        partial(subsample_points, keep=0.5),
        "both point clouds, target a random 50% of its points; a GT target vertex not "
        "kept is replaced by the nearest kept point",
        meshes=False,
    ),
}
VARIANTS = tuple(SPECS)


# -- data, pairs, geodesics ------------------------------------------------------------
@dataclass
class Clean:
    """One test shape as loaded, with its template map."""

    name: str
    path: Path
    vertices: Vertices
    faces: Faces
    t2v: NDArray[np.int64]


def load_set(name: str, split_name: str = "test") -> list[Clean]:
    """The test (or validation) shapes of a set, read with ``trimesh.load(process=False)``
    (the data README's reader; no spectra are needed here)."""
    import trimesh

    from lscnn.groundtruth import read_vts
    from lscnn.training.data import split

    out = []
    for ref in split(name, split_name):
        m = trimesh.load(ref.path, process=False)
        assert isinstance(m, trimesh.Trimesh) and ref.vts is not None
        out.append(
            Clean(
                ref.name,
                ref.path,
                np.asarray(m.vertices, np.float64),
                np.asarray(m.faces, np.int64),
                read_vts(ref.vts),
            )
        )
    return out


#: One pose of each of seven FAUST_r training subjects. The FAUST_r validation shapes
#: (070-079) are all of one subject, so ``--split val`` never pairs two bodies; ``--split
#: val_cross`` pairs them with these (the models were trained on these shapes, so their
#: errors are optimistic, but a pair of two builds is still one).
OTHER_SUBJECTS = tuple(10 * s for s in range(7))


def cross_subject_set() -> tuple[list[Clean], list[tuple[int, int]]]:
    """The FAUST_r validation shapes followed by :data:`OTHER_SUBJECTS`, and 14 pairs of two
    subjects (indices into that list): validation shape ``i`` onto subject ``i``, and
    subject ``i`` onto validation shape ``(i + 3) % 10``, for ``i`` in 0..6."""
    val = load_set("faust_r", "val")
    train = load_set("faust_r", "train")
    shapes = val + [train[i] for i in OTHER_SUBJECTS]
    n, m = len(val), len(OTHER_SUBJECTS)
    pairs = [(i, n + i) for i in range(m)] + [(n + i, (i + 3) % n) for i in range(m)]
    return shapes, pairs


def all_pairs(n: int = 20) -> list[tuple[int, int]]:
    return [(i, j) for i in range(n) for j in range(i + 1, n)]


def chosen_pairs(n_pairs: int, n: int = 20) -> list[tuple[int, int]]:
    """``n_pairs`` of the i < j pairs, drawn with ``default_rng(SEED)``, sorted."""
    pairs = all_pairs(n)
    if n_pairs >= len(pairs):
        return pairs
    idx = np.sort(np.random.default_rng(SEED).choice(len(pairs), size=n_pairs, replace=False))
    return [pairs[k] for k in idx]


def template_points(n_template: int, n_points: int) -> NDArray[np.int64]:
    rng = np.random.default_rng(SEED)
    return np.sort(rng.choice(n_template, size=n_points, replace=False)).astype(np.int64)


def variant_rng(set_name: str, variant: str, shape: str, side: str) -> np.random.Generator:
    tag = zlib.crc32(f"{set_name}/{variant}/{shape}/{side}".encode())
    return np.random.default_rng([SEED, tag])


def build(builder: Builder | None, shape: Clean, set_name: str, variant: str, side: str) -> Built:
    if builder is None:
        return clean(shape.vertices, shape.faces, np.random.default_rng(SEED))
    return builder(shape.vertices, shape.faces, variant_rng(set_name, variant, shape.name, side))


def geodesic_rows(vertices: Vertices, faces: Faces, sources: NDArray[np.int64]) -> NDArray[Any]:
    """Heat-method distances from each source to every vertex over sqrt(area).

    Returns
    -------
    (S, N) float32
    """
    import potpourri3d as pp3d

    v = vertices / np.sqrt(mesh_area(vertices, faces))
    solver = pp3d.MeshHeatMethodDistanceSolver(v, faces)
    uniq, inverse = np.unique(sources, return_inverse=True)
    rows = np.stack([solver.compute_distance(int(s)) for s in uniq]).astype(np.float32)
    return rows[inverse]


_GEO_CACHE: collections.OrderedDict[tuple[str, ...], NDArray[Any]] = collections.OrderedDict()
_GEO_CACHE_SIZE = 4


@dataclass
class Case:
    """One (set, variant, pair): what is sent and how it is scored."""

    source: Built
    target: Built
    src_idx: NDArray[np.int64]  # source vertex of each evaluated template point
    gt: NDArray[np.int64]  # GT vertex on the geodesic mesh, per evaluated point
    to_geo: NDArray[np.int64]  # target variant vertex -> geodesic mesh vertex
    geo_mesh: tuple[Vertices, Faces]
    geodesics: str  # "variant" or "clean"
    n_dropped: int
    n_fragment_vertices: int
    geo_key: tuple[str, ...]  # the target variant: its rows are shared by every pair
    gt_target: NDArray[np.int64]  # GT vertex per point kept on the target side
    rows_of_eval: NDArray[np.int64]  # evaluated point -> row of gt_target

    def rows(self) -> NDArray[Any]:
        """(evaluated points, geodesic mesh vertices) distances from the GT vertices."""
        rows = _GEO_CACHE.get(self.geo_key)
        if rows is None:
            rows = geodesic_rows(*self.geo_mesh, self.gt_target)
            _GEO_CACHE[self.geo_key] = rows
            while len(_GEO_CACHE) > _GEO_CACHE_SIZE:
                _GEO_CACHE.popitem(last=False)
        return rows[self.rows_of_eval]


def make_case(set_name: str, variant: str, src: Clean, tgt: Clean, pts: NDArray[np.int64]) -> Case:
    spec = SPECS[variant]
    s = build(spec.source, src, set_name, variant, "source")
    t = build(spec.target, tgt, set_name, variant, "target")
    src_idx = s.vertex_map[src.t2v[pts]]
    gt_t = t.vertex_map[tgt.t2v[pts]]
    on_t = gt_t >= 0
    ok = (src_idx >= 0) & on_t
    own = t.faces is not None and n_components(t.faces, len(t.vertices)) == 1
    if own:
        assert t.faces is not None
        mesh, gt_target, to_geo, how = (t.vertices, t.faces), gt_t[on_t], None, "variant"
    else:
        mesh, gt_target, to_geo, how = (
            (tgt.vertices, tgt.faces),
            t.origin[gt_t[on_t]],
            t.origin,
            "clean",
        )
    rows_of_eval = np.flatnonzero(ok[on_t])
    n_frag = len(t.vertices) - int((t.vertex_map >= 0).sum()) if variant == "fragments" else 0
    return Case(
        s,
        t,
        src_idx[ok],
        gt_target[rows_of_eval],
        _identity(len(t.vertices)) if to_geo is None else to_geo,
        mesh,
        how,
        int((~ok).sum()),
        n_frag,
        (set_name, variant, tgt.name, str(len(pts))),
        gt_target,
        rows_of_eval,
    )


def score(case: Case, p2p: NDArray[np.int64]) -> dict[str, Any]:
    """Error statistics of a source -> target-variant map."""
    if p2p.shape != (len(case.source.vertices),):
        raise ValueError(f"map of shape {p2p.shape}, expected ({len(case.source.vertices)},)")
    pred = p2p[case.src_idx]
    err = case.rows()[np.arange(len(pred)), case.to_geo[pred]].astype(np.float64)
    out: dict[str, Any] = {
        "n_eval": len(err),
        "err_sum": float(err.sum()),
        "n_acc": int((err <= ACC_RADIUS).sum()),
        "mean_error": float(err.mean()) if len(err) else None,
    }
    if case.n_fragment_vertices:
        first = len(case.target.vertices) - case.n_fragment_vertices
        out["n_on_fragment"] = int((pred >= first).sum())
    return out


# -- methods ----------------------------------------------------------------------------
def ply(b: Built) -> bytes:
    from benchmarks.live import ply_bytes

    return ply_bytes(b.vertices, b.faces)


def pyfm_map(source: Built, target: Built) -> NDArray[np.int64]:
    """pyFM's map source -> target, ``correspond_speed.pyfm_map``'s pipeline on arrays."""
    from pyFM.functional import FunctionalMapping
    from pyFM.mesh import TriMesh

    mesh1 = TriMesh(target.vertices, target.faces, area_normalize=True, center=False)
    mesh2 = TriMesh(source.vertices, source.faces, area_normalize=True, center=False)
    model = FunctionalMapping(mesh1, mesh2)
    model.preprocess(n_descr=100, descr_type="WKS", subsample_step=5, k_process=200)
    model.fit(K=(35, 35), w_descr=1e0, w_lap=1e-2, w_dcomm=1e-1, w_orient=0)
    model.zoomout_refine(nit=15, step=1)
    return np.asarray(model.get_p2p(n_jobs=1), dtype=np.int64)


def _misses(client: Any) -> int | None:
    try:
        text = client.get("/metrics").text
    except Exception:
        return None
    for line in text.splitlines():
        if line.startswith("lscnn_spectrum_cache_misses_total "):
            return int(float(line.split()[1]))
    return None


#: Answer fields a record leaves out: the arrays, and the upload ids (content hashes that
#: name nothing once the run's server is gone).
LEFT_OUT = ("map", "distance", "source_id", "target_id")


def _extra(body: dict[str, Any]) -> dict[str, Any]:
    """The answer's fields other than :data:`LEFT_OUT`: scalars and strings, and small
    lists or objects (under 500 characters of JSON)."""
    out: dict[str, Any] = {}
    for k, v in body.items():
        if k in LEFT_OUT:
            continue
        if v is None or isinstance(v, str | int | float | bool):
            out[k] = v
        elif isinstance(v, list | dict) and len(json.dumps(v)) < 500:
            out[k] = v
    return out


def run_http(client: Any, case: Case, model: str, method: str) -> dict[str, Any]:
    import httpx

    files = {
        "source": ("source.ply", ply(case.source), "application/octet-stream"),
        "target": ("target.ply", ply(case.target), "application/octet-stream"),
    }
    data = {"method": method} if model == "default" else {"method": method, "model": model}
    m0 = _misses(client)
    t0 = time.perf_counter()
    try:
        r = client.post("/correspond", files=files, data=data)
    except httpx.HTTPError as exc:
        return {
            "status": 0,
            "error_code": f"transport:{type(exc).__name__}",
            "detail": str(exc)[:300],
            "seconds": time.perf_counter() - t0,
        }
    rec: dict[str, Any] = {"status": r.status_code, "seconds": time.perf_counter() - t0}
    m1 = _misses(client)
    rec["spectra_computed"] = m1 - m0 if m0 is not None and m1 is not None else None
    try:
        body = r.json()
    except ValueError:
        body = {"error": "non_json", "detail": r.text[:300]}
    if r.status_code != 200:
        rec["error_code"] = body.get("error") if isinstance(body, dict) else None
        rec["detail"] = str(body.get("detail", ""))[:300] if isinstance(body, dict) else ""
        return rec
    rec["answer"] = _extra(body)
    try:
        rec.update(score(case, np.asarray(body["map"], dtype=np.int64)))
    except (KeyError, ValueError, IndexError) as exc:
        rec.update(status=-1, error_code="bad_map", detail=str(exc)[:300])
    return rec


def run_pyfm(case: Case) -> dict[str, Any]:
    from threadpoolctl import threadpool_limits

    t0 = time.perf_counter()
    try:
        with threadpool_limits(limits=1):
            p2p = pyfm_map(case.source, case.target)
    except Exception as exc:  # recorded, not fatal
        return {
            "status": -1,
            "error_code": f"pyfm:{type(exc).__name__}",
            "detail": str(exc)[:300],
            "seconds": time.perf_counter() - t0,
        }
    rec: dict[str, Any] = {"status": 200, "seconds": time.perf_counter() - t0}
    rec.update(score(case, p2p))
    return rec


def method_labels(models: Sequence[str], pyfm: bool) -> list[str]:
    return [f"{m}/{k}" for m in models for k in METHODS] + (["pyfm"] if pyfm else [])


def applies(label: str, variant: str, pair_index: int, pyfm_pairs: int) -> bool:
    meshes = SPECS[variant].meshes
    if label == "pyfm":
        return meshes and pair_index < pyfm_pairs
    if label.startswith(("lscnn2_oriented/", "lscnn2_fmap/")):
        return meshes
    return True


def record_key(set_name: str, variant: str, label: str, pair: tuple[int, int], points: int) -> str:
    return f"{set_name}|{variant}|{label}|{pair[0]}-{pair[1]}|p{points}|v{BUILD_VERSION}"


def read_jsonl(path: Path) -> dict[str, dict[str, Any]]:
    out: dict[str, dict[str, Any]] = {}
    if path.exists():
        for line in path.read_text().splitlines():
            if line.strip():
                rec = json.loads(line)
                out[rec["key"]] = rec  # the last one wins
    return out


def jsonl_line(rec: dict[str, Any]) -> str:
    """One record as a JSONL line: no spaces, ``seconds`` to 0.1 ms, and without the answer
    fields of :data:`LEFT_OUT` (records written before either lose them here)."""
    answer = rec.get("answer")
    if isinstance(answer, dict) and any(k in answer for k in LEFT_OUT):
        rec = {**rec, "answer": {k: v for k, v in answer.items() if k not in LEFT_OUT}}
    if isinstance(rec.get("seconds"), float):
        rec = {**rec, "seconds": round(rec["seconds"], 4)}
    return json.dumps(rec, separators=(",", ":")) + "\n"


def compact_jsonl(path: Path) -> int:
    """Rewrite the JSONL with only the last record of every key (a ``--redo`` appends the
    new records and leaves the old ones behind), each as :func:`jsonl_line` writes it;
    returns the number of records dropped."""
    if not path.exists():
        return 0
    text = path.read_text()
    lines = [line for line in text.splitlines() if line.strip()]
    kept = read_jsonl(path)
    compact = "".join(jsonl_line(rec) for rec in kept.values())
    if compact != text:
        from lscnn.atomic import atomic_write

        atomic_write(path, compact.encode())
    return len(lines) - len(kept)


# -- aggregation and plot -------------------------------------------------------------------
def aggregate(records: Iterable[dict[str, Any]]) -> dict[str, Any]:
    """results[set][variant][method] from the records."""
    groups: dict[tuple[str, str, str], list[dict[str, Any]]] = collections.defaultdict(list)
    for r in records:
        groups[(r["set"], r["variant"], r["method"])].append(r)
    res: dict[str, Any] = {}
    for (s, v, m), recs in sorted(groups.items()):
        ok = [r for r in recs if r["status"] == 200]
        n_eval = sum(r["n_eval"] for r in ok)
        fails = collections.Counter(
            f"{r['status']}:{r.get('error_code')}" for r in recs if r["status"] != 200
        )
        cold = [r["seconds"] for r in ok if (r.get("spectra_computed") or 0) > 0]
        entry: dict[str, Any] = {
            "mean_geodesic_error": sum(r["err_sum"] for r in ok) / n_eval if n_eval else None,
            "acc_0.05": sum(r["n_acc"] for r in ok) / n_eval if n_eval else None,
            "pairs": len(recs),
            "pairs_ok": len(ok),
            "evaluated_points": n_eval,
            "dropped_points": sum(r.get("n_dropped", 0) for r in recs),
            "failed": len(recs) - len(ok),
            "failures": dict(fails),
            "failure_details": sorted({r.get("detail", "") for r in recs if r["status"] != 200})[
                :3
            ],
            "median_seconds_per_pair": statistics.median(r["seconds"] for r in recs),
            "median_seconds_cold": statistics.median(cold) if cold else None,
            "geodesics": dict(collections.Counter(r.get("geodesics") for r in recs)),
        }
        if any("n_on_fragment" in r for r in ok):
            entry["share_on_fragments"] = sum(r.get("n_on_fragment", 0) for r in ok) / max(
                n_eval, 1
            )
        values: dict[str, collections.Counter[str]] = collections.defaultdict(collections.Counter)
        for r in ok:
            for k, x in r.get("answer", {}).items():
                if isinstance(x, str) and not k.endswith("_id"):
                    values[k][x] += 1
        if values:
            entry["answer_values"] = {k: dict(c) for k, c in values.items()}
        res.setdefault(s, {}).setdefault(v, {})[m] = entry
    return res


def table(report: dict[str, Any]) -> str:
    """Markdown: per set, one row per variant, mean geodesic error (acc@0.05) per method."""
    lines = []
    for set_name, by_variant in report["results"].items():
        methods = sorted({m for v in by_variant.values() for m in v}, key=_method_order)
        lines.append(f"**{set_name}** (mean geodesic error / sqrt(area), acc@0.05 in brackets)")
        lines.append("")
        lines.append("| variant | " + " | ".join(methods) + " |")
        lines.append("|---" * (len(methods) + 1) + "|")
        for variant in VARIANTS:
            if variant not in by_variant:
                continue
            cells = []
            for m in methods:
                e = by_variant[variant].get(m)
                if e is None or e["mean_geodesic_error"] is None:
                    cells.append("n/a" if e is None else f"failed {e['failures']}")
                    continue
                fail = f", {e['failed']} failed" if e["failed"] else ""
                cells.append(f"{e['mean_geodesic_error']:.3f} ({e['acc_0.05']:.2f}{fail})")
            lines.append(f"| {variant} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def _method_order(label: str) -> tuple[int, int, str]:
    model, _, method = label.partition("/")
    models = ("default", "hks", "wks", "lscnn2_oriented", "pyfm")
    return (0 if method == "fmap" or model == "pyfm" else 1,
            models.index(model) if model in models else 9, label)  # fmt: skip


def plot(report: dict[str, Any], path: Path) -> None:
    """Grouped bars of mean geodesic error: a row per set, fmap (with pyFM) | nn."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    results = report["results"]
    sets = list(results)
    fig, axes = plt.subplots(len(sets), 2, figsize=(16, 4.2 * max(len(sets), 1)), squeeze=False)
    for row, s in enumerate(sets):
        variants = [v for v in VARIANTS if v in results[s]] + [
            v for v in results[s] if v not in SPECS
        ]
        for col, kind in enumerate(METHODS):
            ax = axes[row][col]
            labels = sorted(
                {
                    m
                    for v in variants
                    for m in results[s][v]
                    if m.endswith("/" + kind) or (kind == "fmap" and m == "pyfm")
                },
                key=lambda m: (m == "pyfm", m),
            )
            width = 0.8 / max(len(labels), 1)
            for k, m in enumerate(labels):
                ys = [results[s][v].get(m, {}).get("mean_geodesic_error") for v in variants]
                xs = [i + (k - (len(labels) - 1) / 2) * width for i in range(len(variants))]
                keep = [(x, y) for x, y in zip(xs, ys, strict=True) if y is not None]
                if keep:
                    counts = {results[s][v][m]["pairs"] for v in variants if m in results[s][v]}
                    first = f"first {counts.pop()} pairs" if len(counts) == 1 else "first pairs"
                    ax.bar(
                        *zip(*keep, strict=True),
                        width=width,
                        label=f"pyfm ({first} only)" if m == "pyfm" else m.split("/")[0],
                    )
            ax.set_xticks(range(len(variants)))
            ax.set_xticklabels(variants, rotation=30, ha="right")
            ax.set_yscale("log")
            ax.set_ylabel("mean geodesic error / sqrt(area)")
            ax.set_title(f"{s}: method={kind}" + (" (+ pyFM)" if kind == "fmap" else ""))
            ax.grid(axis="y", which="both", alpha=0.3)
            if labels:
                ax.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


# -- main -------------------------------------------------------------------------------------
#: ``LSCNN_*`` variables that locate files rather than change what the server does.
_PATH_VARIABLES = ("LSCNN_DATA", "LSCNN_CACHE_DIR", "LSCNN_MODEL_DIR")


def _command(argv: Sequence[str]) -> str:
    """The command line, with the ``LSCNN_*`` settings the server inherited in front."""
    env = [
        f"{k}={v}"
        for k, v in sorted(os.environ.items())
        if k.startswith("LSCNN_") and k not in _PATH_VARIABLES
    ]
    return " ".join([*env, "python -m benchmarks.robustness", *argv])


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sets", nargs="+", choices=SETS, default=list(SETS))
    parser.add_argument("--pairs", type=int, default=40)
    parser.add_argument(
        "--split",
        choices=["test", "val", "val_cross"],
        default="test",
        help="val: the validation shapes (FAUST_r 070-079, SCAPE_r mesh046-050), for tuning; "
        "val_cross (FAUST_r only): up to 14 pairs of a validation shape and a training subject "
        "(cross_subject_set)",
    )
    parser.add_argument("--points", type=int, default=1000)
    parser.add_argument("--variants", nargs="+", choices=VARIANTS, default=list(VARIANTS))
    parser.add_argument("--methods", nargs="+", choices=MODELS, default=list(MODELS))
    parser.add_argument("--pyfm-pairs", type=int, default=10)
    parser.add_argument(
        "--also",
        nargs="*",
        default=[],
        metavar="LABEL",
        help="labels (e.g. lscnn2/fmap, pyfm) whose finished JSONL rows join the report "
        "without being run",
    )
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--plot-only", action="store_true")
    parser.add_argument("--table", action="store_true", help="print the JSON as markdown")
    parser.add_argument(
        "--fresh",
        action="store_true",
        help="start a new JSONL (the old one is kept as .jsonl.old): after changing the server",
    )
    parser.add_argument(
        "--redo",
        nargs="*",
        default=[],
        metavar="LABEL",
        help="run these labels (e.g. default/fmap) again although the JSONL has them: after "
        "changing what they do",
    )
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(argv)
    if args.split == "val_cross" and args.sets != ["faust_r"]:
        parser.error("--split val_cross: expected --sets faust_r (SCAPE_r is one subject)")
    png = args.out.with_suffix(".png")
    if args.table:
        print(table(json.loads(args.out.read_text())))
        return
    if args.plot_only:
        plot(json.loads(args.out.read_text()), png)
        print(f"wrote {png}")
        return

    from tqdm import tqdm

    from benchmarks.live import peak_rss_bytes, server

    labels = method_labels(args.methods, args.pyfm_pairs > 0)
    unknown = [m for m in args.redo if m not in labels]
    if unknown:
        parser.error(f"--redo {unknown}: expected labels this run measures, among {labels}")
    t_start = time.perf_counter()
    jsonl = args.out.with_suffix(".jsonl")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    if args.fresh and jsonl.exists():
        jsonl.replace(jsonl.with_suffix(".jsonl.old"))
    done = {
        k: r
        for k, r in read_jsonl(jsonl).items()
        if r["status"] not in RETRY_STATUSES and r["method"] not in args.redo
    }
    pts = template_points(5000, args.points)
    names: dict[str, list[str]] = {}
    pair_lists: dict[str, list[tuple[int, int]]] = {}
    env = {"LSCNN_REQUEST_TIMEOUT_S": "600"}
    log_path = args.out.with_name(args.out.stem + "_server.log")
    import httpx

    with (
        server(env=env, log_path=log_path) as (base, proc),
        httpx.Client(base_url=base, timeout=httpx.Timeout(900.0, connect=30.0)) as client,
        jsonl.open("a") as sink,
    ):
        models_info = client.get("/models").json()
        for set_name in args.sets:
            if args.split == "val_cross":
                shapes, cross = cross_subject_set()
                pairs = pair_lists[set_name] = cross[: args.pairs]
            else:
                shapes = load_set(set_name, args.split)
                pairs = pair_lists[set_name] = chosen_pairs(args.pairs, len(shapes))
            names[set_name] = [s.name for s in shapes]
            for variant in args.variants:
                t_var = time.perf_counter()
                for pi, pair in enumerate(
                    tqdm(pairs, desc=f"{set_name} {variant}", file=sys.stderr)
                ):
                    todo = [
                        m
                        for m in labels
                        if applies(m, variant, pi, args.pyfm_pairs)
                        and record_key(set_name, variant, m, pair, args.points) not in done
                    ]
                    if not todo:
                        continue
                    i, j = pair
                    case = make_case(set_name, variant, shapes[i], shapes[j], pts)
                    for m in todo:
                        if proc.poll() is not None:
                            raise RuntimeError(f"the server exited ({proc.returncode}); rerun")
                        if m == "pyfm":
                            rec = run_pyfm(case)
                        else:
                            model, method = m.split("/")
                            rec = run_http(client, case, model, method)
                        rec.update(
                            key=record_key(set_name, variant, m, pair, args.points),
                            set=set_name,
                            variant=variant,
                            method=m,
                            pair=list(pair),
                            source=shapes[i].name,
                            target=shapes[j].name,
                            n_dropped=case.n_dropped,
                            geodesics=case.geodesics,
                            n_source_vertices=len(case.source.vertices),
                            n_target_vertices=len(case.target.vertices),
                        )
                        done[rec["key"]] = rec
                        sink.write(jsonl_line(rec))
                        sink.flush()
                summary = (
                    aggregate(
                        r for r in done.values() if r["set"] == set_name and r["variant"] == variant
                    )
                    .get(set_name, {})
                    .get(variant, {})
                )
                line = ", ".join(
                    f"{m} {e['mean_geodesic_error']:.4f}"
                    if e["mean_geodesic_error"] is not None
                    else f"{m} failed"
                    for m, e in summary.items()
                )
                print(
                    f"[{time.perf_counter() - t_start:7.0f} s] {set_name} {variant} "
                    f"({time.perf_counter() - t_var:.0f} s): {line}",
                    file=sys.stderr,
                )
        peak = peak_rss_bytes(proc.pid)
    dropped = compact_jsonl(jsonl)
    if dropped:
        print(f"{jsonl}: {dropped} superseded records dropped", file=sys.stderr)

    wanted = {
        record_key(s, v, m, p, args.points)
        for s in args.sets
        for v in args.variants
        for pi, p in enumerate(pair_lists[s])
        for m in labels
        if applies(m, v, pi, args.pyfm_pairs)
    }
    wanted |= {
        record_key(s, v, m, p, args.points)
        for s in args.sets
        for v in args.variants
        for p in pair_lists[s]
        for m in args.also
    }
    records = [done[k] for k in sorted(wanted) if k in done]
    results = aggregate(records)
    report = {
        "command": _command(argv),
        "protocol": (
            (
                f"{', '.join(args.sets)} {args.split} sets; "
                f"{', '.join(f'{k}: {len(v)}' for k, v in pair_lists.items())} of the "
                f"pairs (i < j) per set drawn with numpy default_rng(seed={SEED}) (indices "
                "into the i < j list, the same for every set), source = shape i, target = "
                "shape j; "
                if args.split != "val_cross"
                else "FAUST_r validation shapes paired with training subjects "
                f"{', '.join(f'{i:03d}' for i in OTHER_SUBJECTS)} (cross_subject_set: "
                f"the first {len(pair_lists['faust_r'])} of its 14 pairs); "
            )
            + f"{args.points} template points drawn with default_rng({SEED}) from the 5000 "
            ".vts points, GT t2v_i[k] <-> t2v_j[k] carried through each variant by its "
            "builder's vertex map; each variant seeded by (set, variant, shape, side). "
            "Error: heat-method geodesic distance (potpourri3d) from the predicted to the "
            "GT target vertex over sqrt(area) of the mesh it is measured on: the variant's "
            "own target mesh where that is one connected mesh, else the clean target mesh "
            "(point clouds, fragments) with the prediction taken back to the clean vertex "
            f"it came from; acc = share of points with error <= {ACC_RADIUS}. Means pool "
            "the evaluated points of the successful requests; failed requests (non-200) "
            "are counted, not scored. One lscnn serve (LSCNN_REQUEST_TIMEOUT_S=600), one "
            "request at a time, both shapes uploaded as binary PLY in every request; the "
            "server caches spectra by content, so a variant shape seen before (in an "
            "earlier pair or model) is warm: median_seconds_cold covers the requests that "
            "computed at least one spectrum. lscnn2_oriented only where both shapes are "
            f"meshes. pyFM (in this process, one BLAS thread, correspond_speed.py's "
            f"parameters: WKS 100, K=(35, 35), ZoomOut 15) on the mesh variants of the "
            f"first {args.pyfm_pairs} pairs only."
        ),
        "seed": SEED,
        "points": args.points,
        "split": args.split,
        "pair_indices": {
            s: [all_pairs(len(n)).index(p) for p in pair_lists[s]] for s, n in names.items()
        }
        if args.split != "val_cross"
        else None,
        "pairs": {s: [[n[i], n[j]] for i, j in pair_lists[s]] for s, n in names.items()},
        "variants": {
            v: {
                "description": SPECS[v].text,
                "geodesics": {
                    s: dict(
                        collections.Counter(
                            r["geodesics"] for r in records if r["set"] == s and r["variant"] == v
                        )
                    )
                    for s in args.sets
                },
            }
            for v in args.variants
        },
        "methods": labels,
        "methods_from_earlier_runs": {
            "labels": list(args.also),
            "note": "rows of these labels were measured by an earlier run of this script "
            "(same pairs, variants and builder version) and are reported as they were",
        }
        if args.also
        else None,
        "server": {
            "default_model": models_info.get("default"),
            "models": [m.get("name") for m in models_info.get("models", [])],
            "peak_rss_bytes": peak,
            "peak_rss_note": "VmHWM of the lscnn serve process (not its worker processes)",
        },
        "results": results,
        "totals": {
            "records": len(records),
            "failed": sum(r["status"] != 200 for r in records),
            "compute_seconds": sum(r["seconds"] for r in records),
            "http_records": sum(r["method"] != "pyfm" for r in records),
        },
        "elapsed_seconds_this_run": time.perf_counter() - t_start,
    }
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    plot(report, png)
    print(f"wrote {args.out} and {png}")


if __name__ == "__main__":
    main()
