"""Orientation channels: scalar fields that change sign under a mirror map.

Every spectral quantity of the paper (eigenvalues, ``φ_k²``, HKS, WKS,
geometry vectors) is the same on a shape and on its mirror image, so an
intrinsic descriptor cannot tell a left hand from a right one. A surface
with outward normals has one more intrinsic structure, its orientation (the
rotation ``J = n ×`` of the tangent plane). For two sign-free intrinsic
functions ``u`` and ``v`` the field

    ``o(x) = ⟨n, ∇u × ∇v⟩ = ⟨J ∇u, ∇v⟩``

is invariant to rigid motion, scaling and remeshing, like ``u`` and ``v``,
but an orientation-reversing isometry (a left–right flip) maps it to
``-o``. This is the quantity behind the orientation-preserving functional
map term of Ren, Poulenard, Wonka & Ovsjanikov (2018), which
:func:`lscnn.fmap.orientation_operators` implements as an operator; here it
is a pointwise input channel. It is not in the LSCNN paper: a model trained
with these channels (``TrainConfig.orientation_scales`` > 0) reads them
beside the geometry vectors.

:func:`orientation_features` takes ``u, v`` over every pair of ``S`` HKS
scales (``S (S - 1) / 2`` channels), integrates ``o`` over the faces around
each vertex, projects the result onto the first ``smooth`` eigenfunctions
(a low-pass that keeps the sign structure and drops the mesh-level noise of
piecewise-linear gradients) and scales each channel to unit mass-weighted
RMS. Normals are taken outward: on a mesh whose faces wind inward (negative
signed volume about the centroid) every channel is negated, so the result
does not depend on the file's winding convention.

Needs a triangle mesh with consistently wound faces; point clouds and
inconsistent windings raise :class:`~lscnn.errors.OrientationError`.
Everything is computed in float64.
"""

from __future__ import annotations

import itertools

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lscnn.descriptors import hks, hks_times
from lscnn.errors import OrientationError

__all__ = [
    "face_gradients",
    "orientation_channels",
    "orientation_features",
    "orientation_sign",
    "winding_conflicts",
    "winding_consistent",
]


def orientation_channels(scales: int) -> int:
    """Number of channels :func:`orientation_features` returns for ``scales`` HKS scales
    (0 scales: none, the paper's input).

    Raises
    ------
    ValueError
        ``scales`` other than 0 or >= 2.
    """
    if scales < 0 or scales == 1:
        raise ValueError(f"expected orientation_scales 0 (none) or >= 2, got {scales}")
    return scales * (scales - 1) // 2


def _mesh(vertices: ArrayLike, faces: ArrayLike | None) -> tuple[NDArray, NDArray]:
    v = np.asarray(vertices, dtype=np.float64)
    if v.ndim != 2 or v.shape[1] != 3:
        raise ValueError(f"expected vertices of shape (N, 3), got shape {v.shape}")
    if faces is None or np.asarray(faces).size == 0:
        raise OrientationError(
            "expected a triangle mesh: orientation channels need faces (the winding gives the "
            "normal's side), got a point cloud"
        )
    f = np.asarray(faces)
    if f.ndim != 2 or f.shape[1] != 3 or not np.issubdtype(f.dtype, np.integer):
        raise ValueError(f"expected integer faces of shape (F, 3), got {f.dtype} {f.shape}")
    if f.min() < 0 or f.max() >= v.shape[0]:
        raise ValueError(f"expected face indices in [0, {v.shape[0]}), got other values")
    return v, f.astype(np.int64)


def winding_conflicts(faces: ArrayLike) -> NDArray[np.bool_]:
    """Faces with an edge that they and their one neighbour across it traverse in the same
    direction (the two wind opposite ways).

    Edges of three or more faces (non-manifold edges, duplicated faces) have
    no neighbour to agree with and are not counted.

    Parameters
    ----------
    faces : (F, 3) int

    Returns
    -------
    conflict : (F,) bool
    """
    f = np.asarray(faces, dtype=np.int64)
    if f.size == 0:
        return np.zeros(f.shape[0], dtype=bool)
    a = np.concatenate([f[:, 0], f[:, 1], f[:, 2]])
    b = np.concatenate([f[:, 1], f[:, 2], f[:, 0]])
    n = int(f.max()) + 1
    key = np.minimum(a, b) * n + np.maximum(a, b)
    forward = (a < b).astype(np.int64)
    _, inverse, counts = np.unique(key, return_inverse=True, return_counts=True)
    n_forward = np.bincount(inverse, weights=forward, minlength=counts.size)
    bad_edge = (counts == 2) & (n_forward != 1)
    return np.asarray(bad_edge[inverse].reshape(3, -1).any(axis=0), dtype=bool)


def winding_consistent(faces: ArrayLike) -> bool:
    """True when every edge shared by exactly two faces is traversed in opposite directions
    by them (neighbouring faces wind the same way; see :func:`winding_conflicts`).

    Parameters
    ----------
    faces : (F, 3) int
    """
    return not bool(winding_conflicts(faces).any())


def orientation_sign(vertices: ArrayLike, faces: ArrayLike) -> float:
    """+1 when the faces wind outward (positive signed volume about the centroid), else -1.

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int
    """
    v, f = _mesh(vertices, faces)
    p = v[f] - v.mean(axis=0)
    vol = float(np.einsum("fi,fi->", p[:, 0], np.cross(p[:, 1], p[:, 2]))) / 6.0
    return 1.0 if vol >= 0 else -1.0


def face_gradients(
    vertices: ArrayLike, faces: ArrayLike, u: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Gradients of piecewise-linear functions, per face.

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int
    u : (N, Q) float

    Returns
    -------
    grad : (F, 3, Q) float64
        ``∇u`` on each face (xyz along axis 1); zero on zero-area faces.
    normal : (F, 3) float64
        Unit normals of the face winding (right-hand rule).
    area : (F,) float64
    """
    v, f = _mesh(vertices, faces)
    uu = np.asarray(u, dtype=np.float64)
    if uu.ndim != 2 or uu.shape[0] != v.shape[0]:
        raise ValueError(f"expected u of shape ({v.shape[0]}, Q), got shape {uu.shape}")
    p = v[f]
    cross = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    dbl = np.linalg.norm(cross, axis=1)
    good = dbl > 1e-14 * max(float(dbl.max(initial=0.0)), 1e-300)
    safe = np.where(good, dbl, 1.0)
    normal = np.where(good[:, None], cross / safe[:, None], 0.0)
    # edge opposite each corner, counter-clockwise; ∇(hat_i) = n × e_i / 2A
    edges = np.stack([p[:, 2] - p[:, 1], p[:, 0] - p[:, 2], p[:, 1] - p[:, 0]], axis=1)
    hat = np.cross(normal[:, None, :], edges) / safe[:, None, None]
    grad = np.einsum("fcx,fcq->fxq", hat, uu[f])
    return grad, normal, 0.5 * dbl * good


def orientation_features(
    vertices: ArrayLike,
    faces: ArrayLike | None,
    evals: ArrayLike,
    evecs: ArrayLike,
    mass: ArrayLike,
    *,
    scales: int = 6,
    smooth: int = 60,
) -> NDArray[np.float64]:
    """Orientation channels ``⟨n, ∇h_i × ∇h_j⟩`` of HKS scale pairs ``i < j``.

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int
        Consistently wound triangles.
    evals : (K,) float
    evecs : (N, K) float
        Mass-orthonormal eigenbasis of the same shape.
    mass : (N,) float
    scales : int
        Number S >= 2 of HKS scales (:func:`lscnn.descriptors.hks_times`).
    smooth : int
        Eigenfunctions of the low-pass projection, 1 <= smooth <= K.

    Returns
    -------
    o : (N, S (S - 1) / 2) float64
        Each channel with unit mass-weighted RMS; ``-o`` on the mirror image.

    Raises
    ------
    OrientationError
        A point cloud, or faces that do not wind consistently.
    """
    v, f = _mesh(vertices, faces)
    ev = np.asarray(evals, dtype=np.float64).ravel()
    phi = np.asarray(evecs, dtype=np.float64)
    m = np.asarray(mass, dtype=np.float64).ravel()
    n = v.shape[0]
    if phi.shape != (n, ev.size) or m.shape != (n,):
        raise ValueError(
            f"expected evecs ({n}, K) and mass ({n},) with K = len(evals) = {ev.size}, got "
            f"evecs {phi.shape} and mass {m.shape}"
        )
    if scales < 2:
        raise ValueError(f"expected scales >= 2, got {scales}")
    if not 1 <= smooth <= ev.size:
        raise ValueError(f"expected 1 <= smooth <= K = {ev.size}, got {smooth}")
    if not winding_consistent(f):
        raise OrientationError(
            "expected consistently wound faces (each edge of two faces traversed once each "
            "way), got neighbouring faces that wind opposite ways: the normals' side is undefined"
        )
    h = hks(ev, phi, hks_times(ev, scales))
    h = h / np.maximum(m @ h, 1e-300)  # scale-free: each HKS over its mean
    grad, normal, area = face_gradients(v, f, h)
    pairs = list(itertools.combinations(range(scales), 2))
    per_face = np.stack(
        [
            np.einsum("fx,fx->f", normal, np.cross(grad[:, :, i], grad[:, :, j])) * area
            for i, j in pairs
        ],
        axis=1,
    )  # (F, C): ∫ over the face
    integ = np.zeros((n, len(pairs)))
    for c in range(3):
        np.add.at(integ, f[:, c], per_face / 3.0)
    # integ is ∫ o · hat_x: its coefficients on φ_k are Φᵀ integ (no mass weight needed)
    low = phi[:, :smooth]
    o = low @ (low.T @ integ)
    rms = np.sqrt(np.maximum(m @ (o * o) / max(float(m.sum()), 1e-300), 0.0))
    o = o / np.maximum(rms, 1e-300)
    return o * orientation_sign(v, f)
