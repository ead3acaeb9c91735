"""Bit-for-bit regression: three reduced scenarios hashed array by array and leaf by leaf.

This guards refactors that must not change what the rig computes (the layout of issue 11, later speed work).
Every array of ``timeseries.npz`` and ``truth.npz`` and every leaf of ``results.json`` (identification
included; the software versions left out; a list of numbers counts as one leaf, an array) is hashed; the
hashes are compared with ``tests/data/regression_hashes.json``.  A failure names the leaves that changed.

The hashes hold on one machine kind only (CPU family, numpy and BLAS builds, MuJoCo release): two x86-64
machines of this project's, an AMD EPYC and the one the first hashes were recorded on, differ in most leaves.
So the file keeps one set per machine kind (:func:`machine_kind`), and a machine whose kind has none compares
against the ``reference`` set, the kind CI ran on when the hashes were first recorded.  After a deliberate
behaviour change, or on a new toolchain, regenerate the current kind's set with::

    VIRTUALRIG_UPDATE_HASHES=1 python -m pytest tests/test_regression_bitwise.py

and say in the commit which leaves changed and why.  The leaves a change moved are then unknown on the other
kinds: they are stored as ``null`` there (compared again once someone records that kind), which the commit
also says.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
from pathlib import Path

import numpy as np
import pytest

from scenario_files import shipped_scenario_document
from virtualrig.description.scenario import scenario_from_dict
from virtualrig.paths import scenarios_dir
from virtualrig.studies.program import run_and_write

HASHES = Path(__file__).parent / "data" / "regression_hashes.json"

#: Three reduced conditions: in air; in water with radiation, per mode; at forward speed with sprung cargo.
CASES = {
    "air": ("cort-model-air", {
        "hull": {"segments": 10},
        "sequence": {"survey": {"duration": "12 s"}, "dwell": {"modes": [1, 3], "record_cycles": 4},
                     "decay": {"cycles": 8}},
    }),
    "water-radiation": ("cort-model-water", {
        "hull": {"segments": 10},
        "condition": {"water": {"j_factor": "townsin"}},
        "sequence": {"survey": {"duration": "12 s"}, "dwell": {"modes": [1, 2], "record_cycles": 4},
                     "decay": {"cycles": 8}},
    }),
    "speed-cargo": ("cort-full-scale", {
        "hull": {"segments": 10},
        "condition": {"froude_number": 0.12},
        "cargo": [{"kind": "liquid", "start": 0.3, "end": 0.6, "mass": "8000 t", "frequency": "2 Hz",
                   "damping_ratio": 0.05}],
        "sequence": {"survey": {"duration": "300 s"}, "dwell": {"modes": [1], "record_cycles": 4},
                     "decay": {"cycles": 8}},
    }),
}


def _leaves(value, prefix: str = ""):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _leaves(v, f"{prefix}.{k}" if prefix else str(k))
    elif isinstance(value, list) and any(isinstance(v, dict | list) for v in value):
        for k, v in enumerate(value):
            yield from _leaves(v, f"{prefix}[{k}]")
    else:
        yield prefix, value


def run_hashes(out: Path) -> dict[str, str]:
    """Hash of every array and JSON leaf of a run folder."""
    hashes = {}
    for name in ("timeseries.npz", "truth.npz"):
        with np.load(out / name, allow_pickle=False) as arrays:
            for key in sorted(arrays.files):
                a = np.ascontiguousarray(arrays[key])
                digest = hashlib.sha256(a.dtype.str.encode() + repr(a.shape).encode() + a.tobytes()).hexdigest()
                hashes[f"{name}:{key}"] = digest[:16]
    doc = json.loads((out / "results.json").read_text(encoding="utf-8"))
    doc.pop("software", None)
    doc.get("scenario", {}).pop("source", None)  # the scratch folder's path
    for key, value in _leaves(doc):
        hashes[f"results.json:{key}"] = hashlib.sha256(repr(value).encode()).hexdigest()[:16]
    return hashes


def machine_kind() -> str:
    """What the hashes depend on besides the code: the processor's model name and architecture."""
    model = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8").splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{platform.machine()} {model}".strip()


REFERENCE = "reference"
"""The set recorded first, on the machine kind CI ran on then (its model name was not recorded)."""


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(CASES))
def test_reduced_scenarios_are_bit_for_bit_unchanged(case, tmp_path):
    base, overrides = CASES[case]
    doc = shipped_scenario_document(base, overrides)
    scenario = scenario_from_dict(doc, source=f"regression:{case}", base_dir=scenarios_dir())
    run_and_write(scenario, tmp_path / case)
    got = run_hashes(tmp_path / case)
    stored = json.loads(HASHES.read_text(encoding="utf-8")) if HASHES.exists() else {}
    kind = machine_kind()
    if os.environ.get("VIRTUALRIG_UPDATE_HASHES"):
        stored.setdefault(kind, {})[case] = got
        HASHES.parent.mkdir(exist_ok=True)
        HASHES.write_text(json.dumps(stored, indent=1, sort_keys=True) + "\n", encoding="utf-8")
        pytest.skip(f"hashes regenerated for {kind!r}")
    expected = stored.get(kind, stored.get(REFERENCE, {})).get(case)
    assert expected is not None, f"no stored hashes for {case}: regenerate (see the module docstring)"
    assert not (got.keys() - expected.keys()) and not (expected.keys() - got.keys()), \
        f"leaves added {sorted(got.keys() - expected.keys())[:12]}, gone {sorted(expected.keys() - got.keys())[:12]}"
    changed = sorted(k for k, v in expected.items() if v is not None and v != got[k])
    assert not changed, f"{len(changed)} of {len(expected)} leaves changed, first: {changed[:12]}"
