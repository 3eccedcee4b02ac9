"""Lazy access to submodules and their names (keeps ``import geomech`` to numpy and the group)."""

from __future__ import annotations

import importlib


def submodule_getattr(package: str, namespace: dict, names: dict | None = None):
    """A module-level ``__getattr__`` that imports on first access, then caches in ``namespace``.

    Args:
        package: the package's ``__name__``.
        namespace: the package's ``globals()``.
        names: ``name -> submodule`` for names re-exported from a submodule
            (``{"KinematicSnake": "locomotion"}`` makes ``package.KinematicSnake`` import
            ``package.locomotion`` on first access); any other public name is tried as a
            submodule ``package.<name>``.
    """
    names = names or {}

    def __getattr__(name: str):
        if name in names:
            value = getattr(importlib.import_module(f".{names[name]}", package), name)
            namespace[name] = value
            return value
        if not name.startswith("_"):
            try:
                module = importlib.import_module(f".{name}", package)
            except ModuleNotFoundError as exc:
                if exc.name != f"{package}.{name}":
                    raise
            else:
                namespace[name] = module
                return module
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    return __getattr__
