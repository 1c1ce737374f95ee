"""A simulated campus drive for the heading filters: truth, raw IMU readings, and every estimator on them.

The paper (Section III-A, after Eq. 12) takes the bearing theta_ro of Eq. 12 from an EKF on a 9-axis IMU.
This module gives that filter a drive to be judged on: the WHILL model of [ipclab.vehicle][] follows a
scripted 5-minute route (straights, corners, a loop, a U-turn, slopes) past two steel structures, the
simulated HWT905 of [ipclab.imu][] reads it at 50 Hz, and
[simulate_heading_drive][ipclab.heading_drive.simulate_heading_drive] runs the four heading methods of
[ipclab.ekf][] (magnetometer only, gyro only, complementary, EKF) on the same readings. Notebook 03 and the
tests use it for the EKF's RMSE, its gate and its NIS consistency.

Frames as in [ipclab.imu][]: world ENU (x east, y north, z up), heading counter-clockwise from north.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ipclab.ekf import (
    CHI2_1DOF_2_5,
    CHI2_1DOF_97_5,
    COMPLEMENTARY_TIME_CONSTANT,
    ComplementaryFilter,
    HeadingEKF,
    HeadingEKFConfig,
    integrate_gyro,
    magnetometer_heading,
)
from ipclab.imu import DipoleAnomaly, Imu9Axis, ImuConfig, ImuSample, MagCalibration, fit_ellipsoid
from ipclab.vehicle import VehicleState, step, wrap_angle

IMU_HEIGHT = 0.6  # [m] height of the IMU above the ground and of the structures' dipoles, chosen
RAMP_TIME = 1.5  # [s] every segment's commands and terrain tilt blend linearly from the previous ones
CAMPUS_DRIVE_START_HEADING = math.radians(150.0)  # [rad] facing south-south-west: turns cross +-180 deg
# Segments (duration [s], steering, throttle, pitch [deg], roll [deg]): straights, 90 and 120 deg corners, a
# slope up and down, a cross slope, a full loop and a U-turn; about 300 s at the WHILL's 1.25 m/s.
CAMPUS_DRIVE_SCRIPT = (
    (5.0, 0.0, 0.0, 0.0, 0.0),  # standing still after power-on
    (40.0, 0.0, 1.0, 0.0, 0.0),  # straight
    (6.3, 0.25, 1.0, 0.0, 0.0),  # left 90 deg
    (30.0, 0.0, 1.0, -3.0, 0.0),  # up a 3 deg slope (nose up = negative pitch about y-left)
    (25.0, 0.0, 1.0, 0.0, 0.0),
    (8.4, -0.25, 1.0, 0.0, 0.0),  # right 120 deg
    (20.0, 0.0, 1.0, 0.0, 2.5),  # cross slope
    (31.4, 0.2, 1.0, 0.0, 0.0),  # a full loop to the left
    (25.0, 0.0, 1.0, 0.0, 0.0),
    (12.6, -0.25, 1.0, 0.0, 0.0),  # U-turn to the right
    (40.0, 0.0, 1.0, 3.0, 0.0),  # down a 3 deg slope
    (6.3, 0.25, 1.0, 0.0, 0.0),  # left 90 deg
    (45.0, 0.0, 1.0, 0.0, 0.0),
    (5.0, 0.0, 0.0, 0.0, 0.0),  # stop
)
# (time [s], lateral offset [m], positive = left of the path): the two steel structures passed.
CAMPUS_DRIVE_DISTURBANCES = ((70.0, 1.5), (180.0, -1.5))
CALIBRATION_READINGS = 200  # raw readings of the calibration tumble before the drive
DISTURBED_HEADING_ERROR = math.radians(3.0)  # [rad] an update counts as disturbed when the structures bend
#                                              the field's horizontal direction by more than this

# A segment script: rows of (duration [s], steering [-], throttle [-], pitch [deg], roll [deg]).
Script = Sequence[Sequence[float]]


def scripted_controls(t: np.ndarray | Sequence[float] | float, script: Script = CAMPUS_DRIVE_SCRIPT,
                      ramp: float = RAMP_TIME) -> np.ndarray:
    """Steering, throttle, pitch and roll of a segment script at times ``t``, blended over ``ramp`` seconds.

    Each segment's values are reached linearly ``ramp`` seconds (or the segment's duration, if shorter) after
    it starts, from the previous segment's values; the first segment starts from its own values.

    Parameters
    ----------
    t : ndarray, shape (N,)
        Times [s] from the start; past the script's end the last segment holds.
    script : sequence of (duration, steering, throttle, pitch_deg, roll_deg), shape (S, 5)
        Durations [s] > 0, steering [-1, 1] (positive left), throttle [0, 1], pitch and roll [deg].
    ramp : float
        [s] blend time at the start of each segment.

    Returns
    -------
    ndarray, shape (N, 4)
        steering [-], throttle [-], pitch [rad], roll [rad].
    """
    seg = np.asarray(script, float)
    if seg.ndim != 2 or seg.shape[1] != 5 or len(seg) == 0 or np.any(seg[:, 0] <= 0):
        raise ValueError(f"script must be rows of (duration > 0, steering, throttle, pitch, roll), got {seg}")
    if not (np.all(np.isfinite(seg)) and math.isfinite(ramp) and ramp >= 0):
        raise ValueError(f"script values must be finite and ramp finite and >= 0 s, got ramp={ramp}")
    starts = np.concatenate([[0.0], np.cumsum(seg[:, 0])[:-1]])
    values = seg[:, 1:].copy()
    values[:, 2:] = np.radians(values[:, 2:])
    knots_t = np.stack([starts, starts + np.minimum(ramp, seg[:, 0])], axis=1).ravel()
    knots_v = np.repeat(np.vstack([values[:1], values]), 2, axis=0)[1:-1]
    return np.stack([np.interp(t, knots_t, knots_v[:, k]) for k in range(4)], axis=1)


@dataclass(frozen=True, eq=False)
class ImuDrive:
    """Truth and raw IMU readings of a simulated drive, one row per IMU sample.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times [s]; the first is ``dt``.
    dt : float
        IMU period [s].
    heading, yaw_rate, speed, roll, pitch : ndarray, shape (N,)
        True values [rad, rad/s, m/s, rad, rad].
    position : ndarray, shape (N, 2)
        East, north [m].
    disturbance : ndarray, shape (N, 3)
        Field of the structures at the IMU [uT], ENU.
    gyro, accel, mag : ndarray, shape (N, 3)
        Raw readings (rad/s, m/s^2, uT).
    gyro_bias : ndarray, shape (N, 3)
        True gyro bias at each sample [rad/s].
    anomalies : tuple of DipoleAnomaly
    calibration : MagCalibration
        Estimated by [ipclab.imu.fit_ellipsoid][] from a tumble before the drive.
    true_calibration : MagCalibration
        The exact inverse of the IMU's distortion.
    """

    t: np.ndarray
    dt: float
    heading: np.ndarray
    yaw_rate: np.ndarray
    speed: np.ndarray
    roll: np.ndarray
    pitch: np.ndarray
    position: np.ndarray
    disturbance: np.ndarray
    gyro: np.ndarray
    accel: np.ndarray
    mag: np.ndarray
    gyro_bias: np.ndarray
    anomalies: tuple[DipoleAnomaly, ...]
    calibration: MagCalibration
    true_calibration: MagCalibration

    def sample(self, k: int) -> ImuSample:
        """The k-th reading as an [ipclab.imu.ImuSample][] (gyro [rad/s], accel [m/s^2], mag [uT])."""
        return ImuSample(float(self.t[k]), self.gyro[k], self.accel[k], self.mag[k])


def simulate_imu_drive(seed: int = 0, duration: float = 300.0, rate: float = 50.0,
                       config: ImuConfig | None = None, script: Script = CAMPUS_DRIVE_SCRIPT,
                       disturbances: Sequence[tuple[float, float]] = CAMPUS_DRIVE_DISTURBANCES,
                       start_heading: float = CAMPUS_DRIVE_START_HEADING) -> ImuDrive:
    """Drive the WHILL ([ipclab.vehicle.step][]) through a segment script and read the IMU along it.

    The terrain only tilts the IMU (the vehicle model is planar). Each disturbance is a
    [ipclab.imu.DipoleAnomaly.steel_structure][] placed ``offset`` metres beside the path where the
    vehicle is at that time, at the IMU's height; the calibration comes from a tumble of
    ``CALIBRATION_READINGS`` random orientations before the drive. Deterministic by ``seed``.

    Parameters
    ----------
    seed : int
    duration : float
        [s] > 0.
    rate : float
        IMU rate [Hz] > 0.
    config : ImuConfig, optional
    script : sequence of (duration, steering, throttle, pitch_deg, roll_deg), shape (S, 5)
        See [scripted_controls][ipclab.heading_drive.scripted_controls].
    disturbances : sequence of (time [s], lateral offset [m]), shape (D, 2)
        Offsets positive to the left of the path; times outside ``(0, duration]`` are skipped.
    start_heading : float
        [rad], counter-clockwise from north.

    Returns
    -------
    ImuDrive
        N = ``round(duration * rate)`` samples.
    """
    if not (math.isfinite(duration) and duration > 0 and math.isfinite(rate) and rate > 0):
        raise ValueError(f"duration and rate must be finite and > 0, got duration={duration}, rate={rate}")
    dt = 1.0 / rate
    n = int(round(duration * rate))
    if n < 1:
        raise ValueError(f"duration * rate must give at least one sample, got {duration} s at {rate} Hz")
    t = dt * np.arange(1, n + 1)
    ctrl = scripted_controls(t - dt, script)  # the command held over each step
    tilt = scripted_controls(t, script)[:, 2:]
    state = VehicleState(heading=start_heading)
    pose = np.empty((n + 1, 4))  # x, y, heading, speed
    pose[0] = state.x, state.y, state.heading, state.v
    for k in range(n):
        state = step(state, ctrl[k, 0], ctrl[k, 1], dt)
        pose[k + 1] = state.x, state.y, state.heading, state.v
    yaw_rate = wrap_angle(np.diff(pose[:, 2])) / dt
    speed_mid = (pose[1:, 3] + pose[:-1, 3]) / 2.0
    accel_fwd = np.diff(pose[:, 3]) / dt
    heading, position = pose[1:, 2], pose[1:, :2]

    anomalies = []
    for time_d, offset in disturbances:
        if 0.0 < time_d <= t[-1]:
            k = int(np.searchsorted(t, time_d))
            h = heading[k]
            where = position[k] + offset * np.array([-math.cos(h), -math.sin(h)])  # left of forward
            anomalies.append(DipoleAnomaly.steel_structure(np.append(where, IMU_HEIGHT)))
    points = np.column_stack([position, np.full(n, IMU_HEIGHT)])
    dist = sum((a.field(points) for a in anomalies), np.zeros((n, 3)))

    imu = Imu9Axis(config, seed)
    rng = np.random.default_rng([seed, 1])
    m = CALIBRATION_READINGS
    tumble = imu.magnetometer(rng.uniform(-np.pi, np.pi, m), *rng.uniform(-1.3, 1.3, (2, m)))
    calibration = fit_ellipsoid(tumble, imu.config.field_nt * 1e-3)
    readings, bias = np.empty((3, n, 3)), np.empty((n, 3))
    for k in range(n):
        s = imu.read(heading[k], yaw_rate[k], dt, roll=tilt[k, 1], pitch=tilt[k, 0],
                     forward_accel=accel_fwd[k], disturbance=dist[k], speed=speed_mid[k])
        readings[:, k] = s.gyro, s.accel, s.mag
        bias[k] = imu.gyro_bias
    return ImuDrive(t, dt, heading, yaw_rate, pose[1:, 3], tilt[:, 1], tilt[:, 0], position, dist, *readings,
                    bias, tuple(anomalies), calibration, imu.true_calibration)


@dataclass(frozen=True, eq=False)
class HeadingDriveResult:
    """Headings of every method along [simulate_imu_drive][ipclab.heading_drive.simulate_imu_drive], one row
    per IMU sample.

    Attributes
    ----------
    t : ndarray, shape (N,)
        [s].
    true, magnetometer, gyro, complementary, ekf : ndarray, shape (N,)
        Headings [rad] counter-clockwise from north.
    ekf_bias, true_bias : ndarray, shape (N,)
        Estimated and true yaw-rate bias [rad/s].
    ekf_roll, ekf_pitch : ndarray, shape (N,)
        Tilt the EKF took from the accelerometer [rad].
    disturbance_error : ndarray, shape (N,)
        How far the structures turn the horizontal field [rad] (the magnetometer's disturbance error).
    update_t, nis, accepted, disturbed : ndarray, shape (M,)
        Time [s], NIS, gate decision and "disturbed" flag of every magnetometer update of the EKF.
    drive : ImuDrive
        The simulated truth and raw readings.
    """

    t: np.ndarray
    true: np.ndarray
    magnetometer: np.ndarray
    gyro: np.ndarray
    complementary: np.ndarray
    ekf: np.ndarray
    ekf_bias: np.ndarray
    true_bias: np.ndarray
    ekf_roll: np.ndarray
    ekf_pitch: np.ndarray
    disturbance_error: np.ndarray
    update_t: np.ndarray
    nis: np.ndarray
    accepted: np.ndarray
    disturbed: np.ndarray
    drive: ImuDrive

    METHODS = ("magnetometer", "gyro", "complementary", "ekf")

    def error(self, method: str) -> np.ndarray:
        """Wrapped heading error ``estimate - true`` [rad] of one method, shape (N,)."""
        if method not in self.METHODS:
            raise ValueError(f"method must be one of {self.METHODS}, got {method!r}")
        return wrap_angle(getattr(self, method) - self.true)

    def rmse(self) -> dict[str, float]:
        """Root-mean-square heading error [deg] of each method over the whole drive."""
        return {m: float(np.degrees(np.sqrt(np.mean(self.error(m) ** 2)))) for m in self.METHODS}

    def nis_fraction_inside(self, low: float = CHI2_1DOF_2_5, high: float = CHI2_1DOF_97_5) -> float:
        """Fraction of magnetometer updates whose NIS lies in [low, high] (the 95 % chi-square interval)."""
        return float(np.mean((self.nis >= low) & (self.nis <= high)))


def simulate_heading_drive(seed: int = 0, duration: float = 300.0, rate: float = 50.0,
                           ekf_config: HeadingEKFConfig | None = None, calibration: str = "estimated",
                           use_speed: bool = True,
                           time_constant: float = COMPLEMENTARY_TIME_CONSTANT) -> HeadingDriveResult:
    """Run magnetometer-only, gyro-only, complementary and EKF heading on a simulated campus drive.

    The drive is [simulate_imu_drive][ipclab.heading_drive.simulate_imu_drive] (the scripted 5-minute WHILL
    drive past two steel structures). Every method starts from nothing but the sensors: the gyro integration
    starts at the first magnetometer heading. The estimators are [ipclab.ekf.magnetometer_heading][],
    [ipclab.ekf.integrate_gyro][], [ipclab.ekf.ComplementaryFilter][] and [ipclab.ekf.HeadingEKF][].

    Parameters
    ----------
    seed : int
        Seeds the IMU's biases and noise.
    duration : float
        [s].
    rate : float
        IMU rate [Hz].
    ekf_config : HeadingEKFConfig, optional
        For example ``HeadingEKFConfig(gate=math.inf)`` to see the filter without gating.
    calibration : {"estimated", "known", "none"}
        Magnetometer calibration used by every method: the ellipsoid fit, the exact one, or raw readings.
    use_speed : bool
        Give the filters the wheel-odometry speed so they can remove the vehicle's acceleration from the tilt.
    time_constant : float
        Complementary filter's tau [s].

    Returns
    -------
    HeadingDriveResult
    """
    drive = simulate_imu_drive(seed, duration, rate)
    if len(drive.t) < 2:
        raise ValueError(f"simulate_heading_drive needs at least 2 IMU samples, got {len(drive.t)} "
                         f"({duration} s at {rate} Hz)")
    options = {"estimated": drive.calibration, "known": drive.true_calibration, "none": MagCalibration()}
    if calibration not in options:
        raise ValueError(f"calibration must be one of {tuple(options)}, got {calibration!r}")
    cal = options[calibration]
    cfg = HeadingEKFConfig() if ekf_config is None else ekf_config
    ekf = HeadingEKF(cfg, cal)
    cf = ComplementaryFilter(time_constant, cal, cfg.mag_period, cfg.declination)
    n = len(drive.t)
    out = np.empty((n, 5))
    for k in range(n):
        sample = drive.sample(k)
        speed = float(drive.speed[k]) if use_speed else None
        heading = ekf.step(sample, drive.dt, speed)
        out[k] = heading, ekf.gyro_bias, cf.step(sample, drive.dt, speed), ekf.roll, ekf.pitch
    mag = magnetometer_heading(drive.accel, drive.mag, cal, cfg.declination)
    gyro = integrate_gyro(drive.gyro[1:], drive.accel[1:], drive.dt, float(mag[0]))
    earth = ImuConfig().earth_field
    dist_err = wrap_angle(np.arctan2(earth[1] + drive.disturbance[:, 1], earth[0] + drive.disturbance[:, 0])
                          - math.atan2(earth[1], earth[0]))
    log = np.array(ekf.nis_log, float).reshape(-1, 3)
    at = np.clip(np.round(log[:, 0] / drive.dt).astype(int) - 1, 0, n - 1)
    return HeadingDriveResult(drive.t, drive.heading, mag, np.concatenate([mag[:1], gyro]), out[:, 2],
                              out[:, 0], out[:, 1], drive.gyro_bias[:, 2], out[:, 3], out[:, 4], dist_err,
                              log[:, 0], log[:, 1],
                              log[:, 2].astype(bool), np.abs(dist_err[at]) > DISTURBED_HEADING_ERROR, drive)
