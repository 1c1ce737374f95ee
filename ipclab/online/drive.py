"""One closed-loop drive: a driver on a route of the simulated campus, with a safety driver beside it.

The loop of the paper's online test (Section IV, Table 5), frame by frame at 4 Hz:

1. the driver sees the frame (scan, GNSS, EKF heading, wheel speeds; the front camera's image too for a
   driver with ``uses_camera``, which alone makes the environment render it) and proposes a command;
2. the safety expert ([`ipclab.sim.expert.Expert`][ipclab.sim.expert.Expert] on the route's lane-centre path)
   decides what it would do, and the [`SafetyDriver`][ipclab.online.safety.SafetyDriver] decides who drives
   the frame;
3. the environment steps with the chosen command, so the next frame is the consequence of this one.

This is where the closed loop differs from the offline test: a wrong step changes the next observation, and
the errors of a behaviour-cloned model compound instead of being reset to the expert's state every frame.

[`drive_route`][ipclab.online.drive.drive_route] returns a [`DriveResult`][ipclab.online.drive.DriveResult]
(the numbers of Table 5 for one drive, JSON-ready) and a [`DriveLog`][ipclab.online.drive.DriveLog] (every
frame's pose and commands, for pictures).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np
from tqdm.auto import tqdm

from ipclab.control.vehicle import DT
from ipclab.online.safety import REASONS, SafetyDriver, SafetyRule
from ipclab.sim.env import FRAME_LIMIT_FACTOR, CampusEnv
from ipclab.sim.expert import Expert

FRAME_MARGIN = 40  # [frames] added to the frame limit (FRAME_LIMIT_FACTOR x the route at cruise speed)
DIGITS = 6  # decimals kept in results, so that summaries are identical across platforms


@dataclass
class DriveLog:
    """Every frame of one drive (T frames, frame 0 = the reset observation).

    Attributes
    ----------
    xy : ndarray, shape (T, 2)
        True position of the pose point, world east/north [m].
    heading : ndarray, shape (T,)
        True heading [rad, CCW from north].
    speed : ndarray, shape (T,)
        True speed [m/s].
    lateral : ndarray, shape (T,)
        Signed offset from the lane centre [m], positive left.
    progress : ndarray, shape (T,)
        Arc length along the route [m].
    steering, throttle : ndarray, shape (T,)
        The command applied after the frame (0 on the last frame).
    proposed_steering, proposed_throttle : ndarray, shape (T,)
        What the driver proposed.
    expert_drives : ndarray of bool, shape (T,)
        The safety driver drove the frame.
    collision : ndarray of bool, shape (T,)
        The frame ended in contact.
    waypoints : ndarray, shape (T, 3, 2)
        The driver's waypoints, ego frame [m] (NaN when it has none).
    command : ndarray of int, shape (T,)
        Algorithm 1's command (-1 when the driver has none).
    wheels : ndarray, shape (T, 2)
        True wheel speeds (w_l, w_r) [rad/s].
    mlp_steering, pid_steering : ndarray, shape (T,)
        A DeepIPCv2 driver's two steerings before Algorithm 1 blends them (NaN for other drivers, and on
        the last frame).
    branch : ndarray of str, shape (T,)
        The case of Algorithm 1 the driver took (``ipclab.deepipcv2.blend.BRANCH_*``; "" when it has none).
    bev : list of ndarray
        The BEV inputs, when the driver keeps them (``keep_bev``).
    """

    xy: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    lateral: np.ndarray
    progress: np.ndarray
    steering: np.ndarray
    throttle: np.ndarray
    proposed_steering: np.ndarray
    proposed_throttle: np.ndarray
    expert_drives: np.ndarray
    collision: np.ndarray
    waypoints: np.ndarray
    command: np.ndarray
    wheels: np.ndarray
    mlp_steering: np.ndarray | None = None
    pid_steering: np.ndarray | None = None
    branch: np.ndarray | None = None
    bev: list = field(default_factory=list, repr=False)

    ARRAYS = ("xy", "heading", "speed", "lateral", "progress", "steering", "throttle", "proposed_steering",
              "proposed_throttle", "expert_drives", "collision", "waypoints", "command", "wheels",
              "mlp_steering", "pid_steering", "branch")

    def __post_init__(self) -> None:
        frames = len(self.xy)
        for name in ("mlp_steering", "pid_steering"):
            if getattr(self, name) is None:
                setattr(self, name, np.full(frames, np.nan))
        if self.branch is None:
            self.branch = np.full(frames, "", dtype="<U32")

    def save(self, path) -> None:
        """Write the arrays (not the BEV images) as an ``.npz`` file, atomically."""
        from ipclab._atomic import atomic_write

        with atomic_write(path) as f:
            np.savez_compressed(f, **{k: getattr(self, k) for k in self.ARRAYS})

    @classmethod
    def load(cls, path) -> DriveLog:
        """Read a log [save][ipclab.online.drive.DriveLog.save] wrote (one without the controllers' split
        gets NaN and "" there)."""
        with np.load(path) as data:
            return cls(**{k: data[k] for k in cls.ARRAYS if k in data.files})


@dataclass
class DriveResult:
    """The numbers of one drive (what Table 5 counts, and more).

    Attributes
    ----------
    route, condition, driver : str
        The route's name, the recording condition (``noon0`` .. ``night2``) and the driver's name.
    completed : bool
        The vehicle reached the route's end within the frame limit.
    gave_up : bool
        The drive ended early: the safety driver could not resolve a deadlock
        ([`gave_up`][ipclab.online.safety.SafetyDriver.gave_up]).
    frames : int
        Frames driven (frame 0 included).
    distance : float
        Path length actually driven [m].
    duration : float
        Simulated time [s].
    mean_speed : float
        distance / duration [m/s].
    interventions : int
        Takeovers by the safety driver.
    intervention_time : float
        Time the safety driver drove [s].
    per_km : float
        Interventions per kilometre of the route covered (driven, and credited to the safety driver).
    collisions : int
        Contacts (frames at which one began), whoever drove.
    reasons : dict
        Interventions per reason (``ipclab.online.safety.REASONS``).
    events : list of dict
        Each intervention: start and end frame, reason, cause.
    max_lateral : float
        Largest |offset| from the lane centre [m].
    rms_lateral : float
        Root mean square offset from the lane centre [m].
    credited_distance, credited_time : float
        The rest of an unfinished route, counted as driven by the safety driver at the cruise speed [m], [s]
        (rule version 2; 0 for a completed drive). ``intervention_time`` and ``per_km`` include them.
    """

    route: str
    condition: str
    driver: str
    completed: bool
    gave_up: bool
    frames: int
    distance: float
    duration: float
    mean_speed: float
    interventions: int
    intervention_time: float
    per_km: float
    collisions: int
    reasons: dict
    events: list
    max_lateral: float
    rms_lateral: float
    credited_distance: float = 0.0
    credited_time: float = 0.0

    @property
    def total_time(self) -> float:
        """The drive's time with the credited rest of an unfinished route [s]."""
        return self.duration + self.credited_time

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict) -> DriveResult:
        return cls(**data)


def frame_limit(route_length: float, max_speed: float) -> int:
    """Frames after which an unfinished drive stops (the recorder's limit).

    ``ipclab.sim.env.FRAME_LIMIT_FACTOR`` times the route's frames at ``max_speed``
    [m/s], plus ``FRAME_MARGIN``.
    """
    return math.ceil(route_length / (max_speed * DT) * FRAME_LIMIT_FACTOR) + FRAME_MARGIN


def drive_route(env: CampusEnv, route, driver, condition: str = "noon0",
                seed: int | np.random.SeedSequence = 0, situations=(), rule: SafetyRule | None = None,
                max_frames: int | None = None, progress: bool = False,
                shadow: bool = False) -> tuple[DriveResult, DriveLog]:
    """Drive ``route`` with ``driver`` and a safety driver (module docstring).

    Parameters
    ----------
    env : CampusEnv
        Its world must hold the route.
    route : ipclab.sim.roads.Route
    driver : ipclab.online.drivers.Driver
    condition : str
        ``noon``, ``evening``, ``night``, optionally with a run digit (``noon0``).
    seed : int or SeedSequence
        Spawns the environment's, the driver's and the safety expert's streams.
    situations : sequence of ipclab.sim.situations.Situation
        Staged encounters on the route.
    rule : SafetyRule, optional
        The safety driver's rule (defaults of [`SafetyRule`][ipclab.online.safety.SafetyRule]).
    max_frames : int, optional
        Stop earlier than [`frame_limit`][ipclab.online.drive.frame_limit].
    progress : bool
        Show a tqdm bar of the route's progress [m].
    shadow : bool
        The offline test's situation, driven: the safety expert drives every frame while the driver sees
        each one and only proposes (``proposed_steering``, ``proposed_throttle`` in the log); no intervention
        is counted. The proposals are then judged on the expert's states, as the offline test judges them.

    Returns
    -------
    (DriveResult, DriveLog)
    """
    seq = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(int(seed))
    env_seed, driver_seed, safety_seed = seq.spawn(3)
    obs = env.reset(route, condition, seed=env_seed, situations=situations,
                    camera=bool(getattr(driver, "uses_camera", False)))
    lat, lon = route.gnss()
    driver.start_route(lat, lon, env, driver_seed)
    safety_expert = Expert(route.xy, params=env.params, seed=safety_seed)
    safety = SafetyDriver(rule or SafetyRule())
    limit = frame_limit(route.length, env.params.max_speed)
    if max_frames is not None:
        limit = min(limit, int(max_frames))
    rows, bev, split = [], [], []
    bar = tqdm(total=round(route.length), desc=route.name, unit="m", leave=False, disable=not progress)
    while True:
        bar.update(round(obs.progress) - bar.n)
        s = obs.state
        row = [s.x, s.y, s.heading, s.v, obs.lateral_offset, obs.progress, 0.0, 0.0, 0.0, 0.0, False,
               bool(obs.collision), s.w_l, s.w_r]
        if obs.done or obs.frame >= limit or safety.gave_up():
            rows.append((row, np.full((3, 2), np.nan), -1))
            split.append((math.nan, math.nan, ""))
            if not shadow:
                safety.finish(obs, completed=bool(obs.done))
            break
        act = driver.act(obs)
        expert = safety_expert.act(s, env.world, env.traffic)
        takeover = shadow or safety.decide(env, obs, act.steering, act.throttle, expert)
        steering, throttle = safety.command(env, expert) if takeover else (act.steering, act.throttle)
        row[6:11] = steering, throttle, act.steering, act.throttle, takeover
        wp = np.full((3, 2), np.nan) if act.waypoints is None else np.asarray(act.waypoints, float)[:3]
        rows.append((row, wp, act.command))
        mlp, pid = (getattr(act, name, None) for name in ("mlp_steering", "pid_steering"))
        split.append((math.nan if mlp is None else float(mlp), math.nan if pid is None else float(pid),
                      str(getattr(act, "branch", "") or "")))
        if act.bev is not None:
            bev.append(act.bev)
        obs = env.step(steering, throttle)
    bar.close()
    table = np.array([r for r, _, _ in rows], dtype=np.float64)
    log = DriveLog(xy=table[:, 0:2], heading=table[:, 2], speed=table[:, 3], lateral=table[:, 4],
                   progress=table[:, 5], steering=table[:, 6], throttle=table[:, 7],
                   proposed_steering=table[:, 8], proposed_throttle=table[:, 9],
                   expert_drives=table[:, 10].astype(bool), collision=table[:, 11].astype(bool),
                   waypoints=np.stack([w for _, w, _ in rows]),
                   command=np.array([c for _, _, c in rows], dtype=np.int64), wheels=table[:, 12:14],
                   mlp_steering=np.array([m for m, _, _ in split]), pid_steering=np.array([p for _, p,
                                                                                           _ in split]),
                   branch=np.array([b for _, _, b in split], dtype="<U32"), bev=bev)
    remaining = 0.0 if obs.done or safety.rule.version < 2 else route.length - obs.progress
    return summarize_drive(log, safety, route.name, condition, getattr(driver, "name", type(driver).__name__),
                           completed=bool(obs.done), gave_up=safety.gave_up(), remaining=remaining), log


def summarize_drive(log: DriveLog, safety: SafetyDriver, route: str, condition: str, driver: str,
                    completed: bool, gave_up: bool = False, remaining: float = 0.0) -> DriveResult:
    """The [`DriveResult`][ipclab.online.drive.DriveResult] of a finished drive, from its log and its
    safety driver; ``remaining`` [m] of an unfinished route are credited to the safety driver
    ([SafetyDriver.credit][ipclab.online.safety.SafetyDriver.credit])."""
    frames = len(log.xy)
    distance = float(np.sum(np.hypot(*np.diff(log.xy, axis=0).T))) if frames > 1 else 0.0
    duration = (frames - 1) * DT
    events = safety.interventions
    expert_frames = int(np.count_nonzero(log.expert_drives))
    collided = log.collision.astype(bool)
    collisions = int(np.count_nonzero(collided & ~np.concatenate([[False], collided[:-1]])))
    reasons = {r: sum(e.reason == r for e in events) for r in REASONS}
    lat = np.abs(log.lateral)

    def r(x: float) -> float:
        return round(float(x), DIGITS)

    credited_distance, credited_time = safety.credit(remaining)
    covered = distance + credited_distance
    return DriveResult(route, condition, driver, completed, gave_up, frames, r(distance), r(duration),
                       r(distance / duration if duration > 0 else 0.0), len(events),
                       r(expert_frames * DT + credited_time),
                       r(len(events) / (covered / 1000.0) if covered > 0 else 0.0), collisions, reasons,
                       [e.to_dict() for e in events], r(lat.max()), r(np.sqrt(np.mean(lat**2))),
                       r(credited_distance), r(credited_time))
