"""Worker processes that die with their parent, however the parent dies.

A pool's workers (``ipclab simulate --workers N``, ``ipclab reproduce --jobs N``) end on their own when the
main process exits normally or by an exception, but a main process killed by SIGKILL (the out-of-memory
killer, ``kill -9``, a job scheduler) leaves them running: orphans that keep the cores busy and may still be
writing into a folder a rerun is using. [`worker_pool`][ipclab._workers.worker_pool] is the one pool of
ipclab: fresh (``spawn``) processes, each of which first runs
[`die_with_parent`][ipclab._workers.die_with_parent], which ties the worker's life to its parent's:

- on Linux, ``prctl(PR_SET_PDEATHSIG, SIGKILL)``: the kernel kills the worker the moment its parent ends. The
  signal is armed only from that call on, so the worker then checks that its parent is still the process that
  started it (``os.getppid()``); if the parent already died in between, the worker ends at once;
- everywhere, also a daemon thread that polls ``os.getppid()`` every ``WATCH_PERIOD`` seconds and ends the
  worker when it changes (an orphan is re-parented to init or a subreaper): the portable fallback where
  ``prctl`` is missing (macOS), and a second line behind it.

The kernel's death signal follows the parent *thread* that started the worker; ipclab's pools start their
workers from the thread that runs the pool, which lives as long as the pool does.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import multiprocessing
import os
import signal
import sys
import threading
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor

PR_SET_PDEATHSIG = 1  # <linux/prctl.h>: deliver a signal to this process when its parent ends
WATCH_PERIOD = 0.5  # [s] between two looks of the watchdog thread at the parent's pid


def _end_now() -> None:
    os.kill(os.getpid(), signal.SIGKILL)  # as the kernel's death signal would: no cleanup left half done


def _set_death_signal() -> bool:
    """Ask Linux to SIGKILL this process when its parent ends; False where that is not possible."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or None, use_errno=True)
        return libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _watch(parent_pid: int) -> None:
    while True:
        time.sleep(WATCH_PERIOD)
        if os.getppid() != parent_pid:
            _end_now()


def die_with_parent(parent_pid: int) -> bool:
    """End this process when the process ``parent_pid`` ends (call it first thing in a worker).

    Parameters
    ----------
    parent_pid : int
        The pid of the process that started this one, as that process saw it (``os.getpid()`` there, passed
        in the pool's ``initargs``).

    Returns
    -------
    bool
        True when the kernel's death signal is armed (Linux), False when only the watchdog thread watches.
        If the parent has already ended, the call does not return: the worker ends at once.
    """
    armed = _set_death_signal()
    if os.getppid() != parent_pid:  # the parent died before the signal was armed
        _end_now()
    threading.Thread(target=_watch, args=(parent_pid,), name="ipclab-parent-watch", daemon=True).start()
    return armed


def _start_worker(parent_pid: int, initializer: Callable[..., object] | None, initargs: tuple) -> None:
    die_with_parent(parent_pid)
    if initializer is not None:
        initializer(*initargs)


def worker_pool(max_workers: int, initializer: Callable[..., object] | None = None,
                initargs: tuple = ()) -> ProcessPoolExecutor:
    """A pool of ``max_workers`` fresh processes (``spawn``: nothing of this process's state leaks in) that
    end when this process ends, by any signal.

    Parameters
    ----------
    max_workers : int
        Most worker processes at once, >= 1.
    initializer : callable, optional
        A module-level function (pickled by name) each worker runs once, after
        [`die_with_parent`][ipclab._workers.die_with_parent], with ``initargs``.
    initargs : tuple
        Its arguments; picklable.

    Returns
    -------
    concurrent.futures.ProcessPoolExecutor
        Use it as a context manager, as any executor.
    """
    return ProcessPoolExecutor(max_workers=max_workers, mp_context=multiprocessing.get_context("spawn"),
                               initializer=_start_worker, initargs=(os.getpid(), initializer, initargs))
