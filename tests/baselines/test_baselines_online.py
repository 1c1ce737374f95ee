"""The camera-LiDAR baselines in the online test (ipclab.baselines.driver, BaselineDriver, ``ipclab online
--checkpoint`` with a baseline checkpoint): one step against the network and the PIDs run by hand, the inputs
against the training samples, a short deterministic closed-loop drive, a DeepIPCv2 drive that never renders
the camera, and the command line's one-line refusals.

A lite TransFuser is trained one epoch, once for the module, on the ``tiny`` preset recorded with the camera
(20 frames a recording, as in tests/baselines/test_baselines_train.py).
"""

from __future__ import annotations

import dataclasses
import subprocess
import sys

import numpy as np
import pytest
import torch
import yaml

from ipclab._hash import import_closure
from ipclab.baselines.controller import BaselineController
from ipclab.baselines.dataset import BaselineDataset, image_input
from ipclab.baselines.driver import BaselineDriver
from ipclab.baselines.train import is_baseline_checkpoint
from ipclab.dataset.layout import heading_from_meta, read_meta, read_route
from ipclab.deepipcv2.policy import DeepIPCv2Driver
from ipclab.online.campaign import ONLINE_ROOTS, run_online
from ipclab.online.drive import DriveLog, drive_route
from ipclab.online.routes import online_routes
from ipclab.online.spec import DriverSpec, load_driver
from ipclab.perception.projection import HistogramConfig, histogram_bev
from ipclab.perception.scans import load_scan
from ipclab.route.geodesy import local_to_gnss
from ipclab.route.route_points import RouteTracker
from ipclab.sim.env import CampusEnv
from ipclab.sim.png import read_png
from ipclab.sim.world import World

FRAMES = 20  # per recording: 4 samples after the 16 frames (4 s) of future
SEG_BOTH = "checkpoints/seg_both/best.pt"
SHORT = dict(routes=(0,), conditions=("night",), runs=1, route_length=15.0, progress=False, figures=False)


@pytest.fixture(scope="module")
def camera_root(tmp_path_factory):
    from ipclab.sim.presets import SIM_PRESETS
    from ipclab.sim.record import simulate

    preset = dataclasses.replace(SIM_PRESETS["tiny"], max_frames=FRAMES, camera=True)
    return simulate(preset, tmp_path_factory.mktemp("camera") / "data", seed=0, progress=False).root


@pytest.fixture(scope="module")
def transfuser(camera_root, tmp_path_factory):
    """best.pt of a lite TransFuser trained one epoch, in a folder named ``transfuser``."""
    from ipclab.baselines.train import BaselineTrainConfig, train_baseline

    out = tmp_path_factory.mktemp("runs") / "transfuser"
    train_baseline(camera_root, out, BaselineTrainConfig(model="transfuser", max_epochs=1, seed=0),
                   progress=False)
    return out / "best.pt"


@pytest.fixture(scope="module")
def test_route():
    return online_routes(0, length=15.0)[0]


def test_step_equals_the_network_and_the_authors_pids_by_hand(transfuser):
    agent = BaselineDriver.from_checkpoint(transfuser)
    assert agent.network == "transfuser" and is_baseline_checkpoint(transfuser)
    assert not is_baseline_checkpoint(SEG_BOTH)  # a DeepIPCv2 checkpoint is not a baseline
    # a route due north of the vehicle, points 12 m apart, read with heading 0 (facing north)
    lat0, lon0 = 35.0, 137.0
    lat, lon = local_to_gnss(np.zeros(3), np.array([12.0, 24.0, 36.0]), lat0, lon0, 0.0)
    agent.set_route(lat, lon)
    rng = np.random.default_rng(0)
    image = rng.integers(0, 256, (128, 256, 3), dtype=np.uint8)
    points = np.array([[0.0, 5.0, -0.5, 0.0], [1.0, 6.0, 0.3, 0.0], [-3.0, 8.0, -1.0, 0.0]])
    wheels = np.array([-2.0, 3.0])  # the network and the PIDs read |w|
    tracker, controller = RouteTracker(lat, lon), BaselineController("reference")
    for _ in range(2):  # the second step also checks the PID windows carry over
        out = agent.step(image, points, lat0, lon0, 0.0, wheels)
        rp1, rp2 = tracker.update(lat0, lon0, 0.0)
        np.testing.assert_allclose(rp1, [0.0, 12.0], atol=1e-6)
        np.testing.assert_allclose(rp2, [0.0, 24.0], atol=1e-6)
        bgr = torch.tensor(image[..., ::-1].transpose(2, 0, 1).copy(), dtype=torch.float32)[None]
        lidar = torch.from_numpy(histogram_bev(points, HistogramConfig.authors()))[None]
        assert lidar[0, 1].sum() == pytest.approx(0.2)  # one point above z = 0: one count of 5
        with torch.no_grad():
            rp = [torch.tensor(r[None], dtype=torch.float32) for r in (rp1, rp2)]
            wp = agent.model(bgr, lidar, torch.tensor([[2.0, 3.0]]), *rp)[0].double().numpy()
        control = controller.step(wp, np.array([2.0, 3.0]))
        np.testing.assert_array_equal(out.waypoints, wp)
        np.testing.assert_array_equal(agent.predict(image, points, rp1, rp2, wheels), wp)  # no tracker or PID
        assert (out.steering, out.throttle) == (control.steering, control.throttle)
        assert (out.pid_steering, out.pid_throttle) == (control.steering, control.throttle)
        assert out.mlp_steering is None and out.command == -1 and out.front is None
        assert out.branch == ("stop" if control.stopped else "PID")
        assert out.pid.speed == pytest.approx(2.5 * 0.15)  # mean |w| 2.5 rad/s on 0.15 m wheels
    with pytest.raises(ValueError, match="uint8 RGB frame"):
        agent.step(image.astype(np.float32), points, lat0, lon0, 0.0, wheels)


def test_inputs_and_route_points_equal_the_training_samples(transfuser, camera_root):
    data = BaselineDataset(camera_root, "train", progress=False)
    agent = BaselineDriver.from_checkpoint(transfuser)
    rec = data.recordings[0]
    agent.set_route(*read_route(rec.route_file))
    compared = 0
    for i, frame in enumerate(rec.frames()):  # the tracker sees every frame, in record order, as in training
        meta = read_meta(rec.meta_path(frame))
        lat, lon = (float(np.ravel(meta[k])[0]) for k in ("ublox_latitude", "ublox_longitude"))
        wheels = np.ravel(meta["whill_LR_wheel_angular_velo"]).astype(float)
        out = agent.step(read_png(rec.rgb_path(frame)), load_scan(rec.pcd_path(frame)).points, lat, lon,
                         heading_from_meta(meta), wheels)
        if i < len(data) and data.samples[i].recording == rec:  # the first frames are its samples
            assert data.samples[i].frame == frame
            item = data[i]
            np.testing.assert_array_equal(out.image, item["image"].numpy())
            np.testing.assert_array_equal(out.bev, item["lidar"].numpy())
            np.testing.assert_array_equal(np.abs(wheels).astype(np.float32), item["velocity"].numpy())
            np.testing.assert_allclose(out.rp1, data.rp1[i], atol=1e-9)
            np.testing.assert_allclose(out.rp2, data.rp2[i], atol=1e-9)
            compared += 1
    assert compared == FRAMES - 16


def test_image_input_is_bgr_channels_first():
    rgb = np.zeros((128, 256, 3), np.uint8)
    rgb[..., 0], rgb[..., 2] = 200, 10  # red frame
    bgr = image_input(rgb)
    assert bgr.shape == (3, 128, 256) and bgr.dtype == np.float32
    assert (bgr[0] == 10).all() and (bgr[2] == 200).all()  # blue first, as OpenCV reads it
    big = np.repeat(np.repeat(rgb, 5, axis=0), 5, axis=1)  # 640 x 1280: resized by nearest neighbour
    np.testing.assert_array_equal(image_input(big), bgr)


def test_online_run_with_the_baseline_is_deterministic_and_recorded(transfuser, tmp_path):
    spec = DriverSpec("checkpoint", str(transfuser), gains="reference")
    a = run_online(spec, tmp_path / "a", **SHORT)
    run_online(spec, tmp_path / "b", animation=False, **SHORT)
    manifest = yaml.safe_load((tmp_path / "a" / "online.yml").read_text())
    assert manifest["driver"]["network"] == "transfuser" and manifest["driver"]["gains"] == "reference"
    assert manifest["labels"] is None and manifest["sensor"]["azimuth_step_deg"] > 0
    assert [r.driver for r in a.results] == ["transfuser"] and a.results[0].frames > 10
    assert "| night | transfuser |" in (tmp_path / "a" / "table5.md").read_text()
    assert not list((tmp_path / "a").glob("animation_*"))  # a histogram has no classes to animate
    for name in ("summary.json", "drives/route00_night0.json"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    logs = [DriveLog.load(tmp_path / k / "drives" / "route00_night0.npz") for k in "ab"]
    for key in DriveLog.ARRAYS:
        np.testing.assert_array_equal(getattr(logs[0], key), getattr(logs[1], key))
    driven = ~logs[0].expert_drives[:-1]
    assert np.isfinite(logs[0].waypoints[:-1]).all() and (logs[0].command == -1).all()
    assert driven.any()  # the baseline drove some frames itself


def test_the_camera_renders_only_for_a_camera_driver(transfuser, test_route, monkeypatch):
    from ipclab.sim.camera import Camera

    env = CampusEnv(World.generate("test", 0))
    plain = env.reset(test_route.route, "night0", seed=5)
    plain_next = env.step(0.2, 0.5)
    lit = env.reset(test_route.route, "night0", seed=5, camera=True)
    lit_next = env.step(0.2, 0.5)
    assert plain.image is None and lit.image.shape == (128, 256, 3) and lit.image.dtype == np.uint8
    for a, b in ((plain, lit), (plain_next, lit_next)):  # the camera's stream disturbs no other
        np.testing.assert_array_equal(a.points, b.points)
        assert (a.latitude, a.longitude, a.heading) == (b.latitude, b.longitude, b.heading)
        assert (a.state.x, a.state.y, a.state.heading) == (b.state.x, b.state.y, b.state.heading)
        np.testing.assert_array_equal(a.wheel_speeds, b.wheel_speeds)
    again = env.reset(test_route.route, "night0", seed=5, camera=True)
    np.testing.assert_array_equal(again.image, lit.image)  # noise seeded by (seed, frame)
    other = env.reset(test_route.route, "night0", seed=6, camera=True)
    assert not np.array_equal(other.image, lit.image)

    def refuse(*args, **kwargs):
        raise AssertionError("the camera was rendered")

    monkeypatch.setattr(Camera, "render", refuse)
    deepipcv2, _ = load_driver(DriverSpec("checkpoint", SEG_BOTH))
    assert isinstance(deepipcv2, DeepIPCv2Driver)
    result, _ = drive_route(env, test_route.route, deepipcv2, "night0", 0, max_frames=6)
    assert result.frames == 7
    baseline, _ = load_driver(DriverSpec("checkpoint", str(transfuser)))
    assert isinstance(baseline, BaselineDriver)
    with pytest.raises(AssertionError, match="camera was rendered"):  # the patch does catch a rendering
        drive_route(env, test_route.route, baseline, "night0", 0, max_frames=6)


def test_cli_refuses_deepipcv2_options_for_a_baseline(transfuser, tmp_path, capsys):
    from ipclab.cli import main

    def error(*argv: str) -> str:
        code = main(["online", "--checkpoint", str(transfuser), "--quick", "--out", str(tmp_path / "x"),
                     "--quiet", *argv])
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and len(err) == 1 and "Traceback" not in err[0]
        return err[0]

    assert "--mode: for a DeepIPCv2 checkpoint only" in error("--mode", "mlp")
    assert "--segmenter: for a DeepIPCv2 checkpoint only" in error("--segmenter", "oracle")
    assert "--mode and --segmenter" in error("--mode", "blend", "--segmenter", "oracle")
    assert "is a transfuser baseline" in error("--mode", "pid")
    assert "drives with window PIDs" in error("--gains", "classic_pid")  # a Ziegler-Nichols rule: not these
    assert "--speed-input must be a finite wheel speed >= 0" in error("--speed-input", "-1")
    assert not (tmp_path / "x").exists()  # refused before anything was written
    code = main(["online", "--checkpoint", SEG_BOTH, "--quick", "--out", str(tmp_path / "y"), "--quiet",
                 "--speed-input", "8"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "--speed-input: for a camera-LiDAR baseline" in err[0]
    assert not (tmp_path / "y").exists()


def test_a_fixed_speed_input_reaches_the_network_and_not_the_controller(transfuser):
    fixed = BaselineDriver.from_checkpoint(transfuser, speed_input=8.0)
    plain = BaselineDriver.from_checkpoint(transfuser)
    rng = np.random.default_rng(1)
    image = rng.integers(0, 256, (128, 256, 3), dtype=np.uint8)
    points = np.array([[0.0, 5.0, -0.5], [1.0, 6.0, 0.3]])
    rp1, rp2 = np.array([0.0, 12.0]), np.array([0.0, 24.0])
    camera, lidar, _ = plain.inputs(image, points, [2.0, 3.0])
    np.testing.assert_array_equal(fixed.predict(image, points, rp1, rp2, [2.0, 3.0]),
                                  plain.predict_inputs(camera, lidar, np.array([8.0, 8.0]), rp1, rp2))
    lat0, lon0 = 35.0, 137.0
    lat, lon = local_to_gnss(np.zeros(3), np.array([12.0, 24.0, 36.0]), lat0, lon0, 0.0)
    fixed.set_route(lat, lon)
    out = fixed.step(image, points, lat0, lon0, 0.0, [2.0, 3.0])
    assert out.pid.speed == pytest.approx(2.5 * 0.15)  # the PIDs read the measured |w|, 2.5 rad/s mean
    with pytest.raises(ValueError, match="speed_input must be a finite wheel speed"):
        BaselineDriver.from_checkpoint(transfuser, speed_input=-1.0)
    spec = DriverSpec("checkpoint", str(transfuser), gains="reference", speed_input=8.0)
    assert spec.label.endswith(" (speed input 8 rad/s)")
    with pytest.raises(ValueError, match="speed_input must be a finite wheel speed"):
        DriverSpec("expert", speed_input=8.0)
    driver, _ = load_driver(spec)
    assert driver.speed_input == 8.0
    with pytest.raises(ValueError, match="speed_input is for a camera-LiDAR baseline"):
        load_driver(DriverSpec("checkpoint", SEG_BOTH, speed_input=8.0))


def test_every_module_a_baseline_drive_imports_keys_the_online_fingerprint(transfuser):
    code = ("import sys, ipclab.online.drive, ipclab.online.drivers, ipclab.online.spec, ipclab.sim.env; "
            "from ipclab.online.spec import DriverSpec, load_driver; "
            f"d, _ = load_driver(DriverSpec('checkpoint', {str(transfuser)!r})); "
            "from ipclab.sim.camera import Camera; "
            "print(' '.join(k for k in sys.modules if k.startswith('ipclab')))")
    loaded = set(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                check=True).stdout.split())
    assert {"ipclab.baselines.driver", "ipclab.sim.camera"} <= loaded
    online_code = set(import_closure(*ONLINE_ROOTS))  # what keys the drives: read from the imports
    assert loaded <= online_code, sorted(loaded - online_code)
