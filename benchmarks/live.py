"""A real ``lscnn serve`` process on 127.0.0.1 for the HTTP benchmarks."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import trimesh

LOG = ("--log-level", "warning")


def ply_bytes(vertices: np.ndarray, faces: np.ndarray | None) -> bytes:
    """A mesh (or point cloud) as binary PLY, vertices in the given order."""
    if faces is None:
        out = trimesh.PointCloud(vertices).export(file_type="ply")
    else:
        out = trimesh.Trimesh(vertices, faces, process=False).export(file_type="ply")
    if not isinstance(out, bytes):
        raise TypeError(f"expected PLY bytes from trimesh, got {type(out).__name__}")
    return out


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def wait_ready(
    url: str, proc: subprocess.Popen[bytes], timeout: float, log: Callable[[], str]
) -> None:
    """Until ``url/readyz`` answers 200; RuntimeError with the server's log when ``proc``
    exits first or ``timeout`` seconds pass (the benchmarks' and the tests' servers)."""
    deadline = time.monotonic() + timeout
    while True:
        try:
            if httpx.get(f"{url}/readyz", timeout=2).status_code == 200:
                return
        except httpx.TransportError:
            pass
        if proc.poll() is not None:
            raise RuntimeError(f"server exited with {proc.returncode}:\n{log()}")
        if time.monotonic() > deadline:
            raise RuntimeError(f"server not ready after {timeout} s:\n{log()}")
        time.sleep(0.2)


def peak_rss_bytes(pid: int) -> int:
    """Peak resident memory of a process (``VmHWM``), Linux only; 0 if unknown."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 0


def _exit_on_sigterm(signum: int, frame: Any) -> None:
    raise SystemExit(128 + signum)


@contextmanager
def server(
    env: dict[str, str] | None = None, log_path: Path | None = None, timeout: float = 120.0
) -> Iterator[tuple[str, subprocess.Popen[bytes]]]:
    """Start ``lscnn serve`` with a fresh cache folder; yield its base URL and process.

    ``env`` adds or overrides ``LSCNN_*`` settings; with ``log_path`` the server's
    output goes to that file (and is quoted if it fails to start).
    """
    port = free_port()
    root = Path(__file__).resolve().parents[1]
    with tempfile.TemporaryDirectory(prefix="lscnn-bench-") as tmp:
        full_env = {**os.environ, "LSCNN_CACHE_DIR": str(Path(tmp) / "cache"), **(env or {})}
        cmd = [sys.executable, "-m", "lscnn.cli", "serve", "--port", str(port), *LOG]
        with contextlib.ExitStack() as stack:
            out = stack.enter_context(open(log_path, "ab")) if log_path is not None else None
            proc = subprocess.Popen(cmd, env=full_env, cwd=root, stdout=out, stderr=out)
        base = f"http://127.0.0.1:{port}"

        def tail() -> str:
            return log_path.read_text(errors="replace")[-4000:] if log_path else ""

        # a SIGTERM to this process (``kill``, ``pkill``) unwinds to the ``finally`` below,
        # so the server does not outlive it
        main = threading.current_thread() is threading.main_thread()
        before = signal.getsignal(signal.SIGTERM) if main else None
        if main and before == signal.SIG_DFL:
            signal.signal(signal.SIGTERM, _exit_on_sigterm)
        try:
            wait_ready(base, proc, timeout, tail)
            yield base, proc
        finally:
            if main and before == signal.SIG_DFL:
                signal.signal(signal.SIGTERM, signal.SIG_DFL)
            proc.terminate()
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
