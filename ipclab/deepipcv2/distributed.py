"""Training on several processes with PyTorch's DistributedDataParallel, as ``torchrun`` launches it.

``torchrun --nproc_per_node N -m ipclab.cli train ...`` (or ``torchrun --nproc_per_node N $(which ipclab)
train ...``) starts N copies of ``ipclab train``; each reads its rank from the environment torchrun sets
(``RANK``, ``WORLD_SIZE``, ``LOCAL_RANK``, ``MASTER_ADDR``, ``MASTER_PORT``), and
[ipclab.deepipcv2.training.train][] then trains one model across them:

- The backend is NCCL on CUDA and gloo on the CPU. With ``--device cuda`` each process takes the GPU of its
  ``LOCAL_RANK``.
- ``--batch-size`` stays the *global* batch, the paper's 10 by default: each of the N processes takes
  ``batch_size / N`` samples of every batch, so a run on N processes sees the same batches, in the same
  order, as a run on one ([shard_indices][ipclab.deepipcv2.distributed.shard_indices]). ``batch_size`` must be
  a multiple of N.
- DistributedDataParallel averages the gradients. MGN's per-task gradients at the shared layer and the task
  losses are averaged across processes too, the weight update is done once, on rank 0, and broadcast, so
  every process keeps the same loss weights ([ipclab.deepipcv2.mgn.MGN][]).
- Training and validation losses are summed across processes before they are logged; the schedule and early
  stopping therefore decide the same on every rank.
- Rank 0 alone builds the projection caches (the others wait, then read them), shows progress and writes
  ``last.pt``, ``best.pt`` and ``log.csv``; ``--resume`` works as on one process.

What differs from one process: BatchNorm normalises each process's share of the batch (``batch_size / N``
samples), not the whole batch, so losses agree with a one-process run of the same global batch only
approximately (the test launches two gloo processes and states the tolerance).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass

import torch
import torch.distributed as dist
from torch.utils.data import DataLoader, DistributedSampler

ENV_VARS = ("RANK", "WORLD_SIZE", "LOCAL_RANK")  # set by torchrun for every process it starts


@dataclass(frozen=True)
class DistContext:
    """Where this process stands in a run: its rank, the number of processes and its rank on this node."""

    rank: int = 0
    world_size: int = 1
    local_rank: int = 0

    @property
    def enabled(self) -> bool:
        """True when the run has more than one process."""
        return self.world_size > 1

    @property
    def is_main(self) -> bool:
        """True on rank 0, the process that writes files and shows progress."""
        return self.rank == 0


def context_from_env(env: Mapping[str, str] | None = None) -> DistContext:
    """The [DistContext][ipclab.deepipcv2.distributed.DistContext] torchrun's environment variables describe.

    Parameters
    ----------
    env : mapping, optional
        The environment (``os.environ`` when None). Without ``WORLD_SIZE`` the run is one process.

    Raises
    ------
    ValueError
        If the variables are not integers, or the ranks do not fit the world size.
    """
    env = os.environ if env is None else env
    if "WORLD_SIZE" not in env:
        return DistContext()
    values = {}
    for name in ENV_VARS:
        raw = env.get(name, "0")
        try:
            values[name] = int(raw)
        except ValueError:
            raise ValueError(f"environment variable {name} must be an integer (as torchrun sets it), "
                             f"got {raw!r}") from None
    rank, world, local = values["RANK"], values["WORLD_SIZE"], values["LOCAL_RANK"]
    if world < 1 or not 0 <= rank < world or not 0 <= local < world:
        raise ValueError(f"expected 0 <= RANK, LOCAL_RANK < WORLD_SIZE, got RANK={rank}, "
                         f"LOCAL_RANK={local}, WORLD_SIZE={world}")
    return DistContext(rank, world, local)


def process_device(ctx: DistContext, device: torch.device) -> torch.device:
    """The device of this process: ``cuda`` becomes the GPU of its ``LOCAL_RANK`` in a multi-process run.

    Raises
    ------
    ValueError
        If a multi-process run names one GPU (``cuda:N``) or there are fewer GPUs than local ranks.
    """
    if not ctx.enabled or device.type != "cuda":
        return device
    if device.index is not None:
        raise ValueError(f"under torchrun give --device cuda (each process takes the GPU of its LOCAL_RANK), "
                         f"got {device}")
    if ctx.local_rank >= torch.cuda.device_count():
        raise ValueError(f"LOCAL_RANK {ctx.local_rank} needs GPU {ctx.local_rank}, but this node has "
                         f"{torch.cuda.device_count()}")
    return torch.device("cuda", ctx.local_rank)


def start(ctx: DistContext, device: torch.device) -> bool:
    """Join the process group (NCCL on CUDA, gloo on the CPU); returns True if this call created it."""
    if not ctx.enabled or dist.is_initialized():
        return False
    if device.type == "cuda":
        torch.cuda.set_device(device)
    dist.init_process_group("nccl" if device.type == "cuda" else "gloo", rank=ctx.rank,
                            world_size=ctx.world_size)
    return True


def stop(created: bool) -> None:
    """Leave the process group if [start][ipclab.deepipcv2.distributed.start] created it."""
    if created and dist.is_initialized():
        dist.destroy_process_group()


def barrier(ctx: DistContext) -> None:
    """Wait for every process (a no-op on one process)."""
    if ctx.enabled:
        dist.barrier()


def per_process_batch(batch_size: int, ctx: DistContext) -> int:
    """``batch_size / world_size``: each process's share of the global batch.

    Raises
    ------
    ValueError
        If the global batch is not a multiple of the number of processes.
    """
    if batch_size % ctx.world_size:
        raise ValueError(f"batch_size {batch_size} must be a multiple of the {ctx.world_size} processes "
                         "(it is the global batch, split evenly across them)")
    return batch_size // ctx.world_size


def epoch_order(n: int, generator_seed: int) -> list[int]:
    """The order in which a one-process run visits ``n`` samples in an epoch: that of a shuffling
    ``DataLoader`` seeded with ``generator_seed`` (what ``ipclab train`` uses), over the indices."""
    generator = torch.Generator().manual_seed(generator_seed)
    loader = DataLoader(range(n), batch_size=max(n, 1), shuffle=True, generator=generator)
    return [int(i) for batch in loader for i in batch]


def shard_indices(order: list[int], batch_size: int, ctx: DistContext) -> list[int]:
    """The samples of this process, in order: its share of every global batch of ``order``.

    A ``DistributedSampler`` (no shuffling of its own) over the epoch's order gives rank r the samples
    ``order[r], order[r + N], ...``; batches of ``batch_size / N`` of them then make up, across the N
    processes, exactly the global batches ``order[k B : (k + 1) B]`` of a one-process run. When the length
    is not a multiple of N the sampler repeats the first samples to even the shares, as torch does.

    Parameters
    ----------
    order : list of int
        The epoch's order of sample indices ([epoch_order][ipclab.deepipcv2.distributed.epoch_order]).
    batch_size : int
        The global batch.
    ctx : DistContext
    """
    per_process_batch(batch_size, ctx)
    sampler = DistributedSampler(range(len(order)), num_replicas=ctx.world_size, rank=ctx.rank,
                                 shuffle=False, drop_last=False)
    return [order[i] for i in sampler]


def all_reduce_sum(values: torch.Tensor, ctx: DistContext) -> torch.Tensor:
    """The element-wise sum of ``values`` over all processes (``values`` itself on one process)."""
    if ctx.enabled:
        values = values.clone()
        dist.all_reduce(values, op=dist.ReduceOp.SUM)
    return values


def broadcast_buffers(module: torch.nn.Module, ctx: DistContext) -> None:
    """Give every process rank 0's buffers of ``module`` (BatchNorm running statistics), in place."""
    if ctx.enabled:
        for buffer in module.buffers():
            dist.broadcast(buffer, src=0)
