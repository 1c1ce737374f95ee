"""PolarNet training, scoring and labelling: losses and IoU by hand, resume, ``ipclab segment``."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from ipclab import cli
from ipclab.perception.scans import read_lidseg, read_pcd
from ipclab.polarnet.checkpoint import export_weights, load_polarnet, read_polarnet_state
from ipclab.polarnet.evaluate import (
    accuracy_by_range,
    class_iou,
    confusion_matrix,
    evaluate_segmenter,
    mean_iou,
)
from ipclab.polarnet.losses import lovasz_softmax, segmentation_loss
from ipclab.polarnet.segment import Segmenter, segment_dataset
from ipclab.polarnet.train import SegmenterTrainConfig, train_segmenter
from ipclab.runs import LAST, LOG, sync_run

FAST = dict(max_epochs=2, every=10, val_every=10, warmup_steps=1)  # 2 + 2 scans an epoch, 2 validation scans


# ------------------------------------------------------------------------------------- losses and IoU
def test_lovasz_of_hard_predictions_is_one_minus_iou():
    # classes 0, 1, 2; truth 0 0 1 1 2, hard prediction 0 1 1 1 0
    # IoU_0 = 1 / (1 + 1 FP + 1 FN) = 1/3, IoU_1 = 2 / (2 + 1 FP) = 2/3, IoU_2 = 0 / 1 = 0
    targets = torch.tensor([0, 0, 1, 1, 2])
    hard = F.one_hot(torch.tensor([0, 1, 1, 1, 0]), 3).float()
    expected = np.mean([1 - 1 / 3, 1 - 2 / 3, 1 - 0])
    assert float(lovasz_softmax(hard, targets)) == pytest.approx(expected)
    assert float(lovasz_softmax(F.one_hot(targets, 3).float(), targets)) == 0.0
    # the last voxel ignored: class 2 is absent and class 0 loses its false positive, IoU_0 = 1 / (1 + 1 FN)
    ignored = torch.tensor([0, 0, 1, 1, -1])
    assert float(lovasz_softmax(hard, ignored)) == pytest.approx(np.mean([1 - 1 / 2, 1 - 2 / 3]))


def test_segmentation_loss_is_cross_entropy_plus_lovasz():
    logits = torch.randn(6, 4, generator=torch.Generator().manual_seed(0))
    targets = torch.tensor([0, 1, 2, 3, -1, 1])
    ce = F.cross_entropy(logits[targets >= 0], targets[targets >= 0])
    assert float(segmentation_loss(logits, targets, lovasz=False)) == pytest.approx(float(ce))
    both = float(ce + lovasz_softmax(F.softmax(logits, 1), targets))
    assert float(segmentation_loss(logits, targets)) == pytest.approx(both)
    assert float(segmentation_loss(logits, torch.full((6,), -1))) == 0.0


def test_iou_by_hand_ignores_unlabeled():
    truth = np.array([1, 1, 2, 2, 0, 0])
    predicted = np.array([1, 2, 2, 2, 9, 1])
    confusion = confusion_matrix(truth, predicted)
    assert confusion[1, 1] == 1 and confusion[1, 2] == 1 and confusion[2, 2] == 2 and confusion[0, 9] == 1
    iou = class_iou(confusion)
    # car: 1 / (1 + 0 FP + 1 FN) = 0.5 (the unlabeled point predicted car does not count);
    # bicycle: 2 / (2 + 1 FP) = 2/3; road (9) predicted only on an unlabeled point: no IoU
    assert iou[1] == pytest.approx(0.5) and iou[2] == pytest.approx(2 / 3)
    assert np.isnan(iou[0]) and np.isnan(iou[9]) and np.isnan(iou[5])
    assert mean_iou(iou) == pytest.approx((0.5 + 2 / 3) / 2)
    with pytest.raises(ValueError, match="same shape"):
        confusion_matrix(truth, predicted[:-1])


def test_accuracy_by_range():
    points = np.array([[1.0, 0, 0], [3.0, 4.0, 0], [0, 12.0, 0], [0, -60.0, 0]])  # rho 1, 5, 12, 60 m
    correct, total = accuracy_by_range(points, np.array([9, 9, 11, 0]), np.array([9, 11, 11, 9]),
                                       edges=(0.0, 5.0, 20.0, np.inf))
    assert total.tolist() == [1, 2, 0] and correct.tolist() == [1, 1, 0]  # 5 m opens the second bin


# -------------------------------------------------------------------------------------------- training
@pytest.fixture(scope="module")
def lite_run(synthetic_root, tmp_path_factory):
    out = tmp_path_factory.mktemp("polarnet") / "run"
    history, _ = train_segmenter(synthetic_root, out, SegmenterTrainConfig(**FAST), progress=False)
    return out, history


def test_training_writes_checkpoints_and_a_log(lite_run):
    out, history = lite_run
    assert [row["epoch"] for row in history] == [1, 2]
    assert all(np.isfinite(row["train_loss"]) and 0 <= row["val_miou"] <= 1 for row in history)
    state = read_polarnet_state(out / LAST)
    assert state["epoch"] == 2 and "optimizer" in state
    assert (out / LOG).read_text().splitlines()[0].startswith("epoch,train_loss,val_loss,val_miou")
    loaded = load_polarnet(out / "best.pt")
    assert loaded.source == "ipclab" and loaded.config.grid.size == (160, 192, 16)


def test_resumed_run_equals_an_uninterrupted_one(lite_run, synthetic_root, tmp_path, monkeypatch):
    out, _ = lite_run
    from ipclab.polarnet.train import SegmenterTrainer

    train_epoch = SegmenterTrainer.train_epoch

    def killed_in_epoch_two(self):
        if self.epoch == 2:
            raise KeyboardInterrupt
        return train_epoch(self)

    monkeypatch.setattr(SegmenterTrainer, "train_epoch", killed_in_epoch_two)
    with pytest.raises(KeyboardInterrupt):
        train_segmenter(synthetic_root, tmp_path / "run", SegmenterTrainConfig(**FAST), progress=False)
    assert read_polarnet_state(tmp_path / "run" / LAST)["epoch"] == 1
    monkeypatch.setattr(SegmenterTrainer, "train_epoch", train_epoch)
    history, _ = train_segmenter(synthetic_root, tmp_path / "run", None, resume=True, progress=False)
    a = read_polarnet_state(out / LAST)["model_state"]
    b = read_polarnet_state(tmp_path / "run" / LAST)["model_state"]
    assert all(torch.equal(a[k], b[k]) for k in a)  # bit for bit
    assert [r["train_loss"] for r in history] == [r["train_loss"] for r in lite_run[1]]


def test_resume_refuses_other_options_and_sync_fixes_a_stale_log(lite_run, tmp_path, synthetic_root):
    out, _ = lite_run
    run = tmp_path / "run"
    shutil.copytree(out, run)
    (run / LOG).write_text("epoch\n")  # killed between last.pt and log.csv
    assert any("rewritten" in note for note in sync_run(run))
    assert len((run / LOG).read_text().splitlines()) == 3
    with pytest.raises(ValueError, match=r"different \['lr'\]"):
        train_segmenter(synthetic_root, run, SegmenterTrainConfig(**{**FAST, "lr": 1.0}), resume=True)
    with pytest.raises(ValueError, match="already holds a run"):
        train_segmenter(synthetic_root, run, SegmenterTrainConfig(**FAST))


def test_config_checks():
    with pytest.raises(ValueError, match="preset"):
        SegmenterTrainConfig(preset="huge")
    with pytest.raises(ValueError, match="every must be an integer >= 1"):
        SegmenterTrainConfig(every=0)


# ------------------------------------------------------------------------------------------- labelling
def test_segmenter_labels_a_scan_and_scores_a_split(lite_run, synthetic_root):
    out, _ = lite_run
    segmenter = Segmenter.from_checkpoint(out / "best.pt")
    points = read_pcd(next((synthetic_root / "test_routes").rglob("*.pcd")))
    classes = segmenter(points)
    assert classes.shape == (len(points),) and classes.dtype == np.int64
    assert classes.min() >= 1 and classes.max() <= 19  # never unlabeled
    assert np.array_equal(classes, segmenter(points))
    score = evaluate_segmenter(segmenter, synthetic_root, every=10, progress=False)
    assert score.frames == 6 and score.confusion.sum() > 0 and 0 <= score.miou <= 1
    with pytest.raises(ValueError, match="finite"):
        segmenter(np.array([[1.0, np.inf, 0, 0]]))


def test_segment_writes_lidseg_and_refuses_to_overwrite(lite_run, synthetic_copy, tmp_path):
    out, _ = lite_run
    weights = export_weights(out / "best.pt", tmp_path / "polarnet.pt")
    assert "optimizer" not in read_polarnet_state(weights)
    assert weights.stat().st_size < (out / "best.pt").stat().st_size
    recording = synthetic_copy / "test_routes" / "noon0" / "route_04"
    shutil.rmtree(recording / "velodyne" / "lidseg")
    result = segment_dataset(recording, Segmenter.from_checkpoint(weights), progress=False)
    frames = sorted((recording / "velodyne" / "lidar").glob("*.pcd"))
    assert result.frames == len(frames) and result.manifest.is_file()
    labels = read_lidseg(recording / "velodyne" / "lidseg" / f"{frames[0].stem}.npy")
    assert len(labels) == len(read_pcd(frames[0])) and labels.min() >= 1
    with pytest.raises(ValueError, match="already have labels"):
        segment_dataset(recording, Segmenter.from_checkpoint(weights), progress=False)


def test_cli_segment_and_its_one_line_errors(lite_run, synthetic_copy, tmp_path, capsys):
    out, _ = lite_run
    root = synthetic_copy
    assert cli.main(["segment", str(root), "--checkpoint", str(out / "best.pt"), "--quiet"]) == 2
    assert "already have labels" in capsys.readouterr().err
    recording = root / "val_routes" / "noon" / "route_03"
    args = ["segment", str(recording), "--checkpoint", str(out / "best.pt"), "--overwrite", "--quiet"]
    assert cli.main(args) == 0
    assert "segmented 20 scans" in capsys.readouterr().out
    assert cli.main(["segment", str(root), "--checkpoint", str(tmp_path / "no.pt")]) == 2
    assert "checkpoint not found" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert cli.main(["segment", str(tmp_path / "empty"), "--checkpoint", str(out / "best.pt")]) == 2
    err = capsys.readouterr().err
    assert "no scans found" in err and len(err.strip().splitlines()) == 1
    foreign = tmp_path / "foreign.pt"
    torch.save({"format": "ipclab.deepipcv2"}, foreign)
    assert cli.main(["segment", str(root), "--checkpoint", str(foreign), "--overwrite"]) == 2
    assert "not a PolarNet checkpoint" in capsys.readouterr().err


def test_cli_train_segmenter_checks_before_work(tmp_path, synthetic_root, capsys):
    assert cli.main(["train-segmenter", "--data", str(tmp_path / "none"), "--out", str(tmp_path / "o")]) == 2
    assert "dataset folder not found" in capsys.readouterr().err
    assert cli.main(["train-segmenter", "--data", str(synthetic_root), "--out", str(tmp_path / "o"),
                     "--every", "0"]) == 2
    assert "every must be an integer >= 1" in capsys.readouterr().err
    assert cli.main(["train-segmenter", "--data", str(synthetic_root), "--out", str(tmp_path / "o"),
                     "--resume"]) == 2
    assert "nothing to resume" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
