"""File formats, the learning map, frame conversion, and the bundled scans."""

from __future__ import annotations

import math
import struct
from pathlib import Path

import numpy as np
import pytest

from ipclab.perception import classes as learning_classes
from ipclab.perception import scans, synthetic_street

SAMPLES = Path(__file__).resolve().parents[2] / "data_samples" / "scans"


@pytest.fixture
def cloud() -> np.ndarray:
    rng = np.random.default_rng(0)
    return np.column_stack([rng.normal(0, 20, (500, 3)), rng.random(500)]).astype(np.float32)


# --------------------------------------------------------------------------------------- classes
def test_class_table():
    assert (
        len(learning_classes.CLASS_NAMES) == 20
        and learning_classes.CLASS_NAMES[0] == "unlabeled"
        and learning_classes.CLASS_NAMES[19] == "traffic-sign"
    )
    assert (
        learning_classes.CLASS_NAMES[9] == "road"
        and learning_classes.CLASS_NAMES[11] == "sidewalk"
        and learning_classes.CLASS_NAMES[15] == "vegetation"
    )
    assert learning_classes.CLASS_COLORS.shape == (20, 3) and learning_classes.CLASS_COLORS.dtype == np.uint8
    assert len({tuple(c) for c in learning_classes.CLASS_COLORS}) == 20  # every class its own colour


def test_learning_map_is_spec_table():
    table = {0: [0, 1, 52, 99], 1: [10, 252], 2: [11], 3: [15], 4: [18, 258], 5: [13, 16, 20, 256, 257, 259],
             6: [30, 254], 7: [31, 253], 8: [32, 255], 9: [40, 60], 10: [44], 11: [48], 12: [49], 13: [50],
             14: [51], 15: [70], 16: [71], 17: [72], 18: [80], 19: [81]}  # fmt: skip
    assert learning_classes.LEARNING_MAP == {raw: c for c, raws in table.items() for raw in raws}
    inverse = [10, 11, 15, 18, 20, 30, 31, 32, 40, 44, 48, 49, 50, 51, 70, 71, 72, 80, 81]
    assert [learning_classes.LEARNING_MAP_INV[c] for c in range(1, 20)] == inverse
    assert learning_classes.LEARNING_MAP_INV[0] == 0


def test_raw_class_round_trip_on_the_inverse_list():
    raws = np.array([learning_classes.LEARNING_MAP_INV[c] for c in range(20)], dtype=np.uint32)
    np.testing.assert_array_equal(learning_classes.raw_to_class(raws), np.arange(20))
    np.testing.assert_array_equal(learning_classes.class_to_raw(learning_classes.raw_to_class(raws)), raws)
    assert learning_classes.class_to_raw(np.arange(20)).dtype == np.uint32


def test_raw_to_class_maps_unknown_ids_to_unlabeled_and_keeps_shape():
    raw = np.array([[252, 5, 300], [65535, -1, 81]])
    np.testing.assert_array_equal(learning_classes.raw_to_class(raw), [[1, 0, 0], [0, 0, 19]])
    with pytest.raises(ValueError, match="integers"):
        learning_classes.raw_to_class(np.array([10.0]))
    with pytest.raises(ValueError, match=r"0\.\.19, got 20"):
        learning_classes.class_to_raw([3, 20])


# ---------------------------------------------------------------------------------------- frames
def test_kitti_to_ego_by_hand():
    kitti = np.array([[1.0, 0.0, 0.0, 0.5], [0.0, 1.0, 0.0, 0.7], [0.0, 0.0, 1.0, 0.9]], dtype=np.float32)
    ego = scans.kitti_to_ego(kitti)
    # forward -> +y, left -> -x, up -> up; intensity kept
    np.testing.assert_array_equal(
        ego, np.array([[0, 1, 0, 0.5], [-1, 0, 0, 0.7], [0, 0, 1, 0.9]], np.float32)
    )
    assert ego.dtype == np.float32
    np.testing.assert_array_equal(scans.ego_to_kitti(ego), kitti)
    with pytest.raises(ValueError, match=r"\(N, 3\) or \(N, 4\), got \(3,\)"):
        scans.kitti_to_ego(np.zeros(3))


# ------------------------------------------------------------------------------------------- PCD
@pytest.mark.parametrize("encoding", scans.PCD_ENCODINGS)
def test_pcd_round_trip(tmp_path, cloud, encoding):
    path = tmp_path / "scan.pcd"
    scans.write_pcd(path, cloud, compression=encoding)
    header = path.read_bytes().split(b"DATA ")[1].split(b"\n")[0].decode()
    assert header == encoding
    back = scans.read_pcd(path)
    assert back.dtype == np.float32 and back.shape == (500, 4)
    if encoding == "ascii":
        np.testing.assert_allclose(back, cloud, rtol=1e-6, atol=1e-9)
    else:
        np.testing.assert_array_equal(back, cloud)


def test_pcd_empty_and_xyz_only(tmp_path):
    scans.write_pcd(tmp_path / "empty.pcd", np.zeros((0, 4)))
    assert scans.read_pcd(tmp_path / "empty.pcd").shape == (0, 4)
    scans.write_pcd(tmp_path / "xyz.pcd", np.array([[1.0, 2.0, 3.0]]), compression="binary")
    np.testing.assert_array_equal(scans.read_pcd(tmp_path / "xyz.pcd"), [[1, 2, 3, 0]])


def test_reads_a_hand_written_pcd_without_intensity(tmp_path):
    # PCL's own format description: header lines, then ascii rows
    text = (
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
        "COUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
        "1.5 -2 0.25\n3 4 5\n"
    )
    (tmp_path / "hand.pcd").write_text(text)
    np.testing.assert_array_equal(scans.read_pcd(tmp_path / "hand.pcd"), [[1.5, -2, 0.25, 0], [3, 4, 5, 0]])


@pytest.mark.parametrize("encoding", scans.PCD_ENCODINGS)
def test_truncated_pcd_is_refused(tmp_path, cloud, encoding):
    path = tmp_path / "scan.pcd"
    scans.write_pcd(path, cloud, compression=encoding)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) - 200])
    with pytest.raises(ValueError, match=r"scan\.pcd"):
        scans.read_pcd(path)


@pytest.mark.parametrize(
    "content",
    [
        b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nPOINTS one\nDATA ascii\n",
        b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3",
        b"",
        b"this is not a point cloud\n",
        b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\xff\xfe",
        b"VERSION 0.7\nFIELDS a b\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2\n",
    ],
)
def test_broken_pcd_header_is_refused(tmp_path, content):
    path = tmp_path / "broken.pcd"
    path.write_bytes(content)
    with pytest.raises(ValueError, match=r"broken\.pcd"):
        scans.read_pcd(path)


def test_pcd_bad_arguments(tmp_path, cloud):
    with pytest.raises(ValueError, match="compression must be one of"):
        scans.write_pcd(tmp_path / "x.pcd", cloud, compression="lzma")
    with pytest.raises(ValueError, match=r"got \(500, 5\)"):
        scans.write_pcd(tmp_path / "x.pcd", np.zeros((500, 5)))
    assert not list(tmp_path.iterdir())  # nothing half-written
    with pytest.raises(FileNotFoundError):
        scans.read_pcd(tmp_path / "missing.pcd")


# ---------------------------------------------------------------------------------- SemanticKITTI
def test_bin_round_trip_and_layout(tmp_path, cloud):
    path = tmp_path / "000000.bin"
    scans.write_kitti_bin(path, cloud)
    assert path.stat().st_size == 500 * 16
    assert struct.unpack("<4f", path.read_bytes()[:16]) == tuple(float(v) for v in cloud[0])
    np.testing.assert_array_equal(scans.read_kitti_bin(path), cloud)


def test_truncated_bin_is_refused(tmp_path, cloud):
    path = tmp_path / "000000.bin"
    scans.write_kitti_bin(path, cloud)
    path.write_bytes(path.read_bytes()[:-3])
    with pytest.raises(ValueError, match=r"000000\.bin.*multiple of 16 bytes.*7997 bytes"):
        scans.read_kitti_bin(path)


def test_label_packing_by_hand(tmp_path):
    path = tmp_path / "000000.label"
    path.write_bytes(struct.pack("<3I", (7 << 16) | 40, 252, (65535 << 16) | 81))  # road #7, car, sign
    semantic, instance = scans.read_label(path)
    assert semantic.tolist() == [40, 252, 81] and instance.tolist() == [7, 0, 65535]
    assert semantic.dtype == np.uint16 and instance.dtype == np.uint16
    scans.write_label(tmp_path / "again.label", semantic, instance)
    assert (tmp_path / "again.label").read_bytes() == path.read_bytes()
    path.write_bytes(path.read_bytes()[:-1])
    with pytest.raises(ValueError, match="multiple of 4 bytes"):
        scans.read_label(path)
    with pytest.raises(ValueError, match="0..65535"):
        scans.write_label(tmp_path / "bad.label", np.array([70000]))


# ----------------------------------------------------------------------------------------- lidseg
def test_lidseg_round_trip_and_checks(tmp_path):
    classes = np.array([0, 9, 19, 1])
    scans.write_lidseg(tmp_path / "a.npy", classes)
    back = scans.read_lidseg(tmp_path / "a.npy")
    assert back.dtype == np.int64 and back.tolist() == classes.tolist()
    np.save(tmp_path / "float.npy", np.array([[1.0], [2.0]]))  # (N, 1) integral floats are accepted
    assert scans.read_lidseg(tmp_path / "float.npy").tolist() == [1, 2]
    np.save(tmp_path / "bad.npy", np.array([3, 20]))
    with pytest.raises(ValueError, match=r"bad\.npy.*0\.\.19, got 20"):
        scans.read_lidseg(tmp_path / "bad.npy")
    np.save(tmp_path / "grid.npy", np.zeros((4, 4), int))
    with pytest.raises(ValueError, match=r"grid\.npy.*shape \(N,\)"):
        scans.read_lidseg(tmp_path / "grid.npy")
    (tmp_path / "junk.npy").write_bytes(b"\x93NUMPY garbage")
    with pytest.raises(ValueError, match=r"junk\.npy"):
        scans.read_lidseg(tmp_path / "junk.npy")
    with pytest.raises(ValueError, match="0..19"):
        scans.write_lidseg(tmp_path / "c.npy", [25])


# ------------------------------------------------------------------------------------------ scans
def test_load_scan_pcd_with_lidseg_and_bin_with_label(tmp_path):
    sensor = np.array([[10.0, 2.0, -1.5, 0.3], [5.0, -1.0, 0.0, 0.8]], dtype=np.float32)  # forward, left
    scans.write_pcd(tmp_path / "f.pcd", sensor)
    scans.write_lidseg(tmp_path / "f.npy", [9, 1])
    scans.write_kitti_bin(tmp_path / "f.bin", sensor)
    scans.write_label(tmp_path / "f.label", [60, 10])  # raw "lane marking" and "car" -> road 9, car 1
    expected = [[-2.0, 10.0, -1.5, 0.3], [1.0, 5.0, 0.0, 0.8]]  # ego: x right, y forward
    for scan_file, label_file in (("f.pcd", "f.npy"), ("f.bin", "f.label")):
        scan = scans.load_scan(tmp_path / scan_file, tmp_path / label_file)
        np.testing.assert_allclose(scan.points, expected)
        assert scan.points.dtype == np.float32 and scan.classes.tolist() == [9, 1]
    assert scans.load_scan(tmp_path / "f.pcd").classes is None
    assert scans.find_labels(tmp_path / "f.pcd") == tmp_path / "f.npy"
    assert scans.find_labels(tmp_path / "f.bin") == tmp_path / "f.label"


def test_load_scan_refuses_mismatched_labels_and_unknown_files(tmp_path):
    scans.write_kitti_bin(tmp_path / "s.bin", np.zeros((3, 4)))
    scans.write_label(tmp_path / "s.label", [40, 40])
    with pytest.raises(ValueError, match=r"s\.label: 2 labels, expected 3"):
        scans.load_scan(tmp_path / "s.bin", tmp_path / "s.label")
    with pytest.raises(ValueError, match=r"\.pcd or \.bin"):
        scans.load_scan(tmp_path / "s.ply")
    with pytest.raises(ValueError, match=r"\.label or \.npy"):
        scans.load_scan(tmp_path / "s.bin", tmp_path / "s.txt")


def test_find_labels_in_published_layouts(tmp_path):
    (tmp_path / "velodyne" / "lidar").mkdir(parents=True)
    (tmp_path / "velodyne" / "lidseg").mkdir()
    pcd = tmp_path / "velodyne" / "lidar" / "00001.pcd"
    scans.write_lidseg(tmp_path / "velodyne" / "lidseg" / "00001.npy", [1])
    assert scans.find_labels(pcd) == tmp_path / "velodyne" / "lidseg" / "00001.npy"
    seq = tmp_path / "sequences" / "00"
    (seq / "velodyne").mkdir(parents=True)
    scans.write_label(seq / "labels" / "000000.label", [40])
    assert scans.find_labels(seq / "velodyne" / "000000.bin") == seq / "labels" / "000000.label"
    assert scans.find_labels(tmp_path / "nothing.pcd") is None


# ------------------------------------------------------------------------------------ bundled scans
def test_bundled_scans_are_consistent_small_and_reproducible():
    files = sorted(SAMPLES.glob("scan_*"))
    assert len(files) == 12 and sum(f.stat().st_size for f in files) < 5e6
    for k, pose in enumerate(synthetic_street.SAMPLE_POSES):
        stem = SAMPLES / f"scan_{k:03d}"
        pcd = scans.load_scan(stem.with_suffix(".pcd"), stem.with_suffix(".npy"))
        kitti = scans.load_scan(stem.with_suffix(".bin"), stem.with_suffix(".label"))
        np.testing.assert_array_equal(pcd.points, kitti.points)
        np.testing.assert_array_equal(pcd.classes, kitti.classes)
        again = synthetic_street.scan_street(
            pose=pose, azimuth_step=synthetic_street.SAMPLE_AZIMUTH_STEP, seed=k
        )  # the README's command
        np.testing.assert_allclose(pcd.points, again.xyzi, atol=1e-4)
        np.testing.assert_array_equal(pcd.classes, again.classes)
    assert math.isclose(synthetic_street.SAMPLE_AZIMUTH_STEP, math.radians(0.25))
