"""ipclab.dataset.check and ``ipclab check-dataset``: a clean hand-made data set passes, each damage is
named."""

from __future__ import annotations

import numpy as np
import pytest

from ipclab import cli
from ipclab.dataset.check import check_dataset, check_meta
from ipclab.dataset.layout import META_KEYS, Recording, frame_name, write_meta, write_route
from ipclab.perception import scans

FRAMES = 4
POINTS = 50


def _meta(i: int) -> dict:
    return {"ublox_latitude": 34.7009 + 1e-6 * i, "ublox_longitude": 137.4087,
            "wit_EKF_rpy": [0.0, 0.0, 10.0],
            "whill_local_position_xyz": [0.31 * i, 0.0, 0.0], "whill_local_orientation_rpy": [0.0, 0.0, 0.0],
            "whill_steering": 0.0, "whill_throttle": 1.0, "whill_LR_wheel_angular_velo": [8.3, 8.3]}


def _write(root, split, condition, route="route00", frames=FRAMES):
    rec = Recording(root, split, condition, route)
    write_route(rec.route_file, np.array([34.7009, 34.7010]), np.array([137.4087, 137.4087]))
    rng = np.random.default_rng(0)
    for i in range(frames):
        f = frame_name(i)
        scans.write_pcd(rec.pcd_path(f), rng.normal(size=(POINTS, 4)).astype(np.float32))
        scans.write_lidseg(rec.lidseg_path(f), rng.integers(0, 20, POINTS))
        write_meta(rec.meta_path(f), _meta(i))
    return rec


@pytest.fixture
def dataset(tmp_path):
    root = tmp_path / "data"
    recs = {"train": _write(root, "train_routes", "noon"), "val": _write(root, "val_routes", "night"),
            "test": _write(root, "test_routes", "evening2")}
    return root, recs


def test_clean_dataset_passes_with_summary(dataset, capsys):
    root, _ = dataset
    report = check_dataset(root)
    assert report.ok, report.problems
    assert report.recordings == 3
    assert report.frames == {"train_routes": FRAMES, "val_routes": FRAMES, "test_routes": FRAMES}
    assert cli.main(["check-dataset", str(root), "--quiet"]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1 and "ok; 3 recordings" in out[0] and "test_routes 4" in out[0]


def _damage(kind: str, rec: Recording) -> str:
    """Damage a recording one way; return a fragment the problem line must contain."""
    f = frame_name(1)
    if kind == "missing scan":
        rec.pcd_path(f).unlink()
        return "1 frame(s) without velodyne/lidar: 00001"
    if kind == "extra lidseg":
        scans.write_lidseg(rec.lidseg_path(frame_name(9)), np.zeros(POINTS, int))
        return "extra frame(s) in velodyne/lidseg without meta: 00009"
    if kind == "unreadable scan":
        rec.pcd_path(f).write_bytes(b"VERSION 0.7\nFIELDS x y\ngarbage")
        return "frame 00001: unreadable scan"
    if kind == "truncated scan":
        data = rec.pcd_path(f).read_bytes()
        rec.pcd_path(f).write_bytes(data[: len(data) // 2])
        return "frame 00001: unreadable scan"
    if kind == "missing meta key":
        meta = _meta(1)
        del meta["wit_EKF_rpy"]
        write_meta(rec.meta_path(f), meta)
        return "frame 00001: missing meta key 'wit_EKF_rpy'"
    if kind == "bad meta value":
        write_meta(rec.meta_path(f), {**_meta(1), "whill_steering": 3.0})
        return "frame 00001: meta key 'whill_steering' must lie in [-1.0, 1.0], got 3.0"
    if kind == "unreadable meta":
        rec.meta_path(f).write_text("a: [unclosed\n")
        return "frame 00001: unreadable meta"
    if kind == "lidseg length":
        scans.write_lidseg(rec.lidseg_path(f), np.zeros(POINTS - 3, int))
        return f"frame 00001: lidseg has {POINTS - 3} entries, the scan has {POINTS} points"
    if kind == "lidseg class":
        np.save(rec.lidseg_path(f), np.full(POINTS, 25, np.int64))
        return "frame 00001: unreadable lidseg"
    if kind == "missing route file":
        rec.route_file.unlink()
        return "missing route file route00_routepoint_list.yml"
    if kind == "frame gap":
        for path in (rec.meta_path(f), rec.pcd_path(f), rec.lidseg_path(f)):
            path.unlink()
        return "frame numbers are not contiguous from 0 (missing 1)"
    if kind == "stray file":
        (rec.path / "meta" / "notes.txt").write_text("x")
        return "unexpected file meta/notes.txt"
    raise AssertionError(kind)


KINDS = ("missing scan", "extra lidseg", "unreadable scan", "truncated scan", "missing meta key",
         "bad meta value", "unreadable meta", "lidseg length", "lidseg class", "missing route file",
         "frame gap", "stray file")


@pytest.mark.parametrize("kind", KINDS)
def test_each_problem_is_reported_once(dataset, kind, capsys):
    root, recs = dataset
    expected = _damage(kind, recs["val"])
    report = check_dataset(root)
    assert len(report.problems) == 1, report.problems
    line = report.problems[0]
    assert line.startswith("val_routes/night/route00: ") and expected in line, line
    assert cli.main(["check-dataset", str(root), "--quiet"]) == 2
    out = capsys.readouterr().out.splitlines()
    assert out[0] == line and "1 problem(s)" in out[-1]


def test_unknown_condition_and_empty_root(tmp_path, dataset):
    root, _ = dataset
    _write(root, "test_routes", "noon")  # test conditions are noon0..2
    problems = check_dataset(root).problems
    assert problems == ["test_routes/noon/route00: condition 'noon' is not one of noon0, noon1, noon2, "
                        "evening0, evening1, evening2, night0, night1, night2 used by test_routes"]
    empty = tmp_path / "empty"
    empty.mkdir()
    assert "no recordings found" in check_dataset(empty).problems[0]
    assert cli.main(["check-dataset", str(tmp_path / "absent")]) == 2


def test_names_only_skips_scans(dataset):
    root, recs = dataset
    _damage("unreadable scan", recs["train"])
    assert check_dataset(root, read_scans=False).ok
    assert not check_dataset(root).ok


def test_check_meta_reports_each_published_key():
    assert check_meta(_meta(0)) == []
    assert len(check_meta({})) == len(META_KEYS)
    bad = {**_meta(0), "wit_EKF_rpy": [0.0, 0.0], "ublox_latitude": float("nan"), "whill_throttle": "full"}
    assert check_meta(bad) == [
        "meta key 'ublox_latitude' must be finite, got nan",
        "meta key 'wit_EKF_rpy' must be a list of 3 numbers, got [0.0, 0.0]",
        "meta key 'whill_throttle' must be numeric, got 'full'",
    ]


def test_progress_bars_leave_no_carriage_returns_in_a_captured_log(dataset, capsys):
    # capsys is not a terminal: the bar that redraws with "\r" on a terminal stays off, the summary stays.
    root, _ = dataset
    assert cli.main(["check-dataset", str(root)]) == 0
    captured = capsys.readouterr()
    assert "\r" not in captured.err and "\r" not in captured.out
    assert "ok; 3 recordings" in captured.out
