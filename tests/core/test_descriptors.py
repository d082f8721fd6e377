"""HKS, WKS, GPS, geometry vectors: identities and invariances."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import bumpy, random_rotation

from lscnn.bspline import bspline_basis
from lscnn.descriptors import geometry_vectors, gps, hks, hks_times, wks
from lscnn.shape import Shape
from lscnn.spectrum import DEFAULT_BSPLINE_INTERVAL, SpectralSettings, SpectralShape

K = 60


@pytest.fixture(scope="module")
def base():
    return SpectralShape(bumpy(3), SpectralSettings(k=K))


def _all(s: SpectralShape) -> dict[str, np.ndarray]:
    return {"hks": s.hks(), "wks": s.wks(), "gps": s.gps(), "geovec": s.geometry_vectors}


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


def _gps_close(a: np.ndarray, b: np.ndarray) -> float:
    """GPS is defined up to the sign of each eigenvector: align signs first."""
    signs = np.sign(np.sum(a * b, axis=0))
    return _rel(a * signs, b)


def _check_same(moved: dict, ref: dict, tol: float) -> None:
    for name in ref:
        err = _gps_close(moved[name], ref[name]) if name == "gps" else _rel(moved[name], ref[name])
        assert err < tol, (name, err)


def test_rigid_motion_invariance(base):
    shape = base.shape
    rot = random_rotation(3)
    moved = Shape(shape.vertices @ rot.T + np.array([3.0, -1.0, 2.0]), shape.faces)
    _check_same(_all(SpectralShape(moved, base.settings)), _all(base), 1e-4)


def test_uniform_scaling_invariance_after_normalisation(base):
    shape = base.shape
    scaled = Shape(shape.vertices * 0.013, shape.faces)
    _check_same(_all(SpectralShape(scaled, base.settings)), _all(base), 1e-4)


def test_vertex_permutation_equivariance(base):
    shape = base.shape
    perm = np.random.default_rng(5).permutation(shape.n_vertices)
    inv = np.argsort(perm)
    permuted = Shape(shape.vertices[perm], inv[shape.faces])
    got = _all(SpectralShape(permuted, base.settings))
    _check_same({k: v[inv] for k, v in got.items()}, _all(base), 1e-4)


def test_hks_heat_trace_identity(base):
    """Σ_x a_x h_t(x, x) = Σ_k exp(-t λ_k), since the φ_k are A-orthonormal."""
    ev, phi, a = (np.asarray(x, dtype=np.float64) for x in (base.evals, base.evecs, base.mass))
    t = hks_times(ev, 16)
    h = hks(ev, phi, t)
    np.testing.assert_allclose(a @ h, np.exp(-np.outer(ev, t)).sum(axis=0), rtol=1e-6)
    # monotone in t at every point
    assert np.all(np.diff(h, axis=1) <= 1e-9)
    assert t[0] == pytest.approx(4 * np.log(10) / ev[-1])
    assert t[-1] == pytest.approx(4 * np.log(10) / ev[1])


def test_wks_is_normalised(base):
    ev, phi, a = (np.asarray(x, dtype=np.float64) for x in (base.evals, base.evecs, base.mass))
    w = wks(ev, phi)
    np.testing.assert_allclose(a @ w, 1.0, rtol=1e-6)
    assert np.all(w >= 0)


def test_gps_gram_is_inverse_eigenvalues(base):
    ev, phi, a = (np.asarray(x, dtype=np.float64) for x in (base.evals, base.evecs, base.mass))
    g = gps(ev, phi, q=16)
    gram = g.T @ (a[:, None] * g)
    np.testing.assert_allclose(gram, np.diag(1.0 / ev[1:17]), atol=1e-6 * gram.max())
    with pytest.raises(ValueError, match="non-zero eigenvalues"):
        gps(ev[:10], phi[:, :10], q=16)


def test_bspline_partition_of_unity_and_support():
    lo, hi = DEFAULT_BSPLINE_INTERVAL
    x = np.linspace(lo, hi, 1001)
    beta = bspline_basis(x, 150, (lo, hi))
    assert beta.shape == (1001, 150)
    np.testing.assert_allclose(beta.sum(axis=1), 1.0, atol=1e-12)
    assert np.all(beta >= -1e-15)
    outside = bspline_basis(np.array([-1.0, hi * 1.01, 1e9]), 150, (lo, hi))
    assert np.all(outside == 0)
    # each function's support is local: at most 4 non-zero per point
    assert np.max(np.count_nonzero(beta > 1e-15, axis=1)) <= 4
    with pytest.raises(ValueError, match="hi > lo"):
        bspline_basis(x, 150, (1.0, 1.0))


def test_geometry_vectors_sum_to_the_kernel_diagonal(base):
    """With a partition of unity, Σ_m g_m(x) = Σ_{λ_k in interval} φ_k(x)²;
    eigenvalues beyond the interval contribute nothing."""
    ev, phi = np.asarray(base.evals, np.float64), np.asarray(base.evecs, np.float64)
    g = geometry_vectors(ev, phi, m=150, interval=DEFAULT_BSPLINE_INTERVAL)
    np.testing.assert_allclose(g.sum(axis=1), (phi**2).sum(axis=1), rtol=1e-10)
    cut = float(ev[30])
    g_cut = geometry_vectors(ev, phi, m=20, interval=(0.0, cut))
    inside = ev <= cut
    np.testing.assert_allclose(g_cut.sum(axis=1), (phi[:, inside] ** 2).sum(axis=1), rtol=1e-10)
    assert base.geometry_vectors.shape == (base.shape.n_vertices, 150)
    assert base.geometry_vectors.dtype == np.float32
