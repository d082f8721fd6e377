"""Uploaded shapes, their spectra and descriptors, cached by content hash.

A shape's id is the SHA-256 of its vertex and face arrays, so the same
geometry uploaded twice (in any format) has one id and one eigenbasis. Shapes
and spectra are two :class:`lscnn.cache.FileCache` folders (``shapes/<id>.npz``,
``spectra/<id>-<spectrum key>.npz``) under one :class:`lscnn.cache.DiskBudget`:
each folder keeps at most ``max_disk_entries`` files, both together at most
``max_bytes``, least recently used removed first. Spectra are filed under the id
of the shape they belong to, so :meth:`ShapeStore.delete` removes a shape with
everything derived from it: its file, its spectra on disk and in memory, its
descriptors, its proxies and theirs. Concurrent requests for the same spectrum
compute it once.

Crash safety: every file is written to a ``.tmp-*`` file beside it and renamed
over the final name (:func:`lscnn.atomic.atomic_savez`), so a process killed
mid-write leaves at most a temporary file, which is never read (lookups use
``<id>.npz`` only), never counted or evicted as an entry, and deleted by the
next store opened on the folder once it is older than ``stale_temp_s``. A file
that fails to load or whose content does not hash to its id is discarded with a
warning and recomputed. A failed cache write (disk full, read-only folder) is
logged and the shape stays in memory; the request still succeeds.
"""

from __future__ import annotations

import hashlib
import logging
import threading
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from lscnn.atomic import atomic_savez
from lscnn.cache import LRU, TEMP_PREFIX, DiskBudget, FileCache
from lscnn.limits import compute_checked
from lscnn.proxy import Proxy, make_proxy
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, SpectralShape, Spectrum, SpectrumCache, hash_shape
from lscnn.working import WorkingCopy, working_copy

log = logging.getLogger(__name__)


def shape_id(shape: Shape) -> str:
    """Content hash of a shape's arrays (dtype, shape and bytes)."""
    h = hashlib.sha256(b"lscnn-shape-v1")
    hash_shape(h, shape)
    return h.hexdigest()[:32]


def valid_id(key: str) -> bool:
    return len(key) == 32 and all(c in "0123456789abcdef" for c in key)


def clean_stale_temp(folder: Path, older_than_s: float) -> int:
    """Delete temporary files that a killed writer left in ``folder``; return how many.

    Only files older than ``older_than_s`` go: another process sharing the
    folder may be writing a younger one right now.
    """
    removed = 0
    cutoff = time.time() - older_than_s
    for tmp in folder.glob(TEMP_PREFIX + "*"):
        try:
            if tmp.stat().st_mtime < cutoff:
                tmp.unlink()
                removed += 1
        except OSError:  # gone already, or not ours to delete
            continue
    if removed:
        log.warning("removed %d stale temporary cache files in %s", removed, folder)
    return removed


def _load_shape(path: Path, key: str) -> Shape:
    with np.load(path, allow_pickle=False) as z:
        faces = z["faces"] if z["has_faces"] else None
        shape = Shape(np.array(z["vertices"], dtype=np.float64), faces)
    if shape_id(shape) != key:
        raise ValueError("content does not match its id")
    return shape


class ShapeStore:
    """Shapes by id, with their spectral precomputations and descriptors."""

    def __init__(
        self,
        max_entries: int = 64,
        directory: Path | None = None,
        max_disk_entries: int = 2000,
        stale_temp_s: float = 3600.0,
        max_bytes: int | None = None,
    ):
        self.max_entries = max_entries
        self.max_disk_entries = max_disk_entries
        self.directory = directory
        self.budget = DiskBudget(max_bytes)  # shapes/ and spectra/ together
        self._shapes: FileCache[Shape] = FileCache(
            max_entries,
            None if directory is None else directory / "shapes",
            save=lambda path, shape: ShapeStore._write(path, shape),
            load=_load_shape,
            max_disk_entries=max_disk_entries,
            budget=self.budget,
            what="shape file",
            logger=log,
        )
        self._spectral: LRU[tuple[str, str], SpectralShape] = LRU(max_entries)
        self._desc: LRU[tuple[str, str], NDArray[np.float32]] = LRU(4 * max_entries)
        self._proxies: LRU[tuple[str, int], tuple[str, Proxy]] = LRU(max_entries)
        self._working: LRU[str, tuple[str, WorkingCopy]] = LRU(4 * max_entries)
        self._derived: dict[str, set[str]] = {}  # shape id -> ids of shapes made from it
        # how a missing spectrum is computed (the service may set a worker-process pool)
        self.compute: Callable[[Shape, SpectralSettings, str], Spectrum] | None = None
        self._lock = threading.Lock()
        self._key_locks: dict[tuple[str, str], threading.Lock] = {}
        self.spectra = SpectrumCache(
            max_entries,
            None if directory is None else directory / "spectra",
            max_disk_entries=max_disk_entries,
            budget=self.budget,
        )
        if directory is not None:
            for folder in (directory / "shapes", directory / "spectra"):
                clean_stale_temp(folder, stale_temp_s)
            self.budget.enforce()  # a smaller budget than the last run's applies at once
        self.hits = 0
        self.misses = 0

    # -- shapes ---------------------------------------------------------
    def _path(self, key: str) -> Path | None:
        return self._shapes.path(key)

    def put(self, shape: Shape) -> str:
        """Store ``shape`` (memory and disk) and return its id."""
        key = shape_id(shape)
        self._shapes.put(key, shape)
        return key

    def get(self, key: str) -> Shape | None:
        """The stored shape with id ``key``; None for an unknown or malformed id."""
        if not valid_id(key):
            return None
        return self._shapes.get(key)

    def delete(self, key: str) -> bool:
        """Forget the shape and everything derived from it: its file, its spectra (memory
        and disk), descriptors, working copy and proxies, and theirs. False for an unknown or
        malformed id (nothing is touched)."""
        if not valid_id(key):
            return False
        found = self._shapes.delete(key)
        with self._lock:
            ids = {key, *self._derived.pop(key, set())}
            ids.update(p[0] for p in self._proxies.pop_if(lambda k: k[0] == key))
            working = self._working.pop(key)
            if working is not None:
                ids.add(working[0])
            self._spectral.pop_if(lambda k: k[0] in ids)
            self._desc.pop_if(lambda k: k[0] in ids)
        for derived in ids:
            found = self.spectra.delete_scope(derived) > 0 or found
        return found

    @staticmethod
    def _write(path: Path, shape: Shape) -> None:
        faces = shape.faces if shape.faces is not None else np.zeros((0, 3), np.int64)
        atomic_savez(
            path, vertices=shape.vertices, faces=faces, has_faces=np.array(shape.faces is not None)
        )

    def disk_bytes(self) -> int:
        """Bytes the cache folder's entries take now."""
        return self.budget.used_bytes()

    # -- derived data ---------------------------------------------------
    def spectral(self, key: str, shape: Shape, settings: SpectralSettings) -> SpectralShape:
        """The precompute-once object of a stored shape (computed at most once)."""
        skey = (key, repr(sorted(settings.spectrum_dict().items())))
        hit = self._spectral.get(skey)
        with self._lock:
            if hit is not None:
                self.hits += 1
                return hit
            lock = self._key_locks.setdefault(skey, threading.Lock())
        with lock:
            with self._lock:
                hit = self._spectral.get(skey)
                if hit is not None:
                    self.hits += 1
                    return hit
            try:
                scoped = self.spectra.scoped(key) if valid_id(key) else self.spectra
                sshape = SpectralShape(
                    shape, settings, scoped, compute=self.compute or compute_checked
                )
                _ = sshape.spectrum
            finally:
                with self._lock:
                    self._key_locks.pop(skey, None)
            with self._lock:
                self.misses += 1
            self._spectral.put(skey, sshape)
        return sshape

    def working(self, key: str, shape: Shape) -> tuple[str, WorkingCopy]:
        """The working copy of a stored shape (:mod:`lscnn.working`) and its own id (the
        shape's id when unchanged); built once, kept in a memory LRU of
        ``4 * max_entries``."""
        wkey = (key, "working")
        hit = self._working.get(key)
        if hit is not None:
            return hit
        with self._lock:
            lock = self._key_locks.setdefault(wkey, threading.Lock())
        with lock:
            with self._lock:
                hit = self._working.get(key)
                if hit is not None:
                    return hit
            wc = working_copy(shape)
            entry = (key if wc.identity else shape_id(wc.shape), wc)
            with self._lock:
                if entry[0] != key:
                    self._derived.setdefault(key, set()).add(entry[0])
                self._working.put(key, entry)
                self._key_locks.pop(wkey, None)
        return entry

    def proxy(self, key: str, shape: Shape, n_vertices: int) -> tuple[str, Proxy]:
        """The simplified proxy of a big stored shape and the proxy's own id (memory LRU)."""
        pkey = (key, n_vertices)
        hit = self._proxies.get(pkey)
        if hit is not None:
            return hit
        proxy = make_proxy(shape, n_vertices)
        entry = (shape_id(proxy.shape), proxy)
        with self._lock:
            self._derived.setdefault(key, set()).add(entry[0])
        self._proxies.put(pkey, entry)
        return entry

    def region(self, key: str, shape: Shape) -> str:
        """The id of ``shape``, a piece cut out of the stored or derived shape ``key``: the
        piece itself is not stored, and what is derived under its id (spectra, descriptors)
        is forgotten with ``key`` and with the shapes ``key`` was made from."""
        rid = shape_id(shape)
        with self._lock:
            parents = {key} | {p for p, kids in self._derived.items() if key in kids}
            parents |= {p for p, kids in self._derived.items() if kids & parents}
            for parent in parents:
                self._derived.setdefault(parent, set()).add(rid)
        return rid

    def descriptors(self, key: str, model: str) -> NDArray[np.float32] | None:
        return self._desc.get((key, model))

    def put_descriptors(self, key: str, model: str, desc: NDArray[np.float32]) -> None:
        self._desc.put((key, model), desc)
