"""Uploaded shapes, their spectra and descriptors, cached by content hash.

A shape's id is the SHA-256 of its vertex and face arrays, so the same
geometry uploaded twice (in any format) has one id and one eigenbasis. Shapes
live in an in-memory LRU and, when a directory is configured, on disk
(``shapes/<id>.npz``, written atomically, read without pickles, bounded by
count with least-recently-used files removed first). Spectra go to a
:class:`lscnn.spectrum.SpectrumCache` beside them. Concurrent requests for the
same spectrum compute it once.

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
import os
import threading
import time
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from lscnn.atomic import atomic_savez
from lscnn.limits import compute_checked
from lscnn.proxy import Proxy, make_proxy
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, SpectralShape, Spectrum, SpectrumCache, hash_shape

log = logging.getLogger(__name__)


def shape_id(shape: Shape) -> str:
    """Content hash of a shape's arrays (dtype, shape and bytes)."""
    h = hashlib.sha256(b"lscnn-shape-v1")
    hash_shape(h, shape)
    return h.hexdigest()[:32]


def valid_id(key: str) -> bool:
    return len(key) == 32 and all(c in "0123456789abcdef" for c in key)


TEMP_PREFIX = ".tmp-"  # what lscnn.atomic.atomic_savez names its temporary files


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


class ShapeStore:
    """Shapes by id, with their spectral precomputations and descriptors."""

    def __init__(
        self,
        max_entries: int = 64,
        directory: Path | None = None,
        max_disk_entries: int = 2000,
        stale_temp_s: float = 3600.0,
    ):
        self.max_entries = max_entries
        self.max_disk_entries = max_disk_entries
        self.directory = directory
        self._shapes: OrderedDict[str, Shape] = OrderedDict()
        self._spectral: OrderedDict[tuple[str, str], SpectralShape] = OrderedDict()
        self._desc: OrderedDict[tuple[str, str, str], NDArray[np.float32]] = OrderedDict()
        self._proxies: OrderedDict[tuple[str, str, str], tuple[str, Proxy]] = OrderedDict()
        # how a missing spectrum is computed (the service may set a worker-process pool)
        self.compute: Callable[[Shape, SpectralSettings, str], Spectrum] | None = None
        self._lock = threading.Lock()
        self._key_locks: dict[tuple[str, str], threading.Lock] = {}
        spectra = None
        if directory is not None:
            (directory / "shapes").mkdir(parents=True, exist_ok=True)
            spectra = directory / "spectra"
        self.spectra = SpectrumCache(max_entries, spectra)
        if directory is not None:
            for folder in (directory / "shapes", directory / "spectra"):
                clean_stale_temp(folder, stale_temp_s)
        self.hits = 0
        self.misses = 0

    # -- shapes ---------------------------------------------------------
    def _path(self, key: str) -> Path | None:
        return None if self.directory is None else self.directory / "shapes" / f"{key}.npz"

    def put(self, shape: Shape) -> str:
        key = shape_id(shape)
        with self._lock:
            self._shapes[key] = shape
            self._shapes.move_to_end(key)
            while len(self._shapes) > self.max_entries:
                self._shapes.popitem(last=False)
        path = self._path(key)
        if path is not None and not path.exists():
            try:
                self._write(path, shape)
            except OSError as exc:
                log.warning("could not write shape file %s (kept in memory): %s", path.name, exc)
            else:
                self._evict_disk()
        return key

    def get(self, key: str) -> Shape | None:
        if not valid_id(key):
            return None
        with self._lock:
            shape = self._shapes.get(key)
            if shape is not None:
                self._shapes.move_to_end(key)
                return shape
        path = self._path(key)
        if path is None or not path.exists():
            return None
        try:
            with np.load(path, allow_pickle=False) as z:
                faces = z["faces"] if z["has_faces"] else None
                shape = Shape(np.array(z["vertices"], dtype=np.float64), faces)
            if shape_id(shape) != key:
                raise ValueError("content does not match its id")
        except Exception as exc:
            log.warning("discarding corrupted shape file %s: %s", path.name, exc)
            path.unlink(missing_ok=True)
            return None
        try:
            os.utime(path)
        except OSError:  # evicted meanwhile; the shape is still good
            pass
        with self._lock:
            self._shapes[key] = shape
        return shape

    def delete(self, key: str) -> bool:
        found = False
        with self._lock:
            found = self._shapes.pop(key, None) is not None
            for sk in [k for k in self._spectral if k[0] == key]:
                del self._spectral[sk]
            for dk in [k for k in self._desc if k[0] == key]:
                del self._desc[dk]
        path = self._path(key)
        if path is not None and path.exists():
            path.unlink(missing_ok=True)
            found = True
        return found

    @staticmethod
    def _write(path: Path, shape: Shape) -> None:
        faces = shape.faces if shape.faces is not None else np.zeros((0, 3), np.int64)
        atomic_savez(
            path, vertices=shape.vertices, faces=faces, has_faces=np.array(shape.faces is not None)
        )

    def _evict_disk(self) -> None:
        if self.directory is None:
            return
        files = []
        for p in (self.directory / "shapes").glob("*.npz"):
            if p.name.startswith(TEMP_PREFIX):
                continue  # another writer's, mid-write
            try:
                files.append((p.stat().st_mtime, p))
            except OSError:
                continue
        files.sort()
        for _, old in files[: max(0, len(files) - self.max_disk_entries)]:
            old.unlink(missing_ok=True)

    # -- derived data ---------------------------------------------------
    def spectral(self, key: str, shape: Shape, settings: SpectralSettings) -> SpectralShape:
        """The precompute-once object of a stored shape (computed at most once)."""
        skey = (key, repr(sorted(settings.spectrum_dict().items())))
        with self._lock:
            hit = self._spectral.get(skey)
            if hit is not None:
                self._spectral.move_to_end(skey)
                self.hits += 1
                return hit
            lock = self._key_locks.setdefault(skey, threading.Lock())
        with lock:
            with self._lock:
                hit = self._spectral.get(skey)
                if hit is not None:
                    self.hits += 1
                    return hit
            sshape = SpectralShape(
                shape, settings, self.spectra, compute=self.compute or compute_checked
            )
            _ = sshape.spectrum
            with self._lock:
                self.misses += 1
                self._spectral[skey] = sshape
                while len(self._spectral) > self.max_entries:
                    self._spectral.popitem(last=False)
                self._key_locks.pop(skey, None)
        return sshape

    def proxy(self, key: str, shape: Shape, n_vertices: int) -> tuple[str, Proxy]:
        """The simplified proxy of a big stored shape and the proxy's own id (memory LRU)."""
        pkey = (key, str(n_vertices), "proxy")
        with self._lock:
            hit = self._proxies.get(pkey)
            if hit is not None:
                self._proxies.move_to_end(pkey)
                return hit
        proxy = make_proxy(shape, n_vertices)
        entry = (shape_id(proxy.shape), proxy)
        with self._lock:
            self._proxies[pkey] = entry
            while len(self._proxies) > self.max_entries:
                self._proxies.popitem(last=False)
        return entry

    def descriptors(self, key: str, model: str) -> NDArray[np.float32] | None:
        with self._lock:
            return self._desc.get((key, model, ""))

    def put_descriptors(self, key: str, model: str, desc: NDArray[np.float32]) -> None:
        with self._lock:
            self._desc[(key, model, "")] = desc
            while len(self._desc) > 4 * self.max_entries:
                self._desc.popitem(last=False)
