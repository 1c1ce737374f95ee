"""Choosing a training run's epoch on the online-validation area, never on the test (the offline study's
one recipe, ``scripts/train_study.sh``; the rule of [ipclab.study.steering][]).

A validation loss says how well a network copies the expert on recorded frames; what the study needs is the
epoch that drives best. Every kept epoch of a run (``epoch-NN.pt``, written by the study's script from stage
2's fifth epoch on) drives the ``online_val`` area ([ipclab.online.routes][]: other streets, scenery and
seeds than the test's) with its MLP alone, one run of every route under every condition (18 drives), and the
selection rule of [best][ipclab.study.steering.best] picks one: the fewest interventions per km, then the
smaller RMS offset from the lane centre. Each candidate is an online-test folder
([ipclab.online.campaign.run_online][]), so a killed selection resumes drive by drive.

``python -m ipclab.study.epochs --run RUN`` writes ``RUN/epoch_selection.json`` (every candidate's score, the
choice, the rule) and ``RUN/selected.pt`` (a copy of the chosen epoch's checkpoint).
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
from pathlib import Path

from ipclab._atomic import atomic_write
from ipclab.online.campaign import rounded_json, run_online
from ipclab.online.routes import ONLINE_CONDITIONS, ROUTES
from ipclab.study.steering import SELECTION_AREA, Candidate, best, score, score_record

EPOCH_FILE = re.compile(r"epoch-(\d+)\.pt")
EPOCH_SELECTION = "epoch_selection.json"
SELECTED = "selected.pt"


def kept_epochs(run: str | Path) -> dict[int, Path]:
    """The kept epochs of a run folder: epoch -> its ``epoch-NN.pt``, in order.

    Raises
    ------
    FileNotFoundError
        If ``run`` is not a folder or holds no ``epoch-NN.pt``.
    """
    run = Path(run)
    if not run.is_dir():
        raise FileNotFoundError(f"run folder not found: {run}")
    found = {int(m.group(1)): p for p in run.iterdir() if (m := EPOCH_FILE.fullmatch(p.name))}
    if not found:
        raise FileNotFoundError(f"{run} holds no kept epochs (epoch-NN.pt files, written by "
                                "scripts/train_study.sh)")
    return dict(sorted(found.items()))


def select_epoch(run: str | Path, out: str | Path | None = None, seed: int = 0,
                 progress: bool = True, mode: str = "mlp") -> dict:
    """Drive every kept epoch of ``run`` on the online-validation area and choose one (module docstring).

    Parameters
    ----------
    run : str or Path
        A run folder holding ``epoch-NN.pt`` files.
    out : str or Path, optional
        Where the candidates' online tests go (resumed if there); ``run/selection`` when None.
    seed : int
        Routes, situations and traffic of the validation drives.
    progress : bool
    mode : {"mlp", "blend"}
        How each epoch drives: ``"mlp"``, a DeepIPCv2 network's MLP alone (the study's), or ``"blend"``, the
        driver as built (Algorithm 1 for DeepIPCv2; a camera-LiDAR baseline's own PIDs, its only mode).

    Returns
    -------
    dict
        ``candidates`` (each epoch's score, [CandidateScore][ipclab.study.steering.CandidateScore] fields plus
        ``epoch``), ``chosen`` (the epoch), ``rule``, ``area``, ``seed``, ``drives_per_candidate``; also
        written to ``run/epoch_selection.json``, and the chosen checkpoint copied to ``run/selected.pt``.
    """
    if mode not in ("mlp", "blend"):
        raise ValueError(f"mode must be 'mlp' or 'blend', got {mode!r}")
    run = Path(run)
    epochs = kept_epochs(run)
    out = Path(out) if out is not None else run / "selection"
    scores = {}
    for epoch, path in epochs.items():
        candidate = Candidate(f"epoch-{epoch:02d}", mode)
        folder = out / candidate.name
        run_online(candidate.spec(str(path)), folder, seed=seed, runs=1, progress=progress, figures=False,
                   animation=False, area=SELECTION_AREA)
        scores[epoch] = score(candidate, folder)
    chosen = best(list(scores.values()))
    epoch = next(e for e, s in scores.items() if s is chosen)
    selection = {"run": str(run), "area": SELECTION_AREA, "seed": int(seed), "mode": mode,
                 "drives_per_candidate": ROUTES * len(ONLINE_CONDITIONS),
                 "candidates": [{"epoch": e, **score_record(s)} for e, s in scores.items()],
                 "chosen": epoch, "rule": "fewest interventions per km, then the smaller RMS offset from the "
                                           "lane centre"}
    with atomic_write(run / SELECTED) as f:
        with open(epochs[epoch], "rb") as src:
            shutil.copyfileobj(src, f)
    with atomic_write(run / EPOCH_SELECTION, "w") as f:
        json.dump(rounded_json(selection), f, indent=1)
    return selection


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m ipclab.study.epochs",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, required=True, help="run folder with epoch-NN.pt files")
    parser.add_argument("--out", type=Path, help="folder of the candidates' drives (default RUN/selection)")
    parser.add_argument("--seed", type=int, default=0, help="validation drives' seed (default 0)")
    parser.add_argument("--mode", choices=("mlp", "blend"), default="mlp",
                        help="mlp: a DeepIPCv2 network's MLP alone (default); blend: the driver as built (a "
                        "camera-LiDAR baseline's PIDs)")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")
    args = parser.parse_args(argv)
    try:
        selection = select_epoch(args.run, args.out, args.seed, not args.quiet, args.mode)
    except (ValueError, OSError) as exc:
        print(f"python -m ipclab.study.epochs: error: {exc}", file=sys.stderr)
        return 2
    for c in selection["candidates"]:
        print(f"epoch {c['epoch']:3d}: {c['interventions']} interventions in {c['drives']} drives, "
              f"{c['per_km']:.2f} per km, RMS offset {c['rms_lateral']:.3f} m")
    print(f"chosen: epoch {selection['chosen']} ({args.run / SELECTED})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
