"""The documented Python API: read descriptions, run a scenario, identify a run's damping.

Everything here is re-exported from :mod:`virtualrig`; the stages it calls stay importable on their own.
"""

from __future__ import annotations

from pathlib import Path

from virtualrig.description.hull import Hull
from virtualrig.description.hull_file import load_hull as _load_hull_file
from virtualrig.description.scenario import Scenario, scenario_from_dict
from virtualrig.errors import InputError
from virtualrig.identify.data import RunData
from virtualrig.identify.data import load_run as _load_run
from virtualrig.identify.pipeline import identify_folder as _identify_folder
from virtualrig.io import read_toml
from virtualrig.paths import hull_file, scenarios_dir
from virtualrig.rig.experiment import run_experiment
from virtualrig.rig.records import Experiment
from virtualrig.studies.program import write_and_identify
from virtualrig.studies.program_file import merge
from virtualrig.version import VERSION as __version__


def shipped_or_path(name_or_path: str | Path, folder: Path, what: str) -> Path:
    """A file: ``name_or_path`` itself where it is a TOML file or exists, else the shipped ``folder/NAME.toml``;
    an :class:`~virtualrig.errors.InputError` listing the shipped names where it is neither."""
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.exists():
        return path
    shipped = folder / f"{name_or_path}.toml"
    if shipped.exists():
        return shipped
    known = sorted(p.stem for p in folder.glob("*.toml"))
    raise InputError(f"{what} {str(name_or_path)!r}: must be a file or a shipped name ({', '.join(known)}), "
                     "found neither")


def load_hull(name_or_path: str | Path) -> Hull:
    """A hull description from a hull file, or a shipped hull by name (``"cort"``, ``"cort-model"``, …).

    Raises :class:`virtualrig.errors.InputError` naming the file and key of anything wrong.
    """
    return _load_hull_file(shipped_or_path(name_or_path, hull_file("x").parent, "hull"))


def load_scenario(name_or_path: str | Path, overrides: dict | None = None) -> Scenario:
    """A checked scenario from a scenario file, or a shipped scenario by name (``"cort-model-air"``, …).

    Parameters
    ----------
    name_or_path
        A scenario file (TOML, schema version 1) or the name of a shipped one.
    overrides
        Keys to change, as a nested dictionary merged into the file's document before it is checked
        (tables merge key by key, anything else replaces), e.g. ``{"sequence": {"dwell": {"modes": [1]}}}``.
        Values may carry units as in the file (``"12 s"``).
    """
    path = shipped_or_path(name_or_path, scenarios_dir(), "scenario")
    doc = read_toml(path, "scenario file")
    source = str(path) if not overrides else f"{path} (with overrides)"
    return scenario_from_dict(merge(doc, overrides or {}), source=source, base_dir=path.parent)


def run(scenario: Scenario | str | Path, out: str | Path | None = None, *, identify: bool = True,
        progress=None) -> Experiment:
    """Run a scenario's whole sequence (survey, dwells, decays) on the MuJoCo model.

    Parameters
    ----------
    scenario
        A :class:`~virtualrig.description.scenario.Scenario`, a scenario file or a shipped scenario's name.
    out
        Where to write the run folder (``results.json``, ``timeseries.npz``, ``truth.npz``, ``figures/``);
        None keeps the run in memory only.
    identify
        With ``out``: identify the damping from the written files (adds ``identification`` to
        ``results.json``).
    progress
        Optional ``progress(label, done_steps, total_steps)``.

    Returns
    -------
    Experiment
        Every phase's measured channels and truth, the survey's analysis and the models it ran on.
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    exp = run_experiment(scenario, progress)
    if out is not None:
        write_and_identify(exp, Path(out), identify=identify)
    return exp


def model_of(scenario: Scenario | str | Path) -> dict:
    """The test article's modal model as a run writes it to ``model.json`` (mass-normalised shapes at the
    stations, exciters and joints, on a grid, the mass and buoyancy distributions), built from a scenario
    without a simulation: the hull, its condition, exciters and instruments; each dwell mode's own model where
    the water is evaluated per mode.  What to give ``identify`` for a real test of a hull you have described."""
    from virtualrig.output.results import modal_model_dict
    from virtualrig.rig.dwell import prepare_mode_model
    from virtualrig.rig.experiment import setup_experiment

    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    exp = setup_experiment(scenario)
    if not scenario.rigid:
        for mode in scenario.sequence.dwell_modes:
            prepare_mode_model(exp, mode)
    return modal_model_dict(exp) | {"source": f"virtualrig {__version__} model of scenario {scenario.name} "
                                              f"({scenario.source}), no simulation"}


def load_run(folder: str | Path) -> RunData:
    """A run folder's measured data and model as identification sees them (no simulation, no mujoco)."""
    return _load_run(Path(folder))


def identify_folder(folder: str | Path, shape_uncertainty: float | None = None) -> dict:
    """Identify the damping of a saved run folder by every SSC-306 method (no simulation).

    ``shape_uncertainty`` is the relative rms error of the model's mode shapes that every modal-filtered
    method's interval allows for (None: the run's scenario's ``identification.shape_uncertainty``, else 0.03).

    Adds ``identification`` to the folder's ``results.json``, writes ``figures/damping.png`` and
    ``figures/decay_fits.png``, and returns the identification: per mode, each method's ζ with its 95 %
    interval, and where the folder holds the truth, the error against it.
    """
    return _identify_folder(Path(folder), shape_uncertainty)
