"""Parts: the spectral slope of a map onto a part, and ZoomOut that follows it."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import bumpy, random_rotation

from lscnn import fmap
from lscnn.matching import PART_SLOPE, REVERSE_SLOPE, match
from lscnn.shape import Shape, face_areas
from lscnn.spectrum import SpectralSettings, SpectralShape
from lscnn.working import region_submesh


def cut(shape: Shape, keep: float) -> tuple[Shape, np.ndarray, float]:
    """The part of ``shape`` on one side of a plane x = const holding ``keep`` of its
    vertices; its map to ``shape`` (``p2p``: part vertex -> shape vertex) and its share
    of the area."""
    assert shape.faces is not None
    kept = shape.vertices[:, 0] >= np.quantile(shape.vertices[:, 0], 1.0 - keep)
    faces = shape.faces[kept[shape.faces].all(axis=1)]
    used = np.unique(faces)
    renum = np.full(shape.n_vertices, -1)
    renum[used] = np.arange(used.size)
    part = Shape(shape.vertices[used], renum[faces])
    share = (
        face_areas(part.vertices, part.faces).sum() / face_areas(shape.vertices, shape.faces).sum()
    )
    return part, used, float(share)


@pytest.fixture(scope="module")
def whole_and_part():
    whole = bumpy(4)
    part, p2p, share = cut(whole, 0.7)
    w = SpectralShape(whole, SpectralSettings(k=120)).spectrum
    p = SpectralShape(part, SpectralSettings(k=120)).spectrum
    return whole, part, p2p, share, w, p


@pytest.fixture(scope="module")
def small_whole_and_part():
    """A coarser whole and its part cut to 70% of its vertices, with K = 100 spectra:
    ``(whole, part, used, share, spectrum of the whole, spectrum of the part)``."""
    whole = bumpy(3)
    part, used, share = cut(whole, 0.7)
    sw = SpectralShape(whole, SpectralSettings(k=100)).spectrum
    sp = SpectralShape(part, SpectralSettings(k=100)).spectrum
    return whole, part, used, share, sw, sp


def test_the_slope_is_one_for_the_identity_and_the_share_of_the_area_for_a_part(whole_and_part):
    whole, part, p2p, share, w, p = whole_and_part
    c_11 = fmap.fmap_from_p2p(np.arange(whole.n_vertices), w.evecs, w.evecs, w.mass, 60)
    assert fmap.spectral_slope(c_11, w.evals, w.evals) == pytest.approx(1.0, abs=1e-9)
    # the part's unit-area eigenvalues are its share of the area times the whole's
    c_12 = fmap.fmap_from_p2p(p2p, w.evecs, p.evecs, p.mass, 100)
    slope = fmap.spectral_slope(c_12, w.evals, p.evals)
    assert 0.6 < share < 0.7
    assert abs(slope - share) < 0.06 and slope < PART_SLOPE
    # scale-free, and blind to rigid motion: a moved copy of the part measures the same
    moved = Shape(2.5 * part.vertices @ random_rotation(2).T + 1.0, part.faces)
    q = SpectralShape(moved, SpectralSettings(k=120)).spectrum
    c_moved = fmap.fmap_from_p2p(p2p, w.evecs, q.evecs, q.mass, 100)
    assert fmap.spectral_slope(c_moved, w.evals, q.evals) == pytest.approx(slope, rel=1e-6)


def test_a_complete_shape_of_another_build_measures_one(whole_and_part):
    """Half of the shape widened by 40% shifts its unit-area eigenvalues (their ratio alone
    reads as a target that is a part, above REVERSE_SLOPE), not the map's diagonal."""
    whole, *_, w, _ = whole_and_part
    v = whole.vertices.copy()
    v[:, 0] *= np.where(v[:, 2] > 0, 1.4, 1.0)
    s = SpectralShape(Shape(v, whole.faces), SpectralSettings(k=120)).spectrum
    c = fmap.fmap_from_p2p(np.arange(whole.n_vertices), w.evecs, s.evecs, s.mass, 100)
    energy = c[:, 3:40] ** 2
    rows = (np.cumsum(energy, axis=0) / energy.sum(axis=0) < 0.5).sum(axis=0)
    assert np.median(s.evals[rows] / w.evals[3:40]) > REVERSE_SLOPE
    assert fmap.index_slope(c) == 1.0
    assert fmap.spectral_slope(c, w.evals, s.evals) == 1.0


def test_a_rectangular_zoomout_recovers_a_part_where_the_square_one_drifts(whole_and_part):
    whole, _, p2p, _, w, p = whole_and_part
    rng = np.random.default_rng(0)
    noisy = p2p.copy()
    wrong = rng.random(p2p.size) < 0.3
    noisy[wrong] = rng.integers(0, whole.n_vertices, wrong.sum())
    c_12 = fmap.fmap_from_p2p(p2p, w.evecs, p.evecs, p.mass, 100)
    slope = fmap.spectral_slope(c_12, w.evals, p.evals)

    def refined(s: float) -> np.ndarray:
        return fmap.zoomout_p2p(
            noisy, w.evecs, p.evecs, p.mass, 30, 100, step=10, orthogonal=True, slope=s
        )

    assert np.mean(refined(slope) == p2p) > 0.9
    assert np.mean(refined(1.0) == p2p) < 0.75  # the square map spreads the part out
    c, _ = fmap.zoomout(
        fmap.fmap_from_p2p(noisy, w.evecs, p.evecs, p.mass, 30), w.evecs, p.evecs, p.mass, 100,
        step=10, orthogonal=True, slope=0.6,
    )  # fmt: skip
    assert c.shape == (60, 100)
    np.testing.assert_allclose(c @ c.T, np.eye(60), atol=1e-10)  # orthonormal rows


def positions(v: np.ndarray) -> np.ndarray:
    """Descriptors that agree exactly between a part and its whole: Gaussians of the
    distance to 32 points in space."""
    centres = np.random.default_rng(0).normal(size=(32, 3))
    return np.exp(-np.sum((v[:, None, :] - centres[None]) ** 2, axis=2) / 0.5)


def test_the_pipeline_refines_onto_a_part_at_its_slope(whole_and_part):
    whole, part, _, share, w, p = whole_and_part

    def error(slope: float) -> float:
        p2p_12 = fmap.fmap_correspondence(
            p, positions(part.vertices), w, positions(whole.vertices), slope=slope,
            vertices1=part.vertices, faces1=part.faces,
            vertices2=whole.vertices, faces2=whole.faces,
        )  # fmt: skip
        return float(np.mean(np.linalg.norm(whole.vertices[p2p_12] - part.vertices, axis=1)))

    assert error(share) < 0.5 * error(1.0)


def test_match_takes_a_part_for_a_part_and_a_whole_for_a_whole(small_whole_and_part):
    """With descriptors that agree exactly (:func:`positions`), the fit starts right, and
    the polish onto the part decides: the slope flags it and the rectangular ZoomOut keeps
    it in place, where the square one spreads it."""
    whole, part, _, _, sw, sp = small_whole_and_part

    def error(p2p_12: np.ndarray) -> float:
        return float(np.mean(np.linalg.norm(whole.vertices[p2p_12] - part.vertices, axis=1)))

    found = match(sp, positions(part.vertices), sw, positions(whole.vertices))
    assert found.slope < PART_SLOPE
    square = match(sp, positions(part.vertices), sw, positions(whole.vertices), parts=False)
    assert square.slope == 1.0
    assert error(found.p2p_12) < 0.5 * error(square.p2p_12)
    complete = match(sw, positions(whole.vertices), sw, positions(whole.vertices))
    assert complete.slope >= PART_SLOPE
    assert np.mean(complete.p2p_12 == np.arange(whole.n_vertices)) > 0.9


def test_inverting_a_part_s_map_sends_the_part_back_and_the_rest_to_its_border(whole_and_part):
    whole, part, p2p, *_ = whole_and_part
    back = fmap.invert_p2p(p2p, whole.vertices)  # whole vertex -> part vertex
    assert back.shape == (whole.n_vertices,) and back.dtype == np.int64
    np.testing.assert_array_equal(back[p2p], np.arange(part.n_vertices))
    outside = np.setdiff1d(np.arange(whole.n_vertices), p2p)
    # the cut is the plane x = const: the rest of the whole lands on the part's side of it
    cut_x = part.vertices[:, 0].min()
    assert np.all(part.vertices[back[outside], 0] < cut_x + 0.15)
    for bad, what in (
        (np.array([0, whole.n_vertices]), "in \\[0, "),
        (np.array([0.5, 1.0]), "int"),
        (np.zeros((2, 2), int), "shape \\(N2,\\)"),
    ):
        with pytest.raises(ValueError, match=what):
            fmap.invert_p2p(bad, whole.vertices)


def test_match_takes_a_target_that_is_a_part_for_a_part_the_other_way(small_whole_and_part):
    """Whole -> part: the polished map's slope is above 1 / PART_SLOPE, so the pair is
    matched part -> whole and that map inverted; the whole's vertices on the part then land
    on themselves, where the map found whole -> part spreads the whole over the part."""
    whole, part, used, _, sw, sp = small_whole_and_part
    dw, dp = positions(whole.vertices), positions(part.vertices)
    kw = dict(
        vertices1=whole.vertices, faces1=whole.faces, vertices2=part.vertices, faces2=part.faces
    )

    def error(p2p_12: np.ndarray) -> float:  # on the whole's vertices that the part kept
        return float(
            np.mean(np.linalg.norm(part.vertices[p2p_12[used]] - whole.vertices[used], axis=1))
        )

    found = match(sw, dw, sp, dp, **kw)
    assert found.reversed and found.slope > 1 / PART_SLOPE
    one_way = match(sw, dw, sp, dp, reverse=False, **kw)
    assert not one_way.reversed and one_way.slope > 1 / PART_SLOPE
    assert error(found.p2p_12) < 0.5 * error(one_way.p2p_12)
    # clouds (no faces) are not reversed, and complete shapes never are
    assert not match(sw, dw, sp, dp, vertices1=whole.vertices, vertices2=part.vertices).reversed
    assert not match(
        sw, dw, sw, dw, **{**kw, "vertices2": whole.vertices, "faces2": whole.faces}
    ).reversed


def test_slopes_are_validated(whole_and_part):
    *_, w, p = whole_and_part
    c = np.eye(40)
    for bad in (0.0, 1.5, True):
        with pytest.raises(ValueError, match="0 < slope <= 1"):
            fmap.zoomout(c, w.evecs, p.evecs, p.mass, 60, slope=bad)
    with pytest.raises(ValueError, match="shape \\(k2, k1\\)"):
        fmap.spectral_slope(np.ones(40), w.evals, p.evals)
    with pytest.raises(ValueError, match="4 <= columns <= k1"):
        fmap.spectral_slope(c, w.evals, p.evals, columns=41)
    with pytest.raises(ValueError, match="0 < quantile < 1"):
        fmap.spectral_slope(c, w.evals, p.evals, quantile=1.0)
    with pytest.raises(ValueError, match="4 <= columns <= k1"):
        fmap.index_slope(c, columns=3)
    with pytest.raises(ValueError, match="evals2"):
        fmap.spectral_slope(np.eye(130, 40), w.evals, p.evals)


def test_covered_share_reads_the_share_of_the_area_a_part_s_map_lands_on(whole_and_part):
    whole, part, p2p, share, w, _ = whole_and_part
    mass = w.mass
    assert abs(fmap.covered_share(p2p, whole.vertices, mass) - share) < 0.05
    # as many image points as half the part's vertices, or its map's nearest vertices
    # after a jitter of one spacing: the same share (the reach follows the image's density)
    assert abs(fmap.covered_share(p2p[::2], whole.vertices, mass) - share) < 0.06
    spacing = np.linalg.norm(whole.vertices[p2p[1:]] - whole.vertices[p2p[:-1]], axis=1).min()
    rng = np.random.default_rng(0)
    moved = whole.vertices[p2p] + rng.normal(scale=max(spacing, 1e-3), size=(p2p.size, 3))
    nearest = np.argmin(
        np.linalg.norm(moved[:, None, :] - whole.vertices[None, :, :], axis=2), axis=1
    )
    assert abs(fmap.covered_share(nearest, whole.vertices, mass) - share) < 0.08
    # the whole's identity covers it; a map that folds onto one vertex covers next to nothing
    assert fmap.covered_share(np.arange(whole.n_vertices), whole.vertices, mass) > 0.97
    assert fmap.covered_share(np.zeros(part.n_vertices, int), whole.vertices, mass) < 0.02
    # blind to the masses' scale and to rigid motion
    turned = 3.0 * whole.vertices @ random_rotation(1).T
    assert fmap.covered_share(p2p, turned, 7.0 * mass) == pytest.approx(
        fmap.covered_share(p2p, whole.vertices, mass)
    )
    for bad, what in (
        (dict(p2p_12=np.array([whole.n_vertices])), "values in"),
        (dict(p2p_12=p2p.astype(float)), "int with values in"),
        (dict(mass2=-mass), "non-negative mass2"),
        (dict(vertices2=whole.vertices[:, :2]), "vertices2 of shape"),
        (dict(reach=0.0), "reach > 0"),
    ):
        args = dict(p2p_12=p2p, vertices2=whole.vertices, mass2=mass) | bad
        with pytest.raises(ValueError, match=what):
            fmap.covered_share(**args)


def test_a_part_s_wks_bands_at_the_whole_s_energies_undo_its_scale(whole_and_part):
    """At unit area a part covering a share r of the whole has r times the eigenvalues
    of the whole where they correspond: read at the whole's energies with ``share=r``, a
    spectrum scaled by r gives the bands of the unscaled one."""
    *_, w, _ = whole_and_part
    ev, phi = np.asarray(w.evals, np.float64), np.asarray(w.evecs, np.float64)
    own = fmap.wks_bands(ev, phi)
    np.testing.assert_allclose(fmap.wks_bands(ev, phi, like=ev), own, rtol=1e-12)
    np.testing.assert_allclose(fmap.wks_bands(0.7 * ev, phi, like=ev, share=0.7), own, rtol=1e-9)
    # read at its own energies instead, the scaled spectrum's bands are not the whole's
    assert not np.allclose(fmap.wks_bands(0.7 * ev, phi), own, rtol=1e-3)
    for bad in (0.0, 1.5):
        with pytest.raises(ValueError, match="0 < share <= 1"):
            fmap.wks_bands(ev, phi, like=ev, share=bad)


def test_match_matches_a_part_again_at_the_share_its_map_covers(small_whole_and_part, caplog):
    """A part's first map (slope below 1) leads to a second match with the part's bands at
    the whole's energies and the share of the area that map covers; the share is kept on
    the map returned where the second one wins, and ``share`` given makes no second match."""
    whole, part, _, true_share, sw, sp = small_whole_and_part
    dp, dw = positions(part.vertices), positions(whole.vertices)
    kw = dict(
        vertices1=part.vertices, faces1=part.faces, vertices2=whole.vertices,
        candidates=("model+wks", "wks"),
    )  # fmt: skip
    with caplog.at_level("INFO", logger="lscnn.matching"):
        found = match(sp, dp, sw, dw, **kw)
    again = [r.getMessage() for r in caplog.records if "matched again as a part" in r.getMessage()]
    assert len(again) == 1
    read = float(again[0].split("share ")[1].split(" ")[0])
    # read from the first map, itself partly off here (an exact map's share: above)
    assert abs(read - true_share) < 0.15 and read < PART_SLOPE
    assert found.share == 1.0 or abs(found.share - read) < 1e-3
    caplog.clear()
    with caplog.at_level("INFO", logger="lscnn.matching"):
        given = match(sp, dp, sw, dw, share=0.6, **kw)
        own = match(sp, dp, sw, dw, share=1.0, **kw)
    assert not any("matched again" in r.getMessage() for r in caplog.records)
    assert given.share == 0.6 and own.share == 1.0
    with pytest.raises(ValueError, match="0 < share <= 1"):
        match(sp, dp, sw, dw, share=0.0, **kw)


def test_the_image_region_of_a_part_s_map_is_the_part(whole_and_part):
    """The map of a part marks the part's vertices of the whole, and no vertex farther than
    the reach from them; sparser image points (half the part's vertices) still mark the
    part without gaps; rigid motion and scale of the whole change nothing."""
    whole, _, p2p, *_ = whole_and_part
    in_part = np.zeros(whole.n_vertices, dtype=bool)
    in_part[p2p] = True
    region = fmap.image_region(p2p, whole.vertices, whole.faces, reach=0.03)
    assert region[in_part].all()
    area = face_areas(whole.vertices, whole.faces).sum()
    dist = np.linalg.norm(whole.vertices[:, None, :] - whole.vertices[None, p2p, :], axis=2)
    spacing = np.sort(dist[p2p], axis=1)[:, 1]
    radius = max(0.03 * np.sqrt(area), 2.0 * np.median(spacing))
    np.testing.assert_array_equal(region, dist.min(axis=1) <= radius)
    assert region.sum() < 1.3 * in_part.sum()
    sparse = fmap.image_region(p2p[::2], whole.vertices, whole.faces, reach=1e-6)
    assert sparse[in_part].mean() > 0.97 and sparse.sum() < 1.25 * in_part.sum()
    turned = 3.0 * whole.vertices @ random_rotation(4).T + 2.0
    np.testing.assert_array_equal(fmap.image_region(p2p, turned, whole.faces, reach=0.03), region)
    # the whole's identity marks all of it; a map onto one vertex marks its neighbourhood
    assert fmap.image_region(
        np.arange(whole.n_vertices), whole.vertices, whole.faces, reach=0.03
    ).all()
    assert fmap.image_region(np.zeros(9, int), whole.vertices, whole.faces, reach=0.03).sum() < 20
    for bad, what in (
        (dict(p2p_12=np.array([whole.n_vertices])), "values in"),
        (dict(vertices2=whole.vertices[:, :2]), "vertices2 of shape"),
        (dict(faces2=whole.faces[:, :2]), "faces2 of shape"),
        (dict(faces2=whole.faces + whole.n_vertices), "faces2 in"),
        (dict(reach=0.0), "reach > 0"),
    ):
        args = dict(p2p_12=p2p, vertices2=whole.vertices, faces2=whole.faces, reach=0.03) | bad
        with pytest.raises(ValueError, match=what):
            fmap.image_region(**args)


def test_region_submesh_keeps_the_largest_piece_of_the_faces_inside(whole_and_part):
    whole, part, p2p, *_ = whole_and_part
    keep = np.zeros(whole.n_vertices, dtype=bool)
    keep[p2p] = True
    piece, ids = region_submesh(whole, keep)
    # the part is one piece: the submesh is the part, vertex for vertex
    np.testing.assert_array_equal(ids, p2p)
    np.testing.assert_array_equal(piece.vertices, part.vertices)
    np.testing.assert_array_equal(piece.faces, part.faces)
    # a lone vertex-sized blob beside the part is dropped: the largest piece only
    far = np.argmin(whole.vertices[:, 0])
    blob = whole.faces[(whole.faces == far).any(axis=1)].ravel()
    _, ids2 = region_submesh(whole, keep | np.isin(np.arange(whole.n_vertices), blob))
    np.testing.assert_array_equal(ids2, p2p)
    with pytest.raises(ValueError, match="region holding a face"):
        region_submesh(whole, np.zeros(whole.n_vertices, dtype=bool))
    with pytest.raises(ValueError, match="keep of shape"):
        region_submesh(whole, keep[:-1])
    with pytest.raises(ValueError, match="triangle mesh"):
        region_submesh(Shape(whole.vertices), keep)
