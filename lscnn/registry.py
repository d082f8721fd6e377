"""The model registry: every descriptor a client can name, learned or not.

Learned models are ONNX files (``lscnn/models/*.onnx``, package data) exported by
``lscnn.export``; each carries its own description in ``metadata_props``
under the ``lscnn.`` prefix:

=====================  ====================================================
key                    value
=====================  ====================================================
``format_version``     ``"1"``
``name``, ``kind``     registry name; ``osd`` / ``nn1`` / ``lscnn1`` / ``lscnn2``
``dim``                Q, the descriptor dimension
``spectral``           JSON :class:`~lscnn.spectrum.SpectralSettings`: how the
                       inputs must be computed (K, operator, normalisation,
                       B-spline interval and M)
``config``             JSON of the full training config; its
                       ``orientation_scales`` S and ``orientation_smooth``
                       (absent = 0, the paper's input) say whether the
                       input carries orientation channels
``training_data``      JSON: collections, shapes, split, terms
``validation``         JSON: the selected checkpoint's validation metrics
``evaluation``         JSON: test numbers measured with the training evaluator
``weights_sha256``     hash of the weights; ``lscnn_version``
``spectral_support``   JSON float: eigenvalues at or above it never reached
                       the model in training (the first B-spline channel
                       of the geometry vectors whose training spread is
                       zero starts there); absent = the B-spline interval's
                       upper end
=====================  ====================================================

Eigenpairs at or above ``spectral_support`` are left out of a learned model's
input (geometry vectors and WFT): the model standardises each geometry-vector
channel by its training spread, so a channel that was always zero in training
(an eigenvalue band no training shape reached) would be divided by ~0. Finer
or noisier meshes than the training shapes reach such bands with K = 300.

The graph's inputs are ``geovec [N, M + C]``, ``evecs [N, K]``, ``evals [K]``,
``mass [N]`` (float32) and its output ``descriptors [N, Q]``, with C = S (S - 1) / 2
orientation channels (:mod:`lscnn.orientation`, C = 0 for the paper's models)
after the M geometry vectors. The service and
the command line compute the inputs from the metadata alone. HKS, WKS and GPS
are served through the same interface (:class:`SpectralDescriptor`).
"""

from __future__ import annotations

import json
import logging
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from lscnn.descriptors import geometry_vectors, gps, hks, wks
from lscnn.errors import ModelLoadError, UnknownModelError
from lscnn.orientation import orientation_channels
from lscnn.spectrum import SpectralSettings, SpectralShape

__all__ = [
    "AUTO",
    "FORMAT_VERSION",
    "INPUT_NAMES",
    "META_PREFIX",
    "OUTPUT_NAME",
    "Descriptor",
    "ModelLoadError",
    "ModelRegistry",
    "OnnxDescriptor",
    "SpectralDescriptor",
    "UnknownModelError",
    "default_model_dir",
    "within_support",
]

log = logging.getLogger(__name__)

FORMAT_VERSION = "1"
META_PREFIX = "lscnn."
INPUT_NAMES = ("geovec", "evecs", "evals", "mass")
OUTPUT_NAME = "descriptors"
DEFAULT_MODEL = "lscnn2"
#: The name that stands for the best model for the input (resolved by
#: :func:`lscnn.matching.choose_model`); without an input it is :data:`DEFAULT_MODEL`.
AUTO = "auto"


def default_model_dir() -> Path:
    """The shipped models: the package's ``lscnn/models`` folder (package data)."""
    return Path(str(resources.files("lscnn") / "models"))


class Descriptor(Protocol):
    """What the registry serves: one named dense descriptor."""

    name: str
    kind: str
    dim: int
    settings: SpectralSettings

    def describe(self, shape: SpectralShape) -> NDArray[np.float32]: ...

    def info(self) -> dict[str, Any]: ...


@dataclass
class SpectralDescriptor:
    """HKS, WKS or GPS with Q = 16 from the first ``k_used`` eigenpairs.

    The spectrum is the one of ``settings`` (K = 300 by default, the same as
    the learned models, so one eigendecomposition serves every model); only
    its first ``k_used`` = 100 eigenpairs enter the descriptor.
    """

    name: str
    settings: SpectralSettings = field(default_factory=SpectralSettings)
    k_used: int = 100
    dim: int = 16
    kind: str = "spectral"

    def describe(self, shape: SpectralShape) -> NDArray[np.float32]:
        table: dict[str, Callable[..., NDArray[np.float64]]] = {"hks": hks, "wks": wks, "gps": gps}
        fn = table[self.name]
        k = min(self.k_used, shape.spectrum.k)
        out = fn(shape.evals[:k], shape.evecs[:, :k], q=self.dim)
        return np.ascontiguousarray(out, dtype=np.float32)

    def info(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "kind": self.kind,
            "dim": self.dim,
            "k": self.settings.k,
            "point_clouds": True,
            "metadata": {"k_used": self.k_used, "spectral": self.settings.to_dict()},
        }


def within_support(
    evals: NDArray[np.floating],
    evecs: NDArray[np.floating],
    support: float,
    settings: SpectralSettings,
) -> tuple[NDArray[np.float32], NDArray[np.float32]] | None:
    """A learned model's spectral inputs with the eigenpairs at or above ``support``
    left out: geometry vectors of the bands below it, and the eigenbasis with the
    other columns zeroed (what the WFT integrates over). None when every
    eigenvalue is below ``support`` (the inputs are the shape's own).

    Parameters
    ----------
    evals : (K,) float
    evecs : (N, K) float
    support : float
    settings : SpectralSettings
        ``bspline_m`` and ``bspline_interval`` of the geometry vectors.

    Returns
    -------
    (geovec (N, M) float32, evecs (N, K) float32) or None
    """
    inside = np.asarray(evals) < support
    if inside.all():
        return None
    geo = geometry_vectors(
        evals[inside], evecs[:, inside], m=settings.bspline_m, interval=settings.bspline_interval
    ).astype(np.float32)
    return geo, np.where(inside[None, :], evecs, 0).astype(np.float32)


class OnnxDescriptor:
    """A learned model served by onnxruntime from one self-describing file."""

    def __init__(self, path: str | os.PathLike, threads: int | None = None):
        import onnxruntime as ort

        self.path = Path(path)
        opts = ort.SessionOptions()
        if threads:
            opts.intra_op_num_threads = threads
            opts.inter_op_num_threads = 1
        try:
            self.session = ort.InferenceSession(
                str(self.path), sess_options=opts, providers=["CPUExecutionProvider"]
            )
        except Exception as exc:
            raise ModelLoadError(f"{self.path.name}: not a loadable ONNX model ({exc})") from exc
        raw = self.session.get_modelmeta().custom_metadata_map
        meta = {k[len(META_PREFIX) :]: v for k, v in raw.items() if k.startswith(META_PREFIX)}
        self.metadata = self._parse(meta)
        self.name = str(self.metadata["name"])
        self.kind = str(self.metadata["kind"])
        self.dim = int(self.metadata["dim"])
        self.settings = SpectralSettings.from_dict(self.metadata["spectral"])
        cfg = self.metadata["config"]
        self.orientation_scales = int(cfg.get("orientation_scales", 0) or 0)
        self.orientation_smooth = int(cfg.get("orientation_smooth", 60) or 60)
        #: input width: M geometry vectors and C orientation channels
        self.n_inputs = self.settings.bspline_m + orientation_channels(self.orientation_scales)
        self.spectral_support = float(
            self.metadata.get("spectral_support", self.settings.bspline_interval[1])
        )
        self._check_graph()

    def _parse(self, meta: dict[str, str]) -> dict[str, Any]:
        required = ("format_version", "name", "kind", "dim", "spectral", "config")
        missing = [k for k in required if k not in meta]
        if missing:
            raise ModelLoadError(f"{self.path.name}: metadata lacks {', '.join(missing)}")
        if meta["format_version"] != FORMAT_VERSION:
            raise ModelLoadError(
                f"{self.path.name}: expected format_version {FORMAT_VERSION}, "
                f"got {meta['format_version']}"
            )
        parsed: dict[str, Any] = {}
        for key, value in meta.items():
            if key in ("format_version", "name", "kind", "weights_sha256", "lscnn_version"):
                parsed[key] = value
                continue
            try:
                parsed[key] = json.loads(value)
            except json.JSONDecodeError as exc:
                raise ModelLoadError(f"{self.path.name}: metadata {key} is not JSON") from exc
        try:
            SpectralSettings.from_dict(parsed["spectral"])
            int(parsed["dim"])
            if not isinstance(parsed["config"], dict):
                raise TypeError(f"config is {type(parsed['config']).__name__}, not an object")
            orientation_channels(int(parsed["config"].get("orientation_scales", 0) or 0))
            if "spectral_support" in parsed and not float(parsed["spectral_support"]) > 0:
                raise ValueError(f"spectral_support {parsed['spectral_support']!r} is not > 0")
        except (TypeError, ValueError, KeyError) as exc:
            raise ModelLoadError(f"{self.path.name}: bad spectral settings or dim ({exc})") from exc
        return parsed

    def _check_graph(self) -> None:
        inputs = {i.name: i.shape for i in self.session.get_inputs()}
        outputs = {o.name: o.shape for o in self.session.get_outputs()}
        st = self.settings
        expect: dict[str, list[int | None]] = {
            "geovec": [None, self.n_inputs],
            "evecs": [None, st.k],
            "evals": [st.k],
            "mass": [None],
        }
        if set(inputs) != set(expect) or OUTPUT_NAME not in outputs:
            raise ModelLoadError(
                f"{self.path.name}: expected inputs {sorted(expect)} and output {OUTPUT_NAME}, "
                f"got {sorted(inputs)} -> {sorted(outputs)}"
            )
        for name, dims in expect.items():
            got = list(inputs[name])
            ok = len(got) == len(dims) and all(
                d is None or g == d for g, d in zip(got, dims, strict=True)
            )
            if not ok:
                raise ModelLoadError(
                    f"{self.path.name}: input {name} has shape {got}, metadata implies {dims}"
                )
        # a tiny smoke run: the graph executes and returns [N, Q]
        n = 4
        probe = self.run(
            np.zeros((n, self.n_inputs), np.float32),
            np.ones((n, st.k), np.float32) / np.sqrt(n),
            np.linspace(0, st.bspline_interval[1] * 0.5, st.k).astype(np.float32),
            np.full(n, 1.0 / n, np.float32),
        )
        if probe.shape != (n, self.dim) or not np.all(np.isfinite(probe)):
            raise ModelLoadError(
                f"{self.path.name}: expected output [N, {self.dim}], got {probe.shape}"
            )

    def run(
        self,
        geovec: NDArray[np.float32],
        evecs: NDArray[np.float32],
        evals: NDArray[np.float32],
        mass: NDArray[np.float32],
    ) -> NDArray[np.float32]:
        """Run the graph on dense float32 inputs; returns ``(N, Q)``."""
        feeds = {
            "geovec": np.ascontiguousarray(geovec, dtype=np.float32),
            "evecs": np.ascontiguousarray(evecs, dtype=np.float32),
            "evals": np.ascontiguousarray(evals, dtype=np.float32),
            "mass": np.ascontiguousarray(mass, dtype=np.float32),
        }
        (out,) = self.session.run([OUTPUT_NAME], feeds)
        return np.asarray(out, dtype=np.float32)

    def describe(self, shape: SpectralShape) -> NDArray[np.float32]:
        if shape.settings.spectrum_dict() != self.settings.spectrum_dict():
            raise ValueError(
                f"expected a shape computed with {self.settings.spectrum_dict()}, "
                f"got {shape.settings.spectrum_dict()}"
            )
        st = self.settings
        evals = shape.evals
        restricted = within_support(evals, shape.evecs, self.spectral_support, st)
        if restricted is None:
            geo = shape.geometry_vectors_for(st.bspline_m, st.bspline_interval)
            evecs = shape.evecs
        else:  # bands the model never saw in training are left out (module docstring)
            geo, evecs = restricted
        if self.orientation_scales:
            o = shape.orientation_features(self.orientation_scales, self.orientation_smooth)
            geo = np.concatenate([geo, o], axis=1)
        return self.run(geo, evecs, evals, shape.mass)

    def info(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "kind": self.kind,
            "dim": self.dim,
            "k": self.settings.k,
            "orientation_channels": orientation_channels(self.orientation_scales),
            "point_clouds": self.orientation_scales == 0,
            "metadata": self.metadata,
        }


class ModelRegistry:
    """Every servable descriptor by name.

    Parameters
    ----------
    models : dict
        Name -> descriptor.
    default : str, optional
        The model used when a client names none: ``"auto"`` (the default when
        a learned model is present; the service picks by input and task, see
        :func:`lscnn.matching.choose_model`) or a registered name.
    """

    def __init__(self, models: dict[str, Descriptor], default: str | None = None):
        self.models = dict(models)
        learned = [n for n, m in self.models.items() if m.kind != "spectral"]
        #: what ``auto`` stands for when there is no input to choose by
        self.fallback = (
            DEFAULT_MODEL if DEFAULT_MODEL in self.models else (learned[0] if learned else "hks")
        )
        self.default = default if default is not None else (AUTO if learned else "hks")
        self.refused: dict[str, str] = {}

    @classmethod
    def discover(
        cls, model_dir: str | os.PathLike | None = None, threads: int | None = None
    ) -> ModelRegistry:
        """HKS/WKS/GPS plus every valid ``*.onnx`` in ``model_dir``.

        A broken or inconsistent file is refused with a warning naming it; the
        others still load.
        """
        folder = Path(model_dir) if model_dir is not None else default_model_dir()
        models: dict[str, Descriptor] = {n: SpectralDescriptor(n) for n in ("hks", "wks", "gps")}
        refused: dict[str, str] = {}
        for path in sorted(folder.glob("*.onnx")) if folder.is_dir() else []:
            try:
                model = OnnxDescriptor(path, threads=threads)
            except ModelLoadError as exc:
                log.warning("refusing model file %s: %s", path, exc)
                refused[path.name] = str(exc)
                continue
            if model.name in models:
                log.warning("refusing model file %s: name %r is taken", path, model.name)
                refused[path.name] = f"name {model.name!r} is taken"
                continue
            models[model.name] = model
            log.info("loaded model %s (%s, Q=%d) from %s", model.name, model.kind, model.dim, path)
        reg = cls(models)
        reg.refused = refused
        return reg

    def names(self) -> list[str]:
        return list(self.models)

    def point_cloud_support(self) -> dict[str, bool]:
        """Model name -> whether it serves point clouds (no orientation channels)."""
        return {n: bool(m.info().get("point_clouds")) for n, m in self.models.items()}

    def get(self, name: str | None = None) -> Descriptor:
        key = self.default if name is None else name
        if key == AUTO:
            key = self.fallback
        try:
            return self.models[key]
        except KeyError:
            raise UnknownModelError(
                f"expected {AUTO!r} or a model in {sorted(self.models)}, got {key!r}"
            ) from None
