"""Programme files (schema version 1): a base scenario and its conditions (overrides of it), and the
components to separate by comparing them (SSC-306 section 3.3.4).  Read and checked here, every condition's
scenario included, before anything runs."""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path

from virtualrig.description.scenario import check_header, scenario_from_dict
from virtualrig.errors import InputError, unknown_key_message
from virtualrig.io import read_toml, referenced_file

SCHEMA_VERSION = 1


COMPONENT_KINDS = ("structural", "hydrodynamic", "cargo", "forward_speed")


_TOP = {"schema_version", "name", "title", "notes", "base", "workers", "conditions", "components", "spring_test"}


_CONDITION_KEYS = {"name", "description", "overrides"}


_COMPONENT_KEYS = {"name", "kind", "with", "without"}


@dataclass(frozen=True)
class Condition:
    """One test condition: a name and the overrides it applies to the base scenario document."""

    name: str
    description: str
    overrides: dict


@dataclass(frozen=True)
class Component:
    """One damping component and the conditions it is separated from."""

    name: str
    kind: str
    with_condition: str
    without_condition: str | None


@dataclass(frozen=True)
class Program:
    """A test programme, as read from a programme file."""

    name: str
    title: str
    source: str
    base: dict
    base_dir: Path
    conditions: tuple[Condition, ...]
    components: tuple[Component, ...]
    workers: int = 2
    spring_test: dict = field(default_factory=dict)
    notes: str = ""

    def condition(self, name: str) -> Condition:
        """The condition called ``name``."""
        for c in self.conditions:
            if c.name == name:
                return c
        raise InputError(f"no condition {name!r} in the programme", source=self.source)


def merge(base: dict, overrides: dict) -> dict:
    """Deep merge of TOML documents: tables merge key by key, anything else (arrays included) replaces."""
    out = copy.deepcopy(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def load_program(path: str | Path) -> Program:
    """Read and check a programme file; every condition's scenario is checked too, before anything runs."""
    path = Path(path)
    source = str(path)
    data = read_toml(path, "programme file")
    name = check_header(data, _TOP, SCHEMA_VERSION, source)
    if "base" not in data:
        raise InputError("is required (the scenario every condition starts from, relative to this file)",
                         source=source, key="base")
    base_path = referenced_file(path.parent, data["base"], "scenario file", source=source, key="base")
    base = read_toml(base_path, "scenario file")
    workers = data.get("workers", 2)
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise InputError(f"must be a positive number of processes, got {workers!r}", source=source, key="workers")

    conditions = []
    for i, raw in enumerate(data.get("conditions", [])):
        key = f"conditions[{i}]"
        if not isinstance(raw, dict):
            raise InputError(f"must be a table, got {raw!r}", source=source, key=key)
        for k in raw:
            if k not in _CONDITION_KEYS:
                raise InputError(unknown_key_message(k, _CONDITION_KEYS), source=source, key=f"{key}.{k}")
        cname = raw.get("name")
        if not isinstance(cname, str) or not cname.replace("-", "").replace("_", "").isalnum():
            raise InputError(f"must be a name of letters, digits, '-' and '_', got {cname!r}", source=source,
                             key=f"{key}.name")
        if any(c.name == cname for c in conditions):
            raise InputError(f"must be unique, got {cname!r} twice", source=source, key=f"{key}.name")
        overrides = raw.get("overrides", {})
        if not isinstance(overrides, dict):
            raise InputError(f"must be a table of scenario keys, got {overrides!r}", source=source,
                             key=f"{key}.overrides")
        condition = Condition(cname, str(raw.get("description", cname)), overrides)
        doc = condition_document(base, condition)
        scenario_from_dict(doc, source=f"{source} [condition {cname}]", base_dir=base_path.parent)
        conditions.append(condition)
    if not conditions:
        raise InputError("must list at least one condition ([[conditions]])", source=source, key="conditions")

    names = {c.name for c in conditions}
    components = []
    for i, raw in enumerate(data.get("components", [])):
        key = f"components[{i}]"
        for k in raw:
            if k not in _COMPONENT_KEYS:
                raise InputError(unknown_key_message(k, _COMPONENT_KEYS), source=source, key=f"{key}.{k}")
        kind = raw.get("kind")
        if kind not in COMPONENT_KINDS:
            raise InputError(f"must be one of {list(COMPONENT_KINDS)}, got {kind!r}", source=source, key=f"{key}.kind")
        with_c, without_c = raw.get("with"), raw.get("without")
        if with_c not in names:
            raise InputError(f"must name a condition ({sorted(names)}), got {with_c!r}", source=source,
                             key=f"{key}.with")
        rigid_with = bool(condition_document(base, next(c for c in conditions if c.name == with_c))
                          .get("hull", {}).get("rigid", False))
        optional = kind == "structural" or (kind == "hydrodynamic" and rigid_with)
        if not (optional and without_c is None) and without_c not in names:
            raise InputError(f"must name a condition ({sorted(names)})"
                             + (" (it may be left out only for a rigid model in water)" if kind == "hydrodynamic" else "")
                             + f", got {without_c!r}", source=source, key=f"{key}.without")
        components.append(Component(str(raw.get("name", kind)), kind, with_c, without_c))
    spring = data.get("spring_test", {})
    return Program(name=name, title=str(data.get("title", name)), source=source, base=base,
                   base_dir=base_path.parent, conditions=tuple(conditions), components=tuple(components),
                   workers=workers, spring_test=spring, notes=str(data.get("notes", "")))


def condition_document(base: dict, condition: Condition) -> dict:
    """The scenario document of a condition: the base with the condition's overrides, named after both."""
    doc = merge(base, condition.overrides)
    doc["name"] = f"{base.get('name', 'scenario')}-{condition.name}"
    doc["title"] = f"{base.get('title', base.get('name', ''))}: {condition.description}"
    return doc
