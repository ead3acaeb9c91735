"""Where the shipped data lives: inside the wheel (``virtualrig/_data``) or, in a source checkout, at the
repository root."""

from __future__ import annotations

from pathlib import Path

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


def hull_file(name: str) -> Path:
    """A shipped hull file by name (``cort`` → ``scenarios/hulls/cort.toml``)."""
    return scenarios_dir() / "hulls" / f"{name}.toml"
