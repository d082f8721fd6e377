"""HKS calibration against the issue's reference (about 24% within r = 0.05, mean error 0.33).

Runs the evaluation protocol (``lscnn.training.evaluate``: 1000 fixed template points, all 190 FAUST
test pairs, heat-method geodesics) for our HKS (K = 100, Q = 16, Sun et al.'s times) and for
variants an implementation might use instead, to see which, if any, lands near the reference.
The reference is for FAUST; FAUST_r and SCAPE_r test show what each variant does to the
baselines of the transfer targets. Writes ``benchmarks/results/hks_calibration.json``.

    python benchmarks/hks_calibration.py
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from lscnn.descriptors import LN10x4, hks, hks_times

ROOT = Path(__file__).resolve().parents[1]

Variant = Callable[[NDArray[np.float64], NDArray[np.float64]], NDArray[np.float64]]


def heat_trace_scaled(evals: NDArray[np.float64], evecs: NDArray[np.float64]) -> NDArray:
    """Each scale divided by the heat trace ``Σ_k exp(-t λ_k)`` (the "scaled" HKS)."""
    t = hks_times(evals, 16)
    return hks(evals, evecs, t) / np.exp(-np.outer(evals, t)).sum(axis=0)


def log_hks(evals: NDArray[np.float64], evecs: NDArray[np.float64]) -> NDArray:
    return np.log(hks(evals, evecs))


def linear_times(evals: NDArray[np.float64], evecs: NDArray[np.float64]) -> NDArray:
    """The same time range, linearly instead of logarithmically spaced."""
    t = hks_times(evals, 16)
    return hks(evals, evecs, np.linspace(t[0], t[-1], 16))


def tmax_from_zero_eigenvalue(evals: NDArray[np.float64], evecs: NDArray[np.float64]) -> NDArray:
    """``t_max = 4 ln10 / λ_0`` with λ_0 a numerical zero (1e-8) instead of the first nonzero."""
    return hks(evals, evecs, np.geomspace(LN10x4 / evals[-1], LN10x4 / 1e-8, 16))


VARIANTS: dict[str, Variant] = {
    "hks (ours)": hks,
    "heat-trace scaled": heat_trace_scaled,
    "log hks": log_hks,
    "linear times": linear_times,
    "t_max from a zero eigenvalue": tmax_from_zero_eigenvalue,
}


def main() -> None:
    from lscnn.spectrum import SpectralSettings
    from lscnn.training.data import CACHE_DIR, load_items, split
    from lscnn.training.evaluate import evaluate, spectral

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--k", type=int, default=100)
    parser.add_argument("--tests", nargs="+", default=["faust", "faust_r", "scape_r"])
    default_out = ROOT / "benchmarks/results/hks_calibration.json"
    parser.add_argument("--out", type=Path, default=default_out)
    args = parser.parse_args()

    results: dict[str, dict[str, dict[str, float]]] = {}
    for test in args.tests:
        items = load_items(split(test, "test"), SpectralSettings(), CACHE_DIR)
        methods = {name: spectral(fn, args.k) for name, fn in VARIANTS.items()}
        res = evaluate(items, methods, progress=False)
        results[test] = {
            name: {key: r[key] for key in ("acc_r005", "mean_geodesic_error", "flip_share")}
            for name, r in res.items()
        }
        for name, r in results[test].items():
            acc, err = r["acc_r005"], r["mean_geodesic_error"]
            print(f"{test} {name}: acc@0.05 {acc:.3f}, mean error {err:.3f}")
    out = {
        "command": "python benchmarks/hks_calibration.py --tests " + " ".join(args.tests),
        "reference_faust": {"acc_r005": 0.24, "mean_geodesic_error": 0.33},
        "k": args.k,
        "results": results,
    }
    args.out.write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
