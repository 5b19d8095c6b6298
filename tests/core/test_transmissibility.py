"""Transmissibility and rotating unbalance: hand limits, hand peaks and exact time responses."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

import sdofweb as sw
from sdofweb.transmissibility import (
    FAMILY_ZETAS,
    base_excitation_response,
    transmissibility,
    unbalance_force,
    unbalance_ratio,
)

ZETAS = np.array([0.0, 0.01, *FAMILY_ZETAS, 2.0, 5.0])


def test_every_transmissibility_curve_crosses_one_at_root_two():
    assert_allclose(transmissibility(ZETAS, math.sqrt(2.0)), 1.0, rtol=1e-15)


def test_transmissibility_limits():
    assert_allclose(transmissibility(ZETAS, 0.0), 1.0, rtol=0)
    assert transmissibility(0.0, 1.0) == math.inf
    # Above β = √2 isolation: at β = 3, ζ = 0: 1/8 (hand).
    assert transmissibility(0.0, 3.0) == pytest.approx(1 / 8, rel=1e-15, abs=0)


def test_unbalance_limits():
    assert_allclose(unbalance_ratio(ZETAS, 0.0), 0.0, atol=0)
    assert_allclose(unbalance_ratio(ZETAS[ZETAS > 0], 1e-8), 1e-16, rtol=1e-6)
    assert_allclose(unbalance_ratio(ZETAS, 1e8), 1.0, rtol=1e-12)
    # At β = 1 the ratio is 1/(2ζ) (hand).
    assert_allclose(
        unbalance_ratio(FAMILY_ZETAS, 1.0), 1 / (2 * np.array(FAMILY_ZETAS)), rtol=1e-15
    )


@pytest.mark.parametrize("ratio", [transmissibility, unbalance_ratio])
def test_undamped_resonance_is_infinite_like_the_amplification(ratio):
    # No steady state at ζ = 0, β = 1: inf, as k|H| is at ω = ωn with c = 0.
    assert sw.amplification(sw.Oscillator(m=1.0, c=0.0, k=1.0), 1.0) == math.inf
    assert ratio(0.0, 1.0) == math.inf
    # At β = 1 both are √(1 + 4ζ²)/(2ζ) and 1/(2ζ) (hand): 5e299 at ζ = 1e-300, and beyond
    # float64 (about 1e323) at the subnormal ζ = 5e-324, which overflowed with a RuntimeWarning.
    assert ratio(1e-300, 1.0) == pytest.approx(5e299, rel=1e-15, abs=0)
    assert ratio(5e-324, 1.0) == math.inf
    assert ratio(0.0, 1.0 + 2.0**-52) == pytest.approx(2.0**51, rel=1e-12, abs=0)


def test_peaks_by_hand_for_zeta_0_2():
    zeta = 0.2
    # Unbalance: d/dβ [β⁴/((1 − β²)² + (2ζβ)²)] = 0 gives β² = 1/(1 − 2ζ²), height 1/(2ζ√(1 − ζ²)).
    best = minimize_scalar(
        lambda b: -unbalance_ratio(zeta, b),
        bounds=(0.5, 2.0),
        method="bounded",
        options={"xatol": 1e-10},
    )
    assert best.x == pytest.approx(1 / math.sqrt(0.92), rel=1e-7, abs=0)  # 1.04257
    assert -best.fun == pytest.approx(1 / (0.4 * math.sqrt(0.96)), rel=1e-12, abs=0)  # 2.55155
    # Transmissibility: the peak is at β² = (√(1 + 8ζ²) − 1)/(4ζ²).
    best = minimize_scalar(
        lambda b: -transmissibility(zeta, b),
        bounds=(0.5, 1.5),
        method="bounded",
        options={"xatol": 1e-10},
    )
    assert best.x == pytest.approx(math.sqrt(math.sqrt(1.32) - 1) / 0.4, rel=1e-7, abs=0)  # 0.96473


def test_force_transmitted_to_the_base_from_the_exact_response():
    # k x + c v of the exact steady state, against P0 × transmissibility.
    m, k, zeta, P0 = 2.0, 8.0, 0.15, 5.0
    osc = sw.Oscillator.from_zeta(m=m, k=k, zeta=zeta)
    for beta in (0.5, 1.0, math.sqrt(2.0), 3.0):
        omega = beta * osc.omega_n
        t = np.linspace(0.0, 2 * math.pi / omega, 4001)
        steady = sw.forced_response(osc, P0=P0, omega=omega, t=t).steady
        transmitted = k * steady.x + osc.c * steady.v
        assert np.abs(transmitted).max() / P0 == pytest.approx(
            transmissibility(zeta, beta), rel=1e-6, abs=0
        )


def test_unbalance_ratio_from_the_exact_response():
    m, k, zeta, m0, e = 10.0, 4000.0, 0.1, 0.5, 0.02
    osc = sw.Oscillator.from_zeta(m=m, k=k, zeta=zeta)
    for beta in (0.3, 1.0, 4.0):
        omega = beta * osc.omega_n
        P0 = unbalance_force(m0, e, omega)
        assert P0 == pytest.approx(m0 * e * omega**2)
        t = np.linspace(0.0, 2 * math.pi / omega, 4001)
        X = np.abs(sw.forced_response(osc, P0=P0, omega=omega, t=t).steady.x).max()
        assert m * X / (m0 * e) == pytest.approx(unbalance_ratio(zeta, beta), rel=1e-6, abs=0)


def test_base_excitation_against_an_ode_solver():
    m, c, k, Y, omega = 2.0, 1.2, 8.0, 0.05, 2.6
    osc = sw.Oscillator(m=m, c=c, k=k)
    t = np.linspace(0.0, 20.0, 401)
    r = base_excitation_response(osc, Y=Y, omega=omega, t=t, x0=0.01, v0=-0.02)

    def rhs(time, state):
        x, v = state
        y, ydot = Y * math.sin(omega * time), Y * omega * math.cos(omega * time)
        return [v, (-c * (v - ydot) - k * (x - y)) / m]

    ode = solve_ivp(
        rhs, (0.0, 20.0), [0.01, -0.02], t_eval=t, rtol=1e-12, atol=1e-14, method="DOP853"
    )
    assert_allclose(r.x, ode.y[0], atol=1e-11)
    assert_allclose(r.v, ode.y[1], atol=1e-10)
    a = np.array([rhs(tt, (x, v))[1] for tt, x, v in zip(t, r.x, r.v, strict=True)])
    assert_allclose(r.a, a, atol=1e-12)


def test_base_excitation_steady_amplitude_is_the_transmissibility():
    osc = sw.Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.3)
    t = np.linspace(200.0, 200.0 + 2 * math.pi / 1.5, 2001)  # transient decayed by e^{−60}
    x = base_excitation_response(osc, Y=0.1, omega=1.5, t=t).x
    assert np.abs(x).max() / 0.1 == pytest.approx(transmissibility(0.3, 1.5), rel=1e-6, abs=0)


def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match="beta"):
        transmissibility(0.1, -1.0)
    with pytest.raises(ValueError, match="zeta"):
        unbalance_ratio(math.nan, 1.0)
    with pytest.raises(ValueError, match="m0"):
        unbalance_force(0.0, 0.1, 1.0)
