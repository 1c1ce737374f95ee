"""Tests for ipclab.route.route_points: Eq. 10-12, the WGS84 tangent plane, Algorithm 1's command rule,
RouteTracker.

Reference values come from hand computation (Eq. 10-11 with the paper's circumferences) and from
geographiclib's geodesics on WGS84 (Karney's algorithms, independent of ipclab's ECEF/ENU code).
"""

import math

import numpy as np
import pytest
from geographiclib.geodesic import Geodesic
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from ipclab.route import geodesy, route_points

LAT0, LON0 = geodesy.CAMPUS_ORIGIN
NORTH_STEP = 40_008_000.0 / 360.0 * 0.001  # 0.001 deg of latitude by Eq. 11 = 111.1333 m
EAST_STEP = 40_075_000.0 * math.cos(math.radians(LAT0)) / 360.0 * 0.001  # Eq. 10 = 91.5196 m
WGS = Geodesic.WGS84


def test_constants_carry_paper_and_wgs84_values():
    assert geodesy.CE == 40_075_000.0 and geodesy.CM == 40_008_000.0
    assert geodesy.CAMPUS_ORIGIN == (34.7009, 137.4087)
    assert geodesy.WGS84_A == 6_378_137.0 and geodesy.WGS84_F == pytest.approx(1 / 298.257223563, rel=1e-15)
    assert geodesy.WGS84_B == pytest.approx(6_356_752.314245, abs=1e-6)  # textbook semi-minor axis
    assert geodesy.WGS84_A == WGS.a and geodesy.WGS84_F == pytest.approx(WGS.f, rel=1e-15)
    assert (route_points.COMMAND_STRAIGHT, route_points.COMMAND_LEFT, route_points.COMMAND_RIGHT) == (0, 1, 2)


# --- Eq. 10-12 ------------------------------------------------------------------------------------------

def test_north_step_at_heading_zero_is_111_133_m_forward():
    x, y = geodesy.gnss_to_local(LAT0 + 0.001, LON0, LAT0, LON0, 0.0)
    assert NORTH_STEP == pytest.approx(111.1333, abs=1e-4)
    assert y == pytest.approx(111.133, abs=1e-3) and y == pytest.approx(NORTH_STEP, abs=1e-6)
    assert x == pytest.approx(0.0, abs=1e-9)


def test_north_step_facing_east_is_111_133_m_to_the_left():
    x, y = geodesy.gnss_to_local(LAT0 + 0.001, LON0, LAT0, LON0, math.radians(-90.0))
    assert x == pytest.approx(-111.133, abs=1e-3) and y == pytest.approx(0.0, abs=1e-9)


def test_east_step_and_west_facing_pose_by_hand():
    x, y = geodesy.gnss_to_local(LAT0, LON0 + 0.001, LAT0, LON0, 0.0)
    assert EAST_STEP == pytest.approx(91.5196, abs=1e-4)
    assert (x, y) == pytest.approx((EAST_STEP, 0.0), abs=1e-6)
    x, y = geodesy.gnss_to_local(LAT0 + 0.001, LON0, LAT0, LON0, math.radians(90.0))  # facing west
    assert (x, y) == pytest.approx((NORTH_STEP, 0.0), abs=1e-6)  # north is on the right
    x, y = geodesy.gnss_to_local(LAT0, LON0 + 0.001, LAT0, LON0, math.pi)  # facing south
    assert (x, y) == pytest.approx((-EAST_STEP, 0.0), abs=1e-6)  # east is on the left


@pytest.mark.parametrize("heading", [-2.5, -1.0, 0.0, 0.3, 1.7, 3.1])
def test_forward_unit_vector_lands_straight_ahead(heading):
    d = 7.5
    x, y = geodesy.east_north_to_ego(-math.sin(heading) * d, math.cos(heading) * d, heading)
    assert (x, y) == pytest.approx((0.0, d), abs=1e-12)
    e, n = geodesy.ego_to_east_north(x, y, heading)
    assert (e, n) == pytest.approx((-math.sin(heading) * d, math.cos(heading) * d), abs=1e-12)
    assert geodesy.direction_to_heading(e, n) == pytest.approx(heading, abs=1e-12)


@pytest.mark.parametrize("method", geodesy.METHODS)
def test_broadcasting_over_poses_and_route_points(method):
    rng = np.random.default_rng(0)
    lat = LAT0 + rng.uniform(-0.01, 0.01, 7)
    lon = LON0 + rng.uniform(-0.01, 0.01, 7)
    olat, olon = LAT0 + rng.uniform(-0.01, 0.01, (4, 1)), LON0 + rng.uniform(-0.01, 0.01, (4, 1))
    head = rng.uniform(-np.pi, np.pi, (4, 1))
    x, y = geodesy.gnss_to_local(lat, lon, olat, olon, head, method=method)
    assert x.shape == y.shape == (4, 7)
    for i in range(4):
        for j in range(7):
            xi, yi = geodesy.gnss_to_local(lat[j], lon[j], olat[i, 0], olon[i, 0], head[i, 0], method=method)
            assert isinstance(xi, np.floating)
            assert (x[i, j], y[i, j]) == pytest.approx((xi, yi), abs=1e-9)


def test_empty_input_gives_empty_output():
    x, y = geodesy.gnss_to_local(np.array([]), np.array([]), LAT0, LON0, 0.0)
    assert x.shape == y.shape == (0,)


@pytest.mark.parametrize("kwargs, match", [
    (dict(lat=91.0), r"lat must be in \[-90, 90\] degrees, got 91.0"),
    (dict(origin_lat=-90.5), r"origin_lat must be in \[-90, 90\]"),
    (dict(lat=[34.7, np.nan]), r"lat must be finite, got 1 non-finite"),
    (dict(lon=np.inf), r"lon must be finite"),
    (dict(heading=np.nan), r"heading must be finite"),
    (dict(method="utm"), r"method must be one of \('paper', 'wgs84'\), got 'utm'"),
    (dict(lat=np.full(3, LAT0), lon=np.full(4, LON0)), r"do not broadcast together: lat \(3,\), lon \(4,\)"),
])
def test_gnss_to_local_bad_input(kwargs, match):
    args = dict(lat=LAT0, lon=LON0, origin_lat=LAT0, origin_lon=LON0, heading=0.0, method="paper") | kwargs
    with pytest.raises(ValueError, match=match):
        geodesy.gnss_to_local(**args)


def test_non_numeric_input_is_a_type_error():
    with pytest.raises(TypeError, match="lat must be a real number"):
        geodesy.gnss_to_local("north", LON0, LAT0, LON0, 0.0)


def test_local_to_gnss_without_an_inverse():
    with pytest.raises(ValueError, match="at a pole"):
        geodesy.local_to_gnss(1.0, 1.0, 90.0, 0.0, 0.0, method="paper")
    with pytest.raises(ValueError, match="past a pole"):
        geodesy.local_to_gnss(0.0, 7.0e6, LAT0, LON0, 0.0, method="paper")
    with pytest.raises(ValueError, match="outside the ellipsoid's outline"):
        geodesy.local_to_gnss(7.0e6, 0.0, LAT0, LON0, 0.0, method="wgs84")
    with pytest.raises(ValueError, match="x must be finite"):
        geodesy.local_to_gnss(np.nan, 0.0, LAT0, LON0, 0.0)


# --- WGS84 tangent plane against geographiclib ---------------------------------------------------------

@pytest.mark.parametrize("azimuth", np.arange(0.0, 360.0, 22.5))
def test_wgs84_matches_geodesic_over_1_km(azimuth):
    g = WGS.Direct(LAT0, LON0, azimuth, 1000.0)
    e, n = geodesy.gnss_to_local(g["lat2"], g["lon2"], LAT0, LON0, 0.0, method="wgs84")
    assert abs(math.hypot(e, n) - 1000.0) < 1e-3  # orthographic shortening is s^3 / 6R^2 = 4 um
    lateral = 1000.0 * math.radians((math.degrees(math.atan2(e, n)) - azimuth + 180.0) % 360.0 - 180.0)
    assert abs(lateral) < 1e-3
    lat, lon = geodesy.local_to_gnss(1000.0 * math.sin(math.radians(azimuth)),
                                 1000.0 * math.cos(math.radians(azimuth)), LAT0, LON0, 0.0, method="wgs84")
    back = WGS.Inverse(LAT0, LON0, lat, lon)
    assert abs(back["s12"] - 1000.0) < 1e-3


def test_paper_formula_error_against_wgs84_at_the_campus():
    north = WGS.Inverse(LAT0, LON0, LAT0 + 0.001, LON0)["s12"]
    east = WGS.Inverse(LAT0, LON0, LAT0, LON0 + 0.001)["s12"]
    assert north == pytest.approx(110.935, abs=1e-3)  # SPEC 3
    _, y_wgs = geodesy.gnss_to_local(LAT0 + 0.001, LON0, LAT0, LON0, 0.0, method="wgs84")
    x_wgs, _ = geodesy.gnss_to_local(LAT0, LON0 + 0.001, LAT0, LON0, 0.0, method="wgs84")
    assert y_wgs == pytest.approx(north, abs=1e-5) and x_wgs == pytest.approx(east, abs=1e-5)
    _, y_paper = geodesy.gnss_to_local(LAT0 + 0.001, LON0, LAT0, LON0, 0.0, method="paper")
    x_paper, _ = geodesy.gnss_to_local(LAT0, LON0 + 0.001, LAT0, LON0, 0.0, method="paper")
    assert y_paper / north - 1.0 == pytest.approx(0.0018, abs=0.00005)  # overstates north by 0.18 %
    assert 1.0 - x_paper / east == pytest.approx(0.0011, abs=0.00005)  # understates east by 0.11 %


def test_wrap_longitude():
    np.testing.assert_array_equal(geodesy.wrap_longitude([180.0, -180.0, 540.0, 10.0, -190.0]),
                                  [-180.0, -180.0, -180.0, 10.0, 170.0])
    assert geodesy.wrap_longitude(-180.0 - 1e-14) == -180.0  # the modulo would round this to +180
    assert isinstance(geodesy.wrap_longitude(370.0), np.floating)


def test_antimeridian_crossing():
    for method in geodesy.METHODS:
        x, y = geodesy.gnss_to_local(0.0, -179.9995, 0.0, 179.9995, 0.0, method=method)
        assert x == pytest.approx(WGS.Inverse(0.0, 179.9995, 0.0, -179.9995)["s12"], rel=2e-3)
        lat, lon = geodesy.local_to_gnss(x, y, 0.0, 179.9995, 0.0, method=method)
        assert (lat, lon) == pytest.approx((0.0, -179.9995), abs=1e-10)


@pytest.mark.parametrize("method", geodesy.METHODS)
def test_round_trip_at_campus_scale(method):
    rng = np.random.default_rng(1)
    lat = LAT0 + rng.uniform(-0.02, 0.02, 500)
    lon = LON0 + rng.uniform(-0.02, 0.02, 500)
    heading = rng.uniform(-np.pi, np.pi, 500)
    x, y = geodesy.gnss_to_local(lat, lon, LAT0, LON0, heading, method=method)
    lat2, lon2 = geodesy.local_to_gnss(x, y, LAT0, LON0, heading, method=method)
    assert np.abs(lat2 - lat).max() < 1e-11 and np.abs(lon2 - lon).max() < 1e-11  # ~1 um
    x2, y2 = geodesy.gnss_to_local(lat2, lon2, LAT0, LON0, heading, method=method)
    assert np.abs(x2 - x).max() < 1e-6 and np.abs(y2 - y).max() < 1e-6


def test_wgs84_inverse_far_from_origin_and_at_the_pole():
    lat, lon = geodesy.local_to_gnss(6.0e6, 0.0, LAT0, LON0, 0.0, method="wgs84")
    x, y = geodesy.gnss_to_local(lat, lon, LAT0, LON0, 0.0, method="wgs84")
    assert (x, y) == pytest.approx((6.0e6, 0.0), abs=1e-6)
    # north axis = towards 180 E
    lat, lon = geodesy.local_to_gnss(0.0, 1000.0, 90.0, 0.0, 0.0, method="wgs84")
    assert abs(geodesy.wrap_longitude(lon - 180.0)) < 1e-9
    assert WGS.Inverse(90.0, 0.0, lat, lon)["s12"] == pytest.approx(1000.0, abs=1e-3)


# --- Algorithm 1's command rule ------------------------------------------------------------------------

SIX_CASES = [  # (rp1, rp2, command): the paper figure's straight / left / right cases, by rp1 and by rp2
    ((0.5, 11.0), (-1.0, 23.0), route_points.COMMAND_STRAIGHT),
    ((3.9, 10.0), (-7.9, 21.0), route_points.COMMAND_STRAIGHT),  # just inside both thresholds
    ((-5.0, 10.0), (-6.0, 22.0), route_points.COMMAND_LEFT),  # rp1.x <= -4
    ((-2.0, 9.0), (-9.0, 17.0), route_points.COMMAND_LEFT),  # rp2.x <= -8
    ((5.0, 10.0), (6.0, 22.0), route_points.COMMAND_RIGHT),  # rp1.x >= 4
    ((2.0, 9.0), (9.0, 17.0), route_points.COMMAND_RIGHT),  # rp2.x >= 8
]


@pytest.mark.parametrize("rp1, rp2, command", SIX_CASES)
def test_command_rule_six_cases(rp1, rp2, command):
    assert route_points.route_command(rp1, rp2) == command
    assert route_points.COMMAND_NAMES[command] in ("straight", "left", "right")


def _paper_text_rule(rp1x, rp2x):
    """Algorithm 1 as printed: x <= -4 or x2 <= -8 -> 2 (right); x >= 4 or x2 >= 8 -> 1 (left)."""
    if rp1x <= -4 or rp2x <= -8:
        return 2
    if rp1x >= 4 or rp2x >= 8:
        return 1
    return 0


@pytest.mark.parametrize("rp1, rp2, command", SIX_CASES)
def test_paper_text_rule_is_the_same_rule_with_x_mirrored(rp1, rp2, command):
    assert _paper_text_rule(-rp1[0], -rp2[0]) == command
    # read literally in ipclab's frame, the printed rule swaps turns
    if command != route_points.COMMAND_STRAIGHT:
        assert _paper_text_rule(rp1[0], rp2[0]) == 3 - command


def test_command_thresholds_are_inclusive_and_right_wins_a_conflict():
    assert route_points.route_command((4.0, 5.0), (0.0, 17.0)) == route_points.COMMAND_RIGHT
    assert route_points.route_command((-4.0, 5.0), (0.0, 17.0)) == route_points.COMMAND_LEFT
    assert route_points.route_command((0.0, 5.0), (8.0, 17.0)) == route_points.COMMAND_RIGHT
    assert route_points.route_command((0.0, 5.0), (-8.0, 17.0)) == route_points.COMMAND_LEFT
    # Algorithm 1's first branch
    assert route_points.route_command((4.0, 5.0), (-8.0, 17.0)) == route_points.COMMAND_RIGHT
    assert route_points.route_command((2.5, 5.0), (0.0, 17.0), near=2.0) == route_points.COMMAND_RIGHT


def test_vectorised_commands_match_scalar_rule():
    rng = np.random.default_rng(2)
    rp1, rp2 = rng.uniform(-12, 12, (300, 2)), rng.uniform(-20, 20, (300, 2))
    cmds = route_points.route_commands(rp1, rp2)
    assert cmds.dtype == np.int64 and cmds.shape == (300,)
    assert list(cmds) == [route_points.route_command(a, b) for a, b in zip(rp1, rp2)]
    assert set(np.unique(cmds)) == {0, 1, 2}


def test_command_bad_input():
    with pytest.raises(ValueError, match=r"rp1 and rp2 must have shape \(2,\), got \(3,\)"):
        route_points.route_command([1.0, 2.0, 3.0], [0.0, 1.0])
    with pytest.raises(ValueError, match="near must be > 0"):
        route_points.route_command([1.0, 2.0], [0.0, 1.0], near=0.0)
    with pytest.raises(ValueError, match="rp2 must be finite"):
        route_points.route_command([1.0, 2.0], [np.nan, 1.0])
    with pytest.raises(ValueError, match=r"rp1 must have shape \(\.\.\., 2\)"):
        route_points.route_commands(np.zeros((5, 3)), np.zeros((5, 2)))


# --- polylines and RouteTracker ------------------------------------------------------------------------

def test_resample_polyline_spacing_and_end():
    pts = route_points.resample_polyline([[0, 0], [0, 30], [20, 30]], 12.0)
    expected = [[0, 0], [0, 12], [0, 24], [6, 30], [18, 30], [20, 30]]  # 30 m up, 20 m right: 50 m long
    np.testing.assert_allclose(pts, expected, atol=1e-12)
    np.testing.assert_allclose(route_points.resample_polyline([[0, 0], [0, 24]], 12.0), [[0, 0], [0, 12], [0,
                                                                                                           24]])
    with pytest.raises(ValueError, match=r"vertices must have shape \(K, 2\) with K >= 2, got \(1, 2\)"):
        route_points.resample_polyline([[0, 0]])
    with pytest.raises(ValueError, match="polyline length 0"):
        route_points.resample_polyline([[1, 1], [1, 1]])
    with pytest.raises(ValueError, match="spacing must be > 0"):
        route_points.resample_polyline([[0, 0], [0, 5]], -1.0)


def test_polyline_poses_headings():
    xy, heading = route_points.polyline_poses([[0, 0], [0, 10], [-10, 10]], 5.0)
    np.testing.assert_allclose(xy, [[0, 0], [0, 5], [0, 10], [-5, 10], [-10, 10]], atol=1e-12)
    np.testing.assert_allclose(heading, [0, 0, np.pi / 2, np.pi / 2, np.pi / 2])  # west = +90 deg CCW


def test_route_from_polyline_is_12_m_apart_by_geodesic():
    lat, lon = route_points.route_from_polyline([[0, 0], [0, 54], [-48, 54]], method="wgs84")  # 102 m long
    assert lat.shape == (10,)
    gaps = [WGS.Inverse(lat[i], lon[i], lat[i + 1], lon[i + 1])["s12"] for i in range(9)]
    np.testing.assert_allclose(gaps[:4] + gaps[5:8], 12.0, atol=1e-4)
    assert gaps[4] == pytest.approx(math.hypot(6, 6), abs=1e-4)  # 6 m to the corner and 6 m after it
    assert gaps[8] == pytest.approx(6.0, abs=1e-4)  # 102 = 8 x 12 + 6: the last gap is short


def _drive(tracker, xy, heading, method="paper"):
    lat, lon = geodesy.local_to_gnss(xy[:, 0], xy[:, 1], LAT0, LON0, 0.0, method=method)
    out = [tracker.update(a, b, h) + (tracker.index, tracker.command, tracker.finished)
           for a, b, h in zip(lat, lon, heading)]
    rp1, rp2, index, cmd, fin = zip(*out)
    return np.array(rp1), np.array(rp2), np.array(index), np.array(cmd), np.array(fin)


def test_tracker_on_a_straight_route():
    lat, lon = route_points.route_from_polyline([[0, 0], [0, 108]])  # 10 points, 12 m apart, due north
    tracker = route_points.RouteTracker(lat, lon)
    y = np.arange(0.0, 108.01, 0.5) + 0.01  # never exactly on a 4 m boundary
    xy = np.stack([np.zeros_like(y), y], axis=-1)
    rp1, rp2, index, cmd, fin = _drive(tracker, xy, np.zeros_like(y))
    expected = np.minimum(np.floor((y + 4.0) / 12.0).astype(int) + 1, 8)  # point k reached at y > 12k - 4
    np.testing.assert_array_equal(index, expected)
    np.testing.assert_allclose(rp1, np.stack([np.zeros_like(y), 12.0 * expected - y], -1), atol=1e-6)
    np.testing.assert_allclose(rp2, np.stack([np.zeros_like(y), 12.0 * expected + 12.0 - y], -1), atol=1e-6)
    assert (cmd == route_points.COMMAND_STRAIGHT).all()
    np.testing.assert_array_equal(fin, y > 104.0)
    assert tracker.remaining.shape == (2, 2)
    tracker.reset()
    assert tracker.index == 0 and not tracker.finished


@pytest.mark.parametrize("sign, turn", [(1.0, route_points.COMMAND_RIGHT), (-1.0, route_points.COMMAND_LEFT)])
def test_tracker_on_an_l_shaped_route(sign, turn):
    corner = [[0, 0], [0, 48], [sign * 48, 48]]  # north 48 m, then east (right turn) or west (left)
    lat, lon = route_points.route_from_polyline(corner, method="wgs84")
    tracker = route_points.RouteTracker(lat, lon, method="wgs84")
    xy, heading = route_points.polyline_poses(corner, 0.5)
    xy = xy + [0.0, 0.01]
    rp1, rp2, index, cmd, fin = _drive(tracker, xy, heading, method="wgs84")
    assert (np.diff(index) >= 0).all() and index[-1] == len(lat) - 2
    np.testing.assert_array_equal(fin, np.abs(xy[:, 0]) > 44.0)  # within 4 m of the last point
    first_leg = heading == 0.0
    y = xy[:, 1]
    # rp1 = (0, 36) until y > 32, then rp1 = the corner (0, 48) and rp2 = (+-12, 48): rp2.x = +-12 m
    np.testing.assert_array_equal(cmd[first_leg & (y < 32.0)], route_points.COMMAND_STRAIGHT)
    np.testing.assert_array_equal(cmd[first_leg & (y > 32.0)], turn)
    at_40 = np.argmin(np.abs(y - 40.0) + ~first_leg * 1e9)
    np.testing.assert_allclose(rp1[at_40], [0.0, 8.0 - 0.01], atol=1e-3)
    np.testing.assert_allclose(rp2[at_40], [sign * 12.0, 8.0 - 0.01], atol=1e-3)
    # after the turn: straight on
    np.testing.assert_array_equal(cmd[~first_leg], route_points.COMMAND_STRAIGHT)


def test_tracker_short_routes_and_bad_input():
    one = route_points.RouteTracker([LAT0 + 0.001], [LON0])
    rp1, rp2 = one.update(LAT0, LON0, 0.0)
    np.testing.assert_allclose(rp1, [0.0, NORTH_STEP], atol=1e-6)
    np.testing.assert_array_equal(rp1, rp2)  # one point left: rp2 = rp1
    assert not one.finished
    one.update(LAT0 + 0.001, LON0, 0.0)
    assert one.finished and one.index == 0
    two = route_points.RouteTracker([LAT0, LAT0 + 0.0001], [LON0, LON0])
    two.update(LAT0, LON0, 0.0)
    assert two.index == 0 and not two.finished  # the last two points are never dropped
    with pytest.raises(RuntimeError, match="call update"):
        _ = route_points.RouteTracker([LAT0], [LON0]).remaining
    with pytest.raises(ValueError, match="equal-length non-empty"):
        route_points.RouteTracker([], [])
    with pytest.raises(ValueError, match="equal-length non-empty"):
        route_points.RouteTracker([LAT0, LAT0], [LON0])
    with pytest.raises(ValueError, match=r"lat must be in \[-90, 90\]"):
        route_points.RouteTracker([95.0], [LON0])
    with pytest.raises(ValueError, match="reach_radius must be > 0"):
        route_points.RouteTracker([LAT0], [LON0], reach_radius=0)
    with pytest.raises(ValueError, match="lat must be a scalar"):
        two.update([LAT0, LAT0], LON0, 0.0)
    with pytest.raises(ValueError, match="heading must be finite"):
        two.update(LAT0, LON0, np.nan)


# --- properties ----------------------------------------------------------------------------------------

# derandomize: the same examples on every run, so CI results are reproducible
PROPERTY = settings(max_examples=150, deadline=None, derandomize=True)
lats = st.floats(-90.0, 90.0)
finite = st.floats(allow_nan=False, allow_infinity=False)
headings = st.floats(-1e3, 1e3)


@PROPERTY
@given(lats, finite, lats, finite, headings, st.sampled_from(geodesy.METHODS))
def test_no_crash_on_finite_input(lat, lon, lat0, lon0, heading, method):
    x, y = geodesy.gnss_to_local(lat, lon, lat0, lon0, heading, method=method)
    # paper: |dx| <= Ce / 2, |dy| <= Cm / 2; wgs84: a chord, at most 2a
    assert math.isfinite(x) and math.isfinite(y) and math.hypot(x, y) <= math.hypot(geodesy.CE,
                                                                                    geodesy.CM) / 2


@PROPERTY
@given(st.floats(-2e7, 2e7), st.floats(-2e7, 2e7), lats, st.floats(-1e4, 1e4), headings,
       st.sampled_from(geodesy.METHODS))
def test_inverse_returns_valid_coordinates_or_says_why_not(x, y, lat0, lon0, heading, method):
    try:
        lat, lon = geodesy.local_to_gnss(x, y, lat0, lon0, heading, method=method)
    except ValueError as exc:
        assert "pole" in str(exc) or "outline" in str(exc)
        return
    assert -90.0 <= lat <= 90.0 and -180.0 <= lon < 180.0


@PROPERTY
@given(st.floats(-85.0, 85.0), st.floats(-180.0, 180.0), st.floats(-0.5, 0.5), st.floats(-0.5, 0.5),
       headings, st.sampled_from(geodesy.METHODS))
def test_round_trip_holds(lat0, lon0, dlat, dlon, heading, method):
    lat, lon = lat0 + dlat, lon0 + dlon
    x, y = geodesy.gnss_to_local(lat, lon, lat0, lon0, heading, method=method)
    lat2, lon2 = geodesy.local_to_gnss(x, y, lat0, lon0, heading, method=method)
    assert abs(lat2 - lat) < 1e-9 and abs(geodesy.wrap_longitude(lon2 - lon)) < 1e-9


@PROPERTY
@given(lats, st.floats(-180.0, 180.0), st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), headings,
       st.sampled_from(geodesy.METHODS))
def test_rotation_preserves_distance(lat0, lon0, dlat, dlon, heading, method):
    lat = lat0 + dlat
    assume(-90.0 <= lat <= 90.0)
    x0, y0 = geodesy.gnss_to_local(lat, lon0 + dlon, lat0, lon0, 0.0, method=method)
    x, y = geodesy.gnss_to_local(lat, lon0 + dlon, lat0, lon0, heading, method=method)
    assert math.hypot(x, y) == pytest.approx(math.hypot(x0, y0), rel=1e-12, abs=1e-9)


@PROPERTY
@given(st.floats(-50, 50), st.floats(-50, 50), st.floats(0.1, 10))
def test_command_rule_is_mirror_symmetric(x1, x2, near):
    cmd = route_points.route_command([x1, 5.0], [x2, 17.0], near)
    mirrored = route_points.route_command([-x1, 5.0], [-x2, 17.0], near)
    right = x1 >= near or x2 >= 2 * near
    left = x1 <= -near or x2 <= -2 * near
    if not (right and left):
        assert mirrored == {0: 0, 1: 2, 2: 1}[cmd]
