"""One call per task: :func:`describe` and :func:`correspond`.

These are the service's pipeline as a library: the ``/descriptors``,
``/similarity`` and ``/correspond`` routes call the same :class:`Pipeline`
with the service's caches (:class:`lscnn.service.store.ShapeStore`), so a map
computed here is the map the service returns for the same pair.

The pipeline, for each shape:

1. the **working copy** (:func:`lscnn.working.working_copy`: point clouds
   triangulated, the largest component kept, winding repaired, small holes
   filled);
2. on a working shape with more than ``proxy_above`` vertices, a simplified
   **proxy** of ``proxy_vertices`` vertices (:func:`lscnn.proxy.make_proxy`)
   on which the spectrum is computed;
3. the **spectrum** (cached by content hash, :class:`lscnn.spectrum.SpectrumCache`)
   and the model's **descriptors**, carried back to the user's vertices;
4. for :func:`correspond`, the matching stage :func:`lscnn.matching.match`
   (``method="fmap"``: functional map with WKS bands, orientation term and
   ZoomOut; ``"nn"``: nearest neighbours in descriptor space); between meshes,
   a source that map reads as a part of the target is matched again onto the
   region of the target it lands on (:meth:`Pipeline.on_region`); and the map
   carried back to the user's vertex ids on both sides.

Shapes may be given as a path, a :class:`lscnn.Shape`, a ``trimesh.Trimesh``
(or ``trimesh.PointCloud``), a ``(vertices, faces)`` tuple, or a bare
``(N, 3)`` array (a point cloud).
"""

from __future__ import annotations

import hashlib
import logging
import os
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from lscnn import fmap
from lscnn.cache import LRU
from lscnn.errors import ShapeError, TooFewVerticesError
from lscnn.io import load_shape
from lscnn.limits import compute_checked
from lscnn.matching import (
    CONSENSUS_GAP,
    CROP_MAX_VERTICES,
    CROP_REACH,
    CROP_ROUNDS,
    CROP_STEP,
    METHODS,
    MIN_SHARE,
    PART_SLOPE,
    Match,
    choose_model,
    map_energy,
    map_handedness,
    match,
)
from lscnn.proxy import PROXY_VERTICES, Proxy, make_proxy
from lscnn.registry import AUTO, Descriptor, ModelRegistry
from lscnn.shape import Shape, face_areas, validate_shape, vertex_areas
from lscnn.spectrum import SpectralSettings, SpectralShape, Spectrum, SpectrumCache, hash_shape
from lscnn.working import WorkingCopy, as_is, region_submesh, working_copy

__all__ = [
    "PROXY_ABOVE",
    "Basis",
    "Cache",
    "CacheSnapshot",
    "Correspondence",
    "Pipeline",
    "PipelineStore",
    "ShapeLike",
    "as_shape",
    "correspond",
    "default_registry",
    "describe",
    "shape_key",
]

log = logging.getLogger(__name__)

#: Working shapes with more vertices get their spectrum on a proxy (the service's default).
PROXY_ABOVE = 30_000
#: Basis size of the returned functional map (the final ZoomOut size of the fmap stage).
FMAP_K = 100

ShapeLike = Any  # str | os.PathLike | Shape | trimesh.Trimesh | (V, F) tuple | (N, 3) array


def shape_key(shape: Shape) -> str:
    """Content hash of a shape's arrays (the service's shape id)."""
    h = hashlib.sha256(b"lscnn-shape-v1")
    hash_shape(h, shape)
    return h.hexdigest()[:32]


def as_shape(obj: ShapeLike, *, max_vertices: int | None = None, what: str = "shape") -> Shape:
    """A :class:`Shape` from any accepted input.

    Parameters
    ----------
    obj : path, Shape, trimesh.Trimesh, trimesh.PointCloud, (vertices, faces) or (N, 3) array
        A path is read with :func:`lscnn.io.load_shape`; a trimesh object's
        ``vertices`` and ``faces`` are used as they are (no processing); an
        array of shape ``(N, 3)`` is a point cloud.
    max_vertices : int, optional
        Largest accepted vertex count.
    what : str
        How the input is named in error messages.

    Returns
    -------
    Shape

    Raises
    ------
    ValueError
        For an object of another type (a :class:`lscnn.errors.ShapeError` for bad arrays).
    """
    if isinstance(obj, Shape):
        return obj
    if isinstance(obj, str | os.PathLike):
        return load_shape(obj, max_vertices=max_vertices)
    if type(obj).__module__.split(".")[0] == "trimesh":  # trimesh is only touched if given
        vertices = np.asarray(obj.vertices)
        faces = getattr(obj, "faces", None)
        faces = None if faces is None or len(faces) == 0 else np.asarray(faces)
        return validate_shape(vertices, faces, max_vertices=max_vertices)
    if isinstance(obj, tuple) and len(obj) == 2:
        vertices, faces = obj
        return validate_shape(vertices, faces, max_vertices=max_vertices)
    if isinstance(obj, np.ndarray) or isinstance(obj, list):
        arr = np.asarray(obj)
        if arr.ndim != 2 or arr.shape[1] != 3:
            raise ValueError(f"{what}: expected an (N, 3) array of points, got shape {arr.shape}")
        return validate_shape(arr, None, max_vertices=max_vertices)
    raise ValueError(
        f"{what}: expected a path, lscnn.Shape, trimesh.Trimesh, (vertices, faces) tuple or "
        f"(N, 3) array, got {type(obj).__name__}"
    )


class PipelineStore(Protocol):
    """What :class:`Pipeline` caches derived data in (:class:`Cache` here, the service's
    :class:`lscnn.service.store.ShapeStore` there). Keys are shape ids (:func:`shape_key`)."""

    def put(self, shape: Shape) -> str: ...

    def working(self, key: str, shape: Shape) -> tuple[str, WorkingCopy]: ...

    def proxy(self, key: str, shape: Shape, n_vertices: int) -> tuple[str, Proxy]: ...

    def region(self, key: str, shape: Shape) -> str: ...

    def spectral(self, key: str, shape: Shape, settings: SpectralSettings) -> SpectralShape: ...

    def descriptors(self, key: str, model: str) -> NDArray[np.float32] | None: ...

    def put_descriptors(self, key: str, model: str, desc: NDArray[np.float32]) -> None: ...


@dataclass(frozen=True)
class CacheSnapshot:
    """What a :class:`Cache` derived, to start another process's cache from
    (:meth:`Cache.seed`): working copies and proxies by shape id, spectra by content hash.

    Attributes
    ----------
    working : dict
        User shape id -> ``(working id, WorkingCopy)``.
    proxies : dict
        ``(working id, proxy vertices)`` -> ``(proxy id, Proxy)``.
    spectra : tuple of Spectrum
    """

    working: dict[str, tuple[str, WorkingCopy]]
    proxies: dict[tuple[str, int], tuple[str, Proxy]]
    spectra: tuple[Spectrum, ...]


class Cache:
    """In-memory LRU caches of working copies, proxies, spectra and descriptors.

    Spectra go through a :class:`lscnn.spectrum.SpectrumCache` (content hash of the
    working shape and the spectral settings), optionally on disk, so that a batch run
    computes one shape's spectrum once for all the pairs it is in, and a rerun reads it.

    Parameters
    ----------
    max_entries : int
        Entries kept in memory per kind (descriptors and working copies: 4x).
    directory : path, optional
        Folder for the spectra (``None``: memory only).
    compute : callable, optional
        ``compute(shape, settings, key) -> Spectrum``; default
        :func:`lscnn.limits.compute_checked` in the calling thread.
    """

    def __init__(
        self,
        max_entries: int = 16,
        directory: str | os.PathLike | None = None,
        compute: Callable[[Shape, SpectralSettings, str], Spectrum] | None = None,
    ):
        self.max_entries = int(max_entries)
        self.spectra = SpectrumCache(max_entries, directory)
        self.compute = compute or compute_checked
        self._working: LRU[str, tuple[str, WorkingCopy]] = LRU(4 * self.max_entries)
        self._proxies: LRU[tuple[str, int], tuple[str, Proxy]] = LRU(self.max_entries)
        self._spectral: LRU[tuple[str, str], SpectralShape] = LRU(self.max_entries)
        self._desc: LRU[tuple[str, str], NDArray[np.float32]] = LRU(4 * self.max_entries)

    def put(self, shape: Shape) -> str:
        return shape_key(shape)

    def snapshot(self) -> CacheSnapshot:
        """The working copies, proxies and spectra held now."""
        spectral = [v for _, v in self._spectral.items()]
        return CacheSnapshot(
            dict(self._working.items()),
            dict(self._proxies.items()),
            tuple(s.spectrum for s in spectral),
        )

    def seed(self, snap: CacheSnapshot) -> None:
        """Take what another cache derived (a spectrum is only used for the shape and
        settings whose content hash it carries)."""
        for key, entry in snap.working.items():
            self._working.put(key, entry)
        for pkey, pentry in snap.proxies.items():
            self._proxies.put(pkey, pentry)
        for spec in snap.spectra:
            self.spectra.put(spec)

    def working(self, key: str, shape: Shape) -> tuple[str, WorkingCopy]:
        hit = self._working.get(key)
        if hit is None:
            wc = working_copy(shape)
            hit = (key if wc.identity else shape_key(wc.shape), wc)
            self._working.put(key, hit)
        return hit

    def proxy(self, key: str, shape: Shape, n_vertices: int) -> tuple[str, Proxy]:
        hit = self._proxies.get((key, n_vertices))
        if hit is None:
            proxy = make_proxy(shape, n_vertices)
            hit = (shape_key(proxy.shape), proxy)
            self._proxies.put((key, n_vertices), hit)
        return hit

    def region(self, key: str, shape: Shape) -> str:
        """The id of ``shape``, a piece cut out of the shape ``key`` (not stored itself)."""
        return shape_key(shape)

    def spectral(self, key: str, shape: Shape, settings: SpectralSettings) -> SpectralShape:
        skey = (key, repr(sorted(settings.spectrum_dict().items())))
        hit = self._spectral.get(skey)
        if hit is None:
            hit = SpectralShape(shape, settings, self.spectra, compute=self.compute)
            _ = hit.spectrum
            self._spectral.put(skey, hit)
        return hit

    def descriptors(self, key: str, model: str) -> NDArray[np.float32] | None:
        return self._desc.get((key, model))

    def put_descriptors(self, key: str, model: str, desc: NDArray[np.float32]) -> None:
        self._desc.put((key, model), desc)


def _check_working(shape: Shape, wc: WorkingCopy, k: int, what: str = "shape") -> None:
    """A working copy too small for ``k`` eigenpairs although the user's shape is not: say
    which step shrank it instead of reporting the working copy's vertex count alone."""
    n_work, n_user = wc.shape.n_vertices, shape.n_vertices
    if n_work < k + 1 <= n_user:
        raise TooFewVerticesError(
            f"expected the {what}'s largest connected piece to have at least K + 1 = {k + 1} "
            f"vertices for K = {k} eigenpairs, got {n_work} of its {n_user} "
            f"(working copy: {', '.join(wc.steps)})"
        )


@lru_cache(maxsize=4)
def _registry(model_dir: str | None) -> ModelRegistry:
    return ModelRegistry.discover(model_dir)


def default_registry(model_dir: str | os.PathLike | None = None) -> ModelRegistry:
    """The registry of ``model_dir`` (default :func:`lscnn.registry.default_model_dir`),
    discovered once per process."""
    return _registry(None if model_dir is None else str(Path(model_dir)))


@dataclass(frozen=True)
class Correspondence:
    """A dense map from a source shape to a target shape and how it was found.

    Attributes
    ----------
    p2p_12 : (N1,) int64
        ``p2p_12[i]`` is the target vertex matched to source vertex ``i`` (user vertex ids
        on both sides).
    C_21 : (k, k) float64
        Functional map from the target to the source, ``C_21 = Φ1⁺ Π_12 Φ2``: it takes the
        coefficients of a function on the target to those of its pull-back on the source,
        in the eigenbases the map was computed on (each shape's working copy, or its proxy
        when it has more than ``proxy_above`` vertices); ``k = min(100, K1, K2)``.
    desc1 : (N1, Q) float32
        Source descriptors, one row per source vertex.
    desc2 : (N2, Q) float32
        Target descriptors, one row per target vertex.
    distance : (N1,) float32
        ``||desc1[i] - desc2[p2p_12[i]]||``.
    model : str
        The model used (``"auto"`` resolved).
    method : str
        ``"fmap"`` or ``"nn"``.
    init : str
        ``"descriptors"`` for ``nn``; the winning fmap initialisation (one of
        :data:`lscnn.matching.CANDIDATES`: ``"model+wks"``, ``"model+wks@20"``, ``"wks"``,
        ``"model"``, ``"wks@20"``, ``"model@20"``) for ``fmap``.
    repaired : float
        Share of the source's area (on the shape its spectrum was computed on) that the
        landmark repair matched again (:attr:`lscnn.matching.Match.repaired`); 0 for
        ``nn`` and where it did not run.
    slope : float
        Spectral slope of the fmap's polished map (:attr:`lscnn.matching.Match.slope`):
        1 between complete shapes; below :data:`lscnn.matching.PART_SLOPE` the
        source was matched as a part of the target; above its inverse, with ``reversed``,
        the target as a part of the source. 1 for ``nn``.
    reversed : bool
        The target was matched as a part of the source: the map was found target ->
        source and inverted (:attr:`lscnn.matching.Match.reversed`; ``init`` and
        ``repaired``, then a share of the target's area, are that match's).
    share : float
        Below 1: the source was matched a second time as a part covering this share of
        the target's area, its WKS bands at the target's scale, and that map was returned
        (:attr:`lscnn.matching.Match.share`); 1 otherwise, and for ``nn``.
    cropped : float
        Below 1: the source was a part of the target, and the map returned was matched
        onto the region of the target that the map before it landed on, this share of the
        target's area (:meth:`Pipeline.on_region`; ``init`` and ``repaired`` are that
        match's); 1 otherwise, and for ``nn``.
    seconds : dict
        Seconds per stage: ``working_copy``, ``proxy``, ``spectrum``, ``descriptor``,
        ``match`` (only the stages that ran; cache hits take ~0).
    source_steps, target_steps : tuple of str
        Working-copy steps of each shape (:mod:`lscnn.working`).
    source_computed_on, target_computed_on : int
        Vertices the spectrum of each was computed on.
    """

    p2p_12: NDArray[np.int64]
    C_21: NDArray[np.float64]
    desc1: NDArray[np.float32]
    desc2: NDArray[np.float32]
    distance: NDArray[np.float32]
    model: str
    method: str
    init: str
    repaired: float = 0.0
    slope: float = 1.0
    reversed: bool = False
    share: float = 1.0
    cropped: float = 1.0
    seconds: dict[str, float] = field(default_factory=dict)
    source_steps: tuple[str, ...] = ()
    target_steps: tuple[str, ...] = ()
    source_computed_on: int = 0
    target_computed_on: int = 0


class Pipeline:
    """The describe / correspond pipeline over a store of derived data.

    Parameters
    ----------
    registry : ModelRegistry, optional
        Default :func:`default_registry`.
    store : PipelineStore, optional
        Default a fresh :class:`Cache`.
    proxy_above, proxy_vertices : int
        Working shapes with more than ``proxy_above`` vertices get their spectrum on a
        proxy of ``proxy_vertices`` vertices.
    on_stage : callable, optional
        ``on_stage(name, seconds)`` after each stage (the service records metrics).
    match_threads : int
        Threads the fmap candidates are fitted in (:func:`lscnn.matching.match`): 2 for
        the latency of one request, 1 where every core already runs a job (batch workers).
    """

    def __init__(
        self,
        registry: ModelRegistry | None = None,
        store: PipelineStore | None = None,
        *,
        proxy_above: int = PROXY_ABOVE,
        proxy_vertices: int = PROXY_VERTICES,
        on_stage: Callable[[str, float], None] | None = None,
        match_threads: int = 2,
    ):
        if proxy_vertices >= proxy_above:
            raise ValueError(
                f"expected proxy_vertices below proxy_above ({proxy_above}), got {proxy_vertices}"
            )
        self.registry = registry if registry is not None else default_registry()
        self.store: PipelineStore = store if store is not None else Cache()
        self.proxy_above, self.proxy_vertices = int(proxy_above), int(proxy_vertices)
        self.on_stage = on_stage
        if match_threads < 1:
            raise ValueError(f"expected match_threads >= 1, got {match_threads}")
        self.match_threads = int(match_threads)
        self._local = threading.local()

    # -- timing -------------------------------------------------------------
    def _stage(self, name: str, t0: float) -> float:
        t1 = time.perf_counter()
        seconds: dict[str, float] | None = getattr(self._local, "seconds", None)
        if seconds is not None:
            seconds[name] = seconds.get(name, 0.0) + (t1 - t0)
        if self.on_stage is not None:
            self.on_stage(name, t1 - t0)
        return t1

    def _timed(self, seconds: dict[str, float], fn: Callable[..., Any], *args: Any) -> Any:
        """``fn(*args)`` with this thread's stage seconds added to ``seconds``."""
        self._local.seconds = seconds
        try:
            return fn(*args)
        finally:
            self._local.seconds = None

    # -- stages -------------------------------------------------------------
    def key(self, shape: Shape) -> str:
        """The id the store files ``shape`` under."""
        return self.store.put(shape)

    def work(self, key: str, shape: Shape) -> tuple[str, WorkingCopy]:
        """The working copy of a shape and its id."""
        t0 = time.perf_counter()
        entry = self.store.working(key, shape)
        self._stage("working_copy", t0)
        return entry

    def on(self, key: str, shape: Shape) -> tuple[str, Shape, Proxy | None]:
        """What a working shape's spectrum is computed on: itself, or its proxy (with the
        proxy's own id) when it has more than ``proxy_above`` vertices."""
        if shape.n_vertices <= self.proxy_above:
            return key, shape, None
        t0 = time.perf_counter()
        pkey, proxy = self.store.proxy(key, shape, self.proxy_vertices)
        self._stage("proxy", t0)
        return pkey, proxy.shape, proxy

    def computed_on(self, key: str, shape: Shape) -> int:
        """Vertices a user shape's spectrum is computed on."""
        wkey, wc = self.work(key, shape)
        return self.on(wkey, wc.shape)[1].n_vertices

    def model(self, name: str | None, task: str, *shapes: tuple[str, Shape]) -> Descriptor:
        """The named model, or the one ``"auto"`` stands for on these (user) shapes;
        ``None`` is the registry's default."""
        if name is not None and name != AUTO:
            return self.registry.get(name)
        if name is None and self.registry.default != AUTO:
            return self.registry.get(None)
        meshes = all(not self.work(k, s)[1].shape.is_point_cloud for k, s in shapes)
        support = self.registry.point_cloud_support()
        return self.registry.get(choose_model(support, task, meshes=meshes))

    def describe(self, key: str, shape: Shape, model: Descriptor) -> NDArray[np.float32]:
        """Descriptors ``(N, Q)`` of a user shape, one row per vertex of ``shape``."""
        cached = self.store.descriptors(key, model.name)
        if cached is not None:
            return cached
        wkey, wc = self.work(key, shape)
        _check_working(shape, wc, model.settings.k)
        desc = wc.values_to_user(self.describe_working(wkey, wc.shape, model))
        self.store.put_descriptors(key, model.name, desc)
        return desc

    def describe_working(self, key: str, shape: Shape, model: Descriptor) -> NDArray[np.float32]:
        """Descriptors ``(Nw, Q)`` of a working shape (computed on its proxy when big)."""
        cached = self.store.descriptors(key, model.name)
        if cached is not None:
            return cached
        pkey, pshape, proxy = self.on(key, shape)
        if proxy is not None:  # the proxy's own descriptors are cached under its id
            desc = proxy.transfer(self.describe_working(pkey, pshape, model)).astype(np.float32)
        else:
            t0 = time.perf_counter()
            sshape = self.store.spectral(key, shape, model.settings)
            _ = sshape.spectrum
            t0 = self._stage("spectrum", t0)
            desc = model.describe(sshape)
            self._stage("descriptor", t0)
        self.store.put_descriptors(key, model.name, desc)
        return desc

    def correspond(
        self,
        source: tuple[str, Shape],
        target: tuple[str, Shape],
        model: str | None = AUTO,
        method: str = "fmap",
    ) -> Correspondence:
        """Dense map from ``source`` to ``target``, each ``(id, user shape)``.

        A point cloud's working copy is its ball-pivoting triangulation, whose gaps and
        joins change the spectrum. For ``fmap`` where either shape is such a cloud, the
        pair is matched a second time with the clouds as bare points (their own
        point-cloud Laplacian, the model ``model`` stands for on clouds) where that model
        serves clouds, and the map of lower :func:`lscnn.matching.map_energy` in the
        bare points' eigenbases is returned, except that a map whose
        :func:`lscnn.matching.map_handedness` is +1 goes before one whose handedness is
        lower (a mirror image, left for right, has the energy of the right map, and the bare
        points have no orientation term);
        ``source_steps`` and ``target_steps`` say which (no ``"triangulated"``: the bare
        points). ``seconds`` adds up both runs.

        Raises
        ------
        ValueError
            For a method other than ``"nn"`` or ``"fmap"``.
        """
        maps = self.maps(source, target, model, method)
        if len(maps) == 1:
            return maps[0][0]
        (found, _), (other, basis) = maps
        s1, s2 = basis.s1, basis.s2
        t0 = time.perf_counter()
        mine, theirs = basis.energy(found.p2p_12), basis.energy(other.p2p_12)
        hands = [map_handedness(c.p2p_12, s1.vertices, s2.vertices) for c in (found, other)]
        self._local.seconds = seconds = dict(found.seconds)
        try:
            self._stage("match", t0)
        finally:
            self._local.seconds = None
        for name, sec in other.seconds.items():
            seconds[name] = seconds.get(name, 0.0) + sec
        # a proper map before an improper one (a mirror image, left for right), then energy
        bare = hands[1] > hands[0] or (hands[1] == hands[0] and theirs < mine)
        log.info(
            "cloud matched triangulated (energy %.4f, handedness %+.0f) and as points "
            "(%.4f, %+.0f)", mine, hands[0], theirs, hands[1],
        )  # fmt: skip
        return replace(other if bare else found, seconds=seconds)

    def maps(
        self,
        source: tuple[str, Shape],
        target: tuple[str, Shape],
        model: str | None = AUTO,
        method: str = "fmap",
    ) -> list[tuple[Correspondence, Basis]]:
        """Every map :meth:`correspond` weighs for a pair, each with the eigenbases it was
        computed in: one, or for ``fmap`` where either shape is a triangulated point
        cloud, the map through the triangulations and then the bare points' map (where
        the model ``model`` stands for on clouds serves them and the bare points are a
        shape the pipeline takes).

        Raises
        ------
        ValueError
            For a method other than ``"nn"`` or ``"fmap"``.
        """
        if method not in METHODS:
            raise ValueError(f"expected method in {METHODS}, got {method!r}")
        (k1, s1), (k2, s2) = source, target
        sec1: dict[str, float] = {}
        sec2: dict[str, float] = {}
        with ThreadPoolExecutor(2, thread_name_prefix="lscnn-pair") as pair:
            w1 = pair.submit(self._timed, sec1, self.work, k1, s1)
            w2 = pair.submit(self._timed, sec2, self.work, k2, s2)
            (wk1, wc1), (wk2, wc2) = w1.result(), w2.result()
        m = self.model(model, method, (k1, s1), (k2, s2))
        first = self._matched(s1, wk1, wc1, s2, wk2, wc2, m, method, sec1, sec2)
        if method != "fmap" or "triangulated" not in {*wc1.steps, *wc2.steps}:
            return [first]
        points = self._points_model(model)
        if points is None:
            return [first]
        (bk1, bc1), (bk2, bc2) = _as_points(k1, s1, wk1, wc1), _as_points(k2, s2, wk2, wc2)
        try:
            second = self._matched(s1, bk1, bc1, s2, bk2, bc2, points, method, {}, {})
        except ShapeError as exc:  # the points alone are no shape the pipeline takes
            log.info("cloud not matched as bare points: %s", exc)
            return [first]
        return [first, second]

    def _points_model(self, model: str | None) -> Descriptor | None:
        """The model a fmap between bare point clouds runs with for ``model`` (None where
        that model does not serve point clouds)."""
        if model is None and self.registry.default != AUTO:
            model = self.registry.default
        if model is None or model == AUTO:
            support = self.registry.point_cloud_support()
            return self.registry.get(choose_model(support, "fmap", meshes=False))
        return self.registry.get(model) if self.registry.point_cloud_support()[model] else None

    def _matched(
        self,
        s1: Shape,
        wk1: str,
        wc1: WorkingCopy,
        s2: Shape,
        wk2: str,
        wc2: WorkingCopy,
        m: Descriptor,
        method: str,
        sec1: dict[str, float],
        sec2: dict[str, float],
    ) -> tuple[Correspondence, Basis]:
        """The correspondence between two user shapes through the given working copies
        (ids ``wk1``, ``wk2``), and the eigenbases it was computed in."""
        seconds: dict[str, float] = {}
        _check_working(s1, wc1, m.settings.k, "source")
        _check_working(s2, wc2, m.settings.k, "target")
        if wk1 == wk2:
            e1 = e2 = self._timed(sec1, self.describe_working, wk1, wc1.shape, m)
        else:  # both at once: with worker processes the two eigenbases run in parallel
            with ThreadPoolExecutor(2, thread_name_prefix="lscnn-pair") as pair:
                f1 = pair.submit(self._timed, sec1, self.describe_working, wk1, wc1.shape, m)
                f2 = pair.submit(self._timed, sec2, self.describe_working, wk2, wc2.shape, m)
                e1, e2 = f1.result(), f2.result()
        for name in set(sec1) | set(sec2):  # the two ran side by side: the longer counts
            seconds[name] = max(sec1.get(name, 0.0), sec2.get(name, 0.0))
        self._local.seconds = seconds
        try:
            t0 = time.perf_counter()
            # on a big shape's proxy: its spectrum and descriptors are already cached
            pk1, on1, proxy1 = self.on(wk1, wc1.shape)
            pk2, on2, proxy2 = self.on(wk2, wc2.shape)
            d1, d2 = self.describe_working(pk1, on1, m), self.describe_working(pk2, on2, m)
            sp1 = self.store.spectral(pk1, on1, m.settings).spectrum
            sp2 = self.store.spectral(pk2, on2, m.settings).spectrum
            triangulated = "triangulated" in {*wc1.steps, *wc2.steps}
            meshes = not (triangulated or on1.is_point_cloud or on2.is_point_cloud)
            cropped = 1.0
            if method == "nn":
                found = Match(fmap.nn_correspondence(e1, e2), "descriptors")
                p2p_w = found.p2p_12
                # the map on what the spectra were computed on, for C_21
                p2p_on = p2p_w if proxy1 is None else p2p_w[_nearest(on1, wc1.shape)]
                if proxy2 is not None:
                    p2p_on = _nearest(wc2.shape, on2)[p2p_on]
            else:
                found = match(
                    sp1, d1, sp2, d2, method="fmap",
                    vertices1=on1.vertices, faces1=None if on1.is_point_cloud else on1.faces,
                    vertices2=on2.vertices, faces2=None if on2.is_point_cloud else on2.faces,
                    reverse=not triangulated, share=None if meshes else 1.0,
                    consensus=CONSENSUS_GAP if meshes else None, threads=self.match_threads,
                )  # fmt: skip
                if (
                    meshes
                    and not found.reversed
                    and min(found.slope, found.share) < PART_SLOPE
                    and on2.n_vertices <= CROP_MAX_VERTICES
                ):
                    found, cropped = self.on_region(on1, sp1, d1, pk2, on2, found, m)
                p2p_on = p2p_w = found.p2p_12
                if proxy2 is not None:  # proxy target vertex -> nearest working target vertex
                    p2p_w = cKDTree(wc2.shape.vertices).query(on2.vertices)[1][p2p_w]
                if proxy1 is not None:  # every working source vertex takes its proxy's match
                    p2p_w = p2p_w[proxy1.nearest]
            k = min(FMAP_K, sp1.k, sp2.k)
            c_21 = fmap.fmap_from_p2p(p2p_on, sp2.evecs, sp1.evecs, sp1.mass, k)
            # working ids -> the user's: each source vertex reads its working vertex's match
            p2p_12 = np.asarray(wc2.map_to_user(wc1.values_to_user(p2p_w)), dtype=np.int64)
            d1u, d2u = wc1.values_to_user(e1), wc2.values_to_user(e2)
            dist = np.linalg.norm(d1u.astype(np.float64) - d2u[p2p_12], axis=1)
            self._stage("match", t0)
        finally:
            self._local.seconds = None
        return Correspondence(
            p2p_12=p2p_12,
            C_21=c_21,
            desc1=np.asarray(d1u, dtype=np.float32),
            desc2=np.asarray(d2u, dtype=np.float32),
            distance=dist.astype(np.float32),
            model=m.name,
            method=method,
            init=found.init,
            repaired=found.repaired,
            slope=found.slope,
            reversed=found.reversed,
            share=found.share,
            cropped=cropped,
            seconds=seconds,
            source_steps=tuple(wc1.steps),
            target_steps=tuple(wc2.steps),
            source_computed_on=on1.n_vertices,
            target_computed_on=on2.n_vertices,
        ), Basis(s1, s2, on1, on2, sp1, sp2)

    def on_region(
        self,
        on1: Shape,
        sp1: Spectrum,
        d1: NDArray[np.float32],
        key2: str,
        on2: Shape,
        found: Match,
        m: Descriptor,
    ) -> tuple[Match, float]:
        """The fmap of a part ``on1`` of the mesh ``on2`` matched again onto the region of
        ``on2`` it lands on, up to :data:`lscnn.matching.CROP_ROUNDS` times.

        Each round takes the vertices of ``on2`` near the last map's images
        (:func:`lscnn.fmap.image_region`, :data:`lscnn.matching.CROP_REACH`), their
        largest piece (:func:`lscnn.working.region_submesh`) as a shape of its own (its
        working copy, and its spectrum and descriptors cached under an id derived from
        ``key2``, ``on2``'s, so that they are forgotten with it), and
        :func:`lscnn.matching.match` from ``on1`` onto it; the piece, like the part, has a
        cut for a border, so the two are matched as nearly complete shapes. A round's map
        is kept unless its :func:`lscnn.matching.map_handedness` is lower than the last
        map's (it took the region for its mirror image) or it lies farther than
        :data:`lscnn.matching.CROP_STEP` from the last map (:func:`lscnn.fmap.map_gap`: it
        is another map, not a refinement of it); the rounds stop there, and where a region
        covers less than :data:`lscnn.matching.MIN_SHARE` of the area or is no shape the
        pipeline takes.

        Returns
        -------
        Match
            ``found`` or, with ``p2p_12`` (into ``on2``), ``init``, ``energies`` and
            ``repaired`` of the last round kept, the part's ``slope`` and ``share``
            from ``found``.
        float
            Share of ``on2``'s area the kept map was matched onto; 1 for ``found``.
        """
        faces2 = on2.faces
        if faces2 is None or on1.faces is None:
            return found, 1.0
        areas = face_areas(on2.vertices, faces2)
        mass2 = vertex_areas(on2.vertices, faces2)
        p2p, cropped = found.p2p_12, 1.0
        hand = map_handedness(p2p, on1.vertices, on2.vertices)
        for _ in range(CROP_ROUNDS):
            keep = fmap.image_region(p2p, on2.vertices, faces2, reach=CROP_REACH)
            try:
                piece, ids = region_submesh(on2, keep)
                inside = np.zeros(on2.n_vertices, dtype=bool)
                inside[ids] = True
                share = float(areas[inside[faces2].all(axis=1)].sum() / areas.sum())
                if share < MIN_SHARE:
                    log.info("region of %.3f of the target's area: not matched onto", share)
                    break
                wc = working_copy(piece)
                wkey = self.store.region(key2, wc.shape)
                _check_working(piece, wc, m.settings.k, "target region")
                dc = self.describe_working(wkey, wc.shape, m)
                spc = self.store.spectral(wkey, wc.shape, m.settings).spectrum
            except (ShapeError, ValueError) as exc:
                log.info("target region not matched onto: %s", exc)
                break
            got = match(
                sp1, d1, spc, dc, method="fmap",
                vertices1=on1.vertices, faces1=on1.faces,
                vertices2=wc.shape.vertices, faces2=wc.shape.faces,
                threads=self.match_threads,
            )  # fmt: skip
            mapped = ids[wc.map_to_user(got.p2p_12)]
            h = map_handedness(mapped, on1.vertices, on2.vertices)
            step = fmap.map_gap(mapped, p2p, on2.vertices, mass2)
            log.info(
                "matched onto the region of %.3f of the target's area: %s wins, handedness %+.0f "
                "(before %+.0f), %.3f from the last map", share, got.init, h, hand, step,
            )  # fmt: skip
            if h < hand or step > CROP_STEP:
                break
            p2p, hand, cropped = mapped, h, share
            found = replace(
                found, p2p_12=mapped, init=got.init, energies=got.energies,
                repaired=got.repaired, disagreements=got.disagreements, gaps=got.gaps,
            )  # fmt: skip
        return found, cropped


@dataclass(frozen=True)
class Basis:
    """The eigenbases a correspondence was computed in (on ``on1``, ``on2``: working
    shapes, proxies or bare points) and the user shapes ``s1``, ``s2`` they stand for
    (:meth:`Pipeline.maps`)."""

    s1: Shape
    s2: Shape
    on1: Shape
    on2: Shape
    sp1: Spectrum
    sp2: Spectrum

    @cached_property
    def _user1(self) -> NDArray[np.int64]:
        return _nearest(self.on1, self.s1)

    @cached_property
    def _tree2(self) -> cKDTree:
        return cKDTree(self.on2.vertices)

    def on_map(self, p2p_12: NDArray[np.int64]) -> NDArray[np.int64]:
        """A map between the user shapes as a map from ``on1`` to ``on2``: each vertex of
        ``on1`` reads the match of the user vertex nearest to it, and that match's nearest
        vertex of ``on2`` is its image."""
        return np.asarray(self._tree2.query(self.s2.vertices[p2p_12[self._user1]])[1])

    def energy(self, p2p_12: NDArray[np.int64]) -> float:
        """:func:`lscnn.matching.map_energy` in these bases of a map between the user
        shapes (carried by :meth:`on_map`)."""
        return map_energy(
            self.on_map(p2p_12),
            self.sp1.evals, self.sp1.evecs, self.sp1.mass, self.sp2.evals, self.sp2.evecs,
        )  # fmt: skip


def _as_points(key: str, shape: Shape, wkey: str, wc: WorkingCopy) -> tuple[str, WorkingCopy]:
    """The id and working copy a shape is matched with as bare points: a triangulated
    cloud as is (under an id of its own, so that nothing cached for its triangulation is
    taken), any other shape by its working copy."""
    return (f"{key}:points", as_is(shape)) if "triangulated" in wc.steps else (wkey, wc)


def _nearest(points_of: Shape, onto: Shape) -> NDArray[np.int64]:
    """For each vertex of ``points_of``, the nearest vertex of ``onto``."""
    return np.asarray(cKDTree(onto.vertices).query(points_of.vertices)[1], dtype=np.int64)


def _pipeline(
    pipeline: Pipeline | None, model_dir: str | os.PathLike | None, cache: PipelineStore | None
) -> Pipeline:
    if pipeline is not None:
        return pipeline
    return Pipeline(default_registry(model_dir), cache)


def describe(
    shape: ShapeLike,
    model: str = AUTO,
    *,
    model_dir: str | os.PathLike | None = None,
    cache: PipelineStore | None = None,
    pipeline: Pipeline | None = None,
    max_vertices: int | None = None,
) -> NDArray[np.float32]:
    """Dense descriptors of one shape, as the service's ``/descriptors`` computes them.

    Parameters
    ----------
    shape : path, Shape, trimesh.Trimesh, (vertices, faces) or (N, 3) array
    model : str
        A registered model (``lscnn2``, ``hks``, ...) or ``"auto"``: the best one for the
        input (:func:`lscnn.matching.choose_model`).
    model_dir : path, optional
        Folder of ``.onnx`` models (default: the shipped models,
        :func:`lscnn.registry.default_model_dir`).
    cache : PipelineStore, optional
        Where working copies, spectra and descriptors are kept (default: a fresh
        :class:`Cache` per call).
    pipeline : Pipeline, optional
        A configured pipeline (registry, store, proxy sizes); overrides ``model_dir`` and
        ``cache``.
    max_vertices : int, optional

    Returns
    -------
    desc : (N, Q) float32
        One row per vertex of the input, in its order.
    """
    p = _pipeline(pipeline, model_dir, cache)
    s = as_shape(shape, max_vertices=max_vertices)
    key = p.key(s)
    m = p.model(model, "describe", (key, s))
    return p.describe(key, s, m)


def correspond(
    source: ShapeLike,
    target: ShapeLike,
    model: str = AUTO,
    method: str = "fmap",
    *,
    model_dir: str | os.PathLike | None = None,
    cache: PipelineStore | None = None,
    pipeline: Pipeline | None = None,
    max_vertices: int | None = None,
) -> Correspondence:
    """Dense correspondence from ``source`` to ``target``: the service's ``/correspond``.

    Parameters
    ----------
    source, target : path, Shape, trimesh.Trimesh, (vertices, faces) or (N, 3) array
    model : str
        A registered model or ``"auto"`` (:func:`lscnn.matching.choose_model` for the method
        and whether both shapes are meshes).
    method : {"fmap", "nn"}
        Functional map (with WKS bands, orientation term and ZoomOut) or nearest neighbours
        in descriptor space.
    model_dir, cache, pipeline, max_vertices
        As for :func:`describe`.

    Returns
    -------
    Correspondence
        ``p2p_12 : (N1,) int64`` source vertex -> target vertex, ``C_21``, both descriptor
        arrays, the model, per-stage seconds.

    Raises
    ------
    ValueError
        For an unknown method or an input of an unsupported type.
    """
    if method not in METHODS:
        raise ValueError(f"expected method in {METHODS}, got {method!r}")
    p = _pipeline(pipeline, model_dir, cache)
    s1 = as_shape(source, max_vertices=max_vertices, what="source")
    s2 = as_shape(target, max_vertices=max_vertices, what="target")
    return p.correspond((p.key(s1), s1), (p.key(s2), s2), model, method)
