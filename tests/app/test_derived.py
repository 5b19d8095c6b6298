"""Derived quantities and the resonance peak, against hand-worked values and a numeric search."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from sdofweb.app.derived import derived_quantities
from sdofweb.app.parameters import Config
from sdofweb.frequency import amplification, amplification_peak
from sdofweb.oscillator import Oscillator


@pytest.mark.parametrize("zeta", [0.005, 0.05, 0.1, 0.3, 0.5, 0.7])
def test_peak_matches_a_numeric_maximisation(zeta):
    osc = Oscillator.from_zeta(m=3.0, k=12.0, zeta=zeta)  # ωn = 2 rad/s
    found = minimize_scalar(
        lambda w: -float(amplification(osc, w)),
        bounds=(1e-6, 2.0 * osc.omega_n),
        method="bounded",
        options={"xatol": 1e-12},
    )
    omega_peak, peak = amplification_peak(osc)
    assert peak == pytest.approx(-found.fun, rel=1e-9, abs=0)
    assert omega_peak == pytest.approx(found.x, rel=1e-4, abs=1e-6)


def test_peak_limits():
    assert amplification_peak(Oscillator.from_zeta(m=1.0, k=4.0, zeta=0.0)) == (2.0, math.inf)
    assert amplification_peak(Oscillator.from_zeta(m=1.0, k=4.0, zeta=2**-0.5)) == (0.0, 1.0)
    assert amplification_peak(Oscillator.from_zeta(m=1.0, k=4.0, zeta=3.0)) == (0.0, 1.0)
    # The paper's Fig. 7.1 top curve, ζ = 0.1: 1/(2·0.1·sqrt(0.99)) = 5.0252.
    assert amplification_peak(Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.1))[1] == pytest.approx(
        5.025189, rel=1e-6, abs=0
    )


def test_derived_quantities_of_the_papers_fig_4_1_1_system():
    values = {item.symbol: item.value for item in derived_quantities(Config())}
    # m = 2, k = 8, c = 1 by hand: ωn = 2, ζ = 1/8, ωd = 2·sqrt(63/64), c_c = 8, Q = 4.
    assert values[r"\omega_n"] == pytest.approx(2.0)
    assert values["f_n"] == pytest.approx(1.0 / math.pi)
    assert values[r"\zeta"] == pytest.approx(0.125)
    assert values[r"\omega_d"] == pytest.approx(2.0 * math.sqrt(63.0 / 64.0))
    assert values["c_c"] == pytest.approx(8.0)
    assert values["Q"] == pytest.approx(4.0)
    assert values[r"\delta"] == pytest.approx(2.0 * math.pi * 0.125 / math.sqrt(63.0 / 64.0))
    assert values["X"] == pytest.approx(math.hypot(0.3, 0.575 / (2.0 * math.sqrt(63.0 / 64.0))))
    assert values["P_0/k"] == 0.0
    # ω = 1.5 rad/s, β = 0.75: k|H| = 1/sqrt((1 − 0.5625)² + (2·0.125·0.75)²).
    assert values[r"k\lvert H\rvert"] == pytest.approx(1.0 / math.hypot(0.4375, 0.1875))
    assert values[r"\psi"] == pytest.approx(math.degrees(math.atan2(0.1875, 0.4375)))


def test_quantities_that_do_not_apply_are_none():
    overdamped = Config(m=1.0, k=1.0, c=3.0)
    values = {item.symbol: item.value for item in derived_quantities(overdamped)}
    assert values[r"\omega_d"] is None and values[r"\delta"] is None and values["X"] is None
    resonance = Config(m=1.0, k=1.0, c=0.0, P0=1.0, omega=1.0)
    values = {item.symbol: item.value for item in derived_quantities(resonance)}
    assert values[r"P_0\lvert H\rvert"] == math.inf and values["Q"] == math.inf
    assert values[r"\psi"] == pytest.approx(90.0)
    assert np.isfinite(values["P_0/k"])


@pytest.mark.parametrize(
    ("m", "k", "omega_n"), [(1e-30, 1e-12, 1e9), (1.0, 1e-30, 1e-15), (1e-12, 1e-30, 1e-9)]
)
def test_undamped_extremes_have_an_infinite_quality_factor_and_no_nan(m, k, omega_n):
    # The fuzz's inputs at the edges of the input range: Q = 1/(2ζ) is ∞ for c = 0 (the table
    # shows ∞); every other value is finite: ωn = √(k/m), c_c = 2√(km), δ = 0, at rest X = 0.
    config = Config(m=m, k=k, c=0.0, x0=0.0, v0=0.0, P0=0.0, omega=0.0, duration=1.0)
    values = {item.symbol: item.value for item in derived_quantities(config)}
    assert values.pop("Q") == math.inf
    assert values[r"\omega_n"] == pytest.approx(omega_n, rel=1e-15, abs=0)
    assert values["c_c"] == pytest.approx(2.0 * omega_n * m, rel=1e-15, abs=0)
    assert values[r"\delta"] == 0.0 and values[r"\zeta"] == 0.0 and values["X"] == 0.0
    assert values[r"k\lvert H\rvert"] == 1.0  # static at ω = 0
    assert all(value is None or math.isfinite(value) for value in values.values())


def test_steady_amplitude_beyond_float64_is_infinite_not_nan():
    # c = 1e-300 at resonance: |H| = 1/(cωn) = 1e300 m/N, so P0|H| = 1e330 m passes float64.
    config = Config(m=1.0, k=1.0, c=1e-300, P0=1e30, omega=1.0)
    values = {item.symbol: item.value for item in derived_quantities(config)}
    assert values[r"k\lvert H\rvert"] == pytest.approx(1e300, rel=1e-15, abs=0)
    assert values[r"P_0\lvert H\rvert"] == math.inf
