"""Tests of ipclab.control.vehicle: exact unicycle, motor lag, plants."""

import math

import control as ct
import numpy as np
import pytest

from ipclab.control.vehicle import VehicleState, heading_plant, speed_plant, step, unicycle_nlsys
from ipclab.control.whill import WHILL_C2, WhillC2, body_to_wheels, controls_to_wheel_targets, wheels_to_body
from ipclab.route.geodesy import wrap_angle


def test_constant_wheel_speeds_trace_the_exact_circle():
    w_l, w_r = 5.0, 7.0  # rad/s
    b, r = WHILL_C2.track_width, WHILL_C2.wheel_radius
    radius = b / 2 * (w_r + w_l) / (w_r - w_l)  # hand formula: 0.24 * 12 / 2 = 1.44 m
    assert radius == pytest.approx(1.44)
    v, omega = wheels_to_body(w_l, w_r)
    steering, throttle = omega / WHILL_C2.max_yaw_rate, v / WHILL_C2.max_speed
    assert controls_to_wheel_targets(steering, throttle) == pytest.approx((w_l, w_r))
    state = VehicleState(w_l=w_l, w_r=w_r)
    centre = np.array([-radius, 0.0])  # turning left from heading north at the origin: centre to the west
    points, headings = [], []
    for _ in range(400):  # 100 s, about 11 laps
        state = step(state, steering, throttle, 0.25)
        points.append(state.position)
        headings.append(state.heading)
    dist = np.linalg.norm(np.array(points) - centre, axis=1)
    np.testing.assert_allclose(dist, radius, atol=1e-9)
    # and the angle travelled is omega * t exactly
    omega_hand = r * (w_r - w_l) / b
    assert headings[-1] == pytest.approx(wrap_angle(omega_hand * 100.0), abs=1e-9)


def test_straight_line_at_zero_yaw_rate():
    state = VehicleState(heading=math.radians(30), w_l=8.0, w_r=8.0)
    for _ in range(8):
        state = step(state, 0.0, 8.0 * 0.15 / WHILL_C2.max_speed, 0.25)
    # 8 rad/s * 0.15 m = 1.2 m/s for 2 s = 2.4 m along (-sin 30, cos 30)
    assert state.x == pytest.approx(-2.4 * 0.5)
    assert state.y == pytest.approx(2.4 * math.cos(math.radians(30)))


def test_motor_lag_step_matches_first_order_response():
    tau = WHILL_C2.motor_time_constant
    target = controls_to_wheel_targets(0.0, 1.0)[0]
    state, times, speeds = VehicleState(), [], []
    for k in range(1, 13):
        state = step(state, 0.0, 1.0, 0.1)
        times.append(0.1 * k)
        speeds.append(state.w_l)
    np.testing.assert_allclose(speeds, target * (1 - np.exp(-np.array(times) / tau)), rtol=1e-12)
    assert target == pytest.approx(1.25 / 0.15)


def test_step_matches_fine_ode_integration_during_transient():
    sys = unicycle_nlsys()
    t = np.linspace(0.0, 0.6, 3001)
    u = np.tile([[0.7], [0.9]], (1, t.size))
    x0 = [1.0, -2.0, 0.4, 2.0, -1.0]
    resp = ct.input_output_response(sys, t, u, X0=x0, solve_ivp_kwargs=dict(rtol=1e-11, atol=1e-12))
    state = step(VehicleState(*x0), 0.7, 0.9, 0.6)
    exact = resp.states[:, -1]
    np.testing.assert_allclose([state.x, state.y, state.heading, state.w_l, state.w_r], exact, atol=1e-8)


def test_mappings_are_inverse_and_follow_the_convention():
    w_l, w_r = body_to_wheels(1.25, 0.5)
    assert wheels_to_body(w_l, w_r) == pytest.approx((1.25, 0.5))
    assert w_r > w_l  # turning left (CCW) spins the right wheel faster
    left = step(VehicleState(), 1.0, 0.0, 1.0)  # spin on the spot, to the left
    assert left.heading > 0 and abs(left.x) < 1e-12 and abs(left.y) < 1e-12
    fwd = step(VehicleState(heading=math.pi / 2), 0.0, 1.0, 1.0)  # facing west
    assert fwd.x < 0 and abs(fwd.y) < 1e-12


def test_controls_saturate_and_wheel_limit_keeps_radius():
    assert controls_to_wheel_targets(3.0, 2.0) == controls_to_wheel_targets(1.0, 1.0)
    slow = WhillC2(max_wheel_speed=5.0)
    w_l, w_r = controls_to_wheel_targets(0.5, 1.0, slow)
    v_full, om_full = 1.25, 0.5
    assert max(abs(w_l), abs(w_r)) == pytest.approx(5.0)
    v, om = wheels_to_body(w_l, w_r, slow)
    assert v / om == pytest.approx(v_full / om_full)


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_bad_inputs_raise(bad):
    with pytest.raises(ValueError, match="steering must be finite"):
        step(VehicleState(), bad, 0.5, 0.25)
    with pytest.raises(ValueError, match="dt must be"):
        step(VehicleState(), 0.0, 0.5, bad)
    with pytest.raises(ValueError, match="track_width"):
        WhillC2(track_width=bad)
    with pytest.raises(ValueError, match="dt must be > 0"):
        step(VehicleState(), 0.0, 0.5, 0.0)


def test_plants_have_the_modelled_gains_and_poles():
    p = WHILL_C2
    speed = speed_plant()
    assert ct.dcgain(speed) == pytest.approx(p.max_speed)  # Pade has unit DC gain
    heading = heading_plant(output="heading")
    # integrator: s * G(s) -> max_yaw_rate as s -> 0
    assert abs(heading(1e-6j)) * 1e-6 == pytest.approx(p.max_yaw_rate, rel=1e-4)
    assert np.isclose(np.sort(heading.poles().real)[-2:], [-1 / p.motor_time_constant, 0]).all()
    aim = heading_plant(output="aim")
    # zero at -v / L = -1 / 1.5 s
    assert np.isclose(aim.zeros(), -1 / 1.5).any()
    disc = speed_plant(discrete=True)
    assert disc.dt == 0.25
    assert ct.dcgain(disc) == pytest.approx(p.max_speed)
    assert np.isclose(disc.poles(), math.exp(-0.25 / p.motor_time_constant)).all()
    with pytest.raises(ValueError, match="output must be"):
        heading_plant(output="yaw")
