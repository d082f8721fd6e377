"""The ``lscnn describe`` command."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import trimesh
from conftest import bumpy

from lscnn.cli import main
from lscnn.spectrum import SpectralSettings, SpectralShape


@pytest.fixture(scope="module")
def mesh_file(tmp_path_factory):
    s = bumpy(2)
    path = tmp_path_factory.mktemp("cli") / "bumpy.ply"
    trimesh.Trimesh(s.vertices, s.faces, process=False).export(path)
    return path, s


@pytest.mark.parametrize("method,dim", [("hks", 16), ("wks", 16), ("gps", 16), ("geovec", 150)])
def test_describe_writes_float32_descriptors(mesh_file, tmp_path, method, dim):
    path, shape = mesh_file
    out = tmp_path / f"{method}.npy"
    assert main(["describe", str(path), "--method", method, "--k", "40", "-o", str(out)]) == 0
    got = np.load(out, allow_pickle=False)
    assert got.dtype == np.float32 and got.shape == (shape.n_vertices, dim)
    ref = SpectralShape(shape, SpectralSettings(k=40))
    expect = {"hks": ref.hks, "wks": ref.wks, "gps": ref.gps}.get(method)
    np.testing.assert_allclose(
        got, expect() if expect else ref.geometry_vectors, rtol=1e-5, atol=1e-6
    )


def test_describe_with_a_registered_onnx_model(mesh_file, tmp_path):
    torch = pytest.importorskip("torch")
    from lscnn.export.export import export
    from lscnn.training.config import named_config
    from lscnn.training.models import build_model

    cfg = named_config("tiny", model="lscnn2", spectral=SpectralSettings(k=40))
    torch.manual_seed(0)
    model = build_model(cfg)
    ck = tmp_path / "ck.pt"
    torch.save({"config": cfg.to_dict(), "state_dict": model.state_dict(), "step": 0}, ck)
    export(ck, tmp_path / "models" / "mine.onnx", "mine")
    path, shape = mesh_file
    out = tmp_path / "mine.npy"
    argv = ["describe", str(path), "--method", "mine", "--model-dir", str(tmp_path / "models")]
    assert main([*argv, "-o", str(out)]) == 0
    sshape = SpectralShape(shape, cfg.spectral)
    with torch.no_grad():
        ref = model(
            *(
                torch.from_numpy(np.ascontiguousarray(a))
                for a in (sshape.geometry_vectors, sshape.evecs, sshape.evals, sshape.mass)
            )
        ).numpy()
    np.testing.assert_allclose(np.load(out), ref, atol=1e-4 * np.abs(ref).max())
    # the model fixes its own spectral settings
    assert main([*argv, "--k", "30", "-o", str(out)]) == 2
    assert main([*argv[:2], "--method", "nope", "-o", str(out)]) == 2


def test_describe_bad_input_exits_2_with_message(tmp_path, capsys):
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n")
    assert main(["describe", str(bad), "-o", str(tmp_path / "x.npy")]) == 2
    assert "NaN" in capsys.readouterr().err
    assert main(["describe", str(tmp_path / "missing.off"), "-o", str(tmp_path / "x.npy")]) == 2


def test_cotangent_operator_on_a_point_cloud_exits_2_without_a_traceback(tmp_path):
    cloud = tmp_path / "cloud.xyz"
    np.savetxt(cloud, np.random.default_rng(0).normal(size=(200, 3)))
    argv = ["describe", str(cloud), "--method", "hks", "--k", "40", "--operator", "cotangent"]
    proc = subprocess.run(
        [sys.executable, "-m", "lscnn.cli", *argv, "-o", str(tmp_path / "x.npy")],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    assert "expected a triangle mesh for the cotangent operator, got a point cloud" in proc.stderr


def test_console_script_runs_as_module(mesh_file, tmp_path):
    path, shape = mesh_file
    out = tmp_path / "hks.npy"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "lscnn.cli",
            "describe",
            str(path),
            "--method",
            "hks",
            "--k",
            "30",
            "-o",
            str(out),
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    assert np.load(out).shape == (shape.n_vertices, 16)


# --------------------------------------------------------------------------- issue 25


def _off(shape, path):
    path.write_text(
        trimesh.Trimesh(shape.vertices, shape.faces, process=False).export(file_type="off")
    )
    return path


@pytest.fixture(scope="module")
def pair_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("pair")
    s = bumpy(3, seed=0)
    perm = np.random.default_rng(0).permutation(s.n_vertices)
    inv = np.argsort(perm)
    t = type(s)(s.vertices[perm] * 1.01, inv[s.faces])
    return _off(s, folder / "a.off"), _off(t, folder / "b.off"), inv


@pytest.fixture(scope="module")
def no_models(tmp_path_factory):
    return tmp_path_factory.mktemp("no-models")


def test_correspond_equals_the_service_answer(pair_files, no_models, tmp_path):
    from fastapi.testclient import TestClient

    from lscnn.service.app import create_app
    from lscnn.service.settings import Settings

    a, b, inv = pair_files
    settings = Settings(model_dir=no_models, cache_dir=tmp_path / "cache", workers=2)
    with TestClient(create_app(settings)) as client:
        files = {"source": ("a.off", a.read_bytes()), "target": ("b.off", b.read_bytes())}
        r = client.post("/correspond", files=files, data={"model": "wks"})
    assert r.status_code == 200, r.text
    served = np.array(r.json()["map"])
    argv = ["correspond", str(a), str(b), "--model", "wks", "--model-dir", str(no_models)]
    txt, vts, npy = tmp_path / "m.txt", tmp_path / "m.vts", tmp_path / "m.npy"
    c, ply = tmp_path / "C.npy", tmp_path / "t.ply"
    assert main([*argv, "-o", str(txt), "--fmap", str(c), "--ply", str(ply)]) == 0
    got = np.loadtxt(txt, dtype=np.int64)
    assert np.array_equal(got, served)
    assert np.mean(got == inv) > 0.9  # the permuted copy is found
    assert main([*argv, "-o", str(vts)]) == 0
    assert np.array_equal(np.loadtxt(vts, dtype=np.int64), served + 1)
    assert main([*argv, "-o", str(npy)]) == 0
    assert np.array_equal(np.load(npy), served) and np.load(npy).dtype == np.int64
    assert np.load(c).shape == (100, 100)
    # the target, coloured by the source's positions through the map target -> source
    from lscnn.cli import position_colors

    mesh = trimesh.load(ply, process=False)
    src = trimesh.load(a, process=False)
    rgb = np.asarray(mesh.visual.vertex_colors)[:, :3]
    assert rgb.shape == (len(inv), 3) and len(mesh.faces) == len(src.faces)
    src_rgb = position_colors(np.asarray(src.vertices))
    perm = np.argsort(inv)  # target vertex j is source vertex perm[j]
    assert np.mean(np.all(rgb == src_rgb[perm], axis=1)) > 0.9


def test_correspond_refuses_unknown_extensions(pair_files, tmp_path, capsys):
    a, b, _ = pair_files
    assert main(["correspond", str(a), str(b), "-o", str(tmp_path / "m.csv")]) == 2
    assert "expected a file name ending in .txt, .vts, .npy" in capsys.readouterr().err
    assert main(["correspond", str(a), str(b), "-o", "m.txt", "--fmap", "C.txt"]) == 2
    assert not (tmp_path / "m.csv").exists()


def test_describe_txt_output_and_refused_extension(mesh_file, tmp_path, capsys):
    path, _ = mesh_file
    npy, txt = tmp_path / "d.npy", tmp_path / "d.txt"
    assert main(["describe", str(path), "--method", "hks", "--k", "40", "-o", str(npy)]) == 0
    assert main(["describe", str(path), "--method", "hks", "--k", "40", "-o", str(txt)]) == 0
    assert not (tmp_path / "d.txt.npy").exists()
    np.testing.assert_array_equal(np.loadtxt(txt, dtype=np.float32), np.load(npy))
    assert (
        main(["describe", str(path), "--method", "hks", "--k", "40", "-o", str(tmp_path / "d.csv")])
        == 2
    )
    err = capsys.readouterr().err
    assert "expected a file name ending in .npy, .txt" in err and "d.csv" in err
    assert not list(tmp_path.glob("d.csv*"))


def test_version_and_raw_help(capsys):
    from lscnn import __version__

    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0 and capsys.readouterr().out.strip() == f"lscnn {__version__}"
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    # the description's lines and indentation are kept
    assert "\n    lscnn correspond SOURCE TARGET -o map.txt" in out
    assert "\n    lscnn batch describe INPUTS... -o DIR" in out


def test_commands_run_with_one_blas_thread_by_default(monkeypatch, tmp_path):
    """`lscnn describe` and the others run single-threaded BLAS unless told otherwise,
    and the library's limits are back afterwards."""
    from threadpoolctl import threadpool_info

    import lscnn.cli as cli

    def blas() -> set[int]:
        return {i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"}

    seen: list[set[int]] = []
    monkeypatch.setattr(cli, "_describe", lambda args: seen.append(blas()) or 0)
    before = blas()
    argv = ["describe", "x.off", "-o", str(tmp_path / "x.npy")]
    assert main(argv) == 0
    assert main(["--blas-threads", "2", *argv]) == 0
    assert main(["--blas-threads", "0", *argv]) == 0
    assert seen == [{1}, {2}, before] and blas() == before
    with pytest.raises(SystemExit):
        main(["--blas-threads", "-1", *argv])


#: a child that cannot import the web stack or torch, as after ``pip install lscnn``
_WITHOUT_EXTRAS = """
import importlib.abc, sys
BLOCKED = {"fastapi", "starlette", "uvicorn", "pydantic", "pydantic_settings", "torch"}
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
sys.meta_path.insert(0, Block())
import lscnn, lscnn.api, lscnn.batch, lscnn.client, lscnn.cli
sys.exit(lscnn.cli.main(sys.argv[1:]))
"""


def test_the_core_and_its_cli_work_without_the_web_stack_or_torch(tmp_path):
    s = bumpy(3)
    path, out = tmp_path / "shape.ply", tmp_path / "d.npy"
    trimesh.Trimesh(s.vertices, s.faces, process=False).export(path)
    run = subprocess.run(
        [
            sys.executable,
            "-c",
            _WITHOUT_EXTRAS,
            "describe",
            str(path),
            "--method",
            "lscnn2",
            "-o",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert run.returncode == 0, run.stderr
    assert np.load(out).shape == (s.n_vertices, 16)
    serve = subprocess.run(
        [sys.executable, "-c", _WITHOUT_EXTRAS, "serve", "--port", "1"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert serve.returncode == 2, serve.stderr
    assert "pip install 'lscnn[serve]'" in serve.stderr and "Traceback" not in serve.stderr


def test_describe_runs_a_model_as_the_library_and_the_service_do(tmp_path, capsys):
    """Without spectrum flags ``lscnn describe`` is :func:`lscnn.describe` (``model=auto`` by
    default; working copy included, so a point cloud gets the triangulated copy's
    descriptors); with them and no classic method named it refuses."""
    pytest.importorskip("pymeshlab")
    import lscnn

    s = bumpy(3)
    mesh, cloud = tmp_path / "shape.ply", tmp_path / "cloud.xyz"
    trimesh.Trimesh(s.vertices, s.faces, process=False).export(mesh)
    np.savetxt(cloud, s.vertices)
    for path in (mesh, cloud):
        out = tmp_path / f"{path.stem}.npy"
        assert main(["describe", str(path), "-o", str(out)]) == 0
        want = lscnn.describe(str(path))
        np.testing.assert_allclose(np.load(out), want, rtol=1e-5, atol=1e-6)
    assert np.load(tmp_path / "shape.npy").shape == (s.n_vertices, 64)  # lscnn2_fmap
    assert main(["describe", str(mesh), "--k", "40", "-o", str(tmp_path / "x.npy")]) == 2
    assert "expected --method hks, wks, gps or geovec" in capsys.readouterr().err
