"""``ipclab train``: train DeepIPCv2 with MGN on a dataset in the published layout (paper Sec. III-C), or,
with ``--model transfuser|latefusion``, a camera-LiDAR baseline ([ipclab.baselines.train][])."""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
from pathlib import Path

from ipclab._lock import hold_output
from ipclab.commands.options import HOME_VALUES, UserError, check_counts, check_seed

# TrainConfig's defaults and the run's checkpoint name, copied from ipclab.deepipcv2.training and ipclab.runs
# (ipclab.commands.options.HOME_VALUES: the parser is built without loading torch)
_DEFAULTS = {field: HOME_VALUES[f"ipclab.deepipcv2.training:TrainConfig().{field}"] for field in
             ("inputs", "views", "preset", "max_epochs", "early_stop_patience", "batch_size", "seed")}
_LAST = HOME_VALUES["ipclab.runs:LAST"]
# DeepIPCv2, or one of the paper's camera-LiDAR baselines
TRAIN_MODELS = ("deepipcv2", "transfuser", "latefusion")
_DEEPIPCV2_ONLY = ("inputs", "views", "projection", "schedule", "precision", "init", "cache_dir",
                   "control_bias")


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "train",
        help="train DeepIPCv2 (AdamW, plateau schedule, MGN loss weights, early stopping) or a baseline",
        description="Train DeepIPCv2 on <DATA>/train_routes, validate on <DATA>/val_routes. Writes last.pt "
        "after every epoch, best.pt for the lowest validation loss and log.csv into --out. "
        "A killed run continues with --resume (only the epoch in progress is repeated). Under torchrun "
        "(torchrun --nproc_per_node N $(which ipclab) train ...) the run is spread over N processes with "
        "DistributedDataParallel; --batch-size stays the global batch. --model transfuser or latefusion "
        "trains a camera-LiDAR baseline instead (data recorded with ipclab simulate --camera; --preset, "
        "--epochs, --batch-size, --seed, --device, --num-workers, --resume apply).",
    )
    p.add_argument("--model", choices=TRAIN_MODELS, default="deepipcv2",
                   help="network: deepipcv2 (default), transfuser or latefusion (the camera-LiDAR baselines)")
    p.add_argument("--data", type=Path, required=True, help="dataset root in the published layout")
    p.add_argument("--out", type=Path, required=True, help="run folder (checkpoints and log.csv)")
    p.add_argument("--inputs", choices=HOME_VALUES["ipclab.perception.projection:INPUT_SETS"],
                   help=f"projection channels (default {_DEFAULTS['inputs']})")
    p.add_argument("--views", choices=HOME_VALUES["ipclab.perception.projection:VIEWS"],
                   help=f"encoders (default {_DEFAULTS['views']})")
    p.add_argument("--preset", choices=HOME_VALUES["ipclab.deepipcv2.training:NETWORK_PRESETS"],
                   help=f"network size (default {_DEFAULTS['preset']})")
    p.add_argument("--projection", choices=HOME_VALUES["ipclab.deepipcv2.training:PROJECTIONS"],
                   help="projection config: paper (BEV from y = 0) or reference (from 1.25 m); default paper")
    p.add_argument("--schedule", choices=HOME_VALUES["ipclab.deepipcv2.training:tuple(PLATEAU_PATIENCE)"],
                   help="lr plateau patience: paper 5 epochs, reference code 4 (default paper)")
    p.add_argument("--epochs", type=int, help=f"epoch cap (default {_DEFAULTS['max_epochs']}; early stopping "
                   f"after {_DEFAULTS['early_stop_patience']} epochs without improvement)")
    p.add_argument("--batch-size", type=int, help=f"default {_DEFAULTS['batch_size']}")
    p.add_argument("--seed", type=int, help=f"default {_DEFAULTS['seed']}")
    p.add_argument("--device", help="cpu, cuda, cuda:N or mps (default cpu); under torchrun, cuda gives each "
                   "process the GPU of its LOCAL_RANK")
    p.add_argument("--precision", choices=HOME_VALUES["ipclab.deepipcv2.network:PRECISIONS"],
                   help="fp32, or the forward pass under bfloat16 "
                   "autocast (bf16, for CUDA); default fp32")
    p.add_argument("--control-bias", type=float, metavar="B",
                   help="start the command MLPs' last bias at B (0.5: steering 0, throttle 0.5, their ReLUs "
                   "alive); default PyTorch's init")
    p.add_argument("--num-workers", type=int, help="DataLoader workers (default 0)")
    p.add_argument("--cache-dir", type=Path, help="projection cache folder (default <DATA>/.ipclab_cache)")
    p.add_argument("--resume", action="store_true", help=f"continue the run in --out from its {_LAST}")
    p.add_argument("--init", type=Path, help="warm start: begin a new run from this checkpoint's network "
                   "weights (same preset, inputs and views); optimiser, schedule and MGN start fresh")
    p.add_argument("--no-speed-input", action="store_true",
                   help="--model transfuser only: leave the wheel speeds out of its fusion transformers (the "
                   "remedy for a cloned policy's speed confusion); its throttle PID still reads them")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(func=run)


_FIELDS = {"inputs": "inputs", "views": "views", "preset": "preset", "projection": "projection",
           "schedule": "schedule", "epochs": "max_epochs", "batch_size": "batch_size", "seed": "seed",
           "device": "device", "num_workers": "num_workers", "precision": "precision",
           "control_bias": "control_bias"}


def run(args: argparse.Namespace) -> int:
    """Check every option, then train (or resume) and print one summary line; returns 0."""
    if args.seed is not None:  # the other numbers are checked by TrainConfig, also before any work
        check_seed(args.seed)
    check_counts(args, (("--epochs", "max_epochs", 1), ("--batch-size", "batch_size", 1),
                        ("--num-workers", "num_workers", 0)))  # as TrainConfig would, before torch loads
    if args.model != "deepipcv2":
        only = [f"--{name.replace('_', '-')}" for name in _DEEPIPCV2_ONLY if getattr(args, name) is not None]
        if only:
            raise UserError(f"{', '.join(only)} only apply to --model deepipcv2, not to --model {args.model}")
    if args.no_speed_input and args.model != "transfuser":
        raise UserError(f"--no-speed-input only applies to --model transfuser, not to --model {args.model} "
                        "(late fusion reads no speed; DeepIPCv2's GRU reads the wheel speeds by the paper's "
                        "design)")
    if args.init is not None and args.resume:
        raise UserError("--init starts a new run and --resume continues one: give only one of them")
    if not args.data.is_dir():
        raise FileNotFoundError(f"dataset folder not found: {args.data}")
    if args.init is not None and not args.init.is_file():
        raise UserError(f"--init checkpoint not found: {args.init}")
    from ipclab.deepipcv2.distributed import context_from_env

    # one writer per run folder, taken before the folder is looked at; under torchrun every process writes
    # the same run, and rank 0 holds the lock for them all
    with hold_output(args.out) if context_from_env().is_main else contextlib.nullcontext():
        return _run_baseline(args) if args.model != "deepipcv2" else _run_deepipcv2(args)


def _run_deepipcv2(args: argparse.Namespace) -> int:
    """Train (or resume) DeepIPCv2 and print one summary line; returns 0."""
    from ipclab.deepipcv2.distributed import context_from_env
    from ipclab.deepipcv2.training import TrainConfig, train
    from ipclab.runs import LAST

    given = {field: getattr(args, arg) for arg, field in _FIELDS.items() if getattr(args, arg) is not None}
    if args.init is not None:
        given["init"] = str(args.init)
    if args.resume:
        if not (args.out / LAST).is_file():
            raise UserError(f"nothing to resume: {args.out / LAST} does not exist")
        from ipclab.deepipcv2.training import load_checkpoint

        saved = TrainConfig.from_dict(load_checkpoint(args.out / LAST).state["train_config"])
        config = dataclasses.replace(saved, **given)
    else:
        config = TrainConfig(**given)
    result = train(
        args.data, args.out, config, resume=args.resume, progress=not args.quiet, cache_dir=args.cache_dir
    )
    if not context_from_env().is_main:  # under torchrun, rank 0 alone reports
        return 0
    for note in result.notes:
        print(f"note: {note}")
    how = "stopped early" if result.stopped_early else "reached the epoch cap"
    print(f"trained {result.epochs} epochs ({how}); best validation L_MTL {result.best_val:.4f} at epoch "
          f"{result.best_epoch}; checkpoints and log.csv in {result.out_dir}")
    return 0


def _run_baseline(args: argparse.Namespace) -> int:
    """``--model transfuser|latefusion``: train (or resume) the baseline
    ([train_baseline][ipclab.baselines.train.train_baseline]) and print one summary line."""
    from ipclab.baselines.train import BaselineTrainConfig, read_baseline_state, train_baseline
    from ipclab.deepipcv2.distributed import context_from_env
    from ipclab.runs import LAST

    if context_from_env().enabled:
        raise UserError(f"--model {args.model} trains on one process; torchrun is for --model deepipcv2")
    options = {"preset": args.preset, "max_epochs": args.epochs, "batch_size": args.batch_size,
               "seed": args.seed, "device": args.device, "num_workers": args.num_workers}
    given = {k: v for k, v in options.items() if v is not None}
    if args.no_speed_input:
        given["speed_input"] = False
    if args.resume:
        if not (args.out / LAST).is_file():
            raise UserError(f"nothing to resume: {args.out / LAST} does not exist")
        saved = BaselineTrainConfig.from_dict(read_baseline_state(args.out / LAST)["train_config"])
        config = dataclasses.replace(saved, model=args.model, **given)
    else:
        config = BaselineTrainConfig(model=args.model, **given)
    result = train_baseline(args.data, args.out, config, resume=args.resume, progress=not args.quiet)
    for note in result.notes:
        print(f"note: {note}")
    how = "stopped early" if result.stopped_early else "reached the epoch cap"
    print(f"trained {args.model} {result.epochs} epochs ({how}); best validation waypoint L1 "
          f"{result.best_val:.4f} m at epoch {result.best_epoch}; checkpoints and log.csv in "
          f"{result.out_dir}")
    return 0
