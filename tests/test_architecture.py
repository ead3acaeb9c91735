"""The layout: read from the source with ``ast``, every import points down the data flow.

The stages, lowest first (a module may import from its own stage and any below it)::

    base (errors, constants, units, io, paths, spectral, manifest, progress) → description → physics → condition → model
      → excitation → rig → identify → output → studies → api, cli

``description``, ``physics`` and ``identify`` never import mujoco or rerun (they run on real data and in
any environment); rerun is imported in one module, argparse in the CLI only.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "src" / "virtualrig"

STAGES = ["base", "description", "physics", "condition", "model", "excitation", "rig", "identify", "output",
          "studies", "top"]
BASE = {"errors", "constants", "units", "plausibility", "io", "paths", "spectral", "manifest", "version", "progress",
        "cores"}
PURE = ("description", "physics", "identify")
LONG_MODULE = 500


def _modules() -> dict[str, Path]:
    out = {}
    for path in ROOT.rglob("*.py"):
        rel = path.relative_to(ROOT.parent).with_suffix("")
        parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
        out[".".join(parts)] = path
    return out


MODULES = _modules()


def _imports(path: Path) -> list[tuple[str, int]]:
    """Every module name an import statement in ``path`` names (inner imports included), with its line."""
    names = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names += [(a.name, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{path}:{node.lineno}: relative import (the package uses absolute imports)"
            names.append((node.module, node.lineno))
            names += [(f"{node.module}.{a.name}", node.lineno) for a in node.names]
    return names


def _internal_edges() -> dict[str, set[str]]:
    edges: dict[str, set[str]] = {m: set() for m in MODULES}
    for module, path in MODULES.items():
        for name, _ in _imports(path):
            while name and name not in MODULES:
                name = name.rpartition(".")[0]
            if name and name != module and not module.startswith(name + "."):
                edges[module].add(name)
    return edges


def _stage(module: str) -> str:
    parts = module.split(".")
    if len(parts) == 1:
        return "top"
    if parts[1] in BASE:
        return "base"
    return parts[1] if parts[1] in STAGES else "top"


def test_every_module_is_in_a_stage():
    for module in MODULES:
        if module != "virtualrig":
            assert module.split(".")[1] in BASE | set(STAGES) | {"api", "cli"}, f"{module}: in no stage"


def test_no_import_cycles_between_modules():
    edges = _internal_edges()
    index, low, stack, on_stack, cycles = {}, {}, [], set(), []

    def visit(v):  # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    sys.setrecursionlimit(10_000)
    for v in edges:
        if v not in index:
            visit(v)
    assert not cycles, f"import cycles: {cycles}"


def test_every_import_points_down_the_data_flow():
    climbs = []
    for module, targets in _internal_edges().items():
        if module == "virtualrig":
            continue  # the package's lazy re-export of the API
        for target in targets:
            if target == "virtualrig":
                continue
            if STAGES.index(_stage(target)) > STAGES.index(_stage(module)):
                climbs.append(f"{module} ({_stage(module)}) imports {target} ({_stage(target)})")
    assert not climbs, "\n".join(climbs)


@pytest.mark.parametrize("stage", PURE)
def test_pure_stages_import_neither_mujoco_nor_rerun(stage):
    offenders = [f"{m}:{line} imports {name}" for m, p in MODULES.items() if _stage(m) == stage
                 for name, line in _imports(p) if name.split(".")[0] in ("mujoco", "rerun")]
    assert not offenders, offenders


def test_pure_stages_load_without_mujoco_or_rerun_in_a_fresh_interpreter():
    """Not only no direct import: nothing they import pulls mujoco or rerun in either."""
    pure = sorted(m for m in MODULES if _stage(m) in PURE or _stage(m) == "base")
    code = ("import importlib, sys\n"
            f"for m in {pure!r}:\n    importlib.import_module(m)\n"
            "print(sorted(k for k in ('mujoco', 'rerun') if k in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_rerun_in_one_module_and_argparse_in_the_cli_only():
    def importers(package: str) -> set[str]:
        return {m for m, p in MODULES.items() for name, _ in _imports(p) if name.split(".")[0] == package}

    assert importers("rerun") == {"virtualrig.output.recording"}
    assert importers("argparse") == {"virtualrig.cli"}


def test_long_modules_say_why():
    for module, path in MODULES.items():
        text = path.read_text(encoding="utf-8")
        if text.count("\n") > LONG_MODULE:
            doc = ast.get_docstring(ast.parse(text)) or ""
            assert f"over {LONG_MODULE} lines because" in doc, f"{module}: {text.count(chr(10))} lines, no reason given"


def test_version_without_loading_mujoco_and_the_api_on_first_use():
    code = ("import sys, virtualrig\n"
            "assert virtualrig.__version__ and virtualrig.__version__ != '0+unknown', virtualrig.__version__\n"
            "assert 'mujoco' not in sys.modules  # import virtualrig stays light\n"
            "assert virtualrig.load_hull('cort').length > 0\n"
            "print(virtualrig.__version__)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip()


def test_identify_imports_its_names_on_first_use_whatever_was_imported_before():
    """``virtualrig.identify`` imports its names lazily; importing the submodule ``identify.decay`` first must
    leave the name ``decay`` the function, as an eager import did (the import system binds a submodule to its
    package's attribute of the same name)."""
    code = ("import sys, virtualrig.identify.decay, virtualrig.identify.data\n"
            "assert 'virtualrig.identify.pipeline' not in sys.modules\n"
            "from virtualrig.identify import decay, identify_run, load_run\n"
            "assert decay is sys.modules['virtualrig.identify.decay'].decay, decay\n"
            "import virtualrig.identify as identify\n"
            "assert identify.decay is decay and callable(identify_run) and callable(load_run)\n"
            "assert set(identify.__all__) <= set(dir(identify))\n"
            "print('ok')")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip() == "ok", out.stderr


def test_every_module_imports():
    """The fast lane touches every module: each imports on its own (optional capytaine aside, which
    :mod:`virtualrig.physics.bem` loads only when a BEM is asked for)."""
    code = ("import importlib\n"
            f"for m in {sorted(MODULES)!r}:\n    importlib.import_module(m)\n")
    subprocess.run([sys.executable, "-c", code], check=True)
