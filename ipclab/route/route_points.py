"""Route points in the ego frame, and the driving command they imply (paper Sec. III-A3, Algorithm 1).

The command rule at the top of Algorithm 1 and the route points it reads, in ipclab's frames
([Conventions: frames][conventions-frames] and
[Conventions: route points and commands][conventions-commands]):

- [route_command][ipclab.route.route_points.route_command] (and
  [route_commands][ipclab.route.route_points.route_commands] for arrays): straight, left or right from the
  next two route points rp1, rp2 in the ego frame (x right, y forward, m);
- [RouteTracker][ipclab.route.route_points.RouteTracker]: rp1 and rp2 for each new GNSS pose, dropping reached
  points;
- [resample_polyline][ipclab.route.route_points.resample_polyline],
  [polyline_poses][ipclab.route.route_points.polyline_poses] and
  [route_from_polyline][ipclab.route.route_points.route_from_polyline]: route points every 12 m along a drawn
  path.

The transforms from latitude/longitude to metres in the ego frame (Eq. 10-12) live in
[ipclab.route.geodesy][].
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ipclab.route.geodesy import (
    CAMPUS_ORIGIN,
    as_float_array,
    broadcast_named,
    check_method,
    check_positive,
    direction_to_heading,
    gnss_to_local,
    local_to_gnss,
)

COMMAND_STRAIGHT = 0  # Algorithm 1: go straight
COMMAND_LEFT = 1  # Algorithm 1: turn left
COMMAND_RIGHT = 2  # Algorithm 1: turn right
COMMAND_NAMES = ("straight", "left", "right")  # indexed by command
NEAR = 4.0  # Algorithm 1 lateral threshold for rp1; rp2 uses 2 * NEAR [m]
REACH_RADIUS = 4.0  # rp1 counts as reached within this distance (docs: Conventions, route points) [m]
ROUTE_SPACING = 12.0  # gap between the dataset's route points (paper Sec. III-B) [m]


def route_commands(rp1: ArrayLike, rp2: ArrayLike, near: float = NEAR) -> np.ndarray:
    """Vectorised [route_command][ipclab.route.route_points.route_command]: rp1, rp2 of shape (..., 2)
    (broadcast) to int64 commands (...)."""
    rp1, rp2 = as_float_array("rp1", rp1), as_float_array("rp2", rp2)
    for name, rp in (("rp1", rp1), ("rp2", rp2)):
        if rp.ndim == 0 or rp.shape[-1] != 2:
            raise ValueError(f"{name} must have shape (..., 2) (x right, y forward), got {rp.shape}")
    near = check_positive("near", near)
    x1, x2 = broadcast_named(rp1_x=rp1[..., 0], rp2_x=rp2[..., 0])
    right = (x1 >= near) | (x2 >= 2.0 * near)
    left = (x1 <= -near) | (x2 <= -2.0 * near)
    return np.where(right, COMMAND_RIGHT, np.where(left, COMMAND_LEFT, COMMAND_STRAIGHT)).astype(np.int64)


def route_command(rp1: ArrayLike, rp2: ArrayLike, near: float = NEAR) -> int:
    """Algorithm 1's command rule in ipclab's frame (x right; see
    [Conventions: commands][conventions-commands]).

    ``rp1.x >= near`` or ``rp2.x >= 2 near`` gives ``COMMAND_RIGHT`` (2); otherwise ``rp1.x <= -near``
    or ``rp2.x <= -2 near`` gives ``COMMAND_LEFT`` (1); otherwise ``COMMAND_STRAIGHT`` (0). Right is
    tested first, like the paper's first branch. The paper's text writes x mirrored ("Rp_x <= -4 m gives
    right"); its figure and reference code put x to the right, as ipclab does.

    Parameters
    ----------
    rp1, rp2 : array_like, shape (2,)
        First and second route points in the ego frame, metres.
    near : float
        The rp1 threshold, metres (4 m in the paper); rp2 uses twice it.

    Returns
    -------
    int
        0 straight, 1 left, 2 right.
    """
    rp1, rp2 = as_float_array("rp1", rp1), as_float_array("rp2", rp2)
    if rp1.shape != (2,) or rp2.shape != (2,):
        raise ValueError(f"rp1 and rp2 must have shape (2,), got {rp1.shape} and {rp2.shape}")
    return int(route_commands(rp1, rp2, near))


def _polyline_samples(vertices: ArrayLike, spacing: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Validated vertices (repeats dropped), their arc lengths, the sample arc lengths."""
    v = as_float_array("vertices", vertices)
    if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 2:
        raise ValueError(f"vertices must have shape (K, 2) with K >= 2, got {v.shape}")
    spacing = check_positive("spacing", spacing)
    v = v[np.concatenate([[True], np.any(np.diff(v, axis=0) != 0.0, axis=1)])]
    if len(v) < 2:
        raise ValueError("vertices must not all coincide (polyline length 0)")
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(v, axis=0).T))])
    t = np.arange(0.0, s[-1], spacing)
    return v, s, (np.append(t, s[-1]) if s[-1] - t[-1] > 1e-9 * max(1.0, s[-1]) else t)


def resample_polyline(vertices: ArrayLike, spacing: float = ROUTE_SPACING) -> np.ndarray:
    """Points every ``spacing`` metres of arc length along a polyline, from its first vertex.

    ``vertices`` (K >= 2, 2) are the corners in metres (e.g. east, north); ``spacing`` is in metres (12 m for
    the paper's routes). Returns (M, 2) points at arc lengths 0, spacing, 2 spacing, ... plus the last
    vertex unless it coincides with the last sample, so the final gap may be shorter than ``spacing``.
    """
    v, s, t = _polyline_samples(vertices, spacing)
    return np.stack([np.interp(t, s, v[:, 0]), np.interp(t, s, v[:, 1])], axis=-1)


def polyline_poses(vertices: ArrayLike, step: float) -> tuple[np.ndarray, np.ndarray]:
    """Poses every ``step`` metres along an east/north polyline: ``xy`` (N, 2) [m], ``heading`` (N,) [rad].

    Positions are those of [resample_polyline][ipclab.route.route_points.resample_polyline]; each heading (CCW
    from north) is that of the segment the pose lies on, the outgoing one at a corner, so it jumps at corners.
    """
    v, s, t = _polyline_samples(vertices, step)
    seg = np.diff(v, axis=0)
    idx = np.clip(np.searchsorted(s, t, side="right") - 1, 0, len(seg) - 1)
    xy = np.stack([np.interp(t, s, v[:, 0]), np.interp(t, s, v[:, 1])], axis=-1)
    return xy, np.atleast_1d(direction_to_heading(seg[idx, 0], seg[idx, 1]))


def route_from_polyline(vertices: ArrayLike, origin: tuple[float, float] = CAMPUS_ORIGIN,
                        spacing: float = ROUTE_SPACING, method: str = "paper"
                        ) -> tuple[np.ndarray, np.ndarray]:
    """GNSS route points (lat, lon), each (M,) degrees, every ``spacing`` m along an east/north polyline.

    ``vertices`` (K, 2) are metres east and north of ``origin`` (lat, lon degrees); see
    [resample_polyline][ipclab.route.route_points.resample_polyline] for the spacing rule and
    [local_to_gnss][ipclab.route.geodesy.local_to_gnss] for ``method``.
    """
    en = resample_polyline(vertices, spacing)
    lat, lon = local_to_gnss(en[:, 0], en[:, 1], origin[0], origin[1], 0.0, method=method)
    return np.atleast_1d(lat), np.atleast_1d(lon)


class RouteTracker:
    """The next two route points, rp1 and rp2, in the ego frame of each new pose
    ([Conventions: commands][conventions-commands]).

    Parameters
    ----------
    lat, lon : array_like, shape (M,), degrees
        Route points in driving order (12 m apart in the dataset), M >= 1.
    reach_radius : float
        rp1 counts as reached within this distance, metres.
    method : {"paper", "wgs84"}
        How GNSS differences become metres ([gnss_to_local][ipclab.route.geodesy.gnss_to_local]).

    Attributes
    ----------
    index : int
        Route index of rp1. [update][ipclab.route.route_points.RouteTracker.update] moves it past every
        reached rp1 while more than two points remain, so the last two points are never dropped. A one-point
        route gives rp2 = rp1.
    """

    def __init__(self, lat: ArrayLike, lon: ArrayLike, reach_radius: float = REACH_RADIUS,
                 method: str = "paper"):
        lat, lon = as_float_array("lat", lat, True), as_float_array("lon", lon)
        if lat.ndim != 1 or lat.shape != lon.shape or lat.size == 0:
            raise ValueError(f"lat and lon must be equal-length non-empty 1-D arrays, got {lat.shape} "
                             f"and {lon.shape}")
        check_method(method)
        self.reach_radius = check_positive("reach_radius", reach_radius)
        self.lat, self.lon, self.method = lat.copy(), lon.copy(), method
        self.lat.flags.writeable = self.lon.flags.writeable = False
        self.reset()

    def __len__(self) -> int:
        return int(self.lat.size)

    def reset(self) -> None:
        """Start the route again from its first point."""
        self.index = 0
        self._remaining: np.ndarray | None = None
        self._finished = False

    @property
    def finished(self) -> bool:
        """True once the last point has been within ``reach_radius`` with rp1 at the second-to-last."""
        return self._finished

    @property
    def remaining(self) -> np.ndarray:
        """Route points ``index, index+1, ...`` in the ego frame of the last update, (K, 2) metres."""
        if self._remaining is None:
            raise RuntimeError("call update(lat, lon, heading) first")
        return self._remaining.copy()

    @property
    def command(self) -> int:
        """Algorithm 1's command ([route_command][ipclab.route.route_points.route_command]) for the last
        update."""
        pts = self.remaining
        return route_command(pts[0], pts[min(1, len(pts) - 1)])

    def update(self, lat: float, lon: float, heading: float) -> tuple[np.ndarray, np.ndarray]:
        """Drop reached points for the pose (lat, lon [deg], heading [rad CCW from north]).

        Returns
        -------
        rp1, rp2 : ndarray, shape (2,)
            The next two route points in the ego frame (x right, y forward), metres.
        """
        for name, v in (("lat", lat), ("lon", lon), ("heading", heading)):
            if np.ndim(v) != 0:
                raise ValueError(f"{name} must be a scalar, got shape {np.shape(v)}")
        x, y = gnss_to_local(self.lat, self.lon, lat, lon, heading, method=self.method)
        pts = np.stack([np.atleast_1d(x), np.atleast_1d(y)], axis=-1)
        last = max(len(self) - 2, 0)  # rp1 never passes the second-to-last point
        far = np.hypot(pts[self.index:, 0], pts[self.index:, 1]) >= self.reach_radius
        first_far = self.index + int(np.argmax(far)) if far.any() else len(self)
        self.index = max(self.index, min(first_far, last))
        if self.index == last and np.hypot(*pts[-1]) < self.reach_radius:
            self._finished = True
        self._remaining = pts[self.index:]
        return pts[self.index].copy(), pts[min(self.index + 1, len(self) - 1)].copy()


class RouteFollowing:
    """Route handling shared by the learned drivers
    ([DeepIPCv2Driver][ipclab.deepipcv2.policy.DeepIPCv2Driver],
    [BaselineDriver][ipclab.baselines.driver.BaselineDriver]): a
    [RouteTracker][ipclab.route.route_points.RouteTracker] in
    ``tracker`` and a controller that ``_restart_controllers`` clears."""

    tracker: RouteTracker | None = None

    def _restart_controllers(self) -> None:
        raise NotImplementedError

    def set_route(self, lat: ArrayLike, lon: ArrayLike, reach_radius: float | None = None) -> None:
        """Give the route to follow, (M,) latitudes and longitudes [deg]; restarts the controllers too."""
        kwargs = {} if reach_radius is None else {"reach_radius": reach_radius}
        self.tracker = RouteTracker(lat, lon, **kwargs)
        self._restart_controllers()

    def start_route(self, lat: ArrayLike, lon: ArrayLike, env=None, seed=None) -> None:
        """Start a route of the online test ([Driver][ipclab.online.drivers.Driver]): ``set_route(lat, lon)``;
        the environment and the seed are not needed by a learned driver."""
        self.set_route(lat, lon)

    def reset(self) -> None:
        """Start again: the route from its first point, the controllers' memories cleared."""
        if self.tracker is not None:
            self.tracker.reset()
        self._restart_controllers()

    @staticmethod
    def wheel_speeds(wheel_speeds: ArrayLike) -> np.ndarray:
        """The measured (w_l, w_r) [rad/s] a learned driver reads, checked: shape (2,), float64, finite."""
        wheels = np.asarray(wheel_speeds, dtype=np.float64)
        if wheels.shape != (2,) or not np.all(np.isfinite(wheels)):
            raise ValueError(f"wheel_speeds must be 2 finite numbers (w_l, w_r) rad/s, got {wheel_speeds!r}")
        return wheels
