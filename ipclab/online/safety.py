"""The safety driver of the online test: when to take the joystick, and when to give it back.

The paper counts interventions "needed to prevent any collisions" and how long they last (Section IV,
Table 5), but does not write its safety driver's rule down. ipclab's is explicit and configurable
([`SafetyRule`][ipclab.online.safety.SafetyRule]).
At every frame the driver proposes a command; the safety driver foresees where that command, held, takes the
vehicle over the next ``SafetyRule.foresight`` seconds
([`ipclab.sim.env.CampusEnv.predict`][ipclab.sim.env.CampusEnv.predict], the vehicle model alone, frame by
frame) and takes over when

- ``"clearance"``: at one of those poses the footprint, grown by ``SafetyRule.clearance`` at its front and
  sides, would touch a static object or a road user where that road user will then be, while the vehicle
  moves (so a pedestrian stepping out is seen before the vehicle can no longer stop; the WHILL needs about
  0.8 s to stop from cruise speed with its 0.6 s motor lag);
- ``"off-road"``: a corner of the footprint would leave the road within the next frame;
- ``"lateral"``: the pose point would be more than ``SafetyRule.lateral_limit`` from the lane centre within
  the next frame;

or, looking back, when

- ``"collision"``: the last frame ended in contact after all (the traffic moved into the foreseen pose);
- ``"stall"``: the vehicle has made less than ``SafetyRule.stall_distance`` of progress along the route in
  ``SafetyRule.stall_time`` while the way is clear (the expert would drive on).

While it intervenes the expert ([`ipclab.sim.expert.Expert`][ipclab.sim.expert.Expert]) drives, and brakes
(throttle 0) while its own command would still bring the footprint into contact within the next frame
([`SafetyDriver.command`][ipclab.online.safety.SafetyDriver.command]). It hands back on the first frame at
which it has driven at least ``SafetyRule.handback_time``, the vehicle is within
``SafetyRule.handback_lateral`` of the lane centre and ``SafetyRule.handback_heading`` of its direction,
nothing is within the clearance, and the path ahead is free for ``SafetyRule.handback_gap``. The driver keeps
seeing every frame meanwhile (its route tracker and PID memories run on), so what it is handed back is the
present, not the moment it lost control.

When the safety driver's own driving makes no progress for ``SafetyRule.give_up_time`` (a car waiting for the
WHILL that stands in its way while the expert waits for the car: nothing here can reverse), the drive ends
there, not completed ([`gave_up`][ipclab.online.safety.SafetyDriver.gave_up]).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import asdict, dataclass, field

from ipclab.control.vehicle import DT

REASONS = ("clearance", "off-road", "lateral", "collision", "stall")  # why the safety driver takes over


@dataclass(frozen=True)
class SafetyRule:
    """When the safety driver takes over and hands back (module docstring); every field can be changed.

    Attributes
    ----------
    clearance : float
        Room the footprint must keep at its front and sides while moving [m].
    foresight : float
        How far ahead the safety driver foresees the driver's command for the clearance [s].
    lateral_limit : float
        Largest distance of the pose point from the lane centre [m].
    stall_time : float
        Time without progress, on a clear way, before taking over [s].
    stall_distance : float
        Progress below this over ``stall_time`` counts as none [m].
    moving_speed : float
        Faster than this (now or at the foreseen pose) counts as moving [m/s].
    handback_time : float
        Shortest intervention [s].
    handback_lateral : float
        Largest distance from the lane centre at handback [m].
    handback_heading : float
        Largest heading error at handback [rad].
    handback_gap : float
        The path must be free of obstacles this far ahead at handback [m].
    give_up_time : float
        The safety driver ends the drive when its own driving has made no progress for this long [s].
    """

    clearance: float = 0.5  # [m] what a cautious person keeps from a wall or a pedestrian
    foresight: float = 1.0  # [s] a little more than the WHILL's stopping time from 1.25 m/s (about 0.8 s)
    lateral_limit: float = 2.0  # [m] beyond this a WHILL on a 3 m lane is in the opposite lane
    stall_time: float = 5.0  # [s]
    stall_distance: float = 0.1  # [m] GNSS-free progress from the true pose, so no noise to tolerate
    moving_speed: float = 0.1  # [m/s] below it the WHILL stands (creeping past a wall is not a danger)
    handback_time: float = 2.0  # [s] a person needs about this to settle the vehicle before letting go
    handback_lateral: float = 0.3  # [m] the expert's own wander stays within about 0.12 m
    handback_heading: float = math.radians(10.0)  # [rad]
    handback_gap: float = 5.0  # [m] about 4 s at cruise speed: no obstacle about to be reached
    give_up_time: float = 15.0  # [s] a deadlock the simulation cannot resolve (a car waiting for the WHILL
    # beside it, the WHILL waiting for the car): a person would push the wheelchair; ipclab ends the drive

    def __post_init__(self) -> None:
        for name, value in asdict(self).items():
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
                raise ValueError(f"SafetyRule.{name} must be a finite number >= 0, got {value!r}")
        if self.lateral_limit <= self.handback_lateral:
            raise ValueError(f"SafetyRule.lateral_limit ({self.lateral_limit} m) must exceed "
                             f"handback_lateral ({self.handback_lateral} m), or a handback would be taken "
                             "back at once")

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass
class Intervention:
    """One takeover: the frames the expert drove, ``start`` inclusive to ``end`` exclusive (None: to the end
    of the drive), and why it began (one of ``REASONS``) and what triggered it
    (``"static"``, an actor
    kind, or ``""``)."""

    start: int
    reason: str
    cause: str = ""
    end: int | None = None

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass
class SafetyDriver:
    """The person behind the driver (module docstring): call
    [`decide`][ipclab.online.safety.SafetyDriver.decide] once a frame.

    Attributes
    ----------
    rule : SafetyRule
    interventions : list of Intervention
        Every takeover so far, in order.
    """

    rule: SafetyRule = field(default_factory=SafetyRule)
    interventions: list[Intervention] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        """A new drive: nobody has intervened yet."""
        self.interventions = []
        self.active = False
        self._since = 0  # frames driven by the expert in the current intervention
        window = max(int(round(self.rule.stall_time / DT)), 1)
        self._progress: deque[float] = deque(maxlen=window + 1)
        self._own: deque[float] = deque(maxlen=max(int(round(self.rule.give_up_time / DT)), 1) + 1)

    def hazard(self, env, obs, steering: float, throttle: float) -> tuple[str, str] | None:
        """Why the proposed command must not be driven, as (reason, cause), or None (module docstring).

        Parameters
        ----------
        env : ipclab.sim.env.CampusEnv
            The environment, at the state ``obs`` reports.
        obs : ipclab.sim.env.Observation
        steering, throttle : float
            The command proposed for the next frame.
        """
        r = self.rule
        if obs.collision:
            return "collision", ""
        ahead = env.predict(steering, throttle)
        state = ahead
        for k in range(1, max(int(round(r.foresight / DT)), 1) + 1):
            if k > 1:
                state = env.predict(steering, throttle, state)
            if max(abs(obs.state.v), abs(state.v)) > r.moving_speed:
                what = env.obstacle_within(r.clearance, state, t=k * DT)
                if what is not None:
                    return "clearance", what
        if env.off_road(ahead):
            return "off-road", ""
        if abs(env.route_offset(ahead)[0]) > r.lateral_limit:
            return "lateral", ""
        return None

    def stalled(self, obs, way_clear: bool) -> bool:
        """Whether the last ``SafetyRule.stall_time`` brought no progress while the way was clear."""
        full = len(self._progress) == self._progress.maxlen
        return way_clear and full and obs.progress - self._progress[0] < self.rule.stall_distance

    def may_hand_back(self, env, obs, expert_action) -> bool:
        """Whether the current intervention may end at this frame (module docstring)."""
        r = self.rule
        if self._since * DT < r.handback_time - 1e-9:
            return False
        if abs(obs.lateral_offset) > r.handback_lateral or abs(obs.heading_error) > r.handback_heading:
            return False
        if env.obstacle_within(r.clearance) is not None:
            return False
        obstacle = getattr(expert_action, "obstacle", None)
        return obstacle is None or obstacle.distance > r.handback_gap

    def command(self, env, expert_action) -> tuple[float, float]:
        """The safety driver's own (steering, throttle): the expert's, with the throttle cut to 0 while that
        command would still end the next frame in contact (a person brakes before a wall)."""
        ahead = env.predict(expert_action.steering, expert_action.throttle)
        if env.obstacle_within(0.0, ahead) is not None:
            return float(expert_action.steering), 0.0
        return float(expert_action.steering), float(expert_action.throttle)

    def decide(self, env, obs, steering: float, throttle: float, expert_action) -> bool:
        """Take over, hand back or carry on at this frame; returns True when the expert drives it.

        Parameters
        ----------
        env : ipclab.sim.env.CampusEnv
        obs : ipclab.sim.env.Observation
            This frame.
        steering, throttle : float
            The driver's proposal for it.
        expert_action : ipclab.sim.expert.ExpertAction
            What the expert would do (its ``target_speed`` tells whether the way is clear).
        """
        if self.active and self.may_hand_back(env, obs, expert_action):
            self.interventions[-1].end = obs.frame
            self.active = False
            self._progress.clear()
        if not self.active:
            self._progress.append(obs.progress)
            found = self.hazard(env, obs, steering, throttle)
            if found is None and self.stalled(obs, expert_action.target_speed > self.rule.moving_speed):
                found = ("stall", "")
            if found is not None:
                self.interventions.append(Intervention(obs.frame, *found))
                self.active, self._since = True, 0
        if self.active:
            self._since += 1
            self._own.append(obs.progress)
        else:
            self._own.clear()
        return self.active

    def gave_up(self) -> bool:
        """Whether the current intervention has made no progress for ``SafetyRule.give_up_time``."""
        full = len(self._own) == self._own.maxlen
        return self.active and full and self._own[-1] - self._own[0] < self.rule.stall_distance
