"""What a heading filter may assume about its IMU before it has measured anything: a datasheet.

The paper's WitMotion HWT905 publishes ranges and an angle accuracy but no noise densities
([ipclab.heading.imu][]). The simulated HWT905 takes its noise from the order InvenSense's MPU-9250 datasheet
quotes, so a filter told those numbers is told the simulator's truth. The adaptive filter of
[ipclab.heading.adaptive][] starts instead from another typical consumer MEMS part, Bosch's BMX160 (a BMI160
accelerometer and gyroscope with a BMM150 magnetometer in one package), then measures the noise itself at the
standstill after power-on ([ipclab.heading.standstill][]) and while it drives (the windowed innovation
covariance of [ipclab.heading.ekf.HeadingEKF.mag_update][]).

Numbers as recalled from Bosch Sensortec's data sheets (BMI160: BST-BMI160-DS000; BMM150: BST-BMM150-DS001),
not checked against a particular revision:

- gyroscope output noise 0.007 deg/s/sqrt(Hz) (BMI160);
- accelerometer output noise 180 ug/sqrt(Hz) (BMI160);
- magnetometer RMS noise 0.6 uT per axis in the "regular" preset (BMM150);

and two figures a consumer datasheet does not give, chosen and marked as such: a gyro bias random walk of
0.002 deg/s/sqrt(s) (twice the typical-MEMS figure of [ipclab.heading.imu][]: a filter should rather follow a
drift that is not there than miss one that is) and a turn-on bias of 0.5 deg/s left after the device's own
zeroing (the BMI160's zero-rate offset is specified as +-3 deg/s before any offset compensation).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ipclab.heading.imu import STANDARD_GRAVITY


@dataclass(frozen=True)
class ImuDatasheet:
    """Noise figures of an IMU part, in the units [ipclab.heading.imu.ImuConfig][] uses.

    Attributes
    ----------
    part : str
        The part the figures are from.
    gyro_noise_density : float
        [rad/s/sqrt(Hz)].
    gyro_bias_random_walk : float
        [rad/s/sqrt(s)].
    gyro_turn_on_bias_std : float
        [rad/s].
    accel_noise_density : float
        [m/s^2/sqrt(Hz)].
    mag_noise_std : float
        [uT] per axis and sample.
    """

    part: str
    gyro_noise_density: float
    gyro_bias_random_walk: float
    gyro_turn_on_bias_std: float
    accel_noise_density: float
    mag_noise_std: float

    def __post_init__(self) -> None:
        for name in ("gyro_noise_density", "gyro_bias_random_walk", "gyro_turn_on_bias_std",
                     "accel_noise_density", "mag_noise_std"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"ImuDatasheet.{name} must be finite and > 0, got {v}")


BMX160 = ImuDatasheet(
    part="Bosch BMX160 (BMI160 + BMM150, regular preset)",
    gyro_noise_density=math.radians(0.007),  # [rad/s/sqrt(Hz)] BMI160 output noise
    gyro_bias_random_walk=math.radians(0.002),  # [rad/s/sqrt(s)] chosen: not in the datasheet
    gyro_turn_on_bias_std=math.radians(0.5),  # [rad/s] chosen: left after the device's zeroing
    accel_noise_density=180e-6 * STANDARD_GRAVITY,  # [m/s^2/sqrt(Hz)] BMI160 output noise
    mag_noise_std=0.6,  # [uT] BMM150 regular preset, x and y axes
)
