"""A differentiable functional-map layer and the losses trained through it.

The layer is the regularised closed form of GeomFmaps (Donati et al. 2020):
given the spectral coefficients of two shapes' descriptors, ``A_1 = Φ_1ᵀ M_1 F_1``
and ``A_2 = Φ_2ᵀ M_2 F_2`` on the first k eigenpairs, the functional map
``C_12`` (coefficients of a function on shape 1 -> coefficients of its transfer
to shape 2) minimises

    ||C_12 A_1 - A_2||² + λ Σ_ij (C_12)_ij² D_ij,

where ``D`` is the resolvent Laplacian-commutativity mask. Each row of ``C_12``
is an independent k × k linear solve, so the whole layer is batched
``torch.linalg.solve`` and differentiable in the descriptors.

Losses (all on k × k maps):

* supervised: ``||C_12 - C_12^gt||²`` with the ground-truth map from vertex
  correspondences (:func:`gt_fmap`);
* unsupervised (as in ULRSSM, Cao et al. 2023): bijectivity
  ``||C_12 C_21 - I||²``, orthogonality ``||C_12ᵀ C_12 - I||²`` (both
  directions), and the coupling of each map with the soft point map from
  feature similarity, ``||C_12 - Φ_2ᵀ M_2 Π_21 Φ_1||²`` (:func:`coupling_loss`);
  Laplacian commutativity is the layer's mask.
"""

from __future__ import annotations

import numpy as np
import torch
from numpy.typing import NDArray
from torch import Tensor

__all__ = [
    "bijectivity_loss",
    "coupling_loss",
    "fmap_layer",
    "gt_fmap",
    "orthogonality_loss",
    "resolvent_mask",
    "spectral_coefficients",
]


def spectral_coefficients(feats: Tensor, evecs: Tensor, mass: Tensor, k: int) -> Tensor:
    """``Φᵀ M F`` on the first ``k`` eigenvectors.

    Parameters
    ----------
    feats : (N, Q)
    evecs : (N, K) M-orthonormal
    mass : (N,)
    k : int

    Returns
    -------
    (k, Q)
    """
    return evecs[:, :k].transpose(0, 1) @ (feats * mass.unsqueeze(1))


def resolvent_mask(evals1: Tensor, evals2: Tensor, gamma: float = 0.5) -> Tensor:
    """GeomFmaps' resolvent mask ``D : (k2, k1)`` for ``C_12``.

    The eigenvalues of both shapes are scaled by their common maximum; with
    ``r(λ) = λ^γ / (λ^{2γ} + 1)`` and ``i(λ) = 1 / (λ^{2γ} + 1)``,
    ``D_ij = (r(μ_i) - r(λ_j))² + (i(μ_i) - i(λ_j))²`` (μ on shape 2, λ on shape 1).
    It vanishes where the two eigenvalues are equal, so the penalty favours maps
    that commute with the Laplacians.
    """
    scale = torch.maximum(evals1.max(), evals2.max()).clamp_min(1e-12)
    e1 = (evals1 / scale).clamp_min(0.0) ** gamma
    e2 = (evals2 / scale).clamp_min(0.0) ** gamma
    r1, i1 = e1 / (e1**2 + 1), 1 / (e1**2 + 1)
    r2, i2 = e2 / (e2**2 + 1), 1 / (e2**2 + 1)
    return (r2.unsqueeze(1) - r1.unsqueeze(0)) ** 2 + (i2.unsqueeze(1) - i1.unsqueeze(0)) ** 2


#: Tikhonov weight of :func:`fmap_layer`, relative to the unit mean diagonal of ``A_1 A_1ᵀ``.
TIKHONOV = 1e-2


def fmap_layer(
    a1: Tensor, a2: Tensor, evals1: Tensor, evals2: Tensor, lam: float, eps: float = TIKHONOV
) -> Tensor:
    """``C_12`` minimising ``||C A_1 - A_2||² + λ Σ C_ij² D_ij + ε ||C||²``, row by row.

    Parameters
    ----------
    a1 : (k, Q) descriptor coefficients on shape 1
    a2 : (k, Q) on shape 2
    evals1, evals2 : (k,) the shapes' first k eigenvalues
    lam : float
        Weight of the commutativity mask. Each shape's coefficients are first
        scaled to a unit mean squared row norm (``A_1 A_1ᵀ`` and ``A_2 A_2ᵀ``
        have unit mean diagonal), which makes ``lam`` and ``eps`` independent
        of the descriptors' magnitude and keeps one shape's outlying scale from
        scaling the map (a true correspondence between shapes of equal area
        has ``||A_1|| = ||A_2||`` anyway).
    eps : float
        Tikhonov weight: keeps the solve well posed when the descriptors leave
        some basis functions unconstrained (rank-deficient ``A_1``), where the
        mask alone (zero on the diagonal) would not.

    Returns
    -------
    C_12 : (k, k)
        Row i: ``c_i = (A_1 A_1ᵀ + λ diag(D_i) + ε I)⁻¹ A_1 a_2,i``.
    """
    k = a1.shape[0]
    a1n = a1 * (k / (a1 * a1).sum().clamp_min(1e-24)).sqrt()
    a2n = a2 * (k / (a2 * a2).sum().clamp_min(1e-24)).sqrt()
    gram = a1n @ a1n.transpose(0, 1)  # (k, k)
    mask = resolvent_mask(evals1, evals2)  # (k, k): row i = shape 2's basis function i
    systems = gram.unsqueeze(0) + torch.diag_embed(lam * mask + eps)  # (k, k, k)
    rhs = (a1n @ a2n.transpose(0, 1)).transpose(0, 1).unsqueeze(2)  # (k, k, 1)
    return torch.linalg.solve(systems, rhs).squeeze(2)


def gt_fmap(
    evecs1: NDArray[np.floating],
    evecs2: NDArray[np.floating],
    v1: NDArray[np.int64],
    v2: NDArray[np.int64],
    k: int,
    rcond: float = 0.1,
) -> NDArray[np.float32]:
    """Ground-truth ``C_12 : (k, k)`` from corresponding vertices ``v1[t] ~ v2[t]``.

    Least squares ``Φ_2[v2] C_12 ≈ Φ_1[v1]``: a function on shape 1 pulled back
    along the correspondence, expressed in shape 2's basis. Where shape 1 is
    partial, the functions of shape 2 that live on the part without
    correspondences are unconstrained: singular values of ``Φ_2[v2]`` below
    ``rcond`` times the largest are cut (the pseudo-inverse maps those
    directions to zero rather than to arbitrarily large coefficients). On
    complete shapes no singular value is that small.
    """
    if len(v1) != len(v2) or len(v1) < k:
        raise ValueError(
            f"expected at least k = {k} correspondences of equal length, got {len(v1)} "
            f"and {len(v2)}"
        )
    phi1 = np.asarray(evecs1[v1, :k], dtype=np.float64)
    phi2 = np.asarray(evecs2[v2, :k], dtype=np.float64)
    c, *_ = np.linalg.lstsq(phi2, phi1, rcond=rcond)
    return c.astype(np.float32)


def orthogonality_loss(c: Tensor) -> Tensor:
    """``||Cᵀ C - I||²``: area-preserving maps have orthogonal functional maps."""
    eye = torch.eye(c.shape[1], dtype=c.dtype)
    return ((c.transpose(0, 1) @ c - eye) ** 2).sum()


def bijectivity_loss(c_12: Tensor, c_21: Tensor) -> Tensor:
    """``||C_12 C_21 - I||² + ||C_21 C_12 - I||²``."""
    eye = torch.eye(c_12.shape[0], dtype=c_12.dtype)
    return ((c_12 @ c_21 - eye) ** 2).sum() + ((c_21 @ c_12 - eye) ** 2).sum()


def coupling_loss(
    c_12: Tensor,
    feats1: Tensor,
    feats2: Tensor,
    evecs1: Tensor,
    evecs2: Tensor,
    mass2: Tensor,
    tau: float,
    rows: Tensor | None = None,
) -> Tensor:
    """``||C_12 - Φ_2ᵀ M_2 Π_21 Φ_1||²`` with the soft point map of the features.

    ``Π_21[y] = softmax_x(⟨f_2(y), f_1(x)⟩ / τ)`` over unit-normalised features:
    for each vertex y of shape 2 a distribution over the vertices of shape 1.
    ``rows`` (indices into shape 2's vertices) estimates the sum over y from a
    subset, each row weighted by ``N_2 / len(rows)``.

    Parameters
    ----------
    c_12 : (k, k)
    feats1 : (N1, Q)
    feats2 : (N2, Q)
    evecs1 : (N1, ≥k)
    evecs2 : (N2, ≥k)
    mass2 : (N2,)
    tau : float
    rows : (R,) long, optional
    """
    k = c_12.shape[0]
    f1 = torch.nn.functional.normalize(feats1, dim=1)
    f2 = torch.nn.functional.normalize(feats2, dim=1)
    phi2, m2, scale = evecs2[:, :k], mass2, 1.0
    if rows is not None:
        f2, phi2, m2 = f2[rows], phi2[rows], m2[rows]
        scale = feats2.shape[0] / rows.shape[0]
    pi_21 = torch.softmax(f2 @ f1.transpose(0, 1) / tau, dim=1)  # (R, N1)
    c_soft = scale * (phi2 * m2.unsqueeze(1)).transpose(0, 1) @ (pi_21 @ evecs1[:, :k])
    return ((c_12 - c_soft) ** 2).sum()
