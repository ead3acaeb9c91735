"""The README's Python API example runs as written (in a scratch folder) and prints what it promises."""

from __future__ import annotations

import contextlib
import io
import os
import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"


def _api_example(heading: str = "## Python API") -> str:
    section = README.read_text(encoding="utf-8").split(heading, 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def _run_example(code: str, folder: Path) -> str:
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(code, str(README), "exec"), {"__name__": "readme_example"})
    finally:
        os.chdir(cwd)
    return out.getvalue()


@pytest.mark.slow
def test_readme_api_example_runs(tmp_path):
    printed = _run_example(_api_example(), tmp_path)
    assert "2-node" in printed and "Hz" in printed
    for method in ("log_decrement", "decaying_cosine", "magnification_displacement"):
        assert method in printed
    zetas = [float(z) for z in re.findall(r"zeta = ([0-9.]+) %", printed)]
    assert zetas and all(0.5 < z < 2.0 for z in zetas), printed  # the 1/100 model's 2-node ζ is about 1 %
    assert (tmp_path / "out" / "api-example" / "results.json").exists()


@pytest.mark.slow
def test_readme_real_data_example_runs(tmp_path):
    """The "bring your own" example: a rehearsal exported to UFF 58, imported with its layout and the model
    built from the scenario, identified without truth, saved as a measured-test folder."""
    printed = _run_example(_api_example("## Real test data: bring your own"), tmp_path)
    zetas = [float(z) for z in re.findall(r"zeta = ([0-9.]+) %", printed)]
    assert len(zetas) == 8 and all(0.5 < z < 2.0 for z in zetas), printed
    assert "m/s^2" in printed
    assert (tmp_path / "out" / "my-test" / "measured.nc").exists()
    assert (tmp_path / "out" / "my-test" / "model.json").exists()


def test_every_image_and_local_link_in_the_readme_exists():
    text = README.read_text(encoding="utf-8")
    targets = re.findall(r"\]\(([^)#:\s]+)(?:#[^)]*)?\)", text)
    assert any(t.endswith(".png") for t in targets)
    missing = [t for t in targets if not (README.parent / t).exists()]
    assert not missing, missing
    anchors = set(re.findall(r"\]\(#([^)]+)\)", text))
    headings = {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-")
                for h in re.findall(r"^#+ (.*)$", text, re.M)}
    assert anchors <= headings, anchors - headings
