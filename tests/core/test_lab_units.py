"""Units of what was measured: read into SI, and what each identifies (ωn and ζ always; k and c
in N/m from a mass for a translation, κ in N·m/rad from a moment of inertia for a rotation)."""

import math

import numpy as np
import pytest

import sdofweb
from sdofweb import lab

T = np.arange(1200) * 0.01
SHAPE = np.exp(-0.03 * 2 * math.pi * 1.2 * T) * np.cos(2 * math.pi * 1.2 * T)


def _file(header, values):
    rows = "".join(f"{a:.2f},{b:.8g}\n" for a, b in zip(T, values, strict=True))
    return (header + "\n" + rows).encode()


def test_degrees_and_radians_identify_the_same_decay():
    degrees = sdofweb.identify_file(_file("time (s),angle (°)", 12.0 * SHAPE)).result
    radians = sdofweb.identify_file(_file("time (s),angle (rad)", math.radians(12.0) * SHAPE))
    radians = radians.result
    a, b = degrees.identification.fit, radians.identification.fit
    assert a.zeta == pytest.approx(b.zeta, rel=1e-6, abs=0)
    assert a.omega_n == pytest.approx(b.omega_n, rel=1e-9, abs=0)
    # 12° is 0.2094 rad (by hand: 12 π / 180).
    assert a.amplitude == pytest.approx(0.20943951, rel=1e-3, abs=0)
    assert degrees.record.unit == "rad" and degrees.record.quantity == "angle"
    assert degrees.identified.motion == "rotation"
    assert degrees.identified.stiffness_unit == "N·m/rad"
    assert degrees.identified.inertia_unit == "kg·m²"


@pytest.mark.parametrize(
    ("unit", "quantity", "factor"),
    [
        ("rpm", "angular rate", 2 * math.pi / 60),  # a turn a minute
        ("°/s", "angular rate", math.pi / 180),
        ("g", "acceleration", 9.80665),  # standard gravity, exact by definition
        ("mV", "voltage", 1e-3),
        ("counts", "signal", 1.0),
        ("px", "signal", 1.0),
    ],
)
def test_units_are_read_as_their_quantity(unit, quantity, factor):
    found_quantity, _, found_factor = lab.quantity_of(unit)
    assert found_quantity == quantity
    assert found_factor == pytest.approx(factor, rel=1e-15, abs=0)


@pytest.mark.parametrize("quantity", ["displacement", "velocity", "acceleration"])
def test_a_translation_gives_k_in_newton_per_metre_from_a_mass(quantity):
    said = lab.what_is_identified(quantity)
    assert (said.motion, said.inertia_unit, said.stiffness_unit, said.damping_unit) == (
        "translation",
        "kg",
        "N/m",
        "N·s/m",
    )
    assert said.sentence.startswith(("A ", "An ")) and quantity in said.sentence


@pytest.mark.parametrize("quantity", ["angle", "angular rate", "angular acceleration"])
def test_a_rotation_gives_kappa_in_newton_metre_per_radian(quantity):
    said = lab.what_is_identified(quantity)
    assert (said.motion, said.inertia_symbol, said.stiffness_unit, said.damping_unit) == (
        "rotation",
        "J",
        "N·m/rad",
        "N·m·s/rad",
    )
    assert "not N/m" in said.sentence


@pytest.mark.parametrize(
    ("header", "said"),
    [
        ("U (V)", "a voltage in V"),
        ("n (counts)", "a signal in counts"),
        ("reading", "a signal without a unit"),
    ],
)
def test_volts_counts_and_no_unit_identify_zeta_and_omega_n_only(header, said):
    found = sdofweb.identify_file(_file(f"time (s),{header}", 3.0 + SHAPE)).result
    assert found.identified.motion == "" and found.identified.stiffness_unit == ""
    assert (
        said in found.identified.sentence and "k and c are not shown" in found.identified.sentence
    )
    fit = found.identification.fit
    # The decay written above: ζ = 0.03 and fd = 1.2 Hz, so fn = 1.2 / √(1 − 0.03²).
    assert fit.zeta == pytest.approx(0.03, rel=1e-3, abs=0)
    assert fit.f_n == pytest.approx(1.2 / math.sqrt(1 - 0.03**2), rel=1e-4, abs=0)


def test_the_unit_can_be_given_when_the_file_names_none():
    data = "".join(f"{a:.2f}\t{b:.8g}\n" for a, b in zip(T, 150.0 * SHAPE, strict=True)).encode()
    plain = sdofweb.identify_file(data).result
    given = sdofweb.identify_file(data, unit="mm/s")
    assert plain.identified.motion == ""
    assert given.result.identified.motion == "translation"
    assert given.result.record.quantity == "velocity" and given.result.record.unit == "m/s"
    assert "Unit: mm/s, as asked." in given.choices
    assert given.result.identification.fit.amplitude == pytest.approx(
        plain.identification.fit.amplitude * 1e-3, rel=1e-9, abs=0
    )
