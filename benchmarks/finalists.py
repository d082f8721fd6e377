"""How to choose among fmap initialisations that none is accepted for: every candidate of
:data:`lscnn.matching.CANDIDATES` finished on its own, on the robustness validation variants.

For every pair, each candidate is matched alone (``candidates=(name,)``, ``accept=0``,
``take=0``: its refined map polished, repaired and polished again, as
:func:`lscnn.matching.match` finishes a winner where none was accepted) and its energy
(:func:`lscnn.matching.map_energy`, of the refined map as ranked), the landmark
disagreement of its finished map (:func:`lscnn.fmap.landmark_disagreement`), that map's
:func:`lscnn.fmap.map_gap` to the descriptors' nearest-neighbour map and its error are
recorded. The summary replays the pipeline's waves (the first accepted candidate in order,
energy below :data:`WAVE_ACCEPT`, wins) and, where none is accepted, compares choosing
rules: the lowest energy, the lowest energy times disagreement among the ``t`` candidates
of lowest energy (also among those of them that :func:`lscnn.matching.agreeing` keeps,
as served at :data:`lscnn.matching.AGREEMENT`), and the best map (an oracle). Errors are
the robustness benchmark's (``benchmarks.robustness.score``: mean geodesic error over
sqrt(area) at 1000 template points); ``served`` is the default pipeline's own error.

    python -m benchmarks.finalists --sets scape_r --variants holes_10 clean noise_0.5 \\
        partial_75 --pairs 10 --out benchmarks/results/val/finalists_scape_r.json

``--served RUN BEFORE`` instead combines two runs of ``benchmarks.repair`` on the same pairs
into the cells of the pipeline that compares finalists where none is accepted and repairs
nothing else: ``RUN`` (``--against lowest-energy``, every map repaired) on the pairs whose
finalists were compared, ``BEFORE`` (a pipeline that repaired only unaccepted maps and had
the same candidates and model) elsewhere, where both run the same deterministic code:

    python -m benchmarks.finalists --served benchmarks/results/val/finalists.json \\
        benchmarks/results/val/repair_cuts.json --out benchmarks/results/val/finalists_served.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks import robustness as rb
from benchmarks.acceptance import first_accepted

Row = Mapping[str, Any]

#: The energy below which the replayed waves accept a candidate: the pipeline's acceptance
#: when the committed runs were made (``benchmarks.acceptance`` replays the one served).
WAVE_ACCEPT = 0.06


def choose(
    row: Row, score: Callable[[Mapping[str, float]], float], top: int, agreement: float | None
) -> str:
    """The candidate the pipeline's waves take, with ``score`` among the ``top`` of lowest
    energy where none is accepted (with ``agreement``, among those of them that
    :func:`lscnn.matching.agreeing` keeps)."""
    from lscnn.matching import CANDIDATES, agreeing

    first = first_accepted(row, WAVE_ACCEPT)
    if first is not None:
        return first[0]
    c = row["candidates"]
    lowest = sorted(CANDIDATES, key=lambda n: c[n]["energy"])[:top]
    if agreement is not None:
        lowest = agreeing({n: c[n]["gap"] for n in lowest}, agreement)
    return min(lowest, key=lambda n: score(c[n]))


def summary(rows: Sequence[Row]) -> dict[str, dict[str, float]]:
    """Mean error per ``set/variant`` and choosing rule, with the sum over the cells."""
    from lscnn.matching import AGREEMENT

    def product(c: Mapping[str, float]) -> float:
        return c["energy"] * c["disagreement"]

    Rule = tuple[Callable[[Mapping[str, float]], float], int, float | None]
    rules: dict[str, Rule] = {
        "lowest energy": (lambda c: c["energy"], 6, None),
        **{f"energy x disagreement, {t} finalists": (product, t, None) for t in (2, 3, 4, 6)},
        **{
            f"energy x disagreement, 4 finalists, gap <= {a} x smallest": (product, 4, a)
            for a in sorted({1.25, AGREEMENT, 2.0})
        },
        "oracle": (lambda c: c["error"], 6, None),
    }
    cells: dict[str, dict[str, list[float]]] = {}
    for r in rows:
        cell = cells.setdefault(f"{r['set']}/{r['variant']}", {"served": []})
        cell["served"].append(r["served"])
        for name, (score, top, agreement) in rules.items():
            chosen = choose(r, score, top, agreement)
            cell.setdefault(name, []).append(r["candidates"][chosen]["error"])
    out = {key: {k: float(np.mean(v)) for k, v in cell.items()} for key, cell in cells.items()}
    out["sum"] = {k: float(sum(cell[k] for cell in out.values())) for k in next(iter(out.values()))}
    return out


def served_cells(run: Mapping[str, Any], before: Mapping[str, Any]) -> dict[str, dict[str, float]]:
    """Mean error per set and variant of the pipeline ``--served`` describes."""
    out: dict[str, dict[str, float]] = {}
    for set_name, cells in run["results"].items():
        for variant, cell in cells.items():
            earlier = {tuple(r["pair"]): r for r in before["results"][set_name][variant]["pairs"]}
            errors = [
                r["error"]
                if r["init_lowest_energy"] is not None
                else earlier[tuple(r["pair"])]["error"]
                for r in cell["pairs"]
            ]
            out.setdefault(set_name, {})[variant] = float(np.mean(errors))
    return out


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--served", nargs=2, type=Path, metavar=("RUN", "BEFORE"))
    parser.add_argument("--sets", nargs="+", default=list(rb.SETS), choices=rb.SETS)
    parser.add_argument("--variants", nargs="+", default=list(rb.VARIANTS), choices=rb.VARIANTS)
    parser.add_argument("--pairs", type=int, default=10)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    given = sys.argv[1:] if argv is None else argv
    if args.served:
        run, before = (json.loads(p.read_text()) for p in args.served)
        cells = served_cells(run, before)
        total = sum(v for c in cells.values() for v in c.values())
        result = {"command": "python -m benchmarks.finalists " + " ".join(given), "results": cells}
        args.out.write_text(json.dumps({**result, "sum": total}, indent=1))
        print(json.dumps(cells, indent=1), f"sum {total:.4f}")
        return

    import lscnn.api as api
    from lscnn import fmap, matching
    from lscnn.shape import Shape

    last: dict[str, Any] = {}

    def correspond(src: Shape, tgt: Shape, **kw: Any) -> Any:
        def stage(*a: Any, **k: Any) -> Any:
            k.update(kw)
            last["args"], last["kwargs"], last["match"] = a, k, matching.match(*a, **k)
            return last["match"]

        api.match = stage
        return api.correspond(src, tgt)

    pts = rb.template_points(5000, 1000)
    rows: list[dict[str, Any]] = []
    t_start = time.perf_counter()
    for set_name in args.sets:
        shapes = rb.load_set(set_name, "val")
        for variant in args.variants:
            for i, j in rb.chosen_pairs(args.pairs, len(shapes)):
                case = rb.make_case(set_name, variant, shapes[i], shapes[j], pts)
                src = Shape(case.source.vertices, case.source.faces)
                tgt = Shape(case.target.vertices, case.target.faces)
                served = correspond(src, tgt)
                # every candidate's match sees the same working shapes and descriptors
                _, e1, _, e2 = last["args"][:4]
                nn_12 = fmap.nn_correspondence(e1, e2)
                vertices2 = last["kwargs"]["vertices2"]
                row: dict[str, Any] = {
                    "set": set_name,
                    "variant": variant,
                    "pair": [shapes[i].name, shapes[j].name],
                    "served": rb.score(case, np.asarray(served.p2p_12))["mean_error"],
                    "served_init": served.init,
                    "candidates": {},
                }
                for name in matching.CANDIDATES:
                    alone = correspond(src, tgt, candidates=(name,), accept=0.0, take=0.0)
                    s1, s2 = last["args"][0], last["args"][2]
                    p2p = last["match"].p2p_12
                    disagreement = fmap.landmark_disagreement(
                        p2p, s1.evals, s1.evecs, s2.evals, s2.evecs, k=100
                    )
                    row["candidates"][name] = {
                        "energy": last["match"].energies[name],
                        "disagreement": disagreement,
                        "gap": fmap.map_gap(p2p, nn_12, vertices2, s2.mass),
                        "error": rb.score(case, np.asarray(alone.p2p_12))["mean_error"],
                    }
                rows.append(row)
                print(f"{set_name} {variant} {row['pair']}: served {row['served']:.4f}", flush=True)
    out = {
        "command": "python -m benchmarks.finalists " + " ".join(given),
        "split": "val",
        "pairs_per_set": args.pairs,
        "summary": summary(rows),
        "rows": rows,
        "elapsed_seconds": time.perf_counter() - t_start,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=1))
    print(json.dumps(out["summary"], indent=1))


if __name__ == "__main__":
    main()
