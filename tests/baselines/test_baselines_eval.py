"""The offline test of the camera-LiDAR baselines (ipclab.baselines.evaluate, ``ipclab evaluate`` on a
baseline checkpoint, Table 3's TransFuser rows in ``ipclab reproduce``): one frame worked by hand, the PID
reset at each recording, the aggregation of ipclab.deepipcv2.metrics, and the command line.

The data set is the ``tiny`` preset with the camera and 20 frames a recording (as
tests/baselines/test_baselines_train.py records it): 4 baseline samples in each of the 3 test recordings
(noon0, evening0, night0). The lite TransFuser trains 4 epochs at learning rate 1e-3 (about 2 s): after 1
epoch at the authors' 1e-4 its waypoints point far left and the steering PID sits at its +1 clip on every
frame, which would leave the PID checks nothing to see.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import json
import math
import shutil

import numpy as np
import pytest
import torch
import yaml

from ipclab import cli
from ipclab._hash import sha256_file
from ipclab.baselines.controller import BaselineController
from ipclab.baselines.dataset import RGB_FOLDER, BaselineDataset
from ipclab.baselines.evaluate import (
    BaselineEvaluation,
    baseline_frame_errors,
    evaluate_baseline,
    evaluate_baseline_checkpoint,
)
from ipclab.baselines.train import (
    BaselineTrainConfig,
    is_baseline_checkpoint,
    load_baseline_checkpoint,
    train_baseline,
)
from ipclab.deepipcv2.metrics import METRICS, EvaluationResult, summarize
from ipclab.runs import BEST
from ipclab.study.tables import comparison_rows, table_markdown

FRAMES = 20  # per recording: 4 baseline samples after the 16 frames (4 s) of future
PER_RECORDING = 4


@pytest.fixture(scope="module")
def camera_root(tmp_path_factory):
    from ipclab.sim.presets import SIM_PRESETS
    from ipclab.sim.record import simulate

    preset = dataclasses.replace(SIM_PRESETS["tiny"], max_frames=FRAMES, camera=True)
    return simulate(preset, tmp_path_factory.mktemp("camera") / "data", seed=0, progress=False).root


@pytest.fixture(scope="module")
def checkpoints(camera_root, tmp_path_factory):
    """A checkpoints folder as ``ipclab reproduce`` reads it: ``transfuser/`` and ``seg_both/``."""
    from ipclab.deepipcv2.training import TrainConfig, train

    folder = tmp_path_factory.mktemp("checkpoints")
    train_baseline(camera_root, folder / "transfuser",
                   BaselineTrainConfig(model="transfuser", max_epochs=4, lr=1e-3, seed=0), progress=False)
    train(camera_root, folder / "seg_both", TrainConfig(max_epochs=1, seed=0), progress=False,
          cache_dir=folder / "cache")
    return folder


@pytest.fixture(scope="module")
def test_set(camera_root):
    return BaselineDataset(camera_root, "test", progress=False)


@pytest.fixture(scope="module")
def result(checkpoints, camera_root):
    return evaluate_baseline_checkpoint(checkpoints / "transfuser" / BEST, camera_root, progress=False)


def _meta(recording, frame):
    with open(recording.meta_path(frame)) as f:
        return yaml.safe_load(f)


def _cli(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main(list(argv))
    return rc, out.getvalue(), err.getvalue()


def test_one_frame_by_hand(checkpoints, test_set, result):
    """The third frame of the second recording: the network at batch 1 by hand, then both window PIDs by
    their formulas (gains 0.5/0.25/0.15 and 1.5/0.25/0.5, window 15 starting as zeros), against the recorded
    controls of the frame's meta file."""
    assert len(test_set) == 3 * PER_RECORDING and result.errors.shape == (12, 4)
    model = load_baseline_checkpoint(checkpoints / "transfuser" / BEST).model
    first, k = PER_RECORDING, 2  # recording 2 starts at sample 4; frame 2 of it has two errors before it
    steer_e, throttle_e = [], []
    with torch.inference_mode():
        for i in range(first, first + k + 1):
            item = {name: v.unsqueeze(0) for name, v in test_set[i].items()}
            wp = model(item["image"], item["lidar"], item["velocity"], item["rp1"], item["rp2"])[0].double()
            wp = wp.numpy()
            aim = (wp[0] + wp[1]) / 2
            angle = min(max(math.degrees(math.atan2(aim[1], aim[0])), 0.0), 180.0)
            steer_e.append((angle - 90.0) * 0.075)
            speed = np.abs(test_set.wheels[i]).mean() * 0.15  # [m/s] wheel radius 0.15 m
            throttle_e.append(1.75 * np.linalg.norm(wp[1] - wp[0]) - speed)
    i = first + k
    np.testing.assert_allclose(result.waypoints[i], wp, rtol=0, atol=1e-6)  # the same network, batch 1

    def window_pid(errors, kp, ki, kd):  # the window holds the recording's errors so far, zeros before
        return kp * errors[-1] + ki * sum(errors) / 15 + kd * (errors[-1] - errors[-2])

    steering = min(max(window_pid(steer_e, 0.5, 0.25, 0.15), -1.0), 1.0)
    throttle = min(max(window_pid(throttle_e, 1.5, 0.25, 0.5), 0.0), 1.0)
    if throttle < 0.1:
        steering = throttle = 0.0
    assert result.steering[i] == pytest.approx(steering, abs=1e-6)
    assert result.throttle[i] == pytest.approx(throttle, abs=1e-6)
    assert -1 < result.steering[i] < 1  # not at a clip: the PID terms are all seen
    sample = test_set.samples[i]
    meta = _meta(sample.recording, sample.frame)
    mae_wp = np.abs(wp - test_set.waypoints[i]).sum() / 8  # 4 waypoints x 2 coordinates
    mae_st, mae_th = abs(steering - meta["whill_steering"]), abs(throttle - meta["whill_throttle"])
    np.testing.assert_allclose(result.errors[i], [mae_wp + mae_st + mae_th, mae_wp, mae_st, mae_th],
                               rtol=0, atol=2e-6)


def test_pid_state_is_reset_at_each_recording(result, test_set):
    """Fresh controllers per recording give the scored controls exactly; one controller carried over the
    recordings does not (its error windows remember the previous route)."""
    wheels = np.abs(test_set.wheels)
    fresh = np.concatenate([BaselineController().run(result.waypoints[s:s + PER_RECORDING],
                                                     wheels[s:s + PER_RECORDING])
                            for s in range(0, len(test_set), PER_RECORDING)])
    np.testing.assert_array_equal(fresh, np.stack([result.steering, result.throttle], axis=1))
    carried = BaselineController().run(result.waypoints, wheels)
    np.testing.assert_array_equal(carried[:PER_RECORDING], fresh[:PER_RECORDING])
    assert not np.array_equal(carried[PER_RECORDING], fresh[PER_RECORDING])


def test_aggregation_is_ipclab_metrics_summarize(result, test_set):
    again = baseline_frame_errors(result.waypoints, test_set.waypoints, result.steering, test_set.steering,
                                  result.throttle, test_set.throttle)
    np.testing.assert_array_equal(result.errors, again)
    np.testing.assert_allclose(result.errors[:, 0], result.errors[:, 1:].sum(axis=1), rtol=1e-15)
    runs, conditions = summarize(result.errors, [s.recording.condition for s in test_set.samples])
    assert result.runs == runs and result.conditions == conditions
    assert [c.name for c in conditions] == ["noon", "evening", "night"]
    by_name = {r.name: r for r in result.recordings}
    for start in range(0, 12, PER_RECORDING):  # each recording: the mean of its 4 frames
        rec = test_set.samples[start].recording
        score = by_name[f"{rec.condition}/{rec.route}"]
        assert score.frames == PER_RECORDING
        expected = result.errors[start:start + PER_RECORDING].mean(axis=0)
        assert [score.mean[m] for m in METRICS] == pytest.approx(expected.tolist(), rel=1e-12)
    assert isinstance(result, EvaluationResult) and result.waypoints.shape == (12, 4, 2)
    assert "| Noon | TransFuser (ipclab, lite, epoch " in result.to_markdown()
    assert "| Noon | TransFuser (paper Table 3) | Transformer | 0.192 ± 0.006 |" in result.to_markdown()


def test_dump_and_load_keep_the_baseline_tables(result, tmp_path):
    result.dump(tmp_path / "cached")
    back = BaselineEvaluation.load(tmp_path / "cached")
    assert isinstance(back, BaselineEvaluation) and back.to_csv() == result.to_csv()
    np.testing.assert_array_equal(back.waypoints, result.waypoints)


def test_evaluate_baseline_refuses_other_models(test_set):
    with pytest.raises(TypeError, match="TransFuser or LateFusion, got Linear"):
        evaluate_baseline(torch.nn.Linear(2, 2), test_set, progress=False)
    with pytest.raises(ValueError, match=r"shape \(N, 4, 2\), got \(1, 3, 2\)"):
        baseline_frame_errors(np.zeros((1, 3, 2)), np.zeros((1, 3, 2)), [0], [0], [0], [0])


def test_cli_evaluates_a_baseline_checkpoint(checkpoints, camera_root, result):
    best = checkpoints / "transfuser" / BEST
    assert is_baseline_checkpoint(best) and not is_baseline_checkpoint(checkpoints / "seg_both" / BEST)
    rc, out, err = _cli("evaluate", "--checkpoint", str(best), "--data", str(camera_root), "--quiet")
    assert rc == 0, err
    csv_path, md_path = best.parent / "best_eval.csv", best.parent / "best_eval.md"
    assert csv_path.read_text() == result.to_csv() and md_path.read_text() == result.to_markdown()
    night = result.conditions[2].mean["tm"]
    assert f"| Night | {result.model_name} | Transformer | {night:.3f} ± 0.000 |" in out


def test_cli_missing_rgb_is_one_line_exit_2(checkpoints, camera_root, tmp_path):
    data = tmp_path / "no_camera"
    shutil.copytree(camera_root / "test_routes", data / "test_routes")
    rgb = data / "test_routes" / "night0" / "route00" / RGB_FOLDER
    shutil.rmtree(rgb)
    rc, _, err = _cli("evaluate", "--checkpoint", str(checkpoints / "transfuser" / BEST), "--data", str(data),
                      "--quiet")
    assert rc == 2 and len(err.strip().splitlines()) == 1
    assert str(rgb) in err and "ipclab simulate --camera" in err


def test_reproduce_fills_the_transfuser_row(checkpoints, camera_root, result, tmp_path):
    from ipclab.study.offline import reproduce

    def table3(ck, data):
        repro = reproduce(ck, data, tmp_path / "report", variants=["seg_both"], frames=0, progress=False,
                          cache_dir=checkpoints / "cache")
        return repro, comparison_rows(repro, "table3")

    repro, rows = table3(checkpoints, camera_root)
    ours = {r["condition"]: r for r in rows
            if r["source"] == "ipclab" and r["variant"] == "TransFuser Transformer"}
    assert [ours[c.name]["tm"] for c in result.conditions] == [c.mean["tm"] for c in result.conditions]
    assert ours["noon"]["frames"] == PER_RECORDING and not any(r["source"] == "note" for r in rows)
    text = table_markdown(rows)
    tm = result.conditions[0].mean["tm"]
    assert f"| noon | TransFuser Transformer | {tm:.3f} ± 0.000 | 0.192 ± 0.006 |" in text
    assert "| noon | TransFuser Late Fusion | – | 0.211 ± 0.007 |" in text  # no latefusion/ folder
    assert "| noon | seg_both | " in text
    assert "TransFuser Transformer" in (tmp_path / "report" / "table3.md").read_text()
    assert len(list((tmp_path / "report" / ".cache").glob("transfuser-*.json"))) == 1  # cached as variants
    versions = json.loads((tmp_path / "report" / "versions.json").read_text())
    listed = versions["baseline_checkpoints"]["transfuser"]
    assert listed["sha256"] == sha256_file(checkpoints / "transfuser" / BEST)
    assert versions["seeds"]["training"]["transfuser"] == listed["seed"] and listed["epoch"] >= 1

    alone = tmp_path / "alone"  # seg_both only: the TransFuser rows stay the paper's alone
    shutil.copytree(checkpoints / "seg_both", alone / "seg_both")
    _, rows = table3(alone, camera_root)
    assert "| noon | TransFuser Transformer | – | 0.192 ± 0.006 |" in table_markdown(rows)

    data = tmp_path / "no_camera"  # a recording without camera: one line, the DeepIPCv2 rows still scored
    shutil.copytree(camera_root / "test_routes", data / "test_routes")
    shutil.rmtree(data / "test_routes" / "noon0" / "route00" / RGB_FOLDER)
    repro, rows = table3(checkpoints, data)
    text = table_markdown(rows)
    notes = [line for line in text.splitlines() if "TransFuser rows not scored" in line]
    assert len(notes) == 1 and "1 of 3 recordings" in notes[0] and "ipclab simulate --camera" in notes[0]
    assert "| noon | TransFuser Transformer | – | 0.192 ± 0.006 |" in text and "| noon | seg_both | " in text
    assert repro.baselines == {} and repro.results["seg_both"].conditions[0].frames > 0
