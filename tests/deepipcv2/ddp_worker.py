"""Run under torchrun by tests/deepipcv2/test_distributed.py: ``ipclab.deepipcv2.training.train`` on this
process's share, then each rank saves what it ended with (weights, buffers, MGN loss weights, history) to
``<out>/rank<R>.pt``.

    python -m torch.distributed.run --standalone --nproc_per_node 2 tests/deepipcv2/ddp_worker.py \
        DATA OUT EPOCHS BATCH [resume]
"""

from __future__ import annotations

import sys
from pathlib import Path

import torch

from ipclab.deepipcv2.training import TrainConfig, Trainer, train


def main() -> None:
    data, out, epochs, batch = sys.argv[1], Path(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    resume = sys.argv[5:] == ["resume"]
    close = Trainer.close

    def save_then_close(self: Trainer) -> None:  # what every rank holds at the end of the run
        torch.save({"model": self.model.state_dict(), "loss_weights": self.mgn.weights,
                    "history": self.history, "world_size": self.ctx.world_size},
                   out / f"rank{self.ctx.rank}.pt")
        close(self)

    Trainer.close = save_then_close
    torch.set_num_threads(1)
    config = TrainConfig(preset="lite", max_epochs=epochs, batch_size=batch, seed=0)
    train(data, out, config, resume=resume, progress=False)


if __name__ == "__main__":
    main()
