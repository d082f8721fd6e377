"""What the landmark repair of :func:`lscnn.matching.match` changes, on the robustness
validation variants.

Each pair is matched by the library (``lscnn.api.correspond``, the service's pipeline in
this process). Where the repair matched part of the source again (``repaired > 0``), the
pair is matched again with ``repair=False``, so both columns come from one run; elsewhere
the two maps are the same. Errors are the robustness benchmark's
(``benchmarks.robustness.score``: mean geodesic error over sqrt(area) at 1000 template
points), on its validation shapes and variants; ``--model-dir`` serves other models.

    python -m benchmarks.repair --sets faust_r scape_r --pairs 10 \\
        --out benchmarks/results/val/repair.json
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks import robustness as rb


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", nargs="+", default=list(rb.SETS), choices=rb.SETS)
    parser.add_argument("--variants", nargs="+", default=list(rb.VARIANTS), choices=rb.VARIANTS)
    parser.add_argument("--pairs", type=int, default=10)
    parser.add_argument("--model-dir", type=Path, default=None, help="default: shipped models")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)

    import lscnn.api as api
    from lscnn import matching
    from lscnn.shape import Shape

    unrepaired = functools.partial(matching.match, repair=False)
    registry = api.default_registry(args.model_dir) if args.model_dir else None
    pipe = api.Pipeline(registry=registry)
    pts = rb.template_points(5000, 1000)
    results: dict[str, dict[str, Any]] = {}
    t_start = time.perf_counter()
    for set_name in args.sets:
        shapes = rb.load_set(set_name, "val")
        pairs = rb.chosen_pairs(args.pairs, len(shapes))
        results[set_name] = {}
        for variant in args.variants:
            rows = []
            t0 = time.perf_counter()
            for i, j in pairs:
                case = rb.make_case(set_name, variant, shapes[i], shapes[j], pts)
                src = Shape(case.source.vertices, case.source.faces)
                tgt = Shape(case.target.vertices, case.target.faces)
                found = api.correspond(src, tgt, pipeline=pipe)
                err = rb.score(case, np.asarray(found.p2p_12))["mean_error"]
                err_base = err
                if found.repaired > 0:
                    api.match = unrepaired  # the pipeline's matching stage, no repair
                    try:
                        again = api.correspond(src, tgt, pipeline=pipe)
                    finally:
                        api.match = matching.match
                    err_base = rb.score(case, np.asarray(again.p2p_12))["mean_error"]
                rows.append(
                    {
                        "pair": [shapes[i].name, shapes[j].name],
                        "init": found.init,
                        "repaired": found.repaired,
                        "error": err,
                        "error_unrepaired": err_base,
                    }
                )
            mean = float(np.mean([r["error"] for r in rows]))
            mean_base = float(np.mean([r["error_unrepaired"] for r in rows]))
            results[set_name][variant] = {
                "mean_error": mean,
                "mean_error_unrepaired": mean_base,
                "repaired_pairs": sum(r["repaired"] > 0 for r in rows),
                "seconds_per_pair": (time.perf_counter() - t0) / len(rows),
                "pairs": rows,
            }
            print(
                f"{set_name} {variant}: {mean_base:.4f} -> {mean:.4f} "
                f"({results[set_name][variant]['repaired_pairs']} of {len(rows)} repaired)",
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
