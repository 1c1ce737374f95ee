"""One writer per output: an advisory lock that every ``ipclab`` command which writes a folder (or a file)
takes before it looks at what is there.

Two runs into the same ``--out`` would both pass the folder check before either wrote its manifest, and leave
a folder mixed of both. [`hold_output`][ipclab._lock.hold_output] locks the output first: the second writer
gets an [`OutputBusy`][ipclab._lock.OutputBusy] error (an ``OSError``, one line at the command line, exit code
2) naming the output and the holder's process id, and writes nothing.

The lock is ``fcntl.flock`` on a small file beside the output, ``.<name>.ipclab-lock`` in its parent folder
(not inside it: ``--overwrite`` removes the folder, and a lock file removed while held locks nothing). flock,
not the ``filelock`` library, because the lock file's content is ipclab's own (the holder's pid, for the
message) and its removal on release must be checked as below; ``filelock`` owns both. An flock belongs to the
open file, so the kernel releases it when its holder dies by any signal, SIGKILL included: a lock file left
behind by a killed run is a stale lock that the next run simply takes (and reads the dead holder's pid from,
[`OutputLock.stale_pid`][ipclab._lock.OutputLock]). On release the holder removes the lock file; a waiter that
opened the file just before is not fooled into holding a removed file, because every taker checks, once it
has the lock, that the path still names the file it locked, and starts over otherwise.

POSIX only (Linux, macOS): where ``fcntl`` does not exist, no lock is taken.
"""

from __future__ import annotations

import contextlib
import os
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

try:
    import fcntl
except ImportError:  # pragma: no cover - Windows
    fcntl = None

LOCK_SUFFIX = ".ipclab-lock"  # the lock file: .<output name>.ipclab-lock beside the output
PID_READ_TRIES = 20  # a holder writes its pid just after it locks: read that often before saying "unknown"
PID_READ_PAUSE = 0.005  # [s] between those reads


class OutputBusy(OSError):
    """Another process holds the output's lock: ``filename`` is the output, ``pid`` the holder (None when it
    could not be read).

    ``str()`` gives one line such as ``runs/a is being written by another ipclab process (pid 4242); wait for
    it to end or choose another output``.
    """

    def __init__(self, output: Path, pid: int | None) -> None:
        super().__init__(16, "busy", str(output))  # errno 16: EBUSY
        self.pid = pid

    def __str__(self) -> str:
        holder = f"pid {self.pid}" if self.pid is not None else "pid unknown"
        return (f"{self.filename} is being written by another ipclab process ({holder}); wait for it to end "
                "or choose another output")


@dataclass(frozen=True)
class OutputLock:
    """A held lock: ``output`` as given, ``path`` the lock file, ``stale_pid`` the pid a killed earlier
    holder left in it (None when the lock file was new or released cleanly)."""

    output: Path
    path: Path
    stale_pid: int | None


def lock_path(output: str | os.PathLike) -> Path:
    """The lock file of ``output``: ``.<name>.ipclab-lock`` beside it, after resolving symbolic links and
    ``..`` (two spellings of one folder share one lock). A root folder with no name keeps it inside."""
    resolved = Path(output).resolve()
    if not resolved.name:
        return resolved / LOCK_SUFFIX
    return resolved.parent / f".{resolved.name}{LOCK_SUFFIX}"


def _read_pid(fd: int) -> int | None:
    text = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
    return int(text) if text.isdigit() else None


def _holder_pid(fd: int) -> int | None:
    for _ in range(PID_READ_TRIES):
        pid = _read_pid(fd)
        if pid is not None:
            return pid
        time.sleep(PID_READ_PAUSE)
    return None


def _same_file(fd: int, path: Path) -> bool:
    try:
        return os.path.samestat(os.fstat(fd), os.stat(path))
    except FileNotFoundError:
        return False


@contextlib.contextmanager
def hold_output(output: str | os.PathLike) -> Iterator[OutputLock]:
    """Hold the write lock of ``output`` (a folder or a file, which need not exist yet) for the block.

    Parameters
    ----------
    output : str or PathLike
        What the command writes. Its parent folder is created if needed (the lock file goes there).

    Yields
    ------
    OutputLock
        The lock held; released (and its file removed) when the block ends, however it ends.

    Raises
    ------
    OutputBusy
        Another process holds the lock; nothing was written.
    NotADirectoryError
        A folder on the way to ``output`` is a file.
    OSError
        The lock file cannot be created (a read-only folder, no permission).
    """
    output = Path(output)
    if fcntl is None:  # pragma: no cover - Windows
        yield OutputLock(output, lock_path(output), None)
        return
    path = lock_path(output)
    existing = next(p for p in (path.parent, *path.parent.parents) if p.exists())
    if not existing.is_dir():  # mkdir would say only "File exists"
        raise NotADirectoryError(f"cannot write {output}: {existing} is a file, not a folder")
    path.parent.mkdir(parents=True, exist_ok=True)
    while True:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)  # never O_TRUNC: the holder's pid is in it
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            pid = _holder_pid(fd)
            os.close(fd)
            raise OutputBusy(output, pid) from None
        except BaseException:
            os.close(fd)
            raise
        if _same_file(fd, path):
            break
        os.close(fd)  # the holder removed the file between our open and our lock: take the new one
    try:
        stale = _read_pid(fd)
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode("ascii"), 0)
        yield OutputLock(output, path, stale if stale != os.getpid() else None)
    finally:
        with contextlib.suppress(OSError):
            os.unlink(path)  # before the unlock: a taker that opened it now sees it is gone, and starts over
        os.close(fd)
