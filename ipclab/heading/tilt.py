"""Roll and pitch that a turn does not bend: the gyro's tilt, corrected by the accelerometer where it can be.

The magnetometer heading of [ipclab.heading.measurements][] levels the field with the tilt of the specific
force, which is gravity only when the vehicle does not accelerate. In a turn the accelerometer also reads the
centripetal acceleration ``v w_z`` (0.31 m/s^2 in a WHILL corner at 1.25 m/s, a 1.8 deg roll error), and the
tilt compensation turns a roll error ``d phi`` into a heading error of up to ``tan(I) d phi`` (I the dip,
48.7 deg at the campus): about 2 deg in every corner, for an IMU without wheel speed.

[TiltFilter][ipclab.heading.tilt.TiltFilter] is the usual answer of attitude estimation (the gyro's
integration, corrected by the accelerometer's gravity direction where that is gravity, e.g. Sabatini,
"Kalman-filter-based orientation determination using inertial/magnetic sensors: observability analysis and
performance evaluation", Sensors 11(10), 2011, whose filter also adapts to external acceleration): per axis a
two-state Kalman filter of the angle and the gyro's residual bias,

```text
predict   phi'   = w_x + tan(theta) (w_y sin(phi) + w_z cos(phi)) - b_x      (Z-Y-X Euler kinematics)
          theta' = w_y cos(phi) - w_z sin(phi) - b_y,   b' = 0 (random walk)
update    z = atan2(f_y, f_z) (roll), atan2(-f_x, |f_yz|) (pitch),   R = (N_a^2 / dt) / g^2 + floor^2
```

with two rules for when the accelerometer is *not* gravity:

- **turning** (IMU only): while ``v_max |w_z|`` could exceed ``turn_acceleration`` (v_max the WHILL C2's
  6 km/h top speed of [ipclab.control.whill][]) the accelerometer is not used: a centripetal acceleration is
  a bias for the whole turn, which no white-noise R describes; the gyro carries the tilt through it (a bias
  left after the standstill of 0.005 deg/s moves it 0.15 deg in a 30-s loop);
- **accelerating**: an update whose normalised innovation squared passes the chi-square ``gate`` is thrown
  out (starting and stopping, a bump); after ``max_rejected_time`` of rejections the angle re-starts from the
  accelerometer.

With the wheel speed v ([ipclab.heading.measurements.heading_inputs][] does the same), the vehicle's own
acceleration ``[dv/dt, v w_z, 0]`` is taken off the specific force first, and the turning rule is dropped, but
only for an update that passes the gate: when the wheel's model is off (slip, a wrong wheel radius, a lag)
the update falls back to the rule without it, so the wheel speed can add consistent measurements, never force
in an inconsistent one (``wheel_speed_gate``; off, the corrected specific force is trusted as it is).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ipclab.control.whill import WHILL_C2
from ipclab.heading.datasheet import BMX160
from ipclab.heading.imu import STANDARD_GRAVITY
from ipclab.heading.measurements import CHI2_1DOF_99

WHILL_TOP_SPEED = WHILL_C2.max_wheel_speed * WHILL_C2.wheel_radius  # [m/s] 6 km/h, the C2's hardware limit


@dataclass(frozen=True)
class TiltConfig:
    """Noise model and rules of [TiltFilter][ipclab.heading.tilt.TiltFilter] (defaults: the BMX160 datasheet
    of [ipclab.heading.datasheet][]; [ipclab.heading.adaptive][] replaces the noise by the standstill's).

    Attributes
    ----------
    gyro_noise_density : float
        [rad/s/sqrt(Hz)].
    gyro_bias_random_walk : float
        [rad/s/sqrt(s)].
    initial_bias_std : float
        [rad/s] prior standard deviation of each residual bias (after the standstill's bias is removed).
    accel_noise_density : float
        [m/s^2/sqrt(Hz)].
    tilt_floor : float
        [rad] per-sample tilt error the accelerometer's white noise does not explain (vibration).
    top_speed : float
        [m/s] the vehicle's top speed, for the turning rule.
    turn_acceleration : float
        [m/s^2] centripetal acceleration ``top_speed |w_z|`` above which the accelerometer is not used
        (0.05 m/s^2 tilts the specific force by 0.3 deg).
    gate : float
        NIS threshold (chi-square, 1 degree of freedom) of each axis's update.
    max_rejected_time : float
        [s] after this long with every update gated out, the angle re-starts from the accelerometer.
    wheel_speed_gate : bool
        With a wheel speed: the corrected update must pass the gate, else the IMU-only rule applies.
    """

    gyro_noise_density: float = BMX160.gyro_noise_density
    gyro_bias_random_walk: float = BMX160.gyro_bias_random_walk
    initial_bias_std: float = math.radians(0.05)  # [rad/s] a 1-s standstill of the datasheet's part: 0.007
    accel_noise_density: float = BMX160.accel_noise_density
    tilt_floor: float = math.radians(0.02)  # [rad] chosen: a tenth of a per-sample accelerometer tilt's noise
    top_speed: float = WHILL_TOP_SPEED
    turn_acceleration: float = 0.05  # [m/s^2] 0.3 deg of tilt, 0.3 deg of heading at most
    gate: float = CHI2_1DOF_99
    max_rejected_time: float = 5.0  # [s] a start from standstill accelerates for about 2 s
    wheel_speed_gate: bool = True

    def __post_init__(self) -> None:
        for name in ("gyro_noise_density", "gyro_bias_random_walk", "initial_bias_std", "accel_noise_density",
                     "tilt_floor", "top_speed", "turn_acceleration", "max_rejected_time"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"TiltConfig.{name} must be finite and >= 0, got {v}")
        if not self.gate > 0:
            raise ValueError(f"TiltConfig.gate must be > 0, got {self.gate}")


class TiltFilter:
    """Roll and pitch from the gyro, corrected by the accelerometer (module docstring), one
    [step][ipclab.heading.tilt.TiltFilter.step] per IMU sample.

    Parameters
    ----------
    config : TiltConfig, optional
    roll, pitch : float
        [rad] initial tilt (the standstill's).
    initial_std : float
        [rad] its standard deviation.

    Attributes
    ----------
    roll, pitch : float
        [rad].
    bias : tuple of float
        [rad/s] residual gyro bias about body x and y.
    used : int
        Accelerometer updates accepted so far (both axes).
    """

    def __init__(self, config: TiltConfig | None = None, roll: float = 0.0, pitch: float = 0.0,
                 initial_std: float = math.radians(1.0)) -> None:
        self.config = TiltConfig() if config is None else config
        c = self.config
        b0 = c.initial_bias_std**2
        # per axis: angle, bias, covariance (p_aa, p_ab, p_bb)
        self._x = [[float(roll), 0.0], [float(pitch), 0.0]]
        self._p = [[initial_std**2, 0.0, b0], [initial_std**2, 0.0, b0]]
        self._rejected_for = 0.0
        self._last_speed: float | None = None
        self.used = 0

    @property
    def roll(self) -> float:
        """Roll phi [rad]."""
        return self._x[0][0]

    @property
    def pitch(self) -> float:
        """Pitch theta [rad]."""
        return self._x[1][0]

    @property
    def bias(self) -> tuple[float, float]:
        """Residual gyro bias about body x and y [rad/s]."""
        return self._x[0][1], self._x[1][1]

    def step(self, gyro: tuple[float, float, float], accel: tuple[float, float, float], dt: float,
             speed: float | None = None) -> tuple[float, float]:
        """Predict over ``dt`` with the body rates, then update with the accelerometer if the rules allow.

        Parameters
        ----------
        gyro : (w_x, w_y, w_z)
            Body rate [rad/s], the standstill's bias removed.
        accel : (f_x, f_y, f_z)
            Specific force [m/s^2].
        dt : float
            [s] > 0.
        speed : float, optional
            Forward wheel speed [m/s].

        Returns
        -------
        roll, pitch : float
            [rad].
        """
        c = self.config
        (phi, bx), (theta, by) = self._x
        wx, wy, wz = gyro[0] - bx, gyro[1] - by, gyro[2]
        sr, cr = math.sin(phi), math.cos(phi)
        phi += (wx + math.tan(theta) * (wy * sr + wz * cr)) * dt
        theta += (wy * cr - wz * sr) * dt
        self._x[0][0], self._x[1][0] = phi, theta
        qg, qb = c.gyro_noise_density**2 * dt, c.gyro_bias_random_walk**2 * dt
        for p in self._p:
            paa, pab, pbb = p
            p[0] = paa - 2.0 * dt * pab + dt * dt * pbb + qg
            p[1] = pab - dt * pbb
            p[2] = pbb + qb
        r = c.accel_noise_density**2 / dt / STANDARD_GRAVITY**2 + c.tilt_floor**2
        fx, fy, fz = accel
        turning = c.top_speed * abs(wz) > c.turn_acceleration
        done = False
        if speed is not None:
            before = speed if self._last_speed is None else self._last_speed
            self._last_speed = speed
            cx, cy = fx - (speed - before) / dt, fy - speed * gyro[2]
            z = (math.atan2(cy, fz), math.atan2(-cx, math.hypot(cy, fz)))
            done = self._update(z, r, dt, gated=c.wheel_speed_gate, fallback=c.wheel_speed_gate)
        if not done and not turning:
            z = (math.atan2(fy, fz), math.atan2(-fx, math.hypot(fy, fz)))
            self._update(z, r, dt, gated=True, fallback=False)
        return self.roll, self.pitch

    def _update(self, z: tuple[float, float], r: float, dt: float, gated: bool, fallback: bool) -> bool:
        """Both axes' updates, or neither; True when applied. ``fallback``: a rejection is left to the
        IMU-only rule (no rejection time counted, no re-start)."""
        c = self.config
        nu = [z[k] - self._x[k][0] for k in range(2)]
        s = [self._p[k][0] + r for k in range(2)]
        if gated and any(nu[k] * nu[k] / s[k] > c.gate for k in range(2)):
            if fallback:
                return False
            self._rejected_for += dt
            if self._rejected_for < c.max_rejected_time:
                return False
            for k in range(2):  # re-start the angle from the accelerometer, keep the bias
                self._x[k][0] = z[k]
                self._p[k][0], self._p[k][1] = r, 0.0
            self._rejected_for = 0.0
            return True
        self._rejected_for = 0.0
        for k in range(2):
            paa, pab, pbb = self._p[k]
            k0, k1 = paa / s[k], pab / s[k]
            self._x[k][0] += k0 * nu[k]
            self._x[k][1] += k1 * nu[k]
            self._p[k] = [paa - k0 * paa, pab - k0 * pab, pbb - k1 * pab]
        self.used += 1
        return True


def track_tilt(gyro: np.ndarray, accel: np.ndarray, dt: np.ndarray, speed: np.ndarray | None = None,
               config: TiltConfig | None = None, roll: float | None = None, pitch: float | None = None,
               initial_std: float = math.radians(1.0)) -> tuple[np.ndarray, np.ndarray]:
    """Run a [TiltFilter][ipclab.heading.tilt.TiltFilter] over a recorded sequence.

    Parameters
    ----------
    gyro, accel : ndarray, shape (N, 3)
        Body rate [rad/s] (bias removed) and specific force [m/s^2].
    dt : ndarray, shape (N,)
        [s].
    speed : ndarray, shape (N,), optional
        Wheel speed [m/s].
    config : TiltConfig, optional
    roll, pitch : float, optional
        [rad] initial tilt; default the first sample's accelerometer tilt.
    initial_std : float
        [rad].

    Returns
    -------
    roll, pitch : ndarray, shape (N,)
        [rad] after each sample.
    """
    g, a = np.asarray(gyro, float), np.asarray(accel, float)
    if g.shape != a.shape or g.ndim != 2 or g.shape[1] != 3:
        raise ValueError(f"track_tilt: gyro and accel must both have shape (N, 3), got {g.shape}, {a.shape}")
    d = np.broadcast_to(np.asarray(dt, float), (len(g),))
    if roll is None or pitch is None:
        f = a[0]
        roll, pitch = math.atan2(f[1], f[2]), math.atan2(-f[0], math.hypot(f[1], f[2]))
    tf = TiltFilter(config, roll, pitch, initial_std)
    out = np.empty((len(g), 2))
    gl, al, dl = g.tolist(), a.tolist(), d.tolist()
    vl = [None] * len(g) if speed is None else np.asarray(speed, float).tolist()
    for k in range(len(g)):
        out[k] = tf.step(gl[k], al[k], dl[k], vl[k])
    return out[:, 0], out[:, 1]
