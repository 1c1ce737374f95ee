"""A stage package's face: the names its notebooks and scripts use, loaded from their home modules on first
use.

Each stage package's ``__init__`` maps its public names to the module that defines them and hands the map to
[lazy_face][ipclab._lazy.lazy_face] (PEP 562): ``from ipclab.perception import project_views`` imports
``ipclab.perception.projection`` then, and nothing else, so ``import ipclab.deepipcv2`` costs no torch until a
name that needs it is asked for. A face defines nothing itself; ``tests/test_package.py`` checks that every
name it maps is defined in the module it names.
"""

from __future__ import annotations

from collections.abc import Callable
from importlib import import_module


def lazy_face(package: str, homes: dict[str, str]) -> tuple[Callable[[str], object], Callable[[], list[str]],
                                                             list[str]]:
    """The ``__getattr__``, ``__dir__`` and ``__all__`` of a package whose names load on first use.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    homes : dict
        Public name -> the submodule that defines it, relative to the package (``"projection"``).

    Returns
    -------
    (__getattr__, __dir__, __all__)
        Assign them at the package's top level.
    """
    def __getattr__(name: str) -> object:
        if name in homes:
            return getattr(import_module(f"{package}.{homes[name]}"), name)
        try:  # a submodule not imported yet: ``ipclab.perception.scans`` as an attribute
            return import_module(f"{package}.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"{package}.{name}":
                raise
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted(homes)

    return __getattr__, __dir__, sorted(homes)
