"""The eigensolver: order, sign, A-orthonormality, agreement, errors."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
from conftest import bumpy, icosphere

from lscnn.eigen import DENSE_MAX_N, eigenbasis
from lscnn.errors import EigensolverError, TooFewVerticesError
from lscnn.laplacian import laplacian
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, compute_spectrum


def test_a_orthonormal_ascending_nonnegative_float64_and_float32():
    shape = bumpy(4)  # 2562 vertices: the sparse (ARPACK) path
    assert shape.n_vertices > DENSE_MAX_N
    w, mass, _ = laplacian(shape)
    ev, phi = eigenbasis(w, mass / mass.sum(), 60)
    m = mass / mass.sum()
    assert ev.dtype == np.float64 and phi.dtype == np.float64
    assert np.all(np.diff(ev) >= 0) and ev[0] >= 0
    gram = phi.T @ (m[:, None] * phi)
    assert np.abs(gram - np.eye(60)).max() < 1e-10
    # residual of the generalised problem
    resid = w @ phi - (m[:, None] * phi) * ev
    assert np.abs(resid).max() < 1e-6 * ev[-1] * np.abs(m[:, None] * phi).max()
    # stored float32 copy keeps orthonormality to float32 accuracy
    spec = compute_spectrum(shape.vertices, shape.faces, SpectralSettings(k=60))
    e32 = spec.evecs.astype(np.float64)
    gram32 = e32.T @ (spec.mass.astype(np.float64)[:, None] * e32)
    assert spec.evecs.dtype == np.float32
    assert np.abs(gram32 - np.eye(60)).max() < 1e-5


def test_sparse_and_dense_paths_agree():
    shape = bumpy(4)
    w, mass, _ = laplacian(shape)
    m = mass / mass.sum()
    ev_sparse, phi_sparse = eigenbasis(w, m, 20)
    import lscnn.eigen as eig

    ev_dense, phi_dense = eig._dense(w, m, 20)
    np.testing.assert_allclose(ev_sparse, ev_dense, rtol=1e-8, atol=1e-9)
    # eigenvectors agree up to sign (all eigenvalues of this shape are simple)
    dots = np.abs(np.sum(phi_sparse * m[:, None] * phi_dense, axis=0))
    np.testing.assert_allclose(dots, 1.0, atol=1e-6)


def test_signs_are_deterministic():
    shape = bumpy(3)
    a = compute_spectrum(shape.vertices, shape.faces, SpectralSettings(k=10))
    col = np.argmax(np.abs(a.evecs), axis=0)
    assert np.all(a.evecs[col, np.arange(10)] > 0)


def test_too_few_vertices_and_broken_operators_raise():
    shape = bumpy(1)  # 42 vertices
    w, mass, _ = laplacian(shape)
    assert eigenbasis(w, mass, 41)[0].shape == (41,)  # K = N - 1 is the largest
    with pytest.raises(TooFewVerticesError, match="K \\+ 1 = 43"):
        eigenbasis(w, mass, 42)
    coupled = mass.copy()
    coupled[0] = 0.0  # zero mass on a vertex that is still coupled in W
    with pytest.raises(EigensolverError, match="zero-mass"):
        eigenbasis(w, coupled, 5)
    with pytest.raises(ValueError, match="expected W of shape"):
        eigenbasis(w[:10, :10], mass, 5)
    with pytest.raises(EigensolverError):
        eigenbasis(sp.csr_matrix(w.shape), mass, 5)  # zero operator: no scale


@pytest.mark.parametrize("operator", ["cotangent", "robust", "graph"])
def test_sliced_solver_matches_arpack(operator):
    """Spectrum slicing (the default for N > 2000) agrees with ARPACK on every operator."""
    shape = bumpy(4)
    if operator != "cotangent":
        shape = Shape(shape.vertices, None)  # point cloud
    w, mass, _ = laplacian(shape, operator=operator)
    m = mass / mass.sum()
    ev, phi = eigenbasis(w, m, 150, method="sliced")
    ev_ref, phi_ref = eigenbasis(w, m, 150, method="arpack")
    np.testing.assert_allclose(ev[1:], ev_ref[1:], rtol=1e-8)
    assert abs(ev[0]) < 1e-8 * ev[-1]
    gram = phi.T @ (m[:, None] * phi)
    assert np.abs(gram - np.eye(150)).max() < 1e-10
    dots = np.abs(np.sum(phi * m[:, None] * phi_ref, axis=0))
    np.testing.assert_allclose(dots[1:], 1.0, atol=1e-6)


def test_exact_multiplicities_from_identical_components():
    """Two exactly identical components make every eigenvalue double."""
    w1, m1, _ = laplacian(bumpy(4))
    w = sp.block_diag([w1, w1]).tocsr()
    m = np.concatenate([m1, m1]) / (2 * m1.sum())
    ev, phi = eigenbasis(w, m, 40)
    ev_one, _ = eigenbasis(w1, m1 / (2 * m1.sum()), 20, method="arpack")
    assert np.abs(ev[:2]).max() < 1e-8 * ev[-1]  # two components: two zero eigenvalues
    np.testing.assert_allclose(ev[2::2], ev_one[1:], rtol=1e-8)  # every eigenvalue twice
    np.testing.assert_allclose(ev[3::2], ev_one[1:], rtol=1e-8)
    assert np.abs(phi.T @ (m[:, None] * phi) - np.eye(40)).max() < 1e-10


def test_a_missed_eigenvalue_is_caught_by_the_inertia_count(monkeypatch):
    """Fault injection: a slice that loses one eigenpair must not go unnoticed."""
    import lscnn.eigen as eig

    shape = bumpy(4)
    w, mass, _ = laplacian(shape)
    m = mass / mass.sum()
    real = eig._lanczos_slice

    def lossy(*args, **kwargs):
        lam, vec = real(*args, **kwargs)
        return lam[1:], vec[1:]  # eigenvectors are rows

    monkeypatch.setattr(eig, "_lanczos_slice", lossy)
    with pytest.raises(EigensolverError, match="inertia"):
        eigenbasis(w, m, 100, method="sliced")
    ev, _ = eigenbasis(w, m, 100)  # auto falls back to ARPACK
    monkeypatch.setattr(eig, "_lanczos_slice", real)
    np.testing.assert_allclose(ev[1:], eigenbasis(w, m, 100)[0][1:], rtol=1e-8)


def test_sphere_multiplicities_survive_the_default_solver():
    """icosphere(4) keeps exact (icosahedral) multiplicities; the default path still
    gives l(l+1) with multiplicity 2l + 1."""
    s = icosphere(4)  # 2562 vertices: above the dense limit
    w, mass, _ = laplacian(s)  # unit sphere: mass is not normalised here
    ev, _ = eigenbasis(w, mass, 25)
    want = np.concatenate([[n * (n + 1)] * (2 * n + 1) for n in range(5)])
    np.testing.assert_allclose(ev, want, rtol=0.01, atol=1e-8)


def test_unknown_method_is_refused():
    shape = bumpy(1)
    w, mass, _ = laplacian(shape)
    with pytest.raises(ValueError, match="expected method"):
        eigenbasis(w, mass, 5, method="lobpcg")


def test_slices_solved_by_an_executor_give_the_same_basis():
    """Slices handed to an executor (threads here, processes in the service) give the
    same result: every slice is seeded (up to BLAS reduction order)."""
    from concurrent.futures import ThreadPoolExecutor

    w, mass, _ = laplacian(bumpy(4))
    m = mass / mass.sum()
    ev1, phi1 = eigenbasis(w, m, 150, method="sliced")
    with ThreadPoolExecutor(2) as pool:
        ev2, phi2 = eigenbasis(w, m, 150, method="sliced", executor=pool)
    np.testing.assert_allclose(ev2, ev1, rtol=1e-12, atol=1e-12 * ev1[-1])
    np.testing.assert_allclose(phi2, phi1, atol=1e-9)


def test_a_broken_executor_falls_back_to_solving_here():
    from concurrent.futures import ThreadPoolExecutor

    w, mass, _ = laplacian(bumpy(4))
    m = mass / mass.sum()
    pool = ThreadPoolExecutor(2)
    pool.shutdown()  # submitting now raises RuntimeError
    ev, _ = eigenbasis(w, m, 150, method="sliced", executor=pool)
    np.testing.assert_allclose(ev, eigenbasis(w, m, 150, method="sliced")[0], rtol=1e-12)


def test_a_wrong_eigenpair_is_caught_by_the_residual_check(monkeypatch):
    """Fault injection: two eigenvectors of a slice swapped keep the basis
    orthonormal and the inertia counts right; only the residual probes see it."""
    import lscnn.eigen as eig

    w, mass, _ = laplacian(bumpy(4))
    m = mass / mass.sum()
    real = eig._lanczos_slice

    def skewed(*args, **kwargs):
        lam, vec = real(*args, **kwargs)
        return lam, vec[[-1, *range(1, len(lam) - 1), 0]]

    monkeypatch.setattr(eig, "_lanczos_slice", skewed)
    with pytest.raises(EigensolverError, match="residual"):
        eigenbasis(w, m, 100, method="sliced")


def test_an_executor_that_declines_leaves_the_slices_to_the_caller(caplog):
    from concurrent.futures import ThreadPoolExecutor

    from lscnn.eigen import ExecutorBusy

    class Declining(ThreadPoolExecutor):
        def submit(self, fn, /, *args, **kwargs):
            raise ExecutorBusy("busy")

    w, mass, _ = laplacian(bumpy(4))
    m = mass / mass.sum()
    with Declining(1) as pool, caplog.at_level("WARNING", logger="lscnn.eigen"):
        ev, _ = eigenbasis(w, m, 150, method="sliced", executor=pool)
    assert not caplog.records  # declining is not a failure
    np.testing.assert_allclose(ev, eigenbasis(w, m, 150, method="sliced")[0], rtol=1e-12)


def test_a_vertex_of_tiny_mass_does_not_zero_the_spectrum():
    """A sliver's corner has a mass 1e-12 of the others' and a full row of ``W``: the
    bound below which eigenvalues count as zero must not grow with ``diag W / mass`` past
    the spectrum (a decimated scan's proxy came out with six zero eigenvalues). The
    sparse solver's path (N > DENSE_MAX_N)."""
    s = bumpy(4)
    w, mass, _ = laplacian(s, "cotangent")
    assert s.n_vertices > DENSE_MAX_N
    mass = mass / mass.sum()
    ref, _ = eigenbasis(w, mass, 12)
    tiny = mass.copy()
    tiny[0] *= 1e-12
    evals, _ = eigenbasis(w, tiny, 12)
    assert evals[0] == 0.0 and evals[1] > 0.5 * ref[1]
    np.testing.assert_allclose(evals[1:], ref[1:], rtol=0.05)
