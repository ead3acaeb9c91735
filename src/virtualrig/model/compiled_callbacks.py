"""What the rig's numba-compiled MuJoCo callbacks share: where mjData keeps its state arrays, and a way to
turn a stored address back into a pointer inside compiled code.

A callback receives ``const mjData*`` only; the arrays it needs (``qpos``, ``qvel``, ``act``,
``qfrc_passive``) are pointers inside that struct.  Their word offsets are the library's layout, not the
model's, and are found at run time by looking for the arrays' addresses in the struct's memory
(:func:`data_offsets`).  Used by :mod:`virtualrig.model.speed_forces` (the forward-speed forces) and
:mod:`virtualrig.model.cargo_friction` (the bulk cargo's friction elements).  numba is imported by the
callers when a model needs a callback, not before: it costs about a second.
"""
from __future__ import annotations

import contextlib
import ctypes
import threading

import mujoco
import numpy as np

from virtualrig.errors import ModelError

FIELDS = ("qpos", "qvel", "act", "qfrc_passive")
"""The mjData arrays a compiled callback may read or write."""

_OFFSETS: dict[str, int] | None = None


def data_offsets() -> dict[str, int]:
    """Word offsets of the :data:`FIELDS` pointers inside the C mjData struct, by field name.

    Found by looking for the arrays' addresses in the struct's memory, in two structurally different models
    (a zero-size array shares its neighbour's address, so one model alone can be ambiguous, and ``buffer``
    points where ``qpos`` does).  Refuses loudly if an answer is not unique.  Tested against ``mj_forward``
    in the test suite.
    """
    global _OFFSETS
    if _OFFSETS is not None:
        return _OFFSETS
    xmls = ['<mujoco><worldbody><body><joint name="a" type="slide"/><geom size=".1"/></body></worldbody>'
            '<actuator><general joint="a" dyntype="integrator"/></actuator></mujoco>',
            '<mujoco><worldbody><body><joint name="a" type="hinge"/><joint name="b" type="slide"/>'
            '<geom size=".1"/><site name="s"/></body></worldbody><actuator><motor joint="a"/>'
            '<general joint="b" dyntype="filter" dynprm="0.1"/><general joint="a" dyntype="integrator"/>'
            '</actuator><sensor><accelerometer site="s"/></sensor><tendon><fixed name="t">'
            '<joint joint="a" coef="1"/></fixed></tendon></mujoco>']
    found = []
    for xml in xmls:
        model = mujoco.MjModel.from_xml_string(xml)
        data = mujoco.MjData(model)
        found.append(_pointer_hits(data, [getattr(data, name).ctypes.data for name in FIELDS]))
    common = {name: sorted(found[0][k] & found[1][k]) for k, name in enumerate(FIELDS)}
    # mjdata.h declares ``buffer`` (which points at the first array, qpos) two words before ``qpos``, and
    # ``qpos`` directly before ``qvel``: take the qpos candidate next to qvel.
    if len(common["qvel"]) == 1 and common["qvel"][0] - 1 in common["qpos"]:
        common["qpos"] = [common["qvel"][0] - 1]
    for name, candidates in common.items():
        if len(candidates) != 1:
            raise ModelError(f"could not locate mjData.{name} in this MuJoCo build (candidates {candidates}); "
                             "the compiled callbacks cannot run")
    _OFFSETS = {name: candidates[0] for name, candidates in common.items()}
    return _OFFSETS


SCAN_CHUNK_WORDS = 8
"""Words read at a time while looking for the pointers, and how far past the last one found the scan goes.
The C struct is about 160 kB and may sit alone in its own memory mapping, so a read that runs more than a
few words past its array pointers can touch an unmapped page and kill the process (a 1024-word chunk once
did, in a worker of the test suite).  mjdata.h declares over a dozen more ``mjtNum*`` arrays directly after
``qfrc_passive``, so 16 words past it stay inside the struct."""


def _pointer_hits(data: mujoco.MjData, targets: list[int]) -> list[set[int]]:
    """Word offsets inside ``data``'s C struct that hold each address of ``targets``, reading forward a few
    words at a time and stopping :data:`SCAN_CHUNK_WORDS` words (at most twice that) past the point where
    every target has been seen."""
    hits: list[set[int]] = [set() for _ in targets]
    start, stop = 0, None
    while stop is None or start < stop:
        words = np.ctypeslib.as_array((ctypes.c_uint64 * SCAN_CHUNK_WORDS).from_address(data._address + 8 * start))
        for k, target in enumerate(targets):
            hits[k] |= {start + int(i) for i in np.nonzero(words == target)[0]}
        start += SCAN_CHUNK_WORDS
        if stop is None and all(hits):
            stop = max(max(h) for h in hits) + 1 + SCAN_CHUNK_WORDS
        if start > 4_000_000:
            raise ModelError("mjData's state arrays were not found in the first 32 MB of the struct; the "
                             "compiled callbacks cannot run with this MuJoCo build")
    return hits


def pointer_intrinsic():
    """A numba intrinsic ``as_pointer(address)`` that turns a uint64 address into a ``void*``."""
    from numba import types
    from numba.core import cgutils
    from numba.extending import intrinsic

    @intrinsic
    def as_pointer(typingctx, address):
        def codegen(context, builder, signature, args):
            return builder.inttoptr(args[0], cgutils.voidptr_t)
        return types.voidptr(address), codegen

    return as_pointer


class ParameterSlot:
    """One word of memory that a compiled callback reads, at run time, to find the parameters of the model it
    runs for: the address of a float64 array (0 while none is installed).

    numba freezes the global arrays and numbers a function uses into its machine code, so a callback that
    closes over one model's numbers must be compiled again for every model built (0.2 to 0.4 s each; a water
    condition builds a model a dozen times or more on its way to its frequency fixed point, and a bulk-cargo
    condition of the full-scale CORT spent 12 s of its 15 s of set-up compiling).  The slot's own address is the
    only number frozen into the code, so one compilation serves every model.  Callbacks are process-global and
    one model of a kind is installed at a time (:func:`installed_exclusively`), so one slot per kind is enough.
    """

    def __init__(self):
        self._word = np.zeros(1, dtype=np.uint64)
        self._held: np.ndarray | None = None
        self.address = int(self._word.ctypes.data)
        """Where the word is: a constant of the compiled code."""
        self._compiled = None
        self._compile_lock = threading.Lock()

    def compiled(self, compile_callbacks):
        """What ``compile_callbacks(address)`` returns (the kind's cfuncs, reading this slot at ``address``),
        compiled on the first call in this process and the same object on every later one."""
        with self._compile_lock:
            if self._compiled is None:
                self._compiled = compile_callbacks(self.address)
            return self._compiled

    @contextlib.contextmanager
    def pointing_at(self, parameters: np.ndarray):
        """Point the slot at ``parameters`` (contiguous float64, kept alive here) for a ``with`` block."""
        if parameters.dtype != np.float64 or not parameters.flags.c_contiguous:
            raise ModelError("compiled callback parameters must be a contiguous float64 array")
        self._held = parameters
        self._word[0] = parameters.ctypes.data
        try:
            yield
        finally:
            self._word[0] = 0
            self._held = None


@contextlib.contextmanager
def installed_exclusively(lock: threading.Lock, what: str, callbacks: dict, slot: ParameterSlot | None = None,
                          parameters: np.ndarray | None = None):
    """Set each ``setter: cfunc`` of ``callbacks`` (for example ``mujoco.set_mjcb_passive``) for a ``with``
    block and unset it after, with ``slot`` (if any) pointing at the model's ``parameters`` all the while.
    MuJoCo's callbacks are process-global, so ``lock`` (one per kind) refuses a second model of the same kind
    while one is installed."""
    if not lock.acquire(blocking=False):
        raise ModelError(f"{what}: another model's callbacks are already installed in this process")
    try:
        with contextlib.nullcontext() if slot is None else slot.pointing_at(parameters):
            try:
                for setter, function in callbacks.items():
                    setter(function.ctypes)
                yield
            finally:
                for setter in callbacks:
                    setter(None)
    finally:
        lock.release()
