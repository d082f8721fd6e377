"""The symmetry analysis of lscnn.training.symmetry: bins, wrong-side share, side-blind bound."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("torch")
from conftest import mirror_symmetric, reflection_permutation

from lscnn.training.symmetry import binned, side_blind_bound


def test_binned_shares_follow_their_definitions():
    d = np.array([0.02, 0.02, 0.5, 0.5, 0.5, 0.5, 0.08])
    e = np.array([0.02, 0.30, 0.00, 0.50, 0.50, 0.30, 0.01])  # vs ground truth
    es = np.array([0.00, 0.30, 0.50, 0.00, 0.01, 0.30, 0.09])  # vs its mirror
    r = binned(e, es, d)
    assert r["all"]["points"] == 7
    assert r["all"]["strict"] == pytest.approx(3 / 7)  # points 0, 2, 6
    assert r["all"]["mirror_allowed"] == pytest.approx(5 / 7)  # and 3, 4
    assert r["all"]["wrong_side"] == pytest.approx(2 / 5)
    lat = r["lateral"]  # d > 0.1: points 2-5
    assert (lat["points"], lat["strict"], lat["wrong_side"]) == (4, 0.25, pytest.approx(2 / 3))
    assert sum(b["points"] for b in r["bins"]) == 7
    first = r["bins"][0]
    assert (first["d_mirror_hi"], first["points"], first["strict"]) == (0.05, 2, 0.5)


def test_binned_says_what_it_expected():
    with pytest.raises(ValueError, match=r"expected three \(S,\) arrays"):
        binned(np.zeros(3), np.zeros(4), np.zeros(3))


def test_side_blind_bound_on_a_mirror_symmetric_mesh():
    """A matcher that is exact up to the reflection and picks the side by a coin flip
    scores the bound, and puts half of its matches on lateral points on the wrong side."""
    import potpourri3d as pp3d

    s = mirror_symmetric(4)
    sigma = reflection_permutation(s)
    assert s.faces is not None
    area = (
        0.5
        * np.linalg.norm(
            np.cross(*(s.vertices[s.faces[:, 1:]] - s.vertices[s.faces[:, :1]]).transpose(1, 0, 2)),
            axis=1,
        ).sum()
    )
    solver = pp3d.MeshHeatMethodDistanceSolver(s.vertices / np.sqrt(area), s.faces)
    rng = np.random.default_rng(0)
    pts = rng.choice(s.n_vertices, size=400, replace=False)
    geo = np.stack([solver.compute_distance(int(v)) for v in pts])
    geo_sym = np.stack([solver.compute_distance(int(v)) for v in sigma[pts]])
    rows = np.arange(len(pts))
    d_mirror = geo[rows, sigma[pts]]
    flip = rng.random(len(pts)) < 0.5
    p2p = np.where(flip, sigma[pts], pts)
    r = binned(geo[rows, p2p], geo_sym[rows, p2p], d_mirror)
    bound = side_blind_bound(d_mirror)
    assert 0.5 < bound < 1.0
    # the realised score is the bound's expectation evaluated on these coin flips
    expected = np.mean(~flip | (d_mirror <= 0.05))
    assert r["all"]["strict"] == pytest.approx(expected, abs=1e-12)
    assert abs(r["all"]["strict"] - bound) < 3 * 0.5 / np.sqrt(len(pts))
    assert r["all"]["mirror_allowed"] == 1.0
    lat = d_mirror > 0.1
    assert abs(r["lateral"]["wrong_side"] - flip[lat].mean()) < 1e-12
    assert abs(r["lateral"]["wrong_side"] - 0.5) < 3 * 0.5 / np.sqrt(lat.sum())
