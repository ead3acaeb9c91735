"""The measured-test data set: what a real test records, as netCDF through xarray (format version 1).

A measured test holds the channels, the phases of the test as records, and the test log that says what each
phase was; nothing a simulation alone could know (no truth, no model).  The test article's model, where
there is one, is a separate file (:mod:`virtualrig.identify.model_file`).  The layout, one netCDF-4 file
(``measured.nc``), readable by any netCDF tool:

``/`` (root group)
    attributes ``format`` (``"virtualrig measured test"``), ``format_version`` (1), ``title``,
    ``sample_rate_hz``, ``survey_exciter`` (the exciter that drove the survey, -1: none),
    ``survey_exponential_window_per_s`` (the exponential window σ, 1/s, the FRFs are computed under; it adds
    σ/ω to every pole's ζ and the FRF methods take it away again), ``survey_f_start_hz`` and
    ``survey_f_stop_hz`` (the band the survey swept, where known), optionally
    ``identification_shape_uncertainty`` (the relative rms error of the model's shapes the analyst states);
    the channel table on dimension ``channel`` (the channels' names): ``channel_kind`` (``acceleration``,
    ``displacement``, ``bending_moment``, ``force``, ``stroke``), ``channel_units``, ``channel_x_m`` (station
    along the hull from the aft end, m), ``channel_direction`` (``vertical, up +``; bending moments
    ``sagging +``), ``channel_node`` (a node number for UFF: the station's or exciter's, 1-based);
    the phase table on dimension ``phase`` (the phases' names): ``phase_kind`` (``survey``, ``dwell``,
    ``decay``, ``rigid_decay``), ``phase_mode`` (flexible mode: 1 = 2-node; 0: none), ``phase_label``
    (``heave``, ``pitch`` for rigid-body decays), ``phase_start_s`` (in the test's clock) and
    ``phase_duration_s``, and where they apply (a fill value elsewhere): ``drive_frequency_hz`` (the dwell's
    drive, the frequency a decay was released at), ``survey_peak_hz`` (the survey's peak of the dwell's
    mode), ``tuned_frequency_hz`` (the resonance the dwell was tuned to), ``record_start_s`` and
    ``record_stop_s`` (the dwell's steady-state record, in the phase's own time).
``/phases/NAME`` (one group per phase)
    coordinate ``time`` (s, from the phase's start) and one variable per channel, with ``units``,
    ``long_name``, ``kind`` and ``x_m`` attributes.

Channel names carry their kind as a prefix (``acc_``, ``disp_``, ``bm_``, ``force_``, ``stroke_``); an
exciter's ``force_K`` and ``stroke_K`` are exciter K of the model's ``exciters_m``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from virtualrig.errors import InputError
from virtualrig.identify.data import RunData
from virtualrig.io import NETCDF_ENGINE, stops_held, write_file_atomic

FORMAT = "virtualrig measured test"
FORMAT_VERSION = 1
FILE_NAME = "measured.nc"
"""The measured test's file in a run folder or a measured-test folder."""
KINDS = {"acc_": "acceleration", "disp_": "displacement", "bm_": "bending_moment", "force_": "force",
         "stroke_": "stroke"}
"""Channel-name prefix → channel kind."""
PHASE_KINDS = ("survey", "dwell", "decay", "rigid_decay")
FILL = 9.969209968386869e36
"""netCDF's default fill value for doubles: a phase-table entry that does not apply to the phase."""
_PHASE_FLOATS = ("drive_frequency_hz", "survey_peak_hz", "tuned_frequency_hz", "record_start_s", "record_stop_s")


def channel_kind(name: str) -> str:
    """The kind of a channel from its name's prefix; an InputError for a name without a known prefix."""
    for prefix, kind in KINDS.items():
        if name.startswith(prefix):
            return kind
    raise InputError(f"channel {name!r}: must start with one of {', '.join(KINDS)} (its kind), got none of them")


def _survey_peak(results: dict, mode: int, fallback: float) -> float:
    for m in results.get("survey", {}).get("modes", []):
        if f"{mode + 1}-node" in m["kinds"]:
            return float(m["frequency_hz"])
    return fallback


def phase_table(data: RunData) -> list[dict]:
    """The test log of a run as rows of the phase table (see the module's description), in the order the
    phases ran."""
    results = data.results
    rows = {}
    survey = results.get("survey")
    for name in data.phases:
        rows[name] = {"name": name, "kind": None, "mode": 0, "label": ""}
    if survey is not None and "survey" in rows:
        rows["survey"]["kind"] = "survey"
    for dwell in results.get("dwell", []):
        mode = int(dwell["mode"])
        peak = _survey_peak(results, mode, dwell["frequency_hz"])
        rows[f"dwell_{mode}"] |= {"kind": "dwell", "mode": mode, "drive_frequency_hz": dwell["frequency_hz"],
                                  "survey_peak_hz": peak, "tuned_frequency_hz": dwell.get("survey_frequency_hz", peak),
                                  "record_start_s": dwell["record_start_s"], "record_stop_s": dwell["stop_s"]}
    for decay in results.get("decay", []):
        rows[f"decay_{decay['mode']}"] |= {"kind": "decay", "mode": int(decay["mode"]),
                                           "drive_frequency_hz": decay["frequency_hz"]}
    for item in results.get("rigid_decays", []):
        rows[item["phase"]] |= {"kind": "rigid_decay", "label": item["label"], "drive_frequency_hz": item["frequency_hz"]}
    clock = 0.0
    for name, row in rows.items():
        if row["kind"] is None:
            raise InputError(f"phase {name!r}: the run's results say nothing of it (must be a survey, dwell or decay)")
        time = data.phases[name]["time"]
        row["start_s"] = clock
        row["duration_s"] = float(time[-1] - time[0] + 1 / data.sample_rate)
        clock += row["duration_s"]
    return list(rows.values())


def measured_tree(data: RunData, title: str | None = None):
    """The measured test of a run as an :class:`xarray.DataTree` (the layout of the module's description)."""
    import xarray as xr

    results = data.results
    rows = phase_table(data)
    names = list(data.channels)
    kinds = [channel_kind(c) for c in names]
    nodes = channel_nodes(names, data.x)
    survey = results.get("survey") or {}
    attrs = {"format": FORMAT, "format_version": FORMAT_VERSION,
             "title": title if title is not None else results.get("scenario", {}).get("title", ""),
             "sample_rate_hz": float(data.sample_rate), "survey_exciter": int(survey.get("exciter", -1)),
             "survey_exponential_window_per_s": float(survey.get("exponential_window_per_s", 0.0)),
             "conventions": "SI units; x from the aft end; vertical, up +; bending moments sagging +"}
    for key in ("f_start_hz", "f_stop_hz"):
        if key in survey:
            attrs[f"survey_{key}"] = float(survey[key])
    shape_uncertainty = (results.get("scenario", {}).get("identification") or {}).get("shape_uncertainty")
    if shape_uncertainty is not None:
        attrs["identification_shape_uncertainty"] = float(shape_uncertainty)
    directions = ["sagging +" if k == "bending_moment" else "vertical, up +" for k in kinds]
    table = {"channel_kind": ("channel", np.array(kinds)), "channel_units": ("channel", np.array(data.units)),
             "channel_x_m": ("channel", np.asarray(data.x, dtype=float), {"units": "m"}),
             "channel_direction": ("channel", np.array(directions)), "channel_node": ("channel", np.array(nodes))}
    table |= {f"phase_{key}": ("phase", np.array([r[key] for r in rows])) for key in ("kind", "mode", "label")}
    table["phase_start_s"] = ("phase", np.array([r["start_s"] for r in rows]), {"units": "s"})
    table["phase_duration_s"] = ("phase", np.array([r["duration_s"] for r in rows]), {"units": "s"})
    for key in _PHASE_FLOATS:
        unit = "Hz" if key.endswith("_hz") else "s"
        table[key] = ("phase", np.array([float(r.get(key, np.nan)) for r in rows]), {"units": unit})
    root = xr.Dataset(table, coords={"channel": np.array(names), "phase": np.array([r["name"] for r in rows])},
                      attrs=attrs)
    for key in _PHASE_FLOATS:
        root[key].encoding["_FillValue"] = FILL
    groups = {"/": root}
    for name, arrays in data.phases.items():
        variables = {c: ("time", arrays[c], {"units": u, "kind": k, "x_m": float(x),
                                             "long_name": f"{k.replace('_', ' ')} {c}"})
                     for c, u, k, x in zip(names, data.units, kinds, data.x, strict=True)}
        groups[f"/phases/{name}"] = xr.Dataset(variables, coords={"time": ("time", arrays["time"], {"units": "s"})})
    return xr.DataTree.from_dict(groups)


def channel_nodes(names: list[str], x) -> list[int]:
    """UFF node numbers of channels: stations 1.. (from aft), dynamometer joints 101.., exciters 201..
    (``bm_J`` and ``force_K``: 1-based J and K)."""
    stations = sorted({float(v) for c, v in zip(names, x, strict=True) if c.startswith(("acc_", "disp_"))})
    nodes = []
    for name, v in zip(names, x, strict=True):
        if name.startswith(("acc_", "disp_")):
            nodes.append(stations.index(float(v)) + 1)
        else:
            nodes.append(int(name.rsplit("_", 1)[1]) + (101 if name.startswith("bm_") else 201))
    return nodes


def write_measured(data: RunData, path: str | Path, title: str | None = None) -> Path:
    """Write a run's measured test to ``path`` (netCDF-4), whole or not at all."""
    tree = measured_tree(data, title)
    return write_file_atomic(path, lambda tmp: tree.to_netcdf(tmp, engine=NETCDF_ENGINE))


def _fill_to_nan(values: np.ndarray) -> np.ndarray:
    values = np.asarray(values, dtype=float)
    return np.where(values == FILL, np.nan, values)


def read_measured(path: str | Path, model: dict | None = None) -> RunData:
    """A measured test (``measured.nc``) as identification reads it, with the test article's model where one
    is given (a model file's modal model, :func:`virtualrig.identify.model_file.read_model`).

    Raises :class:`~virtualrig.errors.InputError` naming the file and the variable or attribute for anything
    missing or out of range, before any identification starts.  A stop (Ctrl-C) while it reads acts once the file
    is closed (:func:`virtualrig.io.stops_held`: xarray's reader, like its writer, is not safe against one).
    """
    with stops_held():
        return _read_measured(path, model)


def _read_measured(path: str | Path, model: dict | None) -> RunData:
    import xarray as xr

    path = Path(path)
    if not path.is_file():
        raise InputError("measured-test file not found", source=str(path))
    try:
        tree = xr.open_datatree(path, engine=NETCDF_ENGINE)
    except (OSError, ValueError) as exc:
        raise InputError(f"must be a netCDF-4 measured-test file, got one that cannot be read ({exc})",
                         source=str(path)) from None
    with tree:
        root = tree.ds
        if root.attrs.get("format") != FORMAT:
            raise InputError(f"must be a {FORMAT!r} file, got format {root.attrs.get('format')!r}",
                             source=str(path), key="format")
        if int(root.attrs.get("format_version", -1)) != FORMAT_VERSION:
            raise InputError(f"must be format version {FORMAT_VERSION}, got {root.attrs.get('format_version')}",
                             source=str(path), key="format_version")
        for key in ("channel_units", "channel_x_m", "phase_kind", "phase_mode", "phase_label", "sample_rate_hz"):
            if key not in root.variables and key not in root.attrs:
                raise InputError("missing", source=str(path), key=key)
        channels = [str(c) for c in root["channel"].values]
        for c in channels:
            channel_kind(c)
        rows = [{"name": str(name), "kind": str(kind), "mode": int(mode), "label": str(label),
                 **{key: float(v) for key, v in zip(_PHASE_FLOATS, values, strict=True)}}
                for name, kind, mode, label, *values in zip(
                    root["phase"].values, root["phase_kind"].values, root["phase_mode"].values, root["phase_label"].values,
                    *(_fill_to_nan(root[key].values) for key in _PHASE_FLOATS), strict=True)]
        phases = {}
        for row in rows:
            if row["kind"] not in PHASE_KINDS:
                raise InputError(f"phase {row['name']!r}: kind must be one of {', '.join(PHASE_KINDS)}, got "
                                 f"{row['kind']!r}", source=str(path), key="phase_kind")
            group = f"phases/{row['name']}"
            if f"/{group}" not in tree.groups:
                raise InputError(f"phase {row['name']!r}: its group /{group} is missing", source=str(path))
            ds = tree[group].ds
            missing = [c for c in channels if c not in ds]
            if missing:
                raise InputError(f"phase {row['name']!r}: channels {missing} are missing", source=str(path), key=group)
            phases[row["name"]] = {"time": np.asarray(ds["time"].values, dtype=float),
                                   **{c: np.asarray(ds[c].values, dtype=float) for c in channels}}
        units = [str(u) for u in root["channel_units"].values]
        x = np.asarray(root["channel_x_m"].values, dtype=float)
        attrs = dict(root.attrs)
    rate = float(attrs["sample_rate_hz"])
    if not rate > 0:
        raise InputError(f"must be a positive sample rate in Hz, got {rate}", source=str(path), key="sample_rate_hz")
    return RunData(results=test_log_results(rows, attrs, channels, x, model), channels=channels, units=units,
                   x=x, sample_rate=rate, phases=phases)


def test_log_results(rows: list[dict], attrs: dict, channels: list[str], x: np.ndarray, model: dict | None) -> dict:
    """The part of a results document identification reads, rebuilt from a measured test's phase table and
    attributes (and the model, where there is one)."""
    stations = [float(v) for c, v in zip(channels, x, strict=True) if c.startswith("acc_")]
    results: dict = {"model": {"stations_m": stations}, "dwell": [], "decay": [], "rigid_decays": [],
                     "scenario": {"title": attrs.get("title", "")}}
    if "identification_shape_uncertainty" in attrs:
        results["scenario"]["identification"] = {"shape_uncertainty": float(attrs["identification_shape_uncertainty"])}
    survey_modes = []
    for row in rows:
        if row["kind"] == "survey":
            results["survey"] = {"exciter": int(attrs.get("survey_exciter", -1)), "modes": survey_modes,
                                 "exponential_window_per_s": float(attrs.get("survey_exponential_window_per_s", 0.0))}
            results["survey"] |= {key: float(attrs[f"survey_{key}"]) for key in ("f_start_hz", "f_stop_hz")
                                  if f"survey_{key}" in attrs}
        elif row["kind"] == "dwell":
            results["dwell"].append({"mode": row["mode"], "frequency_hz": row["drive_frequency_hz"],
                                     "survey_frequency_hz": row["tuned_frequency_hz"],
                                     "record_start_s": row["record_start_s"], "stop_s": row["record_stop_s"]})
            survey_modes.append({"frequency_hz": row["survey_peak_hz"], "kinds": [f"{row['mode'] + 1}-node"]})
        elif row["kind"] == "decay":
            results["decay"].append({"mode": row["mode"], "frequency_hz": row["drive_frequency_hz"]})
        else:
            results["rigid_decays"].append({"label": row["label"], "phase": row["name"],
                                            "frequency_hz": row["drive_frequency_hz"]})
    if model is not None:
        results["modal_model"] = model
    return results
