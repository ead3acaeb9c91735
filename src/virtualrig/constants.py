"""Physical constants and the rig's defaults, each written once, with where it comes from (SI units).

Everything that more than one stage needs lives here, at the bottom of the package, so that a default can
not drift apart between, say, the builder and the sequence.
"""

from __future__ import annotations

STANDARD_GRAVITY = 9.80665
"""g₀, in m/s² (the conventional standard gravity, CGPM 1901).  Also the weight of a mass unit where SSC-306
uses tons as units of force."""

SEA_WATER_DENSITY = 1025.0
"""ρ of sea water, in kg/m³ (the usual naval-architecture value at 15 °C)."""

STEEL_DENSITY = 7850.0
"""Density of steel, in kg/m³.  Only sizes the looks of weights and exciter masses in the 3-D views."""

MIN_SEGMENTS = 10
"""SSC-306 section 3.5.1: at least ten segments make a segmented model meaningful."""

MAX_SEGMENTS = 200
"""The most segments a model may have.  With Kelvin–Voigt joint damping the time step falls as N⁴ (README,
performance): 100 segments need 1.6 × 10⁻⁵ s, 200 about 10⁻⁶ s, so a run would take days; the modal analysis
of more is no longer quick either."""

DEFAULT_SEGMENTS = 20
"""Segments of a model when nothing says otherwise: the 2- to 6-node modes of a uniform hull within 0.05 % of
the continuous beam (README, "measured against theory")."""

SURVEY_MODES = 10
"""How many natural frequencies the survey identifies (SSC-306 section 3.5.5.1: "the first ten")."""

SURVEY_STOP_FACTOR = 1.25
"""The survey's sweep ends this far above the highest of its :data:`SURVEY_MODES` frequencies, unless the
scenario sets ``sequence.survey.f_stop``."""

SAMPLES_PER_TOP_MODE = 5.0
"""The default sample rate as a multiple of the highest of the survey's :data:`SURVEY_MODES` frequencies."""

DEFAULT_LENGTH_TO_BEAM = 8.0
"""L/B where a hull file gives no beam (only the looks and the inertia of roll use it)."""

DEFAULT_LENGTH_TO_DEPTH = 15.0
"""L/D where a hull file gives no depth."""

DEFAULT_DRAUGHT_RATIO = 0.55
"""Draught as a share of the depth where a hull file gives none (a loaded bulk carrier's)."""

DEFAULT_SHAPE_UNCERTAINTY = 0.03
"""Relative rms error of a test article's model mode shapes at the channels, as identification assumes it
when nothing says otherwise (a scenario's ``identification.shape_uncertainty``, ``identify
--shape-uncertainty``): what a ±10 % error in the fore-aft distribution of the bending stiffness does to the
3- to 6-node shapes of the shipped hulls at the five stations (1.5 to 3.6 %; ``tests/test_shape_uncertainty.py``
measures it)."""
