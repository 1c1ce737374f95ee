"""The simulated campus drive the heading filters are judged on: truth, raw IMU readings and GNSS fixes.

The paper (Section III-A, after Eq. 12) takes the bearing theta_ro of Eq. 12 from an EKF on a 9-axis IMU.
[simulate_imu_trace][ipclab.heading.trace.simulate_imu_trace] drives the WHILL model of
[ipclab.control.vehicle][] along a scripted 5-minute route (straights, corners, a loop, a U-turn, slopes) past
steel structures, reads the simulated HWT905 of [ipclab.heading.imu][] at 50 Hz and the ZED-F9P of
[ipclab.route.gnss][] at 4 Hz, in a [HeadingWorld][ipclab.heading.trace.HeadingWorld]: the sensors' noise, the
structures, and what changed in the magnetometer's distortion since its calibration. Two worlds are defined:

- ``MATCHED_WORLD``: everything as the filter's defaults assume (the HWT905 model of [ipclab.heading.imu][],
  two structures 1.5 m beside the path, a calibration that is still right);
- ``MISSPECIFIED_WORLD``: gyro, accelerometer and magnetometer noise twice what the filter assumes, the
  structures 1.0 m beside the path and a third one, and a soft iron that changed after the calibration (a
  steel part mounted near the sensor) and leaves a heading error of up to 1.46 deg (1.5 deg to first order),
  two cycles per turn.

[ipclab.heading.evaluation][] runs every heading method on such a drive. Frames as in [ipclab.heading.imu][]:
world ENU (x east, y north, z up), heading counter-clockwise from north.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from ipclab.control.vehicle import VehicleState, step
from ipclab.heading.course import GnssFixes
from ipclab.heading.imu import (
    STEEL_MOMENT,
    DipoleAnomaly,
    Imu9Axis,
    ImuConfig,
    ImuSample,
    MagCalibration,
    fit_ellipsoid,
)
from ipclab.route.geodesy import wrap_angle
from ipclab.route.gnss import DEFAULT_GNSS_MODE, GnssReceiver

TRACE_IMU_HEIGHT = 0.6  # [m] height of the IMU above the ground and of the structures' dipoles, chosen
RAMP_TIME = 1.5  # [s] every segment's commands and terrain tilt blend linearly from the previous ones
CAMPUS_TRACE_START_HEADING = math.radians(150.0)  # [rad] facing south-south-west: turns cross +-180 deg
# Segments (duration [s], steering, throttle, pitch [deg], roll [deg]): straights, 90 and 120 deg corners, a
# slope up and down, a cross slope, a full loop and a U-turn; about 300 s at the WHILL's 1.25 m/s.
CAMPUS_TRACE_SCRIPT = (
    (5.0, 0.0, 0.0, 0.0, 0.0),  # standing still after power-on
    (40.0, 0.0, 1.0, 0.0, 0.0),  # straight
    (6.3, 0.25, 1.0, 0.0, 0.0),  # left 90 deg
    (30.0, 0.0, 1.0, -3.0, 0.0),  # up a 3 deg slope (nose up = negative pitch about y-left)
    (25.0, 0.0, 1.0, 0.0, 0.0),
    (8.4, -0.25, 1.0, 0.0, 0.0),  # right 120 deg
    (20.0, 0.0, 1.0, 0.0, 2.5),  # cross slope
    (31.4, 0.2, 1.0, 0.0, 0.0),  # a full loop to the left
    (25.0, 0.0, 1.0, 0.0, 0.0),
    (12.6, -0.25, 1.0, 0.0, 0.0),  # U-turn to the right
    (40.0, 0.0, 1.0, 3.0, 0.0),  # down a 3 deg slope
    (6.3, 0.25, 1.0, 0.0, 0.0),  # left 90 deg
    (45.0, 0.0, 1.0, 0.0, 0.0),
    (5.0, 0.0, 0.0, 0.0, 0.0),  # stop
)
# (time [s], lateral offset [m], positive = left of the path): the two steel structures passed.
CAMPUS_TRACE_DISTURBANCES = ((70.0, 1.5), (180.0, -1.5))
CALIBRATION_READINGS = 200  # raw readings of the calibration tumble before the drive

# A segment script: rows of (duration [s], steering [-], throttle [-], pitch [deg], roll [deg]).
Script = Sequence[Sequence[float]]


def scripted_controls(t: np.ndarray | Sequence[float] | float, script: Script = CAMPUS_TRACE_SCRIPT,
                      ramp: float = RAMP_TIME) -> np.ndarray:
    """Steering, throttle, pitch and roll of a segment script at times ``t``, blended over ``ramp`` seconds.

    Each segment's values are reached linearly ``ramp`` seconds (or the segment's duration, if shorter) after
    it starts, from the previous segment's values; the first segment starts from its own values.

    Parameters
    ----------
    t : ndarray, shape (N,)
        Times [s] from the start; past the script's end the last segment holds.
    script : sequence of (duration, steering, throttle, pitch_deg, roll_deg), shape (S, 5)
        Durations [s] > 0, steering [-1, 1] (positive left), throttle [0, 1], pitch and roll [deg].
    ramp : float
        [s] blend time at the start of each segment.

    Returns
    -------
    ndarray, shape (N, 4)
        steering [-], throttle [-], pitch [rad], roll [rad].
    """
    seg = np.asarray(script, float)
    if seg.ndim != 2 or seg.shape[1] != 5 or len(seg) == 0 or np.any(seg[:, 0] <= 0):
        raise ValueError(f"script must be rows of (duration > 0, steering, throttle, pitch, roll), got {seg}")
    if not (np.all(np.isfinite(seg)) and math.isfinite(ramp) and ramp >= 0):
        raise ValueError(f"script values must be finite and ramp finite and >= 0 s, got ramp={ramp}")
    starts = np.concatenate([[0.0], np.cumsum(seg[:, 0])[:-1]])
    values = seg[:, 1:].copy()
    values[:, 2:] = np.radians(values[:, 2:])
    knots_t = np.stack([starts, starts + np.minimum(ramp, seg[:, 0])], axis=1).ravel()
    knots_v = np.repeat(np.vstack([values[:1], values]), 2, axis=0)[1:-1]
    return np.stack([np.interp(t, knots_t, knots_v[:, k]) for k in range(4)], axis=1)


GNSS_RATE = 4.0  # [Hz] the rate the paper's data set records its ZED-F9P fixes at (Section III-B)
_IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


@dataclass(frozen=True)
class HeadingWorld:
    """What a simulated drive does to the heading sensors.

    Attributes
    ----------
    name : str
        For tables and plots.
    imu : ImuConfig
        The simulated IMU's noise and distortion.
    disturbances : tuple of (time [s], lateral offset [m])
        Steel structures, each placed beside the path where the vehicle is at that time (offset positive to
        the left), at the IMU's height.
    steel_moment : float
        [A m^2] induced moment of each structure ([ipclab.heading.imu.DipoleAnomaly.steel_structure][]).
    soft_iron_change : tuple of tuples, shape (3, 3)
        Extra soft iron ``I + E`` that appears after the calibration tumble
        ([ipclab.heading.imu.Imu9Axis.change_distortion][]); identity = the calibration still holds.
    gnss_mode : str or None
        Correction mode of the simulated receiver (a key of ``ipclab.route.gnss.GNSS_MODES``); None = no GNSS.
    gnss_rate : float
        [Hz] fix rate.
    """

    name: str = "matched"
    imu: ImuConfig = field(default_factory=ImuConfig)
    disturbances: tuple[tuple[float, float], ...] = CAMPUS_TRACE_DISTURBANCES
    steel_moment: float = STEEL_MOMENT
    soft_iron_change: tuple[tuple[float, float, float], ...] = _IDENTITY
    gnss_mode: str | None = DEFAULT_GNSS_MODE
    gnss_rate: float = GNSS_RATE

    def __post_init__(self) -> None:
        d = np.asarray(self.disturbances, float).reshape(-1, 2) if self.disturbances else np.zeros((0, 2))
        if not np.all(np.isfinite(d)):
            raise ValueError(f"HeadingWorld.disturbances must be finite (time, offset) pairs, got {d}")
        e = np.asarray(self.soft_iron_change, float)
        if e.shape != (3, 3) or not np.all(np.isfinite(e)) or np.linalg.det(e) <= 0:
            raise ValueError(f"HeadingWorld.soft_iron_change must be a 3x3 matrix with det > 0, got {e}")
        if not (math.isfinite(self.steel_moment) and self.steel_moment >= 0):
            raise ValueError(f"HeadingWorld.steel_moment must be finite and >= 0, got {self.steel_moment}")
        if not (math.isfinite(self.gnss_rate) and self.gnss_rate > 0):
            raise ValueError(f"HeadingWorld.gnss_rate must be finite and > 0 Hz, got {self.gnss_rate}")


def soft_iron_bar(amplitude: float, direction: float) -> tuple[tuple[float, float, float], ...]:
    """Soft iron ``I + k d d^T`` of a steel bar along the horizontal direction d (angle [rad] left of
    forward) that turns the heading by ``amplitude`` [rad] at most (to first order), two cycles per turn.

    A rank-one ``E = k d d^T`` gives the residual ``a2 = -k cos(a) sin(a)``, ``b2 = -k cos(2 a) / 2``
    ([ipclab.heading.residual][]), of amplitude ``k / 2``; so ``k = 2 amplitude``. Exactly, a field at angle
    theta from d turns by ``atan((1 + k) tan(theta)) - theta``, at most ``2 atan(sqrt(1 + k)) - pi / 2``
    (1.46 deg for 1.5 deg).

    Returns
    -------
    tuple of tuples, shape (3, 3)
    """
    if not (math.isfinite(amplitude) and math.isfinite(direction) and amplitude > -0.5):
        raise ValueError(f"soft_iron_bar needs a finite amplitude > -0.5 rad and direction, got {amplitude}, "
                         f"{direction}")
    c, s, k = math.cos(direction), math.sin(direction), 2.0 * amplitude
    return ((1.0 + k * c * c, k * c * s, 0.0), (k * c * s, 1.0 + k * s * s, 0.0), (0.0, 0.0, 1.0))


MATCHED_WORLD = HeadingWorld()
# The world the filter is not told about (settings chosen before any filter was run on it):
_NOMINAL = ImuConfig()
MISSPECIFIED_NOISE_FACTOR = 2.0  # gyro, accelerometer and magnetometer white noise x2
MISSPECIFIED_WORLD = HeadingWorld(
    name="mis-specified",
    imu=replace(_NOMINAL, gyro_noise_density=MISSPECIFIED_NOISE_FACTOR * _NOMINAL.gyro_noise_density,
                accel_noise_density=MISSPECIFIED_NOISE_FACTOR * _NOMINAL.accel_noise_density,
                mag_noise_std=MISSPECIFIED_NOISE_FACTOR * _NOMINAL.mag_noise_std),
    disturbances=((70.0, 1.0), (180.0, -1.0), (270.0, 1.0)),  # 1.0 m instead of 1.5 m, and a third
    soft_iron_change=soft_iron_bar(math.radians(1.5), math.radians(30.0)),  # up to 1.46 deg of residual
)


# Ranges of draw_world's mis-specifications (fixed before any filter was run on a drawn world):
DRAWN_NOISE_SCALE = (1.5, 3.0)  # [-] gyro, accelerometer and magnetometer white noise x this
DRAWN_STRUCTURES = (2, 4)  # number of steel structures passed, inclusive
DRAWN_STRUCTURE_OFFSET = (0.8, 1.5)  # [m] their distance beside the path, either side
DRAWN_STRUCTURE_GAP = 15.0  # [s] at least this far apart along the drive, and from its start and end
DRAWN_SOFT_IRON = (0.5, 2.0)  # [deg] amplitude of a soft-iron bar appearing after the calibration
DRAWN_TILT = (0.5, 2.0)  # [deg] the magnetometer tilted against the accelerometer after the calibration


def tilt_rotation(angle: float, azimuth: float) -> tuple[tuple[float, float, float], ...]:
    """Rotation by ``angle`` [rad] about the horizontal body axis at ``azimuth`` [rad] left of forward.

    As a world's ``soft_iron_change`` it turns the field before the magnetometer reads it: a magnetometer
    tilted against the accelerometer (a board mounted askew after the calibration), which the calibration
    cannot see and the tilt compensation then levels with the wrong tilt. Rodrigues' formula
    ``R = I + sin(a) K + (1 - cos(a)) K^2``, K the cross-product matrix of the unit axis.

    Returns
    -------
    tuple of tuples, shape (3, 3)
    """
    if not (math.isfinite(angle) and math.isfinite(azimuth)):
        raise ValueError(f"tilt_rotation needs a finite angle and azimuth, got {angle}, {azimuth}")
    ux, uy = math.cos(azimuth), math.sin(azimuth)
    k = np.array([[0.0, 0.0, uy], [0.0, 0.0, -ux], [-uy, ux, 0.0]])
    r = np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * (k @ k)
    return tuple(tuple(float(v) for v in row) for row in r)


def draw_world(seed: int, duration: float = 300.0) -> HeadingWorld:
    """A world the filter was not told about, drawn by a seeded generator of mis-specifications.

    Uniformly within the ``DRAWN_*`` ranges: a white-noise scale (gyro, accelerometer, magnetometer), the
    number of steel structures, their times along the drive (at least ``DRAWN_STRUCTURE_GAP`` apart) and
    their distances beside the path (either side), a soft-iron bar
    ([soft_iron_bar][ipclab.heading.trace.soft_iron_bar]) of random amplitude and direction, and a tilt of
    the magnetometer against the accelerometer ([tilt_rotation][ipclab.heading.trace.tilt_rotation]) about a
    random horizontal axis; both distortions appear after the calibration tumble. Same seed, same world.

    Parameters
    ----------
    seed : int
    duration : float
        [s] the drive the structures are placed along.

    Returns
    -------
    HeadingWorld
        Named ``drawn-<seed>``.
    """
    rng = np.random.default_rng([seed, 30])
    scale = float(rng.uniform(*DRAWN_NOISE_SCALE))
    count = int(rng.integers(DRAWN_STRUCTURES[0], DRAWN_STRUCTURES[1] + 1))
    while True:
        times = np.sort(rng.uniform(DRAWN_STRUCTURE_GAP, duration - DRAWN_STRUCTURE_GAP, count))
        if count < 2 or np.diff(times).min() >= DRAWN_STRUCTURE_GAP:
            break
    offsets = rng.uniform(*DRAWN_STRUCTURE_OFFSET, count) * rng.choice([-1.0, 1.0], count)
    bar = soft_iron_bar(math.radians(rng.uniform(*DRAWN_SOFT_IRON)), rng.uniform(0.0, math.pi))
    tilt = tilt_rotation(math.radians(rng.uniform(*DRAWN_TILT)), rng.uniform(-math.pi, math.pi))
    imu = replace(_NOMINAL, gyro_noise_density=scale * _NOMINAL.gyro_noise_density,
                  accel_noise_density=scale * _NOMINAL.accel_noise_density,
                  mag_noise_std=scale * _NOMINAL.mag_noise_std)
    change = np.asarray(tilt) @ np.asarray(bar)
    return HeadingWorld(name=f"drawn-{seed}", imu=imu,
                        disturbances=tuple((float(t), float(o)) for t, o in zip(times, offsets)),
                        soft_iron_change=tuple(tuple(float(v) for v in row) for row in change))


@dataclass(frozen=True, eq=False)
class ImuTrace:
    """Truth and raw sensor readings of a simulated drive, one row per IMU sample.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times [s]; the first is ``dt``.
    dt : float
        IMU period [s].
    heading, yaw_rate, speed, roll, pitch : ndarray, shape (N,)
        True values [rad, rad/s, m/s, rad, rad].
    position : ndarray, shape (N, 2)
        East, north [m].
    disturbance : ndarray, shape (N, 3)
        Field of the structures at the IMU [uT], ENU.
    gyro, accel, mag : ndarray, shape (N, 3)
        Raw readings (rad/s, m/s^2, uT).
    gyro_bias : ndarray, shape (N, 3)
        True gyro bias at each sample [rad/s].
    anomalies : tuple of DipoleAnomaly
    calibration : MagCalibration
        Estimated by [ipclab.heading.imu.fit_ellipsoid][] from a tumble before the drive.
    true_calibration : MagCalibration
        The exact inverse of the IMU's distortion during the drive.
    world : HeadingWorld
        The settings the drive was simulated with; ``world.imu`` is the IMU's configuration.
    gnss : GnssFixes or None
        Simulated fixes (east, north [m] with the receiver's error), on the IMU's clock.
    """

    t: np.ndarray
    dt: float
    heading: np.ndarray
    yaw_rate: np.ndarray
    speed: np.ndarray
    roll: np.ndarray
    pitch: np.ndarray
    position: np.ndarray
    disturbance: np.ndarray
    gyro: np.ndarray
    accel: np.ndarray
    mag: np.ndarray
    gyro_bias: np.ndarray
    anomalies: tuple[DipoleAnomaly, ...]
    calibration: MagCalibration
    true_calibration: MagCalibration
    world: HeadingWorld = MATCHED_WORLD
    gnss: GnssFixes | None = None

    @property
    def imu_config(self) -> ImuConfig:
        """The IMU settings the drive was simulated with."""
        return self.world.imu

    @property
    def rate(self) -> float:
        """IMU rate [Hz]."""
        return 1.0 / self.dt

    def sample(self, k: int) -> ImuSample:
        """The k-th reading as an [ipclab.heading.imu.ImuSample][] (gyro [rad/s], accel [m/s^2], mag [uT])."""
        return ImuSample(float(self.t[k]), self.gyro[k], self.accel[k], self.mag[k])


def simulate_imu_trace(seed: int = 0, duration: float = 300.0, rate: float = 50.0,
                       config: ImuConfig | None = None, script: Script = CAMPUS_TRACE_SCRIPT,
                       disturbances: Sequence[tuple[float, float]] | None = None,
                       start_heading: float = CAMPUS_TRACE_START_HEADING,
                       world: HeadingWorld | None = None) -> ImuTrace:
    """Drive the WHILL ([ipclab.control.vehicle.step][]) through a segment script and read the IMU and GNSS
    along it.

    The terrain only tilts the IMU (the vehicle model is planar). Each disturbance is a
    [ipclab.heading.imu.DipoleAnomaly.steel_structure][] placed ``offset`` metres beside the path where the
    vehicle is at that time, at the IMU's height; the calibration comes from a tumble of
    ``CALIBRATION_READINGS`` random orientations before the drive, after which the world's soft-iron change
    applies. GNSS fixes are the true position plus the error of an [ipclab.route.gnss.GnssReceiver][] at the
    world's rate. Deterministic by ``seed`` (the IMU readings of a world do not depend on its GNSS).

    Parameters
    ----------
    seed : int
    duration : float
        [s] > 0.
    rate : float
        IMU rate [Hz] > 0.
    config : ImuConfig, optional
        Replaces the world's IMU settings.
    script : sequence of (duration, steering, throttle, pitch_deg, roll_deg), shape (S, 5)
        See [scripted_controls][ipclab.heading.trace.scripted_controls].
    disturbances : sequence of (time [s], lateral offset [m]), shape (D, 2), optional
        Replaces the world's; times outside ``(0, duration]`` are skipped.
    start_heading : float
        [rad], counter-clockwise from north.
    world : HeadingWorld, optional
        Default ``MATCHED_WORLD``.

    Returns
    -------
    ImuTrace
        N = ``round(duration * rate)`` samples.
    """
    if not (math.isfinite(duration) and duration > 0 and math.isfinite(rate) and rate > 0):
        raise ValueError(f"duration and rate must be finite and > 0, got duration={duration}, rate={rate}")
    w = MATCHED_WORLD if world is None else world
    if config is not None:
        w = replace(w, imu=config)
    if disturbances is not None:
        w = replace(w, disturbances=tuple(tuple(float(v) for v in d) for d in disturbances))
    dt = 1.0 / rate
    n = int(round(duration * rate))
    if n < 1:
        raise ValueError(f"duration * rate must give at least one sample, got {duration} s at {rate} Hz")
    t = dt * np.arange(1, n + 1)
    ctrl = scripted_controls(t - dt, script)  # the command held over each step
    tilt = scripted_controls(t, script)[:, 2:]
    state = VehicleState(heading=start_heading)
    pose = np.empty((n + 1, 4))  # x, y, heading, speed
    pose[0] = state.x, state.y, state.heading, state.v
    for k in range(n):
        state = step(state, ctrl[k, 0], ctrl[k, 1], dt)
        pose[k + 1] = state.x, state.y, state.heading, state.v
    yaw_rate = wrap_angle(np.diff(pose[:, 2])) / dt
    speed_mid = (pose[1:, 3] + pose[:-1, 3]) / 2.0
    accel_fwd = np.diff(pose[:, 3]) / dt
    heading, position = pose[1:, 2], pose[1:, :2]

    anomalies = []
    for time_d, offset in w.disturbances:
        if 0.0 < time_d <= t[-1]:
            k = int(np.searchsorted(t, time_d))
            h = heading[k]
            where = position[k] + offset * np.array([-math.cos(h), -math.sin(h)])  # left of forward
            anomalies.append(DipoleAnomaly.steel_structure(np.append(where, TRACE_IMU_HEIGHT),
                                                           w.steel_moment))
    points = np.column_stack([position, np.full(n, TRACE_IMU_HEIGHT)])
    dist = sum((a.field(points) for a in anomalies), np.zeros((n, 3)))

    imu = Imu9Axis(w.imu, seed)
    rng = np.random.default_rng([seed, 1])
    m = CALIBRATION_READINGS
    tumble = imu.magnetometer(rng.uniform(-np.pi, np.pi, m), *rng.uniform(-1.3, 1.3, (2, m)))
    calibration = fit_ellipsoid(tumble, imu.config.field_nt * 1e-3)
    if w.soft_iron_change != _IDENTITY:
        imu.change_distortion(soft_iron=w.soft_iron_change)
    readings, bias = np.empty((3, n, 3)), np.empty((n, 3))
    for k in range(n):
        s = imu.read(heading[k], yaw_rate[k], dt, roll=tilt[k, 1], pitch=tilt[k, 0],
                     forward_accel=accel_fwd[k], disturbance=dist[k], speed=speed_mid[k])
        readings[:, k] = s.gyro, s.accel, s.mag
        bias[k] = imu.gyro_bias
    gnss = None if w.gnss_mode is None else _gnss_fixes(t[-1], pose, dt, w, seed)
    return ImuTrace(t, dt, heading, yaw_rate, pose[1:, 3], tilt[:, 1], tilt[:, 0], position, dist, *readings,
                    bias, tuple(anomalies), calibration, imu.true_calibration, w, gnss)


def _gnss_fixes(end: float, pose: np.ndarray, dt: float, world: HeadingWorld, seed: int) -> GnssFixes | None:
    """Fixes at ``world.gnss_rate`` from the start to ``end``: true position (interpolated) plus error."""
    period = 1.0 / world.gnss_rate
    times = period * np.arange(1, int(math.floor(end / period + 1e-9)) + 1)
    if len(times) == 0:
        return None
    tp = dt * np.arange(len(pose))
    east, north = np.interp(times, tp, pose[:, 0]), np.interp(times, tp, pose[:, 1])
    receiver = GnssReceiver(lambda x, y: (0.0, 0.0), np.random.default_rng([seed, 2]), world.gnss_mode)
    errors = np.array([receiver.read(float(e), float(n_), period).error for e, n_ in zip(east, north)])
    return GnssFixes(times, np.column_stack([east, north]) + errors)
