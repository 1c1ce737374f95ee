"""ipclab: learn and reproduce DeepIPCv2 (Natan and Miura, IEEE Access 2025) stage by stage.

One package per stage of the pipeline, in the order the notebooks teach it. ``import ipclab`` imports
nothing heavy; each package's face loads a name's module on first use (``from ipclab.perception import
project_views``).

| stage | package | notebook | paper |
|---|---|---|---|
| LiDAR scans and their 20 classes, the bird's-eye and front views, a hand-made street | `ipclab.perception` | 01 | Eq. 1-6 |
| GNSS to local metres, route points and driving commands, the GNSS receiver | `ipclab.route` | 02 | Eq. 10-12, Alg. 1 |
| Heading from a 9-axis IMU: the EKF, its adaptive form for an IMU it was not told about, the magnetometer residual, GNSS course, their evaluation | `ipclab.heading` | 03 | theta_ro of Eq. 12 |
| The WHILL C2 unicycle, both PID forms, Ziegler-Nichols (python-control), route tracking, Algorithm 1's steering loop identified and tuned | `ipclab.control` | 04, 12 | Sec. III-A, Alg. 1 |
| The published data layout, its checker, the training samples | `ipclab.dataset` | 05, 07 | Sec. III-B |
| A simulated campus that records that layout | `ipclab.sim` | 05 | Sec. III-B |
| The DeepIPCv2 network, MGN training, Algorithm 1's controller and the driver, offline metrics | `ipclab.deepipcv2` | 06, 07, 08 | Eq. 7-8, 13-15, Alg. 1 |
| The paper's offline study and its report | `ipclab.study` | 08 | Tables 1, 3, 4 |
| The online test: closed loop with a safety driver | `ipclab.online` | 09 | Table 5 |
| PolarNet, the segmenter in front of the network | `ipclab.polarnet` | 10 | Sec. III-A |
| The front camera's camera-LiDAR baselines, TransFuser and late fusion | `ipclab.baselines` | 11 | Tables 2, 3, 5 |

Under every stage: [ipclab.runs][] (a training run's folder, seeds and devices, shared by the three
trainers). Over them: the ``ipclab`` command ([ipclab.cli][], one module per subcommand in
``ipclab.commands``). The layers are checked by import-linter (``pyproject.toml``): a package imports only
from the stages below it.
"""

__version__ = "0.2.0"
