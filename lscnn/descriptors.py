"""Spectral point descriptors: HKS, WKS, GPS and geometry vectors (eq. 7–10).

All take the eigenbasis as arrays (``evals : (K,)``, ``evecs : (N, K)``),
compute in float64 and return ``(N, Q)`` float64 (callers store float32).

Default scales (Q = 16)
-----------------------
HKS (Sun et al. 2009)
    ``t`` log-spaced from ``4 ln 10 / λ_K`` to ``4 ln 10 / λ_2`` where
    ``λ_2`` is the first non-zero eigenvalue: the heat at the smallest time
    has decayed by 10⁴ at the highest frequency kept, at the largest time at
    the lowest non-zero one.
WKS (Aubry et al. 2011)
    Energies ``e`` linearly spaced in ``log λ`` from ``log λ_2`` to
    ``log λ_K / 1.02``, variance ``σ = 7 δe`` (δe the energy step), band-pass
    ``τ_e(λ) = exp(-(e - log λ)² / 2σ²)`` normalised by ``Σ_k τ_e(λ_k)``; zero
    eigenvalues are left out (their log is undefined).
GPS (Rustamov 2007)
    ``λ_q^{-1/2} φ_q`` for the first Q eigenpairs with non-zero eigenvalue (a
    shape with c components skips c zero eigenvalues). GPS is defined only up
    to the sign of each eigenvector.
Geometry vectors (Litman & Bronstein 2014)
    ``g_m(x) = Σ_k β_m(λ_k) φ_k(x)²`` with the cubic B-spline basis of
    :mod:`lscnn.bspline` over a fixed interval.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lscnn.bspline import bspline_basis
from lscnn.errors import DegenerateShapeError

__all__ = [
    "geometry_vectors",
    "gps",
    "hks",
    "hks_times",
    "spectral_signature",
    "wks",
    "wks_energies",
    "zero_eigenvalue_tolerance",
]

LN10x4 = 4.0 * np.log(10.0)


def zero_eigenvalue_tolerance(evals: NDArray[np.float64]) -> float:
    """Eigenvalues at or below this count as zero (one per component)."""
    return 1e-6 * max(float(np.max(evals)), 1e-300)


def _nonzero(evals: NDArray[np.float64]) -> NDArray[np.float64]:
    ev = np.asarray(evals, dtype=np.float64)
    nz = ev[ev > zero_eigenvalue_tolerance(ev)]
    if nz.size == 0:
        raise DegenerateShapeError(
            f"expected at least one non-zero eigenvalue, got none of K = {ev.size}: the shape "
            "has at least K connected components (the triangles of an STL file, for example, "
            "share no vertices)"
        )
    return nz


def spectral_signature(evecs: NDArray, transfer: NDArray[np.float64]) -> NDArray[np.float64]:
    """The diagonal of a kernel diagonalised by the eigenbasis (eq. 8).

    Parameters
    ----------
    evecs : (N, K) float
    transfer : (K, Q) float
        ``transfer[k, q] = τ_q(λ_k)``.

    Returns
    -------
    f : (N, Q) float64
        ``f[x, q] = Σ_k τ_q(λ_k) φ_k(x)²``.
    """
    phi = np.asarray(evecs, dtype=np.float64)
    if transfer.shape[0] != phi.shape[1]:
        raise ValueError(
            f"expected transfer with {phi.shape[1]} rows (K), got shape {transfer.shape}"
        )
    return (phi * phi) @ transfer


def hks_times(evals: ArrayLike, q: int = 16) -> NDArray[np.float64]:
    """Default HKS times (Sun et al.): log-spaced in ``[4ln10/λ_K, 4ln10/λ_2]``.

    Returns
    -------
    t : (Q,) float64
    """
    nz = _nonzero(np.asarray(evals))
    return np.geomspace(LN10x4 / nz[-1], LN10x4 / nz[0], q)


def hks(
    evals: ArrayLike, evecs: NDArray, times: ArrayLike | None = None, *, q: int = 16
) -> NDArray[np.float64]:
    """Heat kernel signature ``Σ_k exp(-t λ_k) φ_k(x)²``.

    Parameters
    ----------
    evals : (K,) float
    evecs : (N, K) float
    times : (Q,) float, optional
        Default :func:`hks_times` with ``q`` scales.

    Returns
    -------
    hks : (N, Q) float64
    """
    ev = np.asarray(evals, dtype=np.float64)
    t = hks_times(ev, q) if times is None else np.asarray(times, dtype=np.float64).ravel()
    return spectral_signature(evecs, np.exp(-np.outer(ev, t)))


def wks_energies(evals: ArrayLike, q: int = 16) -> tuple[NDArray[np.float64], float]:
    """Default WKS log-energies and variance (Aubry et al.).

    Returns
    -------
    energies : (Q,) float64
        Log-energies.
    sigma : float
    """
    nz = _nonzero(np.asarray(evals))
    lo, hi = np.log(nz[0]), np.log(nz[-1]) / 1.02
    if hi <= lo:
        hi = np.log(nz[-1])
    e = np.linspace(lo, hi, q)
    step = (hi - lo) / max(q - 1, 1)
    sigma = 7.0 * step if step > 0 else 1.0
    return e, float(sigma)


def wks(
    evals: ArrayLike,
    evecs: NDArray,
    energies: ArrayLike | None = None,
    sigma: float | None = None,
    *,
    q: int = 16,
) -> NDArray[np.float64]:
    """Wave kernel signature with Aubry's normalisation.

    Parameters
    ----------
    evals : (K,) float
    evecs : (N, K) float
    energies : (Q,) float, optional
        Log-energies; default from :func:`wks_energies`.
    sigma : float, optional

    Returns
    -------
    wks : (N, Q) float64
    """
    ev = np.asarray(evals, dtype=np.float64)
    e_def, s_def = wks_energies(ev, q)
    e = e_def if energies is None else np.asarray(energies, dtype=np.float64).ravel()
    s = s_def if sigma is None else float(sigma)
    nonzero = ev > zero_eigenvalue_tolerance(ev)
    log_ev = np.log(np.where(nonzero, ev, 1.0))
    transfer = np.exp(-((e[None, :] - log_ev[:, None]) ** 2) / (2.0 * s * s))
    transfer[~nonzero] = 0.0
    transfer /= transfer.sum(axis=0, keepdims=True)
    return spectral_signature(evecs, transfer)


def gps(evals: ArrayLike, evecs: NDArray, *, q: int = 16) -> NDArray[np.float64]:
    """Global point signature ``(λ_q^{-1/2} φ_q(x))_q`` over non-zero eigenvalues.

    Parameters
    ----------
    evals : (K,) float
    evecs : (N, K) float

    Returns
    -------
    gps : (N, Q) float64
    """
    ev = np.asarray(evals, dtype=np.float64)
    idx = np.flatnonzero(ev > zero_eigenvalue_tolerance(ev))[:q]
    if idx.size < q:
        raise DegenerateShapeError(
            f"expected at least Q = {q} non-zero eigenvalues, got {idx.size} of K = {ev.size} "
            "(each connected component adds a zero eigenvalue)"
        )
    phi = np.asarray(evecs, dtype=np.float64)
    return phi[:, idx] / np.sqrt(ev[idx])


def geometry_vectors(
    evals: ArrayLike, evecs: NDArray, *, m: int = 150, interval: tuple[float, float]
) -> NDArray[np.float64]:
    """Geometry vectors ``g_m(x) = Σ_k β_m(λ_k) φ_k(x)²`` (eq. 10).

    Parameters
    ----------
    evals : (K,) float
    evecs : (N, K) float
    m : int
        Number M of cubic B-spline functions.
    interval : (lo, hi)
        Fixed eigenvalue interval of the basis.

    Returns
    -------
    g : (N, M) float64
    """
    return spectral_signature(evecs, bspline_basis(evals, m, interval))
