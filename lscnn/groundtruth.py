"""Ground-truth correspondence files of the benchmark data sets."""

from __future__ import annotations

import os

import numpy as np
from numpy.typing import NDArray

__all__ = ["read_vts"]


def read_vts(path: str | os.PathLike) -> NDArray[np.int64]:
    """Read a ``.vts`` file (one 1-based vertex index per line).

    Returns
    -------
    idx : (T,) int64
        0-based vertex indices: entry t is the vertex matching template point t.
    """
    idx = np.loadtxt(path, dtype=np.int64, ndmin=1)
    if idx.ndim != 1 or idx.size == 0 or idx.min() < 1:
        raise ValueError(f"expected 1-based vertex indices, one per line, in {path}")
    return idx - 1
