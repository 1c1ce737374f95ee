"""The WHILL Model C2 as a differential-drive unicycle (paper Sec. III-A, Fig. 5;
[Conventions: sensors and vehicle][conventions-sensors]).

The paper's controllers "assume the model of the robotic vehicle as a nonholonomic unicycle since it has
motorised rear wheels and omnidirectional front wheels". This module is the one source of that model for the
whole of ipclab (the simulator drives it too):

- [WhillC2][ipclab.control.whill.WhillC2] holds the vehicle's numbers, each with the reason it was chosen;
- [controls_to_wheel_targets][ipclab.control.whill.controls_to_wheel_targets] maps (steering, throttle) to
  wheel-speed targets, like the joystick does (both in [ipclab.control.whill][], with the wheel/body speed
  maps);
- [step][ipclab.control.vehicle.step] advances the pose and the wheels over one held control period,
  *exactly*: each wheel follows a first-order lag, solved in closed form, and the pose is integrated along the
  resulting path (a closed-form arc when the wheels are settled, so circles do not drift);
- [heading_plant][ipclab.control.vehicle.heading_plant] and [speed_plant][ipclab.control.vehicle.speed_plant]
  are the linear python-control models of the two loops the PIDs of Algorithm 1 close, linearised at 1.25 m/s
  with the 4 Hz sample-and-hold; [unicycle_nlsys][ipclab.control.vehicle.unicycle_nlsys] is the nonlinear
  model as a ``ct.nlsys``.

Closed-loop drives of this model along a route, with Algorithm 1's PID branch, are in
[ipclab.control.tracking][].

World frame: x east, y north [m]; heading counter-clockwise from north [rad], so the forward unit vector is
(-sin h, cos h).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np

from ipclab.control.whill import (
    WHILL_C2,
    WhillC2,
    check_finite,
    controls_to_wheel_targets,
    wheels_to_body,
)
from ipclab.route.geodesy import wrap_angle

if TYPE_CHECKING:  # python-control takes seconds to import; only the plant builders need it
    import control as ct

DT = 0.25  # control period of the recorded data and of Algorithm 1 [s] (4 Hz, paper Sec. III-B)
CRUISE_SPEED = 1.25  # speed the data set was driven at [m/s] (paper Sec. III-B)
AIM_LOOKAHEAD_TIME = 1.5  # aim point = mean of the 1 s and 2 s waypoints (Alg. 1) -> 1.5 s ahead [s]

_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(8)  # quadrature for the transient part of a step


@dataclass(frozen=True)
class VehicleState:
    """Pose and wheel speeds of the vehicle.

    Attributes
    ----------
    x, y : float
        Position east and north of the map origin [m].
    heading : float
        Heading counter-clockwise from north [rad], wrapped to [-pi, pi).
    w_l, w_r : float
        Left and right wheel angular speeds [rad/s].
    params : WhillC2
        The vehicle the speeds belong to (used by [v][ipclab.control.vehicle.VehicleState.v] and
        [omega][ipclab.control.vehicle.VehicleState.omega]).
    """

    x: float = 0.0
    y: float = 0.0
    heading: float = 0.0
    w_l: float = 0.0
    w_r: float = 0.0
    params: WhillC2 = field(default=WHILL_C2, repr=False)

    @property
    def v(self) -> float:
        """Forward speed v = r (w_l + w_r) / 2 [m/s]."""
        return wheels_to_body(self.w_l, self.w_r, self.params)[0]

    @property
    def omega(self) -> float:
        """Yaw rate omega = r (w_r - w_l) / b [rad/s], positive counter-clockwise."""
        return wheels_to_body(self.w_l, self.w_r, self.params)[1]

    @property
    def position(self) -> np.ndarray:
        """``[x, y]`` [m], shape (2,)."""
        return np.array([self.x, self.y])

    @property
    def forward(self) -> np.ndarray:
        """Forward unit vector ``(-sin h, cos h)`` in east/north, shape (2,)."""
        return np.array([-math.sin(self.heading), math.cos(self.heading)])


def _arc_displacement(v: float, omega: float, heading: float, dt: float) -> tuple[float, float]:
    """Exact displacement along an arc at constant (v, omega): the chord v dt sinc(phi/2) at h + phi/2."""
    phi = omega * dt
    chord = v * dt * float(np.sinc(phi / (2.0 * math.pi)))  # np.sinc(x) = sin(pi x) / (pi x); safe at 0
    mid = heading + phi / 2.0
    return -chord * math.sin(mid), chord * math.cos(mid)


def step(
    state: VehicleState, steering: float, throttle: float, dt: float, params: WhillC2 | None = None
) -> VehicleState:
    """Advance the vehicle by ``dt`` with (steering, throttle) held, solved exactly.

    Each wheel follows the first-order lag tau dw/dt = w* - w towards its target w* (from
    [controls_to_wheel_targets][ipclab.control.whill.controls_to_wheel_targets]), whose solution is
    w(t) = w* + (w0 - w*) exp(-t / tau). v and omega are linear in the wheel speeds, so they relax the same
    way and the heading integrates in closed form:
    h(t) = h0 + omega* t + (omega0 - omega*) tau (1 - exp(-t / tau)). The position is the integral of
    v(t) (-sin h(t), cos h(t)): when the wheels are already at their targets this is the exact arc (chord
    formula, well defined at omega = 0), otherwise an 8-point Gauss-Legendre quadrature on panels no wider
    than tau / 2, accurate to about 1e-12 m.

    Parameters
    ----------
    state : VehicleState
        Pose and wheel speeds at t.
    steering : float
        [-1, 1], positive = left (saturated).
    throttle : float
        [0, 1] (saturated).
    dt : float
        Hold time [s], > 0.
    params : WhillC2, optional
        Vehicle; defaults to ``state.params``.

    Returns
    -------
    VehicleState
        Pose and wheel speeds at t + dt, heading wrapped to [-pi, pi).
    """
    params = state.params if params is None else params
    dt = check_finite("dt", dt)
    if dt <= 0:
        raise ValueError(f"dt must be > 0 [s], got {dt}")
    for name in ("x", "y", "heading", "w_l", "w_r"):
        check_finite(f"state.{name}", getattr(state, name))
    target_l, target_r = controls_to_wheel_targets(steering, throttle, params)
    tau = params.motor_time_constant
    decay = math.exp(-dt / tau) if tau > 0 else 0.0
    w_l = target_l + (state.w_l - target_l) * decay
    w_r = target_r + (state.w_r - target_r) * decay
    v_t, om_t = wheels_to_body(target_l, target_r, params)
    v_0, om_0 = wheels_to_body(state.w_l, state.w_r, params)
    dv, dom = v_0 - v_t, om_0 - om_t
    if tau == 0 or (dv == 0 and dom == 0):
        dx, dy = _arc_displacement(v_t, om_t, state.heading, dt)
        heading = state.heading + om_t * dt
    else:
        panels = max(1, math.ceil(dt / (0.5 * tau)), math.ceil(dt * max(abs(om_0), abs(om_t)) / 0.25))
        edges = np.linspace(0.0, dt, panels + 1)
        half = np.diff(edges)[:, None] / 2.0
        s = (edges[:-1, None] + half * (_GL_NODES[None, :] + 1.0)).ravel()  # (panels * 8,) times [s]
        weights = (half * _GL_WEIGHTS[None, :]).ravel()
        lag = np.exp(-s / tau)
        v_s = v_t + dv * lag
        h_s = state.heading + om_t * s + dom * tau * (1.0 - lag)
        dx = float(np.sum(weights * -v_s * np.sin(h_s)))
        dy = float(np.sum(weights * v_s * np.cos(h_s)))
        heading = state.heading + om_t * dt + dom * tau * (1.0 - decay)
    return replace(state, x=state.x + dx, y=state.y + dy, heading=wrap_angle(heading), w_l=w_l, w_r=w_r,
                   params=params)


# ----------------------------------------------------------------------------------------------------------
# python-control models of the two loops of Algorithm 1
# ----------------------------------------------------------------------------------------------------------


def _hold_delay(dt: float, pade_order: int) -> ct.TransferFunction:
    """Pade approximation of the sample-and-hold's average delay dt / 2."""
    import control as ct

    num, den = ct.pade(dt / 2.0, pade_order)
    return ct.tf(num, den)


def heading_plant(
    params: WhillC2 = WHILL_C2,
    speed: float = CRUISE_SPEED,
    dt: float = DT,
    output: str = "aim",
    lookahead: float | None = None,
    pade_order: int = 3,
    discrete: bool = False,
) -> ct.TransferFunction:
    """Lateral plant closed by the steering PID, linearised about straight driving at ``speed``.

    steering -> omega is the motor lag max_yaw_rate / (tau s + 1) (steering commands a turn rate, so this
    does not depend on speed); omega -> heading psi is 1/s. With ``output="heading"`` that is the plant. With
    ``output="aim"`` (what the PID of Alg. 1 sees), the vehicle follows a straight path and aims at a point on
    it ``lookahead`` metres ahead: with psi the heading off the path and d the lateral offset (d' = v psi),
    the angle to the aim point is theta - 90 deg = -(psi + d / L) for small angles, so the regulated output is

        y = psi + d / L,   Y(s) / U(s) = max_yaw_rate (s + v / L) / (s^2 (tau s + 1)).

    The 4 Hz zero-order hold adds on average dt / 2 of delay, included as a Pade approximation; with
    ``discrete=True`` the plant is instead sampled exactly (``ct.c2d(..., "zoh")``).

    Parameters
    ----------
    params : WhillC2
    speed : float
        Forward speed v of the linearisation [m/s].
    dt : float
        Control period [s].
    output : {"aim", "heading"}
        Regulated output: the aim-point angle error seen by Alg. 1's steering PID, or the heading itself.
    lookahead : float, optional
        Aim distance L [m]; default ``AIM_LOOKAHEAD_TIME * speed`` (the mean of the 1 s and 2 s waypoints).
    pade_order : int
        Order of the Pade approximation of the hold delay.
    discrete : bool
        Return the exact zero-order-hold discretisation (sample time ``dt``) instead.

    Returns
    -------
    ct.TransferFunction
        Input steering [-], output [rad] (heading, or heading-plus-offset as seen at the aim point).
    """
    import control as ct

    if output not in ("aim", "heading"):
        raise ValueError(f"output must be 'aim' or 'heading', got {output!r}")
    if not speed > 0 or not dt > 0:
        raise ValueError(f"speed and dt must be > 0, got speed={speed}, dt={dt}")
    s = ct.tf("s")
    plant = params.max_yaw_rate / (params.motor_time_constant * s + 1) / s
    if output == "aim":
        lookahead = AIM_LOOKAHEAD_TIME * speed if lookahead is None else lookahead
        if not lookahead > 0:
            raise ValueError(f"lookahead must be > 0 [m], got {lookahead}")
        plant = plant * (s + speed / lookahead) / s
    if discrete:
        return ct.c2d(plant, dt, "zoh")
    return plant * _hold_delay(dt, pade_order)


def speed_plant(params: WhillC2 = WHILL_C2, dt: float = DT, pade_order: int = 3,
                discrete: bool = False) -> ct.TransferFunction:
    """Longitudinal plant closed by the throttle PID: throttle -> forward speed [m/s].

    V(s) / U(s) = max_speed / (tau s + 1), with the hold delay dt / 2 as a Pade approximation (or, with
    ``discrete=True``, the exact zero-order-hold discretisation). The mapping is linear, so it is the same at
    every operating point below saturation; at 1.25 m/s the throttle is at its limit of 1 (see
    [WhillC2][ipclab.control.whill.WhillC2]), and the linear model describes the deviations that bring it off
    it.

    Parameters
    ----------
    params, dt, pade_order, discrete
        As in [heading_plant][ipclab.control.vehicle.heading_plant].

    Returns
    -------
    ct.TransferFunction
        Input throttle [-], output forward speed [m/s].
    """
    import control as ct

    if not dt > 0:
        raise ValueError(f"dt must be > 0, got {dt}")
    s = ct.tf("s")
    plant = params.max_speed / (params.motor_time_constant * s + 1)
    if discrete:
        return ct.c2d(plant, dt, "zoh")
    return plant * _hold_delay(dt, pade_order)


def unicycle_nlsys(params: WhillC2 = WHILL_C2, name: str = "whill") -> ct.NonlinearIOSystem:
    """The nonlinear unicycle with motor lag as a continuous-time ``ct.nlsys``.

    The same equations as [step][ipclab.control.vehicle.step] (x' = -v sin h, y' = v cos h, h' = omega,
    tau w' = w* - w), left to python-control's ODE solver, e.g. for ``ct.input_output_response`` or
    interconnection with controllers.

    Parameters
    ----------
    params : WhillC2
        Needs ``motor_time_constant > 0``.
    name : str
        System name for interconnections.

    Returns
    -------
    ct.NonlinearIOSystem
        States = outputs (5,): ``x, y`` [m], ``heading`` [rad], ``w_l, w_r`` [rad/s]; inputs (2,):
        ``steering, throttle`` [-], saturated as in
        [controls_to_wheel_targets][ipclab.control.whill.controls_to_wheel_targets].
    """
    import control as ct

    tau = params.motor_time_constant
    if tau <= 0:
        raise ValueError("unicycle_nlsys needs motor_time_constant > 0 (the wheel speeds are states)")

    def updfcn(t, x, u, p):
        target_l, target_r = controls_to_wheel_targets(u[0], u[1], params)
        v, omega = wheels_to_body(x[3], x[4], params)
        return np.array(
            [-v * np.sin(x[2]), v * np.cos(x[2]), omega, (target_l - x[3]) / tau, (target_r - x[4]) / tau]
        )

    states = ["x", "y", "heading", "w_l", "w_r"]
    return ct.nlsys(updfcn, None, inputs=["steering", "throttle"], outputs=states, states=states, name=name)
