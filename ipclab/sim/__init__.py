"""A simulated campus that records DeepIPCv2 driving data (paper Section III-B, "Dataset"; notebook 05).

The paper's data set is not public, so ipclab drives its own: a procedurally generated campus near the
paper's (Toyohashi, 34.70 N 137.41 E), a Velodyne HDL-32E, GNSS, a 9-axis IMU, wheel odometry, an expert and
three traffic conditions.

World and LiDAR:

- [ipclab.sim.world][]: [World][ipclab.sim.world.World] (roads, lanes, ground, static objects; ``train_val``
  and ``test`` areas), with [ipclab.sim.roads][] (lanes, intersections, [Route][ipclab.sim.roads.Route]),
  [ipclab.sim.scenery][] (ground painting and placement) and [ipclab.sim.geometry][] (labels, materials, 2.5-D
  primitives).
- [ipclab.sim.traffic][]: [Traffic][ipclab.sim.traffic.Traffic] by condition ([ipclab.sim.density][]: noon
  dense, evening medium, night sparse), the actors of [ipclab.sim.actors][], and
  [path_obstacle][ipclab.sim.traffic.path_obstacle] for the expert.
- [ipclab.sim.lidar][]: [Lidar][ipclab.sim.lidar.Lidar], the HDL-32E cast per azimuth over the 2.5-D world;
  [ipclab.sim.camera][] and [ipclab.sim.camera_light][]: the front camera, for the camera-LiDAR baselines.

Sensors, expert, stepping and recording: [ipclab.sim.sensors][], [ipclab.sim.expert][],
[ipclab.sim.env][] (``reset``, ``step`` and the expert's rollout), [ipclab.sim.presets][],
[ipclab.sim.recording][] and [ipclab.sim.record][]; recovery data (the recorder perturbs what the vehicle
executes, the expert's correction is the label): [ipclab.sim.recovery][], and what its waypoint labels
show against the expert's intended path: [ipclab.sim.intended][]; staged encounters along a route
for the online test: [ipclab.sim.situations][]; the bundled test split's windows: [ipclab.sim.windows][] and
[ipclab.sim.cut][].
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "Camera": "camera",
    "luma": "camera_light",
    "DENSITY": "density",
    "CampusEnv": "env", "expert_rollout": "env",
    "intended_waypoints": "intended", "label_gap": "intended", "LabelGap": "intended",
    "Lidar": "lidar", "LidarConfig": "lidar", "LidarScan": "lidar",
    "get_preset": "presets", "SIM_PRESETS": "presets",
    "plan_recordings": "record", "simulate": "record",
    "Route": "roads",
    "world_to_odometry": "sensors",
    "top_view": "topview",
    "path_obstacle": "traffic", "Traffic": "traffic",
    "AREAS": "world", "World": "world", "WorldConfig": "world",
})
