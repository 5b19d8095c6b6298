"""The model pages under AppTest: defaults, presets, extreme inputs, numbers against hand values."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose
from plotly_spec import decode, figure, trace_xy
from streamlit.testing.v1 import AppTest

import sdofweb as sw
from sdofweb import excitation as ex
from sdofweb.app.parameters import PRESETS, QUANTITIES

ROOT = Path(__file__).resolve().parents[2]
ENTRY = str(ROOT / "app.py")
PAGES = ("stiffness_elements", "dry_friction", "hysteretic_damping", "any_excitation")
G = 9.80665


def start(page: str) -> AppTest:
    at = AppTest.from_file(ENTRY, default_timeout=30).run()
    at.switch_page(str(ROOT / "pages" / f"{page}.py")).run()
    healthy(at)
    return at


def healthy(at: AppTest) -> None:
    assert not at.exception, [e.value for e in at.exception]
    assert not at.error


def charts(at: AppTest) -> dict[str, dict]:
    return {c.proto.id.split("-")[-1]: figure(c.proto.spec) for c in at.get("plotly_chart")}


def metrics(at: AppTest) -> dict[str, str]:
    return {m.label: m.value for m in at.metric}


def text(at: AppTest) -> str:
    kinds = ("markdown", "caption", "warning", "info")
    return "\n".join(str(e.value) for kind in kinds for e in getattr(at, kind))


def number(value: str) -> float:
    return float(value.split()[0].replace("°", ""))


@pytest.mark.parametrize("page_name", PAGES)
def test_runs_on_every_preset_and_at_the_sidebar_extremes(page_name):
    at = start(page_name)
    for preset in PRESETS:
        at.selectbox(key="preset").set_value(preset.key).run()
        healthy(at)
    extremes = (
        {"m": 1000.0, "k": 0.01, "c": 0.0},
        {"m": 0.01, "k": 100_000.0, "c": 100_000.0},
        {"x0": 0.0, "v0": 0.0, "P0": 100_000.0, "omega": 10_000.0, "duration": 0.01},
        {name: quantity.maximum for name, quantity in QUANTITIES.items() if name != "zeta"},
    )
    for values in extremes:
        for name, value in values.items():
            at.session_state[name] = value
        at.run()
        healthy(at)


# Stiffness elements ------------------------------------------------------------------------------


def test_default_cantilever_by_hand_and_the_button_loads_the_sidebar_once():
    at = start("stiffness_elements")
    shown = metrics(at)
    # Steel bar 20 × 5 × 300 mm, E = 207 GPa: I = 20·5³/12 mm⁴, k = 3EI/l³ = 14375/3 N/m.
    assert number(shown["area A"]) == 100.0
    assert_allclose(number(shown["second moment I"]), 2500 / 12, rtol=3e-4)  # 4 digits
    assert_allclose(number(shown["stiffness k = 3EI/l³"]), 14375 / 3, rtol=1e-4)
    assert number(shown["own mass"]) == 0.234  # 7800 kg/m³ × 1e-4 m² × 0.3 m
    delta = 2.0 * G / (14375 / 3)
    assert f"{delta * 1e3:.5g} mm" in text(at)
    assert f"{math.sqrt(G / delta):.5g} rad/s" in text(at)
    model_mass = 2.0 + 33 / 140 * 0.234
    at.button(key="el_send").click().run()
    healthy(at)
    assert_allclose(at.session_state["m"], model_mass, rtol=1e-14)
    assert_allclose(at.session_state["k"], 14375 / 3, rtol=1e-14)
    at.button(key="el_send").click().run()  # the element's share is not added twice
    assert_allclose(at.session_state["m"], model_mass, rtol=1e-14)
    assert "M = 2 kg" in text(at)


@pytest.mark.parametrize(
    ("element", "formula", "expected"),
    [  # hand values for the default geometries (steel)
        ("axial rod", "k = EA/l", 207e9 * 1e-4 / 0.3),
        ("simply supported, load at mid-span", "k = 48EI/l³", 16 * 14375 / 3),
        ("fixed-fixed, load at mid-span", "k = 192EI/l³", 64 * 14375 / 3),
        ("helical coil spring", "k = Gd⁴/(8D³n)", 1982.5),  # 79.3e9·(2e-3)⁴/(8·(20e-3)³·10)
    ],
)
def test_other_elements_by_hand(element, formula, expected):
    at = start("stiffness_elements")
    at.selectbox(key="el_element").set_value(element).run()
    healthy(at)
    assert_allclose(number(metrics(at)[f"stiffness {formula}"]), expected, rtol=1e-4)


def test_torsional_shaft_sends_its_stiffness_and_inertia():
    at = start("stiffness_elements")
    at.selectbox(key="el_element").set_value("torsional shaft").run()
    healthy(at)
    # Solid steel shaft d = 10 mm, l = 300 mm: k_t = G π d⁴/(32 l), ρJl, a third of it moving.
    polar = math.pi * 0.01**4 / 32
    k_t = 79.3e9 * polar / 0.3
    assert_allclose(number(metrics(at)["stiffness k_t = GJ/l"]), k_t, rtol=1e-4)
    at.button(key="el_send").click().run()
    assert_allclose(at.session_state["k"], k_t, rtol=1e-12)
    assert_allclose(at.session_state["m"], 2.0 + 7800 * polar * 0.3 / 3, rtol=1e-12)


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        ({"el_shape": "tube", "el_D": 10.0, "el_di": 12.0}, "inner_diameter"),
        ({"el_length": 0.0}, "length"),
        ({"el_material": "custom", "el_E": 0.0}, "youngs_modulus"),
        ({"el_element": "helical coil spring", "el_coil": 1.0}, "coil_diameter"),
        # 1e-200 m is below the stated range (lengths >= 1e-30 m): refused by name.
        ({"el_b": 1e6, "el_h": 1e6, "el_length": 1e-200}, "length must be >= 1e-30"),
    ],
)
def test_impossible_elements_warn(settings, message):
    at = start("stiffness_elements")
    for key, value in settings.items():
        at.session_state[key] = value
    at.run()
    healthy(at)
    assert any(message in w.value for w in at.warning)
    assert "Series" in text(at)  # the springs still work


def test_springs_by_hand_and_garbage_in_the_list_only_warns():
    at = start("stiffness_elements")
    assert "k = 1000 N/m" in text(at) and "11000 N/m" in text(at)  # 1/(1/2000+1/3000+1/6000)
    bars = charts(at)["springs_chart"]["data"]
    assert_allclose([decode(b["y"])[0] for b in bars[1:]], [1000.0, 11000.0])
    edits = [
        ({"0": {"k (N/m)": None}}, [{"k (N/m)": 1.0e3}], "k = 666.67 N/m"),  # empty row skipped
        ({"0": {"k (N/m)": -5.0}}, [], "must be > 0"),
        ({}, [{"k (N/m)": "abc"}], None),
        ({"0": {"k (N/m)": 0.0}, "1": {"k (N/m)": math.inf}}, [], "must be"),
    ]
    for edited, added, expected in edits:
        at.session_state["el_springs"] = {
            "edited_rows": edited,
            "added_rows": added,
            "deleted_rows": [],
        }
        at.run()
        healthy(at)
        if expected:
            assert expected in text(at)
    at.session_state["el_springs"] = {
        "edited_rows": {},
        "added_rows": [],
        "deleted_rows": [0, 1, 2],
    }
    at.run()
    healthy(at)
    assert any("at least one" in w.value for w in at.warning)


# Dry friction ------------------------------------------------------------------------------------


def test_friction_rest_and_stops_by_hand():
    at = start("dry_friction")
    # m = 2, k = 8, F = F_s = 0.2 N, x0 = 0.3, v0 = 0.5: centre −F/k = −0.025 m while v > 0,
    # amplitude √(0.325² + 0.25²) about it; each half cycle then loses 2F/k = 0.05 m.
    first = -0.025 + math.hypot(0.325, 0.25)
    turning = [first - 0.05 * j for j in range(8)]  # |x| at the 8 stops that slide on
    final = -(0.025 - (turning[-1] - 0.025))  # from −0.03503 m: slides back, stops at −0.01497
    first_time = math.atan(0.5 / (2 * 0.325)) / 2
    assert f"x = {final:.5g} m" in text(at)
    assert f"t = {first_time + 8 * math.pi / 2:.5g} s" in text(at)
    stops = charts(at)["friction_chart"]["data"][1]
    assert_allclose(np.abs(decode(stops["y"])), [*turning, abs(final)], rtol=1e-12)
    assert_allclose(decode(stops["x"])[0], first_time, rtol=1e-12)
    c_eq = 4 * 0.2 / (math.pi * 2.0 * first)  # 4F/(π ωn X0) from the first stop
    assert f"{c_eq:.4g} N·s/m" in text(at)
    decay = charts(at)["decay_chart"]["data"][0]
    assert_allclose(decode(decay["y"])[:4], [first - 0.1 * n for n in range(4)], rtol=1e-12)


def test_friction_that_stops_at_zero_says_so():
    at = start("dry_friction")
    at.session_state["v0"] = 0.0
    at.run()
    healthy(at)
    # From x0 = 0.3 m at rest each half cycle of π/ωn = π/2 s takes 2F/k = 0.05 m off: stops at
    # −0.25, 0.2, −0.15, 0.1, −0.05 and 0 m, at rest after 6 · π/2 = 9.4248 s (float64: −5.6e-17 m).
    assert "x = 0 m** (to rounding)" in text(at)
    assert f"t = {3 * math.pi:.5g} s" in text(at)
    assert "not at x = 0" not in text(at)


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        ({"fr_F": 0.0}, "friction must be > 0"),
        ({"fr_Fs": 0.1}, "static_friction must be >="),
        ({"fr_F": 1e-6, "fr_Fs": 1e-6}, "tiny"),
        ({"fr_F": 1e6, "fr_Fs": 1e6}, "does not swing from a stop"),
        ({"fr_c": True, "c": 100.0}, "creeps"),
        ({"x0": 0.0, "v0": 0.0}, "never moves"),
    ],
)
def test_friction_extremes_are_explained(settings, message):
    at = start("dry_friction")
    for key, value in settings.items():
        at.session_state[key] = value
    at.run()
    healthy(at)
    assert message in text(at)


# Hysteretic damping ------------------------------------------------------------------------------


def test_hysteretic_numbers_by_hand():
    at = start("hysteretic_damping")
    shown = metrics(at)
    # η = 0.5, k = 8, m = 2, ω = 1.5, P0 = 1 N: c_eq = ηk/ω, H = 1/(8 − 4.5 + 4i).
    assert_allclose(number(shown["c_eq = ηk/ω"]), 0.5 * 8 / 1.5, rtol=1e-3)
    amplitude = 1 / abs(3.5 + 4j)
    assert_allclose(number(shown["amplitude X = P₀|H|"]), amplitude, rtol=1e-3)
    assert_allclose(number(shown["phase lag ψ"]), math.degrees(math.atan2(4, 3.5)), rtol=1e-3)
    assert f"{math.pi * 0.5 * 8 * amplitude**2:.4g} J" in text(at)
    frequency = charts(at)["hysteretic_chart"]["data"]
    omega, structural = trace_xy(frequency[0])
    assert_allclose(structural[omega == 2.0], [2.0], rtol=1e-12)  # k|H(ωn)| = 1/η
    _, viscous = trace_xy(frequency[1])  # same peak: c = η√(km) = 2, so k|H(ωn)| = k/(cωn) = 2
    assert_allclose(viscous[omega == 2.0], [2.0], rtol=1e-12)
    x, force = trace_xy(charts(at)["loop_chart"]["data"][0])
    shoelace = 0.5 * abs(np.dot(x[:-1], force[1:]) - np.dot(x[1:], force[:-1]))
    assert_allclose(shoelace, math.pi * 0.5 * 8 * amplitude**2, rtol=1e-4)


def test_hysteretic_beside_the_sidebar_damping_and_at_its_limits():
    at = start("hysteretic_damping")
    at.radio(key="hy_match").set_value(at.radio(key="hy_match").options[1]).run()
    healthy(at)
    omega, viscous = trace_xy(charts(at)["hysteretic_chart"]["data"][1])
    expected = sw.amplification(sw.Oscillator(m=2.0, c=1.0, k=8.0), omega)
    assert_allclose(viscous, expected, rtol=1e-12)
    for settings, message in (
        ({"hy_eta": 0.0, "omega": 2.0}, "No steady state"),
        ({"omega": 0.0}, "forcing frequency ω > 0"),
        ({"hy_eta": 10.0, "omega": 2.0, "P0": 5.0}, "J"),
    ):
        for key, value in settings.items():
            at.session_state[key] = value
        at.run()
        healthy(at)
        assert message in text(at)


# Any excitation ----------------------------------------------------------------------------------


def test_impulse_response_is_the_exact_free_response_from_the_kick():
    at = start("any_excitation")
    at.selectbox(key="ex_kind").set_value("impulse").run()
    healthy(at)
    t, x = trace_xy(charts(at)["excitation_chart"]["data"][1])
    kick = np.argmin(np.abs(t - 1.0))  # I = 1 N·s at the sample nearest t = 1 s
    after = t[kick:] - t[kick]
    free = sw.free_response(sw.Oscillator(m=2.0, c=1.0, k=8.0), x0=0.0, v0=0.5, t=after)
    assert_allclose(x[kick:], free.x, atol=1e-13)
    assert np.all(x[:kick] == 0.0)
    assert "I/m = 0.5 m/s" in text(at)


def test_square_wave_harmonics_by_hand():
    at = start("any_excitation")
    at.selectbox(key="ex_kind").set_value("square wave").run()
    healthy(at)
    force, response = charts(at)["harmonics_chart"]["data"]
    orders = np.arange(1, 16)
    assert_allclose(decode(force["y"]), np.where(orders % 2, 4 / (math.pi * orders), 0), atol=1e-15)
    omega = 2 * math.pi / 9.0
    gain = 1 / np.abs(8 - 2 * (orders * omega) ** 2 + 1j * orders * omega)
    assert_allclose(decode(response["y"]), gain * decode(force["y"]), rtol=1e-12)
    assert "j = 3" in text(at)  # 3ω = 2.09 rad/s lies next to ωn = 2 rad/s


@pytest.mark.parametrize(
    "kind", ["step", "rectangular pulse", "ramp", "sawtooth", "harmonic", "random"]
)
def test_every_forcing_runs_and_its_extremes_warn(kind):
    at = start("any_excitation")
    at.selectbox(key="ex_kind").set_value(kind).run()
    healthy(at)
    assert "excitation_chart" in charts(at)
    bad = {
        "step": {"ex_start": 1e6},
        "rectangular pulse": {"ex_width": 0.0},
        "ramp": {"ex_rise": 0.0},
        "sawtooth": {"ex_period": 0.0},
        "harmonic": {"omega": 0.0},
        "random": {"c": 0.01},
    }[kind]
    for key, value in bad.items():
        at.session_state[key] = value
    at.run()
    healthy(at)
    if kind != "step":  # a step after the window is simply no force
        assert at.warning


def test_random_numbers_are_the_cores_and_the_seed_picks_the_realisation():
    at = start("any_excitation")
    at.selectbox(key="ex_kind").set_value("random").run()
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    t = np.arange(2**14) / (2.5 * 8.0 * osc.f_n)
    noise = ex.random_force(t, rms=1.0, bandwidth=4.0 * osc.f_n, seed=0)
    spectra = ex.random_response_spectra(osc, noise, ex.excitation_response(osc, noise))
    shown = metrics(at)
    assert shown["RMS x, this record"] == f"{spectra.rms:.4g} m"
    assert shown["RMS x, theory √∫|H|²S_f df"] == f"{spectra.rms_theory:.4g} m"
    assert abs(spectra.rms_error) < 0.05  # 643 decay times long: within a few per cent
    first = charts(at)["excitation_chart"]["data"][0]["y"]
    at.number_input(key="ex_seed").set_value(7).run()
    healthy(at)
    assert decode(charts(at)["excitation_chart"]["data"][0]["y"])[5] != decode(first)[5]
    at.number_input(key="ex_seed").set_value(0).run()
    assert_allclose(decode(charts(at)["excitation_chart"]["data"][0]["y"]), decode(first))
    at.session_state["c"] = 0.0
    at.run()
    healthy(at)
    assert any("grows without bound" in w.value for w in at.warning)
