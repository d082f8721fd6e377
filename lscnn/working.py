"""The working copy: the clean shape that spectra and descriptors are computed on.

Real scans come with defects that a Laplace–Beltrami eigenbasis does not
survive: floating fragments and detached parts (each adds its own zero
eigenvalue and its own eigenfunctions), unreferenced vertices, faces wound
the wrong way (the orientation term of the functional map reads the winding),
and no faces at all (point clouds). :func:`working_copy` builds, from a user's shape,
a new shape on which the spectral pipeline is well posed, and the vertex maps
between the two, so that every result can be returned indexed by the user's
own vertices. The user's arrays are never modified.

Steps, each applied only where the input needs it and listed in
:attr:`WorkingCopy.steps`:

``triangulated``
    A point cloud is triangulated by ball pivoting over PCA normals
    (``pymeshlab``); the triangulation's vertices are the cloud's points.
``largest_component``
    Only the connected component of largest area is kept; vertices of the
    other components and unreferenced vertices read their values from the
    nearest kept vertex (Euclidean).
``winding_repaired``
    Faces are re-wound consistently, component by component, by a breadth-first
    walk over the edges shared by two faces.
``outward``
    All faces reversed so that they wind outward (positive signed volume).

Conventions: ``to_work : (N,)`` gives for each of the user's N vertices the
working vertex its values come from; ``to_user : (Nw,)`` gives for each
working vertex the user's vertex it is (working vertices are always a subset
of the user's vertices, at the same positions).
"""

from __future__ import annotations

import io
import logging
import subprocess
import sys
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.sparse.csgraph import breadth_first_order, connected_components
from scipy.spatial import cKDTree

from lscnn.shape import Shape, face_areas

__all__ = [
    "TRIANGULATION_TIMEOUT_S",
    "WorkingCopy",
    "consistent_winding",
    "largest_component",
    "triangulate_point_cloud",
    "working_copy",
]

log = logging.getLogger(__name__)

# pymeshlab (native MeshLab) runs in a child process of its own: it is not thread-safe and
# was seen to corrupt the heap of the process that calls it (an abort later, in unrelated
# code). Arrays travel as .npy bytes over the pipes; nothing is unpickled.
_BALL_PIVOTING = """
import io, sys
import numpy as np
import pymeshlab
pts = np.load(io.BytesIO(sys.stdin.buffer.read()), allow_pickle=False)
ms = pymeshlab.MeshSet()
ms.add_mesh(pymeshlab.Mesh(pts))
ms.compute_normal_for_point_clouds(k=10)
ms.generate_surface_reconstruction_ball_pivoting()
mesh = ms.current_mesh()
if mesh.vertex_number() != pts.shape[0]:
    sys.exit(f"ball pivoting changed the point count: {mesh.vertex_number()}")
out = io.BytesIO()
np.save(out, np.asarray(mesh.face_matrix(), dtype=np.int64).reshape(-1, 3))
sys.stdout.buffer.write(out.getvalue())
"""
#: Seconds a triangulation may take before its process is killed.
TRIANGULATION_TIMEOUT_S = 60.0


@dataclass(frozen=True)
class WorkingCopy:
    """A user's shape, the working shape derived from it, and the maps between them.

    Attributes
    ----------
    shape : Shape
        The working shape, ``Nw`` vertices.
    to_work : (N,) int64
        For each user vertex, the working vertex it takes its values from.
    to_user : (Nw,) int64
        For each working vertex, the user vertex it was made from.
    steps : tuple of str
        What was done (see the module docstring); empty when the user's shape is used as is.
    """

    shape: Shape
    to_work: NDArray[np.int64]
    to_user: NDArray[np.int64]
    steps: tuple[str, ...]

    @property
    def identity(self) -> bool:
        """True when the working shape is the user's shape itself."""
        return not self.steps

    def values_to_user(self, values: NDArray) -> NDArray:
        """Per-working-vertex values ``(Nw, ...)`` -> per-user-vertex values ``(N, ...)``."""
        return values if self.identity else values[self.to_work]

    def map_to_user(self, p2p: NDArray[np.int64]) -> NDArray[np.int64]:
        """A map whose values are working vertices -> the same map in user vertex ids."""
        return p2p if self.identity else self.to_user[p2p]


def _identity(shape: Shape) -> WorkingCopy:
    ids = np.arange(shape.n_vertices, dtype=np.int64)
    return WorkingCopy(shape, ids, ids, ())


# --------------------------------------------------------------------------- steps


def triangulate_point_cloud(points: NDArray[np.float64]) -> NDArray[np.int64]:
    """Faces over the given points by ball pivoting (``pymeshlab``, in a child process),
    vertices unchanged.

    Parameters
    ----------
    points : (N, 3) float

    Returns
    -------
    faces : (F, 3) int64
        Indices into ``points``; some points may be left out.
    """
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(points, dtype=np.float64))
    try:
        done = subprocess.run(
            [sys.executable, "-c", _BALL_PIVOTING],
            input=buf.getvalue(),
            capture_output=True,
            timeout=TRIANGULATION_TIMEOUT_S,
            check=False,
        )
    except subprocess.TimeoutExpired as exc:
        raise RuntimeError(
            f"expected the triangulation within {TRIANGULATION_TIMEOUT_S:g} s, it took longer"
        ) from exc
    if done.returncode != 0:
        tail = done.stderr.decode(errors="replace").strip().splitlines()[-1:]
        raise RuntimeError(f"the triangulation process failed ({done.returncode}): {tail}")
    return np.load(io.BytesIO(done.stdout), allow_pickle=False)


def largest_component(
    vertices: NDArray[np.float64], faces: NDArray[np.int64]
) -> tuple[NDArray[np.int64], int]:
    """The vertices of the connected component of largest area.

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int

    Returns
    -------
    keep : (Nk,) int64
        Sorted vertex ids of that component.
    n_components : int
        Components that have faces (unreferenced vertices are not counted).
    """
    n = vertices.shape[0]
    i = faces[:, [0, 1, 2]].ravel()
    j = faces[:, [1, 2, 0]].ravel()
    graph = sp.coo_matrix((np.ones(i.size), (i, j)), shape=(n, n)).tocsr()
    _, label = connected_components(graph, directed=False)
    face_label = label[faces[:, 0]]
    used = np.unique(face_label)
    area = np.bincount(face_label, weights=face_areas(vertices, faces), minlength=label.max() + 1)
    best = int(used[np.argmax(area[used])])
    return np.flatnonzero(label == best).astype(np.int64), int(used.size)


def consistent_winding(faces: NDArray[np.int64]) -> NDArray[np.int64]:
    """Faces re-wound so that faces sharing an edge traverse it in opposite directions.

    Each connected patch (faces joined by edges that exactly two faces share)
    keeps the winding of its first face; non-manifold edges do not propagate
    a winding. A non-orientable patch (a Möbius strip) keeps the winding the
    walk gives it.

    Parameters
    ----------
    faces : (F, 3) int

    Returns
    -------
    faces : (F, 3) int64
        The same faces, some reversed.
    """
    f = np.asarray(faces, dtype=np.int64)
    nf = f.shape[0]
    if nf == 0:
        return f.copy()
    a = f.ravel()
    b = f[:, [1, 2, 0]].ravel()
    owner = np.repeat(np.arange(nf), 3)
    n = int(f.max()) + 1
    key = np.minimum(a, b) * n + np.maximum(a, b)
    order = np.argsort(key, kind="stable")
    ks = key[order]
    run_start = np.r_[True, ks[1:] != ks[:-1]]
    run_len = np.bincount(np.cumsum(run_start) - 1)
    # an edge shared by exactly two faces: a run of two half-edges in sorted order
    first = np.flatnonzero(run_start)[run_len == 2]
    h1, h2 = order[first], order[first + 1]
    f1, f2 = owner[h1], owner[h2]
    # the same direction along the shared edge means the two faces disagree
    disagree = a[h1] == a[h2]
    # one breadth-first walk from a virtual face joined to the first face of every patch
    _, patch = connected_components(
        sp.coo_matrix((np.ones(f1.size), (f1, f2)), shape=(nf, nf)), directed=False
    )
    roots = np.unique(patch, return_index=True)[1]
    src = np.r_[f1, f2, np.full(roots.size, nf)]
    dst = np.r_[f2, f1, roots]
    adj = sp.coo_matrix((np.ones(src.size), (src, dst)), shape=(nf + 1, nf + 1)).tocsr()
    pair_key = src * (nf + 1) + dst
    pair_dis = np.r_[disagree, disagree, np.zeros(roots.size, dtype=bool)]
    by_key = np.argsort(pair_key)
    pair_key, pair_dis = pair_key[by_key], pair_dis[by_key]
    nodes, pred = breadth_first_order(adj, nf, directed=True, return_predecessors=True)
    tree = nodes[1:]
    dis = pair_dis[np.searchsorted(pair_key, pred[tree] * (nf + 1) + tree)].tolist()
    # breadth-first order: a face's predecessor is decided before it
    fl = [False] * (nf + 1)
    pr = pred.tolist()
    for node, d in zip(tree.tolist(), dis, strict=True):
        fl[node] = fl[pr[node]] ^ d
    flip = np.asarray(fl[:nf], dtype=bool)
    out = f.copy()
    out[flip] = out[flip][:, ::-1]
    return out


def _signed_volume(vertices: NDArray[np.float64], faces: NDArray[np.int64]) -> float:
    p = vertices[faces] - vertices.mean(axis=0)
    return float(np.einsum("fi,fi->", p[:, 0], np.cross(p[:, 1], p[:, 2]))) / 6.0


# --------------------------------------------------------------------------- the copy


def working_copy(shape: Shape, *, triangulate: bool = True, repair: bool = True) -> WorkingCopy:
    """The shape the spectral pipeline runs on, and the vertex maps back to ``shape``.

    Parameters
    ----------
    shape : Shape
        The user's shape (a validated mesh or point cloud); never modified.
    triangulate : bool
        Triangulate point clouds (ball pivoting). Without it a point cloud is
        returned as is.
    repair : bool
        Keep the largest component, repair and orient the winding.

    Returns
    -------
    WorkingCopy
    """
    v = np.asarray(shape.vertices, dtype=np.float64)
    steps: list[str] = []
    if shape.is_point_cloud:
        if not triangulate:
            return _identity(shape)
        try:
            faces = triangulate_point_cloud(v)
        except RuntimeError as exc:
            log.warning("point cloud used as is: %s", exc)
            return _identity(shape)
        if faces.shape[0] == 0:
            log.info("ball pivoting found no faces: the point cloud is used as is")
            return _identity(shape)
        steps.append("triangulated")
    else:
        assert shape.faces is not None
        faces = shape.faces
    if not repair:
        if not steps:
            return _identity(shape)
        ids = np.arange(shape.n_vertices, dtype=np.int64)
        return WorkingCopy(Shape(v, faces), ids, ids, tuple(steps))
    keep, n_comp = largest_component(v, faces)
    if n_comp > 1 or keep.size < v.shape[0]:
        steps.append("largest_component")
    remap = np.full(v.shape[0], -1, dtype=np.int64)
    remap[keep] = np.arange(keep.size)
    fk = remap[faces]
    fk = fk[np.all(fk >= 0, axis=1)]
    vk = v[keep]
    fixed = consistent_winding(fk)
    if not np.array_equal(fixed, fk):
        steps.append("winding_repaired")
    if _signed_volume(vk, fixed) < 0:
        fixed = fixed[:, ::-1].copy()
        steps.append("outward")
    if not steps:
        return _identity(shape)
    to_work = remap.copy()
    lost = to_work < 0
    if lost.any():
        to_work[lost] = cKDTree(vk).query(v[lost])[1]
    work = Shape(np.ascontiguousarray(vk), np.ascontiguousarray(fixed))
    log.info("working copy: %s (%d of %d vertices)", ", ".join(steps), keep.size, v.shape[0])
    return WorkingCopy(work, to_work.astype(np.int64), keep, tuple(steps))
