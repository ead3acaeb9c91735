"""The figures (issue 17): labels and units, legends that cover no data, scales that show what matters.  What
matplotlib can tell is checked after drawing; the run's figures on a short run of the default scenario."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from virtualrig.identify.decay import decaying_cosine_fit  # noqa: E402
from virtualrig.identify.figures import draw_damping, draw_decay_fits  # noqa: E402
from virtualrig.identify.methods import DecayTrace  # noqa: E402
from virtualrig.output.figures import scaled  # noqa: E402
from virtualrig.output.program_figures import draw_components, draw_damping_frequency  # noqa: E402


def _boxes(fig):
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    axes = [ax.get_window_extent(renderer) for ax in fig.axes if ax.get_visible()]
    legends = [lg.get_window_extent(renderer) for lg in fig.legends]
    legends += [ax.get_legend().get_window_extent(renderer) for ax in fig.axes if ax.get_legend()]
    return axes, legends


def _no_legend_over_an_axes(fig):
    axes, legends = _boxes(fig)
    assert legends, "no legend"
    for legend in legends:
        for box in axes:
            assert not legend.overlaps(box), (legend, box)


def _estimate(method, zeta, half, scored_on="decay"):
    return {"method": method, "zeta": zeta, "interval": [zeta - half, zeta + half], "scored_on": scored_on}


def _identification(poorly_observed_mode=2):
    modes = []
    for mode, truth in ((1, 0.010), (2, 0.014), (3, 0.20)):
        modes.append({"mode": mode, "label": f"{mode + 1}-node", "truth_zeta": truth,
                      "truth_zeta_by_phase": {"decay": truth, "dwell": 1.003 * truth, "survey": 1.01 * truth},
                      "observability": {"poorly_observed": mode == poorly_observed_mode},
                      "methods": [_estimate("log_decrement", 1.01 * truth, 0.02 * truth),
                                  _estimate("half_power", 1.02 * truth, 0.05 * truth, "survey")]})
    return {"modes": modes, "rigid_body": []}


def test_scaled_units_put_values_between_one_and_a_thousand():
    assert scaled(np.array([3e-5, -2e-5]), "m") == (1e-6, "µm")
    assert scaled(np.array([0.004]), "m/s²") == (1e-3, "mm/s²")
    assert scaled(np.array([2.5]), "m") == (1.0, "m")
    assert scaled(np.array([4e-11]), "m") == (1e-9, "nm")
    assert scaled(np.zeros(3), "m") == (1.0, "m")


def test_the_damping_figure_shows_errors_against_the_truth_and_marks_the_poorly_observed_mode():
    fig = draw_damping(_identification())
    top, errors = fig.axes[:2]
    assert top.get_yscale() == "log" and "ζ (%)" in top.get_ylabel()
    assert "error" in errors.get_ylabel() and "(%)" in errors.get_ylabel()
    # errors: log decrement +1 %, half power against the survey's truth (1.01): +0.99 %
    plotted = sorted(float(y) for line in errors.lines for y in np.atleast_1d(line.get_ydata()) if np.isfinite(y))
    assert pytest.approx(1.0, abs=1e-9) in plotted and pytest.approx(100 * (1.02 / 1.01 - 1), abs=1e-9) in plotted
    assert any(t.get_text() == "poorly observed" for t in top.texts)
    _no_legend_over_an_axes(fig)
    plt.close(fig)


def test_the_damping_figure_of_a_measured_test_has_no_error_panel():
    ident = _identification(None)
    for m in ident["modes"]:
        m["truth_zeta"] = None
        m.pop("truth_zeta_by_phase")
    fig = draw_damping(ident)
    assert len(fig.axes) == 1 and "no truth" in fig.axes[0].get_title()
    plt.close(fig)


def test_decay_fits_are_straight_lines_on_a_log_amplitude_axis():
    omega, zeta = 2 * np.pi * 3.0, 0.02
    t = np.linspace(0.3, 8.0, 4000)
    y = 5e-3 * np.exp(-zeta * omega * t) * np.cos(omega * t)
    fit = decaying_cosine_fit(t, y, omega, 0.01)
    fig = draw_decay_fits([DecayTrace(1, t, y, fit, omega, "modal filter on the bending moments")])
    ax = fig.axes[0]
    assert ax.get_yscale() == "log" and "η" in ax.get_ylabel()
    envelope = ax.lines[1].get_ydata()
    assert envelope[0] == pytest.approx(1.0) and np.all(np.diff(np.log(envelope)) < 0)
    assert any("bending moments" in t.get_text() and "ζ = 2.000 %" in t.get_text() for t in ax.texts)
    assert any("decaying-cosine" in t.get_text() for t in fig.axes[0].get_legend().get_texts())
    plt.close(fig)


def _programme():
    conditions = []
    for k, name in enumerate(("air", "water")):
        conditions.append({"name": name, "modes": [
            {"frequency_hz": f, "zeta_by_method": {"decaying_cosine": z}, "zeta_sd": 0.01 * z, "truth_zeta": z}
            for f, z in ((1.1, 0.25 - 0.1 * k), (3.5, 0.010 + 0.005 * k), (9.4, 0.007 + 0.004 * k))]})
    components = [{"name": f"component {k}", "verdict": "separated", "modes": [
        {"label": f"{n}-node", "measured": 0.01 * n, "measured_sd": 0.001, "truth": 0.0101 * n} for n in (2, 3, 4)]}
        for k in range(5)]
    return {"name": "test", "separation_method": "decaying_cosine", "conditions": conditions, "components": components}


def test_the_programme_damping_figure_is_log_log_with_the_truth_in_the_legend():
    fig = draw_damping_frequency(_programme())
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    names = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "air: truth" in names and "water: truth" in names
    _no_legend_over_an_axes(fig)
    plt.close(fig)


def test_a_decay_fit_that_found_no_decay_is_named_not_drawn_on_the_log_axis():
    """A condition whose decay fit gave ζ ≤ 0 (the C6-S-85a programme's beating container mode did) drew a
    negative error bar and stopped the programme's report (the C6-S-85a grain's 5-node decay, a friction decay,
    read −5.1 %); now the point is left off the log axis and the legend says how many were."""
    doc = _programme()
    doc["conditions"][1]["modes"][2]["zeta_by_method"]["decaying_cosine"] = -0.002
    fig = draw_damping_frequency(doc)
    names = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert any(n.startswith("water: identified") and n.endswith("1 at ζ ≤ 0 not drawn") for n in names)
    plt.close(fig)


def test_five_components_are_two_rows_with_one_legend_that_covers_nothing():
    fig = draw_components(_programme())
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 5
    width, height = fig.get_size_inches()
    assert width < 2.5 * height  # not a 2212 × 452 px strip
    _no_legend_over_an_axes(fig)
    assert all(ax.get_legend() is None for ax in visible)
    bars = [c for c in visible[0].containers if hasattr(c, "errorbar") and c.errorbar is not None]
    assert bars, "separated values carry their intervals"
    plt.close(fig)


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    from scenario_files import edited, scenario_file, shipped
    from virtualrig.description.scenario import load_scenario
    from virtualrig.rig.experiment import run_experiment

    tmp = tmp_path_factory.mktemp("figures")
    path = scenario_file(tmp, edited(shipped("cort-model-air"), {
        "hull": {"segments": 12}, "sequence": {"survey": {"duration": "20 s"}, "dwell": {"record_cycles": 6},
                                               "decay": {"cycles": 30}}}))
    return run_experiment(load_scenario(path))


@pytest.mark.slow
def test_the_run_figures(short_run):
    from virtualrig.output.figures import draw_decay, draw_dwell, draw_frf, draw_shapes

    exp = short_run
    fig = draw_frf(exp)
    mobility, phase, coherence = fig.axes
    assert "m/s/N" in mobility.get_ylabel() and phase.get_ylabel() == "phase (deg)"
    assert coherence.get_ylabel() == "coherence" and coherence.get_ylim()[1] <= 1.1
    names = [t.get_text() for t in mobility.get_legend().get_texts()]
    assert [n.split()[0] for n in names] == ["A", "B", "C", "D", "E"]
    _no_legend_over_an_axes(fig)
    plt.close(fig)

    fig = draw_shapes(exp)
    assert {ax.get_ylim() for ax in fig.axes} == {(-1.3, 1.3)}
    plt.close(fig)

    for draw, unit in ((draw_dwell, "/s²"), (draw_decay, "m)")):
        fig = draw(exp)
        fig.canvas.draw()
        for ax, mode in zip(fig.axes, exp.scenario.sequence.dwell_modes, strict=True):
            assert f"{mode + 1}-node" in ax.get_ylabel() and "Hz" in ax.get_ylabel() and unit in ax.get_ylabel()
            assert ax.yaxis.get_offset_text().get_text() == ""  # no "1e-5" over the panel above
            peak = max(abs(v) for line in ax.lines for v in np.atleast_1d(line.get_ydata()))
            assert 1.0 <= peak < 1000.0
            # The station shown is where the mode deflects most, by its shape: never one near its node.
            modal = exp.modal_driven
            shape = np.abs(modal.deflection_at(np.array(exp.survey["stations"]))[:, modal.flexible_index(mode)])
            station = next(t.get_text() for t in ax.texts if t.get_text().startswith("station"))
            assert station.split()[1] == "ABCDE"[int(np.argmax(shape))]
        plt.close(fig)
