"""ipclab: learn and reproduce DeepIPCv2 (Natan and Miura, IEEE Access 2025) stage by stage.

Stages, one small module each (``import ipclab.<module>``; nothing heavy is imported here):

Perception
    :mod:`ipclab.io` (PCD, SemanticKITTI files, the 20 learning classes), :mod:`ipclab.projection`
    (bird's-eye and front views, Eq. 1-6), :mod:`ipclab.scenes` (a hand-made street for first experiments).
Route and heading
    :mod:`ipclab.geo` (GNSS to local metres, Eq. 10-12; route points and commands, Algorithm 1),
    :mod:`ipclab.imu`, :mod:`ipclab.ekf`, :mod:`ipclab.heading_drive` (heading theta_ro from a 9-axis IMU).
Vehicle and control
    :mod:`ipclab.vehicle` (WHILL C2 unicycle), :mod:`ipclab.pid` (both PID forms, Algorithm 1's PID branch),
    :mod:`ipclab.tuning` (Ziegler-Nichols), :mod:`ipclab.drive` (closed-loop drives along a route).
Data
    :mod:`ipclab.sim` (a simulated campus recording the published layout), :mod:`ipclab.layout`,
    :mod:`ipclab.check`, :mod:`ipclab.dataset`.
Learning and evaluation
    :mod:`ipclab.model` (the network, Eq. 7), :mod:`ipclab.mgn` (Eq. 8), :mod:`ipclab.train`,
    :mod:`ipclab.policy` (Algorithm 1's blending, the driving agent), :mod:`ipclab.metrics` (Eq. 13-15),
    :mod:`ipclab.reproduce` and :mod:`ipclab.report` (the offline study, Tables 1, 3 and 4).
"""

__version__ = "0.1.0"
