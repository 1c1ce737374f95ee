"""Training the camera-LiDAR baselines (ipclab.baselines.dataset, ipclab.baselines.train, ``ipclab train
--model``): sample fields checked against the recorded files by hand, a resumed run equal to a straight one,
and the command line's one-line errors.

The data set is the ``tiny`` preset with the camera, recorded once for the module with 20 frames a recording
instead of 16: the baselines need 16 frames (4 s) of future, so ``tiny``'s 16 would leave no sample; 20 give
4 samples a recording, 12 in each of train and val.
"""

from __future__ import annotations

import dataclasses
import math
import shutil

import numpy as np
import pytest
import torch
import yaml
from PIL import Image

from ipclab import cli
from ipclab.baselines.dataset import BASELINE_OFFSETS, BaselineDataset, resize_nearest
from ipclab.baselines.train import (
    BaselineTrainConfig,
    load_baseline_checkpoint,
    read_baseline_state,
    train_baseline,
    weights_only_copy,
)
from ipclab.dataset.driving import index_recording
from ipclab.deepipcv2.training import load_checkpoint
from ipclab.perception.scans import read_pcd, write_pcd
from ipclab.runs import BEST, LAST, LOG, read_log

FRAMES = 20  # per recording: 4 samples after the 16 frames of future
SAMPLES_PER_RECORDING = FRAMES - max(BASELINE_OFFSETS)


@pytest.fixture(scope="module")
def camera_root(tmp_path_factory):
    from ipclab.sim.presets import SIM_PRESETS
    from ipclab.sim.record import simulate

    preset = dataclasses.replace(SIM_PRESETS["tiny"], max_frames=FRAMES, camera=True)
    return simulate(preset, tmp_path_factory.mktemp("camera") / "data", seed=0, progress=False).root


@pytest.fixture(scope="module")
def train_set(camera_root):
    return BaselineDataset(camera_root, "train", progress=False)


@pytest.fixture(scope="module")
def straight_run(camera_root, tmp_path_factory):
    out = tmp_path_factory.mktemp("runs") / "straight"
    result = train_baseline(camera_root, out, BaselineTrainConfig(model="transfuser", max_epochs=2, seed=3),
                            progress=False)
    return out, result


def _meta(recording, frame):
    with open(recording.meta_path(frame)) as f:
        return yaml.safe_load(f)


def test_sample_fields_and_shapes(train_set):
    assert len(train_set) == 3 * SAMPLES_PER_RECORDING and train_set.skipped == 3 * max(BASELINE_OFFSETS)
    item = train_set[1]
    shapes = {k: tuple(v.shape) for k, v in item.items()}
    assert shapes == {"image": (3, 128, 256), "lidar": (2, 128, 256), "velocity": (2,), "rp1": (2,),
                      "rp2": (2,), "waypoints": (4, 2), "steering": (), "throttle": (), "index": ()}
    assert all(v.dtype == torch.float32 for k, v in item.items() if k != "index")
    sample = train_set.samples[1]
    with Image.open(sample.recording.rgb_path(sample.frame)) as im:  # PIL reads RGB; the authors' OpenCV BGR
        rgb = np.asarray(im.convert("RGB"))
    np.testing.assert_array_equal(item["image"].numpy(), rgb[..., ::-1].transpose(2, 0, 1).astype(np.float32))
    # the histogram by hand: KITTI (x forward, y left) -> ego (x right, y forward); numpy's histogram2d over
    # 256 columns on [-16, 17) m and 128 rows on [1.25, 9.25) m (row 0 farthest), split at z = 0, cap 5
    kitti = read_pcd(sample.recording.pcd_path(sample.frame))
    x, y, z = -kitti[:, 1], kitti[:, 0], kitti[:, 2]
    hand = np.stack([np.histogram2d(y[m], x[m], bins=(np.linspace(1.25, 9.25, 129),
                                                      np.linspace(-16, 17, 257)))[0][::-1]
                     for m in (z <= 0, z > 0)])
    np.testing.assert_allclose(item["lidar"].numpy(), np.minimum(hand, 5) / 5, atol=1e-7)
    assert item["lidar"].sum() > 10  # the ground in front of the vehicle is in the grid
    # rp1, rp2 as DrivingDataset computes them (its 3-waypoint index of the same recording)
    index = index_recording(sample.recording)
    np.testing.assert_array_equal(train_set.rp1[:2], index.rp1[:2])
    np.testing.assert_array_equal(train_set.rp2[:2], index.rp2[:2])


def test_four_waypoints_by_hand_from_two_frames_meta(train_set):
    i = 2
    rec, frames = train_set.samples[i].recording, train_set.samples[i].recording.frames()
    now = _meta(rec, frames[train_set.samples[i].position])
    x0, y0 = now["whill_local_position_xyz"][:2]
    yaw = now["whill_local_orientation_rpy"][2]
    for k, ahead in enumerate(BASELINE_OFFSETS):
        later = _meta(rec, frames[train_set.samples[i].position + ahead])
        dx, dy = later["whill_local_position_xyz"][0] - x0, later["whill_local_position_xyz"][1] - y0
        forward = dx * math.cos(yaw) + dy * math.sin(yaw)  # rotate by -yaw: odometry -> vehicle axes
        right = dx * math.sin(yaw) - dy * math.cos(yaw)
        assert train_set.waypoints[i, k] == pytest.approx((right, forward), abs=1e-12)
    assert train_set[i]["waypoints"][3, 1] > train_set[i]["waypoints"][0, 1] > 0  # driving forward
    three = index_recording(rec).waypoints[train_set.samples[i].position]  # DrivingDataset's 1, 2, 3 s
    np.testing.assert_array_equal(train_set.waypoints[i, :3], three)


def test_velocity_is_the_absolute_wheel_speeds(train_set):
    sample = train_set.samples[0]
    wheels = _meta(sample.recording, sample.frame)["whill_LR_wheel_angular_velo"][:2]
    np.testing.assert_allclose(train_set[0]["velocity"].numpy(), np.abs(wheels), rtol=1e-6)
    saved = train_set.wheels[0].copy()
    try:
        train_set.wheels[0] = (-1.5, 2.25)  # reversing wheel: the authors feed |w|
        assert train_set[0]["velocity"].tolist() == [1.5, 2.25]
    finally:
        train_set.wheels[0] = saved


def test_resize_nearest_follows_opencv_rule():
    rows, cols = np.meshgrid(np.arange(720), np.arange(1280), indexing="ij")
    zed = np.stack([rows % 256, cols % 256, (rows + cols) % 256], axis=-1).astype(np.uint8)  # 1280 x 720
    small = resize_nearest(zed)
    assert small.shape == (128, 256, 3)
    assert small[0, 10, 1] == 50 and small[127, 255, 1] == 1275 % 256  # columns: 5 c (1280 / 256 = 5)
    assert small[7, 0, 0] == math.floor(7 * 5.625) and small[127, 0, 0] == 714 % 256  # rows: floor(5.625 r)


def test_two_epoch_transfuser_run_and_resume_equals_straight(camera_root, straight_run, tmp_path):
    out, result = straight_run
    assert all((out / name).is_file() for name in (LAST, BEST, LOG))
    log = read_log(out)
    assert list(log["epoch"]) == [1, 2] and result.epochs == 2
    assert result.best_val == pytest.approx(min(log["val_wp"]), rel=1e-7)  # the CSV keeps 8 digits
    assert result.best_epoch == 1 + int(np.argmin(log["val_wp"]))
    best = load_baseline_checkpoint(out / BEST)
    assert best.epoch == result.best_epoch and best.state["model"] == "transfuser"
    resumed = tmp_path / "resumed"
    config = BaselineTrainConfig(model="transfuser", max_epochs=1, seed=3)
    train_baseline(camera_root, resumed, config, progress=False)
    again = train_baseline(camera_root, resumed, dataclasses.replace(config, max_epochs=2), resume=True,
                           progress=False)
    assert [r["val_wp"] for r in again.history] == [r["val_wp"] for r in result.history]
    a, b = read_baseline_state(resumed / LAST)["model_state"], read_baseline_state(out / LAST)["model_state"]
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)  # bit for bit
    with pytest.raises(ValueError, match=r"different \['model'\]"):
        train_baseline(camera_root, resumed, dataclasses.replace(config, model="latefusion"), resume=True)


def test_weights_only_copy_is_the_same_network_and_refuses_a_resume(camera_root, straight_run, tmp_path):
    out, _ = straight_run
    bundled = weights_only_copy(out / BEST, tmp_path / "bundle" / BEST)
    full, slim = load_baseline_checkpoint(out / BEST), load_baseline_checkpoint(bundled)
    a, b = full.model.state_dict(), slim.model.state_dict()
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    assert (slim.epoch, slim.best_val, slim.history) == (full.epoch, full.best_val, full.history)
    assert slim.state["sensor"] == full.state["sensor"] and "optimizer_state" not in slim.state
    # Adam keeps two moments per weight: the copy drops roughly two thirds of the file
    assert bundled.stat().st_size < 0.45 * (out / BEST).stat().st_size
    shutil.copy(bundled, tmp_path / "bundle" / LAST)
    with pytest.raises(ValueError, match="weights-only copy"):
        train_baseline(camera_root, tmp_path / "bundle", resume=True, progress=False)


def test_checkpoint_loaders_tell_the_models_apart(straight_run, tmp_path):
    out, _ = straight_run
    with pytest.raises(ValueError, match="not an ipclab DeepIPCv2 checkpoint"):
        load_checkpoint(out / LAST)
    deepipcv2 = tmp_path / "deepipcv2.pt"
    torch.save({"format": "ipclab.deepipcv2", "version": 1}, deepipcv2)
    with pytest.raises(ValueError, match="it is a DeepIPCv2 checkpoint"):
        load_baseline_checkpoint(deepipcv2)


def test_cli_trains_late_fusion_one_epoch(camera_root, tmp_path, capsys):
    out = tmp_path / "late"
    rc = cli.main(["train", "--model", "latefusion", "--data", str(camera_root), "--out", str(out),
                   "--epochs", "1", "--preset", "lite", "--quiet"])
    assert rc == 0 and "trained latefusion 1 epochs" in capsys.readouterr().out
    loaded = load_baseline_checkpoint(out / LAST)
    assert loaded.state["model"] == "latefusion" and loaded.epoch == 1
    assert type(loaded.model).__name__ == "LateFusion" and math.isfinite(loaded.best_val)


def test_cli_trains_transfuser_without_its_speed_input(camera_root, tmp_path, capsys):
    out = tmp_path / "no-speed"
    rc = cli.main(["train", "--model", "transfuser", "--data", str(camera_root), "--out", str(out),
                   "--epochs", "1", "--preset", "lite", "--no-speed-input", "--quiet"])
    assert rc == 0 and "trained transfuser 1 epochs" in capsys.readouterr().out
    loaded = load_baseline_checkpoint(out / LAST)
    assert loaded.config.speed_input is False and loaded.train_config.speed_input is False
    assert all(t.vel_emb is None for t in loaded.model.transformers)


def test_a_truncated_camera_frame_stops_training_with_its_file_name(camera_root, tmp_path, capsys):
    data = tmp_path / "data"
    shutil.copytree(camera_root, data)
    frame = sorted((data / "train_routes").glob("*/*/stereolabs/rgb/*.png"))[2]
    frame.write_bytes(frame.read_bytes()[:frame.stat().st_size // 2])
    rc = cli.main(["train", "--model", "latefusion", "--data", str(data), "--out", str(tmp_path / "run"),
                   "--epochs", "1", "--preset", "lite", "--quiet"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1
    assert str(frame) in err[0] and "image file is truncated" in err[0]


def test_an_empty_scan_is_refused_by_its_file_name(camera_root, tmp_path):
    data = tmp_path / "data"
    shutil.copytree(camera_root, data)
    dataset = BaselineDataset(data, "train", progress=False)
    sample = dataset.samples[2]
    pcd = sample.recording.pcd_path(sample.frame)
    write_pcd(pcd, np.zeros((0, 4), dtype=np.float32))  # a valid PCD of 0 points
    with pytest.raises(ValueError, match=f"^{pcd}: the scan is empty: expected at least one point"):
        dataset.lidar(2)

def test_cli_errors_are_one_line_exit_2(camera_root, tmp_path, capsys):
    no_camera = tmp_path / "no_camera"
    shutil.copytree(camera_root / "val_routes", no_camera / "val_routes")
    shutil.copytree(camera_root / "train_routes", no_camera / "train_routes")
    rgb = next((no_camera / "train_routes").glob("*/*/stereolabs/rgb"))
    shutil.rmtree(rgb)
    rc = cli.main(["train", "--model", "transfuser", "--data", str(no_camera), "--out", str(tmp_path / "a"),
                   "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2 and len(err.strip().splitlines()) == 1
    assert str(rgb) in err and "ipclab simulate --camera" in err
    rc = cli.main(["train", "--model", "transfuser", "--views", "bev", "--data", str(camera_root), "--out",
                   str(tmp_path / "b")])
    err = capsys.readouterr().err
    assert rc == 2 and len(err.strip().splitlines()) == 1 and "--views only apply to --model deepipcv2" in err
    assert not (tmp_path / "b").exists()  # refused before any work
