"""Ziegler-Nichols applied to the WHILL C2's two PID loops, beside the published gains (paper Sec. III-A).

The methods live in [ipclab.tuning][] and the plants in [ipclab.vehicle][]; this module applies them to the
WHILL's sampled steering and throttle loops (notebook 04):

- [whill_ultimate_gains][ipclab.drive_gains.whill_ultimate_gains] and
  [whill_zn_gains][ipclab.drive_gains.whill_zn_gains]: Ku, Tu and the tuned gains of both loops;
- [whill_gain_table][ipclab.drive_gains.whill_gain_table]: those gains next to the paper's, the reference
  code's and TransFuser's, each loop closed and reported;
- [whill_controllers][ipclab.drive_gains.whill_controllers]: fresh controllers for a preset or a rule name,
  which the closed-loop drives of [ipclab.drive][] step. Every name here is also importable from there.
"""

from __future__ import annotations

from dataclasses import dataclass

from ipclab.pid import (
    GAIN_PRESETS,
    REFERENCE_STEER_SCALE,
    WINDOW,
    PIDGains,
    StandardPID,
    WindowPID,
    make_controllers,
    standard_to_window,
)
from ipclab.tuning import (
    DERIVATIVE_FILTER_N,
    ZN_RULES,
    ClosedLoopReport,
    TunedGains,
    UltimateGain,
    closed_loop_report,
    ultimate_gain,
    window_pid_tf,
    ziegler_nichols,
)
from ipclab.vehicle import DT, WHILL_C2, WhillC2, heading_plant, speed_plant

TUNING_RULES = ("classic_pid", "pessen_integral", "some_overshoot", "no_overshoot")  # applied to the WHILL

Controller = WindowPID | StandardPID  # either PID form of ipclab.pid, as Algorithm 1 steps them


def whill_ultimate_gains(params: WhillC2 = WHILL_C2, dt: float = DT, discrete: bool = True
                         ) -> dict[str, UltimateGain]:
    """Ku and Tu of the WHILL's steering and throttle loops ([ipclab.tuning.ultimate_gain][]).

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
        ([ipclab.vehicle.heading_plant][]) and throttle per m/s ([ipclab.vehicle.speed_plant][]).
    """
    return {"steer": ultimate_gain(heading_plant(params, dt=dt, discrete=discrete)),
            "throttle": ultimate_gain(speed_plant(params, dt=dt, discrete=discrete))}


def whill_zn_gains(rule: str, params: WhillC2 = WHILL_C2, dt: float = DT) -> tuple[TunedGains, TunedGains]:
    """Ziegler-Nichols gains for the WHILL's sampled loops ([ipclab.tuning.ziegler_nichols][]).

    Parameters
    ----------
    rule : str
        A key of ``ipclab.tuning.ZN_RULES``.
    params : WhillC2
    dt : float
        Control period [s].

    Returns
    -------
    (steer, throttle) : tuple of TunedGains
        SI gains on the aim-point angle error [per rad] and on the speed error [per m/s].
    """
    ultimate = whill_ultimate_gains(params, dt)
    return (ziegler_nichols(*ultimate["steer"], rule=rule), ziegler_nichols(*ultimate["throttle"], rule=rule))


def whill_controllers(name: str, params: WhillC2 = WHILL_C2, dt: float = DT) -> tuple[Controller, Controller]:
    """Fresh (steering, throttle) controllers for a gain-preset name or a Ziegler-Nichols rule name.

    Presets give the reference window PIDs ([ipclab.pid.make_controllers][]); a rule gives
    [ipclab.pid.StandardPID][] pairs on radians and m/s, clipped to the actuator ranges, with clamping
    anti-windup and the derivative filtered at Tf = Td / N.

    Parameters
    ----------
    name : str
        A key of ``ipclab.pid.GAIN_PRESETS`` or of ``ipclab.tuning.ZN_RULES``.
    params : WhillC2
    dt : float
        Control period [s].

    Returns
    -------
    (steer_pid, throttle_pid) : tuple of WindowPID or StandardPID
    """
    if name in GAIN_PRESETS:
        return make_controllers(name)
    if name not in ZN_RULES:
        raise ValueError(f"unknown gain set {name!r}; expected a preset {sorted(GAIN_PRESETS)} or a "
                         f"Ziegler-Nichols rule {sorted(ZN_RULES)}")
    steer, throttle = whill_zn_gains(name, params, dt)
    return (StandardPID(steer.pid, dt, (-1.0, 1.0), derivative_time_constant=steer.td / DERIVATIVE_FILTER_N),
            StandardPID(throttle.pid, dt, (0.0, 1.0),
                        derivative_time_constant=throttle.td / DERIVATIVE_FILTER_N))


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
        [ipclab.pid.standard_to_window][], exact only while the window fills.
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
    ([ipclab.closed_loop.window_pid_tf][]), each rule with its standard-form PID; both are reported by
    [ipclab.closed_loop.closed_loop_report][].

    Parameters
    ----------
    params : WhillC2
    rules : tuple of str
        Ziegler-Nichols rules to add after the presets (keys of ``ipclab.tuning.ZN_RULES``).
    dt : float
        Control period [s].

    Returns
    -------
    list of GainRow
        Two rows (steer, throttle) per preset, then per rule.
    """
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
