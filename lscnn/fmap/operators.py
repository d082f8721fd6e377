"""Operators of one shape's descriptors, the inputs of the functional-map fit.
:func:`normalize_descriptors` centres and scales the descriptors,
:func:`descriptor_coefficients` gives their spectral coefficients,
:func:`multiplication_operators` and :func:`orientation_operators` their
multiplication and orientation operators reduced into the eigenbasis, and
:func:`wks_bands` the WKS bands to fit a map on beside a descriptor.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lscnn.fmap._validate import _basis, _check_k, _matrix

__all__ = [
    "descriptor_coefficients",
    "multiplication_operators",
    "normalize_descriptors",
    "orientation_operators",
    "wks_bands",
]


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


def wks_bands(
    evals: ArrayLike,
    evecs: ArrayLike,
    *,
    like: ArrayLike | None = None,
    share: float = 1.0,
) -> NDArray[np.float64]:
    """20 WKS bands to fit a functional map on, beside (or instead of) a descriptor.

    A 16-dimensional descriptor constrains a 30 × 30 map weakly; like pyFM we
    add wave kernel signatures: 100 log-energies over the first 200
    eigenpairs, every 5th kept. The energies span the shape's own spectrum,
    or with ``like`` another shape's, at which this shape's eigenvalues
    divided by ``share`` are read: a part covering a share ``r`` of a whole's
    area has, both at unit area, ``r`` times the eigenvalues of the whole where
    they correspond (Weyl's law), so ``like=evals_whole, share=r`` gives the
    part the bands of the whole at the same places.

    Parameters
    ----------
    evals : (K,) float
    evecs : (N, K) float
    like : (K2,) float, optional
        Eigenvalues of the shape whose energies the bands take.
    share : float
        In (0, 1]; with ``like`` only.

    Returns
    -------
    bands : (N, 20) float64
    """
    from lscnn.descriptors import wks, wks_energies

    ev = np.asarray(evals, dtype=np.float64)
    k = min(200, ev.shape[0])
    phi = np.asarray(evecs, dtype=np.float64)[:, :k]
    if like is None:
        return wks(ev[:k], phi, q=100)[:, ::5]
    if not 0.0 < share <= 1.0:
        raise ValueError(f"expected 0 < share <= 1, got {share!r}")
    energies, sigma = wks_energies(np.asarray(like, dtype=np.float64)[:200], 100)
    return wks(ev[:k] / share, phi, energies, sigma)[:, ::5]
