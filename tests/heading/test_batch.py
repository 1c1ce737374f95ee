"""The heading filters on recorded arrays (ipclab.heading.batch, run_complementary): same headings as the
drive and as stepping, the EKF algebra against filterpy, GNSS course alone, and bad input."""

import math

import numpy as np
import pytest

from ipclab.heading.batch import run_heading_ekf
from ipclab.heading.complementary import ComplementaryFilter, run_complementary
from ipclab.heading.ekf import HeadingEKF, HeadingEKFConfig
from ipclab.heading.evaluation import evaluate_filters, evaluate_heading
from ipclab.heading.measurements import heading_inputs
from ipclab.heading.trace import simulate_imu_trace
from ipclab.route.geodesy import wrap_angle


@pytest.fixture(scope="module")
def drive():
    return simulate_imu_trace(seed=1, duration=90.0)  # a turn, a slope, the first structure at 70 s


def test_batch_reproduces_the_drive_exactly(drive):
    for cfg in (HeadingEKFConfig(), HeadingEKFConfig(residual_harmonics=2)):
        result = evaluate_filters(drive, cfg)
        track = run_heading_ekf(drive.gyro, drive.accel, drive.mag, drive.dt, drive.speed, config=cfg,
                                calibration=drive.calibration)
        assert np.array_equal(result.ekf, track.heading)
        assert np.array_equal(result.nis, track.mag_nis)
        assert np.array_equal(result.accepted, track.mag_accepted)
    comp = run_complementary(drive.gyro, drive.accel, drive.mag, drive.dt, drive.speed, drive.calibration)
    assert np.array_equal(evaluate_filters(drive).complementary, comp)
    # evaluate_heading is the same drive filtered the same way.
    again = evaluate_heading(seed=1, duration=90.0)
    assert np.array_equal(again.ekf, evaluate_filters(drive).ekf)


def test_stepping_gives_the_batch_headings(drive):
    cfg = HeadingEKFConfig(residual_harmonics=2)
    track = run_heading_ekf(drive.gyro, drive.accel, drive.mag, drive.dt, drive.speed, config=cfg,
                            calibration=drive.calibration)
    ekf, cf = HeadingEKF(cfg, drive.calibration), ComplementaryFilter(calibration=drive.calibration)
    stepped = np.array([[f.step(drive.sample(k), drive.dt, float(v)) for f in (ekf, cf)]
                        for k, v in enumerate(drive.speed)])
    # The same arithmetic; numpy's vectorised and one-element trigonometry may differ in the last bit.
    assert np.abs(wrap_angle(stepped[:, 0] - track.heading)).max() < 1e-12
    assert np.abs(wrap_angle(stepped[:, 1] - evaluate_filters(drive).complementary)).max() < 1e-12
    assert np.allclose(ekf.P, track.P[-1], atol=1e-15)
    assert len(ekf.nis_log) == len(track.mag_nis) == (len(drive.t) - 1) // 5  # 10 Hz of a 50 Hz IMU


def test_track_covariance_is_honest_only_with_the_residual_state(drive):
    # The calibration's residual error depends on the heading, so from update to update it is correlated,
    # not the white noise the plain filter's heading floor assumes: its claimed std is too small. Learning
    # the residual puts that error into the state, and the claimed std matches the actual error.
    ratios = []
    for cfg in (HeadingEKFConfig(), HeadingEKFConfig(residual_harmonics=2)):
        track = run_heading_ekf(drive.gyro, drive.accel, drive.mag, drive.dt, drive.speed, config=cfg,
                                calibration=drive.calibration)
        late = drive.t > 10.0
        z = wrap_angle(track.heading - drive.heading)[late] / track.heading_std[late]
        ratios.append(float(np.sqrt(np.mean(z**2))))
        assert np.allclose(track.P, np.swapaxes(track.P, 1, 2))
        assert 0.9 < track.nis_fraction_inside() < 1.0  # the NIS alone does not show it
    assert ratios[0] > 2.0  # overconfident
    # No longer overconfident; cautious rather, this early (90 s, no full turn yet: the residual's prior is
    # still in the heading's variance). Over whole 5-minute drives the ratio is 0.6-1.1.
    assert 0.3 < ratios[1] < 1.2


def test_update_equals_filterpys_extended_kalman_filter():
    filterpy = pytest.importorskip("filterpy.kalman")
    ekf = HeadingEKF(HeadingEKFConfig(residual_harmonics=2))
    rng = np.random.default_rng(0)
    a = rng.normal(size=(6, 6))
    ekf.x = np.array([0.3, 0.002, 0.01, -0.02, 0.005, 0.0])
    ekf.P = a @ a.T * 1e-4 + np.eye(6) * 1e-5
    ekf._started, ekf._psi_lin = True, 0.3
    ref = filterpy.ExtendedKalmanFilter(dim_x=6, dim_z=1)
    ref.x, ref.P = ekf.x.copy().reshape(6, 1), ekf.P.copy()
    z, r = 0.31, 1e-4
    ekf.mag_update(z, r)
    basis = [1.0, 0.0] + [f(k * (0.3 + ekf.config.declination)) for k in (1, 2) for f in (math.cos, math.sin)]
    h = np.array([basis])
    ref.update(np.array([[z]]), lambda x: h, lambda x: h @ x, R=np.array([[r]]))
    assert np.allclose(ekf.x, ref.x.ravel(), atol=1e-15) and np.allclose(ekf.P, ref.P, atol=1e-15)
    # And the prediction: F = [[1, -dt], [0, 1]] on (psi, b), identity on the residual, plus Q.
    ref.F, ref.Q = np.eye(6), ekf._q * 0.0
    ref.F[0, 1] = -0.02
    p_before = ekf.P.copy()
    ekf.predict(0.1, 0.02)
    assert np.allclose(ekf.P - ekf._q, ref.F @ p_before @ ref.F.T, atol=1e-16)


def test_gnss_course_alone_recovers_a_heading_bias_on_a_straight_drive():
    script = ((5.0, 0.0, 0.0, 0.0, 0.0), (115.0, 0.0, 1.0, 0.0, 0.0))  # 2 min straight at 1.25 m/s
    d = simulate_imu_trace(seed=2, duration=120.0, script=script, disturbances=(), start_heading=-0.8)
    wrong = float(d.heading[0]) + math.radians(10.0)  # a heading 10 deg off, no magnetometer
    track = run_heading_ekf(d.gyro, d.accel, None, d.dt, d.speed, gnss=d.gnss, initial_heading=wrong)
    err = np.degrees(wrap_angle(track.heading - d.heading))
    assert abs(err[0]) == pytest.approx(10.0, abs=0.01)
    # Chords of 4 s from the first fix at 0.25 s: the two that include the standstill (to 5 s, then a 1.5 s
    # ramp) are dropped, 27 remain, each 5 m long with 0.34 m of chord error per axis: ~3.9 deg each,
    # 0.75 deg together for a constant heading; the gyro bias, unknown without a magnetometer, doubles it.
    assert len(track.course_t) == 27 and track.course_accepted.all()
    assert track.course_t[0] == pytest.approx(12.26)  # the chord 8.25-12.25 s, at the next IMU sample
    std = math.degrees(track.heading_std[-1])
    assert 0.75 < std < 2.0
    assert abs(err[-1]) < 3.0 * std
    assert np.abs(err[d.t > 60.0]).max() < 3.0
    # Without any course the heading stays 10 deg off and drifts with the gyro bias it cannot learn:
    # the error is 10 deg plus the bias integrated over the drive (gyro noise: 0.01 deg/sqrt(s) x 11 s^0.5).
    coast = run_heading_ekf(d.gyro, d.accel, None, d.dt, d.speed, initial_heading=wrong)
    drift = math.degrees(float(np.sum(d.gyro_bias[1:, 2]) * d.dt))
    assert np.degrees(wrap_angle(coast.heading - d.heading))[-1] == pytest.approx(10.0 + drift, abs=0.4)
    assert abs(drift) > 1.0


def test_without_magnetometer_the_first_course_starts_the_filter():
    script = ((2.0, 0.0, 0.0, 0.0, 0.0), (40.0, 0.0, 1.0, 0.0, 0.0))
    d = simulate_imu_trace(seed=0, duration=42.0, script=script, disturbances=(), start_heading=2.0)
    track = run_heading_ekf(d.gyro, d.accel, None, d.dt, d.speed, gnss=d.gnss)
    started = np.isfinite(track.heading)
    assert not started[0] and started[-1]
    assert np.isnan(track.course_nis[0])  # the starting course is not a gated update
    first = np.argmax(started)
    assert d.t[first] == pytest.approx(track.course_t[0]) and d.t[first] >= 6.0  # moving for one baseline
    assert abs(np.degrees(wrap_angle(track.heading[-1] - d.heading[-1]))) < 5.0


@pytest.mark.parametrize("change, match", [
    (lambda a: {"gyro": np.where(np.arange(a["n"])[:, None] == 7, np.nan, a["gyro"])},
     r"gyro contains NaN or inf \(first at sample 7"),
    (lambda a: {"mag": a["mag"][:-1]},
     r"the same number of samples, got \{'gyro': 50, 'accel': 50, 'mag': 49\}"),
    (lambda a: {"dt": 0.0}, r"dt must be finite and > 0 s \(a sample rate > 0 Hz\), got 0.0"),
    (lambda a: {"dt": math.inf}, r"dt must be finite and > 0 s"),
    (lambda a: {"accel": a["accel"][:, :2]}, r"accel must have shape \(N, 3\) with N >= 1, got \(50, 2\)"),
    (lambda a: {"speed": np.ones(3)}, r"speed must have shape \(50,\), got \(3,\)"),
    (lambda a: {"mag": None}, "without a magnetometer needs GNSS fixes or an initial heading"),
])
def test_bad_input_is_a_clear_error(drive, change, match):
    arrays = {"gyro": drive.gyro[:50], "accel": drive.accel[:50], "mag": drive.mag[:50], "dt": drive.dt,
              "speed": None, "n": 50}
    arrays |= change(arrays)
    with pytest.raises(ValueError, match=match):
        run_heading_ekf(arrays["gyro"], arrays["accel"], arrays["mag"], arrays["dt"], arrays["speed"])


def test_complementary_batch_rejects_bad_input(drive):
    with pytest.raises(ValueError, match="needs a magnetometer"):
        run_complementary(drive.gyro, drive.accel, None, drive.dt)
    with pytest.raises(ValueError, match="mag contains NaN"):
        run_complementary(drive.gyro, drive.accel, np.full_like(drive.mag, np.nan), drive.dt)
    with pytest.raises(ValueError, match="mag_period must be finite"):
        ComplementaryFilter(mag_period=0.0)


def test_inputs_remove_the_vehicles_acceleration_from_the_tilt(drive):
    # In the 90 deg turn (45-51 s) the centripetal v w = 1.25 * 0.25 m/s^2 reads as 1.8 deg of roll unless
    # the speed is known.
    turn = (drive.t > 47.0) & (drive.t < 50.0)
    with_speed = heading_inputs(drive.gyro, drive.accel, drive.mag, drive.dt, drive.speed)
    without = heading_inputs(drive.gyro, drive.accel, drive.mag, drive.dt)
    lean = math.degrees(math.atan(1.25 * 0.25 / 9.80665))
    assert np.degrees(np.abs(without.roll[turn] - drive.roll[turn])).mean() == pytest.approx(lean, abs=0.3)
    # With it only the accelerometer's bias (0.02 m/s^2: 0.12 deg) and noise (0.12 deg a sample) are left.
    assert np.degrees(np.abs(with_speed.roll[turn] - drive.roll[turn])).mean() < 0.3
