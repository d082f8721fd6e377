"""The README's test command is what CI runs; lint and types are clean."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _readme_test_command() -> str:
    text = (ROOT / "README.md").read_text()
    m = re.search(r"<!-- test-command -->\s*```(?:bash|sh)?\n(.+?)\n```", text, re.S)
    assert m, "README must mark its test command with <!-- test-command -->"
    return m.group(1).strip()


def test_ci_runs_exactly_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text().splitlines()
    assert _readme_test_command() in [line.strip() for line in ci]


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
    text = (ROOT / "README.md").read_text()
    m = re.search(r"<!-- python-example -->\s*```python\n(.+?)\n```", text, re.S)
    assert m, "README must mark its Python example with <!-- python-example -->"
    monkeypatch.chdir(tmp_path)
    scope: dict[str, object] = {}
    exec(compile(m.group(1), "README.md", "exec"), scope)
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
