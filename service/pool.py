"""Bounded off-loop execution of CPU-heavy work."""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any, TypeVar

T = TypeVar("T")


class Overloaded(Exception):
    """Every worker is busy and the queue is full."""


class ComputeTimeout(Exception):
    """A job ran past the per-request time limit."""


class ComputePool:
    """At most ``workers`` jobs run and ``queue_size`` wait; more are refused at once.

    A job that times out keeps its slot until it really ends (threads cannot
    be killed), so the bound holds for actual work, not just for requests.
    """

    def __init__(self, workers: int, queue_size: int, timeout_s: float):
        self.workers, self.queue_size, self.timeout_s = workers, queue_size, timeout_s
        self._executor = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="lscnn")
        self._lock = threading.Lock()
        self.pending = 0

    def _release(self, _: Any) -> None:
        with self._lock:
            self.pending -= 1

    async def run(self, fn: Callable[..., T], *args: Any) -> T:
        with self._lock:
            if self.pending >= self.workers + self.queue_size:
                raise Overloaded(f"{self.pending} jobs in flight")
            self.pending += 1
        fut = self._executor.submit(fn, *args)
        fut.add_done_callback(self._release)
        try:
            return await asyncio.wait_for(asyncio.wrap_future(fut), self.timeout_s)
        except TimeoutError as exc:
            raise ComputeTimeout(f"compute exceeded {self.timeout_s:g} s") from exc

    def shutdown(self) -> None:
        self._executor.shutdown(wait=False, cancel_futures=True)
