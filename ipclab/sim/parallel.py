"""Record in several processes: ``ipclab simulate --workers N``.

Every recording of a preset is seeded on its own (``numpy.random.SeedSequence(seed, spawn_key=(area, route,
condition))``, [ipclab.sim.record][]), so which process records it, and in which order, cannot change a byte
of what it writes. [map_unordered][ipclab.sim.parallel.map_unordered] hands independent jobs to ``workers``
fresh processes (``spawn``: nothing of the parent's state leaks in; each dies with the parent, however the
parent dies: `ipclab._workers.worker_pool`) and yields each result as it finishes;
each job writes its own files and its done marker before it returns, so an interrupted run keeps every
finished recording and resumes like a serial one.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, wait

from ipclab._workers import worker_pool

RECORD_WORKER_THREADS = "1"  # BLAS/OpenMP threads of each worker process: the processes are the parallelism


def check_workers(workers: object) -> int:
    """``workers`` as an int >= 1, or a ValueError saying what came."""
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an integer >= 1, got {workers!r}")
    return workers


def _init_worker() -> None:
    for name in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ[name] = RECORD_WORKER_THREADS


def map_unordered(fn: Callable, jobs: Sequence[tuple], workers: int) -> Iterator[tuple[int, object]]:
    """Run ``fn(*job)`` for every job in up to ``workers`` processes; yield ``(index, result)`` as each ends.

    Parameters
    ----------
    fn : callable
        A module-level function (it is pickled by name into the workers).
    jobs : sequence of tuple
        The positional arguments of each call; all picklable.
    workers : int
        Processes, >= 1; with 1 the jobs run here, in order, without a pool.

    Yields
    ------
    tuple of (int, object)
        The job's index in ``jobs`` and what ``fn`` returned. The first job that raises stops the run: jobs
        not yet started are cancelled, and the exception propagates once the running ones have ended.
    """
    workers = check_workers(workers)
    if workers == 1 or len(jobs) <= 1:
        for i, job in enumerate(jobs):
            yield i, fn(*job)
        return
    with worker_pool(min(workers, len(jobs)), initializer=_init_worker) as pool:
        pending = {pool.submit(fn, *job): i for i, job in enumerate(jobs)}
        try:
            while pending:
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    i = pending.pop(future)
                    yield i, future.result()
        finally:
            for future in pending:
                future.cancel()
