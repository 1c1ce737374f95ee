"""TransFuser without a speed input (the remedy for a cloned policy's speed confusion): what it drops, that
its plan no longer depends on the speed, and where the option is refused."""

from __future__ import annotations

import dataclasses

import pytest
import torch

from ipclab.baselines import FusionGPT, LateFusion, LateFusionConfig, TransFuser, TransFuserConfig
from ipclab.baselines.driver import BaselineDriver
from ipclab.baselines.train import BaselineTrainConfig
from ipclab.runs import count_parameters


def _inputs(batch: int = 2, seed: int = 0):
    g = torch.Generator().manual_seed(seed)
    image = torch.randint(0, 256, (batch, 3, 128, 256), generator=g).float()
    lidar = (torch.rand(batch, 2, 128, 256, generator=g) < 0.05).float()
    rp1 = torch.randn(batch, 2, generator=g) + torch.tensor([0.0, 4.0])
    rp2 = torch.randn(batch, 2, generator=g) + torch.tensor([0.0, 8.0])
    return image, lidar, rp1, rp2


def test_no_speed_input_drops_the_velocity_embeddings_and_nothing_else():
    with_speed = TransFuser(TransFuserConfig.lite(), seed=0)
    without = TransFuser(dataclasses.replace(TransFuserConfig.lite(), speed_input=False), seed=0)
    # one Linear(2, C) a fusion module, 2 C weights + C biases, C = 16, 32, 64, 128 in the lite preset
    assert count_parameters(with_speed) - count_parameters(without) == 3 * (16 + 32 + 64 + 128) == 720
    assert all(t.vel_emb is None for t in without.transformers)
    assert count_parameters(FusionGPT(64, n_layer=1, velocity_size=0)) == (
        12 * 64 * 64 + 13 * 64 + 64 * 64 + 2 * 64)  # the block, positions and final LayerNorm
    with pytest.raises(ValueError, match="velocity_size must be an integer >= 0"):
        FusionGPT(64, velocity_size=-1)
    with pytest.raises(ValueError, match="speed_input must be True or False"):
        TransFuserConfig(speed_input="no")


def test_the_plan_depends_on_the_speed_only_with_the_speed_input():
    image, lidar, rp1, rp2 = _inputs()
    slow, fast = torch.full((2, 2), 1.0), torch.full((2, 2), 9.0)
    for speed_input in (True, False):
        config = dataclasses.replace(TransFuserConfig.lite(), speed_input=speed_input)
        model = TransFuser(config, seed=0).eval()
        with torch.no_grad():
            a, b = model(image, lidar, slow, rp1, rp2), model(image, lidar, fast, rp1, rp2)
        assert torch.equal(a, b) is (not speed_input)


def test_the_option_is_transfusers_and_travels_with_the_run():
    config = BaselineTrainConfig(model="transfuser", speed_input=False)
    assert config.model_config().speed_input is False
    assert BaselineTrainConfig.from_dict(config.to_dict()).speed_input is False
    assert BaselineTrainConfig(model="transfuser").model_config().speed_input is True  # the authors'
    with pytest.raises(ValueError, match="latefusion reads no speed already"):
        BaselineTrainConfig(model="latefusion", speed_input=False)


def test_a_fixed_speed_is_refused_for_a_network_that_reads_none():
    for model in (TransFuser(dataclasses.replace(TransFuserConfig.lite(), speed_input=False)),
                  LateFusion(LateFusionConfig.lite())):
        with pytest.raises(ValueError, match="reads none"):
            BaselineDriver(model, speed_input=8.0)
    BaselineDriver(TransFuser(TransFuserConfig.lite()), speed_input=8.0)  # the authors' network: allowed


@pytest.mark.parametrize("model", ["deepipcv2", "latefusion"])
def test_the_cli_flag_is_refused_for_other_models_in_one_line(model, tmp_path, capsys):
    from ipclab import cli

    rc = cli.main(["train", "--model", model, "--data", str(tmp_path), "--out", str(tmp_path / "run"),
                   "--no-speed-input", "--quiet"])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "only applies to --model transfuser" in err
    assert not (tmp_path / "run").exists()
