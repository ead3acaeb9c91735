"""Test helper: input documents edited as parsed dictionaries (never as TOML text) and written to a scratch
folder, with the shipped CORT hull files beside them.

A text replacement that no longer matches a shipped file does nothing and lets a test pass for the wrong
reason; a dictionary edit of a key path that does not exist fails loudly (:func:`edited`).
"""

from __future__ import annotations

import copy
import json
import math
import re
import tomllib
from pathlib import Path

from virtualrig.paths import scenarios_dir

DELETE = object()
"""An override value that removes the key."""


def shipped(name: str) -> dict:
    """The parsed document of a shipped scenario ``scenarios/NAME.toml`` (or ``scenarios/KIND/NAME.toml``)."""
    return tomllib.loads((scenarios_dir() / f"{name}.toml").read_text(encoding="utf-8"))


def edited(doc: dict, overrides: dict, *, must_exist: bool = False) -> dict:
    """``doc`` with ``overrides`` merged in: tables merge key by key, anything else replaces, :data:`DELETE`
    removes.  Removing a key that is not there raises (the edit would otherwise do nothing); with
    ``must_exist`` every overridden leaf must already be in ``doc``."""
    out = copy.deepcopy(doc)
    for key, value in overrides.items():
        if value is DELETE:
            if key not in out:
                raise KeyError(f"cannot delete {key!r}: not in the document")
            del out[key]
        elif isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = edited(out[key], value, must_exist=must_exist)
        else:
            if must_exist and key not in out:
                raise KeyError(f"cannot replace {key!r}: not in the document")
            out[key] = copy.deepcopy(value)
    return out


def shipped_scenario_document(name: str, overrides: dict | None = None) -> dict:
    """A shipped scenario's document with ``overrides`` merged in (:func:`edited`), as a programme condition
    would.  Relative paths stay relative to ``scenarios/``."""
    return edited(shipped(name), overrides or {})


_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(k: str) -> str:
    return k if _BARE_KEY.match(k) else json.dumps(k)


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(f"no TOML form for {type(v).__name__}")


def _is_table_array(v) -> bool:
    return isinstance(v, list) and bool(v) and all(isinstance(x, dict) for x in v)


def _table(doc: dict, path: list[str], lines: list[str]) -> None:
    for k, v in doc.items():
        if not isinstance(v, dict) and not _is_table_array(v):
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in doc.items():
        if isinstance(v, dict):
            lines.append("")
            lines.append("[" + ".".join(_key(p) for p in [*path, k]) + "]")
            _table(v, [*path, k], lines)
        elif _is_table_array(v):
            for item in v:
                lines.append("")
                lines.append("[[" + ".".join(_key(p) for p in [*path, k]) + "]]")
                _table(item, [*path, k], lines)


def toml_text(doc: dict) -> str:
    """``doc`` as TOML text (tables, arrays of tables, inline arrays; enough for the rig's input files)."""
    lines: list[str] = []
    _table(doc, [], lines)
    text = "\n".join(lines).lstrip("\n") + "\n"
    assert _same(tomllib.loads(text), doc), "the TOML writer lost something"
    return text


def _same(a, b) -> bool:
    """Equality of parsed documents, NaN equal to NaN."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def scenario_file(tmp: Path, doc: dict | str, name: str = "test.toml") -> Path:
    """Write ``doc`` (a parsed document, or TOML text written by the test itself) as ``tmp/name`` next to
    copies of the CORT hull files (``hulls/``); returns the path."""
    (tmp / "hulls").mkdir(exist_ok=True)
    for hull in ("cort.toml", "cort-model.toml"):
        (tmp / "hulls" / hull).write_text((scenarios_dir() / "hulls" / hull).read_text(encoding="utf-8"),
                                          encoding="utf-8")
    path = tmp / name
    path.write_text(doc if isinstance(doc, str) else toml_text(doc), encoding="utf-8")
    return path
