"""Mode shapes from the survey itself, for a test without a model: the operating deflection shapes at the survey's
peaks, at the accelerometer stations.

They are not mass-normalised and are known at the stations only (not at the exciters or the dynamometers'
joints), so they serve the modal filter of the free decays (whose ζ does not depend on the shapes' scale) and
nothing that needs a modal mass or force: the steady-state methods, eq. 2-28 and the distribution do not run
on them.  Each operating shape holds some of its neighbours (the mobility's real part at the peak); the stated
shape uncertainty widens the decays' intervals for it.  The flexible shapes of a 6 s survey of the 1/100 CORT at
40 dB are within 0.3 to 1 % (rms) of the model's; its peaks below the 2-node mode are not the rigid modes (the
sweep passes them before the response builds up), so the decay filter takes the rigid motion as the span
w = a + b·x instead (:func:`virtualrig.identify.modal_decay.rigid_body_records`).
"""

from __future__ import annotations

import numpy as np

from virtualrig.constants import SURVEY_MODES
from virtualrig.errors import InputError
from virtualrig.identify.data import RunData
from virtualrig.identify.frf import survey_h1
from virtualrig.spectral import operating_shapes, survey_peaks

KIND = "survey operating shapes"
"""The ``kind`` of a model made of the survey's operating shapes."""
MATCH = 0.05
"""A test mode is the survey peak within this share of its frequency (the dwell's or the decay's)."""


def survey_shape_model(data: RunData, source: str | None = None) -> dict:
    """A model of the test's survey operating shapes (the layout of a model file's ``modes``, with ``kind``
    :data:`KIND`): one record per survey peak, the test's modes named by their dwell or decay frequency.

    Raises InputError where the test has no survey, or its displacement gauges are not at the accelerometers'
    stations (the shapes are measured at the latter).
    """
    survey = data.results.get("survey")
    if survey is None or "survey" not in data.phases:
        raise InputError("shapes from the survey: the test has no survey phase", source=source)
    acc_x = [float(x) for c, x in zip(data.channels, data.x, strict=True) if c.startswith("acc_")]
    disp_x = [float(x) for c, x in zip(data.channels, data.x, strict=True) if c.startswith("disp_")]
    if disp_x and (len(disp_x) != len(acc_x) or max(abs(a - b) for a, b in zip(acc_x, disp_x, strict=True)) > 1e-3):
        raise InputError("shapes from the survey: the displacement gauges must be at the accelerometers' stations "
                         f"(the shapes are measured there), got {disp_x} against {acc_x} m", source=source)
    frf, mobility, _ = survey_h1(data)
    f_start = survey.get("f_start_hz", frf.frequency[1])
    f_stop = survey.get("f_stop_hz", data.sample_rate / 2)
    peaks = survey_peaks(frf, mobility, f_start, f_stop, SURVEY_MODES)
    if not len(peaks):
        raise InputError("shapes from the survey: it shows no resonance peak", source=source)
    shapes = operating_shapes(frf.frequency, mobility, peaks)
    named = {}
    for item in [*data.results.get("dwell", []), *data.results.get("decay", [])]:
        f = item.get("survey_frequency_hz", item["frequency_hz"])
        k = int(np.argmin(np.abs(np.log(peaks / f))))
        if abs(np.log(peaks[k] / f)) < MATCH:
            named.setdefault(k, item["mode"])
    records = []
    for k, (f, shape) in enumerate(zip(peaks, shapes, strict=True)):
        mode = named.get(k)
        records.append({"index": k + 1, "label": f"{mode + 1}-node" if mode else f"survey peak {f:.4g} Hz",
                        "flexible_mode": mode, "frequency_hz": float(f), "deflection_at_stations": shape.tolist(),
                        "deflection_at_exciters": [], "bending_moment_at_joints": [], "deflection_on_grid": [],
                        "slope_on_grid": []})
    return {"kind": KIND, "source": f"the survey's operating shapes at its {len(peaks)} peaks (not mass-normalised)",
            "stations_m": acc_x, "exciters_m": [], "joints_m": [], "modes": records, "held_modes": records}


def mass_normalised(data: RunData) -> bool:
    """Whether the test's model has mass-normalised shapes (a model file or a simulation's), not the survey's."""
    return data.has_model and data.modal_model.get("kind") != KIND
