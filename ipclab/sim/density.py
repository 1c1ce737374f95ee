"""How much traffic each recording condition has: what sets the paper's noon, evening and night apart.

LiDAR does not care about light, so in the simulated campus the conditions of the paper's recordings (Section
III-B; its model did best at night, with the fewest road users) differ by traffic only.
[TrafficDensity][ipclab.sim.density.TrafficDensity] says how many cars, trucks, pedestrians and bicyclists
move per kilometre of road, and how full the zebra crossings, parking lots and bicycle racks are; ``DENSITY``
holds one per condition group: dense at noon, medium in the evening, sparse at night.

[ipclab.sim.traffic.Traffic][] places and moves the actors these numbers ask for.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class TrafficDensity:
    """Traffic of one condition. Per kilometre of road: cars, pedestrians, bicyclists; fractions: zebra
    crossings with a waiting pedestrian, parking stalls taken, rack places with a bicycle, trucks among
    cars."""

    cars_per_km: float
    pedestrians_per_km: float
    bicyclists_per_km: float
    crossing_fraction: float
    parking_occupancy: float
    bicycle_occupancy: float
    truck_fraction: float = 0.12


DENSITY = {
    "noon": TrafficDensity(6.0, 30.0, 8.0, 1.0, 0.85, 0.8),
    "evening": TrafficDensity(3.0, 14.0, 4.0, 0.6, 0.55, 0.5),
    "night": TrafficDensity(1.0, 4.0, 1.0, 0.25, 0.25, 0.2),
}
