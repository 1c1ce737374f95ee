"""``ipclab evaluate``: the offline test of a checkpoint, as the paper's Table 3 (Eq. 13-15)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "evaluate",
        help="offline test: MAE_WP, MAE_ST, MAE_TH and TM per condition (paper Table 3)",
        description="Replay the test recordings in record order at batch 1 through the checkpoint's network "
        "and Algorithm 1's MLP/PID blending; print a table shaped like the paper's Table 3 and "
        "write it as <checkpoint stem>_eval.csv and .md beside the checkpoint. --segmenter draws the views "
        "from a PolarNet's labels instead of the recorded ones, as the paper's system does. A TransFuser or "
        "late-fusion checkpoint (ipclab train --model) is scored by its PID controllers alone, on 4 "
        "waypoints (ipclab.baselines.evaluate; --gains paper means the authors' reference gains).",
    )
    p.add_argument("--checkpoint", type=Path, required=True, help="a best.pt or last.pt from ipclab train")
    p.add_argument("--data", type=Path, required=True, help="dataset root in the published layout")
    p.add_argument("--split", default="test", choices=("train", "val", "test"), help="default test")
    p.add_argument("--device", default="cpu", help="cpu, cuda, cuda:N or mps (default cpu)")
    p.add_argument("--gains", default="paper", help="PID gain preset of the policy (default paper)")
    p.add_argument(
        "--batch-size",
        type=int,
        default=1,
        help="frames per network call (default 1, the paper's; the PID always steps in record order)",
    )
    p.add_argument("--cache-dir", type=Path, help="projection cache folder (default <DATA>/.ipclab_cache)")
    p.add_argument("--segmenter", default="oracle", metavar="CKPT",
                   help="per-point classes of the views: oracle (the recorded lidseg, default) or a PolarNet "
                   "checkpoint that labels every scan (results then go to <stem>_eval_<CKPT stem>.csv/.md)")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Check every option, then score the checkpoint, print the table and write it; returns 0.

    A ``best.pt`` beside its run's ``last.pt`` is first brought in line with it
    ([`sync_run`][ipclab.runs.sync_run]: a training run killed between its two writes).
    """
    from ipclab._lock import hold_output
    from ipclab.commands.options import check_at_least, check_gains_option

    check_at_least(args.batch_size, 1, "--batch-size")
    check_gains_option(args.gains)
    from ipclab.baselines.evaluate import evaluate_baseline_checkpoint
    from ipclab.baselines.train import is_baseline_checkpoint
    from ipclab.dataset.labels import resolve_labels
    from ipclab.deepipcv2.evaluate import evaluate_checkpoint
    from ipclab.runs import BEST, LAST, resolve_device, sync_run
    from ipclab.runs import sync_run as sync_baseline_run

    resolve_device(args.device)
    if not args.data.is_dir():
        raise FileNotFoundError(f"dataset folder not found: {args.data}")
    if not args.checkpoint.is_file():
        raise FileNotFoundError(f"checkpoint not found: {args.checkpoint}")
    labels = resolve_labels(args.segmenter, args.device)  # a missing or foreign file: one line, exit 2
    baseline = is_baseline_checkpoint(args.checkpoint)  # ipclab train --model transfuser|latefusion
    if baseline and not labels.oracle:
        raise ValueError("--segmenter applies to DeepIPCv2 checkpoints: the baselines read the raw scans")
    suffix = "" if labels.oracle else f"_{labels.checkpoint.stem}"
    stem = f"{args.checkpoint.stem}_eval{suffix}"
    # one writer per result (<stem>.csv and .md): a training run may go on writing the folder meanwhile
    with hold_output(args.checkpoint.parent / stem):
        if args.checkpoint.name == BEST and (args.checkpoint.parent / LAST).is_file():
            for note in (sync_baseline_run if baseline else sync_run)(args.checkpoint.parent):
                print(f"note: {note}", file=sys.stderr)
        if baseline:
            result = evaluate_baseline_checkpoint(args.checkpoint, args.data, split=args.split,
                                                  device=args.device, batch_size=args.batch_size,
                                                  gains=args.gains, progress=not args.quiet)
        else:
            result = evaluate_checkpoint(args.checkpoint, args.data, split=args.split, device=args.device,
                                         batch_size=args.batch_size, gains=args.gains,
                                         cache_dir=args.cache_dir, progress=not args.quiet, segmenter=labels)
        csv_path, md_path = result.save(args.checkpoint.parent, stem)
    print(result.to_markdown(), end="")
    print(f"wrote {csv_path} and {md_path}")
    return 0
