"""``ipclab project``: draw the bird's-eye view and the front view of one scan (paper Eq. 1-6).

```text
ipclab project data_samples/scans/scan_000.pcd --out views.png
ipclab project velodyne/000000.bin --labels labels/000000.label --inputs seg --out views.png
```

Reads a PCD or SemanticKITTI ``.bin`` scan (and its ``.npy`` lidseg or ``.label`` labels: given with
``--labels``, otherwise found beside the scan by [ipclab.perception.scans.find_labels][]), projects it with
[ipclab.perception.projection][] and writes one PNG (atomically) with the class colours and the log depth of
both views.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import TYPE_CHECKING

from ipclab.commands.options import HOME_VALUES

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ipclab.perception import projection

# the projection configs by name: ProjectionConfig() and ProjectionConfig.reference() of
# ipclab.perception.projection (which loads numpy: imported when a scan is drawn)
PROJECTION_PRESETS = ("paper", "reference")
PNG_DPI = 150  # [dots per inch] of the written PNG
FIGURE_WIDTH = 10.0  # [inch]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``project`` subcommand to the ``ipclab`` parser."""
    parser = subparsers.add_parser(
        "project",
        help="draw the BEV and front-view projections of a LiDAR scan",
        description=__doc__.splitlines()[0].split(": ", 1)[1],
    )
    parser.add_argument("scan", type=Path, metavar="SCAN", help="a .pcd or SemanticKITTI .bin file")
    parser.add_argument(
        "--labels", type=Path, help=".npy lidseg classes or .label raw ids (default: found beside SCAN)"
    )
    parser.add_argument("--no-labels", action="store_true", help="ignore labels: every point is 'unlabeled'")
    parser.add_argument(
        "--inputs", choices=HOME_VALUES["ipclab.perception.projection:INPUT_SETS"], default="segdep",
        help="channel set (default segdep)"
    )
    parser.add_argument(
        "--preset", choices=PROJECTION_PRESETS, default="paper",
        help="BEV offset y0: paper 0 m, reference 1.25 m"
    )
    parser.add_argument("--out", type=Path, help="PNG to write (default: SCAN's name + _views.png, here)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Project the scan and write the picture; returns 0."""
    out = args.out or Path(f"{args.scan.stem}_views.png")
    if out.suffix.lower() != ".png":
        raise ValueError(f"--out must name a .png file, got {str(out)!r}")
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from ipclab._atomic import atomic_path
    from ipclab.perception import projection, scans

    labels = None if args.no_labels else (args.labels or scans.find_labels(args.scan))
    scan = scans.load_scan(args.scan, labels)
    config = projection.ProjectionConfig.reference() if args.preset == "reference" else \
        projection.ProjectionConfig()
    views = projection.project_views(scan.points, scan.classes, args.inputs, config)
    figure = render_views(views, args.inputs, config, title=f"{args.scan.name}: {len(scan.points)} points")
    with atomic_path(out) as tmp:
        FigureCanvasAgg(figure)
        figure.savefig(tmp, format="png", dpi=PNG_DPI)
    print(f"wrote {out} ({len(scan.points)} points, labels: {labels if labels else 'none'})")
    return 0


def render_views(
    views: projection.Views, inputs: str, config: projection.ProjectionConfig, title: str = ""
) -> Figure:
    """A figure of both views: class colours and/or log depth, axes in metres and degrees.

    Parameters
    ----------
    views : Views
        ``front`` (C, 64, 512) and ``bev`` (C, 128, 256) from [ipclab.perception.projection.project_views][].
    inputs : {"seg", "dep", "segdep"}
        The channel set of ``views``.
    config : ProjectionConfig
        Geometry used, for the axis extents.
    """
    import numpy as np
    from matplotlib.figure import Figure
    from matplotlib.patches import Patch

    from ipclab.perception import classes as learning_classes
    from ipclab.perception import projection

    show_seg, show_dep = inputs != "dep", inputs != "seg"
    panels = int(show_seg) + int(show_dep)
    bev_extent = (-config.bev_x_max, config.bev_x_max, config.bev_y0, config.bev_y_max)
    front_extent = tuple(
        math.degrees(a)
        for a in (config.front_azimuth_left, config.front_azimuth_right,
                  config.front_elevation_bottom, config.front_elevation_top)
    )  # fmt: skip
    figure = Figure(figsize=(FIGURE_WIDTH, 2.6 + 2.0 * panels), layout="constrained")
    grid = figure.add_gridspec(1 + panels, panels, height_ratios=[2.2] + [1.0] * panels)
    bev_axes = [figure.add_subplot(grid[0, k]) for k in range(panels)]
    front_axes = [figure.add_subplot(grid[1 + k, :]) for k in range(panels)]
    depth_norm = _depth_limits(views, show_dep)
    k = 0
    if show_seg:
        bev_axes[0].imshow(projection.class_image(views.bev), extent=bev_extent, interpolation="nearest")
        front_axes[0].imshow(projection.class_image(views.front), extent=front_extent, aspect="auto",
                             interpolation="nearest")  # fmt: skip
        bev_axes[0].set_title("BEV: classes (multi-hot, drawn by priority)")
        front_axes[0].set_title("front view: classes")
        present = np.flatnonzero(views.bev[:20].any(axis=(1, 2)) | views.front[:20].any(axis=(1, 2)))
        handles = [Patch(color=learning_classes.CLASS_COLORS[c] / 255,
                         label=learning_classes.CLASS_NAMES[c]) for c in present]
        figure.legend(handles=handles, loc="outside right upper", fontsize="small", title="class")
        k = 1
    if show_dep:
        for ax, tensor, extent, aspect in ((bev_axes[k], views.bev, bev_extent, "equal"),
                                           (front_axes[k], views.front, front_extent, "auto")):  # fmt: skip
            empty = ~tensor[:20].any(axis=0) if show_seg else tensor[-1] == 0  # log(1 m) is 0 too
            depth = np.ma.masked_array(tensor[-1], mask=empty)
            image = ax.imshow(depth, extent=extent, aspect=aspect, cmap="viridis", vmin=depth_norm[0],
                              vmax=depth_norm[1], interpolation="nearest")  # fmt: skip
            ax.set_facecolor("black")
        bev_axes[k].set_title("BEV: log depth of the nearest point")
        front_axes[k].set_title("front view: log depth")
        figure.colorbar(
            image, ax=[bev_axes[k], front_axes[k]], label="log(||p|| + 1e-6), ||p|| in m", shrink=0.8
        )
    for ax in bev_axes:
        ax.set_xlabel("x [m] (right)")
        ax.set_ylabel("y [m] (forward)")
    for ax in front_axes:
        ax.set_xlabel("azimuth [deg] (left +)")
        ax.set_ylabel("elevation [deg]")
    if title:
        figure.suptitle(title)
    return figure


def _depth_limits(views: projection.Views, show_dep: bool) -> tuple[float, float]:
    """Shared colour range of both depth channels (nonzero cells only)."""
    import numpy as np

    if not show_dep:
        return 0.0, 1.0
    values = np.concatenate([views.bev[-1][views.bev[-1] != 0], views.front[-1][views.front[-1] != 0]])
    return (float(values.min()), float(values.max())) if values.size else (0.0, 1.0)
