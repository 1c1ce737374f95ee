"""Every heading method on a simulated campus drive: the EKF's RMSE, its gate and its NIS consistency.

The paper (Section III-A, after Eq. 12) takes the bearing theta_ro of Eq. 12 from an EKF on a 9-axis IMU.
This module judges that filter on the drives of [ipclab.heading.trace][] (the WHILL of
[ipclab.control.vehicle][] along a scripted 5-minute route past steel structures, the simulated HWT905 of
[ipclab.heading.imu][] read at 50 Hz): [evaluate_filters][ipclab.heading.evaluation.evaluate_filters] runs the
four heading methods (magnetometer only, gyro only, complementary, EKF) on one drive's recorded readings with
the batch functions a user would run on a real recording ([ipclab.heading.batch.run_heading_ekf][],
[ipclab.heading.complementary.run_complementary][]), and
[evaluate_heading][ipclab.heading.evaluation.evaluate_heading] simulates the drive first. Notebook 03
and the tests use them for the EKF's RMSE, its gate and its NIS consistency, in the matched and the
mis-specified world.

The simulated trace itself ([ipclab.heading.trace.simulate_imu_trace][], ``ImuTrace``, the script and the
worlds) lives in [ipclab.heading.trace][]. Frames as in [ipclab.heading.imu][]: world ENU, heading
counter-clockwise from north.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ipclab.heading.batch import HeadingTrack, run_heading_ekf
from ipclab.heading.complementary import COMPLEMENTARY_TIME_CONSTANT, run_complementary
from ipclab.heading.course import CourseConfig
from ipclab.heading.ekf import HeadingEKFConfig
from ipclab.heading.imu import MagCalibration
from ipclab.heading.measurements import (
    CHI2_1DOF_2_5,
    CHI2_1DOF_97_5,
    heading_inputs,
    integrate_gyro,
    magnetometer_heading,
)
from ipclab.heading.trace import (
    HeadingWorld,
    ImuTrace,
    simulate_imu_trace,
)
from ipclab.route.geodesy import wrap_angle

DISTURBED_HEADING_ERROR = math.radians(3.0)  # [rad] an update counts as disturbed when the structures bend
#                                              the field's horizontal direction by more than this


@dataclass(frozen=True, eq=False)
class HeadingEvaluation:
    """Headings of every method along one simulated drive, one row per IMU sample.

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
    drive : ImuTrace
        The simulated truth and raw readings.
    track : HeadingTrack
        The EKF's full output: state, covariance, residual, GNSS-course updates.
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
    drive: ImuTrace
    track: HeadingTrack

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


def evaluate_filters(drive: ImuTrace, ekf_config: HeadingEKFConfig | None = None,
                     calibration: str = "estimated", use_speed: bool = True, gnss: bool = False,
                 time_constant: float = COMPLEMENTARY_TIME_CONSTANT,
                 course_config: CourseConfig | None = None) -> HeadingEvaluation:
    """Run magnetometer-only, gyro-only, complementary and EKF heading on one simulated drive's readings.

    Every method starts from nothing but the sensors: the gyro integration starts at the first magnetometer
    heading. The estimators are [ipclab.heading.measurements.magnetometer_heading][],
    [ipclab.heading.measurements.integrate_gyro][], [ipclab.heading.complementary.run_complementary][] and
    [ipclab.heading.batch.run_heading_ekf][], all on the recorded arrays.

    Parameters
    ----------
    drive : ImuTrace
        From [ipclab.heading.trace.simulate_imu_trace][].
    ekf_config : HeadingEKFConfig, optional
        For example ``HeadingEKFConfig(gate=math.inf)`` to see the filter without gating, or
        ``HeadingEKFConfig(residual_harmonics=2)`` to learn the magnetometer residual.
    calibration : {"estimated", "known", "none"}
        Magnetometer calibration used by every method: the ellipsoid fit, the exact one, or raw readings.
    use_speed : bool
        Give the filters the wheel-odometry speed so they can remove the vehicle's acceleration from the tilt.
    gnss : bool
        Fuse the drive's GNSS course over ground in the EKF ([ipclab.heading.course][]).
    time_constant : float
        Complementary filter's tau [s].
    course_config : CourseConfig, optional
        How the fixes become course measurements.

    Returns
    -------
    HeadingEvaluation
    """
    n = len(drive.t)
    if n < 2:
        raise ValueError(f"a heading drive needs at least 2 IMU samples, got {n}")
    options = {"estimated": drive.calibration, "known": drive.true_calibration, "none": MagCalibration()}
    if calibration not in options:
        raise ValueError(f"calibration must be one of {tuple(options)}, got {calibration!r}")
    if gnss and drive.gnss is None:
        raise ValueError("gnss=True needs a drive with GNSS fixes (its world's gnss_mode is None)")
    cal = options[calibration]
    cfg = HeadingEKFConfig() if ekf_config is None else ekf_config
    speed = drive.speed if use_speed else None
    inputs = heading_inputs(drive.gyro, drive.accel, drive.mag, drive.dt, speed, cal, cfg.declination)
    track = run_heading_ekf(drive.gyro, drive.accel, drive.mag, drive.dt, speed, drive.gnss if gnss else None,
                            cfg, cal, course_config=course_config, inputs=inputs)
    complementary = run_complementary(drive.gyro, drive.accel, drive.mag, drive.dt, speed, cal, time_constant,
                                      cfg.mag_period, cfg.declination, inputs=inputs)
    mag = magnetometer_heading(drive.accel, drive.mag, cal, cfg.declination)
    gyro = integrate_gyro(drive.gyro[1:], drive.accel[1:], drive.dt, float(mag[0]))
    earth = drive.imu_config.earth_field
    dist_err = wrap_angle(np.arctan2(earth[1] + drive.disturbance[:, 1], earth[0] + drive.disturbance[:, 0])
                          - math.atan2(earth[1], earth[0]))
    at = np.clip(np.round(track.mag_t / drive.dt).astype(int) - 1, 0, n - 1)
    return HeadingEvaluation(drive.t, drive.heading, mag, np.concatenate([mag[:1], gyro]), complementary,
                              track.heading, track.gyro_bias, drive.gyro_bias[:, 2], track.roll, track.pitch,
                              dist_err, track.mag_t, track.mag_nis, track.mag_accepted,
                              np.abs(dist_err[at]) > DISTURBED_HEADING_ERROR, drive, track)


def evaluate_heading(seed: int = 0, duration: float = 300.0, rate: float = 50.0,
                           ekf_config: HeadingEKFConfig | None = None, calibration: str = "estimated",
                           use_speed: bool = True, time_constant: float = COMPLEMENTARY_TIME_CONSTANT,
                           world: HeadingWorld | None = None, gnss: bool = False,
                           course_config: CourseConfig | None = None) -> HeadingEvaluation:
    """Simulate a campus drive ([ipclab.heading.trace.simulate_imu_trace][]) and run every heading method on
    it.

    Parameters
    ----------
    seed : int
        Seeds the IMU's biases and noise (and the GNSS errors).
    duration : float
        [s].
    rate : float
        IMU rate [Hz].
    ekf_config, calibration, use_speed, gnss, time_constant, course_config
        As in [evaluate_filters][ipclab.heading.evaluation.evaluate_filters].
    world : HeadingWorld, optional
        ``MATCHED_WORLD`` (default) or ``MISSPECIFIED_WORLD`` of [ipclab.heading.trace][], or your own.

    Returns
    -------
    HeadingEvaluation
    """
    drive = simulate_imu_trace(seed, duration, rate, world=world)
    if len(drive.t) < 2:
        raise ValueError(f"evaluate_heading needs at least 2 IMU samples, got {len(drive.t)} "
                         f"({duration} s at {rate} Hz)")
    return evaluate_filters(drive, ekf_config, calibration, use_speed, gnss, time_constant, course_config)
