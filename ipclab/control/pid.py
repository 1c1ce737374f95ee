"""The PID branch of DeepIPCv2's controller (paper Sec. III-A, Algorithm 1;
[Conventions: control][conventions-control]).

Two PIDs turn predicted waypoints into steering and throttle: a lateral one on the heading error to an aim
point, a longitudinal one on the speed error. The reference code uses a *window* PID (TransFuser's): it keeps
the last n errors (starting as zeros), its "integral" is their mean and its "derivative" the last difference,
with no dt. [WindowPID][ipclab.control.pid.WindowPID] is that form;
[StandardPID][ipclab.control.pid.StandardPID] is the textbook one in SI units (dt, integral anti-windup,
filtered derivative). [window_to_standard][ipclab.control.pid.window_to_standard] and its inverse convert
gains.

How the two forms relate, exactly:

- the window derivative e_k - e_{k-1} is Kd_s (e_k - e_{k-1}) / dt with Kd_s = Kd_w dt;
- the window mean (1/n) sum of the last n errors is Ki_s dt * (the same sum) with Ki_s = Ki_w / (n dt).
  That is a *moving* sum: a [StandardPID][ipclab.control.pid.StandardPID] with ``integral_window=n``
  reproduces a [WindowPID][ipclab.control.pid.WindowPID] step for step, forever; a running integral reproduces
  it only for the first n steps, while the window is still filling. After that the window forgets: the window
  mean of a constant error is the error itself, so the window PID has no integral action at all (its DC gain
  is Kp + Ki, finite) and cannot remove a steady-state error the way a true integral does.

Error scaling (decided here, because the paper gives its gains without units): Algorithm 1 writes
PID_Lat(theta - 90) in degrees; the reference code feeds the steering PID with degrees * 0.075 (4.297 per
radian), and the paper's gains differ from the code's only in Kp, so ipclab reads them as acting on that same
scaled error (preset ``"paper"``). The other readings: on plain degrees Kp = 1 would be 57 per radian, an
order of magnitude above the ultimate gain of ipclab's steering loop (unstable); on radians (preset
``"paper_radians"``) it sits near Ziegler-Nichols' "no overshoot" rule, 0.2 Ku. ipclab.control.tuning and
notebook 04 compare them. The speed error gamma - nu is used in m/s by all presets.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ipclab.control.vehicle import DT
from ipclab.control.whill import WHILL_C2
from ipclab.route.geodesy import wrap_angle

WINDOW = 15  # error window n of the reference PID (docs: Conventions, control)
DESIRED_SPEED_FACTOR = 1.75  # gamma = 1.75 * ||wp1 - wp2|| (Alg. 1), waypoints 1 s apart [1/s]
WHEEL_RADIUS = WHILL_C2.wheel_radius  # [m] Algorithm 1's r, one home: ipclab.control.vehicle
REFERENCE_STEER_SCALE = 0.075 * 180.0 / math.pi  # reference code: degrees * 0.075 -> 4.297 per rad [1/rad]
TRANSFUSER_STEER_SCALE = 180.0 / math.pi / 90.0  # TransFuser: degrees / 90 -> 0.637 per rad [1/rad]


@dataclass(frozen=True)
class PIDGains:
    """Proportional, integral and derivative gains (units set by the form and the error they act on)."""

    kp: float
    ki: float = 0.0
    kd: float = 0.0

    def __post_init__(self) -> None:
        for name in ("kp", "ki", "kd"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"PID gain {name} must be finite, got {getattr(self, name)!r}")

    def scaled(self, factor: float) -> PIDGains:
        """All three gains times ``factor`` (e.g. to fold an error scale into them)."""
        return PIDGains(self.kp * factor, self.ki * factor, self.kd * factor)


@dataclass(frozen=True)
class ControllerGains:
    """A named set of gains for both PIDs of Algorithm 1, in the window (reference) form.

    Attributes
    ----------
    steer, throttle : PIDGains
        Window-form gains.
    steer_error_scale : float
        Multiplies the heading error [rad] before the steering PID [1/rad].
    throttle_error_scale : float
        Multiplies the speed error [m/s] before the throttle PID [s/m].
    steer_window, throttle_window : int
        Window lengths n.
    throttle_error_limits : tuple of float, optional
        Clip of the raw speed error [m/s] before scaling (TransFuser's ``clip_delta``); None = no clip.
    source : str
        Where the numbers come from.
    """

    steer: PIDGains
    throttle: PIDGains
    steer_error_scale: float = REFERENCE_STEER_SCALE
    throttle_error_scale: float = 1.0
    steer_window: int = WINDOW
    throttle_window: int = WINDOW
    throttle_error_limits: tuple[float, float] | None = None
    source: str = ""

    def si_gains(self, dt: float = DT) -> tuple[PIDGains, PIDGains]:
        """Equivalent standard-form gains on the unscaled errors (see
        [window_to_standard][ipclab.control.pid.window_to_standard]).

        Returns
        -------
        (steer, throttle) : tuple of PIDGains
            Steering per rad (kp [1/rad], ki [1/(rad s)], kd [s/rad]); throttle per m/s likewise.
        """
        return (
            window_to_standard(self.steer, dt, self.steer_window, self.steer_error_scale),
            window_to_standard(self.throttle, dt, self.throttle_window, self.throttle_error_scale),
        )


GAIN_PRESETS: dict[str, ControllerGains] = {
    "paper": ControllerGains(
        PIDGains(1.00, 0.25, 0.15), PIDGains(2.50, 0.25, 0.50),
        source="DeepIPCv2 paper Sec. III-A, on the reference code's error scaling (degrees * 0.075)",
    ),
    "reference": ControllerGains(
        PIDGains(0.5, 0.25, 0.15), PIDGains(1.5, 0.25, 0.5),
        source="DeepIPCv2 reference code (steering on degrees * 0.075)",
    ),
    "paper_radians": ControllerGains(
        PIDGains(1.00, 0.25, 0.15), PIDGains(2.50, 0.25, 0.50), steer_error_scale=1.0,
        source="DeepIPCv2 paper Sec. III-A read on the heading error in radians (an alternative reading)",
    ),
    "transfuser": ControllerGains(
        PIDGains(1.25, 0.75, 0.3), PIDGains(5.0, 0.5, 1.0),
        steer_error_scale=TRANSFUSER_STEER_SCALE, steer_window=40, throttle_window=40,
        throttle_error_limits=(0.0, 0.25),
        source="TransFuser (Chitta et al.): angle in degrees / 90, n = 40, speed error clipped to [0, 0.25]",
    ),
}


def _check_error(error: float, scale: float, limits: tuple[float, float] | None) -> float:
    error = float(error)
    if not math.isfinite(error):
        raise ValueError(f"PID error must be finite, got {error}")
    if limits is not None:
        error = min(max(error, limits[0]), limits[1])
    return error * scale


def _check_common(error_scale: float, error_limits: tuple[float, float] | None) -> None:
    if not (math.isfinite(error_scale) and error_scale != 0):
        raise ValueError(f"error_scale must be finite and non-zero, got {error_scale!r}")
    if error_limits is not None and not error_limits[0] <= error_limits[1]:
        raise ValueError(f"error_limits must be (low, high) with low <= high, got {error_limits!r}")


class WindowPID:
    """The reference PID ([Conventions: control][conventions-control]; TransFuser's form): a window of the
    last n errors, no dt.

    u_k = Kp e_k + Ki mean(e_{k-n+1..k}) + Kd (e_k - e_{k-1}), the window starting as n zeros (so the first
    derivative is e_0 - 0), with e_k = ``error_scale`` * clip(error, ``error_limits``).

    Parameters
    ----------
    gains : PIDGains
    n : int
        Window length, >= 1.
    error_scale : float
        Multiplies the incoming error (the reference code's degrees * 0.075 is 4.297 per rad).
    error_limits : tuple of float, optional
        Clip of the raw error before scaling.
    """

    def __init__(
        self, gains: PIDGains, n: int = WINDOW, error_scale: float = 1.0,
        error_limits: tuple[float, float] | None = None,
    ) -> None:
        if int(n) != n or n < 1:
            raise ValueError(f"window length n must be an integer >= 1, got {n!r}")
        _check_common(error_scale, error_limits)
        self.gains, self.n = gains, int(n)
        self.error_scale, self.error_limits = float(error_scale), error_limits
        self.reset()

    def reset(self) -> None:
        """Refill the window with zeros."""
        self._window = np.zeros(self.n)
        self._previous = 0.0

    @property
    def window(self) -> np.ndarray:
        """The last n (scaled) errors, oldest first, shape (n,)."""
        return self._window.copy()

    def step(self, error: float) -> float:
        """Push one error and return the control output (unclipped)."""
        e = _check_error(error, self.error_scale, self.error_limits)
        self._window = np.roll(self._window, -1)
        self._window[-1] = e
        derivative, self._previous = e - self._previous, e
        g = self.gains
        return float(g.kp * e + g.ki * self._window.mean() + g.kd * derivative)


class StandardPID:
    """Discrete PID in SI units with integral anti-windup and a filtered derivative.

    u_k = Kp e_k + I_k + D_k with
    I_k = I_{k-1} + Ki dt e_k (rectangle rule, current error included), or, with ``integral_window=n``,
    Ki dt times the sum of the last n errors (a moving-window integral, the exact counterpart of
    [WindowPID][ipclab.control.pid.WindowPID]); and D the backward-Euler discretisation of Kd s / (Tf s + 1):
    D_k = Tf / (Tf + dt) D_{k-1} + Kd (e_k - e_{k-1}) / (Tf + dt) (Tf = 0: Kd (e_k - e_{k-1}) / dt).
    The output is clipped to ``output_limits``; against windup the integrator either stops integrating
    while saturated in the direction of the error (``"clamp"``, conditional integration) or is pulled back by
    (dt / Tt)(u - u_unsat) (``"back_calculation"``, Tt default sqrt(Ti Td), or Ti / 2 without D). A windowed
    integral cannot wind up (it is bounded by the window), so anti-windup does not apply to it.

    Parameters
    ----------
    gains : PIDGains
        kp [u/e], ki [u/(e s)], kd [u s/e].
    dt : float
        Sample time [s].
    output_limits : tuple of float
        (low, high) of the output.
    anti_windup : {"clamp", "back_calculation", "none"}
    tracking_time : float, optional
        Tt of back-calculation [s].
    derivative_time_constant : float
        Tf of the derivative filter [s]; 0 = unfiltered difference.
    integral_window : int, optional
        Use a moving-window integral over this many samples.
    error_scale, error_limits
        As in [WindowPID][ipclab.control.pid.WindowPID].
    """

    def __init__(
        self, gains: PIDGains, dt: float = DT, output_limits: tuple[float, float] = (-math.inf, math.inf),
        anti_windup: str = "clamp", tracking_time: float | None = None, derivative_time_constant: float = 0.0,
        integral_window: int | None = None, error_scale: float = 1.0,
        error_limits: tuple[float, float] | None = None,
    ) -> None:
        if not (math.isfinite(dt) and dt > 0):
            raise ValueError(f"dt must be a finite number > 0 [s], got {dt!r}")
        if anti_windup not in ("clamp", "back_calculation", "none"):
            raise ValueError(
                f"anti_windup must be 'clamp', 'back_calculation' or 'none', got {anti_windup!r}"
            )
        if not output_limits[0] < output_limits[1]:
            raise ValueError(f"output_limits must be (low, high) with low < high, got {output_limits!r}")
        if not derivative_time_constant >= 0:
            raise ValueError(f"derivative_time_constant must be >= 0 [s], got {derivative_time_constant!r}")
        if integral_window is not None and (int(integral_window) != integral_window or integral_window < 1):
            raise ValueError(f"integral_window must be None or an integer >= 1, got {integral_window!r}")
        _check_common(error_scale, error_limits)
        if tracking_time is None and gains.ki != 0 and gains.kp != 0:
            ti = gains.kp / gains.ki
            tracking_time = math.sqrt(ti * gains.kd / gains.kp) if gains.kd * gains.kp > 0 else ti / 2.0
        self.gains, self.dt, self.output_limits = gains, float(dt), output_limits
        self.anti_windup, self.tracking_time = anti_windup, tracking_time or dt
        self.derivative_time_constant, self.integral_window = float(derivative_time_constant), integral_window
        self.error_scale, self.error_limits = float(error_scale), error_limits
        self.reset()

    def reset(self) -> None:
        """Zero the integrator, the derivative filter and the error memory."""
        self.integral = 0.0
        self.derivative = 0.0
        self._previous = 0.0
        self._window = np.zeros(self.integral_window or 0)

    def step(self, error: float) -> float:
        """Take one error sample and return the (clipped) control output."""
        e = _check_error(error, self.error_scale, self.error_limits)
        g, dt, tf = self.gains, self.dt, self.derivative_time_constant
        self.derivative = (tf * self.derivative + g.kd * (e - self._previous)) / (tf + dt)
        self._previous = e
        low, high = self.output_limits
        if self.integral_window is not None:
            self._window = np.roll(self._window, -1)
            self._window[-1] = e
            self.integral = g.ki * dt * float(self._window.sum())
            return float(min(max(g.kp * e + self.integral + self.derivative, low), high))
        candidate = self.integral + g.ki * dt * e
        unsat = g.kp * e + candidate + self.derivative
        u = min(max(unsat, low), high)
        if self.anti_windup == "clamp" and u != unsat and (unsat - u) * g.ki * e > 0:
            candidate = self.integral  # saturated and the error would push further: hold the integrator
            u = min(max(g.kp * e + candidate + self.derivative, low), high)
        elif self.anti_windup == "back_calculation" and u != unsat:
            candidate += dt / self.tracking_time * (u - unsat)
        self.integral = candidate
        return float(u)


def window_to_standard(gains: PIDGains, dt: float, n: int, error_scale: float = 1.0) -> PIDGains:
    """Window-form gains to standard (SI) gains: Kp s, Ki s / (n dt), Kd s dt, with s = ``error_scale``.

    Exact against [StandardPID][ipclab.control.pid.StandardPID] with ``integral_window=n`` (and unfiltered
    derivative, no active output limits); against a running integral only for the first n steps (see the
    module docstring).
    """
    if not (dt > 0 and n >= 1):
        raise ValueError(f"need dt > 0 and n >= 1, got dt={dt}, n={n}")
    return PIDGains(gains.kp * error_scale, gains.ki * error_scale / (n * dt), gains.kd * error_scale * dt)


def standard_to_window(gains: PIDGains, dt: float, n: int, error_scale: float = 1.0) -> PIDGains:
    """Inverse of [window_to_standard][ipclab.control.pid.window_to_standard]: Kp / s, Ki n dt / s, Kd / (s
    dt)."""
    if not (dt > 0 and n >= 1) or error_scale == 0:
        raise ValueError(f"need dt > 0, n >= 1 and error_scale != 0, got dt={dt}, n={n}, scale={error_scale}")
    return PIDGains(gains.kp / error_scale, gains.ki * n * dt / error_scale, gains.kd / (error_scale * dt))


@dataclass(frozen=True)
class PIDControl:
    """Result of the PID branch of Algorithm 1.

    Attributes
    ----------
    steering : float
        [-1, 1], positive = left.
    throttle : float
        [0, 1].
    aim : ndarray, shape (2,)
        Aim point (wp1 + wp2) / 2, ego frame [m].
    theta : float
        atan2(aim_y, aim_x) [rad]; pi/2 = straight ahead.
    heading_error : float
        theta - pi/2 wrapped to [-pi, pi) [rad]; positive = aim to the left.
    desired_speed : float
        gamma = 1.75 ||wp1 - wp2|| [m/s].
    speed : float
        nu = r (w_l + w_r) / 2 [m/s].
    """

    steering: float
    throttle: float
    aim: np.ndarray = field(repr=False)
    theta: float
    heading_error: float
    desired_speed: float
    speed: float


def control_inputs(waypoints: np.ndarray, wheel_speeds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Checked float copies of waypoints (K >= 2, 2) [m] and wheel speeds (w_l, w_r) [rad/s]."""
    wp = np.asarray(waypoints, dtype=float)
    if wp.ndim != 2 or wp.shape[0] < 2 or wp.shape[1] != 2:
        raise ValueError(f"waypoints must have shape (K, 2) with K >= 2, got {wp.shape}")
    wheels = np.asarray(wheel_speeds, dtype=float)
    if wheels.shape != (2,):
        raise ValueError(f"wheel_speeds must have shape (2,) [w_l, w_r], got {wheels.shape}")
    if not (np.isfinite(wp[:2]).all() and np.isfinite(wheels).all()):
        raise ValueError("waypoints and wheel_speeds must be finite (got NaN or inf)")
    return wp, wheels


def waypoints_to_control(
    waypoints: np.ndarray, wheel_speeds: np.ndarray, steer_pid: WindowPID | StandardPID,
    throttle_pid: WindowPID | StandardPID, wheel_radius: float = WHEEL_RADIUS,
    speed_factor: float = DESIRED_SPEED_FACTOR,
) -> PIDControl:
    """The PID branch of Algorithm 1: waypoints and wheel speeds to steering and throttle.

    aim = (wp1 + wp2) / 2; theta = atan2(aim_y, aim_x); heading error = theta - 90 deg (positive = aim to
    the left = steer left), wrapped to [-180, 180) deg (the reference code does not wrap, which steers the
    wrong way for an aim point behind and to the left); gamma = ``speed_factor`` ||wp1 - wp2||;
    nu = mean(w_l, w_r) r; steering = clip(PID_Lat(heading error), -1, 1), throttle =
    clip(PID_Lon(gamma - nu), 0, 1). Both PIDs are stepped once (they keep their state between frames).

    Parameters
    ----------
    waypoints : ndarray, shape (K, 2), K >= 2
        Predicted waypoints in the ego frame (x right, y forward) [m]; wp1, wp2 are the first two.
    wheel_speeds : ndarray, shape (2,)
        (w_l, w_r) in rad/s.
    steer_pid, throttle_pid : WindowPID or StandardPID
        The lateral and longitudinal controllers (see
        [make_controllers][ipclab.control.pid.make_controllers]).
    wheel_radius, speed_factor : float
        r [m] and the factor of the desired speed [1/s].

    Returns
    -------
    PIDControl
    """
    wp, wheels = control_inputs(waypoints, wheel_speeds)
    aim = (wp[0] + wp[1]) / 2.0
    theta = math.atan2(aim[1], aim[0])
    heading_error = wrap_angle(theta - math.pi / 2.0)
    desired_speed = speed_factor * float(np.linalg.norm(wp[0] - wp[1]))
    speed = float(wheels.mean()) * wheel_radius
    steering = min(max(steer_pid.step(heading_error), -1.0), 1.0)
    throttle = min(max(throttle_pid.step(desired_speed - speed), 0.0), 1.0)
    return PIDControl(steering, throttle, aim, theta, heading_error, desired_speed, speed)


def make_controllers(preset: str | ControllerGains = "paper") -> tuple[WindowPID, WindowPID]:
    """Fresh (steering, throttle) window PIDs for a ``GAIN_PRESETS`` name or a ControllerGains."""
    if isinstance(preset, str):
        if preset not in GAIN_PRESETS:
            raise ValueError(f"unknown gain preset {preset!r}; expected one of {sorted(GAIN_PRESETS)}")
        preset = GAIN_PRESETS[preset]
    if not isinstance(preset, ControllerGains):
        raise TypeError(f"preset must be a name or ControllerGains, got {type(preset).__name__}")
    steer = WindowPID(preset.steer, preset.steer_window, preset.steer_error_scale)
    throttle = WindowPID(preset.throttle, preset.throttle_window, preset.throttle_error_scale,
                         preset.throttle_error_limits)
    return steer, throttle
