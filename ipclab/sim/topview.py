"""A north-up picture of the simulated campus: ground materials with the objects and road users on top.

[top_view][ipclab.sim.topview.top_view] paints every cell of a [World][ipclab.sim.world.World] with its
ground material's colour and then each object's footprint (lowest first, so crowns and roofs stay on top),
optionally the actors of a [Traffic][ipclab.sim.traffic.Traffic] too. Notebooks 05 and 09 and the online
test's figures ([ipclab.online.figures][]) plot it under routes and trajectories. It reads the world only;
stepping the vehicle through it is [ipclab.sim.env][].
"""

from __future__ import annotations

import numpy as np

from ipclab.sim.geometry import CYLINDER, MATERIAL_COLOR, Primitives
from ipclab.sim.world import World


def top_view(world: World, resolution: float = 0.5, traffic=None) -> tuple[np.ndarray, tuple]:
    """A north-up colour map of the campus: ground materials with every object's footprint painted on top.

    Parameters
    ----------
    world : World
    resolution : float
        Cell size [m].
    traffic : Traffic, optional
        Also paint the actors.

    Returns
    -------
    image : ndarray, shape (H, W, 3), uint8
        Row 0 is the south edge (plot with ``origin="lower"``).
    extent : (xmin, xmax, ymin, ymax)
        For ``plt.imshow(..., extent=extent)`` [m].
    """
    xmin, ymin, xmax, ymax = world.bounds
    xs = np.arange(xmin + resolution / 2, xmax, resolution)
    ys = np.arange(ymin + resolution / 2, ymax, resolution)
    gx, gy = np.meshgrid(xs, ys)
    image = MATERIAL_COLOR[world.ground_material(gx, gy)].copy()
    prims = world.static_primitives
    if traffic is not None:
        prims = Primitives.concat(prims, traffic.primitives())
    for k in np.argsort(prims.z1, kind="stable"):  # low objects first, crowns and roofs on top
        r = float(prims.radius[k])
        i0, i1 = np.searchsorted(xs, [prims.cx[k] - r, prims.cx[k] + r])
        j0, j1 = np.searchsorted(ys, [prims.cy[k] - r, prims.cy[k] + r])
        if i1 <= i0 or j1 <= j0:
            continue
        dx, dy = gx[j0:j1, i0:i1] - prims.cx[k], gy[j0:j1, i0:i1] - prims.cy[k]
        if prims.kind[k] == CYLINDER:
            inside = np.hypot(dx, dy) <= prims.hl[k]
        else:
            u, v = dx * prims.ux[k] + dy * prims.uy[k], dy * prims.ux[k] - dx * prims.uy[k]
            inside = (np.abs(u) <= max(prims.hl[k], resolution / 2)) & (np.abs(v) <= max(prims.hw[k],
                                                                                      resolution / 2))
        image[j0:j1, i0:i1][inside] = MATERIAL_COLOR[prims.material[k]]
    return image, (xmin, xmax, ymin, ymax)
