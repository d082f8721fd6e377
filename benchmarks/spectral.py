"""Per-stage timings of the spectral core, with scipy's eigsh as the baseline.

Stages for one shape (default ``FAUST/off/tr_reg_080.off``, 6890 vertices), at
each K: load, operator (cotangent + lumped mass), eigenbasis (ours, in one
process with the default BLAS threads, and on 2 cores: the calling thread and
one worker process solving spectrum slices side by side, one BLAS thread
each, as the service runs a lone spectrum), the
baseline ``scipy.sparse.linalg.eigsh(L, K, M, sigma=-0.01)`` on the same
matrices in the same process (what pyFM and DiffusionNet call; ours and the
baseline alternate run by run), our ARPACK fallback path once, HKS, WKS,
GPS, geometry vectors, and the WFT with P = 16 channels (K_out = K and 16).
Every figure is the median of ``--repeats`` runs; the JSON keeps all runs.

    python benchmarks/spectral.py [--shape PATH] [--k 100 300] [--repeats 5]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import scipy
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from threadpoolctl import threadpool_limits

from lscnn.descriptors import geometry_vectors, gps, hks, wks
from lscnn.eigen import eigenbasis
from lscnn.io import load_shape
from lscnn.laplacian import laplacian, normalization_factor
from lscnn.service.workers import spectrum_pool
from lscnn.spectrum import DEFAULT_BSPLINE_INTERVAL
from lscnn.wft import wft

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_SHAPE = ROOT.parent / "shared" / "data" / "FAUST" / "off" / "tr_reg_080.off"


def timed(fn: Callable[[], Any], repeats: int) -> tuple[dict[str, Any], Any]:
    runs, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        runs.append(time.perf_counter() - t0)
    return {"median_s": statistics.median(runs), "runs_s": runs}, out


def bench_k(
    w: sp.csr_matrix, m: np.ndarray, k: int, repeats: int, pool: ProcessPoolExecutor
) -> dict[str, Any]:
    """Eigenbasis (ours in one process, ours on 2 cores, the baseline), descriptors
    and WFT at one K."""
    r: dict[str, Any] = {}
    eig_reps = max(3, repeats)
    msp = sp.diags(m)
    eigenbasis(w, m, k, executor=pool)  # the workers have started and imported
    # alternate ours and the baseline so that machine noise hits all alike
    ours, ours_pool, base = [], [], []
    for _ in range(eig_reps):
        t0 = time.perf_counter()
        ev, phi = eigenbasis(w, m, k)
        ours.append(time.perf_counter() - t0)
        with threadpool_limits(limits=1):  # as the service runs: one BLAS thread a core
            t0 = time.perf_counter()
            pev, _ = eigenbasis(w, m, k, executor=pool)
            ours_pool.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        bev, bphi = spla.eigsh(w, k, msp, sigma=-0.01)
        base.append(time.perf_counter() - t0)
    r["eigenbasis"] = {"median_s": statistics.median(ours), "runs_s": ours}
    r["eigenbasis_2_cores"] = {"median_s": statistics.median(ours_pool), "runs_s": ours_pool}
    r["baseline_eigsh"] = {"median_s": statistics.median(base), "runs_s": base}
    r["eigenbasis_arpack_path"], _ = timed(lambda: eigenbasis(w, m, k, method="arpack"), 1)
    order = np.argsort(bev)
    bev, bphi = bev[order], bphi[:, order]
    r["eigenvalue_max_rel_diff_vs_baseline"] = float(np.max(np.abs(ev[1:] - bev[1:]) / bev[1:]))
    dots = np.abs(np.sum(phi * (m[:, None] * bphi), axis=0)) / np.sqrt(
        np.sum(bphi * (m[:, None] * bphi), axis=0)
    )
    r["eigenvector_min_abs_cosine_vs_baseline"] = float(dots.min())
    r["speedup_vs_baseline"] = r["baseline_eigsh"]["median_s"] / r["eigenbasis"]["median_s"]
    r["speedup_vs_baseline_2_cores"] = (
        r["baseline_eigsh"]["median_s"] / r["eigenbasis_2_cores"]["median_s"]
    )
    r["eigenvalue_max_rel_diff_2_cores"] = float(np.max(np.abs(pev[1:] - bev[1:]) / bev[1:]))
    r["hks"], _ = timed(lambda: hks(ev, phi), repeats)
    r["wks"], _ = timed(lambda: wks(ev, phi), repeats)
    r["gps"], _ = timed(lambda: gps(ev, phi), repeats)
    r["geometry_vectors"], g = timed(
        lambda: geometry_vectors(ev, phi, m=150, interval=DEFAULT_BSPLINE_INTERVAL), repeats
    )
    f = g[:, np.linspace(0, g.shape[1] - 1, 16).astype(int)]  # P = 16 channels
    windows = np.exp(-np.outer(np.linspace(1e-3, 1e-2, 16), ev))
    for k_out in sorted({k, 16}):
        r[f"wft_P16_kout{k_out}"], _ = timed(
            partial(wft, f, phi, m, windows, k_out=k_out), eig_reps
        )
    return r


def bench(shape_path: Path, ks: list[int], repeats: int) -> dict[str, Any]:
    data = shape_path.read_bytes()
    res: dict[str, Any] = {}
    res["load"], shape = timed(lambda: load_shape(data, "off"), repeats)
    res["operator"], (w, mass, used) = timed(lambda: laplacian(shape), repeats)
    c = normalization_factor(shape, mass, "area")
    m = mass * c
    with spectrum_pool(1) as pool:  # the service's worker processes, one BLAS thread each
        res["per_k"] = {str(k): bench_k(w, m, k, repeats, pool) for k in ks}
    res["operator_used"] = used
    res["n_vertices"] = shape.n_vertices
    return res


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--shape", type=Path, default=DEFAULT_SHAPE)
    parser.add_argument("--k", type=int, nargs="+", default=[100, 300])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "spectral.json"
    )
    args = parser.parse_args()
    if not args.shape.exists():
        raise SystemExit(f"shape not found: {args.shape} (needs ../shared/data)")
    res = bench(args.shape, args.k, args.repeats)
    report = {
        "command": "python benchmarks/spectral.py "
        + " ".join(["--k", *map(str, args.k), "--repeats", str(args.repeats)]),
        "shape": str(args.shape.name),
        "machine": {
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "numpy": np.__version__,
            "scipy": scipy.__version__,
        },
        "results": res,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2))
    print(f"{res['n_vertices']} vertices, operator {res['operator_used']}")
    load_ms, op_ms = (res[key]["median_s"] * 1e3 for key in ("load", "operator"))
    print(f"load {load_ms:.1f} ms, operator {op_ms:.1f} ms")
    for k, r in res["per_k"].items():
        parts = [
            f"{name} {v['median_s'] * 1e3:.1f} ms" for name, v in r.items() if isinstance(v, dict)
        ]
        print(f"K={k}: " + ", ".join(parts) + f", speedup {r['speedup_vs_baseline']:.2f}x")


if __name__ == "__main__":
    main()
