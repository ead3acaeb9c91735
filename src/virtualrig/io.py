"""Output files, written whole or not at all (a temporary file in the same folder, then an atomic rename).

A stop (SIGINT, SIGTERM) never leaves a temporary file behind.  In the main thread a stop that arrives while a
file is being written waits until the file is whole, then goes on as it would have: the handlers of the command
line raise an exception, and an exception raised inside a library's writer is not safe (xarray's netCDF writer,
interrupted inside one of its locks' ``__exit__``, keeps the lock and deadlocks on it when it closes the file, in
about one stop in five during a write, measured).  A side process (:mod:`virtualrig.cores`) ends at once
instead, after removing the temporary files of the writes it was in the middle of
(:func:`end_at_once_on_sigterm`).
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import secrets
import signal
import threading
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
    """Have ``write(tmp)`` write the file at the temporary path ``tmp`` (``.NAME.*.tmp`` in the same folder),
    then rename it to ``path``: whole or not at all.  For writers that want a file name rather than bytes
    (netCDF through xarray: inside a Dask worker, xarray takes a distributed lock keyed by its target, which an
    in-memory buffer cannot be).  A stop while it writes waits for the end of the write (see the module's
    note)."""
    path = Path(path)
    with stops_held(), scratch_file(path.parent, path.name) as tmp:
        write(str(tmp))
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    return path


@contextlib.contextmanager
def scratch_file(folder: str | Path, name: str):
    """A new empty file ``folder/.NAME.*.tmp`` for the ``with`` block, removed at its end (unless renamed
    away) and by a stop that ends the process at once (:func:`end_at_once_on_sigterm`)."""
    tmp = _new_partial_file(Path(folder) / name)
    try:
        yield tmp
    finally:
        tmp.unlink(missing_ok=True)
        _PARTIAL_FILES.discard(tmp)


_PARTIAL_FILES: set[Path] = set()
"""The temporary files of the writes in progress in this process (any thread)."""

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)
"""The signals that stop a command (Ctrl-C, a kill)."""

STOPPED_STATUS = 128 + signal.SIGTERM
"""The exit status of a process that a SIGTERM ends at once (:func:`end_at_once_on_sigterm`)."""

_stops_wait_for_writes = True
"""Whether a stop in the main thread waits for the file being written; False in a process that a stop ends at
once (:func:`end_at_once_on_sigterm`)."""


def _new_partial_file(path: Path) -> Path:
    """A new empty temporary file for ``path``, known to :func:`remove_partial_files` before it exists (a stop
    that ends the process between its creation and its registration would leave it behind)."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        while True:
            tmp = path.parent / f".{path.name}.{secrets.token_hex(4)}.tmp"
            _PARTIAL_FILES.add(tmp)
            try:
                os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
                return tmp
            except BaseException as exc:
                _PARTIAL_FILES.discard(tmp)
                if not isinstance(exc, FileExistsError):  # a name taken: draw another
                    raise
    except OSError as exc:
        raise InputError(f"cannot write there: {exc.strerror}", source=str(path)) from None


def remove_partial_files() -> None:
    """Remove the temporary files of the writes in progress (for a process about to end by force)."""
    for tmp in list(_PARTIAL_FILES):
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)


def end_at_once_on_sigterm() -> None:
    """From now on a SIGTERM ends this process at once with exit :data:`STOPPED_STATUS`, removing the temporary files of
    the writes it was in the middle of; no code of the process runs after it, so no library is left to unwind
    from an exception where it cannot (see the module's note).  For a side process, whose parent decides when
    it ends; call it in the process's main thread."""
    global _stops_wait_for_writes

    def end(signum, frame):
        remove_partial_files()
        os._exit(STOPPED_STATUS)

    _stops_wait_for_writes = False
    signal.signal(signal.SIGTERM, end)


@contextlib.contextmanager
def stops_held():
    """In the main thread, hold back SIGINT and SIGTERM (those with a handler of Python's, or the default
    action) until the block ends, then deliver them: whatever they do (raise, end the process) they do after
    the block, not from inside a library that cannot unwind from them (see the module's note).  Elsewhere, and
    where a stop ends the process at once, nothing is held."""
    if not _stops_wait_for_writes or threading.current_thread() is not threading.main_thread():
        yield
        return
    arrived: list[int] = []
    previous = {}
    try:
        for signum in STOP_SIGNALS:
            handler = signal.getsignal(signum)
            if handler is signal.SIG_IGN or handler is None:  # ignored, or set outside Python: left alone
                continue
            previous[signum] = signal.signal(signum, lambda number, frame: arrived.append(number))
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
        for signum in dict.fromkeys(arrived):
            signal.raise_signal(signum)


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
