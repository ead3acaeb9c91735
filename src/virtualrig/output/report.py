"""Reports: what the rig found, as JSON-ready dictionaries and readable text tables."""

from __future__ import annotations

import numpy as np

from virtualrig.description.hull import Hull
from virtualrig.model.mjcf import HullModel
from virtualrig.model.modal import ModalModel
from virtualrig.physics.beam import UniformBeam, kumai_two_node_hz

STEEL_YOUNGS_MODULUS = 2.06e11
"""Young's modulus of ship steel assumed by Kumai's formula, in Pa."""


def flexible_mode_number(modal: ModalModel, n: int) -> int | None:
    """SSC-306's mode number of a bending mode (1 = 2-node), None for heave and pitch."""
    return None if modal.nodes[n] is None else modal.nodes[n] - 1


def beam_theory_hz(hull: Hull, n_modes: int) -> np.ndarray | None:
    """Continuous-girder frequencies beside the modal model's (uniform hulls only), in Hz."""
    beam = UniformBeam.from_hull(hull)
    if beam is None:
        return None
    return beam.omega(n_modes) / (2 * np.pi)


def two_node_estimates(hull: Hull, modal: ModalModel) -> dict:
    """The 2-node frequency of the model beside published and empirical estimates, in Hz."""
    two_node = [i for i, nodes in enumerate(modal.nodes) if nodes == 2]
    model_hz = float(modal.frequency_hz[two_node[0]]) if two_node else None
    out: dict = {"model_hz": model_hz, "published_hz": hull.published_two_node_hz,
                 "published_source": hull.published_source or None, "kumai_hz": None}
    if None not in (hull.youngs_modulus, hull.displacement, hull.beam, hull.draught):
        midship = float(hull.bending_stiffness(0.5 * hull.length)) / hull.youngs_modulus
        kumai = kumai_two_node_hz(midship, hull.displacement, hull.length, hull.beam, hull.draught)
        form = ("N2v = 3.07e6 sqrt(I/(Di L^3)) cpm, Di = (1.2 + B/(3T)) D; I in m^4 (midship), D in t, "
                "L in m")
        ratio = hull.youngs_modulus / STEEL_YOUNGS_MODULUS
        if abs(ratio - 1.0) > 0.05:
            # The formula's constant holds steel's modulus; a model of another material scales as sqrt(E).
            kumai *= np.sqrt(ratio)
            form += f"; times sqrt(E/E_steel) = {np.sqrt(ratio):.4g} for a non-steel girder"
        out["kumai_hz"] = kumai
        out["kumai_form"] = form
    return out


def modes_dict(hull_model: HullModel, modal: ModalModel) -> dict:
    """The ``virtualrig modes --json`` document."""
    hull = hull_model.hull
    theory = beam_theory_hz(hull, len(modal))
    modes = []
    for n in range(len(modal)):
        modes.append({
            "index": n + 1,
            "kind": modal.kinds[n],
            "nodes": modal.nodes[n],
            "flexible_mode": flexible_mode_number(modal, n),
            "frequency_hz": float(modal.frequency_hz[n]),
            "beam_theory_hz": None if theory is None or n >= len(theory) else float(theory[n]),
            "modal_mass_kg": float(modal.modal_mass[n]),
            "zeta": float(modal.zeta[n]),
            "zeta_uncoupled": float(modal.zeta_modal[n]),
        })
    similitude = hull.scaling
    doc = {
        "hull": hull.name,
        "title": hull.title,
        "segments": hull_model.n_segments,
        "rigid": hull_model.rigid,
        "timestep_s": float(hull_model.model.opt.timestep),
        "modes": modes,
        "two_node_estimates": two_node_estimates(hull, modal),
    }
    if similitude is not None:
        doc["similitude"] = {
            "kind": similitude.kind, "length_scale": similitude.length_scale,
            "modulus_scale": similitude.modulus_scale, "prototype": similitude.prototype,
            "bending_frequency_scale": similitude.bending_frequency_scale,
            "restoring_frequency_scale": similitude.restoring_frequency_scale,
            "frequency_scale": similitude.frequency_scale,
        }
    return doc


def modes_table(doc: dict) -> str:
    """A readable table of a :func:`modes_dict` document."""
    lines = [f"{doc['title']}",
             f"{doc['segments']} segments{' (rigid hull)' if doc['rigid'] else ''}, "
             f"time step {doc['timestep_s']:g} s", ""]
    lines.append(f"{'mode':>4}  {'kind':<8} {'f (Hz)':>11} {'beam (Hz)':>11} {'diff':>8} "
                 f"{'N_nn (kg)':>11} {'zeta':>8}")
    for m in doc["modes"]:
        label = m["kind"] if m["nodes"] is None else f"{m['nodes']}-node"
        theory = m["beam_theory_hz"]
        diff = "" if theory is None else f"{100 * (m['frequency_hz'] / theory - 1):+.3f}%"
        theory_text = "" if theory is None else f"{theory:11.5g}"
        lines.append(f"{m['index']:>4}  {label:<8} {m['frequency_hz']:11.5g} {theory_text:>11} {diff:>8} "
                     f"{m['modal_mass_kg']:11.4g} {100 * m['zeta']:7.3f}%")
    est = doc["two_node_estimates"]
    if est["model_hz"] is not None:
        lines += ["", f"2-node frequency: model {est['model_hz']:.4g} Hz"]
        if est["published_hz"] is not None:
            lines.append(f"  published estimate {est['published_hz']:.4g} Hz "
                         f"({100 * (est['model_hz'] / est['published_hz'] - 1):+.1f}% from it): "
                         f"{est['published_source']}")
        if est["kumai_hz"] is not None:
            lines.append(f"  Kumai's formula {est['kumai_hz']:.4g} Hz "
                         f"({100 * (est['model_hz'] / est['kumai_hz'] - 1):+.1f}% from it): {est['kumai_form']}")
    sim = doc.get("similitude")
    if sim:
        single = sim["frequency_scale"]
        lines += ["", f"Scale model ({sim['kind']} similitude, lambda = {sim['length_scale']:g}, "
                      f"e = {sim['modulus_scale']:.4g}) of '{sim['prototype']}': bending terms of omega scale by "
                      f"{sim['bending_frequency_scale']:.4g}, restoring terms by "
                      f"{sim['restoring_frequency_scale']:.4g}"
                      + (f"; every frequency by {single:.4g}." if single else " (a distorted model).")]
    return "\n".join(lines)
