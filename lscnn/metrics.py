"""Descriptor and correspondence metrics: CMC, ROC, Princeton curve.

Pure numpy; geodesic distances come from the caller (see
``lscnn/training/geodesics.py``), already divided by ``sqrt(area)`` of the target.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

__all__ = [
    "PRINCETON_RADII",
    "cmc_curve",
    "match_ranks",
    "nearest_neighbors",
    "princeton_curve",
    "roc_curve",
]

#: r / sqrt(area) from 0 to 0.25, as in the Princeton benchmark plots.
PRINCETON_RADII = np.linspace(0.0, 0.25, 51)


def nearest_neighbors(
    desc_1: NDArray, desc_2: NDArray
) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """Nearest neighbour in descriptor space: ``p2p_12[i]`` is the vertex of
    shape 2 closest to point i of shape 1.

    Parameters
    ----------
    desc_1 : (n, Q) float
    desc_2 : (N, Q) float

    Returns
    -------
    p2p_12 : (n,) int64
    dist : (n,) float64
    """
    dist, idx = cKDTree(np.asarray(desc_2, dtype=np.float64)).query(
        np.asarray(desc_1, dtype=np.float64), k=1
    )
    return idx.astype(np.int64), dist


def match_ranks(desc_1: NDArray, desc_2: NDArray, gt_12: NDArray[np.int64]) -> NDArray[np.int64]:
    """0-based rank of the true match among all vertices of shape 2.

    Parameters
    ----------
    desc_1 : (n, Q) float
        Descriptors of the query points on shape 1.
    desc_2 : (N, Q) float
        Descriptors of every vertex of shape 2.
    gt_12 : (n,) int
        True match of each query point.

    Returns
    -------
    rank : (n,) int64
        Number of vertices strictly closer than the true match.
    """
    d1 = np.asarray(desc_1, dtype=np.float64)
    d2 = np.asarray(desc_2, dtype=np.float64)
    ranks = np.empty(d1.shape[0], dtype=np.int64)
    sq2 = np.sum(d2 * d2, axis=1)
    for start in range(0, d1.shape[0], 256):
        block = d1[start : start + 256]
        dist = sq2[None, :] - 2.0 * block @ d2.T + np.sum(block * block, axis=1)[:, None]
        true = dist[np.arange(block.shape[0]), gt_12[start : start + 256]]
        ranks[start : start + 256] = np.sum(dist < true[:, None], axis=1)
    return ranks


def cmc_curve(ranks: NDArray[np.int64], k_max: int = 100) -> NDArray[np.float64]:
    """Cumulative match characteristic: ``cmc[k-1]`` = share of ranks < k, k = 1..k_max."""
    r = np.asarray(ranks)
    return np.array([np.mean(r < k) for k in range(1, k_max + 1)])


def roc_curve(
    pos_dist: NDArray, neg_dist: NDArray, n_thresholds: int = 200
) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    """ROC of descriptor distances: TPR (positives below threshold) against FPR.

    Returns
    -------
    fpr, tpr : (T,) float64
    eer : float
        Equal-error rate: where ``FPR = 1 - TPR``.
    """
    pos = np.sort(np.asarray(pos_dist, dtype=np.float64))
    neg = np.sort(np.asarray(neg_dist, dtype=np.float64))
    both = np.concatenate([pos, neg])
    thresholds = np.quantile(both, np.linspace(0.0, 1.0, n_thresholds))
    tpr = np.searchsorted(pos, thresholds, side="right") / pos.size
    fpr = np.searchsorted(neg, thresholds, side="right") / neg.size
    fnr = 1.0 - tpr
    i = int(np.argmin(np.abs(fnr - fpr)))
    return fpr, tpr, float(0.5 * (fnr[i] + fpr[i]))


def princeton_curve(errors: NDArray, radii: NDArray = PRINCETON_RADII) -> NDArray[np.float64]:
    """Share of matches with normalised geodesic error <= r for each radius."""
    e = np.sort(np.asarray(errors, dtype=np.float64))
    return np.searchsorted(e, radii, side="right") / e.size
