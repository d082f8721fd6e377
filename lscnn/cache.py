"""One cache: a memory LRU (:class:`LRU`) in front of an optional folder of ``<key>.npz`` files.

Used for spectra (:class:`lscnn.spectrum.SpectrumCache`) and for the service's
uploaded shapes (:class:`lscnn.service.store.ShapeStore`), so both get the same
guarantees:

* **Atomic writes.** Files are written by :func:`lscnn.atomic.atomic_savez`
  (temporary file, ``fsync``, rename): a reader sees the old file or the new
  one, never a torn one. Temporary files (``.tmp-*``) are never read or counted.
* **Integrity.** An entry whose ``load`` fails (a bad zip, a CRC error, arrays
  that do not match the key) is logged, deleted and reported as missing, so the
  caller recomputes it. Files are read without pickles (the ``load`` functions
  pass ``allow_pickle=False``).
* **Bounded disk.** After every write the folder keeps at most
  ``max_disk_entries`` entries, and all folders sharing one :class:`DiskBudget`
  keep at most ``max_bytes`` together; the least recently used entries (oldest
  modification time: reading an entry touches it) go first.
* **A failed write is not an error.** Disk full or a read-only folder: logged,
  and the entry stays in memory.
"""

from __future__ import annotations

import logging
import os
import threading
from collections import OrderedDict
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Generic, TypeVar

__all__ = ["LRU", "TEMP_PREFIX", "DiskBudget", "FileCache"]

log = logging.getLogger(__name__)

K = TypeVar("K")
V = TypeVar("V")

TEMP_PREFIX = ".tmp-"  # what lscnn.atomic.atomic_savez names its temporary files


def _entries(folder: Path) -> Iterable[tuple[float, int, Path]]:
    """(modification time, size, path) of every entry in ``folder``."""
    try:
        items = list(os.scandir(folder))
    except OSError:
        return []
    out = []
    for item in items:
        if not item.name.endswith(".npz") or item.name.startswith(TEMP_PREFIX):
            continue
        try:
            st = item.stat()
        except OSError:  # removed meanwhile
            continue
        out.append((st.st_mtime, st.st_size, Path(item.path)))
    return out


class LRU(Generic[K, V]):
    """A thread-safe memory map of at most ``max_entries`` values; a ``put`` past that
    evicts the least recently used (read or written) entry."""

    def __init__(self, max_entries: int):
        self.max_entries = int(max_entries)
        self._items: OrderedDict[K, V] = OrderedDict()
        self._lock = threading.Lock()

    def __len__(self) -> int:
        return len(self._items)

    def __contains__(self, key: object) -> bool:
        return key in self._items

    def get(self, key: K) -> V | None:
        """The value of ``key`` (now the most recently used), or None."""
        with self._lock:
            value = self._items.get(key)
            if value is not None:
                self._items.move_to_end(key)
            return value

    def put(self, key: K, value: V) -> None:
        """Keep ``value`` as the most recently used entry, evicting beyond ``max_entries``."""
        with self._lock:
            self._items[key] = value
            self._items.move_to_end(key)
            while len(self._items) > self.max_entries:
                self._items.popitem(last=False)

    def pop(self, key: K) -> V | None:
        """Remove ``key``; its value, or None."""
        with self._lock:
            return self._items.pop(key, None)

    def items(self) -> list[tuple[K, V]]:
        """A snapshot of the entries, least recently used first."""
        with self._lock:
            return list(self._items.items())

    def pop_if(self, pred: Callable[[K], bool]) -> list[V]:
        """Remove every entry whose key satisfies ``pred``; their values."""
        with self._lock:
            keys = [k for k in self._items if pred(k)]
            return [self._items.pop(k) for k in keys]


class DiskBudget:
    """A byte budget shared by several cache folders, each with its own entry limit.

    Parameters
    ----------
    max_bytes : int or None
        Most bytes that the entries of every registered folder may take together
        (None: no byte limit).
    """

    def __init__(self, max_bytes: int | None = None):
        if max_bytes is not None and max_bytes < 1:
            raise ValueError(f"expected a positive byte budget, got {max_bytes}")
        self.max_bytes = max_bytes
        self._folders: dict[Path, int | None] = {}
        self._lock = threading.Lock()

    def register(self, folder: Path, max_entries: int | None) -> None:
        """Add ``folder``, whose entries are limited to ``max_entries`` (None: no limit)."""
        with self._lock:
            self._folders[Path(folder)] = max_entries

    def used_bytes(self) -> int:
        """Bytes taken by the entries of every registered folder now."""
        return sum(size for folder in list(self._folders) for _, size, _ in _entries(folder))

    def enforce(self) -> int:
        """Remove least recently used entries until every limit holds; return how many."""
        removed = 0
        with self._lock:
            every: list[tuple[float, int, Path]] = []
            for folder, limit in self._folders.items():
                entries = sorted(_entries(folder))
                extra = 0 if limit is None else max(0, len(entries) - limit)
                for _, _, path in entries[:extra]:
                    removed += self._unlink(path)
                every.extend(entries[extra:])
            if self.max_bytes is not None:
                every.sort()
                total = sum(size for _, size, _ in every)
                for _, size, path in every:
                    if total <= self.max_bytes:
                        break
                    removed += self._unlink(path)
                    total -= size
        if removed:
            log.info("cache: removed %d least recently used entries", removed)
        return removed

    @staticmethod
    def _unlink(path: Path) -> int:
        try:
            path.unlink()
        except OSError:  # gone already
            return 0
        return 1


class FileCache(Generic[V]):
    """Memory LRU of ``max_entries`` values, backed by an optional folder of files.

    Parameters
    ----------
    max_entries : int
        Values kept in memory (least recently used evicted first).
    directory : path, optional
        Folder of ``<key>.npz`` files (created if missing); None: memory only.
    save : callable
        ``save(path, value)`` writes one entry (atomically:
        :func:`lscnn.atomic.atomic_savez`).
    load : callable
        ``load(path, key) -> value``; raises when the file is not a valid entry for
        ``key``.
    max_disk_entries : int, optional
        Files kept in ``directory``.
    budget : DiskBudget, optional
        Byte budget shared with other folders (default: this folder's own, without a
        byte limit).
    what : str
        Name of an entry in log messages.
    logger : logging.Logger, optional
    """

    def __init__(
        self,
        max_entries: int,
        directory: str | os.PathLike[str] | None,
        *,
        save: Callable[[Path, V], None],
        load: Callable[[Path, str], V],
        max_disk_entries: int | None = None,
        budget: DiskBudget | None = None,
        what: str = "cache entry",
        logger: logging.Logger | None = None,
    ):
        self.max_entries = int(max_entries)
        self.directory = Path(directory) if directory is not None else None
        self._save, self._load = save, load
        self.what = what
        self._log = logger or log
        self._mem: LRU[str, V] = LRU(self.max_entries)
        self.budget = budget or DiskBudget(None)
        if self.directory is not None:
            self.directory.mkdir(parents=True, exist_ok=True)
            self.budget.register(self.directory, max_disk_entries)

    def __len__(self) -> int:
        return len(self._mem)

    def __contains__(self, key: str) -> bool:
        path = self.path(key)
        return key in self._mem or (path is not None and path.exists())

    def path(self, key: str) -> Path | None:
        """The file of ``key`` (whether or not it exists); None without a folder."""
        return None if self.directory is None else self.directory / f"{key}.npz"

    def get(self, key: str) -> V | None:
        """The value: from memory, else from its file (then kept in memory); None if
        neither has it or the file is not a valid entry (then deleted)."""
        value = self._mem.get(key)
        if value is not None:
            return value
        path = self.path(key)
        if path is None or not path.exists():
            return None
        try:
            value = self._load(path, key)
        except Exception as exc:  # corrupted, truncated, or another entry's content
            self._log.warning("discarding corrupted %s %s: %s", self.what, path.name, exc)
            path.unlink(missing_ok=True)
            return None
        try:
            os.utime(path)  # recently used
        except OSError:  # evicted meanwhile; the value is still good
            pass
        self.remember(key, value)
        return value

    def remember(self, key: str, value: V) -> None:
        """Keep ``value`` in memory only."""
        self._mem.put(key, value)

    def put(self, key: str, value: V) -> None:
        """Keep ``value`` in memory and write its file (if it has none), then apply the
        disk limits. A failed write is logged; the value stays in memory."""
        self.remember(key, value)
        path = self.path(key)
        if path is None:
            return
        if path.exists():
            try:
                os.utime(path)
            except OSError:
                pass
            return
        try:
            self._save(path, value)
        except OSError as exc:  # disk full, read-only folder: keep it in memory only
            self._log.warning(
                "could not write %s %s (kept in memory): %s", self.what, path.name, exc
            )
            return
        self.budget.enforce()

    def delete(self, key: str) -> bool:
        """Forget ``key`` in memory and on disk; whether there was anything."""
        found = self._mem.pop(key) is not None
        path = self.path(key)
        if path is not None and path.exists():
            path.unlink(missing_ok=True)
            found = True
        return found

    def delete_prefix(self, prefix: str) -> int:
        """Forget every key that starts with ``prefix``; return how many files went."""
        self._mem.pop_if(lambda k: k.startswith(prefix))
        if self.directory is None:
            return 0
        removed = 0
        for path in self.directory.glob(f"{prefix}*.npz"):
            if not path.name.startswith(TEMP_PREFIX):
                removed += DiskBudget._unlink(path)
        return removed
