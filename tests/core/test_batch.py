"""``lscnn batch``: resumable runs over folders and pairs, locally and on Dask."""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest
import trimesh
from conftest import bumpy
from threadpoolctl import threadpool_limits

import lscnn
from lscnn.api import Cache
from lscnn.batch import DaskEngine, expand_inputs, map_bytes, read_pairs, run_correspond
from lscnn.cli import main
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings


def _off(shape: Shape) -> str:
    mesh = trimesh.Trimesh(shape.vertices, shape.faces, process=False)
    return mesh.export(file_type="off")


@pytest.fixture(scope="module")
def no_models(tmp_path_factory):
    return tmp_path_factory.mktemp("no-models")


@pytest.fixture(scope="module")
def shapes(tmp_path_factory):
    """Three good meshes (642 vertices, K = 300 fits) in a folder, plus a README that a
    folder expansion must leave out."""
    folder = tmp_path_factory.mktemp("shapes")
    for i in range(3):
        (folder / f"s{i}.off").write_text(_off(bumpy(3, seed=i)))
    (folder / "README.md").write_text("not a shape")
    return folder


@pytest.fixture(scope="module")
def bad(tmp_path_factory):
    """A truncated OFF file and a file of garbage."""
    folder = tmp_path_factory.mktemp("bad")
    text = _off(bumpy(3, seed=5))
    (folder / "truncated.off").write_text(text[: len(text) // 2])
    (folder / "garbage.ply").write_bytes(b"\x00\x01garbage" * 50)
    return folder


def _argv(no_models, *extra):
    return ["--model", "hks", "--model-dir", str(no_models), *extra]


def test_a_truncated_file_a_cloud_for_an_oriented_model_and_a_missing_path(shapes, tmp_path):
    """With the shipped models: the report names all three failures with their reasons,
    the good shape is written as the one-by-one command writes it, and the exit status
    is 1. The cloud is one ball pivoting cannot cover, so it stays a point cloud, which
    a model with orientation channels refuses."""
    pytest.importorskip("pymeshlab")
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "good.off").write_text((shapes / "s0.off").read_text())
    text = (shapes / "s1.off").read_text()
    (folder / "truncated.off").write_text(text[: len(text) // 2])
    points = np.random.default_rng(0).uniform(-1.0, 1.0, size=(800, 3))
    np.savetxt(folder / "scattered.xyz", points)
    missing = tmp_path / "nowhere" / "missing.off"
    out = tmp_path / "out"
    argv = ["batch", "describe", str(folder), str(missing), "-o", str(out)]
    assert main([*argv, "--model", "lscnn2_oriented"]) == 1
    status = {
        os.path.basename(i["name"]): i
        for i in json.loads((out / "report.json").read_text())["items"]
    }
    assert status["good.off"]["status"] == "done"
    assert "OFF header declares 642 vertices" in status["truncated.off"]["error"]
    assert "OrientationError" in status["scattered.xyz"]["error"]
    assert "got a point cloud" in status["scattered.xyz"]["error"]
    assert "FileNotFoundError" in status["missing.off"]["error"]
    one = tmp_path / "one.npy"
    assert (
        main(["describe", str(folder / "good.off"), "--method", "lscnn2_oriented", "-o", str(one)])
        == 0
    )
    np.testing.assert_allclose(np.load(out / "good.npy"), np.load(one), rtol=1e-5, atol=1e-6)


def test_folders_expand_to_supported_files(shapes, tmp_path):
    got = expand_inputs([shapes, tmp_path / "missing.off"])
    assert [p.name for p in got] == ["s0.off", "s1.off", "s2.off", "missing.off"]
    pairs = tmp_path / "pairs.txt"
    pairs.write_text("# comment\na.off  b.off\n\n/abs/c.off d.off # trailing\n")
    assert read_pairs(pairs) == [
        (tmp_path / "a.off", tmp_path / "b.off"),
        (Path("/abs/c.off"), tmp_path / "d.off"),
    ]
    pairs.write_text("a.off b.off c.off\n")
    with pytest.raises(ValueError, match="expected 'SOURCE TARGET'"):
        read_pairs(pairs)


def test_batch_describe_reports_bad_files_and_resumes(shapes, bad, no_models, tmp_path):
    out = tmp_path / "out"
    missing = tmp_path / "nowhere" / "missing.off"
    argv = ["batch", "describe", str(shapes), str(bad), str(missing), "-o", str(out)]
    assert main([*argv, *_argv(no_models)]) == 1
    report = json.loads((out / "report.json").read_text())
    status = {os.path.basename(i["name"]): i for i in report["items"]}
    assert report["summary"] == {"done": 3, "skipped": 0, "failed": 3}
    assert status["truncated.off"]["status"] == "failed"
    assert "OFF header declares 642 vertices" in status["truncated.off"]["error"]
    assert "ShapeFormatError" in status["garbage.ply"]["error"]
    assert "FileNotFoundError" in status["missing.off"]["error"]
    for i in range(3):
        item = status[f"s{i}.off"]
        assert item["status"] == "done" and item["error"] is None and item["seconds"] > 0
        got = np.load(out / f"s{i}.npy", allow_pickle=False)
        # what the one-by-one command writes
        one = tmp_path / f"one{i}.npy"
        assert main(["describe", str(shapes / f"s{i}.off"), "--method", "hks", "-o", str(one)]) == 0
        np.testing.assert_allclose(got, np.load(one), rtol=1e-5, atol=1e-6)
        assert got.dtype == np.float32 and got.shape == (642, 16)
    assert not list(out.glob(".tmp-*"))
    # a rerun skips what is there and retries only the failures
    mtimes = {p.name: p.stat().st_mtime_ns for p in out.glob("s*.npy")}
    (out / "s1.npy").unlink()
    assert main([*argv, *_argv(no_models)]) == 1
    report = json.loads((out / "report.json").read_text())
    assert report["summary"] == {"done": 1, "skipped": 2, "failed": 3}
    assert (out / "s0.npy").stat().st_mtime_ns == mtimes["s0.npy"]
    assert (out / "s1.npy").exists()
    # without the bad inputs everything is done: exit 0
    assert main(["batch", "describe", str(shapes), "-o", str(out), *_argv(no_models)]) == 0


def test_batch_correspond_template_equals_one_by_one(shapes, bad, no_models, tmp_path):
    out = tmp_path / "maps"
    tpl = shapes / "s0.off"
    argv = ["batch", "correspond", str(shapes), str(bad / "truncated.off"), "--template"]
    argv += [str(tpl), "-o", str(out), "--method", "nn", *_argv(no_models)]
    assert main(argv) == 1
    report = json.loads((out / "report.json").read_text())
    assert report["summary"] == {"done": 2, "skipped": 0, "failed": 1}
    assert sorted(p.name for p in out.glob("*.txt")) == ["s1__s0.txt", "s2__s0.txt"]
    for i in (1, 2):
        one = tmp_path / f"one{i}.txt"
        cli = ["correspond", str(shapes / f"s{i}.off"), str(tpl), "-o", str(one), "--method"]
        with threadpool_limits(1):  # batch tasks run with one BLAS thread
            assert main([*cli, "nn", *_argv(no_models)]) == 0
        assert (out / f"s{i}__s0.txt").read_bytes() == one.read_bytes()
    assert main(argv) == 1  # the truncated file still fails; the rest is skipped
    report = json.loads((out / "report.json").read_text())
    assert report["summary"] == {"done": 0, "skipped": 2, "failed": 1}


def test_pairs_file_and_formats(shapes, no_models, tmp_path):
    pairs = tmp_path / "pairs.txt"
    pairs.write_text(f"{shapes / 's1.off'} {shapes / 's2.off'}\n")
    out = tmp_path / "out"
    argv = ["batch", "correspond", "--pairs", str(pairs), "-o", str(out), "--format", "vts"]
    assert main([*argv, "--method", "nn", *_argv(no_models)]) == 0
    vts = np.loadtxt(out / "s1__s2.vts", dtype=np.int64)
    ref = lscnn.correspond(
        shapes / "s1.off", shapes / "s2.off", model="hks", method="nn", model_dir=no_models
    )
    assert np.mean(vts - 1 == ref.p2p_12) > 0.99
    assert map_bytes(np.array([0, 2]), "txt") == b"0\n2\n"
    assert map_bytes(np.array([0, 2]), "vts") == b"1\n3\n"
    with pytest.raises(ValueError, match="expected a map format"):
        map_bytes(np.array([0]), "csv")
    assert main(["batch", "correspond", "-o", str(out), *_argv(no_models)]) == 2


def test_a_seeded_cache_computes_no_spectrum(shapes):
    """A template's working copy and spectrum go to the pair tasks (Cache.snapshot/seed):
    a cache seeded with them never calls its compute function for that shape."""
    shape = lscnn.api.as_shape(shapes / "s0.off")
    first = Cache()
    settings = SpectralSettings()
    key = first.put(shape)
    wkey, wc = first.working(key, shape)
    spec = first.spectral(wkey, wc.shape, settings).spectrum

    def refuse(*_):
        raise AssertionError("spectrum recomputed")

    second = Cache(compute=refuse)
    second.seed(first.snapshot())
    assert second.working(key, shape)[0] == wkey
    np.testing.assert_array_equal(second.spectral(wkey, wc.shape, settings).evecs, spec.evecs)
    with pytest.raises(AssertionError, match="recomputed"):  # another shape does compute
        other = lscnn.api.as_shape(shapes / "s1.off")
        second.spectral(second.put(other), other, settings)


def test_dask_local_cluster_writes_the_bytes_of_the_local_run(shapes, bad, no_models, tmp_path):
    pytest.importorskip("dask.distributed")
    inputs = [shapes, bad / "truncated.off"]
    local, dist = tmp_path / "local", tmp_path / "dask"
    tpl = shapes / "s0.off"
    pairs = [(p, tpl) for p in expand_inputs(inputs) if p != tpl]
    assert main(["batch", "describe", *map(str, inputs), "-o", str(local), *_argv(no_models)]) == 1
    run_correspond(pairs, local / "maps", model="hks", model_dir=no_models)
    engine = DaskEngine(None, workers=2, memory_limit="2GiB")
    assert engine.cluster is None  # started on first use, not for a run with nothing to do
    try:
        info = engine.client.scheduler_info()
        assert len(info["workers"]) == 2
        assert all(w["nthreads"] == 1 for w in info["workers"].values())
        assert all(w["memory_limit"] == 2 * 2**30 for w in info["workers"].values())
        rep = lscnn.batch.run_describe(
            inputs, dist, model="hks", model_dir=no_models, engine=engine
        )
        rep2 = run_correspond(pairs, dist / "maps", model="hks", model_dir=no_models, engine=engine)
    finally:
        engine.close()
    assert rep.counts == {"done": 3, "skipped": 0, "failed": 1}
    assert rep2.counts == {"done": 2, "skipped": 0, "failed": 1}
    for sub in ("", "maps"):
        names = sorted(p.name for p in (local / sub).iterdir() if p.name != "report.json")
        assert names == sorted(p.name for p in (dist / sub).iterdir() if p.name != "report.json")
        for name in names:
            if (local / sub / name).is_file():
                assert (local / sub / name).read_bytes() == (dist / sub / name).read_bytes()
    assert sorted(p.name for p in (dist / "maps").glob("*.txt")) == ["s1__s0.txt", "s2__s0.txt"]
