"""The ONNX stage alone: vertices per second of onnxruntime next to the torch
module in the same process, and the parity between them.

For each shipped model (``lscnn/models/*.onnx`` with a checkpoint in
``lscnn/models/checkpoints/``) and each N in ``--n``: inputs at the scale of a
unit-area shape (A-orthonormal-sized eigenvectors, eigenvalues up to 3400,
geometry vectors from the core), median of ``--repeats`` runs. Writes
``benchmarks/results/onnx_stage.json``.

    python benchmarks/onnx_stage.py [--n 500 6890 20000 50000] [--repeats 5]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def inputs(n: int, k: int, m: int, interval: tuple[float, float], seed: int = 0) -> tuple:
    from lscnn.descriptors import geometry_vectors

    rng = np.random.default_rng(seed)
    evecs = rng.normal(size=(n, k)).astype(np.float32)
    evecs[:, 0] = 1.0
    evals = np.sort(rng.uniform(0, 3400, k)).astype(np.float32)
    evals[0] = 0.0
    mass = np.full(n, 1.0 / n, np.float32)
    geo = geometry_vectors(evals, evecs, m=m, interval=interval).astype(np.float32)
    return geo, evecs, evals, mass


def median_time(fn: Any, repeats: int) -> float:
    fn()  # warm-up
    runs = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        runs.append(time.perf_counter() - t0)
    return statistics.median(runs)


def main() -> None:
    import torch

    from lscnn.export.export import load_checkpoint
    from lscnn.registry import OnnxDescriptor

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--n", type=int, nargs="+", default=[500, 6890, 20000, 50000])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--models", type=Path, default=ROOT / "lscnn" / "models")
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks/results/onnx_stage.json")
    args = parser.parse_args()
    torch.set_num_threads(os.cpu_count() or 1)
    results: dict[str, Any] = {}
    for path in sorted(args.models.glob("*.onnx")):
        onnx_model = OnnxDescriptor(path)
        ck = args.models / "checkpoints" / f"{path.stem}.pt"
        if not ck.exists():
            continue
        cfg, module, _ = load_checkpoint(ck)
        per_n = {}
        for n in args.n:
            arrs = inputs(n, cfg.spectral.k, cfg.m, cfg.spectral.bspline_interval, seed=n)
            if cfg.n_orientation:  # orientation channels: standard normal, like their stats
                extra = np.random.default_rng(n).normal(size=(n, cfg.n_orientation))
                arrs = (np.hstack([arrs[0], extra.astype(np.float32)]), *arrs[1:])
            tens = [torch.from_numpy(a) for a in arrs]
            with torch.no_grad():
                ref = module(*tens).numpy()
                t_torch = median_time(partial(module, *tens), args.repeats)
            got = onnx_model.run(*arrs)
            t_onnx = median_time(partial(onnx_model.run, *arrs), args.repeats)
            scale = float(np.abs(ref).max())
            per_n[str(n)] = {
                "onnx_s": t_onnx,
                "torch_s": t_torch,
                "onnx_vertices_per_s": n / t_onnx,
                "torch_vertices_per_s": n / t_torch,
                "max_abs_diff": float(np.abs(got - ref).max()),
                "descriptor_scale": scale,
                "max_abs_diff_over_scale": float(np.abs(got - ref).max()) / scale,
            }
            print(path.stem, n, {k: round(v, 6) for k, v in per_n[str(n)].items()})
        results[path.stem] = per_n
    report = {
        "command": "python benchmarks/onnx_stage.py",
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version()},
        "inputs": "synthetic unit-area-scale arrays (see docstring); K = 300, M = 150, "
        "plus standard-normal orientation channels for the models that read them",
        "results": results,
    }
    args.out.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
