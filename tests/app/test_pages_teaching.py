"""The teaching pages under AppTest: defaults, presets, extreme sliders, plotted numbers."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose
from plotly_spec import decode, figure, trace_xy
from scipy.integrate import solve_ivp
from streamlit.testing.v1 import AppTest

from sdofweb.app.parameters import PRESETS
from sdofweb.app.ui._chrome import notice_markdown

ROOT = Path(__file__).resolve().parents[2]
ENTRY = str(ROOT / "app.py")
PAGES = ("damping_regimes", "forced_vibration", "energy_phase", "animation")


def start(page: str, preset: str | None = None) -> AppTest:
    at = AppTest.from_file(ENTRY, default_timeout=30).run()
    at.switch_page(str(ROOT / "pages" / f"{page}.py")).run()
    if preset is not None:
        at.selectbox(key="preset").set_value(preset).run()
    return at


def healthy(at: AppTest) -> None:
    assert not at.exception, [e.value for e in at.exception]
    assert not at.error


def charts(at: AppTest) -> dict[str, dict]:
    return {
        chart.proto.id.split("-")[-1]: figure(chart.proto.spec) for chart in at.get("plotly_chart")
    }


def chart_list(at: AppTest) -> list[dict]:
    return [figure(chart.proto.spec) for chart in at.get("plotly_chart")]


def body(at: AppTest) -> str:
    kinds = ("markdown", "caption", "warning", "info", "success", "metric")
    return "\n".join(str(getattr(e, "value", "")) for kind in kinds for e in getattr(at, kind))


@pytest.mark.parametrize("page", PAGES)
def test_runs_on_defaults_and_every_preset(page):
    at = start(page)
    healthy(at)
    for preset in PRESETS:
        at.selectbox(key="preset").set_value(preset.key).run()
        healthy(at)


@pytest.mark.parametrize("page", PAGES)
@pytest.mark.parametrize(
    "values",
    [
        {"m": 1000.0, "k": 0.01, "c": 0.0},
        {"m": 0.01, "k": 100_000.0, "c": 100_000.0},
        {"x0": 0.0, "v0": 0.0},
        {"P0": 100_000.0, "omega": 10_000.0, "duration": 0.01},
    ],
)
def test_extreme_sliders(page, values):
    at = start(page)
    for name, value in values.items():
        at.session_state[name] = value
    at.run()
    healthy(at)


def test_fig_5_2_regimes_and_roots_by_hand():
    at = start("damping_regimes", "fig-5.2")
    healthy(at)
    regimes, locus = chart_list(at)[:2]
    names = [trace["name"] for trace in regimes["data"]]
    assert any("ζ = 0.208" in n for n in names) and any("ζ = 6" in n for n in names)
    assert any("critically damped, ζ = 1 " in n for n in names)
    current = locus["data"][3]
    # Critical damping c = 48 N·s/m, ωn = 12 rad/s: the double root −12 exactly.
    assert list(decode(current["x"])) == [-12.0, -12.0] and list(decode(current["y"])) == [0, 0]
    assert "On target: critical damping" in body(at)


def test_decrement_metrics_match_the_exact_value():
    at = start("damping_regimes")  # Fig. 4.1.1: ζ = 0.125
    exact = 2 * math.pi * 0.125 / math.sqrt(1 - 0.125**2)
    metrics = {m.label: float(m.value) for m in at.metric}
    assert metrics["δ exact, 2πζ/√(1 − ζ²)"] == pytest.approx(exact, rel=1e-5, abs=0)
    assert metrics["δ measured, ln(x₁/x₂)"] == pytest.approx(exact, rel=1e-5, abs=0)


def test_beats_period_and_envelope():
    at = start("forced_vibration", "beats")
    healthy(at)
    assert "Beat period 2π/|ωn − ω| = 62.83 s" in body(at)
    forced = chart_list(at)[0]
    shapes = forced["layout"]["shapes"]
    assert [s["x0"] for s in shapes] == pytest.approx([10 * math.pi, 30 * math.pi])
    envelope = decode(forced["data"][4]["y"])
    assert envelope.max() == pytest.approx(2 * 0.1 / 0.19, rel=1e-4, abs=0)  # 2P0/(m(ωn² − ω²))


def test_undamped_resonance_slope():
    at = start("forced_vibration", "resonance")
    healthy(at)
    assert "P₀/(2mωn) = 0.05 m/s" in body(at)
    forced = chart_list(at)[0]
    t, envelope = trace_xy(forced["data"][4])
    assert np.allclose(envelope, 0.05 * t, rtol=1e-12)


def test_undamped_resonance_names_the_growing_term_not_a_steady_state():
    at = start("forced_vibration", "resonance")  # m = k = 1, c = 0, P0 = 0.1 N, ω = ωn = 1
    healthy(at)
    forced = chart_list(at)[0]
    names = [trace["name"] for trace in forced["data"]]
    assert not any("steady" in name and "no steady state" not in name for name in names), names
    growing = next(trace for trace in forced["data"] if trace["name"].startswith("resonant term"))
    assert "growing" in growing["name"] and "no steady state" in growing["name"]
    t, x = trace_xy(growing)
    assert_allclose(x, -0.05 * t * np.cos(t), rtol=1e-12, atol=1e-15)  # −(P0 t/2mωn) cos ωn t
    captions = [caption.value for caption in at.caption if caption.value.startswith("Total")]
    assert captions and "steady and transient" not in captions[0]
    assert "no steady state" in captions[0]
    assert "no steady state" in notice_markdown("forced_vibration")
    at.switch_page(str(ROOT / "pages" / "time_response.py")).run()
    at.session_state["parts"] = True
    at.run()
    names = [trace["name"] for trace in chart_list(at)[0]["data"]]
    assert not any("transient" in name for name in names), names
    assert "free part at ωn (undamped: it never dies out)" in names
    assert any(name.startswith("resonant term") for name in names)


@pytest.mark.parametrize("page", ["forced_vibration", "time_response"])
def test_without_damping_no_part_is_called_steady_or_transient(page):
    """The beats preset (c = 0, ω = 0.9 ωn): neither part dies out, so neither word applies; with
    damping (ζ = 0.05) the parts are the steady state and the transient."""
    for preset, damped in (("beats", False), ("light-damping-resonance", True)):
        at = start("forced_vibration", preset)
        if page == "time_response":
            at.switch_page(str(ROOT / "pages" / "time_response.py")).run()
            at.session_state["parts"] = True
            at.run()
        healthy(at)
        names = [trace["name"] for trace in chart_list(at)[0]["data"]]
        worded = [name for name in names if "steady" in name or "transient" in name]
        if damped:
            assert "steady state x_p" in names and "transient (free) part" in names, names
        else:
            assert not worded, names
            assert "forced part x_p at ω" in names
            assert "free part at ωn (undamped: it never dies out)" in names
        if page == "forced_vibration":
            [caption] = [c.value for c in at.caption if c.value.startswith("Total")]
            assert ("steady and transient" in caption) == damped, caption


def test_light_damping_build_up_time():
    at = start("forced_vibration", "light-damping-resonance")
    healthy(at)
    assert f"{math.log(20) / 0.05:.4g} s" in body(at)  # 59.91 s
    metrics = {m.label: m.value for m in at.metric}
    assert metrics["phase lag ψ"] == "90°"
    assert metrics["steady amplitude X = P₀|H|"] == "1 m"  # P0/(c ωn) = 0.1/0.1


def test_energy_residual_stays_at_rounding_level():
    for preset in ("fig-4.1.1", "light-damping-resonance", "resonance", "critical-damping"):
        at = start("energy_phase", preset)
        healthy(at)
        metrics = {m.label: m.value for m in at.metric}
        assert float(metrics["balance residual / largest energy"]) < 1e-12


def test_energy_headline_shows_the_work_of_the_force_at_undamped_resonance():
    at = start("energy_phase", "resonance")  # m = k = 1, c = 0, P0 = 0.1 N, ω = 1 rad/s, 60 s
    healthy(at)
    shown = {m.label: m.value for m in at.metric}
    # From rest, x = (P0/2m)(sin t − t cos t) and v = (P0/2m) t sin t (ωn = 1), so by hand
    # W = ∫₀ᵀ P0 sin t · v dt = (P0²/2m)(T²/4 − T sin 2T/4 − (cos 2T − 1)/8).
    T, P0 = 60.0, 0.1
    work = P0**2 / 2 * (T**2 / 4 - T * math.sin(2 * T) / 4 - (math.cos(2 * T) - 1) / 8)
    x = P0 / 2 * (math.sin(T) - T * math.cos(T))
    v = P0 / 2 * T * math.sin(T)
    assert work == pytest.approx(0.5 * v**2 + 0.5 * x**2, rel=1e-12, abs=0)  # E0 = D = 0
    assert shown["initial energy E₀"] == "0 J"
    assert shown["dissipated D = ∫cv²dt by 60 s"] == "0 J"
    for label in ("work of the force W = ∫Pv dt by 60 s", "KE + PE at 60 s"):
        assert shown[label].endswith(" J")
        assert float(shown[label].removesuffix(" J")) == pytest.approx(work, rel=1e-4, abs=0)
    names = [trace["name"] for trace in chart_list(at)[0]["data"]]
    assert "work W = ∫Pv dt" in names


def test_energy_headline_has_no_work_without_a_force():
    at = start("energy_phase")  # Fig. 4.1.1, free
    shown = {m.label: m.value for m in at.metric}
    assert not any(label.startswith("work of the force") for label in shown)
    assert shown["initial energy E₀"] == "0.61 J"  # ½ · 2 · 0.5² + ½ · 8 · 0.3²


def test_phase_portrait_ellipse_when_forced():
    at = start("energy_phase", "light-damping-resonance")
    portrait = chart_list(at)[1]
    x, v = decode(portrait["data"][2]["x"]), decode(portrait["data"][2]["y"])
    assert np.allclose(x**2 + v**2, 1.0)  # X = 1 m, ω = 1 rad/s


def test_animation_frames_follow_the_response():
    at = start("animation")
    at.session_state["exact_values"] = True
    at.run()
    at.number_input(key="duration_exact").set_value(29.98).run()  # the paper's window
    healthy(at)
    (spec,) = chart_list(at)
    assert len(spec["frames"]) == 300  # 0 to 29.9 s every 0.1 s: the whole duration
    mass = spec["frames"][40]["data"][1]
    x = (mass["base"] - 4.0) * 0.5  # the face sits at 4 units + x / (0.5 m per unit)
    # Fig. 4.1.1 free response by hand: x = X e^{−σt} cos(ωd t − φ), at t = 4 s.
    sigma, wd = 0.25, math.sqrt(4 - 0.0625)
    X, phi = math.hypot(0.3, (0.5 + sigma * 0.3) / wd), math.atan2((0.5 + sigma * 0.3) / wd, 0.3)
    assert x == pytest.approx(X * math.exp(-sigma * 4.0) * math.cos(wd * 4.0 - phi), abs=1e-4)
    assert "Only the first" not in body(at)  # nothing is cut


def test_hanging_the_mass_shifts_the_equilibrium_not_the_frequency():
    at = start("animation")
    at.toggle(key="hung").set_value(True).run()
    healthy(at)
    text = body(at)
    assert "Δ = mg/k = 2 · 9.807 / 8 = 2.452 m" in text  # 2 kg · 9.80665 m/s² / 8 N/m
    assert "Gravity shifts the equilibrium but not the frequency" in text
    assert "ωn = √(g/Δ) = √(k/m) = 2 rad/s" in text
    (spec,) = chart_list(at)
    assert spec["data"][1]["orientation"] == "v"  # the mass hangs


def test_forced_page_opens_driven_and_the_sidebar_and_link_say_so():
    at = start("forced_vibration")  # from the Time page at the default Fig. 4.1.1, P0 = 0
    healthy(at)
    # P0 = k · x0/2 = 8 N/m · 0.15 m, at the sidebar's ω = 1.5 rad/s (kept).
    assert at.session_state["P0"] == pytest.approx(1.2, rel=1e-15, abs=0)
    assert at.session_state["omega"] == 1.5
    assert at.query_params["P0"] == "1.2" and at.query_params["omega"] == "1.5"
    (notice,) = [info.value for info in at.info if "Opened driven" in info.value]
    assert "P₀ was 0" in notice and "P₀ = 1.2 N (k · 0.15 m) at ω = 1.5 rad/s" in notice
    force = chart_list(at)[0]["data"][3]
    assert force["name"] == "force P = 1.2 sin(1.5 t) N (right axis)"
    t, P = trace_xy(force)
    assert_allclose(P, 1.2 * np.sin(1.5 * t), rtol=0, atol=1e-12)


def test_p0_set_to_zero_on_the_forced_page_stays_free_until_driven():
    at = start("forced_vibration")
    at.session_state["P0"] = 0.0
    at.run()
    healthy(at)
    assert not at.get("plotly_chart")  # set here by hand: not driven again on this page
    assert at.session_state["P0"] == 0.0
    at.button(key="drive").click().run()
    healthy(at)
    assert at.session_state["P0"] == pytest.approx(1.2, rel=1e-15, abs=0)
    assert at.session_state["omega"] == 1.5
    assert len(at.get("plotly_chart")) >= 1


def test_forced_page_gives_a_static_load_a_frequency():
    at = AppTest.from_file(ENTRY, default_timeout=30)
    at.query_params["P0"] = "3"
    at.query_params["omega"] = "0"
    at.run()
    at.switch_page(str(ROOT / "pages" / "forced_vibration.py")).run()
    healthy(at)
    assert at.session_state["P0"] == 3.0  # the load is kept
    assert at.session_state["omega"] == pytest.approx(0.9 * 2.0, rel=1e-15, abs=0)  # 0.9 ωn
    (notice,) = [info.value for info in at.info if "Opened driven" in info.value]
    assert "ω was 0" in notice and "P₀ = 3 N (k · 0.375 m) at ω = 1.8 rad/s" in notice
    assert len(at.get("plotly_chart")) >= 1


def test_base_excitation_motion_against_dop853_and_the_hand_transmissibility():
    at = start("forced_vibration")
    values = {"m": 1.0, "k": 1.0, "c": 0.4, "x0": 0.0, "v0": 0.0, "P0": 0.5, "omega": 1.5}
    for name, value in {**values, "duration": 40.0, "duration_follows": False}.items():
        at.session_state[name] = value
    at.run()
    healthy(at)
    spec = charts(at)["base_chart"]
    traces = {trace["name"]: trace for trace in spec["data"]}
    Y, omega, zeta, beta = 0.5, 1.5, 0.2, 1.5  # Y = P0/k; ζ = c/(2√(km)), β = ω/ωn
    t, y = trace_xy(traces["base motion y = 0.5 sin(1.5 t) m"])
    _, x = trace_xy(traces["absolute x(t) of the mass"])
    _, z = trace_xy(traces["relative z = x − y (the spring's stretch)"])
    assert_allclose(y, Y * np.sin(omega * t), rtol=0, atol=1e-15)

    def moving_base(time, state):  # m x'' + c (x' − y') + k (x − y) = 0, m = k = 1
        position, velocity = state
        base, base_velocity = Y * np.sin(omega * time), Y * omega * np.cos(omega * time)
        return [velocity, -0.4 * (velocity - base_velocity) - (position - base)]

    solved = solve_ivp(
        moving_base, (0.0, t[-1]), [0.0, 0.0], "DOP853", t_eval=t, rtol=1e-12, atol=1e-14
    )
    assert_allclose(x, solved.y[0], rtol=0, atol=1e-9)
    assert_allclose(z, solved.y[0] - Y * np.sin(omega * t), rtol=0, atol=1e-9)
    # |X/Y| = √(1 + (2ζβ)²)/√((1 − β²)² + (2ζβ)²) by hand; e^(−σ·40 s) = e^(−8) of transient left.
    ratio = math.sqrt(1 + (2 * zeta * beta) ** 2) / math.hypot(1 - beta**2, 2 * zeta * beta)
    lines = [trace for trace in spec["data"] if trace["name"].startswith("steady amplitude ±|X|")]
    levels = sorted(float(decode(line["y"])[0]) for line in lines)
    assert levels == pytest.approx([-ratio * Y, ratio * Y], rel=1e-13, abs=0)
    late = t > t[-1] - 2 * math.pi / omega
    assert np.max(np.abs(x[late])) == pytest.approx(ratio * Y, rel=2e-3, abs=0)
    caption = next(c.value for c in at.caption if c.value.startswith("Base motion"))
    assert f"|X| = |X/Y| Y = {ratio:.4g} × 0.5 m = {ratio * Y:.4g} m" in caption
    assert spec["layout"]["yaxis"]["title"]["text"] == "displacement (m)"
    assert spec["layout"]["xaxis"]["title"]["text"] == "time t (s)"


def test_base_excitation_at_undamped_resonance_has_no_steady_amplitude():
    at = start("forced_vibration", "resonance")
    healthy(at)
    names = [trace["name"] for trace in charts(at)["base_chart"]["data"]]
    assert not any(name.startswith("steady amplitude") for name in names)
    caption = next(c.value for c in at.caption if c.value.startswith("Base motion"))
    assert "no steady state" in caption


def test_preset_note_only_on_its_own_page():
    at = start("energy_phase")  # the default Fig. 4.1.1 preset belongs to the time page
    assert not at.info or all("Fig. 4.1.1" not in info.value for info in at.info)
    assert any("Preset: Fig. 4.1.1: free decay." in caption.value for caption in at.caption)
