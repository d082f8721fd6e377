"""Spectra computed in worker processes: true parallelism for the eigensolver.

SuperLU's sparse solves do not get faster in threads (measured: two threads
doing solves on two factorisations take longer than one after the other), so
two spectra computed in two threads take as long as one after the other. With
``LSCNN_SPECTRUM_PROCESSES`` > 0 a spectrum that starts while another is being
computed goes to a pool of that many processes (started by a fork server that
has the numerical stack imported, so a new worker starts in milliseconds),
while its thread only waits; a lone one stays in its thread, which saves the
process hop. A shape big enough for the sliced eigensolver stays in its
thread too, and its spectrum slices go to the workers (with two or more of
them), so that a lone spectrum uses every core and concurrent ones share them
slice by slice. Nothing but our own arrays crosses the process boundary.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

from lscnn.eigen import DENSE_MAX_N
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, Spectrum, compute_validated

log = logging.getLogger(__name__)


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


class SpectrumWorkers:
    """A process pool that computes spectra; ``compute`` fits ``SpectralShape(compute=...)``."""

    def __init__(self, processes: int, blas_threads: int | None = 1):
        ctx = multiprocessing.get_context("forkserver")
        ctx.set_forkserver_preload(["lscnn.spectrum", "scipy.sparse.linalg", "scipy.linalg"])
        self.processes = processes
        self.active = 0  # spectra being computed right now, in threads or workers
        self._lock = threading.Lock()
        self._pool = ProcessPoolExecutor(
            max_workers=processes,
            mp_context=ctx,
            initializer=_init_worker,
            initargs=(blas_threads, os.getpid()),
        )
        for fut in [self._pool.submit(_ready) for _ in range(processes)]:
            fut.result(timeout=120)  # start them now, not on the first request

    def compute(self, shape: Shape, settings: SpectralSettings, key: str) -> Spectrum:
        """The spectrum, computed where it keeps the cores busy.

        * A shape for the sliced eigensolver (over ``DENSE_MAX_N`` vertices, with
          two or more workers): in this thread, its spectrum slices solved by the
          workers, side by side with the slices of any other spectrum.
        * Otherwise in this thread when it is the only one being computed (no
          pickling, no process hop), in a worker process when others are under way.
        """
        with self._lock:
            self.active += 1
            alone = self.active == 1
        try:
            if self.processes > 1 and shape.n_vertices > DENSE_MAX_N:
                # sliced eigensolver: its slices queue up in the pool with those of any
                # other spectrum under way, so every core works whatever the load
                return compute_validated(shape, settings, key, executor=self._pool)
            if alone:
                return compute_validated(shape, settings, key)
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
