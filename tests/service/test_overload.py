"""Overload and time limits on a real server: slow, stalled, vanishing and oversized
uploads, a job past its time limit, a full pool; ``/healthz`` answers throughout.

One server for the module: 1 worker, no queue, 1 s compute limit, 1 s body stall
limit, 1 MB uploads. The heavy test runs last; its timed-out spectrum's worker
process is killed at the deadline, so the only compute slot is free again at once.
"""

from __future__ import annotations

import select
import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
import trimesh
from conftest import bumpy
from live_server import LiveServer

LIMIT = 1_000_000
BOUNDARY = "lscnnboundary"


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    folder = tmp_path_factory.mktemp("overload")
    live = LiveServer(
        folder,
        LSCNN_WORKERS="1",
        LSCNN_QUEUE_SIZE="0",
        LSCNN_REQUEST_TIMEOUT_S="1",
        LSCNN_BODY_TIMEOUT_S="1",
        LSCNN_MAX_UPLOAD_BYTES=str(LIMIT),
        LSCNN_RETRY_AFTER_S="3",
        LSCNN_SPECTRUM_PROCESSES="1",  # killable at the deadline (tests default to 0)
    ).start()
    yield live
    log = live.log()
    live.kill()  # a timed-out job may still be running; nothing to wait for
    assert "Traceback" not in log, log


class Healthz:
    """Poll /healthz from a thread; record every latency (inf for a failure)."""

    def __init__(self, url: str, every: float = 0.05):
        self.url, self.every = url, every
        self.latencies: list[float] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        with httpx.Client(timeout=5) as c:
            while not self._stop.is_set():
                t0 = time.perf_counter()
                try:
                    ok = c.get(f"{self.url}/healthz").status_code == 200
                except httpx.HTTPError:
                    ok = False
                self.latencies.append(time.perf_counter() - t0 if ok else float("inf"))
                self._stop.wait(self.every)

    def __enter__(self) -> Healthz:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(timeout=10)

    def check(self, n_min: int = 5, worst: float = 0.5) -> None:
        assert len(self.latencies) >= n_min, self.latencies
        assert max(self.latencies) < worst, sorted(self.latencies)[-5:]


def _connect(server: LiveServer) -> socket.socket:
    return socket.create_connection(("127.0.0.1", server.port), timeout=10)


def _headers(length: int | None) -> bytes:
    size = (
        f"Content-Length: {length}\r\n" if length is not None else "Transfer-Encoding: chunked\r\n"
    )
    return (
        "POST /shapes HTTP/1.1\r\nHost: test\r\n"
        f"Content-Type: multipart/form-data; boundary={BOUNDARY}\r\n{size}\r\n"
    ).encode()


def _part_head() -> bytes:
    return (
        f'--{BOUNDARY}\r\nContent-Disposition: form-data; name="file"; filename="a.xyz"\r\n'
        "Content-Type: application/octet-stream\r\n\r\n"
    ).encode()


def _read_response(sock: socket.socket, timeout: float) -> bytes:
    sock.settimeout(timeout)
    data = b""
    try:
        while b"\r\n\r\n" not in data or not data.rstrip().endswith(b"}"):
            chunk = sock.recv(65536)
            if not chunk:
                break
            data += chunk
    except (TimeoutError, ConnectionResetError):
        pass
    return data


def test_stalled_upload_gets_408_and_server_keeps_answering(server: LiveServer) -> None:
    with Healthz(server.url) as health:
        sock = _connect(server)
        sock.sendall(_headers(50_000) + _part_head() + b"0 0 0\n1 0 0\n")  # then nothing
        t0 = time.perf_counter()
        reply = _read_response(sock, timeout=10)
        waited = time.perf_counter() - t0
        sock.close()
    assert reply.startswith(b"HTTP/1.1 408"), reply[:200]
    assert b'"error":"body_timeout"' in reply
    assert 0.8 < waited < 5, waited
    health.check()


def test_dripping_upload_is_served_and_blocks_nobody(server: LiveServer) -> None:
    body = _part_head() + b"".join(b"%d %d %d\n" % (i % 7, i % 5, i) for i in range(30))
    body += f"\r\n--{BOUNDARY}--\r\n".encode()
    with Healthz(server.url) as health:
        sock = _connect(server)
        sock.sendall(_headers(len(body)))
        step = max(1, len(body) // 8)
        for i in range(0, len(body), step):  # 8 pieces, 0.3 s apart: under the stall limit
            sock.sendall(body[i : i + step])
            time.sleep(0.3)
        reply = _read_response(sock, timeout=10)
        sock.close()
    assert reply.startswith(b"HTTP/1.1 201"), reply[:300]
    health.check(n_min=15)


def test_clients_vanishing_mid_upload(server: LiveServer) -> None:
    with Healthz(server.url) as health:
        for i in range(20):
            sock = _connect(server)
            sock.sendall(_headers(100_000) + _part_head() + b"1 2 3\n" * (i * 50))
            if i % 2:
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, b"\x01\0\0\0\0\0\0\0")
            sock.close()  # odd ones with a reset, even ones with a FIN
        time.sleep(0.5)
    health.check()
    assert httpx.get(f"{server.url}/models", timeout=5).status_code == 200
    assert server.alive()


def test_oversized_stream_is_cut_off_early(server: LiveServer) -> None:
    """No Content-Length (chunked): the limit is counted as the body arrives."""
    sock = _connect(server)
    head = _part_head()
    sock.sendall(_headers(None) + b"%x\r\n%s\r\n" % (len(head), head))
    chunk = b"%x\r\n%s\r\n" % (65536, b"7" * 65536)
    sent = 0
    reply = b""
    try:
        while sent < 20 * LIMIT:
            sock.sendall(chunk)
            sent += 65536
            readable, _, _ = select.select([sock], [], [], 0.01)
            if readable:
                reply = _read_response(sock, timeout=2)
                break
    except (BrokenPipeError, ConnectionResetError):
        reply = reply or _read_response(sock, timeout=2)
    finally:
        sock.close()
    assert reply.startswith(b"HTTP/1.1 413"), reply[:200]
    assert b'"error":"upload_too_large"' in reply
    assert sent < 3 * LIMIT, sent  # refused near the limit, not after reading everything


def _ply(shape) -> bytes:  # type: ignore[no-untyped-def]
    return trimesh.Trimesh(shape.vertices, shape.faces, process=False).export(file_type="ply")


def test_timeout_then_overload_while_healthz_answers(server: LiveServer, tmp_path: Path) -> None:
    big = bumpy(5)  # 10242 vertices: K = 300 takes several seconds, over the 1 s limit
    r = httpx.post(f"{server.url}/shapes", files={"file": ("big.ply", _ply(big))}, timeout=30)
    assert r.status_code == 201, r.text
    sid = r.json()["shape_id"]
    out: dict[str, httpx.Response] = {}

    def heavy() -> None:
        out["heavy"] = httpx.post(
            f"{server.url}/descriptors", data={"shape_id": sid, "model": "hks"}, timeout=30
        )

    with Healthz(server.url) as health:
        t0 = time.perf_counter()
        worker = threading.Thread(target=heavy)
        worker.start()
        time.sleep(0.4)
        busy = httpx.post(f"{server.url}/descriptors", data={"shape_id": sid, "model": "wks"})
        worker.join(timeout=20)
        heavy_s = time.perf_counter() - t0
        # the timed-out spectrum's worker process was killed at the deadline: the only
        # compute slot is free again at once, and the next request is served
        t1 = time.perf_counter()
        after = httpx.post(f"{server.url}/shapes", files={"file": ("big.ply", _ply(big))})
        after_s = time.perf_counter() - t1
        time.sleep(0.3)
    assert busy.status_code == 503 and busy.json()["error"] == "overloaded", busy.text
    assert busy.headers["Retry-After"] == "3"
    slow = out["heavy"]
    assert slow.status_code == 503 and slow.json()["error"] == "timeout", slow.text
    assert "Retry-After" in slow.headers
    assert 0.9 < heavy_s < 5, heavy_s
    assert after.status_code == 201, after.text
    assert after_s < 2.0, after_s
    health.check(n_min=10)
