"""The simulated campus drive (ipclab.heading.evaluation): script, truth, and the four heading methods on
it."""

import math
from dataclasses import replace

import numpy as np
import pytest

from ipclab.heading.ekf import HeadingEKFConfig
from ipclab.heading.evaluation import evaluate_filters, evaluate_heading
from ipclab.heading.field import earth_field_enu
from ipclab.heading.imu import ImuConfig
from ipclab.heading.trace import (
    CAMPUS_TRACE_SCRIPT,
    MATCHED_WORLD,
    MISSPECIFIED_WORLD,
    HeadingWorld,
    scripted_controls,
    simulate_imu_trace,
)


def wrapped(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


@pytest.fixture(scope="module")
def drive():
    return evaluate_heading(seed=0)


def test_scripted_controls_blend_between_segments():
    c = scripted_controls(np.array([0.0, 5.0, 5.75, 6.5, 20.0]))
    assert np.allclose(c[:, 1], [0.0, 0.0, 0.5, 1.0, 1.0])  # throttle ramps over 1.5 s after t = 5 s
    assert c[-1, 0] == 0.0
    end = sum(seg[0] for seg in CAMPUS_TRACE_SCRIPT)
    assert end == pytest.approx(300.0, abs=1.0)
    with pytest.raises(ValueError, match="rows of"):
        scripted_controls(np.zeros(2), script=((1.0, 0.0),))


def test_simulated_drive_truth_is_consistent():
    drive = simulate_imu_trace(seed=0, duration=60.0, rate=50.0)
    assert drive.t.shape == (3000,) and drive.mag.shape == (3000, 3)
    # Integrating the true yaw rate reproduces the true heading (wrapped).
    h = drive.heading[0] + np.cumsum(drive.yaw_rate[1:] * drive.dt)
    assert np.abs(np.angle(np.exp(1j * (h - drive.heading[1:])))).max() < 1e-9
    assert drive.speed[2000] == pytest.approx(1.25, abs=1e-6)  # cruising at the WHILL's 1.25 m/s
    assert drive.anomalies == () and np.all(drive.disturbance == 0)  # structures come at 70 s and 180 s
    assert np.allclose(drive.calibration.offset, drive.true_calibration.offset, atol=0.3)


def test_drive_ekf_rmse_beats_magnetometer_and_gyro(drive):
    rmse = drive.rmse()
    assert rmse["ekf"] <= 2.0
    assert rmse["ekf"] < rmse["magnetometer"] and rmse["ekf"] < rmse["gyro"]
    assert rmse["ekf"] < rmse["complementary"]
    # The drive crosses +-180 deg and the wrapped error stays small there.
    near = np.abs(wrapped(drive.true - np.pi)) < math.radians(10.0)
    assert near.sum() > 100 and np.abs(np.degrees(drive.error("ekf")[near])).max() < 2.0


def test_drive_nis_is_consistent(drive):
    assert drive.nis_fraction_inside() >= 0.90  # chi2(1) 95 % interval [0.000982, 5.024]
    undisturbed = drive.nis[~drive.disturbed]
    assert undisturbed.mean() == pytest.approx(1.0, abs=0.15)  # E[chi2(1)] = 1


def test_drive_gate_rejects_the_disturbances(drive):
    assert drive.disturbed.sum() >= 20  # two structures passed, several updates each
    assert not np.any(drive.accepted & drive.disturbed)
    during = np.abs(drive.disturbance_error) > math.radians(3.0)
    assert np.abs(np.degrees(drive.error("magnetometer")[during])).max() > 10.0
    assert np.abs(np.degrees(drive.error("ekf")[during])).max() < 1.5
    assert np.mean(~drive.accepted[~drive.disturbed]) < 0.03  # few good updates lost


def test_drive_without_gate_is_pulled_by_the_disturbances(drive):
    open_gate = evaluate_heading(seed=0, ekf_config=HeadingEKFConfig(gate=math.inf))
    during = np.abs(drive.disturbance_error) > math.radians(3.0)
    assert open_gate.accepted.all()
    worst_gated = np.abs(drive.error("ekf")[during]).max()
    assert np.abs(open_gate.error("ekf")[during]).max() > 2.0 * worst_gated


def test_drive_is_deterministic_and_tracks_the_bias(drive):
    a, b = evaluate_heading(seed=2, duration=20.0), evaluate_heading(seed=2, duration=20.0)
    assert np.array_equal(a.ekf, b.ekf) and np.array_equal(a.nis, b.nis)
    late = drive.t > 100.0
    assert np.abs(np.degrees(drive.ekf_bias[late] - drive.true_bias[late])).max() < 0.02  # deg/s


def test_custom_script_drives_the_circle_and_tilt_it_asks_for():
    # Steering 0.25 commands 0.25 rad/s at the WHILL's 1.25 m/s (ipclab.control.vehicle): a circle of radius
    # v / omega = 5 m once the ramp and the 0.6 s motor lag have settled. Pitch and roll follow the script.
    script = ((20.0, 0.25, 1.0, -3.0, 2.5), (10.0, 0.0, 0.0, 0.0, 0.0))
    d = simulate_imu_trace(seed=1, duration=20.0, script=script, disturbances=(), start_heading=0.3)
    late = d.t > 10.0
    assert np.allclose(d.yaw_rate[late], 0.25, atol=1e-6) and np.allclose(d.speed[late], 1.25, atol=1e-6)
    h = d.heading[late]
    centre = d.position[late] + 5.0 * np.column_stack([-np.cos(h), -np.sin(h)])  # 5 m to the left
    assert np.abs(centre - centre[0]).max() < 1e-6
    assert np.allclose(d.pitch[late], math.radians(-3.0)) and np.allclose(d.roll[late], math.radians(2.5))
    assert d.heading[0] == pytest.approx(0.3, abs=0.01)


def test_steel_structure_sits_beside_the_path_with_the_dipole_field():
    d = simulate_imu_trace(seed=0, duration=75.0)  # only the first structure, at 70 s, 1.5 m to the left
    assert len(d.anomalies) == 1
    k = int(np.searchsorted(d.t, 70.0))
    h, p = d.heading[k], d.position[k]
    rel = d.anomalies[0].position[:2] - p
    assert np.linalg.norm(rel) == pytest.approx(1.5)
    forward = np.array([-math.sin(h), math.cos(h)])
    assert forward[0] * rel[1] - forward[1] * rel[0] == pytest.approx(1.5)  # left: cross product +1.5 m
    # Point-dipole magnitude (textbook): |B| = mu0/(4 pi) m / r^3 sqrt(1 + 3 cos^2 theta), theta between the
    # moment (along the Earth's field, 400 A m^2) and the line from the dipole to the IMU, here horizontal.
    u = np.append(-rel / 1.5, 0.0)
    cos_theta = u @ earth_field_enu() / np.linalg.norm(earth_field_enu())
    expected = 1e-7 * 400.0 / 1.5**3 * math.sqrt(1.0 + 3.0 * cos_theta**2) * 1e6  # uT
    assert np.linalg.norm(d.disturbance[k]) == pytest.approx(expected, rel=1e-9)
    assert 11.8 < expected < 23.8  # the 12-24 uT of DipoleAnomaly.steel_structure's docstring
    assert np.linalg.norm(d.disturbance[d.t < 55.0], axis=1).max() < 0.2  # far away it hardly matters


def test_imu_drive_is_deterministic():
    a, b = simulate_imu_trace(seed=4, duration=5.0), simulate_imu_trace(seed=4, duration=5.0)
    c = simulate_imu_trace(seed=5, duration=5.0)
    assert np.array_equal(a.mag, b.mag) and np.array_equal(a.gyro, b.gyro)
    assert np.array_equal(a.heading, c.heading) and not np.array_equal(a.gyro, c.gyro)


@pytest.mark.parametrize("kwargs, match", [
    ({"duration": 0.0}, "duration and rate must be finite and > 0"),
    ({"rate": math.nan}, "duration and rate must be finite and > 0"),
    ({"duration": 0.001}, "at least one sample"),
    ({"script": ((0.0, 0.0, 1.0, 0.0, 0.0),)}, "duration > 0"),
])
def test_imu_drive_rejects_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        simulate_imu_trace(**({"duration": 1.0} | kwargs))


def test_heading_drive_rejects_bad_input():
    with pytest.raises(ValueError, match="calibration must be one of"):
        evaluate_heading(duration=1.0, calibration="magic")
    with pytest.raises(ValueError, match="at least 2 IMU samples"):
        evaluate_heading(duration=0.02)
    with pytest.raises(ValueError, match="ramp"):
        scripted_controls(np.zeros(2), ramp=-1.0)
    with pytest.raises(ValueError, match="method must be one of"):
        evaluate_heading(duration=1.0).error("kalman")


def test_drive_records_its_world_and_gnss():
    d = simulate_imu_trace(seed=0, duration=10.0, world=MISSPECIFIED_WORLD)
    assert d.world is MISSPECIFIED_WORLD and d.imu_config.mag_noise_std == pytest.approx(0.6)
    assert d.rate == pytest.approx(50.0)
    assert np.allclose(d.gnss.t, np.arange(1, 41) / 4.0)  # 4 Hz, the data set's rate
    err = d.gnss.position - np.column_stack([np.interp(d.gnss.t, d.t, d.position[:, k]) for k in (0, 1)])
    assert 0.05 < np.abs(err).max() < 4.0  # the SBAS receiver's error (0.85 m per axis), not exact
    same = simulate_imu_trace(seed=0, duration=10.0)
    assert same.world is MATCHED_WORLD and same.imu_config == ImuConfig()
    assert np.array_equal(same.gyro, simulate_imu_trace(seed=0, duration=10.0,
                                                        world=replace(MATCHED_WORLD, gnss_mode=None)).gyro)
    # The soft-iron change applies after the calibration: the fit is the same, the truth is not.
    changed = simulate_imu_trace(seed=0, duration=10.0, world=replace(MATCHED_WORLD,
                                 soft_iron_change=MISSPECIFIED_WORLD.soft_iron_change))
    assert np.array_equal(changed.calibration.matrix, same.calibration.matrix)
    assert not np.allclose(changed.true_calibration.matrix, same.true_calibration.matrix)


def test_misspecified_world_settings():
    w, nominal = MISSPECIFIED_WORLD, ImuConfig()
    assert w.imu.gyro_noise_density == 2 * nominal.gyro_noise_density
    assert w.imu.accel_noise_density == 2 * nominal.accel_noise_density
    assert w.imu.mag_noise_std == 2 * nominal.mag_noise_std
    assert w.imu.gyro_bias_random_walk == nominal.gyro_bias_random_walk  # only the white noise doubles
    assert w.disturbances == ((70.0, 1.0), (180.0, -1.0), (270.0, 1.0))
    assert w.steel_moment == MATCHED_WORLD.steel_moment == 400.0
    with pytest.raises(ValueError, match="soft_iron_change must be a 3x3 matrix"):
        HeadingWorld(soft_iron_change=((1.0, 0.0), (0.0, 1.0)))


@pytest.fixture(scope="module")
def misspecified():
    return simulate_imu_trace(seed=0, world=MISSPECIFIED_WORLD)


def test_misspecified_world_needs_the_residual_and_gnss(misspecified):
    today = evaluate_filters(misspecified)
    full = evaluate_filters(misspecified, HeadingEKFConfig(residual_harmonics=2), gnss=True)
    assert today.rmse()["ekf"] > 1.0  # the 1.46 deg soft-iron residual gets through
    assert full.rmse()["ekf"] < 0.5
    assert full.track.course_accepted.mean() > 0.95
    # NIS of the undisturbed updates: the residual inflates it; once it is learned, what is left is the
    # noise the filter was not told about: (4 s_m^2 / H^2 + floor^2) / (s_m^2 / H^2 + floor^2) = 3.3.
    cfg, h = HeadingEKFConfig(), 30.983
    noise_ratio = ((4 * cfg.mag_noise_std**2 / h**2 + cfg.heading_floor**2)
                   / (cfg.mag_noise_std**2 / h**2 + cfg.heading_floor**2))
    assert noise_ratio == pytest.approx(3.32, abs=0.01)
    assert today.nis[~today.disturbed].mean() > 2 * noise_ratio
    assert full.nis[~full.disturbed].mean() == pytest.approx(noise_ratio, rel=0.2)
