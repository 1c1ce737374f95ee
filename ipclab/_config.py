"""The plain-mapping round trip shared by ipclab's run configs (what a checkpoint stores of its run)."""

from __future__ import annotations

import dataclasses
from typing import Any, TypeVar

T = TypeVar("T", bound="PlainConfig")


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
