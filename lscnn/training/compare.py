"""Is one method ahead of another on a test set, or inside the noise of its shapes?

    python -m lscnn.training.compare benchmarks/results/eval/faust_faust_r-trained__faust.json

A test set is a handful of shapes (FAUST test: 20), and every pair of them is
scored, so the 190 pair scores are not independent: a shape that one method
reads badly drags down all 19 of its pairs. The shape bootstrap resamples the
*shapes* with replacement (the pairs follow: a pair of distinct drawn shapes
counts once per combination of their copies, a shape never pairs with itself)
and recomputes the difference of the two methods' scores on the same draw.
It treats the shapes as exchangeable, so it does not capture variation between
subjects beyond what the test subjects show (FAUST test has two subjects); it
is the spread a test set of this size leaves, not a statement about new people.

For each comparison ``a:b`` and metric (``acc_r005``: share of matches within
0.05 of the ground truth; ``cmc1``: share of exact hits) it reports the
difference a − b on the test set, its 95% percentile interval, and
``share_a_ahead``, the share of bootstrap draws where a scores above b.

Reads an evaluation JSON of ``lscnn.training.evaluate`` (it needs the per-pair hits
that the evaluator writes), writes ``<out>/compare__<tag>__<test>.json``.
"""

from __future__ import annotations

import argparse
import json
import logging
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from lscnn.training.data import RESULTS_DIR

log = logging.getLogger(__name__)

RESULTS = RESULTS_DIR / "significance"
#: The issue's ordering on FAUST test, as comparisons a:b that claim a >= b.
ORDERING = ("lscnn2:lscnn1", "lscnn1:nn1", "nn1:osd", "osd:hks", "osd:wks")
METRICS = ("acc_r005", "cmc1")


def shape_bootstrap(
    hits_a: NDArray,
    hits_b: NDArray,
    pairs: NDArray[np.int64],
    n_shapes: int,
    points: int,
    n_boot: int = 10000,
    seed: int = 0,
) -> dict[str, float]:
    """Difference of two methods' scores and its spread under resampling of shapes.

    Parameters
    ----------
    hits_a, hits_b : (R,) int
        Hits of methods a and b on each pair (out of ``points`` matches).
    pairs : (R, 2) int
        The two shapes of each pair, indices in ``0 .. n_shapes - 1``.
    n_shapes : int
    points : int
        Matches scored per pair.
    n_boot : int
    seed : int

    Returns
    -------
    dict
        ``a``, ``b``: the two scores; ``diff``: a − b; ``ci_low``, ``ci_high``: the
        2.5% and 97.5% percentiles of the bootstrap difference; ``share_a_ahead``:
        the share of draws with a − b > 0; ``n_boot``.
    """
    a = np.asarray(hits_a, dtype=np.float64)
    b = np.asarray(hits_b, dtype=np.float64)
    ij = np.asarray(pairs, dtype=np.int64)
    if a.shape != b.shape or a.ndim != 1 or ij.shape != (a.size, 2):
        raise ValueError(
            f"expected hits (R,) and (R,) with pairs (R, 2), got {a.shape}, {b.shape}, {ij.shape}"
        )
    if ij.size and (ij.min() < 0 or ij.max() >= n_shapes or np.any(ij[:, 0] == ij[:, 1])):
        raise ValueError(f"expected pairs of distinct shapes in 0..{n_shapes - 1}")
    if points < 1 or n_boot < 1:
        raise ValueError(f"expected points >= 1 and n_boot >= 1, got {points} and {n_boot}")
    rng = np.random.default_rng(seed)
    draws = rng.integers(0, n_shapes, size=(n_boot, n_shapes))
    counts = np.zeros((n_boot, n_shapes))
    np.add.at(counts, (np.arange(n_boot)[:, None], draws), 1.0)
    # a pair of distinct shapes appears once per combination of their copies
    w = counts[:, ij[:, 0]] * counts[:, ij[:, 1]]  # (n_boot, R)
    total = w.sum(axis=1) * points
    ok = total > 0  # a draw of one shape repeated has no pairs
    diff_boot = (w[ok] @ (a - b)) / total[ok]
    return {
        "a": float(a.sum() / (a.size * points)),
        "b": float(b.sum() / (b.size * points)),
        "diff": float((a - b).sum() / (a.size * points)),
        "ci_low": float(np.percentile(diff_boot, 2.5)),
        "ci_high": float(np.percentile(diff_boot, 97.5)),
        "share_a_ahead": float(np.mean(diff_boot > 0)),
        "n_boot": int(ok.sum()),
    }


def compare(
    report: dict[str, Any], comparisons: list[str], n_boot: int = 10000, seed: int = 0
) -> dict[str, dict[str, dict[str, float]]]:
    """Every comparison ``a:b`` of an evaluation report, for both metrics."""
    if "pairs" not in report:
        raise ValueError(
            "expected an evaluation JSON with per-pair hits (written by lscnn.training.evaluate "
            "since the shape bootstrap was added), got one without 'pairs': evaluate again"
        )
    res = report["results"]
    pairs = np.asarray(report["pairs"], dtype=np.int64)
    out: dict[str, dict[str, dict[str, float]]] = {}
    for spec in comparisons:
        name_a, sep, name_b = spec.partition(":")
        if not sep or name_a not in res or name_b not in res:
            raise ValueError(f"expected A:B with A and B among {sorted(res)}, got {spec!r}")
        out[spec] = {}
        for metric in METRICS:
            points = res[name_a]["points_per_pair"]
            out[spec][metric] = shape_bootstrap(
                np.asarray(res[name_a]["per_pair"][metric]),
                np.asarray(res[name_b]["per_pair"][metric]),
                pairs,
                len(report["shapes"]),
                points,
                n_boot,
                seed,
            )
    return out


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter
    )
    parser.add_argument("report", type=Path, help="an evaluation JSON of lscnn.training.evaluate")
    parser.add_argument(
        "--comparisons",
        nargs="+",
        default=None,
        help="A:B claims that A >= B; default: the paper's ordering among the methods present",
    )
    parser.add_argument("--boot", type=int, default=10000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    report = json.loads(args.report.read_text())
    present = set(report["results"])
    comparisons = args.comparisons or [c for c in ORDERING if set(c.split(":")) <= present]
    res = compare(report, comparisons, args.boot, args.seed)
    for spec, by_metric in res.items():
        for metric, r in by_metric.items():
            log.info(
                "%-14s %-8s %.4f - %.4f = %+.4f  95%% [%+.4f, %+.4f]  ahead in %.1f%% of draws",
                spec,
                metric,
                r["a"],
                r["b"],
                r["diff"],
                r["ci_low"],
                r["ci_high"],
                100 * r["share_a_ahead"],
            )
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / f"compare__{report['tag']}__{report['test']}.json"
    path.write_text(
        json.dumps(
            {
                "report": str(args.report),
                "test": report["test"],
                "tag": report["tag"],
                "command": "python -m lscnn.training.compare "
                + " ".join(argv or __import__("sys").argv[1:]),
                "bootstrap": "resampling the test shapes with replacement, pairs of distinct "
                "drawn shapes weighted by the product of their copies; 95% percentile interval",
                "comparisons": res,
            },
            indent=1,
        )
    )
    log.info("wrote %s", path)


if __name__ == "__main__":
    main()
