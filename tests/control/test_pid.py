"""Tests of ipclab.control.pid: the two PID forms, gain conversion, Algorithm 1's PID branch."""

import math

import numpy as np
import pytest

from ipclab.control.pid import (
    GAIN_PRESETS,
    REFERENCE_STEER_SCALE,
    PIDGains,
    StandardPID,
    WindowPID,
    make_controllers,
    standard_to_window,
    waypoints_to_control,
    window_to_standard,
)

DT, N = 0.25, 15


def _errors(count, seed=0):
    return np.random.default_rng(seed).normal(size=count)


def test_window_pid_by_hand():
    pid = WindowPID(PIDGains(1.0, 0.5, 2.0), n=3)
    # window [0,0,1]: 1 + 0.5 * 1/3 + 2 * (1 - 0)
    assert pid.step(1.0) == pytest.approx(1 + 0.5 / 3 + 2)
    # window [0,1,3]: 3 + 0.5 * 4/3 + 2 * 2
    assert pid.step(3.0) == pytest.approx(3 + 0.5 * 4 / 3 + 4)
    pid.step(-1.0)
    # window [3,-1,2] (the first 1 has left): 2 + 0.5 * 4/3 + 2 * 3
    assert pid.step(2.0) == pytest.approx(2 + 0.5 * 4 / 3 + 6)
    pid.reset()
    np.testing.assert_array_equal(pid.window, [0, 0, 0])


def test_forms_agree_forever_with_a_moving_window_integral():
    window_gains = GAIN_PRESETS["paper"].steer
    si = window_to_standard(window_gains, DT, N)
    assert si.ki == pytest.approx(0.25 / (15 * 0.25)) and si.kd == pytest.approx(0.15 * 0.25)
    window = WindowPID(window_gains, N)
    standard = StandardPID(si, DT, integral_window=N, anti_windup="none")
    errors = _errors(200)
    np.testing.assert_allclose([window.step(e) for e in errors], [standard.step(e) for e in errors],
                               rtol=1e-12, atol=1e-12)


def test_running_integral_agrees_only_while_the_window_fills():
    gains = PIDGains(2.5, 0.25, 0.5)
    window = WindowPID(gains, N)
    standard = StandardPID(window_to_standard(gains, DT, N), DT, anti_windup="none")
    errors = _errors(40, seed=1)
    u_w = np.array([window.step(e) for e in errors])
    u_s = np.array([standard.step(e) for e in errors])
    np.testing.assert_allclose(u_w[:N], u_s[:N], rtol=1e-12, atol=1e-12)
    # afterwards the difference is exactly the forgotten errors times Ki / n
    forgotten = np.array([errors[: k - N + 1].sum() for k in range(N, 40)])
    np.testing.assert_allclose(u_s[N:] - u_w[N:], gains.ki / N * forgotten, atol=1e-12)


def test_conversion_round_trip_with_error_scale():
    g = PIDGains(0.5, 0.25, 0.15)
    si = window_to_standard(g, DT, N, REFERENCE_STEER_SCALE)
    assert si.kp == pytest.approx(0.5 * 0.075 * 180 / math.pi)  # 2.148 per rad
    back = standard_to_window(si, DT, N, REFERENCE_STEER_SCALE)
    assert (back.kp, back.ki, back.kd) == pytest.approx((0.5, 0.25, 0.15))
    # scaled controller on radians == unscaled controller on scaled error
    a, b = WindowPID(g, N, error_scale=REFERENCE_STEER_SCALE), WindowPID(g, N)
    assert a.step(0.1) == pytest.approx(b.step(0.1 * REFERENCE_STEER_SCALE))


def test_standard_pid_clamping_prevents_windup():
    gains = PIDGains(1.0, 1.0, 0.0)
    limits = (-1.0, 1.0)
    clamp = StandardPID(gains, 0.1, output_limits=limits, anti_windup="clamp")
    naive = StandardPID(gains, 0.1, output_limits=limits, anti_windup="none")
    for _ in range(100):  # long saturation at +1
        clamp.step(2.0)
        naive.step(2.0)
    assert naive.integral == pytest.approx(100 * 0.1 * 2.0)
    assert clamp.integral <= 1.0
    # error reverses: the clamped controller leaves saturation at once, the naive one stays stuck
    assert clamp.step(-0.5) < 1.0
    assert naive.step(-0.5) == 1.0


def test_back_calculation_pulls_integrator_to_the_limit():
    pid = StandardPID(PIDGains(1.0, 1.0, 0.0), 0.1, output_limits=(-1, 1), anti_windup="back_calculation",
                      tracking_time=0.1)
    for _ in range(200):
        pid.step(2.0)
    # with Tt = dt the integrator lands where Kp e + I = limit: I = 1 - 2 = -1
    assert pid.integral == pytest.approx(-1.0, abs=1e-9)


def test_filtered_derivative_is_a_first_order_lag_of_the_difference():
    tf, dt, kd = 0.5, 0.1, 2.0
    pid = StandardPID(PIDGains(0.0, 0.0, kd), dt, derivative_time_constant=tf)
    # step in error of 1: D_0 = kd / (tf + dt), then decays by tf / (tf + dt) each step
    out = [pid.step(1.0) for _ in range(5)]
    a = tf / (tf + dt)
    np.testing.assert_allclose(out, kd / (tf + dt) * a ** np.arange(5))


def test_waypoints_to_control_hand_cases():
    steer, throttle = make_controllers("reference")
    straight = waypoints_to_control(np.array([[0, 1.25], [0, 2.5], [0, 3.75]]), np.array([7.0, 7.0]),
                                    steer, throttle)
    assert straight.steering == 0.0 and straight.heading_error == 0.0
    assert straight.theta == pytest.approx(math.pi / 2)
    assert straight.desired_speed == pytest.approx(1.75 * 1.25)
    assert straight.speed == pytest.approx(7.0 * 0.15)
    # throttle error 2.1875 - 1.05 = 1.1375: 1.5 e + 0.25 e / 15 + 0.5 e > 1 -> clipped to 1
    assert straight.throttle == 1.0
    steer, throttle = make_controllers("reference")
    left = waypoints_to_control(np.array([[-1.0, 1.0], [-1.0, 1.0]]), np.array([0.0, 0.0]), steer, throttle)
    # aim (-1, 1): theta = 135 deg, error +45 deg -> 45 * 0.075 = 3.375 scaled; 0.5 e + 0.25 e/15 + 0.15 e
    assert left.heading_error == pytest.approx(math.radians(45))
    assert left.steering == 1.0  # 3.375 * (0.5 + 0.25 / 15 + 0.15) = 2.25 -> clipped
    assert left.throttle == 0.0  # wp1 == wp2: desired speed 0
    steer, throttle = make_controllers("reference")
    small = waypoints_to_control(np.array([[0.1, 2.0], [0.1, 2.0]]), np.zeros(2), steer, throttle)
    e = math.degrees(math.atan2(2.0, 0.1) - math.pi / 2) * 0.075
    assert small.steering == pytest.approx(e * (0.5 + 0.25 / 15 + 0.15)) and small.steering < 0  # right
    # aim behind-left wraps to a left turn
    steer, throttle = make_controllers("paper")
    back = waypoints_to_control(np.array([[-1.0, -1.0], [-1.0, -1.0]]), np.zeros(2), steer, throttle)
    assert back.heading_error == pytest.approx(math.radians(135)) and back.steering == 1.0


def test_transfuser_preset_clips_speed_error():
    _, throttle = make_controllers("transfuser")
    # error clipped to 0.25 m/s: 5 * 0.25 + 0.5 * 0.25 / 40 + 1.0 * 0.25
    assert throttle.step(3.0) == pytest.approx(1.25 + 0.125 / 40 + 0.25)


def test_bad_inputs_raise():
    steer, throttle = make_controllers()
    with pytest.raises(ValueError, match=r"shape \(K, 2\) with K >= 2, got \(1, 2\)"):
        waypoints_to_control(np.zeros((1, 2)), np.zeros(2), steer, throttle)
    with pytest.raises(ValueError, match="wheel_speeds must have shape"):
        waypoints_to_control(np.zeros((3, 2)), np.zeros(3), steer, throttle)
    with pytest.raises(ValueError, match="finite"):
        waypoints_to_control(np.full((3, 2), np.nan), np.zeros(2), steer, throttle)
    with pytest.raises(ValueError, match="unknown gain preset 'carla'"):
        make_controllers("carla")
    with pytest.raises(ValueError, match="window length"):
        WindowPID(PIDGains(1.0), n=0)
    with pytest.raises(ValueError, match="anti_windup"):
        StandardPID(PIDGains(1.0), anti_windup="magic")
    with pytest.raises(ValueError, match="finite"):
        PIDGains(math.nan)
