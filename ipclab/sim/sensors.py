"""The simulated vehicle's own sensors: GNSS, wheel encoders, 9-axis IMU with heading EKF, and odometry.

The paper (Section III-B, Table 2) records, at 4 Hz, a u-blox ZED-F9P GNSS fix, a WitMotion HWT905 9-axis IMU
(its EKF heading is the ``wit_EKF_rpy`` of the data set and the theta_ro of Eq. 12), the WHILL's two wheel
speeds, and the WHILL's "built-in IMU-based odometry", whose future poses are the waypoint ground truth
(paper Sec. III-B; [Conventions: layout][conventions-layout]). This module models each of them from the true
vehicle state of [ipclab.control.vehicle][]:

- [GnssReceiver][ipclab.route.gnss.GnssReceiver] (in [ipclab.route.gnss][], the route stage's receiver
  model): fixes with a time-correlated (first-order Gauss-Markov) error plus white jitter, at the
  accuracy of the ZED-F9P's datasheet for the chosen correction mode (``GNSS_MODES``);
- [WheelEncoders][ipclab.sim.sensors.WheelEncoders]: each wheel's speed as the motor controller reports it
  (scale error, ripple noise, quantised to the reported resolution);
- [WheelImuOdometry][ipclab.sim.sensors.WheelImuOdometry]: speed from the encoders, yaw from the gyroscope
  zeroed at standstill, integrated into ``whill_local_position_xyz`` / ``whill_local_orientation_rpy`` (frames
  in [ipclab.dataset.layout][]), so it drifts the way dead reckoning does: in distance with the wheel scale
  error, sideways with the gyro bias;
- [SensorSuite][ipclab.sim.sensors.SensorSuite]: all of them together with [ipclab.heading.imu.Imu9Axis][] and
  [ipclab.heading.ekf.HeadingEKF][], seeded from one ``numpy.random.SeedSequence``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ipclab.control.vehicle import VehicleState
from ipclab.control.whill import WHILL_C2, WhillC2
from ipclab.heading.ekf import HeadingEKF
from ipclab.heading.field import dipole_field, earth_field_enu
from ipclab.heading.imu import STEEL_MOMENT, Imu9Axis, ImuConfig, ImuSample, fit_ellipsoid
from ipclab.heading.measurements import heading_to_wit_rpy
from ipclab.route.geodesy import wrap_angle
from ipclab.route.gnss import (
    DEFAULT_GNSS_MODE,
    GnssFix,
    GnssReceiver,
)

STANDSTILL_TIME = 2.0  # [s] the vehicle stands still before each recording (gyro zeroing, EKF settling)
IMU_RATE = 20.0  # [Hz] IMU samples the EKF and the odometry run on (the HWT905 does 0.2-200 Hz)
IMU_HEIGHT = 0.8  # [m] IMU above the ground, under the seat
MAG_CALIBRATION_READINGS = 200  # readings of the hard/soft-iron calibration done once per vehicle
# [uT] per axis: change of the hard-iron offset since that calibration (battery, motor currents, a phone on
# the seat). 0.5 uT against the 31 uT horizontal field leaves the EKF about 1 deg of heading-dependent error,
# the HWT905 datasheet's heading accuracy after calibration.
HARD_IRON_DRIFT = 0.5
STEEL_HEIGHT = 0.5  # [m] height of that moment above the ground
STEEL_RANGE = 12.0  # [m] dipoles farther than this are ignored (under 0.05 uT)


@dataclass(frozen=True)
class EncoderConfig:
    """How the WHILL reports its wheel speeds.

    Attributes
    ----------
    scale_std : float
        Per-wheel, per-recording scale error (effective tyre radius against the nominal 0.15 m: pressure,
        wear, load) [-]; 0.5 % is typical of inflated tyres.
    noise_std : float
        Speed ripple of each reading [rad/s] (hall-sensor commutation jitter at 4 Hz), chosen.
    resolution : float
        Step of the reported wheel speed [rad/s]. Assumed 0.004 km/h of rim speed (the motor speed step of
        WHILL's serial protocol, as ipclab understands it) at r = 0.15 m.
    """

    scale_std: float = 0.005  # [-]
    noise_std: float = 0.01  # [rad/s]
    resolution: float = 0.004 / 3.6 / 0.15  # [rad/s] = 0.0074 rad/s

    def __post_init__(self) -> None:
        for name in ("scale_std", "noise_std", "resolution"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"EncoderConfig.{name} must be finite and >= 0, got {value}")


class WheelEncoders:
    """Measured wheel speeds: ``round(w (1 + s) + n, resolution)`` per wheel.

    Parameters
    ----------
    rng : numpy.random.Generator
    config : EncoderConfig
    """

    def __init__(self, rng: np.random.Generator, config: EncoderConfig | None = None) -> None:
        self.config = EncoderConfig() if config is None else config
        self._rng = rng
        self.scale = 1.0 + rng.normal(0.0, self.config.scale_std, 2)  # [-] left, right

    def read(self, w_l: float, w_r: float) -> np.ndarray:
        """Measured (w_l, w_r) [rad/s], shape (2,), from the true wheel speeds [rad/s]."""
        w = np.array([w_l, w_r], dtype=np.float64)
        if not np.all(np.isfinite(w)):
            raise ValueError(f"wheel speeds must be finite, got {w}")
        w = w * self.scale + self._rng.normal(0.0, self.config.noise_std, 2)
        q = self.config.resolution
        return np.round(w / q) * q if q > 0 else w


class WheelImuOdometry:
    """Dead reckoning: encoder speed along the gyro-integrated yaw (the WHILL's "IMU-based odometry").

    Frame ([ipclab.dataset.layout][]): origin at the first pose, x forward, y left, yaw counter-clockwise from
    x. Each update integrates v = r (w_l + w_r) / 2 from the encoders along the mid-step yaw, with the yaw
    advanced by (gyro_z - zero) dt, where ``zero`` is the gyro's mean during the standstill before the start.

    Parameters
    ----------
    wheel_radius : float
        Nominal wheel radius used to turn wheel speed into distance [m].
    """

    def __init__(self, wheel_radius: float) -> None:
        self.wheel_radius = float(wheel_radius)
        self.position = np.zeros(3)  # [m] x forward, y left, z up
        self.yaw = 0.0  # [rad]
        self.gyro_zero = 0.0  # [rad/s]
        self._zero_sum, self._zero_n = 0.0, 0

    def calibrate(self, sample: ImuSample) -> None:
        """Add a standstill gyro reading to the zero-rate estimate."""
        self._zero_sum += float(sample.gyro[2])
        self._zero_n += 1
        self.gyro_zero = self._zero_sum / self._zero_n

    def update(self, wheels: np.ndarray, gyro_z: float, dt: float) -> None:
        """Integrate one IMU period: measured wheels (2,) [rad/s], gyro z [rad/s], period dt [s]."""
        v = self.wheel_radius * 0.5 * (float(wheels[0]) + float(wheels[1]))
        dyaw = (float(gyro_z) - self.gyro_zero) * dt
        mid = self.yaw + 0.5 * dyaw
        self.position[0] += v * dt * math.cos(mid)
        self.position[1] += v * dt * math.sin(mid)
        self.yaw = math.atan2(math.sin(self.yaw + dyaw), math.cos(self.yaw + dyaw))

    @property
    def rpy(self) -> np.ndarray:
        """Roll, pitch, yaw in rad, shape (3,); the campus is flat, so roll and pitch are 0."""
        return np.array([0.0, 0.0, self.yaw])


def world_to_odometry(xy: np.ndarray, heading: np.ndarray, start_xy: np.ndarray, start_heading: float
                      ) -> tuple[np.ndarray, np.ndarray]:
    """True poses in the odometry frame of a recording (what a drift-free odometry would report).

    Odometry frame ([ipclab.dataset.layout][]): origin at the start, x along the start's forward vector
    (-sin h0, cos h0), y along its left vector (-cos h0, -sin h0), yaw = heading - h0.

    Parameters
    ----------
    xy : ndarray, shape (N, 2)
        East/north positions [m].
    heading : ndarray, shape (N,)
        Headings [rad, CCW from north].
    start_xy : ndarray, shape (2,)
        Position of the first frame [m].
    start_heading : float
        Heading of the first frame [rad].

    Returns
    -------
    position : ndarray, shape (N, 2)
        (x forward, y left) in metres.
    yaw : ndarray, shape (N,)
        [rad], wrapped to [-pi, pi).
    """
    d = np.asarray(xy, dtype=np.float64) - np.asarray(start_xy, dtype=np.float64)
    s, c = math.sin(start_heading), math.cos(start_heading)
    forward = -s * d[:, 0] + c * d[:, 1]
    left = -c * d[:, 0] - s * d[:, 1]
    return np.column_stack([forward, left]), wrap_angle(np.asarray(heading, dtype=np.float64) - start_heading)


@dataclass
class SensorReadings:
    """Everything the sensors report for one 4 Hz frame.

    Attributes
    ----------
    gnss : GnssFix
    imu : list of ImuSample
        The IMU samples taken during the frame, oldest first.
    ekf_heading : float
        HeadingEKF estimate at the end of the frame [rad, CCW from north].
    ekf_rpy_deg : ndarray, shape (3,)
        ``wit_EKF_rpy``: accelerometer roll and pitch, EKF heading [deg].
    wheels : ndarray, shape (2,)
        Measured [w_l, w_r] at the end of the frame [rad/s].
    odom_position : ndarray, shape (3,)
        ``whill_local_position_xyz`` [m].
    odom_rpy : ndarray, shape (3,)
        ``whill_local_orientation_rpy`` [rad].
    """

    gnss: GnssFix
    imu: list = field(default_factory=list)
    ekf_heading: float = 0.0
    ekf_rpy_deg: np.ndarray = field(default_factory=lambda: np.zeros(3))
    wheels: np.ndarray = field(default_factory=lambda: np.zeros(2))
    odom_position: np.ndarray = field(default_factory=lambda: np.zeros(3))
    odom_rpy: np.ndarray = field(default_factory=lambda: np.zeros(3))


def steel_field(position: np.ndarray, steel_xy: np.ndarray, moment: float = STEEL_MOMENT) -> np.ndarray:
    """Disturbance field [uT, ENU] at ``position`` (3,) [m] of parked vehicles at ``steel_xy`` (K, 2) [m].

    Each is soft steel magnetised along the Earth's field, a point dipole of ``moment`` A m^2 at
    ``STEEL_HEIGHT`` ([ipclab.heading.imu.DipoleAnomaly][]): B = mu0/(4 pi) (3 (m.u) u - m) / r^3, summed.
    Passing a car at 1.5 m (2 m) bends the heading the magnetometer sees by about 17 (6) degrees.
    """
    if len(steel_xy) == 0:
        return np.zeros(3)
    centres = np.column_stack([steel_xy, np.full(len(steel_xy), STEEL_HEIGHT)])
    r = np.asarray(position, float)[None, :] - centres
    d = np.linalg.norm(r, axis=1)
    keep = (d < STEEL_RANGE) & (d > 0.3)
    if not np.any(keep):
        return np.zeros(3)
    b = earth_field_enu()
    return dipole_field(r[keep], moment * b / np.linalg.norm(b)).sum(axis=0)


class SensorSuite:
    """All the vehicle's sensors, driven by the true state at the IMU rate.

    Call [start][ipclab.sim.sensors.SensorSuite.start] once at standstill, then per 4 Hz frame
    [imu_step][ipclab.sim.sensors.SensorSuite.imu_step] for every IMU period and
    [frame][ipclab.sim.sensors.SensorSuite.frame] at the end of the frame.

    Parameters
    ----------
    to_gnss : callable (x, y) -> (lat, lon)
        East/north [m] to degrees (the world's [to_gnss][ipclab.sim.world.World.to_gnss]).
    seed : numpy.random.SeedSequence or int
        Every noise stream is spawned from it (GNSS, encoders, IMU, magnetometer calibration).
    gnss_mode : str
        Key of ``GNSS_MODES``.
    imu_config : ImuConfig, optional
    encoder_config : EncoderConfig, optional
    params : WhillC2
        The vehicle (nominal wheel radius for the odometry).
    """

    def __init__(self, to_gnss, seed: np.random.SeedSequence | int = 0, gnss_mode: str = DEFAULT_GNSS_MODE,
                 imu_config: ImuConfig | None = None, encoder_config: EncoderConfig | None = None,
                 params: WhillC2 = WHILL_C2) -> None:
        seq = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(int(seed))
        gnss_seq, enc_seq, imu_seq, cal_seq = seq.spawn(4)
        self.params = params
        self.gnss = GnssReceiver(to_gnss, np.random.default_rng(gnss_seq), gnss_mode)
        self.encoders = WheelEncoders(np.random.default_rng(enc_seq), encoder_config)
        config = ImuConfig() if imu_config is None else imu_config
        cal_rng = np.random.default_rng(cal_seq)
        self.calibration = self._calibrate_magnetometer(config, cal_rng)
        drift = cal_rng.normal(0.0, HARD_IRON_DRIFT, 3)
        config = replace(config, hard_iron=tuple(float(v) for v in np.add(config.hard_iron, drift)))
        self.imu = Imu9Axis(config, seed=int(imu_seq.generate_state(1)[0]))
        self.ekf = HeadingEKF(calibration=self.calibration)
        self.odometry = WheelImuOdometry(params.wheel_radius)
        self.wheels = np.zeros(2)
        self._samples: list[ImuSample] = []
        self._since_gnss = 0.0

    @staticmethod
    def _calibrate_magnetometer(config: ImuConfig, rng: np.random.Generator):
        """Hard/soft-iron calibration from a tumble of the IMU on the vehicle
        ([fit_ellipsoid][ipclab.heading.imu.fit_ellipsoid]).

        Done once, away from steel, so it is good to the magnetometer noise; by the recording the hard iron
        has moved by ``HARD_IRON_DRIFT``, which the EKF cannot see.
        """
        n = MAG_CALIBRATION_READINGS
        heading = rng.uniform(-math.pi, math.pi, n)
        roll = rng.uniform(-math.pi / 2, math.pi / 2, n)
        pitch = rng.uniform(-math.pi / 3, math.pi / 3, n)
        tumble = Imu9Axis(config, seed=int(rng.integers(2**31)))
        return fit_ellipsoid(tumble.magnetometer(heading, roll, pitch))

    def start(self, state: VehicleState, steel_xy: np.ndarray | None = None) -> None:
        """Stand still for ``STANDSTILL_TIME``: zero the odometry gyro and let the EKF settle.

        Parameters
        ----------
        state : VehicleState
            The (still) starting state.
        steel_xy : ndarray, shape (K, 2), optional
            Parked vehicles near the start [m], for the magnetic disturbance.
        """
        dt = 1.0 / IMU_RATE
        disturbance = self._disturbance(state, steel_xy)
        for _ in range(round(STANDSTILL_TIME * IMU_RATE)):
            sample = self.imu.read(state.heading, 0.0, dt, disturbance=disturbance)
            self.odometry.calibrate(sample)
            self.ekf.step(sample, dt, speed=0.0)
        self._samples = [sample]  # frame 0 reports the last standstill reading
        self.wheels = self.encoders.read(state.w_l, state.w_r)

    @staticmethod
    def _disturbance(state: VehicleState, steel_xy: np.ndarray | None) -> np.ndarray | None:
        if steel_xy is None or len(steel_xy) == 0:
            return None
        return steel_field(np.array([state.x, state.y, IMU_HEIGHT]), np.asarray(steel_xy, float))

    def imu_step(self, before: VehicleState, after: VehicleState, dt: float,
                 steel_xy: np.ndarray | None = None) -> ImuSample:
        """Read IMU and encoders for one IMU period from ``before`` to ``after`` and update EKF and odometry.

        Returns
        -------
        ImuSample
            The reading at the end of the period.
        """
        yaw_rate = float(wrap_angle(after.heading - before.heading)) / dt
        sample = self.imu.read(after.heading, yaw_rate, dt, forward_accel=(after.v - before.v) / dt,
                               speed=after.v, disturbance=self._disturbance(after, steel_xy))
        self.wheels = self.encoders.read(after.w_l, after.w_r)
        speed = self.params.wheel_radius * 0.5 * float(self.wheels.sum())
        self.ekf.step(sample, dt, speed=speed)
        self.odometry.update(self.wheels, float(sample.gyro[2]), dt)
        self._samples.append(sample)
        self._since_gnss += dt
        return sample

    def frame(self, state: VehicleState) -> SensorReadings:
        """The readings at the end of a frame; starts collecting the next frame's IMU samples."""
        fix = self.gnss.read(state.x, state.y, self._since_gnss)
        self._since_gnss = 0.0
        samples, self._samples = self._samples, []
        return SensorReadings(
            gnss=fix, imu=samples, ekf_heading=self.ekf.heading,
            ekf_rpy_deg=heading_to_wit_rpy(self.ekf.roll, self.ekf.pitch, self.ekf.heading),
            wheels=self.wheels.copy(), odom_position=self.odometry.position.copy(),
            odom_rpy=self.odometry.rpy)
