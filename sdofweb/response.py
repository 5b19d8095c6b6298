"""Exact time responses of the oscillator, free and driven by P0 sin(ωt).

Every response is written with exponential divided differences, which are entire functions of the
roots, so the same expressions hold through critical damping (a double root) and through undamped
resonance (a root on the forcing frequency) without a special case that jumps:

* h(t) = E[p1, p2](t) = (e^{p1 t} − e^{p2 t}) / (p1 − p2) is the impulse response per unit mass;
  the free response is x0 (h' + 2σh) + v0 h.
* The response from rest to P0 e^{iωt} is (P0/m) E[p1, p2, iω](t), the second divided difference,
  evaluated with ``expm1`` where two of its points are close and divided by the widest gap.

Velocities and accelerations are the exact derivatives of these forms, never finite differences.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sdofweb import _checks
from sdofweb.frequency import frequency_response
from sdofweb.oscillator import Oscillator


def _read_only(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array


@dataclass(frozen=True)
class Response:
    """A time response: displacement, velocity and acceleration sampled at the times ``t``.

    Attributes
    ----------
    t : numpy.ndarray
        Times in s, one-dimensional.
    x : numpy.ndarray
        Displacement in m, shaped like ``t``.
    v : numpy.ndarray
        Velocity in m/s, shaped like ``t``.
    a : numpy.ndarray
        Acceleration in m/s², shaped like ``t``.
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    a: np.ndarray

    def __post_init__(self) -> None:
        for name in ("t", "x", "v", "a"):
            _read_only(getattr(self, name))


@dataclass(frozen=True)
class ForcedResponse(Response):
    """The total response to P0 sin(ωt) with given initial conditions, and its two parts.

    Attributes
    ----------
    steady : Response
        The steady-state (particular) part P0 |H| sin(ωt − ψ). At undamped resonance
        (c = 0 and k = mω²) no steady state exists and this is the particular solution
        −(P0 t / 2mω) cos(ωt), whose amplitude grows linearly.
    transient : Response
        The free response that makes steady + transient meet the initial conditions.

    Notes
    -----
    ``x``, ``v`` and ``a`` are computed directly, not as steady + transient: near a lightly damped
    resonance the two parts are large and cancel, and their sum would lose digits.
    """

    steady: Response
    transient: Response


@dataclass(frozen=True)
class _Kernels:
    """h, h', h'' of h'' + 2σh' + ωn²h = 0, h(0) = 0, h'(0) = 1 (h in s, h' dimensionless, h'' in 1/s)."""

    h: np.ndarray
    dh: np.ndarray
    ddh: np.ndarray


def _impulse_kernels(osc: Oscillator, t: np.ndarray) -> tuple[_Kernels, np.ndarray | None]:
    """The impulse response h = E[p1, p2] and its derivatives, plus e^{p1 t} when p1 is complex."""
    omega_n, zeta, sigma = osc.omega_n, osc.zeta, osc.sigma
    if zeta <= 1.0:
        omega_d = osc.omega_d
        decay = np.exp(-sigma * t)
        if omega_d > 0.0:
            phase = omega_d * t
            cosine, sine = np.cos(phase), np.sin(phase)
            sinc = sine / omega_d
        else:  # the limit ωd → 0 of sin(ωd t)/ωd, reached continuously
            cosine, sine, sinc = np.ones_like(t), np.zeros_like(t), t
        h = decay * sinc
        dh = decay * (cosine - sigma * sinc)
        ddh = decay * (omega_n * omega_n * (2.0 * zeta * zeta - 1.0) * sinc - 2.0 * sigma * cosine)
        return _Kernels(h, dh, ddh), decay * (cosine + 1j * sine)
    slow = osc.roots[0].real
    spread = omega_n * np.sqrt((zeta - 1.0) * (zeta + 1.0))
    split = np.expm1(-2.0 * spread * t)  # e^{(p2 - p1) t} - 1
    gap_integral = -split / (2.0 * spread)  # (1 - e^{(p2 - p1) t}) / (p1 - p2), -> t as spread -> 0
    envelope = np.exp(slow * t)
    fast_share = 1.0 + split
    h = envelope * gap_integral
    dh = envelope * (slow * gap_integral + fast_share)
    ddh = envelope * (slow * slow * gap_integral - 2.0 * sigma * fast_share)
    return _Kernels(h, dh, ddh), None


def _expm1_ratio(u: np.ndarray) -> np.ndarray:
    """(e^u − 1)/u for complex u without cancellation; 1 at u = 0."""
    re, im = u.real, u.imag
    half_sine = np.sin(0.5 * im)
    expm1 = (np.expm1(re) * np.cos(im) - 2.0 * half_sine * half_sine) + 1j * (np.exp(re) * np.sin(im))
    zero = u == 0
    return np.where(zero, 1.0, expm1 / np.where(zero, 1.0, u))


def _harmonic_kernel(
    osc: Oscillator, omega: float, t: np.ndarray, kernels: _Kernels, exp_p1: np.ndarray | None
) -> np.ndarray:
    """E[p1, p2, iω](t): the response from rest to e^{iωt}/m, in s², for every regime.

    p1 is the root nearer iω. The recursion divides by the wider of the gaps p1 − p2 and p2 − iω
    (p2 − iω is never less than ωn), and E[p1, iω] is evaluated as e^{iωt} t (e^{u} − 1)/u with
    u = (p1 − iω) t whenever p1 comes close to iω, so resonance and ζ → 1 lose no digits.
    """
    p1, p2 = osc.roots
    z = 1j * omega
    forcing = np.exp(z * t)
    t_end = t.max() if t.size else 0.0
    if abs(p1 - z) * t_end > 1.0:  # far from resonance over this window: no cancellation
        e_p1 = exp_p1 if exp_p1 is not None else np.exp(p1.real * t)
        near = (e_p1 - forcing) / (p1 - z)
    else:
        near = forcing * t * _expm1_ratio((p1 - z) * t)
    if exp_p1 is not None:
        e_p2 = np.conj(exp_p1)
    else:
        e_p2 = np.exp(p2.real * t)
    far = (e_p2 - forcing) / (p2 - z)  # |p2 - iω| >= ωn: no cancellation
    if abs(p1 - p2) >= abs(p2 - z):
        return (near - far) / (p1 - p2)
    return (kernels.h - near) / (p2 - z)


def _free(osc: Oscillator, kernels: _Kernels, x0: float, v0: float) -> tuple[np.ndarray, ...]:
    omega_n2 = osc.k / osc.m
    x = x0 * (kernels.dh + 2.0 * osc.sigma * kernels.h) + v0 * kernels.h
    v = v0 * kernels.dh - omega_n2 * x0 * kernels.h
    a = v0 * kernels.ddh - omega_n2 * x0 * kernels.dh
    return x, v, a


def free_response(osc: Oscillator, *, x0: float, v0: float, t: np.ndarray) -> Response:
    """Exact free response of m x'' + c x' + k x = 0.

    Parameters
    ----------
    osc : Oscillator
        The system.
    x0 : float
        Initial displacement x(0) in m.
    v0 : float
        Initial velocity x'(0) in m/s.
    t : array_like
        One-dimensional times in s, finite and >= 0, any length (a single point and t = 0 included).

    Returns
    -------
    Response
        x in m, v in m/s, a in m/s², each shaped like ``t``; exact in every regime, including
        ζ = 1 exactly and ζ = 1 ± 1e-12.

    Raises
    ------
    ValueError
        If x0 or v0 is not finite, or ``t`` is not a finite one-dimensional array of times >= 0.
    """
    x0 = _checks.finite("x0", x0)
    v0 = _checks.finite("v0", v0)
    t = _checks.time_array(t)
    kernels, _ = _impulse_kernels(osc, t)
    x, v, a = _free(osc, kernels, x0, v0)
    return Response(t.copy(), x, v, a)


def _steady(osc: Oscillator, P0: float, omega: float, t: np.ndarray) -> tuple[np.ndarray, ...]:
    phase = omega * t
    cosine, sine = np.cos(phase), np.sin(phase)
    if osc.c == 0.0 and osc.k - osc.m * omega * omega == 0.0:
        growth = -P0 / (2.0 * osc.m * omega)  # the resonant particular solution growth * t cos(ωt)
        x = growth * t * cosine
        v = growth * (cosine - phase * sine)
        a = -growth * omega * (2.0 * sine + phase * cosine)
        return x, v, a
    receptance = complex(frequency_response(osc, omega))
    x = P0 * (receptance.real * sine + receptance.imag * cosine)
    v = (P0 * omega) * (receptance.real * cosine - receptance.imag * sine)
    return x, v, -(omega * omega) * x


def forced_response(
    osc: Oscillator,
    *,
    P0: float,
    omega: float,
    t: np.ndarray,
    x0: float = 0.0,
    v0: float = 0.0,
) -> ForcedResponse:
    """Exact response of m x'' + c x' + k x = P0 sin(ωt) with x(0) = x0, x'(0) = v0.

    Parameters
    ----------
    osc : Oscillator
        The system.
    P0 : float
        Force amplitude in N (any sign).
    omega : float
        Forcing circular frequency in rad/s, >= 0.
    t : array_like
        One-dimensional times in s, finite and >= 0.
    x0 : float, optional
        Initial displacement in m (default 0).
    v0 : float, optional
        Initial velocity in m/s (default 0).

    Returns
    -------
    ForcedResponse
        The total x (m), v (m/s), a (m/s²) shaped like ``t``, exact through resonance and critical
        damping, with ``steady`` and ``transient`` parts whose sum is the total. At undamped
        resonance (c = 0, ω = ωn) ``steady`` is the growing particular solution −(P0 ωn t / 2k) cos(ωn t).

    Raises
    ------
    ValueError
        If P0, x0 or v0 is not finite, ω is negative or not finite, or ``t`` is invalid.
    """
    P0 = _checks.finite("P0", P0)
    omega = _checks.non_negative("omega", omega)
    x0 = _checks.finite("x0", x0)
    v0 = _checks.finite("v0", v0)
    t = _checks.time_array(t)
    kernels, exp_p1 = _impulse_kernels(osc, t)
    x_free, v_free, a_free = _free(osc, kernels, x0, v0)
    rest = _harmonic_kernel(osc, omega, t, kernels, exp_p1) if omega > 0.0 else np.zeros_like(t, complex)
    scale = P0 / osc.m
    x = x_free + scale * rest.imag
    v = v_free + (scale * omega) * rest.real
    a = a_free + (scale * omega) * (kernels.h - omega * rest.imag)
    x_s, v_s, a_s = _steady(osc, P0, omega, t)
    steady = Response(t.copy(), x_s, v_s, a_s)
    x_p0, v_p0, _ = _steady(osc, P0, omega, np.zeros(1))
    x_t, v_t, a_t = _free(osc, kernels, x0 - x_p0[0], v0 - v_p0[0])
    return ForcedResponse(t.copy(), x, v, a, steady, Response(t.copy(), x_t, v_t, a_t))
