"""Disk cache integrity: atomic writes, corrupt entries recomputed, one compute per key,
and a server killed with SIGKILL mid-write restarts on a valid cache."""

from __future__ import annotations

import logging
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import pytest
import trimesh
from conftest import bumpy
from fastapi.testclient import TestClient
from live_server import ROOT, LiveServer

import lscnn.spectrum
from lscnn.atomic import atomic_savez
from lscnn.service.app import create_app
from lscnn.service.settings import Settings
from lscnn.service.store import ShapeStore, clean_stale_temp
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, SpectralShape, SpectrumCache

SMALL = SpectralSettings(k=12)


def _ply(shape: Shape) -> bytes:
    return trimesh.Trimesh(shape.vertices, shape.faces, process=False).export(file_type="ply")


# ---------------------------------------------------------------------------
# corruptions: each takes a good .npz and damages it in place


def _truncate(path: Path) -> None:
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


def _flip_middle_byte(path: Path) -> None:  # caught by the zip member's CRC-32
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0xFF
    path.write_bytes(bytes(data))


def _garbage(path: Path) -> None:
    path.write_bytes(os.urandom(300))


def _empty(path: Path) -> None:
    path.write_bytes(b"")


class _Evil:
    """Unpickling this creates a folder: proof that a pickle ran."""

    def __init__(self, folder: Path):
        self.folder = folder

    def __reduce__(self) -> tuple[Any, ...]:
        return (os.makedirs, (str(self.folder),))


CORRUPTIONS: dict[str, Callable[[Path], None]] = {
    "truncated": _truncate,
    "bit-flip": _flip_middle_byte,
    "garbage": _garbage,
    "empty": _empty,
}


@pytest.mark.parametrize("how", sorted(CORRUPTIONS))
def test_corrupt_spectrum_entry_is_discarded_and_recomputed(
    tmp_path: Path, caplog: pytest.LogCaptureFixture, how: str
) -> None:
    shape = bumpy(1)
    ref = SpectralShape(shape, SMALL, SpectrumCache(4, tmp_path))
    good = ref.spectrum
    (path,) = tmp_path.glob("*.npz")
    CORRUPTIONS[how](path)
    with caplog.at_level(logging.WARNING, logger="lscnn.spectrum"):
        again = SpectralShape(shape, SMALL, SpectrumCache(4, tmp_path))  # fresh memory
        spec = again.spectrum
    assert "discarding corrupted cache entry" in caplog.text
    np.testing.assert_allclose(spec.evals, good.evals, rtol=1e-5)
    np.testing.assert_allclose(np.abs(spec.evecs), np.abs(good.evecs), atol=1e-5)
    assert SpectrumCache(4, tmp_path).get(again.key) is not None  # rewritten, valid


@pytest.mark.parametrize(
    "how",
    ["wrong-key", "nan", "wrong-shape"],
)
def test_spectrum_entry_that_disagrees_with_its_key_is_discarded(
    tmp_path: Path, caplog: pytest.LogCaptureFixture, how: str
) -> None:
    shape = bumpy(1)
    spec = SpectralShape(shape, SMALL, SpectrumCache(4, tmp_path)).spectrum
    (path,) = tmp_path.glob("*.npz")
    with np.load(path, allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    if how == "wrong-key":
        header = bytes(arrays["header"]).replace(spec.key.encode(), b"0" * len(spec.key))
        arrays["header"] = np.frombuffer(header, dtype=np.uint8)
    elif how == "nan":
        arrays["evecs"] = arrays["evecs"].copy()
        arrays["evecs"][3, 2] = np.nan
    else:
        arrays["evecs"] = arrays["evecs"][:-1]
    atomic_savez(path, **arrays)
    with caplog.at_level(logging.WARNING, logger="lscnn.spectrum"):
        assert SpectrumCache(4, tmp_path).get(spec.key) is None
    assert "discarding corrupted cache entry" in caplog.text and not path.exists()


@pytest.mark.parametrize("how", [*sorted(CORRUPTIONS), "other-shape", "pickled-vertices"])
def test_corrupt_shape_file_is_discarded(
    tmp_path: Path, caplog: pytest.LogCaptureFixture, how: str
) -> None:
    store = ShapeStore(4, tmp_path)
    key = store.put(bumpy(1))
    path = tmp_path / "shapes" / f"{key}.npz"
    if how == "other-shape":  # a valid file whose content hashes to another id
        other = bumpy(1, seed=3)
        ShapeStore._write(path, other)
    elif how == "pickled-vertices":  # np.load must refuse to run it
        evil = np.array([_Evil(tmp_path / "pwned")], dtype=object)
        with open(path, "wb") as fh:
            np.savez(fh, vertices=evil, faces=np.zeros((0, 3)), has_faces=np.array(False))
    else:
        CORRUPTIONS[how](path)
    with caplog.at_level(logging.WARNING, logger="lscnn.service.store"):
        assert ShapeStore(4, tmp_path).get(key) is None
    assert "discarding corrupted shape file" in caplog.text
    assert not path.exists() and not (tmp_path / "pwned").exists()
    assert ShapeStore(4, tmp_path).put(bumpy(1)) == key and path.exists()  # a re-upload heals it


def test_corrupt_cache_through_the_service(
    tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    """Every cache file damaged between two server lives: 404 for the lost id, then a
    re-upload recomputes the same descriptors; no 500."""
    st = Settings(model_dir=tmp_path / "m", cache_dir=tmp_path / "cache", max_vertices=5000)
    mesh = _ply(bumpy(3))
    with TestClient(create_app(st)) as c:
        first = c.post("/descriptors", files={"file": ("a.ply", mesh)}, data={"model": "hks"})
        assert first.status_code == 200
    files = sorted((tmp_path / "cache").rglob("*.npz"))
    assert {p.parent.name for p in files} == {"shapes", "spectra"}
    for i, p in enumerate(files):
        list(CORRUPTIONS.values())[i % len(CORRUPTIONS)](p)
    sid = first.json()["shape_id"]
    with caplog.at_level(logging.WARNING), TestClient(create_app(st)) as c:
        r = c.post("/descriptors", data={"shape_id": sid, "model": "hks"})
        assert r.status_code == 404 and r.json()["error"] == "shape_not_found"
        again = c.post("/descriptors", files={"file": ("a.ply", mesh)}, data={"model": "hks"})
        assert again.status_code == 200
    assert "discarding corrupted" in caplog.text
    np.testing.assert_allclose(
        np.array(again.json()["descriptors"]), np.array(first.json()["descriptors"]), rtol=1e-4
    )


def test_atomic_write_leaves_old_file_or_new_one(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "x.npz"
    atomic_savez(path, a=np.arange(10))
    real = np.savez

    def dies_halfway(fh: Any, **arrays: Any) -> None:
        fh.write(b"PK\x03\x04 half a zip")
        raise OSError("disk full")

    monkeypatch.setattr(np, "savez", dies_halfway)
    with pytest.raises(OSError, match="disk full"):
        atomic_savez(path, a=np.arange(99))
    monkeypatch.setattr(np, "savez", real)
    with np.load(path, allow_pickle=False) as z:
        np.testing.assert_array_equal(z["a"], np.arange(10))  # the old file, whole
    assert [p.name for p in tmp_path.iterdir()] == ["x.npz"]  # no temp file left


def test_failed_cache_write_is_not_a_failed_request(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, caplog: pytest.LogCaptureFixture
) -> None:
    store = ShapeStore(4, tmp_path)

    def full(*args: Any, **kwargs: Any) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(ShapeStore, "_write", staticmethod(full))
    with caplog.at_level(logging.WARNING, logger="lscnn.service.store"):
        key = store.put(bumpy(1))
    assert store.get(key) is not None and "could not write shape file" in caplog.text


# ---------------------------------------------------------------------------
# one computation per key


def test_concurrent_identical_uploads_compute_once(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    calls: list[str] = []
    lock = threading.Lock()
    real = lscnn.spectrum._compute

    def counting(shape: Shape, st: SpectralSettings, key: str, *rest: Any) -> Any:
        with lock:
            calls.append(key)
        time.sleep(0.2)  # widen the window in which the others arrive
        return real(shape, st, key, *rest)

    monkeypatch.setattr(lscnn.spectrum, "_compute", counting)
    st = Settings(model_dir=tmp_path / "m", cache_dir=tmp_path / "cache", workers=4, queue_size=8)
    mesh = _ply(bumpy(3))
    app = create_app(st)
    results: list[httpx.Response] = []
    with TestClient(app) as c:

        def post() -> None:
            r = c.post("/descriptors", files={"file": ("a.ply", mesh)}, data={"model": "wks"})
            with lock:
                results.append(r)

        threads = [threading.Thread(target=post) for _ in range(6)]
        for t in threads:
            t.start()
        for t in threads:
            t.join(timeout=60)
        store = app.state.store
        assert [r.status_code for r in results] == [200] * 6
        assert len(calls) == 1
        assert store.misses == 1 and store.hits >= 1
    first = results[0].json()["descriptors"]
    assert all(r.json()["descriptors"] == first for r in results)
    assert len(list((tmp_path / "cache" / "shapes").glob("*.npz"))) == 1


# ---------------------------------------------------------------------------
# SIGKILL

_WRITER = """
import sys, time
from pathlib import Path
import numpy as np
import lscnn.atomic as atomic

folder, marker = Path(sys.argv[1]), Path(sys.argv[2])
real = np.savez

def slow_savez(fh, **arrays):
    fh.write(b"PK\\x03\\x04" + b"\\0" * 100000)  # the first part of a zip
    fh.flush()
    marker.write_text("writing")
    time.sleep(60)  # killed here

np.savez = slow_savez
atomic.atomic_savez(folder / ("a" * 32 + ".npz"), x=np.zeros(10))
"""


def _killed_mid_write(folder: Path, tmp_path: Path) -> None:
    """Run atomic_savez in a child process and SIGKILL it in the middle of the write."""
    marker = tmp_path / f"marker-{folder.name}"
    proc = subprocess.Popen([sys.executable, "-c", _WRITER, str(folder), str(marker)], cwd=ROOT)
    try:
        deadline = time.monotonic() + 30
        while not marker.exists():
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.05)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)


def _check_cache(cache: Path) -> tuple[int, int]:
    """Every final file loads without pickles; return (final files, temp files)."""
    final = temp = 0
    for p in cache.rglob("*"):
        if not p.is_file():
            continue
        if p.name.startswith(".tmp-"):
            temp += 1
            continue
        assert p.suffix == ".npz", p
        with np.load(p, allow_pickle=False) as z:
            for name in z.files:
                assert z[name].size >= 0
        final += 1
    return final, temp


def test_sigkill_mid_write_restarts_with_a_valid_cache(tmp_path: Path) -> None:
    cache = tmp_path / "cache"
    shapes = [bumpy(3, seed=s) for s in range(3)]
    env = {"LSCNN_CACHE_DIR": str(cache), "LSCNN_WORKERS": "3", "LSCNN_QUEUE_SIZE": "8"}

    # life 1: requests in flight when the server is killed
    server = LiveServer(tmp_path / "life1", **env).start()
    errors: list[BaseException] = []

    def post(s: Shape) -> None:
        try:
            httpx.post(
                f"{server.url}/descriptors",
                files={"file": ("a.ply", _ply(s))},
                data={"model": "hks"},
                timeout=30,
            )
        except httpx.HTTPError as exc:  # the server dies under it
            errors.append(exc)

    threads = [threading.Thread(target=post, args=(s,)) for s in shapes]
    for t in threads:
        t.start()
    deadline = time.monotonic() + 20
    while not list((cache / "shapes").glob("*.npz")) and time.monotonic() < deadline:
        time.sleep(0.01)  # kill once the writes have begun
    server.kill()
    for t in threads:
        t.join(timeout=30)

    # and, deterministically, a writer killed inside np.savez in each folder
    _killed_mid_write(cache / "shapes", tmp_path)
    _killed_mid_write(cache / "spectra", tmp_path)
    final, temp = _check_cache(cache)
    assert temp >= 2

    # life 2: starts on the damaged folder, ignores the temp files, answers everything
    with LiveServer(tmp_path / "life2", **env) as server:
        for s in shapes:
            r = httpx.post(
                f"{server.url}/descriptors",
                files={"file": ("a.ply", _ply(s))},
                data={"model": "hks"},
                timeout=60,
            )
            assert r.status_code == 200, r.text
            assert r.json()["n_vertices"] == s.n_vertices
        r = httpx.get(f"{server.url}/shapes/{'a' * 32}")
        assert r.status_code == 404  # the half-written file is not a shape
    final, temp_after = _check_cache(cache)
    assert final >= 6 and temp_after == temp  # young temp files are left alone...

    # ...and a later start removes them once they are stale
    for p in cache.rglob(".tmp-*"):
        os.utime(p, (time.time() - 7200, time.time() - 7200))
    assert (
        clean_stale_temp(cache / "shapes", 3600) + clean_stale_temp(cache / "spectra", 3600) == temp
    )
    ShapeStore(4, cache)
    assert _check_cache(cache)[1] == 0


# ---------------------------------------------------------------------------
# issue 24, defect 4: one cache, bounded by entries and bytes; DELETE removes derived data


def _shapes(n: int) -> list[Shape]:
    return [bumpy(1, seed=i) for i in range(n)]


def test_shapes_and_spectra_are_bounded_by_entries_and_bytes(tmp_path: Path) -> None:
    """30 distinct shapes with their spectra: with 5 disk entries, 5 shape files and 5
    spectrum files stay (there were 30 spectra); with a byte budget, both folders
    together stay within it, least recently used removed first."""
    store = ShapeStore(4, tmp_path / "a", max_disk_entries=5)
    for s in _shapes(30):
        key = store.put(s)
        _ = store.spectral(key, s, SMALL).spectrum
    assert len(list((tmp_path / "a" / "shapes").glob("*.npz"))) == 5
    assert len(list((tmp_path / "a" / "spectra").glob("*.npz"))) == 5

    one = ShapeStore(4, tmp_path / "probe")
    s0 = _shapes(1)[0]
    _ = one.spectral(one.put(s0), s0, SMALL).spectrum
    per_shape = one.disk_bytes()  # a shape file and its spectrum
    budget = int(3.5 * per_shape)
    store = ShapeStore(4, tmp_path / "b", max_bytes=budget)
    keys = []
    for s in _shapes(12):
        keys.append(store.put(s))
        _ = store.spectral(keys[-1], s, SMALL).spectrum
        assert store.disk_bytes() <= budget
    kept = {p.name for p in (tmp_path / "b" / "shapes").glob("*.npz")}
    assert f"{keys[-1]}.npz" in kept and f"{keys[0]}.npz" not in kept  # LRU
    # a smaller budget on the next start applies at once
    again = ShapeStore(4, tmp_path / "b", max_bytes=per_shape)
    assert again.disk_bytes() <= per_shape


def test_delete_removes_everything_derived_from_the_shape(tmp_path: Path) -> None:
    """DELETE /shapes/{id}: the shape file, its spectrum file and its descriptors go;
    another shape's stay. A malformed id deletes nothing, even a file of that name."""
    st = Settings(model_dir=tmp_path / "m", cache_dir=tmp_path / "cache")
    a, b = bumpy(3, seed=1), bumpy(3, seed=2)  # 642 vertices: K = 300 fits
    with TestClient(create_app(st)) as client:
        ids = []
        for s in (a, b):
            r = client.post(
                "/descriptors", files={"file": ("s.ply", _ply(s))}, data={"model": "hks"}
            )
            assert r.status_code == 200, r.text
            ids.append(r.json()["shape_id"])
        spectra = tmp_path / "cache" / "spectra"
        assert {p.name.split("-")[0] for p in spectra.glob("*.npz")} == set(ids)
        assert client.delete(f"/shapes/{ids[0]}").status_code == 204
        assert {p.name.split("-")[0] for p in spectra.glob("*.npz")} == {ids[1]}
        assert not (tmp_path / "cache" / "shapes" / f"{ids[0]}.npz").exists()
        assert client.get(f"/shapes/{ids[0]}").status_code == 404
        assert client.delete(f"/shapes/{ids[0]}").status_code == 404
        # computed again from scratch when the shape comes back
        again = client.post(
            "/descriptors", files={"file": ("s.ply", _ply(a))}, data={"model": "hks"}
        )
        assert again.status_code == 200 and again.json()["shape_id"] == ids[0]

        decoy = tmp_path / "cache" / "shapes" / "not-an-id.npz"
        decoy.write_bytes(b"keep me")
        r = client.delete("/shapes/not-an-id")
        assert r.status_code == 404 and r.json()["error"] == "shape_not_found", r.text
        assert "32 hex digits" in r.json()["detail"]
        assert decoy.exists()


def test_delete_removes_the_working_copys_spectrum_too(tmp_path: Path) -> None:
    """A shape whose spectrum is computed on a repaired working copy (its own id):
    DELETE of the user's shape removes that spectrum as well."""
    st = Settings(model_dir=tmp_path / "m", cache_dir=tmp_path / "cache")
    s = bumpy(3, seed=1)
    faces = s.faces.copy()
    faces[::3] = faces[::3][:, ::-1]  # a third of the faces wound the wrong way
    with TestClient(create_app(st)) as client:
        r = client.post(
            "/descriptors",
            files={"file": ("s.ply", _ply(Shape(s.vertices, faces)))},
            data={"model": "hks"},
        )
        assert r.status_code == 200, r.text
        assert r.json()["working_copy"] == ["winding_repaired"]
        spectra = tmp_path / "cache" / "spectra"
        (entry,) = spectra.glob("*.npz")
        assert not entry.name.startswith(r.json()["shape_id"])  # filed under the copy's id
        assert client.delete(f"/shapes/{r.json()['shape_id']}").status_code == 204
        assert list(spectra.glob("*.npz")) == []


def test_delete_removes_the_spectrum_of_a_region_cut_from_the_shape(tmp_path: Path) -> None:
    """A region of a target cut out for a part's second match (``ShapeStore.region``) is
    not stored itself; its spectrum is filed under its own id and goes with the user's
    shape, also where the region was cut from the shape's repaired working copy."""
    from lscnn.spectrum import SpectralSettings
    from lscnn.working import region_submesh

    store = ShapeStore(4, tmp_path / "c")
    s = bumpy(3, seed=1)
    faces = s.faces.copy()
    faces[::3] = faces[::3][:, ::-1]
    key = store.put(Shape(s.vertices, faces))
    wkey, wc = store.working(key, Shape(s.vertices, faces))
    assert wkey != key
    piece, _ = region_submesh(wc.shape, wc.shape.vertices[:, 0] > -0.3)
    rid = store.region(wkey, piece)
    assert store.get(rid) is None  # not a stored shape
    store.spectral(rid, piece, SpectralSettings(k=50))
    spectra = tmp_path / "c" / "spectra"
    assert {p.name.split("-")[0] for p in spectra.glob("*.npz")} == {rid}
    assert store.delete(key)
    assert list(spectra.glob("*.npz")) == []
