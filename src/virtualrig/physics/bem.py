"""Three-dimensional added mass of the hull from a boundary-element solution (capytaine): per-mode J-factors.

No mujoco here.  Strip theory gives each section its 2-D added mass; the water around a real hull also flows
along it and round its ends, which lowers the added mass of every mode, and the more so the more nodes the
mode has.  Townsin's empirical Jₙ (:func:`virtualrig.physics.water.townsin_j_factor`) is the usual estimate.  This
module computes the reduction instead, for the hull as the rig models it:

1. **Mesh** (:func:`sections_hull_mesh`): the immersed hull made of the same sections the strip theory
   uses (:func:`virtualrig.physics.water.station_sections`: Lewis forms of the buoyancy springs' beam and the
   hull's or the scenario's draught and area coefficient, or close-fit maps of measured offsets), closed by
   flat ends;
   or the user's own hull mesh file (:func:`imported_mesh`), solved once at its own resolution.
2. **Generalised modes**: for each rigid segment of the chain, a unit heave and a unit slope of that segment
   alone (vertical displacement w = 1 and w = x − x_c on its panels, zero elsewhere): the chain's own
   kinematics, so every model mode is a combination of them.
3. **BEM at infinite frequency** (capytaine's ``omega = inf``: φ = 0 on the free surface, the limit the
   J-factor belongs to; it has neither waves to resolve nor irregular frequencies): the 2N × 2N added-mass
   matrix A₃D coupling all segments through the water.  Constant panels converge to first order in the
   girth panel size (a long prism's mid-section is 3.8, 2.6 and 1.3 % high with 8, 12 and 24 panels per
   half section), so A₃D is solved on two meshes, n and 2n panels around, and extrapolated
   (Richardson: 2A₂ₙ − Aₙ, which leaves 0.04 % there).
4. **Per-mode factor**: Jₙ = vₙᵀ A₃D vₙ / vₙᵀ A₂D vₙ, where vₙ are mode n's segment heaves and slopes and
   A₂D is strip theory's (block-diagonal) matrix of the same sections in the same coordinates.

The rig then multiplies strip theory's m_a(x, ω) by the mode's own Jₙ (with ``per_mode`` each mode runs on
its own model).  The radiation damping stays strip theory's: at vibration frequencies it is
exponentially small, and where it is not (rigid-body modes) strip theory is the standard.

capytaine is a dependency (the J-factors of every deep-water condition come from here unless a scenario asks
for Townsin's); it is imported only here, and only when a BEM factor is asked for.  The solved matrices are
kept on disk (:func:`_cached_solve`), so a programme's conditions on one hull solve it once.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import logging
from dataclasses import dataclass

import numpy as np

from virtualrig.constants import STANDARD_GRAVITY
from virtualrig.description.hull import Hull
from virtualrig.description.lines import LineProperty
from virtualrig.description.water_setup import WaterSetup
from virtualrig.errors import InputError
from virtualrig.io import write_bytes_atomic
from virtualrig.paths import cache_dir
from virtualrig.physics.section_map import SectionMap
from virtualrig.physics.water import station_sections, water_lines

PANELS_ALONG = 80
"""Panels along the hull (the 6-node J moves by under 1.5 % from 40 to 80)."""
PANELS_AROUND = 8
"""Panels around each half section on the coarser of the two meshes (the finer has twice as many)."""


def _capytaine():
    try:
        import capytaine
    except ImportError:  # pragma: no cover - exercised only without the extra
        raise InputError("J-factors from a BEM need capytaine, a dependency of virtualrig: pip install "
                         "capytaine (or choose [condition.water] j_factor = \"townsin\")") from None
    # Its progress notes (tabulation, mesh-resolution hints that concern finite frequencies) are not ours
    # to print: the rig solves at infinite frequency only.
    logging.getLogger("capytaine").setLevel(logging.ERROR)
    return capytaine


#: A vanishing section (a pointed end) is meshed as a semicircle of this share of the widest half-beam, so
#: that no panel has zero area.
VANISHING_RING = 1e-3


def section_rings(hull: Hull, setup: WaterSetup, stations: np.ndarray, around: int) -> list[np.ndarray]:
    """(y, z) contours of the hull's sections at ``stations`` (m), port waterline to starboard through the keel.

    Lewis forms are made at each station from the interpolated beam, draught and area coefficient; measured
    sections (close-fit maps) are lofted linearly between the stations they were measured at, point by point
    at the same circle angle."""
    sections = station_sections(hull, setup, at=None if hull.sections.offsets else stations)
    widest = 0.5 * float(np.max(hull.buoyancy_spring.values)) / (setup.density * STANDARD_GRAVITY)
    tiny = SectionMap(VANISHING_RING * widest, ())
    contours = [(s.shape or tiny).contour(around) for s in sections]
    if not hull.sections.offsets:
        return contours
    x = np.array([s.x for s in sections])
    rings = []
    for station in stations:
        i = int(np.clip(np.searchsorted(x, station, side="right") - 1, 0, len(x) - 2))
        t = float(np.clip((station - x[i]) / (x[i + 1] - x[i]), 0.0, 1.0))
        rings.append((1.0 - t) * contours[i] + t * contours[i + 1])
    return rings


def sections_hull_mesh(hull: Hull, setup: WaterSetup, along: int = PANELS_ALONG, around: int = PANELS_AROUND):
    """The immersed hull as a capytaine mesh of its sections (:func:`section_rings`), normals into the water.

    Parameters
    ----------
    hull
        The hull; its buoyancy springs give the waterline beam B(x) = k(x)/(ρg).
    setup
        The water (density, draught, area coefficient).
    along, around
        Panels along the hull and around each half section.
    """
    return _as_mesh(HullPanels.of(hull, setup, along, around))


@dataclass(frozen=True, eq=False)
class HullPanels:
    """A hull mesh as plain arrays (capytaine's ``Mesh`` checks its quality when built, about a second for the
    finer mesh: a table read from the cache needs only these).

    Parameters
    ----------
    vertices
        Points (x, y, z), in m.
    faces
        Quadrilaterals as four vertex indices (a repeated index for a triangle).
    name
        The mesh's name.
    """

    vertices: np.ndarray
    faces: np.ndarray
    name: str

    @classmethod
    def of(cls, hull: Hull, setup: WaterSetup, along: int, around: int) -> HullPanels:
        """The sections' mesh (see :func:`sections_hull_mesh`)."""
        stations = np.linspace(0.0, hull.length, along + 1)
        rings = section_rings(hull, setup, stations, around)
        per_ring = len(rings[0])
        vertices = [[x, y, z] for x, ring in zip(stations, rings, strict=True) for y, z in ring]
        faces = []
        for i in range(along):
            for j in range(per_ring - 1):
                a = i * per_ring + j
                faces.append([a, a + 1, a + 1 + per_ring, a + per_ring])
        for i, aft in ((0, True), (along, False)):  # flat ends: a fan from the waterline centre
            centre = len(vertices)
            vertices.append([stations[i], 0.0, 0.0])
            for j in range(per_ring - 1):
                a = i * per_ring + j
                faces.append([centre, a + 1, a, a] if aft else [centre, a, a + 1, a + 1])
        return cls(np.array(vertices), np.array(faces), f"{hull.name} (strip-theory sections)")


def _as_mesh(panels):
    """A capytaine mesh of :class:`HullPanels` (a capytaine mesh passes through)."""
    if not isinstance(panels, HullPanels):
        return panels
    return _capytaine().Mesh(panels.vertices, panels.faces, name=panels.name)


def segment_dofs(mesh, edges: np.ndarray) -> dict[str, np.ndarray]:
    """Unit heave ``w{i}`` and unit slope ``s{i}`` of each segment [edges[i], edges[i+1]] (m) on the mesh's
    faces: vertical displacement 1 and x − x_c on the segment's panels, zero elsewhere."""
    centres = mesh.faces_centers
    n = len(edges) - 1
    segment = np.clip(np.searchsorted(edges, centres[:, 0], side="right") - 1, 0, n - 1)
    zero = np.zeros(len(centres))
    dofs = {}
    for i in range(n):
        on = (segment == i).astype(float)
        x_c = 0.5 * (edges[i] + edges[i + 1])
        dofs[f"w{i}"] = np.column_stack([zero, zero, on])
        dofs[f"s{i}"] = np.column_stack([zero, zero, on * (centres[:, 0] - x_c)])
    return dofs


@dataclass(frozen=True)
class SegmentAddedMass:
    """Infinite-frequency added mass of the segment freedoms, 3-D (BEM) and strip theory, interleaved
    (w₀, s₀, w₁, s₁, …): entries in kg, kg·m and kg·m².

    Parameters
    ----------
    edges
        Segment boundaries, in m.
    three_d
        The BEM matrix.
    strip
        Strip theory's matrix of the same sections (J = 1), block-diagonal.
    panels
        Faces of the finer mesh.
    """

    edges: np.ndarray
    three_d: np.ndarray
    strip: np.ndarray
    panels: int

    def j_factors(self, heave: np.ndarray, slope: np.ndarray) -> np.ndarray:
        """Jₙ = vₙᵀ A₃D vₙ / vₙᵀ A₂D vₙ for modes given by their segment-centre heave and slope (segments × modes,
        in m and rad per unit modal coordinate)."""
        v = np.empty((2 * heave.shape[0], heave.shape[1]))
        v[0::2], v[1::2] = heave, slope
        return np.einsum("in,ij,jn->n", v, self.three_d, v) / np.einsum("in,ij,jn->n", v, self.strip, v)


def strip_matrix(added_mass: LineProperty, edges: np.ndarray) -> np.ndarray:
    """Strip theory's added-mass matrix of the segment freedoms: per segment [[∫m, ∫m ξ], [∫m ξ, ∫m ξ²]] with
    ξ = x − x_c (m_a in kg/m, exact integrals)."""
    n = len(edges) - 1
    out = np.zeros((2 * n, 2 * n))
    for i in range(n):
        a, b = edges[i], edges[i + 1]
        x_c = 0.5 * (a + b)
        m0, m1, m2 = added_mass.moments(a, b)
        first, second = m1 - m0 * x_c, m2 - 2 * x_c * m1 + x_c**2 * m0
        out[2 * i:2 * i + 2, 2 * i:2 * i + 2] = [[m0, first], [first, second]]
    return out


def segment_added_mass(hull: Hull, setup: WaterSetup, edges: np.ndarray, along: int = PANELS_ALONG,
                       around: int = PANELS_AROUND) -> SegmentAddedMass:
    """Solve the infinite-frequency radiation problems of every segment freedom with capytaine.

    Parameters
    ----------
    hull, setup
        The hull and its water (deep water: a finite depth is refused here).
    edges
        Segment boundaries of the model, in m.
    along, around
        Mesh resolution.
    """
    if setup.depth is not None:
        raise InputError("BEM J-factors are computed in deep water; leave [condition.water].depth out or use "
                         "j_factor = \"townsin\"")
    strip_line, _ = water_lines(hull, WaterSetup(density=setup.density, area_coefficient=setup.area_coefficient,
                                                 draught=setup.draught), nodes=0)
    strip = strip_matrix(strip_line, edges)
    edges = np.asarray(edges, dtype=float)
    if setup.mesh is not None:  # the user's own mesh, at its own resolution: one solve
        mesh = imported_mesh(setup.mesh, hull)
        matrix = _cached_solve(mesh, hull, setup, edges)
        return SegmentAddedMass(edges, matrix, strip, mesh.nb_faces)
    coarse = HullPanels.of(hull, setup, along, around)
    fine = HullPanels.of(hull, setup, along, 2 * around)
    matrix = 2.0 * _cached_solve(fine, hull, setup, edges) - _cached_solve(coarse, hull, setup, edges)
    return SegmentAddedMass(edges, matrix, strip, len(fine.faces))


CACHE_VERSION = 1
"""Bumped when the solution's definition changes (degrees of freedom, symmetrisation), so old tables are not read."""


def _cached_solve(mesh, hull: Hull, setup: WaterSetup, edges: np.ndarray) -> np.ndarray:
    """:func:`_solve` of ``mesh`` (:class:`HullPanels` or a capytaine mesh, built only on a miss), kept on disk
    under :func:`virtualrig.paths.cache_dir` ("bem"), keyed on everything the solution depends on: the mesh's
    vertices and faces, the segment edges, ρ, g, capytaine's version and
    :data:`CACHE_VERSION`.  A table that cannot be read or written is recomputed (a cache is never a source of
    error); the table read back is the array that was solved, so results do not depend on the cache."""
    cpt = _capytaine()
    digest = hashlib.sha256()
    for part in (np.ascontiguousarray(mesh.vertices, dtype=float), np.ascontiguousarray(mesh.faces, dtype=np.int64),
                 np.ascontiguousarray(edges, dtype=float), np.array([setup.density, STANDARD_GRAVITY])):
        digest.update(part.tobytes())
    digest.update(f"{cpt.__version__}/{CACHE_VERSION}".encode())
    path = cache_dir("bem") / f"{digest.hexdigest()[:32]}.npy"
    with contextlib.suppress(OSError, ValueError):
        matrix = np.load(path, allow_pickle=False)
        if matrix.shape == (2 * (len(edges) - 1),) * 2 and np.all(np.isfinite(matrix)):
            return matrix
    matrix = _solve(_as_mesh(mesh), hull, setup, edges)
    with contextlib.suppress(OSError, InputError):  # whole or absent: a reader never sees half a table
        table = io.BytesIO()
        np.save(table, matrix, allow_pickle=False)
        write_bytes_atomic(path, table.getvalue())
    return matrix


#: Largest mismatch between an imported mesh's length and the hull's, relative.
MESH_LENGTH_TOLERANCE = 0.02


def imported_mesh(path: str, hull: Hull):
    """A hull mesh file read by capytaine, clipped to its immersed part, checked against the hull's frame
    (x from the aft end over the hull's length, z up from the waterline)."""
    cpt = _capytaine()
    try:
        mesh = cpt.load_mesh(path)
    except Exception as exc:  # capytaine raises several kinds on a bad file
        raise InputError(f"hull mesh {path}: capytaine could not read it ({type(exc).__name__}: {exc})") from None
    mesh = mesh.immersed_part()
    x = mesh.vertices[:, 0]
    if abs(x.min()) > MESH_LENGTH_TOLERANCE * hull.length or \
            abs(x.max() - hull.length) > MESH_LENGTH_TOLERANCE * hull.length:
        raise InputError(f"hull mesh {path}: x must run from the aft end (0) to the hull's length "
                         f"({hull.length:.4g} m) within {100 * MESH_LENGTH_TOLERANCE:g} %, got {x.min():.4g} to "
                         f"{x.max():.4g} m")
    return mesh


def solve_segment_added_mass(hull: Hull, setup: WaterSetup, edges: np.ndarray, along: int,
                             around: int) -> tuple[np.ndarray, int]:
    """One capytaine solution on one mesh: the segment freedoms' infinite-frequency added mass (interleaved
    w₀, s₀, …) and the number of panels."""
    mesh = sections_hull_mesh(hull, setup, along, around)
    return _solve(mesh, hull, setup, edges), mesh.nb_faces


def _solve(mesh, hull: Hull, setup: WaterSetup, edges: np.ndarray) -> np.ndarray:
    cpt = _capytaine()
    dofs = segment_dofs(mesh, edges)
    body = cpt.FloatingBody(mesh=mesh, dofs=dofs, name=hull.name)
    problems = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=np.inf, rho=setup.density,
                                     g=STANDARD_GRAVITY) for d in dofs]
    results = cpt.BEMSolver().solve_all(problems, progress_bar=False)
    data = cpt.assemble_dataset(results, hydrostatics=False)
    names = list(dofs)
    matrix = data["added_mass"].sel(radiating_dof=names, influenced_dof=names).values.squeeze()
    return 0.5 * (matrix + matrix.T)  # symmetric in theory; the panel method is so to rounding
