"""Damping identification (SSC-306 sections 2.1.2 to 2.1.4, 3.4): pure Python, no mujoco.

Every method reads measured channels only (``timeseries.npz``) and the model's mode shapes as a test
engineer would have them from a finite-element model (``results.json``'s ``modal_model``), so it runs on
real test data written in the same format.  :func:`identify_run` applies every method to a run and scores
each against the ground truth when it is there; :func:`decay` analyses one free decay on its own.
"""

import importlib
import sys
import types

_HOMES = {"RunData": "data", "load_run": "data", "decay": "decay", "decaying_cosine_fit": "decay",
          "log_decrement": "decay", "Estimate": "methods", "descriptors": "methods", "half_power": "methods",
          "modal_filter": "methods", "identify_run": "pipeline"}
"""Where each name of :data:`__all__` lives: imported on first use (PEP 562), so that a process that needs
one light module (reading a run folder, say) does not import the whole of identification (scipy.optimize,
scipy.stats, matplotlib: about a second)."""

__all__ = sorted(_HOMES)


def __getattr__(name: str):
    if name not in _HOMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{_HOMES[name]}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


class _Package(types.ModuleType):
    """This package, with one rule added: importing a submodule binds it to its name on the package, and where
    a name of :data:`__all__` is also a submodule's (``decay``, the function in :mod:`.decay`), the function
    keeps the name, as it did when the package imported its names eagerly."""

    def __setattr__(self, name: str, value) -> None:
        if name in _HOMES and isinstance(value, types.ModuleType) and value.__name__ == f"{__name__}.{name}":
            value = getattr(value, name)
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
