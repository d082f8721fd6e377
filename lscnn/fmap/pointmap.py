"""Point maps and functional maps, one into the other. :func:`p2p_from_fmap`
matches vertices by nearest neighbours in the spectral embedding,
:func:`fmap_from_p2p` fits the ``A``-weighted least-squares map of a point
map, :func:`nn_correspondence` matches vertices by nearest neighbours in
descriptor space, with the same search (a k-d tree in low dimensions, BLAS
brute force above), and :func:`invert_p2p` turns a map onto a shape into one
from it.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.spatial import cKDTree

from lscnn.fmap._validate import _basis, _check_fmap, _check_k, _matrix, _p2p
from lscnn.fmap.operators import _column_norms

__all__ = ["fmap_from_p2p", "invert_p2p", "map_gap", "nn_correspondence", "p2p_from_fmap"]

#: Nearest neighbours use a k-d tree up to this dimension and brute force above
#: (5000 × 5000 points: the tree is faster at 20 dimensions, 2-7× slower at 30-150).
KDTREE_MAX_DIM = 24


def _nearest(
    queries: NDArray[np.float64], points: NDArray[np.float64], workers: int = 1
) -> NDArray[np.int64]:
    """Index of the nearest row of ``points`` for every row of ``queries``.

    A k-d tree for up to :data:`KDTREE_MAX_DIM` dimensions, chunked brute force
    (BLAS, float32) above, where the tree degenerates into a slower linear scan.
    ``workers`` threads share the queries (the result does not depend on it).
    """
    if points.shape[1] <= KDTREE_MAX_DIM:
        _, idx = cKDTree(points).query(queries, k=1, workers=workers)
        return np.asarray(idx, dtype=np.int64)
    # float32 products: half the memory traffic of the GEMM; spectral embeddings come
    # from float32 storage, so the extra rounding only reorders exact near-ties
    pts32 = np.ascontiguousarray(points, dtype=np.float32)
    q32 = np.ascontiguousarray(queries, dtype=np.float32)
    half = (0.5 * np.einsum("ij,ij->i", points, points)).astype(np.float32)
    out = np.empty(queries.shape[0], dtype=np.int64)
    chunk = max(1, int(2**22 // max(points.shape[0], 1)))

    def block(start: int) -> None:
        # argmin_j |q - p_j|² = argmin_j (|p_j|²/2 - q·p_j), in place on the product
        prod = q32[start : start + chunk] @ pts32.T
        np.subtract(half[None, :], prod, out=prod)
        out[start : start + chunk] = np.argmin(prod, axis=1)

    starts = range(0, queries.shape[0], chunk)
    if workers > 1 and len(starts) > 1:  # BLAS and argmin release the GIL
        with ThreadPoolExecutor(workers, "lscnn-nearest") as ex:
            list(ex.map(block, starts))
    else:
        for start in starts:
            block(start)
    return out


def invert_p2p(p2p_21: ArrayLike, vertices1: ArrayLike) -> NDArray[np.int64]:
    """The map 1 -> 2 of a map 2 -> 1: each vertex of shape 1 takes the vertex of shape 2
    whose image lies nearest to it (Euclidean, in shape 1's coordinates).

    Where ``p2p_21`` is injective, its images map back to where they came from; vertices
    of shape 1 that are no vertex's image (shape 2 covers only a part of shape 1) take the
    vertex whose image is nearest, on the border of the part.

    Parameters
    ----------
    p2p_21 : (N2,) int
        ``p2p_21[j]`` is the vertex of shape 1 matched to vertex ``j`` of shape 2.
    vertices1 : (N1, 3) float

    Returns
    -------
    p2p_12 : (N1,) int64
    """
    v1 = np.asarray(vertices1, dtype=np.float64)
    if v1.ndim != 2 or v1.shape[0] == 0:
        raise ValueError(f"expected vertices1 of shape (N1, d) with N1 >= 1, got {v1.shape}")
    p2p = np.asarray(p2p_21)
    if p2p.ndim != 1 or p2p.size == 0 or not np.issubdtype(p2p.dtype, np.integer):
        raise ValueError(
            f"expected p2p_21 of shape (N2,) int with N2 >= 1, got {p2p.shape} {p2p.dtype}"
        )
    if p2p.min() < 0 or p2p.max() >= v1.shape[0]:
        raise ValueError(f"expected p2p_21 in [0, {v1.shape[0]}), got [{p2p.min()}, {p2p.max()}]")
    _, idx = cKDTree(v1[p2p]).query(v1, k=1)
    return np.asarray(idx, dtype=np.int64)


def p2p_from_fmap(C_12: ArrayLike, evecs1: ArrayLike, evecs2: ArrayLike) -> NDArray[np.int64]:
    """Point map of a functional map: nearest neighbours in the spectral embedding.

    Vertex ``j`` of shape 2 is matched to the vertex ``i`` of shape 1 whose
    row ``Φ1[i]`` is nearest to ``(Φ2 C_12)[j]`` (``Π_21 Φ1 ≈ Φ2 C_12``),
    over the ``k`` leading eigenvectors, ``k`` the size of ``C_12`` (a k-d
    tree for ``k <= 24``, blocked brute force above, which is faster there).

    Parameters
    ----------
    C_12 : (k, k) float
    evecs1 : (N1, K1) float
    evecs2 : (N2, K2) float

    Returns
    -------
    p2p_21 : (N2,) int64
        ``p2p_21[j]`` is the vertex of shape 1 matched to vertex ``j`` of shape 2.
    """
    c = _check_fmap(C_12)
    k = c.shape[0]
    phi1, _ = _basis(evecs1, None, k, "1")
    phi2, _ = _basis(evecs2, None, k, "2")
    return _nearest(phi2 @ c, phi1)


def fmap_from_p2p(
    p2p_21: ArrayLike, evecs1: ArrayLike, evecs2: ArrayLike, mass2: ArrayLike, k: int
) -> NDArray[np.float64]:
    """Functional map of a point map: ``C_12 = Φ2⁺ Π_21 Φ1``.

    ``Φ2⁺ = (Φ2ᵀ A2 Φ2)⁻¹ Φ2ᵀ A2`` is the ``A2``-weighted pseudo-inverse
    (``Φ2ᵀ A2`` for an exactly orthonormal basis).

    Parameters
    ----------
    p2p_21 : (N2,) int
        Vertex of shape 1 matched to each vertex of shape 2.
    evecs1 : (N1, K1) float
    evecs2 : (N2, K2) float
    mass2 : (N2,) float
    k : int

    Returns
    -------
    C_12 : (k, k) float64
    """
    k = _check_k(k)
    phi1, _ = _basis(evecs1, None, k, "1")
    phi2, m2 = _basis(evecs2, mass2, k, "2")
    assert m2 is not None
    p2p = _p2p(p2p_21, phi1.shape[0], "p2p_21", phi2.shape[0])
    return _fmap_from_p2p(p2p, phi1, phi2, m2)


def _fmap_from_p2p(
    p2p_21: NDArray[np.int64],
    phi1: NDArray[np.float64],
    phi2: NDArray[np.float64],
    mass2: NDArray[np.float64],
) -> NDArray[np.float64]:
    weighted = phi2.T * mass2[None, :]  # Φ2ᵀ A2
    return np.asarray(np.linalg.solve(weighted @ phi2, weighted @ phi1[p2p_21]), dtype=np.float64)


def nn_correspondence(
    desc1: ArrayLike,
    desc2: ArrayLike,
    *,
    mass1: ArrayLike | None = None,
    mass2: ArrayLike | None = None,
) -> NDArray[np.int64]:
    """Nearest neighbour in descriptor space (a k-d tree up to
    :data:`KDTREE_MAX_DIM` channels, BLAS brute force above).

    Parameters
    ----------
    desc1 : (N1, Q) float
    desc2 : (N2, Q) float
    mass1, mass2 : (N1,), (N2,) float, optional
        If both are given, every descriptor column is first scaled to unit
        ``A``-norm on its shape (as in :func:`fit_functional_map`).

    Returns
    -------
    p2p_12 : (N1,) int64
        ``p2p_12[i]`` is the vertex of shape 2 nearest to vertex ``i`` of shape 1.
    """
    d1 = _matrix(desc1, "desc1")
    d2 = _matrix(desc2, "desc2")
    if d1.shape[1] != d2.shape[1]:
        raise ValueError(
            f"expected the same number of descriptors on both shapes, got {d1.shape[1]} and "
            f"{d2.shape[1]}"
        )
    if (mass1 is None) != (mass2 is None):
        raise ValueError("expected both mass1 and mass2 or neither, got one")
    if mass1 is not None and mass2 is not None:
        for d, m, name in ((d1, mass1, "1"), (d2, mass2, "2")):
            mm = np.asarray(m, dtype=np.float64)
            if mm.shape != (d.shape[0],):
                raise ValueError(f"expected mass{name} of shape ({d.shape[0]},), got {mm.shape}")
        d1 = d1 / _column_norms(d1, np.asarray(mass1, dtype=np.float64))
        d2 = d2 / _column_norms(d2, np.asarray(mass2, dtype=np.float64))
    return _nearest(d1, d2)


def map_gap(
    p2p_12: ArrayLike,
    other_12: ArrayLike,
    vertices2: ArrayLike,
    mass2: ArrayLike,
    *,
    statistic: str = "median",
) -> float:
    """How far two vertex maps from shape 1 to shape 2 lie apart: the median (or mean)
    over the vertices of shape 1 of the distance between their two images, over
    sqrt(area of 2).

    Parameters
    ----------
    p2p_12, other_12 : (N1,) int
    vertices2 : (N2, 3) float
    mass2 : (N2,) float
        Shape 2's vertex areas (their sum is its area).
    statistic : {"median", "mean"}
        The median ignores a region sent elsewhere by one map if it is under half of
        shape 1's vertices; the mean grows with the region's size and how far it is sent.

    Returns
    -------
    float
        0 where the maps agree; invariant to rigid motion and scale of shape 2.
    """
    if statistic not in ("median", "mean"):
        raise ValueError(f"expected statistic 'median' or 'mean', got {statistic!r}")
    x2 = _matrix(vertices2, "vertices2")
    a = _p2p(p2p_12, x2.shape[0], "p2p_12")
    b = _p2p(other_12, x2.shape[0], "other_12", n_from=a.shape[0])
    m2 = np.asarray(mass2, dtype=np.float64)
    if m2.shape != (x2.shape[0],) or not float(m2.sum()) > 0.0:
        raise ValueError(
            f"expected mass2 of shape ({x2.shape[0]},) and positive sum, got shape {m2.shape} "
            f"and sum {float(m2.sum())!r}"
        )
    dist = np.linalg.norm(x2[a] - x2[b], axis=1)
    middle = np.median(dist) if statistic == "median" else np.mean(dist)
    return float(middle / np.sqrt(m2.sum()))
