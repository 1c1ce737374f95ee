"""The report of ``ipclab reproduce``: what it prints, and the folder it writes (paper Tables 1, 3 and 4).

[summary_text][ipclab.study.report.summary_text] is what the command prints: the Table 3 and Table 4 analogues
beside the paper's numbers ([ipclab.study.tables][]), the orderings of the variants, the Table 1 parameter
counts and, on the bundled split, how its numbers compare with the full simulated test split's
([ipclab.study.agreement][]). Results that differ from the paper's carry a caveat line saying what ipclab's
numbers are (simulated data, lite networks, how many frames). [write_report][ipclab.study.report.write_report]
writes the folder, as one commit: tables as markdown and CSV, the figures of [ipclab.study.figures][],
``versions.json`` (library versions, seeds, checkpoint hashes, data paths:
[versions][ipclab.study.report.versions]) and a ``README.md``, renamed into place last.

Its tables are made by [ipclab.study.tables][], its pictures by [ipclab.study.figures][].
"""

from __future__ import annotations

import importlib.metadata
import json
import os
import platform
import shutil
import subprocess
import sys
from datetime import datetime, timezone
from pathlib import Path

import torch
from tqdm.auto import tqdm

import ipclab
from ipclab._atomic import WriteError, atomic_write, atomic_write_files
from ipclab.study.figures import (
    figure_metrics,
    figure_training,
    figure_waypoints,
)
from ipclab.study.tables import (
    TABLE_TITLES,
    TABLES,
    caveat,
    comparison_rows,
    conditions,
    disagrees,
    orderings,
    orderings_markdown,
    parameter_rows,
    parameters_markdown,
    rows_to_csv,
    table_markdown,
    training_note,
)
from ipclab.study.variants import evaluation_dataset

LIBRARIES = ("numpy", "torch", "matplotlib", "PyYAML", "tqdm", "pypcd4", "control", "filterpy")
STAGING = ".writing-"  # + process id: the hidden folder a report is written into before it is moved in place
README = "README.md"  # the report's front page, which a reader opens first: renamed into place last
AGREEMENT_TITLE = "## The bundled split against the full simulated test split"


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
            "evaluation": {**{k: s[k] for k in ("device", "batch_size", "gains", "split", "cache_dir")},
                           "labels": s.get("labels", {"labels": "oracle"})},
            "data": data, "seeds": {"simulation": sim.get("seed"),
                                    "training": {r.name: r.checkpoint.train_config.seed for r in
                                                 [*repro.runs, *getattr(repro, "baseline_runs", [])]}},
            "checkpoints": {r.name: r.info() for r in repro.runs},
            "baseline_checkpoints": {r.name: r.info() for r in getattr(repro, "baseline_runs", [])}}


# ------------------------------------------------------------------------------------------ whole report
def summary_text(repro) -> str:
    """What ``ipclab reproduce`` prints: per table the analogue, the orderings, the parameter counts.

    A table or ordering that differs from the paper's is followed by [caveat][ipclab.study.tables.caveat]'s
    line; with a full-split reference for the evaluated data
    ([agreement_for][ipclab.study.agreement.agreement_for]) the comparison with it comes last.
    """
    parts = []
    for t in TABLES:
        rows = comparison_rows(repro, t)
        if any(r["source"] == "ipclab" for r in rows):
            note = f"\n{caveat(repro)}\n" if disagrees(rows) else ""
            title = f"## {TABLE_TITLES[t]} analogue: ipclab beside the paper"
            parts.append(f"{title}\n\n{table_markdown(rows)}{note}")
    text = orderings_markdown(repro)
    if not all(o.agree for o in orderings(repro)):
        text += f"\n{caveat(repro, short=bool(parts))}\n"
    if training_note(repro):
        text += f"\n{training_note(repro)}\n"
    parts.append("## Orderings (lowest TM first)\n\n" + text)
    parts.append("## Table 1 analogue: trainable parameters\n\n" + parameters_markdown(parameter_rows(repro)))
    if getattr(repro, "online", None) is not None:
        parts.append(repro.online.markdown().rstrip())
    if getattr(repro, "agreement", None) is not None:
        parts.append(f"{AGREEMENT_TITLE}\n\n{repro.agreement.markdown()}")
    return "\n\n".join(p.rstrip() for p in parts) + "\n"


def write_report(repro, frames: int = 3, cache_dir=None, progress: bool = True) -> list[Path]:
    """Write the report folder, as one commit: tables (markdown, CSV), figures, versions.json, README.md.

    Returns the paths written. Every file is first rendered into a hidden staging folder in the report folder
    (the figures and ``ipclab evaluate``'s files are written by file name); then the whole report goes through
    ``ipclab._atomic.atomic_write_files``, the discipline of ``EvaluationResult.save``: each file is written
    to a temporary beside its destination and flushed to disk, a destination that is a folder is found, and
    only when all are complete are they renamed into place. A full disk, a folder in the way or a kill while
    the figures render or the temporaries are written leaves the earlier report exactly as it was, never
    half old and half new.

    ``README.md`` is renamed last. It is the file a reader opens first, the report's front page: it holds the
    printed summary, names the data, checkpoints and seeds, and links every figure. A ``README.md`` that is
    new therefore means every file it speaks for is new too; only a kill in the microseconds between two
    renames can leave some files new beside the old ``README.md``. A staging folder left by a killed run is
    removed by the next one.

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
        ordered = sorted(written, key=lambda p: p.relative_to(stage) == Path(README))  # README.md last
        files = {out / path.relative_to(stage): path.read_bytes() for path in ordered}
        atomic_write_files(files)
        return list(files)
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
    text("orderings.md", orderings_markdown(repro))
    for name, result in repro.results.items():  # ipclab evaluate's own CSV and markdown, per variant
        files += list(result.save(out / "evaluations", name))
    if frames > 0:
        labels = repro.settings.get("labels") or {}  # the figures draw the views the variants were scored on
        dataset = evaluation_dataset(repro.runs[0], repro.data_root, repro.split, cache_dir,
                                     segmenter=labels.get("checkpoint") or "oracle")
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
    text(README, _readme(repro, figures, drawn))
    return files + figures


def _labels_text(labels: dict) -> str:
    if labels.get("labels", "oracle") == "oracle":
        return "oracle (the recorded lidseg)"
    return f"PolarNet `{labels.get('checkpoint')}` (SHA-256 `{str(labels.get('sha256'))[:16]}`)"


def _readme(repro, figures: list[Path], drawn: list[dict]) -> str:
    s, data = repro.settings, repro.settings["data"]
    sim = data.get("simulation")
    origin = (f"ipclab's simulated campus (preset `{sim['preset']['name']}`, seed {sim['seed']})" if sim
              else "a data set ipclab did not simulate")
    lines = ["# ipclab reproduce: the paper's offline study (Tables 1, 3, 4)", "",
             f"Data: `{data['root']}`, {origin}; {s['split']}: {data['recordings']} recordings, "
             f"{data['frames']} frames, SHA-256 `{data['sha256'][:16]}`. Scored by "
             "`ipclab.deepipcv2.evaluate.evaluate_checkpoint` (as `ipclab evaluate`): record order, PID "
             "state kept "
             f"within a recording, network batch {s['batch_size']}, PID gains `{s['gains']}`; per-point "
             f"classes: {_labels_text(s.get('labels') or {})}.", "",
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
