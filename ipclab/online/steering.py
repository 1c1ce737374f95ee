"""The steering loop of Algorithm 1 measured on closed-loop drives (paper Algorithm 1; the analysis is in
[ipclab.control.steering_loop][]).

What a drive's log ([DriveLog][ipclab.online.drive.DriveLog]) says about the loop the PID branch closes:

- [aim_angles][ipclab.online.steering.aim_angles]: at every frame, the aim-point angle error of the
  driver's predicted waypoints and of perfect ones (the lane centre 1 and 2 s ahead) at the same pose;
- [waypoint_response][ipclab.online.steering.waypoint_response]: how the first follows the second over a
  set of drives (gain, lag, bias, noise:
  [identify_waypoint_response][ipclab.control.steering_loop.identify_waypoint_response]), and
  [yaw_response][ipclab.online.steering.yaw_response]: the vehicle's steering -> yaw-rate lag from the same
  logs ([identify_steering_plant][ipclab.control.steering_loop.identify_steering_plant]);
- [branch_statistics][ipclab.online.steering.branch_statistics]: Algorithm 1's switching as a hybrid
  system, how often the case changes on straights and how long each case drives.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from ipclab.control.steering_loop import (
    MAX_DELAY_FRAMES,
    Identification,
    WaypointResponse,
    identify_steering_plant,
    identify_waypoint_response,
    yaw_rates,
)
from ipclab.control.tracking import WAYPOINT_PERIOD, route_waypoints
from ipclab.control.vehicle import CRUISE_SPEED, DT, VehicleState
from ipclab.online.drive import DriveLog

MIN_SPEED = 0.8  # [m/s] frames slower than this (starts, stops, crawls past an obstacle) are left out


def aim_angles(log: DriveLog, route_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The aim-point angle errors of a drive's predicted and of perfect waypoints.

    Parameters
    ----------
    log : DriveLog
        A closed-loop drive of a driver with waypoints.
    route_xy : ndarray, shape (M, 2)
        The route's lane-centre path, east, north [m] (``Route.xy``).

    Returns
    -------
    predicted, ideal : ndarray, shape (T,)
        theta - 90 deg of (wp1 + wp2) / 2 [rad] (positive = aim left): the driver's waypoints, and the lane
        centre's points 1 and 2 s ahead at the cruise speed from the same pose
        ([ipclab.control.tracking.route_waypoints][]); NaN where the driver gave none.
    usable : ndarray of bool, shape (T,)
        The driver drove the frame (no takeover) at ``MIN_SPEED`` or more, with waypoints.
    """
    frames = len(log.xy)
    predicted, ideal = np.full(frames, np.nan), np.full(frames, np.nan)
    for k in range(frames):
        wp = log.waypoints[k]
        if not np.isfinite(wp[:2]).all():
            continue
        aim = (wp[0] + wp[1]) / 2.0
        predicted[k] = math.atan2(aim[1], aim[0]) - math.pi / 2.0
        state = VehicleState(float(log.xy[k, 0]), float(log.xy[k, 1]), float(log.heading[k]),
                             float(log.wheels[k, 0]), float(log.wheels[k, 1]))
        perfect = route_waypoints(route_xy, state, CRUISE_SPEED * WAYPOINT_PERIOD, 2)
        aim = (perfect[0] + perfect[1]) / 2.0
        ideal[k] = math.atan2(aim[1], aim[0]) - math.pi / 2.0
    usable = np.isfinite(predicted) & ~log.expert_drives & (log.speed >= MIN_SPEED)
    return predicted, ideal, usable


def _joined(parts: Iterable[tuple[np.ndarray, ...]], gap: int) -> tuple[np.ndarray, ...]:
    """Concatenate per-drive arrays with ``gap`` unusable frames between drives (no fit spans two)."""
    parts = list(parts)
    if not parts:
        raise ValueError("no drives given")
    out = []
    for i in range(len(parts[0])):
        pieces = []
        for p in parts:
            pieces.append(p[i])
            fill = False if p[i].dtype == bool else np.nan
            pieces.append(np.full(gap, fill, dtype=p[i].dtype))
        out.append(np.concatenate(pieces))
    return tuple(out)


def waypoint_response(drives: Iterable[tuple[DriveLog, np.ndarray]], max_lag: int = MAX_DELAY_FRAMES
                      ) -> WaypointResponse:
    """The predicted waypoints' response to the true deviation over several drives.

    Parameters
    ----------
    drives : iterable of (DriveLog, ndarray)
        Each drive's log and its route's lane-centre path, shape (M, 2) [m].
    max_lag : int
        [frames].

    Returns
    -------
    WaypointResponse
        One fit over all usable frames ([aim_angles][ipclab.online.steering.aim_angles]); no lag reaches
        across two drives.
    """
    predicted, ideal, usable = _joined((aim_angles(log, xy) for log, xy in drives), max_lag + 1)
    return identify_waypoint_response(predicted, ideal, max_lag, usable)


def yaw_response(logs: Iterable[DriveLog], max_delay: int = MAX_DELAY_FRAMES) -> Identification:
    """The vehicle's steering -> yaw-rate lag identified from the applied steering and the wheel speeds of
    several drives ([ipclab.control.steering_loop.identify_steering_plant][]; moving frames without contact,
    whoever drove)."""
    def arrays(log: DriveLog) -> tuple[np.ndarray, ...]:
        moving = (log.speed >= MIN_SPEED) & ~log.collision
        return log.steering, yaw_rates(log.wheels), moving

    steering, yaw, moving = _joined((arrays(log) for log in logs), max_delay + 1)
    steering, yaw = np.nan_to_num(steering), np.nan_to_num(yaw)
    return identify_steering_plant(steering, yaw, DT, max_delay, moving)


@dataclass(frozen=True)
class BranchStatistics:
    """Algorithm 1's cases over drives.

    Attributes
    ----------
    share : dict
        Fraction of the driven frames each case produced [-].
    straight_share : dict
        The same on straights (command 0).
    switches_per_minute : float
        Changes of case from one driven frame to the next on straights, per minute driven there.
    frames : int
        Frames the driver drove.
    """

    share: dict
    straight_share: dict
    switches_per_minute: float
    frames: int


def branch_statistics(logs: Iterable[DriveLog]) -> BranchStatistics:
    """How Algorithm 1's case changes from frame to frame (the logs' ``branch``), over the frames the
    driver drove; a takeover breaks the sequence."""
    counts, straight, switches, straight_frames, total = Counter(), Counter(), 0, 0, 0
    for log in logs:
        driven = (log.branch != "") & ~log.expert_drives
        total += int(driven.sum())
        counts.update(log.branch[driven].tolist())
        on_straight = driven & (log.command == 0)
        straight.update(log.branch[on_straight].tolist())
        straight_frames += int(on_straight.sum())
        both = on_straight[1:] & on_straight[:-1]
        switches += int(np.count_nonzero(both & (log.branch[1:] != log.branch[:-1])))
    if total == 0:
        raise ValueError("no frame of these logs was driven by a driver that reports Algorithm 1's case")
    minutes = straight_frames * DT / 60.0
    return BranchStatistics({k: v / total for k, v in sorted(counts.items())},
                            {k: v / max(straight_frames, 1) for k, v in sorted(straight.items())},
                            switches / minutes if minutes > 0 else math.nan, total)
