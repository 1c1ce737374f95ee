"""Ziegler-Nichols tuning of the two PIDs of Algorithm 1 (paper Sec. III-A;
[Conventions: control][conventions-control]).

The paper says its gains "were tuned experimentally using the Ziegler-Nichols method to ensure stability
without oscillation". This module holds the methods, pure functions for any SISO python-control plant:

- [ultimate_gain][ipclab.tuning.ultimate_gain]: the closed-loop method's Ku and Tu, from python-control's
  stability margins (the gain margin is Ku, the phase-crossover frequency wu gives Tu = 2 pi / wu);
- [ziegler_nichols][ipclab.tuning.ziegler_nichols]: the classic P / PI / PD / PID rules and the usual variants
  (Pessen integral, some overshoot, no overshoot);
- [reaction_curve][ipclab.tuning.reaction_curve] and
  [ziegler_nichols_open_loop][ipclab.tuning.ziegler_nichols_open_loop]: the open-loop method, K, L, T from the
  steepest tangent of the step response;
- [closed_loop_report][ipclab.tuning.closed_loop_report]: overshoot, rise and settling time, margins and
  stability of a tuned loop, continuous or sampled; [window_pid_tf][ipclab.tuning.window_pid_tf] /
  [standard_pid_tf][ipclab.tuning.standard_pid_tf] are the exact discrete transfer functions of
  [ipclab.pid.WindowPID][] and [ipclab.pid.StandardPID][].

[ipclab.drive][] applies them to the WHILL C2's two loops (the plants of [ipclab.vehicle][]).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import NamedTuple

import control as ct
import numpy as np

from ipclab.pid import PIDGains

DERIVATIVE_FILTER_N = 10.0  # derivative filter Tf = Td / N for the analysed continuous PID (textbook N) [-]
STABILITY_TOLERANCE = 1e-9  # closed-loop pole counts as stable if Re(p) < -tol (or |z| < 1 - tol) [-]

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


@dataclass(frozen=True)
class TunedGains:
    """PID gains from a tuning rule, in the parallel form Kp + Ki / s + Kd s.

    Attributes
    ----------
    kp, ki, kd : float
        Gains (ki = kp / ti [1/s], kd = kp td [s]).
    ti, td : float
        Integral time (inf = no integral) and derivative time [s].
    rule : str
    """

    kp: float
    ki: float
    kd: float
    ti: float
    td: float
    rule: str

    @property
    def pid(self) -> PIDGains:
        """As [ipclab.pid.PIDGains][] (SI, for [ipclab.pid.StandardPID][])."""
        return PIDGains(self.kp, self.ki, self.kd)


def is_stable(system: ct.LTI) -> bool:
    """True if every pole lies strictly in the left half-plane (continuous) or inside the unit circle.

    Parameters
    ----------
    system : ct.LTI
        Continuous or discrete system; margin ``STABILITY_TOLERANCE`` (marginal poles count as unstable).
    """
    poles = system.poles()
    if system.isdtime(strict=True):
        return bool(np.all(np.abs(poles) < 1.0 - STABILITY_TOLERANCE))
    return bool(np.all(poles.real < -STABILITY_TOLERANCE))


def _margins(loop: ct.LTI) -> tuple:
    # python-control warns when it falls back to its frequency-response method; that is expected here
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="stability_margins: Falling back", category=UserWarning)
        return ct.stability_margins(loop, returnall=True)


def _phase_crossings(loop: ct.LTI) -> list[tuple[float, float]]:
    """(gain margin, phase-crossover frequency) of every -180 deg crossing of ``loop``, sorted by gain."""
    gms, _, _, wpcs, _, _ = _margins(loop)
    crossings = [(float(g), float(w)) for g, w in zip(np.atleast_1d(gms), np.atleast_1d(wpcs))
                 if np.isfinite(g) and g > 0 and w > 0]
    # a sampled lag reaches -180 deg exactly at Nyquist, which python-control's search misses
    if loop.isdtime(strict=True):
        at_nyquist = complex(loop(-1.0))
        if at_nyquist.real < 0 and abs(at_nyquist.imag) <= 1e-9 * abs(at_nyquist):
            crossings.append((-1.0 / at_nyquist.real, math.pi / loop.dt))
    return sorted(crossings)


def _changes_stability(loop: ct.LTI, gain: float, to_unstable: bool) -> bool:
    below = is_stable(ct.feedback(gain * (1 - 1e-4) * loop, 1))
    above = is_stable(ct.feedback(gain * (1 + 1e-4) * loop, 1))
    return below and not above if to_unstable else above and not below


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
    crossings = _phase_crossings(plant)
    if not crossings:
        raise ValueError("the plant's phase never reaches -180 deg (no phase crossover), so no proportional "
                         "gain makes the loop oscillate: the Ziegler-Nichols ultimate gain does not exist")
    for gain, w in crossings:
        if _changes_stability(plant, gain, to_unstable=True):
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
        The fit of [reaction_curve][ipclab.tuning.reaction_curve]; needs L > 0.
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


def pid_tf(gains: PIDGains | TunedGains, derivative_filter: float = DERIVATIVE_FILTER_N
           ) -> ct.TransferFunction:
    """Continuous parallel PID C(s) = Kp + Ki / s + Kd s / (Tf s + 1), Tf = Td / N.

    Parameters
    ----------
    gains : PIDGains or TunedGains
        Kp, Ki [1/s], Kd [s] in SI units (per unit of the error).
    derivative_filter : float
        N, the derivative filter ratio Td / Tf [-].
    """
    s = ct.tf("s")
    controller = gains.kp + 0 * s
    if gains.ki:
        controller = controller + gains.ki / s
    if gains.kd:
        tf_ = (gains.kd / gains.kp) / derivative_filter if gains.kp else 0.0
        controller = controller + gains.kd * s / (tf_ * s + 1)
    return ct.tf(controller)


def window_pid_tf(gains: PIDGains, n: int, dt: float, error_scale: float = 1.0) -> ct.TransferFunction:
    """Exact z-domain transfer function of [ipclab.pid.WindowPID][].

    C(z) = s [Kp + (Ki / n) sum_{j=0}^{n-1} z^{-j} + Kd (1 - z^{-1})], an FIR filter (s = ``error_scale``):
    the reference form of [Conventions: control][conventions-control] (integral = mean of the last n errors,
    derivative = last difference).

    Parameters
    ----------
    gains : PIDGains
        Window-form gains (no time units).
    n, dt : int, float
        Window length [samples] and sample time [s].
    error_scale : float
        Factor applied to the error first (degrees * 0.075 = 4.297 per rad for the reference steering).
    """
    if int(n) != n or n < 1 or not dt > 0:
        raise ValueError(f"need an integer window n >= 1 and dt > 0, got n={n!r}, dt={dt!r}")
    num = np.zeros(max(n, 2))  # coefficients of z^{n-1} ... z^0 (z^1, z^0 for n = 1)
    num[:n] = gains.ki / n
    num[0] += gains.kp + gains.kd
    num[1] -= gains.kd
    den = np.zeros(max(n, 2))
    den[0] = 1.0
    return ct.tf(error_scale * num, den, dt)


def standard_pid_tf(gains: PIDGains, dt: float, derivative_time_constant: float = 0.0) -> ct.TransferFunction:
    """Exact z-domain transfer function of [ipclab.pid.StandardPID][] (running integral, unsaturated).

    C(z) = Kp + Ki dt / (1 - z^{-1}) + Kd (1 - z^{-1}) / (Tf + dt - Tf z^{-1}).

    Parameters
    ----------
    gains : PIDGains
        Kp, Ki [1/s], Kd [s] in SI units.
    dt, derivative_time_constant : float
        Sample time and Tf of the backward-Euler derivative filter [s] (Tf = 0: plain difference).
    """
    z = ct.tf([1, 0], [1], dt)
    tf_ = derivative_time_constant
    controller = gains.kp + 0 * z
    if gains.ki:
        controller = controller + gains.ki * dt * z / (z - 1)
    if gains.kd:
        controller = controller + gains.kd * (z - 1) / ((tf_ + dt) * z - tf_)
    return ct.tf(controller)


@dataclass(frozen=True)
class ClosedLoopReport:
    """Unit-step and robustness figures of a unity-feedback loop C P.

    Attributes
    ----------
    stable : bool
    overshoot : float
        Percent of the final value (NaN if unstable).
    rise_time, settling_time : float
        10-90% rise and 2% settling time [s] (NaN if unstable).
    gain_margin : float
        Factor by which the loop gain can rise before the loop goes unstable [-] (inf if never).
    lower_gain_margin : float
        Factor below which it goes unstable when lowered (0 if never; > 0 for a conditionally stable loop,
        e.g. a double integrator).
    phase_margin : float
        Smallest phase margin over the gain crossovers [deg] (inf if the gain never crosses 1).
    """

    stable: bool
    overshoot: float
    rise_time: float
    settling_time: float
    gain_margin: float
    lower_gain_margin: float
    phase_margin: float


def closed_loop_report(plant: ct.LTI, gains: PIDGains | TunedGains | ct.LTI,
                       derivative_filter: float = DERIVATIVE_FILTER_N) -> ClosedLoopReport:
    """Close the loop around ``plant`` with a PID and report its step response and margins.

    ``gains`` is either a controller already built (any LTI, e.g.
    [window_pid_tf][ipclab.tuning.window_pid_tf]) or PID gains in SI units: for a continuous plant the PID is
    [pid_tf][ipclab.tuning.pid_tf], for a sampled one [standard_pid_tf][ipclab.tuning.standard_pid_tf] with
    Tf = Td / N at the plant's sample time. Figures come from ``ct.step_info`` (2% settling) and
    ``ct.stability_margins`` of the open loop C P.

    Parameters
    ----------
    plant : ct.LTI
        SISO plant, continuous or discrete.
    gains : PIDGains, TunedGains or ct.LTI
        SI gains, or the controller itself (same time base as ``plant``).
    derivative_filter : float
        N for the derivative filter Tf = Td / N [-].

    Returns
    -------
    ClosedLoopReport
    """
    if isinstance(gains, ct.LTI):
        controller = gains
    elif plant.isdtime(strict=True):
        td = gains.kd / gains.kp if gains.kp else 0.0
        controller = standard_pid_tf(PIDGains(gains.kp, gains.ki, gains.kd), plant.dt, td / derivative_filter)
    else:
        controller = pid_tf(gains, derivative_filter)
    loop = controller * plant
    closed = ct.feedback(loop, 1)
    stable = is_stable(closed)
    upper, lower = math.inf, 0.0
    if stable:
        for gain, _ in _phase_crossings(loop):
            if gain > 1 and math.isinf(upper) and _changes_stability(loop, gain, to_unstable=True):
                upper = gain
            if gain < 1 and _changes_stability(loop, gain, to_unstable=False):
                lower = gain
    pms = np.atleast_1d(_margins(loop)[1])
    pm = float(np.min(pms)) if pms.size else math.inf
    if stable:
        info = ct.step_info(closed, SettlingTimeThreshold=0.02)
        figures = (float(info["Overshoot"]), float(info["RiseTime"]), float(info["SettlingTime"]))
    else:
        figures = (math.nan, math.nan, math.nan)
    return ClosedLoopReport(stable, *figures, upper if stable else math.nan, lower if stable else math.nan,
                            pm)
