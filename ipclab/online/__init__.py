"""The online test of the paper (Section IV, Table 5): a driver in closed loop on the simulated campus, a
safety driver beside it (notebook 09).

- [ipclab.online.safety][]: the safety driver's rule, when it takes over and hands back;
- [ipclab.online.drivers][]: the protocol every driver follows, the expert and the GNSS route follower (the
  learned drivers live with their networks: [DeepIPCv2Driver][ipclab.deepipcv2.policy.DeepIPCv2Driver],
  [BaselineDriver][ipclab.baselines.driver.BaselineDriver]);
- [ipclab.online.routes][]: the six test routes and their staged situations;
- [ipclab.online.drive][]: one closed-loop drive and its numbers;
- [ipclab.online.spec][]: which driver a test drives, in words a manifest can hold;
- [ipclab.online.campaign][]: every route, condition and run, resumable, with the Table 5 analogue;
- [ipclab.online.tables][] and [ipclab.online.figures][]: the table, trajectories over the map, an
  animation;
- [ipclab.online.report][]: Table 5's drivers side by side, for ``ipclab reproduce --online``;
- [ipclab.online.steering][]: Algorithm 1's steering loop measured on drives (the waypoints' response,
  the vehicle's, the blend's switching; notebook 12).
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "run_online": "campaign",
    "drive_route": "drive",
    "ExpertDriver": "drivers", "RouteFollower": "drivers", "ScriptedDriver": "drivers",
    "figure_route": "figures",
    "online_study": "report",
    "drive_seed": "routes", "ONLINE_AREAS": "routes", "online_routes": "routes",
    "SafetyDriver": "safety", "SafetyRule": "safety",
    "DriverSpec": "spec", "load_driver": "spec",
    "aim_angles": "steering", "branch_statistics": "steering", "waypoint_response": "steering",
    "waypoint_noise": "steering", "WaypointNoise": "steering", "yaw_response": "steering",
    "table5_markdown": "tables",
})
