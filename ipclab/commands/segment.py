"""``ipclab segment``: label every scan of a data set (or one recording) with a trained PolarNet."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "segment",
        help="write PolarNet labels (velodyne/lidseg/*.npy) for every scan under DIR",
        description="Segment every velodyne/lidar/*.pcd under DIR (a data set in the published layout, or "
        "one recording folder) with a PolarNet checkpoint and write velodyne/lidseg/<frame>.npy beside it "
        "(learning classes 1..19), plus DIR/.ipclab/segmenter.yml naming the checkpoint.",
    )
    p.add_argument("dir", type=Path, metavar="DIR", help="data set root or recording folder")
    p.add_argument("--checkpoint", type=Path, required=True,
                   help="an ipclab PolarNet checkpoint or weights file, or the released SemKITTI_PolarSeg.pt")
    p.add_argument("--overwrite", action="store_true", help="replace lidseg files that exist")
    p.add_argument("--device", default="cpu", help="cpu, cuda, cuda:N or mps (default cpu)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Check every option and the folder, then segment and print one summary line; returns 0."""
    from ipclab._lock import hold_output
    from ipclab.runs import resolve_device

    resolve_device(args.device)
    if not args.checkpoint.is_file():
        raise FileNotFoundError(f"checkpoint not found: {args.checkpoint}")
    with hold_output(args.dir):  # one writer per data set: taken before the folder is looked at
        return _segment(args)


def _segment(args: argparse.Namespace) -> int:
    """Look at the folder, then segment it and print one summary line; returns 0."""
    from ipclab.commands.options import UserError
    from ipclab.polarnet.segment import Segmenter, find_recordings, scan_frames, segment_dataset

    recordings = find_recordings(args.dir)
    labelled = sum(r.lidseg_path(f).exists() for r in recordings for f in scan_frames(r))
    if labelled and not args.overwrite:
        raise UserError(f"{args.dir}: {labelled} scans already have labels (velodyne/lidseg); pass "
                        "--overwrite to replace them")
    segmenter = Segmenter.from_checkpoint(args.checkpoint, args.device)
    result = segment_dataset(args.dir, segmenter, overwrite=args.overwrite, progress=not args.quiet)
    print(f"segmented {result.frames} scans ({result.points} points) of {result.recordings} recordings in "
          f"{result.seconds:.1f} s ({1000 * result.seconds / result.frames:.0f} ms a scan); wrote "
          f"velodyne/lidseg/*.npy and {result.manifest}")
    return 0
