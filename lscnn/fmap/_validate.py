"""Input validation shared by the stages of :mod:`lscnn.fmap`. Descriptor and
vertex matrices, eigenbases with their masses, eigenvalues, basis sizes and
square functional maps are checked and converted to float64 arrays, and vertex maps
to int64 ones, with a ``ValueError`` that names the argument and the shape expected.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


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


def _p2p(p2p: ArrayLike, n_to: int, name: str, n_from: int | None = None) -> NDArray[np.int64]:
    """A vertex map of ``n_from`` entries (any positive number where None), integers in
    ``[0, n_to)``."""
    a = np.asarray(p2p)
    length = a.ndim == 1 and (a.size > 0 if n_from is None else a.shape[0] == n_from)
    if not length or not np.issubdtype(a.dtype, np.integer):
        rows = "N1" if n_from is None else n_from
        raise ValueError(
            f"expected {name} of shape ({rows},) int with values in [0, {n_to}), got "
            f"{a.shape} {a.dtype}"
        )
    if a.size and (a.min() < 0 or a.max() >= n_to):
        raise ValueError(f"expected {name} values in [0, {n_to}), got [{a.min()}, {a.max()}]")
    return a.astype(np.int64)


def _check_fmap(c: ArrayLike) -> NDArray[np.float64]:
    cm = np.asarray(c, dtype=np.float64)
    if cm.ndim != 2 or cm.shape[0] != cm.shape[1]:
        raise ValueError(f"expected a square functional map of shape (k, k), got {cm.shape}")
    return cm
