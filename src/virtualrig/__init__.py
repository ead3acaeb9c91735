"""virtualrig: a MuJoCo virtual test rig for the ship-hull damping experiments of SSC-306 (1981).

The data flow, one subpackage per stage, each importing only from the stages below it::

    description → physics → condition → model → excitation → rig → identify → output → studies

The Python API (loaded on first use, so ``import virtualrig`` stays light)::

    import virtualrig
    scenario = virtualrig.load_scenario("cort-model-air", {"sequence": {"dwell": {"modes": [1]}}})
    run = virtualrig.run(scenario, "out/quick")          # survey, dwell, decay; folder written and identified
    ident = virtualrig.identify_folder("out/quick")      # again, from the files alone
    data = virtualrig.load_run("out/quick")              # measured channels and model, no mujoco

Real test data (no simulation)::

    virtualrig.export("out/quick", "uff58", "out/quick-uff")            # UFF 58 + the layout that reads it
    test = virtualrig.import_test(["out/quick-uff/quick.uff"], "out/quick-uff/layout.toml",
                                  model="scenarios/cort-model-air.toml") # the test article's model, no run
    ident = virtualrig.identify_test(test)                               # every method, no truth
    tree = virtualrig.measured_dataset(test)                             # an xarray DataTree with units
    virtualrig.save_test(test, "out/my-test")                            # measured.nc + model.json

Every name is in :mod:`virtualrig.api`
(``virtualrig.identify`` is the identification subpackage, whose ``identify_run`` works on a loaded run);
errors derive from :class:`virtualrig.errors.VirtualrigError`.
"""

from __future__ import annotations

import os as _os

# The models' matrices are small (tens of DOF), so BLAS threads gain nothing, and OpenBLAS's idle threads spin
# on the core that a survey's second rollout thread or a side process needs: one BLAS thread unless the user
# chose otherwise.  Read when numpy loads, so it holds where virtualrig is imported first (the command line,
# programme and campaign workers).  Measured on the 2-core machine: the default run 35 s with OpenBLAS's own
# threads, 21 s with one.
_os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from virtualrig.version import VERSION as __version__  # noqa: E402

_API = {"export", "identify_folder", "identify_test", "import_test", "load_hull", "load_run", "load_scenario",
        "load_test", "measured_dataset", "model_of", "run", "save_test"}

__all__ = ["__version__", *sorted(_API)]


def __getattr__(name: str):
    if name in _API:
        from virtualrig import api

        return getattr(api, name)
    raise AttributeError(f"module 'virtualrig' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_API])
