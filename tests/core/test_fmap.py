"""Functional maps: fit, orientation operators, ZoomOut, point maps."""

from __future__ import annotations

import logging
from types import SimpleNamespace

import numpy as np
import pytest
import trimesh
from conftest import (
    bumpy,
    mirror_symmetric,
    needs_data,
    permuted,
    random_rotation,
    reflected,
    reflection_permutation,
)

from lscnn import fmap
from lscnn.descriptors import wks
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, SpectralShape

ST = SpectralSettings(k=40)


def spectral(shape: Shape, k: int = 40) -> SpectralShape:
    return SpectralShape(shape, SpectralSettings(k=k))


def desc(spec: SpectralShape) -> np.ndarray:
    return wks(spec.evals, spec.evecs, q=40)[:, ::2]


@pytest.fixture(scope="module")
def bumpy_spec() -> SpectralShape:
    return spectral(bumpy(3))


@pytest.fixture(scope="module")
def symmetric_pair():
    s = mirror_symmetric()
    copy, gt = permuted(s, seed=5)
    return spectral(s), spectral(copy), gt, gt[reflection_permutation(s)]


# ----------------------------------------------------------------------------- exact cases


@pytest.mark.parametrize("orientation", [True, False])
def test_permuted_copy_recovers_the_permutation(bumpy_spec, orientation):
    copy, gt_12 = permuted(bumpy_spec.shape)
    spec2 = spectral(copy)
    p2p_12 = fmap.fmap_correspondence(
        bumpy_spec, desc(bumpy_spec), spec2, desc(spec2),
        k_init=20, k_final=40, orientation=orientation,
    )  # fmt: skip
    assert p2p_12.shape == (bumpy_spec.shape.n_vertices,)
    assert np.mean(p2p_12 == gt_12) > 0.99


def test_identity_map_round_trip(bumpy_spec):
    n, k = bumpy_spec.shape.n_vertices, 30
    c = fmap.fmap_from_p2p(np.arange(n), bumpy_spec.evecs, bumpy_spec.evecs, bumpy_spec.mass, k)
    np.testing.assert_allclose(c, np.eye(k), atol=1e-5)
    np.testing.assert_array_equal(
        fmap.p2p_from_fmap(np.eye(k), bumpy_spec.evecs, bumpy_spec.evecs), np.arange(n)
    )


def test_direction_conventions(bumpy_spec):
    """C_12 maps coefficients on 1 to 2; p2p_from_fmap(C_12) is p2p_21."""
    small = spectral(bumpy(2, seed=4), k=30)  # 162 vertices: a non-square correspondence
    n1, n2 = bumpy_spec.shape.n_vertices, small.shape.n_vertices
    d1, d2 = desc(bumpy_spec), desc(small)
    c_12 = fmap.fit_functional_map(
        bumpy_spec.evals, bumpy_spec.evecs, bumpy_spec.mass, d1,
        small.evals, small.evecs, small.mass, d2, k=20,
    )  # fmt: skip
    p2p_21 = fmap.p2p_from_fmap(c_12, bumpy_spec.evecs, small.evecs)
    assert p2p_21.shape == (n2,) and p2p_21.max() < n1
    assert fmap.fmap_from_p2p(p2p_21, bumpy_spec.evecs, small.evecs, small.mass, 20).shape == (
        20,
        20,
    )
    # k_final (default 100) is clamped to the 30 eigenpairs of the smaller spectrum
    p2p_12 = fmap.fmap_correspondence(bumpy_spec, d1, small, d2, k_init=20)
    assert p2p_12.shape == (n1,) and p2p_12.max() < n2
    assert fmap.nn_correspondence(d1, d2).shape == (n1,)


# ----------------------------------------------------------------------------- orientation


def test_orientation_operators_are_antisymmetric_and_scale_free(bumpy_spec):
    s, d = bumpy_spec.shape, desc(bumpy_spec)
    ops = fmap.orientation_operators(s.vertices, s.faces, bumpy_spec.evecs, d, 15)
    assert ops.shape == (d.shape[1], 15, 15)
    scale = np.abs(ops).max()
    assert scale > 0
    # ∫ φ_a <n × ∇f, ∇φ_b> = -∫ φ_b <n × ∇f, ∇φ_a> on a closed surface, exactly so discretely
    np.testing.assert_allclose(ops, -ops.transpose(0, 2, 1), atol=1e-10 * scale)
    scaled = fmap.orientation_operators(3.0 * s.vertices, s.faces, bumpy_spec.evecs, d, 15)
    np.testing.assert_allclose(scaled, ops, atol=1e-10 * scale)
    sub = fmap.orientation_operators(s.vertices, s.faces, bumpy_spec.evecs, d, 8)
    np.testing.assert_allclose(sub, ops[:, :8, :8], atol=1e-12 * scale)


def test_orientation_operators_are_per_channel_and_can_be_passed_in(bumpy_spec):
    """The operators of a subset of channels are those rows of the operators of all
    channels, and a map fitted with operators passed in is the one fitted without."""
    sh = bumpy_spec.shape
    d = desc(bumpy_spec)
    ops = fmap.orientation_operators(sh.vertices, sh.faces, bumpy_spec.evecs, d, 20)
    part = fmap.orientation_operators(sh.vertices, sh.faces, bumpy_spec.evecs, d[:, 3:9], 20)
    np.testing.assert_allclose(part, ops[3:9], rtol=1e-10, atol=1e-12 * np.abs(ops).max())
    copy, _ = permuted(sh)
    spec2 = spectral(copy)
    d2 = desc(spec2)
    ops2 = fmap.orientation_operators(copy.vertices, copy.faces, spec2.evecs, d2, 20)
    kw = dict(k_init=20, k_final=40)
    computed = fmap.fmap_correspondence(bumpy_spec, d, spec2, d2, **kw)
    given = fmap.fmap_correspondence(bumpy_spec, d, spec2, d2, orient_ops=(ops, ops2), **kw)
    np.testing.assert_array_equal(given, computed)


def test_orientation_operators_flip_sign_under_reflection(bumpy_spec):
    s = bumpy_spec.shape
    mirror = spectral(reflected(s))  # same intrinsic geometry: same eigenbasis
    np.testing.assert_allclose(mirror.evals, bumpy_spec.evals, rtol=1e-4, atol=1e-6)
    ops = fmap.orientation_operators(s.vertices, s.faces, bumpy_spec.evecs, desc(bumpy_spec), 15)
    m = mirror.shape
    ops_m = fmap.orientation_operators(m.vertices, m.faces, mirror.evecs, desc(mirror), 15)
    scale = np.abs(ops).max()
    np.testing.assert_allclose(ops_m, -ops, atol=1e-3 * scale)
    # reflecting without reversing the winding also flips the normals: no sign change
    k = reflected(s, keep_winding=True)
    ops_k = fmap.orientation_operators(k.vertices, k.faces, mirror.evecs, desc(mirror), 15)
    np.testing.assert_allclose(ops_k, ops, atol=1e-3 * scale)


def test_orientation_term_tells_a_map_from_its_mirror_image(symmetric_pair):
    spec1, spec2, gt_direct, gt_mirror = symmetric_pair
    assert np.mean(gt_direct == gt_mirror) < 0.1
    d1, d2 = desc(spec1), desc(spec2)
    k = 20
    # the functional maps C_21 of the direct and of the mirrored point map
    c_direct = fmap.fmap_from_p2p(gt_direct, spec2.evecs, spec1.evecs, spec1.mass, k)
    c_mirror = fmap.fmap_from_p2p(gt_mirror, spec2.evecs, spec1.evecs, spec1.mass, k)
    ops = tuple(
        fmap.orientation_operators(s.shape.vertices, s.shape.faces, s.evecs, d, k)
        for s, d in ((spec2, d2), (spec1, d1))
    )
    args = (spec2.evals, spec2.evecs, spec2.mass, d2, spec1.evals, spec1.evecs, spec1.mass, d1)
    e_direct = fmap.functional_map_energy(c_direct, *args, orient_ops=ops)
    e_mirror = fmap.functional_map_energy(c_mirror, *args, orient_ops=ops)
    intrinsic = ("desc", "lap", "mult", "orth")
    # intrinsic terms cannot tell them apart ...
    for term in intrinsic:
        assert e_mirror[term] == pytest.approx(e_direct[term], rel=0.05, abs=1e-6)
    # ... the orientation term can, and its reversed form prefers the mirror image
    assert e_mirror["orient"] > 100 * e_direct["orient"]
    e_rev = fmap.functional_map_energy(c_mirror, *args, orient_ops=ops, orient_reversing=True)
    assert e_rev["orient"] < e_mirror["orient"] / 100

    def accuracy(p2p, gt):
        return np.mean(p2p == gt)

    common = {"k_init": k, "k_final": 40}
    direct = fmap.fmap_correspondence(spec1, d1, spec2, d2, **common)
    assert accuracy(direct, gt_direct) > 0.95
    mirror = fmap.fmap_correspondence(spec1, d1, spec2, d2, orient_reversing=True, **common)
    assert accuracy(mirror, gt_mirror) > 0.95


# ----------------------------------------------------------------------------- fit and ZoomOut


def test_fit_is_a_minimum_of_the_energy(bumpy_spec, monkeypatch):
    s = bumpy_spec.shape
    d1 = desc(bumpy_spec)
    rng = np.random.default_rng(0)
    d2 = d1 * (1 + 0.05 * rng.normal(size=d1.shape))
    k = 12
    ops = fmap.orientation_operators(s.vertices, s.faces, bumpy_spec.evecs, d1, k)
    ops2 = fmap.orientation_operators(s.vertices, s.faces, bumpy_spec.evecs, d2, k)
    sp = (bumpy_spec.evals, bumpy_spec.evecs, bumpy_spec.mass)
    args = (*sp, d1, *sp, d2)
    for kw in ({"w_orth": 0.0}, {"w_orth": 0.0, "orient_ops": (ops, ops2)}, {}):
        kwargs = {"orient_ops": (ops, ops2)} | kw
        c = fmap.fit_functional_map(*args, k=k, **kwargs)
        e0 = fmap.functional_map_energy(c, *args, **kwargs)["total"]
        for _ in range(10):
            dc = 1e-3 * rng.normal(size=c.shape)
            assert fmap.functional_map_energy(c + dc, *args, **kwargs)["total"] >= e0 - 1e-12
    # the conjugate-gradient path (large k) solves the same system
    kwargs = {"orient_ops": (ops, ops2), "w_orth": 0.0}
    dense = fmap.fit_functional_map(*args, k=k, **kwargs)
    monkeypatch.setattr("lscnn.fmap.fit.DENSE_SOLVE_MAX_K", 0)
    np.testing.assert_allclose(fmap.fit_functional_map(*args, k=k, **kwargs), dense, atol=1e-6)


def test_zoomout_does_not_increase_the_error_on_a_near_isometric_pair(bumpy_spec):
    s = bumpy_spec.shape
    v = s.vertices
    bent = v + 0.05 * np.stack([np.sin(2 * v[:, 1]), np.zeros(len(v)), np.cos(2 * v[:, 0])], 1)
    copy, gt_12 = permuted(Shape(bent, s.faces), seed=7)
    spec2 = spectral(copy)
    d1, d2 = desc(bumpy_spec), desc(spec2)
    area = float(trimesh.Trimesh(copy.vertices, copy.faces, process=False).area)

    def error(p2p_12):
        return np.mean(np.linalg.norm(copy.vertices[p2p_12] - copy.vertices[gt_12], axis=1))

    c_21 = fmap.fit_functional_map(
        spec2.evals, spec2.evecs, spec2.mass, d2,
        bumpy_spec.evals, bumpy_spec.evecs, bumpy_spec.mass, d1, k=10,
    )  # fmt: skip
    before = error(fmap.p2p_from_fmap(c_21, spec2.evecs, bumpy_spec.evecs))
    for kw in ({}, {"orthogonal": True}, {"n_samples": 300, "step": 5}):
        c, p2p_12 = fmap.zoomout(c_21, spec2.evecs, bumpy_spec.evecs, bumpy_spec.mass, 40, **kw)
        assert c.shape == (40, 40)
        after = error(p2p_12)
        assert after <= before
        assert after < 0.02 * np.sqrt(area)


def test_zoomout_from_a_point_map_repairs_scattered_errors(bumpy_spec):
    """A permuted copy's true map with 15% of its entries sent to random vertices: ZoomOut
    started from that point map recovers the permutation, on any number of threads."""
    copy, gt_12 = permuted(bumpy_spec.shape, seed=3)
    spec2 = spectral(copy)
    rng = np.random.default_rng(0)
    noisy = gt_12.copy()
    wrong = rng.random(len(noisy)) < 0.15
    noisy[wrong] = rng.integers(0, copy.n_vertices, int(wrong.sum()))
    assert np.mean(noisy == gt_12) < 0.9
    # p2p_12 is the map "p2p_21" of the zoomout whose shape 2 is our shape 1
    runs = [
        fmap.zoomout_p2p(
            noisy,
            spec2.evecs,
            bumpy_spec.evecs,
            bumpy_spec.mass,
            10,
            40,
            step=5,
            orthogonal=True,
            workers=workers,
        )
        for workers in (1, 2)
    ]
    assert np.mean(runs[0] == gt_12) > 0.99
    np.testing.assert_array_equal(runs[0], runs[1])


@pytest.mark.parametrize("dim", [3, 60])
def test_nearest_neighbours_do_not_depend_on_the_threads(dim):
    from lscnn.fmap.pointmap import _nearest

    rng = np.random.default_rng(dim)
    points, queries = rng.normal(size=(3000, dim)), rng.normal(size=(5000, dim))
    one = _nearest(queries, points)
    np.testing.assert_array_equal(one, _nearest(queries, points, workers=2))
    sq = ((queries[:50, None, :] - points[None, :, :]) ** 2).sum(-1)
    np.testing.assert_array_equal(one[:50], sq.argmin(axis=1))


def test_point_clouds_skip_the_orientation_term(bumpy_spec, caplog):
    copy, gt_12 = permuted(bumpy_spec.shape)
    spec2 = spectral(copy)
    # bare spectra: no faces to build orientation operators from
    bare1 = SimpleNamespace(evals=bumpy_spec.evals, evecs=bumpy_spec.evecs, mass=bumpy_spec.mass)
    bare2 = SimpleNamespace(evals=spec2.evals, evecs=spec2.evecs, mass=spec2.mass)
    with caplog.at_level(logging.INFO, logger="lscnn.fmap"):
        p2p = fmap.fmap_correspondence(
            bare1, desc(bumpy_spec), bare2, desc(spec2), k_init=20, k_final=40
        )
    assert "skipping the orientation term" in caplog.text
    assert np.mean(p2p == gt_12) > 0.99


def test_nn_correspondence(bumpy_spec):
    d = desc(bumpy_spec)
    np.testing.assert_array_equal(fmap.nn_correspondence(d, d), np.arange(len(d)))
    m = bumpy_spec.mass
    np.testing.assert_array_equal(
        fmap.nn_correspondence(d, 3.0 * d, mass1=m, mass2=m), np.arange(len(d))
    )


# ----------------------------------------------------------------------------- validation


def test_input_validation(bumpy_spec):
    e, v, m = bumpy_spec.evals, bumpy_spec.evecs, bumpy_spec.mass
    d = desc(bumpy_spec)
    s = bumpy_spec.shape
    with pytest.raises(ValueError, match="same number of descriptors"):
        fmap.fit_functional_map(e, v, m, d, e, v, m, d[:, :3])
    with pytest.raises(ValueError, match="k <= K"):
        fmap.fit_functional_map(e, v, m, d, e, v, m, d, k=41)
    with pytest.raises(ValueError, match="positive int"):
        fmap.fit_functional_map(e, v, m, d, e, v, m, d, k=0)
    with pytest.raises(ValueError, match="w_lap >= 0"):
        fmap.fit_functional_map(e, v, m, d, e, v, m, d, w_lap=-1.0)
    with pytest.raises(ValueError, match="mass1 of shape"):
        fmap.fit_functional_map(e, v, m[:-1], d, e, v, m, d)
    with pytest.raises(ValueError, match="desc"):
        fmap.fit_functional_map(e, v, m, d[:-1], e, v, m, d)
    with pytest.raises(ValueError, match="finite"):
        fmap.fit_functional_map(e, v, m, np.full_like(d, np.nan), e, v, m, d)
    ops = fmap.orientation_operators(s.vertices, s.faces, v, d, 10)
    with pytest.raises(ValueError, match="k' >= k"):
        fmap.fit_functional_map(e, v, m, d, e, v, m, d, k=20, orient_ops=(ops, ops))
    with pytest.raises(ValueError, match="as many orient_ops"):
        fmap.fit_functional_map(e, v, m, d, e, v, m, d, k=10, orient_ops=(ops, ops[:2]))
    with pytest.raises(ValueError, match="square functional map"):
        fmap.p2p_from_fmap(np.zeros((3, 4)), v, v)
    with pytest.raises(ValueError, match=r"p2p_21 values in \[0, 642\)"):
        fmap.fmap_from_p2p(np.full(len(m), 642), v, v, m, 10)
    with pytest.raises(ValueError, match="p2p_21 of shape"):
        fmap.fmap_from_p2p(np.zeros(5, dtype=int), v, v, m, 10)
    with pytest.raises(ValueError, match="k_end >= k_start"):
        fmap.zoomout(np.eye(20), v, v, m, 10)
    with pytest.raises(ValueError, match="k_start <= 20"):
        fmap.zoomout(np.eye(20), v, v, m, 30, k_start=25)
    with pytest.raises(ValueError, match="faces of shape"):
        fmap.orientation_operators(s.vertices, s.faces[:, :2], v, d, 10)
    with pytest.raises(ValueError, match="face indices"):
        fmap.orientation_operators(s.vertices, s.faces + len(m), v, d, 10)
    with pytest.raises(ValueError, match="both mass1 and mass2"):
        fmap.nn_correspondence(d, d, mass1=m)
    with pytest.raises(ValueError, match="k_final >= k_init"):
        fmap.fmap_correspondence(bumpy_spec, d, bumpy_spec, d, k_init=30, k_final=20)


# ----------------------------------------------------------------------------- benchmark data


def test_faust_r_pair_geodesic_error():
    """tr_reg_080 -> tr_reg_081 (same subject): mean error well below 0.05 sqrt(area).

    Measured 0.016 (60 eigenpairs; 0.012 with 100, 0.011 with 200).
    """
    import potpourri3d as pp3d

    from lscnn.groundtruth import read_vts
    from lscnn.io import load_shape

    root = needs_data("FAUST_r")
    names = ("tr_reg_080", "tr_reg_081")
    specs = [spectral(load_shape(root / "off" / f"{n}.off"), k=60) for n in names]
    gts = [read_vts(root / "corres" / f"{n}.vts") for n in names]
    d1, d2 = (wks(s.evals, s.evecs, q=100)[:, ::5] for s in specs)
    p2p_12 = fmap.fmap_correspondence(specs[0], d1, specs[1], d2, k_final=60)
    two = specs[1]
    solver = pp3d.MeshHeatMethodDistanceSolver(
        two.shape.vertices * two.spectrum.scale, two.shape.faces
    )
    points = np.arange(0, len(gts[0]), 25)  # 200 of the 5000 template points
    err = [solver.compute_distance(int(gts[1][t]))[p2p_12[gts[0][t]]] for t in points]
    assert np.mean(err) < 0.04


def test_map_handedness_tells_a_mirror_image_from_the_map():
    """+1 for a map that keeps left on the left, also after a rigid motion and a scaling of
    the target; -1 for a mirror image (each vertex onto the vertex nearest its reflection)."""
    from scipy.spatial import cKDTree

    from lscnn.matching import map_handedness

    v = bumpy(3).vertices
    ids = np.arange(len(v))
    moved = 2.5 * v @ random_rotation(3).T + np.array([1.0, -2.0, 0.5])
    assert map_handedness(ids, v, v) == 1.0
    assert map_handedness(ids, v, moved) == 1.0
    mirror = np.asarray(cKDTree(v).query(v * np.array([-1.0, 1.0, 1.0]))[1])
    assert map_handedness(mirror, v, v) == -1.0
    assert map_handedness(mirror, v, moved) == -1.0
    assert map_handedness(np.zeros(len(v), dtype=np.int64), v, v) == 0.0


def test_map_gap_is_the_median_image_distance_over_sqrt_area():
    """Two maps whose images lie 0, 1 and 3 apart on a shape of area 4: the median gap is
    1 / 2 and the mean 2 / 3, under any rigid motion of the shape and at any scale (area
    scaling with it)."""
    x2 = np.array([[0.0, 0, 0], [1, 0, 0], [3, 0, 0], [0, 2, 0]])
    mass2 = np.ones(4)
    a, b = np.array([0, 0, 0]), np.array([0, 1, 2])
    assert fmap.map_gap(a, b, x2, mass2) == pytest.approx(0.5)
    assert fmap.map_gap(b, b, x2, mass2) == 0.0
    q, _ = np.linalg.qr(np.random.default_rng(3).normal(size=(3, 3)))
    moved = 2.5 * x2 @ q.T + np.array([4.0, -1, 7])
    assert fmap.map_gap(a, b, moved, 2.5**2 * mass2) == pytest.approx(0.5)
    # the mean: (0 + 1 + 3) / 3 over sqrt(4)
    assert fmap.map_gap(a, b, moved, 2.5**2 * mass2, statistic="mean") == pytest.approx(2 / 3)
    with pytest.raises(ValueError, match="statistic"):
        fmap.map_gap(a, b, x2, mass2, statistic="max")
    with pytest.raises(ValueError, match="other_12"):
        fmap.map_gap(a, b[:2], x2, mass2)
    with pytest.raises(ValueError, match="p2p_12"):
        fmap.map_gap(np.array([0, 0, 4]), b, x2, mass2)
    with pytest.raises(ValueError, match="positive sum"):
        fmap.map_gap(a, b, x2, np.zeros(4))
    with pytest.raises(ValueError, match="mass2 of shape"):
        fmap.map_gap(a, b, x2, np.ones(3))
