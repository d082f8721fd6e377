"""``/correspond`` on a pair of big meshes over HTTP: time, status and server memory.

Two FAUST_r test shapes (080 -> 081 by default) midpoint-subdivided twice (about
80K vertices each, the same surfaces) are sent to a fresh ``lscnn serve`` with its
default settings (request timeout 120 s; shapes above ``LSCNN_PROXY_ABOVE`` get
their spectrum on a simplified proxy). Records the status, the seconds of the cold
request and of a warm one by id, what each shape was computed on, and the server's
peak RSS; the error of the map at 1000 template points (Euclidean, in units of
sqrt(area), as a sanity check). ``--cut KEEP`` sends the source cut by a random plane to
that share of its vertices (``benchmarks.robustness.cut_plane``, seed 0): a pair whose
fmap candidates are not accepted, so the finalists and the polish of a part run on the
proxies (the template points cut away are not evaluated).

    python -m benchmarks.big_pair [--source tr_reg_080 --target tr_reg_081] [--cut 0.75]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import httpx
import numpy as np
import trimesh

from benchmarks.live import peak_rss_bytes, ply_bytes, server

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data" / "FAUST_r"


def load(name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vertices and faces subdivided twice, and the template points' vertex ids (kept)."""
    m = trimesh.load(DATA / "off" / f"{name}.off", process=False)
    if not isinstance(m, trimesh.Trimesh):
        raise TypeError(f"expected a triangle mesh in {name}.off, got {type(m).__name__}")
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    for _ in range(2):  # midpoint subdivision keeps the original vertices first
        v, f = trimesh.remesh.subdivide(v, f)
    t2v = np.loadtxt(DATA / "corres" / f"{name}.vts", dtype=np.int64) - 1
    return v, f, t2v


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--source", default="tr_reg_080")
    parser.add_argument("--target", default="tr_reg_081")
    parser.add_argument("--cut", type=float, default=None, help="keep this share of the source")
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks/results/big_pair.json")
    args = parser.parse_args(argv)
    v1, f1, t1 = load(args.source)
    v2, f2, t2 = load(args.target)
    pts = np.sort(np.random.default_rng(0).choice(len(t1), 1000, replace=False))
    if args.cut is not None:
        from benchmarks.robustness import cut_plane

        part = cut_plane(v1, f1, np.random.default_rng(0), keep=args.cut)
        assert part.faces is not None  # a cut mesh stays a mesh
        v1, f1 = part.vertices, part.faces
        t1 = part.vertex_map[t1]
        pts = pts[t1[pts] >= 0]
    scale = np.sqrt(trimesh.Trimesh(v2, f2, process=False).area)
    with server() as (base, proc), httpx.Client(base_url=base, timeout=600) as client:
        t0 = time.perf_counter()
        r = client.post(
            "/correspond",
            files={"source": ("a.ply", ply_bytes(v1, f1)), "target": ("b.ply", ply_bytes(v2, f2))},
        )
        cold = time.perf_counter() - t0
        body = r.json()
        out: dict[str, object] = {"status": r.status_code, "cold_seconds": cold}
        if r.status_code == 200:
            p2p = np.asarray(body["map"])
            err = np.linalg.norm(v2[p2p[t1[pts]]] - v2[t2[pts]], axis=1) / scale
            t0 = time.perf_counter()
            w = client.post(
                "/correspond", data={"source_id": body["source_id"], "target_id": body["target_id"]}
            )
            out |= {
                "warm_status": w.status_code,
                "warm_seconds": time.perf_counter() - t0,
                "mean_euclidean_error": float(err.mean()),
                "evaluated_points": int(pts.size),
                **{k: body.get(k) for k in ("model", "init", "repaired", "slope")},
                **{k: body[k] for k in ("n_source", "n_target")},
                **{k: body[k] for k in ("source_computed_on", "target_computed_on")},
            }
        else:
            out["error"] = body
        out["server_peak_rss_bytes"] = peak_rss_bytes(proc.pid)
    given = sys.argv[1:] if argv is None else argv
    report = {
        "command": " ".join(["python -m benchmarks.big_pair", *given]),
        "protocol": f"FAUST_r {args.source} -> {args.target}, each midpoint-subdivided twice"
        + ("" if args.cut is None else f", the source cut by a plane to {args.cut} of its vertices")
        + "; default server settings; cold = both uploads in one POST /correspond (fmap, "
        "model auto), warm = the same pair by id",
        "result": out,
    }
    args.out.write_text(json.dumps(report, indent=2))
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
