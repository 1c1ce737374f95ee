"""PolarNet's cells and features for float32 points on cell edges and at the +-pi seam, against the released
loader's formulas written out here (PolarSeg ``dataloader/dataset.py``: ``cart2polar`` and
``spherical_dataset.__getitem__`` with ``fixed_volume_space=True``), not computed by ipclab."""

from __future__ import annotations

import math

import numpy as np

from ipclab.polarnet.voxel import PolarGrid, polar_voxelize

# the released loader's defaults: max_volume_space = [50, np.pi, 1.5], min_volume_space = [3, -np.pi, -3]
RELEASED_MAX = np.asarray([50, np.pi, 1.5])
RELEASED_MIN = np.asarray([3, -np.pi, -3])
RELEASED_GRID = np.asarray([480, 360, 32])


def released_polar(xyz: np.ndarray) -> np.ndarray:
    """PolarSeg's ``cart2polar``, verbatim: in the scan's dtype (float32 here)."""
    rho = np.sqrt(xyz[:, 0] ** 2 + xyz[:, 1] ** 2)
    phi = np.arctan2(xyz[:, 1], xyz[:, 0])
    return np.stack((rho, phi, xyz[:, 2]), axis=1)


def released_cells(xyz: np.ndarray) -> np.ndarray:
    """``grid_ind`` of ``spherical_dataset``: floor((clip(xyz_pol, min, max) - min) / intervals)."""
    intervals = (RELEASED_MAX - RELEASED_MIN) / (RELEASED_GRID - 1)
    return np.floor((np.clip(released_polar(xyz), RELEASED_MIN, RELEASED_MAX) - RELEASED_MIN)
                    / intervals).astype(np.int64)


def released_features(xyz: np.ndarray, sig: np.ndarray) -> np.ndarray:
    """``return_fea`` of ``spherical_dataset``, cast to float32 as the released training loop does."""
    intervals = (RELEASED_MAX - RELEASED_MIN) / (RELEASED_GRID - 1)
    xyz_pol = released_polar(xyz)
    grid_ind = released_cells(xyz)
    voxel_centers = (grid_ind.astype(np.float32) + 0.5) * intervals + RELEASED_MIN
    return_xyz = np.concatenate((xyz_pol - voxel_centers, xyz_pol, xyz[:, :2]), axis=1)
    return np.concatenate((return_xyz, sig[..., np.newaxis]), axis=1).astype(np.float32)


def edge_points() -> np.ndarray:
    """Float32 points on every rho, phi and z cell edge of the released grid (and one float32 step either
    side), and at the seam behind the sensor, (M, 4)."""
    rho_step, phi_step, z_step = 47 / 479, 2 * math.pi / 359, 4.5 / 31
    rows = []
    # every rho edge at 8 azimuths; x, y rounded to float32 so sqrt(x^2 + y^2) lands on either side
    for k in range(480):
        for phi in np.linspace(-3.0, 3.0, 8):
            rho = 3.0 + k * rho_step
            rows.append((rho * math.cos(phi), rho * math.sin(phi), 0.0))
    # every phi edge at 6 ranges
    for j in range(360):
        for rho in (4.0, 7.5, 12.0, 20.0, 33.3, 49.0):
            phi = -math.pi + j * phi_step
            rows.append((rho * math.cos(phi), rho * math.sin(phi), -1.0))
    # every z edge
    for i in range(32):
        rows.append((10.0, 1.0, -3.0 + i * z_step))
    # the seam: straight behind, a hair to the left (phi just below +pi) and to the right (just above -pi)
    for rho in (3.5, 5.0, 10.0, 25.0, 49.5):
        for dy in (1e-9, 1e-8, 5e-8, 1e-7, 5e-7, 1e-6):
            rows.append((-rho, dy * rho, 0.0))
            rows.append((-rho, -dy * rho, 0.0))
    xyz = np.asarray(rows, dtype=np.float32)
    up = np.nextafter(xyz, np.float32(np.inf))
    down = np.nextafter(xyz, np.float32(-np.inf))
    xyz = np.concatenate([xyz, up, down])
    remission = np.linspace(0, 1, len(xyz), dtype=np.float32)
    return np.column_stack([xyz, remission])


def test_float32_edge_and_seam_points_land_in_the_released_loaders_cells():
    points = edge_points()
    assert points.dtype == np.float32
    expected = released_cells(points[:, :3])
    got = polar_voxelize(points, PolarGrid()).index
    differ = (got != expected).any(axis=1)
    assert not differ.any(), f"{differ.sum()} of {len(points)} points elsewhere, first {points[differ][:3]}"
    # the test has teeth: binning the same points from float64 coordinates puts many elsewhere
    polar64 = np.stack([np.hypot(points[:, 0].astype(np.float64), points[:, 1]),
                        np.arctan2(points[:, 1].astype(np.float64), points[:, 0]), points[:, 2]], axis=1)
    intervals = (RELEASED_MAX - RELEASED_MIN) / (RELEASED_GRID - 1)
    cells64 = np.floor((np.clip(polar64, RELEASED_MIN, RELEASED_MAX) - RELEASED_MIN) / intervals).astype(int)
    assert (cells64 != expected).any(axis=1).sum() > 100


def test_float32_phi_just_below_pi_is_in_the_last_cell():
    # atan2(1e-8, -5) = pi - 2e-9 in float64 (cell 358), but in float32 it rounds to float32 pi = 3.14159274,
    # above the float64 pi, which the loader clips onto pi: (2 pi) / (2 pi / 359) = 359.00000000000006 -> 359
    points = np.array([[-5.0, 1e-8, 0.0, 0.0], [-5.0, -1e-8, 0.0, 0.0], [-5.0, 1e-6, 0.0, 0.0]],
                      dtype=np.float32)
    assert float(np.arctan2(np.float32(1e-8), np.float32(-5.0))) > math.pi
    assert polar_voxelize(points, PolarGrid()).index[:, 1].tolist() == [359, 0, 358]
    # a float64 scan keeps float64 coordinates: there pi - 2e-9 stays below pi, cell 358
    assert polar_voxelize(points.astype(np.float64), PolarGrid()).index[:, 1].tolist() == [358, 0, 358]


def test_float32_features_are_the_released_loaders_bit_for_bit():
    points = edge_points()
    got = polar_voxelize(points, PolarGrid()).features
    np.testing.assert_array_equal(got, released_features(points[:, :3], points[:, 3]))
