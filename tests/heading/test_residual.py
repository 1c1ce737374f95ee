"""The magnetometer residual (ipclab.heading.residual): its first-order model, the EKF learning it in a
turn."""

import math

import numpy as np
import pytest

from ipclab.heading.batch import run_heading_ekf
from ipclab.heading.ekf import HeadingEKFConfig
from ipclab.heading.field import CAMPUS_HORIZONTAL_FIELD, earth_field_enu, rotation_body_to_enu
from ipclab.heading.residual import (
    distortion_to_residual,
    residual_basis,
    residual_heading_error,
    residual_names,
    residual_to_hard_iron,
)
from ipclab.heading.trace import MISSPECIFIED_WORLD, simulate_imu_trace, soft_iron_bar
from ipclab.route.geodesy import wrap_angle

H = CAMPUS_HORIZONTAL_FIELD  # 30.983 uT
D = math.radians(-7.96)
# 10 s standing, 10 s straight, a full circle to the left (steering 0.25 = 0.25 rad/s at 1.25 m/s: 25.1 s),
# 10 s straight: a turn of 360 deg between two straights.
TURN_SCRIPT = ((10.0, 0.0, 0.0, 0.0, 0.0), (10.0, 0.0, 1.0, 0.0, 0.0),
               (2 * math.pi / 0.25, 0.25, 1.0, 0.0, 0.0), (10.0, 0.0, 1.0, 0.0, 0.0))


def heading_error_of(distort, psi):
    """Brute force: the heading a levelled magnetometer reports, minus the true heading [rad]."""
    body = np.einsum("nji,j->ni", rotation_body_to_enu(psi), earth_field_enu())[:, :2]
    m = distort(body)
    return wrap_angle(-np.arctan2(m[:, 1], m[:, 0]) - D - psi)


def test_first_order_model_matches_the_heading_error_of_a_distorted_field():
    psi = np.radians(np.arange(-180.0, 180.0, 1.0))
    h = np.array([0.4, -0.3])  # [uT] a small residual offset
    e = np.array([[0.010, 0.004], [-0.002, -0.006]])  # a small residual soft iron, not symmetric
    err = heading_error_of(lambda m: m @ (np.eye(2) + e).T + h, psi)
    coef = distortion_to_residual(h, e, H)
    model = residual_heading_error([coef[n] for n in residual_names(2, True)], psi + D, 2, True)
    # First order in |h| / H = 0.016 and |E| = 0.012 (spectral norm): what is left is second order.
    first = np.linalg.norm(h) / H + np.linalg.norm(e, 2)
    assert np.abs(err - model).max() < first**2  # 8e-4 rad
    assert np.abs(err).max() > 0.02  # the residual itself is 60 times larger
    # Hand values: b1 = -h_x / H = -0.4 / 30.983, c0 = -(E_yx - E_xy) / 2 = 0.003.
    assert coef["sin1"] == pytest.approx(-0.4 / 30.983, rel=1e-4)
    assert coef["offset"] == pytest.approx(0.003)
    assert np.allclose(residual_to_hard_iron(coef["cos1"], coef["sin1"], H), h)


def test_misspecified_soft_iron_turns_the_heading_by_1_5_deg_twice_per_turn():
    psi = np.radians(np.arange(-180.0, 180.0, 0.5))
    e = np.asarray(MISSPECIFIED_WORLD.soft_iron_change)[:2, :2]
    assert np.allclose(e, np.asarray(soft_iron_bar(math.radians(1.5), math.radians(30.0)))[:2, :2])
    err = np.degrees(heading_error_of(lambda m: m @ e.T, psi))
    # I + k d d^T stretches the field along d by 1 + k: at angle theta from d it turns by
    # atan((1 + k) tan(theta)) - theta, at most 2 atan(sqrt(1 + k)) - pi / 2 (first order: k / 2 = 1.5 deg).
    k = 2.0 * math.radians(1.5)
    exact = math.degrees(2 * math.atan(math.sqrt(1 + k)) - math.pi / 2)
    assert np.abs(err).max() == pytest.approx(exact, abs=0.005)
    assert np.abs(err).max() == pytest.approx(1.46, abs=0.01)
    spectrum = np.abs(np.fft.rfft(err)) / len(err) * 2
    assert np.argmax(spectrum[1:]) + 1 == 2  # two cycles per turn
    assert abs(err.mean()) < 0.01  # symmetric soft iron: no constant offset


def test_basis_and_its_derivative():
    b, d = residual_basis(0.3, 2, True)
    assert np.allclose(b, [1.0, math.cos(0.3), math.sin(0.3), math.cos(0.6), math.sin(0.6)])
    eps = 1e-6
    up, down = (np.array(residual_basis(0.3 + s, 2, True)[0]) for s in (eps, -eps))
    num = (up - down) / (2 * eps)
    assert np.allclose(d, num, atol=1e-8)
    assert residual_names(1, False) == ("cos1", "sin1")
    with pytest.raises(ValueError, match="harmonics must be 0, 1 or 2"):
        residual_names(3, False)
    with pytest.raises(ValueError, match="coefficients must have 2 values"):
        residual_heading_error([0.1, 0.2, 0.3], 0.0, 1, False)


@pytest.fixture(scope="module")
def turn():
    """A level drive with a full circle; a 2 uT offset added to the raw magnetometer after calibration."""
    drive = simulate_imu_trace(seed=3, duration=sum(s[0] for s in TURN_SCRIPT), script=TURN_SCRIPT,
                               disturbances=(), start_heading=0.4)
    offset = np.array([1.6, -1.2, 0.5])  # [uT] body frame, |h_xy| = 2 uT: up to 3.7 deg of heading error
    cfg = HeadingEKFConfig(residual_harmonics=2)
    track = run_heading_ekf(drive.gyro, drive.accel, drive.mag + offset, drive.dt, drive.speed, config=cfg,
                            calibration=drive.true_calibration)
    return drive, track, drive.true_calibration.matrix @ offset


def test_injected_offset_is_learned_after_a_full_turn(turn):
    drive, track, calibrated_offset = turn
    names = track.state_names
    end = -1
    est = residual_to_hard_iron(track.x[end, names.index("cos1")], track.x[end, names.index("sin1")])
    # The calibrated offset W h in the (level) body frame: W = S^-1 of the simulated IMU, h = (1.6, -1.2) uT.
    err = np.abs(est - calibrated_offset[:2])
    std = H * np.sqrt(np.diag(track.P[end])[[names.index("sin1"), names.index("cos1")]])
    assert err.max() < 0.1  # [uT] 5 % of the 2 uT injected (0.3 uT noise over ~300 updates)
    assert np.all(err < 3 * std + 0.02)  # and within what the filter claims
    soft = np.degrees(track.x[end, [names.index("cos2"), names.index("sin2")]])
    # No soft iron was injected; the offset's second-order remainder is a second harmonic of about
    # (|h| / H)^2 / 2 = 0.12 deg, which the soft-iron terms take up.
    assert np.abs(soft).max() < math.degrees((2.0 / H) ** 2)  # 0.24 deg
    assert np.degrees(np.sqrt(np.mean(wrap_angle(track.heading - drive.heading)[-500:] ** 2))) < 0.2


def test_the_residual_is_unobservable_until_the_heading_changes(turn):
    drive, track, _ = turn
    names = track.state_names
    k1 = names.index("cos1")
    prior = track.P[0, k1, k1]
    before_turn = np.searchsorted(drive.t, 19.9)
    after_turn = np.searchsorted(drive.t, 20.0 + 2 * math.pi / 0.25 + 1.0)
    # Straight ahead the magnetometer sees one number, psi + g(psi): the coefficient stays at its prior.
    assert track.P[before_turn, k1, k1] > 0.9 * prior
    # After the circle it is known to a few per cent of the prior's standard deviation.
    assert math.sqrt(track.P[after_turn, k1, k1]) < 0.1 * math.sqrt(prior)
    # Meanwhile the filter keeps the heading's uncertainty honest: the prior of the residual is in it.
    assert track.heading_std[before_turn] > math.radians(0.9)
    assert track.heading_std[after_turn] < math.radians(0.15)
