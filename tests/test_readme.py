"""The README's Python API example runs as written (in a scratch folder) and prints what it promises."""

from __future__ import annotations

import contextlib
import io
import os
import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"


def _api_example() -> str:
    section = README.read_text(encoding="utf-8").split("## Python API", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


@pytest.mark.slow
def test_readme_api_example_runs(tmp_path):
    code = _api_example()
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(code, str(README), "exec"), {"__name__": "readme_example"})
    finally:
        os.chdir(cwd)
    printed = out.getvalue()
    assert "2-node" in printed and "Hz" in printed
    for method in ("log_decrement", "decaying_cosine", "magnification_displacement"):
        assert method in printed
    zetas = [float(z) for z in re.findall(r"zeta = ([0-9.]+) %", printed)]
    assert zetas and all(0.5 < z < 2.0 for z in zetas), printed  # the 1/100 model's 2-node ζ is about 1 %
    assert (tmp_path / "out" / "api-example" / "results.json").exists()
