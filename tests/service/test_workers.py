"""Spectra in worker processes give the same answers as in the request's thread."""

from __future__ import annotations

import numpy as np
import trimesh
from conftest import bumpy
from fastapi.testclient import TestClient

from lscnn.service.app import create_app
from lscnn.service.settings import Settings


def _ply(shape) -> bytes:
    return trimesh.Trimesh(shape.vertices, shape.faces, process=False).export(file_type="ply")


def test_a_lone_spectrum_shares_its_slices_with_another_worker():
    """Alone, a spectrum is computed in one worker process while another solves some of
    its eigensolver slices (two cores); the basis is the single-thread one. Once another
    spectrum is under way, further slices are declined and the first worker solves them."""
    from lscnn.eigen import _solve_slice
    from lscnn.service.workers import SpectrumWorkers
    from lscnn.spectrum import SpectralSettings, compute_validated, content_hash

    shape = bumpy(4)  # above the dense solver's limit: sliced, 3 slices at K = 150
    st = SpectralSettings(k=150)
    key = content_hash(shape, st)
    workers = SpectrumWorkers(2)
    sent: list[tuple[int, object]] = []
    try:
        for worker in list(workers._idle):
            real = worker.conn.send

            def spy(msg, real=real, pid=worker.proc.pid):
                sent.append((pid, msg[0]))
                return real(msg)

            worker.conn.send = spy  # type: ignore[method-assign]
        got = workers.compute(shape, st, key)
        assert _solve_slice in [fn for _, fn in sent]  # a slice went to the other worker
        assert len({pid for pid, _ in sent}) == 2
        sent.clear()
        workers.active = 1  # another spectrum under way: no help
        busy = workers.compute(shape, SpectralSettings(k=149), "other")
        assert _solve_slice not in [fn for _, fn in sent]
        assert busy.evals.shape == (149,)
        workers.active = 0
    finally:
        workers.shutdown()
    want = compute_validated(shape, st, key)
    np.testing.assert_allclose(got.evals, want.evals, rtol=1e-6)
    dots = np.abs(np.sum(got.evecs * want.mass[:, None] * want.evecs, axis=0))
    np.testing.assert_allclose(dots, 1.0, atol=1e-4)


def test_a_spectrum_past_its_deadline_is_killed_and_its_worker_replaced():
    """The worker computing a spectrum is killed at the deadline: the caller gets
    ComputeTimeout at once (not when the eigensolver ends), a fresh worker takes the
    old one's place, and the next spectrum is computed normally."""
    import time

    import pytest
    from conftest import icosphere

    from lscnn.service.pool import ComputeTimeout
    from lscnn.service.workers import SpectrumWorkers
    from lscnn.spectrum import SpectralSettings, content_hash

    big = bumpy(5)  # 10242 vertices, K = 300: well over 0.3 s on these cores
    st = SpectralSettings(k=300)
    workers = SpectrumWorkers(1, timeout_s=0.3)
    try:
        before = set(workers.pids())
        t0 = time.perf_counter()
        with pytest.raises(ComputeTimeout, match="stopped"):
            workers.compute(big, st, content_hash(big, st))
        assert time.perf_counter() - t0 < 2.0
        assert not (before & set(workers.pids()))  # killed now
        for _ in range(100):  # replaced in the background within a moment
            if workers.pids():
                break
            time.sleep(0.05)
        after = set(workers.pids())
        assert len(after) == 1 and not (before & after)
        assert workers.killed == 1
        small = icosphere(2)
        workers.timeout_s = 30
        ok = workers.compute(small, SpectralSettings(k=8), content_hash(small, st))
        assert ok.evals.shape == (8,)
    finally:
        workers.shutdown()


def test_a_triangle_soup_is_refused_before_its_spectrum():
    """5000 disjoint triangles: as many components as eigenpairs or more. The worker
    refuses it before building the operator, in well under a second; it used to hold
    its worker for over 12 minutes."""
    import time

    import pytest

    from lscnn.errors import DegenerateShapeError
    from lscnn.service.workers import SpectrumWorkers
    from lscnn.shape import Shape
    from lscnn.spectrum import SpectralSettings, content_hash

    rng = np.random.default_rng(0)
    v = (rng.normal(size=(5000, 1, 3)) * 5 + rng.normal(size=(5000, 3, 3))).reshape(-1, 3)
    soup = Shape(v, np.arange(15000).reshape(-1, 3))
    st = SpectralSettings(k=300)
    workers = SpectrumWorkers(1, timeout_s=60)
    try:
        t0 = time.perf_counter()
        with pytest.raises(DegenerateShapeError, match="5000"):
            workers.compute(soup, st, content_hash(soup, st))
        assert time.perf_counter() - t0 < 2.0
        assert workers.killed == 0
    finally:
        workers.shutdown()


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
    from lscnn.service.workers import SpectrumWorkers
    from lscnn.spectrum import SpectralSettings, content_hash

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
