"""The run manifest: written last, so a run folder is either complete and consistent or visibly incomplete.

``manifest.json`` names the run (a fresh id), the content hash of the scenario it ran (the checked document
and the bytes of every hull file it read, so an edit of either changes it), the software version, and the
SHA-256 of each data file (``results.json``, ``timeseries.npz``, ``truth.npz``, ``measured.nc``, ``model.json``, ``frf.nc``).
A run first removes any earlier manifest and the outputs it owns (never other files), writes its files one by
one (each atomically),
and writes the manifest last: a folder without a manifest, or whose files no longer match it, is a run that
did not finish or files that do not belong together.  ``virtualrig identify`` and ``program --reuse``
check it.
"""

from __future__ import annotations

import hashlib
import json
import uuid
from pathlib import Path

from virtualrig.errors import InputError
from virtualrig.io import read_toml, write_json_atomic
from virtualrig.version import VERSION

MANIFEST = "manifest.json"
SCHEMA_VERSION = 1
DATA_FILES = ("results.json", "timeseries.npz", "truth.npz", "measured.nc", "model.json", "frf.nc")
#: Every output a run writes into its folder; a new run removes those of an earlier one first.
MJCF_FOLDER = "mjcf"
"""Where ``run --save-mjcf`` writes the run's models (every ``*.xml`` in it is the run's and in its manifest)."""
OWNED_OUTPUTS = (*DATA_FILES, "figures/frf.png", "figures/shapes.png", "figures/dwell.png", "figures/decay.png",
                 "figures/damping.png", "figures/decay_fits.png")


def scenario_hash(scenario) -> str:
    """SHA-256 of what a scenario resolves from: its checked document and every hull file it read."""
    digest = hashlib.sha256(json.dumps(scenario.raw, sort_keys=True, default=str).encode())
    for path in _hull_files(Path(scenario.hull_file)):
        digest.update(str(path).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def run_key(scenario) -> str:
    """The key of a run: the SHA-256 of its scenario's content (:func:`scenario_hash`) and the software version, so
    that a stored run is reused only for the same inputs on the same software (campaigns, ``program --reuse``)."""
    return hashlib.sha256(f"{scenario_hash(scenario)} {VERSION}".encode()).hexdigest()[:24]


def _hull_files(path: Path) -> list[Path]:
    """A hull file and, through ``[scaled_from] hull``, the prototype files it is derived from."""
    files = []
    while path.is_file() and path not in files:
        files.append(path)
        parent = read_toml(path, "hull file").get("scaled_from", {})
        if not isinstance(parent, dict) or not isinstance(parent.get("hull"), str):
            break
        path = (path.parent / parent["hull"]).resolve()
    return files


def _file_hash(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def begin_run_folder(out: Path) -> None:
    """Make ``out`` ready for a new run: remove an earlier manifest first (the folder is incomplete from now
    until the new one is written), then the outputs a run owns and any temporary file a killed write left."""
    out.mkdir(parents=True, exist_ok=True)
    (out / MANIFEST).unlink(missing_ok=True)
    for name in OWNED_OUTPUTS:
        (out / name).unlink(missing_ok=True)
    for model_file in (out / MJCF_FOLDER).glob("*.xml"):
        model_file.unlink()
    for folder in (out, out / "figures", out / MJCF_FOLDER):
        if folder.is_dir():
            for leftover in folder.glob(".*.tmp"):
                leftover.unlink(missing_ok=True)


def write_manifest(out: Path, scenario) -> dict:
    """Write ``out/manifest.json`` for the data files now in ``out`` (call it last)."""
    doc = {"schema_version": SCHEMA_VERSION, "run_id": uuid.uuid4().hex, "scenario": scenario.name,
           "scenario_hash": scenario_hash(scenario), "run_key": run_key(scenario), "software": {"virtualrig": VERSION},
           "files": {name: _file_hash(out / name) for name in _data_files(out)}}
    write_json_atomic(out / MANIFEST, doc)
    return doc


def _data_files(out: Path) -> list[str]:
    models = sorted(f"{MJCF_FOLDER}/{p.name}" for p in (out / MJCF_FOLDER).glob("*.xml"))
    return [name for name in DATA_FILES if (out / name).exists()] + models


def read_manifest(folder: Path) -> dict | None:
    """The folder's manifest, or None where it has none; an :class:`InputError` where a file it lists is
    missing or changed (files of different runs mixed, or a run that did not finish rewriting them)."""
    path = Path(folder) / MANIFEST
    if not path.exists():
        return None
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
        files = dict(doc["files"])
    except (ValueError, KeyError, TypeError) as exc:
        raise InputError(f"is not a valid run manifest ({exc})", source=str(path)) from None
    for name, digest in files.items():
        file = Path(folder) / name
        if not file.exists():
            raise InputError(f"lists {name}, which is missing: the run folder is incomplete", source=str(path))
        if _file_hash(file) != digest:
            raise InputError(f"{name} does not match it: files of different runs, or a run that did not finish",
                             source=str(path))
    return doc


def refresh_manifest(folder: Path, changed: str) -> None:
    """After a file the manifest lists was rewritten on purpose (identification adds to ``results.json``)."""
    path = Path(folder) / MANIFEST
    doc = json.loads(path.read_text(encoding="utf-8"))
    doc["files"][changed] = _file_hash(Path(folder) / changed)
    write_json_atomic(path, doc)
