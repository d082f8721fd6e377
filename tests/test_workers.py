"""Spectra in worker processes give the same answers as in the request's thread."""

from __future__ import annotations

import numpy as np
import trimesh
from conftest import bumpy
from fastapi.testclient import TestClient

from service.app import create_app
from service.settings import Settings


def _ply(shape) -> bytes:
    return trimesh.Trimesh(shape.vertices, shape.faces, process=False).export(file_type="ply")


def test_a_lone_spectrum_stays_in_its_thread_and_concurrent_ones_go_to_workers():
    from conftest import icosphere

    from lscnn.spectrum import SpectralSettings, content_hash
    from service.workers import SpectrumWorkers

    st = SpectralSettings(k=8)
    shapes = [icosphere(2), bumpy(2)]
    workers = SpectrumWorkers(1)
    where: list[str] = []
    real = workers.compute_in_worker

    def spy(*args):
        where.append("worker")
        return real(*args)

    workers.compute_in_worker = spy  # type: ignore[method-assign]
    try:
        workers.compute(shapes[0], st, content_hash(shapes[0], st))
        assert where == []  # alone: computed in this thread
        workers.active += 1  # another spectrum under way
        try:
            workers.compute(shapes[1], st, content_hash(shapes[1], st))
        finally:
            workers.active -= 1
        assert where == ["worker"]
    finally:
        workers.shutdown()


def test_a_lone_spectrum_shares_its_slices_with_one_worker():
    """Alone, a spectrum's eigensolver slices are solved by its thread and, one at a
    time, by a worker process (two cores); the basis is the single-thread one. Once
    another spectrum is under way, the pool declines further slices."""
    import pytest

    from lscnn.eigen import ExecutorBusy
    from lscnn.spectrum import SpectralSettings, compute_validated, content_hash
    from service.workers import SpectrumWorkers, _WhileAlone

    shape = bumpy(4)  # above the dense solver's limit: sliced, 3 slices at K = 150
    st = SpectralSettings(k=150)
    key = content_hash(shape, st)
    workers = SpectrumWorkers(2)
    submitted: list[str] = []
    real_submit = workers._pool.submit

    def spy(fn, *args, **kwargs):
        submitted.append(fn.__name__)
        return real_submit(fn, *args, **kwargs)

    workers._pool.submit = spy  # type: ignore[method-assign]
    try:
        got = workers.compute(shape, st, key)
        assert "_solve_slice" in submitted
        workers.active = 2  # another spectrum under way
        with pytest.raises(ExecutorBusy):
            _WhileAlone(workers).submit(len, [])
        workers.active = 0
    finally:
        workers.shutdown()
    want = compute_validated(shape, st, key)
    np.testing.assert_allclose(got.evals, want.evals, rtol=1e-6)
    dots = np.abs(np.sum(got.evecs * want.mass[:, None] * want.evecs, axis=0))
    np.testing.assert_allclose(dots, 1.0, atol=1e-4)


def test_worker_processes_match_threads(tmp_path):
    a, b = _ply(bumpy(3, seed=1)), _ply(bumpy(3, seed=2))
    out = {}
    for processes in (0, 2):
        st = Settings(
            model_dir=tmp_path / "no-models",
            cache_dir=tmp_path / f"cache{processes}",
            spectrum_processes=processes,
        )
        with TestClient(create_app(st)) as client:
            r = client.post(
                "/correspond",
                files={"source": ("a.ply", a), "target": ("b.ply", b)},
                data={"model": "hks", "method": "nn"},
            )
            assert r.status_code == 200, r.text
            d = client.post("/descriptors", files={"file": ("a.ply", a)}, data={"model": "hks"})
            assert d.status_code == 200, d.text
            out[processes] = (np.asarray(r.json()["map"]), np.asarray(d.json()["descriptors"]))
    np.testing.assert_array_equal(out[0][0], out[2][0])
    np.testing.assert_allclose(out[0][1], out[2][1], rtol=1e-6, atol=1e-7)


def test_a_shape_error_raised_in_a_worker_keeps_its_type():
    """float32 overflow of an unnormalised huge shape is found in the worker process."""
    import pytest
    from conftest import icosphere

    from lscnn.errors import DegenerateShapeError
    from lscnn.spectrum import SpectralSettings, content_hash
    from service.workers import SpectrumWorkers

    s = icosphere(1)
    huge = type(s)(s.vertices * 1e20, s.faces)
    st = SpectralSettings(k=8, normalization="none")
    workers = SpectrumWorkers(1)
    try:
        with pytest.raises(DegenerateShapeError, match="float32 range"):
            workers.compute_in_worker(huge, st, content_hash(huge, st))
        ok = workers.compute_in_worker(s, st, content_hash(s, st))
        assert ok.evals.shape == (8,)
    finally:
        workers.shutdown()
