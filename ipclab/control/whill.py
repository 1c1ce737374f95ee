"""The WHILL Model C2's numbers and its kinematic maps (paper Sec. III-A, Fig. 5;
[Conventions: sensors and vehicle][conventions-sensors]).

The paper's controllers model the WHILL as a nonholonomic unicycle on two motorised rear wheels. This module
holds what that model needs before anything moves:

- [WhillC2][ipclab.control.whill.WhillC2] (and its instance ``WHILL_C2``): the vehicle's numbers, each with
  the reason it was chosen;
- [wheels_to_body][ipclab.control.whill.wheels_to_body] and
  [body_to_wheels][ipclab.control.whill.body_to_wheels]: wheel angular speeds [rad/s] to forward speed [m/s]
  and yaw rate [rad/s], and back;
- [controls_to_wheel_targets][ipclab.control.whill.controls_to_wheel_targets]: (steering, throttle) to the
  wheel-speed targets the motor controller tracks, saturated like the joystick.

The dynamics (the exact step, the linear plants of Algorithm 1's loops) are in [ipclab.control.vehicle][].
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class WhillC2:
    """Numbers of the WHILL Model C2 as ipclab models it.

    Only the wheel radius is given by the paper; the rest are chosen, and each field's comment says why.

    Attributes
    ----------
    wheel_radius : float
        Rear drive wheel radius r [m].
    track_width : float
        Distance b between the two drive wheels' contact points [m].
    max_speed : float
        Forward speed at throttle 1 [m/s].
    max_yaw_rate : float
        Yaw rate at steering +-1 [rad/s].
    max_wheel_speed : float
        Motor limit on each wheel's angular speed [rad/s].
    motor_time_constant : float
        Time constant tau of the first-order lag from wheel-speed target to wheel speed [s]; 0 = no lag.
    """

    wheel_radius: float = 0.15  # [m] the paper's number (Algorithm 1's r)
    # [m] The C2 is 0.554 m wide overall (WHILL spec sheet); less one tyre width (~0.07 m) between the
    # contact-patch centres. Chosen, not measured; the heading loop does not depend on it (see below).
    track_width: float = 0.48
    # [m/s] The paper states 1.25 m/s is the speed limit the platform imposed while recording. WHILL's
    # speed profile sets the top speed (the C2 can do 6 km/h); ipclab reads the recording as "full throttle
    # = the configured 4.5 km/h = 1.25 m/s". Algorithm 1's desired speed 1.75 * ||wp1 - wp2|| is about
    # 2.2 m/s on a straight, so the speed PID sits at throttle 1 there, which only works if 1 means 1.25 m/s.
    max_speed: float = 1.25
    # [rad/s] The joystick's x axis commands a turn rate, not a curvature (the chair spins on the spot with
    # throttle 0). 1 rad/s puts full steering at a 1.25 m turn radius at cruise speed: tighter than any
    # campus path, wider than the chair's 0.76 m minimum, and a 5 m corner at 1.25 m/s needs steering 0.25.
    max_yaw_rate: float = 1.0
    # [rad/s] The C2's 6 km/h hardware top speed at the wheel rim; never reached with the limits above.
    max_wheel_speed: float = 6.0 / 3.6 / 0.15
    # [s] Chosen, not measured: WHILL's drive controller ramps joystick changes for the passenger's comfort.
    # A lag of 0.6 s reaches 95% of a step in 3 tau = 1.8 s, much slower than the 0.25 s control period, so
    # the motors matter to both loops (they are why the PIDs need derivative action). 0.6 s lies inside the
    # range of tau for which the paper's gains keep both sampled loops stable (notebook 04, section 6).
    motor_time_constant: float = 0.6

    def __post_init__(self) -> None:
        for name in ("wheel_radius", "track_width", "max_speed", "max_yaw_rate", "max_wheel_speed"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
        if not (math.isfinite(self.motor_time_constant) and self.motor_time_constant >= 0):
            raise ValueError(f"motor_time_constant must be finite and >= 0, got {self.motor_time_constant!r}")


WHILL_C2 = WhillC2()


def check_finite(name: str, value: float) -> float:
    """``value`` as a float if it is finite; else a ValueError naming ``name``."""
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


def wheels_to_body(w_l: float, w_r: float, params: WhillC2 = WHILL_C2) -> tuple[float, float]:
    """Wheel angular speeds to body velocities of the unicycle.

    Parameters
    ----------
    w_l, w_r : float
        Left and right wheel angular speeds [rad/s].
    params : WhillC2

    Returns
    -------
    (v, omega) : tuple of float
        Forward speed r (w_l + w_r) / 2 [m/s] (Algorithm 1's measured speed nu) and yaw rate
        r (w_r - w_l) / b [rad/s].
    """
    r, b = params.wheel_radius, params.track_width
    return r * (w_l + w_r) / 2.0, r * (w_r - w_l) / b


def body_to_wheels(v: float, omega: float, params: WhillC2 = WHILL_C2) -> tuple[float, float]:
    """Body velocities to wheel angular speeds, the inverse of
    [wheels_to_body][ipclab.control.whill.wheels_to_body].

    Parameters
    ----------
    v, omega : float
        Forward speed [m/s] and yaw rate [rad/s], positive counter-clockwise.
    params : WhillC2

    Returns
    -------
    (w_l, w_r) : tuple of float
        (v - omega b / 2) / r and (v + omega b / 2) / r [rad/s].
    """
    r, half_b = params.wheel_radius, params.track_width / 2.0
    return (v - omega * half_b) / r, (v + omega * half_b) / r


def controls_to_wheel_targets(
    steering: float, throttle: float, params: WhillC2 = WHILL_C2
) -> tuple[float, float]:
    """Map (steering, throttle) to the wheel-speed targets the motor controller tracks.

    throttle -> v = throttle * max_speed, steering -> omega = steering * max_yaw_rate (positive = left),
    then [body_to_wheels][ipclab.control.whill.body_to_wheels]. Inputs outside their ranges saturate (steering
    to [-1, 1], throttle to [0, 1]), as the joystick does; if a wheel would exceed ``max_wheel_speed`` both
    are scaled down together, keeping the turn radius.

    Parameters
    ----------
    steering : float
        Steering level, positive = left; clipped to [-1, 1].
    throttle : float
        Throttle level; clipped to [0, 1].
    params : WhillC2

    Returns
    -------
    (w_l, w_r) : tuple of float
        Wheel-speed targets [rad/s].
    """
    steering = min(max(check_finite("steering", steering), -1.0), 1.0)
    throttle = min(max(check_finite("throttle", throttle), 0.0), 1.0)
    w_l, w_r = body_to_wheels(throttle * params.max_speed, steering * params.max_yaw_rate, params)
    peak = max(abs(w_l), abs(w_r))
    if peak > params.max_wheel_speed:
        w_l, w_r = w_l * params.max_wheel_speed / peak, w_r * params.max_wheel_speed / peak
    return w_l, w_r
