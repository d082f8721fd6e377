"""The evaluation protocol (lscnn.training.evaluate) and the symmetry analysis on shapes whose
answers are known: exact descriptors score 1, mirrored ones land on the mirror."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("torch")
from test_training import _mirrored_items

from lscnn.training.evaluate import evaluate, protocol_pairs
from lscnn.training.symmetry import analyse


def test_exact_and_mirrored_descriptors_score_what_they_must(tmp_path):
    items = _mirrored_items(3, 20)
    base = items[0].shape.vertices  # one coordinate per template vertex, shared by all items
    flipped = base * [-1.0, 1.0, 1.0]  # the reflection: vertex i gets vertex sigma(i)'s value

    def exact(item):
        return base.astype(np.float32)

    def mirrored(item):  # shape 0 as is, shapes 1 and 2 reflected
        return (base if item is items[0] else flipped).astype(np.float32)

    methods = {"exact": exact, "mirrored": mirrored}
    res = evaluate(items, methods, n_points=200, progress=False, geo_cache=tmp_path)
    assert res["exact"]["pairs"] == 3
    assert res["exact"]["acc_r005"] == 1.0 and res["exact"]["cmc1"] == 1.0
    assert res["exact"]["mean_geodesic_error"] < 1e-6 and res["exact"]["flip_share"] == 0.0
    # per-pair hits, in the order of protocol_pairs: exact hits everywhere for "exact";
    # "mirrored" is exact on pair (1, 2) only, and its per-pair hits add up to its scores
    assert protocol_pairs(3) == [(0, 1), (0, 2), (1, 2)]
    assert res["exact"]["per_pair"] == {"acc_r005": [200] * 3, "cmc1": [200] * 3}
    per = res["mirrored"]["per_pair"]
    assert per["cmc1"][2] == 200 and per["acc_r005"][2] == 200
    assert sum(per["acc_r005"]) / 600 == pytest.approx(res["mirrored"]["acc_r005"])
    assert sum(per["cmc1"]) / 600 == pytest.approx(res["mirrored"]["cmc1"])
    sym = analyse(items, methods, n_points=200, geo_cache=tmp_path)
    # pairs (0, 1) and (0, 2) land on the mirror; pair (1, 2) is exact
    near = np.array([b["points"] for b in sym["methods"]["mirrored"]["bins"]])[0] / 600
    lateral = sym["share_lateral"]
    m = sym["methods"]["mirrored"]
    assert m["all"]["mirror_allowed"] == 1.0
    assert m["all"]["strict"] == pytest.approx(res["mirrored"]["acc_r005"])
    assert res["mirrored"]["flip_share"] == pytest.approx(1.0 - m["all"]["strict"])
    assert m["lateral"]["wrong_side"] == pytest.approx(2 / 3)
    assert m["all"]["strict"] >= 1 / 3 + 2 / 3 * near - 1e-12
    assert 0.5 < lateral < 1.0 and sym["methods"]["exact"]["all"]["strict"] == 1.0
