"""Mode-tuned excitation (SSC-306 section 3.4.4, eqs. 3-3 to 3-6): place and phase exciters so that only
one mode responds.

With K in-phase point forces Fᵢ at stations xᵢ (eq. 3-3), the modal force of mode m is
F_m = Σᵢ Fᵢ φ_m(xᵢ) (eq. 3-6).  The plan solves the K × K system that gives the target mode a chosen modal
force and the K − 1 hull modes nearest to it in frequency (heave and pitch included) none.

Modal purity
------------
The share of the steady-state response energy in the target mode at the dwell frequency ω:
purity = E_n / Σ_m E_m over the hull modes of the modal model (at least 10), where
E_m = ¼ (ω_m² + ω²) |η_m|² is the time-averaged kinetic plus strain energy of mode m and η = Φᵀ M x is the
modal content of the full, coupled linear response x = (K − ω² M + iωC)⁻¹ B F (so damping coupling and
every unsuppressed mode count).  1 means a single-mode response.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from virtualrig.description.exciters import MovingMassExciter, RotatingExciter
from virtualrig.errors import InputError
from virtualrig.model.modal import Linearisation, ModalModel

PURITY_DEFINITION = ("share of the time-averaged steady-state response energy, E_m = (w_m^2 + w^2)|eta_m|^2/4, "
                     "in the target mode, over the hull modes of the modal model, from the full coupled "
                     "linear response at the dwell frequency")
MIN_PURITY_MODES = 10
MIN_PLAN_ZETA = 1e-4
"""Below this damping ratio a resonance is too sharp to dwell on (an undamped model)."""
MEASURABLE_ACCELERATION = 1e-4
"""The smallest peak acceleration of the target mode, in m/s² (about 10 µg), that a plan calls measurable: ten
times the resolution of a good servo accelerometer over a dwell's narrow band (about 1 µg); a judgement, not a
figure of SSC-306.  Below it the plan is reported with a warning: it drives the mode, but no test could see it."""
LIMIT_USE = 0.85
"""By default a plan uses at most 85 % of any exciter's force or stroke, leaving room for the start-up."""
_SINGULAR = 1e10

#: Our reading of Fig. 3-11 (not reproduced in the text): exciters at the ends, which are antinodes of every
#: free-free mode, and spread evenly between them.  As fractions of the length from aft.
DEFAULT_STATION_FRACTIONS = {
    1: (0.98,), 2: (0.02, 0.98), 3: (0.02, 0.5, 0.98), 4: (0.02, 0.35, 0.65, 0.98),
    5: (0.02, 0.25, 0.5, 0.75, 0.98),
}


def default_stations(n_exciters: int, length: float) -> np.ndarray:
    """Default exciter stations for K = 1 … 5 exciters on a hull of ``length`` m, in m."""
    if n_exciters not in DEFAULT_STATION_FRACTIONS:
        raise InputError(f"number of exciters must be 1 to 5 for the default stations, got {n_exciters}")
    return np.array(DEFAULT_STATION_FRACTIONS[n_exciters]) * length


@dataclass(frozen=True)
class ExciterDemand:
    """What one exciter must do for a plan.

    Parameters
    ----------
    x
        Station, in m.
    force_amplitude
        Signed force amplitude on the hull (positive up, in phase with the others), in N.
    stroke
        Double-amplitude stroke of the moving mass relative to its frame, in m (0 for rotating exciters).
    force_limit
        The exciter's force limit at the plan's frequency, in N.
    stroke_limit
        Its double-amplitude stroke limit, in m (inf for rotating exciters).
    """

    x: float
    force_amplitude: float
    stroke: float
    force_limit: float
    stroke_limit: float

    @property
    def force_exceeded(self) -> bool:
        """True when the force is over the limit."""
        return abs(self.force_amplitude) > self.force_limit * (1 + 1e-9)

    @property
    def stroke_exceeded(self) -> bool:
        """True when the stroke is over the limit."""
        return self.stroke > self.stroke_limit * (1 + 1e-9)

    def as_dict(self) -> dict:
        """JSON form."""
        return {"x_m": self.x, "force_amplitude_N": self.force_amplitude, "stroke_m": self.stroke,
                "force_limit_N": self.force_limit, "stroke_limit_m": self.stroke_limit,
                "force_margin": 1 - abs(self.force_amplitude) / self.force_limit if self.force_limit > 0 else None,
                "stroke_margin": 1 - self.stroke / self.stroke_limit if np.isfinite(self.stroke_limit) else None,
                "force_limit_exceeded": self.force_exceeded, "stroke_limit_exceeded": self.stroke_exceeded}


@dataclass(frozen=True)
class ForcePlan:
    """A mode-tuned force plan.

    Parameters
    ----------
    mode
        SSC-306's flexible mode number (1 = 2-node).
    mode_index
        Index of the target in the modal model.
    omega
        Dwell frequency, in rad/s.
    stations
        Exciter stations, in m.
    forces
        Force amplitudes on the hull, in N (positive up, all in phase).
    suppressed
        Indices of the modes given zero modal force.
    modal_purity
        See the module notes.
    response_amplitude
        Peak deflection of the target mode's part of the response, in m.
    demands
        Per exciter: force, stroke and limits.
    condition_number
        Of the K × K station matrix; large means the stations cannot tell the modes apart.
    energy_shares
        Share of the response energy in each hull mode (indices of the modal model as keys).
    """

    mode: int
    mode_index: int
    omega: float
    stations: np.ndarray
    forces: np.ndarray
    suppressed: tuple[int, ...]
    modal_purity: float
    response_amplitude: float
    demands: tuple[ExciterDemand, ...]
    condition_number: float
    energy_shares: dict[int, float] = field(default_factory=dict)

    @property
    def frequency_hz(self) -> float:
        """Dwell frequency, in Hz."""
        return self.omega / (2 * np.pi)

    @property
    def exceeds_limits(self) -> bool:
        """True when any exciter is over its force or stroke limit."""
        return any(d.force_exceeded or d.stroke_exceeded for d in self.demands)


def _hull_modes(modal: ModalModel) -> np.ndarray:
    hull = modal.hull_modes
    if hull.size < MIN_PURITY_MODES:
        raise InputError(f"modal purity needs at least {MIN_PURITY_MODES} hull modes, the modal model has "
                         f"{hull.size}: compute more modes")
    return hull


def suppressed_modes(modal: ModalModel, target: int, n_exciters: int) -> tuple[int, ...]:
    """The K − 1 hull modes nearest in frequency to the target (heave and pitch count)."""
    others = [m for m in modal.hull_modes if m != target]
    others.sort(key=lambda m: (abs(modal.omega[m] - modal.omega[target]), m))
    return tuple(sorted(others[: n_exciters - 1]))


def station_matrix(modal: ModalModel, stations: np.ndarray, target: int, suppressed: tuple[int, ...]) -> np.ndarray:
    """W with W[j, i] = φ_j(xᵢ) for j over (target, suppressed…): eq. 3-6 for each constrained mode."""
    shapes = modal.deflection_at(stations)
    return shapes[:, [target, *suppressed]].T


def unit_forces(modal: ModalModel, stations: np.ndarray, target: int, suppressed: tuple[int, ...]
                ) -> tuple[np.ndarray, float]:
    """Forces (N) for a unit modal force on the target and none on the suppressed, and cond(W)."""
    w = station_matrix(modal, stations, target, suppressed)
    cond = float(np.linalg.cond(w))
    if not np.isfinite(cond) or cond > _SINGULAR:
        raise InputError(f"exciter stations {np.round(stations, 3).tolist()} m cannot separate mode "
                         f"{modal.label(target)} from {[modal.label(m) for m in suppressed]}: the station matrix "
                         f"is singular (condition number {cond:.3g}); move exciters off the nodes")
    rhs = np.zeros(len(stations))
    rhs[0] = 1.0
    return np.linalg.solve(w, rhs), cond


class ResponseModel:
    """The linear steady-state response of the hull at one frequency, for many force patterns."""

    def __init__(self, modal: ModalModel, linear: Linearisation, omega: float):
        self.modal = modal
        self.omega = omega
        self.hull = _hull_modes(modal)
        dynamic = linear.stiffness - omega**2 * linear.mass + 1j * omega * linear.damping
        self._receptance = np.linalg.inv(dynamic)
        self._projector = modal.shapes[:, self.hull].T @ linear.mass
        self._weights = 0.25 * (modal.omega[self.hull] ** 2 + omega**2)

    def response(self, stations: np.ndarray, forces: np.ndarray) -> np.ndarray:
        """Complex generalised displacement amplitude x for in-phase forces (N) at stations (m)."""
        return self._receptance @ (self.modal.point_force_matrix(stations) @ forces)

    def energy_shares(self, x: np.ndarray) -> np.ndarray:
        """Energy share of each hull mode in a response x."""
        eta = self._projector @ x
        energy = self._weights * np.abs(eta) ** 2
        return energy / energy.sum()

    def purity(self, x: np.ndarray, target: int) -> float:
        """Modal purity of a response x for the target mode (see the module notes)."""
        shares = self.energy_shares(x)
        return float(shares[int(np.nonzero(self.hull == target)[0][0])])


def measurability_warning(plan: ForcePlan) -> str | None:
    """A warning where the plan's target-mode peak acceleration ω² a is below :data:`MEASURABLE_ACCELERATION`."""
    acceleration = plan.omega**2 * plan.response_amplitude
    if acceleration >= MEASURABLE_ACCELERATION:
        return None
    return (f"mode {plan.mode} would respond with {acceleration:.3g} m/s² at its peak ({plan.response_amplitude:.3g} m, "
            f"largest force {np.max(np.abs(plan.forces)):.3g} N): below {MEASURABLE_ACCELERATION:g} m/s² (about 10 µg) "
            "no accelerometer would measure it; use stronger exciters")


def _limits(exciter, frequency_hz: float) -> tuple[float, float]:
    if isinstance(exciter, MovingMassExciter):
        return exciter.force_rating, exciter.stroke
    if isinstance(exciter, RotatingExciter):
        return exciter.available_force(frequency_hz), np.inf
    raise InputError(f"unknown exciter type {type(exciter).__name__}")


def make_plan(modal: ModalModel, linear: Linearisation, mode: int, exciters: list, *,
              amplitude: float | None = None, force: float | None = None, level: float = 1.0) -> ForcePlan:
    """A mode-tuned force plan for exciters at their stations.

    Parameters
    ----------
    modal
        Modal model of the hull with its exciters (driven state: the dwell's resonances).
    linear
        Linearisation of the same state (for the coupled response).
    mode
        SSC-306 flexible mode number (1 = 2-node).
    exciters
        The exciters, each with its station ``x``.
    amplitude
        Peak deflection of the target mode to reach, in m.
    force
        Or the largest exciter force amplitude, in N.  With neither, the plan takes the largest response
        that keeps every exciter within LIMIT_USE (85 %) of its force and stroke limits.
    level
        With neither, the drive level: that largest response times ``level`` (0 < level ≤ 1), for tests of
        amplitude dependence at the same mode and exciters.
    """
    if amplitude is not None and force is not None:
        raise InputError("give a response amplitude or a force, not both")
    target = modal.flexible_index(mode)
    if not modal.zeta_modal[target] >= MIN_PLAN_ZETA:
        raise InputError(f"mode {mode} ({modal.label(target)}) has no damping to speak of in the model "
                         f"(zeta = {modal.zeta_modal[target]:.2g}, must be at least {MIN_PLAN_ZETA:g}): its resonant "
                         "response is unbounded; give the hull damping (the [damping] table) to plan a dwell")
    stations = np.array([e.x for e in exciters], dtype=float)
    suppressed = suppressed_modes(modal, target, len(exciters))
    unit, cond = unit_forces(modal, stations, target, suppressed)
    omega = float(modal.omega[target])
    response = ResponseModel(modal, linear, omega)
    x_unit = response.response(stations, unit)
    eta_target = modal.shapes[:, target] @ linear.mass @ x_unit
    unit_amplitude = abs(eta_target) * float(np.max(np.abs(modal.deflection[:, target])))
    hull_unit = modal.point_force_matrix(stations).T @ x_unit
    f_hz = omega / (2 * np.pi)

    def strokes(scale: float) -> np.ndarray:
        out = np.zeros(len(exciters))
        for i, e in enumerate(exciters):
            if isinstance(e, MovingMassExciter):
                absolute = scale * unit[i] / (e.moving_mass * omega**2)  # −mω²x_abs = −F
                out[i] = 2 * abs(absolute - scale * hull_unit[i])
        return out

    if amplitude is not None:
        scale = amplitude / unit_amplitude
    elif force is not None:
        scale = force / np.max(np.abs(unit))
    else:
        limits = [_limits(e, f_hz) for e in exciters]
        unit_strokes = strokes(1.0)
        if not 0 < level <= 1:
            raise InputError(f"drive level must be a fraction from 0 (exclusive) to 1, got {level!r}")
        scale = level * LIMIT_USE * min(min(fl / abs(u) if abs(u) > 0 else np.inf, sl / s if s > 0 else np.inf)
                                for (fl, sl), u, s in zip(limits, unit, unit_strokes, strict=True))
    forces = scale * unit
    stroke = strokes(scale)
    demands = tuple(ExciterDemand(float(x), float(f), float(s), *_limits(e, f_hz))
                    for x, f, s, e in zip(stations, forces, stroke, exciters, strict=True))
    shares = response.energy_shares(x_unit)
    return ForcePlan(mode=mode, mode_index=target, omega=omega, stations=stations, forces=forces,
                     suppressed=suppressed, modal_purity=response.purity(x_unit, target),
                     response_amplitude=float(scale * unit_amplitude), demands=demands, condition_number=cond,
                     energy_shares={int(m): float(s) for m, s in zip(response.hull, shares, strict=True)})
