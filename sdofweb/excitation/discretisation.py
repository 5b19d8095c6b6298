"""The exact sampled response to a :class:`~sdofweb.excitation.Forcing`: a first-order hold.

For a force that is linear between samples, the state equation d/dt [x, v] = A [x, v] + [0, f/m]
has the exact discretisation

    [x, v]_{n+1} = Φ [x, v]_n + Γ0 f(t_n⁺) + Γ1 f(t_{n+1}⁻),   Φ = e^{A Δt},

with Φ, Γ0, Γ1 from the matrix exponential of an augmented matrix (Van Loan's method), valid in
every regime including ζ = 1. The recurrence is summed with two first-order filters
(scipy.signal.lfilter, in C) through the Cayley–Hamilton identity Φ^j = λ2^j I + D_j (Φ − λ2 I),
with λ1,2 = e^{p1,2 Δt} the eigenvalues of Φ and D_j = Σ_{i<j} λ1^i λ2^{j−1−i}: no eigenvectors, so
no loss at a double root, and Φ − λ2 I = h(Δt)(A − p2 I) exactly, h being the impulse kernel.
Unlike a second-order direct-form filter, whose poles move by about ε/(ωnΔt) when its coefficients
are rounded, the poles λ1,2 here carry full relative precision, so the phase does not drift.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sdofweb import _checks
from sdofweb.excitation.forcing import Forcing
from sdofweb.oscillator import Oscillator
from sdofweb.response import Response, free_response

#: The largest ωn Δt, in rad, of one sample interval :func:`discretise` accepts (160 000 periods).
MAX_STEP_PHASE = 1e6

#: The largest c Δt / m of one sample interval :func:`discretise` accepts.
MAX_STEP_DECAY = 1e30

__all__ = [
    "MAX_STEP_DECAY",
    "MAX_STEP_PHASE",
    "Discretisation",
    "discretise",
    "excitation_response",
]


@dataclass(frozen=True)
class Discretisation:
    """The exact first-order-hold discretisation of the oscillator over one sample interval.

    Attributes
    ----------
    step : float
        The sample interval Δt in s.
    transition : numpy.ndarray
        Φ = e^{AΔt}, 2×2 (rows x, v); dimensionless, s and 1/s entries.
    start_gain : numpy.ndarray
        Γ0, the state at Δt per newton of force at the start of the interval (m/N, m/(N·s)).
    end_gain : numpy.ndarray
        Γ1, the same per newton at the end of the interval.
    """

    step: float
    transition: np.ndarray
    start_gain: np.ndarray
    end_gain: np.ndarray


def discretise(osc: Oscillator, step: float) -> Discretisation:
    """Φ, Γ0 and Γ1 of the first-order hold, by Van Loan's augmented matrix exponential.

    Parameters
    ----------
    osc : Oscillator
        The system.
    step : float
        Sample interval Δt in s, > 0, with ωn Δt <= 1e6 rad and c Δt / m <= 1e30.

    Returns
    -------
    Discretisation
        exp of [[A, B, 0], [0, 0, 1], [0, 0, 0]] Δt holds Φ, the response to a constant unit force
        (Γ0 + Γ1) and to a unit-slope ramp ((Γ1 Δt)), so Γ1 = ramp / Δt and Γ0 = constant − Γ1.

    Raises
    ------
    ValueError
        If ``step`` is not finite and > 0, or spans more than ``MAX_STEP_PHASE`` radians of the
        natural frequency (the rounding of the exponential, about 1e-16 ωnΔt, then swamps the
        phase from one sample to the next), or more than ``MAX_STEP_DECAY`` of c/m (the
        exponential's scaling and squaring overflows).
    """
    from scipy import linalg  # deferred: importing scipy.linalg takes about 0.3 s

    step = _checks.positive("step", step)
    if osc.omega_n * step > MAX_STEP_PHASE:
        raise ValueError(
            f"step must be at most {MAX_STEP_PHASE:g}/ωn = {MAX_STEP_PHASE / osc.omega_n!r} s "
            f"(ωn = {osc.omega_n!r} rad/s), got {step!r}"
        )
    if 2.0 * osc.sigma * step > MAX_STEP_DECAY:
        raise ValueError(
            f"step must be at most {MAX_STEP_DECAY:g} m/c = {MAX_STEP_DECAY / (2.0 * osc.sigma)!r}"
            f" s (c/m = {2.0 * osc.sigma!r} 1/s), got {step!r}"
        )
    # In the balanced state (x, v/ωn) the system matrix is [[0, ωn], [−ωn, −2σ]] and the input
    # (0, 1/(m ωn)): no entry is ωn² or 1/m, whose spread (up to 1e60 in range) defeats expm.
    omega_n = osc.omega_n
    augmented = np.zeros((4, 4))
    augmented[0, 1] = omega_n
    augmented[1, 0] = -omega_n
    augmented[1, 1] = -2.0 * osc.sigma
    augmented[1, 2] = 1.0  # the input is linear in B: scaled by 1/(m ωn) below
    augmented[2, 3] = 1.0 / step  # the ramp in units of Δt: its column of the exponential / Δt
    exponential = linalg.expm(augmented * step)
    unbalance = np.array([1.0, omega_n])
    transition = exponential[:2, :2] * np.outer(unbalance, 1.0 / unbalance)
    input_gain = unbalance / (osc.m * omega_n)
    end_gain = exponential[:2, 3] * input_gain
    start_gain = exponential[:2, 2] * input_gain - end_gain
    return Discretisation(step, transition, start_gain, end_gain)


def excitation_response(
    osc: Oscillator, forcing: Forcing, *, x0: float = 0.0, v0: float = 0.0
) -> Response:
    """Exact sampled response of m x'' + c x' + k x = f(t) to a :class:`Forcing`.

    Parameters
    ----------
    osc : Oscillator
        The system.
    forcing : Forcing
        The force, piecewise linear between its sample instants (see the module notes).
    x0 : float, optional
        Displacement at the first sample, in m (default 0).
    v0 : float, optional
        Velocity at the first sample, in m/s, before any impulse there (default 0).

    Returns
    -------
    Response
        x in m and v in m/s just after each instant (after its impulse), exact for the
        piecewise-linear force up to rounding that grows about linearly with the number of samples;
        a = (f(t⁺) − c v − k x) / m in m/s² from the equation of motion, whose absolute error is
        about 1e-16 × (|f|/m + c|v|/m + k|x|/m).

    Raises
    ------
    ValueError
        If x0 or v0 is not finite, ``forcing`` is not a Forcing, or its sample interval is
        beyond the range of :func:`discretise`.
    """
    if not isinstance(forcing, Forcing):
        raise ValueError(f"forcing must be a Forcing, got {type(forcing).__name__}")
    x0 = _checks.finite("x0", x0)
    v0 = _checks.finite("v0", v0)
    t, n = forcing.t, forcing.t.size
    inputs = np.empty((2, n))
    if n:
        inputs[:, 0] = (x0, v0 + forcing.impulses[0] / osc.m)
    if n > 1:
        # w_0 is the initial state and w_j the input over (t_{j−1}, t_j]:
        # state_n = Σ_{j<=n} Φ^{n−j} w_j
        step = forcing.step
        hold = discretise(osc, step)
        start, end = forcing.after[:-1], forcing.before[1:]
        inputs[:, 1:] = hold.start_gain[:, None] * start + hold.end_gain[:, None] * end
        inputs[1, 1:] += forcing.impulses[1:] / osc.m
        state = _sum_powers(osc, step, inputs)
    else:
        state = inputs
    x, v = state[0], state[1]
    a = (forcing.after - osc.c * v - osc.k * x) / osc.m
    return Response(t.copy(), x, v, a)


def _sum_powers(osc: Oscillator, step: float, inputs: np.ndarray) -> np.ndarray:
    """Σ_{j<=n} Φ^{n−j} w_j for each n, by Φ^j = λ2^j I + D_j h(Δt)(A − p2 I), 2 × n."""
    from scipy import signal  # deferred: importing scipy.signal takes about 0.7 s

    p1, p2 = osc.roots
    if p1.imag == 0.0:
        p1, p2 = p1.real, p2.real
    lambda1, lambda2 = np.exp(p1 * step), np.exp(p2 * step)
    geometric = signal.lfilter([1.0], [1.0, -lambda2], inputs, axis=-1)
    divided = signal.lfilter([0.0, 1.0], [1.0, -lambda1], geometric, axis=-1)
    impulse_kernel = free_response(osc, x0=0.0, v0=1.0, t=np.array([step])).x[0]
    shifted = np.array([[-p2, 1.0], [-osc.k / osc.m, p1]])  # A − p2 I, since p1 + p2 = −c/m
    state = geometric + impulse_kernel * (shifted @ divided)
    return np.ascontiguousarray(state.real)
