"""Sentences the pages teach, where they hold only for some configurations: each is measured on
the core's exact motion (zero crossings, extrema, quadrature), and the sentence is pinned to say
when it holds."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid
from streamlit.testing.v1 import AppTest

from sdofweb import elements
from sdofweb.app import parameters
from sdofweb.app.content import captions, guide
from sdofweb.excitation.discretisation import excitation_response
from sdofweb.excitation.forcing import step_force
from sdofweb.frequency import amplification_peak, frequency_response, phase_lag
from sdofweb.oscillator import Oscillator
from sdofweb.response import forced_response, free_response

ROOT = Path(__file__).resolve().parents[2]
APP = str(ROOT / "app.py")


def _upward_zeros(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Times in s where ``y`` crosses zero upwards, by linear interpolation on a fine grid."""
    i = np.flatnonzero((y[:-1] < 0.0) & (y[1:] >= 0.0))
    return t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])


@pytest.mark.parametrize("zeta", [0.0, 0.125, 0.5])
def test_velocity_leads_displacement_by_a_quarter_period_only_without_damping(zeta):
    """x = X e^(−σt) cos(ωd t − φ) has its zeros where the cosine has; v's come earlier by
    90° + arcsin ζ of ωd t (97.18° on the default page, ζ = 0.125), measured here."""
    osc = Oscillator.from_zeta(m=2.0, k=8.0, zeta=zeta)
    omega_d = osc.omega_d
    t = np.linspace(0.0, 3.0 * 2.0 * math.pi / omega_d, 300_001)
    motion = free_response(osc, x0=0.3, v0=0.5, t=t)
    x_zero = _upward_zeros(t, motion.x)[1]
    v_zeros = _upward_zeros(t, motion.v)
    v_zero = v_zeros[v_zeros < x_zero][-1]
    lead = math.degrees(omega_d * (x_zero - v_zero))
    assert lead == pytest.approx(90.0 + math.degrees(math.asin(zeta)), abs=1e-3)
    notice = guide.NOTICES["time_response"][1]
    assert "without damping, velocity leads displacement by a quarter period" in notice
    assert "90° + arcsin ζ (97.2° at ζ = 0.125)" in notice


@pytest.mark.parametrize("zeta", [0.0, 0.125])
def test_the_mass_is_fastest_at_equilibrium_only_without_damping(zeta):
    """Released from x₀ > 0 at rest, the mass is fastest where a = 0, kx = −cv: at x = 0 without
    damping, still on the start's side (x > 0) with it."""
    osc = Oscillator.from_zeta(m=2.0, k=8.0, zeta=zeta)
    period = 2.0 * math.pi / osc.omega_d
    t = np.linspace(0.0, 0.5 * period, 200_001)  # the first swing, from x₀ to the far side
    motion = free_response(osc, x0=0.3, v0=0.0, t=t)
    fastest = int(np.argmax(np.abs(motion.v)))
    x_then = motion.x[fastest]
    if zeta == 0.0:
        assert abs(x_then) < 1e-5
    else:
        assert x_then > 1e-3  # not yet at equilibrium
        assert osc.k * x_then == pytest.approx(-osc.c * motion.v[fastest], rel=1e-3, abs=0.0)
    notice = guide.NOTICES["animation"][0]
    assert "undamped, the mass is fastest at equilibrium" in notice
    assert "damped, just before it" in notice


def test_kinetic_plus_potential_falls_by_the_dissipated_energy_only_without_force():
    """KE + PE + ∫cv² dt stays E0 in free motion; a force adds its work ∫Pv dt (quadrature here)."""
    osc = Oscillator(m=2.0, c=1.0, k=8.0)
    t = np.linspace(0.0, 20.0, 400_001)
    for P0, omega in ((0.0, 0.0), (1.0, 1.3)):
        motion = forced_response(osc, x0=0.3, v0=0.5, P0=P0, omega=omega, t=t)
        mechanical = 0.5 * osc.m * motion.v**2 + 0.5 * osc.k * motion.x**2
        dissipated = cumulative_trapezoid(osc.c * motion.v**2, t, initial=0.0)
        work = cumulative_trapezoid(P0 * np.sin(omega * t) * motion.v, t, initial=0.0)
        start = 0.5 * osc.m * 0.5**2 + 0.5 * osc.k * 0.3**2
        gap = np.abs(mechanical + dissipated - start).max()
        if P0:
            assert gap > 0.1 and np.abs(mechanical + dissipated - work - start).max() < 1e-6
        else:
            assert gap < 1e-6
    notice = guide.NOTICES["energy_phase"][0]
    assert "with damping and no force acting, their sum falls by exactly the energy" in notice


def test_critical_damping_returns_without_overshoot_only_from_rest():
    """ζ = 1 from x₀ = 0.1 m: at rest it never crosses zero; thrown back at v₀ = −1 m/s it does."""
    osc = Oscillator.from_zeta(m=1.0, k=1.0, zeta=1.0)
    t = np.linspace(0.0, 20.0, 20_001)
    assert free_response(osc, x0=0.1, v0=0.0, t=t).x.min() > 0.0
    assert free_response(osc, x0=0.1, v0=-1.0, t=t).x.min() < -0.01
    assert "released from rest" in parameters.PRESETS_BY_KEY["critical-damping"].note
    [regimes] = [step.text for step in guide.STEPS if step.title == "The three damping regimes"]
    assert "at c = c_c, released from rest, it returns fastest without overshoot" in regimes
    assert guide.NOTICES["damping_regimes"][0].startswith("Released from rest, the critically")


@pytest.mark.parametrize("zeta", [0.05, 0.3, 0.6])
def test_q_is_the_amplification_at_resonance_and_the_peak_lies_below(zeta):
    osc = Oscillator.from_zeta(m=1.0, k=4.0, zeta=zeta)
    at_resonance = osc.k * abs(complex(frequency_response(osc, osc.omega_n)))
    assert at_resonance == pytest.approx(1.0 / (2.0 * zeta), rel=1e-12, abs=0.0)
    omega_peak, height = amplification_peak(osc)
    assert omega_peak == pytest.approx(osc.omega_n * math.sqrt(1 - 2 * zeta**2), rel=1e-9, abs=0)
    assert height == pytest.approx(1 / (2 * zeta * math.sqrt(1 - zeta**2)), rel=1e-9, abs=0)
    q = guide.GLOSSARY_BY_NAME["Q"].meaning
    assert "the amplification at resonance, β = 1" in q and "1/(2ζ√(1 − ζ²))" in q


def test_the_phase_lag_is_minus_arg_h_a_convention_not_an_error():
    osc = Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.1)
    omega = np.linspace(0.1, 3.0, 30)
    np.testing.assert_allclose(
        phase_lag(osc, omega), -np.angle(frequency_response(osc, omega)), rtol=1e-12, atol=0.0
    )
    text = parameters.PRESETS_BY_KEY["fig-7.1"].paper_error
    assert "not an error" in text and "ψ = −arg H" in text and "'magnitude'" in text


def test_all_transient_is_said_only_where_the_free_motion_dies_out():
    damped = captions.no_force_parts(Oscillator(m=2.0, c=1.0, k=8.0))
    undamped = captions.no_force_parts(Oscillator(m=2.0, c=0.0, k=8.0))
    assert "all transient" in damped
    assert "transient part" not in undamped and "all transient" not in undamped
    assert "never dies out" in undamped
    for c, says in (("0", "never dies out"), ("1", "all transient")):
        at = AppTest.from_file(APP, default_timeout=60)
        query = {"m": "2", "k": "8", "c": c, "x0": "0.3", "v0": "0", "parts": "1"}
        for name, value in query.items():
            at.query_params[name] = value
        at.run()
        at.switch_page(str(ROOT / "pages" / "time_response.py")).run()
        assert not at.exception
        notes = [caption.value for caption in at.caption if caption.value.startswith("No force")]
        assert len(notes) == 1 and says in notes[0], notes


def test_the_hung_mass_label_gives_the_gravity_the_code_uses():
    at = AppTest.from_file(APP, default_timeout=60).run()
    at.switch_page(str(ROOT / "pages" / "animation.py")).run()
    assert not at.exception
    at.toggle(key="hung").set_value(True).run()
    [choices] = [control.options for control in at.get("button_group")]  # the body's gravity
    assert f"Earth {elements.STANDARD_GRAVITY:g} m/s²" in choices
    assert not any("9.81 " in choice for choice in choices)


@pytest.mark.parametrize("zeta", [0.0, 0.1])
def test_after_a_step_the_mass_rings_at_omega_d_about_p_over_k(zeta):
    """Under a step P the response x − P/k crosses zero upwards every 2π/ωd (ωn undamped), measured
    on the exact sampled response; the notice names ωd and the new rest position P/k."""
    osc = Oscillator.from_zeta(m=1.0, k=4.0, zeta=zeta)
    t = np.linspace(0.0, 20.0, 40_001)
    P = 2.0
    response = excitation_response(osc, step_force(t, amplitude=P))
    zeros = _upward_zeros(t, response.x - P / osc.k)
    assert np.diff(zeros) == pytest.approx(2.0 * math.pi / osc.omega_d, rel=1e-5, abs=0.0)
    if zeta:  # the damped frequency, not ωn = 2 rad/s
        assert abs(2.0 * math.pi / np.diff(zeros).mean() - osc.omega_n) > 1e-3
    notice = guide.NOTICES["any_excitation"][0]
    assert "about its new rest position (P/k under a step" in notice
    assert "at ωd = ωn√(1 − ζ²) when underdamped, at ωn without damping" in notice
