"""The magnetometer residual that [ipclab.heading.ekf.HeadingEKF][] can learn: what a calibration leaves
behind.

The bearing theta_ro of Eq. 12 (paper Section III-A) comes from a calibrated magnetometer, and a
calibration is never exact or for ever. After the ellipsoid fit of [ipclab.heading.imu.fit_ellipsoid][], the
calibrated field is still ``m = (I + E) u + h`` for a small residual soft iron E (2 x 2 here, in the
levelled horizontal plane) and a small residual offset h [uT] (hard iron, and the part of the large vertical
field that a tilted sensor or a soft-iron row xz, yz turns into the horizontal plane). The horizontal field
``u = H [cos psi_m, -sin psi_m]`` (forward, left; psi_m = psi + D the magnetic heading, H the horizontal
intensity) then turns by the small angle ``(u x delta_m) / H^2``, and the heading of the magnetometer is off
by a Fourier series in psi_m (first order in E and h / H):

```text
z - psi = c0 + a1 cos(psi_m) + b1 sin(psi_m) + a2 cos(2 psi_m) + b2 sin(2 psi_m)
a1 = -h_y / H          b1 = -h_x / H                  (hard iron: one cycle per turn)
a2 = -E_xy_sym         b2 = -(E_xx - E_yy) / 2        (symmetric soft iron: two cycles per turn)
c0 = -(E_yx - E_xy) / 2                               (antisymmetric soft iron = a yaw misalignment)
```

The isotropic part of E only scales the field and does not turn it. The heading filter augments its state
with the coefficients (``offset`` = c0, ``cos1``, ``sin1``, ``cos2``, ``sin2``) and the measurement becomes
``z = psi + g(psi)``, linear in them.

**Observability.** The gyro tells the filter how much the heading changed, not where it is. At a constant
heading the magnetometer measures one number, ``psi + g(psi)``: every coefficient trades one for one against
the heading and nothing separates them. Only as the heading sweeps do cos and sin of psi_m take different
values, and after a turn of a full circle the four harmonics are independent functions the gyro-linked
heading can be fitted against (a half turn separates the first harmonic, not the second well). The offset
c0 never separates from the heading with a magnetometer and a gyro alone: it needs an absolute heading
reference, which [ipclab.heading.course][] gives with the GNSS course.

**Linearisation.** The filter evaluates the basis (and so its Jacobian ``H = [1, 0, basis]``) at a heading
that follows the gyro and is pulled only slowly towards the estimate
(``ipclab.heading.ekf.RESIDUAL_LINEARISATION_TIME``), not at the estimate itself, and leaves out the small
``g'(psi)`` term of the full Jacobian. Evaluated and differentiated at the estimate, the magnetometer's noise
jitters the Jacobian from update to update as if the heading had changed, the filter believes it sees the
residual where it cannot, and the classic EKF failure (false observability) follows: on a still IMU with twice
the assumed noise it moved its heading by 6 deg in a minute while claiming 1.2 deg of uncertainty.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ipclab.heading.field import CAMPUS_HORIZONTAL_FIELD

RESIDUAL_NAMES = ("offset", "cos1", "sin1", "cos2", "sin2")  # coefficient order: c0, a1, b1, a2, b2


def residual_names(harmonics: int, offset: bool) -> tuple[str, ...]:
    """Names of the residual coefficients of a model, in state order.

    Parameters
    ----------
    harmonics : int
        0 (none), 1 (hard iron: ``cos1, sin1``) or 2 (hard and soft iron: also ``cos2, sin2``).
    offset : bool
        Include the constant ``offset`` c0 (observable only with an absolute reference such as GNSS course).

    Returns
    -------
    tuple of str
    """
    if harmonics not in (0, 1, 2):
        raise ValueError(f"residual harmonics must be 0, 1 or 2, got {harmonics!r}")
    return (("offset",) if offset else ()) + RESIDUAL_NAMES[1:1 + 2 * harmonics]


def residual_basis(psi_m: float, harmonics: int, offset: bool) -> tuple[list[float], list[float]]:
    """Basis functions of the heading residual at one magnetic heading, and their derivatives.

    Parameters
    ----------
    psi_m : float
        Magnetic heading psi + D [rad].
    harmonics, offset
        As in [residual_names][ipclab.heading.residual.residual_names].

    Returns
    -------
    basis, derivative : list of float, length len(residual_names(harmonics, offset))
        ``[1, cos psi_m, sin psi_m, cos 2 psi_m, sin 2 psi_m]`` (the selected ones) and their derivatives
        with respect to psi_m [1/rad].
    """
    basis, deriv = ([1.0], [0.0]) if offset else ([], [])
    if harmonics >= 1:
        c, s = math.cos(psi_m), math.sin(psi_m)
        basis += [c, s]
        deriv += [-s, c]
        if harmonics == 2:
            c2, s2 = c * c - s * s, 2.0 * s * c
            basis += [c2, s2]
            deriv += [-2.0 * s2, 2.0 * c2]
    return basis, deriv


def residual_heading_error(coefficients: ArrayLike, psi_m: ArrayLike, harmonics: int,
                           offset: bool) -> np.ndarray:
    """The heading error ``g(psi_m)`` a set of residual coefficients predicts [rad].

    Parameters
    ----------
    coefficients : ndarray, shape (R,) or (N, R)
        In the order of [residual_names][ipclab.heading.residual.residual_names] [rad].
    psi_m : float or ndarray, shape (N,)
        Magnetic heading [rad].
    harmonics, offset
        The model.

    Returns
    -------
    ndarray, shape (N,) (or scalar)
    """
    names = residual_names(harmonics, offset)
    c = np.asarray(coefficients, float)
    if c.shape[-1:] != (len(names),):
        raise ValueError(f"coefficients must have {len(names)} values {names} in the last axis, "
                         f"got {c.shape}")
    p = np.asarray(psi_m, float)
    funcs = {"offset": np.ones_like(p), "cos1": np.cos(p), "sin1": np.sin(p), "cos2": np.cos(2 * p),
             "sin2": np.sin(2 * p)}
    return sum(c[..., k] * funcs[n] for k, n in enumerate(names))


def distortion_to_residual(hard_iron_xy: ArrayLike = (0.0, 0.0), soft_iron_xy: ArrayLike | None = None,
                           horizontal_field: float = CAMPUS_HORIZONTAL_FIELD) -> dict[str, float]:
    """Residual coefficients (first order) of a horizontal offset and soft iron left after calibration.

    Parameters
    ----------
    hard_iron_xy : ndarray, shape (2,)
        Offset h in the levelled body frame (forward, left) [uT].
    soft_iron_xy : ndarray, shape (2, 2), optional
        Residual soft iron E, calibrated field = (I + E) true field [-]; none = 0.
    horizontal_field : float
        Horizontal intensity H [uT] (the campus's 30.983 uT by default, WMM2025).

    Returns
    -------
    dict
        ``{"offset", "cos1", "sin1", "cos2", "sin2"}`` [rad], the formulas of the module docstring.
    """
    h = np.asarray(hard_iron_xy, float)
    e = np.zeros((2, 2)) if soft_iron_xy is None else np.asarray(soft_iron_xy, float)
    if h.shape != (2,) or e.shape != (2, 2):
        raise ValueError(f"hard_iron_xy must have shape (2,) and soft_iron_xy (2, 2), got {h.shape}, "
                         f"{e.shape}")
    if not (math.isfinite(horizontal_field) and horizontal_field > 0):
        raise ValueError(f"horizontal_field must be finite and > 0 uT, got {horizontal_field}")
    return {"offset": -(e[1, 0] - e[0, 1]) / 2.0, "cos1": -h[1] / horizontal_field,
            "sin1": -h[0] / horizontal_field, "cos2": -(e[0, 1] + e[1, 0]) / 2.0,
            "sin2": -(e[0, 0] - e[1, 1]) / 2.0}


def residual_to_hard_iron(cos1: float, sin1: float,
                          horizontal_field: float = CAMPUS_HORIZONTAL_FIELD) -> np.ndarray:
    """The horizontal offset (forward, left) [uT] a first harmonic ``(a1, b1)`` [rad] stands for.

    The inverse of [distortion_to_residual][ipclab.heading.residual.distortion_to_residual]:
    ``h = -H [b1, a1]``.
    """
    return -horizontal_field * np.array([sin1, cos1], float)
