"""The pictures of ``ipclab reproduce``: metric bars, waypoints over the BEV, training curves; and bad frames.

[figure_metrics][ipclab.study.figures.figure_metrics] puts each variant's TM and MAEs per condition beside
the paper's (Tables 3 and 4); [figure_waypoints][ipclab.study.figures.figure_waypoints] draws a few frames
per condition, zoomed on the vehicle, with the ground truth and every variant's predicted waypoints (paper
Fig. 1's BEV, Eq. 7's waypoints); [figure_training][ipclab.study.figures.figure_training] the training
curves. [select_frames][ipclab.study.figures.select_frames],
[worst_frames][ipclab.study.figures.worst_frames] and [explain_frame][ipclab.study.figures.explain_frame]
find the frames worth looking at and say in plain words what went wrong there.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib import patheffects
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ipclab._atomic import atomic_path
from ipclab.dataset.layout import condition_group
from ipclab.deepipcv2.metrics import METRICS, EvaluationResult
from ipclab.perception.projection import class_image, project_bev
from ipclab.perception.scans import load_scan
from ipclab.route.route_points import COMMAND_NAMES
from ipclab.runs import read_log
from ipclab.study.tables import METRIC_LABELS, TABLES, condition_score, in_table, paper_score

REPORT_DPI = 110  # [dots per inch] of the written figures
# One colour per variant (Okabe and Ito's colour-blind-safe set, brightened to stand out on the dark BEV).
PALETTE = ("#ffb000", "#56b4e9", "#ff6ec7", "#2ee6a6", "#f0e442", "#ff5a36", "#b9a0ff")
TRUTH_COLOR = "white"  # ground truth: a broad pale band under the predictions, rings over them
BACKGROUND = (24, 24, 24)  # [0-255 RGB] empty BEV cells
BEV_DIM = 0.45  # [-] class colours are blended this far towards the background, so the waypoints stand out
STEERING_MISS = 0.3  # |predicted - expert| steering above which explain_frame calls the steering wrong
ZOOM_HALF_WIDTH = 3.0  # [m] draw_frame shows at least x in +-3 m around the vehicle ...
ZOOM_AHEAD = 5.0  # [m] ... and y up to 5 m ahead: the 3-s waypoint lies about 3.75 m ahead at cruise
ZOOM_MARGIN = 1.0  # [m] kept around the farthest waypoint when the crop grows to hold it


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
    ``STEERING_MISS``, with the command; the first ``ipclab.control.pid.WINDOW`` frames of a recording
    (the PID window still filling); the obstacle the simulated expert was slowing for (meta key
    ``sim_obstacle``, present in simulated data only); and how far the predicted 3-s waypoint lies from
    the true one.
    """
    from ipclab.control.pid import WINDOW
    from ipclab.dataset.layout import read_meta
    from ipclab.deepipcv2.blend import THRESHOLD

    sample = dataset.samples[index]
    tm, wp, st, th = (float(v) for v in result.errors[index])
    s_true, t_true = float(dataset.steering[index]), float(dataset.throttle[index])
    s_pred, t_pred = float(result.steering[index]), float(result.throttle[index])
    command = COMMAND_NAMES[int(dataset.command[index])]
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


def zoom_box(points: np.ndarray) -> tuple[tuple[float, float], tuple[float, float]]:
    """The crop [m] of the BEV that [draw_frame][ipclab.study.figures.draw_frame] shows around the vehicle.

    Parameters
    ----------
    points : ndarray, shape (K, 2)
        Waypoints to keep in view (ground truth and predictions), ego frame (x right, y forward) [m].

    Returns
    -------
    (x0, x1), (y0, y1) : tuple of float
        At least x in +-``ZOOM_HALF_WIDTH`` and y from 1 m behind the LiDAR to ``ZOOM_AHEAD``, grown to keep
        every point ``ZOOM_MARGIN`` inside; the crop is symmetric in x so the vehicle stays centred.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    half = max(ZOOM_HALF_WIDTH, float(np.abs(pts[:, 0]).max(initial=0.0)) + ZOOM_MARGIN)
    ahead = max(ZOOM_AHEAD, float(pts[:, 1].max(initial=0.0)) + ZOOM_MARGIN)
    behind = min(-1.0, float(pts[:, 1].min(initial=0.0)) - ZOOM_MARGIN)
    return (-half, half), (behind, ahead)


def edge_point(target: np.ndarray, xlim: tuple[float, float], ylim: tuple[float, float],
               inset: float = 0.4) -> tuple[np.ndarray, bool]:
    """Where the ray from the vehicle to ``target`` leaves a crop (or ``target`` itself if it lies inside).

    Parameters
    ----------
    target : ndarray, shape (2,)
        A point in the ego frame [m] (a route point, rp1 or rp2).
    xlim, ylim : (float, float)
        The crop [m]; it must hold the origin.
    inset : float
        [m] kept between the returned point and the crop's edge.

    Returns
    -------
    point : ndarray, shape (2,)
    inside : bool
        Whether ``target`` lies inside the crop.
    """
    t = np.asarray(target, dtype=np.float64)
    lo = np.array([xlim[0], ylim[0]]) + inset
    hi = np.array([xlim[1], ylim[1]]) - inset
    if np.all(t >= lo) and np.all(t <= hi):
        return t, True
    with np.errstate(divide="ignore"):
        scale = np.min(np.where(t > 0, hi / t, np.where(t < 0, lo / t, np.inf)))
    return t * scale, False


def draw_frame(ax, dataset, index: int, predictions: dict[str, np.ndarray], title: str = "") -> None:
    """Draw a frame zoomed on the vehicle: dimmed BEV classes, ground truth and predicted waypoints, rp1/rp2.

    The crop ([zoom_box][ipclab.study.figures.zoom_box]) holds every waypoint with a metre to spare (the
    3-s waypoint lies about 3.75 m ahead at cruise speed); the class colours
    (``ipclab.perception.classes.CLASS_COLORS``) are blended towards the dark background so that the lines
    stand out; the ground truth is a broad pale band under the predictions with white rings over them at its
    waypoints, the predictions one colour per variant (``PALETTE``). Route points outside the crop are marked
    where the ray towards them leaves it ([edge_point][ipclab.study.figures.edge_point]), labelled with their
    distance.

    Parameters
    ----------
    ax : matplotlib Axes
    dataset : ipclab.dataset.driving.DrivingDataset
        Its projection config sets the BEV's geometry (paper Eq. 1-3).
    index : int
        Sample index.
    predictions : dict
        Label -> predicted waypoints, shape (3, 2) [m], ego frame (x right, y forward).
    title : str
        Panel title (default: recording and frame).
    """
    sample, p = dataset.samples[index], dataset.projection
    scan = load_scan(sample.recording.pcd_path(sample.frame), sample.recording.lidseg_path(sample.frame))
    image = class_image(project_bev(scan.points, scan.classes, "seg", p), background=BACKGROUND)
    image = (BEV_DIM * np.asarray(BACKGROUND) + (1.0 - BEV_DIM) * image).astype(np.uint8)
    ax.set_facecolor(np.asarray(BACKGROUND) / 255)
    ax.imshow(image, extent=(-p.bev_x_max, p.bev_x_max, p.bev_y0, p.bev_y_max), interpolation="nearest")
    truth = np.vstack([[0.0, 0.0], dataset.waypoints[index]])
    (x0, x1), (y0, y1) = zoom_box(np.concatenate([truth, *predictions.values()]))
    ax.plot(truth[:, 0], truth[:, 1], "-", color=TRUTH_COLOR, lw=9, alpha=0.3, solid_capstyle="round",
            zorder=3)
    for (label, wp), color in zip(predictions.items(), PALETTE):
        pts = np.vstack([[0.0, 0.0], wp])
        ax.plot(pts[:, 0], pts[:, 1], "s-", color=color, ms=4.5, lw=1.6, label=label, zorder=4,
                markevery=[1, 2, 3], path_effects=[patheffects.withStroke(linewidth=3.0, foreground="black")])
    ax.plot(truth[1:, 0], truth[1:, 1], "o", color=TRUTH_COLOR, mfc="none", mew=1.8, ms=10, zorder=5,
            label="ground truth", path_effects=[patheffects.withStroke(linewidth=3.0, foreground="black")])
    ax.add_patch(_vehicle())
    for name, rp, dy in (("rp1", dataset.rp1[index], -11), ("rp2", dataset.rp2[index], 3)):
        at, inside = edge_point(rp, (x0, x1), (y0, y1))
        ax.plot(*at, "*" if inside else "^", color="#ff3030", mec="white", ms=12 if inside else 9,
                zorder=6, label="rp1, rp2" if name == "rp1" else None)
        ax.annotate(name if inside else f"{name} {np.hypot(*rp):.0f} m", at, xytext=(6, dy),
                    textcoords="offset points", color="white", fontsize=7, zorder=6)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x right [m]")
    ax.set_ylabel("y forward [m]")
    ax.set_title(title or f"{sample.recording.condition}/{sample.recording.route} frame {sample.frame}",
                 fontsize=9)


def _vehicle():
    """The simulated WHILL Model C2's footprint around its LiDAR (the ego origin), as a light outline."""
    from matplotlib.patches import Rectangle

    from ipclab.sim.env import EGO_LENGTH, EGO_WIDTH
    from ipclab.sim.expert import EGO_FRONT  # the LiDAR sits at the pose point, between the rear wheels

    return Rectangle((-EGO_WIDTH / 2, EGO_FRONT - EGO_LENGTH), EGO_WIDTH, EGO_LENGTH, fill=False,
                     edgecolor="#d0d0d0", lw=1.0, zorder=3, label="vehicle")


# ---------------------------------------------------------------------------------------------- figures
def _save(fig: Figure, path: Path) -> Path:
    FigureCanvasAgg(fig)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=REPORT_DPI, bbox_inches="tight", format="png")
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
            s = condition_score(repro.results[r.name], condition)
            ours.append(np.nan if s is None else s.mean[m])
            err.append(0.0 if s is None else s.std[m])
            ps = [paper_score(t, k, condition) for t in TABLES if (k := in_table(t, r.inputs, r.views))]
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
    """A few frames of one condition, zoomed on the vehicle: ground truth and every variant's waypoints.

    Frames are picked by [select_frames][ipclab.study.figures.select_frames] on the TM of ``seg_both`` (or
    the first variant) and drawn by [draw_frame][ipclab.study.figures.draw_frame]; ``dataset`` is the
    evaluation dataset ([evaluation_dataset][ipclab.study.variants.evaluation_dataset]).

    Returns
    -------
    path : Path
        The figure written.
    listed : list of dict
        What was drawn: recording, frame, command and TM per variant.
    """
    ref = next((r for r in repro.runs if r.name == "seg_both"), repro.runs[0])
    picks = select_frames(repro.results[ref.name], condition, frames)
    fig = Figure(figsize=(3.9 * max(len(picks), 1), 5.0), layout="constrained")
    listed = []
    for j, i in enumerate(picks):
        s = dataset.samples[i]
        tms = {r.name: float(repro.results[r.name].errors[i, 0]) for r in repro.runs}
        title = (f"{s.recording.condition}/{s.recording.route}, frame {s.frame}\n"
                 f"{COMMAND_NAMES[int(dataset.command[i])]} command; TM {ref.name} {tms[ref.name]:.3f}")
        draw_frame(fig.add_subplot(1, len(picks), j + 1), dataset, i,
                   {r.name: repro.results[r.name].waypoints[i] for r in repro.runs}, title)
        listed.append({"condition": condition, "recording": f"{s.recording.condition}/{s.recording.route}",
                       "frame": s.frame, "command": COMMAND_NAMES[int(dataset.command[i])], "tm": tms})
    if picks:
        handles, labels = fig.axes[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside lower center", ncol=min(len(labels), 5), fontsize=8,
                   facecolor=tuple(np.asarray(BACKGROUND) / 255), labelcolor="white", edgecolor="none")
        ratio = max(np.ptp(ax.get_ylim()) / np.ptp(ax.get_xlim()) for ax in fig.axes)  # equal-aspect panels
        fig.set_size_inches(fig.get_figwidth(), 3.3 * ratio + 1.4)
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


