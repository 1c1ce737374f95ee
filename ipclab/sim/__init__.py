"""A simulated campus that records DeepIPCv2 driving data (paper Section III-B, "Dataset").

The paper's data set is not public, so ipclab drives its own: a procedurally generated campus near the
paper's (Toyohashi, 34.70 N 137.41 E), a Velodyne HDL-32E, GNSS, a 9-axis IMU, wheel odometry, an expert and
three traffic conditions.

World and LiDAR:

- :mod:`ipclab.sim.world`: :class:`World` (roads, lanes, ground, static objects; ``train_val`` and
  ``test`` areas), with :mod:`ipclab.sim.roads` (lanes, intersections, :class:`Route`),
  :mod:`ipclab.sim.scenery` (ground painting and placement) and :mod:`ipclab.sim.geometry` (labels,
  materials, 2.5-D primitives).
- :mod:`ipclab.sim.traffic`: :class:`Traffic` by condition (noon dense, evening medium, night sparse), the
  actors of :mod:`ipclab.sim.actors`, and :func:`~ipclab.sim.traffic.path_obstacle` for the expert.
- :mod:`ipclab.sim.lidar`: :class:`Lidar`, the HDL-32E cast per azimuth over the 2.5-D world.

Sensors, expert, stepping and recording: :mod:`ipclab.sim.sensors`, :mod:`ipclab.sim.expert`,
:mod:`ipclab.sim.env`, :mod:`ipclab.sim.presets`, :mod:`ipclab.sim.record`; recovery data (the recorder
perturbs what the vehicle executes, the expert's correction is the label): :mod:`ipclab.sim.recovery`; staged
encounters along a route for the online test: :mod:`ipclab.sim.situations`.
"""

from ipclab.sim.lidar import HDL32E_ELEVATIONS_DEG, Lidar, LidarConfig, LidarScan
from ipclab.sim.roads import Route
from ipclab.sim.traffic import DENSITY, Traffic, path_obstacle
from ipclab.sim.world import AREAS, World, WorldConfig

__all__ = ["AREAS", "DENSITY", "HDL32E_ELEVATIONS_DEG", "Lidar", "LidarConfig", "LidarScan", "Route",
           "Traffic", "World", "WorldConfig", "path_obstacle"]
