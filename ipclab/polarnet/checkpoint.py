"""PolarNet checkpoints: written atomically, read with ``weights_only=True``, rebuilt from the stored config.

Two kinds share one format (``"ipclab.polarnet"``): a training checkpoint (``last.pt``, ``best.pt`` of
``ipclab train-segmenter``: weights, config, optimiser, scheduler and RNG states, history) and a weights file
([export_weights][ipclab.polarnet.checkpoint.export_weights]: weights, config, history; a few MB for the
``lite`` preset). [load_polarnet][ipclab.polarnet.checkpoint.load_polarnet] reads either, and also the
released ``SemKITTI_PolarSeg.pt`` ([ipclab.polarnet.keymap][]).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import torch

from ipclab.polarnet.keymap import OFFICIAL_FILE, from_official, is_official_state_dict
from ipclab.polarnet.network import PolarNet
from ipclab.polarnet.presets import PolarNetConfig
from ipclab.runs import checkpoint_error, save_checkpoint, torch_load

POLARNET_FORMAT = "ipclab.polarnet"
POLARNET_FORMAT_VERSION = 1
_REQUIRED = ("model_config", "model_state", "epoch", "history")
_TRAINING_ONLY = ("optimizer", "scheduler", "rng")


@dataclass
class LoadedPolarNet:
    """A loaded PolarNet (eval mode) and what came with it."""

    model: PolarNet
    config: PolarNetConfig
    path: Path
    source: str  # "ipclab" (a checkpoint or weights file of ipclab) or "official" (SemKITTI_PolarSeg.pt)
    epoch: int = 0  # completed training epochs (0 for the released weights)
    history: list[dict] = field(default_factory=list)
    state: dict = field(default_factory=dict, repr=False)  # the raw saved mapping



def read_polarnet_state(path: str | Path) -> dict:
    """The raw mapping of an ipclab PolarNet checkpoint, checked for format, version and keys.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    ValueError
        If the file is unreadable, of another format (a DeepIPCv2 checkpoint, the released weights, a
        foreign file), newer than this ipclab reads, or lacks keys.
    """
    path = Path(path)
    state = torch_load(path)
    if not isinstance(state, dict) or state.get("format") != POLARNET_FORMAT:
        what = state.get("format") if isinstance(state, dict) and "format" in state else "no format key"
        raise ValueError(f"{path}: not an ipclab PolarNet checkpoint (expected format {POLARNET_FORMAT!r}, "
                         f"got {what!r})")
    return _check(state, path)


def load_polarnet(path: str | Path, device: str | torch.device = "cpu") -> LoadedPolarNet:
    """Load a PolarNet from an ipclab checkpoint, an ipclab weights file or the released
    ``SemKITTI_PolarSeg.pt``; the model is rebuilt from the stored config (the ``paper`` preset for the
    released file) and put in eval mode on ``device``.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    ValueError
        If the file is none of these, or its weights do not fit its config.
    """
    path = Path(path)
    raw = torch_load(path)
    if is_official_state_dict(raw):
        try:
            weights = from_official(raw)
        except ValueError as exc:
            raise ValueError(f"{path}: {exc}") from None
        model = PolarNet(PolarNetConfig.paper())
        model.load_state_dict(weights, strict=True)
        return LoadedPolarNet(model.to(device).eval(), model.config, path, "official")
    if not isinstance(raw, dict) or raw.get("format") != POLARNET_FORMAT:
        raise ValueError(f"{path}: not a PolarNet checkpoint (expected an ipclab file of format "
                         f"{POLARNET_FORMAT!r} or the released {OFFICIAL_FILE})")
    state = _check(raw, path)
    try:  # a stored config that does not build: its error, with the file's name
        config = PolarNetConfig.from_dict(state["model_config"])
        epoch, history = int(state["epoch"]), list(state["history"])
    except (ValueError, TypeError, KeyError) as exc:
        raise checkpoint_error(path, exc) from exc
    model = PolarNet(config)
    try:
        model.load_state_dict(state["model_state"], strict=True)
    except RuntimeError as exc:
        raise ValueError(f"{path}: weights do not fit the stored PolarNet config "
                         f"({str(exc).strip().splitlines()[0][:200]})") from exc
    return LoadedPolarNet(model.to(device).eval(), config, path, "ipclab", epoch, history, state)


def export_weights(checkpoint: str | Path, out: str | Path) -> Path:
    """Write a weights-only copy of a training checkpoint (no optimiser, scheduler or RNG state), atomically.

    Returns
    -------
    Path
        ``out``.
    """
    state = read_polarnet_state(checkpoint)
    slim = {k: v for k, v in state.items() if k not in _TRAINING_ONLY}
    slim["kind"] = "weights"
    save_checkpoint(out, slim)
    return Path(out)


def _check(state: dict, path: Path) -> dict:
    if not isinstance(state.get("version"), int) or state["version"] > POLARNET_FORMAT_VERSION:
        raise ValueError(f"{path}: checkpoint version {state.get('version')!r} is not one this ipclab reads "
                         f"(1 .. {POLARNET_FORMAT_VERSION})")
    missing = [k for k in _REQUIRED if k not in state]
    if missing:
        raise ValueError(f"{path}: checkpoint lacks keys {missing}")
    return state

