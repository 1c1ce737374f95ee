"""One simulated recording, frame by frame: what is planned, what each frame's files hold, what came out.

The pieces [ipclab.sim.record][] (whole recordings) and [ipclab.sim.cut][] (windows of them) share:
[RecordingPlan][ipclab.sim.recording.RecordingPlan] (a route of an area driven under one condition, with
its random streams), [record_frames][ipclab.sim.recording.record_frames] (the expert's drive of a plan, each
frame with its meta mapping), [frame_meta][ipclab.sim.recording.frame_meta] (every key of
``ipclab.dataset.layout.META_KEYS`` and ``EXTRA_META_KEYS``), [write_frame][ipclab.sim.recording.write_frame]
(scan, lidseg and meta in the published layout) and [RecordingResult][ipclab.sim.recording.RecordingResult].
With a camera ([record_frames_with_camera][ipclab.sim.recording.record_frames_with_camera]) each frame also
gets the front camera's image ([ipclab.sim.camera][]), written as ``stereolabs/rgb/<frame>.png``.

A recording is done when its done marker (``<out>/.ipclab/done/<split>/<condition>/<route>.yml``,
[done_path][ipclab.sim.recording.done_path]) exists and still describes its files:
[write_done][ipclab.sim.recording.write_done] writes it last, with the result and a listing of the folders
it covers (their number of files, bytes, and a SHA-256 over every file's relative path and size, never the
contents, so checking costs one ``stat`` a file), and [trusted_done][ipclab.sim.recording.trusted_done]
trusts it only while the folders still match. A recording whose files went missing, grew, shrank or were
renamed since is recorded again. A marker of an older ipclab, without the listing, is held to the one thing
it states: its frame count equals the meta files of its folders.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from ipclab._atomic import atomic_write
from ipclab.dataset.layout import Recording, frame_name, write_meta
from ipclab.perception import scans
from ipclab.sim.camera import CAMERA_STREAM, Camera
from ipclab.sim.env import CampusEnv, Observation
from ipclab.sim.expert import ExpertAction
from ipclab.sim.lidar import LidarConfig
from ipclab.sim.png import write_png
from ipclab.sim.recovery import Perturbation, RecoveryConfig, perturbation_seed, recovery_rollout
from ipclab.sim.world import World

STATE_DIR = ".ipclab"  # hidden bookkeeping folder in the output root
DONE_DIR = "done"  # in STATE_DIR: one marker per finished recording
LABEL_DIR = "velodyne/labels"  # SemanticKITTI .label files (optional)
# Extra meta keys written by the simulator, beyond the published META_KEYS (units in the comments).
EXTRA_META_KEYS = {
    "sim_time": "s since the recording started",
    "ublox_fix_type": "GNSS correction mode (3d, 3d_sbas, rtk_fixed)",
    "ublox_h_acc": "m, the receiver's 1-sigma horizontal accuracy",
    "wit_angular_velocity_xyz": "rad/s, last raw gyroscope sample of the frame (body x fwd, y left, z up)",
    "wit_linear_acceleration_xyz": "m/s^2, last raw accelerometer sample (specific force, +g on z at rest)",
    "wit_magnetic_field_xyz": "uT, last raw magnetometer sample (hard/soft iron included)",
    "sim_true_position_xy": "m, true [east, north] of the pose point in the area's frame",
    "sim_true_heading": "rad, true heading counter-clockwise from north",
    "sim_true_latitude": "deg, true latitude (WGS84)",
    "sim_true_longitude": "deg, true longitude (WGS84)",
    "sim_true_wheel_angular_velo": "rad/s, true [w_l, w_r]",
    "sim_gnss_error_en": "m, [east, north] error of the GNSS fix",
    "sim_target_speed": "m/s, the speed the expert aimed for",
    "sim_obstacle": "kind of obstacle the expert slowed for ('' if none)",
    "sim_collision": "bool, the footprint touched something during the frame",
    "sim_off_road": "bool, a corner of the footprint was off the road",
    "sim_executed_steering_throttle": "[-1..1, 0..1], the command the vehicle executed (recovery presets)",
    "sim_perturbation": "perturbation acting on it: drift, lag, kick or '' (recovery presets)",
}
RECOVERY_META_KEYS = ("sim_executed_steering_throttle", "sim_perturbation")  # only with Preset.recovery


@dataclass(frozen=True)
class RecordingPlan:
    """One recording to make: a route of an area driven under one condition (``recovery`` and the staged
    ``situations`` of [ipclab.sim.situations][]: train/val only)."""

    split: str
    condition: str
    area: str
    route_index: int
    route: object  # ipclab.sim.roads.Route
    seed: np.random.SeedSequence
    world_seed: int = 0
    recovery: RecoveryConfig | None = None
    situations: tuple = ()  # of ipclab.sim.situations.Situation

    def recording(self, root: Path) -> Recording:
        return Recording(Path(root), self.split, self.condition, self.route.name)


@dataclass
class RecordingResult:
    """What one recording produced: frames written, whether the route was finished, frames in collision or off
    road, obstacle stops, and (a windowed preset) the windows cut from it."""

    key: str
    frames: int
    finished: bool
    collisions: int = 0
    off_road: int = 0
    stops: int = 0
    windows: list[dict] = field(default_factory=list)  # a windowed preset's: kind, start, scored, folder
    situations: list[dict] = field(default_factory=list)  # staged encounters: kind, s (Situation.to_dict)

    def to_dict(self) -> dict:
        """The fields as written to the recording's done marker (``situations`` only when there are some)."""
        out = dict(self.__dict__)
        if not out["situations"]:
            del out["situations"]
        return out


def frame_meta(obs: Observation, action: ExpertAction, world: World,
               executed: tuple[float, float] | None = None, perturbation: str = "") -> dict:
    """The meta mapping of one frame: ``ipclab.dataset.layout.META_KEYS`` then ``EXTRA_META_KEYS``.

    ``action`` is the recorded label; the ``RECOVERY_META_KEYS`` (``executed`` (steering, throttle) and the
    ``perturbation`` acting on it) are written only when ``executed`` is given.
    """
    s, r = obs.state, obs.sensors
    imu = r.imu[-1]
    true_lat, true_lon = world.to_gnss(s.x, s.y)
    meta = {
        "ublox_latitude": r.gnss.latitude,
        "ublox_longitude": r.gnss.longitude,
        "wit_EKF_rpy": [float(v) for v in r.ekf_rpy_deg],
        "whill_local_position_xyz": [float(v) for v in r.odom_position],
        "whill_local_orientation_rpy": [float(v) for v in r.odom_rpy],
        "whill_steering": float(action.steering),
        "whill_throttle": float(action.throttle),
        "whill_LR_wheel_angular_velo": [float(v) for v in r.wheels],
        "sim_time": round(obs.time, 6),
        "ublox_fix_type": r.gnss.fix_type,
        "ublox_h_acc": round(float(r.gnss.h_acc), 4),
        "wit_angular_velocity_xyz": [float(v) for v in imu.gyro],
        "wit_linear_acceleration_xyz": [float(v) for v in imu.accel],
        "wit_magnetic_field_xyz": [float(v) for v in imu.mag],
        "sim_true_position_xy": [float(s.x), float(s.y)],
        "sim_true_heading": float(s.heading),
        "sim_true_latitude": float(true_lat),
        "sim_true_longitude": float(true_lon),
        "sim_true_wheel_angular_velo": [float(s.w_l), float(s.w_r)],
        "sim_gnss_error_en": [float(v) for v in r.gnss.error],
        "sim_target_speed": float(action.target_speed),
        "sim_obstacle": "" if action.obstacle is None else str(action.obstacle.kind),
        "sim_collision": bool(obs.collision),
        "sim_off_road": bool(obs.off_road),
    }
    if executed is not None:
        meta["sim_executed_steering_throttle"] = [float(executed[0]), float(executed[1])]
        meta["sim_perturbation"] = str(perturbation)
    return meta


def write_frame(rec: Recording, index: int, obs: Observation, meta: dict, labels: bool = False,
                image: np.ndarray | None = None) -> None:
    """Write one frame: scan (sensor frame) and lidseg (and ``.label``, and the camera ``image``, uint8 RGB
    (H, W, 3)) first, the meta YAML last."""
    frame = frame_name(index)
    if image is not None:
        write_png(rec.rgb_path(frame), image)
    scans.write_pcd(rec.pcd_path(frame), scans.ego_to_kitti(obs.points), compression="binary_compressed")
    scans.write_lidseg(rec.lidseg_path(frame), obs.classes)
    if labels:
        scans.write_label(rec.path / LABEL_DIR / f"{frame}.label", obs.labels.astype(np.int64),
                       obs.instances.astype(np.int64) & 0xFFFF)
    write_meta(rec.meta_path(frame), meta)


def record_frames(plan: RecordingPlan, lidar_config: LidarConfig, recovery_keys: bool = False,
          max_frames: int | None = None) -> Iterator[tuple[int, Observation, ExpertAction, dict]]:
    """Drive one planned recording with the expert; yield each frame's index, observation, action and meta.

    With ``plan.recovery`` the vehicle executes a [Perturbation][ipclab.sim.recovery.Perturbation] of the
    expert's command, seeded by [perturbation_seed][ipclab.sim.recovery.perturbation_seed]. The same plan
    gives the same frames however often it is driven (every stream is spawned from ``plan.seed``).

    Parameters
    ----------
    plan : RecordingPlan
    lidar_config : LidarConfig
    recovery_keys : bool
        Write ``RECOVERY_META_KEYS`` into the meta (a preset with recovery does, on test routes too).
    max_frames : int, optional
        Stop after this many frames (None: drive to the end of the route).
    """
    for index, obs, action, meta, _ in _record_frames(plan, lidar_config, recovery_keys, max_frames, None):
        yield index, obs, action, meta


def record_frames_with_camera(plan: RecordingPlan, lidar_config: LidarConfig, recovery_keys: bool = False,
                      max_frames: int | None = None, camera: Camera | None = None
                      ) -> Iterator[tuple[int, Observation, ExpertAction, dict, np.ndarray]]:
    """[record_frames][ipclab.sim.recording.record_frames], each frame with the front camera's image as well.

    The image (uint8 RGB, (H, W, 3), [Camera.render][ipclab.sim.camera.Camera.render]) shows the true pose
    and the traffic of the frame under ``plan.condition``; its noise is seeded by
    [camera_seed][ipclab.sim.recording.camera_seed], so the other streams, and every other file of the
    recording, are those of [record_frames][ipclab.sim.recording.record_frames]. ``camera`` defaults to
    ``Camera(seed=camera_seed(plan.seed))``.
    """
    camera = camera or Camera(seed=camera_seed(plan.seed))
    yield from _record_frames(plan, lidar_config, recovery_keys, max_frames, camera)


def camera_seed(seed: np.random.SeedSequence) -> int:
    """The camera noise seed of a recording: a sibling stream of ``seed`` (spawn key + ``CAMERA_STREAM``)."""
    sibling = np.random.SeedSequence(seed.entropy, spawn_key=(*seed.spawn_key, CAMERA_STREAM))
    return int(sibling.generate_state(1)[0])


def _record_frames(plan: RecordingPlan, lidar_config: LidarConfig, recovery_keys: bool,
                   max_frames: int | None, camera: Camera | None):
    world = World.generate(plan.area, plan.world_seed)
    env = CampusEnv(world, lidar_config=lidar_config)
    hand = None if plan.recovery is None else Perturbation(plan.recovery, perturbation_seed(plan.seed))
    steps = recovery_rollout(env, plan.route, plan.condition, plan.seed, hand, max_frames=max_frames,
                             situations=plan.situations)
    for index, step in enumerate(steps):
        executed = step.executed if recovery_keys else None
        meta = frame_meta(step.obs, step.action, world, executed, step.perturbation)
        image = None
        if camera is not None:  # the traffic is that of the frame until the next step is asked for
            s = step.obs.state
            image = camera.render(world, (s.x, s.y, s.heading), env.traffic, plan.condition, index)
        yield index, step.obs, step.action, meta, image


def done_path(root: Path, rec: Recording) -> Path:
    """The marker written once a recording (or all the windows cut from it) is complete."""
    return Path(root) / STATE_DIR / DONE_DIR / rec.split / rec.condition / f"{rec.route}.yml"


def file_listing(root: Path, folders: Sequence[str]) -> dict:
    """What a done marker checks its folders against.

    Parameters
    ----------
    root : Path
        Output root.
    folders : sequence of str
        Recording folders relative to ``root`` (``test_routes/noon0/route00``).

    Returns
    -------
    dict
        ``folders`` (as given), ``files`` (how many visible files they hold; hidden names such as a leftover
        ``.tmp`` of an interrupted write are left out), ``bytes`` (their total size) and ``sha256`` (over
        ``<folder>/<relative path> <size>`` lines in sorted order).
    """
    digest, count, size = hashlib.sha256(), 0, 0
    for folder in folders:
        base = Path(root) / folder
        entries = []
        for here, subfolders, names in os.walk(base):  # links are not followed
            subfolders[:] = [d for d in subfolders if not d.startswith(".")]
            entries += [Path(here, n) for n in names if not n.startswith(".")]
        for path in sorted(entries):
            length = path.stat().st_size
            digest.update(f"{folder}/{path.relative_to(base).as_posix()} {length}\n".encode())
            count, size = count + 1, size + length
    return {"folders": list(folders), "files": count, "bytes": size, "sha256": digest.hexdigest()}


def write_done(root: Path, rec: Recording, result: RecordingResult, folders: Sequence[Path]) -> None:
    """Write ``rec``'s done marker, atomically, after its last file: ``result`` and the
    [file_listing][ipclab.sim.recording.file_listing] of ``folders`` (the recording's folder, or the folders
    of the windows cut from it; none for a recording that kept no window)."""
    root = Path(root)
    listing = file_listing(root, [Path(f).relative_to(root).as_posix() for f in folders])
    with atomic_write(done_path(root, rec), "w") as f:
        yaml.safe_dump({**result.to_dict(), "listing": listing}, f, sort_keys=False)


def trusted_done(root: Path, rec: Recording) -> RecordingResult | None:
    """``rec``'s recorded result if its done marker still describes its files, else None.

    A marker that does not parse, or whose folders no longer match the listing it holds (see the module
    docstring), is removed, so the recording is recorded again.
    """
    path = done_path(root, rec)
    if not path.is_file():
        return None
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
        listing = doc.pop("listing", None)
        result = RecordingResult(**doc)
    except (OSError, ValueError, TypeError, AttributeError, yaml.YAMLError):
        doc = listing = result = None
    if result is not None and _still_matches(Path(root), rec, result, listing):
        return result
    path.unlink(missing_ok=True)
    return None


def _still_matches(root: Path, rec: Recording, result: RecordingResult, listing) -> bool:
    if isinstance(listing, dict) and isinstance(listing.get("folders"), list):
        return file_listing(root, [str(f) for f in listing["folders"]]) == listing
    # an older marker: its frames are the meta files of its windows' folders, or of the recording's own
    try:
        folders = [rec.path.parent / str(w["folder"]) for w in result.windows] or [rec.path]
    except (KeyError, TypeError):
        return False
    return result.frames == sum(len(list((f / "meta").glob("*.yml"))) for f in folders)
