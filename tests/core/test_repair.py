"""The landmark repair of point maps (``lscnn.fmap.repair``) against facts."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import bumpy, permuted

from lscnn import fmap
from lscnn.shape import face_areas
from lscnn.spectrum import SpectralSettings, SpectralShape


@pytest.fixture(scope="module")
def pair():
    """A bumpy ellipsoid (no symmetry), a permuted copy and the true map ``gt_12``."""
    s = bumpy(3)
    copy, gt_12 = permuted(s, seed=4)
    st = SpectralSettings(k=60)
    return SpectralShape(s, st), SpectralShape(copy, st), gt_12


def test_the_embedding_gives_biharmonic_distances(pair):
    spec, _, _ = pair
    emb = fmap.biharmonic_embedding(spec.evals, spec.evecs, 60)
    assert emb.shape == (spec.shape.n_vertices, 59)  # the zero eigenvalue carries no distance
    lam, phi = np.asarray(spec.evals[1:60], float), np.asarray(spec.evecs[:, 1:60], float)
    i, j = 5, 400
    want = np.sqrt(np.sum((phi[i] - phi[j]) ** 2 / lam**2))
    assert np.linalg.norm(emb[i] - emb[j]) == pytest.approx(want, rel=1e-9)


def test_farthest_points_start_far_out_and_spread():
    line = np.linspace(0.0, 10.0, 11)[:, None]
    idx = fmap.farthest_points(line, 3)
    assert idx.tolist() == [0, 10, 5]
    assert len(set(fmap.farthest_points(line, 50).tolist())) == 11  # clamped to N, distinct
    with pytest.raises(ValueError, match="shape"):
        fmap.farthest_points(np.zeros(4), 2)


def test_a_correct_map_is_left_alone(pair):
    spec1, spec2, gt_12 = pair
    out, again = fmap.repair_by_landmarks(gt_12, spec1.evals, spec1.evecs, spec2.evals, spec2.evecs)
    assert not again.any()
    np.testing.assert_array_equal(out, gt_12)


def test_a_region_sent_to_the_far_side_is_matched_again(pair):
    """The true map with a cap of 8% of the vertices sent to the antipodal side: the cap
    is found and matched again near its true image; the rest keeps its map."""
    spec1, spec2, gt_12 = pair
    v1, v2 = spec1.shape.vertices, spec2.shape.vertices
    centre = v1[np.argmax(v1[:, 0])]
    dist = np.linalg.norm(v1 - centre, axis=1)
    cap = dist <= np.quantile(dist, 0.08)
    wrong = gt_12.copy()
    # each cap vertex goes to the target vertex nearest its point reflection
    refl = -v1[cap]
    wrong[cap] = np.argmin(((v2[None, :, :] - refl[:, None, :]) ** 2).sum(-1), axis=1)
    scale = np.sqrt(face_areas(v2, spec2.shape.faces).sum())
    off = np.linalg.norm(v2[wrong] - v2[gt_12], axis=1) / scale
    assert np.mean(off[cap] > 0.3) > 0.9  # the premise: the cap is far off

    out, again = fmap.repair_by_landmarks(wrong, spec1.evals, spec1.evecs, spec2.evals, spec2.evecs)
    fixed = np.linalg.norm(v2[out] - v2[gt_12], axis=1) / scale
    assert again[cap].mean() > 0.9
    assert np.mean(fixed[cap] < 0.05) > 0.9
    assert again[~cap].mean() < 0.05
    np.testing.assert_array_equal(out[~again], wrong[~again])
    for workers in (1, 2):  # the search's threads do not change the result
        again_w = fmap.repair_by_landmarks(
            wrong, spec1.evals, spec1.evecs, spec2.evals, spec2.evecs, workers=workers
        )[0]
        np.testing.assert_array_equal(again_w, out)


def test_disagreement_scores_the_true_map_zero_at_any_scale_and_a_wrong_cap_high(pair):
    """``landmark_disagreement`` needs no ground truth: 0 for the true map onto a
    permuted copy, also when the copy is twice as large; far above for the true map with
    a cap of 8% of the vertices sent to the far side."""
    spec1, spec2, gt_12 = pair
    args = (spec1.evals, spec1.evecs, spec2.evals, spec2.evecs)
    assert fmap.landmark_disagreement(gt_12, *args) < 1e-6
    big = SpectralShape(
        type(spec2.shape)(2.0 * spec2.shape.vertices, spec2.shape.faces),
        SpectralSettings(k=60, normalization="none"),
    )
    small = SpectralShape(spec1.shape, SpectralSettings(k=60, normalization="none"))
    on_scales = (small.evals, small.evecs, big.evals, big.evecs)
    assert fmap.landmark_disagreement(gt_12, *on_scales) < 1e-6
    v1, v2 = spec1.shape.vertices, spec2.shape.vertices
    dist = np.linalg.norm(v1 - v1[np.argmax(v1[:, 0])], axis=1)
    cap = dist <= np.quantile(dist, 0.08)
    wrong = gt_12.copy()
    wrong[cap] = np.argmin(((v2[None, :, :] + v1[cap][:, None, :]) ** 2).sum(-1), axis=1)
    assert fmap.landmark_disagreement(wrong, *args) > 0.01
    with pytest.raises(ValueError, match="quantile"):
        fmap.landmark_disagreement(gt_12, *args, quantile=0.0)
    with pytest.raises(ValueError, match="p2p_12 of shape"):
        fmap.landmark_disagreement(gt_12[:-1], *args)


def test_input_is_validated(pair):
    spec1, spec2, gt_12 = pair
    args = (spec1.evals, spec1.evecs, spec2.evals, spec2.evecs)
    with pytest.raises(ValueError, match="p2p_12 of shape"):
        fmap.repair_by_landmarks(gt_12[:-1], *args)
    with pytest.raises(ValueError, match="values in"):
        fmap.repair_by_landmarks(gt_12 + spec2.shape.n_vertices, *args)
    with pytest.raises(ValueError, match="quantile"):
        fmap.repair_by_landmarks(gt_12, *args, quantile=1.5)


def test_disagreement_spread_over_the_whole_shape_is_left_alone():
    """The true map onto a copy stretched by 50% along one axis (no isometry): its
    disagreement is everywhere, so the bound relative to the median vertex's leaves it
    alone, while the absolute bound alone would match much of it again."""
    s = bumpy(3)
    stretched = type(s)(s.vertices * np.array([1.5, 1.0, 1.0]), s.faces)
    copy, gt_12 = permuted(stretched, seed=6)
    st = SpectralSettings(k=60)
    spec1, spec2 = SpectralShape(s, st), SpectralShape(copy, st)
    args = (gt_12, spec1.evals, spec1.evecs, spec2.evals, spec2.evecs)
    _, spread = fmap.repair_by_landmarks(*args, tol=0.01, relative=0.0)
    out, again = fmap.repair_by_landmarks(*args, tol=0.01)
    assert spread.mean() > 0.2  # the premise: disagreement above tol on much of the shape
    assert again.mean() < 0.05
    np.testing.assert_array_equal(out[~again], gt_12[~again])
