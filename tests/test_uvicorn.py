"""A real server: ``lscnn serve`` on 127.0.0.1, talked to with httpx."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time

import httpx
import trimesh
from conftest import bumpy


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_real_uvicorn_process(tmp_path):
    port = _free_port()
    env = {
        **os.environ,
        "LSCNN_CACHE_DIR": str(tmp_path / "cache"),
        "LSCNN_MODEL_DIR": str(tmp_path / "no-models"),
    }
    proc = subprocess.Popen(
        [sys.executable, "-m", "lscnn.cli", "serve", "--port", str(port), "--log-level", "warning"],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
    )
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 60
        while True:
            try:
                if httpx.get(f"{base}/readyz", timeout=2).status_code == 200:
                    break
            except httpx.TransportError:
                pass
            assert proc.poll() is None, proc.stdout.read().decode() if proc.stdout else ""
            assert time.monotonic() < deadline, "server did not become ready"
            time.sleep(0.3)
        s = bumpy(3)
        ply = trimesh.Trimesh(s.vertices, s.faces, process=False).export(file_type="ply")
        r = httpx.post(f"{base}/shapes", files={"file": ("a.ply", ply)}, timeout=60)
        assert r.status_code == 201, r.text
        sid = r.json()["shape_id"]
        r = httpx.post(f"{base}/descriptors", data={"shape_id": sid, "model": "hks"}, timeout=60)
        assert r.status_code == 200 and r.json()["n_vertices"] == s.n_vertices
        r = httpx.post(f"{base}/descriptors", data={"shape_id": sid, "model": "lscnn9"})
        assert r.status_code == 422 and r.json()["error"] == "unknown_model"
        assert "lscnn_requests_total" in httpx.get(f"{base}/metrics").text
    finally:
        proc.terminate()
        proc.wait(timeout=20)
