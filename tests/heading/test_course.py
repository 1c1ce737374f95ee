"""GNSS course over ground (ipclab.heading.course): chords, their error model, and the chord in a turn."""

import math

import numpy as np
import pytest

from ipclab.heading.course import CourseConfig, GnssFixes, chord_offset, course_measurements
from ipclab.heading.trace import simulate_imu_trace
from ipclab.route.geodesy import wrap_angle
from ipclab.route.gnss import GNSS_MODES


def straight_fixes(heading, speed=1.25, duration=20.0, rate=4.0):
    t = np.arange(1, int(duration * rate) + 1) / rate
    forward = np.array([-math.sin(heading), math.cos(heading)])  # east, north of heading (CCW from north)
    return GnssFixes(t, speed * t[:, None] * forward)


def test_defaults_are_the_simulated_receivers_sbas_mode():
    cfg, mode = CourseConfig(), GNSS_MODES["sbas"]
    sigma = 1.0 / math.sqrt(2 * math.log(2))  # CEP 1.0 m -> 0.8493 m per axis
    assert mode.sigma == pytest.approx(sigma)
    assert cfg.white_std == pytest.approx(sigma * math.sqrt(0.05))  # 0.190 m
    assert cfg.wander_std == pytest.approx(sigma * math.sqrt(0.95))  # 0.828 m
    assert cfg.wander_time == mode.tau == 120.0


def test_course_of_a_straight_line_and_its_variance_by_hand():
    cm = course_measurements(straight_fixes(0.7))
    assert len(cm) == 4  # chords 0.25-4.25, ..., 12.25-16.25 s; the next would end after 20 s
    assert np.allclose(cm.course, 0.7) and np.allclose(cm.length, 5.0)
    # 2 s_w^2 + 2 s_c^2 (1 - exp(-4 / 120)) = 0.07213 + 1.37035 x 0.03278 = 0.11706 m^2 per axis, over 5 m.
    assert cm.variance[0] == pytest.approx(0.11706 / 25.0, rel=1e-4)
    assert math.degrees(math.sqrt(cm.variance[0])) == pytest.approx(3.92, abs=0.01)
    assert np.allclose(cm.t_end - cm.t_start, 4.0)


def test_slow_chords_are_dropped():
    assert len(course_measurements(straight_fixes(0.0, speed=0.3))) == 0  # below 0.5 m/s
    assert len(course_measurements(straight_fixes(0.0, speed=0.6))) == 4
    assert len(course_measurements(GnssFixes(np.array([1.0, 2.0]), np.zeros((2, 2))))) == 0


def test_chord_offset_on_an_arc_is_half_the_turn():
    # Constant rate w over samples of equal length: the chord points along the mean heading, half the turn
    # behind the heading now.
    w, dt, k = 0.25, 0.02, 200  # 4 s: a 57 deg arc
    elapsed = dt * (np.arange(k)[::-1] + 0.5)  # from each sample's middle to now
    phi, dphi = chord_offset(w * elapsed, elapsed, np.full(k, 1.25 * dt), bias=0.0)
    assert phi == pytest.approx(-w * k * dt / 2.0)
    # A bias b makes the gyro turn (w - b) elapsed; the chord then lags by (w - b) T / 2: dphi/db = T / 2.
    assert dphi == pytest.approx(k * dt / 2.0)
    up = chord_offset(w * elapsed, elapsed, np.full(k, 1.25 * dt), bias=1e-6)[0]
    assert (up - phi) / 1e-6 == pytest.approx(dphi, rel=1e-4)
    # On a straight line phi = 0, and a bias would bend the path by b times the mean elapsed time (4.5 s).
    assert chord_offset(np.zeros(10), np.arange(10.0), np.ones(10), bias=0.0) == (0.0, pytest.approx(4.5))


def test_the_chord_model_predicts_the_course_through_a_turn():
    d = simulate_imu_trace(seed=0, duration=60.0, disturbances=())  # the 90 deg left turn at 45-51 s
    fixes = GnssFixes(d.t[9::10], d.position[9::10])  # exact positions at 5 Hz: the model error alone
    cm = course_measurements(fixes, CourseConfig(baseline=4.0))
    turn_sum = np.cumsum(d.yaw_rate * d.dt)
    errors = []
    for t0, t1, course in zip(cm.t_start, cm.t_end, cm.course):
        now, first = np.searchsorted(d.t, t1 - 1e-9), np.searchsorted(d.t, t0 + 1e-9)
        mid = turn_sum[first:now + 1] - d.yaw_rate[first:now + 1] * d.dt / 2
        phi, _ = chord_offset(turn_sum[now] - mid, d.t[now] - (d.t[first:now + 1] - d.dt / 2),
                              d.speed[first:now + 1] * d.dt, bias=0.0)
        errors.append(wrap_angle(course - d.heading[now] - phi))
    turning = (cm.t_end > 45.0) & (cm.t_start < 52.0)
    assert turning.sum() >= 2
    assert np.degrees(np.abs(errors)).max() < 0.05  # [deg] against a chord turned by up to 45 deg
    # Ignoring the turn (phi = 0) would be off by half the turn inside the chord.
    naive = np.degrees(np.abs(wrap_angle(cm.course - d.heading[np.searchsorted(d.t, cm.t_end - 1e-9)])))
    assert naive[turning].max() > 10.0


@pytest.mark.parametrize("t, position, match", [
    (np.array([0.0, 1.0]), np.zeros((3, 2)), r"shape \(M,\) and position \(M, 2\)"),
    (np.array([0.0, np.nan]), np.zeros((2, 2)), "must be finite"),
    (np.array([1.0, 1.0]), np.zeros((2, 2)), "strictly increasing"),
])
def test_fixes_reject_bad_input(t, position, match):
    with pytest.raises(ValueError, match=match):
        GnssFixes(t, position)


def test_course_config_rejects_bad_values():
    with pytest.raises(ValueError, match="baseline must be finite and > 0"):
        CourseConfig(baseline=0.0)
    with pytest.raises(ValueError, match="min_speed must be finite and >= 0"):
        CourseConfig(min_speed=-1.0)
