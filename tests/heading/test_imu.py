"""The simulated HWT905 (ipclab.heading.imu): the campus field, frames, noise levels, distortion and
calibration."""

import math
from dataclasses import replace

import numpy as np
import pytest

from ipclab.heading.field import earth_field_enu, earth_field_ned, rotation_body_to_enu
from ipclab.heading.imu import DipoleAnomaly, Imu9Axis, ImuConfig, MagCalibration, fit_ellipsoid

G = 9.80665
QUIET = ImuConfig(gyro_noise_density=0.0, gyro_bias_random_walk=0.0, gyro_turn_on_bias_std=0.0,
                  accel_noise_density=0.0, accel_turn_on_bias_std=0.0, mag_noise_std=0.0)


def test_campus_field_has_the_spec_elements():
    n, e, d = earth_field_ned()
    assert math.sqrt(n * n + e * e + d * d) == pytest.approx(46.981, abs=1e-9)  # uT, SPEC 5
    assert math.degrees(math.atan2(d, math.hypot(n, e))) == pytest.approx(48.74, abs=1e-9)  # inclination
    assert math.degrees(math.atan2(e, n)) == pytest.approx(-7.96, abs=1e-9)  # declination, west
    # Hand values: H = F cos I = 30.9829 uT, Z = F sin I = 35.3168 uT, north = H cos D = 30.6844 uT.
    assert math.hypot(n, e) == pytest.approx(30.9829, abs=1e-4)
    assert d == pytest.approx(35.3168, abs=1e-4)
    assert n == pytest.approx(30.6844, abs=1e-4)
    assert np.allclose(earth_field_enu(), [e, n, -d])


def test_rotation_axes_follow_the_heading_and_tilt_conventions():
    r = rotation_body_to_enu(np.array([0.0, math.pi / 2, math.pi]), 0.0, 0.0)
    assert np.allclose(r[0, :, 0], [0, 1, 0])  # heading 0: forward = north
    assert np.allclose(r[1, :, 0], [-1, 0, 0])  # heading +90 deg (CCW): forward = west
    assert np.allclose(r[2, :, 0], [0, -1, 0])
    rr = rotation_body_to_enu(0.3, roll=0.2, pitch=-0.4)
    assert np.allclose(rr @ rr.T, np.eye(3)) and np.linalg.det(rr) == pytest.approx(1.0)
    assert rotation_body_to_enu(0.0, roll=0.1)[2, 1] == pytest.approx(math.sin(0.1))  # left side up
    assert rotation_body_to_enu(0.0, pitch=0.1)[2, 0] == pytest.approx(-math.sin(0.1))  # nose down


def test_static_readings_level_and_tilted_without_noise():
    imu = Imu9Axis(QUIET)
    s = imu.read(0.7, 0.0, 0.02)
    assert np.allclose(s.gyro, 0.0) and np.allclose(s.accel, [0, 0, G])
    roll, pitch = math.radians(10.0), math.radians(-20.0)
    s = Imu9Axis(QUIET).read(0.7, 0.0, 0.02, roll=roll, pitch=pitch)
    sr, cr, sp, cp = math.sin(roll), math.cos(roll), math.sin(pitch), math.cos(pitch)
    expected = G * np.array([-sp, sr * cp, cr * cp])
    assert np.allclose(s.accel, expected)
    # The calibrated field is the ENU field seen from the body.
    body = rotation_body_to_enu(0.7, roll, pitch).T @ earth_field_enu()
    assert np.allclose(imu.true_calibration.apply(s.mag), body)
    assert np.linalg.norm(imu.true_calibration.apply(s.mag)) == pytest.approx(46.981)


def test_motion_terms_centripetal_forward_and_euler_rates():
    s = Imu9Axis(QUIET).read(0.0, 0.25, 0.02, forward_accel=0.5, speed=1.25)
    assert s.accel[0] == pytest.approx(0.5) and s.accel[1] == pytest.approx(1.25 * 0.25)  # v omega, left
    assert s.gyro[2] == pytest.approx(0.25)
    imu = Imu9Axis(QUIET)
    imu.read(0.0, 0.0, 0.1, roll=0.0)
    assert imu.read(0.0, 0.0, 0.1, roll=0.01).gyro[0] == pytest.approx(0.1)  # roll rate 0.01 rad / 0.1 s
    # Tilted and turning: omega_z = psi' cos(theta) cos(phi) (Z-Y-X Euler kinematics).
    imu = Imu9Axis(QUIET)
    g = [imu.read(0.0, 0.3, 0.02, roll=0.1, pitch=0.2).gyro for _ in range(2)][-1]
    assert g[2] == pytest.approx(0.3 * math.cos(0.2) * math.cos(0.1))
    assert g[0] == pytest.approx(-0.3 * math.sin(0.2))


def test_noise_levels_match_the_densities():
    dt, n = 0.02, 10000
    cfg = replace(ImuConfig(), gyro_bias_random_walk=0.0)
    imu = Imu9Axis(cfg, seed=5)
    readings = [imu.read(0.0, 0.0, dt) for _ in range(n)]
    s = np.array([np.concatenate([r.gyro, r.accel, r.mag]) for r in readings])
    assert np.allclose(s[:, :3].std(0), cfg.gyro_noise_density / math.sqrt(dt), rtol=0.04)
    assert np.allclose(s[:, 3:6].std(0), cfg.accel_noise_density / math.sqrt(dt), rtol=0.04)
    assert np.allclose(s[:, 6:].std(0), cfg.mag_noise_std, rtol=0.04)
    assert np.allclose(s[:, :3].mean(0), imu.gyro_bias, atol=5 * 8.7e-4 / math.sqrt(n))


def test_bias_random_walk_grows_with_sqrt_time():
    cfg = replace(QUIET, gyro_bias_random_walk=1e-3)
    dt, n = 0.5, 4000
    imu = Imu9Axis(cfg, seed=2)
    bias = np.array([(imu.read(0.0, 0.0, dt), imu.gyro_bias.copy())[1] for _ in range(n)])
    steps = np.diff(bias, axis=0)
    assert steps.std() == pytest.approx(1e-3 * math.sqrt(dt), rel=0.03)


def test_same_seed_same_readings():
    a, b, c = Imu9Axis(seed=3), Imu9Axis(seed=3), Imu9Axis(seed=4)
    ra = [a.read(0.1 * k, 0.1, 0.02) for k in range(5)]
    rb = [b.read(0.1 * k, 0.1, 0.02) for k in range(5)]
    rc = [c.read(0.1 * k, 0.1, 0.02) for k in range(5)]
    assert all(np.array_equal(x.mag, y.mag) and np.array_equal(x.gyro, y.gyro) for x, y in zip(ra, rb))
    assert not np.array_equal(ra[-1].gyro, rc[-1].gyro)


def test_known_calibration_inverts_hard_and_soft_iron():
    imu = Imu9Axis(QUIET)
    heading = np.linspace(-3, 3, 7)
    raw = imu.magnetometer(heading, 0.2, -0.1)
    true = np.einsum("...ji,j->...i", rotation_body_to_enu(heading, 0.2, -0.1), earth_field_enu())
    assert np.abs(np.linalg.norm(raw, axis=1) - 46.981).max() > 3.0  # the distortion is visible
    assert np.allclose(imu.true_calibration.apply(raw), true)


def test_ellipsoid_fit_recovers_the_distortion():
    imu = Imu9Axis(seed=1)
    rng = np.random.default_rng(0)
    raw = imu.magnetometer(rng.uniform(-np.pi, np.pi, 400), *rng.uniform(-1.3, 1.3, (2, 400)))
    cal = fit_ellipsoid(raw)
    assert np.allclose(cal.offset, imu.config.hard_iron, atol=0.2)  # uT
    assert np.allclose(cal.matrix @ np.asarray(imu.config.soft_iron), np.eye(3), atol=0.01)
    assert np.linalg.norm(cal.apply(raw), axis=1).std() < 0.5


def test_ellipsoid_fit_rejects_bad_input():
    with pytest.raises(ValueError, match="at least 9"):
        fit_ellipsoid(np.ones((5, 3)))
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        fit_ellipsoid(np.ones((20, 2)))
    bad = np.ones((20, 3))
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match="finite"):
        fit_ellipsoid(bad)
    with pytest.raises(ValueError, match="finite"):
        MagCalibration().apply([0.0, np.inf, 1.0])


def test_dipole_field_on_axis_and_equator():
    # Point dipole, m = 400 A m^2 along z: on the axis at 2 m B = 2 * 1e-7 * 400 / 8 T = 10 uT along m,
    # on the equator B = -1e-7 * 400 / 8 T = -5 uT.
    d = DipoleAnomaly(np.zeros(3), np.array([0.0, 0.0, 400.0]))
    assert np.allclose(d.field([0.0, 0.0, 2.0]), [0, 0, 10.0])
    assert np.allclose(d.field([[2.0, 0.0, 0.0], [0.0, -2.0, 0.0]]), [[0, 0, -5.0], [0, 0, -5.0]])
    s = DipoleAnomaly.steel_structure([0, 0, 0])
    assert np.allclose(s.moment / np.linalg.norm(s.moment), earth_field_enu() / 46.981)
    with pytest.raises(ValueError, match="singular"):
        d.field([0.0, 0.0, 0.0])


def test_disturbance_adds_to_the_field():
    imu = Imu9Axis(QUIET)
    clean = imu.true_calibration.apply(imu.read(0.0, 0.0, 0.02).mag)
    bent = imu.true_calibration.apply(imu.read(0.0, 0.0, 0.02, disturbance=[10.0, 0.0, 0.0]).mag)
    assert np.allclose(bent - clean, [0.0, -10.0, 0.0])  # east is to the right (-y) when facing north


@pytest.mark.parametrize("kwargs, match", [
    ({"dt": 0.0}, "dt must be > 0"),
    ({"heading": math.nan}, "finite"),
    ({"disturbance": [1.0, 2.0]}, r"shape \(3,\)"),
])
def test_read_rejects_bad_input(kwargs, match):
    args = {"heading": 0.0, "yaw_rate": 0.0, "dt": 0.02} | kwargs
    with pytest.raises(ValueError, match=match):
        Imu9Axis().read(**args)


def test_config_rejects_bad_values():
    with pytest.raises(ValueError, match="mag_noise_std"):
        ImuConfig(mag_noise_std=-1.0)
    with pytest.raises(ValueError, match="soft_iron"):
        ImuConfig(soft_iron=((1.0, 0.0), (0.0, 1.0)))


def test_change_distortion_after_calibration():
    imu = Imu9Axis(QUIET)
    before = imu.magnetometer(0.3)
    extra = ((1.04, 0.02, 0.0), (0.02, 0.98, 0.0), (0.0, 0.0, 1.0))
    imu.change_distortion(soft_iron=extra, hard_iron=[0.5, -0.5, 0.0])
    after = imu.magnetometer(0.3)
    body = rotation_body_to_enu(0.3).T @ earth_field_enu()
    soft = np.asarray(QUIET.soft_iron) @ np.asarray(extra)
    assert np.allclose(after, soft @ body + np.asarray(QUIET.hard_iron) + [0.5, -0.5, 0.0])
    assert not np.allclose(after, before)
    assert np.allclose(imu.true_calibration.apply(after), body)  # the exact inverse of the new distortion
    with pytest.raises(ValueError, match="positive determinant"):
        imu.change_distortion(soft_iron=-np.eye(3))


def test_campus_horizontal_field():
    import ipclab.heading.field as hf

    assert hf.CAMPUS_HORIZONTAL_FIELD == pytest.approx(30.9829, abs=1e-4)  # F cos I, worked by hand above
