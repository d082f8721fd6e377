"""The functional-map energy and its solver. :func:`fit_functional_map`
minimises descriptor preservation, Laplacian commutativity, commutativity
with the multiplication and orientation operators and a soft orthogonality
penalty (the quadratic part exactly, by per-row systems, a dense Cholesky
solve or conjugate gradients, then the whole energy with L-BFGS);
:func:`functional_map_energy` evaluates its terms for a given map.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from lscnn.fmap._validate import _basis, _check_fmap, _check_k, _evals, _matrix
from lscnn.fmap.operators import descriptor_coefficients, multiplication_operators

__all__ = ["fit_functional_map", "functional_map_energy"]

# the package's logger, not ``__name__``: records keep the name ``lscnn.fmap``
log = logging.getLogger("lscnn.fmap")

#: Above this basis size the orientation-aware fit uses conjugate gradients
#: instead of a dense ``k² × k²`` Cholesky solve.
DENSE_SOLVE_MAX_K = 60


@dataclass(frozen=True)
class _Commutator:
    """Term ``weight · Σ_p ||C O1_p - O2_p C||²``."""

    name: str
    o1: NDArray[np.float64]  # (P, k, k)
    o2: NDArray[np.float64]  # (P, k, k)
    weight: float  # already divided by P


@dataclass(frozen=True)
class _Problem:
    a: NDArray[np.float64]  # (k, Q) descriptor coefficients of shape 1
    b: NDArray[np.float64]  # (k, Q) of shape 2
    lap: NDArray[np.float64]  # (k, k) normalised (λ2_i - λ1_j)²
    w_desc: float  # already divided by Q
    w_lap: float
    terms: tuple[_Commutator, ...]
    w_orth: float = 0.0


def _unit_ops(ops: ArrayLike, k: int, name: str) -> NDArray[np.float64]:
    o = np.asarray(ops, dtype=np.float64)
    if o.ndim != 3 or o.shape[1] != o.shape[2] or o.shape[1] < k:
        raise ValueError(
            f"expected {name} of shape (P, k', k') with k' >= k = {k}, got shape {o.shape}"
        )
    o = o[:, :k, :k]
    norms = np.linalg.norm(o, axis=(1, 2))
    return o / np.where(norms > 0, norms, 1.0)[:, None, None]


def _commutator(
    name: str, ops: tuple[ArrayLike, ArrayLike], k: int, weight: float, sign: float
) -> _Commutator:
    if len(ops) != 2:
        raise ValueError(f"expected {name} = (ops1, ops2), got {len(ops)} items")
    o1 = _unit_ops(ops[0], k, f"{name}[0]")
    o2 = _unit_ops(ops[1], k, f"{name}[1]")
    if o1.shape[0] != o2.shape[0]:
        raise ValueError(
            f"expected as many {name} on both shapes, got {o1.shape[0]} and {o2.shape[0]}"
        )
    return _Commutator(name, o1, sign * o2, weight / max(o1.shape[0], 1))


def _problem(
    evals1: ArrayLike,
    evecs1: ArrayLike,
    mass1: ArrayLike,
    desc1: ArrayLike,
    evals2: ArrayLike,
    evecs2: ArrayLike,
    mass2: ArrayLike,
    desc2: ArrayLike,
    k: int,
    w_desc: float,
    w_lap: float,
    w_mult: float,
    w_orient: float,
    w_orth: float,
    orient_ops: tuple[ArrayLike, ArrayLike] | None,
    orient_reversing: bool,
) -> _Problem:
    k = _check_k(k)
    weights = {
        "w_desc": w_desc, "w_lap": w_lap, "w_mult": w_mult, "w_orient": w_orient, "w_orth": w_orth
    }  # fmt: skip
    for name, w in weights.items():
        if not np.isfinite(w) or w < 0:
            raise ValueError(f"expected {name} >= 0, got {w}")
    ev1, ev2 = _evals(evals1, k, "1"), _evals(evals2, k, "2")
    phi1, m1 = _basis(evecs1, mass1, k, "1")
    phi2, m2 = _basis(evecs2, mass2, k, "2")
    assert m1 is not None and m2 is not None
    f1 = _matrix(desc1, "desc1", rows=phi1.shape[0])
    f2 = _matrix(desc2, "desc2", rows=phi2.shape[0])
    a = descriptor_coefficients(phi1, m1, f1, k)
    b = descriptor_coefficients(phi2, m2, f2, k)
    if a.shape[1] != b.shape[1]:
        raise ValueError(
            f"expected the same number of descriptors on both shapes, got {a.shape[1] - 1} and "
            f"{b.shape[1] - 1}"
        )
    lap = (ev2[:, None] - ev1[None, :]) ** 2
    scale = float(np.linalg.norm(lap))
    lap = lap / scale if scale > 0 else lap
    terms = []
    if w_mult > 0 and a.shape[1] > 1:
        mult = (
            multiplication_operators(phi1, m1, f1, k),
            multiplication_operators(phi2, m2, f2, k),
        )
        terms.append(_commutator("mult_ops", mult, k, w_mult, 1.0))
    if orient_ops is not None and w_orient > 0:
        sign = -1.0 if orient_reversing else 1.0
        terms.append(_commutator("orient_ops", orient_ops, k, w_orient, sign))
    return _Problem(a, b, lap, w_desc / a.shape[1], float(w_lap), tuple(terms), float(w_orth))


def _energy(pb: _Problem, c: NDArray[np.float64]) -> dict[str, float]:
    out = {
        "desc": pb.w_desc * float(np.sum((c @ pb.a - pb.b) ** 2)),
        "lap": pb.w_lap * float(np.sum(pb.lap * c * c)),
        "mult": 0.0,
        "orient": 0.0,
        "orth": pb.w_orth * float(np.sum((c.T @ c - np.eye(c.shape[0])) ** 2)),
    }
    for t in pb.terms:
        res = c[None] @ t.o1 - t.o2 @ c[None]
        out[t.name.removesuffix("_ops")] = t.weight * float(np.sum(res**2))
    out["total"] = sum(out.values())
    return out


def _solve(pb: _Problem) -> NDArray[np.float64]:
    """Minimise the quadratic part in closed form, then the full energy with L-BFGS."""
    k = pb.a.shape[0]
    gram = pb.w_desc * (pb.a @ pb.a.T)  # (k, k)
    rhs = pb.w_desc * (pb.b @ pb.a.T)  # row i: A b_i
    diag = pb.w_lap * pb.lap
    hess: Callable[[NDArray[np.float64]], NDArray[np.float64]]
    if not pb.terms:
        # decoupled rows: (w A Aᵀ + w_lap diag(lap[i])) c_i = w A b_i
        systems = gram[None] + diag[:, None, :] * np.eye(k)[None]
        c = np.asarray(np.linalg.solve(systems, rhs[:, :, None])[:, :, 0], dtype=np.float64)

        def hess(x: NDArray[np.float64]) -> NDArray[np.float64]:
            return (x.reshape(k, k) @ gram + diag * x.reshape(k, k)).ravel()

    else:
        # residual vec(C O1 - O2 C) = (I ⊗ O1ᵀ - O2 ⊗ I) vec(C) in row-major vec, so the
        # normal equations hold I ⊗ Σ O1 O1ᵀ + Σ O2ᵀ O2 ⊗ I - Σ (O2 ⊗ O1 + O2ᵀ ⊗ O1ᵀ)
        right = gram + sum(t.weight * np.einsum("pij,pkj->ik", t.o1, t.o1) for t in pb.terms)
        left = np.asarray(sum(t.weight * np.einsum("pji,pjk->ik", t.o2, t.o2) for t in pb.terms))
        if k <= DENSE_SOLVE_MAX_K:
            h = _dense_hessian(pb, right, left, diag)
            try:
                x = sla.solve(h, rhs.ravel(), assume_a="pos")
            except (np.linalg.LinAlgError, sla.LinAlgError):
                x = sla.lstsq(h, rhs.ravel())[0]
            c = x.reshape(k, k)

            def hess(x: NDArray[np.float64]) -> NDArray[np.float64]:
                return h @ x

        else:
            hess = _operator_hessian(pb, right, left, diag)
            c = _solve_cg(pb, hess, rhs)
    if pb.w_orth > 0:
        c = _minimize_with_orth(c, hess, rhs, pb.w_orth)
    return c


def _dense_hessian(
    pb: _Problem,
    right: NDArray[np.float64],
    left: NDArray[np.float64],
    diag: NDArray[np.float64],
) -> NDArray[np.float64]:
    k = right.shape[0]
    cross = np.zeros((k * k, k * k))
    for t in pb.terms:
        prod = t.o2.reshape(-1, k * k).T @ t.o1.reshape(-1, k * k)  # [(i, j), (k, l)]
        cross += t.weight * prod.reshape(k, k, k, k).transpose(0, 2, 1, 3).reshape(k * k, k * k)
    eye = np.eye(k)
    h = np.kron(eye, right) + np.kron(left, eye) - cross - cross.T
    h[np.diag_indices_from(h)] += diag.ravel()
    return h


def _operator_hessian(
    pb: _Problem,
    right: NDArray[np.float64],
    left: NDArray[np.float64],
    diag: NDArray[np.float64],
) -> Callable[[NDArray[np.float64]], NDArray[np.float64]]:
    k = right.shape[0]
    pairs = [
        (t.weight, t.o1, t.o2, t.o1.transpose(0, 2, 1), t.o2.transpose(0, 2, 1)) for t in pb.terms
    ]

    def apply(x: NDArray[np.float64]) -> NDArray[np.float64]:
        c = x.reshape(k, k)
        out = c @ right + left @ c + diag * c
        for w, o1, o2, o1t, o2t in pairs:
            out -= w * ((o2t @ c[None] @ o1).sum(axis=0) + (o2 @ c[None] @ o1t).sum(axis=0))
        return out.ravel()

    return apply


def _solve_cg(
    pb: _Problem,
    hess: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    rhs: NDArray[np.float64],
) -> NDArray[np.float64]:
    import scipy.sparse.linalg as spla

    k = rhs.shape[0]
    op = spla.LinearOperator((k * k, k * k), matvec=hess, dtype=np.float64)
    x0 = _solve(_Problem(pb.a, pb.b, pb.lap, pb.w_desc, pb.w_lap, ()))
    x, info = spla.cg(op, rhs.ravel(), x0=x0.ravel(), rtol=1e-10, maxiter=20 * k)
    if info != 0:
        log.warning("fmap CG solve did not converge (info=%d)", info)
    return np.asarray(x).reshape(k, k)


def _minimize_with_orth(
    c0: NDArray[np.float64],
    hess: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    rhs: NDArray[np.float64],
    w_orth: float,
) -> NDArray[np.float64]:
    """L-BFGS on ``xᵀHx - 2 rhsᵀx + w_orth ||CᵀC - I||²`` (the energy up to a constant)."""
    from scipy.optimize import minimize

    k = c0.shape[0]
    eye = np.eye(k)
    r = rhs.ravel()

    def fun(x: NDArray[np.float64]) -> tuple[float, NDArray[np.float64]]:
        c = x.reshape(k, k)
        hx = hess(x)
        gap = c.T @ c - eye
        value = float(x @ hx - 2.0 * r @ x + w_orth * np.sum(gap * gap))
        grad = 2.0 * (hx - r) + 4.0 * w_orth * (c @ gap).ravel()
        return value, grad

    res = minimize(fun, c0.ravel(), jac=True, method="L-BFGS-B", options={"maxiter": 1000})
    if not res.success:
        log.debug("fmap L-BFGS stopped: %s", res.message)
    return np.asarray(res.x).reshape(k, k)


def fit_functional_map(
    evals1: ArrayLike,
    evecs1: ArrayLike,
    mass1: ArrayLike,
    desc1: ArrayLike,
    evals2: ArrayLike,
    evecs2: ArrayLike,
    mass2: ArrayLike,
    desc2: ArrayLike,
    *,
    k: int = 30,
    w_desc: float = 1.0,
    w_lap: float = 0.1,
    w_mult: float = 1.0,
    w_orient: float = 0.3,
    w_orth: float = 0.1,
    orient_ops: tuple[ArrayLike, ArrayLike] | None = None,
    orient_reversing: bool = False,
) -> NDArray[np.float64]:
    """Functional map ``C_12`` fitted to descriptors.

    Minimises

    ``E(C) = w_desc/(Q+1) Σ_q ||C a_q - b_q||²
    + w_lap Σ_ij D_ij C_ij²
    + w_mult/Q Σ_q ||C M1_q - M2_q C||²
    + w_orient/P Σ_p ||C O1_p - O2_p C||²
    + w_orth ||CᵀC - I||²``

    where

    * ``a_q = Φ1ᵀ A1 f1_q``, ``b_q = Φ2ᵀ A2 f2_q`` are the coefficients of the
      descriptors, centred and scaled to unit ``A``-norm on their shape, plus
      the unit constant function (:func:`descriptor_coefficients`);
    * ``D_ij = (λ2_i - λ1_j)²`` divided by its Frobenius norm (Laplacian
      commutativity ``||C Λ1 - Λ2 C||²``, scale-free);
    * ``M_q`` are the descriptors' multiplication operators
      (:func:`multiplication_operators`) and ``O_p`` the orientation operators
      (:func:`orientation_operators`), each divided by its Frobenius norm.

    All terms but the last are quadratic. Their minimiser is computed
    exactly: without operator terms the problem decouples into ``k`` systems
    of size ``k`` (one per row of ``C``); with them one SPD system of size
    ``k²`` is solved (dense Cholesky for ``k <= 60``, conjugate gradients
    above). With ``w_orth > 0``, L-BFGS then minimises the full energy from
    there. The orthogonality penalty (an area-preserving map between shapes
    of equal area has an orthogonal functional map) keeps the least-squares
    fit from shrinking the map where the descriptors say little
    (``benchmarks/fmap_faust_r.py`` measures its effect).

    Parameters
    ----------
    evals1 : (K1,) float
    evecs1 : (N1, K1) float
    mass1 : (N1,) float
    desc1 : (N1, Q) float
    evals2 : (K2,) float
    evecs2 : (N2, K2) float
    mass2 : (N2,) float
    desc2 : (N2, Q) float
        Descriptor ``q`` of shape 2 must correspond to descriptor ``q`` of shape 1.
    k : int
        Basis size on both shapes, ``k <= min(K1, K2)``.
    w_desc, w_lap, w_mult, w_orient, w_orth : float
        Non-negative weights (defaults chosen on FAUST_r training pairs with
        20 WKS descriptors). ``w_orient`` is used only with ``orient_ops``.
    orient_ops : ((P, k1, k1), (P, k2, k2)) arrays, optional
        Orientation operators of shape 1 and 2 with ``k1, k2 >= k`` (the
        leading ``k × k`` blocks are used); ``None`` skips the term.
    orient_reversing : bool
        Ask for an orientation-reversing map (``C O1 = -O2 C``) instead.

    Returns
    -------
    C_12 : (k, k) float64
        Maps coefficients on shape 1 to coefficients on shape 2.
    """
    pb = _problem(
        evals1, evecs1, mass1, desc1, evals2, evecs2, mass2, desc2,
        k, w_desc, w_lap, w_mult, w_orient, w_orth, orient_ops, orient_reversing,
    )  # fmt: skip
    return _solve(pb)


def functional_map_energy(
    C_12: ArrayLike,
    evals1: ArrayLike,
    evecs1: ArrayLike,
    mass1: ArrayLike,
    desc1: ArrayLike,
    evals2: ArrayLike,
    evecs2: ArrayLike,
    mass2: ArrayLike,
    desc2: ArrayLike,
    *,
    w_desc: float = 1.0,
    w_lap: float = 0.1,
    w_mult: float = 1.0,
    w_orient: float = 0.3,
    w_orth: float = 0.1,
    orient_ops: tuple[ArrayLike, ArrayLike] | None = None,
    orient_reversing: bool = False,
) -> dict[str, float]:
    """The terms of the energy that :func:`fit_functional_map` minimises.

    ``k`` is the size of ``C_12``; the other arguments are as there.

    Returns
    -------
    energy : dict
        ``desc``, ``lap``, ``mult``, ``orient`` (weighted terms) and their ``total``.
    """
    c = _check_fmap(C_12)
    pb = _problem(
        evals1, evecs1, mass1, desc1, evals2, evecs2, mass2, desc2,
        c.shape[0], w_desc, w_lap, w_mult, w_orient, w_orth, orient_ops, orient_reversing,
    )  # fmt: skip
    return _energy(pb, c)
