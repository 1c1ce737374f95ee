"""Atomic file writes: a file is either absent, its old version, or complete, never half-written.

Every writer in ipclab (dataset recorder, projection cache, checkpoints, reports) goes through
:func:`atomic_write` so that an interrupted run never leaves a truncated file behind.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


# mkstemp creates files readable by their owner only; finished files get the usual permissions instead.
_FILE_MODE = 0o666 & ~_umask()


@contextlib.contextmanager
def atomic_write(path: str | os.PathLike, mode: str = "wb") -> Iterator:
    """Open a temporary file beside ``path`` and move it over ``path`` only on success.

    Parameters
    ----------
    path : str or PathLike
        Final destination. Its parent folder is created if needed.
    mode : {"wb", "w"}
        Binary or text mode.

    Yields
    ------
    file object
        Write to it as to ``open(path, mode)``. If the block raises, the temporary file is removed and
        ``path`` is left as it was.
    """
    if mode not in ("wb", "w"):
        raise ValueError(f"mode must be 'wb' or 'w', got {mode!r}")
    with atomic_path(path) as tmp, open(tmp, mode) as handle:
        yield handle
        handle.flush()
        os.fsync(handle.fileno())


def atomic_path(path: str | os.PathLike) -> contextlib.AbstractContextManager[Path]:
    """Give a temporary path beside ``path`` for libraries that insist on writing by file name.

    The temporary file keeps ``path``'s suffix (so ``torch.save``, ``np.save`` or pypcd4 see the
    right extension) and replaces ``path`` only when the block finishes without an exception.
    """
    return _atomic_path(Path(path))


@contextlib.contextmanager
def _atomic_path(path: Path) -> Iterator[Path]:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}")
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, _FILE_MODE)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
