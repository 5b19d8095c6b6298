"""Properties every exact response has, over wide parameter ranges (hypothesis, derandomised).

m and k span four and five decades, ζ runs from 0 to 10 with exactly 0 and 1 and 1 ± 1e-12 drawn
often, β from 1e-3 to 10 with exactly 1 drawn often, and x0, v0, P0 take either sign. Every
tolerance is a few thousand roundings of the size of the terms involved.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import assume, given
from hypothesis import strategies as st

from sdofweb import Oscillator, forced_response, free_response

EPS = np.finfo(np.float64).eps
PERIODS = 12.0


def decades(low: float, high: float) -> st.SearchStrategy[float]:
    return st.floats(low, high).map(lambda exponent: 10.0**exponent)


zetas = st.one_of(
    st.sampled_from([0.0, 1.0, 1.0 - 1e-12, 1.0 + 1e-12, 1e-10, 1e-3]),
    st.floats(0.0, 10.0),
)
betas = st.one_of(st.just(1.0), st.sampled_from([1.0 - 1e-9, 1.0 + 1e-9]), decades(-3, 1))
# x0 in m, and v0 / ωn, P0 / k on the same scale: zero or 1e-3 to 2 of either sign
unit = st.one_of(
    st.just(0.0),
    st.builds(lambda sign, size: sign * size, st.sampled_from([-1.0, 1.0]), decades(-3, 0.3)),
)


@st.composite
def oscillators(draw) -> Oscillator:
    return Oscillator.from_zeta(m=draw(decades(-2, 2)), k=draw(decades(-2, 3)), zeta=draw(zetas))


@st.composite
def driven(draw) -> tuple[Oscillator, dict]:
    """An oscillator and forced_response keywords with x0 in m, v0 ~ ωn x0, P0 ~ k x0."""
    osc = draw(oscillators())
    kwargs = {
        "P0": draw(unit) * osc.k,
        "omega": draw(betas) * osc.omega_n,
        "x0": draw(unit),
        "v0": draw(unit) * osc.omega_n,
    }
    return osc, kwargs


def window(osc: Oscillator, samples: int = 301) -> np.ndarray:
    """Times from 0 over PERIODS natural periods, in s."""
    end = PERIODS * 2.0 * math.pi / osc.omega_n
    return np.linspace(0.0, end, samples)


def peak(values: np.ndarray) -> float:
    return float(np.max(np.abs(values)))


def receptance_condition(osc: Oscillator, omega: float) -> float:
    """(k + mω² + cω) / |k − mω² + icω|: how much one rounding of ω is magnified in H."""
    size = osc.k + osc.m * omega * omega + osc.c * omega
    magnitude = math.hypot(osc.k - osc.m * omega * omega, osc.c * omega)
    return size / magnitude if magnitude > 0.0 else math.inf


@given(driven())
def test_equation_of_motion_holds(case):
    """m a + c v + k x = P0 sin(ωt), to rounding of the largest term."""
    osc, kwargs = case
    t = window(osc)
    r = forced_response(osc, t=t, **kwargs)
    inertia, damping, spring = osc.m * r.a, osc.c * r.v, osc.k * r.x
    force = kwargs["P0"] * np.sin(kwargs["omega"] * t)
    scale = max(peak(inertia), peak(damping), peak(spring), abs(kwargs["P0"]))
    residual = peak(inertia + damping + spring - force)
    assert residual <= 1e-12 * scale, residual / scale if scale else residual


@given(driven())
def test_initial_conditions_hold(case):
    """x(0) = x0, x'(0) = v0 and x''(0) = −(c v0 + k x0)/m, to rounding of the parts at t = 0.

    The free response meets them to a few roundings of x0, v0; the forced total to a few roundings
    of its steady and transient parts at t = 0, which it may add.
    """
    osc, kwargs = case
    t = window(osc, samples=5)
    x0, v0 = kwargs["x0"], kwargs["v0"]
    a0 = -(osc.c * v0 + osc.k * x0) / osc.m
    free = free_response(osc, x0=x0, v0=v0, t=t)
    assert abs(free.x[0] - x0) <= 4 * EPS * abs(x0)
    assert abs(free.v[0] - v0) <= 4 * EPS * abs(v0)
    assert abs(free.a[0] - a0) <= 16 * EPS * (osc.c * abs(v0) + osc.k * abs(x0)) / osc.m
    r = forced_response(osc, t=t, **kwargs)
    size = {q: abs(getattr(r.steady, q)[0]) + abs(getattr(r.transient, q)[0]) for q in "xva"}
    size["x"] += abs(x0)
    size["v"] += abs(v0)
    size["a"] += (osc.c * size["v"] + osc.k * size["x"]) / osc.m  # a = −(c v + k x)/m at t = 0
    for q, exact in (("x", x0), ("v", v0), ("a", a0)):
        assert abs(getattr(r, q)[0] - exact) <= 16 * EPS * size[q], q


@given(driven())
def test_steady_plus_transient_is_the_total(case):
    """steady + transient = total, to rounding of the parts' size times the condition of H."""
    osc, kwargs = case
    kappa = receptance_condition(osc, kwargs["omega"])
    assume(kappa <= 1e6)  # away from undamped resonance, where H is O(1)-sensitive to rounding
    t = window(osc)
    r = forced_response(osc, t=t, **kwargs)
    for q in "xva":
        steady, transient, total = (getattr(part, q) for part in (r.steady, r.transient, r))
        scale = max(peak(steady), peak(transient), peak(total))
        assert peak(steady + transient - total) <= 64 * kappa * EPS * scale


@given(driven())
def test_steady_amplitude_is_P0_times_the_receptance_magnitude(case):
    """x_s² + (v_s/ω)² = (P0|H|)² at all times, |H| = 1/(k√((1 − β²)² + (2ζβ)²))."""
    osc, kwargs = case
    P0, omega = kwargs["P0"], kwargs["omega"]
    kappa = receptance_condition(osc, omega)
    assume(kappa <= 1e6 and P0 != 0.0)
    beta = omega / osc.omega_n
    amplitude = abs(P0) / (osc.k * math.hypot(1.0 - beta * beta, 2.0 * osc.zeta * beta))
    steady = forced_response(osc, t=window(osc), **kwargs).steady
    squared = steady.x**2 + (steady.v / omega) ** 2
    np.testing.assert_allclose(squared, amplitude**2, rtol=64 * kappa * EPS)
    np.testing.assert_allclose(
        steady.a, -omega * omega * steady.x, rtol=0, atol=8 * EPS * peak(steady.a)
    )


@given(oscillators(), unit, unit)
def test_free_vibration_energy_never_rises(osc, x0, v_scale):
    """½mv² + ½kx² is non-increasing in free vibration (constant when c = 0), up to rounding."""
    v0 = v_scale * osc.omega_n
    assume(x0 != 0.0 or v0 != 0.0)
    r = free_response(osc, x0=x0, v0=v0, t=window(osc, samples=601))
    energy = 0.5 * osc.m * r.v**2 + 0.5 * osc.k * r.x**2
    initial = 0.5 * osc.m * v0**2 + 0.5 * osc.k * x0**2
    assert np.all(np.diff(energy) <= 1e-13 * initial)
    assert abs(energy[0] - initial) <= 1e-14 * initial
    if osc.c == 0.0:
        np.testing.assert_allclose(energy, initial, rtol=1e-12)


@given(driven())
def test_velocity_and_acceleration_are_the_derivatives(case):
    """v ≈ dx/dt and a ≈ dv/dt by a fourth-order central difference: a loose sanity check only."""
    osc, kwargs = case
    fastest = abs(osc.roots[1]) + kwargs["omega"] + osc.omega_n
    h = 1e-3 / fastest
    t = window(osc, samples=61)[1:]
    shifted = [forced_response(osc, t=t + j * h, **kwargs) for j in (-2, -1, 1, 2)]
    r = forced_response(osc, t=t, **kwargs)

    def central(q: str) -> np.ndarray:
        minus2, minus1, plus1, plus2 = (getattr(s, q) for s in shifted)
        return (minus2 - 8.0 * minus1 + 8.0 * plus1 - plus2) / (12.0 * h)

    for derivative, of in (("v", "x"), ("a", "v")):
        exact = getattr(r, derivative)
        scale = max(peak(exact), fastest * peak(getattr(r, of)))
        assert peak(central(of) - exact) <= 1e-8 * scale
