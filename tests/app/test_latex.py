"""The LaTeX equation and solution: the formula shown, evaluated, is the core's exact response."""

from __future__ import annotations

import dataclasses
import re

import mpmath as mp
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from sdofweb.app.content import latex
from sdofweb.app.parameters import PRESETS, Config
from sdofweb.response import forced_response, free_response


def evaluate(formula: str, t: np.ndarray) -> np.ndarray:
    """Evaluate the right-hand side of a numeric ``x(t) = ...`` LaTeX string at times ``t``."""
    expression = formula.removeprefix("x(t) = ")
    expression = re.sub(r"\\times10\^\{(-?\d+)\}", r"e\1", expression)
    expression = re.sub(r"e\^\{([^{}]*)\}", r"exp(\1)", expression)
    expression = expression.replace(r"\,", "*").replace(r"\cos", "*cos").replace(r"\sin", "*sin")
    expression = re.sub(r"\*+", "*", expression)
    expression = expression.replace("(*", "(").replace("+ *", "+ ").replace("- *", "- ")
    expression = expression.replace(")(", ")*(").lstrip("*")
    assert re.fullmatch(r"[0-9eE.+\-*() texpcosinh]*", expression), expression
    functions = {"exp": np.exp, "cos": np.cos, "sin": np.sin, "cosh": np.cosh, "sinh": np.sinh}
    return eval(expression, {**functions, "t": t})


def test_number_formatting():
    assert latex.number(0.3) == "0.3"
    assert latex.number(1.5e-5) == r"1.5\times10^{-5}"
    assert latex.number(123456.0) == r"1.235\times10^{5}"
    assert latex.number(-2.0) == "-2"


def test_equation_of_motion_of_the_default_and_a_forced_undamped_system():
    assert latex.equation_of_motion(Config()) == r"2\,\ddot{x} + 1\,\dot{x} + 8\,x = 0"
    beats = Config(m=1.0, k=1.0, c=0.0, P0=0.1, omega=0.9)
    assert latex.equation_of_motion(beats) == r"1\,\ddot{x} + 1\,x = 0.1\,\sin(0.9\,t)"


CASES = {
    "underdamped free": Config(),
    "undamped free": Config(c=0.0),
    "critical free": Config(m=2.0, k=288.0, c=48.0, x0=0.1, v0=0.0),
    "overdamped free": Config(m=2.0, k=288.0, c=288.0, x0=0.1, v0=0.0),
    "overdamped from a kick": Config(m=1.0, k=1.0, c=3.0, x0=0.0, v0=1.0),
    "forced underdamped": Config(P0=2.0, omega=3.0),
    "forced critical": Config(m=1.0, k=1.0, c=2.0, P0=1.0, omega=0.5),
    "forced overdamped": Config(m=1.0, k=1.0, c=5.0, x0=0.2, P0=1.0, omega=2.0),
    "beats": Config(m=1.0, k=1.0, c=0.0, x0=0.0, v0=0.0, P0=0.1, omega=0.9),
    "undamped resonance": Config(m=1.0, k=1.0, c=0.0, x0=0.1, v0=0.2, P0=0.1, omega=1.0),
    "tiny numbers": Config(m=0.01, k=0.02, c=0.001, x0=1e-3, v0=0.0),
}


@pytest.mark.parametrize("config", CASES.values(), ids=CASES.keys())
def test_the_numeric_solution_is_the_exact_response_to_display_precision(config):
    osc = config.oscillator
    t = np.linspace(0.0, 2.0 * osc.period_n, 400)
    if config.forced:
        exact = forced_response(
            osc, P0=config.P0, omega=config.omega, t=t, x0=config.x0, v0=config.v0
        ).x
    else:
        exact = free_response(osc, x0=config.x0, v0=config.v0, t=t).x
    general, numeric = latex.solution(config)
    assert general.startswith("x(t) = ") and numeric.startswith("x(t) = ")
    shown = evaluate(numeric, t)
    # 4 significant digits per coefficient: a few parts in 1e4 of the motion's size.
    np.testing.assert_allclose(shown, exact, rtol=0, atol=3e-3 * np.max(np.abs(exact)))


@pytest.mark.parametrize(
    ("config", "form"),
    [
        (Config(), r"X e^{-\sigma t}\cos(\omega_d t - \varphi)"),
        (Config(c=0.0), r"X\cos(\omega_n t - \varphi)"),
        (CASES["critical free"], r"(A + B t)\,e^{-\omega_n t}"),
        (CASES["overdamped free"], r"C_1 e^{s_1 t} + C_2 e^{s_2 t}"),
        (CASES["undamped resonance"], r"\frac{P_0 t}{2 m \omega}\cos(\omega t)"),
    ],
)
def test_general_form_names_the_regime(config, form):
    assert form in latex.solution(config)[0]


def test_paper_fig_4_1_1_amplitude_and_decay_are_shown():
    # X = sqrt(x0² + ((v0 + σ x0)/ωd)²) with σ = 0.25, ωd = sqrt(4 - 1/16), worked by hand.
    amplitude = np.hypot(0.3, (0.5 + 0.25 * 0.3) / np.sqrt(4.0 - 1.0 / 16.0))
    numeric = latex.solution(Config())[1]
    assert numeric.startswith(f"x(t) = {amplitude:.4g}\\,e^{{-0.25\\,t}}\\cos(1.984\\,t")


@pytest.mark.parametrize("preset", PRESETS, ids=lambda p: p.key)
def test_every_preset_renders_without_html(preset):
    for text in (latex.equation_of_motion(preset.config), *latex.solution(preset.config)):
        assert "<" not in text and "nan" not in text and "inf" not in text


def test_a_system_left_at_rest_stays_at_zero():
    config = dataclasses.replace(Config(), x0=0.0, v0=0.0)
    assert latex.solution(config)[1] == "x(t) = 0"
    critical = dataclasses.replace(CASES["critical free"], x0=0.0)
    assert latex.solution(critical)[1] == "x(t) = 0"
    forced = dataclasses.replace(config, P0=1.0, omega=2.0, c=0.0)
    # At rest and driven at resonance: x = (P0/2k)(sin 2t − 2t cos 2t), by hand, P0/2k = 1/16.
    assert latex.solution(forced)[1] == r"x(t) = 0.0625\,\cos(2\,t - 1.571) - 0.125\,t\cos(2\,t)"


def _exact_mp(config: Config, t: np.ndarray) -> tuple[np.ndarray, float]:
    """x(t) in m from mpmath at 40 digits, straight from m, c, k, x0, v0, P0 and ω, and v(0)."""
    mp.mp.dps = 40
    osc = config.oscillator
    m, c, k = mp.mpf(osc.m), mp.mpf(osc.c), mp.mpf(osc.k)
    sigma = c / (2 * m)
    omega_d = mp.sqrt(mp.mpc(k / m - sigma**2))  # imaginary when overdamped
    x0, v0 = mp.mpf(config.x0), mp.mpf(config.v0)
    P0, w = mp.mpf(config.P0), mp.mpf(config.omega)
    H = 1 / (k - m * w**2 + 1j * c * w) if config.forced else mp.mpc(0)

    def particular(time):
        return mp.im(P0 * H * mp.exp(1j * w * time))

    xs, vs = x0 - particular(0), v0 - mp.im(P0 * H * 1j * w)

    def shape(time):  # sin(ωd t)/ωd, t when ωd = 0
        return time if omega_d == 0 else mp.sin(omega_d * time) / omega_d

    def x(time):
        time = mp.mpf(time)
        inside = xs * mp.cos(omega_d * time) + (vs + sigma * xs) * shape(time)
        return float(mp.re(mp.exp(-sigma * time) * inside) + particular(time))

    return np.array([x(time) for time in t]), float(v0)


#: A few parts in 1e4 of the motion's size: what numbers rounded to 4 significant digits
#: (5e-4 of themselves at most) give when the printed form is well conditioned.
PRINTED_PRECISION = 2e-3

NEAR_CRITICAL = [
    Config(m=1.0, k=1.0, damping_mode="zeta", zeta=zeta, x0=x0, v0=v0, P0=P0, omega=0.5)
    for zeta in (1.0 - 1e-9, 1.0 + 1e-9, 1.0 - 1e-6, 1.0 + 1e-6, 0.99, 1.0, 1.01)
    for x0, v0, P0 in ((0.3, 0.5, 0.0), (0.3, -0.3, 0.0), (0.0, 1.0, 0.0), (0.3, 0.5, 1.0))
]


@pytest.mark.parametrize(
    "config", NEAR_CRITICAL, ids=lambda c: f"zeta={c.zeta!r},x0={c.x0},v0={c.v0},P0={c.P0}"
)
def test_the_printed_solution_near_critical_damping_is_the_motion(config):
    """Evaluated as printed, x(t) starts at x0 with v0 and follows the motion (mpmath) on the
    chart's times to 4 significant digits' worth: at ζ = 1 − 1e-9 the amplitude-phase form
    printed 1.789e4 e^{−t} cos(4.472e-5 t − 1.571), x(0) = −3.6 m for x0 = 0.3 m; at
    ζ = 1 + 1e-9, 8944 e^{−t} − 8944 e^{−t}, zero."""
    numeric = latex.solution(config)[1]
    t = np.unique(np.concatenate([config.times()[::20], np.linspace(0.0, 20.0, 201)]))
    exact, v0 = _exact_mp(config, t)
    size = np.max(np.abs(exact))
    shown = evaluate(numeric, t)
    step = 1e-20  # complex step: v(0) = Im x(i h) / h, exact to rounding
    shown_v0 = float(np.imag(evaluate(numeric, np.array([1j * step]))[0])) / step
    tolerance = PRINTED_PRECISION * size
    assert abs(shown[0] - config.x0) <= tolerance, numeric
    speed = max(abs(v0), size * config.oscillator.omega_n)
    assert abs(shown_v0 - v0) <= PRINTED_PRECISION * speed, numeric
    np.testing.assert_allclose(shown, exact, rtol=0, atol=tolerance, err_msg=numeric)


@settings(max_examples=150, deadline=None)
@given(
    side=st.sampled_from([-1.0, 1.0]),
    exponent=st.floats(min_value=-13.0, max_value=-0.5),
    x0=st.floats(min_value=-1.0, max_value=1.0),
    v0=st.floats(min_value=-10.0, max_value=10.0),
    k=st.sampled_from([0.01, 1.0, 288.0, 1e5]),
)
def test_the_printed_free_motion_near_critical_damping_follows_the_core(side, exponent, x0, v0, k):
    """ζ = 1 ± 10^e, any start: the printed numbers, evaluated, stay on the core's exact
    response (checked against mpmath in tests/test_response*.py) over the chart's times."""
    assume(abs(x0) > 1e-6 or abs(v0) > 1e-6)
    config = Config(m=1.0, k=k, damping_mode="zeta", zeta=1.0 + side * 10.0**exponent, x0=x0, v0=v0)
    t = config.times()
    exact = free_response(config.oscillator, x0=x0, v0=v0, t=t).x
    shown = evaluate(latex.solution(config)[1], t)
    np.testing.assert_allclose(shown, exact, rtol=0, atol=PRINTED_PRECISION * np.max(np.abs(exact)))
