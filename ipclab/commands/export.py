"""``ipclab export``: write a checkpoint's deployment network to an ONNX file (paper Fig. 2-3, Eq. 7).

```text
ipclab export --checkpoint checkpoints/seg_both/best.pt --onnx seg_both.onnx
ipclab export --checkpoint runs/seg_both/best.pt --onnx deploy/seg_both.onnx --force
```

The network is [fuse_for_inference][ipclab.deepipcv2.network.fuse_for_inference]'s copy (eval mode, BatchNorm
folded) with a dynamic batch axis, ONNX opset 18, inputs front, bev, rp1, rp2, wheels,
command and outputs waypoints, steering, throttle; the file's metadata holds the checkpoint's SHA-256, configs
and MGN loss weights ([ipclab.deepipcv2.export][]). The export is checked against PyTorch before it is written
(atomically). Needs the optional extra ``onnx``.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``export`` subcommand to the ``ipclab`` parser."""
    parser = subparsers.add_parser(
        "export",
        help="write a checkpoint's deployment network (BatchNorm folded) as an ONNX file",
        description=__doc__.splitlines()[0].split(": ", 1)[1],
    )
    parser.add_argument("--checkpoint", type=Path, required=True, help="best.pt or last.pt of ipclab train")
    parser.add_argument("--onnx", type=Path, required=True, metavar="OUT.onnx", help="the ONNX file to write")
    parser.add_argument("--force", action="store_true", help="replace OUT.onnx if it exists")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Check every option, then export and write the file; returns 0."""
    from ipclab._lock import hold_output
    from ipclab.commands.options import UserError

    if not args.checkpoint.is_file():
        raise UserError(f"checkpoint not found: {args.checkpoint}")
    with hold_output(args.onnx):  # one writer per file: before the file is looked at
        return _export(args)


def _export(args: argparse.Namespace) -> int:
    """Check the output and the optional extra, then export and write the file; returns 0."""
    from ipclab.commands.options import UserError
    from ipclab.deepipcv2.export import (
        OPSET,
        check_output,
        export_checkpoint,
        input_names,
        read_metadata,
        require,
    )
    from ipclab.deepipcv2.network import DeepIPCv2Config

    if args.onnx.is_file() and not args.force:
        raise UserError(f"{args.onnx} exists; pass --force to replace it")
    check_output(args.onnx, overwrite=args.force)  # a bad path: one line, exit 2 (an OSError or ValueError)
    try:
        require("onnx")
        require("onnxruntime")
    except ModuleNotFoundError as exc:
        raise UserError(str(exc)) from exc
    out = export_checkpoint(args.checkpoint, args.onnx, overwrite=args.force)
    meta = read_metadata(out)
    config = meta["ipclab.deepipcv2.network"]
    names = ", ".join(input_names(DeepIPCv2Config.from_dict(config)))
    print(f"wrote {out} (opset {OPSET}, dynamic batch; {names} -> waypoints, steering, throttle; "
          f"{config['inputs']} {config['views']}, checkpoint sha256 {meta['ipclab.checkpoint_sha256'][:12]})")
    return 0
