"""Big shapes: compute on a simplified proxy, carry the values back to every vertex.

The eigenbasis of a 200K-vertex scan costs minutes and gigabytes, but the
first few hundred Laplace–Beltrami eigenfunctions are smooth, so a proxy of
tens of thousands of vertices resolves them (what it costs in accuracy:
``benchmarks/big_mesh.py`` and its results). :func:`make_proxy` simplifies
the shape and records, for every original vertex, a few proxy vertices and
interpolation weights; :meth:`Proxy.transfer` carries any per-vertex array
back.

* Meshes: quadric edge-collapse decimation (``fast-simplification``), its faces
  re-wound consistently (:func:`lscnn.working.consistent_winding`); the rare faces
  a collapse leaves winding against a neighbour even so (a fold) are dropped, so
  that a consistently wound shape has a consistently wound proxy (the orientation
  channels and term need one); vertices left in no face are removed. Every
  original vertex knows the proxy vertex it was collapsed into; it is
  interpolated from that vertex and those of its proxy one-ring that are
  among its nearest proxy vertices in space (inverse squared distance
  weights), so values never leak across a thin gap between surface parts
  that are not neighbours on the proxy.
* Point clouds: one representative point per cell of a voxel grid sized to
  the target count, and inverse-distance weights over the nearest
  representatives.

The proxy is a new shape: its vertices are not the user's, and nothing is
written back to the original arrays.
"""

from __future__ import annotations

import logging
import threading
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from lscnn.orientation import winding_conflicts
from lscnn.shape import Shape, face_areas
from lscnn.working import consistent_winding

__all__ = ["PROXY_VERTICES", "Proxy", "make_proxy"]

log = logging.getLogger(__name__)

PROXY_VERTICES = 20_000
"""Default proxy size (vertices): well above the K = 300 eigenfunctions' resolution, and
small enough for a spectrum in seconds; smaller proxies cost accuracy fast
(``benchmarks/big_mesh.py``)."""

_NEIGHBOURS = 8  # candidate proxy vertices per original vertex
_MAX_FOLD_PASSES = 4  # rounds of dropping faces that wind against a neighbour

#: Proxy faces with less than this share of the median face area are dropped.
SLIVER_AREA = 1e-4

# fast-simplification keeps the mesh being simplified in process-global arrays: two
# threads simplifying at once corrupt each other's result
_SIMPLIFY_LOCK = threading.Lock()


@dataclass(frozen=True)
class Proxy:
    """A simplified shape and the interpolation back to the original vertices.

    Attributes
    ----------
    shape : Shape
        The proxy, ``Np`` vertices.
    index : (N, J) int
        Proxy vertices each original vertex is interpolated from.
    weight : (N, J) float
        Their weights; rows sum to 1.
    nearest : (N,) int
        The proxy vertex each original vertex belongs to (collapsed into, or
        nearest for point clouds).
    """

    shape: Shape
    index: NDArray[np.int64]
    weight: NDArray[np.float64]
    nearest: NDArray[np.int64]

    @property
    def n_original(self) -> int:
        return int(self.index.shape[0])

    def transfer(self, values: NDArray) -> NDArray:
        """Carry per-proxy-vertex values to the original vertices.

        Parameters
        ----------
        values : (Np, ...) float

        Returns
        -------
        (N, ...) array of the same dtype.
        """
        values = np.asarray(values)
        if values.shape[0] != self.shape.n_vertices:
            raise ValueError(f"expected {self.shape.n_vertices} proxy rows, got {values.shape[0]}")
        w = self.weight.reshape(self.weight.shape + (1,) * (values.ndim - 1))
        out = np.sum(values[self.index] * w, axis=1)
        return out.astype(values.dtype, copy=False)


def _weights(dist: NDArray[np.float64], ok: NDArray[np.bool_], scale: float) -> NDArray:
    w = np.where(ok, 1.0 / (dist**2 + (1e-3 * scale) ** 2), 0.0)
    return w / w.sum(axis=1, keepdims=True)


def _mesh_proxy(shape: Shape, n_target: int) -> Proxy:
    import fast_simplification

    if shape.faces is None:
        raise ValueError("expected a mesh, got a point cloud")
    n_faces = int(shape.faces.shape[0])
    target_faces = min(n_faces - 1, max(4, round(n_faces * n_target / shape.n_vertices)))
    with _SIMPLIFY_LOCK:
        points, faces, collapses = fast_simplification.simplify(
            shape.vertices, shape.faces, target_count=target_faces, return_collapses=True
        )
        # the replay gives the original -> proxy vertex map (same faces, same vertex order);
        # the positions are simplify's own (quadric-optimal: no slivers the replay may leave)
        _, replay_faces, mapping = fast_simplification.replay_simplification(
            shape.vertices, shape.faces, collapses
        )
    points = np.asarray(points, dtype=np.float64)
    mapping = np.asarray(mapping, dtype=np.int64)
    if not np.array_equal(np.asarray(replay_faces), np.asarray(faces)):
        # not seen since the calls hold _SIMPLIFY_LOCK; should the replay take other
        # collapses, every original vertex belongs to the proxy vertex nearest it
        log.warning("fast-simplification's replay disagrees with its simplification: "
                    "original vertices go to their nearest proxy vertex")  # fmt: skip
        mapping = cKDTree(points).query(shape.vertices)[1].astype(np.int64)
    faces = np.asarray(faces, dtype=np.int64)
    good = (
        (faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2])
    )
    faces = faces[good]  # drop faces collapsed to edges or points
    # and those collapsed (nearly) flat: decimating a finely subdivided mesh leaves
    # thousands of slivers, whose cotangent weights swamp the operator
    areas = face_areas(points, faces)
    faces = faces[areas > SLIVER_AREA * float(np.median(areas))]
    faces = consistent_winding(faces, points)
    for _ in range(_MAX_FOLD_PASSES):  # dropping faces can leave two at a 3-face edge
        folds = winding_conflicts(faces)
        if not folds.any():
            break
        log.info("proxy: %d faces winding against a neighbour dropped", int(folds.sum()))
        faces = faces[~folds]
    # vertices left in no face (their faces dropped above) get all-zero eigenvector rows
    # (lscnn.eigen takes massless vertices out of the problem), so an original vertex
    # collapsed into one would read nothing: they are removed, and those original
    # vertices map to the nearest proxy vertex left
    used = np.unique(faces)
    if used.size < points.shape[0]:
        remap = np.full(points.shape[0], -1, dtype=np.int64)
        remap[used] = np.arange(used.size)
        valid = (mapping >= 0) & (mapping < points.shape[0])
        mapping = np.where(valid, remap[np.where(valid, mapping, 0)], -1)
        points, faces = points[used], remap[faces]
    tree = cKDTree(points)
    lost = (mapping < 0) | (mapping >= points.shape[0])
    if np.any(lost):  # isolated vertices, and those collapsed into a dropped vertex
        mapping[lost] = tree.query(shape.vertices[lost])[1]
    dist, idx = tree.query(shape.vertices, k=min(_NEIGHBOURS, points.shape[0]))
    dist, idx = dist.reshape(shape.n_vertices, -1), idx.reshape(shape.n_vertices, -1)
    # the collapse target always takes part (it replaces the farthest candidate if absent)
    has = np.any(idx == mapping[:, None], axis=1)
    idx[~has, -1] = mapping[~has]
    dist[~has, -1] = np.linalg.norm(shape.vertices[~has] - points[mapping[~has]], axis=1)
    # candidates must be the collapse target or one of its proxy one-ring neighbours
    n_p = points.shape[0]
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    keys = np.unique(
        np.concatenate([edges[:, 0] * n_p + edges[:, 1], edges[:, 1] * n_p + edges[:, 0]])
    )
    cand = mapping[:, None] * n_p + idx
    pos = np.clip(np.searchsorted(keys, cand), 0, max(keys.size - 1, 0))
    ok = (idx == mapping[:, None]) | (keys.size > 0) & (keys[pos] == cand)
    scale = float(np.linalg.norm(np.ptp(points, axis=0)))
    proxy = Shape(points, faces)
    log.info("proxy: %d -> %d vertices", shape.n_vertices, n_p)
    return Proxy(proxy, idx.astype(np.int64), _weights(dist, ok, scale), mapping)


def _cloud_proxy(shape: Shape, n_target: int) -> Proxy:
    v = shape.vertices
    lo, extent = v.min(axis=0), np.ptp(v, axis=0)
    scale = float(np.linalg.norm(extent))
    # voxel edge from the surface area guess (points on a 2-manifold), then adjust
    size = scale / np.sqrt(n_target)
    for _ in range(30):
        cells = np.floor((v - lo) / size).astype(np.int64)
        _, inverse, counts = np.unique(cells, axis=0, return_inverse=True, return_counts=True)
        n_cells = counts.size
        if 0.85 * n_target <= n_cells <= 1.15 * n_target:
            break
        size *= (n_cells / n_target) ** 0.5
    inverse = inverse.ravel()
    # representative: the point nearest its cell's centroid
    centroid = np.zeros((n_cells, 3))
    np.add.at(centroid, inverse, v)
    centroid /= counts[:, None]
    d = np.linalg.norm(v - centroid[inverse], axis=1)
    order = np.lexsort((d, inverse))
    first = np.ones(order.size, dtype=bool)
    first[1:] = inverse[order][1:] != inverse[order][:-1]
    rep = order[first]  # original index of each cell's representative, by cell
    points = v[rep]
    tree = cKDTree(points)
    k = min(4, points.shape[0])
    dist, idx = tree.query(v, k=k)
    dist, idx = dist.reshape(v.shape[0], -1), idx.reshape(v.shape[0], -1)
    ok = np.ones_like(idx, dtype=bool)
    return Proxy(Shape(points, None), idx.astype(np.int64), _weights(dist, ok, scale), idx[:, 0])


def make_proxy(shape: Shape, n_vertices: int = PROXY_VERTICES) -> Proxy:
    """A simplified proxy of ``shape`` with about ``n_vertices`` vertices.

    Parameters
    ----------
    shape : Shape
        N vertices; a mesh (decimated) or a point cloud (voxel-subsampled).
    n_vertices : int
        Target size, ``>= 100``; the result is within a few percent of it.

    Returns
    -------
    Proxy

    Raises
    ------
    ValueError
        ``n_vertices`` is below 100 or not below N.
    """
    if n_vertices < 100:
        raise ValueError(f"expected a proxy of at least 100 vertices, got {n_vertices}")
    if n_vertices >= shape.n_vertices:
        raise ValueError(
            f"expected a proxy smaller than the shape ({shape.n_vertices} vertices), "
            f"got {n_vertices}"
        )
    if shape.is_point_cloud:
        return _cloud_proxy(shape, n_vertices)
    return _mesh_proxy(shape, n_vertices)
