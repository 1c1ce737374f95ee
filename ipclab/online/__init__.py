"""The online test of the paper (Section IV, Table 5): a model drives the simulated campus in closed loop.

- [`ipclab.online.safety`][ipclab.online.safety]: the safety driver's rule, when it takes over and hands back.
- [`ipclab.online.drivers`][ipclab.online.drivers]: who drives (a DeepIPCv2 checkpoint, the expert, a GNSS
  route follower).
- [`ipclab.online.routes`][ipclab.online.routes]: the six test routes and their staged situations.
- [`ipclab.online.drive`][ipclab.online.drive]: one closed-loop drive and its numbers.
- [`ipclab.online.campaign`][ipclab.online.campaign]: every route, condition and run, resumable, with the
  Table 5 analogue.
- [`ipclab.online.figures`][ipclab.online.figures]: trajectories over the map and an animation of a drive.
"""
