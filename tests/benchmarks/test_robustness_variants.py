"""The variant builders of ``benchmarks/robustness.py`` carry the ground truth exactly
(no data folder needed: small trimesh shapes)."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from benchmarks import robustness as rb


@pytest.fixture(scope="module")
def sphere() -> tuple[np.ndarray, np.ndarray]:
    m = trimesh.creation.icosphere(subdivisions=4)  # 2562 vertices, 5120 faces
    return np.asarray(m.vertices, np.float64), np.asarray(m.faces, np.int64)


@pytest.fixture(scope="module")
def capsule() -> tuple[np.ndarray, np.ndarray]:
    m = trimesh.creation.capsule(height=2.0, radius=0.3, count=[24, 24])
    m.merge_vertices()
    return np.asarray(m.vertices, np.float64), np.asarray(m.faces, np.int64)


def rng(seed: int = 1) -> np.random.Generator:
    return np.random.default_rng(seed)


def check_valid(b: rb.Built, n_original: int) -> None:
    """Shapes and index ranges of a built variant."""
    assert b.vertex_map.shape == (n_original,)
    assert b.origin.shape == (len(b.vertices),)
    assert b.vertex_map.max() < len(b.vertices)
    assert b.vertex_map.min() >= -1
    assert b.origin.min() >= 0 and b.origin.max() < n_original
    if b.faces is not None:
        assert b.faces.min() >= 0 and b.faces.max() < len(b.vertices)


def test_clean_is_identity(sphere):
    v, f = sphere
    b = rb.clean(v, f, rng())
    check_valid(b, len(v))
    assert np.array_equal(b.vertex_map, np.arange(len(v)))


def test_decimate_maps_onto_existing_nearby_vertices(sphere):
    v, f = sphere
    b = rb.decimate(v, f, rng(), n_vertices=300)
    check_valid(b, len(v))
    assert b.faces is not None
    assert 250 <= len(b.vertices) <= 350
    assert (b.vertex_map >= 0).all()  # decimation removes no surface
    # every new vertex is the image of some original vertex, and is used by a face
    assert np.array_equal(np.unique(b.vertex_map), np.arange(len(b.vertices)))
    assert np.array_equal(np.unique(b.faces), np.arange(len(b.vertices)))
    assert len(np.unique(np.sort(b.faces, axis=1), axis=0)) == len(b.faces)  # no repeats
    # an original vertex lands on a new vertex near it (a few original edge lengths)
    edge = np.linalg.norm(v[f[:, 0]] - v[f[:, 1]], axis=1).mean()
    moved = np.linalg.norm(b.vertices[b.vertex_map] - v, axis=1)
    assert np.median(moved) < 2 * edge and moved.max() < 6 * edge


def test_subdivide_keeps_original_vertices_first(sphere):
    v, f = sphere
    b = rb.subdivide(v, f, rng())
    check_valid(b, len(v))
    assert b.faces is not None and len(b.faces) == 4 * len(f)
    assert np.array_equal(b.vertices[b.vertex_map], v)
    assert np.array_equal(b.origin[: len(v)], np.arange(len(v)))


def test_remesh_map_is_nearest_new_vertex(sphere):
    v, f = sphere
    b = rb.remesh_isotropic(v, f, rng(), n_vertices=800)
    check_valid(b, len(v))
    assert b.faces is not None
    assert 500 < len(b.vertices) < 1200
    d_mapped = np.linalg.norm(b.vertices[b.vertex_map] - v, axis=1)
    d_all = np.linalg.norm(v[:, None, :] - b.vertices[None, :, :], axis=2).min(axis=1)
    assert np.allclose(d_mapped, d_all)


@pytest.mark.parametrize("percent", [0.25, 0.5])
def test_noise_has_the_requested_sigma(sphere, percent):
    v, f = sphere
    b = rb.add_noise(v, f, rng(), percent=percent)
    check_valid(b, len(v))
    sigma = np.std(b.vertices - v)  # 3 x 2562 samples
    want = percent / 100 * np.sqrt(rb.mesh_area(v, f))
    assert abs(sigma / want - 1) < 0.05
    assert np.array_equal(b.faces, f)


@pytest.mark.parametrize("variant, keep", [("partial_75", 0.75), ("partial_50", 0.5)])
def test_cut_plane_keeps_coordinates_and_marks_removed(sphere, variant, keep):
    v, f = sphere
    build = rb.SPECS[variant].source
    assert build is not None and rb.SPECS[variant].target is None
    b = build(v, f, rng())
    check_valid(b, len(v))
    kept = b.vertex_map >= 0
    assert keep - 0.1 < kept.mean() <= keep + 0.01
    assert np.array_equal(b.vertices[b.vertex_map[kept]], v[kept])
    assert np.array_equal(b.origin, np.flatnonzero(kept))
    # every kept face is an original face, re-indexed
    assert b.faces is not None
    orig = {tuple(x) for x in f.tolist()}
    assert all(tuple(x) in orig for x in b.origin[b.faces].tolist())
    # removed vertices lie on one side of a plane: a linear separator exists
    n = np.linalg.lstsq(np.c_[v, np.ones(len(v))], np.where(kept, 1.0, -1.0), rcond=None)[0]
    assert (np.sign(np.c_[v, np.ones(len(v))] @ n) == np.where(kept, 1, -1)).mean() > 0.97


def test_holes_remove_about_5_percent_and_keep_coordinates(sphere):
    v, f = sphere
    b = rb.punch_holes(v, f, rng(), holes=10, share=0.005)
    check_valid(b, len(v))
    assert b.faces is not None
    removed_faces = 1 - len(b.faces) / len(f)
    assert 0.03 < removed_faces <= 0.05 + 1e-9
    kept = b.vertex_map >= 0
    assert (~kept).any()
    assert np.array_equal(b.vertices[b.vertex_map[kept]], v[kept])
    # a removed vertex is referenced by no kept face
    assert not np.isin(np.flatnonzero(~kept), b.origin[b.faces]).any()
    assert trimesh.Trimesh(b.vertices, b.faces, process=False).is_watertight is False


def test_fragments_add_components_after_the_original_vertices(capsule):
    v, f = capsule
    before = rb.n_components(f, len(v))
    b = rb.add_fragments(v, f, rng(), n_fragments=20, fragment_faces=4)
    check_valid(b, len(v))
    assert b.faces is not None
    assert rb.n_components(b.faces, len(b.vertices)) >= before + 21
    kept = b.vertex_map >= 0
    n_kept = int(kept.sum())
    # surviving original vertices first, in order, coordinates unchanged
    assert np.array_equal(b.vertex_map[kept], np.arange(n_kept))
    assert np.array_equal(b.vertices[:n_kept], v[kept])
    # fragment vertices: copies of their origin moved off the surface
    frag = b.vertices[n_kept:]
    assert len(frag) >= 20 * 3
    off = np.linalg.norm(frag - v[b.origin[n_kept:]], axis=1)
    scale = np.sqrt(rb.mesh_area(v, f))
    assert (off > 0.005 * scale).all() and (off < 0.08 * scale).all()


def test_flip_reverses_the_share_of_faces_only(sphere):
    v, f = sphere
    b = rb.flip_faces(v, f, rng(), share=0.3)
    check_valid(b, len(v))
    assert b.faces is not None
    assert np.array_equal(b.vertices[b.vertex_map], v)
    flipped = (b.faces != f).any(axis=1)
    assert flipped.sum() == round(0.3 * len(f))
    assert np.array_equal(b.faces[flipped], f[flipped][:, ::-1])
    assert np.array_equal(np.sort(b.faces, axis=1), np.sort(f, axis=1))


def test_point_clouds(sphere):
    v, f = sphere
    pc = rb.point_cloud(v, f, rng())
    check_valid(pc, len(v))
    assert pc.faces is None and np.array_equal(pc.vertices, v)
    half = rb.subsample_points(v, f, rng(), keep=0.5)
    check_valid(half, len(v))
    assert half.faces is None and len(half.vertices) == round(len(v) / 2)
    assert np.array_equal(half.vertices, v[half.origin])
    assert np.array_equal(half.vertex_map[half.origin], np.arange(len(half.vertices)))
    # a vertex not kept goes to its nearest kept point
    gone = np.setdiff1d(np.arange(len(v)), half.origin)
    d = np.linalg.norm(v[gone][:, None] - half.vertices[None], axis=2)
    assert np.allclose(d[np.arange(len(gone)), half.vertex_map[gone]], d.min(axis=1))  # ties


def test_builders_are_deterministic(capsule):
    v, f = capsule
    for build in (rb.add_fragments, rb.punch_holes, rb.cut_plane, rb.flip_faces):
        a, b = build(v, f, rng(7)), build(v, f, rng(7))
        assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.vertex_map, b.vertex_map)


def test_pairs_and_points_are_fixed():
    pairs = rb.chosen_pairs(40)
    assert len(pairs) == 40 == len(set(pairs)) and all(i < j < 20 for i, j in pairs)
    assert pairs == rb.chosen_pairs(40)
    assert rb.chosen_pairs(500) == rb.all_pairs()
    pts = rb.template_points(5000, 1000)
    assert len(np.unique(pts)) == 1000 and np.array_equal(pts, rb.template_points(5000, 1000))


def test_the_recorded_command_carries_the_server_settings(monkeypatch: pytest.MonkeyPatch) -> None:
    import os

    from benchmarks.robustness import _command

    for key in [k for k in os.environ if k.startswith("LSCNN_")]:
        monkeypatch.delenv(key)
    monkeypatch.setenv("LSCNN_PROXY_ABOVE", "12000")
    monkeypatch.setenv("LSCNN_DATA", "/somewhere")
    cmd = _command(["--split", "val"])
    assert cmd.startswith("LSCNN_PROXY_ABOVE=12000 python -m benchmarks.robustness --split val")
    assert "/somewhere" not in cmd


def test_compact_jsonl_keeps_the_last_record_of_every_key(tmp_path) -> None:
    import json

    path = tmp_path / "run.jsonl"
    rows = [
        {"key": "a", "mean_error": 0.3},
        {"key": "b", "mean_error": 0.2},
        {"key": "a", "mean_error": 0.1},  # a --redo of "a"
    ]
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    assert rb.compact_jsonl(path) == 1
    assert [json.loads(line) for line in path.read_text().splitlines()] == [
        {"key": "a", "mean_error": 0.1},
        {"key": "b", "mean_error": 0.2},
    ]
    assert rb.compact_jsonl(path) == 0  # nothing left to drop
    assert rb.compact_jsonl(tmp_path / "missing.jsonl") == 0


def test_records_leave_out_the_upload_ids(tmp_path) -> None:
    import json

    body = {"map": [0, 1], "source_id": "ab" * 16, "target_id": "cd" * 16, "init": "wks"}
    assert rb._extra(body) == {"init": "wks"}
    path = tmp_path / "run.jsonl"
    old = {"key": "a", "seconds": 1.23456789, "answer": {"source_id": "ab", "init": "wks"}}
    path.write_text(json.dumps(old) + "\n")
    assert rb.compact_jsonl(path) == 0
    assert path.read_text() == '{"key":"a","seconds":1.2346,"answer":{"init":"wks"}}\n'


def test_cross_subject_pairs_pair_two_bodies() -> None:
    from conftest import needs_data

    needs_data("FAUST_r")
    shapes, pairs = rb.cross_subject_set()
    names = [s.name for s in shapes]
    assert len(pairs) == 14 == len(set(pairs))
    subjects = [{int(names[i][-3:]) // 10, int(names[j][-3:]) // 10} for i, j in pairs]
    assert all(len(s) == 2 and 7 in s for s in subjects)  # validation (07x) and another subject
    assert [names[i] for i, _ in pairs[:7]] == [f"tr_reg_{k:03d}" for k in range(70, 77)]
    assert [names[i] for i, _ in pairs[7:]] == [f"tr_reg_{k:03d}" for k in range(0, 70, 10)]


def test_cross_subject_split_refuses_scape_r() -> None:
    with pytest.raises(SystemExit):
        rb.main(["--split", "val_cross", "--sets", "scape_r", "--out", "/nonexistent/x.json"])


def test_composed_builders_carry_the_ground_truth_through_every_step(capsule):
    """compose(holes, fragments): a vertex either step removed is -1, every other one keeps
    its coordinates, and every new vertex's origin is the original vertex it came from."""
    v, f = capsule
    both = rb.compose(rb.punch_holes, rb.add_fragments)(v, f, rng(3))
    check_valid(both, len(v))
    holed = rb.punch_holes(v, f, rng(3))  # the first step alone, with the same draws
    kept = both.vertex_map >= 0
    assert not kept[holed.vertex_map < 0].any()  # removed by the holes
    assert (holed.vertex_map >= 0).sum() > kept.sum()  # and some by the detached extremity
    assert np.array_equal(both.vertices[both.vertex_map[kept]], v[kept])
    n_kept = int(kept.sum())  # the surviving vertices come first, then the fragments
    assert np.array_equal(both.vertices[:n_kept], v[both.origin[:n_kept]])
    scale = np.sqrt(rb.mesh_area(v, f))
    off = np.linalg.norm(both.vertices[n_kept:] - v[both.origin[n_kept:]], axis=1)
    assert len(off) >= 20 * 3 and (off > 0.005 * scale).all() and (off < 0.08 * scale).all()
    with pytest.raises(ValueError, match="mesh builders"):
        rb.compose(rb.point_cloud, rb.flip_faces)(v, f, rng())


def test_the_scan_variant_is_remeshed_noisy_holed_fragmented_and_flipped(capsule):
    v, f = capsule
    spec = rb.SPECS["scan"]
    assert spec.source is not None and spec.target is not None and spec.meshes
    t = spec.target(v, f, rng(5))
    check_valid(t, len(v))
    assert t.faces is not None
    assert rb.n_components(t.faces, len(t.vertices)) >= 1 + 1 + 20
    mesh = trimesh.Trimesh(t.vertices, t.faces, process=False)
    assert not mesh.is_winding_consistent and not mesh.is_watertight
    assert (t.vertex_map >= 0).mean() > 0.5
