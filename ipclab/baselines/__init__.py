"""The DeepIPCv2 paper's camera-LiDAR baselines, TransFuser and late fusion (Prakash, Chitta and Geiger,
"Multi-Modal Fusion Transformer for End-to-End Autonomous Driving", CVPR 2021), in plain PyTorch, as the
DeepIPCv2 authors' code builds them: the paper's Table 2 counts, 66,233,922 (66.23M) and 32,644,482 (32.64M)
trainable parameters, are those of the ``paper`` presets exactly.

The modules, in the order they depend on each other:

- [ipclab.baselines.config][]: the sizes, ``paper`` and ``lite`` presets (no torch);
- [ipclab.baselines.resnet][]: ResNet-18 and ResNet-34 with torchvision's names;
- [ipclab.baselines.gpt][]: the fusion transformer;
- [ipclab.baselines.parts][]: the camera normalisation, the join MLP, the waypoint GRU, the input checks;
- [ipclab.baselines.transfuser][] and [ipclab.baselines.latefusion][]: the two networks;
- [ipclab.baselines.controller][]: the two PIDs that turn their waypoints into steering and throttle;
- [ipclab.baselines.dataset][] and [ipclab.baselines.train][]: their samples (camera frame, histogram, 4
  waypoints) and their training (``ipclab train --model transfuser|latefusion``);
- [ipclab.baselines.evaluate][]: their offline test (``ipclab evaluate``, Table 3's TransFuser rows of
  ``ipclab reproduce``);
- [ipclab.baselines.driver][]: a trained one driving in closed loop (``ipclab online --checkpoint``).

How far the time of day moves their waypoints, beside DeepIPCv2's, is [ipclab.study.light][]. Names load on
first use: ``import ipclab.baselines`` imports no torch.

Inputs, for both: the front camera frame resized to (B, 3, 128, 256), BGR, 0-255; the authors' 2-bin LiDAR
histogram (B, 2, 128, 256) ([HistogramConfig.authors][ipclab.perception.projection.HistogramConfig.authors]);
the wheel angular speeds (B, 2) [rad/s] (TransFuser only); the route points rp1, rp2 (B, 2) [m]. Output: 4
waypoints (B, 4, 2) in the ego frame, x right and y forward ([Conventions: frames][conventions-frames]).

```python
import torch
from ipclab.baselines import BaselineController, TransFuser, TransFuserConfig

model = TransFuser(TransFuserConfig.lite(), seed=0).eval()
image = torch.zeros(1, 3, 128, 256)  # BGR 0-255
lidar = torch.zeros(1, 2, 128, 256)
wheels, rp1, rp2 = torch.tensor([[4.0, 4.0]]), torch.tensor([[0.0, 4.0]]), torch.tensor([[0.0, 8.0]])
waypoints = model(image, lidar, wheels, rp1, rp2)[0].detach().numpy()  # (4, 2)
control = BaselineController().step(waypoints, wheels[0].numpy())
```

Names load on first use: ``import ipclab.baselines`` imports no torch.

The authors start the camera trunk from ImageNet weights; ipclab downloads none, so both trunks start from
random weights. The counts do not change; what does is that the camera branch must learn its features from
the driving data alone, which on a small data set favours the LiDAR branch.
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "BaselineConfig": "config", "LateFusionConfig": "config", "NORMALIZATIONS": "config",
    "TransFuserConfig": "config",
    "BaselineControl": "controller", "BaselineController": "controller",
    "BaselineDataset": "dataset",
    "BaselineDriver": "driver",
    "BaselineEvaluation": "evaluate", "evaluate_baseline": "evaluate",
    "evaluate_baseline_checkpoint": "evaluate",
    "FusionGPT": "gpt",
    "LateFusion": "latefusion",
    "normalize_image": "parts", "WaypointDecoder": "parts",
    "ResNet": "resnet", "resnet18": "resnet", "resnet34": "resnet",
    "BaselineTrainConfig": "train", "load_baseline_checkpoint": "train", "train_baseline": "train",
    "TransFuser": "transfuser",
})
