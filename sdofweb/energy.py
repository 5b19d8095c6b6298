"""Energy of the oscillator along its exact motion, and its phase portrait.

Along m x'' + c x' + k x = P(t) with P(t) = P0 sin(ωt) the energy balance is

    KE(t) + PE(t) + D(t) − W(t) = E0,

with KE = ½ m v², PE = ½ k x², the energy dissipated by the damper D(t) = ∫₀ᵗ c v² dτ, the work
done by the force W(t) = ∫₀ᵗ P v dτ and the initial energy E0 = ½ m v0² + ½ k x0². The two
integrals are computed independently of KE and PE, by Gauss–Legendre quadrature of the exact
velocity, so the residual KE + PE + D − W − E0 measures how well the balance holds: it stays at
rounding level.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from sdofweb import _checks
from sdofweb.frequency import frequency_response, phase_lag, undamped_resonance
from sdofweb.oscillator import Oscillator
from sdofweb.response import Response, forced_response, free_response

__all__ = [
    "MAX_INTERVALS",
    "MAX_PHASE_PER_INTERVAL",
    "QUADRATURE_NODES",
    "EnergyBalance",
    "energy_balance",
    "motion",
    "steady_amplitude_phase",
    "steady_ellipse",
]

#: Gauss–Legendre nodes per quadrature sub-interval.
QUADRATURE_NODES = 10
#: Largest rate × sub-interval length (dimensionless) integrated by one Gauss–Legendre rule; the
#: rule's error on e^{λτ} over such a sub-interval is far below float64 rounding.
MAX_PHASE_PER_INTERVAL = 2.0
#: Most quadrature sub-intervals one energy balance uses (memory: 10 nodes each).
MAX_INTERVALS = 200_000


def motion(
    osc: Oscillator,
    *,
    t: ArrayLike,
    x0: float,
    v0: float,
    P0: float = 0.0,
    omega: float = 0.0,
) -> Response:
    """The exact response to P0 sin(ωt) from x0, v0: free when P0 = 0, forced otherwise.

    Parameters
    ----------
    osc : Oscillator
        The system.
    t : array_like
        One-dimensional times in s, finite and >= 0.
    x0 : float
        Initial displacement in m.
    v0 : float
        Initial velocity in m/s.
    P0 : float, optional
        Force amplitude in N (default 0: free vibration).
    omega : float, optional
        Forcing circular frequency in rad/s, >= 0 (default 0).

    Returns
    -------
    Response
        x in m, v in m/s, a in m/s² (a ForcedResponse when P0 ≠ 0).
    """
    if P0 == 0.0:
        return free_response(osc, x0=x0, v0=v0, t=t)
    return forced_response(osc, P0=P0, omega=omega, t=t, x0=x0, v0=v0)


@dataclass(frozen=True)
class EnergyBalance:
    """Energies along a response, each shaped like ``t``, all in J.

    Attributes
    ----------
    t : numpy.ndarray
        Times in s, non-decreasing.
    kinetic : numpy.ndarray
        Kinetic energy ½ m v² in J.
    potential : numpy.ndarray
        Potential (spring) energy ½ k x² in J.
    dissipated : numpy.ndarray
        Energy dissipated by the damper since t = 0, ∫₀ᵗ c v² dτ in J (non-decreasing).
    input_work : numpy.ndarray
        Work done by the force since t = 0, ∫₀ᵗ P0 sin(ωτ) v dτ in J.
    initial : float
        Initial energy E0 = ½ m v0² + ½ k x0² in J.
    residual : numpy.ndarray
        KE + PE + D − W − E0 in J; zero in exact arithmetic.
    """

    t: np.ndarray
    kinetic: np.ndarray
    potential: np.ndarray
    dissipated: np.ndarray
    input_work: np.ndarray
    initial: float
    residual: np.ndarray

    @property
    def mechanical(self) -> np.ndarray:
        """Kinetic plus potential energy KE + PE in J."""
        return self.kinetic + self.potential

    @property
    def scale(self) -> float:
        """The largest energy in the balance (of KE + PE, D, |W| and E0) in J; 0 when all vanish."""
        arrays = (self.mechanical, self.dissipated, np.abs(self.input_work))
        return max(self.initial, *(float(a.max(initial=0.0)) for a in arrays))

    @property
    def relative_residual(self) -> float:
        """max |residual| divided by :attr:`scale` (dimensionless); 0 when no energy is present."""
        scale = self.scale
        return float(np.abs(self.residual).max(initial=0.0)) / scale if scale > 0.0 else 0.0


def _quadrature_grid(osc: Oscillator, omega: float, t: np.ndarray):
    """Nodes (s), weights (s) and the sample each sub-interval ends at, covering [0, t[-1]].

    Sub-intervals are no longer than MAX_PHASE_PER_INTERVAL over the rate the integrand keeps for
    the whole window (ω, ωd and the slow decay rate). A faster decay rate r (the fast root of an
    overdamped system) only matters while e^{−rt} is above rounding, so extra edges at multiples of
    MAX_PHASE_PER_INTERVAL / r are added over the first 40/r seconds only.
    """
    slow, fast = sorted(abs(root.real) for root in osc.roots)
    rate = max(omega, osc.omega_d, slow)
    edges = np.concatenate(([0.0], t))
    if fast > rate:
        early = np.arange(1, 21) * (MAX_PHASE_PER_INTERVAL / fast)
        edges = np.union1d(edges, early[early < edges[-1]])
    lengths = np.diff(edges)
    pieces = np.maximum(1.0, np.ceil(lengths * rate / MAX_PHASE_PER_INTERVAL))
    if pieces.sum() > MAX_INTERVALS:  # counted before the cast: 1e40 pieces leave int64
        raise ValueError(
            f"t spans {rate * edges[-1] / (2 * math.pi):.3g} periods of the fastest motion: "
            f"too many to integrate the energy (at most {MAX_INTERVALS} sub-intervals)"
        )
    pieces = pieces.astype(np.int64)
    piece_owner = np.repeat(np.arange(lengths.size), pieces)
    within = np.arange(piece_owner.size) - np.repeat(np.cumsum(pieces) - pieces, pieces)
    width = lengths[piece_owner] / pieces[piece_owner]
    start = edges[piece_owner] + within * width
    unit_nodes, unit_weights = np.polynomial.legendre.leggauss(QUADRATURE_NODES)
    nodes = start[:, None] + 0.5 * width[:, None] * (unit_nodes + 1.0)
    weights = 0.5 * width[:, None] * unit_weights
    # Each sub-interval counts towards the first sample at or after its right end.
    owner = np.searchsorted(t, edges[1:][piece_owner], side="left")
    return nodes, weights, owner


def energy_balance(
    osc: Oscillator,
    *,
    t: ArrayLike,
    x0: float,
    v0: float,
    P0: float = 0.0,
    omega: float = 0.0,
) -> EnergyBalance:
    """Kinetic, potential, dissipated and input energy along the exact response.

    Parameters
    ----------
    osc : Oscillator
        The system.
    t : array_like
        One-dimensional non-decreasing times in s, finite and >= 0 (the integrals start at 0).
    x0 : float
        Initial displacement in m.
    v0 : float
        Initial velocity in m/s.
    P0 : float, optional
        Force amplitude in N of P(t) = P0 sin(ωt) (default 0: free vibration).
    omega : float, optional
        Forcing circular frequency in rad/s (default 0).

    Returns
    -------
    EnergyBalance
        Energies in J at the times ``t``. D and W are integrated with
        :data:`QUADRATURE_NODES`-point Gauss–Legendre rules on sub-intervals no longer than
        :data:`MAX_PHASE_PER_INTERVAL` divided by the fastest rate max(|s1|, |s2|, ω), on the exact
        velocity at the nodes, then summed cumulatively.

    Raises
    ------
    ValueError
        If ``t`` is not a non-decreasing finite one-dimensional array of times >= 0, spans more
        than about :data:`MAX_INTERVALS` / 3 periods of the fastest motion, or another argument
        is invalid.
    """
    t = _checks.time_array(t)
    if t.size > 1 and np.any(np.diff(t) < 0.0):
        raise ValueError("t must be non-decreasing for the energy integrals")
    x0, v0 = _checks.finite("x0", x0), _checks.finite("v0", v0)
    P0, omega = _checks.finite("P0", P0), _checks.non_negative("omega", omega)
    response = motion(osc, t=t, x0=x0, v0=v0, P0=P0, omega=omega)
    kinetic = 0.5 * osc.m * response.v**2
    potential = 0.5 * osc.k * response.x**2
    initial = 0.5 * osc.m * v0 * v0 + 0.5 * osc.k * x0 * x0
    dissipated = np.zeros_like(t)
    input_work = np.zeros_like(t)
    if t.size:
        nodes, weights, owner = _quadrature_grid(osc, omega, t)
        velocity = motion(osc, t=nodes.ravel(), x0=x0, v0=v0, P0=P0, omega=omega).v
        velocity = velocity.reshape(nodes.shape)
        power_in = P0 * np.sin(omega * nodes) * velocity
        per_sample = np.zeros((2, t.size))
        np.add.at(per_sample[0], owner, (weights * (osc.c * velocity**2)).sum(axis=1))
        np.add.at(per_sample[1], owner, (weights * power_in).sum(axis=1))
        dissipated, input_work = np.cumsum(per_sample, axis=1)
    residual = (kinetic - initial) + potential + (dissipated - input_work)
    return EnergyBalance(t, kinetic, potential, dissipated, input_work, initial, residual)


def steady_amplitude_phase(osc: Oscillator, *, P0: float, omega: float) -> tuple[float, float]:
    """Amplitude X in m and phase lag ψ in rad of the steady state x_p = X sin(ωt − ψ).

    Parameters
    ----------
    osc : Oscillator
        The system.
    P0 : float
        Force amplitude in N.
    omega : float
        Forcing circular frequency in rad/s, >= 0.

    Returns
    -------
    tuple of float
        ``(X, psi)`` with X = |P0| |H(ω)| >= 0 in m and ψ = −arg H in [0, π] (for P0 >= 0).

    Raises
    ------
    ValueError
        At undamped resonance (c = 0, ω = ωn), where no steady state exists, and where X
        leaves float64 (within a subnormal damping of resonance).
    """
    P0 = _checks.finite("P0", P0)
    omega = _checks.non_negative("omega", omega)
    if undamped_resonance(osc, omega):
        raise ValueError(f"omega = {omega!r} is the undamped natural frequency: no steady state")
    amplitude = abs(P0) * abs(complex(frequency_response(osc, omega)))
    _checks.in_float64(f"P0 = {P0!r}, omega = {omega!r} and {osc}", amplitude)
    return amplitude, float(phase_lag(osc, omega))


def steady_ellipse(
    osc: Oscillator, *, P0: float, omega: float, points: int = 181
) -> tuple[np.ndarray, np.ndarray]:
    """The limit cycle (x/X)² + (v/(ωX))² = 1 of the steady state in the phase plane.

    Parameters
    ----------
    osc : Oscillator
        The system.
    P0 : float
        Force amplitude in N.
    omega : float
        Forcing circular frequency in rad/s, >= 0.
    points : int, optional
        Number of points on the closed curve (the last repeats the first).

    Returns
    -------
    tuple of numpy.ndarray
        ``(x, v)``: displacement in m and velocity in m/s, x = X sin θ, v = ωX cos θ,
        θ from 0 to 2π.
    """
    amplitude, _ = steady_amplitude_phase(osc, P0=P0, omega=omega)
    theta = np.linspace(0.0, 2.0 * math.pi, _checks.count("points", points))
    velocity_amplitude = omega * amplitude
    _checks.in_float64(f"P0 = {P0!r}, omega = {omega!r} and {osc}", velocity_amplitude)
    return amplitude * np.sin(theta), velocity_amplitude * np.cos(theta)
