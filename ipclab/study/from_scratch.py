"""The first two stages of ``ipclab reproduce --from-scratch``: record the data, train the five variants.

[prepare_data][ipclab.study.from_scratch.prepare_data] records (or completes) a simulated data set with
[simulate][ipclab.sim.record.simulate], or takes a data set ipclab did not simulate as it is;
[train_variants][ipclab.study.from_scratch.train_variants] trains each variant of [ipclab.study.variants][]
into its own folder with [train][ipclab.deepipcv2.training.train], resuming from ``last.pt`` and leaving
finished runs alone ([run_status][ipclab.study.from_scratch.run_status]).
[from_scratch][ipclab.study.offline.from_scratch] runs both, then the evaluation.
"""

from __future__ import annotations

from pathlib import Path

import yaml
from tqdm.auto import tqdm

import ipclab
from ipclab._atomic import atomic_write
from ipclab.dataset.layout import SIMULATION_MANIFEST, SPLITS, list_recordings
from ipclab.deepipcv2.training import TrainConfig, load_checkpoint, train
from ipclab.runs import BEST, LAST, sync_run
from ipclab.study.variants import COMMAND_FILE, VARIANTS, variant_spec

SCRATCH_PRESET = "campus"  # simulator preset
SCRATCH_EPOCHS = 10  # [epochs] cap per variant (the paper trains until 30 epochs bring no improvement)
SCRATCH_NETWORK = "lite"  # network preset; the paper preset wants a GPU


def prepare_data(data: str | Path, preset: str = SCRATCH_PRESET, seed: int = 0,
                 progress: bool = True) -> tuple[str, bool]:
    """Stage 1 of [from_scratch][ipclab.study.offline.from_scratch]: make sure ``data`` holds every split.

    A missing or empty folder, or an earlier (perhaps interrupted) ipclab simulation, is recorded or
    completed by [simulate][ipclab.sim.record.simulate] (recordings marked done are skipped). A folder
    holding a data set ipclab did not simulate (the paper's own, say) is used as it is.

    Returns
    -------
    source : str
        How the data was made, for ``command.txt`` (the equivalent ``ipclab simulate`` command).
    simulated : bool
        Whether the data is an ipclab simulation of ``preset``.
    """
    root = Path(data)
    simulated = (root / SIMULATION_MANIFEST).is_file()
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
    ([`sync_run`][ipclab.runs.sync_run]: a kill after the last epoch's ``last.pt``); a run to resume is
    brought in line by [`train`][ipclab.deepipcv2.training.train].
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
    """Stage 2 of [from_scratch][ipclab.study.offline.from_scratch]: train each variant, resumably.

    Each variant trains into ``<checkpoints>/<name>/``.

    ``command.txt`` (the equivalent ``ipclab train`` command, seed, data and its preset) is written
    into each run folder before training it. Returns variant name -> ``"trained"``, ``"resumed"`` or
    ``"done"``.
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
