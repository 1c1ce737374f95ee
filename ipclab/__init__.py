"""ipclab: learn and reproduce DeepIPCv2 (Natan and Miura, IEEE Access 2025) stage by stage.

Stages, one module each:

- :mod:`ipclab.geo`: GNSS to local metres (Eq. 10-12), route points, driving commands (Algorithm 1).
- :mod:`ipclab.projection`: LiDAR to bird's-eye view and front view (Eq. 1-6).
- :mod:`ipclab.io`: PCD and SemanticKITTI files, the 20 learning classes.
"""

__version__ = "0.1.0"
