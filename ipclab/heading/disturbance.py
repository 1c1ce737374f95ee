"""A magnetic disturbance seen by what it does to the field's length and dip, before the heading update.

The Earth's field at a place has one length F and one dip I (46.98 uT and 48.74 deg at the campus,
[ipclab.heading.field][]) whatever the vehicle's heading; a calibrated magnetometer levelled by a correct tilt
reads both at every heading. A steel structure nearby adds its own field, which changes the direction the
heading is read from and, unless it happens to be horizontal and at right angles to the Earth's, the length
and the dip as well. The heading EKF's chi-square gate ([ipclab.heading.ekf.HeadingEKF.mag_update][]) only
sees a disturbance once the heading it bends disagrees with the gyro's prediction, so a slow one gets in
while the filter's covariance is still wide; the field's length and dip see it from the first reading. This
is the test of the "quasi-static field" detectors of the attitude literature (e.g. Fan, Li, Liu, "Adaptive
magnetometer-aided attitude estimation", Sensors 17(8), 2017; Roetenberg et al., "Compensation of magnetic
disturbances improves inertial and magnetic sensing of human body segment orientation", IEEE TNSRE 13(3),
2005, who also use the norm and the dip).

[field_disturbed][ipclab.heading.disturbance.field_disturbed] flags a reading when its length or its dip
leaves the reference (the standstill's, [ipclab.heading.standstill][]) by more than ``sigmas`` widths, each
width the magnetometer's noise together with a tolerance for what a calibration leaves (a residual soft iron
changes the length with the heading, a tilted magnetometer the dip):
[FieldCheck][ipclab.heading.disturbance.FieldCheck].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ipclab.heading.standstill import field_norm_and_dip


@dataclass(frozen=True)
class FieldCheck:
    """Thresholds of [field_disturbed][ipclab.heading.disturbance.field_disturbed].

    Attributes
    ----------
    norm_tolerance : float
        [-] fraction of the reference length a reading may differ by without a disturbance (a residual soft
        iron of 2 deg changes the length by up to 1.4 uT, 3 %).
    dip_tolerance : float
        [rad] dip difference allowed likewise (a magnetometer tilted 2 deg against the accelerometer, a tilt
        estimate off by a few tenths).
    sigmas : float
        Widths beyond which a reading is flagged.
    """

    norm_tolerance: float = 0.03  # [-] chosen on validation drives (benchmarks/bench_heading.py --validate)
    dip_tolerance: float = math.radians(2.0)  # [rad] likewise
    sigmas: float = 3.0

    def __post_init__(self) -> None:
        for name in ("norm_tolerance", "dip_tolerance", "sigmas"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"FieldCheck.{name} must be finite and > 0, got {v}")


def field_disturbed(mag: ArrayLike, roll: ArrayLike, pitch: ArrayLike, reference_norm: float,
                    reference_dip: float, mag_noise_std: float,
                    check: FieldCheck | None = None) -> np.ndarray:
    """Flag calibrated magnetometer readings whose field length or dip is not the reference's.

    With ``s_m`` the per-axis noise, the length of a reading scatters by ``s_m`` and its dip by ``s_m / F``;
    a reading is flagged when

    ```text
    |F_k - F_ref| > sigmas sqrt(s_m^2 + (norm_tolerance F_ref)^2)   or
    |I_k - I_ref| > sigmas sqrt((s_m / F_ref)^2 + dip_tolerance^2).
    ```

    Parameters
    ----------
    mag : ndarray, shape (N, 3)
        Calibrated field [uT], FLU body frame.
    roll, pitch : ndarray, shape (N,)
        [rad] tilt to level it with.
    reference_norm : float
        F_ref [uT] > 0.
    reference_dip : float
        I_ref [rad].
    mag_noise_std : float
        s_m [uT] >= 0.
    check : FieldCheck, optional

    Returns
    -------
    ndarray of bool, shape (N,)
        True where the reading is disturbed.
    """
    c = FieldCheck() if check is None else check
    if not (math.isfinite(reference_norm) and reference_norm > 0 and math.isfinite(reference_dip)):
        raise ValueError(f"field_disturbed needs a finite reference length > 0 uT and dip, got "
                         f"{reference_norm}, {reference_dip}")
    if not (math.isfinite(mag_noise_std) and mag_noise_std >= 0):
        raise ValueError(f"field_disturbed: mag_noise_std must be finite and >= 0 uT, got {mag_noise_std}")
    norm, dip = field_norm_and_dip(mag, roll, pitch)
    width_norm = math.hypot(mag_noise_std, c.norm_tolerance * reference_norm)
    width_dip = math.hypot(mag_noise_std / reference_norm, c.dip_tolerance)
    return (np.abs(norm - reference_norm) > c.sigmas * width_norm) | \
        (np.abs(dip - reference_dip) > c.sigmas * width_dip)
