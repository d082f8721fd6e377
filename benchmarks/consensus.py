"""What accepting the fmap initialisations that agree (:data:`lscnn.matching.CONSENSUS_GAP`)
changes, on the robustness validation variants of people and on the synthetic creatures.

Each pair is matched by the library (``lscnn.api.correspond``, the service's pipeline in
this process, two threads, one BLAS thread each) twice, warm (spectra and descriptors
cached by a first call):

- ``without``: ``consensus=None`` (every candidate fitted where none is accepted by its
  energy, the finalists finished and compared);
- ``agreed``: ``consensus=inf`` (where the pipeline passes one: between meshes): where
  no :data:`lscnn.matching.CONSENSUS` candidate is accepted by its energy, the one of
  lowest energy among them is, whatever the gaps between their maps.

For each, the error, the winner, the seconds of the call, the largest gap between their
maps (:attr:`lscnn.matching.Match.consensus` of the pipeline's first match) and the number
of matches the pipeline made (a part is matched again, a target that is a part the other
way). ``--without-from`` takes the ``without`` rows of pairs already in an earlier file
(that arm does not depend on the consensus candidates). The summary replays thresholds
``t`` exactly where the pipeline made one match: the ``agreed`` row where the gap is below
``t``, else the ``without`` row; pairs of several matches are counted apart (``not
replayed``). Errors are the robustness benchmark's
(``benchmarks.robustness.score``: mean geodesic error over sqrt(area) at 1000 points;
creatures: ``benchmarks.creatures.case_of``). ``faust_r_cross`` is the 14 pairs of a
FAUST_r validation shape and a training subject (``benchmarks.robustness.cross_subject_set``).
``--twins`` compares other candidates; ``--summary-only`` summarises a written file
again (with today's thresholds).

    python -m benchmarks.consensus --sets faust_r_cross scape_r creatures \\
        --variants clean noise_0.25 --out benchmarks/results/val/consensus.json
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks import acceptance
from benchmarks import robustness as rb

THRESHOLDS = (0.005, 0.0075, 0.01, 0.0125, 0.015, 0.02, 0.03, math.inf)


def cases(
    sets: Sequence[str], variants: Sequence[str]
) -> Iterator[tuple[str, str, list[str], Any]]:
    """``(set, variant, pair names, Case)``: the acceptance benchmark's pairs (10 per people
    set and variant), and the cross-subject FAUST_r pairs for ``faust_r_cross``."""
    pts = rb.template_points(5000, 1000)
    for set_name in sets:
        if set_name != "faust_r_cross":
            yield from acceptance.cases([set_name], variants, 10)
            continue
        shapes, pairs = rb.cross_subject_set()
        for variant in variants:
            for i, j in pairs:
                names = [shapes[i].name, shapes[j].name]
                case = rb.make_case("faust_r", variant, shapes[i], shapes[j], pts)
                yield set_name, variant, names, case


def summary(rows: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Per set and variant and threshold: mean error, median seconds, pairs agreed."""
    out: dict[str, Any] = {}
    for key in sorted({(r["set"], r["variant"]) for r in rows}):
        rs = [r for r in rows if (r["set"], r["variant"]) == key]
        one = [r for r in rs if r["without"]["matches"] == 1 and r["agreed"]["matches"] == 1]
        cell: dict[str, Any] = {"pairs": len(rs), "not replayed": len(rs) - len(one)}
        if one:
            cell["without"] = float(np.mean([r["without"]["error"] for r in one]))
            cell["without seconds"] = statistics.median(r["without"]["seconds"] for r in one)
            for t in THRESHOLDS:
                took = [r["agreed"] if r["agreed"]["gap"] < t else r["without"] for r in one]
                cell[f"<{t}"] = float(np.mean([x["error"] for x in took]))
                cell[f"<{t} seconds"] = statistics.median(x["seconds"] for x in took)
                cell[f"<{t} agreed"] = sum(r["agreed"]["gap"] < t for r in one)
        out[f"{key[0]}/{key[1]}"] = cell
    return out


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sets = [*rb.SETS, "faust_r_cross", "creatures"]
    parser.add_argument("--sets", nargs="+", default=sets, choices=sets)
    parser.add_argument("--variants", nargs="+", default=list(rb.VARIANTS), choices=rb.VARIANTS)
    parser.add_argument(
        "--twins", nargs="+", default=None, help="the candidates compared (default: CONSENSUS)"
    )
    parser.add_argument("--without-from", type=Path, default=None, help="earlier JSON")
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument(
        "--summary-only", action="store_true", help="summarise the rows of --out again"
    )
    args = parser.parse_args(argv)
    given = sys.argv[1:] if argv is None else argv
    if args.summary_only:
        report = json.loads(args.out.read_text())
        report["thresholds"] = [str(t) for t in THRESHOLDS]
        report["summary"] = summary(report["rows"])
        args.out.write_text(json.dumps(report, indent=1))
        return

    from threadpoolctl import threadpool_limits

    import lscnn.api as api
    from lscnn import matching
    from lscnn.shape import Shape

    threadpool_limits(1)  # as the service runs: one BLAS thread a core
    if args.twins is not None:
        matching.CONSENSUS = tuple(args.twins)

    pipeline = api.Pipeline()
    seen: list[Any] = []

    def matched(src: Shape, tgt: Shape, consensus: float | None) -> tuple[Any, float]:
        def stage(*a: Any, **k: Any) -> Any:
            # the pipeline's None (a point cloud's match) stays None
            found = matching.match(*a, **{**k, "consensus": k.get("consensus") and consensus})
            seen.append(found)
            return found

        api.match = stage
        seen.clear()
        t0 = time.perf_counter()
        try:
            return api.correspond(src, tgt, pipeline=pipeline), time.perf_counter() - t0
        finally:
            api.match = matching.match

    earlier: dict[tuple[str, ...], dict[str, Any]] = {}
    if args.without_from is not None:
        for r in json.loads(args.without_from.read_text())["rows"]:
            earlier[(r["set"], r["variant"], *r["pair"])] = r["without"]
    rows: list[dict[str, Any]] = []
    t_start = time.perf_counter()
    for set_name, variant, names, case in cases(args.sets, args.variants):
        src = Shape(case.source.vertices, case.source.faces)
        tgt = Shape(case.target.vertices, case.target.faces)
        api.correspond(src, tgt, pipeline=pipeline)  # spectra and descriptors cached
        row: dict[str, Any] = {"set": set_name, "variant": variant, "pair": names}
        for arm, consensus in (("without", None), ("agreed", math.inf)):
            if arm == "without" and (set_name, variant, *names) in earlier:
                row[arm] = earlier[(set_name, variant, *names)]
                continue
            found, seconds = matched(src, tgt, consensus)
            row[arm] = {
                "error": rb.score(case, np.asarray(found.p2p_12))["mean_error"],
                "init": found.init,
                "seconds": seconds,
                "gap": seen[0].consensus if seen else math.nan,
                "matches": len(seen),
            }
        rows.append(row)
        w, a = row["without"], row["agreed"]
        print(
            f"{set_name} {variant} {names}: without {w['error']:.4f} ({w['init']}, "
            f"{w['seconds']:.2f} s), agreed {a['error']:.4f} ({a['init']}, {a['seconds']:.2f} s, "
            f"gap {a['gap']:.4f}, {a['matches']} matches)",
            flush=True,
        )
    out = {
        "command": "python -m benchmarks.consensus " + " ".join(given),
        "split": "val (faust_r_cross: 14 pairs of two subjects; creatures: their 18 pairs)",
        "twins": list(matching.CONSENSUS),
        "thresholds": [str(t) for t in THRESHOLDS],
        "summary": summary(rows),
        "rows": rows,
        "elapsed_seconds": time.perf_counter() - t_start,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=1))
    print(json.dumps(out["summary"], indent=1))


if __name__ == "__main__":
    main()
