"""``ipclab project``: a picture of both views from a PCD or .bin scan; bad files give one line and exit 2."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imread

from ipclab import cli
from ipclab.perception import classes as learning_classes
from ipclab.perception import scans

SAMPLES = Path(__file__).resolve().parents[2] / "data_samples" / "scans"


def read_png(path: Path) -> np.ndarray:
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return imread(path)


def test_project_bundled_pcd_finds_its_lidseg(tmp_path, capsys):
    out = tmp_path / "views.png"
    assert cli.main(["project", str(SAMPLES / "scan_000.pcd"), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "scan_000.npy" in printed and f"{len(scans.read_pcd(SAMPLES / 'scan_000.pcd'))} points" in printed
    image = read_png(out)
    assert image.ndim == 3 and image.shape[0] > 500 and image.shape[1] > 1000
    # the picture is not blank: the class colours of road (purple) and building (orange) are in it
    rgb = (image[..., :3] * 255).round().astype(int).reshape(-1, 3)
    for cls in (9, 13):
        assert (np.abs(rgb - learning_classes.CLASS_COLORS[cls]).sum(axis=1) == 0).any()
    assert not [p for p in tmp_path.iterdir() if p.name != "views.png"]  # no temporary left behind


@pytest.mark.parametrize("inputs", ["seg", "dep"])
def test_project_bin_with_label_and_each_input_set(tmp_path, inputs):
    out = tmp_path / f"{inputs}.png"
    args = ["project", str(SAMPLES / "scan_001.bin"), "--labels", str(SAMPLES / "scan_001.label")]
    assert cli.main([*args, "--inputs", inputs, "--preset", "reference", "--out", str(out)]) == 0
    assert read_png(out).shape[1] > 1000


def test_project_without_labels(tmp_path, capsys):
    scan = tmp_path / "lonely.pcd"
    shutil.copy(SAMPLES / "scan_002.pcd", scan)
    assert cli.main(["project", str(scan), "--out", str(tmp_path / "x.png")]) == 0
    assert "labels: none" in capsys.readouterr().out
    assert (
        cli.main(["project", str(SAMPLES / "scan_002.pcd"), "--no-labels", "--out", str(tmp_path / "y.png")])
        == 0
    )


def test_corrupt_scan_exits_2_with_one_line(tmp_path, capsys):
    bad = tmp_path / "broken.bin"
    bad.write_bytes((SAMPLES / "scan_000.bin").read_bytes()[:1001])
    out = tmp_path / "views.png"
    assert cli.main(["project", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "broken.bin" in err and "multiple of 16 bytes" in err
    assert not out.exists()
    truncated = tmp_path / "short.pcd"
    truncated.write_bytes((SAMPLES / "scan_000.pcd").read_bytes()[:5000])
    assert cli.main(["project", str(truncated), "--out", str(out)]) == 2
    assert "short.pcd" in capsys.readouterr().err


@pytest.mark.parametrize(
    "extra,message",
    [
        (["--labels", "scan_001.label"], "labels, expected"),  # labels of another scan
        (["--labels", "missing.npy"], "missing.npy"),
        (["--out", "views.jpg"], "must name a .png"),
    ],
)
def test_bad_arguments_exit_2(tmp_path, capsys, extra, message):
    extra = [str(SAMPLES / e) if e.startswith(("scan_", "missing")) else e for e in extra]
    args = ["project", str(SAMPLES / "scan_000.pcd"), *extra]
    if "--out" not in extra:
        args += ["--out", str(tmp_path / "v.png")]
    assert cli.main(args) == 2
    assert message in capsys.readouterr().err


def test_missing_scan_exits_2(tmp_path, capsys):
    assert cli.main(["project", str(tmp_path / "nope.pcd"), "--out", str(tmp_path / "v.png")]) == 2
    assert "nope.pcd" in capsys.readouterr().err
