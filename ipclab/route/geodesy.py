"""GNSS latitude/longitude to metres in the ego frame, and back (paper Sec. III-A3, Eq. 10-12).

Implements DeepIPCv2 Section III-A3 "Global-to-Local Coordinate Transformation" (Eq. 10-12) in ipclab's
frames ([Conventions: frames][conventions-frames]):

- world / local map frame: x east, y north, metres, origin at a GNSS origin;
- ego frame: x right, y forward, metres; ``heading`` is radians counter-clockwise from north (Eq. 12's
  theta_ro), so a compass bearing is ``-heading`` and the forward unit vector is ``(-sin h, cos h)``.

Latitude/longitude differences become metres in one of two ways: ``method="paper"`` is Eq. 10-11 exactly
(spherical circumferences, the cosine of the origin latitude); ``method="wgs84"`` is the exact local tangent
plane of the WGS84 ellipsoid (geodetic -> ECEF -> ENU at the origin, heights 0). At the campus the paper
formula overstates north distances by 0.18 % and understates east distances by 0.11 %.

The route points and Algorithm 1's command rule built on these transforms are in
[ipclab.route.route_points][]. [wrap_angle][ipclab.route.geodesy.wrap_angle] is the one angle wrap of ipclab.
"""

from __future__ import annotations

import math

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

_BOWRING_ITERATIONS = 3  # ECEF -> geodetic; near the surface one pass is already sub-millimetre


def as_float_array(name: str, value: ArrayLike, latitude: bool = False) -> np.ndarray:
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


def check_positive(name: str, value: float) -> float:
    """``value`` [m] as a float if it is finite and > 0; else a ValueError naming ``name``."""
    value = float(as_float_array(name, value))
    if value <= 0.0:
        raise ValueError(f"{name} must be > 0 m, got {value}")
    return value


def broadcast_named(**arrays: np.ndarray) -> list[np.ndarray]:
    """The arrays broadcast to one shape (``np.broadcast_arrays``); a ValueError naming every shape if not."""
    try:
        return list(np.broadcast_arrays(*arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{k} {v.shape}" for k, v in arrays.items())
        raise ValueError(f"input shapes do not broadcast together: {shapes}") from None


def check_method(method: str) -> None:
    """A ValueError unless ``method`` is one of ``METHODS`` (``"paper"``: Eq. 10-11; ``"wgs84"``: exact)."""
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
    e, n, h = broadcast_named(east=as_float_array("east", east), north=as_float_array("north", north),
                         heading=as_float_array("heading", heading))
    c, s = np.cos(h), np.sin(h)
    return _out(c * e + s * n), _out(-s * e + c * n)


def ego_to_east_north(x: ArrayLike, y: ArrayLike, heading: ArrayLike) -> tuple[Floats, Floats]:
    """Inverse of [east_north_to_ego][ipclab.route.geodesy.east_north_to_ego]:
    ``[east, north] = R(heading) [x, y]``, metres."""
    x, y, h = broadcast_named(x=as_float_array("x", x), y=as_float_array("y", y),
                              heading=as_float_array("heading", heading))
    c, s = np.cos(h), np.sin(h)
    return _out(c * x - s * y), _out(s * x + c * y)


def wrap_angle(angle: float | np.ndarray) -> float | np.ndarray:
    """Wrap an angle to [-pi, pi): (a + pi) mod 2 pi - pi; the one wrap every stage uses (headings, bearings,
    heading errors).

    Parameters
    ----------
    angle : float or ndarray, any shape
        Angle(s) [rad]; the result has the same type and shape.
    """
    if isinstance(angle, np.ndarray):
        return (angle + np.pi) % (2.0 * np.pi) - np.pi
    return (float(angle) + math.pi) % (2.0 * math.pi) - math.pi


def direction_to_heading(d_east: ArrayLike, d_north: ArrayLike) -> Floats:
    """Heading (radians CCW from north, in (-pi, pi]) of a travel direction given as east, north parts."""
    return _out(np.arctan2(-as_float_array("d_east", d_east), as_float_array("d_north", d_north)))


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
    check_method(method)
    lat, lon, lat0, lon0, h = broadcast_named(
        lat=as_float_array("lat", lat, True), lon=as_float_array("lon", lon),
        origin_lat=as_float_array("origin_lat", origin_lat, True),
        origin_lon=as_float_array("origin_lon", origin_lon),
        heading=as_float_array("heading", heading))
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
    """Inverse of [gnss_to_local][ipclab.route.geodesy.gnss_to_local]: metres in a vehicle's frame back to
    latitude and longitude.

    ``method="paper"`` inverts Eq. 10-12. ``method="wgs84"`` returns the point of the ellipsoid whose
    tangent-plane east/north are the given ones: the near intersection of the ellipsoid with the line through
    ``(east, north, 0)`` along the origin's up vector (a quadratic in the up offset), then ECEF -> geodetic.
    Both round trips are exact to rounding (sub-nanometre at campus scale).

    Parameters
    ----------
    x, y : array_like, metres
        x right, y forward of a vehicle at the origin with ``heading`` (east, north when ``heading=0``).
    origin_lat, origin_lon, heading, method
        As in [gnss_to_local][ipclab.route.geodesy.gnss_to_local]; all inputs broadcast together.

    Returns
    -------
    lat, lon : ndarray (broadcast shape) or numpy scalars, degrees
        Longitudes wrapped into [-180, 180).

    Raises
    ------
    ValueError
        As [gnss_to_local][ipclab.route.geodesy.gnss_to_local], and where no inverse exists: "paper" with an
        origin on a pole or a result past a pole; "wgs84" with a point outside the ellipsoid's outline seen
        along the origin's up.
    """
    check_method(method)
    x, y, lat0, lon0, h = broadcast_named(
        x=as_float_array("x", x), y=as_float_array("y", y),
        origin_lat=as_float_array("origin_lat", origin_lat, True),
        origin_lon=as_float_array("origin_lon", origin_lon), heading=as_float_array("heading", heading))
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
