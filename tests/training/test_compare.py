"""The shape bootstrap of lscnn.training.compare against cases whose answer is known."""

from __future__ import annotations

import numpy as np
import pytest

from lscnn.training.compare import compare, shape_bootstrap

N_SHAPES, POINTS = 20, 1000
PAIRS = np.array([(i, j) for i in range(N_SHAPES) for j in range(i + 1, N_SHAPES)])


def _hits(seed: int) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, POINTS, size=len(PAIRS))


def test_identical_methods_differ_by_exactly_zero():
    h = _hits(0)
    r = shape_bootstrap(h, h, PAIRS, N_SHAPES, POINTS, n_boot=500)
    assert r["diff"] == r["ci_low"] == r["ci_high"] == 0.0 and r["share_a_ahead"] == 0.0
    assert r["a"] == pytest.approx(h.mean() / POINTS)


def test_a_constant_lead_on_every_pair_survives_every_draw():
    b = _hits(1) // 2
    r = shape_bootstrap(b + 5, b, PAIRS, N_SHAPES, POINTS, n_boot=500)
    # every draw is a weighted mean of the same per-pair lead of 5 / 1000
    assert r["diff"] == pytest.approx(0.005)
    assert r["ci_low"] == pytest.approx(0.005) and r["ci_high"] == pytest.approx(0.005)
    assert r["share_a_ahead"] == 1.0


def test_a_lead_carried_by_one_shape_is_ahead_only_when_that_shape_is_drawn():
    b = _hits(2) // 2
    a = b + 7 * np.any(PAIRS == 0, axis=1)  # a is ahead on the 19 pairs of shape 0 only
    r = shape_bootstrap(a, b, PAIRS, N_SHAPES, POINTS, n_boot=40000, seed=3)
    assert r["diff"] == pytest.approx(7 * 19 / (190 * POINTS))
    # a draw holds shape 0 with probability 1 - (19/20)^20; otherwise the two are equal
    assert r["share_a_ahead"] == pytest.approx(1 - (19 / 20) ** 20, abs=0.01)
    assert r["ci_low"] == 0.0 and r["ci_high"] > r["diff"]


def test_bad_input_is_refused():
    h = _hits(4)
    with pytest.raises(ValueError, match="expected hits"):
        shape_bootstrap(h, h[:-1], PAIRS, N_SHAPES, POINTS)
    with pytest.raises(ValueError, match="distinct shapes"):
        shape_bootstrap(h[:1], h[:1], np.array([[3, 3]]), N_SHAPES, POINTS)
    report = {"results": {"x": {}, "y": {}}, "pairs": [], "shapes": []}
    with pytest.raises(ValueError, match="expected A:B"):
        compare(report, ["x:z"])
    with pytest.raises(ValueError, match="per-pair hits"):
        compare({"results": {}}, ["x:y"])
