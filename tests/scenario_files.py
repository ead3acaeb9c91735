"""Test helper: scenario (and programme) files in a scratch folder, with the shipped CORT hull files beside them."""

from pathlib import Path

from virtualrig.paths import scenarios_dir


def scenario_file(tmp: Path, text: str, name: str = "test.toml") -> Path:
    """Write ``text`` as ``tmp/name`` next to copies of the CORT hull files (``hulls/``); returns the path."""
    (tmp / "hulls").mkdir(exist_ok=True)
    for hull in ("cort.toml", "cort-model.toml"):
        (tmp / "hulls" / hull).write_text((scenarios_dir() / "hulls" / hull).read_text(encoding="utf-8"),
                                          encoding="utf-8")
    path = tmp / name
    path.write_text(text, encoding="utf-8")
    return path


def shipped_scenario_document(name: str, overrides: dict | None = None) -> dict:
    """A shipped scenario's document (``scenarios/NAME.toml``) with ``overrides`` merged in, key by key
    (tables merge, anything else replaces), as a programme condition would.  Relative paths stay relative to
    ``scenarios/``."""
    from virtualrig.io import read_toml
    from virtualrig.studies.program import merge

    doc = read_toml(scenarios_dir() / f"{name}.toml", "scenario file")
    return merge(doc, overrides or {})
