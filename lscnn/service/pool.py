"""Bounded off-loop execution of CPU-heavy work."""

from __future__ import annotations

import asyncio
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any, TypeVar

T = TypeVar("T")


class Overloaded(Exception):
    """Every worker is busy and the queue is full."""


class ComputeTimeout(Exception):
    """A job ran past the per-request time limit."""


class WorkerLost(Exception):
    """A spectrum worker process died (killed from outside, or out of memory)."""


_local = threading.local()

#: Seconds a timed-out request waits for its job to end (and free its slot) before its
#: 503 is sent; a job that does not end by then keeps its slot until it does.
RELEASE_GRACE_S = 0.5


def current_deadline() -> float | None:
    """The :func:`time.monotonic` deadline of the pool job running in this thread
    (None outside a job, e.g. in a thread that a job started itself)."""
    return getattr(_local, "deadline", None)


def _call_with_deadline(deadline: float, fn: Callable[..., T], *args: Any) -> T:
    if time.monotonic() >= deadline:  # waited in the queue until its answer was sent
        raise ComputeTimeout("the job waited past its deadline before it started")
    _local.deadline = deadline
    try:
        return fn(*args)
    finally:
        _local.deadline = None


class ComputePool:
    """At most ``workers`` jobs run and ``queue_size`` wait; more are refused at once.

    A job that times out keeps its slot until it really ends (threads cannot
    be killed), so the bound holds for actual work, not just for requests. Each
    job runs with a deadline (:func:`current_deadline`, ``timeout_s`` after it was
    submitted) that the spectrum workers (:mod:`lscnn.service.workers`) enforce by
    killing the worker process, so a job that computes a spectrum ends, and frees
    its slot, at its deadline (the 503 waits up to :data:`RELEASE_GRACE_S` for that);
    a job still queued at its deadline does not start.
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
        deadline = time.monotonic() + self.timeout_s
        fut = self._executor.submit(_call_with_deadline, deadline, fn, *args)
        fut.add_done_callback(self._release)
        job = asyncio.wrap_future(fut)
        done, _ = await asyncio.wait({job}, timeout=self.timeout_s)
        if done:
            return job.result()
        # a job that enforces its deadline (a spectrum worker is killed at it) ends a moment
        # after this timer fires: wait that moment, so that its slot is free again when the
        # 503 is sent; the answer is the 503 whether or not it has ended
        done, _ = await asyncio.wait({job}, timeout=RELEASE_GRACE_S)
        if done:
            job.exception()  # retrieved: the job's own ComputeTimeout, or its late result
        else:
            fut.cancel()  # a job still queued never starts (one running cannot be stopped)
        raise ComputeTimeout(f"compute exceeded {self.timeout_s:g} s")

    def shutdown(self) -> None:
        self._executor.shutdown(wait=False, cancel_futures=True)
