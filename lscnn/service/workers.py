"""Spectra computed in worker processes that are killed at their request's deadline.

Every new spectrum is computed in one of ``LSCNN_SPECTRUM_PROCESSES`` worker
processes (started by a fork server that has the numerical stack imported, so a
new one starts in milliseconds), never in the request's thread: a thread cannot
be stopped, a process can. The request's thread sends the job and waits for the
answer until the deadline of its pool job (:func:`lscnn.service.pool.current_deadline`,
else ``timeout_s`` from now); past it, the worker is killed (SIGKILL), a fresh
one takes its place, and the thread raises :class:`~lscnn.service.pool.ComputeTimeout`
at once, so its compute slot is free again when its 503 is sent. Before the
operator is built, the worker refuses meshes with as many connected components
as eigenpairs (:func:`lscnn.limits.compute_checked`).

Two cores for a lone spectrum: while a spectrum is the only one being computed,
its eigensolver hands spectrum slices (:func:`lscnn.eigen.eigenbasis`,
``executor=``) through this thread to another idle worker, one slice at a time;
once another spectrum is under way, further slices are declined
(:class:`~lscnn.eigen.ExecutorBusy`) and solved by the first worker itself, so the
second spectrum gets a worker at once. Both workers are killed if the deadline
passes. SuperLU's solves do not get faster in threads (measured), which is why
the help is a process too.

Nothing but the service's own arrays and exceptions crosses the pipes: the
shape arrays go to the worker, a :class:`~lscnn.spectrum.Spectrum` or a
:class:`~lscnn.errors.ShapeError` comes back.
"""

from __future__ import annotations

import logging
import multiprocessing
import multiprocessing.connection
import os
import threading
import time
from collections.abc import Callable
from concurrent.futures import Executor, Future, ProcessPoolExecutor
from multiprocessing.connection import Connection
from typing import Any, TypeVar, cast

from lscnn.eigen import ExecutorBusy
from lscnn.limits import compute_checked
from lscnn.service.pool import ComputeTimeout, WorkerLost, current_deadline
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, Spectrum

log = logging.getLogger(__name__)
T = TypeVar("T")

_START_TIMEOUT_S = 120.0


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


def spectrum_pool(processes: int, blas_threads: int | None = 1) -> ProcessPoolExecutor:
    """A plain process pool like the service's workers, started now (a fork server with
    the numerical stack imported, ``blas_threads`` BLAS threads each, gone with this
    process): the ``executor=`` of :func:`lscnn.eigen.eigenbasis` in benchmarks."""
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["lscnn.spectrum", "scipy.sparse.linalg", "scipy.linalg"])
    pool = ProcessPoolExecutor(
        max_workers=processes,
        mp_context=ctx,
        initializer=_init_worker,
        initargs=(blas_threads, os.getpid()),
    )
    for fut in [pool.submit(_ready) for _ in range(processes)]:
        fut.result(timeout=_START_TIMEOUT_S)  # start them now, not on first use
    return pool


class _ViaParent(Executor):
    """In a worker: eigensolver slices sent to the server, which has another worker
    solve them or answers that none is free (:class:`ExecutorBusy`)."""

    def __init__(self, conn: Connection):
        self._conn = conn

    def submit(self, fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> Future[T]:
        self._conn.send(("slice", fn, args))
        kind, payload = self._conn.recv()
        if kind == "busy":
            raise ExecutorBusy("no other worker is free")
        fut: Future[T] = Future()
        if kind == "slice_ok":
            fut.set_result(payload)
        else:
            fut.set_exception(payload)
        return fut


def _serve(conn: Connection, blas: int | None, server: int) -> None:
    """A worker's loop: run ``fn(*args)`` for each job, send back its result or error."""
    _init_worker(blas, server)
    conn.send(("ready", os.getpid()))
    while True:
        try:
            fn, args, helped = conn.recv()
        except (EOFError, OSError):
            return
        try:
            result = fn(*args, executor=_ViaParent(conn)) if helped else fn(*args)
            reply: tuple[str, Any] = ("ok", result)
        except Exception as exc:
            reply = ("err", exc)
        try:
            conn.send(reply)
        except Exception as exc:  # an exception that does not pickle
            conn.send(("err", RuntimeError(f"{type(reply[1]).__name__}: {exc}")))


class _Worker:
    """One worker process and the server's end of its pipe."""

    def __init__(self, ctx: Any, blas_threads: int | None):
        self.conn: Connection
        self.conn, child = ctx.Pipe(duplex=True)
        self.proc = ctx.Process(target=_serve, args=(child, blas_threads, os.getpid()), daemon=True)
        self.proc.start()
        child.close()

    def ready(self, timeout: float) -> None:
        try:
            if self.conn.poll(timeout):
                self.conn.recv()
                return
        except (EOFError, OSError) as exc:
            self.kill()
            raise RuntimeError(f"spectrum worker died while starting: {exc}") from exc
        self.kill()
        raise RuntimeError(f"spectrum worker did not start within {timeout:g} s")

    def kill(self) -> None:
        self.proc.kill()
        self.proc.join(timeout=5)
        self.conn.close()


class SpectrumWorkers:
    """Worker processes that compute spectra; ``compute`` fits ``SpectralShape(compute=...)``.

    Parameters
    ----------
    processes : int
        Number of worker processes (at least 1).
    blas_threads : int or None
        BLAS threads in each worker (None: the library's default).
    timeout_s : float, optional
        Deadline of a spectrum computed outside a pool job (a thread that a job
        started itself); None waits for as long as it takes.
    """

    def __init__(
        self, processes: int, blas_threads: int | None = 1, timeout_s: float | None = None
    ):
        if processes < 1:
            raise ValueError(f"expected at least 1 worker process, got {processes}")
        self.processes, self.timeout_s, self._blas = processes, timeout_s, blas_threads
        self.active = 0  # spectra being computed right now
        self.killed = 0  # workers killed at a deadline or lost
        self._cond = threading.Condition()
        self._ctx = multiprocessing.get_context("forkserver")
        self._ctx.set_forkserver_preload(
            # what a worker runs, and what the server's main module (lscnn.cli, which
            # a new worker imports again) needs: a replacement starts in milliseconds
            ["lscnn.cli", "lscnn.limits", "lscnn.spectrum", "scipy.sparse.linalg", "scipy.linalg"]
        )
        self._all: set[_Worker] = set()
        self._idle: list[_Worker] = []
        self._closed = False
        for worker in [self._spawn() for _ in range(processes)]:
            worker.ready(_START_TIMEOUT_S)  # start them now, not on the first request
            self._idle.append(worker)

    def pids(self) -> list[int]:
        """Process ids of the live workers (for tests and memory accounting)."""
        with self._cond:
            return [w.proc.pid for w in self._all if w.proc.pid is not None]

    def _spawn(self) -> _Worker:
        worker = _Worker(self._ctx, self._blas)
        with self._cond:
            self._all.add(worker)
        return worker

    def _acquire(self, deadline: float) -> _Worker:
        with self._cond:
            while not self._idle:
                remaining = deadline - time.monotonic()
                if self._closed or remaining <= 0:
                    raise ComputeTimeout("no spectrum worker became free before the deadline")
                self._cond.wait(remaining)
            return self._idle.pop()

    def _try_acquire(self) -> _Worker | None:
        with self._cond:
            return self._idle.pop() if self._idle else None

    def _release(self, worker: _Worker, healthy: bool) -> None:
        if not healthy:  # killed now; its replacement starts in the background
            with self._cond:
                self._all.discard(worker)
                self.killed += 1
            worker.kill()
            if not self._closed:
                threading.Thread(target=self._replace, name="lscnn-respawn", daemon=True).start()
            return
        with self._cond:
            if self._closed:
                worker.kill()
                return
            self._idle.append(worker)
            self._cond.notify()

    def _replace(self) -> None:
        for attempt in range(3):
            try:
                worker = self._spawn()
                worker.ready(_START_TIMEOUT_S)
            except Exception as exc:  # pragma: no cover - fork server gone, out of memory
                log.error("could not start a spectrum worker (attempt %d): %s", attempt + 1, exc)
                time.sleep(1.0)
                continue
            self._release(worker, healthy=True)
            return

    def _deadline(self) -> float:
        deadline = current_deadline()
        if deadline is None:
            deadline = time.monotonic() + (self.timeout_s if self.timeout_s else 86400.0)
        return deadline

    def compute(self, shape: Shape, settings: SpectralSettings, key: str) -> Spectrum:
        """The spectrum, computed in a worker process (helped by another one while it is
        the only spectrum under way); the worker is killed at the deadline.

        Raises
        ------
        ComputeTimeout
            The deadline passed (the worker was killed and replaced).
        WorkerLost
            The worker died.
        ShapeError
            The shape's own problem, as raised in the worker.
        """
        return self._compute(shape, settings, key, helped=True)

    def compute_in_worker(self, shape: Shape, settings: SpectralSettings, key: str) -> Spectrum:
        """The same, without help from another worker."""
        return self._compute(shape, settings, key, helped=False)

    def _compute(self, shape: Shape, st: SpectralSettings, key: str, helped: bool) -> Spectrum:
        deadline = self._deadline()
        with self._cond:
            self.active += 1
        try:
            worker = self._acquire(deadline)
            result: Spectrum = self._run(worker, (shape, st, key), deadline, helped)
            return result
        finally:
            with self._cond:
                self.active -= 1

    def _run(self, main: _Worker, args: tuple[Any, ...], deadline: float, helped: bool) -> Any:
        helper: _Worker | None = None
        healthy = False
        try:
            main.conn.send((compute_checked, args, helped))
            while True:
                conns = [main.conn] + ([helper.conn] if helper is not None else [])
                remaining = deadline - time.monotonic()
                ready = multiprocessing.connection.wait(conns, max(0.0, remaining))
                if not ready:
                    log.warning("spectrum past its deadline: killing worker %d", main.proc.pid)
                    raise ComputeTimeout(
                        "spectrum computation exceeded the request time limit; its worker "
                        "process was stopped"
                    )
                for conn in cast(list[Connection], ready):
                    try:
                        kind, *payload = conn.recv()
                    except (EOFError, OSError) as exc:
                        raise WorkerLost(
                            "a spectrum worker process died (killed, or out of memory)"
                        ) from exc
                    if conn is not main.conn:  # the helper's slice: forward it
                        assert helper is not None
                        main.conn.send(("slice_ok" if kind == "ok" else "slice_err", payload[0]))
                        self._release(helper, healthy=True)
                        helper = None
                    elif kind == "slice":
                        if helper is None and self.active == 1:
                            helper = self._try_acquire()
                        if helper is None:
                            main.conn.send(("busy", None))
                        else:
                            helper.conn.send((payload[0], payload[1], False))
                    elif kind == "ok":
                        healthy = True
                        return payload[0]
                    else:
                        healthy = True
                        error = payload[0]
                        if not isinstance(error, BaseException):  # pragma: no cover
                            error = RuntimeError(repr(error))
                        raise error
        finally:
            if helper is not None:
                self._release(helper, healthy=False)
            self._release(main, healthy=healthy)

    def shutdown(self) -> None:
        """Stop the workers now, a computation in progress included."""
        with self._cond:
            self._closed = True
            workers = list(self._all)
            self._all.clear()
            self._idle.clear()
            self._cond.notify_all()
        for worker in workers:
            worker.kill()
