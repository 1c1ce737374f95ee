"""The standstill after power-on: the IMU's bias and noise, measured before the vehicle moves.

A vehicle that stands still reads, on every axis, its gyroscope's bias plus white noise, the accelerometer's
gravity plus white noise, and the magnetometer's (constant) field plus white noise. The sample mean of a
still stretch is then the gyro bias and the tilt, and the sample standard deviation ``s`` of ``N`` readings
taken ``dt`` apart is the white noise: a density ``N_d = s sqrt(dt)`` (one-sided, as in
[ipclab.heading.imu.ImuConfig][]), known to a relative ``1 / sqrt(2 (N - 1))`` (the chi distribution).
This is the "zero-velocity" calibration every strapdown system does at alignment (Titterton & Weston,
*Strapdown Inertial Navigation Technology*, 2nd ed., Sec. 10.2: coarse alignment while stationary).

[measure_standstill][ipclab.heading.standstill.measure_standstill] finds the still stretch at the start of a
recording with a moving-variance style test (Skog et al., "Zero-velocity detection: an algorithm
evaluation", IEEE Trans. Biomed. Eng. 57(11), 2010: a sample belongs to the standstill while its gyro and
accelerometer stay within a few noise widths of the stretch's mean), drops the last second (the first, slow
part of the motion is already in it), and measures. The noise widths of the test come from the datasheet
([ipclab.heading.datasheet][]) with room for a part several times noisier than its datasheet. The adaptive
filter ([ipclab.heading.adaptive][]) takes its noise figures, its gyro bias and its initial tilt from here,
and the field's norm and dip as the reference of its disturbance detector ([ipclab.heading.disturbance][]).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ipclab.heading.datasheet import BMX160, ImuDatasheet
from ipclab.heading.imu import MagCalibration
from ipclab.heading.measurements import check_imu_arrays, tilt_from_accel

STANDSTILL_SIGMAS = 6.0  # a still sample stays within this many noise widths of the stretch's mean
NOISE_TOLERANCE = 4.0  # [-] the part may be this many times noisier than its datasheet and count as still
STANDSTILL_TRIM = 1.0  # [s] dropped at the end: the test sees the motion only once it is a few widths large
MIN_STANDSTILL = 1.0  # [s] shorter still stretches (after the trim) are not used: 50 samples give +-10 %


@dataclass(frozen=True, eq=False)
class Standstill:
    """What the still stretch at the start of a recording measured.

    Attributes
    ----------
    samples : int
        N, readings used (after the trim).
    duration : float
        [s] they span.
    gyro_bias : ndarray, shape (3,)
        [rad/s] mean body rate (FLU).
    gyro_noise_density : float
        [rad/s/sqrt(Hz)] ``s sqrt(dt)``, averaged over the three axes.
    accel_mean : ndarray, shape (3,)
        [m/s^2] mean specific force (gravity and the accelerometer's bias).
    accel_noise_density : float
        [m/s^2/sqrt(Hz)].
    mag_noise_std : float
        [uT] per-axis standard deviation of the calibrated magnetometer, averaged over the axes; NaN
        without a magnetometer.
    field_norm : float
        [uT] length of the mean calibrated field; NaN without a magnetometer.
    field_dip : float
        [rad] its dip below the horizontal (the inclination the sensor sees); NaN without a magnetometer.
    roll, pitch : float
        [rad] tilt of the mean specific force ([ipclab.heading.measurements.tilt_from_accel][]).
    """

    samples: int
    duration: float
    gyro_bias: np.ndarray
    gyro_noise_density: float
    accel_mean: np.ndarray
    accel_noise_density: float
    mag_noise_std: float
    field_norm: float
    field_dip: float
    roll: float
    pitch: float


def field_norm_and_dip(mag: ArrayLike, roll: ArrayLike, pitch: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Length and dip angle of calibrated body-frame fields, levelled with roll and pitch.

    The levelled field ``m_l = Ry(theta) Rx(phi) m`` has the horizontal part ``h = |(m_l,x, m_l,y)|`` and the
    up component ``m_l,z``; the dip (inclination) is ``atan2(-m_l,z, h)``, positive when the field points
    down (48.74 deg at the campus, [ipclab.heading.field][]).

    Parameters
    ----------
    mag : ndarray, shape (..., 3)
        Calibrated field [uT], FLU body frame.
    roll, pitch : float or ndarray, shape (...)
        [rad].

    Returns
    -------
    norm, dip : ndarray, shape (...)
        [uT], [rad].
    """
    m = np.asarray(mag, float)
    if m.ndim == 0 or m.shape[-1] != 3:
        raise ValueError(f"field_norm_and_dip: mag must have shape (..., 3), got {m.shape}")
    sr, cr, sp, cp = np.sin(roll), np.cos(roll), np.sin(pitch), np.cos(pitch)
    y_r = m[..., 1] * cr - m[..., 2] * sr
    z_r = m[..., 1] * sr + m[..., 2] * cr
    x_l = m[..., 0] * cp + z_r * sp
    z_l = -m[..., 0] * sp + z_r * cp
    return np.linalg.norm(m, axis=-1), np.arctan2(-z_l, np.hypot(x_l, y_r))


def standstill_length(gyro: np.ndarray, accel: np.ndarray, dt: float,
                      datasheet: ImuDatasheet = BMX160) -> int:
    """Number of samples from the start during which the IMU stands still (before the trim).

    Sample k belongs to the standstill while, on every axis, ``|x_k - mean(x_0..x_{k-1})|`` stays below
    ``STANDSTILL_SIGMAS * NOISE_TOLERANCE`` noise widths of the datasheet (``N_d / sqrt(dt)`` a sample), for
    the gyro and the accelerometer; the first sample always does.

    Parameters
    ----------
    gyro, accel : ndarray, shape (N, 3)
        [rad/s], [m/s^2].
    dt : float
        [s] sample period.
    datasheet : ImuDatasheet

    Returns
    -------
    int
        In ``[1, N]``.
    """
    n = len(gyro)
    limit = STANDSTILL_SIGMAS * NOISE_TOLERANCE / math.sqrt(dt)
    out = n
    for x, density in ((gyro, datasheet.gyro_noise_density), (accel, datasheet.accel_noise_density)):
        mean_before = np.cumsum(x, axis=0)[:-1] / np.arange(1, n)[:, None]
        moved = np.any(np.abs(x[1:] - mean_before) > limit * density, axis=1)
        if moved.any():
            out = min(out, int(np.argmax(moved)) + 1)
    return out


def measure_standstill(gyro: ArrayLike, accel: ArrayLike, mag: ArrayLike | None, dt: ArrayLike,
                       calibration: MagCalibration | None = None,
                       datasheet: ImuDatasheet = BMX160) -> Standstill | None:
    """Find the standstill at the start of a recording and measure the IMU's bias and noise on it.

    Parameters
    ----------
    gyro, accel : array_like, shape (N, 3)
        Raw body rate [rad/s] and specific force [m/s^2].
    mag : array_like, shape (N, 3), or None
        Raw field [uT].
    dt : float or array_like, shape (N,)
        [s]; the median is taken as the period.
    calibration : MagCalibration, optional
        Applied to the magnetometer before its noise, norm and dip are measured.
    datasheet : ImuDatasheet
        Noise widths of the stillness test ([standstill_length][ipclab.heading.standstill.standstill_length]).

    Returns
    -------
    Standstill or None
        None when the recording does not start with at least ``MIN_STANDSTILL`` seconds still (after
        dropping the last ``STANDSTILL_TRIM`` seconds).
    """
    g, a, m, d, _ = check_imu_arrays(gyro, accel, mag, dt, who="measure_standstill")
    period = float(np.median(d))
    still = standstill_length(g, a, period, datasheet) - int(round(STANDSTILL_TRIM / period))
    if still * period < MIN_STANDSTILL - 1e-9:
        return None
    root = math.sqrt(period)
    gs, as_ = g[:still], a[:still]
    accel_mean = as_.mean(axis=0)
    roll, pitch = (float(v) for v in tilt_from_accel(accel_mean))
    mag_std = norm = dip = math.nan
    if m is not None:
        cal = MagCalibration() if calibration is None else calibration
        ms = cal.apply(m[:still])
        mag_std = float(ms.std(axis=0, ddof=1).mean())
        n_, d_ = field_norm_and_dip(ms.mean(axis=0), roll, pitch)
        norm, dip = float(n_), float(d_)
    gyro_density = float(gs.std(axis=0, ddof=1).mean() * root)
    accel_density = float(as_.std(axis=0, ddof=1).mean() * root)
    return Standstill(still, still * period, gs.mean(axis=0), gyro_density, accel_mean, accel_density,
                      mag_std, norm, dip, roll, pitch)
