"""The whole functional-map pipeline in one call. :func:`fmap_correspondence`
builds orientation operators where both shapes are triangle meshes, fits a
functional map, refines it with ZoomOut and returns the vertex map; its
shapes are anything with an eigenbasis (:class:`SpectralBasis`).
"""

from __future__ import annotations

import logging
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lscnn.fmap._validate import _check_k
from lscnn.fmap.fit import fit_functional_map
from lscnn.fmap.operators import orientation_operators
from lscnn.fmap.refine import zoomout

__all__ = ["SpectralBasis", "fmap_correspondence"]

# the package's logger, not ``__name__``: records keep the name ``lscnn.fmap``
log = logging.getLogger("lscnn.fmap")


class SpectralBasis(Protocol):
    """Anything with an eigenbasis: :class:`~lscnn.spectrum.SpectralShape`,
    :class:`~lscnn.spectrum.Spectrum` or a simple namespace."""

    @property
    def evals(self) -> NDArray: ...

    @property
    def evecs(self) -> NDArray: ...

    @property
    def mass(self) -> NDArray: ...


def _geometry(
    spec: SpectralBasis, vertices: ArrayLike | None, faces: ArrayLike | None
) -> tuple[ArrayLike | None, ArrayLike | None]:
    if vertices is None and faces is None:
        shape = getattr(spec, "shape", None)
        vertices, faces = getattr(shape, "vertices", None), getattr(shape, "faces", None)
    if faces is not None and np.asarray(faces).size == 0:
        faces = None
    return vertices, faces


def fmap_correspondence(
    spec1: SpectralBasis,
    desc1: ArrayLike,
    spec2: SpectralBasis,
    desc2: ArrayLike,
    *,
    vertices1: ArrayLike | None = None,
    faces1: ArrayLike | None = None,
    vertices2: ArrayLike | None = None,
    faces2: ArrayLike | None = None,
    k_init: int = 30,
    k_final: int = 100,
    step: int = 10,
    n_samples: int | None = 1000,
    orthogonal: bool = True,
    slope: float = 1.0,
    orientation: bool = True,
    orient_ops: tuple[ArrayLike, ArrayLike] | None = None,
    orient_reversing: bool = False,
    w_desc: float = 1.0,
    w_lap: float = 0.1,
    w_mult: float = 1.0,
    w_orient: float = 0.3,
    w_orth: float = 0.1,
) -> NDArray[np.int64]:
    """Vertex map from descriptors: functional map, ZoomOut, nearest neighbours.

    Fits ``C_21`` (:func:`fit_functional_map` with shape 2 as the source) on
    ``k_init`` eigenvectors, refines it with :func:`zoomout` up to
    ``k_final`` and returns the point map that goes with it.

    Parameters
    ----------
    spec1, spec2 : SpectralBasis
        Objects with ``evals (K,)``, ``evecs (N, K)`` (A-orthonormal) and
        ``mass (N,)``: a :class:`~lscnn.spectrum.SpectralShape`, a
        :class:`~lscnn.spectrum.Spectrum`, or any namespace.
    desc1 : (N1, Q) float
    desc2 : (N2, Q) float
    vertices1, faces1, vertices2, faces2 : arrays, optional
        Triangle meshes for the orientation term. If neither is given for a
        shape, ``spec.shape.vertices`` / ``spec.shape.faces`` are used when
        present (as on a ``SpectralShape``). Without faces on both shapes
        (point clouds) the orientation term is skipped.
    k_init, k_final : int
        Basis size of the fit and at the end of ZoomOut (``k_final = k_init``
        skips ZoomOut). Both are clamped to the eigenpairs available on both
        shapes.
    step : int
        ZoomOut basis growth per iteration.
    n_samples : int, optional
        Vertices of shape 1 sampled inside ZoomOut (:func:`zoomout` runs with
        the shapes' roles swapped, to produce ``p2p_12``); ``None``: all.
    orthogonal : bool
        Orthogonal ZoomOut (see :func:`zoomout`); assumes shapes of equal
        area, as with area-normalised spectra.
    slope : float
        In (0, 1]: shape 1 is a part of shape 2 covering about this share of its area
        (:func:`~lscnn.fmap.spectral_slope`), and ZoomOut grows shape 1's basis ``slope``
        times as fast as shape 2's (:func:`zoomout`'s ``slope``; with ``orthogonal``, maps
        with orthonormal rows). 1 (default): complete shapes.
    orientation : bool
        Use the orientation-preserving term (meshes only).
    orient_ops : ((Q, k1, k1), (Q, k2, k2)) arrays, optional
        The orientation operators of ``desc1`` on shape 1 and of ``desc2`` on
        shape 2 (:func:`~lscnn.fmap.orientation_operators`, ``k1, k2 >= k_init``),
        used instead of computing them from the meshes; ignored without
        ``orientation``.
    orient_reversing : bool
        Look for an orientation-reversing map instead (e.g. a left–right flip).
    w_desc, w_lap, w_mult, w_orient, w_orth : float
        Weights of :func:`fit_functional_map`.

    Returns
    -------
    p2p_12 : (N1,) int64
        ``p2p_12[i]`` is the vertex of shape 2 matched to vertex ``i`` of shape 1.
    """
    k_init = _check_k(k_init, "k_init")
    k_final = _check_k(k_final, "k_final")
    if k_final < k_init:
        raise ValueError(f"expected k_final >= k_init = {k_init}, got {k_final}")
    available = min(np.shape(spec1.evecs)[-1], np.shape(spec2.evecs)[-1])
    if k_final > available:
        log.info("k_final %d clamped to the %d eigenpairs available", k_final, available)
        k_final, k_init = available, min(k_init, available)
    ops = None
    if orientation and orient_ops is not None:
        ops = (orient_ops[1], orient_ops[0])
    elif orientation:
        v1, f1 = _geometry(spec1, vertices1, faces1)
        v2, f2 = _geometry(spec2, vertices2, faces2)
        if v1 is None or f1 is None or v2 is None or f2 is None:
            log.info("no triangle faces on both shapes: skipping the orientation term")
        else:
            ops = (
                orientation_operators(v2, f2, spec2.evecs, desc2, k_init),
                orientation_operators(v1, f1, spec1.evecs, desc1, k_init),
            )
    c_21 = fit_functional_map(
        spec2.evals, spec2.evecs, spec2.mass, desc2,
        spec1.evals, spec1.evecs, spec1.mass, desc1,
        k=k_init, w_desc=w_desc, w_lap=w_lap, w_mult=w_mult, w_orient=w_orient, w_orth=w_orth,
        orient_ops=ops, orient_reversing=orient_reversing,
    )  # fmt: skip
    _, p2p_12 = zoomout(
        c_21,
        spec2.evecs,
        spec1.evecs,
        spec1.mass,
        k_final,
        step=step,
        n_samples=n_samples,
        orthogonal=orthogonal,
        slope=slope,
    )
    return p2p_12
