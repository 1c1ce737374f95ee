"""Training: checkpoints, CSV log, determinism, resume after a kill, checkpoint errors, CLI exit codes."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest
import torch
from conftest import TRAIN_EPOCHS
from torch.utils.data import DataLoader

from ipclab import cli
from ipclab.dataset.driving import DrivingDataset
from ipclab.deepipcv2.mgn import multitask_losses
from ipclab.deepipcv2.network import DeepIPCv2Config
from ipclab.deepipcv2.training import (
    DEEPIPCV2_LOG_COLUMNS,
    PLATEAU_PATIENCE,
    TrainConfig,
    Trainer,
    load_checkpoint,
    train,
)
from ipclab.runs import BEST, LAST, LOG, read_log, resolve_device

LOSS_COLUMNS = [c for c in DEEPIPCV2_LOG_COLUMNS if c not in ("epoch_time_s",)]


def test_run_writes_checkpoints_and_log(trained_run):
    assert (trained_run / LAST).is_file() and (trained_run / BEST).is_file()
    with open(trained_run / LOG, newline="") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["epoch"]) for r in rows] == list(range(1, TRAIN_EPOCHS + 1))
    assert list(rows[0]) == list(DEEPIPCV2_LOG_COLUMNS)
    log = read_log(trained_run)
    np.testing.assert_allclose(log["a_wp"] + log["a_st"] + log["a_th"], 3.0, rtol=1e-5)  # MGN keeps sum = 3
    np.testing.assert_allclose(log["val_metric"], log["val_wp"] + log["val_st"] + log["val_th"], rtol=1e-6)
    np.testing.assert_allclose(log["lr"], 1e-4)  # no plateau within two epochs
    assert np.all(log["epoch_time_s"] > 0)


def test_checkpoint_alone_rebuilds_the_model(trained_run):
    ck = load_checkpoint(trained_run / LAST)
    assert ck.epoch == TRAIN_EPOCHS and ck.config == DeepIPCv2Config.lite("seg", "both")
    assert ck.train_config.preset == "lite" and ck.train_config.batch_size == 10
    assert ck.loss_weights.shape == (3,) and ck.loss_weights.sum() == pytest.approx(3.0, rel=1e-5)
    assert not ck.model.training
    best = load_checkpoint(trained_run / BEST)
    assert best.best_val == min(r["val_total"] for r in ck.history)


def test_rebuilt_model_reproduces_the_logged_validation_losses(trained_run, synthetic_root):
    ck = load_checkpoint(trained_run / LAST)
    val = DrivingDataset(synthetic_root, "val", projection=ck.projection, progress=False)
    batch = next(iter(DataLoader(val, batch_size=len(val))))
    with torch.no_grad():
        out = ck.model(
            batch["front"], batch["bev"], batch["rp1"], batch["rp2"], batch["wheels"], batch["command"]
        )
    losses = [float(v) for v in multitask_losses(out, batch)]
    logged = [ck.history[-1][f"val_{t}"] for t in ("wp", "st", "th")]
    np.testing.assert_allclose(losses, logged, rtol=1e-6)


def test_paper_hyperparameters_are_the_defaults():
    cfg = TrainConfig()
    assert (cfg.lr, cfg.weight_decay, cfg.batch_size, cfg.lr_factor) == (1e-4, 1e-3, 10, 0.5)
    assert cfg.lr_patience == 5 and cfg.early_stop_patience == 30 and cfg.mgn_alpha == 1.5
    assert TrainConfig(schedule="reference").lr_patience == PLATEAU_PATIENCE["reference"] == 4


def test_same_seed_same_losses_and_kill_mid_epoch_resumes_exactly(
    synthetic_root, trained_run, tmp_path, monkeypatch
):
    reference = load_checkpoint(trained_run / LAST).history
    out = tmp_path / "killed"
    calls = {"n": 0}
    real = Trainer._forward

    def dies_in_epoch_2(self, batch):  # epoch 1 = 2 train + 1 val batches; the 4th call is in epoch 2
        calls["n"] += 1
        if calls["n"] == 4:
            raise KeyboardInterrupt
        return real(self, batch)

    monkeypatch.setattr(Trainer, "_forward", dies_in_epoch_2)
    with pytest.raises(KeyboardInterrupt):
        train(synthetic_root, out, TrainConfig(max_epochs=TRAIN_EPOCHS, seed=0), progress=False)
    monkeypatch.setattr(Trainer, "_forward", real)
    assert load_checkpoint(out / LAST).epoch == 1  # the unfinished epoch 2 is lost, nothing more
    first = read_log(out)
    for c in LOSS_COLUMNS:  # same seed, same epoch 1 (the CSV keeps 8 significant digits)
        assert first[c][0] == pytest.approx(reference[0][c], rel=1e-7, abs=1e-12), c
    result = train(synthetic_root, out, resume=True, progress=False)
    assert result.epochs == TRAIN_EPOCHS
    for mine, theirs in zip(result.history, reference):
        for c in LOSS_COLUMNS:  # bit for bit: same seed, same data order, restored optimiser/MGN/RNG
            assert mine[c] == theirs[c], (mine["epoch"], c)
    resumed, uninterrupted = load_checkpoint(out / LAST).model, load_checkpoint(trained_run / LAST).model
    for (name, a), b in zip(resumed.state_dict().items(), uninterrupted.state_dict().values()):
        assert torch.equal(a, b), name


def test_resume_refuses_other_settings_and_fresh_run_refuses_used_folder(synthetic_root, trained_run):
    with pytest.raises(ValueError, match="already holds a run"):
        train(synthetic_root, trained_run, TrainConfig(max_epochs=1), progress=False)
    with pytest.raises(ValueError, match=r"cannot resume .* different \['inputs'\]"):
        train(
            synthetic_root, trained_run, TrainConfig(inputs="dep", max_epochs=1), resume=True, progress=False
        )
    finished = train(synthetic_root, trained_run, resume=True, progress=False)  # at the cap: nothing to do
    assert finished.epochs == TRAIN_EPOCHS


def test_missing_and_corrupt_checkpoints_fail_clearly(trained_run, tmp_path):
    with pytest.raises(FileNotFoundError, match="checkpoint not found"):
        load_checkpoint(tmp_path / "nope.pt")
    truncated = tmp_path / "truncated.pt"
    truncated.write_bytes((trained_run / LAST).read_bytes()[:5000])
    with pytest.raises(ValueError, match="not a readable ipclab checkpoint"):
        load_checkpoint(truncated)
    foreign = tmp_path / "foreign.pt"
    torch.save({"weights": torch.zeros(3)}, foreign)
    with pytest.raises(ValueError, match="not an ipclab DeepIPCv2 checkpoint"):
        load_checkpoint(foreign)
    state = torch.load(trained_run / LAST, weights_only=True)
    del state["loss_weights"]
    torch.save(state, tmp_path / "partial.pt")
    with pytest.raises(ValueError, match=r"lacks keys \['loss_weights'\]"):
        load_checkpoint(tmp_path / "partial.pt")


def test_bad_options_are_refused():
    with pytest.raises(ValueError, match="preset must be one of"):
        TrainConfig(preset="huge")
    with pytest.raises(ValueError, match="batch_size must be an integer >= 1"):
        TrainConfig(batch_size=0)
    with pytest.raises(ValueError, match="device must be"):
        resolve_device("tpu")
    if not torch.cuda.is_available():
        with pytest.raises(ValueError, match="sees no CUDA GPU"):
            resolve_device("cuda")
    assert math.isclose(TrainConfig().lr, 1e-4)


def test_cli_exit_code_2_for_bad_input(tmp_path, synthetic_root, trained_run, capsys):
    assert cli.main(["train", "--data", str(tmp_path / "missing"), "--out", str(tmp_path / "r")]) == 2
    assert "dataset folder not found" in capsys.readouterr().err
    assert cli.main(["train", "--data", str(synthetic_root), "--out", str(trained_run), "--epochs", "1"]) == 2
    assert "already holds a run" in capsys.readouterr().err
    assert cli.main(["train", "--data", str(synthetic_root), "--out", str(tmp_path / "r"), "--resume"]) == 2
    assert (
        cli.main(["train", "--data", str(synthetic_root), "--out", str(tmp_path / "r"), "--batch-size", "0"])
        == 2
    )
    assert "batch_size must be an integer >= 1" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        cli.main(["train", "--data", str(synthetic_root), "--out", str(tmp_path / "r"), "--inputs", "rgb"])
    assert exc.value.code == 2


def test_warm_start_takes_only_the_weights_and_is_checked_before_any_work(
        synthetic_root, trained_run, tmp_path, capsys):
    from ipclab._hash import sha256_file

    init = str(trained_run / LAST)
    source = load_checkpoint(init)
    trainer = Trainer(synthetic_root, tmp_path / "warm", TrainConfig(max_epochs=1, init=init), progress=False)
    fresh = {k: v.clone() for k, v in trainer.model.state_dict().items()}
    trainer.warm_start(source)
    state = trainer.model.state_dict()
    assert all(torch.equal(state[k], v) for k, v in source.model.state_dict().items())
    assert any(not torch.equal(fresh[k], state[k]) for k in state)  # it did replace the seeded init
    assert trainer.epoch == 0 and trainer.history == [] and trainer.best_val == math.inf  # a new run
    result = train(synthetic_root, tmp_path / "run", TrainConfig(max_epochs=1, init=init), progress=False)
    saved = load_checkpoint(result.out_dir / LAST).state
    assert saved["init_from"] == {"path": str(trained_run / LAST), "sha256": sha256_file(trained_run / LAST),
                                  "epoch": source.epoch}
    assert saved["train_config"]["init"] == str(trained_run / LAST)
    # another network: refused before the data set is read
    with pytest.raises(ValueError, match="a warm start needs the same preset, inputs and views"):
        train(tmp_path / "no-data", tmp_path / "dep", TrainConfig(inputs="dep", init=init), progress=False)
    out = ["--data", str(synthetic_root), "--out", str(tmp_path / "cli")]
    assert cli.main(["train", *out, "--init", str(tmp_path / "missing.pt")]) == 2
    assert "--init checkpoint not found" in capsys.readouterr().err
    assert cli.main(["train", *out, "--init", str(trained_run / LAST), "--resume"]) == 2
    assert "give only one of them" in capsys.readouterr().err
