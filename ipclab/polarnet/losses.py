"""PolarNet's training loss: cross-entropy plus the Lovasz-softmax loss, as the released training script sums
them (PolarNet, Zhang et al., CVPR 2020, Sec. 4).

The Lovasz-softmax loss (Berman, Rannen Triki and Blaschko, CVPR 2018, Eq. 12) is a convex surrogate of
1 - IoU per class: for class c, sort the errors e_i = |[y_i = c] - p_i(c)| in decreasing order and weigh
them with the gradient of the Lovasz extension of the Jaccard loss,
g_i = J(i) - J(i - 1) with J(i) = 1 - |fg minus the first i| / |fg plus the non-fg among the first i|.
For hard (0/1) predictions the loss of class c is exactly 1 - IoU_c, which is what the tests check. It is
averaged over the classes present in the targets, and computed over the whole batch at once.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

IGNORE = -1  # target of voxels whose majority is unlabeled


def lovasz_grad(fg_sorted: torch.Tensor) -> torch.Tensor:
    """Gradient of the Lovasz extension of the Jaccard loss for foreground flags sorted by decreasing error,
    (P,) -> (P,)."""
    fg = fg_sorted.to(torch.float32)
    total = fg.sum()
    intersection = total - fg.cumsum(0)
    union = total + (1.0 - fg).cumsum(0)
    jaccard = 1.0 - intersection / union
    if len(fg) > 1:
        jaccard[1:] = jaccard[1:] - jaccard[:-1].clone()
    return jaccard


def lovasz_softmax(probabilities: torch.Tensor, targets: torch.Tensor, ignore: int = IGNORE) -> torch.Tensor:
    """Lovasz-softmax loss (Berman et al. 2018, Eq. 12) over the classes present in ``targets``.

    Parameters
    ----------
    probabilities : Tensor, shape (M, K)
        Class probabilities (softmax outputs) of M voxels.
    targets : Tensor, shape (M,), int64
        Class 0..K-1 of each voxel, or ``ignore``.

    Returns
    -------
    Tensor, scalar
        Mean over present classes of the sorted errors weighted by
        [lovasz_grad][ipclab.polarnet.losses.lovasz_grad]; 0 when no voxel has a target.
    """
    keep = targets != ignore
    probabilities, targets = probabilities[keep], targets[keep]
    if len(targets) == 0:
        return probabilities.sum() * 0.0
    losses = []
    for c in torch.unique(targets).tolist():
        fg = (targets == c).to(probabilities.dtype)
        errors = (fg - probabilities[:, c]).abs()
        errors_sorted, order = torch.sort(errors, descending=True)
        losses.append(torch.dot(errors_sorted, lovasz_grad(fg[order])))
    return torch.stack(losses).mean()


def segmentation_loss(logits: torch.Tensor, targets: torch.Tensor, lovasz: bool = True,
                      ignore: int = IGNORE) -> torch.Tensor:
    """Cross-entropy plus (optionally) Lovasz-softmax of voxel logits (M, K) against targets (M,)."""
    if not bool((targets != ignore).any()):
        return logits.sum() * 0.0
    loss = F.cross_entropy(logits, targets, ignore_index=ignore)
    if lovasz:
        loss = loss + lovasz_softmax(F.softmax(logits, dim=1), targets, ignore)
    return loss
