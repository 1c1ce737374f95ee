"""The adaptive heading filter (issue 30): datasheet, standstill, tilt filter, disturbance detector, the
Myers-Tapley magnetometer noise, the drawn worlds, and the whole filter on one drive it was not told about."""

import math
from dataclasses import replace

import numpy as np
import pytest

from ipclab.heading.adaptive import AdaptiveHeadingConfig, adaptive_inputs, run_adaptive_heading
from ipclab.heading.batch import run_heading_ekf
from ipclab.heading.datasheet import BMX160, ImuDatasheet
from ipclab.heading.disturbance import FieldCheck, field_disturbed
from ipclab.heading.ekf import HeadingEKF, HeadingEKFConfig
from ipclab.heading.field import CAMPUS_FIELD_NT, CAMPUS_INCLINATION_DEG, rotation_body_to_enu
from ipclab.heading.imu import STANDARD_GRAVITY, Imu9Axis, ImuConfig
from ipclab.heading.standstill import field_norm_and_dip, measure_standstill
from ipclab.heading.tilt import WHILL_TOP_SPEED, TiltConfig, track_tilt
from ipclab.heading.trace import (
    DRAWN_NOISE_SCALE,
    DRAWN_STRUCTURE_GAP,
    MISSPECIFIED_WORLD,
    draw_world,
    simulate_imu_trace,
    tilt_rotation,
)
from ipclab.route.geodesy import wrap_angle

DT = 0.02  # [s] 50 Hz
F_UT = CAMPUS_FIELD_NT * 1e-3  # [uT] 46.981
DIP = math.radians(CAMPUS_INCLINATION_DEG)  # [rad] 48.74 deg


def test_datasheet_figures_in_si_units():
    # by hand: 0.007 deg/s/sqrt(Hz) = 0.007 * pi / 180 = 1.2217e-4 rad/s/sqrt(Hz);
    # 180 ug/sqrt(Hz) = 180e-6 * 9.80665 = 1.7652e-3 m/s^2/sqrt(Hz)
    assert BMX160.gyro_noise_density == pytest.approx(1.2217e-4, rel=1e-4)
    assert BMX160.accel_noise_density == pytest.approx(1.7652e-3, rel=1e-4)
    assert BMX160.mag_noise_std == 0.6
    # not the simulated sensor's truth, which the paper's filter is told
    nominal = ImuConfig()
    assert BMX160.gyro_noise_density != nominal.gyro_noise_density
    assert BMX160.mag_noise_std != nominal.mag_noise_std
    with pytest.raises(ValueError, match="mag_noise_std must be finite and > 0, got 0.0"):
        ImuDatasheet("x", 1e-4, 1e-5, 1e-3, 1e-3, 0.0)


def test_field_norm_and_dip_of_the_campus_field():
    # The WMM field at the campus, level: |B| = 46.981 uT, dip 48.74 deg; tilted, the levelling undoes it.
    b = np.array([0.0, F_UT * math.cos(DIP), -F_UT * math.sin(DIP)])  # ENU: north and down, no declination
    for heading, roll, pitch in [(0.0, 0.0, 0.0), (1.0, 0.1, -0.2), (-2.5, -0.15, 0.05)]:
        body = rotation_body_to_enu(heading, roll, pitch).T @ b
        norm, dip = field_norm_and_dip(body, roll, pitch)
        assert float(norm) == pytest.approx(46.981, abs=1e-9)
        assert math.degrees(float(dip)) == pytest.approx(48.74, abs=1e-9)


def still_then_moving(config: ImuConfig, still_s: float, seed: int = 0):
    """An IMU standing level for ``still_s`` seconds, then turning at 0.3 rad/s (raw arrays)."""
    imu = Imu9Axis(config, seed)
    n_still, n_move = int(still_s / DT), 500
    rate = np.r_[np.zeros(n_still), np.full(n_move, 0.3)]
    heading = 0.4 + np.cumsum(rate) * DT
    s = [imu.read(h, w, DT) for h, w in zip(heading, rate)]
    return (np.array([x.gyro for x in s]), np.array([x.accel for x in s]), np.array([x.mag for x in s]), imu,
            n_still)


def test_standstill_measures_noise_bias_and_field():
    cfg = ImuConfig(gyro_noise_density=math.radians(0.02), accel_noise_density=500e-6 * STANDARD_GRAVITY,
                    mag_noise_std=0.5, gyro_bias_random_walk=0.0)
    gyro, accel, mag, imu, n_still = still_then_moving(cfg, 10.0)
    st = measure_standstill(gyro, accel, mag, DT, imu.true_calibration)
    assert st is not None
    # the still stretch is found: 10 s, less the 1-s trim, within a few samples
    assert abs(st.samples - (n_still - 50)) <= 3
    n = st.samples
    # a standard deviation of n readings is known to 1 / sqrt(2 (n - 1)) (2.4 % for 450); three axes averaged:
    # allow 4 of the single-axis widths
    tol = 4.0 / math.sqrt(2 * (n - 1))
    assert st.gyro_noise_density == pytest.approx(cfg.gyro_noise_density, rel=tol)
    assert st.accel_noise_density == pytest.approx(cfg.accel_noise_density, rel=tol)
    assert st.mag_noise_std == pytest.approx(0.5, rel=tol)
    # the bias: the mean of n readings of noise N / sqrt(dt) is known to N / sqrt(n dt)
    width = cfg.gyro_noise_density / math.sqrt(n * DT)
    np.testing.assert_allclose(st.gyro_bias, imu.gyro_bias, atol=5 * width)
    # level and in the undisturbed campus field
    assert st.field_norm == pytest.approx(46.981, abs=0.1)
    assert math.degrees(st.field_dip) == pytest.approx(48.74, abs=0.2)
    assert abs(st.roll) < math.radians(0.3) and abs(st.pitch) < math.radians(0.3)  # accel bias 0.02 m/s^2


def test_no_standstill_is_none():
    cfg = ImuConfig()
    gyro, accel, mag, imu, _ = still_then_moving(cfg, 1.5)  # 1.5 s still, 0.5 s after the trim
    assert measure_standstill(gyro, accel, mag, DT, imu.true_calibration) is None


def steady_turn(speed: float, yaw_rate: float, seconds: float, seed: int = 0):
    """Level ground, a steady turn from the start: truth roll = pitch = 0, the accelerometer reads v w."""
    cfg = ImuConfig(gyro_turn_on_bias_std=0.0, accel_turn_on_bias_std=0.0)
    imu = Imu9Axis(cfg, seed)
    n = int(seconds / DT)
    heading = np.cumsum(np.full(n, yaw_rate)) * DT
    s = [imu.read(h, yaw_rate, DT, speed=speed) for h in heading]
    return np.array([x.gyro for x in s]), np.array([x.accel for x in s])


def test_tilt_filter_is_not_bent_by_a_turn():
    # a 30-s turn at 0.2 rad/s and 1.25 m/s: the accelerometer's roll is off by atan(v w / g)
    # = atan(0.25 / 9.80665) = 1.460 deg; the tilt filter, started level, stays within 0.2 deg
    gyro, accel = steady_turn(1.25, 0.2, 30.0)
    accel_roll = np.arctan2(accel[:, 1], accel[:, 2])
    assert math.degrees(float(np.median(accel_roll))) == pytest.approx(1.460, abs=0.02)
    roll, pitch = track_tilt(gyro, accel, np.full(len(gyro), DT), None, TiltConfig(), 0.0, 0.0,
                             math.radians(0.1))
    assert math.degrees(np.abs(roll).max()) < 0.2
    assert math.degrees(np.abs(pitch).max()) < 0.2
    # the turning rule: v_max |w| = 1.667 * 0.2 = 0.33 m/s^2 > 0.05 m/s^2
    assert WHILL_TOP_SPEED == pytest.approx(6.0 / 3.6)


def test_tilt_filter_follows_a_real_slope():
    # straight, still accelerometer-true: a roll of 3 deg reached in 1.5 s is tracked to 0.1 deg
    imu = Imu9Axis(ImuConfig(gyro_turn_on_bias_std=0.0, accel_turn_on_bias_std=0.0), 1)
    t = np.arange(1, 1001) * DT
    true_roll = np.radians(3.0) * np.clip((t - 5.0) / 1.5, 0.0, 1.0)
    s = [imu.read(0.3, 0.0, DT, roll=r) for r in true_roll]
    gyro, accel = np.array([x.gyro for x in s]), np.array([x.accel for x in s])
    roll, _ = track_tilt(gyro, accel, np.full(len(t), DT), None, TiltConfig(), 0.0, 0.0)
    assert math.degrees(np.abs(roll - true_roll)[t > 8.0].max()) < 0.1


def test_wheel_speed_gate_keeps_a_wrong_wheel_from_bending_the_tilt():
    # the wheel says 2.5 m/s while the vehicle turns at 1.25 m/s: the corrected specific force is off by
    # -0.25 m/s^2 (-1.46 deg); gated, the filter falls back to the IMU-only rule; ungated, it follows the
    # wheel.
    # The tilt is known to 0.2 deg and the gyro's bias to 0.005 deg/s, as after a standstill: the first wrong
    # update's NIS is (1.46 / 0.2)^2 = 53, and the tilt's uncertainty grows to only 0.25 deg in the 30 s.
    gyro, accel = steady_turn(1.25, 0.2, 30.0, seed=2)
    d, wrong = np.full(len(gyro), DT), np.full(len(gyro), 2.5)
    known, cfg = math.radians(0.2), TiltConfig(initial_bias_std=math.radians(0.005))
    gated, _ = track_tilt(gyro, accel, d, wrong, cfg, 0.0, 0.0, known)
    ungated, _ = track_tilt(gyro, accel, d, wrong, replace(cfg, wheel_speed_gate=False), 0.0, 0.0, known)
    right, _ = track_tilt(gyro, accel, d, np.full(len(gyro), 1.25), cfg, 0.0, 0.0, known)
    assert math.degrees(np.abs(gated).max()) < 0.3
    assert math.degrees(abs(ungated[-1])) == pytest.approx(1.46, abs=0.1)
    assert math.degrees(np.abs(right).max()) < 0.2


def test_field_check_thresholds_by_hand():
    # width of the length: sqrt(0.3^2 + (0.03 * 46.981)^2) = sqrt(0.09 + 1.98645) = 1.4410 uT;
    # 3 widths 4.323 uT
    b = np.array([0.0, F_UT * math.cos(DIP), -F_UT * math.sin(DIP)])
    unit = b / np.linalg.norm(b)
    mags = np.array([b, b + 4.2 * unit, b + 4.45 * unit, b - 4.45 * unit])  # level, heading 0: body = ENU
    flags = field_disturbed(mags, np.zeros(4), np.zeros(4), F_UT, DIP, 0.3)
    assert flags.tolist() == [False, False, True, True]
    # along the field the dip does not change; at right angles in the vertical plane it does: the dip width
    # is sqrt((0.3 / 46.981)^2 + (2 deg)^2) = 2.0012 deg, 3 widths 6.004 deg; a field turned by 5.9 deg is
    # not flagged, one turned by 6.1 deg is (its length unchanged)
    def turned(deg):
        a = DIP + math.radians(deg)
        return np.array([0.0, F_UT * math.cos(a), -F_UT * math.sin(a)])
    flags = field_disturbed(np.array([turned(5.9), turned(6.1)]), np.zeros(2), np.zeros(2), F_UT, DIP, 0.3)
    assert flags.tolist() == [False, True]
    with pytest.raises(ValueError, match="reference length > 0 uT"):
        field_disturbed(mags, np.zeros(4), np.zeros(4), 0.0, DIP, 0.3)
    with pytest.raises(ValueError, match="FieldCheck.sigmas must be finite and > 0, got -1"):
        FieldCheck(sigmas=-1)


def test_myers_tapley_measures_a_doubled_magnetometer_noise():
    # configured R = (0.3 / 31)^2, true noise twice that: the windowed estimate finds the ratio 4
    h = 31.0
    cfg = HeadingEKFConfig(mag_noise_std=0.3, heading_floor=0.0, gyro_noise_density=1e-6,
                           gyro_bias_random_walk=1e-9, initial_bias_std=1e-6, gate=math.inf,
                           adapt_mag_noise=True, mag_period=DT)
    ekf = HeadingEKF(cfg)
    rng = np.random.default_rng(0)
    sigma = 2.0 * 0.3 / h
    scales = []
    for k in range(4000):
        ekf.advance(DT, 0.0, 0.0, 0.0, 0.5 + rng.normal(0.0, sigma), h, k * DT)
        scales.append(ekf.mag_noise_scale)
    assert scales[50] == 1.0  # until the window of 100 is full
    # the mean over 3000 updates of windows of 100: the ratio 4, to a few per cent
    assert float(np.mean(scales[1000:])) == pytest.approx(4.0, rel=0.08)
    nis = np.array([n for _, n, _ in ekf.nis_log[1000:]])
    assert float(nis.mean()) == pytest.approx(1.0, rel=0.1)  # chi-square(1) once R is right


def test_flagged_reading_is_rejected_before_the_gate():
    ekf = HeadingEKF(HeadingEKFConfig(mag_period=DT))
    ekf.advance(DT, 0.0, 0.0, 0.0, 0.2, 31.0, DT)
    before = ekf.heading
    ekf.advance(DT, 0.0, 0.0, 0.0, 0.2 + 1e-4, 31.0, 2 * DT, disturbed=True)  # a tiny innovation, flagged
    assert ekf.rejected and ekf.heading == before
    ekf.advance(DT, 0.0, 0.0, 0.0, 0.2 + 1e-4, 31.0, 3 * DT)
    assert not ekf.rejected and ekf.heading != before


def test_tilt_rotation_is_a_rotation_by_its_angle():
    r = np.array(tilt_rotation(math.radians(2.0), math.radians(40.0)))
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(r) == pytest.approx(1.0)
    up = r @ np.array([0.0, 0.0, 1.0])
    assert math.degrees(math.acos(up[2])) == pytest.approx(2.0, abs=1e-9)  # the vertical tilts by 2 deg
    axis = np.array([math.cos(math.radians(40.0)), math.sin(math.radians(40.0)), 0.0])
    np.testing.assert_allclose(r @ axis, axis, atol=1e-12)  # about a horizontal axis 40 deg left of forward


def test_drawn_worlds_are_seeded_and_within_their_ranges():
    a, b = draw_world(1), draw_world(1)
    assert a == b and a != draw_world(2) and a.name == "drawn-1"
    nominal = ImuConfig()
    for seed in range(20):
        w = draw_world(seed)
        scale = w.imu.mag_noise_std / nominal.mag_noise_std
        assert DRAWN_NOISE_SCALE[0] <= scale <= DRAWN_NOISE_SCALE[1]
        assert w.imu.gyro_noise_density == pytest.approx(scale * nominal.gyro_noise_density)
        times = np.array([t for t, _ in w.disturbances])
        assert 2 <= len(times) <= 4 and np.all(np.diff(times) >= DRAWN_STRUCTURE_GAP)
        assert all(0.8 <= abs(o) <= 1.5 for _, o in w.disturbances)


def test_adaptive_config_errors_say_what_came():
    with pytest.raises(ValueError, match="residual_harmonics must be 0, 1 or 2, got 3"):
        AdaptiveHeadingConfig(residual_harmonics=3)


@pytest.fixture(scope="module")
def misspecified_drive():
    return simulate_imu_trace(0, world=MISSPECIFIED_WORLD)


def test_adaptive_filter_measures_the_world_it_was_not_told(misspecified_drive):
    d = misspecified_drive
    prep = adaptive_inputs(d.gyro, d.accel, d.mag, d.dt, None, d.calibration)
    st, imu = prep.standstill, d.world.imu
    assert st is not None and 4.0 < st.duration + 1.0 < 5.5  # the script's 5-s standstill (and the trim)
    # the world's noise is twice the nominal; the standstill finds it (about 210 samples: 4 of ~5 % widths)
    assert st.gyro_noise_density == pytest.approx(imu.gyro_noise_density, rel=0.2)
    assert st.mag_noise_std == pytest.approx(imu.mag_noise_std, rel=0.2)
    assert prep.ekf_config.mag_noise_std == st.mag_noise_std and prep.ekf_config.residual_harmonics == 2
    # the structures at 1.0 m: the detector flags readings near them and (almost) none far from them
    earth = imu.earth_field
    bend = np.abs(wrap_angle(np.arctan2(earth[1] + d.disturbance[:, 1], earth[0] + d.disturbance[:, 0])
                             - math.atan2(earth[1], earth[0])))
    flags = prep.inputs.disturbed
    assert flags[bend > math.radians(5.0)].mean() > 0.8  # the NIS gate is still behind it
    assert flags[bend < math.radians(0.1)].mean() < 0.01


def test_adaptive_filter_beats_the_paper_filter_imu_only(misspecified_drive):
    d = misspecified_drive
    adaptive = run_adaptive_heading(d.gyro, d.accel, d.mag, d.dt, None, None, None, d.calibration)
    paper = run_heading_ekf(d.gyro, d.accel, d.mag, d.dt, None, None, HeadingEKFConfig(), d.calibration)

    def rmse(h):
        return math.degrees(math.sqrt(np.mean(wrap_angle(h - d.heading) ** 2)))

    # results/heading/comparison.json, drive seed 0: adaptive about 0.24 deg, the paper's EKF about 1.29 deg
    assert rmse(adaptive.heading) < 0.5 < 1.0 < rmse(paper.heading)
    again = run_adaptive_heading(d.gyro, d.accel, d.mag, d.dt, None, None, None, d.calibration)
    np.testing.assert_array_equal(again.heading, adaptive.heading)  # deterministic
