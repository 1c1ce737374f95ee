"""Record driving data in the published DeepIPCv2 layout ([ipclab.dataset.layout][]; paper Section III-B,
Table 2).

[simulate][ipclab.sim.record.simulate] drives every route of a preset ([ipclab.sim.presets][]) with the
expert through [CampusEnv][ipclab.sim.env.CampusEnv] and writes, through [ipclab.dataset.layout][] and
[ipclab.perception.scans][]::

    <out>/{train_routes,val_routes}/{noon,evening,night}/<route>/   (train-val area, once per condition)
    <out>/test_routes/{noon0..2,evening0..2,night0..2}/<route>/    (test area, three traffic seeds)
        <route>_routepoint_list.yml   meta/<frame>.yml   velodyne/lidar/<frame>.pcd (sensor frame,
        binary_compressed)   velodyne/lidseg/<frame>.npy   [velodyne/labels/<frame>.label with --labels]
        [stereolabs/rgb/<frame>.png with --camera: the front camera, ipclab.sim.camera]

Each frame's meta holds every key of ``ipclab.dataset.layout.META_KEYS`` (``whill_steering`` and
``whill_throttle`` are the expert's joystick output at that frame) plus the keys of ``EXTRA_META_KEYS``. With
a preset's recovery ([ipclab.sim.recovery][]) the train and val routes are driven with a perturbed command:
the vehicle executes ``sim_executed_steering_throttle`` while ``whill_steering`` / ``whill_throttle`` stay the
expert's clean correction at the state reached; the keys of ``RECOVERY_META_KEYS`` are only written by such
presets.

A windowed preset (``samples``: ``Preset.windows``) records the same test recordings and keeps windows of
them, each its own recording folder ([ipclab.sim.cut][], [ipclab.sim.windows][]).

The pieces of one recording (its plan, the expert's rollout, each frame's meta and files) live in
[ipclab.sim.recording][].

Bookkeeping lives in the hidden ``<out>/.ipclab/`` folder (ignored by the layout's readers):
``simulation.yml`` (preset, seed, options; written first), ``windows/<condition>.yml`` (a windowed
preset's choice of windows) and one ``done/<split>/<condition>/<route>.yml`` per recording, written after
its last file with a listing of its files. A rerun skips recordings that are done, whose files still match
their marker ([trusted_done][ipclab.sim.recording.trusted_done]), and records the others again from
scratch; every file is written atomically (``ipclab._atomic``), and an output written with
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
import os
import shutil
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import yaml
from tqdm.auto import tqdm

import ipclab
from ipclab._atomic import atomic_write
from ipclab.dataset.layout import SPLITS, TEST_CONDITIONS, TRAIN_CONDITIONS, condition_group, write_route
from ipclab.route.route_points import COMMAND_NAMES
from ipclab.sim.cut import record_condition
from ipclab.sim.lidar import LidarConfig
from ipclab.sim.parallel import check_workers, map_unordered
from ipclab.sim.presets import FRAMES_PER_METRE, SLOWDOWN, START_FRAMES, Preset, get_preset
from ipclab.sim.recording import (
    STATE_DIR,
    RecordingPlan,
    RecordingResult,
    done_path,
    record_frames,
    record_frames_with_camera,
    trusted_done,
    write_done,
    write_frame,
)
from ipclab.sim.situations import draw_situations
from ipclab.sim.windows import STOP_SPEED
from ipclab.sim.world import AREA_NAMES, World

SIM_MANIFEST = "simulation.yml"  # in STATE_DIR: what was asked for
# ipclab.dataset.driving's projection cache: removed with the data it was made from
STALE_CACHES = (".ipclab_cache",)
SITUATION_STREAM = 7_002  # spawn-key word of the staged situations' stream (recovery's is 7_001)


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
            rec_seed = _seed(seed, area, i, c)
            staged = draw_situations(route, situation_rng(rec_seed), preset.situations) if preset.situations \
                else ()
            plans.append(RecordingPlan(split, condition, area, i, route, rec_seed, int(seed), preset.recovery,
                                       staged))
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


def situation_rng(seed: np.random.SeedSequence) -> np.random.Generator:
    """The generator that places a recording's staged situations: a sibling stream of the recording's
    (spawn key + ``SITUATION_STREAM``), so its traffic, sensors, expert and perturbation do not change."""
    return np.random.default_rng(np.random.SeedSequence(seed.entropy, spawn_key=(*seed.spawn_key,
                                                                                   SITUATION_STREAM)))


def record_one(plan: RecordingPlan, root: Path, preset: Preset, lidar_config: LidarConfig,
               labels: bool = False, progress: bool = False) -> RecordingResult:
    """Drive one planned recording with the expert and write it (any earlier partial copy is removed).

    The frames come from [record_frames][ipclab.sim.recording.record_frames] (with ``plan.recovery`` the
    vehicle executes a perturbed command); the recovery meta keys are written when ``preset.recovery`` is set
    (on test routes too, equal to the labels there).
    """
    rec = plan.recording(root)
    if rec.path.exists():
        shutil.rmtree(rec.path)
    write_route(rec.route_file, *plan.route.gnss())
    result = RecordingResult(str(rec), 0, False, situations=[sit.to_dict() for sit in plan.situations])
    total = preset.max_frames or math.ceil(plan.route.length * FRAMES_PER_METRE * SLOWDOWN) + START_FRAMES
    obs = None
    if preset.camera:
        frames = record_frames_with_camera(plan, lidar_config, preset.recovery is not None, preset.max_frames)
    else:
        frames = ((*f, None) for f in record_frames(plan, lidar_config, preset.recovery is not None,
                                            max_frames=preset.max_frames))
    for index, obs, action, meta, image in tqdm(frames, total=total, desc=str(rec), unit="frame",
                                                leave=False, disable=not progress):
        write_frame(rec, index, obs, meta, labels, image)
        result.frames += 1
        result.collisions += int(obs.collision)
        result.off_road += int(obs.off_road)
        result.stops += int(action.obstacle is not None and action.target_speed < STOP_SPEED)
    result.finished = bool(obs.done) or preset.max_frames is not None and result.frames >= preset.max_frames
    return result


def command_distribution(root: str | Path) -> dict[str, dict[str, int]]:
    """Samples per command (straight, left, right) in each split of a recorded data set.

    The commands are the training's ([index_recording][ipclab.dataset.driving.index_recording]: Algorithm 1's
    rule, [route_command][ipclab.route.route_points.route_command] of rp1 and rp2 from a
    [RouteTracker][ipclab.route.route_points.RouteTracker] fed the recorded GNSS and EKF heading); like the
    training it counts the frames with waypoint ground truth (all but the last 12 of a recording).

    Returns
    -------
    dict
        ``{split: {"straight": n0, "left": n1, "right": n2}}`` for every split of
        `ipclab.dataset.layout.SPLITS`.
    """
    from ipclab.dataset.driving import index_recording  # imports torch: only when asked
    from ipclab.dataset.layout import list_recordings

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


def prepare_output(root: Path, manifest: dict, overwrite: bool) -> None:
    """Make ``root`` ready: new, or the same simulation resumed, or (``overwrite``) cleared of earlier output.

    Raises
    ------
    FileExistsError
        If ``root`` holds other files or another simulation and ``overwrite`` is False.
    """
    state = root / STATE_DIR / SIM_MANIFEST
    if overwrite:
        # the bookkeeping goes first, in one rename: a kill part way through never leaves done markers of
        # recordings that are deleted (a leftover .ipclab.deleting is removed by the next overwrite)
        deleting = root / f"{STATE_DIR}.deleting"
        if (root / STATE_DIR).exists():
            if deleting.exists():
                shutil.rmtree(deleting)
            os.replace(root / STATE_DIR, deleting)
        for name in (deleting.name, *SPLITS, *STALE_CACHES):
            if (root / name).exists():
                shutil.rmtree(root / name)
    elif state.is_file():
        try:
            with open(state) as f:
                old = yaml.safe_load(f)
        except (yaml.YAMLError, UnicodeDecodeError):  # a damaged manifest: "unreadable settings" below
            old = None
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
             progress: bool = True, check_space: bool = True, workers: int = 1,
             camera: bool | None = None) -> SimulationReport:
    """Record a whole data set (see the module docstring); resumes an interrupted run.

    Parameters
    ----------
    preset : str or Preset
        ``tiny``, ``samples``, ``campus`` or ``paper`` (`ipclab.sim.presets.SIM_PRESETS`).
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
    workers : int
        Processes recording side by side ([ipclab.sim.parallel][]); the files are the same bytes for any
        number.
    camera : bool, optional
        Also record the front camera's images (default: the preset's choice, off;
        ``ipclab.sim.presets.Preset.camera``).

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
    workers = check_workers(workers)
    if azimuth_step_deg is not None:
        preset = replace(preset, azimuth_step_deg=float(azimuth_step_deg))
    if labels is not None:
        preset = replace(preset, labels=bool(labels))
    if camera is not None:
        preset = replace(preset, camera=bool(camera))
    root = Path(out)
    lidar_config = LidarConfig(azimuth_step_deg=preset.azimuth_step_deg)
    plans = plan_recordings(preset, seed)
    prepare_output(root, _manifest(preset, seed), overwrite)
    if check_space:
        done = sum(done_path(root, p.recording(root)).is_file() for p in plans)
        needed = preset.estimated_bytes() * (len(plans) - done) // max(len(plans), 1)
        free = shutil.disk_usage(root).free
        if needed > free:
            raise OSError(f"{root}: about {needed / 1e9:.1f} GB needed for preset {preset.name!r}, "
                          f"{free / 1e9:.1f} GB free")
    report = SimulationReport(root, preset.name, int(seed))
    if preset.windows is not None:
        report.skipped = sum(trusted_done(root, p.recording(root)) is not None for p in plans)
        groups = {condition_group(p.condition): [q for q in plans if condition_group(q.condition)
                                                 == condition_group(p.condition)] for p in plans}
        groups = list(groups.values())
        found: dict[int, list[RecordingResult]] = {}
        jobs = [(group, root, preset, lidar_config, progress and workers == 1) for group in groups]
        with tqdm(total=len(jobs), desc=f"simulate {preset.name}", unit="condition",
                  disable=not progress) as bar:
            for i, results in map_unordered(record_condition, jobs, workers):
                found[i] = results
                bar.update()
        report.results = [r for i in range(len(jobs)) for r in found[i]]
        return report
    found_one: dict[int, RecordingResult] = {}
    todo = []
    for i, plan in enumerate(plans):
        done = trusted_done(root, plan.recording(root))  # a marker that no longer fits its files is dropped
        if done is not None:
            found_one[i] = done
            report.skipped += 1
        else:
            todo.append(i)
    jobs = [(plans[i], root, preset, lidar_config, progress and workers == 1) for i in todo]
    with tqdm(total=len(plans), initial=report.skipped, desc=f"simulate {preset.name}", unit="rec",
              disable=not progress) as bar:
        for k, result in map_unordered(record_and_mark, jobs, workers):
            found_one[todo[k]] = result
            bar.update()
            bar.set_postfix(frames=sum(r.frames for r in found_one.values()))
    report.results = [found_one[i] for i in range(len(plans))]
    return report


def record_and_mark(plan: RecordingPlan, root: Path, preset: Preset, lidar_config: LidarConfig,
                    progress: bool = False) -> RecordingResult:
    """[record_one][ipclab.sim.record.record_one], then its done marker, written last, atomically, with the
    listing of the recording's files that a rerun checks it against
    ([write_done][ipclab.sim.recording.write_done])."""
    result = record_one(plan, root, preset, lidar_config, preset.labels, progress)
    rec = plan.recording(root)
    write_done(root, rec, result, [rec.path])
    return result
