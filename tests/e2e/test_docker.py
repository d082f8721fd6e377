"""What can be checked without a Docker engine: the compose file, the
Dockerfile's promises, and the image's install step run as a plain script in
a fresh virtual environment."""

from __future__ import annotations

import re
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

import pytest
from conftest import build_context, clean_env

yaml = pytest.importorskip("yaml")

ROOT = Path(__file__).resolve().parents[2]
DOCKER = ROOT / "docker"


def test_compose_file_parses_and_is_consistent():
    compose = yaml.safe_load((DOCKER / "compose.yaml").read_text())
    svc = compose["services"]["lscnn"]
    context = (DOCKER / svc["build"]["context"]).resolve()
    assert context == ROOT
    assert (context / svc["build"]["dockerfile"]).is_file()
    cache = svc["environment"]["LSCNN_CACHE_DIR"]
    volumes = [v.split(":") for v in svc["volumes"]]
    assert [name for name, path in volumes if path == cache], "cache dir must be a volume"
    assert all(name in compose["volumes"] for name, _ in volumes)
    assert svc["ports"] == ["127.0.0.1:8000:8000"]
    for key in svc["environment"]:
        assert key.startswith("LSCNN_")
        field = key.removeprefix("LSCNN_").lower()
        from lscnn.service.settings import Settings

        assert field in Settings.model_fields, f"{key} is not a setting"


def test_dockerfile_is_slim_non_root_torch_free_with_healthcheck():
    text = (DOCKER / "Dockerfile").read_text()
    assert re.search(r"^FROM python:3\.\d+-slim", text, re.M)
    users = re.findall(r"^USER\s+(\S+)", text, re.M)
    assert users and users[-1] not in ("root", "0")
    assert "HEALTHCHECK" in text and "/healthz" in text
    assert "torch" not in text.lower()
    for src in re.findall(r"^COPY\s+(\S+)\s", text, re.M):
        assert (ROOT / src).exists(), f"COPY source {src} is missing"
    assert "dev" not in re.findall(r"pip install[^\n]*", text)


def test_wheel_in_a_fresh_venv_serves_the_shipped_models(tmp_path):
    """The wheel, installed by docker/install.sh (the image's install step) in a fresh
    virtual environment, holds one top-level package with the shipped models as package
    data, without torch: from another folder, with no model folder set, it serves
    lscnn2 and ``lscnn describe --method lscnn2`` works."""
    # the image's build context: what the Dockerfile copies, so no build/ lands in the checkout
    src, dist = build_context(tmp_path / "src"), tmp_path / "dist"
    build = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-w", str(dist), str(src)],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    (wheel,) = dist.glob("lscnn-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert {n.split("/")[0] for n in names if not n.startswith("lscnn-")} == {"lscnn"}
    shipped = {Path(n).name for n in names if n.startswith("lscnn/models/")}
    assert {"lscnn2.onnx", "lscnn2_fmap.onnx", "README.md"} <= shipped
    assert not [n for n in names if n.endswith(".pt")], "checkpoints are not package data"
    assert "lscnn/service/static/viewer.js" in names

    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    python = env_dir / "bin" / "python"
    env = clean_env()
    env["PATH"] = f"{env_dir / 'bin'}:{env['PATH']}"
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    proc = subprocess.run(
        ["sh", str(DOCKER / "install.sh"), str(wheel)],
        env=env,
        cwd=elsewhere,
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "ok" in proc.stdout
    probe = subprocess.run(
        [
            str(python),
            "-c",
            "import importlib.util as u, lscnn; "
            "print([u.find_spec(m) is None for m in ('torch', 'service', 'training')], "
            "lscnn.__file__)",
        ],
        env=env,
        cwd=elsewhere,
        capture_output=True,
        text=True,
        check=True,
    )
    absent, where = probe.stdout.strip().rsplit(" ", 1)
    assert absent == "[True, True, True]"
    assert Path(where).is_relative_to(env_dir), "the installed package, not the checkout"

    # the command line serves the shipped learned model from the package, torch-free
    import numpy as np
    import trimesh
    from conftest import bumpy

    s = bumpy(3)
    mesh = elsewhere / "shape.ply"
    trimesh.Trimesh(s.vertices, s.faces, process=False).export(mesh)
    run = subprocess.run(
        [
            str(env_dir / "bin" / "lscnn"),
            "describe",
            "shape.ply",
            "--method",
            "lscnn2",
            "-o",
            "d.npy",
        ],
        env=env,
        cwd=elsewhere,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert run.returncode == 0, run.stderr
    assert np.load(elsewhere / "d.npy").shape == (s.n_vertices, 16)

    # and so does the service
    import httpx
    from live_server import LiveServer

    with LiveServer(
        tmp_path / "srv", ready_timeout=120, python=str(python), cwd=elsewhere, shipped_models=True
    ) as srv:
        models = httpx.get(srv.url + "/models", timeout=10).json()
        assert {"lscnn2", "lscnn2_fmap"} <= {m["name"] for m in models["models"]}
        with open(mesh, "rb") as f:
            answer = httpx.post(
                srv.url + "/descriptors",
                files={"file": ("shape.ply", f.read())},
                data={"model": "lscnn2"},
                timeout=120,
            )
        assert answer.status_code == 200, answer.text
        body = answer.json()
        assert body["model"] == "lscnn2" and body["dim"] == 16
        served = np.asarray(body["descriptors"], dtype=np.float32)
        np.testing.assert_allclose(served, np.load(elsewhere / "d.npy"), rtol=1e-4, atol=1e-5)
