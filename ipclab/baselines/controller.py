"""The two PID controllers that drive the camera-LiDAR baselines (TransFuser: Prakash, Chitta and Geiger,
CVPR 2021, Sec. 3.4), as the DeepIPCv2 authors' code runs them.

The baselines have no control heads: steering and throttle come only from two window PIDs
([WindowPID][ipclab.control.pid.WindowPID]: the "integral" is the mean of the last 15 errors, the window
starting as zeros, the "derivative" the last difference) on the predicted waypoints, with the gains of
DeepIPCv2's own code (``ipclab.control.pid.GAIN_PRESETS["reference"]``;
[Conventions: control][conventions-control]):

- steering: aim = (wp1 + wp2) / 2, angle = atan2(aim_y, aim_x) in degrees clipped to [0, 180], error
  = (angle - 90) x 0.075; Kp 0.5, Ki 0.25, Kd 0.15; output clipped to [-1, 1], positive = left;
- throttle: desired speed 1.75 ||wp2 - wp1|| [m/s], measured speed = mean wheel angular speed x 0.15 m,
  error = desired - measured (not clipped); Kp 1.5, Ki 0.25, Kd 0.5; output clipped to [0, 1];
- if the throttle is below 0.1, steering and throttle are both 0. There is no brake.

The angle clip is the authors' quirk and is kept by default: an aim point behind the vehicle (angle below 0
deg) counts as 0 deg, full right, even when it lies behind and to the left. ``clip_angle=False`` wraps the
heading error to [-180, 180) deg instead, as [waypoints_to_control][ipclab.control.pid.waypoints_to_control]
does. TransFuser's original controller used other gains (1.25/0.75/0.3 and 5/0.5/1, window 40; preset
``"transfuser"`` of ``ipclab.control.pid.GAIN_PRESETS``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ipclab.control.gains import check_gains, controllers
from ipclab.control.pid import DESIRED_SPEED_FACTOR, WHEEL_RADIUS, ControllerGains, control_inputs
from ipclab.deepipcv2.blend import THRESHOLD

AUTHORS_GAINS = "reference"  # the PID gains of the authors' code, which drove their baselines (GAIN_PRESETS)
STRAIGHT_AHEAD_DEG = 90.0  # atan2(y, x) of a point straight ahead (x right, y forward) [deg]


@dataclass(frozen=True)
class BaselineControl:
    """One step of [BaselineController][ipclab.baselines.controller.BaselineController].

    Attributes
    ----------
    steering : float
        [-1, 1], positive = left; 0 when ``stopped``.
    throttle : float
        [0, 1]; 0 when ``stopped``.
    aim : ndarray, shape (2,)
        (wp1 + wp2) / 2 in the ego frame [m].
    angle : float
        atan2(aim_y, aim_x) [deg], after the clip to [0, 180] when ``clip_angle``.
    heading_error : float
        angle - 90 [deg] (wrapped to [-180, 180) without the clip); positive = aim to the left.
    desired_speed, speed : float
        1.75 ||wp2 - wp1|| and the measured speed [m/s].
    stopped : bool
        The PID throttle was below 0.1, so both outputs were set to 0.
    """

    steering: float
    throttle: float
    aim: np.ndarray = field(repr=False)
    angle: float
    heading_error: float
    desired_speed: float
    speed: float
    stopped: bool


class BaselineController:
    """The baselines' steering and throttle PIDs, with their state from frame to frame.

    Parameters
    ----------
    gains : str or ControllerGains
        A ``ipclab.control.pid.GAIN_PRESETS`` name; the authors' baselines use ``"reference"``.
    clip_angle : bool
        Clip the aim angle to [0, 180] deg (the authors') or wrap the heading error (False).
    wheel_radius : float
        Rear wheel radius [m] (0.15).
    speed_factor : float
        Desired speed per metre between wp1 and wp2 [1/s] (1.75).
    stop_below : float
        Throttle under which both outputs are set to 0 (0.1).
    """

    def __init__(self, gains: str | ControllerGains = "reference", clip_angle: bool = True,
                 wheel_radius: float = WHEEL_RADIUS, speed_factor: float = DESIRED_SPEED_FACTOR,
                 stop_below: float = THRESHOLD) -> None:
        self.steer_pid, self.throttle_pid = controllers(check_gains(gains, presets_only=True))
        self.clip_angle = clip_angle
        self.wheel_radius, self.speed_factor, self.stop_below = wheel_radius, speed_factor, stop_below

    def reset(self) -> None:
        """Refill both error windows with zeros (a new route)."""
        self.steer_pid.reset()
        self.throttle_pid.reset()

    def step(self, waypoints: np.ndarray, wheel_speeds: np.ndarray) -> BaselineControl:
        """Steering and throttle for one frame; both PIDs are stepped once.

        Parameters
        ----------
        waypoints : ndarray, shape (K, 2), K >= 2
            Predicted ego-frame waypoints (x right, y forward) [m]; wp1, wp2 are the first two.
        wheel_speeds : ndarray, shape (2,)
            Rear wheel angular speeds [rad/s] (the authors pass |w_l|, |w_r|, as into the network).

        Returns
        -------
        BaselineControl
        """
        wp, wheels = control_inputs(waypoints, wheel_speeds)
        aim = (wp[0] + wp[1]) / 2.0
        angle = math.degrees(math.atan2(aim[1], aim[0]))
        if self.clip_angle:
            angle = min(max(angle, 0.0), 180.0)
            heading_error = angle - STRAIGHT_AHEAD_DEG
        else:
            heading_error = (angle - STRAIGHT_AHEAD_DEG + 180.0) % 360.0 - 180.0
        desired_speed = self.speed_factor * float(np.linalg.norm(wp[1] - wp[0]))
        speed = float(wheels.mean()) * self.wheel_radius
        # The PIDs' error scale is per radian (degrees x 0.075 = radians x 4.297).
        steering = min(max(self.steer_pid.step(math.radians(heading_error)), -1.0), 1.0)
        throttle = min(max(self.throttle_pid.step(desired_speed - speed), 0.0), 1.0)
        stopped = throttle < self.stop_below
        if stopped:
            steering = throttle = 0.0
        return BaselineControl(steering, throttle, aim, angle, heading_error, desired_speed, speed, stopped)

    def run(self, waypoints: np.ndarray, wheel_speeds: np.ndarray) -> np.ndarray:
        """Step through a recorded sequence (for data the user already has).

        Parameters
        ----------
        waypoints : ndarray, shape (T, K, 2)
        wheel_speeds : ndarray, shape (T, 2)

        Returns
        -------
        ndarray, shape (T, 2)
            (steering, throttle) per frame. The controller keeps its state afterwards.
        """
        waypoints, wheel_speeds = np.asarray(waypoints), np.asarray(wheel_speeds)
        if waypoints.ndim != 3 or wheel_speeds.shape != (len(waypoints), 2):
            raise ValueError(f"waypoints must have shape (T, K, 2) and wheel_speeds (T, 2), got "
                             f"{waypoints.shape} and {wheel_speeds.shape}")
        out = np.zeros((len(waypoints), 2))
        for t, (wp, wheels) in enumerate(zip(waypoints, wheel_speeds)):
            control = self.step(wp, wheels)
            out[t] = control.steering, control.throttle
        return out
