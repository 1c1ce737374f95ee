"""The heading EKF on a whole recorded drive: arrays in; heading, covariance and NIS out.

filterpy's ``batch_filter`` runs a filter over a sequence of measurements and returns every state and
covariance; [run_heading_ekf][ipclab.heading.batch.run_heading_ekf] does the same for
[ipclab.heading.ekf.HeadingEKF][] (the bearing theta_ro of Eq. 12, paper Section III-A) on a recorded IMU
sequence, with GNSS fixes if there are any. The inputs of every sample are computed in one vectorised pass
([ipclab.heading.measurements.heading_inputs][]); the recursion then calls the filter's own
[advance][ipclab.heading.ekf.HeadingEKF.advance], [mag_update][ipclab.heading.ekf.HeadingEKF.mag_update] and
[course_update][ipclab.heading.ekf.HeadingEKF.course_update], so stepping a
[HeadingEKF][ipclab.heading.ekf.HeadingEKF] sample by sample gives the same headings.
[ipclab.heading.evaluation.evaluate_heading][] filters its simulated drives with this function; the
complementary baseline's counterpart is [ipclab.heading.complementary.run_complementary][].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ipclab.heading.course import CourseConfig, GnssFixes, chord_offset, course_measurements
from ipclab.heading.ekf import HeadingEKF, HeadingEKFConfig
from ipclab.heading.imu import MagCalibration
from ipclab.heading.measurements import CHI2_1DOF_2_5, CHI2_1DOF_97_5, HeadingInputs, heading_inputs


@dataclass(frozen=True, eq=False)
class HeadingTrack:
    """Everything [run_heading_ekf][ipclab.heading.batch.run_heading_ekf] estimated, one row per sample.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times [s].
    x : ndarray, shape (N, n)
        State after each sample, entries named by ``state_names``.
    P : ndarray, shape (N, n, n)
        Its covariance.
    state_names : tuple of str
        ``("heading", "gyro_bias", *residual)`` ([ipclab.heading.residual][]).
    roll, pitch : ndarray, shape (N,)
        Tilt the filter took from the accelerometer [rad].
    mag_t, mag_nis, mag_accepted : ndarray, shape (M,)
        Time [s], NIS and gate decision of every magnetometer update.
    course_t, course, course_nis, course_accepted : ndarray, shape (C,)
        Time [s], measured course [rad], NIS and gate decision of every GNSS course update (NaN NIS for
        the one that started a filter without magnetometer).
    config : HeadingEKFConfig
    """

    t: np.ndarray
    x: np.ndarray
    P: np.ndarray
    state_names: tuple[str, ...]
    roll: np.ndarray
    pitch: np.ndarray
    mag_t: np.ndarray
    mag_nis: np.ndarray
    mag_accepted: np.ndarray
    course_t: np.ndarray
    course: np.ndarray
    course_nis: np.ndarray
    course_accepted: np.ndarray
    config: HeadingEKFConfig

    @property
    def heading(self) -> np.ndarray:
        """Heading [rad], counter-clockwise from north, shape (N,)."""
        return self.x[:, 0]

    @property
    def heading_std(self) -> np.ndarray:
        """Standard deviation of the heading the filter claims [rad], shape (N,)."""
        return np.sqrt(self.P[:, 0, 0])

    @property
    def gyro_bias(self) -> np.ndarray:
        """Gyro yaw-rate bias [rad/s], shape (N,)."""
        return self.x[:, 1]

    @property
    def residual(self) -> np.ndarray:
        """Magnetometer residual coefficients [rad], shape (N, R) (R = 0 when none is learned)."""
        return self.x[:, 2:]

    def nis_fraction_inside(self, low: float = CHI2_1DOF_2_5, high: float = CHI2_1DOF_97_5) -> float:
        """Fraction of magnetometer updates whose NIS lies in [low, high] (the 95 % chi-square interval)."""
        return float(np.mean((self.mag_nis >= low) & (self.mag_nis <= high)))


def run_heading_ekf(gyro: ArrayLike, accel: ArrayLike, mag: ArrayLike | None, dt: ArrayLike,
                    speed: ArrayLike | None = None, gnss: GnssFixes | None = None,
                    config: HeadingEKFConfig | None = None, calibration: MagCalibration | None = None,
                    initial_heading: float | None = None, course_config: CourseConfig | None = None,
                    t0: float = 0.0, inputs: HeadingInputs | None = None) -> HeadingTrack:
    """Filter a recorded IMU sequence (and GNSS fixes) with [HeadingEKF][ipclab.heading.ekf.HeadingEKF].

    Parameters
    ----------
    gyro, accel : ndarray, shape (N, 3)
        Raw body rate [rad/s] and specific force [m/s^2], FLU body frame ([ipclab.heading.imu][]).
    mag : ndarray, shape (N, 3), or None
        Raw field [uT]; None for gyro (and GNSS) only, which then needs ``gnss`` or ``initial_heading``.
    dt : float or ndarray, shape (N,)
        Time from the previous sample to each sample [s], > 0 (``1 / rate`` for a steady rate).
    speed : ndarray, shape (N,), optional
        Forward speed from wheel odometry [m/s]: removes the vehicle's acceleration from the tilt and
        weighs the samples along a GNSS chord.
    gnss : GnssFixes, optional
        Fixes on the IMU's clock; their course over ground ([ipclab.heading.course][]) is a second
        measurement, applied at the first sample at or after each chord's end.
    config : HeadingEKFConfig, optional
    calibration : MagCalibration, optional
    initial_heading : float, optional
        [rad], as in [HeadingEKF][ipclab.heading.ekf.HeadingEKF].
    course_config : CourseConfig, optional
        How fixes become course measurements.
    t0 : float
        Time before the first sample [s]: sample k is at ``t0 + dt_0 + ... + dt_k``.
    inputs : HeadingInputs, optional
        Already computed inputs of these arrays (same calibration and declination); skips the pass.

    Returns
    -------
    HeadingTrack
    """
    cfg = HeadingEKFConfig() if config is None else config
    if inputs is None:
        inputs = heading_inputs(gyro, accel, mag, dt, speed, calibration, cfg.declination)
    if mag is None and gnss is None and initial_heading is None:
        raise ValueError("run_heading_ekf without a magnetometer needs GNSS fixes or an initial heading")
    n = len(inputs)
    d = inputs.dt
    t = t0 + np.cumsum(d)
    schedule = _course_schedule(inputs, t, gnss, course_config) if gnss is not None else {}
    ekf = HeadingEKF(cfg, calibration, initial_heading)
    xs, ps = np.empty((n, len(cfg.state_names))), np.empty((n, len(cfg.state_names), len(cfg.state_names)))
    course_log = []
    u, r, p, z, hz = (a.tolist() for a in (inputs.yaw_rate, inputs.roll, inputs.pitch, inputs.mag_heading,
                                            inputs.mag_horizontal))
    dl, tl = d.tolist(), t.tolist()
    flagged = [False] * n if inputs.disturbed is None else np.asarray(inputs.disturbed, bool).tolist()
    for k in range(n):
        ekf.advance(dl[k], u[k], r[k], p[k], z[k], hz[k], tl[k], flagged[k])
        for course, variance, turn, elapsed, weight in schedule.get(k, ()):
            phi, dphi = chord_offset(turn, elapsed, weight, float(ekf.x[1]))
            ekf.course_update(course, variance, phi, dphi, tl[k])
            course_log.append(course)
        xs[k] = ekf.x
        ps[k] = ekf.P
    mlog = np.array(ekf.nis_log, float).reshape(-1, 3)
    clog = np.array(ekf.course_log, float).reshape(-1, 3)
    return HeadingTrack(t, xs, ps, cfg.state_names, inputs.roll, inputs.pitch, mlog[:, 0], mlog[:, 1],
                        mlog[:, 2].astype(bool), clog[:, 0], np.array(course_log, float), clog[:, 1],
                        clog[:, 2].astype(bool), cfg)


def _course_schedule(inputs: HeadingInputs, t: np.ndarray, gnss: GnssFixes,
                     course_config: CourseConfig | None) -> dict[int, list]:
    """Course measurements by the sample they are applied at, with the gyro turn along each chord."""
    cc = CourseConfig() if course_config is None else course_config
    cm = course_measurements(gnss, cc)
    d = inputs.dt
    turn_sum = np.cumsum(inputs.yaw_rate * d)
    mid_sum, t_mid = turn_sum - inputs.yaw_rate * d / 2.0, t - d / 2.0
    weight = d if inputs.speed is None else np.abs(inputs.speed) * d
    now = np.searchsorted(t, cm.t_end - 1e-9, side="left")
    first = np.searchsorted(t, cm.t_start + 1e-9, side="left")
    schedule: dict[int, list] = {}
    for c in range(len(cm)):
        k, f = int(now[c]), int(first[c])
        if k >= len(t) or f > k:
            continue
        if inputs.speed is not None and inputs.speed[f:k + 1].min() < cc.min_speed:
            continue  # the wheels say the vehicle stood still for part of the chord
        entry = (float(cm.course[c]), float(cm.variance[c]), turn_sum[k] - mid_sum[f:k + 1],
                 t[k] - t_mid[f:k + 1], weight[f:k + 1])
        schedule.setdefault(k, []).append(entry)
    return schedule
