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


STEEL = el.MATERIALS["steel"]


def test_element_model_of_the_steel_cantilever_by_hand():
    # 20 mm x 5 mm x 300 mm steel bar: k = 14375/3 N/m, mass 0.234 kg (see test_elements).
    model = el.element_model(
        "cantilever", STEEL, section=el.rectangular_section(0.02, 0.005), length=0.3
    )
    assert_allclose(model.stiffness, 14375 / 3, rtol=1e-14)
    assert_allclose(model.own_mass, 0.234, rtol=1e-14)
    assert model.mass_factor == 33 / 140
    assert_allclose(model.model_mass(2.0), 2.0 + 33 / 140 * 0.234, rtol=1e-15)


def test_element_model_of_a_coil_spring_and_a_shaft_by_hand():
    # Coil: G = 79.3 GPa, d = 2 mm, D = 20 mm, n = 10: 1982.5 N/m (worked in test_elements).
    coil = el.element_model(
        "coil spring", STEEL, wire_diameter=2e-3, coil_diameter=20e-3, active_coils=10.0
    )
    assert_allclose(coil.stiffness, 1982.5, rtol=1e-14)
    assert_allclose(coil.own_mass, 0.0153966, rtol=1e-5)
    # Shaft d = 20 mm, l = 1 m: k_t = 79.3e9 * pi * 0.02**4 / 32 = 1245.6415 N m/rad;
    # inertia = m d^2 / 8 with m = 7800 * pi * 1e-4 * 1 = 2.4504 kg: 1.22522e-4 kg m^2.
    shaft = el.element_model("torsional shaft", STEEL, section=el.circular_section(0.02), length=1)
    assert_allclose(shaft.stiffness, 1245.6415, rtol=1e-7)
    assert_allclose(shaft.own_mass, 7800 * math.pi * 1e-4 * 0.02**2 / 8, rtol=1e-14)
    assert shaft.mass_factor == 1 / 3


@pytest.mark.parametrize(
    ("element", "factor"),
    [("axial rod", 1.0), ("simply supported", 16.0), ("fixed-fixed", 64.0)],
)
def test_element_model_other_elements_scale_the_cantilever(element, factor):
    # EA/l over 3EI/l^3 for A = 1e-4, I = 1e-8/12... checked by ratio: 48/3 = 16, 192/3 = 64.
    section, length = el.rectangular_section(0.01, 0.01), 0.5
    cantilever = el.element_model("cantilever", STEEL, section=section, length=length)
    model = el.element_model(element, STEEL, section=section, length=length)
    if element == "axial rod":
        # 207e9 * 1e-4 / 0.5 = 4.14e7 N/m by hand.
        assert_allclose(model.stiffness, 4.14e7, rtol=1e-14)
    else:
        assert_allclose(model.stiffness / cantilever.stiffness, factor, rtol=1e-14)
    assert model.own_mass == cantilever.own_mass


def test_every_element_has_a_formula():
    assert set(el.STIFFNESS_FORMULAS) == set(el.EFFECTIVE_MASS_FACTORS)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"element": "spring"}, "element must be one of"),
        ({"element": "coil spring", "wire_diameter": 1e-3}, "coil spring needs"),
        ({"element": "cantilever", "length": 1.0}, "needs a section"),
    ],
)
def test_element_model_refuses_missing_geometry(kwargs, match):
    with pytest.raises(ValueError, match=match):
        el.element_model(material=STEEL, **kwargs)
