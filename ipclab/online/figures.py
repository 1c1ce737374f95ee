"""Pictures of the online test: driven trajectories over the campus map, and a drive as an animation.

- [`figure_route`][ipclab.online.figures.figure_route]: one route over the map
  ([`top_view`][ipclab.sim.topview.top_view]), with the lane centre, the expert's own drive, the
  tested driver's drives (one line per condition) in which the stretches the safety driver drove are red,
  every intervention marked where it began, and the staged situations.
- [`animate_drive`][ipclab.online.figures.animate_drive]: a drive frame by frame, the BEV the network saw with
  its predicted waypoints beside the trajectory so far (matplotlib.animation, written as a GIF with Pillow).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from ipclab._atomic import atomic_path
from ipclab.online.drive import DriveLog
from ipclab.perception.projection import ProjectionConfig, class_image
from ipclab.sim.actors import pose_on
from ipclab.sim.topview import top_view

ROUTE_FIGURE_DPI = 110  # [dots per inch] of the route figures
MAP_MARGIN = 12.0  # [m] around the route in the map crops
CONDITION_COLORS = {"noon": "#ff9f1c", "evening": "#8e44ad", "night": "#1f77b4"}
TAKEOVER_COLOR = "#e41a1c"  # the stretches the safety driver drove
EXPERT_COLOR = "#2ca02c"
SITUATION_MARKERS = {"stopped-truck": ("s", "truck"), "parked-car": ("D", "parked car"),
                     "crossing": ("^", "crossing")}
ANIMATION_FPS = 8  # [frames/s] of the GIF: with every 2nd frame of a 4 Hz drive, 4x real time
ANIMATION_STRIDE = 2  # drive frames per GIF frame


def _map(ax, world, route, margin: float = MAP_MARGIN) -> None:
    image, extent = top_view(world, 0.5)
    ax.imshow(image, extent=extent, origin="lower", interpolation="nearest")
    lo, hi = route.xy.min(axis=0) - margin, route.xy.max(axis=0) + margin
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.plot(*route.xy.T, color="white", lw=0.8, ls="--", label="lane centre")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")


def _drive_line(ax, log: DriveLog, color: str, label: str, events: list | None = None) -> None:
    ax.plot(*log.xy.T, color=color, lw=1.6, label=label)
    takeover = np.asarray(log.expert_drives, bool)
    if takeover.any():
        xy = np.where(takeover[:, None], log.xy, np.nan)
        ax.plot(*xy.T, color=TAKEOVER_COLOR, lw=2.6)
    for e in events or []:
        x, y = log.xy[e["start"]]
        ax.plot(x, y, "X", color=TAKEOVER_COLOR, mec="white", ms=9)
        ax.annotate(e["reason"], (x, y), xytext=(4, 4), textcoords="offset points", fontsize=7,
                    color="white", bbox={"fc": TAKEOVER_COLOR, "ec": "none", "pad": 1.0})


def figure_route(world, online_route, drives: dict[str, tuple[DriveLog, list]], path: str | Path,
                 expert: DriveLog | None = None, title: str = "") -> Path:
    """Draw one route's drives over the map (module docstring) and save it as a PNG.

    Parameters
    ----------
    world : ipclab.sim.world.World
    online_route : ipclab.online.routes.OnlineRoute
    drives : dict
        Label (e.g. ``"noon0"``) -> (DriveLog, intervention events as in ``DriveResult.events``).
    path : str or Path
    expert : DriveLog, optional
        The expert's drive of the same route.
    title : str

    Returns
    -------
    Path
    """
    route = online_route.route
    fig = Figure(figsize=(7.0, 7.0))
    ax = fig.add_subplot()
    _map(ax, world, route)
    if expert is not None:
        ax.plot(*expert.xy.T, color=EXPERT_COLOR, lw=1.2, label="expert")
    for label, (log, events) in drives.items():
        color = CONDITION_COLORS.get(label.rstrip("0123456789"), "#ffd000")
        _drive_line(ax, log, color, label, events)
    for sit in online_route.situations:
        marker, name = SITUATION_MARKERS[sit.kind]
        x, y, _ = pose_on(route.xy, route.s, sit.s)
        ax.plot(x, y, marker, color="black", mfc="yellow", ms=8, label=name)
    ax.plot(*route.xy[0], "o", color="white", mec="black", ms=8, label="start")
    ax.plot([], [], color=TAKEOVER_COLOR, lw=2.6, label="safety driver drives")
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), fontsize=7, loc="best", framealpha=0.85)
    ax.set_title(title or f"{route.name}: {route.length:.0f} m", fontsize=10)
    return _save(fig, Path(path))


def _save(fig: Figure, path: Path) -> Path:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=ROUTE_FIGURE_DPI, bbox_inches="tight", format="png")
    return path


def animate_drive(world, online_route, log: DriveLog, path: str | Path,
                  projection: ProjectionConfig | None = None, stride: int = ANIMATION_STRIDE,
                  fps: int = ANIMATION_FPS, title: str = "") -> Path:
    """Write a drive as a GIF: BEV input with predicted waypoints, and the trajectory on the map.

    Parameters
    ----------
    world : ipclab.sim.world.World
    online_route : ipclab.online.routes.OnlineRoute
    log : DriveLog
        A drive whose driver kept its BEV inputs (``DeepIPCv2Driver(..., keep_bev=True)``): one per driven
        frame.
    path : str or Path
        ``.gif`` file.
    projection : ProjectionConfig, optional
        The BEV's geometry (the paper's by default).
    stride : int
        Drive frames per animation frame.
    fps : int
        Animation frames per second.

    Returns
    -------
    Path
    """
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    if not log.bev:
        raise ValueError("the drive kept no BEV inputs: drive it with DeepIPCv2Driver(..., keep_bev=True)")
    p = projection or ProjectionConfig()
    route = online_route.route
    frames = list(range(0, len(log.bev), max(int(stride), 1)))
    fig = Figure(figsize=(9.0, 4.2))
    FigureCanvasAgg(fig)
    ax_bev, ax_map = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    extent = (-p.bev_x_max, p.bev_x_max, p.bev_y0, p.bev_y_max)
    image = ax_bev.imshow(class_image(log.bev[0], background=(24, 24, 24)), extent=extent,
                          interpolation="nearest")
    (wp_line,) = ax_bev.plot([], [], "s--", color="#ffd000", ms=4, lw=1.3, label="predicted waypoints")
    ax_bev.set_xlim(-10, 10)
    ax_bev.set_xlabel("x right [m]")
    ax_bev.set_ylabel("y forward [m]")
    ax_bev.legend(fontsize=7, loc="upper right")
    _map(ax_map, world, route)
    (trail,) = ax_map.plot([], [], color="#ff9f1c", lw=1.6)
    (taken,) = ax_map.plot([], [], color=TAKEOVER_COLOR, lw=2.6)
    (pose,) = ax_map.plot([], [], "o", color="white", mec="black", ms=6)
    heading = fig.suptitle("", fontsize=9)

    def draw(k: int):
        image.set_data(class_image(log.bev[k], background=(24, 24, 24)))
        wp = np.vstack([[0.0, 0.0], log.waypoints[k]])
        wp_line.set_data(wp[:, 0], wp[:, 1])
        trail.set_data(*log.xy[: k + 1].T)
        mask = np.asarray(log.expert_drives[: k + 1], bool)
        taken.set_data(*np.where(mask[:, None], log.xy[: k + 1], np.nan).T)
        pose.set_data([log.xy[k, 0]], [log.xy[k, 1]])
        who = "safety driver" if log.expert_drives[k] else "model"
        heading.set_text(f"{title} t = {k * 0.25:5.1f} s, {who} drives, steering {log.steering[k]:+.2f}, "
                         f"throttle {log.throttle[k]:.2f}")
        return image, wp_line, trail, taken, pose, heading

    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        anim.save(str(tmp), writer=PillowWriter(fps=fps), dpi=60)
    return path
