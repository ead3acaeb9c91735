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


def write_figure_atomic(figure, path: str | Path, dpi: int = 110) -> Path:
    """Save a matplotlib figure as PNG atomically and close it."""
    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi, bbox_inches="tight")
    plt.close(figure)
    return write_bytes_atomic(path, buffer.getvalue())


def read_toml(path: str | Path, what: str) -> dict:
    """Parse a TOML input file; a missing or malformed file is an InputError naming it.

    Parameters
    ----------
    path
        The file.
    what
        What kind of file it is, for the message ("hull file", "scenario file").
    """
    try:
        return tomllib.loads(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(f"{what} not found", source=str(path)) from None
    except IsADirectoryError:
        raise InputError(f"must be a {what}, got a directory", source=str(path)) from None
    except PermissionError:
        raise InputError(f"{what} cannot be read: permission denied", source=str(path)) from None
    except UnicodeDecodeError as exc:
        raise InputError(f"must be a {what} in UTF-8 text, got bytes that are not ({exc.reason} at byte "
                         f"{exc.start})", source=str(path)) from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"is not valid TOML: {exc}", source=str(path)) from None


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
