"""Every checkpoint loader names the file when a stored config does not build (DeepIPCv2, the baselines,
PolarNet); before, the config's own message (``unknown DeepIPCv2Config keys [...]``) named none."""

from __future__ import annotations

import pytest
import torch

from ipclab.baselines.train import BASELINE_FORMAT, load_baseline_checkpoint
from ipclab.deepipcv2.training import DEEPIPCV2_FORMAT, load_checkpoint
from ipclab.polarnet.checkpoint import POLARNET_FORMAT, load_polarnet

DEEP = {"format": DEEPIPCV2_FORMAT, "version": 1, "model_config": {}, "model_state": {},
        "loss_weights": [1.0, 1.0, 1.0], "epoch": 0, "train_config": {}, "projection_config": {},
        "history": [], "best_val": 0.0}
BASE = {"format": BASELINE_FORMAT, "version": 1, "model": "transfuser", "model_config": {}, "model_state": {},
        "epoch": 0, "train_config": {}, "history": [], "best_val": 0.0}
POLAR = {"format": POLARNET_FORMAT, "version": 1, "model_config": {}, "model_state": {}, "epoch": 0,
         "history": []}


@pytest.mark.parametrize("loader, state, expected", [
    (load_checkpoint, {**DEEP, "model_config": {"preset": "huge"}}, "unknown DeepIPCv2Config keys"),
    (load_checkpoint, {**DEEP, "projection_config": {"nope": 1}}, "unexpected keyword argument 'nope'"),
    (load_checkpoint, {**DEEP, "epoch": "two"}, "invalid literal for int()"),
    (load_baseline_checkpoint, {**BASE, "model_config": {"bogus": 1}}, "unknown TransFuserConfig keys"),
    (load_polarnet, {**POLAR, "model_config": {"grid": 3}}, "grid must be a PolarGrid, got int"),
    (load_polarnet, {**POLAR, "model_config": "lite"}, "PolarNet config must be a mapping, got str"),
], ids=["deepipcv2 config", "projection config", "epoch", "baseline config", "polarnet grid", "polarnet str"])
def test_a_config_that_does_not_build_names_the_checkpoint(tmp_path, loader, state, expected):
    path = tmp_path / "best.pt"
    torch.save(state, path)
    with pytest.raises(ValueError) as caught:
        loader(path)
    message = str(caught.value)
    assert message.startswith(f"{path}: ") and expected in message and "\n" not in message
