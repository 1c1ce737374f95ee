"""The waypoints the expert meant, beside the ones a recovery recording labels (paper Sec. III-B; the
question of notebook 12, section 2).

A recording's waypoint ground truth is the odometry of the path actually driven, 1, 2 and 3 s ahead. In a
recovery recording ([ipclab.sim.recovery][]) that path includes the perturbation: while the hand drifts, the
steering label is the expert's correction at the reached state, but the waypoints are where the perturbed
vehicle went. A simulator can also say where the expert *meant* to go from that state: its own clean
continuation, the vehicle model stepped with the expert's unperturbed commands
([intended_waypoints][ipclab.sim.intended.intended_waypoints]; traffic held still, no sensors).
[label_gap][ipclab.sim.intended.label_gap] drives a recovery rollout and returns both at every frame, with
whether a perturbation acted within the labels' 3 s, so the two can be compared where recovery is taught.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ipclab.control.tracking import WAYPOINT_PERIOD, route_waypoints
from ipclab.control.vehicle import CRUISE_SPEED
from ipclab.route.geodesy import east_north_to_ego
from ipclab.sim.recovery import Perturbation, perturbation_seed, recovery_rollout

if TYPE_CHECKING:
    from ipclab.sim.env import CampusEnv
    from ipclab.sim.expert import Expert, ExpertAction
    from ipclab.sim.recording import RecordingPlan

OFFSETS = (4, 8, 12)  # [frames] the waypoints 1, 2 and 3 s ahead (ipclab.dataset.driving.WAYPOINT_OFFSETS)


def intended_waypoints(env: CampusEnv, expert: Expert, action: ExpertAction,
                       offsets: tuple[int, ...] = OFFSETS) -> np.ndarray:
    """Where the expert would be ``offsets`` frames from now if nothing perturbed it.

    The vehicle is stepped ([CampusEnv.predict][ipclab.sim.env.CampusEnv.predict]) with ``action``, the
    expert's decision on the current frame, then with the decisions of a deep copy of ``expert`` (its stick
    lag and wander go on from where they are) on each predicted state; the world and the traffic stay as
    they are now, and no sensor runs.

    Parameters
    ----------
    env : CampusEnv
        Reset, at the current frame.
    expert : Expert
        The expert driving the rollout, having decided ``action`` (left untouched).
    action : ExpertAction
        Its decision on the current frame.
    offsets : tuple of int
        Frames ahead, increasing, >= 1.

    Returns
    -------
    ndarray, shape (len(offsets), 2)
        The positions in the current ego frame (x right, y forward) [m].
    """
    clean = copy.deepcopy(expert)
    start = env.state
    state = env.predict(action.steering, action.throttle, start)
    out = []
    for frame in range(1, max(offsets) + 1):
        if frame in offsets:
            out.append(east_north_to_ego(state.x - start.x, state.y - start.y, start.heading))
        if frame < max(offsets):
            decision = clean.act(state, env.world, env.traffic)
            state = env.predict(decision.steering, decision.throttle, state)
    return np.array(out, dtype=np.float64)


@dataclass(frozen=True)
class LabelGap:
    """Recorded and intended waypoints of one recovery rollout.

    Attributes
    ----------
    recorded : ndarray, shape (T, 3, 2)
        The labels a recording gets: the positions actually reached 1, 2 and 3 s later, in the ego frame at
        each frame [m] (true poses, not the odometry's estimate).
    intended : ndarray, shape (T, 3, 2)
        [intended_waypoints][ipclab.sim.intended.intended_waypoints] at each frame [m].
    ideal : ndarray, shape (T, 3, 2)
        The lane centre's points 1, 2 and 3 s ahead at the cruise speed from each pose, in its ego frame
        ([ipclab.control.tracking.route_waypoints][]) [m]: what perfect waypoints would be.
    perturbed : ndarray of bool, shape (T,)
        A perturbation acts on some frame of the next 3 s (the labels' span), or on this one.
    steering : ndarray, shape (T,)
        The expert's steering label at each frame [-].
    """

    recorded: np.ndarray
    intended: np.ndarray
    ideal: np.ndarray
    perturbed: np.ndarray
    steering: np.ndarray

    def lateral_gap(self) -> np.ndarray:
        """recorded - intended across the lane (ego x, positive right) at 1, 2 and 3 s, shape (T, 3) [m]."""
        return self.recorded[:, :, 0] - self.intended[:, :, 0]

    def aim_angles(self) -> dict[str, np.ndarray]:
        """theta - 90 deg of (wp1 + wp2) / 2 of each set of waypoints, shape (T,) [rad] (positive = aim left),
        as [ipclab.online.steering.aim_angles][] measures a drive's: keys ``recorded``, ``intended``,
        ``ideal``."""
        def angle(wp: np.ndarray) -> np.ndarray:
            aim = wp[:, :2].mean(axis=1)
            return np.arctan2(aim[:, 1], aim[:, 0]) - np.pi / 2.0

        return {name: angle(getattr(self, name)) for name in ("recorded", "intended", "ideal")}


def label_gap(plan: RecordingPlan, max_frames: int | None = None) -> LabelGap:
    """Drive one planned recording's rollout ([recovery_rollout][ipclab.sim.recovery.recovery_rollout],
    seeded and perturbed as [record_frames][ipclab.sim.recording.record_frames] drives it, without the
    LiDAR) and keep, at every frame with 3 s of future, the recorded and the intended waypoints.

    Parameters
    ----------
    plan : RecordingPlan
        One of [plan_recordings][ipclab.sim.record.plan_recordings]; its ``recovery`` (None: a clean drive).
    max_frames : int, optional
        Stop after this many frames.

    Returns
    -------
    LabelGap
    """
    from ipclab.sim.env import CampusEnv
    from ipclab.sim.world import World

    env = CampusEnv(World.generate(plan.area, plan.world_seed), scan=False)
    hand = None if plan.recovery is None else Perturbation(plan.recovery, perturbation_seed(plan.seed))
    poses, intended, ideal, kinds, steering = [], [], [], [], []
    for frame in recovery_rollout(env, plan.route, plan.condition, plan.seed, hand, max_frames,
                                  plan.situations):
        s = frame.obs.state
        poses.append((s.x, s.y, s.heading))
        kinds.append(frame.perturbation)
        steering.append(frame.action.steering)
        intended.append(intended_waypoints(env, frame.expert, frame.action))
        ideal.append(route_waypoints(plan.route.xy, s, CRUISE_SPEED * WAYPOINT_PERIOD, len(OFFSETS)))
    poses = np.array(poses)
    span = max(OFFSETS)
    count = len(poses) - span
    if count < 1:
        raise ValueError(f"the rollout has {len(poses)} frames; labels need more than {span}")
    recorded = np.zeros((count, len(OFFSETS), 2))
    for t in range(count):
        x, y, h = poses[t]
        for i, k in enumerate(OFFSETS):
            recorded[t, i] = east_north_to_ego(poses[t + k, 0] - x, poses[t + k, 1] - y, h)
    active = np.array([k != "" for k in kinds])
    perturbed = np.array([active[t:t + span + 1].any() for t in range(count)])
    return LabelGap(recorded, np.array(intended[:count]), np.array(ideal[:count]), perturbed,
                    np.array(steering[:count]))
