"""Spectral precomputation: one-shot function and precompute-once object.

``compute_spectrum`` runs operator, normalisation and eigensolver in float64
and returns a :class:`Spectrum` stored in float32. :class:`SpectralShape`
wraps one shape, computes its spectrum once (through an optional
:class:`SpectrumCache`, in memory LRU plus an optional disk directory, keyed
by a content hash of vertices, faces and settings) and answers descriptor
queries from it.
"""

from __future__ import annotations

import copy
import hashlib
import json
import logging
import os
import threading
from collections.abc import Callable, Mapping
from concurrent.futures import Executor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lscnn.atomic import atomic_savez
from lscnn.cache import DiskBudget, FileCache
from lscnn.descriptors import geometry_vectors, gps, hks, wks
from lscnn.eigen import eigenbasis
from lscnn.errors import DegenerateShapeError
from lscnn.laplacian import NormalizationName, OperatorName, laplacian, normalization_factor
from lscnn.orientation import orientation_features
from lscnn.shape import Shape, validate_shape
from lscnn.wft import wft

__all__ = [
    "DEFAULT_BSPLINE_INTERVAL",
    "SpectralSettings",
    "SpectralShape",
    "Spectrum",
    "SpectrumCache",
    "compute_spectrum",
    "compute_validated",
    "content_hash",
    "hash_shape",
]

log = logging.getLogger(__name__)

#: Eigenvalue interval of the geometry-vector basis for unit-area shapes.
#: λ_300 of a unit-area human body is about 3.4e3 (FAUST, cotangent) and Weyl's
#: law gives 4π·300 ≈ 3.8e3 for any unit-area surface; 4.5e3 keeps every one of
#: the first 300 eigenvalues of such shapes inside the basis.
DEFAULT_BSPLINE_INTERVAL = (0.0, 4500.0)

_SPECTRUM_VERSION = 1


@dataclass(frozen=True)
class SpectralSettings:
    """Everything that determines a shape's spectrum and geometry vectors.

    Attributes
    ----------
    k : int
        Number K of eigenpairs.
    operator : {"auto", "cotangent", "robust", "graph"}
    normalization : {"area", "diameter", "none"}
    n_neighbors : int or None
        Neighbours for point-cloud operators (None: the operator's default).
    bspline_m : int
        Number M of geometry-vector basis functions.
    bspline_interval : (float, float)
        Fixed eigenvalue interval of the geometry-vector basis.
    """

    k: int = 300
    operator: OperatorName = "auto"
    normalization: NormalizationName = "area"
    n_neighbors: int | None = None
    bspline_m: int = 150
    bspline_interval: tuple[float, float] = DEFAULT_BSPLINE_INTERVAL

    def spectrum_dict(self) -> dict[str, object]:
        """The fields that the eigenbasis depends on (the cache key)."""
        d = asdict(self)
        d.pop("bspline_m")
        d.pop("bspline_interval")
        return d

    def to_dict(self) -> dict[str, object]:
        d = asdict(self)
        d["bspline_interval"] = list(self.bspline_interval)
        return d

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> SpectralSettings:
        kw = dict(d)
        if "bspline_interval" in kw:
            interval = kw["bspline_interval"]
            kw["bspline_interval"] = (float(interval[0]), float(interval[1]))
        return cls(**kw)


@dataclass(frozen=True, eq=False)
class Spectrum:
    """Eigenbasis of one shape, stored in float32.

    Attributes
    ----------
    evals : (K,) float32
    evecs : (N, K) float32
        A-orthonormal (in float64 before rounding).
    mass : (N,) float32
        Lumped area elements after normalisation (sum 1 for ``area``).
    scale : float
        Factor ``s`` by which coordinates were implicitly scaled.
    operator : str
        Operator actually used (``auto`` resolved).
    key : str
        Content hash of the inputs and settings.
    """

    evals: NDArray[np.float32]
    evecs: NDArray[np.float32]
    mass: NDArray[np.float32]
    scale: float
    operator: str
    key: str = ""
    meta: dict[str, object] = field(default_factory=dict)

    @property
    def n_vertices(self) -> int:
        return int(self.evecs.shape[0])

    @property
    def k(self) -> int:
        return int(self.evals.shape[0])


def hash_shape(h: Any, shape: Shape) -> None:
    """Feed a shape's vertex and face arrays (dtype, shape and bytes) to a hash object."""
    for arr in (shape.vertices, shape.faces):
        if arr is None:
            h.update(b"none")
            continue
        a = np.ascontiguousarray(arr)
        h.update(f"{a.dtype.str}{a.shape}".encode())
        h.update(a.tobytes())


def content_hash(shape: Shape, settings: SpectralSettings) -> str:
    """SHA-256 of the vertex and face arrays (dtype, shape and bytes) and settings."""
    h = hashlib.sha256()
    h.update(f"lscnn-spectrum-v{_SPECTRUM_VERSION}".encode())
    hash_shape(h, shape)
    h.update(json.dumps(settings.spectrum_dict(), sort_keys=True).encode())
    return h.hexdigest()


def compute_spectrum(
    vertices: ArrayLike,
    faces: ArrayLike | None = None,
    settings: SpectralSettings | None = None,
) -> Spectrum:
    """One-shot: validate, build the operator, normalise, solve.

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int or None
    settings : SpectralSettings, optional

    Returns
    -------
    Spectrum
    """
    st = settings or SpectralSettings()
    shape = validate_shape(vertices, faces, k=st.k)
    return _compute(shape, st, content_hash(shape, st))


def compute_validated(
    shape: Shape,
    st: SpectralSettings,
    key: str,
    *,
    executor: Executor | None = None,
    method: str = "auto",
) -> Spectrum:
    """:func:`compute_spectrum` for a validated shape and its content hash ``key``.

    A plain module-level function, so that it can run in another process
    (``SpectralShape(..., compute=...)`` hands it to a process pool).
    ``executor`` solves the eigensolver's slices (the result does not depend
    on it; see :func:`lscnn.eigen.eigenbasis`). ``method`` picks the
    eigensolver (:func:`lscnn.eigen.eigenbasis`; "arpack" for reference runs).
    """
    return _compute(shape, st, key, executor, method)


def _compute(
    shape: Shape,
    st: SpectralSettings,
    key: str,
    executor: Executor | None = None,
    method: str = "auto",
) -> Spectrum:
    w, mass, used = laplacian(shape, st.operator, n_neighbors=st.n_neighbors)
    c = normalization_factor(shape, mass, st.normalization)
    # stored in float32: orthonormality beyond its precision would be lost anyway
    evals, evecs = eigenbasis(
        w, mass * c, st.k, orthonormal_tol=1e-7, executor=executor, method=method
    )
    mass32 = (mass * c).astype(np.float32)
    evals32 = evals.astype(np.float32)
    tiny = np.finfo(np.float32).tiny
    if not (
        np.all(np.isfinite(mass32))
        and np.all(np.isfinite(evals32))
        and np.all((mass32 >= tiny) | (mass == 0))
        and np.all((evals32 >= tiny) | (evals == 0))
    ):
        raise DegenerateShapeError(
            "expected masses and eigenvalues within float32 range (1.2e-38 to 3.4e38), got "
            f"mass in [{mass[mass > 0].min() * c:.3g}, {mass.max() * c:.3g}] and eigenvalues "
            f"up to {evals.max():.3g} with normalization={st.normalization!r}; use "
            "normalization='area'"
        )
    return Spectrum(
        evals=evals32,
        evecs=evecs.astype(np.float32),
        mass=mass32,
        scale=float(np.sqrt(c)),
        operator=used,
        key=key,
        meta={"settings": st.to_dict()},
    )


class SpectrumCache:
    """LRU cache of spectra in memory, optionally backed by a disk directory.

    A :class:`lscnn.cache.FileCache`: disk entries are ``<key>.npz`` files written
    atomically (temporary file, then rename) and read with ``allow_pickle=False``;
    an entry that fails to load or whose arrays disagree with its key is discarded
    and recomputed; the folder keeps at most ``max_disk_entries`` entries and the
    folders sharing ``budget`` at most its bytes, least recently used removed first.

    Parameters
    ----------
    max_entries : int
        In-memory capacity; least recently used entries are evicted first.
    directory : path, optional
        Disk directory (created if missing).
    max_disk_entries : int, optional
        Files kept in ``directory`` (default: no limit).
    budget : lscnn.cache.DiskBudget, optional
        Byte budget shared with other cache folders.
    """

    def __init__(
        self,
        max_entries: int = 32,
        directory: str | os.PathLike | None = None,
        *,
        max_disk_entries: int | None = None,
        budget: DiskBudget | None = None,
    ):
        self.max_entries = int(max_entries)
        self.directory = Path(directory) if directory is not None else None
        self.prefix = ""
        self._files: FileCache[Spectrum] = FileCache(
            max_entries,
            self.directory,
            save=self._save,
            load=self._load_entry,
            max_disk_entries=max_disk_entries,
            budget=budget,
            what="cache entry",
            logger=log,
        )
        self.hits = 0
        self.misses = 0

    def scoped(self, prefix: str) -> SpectrumCache:
        """A view of this cache whose entries are filed under ``<prefix>-<key>``, so that
        :meth:`delete_scope` removes them together (the service files a shape's spectra
        under its shape id)."""
        if not prefix or "-" in prefix:
            raise ValueError(f"expected a non-empty prefix without '-', got {prefix!r}")
        view = copy.copy(self)
        view.prefix = prefix
        return view

    def delete_scope(self, prefix: str) -> int:
        """Forget every entry filed under ``prefix``; return how many files went."""
        return self._files.delete_prefix(f"{prefix}-")

    def _file_key(self, key: str) -> str:
        return f"{self.prefix}-{key}" if self.prefix else key

    def __len__(self) -> int:
        return len(self._files)

    def __contains__(self, key: str) -> bool:
        return self._file_key(key) in self._files

    def _path(self, key: str) -> Path | None:
        return self._files.path(self._file_key(key))

    def get(self, key: str) -> Spectrum | None:
        spec = self._files.get(self._file_key(key))
        if spec is None:
            self.misses += 1
        else:
            self.hits += 1
        return spec

    def put(self, spec: Spectrum) -> None:
        self._files.put(self._file_key(spec.key), spec)

    @staticmethod
    def _save(path: Path, spec: Spectrum) -> None:
        header = json.dumps(
            {"key": spec.key, "scale": spec.scale, "operator": spec.operator, "meta": spec.meta}
        )
        atomic_savez(
            path,
            evals=spec.evals,
            evecs=spec.evecs,
            mass=spec.mass,
            header=np.frombuffer(header.encode(), dtype=np.uint8),
        )

    @staticmethod
    def _load_entry(path: Path, file_key: str) -> Spectrum:
        key = file_key.rsplit("-", 1)[-1]
        with np.load(path, allow_pickle=False) as z:
            header = json.loads(bytes(z["header"]).decode())
            evals, evecs, mass = z["evals"], z["evecs"], z["mass"]
        ok = (
            header.get("key") == key
            and evals.ndim == 1
            and evecs.shape == (mass.shape[0], evals.shape[0])
            and np.all(np.isfinite(evecs))
        )
        if not ok:
            raise ValueError("inconsistent cache entry")
        return Spectrum(
            evals=evals,
            evecs=evecs,
            mass=mass,
            scale=float(header["scale"]),
            operator=str(header["operator"]),
            key=key,
            meta=dict(header.get("meta", {})),
        )


class SpectralShape:
    """A shape whose spectrum is computed once and queried many times.

    Parameters
    ----------
    shape : Shape
    settings : SpectralSettings, optional
    cache : SpectrumCache, optional
        Shared cache; the spectrum is looked up by :attr:`key` first.
    compute : callable, optional
        ``compute(shape, settings, key) -> Spectrum``, by default
        :func:`compute_validated` in this thread (the service passes one that
        runs it in a worker process).
    """

    def __init__(
        self,
        shape: Shape,
        settings: SpectralSettings | None = None,
        cache: SpectrumCache | None = None,
        compute: Callable[[Shape, SpectralSettings, str], Spectrum] | None = None,
    ):
        self.settings = settings or SpectralSettings()
        self.shape = validate_shape(shape.vertices, shape.faces, k=self.settings.k)
        self.cache = cache
        self.compute = compute or compute_validated
        self.key = content_hash(self.shape, self.settings)
        self._geovec: dict[tuple[int, float, float], NDArray[np.float32]] = {}
        self._orientation: dict[tuple[int, int], NDArray[np.float32]] = {}
        self._spectrum: Spectrum | None = None
        self._spectrum_lock = threading.Lock()

    @property
    def spectrum(self) -> Spectrum:
        """Computed on first use (once per object; concurrent first uses wait for it).

        Not a ``functools.cached_property``: before Python 3.12 that holds one
        lock for every instance of the class, so two shapes' spectra computed
        in two threads would run one after the other.
        """
        spec = self._spectrum
        if spec is not None:
            return spec
        with self._spectrum_lock:
            if self._spectrum is None:
                hit = self.cache.get(self.key) if self.cache is not None else None
                if hit is None:
                    hit = self.compute(self.shape, self.settings, self.key)
                    if self.cache is not None:
                        self.cache.put(hit)
                self._spectrum = hit
            return self._spectrum

    @property
    def evals(self) -> NDArray[np.float32]:
        return self.spectrum.evals

    @property
    def evecs(self) -> NDArray[np.float32]:
        return self.spectrum.evecs

    @property
    def mass(self) -> NDArray[np.float32]:
        return self.spectrum.mass

    def hks(self, times: ArrayLike | None = None, *, q: int = 16) -> NDArray[np.float32]:
        """HKS ``(N, Q)``; see :func:`lscnn.descriptors.hks`."""
        return hks(self.evals, self.evecs, times, q=q).astype(np.float32)

    def wks(self, *, q: int = 16) -> NDArray[np.float32]:
        """WKS ``(N, Q)``; see :func:`lscnn.descriptors.wks`."""
        return wks(self.evals, self.evecs, q=q).astype(np.float32)

    def gps(self, *, q: int = 16) -> NDArray[np.float32]:
        """GPS ``(N, Q)``; see :func:`lscnn.descriptors.gps`."""
        return gps(self.evals, self.evecs, q=q).astype(np.float32)

    @property
    def geometry_vectors(self) -> NDArray[np.float32]:
        """Geometry vectors ``(N, M)`` in the settings' fixed B-spline basis."""
        st = self.settings
        return self.geometry_vectors_for(st.bspline_m, st.bspline_interval)

    def geometry_vectors_for(self, m: int, interval: tuple[float, float]) -> NDArray[np.float32]:
        """Geometry vectors in another basis over the same spectrum (cached)."""
        key = (int(m), float(interval[0]), float(interval[1]))
        if key not in self._geovec:
            self._geovec[key] = geometry_vectors(
                self.evals, self.evecs, m=m, interval=interval
            ).astype(np.float32)
        return self._geovec[key]

    def orientation_features(self, scales: int = 6, smooth: int = 60) -> NDArray[np.float32]:
        """Orientation channels ``(N, S (S - 1) / 2)`` (cached); see
        :func:`lscnn.orientation.orientation_features`. Triangle meshes only."""
        key = (int(scales), int(smooth))
        if key not in self._orientation:
            self._orientation[key] = orientation_features(
                self.shape.vertices,
                self.shape.faces,
                self.evals,
                self.evecs,
                self.mass,
                scales=scales,
                smooth=smooth,
            ).astype(np.float32)
        return self._orientation[key]

    def wft(self, f: ArrayLike, windows: ArrayLike, **kw: object) -> NDArray[np.float64]:
        """WFT of signals on this shape; see :func:`lscnn.wft.wft`."""
        return wft(f, self.evecs, self.mass, windows, **kw)  # type: ignore[arg-type]
