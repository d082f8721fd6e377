"""The compute pool shares the cores' BLAS threads among the jobs running at the moment."""

from __future__ import annotations

import asyncio
import os
import threading

from threadpoolctl import threadpool_info

from service.pool import ComputePool


def _blas_threads() -> set[int]:
    return {i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"}


def test_adaptive_blas_threads_follow_the_load():
    cores = os.cpu_count() or 1
    pool = ComputePool(2, 0, 30.0, adaptive_blas=True)
    barrier = threading.Barrier(2, timeout=10)

    def together() -> set[int]:
        barrier.wait()  # both jobs are running now
        seen = _blas_threads()
        barrier.wait()  # neither has finished while the other looked
        return seen

    async def main() -> tuple[set[int], list[set[int]], set[int]]:
        alone = await pool.run(_blas_threads)
        both = await asyncio.gather(pool.run(together), pool.run(together))
        after = await pool.run(_blas_threads)
        return alone, list(both), after

    try:
        alone, both, after = asyncio.run(main())
    finally:
        pool.shutdown()
    assert alone == {cores} and after == {cores}
    assert both == [{max(1, cores // 2)}] * 2
