"""Eigenbasis of the generalised problem ``W Φ = A Φ Λ``.

:func:`eigenbasis` returns the first K eigenpairs in ascending order with
``λ >= 0`` and ``Φᵀ A Φ = I``, computed in float64.

* Vertices with zero mass and an empty row of ``W`` (isolated mesh
  vertices) are taken out of the problem and get all-zero eigenvector rows.
* A shape with ``c`` connected components has ``c`` zero eigenvalues whose
  eigenvectors are (combinations of) the indicator functions of the
  components; the higher spectra of the components interleave.
* Solver: ARPACK shift-invert around a small negative shift (``W - σA`` is
  then positive definite, so its factorisation is stable). On failure the
  shift is moved and the Krylov space enlarged; small problems (N <= 2000)
  and the last resort use a dense solver. If everything fails,
  :class:`~lscnn.errors.EigensolverError` is raised.
* Signs are fixed deterministically: the entry of largest magnitude of every
  eigenvector is positive.
"""

from __future__ import annotations

import logging

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import NDArray

from lscnn.errors import EigensolverError, TooFewVerticesError

__all__ = ["DENSE_MAX_N", "eigenbasis", "fix_signs"]

log = logging.getLogger(__name__)

DENSE_MAX_N = 2000


def fix_signs(evecs: NDArray[np.float64]) -> NDArray[np.float64]:
    """Flip each column so that its entry of largest magnitude is positive.

    Parameters
    ----------
    evecs : (N, K) float

    Returns
    -------
    evecs : (N, K) float
        A new array.
    """
    idx = np.argmax(np.abs(evecs), axis=0)
    signs = np.sign(evecs[idx, np.arange(evecs.shape[1])])
    signs[signs == 0] = 1.0
    return evecs * signs


def _dense(w: sp.spmatrix, mass: NDArray[np.float64], k: int) -> tuple[NDArray, NDArray]:
    evals, evecs = sla.eigh(w.toarray(), np.diag(mass), subset_by_index=(0, k - 1))
    return evals, evecs


def _arpack(
    w: sp.spmatrix, mass: NDArray[np.float64], k: int, sigma: float, ncv: int | None
) -> tuple[NDArray, NDArray]:
    n = w.shape[0]
    a = sp.diags(mass).tocsc()
    op = (w - sigma * a).tocsc()
    lu = spla.splu(op)
    op_inv = spla.LinearOperator((n, n), matvec=lu.solve, dtype=np.float64)
    v0 = np.ones(n) / np.sqrt(n)  # deterministic start vector
    evals, evecs = spla.eigsh(
        w.tocsc(), k=k, M=a, sigma=sigma, which="LM", OPinv=op_inv, v0=v0, ncv=ncv, tol=0
    )
    return evals, evecs


def _orthonormalize(evecs: NDArray[np.float64], mass: NDArray[np.float64]) -> NDArray:
    gram = evecs.T @ (mass[:, None] * evecs)
    chol = np.linalg.cholesky(0.5 * (gram + gram.T))
    return np.linalg.solve(chol, evecs.T).T


def eigenbasis(
    w: sp.spmatrix,
    mass: NDArray[np.float64],
    k: int,
    *,
    sigma: float | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The first ``k`` eigenpairs of ``W Φ = diag(mass) Φ Λ``.

    Parameters
    ----------
    w : (N, N) sparse, symmetric positive semi-definite
    mass : (N,) float, >= 0
    k : int
        Number of eigenpairs, ``1 <= k <= N - 1`` (counted on the vertices
        with positive mass).
    sigma : float, optional
        Shift for shift-invert; default ``-1e-2 * mean(diag(W) / mass)`` scaled
        so that it sits just below zero whatever the shape's normalisation.

    Returns
    -------
    evals : (K,) float64
        Ascending, ``>= 0``.
    evecs : (N, K) float64
        A-orthonormal columns; zero rows on zero-mass vertices.

    Raises
    ------
    TooFewVerticesError
        ``k`` is not below the number of vertices with positive mass.
    EigensolverError
        No solver converged.
    """
    w = sp.csr_matrix(w, dtype=np.float64)
    mass = np.asarray(mass, dtype=np.float64)
    n_all = mass.shape[0]
    if w.shape != (n_all, n_all):
        raise ValueError(f"expected W of shape ({n_all}, {n_all}) to match mass, got {w.shape}")
    live = mass > 0
    if not live.all():
        dead_rows = np.asarray(abs(w[~live]).sum(axis=1)).ravel()
        if np.any(dead_rows > 0):
            raise EigensolverError(
                "expected zero stiffness rows on zero-mass vertices, got "
                f"{int(np.count_nonzero(dead_rows))} coupled zero-mass vertices"
            )
    idx = np.flatnonzero(live)
    n = idx.size
    if k < 1 or k > n - 1:
        raise TooFewVerticesError(
            f"expected at least K + 1 = {k + 1} vertices with positive area for K = {k} "
            f"eigenpairs, got {n}"
        )
    wl = w[idx][:, idx]
    ml = mass[idx]
    scale = float(np.mean(wl.diagonal() / ml))
    if not np.isfinite(scale) or scale <= 0:
        raise EigensolverError(f"expected a positive operator scale, got {scale}")
    base_sigma = sigma if sigma is not None else -1e-3 * scale

    attempts: list[str] = []
    result: tuple[NDArray, NDArray] | None = None
    if n <= DENSE_MAX_N:
        result = _dense(wl, ml, k)
    else:
        for shift, ncv in ((base_sigma, None), (10 * base_sigma, min(n, 4 * k + 1))):
            try:
                result = _arpack(wl, ml, k, shift, ncv)
                break
            except (spla.ArpackNoConvergence, RuntimeError, ValueError) as exc:
                attempts.append(f"arpack(sigma={shift:.3g}): {exc}")
                log.warning("eigensolver attempt failed: %s", attempts[-1])
        if result is None and n <= 4 * DENSE_MAX_N:
            try:
                result = _dense(wl, ml, k)
            except (np.linalg.LinAlgError, ValueError) as exc:
                attempts.append(f"dense: {exc}")
    if result is None:
        raise EigensolverError("eigensolver failed: " + "; ".join(attempts))

    evals, evecs = result
    if not (np.all(np.isfinite(evals)) and np.all(np.isfinite(evecs))):
        raise EigensolverError("eigensolver returned non-finite values")
    order = np.argsort(evals)
    evals, evecs = evals[order], evecs[:, order]
    tol = 1e-8 * max(float(evals[-1]), 1.0)
    if evals[0] < -tol:
        raise EigensolverError(f"expected eigenvalues >= 0, got {evals[0]:.3g}")
    evals = np.maximum(evals, 0.0)
    try:
        evecs = _orthonormalize(evecs, ml)
    except np.linalg.LinAlgError as exc:
        raise EigensolverError(f"eigenvectors are not linearly independent: {exc}") from exc
    evecs = fix_signs(evecs)
    full = np.zeros((n_all, k), dtype=np.float64)
    full[idx] = evecs
    return evals, full
