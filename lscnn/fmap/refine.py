"""Refinement of a functional map by :func:`zoomout` (Melzi et al. 2019), which
alternates point maps and least-squares functional maps while growing the
basis, optionally orthogonal, on a sample of the vertices, and onto a part of shape 1
with a rectangular map (``slope < 1``); :func:`zoomout_p2p` starts it from a point map.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lscnn.fmap._validate import _basis, _check_fmap, _check_k
from lscnn.fmap.pointmap import _nearest, fmap_from_p2p

__all__ = ["zoomout", "zoomout_p2p"]


def zoomout(
    C_12: ArrayLike,
    evecs1: ArrayLike,
    evecs2: ArrayLike,
    mass2: ArrayLike,
    k_end: int,
    *,
    k_start: int | None = None,
    step: int = 1,
    n_samples: int | None = None,
    orthogonal: bool = False,
    slope: float = 1.0,
    seed: int = 0,
    workers: int = 1,
) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """ZoomOut (Melzi et al. 2019): refine a functional map while growing its size.

    Starting from the leading ``k_start × k_start`` block of ``C_12``,
    alternate ``p2p_21 = p2p_from_fmap(C)`` and ``C = Φ2⁺ Π_21 Φ1`` (the
    ``A2``-weighted least-squares fit of :func:`fmap_from_p2p`) on ``k + step``
    eigenvectors until the size reaches ``k_end``. The returned point map
    comes from the final map, on all vertices.

    Parameters
    ----------
    C_12 : (k0, k0) float
    evecs1 : (N1, K1) float
    evecs2 : (N2, K2) float
    mass2 : (N2,) float
    k_end : int
        Final size, ``k_start <= k_end <= min(K1, K2)``.
    k_start : int, optional
        Initial size, ``<= k0``; default ``k0``.
    step : int
        Growth of the basis per iteration (the last step may be shorter).
    n_samples : int, optional
        Run the iterations on this many vertices of shape 2 (drawn at random
        without replacement, with probability proportional to ``mass``),
        matched to all vertices of shape 1; the least-squares fit then
        weights the samples by their mass. ``None`` (default) uses all
        vertices. The final point map always covers every vertex.
    orthogonal : bool
        Replace every re-estimated map by the nearest orthogonal matrix
        (``U Vᵀ`` of its SVD), the functional map of an area-preserving
        correspondence between shapes of equal area. Not in the original
        algorithm (``benchmarks/fmap_faust_r.py`` measures its effect). With
        ``slope < 1``, the nearest matrix with orthonormal rows.
    slope : float
        In (0, 1]: shape 2 is a part of shape 1 covering about this share of its area
        (:func:`lscnn.fmap.spectral_slope`), and at size ``k`` the map is
        ``round(slope * k) × k``, shape 2's basis growing ``slope`` times as fast (as
        ZoomOut does for partial shapes, Melzi et al. 2019). Each vertex of shape 2 is
        then matched in shape 2's basis, to the nearest row of ``Φ1 C_12ᵀ`` (in shape
        1's basis ``Φ2 C_12`` has no component outside its image, and the rows of ``Φ1``
        that have least there would win). 1 (default): the square map, matched by
        ``Φ2 C_12`` against ``Φ1``.
    seed : int
        Seed of the sample draw.
    workers : int
        Threads of the nearest-neighbour searches (the result does not depend on it).

    Returns
    -------
    C_12 : (max(1, round(slope * k_end)), k_end) float64
    p2p_21 : (N2,) int64
        Vertex of shape 1 matched to each vertex of shape 2.
    """
    c = _check_fmap(C_12)
    if isinstance(slope, bool) or not 0.0 < slope <= 1.0:
        raise ValueError(f"expected 0 < slope <= 1, got {slope!r}")
    k0 = c.shape[0] if k_start is None else _check_k(k_start, "k_start")
    k_end = _check_k(k_end, "k_end")
    step = _check_k(step, "step")
    if k0 > c.shape[0]:
        raise ValueError(f"expected k_start <= {c.shape[0]} (size of C_12), got {k0}")
    if k_end < k0:
        raise ValueError(f"expected k_end >= k_start = {k0}, got {k_end}")
    phi1, _ = _basis(evecs1, None, k_end, "1")
    phi2, m2 = _basis(evecs2, mass2, _rows(slope, k_end), "2")
    assert m2 is not None
    full1, full2 = phi1, phi2
    if n_samples is not None:
        n_samples = _check_k(n_samples, "n_samples")
        rng = np.random.default_rng(seed)
        if n_samples < phi2.shape[0]:
            pick = rng.choice(phi2.shape[0], n_samples, replace=False, p=m2 / m2.sum())
            phi2, m2 = phi2[pick], m2[pick]
    weighted = phi2.T * m2[None, :]  # Φ2ᵀ A2, (rows at k_end, n2)
    gram = weighted @ phi2
    c = c[: _rows(slope, k0), :k0]
    k = k0
    while k < k_end:
        p2p = _matched(c, phi1, phi2, slope, workers)
        k = min(k + step, k_end)
        rows = _rows(slope, k)
        fitted = np.linalg.solve(gram[:rows, :rows], weighted[:rows] @ phi1[p2p, :k])
        c = np.asarray(fitted, np.float64)
        if orthogonal:
            u, _, vt = np.linalg.svd(c, full_matrices=False)
            c = u @ vt
    return c, _matched(c, full1, full2, slope, workers)


def _rows(slope: float, k: int) -> int:
    """Rows of the map at size ``k`` onto a part of slope ``slope``."""
    return k if slope == 1.0 else max(1, round(slope * k))


def _matched(
    c: NDArray[np.float64],
    phi1: NDArray[np.float64],
    phi2: NDArray[np.float64],
    slope: float,
    workers: int,
) -> NDArray[np.int64]:
    """``p2p_21`` of the ``(rows, k)`` map ``c`` (see :func:`zoomout`'s ``slope``)."""
    rows, k = c.shape
    if slope == 1.0:
        return _nearest(phi2[:, :k] @ c, phi1[:, :k], workers)
    return _nearest(phi2[:, :rows], phi1[:, :k] @ c.T, workers)


def zoomout_p2p(
    p2p_21: ArrayLike,
    evecs1: ArrayLike,
    evecs2: ArrayLike,
    mass2: ArrayLike,
    k_start: int,
    k_end: int,
    *,
    step: int = 1,
    n_samples: int | None = None,
    orthogonal: bool = False,
    slope: float = 1.0,
    workers: int = 1,
) -> NDArray[np.int64]:
    """ZoomOut started from a point map: its least-squares functional map on ``k_start``
    eigenvectors (:func:`fmap_from_p2p`), refined by :func:`zoomout` up to ``k_end``.

    Parameters
    ----------
    p2p_21 : (N2,) int
        Vertex of shape 1 matched to each vertex of shape 2.
    evecs1 : (N1, K1) float
    evecs2 : (N2, K2) float
    mass2 : (N2,) float
    k_start, k_end : int
        ``k_start <= k_end <= min(K1, K2)``.
    step, n_samples, orthogonal, slope, workers
        As for :func:`zoomout`.

    Returns
    -------
    p2p_21 : (N2,) int64
        The refined map.
    """
    c = fmap_from_p2p(p2p_21, evecs1, evecs2, mass2, _check_k(k_start, "k_start"))
    return zoomout(
        c, evecs1, evecs2, mass2, k_end,
        step=step, n_samples=n_samples, orthogonal=orthogonal, slope=slope, workers=workers,
    )[1]  # fmt: skip
