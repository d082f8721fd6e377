"""Uploaded shapes, their spectra and descriptors, cached by content hash.

A shape's id is the SHA-256 of its vertex and face arrays, so the same
geometry uploaded twice (in any format) has one id and one eigenbasis. Shapes
live in an in-memory LRU and, when a directory is configured, on disk
(``shapes/<id>.npz``, written atomically, read without pickles, bounded by
count with least-recently-used files removed first). Spectra go to a
:class:`lscnn.spectrum.SpectrumCache` beside them. Concurrent requests for the
same spectrum compute it once.
"""

from __future__ import annotations

import hashlib
import logging
import os
import threading
from collections import OrderedDict
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from lscnn.atomic import atomic_savez
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, SpectralShape, SpectrumCache, hash_shape

log = logging.getLogger(__name__)


def shape_id(shape: Shape) -> str:
    """Content hash of a shape's arrays (dtype, shape and bytes)."""
    h = hashlib.sha256(b"lscnn-shape-v1")
    hash_shape(h, shape)
    return h.hexdigest()[:32]


def valid_id(key: str) -> bool:
    return len(key) == 32 and all(c in "0123456789abcdef" for c in key)


class ShapeStore:
    """Shapes by id, with their spectral precomputations and descriptors."""

    def __init__(
        self, max_entries: int = 64, directory: Path | None = None, max_disk_entries: int = 2000
    ):
        self.max_entries = max_entries
        self.max_disk_entries = max_disk_entries
        self.directory = directory
        self._shapes: OrderedDict[str, Shape] = OrderedDict()
        self._spectral: OrderedDict[tuple[str, str], SpectralShape] = OrderedDict()
        self._desc: OrderedDict[tuple[str, str, str], NDArray[np.float32]] = OrderedDict()
        self._lock = threading.Lock()
        self._key_locks: dict[tuple[str, str], threading.Lock] = {}
        spectra = None
        if directory is not None:
            (directory / "shapes").mkdir(parents=True, exist_ok=True)
            spectra = directory / "spectra"
        self.spectra = SpectrumCache(max_entries, spectra)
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
            self._write(path, shape)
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
        os.utime(path)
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
            path.unlink()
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
        files = sorted((self.directory / "shapes").glob("*.npz"), key=lambda p: p.stat().st_mtime)
        for old in files[: max(0, len(files) - self.max_disk_entries)]:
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
            sshape = SpectralShape(shape, settings, self.spectra)
            _ = sshape.spectrum
            with self._lock:
                self.misses += 1
                self._spectral[skey] = sshape
                while len(self._spectral) > self.max_entries:
                    self._spectral.popitem(last=False)
                self._key_locks.pop(skey, None)
        return sshape

    def descriptors(self, key: str, model: str) -> NDArray[np.float32] | None:
        with self._lock:
            return self._desc.get((key, model, ""))

    def put_descriptors(self, key: str, model: str, desc: NDArray[np.float32]) -> None:
        with self._lock:
            self._desc[(key, model, "")] = desc
            while len(self._desc) > 4 * self.max_entries:
                self._desc.popitem(last=False)
