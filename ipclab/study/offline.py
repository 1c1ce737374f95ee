"""Re-run the paper's offline study (Sec. IV-A, Tables 1, 3 and 4) from checkpoints, or from nothing.

Five DeepIPCv2 variants ([ipclab.study.variants][]): three input sets with both views (Table 3: depth,
segmentation, both) and segmentation with one view (Table 4: front, BEV). Each is scored offline
(Eq. 13-15) by [evaluate_checkpoint][ipclab.deepipcv2.evaluate.evaluate_checkpoint], the function behind
``ipclab evaluate``, so every number of the report equals what ``ipclab evaluate`` prints for the same
checkpoint.

[reproduce][ipclab.study.offline.reproduce] evaluates a folder of checkpoints (one subfolder per variant
holding ``best.pt``, the training ``log.csv`` and a ``command.txt`` saying how it was made) and writes the
report of [ipclab.study.report][]. On the bundled test split it also compares its numbers with the full
simulated test split's, from the reference file in the checkpoint folder ([ipclab.study.agreement][]);
``write_reference=True`` (``ipclab reproduce --data data/campus --write-reference``) writes that file.
[from_scratch][ipclab.study.offline.from_scratch] first makes what is missing, one resumable stage at a time:
the data ([simulate][ipclab.sim.record.simulate], which skips recordings marked done; a data set ipclab did
not simulate, such as the paper's, is used as it is), then each variant
([train][ipclab.deepipcv2.training.train], resumed from ``last.pt``; runs that reached the epoch cap or
stopped early are left alone), then the evaluation, cached per variant under the report folder and keyed by
the checkpoint, the data and the evaluation code.

The variants and their checkpoints are [ipclab.study.variants][]; the driver replay is
[ipclab.deepipcv2.evaluate][].
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path

from tqdm.auto import tqdm

import ipclab
from ipclab._config import is_seed
from ipclab._hash import code_digest, import_closure
from ipclab.baselines.evaluate import camera_note, evaluate_baselines, find_baselines
from ipclab.dataset.driving import resolve_split
from ipclab.dataset.labels import resolve_labels
from ipclab.dataset.layout import (
    is_symlink_cycle,
    list_recordings,
    simulation_manifest,
    symlink_cycle_message,
)
from ipclab.deepipcv2.evaluate import evaluate_checkpoint
from ipclab.deepipcv2.metrics import EvaluationResult
from ipclab.runs import BEST
from ipclab.study.from_scratch import (
    SCRATCH_EPOCHS,
    SCRATCH_NETWORK,
    SCRATCH_PRESET,
    prepare_data,
    train_variants,
)
from ipclab.study.parallel import evaluate_parallel, input_groups
from ipclab.study.variants import (
    VARIANTS,
    Reproduction,
    VariantRun,
    load_variant,
    variant_spec,
)

DEFAULT_CHECKPOINTS = Path("checkpoints")  # bundled checkpoints, relative to the working directory
DEFAULT_DATA = Path("data_samples") / "campus_test"  # bundled test split
REPRODUCE_OUT = Path("reports") / "reproduce"
SCRATCH_DATA = Path("data") / "campus"  # --from-scratch defaults, in folders git ignores
SCRATCH_CHECKPOINTS = Path("runs") / "reproduce"
SCRATCH_OUT = Path("reports") / "reproduce_from_scratch"
EVAL_CACHE = ".cache"  # cached evaluations, inside the report folder
# The modules whose code keys the evaluation caches (their code, not docstrings: ipclab._hash.code_digest):
# everything an evaluation of a DeepIPCv2 checkpoint or of a baseline imports (ipclab._hash.import_closure).
EVAL_ROOTS = ("ipclab.deepipcv2.evaluate", "ipclab.deepipcv2.metrics", "ipclab.study.variants")
BASELINE_ROOTS = (*EVAL_ROOTS, "ipclab.baselines.evaluate")


def check_defaults(checkpoints: Path, data: Path) -> None:
    """Say in one line how to point ``ipclab reproduce`` at the bundled folders when they are not here.

    Called when neither ``--checkpoints`` nor ``--data`` was given and the defaults (relative to the working
    directory) are missing: the command was run outside the repository root.

    Raises
    ------
    FileNotFoundError
        Naming the missing defaults and the options that point elsewhere, with the folders of this ipclab's
        source checkout when it has them.
    """
    missing = [str(p) for p in (checkpoints, data) if not p.is_dir()]
    if not missing:
        return
    repo = Path(ipclab.__file__).resolve().parent.parent
    if (repo / DEFAULT_DATA).is_dir() and (repo / DEFAULT_CHECKPOINTS).is_dir():
        hint = (f"pass --checkpoints {repo / DEFAULT_CHECKPOINTS} --data {repo / DEFAULT_DATA} (or run it "
                f"from {repo})")
    else:
        hint = ("run it from the repository root, or pass --checkpoints <repo>/checkpoints --data "
                "<repo>/data_samples/campus_test")
    raise FileNotFoundError(f"the bundled {' and '.join(missing)} are not in {Path.cwd()}: {hint}")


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

    Symlinked folders inside a recording are followed once; a link that leads back to a folder holding it
    (a cycle, [`is_symlink_cycle`][ipclab.dataset.layout.is_symlink_cycle]) is refused, as
    [`list_recordings`][ipclab.dataset.layout.list_recordings] refuses one among the recordings and
    ``ipclab check-dataset`` reports it. Hidden names (caches, leftover ``.tmp`` files) are left out.

    Raises
    ------
    ValueError
        If a visible link inside a recording (or among the recordings) is a cycle; the message names it.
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
            for d in subfolders:
                if is_symlink_cycle(Path(folder, d)):
                    raise ValueError(symlink_cycle_message(Path(folder, d)))
            files += [Path(folder, n) for n in sorted(names)
                      if not n.startswith(".") and os.path.isfile(os.path.join(folder, n))]
    return files


def data_fingerprint(data_root: str | Path, split: str = "test") -> dict:
    """What identifies a split's data: its path, recordings, frames and a SHA-256 over its files' bytes.

    The hash covers each file of [`recording_files`][ipclab.study.offline.recording_files]: its path relative
    to the root, its size and its whole content, so relabelled scans of the same size give another hash. It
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
    return {"root": str(root.resolve()), "split": name, "recordings": len(recordings),
            "frames": sum(len(r.frames()) for r in recordings), "files": len(files), "sha256": h.hexdigest(),
            "simulation": simulation_manifest(root)}


# ------------------------------------------------------------------------------------------- evaluation
def _eval_key(run: VariantRun, data: dict, settings: dict, code: list[str]) -> str:
    payload = {"checkpoint": run.sha256, "data": data["sha256"], "split": data["split"], **settings,
               "code": code, "ipclab": ipclab.__version__}
    return f"{run.name}-{hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()[:20]}"


def evaluate_runs(runs: list[VariantRun], data_root: str | Path, split: str = "test", device: str = "cpu",
                  batch_size: int = 1, gains: str = "paper", cache_dir: str | Path | None = None,
                  eval_cache: str | Path | None = None, progress: bool = True,
                  fingerprint: dict | None = None, jobs: int = 1,
                  segmenter=None) -> dict[str, EvaluationResult]:
    """Offline test (Eq. 13-15) of each variant, by
    [evaluate_checkpoint][ipclab.deepipcv2.evaluate.evaluate_checkpoint].

    Parameters
    ----------
    runs : list of VariantRun
    data_root : str or Path
        Data set root in the published layout.
    split, device, batch_size, gains, cache_dir
        As for [evaluate_checkpoint][ipclab.deepipcv2.evaluate.evaluate_checkpoint] (batch 1 in record order:
        the paper's protocol).
    eval_cache : str or Path, optional
        Folder of cached evaluations (read and written); None evaluates everything and caches nothing.
    progress : bool
        tqdm bars (over the variants, and evaluate_checkpoint's own).
    fingerprint : dict, optional
        [`data_fingerprint`][ipclab.study.offline.data_fingerprint] of the split when already taken; it keys
        the cache, so data changed in any byte is scored again.
    jobs : int
        Evaluate the variants that are not cached in up to this many processes on the CPU
        ([evaluate_parallel][ipclab.study.parallel.evaluate_parallel]; the same results); 1 evaluates them
        here, one after another.
    segmenter : str, Path or Labels, optional
        Per-point classes ([resolve_labels][ipclab.dataset.labels.resolve_labels]; the oracle's by default);
        they key the cache.

    Returns
    -------
    dict
        Variant name -> EvaluationResult, in the order of ``runs``.
    """
    labels, data = resolve_labels(segmenter, device), None
    if eval_cache is not None:
        data = fingerprint if fingerprint is not None else data_fingerprint(data_root, split)
    settings = {"batch_size": batch_size, "gains": gains, "device": device,
                **({} if labels.oracle else {"labels": labels.key})}  # the oracle's keys stay as they were
    code = [code_digest(m) for m in import_closure(*EVAL_ROOTS)] if data is not None else []
    cached = {run.name: None if data is None else Path(eval_cache) / _eval_key(run, data, settings, code)
              for run in runs}
    results = {run.name: cached[run.name] and EvaluationResult.load(cached[run.name]) for run in runs}
    todo = [run for run in runs if results[run.name] is None]
    if jobs > 1 and device == "cpu" and len(input_groups(todo)) > 1:
        done = evaluate_parallel(todo, data_root, split, device, batch_size, gains, cache_dir, jobs, labels)
    else:
        done = {run.name: evaluate_checkpoint(run.checkpoint, data_root, split=split, device=device,
                                              batch_size=batch_size, gains=gains, cache_dir=cache_dir,
                                              progress=progress, segmenter=labels)
                for run in tqdm(todo, desc="variants", unit="model", disable=not progress)}
    for name, result in done.items():
        if cached[name]:
            result.dump(cached[name])
        results[name] = result
    sizes = {name: len(r.errors) for name, r in results.items()}
    if len(set(sizes.values())) > 1:
        raise ValueError(f"variants were scored on different numbers of frames {sizes}")
    return results


def reproduce(checkpoints: str | Path = DEFAULT_CHECKPOINTS, data: str | Path = DEFAULT_DATA,
              out: str | Path = REPRODUCE_OUT, variants: list[str] | None = None, split: str = "test",
              device: str = "cpu", batch_size: int = 1, gains: str = "paper",
              cache_dir: str | Path | None = None, recompute: bool = False, frames: int = 3,
              command: str | None = None, online: str | None = None, online_seed: int = 0,
              online_modes: tuple[str, ...] = ("blend", "mlp"), write_reference: bool = False, jobs: int = 1,
              progress: bool = True, segmenter=None) -> Reproduction:
    """Evaluate the variants' checkpoints and write the report (paper Tables 1, 3 and 4).

    On data cut from a simulated split whose reference lies in ``checkpoints``
    ([agreement_for][ipclab.study.agreement.agreement_for]) the result also says how its numbers compare with
    that full split's (``Reproduction.agreement``, printed last by ``ipclab reproduce``).

    Parameters
    ----------
    checkpoints : str or Path
        One subfolder per variant, each holding ``best.pt`` (default ``checkpoints/``); ``transfuser/`` and
        ``latefusion/`` baseline runs, where present, fill Table 3's TransFuser rows
        ([ipclab.baselines.evaluate][]).
    data : str or Path
        Data set root with ``<split>_routes/`` (default ``data_samples/campus_test``).
    out : str or Path
        Report folder (default ``reports/reproduce``).
    variants : list of str, optional
        Subfolders to evaluate (default the five of ``VARIANTS``).
    split, device, batch_size, gains, cache_dir
        See [evaluate_runs][ipclab.study.offline.evaluate_runs].
    recompute : bool
        Drop the cached evaluations in ``<out>/.cache`` first.
    frames : int
        Frames per condition drawn with their waypoints over the BEV.
    command : str, optional
        The command line that asked for this, for ``versions.json``.
    online : {None, "full", "quick"}
        Also run the online test (paper Table 5) of ``seg_both`` (or the first variant) beside the GNSS
        route follower and the expert ([`online_study`][ipclab.online.report.online_study]), into
        ``<out>/online``.
    online_seed : int
        Seed of the online test's routes and traffic.
    online_modes : tuple of str
        The checkpoint's controllers in the online test, one row each (``modes`` of
        [`online_study`][ipclab.online.report.online_study]).
    jobs : int
        Processes that evaluate variants side by side (see
        [evaluate_runs][ipclab.study.offline.evaluate_runs]).
    write_reference : bool
        Also write the scores as the full-split reference of these checkpoints
        (``<checkpoints>/full_test_reference.json``,
        [write_reference][ipclab.study.agreement.write_reference]); ``data`` must then be a full test split,
        not a cut of one.
    progress : bool
        tqdm bars.
    segmenter : str, Path or Labels, optional
        Per-point classes of every view, offline and online: ``"oracle"`` (default) or a PolarNet checkpoint
        ([resolve_labels][ipclab.dataset.labels.resolve_labels]); recorded as ``settings["labels"]``.

    Raises
    ------
    FileNotFoundError
        A missing data folder, split or checkpoint, or segmenter checkpoint.
    ValueError
        A corrupt checkpoint, one whose network is not the variant its folder names, or
        ``write_reference`` on a cut of windows.
    """
    from ipclab.study import (
        agreement,
        report,  # deferred: matplotlib loads only when a report is written
    )

    names = list(variants) if variants else list(VARIANTS)
    if len(set(names)) != len(names):
        raise ValueError(f"variants must be distinct names, got {names}")
    split_name = check_split(data, split)
    labels = resolve_labels(segmenter, device)
    if not Path(checkpoints).is_dir():
        raise FileNotFoundError(f"checkpoint folder not found: {checkpoints} (expected <folder>/<variant>/"
                                f"{BEST}; run from the repository root or pass --checkpoints)")
    runs = [load_variant(checkpoints, n, device) for n in names]
    baseline_runs = find_baselines(checkpoints, device)  # transfuser/, latefusion/ (Table 3) when present
    out_dir = Path(out)
    if recompute and (out_dir / EVAL_CACHE).is_dir():
        shutil.rmtree(out_dir / EVAL_CACHE)
    fingerprint = data_fingerprint(data, split)
    if write_reference:
        if not labels.oracle:  # the reference holds the oracle's scores, which the bundled split is held to
            raise ValueError("write_reference needs the oracle labels: leave out the segmenter")
        agreement.check_full(fingerprint)  # before anything is evaluated
    results = evaluate_runs(runs, data, split, device, batch_size, gains, cache_dir, out_dir / EVAL_CACHE,
                            progress, fingerprint, jobs, labels)
    settings = {"command": command, "device": device, "batch_size": batch_size, "gains": gains,
                "split": split_name, "frames_drawn": frames, "data": fingerprint,
                "cache_dir": cache_dir and str(cache_dir), "environment": report.environment(),
                "labels": labels.to_dict()}
    note = camera_note(data, split) if baseline_runs else None
    key = {"batch_size": batch_size, "gains": gains, "device": device}
    baselines = {} if note else evaluate_baselines(  # cached as the variants, by BASELINE_ROOTS
        baseline_runs, data, split, device, batch_size, gains, progress, lambda run: out_dir / EVAL_CACHE /
        _eval_key(run, fingerprint, key, [code_digest(m) for m in import_closure(*BASELINE_ROOTS)]))
    repro = Reproduction(runs, results, Path(data), split_name, out_dir, settings, baselines=baselines,
                         baseline_note=note, baseline_runs=baseline_runs)
    if write_reference:
        agreement.write_reference(repro)
    repro.agreement = agreement.agreement_for(checkpoints, results, {r.name: r.sha256 for r in runs},
                                              fingerprint) if labels.oracle else None  # oracle's reference
    if online is not None:
        if online not in ("full", "quick"):
            raise ValueError(f"online must be None, 'full' or 'quick', got {online!r}")
        from ipclab.online.report import online_study

        best = next((r for r in runs if r.name == "seg_both"), runs[0])
        repro.online = online_study(best.path, best.name, out_dir / "online", quick=online == "quick",
                                    seed=online_seed, device=device, progress=progress,
                                    modes=tuple(online_modes), segmenter=labels)
    repro.files = report.write_report(repro, frames=frames, cache_dir=cache_dir, progress=progress)
    return repro


# ------------------------------------------------------------------------------------------ from scratch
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
        Further arguments of [reproduce][ipclab.study.offline.reproduce] (``batch_size``, ``frames``,
        ``recompute``, ...).

    Raises
    ------
    ValueError
        A bad ``epochs``, ``seed`` or variant name, before anything is simulated or trained.
    """
    if isinstance(epochs, bool) or not isinstance(epochs, int) or epochs < 1:
        raise ValueError(f"epochs must be an integer >= 1, got {epochs!r}")
    if not is_seed(seed):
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
