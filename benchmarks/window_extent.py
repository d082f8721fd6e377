"""Spatial size of the WFT's Gaussian window on a FAUST shape, per σ.

The atom of a window ``ĝ`` at vertex x is ``g_x = Σ_l ĝ_l φ_l(x) φ_l`` (the
modulation-free part of eq. 14). For ``ĝ_l = exp(-λ_l² / 2σ²)`` (LSCNN1's
window, LSCNN2's initial one; unit-area eigenvalues) this reports, over
``--points`` random centres x, the median radius (Euclidean, in units of
√area, as the evaluation's r) that holds 50% and 90% of the atom's energy
``Σ_y a_y g_x(y)²``. ``σ = inf`` is the all-pass window: a delta at x,
band-limited to the K eigenpairs. Writes
``benchmarks/results/window_extent.json``.

    python benchmarks/window_extent.py [--shape tr_reg_080] [--sigma 200 400 800 1600 3200 inf]
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

from lscnn.io import load_shape
from lscnn.spectrum import SpectralSettings, SpectralShape
from lscnn.wft import gaussian_window

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
OUT = ROOT / "benchmarks" / "results" / "window_extent.json"


def energy_radii(
    vertices: np.ndarray,
    evecs: np.ndarray,
    mass: np.ndarray,
    g_hat: np.ndarray,
    centres: np.ndarray,
    levels: tuple[float, ...] = (0.5, 0.9),
) -> np.ndarray:
    """Radius holding each energy ``level`` of the atom at each centre.

    Parameters
    ----------
    vertices : (N, 3) float
        In the units the radii are wanted in.
    evecs : (N, K) float
    mass : (N,) float
    g_hat : (K,) float
    centres : (n,) int
    levels : tuple of float

    Returns
    -------
    radii : (n, len(levels)) float
    """
    out = np.empty((len(centres), len(levels)))
    for i, x in enumerate(centres):
        atom = evecs @ (g_hat * evecs[x])
        energy = mass * atom**2
        dist = np.linalg.norm(vertices - vertices[x], axis=1)
        order = np.argsort(dist)
        cum = np.cumsum(energy[order]) / energy.sum()
        out[i] = [dist[order][np.searchsorted(cum, lv)] for lv in levels]
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--shape", default="tr_reg_080")
    ap.add_argument("--sigma", nargs="+", type=float, default=[200, 400, 800, 1600, 3200, math.inf])
    ap.add_argument("--points", type=int, default=200)
    ap.add_argument("--k", type=int, default=300)
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    sshape = SpectralShape(
        load_shape(DATA / "FAUST" / "off" / f"{args.shape}.off"), SpectralSettings(k=args.k)
    )
    sp = sshape.spectrum
    evecs = np.asarray(sp.evecs, dtype=np.float64)
    evals = np.asarray(sp.evals, dtype=np.float64)
    mass = np.asarray(sp.mass, dtype=np.float64)
    vertices = sshape.shape.vertices * sp.scale
    centres = np.random.default_rng(0).choice(len(vertices), args.points, replace=False)
    rows = []
    for sigma in args.sigma:
        g_hat = np.ones_like(evals) if math.isinf(sigma) else gaussian_window(evals, sigma)
        radii = energy_radii(vertices, evecs, mass, g_hat, centres)
        rows.append(
            {
                "sigma": None if math.isinf(sigma) else sigma,
                "median_r50": float(np.median(radii[:, 0])),
                "median_r90": float(np.median(radii[:, 1])),
            }
        )
    result = {
        "shape": f"FAUST/off/{args.shape}.off",
        "k": args.k,
        "lambda_k": float(evals[-1]),
        "points": args.points,
        "units": "Euclidean distance / sqrt(area); sigma in unit-area eigenvalue units; "
        "null sigma = all-pass window",
        "rows": rows,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    for r in rows:
        print(f"sigma={r['sigma']}: r50={r['median_r50']:.3f} r90={r['median_r90']:.3f}")


if __name__ == "__main__":
    main()
