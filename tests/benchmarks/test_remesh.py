"""Descriptors agree at corresponding points of a FAUST shape and its
remeshed FAUST_r twin (different connectivity, different scale)."""

from __future__ import annotations

from conftest import needs_data

from benchmarks.remesh_consistency import consistency


def test_faust_vs_faust_r_true_pairs_much_closer_than_random():
    """Measured for tr_reg_080 at K = 100 (ratio of median distances, true /
    random): HKS 0.03, WKS 0.14, geometry vectors 0.22. Run
    ``python benchmarks/remesh_consistency.py`` for more shapes and K = 300."""
    needs_data("FAUST", "off", "tr_reg_080.off")
    needs_data("FAUST_r", "corres", "tr_reg_080.vts")
    res = consistency("tr_reg_080", k=100)
    assert res["hks"]["ratio"] < 0.1, res
    assert res["wks"]["ratio"] < 0.3, res
    assert res["geovec"]["ratio"] < 0.4, res
