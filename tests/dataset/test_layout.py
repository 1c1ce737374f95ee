"""The published layout helpers: paths, YAML round trips, odometry to ego frame."""

import math

import numpy as np
import pytest

from ipclab.dataset import layout


def test_recording_paths_follow_the_published_layout(tmp_path):
    rec = layout.Recording(tmp_path, "test_routes", "noon1", "route03")
    assert rec.route_file == tmp_path / "test_routes/noon1/route03/route03_routepoint_list.yml"
    assert rec.pcd_path("00012") == tmp_path / "test_routes/noon1/route03/velodyne/lidar/00012.pcd"
    assert rec.lidseg_path("00012") == tmp_path / "test_routes/noon1/route03/velodyne/lidseg/00012.npy"
    assert rec.meta_path("00012") == tmp_path / "test_routes/noon1/route03/meta/00012.yml"


def test_frames_sorted_numerically_and_listing(tmp_path):
    rec = layout.Recording(tmp_path, "train_routes", "noon", "r1")
    for i in (10, 2, 1):
        layout.write_meta(rec.meta_path(str(i)), {"ublox_latitude": 1.0})
    assert rec.frames() == ["1", "2", "10"]
    assert layout.list_recordings(tmp_path) == [rec]
    with pytest.raises(FileNotFoundError):
        layout.list_recordings(tmp_path / "nope")
    with pytest.raises(ValueError, match="split must be one of"):
        layout.list_recordings(tmp_path, splits=["bogus"])


def test_meta_round_trip_and_missing_keys(tmp_path):
    meta = {k: 0.0 for k in layout.META_KEYS}
    meta["wit_EKF_rpy"] = np.array([0.5, -1.0, 90.0])
    path = tmp_path / "meta.yml"
    layout.write_meta(path, meta)
    back = layout.read_meta(path)
    assert back["wit_EKF_rpy"] == [0.5, -1.0, 90.0]
    assert layout.heading_from_meta(back) == pytest.approx(math.pi / 2)
    del meta["whill_throttle"]
    layout.write_meta(path, meta)
    with pytest.raises(ValueError, match="whill_throttle"):
        layout.read_meta(path)


def test_corrupt_yaml_is_a_value_error(tmp_path):
    path = tmp_path / "bad.yml"
    path.write_text("a: [1, 2\n")
    with pytest.raises(ValueError, match="not valid YAML"):
        layout.read_meta(path)


def test_route_round_trip(tmp_path):
    path = tmp_path / "r_routepoint_list.yml"
    layout.write_route(path, np.array([34.7, 34.7001]), np.array([137.4, 137.4]))
    lat, lon = layout.read_route(path)
    np.testing.assert_array_equal(lat, [34.7, 34.7001])
    path.write_text("route_point: {latitude: [1.0], longitude: []}\n")
    with pytest.raises(ValueError, match="equal-length"):
        layout.read_route(path)


def test_odometry_to_ego_by_hand():
    # Facing +x of the odometry frame (yaw 0): 2 m forward and 1 m left -> ego (x=-1, y=2).
    out = layout.odometry_to_ego(np.zeros(2), 0.0, np.array([[2.0, 1.0]]))
    np.testing.assert_allclose(out, [[-1.0, 2.0]])
    # Facing +y (yaw 90 deg) from (1, 1): a point at (1, 4) is 3 m straight ahead.
    out = layout.odometry_to_ego(np.array([1.0, 1.0]), math.pi / 2, np.array([[1.0, 4.0], [2.0, 1.0]]))
    np.testing.assert_allclose(out, [[0.0, 3.0], [1.0, 0.0]], atol=1e-12)


def test_condition_group_and_frame_name():
    assert layout.condition_group("evening2") == "evening"
    assert layout.condition_group("night") == "night"
    assert layout.frame_name(7) == "00007"
    with pytest.raises(ValueError):
        layout.frame_name(-1)
