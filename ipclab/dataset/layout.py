"""The DeepIPCv2 dataset layout as published ([Conventions: layout][conventions-layout]), for reading and
writing alike.

```text
<root>/{train_routes,val_routes,test_routes}/<condition>/<route>/
    <route>_routepoint_list.yml      route_point: {latitude: [...], longitude: [...]}
    meta/<frame>.yml                 one mapping per frame
    velodyne/lidar/<frame>.pcd       fields x y z intensity (float32), sensor frame
    velodyne/lidseg/<frame>.npy      per-point learning class 0..19
    stereolabs/rgb/<frame>.png       camera, only for camera baselines
```

Conventions fixed here (the paper does not state them; ipclab's simulator writes them so):

- ``wit_EKF_rpy`` is roll, pitch, yaw in degrees; yaw is the vehicle heading counter-clockwise from north,
  the theta_ro of Eq. 12, so it feeds [ipclab.route.geodesy.gnss_to_local][] directly.
- ``whill_local_position_xyz`` is the wheel/IMU odometry position in metres in the odometry frame of the
  recording's first frame (x forward, y left, z up, as ROS odometry); ``whill_local_orientation_rpy`` is
  its roll, pitch, yaw in radians, yaw counter-clockwise from the odometry x axis.
- ``whill_LR_wheel_angular_velo`` is ``[w_l, w_r]`` in rad/s; ``whill_steering`` in [-1, 1], positive left;
  ``whill_throttle`` in [0, 1].
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from ipclab._atomic import atomic_write

SPLITS = ("train_routes", "val_routes", "test_routes")
TRAIN_CONDITIONS = ("noon", "evening", "night")
TEST_CONDITIONS = tuple(f"{c}{i}" for c in TRAIN_CONDITIONS for i in range(3))

META_KEYS = (
    "ublox_latitude",  # deg
    "ublox_longitude",  # deg
    "wit_EKF_rpy",  # [roll, pitch, yaw] deg, yaw = heading CCW from north
    "whill_local_position_xyz",  # [x, y, z] m, odometry frame
    "whill_local_orientation_rpy",  # [roll, pitch, yaw] rad, odometry frame
    "whill_steering",  # [-1, 1], positive = left
    "whill_throttle",  # [0, 1]
    "whill_LR_wheel_angular_velo",  # [w_l, w_r] rad/s
)
FRAME_DIGITS = 5  # frame names are zero-padded record indices: 00000, 00001, ...
YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml's where PyYAML has it: 10x faster
_FRAME_RE = re.compile(r"^\d+$")


def condition_group(condition: str) -> str:
    """Strip the recording index of a test condition: ``"noon2" -> "noon"``, ``"night" -> "night"``."""
    return condition.rstrip("0123456789")


def frame_name(index: int) -> str:
    """Zero-padded frame name for record index ``index`` (``7 -> "00007"``)."""
    if index < 0:
        raise ValueError(f"frame index must be >= 0, got {index}")
    return f"{index:0{FRAME_DIGITS}d}"


@dataclass(frozen=True)
class Recording:
    """One driven route under one condition: ``<root>/<split>/<condition>/<route>/``."""

    root: Path
    split: str
    condition: str
    route: str

    @property
    def path(self) -> Path:
        return Path(self.root) / self.split / self.condition / self.route

    @property
    def route_file(self) -> Path:
        return self.path / f"{self.route}_routepoint_list.yml"

    def meta_path(self, frame: str) -> Path:
        return self.path / "meta" / f"{frame}.yml"

    def pcd_path(self, frame: str) -> Path:
        return self.path / "velodyne" / "lidar" / f"{frame}.pcd"

    def lidseg_path(self, frame: str) -> Path:
        return self.path / "velodyne" / "lidseg" / f"{frame}.npy"

    def rgb_path(self, frame: str) -> Path:
        return self.path / "stereolabs" / "rgb" / f"{frame}.png"

    def frames(self) -> list[str]:
        """Frame names of this recording in record order, from ``meta/*.yml``."""
        meta_dir = self.path / "meta"
        if not meta_dir.is_dir():
            return []
        names = [p.stem for p in meta_dir.glob("*.yml") if _FRAME_RE.match(p.stem)]
        return sorted(names, key=int)

    def __str__(self) -> str:
        return f"{self.split}/{self.condition}/{self.route}"


def list_recordings(root: str | Path, splits: Iterable[str] = SPLITS,
                    cycles: str = "refuse") -> list[Recording]:
    """All recordings under ``root`` in a stable order (split, condition, route).

    Hidden folders are left out. A symbolic link among the folders this walks (a split, a condition or a
    route folder) that leads back to a folder holding it
    ([`is_symlink_cycle`][ipclab.dataset.layout.is_symlink_cycle], ``test_routes/night9 -> ../test_routes``)
    is refused: the data set is damaged, and every command that reads it says so in one line, as
    ``ipclab check-dataset`` does (a cycle deeper inside a recording is never walked by the readers).

    Parameters
    ----------
    root : str or Path
        Data set folder holding ``train_routes/``, ``val_routes/`` and/or ``test_routes/``.
    splits : iterable of str
        Which of ``SPLITS`` to list.
    cycles : {"refuse", "skip"}
        ``"refuse"``: a cycle is a ValueError naming the link. ``"skip"``: it is left out (for
        [check_dataset][ipclab.dataset.check.check_dataset], which reports every cycle itself).

    Raises
    ------
    FileNotFoundError
        If ``root`` is not a folder.
    ValueError
        If a split name is not one of ``SPLITS``, or a link among the walked folders is a cycle (with
        ``cycles="refuse"``), in the words of
        [symlink_cycle_message][ipclab.dataset.layout.symlink_cycle_message].
    """
    if cycles not in ("refuse", "skip"):
        raise ValueError(f"cycles must be 'refuse' or 'skip', got {cycles!r}")
    root = Path(root)
    if not root.is_dir():
        raise FileNotFoundError(f"dataset folder not found: {root}")

    def visible(path: Path) -> bool:  # a cycle is refused or skipped before is_dir() can follow it
        if path.name.startswith("."):
            return False
        if is_symlink_cycle(path):
            if cycles == "refuse":
                raise ValueError(symlink_cycle_message(path))
            return False
        return path.is_dir()

    recordings = []
    for split in splits:
        if split not in SPLITS:
            raise ValueError(f"split must be one of {SPLITS}, got {split!r}")
        split_dir = root / split
        if not visible(split_dir):
            continue
        for cond_dir in sorted(p for p in split_dir.iterdir() if visible(p)):
            for route_dir in sorted(p for p in cond_dir.iterdir() if visible(p)):
                recordings.append(Recording(root, split, cond_dir.name, route_dir.name))
    return recordings


def symlink_cycle_message(link: str | Path, root: str | Path | None = None) -> str:
    """The one line that names a symbolic link cycle: ``<link>: symbolic link cycle (-> <target>, back to a
    folder that holds it); not followed``, the link relative to ``root`` when given."""
    link = Path(link)
    name = link.relative_to(root).as_posix() if root is not None else str(link)
    return (f"{name}: symbolic link cycle (-> {os.readlink(link)}, back to a folder that holds it); "
            "not followed")


def is_symlink_cycle(path: str | Path) -> bool:
    """Whether ``path`` is a symbolic link that leads to itself or to a folder that holds it (a cycle).

    Such a link makes a folder tree infinite (``test_routes/noon1 -> .``); a link to a folder elsewhere,
    or a dangling one, is not a cycle.
    """
    path = Path(path)
    if not path.is_symlink():
        return False
    try:
        target = path.resolve(strict=True)
    except FileNotFoundError:
        return False  # dangling
    except (OSError, RuntimeError):  # a loop of links (RuntimeError before Python 3.13, ELOOP after)
        return True
    parent = path.parent.resolve()
    return target == parent or target in parent.parents


def read_route(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a ``<route>_routepoint_list.yml``.

    Returns
    -------
    lat, lon : ndarray, shape (M,)
        Route points in degrees, in driving order.
    """
    data = _read_yaml(path)
    try:
        points = data["route_point"]
        lat = np.asarray(points["latitude"], dtype=np.float64)
        lon = np.asarray(points["longitude"], dtype=np.float64)
    except (KeyError, TypeError) as exc:
        raise ValueError(f"{path}: expected route_point: {{latitude: [...], longitude: [...]}}") from exc
    except ValueError as exc:  # numpy's "could not convert string to float" names no file
        raise ValueError(f"{path}: route points must be numbers ({str(exc).splitlines()[0]})") from exc
    if lat.ndim != 1 or lat.shape != lon.shape or lat.size == 0:
        raise ValueError(f"{path}: latitude and longitude must be equal-length non-empty lists, "
                         f"got {lat.shape} and {lon.shape}")
    if not (np.all(np.isfinite(lat)) and np.all(np.isfinite(lon))):
        raise ValueError(f"{path}: route points must be finite")
    return lat, lon


def write_route(path: str | Path, lat: np.ndarray, lon: np.ndarray) -> None:
    """Write route points (degrees) as a ``<route>_routepoint_list.yml``, atomically."""
    doc = {"route_point": {"latitude": [float(v) for v in lat], "longitude": [float(v) for v in lon]}}
    with atomic_write(path, "w") as f:
        yaml.safe_dump(doc, f, sort_keys=False)


def read_meta(path: str | Path, required: Iterable[str] = META_KEYS) -> dict:
    """Read one frame's meta YAML and check that every key in ``required`` is there.

    Raises
    ------
    ValueError
        If the file is not a YAML mapping or a required key is missing.
    """
    data = _read_yaml(path)
    if not isinstance(data, Mapping):
        raise ValueError(f"{path}: expected a YAML mapping, got {type(data).__name__}")
    missing = [k for k in required if k not in data]
    if missing:
        raise ValueError(f"{path}: missing meta keys {missing}")
    return dict(data)


def write_meta(path: str | Path, meta: Mapping) -> None:
    """Write one frame's meta mapping as YAML, atomically. numpy values become plain Python."""
    with atomic_write(path, "w") as f:
        yaml.safe_dump({k: _plain(v) for k, v in meta.items()}, f, sort_keys=False)


def heading_from_meta(meta: Mapping) -> float:
    """Vehicle heading in radians, counter-clockwise from north, from ``wit_EKF_rpy`` (degrees)."""
    return math.radians(float(meta["wit_EKF_rpy"][2]))


def odometry_pose(meta: Mapping) -> tuple[np.ndarray, float]:
    """Odometry position (x, y) in metres and yaw in radians from one frame's meta."""
    xyz = meta["whill_local_position_xyz"]
    return np.array([float(xyz[0]), float(xyz[1])]), float(meta["whill_local_orientation_rpy"][2])


def odometry_to_ego(position: np.ndarray, yaw: float, future: np.ndarray) -> np.ndarray:
    """Express future odometry positions in the current ego frame (x right, y forward).

    Parameters
    ----------
    position : ndarray, shape (2,)
        Current odometry position [m] (x forward at the start of the recording, y left).
    yaw : float
        Current odometry yaw [rad], counter-clockwise from the odometry x axis.
    future : ndarray, shape (K, 2)
        Later odometry positions [m].

    Returns
    -------
    ndarray, shape (K, 2)
        The same points as (x right, y forward) metres from the vehicle now: the waypoint ground truth.
    """
    d = np.asarray(future, dtype=np.float64) - np.asarray(position, dtype=np.float64)
    c, s = math.cos(yaw), math.sin(yaw)
    forward = c * d[:, 0] + s * d[:, 1]
    left = -s * d[:, 0] + c * d[:, 1]
    return np.stack([-left, forward], axis=1)


SIMULATION_MANIFEST = Path(".ipclab") / "simulation.yml"  # written by ipclab simulate in the data set root
LABELS_ORACLE = "oracle"  # the lidseg files hold the simulator's exact classes (no segmenter in between)
SEGMENTER_MANIFEST = Path(".ipclab") / "segmenter.yml"  # written by ipclab segment beside its labels


def simulation_manifest(root: str | Path) -> dict | None:
    """What ``ipclab simulate`` was asked for when it wrote the data set at ``root`` (its
    ``.ipclab/simulation.yml``: preset, seed, options), or None for data it did not write.

    Raises
    ------
    ValueError
        If the manifest is not readable YAML.
    """
    path = Path(root) / SIMULATION_MANIFEST
    return _read_yaml(path) if path.is_file() else None


def sensor_settings(root: str | Path) -> dict:
    """The sensor settings a data set was recorded with, as a plain mapping stored in checkpoints.

    For an ``ipclab simulate`` output (it has ``.ipclab/simulation.yml``): ``source`` ``"ipclab simulate"``,
    the ``preset`` name, its ``azimuth_step_deg`` (the LiDAR's azimuth step [deg]), the simulation ``seed``
    and ``labels`` ``"oracle"`` (the recorded lidseg are the simulator's exact classes). For any other data
    (the paper's own recordings, for example): ``{"source": "external"}``, nothing assumed. When ``ipclab
    segment`` relabelled the data set (it wrote ``.ipclab/segmenter.yml``), ``labels`` is what that file
    says (``"polarnet"``) and ``segmenter`` names the checkpoint and its SHA-256.

    Raises
    ------
    ValueError
        If a manifest exists but is not readable YAML of the expected form.
    """
    path = Path(root) / SIMULATION_MANIFEST
    settings: dict = {"source": "external"}
    data = simulation_manifest(root)
    if data is not None:
        preset = data.get("preset") if isinstance(data, dict) else None
        if not isinstance(preset, dict) or "azimuth_step_deg" not in preset:
            raise ValueError(f"{path}: expected a simulation manifest with a preset mapping, got "
                             f"{data!r:.80}")
        settings = {"source": "ipclab simulate", "preset": str(preset.get("name")),
                    "azimuth_step_deg": float(preset["azimuth_step_deg"]), "seed": int(data.get("seed", 0)),
                    "labels": LABELS_ORACLE}
    segmented = Path(root) / SEGMENTER_MANIFEST
    if segmented.is_file():
        doc = _read_yaml(segmented)
        if not isinstance(doc, dict) or not isinstance(doc.get("labels"), str):
            raise ValueError(f"{segmented}: expected a segmenter manifest with a 'labels' name, got "
                             f"{doc!r:.80}")
        settings["labels"] = doc["labels"]
        settings["segmenter"] = {"checkpoint": doc.get("checkpoint"), "sha256": doc.get("checkpoint_sha256")}
    return settings


def _read_yaml(path: str | Path):
    path = Path(path)
    try:
        with open(path) as f:
            return yaml.load(f, Loader=YAML_LOADER)
    except FileNotFoundError:
        raise
    except yaml.YAMLError as exc:
        raise ValueError(f"{path}: not valid YAML ({str(exc).splitlines()[0]})") from exc
    except UnicodeDecodeError as exc:  # a ValueError whose message does not name the file
        raise ValueError(f"{path}: not valid YAML, expected UTF-8 text ({exc.reason} at byte {exc.start})") \
            from exc


def _plain(value):
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()]
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value
