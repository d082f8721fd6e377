"""Prometheus text exposition of request counts, latencies and cache hits."""

from __future__ import annotations

import threading
from collections import defaultdict

#: HTTP methods counted under their own name (every other one is ``other``).
METHODS = frozenset({"GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS", "TRACE"})
#: Route label of a request that matched no route (any path).
UNMATCHED = "unmatched"

BUCKETS = (0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0)


class Metrics:
    """Counters and histograms, thread safe, rendered in the text format."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self.requests: dict[tuple[str, str, int], int] = defaultdict(int)
        self.hist: dict[tuple[str, str], list[float]] = {}
        self.counters: dict[str, int] = defaultdict(int)

    def count_request(self, method: str, route: str, status: int, seconds: float) -> None:
        """Count one request. Methods outside :data:`METHODS` are counted as ``other``
        and status codes outside 100-599 as 0, so that no client can add series."""
        method = method if method in METHODS else "other"
        status = status if 100 <= status <= 599 else 0
        with self._lock:
            self.requests[(method, route, status)] += 1
        self.observe("lscnn_request_seconds", route, seconds)

    def observe(self, name: str, label: str, seconds: float) -> None:
        with self._lock:
            h = self.hist.setdefault((name, label), [0.0] * (len(BUCKETS) + 2))
            for i, b in enumerate(BUCKETS):
                if seconds <= b:
                    h[i] += 1
            h[-2] += 1  # count
            h[-1] += seconds  # sum

    def inc(self, name: str, by: int = 1) -> None:
        with self._lock:
            self.counters[name] += by

    def render(self) -> str:
        lines = ["# TYPE lscnn_requests_total counter"]
        with self._lock:
            for (method, route, status), n in sorted(self.requests.items()):
                labels = f'method="{method}",route="{route}",status="{status}"'
                lines.append(f"lscnn_requests_total{{{labels}}} {n}")
            names = sorted({hname for hname, _ in self.hist})
            for name in names:
                label = "route" if name == "lscnn_request_seconds" else "stage"
                lines.append(f"# TYPE {name} histogram")
                for (hname, lab), h in sorted(self.hist.items()):
                    if hname != name:
                        continue
                    for i, b in enumerate(BUCKETS):
                        lines.append(f'{name}_bucket{{{label}="{lab}",le="{b}"}} {h[i]:g}')
                    lines.append(f'{name}_bucket{{{label}="{lab}",le="+Inf"}} {h[-2]:g}')
                    lines.append(f'{name}_count{{{label}="{lab}"}} {h[-2]:g}')
                    lines.append(f'{name}_sum{{{label}="{lab}"}} {h[-1]:.6f}')
            for name, count in sorted(self.counters.items()):
                lines.append(f"# TYPE {name} counter")
                lines.append(f"{name} {count}")
        return "\n".join(lines) + "\n"
