"""Validate a data set in the published DeepIPCv2 layout ([Conventions: layout][conventions-layout]), ours or
the paper's.

A training run that meets a broken frame half way through an epoch wastes hours; this module finds every such
frame first. [check_dataset][ipclab.dataset.check.check_dataset] walks
``<root>/{train,val,test}_routes/<condition>/<route>/`` and reports, one line each:

- a missing or unreadable ``<route>_routepoint_list.yml``, or one with fewer than two route points (the
  route tracker steers towards the next two, rp1 and rp2);
- a condition folder that the split does not use (noon/evening/night for train and val, noon0..night2 for
  test), or one that holds no route folder;
- a symbolic link anywhere under the root that leads back to a folder holding it (a cycle): one line per
  link, which is then not followed (every command that lists recordings refuses such a data set in the same
  words, [list_recordings][ipclab.dataset.layout.list_recordings]);
- a recording with no frames, or frame numbers that skip (waypoint labels are taken 4, 8, 12 frames ahead);
- frames present in one of ``meta/``, ``velodyne/lidar/``, ``velodyne/lidseg/`` (and ``velodyne/labels/``
  when there is one) but missing from another (except meta-only frames at the end of a recording, within the
  last 12: they only supply future poses for the waypoint ground truth and are never scored);
- a meta YAML that does not parse, misses one of ``ipclab.dataset.layout.META_KEYS`` or holds a value of the
  wrong shape or range;
- a scan that does not read, or is empty;
- a lidseg (or ``.label``) file that does not read, holds classes outside 0..19, or whose length differs from
  its scan's point count.

Hidden files (a leftover ``.tmp`` of an interrupted atomic write, the simulator's ``.ipclab`` folder) are
ignored.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

from ipclab.dataset.layout import (
    META_KEYS,
    SPLITS,
    TEST_CONDITIONS,
    TRAIN_CONDITIONS,
    Recording,
    is_symlink_cycle,
    list_recordings,
    read_meta,
    read_route,
    symlink_cycle_message,
)
from ipclab.perception import scans

SPLIT_CONDITIONS = {"train_routes": TRAIN_CONDITIONS, "val_routes": TRAIN_CONDITIONS,
                    "test_routes": TEST_CONDITIONS}
# Meta key -> (length of the list, or 0 for a scalar; lower bound; upper bound) of each published value.
META_SHAPES = {
    "ublox_latitude": (0, -90.0, 90.0),  # [deg]
    "ublox_longitude": (0, -180.0, 180.0),  # [deg]
    "wit_EKF_rpy": (3, -360.0, 360.0),  # [deg]
    "whill_local_position_xyz": (3, -math.inf, math.inf),  # [m]
    "whill_local_orientation_rpy": (3, -2 * math.pi, 2 * math.pi),  # [rad]
    "whill_steering": (0, -1.0, 1.0),  # [-]
    "whill_throttle": (0, 0.0, 1.0),  # [-]
    "whill_LR_wheel_angular_velo": (2, -math.inf, math.inf),  # [rad/s]
}
FOLDERS = {  # stream name -> (folder below the recording, file suffix)
    "meta": ("meta", ".yml"),
    "scan": ("velodyne/lidar", ".pcd"),
    "lidseg": ("velodyne/lidseg", ".npy"),
    "label": ("velodyne/labels", ".label"),
}
MIN_ROUTE_POINTS = 2  # rp1 and rp2: the route tracker needs a next point and the one after it
# [frames] last frames that may hold meta only (ipclab.dataset.driving.WAYPOINT_OFFSETS)
FUTURE_ONLY_FRAMES = 12


@dataclass
class DatasetReport:
    """What [check_dataset][ipclab.dataset.check.check_dataset] found.

    Attributes
    ----------
    root : Path
    problems : list of str
        One line per problem, ``<split>/<condition>/<route>: <what>``.
    recordings : int
        Recordings found.
    frames : dict str -> int
        Meta frames per split.
    """

    root: Path
    problems: list[str] = field(default_factory=list)
    recordings: int = 0
    frames: dict[str, int] = field(default_factory=lambda: dict.fromkeys(SPLITS, 0))

    @property
    def ok(self) -> bool:
        """True when no problem was found."""
        return not self.problems

    def summary(self) -> str:
        """One line: ``<root>: 18 recordings, frames train_routes 0, val_routes 0, test_routes 720``."""
        per_split = ", ".join(f"{split} {n}" for split, n in self.frames.items())
        state = "ok" if self.ok else f"{len(self.problems)} problem(s)"
        return f"{self.root}: {state}; {self.recordings} recordings; frames {per_split}"


def check_meta(meta: Mapping) -> list[str]:
    """Problems with the published values of one frame's meta mapping (shape, finiteness, range).

    Parameters
    ----------
    meta : mapping
        One frame's meta YAML.

    Returns
    -------
    list of str
        One message per bad or missing key; empty when the frame is good.
    """
    problems = []
    for key in META_KEYS:
        if key not in meta:
            problems.append(f"missing meta key {key!r}")
            continue
        length, low, high = META_SHAPES[key]
        value = meta[key]
        try:
            array = np.asarray(value, dtype=np.float64)
        except (TypeError, ValueError):
            problems.append(f"meta key {key!r} must be numeric, got {value!r}")
            continue
        expected = () if length == 0 else (length,)
        if array.shape != expected:
            what = "a number" if length == 0 else f"a list of {length} numbers"
            problems.append(f"meta key {key!r} must be {what}, got {value!r}")
        elif not np.all(np.isfinite(array)):
            problems.append(f"meta key {key!r} must be finite, got {value!r}")
        elif np.any(array < low) or np.any(array > high):
            problems.append(f"meta key {key!r} must lie in [{low}, {high}], got {value!r}")
    return problems


def _stems(folder: Path, suffix: str) -> tuple[set[str], list[str]]:
    """Frame names in ``folder`` with ``suffix``, and the names of unexpected visible files."""
    if not folder.is_dir() or is_symlink_cycle(folder):  # a cycle is reported once by check_dataset
        return set(), []
    frames, odd = set(), []
    for p in folder.iterdir():
        if p.name.startswith("."):
            continue
        if p.is_file() and p.suffix == suffix and p.stem.isdigit():
            frames.add(p.stem)
        else:
            odd.append(p.name)
    return frames, sorted(odd)


def _frame_list(names: Iterable[str], limit: int = 5) -> str:
    names = sorted(names, key=int)
    shown = ", ".join(names[:limit])
    return shown + (f" and {len(names) - limit} more" if len(names) > limit else "")


def check_recording(recording: Recording, read_scans: bool = True, progress: tqdm | None = None
                    ) -> tuple[list[str], int]:
    """Check one recording folder.

    Parameters
    ----------
    recording : Recording
    read_scans : bool
        Also read every scan and label file (slow on the full data set: about 58,600 scans); without it
        only names, meta files and the route file are checked.
    progress : tqdm, optional
        Advanced by one per frame.

    Returns
    -------
    problems : list of str
        Lines prefixed with the recording (``test_routes/noon0/route_00: ...``).
    frames : int
        Number of meta frames.
    """
    base = recording.path
    tag = str(recording)
    problems: list[str] = []

    def add(message: str) -> None:
        problems.append(f"{tag}: {message}")

    allowed = SPLIT_CONDITIONS.get(recording.split, ())
    if recording.condition not in allowed:
        add(f"condition {recording.condition!r} is not one of {', '.join(allowed)} used by {recording.split}")
    if not recording.route_file.is_file():
        add(f"missing route file {recording.route_file.name}")
    else:
        try:
            lat, _ = read_route(recording.route_file)
            if len(lat) < MIN_ROUTE_POINTS:
                add(f"route file {recording.route_file.name} has {len(lat)} point(s), expected at least "
                    f"{MIN_ROUTE_POINTS} (the route tracker steers towards the next two)")
        except (ValueError, OSError) as exc:
            add(f"unreadable route file: {_reason(exc)}")

    streams, cycles = {}, set()
    for name, (sub, suffix) in FOLDERS.items():
        frames, odd = _stems(base / sub, suffix)
        streams[name] = frames
        if any(is_symlink_cycle(base / part) for part in _prefixes(sub)):
            cycles.add(name)  # reported once as a cycle; its frames are not counted as missing
        for other in odd:
            add(f"unexpected file {sub}/{other}")
    has_labels = (base / FOLDERS["label"][0]).is_dir() and "label" not in cycles
    meta = streams["meta"]
    if not meta:
        add("no frames (meta/ has no <frame>.yml)")
    else:
        numbers = {int(f) for f in meta}
        gaps = sorted(set(range(max(numbers) + 1)) - numbers)
        if gaps:
            add(f"frame numbers are not contiguous from 0 (missing {_frame_list(map(str, gaps))})")
    scanless = _future_only(meta, streams)
    for name in ("scan", "lidseg") + (("label",) if has_labels else ()):
        if name in cycles:
            continue
        sub = FOLDERS[name][0]
        missing = meta - streams[name] - scanless
        if missing:
            add(f"{len(missing)} frame(s) without {sub}: {_frame_list(missing)}")
        if streams[name] - meta:
            extra = streams[name] - meta
            add(f"{len(extra)} extra frame(s) in {sub} without meta: {_frame_list(extra)}")

    for frame in sorted(meta, key=int):
        try:
            for message in check_meta(read_meta(recording.meta_path(frame), required=())):
                add(f"frame {frame}: {message}")
        except (ValueError, OSError) as exc:
            add(f"frame {frame}: unreadable meta: {_reason(exc)}")
        if read_scans:
            for message in _check_scan_files(base, frame, streams, has_labels):
                add(f"frame {frame}: {message}")
        if progress is not None:
            progress.update(1)
    return problems, len(meta)


def _future_only(meta: set, streams: Mapping[str, set]) -> set:
    """Frames among a recording's last ``FUTURE_ONLY_FRAMES`` with meta and no scan files at all.

    Such a frame only supplies the poses of earlier frames' waypoint ground truth (4, 8, 12 frames ahead) and
    is never a sample itself; the bundled test split writes them so (``data_samples/README.md``).
    """
    have = streams["scan"] | streams["lidseg"] | streams["label"]
    out = set()
    for frame in sorted(meta, key=int, reverse=True)[:FUTURE_ONLY_FRAMES]:  # the trailing frames without any
        if frame in have:
            break
        out.add(frame)
    return out


def _check_scan_files(base: Path, frame: str, streams: Mapping[str, set], has_labels: bool) -> list[str]:
    """Problems with one frame's scan and its labels."""
    problems = []
    n_points = None
    if frame in streams["scan"]:
        try:
            n_points = len(scans.read_pcd(base / FOLDERS["scan"][0] / f"{frame}.pcd"))
            if n_points == 0:
                problems.append("scan has no points")
        except (ValueError, OSError) as exc:
            problems.append(f"unreadable scan: {_reason(exc)}")
    readers = {"lidseg": scans.read_lidseg, "label": lambda p: scans.read_label(p)[0]}
    for name in ("lidseg", "label"):
        if frame not in streams[name] or (name == "label" and not has_labels):
            continue
        sub, suffix = FOLDERS[name]
        try:
            values = readers[name](base / sub / f"{frame}{suffix}")
        except (ValueError, OSError) as exc:
            problems.append(f"unreadable {name}: {_reason(exc)}")
            continue
        if n_points is not None and len(values) != n_points:
            problems.append(f"{name} has {len(values)} entries, the scan has {n_points} points")
    return problems


def _prefixes(sub: str) -> list[str]:
    """``"velodyne/lidar"`` -> ``["velodyne", "velodyne/lidar"]``."""
    parts = sub.split("/")
    return ["/".join(parts[: i + 1]) for i in range(len(parts))]


def symlink_cycles(root: str | Path) -> list[Path]:
    """Every symbolic link under ``root`` that leads back to a folder holding it, each once.

    Visible folders are walked, following links that are not cycles (a folder reached twice is walked
    once); hidden ones (caches, simulator bookkeeping) are skipped.

    Returns
    -------
    list of Path
        The links, as paths below ``root``, in walk order.
    """
    root = Path(root)
    found, walked = [], set()

    def walk(folder: Path) -> None:
        real = folder.resolve()
        if real in walked:
            return
        walked.add(real)
        try:
            entries = sorted(folder.iterdir())
        except OSError:
            return  # unreadable folders are reported by the checks that read them
        for entry in entries:
            if entry.name.startswith("."):
                continue
            if is_symlink_cycle(entry):
                found.append(entry)
            elif entry.is_dir():
                walk(entry)

    if root.is_dir():
        walk(root)
    return found


def _reason(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


def check_dataset(root: str | Path, read_scans: bool = True, progress: bool = False) -> DatasetReport:
    """Check every recording under ``root``.

    Parameters
    ----------
    root : str or Path
        Data set folder holding ``train_routes/``, ``val_routes/`` and/or ``test_routes/``.
    read_scans : bool
        Read every scan and label file (see [check_recording][ipclab.dataset.check.check_recording]).
    progress : bool
        Show a tqdm bar over frames.

    Returns
    -------
    DatasetReport

    Raises
    ------
    FileNotFoundError
        If ``root`` is not a folder.
    """
    root = Path(root)
    report = DatasetReport(root)
    recordings = list_recordings(root, cycles="skip")  # each cycle is reported below, once
    report.recordings = len(recordings)
    for link in symlink_cycles(root):
        report.problems.append(symlink_cycle_message(link, root))
    if not recordings:
        report.problems.append(f"{root}: no recordings found (expected {'/, '.join(SPLITS)}/ with "
                               "<condition>/<route>/ folders)")
        return report
    for split in SPLITS:
        for stray in sorted((root / split).glob("*")) if (root / split).is_dir() else []:
            if stray.name.startswith(".") or is_symlink_cycle(stray):
                continue
            if stray.is_file():
                report.problems.append(f"{split}: unexpected file {stray.name}")
            elif stray.is_dir() and not any(p.is_dir() and not p.name.startswith(".")
                                            and not is_symlink_cycle(p) for p in stray.iterdir()):
                report.problems.append(f"{split}/{stray.name}: empty condition folder (expected <route>/ "
                                       "folders in it)")
    total = sum(len(_stems(r.path / "meta", ".yml")[0]) for r in recordings)
    with tqdm(total=total, desc="check-dataset", unit="frame", disable=not progress) as bar:
        for recording in recordings:
            problems, frames = check_recording(recording, read_scans=read_scans, progress=bar)
            report.problems.extend(problems)
            report.frames[recording.split] += frames
    return report
