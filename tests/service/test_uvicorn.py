"""A real server: ``lscnn serve`` on 127.0.0.1, talked to with httpx."""

from __future__ import annotations

import httpx
import trimesh
from conftest import bumpy
from live_server import LiveServer


def test_real_uvicorn_process(tmp_path):
    with LiveServer(tmp_path) as server:
        base = server.url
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
