"""LiDAR points to the bird's-eye view and the front view (paper Sec. III-A, Eq. 1-6).

Grid sizes, ranges and channels are collected in [Conventions: projections][conventions-projections].

Both views are image-like float32 arrays (C, H, W). Channels 0..19 are the SemanticKITTI learning
classes, multi-hot (channel c is 1 in a cell where any point of class c falls: Eq. 2 and 6); channel 20
is log(||p|| + eps) of the nearest point in the cell (Eq. 3 and 6), 0 where the cell is empty. The input
sets ``seg`` (channels 0..19), ``dep`` (channel 20) and ``segdep`` (all 21) are the paper's three variants.

Where ipclab reads the paper rather than copies it:

- Eq. 1 as printed indexes rows by x and columns by y. The paper's array (128 x 256, 16 m ahead and 16 m to
  each side) and its figure (car at the bottom centre) mean columns follow x and rows follow y, with row 0
  the farthest, and that is what [bev_indices][ipclab.perception.projection.bev_indices] does.
- Eq. 4 writes theta = atan(y / x), 90 deg straight ahead. The front view is laid out like a camera image,
  left on the left: ipclab uses the azimuth alpha = atan2(-x, y) (0 straight ahead, positive to the left)
  and column 0 at alpha = +90 deg. Only points in front (y > 0) count.
- Padding the HDL-32E's -30.67..+10.67 deg by half a beam step on both sides would put every beam on a row
  *boundary* (and some beams in neighbouring rows). ipclab keeps the same 64 rows of half a beam step each
  but shifts the window a quarter step, so each beam sits in the centre of an even row (0, 2, ..., 62) and
  the odd rows are the "vacant regions" the atrous convolutions are for. See
  [ProjectionConfig][ipclab.perception.projection.ProjectionConfig].

The module reads in the order of the maths: the grids of both views and the cell each point falls in
([ProjectionConfig][ipclab.perception.projection.ProjectionConfig],
[bev_indices][ipclab.perception.projection.bev_indices],
[front_indices][ipclab.perception.projection.front_indices]; Eq. 1, 4-5), then what is written into the cells
(Eq. 2-3, 6), then TransFuser's two-bin histogram.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from ipclab.perception.classes import CLASS_COLORS, NUM_CLASSES

# Velodyne HDL-32E laser elevations in firing order [deg] (docs: Conventions, sensors).
HDL32E_ELEVATIONS_DEG = np.array((
    -30.67, -9.33, -29.33, -8.00, -28.00, -6.67, -26.67, -5.33, -25.33, -4.00, -24.00, -2.67, -22.67, -1.33,
    -21.33, 0.00, -20.00, 1.33, -18.67, 2.67, -17.33, 4.00, -16.00, 5.33, -14.67, 6.67, -13.33, 8.00,
    -12.00, 9.33, -10.67, 10.67,
))  # fmt: skip
HDL32E_ELEVATIONS_DEG.flags.writeable = False  # one home for the sensor's geometry: read it, never change it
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


INPUT_SETS = ("seg", "dep", "segdep")
VIEWS = ("front", "bev", "both")  # which views a network reads: the front view, the BEV, or both (Table 4)
DEPTH_CHANNEL = NUM_CLASSES  # channel 20 of segdep


@dataclass(frozen=True)
class HistogramConfig:
    """TransFuser's 2-bin LiDAR histogram (the paper's density baseline;
    [Conventions: projections][conventions-projections]).

    TransFuser (2022) splits the points at z = -2.3 m in a sensor frame whose LiDAR is mounted 2.5 m high,
    that is 0.2 m above the ground. ipclab stores the two numbers separately so the split keeps its meaning
    on a lower sensor: pass ``sensor_height`` of the rig (e.g.
    ``ipclab.perception.synthetic_street.LIDAR_HEIGHT``). The defaults reproduce TransFuser's split exactly.
    [HistogramConfig.authors][ipclab.perception.projection.HistogramConfig.authors] is the DeepIPCv2 authors'
    grid for their TransFuser and late-fusion baselines (2 x 128 x 256).
    """

    pixels_per_meter: float = 8.0  # [px/m] 256 px over 32 m (rows; columns too unless ``columns`` is set)
    x_max: float = 16.0  # [m] columns span x in [-16, 16) (or [x_min, x_max))
    y_max: float = 32.0  # [m] rows span forward y in [y_min, 32), row 0 farthest
    max_count: int = 5  # points per pixel at which the density saturates (then divided by it)
    sensor_height: float = 2.5  # [m] TransFuser's LiDAR height above the ground
    split_above_ground: float = 0.2  # [m] height of the split above the ground
    y_min: float = 0.0  # [m] forward distance where the nearest row starts
    x_min: float | None = None  # [m] left edge of column 0; None: -x_max (a symmetric grid)
    columns: int | None = None  # number of columns over [x_min, x_max); None: square pixels

    @classmethod
    def authors(cls) -> HistogramConfig:
        """The DeepIPCv2 authors' histogram for their camera-LiDAR baselines: 128 x 256, the size of the
        camera image it is fused with.

        Rows: forward y from 1.25 m (bottom edge of row 127) to 9.25 m (top edge of row 0), 16 rows per m
        (their code halves TransFuser's 16 m cover area to 8 m). Columns: x from -16 m to +17 m, 256 equal
        columns of 33/256 = 0.1289 m (one metre more on the right than on the left). Split at the sensor's
        own plane, z = 0: channel 0 holds z <= 0, channel 1 z > 0 (both heights are measured from the
        sensor, so ``split_z`` is 0 whatever its mount height). Counts capped at 5 and divided by 5.
        """
        return cls(pixels_per_meter=16.0, x_max=17.0, y_max=9.25, sensor_height=0.0, split_above_ground=0.0,
                   y_min=1.25, x_min=-16.0, columns=256)

    @property
    def split_z(self) -> float:
        """[m] z of the split in the sensor/ego frame (-2.3 m by default)."""
        return self.split_above_ground - self.sensor_height

    @property
    def x_left(self) -> float:
        """[m] left edge of column 0 (-16 m by default)."""
        return -self.x_max if self.x_min is None else self.x_min

    @property
    def column_scale(self) -> float:
        """[columns/m] ``pixels_per_meter`` for square pixels, else columns / (x_max - x_left)."""
        return self.pixels_per_meter if self.columns is None else self.columns / (self.x_max - self.x_left)

    @property
    def shape(self) -> tuple[int, int]:
        rows = round((self.y_max - self.y_min) * self.pixels_per_meter)
        if self.columns is not None:
            return rows, self.columns
        return rows, round((self.x_max - self.x_left) * self.pixels_per_meter)


class Views(NamedTuple):
    """Both projections of one scan."""

    front: np.ndarray  # (C, 64, 512) float32
    bev: np.ndarray  # (C, 128, 256) float32


def input_channels(inputs: str) -> int:
    """Number of channels of an input set: ``seg`` 20, ``dep`` 1, ``segdep`` 21."""
    if inputs not in INPUT_SETS:
        raise ValueError(f"inputs must be one of {', '.join(INPUT_SETS)}, got {inputs!r}")
    return {"seg": NUM_CLASSES, "dep": 1, "segdep": NUM_CLASSES + 1}[inputs]


# ---------------------------------------------------------------------------------------- the tensors
def _render(
    cells: np.ndarray,
    inside: np.ndarray,
    r: np.ndarray,
    classes: np.ndarray | None,
    inputs: str,
    shape: tuple[int, int],
    epsilon: float,
) -> np.ndarray:
    """Fill the (C, H, W) tensor from flat cell indices (Eq. 2-3, 6)."""
    size = shape[0] * shape[1]
    out = np.zeros((input_channels(inputs), size), dtype=np.float32)
    if inputs != "dep":
        seg = out[:NUM_CLASSES].reshape(-1)
        seg[cells if classes is None else classes.take(inside) * size + cells] = 1.0  # None: unlabeled
    if inputs != "seg":
        nearest = np.full(size, np.inf, dtype=r.dtype)
        np.minimum.at(nearest, cells, r.take(inside))
        hit = np.flatnonzero(nearest < np.inf)
        out[-1, hit] = np.log(nearest[hit] + epsilon)
    return out.reshape(-1, *shape)


def project_views(
    points: np.ndarray,
    classes: np.ndarray | None = None,
    inputs: str = "segdep",
    config: ProjectionConfig | None = None,
) -> Views:
    """Both views of one scan at once (checks, norms and clean-up done once). See
    [project_bev][ipclab.perception.projection.project_bev]."""
    return _project(points, classes, inputs, config, views=("front", "bev"))


def project_bev(
    points: np.ndarray,
    classes: np.ndarray | None = None,
    inputs: str = "segdep",
    config: ProjectionConfig | None = None,
) -> np.ndarray:
    """Bird's-eye-view tensor of a scan (Eq. 1-3).

    Parameters
    ----------
    points : ndarray, shape (N, 3) or (N, >=4)
        Ego frame (x right, y forward, z up) [m]; extra columns (intensity) are ignored. Rows with NaN or
        infinite coordinates are dropped with a RuntimeWarning saying how many. N = 0 gives zeros.
    classes : ndarray, shape (N,), int, optional
        Learning class 0..19 of each point. None counts every point as class 0, unlabeled.
    inputs : {"seg", "dep", "segdep"}
        Channel set: 20 multi-hot class channels, 1 nearest-point log-depth channel, or both (21).
    config : ProjectionConfig, optional
        Grid geometry; the paper's by default.

    Returns
    -------
    ndarray, shape (C, 128, 256), float32
        Row 0 is 16 m ahead, column 0 is 16 m to the left. Class channels are 0 or 1; the depth channel is
        log(||p|| + 1e-6) of the nearest point in the cell (||p|| in metres), 0 where the cell is empty.
    """
    return _project(points, classes, inputs, config, views=("bev",)).bev


def project_front(
    points: np.ndarray,
    classes: np.ndarray | None = None,
    inputs: str = "segdep",
    config: ProjectionConfig | None = None,
) -> np.ndarray:
    """Front-view tensor of a scan (Eq. 4-6); arguments as
    [project_bev][ipclab.perception.projection.project_bev].

    Returns
    -------
    ndarray, shape (C, 64, 512), float32
        Column 0 is +90 deg (left), column 511 is -90 deg (right); row 0 is the top of the HDL-32E's field
        of view. Only points in front (y > 0) appear.
    """
    return _project(points, classes, inputs, config, views=("front",)).front


def _project(points, classes, inputs, config, views) -> Views:
    input_channels(inputs)  # validates the name before any work
    config = config or ProjectionConfig()
    x, y, z, classes = _prepare(points, classes, stacklevel=3)
    rho, r = _norms(x, y, z)
    front = bev = None
    if "front" in views:
        shape = (config.front_rows, config.front_cols)
        cells, inside = _front_cells(x, y, z, rho, config)
        front = _render(cells, inside, r, classes, inputs, shape, config.depth_epsilon)
    if "bev" in views:
        shape = (config.bev_rows, config.bev_cols)
        cells, inside = _bev_cells(x, y, config)
        bev = _render(cells, inside, r, classes, inputs, shape, config.depth_epsilon)
    return Views(front, bev)


def histogram_bev(points: np.ndarray, config: HistogramConfig | None = None) -> np.ndarray:
    """TransFuser's 2-bin point-density BEV (the paper's comparison representation).

    Parameters
    ----------
    points : ndarray, shape (N, >=3)
        Ego frame [m]; non-finite rows are dropped with a warning.
    config : HistogramConfig, optional

    Returns
    -------
    ndarray, shape (2, rows, cols), float32
        (2, 256, 256) by default, (2, 128, 256) for
        [HistogramConfig.authors][ipclab.perception.projection.HistogramConfig.authors].
        Channel 0 counts points with z <= split_z, channel 1 points above; each count is capped at
        ``max_count`` (5) and divided by it, so values lie in {0, 0.2, ..., 1}. Rows and columns are laid
        out like [project_bev][ipclab.perception.projection.project_bev] (row 0 farthest, column 0 at x =
        x_left, -16 m), 0.125 m a pixel by default.
    """
    config = config or HistogramConfig()
    x, y, z, _ = _prepare(points, None, stacklevel=2)
    rows, cols = config.shape
    col = (x - config.x_left) * config.column_scale  # x - (-16) is bit-identical to x + 16
    ahead = (y - config.y_min) * config.pixels_per_meter
    inside = _inside(col >= 0, col < cols, ahead >= 0, ahead < rows)
    flat = ((rows - 1) - ahead.take(inside).astype(np.int64)) * cols + col.take(inside).astype(np.int64)
    flat += (z.take(inside) > config.split_z) * (rows * cols)
    counts = np.bincount(flat, minlength=2 * rows * cols)
    return (np.minimum(counts, config.max_count) / config.max_count).astype(np.float32).reshape(2, rows, cols)


# ------------------------------------------------------------------------------------------ pictures
# Order in which class channels are painted: later classes cover earlier ones, so objects stay visible
# over the ground they stand on (unlabeled first, then ground, structures and vegetation, poles and signs,
# then vehicles and people).
CLASS_DRAW_ORDER = (0, 17, 12, 10, 9, 11, 13, 14, 15, 16, 18, 19, 4, 5, 1, 3, 2, 8, 7, 6)


def class_image(tensor: np.ndarray, background: tuple[int, int, int] = (0, 0, 0)) -> np.ndarray:
    """RGB picture of the class channels of a projection (``ipclab.perception.classes.CLASS_COLORS``).

    Parameters
    ----------
    tensor : ndarray, shape (20 or 21, H, W)
        A ``seg`` or ``segdep`` projection.
    background : (r, g, b)
        Colour of cells with no point.

    Returns
    -------
    ndarray, shape (H, W, 3), uint8
        Each cell takes the colour of its highest class in ``CLASS_DRAW_ORDER``.
    """
    tensor = np.asarray(tensor)
    if tensor.ndim != 3 or tensor.shape[0] < NUM_CLASSES:
        raise ValueError(f"tensor must have shape (20 or 21, H, W), got {tensor.shape}")
    image = np.empty((*tensor.shape[1:], 3), dtype=np.uint8)
    image[:] = background
    for c in CLASS_DRAW_ORDER:
        image[tensor[c] > 0] = CLASS_COLORS[c]
    return image
