"""Eigenbasis of the generalised problem ``W Φ = A Φ Λ``.

:func:`eigenbasis` returns the first K eigenpairs in ascending order with
``λ >= 0`` and ``Φᵀ A Φ = I``, computed in float64.

* Vertices with zero mass and an empty row of ``W`` (isolated mesh
  vertices) are taken out of the problem and get all-zero eigenvector rows.
* A shape with ``c`` connected components has ``c`` zero eigenvalues whose
  eigenvectors are (combinations of) the indicator functions of the
  components; the higher spectra of the components interleave.
* Solver (``method="auto"``): spectrum slicing. ``[0, λ_K]`` is cut into
  slices of about 60 eigenvalues; each slice is solved by shift-invert
  Lanczos (full reorthogonalisation, one sparse ``LDLᵀ`` factorisation of
  ``W - σA`` at the slice centre σ), in the spirit of the band-by-band
  manifold harmonics of Vallet & Lévy (2008). Sylvester's law of inertia on
  the same factorisations counts the eigenvalues below every centre, so a
  missed eigenvalue (an exact multiplicity, say) is detected, not guessed;
  the result is also checked for A-orthonormality and residuals. The slices
  are independent: with ``executor=`` (a process pool) one worker solves
  slices from the top while the calling thread solves them from the bottom.
  Any failed
  check falls back to ARPACK shift-invert around a small negative shift
  (``method="arpack"``; ``W - σA`` is then positive definite), then with a
  larger Krylov space, then a dense solver. Small problems (N <= 2000) use
  the dense solver. If everything fails,
  :class:`~lscnn.errors.EigensolverError` is raised.
* Signs are fixed deterministically: the entry of largest magnitude of every
  eigenvector is positive.
"""

from __future__ import annotations

import logging
import threading
from concurrent.futures import Executor
from typing import Any

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import NDArray

from lscnn.errors import EigensolverError, TooFewVerticesError

__all__ = ["DENSE_MAX_N", "ExecutorBusy", "eigenbasis", "fix_signs"]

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
    cols = np.arange(evecs.shape[1])
    rows = np.ascontiguousarray(evecs.T)  # one eigenvector per contiguous row: fast scans
    hi, lo = np.argmax(rows, axis=1), np.argmin(rows, axis=1)
    top, bottom = evecs[hi, cols], evecs[lo, cols]
    # the entry of largest magnitude is the maximum or the minimum (first one on ties)
    idx = np.where((top > -bottom) | ((top == -bottom) & (hi < lo)), hi, lo)
    signs = np.sign(evecs[idx, cols])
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


class _SliceFailed(Exception):
    """A check of the sliced solver failed; the caller falls back to ARPACK."""


REACH = 1.02
"""A slice has converged when every Ritz value this many half-widths from its centre has."""

SLICE_SIZE = 60
"""Eigenvalues per slice of the sliced solver."""


def _factor(w: sp.csr_matrix, mass: NDArray[np.float64], sigma: float) -> tuple[Any, int]:
    """``LDLᵀ`` of ``W - σA`` (SuperLU, symmetric mode, diagonal pivots) and its inertia.

    Returns the factorisation and the number of eigenvalues below ``sigma``
    (negative pivots, by Sylvester's law of inertia).
    """
    op = (w - sp.diags(sigma * mass)).tocsc()
    try:
        lu = spla.splu(
            op,
            permc_spec="MMD_AT_PLUS_A",
            diag_pivot_thresh=0.0,
            options={"SymmetricMode": True},
        )
    except RuntimeError as exc:  # exactly singular: sigma is an eigenvalue
        raise _SliceFailed(f"factorisation at sigma={sigma:.6g}: {exc}") from exc
    if not np.array_equal(lu.perm_r, lu.perm_c):
        raise _SliceFailed("off-diagonal pivots: inertia unknown")
    d = lu.U.diagonal()
    if not np.all(np.isfinite(d)) or np.any(d == 0):
        raise _SliceFailed(f"singular or non-finite pivots at sigma={sigma:.6g}")
    return lu, int(np.count_nonzero(d < 0))


def _lanczos_slice(
    lu: Any,
    mass: NDArray[np.float64],
    sigma: float,
    lo: float,
    hi: float,
    max_steps: int,
    seed: int,
    tol: float = 1e-9,
    check_every: int = 5,
    first_check: int = 0,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Eigenpairs with ``lo <= λ < hi`` by shift-invert Lanczos around ``sigma``.

    The operator is ``(W - σA)⁻¹ A`` in the A-inner product; its Ritz values
    θ map back to ``λ = σ + 1/θ``. After the three-term recurrence every new
    vector is reorthogonalised against all earlier ones by classical
    Gram-Schmidt, a second time only when the first pass removed most of it
    ("twice is enough"). The slice has converged when every Ritz value within
    the slice's half-width of ``sigma`` (plus 10%) has a residual bound below
    ``tol * |λ|``. A single start vector cannot see more than one copy of an
    exactly multiple eigenvalue; the caller's inertia count catches that.

    Returns
    -------
    evals : (m,) float
        Ascending.
    evecs : (m, N) float
        One eigenvector per row.
    """
    n = mass.shape[0]
    max_steps = min(max_steps, n - 1)
    basis = np.empty((max_steps + 1, n))  # rows: A-orthonormal Lanczos vectors
    q = np.random.default_rng(seed).standard_normal(n)
    basis[0] = q / np.sqrt(q @ (mass * q))
    alpha = np.zeros(max_steps)
    beta = np.zeros(max_steps)
    reach = REACH * max(hi - sigma, sigma - lo)
    for j in range(max_steps):
        z = lu.solve(mass * basis[j])
        alpha[j] = basis[j] @ (mass * z)
        z -= alpha[j] * basis[j]
        if j:
            z -= beta[j - 1] * basis[j - 1]
        done = basis[: j + 1]
        norm0 = np.sqrt(max(z @ (mass * z), 0.0))
        for _ in range(2):
            z -= (done @ (mass * z)) @ done
            norm = np.sqrt(max(z @ (mass * z), 0.0))
            if norm > 0.7 * norm0:
                break
            norm0 = norm
        if not np.isfinite(norm) or norm <= 1e-14 * max(abs(alpha[j]), 1e-300):
            raise _SliceFailed(f"Lanczos breakdown at step {j} (sigma={sigma:.6g})")
        beta[j] = norm
        basis[j + 1] = z / norm
        if j + 1 < max_steps and (j + 1 < first_check or (j + 1) % check_every):
            continue
        theta, s = sla.eigh_tridiagonal(alpha[: j + 1], beta[:j])
        nonzero = np.abs(theta) > 0
        lam = np.full_like(theta, np.inf)
        lam[nonzero] = sigma + 1.0 / theta[nonzero]
        err = np.full_like(theta, np.inf)
        err[nonzero] = np.abs(norm * s[-1, nonzero]) / theta[nonzero] ** 2
        near = np.abs(lam - sigma) <= reach
        if np.any(near) and np.all(err[near] <= tol * np.maximum(np.abs(lam[near]), 1e-300)):
            take = np.flatnonzero((lam >= lo) & (lam < hi))
            take = take[np.argsort(lam[take])]
            return lam[take], s[:, take].T @ done
    raise _SliceFailed(f"slice around sigma={sigma:.6g} did not converge in {max_steps} steps")


def _solve_slice(
    w: sp.csr_matrix,
    mass: NDArray[np.float64],
    centre: float,
    lo: float,
    hi: float,
    expected: float,
    seed: int,
) -> tuple[int, NDArray[np.float64], NDArray[np.float64]]:
    """One slice: the eigenvalues below ``centre`` (inertia) and the eigenpairs in
    ``[lo, hi)``. A module-level function, so that a process pool can run it."""
    lu, n_below = _factor(w, mass, centre)
    lam, vec = _lanczos_slice(
        lu,
        mass,
        centre,
        lo,
        hi,
        max_steps=int(4 * expected + 100),
        seed=seed,
        first_check=int(1.5 * expected),
    )
    return n_below, lam, vec


class ExecutorBusy(RuntimeError):
    """Raised by an executor's ``submit`` to stop taking eigensolver slices: the
    calling thread of :func:`eigenbasis` solves the rest itself."""


def _solve_slices(tasks: list[tuple[Any, ...]], executor: Executor | None) -> list[Any]:
    """:func:`_solve_slice` on every task, in order.

    With an executor, this thread solves slices from the bottom while a helper
    thread hands them from the top to the executor, one at a time: two cores
    busy, and the executor's other workers stay free for other work. An
    executor whose ``submit`` raises :class:`ExecutorBusy` hands the remaining
    slices back to this thread; a failing one (a worker died, it was shut down)
    leaves its slices to this thread too.
    """
    n = len(tasks)
    if executor is None or n < 2:
        return [_solve_slice(*t) for t in tasks]
    results: list[Any] = [None] * n
    lock = threading.Lock()
    ends = [0, n]  # next slice from the bottom, one past the next from the top
    failed: list[BaseException] = []

    def take(bottom: bool) -> int | None:
        with lock:
            if ends[0] >= ends[1]:
                return None
            if bottom:
                ends[0] += 1
                return ends[0] - 1
            ends[1] -= 1
            return ends[1]

    def helper() -> None:
        while (i := take(bottom=False)) is not None:
            try:
                results[i] = executor.submit(_solve_slice, *tasks[i]).result()
            except ExecutorBusy:
                return  # the caller's thread solves slice i and the rest
            except BaseException as exc:  # handed to the caller's thread below
                failed.append(exc)
                return

    thread = threading.Thread(target=helper, name="eigen-slices", daemon=True)
    thread.start()
    try:
        while (i := take(bottom=True)) is not None:
            results[i] = _solve_slice(*tasks[i])
    finally:
        with lock:  # a failed slice here: the helper takes no more
            ends[0] = ends[1]
        thread.join()
    if failed and isinstance(failed[0], _SliceFailed):
        raise failed[0]
    if failed:
        log.warning("slice executor failed (%r); solving its slices here", failed[0])
    for i in range(n):
        if results[i] is None:
            results[i] = _solve_slice(*tasks[i])
    return results


def _sliced(
    w: sp.csr_matrix,
    mass: NDArray[np.float64],
    k: int,
    lower: float,
    executor: Executor | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The first ``k`` eigenpairs by spectrum slicing; raises ``_SliceFailed``.

    ``executor`` (e.g. a process pool) solves the slices side by side.
    """
    # Weyl's law for a surface of area |A|: λ_k ≈ 4πk / |A|; refined by inertia.
    upper = 1.15 * 4.0 * np.pi * (k + 1) / float(mass.sum())
    for _ in range(12):
        _, count = _factor(w, mass, upper)
        if count >= k + 1:
            break
        upper *= 1.25 * (k + 1) / max(count, (k + 1) / 4)
    else:
        raise _SliceFailed(f"no shift with {k + 1} eigenvalues below it found")
    if count > 1.1 * (k + 1):  # too generous: every extra eigenpair costs a slice's share
        tighter = upper * 1.04 * (k + 1) / count
        _, tighter_count = _factor(w, mass, tighter)
        if tighter_count >= k + 1:
            upper, count = tighter, tighter_count
    n_slices = max(1, int(np.ceil(count / SLICE_SIZE)))
    bounds = np.linspace(lower, upper, n_slices + 1)
    centres = 0.5 * (bounds[:-1] + bounds[1:])
    expected = count / n_slices

    tasks = [
        (w, mass, float(centres[i]), float(bounds[i]), float(bounds[i + 1]), expected, i)
        for i in range(n_slices)
    ]
    solved = _solve_slices(tasks, executor)
    below = [0, *(s[0] for s in solved), count]  # at lower, each centre, upper
    evals = [s[1] for s in solved]
    evecs = [s[2] for s in solved]
    checks = np.concatenate([[lower], centres, [upper]])
    every = np.sort(np.concatenate(evals))
    got = np.histogram(every, bins=checks)[0]
    want = np.diff(below)
    if not np.array_equal(got, want):
        raise _SliceFailed(f"inertia counts {want.tolist()} but found {got.tolist()}")
    # slices are disjoint and ascending, each sorted: the first k rows are the answer
    lam_all = np.concatenate(evals)[:k]
    rows = np.empty((k, mass.shape[0]))
    start = 0
    for vec in evecs:
        take = min(vec.shape[0], k - start)
        rows[start : start + take] = vec[:take]
        start += take
        if start == k:
            break
    return lam_all, rows.T


def _gram(evecs: NDArray[np.float64], mass: NDArray[np.float64]) -> NDArray[np.float64]:
    scaled = np.sqrt(mass)[:, None] * evecs
    return scaled.T @ scaled


def _check(
    w: sp.csr_matrix, mass: NDArray[np.float64], evals: NDArray, evecs: NDArray, tol: float
) -> NDArray[np.float64]:
    """``ΦᵀAΦ``, after checking that it is close to I and that the residuals are small.

    Raises ``_SliceFailed`` when either check fails.
    """
    gram = _gram(evecs, mass)
    off = float(np.abs(gram - np.eye(evals.shape[0])).max())
    if off > 1e-6:
        raise _SliceFailed(f"eigenvectors not A-orthonormal (max |ΦᵀAΦ - I| = {off:.2g})")
    # residuals R = WΦ - AΦΛ seen through 4 random ±1 combinations of the columns: a
    # bad column shows in every probe at full size (it could only cancel against
    # another bad column with exactly opposite signs in all four), rounding-level
    # residuals add up to at most K times their size; 4 columns instead of K
    probes = np.random.default_rng(0).choice([-1.0, 1.0], size=(evals.shape[0], 4))
    resid = w @ (evecs @ probes) - mass[:, None] * (evecs @ (evals[:, None] * probes))
    scale = max(float(evals[-1]), 1.0) * float(np.sqrt(mass.max()))
    worst = float(np.abs(resid).max()) / scale
    if worst > tol:
        raise _SliceFailed(f"residual {worst:.2g} over {tol:.2g}")
    return gram


def _orthonormalize(
    evecs: NDArray[np.float64],
    mass: NDArray[np.float64],
    gram: NDArray | None = None,
    tol: float = 1e-10,
) -> NDArray:
    """``Φ`` made A-orthonormal to ``tol`` (``gram``: ``ΦᵀAΦ`` when already known)."""
    if gram is None:
        gram = _gram(evecs, mass)
    if np.abs(gram - np.eye(gram.shape[0])).max() < tol:
        return evecs
    chol = np.linalg.cholesky(0.5 * (gram + gram.T))
    return sla.solve_triangular(chol, evecs.T, lower=True).T


def eigenbasis(
    w: sp.spmatrix,
    mass: NDArray[np.float64],
    k: int,
    *,
    sigma: float | None = None,
    method: str = "auto",
    orthonormal_tol: float = 1e-10,
    executor: Executor | None = None,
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
        Shift for shift-invert, ``< 0``; default ``-0.01 * 4π / sum(mass)``, a
        hundredth of Weyl's estimate of the first non-zero eigenvalue of a
        surface of that area, so that it sits just below zero whatever the
        shape's normalisation (and whatever a few slivers do to the top of
        the spectrum).
    method : {"auto", "sliced", "arpack", "dense"}
        ``auto``: dense for N <= 2000, else sliced with ARPACK as fallback.
        ``sliced`` raises :class:`~lscnn.errors.EigensolverError` instead of
        falling back (for tests and benchmarks).
    orthonormal_tol : float
        ``max |ΦᵀAΦ - I|`` guaranteed; a looser value (1e-7 for float32
        storage, which cannot hold better) can skip a final Cholesky step.
    executor : concurrent.futures.Executor, optional
        Solves spectrum slices (``method`` auto or sliced), one at a time,
        side by side with the calling thread: two cores busy. A process pool
        (one BLAS thread per process) is the one that helps: SuperLU's sparse
        solves do not get faster in threads (measured). Its ``submit`` may
        raise :class:`ExecutorBusy` to hand the remaining slices back. The
        result does not depend on it.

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
    base_sigma = sigma if sigma is not None else -0.01 * 4.0 * np.pi / float(ml.sum())
    if not base_sigma < 0:
        raise ValueError(f"expected a negative shift sigma, got {base_sigma}")

    if method not in ("auto", "sliced", "arpack", "dense"):
        raise ValueError(
            f"expected method in ('auto', 'sliced', 'arpack', 'dense'), got {method!r}"
        )
    attempts: list[str] = []
    result: tuple[NDArray, NDArray] | None = None
    gram: NDArray | None = None
    if method == "dense" or (method == "auto" and n <= DENSE_MAX_N):
        result = _dense(wl, ml, k)
    elif method in ("auto", "sliced"):
        try:
            result = _sliced(wl, ml, k, base_sigma, executor)
            gram = _check(wl, ml, *result, tol=1e-4)  # catches garbage, not rounding
        except _SliceFailed as exc:
            if method == "sliced":
                raise EigensolverError(f"sliced eigensolver failed: {exc}") from exc
            attempts.append(f"sliced: {exc}")
            log.info("sliced eigensolver fell back to ARPACK: %s", exc)
            result = None
    if result is None and method != "dense":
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
    order = np.argsort(evals, kind="stable")
    if not np.array_equal(order, np.arange(order.size)):
        if gram is not None:
            gram = gram[np.ix_(order, order)]
        evals, evecs = evals[order], evecs[:, order]
    # rounding in W - λA is relative to the largest eigenvalue, bounded by max(diag W / mass)
    top = float(np.max(wl.diagonal() / ml))
    tol = max(1e-8 * max(float(evals[-1]), 1.0), 1e-12 * top)
    if evals[0] < -tol:
        raise EigensolverError(f"expected eigenvalues >= 0, got {evals[0]:.3g}")
    # eigenvalues within rounding of zero are zero (one per component); a vertex of tiny
    # mass (a sliver's corner) makes ``top`` huge, so the bound is capped well below the
    # spectrum itself
    zero = min(1e-12 * top, 1e-6 * max(float(evals[-1]), 1.0))
    evals = np.where(evals <= zero, 0.0, evals)
    try:
        evecs = _orthonormalize(evecs, ml, gram, tol=orthonormal_tol)
    except np.linalg.LinAlgError as exc:
        raise EigensolverError(f"eigenvectors are not linearly independent: {exc}") from exc
    evecs = fix_signs(evecs)
    if n == n_all:
        return evals, evecs
    full = np.zeros((n_all, k), dtype=np.float64)
    full[idx] = evecs
    return evals, full
