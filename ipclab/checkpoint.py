"""A training run's files: the checkpoints ``last.pt`` and ``best.pt``, the CSV log, and keeping them in line.

A checkpoint holds everything needed to rebuild the model (its config) and to resume bit for bit (optimiser,
scheduler, MGN and RNG states; [ipclab.train][] writes it after every epoch).
[load_checkpoint][ipclab.checkpoint.load_checkpoint] rebuilds the network from the file alone with
``torch.load(..., weights_only=True)``; [sync_run][ipclab.checkpoint.sync_run] repairs ``best.pt`` and
``log.csv`` after a kill between an epoch's writes; [read_log][ipclab.checkpoint.read_log] reads the log.
"""

from __future__ import annotations

import csv
import io
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from ipclab._atomic import atomic_write, write_error
from ipclab.model import DeepIPCv2, DeepIPCv2Config
from ipclab.projection import ProjectionConfig
from ipclab.train_config import TASKS, TrainConfig, resolve_device

LAST, BEST, LOG = "last.pt", "best.pt", "log.csv"
CHECKPOINT_FORMAT = "ipclab.deepipcv2"
CHECKPOINT_VERSION = 1
LOG_COLUMNS = ("epoch", *(f"train_{t}" for t in TASKS), "train_total", *(f"val_{t}" for t in TASKS),
               "val_total", "val_metric", "lr", *(f"a_{t}" for t in TASKS), "epoch_time_s")


@dataclass
class Checkpoint:
    """A loaded checkpoint: the rebuilt model (eval mode) and what was saved with it."""

    model: DeepIPCv2
    config: DeepIPCv2Config
    loss_weights: np.ndarray  # (3,) MGN weights a0 (waypoints), a1 (steering), a2 (throttle)
    epoch: int  # completed epochs
    train_config: TrainConfig
    projection: ProjectionConfig
    history: list[dict]
    best_val: float
    path: Path
    state: dict = field(repr=False)  # the raw saved mapping (optimizer, scheduler, MGN and RNG states)
    sensor: dict | None = None  # training data sensor settings (layout.sensor_settings); None: older file


def save_checkpoint(path: str | Path, state: dict) -> None:
    """Write a checkpoint mapping atomically (a crash leaves the previous file intact).

    Raises
    ------
    ipclab._atomic.WriteError
        An ``OSError`` naming ``path`` when it cannot be written (disk full, read-only, no permission);
        ``torch.save``'s ``RuntimeError`` on a short write becomes one too. No temporary file is left.
    """
    try:
        with atomic_write(path) as f:
            torch.save(state, f)
    except RuntimeError as exc:
        raise write_error(path, exc) from exc


def load_checkpoint(path: str | Path, device: str = "cpu") -> Checkpoint:
    """Load a training checkpoint and rebuild its model from the stored config alone.

    Uses ``torch.load(..., weights_only=True)``: checkpoints hold only tensors and plain Python values.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    ValueError
        If the file is not a readable ipclab checkpoint (truncated, corrupt, foreign or missing keys).
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"checkpoint not found: {path}")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # truncated zip, foreign pickle, ...: all mean "not a checkpoint"
        reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ValueError(f"{path}: not a readable ipclab checkpoint ({reason[:200]})") from exc
    if not isinstance(state, dict) or state.get("format") != CHECKPOINT_FORMAT:
        raise ValueError(
            f"{path}: not an ipclab DeepIPCv2 checkpoint (expected format {CHECKPOINT_FORMAT!r})"
        )
    if state.get("version", 0) > CHECKPOINT_VERSION:
        raise ValueError(f"{path}: checkpoint version {state['version']} is newer than this ipclab reads")
    required = ("model_config", "model_state", "loss_weights", "epoch", "train_config", "projection_config",
                "history", "best_val")
    missing = [k for k in required if k not in state]
    if missing:
        raise ValueError(f"{path}: checkpoint lacks keys {missing}")
    config = DeepIPCv2Config.from_dict(state["model_config"])
    model = DeepIPCv2(config)
    try:
        model.load_state_dict(state["model_state"])
    except RuntimeError as exc:
        raise ValueError(
            f"{path}: weights do not fit the stored model config ({str(exc).splitlines()[0]})"
        ) from exc
    model.to(resolve_device(device)).eval()
    weights = np.asarray(state["loss_weights"], dtype=np.float64)
    if weights.shape != (3,) or not np.all(np.isfinite(weights)):
        raise ValueError(f"{path}: loss_weights must be 3 finite numbers, got {state['loss_weights']!r}")
    return Checkpoint(model, config, weights, int(state["epoch"]),
                      TrainConfig.from_dict(state["train_config"]),
                      ProjectionConfig(**state["projection_config"]), list(state["history"]),
                      float(state["best_val"]), path, state, _sensor(state.get("sensor"), path))


def _sensor(value, path: Path) -> dict | None:
    if value is None:
        return None
    if not isinstance(value, dict) or "source" not in value:
        raise ValueError(f"{path}: sensor settings must be a mapping with a 'source', got {value!r:.80}")
    return dict(value)


def read_log(run_dir: str | Path) -> dict[str, np.ndarray]:
    """Read a run's ``log.csv`` into one float array per column (see ``LOG_COLUMNS``)."""
    path = Path(run_dir) / LOG if Path(run_dir).is_dir() else Path(run_dir)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: the training log has no epochs yet")
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def log_text(history: list[dict], columns: tuple[str, ...] = LOG_COLUMNS) -> str:
    """The ``log.csv`` text of a run's history (one row per epoch, floats to 8 significant digits).

    ``columns`` are the CSV's columns (the driving trainer's ``LOG_COLUMNS`` by default; PolarNet's trainer
    passes its own).
    """
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    for row in history:
        writer.writerow({k: (f"{v:.8g}" if isinstance(v, float) else v) for k, v in row.items()})
    return buf.getvalue()


def commit_epoch(run_dir: str | Path, state: dict, improved: bool, history: list[dict],
                 columns: tuple[str, ...] = LOG_COLUMNS,
                 save: Callable[[Path, dict], None] = save_checkpoint) -> None:
    """End an epoch with its three writes, in the order [sync_run][ipclab.checkpoint.sync_run] recovers
    from: ``last.pt``, then ``best.pt`` when the epoch ``improved``, then ``log.csv`` (``history`` under
    ``columns``). Every trainer ends its epochs so (DeepIPCv2's, PolarNet's, the baselines'); ``save`` is the
    trainer's checkpoint writer, all of them atomic."""
    run_dir = Path(run_dir)
    save(run_dir / LAST, state)
    if improved:
        save(run_dir / BEST, state)
    with atomic_write(run_dir / LOG, "w") as f:
        f.write(log_text(history, columns))


def sync_run(run_dir: str | Path, state: dict | None = None) -> list[str]:
    """Bring ``best.pt`` and ``log.csv`` of a run folder in line with its ``last.pt``.

    An epoch ends with three writes, ``last.pt``, then ``best.pt`` when it improved, then ``log.csv``
    ([`Trainer.fit`][ipclab.train.Trainer.fit]); a kill between them leaves the later files one epoch
    behind. ``last.pt`` then holds the epoch that was being committed, so ``best.pt`` becomes a byte copy of
    ``last.pt`` when that epoch is its best one and ``best.pt`` holds another, and ``log.csv`` is rewritten
    from ``last.pt``'s history when its text differs. Both writes are atomic.

    Parameters
    ----------
    run_dir : str or Path
        Run folder of [`train`][ipclab.train.train].
    state : dict, optional
        ``last.pt``'s mapping when already loaded (it is read otherwise).

    Returns
    -------
    list of str
        One note per file brought in line (empty when nothing needed it, or the folder has no ``last.pt``).
        A ``best.pt`` that differs from ``last.pt``'s best epoch when that epoch is no longer in ``last.pt``
        cannot be rebuilt; it is left as it is, with a RuntimeWarning.
    """
    run_dir = Path(run_dir)
    last, best, log = run_dir / LAST, run_dir / BEST, run_dir / LOG
    if state is None:
        if not last.is_file():
            return []
        state = load_checkpoint(last).state
    epoch, best_epoch = int(state["epoch"]), int(state.get("best_epoch", 0))
    notes = []
    if best_epoch > 0:
        try:
            best_state = torch.load(best, map_location="cpu", weights_only=True) if best.is_file() else {}
            held = int(best_state.get("epoch", 0)) if isinstance(best_state, dict) else 0
        except Exception:  # a truncated or foreign best.pt is simply not in line
            held = 0
        if held != best_epoch and best_epoch == epoch:
            with atomic_write(best) as f:
                f.write(last.read_bytes())
            notes.append(f"{best}: restored epoch {best_epoch} (the best) from {LAST}; it held "
                         + (f"epoch {held}" if held else "no readable checkpoint"))
        elif held != best_epoch:
            warnings.warn(f"{best} holds epoch {held or 'none'}, but {LAST} names epoch {best_epoch} the "
                          f"best, and {LAST} has moved on to epoch {epoch}: those weights are not kept "
                          "anywhere; best.pt is left as it is", RuntimeWarning, stacklevel=2)
    notes += sync_log(log, list(state["history"]))
    return notes


def sync_log(log: Path, history: list[dict], columns: tuple[str, ...] = LOG_COLUMNS) -> list[str]:
    """Rewrite the CSV ``log`` from a checkpoint's ``history`` when its text differs (atomically); one note
    when it did, none otherwise. Both trainers' ``sync_run`` use it."""
    text = log_text(history, columns)
    if log.is_file() and log.read_text() == text:
        return []
    with atomic_write(log, "w") as f:
        f.write(text)
    return [f"{log}: rewritten from {LAST}'s history ({len(history)} epochs)"]
