"""A 200K-vertex mesh end to end, and what the proxy costs in accuracy.

The big mesh is FAUST ``tr_reg_080`` (6890 vertices) subdivided twice (midpoints,
110K vertices) and then 40% of its faces split 1-to-3 at their centroids: 198K
vertices, a valid manifold mesh whose first 6890 vertices are the original
ones, so every original vertex has an exact counterpart.

* Speed and memory: a live ``lscnn serve`` gets the mesh as binary PLY on
  ``POST /descriptors`` (default model, ``.npy`` back). Wall time is taken in
  the client; peak memory is the server process's ``VmHWM`` (its whole life,
  start-up included), next to its value before the request.
* Accuracy, in process with the same code path (registry model on a proxy,
  carried back): at the 6890 original vertices, the median descriptor distance
  to the original-resolution descriptors, divided by the median distance of
  random vertex pairs; and nearest-neighbour correspondence accuracy at
  r = 0.05 (heat-method geodesics, unit area) from the source to the 19 other
  FAUST test shapes (081-099, original resolution) on 1000 fixed points, for
  the big source and for the original source.

    python -m benchmarks.big_mesh [--repeats 3]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import trimesh

from benchmarks.live import peak_rss_bytes, ply_bytes, server
from lscnn.io import load_shape
from lscnn.shape import Shape

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"


def big_faust(path: Path, seed: int = 0) -> Shape:
    """``path`` subdivided to about 200K vertices, original vertices first."""
    shape = load_shape(path)
    if shape.faces is None:
        raise ValueError(f"expected a mesh, got a point cloud from {path}")
    v, f = shape.vertices, shape.faces
    for _ in range(2):
        v, f = (np.asarray(a) for a in trimesh.remesh.subdivide(v, f))
    rng = np.random.default_rng(seed)
    sel = rng.random(len(f)) < 0.4
    centre = v[f[sel]].mean(axis=1)
    new = np.arange(len(v), len(v) + len(centre))
    fs = f[sel]
    split = [np.stack([fs[:, a], fs[:, b], new], axis=1) for a, b in ((0, 1), (1, 2), (2, 0))]
    return Shape(np.concatenate([v, centre]), np.concatenate([f[~sel], *split]))


def http_run(big: Shape, repeats: int) -> dict[str, Any]:
    body = ply_bytes(big.vertices, big.faces)
    out: dict[str, Any] = {"upload_bytes": len(body)}
    runs, peaks = [], []
    for i in range(repeats):
        with server() as (base, proc), httpx.Client(base_url=base, timeout=300) as client:
            before = peak_rss_bytes(proc.pid)
            # a fresh server each time: cold caches, and a peak that is this request's
            t0 = time.perf_counter()
            r = client.post(
                "/descriptors",
                files={"file": (f"big{i}.ply", body)},
                headers={"accept": "application/x-npy"},
            )
            runs.append(time.perf_counter() - t0)
            r.raise_for_status()
            peaks.append(peak_rss_bytes(proc.pid))
            out["server_rss_before_bytes"] = before
            out["model"] = client.get("/models").json()["default"]
            meta = client.post("/descriptors", data={"shape_id": _shape_id(client, body)}).json()
            out["computed_on"] = meta["computed_on"]
    out["end_to_end_s"] = {"median": statistics.median(runs), "runs": runs}
    out["server_peak_rss_bytes"] = {"max": max(peaks), "runs": peaks}
    return out


def _shape_id(client: httpx.Client, body: bytes) -> str:
    return str(client.post("/shapes", files={"file": ("b.ply", body)}).json()["shape_id"])


def accuracy(big: Shape, n_points: int = 1000) -> dict[str, Any]:
    from lscnn.metrics import nearest_neighbors
    from lscnn.proxy import make_proxy
    from lscnn.registry import ModelRegistry
    from lscnn.spectrum import SpectralShape, SpectrumCache
    from lscnn.training.data import CACHE_DIR, load_items, split
    from lscnn.training.geodesics import geodesics_from

    model = ModelRegistry.discover().get(None)
    items = load_items(split("faust", "test"), model.settings)
    source, targets = items[0], items[1:]
    n = source.shape.n_vertices
    cache = SpectrumCache(len(items), CACHE_DIR)
    desc_orig = model.describe(SpectralShape(source.shape, model.settings, cache))
    t0 = time.perf_counter()
    proxy = make_proxy(big)
    t_proxy = time.perf_counter() - t0
    desc_big = proxy.transfer(model.describe(SpectralShape(proxy.shape, model.settings)))[:n]
    rng = np.random.default_rng(0)
    d_same = np.linalg.norm(desc_big - desc_orig, axis=1)
    a, b = rng.integers(0, n, size=(2, 20000))
    d_rand = np.linalg.norm(desc_orig[a] - desc_orig[b], axis=1)
    pts = np.sort(rng.choice(source.t2v.shape[0], size=n_points, replace=False))
    src = source.t2v[pts]  # template points on the source (the big mesh's first n vertices)
    acc: dict[str, list[float]] = {"original": [], "big_via_proxy": []}
    for tgt in targets:
        d_t = model.describe(SpectralShape(tgt.shape, model.settings, cache))
        geo = geodesics_from(tgt, tgt.t2v[pts])
        for name, d_s in (("original", desc_orig), ("big_via_proxy", desc_big)):
            hit, _ = nearest_neighbors(d_s[src], d_t)
            acc[name].append(float(np.mean(geo[np.arange(n_points), hit] <= 0.05)))
    return {
        "model": model.name,
        "proxy_vertices": proxy.shape.n_vertices,
        "proxy_build_s": t_proxy,
        "median_descriptor_distance_at_original_vertices": float(np.median(d_same)),
        "median_descriptor_distance_random_pairs": float(np.median(d_rand)),
        "ratio": float(np.median(d_same) / np.median(d_rand)),
        "acc_r005_mean_over_targets": {k: float(np.mean(v)) for k, v in acc.items()},
        "acc_r005_per_target": acc,
        "targets": [t.ref.name for t in targets],
        "points": n_points,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--skip-accuracy", action="store_true")
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks/results/big_mesh.json")
    args = parser.parse_args()
    big = big_faust(DATA / "FAUST" / "off" / "tr_reg_080.off")
    res: dict[str, Any] = {
        "command": f"python -m benchmarks.big_mesh --repeats {args.repeats}",
        "mesh": "FAUST tr_reg_080 subdivided (2x midpoint + 40% 1-to-3)",
        "n_vertices": big.n_vertices,
        "n_faces": int(big.faces.shape[0]) if big.faces is not None else 0,
    }
    res["http"] = http_run(big, args.repeats)
    if not args.skip_accuracy:
        res["accuracy"] = accuracy(big)
    res["targets"] = {
        "end_to_end_le_15s": res["http"]["end_to_end_s"]["median"] <= 15.0,
        "peak_memory_le_4GiB": res["http"]["server_peak_rss_bytes"]["max"] <= 4 * 2**30,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2) + "\n")
    h = res["http"]
    print(
        f"{big.n_vertices} vertices: {h['end_to_end_s']['median']:.2f} s end to end, "
        f"peak RSS {h['server_peak_rss_bytes']['max'] / 2**30:.2f} GiB"
    )
    if "accuracy" in res:
        a = res["accuracy"]
        print(
            f"descriptor distance ratio {a['ratio']:.3f}; acc@0.05 "
            + ", ".join(f"{k} {v:.3f}" for k, v in a["acc_r005_mean_over_targets"].items())
        )


if __name__ == "__main__":
    main()
