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

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from sdofweb import _checks
from sdofweb.frequency import frequency_response, undamped_resonance
from sdofweb.oscillator import Oscillator

__all__ = [
    "ForcedResponse",
    "Response",
    "forced_response",
    "free_response",
    "velocity_zero_time",
]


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
        (c = 0 and k = mω² to within the rounding of the inputs, as at ω = ωn:
        :func:`sdofweb.frequency.undamped_resonance`) no steady state exists and this is the
        particular solution −(P0 t / 2mω) cos(ωt), whose amplitude grows linearly.
    transient : Response
        The free response that makes steady + transient meet the initial conditions.

    Notes
    -----
    ``x``, ``v`` and ``a`` are computed directly, not as steady + transient: near a lightly damped
    resonance the two parts are large and cancel, and their sum would lose digits.
    """

    steady: Response
    transient: Response


def _free_basis(osc: Oscillator, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two real functions B spanning every free response, in a form that never cancels.

    Returns ``(B, K)``: B of shape (2, N); K (3, 2) with h, h', h'' = K @ B, where
    h = E[p1, p2] is the impulse response per unit mass (h in s, h' dimensionless, h'' in 1/s).

    Underdamped: B = e^{-σt} (cos ωd t, sin ωd t). Critically damped: B = e^{-ωn t} (1, t), the
    limit of sin(ωd t)/ωd → t. Overdamped: B = (h, e^{p2 t}) with the slow root p1, the fast p2
    and h = e^{p1 t}(1 − e^{(p2 − p1) t})/(p1 − p2) through ``expm1``, so that h loses nothing as
    ζ → 1⁺ (B tends to the critical (t e^{-ωn t}, e^{-ωn t})); h' = p1 h + e^{p2 t} and
    h'' = p1² h + (p1 + p2) e^{p2 t} hold each mode in its own column, so that a heavily
    overdamped motion, whose late h'' ≈ p1² h is far below the 2σ e^{p1 t} of each column of
    the basis (e^{p1 t}, e^{p1 t}(e^{(p2 − p1) t} − 1)), is not a difference of those (its
    late acceleration had a relative error of 1.8e-6 at ζ = 1e3 and 1.9 at ζ = 1e5).
    """
    omega_n, zeta, sigma = osc.omega_n, osc.zeta, osc.sigma
    omega_n2 = osc.k / osc.m
    if zeta < 1.0:
        omega_d = osc.omega_d
        decay = np.exp(-sigma * t)
        phase = omega_d * t
        basis = np.stack((decay * np.cos(phase), decay * np.sin(phase)))
        inv = 1.0 / omega_d
        kernels = np.array(
            [
                [0.0, inv],
                [1.0, -sigma * inv],
                [-2.0 * sigma, omega_n * omega_n * (2.0 * zeta * zeta - 1.0) * inv],
            ]
        )
        return basis, kernels
    if zeta == 1.0:
        decay = np.exp(-sigma * t)
        basis = np.stack((decay, decay * t))
        kernels = np.array([[0.0, 1.0], [1.0, -sigma], [-2.0 * sigma, omega_n2]])
        return basis, kernels
    slow, fast = (root.real for root in osc.roots)
    spread2 = 2.0 * omega_n * np.sqrt((zeta - 1.0) * (zeta + 1.0))  # p1 - p2 > 0
    impulse = np.exp(slow * t) * (-np.expm1(-spread2 * t) / spread2)  # h = E[p1, p2] >= 0
    basis = np.stack((impulse, np.exp(fast * t)))
    kernels = np.array(  # h' = p1 h + e^{p2 t}, h'' = p1² h + (p1 + p2) e^{p2 t}
        [
            [1.0, 0.0],
            [slow, 1.0],
            [slow * slow, -2.0 * sigma],
        ]
    )
    return basis, kernels


def _free_coefficients(osc: Oscillator, kernels: np.ndarray, x0: float, v0: float) -> np.ndarray:
    """Rows x, v, a of the free response from (x0, v0): x = x0 (h' + 2σh) + v0 h over the basis."""
    h, dh, ddh = kernels
    omega_n2 = osc.k / osc.m
    return np.stack(
        (
            x0 * (dh + 2.0 * osc.sigma * h) + v0 * h,
            v0 * dh - omega_n2 * x0 * h,
            v0 * ddh - omega_n2 * x0 * dh,
        )
    )


def _expm1_ratio(u: np.ndarray) -> np.ndarray:
    """(e^u − 1)/u for complex u, without cancellation or overflow (a Taylor polynomial near 0)."""
    re, im = u.real, u.imag
    half_sine = np.sin(0.5 * im)
    expm1 = (np.expm1(re) * np.cos(im) - 2.0 * half_sine * half_sine) + 1j * (
        np.exp(re) * np.sin(im)
    )
    small = np.abs(u) < 1e-4  # there 1 + u/2 + u²/6 + u³/24 is exact to 1e-18
    series = 1.0 + u * (0.5 + u * (1.0 / 6.0 + u / 24.0))
    return np.where(small, series, expm1 / np.where(small, 1.0, u))


#: Terms of the Taylor series of E[p1, p2, iω](t) used when every |point| · t <= 1 (error < 1/23!).
_SERIES_TERMS = 23


def _harmonic_series(points: tuple[complex, complex, complex], t: np.ndarray) -> np.ndarray:
    """E[a, b, c](t) = Σ_{n>=2} tⁿ/n! h_{n-2}(a, b, c), h_j the complete homogeneous polynomials.

    Evaluated in τ = t / t_end with the points scaled by t_end (each |point| t_end <= 1), so that
    no power of a large root is formed: h_j(aT, bT, cT) = T^j h_j(a, b, c).
    """
    window = float(t.max())
    if window == 0.0:
        return np.zeros(t.shape, dtype=complex)
    a, b, c = (point * window for point in points)
    pair = [1.0 + 0j]  # h_j(b, c)
    triple = [1.0 + 0j]  # h_j(a, b, c) = Σ_i a^i h_{j-i}(b, c)
    for j in range(1, _SERIES_TERMS - 1):
        pair.append(b * pair[-1] + c**j)
        triple.append(a * triple[-1] + pair[-1])
    tau = t / window
    total = np.zeros(t.shape, dtype=complex)
    for n in range(_SERIES_TERMS, 1, -1):  # Horner in τ
        total = total * tau + triple[n - 2] / math.factorial(n)
    return total * (tau * tau) * window * window


def _harmonic_kernel(
    osc: Oscillator, omega: float, t: np.ndarray, forcing: np.ndarray, h: np.ndarray
) -> np.ndarray:
    """E[p1, p2, iω](t), the response from rest to e^{iωt}/m in s², where steady + transient cancel.

    Within a short window (every |point| · t_end <= 1) the Taylor series; otherwise
    E[p, iω] = e^{iωt} t (e^u − 1)/u with u = (p − iω) t, and the recursion divides by the wider
    gap.
    """
    p1, p2 = osc.roots
    z = 1j * omega
    if max(abs(p1), abs(p2), omega) * t.max() <= 1.0:
        return _harmonic_series((p1, p2, z), t)
    near = forcing * t * _expm1_ratio((p1 - z) * t)
    if abs(p1 - p2) >= abs(p2 - z):
        far = forcing * t * _expm1_ratio((p2 - z) * t)
        return (near - far) / (p1 - p2)
    return (h - near) / (p2 - z)


def free_response(osc: Oscillator, *, x0: float, v0: float, t: ArrayLike) -> Response:
    """Exact free response of m x'' + c x' + k x = 0.

    Every input is limited to |value| <= 1e30 in SI units; m and k >= 1e-30.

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
    basis, kernels = _free_basis(osc, t)
    return Response(t, *(_free_coefficients(osc, kernels, x0, v0) @ basis))


def velocity_zero_time(osc: Oscillator, *, x0: float, v0: float) -> float:
    """The first time t > 0 at which the free velocity from (x0, v0) vanishes, in s.

    Underdamped, v ∝ v0 cos θ − B sin θ with θ = ωd t and B = (σ v0 + ωn² x0)/ωd: its first zero
    lies in (0, π/ωd] (π/ωd from rest). Overdamped, x = A e^{p1 t} + B e^{p2 t} with
    A = (v0 − p2 x0)/(p1 − p2), B = (p1 x0 − v0)/(p1 − p2), so v = 0 where
    e^{(p1 − p2) t} = (v0 − p1 x0) p2 / ((v0 − p2 x0) p1), taken in logarithms (p2 reaches 1e60
    1/s), through log1p where that ratio is near 1. Critically damped,
    x = (x0 + (v0 + ωn x0) t) e^{−ωn t}, v = 0 at t = v0/(ωn (v0 + ωn x0)). In closed form: a
    sampled velocity can lose the slow mode (1e-24 of v0 at ζ = 5e11).

    Parameters
    ----------
    osc : Oscillator
        The system.
    x0 : float
        Initial displacement in m.
    v0 : float
        Initial velocity in m/s.

    Returns
    -------
    float
        The time in s; ``inf`` when ζ >= 1 and the velocity keeps its sign for every t > 0, and
        0.0 where the turn comes sooner than float64 resolves (below about 1e-323 s).

    Raises
    ------
    ValueError
        If x0 or v0 is not finite or beyond ±1e30.
    """
    x0, v0 = _checks.finite("x0", x0), _checks.finite("v0", v0)
    if osc.zeta < 1.0:
        omega_d = osc.omega_d
        if v0 == 0.0:
            return math.pi / omega_d
        quadrature = (osc.sigma * v0 + osc.k / osc.m * x0) / omega_d
        return math.atan2(abs(v0), math.copysign(1.0, v0) * quadrature) / omega_d
    if v0 == 0.0:
        return math.inf  # from rest the velocity keeps its sign: the mass creeps back
    p1, p2 = osc.roots[0].real, osc.roots[1].real
    if p1 == p2:
        ahead = v0 + osc.omega_n * x0
        if ahead == 0.0 or (v0 > 0.0) != (ahead > 0.0):
            return math.inf
        turn = v0 / (osc.omega_n * ahead)
    else:
        # The ratio is R = (x0 − v0/p1)/(x0 − v0/p2); as p1 p2 = k/m, R − 1 is
        # v0 (p1 − p2)(m/k)/(x0 − v0/p2), and log1p keeps the turn where R is within rounding
        # of 1 (a faint v0 against the spring's pull), which the difference of logs lost.
        fast_part = x0 - v0 / p2
        if fast_part == 0.0:
            return math.inf  # the fast mode alone: the velocity keeps its sign
        excess = v0 * (p1 - p2) * (osc.m / osc.k) / fast_part
        if not excess > 0.0:
            return math.inf
        if excess < 1.0:
            logs = math.log1p(excess)
        else:
            logs = math.log(abs(x0 - v0 / p1)) - math.log(abs(fast_part))
        return logs / (p1 - p2)
    return turn if turn > 0.0 else math.inf


def _steady_coefficients(osc: Oscillator, P0: float, omega: float) -> np.ndarray:
    """Rows x, v, a of the steady state P0 Im(H e^{iωt}) over (cos ωt, sin ωt)."""
    receptance = complex(frequency_response(osc, omega))
    x = P0 * np.array([receptance.imag, receptance.real])
    v = (P0 * omega) * np.array([receptance.real, -receptance.imag])
    return np.stack((x, v, -(omega * omega) * x))


def _resonant_particular(
    osc: Oscillator, P0: float, omega: float, t: np.ndarray, forcing: np.ndarray
):
    """x, v, a of −(P0 t / 2mω) cos(ωt), the particular solution at undamped resonance."""
    growth = -P0 / (2.0 * osc.m * omega)
    cosine, sine = forcing
    phase = omega * t
    return np.stack(
        (
            growth * t * cosine,
            growth * (cosine - phase * sine),
            -growth * omega * (2.0 * sine + phase * cosine),
        )
    )


def forced_response(
    osc: Oscillator,
    *,
    P0: float,
    omega: float,
    t: ArrayLike,
    x0: float = 0.0,
    v0: float = 0.0,
) -> ForcedResponse:
    """Exact response of m x'' + c x' + k x = P0 sin(ωt) with x(0) = x0, x'(0) = v0.

    Every input is limited to |value| <= 1e30 in SI units; m and k >= 1e-30.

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
        resonance (c = 0, ω = ωn to within the rounding of the inputs) ``steady`` is the growing
        particular solution −(P0 ωn t / 2k) cos(ωn t).

    Raises
    ------
    ValueError
        If P0, x0 or v0 is not finite, ω is negative or not finite, or ``t`` is invalid; also
        where the steady state itself leaves float64 (P0 |H| ω² beyond 1e308, possible only
        within a subnormal damping of resonance), saying the combination is out of range.
    """
    P0 = _checks.finite("P0", P0)
    omega = _checks.non_negative("omega", omega)
    x0 = _checks.finite("x0", x0)
    v0 = _checks.finite("v0", v0)
    t = _checks.time_array(t)
    with _checks.float64_range(f"P0 = {P0!r}, omega = {omega!r} and {osc}"):
        return _forced(osc, P0, omega, t, x0, v0)


def _forced(
    osc: Oscillator, P0: float, omega: float, t: np.ndarray, x0: float, v0: float
) -> ForcedResponse:
    basis, kernels = _free_basis(osc, t)
    phase = omega * t
    forcing = np.stack((np.cos(phase), np.sin(phase)))
    if undamped_resonance(osc, omega):  # no steady state
        steady = _resonant_particular(osc, P0, omega, t, forcing)
        x_p0, v_p0 = 0.0, -P0 / (2.0 * osc.m * omega)
    else:
        steady_coefficients = _steady_coefficients(osc, P0, omega)
        steady = steady_coefficients @ forcing
        x_p0, v_p0 = steady_coefficients[0, 0], steady_coefficients[1, 0]
    transient = _free_coefficients(osc, kernels, x0 - x_p0, v0 - v_p0) @ basis
    if _parts_cancel(osc, omega, t):
        h = kernels[0] @ basis
        rest = _harmonic_kernel(osc, omega, t, forcing[0] + 1j * forcing[1], h)
        scale = P0 / osc.m
        total = _free_coefficients(osc, kernels, x0, v0) @ basis
        total[0] += scale * rest.imag
        total[1] += (scale * omega) * rest.real
        total[2] += (scale * omega) * (h - omega * rest.imag)
    else:
        total = transient + steady
    _checks.in_float64("the response", total, steady, transient)
    x, v, a = total
    return ForcedResponse(
        t, x, v, a, steady=Response(t, *steady), transient=Response(t, *transient)
    )


def _parts_cancel(osc: Oscillator, omega: float, t: np.ndarray) -> bool:
    """Whether steady + transient would lose digits over this window.

    They cancel where the force stays in tune with the free motion for the whole window,
    |p1 − iω| t_end <= 1 (p1 the root nearer iω), and in windows shorter than 1/max(ωn, ω), where
    both parts are large beside their sum. Elsewhere the sum is exact to rounding.
    """
    if omega == 0.0 or t.size == 0:
        return False
    t_end = t.max()
    p1, p2 = osc.roots
    return abs(p1 - 1j * omega) * t_end <= 1.0 or max(abs(p2), omega) * t_end <= 1.0
