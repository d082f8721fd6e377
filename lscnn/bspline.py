"""Cubic B-spline bases over a fixed eigenvalue interval (eq. 9 and 21).

The basis has M functions on the interval ``[lo, hi]`` with clamped uniform
knots, so on ``[lo, hi]`` the functions are non-negative and sum to one
(partition of unity). Because the interval is fixed (not stretched to each
shape's own eigenvalues), index m means the same frequency band on every
shape. Every basis function is zero outside ``[lo, hi]``: eigenvalues above
``hi`` contribute nothing.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.interpolate import BSpline

__all__ = ["bspline_basis", "bspline_knots"]


def bspline_knots(m: int, interval: tuple[float, float], degree: int = 3) -> NDArray[np.float64]:
    """Clamped uniform knot vector of ``m + degree + 1`` knots.

    Parameters
    ----------
    m : int
        Number of basis functions, ``m >= degree + 1``.
    interval : (lo, hi)
    """
    lo, hi = float(interval[0]), float(interval[1])
    if not hi > lo:
        raise ValueError(f"expected an interval with hi > lo, got {interval}")
    if m < degree + 1:
        raise ValueError(f"expected at least {degree + 1} basis functions, got {m}")
    inner = np.linspace(lo, hi, m - degree + 1)
    return np.concatenate([np.full(degree, lo), inner, np.full(degree, hi)])


def bspline_basis(
    x: ArrayLike, m: int, interval: tuple[float, float], degree: int = 3
) -> NDArray[np.float64]:
    """Evaluate the M basis functions at the points ``x``.

    Parameters
    ----------
    x : (K,) float
        Usually eigenvalues.
    m : int
        Number of basis functions M.
    interval : (lo, hi)
        Support of the basis; values outside it map to all-zero rows.

    Returns
    -------
    beta : (K, M) float64
        ``beta[k, j] = β_j(x_k)``; rows inside the interval sum to 1.
    """
    xs = np.asarray(x, dtype=np.float64).ravel()
    knots = bspline_knots(m, interval, degree)
    lo, hi = knots[0], knots[-1]
    out = np.zeros((xs.size, m), dtype=np.float64)
    inside = (xs >= lo) & (xs <= hi)
    if inside.any():
        dm = BSpline.design_matrix(xs[inside], knots, degree, extrapolate=False)
        out[inside] = dm.toarray()
    return out
