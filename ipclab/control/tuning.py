"""Ziegler-Nichols tuning of the two PIDs of Algorithm 1 (paper Sec. III-A;
[Conventions: control][conventions-control]).

The paper says its gains "were tuned experimentally using the Ziegler-Nichols method to ensure stability
without oscillation". This module holds the methods, pure functions for any SISO python-control plant:

- [ultimate_gain][ipclab.control.tuning.ultimate_gain]: the closed-loop method's Ku and Tu, from
  python-control's stability margins (the gain margin is Ku, the phase-crossover frequency wu gives Tu = 2 pi
  / wu);
- [ziegler_nichols][ipclab.control.tuning.ziegler_nichols]: the classic P / PI / PD / PID rules and the usual
  variants (Pessen integral, some overshoot, no overshoot);
- [reaction_curve][ipclab.control.tuning.reaction_curve] and
  [ziegler_nichols_open_loop][ipclab.control.tuning.ziegler_nichols_open_loop]: the open-loop method, K, L, T
  from the steepest tangent of the step response;
- [closed_loop_report][ipclab.control.transfer.closed_loop_report]: overshoot, rise and settling time, margins
  and stability of a tuned loop, continuous or sampled; [window_pid_tf][ipclab.control.transfer.window_pid_tf]
  / [standard_pid_tf][ipclab.control.transfer.standard_pid_tf] are the exact discrete transfer functions of
  [ipclab.control.pid.WindowPID][] and [ipclab.control.pid.StandardPID][]. These, with the stability test and
  [TunedGains][ipclab.control.transfer.TunedGains], live in [ipclab.control.transfer][].

[ipclab.control.tracking][] applies them to the WHILL C2's two loops (the plants of
[ipclab.control.vehicle][]).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import control as ct
import numpy as np

from ipclab.control.transfer import (
    TunedGains,
    changes_stability,
    is_stable,
    phase_crossings,
)

# Closed-loop rules: (Kp / Ku, Ti / Tu, Td / Tu); Ti None = no integral.
ZN_RULES: dict[str, tuple[float, float | None, float]] = {
    "p": (0.5, None, 0.0),  # Ziegler and Nichols (1942)
    "pi": (0.45, 1.0 / 1.2, 0.0),  # Ziegler and Nichols (1942)
    "pd": (0.8, None, 1.0 / 8.0),
    "classic_pid": (0.6, 0.5, 1.0 / 8.0),  # Ziegler and Nichols (1942)
    "pessen_integral": (0.7, 0.4, 0.15),  # Pessen (1994)
    "some_overshoot": (1.0 / 3.0, 0.5, 1.0 / 3.0),  # the usual "some overshoot" variant
    "no_overshoot": (0.2, 0.5, 1.0 / 3.0),  # the usual "no overshoot" variant
}
# Open-loop (reaction-curve) rules: (Kp K L / T, Ti / L, Td / L).
ZN_OPEN_LOOP_RULES: dict[str, tuple[float, float | None, float]] = {
    "p": (1.0, None, 0.0),
    "pi": (0.9, 1.0 / 0.3, 0.0),
    "pid": (1.2, 2.0, 0.5),
}


class UltimateGain(NamedTuple):
    """Ultimate gain Ku [controller units / plant output] and ultimate period Tu [s]."""

    ku: float
    tu: float

    @property
    def wu(self) -> float:
        """Phase-crossover (ultimate) frequency 2 pi / Tu [rad/s]."""
        return 2.0 * math.pi / self.tu


def ultimate_gain(plant: ct.LTI) -> UltimateGain:
    """Ultimate gain and period of the closed-loop Ziegler-Nichols method.

    Ku is the proportional gain at which the unity-feedback loop k P first becomes marginally stable: the gain
    margin at a phase crossover (phase -180 deg) of ``ct.stability_margins``; Tu = 2 pi / w_pc. Of all the
    crossovers, the lowest gain at which the loop actually goes from stable to unstable is taken (Pade
    approximations and sampled double integrators add spurious ones). For a sampled plant the Nyquist
    frequency, where a first-order lag's phase reaches -180 deg exactly, is checked too.

    Parameters
    ----------
    plant : ct.LTI
        SISO plant, continuous or discrete.

    Returns
    -------
    UltimateGain
        (ku, tu); ``.wu`` is the crossover frequency [rad/s].

    Raises
    ------
    ValueError
        If the phase never reaches -180 deg (e.g. a first-order lag: any gain is stable), or the loop never
        changes from stable to unstable as the gain rises.
    """
    if not isinstance(plant, ct.LTI) or plant.ninputs != 1 or plant.noutputs != 1:
        raise ValueError(f"plant must be a SISO python-control LTI system, got {plant!r}")
    crossings = phase_crossings(plant)
    if not crossings:
        raise ValueError("the plant's phase never reaches -180 deg (no phase crossover), so no proportional "
                         "gain makes the loop oscillate: the Ziegler-Nichols ultimate gain does not exist")
    for gain, w in crossings:
        if changes_stability(plant, gain, to_unstable=True):
            return UltimateGain(gain, 2.0 * math.pi / w)
    raise ValueError(f"no phase crossover where the loop goes from stable to unstable (gain margins "
                     f"{[g for g, _ in crossings]}): the loop is not stable at low gain")


def _rule_gains(kp: float, ti: float | None, td: float, rule: str) -> TunedGains:
    ti = math.inf if ti is None else ti
    return TunedGains(kp, 0.0 if math.isinf(ti) else kp / ti, kp * td, ti, td, rule)


def ziegler_nichols(ku: float, tu: float, rule: str = "classic_pid") -> TunedGains:
    """Closed-loop Ziegler-Nichols gains from Ku and Tu.

    Kp = a Ku, Ti = b Tu, Td = c Tu with (a, b, c) = ``ZN_RULES`` ``[rule]``, e.g. the classic PID
    (0.6, 1/2, 1/8), Pessen's integral rule (0.7, 2/5, 3/20), "no overshoot" (1/5, 1/2, 1/3).

    Parameters
    ----------
    ku : float
        Ultimate gain (> 0).
    tu : float
        Ultimate period [s] (> 0).
    rule : str
        A key of ``ZN_RULES``.

    Returns
    -------
    TunedGains
        Kp, Ki = Kp / Ti [1/s], Kd = Kp Td [s] in the plant's units, and Ti, Td [s].
    """
    if rule not in ZN_RULES:
        raise ValueError(f"unknown Ziegler-Nichols rule {rule!r}; expected one of {sorted(ZN_RULES)}")
    if not (math.isfinite(ku) and ku > 0 and math.isfinite(tu) and tu > 0):
        raise ValueError(f"ku and tu must be finite and > 0, got ku={ku}, tu={tu}")
    kp_ratio, ti_ratio, td_ratio = ZN_RULES[rule]
    return _rule_gains(kp_ratio * ku, None if ti_ratio is None else ti_ratio * tu, td_ratio * tu, rule)


@dataclass(frozen=True)
class ReactionCurve:
    """First-order-plus-dead-time fit K e^{-L s} / (T s + 1) from the steepest tangent of a step response.

    Attributes
    ----------
    gain : float
        K, final value of the unit step response [output / input].
    dead_time : float
        L, where the steepest tangent crosses the initial value [s].
    time_constant : float
        T = K / R, R the steepest slope [s].
    t_inflection, y_inflection, slope : float
        The tangent point and slope R.
    """

    gain: float
    dead_time: float
    time_constant: float
    t_inflection: float
    y_inflection: float
    slope: float


def reaction_curve(system: ct.LTI | ct.TimeResponseData, final_time: float | None = None,
                   points: int = 20001) -> ReactionCurve:
    """Fit K, L and T of the open-loop Ziegler-Nichols method from a unit step response.

    The steepest slope R of y(t) is found at t*; the tangent y* + R (t - t*) crosses y(0) at L = t* - (y* -
    y(0)) / R and reaches the final value K at L + T, so T = K / R. For a true FOPDT plant this is exact.

    Parameters
    ----------
    system : ct.LTI or ct.TimeResponseData
        A stable SISO plant (K = its DC gain), or a unit step response already computed, e.g. measured or
        with an exact dead time (K = its last value: let it settle). A Pade-approximated dead time distorts
        the early response (an even order jumps at once, an odd order undershoots), which biases L.
    final_time, points : float, int
        End [s] (default python-control's choice) and number of samples of the step response computed for
        an LTI ``system``.

    Returns
    -------
    ReactionCurve
        K [output / input], L and T [s], and the tangent point.
    """
    if isinstance(system, ct.TimeResponseData):
        resp = system
        gain = float(np.squeeze(resp.outputs)[-1])
    else:
        if not is_stable(system):
            raise ValueError("the reaction-curve method needs a stable (self-regulating) plant; this one has "
                             f"poles {np.round(system.poles(), 4)}")
        gain = float(np.real(ct.dcgain(system)))
        if final_time is None:
            final_time = float(ct.step_response(system).time[-1])
        resp = ct.step_response(system, T=np.linspace(0.0, final_time, points))
    t, y = np.asarray(resp.time, dtype=float), np.squeeze(np.asarray(resp.outputs, dtype=float))
    if t.ndim != 1 or y.shape != t.shape or t.size < 3:
        raise ValueError(f"need a SISO step response, >= 3 samples; got {t.shape} times, {y.shape} outputs")
    slopes = np.gradient(y, t)
    k = int(np.argmax(slopes * np.sign(gain)))
    slope = float(slopes[k])
    if slope == 0 or gain == 0:
        raise ValueError("the step response has no rise (zero gain or slope); cannot fit a reaction curve")
    dead_time = float(t[k] - (y[k] - y[0]) / slope)
    return ReactionCurve(gain, dead_time, float((gain - y[0]) / slope), float(t[k]), float(y[k]), slope)


def ziegler_nichols_open_loop(curve: ReactionCurve, rule: str = "pid") -> TunedGains:
    """Open-loop (reaction-curve) Ziegler-Nichols gains (``ZN_OPEN_LOOP_RULES``).

    P: Kp = T / (K L); PI: Kp = 0.9 T / (K L), Ti = L / 0.3; PID: Kp = 1.2 T / (K L), Ti = 2 L, Td = L / 2.

    Parameters
    ----------
    curve : ReactionCurve
        The fit of [reaction_curve][ipclab.control.tuning.reaction_curve]; needs L > 0.
    rule : {"p", "pi", "pid"}

    Returns
    -------
    TunedGains
        ``rule`` is ``"open_loop_" + rule``.
    """
    if rule not in ZN_OPEN_LOOP_RULES:
        raise ValueError(f"unknown open-loop rule {rule!r}; expected one of {sorted(ZN_OPEN_LOOP_RULES)}")
    if not curve.dead_time > 0:
        raise ValueError(f"the reaction-curve rules need a dead time L > 0, got {curve.dead_time}")
    a, ti_ratio, td_ratio = ZN_OPEN_LOOP_RULES[rule]
    kp = a * curve.time_constant / (curve.gain * curve.dead_time)
    ti = None if ti_ratio is None else ti_ratio * curve.dead_time
    return _rule_gains(kp, ti, td_ratio * curve.dead_time, "open_loop_" + rule)
