"""The noise model, gates and state of the heading EKF ([ipclab.ekf.HeadingEKF][]), in one dataclass.

The filter gives the bearing theta_ro of Eq. 12 (paper Section III-A); its noise defaults are the simulated
HWT905's of [ipclab.imu][] (one home for the numbers), and the residual it may learn is that of
[ipclab.ekf_residual][]. [ipclab.ekf][] re-exports [HeadingEKFConfig][ipclab.ekf_config.HeadingEKFConfig].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ipclab.ekf_residual import residual_names
from ipclab.heading_math import CAMPUS_DECLINATION, CHI2_1DOF_99, MAG_PERIOD
from ipclab.imu import ImuConfig

_IMU = ImuConfig()  # noise defaults of the filter = the simulated HWT905's (one home for the numbers)


@dataclass(frozen=True)
class HeadingEKFConfig:
    """Noise model, gates and state of [HeadingEKF][ipclab.ekf.HeadingEKF] (noise defaults: the simulated
    HWT905 of [ipclab.imu][]).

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
        Magnetometer residual learned in the state ([ipclab.ekf_residual][]): 0 none (the filter of the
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

    @property
    def state_names(self) -> tuple[str, ...]:
        """Names of the state's entries: ``("heading", "gyro_bias", *residual)``."""
        return ("heading", "gyro_bias") + residual_names(self.residual_harmonics, self.residual_offset)
