"""The finalists' replay chooses as the pipeline does: the first accepted in order, else
among the four of lowest energy by energy x disagreement, with the WKS-only finalists far
from the nearest-neighbour map left out under the served rule."""

from benchmarks.finalists import choose, summary
from lscnn.matching import AGREEMENT, CANDIDATES


def product(c):
    return c["energy"] * c["disagreement"]


def row(energies, disagreements, gaps, errors):
    cands = {
        n: {"energy": e, "disagreement": d, "gap": g, "error": x}
        for n, e, d, g, x in zip(CANDIDATES, energies, disagreements, gaps, errors, strict=True)
    }
    return {"set": "faust_r", "variant": "scan", "candidates": cands, "served": 0.1}


# none accepted; the four of lowest energy: model+wks, model+wks@20, wks, wks@20.
# wks@20 has the lowest energy x disagreement but lies 0.15 from the nearest-neighbour map,
# more than AGREEMENT x the smallest gap (0.05)
TURNED = row(
    energies=[0.10, 0.11, 0.12, 0.30, 0.09, 0.40],
    disagreements=[0.05, 0.04, 0.06, 0.01, 0.03, 0.01],
    gaps=[0.05, 0.06, 0.07, 0.05, 0.15, 0.05],
    errors=[0.03, 0.04, 0.05, 0.2, 0.53, 0.3],
)


def test_the_served_rule_leaves_out_a_far_wks_finalist():
    assert choose(TURNED, product, 4, None) == "wks@20"
    assert choose(TURNED, product, 4, AGREEMENT) == "model+wks@20"  # 0.0044 < 0.005, 0.0072
    assert choose(TURNED, product, 4, 3.0) == "wks@20"  # 0.15 <= 3 x 0.05: kept


def test_an_accepted_candidate_wins_whatever_its_gap():
    accepted = row(
        energies=[0.2, 0.2, 0.02, 0.2, 0.2, 0.2],
        disagreements=[0.1] * 6,
        gaps=[0.05, 0.05, 0.5, 0.05, 0.05, 0.05],
        errors=[0.1, 0.1, 0.5, 0.1, 0.1, 0.1],
    )
    assert choose(accepted, product, 4, AGREEMENT) == "wks"


def test_the_summary_has_the_served_rule_per_cell_and_in_the_sum():
    out = summary([TURNED])
    served = f"energy x disagreement, 4 finalists, gap <= {AGREEMENT} x smallest"
    assert out["faust_r/scan"]["energy x disagreement, 4 finalists"] == 0.53
    assert out["faust_r/scan"][served] == 0.04
    assert out["faust_r/scan"]["oracle"] == 0.03
    assert out["sum"][served] == 0.04
