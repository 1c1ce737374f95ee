"""``ipclab train-segmenter``: train PolarNet, the paper's LiDAR segmenter, on labelled scans."""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

from ipclab._lock import hold_output
from ipclab.commands.options import HOME_VALUES

# PolarNet's presets, copied from ipclab.polarnet.presets (ipclab.commands.options.HOME_VALUES: torch loads
# only when the command runs)
_PRESETS = HOME_VALUES["ipclab.polarnet.presets:tuple(POLARNET_PRESETS)"]


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "train-segmenter",
        help="train PolarNet on labelled scans (velodyne/lidseg), cross-entropy + Lovasz-softmax",
        description="Train PolarNet on <DATA>/train_routes, validate (point mIoU) on <DATA>/val_routes. "
        "Writes last.pt after every epoch, best.pt for the highest validation mIoU and log.csv into --out. "
        "A killed run continues with --resume (only the epoch in progress is repeated).",
    )
    p.add_argument("--data", type=Path, required=True,
                   help="dataset root in the published layout, with labels")
    p.add_argument("--out", type=Path, required=True, help="run folder (checkpoints and log.csv)")
    p.add_argument("--preset", choices=_PRESETS,
                   help="network size (default lite; paper = the released model)")
    p.add_argument("--epochs", type=int, help="epochs (default 4; the learning rate decays to 0 at the last)")
    p.add_argument("--every", type=int,
                   help="an epoch reads every N-th training frame, a new phase each epoch (default 10)")
    p.add_argument("--val-every", type=int, help="validate on every N-th validation frame (default 50)")
    p.add_argument("--batch-size", type=int, help="scans per step (default 2)")
    p.add_argument("--lr", type=float, help="Adam peak learning rate (default 2e-3)")
    p.add_argument("--no-lovasz", action="store_true", help="cross-entropy only")
    p.add_argument("--flip", action="store_true", help="mirror scans left-right at random")
    p.add_argument("--seed", type=int, help="default 0")
    p.add_argument("--device", help="cpu, cuda, cuda:N or mps (default cpu)")
    p.add_argument("--num-workers", type=int, help="DataLoader workers (default 0)")
    p.add_argument("--export", type=Path, help="at the end, write a weights-only copy of best.pt here")
    p.add_argument("--resume", action="store_true", help="continue the run in --out from its last.pt")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(func=run)


_FIELDS = {"preset": "preset", "epochs": "max_epochs", "every": "every", "val_every": "val_every",
           "batch_size": "batch_size", "lr": "lr", "seed": "seed", "device": "device",
           "num_workers": "num_workers"}


def run(args: argparse.Namespace) -> int:
    """Check every option, then train (or resume), optionally export, and print one summary line."""
    from ipclab.commands.options import UserError, check_counts, check_seed

    if args.seed is not None:
        check_seed(args.seed)
    check_counts(args, (("--epochs", "max_epochs", 1), ("--every", "every", 1),  # as SegmenterTrainConfig
                        ("--val-every", "val_every", 1), ("--batch-size", "batch_size", 1),  # would, before
                        ("--num-workers", "num_workers", 0)))  # torch loads
    if not args.data.is_dir():
        raise FileNotFoundError(f"dataset folder not found: {args.data}")
    if args.export is not None and args.export.is_dir():
        raise UserError(f"--export must be a file path, got the folder {args.export}")
    with hold_output(args.out):  # one writer per run folder: before the folder is looked at
        return _train(args)


def _train(args: argparse.Namespace) -> int:
    """Train (or resume), optionally export, and print one summary line; returns 0."""
    from ipclab.commands.options import UserError
    from ipclab.polarnet.checkpoint import export_weights, read_polarnet_state
    from ipclab.polarnet.train import SegmenterTrainConfig, train_segmenter
    from ipclab.runs import BEST, LAST, resolve_device

    given = {field: getattr(args, arg) for arg, field in _FIELDS.items() if getattr(args, arg) is not None}
    if args.no_lovasz:
        given["lovasz"] = False
    if args.flip:
        given["flip"] = True
    if args.resume:
        if not (args.out / LAST).is_file():
            raise UserError(f"nothing to resume: {args.out / LAST} does not exist")
        saved = SegmenterTrainConfig.from_dict(read_polarnet_state(args.out / LAST)["train_config"])
        config = dataclasses.replace(saved, **given)
    else:
        if (args.out / LAST).exists():
            raise UserError(f"{args.out} already holds a run ({LAST}); pass --resume to continue it or "
                            "choose another --out")
        config = SegmenterTrainConfig(**given)
    resolve_device(config.device)
    history, notes = train_segmenter(args.data, args.out, config, resume=args.resume, progress=not args.quiet)
    for note in notes:
        print(f"note: {note}")
    best = read_polarnet_state(args.out / BEST)
    print(f"trained {len(history)} epochs; best validation mIoU {best['best_miou']:.4f} at epoch "
          f"{best['best_epoch']}; checkpoints and log.csv in {args.out}")
    if args.export is not None:
        print(f"wrote {export_weights(args.out / BEST, args.export)} (weights of epoch {best['best_epoch']})")
    return 0
