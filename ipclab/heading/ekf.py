"""Heading from a 9-axis IMU: the EKF that gives the bearing theta_ro of Eq. 12, and its baselines.

The paper (Section III-A, after Eq. 12) estimates the vehicle's bearing "by the Extended Kalman Filter (EKF)
based on the measurement of 3-axial acceleration, angular speed, and magnetic field retrieved from a 9-axis
IMU sensor". [HeadingEKF][ipclab.heading.ekf.HeadingEKF] is such a filter:

- state ``x = [psi, b, r...]``: heading [rad, counter-clockwise from north], the bias of the gyro's yaw
  rate [rad/s], and optionally the magnetometer residual r of [ipclab.heading.residual][] (what the
  calibration left behind, learned while the vehicle turns);
- prediction from the gyroscope, tilt-corrected with roll and pitch from the accelerometer:
  ``psi' = (w_y sin(phi) + w_z cos(phi)) / cos(theta) - b``, ``b' = 0``, ``r' = 0`` (random walks);
- update from the tilt-compensated, calibrated magnetometer heading corrected by declination,
  ``z = psi + g(psi)`` with g the residual's Fourier series (none by default), the residual wrapped to
  [-pi, pi) and a chi-square gate on the normalised innovation squared (NIS) that throws out measurements a
  local magnetic disturbance has bent;
- optionally a second measurement, the GNSS course over ground ([ipclab.heading.course][]), with its own gate.

The updates are the textbook EKF equations in filterpy's Joseph form (``P = (I - K H) P (I - K H)^T +
K R K^T``; the tests check them against filterpy's ``ExtendedKalmanFilter``), written for this small state so
a 5-minute drive filters in a fraction of a second. [step][ipclab.heading.ekf.HeadingEKF.step] takes one IMU
sample; [ipclab.heading.batch.run_heading_ekf][] filters a whole recorded sequence (arrays in; heading,
covariance and NIS out) and [ipclab.heading.evaluation.evaluate_heading][] uses it. The baselines,
[ComplementaryFilter][ipclab.heading.complementary.ComplementaryFilter],
[magnetometer_heading][ipclab.heading.measurements.magnetometer_heading] and
[integrate_gyro][ipclab.heading.measurements.integrate_gyro], live in [ipclab.heading.complementary][] and
[ipclab.heading.measurements][]. Frames and the IMU model: [ipclab.heading.imu][].
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from ipclab.heading.imu import ImuConfig, ImuSample, MagCalibration
from ipclab.heading.measurements import (
    CAMPUS_DECLINATION,
    CHI2_1DOF_99,
    MAG_PERIOD,
    checked_heading_inputs,
    sample_arrays,
)
from ipclab.heading.residual import residual_basis, residual_names
from ipclab.route.geodesy import wrap_angle

_IMU = ImuConfig()  # noise defaults of the filter = the simulated HWT905's (one home for the numbers)


@dataclass(frozen=True)
class HeadingEKFConfig:
    """Noise model, gates and state of [HeadingEKF][ipclab.heading.ekf.HeadingEKF] (noise defaults: the
    simulated HWT905 of [ipclab.heading.imu][]).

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
        NIS threshold (chi-square, 1 degree of freedom) above which a magnetometer update is rejected;
        ``inf`` = no gate.
    max_rejected_time : float
        [s] after this long with every update rejected, the filter re-initialises its heading from the
        next magnetometer reading (variance R, bias kept), so it can re-acquire after a real jump instead of
        ignoring the magnetometer for ever.
    declination : float
        [rad] magnetic declination, positive east.
    residual_harmonics : int
        Magnetometer residual learned in the state ([ipclab.heading.residual][]): 0 none (the filter of the
        paper's description), 1 a residual hard iron (one cycle per turn), 2 also a residual soft iron.
    residual_offset : bool
        Also learn a constant heading offset of the magnetometer (a yaw misalignment); only an absolute
        reference (GNSS course) makes it observable.
    residual_std : float
        [rad] prior standard deviation of the heading error the residual harmonics cause (each of the
        ``2 * residual_harmonics`` coefficients gets ``residual_std / sqrt(residual_harmonics)``), and of the
        offset.
    residual_random_walk : float
        [rad/sqrt(s)] drift of each residual coefficient in Q.
    initial_heading_std : float
        [rad] prior standard deviation of a heading given without a magnetometer.
    course_gate : float
        NIS threshold of the GNSS course updates.
    adapt_mag_noise : bool
        Measure the magnetometer heading's noise from the filter's own innovations instead of trusting
        ``mag_noise_std`` and ``heading_floor`` alone: the windowed innovation covariance of Mehra ("On
        the identification of variances and adaptive Kalman filtering", IEEE TAC 15(2), 1970) in the
        unbiased form of Myers & Tapley ("Adaptive sequential estimation with unknown noise statistics",
        IEEE TAC 21(4), 1976), ``R_hat = 1/(N-1) sum (nu_j^2 - (N-1)/N H P_j^- H^T)`` over the last N
        accepted updates (the innovations' mean taken as zero), used as a scale on the configured R (whose
        length dependence ``1 / |m_h|^2`` it keeps). Off: the paper's fixed R.
    adaptation_window : int
        N, accepted updates in the window (10 s at 10 Hz: R known to about 14 %).
    adaptation_range : float
        The adapted R stays within ``[R / range, R * range]`` of the configured one, so a run of
        disturbances the gate let in cannot open it without limit.
    """

    gyro_noise_density: float = _IMU.gyro_noise_density
    gyro_bias_random_walk: float = _IMU.gyro_bias_random_walk
    initial_bias_std: float = _IMU.gyro_turn_on_bias_std
    mag_noise_std: float = _IMU.mag_noise_std
    heading_floor: float = math.radians(0.3)  # [rad] calibration fit and accelerometer tilt residuals
    mag_period: float = MAG_PERIOD
    gate: float = CHI2_1DOF_99  # a good measurement is thrown out 1 % of the time
    max_rejected_time: float = 10.0  # [s] passing a structure at 1.25 m/s takes 2-4 s
    declination: float = CAMPUS_DECLINATION
    residual_harmonics: int = 0  # the filter as the paper describes it; 2 learns hard and soft iron
    residual_offset: bool = False
    residual_std: float = math.radians(1.0)  # [rad] the HWT905's datasheet heading accuracy after calibration
    residual_random_walk: float = math.radians(0.002)  # [rad/sqrt(s)] 0.04 deg in 5 minutes: slow drift
    initial_heading_std: float = math.radians(30.0)  # [rad] "roughly this way" when no magnetometer is there
    course_gate: float = CHI2_1DOF_99
    adapt_mag_noise: bool = False  # the paper's filter: a fixed R
    adaptation_window: int = 100  # [updates] 10 s at 10 Hz
    adaptation_range: float = 10.0  # [-] a factor of 10 either way: from a datasheet to a part 3x noisier

    def __post_init__(self) -> None:
        for name in ("gyro_noise_density", "gyro_bias_random_walk", "initial_bias_std", "mag_noise_std",
                     "heading_floor", "mag_period", "max_rejected_time", "residual_std",
                     "residual_random_walk", "initial_heading_std"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"HeadingEKFConfig.{name} must be finite and >= 0, got {v}")
        for name in ("gate", "course_gate"):
            if not getattr(self, name) > 0:
                raise ValueError(f"HeadingEKFConfig.{name} must be > 0, got {getattr(self, name)}")
        residual_names(self.residual_harmonics, self.residual_offset)  # raises on a bad model
        if self.adaptation_window < 2:
            raise ValueError(f"HeadingEKFConfig.adaptation_window must be >= 2 updates, got "
                             f"{self.adaptation_window}")
        if not (math.isfinite(self.adaptation_range) and self.adaptation_range >= 1):
            raise ValueError(f"HeadingEKFConfig.adaptation_range must be finite and >= 1, got "
                             f"{self.adaptation_range}")

    @property
    def state_names(self) -> tuple[str, ...]:
        """Names of the state's entries: ``("heading", "gyro_bias", *residual)``."""
        return ("heading", "gyro_bias") + residual_names(self.residual_harmonics, self.residual_offset)


# [s] The residual's basis is evaluated at a heading that follows the gyro and is pulled towards the estimate
# with this time constant, so the magnetometer's noise does not jitter it (ipclab.heading.residual).
RESIDUAL_LINEARISATION_TIME = 10.0



class HeadingEKF:
    """Heading, gyro-bias (and magnetometer-residual) EKF, one [step][ipclab.heading.ekf.HeadingEKF.step] per
    IMU sample.

    Parameters
    ----------
    config : HeadingEKFConfig, optional
    calibration : MagCalibration, optional
        Hard/soft-iron correction applied to every magnetometer reading.
    initial_heading : float, optional
        [rad]; default: the first sample's magnetometer heading (or, without a magnetometer, the first GNSS
        course).

    Attributes
    ----------
    x : ndarray, shape (n,)
        State, entries named by ``config.state_names``; the heading is NaN before the filter starts.
    P : ndarray, shape (n, n)
        State covariance [rad^2, rad^2/s, rad^2/s^2].
    heading, gyro_bias : float
        Current estimates [rad], [rad/s] (``x[0]``, ``x[1]``).
    roll, pitch : float
        Tilt used on the last sample [rad].
    last_nis : float
        NIS ``nu^2 / S`` of the last magnetometer update (accepted or not); NaN before the first.
    rejected : bool
        Whether the gate (or the disturbance detector) threw out the last magnetometer update.
    mag_noise_scale : float
        Factor on the configured magnetometer R that the innovations measured (``adapt_mag_noise``; 1 until
        the window is full, and without adaptation).
    nis_log, course_log : list of (t, nis, accepted)
        Every magnetometer and every GNSS-course update so far, for consistency checks.
    """

    def __init__(self, config: HeadingEKFConfig | None = None, calibration: MagCalibration | None = None,
                 initial_heading: float | None = None) -> None:
        self.config = HeadingEKFConfig() if config is None else config
        self.calibration = MagCalibration() if calibration is None else calibration
        cfg = self.config
        self._initial_heading = None if initial_heading is None else float(initial_heading)
        n = len(cfg.state_names)
        self._harmonics, self._offset, self._n = cfg.residual_harmonics, cfg.residual_offset, n
        self.x = np.zeros(n)
        self.x[0] = math.nan  # no heading until the first sample
        self.P = np.zeros((n, n))
        self.P[1, 1] = cfg.initial_bias_std**2
        per = cfg.residual_std**2 / max(cfg.residual_harmonics, 1)
        self.P[2:, 2:] = np.diag([cfg.residual_std**2 if name == "offset" else per
                                  for name in cfg.state_names[2:]]).reshape(n - 2, n - 2)
        self._eye = np.eye(n)
        self._h0 = np.eye(n)[0]
        self._started = False
        self._psi_lin = math.nan  # heading the residual's basis is evaluated at
        self._since_mag = 0.0
        self._rejected_for = 0.0
        self._last_speed: float | None = None
        self._q_dt = math.nan
        self._q = np.zeros((n, n))
        self.roll = self.pitch = 0.0
        self.last_nis = math.nan
        self.rejected = False
        self.nis_log: list[tuple[float, float, bool]] = []
        self.course_log: list[tuple[float, float, bool]] = []
        self._window: deque[tuple[float, float, float]] = deque(maxlen=cfg.adaptation_window)
        self.mag_noise_scale = 1.0

    @property
    def heading(self) -> float:
        """Heading estimate psi [rad], counter-clockwise from north (theta_ro of Eq. 12)."""
        return float(self.x[0])

    @property
    def gyro_bias(self) -> float:
        """Bias estimate b of the tilt-corrected yaw rate [rad/s]."""
        return float(self.x[1])

    @property
    def started(self) -> bool:
        """Whether the filter has a heading yet (from the first magnetometer reading, heading or course)."""
        return self._started

    @property
    def residual(self) -> dict[str, float]:
        """Magnetometer residual coefficients [rad] by name ([ipclab.heading.residual][]); empty if none."""
        return dict(zip(self.config.state_names[2:], map(float, self.x[2:])))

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
        gyro, accel, mag = sample_arrays(sample, dt, speed, "HeadingEKF")
        inp = checked_heading_inputs(gyro[None], accel[None], mag[None], np.array([dt]),
                              None if speed is None else np.array([speed]),
                              self.calibration, self.config.declination, self._last_speed)
        self._last_speed = speed
        return self.advance(dt, float(inp.yaw_rate[0]), float(inp.roll[0]), float(inp.pitch[0]),
                            float(inp.mag_heading[0]), float(inp.mag_horizontal[0]), float(sample.t))

    def advance(self, dt: float, yaw_rate: float, roll: float, pitch: float, mag_heading: float,
                mag_horizontal: float, t: float, disturbed: bool = False) -> float:
        """One sample of precomputed inputs ([ipclab.heading.measurements.heading_inputs][]): start, or
        predict and update with the magnetometer when one is due. [step][ipclab.heading.ekf.HeadingEKF.step]
        and the batch filter both go through here.

        Parameters
        ----------
        dt : float
            [s] since the previous sample.
        yaw_rate : float
            Tilt-corrected gyro heading rate u [rad/s].
        roll, pitch : float
            [rad].
        mag_heading : float
            Calibrated, tilt-compensated magnetometer heading [rad]; NaN = no magnetometer.
        mag_horizontal : float
            Horizontal field [uT].
        t : float
            Sample time [s] (for the logs).
        disturbed : bool
            A disturbance detector flagged this magnetometer reading ([ipclab.heading.disturbance][]): an
            update due now is rejected before the gate.

        Returns
        -------
        float
            Heading [rad] (NaN until the filter has started).
        """
        self.roll, self.pitch = roll, pitch
        has_mag = not math.isnan(mag_heading)
        if not self._started:
            if has_mag:
                self._start(mag_heading, self._mag_variance(mag_horizontal))
            elif self._initial_heading is not None:
                self._start_at(self._initial_heading, self.config.initial_heading_std**2)
            return self.heading
        self.predict(yaw_rate, dt)
        if has_mag:
            self._since_mag += dt
            if self._since_mag + 1e-9 >= self.config.mag_period:
                self._since_mag = 0.0
                self.mag_update(mag_heading, self._mag_variance(mag_horizontal), t, disturbed)
        return self.heading

    def _mag_variance(self, horizontal: float) -> float:
        cfg = self.config
        return (cfg.mag_noise_std / max(horizontal, 1e-6)) ** 2 + cfg.heading_floor**2

    def _start(self, z: float, r: float) -> None:
        if self._initial_heading is not None:
            self._start_at(self._initial_heading, r)
            return
        # psi = z - g(psi): with the residual at its prior mean the heading is z, its variance R plus the
        # residual's share, and it is correlated with the residual through the basis.
        basis = np.array(residual_basis(z + self.config.declination, self._harmonics, self._offset)[0])
        self._start_at(z, r + basis @ self.P[2:, 2:] @ basis)
        self.P[0, 2:] = self.P[2:, 0] = -(self.P[2:, 2:] @ basis)

    def _start_at(self, heading: float, variance: float) -> None:
        self.x[0] = self._psi_lin = wrap_angle(heading)
        self.P[0, :] = self.P[:, 0] = 0.0
        self.P[0, 0] = variance
        self._started = True

    def predict(self, yaw_rate: float, dt: float) -> None:
        """Nonlinear prediction ``psi <- wrap(psi + (u - b) dt)`` (b, r unchanged) and
        ``P <- F P F^T + Q`` with the Jacobian ``F = I - dt e_0 e_1^T``.

        ``Q`` is the discretised white rate noise and random-walk bias,
        ``[[N_g^2 dt + K_b^2 dt^3 / 3, -K_b^2 dt^2 / 2], [-K_b^2 dt^2 / 2, K_b^2 dt]]``, plus ``K_r^2 dt`` on
        every residual coefficient.

        Parameters
        ----------
        yaw_rate : float
            u [rad/s].
        dt : float
            [s].
        """
        x, p = self.x, self.P
        x[0] = wrap_angle(x[0] + (yaw_rate - x[1]) * dt)
        self._psi_lin += (yaw_rate - x[1]) * dt
        p[0] -= dt * p[1]
        p[:, 0] -= dt * p[:, 1]
        if dt != self._q_dt:
            cfg, q = self.config, self._q
            qg, qb = cfg.gyro_noise_density**2, cfg.gyro_bias_random_walk**2
            q[0, 0], q[0, 1], q[1, 0], q[1, 1] = qg * dt + qb * dt**3 / 3.0, -qb * dt**2 / 2.0, \
                -qb * dt**2 / 2.0, qb * dt
            q[2:, 2:] = np.eye(self._n - 2) * cfg.residual_random_walk**2 * dt
            self._q_dt = dt
        p += self._q

    def _update(self, h: np.ndarray, nu: float, ph: np.ndarray, s: float, r: float) -> None:
        """Joseph-form EKF update with a scalar measurement (filterpy's ``update``)."""
        k = ph / s
        self.x += k * nu
        self.x[0] = wrap_angle(self.x[0])
        a = self._eye - np.outer(k, h)
        self.P = a @ self.P @ a.T + r * np.outer(k, k)

    def mag_update(self, z: float, r: float, t: float = math.nan, disturbed: bool = False) -> bool:
        """Gated update with one magnetometer heading, ``h(x) = psi + g(psi)``.

        ``g`` is the residual's Fourier series ([ipclab.heading.residual.residual_basis][]) evaluated at the
        linearisation heading (the gyro's heading, pulled towards the estimate with
        ``RESIDUAL_LINEARISATION_TIME``; see [ipclab.heading.residual][]), so ``H = [1, 0, basis]``. The
        residual ``nu = wrap(z - h(x))``, ``S = H P H^T + R``; rejected when ``nu^2 / S`` passes the gate (the
        paper's filter, without a residual, is the case ``H = [1, 0]``) or a detector flagged the reading.
        With ``adapt_mag_noise`` R is the configured one times the scale the last accepted innovations
        measured (see [HeadingEKFConfig][ipclab.heading.ekf.HeadingEKFConfig]).

        Parameters
        ----------
        z : float
            Magnetometer heading [rad].
        r : float
            Its configured variance R [rad^2].
        t : float
            Time [s] for the log.
        disturbed : bool
            Reject it whatever its NIS (a disturbance detector flagged it), unless the filter re-acquires.

        Returns
        -------
        bool
            Whether the update was accepted.
        """
        cfg, x, p = self.config, self.x, self.P
        r_configured, r = r, r * self.mag_noise_scale
        psi = float(x[0])
        if self._n > 2:
            basis = residual_basis(self._psi_lin + cfg.declination, self._harmonics, self._offset)[0]
            g = float(x[2:] @ basis)
            h = np.array([1.0, 0.0, *basis])
        else:
            g, h = 0.0, self._h0
        nu = wrap_angle(z - psi - g)
        ph = p @ h
        s = float(h @ ph) + r
        self.last_nis = nu * nu / s
        self.rejected = (self.last_nis > cfg.gate or disturbed) and self._rejected_for < cfg.max_rejected_time
        self.nis_log.append((t, self.last_nis, not self.rejected))
        if self.rejected:
            self._rejected_for += cfg.mag_period
            return False
        if self._rejected_for >= cfg.max_rejected_time:  # re-acquire: trust the magnetometer again
            b = h[2:]
            row = -(b @ p[2:, :]) if self._n > 2 else np.zeros(self._n)
            x[0] = self._psi_lin = wrap_angle(z - g)
            p[0, 1:] = p[1:, 0] = row[1:]
            p[0, 0] = r + (b @ p[2:, 2:] @ b if self._n > 2 else 0.0)
            self._rejected_for = 0.0
            return True
        self._rejected_for = 0.0
        if cfg.adapt_mag_noise:
            self._adapt(nu * nu, s - r, r_configured)
        self._update(h, nu, ph, s, r)
        pull = min(1.0, cfg.mag_period / RESIDUAL_LINEARISATION_TIME)
        self._psi_lin += wrap_angle(float(x[0]) - self._psi_lin) * pull
        return True

    def _adapt(self, nu2: float, hph: float, r_configured: float) -> None:
        """Myers-Tapley's windowed estimate of R from accepted innovations, as a scale on the configured R."""
        w = self._window
        w.append((nu2, hph, r_configured))
        n = len(w)
        if n < w.maxlen:
            return
        r_hat = sum(a - (n - 1) / n * b for a, b, _ in w) / (n - 1)
        scale = r_hat / (sum(c for _, _, c in w) / n)
        rng = self.config.adaptation_range
        self.mag_noise_scale = min(max(scale, 1.0 / rng), rng)

    def course_update(self, course: float, variance: float, offset: float = 0.0,
                      offset_bias_jacobian: float = 0.0, t: float = math.nan) -> bool:
        """Gated update with a GNSS course over ground, ``h(x) = psi + phi(b)``.

        ``phi`` is the direction of the GNSS chord relative to the current heading, predicted from the gyro
        ([ipclab.heading.course.chord_offset][]; 0 on a straight line), so ``H = [1, dphi/db, 0, ...]``: the
        course sees the heading and the bias, not the magnetometer's residual, which is what makes a
        residual offset observable. Before the filter has started (no magnetometer, no initial heading) the
        first course starts it.

        Parameters
        ----------
        course : float
            Course over ground [rad], counter-clockwise from north.
        variance : float
            Its variance [rad^2] ([ipclab.heading.course.CourseConfig][]).
        offset : float
            phi [rad].
        offset_bias_jacobian : float
            dphi/db [s].
        t : float
            Time [s] for the log.

        Returns
        -------
        bool
            Whether the update was accepted.
        """
        if not (math.isfinite(course) and math.isfinite(variance) and variance > 0):
            raise ValueError(f"course_update needs a finite course and a variance > 0, got {course}, "
                             f"{variance}")
        if not self._started:
            self._start_at(course - offset, variance)
            self.course_log.append((t, math.nan, True))
            return True
        h = np.zeros(self._n)
        h[0], h[1] = 1.0, offset_bias_jacobian
        nu = wrap_angle(course - float(self.x[0]) - offset)
        ph = self.P @ h
        s = float(h @ ph) + variance
        nis = nu * nu / s
        accepted = nis <= self.config.course_gate
        self.course_log.append((t, nis, accepted))
        if accepted:
            self._update(h, nu, ph, s, variance)
        return accepted
