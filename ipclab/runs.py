"""A training run's folder and what makes it resumable, shared by every trainer of ipclab.

DeepIPCv2's trainer ([ipclab.deepipcv2.training][]), PolarNet's ([ipclab.polarnet.train][]) and the
camera-LiDAR baselines' ([ipclab.baselines.train][]) keep their runs alike:

- a run folder holds ``last.pt`` (written after every epoch), ``best.pt`` (the epoch with the best
  validation score) and ``log.csv`` (one row per epoch); [commit_epoch][ipclab.runs.commit_epoch] ends an
  epoch with those three writes, in an order [sync_run][ipclab.runs.sync_run] recovers from after a kill
  between them;
- every checkpoint is a plain mapping read with ``torch.load(..., weights_only=True)``
  ([torch_load][ipclab.runs.torch_load]) and names its ``format``: ``"ipclab.deepipcv2"``,
  ``"ipclab.polarnet"`` or ``"ipclab.baseline"``; [peek_checkpoint][ipclab.runs.peek_checkpoint] tells
  which without reading the weights. No checkpoint stores a class path, so a module that moves never
  breaks a file;
- seeding and the random states a checkpoint stores ([seed_everything][ipclab.runs.seed_everything],
  [rng_state][ipclab.runs.rng_state]), so that a resumed run equals an uninterrupted one, and the device a
  run asks for ([resolve_device][ipclab.runs.resolve_device]).
"""

from __future__ import annotations

import csv
import io
import random
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import torch

from ipclab._atomic import atomic_write, write_error

LAST, BEST, LOG = "last.pt", "best.pt", "log.csv"  # the three files of a run folder


# ------------------------------------------------------------------------------------------- checkpoints
def torch_load(path: str | Path) -> Any:
    """``torch.load(path, weights_only=True)`` on the CPU, with errors that name the file.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    ValueError
        If it is not a readable checkpoint (truncated, corrupt, a foreign pickle).
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"checkpoint not found: {path}")
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # truncated zip, foreign pickle, ...: all mean "not a checkpoint"
        text = str(exc).strip()
        reason = (text.splitlines()[0] if text else type(exc).__name__)[:200]
        raise ValueError(f"{path}: not a readable ipclab checkpoint ({reason})") from exc


def checkpoint_error(path: str | Path, exc: BaseException) -> ValueError:
    """A ValueError ``<path>: <first line of exc>`` for a checkpoint whose stored config does not build (its
    own messages, such as ``unknown DeepIPCv2Config keys [...]``, name no file)."""
    text = str(exc).strip()
    return ValueError(f"{path}: {text.splitlines()[0] if text else type(exc).__name__}")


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


class CheckpointKind(NamedTuple):
    """What [peek_checkpoint][ipclab.runs.peek_checkpoint] sees of a file."""

    format: str | None  # "ipclab.deepipcv2", "ipclab.polarnet", "ipclab.baseline"; None: not an ipclab file
    model: str | None  # a baseline's network ("transfuser", "latefusion"); None for the other formats


def peek_checkpoint(path: str | Path) -> CheckpointKind:
    """The format (and a baseline's network) of a checkpoint, read memory-mapped: the weights are not read,
    so this is a cheap look before the right loader runs. Anything unreadable or foreign is
    ``CheckpointKind(None, None)``; the loader then says what is wrong with it."""
    path = Path(path)
    if not path.is_file():
        return CheckpointKind(None, None)
    try:
        state = torch.load(path, map_location="cpu", weights_only=True, mmap=True)
    except Exception:  # not a torch zip, a foreign pickle, ...: the loader will say why
        return CheckpointKind(None, None)
    if not isinstance(state, dict) or not isinstance(state.get("format"), str):
        return CheckpointKind(None, None)
    model = state.get("model")
    return CheckpointKind(state["format"], model if isinstance(model, str) else None)


# -------------------------------------------------------------------------------------------- run folder
def log_text(history: list[dict], columns: tuple[str, ...] | None = None) -> str:
    """The ``log.csv`` text of a run's history: one row per epoch, floats to 8 significant digits.

    ``columns`` are the CSV's columns; by default the keys of the first epoch's row (every trainer writes its
    rows in its columns' order).
    """
    columns = tuple(history[0]) if columns is None and history else tuple(columns or ())
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    for row in history:
        writer.writerow({k: (f"{v:.8g}" if isinstance(v, float) else v) for k, v in row.items()})
    return buf.getvalue()


def read_log(run_dir: str | Path) -> dict[str, np.ndarray]:
    """A run's ``log.csv`` (the folder or the file itself) as one float array per column."""
    path = Path(run_dir) / LOG if Path(run_dir).is_dir() else Path(run_dir)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: the training log has no epochs yet")
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def commit_epoch(run_dir: str | Path, state: dict, improved: bool, history: list[dict],
                 columns: tuple[str, ...] | None = None,
                 save: Callable[[Path, dict], None] = save_checkpoint) -> None:
    """End an epoch with its three writes, in the order [sync_run][ipclab.runs.sync_run] recovers from:
    ``last.pt``, then ``best.pt`` when the epoch ``improved``, then ``log.csv`` (``history`` under
    ``columns``). ``save`` is the trainer's checkpoint writer; every write is atomic."""
    run_dir = Path(run_dir)
    save(run_dir / LAST, state)
    if improved:
        save(run_dir / BEST, state)
    with atomic_write(run_dir / LOG, "w") as f:
        f.write(log_text(history, columns))


def sync_log(log: Path, history: list[dict], columns: tuple[str, ...] | None = None) -> list[str]:
    """Rewrite the CSV ``log`` from a checkpoint's ``history`` when its text differs (atomically); one note
    when it did, none otherwise."""
    text = log_text(history, columns)
    if log.is_file() and log.read_text() == text:
        return []
    with atomic_write(log, "w") as f:
        f.write(text)
    return [f"{log}: rewritten from {LAST}'s history ({len(history)} epochs)"]


def sync_run(run_dir: str | Path, state: dict | None = None) -> list[str]:
    """Bring ``best.pt`` and ``log.csv`` of a run folder in line with its ``last.pt``.

    An epoch ends with three writes ([commit_epoch][ipclab.runs.commit_epoch]); a kill between them leaves
    the later files one epoch behind. ``last.pt`` then holds the epoch that was being committed, so
    ``best.pt`` becomes a byte copy of ``last.pt`` when that epoch is its best one and ``best.pt`` holds
    another, and ``log.csv`` is rewritten from ``last.pt``'s history when its text differs. Both writes are
    atomic. The same for every trainer: a checkpoint's ``epoch``, ``best_epoch`` and ``history`` keys are all
    it reads.

    Parameters
    ----------
    run_dir : str or Path
        The run folder.
    state : dict, optional
        ``last.pt``'s mapping when already loaded (it is read otherwise).

    Returns
    -------
    list of str
        One note per file brought in line (empty when nothing needed it, or the folder has no ``last.pt``).
        A ``best.pt`` that differs from ``last.pt``'s best epoch when that epoch is no longer in ``last.pt``
        cannot be rebuilt; it is left as it is, with a RuntimeWarning.

    Raises
    ------
    ValueError
        If ``last.pt`` is unreadable or lacks ``epoch`` and ``history``.
    """
    run_dir = Path(run_dir)
    last, best, log = run_dir / LAST, run_dir / BEST, run_dir / LOG
    if state is None:
        if not last.is_file():
            return []
        state = torch_load(last)
    if not isinstance(state, dict) or "epoch" not in state or "history" not in state:
        raise ValueError(f"{last}: not a training checkpoint (no 'epoch' and 'history')")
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
    history = list(state["history"])
    if history:
        notes += sync_log(log, history)
    return notes


def count_parameters(module: torch.nn.Module, trainable: bool = True) -> int:
    """Number of parameters of ``module`` (only those with ``requires_grad`` when ``trainable``): the size a
    paper's table reports for a network (Table 1 for DeepIPCv2, Table 2 for the baselines)."""
    return sum(p.numel() for p in module.parameters() if p.requires_grad or not trainable)


@dataclass
class TrainResult:
    """What a trainer's ``train`` function returns."""

    out_dir: Path
    epochs: int  # completed epochs, including those of earlier sessions of a resumed run
    best_epoch: int
    best_val: float  # the best validation score (each trainer says which)
    stopped_early: bool
    history: list[dict]
    notes: list[str] = field(default_factory=list)  # files brought in line on resume (sync_run)


# ------------------------------------------------------------------------------ seeds, states and devices
def seed_everything(seed: int) -> None:
    """Seed Python, numpy and torch (all devices) and ask cuDNN for deterministic kernels."""
    random.seed(seed)
    np.random.seed(seed % 2**32)  # noqa: NPY002 (the legacy global RNG, for code that still uses it)
    torch.manual_seed(seed)
    torch.backends.cudnn.deterministic = True
    torch.backends.cudnn.benchmark = False


def seed_worker(worker_id: int) -> None:
    """A DataLoader's ``worker_init_fn``: seed each worker's numpy and Python RNGs from its torch seed."""
    seed = torch.initial_seed() % 2**32
    np.random.seed(seed)  # noqa: NPY002
    random.seed(seed)


def rng_state() -> dict:
    """Python's, numpy's and torch's (CPU and CUDA) random states, as plain values a ``weights_only``
    checkpoint can hold; [set_rng_state][ipclab.runs.set_rng_state] restores them."""
    name, keys, pos, has_gauss, gauss = np.random.get_state()  # noqa: NPY002
    numpy_state = {"name": name, "keys": torch.from_numpy(keys.astype(np.int64)), "pos": int(pos),
                   "has_gauss": int(has_gauss), "gauss": float(gauss)}  # plain: weights_only
    state = {"python": random.getstate(), "torch": torch.get_rng_state(), "numpy": numpy_state}
    if torch.cuda.is_available():
        state["cuda"] = torch.cuda.get_rng_state_all()
    return state


def set_rng_state(state: dict) -> None:
    """Restore the random states saved by [rng_state][ipclab.runs.rng_state] (what makes a resumed run
    equal an uninterrupted one)."""
    random.setstate(_tuples(state["python"]))
    torch.set_rng_state(state["torch"])
    n = state["numpy"]
    keys = n["keys"].numpy().astype(np.uint32)
    np.random.set_state((n["name"], keys, n["pos"], n["has_gauss"], n["gauss"]))  # noqa: NPY002
    if "cuda" in state and torch.cuda.is_available():
        torch.cuda.set_rng_state_all(state["cuda"])


def _tuples(x):
    return tuple(_tuples(v) for v in x) if isinstance(x, (list, tuple)) else x


def cpu_flags() -> frozenset[str]:
    """The CPU's feature flags as Linux lists them in ``/proc/cpuinfo`` (``avx2``, ``amx_bf16``, ...); empty
    elsewhere or when the file cannot be read."""
    try:
        lines = Path("/proc/cpuinfo").read_text().splitlines()
    except OSError:
        return frozenset()
    return frozenset(next((line.split(":", 1)[1].split() for line in lines if line.startswith("flags")), []))


def check_bf16_training(device: torch.device) -> None:
    """Refuse bfloat16 autocast training on a CPU without AMX units, in one line, before any work.

    bf16 training is checked on CUDA and on CPUs with AMX (``amx_bf16``), where oneDNN runs bf16 matrix
    products in hardware. On a CPU with ``avx512_bf16`` and no AMX, one epoch's losses came out NaN
    (torch 2.13.0+cpu; the operation was not found: no such CPU was at hand to bisect on); on an AVX2 CPU
    bf16 is emulated in float32 and trains, but slower than float32 itself. Neither is worth a run.

    Raises
    ------
    ValueError
        On a CPU device whose flags lack ``amx_bf16``.
    """
    if device.type == "cpu" and "amx_bf16" not in cpu_flags():
        have = "avx512_bf16 without AMX, where it gave NaN losses" if "avx512_bf16" in cpu_flags() else (
            "no AMX units, where bf16 is emulated and slower than fp32")
        raise ValueError(f"bf16 training on this CPU is refused ({have}); use --precision fp32, or bf16 on "
                         "a CUDA device or a CPU with AMX")


def resolve_device(name: str) -> torch.device:
    """A torch device for ``"cpu"``, ``"cuda"``/``"cuda:N"`` or ``"mps"``, checked to be available."""
    if name == "cpu":
        return torch.device("cpu")
    if name == "cuda" or name.startswith("cuda:"):
        if not torch.cuda.is_available():
            raise ValueError(
                f"device {name!r} asked for, but this torch ({torch.__version__}) sees no CUDA GPU"
            )
        return torch.device(name)
    if name == "mps":
        if not torch.backends.mps.is_available():
            raise ValueError("device 'mps' asked for, but torch.backends.mps.is_available() is False")
        return torch.device("mps")
    raise ValueError(f"device must be 'cpu', 'cuda', 'cuda:N' or 'mps', got {name!r}")
