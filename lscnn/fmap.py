"""Dense correspondence from descriptors through a functional map.

A functional map (Ovsjanikov et al. 2012) is a small matrix that transports
functions between two shapes written in their Laplace–Beltrami eigenbases.
:func:`fit_functional_map` fits one to descriptors: descriptor preservation,
Laplacian commutativity, commutativity with the descriptors' multiplication
operators (Nogneng & Ovsjanikov 2017), for triangle meshes the
orientation-preserving term of Ren, Poulenard, Wonka & Ovsjanikov
(SIGGRAPH Asia 2018), and a soft orthogonality penalty ``||CᵀC - I||²``.
:func:`zoomout` (Melzi et al. 2019) refines it while growing the basis and
:func:`p2p_from_fmap` turns it into a vertex-to-vertex map;
:func:`fmap_correspondence` runs the whole pipeline.

The orthogonality penalty and the orthogonal ZoomOut assume that both
shapes have the same total area (an area-preserving map then has an
orthogonal functional map), as with the unit-area spectra of
:class:`~lscnn.spectrum.SpectralShape`. On FAUST_r they lower the mean
geodesic error of the pipeline several times (``benchmarks/fmap_faust_r.py``).

Conventions
-----------
Shape ``s`` (1 or 2) has eigenvalues ``evals_s : (K_s,)``, ``A``-orthonormal
eigenvectors ``evecs_s : (N_s, K_s)`` (``Φ_sᵀ A_s Φ_s = I``) and lumped
masses ``mass_s : (N_s,)`` (``A_s = diag(mass_s)``), e.g. from
:class:`lscnn.spectrum.SpectralShape`. Only the first ``k`` eigenpairs are used.

``C_12 : (k, k)``
    Transports spectral coefficients from shape 1 to shape 2: the function
    ``Φ1 a`` on shape 1 corresponds to ``Φ2 (C_12 a)`` on shape 2 (the
    convention of Ovsjanikov et al. and pyFM).
``p2p_21 : (N_2,) int``
    ``p2p_21[j]`` is the vertex of shape 1 matched to vertex ``j`` of shape 2.

A point map transports functions the *other* way, by pull-back: ``p2p_21``
sends ``f`` on shape 1 to ``f[p2p_21]`` on shape 2. So ``C_12`` and
``p2p_21`` describe the same correspondence: :func:`fmap_from_p2p` turns
``p2p_21`` into ``C_12 = Φ2⁺ Π_21 Φ1`` and :func:`p2p_from_fmap` turns
``C_12`` back into ``p2p_21``. To get ``p2p_12`` fit ``C_21`` (swap the
shapes' roles), which is what :func:`fmap_correspondence` does.

Orientation
-----------
The orientation operator of a function ``f`` is ``g ↦ ⟨n × ∇f, ∇g⟩``, with
``n`` the unit face normal given by the face winding (right-hand rule). A
correspondence between consistently oriented meshes (e.g. both with
outward-pointing normals) that preserves orientation commutes with it; a
mirror map (orientation-reversing, like a left–right flip of a human body)
anti-commutes with it. The term needs triangle meshes: for point clouds it
is skipped. Reflecting a mesh without reversing its face winding also flips
its normals, so the map between a mesh and such a copy counts as
orientation-preserving; reverse the winding (``faces[:, ::-1]``) to keep
normals outward.

Everything is computed in float64.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray
from scipy.spatial import cKDTree

__all__ = [
    "SpectralBasis",
    "descriptor_coefficients",
    "fit_functional_map",
    "fmap_correspondence",
    "fmap_from_p2p",
    "functional_map_energy",
    "multiplication_operators",
    "nn_correspondence",
    "normalize_descriptors",
    "orientation_operators",
    "p2p_from_fmap",
    "wks_bands",
    "zoomout",
]

log = logging.getLogger(__name__)

#: Nearest neighbours use a k-d tree up to this dimension and brute force above
#: (5000 × 5000 points: the tree is faster at 20 dimensions, 2-7× slower at 30-150).
KDTREE_MAX_DIM = 24

#: Above this basis size the orientation-aware fit uses conjugate gradients
#: instead of a dense ``k² × k²`` Cholesky solve.
DENSE_SOLVE_MAX_K = 60


class SpectralBasis(Protocol):
    """Anything with an eigenbasis: :class:`~lscnn.spectrum.SpectralShape`,
    :class:`~lscnn.spectrum.Spectrum` or a simple namespace."""

    @property
    def evals(self) -> NDArray: ...

    @property
    def evecs(self) -> NDArray: ...

    @property
    def mass(self) -> NDArray: ...


# --------------------------------------------------------------------------- validation


def _matrix(x: ArrayLike, name: str, *, rows: int | None = None) -> NDArray[np.float64]:
    a = np.asarray(x, dtype=np.float64)
    if a.ndim == 1 and rows is not None and a.shape[0] == rows:
        a = a[:, None]
    if a.ndim != 2:
        want = "(N, Q)" if rows is None else f"({rows}, Q)"
        raise ValueError(f"expected {name} of shape {want}, got shape {a.shape}")
    if rows is not None and a.shape[0] != rows:
        raise ValueError(f"expected {name} with {rows} rows, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"expected finite values in {name}, got NaN or inf")
    return a


def _basis(
    evecs: ArrayLike, mass: ArrayLike | None, k: int, name: str
) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
    phi = np.asarray(evecs, dtype=np.float64)
    if phi.ndim != 2:
        raise ValueError(f"expected evecs{name} of shape (N, K), got shape {phi.shape}")
    if not 1 <= k <= phi.shape[1]:
        raise ValueError(
            f"expected 1 <= k <= K = {phi.shape[1]} (columns of evecs{name}), got k = {k}"
        )
    m = None
    if mass is not None:
        m = np.asarray(mass, dtype=np.float64)
        if m.shape != (phi.shape[0],):
            raise ValueError(f"expected mass{name} of shape ({phi.shape[0]},), got shape {m.shape}")
        if np.any(m < 0) or not np.all(np.isfinite(m)) or m.sum() <= 0:
            raise ValueError(f"expected finite non-negative mass{name} with positive sum")
    return phi[:, :k], m


def _evals(evals: ArrayLike, k: int, name: str) -> NDArray[np.float64]:
    ev = np.asarray(evals, dtype=np.float64)
    if ev.ndim != 1 or ev.shape[0] < k:
        raise ValueError(
            f"expected evals{name} of shape (K,) with k <= K, got k = {k} and shape {ev.shape}"
        )
    return ev[:k]


def _check_k(k: int, name: str = "k") -> int:
    if isinstance(k, bool) or not isinstance(k, int | np.integer) or k < 1:
        raise ValueError(f"expected {name} to be a positive int, got {k!r}")
    return int(k)


def _check_fmap(c: ArrayLike) -> NDArray[np.float64]:
    cm = np.asarray(c, dtype=np.float64)
    if cm.ndim != 2 or cm.shape[0] != cm.shape[1]:
        raise ValueError(f"expected a square functional map of shape (k, k), got {cm.shape}")
    return cm


# --------------------------------------------------------------------------- descriptors


def _column_norms(f: NDArray[np.float64], mass: NDArray[np.float64]) -> NDArray[np.float64]:
    norms = np.sqrt(mass @ (f * f))
    return np.where(norms > 0, norms, 1.0)


def normalize_descriptors(mass: ArrayLike, desc: ArrayLike) -> NDArray[np.float64]:
    """Centre every descriptor column and scale it to unit ``A``-norm.

    ``f ↦ (f - f̄) / ||f - f̄||_A`` with ``f̄ = Σ mass f / Σ mass`` and
    ``||g||_A² = Σ mass g²``. Most spectral descriptors (HKS, WKS) are
    positive functions whose mean dwarfs their variation; centring keeps the
    variation, which is what identifies points. Constant columns become zero.

    Parameters
    ----------
    mass : (N,) float
    desc : (N, Q) float

    Returns
    -------
    desc : (N, Q) float64
    """
    m = np.asarray(mass, dtype=np.float64)
    if m.ndim != 1:
        raise ValueError(f"expected mass of shape (N,), got shape {m.shape}")
    f = _matrix(desc, "desc", rows=m.shape[0])
    raw = _column_norms(f, m)
    f = f - (m @ f) / m.sum()
    norms = _column_norms(f, m)
    constant = norms <= 1e-10 * raw
    f[:, constant] = 0.0
    return f / np.where(constant, 1.0, norms)


def descriptor_coefficients(
    evecs: ArrayLike, mass: ArrayLike, desc: ArrayLike, k: int
) -> NDArray[np.float64]:
    """Spectral coefficients ``Φᵀ A f`` of the descriptors, as used in the fit.

    The descriptors are normalised by :func:`normalize_descriptors`, and the
    constant function of unit ``A``-norm is appended as a last column (so the
    fit also maps constants to constants, which centring took out).

    Parameters
    ----------
    evecs : (N, K) float
        A-orthonormal eigenvectors.
    mass : (N,) float
    desc : (N, Q) float
    k : int
        Number of eigenvectors used.

    Returns
    -------
    coef : (k, Q + 1) float64
    """
    k = _check_k(k)
    phi, m = _basis(evecs, mass, k, "")
    assert m is not None
    f = normalize_descriptors(m, _matrix(desc, "desc", rows=phi.shape[0]))
    f = np.column_stack([f, np.full(f.shape[0], 1.0 / np.sqrt(m.sum()))])
    return phi.T @ (m[:, None] * f)


def multiplication_operators(
    evecs: ArrayLike, mass: ArrayLike, desc: ArrayLike, k: int
) -> NDArray[np.float64]:
    """Multiplication operators ``g ↦ f g`` of the descriptors, reduced.

    ``D_f = Φᵀ A diag(f) Φ`` for the descriptors normalised by
    :func:`normalize_descriptors` (centring changes ``D_f`` by a multiple of
    the identity, which commutes with every map). A map that preserves
    ``f`` commutes with ``D_f`` (Nogneng & Ovsjanikov 2017).

    Parameters
    ----------
    evecs : (N, K) float
    mass : (N,) float
    desc : (N, Q) float
    k : int

    Returns
    -------
    ops : (Q, k, k) float64
        Symmetric.
    """
    k = _check_k(k)
    phi, m = _basis(evecs, mass, k, "")
    assert m is not None
    f = normalize_descriptors(m, _matrix(desc, "desc", rows=phi.shape[0]))
    weighted = phi * m[:, None]
    return np.stack([weighted.T @ (f[:, q, None] * phi) for q in range(f.shape[1])])


def orientation_operators(
    vertices: ArrayLike, faces: ArrayLike, evecs: ArrayLike, desc: ArrayLike, k: int
) -> NDArray[np.float64]:
    """Orientation operators of the descriptors, reduced into the eigenbasis.

    For each descriptor ``f`` the operator ``g ↦ ⟨n × ∇f, ∇g⟩`` (per face,
    ``n`` the unit normal of the face winding, gradients of the piecewise
    linear interpolants), reduced as

    ``O_f[a, b] = Σ_t area_t · mean_{i ∈ t} φ_a(i) · ⟨n_t × ∇f_t, ∇φ_b,t⟩``,

    the discretisation of ``∫ φ_a ⟨n × ∇f, ∇φ_b⟩ dA`` (equal to
    ``Φᵀ A O Φ`` with the operator averaged to vertices with barycentric
    area weights). On a closed mesh ``O_f`` is antisymmetric. The result is
    invariant to uniform scaling of ``vertices`` at fixed ``evecs``, linear in
    ``f``, and the operators of a sub-basis are the leading ``k' × k'``
    blocks. Zero-area faces are ignored.

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int
    evecs : (N, K) float
    desc : (N, Q) float
    k : int

    Returns
    -------
    ops : (Q, k, k) float64
    """
    k = _check_k(k)
    v = _matrix(vertices, "vertices")
    if v.shape[1] != 3:
        raise ValueError(f"expected vertices of shape (N, 3), got shape {v.shape}")
    f = np.asarray(faces)
    if f.ndim != 2 or f.shape[1] != 3 or f.shape[0] == 0:
        raise ValueError(f"expected faces of shape (F, 3) with F >= 1, got shape {f.shape}")
    if not np.issubdtype(f.dtype, np.integer) or f.min() < 0 or f.max() >= v.shape[0]:
        raise ValueError(f"expected integer face indices in [0, {v.shape[0]}), got other values")
    f = f.astype(np.int64)
    phi, _ = _basis(evecs, None, k, "")
    if phi.shape[0] != v.shape[0]:
        raise ValueError(
            f"expected evecs with {v.shape[0]} rows (one per vertex), got shape {phi.shape}"
        )
    d = _matrix(desc, "desc", rows=v.shape[0])

    p = v[f]  # (F, 3 corners, 3 xyz)
    cross = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    dbl = np.linalg.norm(cross, axis=1)  # twice the area
    good = dbl > 1e-14 * max(float(dbl.max()), 1e-300)
    p, f, cross, dbl = p[good], f[good], cross[good], dbl[good]
    normal = cross / dbl[:, None]
    # edge opposite each corner, counter-clockwise: e_i = p_{i+2} - p_{i+1}
    edges = np.stack([p[:, 2] - p[:, 1], p[:, 0] - p[:, 2], p[:, 1] - p[:, 0]], axis=1)
    edges /= dbl[:, None, None]
    # ∇(hat_i) = n × e_i / 2A and n × ∇(hat_i) = -e_i / 2A
    hat_grad = np.cross(normal[:, None, :], edges)  # (F, 3 corners, 3 xyz)
    phi_f = phi[f]  # (F, 3 corners, k)
    grad_phi = np.matmul(hat_grad.transpose(0, 2, 1), phi_f)  # (F, 3 xyz, k)
    rot_grad_f = -np.matmul(edges.transpose(0, 2, 1), d[f])  # (F, 3 xyz, Q)
    weighted_mean_phi = (0.5 * dbl / 3.0)[:, None] * phi_f.sum(axis=1)  # (F, k)
    n_faces, q = grad_phi.shape[0], d.shape[1]
    ops = np.empty((q, k, k))
    chunk = max(1, int(2e7 // (n_faces * k)))
    for start in range(0, q, chunk):
        sl = slice(start, min(q, start + chunk))
        # inner[t, q, b] = <n × ∇f_q, ∇φ_b> on face t; then one GEMM over the faces
        inner = np.matmul(rot_grad_f[:, :, sl].transpose(0, 2, 1), grad_phi)  # (F, q, k)
        red = weighted_mean_phi.T @ inner.reshape(n_faces, -1)  # (k, q * k)
        ops[sl] = red.reshape(k, -1, k).transpose(1, 0, 2)
    return ops


# --------------------------------------------------------------------------- fitting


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
    fit from shrinking the map where the descriptors say little: on FAUST_r
    it lowers the error of the fitted map about three times.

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


# --------------------------------------------------------------------------- point maps


def _nearest(queries: NDArray[np.float64], points: NDArray[np.float64]) -> NDArray[np.int64]:
    """Index of the nearest row of ``points`` for every row of ``queries``.

    A k-d tree for up to :data:`KDTREE_MAX_DIM` dimensions, chunked brute force
    (BLAS, float32) above, where the tree degenerates into a slower linear scan.
    """
    if points.shape[1] <= KDTREE_MAX_DIM:
        _, idx = cKDTree(points).query(queries, k=1)
        return np.asarray(idx, dtype=np.int64)
    # float32 products: half the memory traffic of the GEMM; spectral embeddings come
    # from float32 storage, so the extra rounding only reorders exact near-ties
    pts32 = np.ascontiguousarray(points, dtype=np.float32)
    q32 = np.ascontiguousarray(queries, dtype=np.float32)
    half = (0.5 * np.einsum("ij,ij->i", points, points)).astype(np.float32)
    out = np.empty(queries.shape[0], dtype=np.int64)
    chunk = max(1, int(2**22 // max(points.shape[0], 1)))
    for start in range(0, queries.shape[0], chunk):
        # argmin_j |q - p_j|² = argmin_j (|p_j|²/2 - q·p_j), in place on the product
        prod = q32[start : start + chunk] @ pts32.T
        np.subtract(half[None, :], prod, out=prod)
        out[start : start + chunk] = np.argmin(prod, axis=1)
    return out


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
    p2p = _check_p2p(p2p_21, phi2.shape[0], phi1.shape[0], "p2p_21")
    return _fmap_from_p2p(p2p, phi1, phi2, m2)


def _fmap_from_p2p(
    p2p_21: NDArray[np.int64],
    phi1: NDArray[np.float64],
    phi2: NDArray[np.float64],
    mass2: NDArray[np.float64],
) -> NDArray[np.float64]:
    weighted = phi2.T * mass2[None, :]  # Φ2ᵀ A2
    return np.asarray(np.linalg.solve(weighted @ phi2, weighted @ phi1[p2p_21]), dtype=np.float64)


def _check_p2p(p2p: ArrayLike, n_from: int, n_to: int, name: str) -> NDArray[np.int64]:
    a = np.asarray(p2p)
    if a.shape != (n_from,) or not np.issubdtype(a.dtype, np.integer):
        raise ValueError(f"expected {name} of shape ({n_from},) int, got {a.shape} {a.dtype}")
    if a.size and (a.min() < 0 or a.max() >= n_to):
        raise ValueError(f"expected {name} values in [0, {n_to}), got [{a.min()}, {a.max()}]")
    return a.astype(np.int64)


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
    seed: int = 0,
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
        algorithm; on FAUST_r it lowers the error markedly (see
        ``benchmarks/fmap_faust_r.py``).
    seed : int
        Seed of the sample draw.

    Returns
    -------
    C_12 : (k_end, k_end) float64
    p2p_21 : (N2,) int64
        Vertex of shape 1 matched to each vertex of shape 2.
    """
    c = _check_fmap(C_12)
    k0 = c.shape[0] if k_start is None else _check_k(k_start, "k_start")
    k_end = _check_k(k_end, "k_end")
    step = _check_k(step, "step")
    if k0 > c.shape[0]:
        raise ValueError(f"expected k_start <= {c.shape[0]} (size of C_12), got {k0}")
    if k_end < k0:
        raise ValueError(f"expected k_end >= k_start = {k0}, got {k_end}")
    phi1, _ = _basis(evecs1, None, k_end, "1")
    phi2, m2 = _basis(evecs2, mass2, k_end, "2")
    assert m2 is not None
    full1, full2 = phi1, phi2
    if n_samples is not None:
        n_samples = _check_k(n_samples, "n_samples")
        rng = np.random.default_rng(seed)
        if n_samples < phi2.shape[0]:
            pick = rng.choice(phi2.shape[0], n_samples, replace=False, p=m2 / m2.sum())
            phi2, m2 = phi2[pick], m2[pick]
    weighted = phi2.T * m2[None, :]  # Φ2ᵀ A2, (k_end, n2)
    gram = weighted @ phi2
    c = c[:k0, :k0]
    k = k0
    while k < k_end:
        p2p = _nearest(phi2[:, :k] @ c, phi1[:, :k])
        k = min(k + step, k_end)
        c = np.asarray(np.linalg.solve(gram[:k, :k], weighted[:k] @ phi1[p2p, :k]), np.float64)
        if orthogonal:
            u, _, vt = np.linalg.svd(c)
            c = u @ vt
    return c, _nearest(full2 @ c, full1)


# --------------------------------------------------------------------------- one shot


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


def _geometry(
    spec: SpectralBasis, vertices: ArrayLike | None, faces: ArrayLike | None
) -> tuple[ArrayLike | None, ArrayLike | None]:
    if vertices is None and faces is None:
        shape = getattr(spec, "shape", None)
        vertices, faces = getattr(shape, "vertices", None), getattr(shape, "faces", None)
    if faces is not None and np.asarray(faces).size == 0:
        faces = None
    return vertices, faces


def fmap_correspondence(
    spec1: SpectralBasis,
    desc1: ArrayLike,
    spec2: SpectralBasis,
    desc2: ArrayLike,
    *,
    vertices1: ArrayLike | None = None,
    faces1: ArrayLike | None = None,
    vertices2: ArrayLike | None = None,
    faces2: ArrayLike | None = None,
    k_init: int = 30,
    k_final: int = 100,
    step: int = 10,
    n_samples: int | None = 1000,
    orthogonal: bool = True,
    orientation: bool = True,
    orient_reversing: bool = False,
    w_desc: float = 1.0,
    w_lap: float = 0.1,
    w_mult: float = 1.0,
    w_orient: float = 0.3,
    w_orth: float = 0.1,
) -> NDArray[np.int64]:
    """Vertex map from descriptors: functional map, ZoomOut, nearest neighbours.

    Fits ``C_21`` (:func:`fit_functional_map` with shape 2 as the source) on
    ``k_init`` eigenvectors, refines it with :func:`zoomout` up to
    ``k_final`` and returns the point map that goes with it.

    Parameters
    ----------
    spec1, spec2 : SpectralBasis
        Objects with ``evals (K,)``, ``evecs (N, K)`` (A-orthonormal) and
        ``mass (N,)``: a :class:`~lscnn.spectrum.SpectralShape`, a
        :class:`~lscnn.spectrum.Spectrum`, or any namespace.
    desc1 : (N1, Q) float
    desc2 : (N2, Q) float
    vertices1, faces1, vertices2, faces2 : arrays, optional
        Triangle meshes for the orientation term. If neither is given for a
        shape, ``spec.shape.vertices`` / ``spec.shape.faces`` are used when
        present (as on a ``SpectralShape``). Without faces on both shapes
        (point clouds) the orientation term is skipped.
    k_init, k_final : int
        Basis size of the fit and at the end of ZoomOut (``k_final = k_init``
        skips ZoomOut). Both are clamped to the eigenpairs available on both
        shapes.
    step : int
        ZoomOut basis growth per iteration.
    n_samples : int, optional
        Vertices of shape 1 sampled inside ZoomOut (:func:`zoomout` runs with
        the shapes' roles swapped, to produce ``p2p_12``); ``None``: all.
    orthogonal : bool
        Orthogonal ZoomOut (see :func:`zoomout`); assumes shapes of equal
        area, as with area-normalised spectra.
    orientation : bool
        Use the orientation-preserving term (meshes only).
    orient_reversing : bool
        Look for an orientation-reversing map instead (e.g. a left–right flip).
    w_desc, w_lap, w_mult, w_orient, w_orth : float
        Weights of :func:`fit_functional_map`.

    Returns
    -------
    p2p_12 : (N1,) int64
        ``p2p_12[i]`` is the vertex of shape 2 matched to vertex ``i`` of shape 1.
    """
    k_init = _check_k(k_init, "k_init")
    k_final = _check_k(k_final, "k_final")
    if k_final < k_init:
        raise ValueError(f"expected k_final >= k_init = {k_init}, got {k_final}")
    available = min(np.shape(spec1.evecs)[-1], np.shape(spec2.evecs)[-1])
    if k_final > available:
        log.info("k_final %d clamped to the %d eigenpairs available", k_final, available)
        k_final, k_init = available, min(k_init, available)
    ops = None
    if orientation:
        v1, f1 = _geometry(spec1, vertices1, faces1)
        v2, f2 = _geometry(spec2, vertices2, faces2)
        if v1 is None or f1 is None or v2 is None or f2 is None:
            log.info("no triangle faces on both shapes: skipping the orientation term")
        else:
            ops = (
                orientation_operators(v2, f2, spec2.evecs, desc2, k_init),
                orientation_operators(v1, f1, spec1.evecs, desc1, k_init),
            )
    c_21 = fit_functional_map(
        spec2.evals, spec2.evecs, spec2.mass, desc2,
        spec1.evals, spec1.evecs, spec1.mass, desc1,
        k=k_init, w_desc=w_desc, w_lap=w_lap, w_mult=w_mult, w_orient=w_orient, w_orth=w_orth,
        orient_ops=ops, orient_reversing=orient_reversing,
    )  # fmt: skip
    _, p2p_12 = zoomout(
        c_21,
        spec2.evecs,
        spec1.evecs,
        spec1.mass,
        k_final,
        step=step,
        n_samples=n_samples,
        orthogonal=orthogonal,
    )
    return p2p_12


def wks_bands(evals: ArrayLike, evecs: ArrayLike) -> NDArray[np.float64]:
    """20 WKS bands to fit a functional map on, beside (or instead of) a descriptor.

    A 16-dimensional descriptor constrains a 30 × 30 map weakly; like pyFM we
    add wave kernel signatures: 100 log-energies over the first 200
    eigenpairs, every 5th kept.

    Parameters
    ----------
    evals : (K,) float
    evecs : (N, K) float

    Returns
    -------
    bands : (N, 20) float64
    """
    from lscnn.descriptors import wks

    ev = np.asarray(evals, dtype=np.float64)
    k = min(200, ev.shape[0])
    return wks(ev[:k], np.asarray(evecs, dtype=np.float64)[:, :k], q=100)[:, ::5]
