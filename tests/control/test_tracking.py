"""Tests of ipclab.control.tracking: Ziegler-Nichols on the WHILL's loops, route geometry, closed-loop
drives."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from ipclab.control.gains import controllers, whill_gain_table, whill_ultimate_gains
from ipclab.control.pid import GAIN_PRESETS, StandardPID, WindowPID, make_controllers
from ipclab.control.tracking import (
    compare_gains,
    cross_track_error,
    route_waypoints,
    track_route,
    turn_route,
)
from ipclab.control.tuning import ultimate_gain
from ipclab.control.vehicle import VehicleState, heading_plant
from ipclab.control.whill import WHILL_C2


def test_whill_ultimate_gains_against_the_exact_delay_and_sampling():
    tau, k_yaw, dt = WHILL_C2.motor_time_constant, WHILL_C2.max_yaw_rate, 0.25
    # heading plant k / (s (tau s + 1)) e^{-s dt/2}: phase -90 - atan(tau w) - w dt / 2 = -180
    w = brentq(lambda w: math.pi / 2 - math.atan(tau * w) - w * dt / 2, 0.1, 20.0)
    ku = w * math.sqrt(1 + (tau * w) ** 2) / k_yaw
    pade = ultimate_gain(heading_plant(output="heading"))
    assert pade.ku == pytest.approx(ku, rel=1e-4) and pade.wu == pytest.approx(w, rel=1e-4)
    # sampled lag K (1 - a) / (z - a) oscillates at Nyquist: Ku = (1 + a) / (K (1 - a)), Tu = 2 dt
    a = math.exp(-dt / tau)
    speed = whill_ultimate_gains()["throttle"]
    assert speed.ku == pytest.approx((1 + a) / (WHILL_C2.max_speed * (1 - a)))
    assert speed.tu == pytest.approx(0.5)


def test_whill_gain_table_converts_presets():
    rows = {(r.name, r.loop): r for r in whill_gain_table(rules=("classic_pid",))}
    paper = rows["paper", "steer"]
    assert paper.si.kp == pytest.approx(1.0 * 0.075 * 180 / math.pi)  # 4.297 per rad
    assert paper.si.ki == pytest.approx(0.25 * 4.2972 / (15 * 0.25), rel=1e-4)
    assert paper.window == GAIN_PRESETS["paper"].steer
    assert rows["paper", "steer"].report.stable and rows["reference", "steer"].report.stable
    zn = rows["classic_pid", "steer"]
    assert zn.si.kp == pytest.approx(0.6 * whill_ultimate_gains()["steer"].ku)


def test_route_geometry_by_hand():
    route = np.array([[0.0, 0.0], [0.0, 10.0]])
    np.testing.assert_allclose(cross_track_error(np.array([[1.0, 5.0], [-0.5, 2.0]]), route), [-1.0, 0.5])
    wps = route_waypoints(route, VehicleState(0.0, 1.0, 0.0), spacing=1.25)
    np.testing.assert_allclose(wps, [[0, 1.25], [0, 2.5], [0, 3.75]], atol=1e-12)
    west = VehicleState(0.0, 1.0, math.pi / 2)  # facing west: the route (north) is to the right
    np.testing.assert_allclose(route_waypoints(route, west, 1.0)[0], [1.0, 0.0], atol=1e-12)
    corner = turn_route(straight=10.0, radius=0.0)
    np.testing.assert_allclose(corner[[0, -1]], [[0, 0], [-10, 10]])
    arc = turn_route(straight=10.0, radius=4.0)
    np.testing.assert_allclose(arc[-1], [-14.0, 14.0])
    assert np.sum(np.linalg.norm(np.diff(arc, axis=0), axis=1)) == pytest.approx(20 + 2 * math.pi, rel=1e-3)


def test_drive_converges_on_a_straight_and_reports_turn_errors():
    straight = np.array([[0.0, 0.0], [0.0, 40.0]])
    result = track_route(*make_controllers("reference"), route=straight, lateral_offset=0.5)
    assert result.cross_track[0] == pytest.approx(-0.5)
    assert abs(result.cross_track[-1]) < 0.02 and np.all(result.speed > 1.2)
    drives = compare_gains(("paper", "classic_pid"))
    for drive in drives.values():
        assert 0.0 < drive.rms < drive.max < 1.0
        assert drive.time[-1] > 20.0


def test_straight_drive_on_the_route_is_exact_and_ends_before_the_waypoints_run_out():
    straight = np.array([[0.0, 0.0], [0.0, 40.0]])
    result = track_route(*make_controllers("paper"), route=straight)
    # started on the route, facing along it at 1.25 m/s: zero heading error, throttle held at 1
    np.testing.assert_allclose(result.cross_track, 0.0, atol=1e-12)
    np.testing.assert_allclose(result.throttle, 1.0)
    np.testing.assert_allclose(result.xy[:, 1], 1.25 * result.time, atol=1e-9)  # s = v t
    # the last waypoint (3 s = 3.75 m ahead) must stay on the 40 m route: s <= 36.25 m, t <= 29 s
    assert result.time[-1] == pytest.approx(29.0)
    assert result.rms == 0.0 and result.max == 0.0


def test_controllers_for_presets_and_rules():
    steer, throttle = controllers("reference")
    assert isinstance(steer, WindowPID) and isinstance(throttle, WindowPID)
    steer, throttle = controllers("no_overshoot")
    assert isinstance(steer, StandardPID) and isinstance(throttle, StandardPID)
    assert steer.step(100.0) == 1.0 and throttle.step(-100.0) == 0.0  # clipped to the actuator ranges
    with pytest.raises(ValueError,
                       match="gains must be one of paper, reference, .*classic_pid.*, got 'pidd'"):
        controllers("pidd")
    with pytest.raises(ValueError, match="gains must be one of"):
        compare_gains(("paper", "pidd"))


def test_bad_routes_and_arguments_raise():
    state = VehicleState()
    with pytest.raises(ValueError, match=r"route must be a finite polyline of shape \(M, 2\).*got \(3,\)"):
        route_waypoints(np.zeros(3), state, 1.0)
    with pytest.raises(ValueError, match="two distinct points"):
        cross_track_error(np.zeros((1, 2)), np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"points must be finite with shape \(N, 2\), got \(2, 3\)"):
        cross_track_error(np.zeros((2, 3)), turn_route())
    with pytest.raises(ValueError, match="spacing > 0"):
        route_waypoints(turn_route(), state, 0.0)
    with pytest.raises(ValueError, match="straight > 0"):
        turn_route(straight=-1.0)
    short = np.array([[0.0, 0.0], [0.0, 3.0]])
    with pytest.raises(ValueError, match="route is 3 m long"):
        track_route(*make_controllers(), route=short)
    with pytest.raises(ValueError, match=r"speed > 0 \[m/s\].*speed=0.0"):
        track_route(*make_controllers(), speed=0.0)
