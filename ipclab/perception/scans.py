"""LiDAR file formats and the 20 SemanticKITTI learning classes ([Conventions: classes][conventions-classes]).

The DeepIPCv2 dataset stores each scan as a PCD file (fields ``x y z intensity``, float32) in the
sensor frame, with the PolarNet segmentation beside it as a ``.npy`` of learning classes 0..19
("lidseg"). SemanticKITTI stores scans as ``.bin`` (float32 x, y, z, remission) and raw labels as
``.label`` (uint32, semantic id in the low 16 bits, instance id in the high 16). Both file frames are
the sensor frame, x forward, y left, z up; everything ipclab computes is in the ego frame, x right,
y forward, z up ([Conventions: frames][conventions-frames]), and
[load_scan][ipclab.perception.scans.load_scan] converts.

Every reader checks what it reads: a truncated or corrupt file raises ``ValueError`` naming the file
and what was expected. Every writer is atomic (``ipclab._atomic``).

The learning classes themselves (names, colours, the raw-id maps) live in [ipclab.perception.classes][].
"""

from __future__ import annotations

import os
import struct
from dataclasses import dataclass
from pathlib import Path

import lzf  # the LZF codec of pypcd4 (package python-neo-lzf, a declared dependency)
import numpy as np
import pypcd4

from ipclab._atomic import atomic_write
from ipclab.perception.classes import (
    check_classes,
    raw_to_class,
)

PathLike = str | os.PathLike

PCD_FIELDS = ("x", "y", "z", "intensity")  # all float32
PCD_ENCODINGS = ("binary_compressed", "binary", "ascii")
KITTI_POINT_BYTES = 16  # float32 x, y, z, remission
LABEL_BYTES = 4  # uint32 per point


@dataclass(frozen=True)
class Scan:
    """One LiDAR scan in the ego frame.

    Attributes
    ----------
    points : ndarray, shape (N, 4), float32
        x right, y forward, z up [m], intensity (the file's value, unchanged).
    classes : ndarray, shape (N,), int64, or None
        Learning class 0..19 of each point, None when no labels were given.
    """

    points: np.ndarray
    classes: np.ndarray | None = None


# ----------------------------------------------------------------------------------------------- frames
def kitti_to_ego(points: np.ndarray) -> np.ndarray:
    """Sensor/KITTI frame (x forward, y left, z up) to ego frame (x right, y forward, z up).

    ``x_ego = -y_kitti``, ``y_ego = x_kitti``, ``z_ego = z_kitti``: a rotation of -90 deg about z.

    Parameters
    ----------
    points : ndarray, shape (N, >=3)
        Columns beyond the third (intensity, ...) are copied unchanged.

    Returns
    -------
    ndarray, shape (N, >=3), same dtype (a new array)
    """
    points = _check_xyz(points)
    out = points.copy()
    out[:, 0] = -points[:, 1]
    out[:, 1] = points[:, 0]
    return out


def ego_to_kitti(points: np.ndarray) -> np.ndarray:
    """Ego frame (x right, y forward, z up) to sensor/KITTI frame (x forward, y left, z up).

    The inverse of [kitti_to_ego][ipclab.perception.scans.kitti_to_ego]: ``x_kitti = y_ego``, ``y_kitti =
    -x_ego``.
    """
    points = _check_xyz(points)
    out = points.copy()
    out[:, 0] = points[:, 1]
    out[:, 1] = -points[:, 0]
    return out


def _check_xyz(points: np.ndarray) -> np.ndarray:
    points = np.asarray(points)
    if points.ndim != 2 or points.shape[1] < 3:
        raise ValueError(f"points must have shape (N, 3) or (N, 4), got {points.shape}")
    if points.dtype.kind not in "fiu":
        raise ValueError(f"points must be real numbers, got dtype {points.dtype}")
    return points


def _as_xyzi(points: np.ndarray) -> np.ndarray:
    """(N, 3) or (N, 4) -> contiguous (N, 4) float32, intensity 0 when missing."""
    points = _check_xyz(points)
    if points.shape[1] > 4:
        raise ValueError(f"points must have shape (N, 3) or (N, 4), got {points.shape}")
    out = np.zeros((len(points), 4), dtype=np.float32)
    out[:, : points.shape[1]] = points
    return out


# -------------------------------------------------------------------------------------------------- PCD
def read_pcd(path: PathLike) -> np.ndarray:
    """Read a PCD file (ascii, binary or binary_compressed) through pypcd4.

    Parameters
    ----------
    path : str or PathLike
        A PCD file with at least fields ``x y z``; ``intensity`` is read when present.

    Returns
    -------
    ndarray, shape (N, 4), float32
        x, y, z [m] in the file's (sensor) frame and intensity (0 when the file has none).
        Organised clouds (HEIGHT > 1) are flattened row by row; their NaN points are kept.
    """
    path = Path(path)
    with open(path, "rb") as handle:  # FileNotFoundError passes through as it is
        meta = _read_pcd_header(handle, path)
        handle.seek(0)
        try:
            cloud = pypcd4.PointCloud.from_fileobj(handle)
        except (ValueError, RuntimeError, struct.error, KeyError, IndexError, TypeError) as exc:
            layout = (
                "ascii"
                if meta.data is pypcd4.Encoding.ASCII
                else f"{meta.data.value}, {sum(meta.size)} bytes each"
            )
            raise ValueError(
                f"{path}: truncated or corrupt PCD data, header says {meta.points} points ({layout}): "
                f"{_reason(exc)}"
            ) from exc
    meta = cloud.metadata
    missing = [f for f in ("x", "y", "z") if f not in meta.fields]
    if missing:
        raise ValueError(f"{path}: PCD fields must include x y z, got {' '.join(meta.fields)}")
    if len(cloud.pc_data) != meta.points:
        raise ValueError(
            f"{path}: truncated PCD data, header says {meta.points} points, file holds {len(cloud.pc_data)}"
        )
    out = np.zeros((meta.points, 4), dtype=np.float32)
    for column, name in enumerate(PCD_FIELDS):
        if name in meta.fields:
            out[:, column] = cloud.pc_data[name]
    return out


def check_not_empty(points: np.ndarray, path: PathLike) -> np.ndarray:
    """Refuse a scan without points by its file's name; the one check every scan reader that trains,
    scores or labels calls.

    A valid PCD may hold 0 points (``read_pcd`` gives it, so that ``check-dataset`` can count and flag
    it), but no view, histogram or label can be made from it: DeepIPCv2's and the baselines' data sets
    ([load_scan][ipclab.perception.scans.load_scan]) and PolarNet's
    ([read_scan][ipclab.polarnet.segment.read_scan]) refuse it with this one message.

    Parameters
    ----------
    points : ndarray, shape (N, 4)
        The scan as read from ``path``.
    path : str or PathLike
        The file it was read from, named in the error.

    Returns
    -------
    ndarray, shape (N, 4)
        ``points`` itself, N >= 1.

    Raises
    ------
    ValueError
        ``<path>: the scan is empty: expected at least one point, got shape (0, 4)``.
    """
    if len(points) == 0:
        raise ValueError(f"{path}: the scan is empty: expected at least one point, got shape "
                         f"{tuple(points.shape)}")
    return points


def _read_pcd_header(handle, path: Path) -> pypcd4.MetaData:
    """Parse the header lines up to DATA (as pypcd4 does) so a broken header gets its own message."""
    lines: list[str] = []
    try:
        for raw in handle:
            line = raw.decode("utf-8").strip()
            if line and not line.startswith("#"):
                lines.append(line)
            if line.startswith("DATA") or len(lines) >= 10:
                break
        if not lines or not lines[-1].startswith("DATA"):
            raise ValueError("no DATA line")
        meta = pypcd4.MetaData.parse_header(lines)
        if not len(meta.fields) == len(meta.size) == len(meta.type) == len(meta.count):
            raise ValueError("FIELDS, SIZE, TYPE and COUNT must list the same number of entries")
        return meta
    except (ValueError, TypeError, KeyError, IndexError) as exc:
        raise ValueError(f"{path}: broken PCD header ({_reason(exc)})") from exc


def _reason(exc: Exception) -> str:
    """One line saying why a parser failed (pydantic errors list the header keys at fault)."""
    if hasattr(exc, "errors"):
        keys = sorted({str(e["loc"][0]).upper() for e in exc.errors() if e.get("loc")})
        return f"missing or invalid {', '.join(keys)}"
    text = str(exc).strip()
    return text.splitlines()[0].split("; ")[0] if text else type(exc).__name__


def write_pcd(path: PathLike, points: np.ndarray, compression: str = "binary_compressed") -> None:
    """Write points as a PCD file with fields ``x y z intensity`` (float32), atomically.

    Parameters
    ----------
    path : str or PathLike
    points : ndarray, shape (N, 3) or (N, 4)
        x, y, z [m] in the sensor frame, and intensity (written as 0 when missing).
    compression : {"binary_compressed", "binary", "ascii"}
        PCD ``DATA`` encoding. ascii keeps 10 decimals (pypcd4's format), so values round to 1e-10.
    """
    if compression not in PCD_ENCODINGS:
        raise ValueError(f"compression must be one of {', '.join(PCD_ENCODINGS)}, got {compression!r}")
    xyzi = _as_xyzi(points)
    cloud = pypcd4.PointCloud.from_points(xyzi, PCD_FIELDS, (np.float32,) * 4)
    encoding = pypcd4.Encoding(compression)
    with atomic_write(path, "wb") as handle:
        if encoding is pypcd4.Encoding.BINARY_COMPRESSED and len(xyzi):
            # pypcd4 silently falls back to plain binary when LZF does not shrink the data (noisy floats
            # often do not); write the compressed block ourselves so the file has the encoding asked for.
            raw = np.ascontiguousarray(xyzi.T).astype("<f4").tobytes()  # PCD stores it field by field
            packed = lzf.compress(raw, len(raw) + len(raw) // 16 + 64)
            handle.write(cloud.metadata.compose_header(data=encoding).encode())
            handle.write(struct.pack("<II", len(packed), len(raw)) + packed)
        else:
            cloud.save(handle, encoding=encoding)


# --------------------------------------------------------------------------------------- SemanticKITTI
def read_kitti_bin(path: PathLike) -> np.ndarray:
    """Read a SemanticKITTI/KITTI ``.bin`` scan.

    Returns
    -------
    ndarray, shape (N, 4), float32
        x, y, z [m] in the sensor frame (x forward, y left, z up), remission.
    """
    path = Path(path)
    data = path.read_bytes()
    if len(data) % KITTI_POINT_BYTES:
        raise ValueError(
            f"{path}: a .bin scan must hold a multiple of {KITTI_POINT_BYTES} bytes "
            f"(float32 x, y, z, remission), got {len(data)} bytes"
        )
    return np.frombuffer(data, dtype="<f4").reshape(-1, 4).astype(np.float32)


def write_kitti_bin(path: PathLike, points: np.ndarray) -> None:
    """Write points (N, 3) or (N, 4) in the sensor frame as a ``.bin`` scan, atomically."""
    xyzi = _as_xyzi(points).astype("<f4", copy=False)
    with atomic_write(path, "wb") as handle:
        handle.write(xyzi.tobytes())


def read_label(path: PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read a SemanticKITTI ``.label`` file.

    Returns
    -------
    semantic : ndarray, shape (N,), uint16
        Raw semantic ids (low 16 bits); map them with [raw_to_class][ipclab.perception.classes.raw_to_class].
    instance : ndarray, shape (N,), uint16
        Instance ids (high 16 bits).
    """
    path = Path(path)
    data = path.read_bytes()
    if len(data) % LABEL_BYTES:
        raise ValueError(f"{path}: a .label file must hold a multiple of 4 bytes (uint32), got {len(data)}")
    packed = np.frombuffer(data, dtype="<u4")
    return (packed & 0xFFFF).astype(np.uint16), (packed >> 16).astype(np.uint16)


def write_label(path: PathLike, semantic: np.ndarray, instance: np.ndarray | None = None) -> None:
    """Write raw semantic ids (and instance ids, default 0) as a ``.label`` file, atomically.

    Parameters
    ----------
    semantic, instance : array_like of int, shape (N,)
        Each must lie in 0..65535.
    """
    semantic = _check_uint16(semantic, "semantic")
    instance = np.zeros_like(semantic) if instance is None else _check_uint16(instance, "instance")
    if instance.shape != semantic.shape:
        raise ValueError(f"instance must have shape {semantic.shape} like semantic, got {instance.shape}")
    packed = (instance.astype("<u4") << 16) | semantic.astype("<u4")
    with atomic_write(path, "wb") as handle:
        handle.write(packed.tobytes())


def _check_uint16(values: np.ndarray, what: str) -> np.ndarray:
    values = np.asarray(values)
    if values.ndim != 1 or values.dtype.kind not in "iu":
        raise ValueError(f"{what} ids must be a 1-D integer array, got shape {values.shape} {values.dtype}")
    if values.size and (values.min() < 0 or values.max() > 0xFFFF):
        raise ValueError(f"{what} ids must lie in 0..65535, got {values.min()}..{values.max()}")
    return values.astype(np.uint16)


# ---------------------------------------------------------------------------------------------- lidseg
def read_lidseg(path: PathLike) -> np.ndarray:
    """Read a DeepIPCv2 ``lidseg`` ``.npy``: one learning class 0..19 per point.

    Returns
    -------
    ndarray, shape (N,), int64
        Checked: integers (or integral floats) in 0..19; shape (N,) or (N, 1).
    """
    path = Path(path)
    try:
        classes = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise
    except (ValueError, OSError, EOFError) as exc:
        raise ValueError(f"{path}: not a readable .npy array ({exc})") from exc
    if classes.ndim == 2 and classes.shape[1] == 1:
        classes = classes[:, 0]
    if classes.ndim != 1:
        raise ValueError(f"{path}: lidseg must be one class per point, shape (N,), got {classes.shape}")
    if classes.dtype.kind == "f" and np.all(np.isfinite(classes)) and np.all(classes == np.round(classes)):
        classes = classes.astype(np.int64)
    try:
        return check_classes(classes, "lidseg classes")
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


def write_lidseg(path: PathLike, classes: np.ndarray) -> None:
    """Write learning classes 0..19 as a lidseg ``.npy`` (stored as uint8 to keep files small), atomically."""
    classes = check_classes(np.asarray(classes), "classes")
    if classes.ndim != 1:
        raise ValueError(f"classes must have shape (N,), got {classes.shape}")
    with atomic_write(path, "wb") as handle:
        np.save(handle, classes.astype(np.uint8), allow_pickle=False)


# ---------------------------------------------------------------------------------------------- scans
SCAN_SUFFIXES = (".pcd", ".bin")
LABEL_SUFFIXES = (".label", ".npy")


def load_scan(path: PathLike, labels: PathLike | None = None) -> Scan:
    """Load a scan (PCD or ``.bin``) and optional labels into the ego frame.

    Parameters
    ----------
    path : str or PathLike
        ``.pcd`` (DeepIPCv2) or ``.bin`` (SemanticKITTI), sensor frame.
    labels : str or PathLike, optional
        ``.label`` (raw ids, mapped with ``LEARNING_MAP``) or ``.npy`` (lidseg classes 0..19).

    Returns
    -------
    Scan
        ``points`` (N, 4) float32 in the ego frame (x right, y forward, z up; intensity last) and
        ``classes`` (N,) int64 or None.

    Raises
    ------
    ValueError
        If a file is not readable, the scan holds no points
        ([check_not_empty][ipclab.perception.scans.check_not_empty]) or the labels are not one per point;
        every message names its file.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".pcd":
        points = read_pcd(path)
    elif suffix == ".bin":
        points = read_kitti_bin(path)
    else:
        raise ValueError(f"{path}: scan must be a .pcd or .bin file, got {suffix or 'no suffix'!r}")
    points = kitti_to_ego(check_not_empty(points, path))
    if labels is None:
        return Scan(points, None)
    labels = Path(labels)
    label_suffix = labels.suffix.lower()
    if label_suffix == ".label":
        classes = raw_to_class(read_label(labels)[0])
    elif label_suffix == ".npy":
        classes = read_lidseg(labels)
    else:
        raise ValueError(
            f"{labels}: labels must be a .label or .npy file, got {label_suffix or 'no suffix'!r}"
        )
    if len(classes) != len(points):
        raise ValueError(f"{labels}: {len(classes)} labels, expected {len(points)} (one per point of {path})")
    return Scan(points, classes)


def find_labels(path: PathLike) -> Path | None:
    """Find the labels that belong to a scan, or None.

    Looks, in order, for a sibling with the same stem (``scan.npy`` then ``scan.label`` beside a PCD, the
    other way round beside a ``.bin``), then the published
    layouts: DeepIPCv2 ``velodyne/lidar/F.pcd`` -> ``velodyne/lidseg/F.npy`` and SemanticKITTI
    ``velodyne/F.bin`` -> ``labels/F.label``.
    """
    path = Path(path)
    order = LABEL_SUFFIXES if path.suffix.lower() == ".bin" else LABEL_SUFFIXES[::-1]
    candidates = [path.with_suffix(s) for s in order]
    if path.parent.name == "lidar":
        candidates.append(path.parent.parent / "lidseg" / f"{path.stem}.npy")
    if path.parent.name == "velodyne":
        candidates.append(path.parent.parent / "labels" / f"{path.stem}.label")
    return next((c for c in candidates if c.is_file()), None)
