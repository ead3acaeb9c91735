"""The documented Python API: read descriptions, run a scenario, identify a run's damping.

Everything here is re-exported from :mod:`virtualrig`; the stages it calls stay importable on their own.
"""

from __future__ import annotations

import json
from pathlib import Path

from virtualrig.description.hull import Hull
from virtualrig.description.hull_file import load_hull as _load_hull_file
from virtualrig.description.scenario import Scenario, scenario_from_dict
from virtualrig.identify.data import RunData
from virtualrig.identify.data import load_run as _load_run
from virtualrig.identify.importer import import_test as _import_test
from virtualrig.identify.measured import FILE_NAME as MEASURED_FILE
from virtualrig.identify.measured import measured_tree, write_measured
from virtualrig.identify.model_file import FILE_NAME as MODEL_FILE
from virtualrig.identify.model_file import check_model_fits, read_model, write_model
from virtualrig.identify.pipeline import SURVEY_SHAPES, identify_run
from virtualrig.identify.pipeline import identify_folder as _identify_folder
from virtualrig.identify.pipeline import load_test as _load_test
from virtualrig.identify.survey_shapes import mass_normalised, survey_shape_model
from virtualrig.io import read_toml
from virtualrig.paths import hull_file, scenarios_dir, shipped_or_path
from virtualrig.rig.experiment import run_experiment
from virtualrig.rig.records import Experiment
from virtualrig.studies.program import open_recording, recorded, write_and_identify
from virtualrig.studies.program_file import merge
from virtualrig.version import VERSION as __version__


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
        progress=None, rrd: str | Path | None = None, spawn: bool = False, connect: str | None = None) -> Experiment:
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
    rrd, spawn, connect
        Record the run as it runs (rerun): to the file ``rrd``, to a viewer started here (``spawn``), to a viewer
        or server already running (``connect``: its url, HOST:PORT or port); with a viewer and no ``rrd`` the
        file is ``out/NAME.rrd``.  See the README's "Watching a run live".

    Returns
    -------
    Experiment
        Every phase's measured channels and truth, the survey's analysis and the models it ran on.
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    live = open_recording(scenario, None if out is None else Path(out), rrd=None if rrd is None else Path(rrd),
                          spawn=spawn, connect=connect)
    with recorded(live):
        exp = run_experiment(scenario, progress, observer=live)
        if out is not None:
            write_and_identify(exp, Path(out), identify=identify, recording=live)
        elif live is not None:
            live.finish(exp)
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


def identify_folder(folder: str | Path, shape_uncertainty: float | None = None, out: str | Path | None = None,
                    model: dict | str | Path | None = None) -> dict:
    """Identify the damping of a run folder or a measured-test folder by every SSC-306 method (no simulation).

    Parameters
    ----------
    folder
        A run folder (``virtualrig run``) or a measured-test folder (``measured.nc``, optional ``model.json``).
    shape_uncertainty
        The relative rms error of the model's mode shapes that every modal-filtered method's interval allows
        for (None: the test's stated one, else 0.03).
    out
        Write ``identification.json`` and the figures there and leave ``folder`` untouched; None: a run
        folder's ``results.json`` gains ``identification``, a measured-test folder ``identification.json``.
    model
        The test article's model in place of the folder's: a model dictionary, a model file, a scenario file, or
        ``"survey"`` for the survey's operating shapes (decay and FRF methods only: they are not
        mass-normalised).

    Returns
    -------
    dict
        Per mode, each method's ζ with its 95 % interval and, only where the folder holds the truth (a run), the
        error against it; the checks of section 3.6.5, eq. 2-28 and the distribution where they could run.
    """
    return _identify_folder(Path(folder), shape_uncertainty, out=out, model=_model(model))


def _model(model: dict | str | Path | None) -> dict | str | None:
    """A model argument as the pipeline takes it: a modal model, ``"survey"`` (the survey's operating shapes,
    :mod:`virtualrig.identify.survey_shapes`) or None."""
    if model is None or isinstance(model, dict):
        return model
    if str(model) == SURVEY_SHAPES:
        return SURVEY_SHAPES
    path = Path(model)
    return model_of(path) if path.suffix.lower() == ".toml" else read_model(path)


def load_test(folder: str | Path, model: dict | str | Path | None = None) -> RunData:
    """A run folder's or measured-test folder's data as identification sees it (no mujoco); ``model`` as in
    :func:`identify_folder`."""
    return _load_test(Path(folder), _model(model))[0]


def import_test(files: list[str | Path], layout: str | Path, model: dict | str | Path | None = None) -> RunData:
    """A measured test from UFF 58 or CSV files and a layout file (:mod:`virtualrig.identify.importer`), with
    the test article's model where one is given (a model dictionary, a model file or a scenario file)."""
    data = _import_test(files, layout)
    model = _model(model)
    if model == SURVEY_SHAPES:
        data.results["modal_model"] = survey_shape_model(data)
    elif model is not None:
        data.results["modal_model"] = model
        check_model_fits(data, "the model")
    return data


def identify_test(data: RunData, shape_uncertainty: float | None = None) -> dict:
    """Every SSC-306 method on a test already in memory (:func:`load_test`, :func:`import_test`); as
    :func:`identify_folder` returns, nothing written."""
    ident = identify_run(data, shape_uncertainty)
    ident.pop("_decay_traces")
    return ident


def measured_dataset(data: RunData):
    """The measured test as an :class:`xarray.DataTree`: channels with units, phases, test log; no truth, no model
    (the layout of :mod:`virtualrig.identify.measured`)."""
    return measured_tree(data)


def save_test(data: RunData, folder: str | Path) -> Path:
    """Write a test as a measured-test folder (``measured.nc``, and ``model.json`` where it has a model)."""
    folder = Path(folder)
    write_measured(data, folder / MEASURED_FILE)
    if mass_normalised(data):  # the survey's shapes are made again from the measured test when asked for
        write_model(data.modal_model, folder / MODEL_FILE, source=data.modal_model.get("source", "virtualrig"))
    return folder


def export(folder: str | Path, fmt: str, out: str | Path) -> list[Path]:
    """Export a run or measured-test folder as ``uff58``, ``netcdf`` or ``csv`` into ``out`` (no truth);
    returns the files written.  UFF and CSV come with the ``layout.toml`` that imports them back."""
    from virtualrig.output.export import export as _export

    folder = Path(folder)
    data = load_test(folder)
    data.results.pop("ground_truth", None)
    ident = data.results.get("identification")
    if ident is None and (folder / "identification.json").exists():
        ident = json.loads((folder / "identification.json").read_text(encoding="utf-8"))["identification"]
    return _export(data, fmt, Path(out), folder.resolve().name, ident)
