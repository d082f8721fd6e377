"""Repair of a point map by landmark consistency: the parts of a map that disagree with
the rest about distances are matched again from the rest.

A correct map between near-isometric shapes preserves intrinsic distances. Given a map
that is right on most of the shape and sends some regions far away (a limb taken for
another, a region of a partial or noisy shape matched to the wrong end of the body),
:func:`repair_by_landmarks` measures, at every vertex of shape 1, how far its distances
to a set of anchors (farthest-point samples) disagree with the distances of its image to
the anchors' images, drops the anchors that disagree with most vertices (they lie in a
wrong region themselves), and matches the vertices that still disagree again, by nearest
neighbours in the space of distances to the remaining anchors. Distances are biharmonic
(Lipman et al. 2010), computed from the eigenbasis alone: smooth, intrinsic, insensitive
to noise, holes and the mesh, and defined on point clouds as on meshes.

A region mirrored together with its surroundings keeps its distances and is not seen:
only orientation tells a left hand from a right one there.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lscnn.fmap._validate import _basis, _check_k, _p2p
from lscnn.fmap.pointmap import _nearest

__all__ = [
    "biharmonic_embedding",
    "farthest_points",
    "landmark_disagreement",
    "repair_by_landmarks",
]


def biharmonic_embedding(evals: ArrayLike, evecs: ArrayLike, k: int) -> NDArray[np.float64]:
    """Coordinates whose Euclidean distances are biharmonic distances, on ``k`` eigenpairs.

    ``d_B(x, y)² = Σ_i (φ_i(x) - φ_i(y))² / λ_i²`` over the non-zero eigenvalues among the
    first ``k`` (zero ones, one per connected component, carry no distance).

    Parameters
    ----------
    evals : (K,) float
    evecs : (N, K) float
        A-orthonormal.
    k : int

    Returns
    -------
    embedding : (N, k') float64
        ``k'`` the non-zero eigenvalues among the first ``k``.
    """
    k = _check_k(k)
    phi, _ = _basis(evecs, None, k, "")
    lam = np.asarray(evals, dtype=np.float64).ravel()[: phi.shape[1]]
    if lam.shape[0] != phi.shape[1]:
        raise ValueError(f"expected at least {phi.shape[1]} eigenvalues, got {lam.shape[0]}")
    keep = lam > 1e-8 * max(float(np.max(np.abs(lam))), 1e-300)
    return phi[:, keep] / lam[keep]


def farthest_points(points: ArrayLike, n: int) -> NDArray[np.int64]:
    """``n`` farthest-point samples of ``points``, from the point farthest from their mean.

    Parameters
    ----------
    points : (N, D) float
    n : int
        Clamped to ``N``.

    Returns
    -------
    idx : (n,) int64
        Distinct rows, deterministic.
    """
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[0] == 0:
        raise ValueError(f"expected points of shape (N, D) with N >= 1, got shape {p.shape}")
    n = min(_check_k(n, "n"), p.shape[0])
    idx = np.empty(n, dtype=np.int64)
    centred = p - p.mean(axis=0)
    idx[0] = int(np.argmax(np.einsum("ij,ij->i", centred, centred)))
    diff = np.empty_like(p)  # one buffer for every step: fresh (N, D) arrays cost 10x more
    np.subtract(p, p[idx[0]], out=diff)
    d2 = np.einsum("ij,ij->i", diff, diff)
    for i in range(1, n):
        idx[i] = int(np.argmax(d2))
        np.subtract(p, p[idx[i]], out=diff)
        np.minimum(d2, np.einsum("ij,ij->i", diff, diff), out=d2)
    return idx


def _distances(emb: NDArray[np.float64], rows: NDArray[np.int64]) -> NDArray[np.float64]:
    """``(len(rows), N)`` Euclidean distances from ``emb[rows]`` to every row of ``emb``."""
    sq = np.einsum("ij,ij->i", emb, emb)
    d2 = sq[rows][:, None] + sq[None, :] - 2.0 * (emb[rows] @ emb.T)
    return np.sqrt(np.maximum(d2, 0.0))


def _embeddings(
    evals1: ArrayLike, evecs1: ArrayLike, evals2: ArrayLike, evecs2: ArrayLike, k: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Both biharmonic embeddings on ``k`` eigenpairs (clamped), cut to a common width."""
    k = min(k, np.shape(evecs1)[1], np.shape(evecs2)[1])
    e1, e2 = biharmonic_embedding(evals1, evecs1, k), biharmonic_embedding(evals2, evecs2, k)
    width = min(e1.shape[1], e2.shape[1])
    return e1[:, :width], e2[:, :width]


def _disagreement(
    p2p: NDArray[np.int64], e1: NDArray[np.float64], e2: NDArray[np.float64], anchors: int
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], float] | None:
    """``(err (A, N1), d1 (A, N1), d2 (A, N2), scale)`` for the farthest-point anchors of
    shape 1, or None where no distance is defined (see :func:`repair_by_landmarks`)."""
    if e1.shape[1] == 0 or p2p.shape[0] < 2:
        return None
    anc = farthest_points(e1, anchors)
    d1 = _distances(e1, anc)  # (A, N1)
    d2 = _distances(e2, p2p[anc])  # (A, N2), from the anchors' images
    d2_at = d2[:, p2p]  # d2(p(a), p(x))
    pos = d1 > 0
    diam = float(d1.max())
    if not pos.any() or diam <= 0:
        return None
    scale = float(np.median(d2_at[pos] / d1[pos]))
    if not np.isfinite(scale) or scale <= 0:
        return None
    return np.abs(d1 - d2_at / scale) / diam, d1, d2, scale


def landmark_disagreement(
    p2p_12: ArrayLike,
    evals1: ArrayLike,
    evecs1: ArrayLike,
    evals2: ArrayLike,
    evecs2: ArrayLike,
    *,
    k: int = 100,
    anchors: int = 64,
    quantile: float = 0.8,
) -> float:
    """How far a point map is from preserving biharmonic distances, without ground truth.

    The mean over the vertices ``x`` of shape 1 of the ``quantile`` over the anchors
    ``a`` of the disagreement ``e(a, x)`` of :func:`repair_by_landmarks` (all anchors
    kept): 0 for an isometry between isometric shapes, invariant to the shapes' scale
    (distances are compared after the median ratio). A mirror image of an isometric map
    is an isometry too and scores as low.

    Parameters
    ----------
    p2p_12 : (N1,) int
    evals1 : (K1,) float
    evecs1 : (N1, K1) float
    evals2 : (K2,) float
    evecs2 : (N2, K2) float
    k : int
        Eigenpairs of the embeddings (clamped to ``min(K1, K2)``).
    anchors : int
    quantile : float
        In ``(0, 1]``.

    Returns
    -------
    float
        In units of the largest distance from an anchor on shape 1; 0 where no distance
        is defined (a single vertex, or a basis of constant functions only).
    """
    if not 0.0 < quantile <= 1.0:
        raise ValueError(f"expected 0 < quantile <= 1, got {quantile}")
    e1, e2 = _embeddings(evals1, evecs1, evals2, evecs2, k)
    p2p = _p2p(p2p_12, e2.shape[0], "p2p_12", e1.shape[0])
    found = _disagreement(p2p, e1, e2, anchors)
    if found is None:
        return 0.0
    return float(np.quantile(found[0], quantile, axis=0).mean())


def repair_by_landmarks(
    p2p_12: ArrayLike,
    evals1: ArrayLike,
    evecs1: ArrayLike,
    evals2: ArrayLike,
    evecs2: ArrayLike,
    *,
    k: int = 100,
    anchors: int = 64,
    quantile: float = 0.8,
    tol: float = 0.04,
    relative: float = 3.0,
    workers: int = 1,
) -> tuple[NDArray[np.int64], NDArray[np.bool_]]:
    """Match again the vertices whose distances disagree with the rest of the map.

    With biharmonic distances ``d1`` on shape 1 and ``d2`` on shape 2
    (:func:`biharmonic_embedding`, ``k`` eigenpairs), anchors ``a`` the ``anchors``
    farthest points of shape 1 in that embedding, and ``s`` the median of
    ``d2(p(a), p(x)) / d1(a, x)`` (the embeddings' relative scale, 1 between isometric
    unit-area shapes), the disagreement is
    ``e(a, x) = |d1(a, x) - d2(p(a), p(x)) / s| / max d1``.

    * An anchor whose ``quantile`` of ``e(a, ·)`` over the vertices is above 1.5 times
      the median anchor's plus 0.01 is dropped.
    * A vertex whose ``quantile`` of ``e(·, x)`` over the kept anchors is above ``tol``
      and above ``relative`` times the median vertex's is matched again: to the vertex of
      shape 2 whose distances to the kept anchors' images (divided by ``s``) are nearest
      to its own distances to the kept anchors. The relative bound leaves alone maps whose
      disagreement is spread over the whole shape (shapes further from isometric than the
      region sent away: large changes of pose, triangulated point clouds with gaps).

    Parameters
    ----------
    p2p_12 : (N1,) int
        Vertex of shape 2 matched to each vertex of shape 1.
    evals1 : (K1,) float
    evecs1 : (N1, K1) float
    evals2 : (K2,) float
    evecs2 : (N2, K2) float
    k : int
        Eigenpairs of the embeddings (clamped to ``min(K1, K2)``).
    anchors : int
    quantile : float
        In ``(0, 1]``.
    tol : float
        Disagreement above which a vertex is matched again, in units of the largest
        distance from an anchor on shape 1.
    relative : float
        The same, in units of the median vertex's disagreement.
    workers : int
        Threads of the nearest-neighbour search (the result does not depend on it).

    Returns
    -------
    p2p_12 : (N1,) int64
        The repaired map; equal to the input where ``repaired`` is False.
    repaired : (N1,) bool
        The vertices matched again.
    """
    e1, e2 = _embeddings(evals1, evecs1, evals2, evecs2, k)
    p2p = _p2p(p2p_12, e2.shape[0], "p2p_12", e1.shape[0])
    if not 0.0 < quantile <= 1.0 or tol <= 0.0 or relative < 0.0:
        raise ValueError(
            "expected 0 < quantile <= 1, tol > 0 and relative >= 0, got "
            f"{quantile}, {tol}, {relative}"
        )
    unchanged = p2p.copy(), np.zeros(p2p.shape[0], dtype=bool)
    found = _disagreement(p2p, e1, e2, anchors)
    if found is None:
        return unchanged
    err, d1, d2, scale = found
    per_anchor = np.quantile(err, quantile, axis=1)
    kept = per_anchor < 1.5 * float(np.median(per_anchor)) + 0.01
    if kept.sum() < 4:
        return unchanged
    per_vertex = np.quantile(err[kept], quantile, axis=0)
    bad = per_vertex > max(tol, relative * float(np.median(per_vertex)))
    if not bad.any():
        return unchanged
    out = p2p.copy()
    out[bad] = _nearest(
        np.ascontiguousarray(d1[kept][:, bad].T), np.ascontiguousarray(d2[kept].T / scale), workers
    )
    return out, bad
