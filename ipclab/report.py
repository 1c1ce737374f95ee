"""The report of ``ipclab reproduce``: the paper's Tables 1, 3 and 4 beside ipclab's numbers, and pictures.

Tables 3 and 4 (offline test, Sec. V-A) put each variant's TM, MAE_WP, MAE_ST and MAE_TH per condition
(mean and std over the test runs) next to the published values of :data:`ipclab.metrics.PAPER_TABLE3` and
:data:`~ipclab.metrics.PAPER_TABLE4`; :func:`orderings` ranks the variants as the data ranked them and as
the paper did and says in a sentence whether the two agree. Table 1 (Model Specification) compares parameter
counts. The pictures: metric bars per condition, waypoints over the BEV of a few frames per condition,
training curves. ``versions.json`` records library versions, seeds, checkpoint hashes and data paths.
"""

from __future__ import annotations

import csv
import functools
import importlib.metadata
import io
import json
import os
import platform
import shutil
import subprocess
import sys
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import torch
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from tqdm.auto import tqdm

import ipclab
from ipclab._atomic import WriteError, atomic_path, atomic_write, write_error
from ipclab.io import load_scan
from ipclab.layout import TRAIN_CONDITIONS, condition_group
from ipclab.metrics import METRICS, PAPER_TABLE3, PAPER_TABLE4, EvaluationResult, PaperScore
from ipclab.model import DeepIPCv2, DeepIPCv2Config, count_parameters
from ipclab.projection import class_image, project_bev
from ipclab.train import read_log

# Paper Table 1 (Model Specification): trainable parameters in millions, as printed.
PAPER_PARAMETERS = {"dep": 5.91, "seg": 5.95, "segdep": 5.96}  # [M] DeepIPCv2, both views
POLARNET_PARAMETERS = 14.0  # [M] "around 14 million", the segmenter the seg and segdep variants add
TRANSFUSER_PARAMETERS = {"Late Fusion": 32.64, "Transformer": 66.23}  # [M] the paper's camera baseline
TABLES = {"table3": ("dep", "seg", "segdep"), "table4": ("front", "bev", "both")}  # paper row order
TABLE_TITLES = {"table3": "Table 3 (input sets, front + BEV)", "table4": "Table 4 (segmentation, views)"}
METRIC_LABELS = {"tm": "TM", "mae_wp": "MAE_WP [m]", "mae_st": "MAE_ST", "mae_th": "MAE_TH"}
COMMANDS = ("straight", "left", "right")  # Algorithm 1's command ids 0, 1, 2
DPI = 110  # [dots per inch] of the written figures
LIBRARIES = ("numpy", "torch", "matplotlib", "PyYAML", "tqdm", "pypcd4", "control", "filterpy")
PALETTE = ("#ffd000", "#00e5ff", "#ff4fd8", "#7dff5a", "#ff8a00", "#b08cff")  # predictions, per variant
STEERING_MISS = 0.3  # |predicted - expert| steering above which explain_frame calls the steering wrong
BEV_HALF_VIEW = 8.0  # [m] draw_frame shows at least x in +-8 m, wider to keep rp1 and rp2 in view
STAGING = ".writing-"  # + process id: the hidden folder a report is written into before it is moved in place


# ------------------------------------------------------------------------------------------------ tables
def _in_table(table: str, inputs: str, views: str) -> str | None:
    """The row key of a variant in a paper table (Table 3: inputs with both views; 4: views with seg)."""
    if table == "table3":
        return inputs if views == "both" else None
    return views if inputs == "seg" else None


def _score(result: EvaluationResult, condition: str):
    return next((c for c in result.conditions if c.name == condition), None)


def paper_score(table: str, key: str, condition: str) -> PaperScore | None:
    """The published score of one row of Table 3 (key = inputs) or 4 (key = views) for a condition."""
    source = {k[1]: v for k, v in PAPER_TABLE3.items() if k[0] == "DeepIPCv2"} if table == "table3" \
        else PAPER_TABLE4
    return source.get(key, {}).get(condition)


def conditions(repro) -> list[str]:
    """Conditions present in the results, in the paper's order (noon, evening, night), then others."""
    found = {c.name for r in repro.results.values() for c in r.conditions}
    return [c for c in TRAIN_CONDITIONS if c in found] + sorted(found - set(TRAIN_CONDITIONS))


def table_runs(repro, table: str) -> list:
    """The variant runs that belong to a table, in the paper's row order."""
    runs = [r for r in repro.runs if _in_table(table, r.inputs, r.views) is not None]
    return sorted(runs, key=lambda r: TABLES[table].index(_in_table(table, r.inputs, r.views)))


def comparison_rows(repro, table: str) -> list[dict]:
    """Rows of a Table 3 or 4 analogue: per condition, each variant's scores (ipclab) and the paper's.

    Every row has ``table, condition, source ("ipclab" | "paper"), variant, inputs, views, runs, frames``
    and the four metrics with their std over runs (``tm_std``, ...); paper rows have only ``tm_std``.
    Table 3 also lists the paper's TransFuser rows (camera baselines ipclab does not reproduce).
    """
    rows = []
    for cond in conditions(repro):
        for run in table_runs(repro, table):
            score = _score(repro.results[run.name], cond)
            if score is not None:
                rows.append({"table": table, "condition": cond, "source": "ipclab", "variant": run.name,
                             "inputs": run.inputs, "views": run.views, "runs": score.runs,
                             "frames": score.frames, **{m: score.mean[m] for m in METRICS},
                             **{f"{m}_std": score.std[m] for m in METRICS}})
            paper = paper_score(table, _in_table(table, run.inputs, run.views), cond)
            if paper is not None:
                rows.append(_paper_row(table, cond, run.name, run.inputs, run.views, paper))
        if table == "table3":
            rows += [_paper_row(table, cond, f"TransFuser {v}", "", "", s[cond])
                     for (m, v), s in PAPER_TABLE3.items() if m == "TransFuser" and cond in s]
    return rows


def _paper_row(table, cond, variant, inputs, views, p: PaperScore) -> dict:
    return {"table": table, "condition": cond, "source": "paper", "variant": variant, "inputs": inputs,
            "views": views, "runs": 3, "frames": None, "tm": p.tm, "mae_wp": p.mae_wp, "mae_st": p.mae_st,
            "mae_th": p.mae_th, "tm_std": p.tm_std, "mae_wp_std": None, "mae_st_std": None,
            "mae_th_std": None}


def rows_to_csv(rows: list[dict]) -> str:
    """CSV text of rows (floats with 6 decimals, as ``ipclab evaluate`` writes them; None as empty)."""
    buf = io.StringIO()
    if rows:
        writer = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
        writer.writeheader()
        for r in rows:
            writer.writerow({k: "" if v is None else f"{v:.6f}" if isinstance(v, float) else v
                             for k, v in r.items()})
    return buf.getvalue()


def _fmt(row: dict | None, metric: str, std: bool = False) -> str:
    if row is None:
        return "–"
    text = f"{row[metric]:.3f}"
    return text + (f" ± {row[metric + '_std']:.3f}" if std and row.get(metric + "_std") is not None else "")


def table_markdown(rows: list[dict]) -> str:
    """A Table 3/4 analogue as markdown: one line per condition and variant, ipclab beside the paper."""
    head = "| Condition | Variant | " + " | ".join(f"{METRIC_LABELS[m]} ipclab | paper" for m in METRICS)
    lines = [head + " | runs | frames |", "|---|---|" + "---|---|" * len(METRICS) + "---|---|"]
    keyed = {(r["condition"], r["variant"], r["source"]): r for r in rows}
    for cond, variant in dict.fromkeys((r["condition"], r["variant"]) for r in rows):
        ours, paper = keyed.get((cond, variant, "ipclab")), keyed.get((cond, variant, "paper"))
        cells = [f"{_fmt(ours, m, std=True)} | {_fmt(paper, m, std=m == 'tm')}" for m in METRICS]
        n = f"{ours['runs']} | {ours['frames']}" if ours else "– | –"
        lines.append(f"| {cond} | {variant} | " + " | ".join(cells) + f" | {n} |")
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class Ordering:
    """How one table's variants rank (lowest TM first) on one condition, here and in the paper."""

    table: str
    condition: str
    ours: list[tuple[str, float, float]]  # (variant, TM mean, TM std over runs), best first
    paper: list[tuple[str, float]]  # (paper row key, TM), best first
    agree: bool  # the data's ranking never contradicts the paper's
    sentence: str


def orderings(repro) -> list[Ordering]:
    """Rank each table's variants per condition, beside the paper's ranking of the same rows."""
    out = []
    for table in TABLES:
        runs = table_runs(repro, table)
        if len(runs) < 2:
            continue
        for cond in conditions(repro):
            scored = [(r, _score(repro.results[r.name], cond)) for r in runs]
            ours = sorted(((r.name, s.mean["tm"], s.std["tm"]) for r, s in scored if s), key=lambda t: t[1])
            keys = {r.name: _in_table(table, r.inputs, r.views) for r in runs}
            paper = sorted(((k, paper_score(table, k, cond).tm) for k in dict.fromkeys(keys.values())
                            if paper_score(table, k, cond) is not None), key=lambda t: t[1])
            if len(ours) < 2 or len(paper) < 2:
                continue
            rank = {k: i for i, (k, _) in enumerate(paper)}
            ranks = [rank[keys[name]] for name, _, _ in ours if keys[name] in rank]
            agree = all(a <= b for a, b in zip(ranks, ranks[1:]))
            out.append(Ordering(table, cond, ours, paper, agree, _sentence(table, cond, ours, paper, agree)))
    return out


def _sentence(table, cond, ours, paper, agree) -> str:
    here = " < ".join(f"{n} {tm:.3f}" for n, tm, _ in ours)
    there = " < ".join(f"{k} {tm:.3f}" for k, tm in paper)
    verdict = "The ranking agrees with the paper's." if agree else "The ranking differs from the paper's."
    close = [f"{a[0]} and {b[0]}" for a, b in zip(ours, ours[1:]) if b[1] - a[1] < max(a[2], b[2])]
    if close:
        verdict += " Within one std over runs: " + "; ".join(close) + "."
    return f"{TABLE_TITLES[table]}, {cond}: here {here}; paper {there}. {verdict}"


def parameter_rows(repro=None) -> list[dict]:
    """Paper Table 1 beside ipclab's counts: every variant in the paper and lite presets (and checkpoints)."""
    from ipclab.reproduce import VARIANTS  # deferred: ipclab.reproduce imports this module lazily

    rows = []
    bundled = {} if repro is None else {(r.inputs, r.views): r for r in repro.runs}
    for name, (inputs, views) in VARIANTS.items():
        counts = {p: preset_parameters(p, inputs, views) for p in ("paper", "lite")}
        run = bundled.get((inputs, views))
        published = PAPER_PARAMETERS.get(inputs) if views == "both" else None
        rows.append({"variant": name, "inputs": inputs, "views": views, "paper_preset": counts["paper"],
                     "lite_preset": counts["lite"], "checkpoint": None if run is None else run.parameters,
                     "checkpoint_preset": None if run is None else run.checkpoint.train_config.preset,
                     "paper_table1_M": published,
                     "segmenter_M": POLARNET_PARAMETERS if published and "seg" in inputs else None})
    return rows


@functools.cache
def preset_parameters(preset: str, inputs: str, views: str) -> int:
    """Trainable parameters of a freshly built network of a preset (``"paper"`` or ``"lite"``)."""
    return count_parameters(DeepIPCv2(getattr(DeepIPCv2Config, preset)(inputs, views)))


def parameters_markdown(rows: list[dict]) -> str:
    """Table 1 analogue as markdown (TransFuser's published counts in a note)."""
    lines = ["| Variant | ipclab paper preset | ipclab lite preset | evaluated checkpoint | paper Table 1 |",
             "|---|---|---|---|---|"]
    for r in rows:
        ck = f"{r['checkpoint']:,} ({r['checkpoint_preset']})" if r["checkpoint"] else "–"
        paper = "–" if r["paper_table1_M"] is None else f"{r['paper_table1_M']:.2f}M" + (
            f" + {r['segmenter_M']:.0f}M PolarNet" if r["segmenter_M"] else "")
        lines.append(f"| {r['variant']} | {r['paper_preset']:,} | {r['lite_preset']:,} | {ck} | {paper} |")
    note = ", ".join(f"{k} {v:.2f}M" for k, v in TRANSFUSER_PARAMETERS.items())
    return "\n".join(lines) + f"\n\nThe paper's TransFuser baselines (not reproduced): {note}.\n"


# ----------------------------------------------------------------------------------------------- frames
def frame_conditions(result: EvaluationResult) -> np.ndarray:
    """Condition (noon, evening, night) of every scored frame, shape (N,), from the recording scores."""
    return np.concatenate([[condition_group(s.name.split("/")[0])] * s.frames for s in result.recordings])


def select_frames(result: EvaluationResult, condition: str, k: int = 3) -> list[int]:
    """Frames of ``condition`` to look at: the largest TM, then evenly down to the smallest (k in all)."""
    idx = np.flatnonzero(frame_conditions(result) == condition)
    if k < 1 or idx.size == 0:
        return []
    order = idx[np.argsort(-result.errors[idx, 0], kind="stable")]
    picks = np.unique(np.round(np.linspace(0, order.size - 1, min(k, order.size))).astype(int))
    return [int(order[p]) for p in picks]


def worst_frames(result: EvaluationResult, k: int = 5) -> list[int]:
    """Indices of the ``k`` frames with the largest TM, largest first."""
    return [int(i) for i in np.argsort(-result.errors[:, 0], kind="stable")[:k]]


def explain_frame(result: EvaluationResult, dataset, index: int) -> dict:
    """Facts about one scored frame and plain-language reasons for its error, for looking at bad frames.

    The reasons are simple rules on the recorded and predicted values: which MAE dominates; the expert
    stopping while the model drives on (or the reverse); a steering miss larger than
    :data:`STEERING_MISS`, with the command; the first :data:`ipclab.pid.WINDOW` frames of a recording
    (the PID window still filling); the obstacle the simulated expert was slowing for (meta key
    ``sim_obstacle``, present in simulated data only); and how far the predicted 3-s waypoint lies from
    the true one.
    """
    from ipclab.layout import read_meta
    from ipclab.pid import WINDOW
    from ipclab.policy import THRESHOLD  # Algorithm 1: a throttle below 0.1 means "no action"

    sample = dataset.samples[index]
    tm, wp, st, th = (float(v) for v in result.errors[index])
    s_true, t_true = float(dataset.steering[index]), float(dataset.throttle[index])
    s_pred, t_pred = float(result.steering[index]), float(result.throttle[index])
    command = COMMANDS[int(dataset.command[index])]
    meta = read_meta(sample.recording.meta_path(sample.frame), required=())
    reasons = [f"{('waypoints', 'steering', 'throttle')[int(np.argmax([wp, st, th]))]} error dominates "
               f"(MAE_WP {wp:.3f} m, MAE_ST {st:.3f}, MAE_TH {th:.3f})"]
    if t_true < THRESHOLD <= t_pred:
        reasons.append(f"the expert was stopping (throttle {t_true:.2f}); the model drove on ({t_pred:.2f})")
    elif t_pred < THRESHOLD <= t_true:
        reasons.append(f"the model stopped (throttle {t_pred:.2f}); the expert drove on ({t_true:.2f})")
    if abs(s_pred - s_true) > STEERING_MISS:
        reasons.append(f"steering {s_pred:+.2f} against the expert's {s_true:+.2f} on a {command} command")
    if meta.get("sim_obstacle"):
        reasons.append(f"the expert was slowing for a {meta['sim_obstacle']} "
                       f"(target speed {float(meta.get('sim_target_speed', 0.0)):.2f} m/s)")
    if sample.position < WINDOW:
        reasons.append(f"frame {sample.position} of its recording: the PID's {WINDOW}-frame window is "
                       "filling")
    miss = result.waypoints[index, -1] - dataset.waypoints[index, -1]
    reasons.append(f"3-s waypoint off by {np.hypot(*miss):.2f} m ({miss[0]:+.2f} m right, {miss[1]:+.2f} m "
                   "forward)")
    return {"index": index, "recording": f"{sample.recording.condition}/{sample.recording.route}",
            "frame": sample.frame, "command": command, "tm": tm, "mae_wp": wp, "mae_st": st, "mae_th": th,
            "steering": (s_pred, s_true), "throttle": (t_pred, t_true), "reasons": reasons}


def draw_frame(ax, dataset, index: int, predictions: dict[str, np.ndarray], title: str = "") -> None:
    """Draw a frame's BEV classes with ground-truth and predicted waypoints and rp1/rp2 (metres, ego frame).

    Parameters
    ----------
    ax : matplotlib Axes
    dataset : ipclab.dataset.DrivingDataset
        Its projection config sets the picture's geometry.
    index : int
        Sample index.
    predictions : dict
        Label -> predicted waypoints, shape (3, 2) [m].
    """
    sample, p = dataset.samples[index], dataset.projection
    scan = load_scan(sample.recording.pcd_path(sample.frame), sample.recording.lidseg_path(sample.frame))
    image = class_image(project_bev(scan.points, scan.classes, "seg", p), background=(24, 24, 24))
    ax.set_facecolor((24 / 255, 24 / 255, 24 / 255))
    ax.imshow(image, extent=(-p.bev_x_max, p.bev_x_max, p.bev_y0, p.bev_y_max), interpolation="nearest")
    truth = np.vstack([[0.0, 0.0], dataset.waypoints[index]])
    ax.plot(truth[:, 0], truth[:, 1], "o-", color="white", mec="black", lw=2, ms=6, label="ground truth")
    for (label, wp), color in zip(predictions.items(), PALETTE):
        pts = np.vstack([[0.0, 0.0], wp])
        ax.plot(pts[:, 0], pts[:, 1], "s--", color=color, ms=4, lw=1.3, label=label)
    rp = np.stack([dataset.rp1[index], dataset.rp2[index]])
    ax.plot(rp[:, 0], rp[:, 1], "*", color="red", mec="white", ms=13, label="rp1, rp2")
    half = max(BEV_HALF_VIEW, float(np.abs(rp[:, 0]).max()) + 1.0)
    ax.set_xlim(-half, half)
    ax.set_ylim(p.bev_y0, max(p.bev_y_max, float(rp[:, 1].max()) + 1.0))
    ax.set_xlabel("x right [m]")
    ax.set_ylabel("y forward [m]")
    ax.set_title(title or f"{sample.recording.condition}/{sample.recording.route} frame {sample.frame}",
                 fontsize=9)


# ---------------------------------------------------------------------------------------------- figures
def _save(fig: Figure, path: Path) -> Path:
    FigureCanvasAgg(fig)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=DPI, bbox_inches="tight", format="png")
    return path


def figure_metrics(repro, condition: str, path: Path) -> Path:
    """Bars of TM and the three MAEs per variant on one condition, ipclab beside the paper."""
    fig = Figure(figsize=(15, 3.6), layout="constrained")
    names = [r.name for r in repro.runs]
    x = np.arange(len(names))
    for j, m in enumerate(METRICS):
        ax = fig.add_subplot(1, len(METRICS), j + 1)
        ours, err, paper, perr = [], [], [], []
        for r in repro.runs:
            s = _score(repro.results[r.name], condition)
            ours.append(np.nan if s is None else s.mean[m])
            err.append(0.0 if s is None else s.std[m])
            ps = [paper_score(t, k, condition) for t in TABLES if (k := _in_table(t, r.inputs, r.views))]
            ps = [q for q in ps if q is not None]
            paper.append(getattr(ps[0], m) if ps else np.nan)
            perr.append(ps[0].tm_std if ps and m == "tm" else 0.0)
        ax.bar(x - 0.2, ours, 0.4, yerr=err, capsize=3, color="#3a6ea5", label="ipclab")
        ax.bar(x + 0.2, paper, 0.4, yerr=perr, capsize=3, color="#c9c9c9", hatch="//", label="paper")
        ax.set_xticks(x, [n.replace("_", "\n") for n in names], fontsize=8)
        ax.set_title(f"{METRIC_LABELS[m]} ({condition})", fontsize=10)
        if j == 0:
            ax.legend(fontsize=8)
    fig.suptitle("Offline test, mean ± std over runs (paper Tables 3-4); lower is better", fontsize=10)
    return _save(fig, path)


def figure_waypoints(repro, dataset, condition: str, path: Path, frames: int) -> tuple[Path, list]:
    """A few frames of one condition: BEV classes, ground truth and every variant's predicted waypoints.

    Frames are picked by :func:`select_frames` on the TM of ``seg_both`` (or the first variant); ``dataset``
    is the evaluation dataset (:func:`ipclab.reproduce.evaluation_dataset`). Returns the figure's path and
    what was drawn (recording, frame, command, TM per variant).
    """
    ref = next((r for r in repro.runs if r.name == "seg_both"), repro.runs[0])
    picks = select_frames(repro.results[ref.name], condition, frames)
    fig = Figure(figsize=(4.2 * max(len(picks), 1), 5.2), layout="constrained")
    listed = []
    for j, i in enumerate(picks):
        s = dataset.samples[i]
        tms = {r.name: float(repro.results[r.name].errors[i, 0]) for r in repro.runs}
        title = (f"{s.recording.condition}/{s.recording.route} frame {s.frame}, "
                 f"{COMMANDS[int(dataset.command[i])]}\nTM {ref.name} {tms[ref.name]:.3f}")
        draw_frame(fig.add_subplot(1, len(picks), j + 1), dataset, i,
                   {r.name: repro.results[r.name].waypoints[i] for r in repro.runs}, title)
        listed.append({"condition": condition, "recording": f"{s.recording.condition}/{s.recording.route}",
                       "frame": s.frame, "command": COMMANDS[int(dataset.command[i])], "tm": tms})
    if picks:
        fig.legend(*fig.axes[0].get_legend_handles_labels(), loc="outside lower center", ncol=8, fontsize=8)
        ratio = max(np.ptp(ax.get_ylim()) / np.ptp(ax.get_xlim()) for ax in fig.axes)  # equal-aspect panels
        fig.set_size_inches(fig.get_figwidth(), 4.2 * ratio + 1.6)
    return _save(fig, path), listed


def figure_training(repro, path: Path) -> Path | None:
    """Validation (solid) and training (dashed) L1 sum per epoch of every variant with a log."""
    logs = {r.name: read_log(r.log) for r in repro.runs if r.log is not None}
    if not logs:
        return None
    fig = Figure(figsize=(7, 4), layout="constrained")
    ax = fig.add_subplot(1, 1, 1)
    for (name, log), color in zip(logs.items(), ("C0", "C1", "C2", "C3", "C4", "C5", "C6")):
        ax.plot(log["epoch"], log["val_metric"], "o-", color=color, ms=3, label=f"{name} val")
        ax.plot(log["epoch"], log["train_wp"] + log["train_st"] + log["train_th"], "x--", color=color, ms=3)
    ax.set_xlabel("epoch")
    ax.set_ylabel("L_WP + L_ST + L_TH (unweighted)")
    ax.set_title("Training curves (dashed: training set)", fontsize=10)
    ax.legend(fontsize=8)
    return _save(fig, path)


# ------------------------------------------------------------------------------------------- provenance
def environment() -> dict:
    """Library versions, interpreter, machine and the git commit of the ipclab source, for versions.json."""
    libraries = {}
    for name in LIBRARIES:
        try:
            libraries[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            libraries[name] = None
    return {"ipclab": ipclab.__version__, "git": _git(), "python": sys.version.split()[0],
            "platform": platform.platform(), "cpu_count": os.cpu_count(),
            "torch_threads": torch.get_num_threads(), "cuda": torch.version.cuda,
            "cuda_available": torch.cuda.is_available(), "libraries": libraries,
            "generated_utc": datetime.now(timezone.utc).isoformat(timespec="seconds")}


def _git() -> dict | None:
    where = Path(ipclab.__file__).parent
    if not (where.parent / "pyproject.toml").is_file():
        return None  # an installed package, not a source checkout
    try:
        head = subprocess.run(["git", "-C", str(where), "rev-parse", "HEAD"], capture_output=True, text=True,
                              timeout=10, check=True).stdout.strip()
        status = subprocess.run(["git", "-C", str(where), "status", "--porcelain", "--untracked-files=no"],
                                capture_output=True, text=True, timeout=10, check=True).stdout
    except (OSError, subprocess.SubprocessError):
        return None  # not a git checkout, or no git
    return {"commit": head, "modified_tracked_files": bool(status.strip())}


def versions(repro) -> dict:
    """Everything needed to say how the report's numbers were made (the ``versions.json`` mapping)."""
    s = repro.settings
    data = s["data"]
    sim = data.get("simulation") or {}
    return {**s["environment"], "command": s["command"],
            "evaluation": {k: s[k] for k in ("device", "batch_size", "gains", "split", "cache_dir")},
            "data": data, "seeds": {"simulation": sim.get("seed"),
                                    "training": {r.name: r.checkpoint.train_config.seed for r in repro.runs}},
            "checkpoints": {r.name: r.info() for r in repro.runs}}


# ------------------------------------------------------------------------------------------ whole report
def summary_text(repro) -> str:
    """What ``ipclab reproduce`` prints: per table the analogue, the orderings, then parameter counts."""
    tables = {t: comparison_rows(repro, t) for t in TABLES}
    parts = [f"## {TABLE_TITLES[t]} analogue: ipclab beside the paper\n\n{table_markdown(rows)}"
             for t, rows in tables.items() if any(r["source"] == "ipclab" for r in rows)]
    parts.append("## Orderings (lowest TM first)\n\n" + _orderings_markdown(repro))
    parts.append("## Table 1 analogue: trainable parameters\n\n" + parameters_markdown(parameter_rows(repro)))
    if getattr(repro, "online", None) is not None:
        parts.append(repro.online.markdown().rstrip())
    return "\n\n".join(parts) + "\n"


def _orderings_markdown(repro) -> str:
    found = orderings(repro)
    if not found:
        return "(fewer than two variants of a table were evaluated)\n"
    agree = sum(o.agree for o in found)
    return "\n".join(f"- {o.sentence}" for o in found) + (
        f"\n\nIn {agree} of {len(found)} comparisons the data ranks the variants as the paper does.\n")


def write_report(repro, frames: int = 3, cache_dir=None, progress: bool = True) -> list[Path]:
    """Write the report folder: tables (markdown and CSV), figures, ``versions.json``, ``README.md``.

    Returns the paths written. The files are first written (each atomically) into a hidden staging folder in
    the report folder and moved into place only when all of them are, ``README.md`` last: a full disk or a
    kill while the figures render leaves the earlier report whole, never half old and half new. A staging
    folder left by a killed run is removed by the next one.

    Raises
    ------
    ipclab._atomic.WriteError
        An ``OSError`` naming the report file that could not be written; the earlier report is kept.
    """
    out = Path(repro.out_dir)
    for left in out.glob(f"{STAGING}*"):
        if left.is_dir() and not _alive(left.name[len(STAGING):]):
            shutil.rmtree(left, ignore_errors=True)
    stage = out / f"{STAGING}{os.getpid()}"
    try:
        try:
            written = _write_files(repro, stage, frames, cache_dir, progress)
        except WriteError as exc:  # name the report's file, not its staged copy
            name = Path(exc.filename)
            name = out / name.relative_to(stage) if name.is_relative_to(stage) else name
            raise WriteError(exc.errno, exc.strerror, str(name)) from exc
        final = []
        for path in sorted(written, key=lambda p: p.name == "README.md"):  # README.md last: complete
            target = out / path.relative_to(stage)
            try:
                target.parent.mkdir(parents=True, exist_ok=True)
                os.replace(path, target)
            except OSError as exc:
                raise write_error(target, exc) from exc
            final.append(target)
        return final
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _alive(pid: str) -> bool:
    """Whether the process of a staging folder's id still runs (then its folder is left alone)."""
    if not pid.isdigit():
        return False
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True  # someone else's process
    return True


def _write_files(repro, out: Path, frames: int, cache_dir, progress: bool) -> list[Path]:
    """Every file of the report, written into ``out`` (the staging folder); returns their paths."""
    files, figures, drawn = [], [], []

    def text(name: str, content: str) -> None:
        with atomic_write(out / name, "w") as f:
            f.write(content)
        files.append(out / name)

    for table in TABLES:
        rows = comparison_rows(repro, table)
        text(f"{table}.csv", rows_to_csv(rows))
        text(f"{table}.md", table_markdown(rows))
    params = parameter_rows(repro)
    text("table1_parameters.csv", rows_to_csv(params))
    text("table1_parameters.md", parameters_markdown(params))
    text("orderings.md", _orderings_markdown(repro))
    for name, result in repro.results.items():  # ipclab evaluate's own CSV and markdown, per variant
        files += list(result.save(out / "evaluations", name))
    if frames > 0:
        from ipclab.reproduce import evaluation_dataset

        dataset = evaluation_dataset(repro.runs[0], repro.data_root, repro.split, cache_dir)
    for cond in tqdm(conditions(repro), desc="figures", disable=not progress, leave=False):
        figures.append(figure_metrics(repro, cond, out / "figures" / f"metrics_{cond}.png"))
        if frames > 0:
            path, listed = figure_waypoints(repro, dataset, cond, out / "figures" / f"waypoints_{cond}.png",
                                            frames)
            figures.append(path)
            drawn += listed
    curves = figure_training(repro, out / "figures" / "training.png")
    figures += [curves] if curves else []
    text("versions.json", json.dumps(versions(repro), indent=2, default=str) + "\n")
    text("README.md", _readme(repro, figures, drawn))
    return files + figures


def _readme(repro, figures: list[Path], drawn: list[dict]) -> str:
    s, data = repro.settings, repro.settings["data"]
    sim = data.get("simulation")
    origin = (f"ipclab's simulated campus (preset `{sim['preset']['name']}`, seed {sim['seed']})" if sim
              else "a data set ipclab did not simulate")
    lines = ["# ipclab reproduce: the paper's offline study (Tables 1, 3, 4)", "",
             f"Data: `{data['root']}`, {origin}; {s['split']}: {data['recordings']} recordings, "
             f"{data['frames']} frames, SHA-256 `{data['sha256'][:16]}`. Scored by "
             f"`ipclab.metrics.evaluate_checkpoint` (as `ipclab evaluate`): record order, PID state kept "
             f"within a recording, network batch {s['batch_size']}, PID gains `{s['gains']}`.", "",
             "| Variant | checkpoint | preset | epoch | seed | SHA-256 |", "|---|---|---|---|---|---|"]
    lines += [f"| {r.name} | `{r.path}` | {r.checkpoint.train_config.preset} | {r.checkpoint.epoch} | "
              f"{r.checkpoint.train_config.seed} | `{r.sha256[:16]}` |" for r in repro.runs]
    lines += ["", f"The ipclab numbers come from {origin} and networks trained by ipclab, not from the "
              "paper's recordings; nothing was tuned to match the published values, printed beside them "
              "only for comparison.", "", summary_text(repro), "## Figures", ""]
    lines += [f"![{p.stem}](figures/{p.name})" for p in figures]
    if drawn:
        lines += ["", "## Frames drawn over the BEV", "", "| condition | recording | frame | command | TM |",
                  "|---|---|---|---|---|"]
        lines += [f"| {d['condition']} | {d['recording']} | {d['frame']} | {d['command']} | "
                  + ", ".join(f"{k} {v:.3f}" for k, v in d["tm"].items()) + " |" for d in drawn]
    env = s["environment"]
    libs = ", ".join(f"{k} {v}" for k, v in env["libraries"].items() if v)
    commit = (env["git"] or {}).get("commit", "n/a")
    lines += ["", "## Versions", "", f"ipclab {env['ipclab']} (git {commit}), Python {env['python']}, "
              f"{libs}; {env['platform']}, {env['torch_threads']} torch threads. Seeds, hashes, data "
              "paths: `versions.json`.", ""]
    return "\n".join(lines)
