"""Where the shipped data lives: inside the wheel (``virtualrig/_data``) or, in a source checkout, at the
repository root."""

from __future__ import annotations

import os
from pathlib import Path

from virtualrig.errors import InputError

_PACKAGE = Path(__file__).resolve().parent


def data_root() -> Path:
    """The folder that holds ``scenarios/`` and ``mjcf/``."""
    packaged = _PACKAGE / "_data"
    if (packaged / "mjcf").is_dir():
        return packaged
    return _PACKAGE.parent.parent


def mjcf_dir() -> Path:
    """The hand-written and generated MJCF."""
    return data_root() / "mjcf"


def scenarios_dir() -> Path:
    """Scenario, hull and program files."""
    return data_root() / "scenarios"


CACHE_ENV = "VIRTUALRIG_CACHE_DIR"
"""Environment variable naming the folder for computed tables that are expensive to rebuild (default
``~/.cache/virtualrig``); deleting it costs only time."""


def cache_dir(kind: str) -> Path:
    """The cache folder for one kind of computed table (created on demand by its writer)."""
    root = os.environ.get(CACHE_ENV) or Path.home() / ".cache" / "virtualrig"
    return Path(root) / kind


def hull_file(name: str) -> Path:
    """A shipped hull file by name (``cort`` → ``scenarios/hulls/cort.toml``)."""
    return scenarios_dir() / "hulls" / f"{name}.toml"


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
