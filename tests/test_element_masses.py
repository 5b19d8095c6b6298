"""Masses of the stiffness elements: hand values and integrals over the body."""

from __future__ import annotations

import math

import mpmath
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import quad

from sdofweb import elements as el


def test_flat_bar_mass_by_hand():
    # 7800 kg/m^3 * (20 mm * 5 mm = 1e-4 m^2) * 0.3 m = 0.234 kg.
    assert_allclose(el.prismatic_mass(7800.0, 1e-4, 0.3), 0.234, rtol=1e-15)


@pytest.mark.parametrize(("outer", "inner"), [(0.02, 0.0), (0.05, 0.04), (1.0, 0.999)])
def test_shaft_inertia_is_the_integral_of_r_squared_dm(outer, inner):
    density, length = 7800.0, 1.3
    section = el.tube_section(outer, inner)
    # I = ∫ r² dm over the annulus, dm = ρ l 2π r dr.
    integral, _ = quad(lambda r: density * length * 2 * math.pi * r**3, inner / 2, outer / 2)
    inertia = el.shaft_polar_inertia(density, section.torsion_constant, length)
    assert_allclose(inertia, integral, rtol=1e-12)


def test_solid_shaft_inertia_is_m_d_squared_over_8():
    d, length, density = 0.04, 0.5, 2710.0
    mass = el.prismatic_mass(density, el.circular_section(d).area, length)
    inertia = el.shaft_polar_inertia(density, el.circular_section(d).torsion_constant, length)
    assert_allclose(inertia, mass * d * d / 8, rtol=1e-14)


def test_coil_spring_mass_against_a_40_digit_evaluation():
    # Steel wire d = 2 mm on a mean diameter D = 20 mm, 10 active turns: wire length π D n.
    with mpmath.workdps(40):
        exact = mpmath.mpf(7800) * mpmath.pi * mpmath.mpf("0.002") ** 2 / 4
        exact *= mpmath.pi * mpmath.mpf("0.02") * 10
    assert_allclose(el.coil_spring_mass(7800.0, 2e-3, 20e-3, 10.0), float(exact), rtol=1e-15)
    assert_allclose(float(exact), 0.0153966, rtol=1e-5)  # the same, worked by hand


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: el.prismatic_mass(0.0, 1.0, 1.0), "density"),
        (lambda: el.prismatic_mass(1.0, math.nan, 1.0), "area"),
        (lambda: el.shaft_polar_inertia(1.0, 1.0, -1.0), "length"),
        (lambda: el.shaft_polar_inertia(1.0, 0.0, 1.0), "polar_moment"),
        (lambda: el.coil_spring_mass(1.0, 1.0, math.inf, 1.0), "coil_diameter"),
        (lambda: el.coil_spring_mass(1.0, 1.0, 1.0, 0.0), "active_coils"),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()
