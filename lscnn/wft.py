"""The windowed Fourier transform on a manifold (eq. 14–15, matrix form eq. 19).

For a signal ``f`` and a window given by its frequency coefficients ``ĝ``,

    (Sf)_{x,k} = Σ_l ĝ_l φ_l(x) ⟨f, φ_l φ_k⟩ ,   ⟨u, v⟩ = uᵀ A v .

With ``C = Φᵀ diag(a ⊙ f) Φ_out`` (K × K_out) this is ``S = Φ diag(ĝ) C``, so
the cost is ``O(P · N · K · K_out)`` for P channels and no N × N matrix is
ever formed. Flipping the sign of eigenvector j flips column ``k = j`` of S
and nothing else, so ``|S|`` is invariant to eigenvector signs.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["gaussian_window", "wft"]


def gaussian_window(evals: ArrayLike, sigma: float) -> NDArray[np.float64]:
    """The paper's fixed LSCNN1 window ``γ(λ) = exp(-λ² / 2σ²)``.

    Returns
    -------
    g_hat : (K,) float64
    """
    ev = np.asarray(evals, dtype=np.float64)
    return np.exp(-(ev**2) / (2.0 * sigma**2))


def wft(
    f: ArrayLike,
    evecs: NDArray,
    mass: ArrayLike,
    windows: ArrayLike,
    *,
    k_out: int | None = None,
    points: ArrayLike | None = None,
    magnitude: bool = True,
) -> NDArray[np.float64]:
    """Windowed Fourier transform of P signals, one window per signal.

    Parameters
    ----------
    f : (N,) or (N, P) float
        Signals on the vertices.
    evecs : (N, K) float
        A-orthonormal eigenvectors Φ.
    mass : (N,) float
        Diagonal of A.
    windows : (K,) or (P, K) float
        Window coefficients ``ĝ`` in the frequency domain; a single window is
        used for every channel.
    k_out : int, optional
        Number K_out of output frequencies ``k = 1..K_out`` (default K).
    points : (n,) int, optional
        Vertices x at which S is evaluated (default all N).
    magnitude : bool
        Return ``|S|`` (default) or the signed S.

    Returns
    -------
    S : (n, P, K_out) float64
        ``S[i, p, k] = (S f_p)_{points[i], k}``.
    """
    phi = np.asarray(evecs, dtype=np.float64)
    n, k = phi.shape
    fa = np.asarray(f, dtype=np.float64)
    if fa.ndim == 1:
        fa = fa[:, None]
    if fa.ndim != 2 or fa.shape[0] != n:
        raise ValueError(f"expected f of shape ({n},) or ({n}, P), got {np.shape(f)}")
    p = fa.shape[1]
    a = np.asarray(mass, dtype=np.float64)
    if a.shape != (n,):
        raise ValueError(f"expected mass of shape ({n},), got {a.shape}")
    g = np.asarray(windows, dtype=np.float64)
    if g.ndim == 1:
        g = np.broadcast_to(g, (p, g.shape[0]))
    if g.shape != (p, k):
        raise ValueError(f"expected windows of shape ({k},) or ({p}, {k}), got {g.shape}")
    ko = k if k_out is None else int(k_out)
    if not 1 <= ko <= k:
        raise ValueError(f"expected 1 <= k_out <= K = {k}, got {k_out}")
    phi_x = phi if points is None else phi[np.asarray(points, dtype=np.int64)]

    phi_out = phi[:, :ko]
    out = np.empty((phi_x.shape[0], p, ko), dtype=np.float64)
    for c in range(p):
        # C[l, k] = <f_c φ_l, φ_k>_A  -> (K, K_out); then S = Φ_x diag(ĝ) C.
        coef = (phi * (a * fa[:, c])[:, None]).T @ phi_out
        out[:, c, :] = phi_x @ (g[c][:, None] * coef)
    return np.abs(out) if magnitude else out
