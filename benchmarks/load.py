"""A mixed-workload load run against ``lscnn serve`` on 127.0.0.1.

Before the clock starts, four FAUST_r test shapes are stored (``POST /shapes``)
and their default-model descriptors computed. Then ``--clients`` threads, each
with its own HTTP connection, send requests back to back for ``--seconds``:

=================================  ======
cold ``POST /descriptors`` (a new  10%
rigid motion of FAUST tr_reg_080,
6890 vertices, never seen before)
warm ``POST /descriptors`` by id    40%
warm ``POST /similarity`` by id     25%
``POST /correspond`` nn by ids      15%
``POST /correspond`` fmap by ids    10%
=================================  ======

The cold uploads (300 of them) are made before the clock starts, so building
them is not timed. A 503 is answered by waiting its ``Retry-After`` capped at 0.2 s (to keep the
pressure on) and counted. The report gives, per endpoint, requests/s, the
status codes and p50/p99 latency, and for 503s how fast they came back.

    python -m benchmarks.load --clients 4 --seconds 60
    python -m benchmarks.load --clients 16 --seconds 30 --tag overload
"""

from __future__ import annotations

import argparse
import json
import threading
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

import httpx
import numpy as np

from benchmarks.live import server
from benchmarks.service_latency import moved_ply
from lscnn.io import load_shape

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
NPY = {"accept": "application/x-npy"}
MIX = (("cold", 0.10), ("warm", 0.40), ("similarity", 0.25), ("nn", 0.15), ("fmap", 0.10))


def percentile(xs: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(xs), q)) if xs else float("nan")


def run(
    base: str, clients: int, seconds: float, seed: int = 0, n_cold: int = 300
) -> dict[str, Any]:
    shape = load_shape(DATA / "FAUST" / "off" / "tr_reg_080.off")
    faces = shape.faces
    if faces is None:
        raise ValueError("expected a mesh")
    ids: list[str] = []
    with httpx.Client(base_url=base, timeout=300) as c:
        for name in ("tr_reg_080", "tr_reg_081", "tr_reg_082", "tr_reg_083"):
            body = (DATA / "FAUST_r" / "off" / f"{name}.off").read_bytes()
            sid = c.post("/shapes", files={"file": (f"{name}.off", body)}).json()["shape_id"]
            c.post("/descriptors", data={"shape_id": sid}, headers=NPY).raise_for_status()
            ids.append(sid)
    # never-seen shapes for the cold requests, made in advance so that building them
    # (under the client's GIL) is not timed
    bodies = [moved_ply(shape.vertices, faces, 10_000 + seed * 1000 + i) for i in range(n_cold)]
    lock = threading.Lock()
    lat: dict[tuple[str, int], list[float]] = defaultdict(list)
    errors: list[str] = []
    counter = [0]
    deadline = time.monotonic() + seconds

    def request(c: httpx.Client, kind: str, rng: np.random.Generator) -> httpx.Response:
        a, b = rng.choice(len(ids), size=2, replace=False)
        if kind == "cold":
            with lock:
                counter[0] += 1
                n = counter[0]
            body = bodies[n % len(bodies)]  # made before the clock started
            return c.post("/descriptors", files={"file": ("s.ply", body)}, headers=NPY)
        if kind == "warm":
            return c.post("/descriptors", data={"shape_id": ids[a]}, headers=NPY)
        if kind == "similarity":
            v = [int(rng.integers(0, 4000))]
            return c.post("/similarity", data={"shape_id": ids[a], "vertex": v}, headers=NPY)
        method = "nn" if kind == "nn" else "fmap"
        data = {"source_id": ids[a], "target_id": ids[b], "method": method}
        return c.post("/correspond", data=data, headers=NPY)

    def client(i: int) -> None:
        rng = np.random.default_rng(seed + i)
        kinds = [k for k, _ in MIX]
        weights = np.asarray([w for _, w in MIX])
        with httpx.Client(base_url=base, timeout=300) as c:
            while time.monotonic() < deadline:
                kind = kinds[int(rng.choice(len(kinds), p=weights))]
                t0 = time.perf_counter()
                try:
                    r = request(c, kind, rng)
                    status = r.status_code
                except httpx.HTTPError as exc:
                    with lock:
                        errors.append(f"{kind}: {type(exc).__name__}: {exc}")
                    continue
                dt = time.perf_counter() - t0
                with lock:
                    lat[(kind, status)].append(dt)
                if status == 503:
                    time.sleep(min(0.2, float(r.headers.get("retry-after", "1"))))

    threads = [threading.Thread(target=client, args=(i,)) for i in range(clients)]
    t_start = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    elapsed = time.monotonic() - t_start
    per: dict[str, Any] = {}
    for kind, _ in MIX:
        ok = lat.get((kind, 200), [])
        codes = {str(s): len(v) for (k, s), v in lat.items() if k == kind}
        busy = lat.get((kind, 503), [])
        per[kind] = {
            "status_counts": codes,
            "ok_per_s": len(ok) / elapsed,
            "ok_p50_s": percentile(ok, 50),
            "ok_p99_s": percentile(ok, 99),
            "503_p50_s": percentile(busy, 50),
            "503_p99_s": percentile(busy, 99),
        }
    all_codes: dict[str, int] = defaultdict(int)
    for (_, s), v in lat.items():
        all_codes[str(s)] += len(v)
    return {
        "clients": clients,
        "seconds": elapsed,
        "requests_per_s": sum(all_codes.values()) / elapsed,
        "ok_per_s": all_codes.get("200", 0) / elapsed,
        "status_counts": dict(all_codes),
        "5xx_other_than_503": sum(v for s, v in all_codes.items() if s[0] == "5" and s != "503"),
        "transport_errors": errors[:20],
        "n_transport_errors": len(errors),
        "endpoints": per,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--clients", type=int, default=4)
    parser.add_argument("--seconds", type=float, default=60)
    parser.add_argument("--tag", default="")
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    out = args.out or ROOT / "benchmarks/results" / f"load_{args.clients}clients.json"
    with server() as (base, _):
        res = run(base, args.clients, args.seconds)
    res["command"] = (
        f"python -m benchmarks.load --clients {args.clients} --seconds {args.seconds:g}"
    )
    res["server"] = "lscnn serve defaults: 2 workers, queue 8, single-threaded BLAS"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=2) + "\n")
    print(
        f"{args.clients} clients, {res['seconds']:.0f} s: {res['requests_per_s']:.1f} req/s, "
        f"codes {res['status_counts']}, transport errors {res['n_transport_errors']}"
    )
    for kind, r in res["endpoints"].items():
        print(
            f"  {kind:10s} {r['ok_per_s']:6.2f}/s p50 {r['ok_p50_s'] * 1e3:7.0f} ms "
            f"p99 {r['ok_p99_s'] * 1e3:7.0f} ms  503 p50 {r['503_p50_s'] * 1e3:5.1f} ms "
            f"{r['status_counts']}"
        )


if __name__ == "__main__":
    main()
