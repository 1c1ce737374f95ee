"""The offline test (paper Sec. IV-A, Eq. 13-15) run through the deployable agent instead of the bare network.

[replay_agent][ipclab.replay.replay_agent] drives a recording's frames through a
[DrivingAgent][ipclab.policy.DrivingAgent] exactly as the vehicle would have seen them (scan and classes,
GNSS fix, EKF heading, wheel speeds; the agent tracks the route itself);
[evaluate_agent][ipclab.replay.evaluate_agent] scores its outputs as
[evaluate_model][ipclab.metrics.evaluate_model] scores the network's, so the two can be compared number for
number (notebook 08).
"""

from __future__ import annotations

import numpy as np
from tqdm.auto import tqdm

from ipclab.dataset import DrivingDataset
from ipclab.io import load_scan
from ipclab.layout import Recording, heading_from_meta, read_meta, read_route
from ipclab.metrics import METRICS, EvaluationResult, Score, frame_errors, summarize


def scanned_frames(recording: Recording, labels: bool = True) -> list[str]:
    """The frames of a recording that have a scan (and its classes, with ``labels``), in record order.

    Only a recording's last frames may lack both (a future-pose frame of the bundled split, which supplies
    the waypoint ground truth of earlier frames and is never scored itself: ``data_samples/README.md``).
    ``labels=False`` asks for the scans alone, for an agent whose segmenter labels them.

    Raises
    ------
    FileNotFoundError
        If a frame without a scan (or lidseg) is followed by one with them.
    """
    frames = recording.frames()
    have = [recording.pcd_path(f).is_file() and (not labels or recording.lidseg_path(f).is_file())
            for f in frames]
    n = len(have) - next((i for i, h in enumerate(reversed(have)) if h), len(have))
    if not all(have[:n]):
        frame = frames[have.index(False)]
        what = "scan or lidseg" if labels else "scan"
        raise FileNotFoundError(f"{recording}: frame {frame} has meta but no {what}, and later frames do")
    return frames[:n]


def replay_agent(agent, recording: Recording, progress: bool = False) -> list:
    """Drive a recording through a [DrivingAgent][ipclab.policy.DrivingAgent] as the vehicle saw it.

    Each frame gives the agent what it has on the road: the scan and its classes (ego frame), the GNSS
    fix, the EKF heading and the wheel speeds from the meta file; the agent tracks the route itself. On
    frames with ground truth the outputs equal the offline test's up to float rounding (the agent folds
    BatchNorm into the convolutions). Frames at the end of a recording that hold no scan (see
    [scanned_frames][ipclab.replay.scanned_frames]) are not driven.

    Returns
    -------
    list of ipclab.policy.AgentOutput
        One per scanned frame of ``recording``, in record order.
    """
    agent.set_route(*read_route(recording.route_file))
    outputs = []
    labels = getattr(agent, "labels", None)
    recorded = labels is None or labels.oracle  # a segmenter labels the scans itself: no lidseg needed
    for frame in tqdm(scanned_frames(recording, recorded), desc=str(recording), disable=not progress,
                      leave=False):
        meta = read_meta(recording.meta_path(frame))
        scan = load_scan(recording.pcd_path(frame), recording.lidseg_path(frame) if recorded else None)
        outputs.append(agent.step(scan.points, scan.classes, float(meta["ublox_latitude"]),
                                  float(meta["ublox_longitude"]), heading_from_meta(meta),
                                  meta["whill_LR_wheel_angular_velo"]))
    if not outputs:
        what = "a scan and its lidseg" if recorded else "a scan"
        raise ValueError(f"{recording.path}: no frames with {what} in meta/ and velodyne/")
    return outputs


def evaluate_agent(agent, dataset: DrivingDataset, progress: bool = False) -> EvaluationResult:
    """The offline test (Eq. 13-15) run through a deployable agent instead of the bare network.

    Every recording of ``dataset`` is replayed with [replay_agent][ipclab.replay.replay_agent]; the agent's
    outputs on the frames that have ground truth are scored as
    [evaluate_model][ipclab.metrics.evaluate_model] scores the network's.

    Returns
    -------
    EvaluationResult
        Errors (N, 4), steering and throttle (N,), waypoints (N, 3, 2) in ``dataset`` order.
    """
    n = len(dataset)
    waypoints, steering, throttle = np.zeros((n, 3, 2)), np.zeros(n), np.zeros(n)
    slices = dataset.recording_slices()
    for rec, sl in tqdm(slices, desc="agent", unit="recording", disable=not progress):
        outputs = replay_agent(agent, rec)[: sl.stop - sl.start]  # samples are a recording's first frames
        waypoints[sl] = [o.waypoints for o in outputs]
        steering[sl], throttle[sl] = [o.steering for o in outputs], [o.throttle for o in outputs]
    errors = frame_errors(waypoints, dataset.waypoints, steering, dataset.steering, throttle,
                          dataset.throttle)
    runs, conditions = summarize(errors, [s.recording.condition for s in dataset.samples])
    recordings = [Score(f"{rec.condition}/{rec.route}", sl.stop - sl.start, 1,
                        dict(zip(METRICS, errors[sl].mean(axis=0))), dict.fromkeys(METRICS, 0.0))
                  for rec, sl in slices]
    return EvaluationResult("DeepIPCv2 (ipclab DrivingAgent)", agent.config.inputs, agent.config.views,
                            conditions, runs, recordings, errors, steering, throttle, waypoints)
