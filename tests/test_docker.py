"""What can be checked without a Docker engine: the compose file, the
Dockerfile's promises, and the image's install step run as a plain script in
a fresh virtual environment."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import venv
from pathlib import Path

import pytest

yaml = pytest.importorskip("yaml")

ROOT = Path(__file__).resolve().parents[1]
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
        from service.settings import Settings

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


def test_image_install_step_in_a_fresh_venv(tmp_path):
    """docker/install.sh installs the runtime dependencies only: the service
    imports and torch is absent."""
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    python = env_dir / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH")}
    env["PATH"] = f"{env_dir / 'bin'}:{env['PATH']}"
    proc = subprocess.run(
        ["sh", str(DOCKER / "install.sh"), str(ROOT)],
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "ok" in proc.stdout
    probe = subprocess.run(
        [str(python), "-c", "import importlib.util as u; print(u.find_spec('torch') is None)"],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    assert probe.stdout.strip() == "True"
    assert sys.executable != str(python)
    # the command line serves the shipped learned model from the registry, torch-free
    import numpy as np
    import trimesh
    from conftest import bumpy

    s = bumpy(3)
    mesh = tmp_path / "shape.ply"
    trimesh.Trimesh(s.vertices, s.faces, process=False).export(mesh)
    out = tmp_path / "d.npy"
    run = subprocess.run(
        [
            str(env_dir / "bin" / "lscnn"),
            "describe",
            str(mesh),
            "--method",
            "lscnn2",
            "-o",
            str(out),
        ],
        env={**env, "LSCNN_MODEL_DIR": str(ROOT / "models")},
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert run.returncode == 0, run.stderr
    assert np.load(out).shape == (s.n_vertices, 16)
