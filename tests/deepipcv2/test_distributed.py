"""Training on several processes (ipclab.deepipcv2.distributed): torchrun with two gloo processes on the CPU
against one process with the same global batch, the sharding of batches by hand, the environment and the bf16
option."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from torch.utils.data import DataLoader

from ipclab import cli
from ipclab.deepipcv2.distributed import (
    DistContext,
    context_from_env,
    epoch_order,
    per_process_batch,
    shard_indices,
)
from ipclab.deepipcv2.training import TrainConfig, Trainer, load_checkpoint, train
from ipclab.runs import LAST, cpu_flags, read_log

WORKER = Path(__file__).with_name("ddp_worker.py")
BATCH = 10  # the paper's batch: 5 samples a process


# bf16 autocast training is allowed on CPUs with AMX units only (ipclab.runs.check_bf16_training)
NO_AMX = "amx_bf16" not in cpu_flags()
# Measured: one epoch's training L_MTL differs by 0.15 % from one process's and the validation L_MTL by
# 1e-5 relative (BatchNorm normalises each process's 5 samples instead of all 10); the MGN weights by 1e-6.
LOSS_RTOL, WEIGHT_ATOL = 1e-2, 1e-4


def test_context_comes_from_torchruns_environment():
    assert context_from_env({}) == DistContext(0, 1, 0) and not DistContext().enabled
    ctx = context_from_env({"RANK": "3", "WORLD_SIZE": "4", "LOCAL_RANK": "1"})
    assert (ctx.rank, ctx.world_size, ctx.local_rank, ctx.enabled, ctx.is_main) == (3, 4, 1, True, False)
    with pytest.raises(ValueError, match="RANK must be an integer"):
        context_from_env({"RANK": "x", "WORLD_SIZE": "2"})
    with pytest.raises(ValueError, match="RANK, LOCAL_RANK < WORLD_SIZE"):
        context_from_env({"RANK": "2", "WORLD_SIZE": "2", "LOCAL_RANK": "0"})


def test_each_process_takes_its_share_of_every_global_batch():
    two = [DistContext(r, 2, r) for r in (0, 1)]
    assert per_process_batch(10, two[0]) == 5
    with pytest.raises(ValueError, match="multiple of the 3 processes"):
        per_process_batch(10, DistContext(0, 3, 0))
    order = [7, 3, 12, 0, 9, 15, 1, 4, 8, 11, 2, 14, 6, 13, 10, 5]  # 16 samples, global batch 10
    shares = [shard_indices(order, 10, ctx) for ctx in two]
    assert shares[0] == [7, 12, 9, 1, 8, 2, 6, 10] and shares[1] == [3, 0, 15, 4, 11, 14, 13, 5]
    # batches of 5 and 3 a process: together exactly the one-process batches order[0:10] and order[10:16]
    assert sorted(shares[0][:5] + shares[1][:5]) == sorted(order[:10])
    assert sorted(shares[0][5:] + shares[1][5:]) == sorted(order[10:])
    # 7 samples on 2 processes: 4 each, the first sample repeated to even the shares (as torch does)
    assert [shard_indices([4, 2, 6, 0, 1, 5, 3], 2, ctx) for ctx in two] == [[4, 6, 1, 3], [2, 0, 5, 4]]


def test_epoch_order_is_the_one_process_shuffle():
    for n, seed in ((16, 0), (37, 100_003 * 5 + 2)):
        loader = DataLoader(list(range(n)), batch_size=4, shuffle=True,
                            generator=torch.Generator().manual_seed(seed))
        assert epoch_order(n, seed) == [int(i) for batch in loader for i in batch]


def torchrun(data: Path, out: Path, epochs: int, *extra: str) -> None:
    """tests/deepipcv2/ddp_worker.py on two gloo processes."""
    out.mkdir(exist_ok=True)
    cmd = [sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node", "2",
           str(WORKER), str(data), str(out), str(epochs), str(BATCH), *extra]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600,
                          env={**os.environ, "OMP_NUM_THREADS": "1"})
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-4000:]


@pytest.fixture(scope="module")
def ddp_data(synthetic_root, tmp_path_factory) -> Path:
    data = tmp_path_factory.mktemp("ddp") / "data"
    shutil.copytree(synthetic_root, data, ignore=shutil.ignore_patterns(".ipclab_cache"))
    return data


@pytest.fixture(scope="module")
def two_process_run(ddp_data) -> Path:
    torchrun(ddp_data, ddp_data.parent / "run", 1)
    return ddp_data.parent / "run"


def test_torchrun_two_processes_end_identical_and_match_one_process(two_process_run, synthetic_root,
                                                                    tmp_path):
    ranks = [torch.load(two_process_run / f"rank{r}.pt", weights_only=True) for r in (0, 1)]
    assert [r["world_size"] for r in ranks] == [2, 2]
    for key, value in ranks[0]["model"].items():  # weights and BatchNorm statistics, bit for bit
        assert torch.equal(value, ranks[1]["model"][key]), key
    assert torch.equal(ranks[0]["loss_weights"], ranks[1]["loss_weights"])
    # rank 0 wrote the run's files, with its own weights, and the log has the one epoch
    saved = load_checkpoint(two_process_run / LAST)
    assert saved.state["world_size"] == 2 and saved.epoch == 1
    assert all(torch.equal(v, ranks[0]["model"][k]) for k, v in saved.model.state_dict().items())
    assert read_log(two_process_run / "log.csv")["epoch"].tolist() == [1.0]
    # one process, the same global batch, the same seed: the same batches, so nearly the same losses
    one = train(synthetic_root, tmp_path / "one", TrainConfig(max_epochs=1, batch_size=BATCH, seed=0),
                progress=False)
    ddp = ranks[0]["history"][0]
    for key in ("train_total", "val_total", "train_wp", "val_wp", "val_st", "val_th"):
        assert ddp[key] == pytest.approx(one.history[0][key], rel=LOSS_RTOL), key
    single = load_checkpoint(tmp_path / "one" / LAST).state["loss_weights"]
    assert ranks[0]["loss_weights"].tolist() == pytest.approx(single, abs=WEIGHT_ATOL)
    assert ranks[0]["loss_weights"].tolist() != [1.0, 1.0, 1.0]  # MGN did move them


def test_global_batch_must_split_evenly_before_any_work(synthetic_root, tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("WORLD_SIZE", "2")
    monkeypatch.setenv("RANK", "0")
    monkeypatch.setenv("LOCAL_RANK", "0")
    rc = cli.main(["train", "--data", str(synthetic_root), "--out", str(tmp_path / "run"),
                   "--batch-size", "3", "--quiet"])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "multiple of the 2 processes" in err
    assert not (tmp_path / "run").exists()


@pytest.mark.skipif(NO_AMX, reason="bf16 training is refused on a CPU without AMX (the next test)")
def test_bf16_autocast_trains_close_to_float32(synthetic_root, tmp_path):
    runs = [train(synthetic_root, tmp_path / p, TrainConfig(max_epochs=1, seed=0, precision=p),
                  progress=False) for p in ("fp32", "bf16")]
    fp32, bf16 = (r.history[0] for r in runs)
    assert load_checkpoint(tmp_path / "bf16" / LAST).state["train_config"]["precision"] == "bf16"
    # bfloat16 keeps 8 significant bits (relative step 2**-8 = 0.4 %): the losses agree to about that; a NaN
    # epoch (as on an avx512_bf16 CPU without AMX) fails here
    assert bf16["train_total"] == pytest.approx(fp32["train_total"], rel=1e-2)
    assert bf16["val_total"] == pytest.approx(fp32["val_total"], rel=1e-2)
    assert bf16["train_total"] != fp32["train_total"]


@pytest.mark.skipif(not NO_AMX, reason="this CPU has AMX: bf16 trains (the test above)")
def test_bf16_is_refused_in_one_line_before_any_work_on_a_cpu_without_amx(synthetic_root, tmp_path, capsys):
    rc = cli.main(["train", "--data", str(synthetic_root), "--out", str(tmp_path / "run"),
                   "--precision", "bf16", "--epochs", "1", "--quiet"])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "bf16 training on this CPU is refused" in err
    assert not (tmp_path / "run").exists() and not (synthetic_root / ".ipclab_cache" / "none").exists()


def test_a_nan_epoch_stops_training_before_it_is_committed(synthetic_root, tmp_path, monkeypatch):
    run = tmp_path / "run"
    train(synthetic_root, run, TrainConfig(max_epochs=1, seed=0), progress=False)
    monkeypatch.setattr(Trainer, "validate", lambda self: np.array([0.1, float("nan"), 0.2]))
    with pytest.raises(ValueError, match="epoch 2: the validation losses are not finite .*st nan"):
        train(synthetic_root, run, TrainConfig(max_epochs=2, seed=0), resume=True, progress=False)
    assert load_checkpoint(run / LAST).epoch == 1
    with pytest.raises(ValueError, match="precision must be one of"):
        TrainConfig(precision="fp16")


def test_torchrun_resume_equals_an_uninterrupted_run(ddp_data, two_process_run, tmp_path):
    resumed = tmp_path / "resumed"
    shutil.copytree(two_process_run, resumed)
    torchrun(ddp_data, resumed, 2, "resume")  # epoch 2 on top of the 1-epoch run
    torchrun(ddp_data, tmp_path / "straight", 2)
    a, b = (load_checkpoint(p / LAST) for p in (resumed, tmp_path / "straight"))
    assert a.epoch == b.epoch == 2
    assert all(torch.equal(v, b.model.state_dict()[k]) for k, v in a.model.state_dict().items())
    assert a.state["loss_weights"] == b.state["loss_weights"]
    for row_a, row_b in zip(a.state["history"], b.state["history"]):
        assert {k: v for k, v in row_a.items() if k != "epoch_time_s"} == \
            {k: v for k, v in row_b.items() if k != "epoch_time_s"}
