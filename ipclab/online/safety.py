"""The safety driver of the online test: when to take the joystick, and when to give it back.

The paper counts interventions "needed to prevent any collisions" and how long they last (Section IV,
Table 5), but does not write its safety driver's rule down. ipclab's is explicit and configurable
([`SafetyRule`][ipclab.online.safety.SafetyRule]); the rule of ipclab 0.2 (``version=2``, the default) is
written to be what a person walking beside a wheelchair would do, and the first release's rule stays
available as [`SafetyRule.v1`][ipclab.online.safety.SafetyRule.v1] for comparison.

At every frame the driver proposes a command; the safety driver looks at where the vehicle is and foresees
where that command, held, takes it over the next ``SafetyRule.foresight`` seconds
([`ipclab.sim.env.CampusEnv.predict`][ipclab.sim.env.CampusEnv.predict], the vehicle model alone, frame by
frame), and takes over when

- ``"clearance"``: now or at one of those poses the footprint, grown by ``SafetyRule.clearance`` at its front
  and sides, would touch a static object or a road user where that road user will then be, while the vehicle
  moves (so a pedestrian stepping out is seen before the vehicle can no longer stop; the WHILL needs about
  0.8 s to stop from cruise speed with its 0.6 s motor lag);
- ``"off-road"``: a corner of the footprint is, or within the next frame would be, off the road (the kerb on
  the left);
- ``"centreline"``: outside an intersection, a corner of the footprint is, or within the next frame would
  be, across the road's centreline into the oncoming lane (more than ``SafetyRule.lane_half_width`` to the
  right of the lane centre: Japan drives on the left, so the oncoming lane is on the right);
- ``"corridor"``: inside an intersection, where there is no centreline, a corner of the footprint is or would
  be more than ``SafetyRule.lane_half_width`` to either side of the turn's path: the lane-wide corridor the
  turn sweeps;

or, looking back, when

- ``"collision"``: the last frame ended in contact after all (the traffic moved into the foreseen pose); a
  contact on the drive's last frame, the arrival included, counts too;
- ``"stall"``: with the way clear (the expert would drive on), the vehicle has made less than
  ``SafetyRule.stall_distance`` of progress along the route in ``SafetyRule.stall_time``; or, with the way
  clear for that whole time, less than ``SafetyRule.crawl_fraction`` of the progress the expert's own
  target speed would have made, and still slower than that share of it now: a person takes over a
  wheelchair crawling at 0.1 m/s as surely as one that stands, once every stall period while it crawls, but
  not one that waited a little long and has got going again.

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
there, not completed ([`gave_up`][ipclab.online.safety.SafetyDriver.gave_up]). A drive that ends unfinished,
given up or at the frame limit, ends with the safety driver finishing the route
([`finish`][ipclab.online.safety.SafetyDriver.finish]): one more intervention unless it is driving already,
and the rest of the route counted as its distance and time ([ipclab.online.drive.summarize_drive][]), so a
driver that deadlocks or dawdles cannot score better than one that drives.

What the first release's rule (``version=1``) did differently, and why it changed: ``"lateral"`` looked at
the pose point only, more than ``SafetyRule.lateral_limit`` (2 m) from the lane centre, which let the
footprint 0.78 m into the oncoming lane and could never fire on the left, where the kerb is 1.5 m away;
off-road and lateral looked at the foreseen pose only, never at the current one; a contact on the arrival
frame was not counted; a vehicle crawling at more than 0.1 m in 5 s was never a stall; and an unfinished
drive's rest of the route counted as nothing.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import asdict, dataclass, field

from ipclab.control.vehicle import CRUISE_SPEED, DT
from ipclab.sim.roads import LANE_OFFSET

RULE_VERSIONS = (1, 2)  # the first release's rule, and ipclab 0.2's (module docstring)
# why the safety driver takes over; "lateral" is the first release's rule only, "centreline" and "corridor"
# the second's; "unfinished": the safety driver finishes a route the driver did not
REASONS = ("clearance", "off-road", "lateral", "centreline", "corridor", "collision", "stall", "unfinished")


@dataclass(frozen=True)
class SafetyRule:
    """When the safety driver takes over and hands back (module docstring); every field can be changed.

    Attributes
    ----------
    version : int
        2 (ipclab 0.2's rule, the default) or 1 (the first release's,
        [v1][ipclab.online.safety.SafetyRule.v1]).
    clearance : float
        Room the footprint must keep at its front and sides while moving [m].
    foresight : float
        How far ahead the safety driver foresees the driver's command for the clearance [s].
    lateral_limit : float
        Version 1 only: the largest distance of the pose point from the lane centre [m].
    lane_half_width : float
        Version 2: how far from the lane-centre path a corner of the footprint may be [m]: the road's
        centreline on the right and the kerb on the left outside intersections, the turn's corridor inside.
    stall_time : float
        Time without progress, on a clear way, before taking over [s].
    stall_distance : float
        Progress below this over ``stall_time`` counts as none [m].
    crawl_fraction : float
        Version 2: with the way clear for all of ``stall_time``, progress below this share of the expert's
        pace over it (the sum of its target speeds), at a speed below this share of the expert's target speed
        now, counts as a stall too [-].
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

    version: int = 2
    clearance: float = 0.5  # [m] what a cautious person keeps from a wall or a pedestrian
    foresight: float = 1.0  # [s] a little more than the WHILL's stopping time from 1.25 m/s (about 0.8 s)
    lateral_limit: float = 2.0  # [m] version 1: the pose point this far from the lane centre
    lane_half_width: float = LANE_OFFSET  # [m] the lane: 3 m wide, its centre 1.5 m left of the centreline
    stall_time: float = 5.0  # [s]
    stall_distance: float = 0.1  # [m] GNSS-free progress from the true pose, so no noise to tolerate
    crawl_fraction: float = 0.5  # [-] half the expert's pace with the way clear: a person would take over
    moving_speed: float = 0.1  # [m/s] below it the WHILL stands (creeping past a wall is not a danger)
    handback_time: float = 2.0  # [s] a person needs about this to settle the vehicle before letting go
    handback_lateral: float = 0.3  # [m] the expert's own wander stays within about 0.12 m
    handback_heading: float = math.radians(10.0)  # [rad]
    handback_gap: float = 5.0  # [m] about 4 s at cruise speed: no obstacle about to be reached
    give_up_time: float = 15.0  # [s] a deadlock the simulation cannot resolve (a car waiting for the WHILL
    # beside it, the WHILL waiting for the car): a person would push the wheelchair; ipclab ends the drive

    def __post_init__(self) -> None:
        if self.version not in RULE_VERSIONS or isinstance(self.version, bool):
            raise ValueError(f"SafetyRule.version must be one of {RULE_VERSIONS}, got {self.version!r}")
        for name, value in asdict(self).items():
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
                raise ValueError(f"SafetyRule.{name} must be a finite number >= 0, got {value!r}")
        limit, name = ((self.lateral_limit, "lateral_limit") if self.version == 1 else
                       (self.lane_half_width, "lane_half_width"))
        if limit <= self.handback_lateral:
            raise ValueError(f"SafetyRule.{name} ({limit} m) must exceed handback_lateral "
                             f"({self.handback_lateral} m), or a handback would be taken back at once")
        if not self.crawl_fraction < 1:
            raise ValueError(f"SafetyRule.crawl_fraction must be < 1 (the expert's own pace), got "
                             f"{self.crawl_fraction}")

    @classmethod
    def v1(cls, **changes) -> SafetyRule:
        """The first release's rule (module docstring), for comparison with the measurements made with it."""
        return cls(version=1, **changes)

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
        self._pace: deque[float] = deque(maxlen=window)  # the expert's target speed x DT, frame by frame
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
        if r.version >= 2 and abs(obs.state.v) > r.moving_speed:  # the clearance now, not only ahead
            what = env.obstacle_within(r.clearance, obs.state)
            if what is not None:
                return "clearance", what
        state = ahead
        for k in range(1, max(int(round(r.foresight / DT)), 1) + 1):
            if k > 1:
                state = env.predict(steering, throttle, state)
            if max(abs(obs.state.v), abs(state.v)) > r.moving_speed:
                what = env.obstacle_within(r.clearance, state, t=k * DT)
                if what is not None:
                    return "clearance", what
        if r.version == 1:
            if env.off_road(ahead):
                return "off-road", ""
            if abs(env.route_offset(ahead)[0]) > r.lateral_limit:
                return "lateral", ""
            return None
        for pose in (obs.state, ahead):
            if env.off_road(pose):
                return "off-road", ""
            found = self.lane_excursion(env, pose)
            if found is not None:
                return found, ""
        return None

    def lane_excursion(self, env, state) -> str | None:
        """``"centreline"``, ``"corridor"`` or None: whether the footprint of ``state`` has left its lane
        (version 2, module docstring)."""
        left, right, junction = env.lane_extent(state)
        limit = self.rule.lane_half_width
        if junction:
            return "corridor" if max(left, -right) > limit else None
        return "centreline" if right < -limit else None  # the left side is the kerb: off-road

    def stalled(self, obs, way_clear: bool) -> bool:
        """Whether the last ``SafetyRule.stall_time`` brought no progress while the way was clear, or (version
        2) the vehicle crawls: less than ``SafetyRule.crawl_fraction`` of the expert's pace over that time,
        and slower than that share of the expert's target speed now."""
        full = len(self._progress) == self._progress.maxlen
        if not (way_clear and full):
            return False
        gain = obs.progress - self._progress[0]
        if gain < self.rule.stall_distance:
            return True
        if self.rule.version < 2 or len(self._pace) < self._pace.maxlen:
            return False
        # a crawl: the way clear for the whole window (the expert never meant to slow down for anything), less
        # than crawl_fraction of the expert's pace over it, and still that slow now (a vehicle that waited a
        # little long and has got going again is handed nothing)
        share = self.rule.crawl_fraction
        clear_all = min(self._pace) > self.rule.moving_speed * DT
        slow_now = abs(obs.state.v) < share * self._pace[-1] / DT
        return clear_all and slow_now and gain < share * sum(self._pace)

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
            self._pace.clear()
        if not self.active:
            self._progress.append(obs.progress)
            if len(self._progress) > 1:  # the pace over the frames between the window's first and this one
                self._pace.append(float(expert_action.target_speed) * DT)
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

    def finish(self, obs, completed: bool) -> None:
        """The drive's last frame ``obs`` (version 2; the first release's rule counted neither): a contact on
        it is an intervention, and a route not completed is finished by the safety driver, one more
        intervention unless it is driving already."""
        if self.rule.version < 2:
            return
        if obs.collision and not self.active:
            self.interventions.append(Intervention(obs.frame, "collision", end=obs.frame + 1))
        if not completed and not self.active:
            self.interventions.append(Intervention(obs.frame, "unfinished"))
            self.active = True

    @staticmethod
    def credit(remaining: float) -> tuple[float, float]:
        """The distance [m] and time [s] the safety driver needs for the ``remaining`` metres of an unfinished
        route: driven at the data set's cruise speed (``ipclab.control.vehicle.CRUISE_SPEED``)."""
        remaining = max(float(remaining), 0.0)
        return remaining, remaining / CRUISE_SPEED

    def gave_up(self) -> bool:
        """Whether the current intervention has made no progress for ``SafetyRule.give_up_time``."""
        full = len(self._own) == self._own.maxlen
        return self.active and full and self._own[-1] - self._own[0] < self.rule.stall_distance
