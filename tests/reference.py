"""High-precision reference solutions of m x'' + c x' + k x = P0 sin(ωt), evaluated with mpmath.

This module shares no code and no formulation with ``sdofweb``: it writes the textbook closed forms
(two complex-conjugate roots, a double root, two real roots) and the steady state
P0 Im(H e^{iωt}) with H = 1/(k − mω² + icω), in 60-digit arithmetic. Every float64 input is taken
as the exact binary number it holds (``mpmath.mpf(float)``), so the regime is decided exactly:
c² = 4mk exactly gives the critically damped form (A + B t) e^{−ωn t}, and c = 0 with k = mω²
exactly gives the resonant particular solution −(P0 t / 2mω) cos(ωt). Velocities and
accelerations are differentiated by hand; ``tests/test_accuracy.py`` checks those derivatives
against ``mpmath.diff`` of the displacement.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import mpmath
import numpy as np

#: Working precision of the reference, in decimal digits.
DIGITS = 60


@dataclass(frozen=True)
class System:
    """Exact parameters: m (kg), c (N·s/m), k (N/m), x0 (m), v0 (m/s), P0 (N), omega (rad/s)."""

    m: float
    c: float
    k: float
    x0: float
    v0: float
    P0: float = 0.0
    omega: float = 0.0


State = tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf]


def _particular(system: System) -> Callable[[mpmath.mpf], State]:
    """x_p, v_p, a_p of the steady state (the resonant particular solution at c = 0, k = mω²)."""
    m, c, k = mpmath.mpf(system.m), mpmath.mpf(system.c), mpmath.mpf(system.k)
    P0, omega = mpmath.mpf(system.P0), mpmath.mpf(system.omega)
    if P0 == 0 or omega == 0:
        return lambda t: (mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(0))
    if c == 0 and k == m * omega**2:
        growth = -P0 / (2 * m * omega)

        def resonant(t: mpmath.mpf) -> State:
            phase = omega * t
            cosine, sine = mpmath.cos(phase), mpmath.sin(phase)
            return (
                growth * t * cosine,
                growth * (cosine - phase * sine),
                -growth * omega * (2 * sine + phase * cosine),
            )

        return resonant
    receptance = 1 / mpmath.mpc(k - m * omega**2, c * omega)

    def harmonic(t: mpmath.mpf) -> State:
        rotating = receptance * mpmath.expj(omega * t)
        return P0 * rotating.imag, P0 * omega * rotating.real, -P0 * omega**2 * rotating.imag

    return harmonic


def _homogeneous(system: System, X0: mpmath.mpf, V0: mpmath.mpf) -> Callable[[mpmath.mpf], State]:
    """The free solution with x(0) = X0, x'(0) = V0, in the closed form of its regime."""
    m, c, k = mpmath.mpf(system.m), mpmath.mpf(system.c), mpmath.mpf(system.k)
    discriminant = c * c - 4 * m * k  # exact: products of 53-bit numbers fit in 60 digits
    if discriminant < 0:  # e^{−σt} (A cos ωd t + B sin ωd t)
        sigma = c / (2 * m)
        omega_d = mpmath.sqrt(-discriminant) / (2 * m)

        def derivative(A: mpmath.mpf, B: mpmath.mpf) -> tuple[mpmath.mpf, mpmath.mpf]:
            return -sigma * A + omega_d * B, -sigma * B - omega_d * A

        coefficients = [(X0, (V0 + sigma * X0) / omega_d)]
        coefficients += [derivative(*coefficients[-1])]
        coefficients += [derivative(*coefficients[-1])]

        def oscillating(t: mpmath.mpf) -> State:
            decay = mpmath.exp(-sigma * t)
            cosine, sine = mpmath.cos(omega_d * t), mpmath.sin(omega_d * t)
            x, v, a = (decay * (A * cosine + B * sine) for A, B in coefficients)
            return x, v, a

        return oscillating
    if discriminant == 0:  # (A + B t) e^{−ωn t}, the double root −ωn
        omega_n = mpmath.sqrt(k / m)

        def derivative(A: mpmath.mpf, B: mpmath.mpf) -> tuple[mpmath.mpf, mpmath.mpf]:
            return B - omega_n * A, -omega_n * B

        coefficients = [(X0, V0 + omega_n * X0)]
        coefficients += [derivative(*coefficients[-1])]
        coefficients += [derivative(*coefficients[-1])]

        def critical(t: mpmath.mpf) -> State:
            decay = mpmath.exp(-omega_n * t)
            x, v, a = (decay * (A + B * t) for A, B in coefficients)
            return x, v, a

        return critical
    root = mpmath.sqrt(discriminant)  # C1 e^{λ1 t} + C2 e^{λ2 t}
    lam1, lam2 = (-c + root) / (2 * m), (-c - root) / (2 * m)
    C1 = (V0 - lam2 * X0) / (lam1 - lam2)
    C2 = (lam1 * X0 - V0) / (lam1 - lam2)

    def two_exponentials(t: mpmath.mpf) -> State:
        slow, fast = C1 * mpmath.exp(lam1 * t), C2 * mpmath.exp(lam2 * t)
        return slow + fast, lam1 * slow + lam2 * fast, lam1**2 * slow + lam2**2 * fast

    return two_exponentials


def solution(system: System) -> Callable[[object], tuple[State, State]]:
    """The exact ((x, v, a), (x_s, v_s, a_s)) at time t (a float or mpf, in s), at 60 digits.

    Call it inside ``mpmath.workdps(DIGITS)``; the steady part is the particular solution.
    """
    with mpmath.workdps(DIGITS):
        particular = _particular(system)
        x_p0, v_p0, _ = particular(mpmath.mpf(0))
        free = _homogeneous(system, mpmath.mpf(system.x0) - x_p0, mpmath.mpf(system.v0) - v_p0)

    def at(t: object) -> tuple[State, State]:
        t = mpmath.mpf(t)
        steady = particular(t)
        homogeneous = free(t)
        total = tuple(h + s for h, s in zip(homogeneous, steady, strict=True))
        return total, steady

    return at


@dataclass(frozen=True)
class Reference:
    """The exact response rounded to float64: x, v, a and steady x_s, v_s, a_s (m, m/s, m/s²)."""

    x: np.ndarray
    v: np.ndarray
    a: np.ndarray
    x_s: np.ndarray
    v_s: np.ndarray
    a_s: np.ndarray


@functools.cache
def reference(system: System, times: tuple[float, ...]) -> Reference:
    """The exact response of ``system`` at ``times`` (s), cached, as read-only float64 arrays."""
    with mpmath.workdps(DIGITS):
        at = solution(system)
        rows = [tuple(float(value) for state in at(t) for value in state) for t in times]
    columns = np.array(rows, dtype=np.float64).reshape(len(times), 6).T
    columns.flags.writeable = False
    return Reference(*columns)


def receptance(m: float, c: float, k: float, omega: float) -> mpmath.mpc:
    """Exact H(ω) = 1/(k − mω² + icω) in m/N at 60 digits; complex infinity at resonance, c = 0."""
    with mpmath.workdps(DIGITS):
        denominator = mpmath.mpc(
            mpmath.mpf(k) - mpmath.mpf(m) * mpmath.mpf(omega) ** 2,
            mpmath.mpf(c) * mpmath.mpf(omega),
        )
        return mpmath.mpc(mpmath.inf, 0) if denominator == 0 else 1 / denominator


def condition(m: float, c: float, k: float, omega: float) -> float:
    """Relative condition number (k + mω² + cω)·|H| of the receptance (dimensionless, >= 1)."""
    with mpmath.workdps(DIGITS):
        size = mpmath.mpf(k) + mpmath.mpf(m) * mpmath.mpf(omega) ** 2 + mpmath.mpf(c) * omega
        return float(size * abs(receptance(m, c, k, omega)))


def normwise_error(computed: np.ndarray, exact: np.ndarray) -> float:
    """max|computed − exact| / max|exact| over the samples (0 when both vanish)."""
    scale = float(np.max(np.abs(exact), initial=0.0))
    error = float(np.max(np.abs(np.asarray(computed) - exact), initial=0.0))
    if scale == 0.0:
        return 0.0 if error == 0.0 else float("inf")
    return error / scale
