"""The acceptance replay follows the pipeline's waves: the first accepted in order, else
the lowest energy of all where it is low enough, else the finalists' map."""

from benchmarks.acceptance import replay
from lscnn.matching import CANDIDATES


def row(energies, errors, compared=0.5):
    cands = {
        n: {"energy": e, "error": x} for n, e, x in zip(CANDIDATES, energies, errors, strict=True)
    }
    return {"candidates": cands, "compared": compared}


def test_the_first_accepted_in_order_wins_else_the_lowest_energy_else_the_finalists():
    r = row([0.05, 0.02, 0.01, 0.2, 0.04, 0.2], [0.3, 0.02, 0.01, 1, 0.04, 1])
    # the first wave holds one below 0.06: the first of it in order
    assert replay(r, 0.06, 0.06) == ("model+wks", 0.3, 2)
    # below 0.03: the second of the first wave
    assert replay(r, 0.03, 0.06) == ("model+wks@20", 0.02, 2)
    # below 0.015: only in the second wave
    assert replay(r, 0.015, 0.06) == ("wks", 0.01, 4)
    # none below 0.005: every candidate fitted, the lowest energy below 0.06 wins
    assert replay(r, 0.005, 0.06) == ("wks", 0.01, len(CANDIDATES))
    # nothing low enough: the finalists' map
    assert replay(r, 0.0, 0.0) == ("compared", 0.5, len(CANDIDATES))
