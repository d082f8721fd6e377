"""How :func:`lscnn.matching.match` tells parts from complete shapes, on validation pairs of
the same subject and of different subjects.

Every FAUST_r validation shape is of one subject (070–079), so the robustness benchmark's
validation pairs never pair two different bodies. Here they are paired with one pose of
each of seven training subjects too, in both directions
(:func:`benchmarks.robustness.cross_subject_set`; the models were trained on those shapes,
so their errors are optimistic, but whether a complete pair is taken for a part does not
depend on that); SCAPE_r is one subject. Each pair is built by
the robustness benchmark's builders (``benchmarks.robustness.make_case``) and matched by
the library (``lscnn.api.correspond``, the service's pipeline in this process, one thread).

Every row has the returned map's error (``benchmarks.robustness.score``), the winner's
``slope``, whether the pair was matched the other way (``reversed``) or as a part
(``slope < PART_SLOPE``), its seconds, and two readings of the returned map's functional
map (``C_21`` on 100 eigenpairs): in eigenfunction indices (:func:`lscnn.fmap.index_slope`)
and in eigenvalues (:func:`lscnn.fmap.spectral_slope` without the index gate, as it was
before it), computed here so that the same script runs against either version of the
library (``val/part_slopes_f91df61.json``: commit ``f91df61``, from a ``git archive`` with
``PYTHONPATH`` set to it, the two runs side by side on the same two cores).

    python -m benchmarks.part_slopes --out benchmarks/results/val/part_slopes.json
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from benchmarks import robustness as rb

VARIANTS = ("clean", "noise_0.5", "decimate_2k", "holes_10", "partial_75", "partial_target_75")


def slopes(c_21: NDArray[np.float64], evals1: NDArray, evals2: NDArray) -> tuple[float, float]:
    """(index slope, eigenvalue-ratio slope) of ``C_21`` over its columns 3..39."""
    energy = c_21[:, 3:40] ** 2
    cum = np.cumsum(energy, axis=0) / energy.sum(axis=0)[None, :]
    rows = np.minimum((cum < 0.5).sum(axis=0), c_21.shape[0] - 1)
    by_index = float(np.median(rows / np.arange(3, 40)))
    by_value = float(np.median(np.asarray(evals1)[rows] / np.asarray(evals2)[3:40]))
    return by_index, by_value


def pair_groups(set_name: str, n_intra: int) -> list[tuple[str, list[tuple[Any, Any]]]]:
    val = rb.load_set(set_name, "val")
    groups = [("same subject", [(val[i], val[j]) for i, j in rb.chosen_pairs(n_intra, len(val))])]
    if set_name == "faust_r":
        shapes, cross = rb.cross_subject_set()
        groups.append(("other subjects", [(shapes[i], shapes[j]) for i, j in cross]))
    return groups


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", nargs="+", default=list(rb.SETS), choices=rb.SETS)
    parser.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=rb.VARIANTS)
    parser.add_argument("--pairs", type=int, default=6, help="same-subject pairs per set")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)

    from threadpoolctl import threadpool_limits

    import lscnn.api as api
    from lscnn import fmap, matching
    from lscnn.shape import Shape

    threadpool_limits(1)
    outer: list[Any] = []
    first_match = api.match

    def spy(*a: Any, **kw: Any) -> Any:
        found = first_match(*a, **kw)
        outer.append((a, found))
        return found

    api.match = spy  # records the pipeline's match (the outer call: the first)
    pipe = api.Pipeline(match_threads=1)
    pts = rb.template_points(5000, 1000)
    rows = []
    for set_name in args.sets:
        for group, pairs in pair_groups(set_name, args.pairs):
            for variant in args.variants:
                for s, t in pairs:
                    case = rb.make_case(set_name, variant, s, t, pts)
                    src = Shape(case.source.vertices, case.source.faces)
                    tgt = Shape(case.target.vertices, case.target.faces)
                    outer.clear()
                    t0 = time.perf_counter()
                    found = api.correspond(src, tgt, pipeline=pipe)
                    seconds = time.perf_counter() - t0
                    (spec1, _, spec2, _), m = outer[0][0][:4], outer[0][1]
                    c_21 = fmap.fmap_from_p2p(m.p2p_12, spec2.evecs, spec1.evecs, spec1.mass, 100)
                    by_index, by_value = slopes(c_21, spec1.evals, spec2.evals)
                    row = {
                        "set": set_name, "group": group, "variant": variant,
                        "source": s.name, "target": t.name,
                        "mean_error": rb.score(case, np.asarray(found.p2p_12))["mean_error"],
                        "slope": m.slope, "reversed": m.reversed,
                        "as_part": m.slope < matching.PART_SLOPE, "init": m.init,
                        "slope_index": by_index, "slope_eigenvalues": by_value,
                        "seconds": seconds,
                    }  # fmt: skip
                    rows.append(row)
                    print(json.dumps(row), file=sys.stderr, flush=True)
    summary: dict[str, Any] = {}
    for row in rows:
        cell = summary.setdefault(row["set"], {}).setdefault(row["group"], {})
        cell.setdefault(row["variant"], []).append(row)
    for groups in summary.values():
        for cells in groups.values():
            for variant, got in cells.items():
                cells[variant] = {
                    "pairs": len(got),
                    "mean_error": float(np.mean([r["mean_error"] for r in got])),
                    "reversed": sum(r["reversed"] for r in got),
                    "as_part": sum(r["as_part"] for r in got),
                    "slope_index": [min(r["slope_index"] for r in got),
                                    max(r["slope_index"] for r in got)],
                    "slope_eigenvalues": [min(r["slope_eigenvalues"] for r in got),
                                          max(r["slope_eigenvalues"] for r in got)],
                    "median_seconds": statistics.median(r["seconds"] for r in got),
                }  # fmt: skip
    out = {
        "command": "python -m benchmarks.part_slopes " + " ".join(argv or sys.argv[1:]),
        "protocol": __doc__.split("\n\n")[1].replace("\n", " "),
        "summary": summary,
        "rows": rows,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=1) + "\n")
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
