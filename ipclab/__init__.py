"""ipclab: learn and reproduce DeepIPCv2 (Natan and Miura, IEEE Access 2025) stage by stage.

Stages, one small module each (``import ipclab.<module>``; nothing heavy is imported here):

Perception
    [ipclab.io][] (PCD and SemanticKITTI files), [ipclab.classes][] (the 20 learning classes),
    [ipclab.projection_grid][] and [ipclab.projection][] (bird's-eye and front views, Eq. 1-6),
    [ipclab.scenes][] (a hand-made street for first experiments), ``ipclab.polarnet`` (the PolarNet
    segmenter the paper runs before the network).
Route and heading
    [ipclab.geodesy][] (GNSS to local metres, Eq. 10-12), [ipclab.geo][] (route points and commands,
    Algorithm 1), [ipclab.imu][], [ipclab.ekf][], [ipclab.heading_batch][] (heading theta_ro from a 9-axis
    IMU, optionally with GNSS course) and [ipclab.heading_drive][] (a simulated drive to test them on).
Vehicle and control
    [ipclab.whill][] and [ipclab.vehicle][] (WHILL C2 unicycle), [ipclab.pid][] (both PID forms, Algorithm
    1's PID branch), [ipclab.tuning][] and [ipclab.closed_loop][] (Ziegler-Nichols), [ipclab.drive][]
    (closed-loop drives along a route).
Data
    ``ipclab.sim`` (a simulated campus recording the published layout), [ipclab.layout][],
    [ipclab.check][], [ipclab.dataset][].
Learning and evaluation
    [ipclab.model_config][] and [ipclab.model][] (the network, Eq. 7), [ipclab.mgn][] (Eq. 8),
    [ipclab.train][] with [ipclab.train_config][] and [ipclab.checkpoint][], [ipclab.policy][] (Algorithm
    1's blending, the driving agent), [ipclab.metrics][] (Eq. 13-15), [ipclab.reproduce][] and
    [ipclab.report][] (the offline study, Tables 1, 3 and 4), ``ipclab.online`` (the online test, Table 5).
"""

__version__ = "0.1.0"
