"""Facts about the discrete operators: symmetry, PSD, row sums, mass, spectra."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse.linalg as spla
import trimesh
from conftest import bumpy, icosphere

from lscnn.eigen import eigenbasis
from lscnn.laplacian import (
    cotangent_laplacian,
    geodesic_diameter,
    is_clean_manifold,
    laplacian,
    normalization_factor,
)
from lscnn.shape import Shape, face_areas
from lscnn.spectrum import SpectralSettings, compute_spectrum


def _operators(shape: Shape):
    pc = Shape(shape.vertices, None)
    yield (
        "cotangent",
        laplacian(shape, "cotangent"),
        float(face_areas(shape.vertices, shape.faces).sum()),
    )
    yield (
        "robust-mesh",
        laplacian(shape, "robust"),
        float(face_areas(shape.vertices, shape.faces).sum()),
    )
    yield "robust-pc", laplacian(pc, "robust"), None
    yield "graph", laplacian(pc, "graph"), None


@pytest.mark.parametrize("seed", [0, 1])
def test_operator_is_symmetric_psd_with_zero_row_sums(seed):
    shape = bumpy(3, seed)
    for name, (w, mass, _), area in _operators(shape):
        dense = w.toarray()
        scale = np.abs(dense).max()
        np.testing.assert_allclose(dense, dense.T, atol=1e-12 * scale, err_msg=name)
        np.testing.assert_allclose(dense.sum(axis=1), 0.0, atol=1e-10 * scale, err_msg=name)
        smallest = np.linalg.eigvalsh(dense)[0]
        assert smallest > -1e-9 * scale, (name, smallest)
        assert np.all(mass > 0), name
        if area is not None:
            # lumped mass sums to the surface area (the robust one up to mollification)
            assert abs(mass.sum() - area) < 1e-6 * area, (name, mass.sum(), area)


def test_cotangent_matches_textbook_weights_on_a_single_triangle_pair():
    # two right isoceles triangles forming a unit square: diagonal edge has
    # two 90° opposite angles (cot 0), the sides one 45° angle each (cot 1)
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    w, mass = cotangent_laplacian(v, f)
    assert w[0, 2] == pytest.approx(0.0, abs=1e-15)
    assert w[0, 1] == pytest.approx(-0.5)
    assert w[1, 2] == pytest.approx(-0.5)
    np.testing.assert_allclose(mass, [1 / 3, 1 / 6, 1 / 3, 1 / 6])


def _groups(evals, lmax):
    out, start = [], 0
    for ell in range(lmax + 1):
        mult = 2 * ell + 1
        out.append((ell, evals[start : start + mult]))
        start += mult
    return out


def test_unit_sphere_spectrum_cotangent():
    """Icosphere with 4 subdivisions (2562 vertices), cotangent operator, no
    normalisation: the first 25 eigenvalues are l(l+1) with multiplicity 2l+1
    for l <= 4 within 1% relative error (measured: 0.65% at l = 4), and the
    gap to the next multiplet is clear."""
    spec = compute_spectrum(
        icosphere(4).vertices, icosphere(4).faces, SpectralSettings(k=30, normalization="none")
    )
    ev = spec.evals.astype(np.float64)
    assert abs(ev[0]) < 1e-6
    for ell, group in _groups(ev, 4)[1:]:
        exact = ell * (ell + 1)
        np.testing.assert_allclose(group, exact, rtol=0.01, err_msg=f"l={ell}")
    # multiplicity: the next eigenvalue belongs to l = 5 (30), not to l = 4
    assert ev[25] > 25.0


def test_unit_sphere_spectrum_point_cloud_operators():
    """Points sampled evenly on the unit sphere (3000 points), no
    normalisation: robust point-cloud Laplacian within 5% for l <= 4 (measured 3.4% low); the k-NN
    graph Laplacian within 15% for l <= 3 (measured 8-13% low)."""
    pts, _ = trimesh.sample.sample_surface_even(trimesh.creation.icosphere(5), 3000, seed=1)
    pc = np.asarray(pts, dtype=np.float64)
    pc /= np.linalg.norm(pc, axis=1, keepdims=True)
    for op, lmax, rtol in (("robust", 4, 0.05), ("graph", 3, 0.15)):
        spec = compute_spectrum(pc, None, SpectralSettings(k=26, operator=op, normalization="none"))
        ev = spec.evals.astype(np.float64)
        for ell, group in _groups(ev, lmax)[1:]:
            np.testing.assert_allclose(group, ell * (ell + 1), rtol=rtol, err_msg=f"{op} l={ell}")


def test_area_normalisation_makes_eigenvalues_scale_free():
    shape = bumpy(3)
    base = compute_spectrum(shape.vertices, shape.faces, SpectralSettings(k=20))
    big = compute_spectrum(shape.vertices * 7.5, shape.faces, SpectralSettings(k=20))
    assert base.mass.sum() == pytest.approx(1.0, rel=1e-6)
    np.testing.assert_allclose(big.evals[1:], base.evals[1:], rtol=1e-5)
    raw = compute_spectrum(
        shape.vertices, shape.faces, SpectralSettings(k=20, normalization="none")
    )
    raw_big = compute_spectrum(
        shape.vertices * 7.5, shape.faces, SpectralSettings(k=20, normalization="none")
    )
    np.testing.assert_allclose(raw_big.evals[1:] * 7.5**2, raw.evals[1:], rtol=1e-5)


def test_diameter_normalisation():
    # unit sphere: geodesic diameter pi (edge paths overestimate by a few %)
    s = icosphere(4)
    d = geodesic_diameter(s)
    assert np.pi * 0.99 < d < np.pi * 1.06
    _w, mass, _ = laplacian(s)
    c = normalization_factor(s, mass, "diameter")
    assert c == pytest.approx(1.0 / d**2)
    a = compute_spectrum(s.vertices, s.faces, SpectralSettings(k=10, normalization="diameter"))
    b = compute_spectrum(s.vertices * 3, s.faces, SpectralSettings(k=10, normalization="diameter"))
    np.testing.assert_allclose(a.evals[1:], b.evals[1:], rtol=1e-5)
    np.testing.assert_allclose(a.evals[1:4], 2.0 * d**2, rtol=0.02)


def test_auto_operator_choice():
    s = icosphere(2)
    assert laplacian(s)[2] == "cotangent"
    assert laplacian(Shape(s.vertices, None))[2] == "robust"
    # a fin glued to an edge makes that edge non-manifold
    extra = np.vstack([s.vertices, [[3.0, 0.0, 0.0]]])
    e = s.faces[0]
    nm = Shape(extra, np.vstack([s.faces, [[e[0], e[1], len(s.vertices)]]]))
    assert not is_clean_manifold(nm.vertices, nm.faces)
    assert laplacian(nm)[2] == "robust"
    with pytest.raises(ValueError, match="edge-manifold"):
        laplacian(nm, "cotangent")
    with pytest.raises(ValueError, match="point cloud"):
        laplacian(Shape(s.vertices, None), "cotangent")
    with pytest.raises(ValueError, match="operator"):
        laplacian(s, "magic")  # type: ignore[arg-type]


def test_isolated_vertex_gets_zero_mass_zero_rows_and_no_spurious_eigenvalue():
    s = icosphere(3)
    v = np.vstack([s.vertices, [[5.0, 5.0, 5.0]]])
    ref = compute_spectrum(s.vertices, s.faces, SpectralSettings(k=20))
    for op in ("cotangent", "robust"):
        spec = compute_spectrum(v, s.faces, SpectralSettings(k=20, operator=op))
        assert spec.mass[-1] == 0.0
        assert np.all(spec.evecs[-1] == 0.0)
        # only one zero eigenvalue: the isolated vertex adds no component
        assert spec.evals[1] > 1.0
        np.testing.assert_allclose(spec.evals, ref.evals, rtol=2e-3, atol=1e-4)


def test_two_components_give_two_zero_eigenvalues():
    a, b = icosphere(3), icosphere(3)
    v = np.vstack([a.vertices, b.vertices + np.array([4.0, 0.0, 0.0])])
    f = np.vstack([a.faces, b.faces + len(a.vertices)])
    spec = compute_spectrum(v, f, SpectralSettings(k=12))
    ev = spec.evals.astype(np.float64)
    assert ev[1] < 1e-4 * ev[2]
    phi = spec.evecs[:, :2].astype(np.float64)
    # the null space is spanned by the two component indicators
    ind = np.zeros((len(v), 2))
    ind[: len(a.vertices), 0] = 1
    ind[len(a.vertices) :, 1] = 1
    resid = phi - ind @ np.linalg.lstsq(ind, phi, rcond=None)[0]
    assert np.abs(resid).max() < 1e-4


def test_duplicate_vertices_and_zero_area_faces_do_not_crash():
    s = icosphere(3)
    n = len(s.vertices)
    v = np.vstack([s.vertices, s.vertices[:10]])  # duplicates, unreferenced
    f = np.vstack([s.faces, [[0, 1, n], [n, n + 1, n + 2]]])  # zero-area faces on duplicates
    spec = compute_spectrum(v, f, SpectralSettings(k=20))
    assert spec.operator == "robust"
    assert np.all(np.isfinite(spec.evecs))
    pc = compute_spectrum(v, None, SpectralSettings(k=20))
    assert np.all(np.isfinite(pc.evecs))
    assert pc.evals[1] > 1.0
    # sparse solver on the cotangent operator agrees with the dense one
    w, mass, _ = laplacian(s)
    ev, _ = spla.eigsh(w, 6, sp_diag(mass), sigma=-0.01)
    np.testing.assert_allclose(np.sort(ev), eigenbasis(w, mass, 6)[0], rtol=1e-8, atol=1e-9)


def sp_diag(x):
    import scipy.sparse as sp

    return sp.diags(x)


def test_vertex_areas_give_each_corner_a_third_of_its_triangles():
    from lscnn.shape import vertex_areas

    v = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [5, 5, 5]])
    f = np.array([[0, 1, 2], [1, 3, 2]])
    got = vertex_areas(v, f)
    np.testing.assert_allclose(got, [1 / 6, 1 / 3, 1 / 3, 1 / 6, 0.0])
    assert got.sum() == pytest.approx(face_areas(v, f).sum())
