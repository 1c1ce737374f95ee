"""The online test's routes: six per condition on the test area, as long as the paper's, with situations.

The paper drives "six different routes" three times under each condition (Section IV). Its test split holds
29,123 frames over 54 recordings at 4 Hz and 1.25 m/s, about 170 m a route; ipclab's routes are that long
(the ``paper`` preset's ``test_route_length``), on the simulator's test area
(the campus the networks never trained on). [`online_routes`][ipclab.online.routes.online_routes] draws
candidates and keeps a set whose turns at intersections are balanced between left and right
([`make_balanced_routes`][ipclab.sim.world.World.make_balanced_routes]), then gives each route its staged
situations ([`ipclab.sim.situations`][ipclab.sim.situations]): a stopped truck narrowing the path, a parked
car and a pedestrian crossing. Everything is fixed by the seed.

The same routes, drawn the same way, exist on the online-validation area (``online_val``, other roads and
scenery, its own seeds: [`ONLINE_AREAS`][ipclab.online.routes.ONLINE_AREAS]): every selection (an epoch, a
gain set, a threshold) drives there, and the test area only gives the final figures.

A drive is seeded by [`drive_seed`][ipclab.online.routes.drive_seed] from (seed, route, condition, run) alone,
so a drive does not depend on which others ran before it, and every driver meets the same traffic at the start
of the same drive.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ipclab.dataset.layout import TRAIN_CONDITIONS
from ipclab.sim.presets import SIM_PRESETS
from ipclab.sim.roads import Route
from ipclab.sim.situations import Situation, draw_situations
from ipclab.sim.world import World

ONLINE_CONDITIONS = TRAIN_CONDITIONS  # noon, evening, night (the paper's three)
ROUTES = 6  # routes per condition (the paper's six)
RUNS = 3  # runs of each route per condition (the paper's three)
ROUTE_LENGTH = SIM_PRESETS["paper"].test_route_length  # [m] ~162 m: the paper's test recordings' length
ONLINE_AREAS = {"test": 1000, "online_val": 5000}
"""The areas an online test drives, each with the offset added to the seed for its routes.

``"test"`` gives the final figures; its routes differ from those ``ipclab simulate`` records with the same
seed. ``"online_val"`` is a world area of its own (other streets, other seeds) on which every closed-loop
selection is made: an epoch, a gain, a blend setting.
"""
CANDIDATES = 8  # candidate routes drawn per route wanted (ipclab.sim.world.World.make_balanced_routes)


@dataclass(frozen=True)
class OnlineRoute:
    """A route of the online test.

    Attributes
    ----------
    index : int
        Position in the test (0 .. 5).
    route : Route
        Lane-centre path of the test area, named ``route00`` .. ``route05``.
    situations : tuple of Situation
    """

    index: int
    route: Route
    situations: tuple[Situation, ...]

    @property
    def name(self) -> str:
        return self.route.name

    def turns(self) -> dict[str, int]:
        """Intersection crossings by kind: straight, left, right."""
        kinds = [t for _, t in self.route.turns]
        return {k: kinds.count(k) for k in ("straight", "left", "right")}

    def describe(self) -> dict:
        """A plain mapping for reports: name, length, turns, situations."""
        return {"route": self.name, "length_m": round(self.route.length, 1), "turns": self.turns(),
                "situations": [s.to_dict() for s in self.situations]}


def online_routes(seed: int = 0, count: int = ROUTES, length: float = ROUTE_LENGTH,
                  world_seed: int = 0, area: str = "test") -> list[OnlineRoute]:
    """The online test's routes on the test area, or on the online-validation area (module docstring).

    Parameters
    ----------
    seed : int
        Draws the routes and their situations.
    count : int
        Routes (6 in the paper).
    length : float
        Route length [m].
    world_seed : int
        The area's world (0, as ``ipclab simulate`` records by default).
    area : str
        ``"test"`` (the final figures) or ``"online_val"`` (every selection): a key of ``ONLINE_AREAS``.

    Returns
    -------
    list of OnlineRoute
        Named ``route00`` ... in order.
    """
    if not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    if not isinstance(count, (int, np.integer)) or count < 1:
        raise ValueError(f"count must be an integer >= 1, got {count!r}")
    if not length > 0:
        raise ValueError(f"length must be > 0 m, got {length}")
    if area not in ONLINE_AREAS:
        raise ValueError(f"area must be one of {tuple(ONLINE_AREAS)}, got {area!r}")
    world = World.generate(area, world_seed)
    balanced = world.make_balanced_routes(count, length, seed=int(seed) + ONLINE_AREAS[area],
                                          candidates=CANDIDATES)
    out = []
    for i, route in enumerate(balanced):
        rng = np.random.default_rng([int(seed), i, 4242])
        out.append(OnlineRoute(i, route, draw_situations(route, rng)))
    return out


def drive_seed(seed: int, route: int, condition: str, run: int) -> np.random.SeedSequence:
    """The seed of one drive: route index, condition (noon/evening/night) and run (0, 1, 2)."""
    return np.random.SeedSequence(int(seed), spawn_key=(int(route), ONLINE_CONDITIONS.index(condition),
                                                        int(run)))
