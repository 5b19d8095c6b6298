"""Every chart has a text alternative: a caption right below it with numbers and units.

The pages are read from app.py's navigation, so a new page's charts are checked the day it is
added; the caption builders of :mod:`sdofweb.app.content.captions` are checked against values
derived by hand.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
from streamlit.testing.v1 import AppTest

from sdofweb import phenomena
from sdofweb.app import _mechanism as mechanism
from sdofweb.app.content import captions
from sdofweb.app.parameters import Config
from sdofweb.app.ui import shell
from sdofweb.energy import energy_balance
from sdofweb.oscillator import Oscillator

ROOT = Path(__file__).resolve().parents[2]
APP = ROOT / "app.py"
PAGES = [entry.path for entry in shell.PAGES]
#: A number followed by a unit of the app (degrees and per cent stick to the number).
NUMBER_WITH_UNIT = re.compile(
    r"\d(?:[.,]\d+)?(?:e[−-]?\d+)?(?:°|\s?%|\s(?:N·s/m|N·m/rad|N·m²|N/m|m/N|N/s|m/s|rad/s|1/s"
    r"|kg/m|kg|Hz|J|N|m|s)(?![\w/]))"
)
FORCED = {"P0": "1", "omega": "1.5"}
#: (page, sidebar URL values, page widgets to set) reaching every chart the app can draw.
CASES = [(page, {}, {}) for page in PAGES] + [
    ("pages/forced_vibration.py", FORCED, {}),
    ("pages/forced_vibration.py", {**FORCED, "c": "0"}, {}),
    ("pages/energy_phase.py", FORCED, {}),
    ("pages/any_excitation.py", {}, {"ex_kind": "square wave"}),
    ("pages/any_excitation.py", {}, {"ex_kind": "random"}),
]


def _elements(node):
    """The page's elements in the order they are drawn (columns and containers flattened)."""
    children = getattr(node, "children", None)
    if children is None:
        yield node
        return
    for key in sorted(children):
        yield from _elements(children[key])


def _run(page: str, query: dict[str, str], widgets: dict[str, str]) -> AppTest:
    key = (page, tuple(query.items()), tuple(widgets.items()))
    if key not in _RUNS:
        _RUNS[key] = _first_run(page, query, widgets)
    return _RUNS[key]


_RUNS: dict[tuple, AppTest] = {}  # one run per case, shared by the tests of this module


def _first_run(page: str, query: dict[str, str], widgets: dict[str, str]) -> AppTest:
    at = AppTest.from_file(str(APP), default_timeout=60)
    for name, value in query.items():
        at.query_params[name] = value
    at.run()
    at.switch_page(page).run()
    for key, value in widgets.items():
        at.selectbox(key=key).set_value(value).run()
    assert not at.exception, [e.value for e in at.exception]
    return at


@pytest.mark.parametrize(
    ("page", "query", "widgets"), CASES, ids=[f"{p}-{q}-{w}" for p, q, w in CASES]
)
def test_every_chart_is_followed_by_a_caption_with_numbers_and_units(page, query, widgets):
    at = _run(page, query, widgets)
    elements = list(_elements(at.main))
    charts = [i for i, element in enumerate(elements) if element.type == "plotly_chart"]
    assert len(charts) == len(at.get("plotly_chart"))
    for index in charts:
        following = elements[index + 1] if index + 1 < len(elements) else None
        assert following is not None and following.type == "caption", (page, index)
        assert NUMBER_WITH_UNIT.search(following.value), following.value


@pytest.mark.parametrize(
    ("page", "query", "widgets"), CASES, ids=[f"{p}-{q}-{w}" for p, q, w in CASES]
)
def test_every_log_axis_labels_its_ticks_in_full(page, query, widgets):
    """No log axis is left to Plotly's own ticks, whose minor labels read 0.5 as "5"."""
    for chart in _run(page, query, widgets).get("plotly_chart"):
        layout = json.loads(chart.proto.spec)["layout"]
        for name, axis in layout.items():
            if name.startswith(("xaxis", "yaxis")) and axis.get("type") == "log":
                powers = axis.get("exponentformat") == "power" and isinstance(
                    axis.get("dtick"), int
                )
                assert "tickvals" in axis or powers, (page, chart.proto.id, name)


def test_the_extra_cases_reach_the_charts_the_defaults_do_not():
    counts = {
        (page, tuple(widgets.values())): len(_run(page, query, widgets).get("plotly_chart"))
        for page, query, widgets in CASES[len(PAGES) :]
        if not query.get("c")
    }
    assert counts == {
        ("pages/forced_vibration.py", ()): 4,  # forced, lag, transmissibility, base motion
        ("pages/energy_phase.py", ()): 2,
        ("pages/any_excitation.py", ("square wave",)): 2,  # + harmonic by harmonic
        ("pages/any_excitation.py", ("random",)): 2,  # + spectra
    }


def test_the_unit_pattern_needs_a_unit():
    assert NUMBER_WITH_UNIT.search("E₀ = 0.61 J")
    assert NUMBER_WITH_UNIT.search("ψ = 23.2°")
    assert NUMBER_WITH_UNIT.search("c = 1 N·s/m (underdamped)")
    assert not NUMBER_WITH_UNIT.search("mode 3 of 5, ζ = 0.125")
    assert not NUMBER_WITH_UNIT.search("2 modes")


# Fig. 4.1.1: m = 2 kg, k = 8 N/m, c = 1 N·s/m, x0 = 0.3 m, v0 = 0.5 m/s. By hand: ωn = √(8/2) = 2,
# ζ = 1/(2√16) = 0.125, σ = c/2m = 0.25, ωd = √63/4, X = √(x0² + ((v0 + σx0)/ωd)²) = 0.41709.
FIG_411 = Config(m=2.0, k=8.0, c=1.0, x0=0.3, v0=0.5)


def test_time_caption_of_fig_4_1_1():
    text = captions.time_response(FIG_411)
    assert "m = 2 kg, k = 8 N/m, c = 1 N·s/m (underdamped)" in text
    assert "ωn = 2 rad/s, ζ = 0.125" in text
    assert "±0.4171 e^(−0.25t) m" in text


def test_time_caption_of_undamped_resonance_gives_the_growth_rate():
    # P0/(2 m ωn) = 1/(2·1·2) with m = 1 kg, k = 4 N/m.
    config = Config(m=1.0, k=4.0, c=0.0, x0=0.0, v0=0.0, P0=1.0, omega=2.0)
    assert "no steady state: the amplitude grows at P₀/(2mωn) = 0.25 m/s" in (
        captions.time_response(config)
    )


def test_time_caption_of_an_undamped_detuned_force_has_no_negative_zero_lag():
    config = Config(m=1.0, k=4.0, c=0.0, x0=0.0, v0=0.0, P0=3.0, omega=1.0)
    # X = P0/(k − mω²) = 3/3 = 1 m, in phase with the force; without damping no steady state.
    text = captions.time_response(config)
    assert "forced part x_p of amplitude 1 m lagging the force by 0°" in text
    assert "beside a free part that never dies out" in text and "steady" not in text
    damped = Config(m=1.0, k=4.0, c=0.4, x0=0.0, v0=0.0, P0=3.0, omega=2.0)
    # c ω = 0.8 N·s/m × 2 rad/s: X = P0/(cω) = 3.75 m at resonance, lagging by 90°.
    assert "steady amplitude 3.75 m lagging the force by 90°" in captions.time_response(damped)


def test_frequency_caption_of_fig_4_1_1_at_beta_three_quarters():
    # β = 0.75: k|H| = 1/√(0.4375² + 0.1875²) = 2.1009, ψ = atan(0.1875/0.4375) = 23.199°;
    # peak at β = √(1 − 2ζ²) = 0.98425 of height 1/(2ζ√(1 − ζ²)) = 4.0316.
    text = captions.frequency_response(FIG_411.oscillator, 1.5, (0.1, 1.0))
    assert "β = 0.75), k|H| = 2.101, ψ = 23.2°" in text
    assert "peak k|H| = 4.032 at β = 0.9843 (ω = 1.969 rad/s)" in text
    assert "ζ = 0.1…1 family" in text


def test_frequency_caption_without_a_peak_and_without_damping():
    heavy = Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.8)
    assert "peak none" in captions.frequency_response(heavy, 1.0, (0.1, 1.0))
    undamped = Oscillator(m=1.0, c=0.0, k=1.0)
    assert "k|H| = ∞" in captions.frequency_response(undamped, 1.0, (0.1, 1.0))


def test_regimes_caption_counts_the_zero_crossings():
    # ζ = 0.2, m = k = 1, x0 = 1, v0 = 0: x = X e^(−σt) cos(ωd t − φ), tan φ = σ/ωd, zero where
    # ωd t = φ + π/2 + jπ: t = 1.809, 5.015, 8.221 s in [0, 10] s; ζ ≥ 1 from rest never crosses.
    t = np.linspace(0.0, 10.0, 2001)
    curves = phenomena.damping_regimes(1.0, 1.0, x0=1.0, v0=0.0, t=t, zetas=(0.2, 1.0, 2.0))
    text = captions.damping_regimes(curves)
    assert "x₀ = 1 m, v₀ = 0 m/s" in text
    assert "ζ = 0.2 (underdamped) 3 times" in text
    assert "ζ = 1 (critically damped) never" in text
    assert "ζ = 2 (overdamped) never" in text


def test_roots_caption():
    assert "s = −0.25 ± 1.984i 1/s" in captions.roots(FIG_411.oscillator)
    # m = 1, c = 5, k = 4: s² + 5s + 4 = (s + 1)(s + 4).
    text = captions.roots(Oscillator(m=1.0, c=5.0, k=4.0))
    assert "s = −1 and −4 1/s" in text and "c = c_c = 4 N·s/m" in text


def test_decrement_caption_of_fig_4_1_1():
    t = np.linspace(0.0, 29.98, 1500)
    reading = phenomena.log_decrement_reading(FIG_411.oscillator, t=t, x0=0.3, v0=0.5)
    text = captions.decrement(reading)
    # δ = 2πζ/√(1 − ζ²) = 0.25π/√(63/64) = 0.79160 (the ratio of crests one ωd period apart).
    assert "δ = ln(x₁/x₂) = 0.7916" in text and "= 0.7916)" in text
    assert re.search(r"crests \d\.\d+ m and \d\.\d+ m", text)


def test_forced_caption_names_the_beat_period():
    osc = Oscillator(m=1.0, c=0.0, k=4.0)
    text = captions.forced(osc, P0=1.0, omega=1.8, beat_period=2.0 * math.pi / 0.2)
    assert "beat period 31.42 s" in text


def test_phase_lag_caption():
    # ψ = π/2 at ω = 2 rad/s: time lag ψ/ω = π/4 = 0.7854 s; two periods 4π/2 = 6.283 s.
    text = captions.phase_lag(0.5, math.pi / 2.0, 2.0)
    assert "4π/ω = 6.283 s" in text and "ψ/ω = 0.7854 s" in text and "ψ = 90°" in text


def test_transmissibility_caption_is_one_at_root_two():
    # m = 1 kg, k = 4 N/m, ζ = 0.3, ω = 2√2 rad/s, so β = √2: |X/Y| = 1 for every ζ, and
    # m X/(m0 e) = β²/|1 − β² + 2iζβ| = 2/|−1 + 0.6√2 i| = 2/√(1 + 0.72) = 1.52499.
    osc = Oscillator.from_zeta(m=1.0, k=4.0, zeta=0.3)
    text = captions.transmissibility_family((0.05, 1.0), osc, 2.0 * math.sqrt(2.0))
    assert "|X/Y| = 1," in text and "m X/(m₀ e) = 1.525" in text
    assert "from ω = 2.828 rad/s" in text


def test_energy_caption_of_fig_4_1_1():
    t = np.linspace(0.0, 29.98, 1500)
    balance = energy_balance(FIG_411.oscillator, t=t, x0=0.3, v0=0.5)
    text = captions.energy_balance(balance)
    # E0 = ½ k x0² + ½ m v0² = 0.36 + 0.25 J; after 7.5 decay times nearly all of it is dissipated.
    assert "E₀ = 0.61 J" in text and "dissipated 0.61 J by t = 29.98 s" in text
    assert "work done" not in text


def test_phase_portrait_caption_of_an_undamped_ellipse():
    # ωn = 2 rad/s, X = √(0.3² + (0.8/2)²) = 0.5 m, the velocity axis ωn X = 1 m/s.
    text = captions.phase_portrait(0.3, 0.8, Oscillator(m=1.0, c=0.0, k=4.0), forced=False)
    assert "a closed ellipse, ±0.5 m by ±1 m/s" in text
    assert "spiralling" in captions.phase_portrait(0.3, 0.8, FIG_411.oscillator, forced=False)


def test_animation_caption():
    animation = mechanism.animate(FIG_411.oscillator, x0=0.3, v0=0.5, duration=10.0)
    text = captions.animation(animation, 2.0)
    low, high = np.min(animation.curve.x), np.max(animation.curve.x)
    assert f"between −{-low:.4g} m and {high:.4g} m over 0 to 10 s" in text
    assert "ωn = 2 rad/s" in text and "played at real time" in text
    notes = captions.animation_notes(animation, 10.0)
    assert "ruler spans ±0.5 m" in notes and "click" in notes and "Only the first" not in notes
    fast = mechanism.animate(Oscillator(m=0.01, c=0.0, k=1e5), x0=0.1, v0=0.0, duration=1.0)
    assert "0.001× real time (slow motion)" in captions.animation(fast, fast.drawing.scale)
    assert "Only the first 0.03595 s of the 1 s" in captions.animation_notes(fast, 1.0)  # 719 steps
