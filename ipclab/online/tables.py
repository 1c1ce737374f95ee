"""The Table 5 analogue as markdown and CSV, ipclab's drivers beside the paper's two models.

The paper reports interventions per route and intervention time per route (Table 5). ipclab's routes are
about as long as the paper's, but not exactly, so the table also gives interventions per kilometre; for the
paper that figure is estimated from its routes' length,
``PAPER_ROUTE_KM``, which follows from its test split (29,123 frames over
54 recordings at 4 Hz and 1.25 m/s).
"""

from __future__ import annotations

import csv
import io
from typing import TYPE_CHECKING

import numpy as np

from ipclab.dataset.layout import TRAIN_CONDITIONS

if TYPE_CHECKING:
    from ipclab.online.drive import DriveResult

PAPER_ROUTE_KM = 29_123 / 54 * 0.25 * 1.25 / 1000.0  # [km] ~0.169: the paper's mean test-route length
# The paper's Table 5: interventions per route and their time per route [s], mean and std over 3 runs.
PAPER_TABLE5 = {
    "DeepIPCv2": {"noon": (1.000, 0.236, 2.389, 0.831), "evening": (0.944, 0.157, 2.407, 0.466),
                  "night": (0.667, 0.136, 1.870, 0.340)},
    "TransFuser": {"noon": (1.389, 0.208, 3.537, 0.648), "evening": (1.222, 0.079, 3.093, 0.457),
                   "night": (1.889, 0.283, 4.556, 0.181)},
}
COLUMNS = ("condition", "driver", "source", "interventions_mean", "interventions_std", "time_mean",
           "time_std", "per_km", "completed", "gave_up", "drives", "collisions", "mean_speed", "route_time")


def condition_table(results: list[DriveResult]) -> list[dict]:
    """One row per condition: the Table 5 numbers and the totals behind them.

    The paper's arithmetic (Section IV): per run, the mean over the routes of the interventions (and of their
    time) per route; then mean and standard deviation over the runs. The standard deviation is the
    population one (ddof = 0): it is what the paper's figures are (noon, DeepIPCv2: runs of 5, 5 and 8
    interventions over six routes give 1.000 +- 0.236).

    Parameters
    ----------
    results : list of ipclab.online.drive.DriveResult
        Drives of one driver (conditions ``noon0`` .. ``night2``).
    """
    rows = []
    for condition in TRAIN_CONDITIONS:
        mine = [r for r in results if r.condition.rstrip("0123456789") == condition]
        if not mine:
            continue
        runs = sorted({r.condition for r in mine})
        count = [np.mean([r.interventions for r in mine if r.condition == k]) for k in runs]
        seconds = [np.mean([r.intervention_time for r in mine if r.condition == k]) for k in runs]
        km = sum(r.distance + r.credited_distance for r in mine) / 1000.0
        total = sum(r.interventions for r in mine)
        rows.append({
            "condition": condition, "drives": len(mine), "runs": len(runs),
            "interventions_mean": float(np.mean(count)), "interventions_std": float(np.std(count)),
            "time_mean": float(np.mean(seconds)), "time_std": float(np.std(seconds)),
            "per_km": total / km if km > 0 else 0.0, "interventions": total, "km": km,
            "completed": sum(r.completed for r in mine), "gave_up": sum(r.gave_up for r in mine),
            "collisions": sum(r.collisions for r in mine),
            "mean_speed": float(np.mean([r.mean_speed for r in mine])),
            # the time a route took, the safety driver's finish of an unfinished one included
            "route_time": float(np.mean([r.total_time for r in mine])),
            "reasons": {k: sum(r.reasons.get(k, 0) for r in mine) for k in mine[0].reasons},
        })
    return rows


def table5_rows(tables: dict[str, list[dict]]) -> list[dict]:
    """Flat rows, per condition: every ipclab driver's (``tables``: name -> condition rows of
    [`condition_table`][ipclab.online.tables.condition_table]), then the paper's two models."""
    rows = []
    for condition in TRAIN_CONDITIONS:
        for name, table in tables.items():
            for row in table:
                if row["condition"] == condition:
                    rows.append({"condition": condition, "driver": name, "source": "ipclab",
                                 **{k: row.get(k, 0) for k in COLUMNS[3:]}})
        if not any(r["condition"] == condition for r in rows):
            continue
        for model, scores in PAPER_TABLE5.items():
            m, s, t, ts = scores[condition]
            rows.append({"condition": condition, "driver": model, "source": "paper", "interventions_mean": m,
                         "interventions_std": s, "time_mean": t, "time_std": ts, "per_km": m / PAPER_ROUTE_KM,
                         "completed": None, "gave_up": None, "drives": 18, "collisions": None,
                         "mean_speed": None, "route_time": None})
    return rows


def table5_markdown(tables: dict[str, list[dict]]) -> str:
    """The Table 5 analogue as a markdown table with a short legend."""
    lines = ["## Table 5 analogue (online test): interventions and their time per route, mean ± std over "
             "runs", "",
             "| Condition | Driver | Interventions / route | Time / route [s] | Interventions / km "
             "| Completed | Route time [s] | Collisions | Mean speed [m/s] |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in table5_rows(tables):
        paper = r["source"] == "paper"
        name = f"paper: {r['driver']}" if paper else r["driver"]
        per_km = f"≈ {r['per_km']:.2f}" if paper else f"{r['per_km']:.2f}"
        done = "—" if paper else f"{r['completed']}/{r['drives']}" + (
            f" ({r['gave_up']} given up)" if r.get("gave_up") else "")
        coll = "—" if paper else str(r["collisions"])
        speed = "—" if paper else f"{r['mean_speed']:.2f}"
        route_time = "—" if paper or r.get("route_time") is None else f"{r['route_time']:.1f}"
        lines.append(f"| {r['condition']} | {name} | {r['interventions_mean']:.3f} ± "
                     f"{r['interventions_std']:.3f} | {r['time_mean']:.3f} ± {r['time_std']:.3f} | {per_km} "
                     f"| {done} | {route_time} | {coll} | {speed} |")
    lines += ["", f"Paper per km estimated with its mean test-route length of {PAPER_ROUTE_KM * 1000:.0f} m. "
              "Standard deviations are over the runs (population, as the paper's). Route time: the mean time "
              "a route took, the safety driver's finish of an unfinished one included.", ""]
    return "\n".join(lines)


def table5_csv(tables: dict[str, list[dict]]) -> str:
    """The rows of [`table5_rows`][ipclab.online.tables.table5_rows] as CSV (empty cells where the paper
    gives nothing)."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for r in table5_rows(tables):
        writer.writerow({k: ("" if r[k] is None else f"{r[k]:.6g}" if isinstance(r[k], float) else r[k])
                         for k in COLUMNS})
    return buf.getvalue()
