"""Atomic file writes: a file is either absent, its old version, or complete, never half-written.

Every writer in ipclab (dataset recorder, projection cache, checkpoints, reports) goes through
[`atomic_write`][ipclab._atomic.atomic_write] so that an interrupted run never leaves a truncated file
behind. A write that fails (disk full, read-only file system, no permission, a folder in the way) removes
its temporary file, keeps the earlier version of the file, and raises a
[`WriteError`][ipclab._atomic.WriteError] that names the file asked for, never the temporary one.

Files that belong together (a table as CSV and as markdown) go through
[`atomic_write_files`][ipclab._atomic.atomic_write_files]: every one is written to its temporary first, and
only when all are complete are they renamed over their destinations, in the order given.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import tempfile
from collections.abc import Iterator, Mapping
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


# mkstemp creates files readable by their owner only; finished files get the usual permissions instead.
_FILE_MODE = 0o666 & ~_umask()


class WriteError(OSError):
    """A failed atomic write: ``filename`` is the destination, ``strerror`` why it failed.

    ``str()`` gives one line such as ``cannot write runs/a/last.pt: No space left on device (the earlier
    version, if any, is kept)``, which ``ipclab``'s command line prints as it is.
    """

    def __str__(self) -> str:
        return f"cannot write {self.filename}: {self.strerror} (the earlier version, if any, is kept)"


def write_error(path: str | os.PathLike, exc: BaseException) -> WriteError:
    """A [`WriteError`][ipclab._atomic.WriteError] for ``path`` from the exception a write raised.

    An ``OSError`` keeps its errno and reason (``No space left on device``); anything else (``torch.save``
    reports a short write as a ``RuntimeError``) becomes ``EIO`` with the first line of its message.
    """
    if isinstance(exc, WriteError):
        return exc
    if isinstance(exc, OSError) and exc.strerror:
        return WriteError(exc.errno, exc.strerror, str(path))
    first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
    first = re.sub(r"^\[enforce fail at [^\]]*\]\s*\.?\s*", "", first)[:200]  # torch's C++ location
    return WriteError(errno.EIO, f"the write stopped short, is the disk full? ({first})", str(path))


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

    Raises
    ------
    WriteError
        When the folder, the temporary file or the final rename cannot be written (an ``OSError`` naming
        ``path``); other exceptions of the block pass unchanged.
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
    right extension) and replaces ``path`` only when the block finishes without an exception. An
    ``OSError`` of the block becomes a [`WriteError`][ipclab._atomic.WriteError] naming ``path``.
    """
    return _atomic_path(Path(path))


@contextlib.contextmanager
def _atomic_path(path: Path) -> Iterator[Path]:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}")
    except OSError as exc:
        raise write_error(path, exc) from exc
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, _FILE_MODE)
        os.replace(tmp, path)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError):
            raise write_error(path, exc) from exc
        raise


def atomic_write_files(files: Mapping[str | os.PathLike, str | bytes]) -> None:
    """Write several files as one commit: all of them or, on an error, none.

    Every file is written to a temporary beside it and flushed to disk; only when all are complete are they
    renamed over their destinations, in the mapping's order, so a reader that finds the last one new knows
    the others are new too. A destination that is a folder is found before anything is renamed.

    Parameters
    ----------
    files : mapping of path to str or bytes
        Destination -> content (text is written as UTF-8). Parent folders are created if needed.

    Raises
    ------
    WriteError
        Naming the destination whose write failed (disk full, read-only, no permission, a folder in the
        way); every destination is then as it was and no temporary file is left. Only a kill between two
        renames (microseconds) can leave the earlier destinations new and the later ones old.
    """
    staged: list[tuple[Path, str]] = []
    try:
        for path, content in files.items():
            path = Path(path)
            if path.is_dir():
                raise write_error(path, IsADirectoryError(errno.EISDIR, "Is a directory"))
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.",
                                           suffix=f".tmp{path.suffix}")
                staged.append((path, tmp))
                with os.fdopen(fd, "wb") as handle:
                    handle.write(content.encode() if isinstance(content, str) else content)
                    handle.flush()
                    os.fsync(handle.fileno())
                os.chmod(tmp, _FILE_MODE)
            except OSError as exc:
                raise write_error(path, exc) from exc
        for i, (path, tmp) in enumerate(staged):
            try:
                os.replace(tmp, path)
            except OSError as exc:
                raise write_error(path, exc) from exc
            staged[i] = (path, "")
    finally:
        for _, tmp in staged:
            if tmp:
                with contextlib.suppress(OSError):
                    os.unlink(tmp)
