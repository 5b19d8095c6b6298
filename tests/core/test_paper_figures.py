"""The figures of the source paper (the presets of ``sdofweb.app.parameters`` draw them), checked
against the paper's own formulas.

Each formula the paper prints or codes is written here by hand, as the paper has it, and evaluated
either in 60-digit mpmath (v and a by ``mpmath.diff`` of the paper's x) or, for the paper's MATLAB
recurrence of section 4.1, transcribed line by line into float64 Python as a second route.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference import DIGITS, System, normwise_error, reference
from scipy.optimize import brentq, minimize_scalar

from sdofweb import Oscillator, amplification, free_response, frequency_response, phase_lag

TOLERANCE = 1e-12


def paper_curve(x_of_t, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x, v, a of a paper formula x(t): x in 60 digits, v and a by mpmath.diff (real parts)."""
    with mpmath.workdps(DIGITS):
        rows = [
            [float(mpmath.re(value)) for value in mpmath.diffs(x_of_t, mpmath.mpf(t), 2)]
            for t in times
        ]
    return tuple(np.array(rows).T)


# --- Fig. 5.2: m = 2, k = 288, x0 = 0.1, v0 = 0, t = 0:0.01:1.4 -------------------------------

FIG52_T = np.arange(141) * 0.01


def test_fig_5_2_critically_damped_curve():
    """c = 2√(k m) = 48: x = (x0 + (v0 + ωn x0) t) e^{−ωn t}, as the paper's script writes it."""
    m, k, x0, v0 = 2.0, 288.0, 0.1, 0.0
    osc = Oscillator(m=m, c=2.0 * math.sqrt(k * m), k=k)
    assert osc.c == 48.0 and osc.regime == "critically damped"

    def paper(t):
        OM = mpmath.sqrt(mpmath.mpf(k) / m)
        return (x0 + (v0 + x0 * OM) * t) * mpmath.exp(-OM * t)

    expected = paper_curve(paper, FIG52_T)
    r = free_response(osc, x0=x0, v0=v0, t=FIG52_T)
    for computed, exact in zip((r.x, r.v, r.a), expected, strict=True):
        assert normwise_error(computed, exact) <= TOLERANCE


@pytest.mark.parametrize("b, regime", [(288.0, "overdamped"), (10.0, "underdamped")])
def test_fig_5_2_two_exponential_curves(b, regime):
    """x = zl1 e^{λ1 t} − zl2 e^{λ2 t} with the paper's λ and zl (complex for c = 10)."""
    m, k, x0, v0 = 2.0, 288.0, 0.1, 0.0
    osc = Oscillator(m=m, c=b, k=k)
    assert osc.regime == regime
    with mpmath.workdps(DIGITS):
        OM = mpmath.sqrt(mpmath.mpf(k) / m)
        N = mpmath.mpf(b) / (2 * m)
        za = N**2 - OM**2
        lam1 = -N + mpmath.sqrt(za)
        lam2 = -N - mpmath.sqrt(za)
        zl1 = (v0 - lam2 * x0) / (lam1 - lam2)
        zl2 = (v0 - lam1 * x0) / (lam1 - lam2)

    def paper(t):
        return zl1 * mpmath.exp(lam1 * t) - zl2 * mpmath.exp(lam2 * t)

    with mpmath.workdps(DIGITS):  # the complex form is real, up to the working precision
        assert max(abs(mpmath.im(paper(mpmath.mpf(t)))) for t in FIG52_T) < mpmath.mpf(10) ** -50
    expected = paper_curve(paper, FIG52_T)
    r = free_response(osc, x0=x0, v0=v0, t=FIG52_T)
    for computed, exact in zip((r.x, r.v, r.a), expected, strict=True):
        assert normwise_error(computed, exact) <= TOLERANCE


# --- Fig. 6.1.2: m = 100, k = 1000, c = 25, x0 = 0.01, v0 = 0, 15 periods ----------------------


def test_fig_6_1_2_successive_peaks_shrink_by_the_log_decrement():
    """Peaks (v = 0, v' < 0) come every 2π/ωd and shrink by exactly e^{−δ}, δ = 2πζ/√(1 − ζ²).

    The paper's script overrides ζ with 0.0395 and writes e^{+ζωn t}, so its curve grows; the
    physical response decays, with ζ = c / 2√(km) = 25/√4e5 taken exactly here.
    """
    m, k, c, x0, v0 = 100.0, 1000.0, 25.0, 0.01, 0.0
    osc = Oscillator(m=m, c=c, k=k)
    with mpmath.workdps(DIGITS):
        zeta = mpmath.mpf(c) / (2 * mpmath.sqrt(mpmath.mpf(k) * m))
        delta = 2 * mpmath.pi * zeta / mpmath.sqrt(1 - zeta**2)
        omega_d = mpmath.sqrt(mpmath.mpf(k) / m) * mpmath.sqrt(1 - zeta**2)
        ratio, spacing = float(mpmath.exp(-delta)), float(2 * mpmath.pi / omega_d)
    assert round(float(zeta), 4) == 0.0395
    assert osc.log_decrement == pytest.approx(float(delta), rel=1e-14, abs=0)

    t = np.arange(0.0, 15.0 * 2.0 * math.pi / osc.omega_n, 0.01)  # the paper's time grid
    r = free_response(osc, x0=x0, v0=v0, t=t)

    def velocity(time: float) -> float:
        return float(free_response(osc, x0=x0, v0=v0, t=[time]).v[0])

    falling = np.flatnonzero((r.v[:-1] > 0.0) & (r.v[1:] <= 0.0))
    peak_times = np.array([brentq(velocity, t[i], t[i + 1], xtol=1e-15) for i in falling])
    peaks = free_response(osc, x0=x0, v0=v0, t=peak_times).x
    assert len(peaks) == 14  # the maximum at t = 0 is the first of 15
    peaks = np.concatenate(([x0], peaks))
    assert np.all(np.diff(peaks) < 0.0)
    assert_allclose(peaks[1:] / peaks[:-1], ratio, rtol=1e-12)
    assert_allclose(np.diff(np.concatenate(([0.0], peak_times))), spacing, rtol=1e-10)


def test_fig_6_1_2_curve_is_the_papers_formula_with_a_decaying_envelope():
    """x = e^{−ζωn t}(x0 cos ωd t + (v0 + ζωn x0)/ωd sin ωd t): the paper's line with −ζ."""
    m, k, c, x0, v0 = 100.0, 1000.0, 25.0, 0.01, 0.0
    osc = Oscillator(m=m, c=c, k=k)
    t = np.arange(0.0, 15.0 * 2.0 * math.pi / osc.omega_n, 0.01)[::37]
    with mpmath.workdps(DIGITS):
        wn = mpmath.sqrt(mpmath.mpf(k) / m)
        z = mpmath.mpf(c) / (2 * mpmath.sqrt(mpmath.mpf(k) * m))
        wd = wn * mpmath.sqrt(1 - z**2)

    def corrected(time):
        return mpmath.exp(-z * wn * time) * (
            x0 * mpmath.cos(wd * time) + ((v0 + z * wn * x0) / wd) * mpmath.sin(wd * time)
        )

    expected = paper_curve(corrected, t)
    r = free_response(osc, x0=x0, v0=v0, t=t)
    for computed, exact in zip((r.x, r.v, r.a), expected, strict=True):
        assert normwise_error(computed, exact) <= TOLERANCE
    assert np.max(np.abs(r.x[t > 14 * 2 * math.pi / osc.omega_n])) < 0.1 * x0  # e^{−14δ} ≈ 0.03


# --- Fig. 4.1.1: m = 2, k = 8, c = 1, x0 = 0.3, v0 = 0.5, t = 0:0.02:29.98 -----------------------


def paper_section_4_1_recurrence() -> tuple[np.ndarray, ...]:
    """The MATLAB script of section 4.1, line by line (1-based i → 0-based i − 1)."""
    m, k, c1 = 2.0, 8.0, 1.0
    wn = math.sqrt(k / m)
    u, udot, uddot, t = (np.zeros(1500) for _ in range(4))
    u[0], udot[0] = 0.3, 0.5
    uddot[0] = (-c1 * udot[0] - k * u[0]) / m
    cc = 2 * math.sqrt(k * m)
    rho = c1 / cc
    wd = wn * math.sqrt(1 - rho**2)
    wba = rho * wn
    rhoba = rho / math.sqrt(1 - rho**2)
    b1 = wd**2 - wba**2
    b2 = 2.0 * wba * wd
    dt = 0.02
    for i in range(2, 1501):
        t[i - 1] = (i - 1) * dt
        s = math.exp(-rho * wn * t[i - 1]) * math.sin(wd * t[i - 1])
        c = math.exp(-rho * wn * t[i - 1]) * math.cos(wd * t[i - 1])
        sdot = -wba * s + wd * c
        cdot = -wba * c - wd * s
        sddot = -b1 * s - b2 * c
        cddot = -b1 * c + b2 * s
        a1 = c + rhoba * s
        a2 = s / wd
        a3 = cdot + rhoba * sdot
        a4 = sdot / wd
        a5 = cddot + rhoba * sddot
        a6 = sddot / wd
        u[i - 1] = a1 * u[0] + a2 * udot[0]
        udot[i - 1] = a3 * u[0] + a4 * udot[0]
        uddot[i - 1] = a5 * u[0] + a6 * udot[0]
    return t, u, udot, uddot


def test_fig_4_1_1_matches_the_reference_and_the_papers_recurrence():
    t, u, udot, uddot = paper_section_4_1_recurrence()
    assert t[-1] == pytest.approx(29.98, abs=1e-12)
    osc = Oscillator(m=2.0, c=1.0, k=8.0)
    r = free_response(osc, x0=0.3, v0=0.5, t=t)
    exact = reference(System(m=2.0, c=1.0, k=8.0, x0=0.3, v0=0.5), tuple(t.tolist()))
    for q, paper in (("x", u), ("v", udot), ("a", uddot)):
        assert normwise_error(getattr(r, q), getattr(exact, q)) <= TOLERANCE, q
        assert normwise_error(getattr(r, q), paper) <= TOLERANCE, q
    assert r.a[0] == pytest.approx(
        -1.45, rel=1e-15, abs=0
    )  # the script's uddot(1) = (−c v0 − k x0)/m


# --- Fig. 7.1: m = 1, k = 1, ζ = 0.1 … 1.0, ω = logspace(−1, 1, 400) ---------------------------

FIG71_ZETAS = [i / 10 for i in range(1, 11)]  # the paper's zeta = 0.1:0.1:1
FIG71_OMEGA = np.logspace(-1, 1, 400)


@pytest.mark.parametrize("zeta", FIG71_ZETAS)
def test_fig_7_1_magnitude_and_phase_match_the_papers_transfer_function(zeta):
    """xfer = (1/m) / (s² + 2ζωn s + ωn²) at s = iω: |xfer| = |H|, angle(xfer) = −ψ."""
    m, k = 1.0, 1.0
    osc = Oscillator.from_zeta(m=m, k=k, zeta=zeta)
    with mpmath.workdps(DIGITS):
        wn = mpmath.sqrt(mpmath.mpf(k) / m)
        xfer = [
            (1 / mpmath.mpf(m)) / (s**2 + 2 * mpmath.mpf(zeta) * wn * s + wn**2)
            for s in (mpmath.mpc(0, w) for w in FIG71_OMEGA)
        ]
        magnitude = np.array([float(abs(value)) for value in xfer])
        phase = np.array([float(mpmath.arg(value)) for value in xfer])
    assert_allclose(np.abs(frequency_response(osc, FIG71_OMEGA)), magnitude, rtol=1e-14)
    assert_allclose(amplification(osc, FIG71_OMEGA), k * magnitude, rtol=1e-14)
    assert_allclose(-phase_lag(osc, FIG71_OMEGA), phase, rtol=1e-14, atol=1e-15)


@pytest.mark.parametrize("zeta", [z for z in FIG71_ZETAS if z < 1.0 / math.sqrt(2.0)])
def test_fig_7_1_resonance_peak(zeta):
    """k|H| peaks at β = √(1 − 2ζ²) with the value 1/(2ζ√(1 − ζ²)), derived by hand."""
    osc = Oscillator.from_zeta(m=1.0, k=1.0, zeta=zeta)
    beta_peak = math.sqrt(1.0 - 2.0 * zeta * zeta)
    assert amplification(osc, beta_peak) == pytest.approx(
        1.0 / (2.0 * zeta * math.sqrt(1.0 - zeta * zeta)), rel=1e-14, abs=0
    )
    found = minimize_scalar(
        lambda beta: -float(amplification(osc, beta)),
        bounds=(0.05, 1.0),
        method="bounded",
        options={"xatol": 1e-10},
    )
    assert found.x == pytest.approx(beta_peak, abs=1e-6)


@pytest.mark.parametrize("zeta", [z for z in FIG71_ZETAS if z >= 1.0 / math.sqrt(2.0)])
def test_fig_7_1_no_peak_at_or_above_one_over_root_two(zeta):
    """For ζ >= 1/√2, (1 − β²)² + (2ζβ)² = 1 + 2(2ζ² − 1)β² + β⁴ rises: k|H| falls from 1."""
    gain = amplification(Oscillator.from_zeta(m=1.0, k=1.0, zeta=zeta), FIG71_OMEGA)
    assert np.all(np.diff(gain) < 0.0) and gain[0] < 1.0
