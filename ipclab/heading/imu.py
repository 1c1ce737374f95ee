"""A 9-axis IMU (WitMotion HWT905) and the Earth's magnetic field at the campus.

The DeepIPCv2 paper (Section III-A, the text after Eq. 12) takes the vehicle's bearing theta_ro from an EKF on
the accelerometer, gyroscope and magnetometer of a WitMotion HWT905 (Table 2). This module is the sensor side
of that: what such an IMU reports while the WHILL drives. [ipclab.heading.ekf][] is the estimator side, and
[ipclab.heading.evaluation][] puts both on a simulated campus drive. The Earth's field, the frames and the
dipole field live in [ipclab.heading.field][].

Frames (ROS REP 103): the world is ENU (x east, y north, z up); the IMU body is FLU (x forward, y left, z up).
Attitude is Z-Y-X Euler: ``R = Rz(heading + pi/2) @ Ry(pitch) @ Rx(roll)`` maps body vectors to ENU.
ipclab's ``heading`` is counter-clockwise from north ([Conventions: frames][conventions-frames]), so the ENU
yaw is ``heading + pi/2``. Roll and pitch are right-handed about body x and y: positive roll lowers the right
side, positive pitch lowers the nose.

Measurement model (one [Imu9Axis.read][ipclab.heading.imu.Imu9Axis.read]):

```text
gyro  = omega_b + b_g + n_g              b_g = turn-on bias + random walk,  n_g ~ N(0, N_g^2 / dt)
accel = R^T (a + g e_z) + b_a + n_a      specific force; a = forward and centripetal acceleration
mag   = S R^T (B_earth + B_dist) + h + n_m     soft-iron S (3x3), hard-iron h (3,), n_m ~ N(0, s_m^2)
```

Sensor numbers, and where each comes from (no figure here is measured on the real unit):

- Ranges +-16 g and +-2000 deg/s: WitMotion's HWT905 datasheet as published on its product page (not checked
  against a particular revision); readings saturate there.
- The same datasheet's angle accuracy, 0.05 deg roll/pitch and 1 deg heading after magnetic calibration, is
  the level the figures below should reach. It gives no noise densities, so those are typical consumer-MEMS
  values (the order InvenSense's MPU-9250 datasheet quotes: 0.01 deg/s/sqrt(Hz) gyro, 300 ug/sqrt(Hz)
  accelerometer). Bias stability and drift, magnetometer noise and the hard- and soft-iron values are typical
  MEMS and vehicle-mounting values, chosen, not looked up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from ipclab.heading.field import (
    CAMPUS_DECLINATION_DEG,
    CAMPUS_FIELD_NT,
    CAMPUS_INCLINATION_DEG,
    as_vectors,
    dipole_field,
    earth_field_enu,
    rotation_body_to_enu,
)

STANDARD_GRAVITY = 9.80665  # [m/s^2]
# [A m^2] induced moment of a parked car or a steel pillar (DipoleAnomaly.steel_structure)
STEEL_MOMENT = 400.0


@dataclass(frozen=True)
class ImuConfig:
    """Noise and distortion of the simulated HWT905 (see the module docstring for the sources).

    Densities are one-sided: a white noise of density N sampled every dt has standard deviation
    ``N / sqrt(dt)``; a random walk of density K grows by ``K sqrt(dt)`` per step.
    """

    gyro_noise_density: float = math.radians(0.01)  # [rad/s/sqrt(Hz)] typical MEMS (MPU-9250 class)
    gyro_bias_random_walk: float = math.radians(0.001)  # [rad/s/sqrt(s)] bias drift, typical MEMS
    gyro_turn_on_bias_std: float = math.radians(0.1)  # [rad/s] per axis, left after the device's zeroing
    gyro_range: float = math.radians(2000.0)  # [rad/s] datasheet full scale
    accel_noise_density: float = 300e-6 * STANDARD_GRAVITY  # [m/s^2/sqrt(Hz)] typical MEMS
    accel_turn_on_bias_std: float = 0.02  # [m/s^2] per axis after factory calibration, typical MEMS
    accel_range: float = 16.0 * STANDARD_GRAVITY  # [m/s^2] datasheet full scale
    mag_noise_std: float = 0.3  # [uT] per axis and sample, typical MEMS magnetometer
    # Vehicle-mounted distortion (typical magnitudes: motors, battery and the steel frame nearby).
    hard_iron: tuple[float, float, float] = (9.0, -6.0, 4.0)  # [uT] body frame offset h
    soft_iron: tuple[tuple[float, float, float], ...] = (  # [-] symmetric matrix S, near identity
        (1.05, 0.03, -0.01),
        (0.03, 0.96, 0.02),
        (-0.01, 0.02, 1.01),
    )
    declination_deg: float = CAMPUS_DECLINATION_DEG  # [deg]
    inclination_deg: float = CAMPUS_INCLINATION_DEG  # [deg]
    field_nt: float = CAMPUS_FIELD_NT  # [nT]
    gravity: float = STANDARD_GRAVITY  # [m/s^2]

    def __post_init__(self) -> None:
        for name in ("gyro_noise_density", "gyro_bias_random_walk", "gyro_turn_on_bias_std",
                     "accel_noise_density", "accel_turn_on_bias_std", "mag_noise_std"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"ImuConfig.{name} must be finite and >= 0, got {v}")
        for name in ("gyro_range", "accel_range", "field_nt", "gravity"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"ImuConfig.{name} must be finite and > 0, got {v}")
        if np.shape(self.hard_iron) != (3,):
            raise ValueError(f"ImuConfig.hard_iron must have 3 values, got shape {np.shape(self.hard_iron)}")
        s = np.asarray(self.soft_iron, float)
        if s.shape != (3, 3) or np.linalg.det(s) <= 0:
            raise ValueError(f"ImuConfig.soft_iron must be a 3x3 matrix with positive determinant, got {s}")

    @property
    def earth_field(self) -> np.ndarray:
        """The undisturbed field in ENU, microtesla, shape (3,)."""
        return earth_field_enu(self.declination_deg, self.inclination_deg, self.field_nt)


@dataclass(frozen=True, eq=False)
class ImuSample:
    """One IMU reading in the FLU body frame.

    Attributes
    ----------
    t : float
        Time of the reading [s] since the IMU started.
    gyro : ndarray, shape (3,)
        Angular rate [rad/s].
    accel : ndarray, shape (3,)
        Specific force [m/s^2] (reads +g on z when level and still).
    mag : ndarray, shape (3,)
        Magnetic field [uT], raw: hard- and soft-iron distortion included.
    """

    t: float
    gyro: np.ndarray
    accel: np.ndarray
    mag: np.ndarray


@dataclass(frozen=True, eq=False)
class MagCalibration:
    """Magnetometer calibration ``m_cal = matrix @ (m_raw - offset)``.

    Attributes
    ----------
    offset : ndarray, shape (3,)
        Hard-iron offset [uT].
    matrix : ndarray, shape (3, 3)
        Soft-iron correction (the inverse of the distortion S) [-].
    """

    offset: np.ndarray = field(default_factory=lambda: np.zeros(3))
    matrix: np.ndarray = field(default_factory=lambda: np.eye(3))

    @classmethod
    def from_distortion(cls, hard_iron: ArrayLike, soft_iron: ArrayLike) -> MagCalibration:
        """The exact calibration of a known distortion ``m_raw = S m + h`` (h: (3,) [uT], S: (3, 3) [-])."""
        return cls(np.asarray(hard_iron, float).copy(), np.linalg.inv(np.asarray(soft_iron, float)))

    def apply(self, mag: ArrayLike) -> np.ndarray:
        """Calibrate raw readings, shape (..., 3) [uT] -> (..., 3) [uT]."""
        m = as_vectors(mag, "mag")
        return (m - self.offset) @ self.matrix.T


def fit_ellipsoid(mag: ArrayLike, field_ut: float = CAMPUS_FIELD_NT * 1e-3) -> MagCalibration:
    """Hard- and soft-iron calibration from raw readings taken at many orientations (an ellipsoid fit).

    Readings ``m = S u + h`` with ``|u| = F`` lie on an ellipsoid. A linear least-squares fit of the quadric
    ``m^T A m + 2 v^T m = 1`` gives the centre ``h = -A^-1 v`` and, after normalising,
    ``(m - h)^T M (m - h) = 1`` with ``M = (S S^T)^-1 / F^2``; the symmetric correction is ``W = F M^(1/2)``,
    which equals ``S^-1`` when S is symmetric (the usual soft-iron assumption).

    Parameters
    ----------
    mag : ndarray, shape (N, 3)
        Raw readings [uT], N >= 9, spread over orientations (a slow tumble, not a level circle).
    field_ut : float
        Magnitude the calibrated field should have [uT] (campus intensity by default).

    Returns
    -------
    MagCalibration
    """
    m = as_vectors(mag, "mag")
    if m.ndim != 2 or m.shape[0] < 9:
        raise ValueError(f"fit_ellipsoid needs at least 9 readings of shape (N, 3), got {m.shape}")
    x, y, z = m.T
    design = np.stack([x * x, y * y, z * z, 2 * y * z, 2 * x * z, 2 * x * y, 2 * x, 2 * y, 2 * z], axis=1)
    p, *_ = np.linalg.lstsq(design, np.ones(len(m)), rcond=None)
    a = np.array([[p[0], p[5], p[4]], [p[5], p[1], p[3]], [p[4], p[3], p[2]]])
    centre = -np.linalg.solve(a, p[6:9])
    k = 1.0 + centre @ a @ centre
    evals, evecs = np.linalg.eigh(a / k)
    if not np.all(evals > 0):
        raise ValueError("fit_ellipsoid: readings do not span enough orientations to fit an ellipsoid "
                         f"(quadric eigenvalues {evals})")
    w = field_ut * (evecs * np.sqrt(evals)) @ evecs.T
    return MagCalibration(centre, w)



@dataclass(frozen=True, eq=False)
class DipoleAnomaly:
    """A local magnetic disturbance: the field of a magnetic dipole (a steel structure, a parked car).

    ``B(r) = mu0/(4 pi) (3 (m . u) u - m) / |r|^3``, u = r/|r|, the point-dipole field.

    Attributes
    ----------
    position : ndarray, shape (3,)
        Dipole position [m] in the local map frame (x east, y north, z up).
    moment : ndarray, shape (3,)
        Magnetic moment [A m^2] in ENU.
    """

    position: np.ndarray
    moment: np.ndarray

    @classmethod
    def steel_structure(cls, position: ArrayLike, moment_am2: float = STEEL_MOMENT,
                        earth_field: np.ndarray | None = None) -> DipoleAnomaly:
        """Soft steel magnetised by the Earth's field: the moment points along the field.

        400 A m^2 gives 12 to 24 uT at 1.5 m, depending on the direction (a car or a steel pillar close by).
        """
        b = earth_field_enu() if earth_field is None else np.asarray(earth_field, float)
        return cls(np.asarray(position, float), moment_am2 * b / np.linalg.norm(b))

    def field(self, points: ArrayLike) -> np.ndarray:
        """Disturbance field at points, shape (..., 3) [m] ENU -> (..., 3) [uT] ENU."""
        r = as_vectors(points, "points") - self.position
        d = np.linalg.norm(r, axis=-1, keepdims=True)
        if np.any(d < 1e-3):
            raise ValueError("DipoleAnomaly.field: a point coincides with the dipole (the field is singular)")
        return dipole_field(r, self.moment)


class Imu9Axis:
    """A simulated HWT905: call [read][ipclab.heading.imu.Imu9Axis.read] once per IMU period.

    Parameters
    ----------
    config : ImuConfig
    seed : int
        Seeds turn-on biases, bias random walks and noise: same seed, same readings.

    Attributes
    ----------
    t : float
        Time of the last reading [s].
    gyro_bias : ndarray, shape (3,)
        The true gyroscope bias now [rad/s] (what an estimator tries to recover).
    accel_bias : ndarray, shape (3,)
        The accelerometer bias [m/s^2].
    """

    def __init__(self, config: ImuConfig | None = None, seed: int = 0) -> None:
        self.config = ImuConfig() if config is None else config
        self._rng = np.random.default_rng(seed)
        c = self.config
        self.gyro_bias = self._rng.normal(0.0, c.gyro_turn_on_bias_std, 3)
        self.accel_bias = self._rng.normal(0.0, c.accel_turn_on_bias_std, 3)
        self._soft = np.asarray(c.soft_iron, float)
        self._hard = np.asarray(c.hard_iron, float)
        self._field = c.earth_field
        self.t = 0.0
        self._last_tilt: tuple[float, float] | None = None

    @property
    def true_calibration(self) -> MagCalibration:
        """The exact inverse of this IMU's hard- and soft-iron distortion (as it is now)."""
        return MagCalibration.from_distortion(self._hard, self._soft)

    def change_distortion(self, soft_iron: ArrayLike | None = None,
                          hard_iron: ArrayLike | None = None) -> None:
        """Change the distortion from now on, as a steel part mounted near the sensor after its calibration.

        The soft iron becomes ``S @ soft_iron`` (the new part distorts the field before the sensor's own
        distortion) and the hard iron ``h + hard_iron``; noise, biases and time are untouched.

        Parameters
        ----------
        soft_iron : ndarray, shape (3, 3), optional
            Extra soft iron ``I + E`` [-], positive determinant.
        hard_iron : ndarray, shape (3,), optional
            Extra offset [uT], body frame.
        """
        if soft_iron is not None:
            e = np.asarray(soft_iron, float)
            if e.shape != (3, 3) or not np.all(np.isfinite(e)) or np.linalg.det(e) <= 0:
                raise ValueError(f"soft_iron must be a finite 3x3 matrix with positive determinant, got {e}")
            self._soft = self._soft @ e
        if hard_iron is not None:
            self._hard = self._hard + as_vectors(hard_iron, "hard_iron").reshape(3)

    def read(self, heading: float, yaw_rate: float, dt: float, roll: float = 0.0, pitch: float = 0.0,
             forward_accel: float = 0.0, disturbance: ArrayLike | None = None,
             speed: float = 0.0) -> ImuSample:
        """Advance the IMU by ``dt`` and return its reading at the new time.

        Parameters
        ----------
        heading : float
            True heading now [rad], counter-clockwise from north.
        yaw_rate : float
            Rate of change of the heading [rad/s] (about the world's up axis).
        dt : float
            Time since the previous reading [s], > 0.
        roll, pitch : float
            True attitude [rad] (Z-Y-X Euler, see the module docstring). Their rates are taken from the
            change since the previous call.
        forward_accel : float
            Rate of change of the speed [m/s^2].
        disturbance : ndarray, shape (3,), optional
            Extra magnetic field at the IMU [uT] in ENU (for example
            [DipoleAnomaly.field][ipclab.heading.imu.DipoleAnomaly.field]).
        speed : float
            Forward speed [m/s]; with ``yaw_rate`` it gives the centripetal acceleration ``speed * yaw_rate``.

        Returns
        -------
        ImuSample
        """
        vals = (heading, yaw_rate, dt, roll, pitch, forward_accel, speed)
        if not all(math.isfinite(float(v)) for v in vals):
            raise ValueError(f"Imu9Axis.read: inputs must be finite, got heading, yaw_rate, dt, roll, pitch, "
                             f"forward_accel, speed = {vals}")
        if dt <= 0:
            raise ValueError(f"Imu9Axis.read: dt must be > 0 s, got {dt}")
        c, rng = self.config, self._rng
        roll_rate, pitch_rate = (0.0, 0.0) if self._last_tilt is None else (
            (roll - self._last_tilt[0]) / dt, (pitch - self._last_tilt[1]) / dt)
        self._last_tilt = (roll, pitch)
        self.t += dt
        self.gyro_bias = self.gyro_bias + rng.normal(0.0, c.gyro_bias_random_walk * math.sqrt(dt), 3)

        # Body rates from Z-Y-X Euler rates: omega_b = [phi' - psi' s_th, th' c_ph + psi' c_th s_ph, ...].
        sr, cr, sp, cp = math.sin(roll), math.cos(roll), math.sin(pitch), math.cos(pitch)
        omega = np.array([roll_rate - yaw_rate * sp,
                          pitch_rate * cr + yaw_rate * cp * sr,
                          -pitch_rate * sr + yaw_rate * cp * cr])
        gyro = omega + self.gyro_bias + rng.normal(0.0, c.gyro_noise_density / math.sqrt(dt), 3)

        r = rotation_body_to_enu(heading, roll, pitch)
        # Acceleration in the level, heading-aligned frame: forward, centripetal (left), none up.
        psi = heading + math.pi / 2
        a_level = np.array([forward_accel, speed * yaw_rate, 0.0])
        a_enu = np.array([math.cos(psi) * a_level[0] - math.sin(psi) * a_level[1],
                          math.sin(psi) * a_level[0] + math.cos(psi) * a_level[1], c.gravity])
        accel = r.T @ a_enu + self.accel_bias + rng.normal(0.0, c.accel_noise_density / math.sqrt(dt), 3)

        b = self._field if disturbance is None else self._field + as_vectors(disturbance, "disturbance")
        mag = self._soft @ (r.T @ b) + self._hard + rng.normal(0.0, c.mag_noise_std, 3)
        return ImuSample(self.t, np.clip(gyro, -c.gyro_range, c.gyro_range),
                         np.clip(accel, -c.accel_range, c.accel_range), mag)

    def magnetometer(self, heading: ArrayLike, roll: ArrayLike = 0.0, pitch: ArrayLike = 0.0,
                     disturbance: ArrayLike | None = None) -> np.ndarray:
        """Raw magnetometer readings at given orientations, without advancing time (for calibration).

        Parameters
        ----------
        heading, roll, pitch : float or ndarray, broadcastable to shape (...)
            Orientations [rad].
        disturbance : ndarray, shape (3,) or (..., 3), optional
            Extra ENU field [uT].

        Returns
        -------
        ndarray, shape (..., 3)
            Raw readings [uT] with distortion and noise.
        """
        r = rotation_body_to_enu(heading, roll, pitch)
        b = np.broadcast_to(self._field, r.shape[:-1]).copy()
        if disturbance is not None:
            b = b + as_vectors(disturbance, "disturbance")
        body = np.einsum("...ji,...j->...i", r, b)
        noise = self._rng.normal(0.0, self.config.mag_noise_std, body.shape)
        return body @ self._soft.T + self._hard + noise
