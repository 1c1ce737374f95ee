"""Heading from a 9-axis IMU: the EKF that gives the bearing theta_ro of Eq. 12, and its baselines.

The paper (Section III-A, after Eq. 12) estimates the vehicle's bearing "by the Extended Kalman Filter (EKF)
based on the measurement of 3-axial acceleration, angular speed, and magnetic field retrieved from a 9-axis
IMU sensor". [HeadingEKF][ipclab.ekf.HeadingEKF] is such a filter, on filterpy's ``ExtendedKalmanFilter``:

- state ``x = [psi, b]``: heading [rad, counter-clockwise from north] and the bias of the gyro's yaw rate;
- prediction from the gyroscope, tilt-corrected with roll and pitch from the accelerometer:
  ``psi' = (w_y sin(phi) + w_z cos(phi)) / cos(theta) - b``, ``b' = 0``;
- update from the tilt-compensated, calibrated magnetometer heading corrected by declination, with the
  residual wrapped to [-pi, pi) and a chi-square gate on the normalised innovation squared (NIS) that throws
  out measurements a local magnetic disturbance has bent.

[ComplementaryFilter][ipclab.ekf.ComplementaryFilter], [magnetometer_heading][ipclab.ekf.magnetometer_heading]
and [integrate_gyro][ipclab.ekf.integrate_gyro] are the baselines;
[ipclab.heading_drive.simulate_heading_drive][] runs all four on a simulated 5-minute campus drive (notebook
03). Frames and the IMU model: [ipclab.imu][].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from filterpy.kalman import ExtendedKalmanFilter
from numpy.typing import ArrayLike

from ipclab.imu import CAMPUS_DECLINATION_DEG, ImuConfig, ImuSample, MagCalibration, _vectors
from ipclab.vehicle import wrap_angle

# Quantiles of the chi-square distribution with 1 degree of freedom (any statistics table; scipy.stats.chi2).
CHI2_1DOF_2_5 = 0.000982  # 2.5 % quantile: lower end of the two-sided 95 % NIS interval
CHI2_1DOF_97_5 = 5.024  # 97.5 % quantile: upper end of the two-sided 95 % NIS interval
CHI2_1DOF_99 = 6.635  # 99 % quantile: default gate, a valid measurement is rejected 1 % of the time
COMPLEMENTARY_TIME_CONSTANT = 5.0  # [s] the baseline's tau: a 0.1 deg/s gyro bias leaves 0.5 deg of lag
_IMU = ImuConfig()  # noise defaults of the filter = the simulated HWT905's (one home for the numbers)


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
        [rad], Z-Y-X Euler as in [ipclab.imu][].
    """
    return _tilt(_vectors(accel, "accel"))


def _tilt(f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return np.arctan2(f[..., 1], f[..., 2]), np.arctan2(-f[..., 0], np.hypot(f[..., 1], f[..., 2]))


def tilt_compensated_heading(mag: ArrayLike, roll: ArrayLike, pitch: ArrayLike,
                             declination: float = math.radians(CAMPUS_DECLINATION_DEG)) -> np.ndarray:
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
    return _mag_heading(_vectors(mag, "mag"), roll, pitch, declination)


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
    return _yaw_rate(_vectors(gyro, "gyro"), roll, pitch)


def _yaw_rate(w: np.ndarray, roll, pitch) -> np.ndarray:
    return (w[..., 1] * np.sin(roll) + w[..., 2] * np.cos(roll)) / np.cos(pitch)


def magnetometer_heading(accel: ArrayLike, mag: ArrayLike, calibration: MagCalibration | None = None,
                         declination: float = math.radians(CAMPUS_DECLINATION_DEG)) -> np.ndarray:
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
    m = _vectors(mag, "mag") if calibration is None else calibration.apply(mag)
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
    """Roll, pitch and heading [rad] as the dataset's ``wit_EKF_rpy`` [deg] (see [ipclab.layout][]).

    Roll and pitch keep the convention of [ipclab.imu][] (right-handed about the FLU body axes).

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


def _level_accel(accel: np.ndarray, speed: float | None, last_speed: float | None, rate: float,
                 dt: float) -> np.ndarray:
    """Remove the vehicle's own acceleration (dv/dt forward, v psi' left) when the speed is known."""
    if speed is None:
        return accel
    dvdt = 0.0 if last_speed is None else (speed - last_speed) / dt
    return accel - np.array([dvdt, speed * rate, 0.0])


def _sample_arrays(sample: ImuSample, dt: float, speed: float | None, who: str):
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


@dataclass(frozen=True)
class HeadingEKFConfig:
    """Noise model and gate of [HeadingEKF][ipclab.ekf.HeadingEKF] (defaults: the simulated HWT905 of
    [ipclab.imu][]).

    Attributes
    ----------
    gyro_noise_density : float
        [rad/s/sqrt(Hz)] white noise of the yaw rate: the heading's angle random walk in Q.
    gyro_bias_random_walk : float
        [rad/s/sqrt(s)] drift of the bias state in Q.
    initial_bias_std : float
        [rad/s] prior standard deviation of the bias (the gyro's turn-on bias).
    mag_noise_std : float
        [uT] per-axis magnetometer noise; the heading variance is ``(s_m / |m_h|)^2 + heading_floor^2``.
    heading_floor : float
        [rad] heading error the field noise does not explain (calibration residual, tilt error).
    mag_period : float
        [s] time between magnetometer updates.
    gate : float
        NIS threshold (chi-square, 1 degree of freedom) above which an update is rejected; ``inf`` = no gate.
    max_rejected_time : float
        [s] after this long with every update rejected, the filter re-initialises its heading from the
        next magnetometer reading (variance R, bias kept), so it can re-acquire after a real jump instead of
        ignoring the magnetometer for ever.
    declination : float
        [rad] magnetic declination, positive east.
    """

    gyro_noise_density: float = _IMU.gyro_noise_density
    gyro_bias_random_walk: float = _IMU.gyro_bias_random_walk
    initial_bias_std: float = _IMU.gyro_turn_on_bias_std
    mag_noise_std: float = _IMU.mag_noise_std
    heading_floor: float = math.radians(0.3)  # [rad] calibration fit and accelerometer tilt residuals
    mag_period: float = 0.1  # [s] 10 Hz: 1/5 of the IMU samples at 50 Hz, 1/2 at the simulator's 20 Hz
    gate: float = CHI2_1DOF_99  # a good measurement is thrown out 1 % of the time
    max_rejected_time: float = 10.0  # [s] passing a structure at 1.25 m/s takes 2-4 s
    declination: float = math.radians(CAMPUS_DECLINATION_DEG)

    def __post_init__(self) -> None:
        for name in ("gyro_noise_density", "gyro_bias_random_walk", "initial_bias_std", "mag_noise_std",
                     "heading_floor", "mag_period", "max_rejected_time"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"HeadingEKFConfig.{name} must be finite and >= 0, got {v}")
        if not self.gate > 0:
            raise ValueError(f"HeadingEKFConfig.gate must be > 0, got {self.gate}")


class HeadingEKF(ExtendedKalmanFilter):
    """Heading and gyro-bias EKF, one [step][ipclab.ekf.HeadingEKF.step] per IMU sample.

    Parameters
    ----------
    config : HeadingEKFConfig, optional
    calibration : MagCalibration, optional
        Hard/soft-iron correction applied to every magnetometer reading.
    initial_heading : float, optional
        [rad]; default: the first sample's magnetometer heading.

    Attributes
    ----------
    heading, gyro_bias : float
        Current estimates [rad], [rad/s] (``x[0]``, ``x[1]``); the heading is NaN before the first step.
    roll, pitch : float
        Tilt used on the last sample [rad].
    last_nis : float
        NIS ``nu^2 / S`` of the last magnetometer update (accepted or not); NaN before the first.
    rejected : bool
        Whether the gate threw out the last magnetometer update.
    nis_log : list of (t, nis, accepted)
        Every magnetometer update so far, for consistency checks.
    """

    def __init__(self, config: HeadingEKFConfig | None = None, calibration: MagCalibration | None = None,
                 initial_heading: float | None = None) -> None:
        super().__init__(dim_x=2, dim_z=1)
        self.config = HeadingEKFConfig() if config is None else config
        self.calibration = MagCalibration() if calibration is None else calibration
        self._initial_heading = initial_heading
        self._started = False
        self._since_mag = 0.0
        self._rejected_for = 0.0
        self._dt = 0.0
        self._last_speed: float | None = None
        self.x = np.array([[math.nan], [0.0]])  # no heading until the first sample
        self.roll = self.pitch = 0.0
        self.last_nis = math.nan
        self.rejected = False
        self.nis_log: list[tuple[float, float, bool]] = []

    @property
    def heading(self) -> float:
        """Heading estimate psi [rad], counter-clockwise from north (theta_ro of Eq. 12)."""
        return float(self.x[0, 0])

    @property
    def gyro_bias(self) -> float:
        """Bias estimate b of the tilt-corrected yaw rate [rad/s]."""
        return float(self.x[1, 0])

    def predict_x(self, u: float = 0.0) -> None:
        """Nonlinear state prediction: ``psi <- wrap(psi + (u - b) dt)``, ``b <- b`` (u = yaw rate, rad/s)."""
        self.x = np.array([[wrap_angle(self.x[0, 0] + (float(u) - self.x[1, 0]) * self._dt)], [self.x[1, 0]]])

    def _start(self, z: float, r: float) -> None:
        heading = z if self._initial_heading is None else float(self._initial_heading)
        self.x = np.array([[heading], [0.0]])
        self.P = np.diag([r, self.config.initial_bias_std**2])
        self._started = True

    def _measure(self, m: np.ndarray) -> tuple[float, float]:
        """Heading z [rad] from a calibrated field and its variance R [rad^2] for the current tilt."""
        z = float(_mag_heading(m, self.roll, self.pitch, self.config.declination))
        horizontal = float(np.hypot(*_level(m, self.roll, self.pitch)))
        return z, (self.config.mag_noise_std / max(horizontal, 1e-6)) ** 2 + self.config.heading_floor**2

    def step(self, sample: ImuSample, dt: float, speed: float | None = None) -> float:
        """Predict over ``dt`` with the sample's gyro, update with its magnetometer when one is due.

        Parameters
        ----------
        sample : ImuSample
        dt : float
            Time since the previous sample [s], > 0.
        speed : float, optional
            Forward speed [m/s] from wheel odometry. When given, the vehicle's own acceleration is removed
            from the accelerometer before the tilt is taken (otherwise turns read as roll).

        Returns
        -------
        float
            Heading [rad], counter-clockwise from north, in [-pi, pi).
        """
        gyro, accel, mag = _sample_arrays(sample, dt, speed, "HeadingEKF")
        cfg = self.config
        rate = float(_yaw_rate(gyro, self.roll, self.pitch)) - (self.gyro_bias if self._started else 0.0)
        roll, pitch = _tilt(_level_accel(accel, speed, self._last_speed, rate, dt))
        self._last_speed = speed
        self.roll, self.pitch = float(roll), float(pitch)
        m = (mag - self.calibration.offset) @ self.calibration.matrix.T
        if not self._started:
            self._start(*self._measure(m))
            return self.heading
        # Prediction: Jacobian F = df/dx, Q = the discretised white rate noise and random-walk bias.
        self._dt = dt
        qg, qb = cfg.gyro_noise_density**2, cfg.gyro_bias_random_walk**2
        self.F = np.array([[1.0, -dt], [0.0, 1.0]])
        self.Q = np.array([[qg * dt + qb * dt**3 / 3.0, -qb * dt**2 / 2.0], [-qb * dt**2 / 2.0, qb * dt]])
        self.predict(u=float(_yaw_rate(gyro, self.roll, self.pitch)))
        self._since_mag += dt
        if self._since_mag + 1e-9 >= cfg.mag_period:
            self._since_mag = 0.0
            self._mag_update(m, float(sample.t))
        return self.heading

    def _mag_update(self, m: np.ndarray, t: float) -> None:
        """Gated EKF update with the magnetometer heading (H = [1, 0], wrapped residual)."""
        z, r = self._measure(m)
        nu = float(wrap_angle(z - self.heading))
        s = float(self.P[0, 0]) + r
        self.last_nis = nu * nu / s
        cfg = self.config
        self.rejected = self.last_nis > cfg.gate and self._rejected_for < cfg.max_rejected_time
        self.nis_log.append((t, self.last_nis, not self.rejected))
        if self.rejected:
            self._rejected_for += cfg.mag_period
            return
        if self._rejected_for >= cfg.max_rejected_time:  # re-acquire: trust the magnetometer again
            self.x[0, 0], self.P[0, 0], self.P[0, 1], self.P[1, 0] = z, r, 0.0, 0.0
            self._rejected_for = 0.0
            return
        self._rejected_for = 0.0
        h = np.array([[1.0, 0.0]])
        self.update(np.array([[z]]), lambda x: h, lambda x: x[:1], R=np.array([[r]]),
                    residual=lambda a, b: wrap_angle(np.asarray(a - b, float)))
        self.x[0, 0] = wrap_angle(self.x[0, 0])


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
                 calibration: MagCalibration | None = None, mag_period: float = HeadingEKFConfig.mag_period,
                 declination: float = math.radians(CAMPUS_DECLINATION_DEG)) -> None:
        if not (math.isfinite(time_constant) and time_constant > 0):
            raise ValueError(f"time_constant must be finite and > 0 s, got {time_constant}")
        self.time_constant, self.mag_period, self.declination = time_constant, mag_period, declination
        self.calibration = MagCalibration() if calibration is None else calibration
        self.heading = math.nan
        self._since_mag = 0.0
        self._last_speed: float | None = None

    def step(self, sample: ImuSample, dt: float, speed: float | None = None) -> float:
        """One IMU sample; returns the heading [rad] in [-pi, pi).

        ``speed`` as in [HeadingEKF.step][ipclab.ekf.HeadingEKF.step].
        """
        gyro, accel, mag = _sample_arrays(sample, dt, speed, "ComplementaryFilter")
        roll, pitch = _tilt(_level_accel(accel, speed, self._last_speed, float(gyro[2]), dt))
        self._last_speed = speed
        m = (mag - self.calibration.offset) @ self.calibration.matrix.T
        z = float(_mag_heading(m, roll, pitch, self.declination))
        if math.isnan(self.heading):
            self.heading = z
            return self.heading
        self.heading = float(wrap_angle(self.heading + float(_yaw_rate(gyro, roll, pitch)) * dt))
        self._since_mag += dt
        if self._since_mag + 1e-9 >= self.mag_period:
            self._since_mag = 0.0
            gain = 1.0 - math.exp(-self.mag_period / self.time_constant)
            self.heading = float(wrap_angle(self.heading + gain * float(wrap_angle(z - self.heading))))
        return self.heading
