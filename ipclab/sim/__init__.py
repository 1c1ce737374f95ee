"""A simulated campus that records DeepIPCv2 driving data (paper Section III-B, "Dataset").

The paper's data set is not public, so ipclab drives its own: a procedurally generated campus near the
paper's (Toyohashi, 34.70 N 137.41 E), a Velodyne HDL-32E, GNSS, a 9-axis IMU, wheel odometry, an expert and
three traffic conditions.

World and LiDAR:

- [ipclab.sim.world][]: [World][ipclab.sim.world.World] (roads, lanes, ground, static objects; ``train_val``
  and ``test`` areas), with [ipclab.sim.roads][] (lanes, intersections, [Route][ipclab.sim.roads.Route]),
  [ipclab.sim.scenery][] (ground painting and placement) and [ipclab.sim.geometry][] (labels, materials, 2.5-D
  primitives).
- [ipclab.sim.traffic][]: [Traffic][ipclab.sim.traffic.Traffic] by condition (noon dense, evening medium,
  night sparse), the actors of [ipclab.sim.actors][], and [path_obstacle][ipclab.sim.traffic.path_obstacle]
  for the expert.
- [ipclab.sim.lidar][]: [Lidar][ipclab.sim.lidar.Lidar], the HDL-32E cast per azimuth over the 2.5-D world.

Sensors, expert, stepping and recording: [ipclab.sim.sensors][], [ipclab.sim.expert][],
[ipclab.sim.env][], [ipclab.sim.presets][], [ipclab.sim.record][]; recovery data (the recorder
perturbs what the vehicle executes, the expert's correction is the label): [ipclab.sim.recovery][]; staged
encounters along a route for the online test: [ipclab.sim.situations][].
"""

from ipclab.sim.lidar import HDL32E_ELEVATIONS_DEG, Lidar, LidarConfig, LidarScan
from ipclab.sim.roads import Route
from ipclab.sim.traffic import DENSITY, Traffic, path_obstacle
from ipclab.sim.world import AREAS, World, WorldConfig

__all__ = ["AREAS", "DENSITY", "HDL32E_ELEVATIONS_DEG", "Lidar", "LidarConfig", "LidarScan", "Route",
           "Traffic", "World", "WorldConfig", "path_obstacle"]
