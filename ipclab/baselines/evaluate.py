"""Offline test of the camera-LiDAR baselines, TransFuser and late fusion (the DeepIPCv2 paper's Table 3
rows "TransFuser, Late Fusion" and "TransFuser, Transformer"; [Conventions: training][conventions-training]).

The protocol is DeepIPCv2's ([ipclab.deepipcv2.metrics][]): the test recordings are replayed at batch 1 in
record order, so the baselines' two PID controllers
([BaselineController][ipclab.baselines.controller.BaselineController]) keep their state from frame to frame
and are reset at each recording's start. The baselines have no control heads, so the steering and throttle
that are scored are the PIDs' alone (the authors' test script). Per frame, against the recorded expert:

- MAE_WP: mean |error| over the 4 x 2 waypoint coordinates, 1, 2, 3 and 4 s ahead (the authors' L1);
- MAE_ST, MAE_TH: |error| of the PID steering and throttle;
- TM = MAE_WP + MAE_ST + MAE_TH.

**The baselines' TM sums a waypoint error over 4 waypoints (the authors' metric), where DeepIPCv2's Eq. 13
averages over 3 (1 to 3 s):** the 4 s waypoint, the one farthest ahead and the hardest to predict, weighs
on the baselines' MAE_WP and TM alone. The paper's Table 3 compares the two as they are, and so does
ipclab. A baseline sample also needs 16 frames (4 s) of future, so each recording gives 4 frames fewer than
DeepIPCv2 scores on the same split (the ``frames`` column says how many).

Runs, conditions and recordings are aggregated by [summarize][ipclab.deepipcv2.metrics.summarize] (mean over
frames per run, then the mean and population std over the runs of a condition), and the result is a
[BaselineEvaluation][ipclab.baselines.evaluate.BaselineEvaluation], an
[EvaluationResult][ipclab.deepipcv2.metrics.EvaluationResult] whose tables name the paper's TransFuser rows:
``ipclab evaluate`` and ``ipclab reproduce`` print, save and cache it as they do DeepIPCv2's.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
from torch import nn
from torch.utils.data import DataLoader
from tqdm.auto import tqdm

from ipclab._hash import sha256_file
from ipclab.baselines.controller import AUTHORS_GAINS, BaselineController
from ipclab.baselines.dataset import RGB_FOLDER, BaselineDataset
from ipclab.baselines.train import BASELINE_MODELS, BaselineCheckpoint, load_baseline_checkpoint
from ipclab.dataset.driving import resolve_split
from ipclab.dataset.layout import list_recordings, simulation_manifest
from ipclab.deepipcv2.metrics import METRICS, PAPER_TABLE3, EvaluationResult, summarize
from ipclab.perception.projection import HistogramConfig
from ipclab.runs import BEST, resolve_device, sync_run

# Model name (= its checkpoint folder for ``ipclab reproduce``) -> its paper Table 3 row ("TransFuser", v).
BASELINE_VARIANTS = {"latefusion": "Late Fusion", "transfuser": "Transformer"}
MODEL_LABELS = {"latefusion": "Late fusion", "transfuser": "TransFuser"}
BASELINE_VIEWS = "camera+histogram"  # EvaluationResult.views of a baseline: front image and 2-bin LiDAR BEV
WAYPOINTS = 4  # predicted and scored: 1, 2, 3, 4 s ahead


def baseline_gains(gains: str) -> str:
    """The PID gain preset a baseline drives with: ``"paper"`` (``ipclab evaluate``'s default) is the paper's
    experiment, whose baselines ran with the authors' code's gains (``"reference"``); any other name is kept.
    """
    return AUTHORS_GAINS if gains == "paper" else gains


def baseline_frame_errors(pred_waypoints, true_waypoints, pred_steering, true_steering, pred_throttle,
                          true_throttle) -> np.ndarray:
    """Per-frame errors of the baselines' offline test (the authors' metric; see the module docstring).

    Parameters
    ----------
    pred_waypoints, true_waypoints : array_like, shape (N, 4, 2)
        Predicted and ground-truth waypoints 1 to 4 s ahead in the ego frame [m].
    pred_steering, true_steering, pred_throttle, true_throttle : array_like, shape (N,)
        PID and recorded steering and throttle.

    Returns
    -------
    ndarray, shape (N, 4)
        Columns TM, MAE_WP (mean |error| over the 8 coordinates), MAE_ST, MAE_TH
        (``ipclab.deepipcv2.metrics.METRICS``).
    """
    pw, tw = np.asarray(pred_waypoints, dtype=np.float64), np.asarray(true_waypoints, dtype=np.float64)
    if pw.ndim != 3 or pw.shape[1:] != (WAYPOINTS, 2) or pw.shape != tw.shape:
        raise ValueError(f"waypoints must both have shape (N, 4, 2), got {pw.shape} and {tw.shape}")
    rest = [np.asarray(a, dtype=np.float64) for a in (pred_steering, true_steering, pred_throttle,
                                                      true_throttle)]
    if any(a.shape != (pw.shape[0],) for a in rest):
        raise ValueError(f"steering and throttle must have shape ({pw.shape[0]},), got "
                         f"{[a.shape for a in rest]}")
    if not all(np.all(np.isfinite(a)) for a in (pw, tw, *rest)):
        raise ValueError("predictions and ground truth must be finite (found NaN or inf)")
    wp = np.abs(pw - tw).mean(axis=(1, 2))
    st, th = np.abs(rest[0] - rest[1]), np.abs(rest[2] - rest[3])
    return np.stack([wp + st + th, wp, st, th], axis=1)


class BaselineEvaluation(EvaluationResult):
    """[EvaluationResult][ipclab.deepipcv2.metrics.EvaluationResult] of a baseline: ``inputs`` is the model
    name (``"transfuser"`` or ``"latefusion"``), ``views`` is ``"camera+histogram"``, ``waypoints`` has shape
    (N, 4, 2), and the tables put the paper's TransFuser row of Table 3 beside each condition."""

    @property
    def variant(self) -> str:
        """The model's row of the paper's Table 3 (``"Transformer"`` or ``"Late Fusion"``)."""
        return BASELINE_VARIANTS[self.inputs]

    def rows(self) -> list[dict]:
        """Table rows: ours and the paper's (Table 3) per condition, then runs and recordings."""
        paper, out = PAPER_TABLE3[("TransFuser", self.variant)], []
        for level, scores in (("condition", self.conditions), ("run", self.runs),
                              ("recording", self.recordings)):
            for s in scores:
                std = {f"{m}_std": s.std[m] if level == "condition" else "" for m in METRICS}
                out.append({"level": level, "name": s.name, "model": self.model_name, "variant": self.variant,
                            "runs": s.runs, "frames": s.frames, **{m: s.mean[m] for m in METRICS}, **std})
                p = paper.get(s.name) if level == "condition" else None
                if p is not None:
                    out.append({"level": "paper", "name": s.name, "model": "TransFuser (paper Table 3)",
                                "variant": self.variant, "runs": 3, "frames": "", "tm": p.tm,
                                "mae_wp": p.mae_wp, "mae_st": p.mae_st, "mae_th": p.mae_th,
                                "tm_std": p.tm_std, "mae_wp_std": "", "mae_st_std": "", "mae_th_std": ""})
        return out

    def to_markdown(self) -> str:
        """The Table 3-shaped table of
        [EvaluationResult][ipclab.deepipcv2.metrics.EvaluationResult.to_markdown], and
        under it what the baseline reads and how its MAE_WP differs from DeepIPCv2's."""
        table = super().to_markdown().split("\n\nPer-point classes:")[0]
        return (f"{table}\n\nInputs: the front camera image and the authors' 2-bin LiDAR histogram; MAE_WP "
                "over 4 waypoints (1-4 s, the authors' metric), DeepIPCv2's over 3.\n")


def evaluate_baseline(model: nn.Module, dataset: BaselineDataset, gains: str = AUTHORS_GAINS,
                      device: str = "cpu", batch_size: int = 1, model_name: str | None = None,
                      progress: bool = True, clip_angle: bool = True) -> BaselineEvaluation:
    """Run the baselines' offline test of ``model`` on ``dataset`` in record order (module docstring).

    Parameters
    ----------
    model : TransFuser or LateFusion
    dataset : BaselineDataset
        Usually the test split.
    gains : str
        PID gain preset of the [BaselineController][ipclab.baselines.controller.BaselineController]
        (``"reference"``, the authors'; ``"paper"`` means the same, see
        [baseline_gains][ipclab.baselines.evaluate.baseline_gains]).
    device : str
        Where the network runs.
    batch_size : int
        Frames per network call: 1 is the authors' protocol; the network is in eval mode, so larger batches
        give the same outputs up to float rounding, faster. The PIDs always step frame by frame in order.
    model_name : str, optional
        Label in the tables (default ``"TransFuser (ipclab)"`` or ``"Late fusion (ipclab)"``).
    progress : bool
        Show a tqdm bar.
    clip_angle : bool
        The authors' clip of the aim angle to [0, 180] deg (see the controller).

    Returns
    -------
    BaselineEvaluation
        Per-condition mean and std over runs, per-run and per-recording means, and per frame the errors
        (N, 4), PID steering and throttle (N,) and predicted waypoints (N, 4, 2) [m], in dataset order.
    """
    if batch_size < 1:
        raise ValueError(f"batch_size must be >= 1, got {batch_size}")
    name = next((k for k, (cls, _) in BASELINE_MODELS.items() if isinstance(model, cls)), None)
    if name is None:
        raise TypeError(f"model must be a TransFuser or LateFusion, got {type(model).__name__}")
    dev = resolve_device(device)
    model = model.to(dev).eval()
    controller = BaselineController(baseline_gains(gains), clip_angle=clip_angle)
    n = len(dataset)
    waypoints, steering, throttle = np.zeros((n, WAYPOINTS, 2)), np.zeros(n), np.zeros(n)
    previous = None
    loader = DataLoader(dataset, batch_size=batch_size, shuffle=False)
    with torch.inference_mode():
        for batch in tqdm(loader, desc="evaluating", disable=not progress, leave=False):
            b = {k: v.to(dev) for k, v in batch.items()}
            wps = model(b["image"], b["lidar"], b["velocity"], b["rp1"], b["rp2"]).double().cpu().numpy()
            for j, index in enumerate(batch["index"].tolist()):
                recording = dataset.samples[index].recording
                if recording != previous:
                    controller.reset()
                    previous = recording
                control = controller.step(wps[j], np.abs(dataset.wheels[index]))  # |w|, as into the net
                waypoints[index] = wps[j]
                steering[index], throttle[index] = control.steering, control.throttle
    errors = baseline_frame_errors(waypoints, dataset.waypoints, steering, dataset.steering, throttle,
                                   dataset.throttle)
    runs, conditions = summarize(errors, [s.recording.condition for s in dataset.samples])
    recordings = []
    for rec, group in itertools.groupby(range(n), key=lambda i: dataset.samples[i].recording):
        rows = list(group)  # a recording's samples are consecutive
        recordings += summarize(errors[rows], [f"{rec.condition}/{rec.route}"] * len(rows))[0]
    return BaselineEvaluation(model_name or f"{MODEL_LABELS[name]} (ipclab)", name, BASELINE_VIEWS,
                              conditions, runs, recordings, errors, steering, throttle, waypoints,
                              {"labels": "none"})


def evaluate_baseline_checkpoint(checkpoint: str | Path | BaselineCheckpoint, data_root: str | Path,
                                 split: str = "test", device: str = "cpu", batch_size: int = 1,
                                 gains: str = AUTHORS_GAINS, progress: bool = True) -> BaselineEvaluation:
    """Offline test of a baseline checkpoint (``ipclab train --model transfuser|latefusion``) on a split.

    The checkpoint sets the network and the LiDAR histogram's grid it was trained on.

    Parameters
    ----------
    checkpoint : str, Path or BaselineCheckpoint
        A ``best.pt``/``last.pt`` of [train_baseline][ipclab.baselines.train.train_baseline], or one loaded.
    data_root : str or Path
        Dataset root in the published layout; every recording of the split needs ``stereolabs/rgb``.
    split : {"test", "val", "train"}
    device, batch_size, gains, progress
        As for [evaluate_baseline][ipclab.baselines.evaluate.evaluate_baseline].

    Raises
    ------
    FileNotFoundError
        A missing checkpoint, recording folder or camera folder (one line naming it).
    ValueError
        A checkpoint that is not a baseline's, or a split without samples.
    """
    ck = checkpoint if isinstance(checkpoint, BaselineCheckpoint) else load_baseline_checkpoint(checkpoint,
                                                                                               device)
    grid = ck.state.get("histogram_config")
    dataset = BaselineDataset(data_root, split, histogram=HistogramConfig(**grid) if grid else None,
                              progress=progress)
    name = f"{MODEL_LABELS[ck.train_config.model]} (ipclab, {ck.train_config.preset}, epoch {ck.epoch})"
    return evaluate_baseline(ck.model, dataset, gains=gains, device=device, batch_size=batch_size,
                             model_name=name, progress=progress)



# ------------------------------------------------------------------------------------- ipclab reproduce
@dataclass
class BaselineRun:
    """A baseline's checkpoint in a checkpoints folder of ``ipclab reproduce`` (``<folder>/<name>/best.pt``).

    Attributes
    ----------
    name : str
        ``"transfuser"`` or ``"latefusion"``: the folder and the model.
    path : Path
        The ``best.pt`` evaluated.
    sha256 : str
        Its SHA-256 (hex); it keys the evaluation cache.
    checkpoint : BaselineCheckpoint
    """

    name: str
    path: Path
    sha256: str
    checkpoint: BaselineCheckpoint = field(repr=False)

    def info(self) -> dict:
        """Plain mapping for ``versions.json``: path, hash, preset, seed, epochs and validation loss."""
        ck = self.checkpoint
        return {"path": str(self.path), "sha256": self.sha256, "model": self.name,
                "preset": ck.train_config.preset, "seed": ck.train_config.seed, "epoch": ck.epoch,
                "best_val_wp": ck.best_val, "parameters": sum(p.numel() for p in ck.model.parameters()
                                                               if p.requires_grad)}


def find_baselines(checkpoints: str | Path, device: str = "cpu") -> list[BaselineRun]:
    """The baseline runs of a checkpoints folder: ``transfuser/best.pt`` and ``latefusion/best.pt`` where
    present, each run first brought in line with its ``last.pt``
    ([sync_run][ipclab.runs.sync_run]).

    Raises
    ------
    ValueError
        A corrupt checkpoint, or one whose network is not the model its folder names.
    """
    runs = []
    for name in BASELINE_VARIANTS:
        path = Path(checkpoints) / name / BEST
        if not path.is_file():
            continue
        for note in sync_run(path.parent):
            tqdm.write(f"ipclab reproduce: note: {note}")
        ck = load_baseline_checkpoint(path, device)
        if ck.train_config.model != name:
            raise ValueError(f"{path} holds a {ck.train_config.model} network, but its folder names {name}")
        runs.append(BaselineRun(name, path, sha256_file(path), ck))
    return runs


def camera_note(data_root: str | Path, split: str = "test") -> str | None:
    """One line saying why the baselines cannot be scored on a split (recordings without camera images), or
    None when every recording has its ``stereolabs/rgb`` folder."""
    recordings = list_recordings(Path(data_root), [resolve_split(split)])
    missing = [r for r in recordings if not (r.path / RGB_FOLDER).is_dir()]
    if not missing:
        return None
    preset = (simulation_manifest(data_root) or {}).get("preset") or {}
    source = (preset.get("windows") or {}).get("source")
    if source:  # a cut of windows (the bundled split): it cannot be recorded again with the camera
        return (f"TransFuser rows not scored: {data_root} is a cut of windows from preset {source!r} without "
                f"camera images; score the baselines on a full split recorded with `ipclab simulate --preset "
                f"{source} --camera` (the bundled baselines' rows: README.md).")
    return (f"TransFuser rows not scored: {len(missing)} of {len(recordings)} recordings of {data_root} "
            f"have no {RGB_FOLDER.as_posix()} (first: {missing[0]}); the baselines need the front camera: "
            "record with `ipclab simulate --camera`.")


def evaluate_baselines(runs: list[BaselineRun], data_root: str | Path, split: str = "test",
                       device: str = "cpu", batch_size: int = 1, gains: str = AUTHORS_GAINS,
                       progress: bool = True,
                       cached: Callable[[BaselineRun], Path] | None = None) -> dict[str, BaselineEvaluation]:
    """Score each run as ``ipclab evaluate`` does
    ([evaluate_baseline_checkpoint][ipclab.baselines.evaluate.evaluate_baseline_checkpoint]), reading and
    writing the cached result at ``cached(run)`` when given.

    Returns
    -------
    dict
        Run name -> BaselineEvaluation, in the order of ``runs``.
    """
    results = {}
    for run in runs:
        path = cached(run) if cached is not None else None
        result = path and BaselineEvaluation.load(path)
        if result is None:
            result = evaluate_baseline_checkpoint(run.checkpoint, data_root, split, device, batch_size, gains,
                                                  progress)
            if path:
                result.dump(path)
        results[run.name] = result
    return results
