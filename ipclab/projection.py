"""LiDAR points to the bird's-eye view and the front view (paper Sec. III-A, Eq. 1-6).

Grid sizes, ranges and channels are collected in [Conventions: projections][conventions-projections].

Both views are image-like float32 arrays (C, H, W). Channels 0..19 are the SemanticKITTI learning
classes, multi-hot (channel c is 1 in a cell where any point of class c falls: Eq. 2 and 6); channel 20
is log(||p|| + eps) of the nearest point in the cell (Eq. 3 and 6), 0 where the cell is empty. The input
sets ``seg`` (channels 0..19), ``dep`` (channel 20) and ``segdep`` (all 21) are the paper's three variants.

Where ipclab reads the paper rather than copies it:

- Eq. 1 as printed indexes rows by x and columns by y. The paper's array (128 x 256, 16 m ahead and 16 m to
  each side) and its figure (car at the bottom centre) mean columns follow x and rows follow y, with row 0
  the farthest, and that is what [bev_indices][ipclab.projection_grid.bev_indices] does.
- Eq. 4 writes theta = atan(y / x), 90 deg straight ahead. The front view is laid out like a camera image,
  left on the left: ipclab uses the azimuth alpha = atan2(-x, y) (0 straight ahead, positive to the left)
  and column 0 at alpha = +90 deg. Only points in front (y > 0) count.
- Padding the HDL-32E's -30.67..+10.67 deg by half a beam step on both sides would put every beam on a row
  *boundary* (and some beams in neighbouring rows). ipclab keeps the same 64 rows of half a beam step each
  but shifts the window a quarter step, so each beam sits in the centre of an even row (0, 2, ..., 62) and
  the odd rows are the "vacant regions" the atrous convolutions are for. See
  [ProjectionConfig][ipclab.projection_grid.ProjectionConfig].

The grid geometry and the cell of each point (Eq. 1, 4-5) live in [ipclab.projection_grid][]; its
public names (``ProjectionConfig``, ``bev_indices``, ``front_indices``, ``HDL32E_ELEVATIONS_DEG``, ...)
are also importable from here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ipclab.io import CLASS_COLORS, NUM_CLASSES
from ipclab.projection_grid import (  # noqa: F401  (re-exported; these now live in ipclab.projection_grid)
    HDL32E_BEAM_STEP,
    HDL32E_ELEVATIONS_DEG,
    ProjectionConfig,
    _bev_cells,
    _front_cells,
    _inside,
    _norms,
    _prepare,
    bev_indices,
    front_indices,
)

INPUT_SETS = ("seg", "dep", "segdep")
DEPTH_CHANNEL = NUM_CLASSES  # channel 20 of segdep


@dataclass(frozen=True)
class HistogramConfig:
    """TransFuser's 2-bin LiDAR histogram (the paper's density baseline;
    [Conventions: projections][conventions-projections]).

    TransFuser (2022) splits the points at z = -2.3 m in a sensor frame whose LiDAR is mounted 2.5 m high,
    that is 0.2 m above the ground. ipclab stores the two numbers separately so the split keeps its meaning
    on a lower sensor: pass ``sensor_height`` of the rig (e.g. ``ipclab.scenes.LIDAR_HEIGHT``). The
    defaults reproduce TransFuser's split exactly.
    [HistogramConfig.authors][ipclab.projection.HistogramConfig.authors] is the DeepIPCv2 authors' grid for
    their TransFuser and late-fusion baselines (2 x 128 x 256).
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
    [project_bev][ipclab.projection.project_bev]."""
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
    """Front-view tensor of a scan (Eq. 4-6); arguments as [project_bev][ipclab.projection.project_bev].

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
        [HistogramConfig.authors][ipclab.projection.HistogramConfig.authors].
        Channel 0 counts points with z <= split_z, channel 1 points above; each count is capped at
        ``max_count`` (5) and divided by it, so values lie in {0, 0.2, ..., 1}. Rows and columns are laid
        out like [project_bev][ipclab.projection.project_bev] (row 0 farthest, column 0 at x = x_left,
        -16 m), 0.125 m a pixel by default.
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
    """RGB picture of the class channels of a projection (``ipclab.io.CLASS_COLORS``).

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
