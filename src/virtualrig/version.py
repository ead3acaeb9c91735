"""The installed package's version (from its metadata; a source tree without an install says so)."""

from __future__ import annotations

from importlib import metadata

try:
    VERSION = metadata.version("virtualrig")
except metadata.PackageNotFoundError:  # a source tree on sys.path without an install
    VERSION = "0+unknown"
