"""Where the compiled callbacks find mjData's arrays (:mod:`virtualrig.model.compiled_callbacks`).

The offsets are checked against the arrays' own addresses in models other than the two the search used, and
the search is checked to stay inside the C struct: it may only read words that lie before the struct's
later array pointers.  The struct is about 160 kB, large enough for the C library to give it a memory
mapping of its own, so a read past its end can land on an unmapped page and kill the process (a 1024-word
read once killed a programme worker in CI).
"""

from __future__ import annotations

import ctypes

import mujoco
import numpy as np

from virtualrig.description.hull_file import load_hull
from virtualrig.model import compiled_callbacks
from virtualrig.model.assembly import build
from virtualrig.paths import hull_file


def _word(data: mujoco.MjData, offset: int) -> int:
    return int(ctypes.c_uint64.from_address(data._address + 8 * offset).value)


def test_offsets_hold_the_addresses_of_the_arrays_in_a_hull_model():
    offsets = compiled_callbacks.data_offsets()
    hull = build(load_hull(hull_file("cort")), 12)
    data = mujoco.MjData(hull.model)
    for name, offset in offsets.items():
        if getattr(data, name).size:  # numpy gives an empty array an address of its own
            assert _word(data, offset) == getattr(data, name).ctypes.data, name
    other = mujoco.MjData(mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body><freejoint/><geom size=".1"/></body></worldbody></mujoco>'))
    for name in ("qpos", "qvel", "qfrc_passive"):  # this model has no act
        assert _word(other, offsets[name]) == getattr(other, name).ctypes.data, name


def test_the_search_reads_nothing_past_the_structs_later_array_pointers():
    model = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body><joint name="a" type="slide"/><geom size=".1"/></body></worldbody>'
        '<actuator><general joint="a" dyntype="integrator"/></actuator></mujoco>')
    data = mujoco.MjData(model)
    offsets = compiled_callbacks.data_offsets()
    chunk = compiled_callbacks.SCAN_CHUNK_WORDS
    last_field = max(offsets.values())
    # The most the search reads: up to its stop (the last field + 1 + chunk), rounded up to whole chunks.
    words_read = int(np.ceil((last_field + 1 + chunk) / chunk)) * chunk
    later = compiled_callbacks._pointer_hits(data, [data.cfrc_ext.ctypes.data])[0]
    assert later, "cfrc_ext's pointer was not found"
    assert words_read <= max(later), (words_read, max(later))
