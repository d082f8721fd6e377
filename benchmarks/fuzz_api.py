"""Schema fuzzing of the web service: schemathesis against ``openapi.yaml`` on a live server.

Starts ``lscnn serve`` (with an API key, a throw-away cache and no learned
models) unless ``--url`` names a running one, runs ``schemathesis run`` on the
committed ``openapi.yaml`` with the checks below, and writes a JSON summary
(``benchmarks/results/fuzz_api.json`` by default). Exit status 0 means no
failure: no 5xx, every response matches the schema (status code, content type,
headers, body), bad requests are refused, unsupported methods get 405 with a
correct ``Allow``, and requests without the key get 401.

    python -m benchmarks.fuzz_api --max-time 180            # the long run
    python -m benchmarks.fuzz_api --max-examples 10 --out /tmp/fuzz.json

``positive_data_acceptance`` is left out on purpose: the schema says a file is
any binary string, and random bytes are rightly refused with a 4xx (422
``bad_format``), which that check would count as a failure.
"""

from __future__ import annotations

import argparse
import json
import secrets
import shlex
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from benchmarks.live import server

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "openapi.yaml"
OUT = ROOT / "benchmarks" / "results" / "fuzz_api.json"

CHECKS = (
    "not_a_server_error",
    "status_code_conformance",
    "content_type_conformance",
    "response_headers_conformance",
    "response_schema_conformance",
    "negative_data_rejection",
    "missing_required_header",
    "unsupported_method",
    "allow_header_conformance",
    "ignored_auth",
    "use_after_free",
    "ensure_resource_availability",
)


@contextmanager
def serve(folder: Path, api_key: str) -> Iterator[tuple[str, Path]]:
    """Run ``lscnn serve`` with an API key; yield its base URL and log file."""
    log_path = folder / "server.log"
    env = {
        "LSCNN_API_KEY": api_key,
        "LSCNN_CACHE_DIR": str(folder / "cache"),
        "LSCNN_MODEL_DIR": str(folder / "no-models"),
        "LSCNN_MAX_UPLOAD_BYTES": "2000000",
        "LSCNN_MAX_VERTICES": "20000",
    }
    with server(env, log_path=log_path) as (url, _):
        yield url, log_path


def fuzz(
    url: str,
    headers: dict[str, str],
    *,
    max_examples: int = 20,
    seed: int = 0,
    max_time: float | None = None,
    workers: int = 1,
    phases: Sequence[str] = ("examples", "coverage", "fuzzing", "stateful"),
    schema: Path = SCHEMA,
    work: Path | None = None,
) -> dict[str, Any]:
    """Run the schemathesis CLI once; return its report's summary (``ok``: no failure)."""
    work = Path(work or tempfile.mkdtemp(prefix="lscnn-fuzz-"))
    report = work / "schemathesis.json"
    cmd = [sys.executable, "-m", "schemathesis.cli", "run", str(schema), "-u", url]
    for name, value in headers.items():
        cmd += ["-H", f"{name}: {value}"]
    cmd += ["--checks", ",".join(CHECKS), "--phases", ",".join(phases)]
    cmd += ["-n", str(max_examples), "--seed", str(seed), "-w", str(workers)]
    cmd += ["--report", "json", "--report-json-path", str(report), "--no-color"]
    if max_time is not None:
        cmd += ["--max-time", str(int(max_time))]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=work, capture_output=True, text=True, check=False)
    elapsed = time.perf_counter() - t0
    if not report.exists():
        raise RuntimeError(f"schemathesis wrote no report (exit {proc.returncode}):\n{proc.stdout}")
    data = json.loads(report.read_text())
    shown = ["X-API-Key: <key>" if c.startswith("X-API-Key:") else c for c in cmd]
    return {
        "ok": proc.returncode == 0 and not data["failures"] and not data["errors"],
        "exit_code": proc.returncode,
        "command": shlex.join(["schemathesis", *shown[3:]]),
        "schemathesis_version": data["schemathesis_version"],
        "seed": data["seed"],
        "max_examples": max_examples,
        "max_time_s": max_time,
        "checks": list(CHECKS),
        "phases": {k: v["status"] for k, v in data["phases"].items()},
        "duration_s": round(elapsed, 1),
        "operations": data["operations"],
        "test_cases": data["test_cases"],
        "failures": data["failures"],
        "errors": data["errors"],
        "warnings": {k: v for k, v in data["warnings"].items() if v},
        "output_tail": proc.stdout[-4000:] if proc.returncode else "",
    }


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--url", help="fuzz this running server instead of starting one")
    ap.add_argument("--api-key", help="the running server's key (with --url)")
    ap.add_argument("--max-examples", type=int, default=200, help="per operation and phase")
    ap.add_argument("--max-time", type=float, default=None, help="seconds; repeats until spent")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="lscnn-fuzz-") as tmp:
        folder = Path(tmp)
        kw = {"max_examples": args.max_examples, "seed": args.seed, "workers": args.workers}
        if args.url:
            headers = {"X-API-Key": args.api_key} if args.api_key else {}
            summary = fuzz(args.url, headers, max_time=args.max_time, work=folder, **kw)
            tracebacks = None
        else:
            key = secrets.token_urlsafe(24)
            with serve(folder, key) as (url, log_path):
                summary = fuzz(url, {"X-API-Key": key}, max_time=args.max_time, work=folder, **kw)
            tracebacks = log_path.read_text(errors="replace").count("Traceback")
            summary["ok"] = summary["ok"] and tracebacks == 0
        summary["server_tracebacks"] = tracebacks
        summary["script"] = "python -m benchmarks.fuzz_api " + shlex.join(
            sys.argv[1:] if argv is None else list(argv)
        )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(summary, indent=2) + "\n")
    cases = summary["test_cases"]
    sys.stdout.write(
        f"{'OK' if summary['ok'] else 'FAILED'}: {cases['generated']} test cases, "
        f"{len(summary['failures'])} failure kinds, {summary['duration_s']} s -> {args.out}\n"
    )
    return 0 if summary["ok"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
