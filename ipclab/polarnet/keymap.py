"""The released PolarNet weights (``SemKITTI_PolarSeg.pt``) and their class order, in one place.

The file the PolarNet authors released for SemanticKITTI is a plain ``state_dict`` of the unwrapped model
(163 entries under ``PPmodel.``, ``BEV_model.network.`` and ``fea_compression.``; no ``module.`` prefix).
[PolarNet][ipclab.polarnet.network.PolarNet] with the ``paper`` preset has exactly these keys and shapes, so
the file loads with ``load_state_dict(strict=True)``; [from_official][ipclab.polarnet.keymap.from_official]
only strips a ``module.`` prefix (a copy saved from ``nn.DataParallel``) and checks what it reads.

Classes: the network predicts SemanticKITTI's 19 learning classes without unlabeled, in the learning map's
order, so network class k is learning class k + 1 (``car`` = 0 -> 1, ..., ``traffic-sign`` = 18 -> 19;
[Conventions: classes][conventions-classes]). The released test script writes k + 1 the same way before it
maps learning classes back to raw ids; ``velodyne/lidseg`` files hold learning classes, so k + 1 is final.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
import torch

from ipclab.polarnet.network import PolarNet
from ipclab.polarnet.presets import PolarNetConfig

OFFICIAL_PREFIXES = ("PPmodel.", "BEV_model.network.", "fea_compression.")
WRAPPER_PREFIX = "module."  # torch.nn.DataParallel's
OFFICIAL_FILE = "SemKITTI_PolarSeg.pt"


def network_to_learning(classes: np.ndarray | torch.Tensor) -> np.ndarray | torch.Tensor:
    """Network class k (0..18) to learning class k + 1 (1..19)."""
    return classes + 1


def learning_to_network(classes: np.ndarray | torch.Tensor) -> np.ndarray | torch.Tensor:
    """Learning class c (0..19) to the network's training target c - 1; unlabeled (0) becomes -1 (ignored)."""
    return classes - 1


def is_official_state_dict(obj: object) -> bool:
    """Whether ``obj`` looks like a released PolarNet ``state_dict`` (a mapping of tensors whose keys all
    start with the released prefixes, after an optional ``module.``)."""
    if not isinstance(obj, Mapping) or not obj:
        return False
    keys = [k[len(WRAPPER_PREFIX):] if isinstance(k, str) and k.startswith(WRAPPER_PREFIX) else k
            for k in obj]
    return all(isinstance(k, str) and k.startswith(OFFICIAL_PREFIXES) for k in keys) and all(
        isinstance(v, torch.Tensor) for v in obj.values())


def from_official(state: Mapping[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """The released ``state_dict`` as [PolarNet][ipclab.polarnet.network.PolarNet] (``paper``) keys.

    Raises
    ------
    ValueError
        If ``state`` is not such a mapping, or keys are missing, extra or of another shape than the
        ``paper`` preset's (the first few are named).
    """
    if not is_official_state_dict(state):
        raise ValueError("not a released PolarNet state_dict: expected a mapping of tensors under "
                         f"{', '.join(OFFICIAL_PREFIXES)}")
    state = {k[len(WRAPPER_PREFIX):] if k.startswith(WRAPPER_PREFIX) else k: v for k, v in state.items()}
    expected = {k: tuple(v.shape) for k, v in PolarNet(PolarNetConfig.paper()).state_dict().items()}
    missing = [k for k in expected if k not in state]
    extra = [k for k in state if k not in expected]
    wrong = [f"{k} {tuple(state[k].shape)} (expected {expected[k]})" for k in expected
             if k in state and tuple(state[k].shape) != expected[k]]
    if missing or extra or wrong:
        raise ValueError(f"the state_dict does not fit PolarNet's paper preset: missing {missing[:3]}, "
                         f"unexpected {extra[:3]}, wrong shape {wrong[:3]}")
    return state


def load_official(path: str | Path, device: str | torch.device = "cpu") -> PolarNet:
    """Build the ``paper`` PolarNet and load ``SemKITTI_PolarSeg.pt`` into it strictly (eval mode).

    ``torch.load(..., weights_only=True)``: the file must hold only tensors.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    ValueError
        If the file is unreadable or not a released PolarNet ``state_dict``.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"PolarNet weights not found: {path}")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # a truncated zip, a foreign pickle: not weights
        raise ValueError(f"{path}: not a readable weights file ({_first_line(exc)})") from exc
    try:
        state = from_official(state)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
    model = PolarNet(PolarNetConfig.paper())
    model.load_state_dict(state, strict=True)
    return model.to(device).eval()


def read_listing(path: str | Path) -> list[tuple[str, tuple[int, ...]]]:
    """Read a ``key<TAB>shape`` listing of a ``state_dict`` (``#`` comments; shape ``64x9`` or ``scalar``)."""
    entries = []
    for number, line in enumerate(Path(path).read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        parts = line.split("\t")
        if len(parts) != 2:
            raise ValueError(f"{path}:{number}: expected key<TAB>shape, got {line!r:.80}")
        key, shape = parts
        entries.append((key, () if shape == "scalar" else tuple(int(n) for n in shape.split("x"))))
    return entries


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return (text.splitlines()[0] if text else type(exc).__name__)[:200]
