"""Heading estimation (ipclab.heading.ekf): the maths, the EKF, its gate and consistency, the baselines."""

import math
from dataclasses import replace

import numpy as np
import pytest

from ipclab.heading.complementary import ComplementaryFilter
from ipclab.heading.ekf import HeadingEKF, HeadingEKFConfig
from ipclab.heading.field import earth_field_enu, rotation_body_to_enu
from ipclab.heading.imu import Imu9Axis, ImuConfig, ImuSample
from ipclab.heading.measurements import (
    CHI2_1DOF_2_5,
    CHI2_1DOF_97_5,
    CHI2_1DOF_99,
    heading_rate_from_gyro,
    heading_to_wit_rpy,
    integrate_gyro,
    magnetometer_heading,
    tilt_compensated_heading,
    tilt_from_accel,
)

DT = 0.02  # [s] 50 Hz IMU
QUIET = ImuConfig(gyro_noise_density=0.0, gyro_bias_random_walk=0.0, gyro_turn_on_bias_std=0.0,
                  accel_noise_density=0.0, accel_turn_on_bias_std=0.0, mag_noise_std=0.0)


def wrapped(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def static_samples(heading, n, roll=0.0, pitch=0.0, config=None, seed=0):
    imu = Imu9Axis(config, seed)
    return imu, [imu.read(heading, 0.0, DT, roll=roll, pitch=pitch) for _ in range(n)]


def test_chi_square_constants_match_scipy():
    chi2 = pytest.importorskip("scipy.stats").chi2
    assert chi2.ppf(0.025, 1) == pytest.approx(CHI2_1DOF_2_5, rel=1e-3)
    assert chi2.ppf(0.975, 1) == pytest.approx(CHI2_1DOF_97_5, rel=1e-3)
    assert chi2.ppf(0.99, 1) == pytest.approx(CHI2_1DOF_99, rel=1e-3)


def test_tilt_and_heading_are_exact_without_noise():
    heading = np.radians(np.arange(-180.0, 180.0, 15.0))[:, None]
    roll, pitch = np.radians([[-25.0, 0.0, 10.0, 30.0]]), np.radians([[20.0, -15.0, 0.0, 5.0]])
    r = rotation_body_to_enu(heading, roll, pitch)  # (24, 4, 3, 3)
    f = np.einsum("...ji,j->...i", r, [0.0, 0.0, 9.81])
    m = np.einsum("...ji,j->...i", r, earth_field_enu())
    est_roll, est_pitch = tilt_from_accel(f)
    assert np.allclose(est_roll, np.broadcast_to(roll, est_roll.shape))
    assert np.allclose(est_pitch, np.broadcast_to(pitch, est_pitch.shape))
    h = tilt_compensated_heading(m, est_roll, est_pitch)
    assert np.abs(wrapped(h - heading)).max() < 1e-9
    # Without the declination it is the magnetic heading, counter-clockwise from magnetic north, which lies
    # 7.96 deg west (counter-clockwise) of true north: 7.96 deg less.
    hm = tilt_compensated_heading(m, roll, pitch, declination=0.0)
    assert np.allclose(np.degrees(wrapped(hm - heading)), -7.96)


def test_heading_rate_inverts_the_imu_body_rates():
    imu = Imu9Axis(QUIET)
    s = [imu.read(0.0, 0.4, DT, roll=0.15, pitch=-0.25) for _ in range(2)][-1]
    assert heading_rate_from_gyro(s.gyro, 0.15, -0.25) == pytest.approx(0.4)


@pytest.mark.parametrize("heading_deg, roll_deg, pitch_deg", [(37.0, 0.0, 0.0), (-120.0, 8.0, -12.0),
                                                              (179.5, -5.0, 6.0)])
def test_static_magnetometer_heading_within_noise(heading_deg, roll_deg, pitch_deg):
    heading, roll, pitch = np.radians([heading_deg, roll_deg, pitch_deg])
    imu, samples = static_samples(heading, 2000, roll, pitch)
    accel = np.array([s.accel for s in samples])
    mag = np.array([s.mag for s in samples])
    err = np.degrees(wrapped(magnetometer_heading(accel, mag, imu.true_calibration) - heading))
    sigma = math.degrees(imu.config.mag_noise_std / 30.98)  # field noise over the 31 uT horizontal field
    assert abs(err.mean()) < 0.15  # accelerometer bias tilts by <0.2 deg -> <0.15 deg heading
    assert err.std() == pytest.approx(sigma, rel=0.3)


def test_uncalibrated_magnetometer_is_off_by_the_hard_iron():
    # An offset h rotating against the horizontal field H bends it by at most asin(|h| / H): with the
    # horizontal hard iron (9, -6) uT, |h| = 10.817 uT, and H = 30.983 uT that is 20.43 deg.
    imu = Imu9Axis(replace(QUIET, soft_iron=((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))))
    heading = np.radians(np.arange(-180.0, 180.0, 0.25))
    raw = imu.magnetometer(heading)
    accel = np.tile([0.0, 0.0, 9.81], (len(heading), 1))
    err = np.degrees(np.abs(wrapped(magnetometer_heading(accel, raw) - heading)))
    assert err.max() == pytest.approx(math.degrees(math.asin(math.hypot(9.0, 6.0) / 30.983)), abs=0.01)
    assert np.abs(wrapped(magnetometer_heading(accel, raw, imu.true_calibration) - heading)).max() < 1e-9


def test_gyro_integration_is_exact_without_noise_and_wraps():
    imu = Imu9Axis(QUIET)
    s = [imu.read(0.0, 0.5, DT, roll=0.1) for _ in range(500)]  # 10 s at 0.5 rad/s = 5 rad
    h = integrate_gyro(np.array([x.gyro for x in s]), np.array([x.accel for x in s]), DT, 3.0)
    assert h[-1] == pytest.approx(wrapped(3.0 + 5.0))
    assert np.all((h >= -np.pi) & (h < np.pi))


def test_wit_rpy_degrees_and_wrap():
    out = heading_to_wit_rpy(0.1, -0.2, 3 * math.pi / 2)
    assert np.allclose(out, [5.729578, -11.459156, -90.0])
    assert heading_to_wit_rpy(0.0, 0.0, math.pi)[2] == pytest.approx(-180.0)
    assert heading_to_wit_rpy(np.zeros(4), 0.0, np.zeros(4)).shape == (4, 3)
    with pytest.raises(ValueError, match="finite"):
        heading_to_wit_rpy(0.0, 0.0, math.nan)


def test_update_wraps_the_residual_across_180_deg():
    cfg = HeadingEKFConfig(gyro_noise_density=1e-3)
    ekf = HeadingEKF(cfg, Imu9Axis(QUIET).true_calibration, initial_heading=math.radians(179.0))
    imu = Imu9Axis(QUIET)
    for _ in range(2):  # first sample starts the filter, the second predicts and updates
        ekf.step(imu.read(math.radians(-179.0), 0.0, 0.1), 0.1)
    assert ekf.last_nis < 10.0  # a 2 deg innovation, not 358 deg
    assert abs(math.degrees(wrapped(ekf.heading - math.pi))) < 1.0 + 1e-9  # moved towards 181 deg
    assert math.degrees(wrapped(ekf.heading - math.pi)) > 0.0


def test_static_ekf_at_180_deg_estimates_heading_and_bias():
    imu, samples = static_samples(math.pi, 3000, roll=0.05, pitch=-0.08, seed=7)  # 60 s
    ekf = HeadingEKF(calibration=imu.true_calibration)
    h = np.array([ekf.step(s, DT) for s in samples])
    err = np.degrees(wrapped(h[500:] - math.pi))
    assert np.sqrt(np.mean(err**2)) < 0.3
    assert ekf.gyro_bias == pytest.approx(imu.gyro_bias[2], abs=math.radians(0.01))  # 0.01 deg/s
    assert np.all((h >= -np.pi) & (h < np.pi))
    r = np.degrees(heading_to_wit_rpy(ekf.roll, ekf.pitch, ekf.heading)[:2])
    assert np.allclose(np.radians(r), np.degrees([0.05, -0.08]), atol=0.5)


def test_complementary_lag_equals_bias_times_tau():
    # Hand calculation: psi' = u + (z - psi) / tau with u = true rate + b gives a steady error b tau.
    bias, tau = math.radians(0.2), 5.0
    imu = Imu9Axis(QUIET)
    cf = ComplementaryFilter(tau, imu.true_calibration)
    for _ in range(2500):  # 50 s = 10 tau
        s = imu.read(0.5, 0.0, DT)
        cf.step(ImuSample(s.t, s.gyro + [0.0, 0.0, bias], s.accel, s.mag), DT)
    assert math.degrees(cf.heading - 0.5) == pytest.approx(math.degrees(bias * tau), rel=0.03)


def test_gate_rejects_a_disturbance_and_reacquires_after_a_real_jump():
    imu = Imu9Axis(seed=3)
    ekf = HeadingEKF(calibration=imu.true_calibration)
    for _ in range(500):
        ekf.step(imu.read(0.0, 0.0, DT), DT)
    before = ekf.heading
    for _ in range(100):  # 2 s beside a 15 uT eastward field: north seems east, the heading reads +27 deg
        ekf.step(imu.read(0.0, 0.0, DT, disturbance=[15.0, 0.0, 0.0]), DT)
        assert ekf.rejected
    assert abs(math.degrees(ekf.heading - before)) < 0.1
    # A permanent change (say a new steel part near the sensor): after max_rejected_time it follows.
    for _ in range(int(12.0 / DT)):
        ekf.step(imu.read(0.0, 0.0, DT, disturbance=[15.0, 0.0, 0.0]), DT)
    s = imu.read(0.0, 0.0, DT, disturbance=[15.0, 0.0, 0.0])
    bent = float(magnetometer_heading(s.accel, s.mag, imu.true_calibration))
    assert math.degrees(bent) > 20.0
    assert abs(math.degrees(wrapped(ekf.heading - bent))) < 2.0


def test_filters_reject_bad_input():
    ekf = HeadingEKF()
    s = Imu9Axis().read(0.0, 0.0, DT)
    with pytest.raises(ValueError, match="dt must be"):
        ekf.step(s, 0.0)
    with pytest.raises(ValueError, match="NaN"):
        ekf.step(ImuSample(0.0, np.array([0.0, np.nan, 0.0]), s.accel, s.mag), DT)
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        ComplementaryFilter().step(ImuSample(0.0, s.gyro[:2], s.accel, s.mag), DT)
    with pytest.raises(ValueError, match="gate"):
        HeadingEKFConfig(gate=0.0)


def test_config_defaults_come_from_the_imu_model():
    assert HeadingEKFConfig().gyro_noise_density == ImuConfig().gyro_noise_density
    assert HeadingEKFConfig().mag_noise_std == ImuConfig().mag_noise_std
    assert replace(HeadingEKFConfig(), gate=math.inf).gate == math.inf


def test_residual_and_course_options_of_the_config():
    assert HeadingEKFConfig().state_names == ("heading", "gyro_bias")
    cfg = HeadingEKFConfig(residual_harmonics=2, residual_offset=True)
    assert cfg.state_names == ("heading", "gyro_bias", "offset", "cos1", "sin1", "cos2", "sin2")
    ekf = HeadingEKF(cfg)
    # The prior: the residual's heading error has the datasheet's 1 deg std, split over the 4 harmonics'
    # coefficients (1 deg^2 / 2 each, cos^2 + sin^2 = 1 per harmonic); the offset gets 1 deg.
    assert np.allclose(np.degrees(np.sqrt(np.diag(ekf.P)[2:])), [1.0] + [math.sqrt(0.5)] * 4)
    with pytest.raises(ValueError, match="harmonics must be 0, 1 or 2"):
        HeadingEKFConfig(residual_harmonics=4)
    with pytest.raises(ValueError, match="course_gate must be > 0"):
        HeadingEKFConfig(course_gate=0.0)
    with pytest.raises(ValueError, match="finite course and a variance > 0"):
        ekf.course_update(0.1, 0.0)
