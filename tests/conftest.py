"""Shared fixtures: analytic and synthetic test shapes, and the benchmark data."""

from __future__ import annotations

import builtins
import io
import os
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import trimesh
from scipy.spatial import cKDTree

from lscnn.shape import Shape

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"

# tests start many apps and servers: spectra in their own threads unless a test asks
# for worker processes (tests/service/test_workers.py)
os.environ.setdefault("LSCNN_SPECTRUM_PROCESSES", "0")


ROOT = Path(__file__).resolve().parents[1]


def build_context(dest: Path) -> Path:
    """Copy what the Dockerfile copies (``pyproject.toml``, ``README.md``, ``lscnn/``) to
    ``dest``: a source tree to build or install from without leaving ``build/`` in the
    checkout."""
    shutil.copytree(ROOT / "lscnn", dest / "lscnn", ignore=shutil.ignore_patterns("__pycache__"))
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(ROOT / name, dest / name)
    return dest


def clean_env() -> dict[str, str]:
    """This process's environment without the virtual environment's and lscnn's variables,
    as a fresh shell on a user's machine has it."""
    return {
        k: v
        for k, v in os.environ.items()
        if k not in ("VIRTUAL_ENV", "PYTHONPATH") and not k.startswith("LSCNN_")
    }


def icosphere(subdivisions: int = 3) -> Shape:
    m = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)
    return Shape(np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64))


def bumpy(subdivisions: int = 3, seed: int = 0) -> Shape:
    """A closed surface with no symmetry (so every eigenvalue is simple)."""
    s = icosphere(subdivisions)
    v = s.vertices * np.array([1.0, 0.8, 0.6])
    rng = np.random.default_rng(seed)
    centres = rng.normal(size=(6, 3))
    centres /= np.linalg.norm(centres, axis=1, keepdims=True)
    r = np.ones(len(v))
    unit = s.vertices
    for c, h in zip(centres, rng.uniform(0.1, 0.3, size=6), strict=True):
        r += h * np.exp(-np.sum((unit - c) ** 2, axis=1) / 0.15)
    return Shape(v * r[:, None], s.faces)


def permuted(shape: Shape, seed: int = 1) -> tuple[Shape, np.ndarray]:
    """A copy with vertex ``j`` = vertex ``perm[j]`` of ``shape``; returns it and ``gt_12``."""
    n = shape.n_vertices
    perm = np.random.default_rng(seed).permutation(n)
    inv = np.argsort(perm)
    assert shape.faces is not None
    return Shape(shape.vertices[perm], inv[shape.faces]), inv


def mirror_symmetric(subdivisions: int = 3, seed: int = 3) -> Shape:
    """A bumpy ellipsoid whose only symmetry is the reflection x -> -x."""
    s = icosphere(subdivisions)
    unit = s.vertices
    rng = np.random.default_rng(seed)
    centres = rng.normal(size=(3, 3))
    centres[:, 0] = np.abs(centres[:, 0]) + 0.3
    centres /= np.linalg.norm(centres, axis=1, keepdims=True)
    centres = np.vstack([centres, centres * [-1.0, 1.0, 1.0], [[0.0, 0.6, 0.8]]])
    heights = np.concatenate([np.tile(rng.uniform(0.15, 0.3, size=3), 2), [0.2]])
    r = np.ones(len(unit))
    for c, h in zip(centres, heights, strict=True):
        r += h * np.exp(-np.sum((unit - c) ** 2, axis=1) / 0.15)
    return Shape(unit * [1.0, 0.8, 0.6] * r[:, None], s.faces)


def reflection_permutation(shape: Shape) -> np.ndarray:
    """``sigma[i]``: the vertex at the mirror image (x -> -x) of vertex i."""
    dist, sigma = cKDTree(shape.vertices).query(shape.vertices * [-1.0, 1.0, 1.0])
    assert dist.max() < 1e-9
    return sigma


def reflected(shape: Shape, *, keep_winding: bool = False) -> Shape:
    """Mirror image in x; the face winding is reversed (normals stay outward) unless asked."""
    assert shape.faces is not None
    faces = shape.faces if keep_winding else shape.faces[:, ::-1].copy()
    return Shape(shape.vertices * [-1.0, 1.0, 1.0], faces)


@pytest.fixture(scope="session")
def sphere3() -> Shape:
    return icosphere(3)


@pytest.fixture(scope="session")
def bumpy3() -> Shape:
    return bumpy(3)


def random_rotation(seed: int = 0) -> np.ndarray:
    q, r = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] *= -1
    return q


def needs_data(*parts: str) -> Path:
    path = DATA.joinpath(*parts)
    if not path.exists():
        pytest.skip(f"benchmark data not found at {path} (../shared/data is absent)")
    return path


@pytest.fixture
def opened(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """Every path given to ``open``/``os.open`` while the test runs (in any thread)."""
    seen: list[str] = []

    def recording(real: Callable[..., Any]) -> Callable[..., Any]:
        def wrapper(file: Any, *args: Any, **kwargs: Any) -> Any:
            if not isinstance(file, int):
                seen.append(str(os.fspath(file)))
            return real(file, *args, **kwargs)

        return wrapper

    monkeypatch.setattr(builtins, "open", recording(builtins.open))
    monkeypatch.setattr(io, "open", recording(io.open))
    monkeypatch.setattr(os, "open", recording(os.open))
    return seen
