"""The test article's model file (``model.json``): mass-normalised mode shapes, as a finite-element model gives
them, checked against the JSON Schema ``schemas/modal-model.schema.json`` (format version 1).

Identification reads a model file beside a measured test (:mod:`virtualrig.identify.measured`); the rig
writes one for every run, and ``virtualrig identify --model SCENARIO.toml`` builds one from a scenario file
without a simulation.
"""

from __future__ import annotations

import json
from functools import cache
from importlib import resources
from pathlib import Path

from virtualrig.errors import InputError
from virtualrig.identify.data import RunData
from virtualrig.io import write_json_atomic

FORMAT = "virtualrig modal model"
FORMAT_VERSION = 1
FILE_NAME = "model.json"


@cache
def model_schema() -> dict:
    """The model file's JSON Schema (draft 2020-12)."""
    text = resources.files("virtualrig.identify").joinpath("schemas/modal-model.schema.json").read_text(encoding="utf-8")
    return json.loads(text)


def model_document(modal_model: dict, source: str) -> dict:
    """A results file's ``modal_model`` as a model-file document."""
    return {"format": FORMAT, "format_version": FORMAT_VERSION, "source": source, **modal_model}


def write_model(modal_model: dict, path: str | Path, source: str) -> Path:
    """Write a model file, checked against the schema first."""
    doc = model_document(modal_model, source)
    check_model(doc, str(path))
    return write_json_atomic(path, doc)


def check_model(doc: object, source: str) -> None:
    """The schema and the lengths the schema cannot state (every shape as long as its positions)."""
    import jsonschema

    try:
        jsonschema.validate(doc, model_schema())
    except jsonschema.ValidationError as exc:
        where = "/".join(str(p) for p in exc.absolute_path) or "(document)"
        raise InputError(f"{exc.message}", source=source, key=where) from None
    lengths = {"deflection_at_stations": len(doc["stations_m"]), "deflection_at_exciters": len(doc["exciters_m"]),
               "deflection_on_grid": len(doc["grid_m"]), "slope_on_grid": len(doc["grid_m"])}
    for what in ("mass_per_length_kg_m", "buoyancy_spring_N_m2"):
        if len(doc[what]) != len(doc["grid_m"]):
            raise InputError(f"must have one value per grid point ({len(doc['grid_m'])}), got {len(doc[what])}",
                             source=source, key=what)
    sets = [("modes", doc["modes"]), ("held_modes", doc.get("held_modes") or [])]
    sets += [(f"own_models/{k}/{w}", v.get(w) or []) for k, v in doc.get("own_models", {}).items()
             for w in ("modes", "held_modes")]
    for where, modes in sets:
        for k, mode in enumerate(modes):
            for key, n in lengths.items():
                if key in mode and len(mode[key]) != n:
                    raise InputError(f"must have {n} values (one per position), got {len(mode[key])}",
                                     source=source, key=f"{where}/{k}/{key}")
            bm = mode["bending_moment_at_joints"]
            if bm and len(bm) != len(doc["joints_m"]):
                raise InputError(f"must have {len(doc['joints_m'])} values (one per joint) or none, got {len(bm)}",
                                 source=source, key=f"{where}/{k}/bending_moment_at_joints")


def read_model(path: str | Path) -> dict:
    """A model file's modal model (the document less ``format``), checked."""
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError("model file not found", source=str(path)) from None
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"must be a JSON model file, got text that is not ({exc})", source=str(path)) from None
    check_model(doc, str(path))
    return {k: v for k, v in doc.items() if k not in ("format", "format_version")}


def check_model_fits(data: RunData, source: str) -> None:
    """The model's positions against the measured channels: one station per accelerometer, one joint per
    dynamometer, one exciter per load cell, at the same places (1 mm)."""
    mm = data.modal_model
    for prefix, key in (("acc_", "stations_m"), ("disp_", "stations_m"), ("bm_", "joints_m"), ("force_", "exciters_m")):
        names = data.names(prefix)
        xs = [float(x) for c, x in zip(data.channels, data.x, strict=True) if c.startswith(prefix)]
        if not names:
            continue
        if len(names) != len(mm[key]):
            raise InputError(f"the model has {len(mm[key])} positions in {key}, the test {len(names)} {prefix} channels: "
                             "must be one each", source=source, key=key)
        worst = max(abs(a - b) for a, b in zip(xs, mm[key], strict=True))
        if worst > 1e-3:
            raise InputError(f"the {prefix} channels' stations must be the model's {key} within 1 mm, got {worst:.4g} m "
                             "apart", source=source, key=key)
