"""Ziegler-Nichols applied to the WHILL C2's two PID loops, beside the published gains (paper Sec. III-A).

The methods live in [ipclab.control.tuning][] and the plants in [ipclab.control.vehicle][]; this module
applies them to the WHILL's sampled steering and throttle loops (notebook 04):

- [whill_ultimate_gains][ipclab.control.gains.whill_ultimate_gains] and
  [whill_zn_gains][ipclab.control.gains.whill_zn_gains]: Ku, Tu and the tuned gains of both loops;
- [whill_gain_table][ipclab.control.gains.whill_gain_table]: those gains next to the paper's, the reference
  code's and TransFuser's, each loop closed and reported;
- [zn_controllers][ipclab.control.gains.zn_controllers]: fresh standard PIDs for a rule name;
- [tuned_steering][ipclab.control.gains.tuned_steering] and
  [design_controllers][ipclab.control.gains.design_controllers]: ipclab's steering PD, designed for its
  margins on the identified steering loop ([ipclab.control.steering_loop][]), with the paper's throttle PID;
- [controllers][ipclab.control.gains.controllers]: the one resolver of a gains option (a preset, a
  ControllerGains or a rule), with [check_gains][ipclab.control.gains.check_gains] and
  [gain_names][ipclab.control.gains.gain_names], used by the command line, Algorithm 1's PID branch, the
  route follower, the tracking drives and the baselines.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

from ipclab.control.pid import (
    GAIN_PRESETS,
    REFERENCE_STEER_SCALE,
    WINDOW,
    ControllerGains,
    PIDGains,
    StandardPID,
    WindowPID,
    make_controllers,
    standard_to_window,
)
from ipclab.control.steering_loop import DESIGN_PREFIX, TUNED_DESIGN, DesignChoice, SteeringDesign
from ipclab.control.vehicle import DT, heading_plant, speed_plant
from ipclab.control.whill import WHILL_C2, WhillC2

if TYPE_CHECKING:
    from ipclab.control.transfer import ClosedLoopReport, TunedGains
    from ipclab.control.tuning import UltimateGain

# The Ziegler-Nichols side (ipclab.control.tuning, ipclab.control.transfer) is imported inside the functions
# that tune: python-control loads only when a rule is asked for, never for a drive with the published gains.

TUNING_RULES = ("classic_pid", "pessen_integral", "some_overshoot", "no_overshoot")  # applied to the WHILL
# ipclab's gains: the steering PD of ipclab.control.steering_loop.design_steering_pd on the WHILL's sampled
# loop
TUNED = "tuned"

Controller = WindowPID | StandardPID  # either PID form of ipclab.control.pid, as Algorithm 1 steps them


def whill_ultimate_gains(params: WhillC2 = WHILL_C2, dt: float = DT, discrete: bool = True
                         ) -> dict[str, UltimateGain]:
    """Ku and Tu of the WHILL's steering and throttle loops ([ipclab.control.tuning.ultimate_gain][]).

    Parameters
    ----------
    params : WhillC2
    dt : float
        Control period [s].
    discrete : bool
        Use the exactly sampled plants (default), not the continuous ones with a Pade hold delay.

    Returns
    -------
    dict
        ``{"steer": UltimateGain, "throttle": UltimateGain}``: Ku in steering per rad of aim-point error
        ([ipclab.control.vehicle.heading_plant][]) and throttle per m/s
        ([ipclab.control.vehicle.speed_plant][]).
    """
    from ipclab.control.tuning import ultimate_gain

    return {"steer": ultimate_gain(heading_plant(params, dt=dt, discrete=discrete)),
            "throttle": ultimate_gain(speed_plant(params, dt=dt, discrete=discrete))}


def whill_zn_gains(rule: str, params: WhillC2 = WHILL_C2, dt: float = DT) -> tuple[TunedGains, TunedGains]:
    """Ziegler-Nichols gains for the WHILL's sampled loops ([ipclab.control.tuning.ziegler_nichols][]).

    Parameters
    ----------
    rule : str
        A key of ``ipclab.control.tuning.ZN_RULES``.
    params : WhillC2
    dt : float
        Control period [s].

    Returns
    -------
    (steer, throttle) : tuple of TunedGains
        SI gains on the aim-point angle error [per rad] and on the speed error [per m/s].
    """
    from ipclab.control.tuning import ziegler_nichols

    ultimate = whill_ultimate_gains(params, dt)
    return (ziegler_nichols(*ultimate["steer"], rule=rule), ziegler_nichols(*ultimate["throttle"], rule=rule))


def zn_controllers(rule: str, params: WhillC2 = WHILL_C2, dt: float = DT) -> tuple[StandardPID, StandardPID]:
    """Fresh (steering, throttle) controllers tuned by a Ziegler-Nichols rule on the WHILL's sampled loops:
    [ipclab.control.pid.StandardPID][] pairs on radians and m/s, clipped to the actuator ranges, with clamping
    anti-windup and the derivative filtered at Tf = Td / N.

    Parameters
    ----------
    rule : str
        A key of ``ipclab.control.tuning.ZN_RULES``.
    params : WhillC2
    dt : float
        Control period [s].

    Returns
    -------
    (steer_pid, throttle_pid) : tuple of StandardPID
    """
    from ipclab.control.transfer import DERIVATIVE_FILTER_N
    from ipclab.control.tuning import ZN_RULES

    if rule not in ZN_RULES:
        raise ValueError(f"unknown Ziegler-Nichols rule {rule!r}; expected one of {sorted(ZN_RULES)}")
    steer, throttle = whill_zn_gains(rule, params, dt)
    return (StandardPID(steer.pid, dt, (-1.0, 1.0), derivative_time_constant=steer.td / DERIVATIVE_FILTER_N),
            StandardPID(throttle.pid, dt, (0.0, 1.0),
                        derivative_time_constant=throttle.td / DERIVATIVE_FILTER_N))


def design_controllers(design: SteeringDesign, dt: float = DT) -> tuple[StandardPID, WindowPID]:
    """Fresh controllers for a steering design: its PD as a [ipclab.control.pid.StandardPID][] on the
    aim-point error in radians (derivative filtered, output clipped to [-1, 1]), and the paper's window
    throttle PID (the speed loop does not weave; notebook 12).

    Parameters
    ----------
    design : SteeringDesign
        From [ipclab.control.steering_loop.design_steering_pd][].
    dt : float
        Control period [s].

    Returns
    -------
    (steer_pid, throttle_pid) : tuple
    """
    steer = StandardPID(design.gains, dt, (-1.0, 1.0),
                        derivative_time_constant=design.derivative_time_constant)
    return steer, make_controllers("paper")[1]


@lru_cache(maxsize=16)
def designed_steering(choice: DesignChoice, params: WhillC2 = WHILL_C2, dt: float = DT) -> SteeringDesign:
    """The steering PD of a design choice: [ipclab.control.steering_loop.design_steering_pd][] on the plant
    it names (the WHILL's yaw gain and lag from ``params``, its delay and waypoint gain) with its margins and
    noise gain. Computed once per choice, vehicle and period."""
    from ipclab.control.steering_loop import SteeringPlant, design_steering_pd

    plant = SteeringPlant(params.max_yaw_rate, params.motor_time_constant, choice.delay_frames,
                          choice.waypoint_gain, dt)
    return design_steering_pd(plant.aim_tf(), choice.phase_margin, choice.gain_margin,
                              noise_gain=choice.noise_gain)


def tuned_steering(params: WhillC2 = WHILL_C2, dt: float = DT) -> SteeringDesign:
    """The steering PD of the ``"tuned"`` gains: [designed_steering][ipclab.control.gains.designed_steering]
    of ``TUNED_DESIGN`` in [ipclab.control.steering_loop][] (the candidate chosen on the bundled network's
    online-validation drives, [ipclab.study.steering][])."""
    return designed_steering(TUNED_DESIGN, params, dt)


@dataclass(frozen=True)
class GainRow:
    """One line of the WHILL tuning table.

    Attributes
    ----------
    name : str
        Gain preset or Ziegler-Nichols rule.
    loop : str
        ``"steer"`` or ``"throttle"``.
    si : PIDGains
        Standard-form gains on the unscaled error (per rad, or per m/s).
    window : PIDGains
        The same in the reference window form (n = 15, steering error in degrees * 0.075); for a rule this is
        [ipclab.control.pid.standard_to_window][], exact only while the window fills.
    report : ClosedLoopReport
        The loop closed around the exactly sampled plant with the exact discrete controller.
    """

    name: str
    loop: str
    si: PIDGains
    window: PIDGains
    report: ClosedLoopReport


def whill_gain_table(params: WhillC2 = WHILL_C2, rules: tuple[str, ...] = TUNING_RULES,
                     dt: float = DT) -> list[GainRow]:
    """The paper's, the reference code's and TransFuser's gains next to Ziegler-Nichols tunings (WHILL).

    Each preset is closed around the sampled plant with its exact window controller
    ([ipclab.control.transfer.window_pid_tf][]), each rule with its standard-form PID; both are reported by
    [ipclab.control.transfer.closed_loop_report][].

    Parameters
    ----------
    params : WhillC2
    rules : tuple of str
        Ziegler-Nichols rules to add after the presets (keys of ``ipclab.control.tuning.ZN_RULES``).
    dt : float
        Control period [s].

    Returns
    -------
    list of GainRow
        Two rows (steer, throttle) per preset, then per rule.
    """
    from ipclab.control.transfer import closed_loop_report, window_pid_tf
    from ipclab.control.tuning import ziegler_nichols

    plants = {"steer": heading_plant(params, dt=dt, discrete=True),
              "throttle": speed_plant(params, dt=dt, discrete=True)}
    scales = {"steer": REFERENCE_STEER_SCALE, "throttle": 1.0}
    ultimate = whill_ultimate_gains(params, dt)
    rows = []
    for name, preset in GAIN_PRESETS.items():
        for loop, si in zip(("steer", "throttle"), preset.si_gains(dt)):
            window = getattr(preset, loop)
            n, scale = getattr(preset, f"{loop}_window"), getattr(preset, f"{loop}_error_scale")
            rows.append(GainRow(name, loop, si, window,
                                closed_loop_report(plants[loop], window_pid_tf(window, n, dt, scale))))
    for rule in rules:
        for loop in ("steer", "throttle"):
            tuned = ziegler_nichols(*ultimate[loop], rule=rule)
            window = standard_to_window(tuned.pid, dt, WINDOW, scales[loop])
            rows.append(GainRow(rule, loop, tuned.pid, window, closed_loop_report(plants[loop], tuned)))
    return rows


def gain_names() -> tuple[str, ...]:
    """Every name a ``gains`` option takes: the published presets (``GAIN_PRESETS``), then the
    Ziegler-Nichols rules ([ipclab.control.tuning][]'s ``ZN_RULES``) tuned on the WHILL's loops, then
    ipclab's ``"tuned"`` ([tuned_steering][ipclab.control.gains.tuned_steering])."""
    from ipclab.control.tuning import ZN_RULES  # deferred: python-control loads only when rules are asked for

    return (*GAIN_PRESETS, *ZN_RULES, TUNED)


def check_gains(gains: str | ControllerGains, presets_only: bool = False, name: str = "gains"
                ) -> str | ControllerGains:
    """``gains`` if it names PID gains: a ``GAIN_PRESETS`` name or a ControllerGains, or (unless
    ``presets_only``, for the window PIDs of the camera-LiDAR baselines) a Ziegler-Nichols rule name,
    ``"tuned"`` or a steering design's name (``design:...``, [ipclab.control.steering_loop.DesignChoice][]).

    Raises
    ------
    ValueError
        ``"<name> must be one of <the choices>, got <gains>"``.
    """
    if isinstance(gains, ControllerGains) or gains in GAIN_PRESETS:
        return gains
    if not presets_only and isinstance(gains, str) and gains.startswith(DESIGN_PREFIX):
        DesignChoice.parse(gains)  # a malformed design says what a design looks like
        return gains
    choices = tuple(GAIN_PRESETS) if presets_only else gain_names()
    if gains not in choices:
        raise ValueError(f"{name} must be one of {', '.join(choices)}, got {gains!r}")
    return gains


def controllers(gains: str | ControllerGains | SteeringDesign = "paper", params: WhillC2 = WHILL_C2,
                dt: float = DT) -> tuple[WindowPID | StandardPID, WindowPID | StandardPID]:
    """Fresh (steering, throttle) PIDs for any ``gains`` option: the one place a gains name is resolved (the
    command line, Algorithm 1's PID branch, the route follower, the tracking drives and the baselines).

    A ``GAIN_PRESETS`` name or a ControllerGains gives the reference window PIDs
    ([ipclab.control.pid.make_controllers][]); a Ziegler-Nichols rule name gives standard
    PIDs tuned on the WHILL's sampled loops ([zn_controllers][ipclab.control.gains.zn_controllers]);
    ``"tuned"`` gives ipclab's margin-designed steering PD
    ([tuned_steering][ipclab.control.gains.tuned_steering]), a ``design:...`` name
    ([ipclab.control.steering_loop.DesignChoice][]) the PD of that design, and a SteeringDesign its own PD
    ([design_controllers][ipclab.control.gains.design_controllers]). ``params`` and ``dt`` [s] are the
    vehicle and the control period a rule or the design tunes for.

    Raises
    ------
    ValueError
        For a name that is neither ([check_gains][ipclab.control.gains.check_gains]).
    """
    if isinstance(gains, SteeringDesign):
        return design_controllers(gains, dt)
    check_gains(gains)
    if isinstance(gains, ControllerGains) or gains in GAIN_PRESETS:
        return make_controllers(gains)
    if gains == TUNED:
        return design_controllers(tuned_steering(params, dt), dt)
    if gains.startswith(DESIGN_PREFIX):
        return design_controllers(designed_steering(DesignChoice.parse(gains), params, dt), dt)
    return zn_controllers(gains, params, dt)
