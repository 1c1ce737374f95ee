"""The Earth's magnetic field at the campus, a magnetic dipole's field, and the body-to-world rotation.

The geomagnetic elements the heading estimate of Eq. 12 (paper Section III-A) relies on, and the frames the
simulated 9-axis IMU of [ipclab.heading.imu][] reads them in: the world is ENU (x east, y north, z up), the
IMU body FLU (x forward, y left, z up), attitude Z-Y-X Euler ``R = Rz(heading + pi/2) @ Ry(pitch) @ Rx(roll)``
([Conventions: frames][conventions-frames]; heading counter-clockwise from north).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

# Earth's field at the campus, WMM2025 for late 2026 (docs: Conventions, sensors).
CAMPUS_DECLINATION_DEG = -7.96  # [deg] east of true north (negative: magnetic north lies west)
CAMPUS_INCLINATION_DEG = 48.74  # [deg] below the horizontal (positive: field points down)
CAMPUS_FIELD_NT = 46981.0  # [nT] total intensity
CAMPUS_HORIZONTAL_FIELD = CAMPUS_FIELD_NT * 1e-3 * math.cos(math.radians(CAMPUS_INCLINATION_DEG))  # [uT] H
MU0_OVER_4PI = 1e-7  # [T m / A] magnetic constant / (4 pi), for dipole fields

def earth_field_ned(declination_deg: float = CAMPUS_DECLINATION_DEG,
                    inclination_deg: float = CAMPUS_INCLINATION_DEG,
                    intensity_nt: float = CAMPUS_FIELD_NT) -> np.ndarray:
    """Earth's magnetic field vector in north-east-down coordinates.

    ``B = F [cos I cos D, cos I sin D, sin I]``, the textbook relation between the geomagnetic elements
    (declination D, inclination I, total intensity F) and the field components (X, Y, Z).

    Returns
    -------
    ndarray, shape (3,)
        [north, east, down] in microtesla.
    """
    d, i = math.radians(declination_deg), math.radians(inclination_deg)
    f = intensity_nt * 1e-3  # nT -> uT
    return np.array([f * math.cos(i) * math.cos(d), f * math.cos(i) * math.sin(d), f * math.sin(i)])


def earth_field_enu(declination_deg: float = CAMPUS_DECLINATION_DEG,
                    inclination_deg: float = CAMPUS_INCLINATION_DEG,
                    intensity_nt: float = CAMPUS_FIELD_NT) -> np.ndarray:
    """Earth's magnetic field vector in east-north-up coordinates, microtesla, shape (3,)."""
    n, e, d = earth_field_ned(declination_deg, inclination_deg, intensity_nt)
    return np.array([e, n, -d])


def rotation_body_to_enu(heading: ArrayLike, roll: ArrayLike = 0.0, pitch: ArrayLike = 0.0) -> np.ndarray:
    """Rotation matrices from the FLU body frame to ENU, ``Rz(heading + pi/2) Ry(pitch) Rx(roll)``.

    Parameters
    ----------
    heading, roll, pitch : float or ndarray, broadcastable
        Radians; heading counter-clockwise from north.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``R[..., :, j]`` is body axis j in ENU coordinates.
    """
    psi, th, ph = np.broadcast_arrays(np.asarray(heading, float) + np.pi / 2, np.asarray(pitch, float),
                                      np.asarray(roll, float))
    cy, sy, cp, sp, cr, sr = np.cos(psi), np.sin(psi), np.cos(th), np.sin(th), np.cos(ph), np.sin(ph)
    r = np.empty(psi.shape + (3, 3))
    r[..., 0, 0], r[..., 0, 1], r[..., 0, 2] = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
    r[..., 1, 0], r[..., 1, 1], r[..., 1, 2] = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
    r[..., 2, 0], r[..., 2, 1], r[..., 2, 2] = -sp, cp * sr, cp * cr
    return r


def dipole_field(offset: np.ndarray, moment: np.ndarray) -> np.ndarray:
    """Field of a point magnetic dipole: B = mu0/(4 pi) (3 (m.u) u - m) / r^3 (textbook magnetostatics).

    Parameters
    ----------
    offset : ndarray, shape (..., 3)
        Field points minus the dipole's position [m] (any frame; the result is in the same frame).
    moment : ndarray, shape (3,) or (..., 3)
        Dipole moment m [A m^2].

    Returns
    -------
    ndarray, shape (..., 3)
        Flux density [uT].
    """
    d = np.linalg.norm(offset, axis=-1, keepdims=True)
    u = offset / d
    mu = np.sum(u * moment, axis=-1, keepdims=True)
    return MU0_OVER_4PI * (3.0 * mu * u - moment) / d**3 * 1e6


def as_vectors(value: ArrayLike, name: str) -> np.ndarray:
    """Check a (..., 3) finite float array and return it."""
    a = np.asarray(value, dtype=np.float64)
    if a.ndim == 0 or a.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (3,) or (..., 3), got {a.shape}")
    if a.size == 0:
        raise ValueError(f"{name} must not be empty, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite (no NaN or inf)")
    return a
