"""Output files, written whole or not at all (a temporary file in the same folder, then an atomic rename)."""

from __future__ import annotations

import io
import json
import os
import tempfile
import tomllib
from pathlib import Path

import numpy as np

from virtualrig.errors import InputError, unknown_key_message


def write_bytes_atomic(path: str | Path, payload: bytes) -> Path:
    """Write ``payload`` to ``path`` atomically; the folder must exist or be creatable."""

    def write(tmp: str) -> None:
        with open(tmp, "wb") as handle:
            handle.write(payload)

    return write_file_atomic(path, write)


NETCDF_ENGINE = "netcdf4"
"""The xarray backend every netCDF-4 file is written and read with: netCDF4-python, Unidata's own binding (its
wheels carry the C library).  On the default run's ``measured.nc`` (11 groups, 385 variables) it wrote in 0.42 s
and read in 0.33 s where h5netcdf took 2.4 s and 1.5–2.0 s, the difference being h5netcdf's per-variable
metadata work in Python; the files are the same netCDF-4 either way."""


def write_file_atomic(path: str | Path, write) -> Path:
    """Have ``write(tmp)`` write the file at the temporary path ``tmp`` (in the same folder), then rename it to
    ``path``: whole or not at all.  For writers that want a file name rather than bytes (netCDF through
    xarray: inside a Dask worker, xarray takes a distributed lock keyed by its target, which an in-memory
    buffer cannot be)."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        os.close(fd)
    except OSError as exc:
        raise InputError(f"cannot write there: {exc.strerror}", source=str(path)) from None
    try:
        write(tmp)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def write_text_atomic(path: str | Path, text: str) -> Path:
    """Write UTF-8 text atomically (see :func:`write_bytes_atomic`)."""
    return write_bytes_atomic(path, text.encode("utf-8"))


def write_json_atomic(path: str | Path, document) -> Path:
    """Write a JSON document (numpy values allowed) whole or not at all, as strict JSON: a NaN or an
    infinity, which strict readers refuse, is written as null (no value)."""
    try:
        text = json.dumps(document, indent=2, default=json_default, allow_nan=False)
    except ValueError:  # a non-finite float somewhere: write it as null
        text = json.dumps(_finite_or_none(json.loads(json.dumps(document, default=json_default))), indent=2,
                          allow_nan=False)
    return write_text_atomic(path, text)


def _finite_or_none(value):
    if isinstance(value, float):
        return value if np.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _finite_or_none(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_finite_or_none(v) for v in value]
    return value


def write_figure_atomic(figure, path: str | Path, dpi: int = 110, crop: bool = True) -> Path:
    """Save a matplotlib figure as PNG atomically and close it.  ``crop``: to the bounding box of what is drawn
    (``bbox_inches="tight"``, for a figure whose layout leaves things outside it), which draws the figure twice;
    a figure laid out to fit (constrained or tight layout) saves in one draw without it."""
    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi, bbox_inches="tight" if crop else None)
    plt.close(figure)
    return write_bytes_atomic(path, buffer.getvalue())


def read_text_input(path: str | Path, what: str) -> str:
    """The UTF-8 text of an input file; a missing, unreadable, binary file or a folder is an InputError naming
    it (``what`` says what kind of file it must be: "hull file", "run results")."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{what} not found", source=str(path)) from None
    except IsADirectoryError:
        raise InputError(f"must be a {what}, got a directory", source=str(path)) from None
    except PermissionError:
        raise InputError(f"{what} cannot be read: permission denied", source=str(path)) from None
    except UnicodeDecodeError as exc:
        raise InputError(f"must be a {what} in UTF-8 text, got bytes that are not ({exc.reason} at byte "
                         f"{exc.start})", source=str(path)) from None


def read_toml(path: str | Path, what: str) -> dict:
    """Parse a TOML input file; a missing or malformed file is an InputError naming it.

    Parameters
    ----------
    path
        The file.
    what
        What kind of file it is, for the message ("hull file", "scenario file").
    """
    text = read_text_input(path, what)
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"is not valid TOML: {exc}", source=str(path)) from None


def referenced_file(base_dir: str | Path | None, written: object, what: str, *, source: str, key: str) -> Path:
    """The file a key of an input file names (relative to ``base_dir``), which must exist: otherwise an
    InputError naming the referring file and key, not only the missing file.

    Parameters
    ----------
    base_dir
        The folder relative paths are taken from (the referring file's), or None.
    written
        The value as written in the file.
    what
        What the file must be ("hull file", "scenario file").
    source, key
        The referring file and its key.
    """
    if not isinstance(written, str) or not written:
        raise InputError(f"must be the path of a {what}, got {written!r}", source=source, key=key)
    path = Path(written)
    if not path.is_absolute() and base_dir is not None:
        path = Path(base_dir) / path
    path = path.resolve()
    if not path.exists():
        raise InputError(f"must name an existing {what}, got {written!r} ({path} not found)", source=source, key=key)
    if path.is_dir():
        raise InputError(f"must name a {what}, got the folder {path}", source=source, key=key)
    return path


def read_json(path: str | Path, what: str) -> dict:
    """Parse a JSON document strictly (no NaN or Infinity, which strict readers refuse); it must be an object.
    A missing, unreadable or malformed file is an InputError naming it.

    Parameters
    ----------
    path
        The file.
    what
        What kind of file it is, for the message ("run results", "modal model").
    """
    def refuse(constant):
        raise ValueError(f"{constant} is not JSON")

    text = read_text_input(path, what)
    try:
        doc = json.loads(text, parse_constant=refuse)
    except ValueError as exc:  # json.JSONDecodeError is one
        raise InputError(f"must be {what} in strict JSON, got text that is not ({exc})", source=str(path)) from None
    if not isinstance(doc, dict):
        raise InputError(f"must be {what} as a JSON object, got a {type(doc).__name__}", source=str(path))
    return doc


def json_default(value):
    """``json.dumps`` default for numpy scalars and arrays."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def check_document(data: dict, allowed: set[str], version: int, source: str) -> None:
    """The checks every input file (TOML) starts with: known top-level keys and ``schema_version``."""
    for key in data:
        if key not in allowed:
            raise InputError(unknown_key_message(key, allowed), source=source, key=key)
    if data.get("schema_version") != version:
        raise InputError(f"must be {version}, got {data.get('schema_version')!r}", source=source, key="schema_version")
