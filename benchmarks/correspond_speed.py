"""``/correspond`` with ``method=fmap`` over HTTP against pyFM, on FAUST_r test pairs.

Pairs: consecutive FAUST_r test shapes (080-081, 082-083, ...; about 5000
vertices each), uploaded as their OFF files.

* ours, cold: one ``POST /correspond`` with both files, on a server that has
  never seen them (operator, two K = 300 eigenbases, LSCNN2 descriptors,
  functional map with orientation term, ZoomOut, final map);
* ours, warm: the same pair again by ``source_id``/``target_id`` (spectra and
  descriptors cached; the functional map is computed anew);
* pyFM (``pip install pyfmaps``; in this process, one core of BLAS like the
  server): its documented pipeline, ``TriMesh(area_normalize=True)``,
  ``FunctionalMapping.preprocess(n_descr=100, descr_type="WKS",
  subsample_step=5, k_process=200)``, ``fit(K=(35, 35), w_descr=1, w_lap=1e-2,
  w_dcomm=1e-1)``, ``zoomout_refine(nit=15)``, ``get_p2p()``: everything from the
  files to the map, like our cold request.

Quality for both: mean geodesic error (unit area, heat method) of the map at
1000 fixed template points (``.vts`` ground truth), in units of sqrt(area).

    python -m benchmarks.correspond_speed [--pairs 10] [--match-threads 1] [--no-pyfm]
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

from benchmarks.live import server

ROOT = Path(__file__).resolve().parents[1]


def pyfm_map(path_src: Path, path_tgt: Path) -> np.ndarray:
    """pyFM's map source -> target (its ``p2p_21`` with mesh1 = target)."""
    from pyFM.functional import FunctionalMapping
    from pyFM.mesh import TriMesh

    mesh1 = TriMesh(str(path_tgt), area_normalize=True, center=False)
    mesh2 = TriMesh(str(path_src), area_normalize=True, center=False)
    model = FunctionalMapping(mesh1, mesh2)
    model.preprocess(n_descr=100, descr_type="WKS", subsample_step=5, k_process=200)
    model.fit(K=(35, 35), w_descr=1e0, w_lap=1e-2, w_dcomm=1e-1, w_orient=0)
    model.zoomout_refine(nit=15, step=1)
    return np.asarray(model.get_p2p(n_jobs=1))


def main() -> None:
    from threadpoolctl import threadpool_limits

    from lscnn.training.data import load_items, split
    from lscnn.training.geodesics import geodesics_from

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--pairs", type=int, default=10)
    parser.add_argument("--points", type=int, default=1000)
    parser.add_argument("--no-pyfm", action="store_true")
    parser.add_argument(
        "--match-threads", type=int, default=None, help="LSCNN_MATCH_THREADS (default: its)"
    )
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks/results/correspond_speed.json"
    )
    args = parser.parse_args()
    refs = split("faust_r", "test")
    pairs = [(refs[2 * i], refs[2 * i + 1]) for i in range(min(args.pairs, len(refs) // 2))]
    from lscnn.spectrum import SpectralSettings

    items = {it.ref.name: it for it in load_items(refs, SpectralSettings(k=300))}
    rng = np.random.default_rng(0)
    first = items[pairs[0][0].name]
    pts = np.sort(rng.choice(first.t2v.shape[0], size=args.points, replace=False))

    def error(p2p_12: np.ndarray, src: str, tgt: str) -> float:
        s, t = items[src], items[tgt]
        geo = geodesics_from(t, t.t2v[pts])
        return float(np.mean(geo[np.arange(len(pts)), p2p_12[s.t2v[pts]]]))

    res: dict[str, Any] = {
        "command": f"python -m benchmarks.correspond_speed --pairs {args.pairs}"
        + ("" if args.match_threads is None else f" --match-threads {args.match_threads}")
        + (" --no-pyfm" if args.no_pyfm else ""),
        "pairs": [(a.name, b.name) for a, b in pairs],
    }
    cold, warm, err_ours, n_vertices = [], [], [], []
    env = {} if args.match_threads is None else {"LSCNN_MATCH_THREADS": str(args.match_threads)}
    with server(env) as (base, _), httpx.Client(base_url=base, timeout=300) as client:
        res["model"] = client.get("/models").json()["default"]
        for a, b in pairs:
            files = {"source": (a.path.name, a.path.read_bytes())}
            files["target"] = (b.path.name, b.path.read_bytes())
            t0 = time.perf_counter()
            r = client.post("/correspond", files=files, data={"method": "fmap"})
            cold.append(time.perf_counter() - t0)
            r.raise_for_status()
            body = r.json()
            n_vertices.append((body["n_source"], body["n_target"]))
            err_ours.append(error(np.asarray(body["map"]), a.name, b.name))
            ids = {"source_id": body["source_id"], "target_id": body["target_id"]}
            t0 = time.perf_counter()
            r = client.post("/correspond", data={**ids, "method": "fmap"})
            warm.append(time.perf_counter() - t0)
            r.raise_for_status()
    res["n_vertices"] = n_vertices
    res["ours_cold"] = {"p50_s": statistics.median(cold), "runs_s": cold}
    res["ours_warm"] = {"p50_s": statistics.median(warm), "runs_s": warm}
    res["ours_mean_geodesic_error"] = float(np.mean(err_ours))
    if not args.no_pyfm:
        try:
            import pyFM  # noqa: F401
        except ImportError:
            res["pyfm"] = "not installed (pip install pyfmaps)"
        else:
            times, errs = [], []
            with threadpool_limits(limits=1):
                for a, b in pairs:
                    t0 = time.perf_counter()
                    p2p = pyfm_map(a.path, b.path)
                    times.append(time.perf_counter() - t0)
                    errs.append(error(p2p, a.name, b.name))
            res["pyfm"] = {
                "p50_s": statistics.median(times),
                "runs_s": times,
                "mean_geodesic_error": float(np.mean(errs)),
            }
            res["speedup_cold_vs_pyfm"] = res["pyfm"]["p50_s"] / res["ours_cold"]["p50_s"]
    res["targets"] = {"fmap_p50_le_1.5s_cold": res["ours_cold"]["p50_s"] <= 1.5}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2) + "\n")
    line = (
        f"ours: cold p50 {res['ours_cold']['p50_s']:.2f} s, warm "
        f"{res['ours_warm']['p50_s']:.2f} s, error {res['ours_mean_geodesic_error']:.4f}"
    )
    if isinstance(res.get("pyfm"), dict):
        line += (
            f"; pyFM {res['pyfm']['p50_s']:.2f} s, error {res['pyfm']['mean_geodesic_error']:.4f}"
        )
    print(line)


if __name__ == "__main__":
    main()
