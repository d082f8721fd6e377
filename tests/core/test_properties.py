"""Property tests of the core on degenerate but legal input.

Hypothesis builds meshes and point clouds with duplicate and isolated vertices,
zero-area faces, non-manifold edges and vertices, flipped faces, several
(possibly overlapping) components, and huge or tiny coordinates. For every one
the core must either return a finite spectrum and finite HKS/WKS, or raise one
of its documented errors (a :class:`lscnn.errors.ShapeError` subclass). Any
other exception, or a NaN/inf in the output, fails the test.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, event, example, given, settings
from hypothesis import strategies as st
from hypothesis.control import currently_in_test_context

from lscnn.descriptors import hks, wks
from lscnn.errors import ShapeError
from lscnn.spectrum import SpectralSettings, compute_spectrum

K = 8

_BASES: dict[str, tuple[np.ndarray, np.ndarray]] = {}


def _base(name: str) -> tuple[np.ndarray, np.ndarray]:
    if name not in _BASES:
        if name == "sphere":
            m = trimesh.creation.icosphere(subdivisions=1)  # 42 vertices, closed
        elif name == "box":
            m = trimesh.creation.box()  # 8 vertices: fewer than K + 1 alone
        elif name == "annulus":
            m = trimesh.creation.annulus(r_min=0.5, r_max=1.0, height=0.2, sections=8)
        else:  # an open, flat grid with a boundary
            xs, ys = np.meshgrid(np.arange(5.0), np.arange(4.0))
            v = np.column_stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)])
            quads = [
                (r * 5 + c, r * 5 + c + 1, (r + 1) * 5 + c) for r in range(3) for c in range(4)
            ]
            quads += [
                (r * 5 + c + 1, (r + 1) * 5 + c + 1, (r + 1) * 5 + c)
                for r in range(3)
                for c in range(4)
            ]
            m = trimesh.Trimesh(v, np.array(quads), process=False)
        _BASES[name] = (np.asarray(m.vertices, float), np.asarray(m.faces, np.int64))
    v, f = _BASES[name]
    return v.copy(), f.copy()


#: With ``normalization="none"`` the float32 spectrum overflows beyond about 1e19 (mass
#: ~ s², eigenvalues ~ 1 / s²): see test_unnormalized_spectrum_of_a_huge_shape_is_finite.
NONE_MAX_EXPONENT = 15


@st.composite
def cases(draw: Any) -> tuple[np.ndarray, np.ndarray | None, str, str]:
    """A mesh (or point cloud) with several kinds of legal degeneracy, and settings."""
    operator = draw(st.sampled_from(["auto", "robust", "graph"]))
    normalization = draw(st.sampled_from(["area", "diameter", "none"]))
    max_exp = NONE_MAX_EXPONENT if normalization == "none" else 45
    v, f = _base(draw(st.sampled_from(["sphere", "grid", "box", "annulus"])))
    rng = np.random.default_rng(draw(st.integers(0, 2**16)))
    v = v + draw(st.sampled_from([0.0, 1e-3, 0.1])) * rng.normal(size=v.shape)

    # several components, possibly on top of each other
    parts_v, parts_f = [v], [f]
    for _ in range(draw(st.integers(0, 2))):
        shift = draw(st.sampled_from([0.0, 0.5, 3.0, 1e3]))
        parts_f.append(f + sum(len(p) for p in parts_v))
        parts_v.append(v + shift * rng.normal(size=3))
    v, f = np.vstack(parts_v), np.vstack(parts_f)
    n = len(v)

    # duplicate vertices; some faces are rewired to the copies (a cut along them)
    dups = draw(st.lists(st.integers(0, n - 1), max_size=6))
    if dups:
        v = np.vstack([v, v[dups]])
        if draw(st.booleans()):
            for j, d in enumerate(dups):
                rows = np.flatnonzero((f == d).any(axis=1))[:1]
                f[rows] = np.where(f[rows] == d, n + j, f[rows])
    # isolated vertices that no face uses
    n_iso = draw(st.integers(0, 4))
    if n_iso:
        v = np.vstack([v, rng.normal(size=(n_iso, 3))])
    extra: list[list[int]] = []
    # zero-area faces: a repeated index, or three collinear vertices
    for a in draw(st.lists(st.integers(0, len(v) - 1), max_size=3)):
        extra.append([a, a, int(f[a % len(f), 1])])
    if draw(st.booleans()):
        a, b = int(f[0, 0]), int(f[0, 1])
        v = np.vstack([v, 0.5 * (v[a] + v[b])])
        extra.append([a, len(v) - 1, b])
    # non-manifold edges: extra fins on an existing edge
    for _ in range(draw(st.integers(0, 3))):
        a, b = int(f[0, 0]), int(f[0, 1])
        v = np.vstack([v, v[a] + rng.normal(size=3)])
        extra.append([a, b, len(v) - 1])
    if extra:
        f = np.vstack([f, np.array(extra, dtype=np.int64)])
    # flipped faces (inconsistent orientation)
    flip = draw(st.lists(st.integers(0, len(f) - 1), max_size=5))
    f[flip] = f[flip][:, ::-1]
    # huge or tiny coordinates, far from the origin or not
    scale = 10.0 ** draw(st.integers(-max_exp, max_exp))
    offset = draw(st.sampled_from([0.0, 1.0, 1e6])) * scale
    v = v * scale + offset
    return v, (None if draw(st.booleans()) else f), operator, normalization


def _event(text: str) -> None:
    if currently_in_test_context():  # statistics: pytest --hypothesis-show-statistics
        event(text)


def _check(v: np.ndarray, f: np.ndarray | None, operator: str, normalization: str) -> None:
    """Finite spectrum and finite HKS/WKS, or a ShapeError; anything else fails."""
    st_ = SpectralSettings(k=K, operator=operator, normalization=normalization)  # type: ignore[arg-type]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # overflow on the way to an error
        try:
            spec = compute_spectrum(v, f, st_)
        except ShapeError as exc:
            _event(f"refused: {type(exc).__name__}")
            return
        assert spec.evals.shape == (K,) and spec.evecs.shape == (len(v), K)
        for name, arr in [("evals", spec.evals), ("evecs", spec.evecs), ("mass", spec.mass)]:
            assert np.all(np.isfinite(arr)), f"non-finite {name}"
        assert np.all(spec.evals >= -1e-3 * max(1.0, float(np.abs(spec.evals).max())))
        try:
            h = hks(spec.evals, spec.evecs, q=8)
            w = wks(spec.evals, spec.evecs, q=8)
        except ShapeError as exc:
            _event(f"descriptors refused: {type(exc).__name__}")
            return
    _event(f"finite ({spec.operator})")
    assert np.all(np.isfinite(h)), "non-finite HKS"
    assert np.all(np.isfinite(w)), "non-finite WKS"


@settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    derandomize=True,
)
@given(case=cases())
def test_degenerate_meshes_give_finite_descriptors_or_a_shape_error(
    case: tuple[np.ndarray, np.ndarray | None, str, str],
) -> None:
    _check(*case)


def _disjoint_triangles(n: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(1)
    v = (rng.normal(size=(n, 1, 3)) * 5 + rng.normal(size=(n, 3, 3))).reshape(-1, 3)
    return v, np.arange(3 * n).reshape(n, 3)


@pytest.mark.parametrize("n_triangles", [K - 1, K, K + 3, 40])
def test_more_components_than_eigenpairs(n_triangles: int) -> None:
    """A triangle soup (no shared vertices, like every STL file): up to every one of the K
    eigenvalues is zero. HKS and WKS used to raise a bare ValueError here (an HTTP 500
    for an STL upload with K triangles or more); now it is finite output or a ShapeError.
    """
    v, f = _disjoint_triangles(n_triangles)
    _check(v, f, "auto", "area")
    spec = compute_spectrum(v, f, SpectralSettings(k=K))
    zero = np.zeros_like(spec.evals)
    with pytest.raises(ShapeError, match="connected components"):
        hks(zero, spec.evecs)
    with pytest.raises(ShapeError, match="connected components"):
        wks(zero, spec.evecs)


@example(exponent=-45)
@example(exponent=45)
@settings(max_examples=10, deadline=None, derandomize=True)
@given(exponent=st.integers(-60, 60))
def test_scaled_sphere(exponent: int) -> None:
    v, f = _base("sphere")
    _check(v * 10.0**exponent, f, "auto", "area")


@pytest.mark.parametrize("exponent", [-20, 20])
def test_unnormalized_spectrum_of_a_huge_or_tiny_shape_is_finite(exponent: int) -> None:
    v, f = _base("sphere")
    _check(v * 10.0**exponent, f, "auto", "none")
