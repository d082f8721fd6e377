"""Spectra computed in worker processes: true parallelism for the eigensolver.

SuperLU's sparse solves do not get faster in threads (measured: two threads
doing solves on two factorisations take longer than one after the other), so
two spectra computed in two threads take as long as one after the other. With
``LSCNN_SPECTRUM_PROCESSES`` > 0 a spectrum that starts while another is being
computed goes to a pool of that many processes (started by a fork server that
has the numerical stack imported, so a new worker starts in milliseconds),
while its thread only waits. A lone one stays in its thread, which saves the
process hop, and one worker at a time solves its eigensolver's spectrum
slices alongside that thread: two cores for a lone spectrum, and another
worker still free for a spectrum that starts meanwhile (both shapes of a
``/correspond``). Nothing but our own arrays crosses the process boundary.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import threading
import time
from collections.abc import Callable
from concurrent.futures import Executor, Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any, TypeVar

from lscnn.eigen import ExecutorBusy
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, Spectrum, compute_validated

log = logging.getLogger(__name__)
T = TypeVar("T")


def _watch(server_pid: int) -> None:
    """End this worker when the server process is gone (even after a SIGKILL)."""
    while True:
        time.sleep(1.0)
        try:
            os.kill(server_pid, 0)
        except ProcessLookupError:
            os._exit(0)
        except PermissionError:  # pragma: no cover - the pid was reused by another user
            os._exit(0)


def _init_worker(blas_threads: int | None, server_pid: int) -> None:
    if blas_threads is not None:
        from threadpoolctl import threadpool_limits

        threadpool_limits(limits=blas_threads)
    threading.Thread(target=_watch, args=(server_pid,), daemon=True).start()


def _ready() -> bool:
    return True


class _WhileAlone(Executor):
    """The pool, for a lone spectrum's eigensolver slices: it declines them
    (:class:`~lscnn.eigen.ExecutorBusy`) once another spectrum is under way,
    which then gets a worker at once instead of waiting behind those slices."""

    def __init__(self, workers: SpectrumWorkers):
        self._workers = workers

    def submit(self, fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> Future[T]:
        if self._workers.active > 1:
            raise ExecutorBusy("another spectrum is being computed")
        return self._workers._pool.submit(fn, *args, **kwargs)


def spectrum_pool(processes: int, blas_threads: int | None = 1) -> ProcessPoolExecutor:
    """The service's worker processes, started now: a fork server with the numerical
    stack imported, ``blas_threads`` BLAS threads each, gone with this process."""
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["lscnn.spectrum", "scipy.sparse.linalg", "scipy.linalg"])
    pool = ProcessPoolExecutor(
        max_workers=processes,
        mp_context=ctx,
        initializer=_init_worker,
        initargs=(blas_threads, os.getpid()),
    )
    for fut in [pool.submit(_ready) for _ in range(processes)]:
        fut.result(timeout=120)  # start them now, not on the first request
    return pool


class SpectrumWorkers:
    """A process pool that computes spectra; ``compute`` fits ``SpectralShape(compute=...)``."""

    def __init__(self, processes: int, blas_threads: int | None = 1):
        self.processes = processes
        self.active = 0  # spectra being computed right now, in threads or workers
        self._lock = threading.Lock()
        self._pool = spectrum_pool(processes, blas_threads)

    def compute(self, shape: Shape, settings: SpectralSettings, key: str) -> Spectrum:
        """The spectrum: in this thread when it is the only one being computed (no
        pickling of the shape, and one worker solves eigensolver slices alongside
        this thread), in a worker process when others are under way."""
        with self._lock:
            self.active += 1
            alone = self.active == 1
        try:
            if alone:
                # the eigensolver's slices: this thread and one worker at a time
                return compute_validated(shape, settings, key, executor=_WhileAlone(self))
            return self.compute_in_worker(shape, settings, key)
        finally:
            with self._lock:
                self.active -= 1

    def compute_in_worker(self, shape: Shape, settings: SpectralSettings, key: str) -> Spectrum:
        try:
            return self._pool.submit(compute_validated, shape, settings, key).result()
        except BrokenProcessPool as exc:  # a worker died (out of memory, killed)
            log.error("spectrum worker process died (%s); computing in this thread", exc)
            return compute_validated(shape, settings, key)

    def shutdown(self) -> None:
        """Stop the workers now, a computation in progress included."""
        procs = list((getattr(self._pool, "_processes", None) or {}).values())
        self._pool.shutdown(wait=False, cancel_futures=True)
        for proc in procs:
            proc.terminate()
        for proc in procs:
            proc.join(timeout=5)
