"""Abuse benchmark: the attacks of issue 24 and the hostile test corpus against a live server.

Starts ``lscnn serve`` (``benchmarks.live``) with a small disk cache
(``LSCNN_CACHE_DISK_ENTRIES=5``, ``LSCNN_CACHE_MAX_BYTES``) and CORS on, sends every
case, and records for each: the status and error code, the seconds to the answer,
the peak resident memory of the server and all its child processes together
(sampled every 20 ms while the case runs), whether an ordinary request (a fresh
642-vertex mesh to ``/descriptors``) was served within 2 s afterwards, and the
cache folder's size. Writes ``benchmarks/results/abuse.json`` and prints the
Markdown table of the results README ("Abuse").

    python -m benchmarks.abuse                     # every case (a few minutes)
    python -m benchmarks.abuse --only soup --out /tmp/abuse.json

Targets (issue 24): every case answered (4xx or 2xx) within the request timeout, the
next ordinary request served within 2 s, peak RSS <= 1.5 GiB + 4 x the upload, the
cache folder within its byte budget, no 5xx other than 503 ``overloaded``/``timeout``.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import trimesh

from benchmarks.live import server

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "abuse.json"
DATA = ROOT.parent / "shared" / "data"
log = logging.getLogger("benchmarks.abuse")

TIMEOUT_S = 60.0
CACHE_MAX_BYTES = 64 * 2**20
ORIGIN = "https://viewer.example"
GIB = 2**30


# ---------------------------------------------------------------------------
# memory of a process tree (Linux /proc)


def _children(pid: int) -> list[int]:
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as fh:
                ppid = int(fh.read().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        if ppid == pid:
            out.append(int(entry))
    return out


def tree_rss(pid: int) -> int:
    """Resident bytes of ``pid`` and all its descendants now."""
    total, todo = 0, [pid]
    while todo:
        p = todo.pop()
        try:
            for line in Path(f"/proc/{p}/status").read_text().splitlines():
                if line.startswith("VmRSS:"):
                    total += int(line.split()[1]) * 1024
        except OSError:
            continue
        todo.extend(_children(p))
    return total


class PeakRSS:
    """Sample :func:`tree_rss` in a thread; ``peak`` is the largest sum seen."""

    def __init__(self, pid: int, every: float = 0.02):
        self.pid, self.every, self.peak = pid, every, 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        while not self._stop.is_set():
            self.peak = max(self.peak, tree_rss(self.pid))
            self._stop.wait(self.every)

    def __enter__(self) -> PeakRSS:
        self.peak = tree_rss(self.pid)
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()
        self.peak = max(self.peak, tree_rss(self.pid))


def folder_bytes(folder: Path) -> int:
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file())


# ---------------------------------------------------------------------------
# files


def ply(vertices: np.ndarray, faces: np.ndarray | None = None) -> bytes:
    """Binary little-endian PLY, written with numpy (millions of faces in milliseconds)."""
    head = (
        "ply\nformat binary_little_endian 1.0\n"
        f"element vertex {len(vertices)}\nproperty float x\nproperty float y\nproperty float z\n"
    )
    body = np.asarray(vertices, dtype="<f4").tobytes()
    if faces is not None:
        head += f"element face {len(faces)}\nproperty list uchar int vertex_indices\n"
        rec = np.empty(len(faces), dtype=[("n", "u1"), ("v", "<i4", (3,))])
        rec["n"], rec["v"] = 3, faces
        body += rec.tobytes()
    return (head + "end_header\n").encode() + body


def soup(n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    v = (rng.normal(size=(n, 1, 3)) * 5 + rng.normal(size=(n, 3, 3))).reshape(-1, 3)
    return v, np.arange(3 * n).reshape(n, 3)


def grid(side: int = 20) -> tuple[np.ndarray, np.ndarray]:
    x, y = np.meshgrid(np.arange(side), np.arange(side))
    v = np.stack([x.ravel(), y.ravel(), np.zeros(side * side)], axis=1).astype(float)
    i = (np.arange(side - 1)[:, None] * side + np.arange(side - 1)).ravel()
    f = np.concatenate(
        [np.stack([i, i + 1, i + side], 1), np.stack([i + 1, i + side + 1, i + side], 1)]
    )
    return v, f


def faust_r_mesh() -> tuple[np.ndarray, np.ndarray, str]:
    """A FAUST_r test shape (or a 5120-face sphere when the data is absent)."""
    path = DATA / "FAUST_r" / "off" / "tr_reg_080.off"
    if path.exists():
        from lscnn.io import load_shape

        s = load_shape(path)
        assert s.faces is not None
        return s.vertices, s.faces, "FAUST_r tr_reg_080"
    m = trimesh.creation.icosphere(subdivisions=5)
    return np.asarray(m.vertices), np.asarray(m.faces), "icosphere(5) (no FAUST_r data)"


def big_mesh(n_side: int = 354) -> tuple[np.ndarray, np.ndarray]:
    """A bumpy sheet of n_side^2 (about 125K) vertices."""
    v, f = grid(n_side)
    v[:, 2] = 0.05 * np.sin(v[:, 0] / 7.0) * np.cos(v[:, 1] / 5.0) * n_side
    return v / n_side, f


_ordinary_seed = [0]


def ordinary_ply() -> bytes:
    """A fresh (never cached) 642-vertex mesh: every probe computes a spectrum."""
    _ordinary_seed[0] += 1
    m = trimesh.creation.icosphere(subdivisions=3)
    rng = np.random.default_rng(_ordinary_seed[0])
    v = np.asarray(m.vertices) * (1 + 0.05 * rng.random((len(m.vertices), 1)))
    return ply(v, np.asarray(m.faces))


# ---------------------------------------------------------------------------
# cases


@dataclass
class Result:
    case: str
    group: str
    upload_bytes: int
    status: int
    error: str
    seconds: float
    peak_rss_bytes: int
    rss_limit_bytes: int
    next_status: int
    next_seconds: float
    cache_bytes: int
    note: str = ""
    ok: bool = False
    checks: dict[str, bool] = field(default_factory=dict)


Send = Callable[[httpx.Client], tuple[httpx.Response, str]]


def _upload(path: str, data: bytes, name: str, **form: Any) -> Send:
    def send(c: httpx.Client) -> tuple[httpx.Response, str]:
        r = c.post(path, files={"file": (name, data, "application/octet-stream")}, data=form)
        return r, ""

    return send


def issue_cases() -> list[tuple[str, int, Send]]:
    """(name, upload bytes, send) for every attack in issue 24."""
    cases: list[tuple[str, int, Send]] = []
    v, f = soup(5000)
    data = ply(v, f)
    cases.append(
        (
            "1. 5000 disjoint triangles, /descriptors",
            len(data),
            _upload("/descriptors", data, "s.ply"),
        )
    )
    fv, ff, which = faust_r_mesh()
    data = ply(fv[ff.ravel()], np.arange(ff.size).reshape(-1, 3))
    cases.append(
        (f"1. {which}, every face corner split", len(data), _upload("/descriptors", data, "s.ply"))
    )
    gv, gf = grid()
    data = ply(gv, np.vstack([gf, np.repeat(gf[:1], 1_000_000, axis=0)]))
    cases.append(
        (
            "1. 400-vertex grid + 10^6 copies of a face",
            len(data),
            _upload("/descriptors", data, "g.ply"),
        )
    )
    rng = np.random.default_rng(1)
    data = ply(np.eye(3), rng.permuted(np.tile([0, 1, 2], (1_000_000, 1)), axis=1))
    cases.append(("1. 10^6 faces on 3 vertices", len(data), _upload("/descriptors", data, "t.ply")))

    bv, bf = big_mesh()
    big = ply(bv, bf)
    n_big = len(bv)

    def similarity(n_values: int, upload: bytes, n: int) -> Send:
        def send(c: httpx.Client) -> tuple[httpx.Response, str]:
            sid = c.post("/shapes", files={"file": ("b.ply", upload)}).json()["shape_id"]
            step = max(1, n // n_values)
            values = [str(i * step % n) for i in range(n_values)]
            r = c.post(
                "/similarity",
                data={"shape_id": sid, "vertex": values, "model": "hks"},
                headers={"Accept": "application/x-npy"},
            )
            return r, f"{n_values} x {n} = {n_values * n} values, body {len(r.content)} B"

        return send

    cases.append(
        (f"2. /similarity, 40 values on {n_big} vertices", len(big), similarity(40, big, n_big))
    )
    cases.append(
        (
            f"2. /similarity, 15 values on {n_big} vertices (allowed)",
            len(big),
            similarity(15, big, n_big),
        )
    )
    fmesh = ply(fv, ff)
    cases.append(
        (
            f"2. /similarity, 997 values on {len(fv)} vertices",
            len(fmesh),
            similarity(997, fmesh, len(fv)),
        )
    )

    data = b"v 0.1 0.2 0.3\n" * 4_700_000
    cases.append(("3. OBJ of 4.7M v lines", len(data), _upload("/shapes", data, "v.obj")))
    data = b"0.1 0.2 0.3\n" * 5_500_000
    cases.append(("3. XYZ of 5.5M lines", len(data), _upload("/shapes", data, "p.xyz")))
    head = b"OFF\n400 7000000 0\n" + b"".join(b"%d %d 0\n" % (i % 20, i // 20) for i in range(400))
    data = head + b"3 0 1 2\n" * 7_000_000
    cases.append(
        ("3. OFF, 400 vertices + 7M copies of a face", len(data), _upload("/shapes", data, "c.off"))
    )

    def many_uploads(c: httpx.Client) -> tuple[httpx.Response, str]:
        r = None
        for _ in range(30):
            r = c.post(
                "/descriptors",
                files={"file": ("u.ply", ordinary_ply())},
                data={"model": "hks"},
                headers={"Accept": "application/x-npy"},
            )
        assert r is not None
        return r, "30 distinct uploads"

    cases.append(("4. 30 distinct uploads with spectra", 30 * len(ordinary_ply()), many_uploads))

    def delete_derived(c: httpx.Client) -> tuple[httpx.Response, str]:
        up = c.post(
            "/descriptors", files={"file": ("d.ply", ordinary_ply())}, data={"model": "hks"}
        )
        sid = up.json()["shape_id"]
        r = c.delete(f"/shapes/{sid}")
        return r, f"files of the shape left: {len(list(CACHE[0].rglob(sid + '*')))}"

    cases.append(("4. DELETE /shapes/{id} after /descriptors", 0, delete_derived))

    def methods(c: httpx.Client) -> tuple[httpx.Response, str]:
        before = c.get("/metrics").text.count("\n")
        for i in range(2000):
            c.request(f"M{i}", "/models")
        c.request("X" * 8000, "/healthz")
        r = c.get("/metrics")
        return r, f"metric lines {before} -> {r.text.count(chr(10))}"

    cases.append(("5. 2000 made-up methods + an 8000-char one", 0, methods))

    def delete_bad(c: httpx.Client) -> tuple[httpx.Response, str]:
        decoy = CACHE[0] / "shapes" / "not-an-id.npz"
        decoy.write_bytes(b"x")
        r = c.delete("/shapes/not-an-id")
        return r, f"decoy file kept: {decoy.exists()}"

    cases.append(("6. DELETE /shapes/not-an-id", 0, delete_bad))

    def preflight(c: httpx.Client) -> tuple[httpx.Response, str]:
        r = c.options(
            "/shapes",
            headers={"Origin": "https://evil.example", "Access-Control-Request-Method": "POST"},
        )
        return r, f"content-type {r.headers.get('content-type')}"

    cases.append(("6. refused CORS preflight", 0, preflight))

    def accept_q0(c: httpx.Client) -> tuple[httpx.Response, str]:
        sid = c.post("/shapes", files={"file": ("a.ply", ordinary_ply())}).json()["shape_id"]
        r = c.post(
            "/similarity",
            data={"shape_id": sid, "vertex": "0", "model": "hks"},
            headers={"Accept": "application/x-npy;q=0, application/ply;q=0"},
        )
        return r, f"content-type {r.headers.get('content-type')}"

    cases.append(("6. Accept: npy;q=0, ply;q=0 on /similarity", 0, accept_q0))
    return cases


def hostile_cases() -> list[tuple[str, int, Send]]:
    """The corpus of ``tests/service/test_hostile.py`` (its limits: 5000 vertices, 1 MB), sent
    to ``/shapes`` of this server with the default limits."""
    sys.path.insert(0, str(ROOT / "tests" / "service"))
    import test_hostile  # the test corpus, built in memory

    out = []
    for name, (data, fname, _, _) in sorted(test_hostile.CORPUS.items()):
        out.append((f"hostile: {name}", len(data), _upload("/shapes", data, fname)))
    return out


CACHE: list[Path] = []


def _error(r: httpx.Response) -> str:
    if r.headers.get("content-type", "").startswith("application/json") and r.status_code >= 400:
        try:
            return str(r.json().get("error", ""))
        except ValueError:
            return "(not JSON)"
    return ""


def run_case(
    c: httpx.Client,
    pid: int,
    name: str,
    group: str,
    size: int,
    send: Send,
    budget: int,
    timeout_s: float = TIMEOUT_S,
) -> Result:
    with PeakRSS(pid) as mem:
        t0 = time.perf_counter()
        try:
            r, note = send(c)
            status, error = r.status_code, _error(r)
        except httpx.HTTPError as exc:
            status, error, note = 0, type(exc).__name__, str(exc)[:100]
        seconds = time.perf_counter() - t0
    t1 = time.perf_counter()
    try:
        nxt = c.post("/descriptors", files={"file": ("o.ply", ordinary_ply())}).status_code
    except httpx.HTTPError:
        nxt = 0
    next_s = time.perf_counter() - t1
    cache = folder_bytes(CACHE[0]) if CACHE[0].exists() else 0
    limit = int(1.5 * GIB + 4 * size)
    res = Result(name, group, size, status, error, round(seconds, 3), mem.peak, limit,
                 nxt, round(next_s, 3), cache, note)  # fmt: skip
    res.checks = {
        "answered": 200 <= status < 500 or (status == 503 and error in ("overloaded", "timeout")),
        "in_time": seconds < timeout_s + 1.0,
        "next_within_2s": nxt == 200 and next_s < 2.0,
        "rss": mem.peak <= limit,
        "cache_budget": cache <= budget,
    }
    res.ok = all(res.checks.values())
    return res


def table(results: list[Result]) -> str:
    rows = [
        "| case | upload | answer | s | peak RSS | next request | cache | |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        answer = f"{r.status} {r.error}".strip()
        up = f"{r.upload_bytes / 2**20:.1f} MiB" if r.upload_bytes else "-"
        note = f" ({r.note})" if r.note else ""
        rows.append(
            f"| {r.case}{note} | {up} | {answer} | {r.seconds:.2f} | "
            f"{r.peak_rss_bytes / GIB:.2f} GiB | {r.next_status} in {r.next_seconds:.2f} s | "
            f"{r.cache_bytes / 2**20:.1f} MiB | {'met' if r.ok else '**missed**'} |"
        )
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    p.add_argument("--out", type=Path, default=OUT)
    p.add_argument("--only", default="", help="run only cases whose name contains this")
    p.add_argument("--no-hostile", action="store_true", help="skip the test corpus")
    args = p.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    logging.getLogger("httpx").setLevel(logging.WARNING)
    env = {
        "LSCNN_CACHE_DISK_ENTRIES": "5",
        "LSCNN_CACHE_MAX_BYTES": str(CACHE_MAX_BYTES),
        "LSCNN_REQUEST_TIMEOUT_S": str(TIMEOUT_S),
        "LSCNN_CORS_ORIGINS": json.dumps([ORIGIN]),
    }
    cases = [(n, "issue 24", s, f) for n, s, f in issue_cases()]
    if not args.no_hostile:
        cases += [(n, "hostile corpus", s, f) for n, s, f in hostile_cases()]
    cases = [c for c in cases if args.only in c[0]]
    log_path = Path(tempfile.gettempdir()) / "lscnn-abuse-server.log"  # quoted on failure
    log_path.unlink(missing_ok=True)
    results: list[Result] = []
    with server(env=env, log_path=log_path) as (base, proc):
        cache_dir = _cache_dir(proc.pid)
        CACHE[:] = [cache_dir]
        with httpx.Client(base_url=base, timeout=TIMEOUT_S + 30) as c:
            c.post("/descriptors", files={"file": ("w.ply", ordinary_ply())})  # warm up
            for name, group, size, send in cases:
                res = run_case(c, proc.pid, name, group, size, send, CACHE_MAX_BYTES)
                log.info("%s: %s %s %.2f s, next %d in %.2f s%s", name, res.status, res.error,
                         res.seconds, res.next_status, res.next_seconds,
                         "" if res.ok else f"  MISSED {res.checks}")  # fmt: skip
                results.append(res)
            shapes = len(list((cache_dir / "shapes").glob("*.npz")))
            spectra = len(list((cache_dir / "spectra").glob("*.npz")))
    if args.only in DEADLINE_CASE:
        results.append(deadline_case(env))
    summary = {
        "command": "python -m benchmarks.abuse" + (f" --only {args.only!r}" if args.only else ""),
        "settings": env,
        "targets": "answered (4xx/2xx, or 503 overloaded/timeout) within the request timeout; "
        "next ordinary request 200 within 2 s; peak RSS of server + children <= 1.5 GiB + "
        "4 x upload; cache folder <= LSCNN_CACHE_MAX_BYTES",
        "all_met": all(r.ok for r in results),
        "cases": len(results),
        "missed": [r.case for r in results if not r.ok],
        "cache_files_at_end": {"shapes": shapes, "spectra": spectra},
        "results": [asdict(r) for r in results],
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(summary, indent=1) + "\n")
    print(table(results))
    print(f"\n{len(results)} cases, all met: {summary['all_met']}; cache files at the end: "
          f"{shapes} shapes, {spectra} spectra")  # fmt: skip
    return 0 if summary["all_met"] else 1


DEADLINE_S = 3.0
DEADLINE_CASE = "1. a spectrum past a 3 s limit (icosphere(6): 40962 vertices, a 20K proxy)"


def deadline_case(env: dict[str, str]) -> Result:
    """A server with a 3 s limit and a shape whose spectrum takes longer: 503 timeout at
    the limit, its worker process killed, the next request served at once."""
    m = trimesh.creation.icosphere(subdivisions=6)
    rng = np.random.default_rng(0)
    data = ply(np.asarray(m.vertices) * (1 + 0.02 * rng.random((len(m.vertices), 1))), m.faces)
    short = {**env, "LSCNN_REQUEST_TIMEOUT_S": str(DEADLINE_S)}
    with server(env=short) as (base, proc):
        CACHE[:] = [_cache_dir(proc.pid)]
        with httpx.Client(base_url=base, timeout=60) as c:
            c.post("/descriptors", files={"file": ("w.ply", ordinary_ply())})  # warm up
            send = _upload("/descriptors", data, "big.ply", model="hks")
            res = run_case(c, proc.pid, DEADLINE_CASE, "issue 24", len(data), send,
                           CACHE_MAX_BYTES, DEADLINE_S)  # fmt: skip
    log.info("%s: %s %s %.2f s, next %d in %.2f s", res.case, res.status, res.error,
             res.seconds, res.next_status, res.next_seconds)  # fmt: skip
    return res


def _cache_dir(pid: int) -> Path:
    """The server's LSCNN_CACHE_DIR (``benchmarks.live`` makes a fresh one)."""
    env = Path(f"/proc/{pid}/environ").read_bytes().split(b"\0")
    for item in env:
        if item.startswith(b"LSCNN_CACHE_DIR="):
            return Path(item.split(b"=", 1)[1].decode())
    raise RuntimeError("the server has no LSCNN_CACHE_DIR")


if __name__ == "__main__":
    raise SystemExit(main())
