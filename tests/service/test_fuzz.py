"""Schema fuzzing, bounded: schemathesis on the committed openapi.yaml against a live server.

No 5xx, every response conforms to the schema (status, content type, headers,
body), bad requests are refused, 405s carry a correct ``Allow``, and with an API
key configured every protected operation refuses a request without it. The long
run is ``python -m benchmarks.fuzz_api --max-time 240`` (results in
``benchmarks/results/fuzz_api.json``).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from live_server import LiveServer

pytest.importorskip("schemathesis")

from benchmarks.fuzz_api import fuzz


def test_schemathesis_finds_nothing(tmp_path: Path) -> None:
    key = "fuzz-key-for-tests"
    with LiveServer(tmp_path, LSCNN_API_KEY=key, LSCNN_MAX_VERTICES="20000") as server:
        summary = fuzz(server.url, server.headers, max_examples=8, seed=0, work=tmp_path)
        log = server.log()
    assert summary["operations"]["errored"] == 0
    assert summary["test_cases"]["generated"] > 100
    assert summary["ok"], json.dumps(summary, indent=1)
    assert "Traceback" not in log, log
