"""Point clouds matched triangulated and as bare points: which map a rule would return.

For ``fmap`` with a point cloud, :meth:`lscnn.api.Pipeline.correspond` matches the pair twice
(the clouds' ball-pivoting triangulations with the mesh model, and the bare points with the
cloud model) and returns a map of handedness +1 (:func:`lscnn.matching.map_handedness`) before
a mirror image, and of two maps of one handedness the one of lower
:func:`lscnn.matching.map_energy` in the bare points' eigenbases. This benchmark matches every
pair both ways through the library (the service's pipeline), scores both maps against the
ground truth and records, for each map, its energy and landmark disagreement
(:func:`lscnn.fmap.landmark_disagreement`) in both runs' eigenbases and its handedness, then
replays choosing rules on those rows:

    python -m benchmarks.cloud_choice --out benchmarks/results/val/cloud_choice.json

runs the FAUST_r pairs of two bodies (``benchmarks.robustness --split val_cross``, 14 pairs)
and the SCAPE_r validation pairs (``--split val``, 10 pairs), variants ``pc_both``,
``mesh_to_pc`` and ``pc_half`` (about 25 minutes on two cores). Validation pairs only: the
rule is chosen here.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks import robustness as rb

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = ROOT / "benchmarks/results/val/cloud_choice.json"
VARIANTS = ("pc_both", "mesh_to_pc", "pc_half")
POINTS = 1000

Row = dict[str, Any]
#: rule name -> does it return the bare points' map, given both maps' rows
RULES: dict[str, Callable[[Row, Row], bool]] = {
    "triangulated": lambda tri, bare: False,
    "bare points": lambda tri, bare: True,
    "proper first, then energy, bare bases (served)": lambda tri, bare: (
        bare["hand"] > tri["hand"]
        or (bare["hand"] == tri["hand"] and bare["e_bare"] < tri["e_bare"])
    ),
    "energy, bare bases, same handedness": lambda tri, bare: (
        bare["e_bare"] < tri["e_bare"] and bare["hand"] == tri["hand"]
    ),
    "energy, bare bases": lambda tri, bare: bare["e_bare"] < tri["e_bare"],
    "energy, triangulated bases": lambda tri, bare: bare["e_tri"] < tri["e_tri"],
    "energy, both bases": lambda tri, bare: (
        bare["e_bare"] + bare["e_tri"] < tri["e_bare"] + tri["e_tri"]
    ),
    "energy x disagreement, bare bases": lambda tri, bare: (
        bare["e_bare"] * bare["d_bare"] < tri["e_bare"] * tri["d_bare"]
    ),
    "disagreement, both bases": lambda tri, bare: (
        bare["d_bare"] + bare["d_tri"] < tri["d_bare"] + tri["d_tri"]
    ),
    "oracle": lambda tri, bare: bare["err"] < tri["err"],
}


def _disagreement(basis: Any, p2p_12: np.ndarray) -> float:
    """:func:`lscnn.fmap.landmark_disagreement` of a user map in ``basis``."""
    from lscnn import fmap

    sp1, sp2 = basis.sp1, basis.sp2
    p2p_on = basis.on_map(p2p_12)
    return fmap.landmark_disagreement(p2p_on, sp1.evals, sp1.evecs, sp2.evals, sp2.evecs, k=100)


def both_ways(pipe: Any, case: rb.Case) -> dict[str, Row]:
    """Both maps of one case, each with its error, energies and disagreements."""
    from lscnn.matching import map_handedness
    from lscnn.shape import Shape

    s1 = Shape(case.source.vertices, case.source.faces)
    s2 = Shape(case.target.vertices, case.target.faces)
    maps = pipe.maps((pipe.key(s1), s1), (pipe.key(s2), s2))
    if len(maps) != 2:
        raise RuntimeError(f"expected a cloud pair matched both ways, got {len(maps)} map")
    (tri, tri_basis), (bare, bare_basis) = maps
    out = {}
    for name, found in (("tri", tri), ("bare", bare)):
        out[name] = {
            "err": rb.score(case, found.p2p_12)["mean_error"],
            "e_bare": bare_basis.energy(found.p2p_12),
            "e_tri": tri_basis.energy(found.p2p_12),
            "d_bare": _disagreement(bare_basis, found.p2p_12),
            "d_tri": _disagreement(tri_basis, found.p2p_12),
            "hand": map_handedness(found.p2p_12, s1.vertices, s2.vertices),
            "model": found.model,
            "init": found.init,
        }
    return out


def _picked(bare_wins: Callable[[Row, Row], bool], row: Row) -> Row:
    return row["bare"] if bare_wins(row["tri"], row["bare"]) else row["tri"]


def replay(rows: Sequence[Row]) -> dict[str, dict[str, float]]:
    """Mean error of every rule per cell (``set/variant``), and their sum."""
    cells: dict[str, list[Row]] = {}
    for r in rows:
        cells.setdefault(f"{r['set']}/{r['variant']}", []).append(r)
    out: dict[str, dict[str, float]] = {}
    for rule, bare_wins in RULES.items():
        means = {
            cell: float(np.mean([_picked(bare_wins, r)["err"] for r in rs]))
            for cell, rs in cells.items()
        }
        means["sum"] = float(sum(means.values()))
        out[rule] = means
    return out


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=VARIANTS)
    args = parser.parse_args(argv)
    from tqdm import tqdm

    from lscnn.api import Pipeline

    pipe = Pipeline()
    rows: list[Row] = []
    for set_name in ("val_cross", "scape_r"):
        if set_name == "val_cross":
            shapes, pairs, data = (*rb.cross_subject_set(), "faust_r")
        else:
            shapes = rb.load_set(set_name, "val")
            pairs, data = rb.chosen_pairs(10, len(shapes)), set_name
        n_template = len(shapes[0].t2v)
        pts = rb.template_points(n_template, min(n_template, POINTS))
        for variant in args.variants:
            for i, j in tqdm(pairs, desc=f"{set_name} {variant}", file=sys.stderr):
                case = rb.make_case(data, variant, shapes[i], shapes[j], pts)
                row = {"set": set_name, "variant": variant, "pair": [i, j]}
                rows.append(row | both_ways(pipe, case))
    report = {
        "command": "python -m benchmarks.cloud_choice " + " ".join(argv or sys.argv[1:]),
        "pairs": "FAUST_r: benchmarks.robustness.cross_subject_set (val_cross, 14); SCAPE_r: "
        "the validation split's benchmarks.robustness.chosen_pairs(10)",
        "rules": replay(rows),
        "rows": rows,
    }
    args.out.write_text(json.dumps(report, indent=1))
    print(json.dumps(report["rules"], indent=1))


if __name__ == "__main__":
    main()
