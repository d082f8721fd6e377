"""The windowed Fourier transform: eq. 15 by brute force, eq. 19, Cases I–III."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import bumpy

from lscnn.descriptors import gps, hks, hks_times, wks, wks_energies
from lscnn.eigen import eigenbasis
from lscnn.laplacian import laplacian
from lscnn.wft import gaussian_window, wft

K = 40


@pytest.fixture(scope="module")
def spec():
    """162-vertex bumpy sphere, unit area, eigenbasis kept in float64 so that
    the identities below hold to ~1e-10."""
    w, mass, _ = laplacian(bumpy(2))
    a = mass / mass.sum()
    ev, phi = eigenbasis(w, a, K)
    return ev, phi, a


def test_matches_atoms_of_eq14_by_brute_force(spec):
    """(Sf)_{x,k} = <f, g_{x,k}> with g_{x,k}(y) = φ_k(y) Σ_l ĝ_l φ_l(x) φ_l(y)."""
    _ev, phi, a = spec
    rng = np.random.default_rng(0)
    f = rng.normal(size=(len(a), 3))
    g_hat = rng.uniform(size=(3, K))
    got = wft(f, phi, a, g_hat, magnitude=False)
    for p in range(3):
        window = phi @ (g_hat[p][:, None] * phi.T)  # (x, y): Σ_l ĝ_l φ_l(x) φ_l(y)
        for k in (0, 1, 7, K - 1):
            atoms = window * phi[:, k][None, :]  # row x: g_{x,k}(y)
            expect = atoms @ (a * f[:, p])
            np.testing.assert_allclose(got[:, p, k], expect, rtol=1e-10, atol=1e-12)


def test_matrix_form_eq19(spec):
    """S f = (f ⊡ Φ)ᵀ A Φ (ĝ ⊡ Φᵀ), a K × N matrix."""
    ev, phi, a = spec
    f = np.random.default_rng(1).normal(size=len(a))
    g_hat = gaussian_window(ev, sigma=float(ev[10]))
    s_matrix = (f[:, None] * phi).T @ (a[:, None] * phi) @ (g_hat[:, None] * phi.T)
    got = wft(f, phi, a, g_hat, magnitude=False)[:, 0, :]
    np.testing.assert_allclose(got, s_matrix.T, rtol=1e-10, atol=1e-12)


def test_case_I_delta_window_is_the_fourier_transform(spec):
    _ev, phi, a = spec
    f = np.random.default_rng(2).normal(size=len(a))
    g_hat = np.zeros(K)
    g_hat[0] = 1.0
    s = wft(f, phi, a, g_hat, magnitude=False)[:, 0, :]
    f_hat = phi.T @ (a * f)
    # φ_1 is the constant 1/sqrt(area) = 1 for unit area: S_{x,k} = φ_1² f̂_k for all x
    np.testing.assert_allclose(phi[:, 0], 1.0, rtol=1e-5)
    np.testing.assert_allclose(s, phi[:, :1] ** 2 * f_hat[None, :], rtol=1e-8, atol=1e-10)
    assert np.ptp(s, axis=0).max() < 1e-5 * np.abs(f_hat).max()


def test_case_II_constant_signal_gives_gps(spec):
    ev, phi, a = spec
    g_hat = np.zeros(K)
    g_hat[1:] = ev[1:] ** -0.5
    s = wft(np.ones(len(a)), phi, a, g_hat, magnitude=False)[:, 0, :]
    np.testing.assert_allclose(s, g_hat * phi, atol=1e-9)
    np.testing.assert_allclose(s[:, 1:17], gps(ev, phi, q=16), atol=1e-9)


@pytest.mark.parametrize("kind", ["hks", "wks"])
def test_case_III_delta_signal_gives_hks_wks_at_dc(spec, kind):
    ev, phi, a = spec
    if kind == "hks":
        t = hks_times(ev, 4)
        windows = np.exp(-np.outer(t, ev))  # one window per scale: (Q, K)
        ref = hks(ev, phi, t)
    else:
        e, sigma = wks_energies(ev, 4)
        tau = np.zeros((4, K))
        log_ev = np.log(ev[1:])
        tau[:, 1:] = np.exp(-((e[:, None] - log_ev[None, :]) ** 2) / (2 * sigma**2))
        tau /= tau.sum(axis=1, keepdims=True)
        windows = tau
        ref = wks(ev, phi, e, sigma)
    points = np.array([0, 17, 99, len(a) - 1])
    for x in points:
        delta = np.zeros(len(a))
        delta[x] = 1.0 / a[x]  # <δ_x, h> = h(x)
        f = np.repeat(delta[:, None], windows.shape[0], axis=1)
        s = wft(f, phi, a, windows, points=[x], k_out=1, magnitude=False)[0, :, 0]
        # (Sδ_x)_{x,1} = φ_1(x) Σ_l ĝ_l φ_l(x)²; φ_1 = 1 on a unit-area shape
        np.testing.assert_allclose(s, phi[x, 0] * ref[x], rtol=1e-8)


def test_magnitude_is_invariant_to_eigenvector_signs(spec):
    _ev, phi, a = spec
    rng = np.random.default_rng(3)
    f = rng.normal(size=(len(a), 4))
    g_hat = rng.uniform(size=(4, K))
    flips = np.where(rng.uniform(size=K) < 0.5, -1.0, 1.0)
    ref = wft(f, phi, a, g_hat, k_out=20)
    np.testing.assert_allclose(wft(f, phi * flips, a, g_hat, k_out=20), ref, rtol=1e-10, atol=1e-14)
    signed = wft(f, phi * flips, a, g_hat, k_out=20, magnitude=False)
    np.testing.assert_allclose(
        signed, wft(f, phi, a, g_hat, k_out=20, magnitude=False) * flips[:20], atol=1e-12
    )


def test_subset_kout_and_validation(spec):
    _ev, phi, a = spec
    f = np.random.default_rng(4).normal(size=(len(a), 2))
    g_hat = np.ones(K)
    full = wft(f, phi, a, g_hat)
    assert full.shape == (len(a), 2, K)
    pts = np.array([5, 3, 100])
    np.testing.assert_allclose(wft(f, phi, a, g_hat, points=pts, k_out=7), full[pts, :, :7])
    with pytest.raises(ValueError, match="k_out"):
        wft(f, phi, a, g_hat, k_out=K + 1)
    with pytest.raises(ValueError, match="windows"):
        wft(f, phi, a, np.ones((3, K)))
    with pytest.raises(ValueError, match="expected f"):
        wft(f[:-1], phi, a, g_hat)
    with pytest.raises(ValueError, match="mass"):
        wft(f, phi, a[:-1], g_hat)
