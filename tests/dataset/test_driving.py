"""DrivingDataset: ground truth against hand computations, skipping, the projection cache, bad input."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
import torch
from conftest import SYNTH_FRAMES

from ipclab.dataset import driving as ds_mod
from ipclab.dataset.driving import DrivingDataset, waypoint_targets
from ipclab.dataset.layout import read_meta, write_meta
from ipclab.dataset.synthetic import write_synthetic_recording
from ipclab.perception.projection import ProjectionConfig, project_views
from ipclab.route.route_points import ROUTE_SPACING

SPEED = 1.25  # [m/s] the synthetic recordings' speed, the paper's
DT = 0.25  # [s] 4 Hz


def _by_route(ds, route):
    return [i for i, s in enumerate(ds.samples) if s.recording.route == route]


def test_straight_north_waypoints_are_1_2_3_seconds_ahead(synthetic_root):
    ds = DrivingDataset(synthetic_root, "train", progress=False)
    rows = _by_route(ds, "route_01")  # straight north at 1.25 m/s
    assert len(rows) == SYNTH_FRAMES - 12
    expected = np.array([[0.0, 1.25], [0.0, 2.5], [0.0, 3.75]])  # 4, 8, 12 frames at 4 Hz
    np.testing.assert_allclose(ds.waypoints[rows], np.broadcast_to(expected, (len(rows), 3, 2)), atol=1e-9)
    np.testing.assert_allclose(ds.steering[rows], 0.0)
    assert set(ds.command[rows].tolist()) == {0}  # straight


def test_straight_north_route_points_by_hand(synthetic_root):
    ds = DrivingDataset(synthetic_root, "train", progress=False)
    rows = _by_route(ds, "route_01")
    travelled = SPEED * DT * np.arange(len(rows))  # [m] north of the start
    # route points every 12 m on the path from 12 m ahead; none within 4 m yet, so rp1 = the first one
    np.testing.assert_allclose(
        ds.rp1[rows], np.stack([0 * travelled, ROUTE_SPACING - travelled], 1), atol=1e-6
    )
    np.testing.assert_allclose(
        ds.rp2[rows], np.stack([0 * travelled, 2 * ROUTE_SPACING - travelled], 1), atol=1e-6
    )


def test_left_arc_waypoints_by_hand(synthetic_root):
    ds = DrivingDataset(synthetic_root, "train", progress=False)
    rows = _by_route(ds, "route_02")  # heading 0.5 rad, yaw rate +0.1 rad/s (left)
    omega = 0.1
    radius = SPEED / omega  # 12.5 m
    t = np.array([1.0, 2.0, 3.0])
    # on a circle the future pose in the current frame is independent of where on the circle we are:
    # forward R sin(w t), left R (1 - cos(w t)); ego x = right = -left
    expected = np.stack([-radius * (1 - np.cos(omega * t)), radius * np.sin(omega * t)], axis=1)
    assert expected[0] == pytest.approx([-0.06245, 1.24792], abs=1e-5)
    np.testing.assert_allclose(ds.waypoints[rows], np.broadcast_to(expected, (len(rows), 3, 2)), atol=1e-9)
    assert set(ds.command[rows].tolist()) == {1}  # rp1 more than 4 m to the left: turn left
    np.testing.assert_allclose(ds.steering[rows], omega / 1.0)  # WhillC2.max_yaw_rate = 1 rad/s


def test_waypoint_targets_against_rotation_by_hand():
    # facing +y of the odometry frame (yaw 90 deg), the point 1 m further along odometry +y is 1 m ahead
    # and the point at odometry +x is 1 m to the right
    pos = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    out = waypoint_targets(pos, np.full(3, math.pi / 2), offsets=(1, 2))
    np.testing.assert_allclose(out, [[[1.0, 0.0], [0.0, 1.0]]], atol=1e-12)
    with pytest.raises(ValueError, match=r"shape \(T, 2\)"):
        waypoint_targets(np.zeros((3, 3)), np.zeros(3))


def test_skipped_counts_the_last_12_frames_of_each_recording(synthetic_root):
    for split, n_rec in (("train", 2), ("val", 1), ("test", 3)):
        ds = DrivingDataset(synthetic_root, split, progress=False)
        assert ds.skipped == 12 * n_rec
        assert len(ds) == (SYNTH_FRAMES - 12) * n_rec
        assert all(int(s.frame) < SYNTH_FRAMES - 12 for s in ds.samples)


def test_item_views_equal_a_direct_projection(synthetic_root):
    from ipclab.perception.scans import load_scan

    ds = DrivingDataset(synthetic_root, "test", inputs="segdep", progress=False)
    item = ds[3]
    s = ds.samples[3]
    scan = load_scan(s.recording.pcd_path(s.frame), s.recording.lidseg_path(s.frame))
    views = project_views(scan.points, scan.classes, "segdep", ProjectionConfig())
    assert torch.equal(item["front"], torch.from_numpy(views.front))
    assert torch.equal(item["bev"], torch.from_numpy(views.bev))
    assert item["front"].shape == (21, 64, 512) and item["bev"].shape == (21, 128, 256)
    assert item["command"].dtype == torch.int64 and int(item["index"]) == 3
    uncached = DrivingDataset(synthetic_root, "test", inputs="segdep", cache=False, progress=False)[3]
    assert all(torch.equal(item[k], uncached[k]) for k in item)


def test_single_view_items_have_only_that_view(synthetic_root):
    item = DrivingDataset(synthetic_root, "val", inputs="dep", views="bev", progress=False)[0]
    assert "front" not in item and item["bev"].shape == (1, 128, 256)


def test_cache_is_reused_and_rebuilt_when_config_or_source_changes(synthetic_copy):
    first = DrivingDataset(synthetic_copy, "val", progress=False)
    assert first.built == 2 * len(first)  # front and BEV per sample
    assert DrivingDataset(synthetic_copy, "val", progress=False).built == 0
    other = DrivingDataset(synthetic_copy, "val", projection=ProjectionConfig.reference(), progress=False)
    assert other.built == 2 * len(other) and other.cache_key != first.cache_key
    assert DrivingDataset(synthetic_copy, "val", inputs="segdep", progress=False).built == 2 * len(first)
    # the cache is keyed on content: a touched scan is not projected again ...
    s = first.samples[2]
    pcd = s.recording.pcd_path(s.frame)
    os.utime(pcd, ns=(pcd.stat().st_atime_ns, pcd.stat().st_mtime_ns + 10**9))
    assert DrivingDataset(synthetic_copy, "val", progress=False).built == 0
    # ... a relabelled one is, even at the same size and modification time, and its stale files go away
    seg = s.recording.lidseg_path(s.frame)
    size, stamp = seg.stat().st_size, seg.stat().st_mtime_ns
    np.save(seg, (np.load(seg) + 1) % 20)
    os.utime(seg, ns=(stamp, stamp))
    assert seg.stat().st_size == size
    again = DrivingDataset(synthetic_copy, "val", progress=False)
    assert again.built == 2
    cached = list(
        (synthetic_copy / ".ipclab_cache" / f"proj-{first.cache_key}" / "bev").rglob(f"{s.frame}-*")
    )
    assert len(cached) == 1


def test_interrupted_build_resumes(synthetic_copy, monkeypatch):
    calls = {"n": 0}
    real = DrivingDataset.project

    def flaky(self, sample):
        calls["n"] += 1
        if calls["n"] == 4:
            raise KeyboardInterrupt
        return real(self, sample)

    monkeypatch.setattr(DrivingDataset, "project", flaky)
    with pytest.raises(KeyboardInterrupt):
        DrivingDataset(synthetic_copy, "val", progress=False)
    monkeypatch.setattr(DrivingDataset, "project", real)
    cache = synthetic_copy / ".ipclab_cache"
    assert not list(cache.rglob("*.tmp*"))  # atomic writes leave no partial files
    resumed = DrivingDataset(synthetic_copy, "val", progress=False)
    assert resumed.built == 2 * (len(resumed) - 3)  # the 3 frames finished before the interrupt are kept


def test_index_cache_follows_meta_changes(synthetic_copy):
    ds = DrivingDataset(synthetic_copy, "val", progress=False)
    s = ds.samples[0]
    meta = read_meta(s.recording.meta_path(s.frame))
    meta["whill_steering"] = -0.75
    write_meta(s.recording.meta_path(s.frame), meta)
    assert DrivingDataset(synthetic_copy, "val", progress=False).steering[0] == -0.75


def test_bad_input_gives_clear_errors(synthetic_copy, tmp_path):
    with pytest.raises(ValueError, match="inputs must be one of"):
        DrivingDataset(synthetic_copy, "val", inputs="rgb")
    with pytest.raises(ValueError, match="views must be one of"):
        DrivingDataset(synthetic_copy, "val", views="side")
    with pytest.raises(ValueError, match="split must be one of"):
        DrivingDataset(synthetic_copy, "validation")
    with pytest.raises(FileNotFoundError, match="dataset folder not found"):
        DrivingDataset(tmp_path / "nowhere", "val")
    with pytest.raises(ValueError, match="no recordings under"):
        DrivingDataset(synthetic_copy, "val", conditions=["dusk"])
    short = tmp_path / "short"
    write_synthetic_recording(short, "val", "noon", "r", n_frames=12, points=50)
    with pytest.raises(ValueError, match="shorter than 13 frames"):
        DrivingDataset(short, "val", cache=False)
    ds = DrivingDataset(synthetic_copy, "val", cache=False, progress=False)
    s = ds.samples[1]
    s.recording.lidseg_path(s.frame).unlink()
    with pytest.raises(FileNotFoundError, match="has meta but no velodyne/lidseg"):
        ds[1]
    meta = read_meta(s.recording.meta_path(s.frame))
    meta["ublox_latitude"] = float("nan")
    write_meta(s.recording.meta_path(s.frame), meta)
    with pytest.raises(ValueError, match="ublox_latitude must hold 1 finite"):
        ds_mod.index_recording(s.recording)
    del meta["whill_throttle"]
    write_meta(s.recording.meta_path(s.frame), meta)
    with pytest.raises(ValueError, match="missing meta keys"):
        DrivingDataset(synthetic_copy, "val", cache=False)
