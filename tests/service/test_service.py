"""The web service through FastAPI's TestClient: every endpoint and error."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest
import trimesh
from conftest import bumpy
from fastapi.testclient import TestClient

from lscnn.matching import CANDIDATES
from lscnn.service.app import create_app
from lscnn.service.settings import Settings


def _ply(shape) -> bytes:
    return trimesh.Trimesh(shape.vertices, shape.faces, process=False).export(file_type="ply")


@pytest.fixture(scope="module")
def mesh_bytes():
    return _ply(bumpy(3))  # 642 vertices


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    """A registry folder with one exported (untrained) LSCNN2, when torch is there."""
    folder = tmp_path_factory.mktemp("models")
    try:
        import torch

        from lscnn.export.export import export
        from lscnn.training.config import named_config
        from lscnn.training.models import build_model
    except ImportError:
        return folder
    cfg = named_config("tiny", model="lscnn2")
    torch.manual_seed(0)
    model = build_model(cfg)
    ck = folder / "ck.pt"
    torch.save({"config": cfg.to_dict(), "state_dict": model.state_dict(), "step": 0}, ck)
    export(ck, folder / "lscnn2.onnx", "lscnn2")
    ck.unlink()
    return folder


@pytest.fixture()
def settings(tmp_path, model_dir):
    return Settings(
        model_dir=model_dir,
        cache_dir=tmp_path / "cache",
        max_upload_bytes=2_000_000,
        max_vertices=5000,
        workers=2,
        queue_size=2,
    )


@pytest.fixture()
def client(settings):
    with TestClient(create_app(settings)) as c:
        yield c


def _files(data: bytes, name: str = "shape.ply"):
    return {"file": (name, data, "application/octet-stream")}


def test_health_ready_models(client):
    assert client.get("/healthz").json() == {"status": "ok", "models": []}
    ready = client.get("/readyz").json()
    assert ready["status"] == "ready" and "hks" in ready["models"]
    models = client.get("/models").json()
    names = {m["name"] for m in models["models"]}
    assert {"hks", "wks", "gps"} <= names
    for m in models["models"]:
        assert m["dim"] == 16 and m["k"] == 300


def test_descriptors_json_and_npy_match_the_core(client, mesh_bytes):
    from lscnn.io import load_shape
    from lscnn.spectrum import SpectralSettings, SpectralShape

    r = client.post("/descriptors", files=_files(mesh_bytes), data={"model": "hks"})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["model"] == "hks" and body["n_vertices"] == 642 and body["dim"] == 16
    got = np.array(body["descriptors"], dtype=np.float32)
    ref = SpectralShape(load_shape(mesh_bytes, "ply"), SpectralSettings())
    from lscnn.descriptors import hks

    expect = hks(ref.evals[:100], ref.evecs[:, :100])
    np.testing.assert_allclose(got, expect, rtol=1e-5, atol=1e-6 * np.abs(expect).max())
    r = client.post(
        "/descriptors",
        files=_files(mesh_bytes),
        data={"model": "hks"},
        headers={"Accept": "application/x-npy"},
    )
    assert r.headers["content-type"] == "application/x-npy"
    arr = np.load(io.BytesIO(r.content), allow_pickle=False)
    assert arr.dtype == np.float32 and arr.shape == (642, 16)
    np.testing.assert_array_equal(arr, got)


def test_default_model_is_lscnn2_when_shipped(client, mesh_bytes, model_dir):
    if not (model_dir / "lscnn2.onnx").exists():
        pytest.skip("torch not installed: no model exported for this test")
    r = client.post("/descriptors", files=_files(mesh_bytes))
    assert r.status_code == 200, r.text
    assert r.json()["model"] == "lscnn2"


def test_shapes_store_reuse_and_delete(client, mesh_bytes):
    r = client.post("/shapes", files=_files(mesh_bytes))
    assert r.status_code == 201
    sid = r.json()["shape_id"]
    assert r.json() == {
        "shape_id": sid,
        "n_vertices": 642,
        "n_faces": 1280,
        "is_point_cloud": False,
    }
    # the same geometry in another format has the same id
    v, f = _mesh_arrays(mesh_bytes)
    off = f"OFF\n{len(v)} {len(f)} 0\n"
    off += "".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in v.tolist())
    off += "".join(f"3 {a} {b} {c}\n" for a, b, c in f.tolist())
    assert client.post("/shapes", files=_files(off.encode(), "x.off")).json()["shape_id"] == sid
    assert client.get(f"/shapes/{sid}").json()["n_vertices"] == 642
    a = client.post("/descriptors", data={"shape_id": sid, "model": "wks"}).json()
    b = client.post("/descriptors", files=_files(mesh_bytes), data={"model": "wks"}).json()
    assert a["descriptors"] == b["descriptors"]
    metrics = client.get("/metrics").text
    assert "lscnn_requests_total" in metrics and "lscnn_stage_seconds_bucket" in metrics
    assert "lscnn_descriptor_cache_hits_total 1" in metrics
    assert client.delete(f"/shapes/{sid}").status_code == 204
    assert client.get(f"/shapes/{sid}").status_code == 404
    assert client.delete(f"/shapes/{sid}").status_code == 404
    r = client.post("/descriptors", data={"shape_id": sid})
    assert r.status_code == 404 and r.json()["error"] == "shape_not_found"


def _mesh_arrays(data: bytes):
    from lscnn.io import load_shape

    s = load_shape(data, "ply")
    return s.vertices, s.faces


def test_similarity_json_npy_ply(client, mesh_bytes):
    sid = client.post("/shapes", files=_files(mesh_bytes)).json()["shape_id"]
    r = client.post("/similarity", data={"shape_id": sid, "vertex": [3, 10], "model": "hks"})
    assert r.status_code == 200, r.text
    d = np.array(r.json()["distance"])
    assert d.shape == (2, 642)
    assert d[0, 3] == pytest.approx(0.0, abs=1e-5) and d[1, 10] == pytest.approx(0.0, abs=1e-5)
    assert np.all(d >= 0)
    r = client.post(
        "/similarity",
        data={"shape_id": sid, "vertex": 3, "model": "hks"},
        headers={"Accept": "application/x-npy"},
    )
    np.testing.assert_allclose(np.load(io.BytesIO(r.content)), d[:1], rtol=1e-6)
    r = client.post(
        "/similarity",
        data={"shape_id": sid, "vertex": 3, "model": "hks"},
        headers={"Accept": "application/ply"},
    )
    assert r.headers["content-type"] == "application/ply"
    ply = trimesh.load(io.BytesIO(r.content), file_type="ply", process=False)
    assert len(ply.vertices) == 642 and len(ply.faces) == 1280
    colors = np.asarray(ply.visual.vertex_colors)[:, :3]
    assert len(np.unique(colors, axis=0)) > 10  # a real colour ramp, not one colour
    r = client.post("/similarity", data={"shape_id": sid, "vertex": 642})
    assert r.status_code == 422 and r.json()["error"] == "vertex_out_of_range"


def test_correspond_nn_and_fmap_on_a_permuted_copy(client):
    pytest.importorskip("lscnn.fmap")
    s = bumpy(3)
    perm = np.random.default_rng(0).permutation(s.n_vertices)
    inv = np.argsort(perm)
    src = _ply(s)
    tgt = trimesh.Trimesh(s.vertices[perm], inv[s.faces], process=False).export(file_type="ply")
    for method in ("nn", "fmap"):
        r = client.post(
            "/correspond",
            files={"source": ("a.ply", src), "target": ("b.ply", tgt)},
            data={"method": method, "model": "wks"},
        )
        assert r.status_code == 200, r.text
        body = r.json()
        p2p = np.array(body["map"])
        assert p2p.shape == (642,) and len(body["distance"]) == 642
        # source vertex i is target vertex inv[i]
        assert np.mean(p2p == inv[np.arange(642)]) > 0.9, method
    r = client.post("/correspond", files={"source": ("a.ply", src)}, data={"method": "nn"})
    assert r.status_code == 400 and r.json()["error"] == "missing_input"
    r = client.post(
        "/correspond",
        files={"source": ("a.ply", src), "target": ("b.ply", tgt)},
        data={"method": "magic"},
    )
    assert r.status_code == 422 and r.json()["error"] == "bad_method"


def test_an_stl_upload_is_the_surface_it_lists(client):
    """An STL file repeats every corner (three unshared vertices per triangle): the working
    copy welds them, and every corner sent gets the descriptors and the match of the vertex
    it is a copy of."""
    s = bumpy(3)
    stl = trimesh.Trimesh(s.vertices, s.faces, process=False).export(file_type="stl")
    corner_of = s.faces.ravel()  # STL vertex c is a copy of mesh vertex corner_of[c]
    r = client.post("/descriptors", files={"file": ("a.stl", stl)}, data={"model": "hks"})
    assert r.status_code == 200, r.text
    assert r.json()["working_copy"] == ["welded"] and r.json()["n_vertices"] == 3 * len(s.faces)
    r_off = client.post("/descriptors", files={"file": ("a.ply", _ply(s))}, data={"model": "hks"})
    np.testing.assert_allclose(
        np.array(r.json()["descriptors"]),
        np.array(r_off.json()["descriptors"])[corner_of],
        rtol=1e-4,
        atol=1e-6,
    )
    r = client.post(
        "/correspond",
        files={"source": ("a.ply", _ply(s)), "target": ("b.stl", stl)},
        data={"method": "fmap", "model": "wks"},
    )
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["source_working_copy"] == [] and body["target_working_copy"] == ["welded"]
    p2p = np.array(body["map"])  # into the STL's corners: the copy of the same vertex
    assert p2p.shape == (642,) and p2p.max() < 3 * len(s.faces)
    assert np.mean(corner_of[p2p] == np.arange(642)) > 0.9


def test_correspond_on_a_damaged_copy_is_indexed_by_the_vertices_sent(client):
    """Target: the source with 30% of its faces wound the wrong way, a floating fragment
    first in the file and a loose vertex; the map still covers every source vertex, points
    at the target's own vertex ids and finds the copy."""
    s = bumpy(3)
    rng = np.random.default_rng(1)
    faces = s.faces.copy()
    flip = rng.random(len(faces)) < 0.3
    faces[flip] = faces[flip][:, ::-1]
    frag = trimesh.creation.icosphere(1, radius=0.05)
    frag_v = np.asarray(frag.vertices) + np.array([2.0, 0.0, 0.0])
    nf = len(frag_v)
    v = np.vstack([frag_v, s.vertices, [[0.0, 0.0, 3.0]]])
    f = np.vstack([frag.faces, faces + nf])
    tgt = trimesh.Trimesh(v, f, process=False).export(file_type="ply")
    for method in ("fmap", "nn"):
        r = client.post(
            "/correspond",
            files={"source": ("a.ply", _ply(s)), "target": ("b.ply", tgt)},
            data={"method": method, "model": "wks"},
        )
        assert r.status_code == 200, r.text
        body = r.json()
        assert body["source_working_copy"] == []
        assert body["target_working_copy"] == ["largest_component", "winding_repaired"]
        assert body["init"] in (("descriptors",) if method == "nn" else CANDIDATES)
        assert body["reversed"] is False  # complete shapes: matched source -> target
        p2p = np.array(body["map"])
        assert p2p.shape == (642,) and p2p.min() >= 0 and p2p.max() < len(v)
        assert np.mean(p2p == np.arange(642) + nf) > 0.9, method
    # auto: the fmap default is lscnn2, named in the answer
    r = client.post("/correspond", files={"source": ("a.ply", _ply(s)), "target": ("b.ply", tgt)})
    assert r.status_code == 200, r.text
    assert r.json()["model"] == "lscnn2" and r.json()["method"] == "fmap"
    assert r.json()["init"] in CANDIDATES


def test_correspond_parses_both_uploads_and_names_the_bad_one(client, mesh_bytes):
    """The two uploads are parsed side by side; a bad source is reported first, a bad
    target alone is reported as such."""
    garbage = b"\x00\x01garbage" * 10
    for src, tgt, bad in ((garbage, garbage, "source"), (mesh_bytes, garbage, "target")):
        r = client.post(
            "/correspond",
            files={"source": ("a.bin", src), "target": ("b.bin", tgt)},
            data={"method": "nn", "model": "hks"},
        )
        assert r.status_code == 422, r.text
        assert r.json()["error"] == "bad_format" and bad in r.json()["detail"], r.text


BAD_FILES = {
    "garbage": (b"\x00\x01garbage" * 10, "x.bin", 422, "bad_format"),
    "nan": (
        b"OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\nnan 0 1\n3 0 1 2\n",
        "x.off",
        422,
        "non_finite_coordinates",
    ),
    "face_index": (
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
        "x.off",
        422,
        "face_index_out_of_range",
    ),
    "degenerate": (b"OFF\n3 1 0\n1 1 1\n1 1 1\n1 1 1\n3 0 1 2\n", "x.off", 422, "degenerate_shape"),
    "too_few": (b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "x.off", 422, "too_few_vertices"),
    "empty": (b"", "x.off", 422, "empty_shape"),
    "huge_header": (
        b"ply\nformat ascii 1.0\nelement vertex 10000000000\nproperty float x\n"
        b"property float y\nproperty float z\nend_header\n0 0 0\n",
        "x.ply",
        413,
        "too_many_vertices",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_files_get_clear_4xx(client, case):
    data, name, status, code = BAD_FILES[case]
    r = client.post("/descriptors", files=_files(data, name), data={"model": "hks"})
    assert r.status_code == status, r.text
    body = r.json()
    assert body["error"] == code and body["detail"]


def test_limits_and_request_errors(client, settings):
    big = bumpy(5)  # 10242 vertices > max_vertices 5000
    r = client.post("/shapes", files=_files(_ply(big)))
    assert r.status_code == 413 and r.json()["error"] == "too_many_vertices"
    r = client.post("/shapes", files=_files(b"x" * (settings.max_upload_bytes + 10)))
    assert r.status_code == 413 and r.json()["error"] == "upload_too_large"
    r = client.post("/descriptors", data={"model": "hks"})
    assert r.status_code == 400 and r.json()["error"] == "missing_input"
    r = client.post("/descriptors", data={"shape_id": "0" * 32, "model": "nope"})
    assert r.status_code == 422 and r.json()["error"] == "unknown_model"
    r = client.post("/descriptors", files=_files(b"OFF\n"), data={"format": "docx"})
    assert r.status_code == 422 and r.json()["error"] == "bad_format"
    r = client.post("/similarity", data={"shape_id": "0" * 32})
    assert r.status_code == 422 and r.json()["error"] == "invalid_request"
    assert client.get("/nowhere").status_code == 404


def test_overload_answers_503_with_retry_after(settings, mesh_bytes):
    import threading

    from lscnn.service.pool import ComputePool

    app = create_app(settings)
    with TestClient(app) as c:
        pool: ComputePool = app.state.pool
        gate = threading.Event()
        for _ in range(pool.workers + pool.queue_size):
            pool._executor.submit(gate.wait)
            pool.pending += 1
        try:
            r = c.post("/shapes", files=_files(mesh_bytes))
            assert r.status_code == 503 and r.headers["Retry-After"] == str(settings.retry_after_s)
            assert r.json()["error"] == "overloaded"
            assert c.get("/healthz").status_code == 200
        finally:
            gate.set()
            pool.pending = 0


def test_openapi_yaml_is_generated_from_the_app():
    yaml = pytest.importorskip("yaml")
    from pathlib import Path

    from lscnn.service.openapi import render

    committed = (Path(__file__).resolve().parents[2] / "openapi.yaml").read_text()
    assert yaml.safe_load(committed) == json.loads(json.dumps(yaml.safe_load(render())))
    assert committed == render(), "openapi.yaml is stale: run python -m lscnn.service.openapi"


def test_request_timeout_answers_503_and_server_keeps_serving(settings, mesh_bytes):
    slow = settings.model_copy(update={"request_timeout_s": 0.001})
    with TestClient(create_app(slow)) as c:
        r = c.post("/descriptors", files=_files(mesh_bytes), data={"model": "hks"})
        assert r.status_code == 503 and r.json()["error"] == "timeout"
        assert "Retry-After" in r.headers
        assert c.get("/healthz").status_code == 200


def test_a_model_with_orientation_channels_serves_point_clouds_triangulated(tmp_path, mesh_bytes):
    torch = pytest.importorskip("torch")
    from lscnn.export.export import export
    from lscnn.training.config import named_config
    from lscnn.training.models import build_model

    folder = tmp_path / "models"
    cfg = named_config("tiny", model="lscnn2", orientation_scales=3, orientation_smooth=30)
    torch.manual_seed(0)
    ck = tmp_path / "ck.pt"
    state = build_model(cfg).state_dict()
    torch.save({"config": cfg.to_dict(), "state_dict": state, "step": 0}, ck)
    export(ck, folder / "oriented.onnx", "oriented")
    settings = Settings(model_dir=folder, cache_dir=tmp_path / "cache", max_vertices=5000)
    with TestClient(create_app(settings)) as client:
        ok = client.post("/descriptors", files=_files(mesh_bytes), data={"model": "oriented"})
        assert ok.status_code == 200, ok.text
        assert np.array(ok.json()["descriptors"]).shape == (642, 16)
        cloud = "".join(f"{x:.9g} {y:.9g} {z:.9g}\n" for x, y, z in bumpy(3).vertices).encode()
        r = client.post("/descriptors", files=_files(cloud, "c.xyz"), data={"model": "oriented"})
        assert r.status_code == 200, r.text
        assert r.json()["working_copy"][0] == "triangulated"
        assert np.array(r.json()["descriptors"]).shape == (642, 16)
        # the side-blind descriptors serve it too
        r = client.post("/descriptors", files=_files(cloud, "c.xyz"), data={"model": "hks"})
        assert r.status_code == 200, r.text


def test_docs_pages_load_their_assets_from_the_app_itself(settings):
    """/docs and /redoc work offline: every script, style sheet and icon they name is a
    path of this app, and each is served."""
    import re

    with TestClient(create_app(settings)) as c:
        for page in ("/docs", "/redoc"):
            r = c.get(page)
            assert r.status_code == 200
            urls = re.findall(r'(?:src|href)="([^"]+)"', r.text)
            assert urls and all(u.startswith("/static/docs/") for u in urls), urls
            assert "cdn" not in r.text.lower() and "fonts.googleapis" not in r.text
            for u in urls:
                asset = c.get(u)
                assert asset.status_code == 200 and len(asset.content) > 1000, u


def test_a_job_that_ends_at_its_deadline_frees_its_slot_before_the_503():
    """A spectrum job ends a moment after its deadline (its worker is killed, then it
    raises): the request's 503 waits for that, so the next request finds the slot free."""
    import asyncio
    import time

    from lscnn.service.pool import RELEASE_GRACE_S, ComputePool, ComputeTimeout, current_deadline

    def until_deadline_then_some() -> None:
        deadline = current_deadline()
        assert deadline is not None
        time.sleep(max(deadline - time.monotonic(), 0.0) + 0.2 * RELEASE_GRACE_S)
        raise ComputeTimeout("killed at the deadline")

    def stuck() -> None:
        time.sleep(2 * RELEASE_GRACE_S + 0.5)

    async def scenario() -> tuple[int, int]:
        pool = ComputePool(workers=1, queue_size=0, timeout_s=0.3)
        try:
            with pytest.raises(ComputeTimeout):
                await pool.run(until_deadline_then_some)
            after_ending = pool.pending
            # a job that does not end keeps its slot, and its 503 is not held up past the grace
            t0 = time.monotonic()
            with pytest.raises(ComputeTimeout):
                await pool.run(stuck)
            assert time.monotonic() - t0 < 0.3 + RELEASE_GRACE_S + 0.2
            return after_ending, pool.pending
        finally:
            pool.shutdown()

    after_ending, after_stuck = asyncio.run(scenario())
    assert after_ending == 0
    assert after_stuck == 1
