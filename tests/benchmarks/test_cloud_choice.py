"""``benchmarks.cloud_choice``: the replay of choosing rules on recorded rows."""

from __future__ import annotations

import pytest

from benchmarks.cloud_choice import RULES, replay


def _row(set_name, variant, tri, bare):
    keys = ("err", "e_bare", "e_tri", "d_bare", "d_tri", "hand")
    return {
        "set": set_name,
        "variant": variant,
        "tri": dict(zip(keys, tri, strict=True)),
        "bare": dict(zip(keys, bare, strict=True)),
    }


def test_replay_takes_each_rules_map_per_cell():
    rows = [
        # the bare map has the lower energy in the bare bases and is worse
        _row("a", "pc", (0.02, 0.10, 0.05, 0.03, 0.03, 1.0), (0.30, 0.08, 0.09, 0.02, 0.04, 1.0)),
        # the bare map has the lower energy in both bases and is better
        _row("a", "pc", (0.40, 0.20, 0.20, 0.05, 0.05, 1.0), (0.04, 0.10, 0.10, 0.06, 0.06, 1.0)),
        _row("b", "pc", (0.10, 0.10, 0.10, 0.01, 0.01, 1.0), (0.20, 0.20, 0.05, 0.01, 0.01, 1.0)),
        # a mirror image: lower energy, winding reversed
        _row("c", "pc", (0.03, 0.10, 0.10, 0.01, 0.01, 1.0), (0.45, 0.05, 0.05, 0.01, 0.01, -1.0)),
    ]
    got = replay(rows)
    assert set(got) == set(RULES)
    assert got["triangulated"] == pytest.approx(
        {"a/pc": 0.21, "b/pc": 0.10, "c/pc": 0.03, "sum": 0.34}
    )
    assert got["bare points"]["a/pc"] == pytest.approx(0.17)
    assert got["proper first, then energy, bare bases (served)"]["a/pc"] == pytest.approx(0.17)
    assert got["proper first, then energy, bare bases (served)"]["b/pc"] == pytest.approx(0.10)
    assert got["energy, triangulated bases"]["b/pc"] == pytest.approx(0.20)
    assert got["proper first, then energy, bare bases (served)"]["c/pc"] == pytest.approx(0.03)
    assert got["energy, bare bases"]["c/pc"] == pytest.approx(0.45)
    # an improper triangulated map gives way to a proper bare one of higher energy
    mirrored = _row(
        "d", "pc", (0.40, 0.05, 0.05, 0.01, 0.01, -1.0), (0.05, 0.10, 0.10, 0.01, 0.01, 1.0)
    )
    assert replay([mirrored])["proper first, then energy, bare bases (served)"]["d/pc"] == 0.05
    assert got["oracle"] == pytest.approx({"a/pc": 0.03, "b/pc": 0.10, "c/pc": 0.03, "sum": 0.16})
