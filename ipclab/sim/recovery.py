"""Recovery in the recorded data: the vehicle executes a perturbed command, the data set records the expert's.

A driver cloned from an expert that never leaves its lane centre has never seen what to do off it, so its
small errors compound (covariate shift: Ross and Bagnell, "Efficient Reductions for Imitation Learning",
AISTATS 2010). Two remedies perturb what the vehicle executes while the expert drives and keep the expert's
*clean* action as the label: DART (Laskey et al., "DART: Noise Injection for Robust Imitation Learning",
CoRL 2017) and the noise injection of conditional imitation learning (Codevilla et al., "End-to-end Driving
via Conditional Imitation Learning", ICRA 2018), which trains on the driver's corrections, not on the noisy
commands. ipclab does the same in [recovery_rollout][ipclab.sim.recovery.recovery_rollout]:

- the vehicle executes ``Perturbation.apply(expert command)``;
- the meta YAML records the expert's joystick at the state actually reached (``whill_steering``,
  ``whill_throttle``) and the executed command (``sim_executed_steering_throttle``);
- the odometry, hence the waypoint ground truth, is the trajectory actually driven.

The expert ([ipclab.sim.expert.Expert][]) never learns what was executed: its stick lag and wander run on
its own previous output, so its label is the action it gives at the reached state, not the perturbed one.

The perturbations imitate a person's hand rather than white noise (which mostly averages out in a 0.2 s stick
lag), one episode at a time, at Poisson rates per second
([RecoveryConfig][ipclab.sim.recovery.RecoveryConfig]):

- ``drift``: a steering offset ramped in slowly, held for 1-3 s and released, so the expert's correction
  back to the lane centre follows in the data;
- ``lag``: a late reaction, the executed command is the expert's of a few frames before (in curves it
  runs wide, then catches up);
- ``kick``: a short steering pulse, a heading error of 0.15-0.3 rad.

Bounds, so the excursions stay what a person would do: none while the expert sees an obstacle in its path,
below a speed (standing starts, stops), near the route's end, and an episode ends as soon as the vehicle is
``max_offset`` from its lane centre. With the lane 3 m wide and the WHILL 0.55 m wide that keeps it on its
side of the road.

The perturbation draws from its own random stream
([perturbation_seed][ipclab.sim.recovery.perturbation_seed]), so a recording without it is the same, bit
for bit, as one made before it existed.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ipclab.control.vehicle import DT

if TYPE_CHECKING:  # the simulator is imported when a drive starts: presets and the CLI stay light
    from ipclab.sim.env import CampusEnv, Observation
    from ipclab.sim.expert import Expert, ExpertAction
    from ipclab.sim.situations import Situation

RECOVERY_STREAM = 7_001  # spawn-key word of the perturbation's stream (SeedSequence.spawn uses 0, 1, ...)
PERTURBATION_KINDS = ("drift", "lag", "kick")  # perturbation episodes, in the order their rates are listed


@dataclass(frozen=True)
class RecoveryConfig:
    """How often, how hard and how long the hand perturbs the executed command.

    Attributes
    ----------
    drift_rate, lag_rate, kick_rate : float
        Poisson rate at which each kind of episode starts while none is active and none is suppressed [1/s].
    drift_amplitude : (float, float)
        Range of the held steering offset [-], drawn uniformly, on a random side.
    drift_ramp : float
        Time over which the offset grows linearly to its amplitude [s].
    drift_hold : (float, float)
        Range of the time it is then held before release [s].
    lag_frames : (int, int)
        Range of the reaction delay [frames] (inclusive): the executed command is the expert's from this
        many frames before.
    lag_duration : (float, float)
        Range of a late reaction's length [s].
    kick_amplitude : (float, float)
        Range of a heading kick's steering pulse [-], on a random side.
    kick_duration : float
        Length of the pulse [s].
    gap : float
        Least time between two episodes [s].
    max_offset : float
        An episode ends when the vehicle is, or will be within ``offset_horizon``, this far from its lane
        centre [m].
    offset_horizon : float
        How far ahead the offset is extrapolated from its rate of change for ``max_offset`` [s].
    min_speed : float
        No perturbation below this speed [m/s].
    end_margin : float
        No perturbation this close to the route's end [m].
    """

    drift_rate: float = 0.06  # [1/s] one drift every ~25 s of free driving: the main source of recoveries
    drift_amplitude: tuple[float, float] = (0.15, 0.4)  # [-] against pure pursuit: 0.25-0.65 m off centre
    drift_ramp: float = 1.0  # [s] a slow hand: no jerk a person would notice
    drift_hold: tuple[float, float] = (1.0, 3.0)  # [s] long enough to settle off centre, then let go
    lag_rate: float = 0.03  # [1/s] late reactions are rarer than drifts
    lag_frames: tuple[int, int] = (2, 4)  # [frames] 0.5-1.0 s, a distracted driver's reaction time
    lag_duration: tuple[float, float] = (1.0, 3.0)  # [s] until the driver is back in the loop
    kick_rate: float = 0.02  # [1/s] a bump or a twitch of the hand
    kick_amplitude: tuple[float, float] = (0.3, 0.6)  # [-] x 1 rad/s x kick_duration: 0.15-0.3 rad of heading
    kick_duration: float = 0.5  # [s] two frames
    gap: float = 3.0  # [s] the expert's correction (time constant ~ L_d / v = 1.6 s) is recorded whole
    max_offset: float = 0.8  # [m] the WHILL's edge then 0.4 m clear of the road edge or the centre line
    offset_horizon: float = 0.75  # [s] about how long the expert's correction takes to turn the vehicle
    min_speed: float = 0.8  # [m/s] not while starting, stopping or crawling through a tight turn
    end_margin: float = 15.0  # [m] the stop at the route's end stays clean

    def __post_init__(self) -> None:
        for name in ("drift_rate", "lag_rate", "kick_rate", "gap", "min_speed", "end_margin"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"RecoveryConfig.{name} must be a finite number >= 0, got {value}")
        for name in ("drift_ramp", "kick_duration", "max_offset", "offset_horizon"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"RecoveryConfig.{name} must be a finite number > 0, got {value}")
        for name in ("drift_amplitude", "drift_hold", "lag_frames", "lag_duration", "kick_amplitude"):
            lo, hi = getattr(self, name)
            if not 0 <= lo <= hi:
                raise ValueError(f"RecoveryConfig.{name} must be a range (lo, hi) with 0 <= lo <= hi, "
                                 f"got {getattr(self, name)}")

    @property
    def rates(self) -> np.ndarray:
        """(3,) start rates of `PERTURBATION_KINDS` [1/s]."""
        return np.array([self.drift_rate, self.lag_rate, self.kick_rate])

    def mean_frames(self, dt: float = DT) -> np.ndarray:
        """(3,) mean length of a drift, a lag and a kick episode [frames]."""
        drift = _frames(self.drift_ramp, dt) + _frames(0.5 * sum(self.drift_hold), dt)
        return np.array([drift, _frames(0.5 * sum(self.lag_duration), dt), _frames(self.kick_duration, dt)])

    def duty_cycle(self, dt: float = DT) -> float:
        """Expected fraction of unsuppressed frames that are perturbed.

        A renewal cycle is ``gap`` (no start), then a geometric wait with start probability
        p = 1 - exp(-sum(rates) dt) per frame ((1 - p) / p frames on average), then an episode of
        [mean_frames][ipclab.sim.recovery.RecoveryConfig.mean_frames] weighted by the rates:
        duty = n / (gap / dt + (1 - p) / p + n).
        """
        total = float(self.rates.sum())
        if total == 0.0:
            return 0.0
        p = 1.0 - math.exp(-total * dt)
        n = float(self.rates @ self.mean_frames(dt)) / total
        return n / (_frames(self.gap, dt) + (1.0 - p) / p + n)


def _frames(seconds: float, dt: float) -> int:
    return max(int(round(seconds / dt)), 1)


class Perturbation:
    """The hand's perturbation process: seeded, stateful, one episode at a time.

    Parameters
    ----------
    config : RecoveryConfig, optional
    seed : int or numpy.random.SeedSequence
        Seeds the episode draws: the same seed and inputs give the same executed commands.
    dt : float
        Frame period [s] (one call of ``apply`` per frame).

    Attributes
    ----------
    kind : str
        The episode that acted on the last command returned by ``apply`` (``"drift"``, ``"lag"``,
        ``"kick"``) or ``""``.
    """

    def __init__(self, config: RecoveryConfig | None = None, seed: int | np.random.SeedSequence = 0,
                 dt: float = DT) -> None:
        self.config = RecoveryConfig() if config is None else config
        self.dt = float(dt)
        self._seed = seed
        self.reset()

    def reset(self) -> None:
        """Back to the start: no episode, the same random stream as when built."""
        seq = self._seed if isinstance(self._seed, np.random.SeedSequence) else np.random.SeedSequence(
            int(self._seed))
        self._rng = np.random.default_rng(seq)
        self._history: deque[tuple[float, float]] = deque(maxlen=self.config.lag_frames[1] + 1)
        self.kind = ""
        self._episode = ""  # the active episode's kind
        self._frame = 0  # within the episode
        self._length = 0  # frames of the episode
        self._value = 0.0  # drift or kick amplitude [-], signed; lag in frames
        self._since = _frames(self.config.gap, self.dt)  # free frames since the last episode
        self._offset = None  # lateral offset at the last call [m]

    def _start(self) -> None:
        c, rng, dt = self.config, self._rng, self.dt
        rates = c.rates
        self._episode = PERTURBATION_KINDS[int(rng.choice(len(PERTURBATION_KINDS), p=rates / rates.sum()))]
        side = 1.0 if rng.random() < 0.5 else -1.0
        if self._episode == "drift":
            self._value = side * float(rng.uniform(*c.drift_amplitude))
            self._length = _frames(c.drift_ramp, dt) + _frames(float(rng.uniform(*c.drift_hold)), dt)
        elif self._episode == "lag":
            self._value = int(rng.integers(c.lag_frames[0], c.lag_frames[1] + 1))
            self._length = _frames(float(rng.uniform(*c.lag_duration)), dt)
        else:
            self._value = side * float(rng.uniform(*c.kick_amplitude))
            self._length = _frames(c.kick_duration, dt)
        self._frame = 0

    def _end(self) -> None:
        self._episode, self._since = "", 0

    def suppressed(self, offset: float, speed: float, remaining: float, obstacle: bool,
                   offset_rate: float = 0.0) -> bool:
        """Whether no perturbation may act now (module docstring: bounds); ``offset_rate`` in m/s."""
        c = self.config
        growing = offset * offset_rate > 0.0  # only a growing offset is extrapolated
        predicted = offset + offset_rate * c.offset_horizon if growing else offset
        return (obstacle or speed < c.min_speed or remaining < c.end_margin
                or max(abs(offset), abs(predicted)) >= c.max_offset)

    def apply(self, expert_steering: float, expert_throttle: float, *, offset: float = 0.0,
              speed: float = math.inf, remaining: float = math.inf,
              obstacle: bool = False) -> tuple[float, float]:
        """The command the vehicle executes this frame, given the expert's.

        Parameters
        ----------
        expert_steering, expert_throttle : float
            The expert's joystick output [-1, 1] (positive left) and [0, 1].
        offset : float
            Signed distance of the vehicle from its lane centre [m], positive left
            ([lateral_offset][ipclab.sim.recovery.lateral_offset]).
        speed : float
            Vehicle speed [m/s].
        remaining : float
            Path left to the route's end [m].
        obstacle : bool
            The expert sees an obstacle in its path (it may be slowing for it).

        Returns
        -------
        (float, float)
            Executed (steering, throttle), saturated to the joystick's ranges.
        """
        self._history.appendleft((float(expert_steering), float(expert_throttle)))
        steering, throttle = float(expert_steering), float(expert_throttle)
        rate = 0.0 if self._offset is None else (offset - self._offset) / self.dt
        self._offset = float(offset)
        self.kind = ""
        if self.suppressed(offset, speed, remaining, obstacle, rate):
            if self._episode:
                self._end()
            return steering, throttle
        if not self._episode:
            p = 1.0 - math.exp(-float(self.config.rates.sum()) * self.dt)
            if self._since < _frames(self.config.gap, self.dt) or not self._rng.random() < p:
                self._since += 1
                return steering, throttle
            self._start()
        self.kind = self._episode
        if self._episode == "drift":
            ramp = _frames(self.config.drift_ramp, self.dt)
            steering += self._value * min((self._frame + 1) / ramp, 1.0)
        elif self._episode == "lag":
            steering, throttle = self._history[min(int(self._value), len(self._history) - 1)]
        else:
            steering += self._value
        self._frame += 1
        if self._frame >= self._length:
            self._end()
        return min(max(steering, -1.0), 1.0), min(max(throttle, 0.0), 1.0)


def perturbation_seed(seed: np.random.SeedSequence) -> np.random.SeedSequence:
    """The perturbation's stream of a recording seeded with ``seed``: a sibling of its spawned children
    (spawn key + `RECOVERY_STREAM`), so the environment's and the expert's streams do not change."""
    return np.random.SeedSequence(seed.entropy, spawn_key=(*seed.spawn_key, RECOVERY_STREAM),
                                  pool_size=seed.pool_size)


def lateral_offset(path: np.ndarray, x: float, y: float, near: int | None = None, window: int = 40) -> float:
    """Signed distance [m] of (x, y) from a polyline, positive to the left of its direction.

    Parameters
    ----------
    path : ndarray, shape (K, 2), K >= 2
        Polyline in the world frame [m] (east, north).
    x, y : float
        The point [m].
    near : int, optional
        Search only the ``window`` segments on either side of this vertex (a path that passes a place twice
        is measured against the stretch being driven); None = the whole path.
    window : int
        Segments searched on either side of ``near``.

    Returns
    -------
    float
        Distance to the nearest segment, signed by the side: left of a segment heading h (CCW from north)
        is the normal (-cos h, -sin h).
    """
    path = np.asarray(path, dtype=np.float64)
    lo, hi = (0, len(path)) if near is None else (max(near - window, 0), min(near + window + 1, len(path)))
    a, b = path[lo:hi - 1], path[lo + 1:hi]
    d = b - a
    length2 = np.maximum(np.einsum("ij,ij->i", d, d), 1e-12)
    t = np.clip(((x - a[:, 0]) * d[:, 0] + (y - a[:, 1]) * d[:, 1]) / length2, 0.0, 1.0)
    px, py = x - (a[:, 0] + t * d[:, 0]), y - (a[:, 1] + t * d[:, 1])
    k = int(np.argmin(px * px + py * py))
    cross = d[k, 0] * py[k] - d[k, 1] * px[k]  # > 0: the point lies left of (counter-clockwise from) it
    return float(math.copysign(math.hypot(px[k], py[k]), cross))


@dataclass(frozen=True)
class RolloutFrame:
    """One frame of [recovery_rollout][ipclab.sim.recovery.recovery_rollout].

    Attributes
    ----------
    obs : Observation
        Frame k.
    action : ExpertAction
        The expert's decision on it: the recorded label.
    executed : (float, float)
        (steering, throttle) held until frame k + 1 (equal to the action's without a perturbation).
    perturbation : str
        The episode acting on it (``"drift"``, ``"lag"``, ``"kick"``) or ``""``.
    lateral_offset : float
        Distance of the vehicle from the expert's lane-centre path [m], positive left.
    expert : Expert
        The expert driving the rollout, as it is after deciding ``action`` (live: it goes on deciding; copy it
        to look ahead, as [intended_waypoints][ipclab.sim.intended.intended_waypoints] does).
    """

    obs: Observation
    action: ExpertAction
    executed: tuple[float, float]
    perturbation: str
    lateral_offset: float
    expert: Expert


def recovery_rollout(env: CampusEnv, route, condition: str = "noon", seed: int | np.random.SeedSequence = 0,
                     perturbation: Perturbation | None = None,
                     max_frames: int | None = None,
                     situations: Sequence[Situation] = ()) -> Iterator[RolloutFrame]:
    """Drive ``route`` with the expert, executing ``perturbation``'s command; yield what to record.

    ``situations`` (of [Situation][ipclab.sim.situations.Situation]) are staged on the route
    ([CampusEnv.reset][ipclab.sim.env.CampusEnv.reset]).

    The same drive as [ipclab.sim.env.expert_rollout][] (the same streams from ``seed``, the same frame
    limit), which it equals frame for frame when ``perturbation`` is None. The perturbation is reset first
    and seeded by its owner (a recording uses [perturbation_seed][ipclab.sim.recovery.perturbation_seed]).

    Yields
    ------
    RolloutFrame
    """
    from ipclab.sim.env import FRAME_LIMIT_FACTOR
    from ipclab.sim.expert import Expert

    seq = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(int(seed))
    # seq.spawn(2) without counting the children on seq: the same streams, however often seq is used
    env_seed, expert_seed = (np.random.SeedSequence(seq.entropy, spawn_key=(*seq.spawn_key, i),
                                                    pool_size=seq.pool_size) for i in range(2))
    obs = env.reset(route, condition, seed=env_seed, situations=situations)
    expert = Expert.from_gnss(env.world, *route.gnss(), params=env.params, seed=expert_seed)
    if perturbation is not None:
        perturbation.reset()
    limit = math.ceil(route.length / (env.params.max_speed * DT) * FRAME_LIMIT_FACTOR) + 40
    if max_frames is not None:
        limit = min(limit, int(max_frames))
    for _ in range(limit):
        action = expert.act(obs.state, env.world, env.traffic)
        k = int(np.searchsorted(expert.s, action.progress))
        offset = lateral_offset(expert.path, obs.state.x, obs.state.y, near=k)
        executed = (action.steering, action.throttle)
        if perturbation is not None:
            executed = perturbation.apply(action.steering, action.throttle, offset=offset, speed=obs.state.v,
                                          remaining=expert.length - action.progress,
                                          obstacle=action.obstacle is not None)
        kind = perturbation.kind if perturbation is not None else ""
        yield RolloutFrame(obs, action, executed, kind, offset, expert)
        if obs.done:
            return
        obs = env.step(*executed)
