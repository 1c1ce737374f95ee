"""The offline test of DeepIPCv2 (paper Sec. IV-A, Eq. 13-15): a network, or the deployable driver, on a test
split.

[evaluate_model][ipclab.deepipcv2.evaluate.evaluate_model] and
[evaluate_checkpoint][ipclab.deepipcv2.evaluate.evaluate_checkpoint] run the network in record order with
Algorithm 1's controller, as the paper's Table 3 scores it ([ipclab.deepipcv2.metrics][]).
[replay_driver][ipclab.deepipcv2.evaluate.replay_driver] drives a recording's frames through a
[DeepIPCv2Driver][ipclab.deepipcv2.policy.DeepIPCv2Driver] exactly as the vehicle would have seen them (scan
and classes, GNSS fix, EKF heading, wheel speeds; the driver tracks the route itself);
[evaluate_driver][ipclab.deepipcv2.evaluate.evaluate_driver] scores its outputs as
[evaluate_model][ipclab.deepipcv2.evaluate.evaluate_model] scores the network's, so the two can be compared
number for number (notebook 08).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch.utils.data import DataLoader
from tqdm.auto import tqdm

from ipclab.dataset.driving import DrivingDataset
from ipclab.dataset.labels import ORACLE
from ipclab.dataset.layout import Recording, heading_from_meta, read_meta, read_route
from ipclab.deepipcv2.metrics import METRICS, EvaluationResult, Score, frame_errors, summarize
from ipclab.deepipcv2.network import DeepIPCv2
from ipclab.deepipcv2.policy import ControlPolicy
from ipclab.deepipcv2.training import Checkpoint, load_checkpoint
from ipclab.perception.scans import load_scan
from ipclab.runs import resolve_device


def scanned_frames(recording: Recording, labels: bool = True) -> list[str]:
    """The frames of a recording that have a scan (and its classes, with ``labels``), in record order.

    Only a recording's last frames may lack both (a future-pose frame of the bundled split, which supplies
    the waypoint ground truth of earlier frames and is never scored itself: ``data_samples/README.md``).
    ``labels=False`` asks for the scans alone, for a driver whose segmenter labels them.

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


def replay_driver(driver, recording: Recording, progress: bool = False) -> list:
    """Drive a recording through a [DeepIPCv2Driver][ipclab.deepipcv2.policy.DeepIPCv2Driver] as the vehicle
    saw it.

    Each frame gives the driver what it has on the road: the scan and its classes (ego frame), the GNSS
    fix, the EKF heading and the wheel speeds from the meta file; the driver tracks the route itself. On
    frames with ground truth the outputs equal the offline test's up to float rounding (the driver folds
    BatchNorm into the convolutions). Frames at the end of a recording that hold no scan (see
    [scanned_frames][ipclab.deepipcv2.evaluate.scanned_frames]) are not driven.

    Returns
    -------
    list of ipclab.deepipcv2.policy.DriverOutput
        One per scanned frame of ``recording``, in record order.
    """
    driver.set_route(*read_route(recording.route_file))
    outputs = []
    labels = getattr(driver, "labels", None)
    recorded = labels is None or labels.oracle  # a segmenter labels the scans itself: no lidseg needed
    for frame in tqdm(scanned_frames(recording, recorded), desc=str(recording), disable=not progress,
                      leave=False):
        meta = read_meta(recording.meta_path(frame))
        scan = load_scan(recording.pcd_path(frame), recording.lidseg_path(frame) if recorded else None)
        outputs.append(driver.step(scan.points, scan.classes, float(meta["ublox_latitude"]),
                                  float(meta["ublox_longitude"]), heading_from_meta(meta),
                                  meta["whill_LR_wheel_angular_velo"]))
    if not outputs:
        what = "a scan and its lidseg" if recorded else "a scan"
        raise ValueError(f"{recording.path}: no frames with {what} in meta/ and velodyne/")
    return outputs


def evaluate_driver(driver, dataset: DrivingDataset, progress: bool = False) -> EvaluationResult:
    """The offline test (Eq. 13-15) run through a deployable driver instead of the bare network.

    Every recording of ``dataset`` is replayed with [replay_driver][ipclab.deepipcv2.evaluate.replay_driver];
    the driver's outputs on the frames that have ground truth are scored as
    [evaluate_model][ipclab.deepipcv2.evaluate.evaluate_model] scores the network's.

    Returns
    -------
    EvaluationResult
        Errors (N, 4), steering and throttle (N,), waypoints (N, 3, 2) in ``dataset`` order.
    """
    n = len(dataset)
    waypoints, steering, throttle = np.zeros((n, 3, 2)), np.zeros(n), np.zeros(n)
    slices = dataset.recording_slices()
    for rec, sl in tqdm(slices, desc="driver", unit="recording", disable=not progress):
        outputs = replay_driver(driver, rec)[: sl.stop - sl.start]  # samples are a recording's first frames
        waypoints[sl] = [o.waypoints for o in outputs]
        steering[sl], throttle[sl] = [o.steering for o in outputs], [o.throttle for o in outputs]
    errors = frame_errors(waypoints, dataset.waypoints, steering, dataset.steering, throttle,
                          dataset.throttle)
    runs, conditions = summarize(errors, [s.recording.condition for s in dataset.samples])
    recordings = [Score(f"{rec.condition}/{rec.route}", sl.stop - sl.start, 1,
                        dict(zip(METRICS, errors[sl].mean(axis=0))), dict.fromkeys(METRICS, 0.0))
                  for rec, sl in slices]
    return EvaluationResult("DeepIPCv2 (ipclab DeepIPCv2Driver)", driver.config.inputs, driver.config.views,
                            conditions, runs, recordings, errors, steering, throttle, waypoints)


def evaluate_model(model: DeepIPCv2, loss_weights, dataset: DrivingDataset, gains: str = "paper",
                   device: str = "cpu", batch_size: int = 1, model_name: str = "DeepIPCv2 (ipclab)",
                   progress: bool = True) -> EvaluationResult:
    """Run the offline test (Eq. 13-15) of ``model`` on ``dataset`` in record order.

    Parameters
    ----------
    model : DeepIPCv2
    loss_weights : array_like, shape (3,)
        MGN weights (a0, a1, a2) that set Algorithm 1's blending betas.
    dataset : DrivingDataset
        Usually the test split; its views must match the model's.
    gains : str
        PID gain preset for [ipclab.deepipcv2.policy.ControlPolicy][].
    device : str
        Where the network runs.
    batch_size : int
        Frames per network call. 1 is the paper's protocol; the network is in eval mode, so larger batches
        give the same outputs faster. The PID always steps frame by frame in record order.
    model_name : str
        Label of the model in the tables.
    progress : bool
        Show a tqdm bar.

    Returns
    -------
    EvaluationResult
        Per-condition mean and std over runs, per-run and per-recording means, and the per-frame errors
        (N, 4), blended steering and throttle (N,) and predicted waypoints (N, 3, 2) in dataset order.
    """
    if batch_size < 1:
        raise ValueError(f"batch_size must be >= 1, got {batch_size}")
    dev = resolve_device(device)
    model = model.to(dev).eval()
    policy = ControlPolicy(np.asarray(loss_weights, dtype=np.float64), gains=gains)
    n = len(dataset)
    waypoints, steering, throttle = np.zeros((n, 3, 2)), np.zeros(n), np.zeros(n)
    previous = None
    loader = DataLoader(dataset, batch_size=batch_size, shuffle=False)
    with torch.inference_mode():
        for batch in tqdm(loader, desc="evaluating", disable=not progress, leave=False):
            b = {k: v.to(dev) for k, v in batch.items()}
            out = model(b.get("front"), b.get("bev"), b["rp1"], b["rp2"], b["wheels"], b["command"])
            wps, sts, ths = (t.double().cpu().numpy() for t in (out.waypoints, out.steering, out.throttle))
            for j, index in enumerate(batch["index"].tolist()):
                recording = dataset.samples[index].recording
                if recording != previous:
                    policy.reset()
                    previous = recording
                action = policy.act(wps[j], float(sts[j]), float(ths[j]), dataset.wheels[index])
                waypoints[index], steering[index], throttle[index] = wps[j], action.steering, action.throttle
    errors = frame_errors(
        waypoints, dataset.waypoints, steering, dataset.steering, throttle, dataset.throttle
    )
    runs, conditions = summarize(errors, [s.recording.condition for s in dataset.samples])
    recordings = [Score(f"{rec.condition}/{rec.route}", sl.stop - sl.start, 1,
                        dict(zip(METRICS, errors[sl].mean(axis=0))), dict.fromkeys(METRICS, 0.0))
                  for rec, sl in dataset.recording_slices()]
    cfg = model.config
    labels = dataset.labels.to_dict() if hasattr(dataset, "labels") else {"labels": ORACLE}
    return EvaluationResult(model_name, cfg.inputs, cfg.views, conditions, runs, recordings, errors, steering,
                            throttle, waypoints, labels)


def evaluate_checkpoint(checkpoint: str | Path | Checkpoint, data_root: str | Path, split: str = "test",
                        device: str = "cpu", batch_size: int = 1, gains: str = "paper",
                        cache_dir: str | Path | None = None, progress: bool = True,
                        segmenter=None) -> EvaluationResult:
    """Offline test of a training checkpoint on a dataset in the published layout (paper Table 3).

    The checkpoint alone sets the network, its input set and views, the projection config and the loss
    weights that blend MLP and PID outputs.

    Parameters
    ----------
    checkpoint : str, Path or Checkpoint
        A ``best.pt``/``last.pt`` of [ipclab.deepipcv2.training.train][], or one already loaded.
    data_root : str or Path
        Dataset root in the published layout.
    split : {"test", "val", "train"}
        Which recordings to replay (the paper's offline test uses ``test``).
    device, batch_size, gains, progress
        As for [evaluate_model][ipclab.deepipcv2.evaluate.evaluate_model].
    cache_dir : str or Path, optional
        Projection cache folder; ``<data_root>/.ipclab_cache`` when None.
    segmenter : str, Path, Segmenter or Labels, optional
        Per-point classes of the views: ``"oracle"`` (default, the recorded lidseg) or a PolarNet checkpoint
        ([DrivingDataset][ipclab.dataset.driving.DrivingDataset]); recorded in ``EvaluationResult.labels``.

    Returns
    -------
    EvaluationResult
    """
    ck = checkpoint if isinstance(checkpoint, Checkpoint) else load_checkpoint(checkpoint, device)
    dataset = DrivingDataset(data_root, split, inputs=ck.config.inputs, views=ck.config.views,
                             projection=ck.projection, cache_dir=cache_dir, progress=progress,
                             segmenter=segmenter)
    name = f"DeepIPCv2 (ipclab, {ck.train_config.preset}, epoch {ck.epoch})"
    return evaluate_model(ck.model, ck.loss_weights, dataset, gains=gains, device=device,
                          batch_size=batch_size, model_name=name, progress=progress)
