"""A run's exports (``measured.nc``, ``frf.nc``, ``model.json``) from a process forked before the run.

The exports read back the run's records (:func:`virtualrig.output.export.write_record_exports`), so the process
that writes them need not share the run's memory: it can be forked at the start of ``virtualrig run``, before
the simulation's own imports, and import xarray, pandas and the netCDF engine (about a second) on the core that
is idle while the command starts up.  It then waits, held, until the records are written
(:class:`virtualrig.cores.Beside`, ``held``), and writes the exports while the run identifies its damping
(issue 13).  This module imports nothing heavy itself, so that the command line can fork it first.
"""

from __future__ import annotations

from pathlib import Path

from virtualrig.cores import Beside


def exports_beside(fork: bool | None = None) -> Beside:
    """The held side process of a run's exports: enter it (it forks and imports), release it with the run folder
    once the records are written, wait for it before the folder's manifest.  ``fork``: as :class:`Beside`'s
    (None: where the platform can)."""
    options = {} if fork is None else {"fork": fork}
    return Beside(_write, prepare=_prepare, held=True, **options)


def _prepare() -> None:
    from virtualrig.output.export import export_imports

    export_imports()


def _write(folder: Path) -> None:
    from virtualrig.output.export import write_record_exports

    write_record_exports(folder)
