"""One exception hierarchy for the whole rig.

Every error the package raises on purpose derives from :class:`VirtualrigError`, and also from the builtin
that best describes it, so that callers may catch either.  Messages follow the form
"what, where: must be X, got Y"; input errors name the file and the key.
"""

from __future__ import annotations

from difflib import get_close_matches


class VirtualrigError(Exception):
    """Base class of every error raised on purpose by virtualrig."""


class InputError(VirtualrigError, ValueError):
    """A hull, scenario or command-line value is missing, unknown or out of range.

    Parameters
    ----------
    message
        What is wrong and what was expected.
    source
        The file (or other origin) of the value, if any.
    key
        The dotted key of the value inside that file, if any.
    """

    def __init__(self, message: str, *, source: str | None = None, key: str | None = None):
        self.source = source
        self.key = key
        label = "option" if key and key.startswith("-") else "key"
        where = ", ".join(part for part in (source, f"{label} '{key}'" if key else None) if part)
        super().__init__(f"{where}: {message}" if where else message)


class ModelError(VirtualrigError, RuntimeError):
    """The MuJoCo model could not be built or linearised as asked."""


class SimulationError(VirtualrigError, RuntimeError):
    """A simulation diverged, raised MuJoCo warnings, or broke a physical limit."""


class SideProcessError(VirtualrigError, RuntimeError):
    """Work done in a side process (:mod:`virtualrig.cores`) failed; the message carries its error."""


def unknown_key_message(key: str, allowed: list[str] | tuple[str, ...] | set[str]) -> str:
    """Phrase an unknown-key complaint with a close-match suggestion.

    Parameters
    ----------
    key
        The key that was not recognised.
    allowed
        The keys that are recognised at that place.
    """
    close = get_close_matches(key, sorted(allowed), n=1)
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    return f"unknown key{hint}: must be one of {sorted(allowed)}, got '{key}'"
