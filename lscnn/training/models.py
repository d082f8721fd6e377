"""The paper's models as torch modules (section 5): OSD, NN1, LSCNN1, LSCNN2.

Every model maps one shape's dense inputs to descriptors::

    model(geovec (N, M), evecs (N, K), evals (K,), mass (N,), points (n,) | None) -> (n, Q)

which is also the signature of the exported ONNX graph. The definitions are
shared with the numpy core: the geometry vectors come from
:func:`lscnn.descriptors.geometry_vectors`, the learned windows live in the
same cubic B-spline basis as :func:`lscnn.bspline.bspline_basis` (evaluated
here with torch ops, so the window is computed inside the graph from the
shape's eigenvalues), and :func:`wft_torch` is :func:`lscnn.wft.wft`.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import Tensor, nn

from lscnn.bspline import bspline_basis, bspline_knots
from lscnn.training.config import TrainConfig

__all__ = [
    "LSCNN",
    "NN1",
    "OSD",
    "BSplineBasis",
    "build_model",
    "wft_torch",
]


class BSplineBasis(nn.Module):
    """Cubic B-spline basis on a fixed interval, evaluated by Cox–de Boor.

    Matches :func:`lscnn.bspline.bspline_basis`: clamped uniform knots, zero
    outside ``[lo, hi]``, the right end point included in the last interval.
    """

    knots: Tensor
    last_span: Tensor

    def __init__(self, m: int, interval: tuple[float, float], degree: int = 3):
        super().__init__()
        knots = bspline_knots(m, interval, degree)
        self.m, self.degree = m, degree
        self.n_knots = len(knots)
        self.lo, self.hi = float(interval[0]), float(interval[1])
        self.register_buffer("knots", torch.tensor(knots, dtype=torch.float32))
        # reciprocal denominators of the recursion, 0 where the knot span is empty
        inv_left, inv_right = [], []
        for p in range(1, degree + 1):
            n_fun = len(knots) - 1 - p
            left = knots[p : p + n_fun] - knots[:n_fun]
            right = knots[p + 1 : p + 1 + n_fun] - knots[1 : 1 + n_fun]
            with np.errstate(divide="ignore"):
                inv_left.append(np.where(left > 0, 1.0 / np.where(left > 0, left, 1), 0.0))
                inv_right.append(np.where(right > 0, 1.0 / np.where(right > 0, right, 1), 0.0))
        for p in range(degree):
            self.register_buffer(f"inv_left{p}", torch.tensor(inv_left[p], dtype=torch.float32))
            self.register_buffer(f"inv_right{p}", torch.tensor(inv_right[p], dtype=torch.float32))
        # the last non-empty knot span also owns x == hi
        last_span = np.zeros((1, len(knots) - 1), dtype=np.float32)
        last_span[0, int(np.flatnonzero(np.diff(knots) > 0)[-1])] = 1.0
        self.register_buffer("last_span", torch.tensor(last_span), persistent=False)

    def forward(self, x: Tensor) -> Tensor:
        """``x : (K,)`` -> ``beta : (K, M)``."""
        t = self.knots
        xs = x.unsqueeze(1)
        b = ((xs >= t[:-1]) & (xs < t[1:])).to(x.dtype)
        at_end = (x == self.hi).to(x.dtype).unsqueeze(1)
        b = b * (1.0 - at_end) + at_end * self.last_span
        for p in range(1, self.degree + 1):
            n_fun = self.n_knots - 1 - p
            il = getattr(self, f"inv_left{p - 1}")
            ir = getattr(self, f"inv_right{p - 1}")
            left = (xs - t[:n_fun]) * il * b[:, :n_fun]
            right = (t[p + 1 : p + 1 + n_fun] - xs) * ir * b[:, 1 : 1 + n_fun]
            b = left + right
        return b


def wft_torch(
    f: Tensor, evecs: Tensor, mass: Tensor, windows: Tensor, k_out: int, points: Tensor | None
) -> Tensor:
    """``|S f_p|`` for P channels at once; the torch twin of :func:`lscnn.wft.wft`.

    Parameters
    ----------
    f : (N, P)
    evecs : (N, K)
    mass : (N,)
    windows : (P, K)
        ``ĝ_p(λ_l)``.
    k_out : int
    points : (n,) long or None

    Returns
    -------
    S : (n, P, k_out)
        Magnitudes.
    """
    n, k = evecs.shape
    p = f.shape[1]
    phi_out = evecs[:, :k_out]
    af = f * mass.unsqueeze(1)
    # C[l, p, k] = <f_p φ_l, φ_k>_A over all N vertices
    weighted = (af.unsqueeze(2) * phi_out.unsqueeze(1)).reshape(n, p * k_out)
    coef = (evecs.transpose(0, 1) @ weighted).reshape(k, p, k_out)
    coef = coef * windows.transpose(0, 1).unsqueeze(2)
    phi_x = evecs if points is None else evecs[points]
    s = (phi_x @ coef.reshape(k, p * k_out)).reshape(phi_x.shape[0], p, k_out)
    return s.abs()


class _Base(nn.Module):
    """Input standardisation shared by every model: ``(g - mean) / std``."""

    g_mean: Tensor
    g_std: Tensor

    def __init__(self, cfg: TrainConfig):
        super().__init__()
        self.cfg = cfg
        self.register_buffer("g_mean", torch.zeros(cfg.n_inputs))
        self.register_buffer("g_std", torch.ones(cfg.n_inputs))

    def set_input_stats(self, mean: np.ndarray, std: np.ndarray) -> None:
        self.g_mean.copy_(torch.as_tensor(mean, dtype=torch.float32))
        self.g_std.copy_(torch.as_tensor(np.maximum(std, 1e-6), dtype=torch.float32))

    def standardise(self, geovec: Tensor) -> Tensor:
        return (geovec - self.g_mean) / self.g_std


class OSD(_Base):
    """Optimal spectral descriptor: ``f = A g`` (eq. 10)."""

    def __init__(self, cfg: TrainConfig):
        super().__init__(cfg)
        self.linear = nn.Linear(cfg.n_inputs, cfg.q, bias=False)

    def forward(
        self,
        geovec: Tensor,
        evecs: Tensor,
        evals: Tensor,
        mass: Tensor,
        points: Tensor | None = None,
    ) -> Tensor:
        g = self.standardise(geovec if points is None else geovec[points])
        return self.linear(g)


class NN1(_Base):
    """Fully connected layer + ReLU (eq. 20)."""

    def __init__(self, cfg: TrainConfig):
        super().__init__(cfg)
        self.linear = nn.Linear(cfg.n_inputs, cfg.q)

    def forward(
        self,
        geovec: Tensor,
        evecs: Tensor,
        evals: Tensor,
        mass: Tensor,
        points: Tensor | None = None,
    ) -> Tensor:
        g = self.standardise(geovec if points is None else geovec[points])
        return torch.relu(self.linear(g))


class LSCNN(_Base):
    """Fully connected + ReLU, WFT, ``|·|``, filter bank (eq. 20–23).

    ``learn_windows=False`` is LSCNN1: every channel uses the fixed Gaussian
    window ``exp(-λ² / 2σ²)``. ``learn_windows=True`` is LSCNN2: channel p uses
    ``γ_p(λ) = Σ_m b_pm β_m(λ)`` (eq. 21), every channel initialised to the
    least-squares fit of that Gaussian.
    """

    def __init__(self, cfg: TrainConfig, learn_windows: bool):
        super().__init__(cfg)
        self.learn_windows = learn_windows
        self.fc = nn.Linear(cfg.n_inputs, cfg.p)
        self.filters = nn.Linear(cfg.p * cfg.k_out, cfg.q, bias=False)
        self.basis = BSplineBasis(cfg.window_m, cfg.spectral.bspline_interval)
        if learn_windows:
            grid = np.linspace(*cfg.spectral.bspline_interval, 2000)
            beta = bspline_basis(grid, cfg.window_m, cfg.spectral.bspline_interval)
            gauss = np.exp(-(grid**2) / (2 * cfg.window_sigma**2))
            coef = np.linalg.lstsq(beta, gauss, rcond=None)[0]
            self.window_coef = nn.Parameter(
                torch.tensor(np.tile(coef, (cfg.p, 1)), dtype=torch.float32)
            )
        else:
            self.register_buffer("window_coef", torch.zeros(cfg.p, cfg.window_m))

    def windows(self, evals: Tensor) -> Tensor:
        """``(P, K)`` window coefficients ``γ_p(λ_l)``."""
        if self.learn_windows:
            return self.window_coef @ self.basis(evals).transpose(0, 1)
        g = torch.exp(-(evals**2) / (2.0 * self.cfg.window_sigma**2))
        return g.unsqueeze(0).expand(self.cfg.p, -1)

    def forward(
        self,
        geovec: Tensor,
        evecs: Tensor,
        evals: Tensor,
        mass: Tensor,
        points: Tensor | None = None,
    ) -> Tensor:
        h = torch.relu(self.fc(self.standardise(geovec)))  # all N: the WFT integrates over X
        s = wft_torch(h, evecs, mass, self.windows(evals), self.cfg.k_out, points)
        return self.filters(s.reshape(s.shape[0], -1))


def build_model(cfg: TrainConfig) -> nn.Module:
    """The model named by ``cfg.model``."""
    if cfg.model == "osd":
        return OSD(cfg)
    if cfg.model == "nn1":
        return NN1(cfg)
    if cfg.model == "lscnn1":
        return LSCNN(cfg, learn_windows=False)
    if cfg.model == "lscnn2":
        return LSCNN(cfg, learn_windows=True)
    raise ValueError(f"expected model in osd/nn1/lscnn1/lscnn2, got {cfg.model!r}")
