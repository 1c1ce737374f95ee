"""BEV and front-view projections (Eq. 1-6), TransFuser's histogram, and the synthetic street.

Expected indices are worked out by hand in the comments: BEV cells are 0.125 m, front-view columns
180/512 = 0.3516 deg, front-view rows half an HDL-32E beam step (41.34 / 31 / 2 = 0.6668 deg) starting
a quarter step (0.3334 deg) above the top beam at +10.67 deg.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from ipclab.perception import classes as learning_classes
from ipclab.perception import projection as P
from ipclab.perception import synthetic_street
from ipclab.perception.projection import ProjectionConfig

ELEVATIONS = np.radians(P.HDL32E_ELEVATIONS_DEG)


def ray_point(azimuth_deg: float, elevation: float, distance: float) -> list[float]:
    """Ego-frame point at azimuth (0 ahead, + left) [deg], elevation [rad], range [m]."""
    a = math.radians(azimuth_deg)
    return [-math.sin(a) * math.cos(elevation) * distance, math.cos(a) * math.cos(elevation) * distance,
            math.sin(elevation) * distance]  # fmt: skip


# ------------------------------------------------------------------------------------------ config
def test_paper_config_geometry():
    c = ProjectionConfig()
    assert (c.bev_rows, c.bev_cols, c.bev_cell, c.bev_y0) == (128, 256, 0.125, 0.0)
    assert (c.bev_x_max, c.bev_y_max) == (16.0, 16.0)
    assert (c.front_rows, c.front_cols) == (64, 512)
    assert math.degrees(c.front_azimuth_left) == pytest.approx(90.0)
    assert math.degrees(c.front_azimuth_right) == pytest.approx(-90.0)
    step = 41.34 / 31  # deg between HDL-32E beams
    assert math.degrees(c.front_elevation_top) == pytest.approx(10.67 + step / 4)  # 11.0034
    assert math.degrees(c.front_elevation_bottom) == pytest.approx(-30.67 - 3 * step / 4)  # -31.6701
    row_height = math.degrees(c.front_elevation_top - c.front_elevation_bottom) / 64
    assert row_height == pytest.approx(step / 2)


def test_reference_preset_moves_bev_forward():
    ref = ProjectionConfig.reference()
    assert ref.bev_y0 == 1.25 and ref.bev_y_max == 17.25
    assert (P.bev_indices(np.array([[0.0, 1.3, 0.0]]), ref)[0] == 127).all()
    assert (P.bev_indices(np.array([[0.0, 1.2, 0.0]]), ref)[0] == -1).all()


@pytest.mark.parametrize("field,value", [("bev_rows", 0), ("bev_cell", -0.1), ("front_cols", 2.5),
                                         ("front_azimuth_left", -2.0), ("depth_epsilon", 0.0)])  # fmt: skip
def test_bad_config_is_refused(field, value):
    with pytest.raises(ValueError, match=field.split("_")[0]):
        ProjectionConfig(**{field: value})


def test_input_channels():
    assert [P.input_channels(i) for i in P.INPUT_SETS] == [20, 1, 21]
    with pytest.raises(ValueError, match="seg, dep, segdep"):
        P.input_channels("rgb")


# ------------------------------------------------------------------------------------- front view
def test_every_hdl32e_beam_has_its_own_row_and_the_rows_between_stay_empty():
    points = np.array([ray_point(0.0, e, 10.0) for e in ELEVATIONS])
    rows, _ = P.front_indices(points)
    # Beams sorted from the top: beam k sits at (k + 1/4) steps below the top edge = row 2k + 0.5.
    order = np.argsort(-ELEVATIONS)
    assert rows[order].tolist() == list(range(0, 64, 2))
    full = synthetic_street.scan_street(azimuth_step=math.radians(0.5), seed=0)
    occupied = P.project_front(full.points, full.classes, "seg").any(axis=(0, 2))
    assert occupied[0::2].all() and not occupied[1::2].any()
    # and each beam's points fall in exactly that beam's row
    beam_rows = P.front_indices(full.points)[0]
    for beam in range(32):
        seen = np.unique(beam_rows[(full.beam == beam) & (beam_rows >= 0)])
        assert seen.tolist() == [rows[beam]]


def test_point_straight_ahead_lands_in_the_middle_columns():
    rows, cols = P.front_indices(np.array([[0.0, 10.0, 0.0], [-0.01, 10.0, 0.0], [0.01, 10.0, 0.0]]))
    assert cols.tolist() == [256, 255, 256]  # azimuth 0 is the boundary between columns 255 and 256
    assert rows.tolist() == [16, 16, 16]  # elevation 0: (11.0034 - 0) / 0.66677 = 16.5
    rows32, cols32 = P.front_indices(np.array([[0.0, 10.0, 0.0]], dtype=np.float32))  # float32 arithmetic
    assert rows32.tolist() == [16] and cols32[0] in (255, 256)


@pytest.mark.parametrize("azimuth,col", [(60.0, 85), (-60.0, 426), (89.9, 0), (-89.9, 511)])
def test_front_columns_by_hand(azimuth, col):
    # col = floor((90 - azimuth) / 180 * 512): 60 deg -> 85.33, -60 deg -> 426.67
    _, cols = P.front_indices(np.array([ray_point(azimuth, 0.0, 5.0)]))
    assert cols[0] == col


def test_points_behind_or_outside_the_front_view_never_appear():
    points = np.array([
        [0.0, -5.0, 0.0],  # behind
        [5.0, 0.0, 0.0],  # exactly to the side (y = 0 does not count)
        ray_point(0.0, math.radians(20.0), 10.0),  # above the field of view
        ray_point(0.0, math.radians(-40.0), 10.0),  # below it
    ])  # fmt: skip
    assert P.front_indices(points)[0].tolist() == [-1, -1, -1, -1]
    assert not P.project_front(points, np.ones(4, dtype=int)).any()


# -------------------------------------------------------------------------------------------- BEV
def test_bev_indices_by_hand():
    points = np.array([
        [-15.9, 0.1, 0.0],  # col floor(0.1 / 0.125) = 0, row 127 - floor(0.1 / 0.125) = 127
        [15.95, 15.95, 0.0],  # col 255, row 127 - 127 = 0
        [0.01, 8.01, -1.0],  # col floor(16.01 / 0.125) = 128, row 127 - floor(64.08) = 63
        [0.0, -0.1, 0.0],  # behind
        [16.0, 5.0, 0.0],  # x = 16 is the open right edge
        [0.0, 16.0, 0.0],  # y = 16 is the open far edge
    ])  # fmt: skip
    rows, cols = P.bev_indices(points)
    assert rows.tolist() == [127, 0, 63, -1, -1, -1]
    assert cols.tolist() == [0, 255, 128, -1, -1, -1]
    bev = P.project_bev(points, np.array([9, 1, 6, 6, 6, 6]))
    assert bev[9, 127, 0] == 1 and bev[1, 0, 255] == 1 and bev[6, 63, 128] == 1
    assert bev[:20].sum() == 3


def test_nearest_point_sets_the_depth_and_classes_are_multi_hot():
    far, near = [1.01, 5.01, -1.5], [1.02, 5.02, 0.5]  # same cell (row 87, col 136)
    expected = math.log(math.sqrt(1.02**2 + 5.02**2 + 0.5**2) + 1e-6)  # log(5.1469) = 1.6384
    for points, classes in (([far, near], [9, 1]), ([near, far], [1, 9])):
        bev = P.project_bev(np.array(points, dtype=np.float32), np.array(classes))
        assert bev.dtype == np.float32 and bev.shape == (21, 128, 256)
        assert bev[20, 87, 136] == pytest.approx(expected, abs=1e-6)
        assert bev[1, 87, 136] == 1 and bev[9, 87, 136] == 1 and bev[:20].sum() == 2
        assert np.count_nonzero(bev[20]) == 1
    # the same in the front view: two points on one ray at 5 m and 20 m
    ray = [ray_point(10.0, math.radians(-5.33), d) for d in (20.0, 5.0)]
    front = P.project_front(np.array(ray), np.array([13, 6]))
    row, col = (int(v[0]) for v in P.front_indices(np.array(ray[:1])))
    assert front[20, row, col] == pytest.approx(math.log(5.0 + 1e-6), abs=1e-6)
    assert front[6, row, col] == 1 and front[13, row, col] == 1


def test_views_follow_the_per_point_loop_and_ignore_point_order():
    # Eq. 2-3 and 6 written as a plain loop over the points (cells from the index functions, checked by hand
    # above): each cell holds the set of its points' classes and the range of its nearest point.
    hand = np.array([
        [1.01, 5.01, -1.5],  # cell row 87, col 136 (as above), the far point: range 5.3264
        [1.02, 5.02, 0.5],  # the nearest point of that cell, range 5.1469 ...
        [1.02, 5.02, 0.5],  # ... an exact duplicate of it with another class ...
        [1.02, 5.02, -0.5],  # ... and a tie at the same range below it
        [0.0, -5.0, 0.0],  # behind: in neither view
        [-16.0, 5.0, 0.0],  # x = -16 is the closed left edge of the BEV: col 0, row 87
        [16.0, 5.0, 0.0],  # x = 16 is outside the BEV, but in the front view (azimuth -72.6 deg)
    ], dtype=np.float32)  # fmt: skip
    street = synthetic_street.scan_street(azimuth_step=math.radians(2.0), seed=4)
    points = np.vstack([hand, street.points])
    classes = np.concatenate([[9, 1, 11, 6, 2, 3, 4], street.classes])
    views = P.project_views(points, classes)
    rows_b, cols_b = P.bev_indices(points)
    assert (rows_b[:7].tolist(), cols_b[:7].tolist()) == ([87] * 4 + [-1, 87, -1], [136] * 4 + [-1, 0, -1])
    for tensor, (rows, cols) in ((views.front, P.front_indices(points)), (views.bev, (rows_b, cols_b))):
        seen: dict[tuple[int, int], set[int]] = {}
        nearest: dict[tuple[int, int], float] = {}
        for (x, y, z), c, row, col in zip(points.tolist(), classes.tolist(), rows, cols, strict=True):
            if row >= 0:
                cell = (int(row), int(col))
                seen.setdefault(cell, set()).add(c)
                nearest[cell] = min(nearest.get(cell, math.inf), math.sqrt(x * x + y * y + z * z))
        occupied = np.argwhere(tensor[:20].any(axis=0))
        assert {tuple(cell) for cell in occupied.tolist()} == set(seen)
        for (row, col), expected in seen.items():
            assert set(np.flatnonzero(tensor[:20, row, col]).tolist()) == expected
            assert tensor[20, row, col] == pytest.approx(math.log(nearest[row, col] + 1e-6), abs=2e-6)
    assert set(np.flatnonzero(views.bev[:20, 87, 136]).tolist()) == {1, 6, 9, 11}
    assert views.bev[20, 87, 136] == pytest.approx(1.63840, abs=1e-5)  # log |(1.02, 5.02, 0.5)| = log 5.1469
    # Any order of the same points gives the same tensors, bit for bit (what a shuffled cloud relies on).
    for seed in range(3):
        order = np.random.default_rng(seed).permutation(len(points))
        shuffled = P.project_views(points[order], classes[order])
        np.testing.assert_array_equal(shuffled.front, views.front)
        np.testing.assert_array_equal(shuffled.bev, views.bev)


def test_input_sets_are_slices_of_segdep():
    sample = synthetic_street.scan_street(azimuth_step=math.radians(1.0), seed=3)
    views = P.project_views(sample.xyzi, sample.classes, "segdep")
    for inputs, channels in (("seg", slice(0, 20)), ("dep", slice(20, 21))):
        alone = P.project_views(sample.xyzi, sample.classes, inputs)
        np.testing.assert_array_equal(alone.front, views.front[channels])
        np.testing.assert_array_equal(alone.bev, views.bev[channels])
    np.testing.assert_array_equal(P.project_bev(sample.points, sample.classes), views.bev)
    np.testing.assert_array_equal(P.project_front(sample.points, sample.classes), views.front)
    # depth is 0 exactly where no class is set
    np.testing.assert_array_equal(views.bev[20] != 0, views.bev[:20].any(axis=0))


def test_no_classes_means_unlabeled():
    bev = P.project_bev(np.array([[0.0, 5.0, 0.0]]), None, "seg")
    assert bev[0].sum() == 1 and bev[1:].sum() == 0


# --------------------------------------------------------------------------------------- bad input
def test_non_finite_rows_are_dropped_with_a_warning():
    points = np.array([[0.0, 5.0, 0.0], [np.nan, 1.0, 0.0], [1.0, np.inf, 0.0], [2.0, 6.0, -1.0]])
    classes = np.array([9, 1, 1, 11])
    with pytest.warns(RuntimeWarning, match="dropped 2 of 4 points"):
        bev = P.project_bev(points, classes)
    np.testing.assert_array_equal(bev, P.project_bev(points[[0, 3]], classes[[0, 3]]))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # intensity NaN is not a coordinate: no warning
        P.project_front(np.array([[0.0, 5.0, 0.0, np.nan]]), None)
        fortran = np.asfortranarray(points[:, :3])  # index functions: -1, no warning, input untouched
        assert P.front_indices(fortran)[1].tolist() == [256, -1, -1, 308]  # (90 + 18.43) / 180 * 512
        assert P.bev_indices(fortran)[0].tolist() == [87, -1, -1, 79]
        np.testing.assert_array_equal(fortran, points[:, :3])


@pytest.mark.parametrize("points", [np.zeros((0, 3)), np.zeros((0, 4), np.float32), np.zeros(0)])
def test_empty_scan_gives_zeros(points):
    views = P.project_views(points, None if points.ndim == 1 else np.zeros(0, int))
    assert views.front.shape == (21, 64, 512) and views.bev.shape == (21, 128, 256)
    assert not views.front.any() and not views.bev.any()
    assert not P.histogram_bev(points).any()


@pytest.mark.parametrize(
    "points,classes,message",
    [
        (np.zeros((5, 2)), None, r"shape \(N, 3\) or \(N, 4\), got \(5, 2\)"),
        (np.zeros((2, 3, 1)), None, r"got \(2, 3, 1\)"),
        (np.array([["a", "b", "c"]]), None, "real numbers"),
        (np.zeros((3, 3)), np.zeros(2, int), r"classes must have shape \(3,\)"),
        (np.zeros((2, 3)), np.array([0, 20]), r"0\.\.19, got 0\.\.20"),
        (np.zeros((2, 3)), np.array([-1, 3]), r"0\.\.19"),
        (np.zeros((2, 3)), np.array([1.0, 2.0]), "integers"),
    ],
)
def test_bad_input_is_refused(points, classes, message):
    with pytest.raises(ValueError, match=message):
        P.project_bev(points, classes)


def test_unknown_inputs_is_refused():
    with pytest.raises(ValueError, match="inputs must be one of"):
        P.project_front(np.zeros((1, 3)), None, "depth")


def test_float64_and_huge_coordinates():
    pts32 = synthetic_street.scan_street(azimuth_step=math.radians(2.0)).points
    np.testing.assert_array_equal(P.bev_indices(pts32.astype(np.float64))[1], P.bev_indices(pts32)[1])
    huge = np.array([[0.0, 3e38, 0.0], [0.0, 1e300, 1e300], [0.0, 5.0, 0.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        front = P.project_front(huge[[0, 2]].astype(np.float32), None, "dep")
        front64 = P.project_front(huge, None, "dep")
    assert front[0, 16, 256] == pytest.approx(math.log(5.0), abs=1e-6)  # nearest wins
    assert np.isfinite(front64).all() and front64[0, 16, 256] == pytest.approx(math.log(5.0))


# ----------------------------------------------------------------------------------------- histogram
def test_transfuser_histogram_by_hand():
    below = np.tile([0.05, 0.05, -2.4], (7, 1))  # pixel col 128, row 255; 7 points capped at 5 -> 1.0
    above = np.tile([-15.99, 31.99, 0.0], (3, 1))  # col 0, row 0; 3 points -> 0.6
    edge = np.array([[0.0, 5.0, -2.3]])  # z = split_z counts as below
    hist = P.histogram_bev(np.vstack([below, above, edge]))
    assert hist.shape == (2, 256, 256) and hist.dtype == np.float32
    assert hist[0, 255, 128] == 1.0 and hist[1, 0, 0] == pytest.approx(0.6)
    assert hist[0, 215, 128] == pytest.approx(0.2)  # y = 5 -> row 255 - 40
    assert hist.sum() == pytest.approx(1.0 + 0.6 + 0.2)
    assert P.HistogramConfig().split_z == pytest.approx(-2.3)
    ours = P.HistogramConfig(sensor_height=synthetic_street.LIDAR_HEIGHT)  # split 0.2 m above our ground
    assert ours.split_z == pytest.approx(-1.6)
    assert P.histogram_bev(np.array([[0.0, 5.0, -1.65]]), ours)[0].sum() == pytest.approx(0.2)


def test_class_image_draws_objects_over_ground():
    seg = np.zeros((20, 1, 2), dtype=np.float32)
    seg[[9, 1], 0, 0] = 1  # road and car in one cell: the car wins
    image = P.class_image(seg)
    assert image[0, 0].tolist() == learning_classes.CLASS_COLORS[1].tolist()
    assert image[0, 1].tolist() == [0, 0, 0]


# ------------------------------------------------------------------------------------ synthetic scene
def test_scene_rays_by_hand():
    street, origin = synthetic_street.campus_street(), np.array([0.0, 0.0, synthetic_street.LIDAR_HEIGHT])
    car_target = np.array([1.8, 12.0, 0.75]) - origin
    tree_centre = np.array([-7.5, -5.0, 3.8]) - origin
    directions = np.array([
        [1.0, 0.0, 0.0],  # right, horizontal: the building's wall at x = 9
        [0.0, math.cos(math.radians(-30.67)), math.sin(math.radians(-30.67))],  # lowest beam ahead: road
        car_target / np.linalg.norm(car_target),  # rear face of the car ahead at y = 12
        [5.5 / math.hypot(5.5, 4.0), 4.0 / math.hypot(5.5, 4.0), 0.0],  # centre of the pole at (5.5, 4)
        tree_centre / np.linalg.norm(tree_centre),  # tree crown of radius 2
        [0.0, 0.0, 1.0],  # the sky
    ])  # fmt: skip
    distance, raw, _ = synthetic_street.cast(street, origin, directions)
    assert distance[0] == pytest.approx(9.0) and raw[0] == 50
    assert distance[1] == pytest.approx(1.8 / math.sin(math.radians(30.67))) and raw[1] == 40  # 3.530 m
    assert distance[2] == pytest.approx(np.linalg.norm(car_target)) and raw[2] == 10
    assert distance[3] == pytest.approx(math.hypot(5.5, 4.0) - 0.1) and raw[3] == 80  # 6.7007 m
    assert distance[4] == pytest.approx(np.linalg.norm(tree_centre) - 2.0) and raw[4] == 70
    assert distance[5] == np.inf and raw[5] == 0


def test_scene_scan_is_deterministic_and_realistic():
    a = synthetic_street.scan_street(azimuth_step=math.radians(1.0), seed=5)
    b = synthetic_street.scan_street(azimuth_step=math.radians(1.0), seed=5)
    np.testing.assert_array_equal(a.points, b.points)
    assert a.points.dtype == np.float32 and a.raw.dtype == np.uint16
    ranges = np.linalg.norm(a.points, axis=1)
    assert ranges.max() <= synthetic_street.MAX_RANGE + 0.2
    assert 0 <= a.intensity.min() and a.intensity.max() <= 1
    ground = np.isin(a.raw, [40, 48, 72, 44])
    # ground at -1.8 m (+ noise)
    assert np.abs(a.points[ground, 2] + synthetic_street.LIDAR_HEIGHT).max() < 0.15
    assert {40, 48, 50, 10, 80, 70, 71} <= set(np.unique(a.raw).tolist())
    # the real 0.166 deg step: about 69,400 rays, of which ~58,000 return here
    full = synthetic_street.scan_street(seed=0)
    assert len(synthetic_street.ray_directions()[0]) == 2169 * 32 and 50_000 < len(full.points) < 69_408


# ------------------------------------------------------------------------------------- properties
finite32 = st.floats(allow_nan=False, allow_infinity=False, width=32)
clouds = hnp.arrays(np.float32, st.tuples(st.integers(0, 40), st.just(3)), elements=finite32)


@settings(max_examples=60, deadline=None)
@given(clouds, st.sampled_from(P.INPUT_SETS), st.integers(0, 2**31 - 1))
def test_any_finite_cloud_projects_into_range(points, inputs, seed):
    classes = np.random.default_rng(seed).integers(0, 20, len(points))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no overflow or invalid-value warnings either
        views = P.project_views(points, classes, inputs)
        hist = P.histogram_bev(points)
    for tensor, (rows, _) in ((views.front, P.front_indices(points)), (views.bev, P.bev_indices(points))):
        assert np.isfinite(tensor).all()
        if inputs != "dep":
            assert set(np.unique(tensor[:20])) <= {0.0, 1.0}
            assert tensor[:20].any(axis=0).sum() <= (rows >= 0).sum()
        if inputs != "seg":
            depth = tensor[-1][tensor[-1] != 0]
            assert (depth >= math.log(1e-6) - 1e-3).all() and (
                depth <= math.log(np.finfo(np.float64).max)
            ).all()
    assert ((hist >= 0) & (hist <= 1)).all() and hist.sum() * 5 <= len(points) + 1e-3


@settings(max_examples=40, deadline=None)
@given(hnp.arrays(np.float64, st.tuples(st.integers(1, 30), st.just(3)),
                  elements=st.floats(-1e6, 1e6, allow_nan=False)))  # fmt: skip
def test_points_outside_the_fields_of_view_never_appear(points):
    behind = points.copy()
    behind[:, 1] = -np.abs(behind[:, 1]) - 1e-3  # y < 0
    assert not P.project_front(behind).any() and not P.project_bev(behind).any()
    wide = points.copy()
    wide[:, 0] = np.where(points[:, 0] >= 0, 16.0 + np.abs(points[:, 0]), -16.001 - np.abs(points[:, 0]))
    assert not P.project_bev(wide).any()
    inside = P.bev_indices(points)[0] >= 0
    expected_x = (points[:, 0] >= -16) & (points[:, 0] < 16) & (points[:, 1] >= 0) & (points[:, 1] < 16)
    np.testing.assert_array_equal(inside, expected_x)
