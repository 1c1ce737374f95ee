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
- [waypoint_noise][ipclab.online.steering.waypoint_noise]: the spectrum of what that fit leaves, the
  disturbance the PID's derivative sees;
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


@dataclass(frozen=True)
class WaypointNoise:
    """The spectrum of the predicted aim-point angle's residual:
    [waypoint_noise][ipclab.online.steering.waypoint_noise].

    Attributes
    ----------
    frequency : ndarray, shape (F,)
        0 .. the Nyquist frequency 1 / (2 DT) [Hz].
    psd : ndarray, shape (F,)
        One-sided power spectral density [rad^2/Hz].
    rms : float
        RMS of the residual [rad].
    high_share : float
        Share of its power at ``cutoff`` Hz or above [-]: what changes from frame to frame, which a derivative
        amplifies most.
    cutoff : float
        [Hz].
    segments : int
        Stretches of ``segment`` usable frames averaged.
    """

    frequency: np.ndarray
    psd: np.ndarray
    rms: float
    high_share: float
    cutoff: float
    segments: int


def waypoint_noise(predicted: np.ndarray, ideal: np.ndarray, response: WaypointResponse,
                   mask: np.ndarray | None = None, segment: int = 32, cutoff: float = 0.5) -> WaypointNoise:
    """Welch's estimate of the spectrum of predicted_k - g ideal_{k - lag} - bias (``response``'s fit).

    The residual is cut into stretches of ``segment`` frames usable at k and k - lag, each under a Hann
    window; their periodograms are averaged (no overlap) and scaled to a one-sided density, so that its sum
    times the bin width is the residual's mean square.

    Parameters
    ----------
    predicted, ideal : ndarray, shape (T,)
        Aim-point angle errors [rad] ([aim_angles][ipclab.online.steering.aim_angles]).
    response : WaypointResponse
        The fit whose residual this is.
    mask : ndarray of bool, shape (T,), optional
        Usable frames (all by default).
    segment : int
        Frames per stretch, >= 8.
    cutoff : float
        [Hz], in (0, 1 / (2 DT)).

    Returns
    -------
    WaypointNoise
    """
    p, q = np.asarray(predicted, np.float64), np.asarray(ideal, np.float64)
    ok = np.ones(p.shape, bool) if mask is None else np.asarray(mask, bool)
    if p.ndim != 1 or p.shape != q.shape or ok.shape != p.shape:
        raise ValueError(f"predicted, ideal and mask must be 1-D of one length, got {p.shape}, {q.shape}, "
                         f"{ok.shape}")
    nyquist = 0.5 / DT
    if segment < 8 or not 0 < cutoff < nyquist:
        raise ValueError(f"need segment >= 8 and 0 < cutoff < {nyquist} Hz, got {segment}, {cutoff}")
    lag = response.lag
    residual = p[lag:] - response.gain * q[: len(q) - lag] - response.bias
    good = ok[lag:] & ok[: len(ok) - lag] & np.isfinite(residual)
    window = np.hanning(segment)
    spectra, pieces = [], []
    start = 0
    while start + segment <= len(residual):
        if good[start:start + segment].all():
            piece = residual[start:start + segment]
            pieces.append(piece)
            spectra.append(np.abs(np.fft.rfft(piece * window)) ** 2)
            start += segment
        else:
            start += 1
    if not spectra:
        raise ValueError(f"no stretch of {segment} usable frames to estimate a spectrum from")
    psd = np.mean(spectra, axis=0) * DT / np.sum(window**2)
    psd[1:] *= 2.0  # one-sided: every bin but 0 Hz, and the Nyquist bin of an even segment, counts twice
    if segment % 2 == 0:
        psd[-1] /= 2.0
    frequency = np.fft.rfftfreq(segment, DT)
    high = frequency >= cutoff
    return WaypointNoise(frequency, psd, float(np.sqrt(np.mean(np.concatenate(pieces) ** 2))),
                         float(psd[high].sum() / psd.sum()), float(cutoff), len(spectra))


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
