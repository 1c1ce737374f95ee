"""PolarNet's polar bird's-eye grid and its 9 point features (PolarNet, Zhang et al., CVPR 2020, Sec. 3.1-3.2;
the segmenter of the DeepIPCv2 paper, Sec. III-A).

A scan is read in the sensor frame of the PCD files (x forward, y left, z up, metres; the KITTI frame, see
[Conventions: frames][conventions-frames]). Each point becomes polar coordinates (rho, phi, z) with the
released data loader's formulas (PolarSeg ``dataloader/dataset.py``, ``cart2polar`` in
``spherical_dataset``): rho = sqrt(x^2 + y^2) and phi = arctan2(y, x), computed in the scan's own dtype, so
float32 for the float32 scans that PCD and KITTI ``.bin`` files hold (a float64 scan stays float64; integers
and other float widths are taken as float64). The grid covers a fixed volume, rho 3..50 m, phi -pi..pi and
z -3..1.5 m in the released model, split into (480, 360, 32) cells. As in the released PolarNet code the
cell size along each axis is range / (N - 1), not range / N, and a point outside the volume is clipped onto
its edge before its cell is taken, so every point gets a cell. The clip and the division are in float64
(the loader's bounds are float64 arrays, and numpy promotes the float32 coordinates to them):

    index = floor((clip(q, lower, upper) - lower) / cell_size),   cell_size = (upper - lower) / (N - 1)

A point exactly on a cell's lower edge belongs to that cell. Because of the N - 1, the last cell along an
axis can only hold points at the upper bound (or clipped onto it), and whether even those reach it depends
on float rounding of range / (range / (N - 1)): on the released grid that quotient is 478.99999999999994
along rho and 30.999999999999996 along z, so every point at or past 50 m lands in rho cell 478 and every point
at or above 1.5 m in z cell 30 (cells 479 and 31 stay empty), while along phi it is 359.00000000000006, so
the points at phi = +pi land in cell 359. In float32 those are not only the points straight behind with
y = +0: a phi less than 3.2e-8 rad below +pi rounds to float32 pi = 3.14159274, which is 8.7e-8 above the
float64 pi and is clipped onto it, so it lands in cell 359 too, where a float64 phi would say 358. Near any
other cell edge a float32 rho or phi can likewise round across the edge. Computing the coordinates as the
loader does, ipclab puts every point in the released loader's cell (the weights were trained on that
binning). Phi just below +pi (by more than that rounding) falls in cell N - 2, phi just above -pi in cell 0;
the U-Net's circular padding makes cells 0 and N - 1 along phi neighbours, so the seam behind the vehicle is
seen from both sides.

The 9 features of a point (the released data loader's order) are its offset from its cell's centre in
(rho, phi, z), its (rho, phi, z), its (x, y), and its remission (the PCD's intensity). The offset uses the
unclipped coordinates, so for a point past 50 m it is larger than half a cell: that is how the network can
still tell a far point from one on the 50 m ring.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

RHO_RANGE = (3.0, 50.0)  # [m] horizontal distance covered by the released model's grid
PHI_RANGE = (-math.pi, math.pi)  # [rad] azimuth, atan2(y, x) in the sensor frame (0 straight ahead)
Z_RANGE = (-3.0, 1.5)  # [m] height about the sensor (KITTI's sensor sits 1.73 m above the road)
GRID_SIZE = (480, 360, 32)  # cells along (rho, phi, z) of the released model
NUM_FEATURES = 9  # offset (rho, phi, z), (rho, phi, z), (x, y), remission
FEATURE_NAMES = ("d_rho", "d_phi", "d_z", "rho", "phi", "z", "x", "y", "remission")


@dataclass(frozen=True)
class PolarGrid:
    """The fixed polar volume and its cell counts (defaults: the released PolarNet's SemanticKITTI grid).

    Attributes
    ----------
    size : tuple of 3 int
        Cells along (rho, phi, z); each at least 2, because the cell size is range / (N - 1).
    rho_range : tuple of 2 float
        [m] lower and upper horizontal distance.
    phi_range : tuple of 2 float
        [rad] lower and upper azimuth.
    z_range : tuple of 2 float
        [m] lower and upper height in the sensor frame.
    """

    size: tuple[int, int, int] = GRID_SIZE
    rho_range: tuple[float, float] = RHO_RANGE
    phi_range: tuple[float, float] = PHI_RANGE
    z_range: tuple[float, float] = Z_RANGE

    def __post_init__(self) -> None:
        size = tuple(self.size)
        if len(size) != 3 or not all(isinstance(n, int) and not isinstance(n, bool) and n >= 2 for n in size):
            raise ValueError(f"grid size must be 3 integers >= 2 (rho, phi, z), got {self.size!r}")
        object.__setattr__(self, "size", size)
        for name in ("rho_range", "phi_range", "z_range"):
            lo, hi = (float(v) for v in getattr(self, name))
            if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
                raise ValueError(f"{name} must be two finite numbers, lower < upper, got "
                                 f"{getattr(self, name)!r}")
            object.__setattr__(self, name, (lo, hi))

    @property
    def lower(self) -> np.ndarray:
        """(3,) lower bounds (rho [m], phi [rad], z [m])."""
        return np.array([self.rho_range[0], self.phi_range[0], self.z_range[0]])

    @property
    def upper(self) -> np.ndarray:
        """(3,) upper bounds (rho [m], phi [rad], z [m])."""
        return np.array([self.rho_range[1], self.phi_range[1], self.z_range[1]])

    @property
    def cell_size(self) -> np.ndarray:
        """(3,) cell size (rho [m], phi [rad], z [m]) = range / (N - 1), as the released code has it."""
        return (self.upper - self.lower) / (np.array(self.size) - 1)

    def cell_centres(self, index: np.ndarray) -> np.ndarray:
        """Centres (rho, phi, z) of cells ``index`` (K, 3) int: (index + 0.5) * cell_size + lower, (K, 3)."""
        return (np.asarray(index, dtype=np.float64) + 0.5) * self.cell_size + self.lower

    def to_dict(self) -> dict:
        return {"size": list(self.size), "rho_range": list(self.rho_range), "phi_range": list(self.phi_range),
                "z_range": list(self.z_range)}

    @classmethod
    def from_dict(cls, data: dict) -> PolarGrid:
        return cls(tuple(int(v) for v in data["size"]), tuple(data["rho_range"]), tuple(data["phi_range"]),
                   tuple(data["z_range"]))


class PolarVoxels(NamedTuple):
    """One scan on the polar grid ([polar_voxelize][ipclab.polarnet.voxel.polar_voxelize])."""

    index: np.ndarray  # (N, 3) int64 cell (rho, phi, z) of each point, each in 0 .. size - 1
    features: np.ndarray  # (N, 9) float32, FEATURE_NAMES


def check_points(points: np.ndarray) -> np.ndarray:
    """Check a scan and give it in the dtype its polar coordinates are computed in.

    Parameters
    ----------
    points : ndarray, shape (N, 4)
        x, y, z [m], remission; N >= 1, all finite.

    Returns
    -------
    ndarray, shape (N, 4)
        ``points`` itself when it is float32 or float64 (the released loader computes rho and phi in the
        scan's own dtype), else a float64 copy (integers, float16, long double).

    Raises
    ------
    ValueError
        If ``points`` is not (N, 4), not real numbers, empty, or holds NaN or infinite values.
    """
    points = np.asarray(points)
    if points.ndim != 2 or points.shape[1] != 4:
        raise ValueError(f"points must have shape (N, 4) (x, y, z, remission), got {points.shape}")
    if points.dtype.kind not in "fiu":
        raise ValueError(f"points must be real numbers, got dtype {points.dtype}")
    if len(points) == 0:
        raise ValueError("the scan is empty: PolarNet needs at least one point, got shape (0, 4)")
    points = points.astype(polar_dtype(points.dtype), copy=False)
    finite = np.isfinite(points)
    if not finite.all():
        row = int(np.nonzero(~finite.all(axis=1))[0][0])
        raise ValueError(f"points must be finite; row {row} is {points[row].tolist()} "
                         f"({int((~finite.all(axis=1)).sum())} of {len(points)} rows are not)")
    return points


def polar_dtype(dtype: np.dtype | type) -> np.dtype:
    """The dtype a scan of ``dtype`` has its (rho, phi, z) computed in: float32 and float64 keep theirs, any
    other number type becomes float64."""
    dtype = np.dtype(dtype)
    return dtype if dtype in (np.dtype(np.float32), np.dtype(np.float64)) else np.dtype(np.float64)


def cart_to_polar(xyz: np.ndarray) -> np.ndarray:
    """(rho, phi, z) of points given as x, y, z [m], with the released loader's formulas in their own dtype.

    Parameters
    ----------
    xyz : ndarray, shape (N, >=3)
        x, y, z [m] (further columns are ignored).

    Returns
    -------
    ndarray, shape (N, 3)
        rho = sqrt(x^2 + y^2) [m], phi = arctan2(y, x) [rad], z [m], in ``xyz``'s dtype when it is float32
        or float64 ([polar_dtype][ipclab.polarnet.voxel.polar_dtype]), so a float32 scan gets the float32
        values PolarSeg's ``cart2polar`` gives, rounding included.
    """
    xyz = np.asarray(xyz)
    xyz = xyz.astype(polar_dtype(xyz.dtype), copy=False)
    x, y = xyz[:, 0], xyz[:, 1]
    return np.stack([np.sqrt(x ** 2 + y ** 2), np.arctan2(y, x), xyz[:, 2]], axis=1)


def grid_index(polar: np.ndarray, grid: PolarGrid) -> np.ndarray:
    """Cell of each point: floor((clip(q, lower, upper) - lower) / cell_size).

    Parameters
    ----------
    polar : ndarray, shape (N, 3)
        (rho [m], phi [rad], z [m]), any float dtype; taken to float64 (exactly, for float32) before the clip,
        as numpy does in the released loader.
    grid : PolarGrid

    Returns
    -------
    ndarray, shape (N, 3), int64
        (rho, phi, z) cell, each in 0 .. size - 1 (clipped points land in the edge cells; see the module
        docstring for which one at the upper bound).
    """
    q = np.clip(np.asarray(polar, dtype=np.float64), grid.lower, grid.upper)
    index = np.floor((q - grid.lower) / grid.cell_size).astype(np.int64)
    return np.minimum(index, np.array(grid.size) - 1)  # a guard: float rounding could give N at the bound


def polar_voxelize(points: np.ndarray, grid: PolarGrid | None = None) -> PolarVoxels:
    """Put one scan on the polar grid and compute PolarNet's 9 point features.

    Parameters
    ----------
    points : ndarray, shape (N, 4)
        x, y, z [m] in the sensor frame (x forward, y left, z up) and remission, N >= 1, all finite. Its
        (rho, phi, z) are computed in its own dtype (float32 for a PCD's points; see the module docstring).
    grid : PolarGrid, optional
        Defaults to the released model's grid, ``PolarGrid()``.

    Returns
    -------
    PolarVoxels
        ``index`` (N, 3) int64 cells and ``features`` (N, 9) float32: offset from the cell centre in
        (rho [m], phi [rad], z [m]), (rho, phi, z), (x, y) [m], remission.

    Raises
    ------
    ValueError
        If ``points`` is not (N, 4), is empty or holds NaN or infinite values.
    """
    grid = grid or PolarGrid()
    points = check_points(points)
    polar = cart_to_polar(points)
    index = grid_index(polar, grid)
    offset = polar - grid.cell_centres(index)
    features = np.concatenate([offset, polar, points[:, :2], points[:, 3:4]], axis=1).astype(np.float32)
    return PolarVoxels(index, features)


def voxel_labels(index: np.ndarray, labels: np.ndarray,
                 num_labels: int = 20) -> tuple[np.ndarray, np.ndarray]:
    """The majority label of every occupied cell, as the released training code makes its targets.

    Parameters
    ----------
    index : ndarray, shape (N, 3), int
        Cells of the points ([polar_voxelize][ipclab.polarnet.voxel.polar_voxelize]).
    labels : ndarray, shape (N,), int
        Learning class 0..num_labels - 1 of each point (0 = unlabeled counts as a vote too, so a cell
        that is mostly unlabeled gets 0, which training ignores).
    num_labels : int

    Returns
    -------
    cells : ndarray, shape (K, 3), int64
        The distinct occupied cells, in lexicographic (rho, phi, z) order.
    majority : ndarray, shape (K,), int64
        The most frequent label of each cell's points (ties: the smaller label).
    """
    index = np.asarray(index, dtype=np.int64)
    labels = np.asarray(labels, dtype=np.int64)
    if index.ndim != 2 or index.shape[1] != 3 or labels.shape != (len(index),):
        raise ValueError(f"index must be (N, 3) and labels (N,), got {index.shape} and {labels.shape}")
    cells, inverse = np.unique(index, axis=0, return_inverse=True)
    votes = np.zeros((len(cells), num_labels), dtype=np.int64)
    np.add.at(votes, (inverse.reshape(-1), labels), 1)
    return cells, votes.argmax(axis=1)
