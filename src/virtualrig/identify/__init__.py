"""Damping identification (SSC-306 sections 2.1.2 to 2.1.4, 3.4): pure Python, no mujoco.

Every method reads measured channels only (``timeseries.npz``) and the model's mode shapes as a test
engineer would have them from a finite-element model (``results.json``'s ``modal_model``), so it runs on
real test data written in the same format.  :func:`identify_run` applies every method to a run and scores
each against the ground truth when it is there; :func:`decay` analyses one free decay on its own.
"""

from virtualrig.identify.data import RunData, load_run
from virtualrig.identify.decay import decay, decaying_cosine_fit, log_decrement
from virtualrig.identify.methods import Estimate, descriptors, half_power, modal_filter
from virtualrig.identify.pipeline import identify_run

__all__ = ["Estimate", "RunData", "decay", "decaying_cosine_fit", "descriptors", "half_power", "identify_run",
           "load_run", "log_decrement", "modal_filter"]
