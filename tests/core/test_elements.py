"""Stiffness elements against hand-computed values, energy methods and published frequencies."""

from __future__ import annotations

import math

import mpmath
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.integrate import quad

from sdofweb import elements as el

stiffness = st.floats(min_value=1e-3, max_value=1e9, allow_nan=False)


def test_steel_cantilever_by_hand():
    # Steel flat bar 20 mm wide, 5 mm deep, 300 mm long, E = 207 GPa:
    # I = 0.02 * 0.005**3 / 12 = 2.083333e-10 m^4; E I = 43.125 N m^2;
    # k = 3 * 43.125 / 0.3**3 = 129.375 / 0.027 = 4791.666... N/m (= 14375/3).
    section = el.rectangular_section(0.02, 0.005)
    assert_allclose(section.area, 1e-4, rtol=1e-15)
    assert_allclose(section.second_moment, 2.5e-9 / 12, rtol=1e-15)
    k = el.cantilever_stiffness(el.MATERIALS["steel"].youngs_modulus, section.second_moment, 0.3)
    assert_allclose(k, 14375 / 3, rtol=1e-14)
    # Its mass: 7800 kg/m^3 * 1e-4 m^2 * 0.3 m = 0.234 kg; with 1 kg at the tip the model mass is
    # 1 + 33/140 * 0.234 = 1.0551571... kg.
    assert_allclose(el.effective_mass(1.0, 0.234, "cantilever"), 1.0 + 7.722 / 140, rtol=1e-15)


def test_other_elements_by_hand():
    # Rod: E = 207 GPa, A = 1 cm^2, l = 2 m: 207e9 * 1e-4 / 2 = 1.035e7 N/m.
    assert_allclose(el.axial_rod_stiffness(207e9, 1e-4, 2.0), 1.035e7, rtol=1e-15)
    # Coil: G = 79.3 GPa, d = 2 mm, D = 20 mm, 10 turns:
    # 79.3e9 * 16e-12 / (8 * 8e-6 * 10) = 1.2688 / 6.4e-4 = 1982.5 N/m.
    assert_allclose(el.coil_spring_stiffness(79.3e9, 2e-3, 20e-3, 10), 1982.5, rtol=1e-14)
    # Shaft: G = 79.3 GPa, d = 20 mm, l = 1 m: J = pi * 1.6e-7 / 32 = 1.5707963e-8 m^4,
    # k_t = 79.3e9 * 1.5707963e-8 = 1245.6415 N m/rad.
    section = el.circular_section(0.02)
    assert_allclose(section.torsion_constant, math.pi * 5e-9, rtol=1e-15)
    assert_allclose(
        el.torsional_shaft_stiffness(79.3e9, section.torsion_constant, 1.0), 1245.6415, rtol=1e-7
    )


@pytest.mark.parametrize(
    ("function", "moment_per_load", "span"),
    [
        # Unit-load (Castigliano) integrals δ/P = ∫ M(x) m(x) / EI dx, with M/P the moment per load:
        (el.cantilever_stiffness, lambda x, span: x, (0.0, 1.0)),
        # simply supported: M = P x / 2 on each half, integrated over one half and doubled
        (el.simply_supported_stiffness, lambda x, span: x / 2, (0.0, 0.5)),
        # fixed-fixed: the clamping moment P l / 8 gives M = P (x/2 − l/8) on each half
        (el.fixed_fixed_stiffness, lambda x, span: x / 2 - span / 8, (0.0, 0.5)),
    ],
)
def test_beam_stiffness_by_unit_load_method(function, moment_per_load, span):
    E, second_moment, length = 70e9, 3e-9, 0.8
    halves = 1.0 if function is el.cantilever_stiffness else 2.0
    integral, _ = quad(
        lambda x: moment_per_load(x, length) ** 2 / (E * second_moment),
        span[0] * length,
        span[1] * length,
        epsabs=0.0,
        epsrel=1e-13,
    )
    assert_allclose(function(E, second_moment, length), 1.0 / (halves * integral), rtol=1e-12)


@pytest.mark.parametrize(
    ("element", "shape", "half_span", "expected"),
    [
        # Deflection shapes from the beam tables, not normalised: Rayleigh's factor is
        # ∫ y² / (l · y(load point)²); 33/140, 17/35 and 13/35 are derived in elements.py.
        ("cantilever", lambda x: x**2 * (3 - x), False, (33, 140)),
        ("simply supported", lambda x: x * (3 - 4 * x**2), True, (17, 35)),
        ("fixed-fixed", lambda x: x**2 * (3 - 4 * x), True, (13, 35)),
        ("axial rod", lambda x: x, False, (1, 3)),
    ],
)
def test_effective_mass_factors_by_quadrature(element, shape, half_span, expected):
    mpmath.mp.dps = 30
    end = mpmath.mpf(1) / 2 if half_span else mpmath.mpf(1)
    factor = (
        (2 if half_span else 1) * mpmath.quad(lambda x: shape(x) ** 2, [0, end]) / shape(end) ** 2
    )
    numerator, denominator = expected
    assert abs(factor - mpmath.mpf(numerator) / denominator) < mpmath.mpf(10) ** -25
    assert_allclose(el.EFFECTIVE_MASS_FACTORS[element], numerator / denominator, rtol=1e-15)


@pytest.mark.parametrize(
    ("element", "stiffness_function", "exact_root"),
    [
        # Fundamental frequencies ω = λ² √(EI / (m l³)) of the uniform beam (Blevins,
        # Formulas for Natural Frequency and Mode Shape, table 8-1): λ = 1.87510407, π, 4.73004074.
        ("cantilever", el.cantilever_stiffness, 1.87510407),
        ("simply supported", el.simply_supported_stiffness, math.pi),
        ("fixed-fixed", el.fixed_fixed_stiffness, 4.73004074),
    ],
)
def test_rayleigh_estimate_bounds_the_exact_beam_frequency(element, stiffness_function, exact_root):
    E, second_moment, length, beam_mass = 200e9, 1e-8, 1.5, 12.0
    k = stiffness_function(E, second_moment, length)
    rayleigh = math.sqrt(k / el.effective_mass(0.0, beam_mass, element))
    exact = exact_root**2 * math.sqrt(E * second_moment / (beam_mass * length**3))
    assert exact < rayleigh < 1.02 * exact  # an upper bound, within 2 % (1.5 %, 0.7 %, 1.6 %)


@pytest.mark.parametrize(
    ("aspect", "beta"),
    # Timoshenko & Goodier, Theory of Elasticity, torsion of rectangular bars: J = β a b³.
    [(1.0, 0.141), (1.5, 0.196), (2.0, 0.229), (3.0, 0.263), (5.0, 0.291), (10.0, 0.312)],
)
def test_rectangle_torsion_constant_against_published_table(aspect, beta):
    section = el.rectangular_section(0.01 * aspect, 0.01)
    assert abs(section.torsion_constant / (0.01 * aspect * 0.01**3) - beta) < 6e-4


@pytest.mark.parametrize("aspect", [1.0, 1.3, 4.0, 50.0])
def test_rectangle_torsion_constant_against_direct_series(aspect):
    mpmath.mp.dps = 30
    a, b = mpmath.mpf(aspect), mpmath.mpf(1)
    series = mpmath.nsum(
        lambda j: mpmath.tanh((2 * j + 1) * mpmath.pi * a / (2 * b)) / (2 * j + 1) ** 5,
        [0, mpmath.inf],
    )
    exact = a * b**3 / 3 * (1 - 192 / mpmath.pi**5 * b / a * series)
    # rotating the rectangle (swapping width and depth) leaves J unchanged
    for width, depth in ((aspect, 1.0), (1.0, aspect)):
        assert_allclose(
            el.rectangular_section(width, depth).torsion_constant, float(exact), rtol=1e-14
        )


def test_tube_is_outer_circle_minus_inner_circle():
    outer, inner = el.circular_section(0.05), el.circular_section(0.03)
    tube = el.tube_section(0.05, 0.03)
    assert_allclose(tube.area, outer.area - inner.area, rtol=1e-14)
    assert_allclose(tube.second_moment, outer.second_moment - inner.second_moment, rtol=1e-14)
    assert_allclose(
        tube.torsion_constant, outer.torsion_constant - inner.torsion_constant, rtol=1e-14
    )


def test_thin_tube_matches_thin_wall_formulas():
    # mean radius r, wall t: A = 2π r t, I = π r³ t, J = 2π r³ t, each to relative order (t/r)²
    r, t = 0.05, 1e-5
    tube = el.tube_section(2 * r + t, 2 * r - t)
    assert_allclose(tube.area, 2 * math.pi * r * t, rtol=1e-12)
    assert_allclose(tube.second_moment, math.pi * r**3 * t, rtol=1e-7)
    assert_allclose(tube.torsion_constant, 2 * math.pi * r**3 * t, rtol=1e-7)


@given(st.lists(stiffness, min_size=1, max_size=20))
def test_series_is_at_most_the_softest_and_parallel_is_the_sum(values):
    series = el.springs_in_series(values)
    assert series <= min(values) * (1 + 1e-15)
    assert series >= min(values) / len(values) * (1 - 1e-15)
    assert_allclose(el.springs_in_parallel(values), float(sum(map(mpmath.mpf, values))), rtol=1e-15)
    exact_series = 1 / sum(1 / mpmath.mpf(v) for v in values)
    assert_allclose(series, float(exact_series), rtol=4e-15)


@given(stiffness, st.integers(min_value=1, max_value=1000))
def test_n_equal_springs(k, n):
    assert_allclose(el.springs_in_series([k] * n), k / n, rtol=1e-15)
    assert_allclose(el.springs_in_parallel([k] * n), k * n, rtol=1e-15)


@given(st.floats(1e-3, 1e4), stiffness)
def test_frequency_from_static_deflection_is_sqrt_k_over_m(m, k):
    deflection = el.static_deflection(m, k)
    assert_allclose(deflection, m * 9.80665 / k, rtol=1e-15)
    assert_allclose(el.natural_frequency_from_deflection(deflection), math.sqrt(k / m), rtol=1e-15)


def test_static_deflection_of_a_1_kg_mass_on_1_kn_per_m():
    # 1 kg on 1000 N/m sags 9.80665 mm; sqrt(9.80665 / 0.00980665) = sqrt(1000) = 31.6228 rad/s
    assert_allclose(el.static_deflection(1.0, 1000.0), 9.80665e-3, rtol=1e-15)
    assert_allclose(el.natural_frequency_from_deflection(9.80665e-3), math.sqrt(1000), rtol=1e-15)


def test_materials_are_consistent_with_isotropic_elasticity():
    # G = E / (2 (1 + ν)) with Poisson's ratio between 0.25 and 0.5 for the isotropic presets
    for name in ("steel", "aluminium", "brass", "rubber"):
        material = el.MATERIALS[name]
        poisson = material.youngs_modulus / (2 * material.shear_modulus) - 1
        assert 0.25 < poisson <= 0.5, name
        assert material.density > 0 and material.note


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: el.rectangular_section(0.0, 1.0), "width"),
        (lambda: el.rectangular_section(1.0, math.nan), "depth"),
        (lambda: el.circular_section(-1.0), "diameter"),
        (lambda: el.tube_section(0.02, 0.02), "inner_diameter"),
        (lambda: el.tube_section(0.02, -0.01), "inner_diameter"),
        (lambda: el.tube_section(math.inf, 0.01), "outer_diameter"),
        (lambda: el.axial_rod_stiffness(0.0, 1.0, 1.0), "youngs_modulus"),
        (lambda: el.axial_rod_stiffness(1.0, -1.0, 1.0), "area"),
        (lambda: el.cantilever_stiffness(1.0, 0.0, 1.0), "second_moment"),
        (lambda: el.simply_supported_stiffness(1.0, 1.0, 0.0), "length"),
        (lambda: el.fixed_fixed_stiffness(1.0, 1.0, "1"), "length"),
        # 1e300 Pa is beyond the stated input range (|value| <= 1e30 SI), refused by name.
        (lambda: el.fixed_fixed_stiffness(1e300, 1e300, 1.0), "youngs_modulus"),
        (lambda: el.torsional_shaft_stiffness(0.0, 1.0, 1.0), "shear_modulus"),
        (lambda: el.torsional_shaft_stiffness(1.0, 0.0, 1.0), "torsion_constant"),
        (lambda: el.coil_spring_stiffness(1.0, 0.01, 0.01, 5), "coil_diameter"),
        (lambda: el.coil_spring_stiffness(1.0, 0.0, 0.01, 5), "wire_diameter"),
        (lambda: el.coil_spring_stiffness(1.0, 0.001, 0.01, 0), "active_coils"),
        (lambda: el.springs_in_series([]), "stiffnesses"),
        (lambda: el.springs_in_series(5.0), "stiffnesses"),
        (lambda: el.springs_in_parallel([1.0, 0.0]), "stiffnesses[1]"),
        (lambda: el.springs_in_parallel([1e308, 1e308]), "stiffnesses[0] must be within"),
        (lambda: el.static_deflection(0.0, 1.0), "m"),
        (lambda: el.static_deflection(1.0, -1.0), "k"),
        (lambda: el.static_deflection(1.0, 1.0, g=-1.0), "g"),
        (lambda: el.natural_frequency_from_deflection(0.0), "deflection"),
        (lambda: el.effective_mass(-1.0, 1.0), "attached_mass"),
        (lambda: el.effective_mass(1.0, math.nan), "element_mass"),
        (lambda: el.effective_mass(0.0, 0.0), "attached_mass"),
        (lambda: el.effective_mass(1.0, 1.0, "diving board"), "element"),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name.replace("[", r"\[").replace("]", r"\]")):
        call()
