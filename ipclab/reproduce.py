"""Re-run the paper's offline study (Sec. V-A, Tables 1, 3 and 4) from checkpoints, or from nothing.

Five DeepIPCv2 variants: three input sets with both views (Table 3: depth, segmentation, both) and
segmentation with one view (Table 4: front, BEV). Each is scored offline (Eq. 13-15) by
:func:`ipclab.metrics.evaluate_checkpoint`, the function behind ``ipclab evaluate``, so every number of the
report equals what ``ipclab evaluate`` prints for the same checkpoint.

:func:`reproduce` evaluates a folder of checkpoints (one subfolder per variant holding ``best.pt``, the
training ``log.csv`` and a ``command.txt`` saying how it was made) and writes the report of
:mod:`ipclab.report`. :func:`from_scratch` first makes what is missing, one resumable stage at a time:
the data (:func:`ipclab.sim.record.simulate`, which skips recordings marked done; a data set ipclab did not
simulate, such as the paper's, is used as it is), then each variant (:func:`ipclab.train.train`, resumed
from ``last.pt``; runs that reached the epoch cap or stopped early are left alone), then the evaluation,
cached per variant under the report folder and keyed by the checkpoint, the data and the evaluation code.
"""

from __future__ import annotations

import hashlib
import importlib
import json
import os
import shutil
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import yaml
from tqdm.auto import tqdm

import ipclab
from ipclab._atomic import atomic_write
from ipclab._hash import sha256_file
from ipclab.dataset import DrivingDataset, resolve_split
from ipclab.layout import SPLITS, list_recordings
from ipclab.metrics import EvaluationResult, Score, evaluate_checkpoint
from ipclab.model import count_parameters
from ipclab.train import (
    BEST,
    LAST,
    LOG,
    SEED_LIMIT,
    Checkpoint,
    TrainConfig,
    load_checkpoint,
    sync_run,
    train,
)

# Variant folder name -> (inputs, views): the five models of the paper's Tables 3 and 4.
VARIANTS = {"seg_both": ("seg", "both"), "segdep_both": ("segdep", "both"), "dep_both": ("dep", "both"),
            "seg_front": ("seg", "front"), "seg_bev": ("seg", "bev")}
DEFAULT_CHECKPOINTS = Path("checkpoints")  # bundled checkpoints, relative to the working directory
DEFAULT_DATA = Path("data_samples") / "campus_test"  # bundled test split
DEFAULT_OUT = Path("reports") / "reproduce"
SCRATCH_DATA = Path("data") / "campus"  # --from-scratch defaults, in folders git ignores
SCRATCH_CHECKPOINTS = Path("runs") / "reproduce"
SCRATCH_OUT = Path("reports") / "reproduce_from_scratch"
SCRATCH_PRESET = "campus"  # simulator preset
SCRATCH_EPOCHS = 10  # [epochs] cap per variant (the paper trains until 30 epochs bring no improvement)
SCRATCH_NETWORK = "lite"  # network preset; the paper preset wants a GPU
COMMAND_FILE = "command.txt"  # provenance of a checkpoint folder, "key: value" lines (YAML)
EVAL_CACHE = ".cache"  # cached evaluations, inside the report folder
EVAL_CODE = ("metrics", "policy", "pid", "model", "dataset", "projection", "geo", "io", "layout")  # modules
# whose source keys the evaluation cache: any change to them means evaluating again


@dataclass
class VariantRun:
    """One variant's checkpoint and how it was made."""

    name: str
    inputs: str
    views: str
    path: Path  # best.pt
    sha256: str
    checkpoint: Checkpoint = field(repr=False)
    provenance: dict | None  # parsed command.txt; None for a folder without one (a user's own run)
    log: Path | None  # the training log.csv beside the checkpoint

    @property
    def parameters(self) -> int:
        """Trainable parameters of the checkpoint's network."""
        return count_parameters(self.checkpoint.model)

    def info(self) -> dict:
        """Plain mapping for ``versions.json``."""
        ck = self.checkpoint
        return {"path": str(self.path), "sha256": self.sha256, "inputs": self.inputs, "views": self.views,
                "preset": ck.train_config.preset, "seed": ck.train_config.seed, "epoch": ck.epoch,
                "best_val": ck.best_val, "loss_weights": [float(a) for a in ck.loss_weights],
                "parameters": self.parameters, "projection": asdict(ck.projection),
                "log": self.log and str(self.log), "provenance": self.provenance}


@dataclass
class Reproduction:
    """What :func:`reproduce` evaluated and wrote."""

    runs: list[VariantRun]
    results: dict[str, EvaluationResult]  # variant name -> offline-test scores
    data_root: Path
    split: str  # split folder name, e.g. "test_routes"
    out_dir: Path
    settings: dict  # evaluation settings, data fingerprint and environment (versions.json)
    files: list[Path] = field(default_factory=list)
    online: object = None  # ipclab.online.study.OnlineStudy with --online, the Table 5 analogue


# ------------------------------------------------------------------------------------------- checkpoints
def variant_spec(name: str) -> tuple[str, str]:
    """(inputs, views) of a variant folder: a :data:`VARIANTS` name, optionally with a suffix.

    ``"seg_bev"`` -> ``("seg", "bev")``; ``"seg_both_paper"`` (another seg_both run) -> ``("seg", "both")``.
    """
    for known, spec in VARIANTS.items():
        if name == known or name.startswith(known + "_"):
            return spec
    raise ValueError(f"unknown variant {name!r}; expected one of {', '.join(VARIANTS)}, optionally with a "
                     "suffix such as seg_both_paper")


def read_provenance(folder: str | Path) -> dict | None:
    """A checkpoint folder's ``command.txt`` as a mapping (None if absent; ``{"text": ...}`` if not YAML)."""
    path = Path(folder) / COMMAND_FILE
    if not path.is_file():
        return None
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError:
        data = None
    return data if isinstance(data, dict) else {"text": path.read_text().strip()}


def load_variant(checkpoints: str | Path, name: str, device: str = "cpu") -> VariantRun:
    """Load ``<checkpoints>/<name>/best.pt`` and check that it holds the variant its folder names.

    A run folder that also holds ``last.pt`` is first brought in line with it
    ([`sync_run`][ipclab.train.sync_run]), so a run killed between its two checkpoint writes is scored with
    its best epoch's weights.

    Raises
    ------
    FileNotFoundError
        If the checkpoint is missing.
    ValueError
        If it is corrupt, or its network's inputs or views differ from the folder's variant.
    """
    inputs, views = variant_spec(name)
    path = Path(checkpoints) / name / BEST
    if not path.is_file():
        raise FileNotFoundError(f"checkpoint not found: {path} (variant {name}); make it with `ipclab "
                                "reproduce --from-scratch`, or pass --checkpoints or --variants")
    for note in sync_run(path.parent):
        tqdm.write(f"ipclab reproduce: note: {note}")
    ck = load_checkpoint(path, device)
    if (ck.config.inputs, ck.config.views) != (inputs, views):
        raise ValueError(f"{path} holds a {ck.config.inputs}/{ck.config.views} network, but its folder names "
                         f"the {inputs}/{views} variant {name}")
    log = path.parent / LOG
    return VariantRun(name, inputs, views, path, sha256_file(path), ck, read_provenance(path.parent),
                      log if log.is_file() else None)


# ------------------------------------------------------------------------------------------------- data
def check_split(data_root: str | Path, split: str = "test") -> str:
    """Check that ``data_root`` holds recordings of ``split``; returns the split's folder name."""
    root, name = Path(data_root), resolve_split(split)
    where = f"expected <DATA>/{name}/<condition>/<route>/meta/*.yml"
    if not root.is_dir():
        raise FileNotFoundError(f"data folder not found: {root} ({where})")
    if not list_recordings(root, [name]):
        raise FileNotFoundError(f"no recordings in {root / name} ({where})")
    return name


def recording_files(data_root: str | Path, split: str = "test") -> list[Path]:
    """The visible files of every recording of a split: recordings in layout order, files sorted by path.

    Symlinked folders inside a recording are followed once (a link back to a folder already walked, a
    cycle, is not); hidden names (caches, leftover ``.tmp`` files) are left out.
    """
    files = []
    for rec in list_recordings(Path(data_root), [resolve_split(split)]):
        walked = set()
        for folder, subfolders, names in os.walk(rec.path, followlinks=True):
            real = os.path.realpath(folder)
            if real in walked:
                subfolders[:] = []
                continue
            walked.add(real)
            subfolders[:] = sorted(d for d in subfolders if not d.startswith("."))
            files += [Path(folder, n) for n in sorted(names)
                      if not n.startswith(".") and os.path.isfile(os.path.join(folder, n))]
    return files


def data_fingerprint(data_root: str | Path, split: str = "test") -> dict:
    """What identifies a split's data: its path, recordings, frames and a SHA-256 over its files' bytes.

    The hash covers each file of [`recording_files`][ipclab.reproduce.recording_files]: its path relative to
    the root, its size and its whole content, so relabelled scans of the same size give another hash. It
    reads every byte once: 0.05 to 0.1 s for the bundled ``data_samples/campus_test`` (216 frames, 657
    files, 34 MB, from the page cache; SHA-256 at 0.3 to 0.7 GB/s on one busy core), against 0.013 s for
    sizes alone. ``simulation`` is the simulator's manifest (preset, seed) when ipclab recorded the data,
    else None.
    """
    root, name, h = Path(data_root), resolve_split(split), hashlib.sha256()
    files = recording_files(root, name)
    for p in files:
        content = p.read_bytes()
        h.update(f"{p.relative_to(root).as_posix()}:{len(content)};".encode())
        h.update(content)
    recordings = list_recordings(root, [name])
    manifest = root / ".ipclab" / "simulation.yml"  # written by ipclab.sim.record
    return {"root": str(root.resolve()), "split": name, "recordings": len(recordings),
            "frames": sum(len(r.frames()) for r in recordings), "files": len(files), "sha256": h.hexdigest(),
            "simulation": yaml.safe_load(manifest.read_text()) if manifest.is_file() else None}


# ------------------------------------------------------------------------------------------- evaluation
def _eval_key(run: VariantRun, data: dict, settings: dict) -> str:
    code = [Path(importlib.import_module(f"ipclab.{m}").__file__).read_text() for m in EVAL_CODE]
    payload = {"checkpoint": run.sha256, "data": data["sha256"], "split": data["split"], **settings,
               "code": code, "ipclab": ipclab.__version__}
    return f"{run.name}-{hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()[:20]}"


def _save_result(path: Path, result: EvaluationResult) -> None:
    doc = {"model_name": result.model_name, "inputs": result.inputs, "views": result.views,
           **{k: [asdict(s) for s in getattr(result, k)] for k in ("conditions", "runs", "recordings")}}
    with atomic_write(path.with_suffix(".npz")) as f:
        np.savez(f, errors=result.errors, steering=result.steering, throttle=result.throttle,
                 waypoints=result.waypoints)
    with atomic_write(path.with_suffix(".json"), "w") as f:  # last: marks the entry complete
        json.dump(doc, f)


def _load_result(path: Path) -> EvaluationResult | None:
    try:
        doc = json.loads(path.with_suffix(".json").read_text())
        with np.load(path.with_suffix(".npz")) as z:
            arrays = {k: z[k] for k in ("errors", "steering", "throttle", "waypoints")}
        scores = {k: [Score(**s) for s in doc[k]] for k in ("conditions", "runs", "recordings")}
        return EvaluationResult(doc["model_name"], doc["inputs"], doc["views"], **scores, **arrays)
    except (OSError, ValueError, KeyError, TypeError):
        return None  # absent or unreadable: evaluate again


def evaluate_runs(runs: list[VariantRun], data_root: str | Path, split: str = "test", device: str = "cpu",
                  batch_size: int = 1, gains: str = "paper", cache_dir: str | Path | None = None,
                  eval_cache: str | Path | None = None, progress: bool = True,
                  fingerprint: dict | None = None) -> dict[str, EvaluationResult]:
    """Offline test (Eq. 13-15) of each variant with :func:`ipclab.metrics.evaluate_checkpoint`.

    Parameters
    ----------
    runs : list of VariantRun
    data_root : str or Path
        Data set root in the published layout.
    split, device, batch_size, gains, cache_dir
        As for :func:`~ipclab.metrics.evaluate_checkpoint` (batch 1 in record order: the paper's protocol).
    eval_cache : str or Path, optional
        Folder of cached evaluations (read and written); None evaluates everything and caches nothing.
    progress : bool
        tqdm bars (over the variants, and evaluate_checkpoint's own).
    fingerprint : dict, optional
        [`data_fingerprint`][ipclab.reproduce.data_fingerprint] of the split when already taken; it keys
        the cache, so data changed in any byte is scored again.

    Returns
    -------
    dict
        Variant name -> EvaluationResult, in the order of ``runs``.
    """
    data = None
    if eval_cache is not None:
        data = fingerprint if fingerprint is not None else data_fingerprint(data_root, split)
    settings = {"batch_size": batch_size, "gains": gains, "device": device}
    results = {}
    for run in tqdm(runs, desc="variants", unit="model", disable=not progress):
        cached = None if data is None else Path(eval_cache) / _eval_key(run, data, settings)
        result = _load_result(cached) if cached else None
        if result is None:
            result = evaluate_checkpoint(run.checkpoint, data_root, split=split, device=device,
                                         batch_size=batch_size, gains=gains, cache_dir=cache_dir,
                                         progress=progress)
            if cached:
                _save_result(cached, result)
        results[run.name] = result
    sizes = {name: len(r.errors) for name, r in results.items()}
    if len(set(sizes.values())) > 1:
        raise ValueError(f"variants were scored on different numbers of frames {sizes}")
    return results


def evaluation_dataset(run: VariantRun, data_root: str | Path, split: str = "test",
                       cache_dir: str | Path | None = None) -> DrivingDataset:
    """The dataset a variant is evaluated on (ground truth, route points, frames; projections cached)."""
    ck = run.checkpoint
    return DrivingDataset(data_root, split, inputs=ck.config.inputs, views=ck.config.views,
                          projection=ck.projection, cache_dir=cache_dir, progress=False)


def reproduce(checkpoints: str | Path = DEFAULT_CHECKPOINTS, data: str | Path = DEFAULT_DATA,
              out: str | Path = DEFAULT_OUT, variants: list[str] | None = None, split: str = "test",
              device: str = "cpu", batch_size: int = 1, gains: str = "paper",
              cache_dir: str | Path | None = None, recompute: bool = False, frames: int = 3,
              command: str | None = None, online: str | None = None, online_seed: int = 0,
              progress: bool = True) -> Reproduction:
    """Evaluate the variants' checkpoints and write the report (paper Tables 1, 3 and 4).

    Parameters
    ----------
    checkpoints : str or Path
        One subfolder per variant, each holding ``best.pt`` (default ``checkpoints/``).
    data : str or Path
        Data set root with ``<split>_routes/`` (default ``data_samples/campus_test``).
    out : str or Path
        Report folder (default ``reports/reproduce``).
    variants : list of str, optional
        Subfolders to evaluate (default the five of :data:`VARIANTS`).
    split, device, batch_size, gains, cache_dir
        See :func:`evaluate_runs`.
    recompute : bool
        Drop the cached evaluations in ``<out>/.cache`` first.
    frames : int
        Frames per condition drawn with their waypoints over the BEV.
    command : str, optional
        The command line that asked for this, for ``versions.json``.
    online : {None, "full", "quick"}
        Also run the online test (paper Table 5) of ``seg_both`` (or the first variant) beside the GNSS
        route follower and the expert ([`online_study`][ipclab.online.study.online_study]), into
        ``<out>/online``.
    online_seed : int
        Seed of the online test's routes and traffic.
    progress : bool
        tqdm bars.

    Raises
    ------
    FileNotFoundError
        A missing data folder, split or checkpoint.
    ValueError
        A corrupt checkpoint, or one whose network is not the variant its folder names.
    """
    from ipclab import report  # deferred: matplotlib loads only when a report is written

    names = list(variants) if variants else list(VARIANTS)
    if len(set(names)) != len(names):
        raise ValueError(f"variants must be distinct names, got {names}")
    split_name = check_split(data, split)
    if not Path(checkpoints).is_dir():
        raise FileNotFoundError(f"checkpoint folder not found: {checkpoints} (expected <folder>/<variant>/"
                                f"{BEST}; run from the repository root or pass --checkpoints)")
    runs = [load_variant(checkpoints, n, device) for n in names]
    out_dir = Path(out)
    if recompute and (out_dir / EVAL_CACHE).is_dir():
        shutil.rmtree(out_dir / EVAL_CACHE)
    fingerprint = data_fingerprint(data, split)
    results = evaluate_runs(runs, data, split, device, batch_size, gains, cache_dir, out_dir / EVAL_CACHE,
                            progress, fingerprint)
    settings = {"command": command, "device": device, "batch_size": batch_size, "gains": gains,
                "split": split_name, "frames_drawn": frames, "data": fingerprint,
                "cache_dir": cache_dir and str(cache_dir), "environment": report.environment()}
    repro = Reproduction(runs, results, Path(data), split_name, out_dir, settings)
    if online is not None:
        if online not in ("full", "quick"):
            raise ValueError(f"online must be None, 'full' or 'quick', got {online!r}")
        from ipclab.online.study import online_study

        best = next((r for r in runs if r.name == "seg_both"), runs[0])
        repro.online = online_study(best.path, best.name, out_dir / "online", quick=online == "quick",
                                    seed=online_seed, device=device, progress=progress)
    repro.files = report.write_report(repro, frames=frames, cache_dir=cache_dir, progress=progress)
    return repro


# ------------------------------------------------------------------------------------------ from scratch
def prepare_data(data: str | Path, preset: str = SCRATCH_PRESET, seed: int = 0,
                 progress: bool = True) -> tuple[str, bool]:
    """Stage 1 of :func:`from_scratch`: make sure ``data`` holds train, val and test recordings.

    A missing or empty folder, or an earlier (perhaps interrupted) ipclab simulation, is recorded or
    completed by :func:`ipclab.sim.record.simulate` (recordings marked done are skipped). A folder holding
    a data set ipclab did not simulate (the paper's own, say) is used as it is.

    Returns
    -------
    source : str
        How the data was made, for ``command.txt`` (the equivalent ``ipclab simulate`` command).
    simulated : bool
        Whether the data is an ipclab simulation of ``preset``.
    """
    root = Path(data)
    simulated = (root / ".ipclab" / "simulation.yml").is_file()
    if root.is_dir() and not simulated and any(not p.name.startswith(".") for p in root.iterdir()):
        missing = [s for s in SPLITS if not list_recordings(root, [s])]
        if missing:
            raise FileNotFoundError(f"{root} holds no recordings in {missing}; --from-scratch trains on "
                                    "train_routes, validates on val_routes and tests on test_routes")
        return f"existing data set {root} (not simulated by ipclab; used as it is)", False
    from ipclab.sim.record import simulate  # deferred: only this stage needs the simulator

    try:
        result = simulate(preset, root, seed=seed, progress=progress)
    except FileExistsError as exc:  # its hint names ipclab simulate's options; give reproduce's
        raise FileExistsError(f"{str(exc).split('; pass --overwrite')[0]}; choose another --data, or replace "
                              f"it with `ipclab simulate --preset {preset} --seed {seed} --out {root} "
                              "--overwrite`") from exc
    for line in result.problems:
        tqdm.write(f"ipclab reproduce: warning: {line}")
    return f"ipclab simulate --preset {preset} --seed {seed} --out {root}", True


def run_status(run_dir: str | Path, epochs: int) -> str:
    """``"new"``, ``"resume"`` (``last.pt`` short of ``epochs``, not stopped early) or ``"done"``.

    A folder with ``best.pt`` and no ``last.pt`` (bundled checkpoints) is done: it cannot be resumed. A done
    run's ``best.pt`` and ``log.csv`` are brought in line with its ``last.pt``
    ([`sync_run`][ipclab.train.sync_run]: a kill after the last epoch's ``last.pt``); a run to resume is
    brought in line by [`train`][ipclab.train.train].
    """
    run_dir = Path(run_dir)
    if (run_dir / LAST).is_file():
        state = load_checkpoint(run_dir / LAST).state
        if state.get("stopped_early") or int(state["epoch"]) >= epochs:
            for note in sync_run(run_dir, state):
                tqdm.write(f"ipclab reproduce: note: {note}")
            return "done"
        return "resume"
    return "done" if (run_dir / BEST).is_file() else "new"


def train_command(data: Path, out: Path, config: TrainConfig) -> str:
    """The ``ipclab train`` command line equivalent to training ``config`` into ``out``."""
    return (f"ipclab train --data {data} --out {out} --inputs {config.inputs} --views {config.views} "
            f"--preset {config.preset} --epochs {config.max_epochs} --seed {config.seed}"
            + ("" if config.device == "cpu" else f" --device {config.device}"))


def train_variants(data: str | Path, checkpoints: str | Path, variants: list[str] | None = None,
                   epochs: int = SCRATCH_EPOCHS, seed: int = 0, device: str = "cpu",
                   network: str = SCRATCH_NETWORK, data_source: str = "", data_preset: str | None = None,
                   cache_dir: str | Path | None = None, progress: bool = True) -> dict[str, str]:
    """Stage 2 of :func:`from_scratch`: train each variant into ``<checkpoints>/<name>/``, resumably.

    Writes ``command.txt`` (equivalent ``ipclab train`` command, seed, data and its preset) into each run
    folder before training it. Returns variant name -> ``"trained"``, ``"resumed"`` or ``"done"``.
    """
    if not isinstance(epochs, int) or epochs < 1:
        raise ValueError(f"epochs must be an integer >= 1, got {epochs!r}")
    data, checkpoints, done = Path(data), Path(checkpoints), {}
    for name in tqdm(list(variants or VARIANTS), desc="training", unit="model", disable=not progress):
        inputs, views = variant_spec(name)
        run_dir = checkpoints / name
        status = run_status(run_dir, epochs)
        if status == "done":
            done[name] = status
            continue
        config = TrainConfig(inputs=inputs, views=views, preset=network, max_epochs=epochs, seed=seed,
                             device=device)
        provenance = {"train": train_command(data, run_dir, config), "data": data_source, "seed": seed,
                      "data_preset": data_preset, "network": network, "ipclab": ipclab.__version__}
        with atomic_write(run_dir / COMMAND_FILE, "w") as f:
            f.write(f"# how {run_dir} was made (written by ipclab reproduce --from-scratch)\n")
            yaml.safe_dump(provenance, f, sort_keys=False, width=1000)
        train(data, run_dir, config, resume=status == "resume", progress=progress, cache_dir=cache_dir)
        done[name] = "resumed" if status == "resume" else "trained"
    return done


def from_scratch(data: str | Path = SCRATCH_DATA, checkpoints: str | Path = SCRATCH_CHECKPOINTS,
                 out: str | Path = SCRATCH_OUT, preset: str = SCRATCH_PRESET, seed: int = 0,
                 epochs: int = SCRATCH_EPOCHS, device: str = "cpu", network: str = SCRATCH_NETWORK,
                 variants: list[str] | None = None, cache_dir: str | Path | None = None,
                 command: str | None = None, progress: bool = True, **evaluate) -> Reproduction:
    """Simulate, train the variants and evaluate them (see the module docstring); resumable.

    Parameters
    ----------
    data, checkpoints, out : str or Path
        Data set root (simulated if absent), run folders (one per variant) and report folder.
    preset, seed : str, int
        Simulator preset and seed; the seed also seeds training.
    epochs : int
        Epoch cap per variant (early stopping may end a run sooner).
    device, network : str
        Where to train and evaluate; network preset (``lite`` or ``paper``).
    variants : list of str, optional
        Variants to train and evaluate (default all five).
    **evaluate
        Further arguments of :func:`reproduce` (``batch_size``, ``frames``, ``recompute``, ...).

    Raises
    ------
    ValueError
        A bad ``epochs``, ``seed`` or variant name, before anything is simulated or trained.
    """
    if isinstance(epochs, bool) or not isinstance(epochs, int) or epochs < 1:
        raise ValueError(f"epochs must be an integer >= 1, got {epochs!r}")
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < SEED_LIMIT:
        raise ValueError(f"seed must be an integer from 0 to 2**63 - 1, got {seed!r}")
    names = list(variants or VARIANTS)
    for name in names:
        variant_spec(name)
    if len(set(names)) != len(names):
        raise ValueError(f"variants must be distinct names, got {names}")
    source, simulated = prepare_data(data, preset, seed, progress)
    train_variants(data, checkpoints, variants, epochs, seed, device, network, source,
                   preset if simulated else None, cache_dir, progress)
    return reproduce(checkpoints, data, out, variants, device=device, cache_dir=cache_dir, command=command,
                     progress=progress, **evaluate)


def replay_agent(agent, recording, progress: bool = False) -> list:
    """Drive a recording's frames through a :class:`ipclab.policy.DrivingAgent`, as the vehicle saw them.

    Each frame gives the agent what it has on the road: the scan and its classes (ego frame), the GNSS
    fix, the EKF heading and the wheel speeds from the meta file; the agent tracks the route itself. On
    frames with ground truth the outputs equal the offline test's up to float rounding (the agent folds
    BatchNorm into the convolutions).

    Returns
    -------
    list of ipclab.policy.AgentOutput
        One per frame of ``recording`` (an :class:`ipclab.layout.Recording`), in record order.
    """
    from ipclab.io import load_scan
    from ipclab.layout import heading_from_meta, read_meta, read_route

    agent.set_route(*read_route(recording.route_file))
    outputs = []
    for frame in tqdm(recording.frames(), desc=str(recording), disable=not progress, leave=False):
        meta = read_meta(recording.meta_path(frame))
        scan = load_scan(recording.pcd_path(frame), recording.lidseg_path(frame))
        outputs.append(agent.step(scan.points, scan.classes, float(meta["ublox_latitude"]),
                                  float(meta["ublox_longitude"]), heading_from_meta(meta),
                                  meta["whill_LR_wheel_angular_velo"]))
    if not outputs:
        raise ValueError(f"{recording.path}: no frames in meta/")
    return outputs


def evaluate_agent(agent, dataset: DrivingDataset, progress: bool = False) -> EvaluationResult:
    """The offline test (Eq. 13-15) run through a deployable agent instead of the bare network.

    Every recording of ``dataset`` is replayed with :func:`replay_agent`; the agent's outputs on the frames
    that have ground truth are scored as :func:`ipclab.metrics.evaluate_model` scores the network's.
    """
    from ipclab.metrics import METRICS, frame_errors, summarize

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
