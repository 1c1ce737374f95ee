"""Training samples from the published DeepIPCv2 layout (paper Sec. III-B;
[Conventions: layout][conventions-layout]).

One sample per recorded frame, built exactly as the paper describes its data:

- the two views, front (C, 64, 512) and BEV (C, 128, 256), projected from the PCD scan (sensor frame,
  converted to ego) and its per-point classes by [ipclab.perception.projection][] (Eq. 1-6); the classes are
  the recorded lidseg file's (``segmenter="oracle"``) or, as the paper's system draws them, PolarNet's
  prediction for the scan (``segmenter=`` a checkpoint; [ipclab.dataset.labels][]);
- rp1 and rp2, the next two route points in the ego frame, from [ipclab.route.route_points.RouteTracker][]
  driven in record order with the recorded GNSS fix and IMU heading (Eq. 10-12), and the command of Algorithm
  1;
- waypoint ground truth: the odometry position 4, 8 and 12 frames later (1, 2 and 3 s at 4 Hz) expressed in
  the current ego frame; frames with fewer than 12 frames after them are skipped and counted;
- steering, throttle and wheel speeds as recorded.

What a sample is ([Sample][ipclab.dataset.driving.Sample], the waypoint ground truth of
[waypoint_targets][ipclab.dataset.driving.waypoint_targets]) is defined at the top of this module; a toy data
set for tests and notebooks is written by [ipclab.dataset.synthetic][].

Projections are cached on disk, one ``.npz`` per frame and view, under a folder named by a hash of the
projection config, the input set and a format version (and, with PolarNet labels, the SHA-256 of the
segmenter's checkpoint), so a changed config or segmenter gets its own cache. A view is stored as what it is:
its 0/1 class channels as packed bits in (row, column, channel) order, its log-depth channel as the float32
values of its filled pixels and a bit mask of where they are (the same values bit for bit, 10 to 30 times
smaller than the float32 array, and read without inflating anything).
[DrivingDataset.batch][ipclab.dataset.driving.DrivingDataset.batch] unpacks a whole batch at once into
channels-last memory, the layout the network's convolutions run in; one item (``dataset[i]``) comes back as an
NCHW float32 tensor as always. Each
file name carries a stamp of its source files' content (SHA-256 of their bytes, taken once when the dataset
is built), so a changed scan or label file is projected again, whatever its size and modification time.
Files are written atomically; an interrupted build keeps the finished frames and resumes. The
per-recording index (route points, ground truth) is cached the same way, keyed by the route and meta files'
content.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import Dataset
from tqdm.auto import tqdm

import ipclab
from ipclab._atomic import atomic_write
from ipclab.dataset.labels import resolve_labels
from ipclab.dataset.layout import (
    SPLITS,
    Recording,
    heading_from_meta,
    list_recordings,
    odometry_pose,
    odometry_to_ego,
    read_meta,
    read_route,
)
from ipclab.perception.projection import (
    DEPTH_CHANNEL,
    INPUT_SETS,
    VIEWS,
    ProjectionConfig,
    project_bev,
    project_front,
    project_views,
)
from ipclab.perception.scans import load_scan
from ipclab.route.route_points import REACH_RADIUS, RouteTracker, route_command

WAYPOINT_OFFSETS = (4, 8, 12)  # frames ahead of the current one: 1, 2, 3 s at the 4 Hz record rate
_SPLIT_ALIASES = {"train": "train_routes", "val": "val_routes", "test": "test_routes"}


@dataclass(frozen=True)
class Sample:
    """Where one sample comes from: its recording, frame name and position in record order."""

    recording: Recording
    frame: str
    position: int  # index of the frame in the recording's record order


@dataclass
class _RecordingIndex:
    """Per-recording arrays for the frames that have three future poses (n = frames - 12)."""

    frames: list[str]
    rp1: np.ndarray  # (n, 2) m, ego
    rp2: np.ndarray  # (n, 2) m, ego
    command: np.ndarray  # (n,) int64, 0 straight, 1 left, 2 right
    waypoints: np.ndarray  # (n, 3, 2) m, ego
    wheels: np.ndarray  # (n, 2) rad/s
    steering: np.ndarray  # (n,)
    throttle: np.ndarray  # (n,)
    skipped: int


def resolve_split(split: str) -> str:
    """Map ``"train"``/``"val"``/``"test"`` (or the folder names) to the layout's split folder name."""
    name = _SPLIT_ALIASES.get(split, split)
    if name not in SPLITS:
        raise ValueError(f"split must be one of {tuple(_SPLIT_ALIASES)} or {SPLITS}, got {split!r}")
    return name


def waypoint_targets(
    positions: np.ndarray, yaws: np.ndarray, offsets: tuple[int, ...] = WAYPOINT_OFFSETS
) -> np.ndarray:
    """Waypoint ground truth of every frame that has all future poses (paper Sec. III-B).

    Parameters
    ----------
    positions : ndarray, shape (T, 2)
        Odometry positions [m] in record order (``whill_local_position_xyz`` x, y).
    yaws : ndarray, shape (T,)
        Odometry yaw [rad], counter-clockwise.
    offsets : tuple of int
        Frames ahead of the current frame, ascending (default 4, 8, 12: 1, 2, 3 s at 4 Hz).

    Returns
    -------
    ndarray, shape (T - max(offsets), K, 2)
        Future positions in each frame's ego frame (x right, y forward) [m]; the last ``max(offsets)``
        frames have no complete target and are left out.
    """
    positions = np.asarray(positions, dtype=np.float64)
    yaws = np.asarray(yaws, dtype=np.float64)
    if positions.ndim != 2 or positions.shape[1] != 2 or yaws.shape != positions.shape[:1]:
        raise ValueError(
            f"positions must have shape (T, 2) and yaws (T,), got {positions.shape} and {yaws.shape}"
        )
    horizon = max(offsets)
    n = max(positions.shape[0] - horizon, 0)
    steps = np.asarray(offsets)
    out = np.empty((n, len(offsets), 2))
    for t in range(n):  # a loop over frames, not points: odometry_to_ego is the one home of the maths
        out[t] = odometry_to_ego(positions[t], yaws[t], positions[t + steps])
    return out


CACHE_VERSION = 3  # bump when the cached file format or the index computation changes (so does a release)
# 3: views as packed class bits and the float32 depths of the filled pixels (1: compressed float32 arrays)


def _stamp(paths: Iterable[Path]) -> str:
    """Short SHA-256 of the names, sizes and bytes of files: it changes whenever their content does.

    Raises
    ------
    FileNotFoundError
        Naming the first file that is missing.
    """
    h = hashlib.sha256()
    for p in paths:
        content = Path(p).read_bytes()
        h.update(f"{Path(p).name}:{len(content)};".encode())
        h.update(content)
    return h.hexdigest()[:16]


def _config_hash(payload: dict) -> str:
    return hashlib.sha1(json.dumps(payload, sort_keys=True, default=repr).encode()).hexdigest()[:16]


def _vector(meta: dict, key: str, size: int, where: Path) -> np.ndarray:
    try:
        value = np.asarray(meta[key], dtype=np.float64).reshape(-1)
    except (ValueError, TypeError):  # "could not convert string to float": numpy names no file
        value = np.zeros(0)
    if value.size < size or not np.all(np.isfinite(value[:size])):
        raise ValueError(f"{where}: {key} must hold {size} finite numbers, got {meta[key]!r}")
    return value[:size]


def index_recording(recording: Recording, reach_radius: float = REACH_RADIUS,
                    offsets: tuple[int, ...] = WAYPOINT_OFFSETS) -> _RecordingIndex:
    """Read one recording's route and meta files and compute every sample's inputs and targets.

    The route tracker is driven through *all* frames in record order (as the vehicle would have seen
    them), so rp1/rp2 of a frame depend on the route points reached before it. ``offsets`` are the frames
    ahead of each waypoint target ([waypoint_targets][ipclab.dataset.driving.waypoint_targets]; the baselines
    use 4, 8, 12 and 16); the last ``max(offsets)`` frames have no sample.
    """
    frames = recording.frames()
    if not frames:
        raise ValueError(f"{recording.path}: no frames in meta/ (expected meta/<frame>.yml files)")
    lat_r, lon_r = read_route(recording.route_file)
    tracker = RouteTracker(lat_r, lon_r, reach_radius=reach_radius)
    n_all = len(frames)
    rp = np.zeros((n_all, 2, 2))
    pos, yaw = np.zeros((n_all, 2)), np.zeros(n_all)
    wheels, controls = np.zeros((n_all, 2)), np.zeros((n_all, 2))
    for i, frame in enumerate(frames):
        where = recording.meta_path(frame)
        meta = read_meta(where)
        lat, lon = _vector(meta, "ublox_latitude", 1, where)[0], _vector(meta, "ublox_longitude", 1, where)[0]
        _vector(meta, "wit_EKF_rpy", 3, where)
        _vector(meta, "whill_local_position_xyz", 2, where)
        _vector(meta, "whill_local_orientation_rpy", 3, where)
        rp1, rp2 = tracker.update(lat, lon, heading_from_meta(meta))
        rp[i] = rp1, rp2
        pos[i], yaw[i] = odometry_pose(meta)
        wheels[i] = _vector(meta, "whill_LR_wheel_angular_velo", 2, where)
        controls[i] = (_vector(meta, "whill_steering", 1, where)[0],
                       _vector(meta, "whill_throttle", 1, where)[0])
    waypoints = waypoint_targets(pos, yaw, offsets)
    n = waypoints.shape[0]
    command = np.array([route_command(rp[i, 0], rp[i, 1]) for i in range(n)], dtype=np.int64)
    return _RecordingIndex(frames[:n], rp[:n, 0], rp[:n, 1], command, waypoints, wheels[:n], controls[:n, 0],
                           controls[:n, 1], skipped=n_all - n)


def _class_channels(inputs: str) -> int:
    """How many leading 0/1 class channels a view of ``inputs`` has (the rest is the log-depth channel)."""
    return 0 if inputs == "dep" else DEPTH_CHANNEL


def _pack_view(view: np.ndarray, inputs: str, where: str) -> dict[str, np.ndarray]:
    """A (C, H, W) float32 view as stored: class bits packed in (H, W, C) order; the depth channel as the
    packed mask of its non-zero pixels and their float32 values in row-major order."""
    k = _class_channels(inputs)
    out = {"shape": np.asarray(view.shape, dtype=np.int64)}
    if k:
        classes = view[:k]
        bits = classes != 0
        if not np.array_equal(classes, bits):
            raise ValueError(f"{where}: class channels must hold only 0 and 1 to be packed as bits")
        out["bits"] = np.packbits(bits.transpose(1, 2, 0), axis=None)
    if view.shape[0] > k:
        depth = np.asarray(view[k], dtype=np.float32)
        filled = depth != 0
        out["depth_mask"], out["depth"] = np.packbits(filled, axis=None), depth[filled]
    return out


def _unpack_views(stored: list[dict[str, np.ndarray]], inputs: str) -> torch.Tensor:
    """Stored views of one shape (C, H, W) -> a float32 (B, C, H, W) batch in channels-last memory."""
    c, h, w = (int(v) for v in stored[0]["shape"])
    k = _class_channels(inputs)
    out = torch.empty((len(stored), h, w, c), dtype=torch.float32)  # NHWC, returned as an NCHW view
    if k:
        bits = np.unpackbits(np.stack([z["bits"] for z in stored]), axis=1, count=h * w * k)
        out[..., :k] = torch.from_numpy(bits).view(len(stored), h, w, k)
    if c > k:
        depth = np.zeros((len(stored), h * w), dtype=np.float32)
        for row, z in zip(depth, stored):
            row[np.unpackbits(z["depth_mask"], count=h * w).view(bool)] = z["depth"]
        out[..., k] = torch.from_numpy(depth).view(len(stored), h, w)
    return out.permute(0, 3, 1, 2)


class DrivingDataset(Dataset):
    """PyTorch dataset of DeepIPCv2 samples over one split of the published layout
    ([Conventions: layout][conventions-layout]).

    Parameters
    ----------
    root : str or Path
        Dataset root holding ``train_routes/``, ``val_routes/``, ``test_routes/``.
    split : {"train", "val", "test"} or a split folder name
        Which split to read.
    inputs : {"seg", "dep", "segdep"}
        Projection channels (20 classes, 1 log depth, or both;
        [Conventions: projections][conventions-projections]).
    views : {"front", "bev", "both"}
        Which views each item carries; the other view's key is absent from the item.
    projection : ProjectionConfig, optional
        Projection geometry; the paper's defaults when ``None``.
    cache_dir : str or Path, optional
        Where projections and indexes are cached; ``<root>/.ipclab_cache`` when ``None``.
    cache : bool
        ``False`` projects every item on access and caches nothing (slow; for quick looks).
    conditions : iterable of str, optional
        Keep only these condition folders (e.g. ``("noon0", "noon1")``).
    progress : bool
        Show tqdm bars while indexing, labelling and projecting.
    segmenter : str, Path, Segmenter or Labels
        Where the per-point classes come from ([resolve_labels][ipclab.dataset.labels.resolve_labels]):
        ``"oracle"`` (default) reads ``velodyne/lidseg``; a PolarNet checkpoint labels every ``.pcd`` itself
        (on the CPU), so the lidseg files are not needed.

    Attributes
    ----------
    samples : list of Sample
        One per item, in record order within each recording.
    skipped : int
        Frames left out because fewer than 12 frames follow them in their recording.
    built : int
        View files projected while constructing this object (0 when the cache was complete).
    labels : Labels
        The resolved ``segmenter`` ([Labels][ipclab.dataset.labels.Labels]).

    Items are dicts of tensors: ``front`` (C, 64, 512) and/or ``bev`` (C, 128, 256) float32; ``rp1``, ``rp2``
    (2,) m; ``wheels`` (2,) rad/s; ``command`` int64 (0 straight, 1 left, 2 right); ``waypoints`` (3, 2) m;
    ``steering``, ``throttle`` float32 scalars; ``index`` int64 (position in ``samples``).
    """

    def __init__(self, root: str | Path, split: str = "train", inputs: str = "seg", views: str = "both",
                 projection: ProjectionConfig | None = None, cache_dir: str | Path | None = None,
                 cache: bool = True, conditions: Iterable[str] | None = None, progress: bool = True,
                 segmenter=None) -> None:
        if inputs not in INPUT_SETS:
            raise ValueError(f"inputs must be one of {INPUT_SETS}, got {inputs!r}")
        if views not in VIEWS:
            raise ValueError(f"views must be one of {VIEWS}, got {views!r}")
        self.root = Path(root)
        self.split = resolve_split(split)
        self.inputs, self.views = inputs, views
        self.projection = projection if projection is not None else ProjectionConfig()
        self.labels = resolve_labels(segmenter)
        self.view_names = ("front", "bev") if views == "both" else (views,)
        self.cache = cache
        self.cache_dir = Path(cache_dir) if cache_dir is not None else self.root / ".ipclab_cache"
        self.progress = progress
        recordings = list_recordings(self.root, [self.split])
        if conditions is not None:
            wanted = set(conditions)
            recordings = [r for r in recordings if r.condition in wanted]
        if not recordings:
            raise ValueError(f"no recordings under {self.root / self.split}"
                             + (f" for conditions {sorted(wanted)}" if conditions is not None else "")
                             + " (expected <split>/<condition>/<route>/meta/*.yml)")
        self.recordings = recordings
        parts = [self._load_index(r)
                 for r in tqdm(recordings, desc=f"indexing {self.split}", disable=not progress, leave=False)]
        self.samples = [Sample(r, f, i) for r, p in zip(recordings, parts) for i, f in enumerate(p.frames)]
        if not self.samples:
            raise ValueError(f"{self.root / self.split}: every recording is shorter than "
                             f"{max(WAYPOINT_OFFSETS) + 1} frames, so no sample has waypoint ground truth")
        self.skipped = sum(p.skipped for p in parts)
        cat = {k: np.concatenate([getattr(p, k) for p in parts])
               for k in ("rp1", "rp2", "command", "waypoints", "wheels", "steering", "throttle")}
        self.rp1, self.rp2, self.command = cat["rp1"], cat["rp2"], cat["command"]
        self.waypoints, self.wheels = cat["waypoints"], cat["wheels"]
        self.steering, self.throttle = cat["steering"], cat["throttle"]
        self._stamps = [self._source_stamp(s) for s in self.samples] if cache else []
        self.built = self.build_cache() if cache else 0

    # ----------------------------------------------------------------------------------------- index
    def _load_index(self, rec: Recording) -> _RecordingIndex:
        if not self.cache:
            return index_recording(rec)
        metas = [rec.meta_path(f) for f in rec.frames()]
        key = _config_hash({"sources": _stamp([rec.route_file, *metas]) if metas else "empty",
                            "reach_radius": REACH_RADIUS, "ipclab": ipclab.__version__})
        path = (
            self.cache_dir / f"index-v{CACHE_VERSION}" / rec.split / rec.condition / f"{rec.route}-{key}.npz"
        )
        if path.is_file():
            with np.load(path) as z:
                fields = {f.name: z[f.name] for f in dataclasses.fields(_RecordingIndex)}
            fields["frames"], fields["skipped"] = [str(f) for f in fields["frames"]], int(fields["skipped"])
            return _RecordingIndex(**fields)
        index = index_recording(rec)
        with atomic_write(path) as f:
            np.savez(f, **{k: np.asarray(v) for k, v in dataclasses.asdict(index).items()})
        return index

    # ---------------------------------------------------------------------------------------- views
    @property
    def cache_key(self) -> str:
        """Hash of everything a cached projection depends on except its source files (and the segmenter's
        checkpoint when it is not the oracle: the oracle's key is the one it always was)."""
        payload = {"projection": dataclasses.asdict(self.projection), "inputs": self.inputs,
                   "version": CACHE_VERSION, "ipclab": ipclab.__version__}
        return _config_hash(payload if self.labels.oracle else {**payload, "labels": self.labels.key})

    def _sources(self, sample: Sample) -> list[Path]:
        """A sample's projection sources: its scan, and its lidseg file unless PolarNet labels the scan."""
        rec = sample.recording
        pcd = rec.pcd_path(sample.frame)
        return [pcd, rec.lidseg_path(sample.frame)] if self.labels.oracle else [pcd]

    def _source_stamp(self, sample: Sample) -> str:
        """Content stamp of a sample's projection sources (scan, and lidseg for oracle labels)."""
        rec = sample.recording
        try:
            return _stamp(self._sources(sample))
        except FileNotFoundError as exc:
            missing = Path(exc.filename).relative_to(rec.path) if exc.filename else "scan or lidseg"
            raise FileNotFoundError(f"{rec}: frame {sample.frame} has meta but no {missing}") from None

    def _view_path(self, index: int, view: str) -> Path:
        sample = self.samples[index]
        rec = sample.recording
        return (self.cache_dir / f"proj-{self.cache_key}" / view / rec.split / rec.condition / rec.route
                / f"{sample.frame}-{self._stamps[index]}.npz")

    def project(self, sample: Sample) -> dict[str, np.ndarray]:
        """Read one sample's scan and classes (or label the scan with PolarNet) and project them (Eq. 1-6),
        bypassing the cache.

        Returns
        -------
        dict
            ``front`` (C, 64, 512) and/or ``bev`` (C, 128, 256) float32, for the dataset's views.
        """
        rec = sample.recording
        sources = self._sources(sample)
        for p in sources:
            if not p.is_file():
                raise FileNotFoundError(
                    f"{rec}: frame {sample.frame} has meta but no {p.relative_to(rec.path)}"
                )
        scan = load_scan(*sources)
        if self.labels.oracle or self.inputs == "dep":  # depth alone needs no classes
            classes = scan.classes
        else:
            try:
                classes = self.labels.classify_ego(scan.points)
            except ValueError as exc:  # PolarNet refuses the scan (a NaN point): say which file
                raise ValueError(f"{sources[0]}: {exc}") from None
        if self.views == "both":
            views = project_views(scan.points, classes, self.inputs, self.projection)
            return {"front": views.front, "bev": views.bev}
        fn = project_front if self.views == "front" else project_bev
        return {self.views: fn(scan.points, classes, self.inputs, self.projection)}

    def build_cache(self) -> int:
        """Project every frame whose cached views are missing or stale; returns how many files were written.

        Safe to interrupt: each file is written atomically, and a later call resumes with the rest.
        Stale files of a frame (an older source stamp) are removed once its new files are written.
        """
        todo = []
        for i in range(len(self.samples)):
            paths = {v: self._view_path(i, v) for v in self.view_names}
            if not all(p.is_file() for p in paths.values()):
                todo.append((i, paths))
        built = 0
        desc = f"{'' if self.labels.oracle else 'labelling (PolarNet), '}projecting {self.split}"
        for i, paths in tqdm(todo, desc=desc, disable=not self.progress or not todo):
            views = self.project(self.samples[i])
            for v, path in paths.items():
                if path.is_file():
                    continue
                with atomic_write(path) as f:
                    np.savez(f, **_pack_view(views[v], self.inputs, f"{self.samples[i].recording}: frame "
                                             f"{self.samples[i].frame}"))
                built += 1
                for old in path.parent.glob(f"{self.samples[i].frame}-*.npz"):
                    if old != path:
                        old.unlink(missing_ok=True)
        return built

    def _stored(self, index: int, view: str) -> dict[str, np.ndarray]:
        """One cached view as stored (see the module docstring)."""
        path = self._view_path(index, view)
        try:
            with np.load(path) as z:
                stored = {k: z[k] for k in z.files}
        except FileNotFoundError:
            raise FileNotFoundError(f"projection cache file missing: {path}; call build_cache() "
                                    "or construct the dataset again") from None
        except (OSError, ValueError, KeyError, EOFError) as exc:
            raise ValueError(f"corrupt projection cache file {path} ({exc}); delete it to rebuild") from exc
        if "shape" not in stored:
            raise ValueError(f"corrupt projection cache file {path} (no shape); delete it to rebuild")
        return stored

    def _views(self, index: int) -> dict[str, torch.Tensor]:
        if not self.cache:
            return {v: torch.from_numpy(np.ascontiguousarray(x, dtype=np.float32))
                    for v, x in self.project(self.samples[index]).items()}
        return {v: _unpack_views([self._stored(index, v)], self.inputs)[0].contiguous()
                for v in self.view_names}

    def _fields(self, indices: list[int]) -> dict[str, torch.Tensor]:
        """The non-view fields of items ``indices``, batched."""
        f32 = torch.float32
        return dict(rp1=torch.as_tensor(self.rp1[indices], dtype=f32),
                    rp2=torch.as_tensor(self.rp2[indices], dtype=f32),
                    wheels=torch.as_tensor(self.wheels[indices], dtype=f32),
                    command=torch.as_tensor(self.command[indices], dtype=torch.int64),
                    waypoints=torch.as_tensor(self.waypoints[indices], dtype=f32),
                    steering=torch.as_tensor(self.steering[indices], dtype=f32),
                    throttle=torch.as_tensor(self.throttle[indices], dtype=f32),
                    index=torch.as_tensor(indices, dtype=torch.int64))

    def _check_index(self, index: int) -> int:
        if not -len(self) <= index < len(self):
            raise IndexError(f"index {index} out of range for a dataset of {len(self)} samples")
        return int(index) % len(self)

    def batch(self, indices: Iterable[int]) -> dict[str, torch.Tensor]:
        """Items ``indices`` as one batch: what a ``DataLoader`` with the default collation gives, faster.

        The views are unpacked from the cache straight into one tensor per view, in channels-last memory
        (the values are those of ``dataset[i]`` bit for bit); a dataset built with ``cache=False`` projects
        each item and stacks it.

        Parameters
        ----------
        indices : iterable of int
            Item positions, each in ``-len(self) .. len(self) - 1``; at least one.

        Returns
        -------
        dict of Tensor
            ``front`` (B, C, 64, 512) and/or ``bev`` (B, C, 128, 256) float32, ``rp1``, ``rp2``, ``wheels``
            (B, 2), ``command`` (B,) int64, ``waypoints`` (B, 3, 2), ``steering``, ``throttle`` (B,),
            ``index`` (B,) int64.
        """
        indices = [self._check_index(i) for i in indices]
        if not indices:
            raise ValueError("a batch needs at least one index, got none")
        if self.cache:
            views = {v: _unpack_views([self._stored(i, v) for i in indices], self.inputs)
                     for v in self.view_names}
        else:
            items = [self._views(i) for i in indices]
            views = {v: torch.stack([item[v] for item in items]) for v in self.view_names}
        return {**views, **self._fields(indices)}

    # -------------------------------------------------------------------------------------- Dataset
    def __len__(self) -> int:
        return len(self.samples)

    def __getitem__(self, index: int) -> dict[str, torch.Tensor]:
        index = self._check_index(index)
        fields = {k: v[0] for k, v in self._fields([index]).items()}
        return {**self._views(index), **fields}

    def recording_slices(self) -> list[tuple[Recording, slice]]:
        """The item range of each recording, in order (for per-recording evaluation and PID resets)."""
        out, start = [], 0
        for i in range(1, len(self.samples) + 1):
            if i == len(self.samples) or self.samples[i].recording != self.samples[start].recording:
                out.append((self.samples[start].recording, slice(start, i)))
                start = i
        return out

    def __repr__(self) -> str:
        return (
            f"DrivingDataset({self.root}, split={self.split!r}, inputs={self.inputs!r}, "
            f"views={self.views!r}: "
            f"{len(self)} samples from {len(self.recordings)} recordings, {self.skipped} skipped)"
        )
