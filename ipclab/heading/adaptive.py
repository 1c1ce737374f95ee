"""The heading EKF that measures its own noise and disturbances, for an IMU it was not told about.

[ipclab.heading.ekf.HeadingEKF][] as the paper describes it is told its noise (``HeadingEKFConfig()`` takes
the simulated sensor's) and trusts the accelerometer's tilt and every magnetometer reading its gate lets
through. [run_adaptive_heading][ipclab.heading.adaptive.run_adaptive_heading] runs the same filter (filterpy's
predict and Joseph-form update, the NIS gate, the magnetometer residual of [ipclab.heading.residual][]) on
inputs it measures first, each part a switch of
[AdaptiveHeadingConfig][ipclab.heading.adaptive.AdaptiveHeadingConfig] with its reason:

1. **A datasheet, not the truth** (``datasheet``): the noise figures it starts from are a typical MEMS part's,
   the BMX160 of [ipclab.heading.datasheet][].
2. **The standstill** (``standstill``, [ipclab.heading.standstill][]): the still seconds after power-on give
   the gyro's bias on all three axes and the white noise of every sensor; these replace the datasheet's.
3. **A tilt that turns do not bend** (``tilt_filter``, [ipclab.heading.tilt][]): roll and pitch from the gyro,
   corrected by the accelerometer only where it reads gravity; without wheel speed the accelerometer's tilt
   is off by the centripetal acceleration in every corner, and the tilt compensation passes that on to the
   heading.
4. **A disturbance detector** (``disturbance_detector``, [ipclab.heading.disturbance][]): readings whose field
   length or dip is not the standstill's are rejected before the heading update sees them.
5. **The magnetometer noise from the innovations** (``adapt_mag_noise``, Mehra / Myers-Tapley in
   [HeadingEKFConfig][ipclab.heading.ekf.HeadingEKFConfig]).
6. **The magnetometer residual** (``residual_harmonics``, [ipclab.heading.residual][]), learned while the
   vehicle turns: what the calibration left and what changed after it.
7. **A wheel speed that cannot make it worse** (``wheel_speed_gate``, [ipclab.heading.tilt][]): given a wheel
   speed, the tilt filter takes the vehicle's own acceleration off the accelerometer only for updates that
   then agree with the gyro's tilt.

The gyro's noise is taken from the standstill, not adapted during the drive: the innovations of a heading
filter carry the gyro's noise only through ``H P H^T``, weakly, and the standstill measures it directly.

Everything is computed from one recorded drive (arrays in, a [HeadingTrack][ipclab.heading.batch.HeadingTrack]
out), as [ipclab.heading.batch.run_heading_ekf][] does; the standstill's figures apply to the whole drive (a
live filter would use the datasheet's until the standstill ends, the first seconds, while the vehicle stands).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import ArrayLike

from ipclab.heading.batch import HeadingTrack, run_heading_ekf
from ipclab.heading.course import CourseConfig, GnssFixes
from ipclab.heading.datasheet import BMX160, ImuDatasheet
from ipclab.heading.disturbance import FieldCheck, field_disturbed
from ipclab.heading.ekf import HeadingEKFConfig
from ipclab.heading.field import CAMPUS_FIELD_NT, CAMPUS_INCLINATION_DEG
from ipclab.heading.imu import MagCalibration
from ipclab.heading.measurements import (
    HeadingInputs,
    check_imu_arrays,
    checked_heading_inputs,
    inputs_with_tilt,
)
from ipclab.heading.standstill import Standstill, measure_standstill
from ipclab.heading.tilt import TiltConfig, track_tilt

STANDSTILL_TILT_STD = math.radians(0.2)  # [rad] initial tilt after a standstill: the accelerometer bias
NO_STANDSTILL_TILT_STD = math.radians(2.0)  # [rad] initial tilt from one moving sample


@dataclass(frozen=True)
class AdaptiveHeadingConfig:
    """The parts of [run_adaptive_heading][ipclab.heading.adaptive.run_adaptive_heading] (module docstring),
    each a switch; the defaults are the filter a user gets.

    Attributes
    ----------
    datasheet : ImuDatasheet
        Noise figures before (or without) a standstill.
    standstill : bool
        Measure bias and noise on the still stretch at the start.
    tilt_filter : bool
        Gyro-propagated tilt ([ipclab.heading.tilt][]); off: the accelerometer's tilt of every sample.
    disturbance_detector : bool
        Reject readings whose field length or dip is off ([ipclab.heading.disturbance][]).
    adapt_mag_noise : bool
        Windowed innovation covariance for the magnetometer's R.
    residual_harmonics : int
        Magnetometer residual learned in the state (0, 1 or 2).
    wheel_speed_gate : bool
        A given wheel speed corrects the tilt only where the correction passes the tilt filter's gate.
    field_check : FieldCheck
        The detector's thresholds.
    ekf : HeadingEKFConfig
        Everything else of the heading EKF (gate, floor, residual prior, course gate); its noise figures are
        replaced by the datasheet's or the standstill's.
    tilt : TiltConfig
        The tilt filter's rules; its noise figures are replaced likewise.
    """

    datasheet: ImuDatasheet = BMX160
    standstill: bool = True
    tilt_filter: bool = True
    disturbance_detector: bool = True
    adapt_mag_noise: bool = True
    residual_harmonics: int = 2
    wheel_speed_gate: bool = True
    field_check: FieldCheck = field(default_factory=FieldCheck)
    ekf: HeadingEKFConfig = field(default_factory=HeadingEKFConfig)
    tilt: TiltConfig = field(default_factory=TiltConfig)

    def __post_init__(self) -> None:
        if self.residual_harmonics not in (0, 1, 2):
            raise ValueError(f"AdaptiveHeadingConfig.residual_harmonics must be 0, 1 or 2, got "
                             f"{self.residual_harmonics}")


@dataclass(frozen=True, eq=False)
class AdaptiveInputs:
    """What [adaptive_inputs][ipclab.heading.adaptive.adaptive_inputs] measured before the EKF runs.

    Attributes
    ----------
    inputs : HeadingInputs
        Per-sample tilt, heading rate (standstill bias removed), magnetometer heading and disturbance flags.
    ekf_config : HeadingEKFConfig
        The heading EKF's configuration with the measured (or datasheet) noise figures.
    standstill : Standstill or None
        What the standstill measured; None when the drive did not start still (or ``standstill`` is off).
    """

    inputs: HeadingInputs
    ekf_config: HeadingEKFConfig
    standstill: Standstill | None


def adaptive_inputs(gyro: ArrayLike, accel: ArrayLike, mag: ArrayLike | None, dt: ArrayLike,
                    speed: ArrayLike | None = None, calibration: MagCalibration | None = None,
                    config: AdaptiveHeadingConfig | None = None) -> AdaptiveInputs:
    """Measure the standstill, track the tilt, flag disturbed readings: the adaptive filter's inputs.

    Parameters
    ----------
    gyro, accel : array_like, shape (N, 3)
        Raw body rate [rad/s] and specific force [m/s^2], FLU body frame.
    mag : array_like, shape (N, 3), or None
        Raw field [uT].
    dt : float or array_like, shape (N,)
        [s] > 0.
    speed : array_like, shape (N,), optional
        Wheel speed [m/s].
    calibration : MagCalibration, optional
    config : AdaptiveHeadingConfig, optional

    Returns
    -------
    AdaptiveInputs
    """
    c = AdaptiveHeadingConfig() if config is None else config
    g, a, m, d, v = check_imu_arrays(gyro, accel, mag, dt, speed, "adaptive_inputs")
    ds = c.datasheet
    still = measure_standstill(g, a, m, d, calibration, ds) if c.standstill else None
    gyro_density = ds.gyro_noise_density if still is None else still.gyro_noise_density
    accel_density = ds.accel_noise_density if still is None else still.accel_noise_density
    mag_std = ds.mag_noise_std if still is None or math.isnan(still.mag_noise_std) else still.mag_noise_std
    if still is None:
        bias_std = ds.gyro_turn_on_bias_std
    else:  # the mean's error, and the drift over as long again
        bias_std = math.hypot(gyro_density / math.sqrt(still.duration),
                              ds.gyro_bias_random_walk * math.sqrt(still.duration))
        g = g - still.gyro_bias
    ekf_config = replace(c.ekf, gyro_noise_density=gyro_density,
                         gyro_bias_random_walk=ds.gyro_bias_random_walk, initial_bias_std=bias_std,
                         mag_noise_std=mag_std,
                         residual_harmonics=c.residual_harmonics, adapt_mag_noise=c.adapt_mag_noise)
    if c.tilt_filter:
        tc = replace(c.tilt, gyro_noise_density=gyro_density, gyro_bias_random_walk=ds.gyro_bias_random_walk,
                     accel_noise_density=accel_density, wheel_speed_gate=c.wheel_speed_gate,
                     initial_bias_std=bias_std if still is not None else c.tilt.initial_bias_std)
        start = (None, None, NO_STANDSTILL_TILT_STD) if still is None else (still.roll, still.pitch,
                                                                             STANDSTILL_TILT_STD)
        roll, pitch = track_tilt(g, a, d, v, tc, *start)
        inputs = inputs_with_tilt(g, m, d, roll, pitch, v, calibration, ekf_config.declination)
    else:
        inputs = checked_heading_inputs(g, a, m, d, v, calibration, ekf_config.declination, None)
    if c.disturbance_detector and m is not None:
        cal = MagCalibration() if calibration is None else calibration
        ref_norm, ref_dip = (CAMPUS_FIELD_NT * 1e-3, math.radians(CAMPUS_INCLINATION_DEG)) if still is None \
            else (still.field_norm, still.field_dip)
        flags = field_disturbed(cal.apply(m), inputs.roll, inputs.pitch, ref_norm, ref_dip, mag_std,
                                c.field_check)
        inputs = replace(inputs, disturbed=flags)
    return AdaptiveInputs(inputs, ekf_config, still)


def run_adaptive_heading(gyro: ArrayLike, accel: ArrayLike, mag: ArrayLike | None, dt: ArrayLike,
                         speed: ArrayLike | None = None, gnss: GnssFixes | None = None,
                         config: AdaptiveHeadingConfig | None = None,
                         calibration: MagCalibration | None = None,
                         course_config: CourseConfig | None = None,
                         prepared: AdaptiveInputs | None = None) -> HeadingTrack:
    """Filter a recorded drive with the adaptive heading EKF (module docstring).

    Parameters
    ----------
    gyro, accel : array_like, shape (N, 3)
        Raw body rate [rad/s] and specific force [m/s^2], FLU body frame.
    mag : array_like, shape (N, 3), or None
        Raw field [uT]; without it the filter needs ``gnss``.
    dt : float or array_like, shape (N,)
        [s] > 0.
    speed : array_like, shape (N,), optional
        Wheel speed [m/s]: the tilt filter's gated correction, and the GNSS chords' weights.
    gnss : GnssFixes, optional
        Fixes whose course over ground is a second heading measurement ([ipclab.heading.course][]).
    config : AdaptiveHeadingConfig, optional
    calibration : MagCalibration, optional
    course_config : CourseConfig, optional
    prepared : AdaptiveInputs, optional
        [adaptive_inputs][ipclab.heading.adaptive.adaptive_inputs] of these arrays, already computed.

    Returns
    -------
    HeadingTrack
        As [ipclab.heading.batch.run_heading_ekf][] returns it; ``track.config`` is the EKF configuration
        with the measured noise figures.
    """
    prep = adaptive_inputs(gyro, accel, mag, dt, speed, calibration, config) if prepared is None else prepared
    g = np.asarray(gyro, float)
    return run_heading_ekf(g, accel, mag, dt, speed, gnss, prep.ekf_config, calibration,
                           course_config=course_config, inputs=prep.inputs)
