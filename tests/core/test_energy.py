"""Energy balance and phase plane: checked against hand-derived energies and mpmath quadrature."""

import math

import mpmath
import numpy as np
import pytest
from numpy.testing import assert_allclose

import sdofweb as sw
from sdofweb.energy import energy_balance, motion, steady_amplitude_phase, steady_ellipse

# (name, m, c, k, x0, v0, P0, omega)
CASES = [
    ("free underdamped", 2.0, 1.0, 8.0, 0.3, 0.5, 0.0, 0.0),
    ("forced underdamped", 2.0, 1.0, 8.0, 0.3, 0.5, 10.0, 3.0),
    ("undamped free", 2.0, 0.0, 8.0, 0.3, 0.5, 0.0, 0.0),
    ("critical", 1.0, 2.0, 1.0, 0.1, 0.0, 0.0, 0.0),
    ("overdamped", 1.0, 10.0, 1.0, 0.1, 0.3, 0.0, 0.0),
    ("overdamped forced", 2.0, 288.0, 288.0, 0.1, 0.0, 50.0, 12.0),
    ("light resonance", 1.0, 0.1, 1.0, 0.0, 0.0, 1.0, 1.0),
    ("undamped resonance", 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0),
    ("beats", 1.0, 0.0, 1.0, 0.0, 0.0, 0.1, 0.9),
    ("Fig 6.1.2", 100.0, 25.0, 1000.0, 0.01, 0.0, 0.0, 0.0),
]


@pytest.mark.parametrize("duration", [30.0, 300.0])
@pytest.mark.parametrize(("name", "m", "c", "k", "x0", "v0", "P0", "omega"), CASES)
def test_residual_at_rounding_level(name, m, c, k, x0, v0, P0, omega, duration):
    osc = sw.Oscillator(m=m, c=c, k=k)
    balance = energy_balance(
        osc, t=np.linspace(0.0, duration, 2001), x0=x0, v0=v0, P0=P0, omega=omega
    )
    assert balance.scale > 0.0
    assert balance.relative_residual < 1e-12
    assert np.all(np.diff(balance.dissipated) >= 0.0)
    if c == 0.0:
        assert np.all(balance.dissipated == 0.0)


def test_coarse_samples_are_subdivided():
    # 6 samples over 100 s of a 2 rad/s oscillator: each gap spans ~6 periods.
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    coarse = np.linspace(0.0, 100.0, 6)
    fine = np.linspace(0.0, 100.0, 5001)
    kwargs = {"x0": 0.3, "v0": 0.5, "P0": 3.0, "omega": 1.7}
    a = energy_balance(osc, t=coarse, **kwargs)
    b = energy_balance(osc, t=fine, **kwargs)
    assert a.relative_residual < 1e-12
    assert_allclose(a.dissipated, b.dissipated[::1000], rtol=1e-12, atol=1e-15)
    assert_allclose(a.input_work, b.input_work[::1000], rtol=1e-12, atol=1e-15)


def test_dissipated_matches_mpmath_quadrature():
    # Independent: the underdamped velocity written from x = e^{-σt}(A cos ωd t + B sin ωd t),
    # integrated by mpmath to 30 digits.
    m, c, k, x0, v0 = 2.0, 1.0, 8.0, 0.3, 0.5
    mpmath.mp.dps = 30
    sigma = mpmath.mpf(c) / (2 * m)
    wd = mpmath.sqrt(mpmath.mpf(k) / m - sigma**2)
    A, B = mpmath.mpf(x0), (v0 + sigma * x0) / wd

    def velocity(tau):
        e = mpmath.exp(-sigma * tau)
        return e * (
            (-sigma * A + wd * B) * mpmath.cos(wd * tau)
            + (-sigma * B - wd * A) * mpmath.sin(wd * tau)
        )

    times = np.array([0.5, 3.0, 11.0, 29.0])
    balance = energy_balance(sw.Oscillator(m=m, c=c, k=k), t=times, x0=x0, v0=v0)
    expected = [float(mpmath.quad(lambda s: c * velocity(s) ** 2, [0, tt])) for tt in times]
    assert_allclose(balance.dissipated, expected, rtol=1e-13)


def test_critical_decay_dissipates_all_initial_energy():
    osc = sw.Oscillator(m=1.0, c=2.0, k=1.0)
    balance = energy_balance(osc, t=np.array([0.0, 80.0]), x0=0.1, v0=-0.2)
    # Hand: E0 = ½·1·0.04 + ½·1·0.01 = 0.025 J, all of it dissipated as t → ∞.
    assert balance.initial == pytest.approx(0.025, rel=1e-15, abs=0)
    assert balance.dissipated[-1] == pytest.approx(0.025, rel=1e-13, abs=0)


@pytest.mark.parametrize(
    ("m", "c", "k", "P0", "omega"), [(2.0, 1.0, 8.0, 10.0, 3.0), (1.0, 0.3, 4.0, 2.0, 2.0)]
)
def test_steady_cycle_dissipation_equals_input(m, c, k, P0, omega):
    # Start on the steady state: x(0) = −X sin ψ, v(0) = ωX cos ψ with the hand formulas
    # X = P0/√((k − mω²)² + (cω)²), tan ψ = cω/(k − mω²). Per cycle D = W = π c ω X².
    X = P0 / math.hypot(k - m * omega**2, c * omega)
    psi = math.atan2(c * omega, k - m * omega**2)
    period = 2.0 * math.pi / omega
    osc = sw.Oscillator(m=m, c=c, k=k)
    balance = energy_balance(
        osc,
        t=np.array([period, 3.0 * period]),
        x0=-X * math.sin(psi),
        v0=omega * X * math.cos(psi),
        P0=P0,
        omega=omega,
    )
    per_cycle = math.pi * c * omega * X**2
    assert_allclose(balance.dissipated, [per_cycle, 3.0 * per_cycle], rtol=1e-12)
    assert_allclose(balance.input_work, [per_cycle, 3.0 * per_cycle], rtol=1e-12)
    # Work per cycle also equals π P0 X sin ψ (hand: the in-quadrature part of the force).
    assert per_cycle == pytest.approx(math.pi * P0 * X * math.sin(psi), rel=1e-12, abs=0)


def test_steady_amplitude_phase_by_hand():
    # m = 2, c = 1, k = 8, ω = 3: k − mω² = −10, cω = 3.
    X, psi = steady_amplitude_phase(sw.Oscillator(m=2.0, c=1.0, k=8.0), P0=10.0, omega=3.0)
    assert X == pytest.approx(10.0 / math.sqrt(109.0), rel=1e-15, abs=0)
    assert psi == pytest.approx(math.pi - math.atan(0.3), rel=1e-15, abs=0)
    with pytest.raises(ValueError, match="omega"):
        steady_amplitude_phase(sw.Oscillator(m=1.0, c=0.0, k=1.0), P0=1.0, omega=1.0)


def test_steady_state_lies_on_the_ellipse():
    m, c, k, P0, omega = 2.0, 1.0, 8.0, 10.0, 3.0
    osc = sw.Oscillator(m=m, c=c, k=k)
    X = P0 / math.hypot(k - m * omega**2, c * omega)
    steady = sw.forced_response(osc, P0=P0, omega=omega, t=np.linspace(0.0, 10.0, 301)).steady
    assert_allclose((steady.x / X) ** 2 + (steady.v / (omega * X)) ** 2, 1.0, rtol=1e-13)
    x, v = steady_ellipse(osc, P0=P0, omega=omega)
    assert_allclose((x / X) ** 2 + (v / (omega * X)) ** 2, 1.0, rtol=1e-13)
    assert x.max() == pytest.approx(X, rel=1e-12, abs=0)
    assert v.max() == pytest.approx(omega * X, rel=1e-12, abs=0)


def test_motion_dispatches_free_and_forced():
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    t = np.linspace(0.0, 5.0, 11)
    assert not isinstance(motion(osc, t=t, x0=0.1, v0=0.0), sw.ForcedResponse)
    assert isinstance(motion(osc, t=t, x0=0.1, v0=0.0, P0=1.0, omega=1.0), sw.ForcedResponse)


def test_bad_input_names_the_parameter():
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    with pytest.raises(ValueError, match="non-decreasing"):
        energy_balance(osc, t=np.array([1.0, 0.5]), x0=0.1, v0=0.0)
    with pytest.raises(ValueError, match="x0"):
        energy_balance(osc, t=np.array([1.0]), x0=math.nan, v0=0.0)


def test_stiff_overdamped_needs_no_dense_grid():
    # Fast root −c/m ≈ −1e7 1/s: only the first microseconds are refined; all E0 is dissipated.
    osc = sw.Oscillator(m=0.01, c=1e5, k=1e5)
    balance = energy_balance(osc, t=np.linspace(0.0, 29.98, 2001), x0=0.3, v0=0.5)
    assert balance.relative_residual < 1e-12
    assert balance.dissipated[-1] == pytest.approx(
        0.5 * 0.01 * 0.25 + 0.5 * 1e5 * 0.09, rel=1e-6, abs=0
    )


def test_too_many_periods_is_refused():
    osc = sw.Oscillator(m=1.0, c=0.1, k=1.0)
    with pytest.raises(ValueError, match="periods"):
        energy_balance(osc, t=np.array([0.0, 1e4]), x0=0.1, v0=0.0, P0=1.0, omega=1e4)


def test_a_span_of_1e40_sub_intervals_is_refused_before_counting_them_in_int64():
    # ζ = 5e8, slow rate k/c = 1e12 1/s over 4.2e28 s: ceil(1e40 pieces) was cast to int64
    # (invalid value encountered in cast). The message counts rate × t / 2π = 6.73e39 (hand).
    osc = sw.Oscillator(m=1e-30, c=1.0, k=1e12)
    with pytest.raises(ValueError, match=r"t spans 6\.73e\+39 periods"):
        energy_balance(osc, t=np.array([4.22578395e28]), x0=1.0, v0=1.0)


def test_steady_phase_lag_below_undamped_resonance_is_plus_zero():
    """Regression: ψ was −0.0 (shown as "−0°") for c = 0 below resonance."""
    _, psi = steady_amplitude_phase(sw.Oscillator(m=1.0, c=0.0, k=4.0), P0=1.0, omega=1.0)
    assert psi == 0.0 and math.copysign(1.0, psi) == 1.0
