"""Record driving data in the published DeepIPCv2 layout (SPEC section 9; paper Section III-B, Table 2).

[simulate][ipclab.sim.record.simulate] drives every route of a preset ([ipclab.sim.presets][]) with the
expert through [CampusEnv][ipclab.sim.env.CampusEnv] and writes, through [ipclab.layout][] and
[ipclab.io][]::

    <out>/{train_routes,val_routes}/{noon,evening,night}/<route>/   (train-val area, once per condition)
    <out>/test_routes/{noon0..2,evening0..2,night0..2}/<route>/    (test area, three traffic seeds)
        <route>_routepoint_list.yml   meta/<frame>.yml   velodyne/lidar/<frame>.pcd (sensor frame,
        binary_compressed)   velodyne/lidseg/<frame>.npy   [velodyne/labels/<frame>.label with --labels]

Each frame's meta holds every key of `ipclab.layout.META_KEYS` (``whill_steering`` and ``whill_throttle``
are the expert's joystick output at that frame) plus the keys of `EXTRA_META_KEYS`. With a preset's recovery
([ipclab.sim.recovery][]) the train and val routes are driven with a perturbed command: the vehicle executes
``sim_executed_steering_throttle`` while ``whill_steering`` / ``whill_throttle`` stay the expert's clean
correction at the state reached; the keys of `RECOVERY_META_KEYS` are only written by such presets.

Bookkeeping lives in the hidden ``<out>/.ipclab/`` folder (ignored by the layout's readers):
``simulation.yml`` (preset, seed, options; written first) and one ``done/<split>/<condition>/<route>.yml``
per recording, written after its last file. A rerun skips recordings that are done and records the others
again from scratch; every file is written atomically (`ipclab._atomic`), and an output written with
other settings is never touched without ``overwrite=True``.

Determinism: every random stream of a recording (traffic, LiDAR noise, sensor noise, the expert's hand, the
perturbation) is spawned from ``numpy.random.SeedSequence(seed, spawn_key=(area, route, condition))``, so a
recording does not depend on which others were recorded before it, and the same preset and seed give
byte-identical files.

[command_distribution][ipclab.sim.record.command_distribution] counts the straight / left / right samples
of a recorded data set with the same rule the training reads them with.
"""

from __future__ import annotations

import math
import shutil
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import yaml
from tqdm.auto import tqdm

import ipclab
from ipclab import io
from ipclab._atomic import atomic_write
from ipclab.layout import (
    SPLITS,
    TEST_CONDITIONS,
    TRAIN_CONDITIONS,
    Recording,
    frame_name,
    write_meta,
    write_route,
)
from ipclab.sim.env import CampusEnv, Observation
from ipclab.sim.expert import ExpertAction
from ipclab.sim.lidar import LidarConfig
from ipclab.sim.presets import FRAMES_PER_METRE, SLOWDOWN, START_FRAMES, Preset, get_preset
from ipclab.sim.recovery import Perturbation, RecoveryConfig, drive_recovering, perturbation_seed
from ipclab.sim.world import AREA_NAMES, World

STATE_DIR = ".ipclab"  # hidden bookkeeping folder in the output root
MANIFEST = "simulation.yml"  # in STATE_DIR: what was asked for
DONE_DIR = "done"  # in STATE_DIR: one marker per finished recording
LABEL_DIR = "velodyne/labels"  # SemanticKITTI .label files (optional)
STALE_CACHES = (".ipclab_cache",)  # ipclab.dataset's projection cache: removed with the data it was made from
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
COMMAND_NAMES = ("straight", "left", "right")  # Algorithm 1's commands 0, 1, 2 (SPEC section 1)


@dataclass(frozen=True)
class RecordingPlan:
    """One recording to make: a route of an area driven under one condition (``recovery``: train/val only)."""

    split: str
    condition: str
    area: str
    route_index: int
    route: object  # ipclab.sim.roads.Route
    seed: np.random.SeedSequence
    world_seed: int = 0
    recovery: RecoveryConfig | None = None

    def recording(self, root: Path) -> Recording:
        return Recording(Path(root), self.split, self.condition, self.route.name)


@dataclass
class RecordingResult:
    """What one recording produced: frames, whether the route was finished, frames in collision/off road."""

    key: str
    frames: int
    finished: bool
    collisions: int = 0
    off_road: int = 0
    stops: int = 0


@dataclass
class SimulationReport:
    """Summary of [simulate][ipclab.sim.record.simulate]."""

    root: Path
    preset: str
    seed: int
    results: list[RecordingResult] = field(default_factory=list)
    skipped: int = 0

    @property
    def frames(self) -> dict[str, int]:
        """Frames per split over all recordings (recorded now or before)."""
        out = dict.fromkeys(SPLITS, 0)
        for r in self.results:
            out[r.key.split("/")[0]] += r.frames
        return out

    @property
    def problems(self) -> list[str]:
        """Recordings with a collision, an off-road frame or an unfinished route (there should be none)."""
        return [f"{r.key}: {r.collisions} collision frame(s), {r.off_road} off-road frame(s)"
                + ("" if r.finished else ", route not finished") for r in self.results
                if r.collisions or r.off_road or not r.finished]

    def summary(self) -> str:
        per_split = ", ".join(f"{k} {v}" for k, v in self.frames.items())
        return (f"{self.root}: preset {self.preset}, seed {self.seed}: {len(self.results)} recordings "
                f"({self.skipped} already done); frames {per_split}")


def plan_recordings(preset: Preset, seed: int = 0) -> list[RecordingPlan]:
    """Every recording of ``preset`` in write order (train, val, test; route; condition)."""
    if not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    plans = []
    turn_choice = (preset.first_turn_within, preset.balance_turns)
    area = "train_val"
    routes = World.generate(area, int(seed)).select_routes(preset.train_val_routes, preset.route_length,
                                                           int(seed), *turn_choice)
    for i, route in enumerate(routes):
        split = "train_routes" if i < preset.train_routes else "val_routes"
        for c, condition in enumerate(TRAIN_CONDITIONS):
            plans.append(RecordingPlan(split, condition, area, i, route, _seed(seed, area, i, c), int(seed),
                                       preset.recovery))
    area = "test"  # driven clean: the offline test scores the model against the expert's own driving
    routes = World.generate(area, int(seed)).select_routes(preset.test_routes, preset.test_route_length,
                                                           int(seed), *turn_choice)
    conditions = [c for c in TEST_CONDITIONS if int(c[-1]) < preset.test_repeats]
    for i, route in enumerate(routes):
        for condition in conditions:
            plans.append(RecordingPlan("test_routes", condition, area, i, route,
                                       _seed(seed, area, i, TEST_CONDITIONS.index(condition)), int(seed)))
    return plans


def _seed(seed: int, area: str, route: int, condition: int) -> np.random.SeedSequence:
    return np.random.SeedSequence(int(seed), spawn_key=(AREA_NAMES.index(area), route, condition))


def frame_meta(obs: Observation, action: ExpertAction, world: World,
               executed: tuple[float, float] | None = None, perturbation: str = "") -> dict:
    """The meta mapping of one frame: `ipclab.layout.META_KEYS` then `EXTRA_META_KEYS`.

    ``action`` is the recorded label; the `RECOVERY_META_KEYS` (``executed`` (steering, throttle) and the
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


def write_frame(rec: Recording, index: int, obs: Observation, meta: dict, labels: bool = False) -> None:
    """Write one frame: scan (sensor frame) and lidseg (and ``.label``) first, the meta YAML last."""
    frame = frame_name(index)
    io.write_pcd(rec.pcd_path(frame), io.ego_to_kitti(obs.points), compression="binary_compressed")
    io.write_lidseg(rec.lidseg_path(frame), obs.classes)
    if labels:
        io.write_label(rec.path / LABEL_DIR / f"{frame}.label", obs.labels.astype(np.int64),
                       obs.instances.astype(np.int64) & 0xFFFF)
    write_meta(rec.meta_path(frame), meta)


def record_one(plan: RecordingPlan, root: Path, preset: Preset, lidar_config: LidarConfig,
               labels: bool = False, progress: bool = False) -> RecordingResult:
    """Drive one planned recording with the expert and write it (any earlier partial copy is removed).

    With ``plan.recovery`` the vehicle executes a [Perturbation][ipclab.sim.recovery.Perturbation] of the
    expert's command, seeded by [perturbation_seed][ipclab.sim.recovery.perturbation_seed]; the recovery
    meta keys are written when ``preset.recovery`` is set (on test routes too, equal to the labels there).
    """
    rec = plan.recording(root)
    if rec.path.exists():
        shutil.rmtree(rec.path)
    world = World.generate(plan.area, plan.world_seed)
    write_route(rec.route_file, *plan.route.gnss())
    env = CampusEnv(world, lidar_config=lidar_config)
    result = RecordingResult(str(rec), 0, False)
    total = preset.max_frames or math.ceil(plan.route.length * FRAMES_PER_METRE * SLOWDOWN) + START_FRAMES
    obs = None
    hand = None if plan.recovery is None else Perturbation(plan.recovery, perturbation_seed(plan.seed))
    drive = drive_recovering(env, plan.route, plan.condition, plan.seed, hand, max_frames=preset.max_frames)
    with tqdm(total=total, desc=str(rec), unit="frame", leave=False, disable=not progress) as bar:
        for index, step in enumerate(drive):
            obs, action = step.obs, step.action
            executed = step.executed if preset.recovery is not None else None
            write_frame(rec, index, obs, frame_meta(obs, action, world, executed, step.perturbation), labels)
            result.frames += 1
            result.collisions += int(obs.collision)
            result.off_road += int(obs.off_road)
            result.stops += int(action.obstacle is not None and action.target_speed < 0.05)
            bar.update(1)
    result.finished = bool(obs.done) or preset.max_frames is not None and result.frames >= preset.max_frames
    return result


def command_distribution(root: str | Path) -> dict[str, dict[str, int]]:
    """Samples per command (straight, left, right) in each split of a recorded data set.

    The commands are the training's (`ipclab.dataset.index_recording`: Algorithm 1's rule,
    `ipclab.geo.route_command` of rp1 and rp2 from a `ipclab.geo.RouteTracker` fed the recorded GNSS and EKF
    heading); like the training it counts the frames with waypoint ground truth (all but the last 12 of a
    recording).

    Returns
    -------
    dict
        ``{split: {"straight": n0, "left": n1, "right": n2}}`` for every split of `ipclab.layout.SPLITS`.
    """
    from ipclab.dataset import index_recording  # imports torch: only when asked
    from ipclab.layout import list_recordings

    out = {split: dict.fromkeys(COMMAND_NAMES, 0) for split in SPLITS}
    for rec in list_recordings(Path(root)):
        counts = np.bincount(index_recording(rec).command, minlength=len(COMMAND_NAMES))
        for name, n in zip(COMMAND_NAMES, counts):
            out[rec.split][name] += int(n)
    return out


def command_summary(counts: dict[str, dict[str, int]]) -> str:
    """One line per split of [command_distribution][ipclab.sim.record.command_distribution]'s counts."""
    lines = []
    for split, c in counts.items():
        total = sum(c.values())
        share = " / ".join(f"{name} {100 * n / max(total, 1):.1f}%" for name, n in c.items())
        lines.append(f"{split}: {total} samples, {share}")
    return "\n".join(lines)


def _manifest(preset: Preset, seed: int) -> dict:
    return {"ipclab_simulation": 1, "ipclab_version": ipclab.__version__, "seed": int(seed),
            "preset": preset.to_dict()}


def _done_path(root: Path, rec: Recording) -> Path:
    return root / STATE_DIR / DONE_DIR / rec.split / rec.condition / f"{rec.route}.yml"


def prepare_output(root: Path, manifest: dict, overwrite: bool) -> None:
    """Make ``root`` ready: new, or the same simulation resumed, or (``overwrite``) cleared of earlier output.

    Raises
    ------
    FileExistsError
        If ``root`` holds other files or another simulation and ``overwrite`` is False.
    """
    state = root / STATE_DIR / MANIFEST
    if overwrite:
        for name in (*SPLITS, STATE_DIR, *STALE_CACHES):
            if (root / name).exists():
                shutil.rmtree(root / name)
    elif state.is_file():
        with open(state) as f:
            old = yaml.safe_load(f)
        if not isinstance(old, dict) or {k: v for k, v in old.items() if k != "ipclab_version"} != {
                k: v for k, v in manifest.items() if k != "ipclab_version"}:
            desc = (f"preset {old.get('preset', {}).get('name')!r}, seed {old.get('seed')}"
                    if isinstance(old, dict) else "unreadable settings")
            raise FileExistsError(f"{root} holds a simulation with other settings ({desc}); pass --overwrite "
                                  "to replace it or choose another --out")
    elif root.exists() and any(not p.name.startswith(".") for p in root.iterdir()):
        raise FileExistsError(f"{root} exists and is not an ipclab simulation output; pass --overwrite to "
                              "write into it (train_routes, val_routes and test_routes there are replaced)")
    root.mkdir(parents=True, exist_ok=True)
    with atomic_write(state, "w") as f:
        yaml.safe_dump(manifest, f, sort_keys=False)


def simulate(preset: str | Preset = "campus", out: str | Path = "data/campus", seed: int = 0,
             overwrite: bool = False, labels: bool | None = None, azimuth_step_deg: float | None = None,
             progress: bool = True, check_space: bool = True) -> SimulationReport:
    """Record a whole data set (see the module docstring); resumes an interrupted run.

    Parameters
    ----------
    preset : str or Preset
        ``tiny``, ``samples``, ``campus`` or ``paper`` (`ipclab.sim.presets.PRESETS`).
    out : str or Path
        Output root.
    seed : int
        Seeds the worlds, the routes and every recording.
    overwrite : bool
        Replace an existing output written with other settings.
    labels : bool, optional
        Also write SemanticKITTI ``.label`` files (default: the preset's choice).
    azimuth_step_deg : float, optional
        LiDAR azimuth step [deg] instead of the preset's (e.g. 0.166 for the real HDL-32E).
    progress : bool
        Show tqdm progress bars.
    check_space : bool
        Refuse to start when the disk has less room than the preset is expected to need.

    Returns
    -------
    SimulationReport

    Raises
    ------
    FileExistsError
        ``out`` holds other files or another simulation (see
        [prepare_output][ipclab.sim.record.prepare_output]).
    OSError
        Not enough free disk space.
    """
    preset = get_preset(preset) if isinstance(preset, str) else preset
    if azimuth_step_deg is not None:
        preset = replace(preset, azimuth_step_deg=float(azimuth_step_deg))
    if labels is not None:
        preset = replace(preset, labels=bool(labels))
    root = Path(out)
    lidar_config = LidarConfig(azimuth_step_deg=preset.azimuth_step_deg)
    plans = plan_recordings(preset, seed)
    prepare_output(root, _manifest(preset, seed), overwrite)
    if check_space:
        done = sum(_done_path(root, p.recording(root)).is_file() for p in plans)
        needed = preset.estimated_bytes() * (len(plans) - done) // max(len(plans), 1)
        free = shutil.disk_usage(root).free
        if needed > free:
            raise OSError(f"{root}: about {needed / 1e9:.1f} GB needed for preset {preset.name!r}, "
                          f"{free / 1e9:.1f} GB free")
    report = SimulationReport(root, preset.name, int(seed))
    with tqdm(plans, desc=f"simulate {preset.name}", unit="rec", disable=not progress) as bar:
        for plan in bar:
            rec = plan.recording(root)
            done = _done_path(root, rec)
            if done.is_file():
                with open(done) as f:
                    report.results.append(RecordingResult(**yaml.safe_load(f)))
                report.skipped += 1
                continue
            result = record_one(plan, root, preset, lidar_config, preset.labels, progress)
            with atomic_write(done, "w") as f:
                yaml.safe_dump(result.__dict__, f, sort_keys=False)
            report.results.append(result)
            bar.set_postfix(frames=sum(r.frames for r in report.results))
    return report
