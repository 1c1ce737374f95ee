"""Done markers (ipclab.sim.recording): written last with a listing of the recording's files, trusted only
while the files match it; ``prepare_output --overwrite`` removes them before the recordings they describe."""

from __future__ import annotations

import hashlib
import shutil
from pathlib import Path

import pytest
import yaml

from ipclab.dataset.layout import Recording, list_recordings
from ipclab.sim import record
from ipclab.sim.presets import Preset
from ipclab.sim.recording import DONE_DIR, STATE_DIR, done_path, file_listing, trusted_done

# 3 recordings (one test route, once under noon, evening and night), 3 frames each: a second to record
SMALL = Preset("small", "test", 0, 0, 1, route_length=20.0, test_route_length=20.0, test_repeats=1,
               max_frames=3, azimuth_step_deg=10.0)


def _hashes(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


def _markers(root: Path) -> list[Path]:
    return sorted((root / STATE_DIR / DONE_DIR).rglob("*.yml"))


def _recording_of(root: Path, marker: Path) -> Recording:
    split, condition = marker.relative_to(root / STATE_DIR / DONE_DIR).parts[:2]
    return Recording(root, split, condition, marker.stem)


@pytest.fixture(scope="module")
def small(tmp_path_factory) -> tuple[Path, dict[str, str]]:
    root = tmp_path_factory.mktemp("small") / "ds"
    record.simulate(SMALL, root, seed=0, progress=False)
    return root, _hashes(root)


def test_a_marker_lists_its_recordings_files(small):
    root, _ = small
    marker = _markers(root)[0]
    rec = _recording_of(root, marker)
    doc = yaml.safe_load(marker.read_text())
    files = sorted(p for p in rec.path.rglob("*") if p.is_file())
    # the route file and, per frame, meta + scan + lidseg: 1 + 3 x 3
    assert doc["frames"] == 3 and doc["listing"]["files"] == len(files) == 10
    assert doc["listing"]["bytes"] == sum(p.stat().st_size for p in files)
    assert doc["listing"]["folders"] == [f"{rec.split}/{rec.condition}/{rec.route}"]
    lines = "".join(f"{rec.split}/{rec.condition}/{rec.route}/{p.relative_to(rec.path).as_posix()} "
                    f"{p.stat().st_size}\n" for p in files)
    assert doc["listing"]["sha256"] == hashlib.sha256(lines.encode()).hexdigest()
    assert trusted_done(root, rec).frames == 3


@pytest.mark.parametrize("damage", ["scan deleted", "folder deleted", "lidseg grown", "meta renamed"])
def test_a_recording_whose_files_do_not_match_its_marker_is_recorded_again(small, tmp_path, damage):
    root, clean = small
    out = tmp_path / "ds"
    record.simulate(SMALL, out, seed=0, progress=False)
    rec = list_recordings(out)[1]
    if damage == "scan deleted":
        rec.pcd_path("00001").unlink()
    elif damage == "folder deleted":
        shutil.rmtree(rec.path)
    elif damage == "lidseg grown":
        with open(rec.lidseg_path("00002"), "ab") as f:
            f.write(b"\0")
    else:
        rec.meta_path("00002").rename(rec.meta_path("00007"))
    assert trusted_done(out, rec) is None and not done_path(out, rec).exists()
    report = record.simulate(SMALL, out, seed=0, progress=False)
    assert report.skipped == len(report.results) - 1  # the damaged one only
    assert _hashes(out) == clean  # recorded again, byte for byte


def test_an_older_marker_is_held_to_its_frame_count(small, tmp_path):
    root, _ = small
    out = tmp_path / "ds"
    shutil.copytree(root, out)
    rec = list_recordings(out)[0]
    marker = done_path(out, rec)
    doc = yaml.safe_load(marker.read_text())
    del doc["listing"]  # as ipclab wrote markers before the listing
    marker.write_text(yaml.safe_dump(doc, sort_keys=False))
    assert trusted_done(out, rec).frames == 3  # 3 meta files, as it says
    rec.meta_path("00002").unlink()
    assert trusted_done(out, rec) is None and not marker.exists()


def test_a_marker_that_does_not_parse_is_not_trusted(small, tmp_path):
    root, _ = small
    out = tmp_path / "ds"
    shutil.copytree(root, out)
    rec = list_recordings(out)[0]
    done_path(out, rec).write_text("key: [unclosed")
    assert trusted_done(out, rec) is None


def test_file_listing_leaves_out_hidden_names(small, tmp_path):
    root, _ = small
    rec = list_recordings(root)[0]
    folder = f"{rec.split}/{rec.condition}/{rec.route}"
    before = file_listing(root, [folder])
    (rec.path / "meta" / ".00001.tmp.yml").write_text("a leftover of an interrupted write")
    try:
        assert file_listing(root, [folder]) == before
    finally:
        (rec.path / "meta" / ".00001.tmp.yml").unlink()


@pytest.mark.parametrize("kill_at", [1, 2])  # removing the renamed .ipclab, then test_routes
def test_overwrite_killed_part_way_never_leaves_markers_of_deleted_recordings(small, tmp_path, monkeypatch,
                                                                              kill_at):
    root, _ = small
    out = tmp_path / "ds"
    shutil.copytree(root, out)
    real, calls = shutil.rmtree, []

    def killed(path, *args, **kwargs):
        calls.append(Path(path).name)
        if len(calls) == kill_at:
            raise KeyboardInterrupt
        return real(path, *args, **kwargs)

    monkeypatch.setattr(record.shutil, "rmtree", killed)
    with pytest.raises(KeyboardInterrupt):
        record.prepare_output(out, {"seed": 1}, overwrite=True)
    monkeypatch.setattr(record.shutil, "rmtree", real)
    assert all(_recording_of(out, m).path.is_dir() for m in _markers(out)), calls
    assert not (out / STATE_DIR).exists()  # the markers went first, all at once
    # the rerun with --overwrite clears what was left and records from scratch
    report = record.simulate(SMALL, out, seed=0, overwrite=True, progress=False)
    assert report.skipped == 0 and _hashes(out) == _hashes(root)


def test_a_damaged_simulation_manifest_is_one_line_not_a_yaml_traceback(small, tmp_path):
    root, _ = small
    out = tmp_path / "ds"
    shutil.copytree(root, out)
    (out / STATE_DIR / "simulation.yml").write_text("preset: [unclosed\n")
    with pytest.raises(FileExistsError, match=r"with other settings \(unreadable settings\)"):
        record.simulate(SMALL, out, seed=0, progress=False)
