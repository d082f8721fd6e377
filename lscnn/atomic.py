"""Crash-safe writes: a reader sees the old file or the complete new one, never a torn one."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import BinaryIO

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["atomic_open", "atomic_savez", "atomic_write"]


def _umask() -> int:
    mask = os.umask(0o22)
    os.umask(mask)
    return mask


#: Mode of a file written by a plain ``open``: 0666 less the umask.
FILE_MODE = 0o666 & ~_umask()


@contextmanager
def atomic_open(path: Path, mode: int | None = None) -> Iterator[BinaryIO]:
    """A binary file to write ``path`` through: a temporary file in the same folder
    (``.tmp-*`` with ``path``'s suffix), fsynced and renamed over ``path`` when the
    block ends, removed if it raises. ``mode``: permission bits of the new file
    (None: ``mkstemp``'s 0600)."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=path.suffix)
    try:
        if mode is not None:
            os.fchmod(fd, mode)
        with os.fdopen(fd, "wb") as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_savez(path: Path, **arrays: ArrayLike) -> None:
    """``np.savez`` to ``path`` through :func:`atomic_open`."""
    with atomic_open(path) as fh:
        np.savez(fh, **arrays)  # type: ignore[arg-type]


def atomic_write(path: Path, data: bytes) -> None:
    """``data`` to ``path`` through :func:`atomic_open`, with a plain ``open``'s mode."""
    with atomic_open(path, FILE_MODE) as fh:
        fh.write(data)
