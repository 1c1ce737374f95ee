"""Recording (ipclab.sim.record, ``ipclab simulate``): layout, meta, determinism, resume, no overwrite."""

from __future__ import annotations

import hashlib
import math
from pathlib import Path

import numpy as np
import pytest

from ipclab import cli
from ipclab.dataset.check import check_dataset
from ipclab.dataset.layout import (
    META_KEYS,
    TEST_CONDITIONS,
    TRAIN_CONDITIONS,
    list_recordings,
    odometry_pose,
    odometry_to_ego,
    read_meta,
    read_route,
)
from ipclab.perception import classes as learning_classes
from ipclab.perception import scans
from ipclab.route import geodesy
from ipclab.sim import record, recording
from ipclab.sim.presets import SIM_PRESETS, Preset
from ipclab.sim.world import World

TINY = SIM_PRESETS["tiny"]


def _hashes(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def tiny(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("sim") / "tiny"
    report = record.simulate("tiny", root, seed=0, progress=False)
    assert report.problems == []
    return root


def test_tiny_has_the_paper_split_structure_and_passes_check_dataset(tiny):
    recs = list_recordings(tiny)
    by_split = {s: sorted({r.condition for r in recs if r.split == s})
                for s in ("train_routes", "val_routes")}
    assert by_split == {"train_routes": sorted(TRAIN_CONDITIONS), "val_routes": sorted(TRAIN_CONDITIONS)}
    assert sorted(r.condition for r in recs if r.split == "test_routes") == ["evening0", "night0", "noon0"]
    assert {r.route for r in recs if r.split == "train_routes"}.isdisjoint(
        {r.route for r in recs if r.split == "val_routes"})
    assert all(len(r.frames()) == TINY.max_frames for r in recs)
    report = check_dataset(tiny)
    assert report.ok, report.problems
    assert report.frames == {"train_routes": 48, "val_routes": 48, "test_routes": 48}
    assert cli.main(["check-dataset", str(tiny), "--quiet"]) == 0
    size = sum(p.stat().st_size for p in tiny.rglob("*") if p.is_file())
    assert TINY.estimated_bytes() == pytest.approx(size, rel=0.15)
    assert SIM_PRESETS["paper"].estimated_frames()["train_routes"] == pytest.approx(19_781, rel=0.01)
    assert SIM_PRESETS["paper"].estimated_frames()["test_routes"] == pytest.approx(29_123, rel=0.01)


def test_meta_keys_round_trip_and_agree_with_the_truth(tiny):
    rec = next(r for r in list_recordings(tiny) if r.split == "test_routes")
    metas = [read_meta(rec.meta_path(f)) for f in rec.frames()]
    # tiny: no recovery
    plain = [k for k in recording.EXTRA_META_KEYS if k not in recording.RECOVERY_META_KEYS]
    assert list(metas[0]) == [*META_KEYS, *plain]
    world = World.generate("test", 0)
    lat, lon = read_route(rec.route_file)
    assert lat[0] == pytest.approx(metas[0]["sim_true_latitude"], abs=2e-7)  # the route starts at the WHILL
    for m in metas:
        # GNSS = truth + the recorded error; EKF heading near the true heading.
        east, north = world.from_gnss(m["ublox_latitude"], m["ublox_longitude"])
        true = np.array(m["sim_true_position_xy"]) + m["sim_gnss_error_en"]
        assert [east, north] == pytest.approx(true, abs=0.012)
        heading_err = geodesy.wrap_longitude(m["wit_EKF_rpy"][2] - math.degrees(m["sim_true_heading"]))
        assert abs(heading_err) < 4.0  # HWT905: about 1 deg RMS after calibration
        assert -1 <= m["whill_steering"] <= 1 and 0 <= m["whill_throttle"] <= 1
        assert m["sim_collision"] is False and m["sim_off_road"] is False
    # Waypoint ground truth from the odometry (SPEC 9) matches the true motion to a few centimetres.
    p0, yaw0 = odometry_pose(metas[0])
    later = np.array([odometry_pose(metas[k])[0] for k in (4, 8)])
    gt = odometry_to_ego(p0, yaw0, later)
    h = metas[0]["sim_true_heading"]
    d = np.array([metas[k]["sim_true_position_xy"] for k in (4, 8)]) - metas[0]["sim_true_position_xy"]
    truth = np.column_stack(geodesy.east_north_to_ego(d[:, 0], d[:, 1], h))
    assert gt == pytest.approx(truth, abs=0.05)
    assert gt[1, 1] > gt[0, 1] > 0.2  # driving forward (from standstill)


def test_scans_are_in_the_sensor_frame_with_one_class_per_point(tiny):
    rec = next(r for r in list_recordings(tiny) if r.split == "train_routes")
    frame = rec.frames()[5]
    raw = scans.read_pcd(rec.pcd_path(frame))
    scan = scans.load_scan(rec.pcd_path(frame), rec.lidseg_path(frame))
    assert len(scan.classes) == len(raw) > 1000
    # Sensor frame x forward, y left: ego (x right, y forward) = (-y, x).
    assert np.array_equal(scan.points[:, 0], -raw[:, 1]) and np.array_equal(scan.points[:, 1], raw[:, 0])
    road = scan.classes == 9
    assert np.median(raw[road, 2]) == pytest.approx(-1.80, abs=0.03)  # LiDAR 1.8 m above the road
    assert np.mean(scan.points[road, 1] > 0) == pytest.approx(0.5, abs=0.2)
    assert rec.pcd_path(frame).read_bytes().split(b"DATA ")[1].startswith(b"binary_compressed")


def test_resume_after_interruption_gives_byte_identical_files(tiny, tmp_path, monkeypatch):
    out = tmp_path / "tiny"
    real = recording.write_frame
    calls = {"n": 0}

    def interrupted(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 40:  # in the third recording (16 frames each)
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(record, "write_frame", interrupted)
    with pytest.raises(KeyboardInterrupt):
        record.simulate("tiny", out, seed=0, progress=False)
    monkeypatch.setattr(record, "write_frame", real)
    assert len(list((out / recording.STATE_DIR / recording.DONE_DIR).rglob("*.yml"))) == 2
    assert not list(out.rglob("*.tmp*"))  # atomic writes leave no half files
    report = record.simulate("tiny", out, seed=0, progress=False)
    assert report.skipped == 2 and len(report.results) == 9
    assert _hashes(out) == _hashes(tiny)  # same seed and preset: the same bytes


def test_no_overwrite_without_the_flag(tmp_path, capsys):
    small = Preset("small", "test", 0, 0, 1, route_length=20.0, test_route_length=20.0, test_repeats=1,
                   max_frames=2, azimuth_step_deg=10.0)
    out = tmp_path / "ds"
    first = _hashes(Path(record.simulate(small, out, seed=0, progress=False).root))
    with pytest.raises(FileExistsError, match="other settings"):
        record.simulate(small, out, seed=1, progress=False)
    assert _hashes(out) == first
    record.simulate(small, out, seed=0, progress=False)  # same settings: resumes, nothing to do
    assert _hashes(out) == first
    record.simulate(small, out, seed=1, overwrite=True, progress=False)
    assert _hashes(out) != first
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    assert cli.main(["simulate", "--preset", "tiny", "--out", str(foreign), "--quiet"]) == 2
    assert "not an ipclab simulation output" in capsys.readouterr().err
    assert sorted(p.name for p in foreign.iterdir()) == ["notes.txt"]


def test_labels_are_semantickitti_files(tmp_path):
    small = Preset("small", "test", 0, 0, 1, route_length=20.0, test_route_length=20.0, test_repeats=1,
                   max_frames=2, azimuth_step_deg=10.0, labels=True)
    out = tmp_path / "ds"
    record.simulate(small, out, seed=0, progress=False)
    rec = list_recordings(out)[0]
    semantic, _ = scans.read_label(rec.path / recording.LABEL_DIR / "00001.label")
    assert np.array_equal(learning_classes.raw_to_class(semantic),
                          scans.read_lidseg(rec.lidseg_path("00001")))
    assert check_dataset(out).ok
    assert {r.condition for r in list_recordings(out)} == set(TEST_CONDITIONS[::3])


def test_frame_meta_round_trips_through_yaml(tmp_path):
    from ipclab.dataset.layout import write_meta
    from ipclab.sim.env import CampusEnv, expert_rollout
    from ipclab.sim.lidar import LidarConfig

    world = World.generate("train_val", 0)
    env = CampusEnv(world, lidar_config=LidarConfig(azimuth_step_deg=10.0))
    for obs, action in expert_rollout(env, world.make_routes(1, 30.0, seed=1)[0], "noon", seed=3,
                                      max_frames=6):
        meta = recording.frame_meta(obs, action, world)
        write_meta(tmp_path / "m.yml", meta)
        assert read_meta(tmp_path / "m.yml") == meta  # floats, lists, strings and flags survive exactly
    assert meta["whill_LR_wheel_angular_velo"] == list(obs.wheel_speeds)
    assert meta["wit_EKF_rpy"][2] == pytest.approx(math.degrees(obs.heading))

