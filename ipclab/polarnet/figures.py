"""Figures of PolarNet's grid and of its labels (used by notebook 10 and ``benchmarks/bench_polarnet.py``)."""

from __future__ import annotations

import numpy as np

from ipclab.perception.classes import CLASS_COLORS, CLASS_NAMES
from ipclab.polarnet.voxel import PolarGrid


def draw_polar_grid(ax, grid: PolarGrid, points: np.ndarray | None = None, rho_max: float = 12.0,
                    every: int = 1, colour: str = "0.6"):
    """Draw the (rho, phi) cell boundaries of ``grid`` out to ``rho_max`` in the sensor frame's x-y plane.

    Parameters
    ----------
    ax : matplotlib Axes
    grid : PolarGrid
    points : ndarray, shape (N, >=2), optional
        Sensor-frame points (x forward, y left) [m] drawn as dots; x is drawn upward, y to the left.
    rho_max : float
        [m] how far out the rings are drawn.
    every : int
        Draw every ``every``-th boundary (a full paper grid is too dense to see).
    colour : str
        Line colour.

    Returns
    -------
    matplotlib Axes
    """
    lo_rho, lo_phi = grid.rho_range[0], grid.phi_range[0]
    d_rho, d_phi = grid.cell_size[:2]
    phi = np.linspace(*grid.phi_range, 721)
    n_rings = int(np.floor((rho_max - lo_rho) / d_rho)) + 1
    for k in range(0, n_rings, every):
        r = lo_rho + k * d_rho
        ax.plot(-r * np.sin(phi), r * np.cos(phi), color=colour, lw=0.4)
    for k in range(0, grid.size[1], every):
        a = lo_phi + k * d_phi
        ax.plot([-lo_rho * np.sin(a), -rho_max * np.sin(a)], [lo_rho * np.cos(a), rho_max * np.cos(a)],
                color=colour, lw=0.4)
    if points is not None:
        ax.scatter(-points[:, 1], points[:, 0], s=1, c="k")
    ax.set_aspect("equal")
    ax.set_xlim(-rho_max, rho_max)
    ax.set_ylim(-rho_max, rho_max)
    _axis_labels(ax)
    return ax


def _axis_labels(ax) -> None:
    ax.set_xlabel("-y: to the right [m]")
    ax.set_ylabel("x: forward [m]")


def draw_labels(ax, points: np.ndarray, classes: np.ndarray, extent: float = 30.0, size: float = 0.5,
                title: str | None = None, centre: tuple[float, float] = (0.0, 0.0)):
    """Scatter sensor-frame points (x forward up, y left to the left) coloured by learning class.

    Parameters
    ----------
    ax : matplotlib Axes
    points : ndarray, shape (N, >=2)
    classes : ndarray, shape (N,), int 0..19
    extent : float
        [m] half width of the square drawn.
    size : float
        Marker size.
    title : str, optional
    centre : (x, y)
        [m] sensor-frame point at the centre of the square (the sensor by default).

    Returns
    -------
    matplotlib Axes
    """
    ax.scatter(-points[:, 1], points[:, 0], s=size, c=CLASS_COLORS[np.asarray(classes)] / 255.0, linewidths=0)
    ax.set_aspect("equal")
    ax.set_xlim(-centre[1] - extent, -centre[1] + extent)
    ax.set_ylim(centre[0] - extent, centre[0] + extent)
    ax.set_facecolor("black")
    _axis_labels(ax)
    if title:
        ax.set_title(title)
    return ax


def plot_confusion(confusion: np.ndarray, ax=None, ignored: tuple[int, ...] = (0,), title: str | None = None):
    """Draw a row-normalised confusion matrix (each true class sums to 1) of the classes that occur.

    Parameters
    ----------
    confusion : ndarray, shape (20, 20)
        Point counts, rows the true class ([confusion_matrix][ipclab.polarnet.evaluate.confusion_matrix]).
    ax : matplotlib Axes, optional
        A new figure when None.
    ignored : tuple of int
        Classes left out (rows and columns); unlabeled by default.
    title : str, optional

    Returns
    -------
    matplotlib Axes
    """
    import matplotlib.pyplot as plt

    conf = np.asarray(confusion, dtype=np.float64)
    present = [c for c in range(len(conf))
               if c not in ignored and (conf[c].sum() > 0 or conf[:, c].sum() > 0)]
    sub = conf[np.ix_(present, present)]
    with np.errstate(invalid="ignore", divide="ignore"):
        rows = np.nan_to_num(sub / sub.sum(axis=1, keepdims=True))
    if ax is None:
        _, ax = plt.subplots(figsize=(0.45 * len(present) + 2.5, 0.45 * len(present) + 1.5))
    image = ax.imshow(rows, cmap="Blues", vmin=0, vmax=1)
    names = [CLASS_NAMES[c] for c in present]
    ax.set_xticks(range(len(present)), names, rotation=90)
    ax.set_yticks(range(len(present)), names)
    for i in range(len(present)):
        for j in range(len(present)):
            if rows[i, j] >= 0.005:
                ax.text(j, i, f"{rows[i, j]:.2f}".lstrip("0"), ha="center", va="center", fontsize=6,
                        color="white" if rows[i, j] > 0.5 else "black")
    ax.set_xlabel("predicted")
    ax.set_ylabel("true")
    if title:
        ax.set_title(title)
    ax.figure.colorbar(image, ax=ax, fraction=0.046, pad=0.04, label="share of the true class")
    return ax
