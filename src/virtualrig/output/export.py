"""A run or measured test exported to what modal-test software and scientific Python read: Universal File
Format (UFF 15, 55, 58) through pyuff, netCDF-4 through xarray, and CSV.

Every format carries the same content: the time history of every channel of every phase, the survey's FRFs
with their Welch-averaged coherence, the station geometry with node numbers, and the identified modal
parameters where the folder has an identification.  Node numbers (as in the measured test's
``channel_node``): stations 1.., dynamometer joints 101.., exciters 201..; direction 3 (+Z, up).
"""

from __future__ import annotations

import csv
import dataclasses
import gc
import importlib
import io
import warnings
from pathlib import Path

import numpy as np

from virtualrig.errors import InputError
from virtualrig.identify.data import RunData, load_run
from virtualrig.identify.frf import survey_frf
from virtualrig.identify.measured import FILE_NAME as MEASURED_FILE
from virtualrig.identify.measured import channel_kind, channel_nodes, phase_table, write_measured
from virtualrig.identify.model_file import FILE_NAME as MODEL_FILE
from virtualrig.identify.model_file import write_model
from virtualrig.io import (
    NETCDF_ENGINE,
    scratch_file,
    write_bytes_atomic,
    write_file_atomic,
    write_json_atomic,
    write_text_atomic,
)
from virtualrig.version import VERSION

FORMATS = ("uff58", "netcdf", "csv")
UFF_DIRECTION = 3
"""UFF direction code of every channel: +Z (vertical, up)."""
CLOCK_TAG = "test clock start"
"""The UFF 58 record's id4 begins with this, then the record's start in the test's clock in s (repr precision)."""
_UFF_SPEC = {"acceleration": 12, "displacement": 8, "bending_moment": 0, "force": 13, "stroke": 8}
"""UFF specific data type of each channel kind (12 acceleration, 8 displacement, 13 excitation force, 0 unknown)."""


def _nodes(data: RunData) -> dict[str, int]:
    return dict(zip(data.channels, channel_nodes(data.channels, data.x), strict=True))


def geometry(data: RunData) -> list[dict]:
    """One row per node: node number, what it is, x (m)."""
    rows, nodes = {}, _nodes(data)
    for c, x in zip(data.channels, data.x, strict=True):
        what = {"acc_": "station", "disp_": "station", "bm_": "joint"}.get(c.split("_")[0] + "_", "exciter")
        rows[nodes[c]] = {"node": nodes[c], "what": what, "x_m": float(x)}
    return [rows[n] for n in sorted(rows)]


def modal_parameters(ident: dict | None) -> list[dict]:
    """The identified modal parameters of each mode: frequency and every method's ζ with its interval."""
    rows = []
    for m in (ident or {}).get("modes", []):
        for e in m["methods"]:
            interval = e.get("interval") or [None, None]
            rows.append({"mode": m["mode"], "label": m["label"], "frequency_hz": m["frequency_hz"], "method": e["method"],
                         "zeta": e["zeta"], "zeta_low": interval[0], "zeta_high": interval[1]})
    return rows


def export(data: RunData, fmt: str, out: str | Path, name: str, ident: dict | None = None) -> list[Path]:
    """Write ``data`` in format ``fmt`` (one of :data:`FORMATS`) into folder ``out``; returns the files."""
    out = Path(out)
    if fmt not in FORMATS:
        raise InputError(f"must be one of {', '.join(FORMATS)}, got {fmt!r}", source="command line", key="--format")
    if fmt == "netcdf":
        return export_netcdf(data, out, ident)
    files = ([write_bytes_atomic(out / f"{name}.uff", uff_bytes(data, ident))] if fmt == "uff58"
             else export_csv(data, out, ident))
    return [*files, write_text_atomic(out / "layout.toml", layout_toml(data))]


def uff_bytes(data: RunData, ident: dict | None = None) -> bytes:
    """The whole export as one UFF file: 15 (nodes), 58 type 1 (every channel of every phase), 58 type 4 (the
    survey's H1 accelerance, window σ stated in id4) and type 6 (its Welch coherence), 55 (identified modes:
    frequency, ζ of the decaying-cosine fit, the model's shape at the stations, where there is a model)."""
    import tempfile

    import pyuff

    nodes = _nodes(data)
    rows = geometry(data)
    sets = [pyuff.prepare_15(node_nums=[r["node"] for r in rows], def_cs=[0] * len(rows), disp_cs=[0] * len(rows),
                             color=[1] * len(rows), x=[r["x_m"] for r in rows], y=[0.0] * len(rows), z=[0.0] * len(rows))]
    for row in phase_table(data):
        phase = data.phases[row["name"]]
        for c, unit in zip(data.channels, data.units, strict=True):
            kind = channel_kind(c)
            sets.append(_uff58(1, phase["time"], phase[c], row["name"], c, nodes[c], 0, "NONE", "s", unit,
                               _UFF_SPEC[kind], id3=f"{kind} at x = {data.x[data.channels.index(c)]!r} m",
                               id4=f"{CLOCK_TAG} {row['start_s']!r} s"))
    if "survey" in data.phases and data.results.get("survey"):
        frf = survey_frf(data)
        ref = f"force_{frf['exciter']}"
        for k, c in enumerate(frf["channels"]):
            note = f"H1 accelerance; exponential window sigma = {frf['window_per_s']!r} 1/s (adds sigma/omega to zeta)"
            sets.append(_uff58(4, frf["frequency_hz"], frf["accelerance"][:, k], "survey", c, nodes[c], nodes[ref], ref,
                               "Hz", "m/s^2/N", 12, id3=note, id4=f"window_per_s {frf['window_per_s']!r}"))
            sets.append(_uff58(6, frf["coherence_frequency_hz"], frf["coherence"][:, k], "survey", c, nodes[c],
                               nodes[ref], ref, "Hz", "-", 0, id3="Welch-averaged coherence, 8 Hann segments"))
    sets += _uff55(data, ident, nodes)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "export.uff"
        # pyuff 2.5's binary 58 writer closes and reopens the file for the data and leaves a handle per set to the
        # garbage collector: collected here, where its ResourceWarnings say nothing the user could act on.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ResourceWarning)
            pyuff.UFF(str(path)).write_sets(sets, mode="overwrite")
            gc.collect()
        return path.read_bytes()


def _uff58(func_type, x, y, record, channel, node, ref_node, ref_name, x_unit, y_unit, spec, id3="", id4=""):
    import pyuff

    return pyuff.prepare_58(binary=1, func_type=func_type, id1=record, id2=channel, id3=id3[:80], id4=id4[:80],
                            id5=f"virtualrig {VERSION}", rsp_ent_name=channel[:10], rsp_node=node, rsp_dir=UFF_DIRECTION,
                            ref_ent_name=ref_name[:10], ref_node=ref_node, ref_dir=UFF_DIRECTION if ref_node else 0,
                            ord_data_type=6 if np.iscomplexobj(y) else 4, abscissa_spacing=0,  # x written exactly
                            abscissa_min=float(x[0]), abscissa_inc=float(x[1] - x[0]), x=np.asarray(x, dtype=float),
                            data=np.asarray(y), abscissa_axis_units_lab=x_unit, ordinate_axis_units_lab=y_unit,
                            abscissa_spec_data_type=17 if x_unit == "s" else 18, ordinate_spec_data_type=spec,
                            orddenom_spec_data_type=13 if ref_node else 0, z_axis_spec_data_type=0)


def _uff55(data: RunData, ident: dict | None, nodes: dict[str, int]) -> list[dict]:
    import pyuff

    if not ident or not data.has_model:
        return []
    station_nodes = [nodes[c] for c in data.names("acc_")]
    sets = []
    for m in ident["modes"]:
        zeta = next((e["zeta"] for e in m["methods"] if e["method"] == "decaying_cosine"), np.nan)
        shape = np.asarray(data.mode_record(m["mode"])["deflection_at_stations"], dtype=float)
        zero = np.zeros_like(shape)
        sets.append(pyuff.prepare_55(id1=f"{m['label']} mode", id2="zeta: decaying-cosine fit of the free decay",
                                     id3="shape: the model's, mass-normalised, m per unit modal coordinate",
                                     id4="NONE", id5=f"virtualrig {VERSION}", model_type=1, analysis_type=2, data_ch=2,
                                     spec_data_type=8, data_type=2, n_data_per_node=3, r1=zero, r2=zero, r3=shape,
                                     load_case=1, mode_n=int(m["mode"]), freq=float(m["frequency_hz"]), modal_m=1.0,
                                     modal_damp_vis=float(zeta), modal_damp_his=0.0, node_nums=np.array(station_nodes)))
    return sets


FRF_FILE = "frf.nc"
"""The survey's FRFs with their coherence, in a run folder and a netCDF export."""


def write_frf(data: RunData, path: Path) -> Path | None:
    """The survey's H1 accelerance and Welch-averaged coherence (:func:`virtualrig.identify.frf.survey_frf`) as
    netCDF: ``accelerance_real``, ``accelerance_imag`` (frequency × station, m/s²/N), ``coherence``
    (coherence_frequency × station); None where the test has no survey."""
    import xarray as xr

    if "survey" not in data.phases or not data.results.get("survey"):
        return None
    frf = survey_frf(data)
    ds = xr.Dataset(
        {"accelerance_real": (("frequency", "station"), frf["accelerance"].real, {"units": "m/s^2/N"}),
         "accelerance_imag": (("frequency", "station"), frf["accelerance"].imag, {"units": "m/s^2/N"}),
         "coherence": (("coherence_frequency", "station"), frf["coherence"], {"units": "1"})},
        coords={"frequency": ("frequency", frf["frequency_hz"], {"units": "Hz"}),
                "coherence_frequency": ("coherence_frequency", frf["coherence_frequency_hz"], {"units": "Hz"}),
                "station": ("station", frf["channels"])},
        attrs={"title": "survey H1 accelerance, load cell of the survey exciter to each accelerometer",
               "reference": f"force_{frf['exciter']}", "exponential_window_per_s": frf["window_per_s"],
               "note": "the FRF is computed under the exponential window (every pole's zeta reads sigma/omega high); "
                       "the coherence is Welch-averaged over 8 Hann segments of the unwindowed record"})
    return write_file_atomic(path, lambda tmp: ds.to_netcdf(tmp, engine=NETCDF_ENGINE))


def export_imports() -> None:
    """Import what :func:`write_record_exports` needs (xarray, pandas, the netCDF engine, jsonschema: about a
    second), so that a process forked early can do it while a core is idle (:class:`virtualrig.cores.Beside`).

    xarray imports more on its first dataset and index (it looks for the duck-array libraries installed beside
    it: dask with distributed, and pint) and on its first write: a one-value tree written to a temporary file
    imports those here too (about 0.6 s of the exports' 2.4 s after a run, measured on the default run's folder)."""
    import tempfile

    import jsonschema  # noqa: F401
    import xarray

    importlib.import_module({"netcdf4": "netCDF4"}.get(NETCDF_ENGINE, NETCDF_ENGINE))
    xarray.backends.list_engines()
    tree = xarray.DataTree(xarray.Dataset({"value": ("index", np.zeros(1), {"units": "1"})},
                                          coords={"index": ("index", np.zeros(1))}))  # an index: pint's look
    with scratch_file(tempfile.gettempdir(), "virtualrig-imports.nc") as scratch:  # removed by a stop too
        tree.to_netcdf(scratch, engine=NETCDF_ENGINE)


def write_record_exports(out_dir: str | Path) -> None:
    """Write the measured test as a real test would have it and the model as an analyst would (``measured.nc``,
    ``frf.nc``, ``model.json``: no truth in any of them), read back from the run's records (``results.json``,
    ``timeseries.npz``) as identification reads them, so that a process forked before the run can write them
    (:mod:`virtualrig.output.early_exports`)."""
    out = Path(out_dir)
    data = load_run(out)
    results = data.results
    measured = dataclasses.replace(data, results={k: v for k, v in results.items() if k != "ground_truth"})
    scenario = results["scenario"]
    export_netcdf(measured, out, source=f"virtualrig {results['software']['virtualrig']} model of scenario "
                  f"{scenario['name']} ({scenario['source']})")


def export_netcdf(data: RunData, out: Path, ident: dict | None = None, source: str | None = None) -> list[Path]:
    """``measured.nc`` (the measured test), ``frf.nc`` (the survey's FRFs), ``model.json`` where there is a
    model (``source``: what its file says it came from; default the model's own, else "exported"),
    ``identification.json`` where there is an identification."""
    files = [write_measured(data, out / MEASURED_FILE)]
    frf = write_frf(data, out / FRF_FILE)
    files += [frf] if frf is not None else []
    if data.has_model:
        files.append(write_model(data.modal_model, out / MODEL_FILE,
                                 source=source or data.modal_model.get("source", "exported")))
    if ident:
        files.append(write_json_atomic(out / "identification.json", {"identification": ident}))
    return files


def _csv_text(header: list[str], rows) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return buffer.getvalue()


def export_csv(data: RunData, out: Path, ident: dict | None = None) -> list[Path]:
    """One CSV per phase (``PHASE.csv``: ``time_s`` then every channel, headed ``NAME [UNIT]``, values in repr
    precision, so a round trip is exact), ``channels.csv``, ``phases.csv``, ``geometry.csv``, ``frf.csv``
    (the survey's accelerance, real and imaginary), and ``modal_parameters.csv`` where there is an
    identification."""
    files = []
    for name, phase in data.phases.items():
        columns = [phase["time"], *(phase[c] for c in data.channels)]
        header = ["time_s", *(f"{c} [{u}]" for c, u in zip(data.channels, data.units, strict=True))]
        files.append(write_text_atomic(out / f"{name}.csv", _csv_text(header, (list(map(repr, r)) for r in
                                                                              np.column_stack(columns).tolist()))))
    nodes = _nodes(data)
    files.append(write_text_atomic(out / "channels.csv", _csv_text(
        ["channel", "kind", "unit", "x_m", "node"],
        ([c, channel_kind(c), u, repr(float(x)), nodes[c]]
         for c, u, x in zip(data.channels, data.units, data.x, strict=True)))))
    keys = ["name", "kind", "mode", "label", "start_s", "duration_s", "drive_frequency_hz", "survey_peak_hz",
            "tuned_frequency_hz", "record_start_s", "record_stop_s"]
    files.append(write_text_atomic(out / "phases.csv", _csv_text(
        keys, ([_cell(r.get(k)) for k in keys] for r in phase_table(data)))))
    files.append(write_text_atomic(out / "geometry.csv", _csv_text(
        ["node", "what", "x_m"], ([r["node"], r["what"], repr(r["x_m"])] for r in geometry(data)))))
    if "survey" in data.phases and data.results.get("survey"):
        frf = survey_frf(data)
        header = ["frequency_hz", *(f"{c}_{part} [m/s^2/N]" for c in frf["channels"] for part in ("real", "imag"))]
        h = frf["accelerance"]
        parts = np.column_stack([frf["frequency_hz"], *(p for k in range(h.shape[1]) for p in (h[:, k].real, h[:, k].imag))])
        files.append(write_text_atomic(out / "frf.csv", _csv_text(header, (list(map(repr, r)) for r in parts.tolist()))))
    rows = modal_parameters(ident)
    if rows:
        files.append(write_text_atomic(out / "modal_parameters.csv", _csv_text(
            list(rows[0]), ([_cell(v) for v in r.values()] for r in rows))))
    return files


def _cell(value) -> str:
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return ""
    return repr(value) if isinstance(value, float) else str(value)


def layout_toml(data: RunData, title: str = "") -> str:
    """The import layout file (:mod:`virtualrig.identify.importer`) that reads this export back: one record
    per phase, every channel in SI, the test log's frequencies and windows in full precision."""
    lines = ["# virtualrig import layout, written by virtualrig export: `virtualrig import FILES --layout THIS`",
             "schema_version = 1", f"title = {_toml_string(title or data.results.get('scenario', {}).get('title', ''))}",
             f"sample_rate = {float(data.sample_rate)!r}", ""]
    for c, u, x in zip(data.channels, data.units, data.x, strict=True):
        lines += ["[[channels]]", f"source = {_toml_string(c)}", f"kind = {_toml_string(channel_kind(c))}",
                  f"station = {float(x)!r}", f"unit = {_toml_string(u)}"]
        if c.startswith(("force_", "stroke_")):
            lines.append(f"exciter = {int(c.rsplit('_', 1)[1])}")
        lines.append("")
    survey = data.results.get("survey")
    for row in phase_table(data):
        if row["kind"] == "survey":
            lines += ["[survey]", 'record = "survey"', f"exciter = {int(survey['exciter'])}",
                      f"exponential_window = {float(survey['exponential_window_per_s'])!r}"]
            lines += [f"{k} = {float(survey[k + '_hz'])!r}" for k in ("f_start", "f_stop") if k + "_hz" in survey]
        elif row["kind"] == "dwell":
            lines += ["[[dwells]]", f"record = {_toml_string(row['name'])}", f"mode = {row['mode']}"]
            lines += [f"{key} = {float(row[field])!r}" for key, field in (
                ("drive_frequency", "drive_frequency_hz"), ("survey_peak", "survey_peak_hz"),
                ("tuned_frequency", "tuned_frequency_hz"), ("record_start", "record_start_s"),
                ("record_stop", "record_stop_s"))]
        elif row["kind"] == "decay":
            lines += ["[[decays]]", f"record = {_toml_string(row['name'])}", f"mode = {row['mode']}",
                      f"frequency = {float(row['drive_frequency_hz'])!r}"]
        else:
            lines += ["[[rigid_decays]]", f"record = {_toml_string(row['name'])}", f"label = {_toml_string(row['label'])}",
                      f"frequency = {float(row['drive_frequency_hz'])!r}"]
        lines.append("")
    return "\n".join(lines)


def _toml_string(text: str) -> str:
    import json

    return json.dumps(str(text), ensure_ascii=False)
