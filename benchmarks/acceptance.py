"""When to accept an fmap initialisation: every candidate taken as if accepted, on the
robustness validation variants of people and on the synthetic creatures.

For every pair, recorded:

- ``served``: the default pipeline's error and winner;
- ``compared``: the error of the map the pipeline returns where no candidate is accepted
  (``accept=0``, ``take=0``, ``consensus=None``: every candidate fitted, the finalists
  finished and compared);
- per candidate of :data:`lscnn.matching.CANDIDATES`, matched alone as an accepted map
  (``candidates=(name,)``, ``accept=inf``: polished, no repair): the energy of its refined
  map as ranked (:func:`lscnn.matching.map_energy`), the landmark disagreement
  (:func:`lscnn.fmap.landmark_disagreement`) of that map and of the polished one, the
  polished map's energy, and its error.

The summary replays acceptance rules ``accept/take`` on these rows exactly: the waves of
two in order, stopping after the first that holds a candidate of energy below ``accept``
(the first such in order wins); where none has, the candidate of lowest energy wins if it
is below ``take``, else the ``compared`` map. The landmark disagreements are recorded to
test them as a check on accepted maps. The rules replayed are those of energy alone; the
``served`` map also follows the consensus of two candidates (:data:`lscnn.matching.CONSENSUS_GAP`,
``benchmarks.consensus``), which the replay leaves out. Errors are the robustness benchmark's (mean
geodesic error over sqrt(area) at 1000 points, ``benchmarks.robustness.score``;
creatures: ``benchmarks.creatures.case_of``).

    python -m benchmarks.acceptance --sets faust_r --variants clean noise_0.5 --pairs 10 \\
        --out benchmarks/results/val/acceptance_faust_r.json
    python -m benchmarks.acceptance --sets creatures --variants clean holes_10 \\
        --out benchmarks/results/val/acceptance_creatures.json
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks import robustness as rb

Row = Mapping[str, Any]

#: Rules replayed by the summary: (accept, take).
RULES: tuple[tuple[float, float], ...] = (
    (0.06, 0.06),
    (0.03, 0.03),
    *((a, 0.06) for a in (0.02, 0.025, 0.03, 0.035, 0.04)),
)


def first_accepted(row: Row, accept: float) -> tuple[str, int] | None:
    """The candidate the pipeline's waves of two accept (the first in order of energy below
    ``accept``, in the first wave that holds one) and the candidates fitted by then; None
    where none is below ``accept``."""
    from lscnn.matching import CANDIDATES

    c = row["candidates"]
    for end in range(2, len(CANDIDATES) + 2, 2):
        ok = [n for n in CANDIDATES[:end] if c[n]["energy"] < accept]
        if ok:
            return ok[0], min(end, len(CANDIDATES))
    return None


def replay(row: Row, accept: float, take: float) -> tuple[str, float, int]:
    """The winner under a rule (``"compared"`` where none is accepted), its error, and the
    candidates fitted."""
    from lscnn.matching import CANDIDATES

    c = row["candidates"]
    first = first_accepted(row, accept)
    if first is not None:
        return first[0], c[first[0]]["error"], first[1]
    lowest = min(CANDIDATES, key=lambda n: c[n]["energy"])
    if c[lowest]["energy"] < take:
        return lowest, c[lowest]["error"], len(CANDIDATES)
    return "compared", row["compared"], len(CANDIDATES)


def summary(rows: Sequence[Row]) -> dict[str, Any]:
    """Mean error per cell and rule, with the share of pairs that reach the comparison and
    the mean number of candidates fitted."""
    cells: dict[str, list[Row]] = {}
    for r in rows:
        cells.setdefault(f"{r['set']}/{r['variant']}", []).append(r)
    out: dict[str, Any] = {}
    for key, rs in cells.items():
        cell: dict[str, Any] = {
            "served": float(np.mean([r["served"] for r in rs])),
            "compared": float(np.mean([r["compared"] for r in rs])),
            "best alone": float(
                np.mean([min(c["error"] for c in r["candidates"].values()) for r in rs])
            ),
        }
        for accept, take in RULES:
            got = [replay(r, accept, take) for r in rs]
            cell[f"{accept}/{take}"] = float(np.mean([e for _, e, _ in got]))
            cell[f"{accept}/{take} compared"] = float(np.mean([w == "compared" for w, _, _ in got]))
            cell[f"{accept}/{take} fitted"] = float(np.mean([n for _, _, n in got]))
        out[key] = cell
    out["sum"] = {
        k: float(sum(cell[k] for cell in out.values()))
        for k in next(iter(out.values()))
        if not k.endswith(("compared", "fitted"))
    }
    return out


def cases(
    sets: Sequence[str], variants: Sequence[str], n_pairs: int
) -> Iterator[tuple[str, str, list[str], Any]]:
    """``(set, variant, pair names, Case)`` for every pair asked for."""
    pts = rb.template_points(5000, 1000)
    for set_name in sets:
        if set_name == "creatures":
            from benchmarks import creatures as cr

            posed = {c.name: [cr.posed(c, i) for i in range(cr.POSES)] for c in cr.CREATURES}
            for variant, c, (i, j) in itertools.product(variants, cr.CREATURES, cr.PAIRS):
                src, tgt = posed[c.name][i], posed[c.name][j]
                yield set_name, variant, [src.name, tgt.name], cr.case_of(src, tgt, variant)[0]
            continue
        shapes = rb.load_set(set_name, "val")
        for variant in variants:
            for i, j in rb.chosen_pairs(n_pairs, len(shapes)):
                names = [shapes[i].name, shapes[j].name]
                yield (
                    set_name,
                    variant,
                    names,
                    rb.make_case(set_name, variant, shapes[i], shapes[j], pts),
                )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", nargs="+", default=list(rb.SETS), choices=[*rb.SETS, "creatures"])
    parser.add_argument("--variants", nargs="+", default=list(rb.VARIANTS), choices=rb.VARIANTS)
    parser.add_argument("--pairs", type=int, default=10, help="pairs per people set and variant")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    given = sys.argv[1:] if argv is None else argv

    import lscnn.api as api
    from lscnn import fmap, matching
    from lscnn.shape import Shape

    pipeline = api.Pipeline(match_threads=1)
    seen: dict[str, Any] = {}

    def matched(src: Shape, tgt: Shape, ranked: bool = False, **kw: Any) -> Any:
        """``api.correspond`` with ``kw`` passed to its matching stage; with ``ranked``, the
        stage also records the candidate's map as ranked."""

        def stage(*a: Any, **k: Any) -> Any:
            k.update(kw, threads=1)
            seen["spectra"] = a[0], a[2]
            if ranked:
                seen["ranked"] = matching.match(*a, **{**k, "polish": False})
            seen["match"] = matching.match(*a, **k)
            return seen["match"]

        api.match = stage
        return api.correspond(src, tgt, pipeline=pipeline)

    def disagreement(p2p: Any) -> float:
        s1, s2 = seen["spectra"]
        return fmap.landmark_disagreement(p2p, s1.evals, s1.evecs, s2.evals, s2.evecs, k=100)

    rows: list[dict[str, Any]] = []
    t_start = time.perf_counter()
    for set_name, variant, names, case in cases(args.sets, args.variants, args.pairs):
        src = Shape(case.source.vertices, case.source.faces)
        tgt = Shape(case.target.vertices, case.target.faces)
        served = matched(src, tgt)
        compared = matched(src, tgt, accept=0.0, take=0.0, consensus=None)
        row: dict[str, Any] = {
            "set": set_name,
            "variant": variant,
            "pair": names,
            "served": rb.score(case, np.asarray(served.p2p_12))["mean_error"],
            "served_init": served.init,
            "compared": rb.score(case, np.asarray(compared.p2p_12))["mean_error"],
            "compared_init": compared.init,
            "candidates": {},
        }
        for name in matching.CANDIDATES:
            alone = matched(src, tgt, ranked=True, candidates=(name,), accept=np.inf)
            s1, s2 = seen["spectra"]
            final = seen["match"].p2p_12
            row["candidates"][name] = {
                "energy": seen["ranked"].energies[name],
                "disagreement_ranked": disagreement(seen["ranked"].p2p_12),
                "disagreement_polished": disagreement(final),
                "energy_polished": matching.map_energy(
                    final, s1.evals, s1.evecs, s1.mass, s2.evals, s2.evecs
                ),
                "error": rb.score(case, np.asarray(alone.p2p_12))["mean_error"],
            }
        rows.append(row)
        print(
            f"{set_name} {variant} {names}: served {row['served']:.4f} ({served.init}) "
            f"compared {row['compared']:.4f}",
            flush=True,
        )
    sums = summary(rows)
    out = {
        "command": "python -m benchmarks.acceptance " + " ".join(given),
        "split": "val (creatures: their 18 pairs)",
        "summary": sums,
        "rows": rows,
        "elapsed_seconds": time.perf_counter() - t_start,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=1))
    print(json.dumps(sums["sum"], indent=1))


if __name__ == "__main__":
    main()
