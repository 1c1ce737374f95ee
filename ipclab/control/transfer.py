"""PID controllers as python-control transfer functions, and the loops they close (paper Sec. III-A;
[Conventions: control][conventions-control]).

What a tuning is judged by, for any SISO python-control plant, continuous or sampled:

- [pid_tf][ipclab.control.transfer.pid_tf]: the continuous parallel PID with a filtered derivative;
  [window_pid_tf][ipclab.control.transfer.window_pid_tf] and
  [standard_pid_tf][ipclab.control.transfer.standard_pid_tf]: the exact discrete transfer functions of
  [ipclab.control.pid.WindowPID][] and [ipclab.control.pid.StandardPID][];
- [is_stable][ipclab.control.transfer.is_stable] and the phase crossovers of a loop, which the Ziegler-Nichols
  ultimate gain is read from;
- [closed_loop_report][ipclab.control.transfer.closed_loop_report]: overshoot, rise and settling time, gain
  and phase margins and stability of the unity-feedback loop C P.

[TunedGains][ipclab.control.transfer.TunedGains] is the parallel-form result of a tuning rule. The rules
themselves (Ziegler-Nichols, closed and open loop) are in [ipclab.control.tuning][].
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import control as ct
import numpy as np

from ipclab.control.pid import PIDGains

DERIVATIVE_FILTER_N = 10.0  # derivative filter Tf = Td / N for the analysed continuous PID (textbook N) [-]
STABILITY_TOLERANCE = 1e-9  # closed-loop pole counts as stable if Re(p) < -tol (or |z| < 1 - tol) [-]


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
        """As [ipclab.control.pid.PIDGains][] (SI, for [ipclab.control.pid.StandardPID][])."""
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


def phase_crossings(loop: ct.LTI) -> list[tuple[float, float]]:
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


def changes_stability(loop: ct.LTI, gain: float, to_unstable: bool) -> bool:
    """Whether closing ``loop`` in unity feedback changes stability at ``gain``: stable just below it and
    unstable just above (``to_unstable``), or the other way round (0.01 % either side)."""
    below = is_stable(ct.feedback(gain * (1 - 1e-4) * loop, 1))
    above = is_stable(ct.feedback(gain * (1 + 1e-4) * loop, 1))
    return below and not above if to_unstable else above and not below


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
    """Exact z-domain transfer function of [ipclab.control.pid.WindowPID][].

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
    """Exact z-domain transfer function of [ipclab.control.pid.StandardPID][] (running integral, unsaturated).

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
    [window_pid_tf][ipclab.control.transfer.window_pid_tf]) or PID gains in SI units: for a continuous plant
    the PID is [pid_tf][ipclab.control.transfer.pid_tf], for a sampled one
    [standard_pid_tf][ipclab.control.transfer.standard_pid_tf] with Tf = Td / N at the plant's sample time.
    Figures come from ``ct.step_info`` (2% settling) and ``ct.stability_margins`` of the open loop C P.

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
        for gain, _ in phase_crossings(loop):
            if gain > 1 and math.isinf(upper) and changes_stability(loop, gain, to_unstable=True):
                upper = gain
            if gain < 1 and changes_stability(loop, gain, to_unstable=False):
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
