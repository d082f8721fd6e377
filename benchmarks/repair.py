"""What the landmark repair, the comparison of finalists, or the polish of parts, of
:func:`lscnn.matching.match` changes, on the robustness validation variants.

Each pair is matched by the library (``lscnn.api.correspond``, the service's pipeline in
this process). With ``--against unrepaired`` (the default), where the repair matched part
of the source again (``repaired > 0``), the pair is matched again with ``repair=False``;
with ``--against lowest-energy``, where finalists were compared (no candidate accepted),
it is matched again with ``finalists=1`` (the candidate of lowest energy, finished the
same way); with ``--against complete``, where the source was matched as a part of the
target (``slope < PART_SLOPE``), it is matched again with ``parts=False``; with
``--against one-way``, where the target was matched as a part of the source
(``reversed``), it is matched again with ``reverse=False``; every row records the
winner's ``slope`` and ``reversed``. So both columns come from one run; elsewhere the two
maps are the same.
Errors are the robustness benchmark's (``benchmarks.robustness.score``: mean geodesic
error over sqrt(area) at 1000 template points), on its validation shapes and variants;
``--model-dir`` serves other models.

    python -m benchmarks.repair --sets faust_r scape_r --pairs 10 \\
        --out benchmarks/results/val/repair.json
    python -m benchmarks.repair --against lowest-energy --sets faust_r scape_r --pairs 10 \\
        --out benchmarks/results/val/finalists.json
    python -m benchmarks.repair --against complete --sets faust_r --pairs 10 \\
        --out benchmarks/results/val/partial_faust_r.json  # and scape_r
    python -m benchmarks.repair --against one-way --sets faust_r scape_r --pairs 6 \\
        --out benchmarks/results/val/partial_target.json
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks import robustness as rb
from benchmarks.rematch import rematched


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", nargs="+", default=list(rb.SETS), choices=rb.SETS)
    parser.add_argument("--variants", nargs="+", default=list(rb.VARIANTS), choices=rb.VARIANTS)
    parser.add_argument("--pairs", type=int, default=10)
    parser.add_argument("--model-dir", type=Path, default=None, help="default: shipped models")
    parser.add_argument(
        "--against",
        choices=("unrepaired", "lowest-energy", "complete", "one-way"),
        default="unrepaired",
    )
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)

    import lscnn.api as api
    from lscnn import matching

    stage: Callable[..., Any]
    if args.against == "unrepaired":
        stage = functools.partial(matching.match, repair=False)
        redo = lambda found: found.repaired > 0  # noqa: E731
    elif args.against == "one-way":

        def one_way(*a: Any, **kw: Any) -> Any:  # over the pipeline's own ``reverse``
            return matching.match(*a, **{**kw, "reverse": False})

        stage = one_way
        redo = lambda found: found.reversed  # noqa: E731
    elif args.against == "complete":
        stage = functools.partial(matching.match, parts=False)
        redo = lambda found: found.slope < matching.PART_SLOPE  # noqa: E731
    else:
        stage = functools.partial(matching.match, finalists=1)
        last: dict[str, Any] = {}

        def recorded(*a: Any, **kw: Any) -> Any:  # the pipeline's matching stage, kept
            last["match"] = matching.match(*a, **kw)
            return last["match"]

        api.match = recorded
        redo = lambda found: bool(last["match"].disagreements)  # noqa: E731
    tag = args.against.replace("-", "_")
    base = "error_" + tag

    def row(found: Any, err: float, again: Any, err_again: float) -> dict[str, Any]:
        return {
            "init": found.init,
            "init_" + tag: None if again is None else again.init,
            "repaired": found.repaired,
            "slope": found.slope,
            "reversed": found.reversed,
            "error": err,
            base: err_again,
        }

    registry = api.default_registry(args.model_dir) if args.model_dir else None
    results: dict[str, dict[str, Any]] = {s: {} for s in args.sets}
    t_start = time.perf_counter()
    runs = rematched(
        args.sets, args.variants, args.pairs, api.Pipeline(registry=registry),
        lambda found: stage if redo(found) else None, row,
    )  # fmt: skip
    for set_name, variant, rows, seconds in runs:
        mean = float(np.mean([r["error"] for r in rows]))
        mean_base = float(np.mean([r[base] for r in rows]))
        results[set_name][variant] = {
            "mean_error": mean,
            "mean_" + base: mean_base,
            "repaired_pairs": sum(r["repaired"] > 0 for r in rows),
            "matched_again": sum(r["init_" + tag] is not None for r in rows),
            "seconds_per_pair": seconds,
            "pairs": rows,
        }
        print(
            f"{set_name} {variant}: {mean_base:.4f} -> {mean:.4f} "
            f"({results[set_name][variant]['matched_again']} of {len(rows)} matched again)",
            flush=True,
        )
    given = sys.argv[1:] if argv is None else argv
    out = {
        "command": "python -m benchmarks.repair " + " ".join(given),
        "model_dir": None if args.model_dir is None else str(args.model_dir),
        "split": "val",
        "pairs_per_set": args.pairs,
        "results": results,
        "elapsed_seconds": time.perf_counter() - t_start,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=1))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
