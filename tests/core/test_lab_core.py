"""The lab pages' small core additions: column guesses from headers, where the SDOF model holds."""

from __future__ import annotations

import math

import mpmath
import pytest

from sdofweb import beams
from sdofweb.measurement import read_record, suggested_read_options, table_layout

ROWS = "".join(f"{i * 0.01:.2f},{math.cos(i):.4f}\n" for i in range(40))
SWAPPED = "".join(f"{math.cos(i):.4f},{i * 0.01:.2f}\n" for i in range(40))


@pytest.mark.parametrize(
    ("header", "expected"),
    [
        ("time_s,displacement_mm", (0, 1, "displacement", "s", "mm")),
        ("t (ms),v (mm/s)", (0, 1, "velocity", "ms", "mm/s")),
        ("Time [ms],az_g", (0, 1, "acceleration", "ms", "g")),
        ("acceleration m/s^2,time", (1, 0, "acceleration", "s", "m/s²")),
        ("x_um,t_ms", (1, 0, "displacement", "ms", "µm")),
        ("time,Velocity", (0, 1, "velocity", "s", "m/s")),
        ("sample,reading", (0, 1, "displacement", "s", "m")),
        (None, (0, 1, "displacement", "s", "m")),
    ],
)
def test_suggested_read_options_from_headers(header, expected):
    rows = SWAPPED if expected[0] == 1 else ROWS
    text = (header + "\n" if header else "") + rows
    options = suggested_read_options(table_layout(text))
    keys = ("time_column", "value_column", "quantity", "time_unit", "value_unit")
    assert tuple(options[key] for key in keys) == expected
    assert read_record(text, **options).t.size == 40  # the guess reads the file as it is


def _exact_beta_l(mu: float) -> mpmath.mpf:
    """β₁L of a cantilever with tip mass ratio mu, from the frequency equation at 30 digits."""
    with mpmath.workdps(30):

        def equation(b):
            return (
                1
                + mpmath.cos(b) * mpmath.cosh(b)
                + mu * b * (mpmath.cos(b) * mpmath.sinh(b) - mpmath.sin(b) * mpmath.cosh(b))
            )

        guess = (3 / (mu + mpmath.mpf(33) / 140)) ** 0.25 if mu > 0 else mpmath.mpf("1.875")
        return mpmath.findroot(equation, min(guess, mpmath.mpf("1.875")))


def _error(mu: float, massless: bool) -> float:
    # The estimates of the issue: k = 3EI/L³ with m_eff = M + 33/140 m_beam, or with M alone;
    # ω_exact = (β₁L)² √(EI / (m_beam L³)), so on a unit beam the ratio needs β₁L only.
    mass = mu if massless else mu + 33 / 140
    return float(mpmath.sqrt(3 / mpmath.mpf(mass)) / _exact_beta_l(mu) ** 2 - 1)


@pytest.mark.parametrize("massless", [False, True])
@pytest.mark.parametrize("tolerance", [0.01, 1e-3, 1e-4])
def test_sdof_valid_from_is_where_the_error_meets_the_tolerance(tolerance, massless):
    ratio = beams.sdof_valid_from(tolerance, massless_beam=massless)
    assert ratio > 0
    assert _error(ratio, massless) == pytest.approx(tolerance, rel=1e-8, abs=0)
    assert _error(ratio * 1.02, massless) < tolerance < _error(ratio / 1.02, massless)


def test_sdof_valid_from_limits():
    # m_eff's estimate is √(3 · 140/33) / 1.8751040687² − 1 = +1.465 % off at M = 0, so any
    # looser tolerance holds from M = 0.
    assert _error(0.0, False) == pytest.approx(0.014652, abs=1e-6)
    assert beams.sdof_valid_from(0.015) == 0.0
    # Ignoring the beam's mass: error ≈ √(1 + (33/140)/μ) − 1 ≈ (33/280)/μ as μ grows.
    tolerance = 1e-6
    ratio = beams.sdof_valid_from(tolerance, massless_beam=True)
    assert ratio * tolerance == pytest.approx(33 / 280, rel=1e-3, abs=0)
    with pytest.raises(ValueError, match="tolerance"):
        beams.sdof_valid_from(0.0)
