"""benchmarks/window_extent.py: the atom-size measure against facts on the sphere."""

from __future__ import annotations

import numpy as np
from conftest import icosphere

from benchmarks.window_extent import energy_radii
from lscnn.eigen import eigenbasis
from lscnn.laplacian import laplacian
from lscnn.wft import gaussian_window

K = 100


def _unit_sphere():
    s = icosphere(3)
    w, mass, _ = laplacian(s)
    scale = 1.0 / np.sqrt(mass.sum())
    a = mass * scale**2  # unit area: eigenvalues scale by 1 / area
    ev, phi = eigenbasis(w, a, K)
    return s.vertices * scale, ev, phi, a


def test_case_I_window_spreads_uniformly_over_the_sphere():
    """ĝ = δ_{l,1}: the atom is the constant φ_1 (Case I), its energy is the area,
    and half the area of a sphere of radius R lies within the chord R√2."""
    v, _, phi, a = _unit_sphere()
    g_hat = np.zeros(K)
    g_hat[0] = 1.0
    r = energy_radii(v, phi, a, g_hat, np.arange(0, len(v), 37), levels=(0.5,))
    radius = 1.0 / np.sqrt(4.0 * np.pi)
    np.testing.assert_allclose(r[:, 0], radius * np.sqrt(2.0), atol=0.03)


def test_wider_spectral_window_gives_a_smaller_atom():
    v, ev, phi, a = _unit_sphere()
    centres = np.arange(0, len(v), 23)
    r50 = [
        np.median(energy_radii(v, phi, a, gaussian_window(ev, s), centres, levels=(0.5,)))
        for s in (50.0, 200.0, 800.0)
    ]
    assert r50[0] > r50[1] > r50[2]
