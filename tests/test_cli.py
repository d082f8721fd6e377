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
    from model_export.export import export
    from training.config import named_config
    from training.models import build_model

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


def test_console_script_runs_as_module(mesh_file, tmp_path):
    path, shape = mesh_file
    out = tmp_path / "hks.npy"
    proc = subprocess.run(
        [sys.executable, "-m", "lscnn.cli", "describe", str(path), "--k", "30", "-o", str(out)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    assert np.load(out).shape == (shape.n_vertices, 16)
