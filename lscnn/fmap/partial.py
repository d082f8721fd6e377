"""Parts: how much of one shape another covers, read from their functional map.

With unit-area spectra (:class:`~lscnn.spectrum.SpectralShape`), a shape 2 that is a
part of shape 1, covering a share ``r`` of its area, is scaled up by ``1/r`` in area, so
its eigenvalues are ``r`` times those of the band of shape 1 they correspond to (Weyl's
law): the functional map ``C_12`` of a correct map has a *slanted* diagonal of slope
``r`` (Rodolà et al., "Partial functional correspondence", 2017), where complete shapes
have a diagonal one. :func:`spectral_slope` measures that slope (in eigenfunction indices,
:func:`index_slope`, which tells a part from a complete shape of another build, whose
eigenvalues differ but not its diagonal, and in eigenvalues);
:func:`lscnn.fmap.zoomout` with ``slope < 1`` refines a map onto a part with a
rectangular functional map that follows it (as ZoomOut does for partial shapes, Melzi et al. 2019).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lscnn.fmap._validate import _evals, _p2p

#: :func:`covered_share` counts a vertex of shape 2 as covered within this many times the
#: spacing of the map's image points (1.2–1.4 read the share of validation parts with a
#: mean error of -0.04 to +0.02; 1.35 is unbiased there).
REACH = 1.35

__all__ = ["covered_share", "image_region", "index_slope", "spectral_slope"]


def spectral_slope(
    C_12: ArrayLike,
    evals1: ArrayLike,
    evals2: ArrayLike,
    *,
    columns: int = 40,
    quantile: float = 0.5,
) -> float:
    """Slope of a functional map's diagonal: 1 between complete shapes, below 1 where shape
    2 is a part of shape 1, above 1 where shape 1 is a part of shape 2.

    For each eigenfunction ``j`` of shape 1 (``3 <= j < columns``), its image ``C_12[:, j]``
    reaches the ``quantile`` of its energy at eigenfunction ``i`` of shape 2; the slope is
    the median of ``λ2[i] / λ1[j]``, except where :func:`index_slope` (the median of
    ``i / j``) is exactly 1, the map keeping its diagonal: there it is 1.

    The index slope tells a part from a whole: complete bodies of another build have
    unit-area eigenvalues that differ by up to 14% in these bands and a diagonal map, so the
    eigenvalue slope alone measures 0.87–1.14 on complete FAUST_r validation pairs of two
    subjects, where the index slope is 1 on 103 of 104 complete validation pairs (clean,
    noisy, decimated, holed; one subject or two; the other, decimated, 1.027). On parts the
    eigenvalues measure the share of the area more finely (a median of real ratios, not of
    integer ones); both lean towards 1 (a restricted eigenfunction of shape 1 spreads over
    higher bands of the part, whose cut is not a boundary of the function). Sources cut by a
    plane to 75% of their vertices measure 0.79–1.03 (22 of 26 below 0.95), targets so cut
    0.91–1.33 (``python -m benchmarks.part_slopes``, ``benchmarks/results/val/part_slopes.json``).

    Parameters
    ----------
    C_12 : (k2, k1) float
        Transports coefficients from shape 1 to shape 2, e.g. ``fmap_from_p2p(p2p_21,
        ...)``.
    evals1 : (K1,) float
        ``K1 >= k1``; unit-area spectra.
    evals2 : (K2,) float
        ``K2 >= k2``.
    columns : int
        Columns of ``C_12`` read, ``4 <= columns <= k1``.
    quantile : float
        In (0, 1).

    Returns
    -------
    float
    """
    rows = _landing_rows(C_12, columns, quantile)
    k2, k1 = np.shape(C_12)
    l1, l2 = _evals(evals1, k1, "1"), _evals(evals2, k2, "2")
    if np.any(l1[3:columns] <= 0):
        raise ValueError("expected positive evals1 beyond the third")
    if _by_index(rows, columns) == 1.0:  # the diagonal kept
        return 1.0
    return float(np.median(l2[rows] / l1[3:columns]))


def index_slope(C_12: ArrayLike, *, columns: int = 40, quantile: float = 0.5) -> float:
    """Slope of a functional map's diagonal in eigenfunction indices: 1 between complete
    shapes, below 1 where shape 2 is a part of shape 1, above 1 where shape 1 is a part of
    shape 2.

    For each eigenfunction ``j`` of shape 1 (``3 <= j < columns``), its image ``C_12[:, j]``
    reaches the ``quantile`` of its energy at eigenfunction ``i`` of shape 2; the slope is
    the median of ``i / j``, exactly 1 where most columns land on the diagonal. The first
    three columns are skipped (the constant function and the two lowest, whose ratios are
    the noisiest). :func:`spectral_slope` says how the two readings combine.

    Parameters
    ----------
    C_12 : (k2, k1) float
    columns : int
        Columns of ``C_12`` read, ``4 <= columns <= k1``.
    quantile : float
        In (0, 1).

    Returns
    -------
    float
    """
    return _by_index(_landing_rows(C_12, columns, quantile), columns)


def _by_index(rows: NDArray[np.int64], columns: int) -> float:
    """Median of ``rows[j - 3] / j`` over ``3 <= j < columns``: :func:`index_slope`."""
    return float(np.median(rows / np.arange(3, columns)))


def _landing_rows(C_12: ArrayLike, columns: int, quantile: float) -> NDArray[np.int64]:
    """For columns ``3 <= j < columns`` of ``C_12``, the row at which the column reaches the
    ``quantile`` of its energy."""
    c = np.asarray(C_12, dtype=np.float64)
    if c.ndim != 2 or not np.all(np.isfinite(c)):
        raise ValueError(f"expected C_12 of shape (k2, k1) with finite values, got {c.shape}")
    k2, k1 = c.shape
    if isinstance(columns, bool) or not 4 <= columns <= k1:
        raise ValueError(f"expected 4 <= columns <= k1 = {k1}, got {columns!r}")
    if not 0.0 < quantile < 1.0:
        raise ValueError(f"expected 0 < quantile < 1, got {quantile!r}")
    energy = c[:, 3:columns] ** 2
    total = energy.sum(axis=0)
    if np.any(total <= 0):
        raise ValueError("expected non-zero columns of C_12 beyond the third")
    cum = np.cumsum(energy, axis=0) / total[None, :]
    return np.asarray(np.minimum((cum < quantile).sum(axis=0), k2 - 1), dtype=np.int64)


def covered_share(
    p2p_12: ArrayLike, vertices2: ArrayLike, mass2: ArrayLike, *, reach: float = REACH
) -> float:
    """Share of shape 2's area that a vertex map from shape 1 lands on.

    A vertex of shape 2 is covered where an image point (a vertex some vertex of shape 1
    maps to) lies within ``reach`` spacings of it; the share is the covered mass over the
    total. The spacing is shape 2's (the mean distance of a vertex to its nearest neighbour) where
    the image is as dense as shape 2, and grows as the square root of the thinning
    otherwise, the image taken to cover the share being measured (one fixed-point step).
    A map from a part of shape 2 lands on about the part's share of the area whether it
    lands right or on a mirror image of it, as long as it is spread over the part; a map
    that folds onto a smaller region reads less. On the service's first maps of the
    validation sources cut to 75% of their vertices (74–84% of the area; 14 FAUST_r pairs
    of two subjects, 10 SCAPE_r pairs, right or wrong), it reads the share with a mean
    error of +0.005 and -0.002 (standard deviations 0.036 and 0.024, at most 0.068); the
    reach :data:`REACH` was chosen there.

    Parameters
    ----------
    p2p_12 : (N1,) int
        Vertex of shape 2 for every vertex of shape 1.
    vertices2 : (N2, 3) float
    mass2 : (N2,) float
        Lumped areas of shape 2 (any positive scale).
    reach : float
        Positive.

    Returns
    -------
    float
        In [0, 1].
    """
    from scipy.spatial import cKDTree

    v2 = np.asarray(vertices2, dtype=np.float64)
    m2 = np.asarray(mass2, dtype=np.float64)
    if v2.ndim != 2 or v2.shape[1] != 3 or len(v2) < 2:
        raise ValueError(f"expected vertices2 of shape (N2 >= 2, 3), got {v2.shape}")
    if m2.shape != (len(v2),) or np.any(m2 < 0) or m2.sum() <= 0:
        raise ValueError(f"expected non-negative mass2 of shape ({len(v2)},), got {m2.shape}")
    p2p = _p2p(p2p_12, len(v2), "p2p_12")
    if not reach > 0:
        raise ValueError(f"expected reach > 0, got {reach!r}")
    spacing = float(cKDTree(v2).query(v2, k=2)[0][:, 1].mean())
    image = np.unique(p2p)
    dist = cKDTree(v2[image]).query(v2)[0]
    total = float(m2.sum())
    share = float(m2[dist <= reach * spacing].sum()) / total
    thinning = share * len(v2) / len(image)  # shape 2's vertices per image point, on the share
    if thinning > 1.0:
        share = float(m2[dist <= reach * spacing * np.sqrt(thinning)].sum()) / total
    return share


def image_region(
    p2p_12: ArrayLike, vertices2: ArrayLike, faces2: ArrayLike, *, reach: float
) -> NDArray[np.bool_]:
    """The vertices of shape 2 that a vertex map from shape 1 lands near.

    A vertex of shape 2 is in the region where an image point (a vertex some vertex of
    shape 1 maps to) lies within ``reach`` times the square root of shape 2's area, or
    within twice the median spacing of the image points where those are sparser (a
    coarse shape 1 onto a fine shape 2), so that a map spread over a part of shape 2
    marks that part without gaps. Invariant to rigid motion and scale of shape 2.

    Parameters
    ----------
    p2p_12 : (N1,) int
        Vertex of shape 2 for every vertex of shape 1.
    vertices2 : (N2, 3) float
    faces2 : (F2, 3) int
        Shape 2's triangles (its area).
    reach : float
        Positive, in units of ``sqrt(area)``.

    Returns
    -------
    (N2,) bool
    """
    from scipy.spatial import cKDTree

    from lscnn.shape import face_areas

    v2 = np.asarray(vertices2, dtype=np.float64)
    if v2.ndim != 2 or v2.shape[1] != 3 or len(v2) < 2:
        raise ValueError(f"expected vertices2 of shape (N2 >= 2, 3), got {v2.shape}")
    f2 = np.asarray(faces2)
    if f2.ndim != 2 or f2.shape[1] != 3 or len(f2) == 0 or not np.issubdtype(f2.dtype, np.integer):
        raise ValueError(f"expected faces2 of shape (F2 >= 1, 3) int, got {f2.shape} {f2.dtype}")
    if f2.min() < 0 or f2.max() >= len(v2):
        raise ValueError(f"expected faces2 in [0, {len(v2)}), got [{f2.min()}, {f2.max()}]")
    p2p = _p2p(p2p_12, len(v2), "p2p_12")
    if not reach > 0:
        raise ValueError(f"expected reach > 0, got {reach!r}")
    area = float(face_areas(v2, f2.astype(np.int64)).sum())
    if not area > 0:
        raise ValueError("expected faces2 of positive area, got none")
    image = v2[np.unique(p2p)]
    tree = cKDTree(image)
    radius = reach * np.sqrt(area)
    if len(image) > 1:
        radius = max(radius, 2.0 * float(np.median(tree.query(image, k=2)[0][:, 1])))
    return np.asarray(tree.query(v2)[0] <= radius, dtype=bool)
