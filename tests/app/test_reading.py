"""Typed answers read as people type them: each case against a value worked out by hand (exact
fractions, or mpmath for the factors 2π and 180/π), refusals that quote nothing, and properties
over any text."""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath as mp
import pytest
from hypothesis import given
from hypothesis import strategies as st

from sdofweb.app.content._reading import read_answer

mp.mp.dps = 30
UNITS = ("rad/s", "s", "m", "mm", "N/m", "N·s/m", "°", "")


@pytest.mark.parametrize(
    ("text", "unit", "value"),
    [
        ("0.8604", "s", Fraction("0.8604")),
        ("0,8604", "s", Fraction("0.8604")),  # the decimal comma
        (",5", "", Fraction(1, 2)),
        ("7.3 rad/s", "rad/s", Fraction("7.3")),
        ("7,30rad/s", "rad/s", Fraction("7.3")),
        ("1.16 Hz", "rad/s", 2 * mp.pi * mp.mpf("1.16")),
        ("60 rpm", "rad/s", 2 * mp.pi),
        ("860 ms", "s", Fraction(86, 100)),
        ("2 min", "s", Fraction(120)),
        ("1,2·10⁻³ m", "m", Fraction(12, 10_000)),
        ("1.2 x 10^-3", "m", Fraction(12, 10_000)),
        ("1.2E-3", "m", Fraction(12, 10_000)),
        ("−4.5", "m", Fraction(-9, 2)),  # a Unicode minus
        ("14 mm", "m", Fraction(14, 1000)),
        ("0.014 m", "mm", Fraction(14)),
        ("2.5 cm", "mm", Fraction(25)),
        ("12 kN/m", "N/m", Fraction(12_000)),
        ("1.5 N/mm", "N/m", Fraction(1500)),
        ("1,234.5", "N/m", Fraction("1234.5")),
        ("1.234,5", "N/m", Fraction("1234.5")),
        ("1,234,567", "N/m", Fraction(1_234_567)),
        ("3 kg/s", "N·s/m", Fraction(3)),
        ("3 N s/m", "N·s/m", Fraction(3)),
        ("3 N·s/m", "N·s/m", Fraction(3)),
        ("44 deg", "°", Fraction(44)),
        ("44°", "°", Fraction(44)),
        ("0.77 rad", "°", mp.mpf("0.77") * 180 / mp.pi),
        ("12 %", "", Fraction(12, 100)),
        ("0.05", "", Fraction(1, 20)),
    ],
)
def test_read_as_typed(text, unit, value):
    reading = read_answer(text, unit)
    assert reading.problem == ""
    assert reading.value == pytest.approx(float(value), rel=1e-15, abs=0)


@pytest.mark.parametrize(
    ("text", "unit", "note"),
    [
        ("1.16 Hz", "rad/s", "Read as 7.288 rad/s (1.16 Hz)."),
        ("860 ms", "s", "Read as 0.86 s (860 ms)."),
        ("0,8604", "s", "Read as 0.8604 s."),
        ("12 %", "", "Read as 0.12 (12%)."),
        ("0.8604", "s", ""),  # a plain number needs no note
    ],
)
def test_what_was_read_is_said(text, unit, note):
    assert read_answer(text, unit).note == note


@pytest.mark.parametrize(
    ("text", "unit", "says"),
    [
        ("", "s", "Type a number."),
        ("   ", "s", "Type a number."),
        ("abc", "s", "Type one number"),
        ("<script>alert(1)</script>", "m", "Type one number"),
        ("__import__('os')", "m", "Type one number"),
        ("2*3", "m", "not a unit"),
        ("1e999", "m", "Type one number"),
        ("1e-999", "m", "Type one number"),  # would underflow to 0
        ("nan", "m", "Type one number"),
        ("inf", "m", "Type one number"),
        ("1" * 70, "m", "Type one number"),
        ("1,234", "N/m", "could be 1234 or 1.234"),  # a thousands comma or a decimal comma
        ("1,2,3", "N/m", "one decimal point or comma"),
        ("5 Hz", "s", "Hz is a unit of circular frequency"),  # a frequency for a time: asked
        ("3 s", "rad/s", "s is a unit of time"),
        ("3 mm", "", "give it as a plain number"),
        ("3 parsec", "m", "not a unit here"),
        ("7 1/s", "rad/s", "could mean rad/s or Hz"),
        ("7 s^-1", "rad/s", "could mean rad/s or Hz"),
    ],
)
def test_unreadable_text_gets_a_short_request_that_quotes_nothing(text, unit, says):
    reading = read_answer(text, unit)
    assert reading.value is None and says in reading.problem
    for fragment in ("<script>", "import", "parsec", "abc"):
        assert fragment not in reading.problem


def test_an_unknown_answer_unit_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match="unit must be one of"):
        read_answer("1", "furlong")


@given(text=st.text(max_size=80), unit=st.sampled_from(UNITS))
def test_any_text_is_a_finite_number_or_a_request(text, unit):
    reading = read_answer(text, unit)
    assert (reading.value is None) == bool(reading.problem)
    if reading.value is not None:
        assert math.isfinite(reading.value)


@given(value=st.floats(-1e300, 1e300, allow_nan=False), unit=st.sampled_from(UNITS))
def test_a_float_as_python_prints_it_reads_back_exactly(value, unit):
    assert read_answer(repr(value), unit).value == value
    assert read_answer(f"{value:e}".replace(".", ","), unit).value == pytest.approx(
        float(f"{value:e}"), rel=1e-15, abs=0
    )
