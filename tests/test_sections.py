"""Hull sections beyond Lewis forms: close-fit maps of measured offsets, per-station draught and area
coefficient, and the water model built from them.

The independent check is a panel method written here (constant-strength Rankine sources on the double body,
the φ = 0 free surface as an odd image), which shares nothing with the conformal maps: it solves the
high-frequency heave problem on the contour as drawn.  Closed forms (the semicircle, the Lewis formula) and
the energy balance of the radiated waves check the rest.
"""

from __future__ import annotations

import numpy as np
import pytest

from virtualrig.constants import STANDARD_GRAVITY as G
from virtualrig.description.hull import end_warnings
from virtualrig.description.hull_file import hull_from_dict
from virtualrig.description.water_setup import WaterSetup
from virtualrig.errors import InputError
from virtualrig.physics.lewis import lewis_added_mass, lewis_coefficients, lewis_map
from virtualrig.physics.radiation import map_radiation
from virtualrig.physics.section_map import close_fit_map
from virtualrig.physics.water import water_lines

RHO = 1025.0


def panel_added_mass(contour: np.ndarray, density: float = RHO) -> float:
    """High-frequency heave added mass per length (kg/m) of the half section ``contour`` ((y, z) from the port
    to the starboard waterline through the keel), by constant source panels on the section and its mirror
    image above the waterline (the double body translating vertically; φ = 0 on z = 0 by symmetry)."""
    upper = contour[::-1].copy()
    upper[:, 1] *= -1.0
    points = np.vstack([contour, upper[1:-1]])
    start, end = points, np.roll(points, -1, axis=0)
    middle, chord = 0.5 * (start + end), end - start
    length = np.hypot(chord[:, 0], chord[:, 1])
    tangent = chord / length[:, None]
    normal = np.column_stack([tangent[:, 1], -tangent[:, 0]])
    if 0.5 * np.sum(start[:, 0] * end[:, 1] - end[:, 0] * start[:, 1]) < 0:
        normal = -normal  # out of the body
    nodes, weights = np.polynomial.legendre.leggauss(8)
    n = len(middle)
    velocity, potential = np.zeros((n, n)), np.zeros((n, n))
    for j in range(n):
        s = 0.5 * (nodes + 1.0) * length[j]
        q = start[j][None, :] + s[:, None] * tangent[j][None, :]
        r = middle[:, None, :] - q[None, :, :]
        r2 = np.sum(r**2, axis=2)
        w = 0.5 * length[j] * weights
        potential[:, j] = np.sum(0.5 * np.log(r2) * w, axis=1) / (2 * np.pi)
        velocity[:, j] = np.sum(np.sum(r / r2[:, :, None] * normal[:, None, :], axis=2) * w, axis=1) / (2 * np.pi)
        half = 0.5 * length[j]
        velocity[j, j] = 0.5
        potential[j, j] = (2 * half * np.log(half) - 2 * half) / (2 * np.pi)
    strength = np.linalg.solve(velocity, normal[:, 1])
    phi = potential @ strength
    return float(-density * np.sum(phi * normal[:, 1] * length) / 2)


def _rectangle_offsets(half_beam: float, draught: float, per_side: int = 10) -> tuple[np.ndarray, np.ndarray]:
    """Offsets of a rectangular section, waterline to keel: down the side, then along the bottom."""
    y = np.concatenate([np.full(per_side, half_beam), np.linspace(half_beam, 0.0, per_side + 1)])
    z = np.concatenate([-np.linspace(0.0, draught, per_side, endpoint=False), np.full(per_side + 1, -draught)])
    return y, z


def _rectangle_contour(half_beam: float, draught: float, n: int) -> np.ndarray:
    y = np.concatenate([np.full(n, -half_beam), np.linspace(-half_beam, half_beam, 2 * n + 1)[:-1],
                        np.full(n + 1, half_beam)])
    z = np.concatenate([np.linspace(0.0, -draught, n, endpoint=False), np.full(2 * n, -draught),
                        np.linspace(-draught, 0.0, n + 1)])
    return np.column_stack([y, z])


def test_the_panel_method_itself_meets_the_semicircle_and_a_lewis_form():
    """The independent solver first: πρa²/2 for a semicircle within 0.2 % (1600 panels on the double body), and
    the closed-form Lewis value within 0.1 % (800)."""
    theta = np.linspace(-np.pi, 0.0, 801)
    assert panel_added_mass(np.column_stack([np.cos(theta), np.sin(theta)])) == pytest.approx(np.pi * RHO / 2,
                                                                                               rel=2e-3)
    section = lewis_map(16.0, 9.0, 0.98)
    assert panel_added_mass(section.contour(200)) == pytest.approx(lewis_added_mass(32.0, 9.0, 0.98, RHO), rel=1e-3)


def test_close_fit_of_a_lewis_forms_offsets_is_that_lewis_form():
    """25 offsets of a Lewis section: the fit finds a₁, a₃ within 10⁻³ and leaves the rest below 10⁻⁴; its
    m∞ is the closed-form Lewis value within 0.02 %."""
    a1, a3 = lewis_coefficients(16.0, 9.0, 0.98)
    points = lewis_map(16.0, 9.0, 0.98).z(np.exp(1j * np.linspace(0.0, -0.5 * np.pi, 25)))
    fitted = close_fit_map(points.real, points.imag)
    assert fitted.coefficients[0] == pytest.approx(a1, abs=1e-3)
    assert fitted.coefficients[1] == pytest.approx(a3, abs=1e-3)
    assert np.max(np.abs(fitted.coefficients[2:])) < 1e-4
    assert fitted.half_beam == pytest.approx(16.0, rel=1e-12) and fitted.draught == pytest.approx(9.0, rel=1e-12)
    assert fitted.added_mass(RHO) == pytest.approx(lewis_added_mass(32.0, 9.0, 0.98, RHO), rel=2e-4)


@pytest.mark.parametrize("beam_to_draught", [1.0, 2.0, 4.0])
def test_close_fit_rectangle_against_the_panel_solution_of_the_true_rectangle(beam_to_draught):
    """A rectangle of B/T = 1, 2, 4 from 21 offsets: the map's m∞ formula equals the panel solution on the map's
    own contour within 0.1 % (the formula is right), and the true rectangle (panels on the sharp corners)
    within 0.6 % (the map rounds the corners a little).  The Lewis form of the fullest section a Lewis map
    allows there (σ = 0.99) carries 7 to 10 % less: what the issue found for boxy sections."""
    draught = 2.0
    half_beam = 0.5 * beam_to_draught * draught
    fitted = close_fit_map(*_rectangle_offsets(half_beam, draught))
    assert fitted.fit_error < 1e-3 * draught
    assert fitted.area() == pytest.approx(2 * half_beam * draught, rel=2e-3)
    closed = fitted.added_mass(RHO)
    assert closed == pytest.approx(panel_added_mass(fitted.contour(200)), rel=1e-3)
    true = panel_added_mass(_rectangle_contour(half_beam, draught, 120))
    assert closed == pytest.approx(true, rel=6e-3)
    lewis = lewis_added_mass(2 * half_beam, draught, 0.99, RHO)
    assert 0.90 < lewis / true < 0.935


@pytest.mark.parametrize("nu_half_beam", [0.1, 0.5, 1.0, 1.71, 3.0, 6.0])
def test_close_fit_radiation_balances_the_wave_energy_and_meets_both_limits(nu_half_beam):
    """A rectangle B/T = 2 heaving at ω: the pressure damping equals the far-field energy flux within 0.3 % (or
    10⁻⁴ ρωB² where the waves all but vanish), the
    body condition is met within 1 %, and above ν b = 100 the added mass is the map's m∞ within 1 %.  νb = 1.71
    is where a source distribution on this contour (Frank's method) has its first irregular frequency
    (k = π/B, ν = k coth kT); the multipole series has none."""
    fitted = close_fit_map(*_rectangle_offsets(2.0, 2.0))
    omega = float(np.sqrt(nu_half_beam * G / 2.0))
    r = map_radiation(fitted, omega, RHO)
    assert r.damping == pytest.approx(r.damping_far_field, rel=3e-3, abs=1e-4 * RHO * omega * 4.0**2)
    assert r.residual < 0.01
    high = map_radiation(fitted, float(np.sqrt(100.0 * G / 2.0)), RHO)
    assert high.added_mass == pytest.approx(fitted.added_mass(RHO), rel=0.01)


def test_close_fit_added_mass_is_smooth_through_the_irregular_frequency_of_a_source_method():
    """m₃₃(ω) of the rectangle on 41 frequencies round νb = 1.71: no spike (every value within 0.2 % of the mean
    of its neighbours, the curve's own curvature being smaller), where Frank's method would resonate."""
    fitted = close_fit_map(*_rectangle_offsets(2.0, 2.0))
    nu_b = np.linspace(1.3, 2.1, 41)
    added = np.array([map_radiation(fitted, float(np.sqrt(v * G / 2.0)), RHO).added_mass for v in nu_b])
    jump = np.abs(added[1:-1] - 0.5 * (added[:-2] + added[2:])) / added[1:-1]
    assert jump.max() < 2e-3
    assert np.all(added > 0)


def test_low_frequency_damping_of_a_close_fit_section_is_a_point_source_of_its_width():
    fitted = close_fit_map(*_rectangle_offsets(2.0, 2.0))
    r = map_radiation(fitted, float(np.sqrt(1e-5 * G / 2.0)), RHO)
    assert r.damping / (RHO * r.omega * 4.0**2) == pytest.approx(1.0, abs=5e-4)


# --- Hull files with sections -------------------------------------------------------------------------------

_LENGTH, _HALF_BEAM = 100.0, 8.0


def _hull_document(sections: dict, beams: list[float] | None = None) -> dict:
    """A 100 m hull on five stations whose buoyancy springs give the waterline beams ``beams`` (m)."""
    beams = beams or [2 * _HALF_BEAM] * 5
    return {
        "schema_version": 1, "name": "sectioned", "title": "test hull",
        "dimensions": {"length": f"{_LENGTH} m", "draught": "5 m"},
        "stations": {"x": {"values": [0, 25, 50, 75, 100], "unit": "m"}},
        "mass": {"structural_per_length": "60 t/m"},
        "stiffness": {"bending": "5e11 N*m**2"},
        "buoyancy": {"water_density": f"{RHO} kg/m**3", "waterline_beam": {"values": beams, "unit": "m"}},
        "sections": sections,
    }


def _offsets_entry(x: float, half_beam: float, draught: float, sigma: float = 0.9, points: int = 13) -> dict:
    if half_beam == 0 or draught == 0:
        return {"x": f"{x} m", "y": [0.0, 0.0], "z": [0.0, 0.0]}
    z = lewis_map(half_beam, draught, sigma).z(np.exp(1j * np.linspace(0.0, -0.5 * np.pi, points)))
    return {"x": f"{x} m", "y": np.round(z.real, 9).tolist(), "z": np.round(z.imag, 9).tolist()}  # as printed


def test_per_station_draught_and_area_coefficient_give_each_stations_lewis_section():
    """The added mass at each station is the closed-form Lewis value of that station's beam, draught and σ."""
    draughts, sigmas = [2.0, 4.0, 5.0, 4.5, 3.0], [0.6, 0.8, 0.95, 0.85, 0.7]
    beams = [6.0, 14.0, 16.0, 15.0, 8.0]
    hull = hull_from_dict(_hull_document({"draught": {"values": draughts, "unit": "m"},
                                          "area_coefficient": sigmas}, beams))
    added, _ = water_lines(hull, WaterSetup(density=RHO), nodes=0)
    expected = [lewis_added_mass(b, t, s, RHO) for b, t, s in zip(beams, draughts, sigmas, strict=True)]
    assert added(np.array([0, 25, 50, 75, 100.0])) == pytest.approx(expected, rel=1e-9)


def test_measured_offsets_give_the_added_mass_of_the_sections_they_describe_and_taper_to_a_pointed_bow():
    """Offsets drawn from Lewis forms (a transom aft, fuller amidships, a stem of no beam at the bow): the
    close-fit added mass at each station is the Lewis value within 0.05 %, zero at the stem; the hull calls
    its bow pointed and no end warning fires (the sections say the same)."""
    beams, draughts = [10.0, 15.0, 16.0, 12.0, 0.0], [3.0, 5.0, 5.0, 4.5, 0.0]
    document = _hull_document({"offsets": [_offsets_entry(x, 0.5 * b, t)
                                           for x, b, t in zip([0, 25, 50, 75, 100], beams, draughts, strict=True)]},
                              beams)
    document["ends"] = {"stern": "transom", "bow": "pointed"}
    hull = hull_from_dict(document)
    added, damping = water_lines(hull, WaterSetup(density=RHO), nodes=0)
    expected = [lewis_added_mass(b, t, 0.9, RHO) for b, t in zip(beams[:4], draughts[:4], strict=True)]
    assert added(np.array([0, 25, 50, 75.0])) == pytest.approx(expected, rel=5e-4)
    assert added(np.array([100.0]))[0] == 0.0 and damping.is_zero
    from dataclasses import replace
    assert end_warnings(replace(hull, added_mass=added)) == []


def test_the_radiation_model_uses_the_measured_sections_too():
    beams, draughts = [10.0, 15.0, 16.0, 12.0, 6.0], [3.0, 5.0, 5.0, 4.5, 2.0]
    document = _hull_document({"offsets": [_offsets_entry(x, 0.5 * b, t)
                                           for x, b, t in zip([0, 25, 50, 75, 100], beams, draughts, strict=True)]},
                              beams)
    hull = hull_from_dict(document)
    omega = 2.0
    added, damping = water_lines(hull, WaterSetup(density=RHO, radiation=True), omega=omega, nodes=0)
    from virtualrig.physics.radiation import section_radiation
    lewis = section_radiation(16.0, 5.0, 0.9, omega, RHO)
    assert added(np.array([50.0]))[0] == pytest.approx(lewis.added_mass, rel=1e-3)
    assert damping(np.array([50.0]))[0] == pytest.approx(lewis.damping, rel=3e-3)


def test_a_scale_model_inherits_its_prototypes_sections_scaled():
    from virtualrig.description.scaling import Similitude, scale_hull
    hull = hull_from_dict(_hull_document({"draught": {"values": [2, 4, 5, 4.5, 3], "unit": "m"}}))
    model = scale_hull(hull, Similitude(0.01, 1.0, "froude", hull.name))
    assert model.sections.draught(np.array([0.5])) == pytest.approx([0.05])
    prototype, _ = water_lines(hull, WaterSetup(density=RHO), nodes=0)
    scaled, _ = water_lines(model, WaterSetup(density=RHO), nodes=0)
    assert scaled(np.array([0.5]))[0] == pytest.approx(prototype(np.array([50.0]))[0] * 1e-4, rel=1e-9)


@pytest.mark.parametrize(("sections", "setup", "match"), [
    ({"draught": "4 m"}, WaterSetup(draught=5.0), r"sections.draught.*leave \[condition.water\].draught out"),
    ({"area_coefficient": 0.8}, WaterSetup(area_coefficient=0.9), r"sections.area_coefficient"),
    ({"offsets": [_offsets_entry(x, 6.0, 5.0) for x in (0, 25, 50, 75, 100)]}, WaterSetup(),
     r"sections.offsets\[0\].*half-breadth must be the buoyancy spring's"),
])
def test_sections_that_contradict_the_condition_or_the_buoyancy_are_refused(sections, setup, match):
    hull = hull_from_dict(_hull_document(sections), source="ship.toml")
    with pytest.raises(InputError, match=match):
        water_lines(hull, replace_density(setup), nodes=0)


def replace_density(setup: WaterSetup) -> WaterSetup:
    from dataclasses import replace
    return replace(setup, density=RHO)


@pytest.mark.parametrize(("sections", "key"), [
    ({"area_coefficient": [0.8, 0.9, 1.2, 0.9, 0.8]}, "sections.area_coefficient"),
    ({"draught": "4 m", "offsets": [_offsets_entry(x, 8.0, 5.0) for x in (0, 50, 100)]}, "sections.offsets"),
    ({"offsets": [_offsets_entry(x, 8.0, 5.0) for x in (0, 50, 90)]}, "sections.offsets"),
    ({"offsets": [_offsets_entry(x, 8.0, 5.0) for x in (0, 60, 50, 100)]}, "sections.offsets[2].x"),
    ({"offsets": [{"x": "0 m", "y": [1.0, 0.0]}, _offsets_entry(100, 8.0, 5.0)]}, "sections.offsets[0].z"),
    ({"offsets": [{"x": "0 m", "y": [1.0, 0.0], "z": [0.0, 1.0]}, _offsets_entry(100, 8.0, 5.0)]},
     "sections.offsets[0]"),
    ({"offsets": [{"x": "0 m", "y": [1.0, 0.0], "z": [0.0]}, _offsets_entry(100, 8.0, 5.0)]}, "sections.offsets[0]"),
    ({"offsets": [{"x": "0 m", "y": [1.0, 0.0], "z": [0.0, -1.0], "w": 1}, _offsets_entry(100, 8.0, 5.0)]},
     "sections.offsets[0].w"),
    ({"shape": "box"}, "sections.shape"),
])
def test_bad_sections_tables_name_the_file_and_key(sections, key):
    with pytest.raises(InputError) as caught:
        hull_from_dict(_hull_document(sections), source="ship.toml")
    assert "ship.toml" in str(caught.value) and key in str(caught.value)


def test_offsets_that_are_not_a_section_are_refused_with_their_key():
    bad = {"x": "50 m", "y": [8.0, 3.0, 0.5], "z": [-0.5, -2.0, -5.0]}  # first point is not on the waterline
    entries = [_offsets_entry(0, 8.0, 5.0), bad, _offsets_entry(100, 8.0, 5.0)]
    hull = hull_from_dict(_hull_document({"offsets": entries}), source="ship.toml")
    with pytest.raises(InputError, match=r"ship.toml, key 'sections.offsets\[1\]'.*waterline"):
        water_lines(hull, WaterSetup(density=RHO), nodes=0)


# --- The shipped hulls with lines ------------------------------------------------------------------------------

@pytest.mark.parametrize(("lines", "uniform", "water_density"), [("cort-lines", "cort", 1000.0),
                                                                 ("c6-s-85a-lines", "c6-s-85a", 1025.0)])
def test_hulls_with_lines_keep_their_tables_totals(lines, uniform, water_density):
    """The assumed lines keep Table 3-2's or 3-3's displacement (∫m_s dx = Δ within 0.2 %), principal dimensions
    (widest waterline beam, midship draught), midship bending stiffness, and a block coefficient from their
    sections within 2.5 % of Δ/(ρLBT); their sections are Lewis forms a water model can use at every station."""
    from virtualrig.description.hull_file import load_hull
    from virtualrig.paths import hull_file

    shaped, table = load_hull(hull_file(lines)), load_hull(hull_file(uniform))
    length = shaped.length
    assert length == pytest.approx(table.length)
    assert shaped.structural_mass.moments(0.0, length)[0] == pytest.approx(shaped.displacement, rel=2e-3)
    assert shaped.displacement == pytest.approx(table.displacement, rel=1e-9)
    assert shaped.bending_stiffness(0.5 * length) == pytest.approx(table.bending_stiffness(0.5 * length), rel=1e-3)
    beams = shaped.buoyancy_spring.values / (water_density * G)
    assert beams.max() == pytest.approx(shaped.beam, rel=1e-3)
    assert shaped.sections.draught(0.5 * length) == pytest.approx(shaped.draught, rel=1e-3)
    x = shaped.buoyancy_spring.x
    areas = shaped.sections.area_coefficient(x) * beams * shaped.sections.draught(x)
    block = np.trapezoid(areas, x) / (length * shaped.beam * shaped.draught)
    assert block == pytest.approx(shaped.displacement / (water_density * length * shaped.beam * shaped.draught),
                                  rel=0.025)
    added, _ = water_lines(shaped, WaterSetup(density=water_density), nodes=0)
    assert np.all(added.values >= 0) and added.values.max() > 0


def test_the_container_ships_lines_end_in_a_transom_and_a_stem_so_speed_damps():
    """The C6-S-85a on its lines: the stem's section vanishes (no end warning at speed), the transom's does not,
    and at Fn = 0.2 the stern's speed term adds damping to the 2-node mode (exact complex-mode ζ), where the
    uniform table's square ends cancel it to 0.003 points."""
    from dataclasses import replace

    from virtualrig.description.hull_file import load_hull
    from virtualrig.model.assembly import build
    from virtualrig.model.modal import modal_analysis
    from virtualrig.paths import hull_file
    from virtualrig.units import speed_from_froude

    hull = load_hull(hull_file("c6-s-85a-lines"))
    added, _ = water_lines(hull, WaterSetup(density=RHO), nodes=0)
    assert added(np.array([hull.length]))[0] == 0.0 and added(np.array([0.0]))[0] > 0.05 * added.values.max()
    wet = replace(hull, added_mass=added)
    assert end_warnings(wet) == []
    speed = speed_from_froude(0.2, hull.length)
    zeta = []
    for u in (0.0, speed):
        modal = modal_analysis(build(wet, 20, speed=u), 12)
        zeta.append(float(modal.zeta[modal.flexible_index(1)]))
    assert zeta[1] - zeta[0] > 1e-3
