"""Orientation channels: sign flips under mirror maps, invariant to everything else."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import (
    bumpy,
    mirror_symmetric,
    needs_data,
    permuted,
    random_rotation,
    reflected,
    reflection_permutation,
)

from lscnn.errors import OrientationError
from lscnn.orientation import (
    face_gradients,
    orientation_channels,
    orientation_features,
    orientation_sign,
    winding_conflicts,
    winding_consistent,
)
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, SpectralShape

ST = SpectralSettings(k=40)


def channels(shape: Shape, scales: int = 4, smooth: int = 30) -> np.ndarray:
    spec = SpectralShape(shape, ST)
    return orientation_features(
        shape.vertices, shape.faces, spec.evals, spec.evecs, spec.mass, scales=scales, smooth=smooth
    )


@pytest.fixture(scope="module")
def bumpy_o() -> np.ndarray:
    return channels(bumpy(3))


def test_channel_count_and_unit_rms(bumpy_o):
    assert orientation_channels(4) == 6 and orientation_channels(6) == 15
    s = bumpy(3)
    spec = SpectralShape(s, ST)
    assert bumpy_o.shape == (s.n_vertices, 6)
    m = spec.mass.astype(np.float64)
    np.testing.assert_allclose(np.sqrt(m @ bumpy_o**2 / m.sum()), 1.0, rtol=1e-9)


def test_gradients_of_linear_functions_are_exact():
    s = bumpy(2)
    a = np.array([[0.3, -1.2, 2.0], [1.0, 0.5, 0.0]]).T  # two linear functions
    grad, normal, area = face_gradients(s.vertices, s.faces, s.vertices @ a)
    # the tangential part of the constant gradient, on every face
    tangential = a[None] - normal[:, :, None] * np.einsum("fx,xq->fq", normal, a)[:, None]
    np.testing.assert_allclose(grad, tangential, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(normal, axis=1), 1.0)
    assert np.all(area > 0)


@pytest.mark.parametrize("keep_winding", [False, True])
def test_the_mirror_image_negates_every_channel(bumpy_o, keep_winding):
    s = bumpy(3)
    # reflected with the winding reversed (normals outward) or kept (normals inward): a mirror
    # image either way, with its own eigenbasis
    o_m = channels(reflected(s, keep_winding=keep_winding))
    np.testing.assert_allclose(o_m, -bumpy_o, atol=2e-3)


def test_a_mirror_symmetric_shape_has_antisymmetric_channels():
    s = mirror_symmetric()
    o = channels(s)
    sigma = reflection_permutation(s)
    np.testing.assert_allclose(o[sigma], -o, atol=2e-3)
    assert np.abs(o).mean() > 0.3  # and they are not zero


def test_invariant_to_rigid_motion_scaling_reordering_and_winding(bumpy_o):
    s = bumpy(3)
    moved = Shape(2.5 * s.vertices @ random_rotation(4).T + [1.0, -3.0, 0.5], s.faces)
    np.testing.assert_allclose(channels(moved), bumpy_o, atol=2e-3)
    copy, gt = permuted(s, seed=2)
    np.testing.assert_allclose(channels(copy)[gt], bumpy_o, atol=2e-3)
    assert copy.faces is not None
    inward = Shape(copy.vertices, copy.faces[:, ::-1].copy())  # same shape, faces wound inward
    assert orientation_sign(inward.vertices, inward.faces) == -1.0
    np.testing.assert_allclose(channels(inward)[gt], bumpy_o, atol=2e-3)


def test_refinement_changes_the_channels_little():
    coarse, fine = bumpy(3), bumpy(4)  # the same surface; fine holds coarse's vertices first
    o_c, o_f = channels(coarse), channels(fine)[: coarse.n_vertices]
    corr = [np.corrcoef(o_c[:, c], o_f[:, c])[0, 1] for c in range(o_c.shape[1])]
    assert min(corr) > 0.95


def test_bad_input_is_refused():
    s = bumpy(2)
    spec = SpectralShape(s, ST)
    args = (spec.evals, spec.evecs, spec.mass)
    kw = {"scales": 4, "smooth": 30}
    with pytest.raises(OrientationError, match="point cloud"):
        orientation_features(s.vertices, None, *args, **kw)
    assert s.faces is not None
    flipped = s.faces.copy()
    flipped[0] = flipped[0, ::-1]
    assert winding_consistent(s.faces) and not winding_consistent(flipped)
    # a duplicated face makes its edges non-manifold: not a winding conflict
    assert winding_consistent(np.vstack([s.faces, s.faces[:1]]))
    # the conflicts are the flipped face and its three neighbours, nothing else
    conflict = winding_conflicts(flipped)
    corner_sets = [set(face) for face in s.faces.tolist()]
    neighbours = {k for k, c in enumerate(corner_sets) if len(c & corner_sets[0]) == 2}
    assert set(np.flatnonzero(conflict).tolist()) == {0} | neighbours and len(neighbours) == 3
    assert not winding_conflicts(s.faces).any()
    with pytest.raises(OrientationError, match="consistently wound"):
        orientation_features(s.vertices, flipped, *args, **kw)
    with pytest.raises(ValueError, match="scales >= 2"):
        orientation_features(s.vertices, s.faces, *args, scales=1)
    with pytest.raises(ValueError, match="smooth <= K"):
        orientation_features(s.vertices, s.faces, *args, smooth=41)
    with pytest.raises(ValueError, match="expected evecs"):
        orientation_features(s.vertices, s.faces, spec.evals, spec.evecs[:-1], spec.mass, **kw)


def test_faust_left_and_right_get_opposite_signs_in_every_pose():
    """On real scans: antisymmetric under the body's mirror map, and the same field in other
    poses, other subjects and after remeshing (FAUST_r)."""
    needs_data("FAUST")
    needs_data("FAUST_r")
    from lscnn.training.data import load_items, split

    items = load_items(
        split("faust", "test")[:2] + split("faust_r", "test")[:1], SpectralSettings()
    )
    feats = [
        orientation_features(
            it.shape.vertices,
            it.shape.faces,
            it.spectrum.evals,
            it.spectrum.evecs,
            it.spectrum.mass,
        )
        for it in items
    ]

    def corr(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.mean([np.corrcoef(a[:, c], b[:, c])[0, 1] for c in range(a.shape[1])]))

    for it, o in zip(items, feats, strict=True):
        assert it.t2v_sym is not None
        assert corr(o[it.t2v], o[it.t2v_sym]) < -0.8
    on_template = [o[it.t2v] for it, o in zip(items, feats, strict=True)]
    assert corr(on_template[0], on_template[1]) > 0.75  # tr_reg_080 / 081: other pose
    assert corr(on_template[0], on_template[2]) > 0.9  # tr_reg_080 remeshed
