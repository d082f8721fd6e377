"""What the later fmap initialisations of :data:`lscnn.matching.CANDIDATES` change, on
the robustness validation variants.

Each pair is matched by the library (``lscnn.api.correspond``, the service's pipeline in
this process) with all of ``CANDIDATES``. Where the winner is one of the first ``--prefix``
candidates, the map is the one the shorter list gives (the waves are fitted in order and
stop at the first accepted candidate, so the first waves are the same work); where a later
candidate won, the pair is matched again with the first ``--prefix`` only. Errors are the
robustness benchmark's (``benchmarks.robustness.score``: mean geodesic error over
sqrt(area) at 1000 template points), on its validation shapes and variants.

    python -m benchmarks.candidates --prefix 4 --sets faust_r scape_r --pairs 10 \\
        --out benchmarks/results/val/candidates_third_wave.json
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
from benchmarks.rematch import rematched


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--prefix", type=int, default=4, help="candidates of the baseline")
    parser.add_argument("--sets", nargs="+", default=list(rb.SETS), choices=rb.SETS)
    parser.add_argument("--variants", nargs="+", default=list(rb.VARIANTS), choices=rb.VARIANTS)
    parser.add_argument("--pairs", type=int, default=10)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)

    import lscnn.api as api
    from lscnn import matching

    base = matching.CANDIDATES[: args.prefix]
    later = matching.CANDIDATES[args.prefix :]
    if not base or not later:
        parser.error(f"--prefix {args.prefix}: expected 1 to {len(matching.CANDIDATES) - 1}")
    short = functools.partial(matching.match, candidates=base)

    def row(found: Any, err: float, again: Any, err_again: float) -> dict[str, Any]:
        return {
            "init": found.init,
            "error": err,
            "init_baseline": found.init if again is None else again.init,
            "error_baseline": err_again,
        }

    results: dict[str, dict[str, Any]] = {s: {} for s in args.sets}
    t_start = time.perf_counter()
    runs = rematched(
        args.sets, args.variants, args.pairs, api.Pipeline(),
        lambda found: short if found.init in later else None, row,
    )  # fmt: skip
    for set_name, variant, rows, seconds in runs:
        mean = float(np.mean([r["error"] for r in rows]))
        mean_base = float(np.mean([r["error_baseline"] for r in rows]))
        results[set_name][variant] = {
            "mean_error": mean,
            "mean_error_baseline": mean_base,
            "later_won": sum(r["init"] in later for r in rows),
            "seconds_per_pair": seconds,
            "pairs": rows,
        }
        print(
            f"{set_name} {variant}: {mean_base:.4f} -> {mean:.4f} "
            f"({results[set_name][variant]['later_won']} of {len(rows)} won by {later})",
            flush=True,
        )
    given = sys.argv[1:] if argv is None else argv
    out = {
        "command": "python -m benchmarks.candidates " + " ".join(given),
        "candidates": list(matching.CANDIDATES),
        "baseline": list(base),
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
