"""Big shapes through a simplified proxy: interpolation weights, accuracy, the service path."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from conftest import bumpy, needs_data

from lscnn.proxy import make_proxy
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, SpectralShape


def _fine() -> Shape:
    s = bumpy(4)  # 2562 vertices
    v, f = trimesh.remesh.subdivide(s.vertices, s.faces)  # 10242; originals come first
    return Shape(np.asarray(v), np.asarray(f))


def test_mesh_proxy_shape_and_weights():
    fine = _fine()
    p = make_proxy(fine, 1500)
    assert abs(p.shape.n_vertices - 1500) < 0.05 * 1500
    assert p.index.shape[0] == fine.n_vertices and p.index.shape == p.weight.shape
    assert p.index.min() >= 0 and p.index.max() < p.shape.n_vertices
    np.testing.assert_allclose(p.weight.sum(axis=1), 1.0)
    assert np.all(p.weight >= 0)
    # every original vertex leans mostly on the proxy vertex it collapsed into
    own = np.take_along_axis(p.weight, np.argmax(p.index == p.nearest[:, None], axis=1)[:, None], 1)
    assert np.median(own) > 0.3
    # coordinates (a smooth function) come back within a fraction of the proxy's edge length
    back = p.transfer(p.shape.vertices)
    edge = np.median(
        np.linalg.norm(np.diff(p.shape.vertices[p.shape.faces[:, :2]], axis=1), axis=-1)
    )
    assert np.median(np.linalg.norm(back - fine.vertices, axis=1)) < 0.5 * edge


def test_proxy_spectrum_carries_back_to_the_fine_mesh():
    """Low eigenfunctions of the proxy, carried back, match the fine mesh's own."""
    fine = _fine()
    st = SpectralSettings(k=20)
    p = make_proxy(fine, 2000)
    fine_s = SpectralShape(fine, st)
    prox_s = SpectralShape(p.shape, st)
    np.testing.assert_allclose(prox_s.evals[1:10], fine_s.evals[1:10], rtol=0.03)
    back = p.transfer(prox_s.evecs.astype(np.float64))
    m = fine_s.mass.astype(np.float64)
    dots = np.abs(np.sum(back * m[:, None] * fine_s.evecs, axis=0))
    assert np.all(dots[1:8] > 0.98), dots[:8]
    hks_back = p.transfer(prox_s.hks())
    hks_fine = fine_s.hks()
    rel = np.linalg.norm(hks_back - hks_fine, axis=1) / np.linalg.norm(hks_fine, axis=1)
    assert np.median(rel) < 0.05


def test_point_cloud_proxy():
    fine = _fine()
    cloud = Shape(fine.vertices, None)
    p = make_proxy(cloud, 1500)
    assert p.shape.is_point_cloud
    assert abs(p.shape.n_vertices - 1500) < 0.2 * 1500
    np.testing.assert_allclose(p.weight.sum(axis=1), 1.0)
    # representatives are original points: nothing the user sent is moved
    assert np.all(np.isin(p.shape.vertices.view("V24"), cloud.vertices.view("V24")))


def test_proxy_size_is_validated():
    fine = _fine()
    with pytest.raises(ValueError, match="at least 100"):
        make_proxy(fine, 50)
    with pytest.raises(ValueError, match="smaller than the shape"):
        make_proxy(fine, fine.n_vertices)
    p = make_proxy(fine, 1500)
    with pytest.raises(ValueError, match=f"expected {p.shape.n_vertices} proxy rows"):
        p.transfer(np.zeros((p.shape.n_vertices + 1, 2)))


def test_service_computes_big_shapes_on_a_proxy(tmp_path):
    from fastapi.testclient import TestClient

    from lscnn.service.app import create_app
    from lscnn.service.settings import Settings

    st = Settings(
        model_dir=tmp_path / "no-models",
        cache_dir=tmp_path / "cache",
        proxy_above=1000,
        proxy_vertices=600,
    )
    fine = _fine()
    small = bumpy(3)  # 642 vertices: below the threshold, computed as it is
    ply = trimesh.Trimesh(fine.vertices, fine.faces, process=False).export(file_type="ply")
    ply_small = trimesh.Trimesh(small.vertices, small.faces, process=False).export(file_type="ply")
    with TestClient(create_app(st)) as client:
        r = client.post("/descriptors", files={"file": ("big.ply", ply)}, data={"model": "hks"})
        assert r.status_code == 200, r.text
        body = r.json()
        assert body["n_vertices"] == fine.n_vertices
        assert abs(body["computed_on"] - 600) < 60
        desc = np.asarray(body["descriptors"])
        assert desc.shape[0] == fine.n_vertices and np.all(np.isfinite(desc))
        r = client.post(
            "/correspond",
            files={"source": ("big.ply", ply), "target": ("small.ply", ply_small)},
            data={"model": "hks", "method": "fmap"},
        )
        assert r.status_code == 200, r.text
        out = r.json()
        assert out["source_computed_on"] == body["computed_on"]
        assert out["target_computed_on"] == small.n_vertices
        p2p = np.asarray(out["map"])
        assert p2p.shape == (fine.n_vertices,) and 0 <= p2p.min() and p2p.max() < small.n_vertices


def test_proxy_settings_are_consistent():
    from pydantic import ValidationError

    from lscnn.service.settings import Settings

    with pytest.raises(ValidationError, match="expected proxy_vertices below proxy_above"):
        Settings(proxy_above=1000, proxy_vertices=2000)


def test_proxy_of_a_finely_subdivided_mesh_has_no_slivers(monkeypatch):
    """Decimating a twice-subdivided mesh (coplanar vertices, float32-rounded as a PLY
    upload is) leaves slivers; the proxy drops them and keeps a usable spectrum."""
    import trimesh

    from lscnn import proxy as proxy_mod
    from lscnn.shape import face_areas
    from lscnn.spectrum import SpectralSettings, SpectralShape

    s = bumpy(3)
    v, f = s.vertices, s.faces
    for _ in range(2):
        v, f = trimesh.remesh.subdivide(v, f)
    fine = Shape(v.astype(np.float32).astype(np.float64), np.asarray(f, dtype=np.int64))
    p = make_proxy(fine, 2000)
    areas = face_areas(p.shape.vertices, p.shape.faces)
    assert areas.min() > 0.5 * proxy_mod.SLIVER_AREA * np.median(areas)
    evals = SpectralShape(p.shape, SpectralSettings(k=20)).evals
    assert evals[0] < 1e-6 < evals[1]
    monkeypatch.setattr(proxy_mod, "SLIVER_AREA", 0.0)
    raw = make_proxy(fine, 2000)
    raw_areas = face_areas(raw.shape.vertices, raw.shape.faces)
    assert raw_areas.min() < 1e-4 * np.median(raw_areas)  # the slivers the filter removes


def test_the_proxy_of_a_consistently_wound_scan_is_consistently_wound(monkeypatch):
    """FAUST_r tr_reg_081 subdivided twice and rounded to float32 (as a PLY upload is): its
    quadric decimation leaves two faces winding against each other, which the orientation
    channels refuse (422 over HTTP, found by ``benchmarks/big_pair.py``); its corners of
    tiny mass once zeroed its low eigenvalues (``lscnn.eigen``)."""
    from lscnn.orientation import winding_consistent
    from lscnn.working import working_copy

    root = needs_data("FAUST_r", "off", "tr_reg_081.off")
    m = trimesh.load(root, process=False)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    for _ in range(2):
        v, f = trimesh.remesh.subdivide(v, f)
    wc = working_copy(Shape(v.astype(np.float32).astype(np.float64), np.asarray(f, np.int64)))
    assert winding_consistent(wc.shape.faces)
    p = make_proxy(wc.shape)
    assert winding_consistent(p.shape.faces)
    evals = SpectralShape(p.shape, SpectralSettings(k=20)).evals
    assert evals[0] < 1e-6 and evals[1] > 1.0  # one piece, one zero eigenvalue
    # the premise: without dropping the faces that wind against a neighbour, it is not
    from lscnn import proxy as proxy_mod

    monkeypatch.setattr(proxy_mod, "winding_conflicts", lambda faces: np.zeros(len(faces), bool))
    raw = make_proxy(wc.shape)
    assert not winding_consistent(raw.shape.faces)
    assert raw.shape.faces.shape[0] - 10 <= p.shape.faces.shape[0] < raw.shape.faces.shape[0]
