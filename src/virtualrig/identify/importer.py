"""A measured test built from a real test's files: UFF 58 time histories or CSV, and a layout file (TOML)
that says which channel is which and where each phase lies.

The layout file (schema version 1; every quantity may carry a unit, SI where it has none)::

    schema_version = 1
    title = "1/100 CORT model, 16 December"
    sample_rate = "666.67 Hz" # optional: else from the records' times (the exact rate keeps a round trip exact)

    [[channels]]
    source = "acc_0"          # UFF: the record's response name or id2; CSV: the column heading (before " [")
    kind = "acceleration"     # acceleration | displacement | bending_moment | force | stroke
    station = "0.3013 m"      # from the aft end
    unit = "m/s^2"            # the data's unit, converted to SI on import
    # exciter = 0             # force and stroke channels: the exciter (the model's exciters_m[K])

    [survey]                  # optional
    record = "survey"         # UFF: the records' id1; CSV: the file's stem
    exciter = 0               # whose load cell the FRFs are referred to
    exponential_window = "0.0626 1/s"   # the window the FRFs are computed under (0: none)

    [[dwells]]                # optional, one per steady-state dwell
    record = "dwell_1"
    mode = 1                  # flexible mode: 1 = 2-node
    drive_frequency = "3.544 Hz"
    record_start = "20.5 s"   # the steady-state record within the phase
    record_stop = "31.66 s"
    # survey_peak, tuned_frequency: the survey's peak of the mode and the resonance tuned to (default: drive)

    [[decays]]                # one per free decay
    record = "decay_1"
    mode = 1
    frequency = "3.544 Hz"    # the frequency the decay was released at (approximate)
    # start = "detect"        # where the decay begins in its record: a time, or "detect" (after the last
    #                         # load-cell force above 5 % of the record's largest); default the record's start

    [[rigid_decays]]          # optional: label = "heave" or "pitch", record, frequency

A phase's time is its record's own from ``start`` (default: the record's first sample, as recorded), to
``stop`` (default: its end).  Channels are named by kind and position: ``acc_K`` and ``disp_K`` by station
from aft, ``bm_J`` by joint from aft, ``force_K`` and ``stroke_K`` by exciter.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from virtualrig.errors import InputError, unknown_key_message
from virtualrig.identify.data import RunData
from virtualrig.identify.measured import KINDS, test_log_results
from virtualrig.io import check_document, read_toml
from virtualrig.units import to_si

SCHEMA_VERSION = 1
_PREFIX = {kind: prefix for prefix, kind in KINDS.items()}
_DIMENSION = {"acceleration": "acceleration", "displacement": "length", "bending_moment": "moment", "force": "force",
              "stroke": "length"}
_SI_UNIT = {"acceleration": "m/s^2", "displacement": "m", "bending_moment": "N*m", "force": "N", "stroke": "m"}
_TOP = {"schema_version", "title", "sample_rate", "channels", "survey", "dwells", "decays", "rigid_decays"}
DETECT_SHARE = 0.05
"""A decay detected in its record starts after the last load-cell force above this share of the record's largest."""


def read_records(paths: list[Path]) -> dict[str, dict[str, tuple[np.ndarray, np.ndarray, str]]]:
    """Every time history of the files: record → source channel → (time in s, values, unit as written).
    UFF files (``.uff``, ``.unv``) through pyuff (function type 1 only; FRFs and other sets are skipped),
    anything else as CSV (``time`` first, then ``NAME [UNIT]`` headings)."""
    records: dict[str, dict] = {}
    for path in paths:
        if not path.is_file():
            raise InputError("data file not found", source=str(path))
        found = _read_uff(path) if path.suffix.lower() in (".uff", ".unv") else _read_csv(path)
        for record, channels in found.items():
            for name, entry in channels.items():
                if name in records.setdefault(record, {}):
                    raise InputError(f"record {record!r} channel {name!r}: appears twice", source=str(path))
                records[record][name] = entry
    return records


def _read_uff(path: Path) -> dict:
    import pyuff

    try:
        sets = pyuff.UFF(str(path)).read_sets()
    except Exception as exc:  # pyuff raises bare Exceptions of many kinds for a malformed file
        raise InputError(f"must be a Universal File, got one pyuff cannot read ({exc})", source=str(path)) from None
    sets = [sets] if isinstance(sets, dict) else sets
    out: dict[str, dict] = {}
    for s in sets:
        if s.get("type") != 58 or s.get("func_type") != 1:
            continue
        record = str(s.get("id1", "")).strip() or "record"
        name = str(s.get("id2", "")).strip()
        name = name if name and name != "NONE" else str(s.get("rsp_ent_name", "")).strip()
        unit = str(s.get("ordinate_axis_units_lab", "")).strip()
        times, samples = np.asarray(s["x"], dtype=float), np.asarray(s["data"], dtype=float)
        if not (np.all(np.isfinite(times)) and np.all(np.isfinite(samples))):
            raise InputError(f"every value must be finite, got {int(np.sum(~np.isfinite(samples)))} non-finite samples "
                             f"in record '{record}', channel '{name}' (clean or cut the record)", source=str(path))
        out.setdefault(record, {})[name] = (times, samples, unit)
    if not out:
        raise InputError(f"must hold UFF 58 time histories (function type 1), got none among its {len(sets)} data sets",
                         source=str(path))
    return out


def _read_csv(path: Path) -> dict:
    try:
        with path.open(newline="", encoding="utf-8") as handle:
            rows = list(csv.reader(handle))
    except UnicodeDecodeError:
        raise InputError("must be a CSV file in UTF-8 text", source=str(path)) from None
    if len(rows) < 3:
        raise InputError(f"must have a heading row and at least two samples, got {len(rows)} rows", source=str(path))
    header = [h.strip() for h in rows[0]]
    try:
        values = np.array([[float(v) for v in r] for r in rows[1:] if r], dtype=float)
    except ValueError as exc:
        raise InputError(f"every value must be a number: {exc}", source=str(path)) from None
    if values.shape[1] != len(header):
        raise InputError(f"must have {len(header)} values in every row, got {values.shape[1]}", source=str(path))
    bad = np.argwhere(~np.isfinite(values))
    if bad.size:
        row, column = (int(v) for v in bad[0])
        raise InputError(f"every value must be finite, got {values[row, column]} in column '{header[column]}' at data "
                         f"row {row + 1} ({len(bad)} non-finite values; clean or cut the record)", source=str(path))
    channels = {}
    for k, heading in enumerate(header[1:], start=1):
        name, _, unit = heading.partition(" [")
        channels[name.strip()] = (values[:, 0], values[:, k], unit.rstrip("]").strip())
    return {path.stem: channels}


def import_test(paths: list[str | Path], layout_path: str | Path) -> RunData:
    """A measured test from data files and a layout file (see the module's description), checked whole before
    anything is written: every error names the file and the key."""
    layout_path = Path(layout_path)
    src = str(layout_path)
    layout = read_toml(layout_path, "layout file")
    check_document(layout, _TOP, SCHEMA_VERSION, src)
    records = read_records([Path(p) for p in paths])
    specs = _channel_specs(layout, src)
    phases_in = _phase_specs(layout, src)
    if not phases_in:
        raise InputError("must name at least one phase ([survey], [[dwells]], [[decays]] or [[rigid_decays]])", source=src)
    phases, rows = {}, []
    rate = _quantity(layout, "sample_rate", "frequency", src, "", 0.0) or None
    for spec in phases_in:
        key = spec["key"]
        record = records.get(spec["record"])
        if record is None:
            raise InputError(f"no record {spec['record']!r} in the data files (records: {sorted(records)})", source=src,
                             key=f"{key}.record")
        arrays = {}
        time = None
        for ch in specs:
            if ch["source"] not in record:
                raise InputError(f"channel {ch['source']!r} is missing from record {spec['record']!r} (it has "
                                 f"{sorted(record)})", source=src, key=f"channels.{ch['source']}")
            t, y, unit = record[ch["source"]]
            if time is None:
                time = t
            elif len(t) != len(time) or np.max(np.abs(t - time)) > 1e-9 * max(1.0, abs(time[-1])):
                raise InputError(f"record {spec['record']!r}: channel {ch['source']!r} is not sampled at the same times "
                                 "as the others", source=src, key=f"channels.{ch['source']}")
            if unit and ch["unit"] and unit.replace(" ", "") != ch["unit"].replace(" ", ""):
                raise InputError(f"the layout says {ch['unit']!r}, the data file {unit!r}", source=src,
                                 key=f"channels.{ch['source']}.unit")
            arrays[ch["name"]] = y * ch["scale"]
        step = np.diff(time)
        if len(time) < 3 or np.any(step <= 0) or np.ptp(step) > 1e-6 * np.mean(step):
            raise InputError(f"record {spec['record']!r}: must be sampled at uniform, increasing times", source=src,
                             key=f"{key}.record")
        this_rate = (len(time) - 1) / float(time[-1] - time[0])
        if rate is not None and abs(this_rate / rate - 1) > 1e-6:
            raise InputError(f"every record must have one sample rate (the layout's, where it gives one): "
                             f"{this_rate:.6g} Hz here, {rate:.6g} Hz before", source=src, key=f"{key}.record")
        rate = rate or this_rate
        start = _phase_start(spec, time, arrays, src)
        stop = spec.get("stop", np.inf)
        keep = (time >= start - 0.5 / this_rate) & (time <= stop)
        if keep.sum() < 3:
            raise InputError(f"the window {start:g} to {stop:g} s holds fewer than three samples of record "
                             f"{spec['record']!r}", source=src, key=key)
        local = time[keep] if spec.get("start") is None else time[keep] - start
        phases[spec["name"]] = {"time": local, **{n: v[keep] for n, v in arrays.items()}}
        rows.append(spec["row"] | {"name": spec["name"]})
    attrs = {"title": layout.get("title", ""), "survey_exciter": -1, "survey_exponential_window_per_s": 0.0}
    survey = layout.get("survey")
    if survey is not None:
        attrs["survey_exciter"] = int(survey.get("exciter", 0))
        attrs["survey_exponential_window_per_s"] = to_si(survey.get("exponential_window", 0.0), "rate", source=src,
                                                         key="survey.exponential_window")
        for key in ("f_start", "f_stop"):
            if key in survey:
                attrs[f"survey_{key}_hz"] = to_si(survey[key], "frequency", source=src, key=f"survey.{key}")
        if f"force_{attrs['survey_exciter']}" not in [c["name"] for c in specs]:
            raise InputError(f"exciter {attrs['survey_exciter']} has no force channel in [[channels]]", source=src,
                             key="survey.exciter")
    names = [c["name"] for c in specs]
    x = np.array([c["station"] for c in specs])
    return RunData(results=test_log_results(rows, attrs, names, x, None), channels=names,
                   units=[_SI_UNIT[c["kind"]] for c in specs], x=x, sample_rate=float(rate), phases=phases)


def _channel_specs(layout: dict, src: str) -> list[dict]:
    entries = layout.get("channels")
    if not isinstance(entries, list) or not entries:
        raise InputError("must list the channels ([[channels]] tables)", source=src, key="channels")
    specs = []
    for k, entry in enumerate(entries):
        where = f"channels[{k}]"
        for key in entry:
            if key not in ("source", "kind", "station", "unit", "exciter"):
                raise InputError(unknown_key_message(key, ["exciter", "kind", "source", "station", "unit"]), source=src,
                                 key=f"{where}.{key}")
        kind = entry.get("kind")
        if kind not in _PREFIX:
            raise InputError(f"must be one of {', '.join(_PREFIX)}, got {kind!r}", source=src, key=f"{where}.kind")
        if not isinstance(entry.get("source"), str):
            raise InputError("must name the channel in the data files", source=src, key=f"{where}.source")
        unit = str(entry.get("unit", _SI_UNIT[kind]))
        scale = to_si(f"1 {unit}", _DIMENSION[kind], source=src, key=f"{where}.unit")
        spec = {"source": entry["source"], "kind": kind, "unit": unit, "scale": scale,
                "station": to_si(entry.get("station", np.nan), "length", source=src, key=f"{where}.station")}
        if kind in ("force", "stroke"):
            if not isinstance(entry.get("exciter"), int) or entry["exciter"] < 0:
                raise InputError(f"must be the exciter's index (0, 1, …), got {entry.get('exciter')!r}", source=src,
                                 key=f"{where}.exciter")
            spec["index"] = entry["exciter"]
        specs.append(spec)
    for kind in ("acceleration", "displacement", "bending_moment"):
        of_kind = sorted((s for s in specs if s["kind"] == kind), key=lambda s: s["station"])
        for k, s in enumerate(of_kind):
            s["index"] = k
    for s in specs:
        s["name"] = f"{_PREFIX[s['kind']]}{s['index']}"
    seen = [s["name"] for s in specs]
    twice = sorted({n for n in seen if seen.count(n) > 1})
    if twice:
        raise InputError(f"two channels are the same ({twice}): each exciter has one force and one stroke", source=src,
                         key="channels")
    return sorted(specs, key=lambda s: (list(_PREFIX).index(s["kind"]), s["index"]))


def _quantity(table: dict, key: str, dimension: str, src: str, where: str, default=None):
    name = f"{where}.{key}" if where else key
    if key not in table:
        if default is None:
            raise InputError("missing", source=src, key=name)
        return default
    return to_si(table[key], dimension, source=src, key=name)


def _phase_specs(layout: dict, src: str) -> list[dict]:
    specs = []

    def common(table, where, name):
        if not isinstance(table.get("record"), str):
            raise InputError("must name the record (UFF id1, CSV file stem)", source=src, key=f"{where}.record")
        spec = {"key": where, "record": table["record"], "name": name}
        if "start" in table:
            spec["start"] = "detect" if table["start"] == "detect" else _quantity(table, "start", "time", src, where)
        if "stop" in table:
            spec["stop"] = _quantity(table, "stop", "time", src, where)
        return spec

    def mode_of(table, where):
        mode = table.get("mode")
        if not isinstance(mode, int) or isinstance(mode, bool) or mode < 1:
            raise InputError(f"must be a flexible mode number (1 = 2-node), got {mode!r}", source=src, key=f"{where}.mode")
        return mode

    if "survey" in layout:
        spec = common(layout["survey"], "survey", "survey")
        specs.append(spec | {"row": {"kind": "survey", "mode": 0, "label": ""}})
    for k, table in enumerate(layout.get("dwells", [])):
        where = f"dwells[{k}]"
        mode = mode_of(table, where)
        drive = _quantity(table, "drive_frequency", "frequency", src, where)
        peak = _quantity(table, "survey_peak", "frequency", src, where, drive)
        row = {"kind": "dwell", "mode": mode, "label": "", "drive_frequency_hz": drive, "survey_peak_hz": peak,
               "tuned_frequency_hz": _quantity(table, "tuned_frequency", "frequency", src, where, peak),
               "record_start_s": _quantity(table, "record_start", "time", src, where),
               "record_stop_s": _quantity(table, "record_stop", "time", src, where)}
        specs.append(common(table, where, f"dwell_{mode}") | {"row": row})
    for k, table in enumerate(layout.get("decays", [])):
        where = f"decays[{k}]"
        mode = mode_of(table, where)
        row = {"kind": "decay", "mode": mode, "label": "",
               "drive_frequency_hz": _quantity(table, "frequency", "frequency", src, where)}
        specs.append(common(table, where, f"decay_{mode}") | {"row": row})
    for k, table in enumerate(layout.get("rigid_decays", [])):
        where = f"rigid_decays[{k}]"
        if table.get("label") not in ("heave", "pitch"):
            raise InputError(f"must be heave or pitch, got {table.get('label')!r}", source=src, key=f"{where}.label")
        row = {"kind": "rigid_decay", "mode": 0, "label": table["label"],
               "drive_frequency_hz": _quantity(table, "frequency", "frequency", src, where)}
        specs.append(common(table, where, f"decay_{table['label']}") | {"row": row})
    names = [s["name"] for s in specs]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise InputError(f"each mode has one dwell and one decay, got {twice} twice", source=src)
    return specs


def _phase_start(spec: dict, time: np.ndarray, arrays: dict, src: str) -> float:
    """The phase's start in its record's time: as given, detected (after the last load-cell force above
    :data:`DETECT_SHARE` of the record's largest) or the record's first sample."""
    start = spec.get("start")
    if start is None:
        return float(time[0])
    if start != "detect":
        return float(start)
    forces = [v for n, v in arrays.items() if n.startswith("force_")]
    if not forces:
        raise InputError("start = 'detect' needs a force channel (the release is found from the load cells)", source=src,
                         key=f"{spec['key']}.start")
    loud = np.zeros(len(time), dtype=bool)
    for f in forces:
        loud |= np.abs(f) > DETECT_SHARE * np.max(np.abs(f))
    last = int(np.nonzero(loud)[0][-1])
    if last >= len(time) - 3:
        raise InputError("start = 'detect': the load cells never fall quiet in this record", source=src,
                         key=f"{spec['key']}.start")
    return float(time[last + 1])
