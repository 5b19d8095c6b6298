"""Hysteretic damping against mpmath, hand-derived limits, and loop areas by the shoelace rule."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from numpy.testing import assert_allclose

import sdofweb as sw
from sdofweb import hysteretic as hy


def shoelace(x, y):
    """Signed area of the closed polygon (x_i, y_i): > 0 counter-clockwise, < 0 clockwise."""
    return 0.5 * float(np.sum(y[1:] * x[:-1] - x[1:] * y[:-1]))


def test_receptance_against_mpmath():
    mpmath.mp.dps = 40
    m, k, eta = 2.5, 40.0, 0.03
    omega = np.array([0.0, 0.5, 3.9, 4.0, 4.1, 40.0])
    H = hy.hysteretic_receptance(m=m, k=k, eta=eta, omega=omega)
    for w, h in zip(omega, H, strict=True):
        exact = 1 / (
            mpmath.mpf(k) * (1 + 1j * mpmath.mpf(eta)) - mpmath.mpf(m) * mpmath.mpf(w) ** 2
        )
        assert abs(h - complex(exact)) <= 4e-15 * abs(complex(exact))


def test_resonance_and_static_limits_by_hand():
    m, k, eta = 1.0, 9.0, 0.05
    at_resonance = complex(hy.hysteretic_receptance(m=m, k=k, eta=eta, omega=3.0))
    assert_allclose(abs(at_resonance), 1 / (eta * k), rtol=1e-15)  # 1/(iηk)
    assert_allclose(-np.angle(at_resonance), math.pi / 2, rtol=1e-15)
    static = complex(hy.hysteretic_receptance(m=m, k=k, eta=eta, omega=0.0))
    assert_allclose(-np.angle(static), math.atan(eta), rtol=1e-15)  # a lag even at ω = 0
    assert_allclose(abs(static), 1 / (k * math.hypot(1, eta)), rtol=1e-15)


@pytest.mark.parametrize("omega", [0.3, 3.0, 30.0])
def test_equivalent_viscous_damping_matches_at_its_frequency(omega):
    m, k, eta = 1.0, 9.0, 0.05
    c_eq = float(hy.hysteretic_equivalent_damping(k=k, eta=eta, omega=omega))
    assert_allclose(c_eq, eta * 9.0 / omega, rtol=1e-15)
    viscous = sw.frequency_response(sw.Oscillator(m=m, c=c_eq, k=k), omega)
    assert_allclose(hy.hysteretic_receptance(m=m, k=k, eta=eta, omega=omega), viscous, rtol=1e-14)


@pytest.mark.parametrize(("eta", "c", "omega"), [(0.1, 0.0, 2.0), (0.0, 0.7, 5.0), (0.2, 0.3, 1.0)])
def test_loop_area_is_the_energy_lost_per_cycle(eta, c, omega):
    k, amplitude = 50.0, 0.02
    loop = hy.damping_loop(k=k, amplitude=amplitude, omega=omega, eta=eta, c=c, samples=20001)
    expected = math.pi * eta * k * amplitude**2 + math.pi * c * omega * amplitude**2
    assert_allclose(loop.energy_per_cycle, expected, rtol=1e-15)
    # a 20000-gon inscribed in the ellipse has (N/2π) sin(2π/N) of its area: 1.6e-8 less
    # the loop runs clockwise in the (x, force) plane: force leads displacement by up to π/2
    assert_allclose(shoelace(loop.x, loop.force), -expected, rtol=5e-8)
    assert_allclose(np.trapezoid(loop.force, loop.x), expected, rtol=5e-8)  # work ∮ F dx
    assert_allclose(loop.force, loop.elastic_force + loop.damping_force, rtol=0, atol=1e-15)
    assert loop.t[-1] == pytest.approx(2 * math.pi / omega)


def test_hysteretic_loss_does_not_depend_on_frequency_but_viscous_does():
    hysteretic = [hy.damping_loop(k=10.0, amplitude=0.1, omega=w, eta=0.1) for w in (1.0, 10.0)]
    viscous = [hy.damping_loop(k=10.0, amplitude=0.1, omega=w, c=0.1) for w in (1.0, 10.0)]
    assert hysteretic[0].energy_per_cycle == pytest.approx(hysteretic[1].energy_per_cycle)
    assert viscous[1].energy_per_cycle == pytest.approx(10 * viscous[0].energy_per_cycle)


def test_viscous_loop_of_the_projects_steady_response():
    # The element force k x + c v of the steady response to P0 sin(ωt) traces π c ω X².
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    omega, P0 = 1.7, 10.0
    t = np.linspace(0.0, 2 * math.pi / omega, 20001)
    steady = sw.forced_response(osc, P0=P0, omega=omega, t=t).steady
    amplitude = P0 * float(sw.amplification(osc, omega)) / osc.k
    area = -shoelace(steady.x, osc.k * steady.x + osc.c * steady.v)  # clockwise
    assert_allclose(area, math.pi * osc.c * omega * amplitude**2, rtol=5e-8)
    loop = hy.damping_loop(k=osc.k, amplitude=amplitude, omega=omega, c=osc.c)
    assert_allclose(loop.energy_per_cycle, area, rtol=5e-8)


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: hy.hysteretic_receptance(m=0.0, k=1.0, eta=0.1, omega=1.0), "m"),
        (lambda: hy.hysteretic_receptance(m=1.0, k=-1.0, eta=0.1, omega=1.0), "k"),
        (lambda: hy.hysteretic_receptance(m=1.0, k=1.0, eta=-0.1, omega=1.0), "eta"),
        (lambda: hy.hysteretic_receptance(m=1.0, k=1.0, eta=0.1, omega=[1.0, -1.0]), "omega"),
        (lambda: hy.hysteretic_receptance(m=1.0, k=1.0, eta=0.1, omega="fast"), "omega"),
        (lambda: hy.hysteretic_equivalent_damping(k=1.0, eta=0.1, omega=0.0), "omega"),
        # a subnormal ω: ηk/ω overflowed
        (lambda: hy.hysteretic_equivalent_damping(k=0.6745, eta=2.5, omega=5e-324), "omega"),
        (lambda: hy.hysteretic_equivalent_damping(k=1.0, eta=0.1, omega=[1.0, 9e-31]), "1e-30"),
        (lambda: hy.hysteretic_equivalent_damping(k=1.0, eta=math.nan, omega=1.0), "eta"),
        (lambda: hy.damping_loop(k=1.0, amplitude=-1.0, omega=1.0), "amplitude"),
        (lambda: hy.damping_loop(k=1.0, amplitude=1.0, omega=0.0), "omega"),
        (lambda: hy.damping_loop(k=1.0, amplitude=1.0, omega=1.0, c=-1.0), "c"),
        (lambda: hy.damping_loop(k=1.0, amplitude=1.0, omega=1.0, samples=2), "samples"),
        # 10^9 points allocated 8 GB
        (lambda: hy.damping_loop(k=1.0, amplitude=0.0, omega=1.0, samples=10**9), "samples"),
        (lambda: hy.damping_loop(k=0.0, amplitude=1.0, omega=1.0), "k"),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_undamped_resonance_is_complex_infinity():
    value = complex(hy.hysteretic_receptance(m=1.0, k=4.0, eta=0.0, omega=2.0))
    assert math.isinf(value.real)


def test_equivalent_damping_at_the_edges_of_the_range():
    # ηk/ω with every input at its limit: 1e30 · 1e30 / 1e-30 = 1e90 N·s/m, finite (by hand).
    c_eq = float(hy.hysteretic_equivalent_damping(k=1e30, eta=1e30, omega=1e-30))
    assert c_eq == pytest.approx(1e90, rel=1e-15, abs=0)
