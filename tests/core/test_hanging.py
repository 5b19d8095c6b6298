"""The hanging mass: gravity shifts the equilibrium by Δ = mg/k and leaves the frequency alone.

The oracle is an independent solution of the equation with gravity in it,
m p'' + c p' + k p = −m g + P0 sin(ωt) for the upward position p from the unstretched spring's end,
integrated by scipy's DOP853 at tight tolerances: no shift formula is used to build it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

import sdofweb as sw
from sdofweb import elements, hanging

G = elements.STANDARD_GRAVITY
UNIT = sw.Oscillator(m=1.0, c=0.0, k=1.0)


def _with_gravity(osc, *, p0, v0, P0=0.0, omega=0.0, g=G, t_end, events=None):
    """DOP853 solution of m p'' + c p' + k p = −m g + P0 sin(ωt), p(0) = p0, p'(0) = v0."""

    def rates(t, state):
        p, v = state
        return [v, (-osc.m * g + P0 * math.sin(omega * t) - osc.c * v - osc.k * p) / osc.m]

    return solve_ivp(
        rates,
        (0.0, t_end),
        [p0, v0],
        method="DOP853",
        rtol=1e-12,
        atol=1e-14,
        dense_output=True,
        events=events,
    )


def test_static_deflection_by_hand():
    t = np.linspace(0.0, 1.0, 3)
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    deflection = hanging.hanging_response(osc, t=t, x0=0.0, v0=0.0).deflection
    assert deflection == pytest.approx(2.0 * 9.80665 / 8.0, rel=1e-15, abs=0)
    assert hanging.hanging_response(osc, t=t, x0=0.0, v0=0.0, g=0.0).deflection == 0.0
    # A 1 kg mass on a 100 N/m spring under g = 9.81 m/s² hangs 9.81 cm down.
    unit = sw.Oscillator(m=1.0, c=0.0, k=100.0)
    deflection = hanging.hanging_response(unit, t=t, x0=0.0, v0=0.0, g=9.81).deflection
    assert deflection == pytest.approx(0.0981, rel=1e-15, abs=0)


@pytest.mark.parametrize(
    ("m", "c", "k", "x0", "v0", "P0", "omega"),
    [
        (2.0, 1.0, 8.0, 0.3, 0.5, 0.0, 0.0),  # Fig. 4.1.1, hung
        (2.0, 0.0, 8.0, -0.2, 0.0, 0.0, 0.0),  # undamped
        (2.0, 48.0, 288.0, 0.1, 0.0, 0.0, 0.0),  # critically damped (Fig. 5.2)
        (1.0, 0.2, 1.0, 0.0, 0.0, 0.1, 1.0),  # driven at resonance from rest
    ],
)
def test_motion_matches_the_equation_with_gravity_in_it(m, c, k, x0, v0, P0, omega):
    osc = sw.Oscillator(m=m, c=c, k=k)
    t = np.linspace(0.0, 12.0, 241)
    hung = hanging.hanging_response(osc, t=t, x0=x0, v0=v0, P0=P0, omega=omega)
    rest = m * G / k  # by hand: the weight balances the spring
    ode = _with_gravity(osc, p0=x0 - rest, v0=v0, P0=P0, omega=omega, t_end=12.0)
    position, velocity = ode.sol(t)
    scale = rest + max(abs(x0), 1e-3)
    assert_allclose(hung.position, position, rtol=0, atol=1e-9 * scale)
    assert_allclose(hung.motion.v, velocity, rtol=0, atol=1e-9 * scale * osc.omega_n)
    assert hung.deflection == pytest.approx(rest, rel=1e-15, abs=0)


def test_at_rest_at_the_static_deflection_it_stays_there():
    osc = sw.Oscillator(m=3.0, c=0.5, k=40.0)
    ode = _with_gravity(osc, p0=-3.0 * G / 40.0, v0=0.0, t_end=20.0)
    position = ode.sol(np.linspace(0.0, 20.0, 50))[0]
    assert_allclose(position, -3.0 * G / 40.0, rtol=1e-12, atol=0)
    hung = hanging.hanging_response(osc, t=np.linspace(0.0, 20.0, 50), x0=0.0, v0=0.0)
    assert_allclose(hung.position, position, rtol=1e-12, atol=0)


def _peak_times(osc, g):
    """Times of the upward turning points (velocity crossing zero downward) over 6 periods."""

    def turning(t, state):
        return state[1]

    turning.direction = -1.0
    rest = osc.m * g / osc.k
    ode = _with_gravity(osc, p0=0.25 - rest, v0=0.0, g=g, t_end=6.2 * osc.period_n, events=turning)
    return ode.t_events[0]


@pytest.mark.parametrize(("m", "c", "k"), [(2.0, 0.0, 8.0), (2.0, 1.0, 8.0), (0.5, 0.3, 300.0)])
def test_gravity_shifts_the_equilibrium_but_not_the_frequency(m, c, k):
    osc = sw.Oscillator(m=m, c=c, k=k)
    hung, floating = np.diff(_peak_times(osc, G)), np.diff(_peak_times(osc, 0.0))
    assert hung.size >= 5
    # The period between turning points is 2π/ωd with gravity and without it alike ...
    assert_allclose(hung, floating, rtol=1e-9, atol=0)
    omega_d = math.sqrt(k / m - (c / (2.0 * m)) ** 2)
    assert_allclose(hung, 2.0 * math.pi / omega_d, rtol=1e-9, atol=0)
    # ... and undamped it is 2π √(Δ/g), read off the deflection alone.
    if c == 0.0:
        deflection = elements.static_deflection(m, k)
        assert_allclose(hung, 2.0 * math.pi * math.sqrt(deflection / G), rtol=1e-9, atol=0)


@given(
    st.floats(1e-3, 1e3),
    st.floats(1e-2, 1e5),
    st.floats(0.1, 20.0),
)
def test_frequency_from_deflection_is_omega_n(m, k, g):
    osc = sw.Oscillator(m=m, c=0.0, k=k)
    omega = elements.natural_frequency_from_deflection(elements.static_deflection(m, k, g), g)
    assert omega == pytest.approx(osc.omega_n, rel=1e-14, abs=0)


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: hanging.hanging_response(UNIT, t=[0.0], x0=0.0, v0=0.0, g=-9.8), "g"),
        (lambda: hanging.hanging_response(UNIT, t=[0.0], x0=0.0, v0=0.0, g=math.nan), "g"),
        (lambda: elements.natural_frequency_from_deflection(0.0), "deflection"),
        (lambda: elements.natural_frequency_from_deflection(0.1, g=0.0), "g"),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()
