"""Issue 24, defect 1: small uploads that used to hold a worker for minutes.

Each file below is answered (4xx or 2xx) well within the request time limit, and
the next ordinary request is served at once: the cheap checks refuse what describes
no surface, and a spectrum that still runs past its deadline is killed with its
worker process. One real server: 1 compute slot, no queue, 1 spectrum process.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import numpy as np
import pytest
import trimesh
from conftest import bumpy, icosphere
from live_server import LiveServer

from benchmarks.abuse import grid, ply, soup

TIMEOUT_S = 4.0


def _split_corners(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Every face gets its own three vertices (a triangle soup of a real mesh)."""
    return vertices[faces.ravel()], np.arange(faces.size).reshape(-1, 3)


def _cases() -> dict[str, bytes]:
    grid_v, grid_f = grid()
    copies = np.vstack([grid_f, np.repeat(grid_f[:1], 1_000_000, axis=0)])
    tri = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    rng = np.random.default_rng(1)
    on_three = rng.permuted(np.tile([0, 1, 2], (1_000_000, 1)), axis=1)
    b = bumpy(4)
    assert b.faces is not None
    return {
        "5000 disjoint triangles": ply(*soup(5000)),
        "mesh with every face corner split": ply(*_split_corners(b.vertices, b.faces)),
        "400-vertex grid + 1e6 copies of a face": ply(grid_v, copies),
        "1e6 faces on 3 vertices": ply(tri, on_three),
    }


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    live = LiveServer(
        tmp_path_factory.mktemp("bounded"),
        LSCNN_WORKERS="1",
        LSCNN_QUEUE_SIZE="0",
        LSCNN_REQUEST_TIMEOUT_S=str(TIMEOUT_S),
        LSCNN_SPECTRUM_PROCESSES="1",
    ).start()
    yield live
    log = live.log()
    live.kill()
    assert "Traceback" not in log, log


def _ordinary(server: LiveServer) -> tuple[int, float]:
    s = icosphere(3)
    data = trimesh.Trimesh(s.vertices, s.faces, process=False).export(file_type="ply")
    t0 = time.perf_counter()
    r = httpx.post(
        f"{server.url}/descriptors",
        files={"file": ("ok.ply", data)},
        data={"model": "hks"},
        timeout=30,
    )
    return r.status_code, time.perf_counter() - t0


@pytest.mark.parametrize("name", list(_cases()))
def test_hostile_mesh_is_answered_in_time_and_frees_the_worker(
    server: LiveServer, name: str
) -> None:
    data = _cases()[name]
    t0 = time.perf_counter()
    r = httpx.post(
        f"{server.url}/descriptors",
        files={"file": ("hostile.ply", data)},
        data={"model": "hks"},
        timeout=60,
    )
    elapsed = time.perf_counter() - t0
    assert r.status_code < 500 or r.json()["error"] == "timeout", r.text
    if r.status_code >= 400:
        assert set(r.json()) == {"error", "detail"}, r.text
    assert elapsed < TIMEOUT_S + 1.5, (name, elapsed, r.text[:200])
    status, seconds = _ordinary(server)
    assert status == 200 and seconds < 2.0, (status, seconds)


def test_a_spectrum_past_the_time_limit_is_stopped(server: LiveServer, tmp_path: Path) -> None:
    """A shape whose spectrum takes longer than the limit: 503 timeout at the limit, and
    the only compute slot is free again at once (the worker process was killed)."""
    big = bumpy(6, seed=3)  # 40962 vertices: its proxy's K = 300 spectrum takes long here
    assert big.faces is not None
    data = ply(big.vertices, big.faces)
    t0 = time.perf_counter()
    r = httpx.post(
        f"{server.url}/descriptors", files={"file": ("big.ply", data)}, data={"model": "hks"}
    )
    elapsed = time.perf_counter() - t0
    if r.status_code == 200:  # pragma: no cover - a fast machine: nothing to stop
        pytest.skip(f"the spectrum finished within {TIMEOUT_S} s")
    assert r.status_code == 503 and r.json()["error"] == "timeout", r.text
    assert elapsed < TIMEOUT_S + 1.5, elapsed
    status, seconds = _ordinary(server)
    assert status == 200 and seconds < 2.0, (status, seconds)
