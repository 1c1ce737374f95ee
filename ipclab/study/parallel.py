"""Evaluate several variants at once, one process per input set (``ipclab reproduce --jobs``).

The offline test of one variant (paper Sec. IV-A, Eq. 13-15) runs in record order at batch 1 and keeps one
CPU core busy; the five variants of Tables 3 and 4 are independent, so on a machine with two cores two of
them can run side by side. Variants that read the same projections (the same input set and projection
config: ``seg_both``, ``seg_front`` and ``seg_bev``) go to the same process, one after another, so each
projection cache ([DrivingDataset][ipclab.dataset.driving.DrivingDataset]) is built once and by one process.
The processes are started fresh (``spawn``) and end with the parent however it ends
(`ipclab._workers.worker_pool`), each with one torch thread, and every variant is scored by
[evaluate_checkpoint][ipclab.deepipcv2.evaluate.evaluate_checkpoint] exactly as in one process: the results
are the same to the bit.
"""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

from ipclab._workers import worker_pool
from ipclab.deepipcv2.evaluate import evaluate_checkpoint
from ipclab.deepipcv2.metrics import EvaluationResult
from ipclab.study.variants import VariantRun

EVAL_WORKER_THREADS = 1  # torch CPU threads of each worker process


def input_groups(runs: list[VariantRun]) -> list[list[VariantRun]]:
    """The runs grouped by what their datasets project (input set and projection config), largest first."""
    groups: dict[str, list[VariantRun]] = {}
    for run in runs:
        key = json.dumps([run.checkpoint.config.inputs, asdict(run.checkpoint.projection)], sort_keys=True,
                         default=repr)
        groups.setdefault(key, []).append(run)
    return sorted(groups.values(), key=len, reverse=True)


def _evaluate_group(checkpoints: list[tuple[str, str]], data_root: str, split: str, device: str,
                    batch_size: int, gains: str, cache_dir: str | None,
                    segmenter=None) -> dict[str, EvaluationResult]:
    """In a worker: evaluate each (name, ``best.pt`` path) of one group in turn."""
    import torch

    torch.set_num_threads(EVAL_WORKER_THREADS)
    return {name: evaluate_checkpoint(path, data_root, split=split, device=device, batch_size=batch_size,
                                      gains=gains, cache_dir=cache_dir, progress=False, segmenter=segmenter)
            for name, path in checkpoints}


def evaluate_parallel(runs: list[VariantRun], data_root: str | Path, split: str = "test", device: str = "cpu",
                      batch_size: int = 1, gains: str = "paper", cache_dir: str | Path | None = None,
                      jobs: int = 2, segmenter=None) -> dict[str, EvaluationResult]:
    """Evaluate ``runs`` in up to ``jobs`` processes (one [input group][ipclab.study.parallel.input_groups]
    each).

    Parameters
    ----------
    runs : list of VariantRun
    data_root, split, device, batch_size, gains, cache_dir
        As for [evaluate_checkpoint][ipclab.deepipcv2.evaluate.evaluate_checkpoint].
    jobs : int
        Most processes at once.
    segmenter : str, Path or Labels, optional
        Per-point classes ([resolve_labels][ipclab.dataset.labels.resolve_labels]); the oracle's by default.

    Returns
    -------
    dict
        Variant name -> EvaluationResult, in the order of ``runs``.
    """
    groups = input_groups(runs)
    results: dict[str, EvaluationResult] = {}
    with worker_pool(max(1, min(jobs, len(groups)))) as pool:
        futures = [pool.submit(_evaluate_group, [(r.name, str(r.path)) for r in group], str(data_root), split,
                               device, batch_size, gains, None if cache_dir is None else str(cache_dir),
                               segmenter)
                   for group in groups]
        for future in futures:
            results.update(future.result())
    return {r.name: results[r.name] for r in runs}
