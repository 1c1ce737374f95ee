"""``ipclab segment`` is all or nothing: a broken or empty scan, or a failure half way, leaves no new label
and the old labels and manifest as they were; errors name the scan's file."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from ipclab import cli
from ipclab.dataset.layout import SEGMENTER_MANIFEST
from ipclab.perception.scans import read_lidseg, write_pcd
from ipclab.polarnet.checkpoint import POLARNET_FORMAT, POLARNET_FORMAT_VERSION
from ipclab.polarnet.network import PolarNet
from ipclab.polarnet.presets import PolarNetConfig
from ipclab.polarnet.segment import (
    REPLACED_FOLDER,
    STAGING_FOLDER,
    Segmenter,
    find_recordings,
    recover_label_swap,
    scan_frames,
    segment_dataset,
)
from ipclab.polarnet.voxel import PolarGrid
from ipclab.runs import save_checkpoint


@pytest.fixture(scope="module")
def tiny_checkpoint(tmp_path_factory) -> Path:
    """An untrained PolarNet small enough to label 20 scans in a second."""
    config = PolarNetConfig(grid=PolarGrid(size=(16, 16, 4)), point_channels=(8,), point_features=8,
                            compressed=4, unet_channels=(4, 4, 4, 4, 4), dropblock_prob=0.0)
    path = tmp_path_factory.mktemp("tiny") / "polarnet.pt"
    save_checkpoint(path, {"format": POLARNET_FORMAT, "version": POLARNET_FORMAT_VERSION,
                           "model_config": config.to_dict(), "model_state": PolarNet(config).state_dict(),
                           "epoch": 0, "history": []})
    return path


def recording_of(root: Path):
    return root / "val_routes" / "noon" / "route_03"


def label_bytes(recording: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted((recording / "velodyne" / "lidseg").glob("*"))}


def break_header(pcd: Path) -> None:
    pcd.write_bytes(b"# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nDATA binary\n")


def test_a_broken_scan_in_the_middle_writes_no_label(synthetic_copy, tiny_checkpoint, capsys):
    recording = recording_of(synthetic_copy)
    shutil.rmtree(recording / "velodyne" / "lidseg")
    frames = sorted((recording / "velodyne" / "lidar").glob("*.pcd"))
    broken = frames[len(frames) // 2]
    break_header(broken)
    assert cli.main(["segment", str(recording), "--checkpoint", str(tiny_checkpoint), "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(broken) in err[0] and "broken PCD header" in err[0]
    velodyne = recording / "velodyne"
    assert not (velodyne / "lidseg").exists() and not (velodyne / STAGING_FOLDER).exists()
    assert not (recording / SEGMENTER_MANIFEST).exists()


def test_overwrite_with_a_broken_scan_keeps_the_old_labels(synthetic_copy, tiny_checkpoint, capsys):
    recording = recording_of(synthetic_copy)
    before = label_bytes(recording)
    assert len(before) == 20
    frames = sorted((recording / "velodyne" / "lidar").glob("*.pcd"))
    break_header(frames[6])
    args = ["segment", str(recording), "--checkpoint", str(tiny_checkpoint), "--overwrite", "--quiet"]
    assert cli.main(args) == 2
    assert str(frames[6]) in capsys.readouterr().err
    assert label_bytes(recording) == before
    assert not (recording / "velodyne" / STAGING_FOLDER).exists()
    assert not (recording / SEGMENTER_MANIFEST).exists()


def test_a_failure_half_way_through_labelling_keeps_the_old_labels(synthetic_copy, tiny_checkpoint):
    # every scan is valid, but the network fails on the 7th of 20: nothing is swapped in
    recording = recording_of(synthetic_copy)
    before = label_bytes(recording)
    segmenter = Segmenter.from_checkpoint(tiny_checkpoint)
    calls = []

    class FailsOnTheSeventh(Segmenter):
        def __call__(self, points):
            calls.append(len(points))
            if len(calls) == 7:
                raise OSError(28, "No space left on device")
            return super().__call__(points)

    failing = FailsOnTheSeventh(segmenter.model)
    with pytest.raises(OSError, match="No space left"):
        segment_dataset(recording, failing, overwrite=True, progress=False)
    assert len(calls) == 7
    assert label_bytes(recording) == before
    assert not (recording / "velodyne" / STAGING_FOLDER).exists()
    # a run that succeeds replaces all 20 labels at once and writes the manifest with them
    result = segment_dataset(recording, segmenter, overwrite=True, progress=False)
    after = label_bytes(recording)
    assert result.frames == 20 and sorted(after) == sorted(before) and result.manifest.is_file()
    assert all(read_lidseg(recording / "velodyne" / "lidseg" / name).min() >= 1 for name in after)
    assert not (recording / "velodyne" / REPLACED_FOLDER).exists()


def test_overwrite_keeps_label_files_of_frames_without_a_scan(synthetic_copy, tiny_checkpoint):
    recording = recording_of(synthetic_copy)
    orphan = recording / "velodyne" / "lidseg" / "99999.npy"
    np.save(orphan, np.ones(5, dtype=np.uint8))
    segment_dataset(recording, Segmenter.from_checkpoint(tiny_checkpoint), overwrite=True, progress=False)
    assert read_lidseg(orphan).tolist() == [1] * 5


def test_a_valid_empty_scan_is_refused_by_its_file_name(synthetic_copy, tiny_checkpoint, capsys):
    recording = recording_of(synthetic_copy)
    before = label_bytes(recording)
    empty = recording / "velodyne" / "lidar" / f"{scan_frames_of(recording)[3]}.pcd"
    write_pcd(empty, np.zeros((0, 4), dtype=np.float32))
    args = ["segment", str(recording), "--checkpoint", str(tiny_checkpoint), "--overwrite", "--quiet"]
    assert cli.main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(empty) in err[0] and "the scan is empty" in err[0]
    assert label_bytes(recording) == before


def scan_frames_of(recording: Path) -> list[str]:
    return sorted(p.stem for p in (recording / "velodyne" / "lidar").glob("*.pcd"))


def test_a_swap_killed_between_its_renames_is_undone_by_the_next_run(synthetic_copy):
    # the kill came after lidseg -> .lidseg.replaced, before .lidseg.staging -> lidseg
    recording_dir = recording_of(synthetic_copy)
    before = label_bytes(recording_dir)
    velodyne = recording_dir / "velodyne"
    (velodyne / "lidseg").rename(velodyne / REPLACED_FOLDER)
    (velodyne / STAGING_FOLDER).mkdir()
    (velodyne / STAGING_FOLDER / "00000.npy").write_bytes(b"half")
    recording = find_recordings(recording_dir)[0]
    assert scan_frames(recording)
    recover_label_swap(recording)
    assert label_bytes(recording_dir) == before
    assert not (velodyne / STAGING_FOLDER).exists() and not (velodyne / REPLACED_FOLDER).exists()
