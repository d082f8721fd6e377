"""The README's test command is what CI runs; lint and types are clean."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import build_context, clean_env

ROOT = Path(__file__).resolve().parents[2]


def _block(marker: str, lang: str = "bash") -> str:
    """The code block the README marks with ``<!-- marker -->``."""
    text = (ROOT / "README.md").read_text()
    m = re.search(rf"<!-- {marker} -->\s*```{lang}\n(.+?)\n```", text, re.S)
    assert m, f"README must mark the block with <!-- {marker} -->"
    return m.group(1)


def test_ci_runs_exactly_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text().splitlines()
    assert _block("test-command").strip() in [line.strip() for line in ci]


@pytest.mark.parametrize(
    "tool,args",
    [
        ("ruff", ["check", "--no-cache", "."]),
        ("ruff", ["format", "--no-cache", "--check", "."]),
        ("mypy", []),
    ],
)
def test_static_checks_are_clean(tool, args):
    exe = shutil.which(tool, path=str(Path(sys.executable).parent)) or shutil.which(tool)
    if exe is None:
        pytest.skip(f"{tool} is not installed (it is in the [dev] extra)")
    proc = subprocess.run([exe, *args], cwd=ROOT, capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_readme_python_example_runs(tmp_path, monkeypatch):
    """The Python section's library example, as written (it makes its own shapes)."""
    code = _block("python-example", "python")
    monkeypatch.chdir(tmp_path)
    scope: dict[str, object] = {}
    exec(compile(code, "README.md", "exec"), scope)
    found = scope["found"]
    p2p = found.p2p_12  # type: ignore[attr-defined]
    assert p2p.shape == (642,) and found.C_21.shape == (100, 100)  # type: ignore[attr-defined]
    assert (tmp_path / "map.txt").read_text().split() == [str(i) for i in p2p]


def test_readme_lists_every_error_code_the_service_answers():
    from lscnn.service.errors import HTTP_CODES, SHAPE_ERRORS

    codes = {code for _, code in SHAPE_ERRORS.values()} | set(HTTP_CODES.values())
    codes |= {"bad_shape"}  # a ShapeError subclass without its own code
    for path in (ROOT / "lscnn" / "service").glob("*.py"):
        src = path.read_text()
        codes |= set(re.findall(r'ApiError\(\s*\d+,\s*"(\w+)"', src))
        codes |= set(re.findall(r'error_body\(\s*"(\w+)"', src))
        codes |= set(re.findall(r'"error": "(\w+)"', src))
    readme = (ROOT / "README.md").read_text()
    section = readme.split("Errors are JSON bodies", 1)[1].split("\n\n", 1)[0]
    assert {"missing_input", "unauthorized", "cors_refused", "bad_method"} <= codes
    missing = sorted(c for c in codes if f"`{c}`" not in section)
    assert not missing, f"README's error list lacks {missing}"


def _bash(code: str, cwd: Path, timeout: float) -> subprocess.CompletedProcess[str]:
    """``code`` in ``bash -e`` with this interpreter's bin folder first on PATH (its
    ``python``, ``lscnn``, ``dask`` and ``pip``) and no ``LSCNN_*`` settings."""
    env = clean_env()
    env["PATH"] = f"{Path(sys.executable).parent}:{env['PATH']}"
    return subprocess.run(
        ["bash", "-e", "-c", code],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )


def _meshes(folder: Path, *names: str) -> None:
    import trimesh
    from conftest import bumpy

    for i, name in enumerate(names):
        s = bumpy(3, seed=i)
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        trimesh.Trimesh(s.vertices, s.faces, process=False).export(folder / name)


def test_readme_serve_command_installs_and_serves(tmp_path):
    """The first-screen serve command, as written, in a copy of the source tree: a fresh
    venv, a regular (not editable) install of ``.[serve]``, and ``lscnn serve`` answering
    with the shipped models (on a free port instead of 8000)."""
    import httpx

    from benchmarks.live import free_port, wait_ready

    command = _block("serve-command")
    assert command.endswith("&& lscnn serve")
    src = build_context(tmp_path / "src")
    port = free_port()
    env = {**clean_env(), "LSCNN_CACHE_DIR": str(tmp_path / "cache")}
    log = tmp_path / "serve.log"
    with open(log, "wb") as out:
        proc = subprocess.Popen(
            ["bash", "-c", f"{command} --port {port}"], cwd=src, env=env, stdout=out, stderr=out
        )
    try:
        wait_ready(f"http://127.0.0.1:{port}", proc, 600, lambda: log.read_text()[-3000:])
        names = {m["name"] for m in httpx.get(f"http://127.0.0.1:{port}/models").json()["models"]}
        assert {"lscnn2", "lscnn2_fmap", "hks"} <= names
    finally:
        proc.terminate()
        proc.wait(timeout=30)
    probe = subprocess.run(
        [str(src / ".venv" / "bin" / "python"), "-c", "import lscnn; print(lscnn.__file__)"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=True,
    )
    assert Path(probe.stdout.strip()).is_relative_to(src / ".venv"), probe.stdout


def test_readme_http_example_runs(tmp_path):
    """The HTTP quickstart, as written, with curl against a live server."""
    from live_server import LiveServer

    _meshes(tmp_path, "scan.off", "template.off")
    with LiveServer(tmp_path / "srv", shipped_models=True) as server:
        code = _block("http-example").replace("http://127.0.0.1:8000", server.url)
        run = _bash(code, tmp_path, timeout=300)
    assert run.returncode == 0, run.stderr
    assert '"method":"fmap"' in run.stdout and '"model":"lscnn2_fmap"' in run.stdout
    assert np.load(tmp_path / "desc.npy").shape == (642, 64)
    assert (tmp_path / "similarity.ply").read_bytes().startswith(b"ply")


def test_readme_cli_example_runs(tmp_path):
    """The command-line section, as written, on shapes with the names it uses."""
    _meshes(tmp_path, "scan.off", "template.off", "scans/a.off", "scans/b.off")
    run = _bash(_block("cli-example"), tmp_path, timeout=600)
    assert run.returncode == 0, run.stderr
    assert np.load(tmp_path / "desc.npy").shape == (642, 64)
    assert len((tmp_path / "map.txt").read_text().split()) == 642
    assert np.load(tmp_path / "C_21.npy").ndim == 2
    assert (tmp_path / "transfer.ply").is_file()
    assert len(list((tmp_path / "out" / "desc").glob("*.npy"))) == 2
    assert len(list((tmp_path / "out" / "maps").glob("*.txt"))) == 2
    assert len(list((tmp_path / "out" / "vts").glob("*.vts"))) == 1


def test_readme_cluster_example_runs(tmp_path):
    """The cluster section, as written, with HOST this machine and a free port: a real
    ``dask scheduler`` and ``dask worker`` processes, and ``lscnn batch --scheduler``."""
    pytest.importorskip("dask.distributed")
    from benchmarks.live import free_port

    _meshes(tmp_path, "scans/a.off", "scans/b.off")
    code = _block("cluster-example").replace("HOST", "127.0.0.1")
    code = code.replace("8786", str(free_port()))
    run = _bash(f"trap 'kill $(jobs -p) 2>/dev/null' EXIT\n{code}", tmp_path, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    report = json.loads((tmp_path / "out" / "desc" / "report.json").read_text())
    assert report["summary"]["done"] == 2 and report["engine"].startswith("dask tcp://")
    assert np.load(tmp_path / "out" / "desc" / "a.npy").shape == (642, 64)
