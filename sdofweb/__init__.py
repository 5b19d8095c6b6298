"""sdofweb: exact responses of the oscillator m x'' + c x' + k x = P0 sin(ωt).

>>> import numpy as np
>>> import sdofweb as sw
>>> osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
>>> r = sw.free_response(osc, x0=0.3, v0=0.5, t=np.linspace(0.0, 30.0, 1501))
>>> round(float(r.x[0]), 12), osc.regime
(0.3, 'underdamped')

The models beyond the linear oscillator live in submodules (:data:`SUBMODULES`), imported on first
use so that ``import sdofweb`` stays fast: ``sdofweb.energy`` (energy balance and the phase
portrait), ``sdofweb.phenomena`` (damping regimes, resonance build-up, beats, decrements),
``sdofweb.transmissibility`` (base excitation, transmitted force, rotating unbalance),
``sdofweb.elements`` (stiffness from geometry), ``sdofweb.friction`` (Coulomb damping),
``sdofweb.hanging`` (the mass hung under gravity), ``sdofweb.hysteretic``, ``sdofweb.excitation``
(any forcing, exact discretisation), ``sdofweb.measurement`` and ``sdofweb.identification``
(measured free decays), ``sdofweb.readers`` and ``sdofweb.lab`` (the files students export,
the column and the window chosen: :func:`identify_file` in one call), ``sdofweb.examples``
(shipped records) and ``sdofweb.beams``.

Input range, the same for every function of the core: every input is limited to |value| <= 1e30 in
SI units; m, k and every other quantity that must be > 0 and is divided by (lengths, EI, periods,
time steps) >= 1e-30; damping c and other quantities that may be 0 have no lower bound (subnormal
damping is the undamped oscillator); integer counts at most 100000. Outside it a ValueError names
the parameter and the bound (the checks: :mod:`sdofweb.validation`).
"""

import importlib

from sdofweb.frequency import amplification, amplification_peak, frequency_response, phase_lag
from sdofweb.oscillator import REGIMES, Oscillator
from sdofweb.response import ForcedResponse, Response, forced_response, free_response

__all__ = [
    "REGIMES",
    "ForcedResponse",
    "Oscillator",
    "Response",
    "amplification",
    "amplification_peak",
    "forced_response",
    "free_response",
    "frequency_response",
    "identify_file",
    "phase_lag",
]

#: The model submodules, imported on first attribute access so that ``import sdofweb`` stays fast.
SUBMODULES = (
    "beams",
    "elements",
    "energy",
    "examples",
    "excitation",
    "friction",
    "hanging",
    "hysteretic",
    "identification",
    "lab",
    "measurement",
    "phenomena",
    "readers",
    "transmissibility",
)


def __getattr__(name: str):
    """Import a model submodule on first attribute access (``sdofweb.beams`` …)."""
    if name in SUBMODULES:
        return importlib.import_module(f"sdofweb.{name}")
    if name == "identify_file":  # imported on first use: it needs scipy.signal and the readers
        return importlib.import_module("sdofweb.lab").identify_file
    raise AttributeError(f"module 'sdofweb' has no attribute {name!r}")


def __dir__() -> list[str]:
    """The exported names, the submodules and the module's own attributes."""
    return sorted({*globals(), *SUBMODULES})
