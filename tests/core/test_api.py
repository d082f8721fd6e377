"""``lscnn.describe`` / ``lscnn.correspond``: the service's pipeline in one call."""

from __future__ import annotations

import io

import numpy as np
import pytest
import trimesh
from conftest import bumpy
from fastapi.testclient import TestClient

import lscnn
from lscnn.api import Cache, Pipeline, as_shape, default_registry
from lscnn.service.app import create_app
from lscnn.service.settings import Settings
from lscnn.shape import Shape


def _ply(v, f) -> bytes:
    return trimesh.Trimesh(v, f, process=False).export(file_type="ply")


@pytest.fixture(scope="module")
def pair():
    """A bumpy sphere and a damaged copy of it: 30% of faces flipped, a floating fragment
    first in the file and a loose vertex (so the target's working copy differs)."""
    s = bumpy(3)
    rng = np.random.default_rng(1)
    faces = s.faces.copy()
    flip = rng.random(len(faces)) < 0.3
    faces[flip] = faces[flip][:, ::-1]
    frag = trimesh.creation.icosphere(1, radius=0.05)
    frag_v = np.asarray(frag.vertices) + np.array([2.0, 0.0, 0.0])
    v = np.vstack([frag_v, s.vertices, [[0.0, 0.0, 3.0]]])
    f = np.vstack([frag.faces, faces + len(frag_v)])
    return s, Shape(v, f), len(frag_v)


@pytest.fixture(scope="module")
def no_models(tmp_path_factory):
    return tmp_path_factory.mktemp("no-models")


@pytest.fixture(scope="module")
def client(tmp_path_factory, no_models):
    settings = Settings(
        model_dir=no_models, cache_dir=tmp_path_factory.mktemp("cache"), workers=2, queue_size=4
    )
    with TestClient(create_app(settings)) as c:
        yield c


@pytest.mark.parametrize("method", ["fmap", "nn"])
def test_route_map_is_the_library_map(client, pair, no_models, method):
    s, t, _ = pair
    files = {
        "source": ("a.ply", _ply(s.vertices, s.faces)),
        "target": ("b.ply", _ply(t.vertices, t.faces)),
    }
    r = client.post("/correspond", files=files, data={"method": method, "model": "wks"})
    assert r.status_code == 200, r.text
    body = r.json()
    got = lscnn.correspond(s, t, model="wks", method=method, model_dir=no_models)
    assert isinstance(got, lscnn.Correspondence)
    assert np.array_equal(got.p2p_12, np.array(body["map"]))
    np.testing.assert_allclose(got.distance, body["distance"], rtol=1e-6)
    assert got.init == body["init"] and got.model == body["model"] == "wks"
    assert list(got.target_steps) == body["target_working_copy"]
    assert got.target_steps == ("largest_component", "winding_repaired")
    assert got.p2p_12.dtype == np.int64 and got.p2p_12.shape == (s.n_vertices,)
    assert got.desc1.shape == (s.n_vertices, 16) and got.desc2.shape == (t.n_vertices, 16)
    assert {"working_copy", "spectrum", "descriptor", "match"} <= set(got.seconds)


def test_descriptors_route_is_the_library_describe(client, pair, no_models):
    _, t, _ = pair
    r = client.post(
        "/descriptors",
        files={"file": ("b.ply", _ply(t.vertices, t.faces))},
        data={"model": "hks"},
        headers={"Accept": "application/x-npy"},
    )
    assert r.status_code == 200, r.text
    served = np.load(io.BytesIO(r.content), allow_pickle=False)
    mine = lscnn.describe(t, model="hks", model_dir=no_models)
    assert mine.dtype == np.float32 and mine.shape == (t.n_vertices, 16)
    # the service computes the spectrum in a worker process (its eigensolver helped by a
    # second one): the same eigenbasis to rounding, so equal descriptors to rounding
    np.testing.assert_allclose(served, mine, rtol=1e-5, atol=1e-6)


def test_every_input_kind_gives_the_same_map(pair, no_models, tmp_path):
    s, t, nf = pair
    pipe = Pipeline(default_registry(no_models), Cache())
    ref = lscnn.correspond(s, t, model="hks", method="nn", pipeline=pipe)
    # the copy is found: source vertex i is target vertex i + nf
    assert np.mean(ref.p2p_12 == np.arange(s.n_vertices) + nf) > 0.9
    path = tmp_path / "b.ply"
    path.write_bytes(_ply(t.vertices, t.faces))
    mesh = trimesh.Trimesh(s.vertices, s.faces, process=False)
    for src, tgt in (
        (mesh, str(path)),
        ((s.vertices, s.faces), path),
        (s, trimesh.Trimesh(t.vertices, t.faces, process=False)),
    ):
        got = lscnn.correspond(src, tgt, model="hks", method="nn", pipeline=pipe)
        assert np.array_equal(got.p2p_12, ref.p2p_12)


def test_functional_map_direction_and_orthogonality(pair, no_models):
    """On an isometric copy ``C_21`` is close to orthogonal, and it is the map that takes
    the target's eigenfunctions to the source's through ``p2p_12``."""
    s, _, _ = pair
    perm = np.random.default_rng(0).permutation(s.n_vertices)
    inv = np.argsort(perm)
    t = Shape(s.vertices[perm], inv[s.faces])
    got = lscnn.correspond(s, t, model="wks", model_dir=no_models)
    assert np.mean(got.p2p_12 == inv) > 0.9
    k = got.C_21.shape[0]
    assert got.C_21.shape == (k, k) and k == 100
    c = got.C_21[:20, :20]
    assert np.linalg.norm(c.T @ c - np.eye(20)) / np.sqrt(20) < 0.2
    # C_21 is the A1-projection of the target basis pulled back through p2p_12
    from lscnn.spectrum import SpectralShape

    sp1 = SpectralShape(s, default_registry(no_models).get("wks").settings)
    sp2 = SpectralShape(t, sp1.settings)
    phi1, phi2 = sp1.evecs[:, :k].astype(np.float64), sp2.evecs[:, :k].astype(np.float64)
    proj = phi1.T @ (sp1.mass[:, None] * phi2[got.p2p_12])
    np.testing.assert_allclose(got.C_21, proj, atol=1e-3)


def test_point_clouds_and_bad_inputs(pair, no_models):
    s, _, _ = pair
    cloud = as_shape(s.vertices)
    assert cloud.is_point_cloud and cloud.n_vertices == s.n_vertices
    assert as_shape(trimesh.PointCloud(s.vertices)).is_point_cloud
    with pytest.raises(ValueError, match=r"expected an \(N, 3\) array"):
        as_shape(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="got dict"):
        lscnn.describe({"v": 1}, model_dir=no_models)
    with pytest.raises(ValueError, match="expected method"):
        lscnn.correspond(s, s, method="magic", model_dir=no_models)
    with pytest.raises(FileNotFoundError):
        lscnn.describe("/nonexistent/shape.off", model_dir=no_models)


def test_a_cloud_pair_returns_the_proper_then_lower_energy_of_its_two_matches(no_models, caplog):
    """fmap between point clouds matches the pair through the triangulations and as bare
    points, and returns a map of handedness +1 before a mirror image, then the map of
    lower energy in the bare points' eigenbases."""
    from conftest import permuted

    from lscnn.matching import map_handedness

    s = bumpy(3)
    t, gt_12 = permuted(s)
    c1, c2 = Shape(s.vertices, None), Shape(t.vertices, None)
    pipe = Pipeline(default_registry(no_models), Cache())
    k1, k2 = pipe.key(c1), pipe.key(c2)
    (tri, tri_basis), (bare, basis) = pipe.maps((k1, c1), (k2, c2), "auto", "fmap")
    assert "triangulated" in tri.source_steps and "triangulated" in tri.target_steps
    assert "triangulated" not in bare.source_steps + bare.target_steps
    assert tri_basis.on1.faces is not None and basis.on1.faces is None  # the bare points
    assert bare.model == pipe._points_model("auto").name
    energies = basis.energy(tri.p2p_12), basis.energy(bare.p2p_12)
    assert energies[0] != energies[1]
    hands = [map_handedness(m.p2p_12, c1.vertices, c2.vertices) for m in (tri, bare)]
    with caplog.at_level("INFO", logger="lscnn.api"):
        got = pipe.correspond((k1, c1), (k2, c2), "auto", "fmap")
    assert "and as points" in caplog.text
    bare_wins = hands[1] > hands[0] or (hands[1] == hands[0] and energies[1] < energies[0])
    want = bare if bare_wins else tri
    assert np.array_equal(got.p2p_12, want.p2p_12)
    assert got.source_steps == want.source_steps and got.model == want.model
    assert np.mean(got.p2p_12 == gt_12) > 0.5
    # a mesh pair, and nn, are matched once
    caplog.clear()
    with caplog.at_level("INFO", logger="lscnn.api"):
        pipe.correspond((pipe.key(s), s), (pipe.key(t), t), "auto", "fmap")
        pipe.correspond((k1, c1), (k2, c2), "auto", "nn")
    assert "and as points" not in caplog.text
    assert len(pipe.maps((pipe.key(s), s), (pipe.key(t), t))) == 1
    assert len(pipe.maps((k1, c1), (k2, c2), "auto", "nn")) == 1


def test_the_model_of_bare_clouds():
    """auto and cloud-serving models match bare points; a model with orientation
    channels (which needs faces) does not."""
    pipe = Pipeline(default_registry(), Cache())
    support = pipe.registry.point_cloud_support()
    auto = pipe._points_model("auto")
    assert auto is not None and support[auto.name]
    for name, serves in support.items():
        got = pipe._points_model(name)
        assert (got is not None and got.name == name) if serves else got is None
    assert not all(support.values())  # the shipped models include one that needs faces


def test_the_package_root_exports_every_error():
    """Every error the library and the client raise to a caller is ``lscnn.<Name>``."""
    import inspect

    import lscnn.client
    import lscnn.errors

    found = {
        name: obj
        for module in (lscnn.errors, lscnn.client)
        for name, obj in vars(module).items()
        if inspect.isclass(obj) and issubclass(obj, Exception) and obj.__module__ == module.__name__
    }
    assert {"ShapeError", "OrientationError", "UnknownModelError", "LscnnHTTPError"} <= set(found)
    for name, cls in found.items():
        assert name in lscnn.__all__ and getattr(lscnn, name) is cls, name
    with pytest.raises(lscnn.UnknownModelError, match="nope"):
        lscnn.describe(np.random.default_rng(0).normal(size=(400, 3)), model="nope")


def test_a_working_copy_too_small_says_which_step_shrank_it():
    """Three separate spheres of 162 vertices: enough vertices in all (486 > K + 1), too few
    in the largest piece, which is what the working copy keeps."""
    from conftest import icosphere

    from lscnn.shape import Shape

    s = icosphere(2)
    shift = np.array([3.0, 0.0, 0.0])
    parts = [Shape(s.vertices + i * shift, s.faces + i * s.n_vertices) for i in range(3)]
    three = Shape(np.vstack([p.vertices for p in parts]), np.vstack([p.faces for p in parts]))
    with pytest.raises(lscnn.TooFewVerticesError, match=r"got 162 of its 486 .*largest_component"):
        lscnn.describe(three, model="hks")


def test_a_part_is_matched_again_onto_the_region_of_the_target_it_lands_on(no_models, caplog):
    """``Pipeline.on_region``: a part's map is matched again onto the region of the target
    it lands on, cut out as a shape of its own (``cropped``: its share of the area), and the
    map, indexed by the target's vertices, still lands on the part; a region of less than
    MIN_SHARE of the target's area is not matched onto."""
    from test_partial import cut

    from lscnn.matching import CROP_REACH, CROP_ROUNDS, Match

    whole = bumpy(4)
    part, used, share = cut(whole, 0.7)
    pipe = Pipeline(default_registry(no_models), Cache())
    m = pipe.model("auto", "fmap", (pipe.key(part), part), (pipe.key(whole), whole))
    key, wc = pipe.work(pipe.key(part), part)  # its cut closed, as the region's will be
    on1 = wc.shape
    d1 = pipe.describe_working(key, on1, m)
    sp1 = pipe.store.spectral(key, on1, m.settings).spectrum
    gt = used[wc.to_user]  # the target vertex of each working vertex of the part
    first = Match(gt.copy(), "model+wks", slope=share)
    with caplog.at_level("INFO", logger="lscnn.api"):
        got, cropped = pipe.on_region(on1, sp1, d1, pipe.key(whole), whole, first, m)
    assert caplog.text.count("matched onto the region") == CROP_ROUNDS
    assert share < cropped < share + 0.15  # the part and a ring of this coarse mesh
    assert got.slope == share and got.p2p_12.shape == (on1.n_vertices,)
    assert got.p2p_12.max() < whole.n_vertices
    # the images lie in the part's region (each round's region grows by up to a ring of
    # this coarse mesh around the last map's images)
    around = lscnn.fmap.image_region(gt, whole.vertices, whole.faces, reach=CROP_REACH)
    assert around[got.p2p_12].mean() > 0.85
    err = np.linalg.norm(whole.vertices[got.p2p_12] - whole.vertices[gt], axis=1)
    assert np.median(err) < 0.15  # the shape spans about 2
    folded = Match(np.full(on1.n_vertices, used[0]), "model+wks", slope=share)
    caplog.clear()
    with caplog.at_level("INFO", logger="lscnn.api"):
        same, none = pipe.on_region(on1, sp1, d1, pipe.key(whole), whole, folded, m)
    assert same is folded and none == 1.0
    assert "not matched onto" in caplog.text
