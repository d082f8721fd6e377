"""A real ``lscnn serve`` subprocess on 127.0.0.1 for tests that need sockets and signals.

    with LiveServer(tmp_path, LSCNN_WORKERS="1") as server:
        httpx.get(server.url + "/healthz")

The server's output goes to ``<folder>/server.log`` (a file, not a pipe, so a
chatty server can never block on a full pipe); :meth:`LiveServer.log` reads it.
Settings are ``LSCNN_*`` environment variables; the cache and model folders
default to fresh ones inside ``folder`` (``shipped_models=True``: the package's models).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path
from types import TracebackType

from benchmarks.live import free_port, wait_ready

ROOT = Path(__file__).resolve().parents[1]


class LiveServer:
    """Start, wait for, stop or SIGKILL one server process."""

    def __init__(
        self,
        folder: Path,
        ready_timeout: float = 60.0,
        python: str = sys.executable,
        cwd: Path = ROOT,
        shipped_models: bool = False,
        **env: str,
    ):
        self.folder = Path(folder)
        self.python, self.cwd = python, cwd
        self.folder.mkdir(parents=True, exist_ok=True)
        self.env = {
            "LSCNN_CACHE_DIR": str(self.folder / "cache"),
            **({} if shipped_models else {"LSCNN_MODEL_DIR": str(self.folder / "no-models")}),
            **env,
        }
        self.ready_timeout = ready_timeout
        self.port = 0
        self.proc: subprocess.Popen[bytes] | None = None
        self.log_path = self.folder / "server.log"
        self.headers: dict[str, str] = {}
        if "LSCNN_API_KEY" in env:
            self.headers["X-API-Key"] = env["LSCNN_API_KEY"]

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def start(self) -> LiveServer:
        self.port = free_port()
        cmd = [self.python, "-m", "lscnn.cli", "serve", "--port", str(self.port)]
        with open(self.log_path, "ab") as log:
            self.proc = subprocess.Popen(
                [*cmd, "--log-level", "warning"],
                env={**os.environ, **self.env},
                cwd=self.cwd,
                stdout=log,
                stderr=subprocess.STDOUT,
            )
        try:
            wait_ready(self.url, self.proc, self.ready_timeout, self.log)
        except RuntimeError:
            self.kill()
            raise
        return self

    def log(self) -> str:
        return self.log_path.read_text(errors="replace") if self.log_path.exists() else ""

    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def kill(self) -> None:
        """SIGKILL: no cleanup, no atexit, no flushing."""
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGKILL)
            self.proc.wait(timeout=20)

    def stop(self) -> None:
        if self.proc is None or self.proc.poll() is not None:
            return
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:  # a timed-out compute thread may still run
            self.kill()

    def __enter__(self) -> LiveServer:
        return self.start()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.stop()
