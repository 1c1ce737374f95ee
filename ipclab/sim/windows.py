"""Windows cut from a simulated test split: the bundled ``data_samples/campus_test`` (``samples`` preset).

A full test split (the ``campus`` preset's: 2 routes x 9 recordings, about 9,600 scored frames, 1.6 GB)
is too big for git, and the first seconds of each recording (what the bundle held before) score only a
standstill into a turn. The ``samples`` preset records the same test recordings (same routes, same seeds,
byte for byte) and keeps **windows** of them, chosen per condition (noon, evening, night) so that the
scored frames mix situations roughly as the full split does (paper Sec. IV-A scores every test frame alike):

- a **left turn** and a **right turn** (Algorithm 1's command, and the expert steering into the turn): the
  window starts ``turn_lead`` frames before the expert's steering passes ``TURN_STEERING``;
- an **obstacle stop** (the expert's target speed below ``STOP_SPEED`` for an obstacle in its path): the
  window holds ``stop_lead`` frames of slowing down and the first stopped frame(s);
- an **obstacle** passed without stopping (the expert slowing for a pedestrian or a parked car);
- **straight runs**: one window of ``straight_frames`` in every recording, at evenly spread places along
  the route, on frames with the straight command, no obstacle and little steering.

The full split's own mix (measured on the ``campus`` preset, seed 0): 83% straight driving, 7.4% turning
(3.2% left, 4.2% right), 6.3% near an obstacle, 0.8% stopped for one and 2.3% starting from the standstill
of a recording's first seconds. A condition's windows hold 74 scored frames, so one left turn, one right
turn and one stop are already more than their share: the stop window is kept to two frames, the turns to
their approach and first second.

Every window starts rolling: the vehicle has moved at ``rolling_speed`` or more for the ``rolling_frames``
(10 s) before it, so no window starts from, or in the transient just after, the standstill a recording
starts with. The left turn is cut from a recording of repeat 0 (``noon0``), the right turn from repeat 1,
the stop from repeat 2 and the obstacle from repeat 0 when they have one (else the next repeat in
``REPEAT_PREFERENCE``), so that each test run holds something besides straight driving; a kind that no
recording of the condition holds is left out.

Each window becomes its own recording folder, ``<condition>/<route>_<first frame>_<kind>/``, whose frames
are renumbered from ``00000`` and keep the source frames' bytes (meta, scan, lidseg: the odometry and
``sim_time`` therefore count from the full recording's start); its route file starts at the route point
the full recording's tracker steers towards at the window's first frame, so rp1, rp2 and the command are
the full split's too. The ``WAYPOINT_HORIZON`` frames after a window's scored frames supply the waypoint
ground truth (the poses 4, 8 and 12 frames ahead) and are never scored: they are written as meta only,
without a scan, unless ``WindowConfig.future_scans``. What differs from the full split is only the PIDs'
memory, which starts empty at each window as at each recording (Algorithm 1, ``ipclab.control.pid``).

[frame_facts][ipclab.sim.windows.frame_facts] reads what the choice needs from a recording's meta
mappings; [choose_windows][ipclab.sim.windows.choose_windows] makes the choice for one condition;
[ipclab.sim.cut][] drives and writes it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass

import numpy as np

from ipclab.control.whill import WHILL_C2
from ipclab.dataset.layout import heading_from_meta
from ipclab.route.route_points import RouteTracker, route_command

# [frames] the 3-s waypoint: 12 frames ahead (max of ipclab.dataset.driving.WAYPOINT_OFFSETS)
WAYPOINT_HORIZON = 12
TURN_STEERING = 0.1  # [-] |expert steering| from which a turn command's frame is turning (Alg. 1's 0.1)
STOP_SPEED = 0.05  # [m/s] an expert target speed below this, for an obstacle, is a stop (as the expert's)
WINDOW_KINDS = ("left", "right", "stop", "obstacle", "straight")  # window kinds, in the order they are chosen
# Test repeats (noon0, noon1, noon2: 0, 1, 2) each kind is cut from, first choice first.
REPEAT_PREFERENCE = {"left": (0, 1, 2), "right": (1, 2, 0), "stop": (2, 1, 0), "obstacle": (0, 2, 1)}


@dataclass(frozen=True)
class WindowConfig:
    """How a windowed preset cuts its test recordings (see the module docstring).

    Attributes
    ----------
    source : str
        The preset whose test split is cut (its routes, seeds and sensor settings are this preset's).
    turn_frames, turn_lead : int
        Scored frames of a turn window, and how many of them come before the steering passes
        ``TURN_STEERING`` (the approach under the turn command).
    stop_frames, stop_lead : int
        Scored frames of a stop window, and how many of them come before the first stopped frame.
    obstacle_frames : int
        Scored frames of an obstacle window: the expert slowing for (or passing) an obstacle without
        stopping.
    straight_frames : int
        Scored frames of the straight window of each recording.
    rolling_speed : float
        [m/s] least speed of the vehicle at a window's first frame and the ``rolling_frames`` before it.
    rolling_frames : int
        Frames before a window the vehicle must have been rolling: a window never starts from, or just
        after, the standstill a recording starts with.
    future_scans : bool
        Also write the scans of the ``WAYPOINT_HORIZON`` future-pose frames after each window (False: meta
        only; the layout's readers need no scan on frames that are never scored).
    """

    source: str = "campus"
    turn_frames: int = 7
    turn_lead: int = 4
    stop_frames: int = 2
    stop_lead: int = 1
    obstacle_frames: int = 4
    straight_frames: int = 9
    rolling_speed: float = 0.5
    rolling_frames: int = 40
    future_scans: bool = False

    def __post_init__(self) -> None:
        for name in ("turn_frames", "stop_frames", "obstacle_frames", "straight_frames"):
            if getattr(self, name) < 1:
                raise ValueError(f"WindowConfig.{name} must be >= 1, got {getattr(self, name)}")
        for name, total in (("turn_lead", "turn_frames"), ("stop_lead", "stop_frames")):
            if not 0 <= getattr(self, name) < getattr(self, total):
                raise ValueError(f"WindowConfig.{name} must be from 0 to {total} - 1, "
                                 f"got {getattr(self, name)}")
        if not self.rolling_speed >= 0:
            raise ValueError(f"WindowConfig.rolling_speed must be >= 0, got {self.rolling_speed}")
        if self.rolling_frames < 0:
            raise ValueError(f"WindowConfig.rolling_frames must be >= 0, got {self.rolling_frames}")

    def to_dict(self) -> dict:
        """Plain mapping of every field (for the data set's manifest)."""
        return asdict(self)


@dataclass(frozen=True)
class FrameFacts:
    """What the window choice reads from one recording, one entry per frame (T frames).

    Attributes
    ----------
    command : ndarray, shape (T,), int
        Algorithm 1's command (0 straight, 1 left, 2 right) from the recorded GNSS and EKF heading, as
        ``ipclab.dataset.driving`` computes it.
    route_index : ndarray, shape (T,), int
        Index of rp1 in the route's points after the frame's update
        ([RouteTracker][ipclab.route.route_points.RouteTracker]).
    steering : ndarray, shape (T,)
        The expert's recorded steering [-1, 1], positive left.
    speed : ndarray, shape (T,)
        [m/s] measured speed, the mean wheel speed times the wheel radius.
    obstacle : ndarray, shape (T,), bool
        The expert was slowing for an obstacle (meta ``sim_obstacle``).
    stop : ndarray, shape (T,), bool
        ... and its target speed was below ``STOP_SPEED``.
    """

    command: np.ndarray
    route_index: np.ndarray
    steering: np.ndarray
    speed: np.ndarray
    obstacle: np.ndarray
    stop: np.ndarray

    def __len__(self) -> int:
        return len(self.command)

    @property
    def scored(self) -> int:
        """Frames that have waypoint ground truth (all but the last ``WAYPOINT_HORIZON``)."""
        return max(len(self) - WAYPOINT_HORIZON, 0)


@dataclass(frozen=True)
class Window:
    """A window of one recording: ``scored`` frames from ``start``, then ``WAYPOINT_HORIZON`` future poses."""

    kind: str
    start: int
    scored: int

    @property
    def end(self) -> int:
        """One past the last frame written (scored frames and future poses)."""
        return self.start + self.scored + WAYPOINT_HORIZON

    def folder(self, route: str) -> str:
        """The window's recording folder name: ``route00_0297_right``."""
        return f"{route}_{self.start:04d}_{self.kind}"


def frame_facts(route_lat: Sequence[float], route_lon: Sequence[float], metas: Sequence[Mapping]
                ) -> FrameFacts:
    """The [FrameFacts][ipclab.sim.windows.FrameFacts] of a recording from its route and meta mappings.

    Parameters
    ----------
    route_lat, route_lon : sequence of float, length M
        The route points [deg], as written to ``<route>_routepoint_list.yml``.
    metas : sequence of mapping, length T
        Every frame's meta mapping in record order (``ipclab.sim.recording.frame_meta``).
    """
    tracker = RouteTracker(np.asarray(route_lat, float), np.asarray(route_lon, float))
    n = len(metas)
    command, index = np.zeros(n, np.int64), np.zeros(n, np.int64)
    for i, meta in enumerate(metas):
        rp1, rp2 = tracker.update(float(meta["ublox_latitude"]), float(meta["ublox_longitude"]),
                                  heading_from_meta(meta))
        command[i], index[i] = route_command(rp1, rp2), tracker.index
    wheels = np.array([meta["whill_LR_wheel_angular_velo"] for meta in metas], float).reshape(n, 2)
    obstacle = np.array([bool(meta.get("sim_obstacle")) for meta in metas], bool)
    target = np.array([float(meta.get("sim_target_speed", np.inf)) for meta in metas])
    return FrameFacts(command, index, np.array([float(m["whill_steering"]) for m in metas]),
                      wheels.mean(axis=1) * WHILL_C2.wheel_radius, obstacle, obstacle & (target < STOP_SPEED))


def _turn_window(facts: FrameFacts, kind: str, config: WindowConfig, taken: list[Window]) -> Window | None:
    """The first turn of a direction whose window fits the scored frames, starts rolling and is free."""
    command, sign = (1, 1.0) if kind == "left" else (2, -1.0)
    turning = (facts.command == command) & (sign * facts.steering >= TURN_STEERING)
    for onset in np.flatnonzero(turning & ~np.roll(turning, 1)):
        start = int(onset) - config.turn_lead
        if _fits(facts, start, config.turn_frames, config, taken):
            return Window(kind, start, config.turn_frames)
    return None


def _stop_window(facts: FrameFacts, config: WindowConfig, taken: list[Window]) -> Window | None:
    """The first obstacle stop whose window fits the scored frames, starts rolling and is free."""
    for onset in np.flatnonzero(facts.stop & ~np.roll(facts.stop, 1)):
        start = int(onset) - config.stop_lead
        if _fits(facts, start, config.stop_frames, config, taken):
            return Window("stop", start, config.stop_frames)
    return None


def _obstacle_window(facts: FrameFacts, config: WindowConfig, taken: list[Window]) -> Window | None:
    """The first stretch of obstacle frames without a stop that fills a window, starts rolling and is free."""
    n = config.obstacle_frames
    passing = facts.obstacle & ~facts.stop
    for start in range(facts.scored - n + 1):
        if passing[start:start + n].all() and _fits(facts, start, n, config, taken):
            return Window("obstacle", start, n)
    return None


def _fits(facts: FrameFacts, start: int, frames: int, config: WindowConfig, taken: Sequence[Window] = ()
          ) -> bool:
    """Whether ``frames`` scored frames from ``start`` lie in the scored part, start rolling and overlap none
    of ``taken``'s scored frames."""
    before = start - config.rolling_frames
    rolling = before >= 0 and bool((facts.speed[before:start + 1] >= config.rolling_speed).all())
    free = all(start + frames <= w.start or w.start + w.scored <= start for w in taken)
    return rolling and start + frames <= facts.scored and free


def _straight_window(facts: FrameFacts, taken: list[Window], place: float, config: WindowConfig
                     ) -> Window | None:
    """A straight window as near as possible to fraction ``place`` of the scored frames, clear of others."""
    n = config.straight_frames
    ok = (facts.command == 0) & ~facts.obstacle & (np.abs(facts.steering) < TURN_STEERING)
    for w in taken:  # keep clear of the other windows' scored frames
        ok[max(w.start - n, 0):w.start + w.scored] = False
    starts = [s for s in range(facts.scored - n + 1) if ok[s:s + n].all() and _fits(facts, s, n, config)]
    if not starts:
        return None
    target = place * (facts.scored - n)
    return Window("straight", min(starts, key=lambda s: (abs(s - target), s)), n)


def choose_windows(facts: Mapping[tuple[int, int], FrameFacts], config: WindowConfig
                   ) -> dict[tuple[int, int], list[Window]]:
    """Choose the windows of one condition's recordings (see the module docstring).

    Parameters
    ----------
    facts : mapping
        (repeat, route index) -> [FrameFacts][ipclab.sim.windows.FrameFacts] of every recording of one
        condition: repeat 0..2 is the test condition's digit (``noon0``..``noon2``).
    config : WindowConfig

    Returns
    -------
    dict
        (repeat, route index) -> windows in record order (a recording may get none). A kind that no
        recording holds (a condition without an obstacle stop) is left out.
    """
    keys = sorted(facts)
    out: dict[tuple[int, int], list[Window]] = {k: [] for k in keys}
    for kind, repeats in REPEAT_PREFERENCE.items():
        for key in sorted(keys, key=lambda k: (repeats.index(k[0]) if k[0] in repeats else len(repeats), k)):
            if kind in ("left", "right"):
                found = _turn_window(facts[key], kind, config, out[key])
            else:
                found = (_stop_window if kind == "stop" else _obstacle_window)(facts[key], config, out[key])
            if found is not None:
                out[key].append(found)
                break
    for i, key in enumerate(keys):  # one straight window a recording, spread along the route
        found = _straight_window(facts[key], out[key], (i + 1) / (len(keys) + 1), config)
        if found is not None:
            out[key].append(found)
    return {k: sorted(v, key=lambda w: w.start) for k, v in out.items()}
