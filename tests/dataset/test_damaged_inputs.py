"""Damaged data sets: a symbolic link cycle (``test_routes/night9 -> ../test_routes``) is refused in one line
that names the link by every command that lists recordings, as ``ipclab check-dataset`` reports it; the
data-set readers' other errors (YAML, meta values, a scan PolarNet refuses, a scan without points) name their
file."""

from __future__ import annotations

import contextlib
import io
import os

import numpy as np
import pytest
import yaml

from ipclab import cli
from ipclab.dataset.check import check_dataset
from ipclab.dataset.driving import DrivingDataset, index_recording
from ipclab.dataset.layout import list_recordings, read_meta, read_route
from ipclab.perception.scans import read_pcd, write_lidseg, write_pcd
from ipclab.polarnet.checkpoint import POLARNET_FORMAT, POLARNET_FORMAT_VERSION
from ipclab.polarnet.network import PolarNet
from ipclab.polarnet.presets import PolarNetConfig
from ipclab.polarnet.voxel import PolarGrid
from ipclab.runs import save_checkpoint
from ipclab.study.offline import recording_files

CYCLE = "symbolic link cycle (-> ../test_routes, back to a folder that holds it); not followed"


def _cli(*argv) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


@pytest.mark.parametrize("where, target", [
    ("test_routes/night9", "../test_routes"),  # a condition that is the split again
    ("test_routes/noon0/route_loop", ".."),  # a route that is its condition again
    ("val_routes/noon/self", "self"),  # a link to itself
])
def test_list_recordings_refuses_a_cycle_by_the_links_name(synthetic_copy, where, target):
    link = synthetic_copy / where
    os.symlink(target, link)
    with pytest.raises(ValueError) as caught:
        list_recordings(synthetic_copy)
    message = str(caught.value)
    assert message.startswith(f"{link}: symbolic link cycle (-> {target}, back to a folder that holds it)")
    assert "\n" not in message
    # check-dataset walks past it (the six recordings of the synthetic set) and reports it, in the same words
    assert len(list_recordings(synthetic_copy, cycles="skip")) == 6
    problems = check_dataset(synthetic_copy, read_scans=False).problems
    assert f"{where}: symbolic link cycle (-> {target}, back to a folder that holds it); not followed" \
        in problems


def test_reproduce_refuses_the_cycle_in_one_line(synthetic_copy, tmp_path):
    os.symlink("../test_routes", synthetic_copy / "test_routes" / "night9")
    (tmp_path / "checkpoints").mkdir()
    rc, out, err = _cli("reproduce", "--checkpoints", tmp_path / "checkpoints", "--data", synthetic_copy,
                        "--out", tmp_path / "report", "--quiet")
    assert rc == 2 and out == ""
    link = synthetic_copy / "test_routes" / "night9"
    assert err == f"ipclab reproduce: error: {link}: {CYCLE}\n", err
    assert not (tmp_path / "report" / "README.md").exists()  # no report written
    rc, out, err = _cli("check-dataset", synthetic_copy, "--quiet", "--names-only")
    assert rc == 2 and out.splitlines()[0].startswith("test_routes/night9: symbolic link cycle")


def test_segment_and_train_refuse_the_cycle_too(synthetic_copy, tmp_path):
    link = synthetic_copy / "train_routes" / "noon" / "again"
    os.symlink("..", link)
    dummy = tmp_path / "polarnet.pt"
    dummy.write_bytes(b"not read: the data set is refused first")
    for argv in (["segment", synthetic_copy, "--checkpoint", dummy, "--overwrite", "--quiet"],
                 ["train", "--data", synthetic_copy, "--out", tmp_path / "run", "--epochs", "1", "--quiet"]):
        rc, _, err = _cli(*argv)
        assert rc == 2 and err.count("\n") == 1, err
        assert f"{link}: symbolic link cycle (-> .., back to a folder that holds it)" in err, err


def test_a_cycle_inside_a_recording_is_refused_by_reproduces_reader(synthetic_copy):
    recording = list_recordings(synthetic_copy, ["test_routes"])[0]
    link = recording.path / "velodyne" / "again"
    os.symlink("../..", link)
    with pytest.raises(ValueError, match=f"^{link}: symbolic link cycle \\(-> \\.\\./\\.\\.,"):
        recording_files(synthetic_copy, "test")


@pytest.mark.parametrize("content, expected", [
    (b"\xff\xfe not text", "not valid YAML, expected UTF-8 text (invalid start byte at byte 0)"),
    (b"route_point: {latitude: [north, 1.0], longitude: [1.0, 2.0]}", "route points must be numbers"),
])
def test_yaml_readers_name_their_file(tmp_path, content, expected):
    path = tmp_path / "route_01_routepoint_list.yml"
    path.write_bytes(content)
    with pytest.raises(ValueError) as caught:
        read_route(path)
    assert str(caught.value).startswith(f"{path}: ") and expected in str(caught.value)
    if b"\xff" in content:
        with pytest.raises(ValueError, match=f"^{path}: not valid YAML"):
            read_meta(path)


@pytest.mark.parametrize("key, value", [("ublox_latitude", "north"), ("whill_local_position_xyz", "here")])
def test_a_meta_value_that_is_not_a_number_names_its_file(synthetic_copy, key, value):
    recording = list_recordings(synthetic_copy, ["train_routes"])[0]
    meta = recording.meta_path(recording.frames()[3])
    doc = yaml.safe_load(meta.read_text())
    doc[key] = value
    meta.write_text(yaml.safe_dump(doc))
    with pytest.raises(ValueError, match=f"^{meta}: {key} must hold [12] finite numbers, got '{value}'$"):
        index_recording(recording)


def test_a_scan_polarnet_refuses_names_its_file_when_views_are_drawn(synthetic_copy, tmp_path):
    config = PolarNetConfig(grid=PolarGrid(size=(16, 16, 4)), point_channels=(8,), point_features=8,
                            compressed=4, unet_channels=(4, 4, 4, 4, 4), dropblock_prob=0.0)
    checkpoint = tmp_path / "polarnet.pt"
    weights = PolarNet(config).state_dict()
    save_checkpoint(checkpoint, {"format": POLARNET_FORMAT, "version": POLARNET_FORMAT_VERSION,
                                 "model_config": config.to_dict(), "model_state": weights, "epoch": 0,
                                 "history": []})
    data = DrivingDataset(synthetic_copy, "test", cache_dir=tmp_path / "cache", progress=False,
                          segmenter=checkpoint)
    sample = data.samples[2]
    pcd = sample.recording.pcd_path(sample.frame)
    points = read_pcd(pcd)
    points[7, 2] = np.nan
    write_pcd(pcd, points)
    with pytest.raises(ValueError, match=f"^{pcd}: points must be finite; row 7 is "):  # the cache is built
        DrivingDataset(synthetic_copy, "test", cache_dir=tmp_path / "cache", progress=False,
                       segmenter=checkpoint)[2]


def _empty_scan(root, split: str):
    """Make frame 3 of the split's first recording a valid PCD of 0 points, with its 0 lidseg labels."""
    recording = list_recordings(root, [f"{split}_routes"])[0]
    frame = recording.frames()[3]
    pcd = recording.pcd_path(frame)
    write_pcd(pcd, np.zeros((0, 4), dtype=np.float32))
    write_lidseg(recording.lidseg_path(frame), np.zeros(0, dtype=np.uint8))
    return pcd


def test_an_empty_scan_is_refused_by_its_file_name_with_oracle_labels(synthetic_copy, tmp_path):
    pcd = _empty_scan(synthetic_copy, "test")
    message = f"^{pcd}: the scan is empty: expected at least one point, got shape \\(0, 4\\)$"
    with pytest.raises(ValueError, match=message):  # the cache is built when the data set is made
        DrivingDataset(synthetic_copy, "test", cache_dir=tmp_path / "cache", progress=False)
    data = DrivingDataset(synthetic_copy, "test", cache=False, progress=False)
    index = next(i for i, s in enumerate(data.samples) if s.recording.pcd_path(s.frame) == pcd)
    with pytest.raises(ValueError, match=message):  # and without a cache, when the sample is read
        data[index]


def test_train_refuses_an_empty_scan_in_one_line(synthetic_copy, tmp_path):
    pcd = _empty_scan(synthetic_copy, "train")
    rc, out, err = _cli("train", "--data", synthetic_copy, "--out", tmp_path / "run", "--epochs", "1",
                        "--quiet")
    assert rc == 2, err
    assert err == f"ipclab train: error: {pcd}: the scan is empty: expected at least one point, got shape " \
                  "(0, 4)\n", err
