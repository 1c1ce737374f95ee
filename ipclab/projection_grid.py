"""The grids of the two LiDAR views: their geometry, and which cell each point falls in (paper Sec. III-A,
Eq. 1 and 4-5).

[ProjectionConfig][ipclab.projection_grid.ProjectionConfig] holds the geometry of both grids (the paper's
by default: BEV 128 x 256 cells of 0.125 m, front view 64 x 512 over 180 deg of azimuth and the HDL-32E's
elevations, ``HDL32E_ELEVATIONS_DEG``); [bev_indices][ipclab.projection_grid.bev_indices] (Eq. 1) and
[front_indices][ipclab.projection_grid.front_indices] (Eq. 4-5) give each point's row and column. Sizes are
collected in [Conventions: projections][conventions-projections].

The tensors filled from these cells (Eq. 2-3 and 6), and the notes on where ipclab reads the paper's
equations rather than copies them, are in [ipclab.projection][], which also re-exports the public names of
this module.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace

import numpy as np

from ipclab.classes import NUM_CLASSES

# Velodyne HDL-32E laser elevations in firing order [deg] (docs: Conventions, sensors).
HDL32E_ELEVATIONS_DEG = (
    -30.67, -9.33, -29.33, -8.00, -28.00, -6.67, -26.67, -5.33, -25.33, -4.00, -24.00, -2.67, -22.67, -1.33,
    -21.33, 0.00, -20.00, 1.33, -18.67, 2.67, -17.33, 4.00, -16.00, 5.33, -14.67, 6.67, -13.33, 8.00,
    -12.00, 9.33, -10.67, 10.67,
)  # fmt: skip
_HDL_TOP = math.radians(max(HDL32E_ELEVATIONS_DEG))  # [rad] +10.67 deg
_HDL_BOTTOM = math.radians(min(HDL32E_ELEVATIONS_DEG))  # [rad] -30.67 deg
HDL32E_BEAM_STEP = (_HDL_TOP - _HDL_BOTTOM) / 31  # [rad] 1.3335 deg between neighbouring beams


@dataclass(frozen=True)
class ProjectionConfig:
    """Grid geometry of both views; the defaults are the paper's (section III-A).

    Angles are radians, lengths metres.
    """

    bev_rows: int = 128  # H_b: forward cells; row 0 is the farthest (forward is up, as in the paper's figure)
    bev_cols: int = 256  # W_b: lateral cells; column 0 starts at x = -16 m (left)
    bev_cell: float = 0.125  # [m] cell edge: 16 m ahead over 128 rows, 32 m across over 256 columns
    bev_y0: float = 0.0  # [m] forward distance where the nearest row starts (paper 0; reference code 1.25)
    front_rows: int = 64  # H_f: two rows per HDL-32E beam step, so every other row stays vacant
    front_cols: int = 512  # W_f: 180 deg over 512 columns, 0.3516 deg a column
    front_azimuth_left: float = math.pi / 2  # [rad] +90 deg: left edge of column 0 (alpha = atan2(-x, y))
    front_azimuth_right: float = -math.pi / 2  # [rad] -90 deg: right edge of column 511
    # [rad] top edge of row 0: +10.67 deg plus a quarter beam step (10.67 + 0.333 = 11.00 deg), so the top
    # beam lies in the centre of row 0 (padding by half a step, +0.667, puts the beams on row boundaries).
    front_elevation_top: float = _HDL_TOP + HDL32E_BEAM_STEP / 4
    # [rad] bottom edge of row 63: -30.67 deg minus three quarters of a beam step (-31.67 deg): 64 rows of
    # half a beam step, the bottom beam in the centre of row 62.
    front_elevation_bottom: float = _HDL_BOTTOM - 3 * HDL32E_BEAM_STEP / 4
    depth_epsilon: float = 1e-6  # [m] epsilon of Eq. 3, keeps log() finite at the sensor centre

    def __post_init__(self) -> None:
        for name in ("bev_rows", "bev_cols", "front_rows", "front_cols"):
            value = getattr(self, name)
            if not isinstance(value, (int, np.integer)) or value <= 0:
                raise ValueError(f"{name} must be a positive integer, got {value!r}")
        if not self.bev_cell > 0:
            raise ValueError(f"bev_cell must be > 0 m, got {self.bev_cell}")
        if not self.front_azimuth_left > self.front_azimuth_right:
            raise ValueError("front_azimuth_left must be greater than front_azimuth_right (left is positive)")
        if not self.front_elevation_top > self.front_elevation_bottom:
            raise ValueError("front_elevation_top must be greater than front_elevation_bottom")
        if not self.depth_epsilon > 0:
            raise ValueError(f"depth_epsilon must be > 0, got {self.depth_epsilon}")

    @classmethod
    def reference(cls) -> ProjectionConfig:
        """The DeepIPCv2 reference code's BEV: the nearest row starts 1.25 m ahead of the LiDAR."""
        return replace(cls(), bev_y0=1.25)

    @property
    def bev_x_max(self) -> float:
        """[m] x_max of Eq. 1: the BEV spans x in [-x_max, x_max) (16 m)."""
        return self.bev_cols * self.bev_cell / 2

    @property
    def bev_y_max(self) -> float:
        """[m] the far edge of row 0 (y0 + 16 m)."""
        return self.bev_y0 + self.bev_rows * self.bev_cell


# ----------------------------------------------------------------------------------------- input checks
def _prepare(points: np.ndarray, classes: np.ndarray | None, stacklevel: int, drop: bool = True):
    """Check inputs; return contiguous x, y, z and classes (int64 or None) of the finite rows only.

    With ``drop=False`` non-finite rows stay, as NaN in all three coordinates (never inside a grid), silently.
    """
    points = np.asarray(points)
    if points.ndim == 1 and points.size == 0:
        points = points.reshape(0, 3)
    if points.ndim != 2 or points.shape[1] < 3:
        raise ValueError(f"points must have shape (N, 3) or (N, 4), got {points.shape}")
    if points.dtype.kind not in "fiu":
        raise ValueError(f"points must be real numbers, got dtype {points.dtype}")
    if classes is not None:
        classes = np.asarray(classes)
        if classes.shape != (len(points),):
            raise ValueError(f"classes must have shape ({len(points)},) like the points, got {classes.shape}")
        if classes.dtype.kind not in "iu":
            raise ValueError(f"classes must be integers 0..{NUM_CLASSES - 1}, got dtype {classes.dtype}")
        if classes.size and (classes.min() < 0 or classes.max() >= NUM_CLASSES):
            raise ValueError(
                f"classes must lie in 0..{NUM_CLASSES - 1}, got {classes.min()}..{classes.max()}"
            )
    dtype = np.float64 if points.dtype == np.float64 or points.dtype.kind in "iu" else np.float32
    x, y, z = (np.ascontiguousarray(points[:, i], dtype=dtype) for i in range(3))
    finite = np.isfinite(x) & np.isfinite(y) & np.isfinite(z)
    if not drop and not finite.all():
        x, y, z = (np.where(finite, a, np.nan) for a in (x, y, z))  # new arrays, the input stays
    elif not finite.all():
        dropped = len(finite) - int(finite.sum())
        warnings.warn(
            f"dropped {dropped} of {len(finite)} points with NaN or infinite coordinates",
            RuntimeWarning,
            stacklevel=stacklevel + 1,
        )
        x, y, z = x[finite], y[finite], z[finite]
        classes = None if classes is None else classes[finite]
    if len(x) and _largest(x, y, z) > math.sqrt(np.finfo(dtype).max / 4):
        x, y, z = (a.astype(np.float64) for a in (x, y, z))  # squares would overflow: float64 and hypot
    return x, y, z, None if classes is None else classes.astype(np.int64, copy=False)


def _largest(*arrays: np.ndarray) -> float:
    """Largest absolute value in non-empty arrays (min/max reductions: no temporary array)."""
    return float(max(max(a.max(), -a.min()) for a in arrays))


def _norms(x: np.ndarray, y: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Horizontal range rho = ||(x, y)|| and range r = ||(x, y, z)||, computed once for both views."""
    if x.dtype == np.float64 and len(x) and _largest(x, y, z) > 1e150:
        with np.errstate(over="ignore"):
            rho = np.hypot(x, y)
            r = np.minimum(np.hypot(rho, z), np.finfo(np.float64).max)
        return rho, r
    rho2 = x * x
    rho2 += y * y
    r = rho2 + z * z
    return np.sqrt(rho2, out=rho2), np.sqrt(r, out=r)


# ------------------------------------------------------------------------------------------ index maths
def _inside(*conditions: np.ndarray) -> np.ndarray:
    """Positions (int64, increasing) where all boolean conditions hold.

    Gathering with these positions (``a.take(inside)``) gives exactly ``a[mask]``, but boolean-mask
    indexing branches on every element and runs about 7x slower when the points come in random order
    (the mask then has no runs); ``np.flatnonzero`` and ``take`` do not branch.
    """
    mask = conditions[0]
    for condition in conditions[1:]:
        mask &= condition
    return np.flatnonzero(mask)


def _bev_cells(x: np.ndarray, y: np.ndarray, config: ProjectionConfig) -> tuple[np.ndarray, np.ndarray]:
    """Eq. 1: flat cell index row * W + col of the points inside the BEV, and their positions."""
    inv = 1.0 / config.bev_cell
    col = x + config.bev_x_max  # then * inv, in place (the same operations as (x + x_max) * inv)
    col *= inv
    ahead = y - config.bev_y0
    ahead *= inv
    inside = _inside(col >= 0, col < config.bev_cols, ahead >= 0, ahead < config.bev_rows)
    cell = ahead.take(inside).astype(np.int64)
    np.subtract(config.bev_rows - 1, cell, out=cell)  # row, row 0 farthest
    cell *= config.bev_cols
    cell += col.take(inside).astype(np.int64)
    return cell, inside


def _front_cells(
    x: np.ndarray, y: np.ndarray, z: np.ndarray, rho: np.ndarray, config: ProjectionConfig
) -> tuple[np.ndarray, np.ndarray]:
    """Eq. 4-5: flat cell index row * W + col of the points inside the front view, and their positions."""
    col = np.arctan2(-x, y)  # azimuth alpha: 0 straight ahead, positive to the left
    np.subtract(config.front_azimuth_left, col, out=col)  # then scaled to columns, in place
    col *= config.front_cols / (config.front_azimuth_left - config.front_azimuth_right)
    row = np.arctan2(z, rho)  # elevation phi of Eq. 4
    np.subtract(config.front_elevation_top, row, out=row)
    row *= config.front_rows / (config.front_elevation_top - config.front_elevation_bottom)
    inside = _inside(y > 0, col >= 0, col < config.front_cols, row >= 0, row < config.front_rows)
    cell = row.take(inside).astype(np.int64)
    cell *= config.front_cols
    cell += col.take(inside).astype(np.int64)
    return cell, inside


def _indices(flat: np.ndarray, inside: np.ndarray, cols: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    row = np.full(n, -1, dtype=np.int64)
    col = np.full(n, -1, dtype=np.int64)
    row[inside], col[inside] = np.divmod(flat, cols)
    return row, col


def bev_indices(points: np.ndarray, config: ProjectionConfig | None = None) -> tuple[np.ndarray, np.ndarray]:
    """BEV grid indices of Eq. 1 (rows by forward distance, row 0 farthest; columns by x).

    ``col = floor((x + x_max) / (2 x_max) * W_b)``, ``row = H_b - 1 - floor((y - y0) / (y_max - y0) * H_b)``.

    Parameters
    ----------
    points : ndarray, shape (N, >=3)
        Ego frame [m].
    config : ProjectionConfig, optional

    Returns
    -------
    row, col : ndarray, shape (N,), int64
        -1 for points outside x in [-16, 16), y in [y0, y0 + 16), and for non-finite points.
    """
    config = config or ProjectionConfig()
    x, y, _, _ = _prepare(points, None, stacklevel=2, drop=False)
    return _indices(*_bev_cells(x, y, config), config.bev_cols, len(x))


def front_indices(
    points: np.ndarray, config: ProjectionConfig | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Front-view pixel indices of Eq. 4-5.

    ``alpha = atan2(-x, y)``, ``phi = atan2(z, sqrt(x^2 + y^2))``;
    ``col = floor((alpha_left - alpha) / (alpha_left - alpha_right) * W_f)``,
    ``row = floor((phi_top - phi) / (phi_top - phi_bottom) * H_f)`` (row 0 at the top).

    Returns
    -------
    row, col : ndarray, shape (N,), int64
        -1 for points behind (y <= 0), outside the field of view, or non-finite.
    """
    config = config or ProjectionConfig()
    x, y, z, _ = _prepare(points, None, stacklevel=2, drop=False)
    rho, _ = _norms(x, y, z)
    return _indices(*_front_cells(x, y, z, rho, config), config.front_cols, len(x))
