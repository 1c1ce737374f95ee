"""GNSS route points in the ego frame, and the driving command they imply.

Implements DeepIPCv2 Section III-A3 "Global-to-Local Coordinate Transformation" (Eq. 10-12) and the
command rule at the top of Algorithm 1, in ipclab's frames ([Conventions: frames][conventions-frames] and
[Conventions: route points and commands][conventions-commands]):

- world / local map frame: x east, y north, metres, origin at a GNSS origin;
- ego frame: x right, y forward, metres; ``heading`` is radians counter-clockwise from north (Eq. 12's
  theta_ro), so a compass bearing is ``-heading`` and the forward unit vector is ``(-sin h, cos h)``.

Latitude/longitude differences become metres in one of two ways: ``method="paper"`` is Eq. 10-11 exactly
(spherical circumferences, the cosine of the origin latitude); ``method="wgs84"`` is the exact local tangent
plane of the WGS84 ellipsoid (geodetic -> ECEF -> ENU at the origin, heights 0). At the campus the paper
formula overstates north distances by 0.18 % and understates east distances by 0.11 %.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

Floats = np.ndarray | np.float64  # array results; 0-d results come back as numpy scalars

CE = 40_075_000.0  # Earth's equatorial circumference, Eq. 10 [m]
CM = 40_008_000.0  # Earth's meridional circumference, Eq. 11 [m]
CAMPUS_ORIGIN = (34.7009, 137.4087)  # Toyohashi University of Technology (lat, lon) [deg]
WGS84_A = 6_378_137.0  # WGS84 semi-major axis [m]
WGS84_F = 1.0 / 298.257223563  # WGS84 flattening [-]
WGS84_B = WGS84_A * (1.0 - WGS84_F)  # semi-minor axis [m]
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)  # first eccentricity squared [-]
METHODS = ("paper", "wgs84")

COMMAND_STRAIGHT = 0  # Algorithm 1: go straight
COMMAND_LEFT = 1  # Algorithm 1: turn left
COMMAND_RIGHT = 2  # Algorithm 1: turn right
COMMAND_NAMES = ("straight", "left", "right")  # indexed by command
NEAR = 4.0  # Algorithm 1 lateral threshold for rp1; rp2 uses 2 * NEAR [m]
REACH_RADIUS = 4.0  # rp1 counts as reached within this distance (docs: Conventions, route points) [m]
ROUTE_SPACING = 12.0  # gap between the dataset's route points (paper Sec. III-B) [m]
_BOWRING_ITERATIONS = 3  # ECEF -> geodetic; near the surface one pass is already sub-millimetre


def _as_float(name: str, value: ArrayLike, latitude: bool = False) -> np.ndarray:
    """``value`` as a finite float64 array (within [-90, 90] if ``latitude``), or a clear error."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be a real number or an array of real numbers, got {value!r}") from exc
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)]
        raise ValueError(f"{name} must be finite, got {bad.size} non-finite value(s), e.g. {bad.flat[0]}")
    if latitude and np.any(np.abs(arr) > 90.0):
        bad = arr[np.abs(arr) > 90.0]
        raise ValueError(f"{name} must be in [-90, 90] degrees, got {bad.flat[0]} ({bad.size} out of range)")
    return arr


def _positive(name: str, value: float) -> float:
    value = float(_as_float(name, value))
    if value <= 0.0:
        raise ValueError(f"{name} must be > 0 m, got {value}")
    return value


def _broadcast(**arrays: np.ndarray) -> list[np.ndarray]:
    try:
        return list(np.broadcast_arrays(*arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{k} {v.shape}" for k, v in arrays.items())
        raise ValueError(f"input shapes do not broadcast together: {shapes}") from None


def _check_method(method: str) -> None:
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")


def _out(a: ArrayLike) -> Floats:
    a = np.asarray(a)
    return a[()] if a.ndim == 0 else a


def wrap_longitude(lon: ArrayLike) -> Floats:
    """Wrap degrees into [-180, 180), scalars or arrays."""
    w = (np.asarray(lon, dtype=np.float64) + 180.0) % 360.0 - 180.0
    return _out(np.where(w >= 180.0, w - 360.0, w))  # (-1e-14) % 360 rounds to 360


def east_north_to_ego(east: ArrayLike, north: ArrayLike, heading: ArrayLike) -> tuple[Floats, Floats]:
    """Eq. 12: ``[x, y] = R(heading)^T [east, north]``, world offsets [m] into the ego frame.

    ``heading`` is theta_ro, radians CCW from north; the inputs broadcast together. Returns x (right) and
    y (forward) in metres, arrays of the broadcast shape or numpy scalars.
    """
    e, n, h = _broadcast(east=_as_float("east", east), north=_as_float("north", north),
                         heading=_as_float("heading", heading))
    c, s = np.cos(h), np.sin(h)
    return _out(c * e + s * n), _out(-s * e + c * n)


def ego_to_east_north(x: ArrayLike, y: ArrayLike, heading: ArrayLike) -> tuple[Floats, Floats]:
    """Inverse of [east_north_to_ego][ipclab.geo.east_north_to_ego]: ``[east, north] = R(heading) [x, y]``,
    metres."""
    x, y, h = _broadcast(x=_as_float("x", x), y=_as_float("y", y), heading=_as_float("heading", heading))
    c, s = np.cos(h), np.sin(h)
    return _out(c * x - s * y), _out(s * x + c * y)


def direction_to_heading(d_east: ArrayLike, d_north: ArrayLike) -> Floats:
    """Heading (radians CCW from north, in (-pi, pi]) of a travel direction given as east, north parts."""
    return _out(np.arctan2(-_as_float("d_east", d_east), _as_float("d_north", d_north)))


def _ecef(lat_deg: np.ndarray, lon_deg: np.ndarray) -> np.ndarray:
    """Geodetic (height 0) -> ECEF, shape (..., 3), metres."""
    phi, lam = np.radians(lat_deg), np.radians(lon_deg)
    n = WGS84_A / np.sqrt(1.0 - WGS84_E2 * np.sin(phi) ** 2)  # prime-vertical radius of curvature
    return np.stack([n * np.cos(phi) * np.cos(lam), n * np.cos(phi) * np.sin(lam),
                     n * (1.0 - WGS84_E2) * np.sin(phi)], axis=-1)


def _enu_basis(lat_deg: np.ndarray, lon_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit east, north and up vectors in ECEF at a geodetic point, each shape (..., 3)."""
    phi, lam = np.radians(lat_deg), np.radians(lon_deg)
    sp, cp, sl, cl = np.sin(phi), np.cos(phi), np.sin(lam), np.cos(lam)
    return (np.stack([-sl, cl, np.zeros_like(sl)], axis=-1), np.stack([-sp * cl, -sp * sl, cp], axis=-1),
            np.stack([cp * cl, cp * sl, sp], axis=-1))


def _geodetic(p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """ECEF (..., 3) -> geodetic latitude, longitude in degrees (Bowring's iteration; height dropped)."""
    x, y, z = p[..., 0], p[..., 1], p[..., 2]
    rho = np.hypot(x, y)
    ep2 = WGS84_E2 / (1.0 - WGS84_E2)  # second eccentricity squared
    beta = np.arctan2(WGS84_A * z, WGS84_B * rho)  # parametric latitude, first guess
    for _ in range(_BOWRING_ITERATIONS):
        phi = np.arctan2(z + ep2 * WGS84_B * np.sin(beta) ** 3, rho - WGS84_E2 * WGS84_A * np.cos(beta) ** 3)
        beta = np.arctan2((1.0 - WGS84_F) * np.sin(phi), np.cos(phi))
    return np.degrees(phi), np.degrees(np.arctan2(y, x))


def gnss_to_local(lat: ArrayLike, lon: ArrayLike, origin_lat: ArrayLike, origin_lon: ArrayLike,
                  heading: ArrayLike, method: str = "paper") -> tuple[Floats, Floats]:
    """GNSS points to metres in the frame of a vehicle at the origin (Eq. 10-12).

    ``method="paper"``: Eq. 10-11, ``dx = dlon Ce cos(origin_lat) / 360``, ``dy = dlat Cm / 360`` (dlon
    wrapped into [-180, 180) so a route may cross the antimeridian). ``method="wgs84"``: the point's east and
    north in the WGS84 tangent plane at the origin (geodetic -> ECEF -> ENU, heights 0, up dropped: an
    orthographic projection). Then Eq. 12: ``[x, y] = R(heading)^T [dx, dy]``.

    Parameters
    ----------
    lat, lon : array_like, degrees
        Points, e.g. route points Rp_i. Longitudes may be any finite value.
    origin_lat, origin_lon : array_like, degrees
        Vehicle position Ro, the local origin.
    heading : array_like, radians
        Vehicle heading theta_ro, counter-clockwise from north; with ``heading=0`` x, y are east, north.
    method : {"paper", "wgs84"}
        Eq. 10-11 as printed, or the exact WGS84 tangent plane.

    Returns
    -------
    x, y : ndarray (broadcast shape) or numpy scalars
        x to the right, y forward, metres.

    Raises
    ------
    ValueError
        Latitudes outside [-90, 90], non-finite input, unknown method, shapes that do not broadcast
        (TypeError for non-numeric input).

    Notes
    -----
    All inputs broadcast together: route points (M,) with a scalar pose give (M,); poses (N, 1) give (N, M).
    """
    _check_method(method)
    lat, lon, lat0, lon0, h = _broadcast(
        lat=_as_float("lat", lat, True), lon=_as_float("lon", lon),
        origin_lat=_as_float("origin_lat", origin_lat, True), origin_lon=_as_float("origin_lon", origin_lon),
        heading=_as_float("heading", heading))
    lon, lon0 = wrap_longitude(lon), wrap_longitude(lon0)  # differences of huge longitudes would overflow
    if method == "paper":
        de = wrap_longitude(lon - lon0) * CE * np.cos(np.radians(lat0)) / 360.0  # Eq. 10
        dn = (lat - lat0) * CM / 360.0  # Eq. 11
    else:
        d = _ecef(lat, lon) - _ecef(lat0, lon0)
        east, north, _ = _enu_basis(lat0, lon0)
        de, dn = np.sum(d * east, axis=-1), np.sum(d * north, axis=-1)
    return east_north_to_ego(de, dn, h)


def local_to_gnss(x: ArrayLike, y: ArrayLike, origin_lat: ArrayLike, origin_lon: ArrayLike,
                  heading: ArrayLike, method: str = "paper") -> tuple[Floats, Floats]:
    """Inverse of [gnss_to_local][ipclab.geo.gnss_to_local]: metres in a vehicle's frame back to latitude and
    longitude.

    ``method="paper"`` inverts Eq. 10-12. ``method="wgs84"`` returns the point of the ellipsoid whose
    tangent-plane east/north are the given ones: the near intersection of the ellipsoid with the line through
    ``(east, north, 0)`` along the origin's up vector (a quadratic in the up offset), then ECEF -> geodetic.
    Both round trips are exact to rounding (sub-nanometre at campus scale).

    Parameters
    ----------
    x, y : array_like, metres
        x right, y forward of a vehicle at the origin with ``heading`` (east, north when ``heading=0``).
    origin_lat, origin_lon, heading, method
        As in [gnss_to_local][ipclab.geo.gnss_to_local]; all inputs broadcast together.

    Returns
    -------
    lat, lon : ndarray (broadcast shape) or numpy scalars, degrees
        Longitudes wrapped into [-180, 180).

    Raises
    ------
    ValueError
        As [gnss_to_local][ipclab.geo.gnss_to_local], and where no inverse exists: "paper" with an origin on a
        pole or a result past a pole; "wgs84" with a point outside the ellipsoid's outline seen along the
        origin's up.
    """
    _check_method(method)
    x, y, lat0, lon0, h = _broadcast(
        x=_as_float("x", x), y=_as_float("y", y), origin_lat=_as_float("origin_lat", origin_lat, True),
        origin_lon=_as_float("origin_lon", origin_lon), heading=_as_float("heading", heading))
    de, dn = (np.asarray(v) for v in ego_to_east_north(x, y, h))
    lon0 = wrap_longitude(lon0)
    if method == "paper":
        if np.any(np.abs(lat0) == 90.0):
            raise ValueError("method='paper' cannot invert Eq. 10 at a pole (cos(origin_lat) = 0): use wgs84")
        lat = lat0 + dn * 360.0 / CM
        lon = lon0 + de * 360.0 / (CE * np.cos(np.radians(lat0)))
        if np.any(np.abs(lat) > 90.0):
            raise ValueError(f"local point lies past a pole: latitude {lat[np.abs(lat) > 90].flat[0]:.6f} "
                             "is outside [-90, 90]")
    else:
        east, north, up = _enu_basis(lat0, lon0)
        p0 = _ecef(lat0, lon0)
        w = de[..., None] * east + dn[..., None] * north
        dmat = np.array([WGS84_A**-2, WGS84_A**-2, WGS84_B**-2])
        # |p0 + w + u up|_D^2 = 1 and |p0|_D^2 = 1  =>  a u^2 + 2 b u + c = 0
        a = np.sum(up * up * dmat, axis=-1)
        b = np.sum((p0 + w) * up * dmat, axis=-1)
        c = np.sum((2.0 * p0 + w) * w * dmat, axis=-1)
        disc = b * b - a * c
        if np.any(disc < 0.0):
            raise ValueError("local point is outside the ellipsoid's outline seen from the origin (|x, y| up "
                             f"to {np.hypot(de, dn).max():.0f} m): no GNSS point maps there")
        root = np.sqrt(disc)
        with np.errstate(divide="ignore", invalid="ignore"):
            u = np.where(b > 0.0, -c / (b + root), (root - b) / a)  # the near (larger) root, stable form
        lat, lon = _geodetic(p0 + w + u[..., None] * up)
    return _out(np.asarray(lat, dtype=np.float64)), _out(wrap_longitude(lon))


def route_commands(rp1: ArrayLike, rp2: ArrayLike, near: float = NEAR) -> np.ndarray:
    """Vectorised [route_command][ipclab.geo.route_command]: rp1, rp2 of shape (..., 2) (broadcast) to int64
    commands (...)."""
    rp1, rp2 = _as_float("rp1", rp1), _as_float("rp2", rp2)
    for name, rp in (("rp1", rp1), ("rp2", rp2)):
        if rp.ndim == 0 or rp.shape[-1] != 2:
            raise ValueError(f"{name} must have shape (..., 2) (x right, y forward), got {rp.shape}")
    near = _positive("near", near)
    x1, x2 = _broadcast(rp1_x=rp1[..., 0], rp2_x=rp2[..., 0])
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
    rp1, rp2 = _as_float("rp1", rp1), _as_float("rp2", rp2)
    if rp1.shape != (2,) or rp2.shape != (2,):
        raise ValueError(f"rp1 and rp2 must have shape (2,), got {rp1.shape} and {rp2.shape}")
    return int(route_commands(rp1, rp2, near))


def _polyline_samples(vertices: ArrayLike, spacing: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Validated vertices (repeats dropped), their arc lengths, the sample arc lengths."""
    v = _as_float("vertices", vertices)
    if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 2:
        raise ValueError(f"vertices must have shape (K, 2) with K >= 2, got {v.shape}")
    spacing = _positive("spacing", spacing)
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

    Positions are those of [resample_polyline][ipclab.geo.resample_polyline]; each heading (CCW from north) is
    that of the segment the pose lies on, the outgoing one at a corner, so it jumps at corners.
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
    [resample_polyline][ipclab.geo.resample_polyline] for the spacing rule and
    [local_to_gnss][ipclab.geo.local_to_gnss] for ``method``.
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
        How GNSS differences become metres ([gnss_to_local][ipclab.geo.gnss_to_local]).

    Attributes
    ----------
    index : int
        Route index of rp1. [update][ipclab.geo.RouteTracker.update] moves it past every reached rp1 while
        more than two points remain, so the last two points are never dropped. A one-point route gives
        rp2 = rp1.
    """

    def __init__(self, lat: ArrayLike, lon: ArrayLike, reach_radius: float = REACH_RADIUS,
                 method: str = "paper"):
        lat, lon = _as_float("lat", lat, True), _as_float("lon", lon)
        if lat.ndim != 1 or lat.shape != lon.shape or lat.size == 0:
            raise ValueError(f"lat and lon must be equal-length non-empty 1-D arrays, got {lat.shape} "
                             f"and {lon.shape}")
        _check_method(method)
        self.reach_radius = _positive("reach_radius", reach_radius)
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
        """Algorithm 1's command ([route_command][ipclab.geo.route_command]) for the last update."""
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
