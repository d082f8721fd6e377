"""The working copy (lscnn.working) and the matching stage (lscnn.matching)."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from conftest import bumpy, permuted

from lscnn.errors import DegenerateShapeError
from lscnn.matching import (
    AGREEMENT,
    AUTO_MODELS,
    CANDIDATES,
    CONSENSUS,
    FINALISTS,
    FIT_K,
    agreeing,
    choose_model,
    map_energy,
    match,
    principal_channels,
)
from lscnn.orientation import orientation_sign, winding_consistent
from lscnn.shape import Shape, component_labels, face_areas
from lscnn.spectrum import SpectralSettings, SpectralShape
from lscnn.working import (
    BRIDGE_MAX_PARTS,
    BRIDGE_MIN_SHARE,
    MAX_HOLE_EDGES,
    MIN_SURFACE_SHARE,
    boundary_loops,
    bridge_parts,
    consistent_winding,
    fill_holes,
    largest_component,
    triangulate_point_cloud,
    weld_coincident,
    working_copy,
)


def _flip_some(faces: np.ndarray, share: float, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    f = faces.copy()
    idx = rng.random(len(f)) < share
    f[idx] = f[idx][:, ::-1]
    return f


def test_consistent_winding_restores_a_closed_mesh():
    s = bumpy(3)
    mixed = _flip_some(s.faces, 0.3)
    assert not winding_consistent(mixed)
    fixed = consistent_winding(mixed)
    assert winding_consistent(fixed)
    # the same faces, each either as given or reversed: one global choice per patch
    same = np.all(fixed == s.faces, axis=1)
    reversed_ = np.all(fixed == s.faces[:, ::-1], axis=1)
    assert np.all(same | reversed_)
    assert same.all() or reversed_.all()
    # with the vertices, the patch winds outward: the original (outward) faces come back
    np.testing.assert_array_equal(consistent_winding(mixed[:, ::-1].copy(), s.vertices), s.faces)


def test_consistent_winding_handles_several_patches():
    a = trimesh.creation.icosphere(2)
    b = trimesh.creation.icosphere(2)
    faces = np.vstack([a.faces, b.faces[:, ::-1] + len(a.vertices)])
    fixed = consistent_winding(_flip_some(faces, 0.5, seed=3))
    assert winding_consistent(fixed)


def test_working_copy_is_identity_on_a_clean_mesh():
    s = bumpy(3)
    wc = working_copy(s)
    assert wc.identity and wc.shape is s
    p2p = np.arange(s.n_vertices)
    assert wc.map_to_user(p2p) is p2p


def test_working_copy_repairs_winding_and_orients_outward():
    s = bumpy(3)
    inward = Shape(s.vertices, _flip_some(s.faces[:, ::-1].copy(), 0.3, seed=1))
    wc = working_copy(inward)
    assert wc.steps == ("winding_repaired",)
    assert winding_consistent(wc.shape.faces)
    assert orientation_sign(wc.shape.vertices, wc.shape.faces) > 0
    np.testing.assert_array_equal(wc.shape.vertices, s.vertices)
    np.testing.assert_array_equal(inward.faces, _flip_some(s.faces[:, ::-1].copy(), 0.3, seed=1))


def test_working_copy_keeps_the_largest_component_and_maps_the_rest_by_proximity():
    body = trimesh.creation.icosphere(3)
    frag = trimesh.creation.icosphere(1, radius=0.05)
    frag.vertices += [1.2, 0, 0]
    v = np.vstack([frag.vertices, body.vertices, [[0, 0, 1.01]]])  # fragment first, loose point
    f = np.vstack([frag.faces, body.faces + len(frag.vertices)])
    user = Shape(v, f.astype(np.int64))
    keep, n_comp = largest_component(v, user.faces)
    assert n_comp == 2
    np.testing.assert_array_equal(keep, np.arange(len(body.vertices)) + len(frag.vertices))
    wc = working_copy(user)
    assert wc.steps[0] == "largest_component"
    assert wc.shape.n_vertices == len(body.vertices)
    np.testing.assert_array_equal(wc.shape.vertices, v[wc.to_user])
    # body vertices read from themselves; the loose point from the body vertex nearest it
    body_ids = np.arange(len(frag.vertices), len(frag.vertices) + len(body.vertices))
    np.testing.assert_array_equal(wc.to_user[wc.to_work[body_ids]], body_ids)
    nearest = wc.to_user[wc.to_work[-1]]
    assert np.argmin(np.linalg.norm(body.vertices - [0, 0, 1.01], axis=1)) == nearest - len(
        frag.vertices
    )
    values = np.arange(wc.shape.n_vertices, dtype=float)
    assert wc.values_to_user(values).shape == (user.n_vertices,)


def _soup(shape: Shape) -> Shape:
    """Three vertices of its own per triangle, as an STL file lists them."""
    assert shape.faces is not None
    return Shape(
        shape.vertices[shape.faces.ravel()], np.arange(3 * len(shape.faces)).reshape(-1, 3)
    )


def test_a_triangle_soup_is_welded_into_the_surface_it_lists():
    s = bumpy(3)
    soup = _soup(s)
    wc = working_copy(soup)
    assert wc.steps == ("welded",)
    assert wc.shape.n_vertices == s.n_vertices and wc.shape.faces.shape == s.faces.shape
    # every corner reads from the welded vertex at its own position, and back
    np.testing.assert_array_equal(wc.shape.vertices[wc.to_work], soup.vertices)
    np.testing.assert_array_equal(soup.vertices[wc.to_user], wc.shape.vertices)
    # the same surface: the same triangles, up to the numbering of their vertices
    tri = np.sort(wc.shape.vertices[wc.shape.faces].reshape(len(s.faces), -1), axis=0)
    np.testing.assert_array_equal(
        tri, np.sort(s.vertices[s.faces].reshape(len(s.faces), -1), axis=0)
    )
    # the spectrum is the indexed mesh's, and each corner gets its vertex's values
    settings = SpectralSettings(k=20)
    sp_soup, sp_mesh = (
        SpectralShape(wc.shape, settings).spectrum,
        SpectralShape(s, settings).spectrum,
    )
    np.testing.assert_allclose(sp_soup.evals, sp_mesh.evals, rtol=1e-9, atol=1e-9)
    heat_soup = wc.values_to_user(np.sum(sp_soup.evecs**2, axis=1))  # sign-free, per corner
    heat_mesh = np.sum(sp_mesh.evecs**2, axis=1)[s.faces.ravel()]
    np.testing.assert_allclose(heat_soup, heat_mesh, rtol=1e-6)


def test_welding_merges_only_identical_positions_and_keeps_the_order():
    v = np.array([[0.0, 0, 0], [1, 0, 0], [-0.0, 0, 0], [1, 0, 1e-12], [0, 1, 0], [1, 0, 0]])
    rep, first = weld_coincident(v)
    np.testing.assert_array_equal(rep, [0, 1, 0, 2, 3, 1])  # -0.0 is 0.0; 1e-12 is not 0
    np.testing.assert_array_equal(first, [0, 1, 3, 4])
    rep, first = weld_coincident(bumpy(2).vertices)  # nothing coincides: the identity
    np.testing.assert_array_equal(rep, np.arange(len(rep)))
    np.testing.assert_array_equal(first, np.arange(len(rep)))


def test_welding_composes_with_the_other_steps():
    body, frag = bumpy(3), bumpy(1)
    frag_v = frag.vertices * 0.05 + [2.0, 0, 0]
    soup = _soup(
        Shape(np.vstack([frag_v, body.vertices]), np.vstack([frag.faces, body.faces + len(frag_v)]))
    )
    # one triangle listed twice and one collapsed by the weld: both dropped
    extra_v = np.vstack([soup.vertices[:3], soup.vertices[[0, 0, 1]]])
    user = Shape(
        np.vstack([soup.vertices, extra_v]),
        np.vstack([soup.faces, len(soup.vertices) + np.arange(6).reshape(2, 3)]),
    )
    wc = working_copy(user)
    assert wc.steps == ("welded", "largest_component")
    assert wc.shape.n_vertices == body.n_vertices and len(wc.shape.faces) == len(body.faces)
    np.testing.assert_array_equal(user.vertices[wc.to_user], wc.shape.vertices)
    on_body = np.arange(user.n_vertices) >= 3 * len(frag.faces)
    on_body[len(soup.vertices) :] = False
    np.testing.assert_array_equal(wc.shape.vertices[wc.to_work[on_body]], user.vertices[on_body])


def test_a_soup_whose_weld_leaves_no_triangle_is_refused():
    v = np.zeros((6, 3))
    v[:, 0] = [0, 0, 1, 0, 1, 1]
    with pytest.raises(DegenerateShapeError, match="three distinct corners"):
        working_copy(Shape(v, np.arange(6).reshape(2, 3)))


def test_point_cloud_is_triangulated_on_its_own_points():
    pytest.importorskip("pymeshlab")
    s = bumpy(3)
    wc = working_copy(Shape(s.vertices))
    assert wc.steps[0] == "triangulated" and "holes_filled" not in wc.steps
    # every working vertex is one of the cloud's points: the gaps ball pivoting left stay open
    np.testing.assert_array_equal(wc.shape.vertices, s.vertices[wc.to_user])
    assert winding_consistent(wc.shape.faces)
    assert orientation_sign(wc.shape.vertices, wc.shape.faces) > 0
    # a closed sphere-like cloud is covered almost entirely by the main component
    assert wc.shape.n_vertices >= 0.95 * s.n_vertices


def test_a_triangulated_cloud_keeps_its_boundary_loops_open():
    """An open tube's two rims are loops a mesh's hole filling would close (each has far
    fewer than MAX_HOLE_EDGES edges); a cloud's loops are kept as the triangulation left them."""
    pytest.importorskip("pymeshlab")
    theta, z = np.meshgrid(np.linspace(0, 2 * np.pi, 40, endpoint=False), np.linspace(0, 3, 30))
    points = np.stack([np.cos(theta).ravel(), np.sin(theta).ravel(), z.ravel()], axis=1)
    wc = working_copy(Shape(points))
    assert wc.steps[0] == "triangulated" and "holes_filled" not in wc.steps
    assert wc.shape.n_vertices <= points.shape[0]
    rims = [lp for lp in boundary_loops(wc.shape.faces) if len(lp) >= 30]
    assert len(rims) == 2 and all(len(lp) < MAX_HOLE_EDGES for lp in rims)
    # the same tube as a mesh has its rims closed
    mesh_wc = working_copy(Shape(wc.shape.vertices, wc.shape.faces))
    assert "holes_filled" in mesh_wc.steps


def test_a_cloud_with_repeated_points_is_triangulated_once_per_position():
    pytest.importorskip("pymeshlab")
    s = bumpy(3)
    twice = Shape(np.vstack([s.vertices, s.vertices[::2]]))  # every other point sent twice
    wc, once = working_copy(twice), working_copy(Shape(s.vertices))
    assert wc.steps[:2] == ("welded", "triangulated") and wc.steps[2:] == once.steps[1:]
    np.testing.assert_array_equal(wc.shape.vertices, once.shape.vertices)
    np.testing.assert_array_equal(wc.shape.faces, once.shape.faces)
    # a repeated point reads from the same working vertex as its first copy
    np.testing.assert_array_equal(wc.to_work[s.n_vertices :], wc.to_work[: s.n_vertices : 2])


def test_a_cloud_ball_pivoting_cannot_cover_stays_a_point_cloud():
    """Scattered points triangulate into small pieces; dropping all but the largest would
    throw most of the user's points away, so the cloud is used as it came."""
    pytest.importorskip("pymeshlab")
    points = np.random.default_rng(0).uniform(-1.0, 1.0, size=(800, 3))
    faces = triangulate_point_cloud(points)
    keep, _ = largest_component(points, faces)
    assert keep.size < MIN_SURFACE_SHARE * 800  # the premise: no surface through them
    wc = working_copy(Shape(points))
    assert wc.steps == () and wc.shape.is_point_cloud and wc.shape.n_vertices == 800


def test_map_energy_prefers_the_true_map_to_a_shuffled_one():
    s = bumpy(3)
    sh = SpectralShape(s, SpectralSettings(k=40))
    sp = sh.spectrum
    ident = np.arange(s.n_vertices)
    rng = np.random.default_rng(0)
    shuffled = rng.permutation(s.n_vertices)
    e_true = map_energy(ident, sp.evals, sp.evecs, sp.mass, sp.evals, sp.evecs, k=20)
    e_bad = map_energy(shuffled, sp.evals, sp.evecs, sp.mass, sp.evals, sp.evecs, k=20)
    assert e_true < 1e-6
    assert e_bad > 100 * max(e_true, 1e-6)


def test_match_recovers_the_identity_and_names_the_winner():
    s = bumpy(3)
    sh = SpectralShape(s, SpectralSettings(k=60))
    d = sh.hks()
    found = match(sh.spectrum, d, sh.spectrum, d, method="fmap", accept=0.0, take=0.0)
    assert found.init in CANDIDATES
    assert set(found.energies) == set(CANDIDATES)
    # none accepted: the FINALISTS of lowest energy were finished and compared
    lowest = sorted(found.energies, key=found.energies.__getitem__)[:FINALISTS]
    assert sorted(found.disagreements) == sorted(lowest)
    assert found.init == min(lowest, key=lambda n: found.energies[n] * found.disagreements[n])
    assert found.repaired == 0.0  # the repair ran; a right map keeps its place
    one = match(sh.spectrum, d, sh.spectrum, d, method="fmap", accept=0.0, take=0.0, finalists=1)
    assert one.init == lowest[0] and one.disagreements == {}
    # none below accept but the lowest energy below take: it wins, no finalists compared
    taken = match(sh.spectrum, d, sh.spectrum, d, method="fmap", accept=0.0, take=np.inf)
    assert set(taken.energies) == set(CANDIDATES) and taken.disagreements == {}
    assert taken.init == min(taken.energies, key=taken.energies.__getitem__)
    # a map as good as this one is taken at once: fitted in turn, the second is skipped
    quick = match(sh.spectrum, d, sh.spectrum, d, method="fmap", threads=1)
    assert list(quick.energies) == ["model+wks"] and quick.init == "model+wks"
    assert np.mean(found.p2p_12 == np.arange(s.n_vertices)) > 0.9
    nn = match(sh.spectrum, d, sh.spectrum, d, method="nn")
    assert nn.init == "descriptors"
    with pytest.raises(ValueError, match="expected method"):
        match(sh.spectrum, d, sh.spectrum, d, method="zoom")
    with pytest.raises(ValueError, match="expected candidates"):
        match(sh.spectrum, d, sh.spectrum, d, candidates=("hks",))
    with pytest.raises(ValueError, match="expected threads >= 1"):
        match(sh.spectrum, d, sh.spectrum, d, threads=0)
    with pytest.raises(ValueError, match="finalists >= 1"):
        match(sh.spectrum, d, sh.spectrum, d, finalists=0)


def test_only_wks_finalists_far_from_the_nearest_neighbour_map_are_dropped():
    """A finalist on the WKS bands alone is dropped above ``agreement`` times the smallest
    gap (here 0.06); one on the descriptors is kept however far, the closest always."""
    gaps = {"model+wks": 0.04, "wks": 0.061, "model": 0.2, "wks@20": 0.06}
    assert agreeing(gaps, 1.5) == ["model+wks", "model", "wks@20"]
    assert agreeing(gaps, 1.0) == ["model+wks", "model"]
    assert agreeing(gaps, 2.0) == list(gaps)
    assert agreeing({"wks": 0.3, "wks@20": 0.1}, 1.0) == ["wks@20"]


def test_finalists_record_their_gaps_and_the_winner_keeps_the_rule():
    """With shape 2's vertices the finalists' gaps to the descriptors' nearest-neighbour
    map are recorded and the winner is the lowest energy x disagreement of those
    :func:`agreeing` keeps; ``agreement=None``, and a part's match, compare every
    finalist and record no gaps."""
    s = bumpy(3)
    copy, gt_12 = permuted(s)
    sh1, sh2 = SpectralShape(s, SpectralSettings(k=60)), SpectralShape(copy, SpectralSettings(k=60))
    args = (sh1.spectrum, sh1.hks(), sh2.spectrum, sh2.hks())
    kw = dict(method="fmap", accept=0.0, take=0.0, vertices2=copy.vertices)
    found = match(*args, **kw)
    assert sorted(found.gaps) == sorted(found.disagreements) and len(found.gaps) == FINALISTS
    assert all(gap < 0.05 for gap in found.gaps.values())  # the same shape: every map lands
    kept = agreeing(found.gaps, AGREEMENT)
    score = {n: found.energies[n] * found.disagreements[n] for n in found.gaps}
    assert found.init == min(kept, key=score.__getitem__)
    assert np.mean(found.p2p_12 == gt_12) > 0.9
    free = match(*args, **kw, agreement=None)
    assert free.gaps == {} and free.init == min(score, key=score.__getitem__)
    part = match(*args, **kw, share=0.8)  # a part's match: its finalists go without the veto
    assert part.disagreements and part.gaps == {}
    with pytest.raises(ValueError, match="agreement >= 1"):
        match(*args, **kw, agreement=0.5)


def test_a_big_source_is_polished_on_samples_and_mapped_on_every_vertex(monkeypatch):
    """Above POLISH_SAMPLES source vertices the polish iterates on a sample: the map still
    covers every vertex and stays right (the finalists' path, accept=0, polishes most)."""
    import lscnn.matching as matching

    s = bumpy(3)
    sh = SpectralShape(s, SpectralSettings(k=60))
    d = sh.hks()
    drawn: list[object] = []
    zoomout_p2p = matching.fmap.zoomout_p2p

    def recorded(*a, **kw):
        drawn.append(kw.get("n_samples"))
        return zoomout_p2p(*a, **kw)

    monkeypatch.setattr(matching.fmap, "zoomout_p2p", recorded)
    monkeypatch.setattr(matching, "POLISH_SAMPLES", 300)
    found = match(sh.spectrum, d, sh.spectrum, d, method="fmap", accept=0.0, take=0.0)
    assert drawn and set(drawn) == {300}
    assert found.p2p_12.shape == (s.n_vertices,)
    assert np.mean(found.p2p_12 == np.arange(s.n_vertices)) > 0.9
    drawn.clear()
    monkeypatch.setattr(matching, "POLISH_SAMPLES", s.n_vertices)
    match(sh.spectrum, d, sh.spectrum, d, method="fmap", accept=0.0, take=0.0)
    assert set(drawn) == {None}  # not more vertices than that: every vertex


@pytest.mark.parametrize(("accept", "consensus"), [(0.0, None), (1.0, None), (0.0, 0.0075)])
def test_candidates_fitted_side_by_side_give_the_map_fitted_in_turn(accept, consensus):
    """Threads change the work done, never the answer: the same map and winner in waves
    of any width, with the orientation operators of every candidate (and basis size) cut
    from one computation per shape. Where none is accepted by energy, the maps of the
    CONSENSUS candidates agree (an exact copy), and the lowest of their energies wins with
    ``consensus``, no candidate after the wave that completes them fitted."""
    s = bumpy(3)
    copy, gt_12 = permuted(s)
    sh1, sh2 = SpectralShape(s, SpectralSettings(k=60)), SpectralShape(copy, SpectralSettings(k=60))
    geometry = dict(
        vertices1=s.vertices, faces1=s.faces, vertices2=copy.vertices, faces2=copy.faces
    )
    args = (sh1.spectrum, sh1.hks(), sh2.spectrum, sh2.hks())
    four = ("model+wks", "wks", "model+wks@20", "model")
    assert set(CONSENSUS) == set(four[:3])
    rule = dict(candidates=four, accept=accept, consensus=consensus)
    in_turn = match(*args, **geometry, **rule, threads=1)
    if consensus is not None:
        assert set(in_turn.energies) == set(four[:3])
        assert in_turn.init == min(four[:3], key=in_turn.energies.__getitem__)
        assert 0.0 <= in_turn.consensus < consensus
    for threads in (2, 3):
        side_by_side = match(*args, **geometry, **rule, threads=threads)
        np.testing.assert_array_equal(side_by_side.p2p_12, in_turn.p2p_12)
        assert side_by_side.init == in_turn.init
        fitted = set(four) if accept == 0.0 else set(four[:threads])
        if consensus is not None:
            fitted = set(four[: -(-3 // threads) * threads])  # the waves up to the third
        assert set(side_by_side.energies) == fitted
        for name, energy in in_turn.energies.items():
            assert side_by_side.energies[name] == pytest.approx(energy, rel=1e-9, abs=1e-12)
    assert np.mean(in_turn.p2p_12 == gt_12) > 0.9


def test_a_candidate_names_its_fit_basis_size():
    """``name@k`` fits on k eigenpairs: ``@FIT_K`` is the plain name, another k another map
    fit; a size that is no integer of at least 2, or an unknown name, is refused."""
    s = bumpy(3)
    copy, _ = permuted(s)
    noise = np.random.default_rng(0).normal(scale=0.03, size=copy.vertices.shape)
    copy = Shape(copy.vertices + noise, copy.faces)  # not isometric: fits of any size differ
    sh1, sh2 = SpectralShape(s, SpectralSettings(k=60)), SpectralShape(copy, SpectralSettings(k=60))
    args = (sh1.spectrum, sh1.hks(), sh2.spectrum, sh2.hks())
    geometry = dict(
        vertices1=s.vertices, faces1=s.faces, vertices2=copy.vertices, faces2=copy.faces
    )
    plain = match(*args, **geometry, candidates=("wks",), refine=False)
    sized = match(*args, **geometry, candidates=(f"wks@{FIT_K}",), refine=False)
    np.testing.assert_array_equal(sized.p2p_12, plain.p2p_12)
    small = match(*args, **geometry, candidates=("wks@8",), refine=False)
    assert list(small.energies) == ["wks@8"]
    assert not np.array_equal(small.p2p_12, plain.p2p_12)
    for bad in ("wks@1", "wks@x", "model@", "hks@20"):
        with pytest.raises(ValueError, match="expected candidates"):
            match(*args, candidates=(bad,))


def test_principal_channels_keep_corresponding_values_and_the_leading_variance():
    """Shape 2 is shape 1 with its vertices reordered: the projected descriptors are
    reordered the same way; the kept channels hold the leading variance; narrow
    descriptors pass through."""
    rng = np.random.default_rng(0)
    n, q = 400, 40
    mass = rng.uniform(0.5, 1.5, n)
    mass /= mass.sum()
    desc = rng.normal(size=(n, 3)) @ rng.normal(size=(3, q)) + 0.01 * rng.normal(size=(n, q))
    perm = rng.permutation(n)
    p1, p2 = principal_channels(desc, mass, desc[perm], mass[perm], 8)
    assert p1.shape == (n, 8) and p2.shape == (n, 8)
    np.testing.assert_allclose(p2, p1[perm], atol=1e-10)
    energy = (mass[:, None] * p1**2).sum(axis=0)
    assert np.all(np.diff(energy) <= 1e-12) and energy[:3].sum() > 0.99 * energy.sum()
    same1, _ = principal_channels(desc[:, :8], mass, desc[:, :8], mass, 8)
    np.testing.assert_array_equal(same1, desc[:, :8])


def test_auto_prefers_orientation_for_meshes_and_point_cloud_models_otherwise():
    ok = {"hks": True, "wks": True, "lscnn2": True, "lscnn2_oriented": False}
    assert choose_model(ok, "nn", meshes=True) == "lscnn2_oriented"
    trained = {**ok, "lscnn2_fmap": False}
    for task in ("fmap", "nn", "describe"):
        assert choose_model(trained, task, meshes=True) == "lscnn2_fmap"
        assert choose_model(trained, task, meshes=False) == "lscnn2"
    assert choose_model(ok, "nn", meshes=False) == "lscnn2"
    assert choose_model(ok, "fmap", meshes=False) == "lscnn2"
    # without learned models auto falls back to the spectral ones
    plain = {"hks": True, "wks": True}
    for task, kind in AUTO_MODELS:
        assert choose_model(plain, task, meshes=kind == "mesh") in plain


def test_small_holes_are_filled_and_long_borders_kept():
    s = bumpy(3)
    # a hole: drop the faces around one vertex (its one-ring), keep every vertex
    ring = np.any(s.faces == 0, axis=1)
    holed = Shape(s.vertices, s.faces[~ring])
    wc = working_copy(holed)
    # vertex 0 is left without faces (dropped), the hole's centre is added
    assert wc.steps == ("largest_component", "holes_filled")
    assert wc.shape.n_vertices == s.n_vertices
    assert winding_consistent(wc.shape.faces)
    assert len(boundary_loops(wc.shape.faces)) == 0
    # the centre stands for a user vertex on the hole's border
    centre_user = wc.to_user[-1]
    assert np.any(s.faces[ring] == centre_user)
    # the user's vertex 0 (left without faces) reads from the vertex nearest it
    assert wc.to_user[wc.to_work[0]] != 0
    # a cut through the middle leaves a border longer than MAX_HOLE_EDGES: not closed
    big = trimesh.creation.icosphere(5)
    top = big.vertices[big.faces].mean(axis=1)[:, 2] > 0.0
    half = Shape(np.asarray(big.vertices), np.asarray(big.faces)[top])
    (loop,) = boundary_loops(half.faces)
    assert len(loop) > MAX_HOLE_EDGES
    assert "holes_filled" not in working_copy(half).steps


def test_holes_that_share_a_corner_are_two_loops_and_both_filled():
    s = bumpy(3)
    # two faces around vertex 0 that share only that vertex: two triangular holes touching
    ring = np.flatnonzero(np.any(s.faces == 0, axis=1))
    one = ring[0]
    other = next(r for r in ring[1:] if np.intersect1d(s.faces[r], s.faces[one]).size == 1)
    faces = np.delete(s.faces, [one, other], axis=0)
    loops = boundary_loops(faces)
    assert sorted(len(lp) for lp in loops) == [3, 3]
    for lp in loops:
        assert len(set(lp.tolist())) == 3 and 0 in lp
    v, f, holes = fill_holes(s.vertices, faces)
    assert holes == 2
    assert boundary_loops(f) == [] and winding_consistent(f)
    assert orientation_sign(v, f) > 0


def test_fill_holes_winds_the_fan_like_its_neighbours():
    s = bumpy(2)
    ring = np.any(s.faces == 5, axis=1)
    v, f, holes = fill_holes(s.vertices, s.faces[~ring])
    assert holes == 1 and v.shape[0] == s.n_vertices + 1
    assert winding_consistent(f)
    assert orientation_sign(v, f) > 0


def _ellipsoid_cut(lo: float = 1.9, hi: float = 2.1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """An ellipsoid (semi-axes 1, 1, 3), and its faces without the band lo < z < hi:
    a main part and a cap, separated by a gap a third of the loops' radius wide."""
    m = trimesh.creation.icosphere(subdivisions=4)
    v = np.asarray(m.vertices) * [1.0, 1.0, 3.0]
    f = np.asarray(m.faces, dtype=np.int64)
    z = v[f].mean(axis=1)[:, 2]
    return v, f, f[~((z > lo) & (z < hi))]


def _low_spectrum(shape: Shape, k: int = 6) -> np.ndarray:
    """The first ``k`` Laplace–Beltrami eigenvalues of a shape scaled to unit area."""
    spec = SpectralShape(shape, SpectralSettings(k=k)).spectrum
    return np.asarray(spec.evals, dtype=np.float64)


def test_a_cut_off_part_is_bridged_back_and_the_spectrum_returns():
    v, f, cut = _ellipsoid_cut()
    whole = _low_spectrum(Shape(v, f))
    faces, bridged = bridge_parts(v, cut)
    assert bridged == 1
    # a strip of faces between the two loops, no vertex added: the surface is closed again
    np.testing.assert_array_equal(faces[: len(cut)], cut)
    assert len(boundary_loops(faces)) == 0
    assert winding_consistent(faces) and orientation_sign(v, faces) > 0
    wc = working_copy(Shape(v, cut))
    # vertices inside the band lost their faces: they read from the nearest kept one
    assert wc.steps == ("bridged", "largest_component")
    assert wc.shape.n_vertices == np.unique(cut).size
    # the bridged copy's spectrum is the whole shape's, nearly; the main part alone is not
    bridged_evals = _low_spectrum(wc.shape)
    kept, _ = largest_component(v, cut)
    main_faces = cut[np.isin(cut, kept).all(axis=1)]
    main_evals = _low_spectrum(working_copy(Shape(v, main_faces)).shape)
    rel_bridged = np.abs(bridged_evals[1:] - whole[1:]) / whole[1:]
    rel_main = np.abs(main_evals[1:] - whole[1:]) / whole[1:]
    assert rel_bridged.max() < 0.03, rel_bridged
    assert rel_main.max() > 3 * rel_bridged.max(), (rel_main, rel_bridged)


def test_parts_too_far_too_small_or_of_another_size_are_not_bridged():
    v, _, cut = _ellipsoid_cut()
    cap = np.unique(cut[v[cut].mean(axis=1)[:, 2] > 2.0])
    # moved away along the axis: the gap is ten loop radii
    far = v.copy()
    far[cap] += [0.0, 0.0, 8.0]
    assert bridge_parts(far, cut)[1] == 0
    assert working_copy(Shape(far, cut)).steps[0] == "largest_component"
    # scaled about its own loop's centre: the radii differ by a factor of 2.5
    wide = v.copy()
    centre = v[cap].mean(axis=0)
    wide[cap] = centre + 2.5 * (v[cap] - centre)
    assert bridge_parts(wide, cut)[1] == 0
    # a cap of less than BRIDGE_MIN_SHARE of the area is a fragment
    v2, _, tiny = _ellipsoid_cut(2.93, 2.96)
    area = face_areas(v2, tiny)
    share = area[v2[tiny].mean(axis=1)[:, 2] > 2.96].sum() / area.sum()
    assert 0 < share < BRIDGE_MIN_SHARE
    assert bridge_parts(v2, tiny)[1] == 0


def _tube_chain(n_tubes: int, rings: int = 6, around: int = 16) -> tuple[np.ndarray, np.ndarray]:
    """``n_tubes`` open tubes of length 1 along z, each 0.3 apart from the next; the k-th
    of radius 1 - 0.005 k (so the areas decrease along the chain)."""
    t = np.linspace(0, 2 * np.pi, around, endpoint=False)
    verts, faces = [], []
    for k in range(n_tubes):
        z0 = 1.3 * k
        base = k * rings * around
        for r in range(rings):
            z = z0 + r / (rings - 1)
            radius = 1.0 - 0.005 * k
            verts.extend(np.stack([radius * np.cos(t), radius * np.sin(t), np.full(around, z)], 1))
        for r in range(rings - 1):
            for a in range(around):
                p, q = base + r * around + a, base + r * around + (a + 1) % around
                faces += [(p, q, q + around), (p, q + around, p + around)]
    return np.asarray(verts, dtype=np.float64), np.asarray(faces, dtype=np.int64)


def test_a_chain_of_parts_is_bridged_part_by_part_up_to_the_cap():
    v, f = _tube_chain(6)
    faces, bridged = bridge_parts(v, f)
    assert bridged == 5
    assert np.unique(component_labels(len(v), faces)).size == 1
    # the ends stay open: the first and the last tube's outer loops
    assert len(boundary_loops(consistent_winding(faces, v))) == 2
    # more parts than the cap: the largest, the first along the chain, are joined, no more
    v, f = _tube_chain(BRIDGE_MAX_PARTS + 9)
    assert bridge_parts(v, f)[1] == BRIDGE_MAX_PARTS
