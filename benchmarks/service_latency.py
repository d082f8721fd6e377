"""Cold and warm ``POST /descriptors`` over HTTP on a running server.

Starts ``lscnn serve`` (shipped models, default ``lscnn2``, fresh cache) on
127.0.0.1 and posts ``FAUST/off/tr_reg_080.off`` (6890 vertices) as binary PLY:

* cold: every request uploads a new random rigid motion of the shape, so its
  content hash is new and everything (parse, operator, K = 300 eigenbasis,
  geometry vectors, ONNX) is computed; the shape is intrinsically the same,
  so every run does the same work;
* warm: the same request by ``shape_id`` (descriptors cached in memory);
* warm-recompute: ``shape_id`` with another model over the cached spectrum
  (``hks``), the cost of a new descriptor on a stored shape.

Responses are ``.npy`` (``Accept: application/x-npy``); JSON is timed too.
Each figure is the median (p50) and p90 over ``--cold`` / ``--warm`` requests,
timed in the client, end to end. Server-side stage times come from /metrics.

    python -m benchmarks.service_latency [--cold 7] [--warm 30]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from pathlib import Path
from typing import Any

import httpx
import numpy as np

from benchmarks.live import ply_bytes, server
from lscnn.io import load_shape

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_SHAPE = ROOT.parent / "shared" / "data" / "FAUST" / "off" / "tr_reg_080.off"
NPY = {"accept": "application/x-npy"}
DEFAULT_OUT = ROOT / "benchmarks" / "results" / "service_latency.json"


def moved_ply(vertices: np.ndarray, faces: np.ndarray, seed: int) -> bytes:
    """The mesh after a random rotation and translation, as binary PLY."""
    rng = np.random.default_rng(seed)
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] *= -1
    v = vertices @ q.T + rng.normal(size=3)
    return ply_bytes(v, faces)


def _rel(path: Path) -> Path:
    return path.relative_to(ROOT) if path.is_relative_to(ROOT) else path


def stats(runs: list[float]) -> dict[str, Any]:
    runs_sorted = sorted(runs)
    p90 = runs_sorted[min(len(runs) - 1, int(np.ceil(0.9 * len(runs))) - 1)]
    return {"p50_s": statistics.median(runs), "p90_s": p90, "n": len(runs), "runs_s": runs}


def stage_medians(metrics_text: str) -> dict[str, float]:
    """Mean server-side time per stage from the Prometheus histogram sums and counts."""
    sums: dict[str, float] = {}
    counts: dict[str, float] = {}
    for line in metrics_text.splitlines():
        if line.startswith("lscnn_stage_seconds_sum") or line.startswith(
            "lscnn_stage_seconds_count"
        ):
            name, value = line.rsplit(" ", 1)
            stage = name.split('stage="')[1].split('"')[0]
            (sums if "_sum" in name else counts)[stage] = float(value)
    return {k: sums[k] / counts[k] for k in sums if counts.get(k)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--shape", type=Path, default=DEFAULT_SHAPE)
    parser.add_argument("--cold", type=int, default=7)
    parser.add_argument("--warm", type=int, default=30)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args()
    shape = load_shape(args.shape)
    if shape.faces is None:
        raise ValueError(f"expected a mesh, got a point cloud from {args.shape}")
    v, f = shape.vertices, shape.faces
    bodies = [moved_ply(v, f, seed) for seed in range(args.cold + 1)]
    env = " ".join(f"{k}={v}" for k, v in sorted(os.environ.items()) if k.startswith("LSCNN_"))
    out = args.out.resolve()
    res: dict[str, Any] = {
        "command": (env + " " if env else "")
        + f"python -m benchmarks.service_latency --cold {args.cold} --warm {args.warm}"
        + (f" --out {_rel(out)}" if out != DEFAULT_OUT else ""),
        "shape": str(args.shape.name),
        "n_vertices": int(v.shape[0]),
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version()},
    }
    with server() as (base, _), httpx.Client(base_url=base, timeout=120) as client:
        model = client.get("/models").json()["default"]
        res["model"] = model
        # one untimed request loads the ONNX session and warms the allocator
        r = client.post("/descriptors", files={"file": ("w.ply", bodies[-1])}, headers=NPY)
        r.raise_for_status()
        cold, ids = [], []
        for body in bodies[:-1]:
            t0 = time.perf_counter()
            r = client.post("/descriptors", files={"file": ("s.ply", body)}, headers=NPY)
            cold.append(time.perf_counter() - t0)
            r.raise_for_status()
            r2 = client.post("/shapes", files={"file": ("s.ply", body)})
            ids.append(r2.json()["shape_id"])
        res["cold_npy"] = stats(cold)
        res["server_stage_mean_s"] = stage_medians(client.get("/metrics").text)
        sid = ids[0]
        for name, headers in (("warm_npy", NPY), ("warm_json", {})):
            runs = []
            for _ in range(args.warm):
                t0 = time.perf_counter()
                r = client.post("/descriptors", data={"shape_id": sid}, headers=headers)
                runs.append(time.perf_counter() - t0)
                r.raise_for_status()
            res[name] = stats(runs)
        runs = []
        for i in range(min(args.cold, len(ids))):
            t0 = time.perf_counter()
            r = client.post("/descriptors", data={"shape_id": ids[i], "model": "hks"}, headers=NPY)
            runs.append(time.perf_counter() - t0)
            r.raise_for_status()
        res["warm_new_model_hks_npy"] = stats(runs)
    res["targets"] = {
        "cold_p50_le_1s": res["cold_npy"]["p50_s"] <= 1.0,
        "warm_p50_le_100ms": res["warm_npy"]["p50_s"] <= 0.1,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2) + "\n")
    print(
        f"{model}: cold p50 {res['cold_npy']['p50_s'] * 1e3:.0f} ms, "
        f"warm p50 {res['warm_npy']['p50_s'] * 1e3:.1f} ms (npy), "
        f"{res['warm_json']['p50_s'] * 1e3:.1f} ms (json); stages "
        + ", ".join(f"{k} {v * 1e3:.0f} ms" for k, v in res["server_stage_mean_s"].items())
    )


if __name__ == "__main__":
    main()
