"""What every run config of ipclab shares: the plain-mapping round trip a checkpoint stores, and the seed
range."""

from __future__ import annotations

import dataclasses
from typing import Any, TypeVar

T = TypeVar("T", bound="PlainConfig")

SEED_LIMIT = 2**63  # seeds are integers 0 .. 2**63 - 1, the range every ipclab stage and command accepts


def is_seed(value: Any) -> bool:
    """Whether ``value`` is a seed every ipclab stage accepts: an integer (not a bool) 0 .. 2**63 - 1."""
    return isinstance(value, int) and not isinstance(value, bool) and 0 <= value < SEED_LIMIT


class PlainConfig:
    """Mixin for a dataclass of plain values: ``to_dict`` and a ``from_dict`` that refuses unknown keys."""

    def to_dict(self) -> dict[str, Any]:
        """Every field as a plain mapping (``dataclasses.asdict``)."""
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls: type[T], data: dict[str, Any]) -> T:
        """The config ``data`` describes; a key that is no field raises a ValueError naming the fields."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ValueError(f"unknown {cls.__name__} keys {unknown}; expected some of {sorted(names)}")
        return cls(**data)
