"""``lscnn.client.Client`` against a live server (and a server that only answers 503)."""

from __future__ import annotations

import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import ClassVar

import numpy as np
import pytest
import trimesh
from conftest import bumpy
from live_server import LiveServer

import lscnn
from lscnn.api import shape_key
from lscnn.client import Client, LscnnHTTPError, StoredShape
from lscnn.io import load_shape
from lscnn.matching import CANDIDATES


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    with LiveServer(tmp_path_factory.mktemp("live"), LSCNN_API_KEY="k3y") as s:
        yield s


@pytest.fixture(scope="module")
def shapes():
    s = bumpy(3)
    perm = np.random.default_rng(0).permutation(s.n_vertices)
    inv = np.argsort(perm)
    return s, lscnn.Shape(s.vertices[perm], inv[s.faces]), inv


def test_describe_correspond_similarity_and_shapes(server, shapes, tmp_path):
    s, t, inv = shapes
    api = Client(server.url, api_key="k3y", timeout=120)
    mesh = trimesh.Trimesh(s.vertices, s.faces, process=False)
    path = tmp_path / "s.ply"
    mesh.export(path)
    desc = api.describe(mesh, model="hks")
    assert desc.dtype == np.float32 and desc.shape == (s.n_vertices, 16)
    # the same shape as a path, a (V, F) tuple and a Shape: the same descriptors
    for same in (path, (s.vertices, s.faces), s):
        np.testing.assert_allclose(api.describe(same, model="hks"), desc, rtol=1e-6)
    np.testing.assert_allclose(desc, lscnn.describe(s, model="hks"), rtol=1e-5, atol=1e-6)
    # stored by id: the id is the hash of the arrays (sent exactly; a PLY file's are float32)
    stored = api.put_shape(mesh)
    assert isinstance(stored, StoredShape) and stored.n_vertices == s.n_vertices
    assert stored.shape_id == shape_key(s) == api.put_shape((s.vertices, s.faces)).shape_id
    assert api.put_shape(path).shape_id == shape_key(load_shape(path))
    assert api.get_shape(stored.shape_id) == stored
    dist = api.similarity(stored, [0, 5], model="hks")
    assert dist.shape == (2, s.n_vertices) and dist[0, 0] == 0 and dist[1, 5] == 0
    found = api.correspond(stored, t, model="wks", method="fmap")
    assert found.p2p_12.dtype == np.int64 and found.p2p_12.shape == (s.n_vertices,)
    assert np.mean(found.p2p_12 == inv) > 0.9 and found.model == "wks"
    assert found.source_id == stored.shape_id and found.init in CANDIDATES
    assert found.reversed is False
    models = api.models()
    assert {"hks", "wks", "gps"} <= {m["name"] for m in models["models"]}
    api.delete_shape(stored)
    with pytest.raises(LscnnHTTPError) as exc:
        api.get_shape(stored.shape_id)
    assert exc.value.status == 404 and exc.value.error == "shape_not_found"
    # a point cloud as a bare array
    cloud = api.describe(s.vertices, model="hks")
    assert cloud.shape == (s.n_vertices, 16)


def test_errors_carry_the_server_code(server, tmp_path):
    api = Client(server.url, api_key="k3y")
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n")
    with pytest.raises(LscnnHTTPError) as exc:
        api.describe(bad)
    assert exc.value.status == 422 and exc.value.error == "non_finite_coordinates"
    with pytest.raises(LscnnHTTPError) as exc:
        api.describe(bumpy(3), model="nope")
    assert exc.value.error == "unknown_model"
    with pytest.raises(LscnnHTTPError) as exc:
        Client(server.url).models()  # no key
    assert exc.value.status == 401
    with pytest.raises(LscnnHTTPError) as exc:
        Client("http://127.0.0.1:9", timeout=2).models()
    assert exc.value.status == 0 and exc.value.error == "unreachable"
    with pytest.raises(ValueError, match="expected an http"):
        Client("ftp://x")


class _Busy(BaseHTTPRequestHandler):
    """503 with Retry-After for the first ``busy`` requests, then the /models answer."""

    busy = 2
    seen: ClassVar[list[float]] = []

    def do_GET(self):
        type(self).seen.append(time.monotonic())
        if len(self.seen) <= self.busy:
            body = b'{"error": "overloaded", "detail": "all workers busy"}'
            self.send_response(503)
            self.send_header("Retry-After", "1")
        else:
            body = b'{"default": "hks", "models": []}'
            self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, *args):
        pass


@pytest.fixture()
def busy_server():
    srv = ThreadingHTTPServer(("127.0.0.1", 0), _Busy)
    thread = threading.Thread(target=srv.serve_forever, daemon=True)
    thread.start()
    _Busy.seen = []
    yield f"http://127.0.0.1:{srv.server_address[1]}"
    srv.shutdown()
    srv.server_close()


def test_503_is_retried_after_retry_after_with_a_bound(busy_server):
    _Busy.busy = 2
    assert Client(busy_server, retries=3).models() == {"default": "hks", "models": []}
    assert len(_Busy.seen) == 3
    assert all(b - a >= 0.9 for a, b in zip(_Busy.seen, _Busy.seen[1:], strict=False))
    _Busy.seen, _Busy.busy = [], 100
    with pytest.raises(LscnnHTTPError) as exc:
        Client(busy_server, retries=1, max_retry_wait=0.2).models()
    assert exc.value.status == 503 and exc.value.error == "overloaded"
    assert len(_Busy.seen) == 2  # one try and one retry, the wait capped at 0.2 s
    assert _Busy.seen[1] - _Busy.seen[0] < 0.9


def test_readme_client_example_runs(server, shapes, tmp_path, monkeypatch):
    """The README's client example, as written, against a live server (with its key)."""
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parents[2] / "README.md").read_text()
    m = re.search(r"<!-- client-example -->\s*```python\n(.+?)\n```", text, re.S)
    assert m, "README must mark its client example with <!-- client-example -->"
    code = m.group(1)
    for old, new in (
        ('"http://127.0.0.1:8000"', repr(server.url)),
        ("api_key=None", 'api_key="k3y"'),
    ):
        assert old in code
        code = code.replace(old, new)
    s, t, _ = shapes
    monkeypatch.chdir(tmp_path)
    trimesh.Trimesh(t.vertices, t.faces, process=False).export(tmp_path / "scan.ply")
    trimesh.Trimesh(s.vertices, s.faces, process=False).export(tmp_path / "template.off")
    scope: dict[str, object] = {}
    exec(compile(code, "README.md", "exec"), scope)
    assert scope["desc"].shape == (t.n_vertices, 16)  # type: ignore[attr-defined]
    assert scope["found"].p2p_12.shape == (t.n_vertices,)  # type: ignore[attr-defined]
    assert scope["dist"].shape == (2, s.n_vertices)  # type: ignore[attr-defined]
