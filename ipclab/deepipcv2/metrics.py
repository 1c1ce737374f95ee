"""The offline metrics of the DeepIPCv2 paper (Sec. III-D and IV-A, Eq. 13-15;
[Conventions: training][conventions-training]), the paper's Tables 3 and 4, and a scored test's result.

Pure numpy: how errors are scored and summed up here, how a network or a driver is run on a test split in
[ipclab.deepipcv2.evaluate][] (the camera-LiDAR baselines are scored with the same functions).

The offline test replays expert recordings: batch 1 in record order, so the PID controllers inside
[ipclab.deepipcv2.policy.ControlPolicy][] keep their state from frame to frame (reset at each recording's
start), and the steering and throttle that are scored are the *blended* outputs of Algorithm 1, with the
blending weights beta taken from the checkpoint's MGN loss weights. Per frame:

- MAE_WP: mean |error| over the 3 x 2 waypoint coordinates (Eq. 13),
- MAE_ST, MAE_TH: |error| of the final steering and throttle (Eq. 14),
- TM = MAE_WP + MAE_ST + MAE_TH (Eq. 15).

A test *run* is one condition folder (``noon0``: every test route driven once); its score is the mean over
all its frames. A condition (noon, evening, night) reports the mean and the standard deviation over its runs
(``noon0..2``), as the paper's Table 3 does. The standard deviation is the population one (ddof = 0); the
paper does not say which it used.
"""

from __future__ import annotations

import csv
import io
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from ipclab._atomic import atomic_write, atomic_write_files
from ipclab.dataset.labels import ORACLE
from ipclab.dataset.layout import TRAIN_CONDITIONS, condition_group

METRICS = ("tm", "mae_wp", "mae_st", "mae_th")


@dataclass(frozen=True)
class PaperScore:
    """One cell group of the paper's Tables 3-4: TM mean and std over runs, and the three MAEs."""

    tm: float
    tm_std: float
    mae_wp: float
    mae_st: float
    mae_th: float


def _scores(*rows: tuple[float, ...]) -> dict[str, PaperScore]:
    return {c: PaperScore(*r) for c, r in zip(TRAIN_CONDITIONS, rows)}


# Paper Table 3 (offline test, ablation and comparison), keyed (model, variant) -> condition; each row is
# (TM, TM std, MAE_WP, MAE_ST, MAE_TH) for noon, evening, night.
PAPER_TABLE3 = {
    ("TransFuser", "Late Fusion"): _scores((0.211, 0.007, 0.087, 0.097, 0.027),
                                           (0.213, 0.006, 0.089, 0.097, 0.027),
                                           (0.218, 0.002, 0.090, 0.099, 0.029)),
    ("TransFuser", "Transformer"): _scores((0.192, 0.006, 0.073, 0.093, 0.026),
                                           (0.193, 0.008, 0.073, 0.094, 0.026),
                                           (0.197, 0.003, 0.075, 0.094, 0.028)),
    ("DeepIPCv2", "dep"): _scores((0.276, 0.004, 0.116, 0.123, 0.037),
                                  (0.281, 0.007, 0.119, 0.126, 0.036),
                                  (0.278, 0.005, 0.115, 0.125, 0.038)),
    ("DeepIPCv2", "seg"): _scores((0.168, 0.005, 0.059, 0.085, 0.024),
                                  (0.167, 0.006, 0.059, 0.084, 0.023),
                                  (0.170, 0.002, 0.059, 0.086, 0.026)),
    ("DeepIPCv2", "segdep"): _scores((0.196, 0.007, 0.074, 0.095, 0.026),
                                     (0.199, 0.008, 0.076, 0.097, 0.026),
                                     (0.198, 0.004, 0.072, 0.097, 0.028)),
}
# Paper Table 4 (DeepIPCv2 on segmentation input, one or both perspectives), keyed views -> condition.
PAPER_TABLE4 = {
    "front": _scores((0.258, 0.006, 0.062, 0.173, 0.023), (0.258, 0.014, 0.063, 0.173, 0.022),
                     (0.263, 0.005, 0.061, 0.177, 0.025)),
    "bev": _scores((0.171, 0.006, 0.063, 0.084, 0.024), (0.171, 0.005, 0.062, 0.085, 0.023),
                   (0.174, 0.004, 0.062, 0.086, 0.026)),
    "both": PAPER_TABLE3[("DeepIPCv2", "seg")],
}
VARIANT_NAMES = {"seg": "Segmentation", "dep": "Logarithmic Depth",
                 "segdep": "Segmentation + Logarithmic Depth"}
PERSPECTIVE_NAMES = {"front": "Front", "bev": "BEV", "both": "Front + BEV"}


def paper_reference(inputs: str, views: str, condition: str) -> tuple[str, PaperScore] | None:
    """The paper's row for the same DeepIPCv2 variant, as (``"Table 3"``/``"Table 4"``, score), or None."""
    if views == "both" and ("DeepIPCv2", inputs) in PAPER_TABLE3:
        return (("Table 3", PAPER_TABLE3[("DeepIPCv2", inputs)].get(condition))
                if condition in TRAIN_CONDITIONS else None)
    if inputs == "seg" and views in PAPER_TABLE4 and condition in TRAIN_CONDITIONS:
        return "Table 4", PAPER_TABLE4[views][condition]
    return None


def frame_errors(
    pred_waypoints, true_waypoints, pred_steering, true_steering, pred_throttle, true_throttle
) -> np.ndarray:
    """Per-frame errors of Eq. 13-15.

    Parameters
    ----------
    pred_waypoints, true_waypoints : array_like, shape (N, 3, 2)
        Predicted and ground-truth waypoints [m].
    pred_steering, true_steering, pred_throttle, true_throttle : array_like, shape (N,)
        Final (blended) and recorded steering and throttle.

    Returns
    -------
    ndarray, shape (N, 4)
        Columns TM, MAE_WP (mean |error| over the 6 coordinates), MAE_ST, MAE_TH (see ``METRICS``).
    """
    pw, tw = np.asarray(pred_waypoints, dtype=np.float64), np.asarray(true_waypoints, dtype=np.float64)
    if pw.ndim != 3 or pw.shape[1:] != (3, 2) or pw.shape != tw.shape:
        raise ValueError(f"waypoints must both have shape (N, 3, 2), got {pw.shape} and {tw.shape}")
    rest = [
        np.asarray(a, dtype=np.float64) for a in (pred_steering, true_steering, pred_throttle, true_throttle)
    ]
    if any(a.shape != (pw.shape[0],) for a in rest):
        raise ValueError(
            f"steering and throttle must have shape ({pw.shape[0]},), got {[a.shape for a in rest]}"
        )
    if not all(np.all(np.isfinite(a)) for a in (pw, tw, *rest)):
        raise ValueError("predictions and ground truth must be finite (found NaN or inf)")
    wp = np.abs(pw - tw).mean(axis=(1, 2))
    st, th = np.abs(rest[0] - rest[1]), np.abs(rest[2] - rest[3])
    return np.stack([wp + st + th, wp, st, th], axis=1)


@dataclass(frozen=True)
class Score:
    """Mean metrics of a group of frames (a recording or a run), or of runs (a condition) with their std."""

    name: str  # recording "noon0/route_04", run "noon0" or condition "noon"
    frames: int
    runs: int
    mean: dict[str, float]  # keys METRICS
    std: dict[str, float]  # over runs (0 for one run, recordings and runs)


def summarize(errors: np.ndarray, runs: list[str]) -> tuple[list[Score], list[Score]]:
    """Per-run means of per-frame errors and per-condition mean and std over runs (Table 3's layout).

    Parameters
    ----------
    errors : ndarray, shape (N, 4)
        [frame_errors][ipclab.deepipcv2.metrics.frame_errors] output.
    runs : list of str, length N
        Run (test condition folder, e.g. ``"noon1"``) of each frame.

    Returns
    -------
    run_scores, condition_scores : list of Score
        Conditions in the order noon, evening, night, then any others alphabetically.
    """
    errors = np.asarray(errors, dtype=np.float64)
    if errors.ndim != 2 or errors.shape[1] != len(METRICS) or len(runs) != errors.shape[0] or not len(runs):
        raise ValueError(
            f"errors must have shape (N, 4) with N = len(runs) > 0, got {errors.shape} and {len(runs)}"
        )
    labels = np.asarray(runs)
    zero = dict.fromkeys(METRICS, 0.0)
    run_scores = [
        Score(r, int((labels == r).sum()), 1, dict(zip(METRICS, errors[labels == r].mean(axis=0))), zero)
        for r in sorted(set(runs), key=_condition_order)
    ]
    conditions = []
    for group in sorted({condition_group(r.name) for r in run_scores}, key=_condition_order):
        members = [r for r in run_scores if condition_group(r.name) == group]
        table = np.array([[r.mean[m] for m in METRICS] for r in members])
        mean, std = dict(zip(METRICS, table.mean(axis=0))), dict(zip(METRICS, table.std(axis=0)))
        conditions.append(Score(group, sum(r.frames for r in members), len(members), mean, std))
    return run_scores, conditions


def _condition_order(name: str) -> tuple[int, str]:
    group = condition_group(name)
    return (TRAIN_CONDITIONS.index(group) if group in TRAIN_CONDITIONS else len(TRAIN_CONDITIONS), name)


@dataclass
class EvaluationResult:
    """Offline-test scores of one model on one split, with the per-frame values behind them."""

    model_name: str
    inputs: str
    views: str
    conditions: list[Score]
    runs: list[Score]
    recordings: list[Score]
    errors: np.ndarray = field(repr=False)  # (N, 4) per frame, columns METRICS
    steering: np.ndarray = field(repr=False)  # (N,) blended steering
    throttle: np.ndarray = field(repr=False)  # (N,) blended throttle
    waypoints: np.ndarray = field(repr=False)  # (N, 3, 2) predicted waypoints [m]
    labels: dict = field(default_factory=lambda: {"labels": ORACLE})  # which classes: Labels.to_dict()

    def rows(self) -> list[dict]:
        """Table rows: ours and, where the paper has the same variant, the paper's, per condition."""
        variant = VARIANT_NAMES[self.inputs] + (
            "" if self.views == "both" else f", {PERSPECTIVE_NAMES[self.views]}"
        )
        out = []
        for c in self.conditions:
            out.append({"level": "condition", "name": c.name, "model": self.model_name, "variant": variant,
                        "runs": c.runs, "frames": c.frames, **{m: c.mean[m] for m in METRICS},
                        **{f"{m}_std": c.std[m] for m in METRICS}})
            ref = paper_reference(self.inputs, self.views, c.name)
            if ref is not None:
                table, p = ref
                out.append({"level": "paper", "name": c.name, "model": f"DeepIPCv2 (paper {table})",
                            "variant": variant, "runs": 3, "frames": "", "tm": p.tm, "mae_wp": p.mae_wp,
                            "mae_st": p.mae_st, "mae_th": p.mae_th, "tm_std": p.tm_std, "mae_wp_std": "",
                            "mae_st_std": "", "mae_th_std": ""})
        for level, scores in (("run", self.runs), ("recording", self.recordings)):
            out += [{"level": level, "name": s.name, "model": self.model_name, "variant": variant,
                     "runs": s.runs, "frames": s.frames, **{m: s.mean[m] for m in METRICS},
                     **{f"{m}_std": "" for m in METRICS}} for s in scores]
        return out

    def to_markdown(self) -> str:
        """A table shaped like the paper's Table 3 (conditions, TM mean +- std over runs, three MAEs), and
        under it which per-point classes the views were drawn from."""
        lines = ["| Condition | Model | Variant | Total Metric ↓ | MAE_WP ↓ | MAE_ST ↓ | MAE_TH ↓ |",
                 "|---|---|---|---|---|---|---|"]
        for r in self.rows():
            if r["level"] in ("condition", "paper"):
                lines.append(
                    f"| {r['name'].capitalize()} | {r['model']} | {r['variant']} | {r['tm']:.3f} ± "
                    f"{r['tm_std']:.3f} | {r['mae_wp']:.3f} | {r['mae_st']:.3f} | {r['mae_th']:.3f} |"
                )
        lab = self.labels
        source = ("oracle (the recorded lidseg, exact)" if lab.get("labels") == ORACLE else
                  f"PolarNet `{lab.get('checkpoint')}` (SHA-256 `{lab.get('sha256')}`)")
        lines += ["", f"Per-point classes: {source}."]
        return "\n".join(lines) + "\n"

    def to_csv(self) -> str:
        """All rows (conditions, the paper's, runs, recordings) as CSV text."""
        buf = io.StringIO()
        rows = self.rows()
        writer = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
        writer.writeheader()
        for r in rows:
            writer.writerow({k: (f"{v:.6f}" if isinstance(v, float) else v) for k, v in r.items()})
        return buf.getvalue()

    def dump(self, path: str | Path) -> None:
        """Write the whole result (scores, labels, per-frame arrays) as ``<path>.npz`` and ``<path>.json``,
        atomically; the JSON comes last and marks the pair complete.
        [load][ipclab.deepipcv2.metrics.EvaluationResult.load] reads it back (``ipclab reproduce``'s
        cache)."""
        path = Path(path)
        doc = {"model_name": self.model_name, "inputs": self.inputs, "views": self.views,
               "labels": self.labels,
               **{k: [asdict(s) for s in getattr(self, k)] for k in ("conditions", "runs", "recordings")}}
        with atomic_write(path.with_suffix(".npz")) as f:
            np.savez(f, errors=self.errors, steering=self.steering, throttle=self.throttle,
                     waypoints=self.waypoints)
        with atomic_write(path.with_suffix(".json"), "w") as f:
            json.dump(doc, f)

    @classmethod
    def load(cls, path: str | Path) -> EvaluationResult | None:
        """A result written by [dump][ipclab.deepipcv2.metrics.EvaluationResult.dump], or None when it is
        absent or unreadable (evaluate again). Results written before labels were recorded are the
        oracle's."""
        path = Path(path)
        try:
            doc = json.loads(path.with_suffix(".json").read_text())
            with np.load(path.with_suffix(".npz")) as z:
                arrays = {k: z[k] for k in ("errors", "steering", "throttle", "waypoints")}
            scores = {k: [Score(**s) for s in doc[k]] for k in ("conditions", "runs", "recordings")}
            return cls(doc["model_name"], doc["inputs"], doc["views"], **scores, **arrays,
                       labels=doc.get("labels", {"labels": ORACLE}))
        except (OSError, ValueError, KeyError, TypeError):
            return None

    def save(self, directory: str | Path, stem: str = "eval") -> tuple[Path, Path]:
        """Write ``<stem>.csv`` and ``<stem>.md`` into ``directory`` as one commit; returns (csv, md).

        Both are written to temporary files first and renamed only when both are complete, the markdown
        first and the CSV last (``ipclab._atomic.atomic_write_files``): a failed write
        leaves both earlier versions, and a CSV that is new means the markdown beside it is new too.
        """
        csv_path, md_path = Path(directory) / f"{stem}.csv", Path(directory) / f"{stem}.md"
        atomic_write_files({md_path: self.to_markdown(), csv_path: self.to_csv()})
        return csv_path, md_path
