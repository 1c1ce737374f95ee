"""Windows cut from simulated test recordings (ipclab.sim.windows, ipclab.sim.cut; the ``samples`` preset)."""

from __future__ import annotations

import hashlib
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from ipclab.dataset import check
from ipclab.dataset.driving import WAYPOINT_OFFSETS, DrivingDataset
from ipclab.sim import record, recording
from ipclab.sim.presets import SIM_PRESETS, Preset
from ipclab.sim.windows import (
    STOP_SPEED,
    WAYPOINT_HORIZON,
    FrameFacts,
    Window,
    WindowConfig,
    choose_windows,
    frame_facts,
)

# A windowed tiny preset: one 40-m test route a condition, small windows, a coarse LiDAR (seconds to record).
TINY_WINDOWS = WindowConfig(source="tiny-test", turn_frames=3, turn_lead=1, stop_frames=2, stop_lead=1,
                            obstacle_frames=2, straight_frames=4)
TINY_CUT = Preset("tiny-cut", "windows of a tiny test split (tests)", 0, 0, 1, route_length=40.0,
                  test_route_length=40.0, test_repeats=1, azimuth_step_deg=2.0, windows=TINY_WINDOWS)
TINY_FULL = replace(TINY_CUT, name="tiny-test", windows=None)


def _facts(n: int = 160, **events) -> FrameFacts:
    """A recording of ``n`` frames cruising straight at 1.25 m/s, with events {name: (first, last + 1)}."""
    command, steering = np.zeros(n, np.int64), np.zeros(n)
    speed, obstacle, stop = np.full(n, 1.25), np.zeros(n, bool), np.zeros(n, bool)
    speed[:5] = np.linspace(0.0, 1.0, 5)  # from a standstill
    for name, (a, b) in events.items():
        if name in ("left", "right"):
            command[a - 20:b] = 1 if name == "left" else 2  # the command comes well before the turn
            steering[a:b] = 0.3 if name == "left" else -0.3
        elif name == "stop":
            obstacle[a - 6:b], stop[a:b], speed[a:b] = True, True, 0.0
        elif name == "obstacle":
            obstacle[a:b] = True
    return FrameFacts(command, np.zeros(n, np.int64), steering, speed, obstacle, stop)


def test_the_horizon_is_the_datasets_and_the_checkers():
    assert WAYPOINT_HORIZON == max(WAYPOINT_OFFSETS) == check.FUTURE_ONLY_FRAMES
    assert Window("left", 40, 8).end == 40 + 8 + 12
    assert Window("stop", 7, 2).folder("route01") == "route01_0007_stop"


def test_each_kind_is_cut_where_the_module_says():
    config = WindowConfig()
    facts = {(0, 0): _facts(left=(60, 80), obstacle=(100, 110)), (1, 0): _facts(right=(80, 100)),
             (2, 0): _facts(stop=(110, 114))}
    chosen = choose_windows(facts, config)
    kinds = {k: [(w.kind, w.start, w.scored) for w in ws] for k, ws in chosen.items()}
    assert ("left", 60 - config.turn_lead, config.turn_frames) in kinds[(0, 0)]
    assert ("obstacle", 100, config.obstacle_frames) in kinds[(0, 0)]
    assert ("right", 80 - config.turn_lead, config.turn_frames) in kinds[(1, 0)]
    assert ("stop", 110 - config.stop_lead, config.stop_frames) in kinds[(2, 0)]
    for key, windows in chosen.items():
        f = facts[key]
        assert [w.kind for w in windows].count("straight") == 1
        for w in windows:
            rolling = f.speed[w.start - config.rolling_frames:w.start + 1]
            assert w.start >= config.rolling_frames and (rolling >= config.rolling_speed).all()
            assert w.start + w.scored <= f.scored  # every window frame has its waypoint ground truth
            if w.kind == "straight":
                span = slice(w.start, w.start + w.scored)
                assert not f.obstacle[span].any() and (f.command[span] == 0).all()
        spans = sorted((w.start, w.start + w.scored) for w in windows)
        assert all(a[1] <= b[0] for a, b in zip(spans, spans[1:]))  # no frame scored twice


def test_a_kind_comes_from_its_preferred_repeat_and_falls_back():
    config = WindowConfig()
    both = {(r, 0): _facts(left=(60, 80), right=(100, 120)) for r in range(3)}
    chosen = choose_windows(both, config)
    where = {w.kind: key for key, ws in chosen.items() for w in ws if w.kind != "straight"}
    assert where == {"left": (0, 0), "right": (1, 0)}  # no stop and no obstacle anywhere: none cut
    only_late = {(0, 0): _facts(), (1, 0): _facts(), (2, 0): _facts(left=(60, 80))}
    assert [w.kind for w in choose_windows(only_late, config)[(2, 0)]][0] == "left"


def test_a_turn_just_after_the_start_or_too_late_is_not_cut():
    config = WindowConfig(turn_lead=4, turn_frames=7, rolling_frames=40)
    early = _facts(left=(30, 50))  # rolling for only 25 frames before the window
    late = _facts(n=100, right=(86, 98))  # its scored frames (82..88) would run into the last 12
    fits = _facts(n=100, right=(85, 98))  # ... just fits (81..87)
    for f, kind, cut in ((early, "left", False), (late, "right", False), (fits, "right", True)):
        assert (kind in [w.kind for w in choose_windows({(0, 0): f}, config)[(0, 0)]]) == cut


def test_frame_facts_reads_the_meta():
    lat0, lon0 = 34.70, 137.41
    metas = [{"ublox_latitude": lat0 + 1e-5 * i, "ublox_longitude": lon0, "wit_EKF_rpy": [0, 0, 0.0],
              "whill_steering": 0.2 * (i == 3), "whill_LR_wheel_angular_velo": [8.0, 8.0],
              "sim_obstacle": "person" if i >= 4 else "", "sim_target_speed": 0.0 if i == 5 else 1.0}
             for i in range(6)]
    facts = frame_facts([lat0 + 1e-4 * k for k in range(1, 6)], [lon0] * 5, metas)
    assert len(facts) == 6 and facts.scored == 0
    assert facts.speed == pytest.approx(8.0 * 0.15)  # mean wheel speed times the WHILL's 0.15 m radius
    assert facts.steering[3] == 0.2 and list(facts.obstacle) == [False] * 4 + [True] * 2
    assert list(facts.stop) == [False] * 5 + [True] and STOP_SPEED > 0
    assert list(facts.command) == [0] * 6  # route points straight ahead (north, heading 0)


def test_the_samples_preset_cuts_the_campus_test_split():
    samples, campus = SIM_PRESETS["samples"], SIM_PRESETS["campus"]
    assert samples.windows.source == "campus"
    assert replace(samples, name="campus", description=campus.description, train_routes=campus.train_routes,
                   val_routes=campus.val_routes, windows=None, situations=campus.situations) == campus
    assert samples.situations == ()  # staged situations go on train/val routes only; samples has none
    scored, future = samples.window_frames()
    assert scored + future == samples.estimated_frames()["test_routes"]
    assert samples.estimated_bytes() < 40e6  # the bundle's budget
    with pytest.raises(ValueError, match="test recordings only"):
        replace(samples, train_routes=1)


def _hashes(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file() and ".ipclab_cache" not in p.parts}


@pytest.fixture(scope="module")
def cut(tmp_path_factory):
    base = tmp_path_factory.mktemp("cut")
    record.simulate(TINY_FULL, base / "full", progress=False)
    report = record.simulate(TINY_CUT, base / "cut", progress=False)
    return base, report


def test_windows_are_byte_for_byte_the_full_recordings_frames(cut):
    base, report = cut
    assert report.problems == []
    windows = [(r.key, w) for r in report.results for w in r.windows]
    assert {w["kind"] for _, w in windows} >= {"straight"}
    for key, w in windows:
        source = base / "full" / key
        folder = base / "cut" / Path(key).parent / w["folder"]
        frames = sorted((folder / "meta").glob("*.yml"))
        assert len(frames) == w["scored"] + WAYPOINT_HORIZON
        for local, meta in enumerate(frames):
            name = f"{w['start'] + local:05d}"
            assert meta.read_bytes() == (source / "meta" / f"{name}.yml").read_bytes()
            pcd = folder / "velodyne" / "lidar" / meta.name.replace(".yml", ".pcd")
            if local < w["scored"]:
                assert pcd.read_bytes() == (source / "velodyne" / "lidar" / f"{name}.pcd").read_bytes()
            else:
                assert not pcd.exists()  # a future-pose frame: meta only
    assert check.check_dataset(base / "cut").ok, check.check_dataset(base / "cut").problems


def test_window_samples_equal_the_full_splits_samples(cut):
    base, report = cut
    full = DrivingDataset(base / "full", "test", cache=False, progress=False)
    part = DrivingDataset(base / "cut", "test", cache=False, progress=False)
    where = {(s.recording.condition, s.recording.route, int(s.frame)): i for i, s in enumerate(full.samples)}
    starts = {(Path(r.key).parent.name, w["folder"]): (Path(r.key).name, w["start"])
              for r in report.results for w in r.windows}
    assert len(part) == sum(w["scored"] for r in report.results for w in r.windows)
    for j, s in enumerate(part.samples):
        route, start = starts[(s.recording.condition, s.recording.route)]
        i = where[(s.recording.condition, route, start + int(s.frame))]
        for name in ("rp1", "rp2", "command", "waypoints", "wheels", "steering", "throttle"):
            np.testing.assert_array_equal(getattr(part, name)[j], getattr(full, name)[i], err_msg=name)


def test_a_windowed_recording_resumes_and_is_deterministic(cut):
    base, report = cut
    before = _hashes(base / "cut")
    key = report.results[0].key
    (base / "cut" / recording.STATE_DIR / recording.DONE_DIR / f"{key}.yml").unlink()
    again = record.simulate(TINY_CUT, base / "cut", progress=False)
    assert again.skipped == len(report.results) - 1
    assert _hashes(base / "cut") == before


def test_a_window_whose_files_changed_is_cut_again(cut):
    # the done marker lists its windows' files; a scan gone from one window makes the rerun record that
    # recording's windows again (and only those), byte for byte
    base, report = cut
    before = _hashes(base / "cut")
    result = next(r for r in report.results if r.windows)
    split, condition, _ = result.key.split("/")
    scans = sorted((base / "cut" / split / condition / result.windows[0]["folder"]).glob("velodyne/lidar/*"))
    scans[0].unlink()
    again = record.simulate(TINY_CUT, base / "cut", progress=False)
    assert again.skipped == len(report.results) - 1
    assert _hashes(base / "cut") == before


def test_a_damaged_choice_of_windows_is_chosen_again(cut):
    base, report = cut
    before = _hashes(base / "cut")
    result = report.results[0]
    (base / "cut" / recording.STATE_DIR / recording.DONE_DIR / f"{result.key}.yml").unlink()
    group = result.key.split("/")[1].rstrip("0123456789")
    (base / "cut" / recording.STATE_DIR / "windows" / f"{group}.yml").write_text("noon0/route00: [{kind: ")
    again = record.simulate(TINY_CUT, base / "cut", progress=False)
    assert again.skipped == len(report.results) - 1
    assert _hashes(base / "cut") == before  # the same windows, chosen again
