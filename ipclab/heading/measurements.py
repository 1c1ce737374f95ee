"""Heading maths shared by every heading estimator: tilt, tilt-compensated magnetometer heading, gyro rate.

The pure functions behind the bearing theta_ro of Eq. 12 (paper Section III-A, after Eq. 12): roll and pitch
from the accelerometer, the heading from a calibrated magnetometer levelled with them, and the rate of the
heading from the gyroscope. [heading_inputs][ipclab.heading.measurements.heading_inputs] turns a whole
recorded IMU sequence into what the filters of [ipclab.heading.ekf][] and [ipclab.heading.complementary][]
consume, in one vectorised pass, so a drive of any length costs a few numpy calls before the filter's own
recursion.

Frames as in [ipclab.heading.imu][] ([Conventions: frames][conventions-frames]): body FLU, world ENU, heading
counter-clockwise from north.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ipclab.heading.field import CAMPUS_DECLINATION_DEG, as_vectors
from ipclab.heading.imu import ImuSample, MagCalibration
from ipclab.route.geodesy import wrap_angle

# Quantiles of the chi-square distribution with 1 degree of freedom (any statistics table; scipy.stats.chi2).
CHI2_1DOF_2_5 = 0.000982  # 2.5 % quantile: lower end of the two-sided 95 % NIS interval
CHI2_1DOF_97_5 = 5.024  # 97.5 % quantile: upper end of the two-sided 95 % NIS interval
CHI2_1DOF_99 = 6.635  # 99 % quantile: default gate, a valid measurement is rejected 1 % of the time
CAMPUS_DECLINATION = math.radians(CAMPUS_DECLINATION_DEG)  # [rad] positive east
MAG_PERIOD = 0.1  # [s] 10 Hz magnetometer updates: 1/5 of the samples at 50 Hz, 1/2 at the simulator's 20 Hz


def tilt_from_accel(accel: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Roll and pitch from the specific force, assuming it is gravity only.

    Level and still, the FLU accelerometer reads
    ``g [-sin(theta), sin(phi) cos(theta), cos(phi) cos(theta)]``, so ``phi = atan2(f_y, f_z)`` and
    ``theta = atan2(-f_x, sqrt(f_y^2 + f_z^2))``.

    Parameters
    ----------
    accel : ndarray, shape (..., 3)
        Specific force [m/s^2], body frame.

    Returns
    -------
    roll, pitch : ndarray, shape (...)
        [rad], Z-Y-X Euler as in [ipclab.heading.imu][].
    """
    return _tilt(as_vectors(accel, "accel"))


def _tilt(f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return np.arctan2(f[..., 1], f[..., 2]), np.arctan2(-f[..., 0], np.hypot(f[..., 1], f[..., 2]))


def tilt_compensated_heading(mag: ArrayLike, roll: ArrayLike, pitch: ArrayLike,
                             declination: float = CAMPUS_DECLINATION) -> np.ndarray:
    """Heading (true north, counter-clockwise) from a calibrated magnetometer reading and the tilt.

    The reading is levelled, ``m_l = Ry(theta) Rx(phi) m``, so ``m_l`` is the field in a frame with x forward
    and y left in the horizontal plane. Magnetic north then lies at ``atan2(m_l,y, m_l,x)`` to the left of
    forward, so the magnetic heading is ``-atan2(m_l,y, m_l,x)`` and the true heading subtracts the
    declination D (positive east): ``psi = -atan2(m_l,y, m_l,x) - D``.

    Parameters
    ----------
    mag : ndarray, shape (..., 3)
        Calibrated field [uT], body frame.
    roll, pitch : float or ndarray, shape (...)
        [rad].
    declination : float
        [rad], positive east of true north.

    Returns
    -------
    ndarray, shape (...)
        Heading [rad] in [-pi, pi).
    """
    return _mag_heading(as_vectors(mag, "mag"), roll, pitch, declination)


def _level(m: np.ndarray, roll, pitch) -> tuple[np.ndarray, np.ndarray]:
    """Horizontal (forward, left) components of body-frame vectors levelled with roll and pitch."""
    sr, cr, sp, cp = np.sin(roll), np.cos(roll), np.sin(pitch), np.cos(pitch)
    return m[..., 0] * cp + (m[..., 1] * sr + m[..., 2] * cr) * sp, m[..., 1] * cr - m[..., 2] * sr


def _mag_heading(m: np.ndarray, roll, pitch, declination: float) -> np.ndarray:
    mx, my = _level(m, roll, pitch)
    return wrap_angle(np.asarray(-np.arctan2(my, mx) - declination, float))


def heading_rate_from_gyro(gyro: ArrayLike, roll: ArrayLike, pitch: ArrayLike) -> np.ndarray:
    """Rate of the heading from body rates: ``psi' = (w_y sin(phi) + w_z cos(phi)) / cos(theta)``.

    The Z-Y-X Euler kinematics; on a level vehicle this is just the z rate.

    Parameters
    ----------
    gyro : ndarray, shape (..., 3)
        Body angular rate [rad/s].
    roll, pitch : float or ndarray, shape (...)
        [rad]; ``|pitch| < 90 deg``.

    Returns
    -------
    ndarray, shape (...)
        [rad/s].
    """
    return _yaw_rate(as_vectors(gyro, "gyro"), roll, pitch)


def _yaw_rate(w: np.ndarray, roll, pitch) -> np.ndarray:
    return (w[..., 1] * np.sin(roll) + w[..., 2] * np.cos(roll)) / np.cos(pitch)


def magnetometer_heading(accel: ArrayLike, mag: ArrayLike, calibration: MagCalibration | None = None,
                         declination: float = CAMPUS_DECLINATION) -> np.ndarray:
    """Magnetometer-only heading: calibrate, take the tilt from the accelerometer, compensate.

    Parameters
    ----------
    accel, mag : ndarray, shape (N, 3)
        Raw specific force [m/s^2] and raw field [uT].
    calibration : MagCalibration, optional
        Hard/soft-iron correction; none = use raw readings.
    declination : float
        [rad].

    Returns
    -------
    ndarray, shape (N,)
        Heading [rad].
    """
    m = as_vectors(mag, "mag") if calibration is None else calibration.apply(mag)
    roll, pitch = tilt_from_accel(accel)
    return tilt_compensated_heading(m, roll, pitch, declination)


def integrate_gyro(gyro: ArrayLike, accel: ArrayLike, dt: ArrayLike, initial_heading: float) -> np.ndarray:
    """Gyro-only heading: integrate the tilt-corrected yaw rate from a start heading (no bias correction).

    Parameters
    ----------
    gyro, accel : ndarray, shape (N, 3)
        Body rate [rad/s] and specific force [m/s^2] (for the tilt).
    dt : float or ndarray, shape (N,)
        Time from the previous sample to each sample [s].
    initial_heading : float
        Heading before the first sample [rad].

    Returns
    -------
    ndarray, shape (N,)
        Heading after each sample [rad] in [-pi, pi).
    """
    roll, pitch = tilt_from_accel(accel)
    rate = heading_rate_from_gyro(gyro, roll, pitch)
    if rate.ndim != 1:
        raise ValueError(f"gyro must have shape (N, 3), got {np.shape(gyro)}")
    return wrap_angle(initial_heading + np.cumsum(rate * np.broadcast_to(np.asarray(dt, float), rate.shape)))


def heading_to_wit_rpy(roll: ArrayLike, pitch: ArrayLike, heading: ArrayLike) -> np.ndarray:
    """Roll, pitch and heading [rad] as the dataset's ``wit_EKF_rpy`` [deg] (see [ipclab.dataset.layout][]).

    Roll and pitch keep the convention of [ipclab.heading.imu][] (right-handed about the FLU body axes).

    ``yaw_deg = degrees(heading)`` wrapped to [-180, 180): counter-clockwise from north, theta_ro of Eq. 12.

    Parameters
    ----------
    roll, pitch, heading : float or ndarray, broadcastable to shape (...)
        [rad]; heading counter-clockwise from north.

    Returns
    -------
    ndarray, shape (..., 3)
        ``[roll_deg, pitch_deg, yaw_deg]``.
    """
    r, p, h = np.broadcast_arrays(*(np.asarray(v, float) for v in (roll, pitch, heading)))
    if not (np.all(np.isfinite(r)) and np.all(np.isfinite(p)) and np.all(np.isfinite(h))):
        raise ValueError("heading_to_wit_rpy: roll, pitch and heading must be finite")
    return np.degrees(np.stack([r, p, wrap_angle(h)], axis=-1))


@dataclass(frozen=True, eq=False)
class HeadingInputs:
    """What a heading filter needs from each IMU sample, one row per sample.

    Attributes
    ----------
    dt : ndarray, shape (N,)
        Time from the previous sample [s].
    roll, pitch : ndarray, shape (N,)
        Tilt from the accelerometer, the vehicle's own acceleration removed when the speed is known [rad].
    yaw_rate : ndarray, shape (N,)
        Tilt-corrected heading rate u of the gyroscope [rad/s] (bias not removed).
    mag_heading : ndarray, shape (N,)
        Tilt-compensated heading of the calibrated magnetometer, true north [rad]; NaN without a magnetometer.
    mag_horizontal : ndarray, shape (N,)
        Length of the levelled horizontal field [uT]; NaN without a magnetometer.
    speed : ndarray or None, shape (N,)
        Forward speed [m/s], if known.
    disturbed : ndarray of bool or None, shape (N,)
        Magnetometer readings a disturbance detector flagged ([ipclab.heading.disturbance][]); the EKF
        rejects them before its gate sees them. None: no detector.
    """

    dt: np.ndarray
    roll: np.ndarray
    pitch: np.ndarray
    yaw_rate: np.ndarray
    mag_heading: np.ndarray
    mag_horizontal: np.ndarray
    speed: np.ndarray | None
    disturbed: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.dt)


def check_imu_arrays(gyro: ArrayLike, accel: ArrayLike, mag: ArrayLike | None, dt: ArrayLike,
                     speed: ArrayLike | None = None, who: str = "heading filter"):
    """Validate a recorded IMU sequence; return float arrays ``gyro, accel, mag, dt, speed``.

    Raises ``ValueError`` naming what was expected and what came: shapes ``(N, 3)`` of one length N >= 1,
    finite values (the first NaN or inf is located), ``dt`` finite and > 0 (a zero sample rate gives an
    infinite period), ``speed`` of shape ``(N,)``.

    Parameters
    ----------
    gyro, accel : array_like, shape (N, 3)
        [rad/s], [m/s^2].
    mag : array_like, shape (N, 3), or None
        [uT].
    dt : float or array_like, shape (N,)
        [s].
    speed : array_like, shape (N,), optional
        [m/s].
    who : str
        Name for the error messages.

    Returns
    -------
    gyro, accel, mag, dt, speed : ndarray
        Shapes (N, 3), (N, 3), (N, 3) or None, (N,), (N,) or None.
    """
    out = []
    for name, value in (("gyro", gyro), ("accel", accel), ("mag", mag)):
        if value is None and name == "mag":
            out.append(None)
            continue
        a = np.asarray(value, dtype=np.float64)
        if a.ndim != 2 or a.shape[1] != 3 or a.shape[0] < 1:
            raise ValueError(f"{who}: {name} must have shape (N, 3) with N >= 1, got {a.shape}")
        out.append(a)
    n = len(out[0])
    lengths = {k: len(a) for k, a in zip(("gyro", "accel", "mag"), out) if a is not None}
    if len(set(lengths.values())) != 1:
        raise ValueError(f"{who}: gyro, accel and mag must have the same number of samples, got {lengths}")
    for name, a in zip(("gyro", "accel", "mag"), out):
        if a is not None and not np.all(np.isfinite(a)):
            k = int(np.argmax(~np.all(np.isfinite(a), axis=1)))
            raise ValueError(f"{who}: {name} contains NaN or inf (first at sample {k}: {a[k]}); drop or "
                             "interpolate such samples first")
    d = np.broadcast_to(np.asarray(dt, dtype=np.float64), (n,)) if np.ndim(dt) == 0 else np.asarray(dt, float)
    if d.shape != (n,):
        raise ValueError(f"{who}: dt must be a float or shape ({n},), got shape {d.shape}")
    if not np.all(np.isfinite(d) & (d > 0)):
        raise ValueError(f"{who}: dt must be finite and > 0 s (a sample rate > 0 Hz), got "
                         f"{d[~(np.isfinite(d) & (d > 0))][0]}")
    v = None
    if speed is not None:
        v = np.asarray(speed, dtype=np.float64)
        if v.shape != (n,):
            raise ValueError(f"{who}: speed must have shape ({n},), got {v.shape}")
        if not np.all(np.isfinite(v)):
            k = int(np.argmax(~np.isfinite(v)))
            raise ValueError(f"{who}: speed contains NaN or inf (first at sample {k})")
    return out[0], out[1], out[2], np.ascontiguousarray(d), v


def heading_inputs(gyro: ArrayLike, accel: ArrayLike, mag: ArrayLike | None, dt: ArrayLike,
                   speed: ArrayLike | None = None, calibration: MagCalibration | None = None,
                   declination: float = CAMPUS_DECLINATION, last_speed: float | None = None) -> HeadingInputs:
    """Tilt, gyro heading rate and magnetometer heading of every sample of a recorded IMU sequence.

    When the forward speed v is known (wheel odometry), the vehicle's own acceleration is removed from the
    specific force before the tilt is taken, ``f - [dv/dt, v w_z, 0]`` (forward, centripetal to the left;
    otherwise every turn reads as roll). Then roll and pitch as in
    [tilt_from_accel][ipclab.heading.measurements.tilt_from_accel], the heading rate as in
    [heading_rate_from_gyro][ipclab.heading.measurements.heading_rate_from_gyro], the calibrated field
    levelled and turned into a heading as in
    [tilt_compensated_heading][ipclab.heading.measurements.tilt_compensated_heading]. Each row depends only on
    its own sample (and the previous speed), so filtering sample by sample and filtering the whole sequence
    see the same inputs.

    Parameters
    ----------
    gyro, accel : ndarray, shape (N, 3)
        Body rate [rad/s], specific force [m/s^2].
    mag : ndarray, shape (N, 3), or None
        Raw field [uT]; None for an IMU without a magnetometer.
    dt : float or ndarray, shape (N,)
        Time from the previous sample to each sample [s], > 0.
    speed : ndarray, shape (N,), optional
        Forward speed [m/s].
    calibration : MagCalibration, optional
        Hard/soft-iron correction; none = raw readings.
    declination : float
        [rad], positive east.
    last_speed : float, optional
        Speed at the sample before the first [m/s] (for dv/dt of the first sample; none = dv/dt = 0).

    Returns
    -------
    HeadingInputs
    """
    gyro, accel, mag, d, v = check_imu_arrays(gyro, accel, mag, dt, speed)
    return checked_heading_inputs(gyro, accel, mag, d, v, calibration, declination, last_speed)


def checked_heading_inputs(gyro: np.ndarray, accel: np.ndarray, mag: np.ndarray | None, d: np.ndarray,
                    v: np.ndarray | None, calibration: MagCalibration | None, declination: float,
                    last_speed: float | None) -> HeadingInputs:
    """[heading_inputs][ipclab.heading.measurements.heading_inputs] on arrays already checked."""
    f = accel
    if v is not None:
        before = np.concatenate([[v[0] if last_speed is None else last_speed], v[:-1]])
        f = accel.copy()
        f[:, 0] -= (v - before) / d
        f[:, 1] -= v * gyro[:, 2]
    roll, pitch = _tilt(f)
    rate = _yaw_rate(gyro, roll, pitch)
    if mag is None:
        nan = np.full(len(d), np.nan)
        return HeadingInputs(d, roll, pitch, rate, nan, nan.copy(), v)
    cal = MagCalibration() if calibration is None else calibration
    m = (mag - cal.offset) @ cal.matrix.T
    mx, my = _level(m, roll, pitch)
    z = wrap_angle(-np.arctan2(my, mx) - declination)
    return HeadingInputs(d, roll, pitch, rate, z, np.hypot(mx, my), v)


def inputs_with_tilt(gyro: np.ndarray, mag: np.ndarray | None, d: np.ndarray, roll: np.ndarray,
                     pitch: np.ndarray, v: np.ndarray | None, calibration: MagCalibration | None,
                     declination: float = CAMPUS_DECLINATION) -> HeadingInputs:
    """[HeadingInputs][ipclab.heading.measurements.HeadingInputs] with a tilt estimated elsewhere (for
    example by [ipclab.heading.tilt.TiltFilter][]) instead of the accelerometer's.

    The heading rate and the magnetometer heading are those of
    [heading_inputs][ipclab.heading.measurements.heading_inputs], levelled with the given roll and pitch.

    Parameters
    ----------
    gyro : ndarray, shape (N, 3)
        Body rate [rad/s].
    mag : ndarray, shape (N, 3), or None
        Raw field [uT].
    d : ndarray, shape (N,)
        [s].
    roll, pitch : ndarray, shape (N,)
        [rad].
    v : ndarray, shape (N,), or None
        Forward speed [m/s] (kept in the result).
    calibration : MagCalibration, optional
    declination : float
        [rad].

    Returns
    -------
    HeadingInputs
    """
    roll, pitch = np.asarray(roll, float), np.asarray(pitch, float)
    if roll.shape != (len(d),) or pitch.shape != (len(d),):
        raise ValueError(f"inputs_with_tilt: roll and pitch must have shape ({len(d)},), got {roll.shape}, "
                         f"{pitch.shape}")
    rate = _yaw_rate(gyro, roll, pitch)
    if mag is None:
        nan = np.full(len(d), np.nan)
        return HeadingInputs(d, roll, pitch, rate, nan, nan.copy(), v)
    cal = MagCalibration() if calibration is None else calibration
    mx, my = _level((mag - cal.offset) @ cal.matrix.T, roll, pitch)
    z = wrap_angle(-np.arctan2(my, mx) - declination)
    return HeadingInputs(d, roll, pitch, rate, z, np.hypot(mx, my), v)


def sample_arrays(sample: ImuSample, dt: float, speed: float | None, who: str):
    """Check one step's inputs; return gyro, accel, mag as float arrays of shape (3,)."""
    if not (math.isfinite(dt) and dt > 0):
        raise ValueError(f"{who}.step: dt must be finite and > 0 s, got {dt}")
    if speed is not None and not math.isfinite(speed):
        raise ValueError(f"{who}.step: speed must be finite or None, got {speed}")
    arrays = tuple(np.asarray(getattr(sample, k), dtype=np.float64) for k in ("gyro", "accel", "mag"))
    if any(a.shape != (3,) for a in arrays):
        shapes = [a.shape for a in arrays]
        raise ValueError(f"{who}.step: gyro, accel and mag must have shape (3,), got {shapes}")
    if not all(np.isfinite(a).all() for a in arrays):
        raise ValueError(f"{who}.step: the IMU sample contains NaN or inf")
    return arrays
