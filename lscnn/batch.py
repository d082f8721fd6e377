"""Batch runs: descriptors of many shapes, correspondences of many pairs.

    lscnn batch describe INPUTS... -o DIR [--jobs N | --engine dask | --scheduler ADDR]
    lscnn batch correspond (--pairs pairs.txt | --template T) INPUTS... -o DIR [...]

Inputs are files or folders (expanded to the supported files in them, sorted).

Tasks
-----
``describe`` has one task per shape (``DIR/<stem>.npy``, float32 ``(N, Q)``, what
:func:`lscnn.describe` returns). ``correspond`` has one task per pair
(``DIR/<source stem>__<target stem>.txt``, one 0-based target vertex per source vertex,
or ``.vts`` / ``.npy``), and before them one task per shape that is in more than one
pending pair (the template): that task computes the shape's working copy, proxy and
spectrum once (:meth:`lscnn.api.Cache.snapshot`) and every pair task that uses the shape
starts from it (:meth:`lscnn.api.Cache.seed`) instead of recomputing it. Spectra are keyed
by content hash (:class:`lscnn.spectrum.SpectrumCache`), so a seeded spectrum is only used
for the very shape and settings it was computed for.

Who writes
----------
Workers **return** their results (the bytes of the output file) and the process that
started the run writes them, atomically (temporary file in the same folder, fsync,
rename). Reasons: a cluster's workers need not share a filesystem with the client (the
Dask Helm chart's do not); one writer decides what is finished, so a resumed run and
``report.json`` never disagree with the files; outputs are small next to the work that
makes them (a map is N integers, descriptors N x Q float32: ~0.5 MB for a 5000-vertex
shape with Q = 16, ~2.5 MB at Q = 128), and the spectra that would be big never travel
back. A finished output is a complete file (never a torn one), so a rerun skips every
item whose output exists.

Memory
------
Each worker computes one shape or one pair at a time (local: one process per job;
Dask: ``threads_per_worker=1``) with BLAS and ONNX Runtime pinned to one thread, keeps at
most :data:`WORKER_CACHE_ENTRIES` shapes' derived data, and refuses shapes over
``max_vertices`` (default 250 000, the service's limit) before any array of that size is
built. On Dask the worker's memory is bounded by ``memory_limit`` (``--memory-limit``,
default 4 GiB per worker on a ``LocalCluster``; pass ``--memory-limit`` to
``dask worker`` on a cluster): the nanny pauses a worker at 80 % and restarts it at 95 %,
and a task whose worker died is rescheduled by Dask at most
``distributed.scheduler.allowed-failures`` times (default 3) and then reported as failed
(``KilledWorker``); an exception inside a task is never retried (``retries=0``): it is that
item's error in the report. Locally there is no hard cap: a worker process that dies (the
kernel's OOM killer) breaks the pool, the items not finished by then are reported as failed
(``worker lost``), and a rerun redoes only them.

Determinism: BLAS and ONNX Runtime use one thread in every task, in every engine, so a
local run and a Dask run write the same bytes.
"""

from __future__ import annotations

import io
import json
import logging
import os
import resource
import sys
import time
from collections import Counter
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from lscnn.api import Cache, CacheSnapshot, Pipeline, as_shape
from lscnn.atomic import atomic_write
from lscnn.io import SUPPORTED_FORMATS
from lscnn.registry import AUTO, ModelRegistry

__all__ = [
    "MAP_FORMATS",
    "WORKER_CACHE_ENTRIES",
    "Item",
    "Report",
    "expand_inputs",
    "map_bytes",
    "read_pairs",
    "run_correspond",
    "run_describe",
]

log = logging.getLogger(__name__)

#: Shapes whose derived data one worker keeps in memory.
WORKER_CACHE_ENTRIES = 4
#: Output formats of a map, by file extension.
MAP_FORMATS = ("txt", "vts", "npy")
#: Extensions taken from a folder.
EXTENSIONS = {f".{f}" for f in SUPPORTED_FORMATS} | {".pts", ".txt"}
#: Default per-worker memory limit of a LocalCluster.
DEFAULT_MEMORY_LIMIT = "4GiB"


# --------------------------------------------------------------------------- outputs


def npy_bytes(arr: NDArray[Any]) -> bytes:
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(arr), allow_pickle=False)
    return buf.getvalue()


def map_bytes(p2p_12: NDArray[np.int64], fmt: str) -> bytes:
    """A vertex map as a file.

    Parameters
    ----------
    p2p_12 : (N1,) int
        Target vertex of each source vertex (0-based).
    fmt : {"txt", "vts", "npy"}
        ``txt``: one 0-based index per line; ``vts``: one 1-based index per line (the
        FAUST/SCAPE ground-truth convention); ``npy``: int64 array.

    Returns
    -------
    bytes
    """
    p2p = np.asarray(p2p_12, dtype=np.int64)
    if fmt == "npy":
        return npy_bytes(p2p)
    if fmt not in MAP_FORMATS:
        raise ValueError(f"expected a map format in {MAP_FORMATS}, got {fmt!r}")
    offset = 1 if fmt == "vts" else 0
    return "".join(f"{i + offset}\n" for i in p2p.tolist()).encode()


# --------------------------------------------------------------------------- inputs


def expand_inputs(inputs: Iterable[str | os.PathLike]) -> list[Path]:
    """Files as given, folders expanded to their supported files (sorted, not recursive).

    A path that does not exist is kept: its task fails and is reported.
    """
    out: list[Path] = []
    for item in inputs:
        p = Path(item)
        if p.is_dir():
            out += sorted(c for c in p.iterdir() if c.is_file() and c.suffix.lower() in EXTENSIONS)
        else:
            out.append(p)
    return out


def read_pairs(path: str | os.PathLike) -> list[tuple[Path, Path]]:
    """``SOURCE TARGET`` per line (``#`` starts a comment); relative paths are relative to
    the pairs file's folder.

    Raises
    ------
    ValueError
        For a line without exactly two fields.
    """
    base = Path(path).parent
    pairs = []
    for n, line in enumerate(Path(path).read_text().splitlines(), 1):
        fields = line.split("#", 1)[0].split()
        if not fields:
            continue
        if len(fields) != 2:
            raise ValueError(f"{path}:{n}: expected 'SOURCE TARGET', got {line.strip()!r}")
        a, b = (Path(f) if Path(f).is_absolute() else base / f for f in fields)
        pairs.append((a, b))
    return pairs


def _unique_stems(paths: Sequence[Path]) -> None:
    dup = [s for s, c in Counter(p.stem for p in paths).items() if c > 1]
    if dup:
        raise ValueError(
            f"expected inputs with distinct file names (outputs are named by them), got "
            f"{len(dup)} names used twice: {dup[:5]}"
        )


# --------------------------------------------------------------------------- tasks


@dataclass
class Item:
    """One output of a batch run and what became of it (a ``report.json`` entry)."""

    name: str
    output: str
    status: str = "pending"  # done | skipped | failed
    seconds: float = 0.0
    error: str | None = None
    peak_rss_mb: float | None = None


@dataclass
class Report:
    """The run's items and summary, written to ``DIR/report.json``."""

    command: str
    engine: str
    items: list[Item] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def counts(self) -> dict[str, int]:
        c = Counter(i.status for i in self.items)
        return {k: c.get(k, 0) for k in ("done", "skipped", "failed")}

    @property
    def failed(self) -> list[Item]:
        return [i for i in self.items if i.status == "failed"]

    def to_dict(self) -> dict[str, Any]:
        return {
            "command": self.command,
            "engine": self.engine,
            "seconds": round(self.seconds, 3),
            "summary": self.counts,
            "items": [asdict(i) for i in self.items],
        }

    def summary(self) -> str:
        c = self.counts
        text = (
            f"{self.command}: {c['done']} done, {c['skipped']} skipped (already there), "
            f"{c['failed']} failed in {self.seconds:.1f} s"
        )
        for item in self.failed:
            text += f"\n  failed {item.name}: {item.error}"
        return text


@lru_cache(maxsize=2)
def _worker_pipeline(model_dir: str | None, max_entries: int) -> Pipeline:
    """One pipeline per worker process: the registry (ONNX sessions, one thread each) is
    loaded once, derived data kept for at most ``max_entries`` shapes; one thread per
    match, since every core runs a worker."""
    return Pipeline(
        ModelRegistry.discover(model_dir, threads=1), Cache(max_entries), match_threads=1
    )


def _peak_rss_mb() -> float:
    kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux
    return round(kb / 1024.0, 1)


def _guarded(fn: Callable[..., Any], *args: Any) -> dict[str, Any]:
    """Run ``fn`` with one BLAS thread; never raise (the error travels back as text)."""
    from threadpoolctl import threadpool_limits

    t0 = time.perf_counter()
    try:
        with threadpool_limits(1):
            data = fn(*args)
        out: dict[str, Any] = {"data": data, "error": None}
    except Exception as exc:  # any problem with one item is that item's failure
        out = {"data": None, "error": f"{type(exc).__name__}: {exc}"}
    out["seconds"] = time.perf_counter() - t0
    out["peak_rss_mb"] = _peak_rss_mb()
    return out


def _describe_one(path: str, model: str, model_dir: str | None, max_vertices: int | None) -> bytes:
    pipe = _worker_pipeline(model_dir, WORKER_CACHE_ENTRIES)
    shape = as_shape(Path(path), max_vertices=max_vertices)
    key = pipe.key(shape)
    m = pipe.model(model, "describe", (key, shape))
    return npy_bytes(np.asarray(pipe.describe(key, shape, m), dtype=np.float32))


def describe_task(
    path: str, model: str, model_dir: str | None, max_vertices: int | None
) -> dict[str, Any]:
    """Descriptors of one file as ``.npy`` bytes (a task: never raises)."""
    return _guarded(_describe_one, path, model, model_dir, max_vertices)


def _prepare_one(
    path: str, model: str, model_dir: str | None, max_vertices: int | None
) -> CacheSnapshot:
    # the worker's registry (loaded once per process), a fresh cache: the snapshot holds
    # this shape's derived data only
    registry = _worker_pipeline(model_dir, WORKER_CACHE_ENTRIES).registry
    pipe = Pipeline(registry, Cache(WORKER_CACHE_ENTRIES))
    shape = as_shape(Path(path), max_vertices=max_vertices)
    key = pipe.key(shape)
    # the spectrum the model that "auto" picks for this shape alone needs (a pair that
    # resolves to a model with other spectral settings computes its own)
    m = pipe.model(model, "fmap", (key, shape))
    wkey, wc = pipe.work(key, shape)
    pk, on, _ = pipe.on(wkey, wc.shape)
    _ = pipe.store.spectral(pk, on, m.settings).spectrum
    assert isinstance(pipe.store, Cache)
    return pipe.store.snapshot()


def prepare_task(
    path: str, model: str, model_dir: str | None, max_vertices: int | None
) -> dict[str, Any]:
    """Working copy, proxy and spectrum of a shape used by several pairs (a task)."""
    return _guarded(_prepare_one, path, model, model_dir, max_vertices)


def _correspond_one(
    src: str,
    tgt: str,
    seeds: list[CacheSnapshot],
    model: str,
    method: str,
    fmt: str,
    model_dir: str | None,
    max_vertices: int | None,
) -> bytes:
    pipe = _worker_pipeline(model_dir, WORKER_CACHE_ENTRIES)
    assert isinstance(pipe.store, Cache)
    for seed in seeds:
        pipe.store.seed(seed)
    s1 = as_shape(Path(src), max_vertices=max_vertices, what="source")
    s2 = as_shape(Path(tgt), max_vertices=max_vertices, what="target")
    found = pipe.correspond((pipe.key(s1), s1), (pipe.key(s2), s2), model, method)
    return map_bytes(found.p2p_12, fmt)


def correspond_task(
    src: str,
    tgt: str,
    seeds: list[CacheSnapshot],
    model: str,
    method: str,
    fmt: str,
    model_dir: str | None,
    max_vertices: int | None,
) -> dict[str, Any]:
    """The map of one pair as file bytes (a task: never raises)."""
    return _guarded(_correspond_one, src, tgt, seeds, model, method, fmt, model_dir, max_vertices)


# --------------------------------------------------------------------------- engines


class Engine:
    """Runs tasks and yields ``(index, result)`` as they finish."""

    name = "local"

    def run(
        self, fn: Callable[..., dict[str, Any]], calls: Sequence[tuple[Any, ...]]
    ) -> Iterator[tuple[int, dict[str, Any]]]:
        for i, args in enumerate(calls):  # in this process, one after the other
            yield i, fn(*args)

    def close(self) -> None:
        return None


class PoolEngine(Engine):
    """``jobs`` worker processes (``spawn``: no state inherited from the parent)."""

    def __init__(self, jobs: int):
        import multiprocessing

        self.name = f"local-{jobs}"
        self.pool = ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("spawn"))

    def run(
        self, fn: Callable[..., dict[str, Any]], calls: Sequence[tuple[Any, ...]]
    ) -> Iterator[tuple[int, dict[str, Any]]]:
        futures: dict[Future[dict[str, Any]], int] = {
            self.pool.submit(fn, *args): i for i, args in enumerate(calls)
        }
        for fut in as_completed(futures):
            try:
                yield futures[fut], fut.result()
            except Exception as exc:  # the worker process died (killed, out of memory)
                yield futures[fut], {"data": None, "error": f"worker lost: {exc}", "seconds": 0}

    def close(self) -> None:
        self.pool.shutdown(cancel_futures=True)


class DaskEngine(Engine):
    """Tasks on a ``dask.distributed`` cluster: ``scheduler`` (``tcp://HOST:8786``), or a
    ``LocalCluster`` of ``workers`` processes with one thread each and ``memory_limit``
    per worker when no address is given."""

    def __init__(
        self,
        scheduler: str | None = None,
        workers: int = 2,
        memory_limit: str = DEFAULT_MEMORY_LIMIT,
    ):
        try:
            import dask.distributed  # noqa: F401
        except ImportError as exc:
            raise ValueError(
                f"expected dask.distributed for --engine dask / --scheduler "
                f"(pip install 'lscnn[batch]'), got {exc}"
            ) from exc
        self.scheduler, self.workers, self.memory_limit = scheduler, workers, memory_limit
        self.cluster: Any = None
        self._client: Any = None
        self.name = f"dask-local-{workers}" if scheduler is None else f"dask {scheduler}"

    @property
    def client(self) -> Any:
        """The ``dask.distributed.Client``, connected (and the LocalCluster started) on first
        use: a rerun with nothing left to do starts no cluster."""
        if self._client is None:
            from dask.distributed import Client, LocalCluster

            if self.scheduler is None:
                self.cluster = LocalCluster(
                    n_workers=self.workers,
                    threads_per_worker=1,
                    processes=True,
                    memory_limit=self.memory_limit,
                    dashboard_address=None,
                )
                self._client = Client(self.cluster)
            else:
                self._client = Client(self.scheduler)
        return self._client

    def run(
        self, fn: Callable[..., dict[str, Any]], calls: Sequence[tuple[Any, ...]]
    ) -> Iterator[tuple[int, dict[str, Any]]]:
        from dask.distributed import as_completed as dask_completed

        if not calls:
            return
        # shared inputs (a template's snapshot) travel to each worker once, not once per task
        scattered: dict[int, Any] = {}

        def share(arg: Any) -> Any:
            if isinstance(arg, list) and arg and isinstance(arg[0], CacheSnapshot):
                out = []
                for snap in arg:
                    if id(snap) not in scattered:
                        scattered[id(snap)] = self.client.scatter(snap, broadcast=True)
                    out.append(scattered[id(snap)])
                return out
            return arg

        futures = {
            self.client.submit(fn, *(share(a) for a in args), pure=False, retries=0): i
            for i, args in enumerate(calls)
        }
        for fut in dask_completed(futures):
            try:
                yield futures[fut], fut.result()
            except Exception as exc:  # KilledWorker: the worker died (memory limit)
                yield futures[fut], {"data": None, "error": f"worker lost: {exc}", "seconds": 0}
            fut.release()

    def close(self) -> None:
        if self._client is not None:
            self._client.close()
        if self.cluster is not None:
            self.cluster.close()


def make_engine(
    jobs: int = 1,
    engine: str = "local",
    scheduler: str | None = None,
    memory_limit: str = DEFAULT_MEMORY_LIMIT,
) -> Engine:
    """The engine for the command-line flags (``--scheduler`` implies ``dask``)."""
    if jobs < 1:
        raise ValueError(f"expected --jobs >= 1, got {jobs}")
    if scheduler is not None or engine == "dask":
        return DaskEngine(scheduler, workers=jobs if jobs > 1 else 2, memory_limit=memory_limit)
    if engine != "local":
        raise ValueError(f"expected engine 'local' or 'dask', got {engine!r}")
    return Engine() if jobs == 1 else PoolEngine(jobs)


# --------------------------------------------------------------------------- runs


class _NoBar:
    def __enter__(self) -> _NoBar:
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def update(self, n: int) -> None:
        return None


def _progress(total: int, desc: str) -> Any:
    """A tqdm bar on stderr when it is a terminal (``pip install lscnn[batch]``)."""
    try:
        from tqdm import tqdm
    except ImportError:
        return _NoBar()
    return tqdm(total=total, desc=desc, unit="item", disable=not sys.stderr.isatty())


def _finish(report: Report, out_dir: Path, t0: float) -> Report:
    report.seconds = time.perf_counter() - t0
    atomic_write(out_dir / "report.json", json.dumps(report.to_dict(), indent=1).encode())
    log.info("%s", report.summary())
    return report


def _apply(item: Item, res: dict[str, Any], out_dir: Path) -> None:
    item.seconds = round(float(res.get("seconds", 0.0)), 3)
    item.peak_rss_mb = res.get("peak_rss_mb")
    if res.get("error") is not None:
        item.status, item.error = "failed", str(res["error"])
        return
    atomic_write(out_dir / item.output, res["data"])
    item.status = "done"


def run_describe(
    inputs: Sequence[str | os.PathLike],
    out_dir: str | os.PathLike,
    *,
    model: str = AUTO,
    model_dir: str | os.PathLike | None = None,
    engine: Engine | None = None,
    max_vertices: int | None = 250_000,
) -> Report:
    """Descriptors of every input to ``out_dir/<stem>.npy``; see the module docstring.

    Returns
    -------
    Report
        Also written to ``out_dir/report.json``.
    """
    t0 = time.perf_counter()
    paths = expand_inputs(inputs)
    _unique_stems(paths)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    eng = engine or Engine()
    report = Report("describe", eng.name)
    mdir = None if model_dir is None else str(model_dir)
    pending: list[Item] = []
    calls: list[tuple[Any, ...]] = []
    for p in paths:
        item = Item(str(p), f"{p.stem}.npy")
        report.items.append(item)
        if (out / item.output).exists():
            item.status = "skipped"
        else:
            pending.append(item)
            calls.append((str(p), model, mdir, max_vertices))
    with _progress(len(pending), "describe") as bar:
        for i, res in eng.run(describe_task, calls):
            _apply(pending[i], res, out)
            bar.update(1)
    return _finish(report, out, t0)


def run_correspond(
    pairs: Sequence[tuple[str | os.PathLike, str | os.PathLike]],
    out_dir: str | os.PathLike,
    *,
    model: str = AUTO,
    method: str = "fmap",
    fmt: str = "txt",
    model_dir: str | os.PathLike | None = None,
    engine: Engine | None = None,
    max_vertices: int | None = 250_000,
) -> Report:
    """The map of every ``(source, target)`` pair to ``out_dir/<source>__<target>.<fmt>``.

    Shapes in more than one pending pair are prepared once (working copy, proxy,
    spectrum) and their pairs seeded with it; see the module docstring.

    Returns
    -------
    Report
        Also written to ``out_dir/report.json``.
    """
    if fmt not in MAP_FORMATS:
        raise ValueError(f"expected a map format in {MAP_FORMATS}, got {fmt!r}")
    t0 = time.perf_counter()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    eng = engine or Engine()
    report = Report("correspond", eng.name)
    mdir = None if model_dir is None else str(model_dir)
    pending: list[tuple[Item, Path, Path]] = []
    seen: set[str] = set()
    for a, b in pairs:
        a, b = Path(a), Path(b)
        item = Item(f"{a} -> {b}", f"{a.stem}__{b.stem}.{fmt}")
        if item.output in seen:
            raise ValueError(f"expected distinct pairs of file names, got {item.output} twice")
        seen.add(item.output)
        report.items.append(item)
        if (out / item.output).exists():
            item.status = "skipped"
        else:
            pending.append((item, a, b))
    uses = Counter(str(p) for _, a, b in pending for p in {a, b})
    shared = sorted(p for p, n in uses.items() if n > 1)
    seeds: dict[str, Any] = {}
    failed_prep: dict[str, str] = {}
    with _progress(len(shared) + len(pending), "correspond") as bar:
        calls = [(p, model, mdir, max_vertices) for p in shared]
        for i, res in eng.run(prepare_task, calls):
            if res.get("error") is not None:
                failed_prep[shared[i]] = res["error"]
            else:
                seeds[shared[i]] = res["data"]
            bar.update(1)
        todo: list[Item] = []
        pair_calls: list[tuple[Any, ...]] = []
        for item, a, b in pending:
            bad = [failed_prep[str(p)] for p in (a, b) if str(p) in failed_prep]
            if bad:  # a shape that failed once fails every pair it is in, without a retry
                item.status, item.error = "failed", bad[0]
                bar.update(1)
                continue
            use = [seeds[str(p)] for p in dict.fromkeys((a, b)) if str(p) in seeds]
            todo.append(item)
            pair_calls.append((str(a), str(b), use, model, method, fmt, mdir, max_vertices))
        for i, res in eng.run(correspond_task, pair_calls):
            _apply(todo[i], res, out)
            bar.update(1)
    return _finish(report, out, t0)
