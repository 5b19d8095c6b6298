"""Any excitation: forcing signals on a uniform time grid, the exact sampled response to them,
the steady response to a periodic force, and random vibration.

- :mod:`~sdofweb.excitation.forcing`: steps, pulses, impulses, ramps, periodic waves and
  band-limited noise, each a :class:`Forcing` (piecewise linear between samples);
- :mod:`~sdofweb.excitation.discretisation`: the exact first-order-hold discretisation and
  :func:`excitation_response`, exact in every regime including ζ = 1;
- :mod:`~sdofweb.excitation.fourier`: Fourier series of square and sawtooth waves and the
  steady response harmonic by harmonic;
- :mod:`~sdofweb.excitation.random_vibration`: the response spectra of random forcing against
  |H|² and the theoretical RMS.

Every name below is also importable from ``sdofweb.excitation`` itself.

>>> import numpy as np
>>> from sdofweb import Oscillator, excitation
>>> t = np.linspace(0.0, 10.0, 1001)
>>> step = excitation.step_force(t, amplitude=2.0)
>>> response = excitation.excitation_response(Oscillator(m=1.0, c=0.0, k=4.0), step)
>>> exact = 0.5 * (1.0 - np.cos(2.0 * t))  # (P/k)(1 − cos ωn t), up to twice P/k
>>> bool(np.allclose(response.x, exact, rtol=0.0, atol=1e-12))
True
"""

from sdofweb.excitation.discretisation import (
    MAX_STEP_DECAY,
    MAX_STEP_PHASE,
    Discretisation,
    discretise,
    excitation_response,
)
from sdofweb.excitation.forcing import (
    Forcing,
    RandomForcing,
    harmonic_force,
    impulse_force,
    ramp_force,
    random_force,
    rectangular_pulse,
    sawtooth_wave,
    square_wave,
    step_force,
)
from sdofweb.excitation.fourier import (
    FourierSeries,
    HarmonicResponse,
    periodic_steady_response,
    sawtooth_series,
    square_wave_series,
)
from sdofweb.excitation.random_vibration import RandomResponseSpectra, random_response_spectra

__all__ = [
    "MAX_STEP_DECAY",
    "MAX_STEP_PHASE",
    "Discretisation",
    "Forcing",
    "FourierSeries",
    "HarmonicResponse",
    "RandomForcing",
    "RandomResponseSpectra",
    "discretise",
    "excitation_response",
    "harmonic_force",
    "impulse_force",
    "periodic_steady_response",
    "ramp_force",
    "random_force",
    "random_response_spectra",
    "rectangular_pulse",
    "sawtooth_series",
    "sawtooth_wave",
    "square_wave",
    "square_wave_series",
    "step_force",
]
