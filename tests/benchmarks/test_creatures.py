"""The synthetic creatures of ``benchmarks/creatures.py``: closed outward meshes, and a
ground truth that is the identity on a pose, composes across poses and follows the skeleton
(no data folder needed)."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from benchmarks import creatures as cr
from benchmarks import robustness as rb

LIZARD = next(c for c in cr.CREATURES if c.name == "lizard")


@pytest.fixture(scope="module")
def poses() -> list[cr.Posed]:
    return [cr.posed(LIZARD, i) for i in range(3)]


def test_every_pose_is_a_closed_outward_mesh_of_its_own(poses):
    for p in poses:
        m = trimesh.Trimesh(p.vertices, p.faces, process=False)
        assert m.is_watertight and m.is_winding_consistent and m.volume > 0
        assert abs(len(p.vertices) - cr.VERTICES) <= 10
    # its own connectivity and placement: no two poses share their vertex positions
    assert not np.allclose(poses[0].vertices[:100], poses[1].vertices[:100], atol=1e-3)


def test_another_seed_draws_other_poses_of_the_same_creature(poses):
    other = cr.posed(LIZARD, 1, seed=1)
    m = trimesh.Trimesh(other.vertices, other.faces, process=False)
    assert m.is_watertight and m.is_winding_consistent and m.volume > 0
    mine = trimesh.Trimesh(poses[1].vertices, poses[1].faces, process=False)
    # the same body (area within a few percent), posed and placed otherwise
    assert abs(m.area / mine.area - 1) < 0.05
    assert not np.allclose(np.sort(m.vertices[:, 0])[:100], np.sort(mine.vertices[:, 0])[:100])


def test_the_ground_truth_is_the_identity_on_a_pose_and_composes_across_poses(poses):
    p0, p1, p2 = poses
    every = np.arange(len(p1.vertices))
    same, offset = cr.ground_truth(p1, p1, every)
    assert np.mean(same == every) > 0.999 and offset.max() < 1e-9
    g12, off12 = cr.ground_truth(p1, p2, every)
    assert np.median(off12) < 0.015 and off12.max() < 0.1  # the carried points land on it
    g10, _ = cr.ground_truth(p1, p0, every)
    g02, _ = cr.ground_truth(p0, p2, np.arange(len(p0.vertices)))
    # 1 -> 0 -> 2 agrees with 1 -> 2 up to resampling at the vertex spacing
    gap = np.linalg.norm(p2.vertices[g02[g10]] - p2.vertices[g12], axis=1)
    spacing = np.sqrt(trimesh.Trimesh(p2.vertices, p2.faces).area / len(p2.vertices))
    assert np.median(gap) < 1.5 * spacing and np.percentile(gap, 90) < 5 * spacing


def test_the_ground_truth_moves_with_the_skeleton(poses):
    """A paw's vertices go to the same leg's paw (or ankle) in the other pose, not to the
    nearest point in space (the poses differ by a rigid motion and by the joints)."""
    p0, p1, _ = poses
    every = np.arange(len(p0.vertices))
    r0, t0 = p0.motion
    r1, t1 = p1.motion
    bone0 = np.argmin(cr.bone_distances(p0.bones, (p0.vertices - t0) @ r0), axis=0)
    g01, _ = cr.ground_truth(p0, p1, every)
    bone1 = np.argmin(cr.bone_distances(p1.bones, (p1.vertices[g01] - t1) @ r1), axis=0)
    paws = [i for i, b in enumerate(p0.bones) if b.r0 == LIZARD.leg_r[2]]
    assert len(paws) == 4
    on_paw = np.isin(bone0, paws)
    assert on_paw.sum() > 50
    assert np.mean(bone1[on_paw] == bone0[on_paw]) > 0.9
    # a paw's shin is the bone before it: the images stay on the same leg's lower part
    lower = (bone1[on_paw] == bone0[on_paw]) | (bone1[on_paw] == bone0[on_paw] - 1)
    assert np.mean(lower) > 0.995


@pytest.mark.parametrize("variant", ["clean", "noise_0.5", "partial_75"])
def test_a_case_scores_its_own_ground_truth_as_exact(poses, variant):
    """Through the robustness benchmark's builders, the ground-truth map scores zero."""
    src, tgt = poses[1], poses[2]
    case, offsets = cr.case_of(src, tgt, variant)
    assert len(offsets) == cr.POINTS
    gt, _ = cr.ground_truth(src, tgt, np.arange(len(src.vertices)))
    # the source variant's vertices read the ground truth of the vertex they came from
    on_variant = case.target.vertex_map[gt[case.source.origin]]
    assert rb.score(case, on_variant)["mean_error"] == pytest.approx(0.0, abs=1e-6)
    wrong = np.random.default_rng(0).permutation(on_variant)
    assert rb.score(case, wrong)["mean_error"] > 0.1
