"""GNSS course over ground as a heading measurement: the heading the real vehicle could have had.

The paper feeds the GNSS route points and the IMU bearing theta_ro into Eq. 10-12 and lets the network learn
to compensate a wrong bearing. A vehicle that moves also tells its heading through its GNSS track: the
direction of the chord between two fixes, ``course = atan2(-d_east, d_north)`` (counter-clockwise from
north, [Conventions: frames][conventions-frames]). This module turns fixes into such course measurements
with their error model, for the second update of [ipclab.heading.ekf.HeadingEKF][]
([course_update][ipclab.heading.ekf.HeadingEKF.course_update]).

Error model. The receiver's error per axis is a wandering part (first-order Gauss-Markov, standard deviation
``s_c``, correlation time tau) plus white jitter ``s_w`` ([ipclab.route.gnss.GnssMode][]). Two fixes T
apart differ in error by a variance ``2 s_w^2 + 2 s_c^2 (1 - exp(-T / tau))`` per axis, the part across the
chord of length L turns its direction by that over L, so

```text
var(course) = (2 s_w^2 + 2 s_c^2 (1 - exp(-T / tau))) / L^2.
```

Chords follow each other end to end (each fix ends one chord and starts the next), so the wandering parts
of successive chords are nearly independent increments. Only chords faster than ``min_speed`` count: at a
standstill the chord is noise. While the vehicle turns the chord is the average heading over it, not the
heading now; [chord_offset][ipclab.heading.course.chord_offset] predicts that difference from the gyro. The
vehicle is assumed to drive forwards (a WHILL on campus does).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ipclab.heading.measurements import CHI2_1DOF_99
from ipclab.route.geodesy import direction_to_heading
from ipclab.route.gnss import DEFAULT_GNSS_MODE, GNSS_MODES

_MODE = GNSS_MODES[DEFAULT_GNSS_MODE]  # SBAS, the mode the simulated campus's receiver runs in


@dataclass(frozen=True)
class CourseConfig:
    """How GNSS fixes become course measurements (defaults: the simulated ZED-F9P in SBAS mode).

    Attributes
    ----------
    baseline : float
        [s] time between the two fixes of a chord (the shortest; the next fix at or after it is taken).
    min_speed : float
        [m/s] chords slower than this are dropped (a standstill's chord is noise).
    white_std : float
        [m] per-axis white jitter of a fix.
    wander_std : float
        [m] per-axis standard deviation of the wandering error.
    wander_time : float
        [s] its correlation time.
    gate : float
        NIS threshold of a course update (chi-square, 1 degree of freedom).
    """

    baseline: float = 4.0  # [s] 5 m at the WHILL's 1.25 m/s: the 0.34 m chord error turns it by ~4 deg
    min_speed: float = 0.5  # [m/s] 40 % of the WHILL's cruising speed
    white_std: float = _MODE.sigma * math.sqrt(_MODE.white_fraction)
    wander_std: float = _MODE.sigma * math.sqrt(1.0 - _MODE.white_fraction)
    wander_time: float = _MODE.tau
    gate: float = CHI2_1DOF_99

    def __post_init__(self) -> None:
        for name in ("baseline", "wander_time", "gate"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"CourseConfig.{name} must be finite and > 0, got {v}")
        for name in ("min_speed", "white_std", "wander_std"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"CourseConfig.{name} must be finite and >= 0, got {v}")

    def chord_variance(self, duration: ArrayLike) -> np.ndarray:
        """Per-axis variance [m^2] of the difference of two fixes ``duration`` [s] apart (see above)."""
        t = np.asarray(duration, float)
        return 2.0 * self.white_std**2 + 2.0 * self.wander_std**2 * (1.0 - np.exp(-t / self.wander_time))


@dataclass(frozen=True, eq=False)
class GnssFixes:
    """GNSS fixes in local metres, on the IMU's clock.

    Attributes
    ----------
    t : ndarray, shape (M,)
        Fix times [s], strictly increasing, on the same clock as the IMU samples.
    position : ndarray, shape (M, 2)
        East, north [m] in a local frame (for example ``ipclab.route.route_points.gnss_to_local`` of the
        fixes, heading 0).
    """

    t: np.ndarray
    position: np.ndarray

    def __post_init__(self) -> None:
        t, p = np.asarray(self.t, float), np.asarray(self.position, float)
        if t.ndim != 1 or p.shape != (len(t), 2):
            raise ValueError(f"GnssFixes: t must have shape (M,) and position (M, 2), got {t.shape}, "
                             f"{p.shape}")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(p))):
            raise ValueError("GnssFixes: t and position must be finite (drop fixes without a position)")
        if np.any(np.diff(t) <= 0):
            raise ValueError("GnssFixes: t must be strictly increasing")
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "position", p)


@dataclass(frozen=True, eq=False)
class CourseMeasurements:
    """Course over ground from chords of successive fixes, one entry per chord.

    Attributes
    ----------
    t_start, t_end : ndarray, shape (C,)
        Times of the chord's two fixes [s].
    course : ndarray, shape (C,)
        Chord direction [rad], counter-clockwise from north.
    variance : ndarray, shape (C,)
        Its variance [rad^2].
    length : ndarray, shape (C,)
        Chord length [m].
    """

    t_start: np.ndarray
    t_end: np.ndarray
    course: np.ndarray
    variance: np.ndarray
    length: np.ndarray

    def __len__(self) -> int:
        return len(self.course)


def course_measurements(fixes: GnssFixes, config: CourseConfig | None = None) -> CourseMeasurements:
    """Chords of successive fixes at least ``baseline`` apart, end to end, faster than ``min_speed``.

    Parameters
    ----------
    fixes : GnssFixes
    config : CourseConfig, optional

    Returns
    -------
    CourseMeasurements
        ``course = atan2(-d_east, d_north)`` (``ipclab.route.route_points.direction_to_heading``);
        ``variance`` as in the module docstring.
    """
    cfg = CourseConfig() if config is None else config
    t, p = fixes.t, fixes.position
    ends, i = [], 0
    while True:
        j = int(np.searchsorted(t, t[i] + cfg.baseline - 1e-9, side="left"))
        if j >= len(t):
            break
        ends.append((i, j))
        i = j
    if not ends:
        e = np.empty(0)
        return CourseMeasurements(e, e.copy(), e.copy(), e.copy(), e.copy())
    a, b = np.array(ends).T
    d = p[b] - p[a]
    length, duration = np.hypot(d[:, 0], d[:, 1]), t[b] - t[a]
    keep = length >= cfg.min_speed * duration
    course = direction_to_heading(d[:, 0], d[:, 1])
    variance = cfg.chord_variance(duration) / np.maximum(length, 1e-9) ** 2
    return CourseMeasurements(t[a][keep], t[b][keep], course[keep], variance[keep], length[keep])


def chord_offset(gyro_turn: np.ndarray, elapsed: np.ndarray, weight: np.ndarray,
                 bias: float) -> tuple[float, float]:
    """Direction of a chord relative to the heading now, predicted from the gyro, and its bias derivative.

    The chord is the sum of the steps ``w_k [cos, sin](psi_k)`` of the samples along it (w_k the distance of
    sample k), and ``psi_k = psi_now - delta_k`` with ``delta_k = gyro_turn_k - b elapsed_k`` the heading
    change from the middle of sample k to now (``gyro_turn`` the sum of ``u dt`` over that time, b the bias
    estimate). So the course is ``psi_now + phi``,

    ```text
    phi = arg S,  S = sum_k w_k exp(-i delta_k),
    dphi/db = Im( sum_k i w_k elapsed_k exp(-i delta_k) / S ),
    ```

    exact for any path driven forwards; on a straight line phi = 0, on a circular arc half the turn.

    Parameters
    ----------
    gyro_turn : ndarray, shape (K,)
        Integrated gyro heading rate from each sample's middle to now [rad] (bias not removed).
    elapsed : ndarray, shape (K,)
        Time from each sample's middle to now [s].
    weight : ndarray, shape (K,)
        Distance of each sample [m] (or its dt when the speed is unknown: constant speed assumed).
    bias : float
        Gyro bias estimate [rad/s].

    Returns
    -------
    phi, dphi_db : float
        [rad], [s].
    """
    delta = gyro_turn - bias * elapsed
    c, s = np.cos(delta), -np.sin(delta)
    sr, si = float(weight @ c), float(weight @ s)
    norm = sr * sr + si * si
    if norm == 0.0:
        return 0.0, 0.0
    wt = weight * elapsed
    dr, di = -float(wt @ s), float(wt @ c)  # real and imaginary part of sum i w elapsed exp(-i delta)
    return math.atan2(si, sr), (di * sr - dr * si) / norm
