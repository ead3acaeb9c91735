"""Heave radiation of Lewis sections (Ursell–Tasai): checked against limits and relations the solver does not use."""

import numpy as np
import pytest

from virtualrig.constants import STANDARD_GRAVITY as G
from virtualrig.errors import InputError
from virtualrig.physics.lewis import lewis_added_mass
from virtualrig.physics.radiation import section_radiation, wave_source

RHO = 1025.0
SECTIONS = [(2.0, 1.0, np.pi / 4), (32.0, 9.0, 0.98), (20.0, 10.0, 0.7), (10.0, 10.0, 0.9)]
"""(B, T, σ): semicircle, a full ore-carrier section, a fine one, a deep one."""


def _omega(nu_half_beam: float, beam: float) -> float:
    return float(np.sqrt(nu_half_beam * G / (0.5 * beam)))


@pytest.mark.parametrize("nu", [0.3, 1.3, 4.0])
def test_wave_source_satisfies_the_free_surface_and_symmetry_conditions(nu):
    """ψ_c and ψ_s: ∂ψ/∂y = νψ on y = 0 (away from the origin) and ∂ψ/∂x = 0 on the centre plane."""
    x = np.array([0.2, 1.0, 2.5, 7.0])
    (c, s), (dc, ds) = wave_source(x - 1e-12j, nu)
    for value, deriv in ((c, dc), (s, ds)):
        assert -deriv.imag == pytest.approx(nu * value.real, rel=1e-9, abs=1e-12)
    (c, s), (dc, ds) = wave_source(1e-12 + 1j * np.array([-0.1, -1.0, -3.0]), nu)
    assert np.abs(dc.real).max() < 1e-8 and np.abs(ds.real).max() < 1e-8


@pytest.mark.parametrize(("beam", "draught", "sigma"), SECTIONS)
def test_high_frequency_limit_is_the_lewis_added_mass(beam, draught, sigma):
    """As ν → ∞ the free surface becomes φ = 0: m₃₃ → the closed-form Lewis value, b₃₃ → 0."""
    limit = lewis_added_mass(beam, draught, sigma, RHO)
    r = section_radiation(beam, draught, sigma, _omega(100.0, beam), RHO)
    assert r.added_mass == pytest.approx(limit, rel=0.01)
    assert r.damping / (RHO * r.omega * beam**2) < 1e-6
    far = section_radiation(beam, draught, sigma, _omega(1000.0, beam), RHO)
    assert abs(far.added_mass / limit - 1) < abs(r.added_mass / limit - 1)


def test_added_mass_is_continuous_where_the_solution_hands_over_to_its_high_frequency_form():
    beam, draught, sigma = 10.0, 10.0, 0.9
    nu_c = 600.0 / draught
    below, above = (section_radiation(beam, draught, sigma, float(np.sqrt(nu * G)), RHO).added_mass
                    for nu in (nu_c * (1 - 1e-6), nu_c * (1 + 1e-6)))
    assert above == pytest.approx(below, rel=1e-5)


@pytest.mark.parametrize(("beam", "draught", "sigma"), SECTIONS)
def test_low_frequency_damping_is_a_point_source_of_the_sections_width(beam, draught, sigma):
    """Long waves see a pulsating source of flux B·V; its two waves carry b₃₃ → ρ ω B² (to O(νb log νb))."""
    r = section_radiation(beam, draught, sigma, _omega(1e-5, beam), RHO)
    assert r.damping / (RHO * r.omega * beam**2) == pytest.approx(1.0, abs=5e-4)


@pytest.mark.parametrize(("beam", "draught", "sigma"), SECTIONS)
@pytest.mark.parametrize("nu_b", [0.2, 1.0, 3.0])
def test_pressure_damping_equals_the_radiated_wave_energy(beam, draught, sigma, nu_b):
    """b₃₃ from the pressure on the hull against the energy flux of the far-field waves, ρωπ²|a|²."""
    r = section_radiation(beam, draught, sigma, _omega(nu_b, beam), RHO)
    assert r.damping == pytest.approx(r.damping_far_field, rel=2e-3)
    assert r.residual < 0.01


@pytest.mark.slow
def test_added_mass_and_damping_satisfy_kramers_kronig_for_a_semicircle():
    """Causality: m(ω) − m(∞) = (2/π) PV ∫₀^∞ b(s)/(s² − ω²) ds, with m(∞) the Lewis value.

    The solver computes m and b independently at each frequency; only a right solution links them.
    """
    beam, draught, sigma = 2.0, 1.0, np.pi / 4
    m_inf = lewis_added_mass(beam, draught, sigma, RHO)
    s = np.linspace(1e-4, 1.0, 1500) ** 2 * _omega(40.0, beam)  # dense near 0, where b ~ ρ s B²
    b = np.array([section_radiation(beam, draught, sigma, w, RHO).damping for w in s])
    for nu_b in (0.5, 1.0, 2.0):
        omega = _omega(nu_b, beam)
        b_w = section_radiation(beam, draught, sigma, omega, RHO).damping
        integrand = (b - b_w) / (s**2 - omega**2)
        top = s[-1]
        pv = np.trapezoid(integrand, s) - b_w * np.log((top + omega) / (top - omega)) / (2 * omega)
        expected = section_radiation(beam, draught, sigma, omega, RHO).added_mass - m_inf
        assert 2 / np.pi * pv == pytest.approx(expected, rel=0.02, abs=0.01 * m_inf)


def test_bad_frequency_is_refused():
    with pytest.raises(InputError, match="frequency must be positive"):
        section_radiation(10.0, 5.0, 0.9, 0.0)


def test_rigid_heave_model_sits_at_its_own_frequency_with_the_sections_wave_damping():
    """The rigid 1/100 CORT in water with radiation, heave on its own model: the whole chain (sections → hull
    lines → MuJoCo model → modal model, at the frequency fixed point) against a closed-form one-DOF
    oscillator of the uniform hull: ω² = ρgB L/(M + L m₃₃(ω)), ζ_rad = L b₃₃(ω)/(2ω(M + L m₃₃(ω)))."""
    import tomllib

    from virtualrig.description.scenario import scenario_from_dict
    from virtualrig.model.condition_model import evaluated_condition
    from virtualrig.model.modal import mode_index
    from virtualrig.paths import scenarios_dir
    from virtualrig.studies.program_file import merge

    base = scenarios_dir() / "cort-model-air.toml"
    overrides = {"hull": {"rigid": True},
                 "condition": {"medium": "water", "water": {"area_coefficient": 0.926, "radiation": True}}}
    scenario = scenario_from_dict(merge(tomllib.loads(base.read_text(encoding="utf-8")), overrides), source="test",
                                  base_dir=base.parent)
    own = evaluated_condition(scenario, "heave", nodes=0)
    heave = mode_index(own.modal, "heave")
    hull = own.hull
    length, spring = hull.length, float(hull.buoyancy_spring.values[0])
    dry_mass = own.hull_model.model.body_mass.sum() - hull.added_mass.moments(0.0, length)[0]  # hull and exciters
    section = section_radiation(spring / (RHO * G), hull.draught, 0.926, own.omega, RHO)
    inertia = dry_mass + length * section.added_mass
    omega = np.sqrt(spring * length / inertia)
    assert own.omega == pytest.approx(omega, rel=1e-3)
    assert own.modal.omega[heave] == pytest.approx(own.omega, rel=1e-5)  # the fixed point
    zeta_radiation = own.modal.zeta_by_mechanism["hydrodynamic_radiation"][heave]
    assert zeta_radiation == pytest.approx(length * section.damping / (2 * omega * inertia), rel=2e-3)
    assert zeta_radiation > 0.1  # the waves matter at a ship model's heave frequency


@pytest.mark.slow
def test_water_command_tabulates_each_modes_own_model_and_draws_the_section(tmp_path, capsys):
    """`virtualrig water`: the waves damp the model's rigid-body modes and not its vibration; the survey's
    model, evaluated at the 2-node mode with the scenario's (BEM) J, is that mode's own model exactly."""
    import json

    from virtualrig.cli import main
    from virtualrig.paths import scenarios_dir

    pytest.importorskip("capytaine")
    assert main(["water", str(scenarios_dir() / "cort-model-water.toml"), "--out", str(tmp_path)]) == 0
    assert "J BEM" in capsys.readouterr().out
    study = json.loads((tmp_path / "water.json").read_text())
    rows = {r["label"]: r for r in study["modes"]}
    assert rows["heave"]["zeta_radiation"] > 0.1 and rows["2-node"]["zeta_radiation"] < 1e-3
    shares = [rows[f"{k}-node"]["zeta_radiation"] for k in range(2, 7)]
    assert shares == sorted(shares, reverse=True)
    assert rows["2-node"]["frequency_hz_bem"] == pytest.approx(rows["2-node"]["survey_model_frequency_hz"], rel=1e-9)
    assert (tmp_path / "water.png").stat().st_size > 10_000
