"""The baselines of the heading EKF: a complementary filter, the magnetometer alone and the gyro alone.

What [ipclab.heading.ekf.HeadingEKF][] (the paper's EKF for the bearing theta_ro of Eq. 12, Section III-A) is
measured against. [ComplementaryFilter][ipclab.heading.complementary.ComplementaryFilter] runs one sample at a
time; [run_complementary][ipclab.heading.complementary.run_complementary] filters a whole recorded sequence
with the same arithmetic (arrays in, headings out, like filterpy's ``batch_filter``);
[magnetometer_heading][ipclab.heading.measurements.magnetometer_heading] and
[integrate_gyro][ipclab.heading.measurements.integrate_gyro] already take arrays.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ipclab.heading.imu import ImuSample, MagCalibration
from ipclab.heading.measurements import (
    CAMPUS_DECLINATION,
    MAG_PERIOD,
    HeadingInputs,
    checked_heading_inputs,
    heading_inputs,
    sample_arrays,
)
from ipclab.route.geodesy import wrap_angle

COMPLEMENTARY_TIME_CONSTANT = 5.0  # [s] the baseline's tau: a 0.1 deg/s gyro bias leaves 0.5 deg of lag


class ComplementaryFilter:
    """The simple baseline: integrate the gyro, pull towards the magnetometer with time constant tau.

    ``psi' = u + wrap(z - psi) / tau`` (u the tilt-corrected yaw rate, z the magnetometer heading),
    discretised with gain ``1 - exp(-T / tau)`` per magnetometer update of period T. No bias estimate, so a
    bias b leaves a steady error ``b tau``, and no gate, so disturbances leak in with the same time constant.

    Parameters
    ----------
    time_constant : float
        tau [s].
    calibration : MagCalibration, optional
    mag_period : float
        [s] time between magnetometer corrections.
    declination : float
        [rad].
    """

    def __init__(self, time_constant: float = COMPLEMENTARY_TIME_CONSTANT,
                 calibration: MagCalibration | None = None, mag_period: float = MAG_PERIOD,
                 declination: float = CAMPUS_DECLINATION) -> None:
        if not (math.isfinite(time_constant) and time_constant > 0):
            raise ValueError(f"time_constant must be finite and > 0 s, got {time_constant}")
        if not (math.isfinite(mag_period) and mag_period > 0):
            raise ValueError(f"mag_period must be finite and > 0 s, got {mag_period}")
        self.time_constant, self.mag_period, self.declination = time_constant, mag_period, declination
        self.calibration = MagCalibration() if calibration is None else calibration
        self.heading = math.nan
        self._since_mag = 0.0
        self._last_speed: float | None = None
        self._gain = 1.0 - math.exp(-mag_period / time_constant)

    def step(self, sample: ImuSample, dt: float, speed: float | None = None) -> float:
        """One IMU sample; returns the heading [rad] in [-pi, pi).

        ``speed`` as in [HeadingEKF.step][ipclab.heading.ekf.HeadingEKF.step].
        """
        gyro, accel, mag = sample_arrays(sample, dt, speed, "ComplementaryFilter")
        inp = checked_heading_inputs(gyro[None], accel[None], mag[None], np.array([dt]),
                              None if speed is None else np.array([speed]),
                              self.calibration, self.declination, self._last_speed)
        self._last_speed = speed
        return self.advance(dt, float(inp.yaw_rate[0]), float(inp.mag_heading[0]))

    def advance(self, dt: float, yaw_rate: float, mag_heading: float) -> float:
        """One sample of precomputed inputs: heading rate u [rad/s], magnetometer heading z [rad]."""
        if math.isnan(self.heading):
            self.heading = mag_heading
            return self.heading
        h = wrap_angle(self.heading + yaw_rate * dt)
        self._since_mag += dt
        if self._since_mag + 1e-9 >= self.mag_period:
            self._since_mag = 0.0
            nu = wrap_angle(mag_heading - h)
            h = wrap_angle(h + self._gain * nu)
        self.heading = h
        return h


def run_complementary(gyro: ArrayLike, accel: ArrayLike, mag: ArrayLike, dt: ArrayLike,
                      speed: ArrayLike | None = None, calibration: MagCalibration | None = None,
                      time_constant: float = COMPLEMENTARY_TIME_CONSTANT, mag_period: float = MAG_PERIOD,
                      declination: float = CAMPUS_DECLINATION,
                      inputs: HeadingInputs | None = None) -> np.ndarray:
    """The complementary filter over a whole recorded IMU sequence.

    The same arithmetic as [ComplementaryFilter.step][ipclab.heading.complementary.ComplementaryFilter.step],
    sample after sample, on inputs computed in one pass by [ipclab.heading.measurements.heading_inputs][].

    Parameters
    ----------
    gyro, accel, mag : ndarray, shape (N, 3)
        Raw body rate [rad/s], specific force [m/s^2], field [uT].
    dt : float or ndarray, shape (N,)
        Time from the previous sample [s], > 0.
    speed : ndarray, shape (N,), optional
        Forward speed [m/s] (removes the vehicle's acceleration from the tilt).
    calibration : MagCalibration, optional
    time_constant, mag_period : float
        tau and T [s].
    declination : float
        [rad].
    inputs : HeadingInputs, optional
        Already computed inputs of these arrays (then the arrays are not read again).

    Returns
    -------
    ndarray, shape (N,)
        Heading after each sample [rad] in [-pi, pi).
    """
    if inputs is None:
        if mag is None:
            raise ValueError("run_complementary needs a magnetometer (mag of shape (N, 3)), got None")
        inputs = heading_inputs(gyro, accel, mag, dt, speed, calibration, declination)
    cf = ComplementaryFilter(time_constant, calibration, mag_period, declination)
    u, z, d = inputs.yaw_rate.tolist(), inputs.mag_heading.tolist(), inputs.dt.tolist()
    return np.array([cf.advance(d[k], u[k], z[k]) for k in range(len(d))])
