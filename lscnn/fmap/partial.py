"""Parts: how much of one shape another covers, read from their functional map.

With unit-area spectra (:class:`~lscnn.spectrum.SpectralShape`), a shape 2 that is a
part of shape 1, covering a share ``r`` of its area, is scaled up by ``1/r`` in area, so
its eigenvalues are ``r`` times those of the band of shape 1 they correspond to (Weyl's
law): the functional map ``C_12`` of a correct map has a *slanted* diagonal of slope
``r`` (Rodolà et al., "Partial functional correspondence", 2017), where complete shapes
have a diagonal one. :func:`spectral_slope` measures that slope;
:func:`lscnn.fmap.zoomout` with ``slope < 1`` refines a map onto a part with a
rectangular functional map that follows it (as ZoomOut does for partial shapes, Melzi et al. 2019).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from lscnn.fmap._validate import _evals

__all__ = ["spectral_slope"]


def spectral_slope(
    C_12: ArrayLike,
    evals1: ArrayLike,
    evals2: ArrayLike,
    *,
    columns: int = 40,
    quantile: float = 0.5,
) -> float:
    """Slope of a functional map's diagonal in eigenvalues: about 1 between complete
    shapes, below 1 where shape 2 is a part of shape 1.

    For each eigenfunction ``j`` of shape 1 (``3 <= j < columns``), its image ``C_12[:, j]``
    reaches the ``quantile`` of its energy ``Σ_i C_12[i, j]²`` at some eigenfunction ``i``
    of shape 2; the slope is the median of ``λ2[i] / λ1[j]``. The first three columns are
    skipped (the constant function, whose eigenvalue is 0, and the two lowest, whose ratios
    are the noisiest). Scale-free with unit-area spectra, and it needs no ground truth. On
    the service's maps it is biased towards 1 (a restricted eigenfunction of shape 1 spreads
    over higher bands of the part, whose cut is not a boundary of the function): parts
    covering 74–84% of the FAUST_r and SCAPE_r validation shapes measure 0.79–0.93, complete
    shapes (clean, remeshed, noisy, holed) 0.97–1.04, and point clouds subsampled to half
    their points 1.04–1.30 (``python -m benchmarks.repair --against complete``).

    Parameters
    ----------
    C_12 : (k2, k1) float
        Transports coefficients from shape 1 to shape 2, e.g. ``fmap_from_p2p(p2p_21,
        ...)``.
    evals1 : (K1,) float
        ``K1 >= k1``; unit-area spectra.
    evals2 : (K2,) float
        ``K2 >= k2``.
    columns : int
        Columns of ``C_12`` read, ``4 <= columns <= k1``.
    quantile : float
        In (0, 1).

    Returns
    -------
    float
    """
    c = np.asarray(C_12, dtype=np.float64)
    if c.ndim != 2 or not np.all(np.isfinite(c)):
        raise ValueError(f"expected C_12 of shape (k2, k1) with finite values, got {c.shape}")
    k2, k1 = c.shape
    if isinstance(columns, bool) or not 4 <= columns <= k1:
        raise ValueError(f"expected 4 <= columns <= k1 = {k1}, got {columns!r}")
    if not 0.0 < quantile < 1.0:
        raise ValueError(f"expected 0 < quantile < 1, got {quantile!r}")
    l1, l2 = _evals(evals1, k1, "1"), _evals(evals2, k2, "2")
    energy = c[:, 3:columns] ** 2
    total = energy.sum(axis=0)
    if np.any(total <= 0) or np.any(l1[3:columns] <= 0):
        raise ValueError("expected non-zero columns of C_12 and positive evals1 beyond the third")
    cum = np.cumsum(energy, axis=0) / total[None, :]
    rows = np.minimum((cum < quantile).sum(axis=0), k2 - 1)
    return float(np.median(l2[rows] / l1[3:columns]))
