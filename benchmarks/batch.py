"""``lscnn batch`` throughput over FAUST_r + SCAPE_r: one process, two, a two-worker Dask cluster.

For each engine (``--jobs 1``, ``--jobs 2``, ``--engine dask --jobs 2``: a
``LocalCluster`` of two one-thread worker processes), the real command line as a
subprocess, each in a fresh output folder (nothing cached between engines):

* ``lscnn batch describe SHAPES... -o DIR`` (model ``auto``: LSCNN2 when exported):
  shapes per minute;
* ``lscnn batch correspond --template T SHAPES... -o DIR`` (T the first FAUST_r
  shape; fmap): shapes per minute (one pair per shape; the template's spectrum is
  computed once, by the prepare task);
* the same command again with everything done: seconds to finish (everything skipped);
* the peak RSS of the processes that ran the items (``peak_rss_mb`` of ``report.json``;
  with ``--jobs 1`` the command's own process);
* whether every engine wrote the same bytes.

The speed-up is shapes per minute with two workers over one.

    python -m benchmarks.batch [--limit 6] [--out benchmarks/results/batch.json]

``--limit N`` takes the first N/2 shapes of each collection (N = 171: all of them).
"""

from __future__ import annotations

import argparse
import filecmp
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from lscnn.training.data import DATA_DIR

ROOT = Path(__file__).resolve().parents[1]
DATA = DATA_DIR  # $LSCNN_DATA
ENGINES: dict[str, list[str]] = {
    "jobs1": ["--jobs", "1"],
    "jobs2": ["--jobs", "2"],
    "dask2": ["--engine", "dask", "--jobs", "2"],
}


def shapes(limit: int | None) -> list[Path]:
    """FAUST_r then SCAPE_r shapes, ``limit`` in all (half from each)."""
    faust = sorted((DATA / "FAUST_r" / "off").glob("*.off"))
    scape = sorted((DATA / "SCAPE_r" / "off").glob("*.off"))
    if not faust or not scape:
        raise SystemExit(f"expected FAUST_r/off and SCAPE_r/off under {DATA}")
    if limit is None or limit >= len(faust) + len(scape):
        return faust + scape
    half = limit // 2
    return faust[: limit - half] + scape[:half]


def run(argv: list[str]) -> tuple[float, dict[str, Any]]:
    """Seconds the command took and its report (exit status 0 required)."""
    t0 = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "lscnn.cli", *argv], capture_output=True, text=True, check=False
    )
    seconds = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"{argv[:2]} exited {proc.returncode}:\n{proc.stderr[-3000:]}")
    out = Path(argv[argv.index("-o") + 1])
    return seconds, json.loads((out / "report.json").read_text())


def measure(name: str, argv: list[str], n_items: int) -> dict[str, Any]:
    seconds, report = run(argv)
    rerun, again = run(argv)
    assert again["summary"]["skipped"] == n_items, again["summary"]
    rss = [i["peak_rss_mb"] for i in report["items"] if i.get("peak_rss_mb")]
    return {
        "seconds": round(seconds, 2),
        "shapes_per_minute": round(60.0 * n_items / seconds, 2),
        "summary": report["summary"],
        "peak_rss_mb_per_worker": max(rss) if rss else None,
        "rerun_done_seconds": round(rerun, 2),
        "mean_item_seconds": round(sum(i["seconds"] for i in report["items"]) / n_items, 3),
    }


def same_outputs(a: Path, b: Path) -> bool:
    names = sorted(p.name for p in a.iterdir() if p.name != "report.json")
    if names != sorted(p.name for p in b.iterdir() if p.name != "report.json"):
        return False
    return all(filecmp.cmp(a / n, b / n, shallow=False) for n in names)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--limit", type=int, default=None, help="shapes (default all 171)")
    ap.add_argument("--model", default="auto")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "batch.json")
    ap.add_argument("--engines", nargs="+", choices=tuple(ENGINES), default=list(ENGINES))
    args = ap.parse_args(argv)
    inputs = shapes(args.limit)
    template = inputs[0]
    work = Path(tempfile.mkdtemp(prefix="lscnn-batch-bench-"))
    results: dict[str, Any] = {"describe": {}, "correspond_template": {}}
    try:
        for eng in args.engines:
            flags = [*ENGINES[eng], "--model", args.model]
            d = work / f"describe-{eng}"
            results["describe"][eng] = measure(
                eng, ["batch", "describe", *map(str, inputs), "-o", str(d), *flags], len(inputs)
            )
            print(eng, "describe", results["describe"][eng], flush=True)
            c = work / f"correspond-{eng}"
            argv_c = ["batch", "correspond", *map(str, inputs), "--template", str(template)]
            results["correspond_template"][eng] = measure(
                eng, [*argv_c, "-o", str(c), *flags], len(inputs) - 1
            )
            print(eng, "correspond", results["correspond_template"][eng], flush=True)
        for task, prefix in (("describe", "describe"), ("correspond_template", "correspond")):
            r = results[task]
            if "jobs1" in r:
                for eng in ("jobs2", "dask2"):
                    if eng in r:
                        r[f"speedup_1_to_{eng}"] = round(
                            r[eng]["shapes_per_minute"] / r["jobs1"]["shapes_per_minute"], 2
                        )
            first = work / f"{prefix}-{args.engines[0]}"
            r["outputs_equal_across_engines"] = all(
                same_outputs(first, work / f"{prefix}-{e}") for e in args.engines[1:]
            )
    finally:
        shutil.rmtree(work, ignore_errors=True)
    payload = {
        "benchmark": "lscnn batch describe / correspond --template over FAUST_r + SCAPE_r",
        "command": "python -m benchmarks.batch" + (f" --limit {args.limit}" if args.limit else ""),
        "n_shapes": len(inputs),
        "limit": args.limit,
        "template": template.name,
        "model": args.model,
        "engines": {e: " ".join(ENGINES[e]) for e in args.engines},
        "machine": {
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "load_avg_at_end": [round(x, 2) for x in os.getloadavg()],
        },
        **results,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(payload, indent=1) + "\n")
    print(json.dumps(payload, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
