"""The Streamlit app, driven headless with AppTest: every page, preset, control end and URL."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from plotly_spec import figure, trace_xy
from streamlit.testing.v1 import AppTest

from sdofweb.app import parameters
from sdofweb.app.parameters import PRESETS, QUANTITIES
from sdofweb.app.ui import shell
from sdofweb.frequency import amplification
from sdofweb.oscillator import Oscillator
from sdofweb.response import forced_response, free_response

ROOT = Path(__file__).resolve().parents[2]
APP = str(ROOT / "app.py")
PAGES = ("pages/time_response.py", "pages/frequency_response.py")


def start(
    query: dict[str, str] | None = None, page: str | None = None, *, exact: bool = False
) -> AppTest:
    """The app after its first run (and a switch to ``page``); with ``exact``, the sidebar's
    exact-value entries shown."""
    at = AppTest.from_file(APP, default_timeout=30)
    for name, value in (query or {}).items():
        at.query_params[name] = value
    at.run()
    if exact:
        at.session_state["exact_values"] = True
        at.run()
    if page is not None:
        at.switch_page(page).run()
    return at


def url(at: AppTest) -> dict[str, str]:
    """The app's query parameters, each as its last value."""
    return {k: v[-1] if isinstance(v, list) else v for k, v in at.query_params.items()}


def chart(at: AppTest) -> list[dict]:
    charts = at.get("plotly_chart")
    assert len(charts) == 1
    return figure(charts[0].proto.spec)["data"]


def texts(at: AppTest) -> list[str]:
    """Every markdown-rendered body on the page: markdown, captions, alerts, LaTeX."""
    kinds = ("markdown", "caption", "warning", "info", "error", "latex", "title", "subheader")
    return [element.value for kind in kinds for element in getattr(at, kind)]


def assert_healthy(at: AppTest) -> None:
    assert not at.exception, [e.value for e in at.exception]
    assert not at.error


@pytest.mark.parametrize("page", PAGES)
def test_page_runs_on_the_defaults(page):
    at = start(page=page)
    assert_healthy(at)
    assert len(chart(at)) > 3
    assert at.session_state["m"] == 2.0 and at.session_state["c"] == 1.0
    assert not at.warning
    assert at.session_state["preset"] == "fig-4.1.1"  # the defaults are the paper's Fig. 4.1.1


@pytest.mark.parametrize("page", PAGES)
def test_every_preset_runs_and_states_its_note(page):
    at = start(page=page)
    for preset in PRESETS:
        at.selectbox(key="preset").set_value(preset.key).run()
        assert_healthy(at)
        assert at.session_state["preset"] == preset.key
        stories = [box for box in at.main.expander if box.label.startswith(preset.title)]
        if page == f"pages/{preset.page}.py":  # the story, folded, on the preset's own page
            assert len(stories) == 1
        else:  # elsewhere the page names the preset and links to its page
            assert stories == [] and not any(preset.note in text for text in texts(at))
            assert any(preset.title in caption.value for caption in at.caption)
        for name in QUANTITIES:
            if name not in ("c", "zeta") or name == preset.config.damping_mode:
                assert at.session_state[name] == getattr(preset.config, name), name


@pytest.mark.parametrize("preset", PRESETS, ids=lambda preset: preset.key)
def test_the_opened_preset_story_tells_its_note_and_the_papers_error(preset):
    at = AppTest.from_file(APP, default_timeout=30)
    at.query_params["preset"] = preset.key
    at.session_state["preset_story"] = True  # the story's box, opened
    at.switch_page(f"pages/{preset.page}.py").run()
    assert_healthy(at)
    (story,) = [box for box in at.main.expander if box.label.startswith(preset.title)]
    assert preset.note in story.markdown[0].value
    assert [caption.value for caption in story.caption] == (
        [f"What the paper's script gets wrong: {preset.paper_error}"] if preset.paper_error else []
    )


def test_fig_5_2_draws_all_three_dampings():
    at = start({"preset": "fig-5.2"}, page=PAGES[0])  # the root link opens Damping regimes
    names = [trace["name"] for trace in chart(at)]
    assert "x, c = 48 N·s/m (critically damped)" in names
    assert "x, c = 288 N·s/m (overdamped)" in names
    assert "x, c = 10 N·s/m (underdamped)" in names


def _ends(at: AppTest, name: str) -> tuple[float, float]:
    if QUANTITIES[name].log_scale:
        options = at.select_slider(key=name).options
        return float(options[0]), float(options[-1])
    return QUANTITIES[name].minimum, QUANTITIES[name].maximum


@pytest.mark.parametrize("page", PAGES)
@pytest.mark.parametrize("mode", parameters.DAMPING_MODES)
def test_every_control_at_both_ends_of_its_range(page, mode):
    at = start({"damping_mode": mode, "P0": "1"}, page=page, exact=True)
    names = [n for n in QUANTITIES if n not in ("c", "zeta") or n == mode]
    uses = next(entry.controls for entry in shell.PAGES if entry.path == page)
    for name in names:
        widget = at.select_slider(key=name) if QUANTITIES[name].log_scale else at.slider(key=name)
        if parameters.control_of(name) not in uses:  # greyed out: a visitor cannot move it
            assert widget.disabled and at.number_input(key=f"{name}_exact").disabled
            continue
        low, high = _ends(at, name)
        assert (low, high) == (QUANTITIES[name].minimum, QUANTITIES[name].maximum)
        for value in (low, high):
            widget = (
                at.select_slider(key=name) if QUANTITIES[name].log_scale else at.slider(key=name)
            )
            widget.set_value(value).run()
            assert_healthy(at)
            assert at.session_state[f"{name}_exact"] == value
        default = getattr(parameters.Config(), name)
        at.number_input(key=f"{name}_exact").set_value(default).run()
        assert at.session_state[name] == default
        if name == "duration":  # set by hand: the window stops following the system
            assert at.session_state["duration_follows"] is False


def test_plotted_free_response_is_the_cores_and_follows_the_sliders():
    at = start(exact=True)
    before = trace_xy(chart(at)[0])[1]
    at.select_slider(key="m").set_value(5.0).run()
    at.number_input(key="x0_exact").set_value(0.123).run()
    assert at.slider(key="x0").value == 0.123
    t, x = trace_xy(chart(at)[0])
    assert not np.array_equal(x[: before.size], before[: x.size])
    exact = free_response(Oscillator(m=5.0, c=1.0, k=8.0), x0=0.123, v0=0.5, t=t)
    np.testing.assert_allclose(x, exact.x, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(trace_xy(chart(at)[1])[1], exact.v, rtol=1e-12, atol=1e-15)
    # The window follows m = 5 kg: σ = c/2m = 0.1 1/s, ln(100)/σ = 46 s, rounded up to 50 s.
    assert t[-1] == pytest.approx(50.0, abs=1e-12)


def test_plotted_forced_response_is_the_cores_in_zeta_mode():
    at = start(
        {
            "damping_mode": "zeta",
            "zeta": "0.05",
            "m": "1",
            "k": "4",
            "P0": "2",
            "omega": "2",
            "duration": "40",
            "x0": "0",
            "v0": "0",
        }
    )
    assert not at.warning
    t, x = trace_xy(chart(at)[0])
    osc = Oscillator.from_zeta(m=1.0, k=4.0, zeta=0.05)
    exact = forced_response(osc, P0=2.0, omega=2.0, t=t)
    np.testing.assert_allclose(x, exact.x, rtol=1e-12, atol=1e-15)
    assert t[-1] == pytest.approx(40.0)
    at.session_state["parts"] = True  # as the "More" box's toggle sets it
    at.run()
    names = [trace["name"] for trace in chart(at)]
    assert "steady state x_p" in names and "transient (free) part" in names  # ζ = 0.05
    assert url(at)["parts"] == "1"


def test_frequency_page_draws_the_current_system_and_forcing():
    at = start({"m": "1", "k": "1", "c": "0.4", "omega": "0.5"}, page=PAGES[1])
    data = chart(at)
    system = next(trace for trace in data if trace.get("legendgroup") == "system")
    beta, gain = trace_xy(system)
    np.testing.assert_allclose(
        gain, amplification(Oscillator(m=1.0, c=0.4, k=1.0), beta), rtol=1e-12
    )
    forcing = next(trace for trace in data if trace.get("legendgroup") == "forcing")
    assert trace_xy(forcing)[0][0] == pytest.approx(0.5)


def test_sidebar_values_survive_a_page_switch_and_the_url_follows():
    at = start()
    at.select_slider(key="k").set_value(20.0).run()
    assert url(at)["k"] == "20"
    at.switch_page(PAGES[1]).run()
    assert at.session_state["k"] == 20.0
    at.switch_page(PAGES[0]).run()
    assert at.select_slider(key="k").value == 20.0
    assert url(at)["k"] == "20"


def test_damping_switch_keeps_the_motion():
    at = AppTest.from_file(APP, default_timeout=30)
    at.session_state["more_controls"] = True  # the box with the switch, open
    at.session_state["exact_values"] = True
    at.run()
    at.radio(key="damping_mode_choice").set_value("zeta").run()
    assert at.session_state["zeta"] == pytest.approx(0.125)
    assert url(at)["damping_mode"] == "zeta" and "c" not in url(at)
    at.number_input(key="zeta_exact").set_value(1.0).run()
    at.radio(key="damping_mode_choice").set_value("c").run()
    assert at.session_state["c"] == pytest.approx(8.0)  # ζ = 1 of c_c = 2 sqrt(8 · 2)


def test_an_exact_value_off_the_grid_appears_on_the_slider():
    at = start({"k": "287.5"})
    assert at.select_slider(key="k").value == 287.5
    assert "287.5" in at.select_slider(key="k").options


def test_bad_link_values_give_one_short_warning_then_go():
    at = start({"m": "-1", "k": "<script>alert(1)</script>", "c": "nan", "x0": "5"})
    assert_healthy(at)
    (warning,) = at.warning
    for reason in ("m = -1 is below", "k is not a number", "c is not finite", "x0 = 5 is above"):
        assert reason in warning.value
    assert at.session_state["m"] == 2.0 and at.session_state["k"] == 8.0
    assert url(at)["k"] == "8"  # the URL now holds the configuration shown
    at.run()
    assert not at.warning


_GARBAGE = st.one_of(
    st.sampled_from(
        [
            "",
            "nan",
            "-inf",
            "1e999",
            "-5",
            "1e12",
            "<script>alert(1)</script>",
            "<img src=x onerror=alert(1)>",
            "ζ",
            "١",
            "**x**",
            "$\\alert$",
        ]
    ),
    st.text(max_size=20),
)
_NAMES = st.sampled_from([*QUANTITIES, "damping_mode", "preset", "parts", "<script>"])


@settings(max_examples=12)
@given(st.dictionaries(_NAMES, _GARBAGE, max_size=6))
def test_url_garbage_never_raises_and_never_reaches_the_page_unescaped(query):
    at = start(query)
    assert_healthy(at)
    for body in texts(at):
        assert not re.search(r"<\s*(script|img)", body, re.IGNORECASE), body
    assert len(chart(at)) >= 3


def test_csv_download_is_offered():
    at = start()
    assert at.get("download_button")


def test_frequency_page_states_the_numbers_at_the_forcing_frequency():
    at = start({"m": "1", "k": "1", "c": "0.2", "omega": "1", "P0": "2"}, page=PAGES[1])
    (line,) = [m.value for m in at.markdown if m.value.startswith("At ω")]
    # ζ = 0.1 at β = 1: k|H| = 1/(2ζ) = 5, ψ = 90°, P0|H| = 2·5/1 m; peak 1/(2ζ sqrt(1 − ζ²)).
    assert "k|H| = 5," in line and "ψ = 90°" in line and "P₀|H| = 10 m" in line
    assert "k|H| = 5.025 at ω = 0.9899 rad/s" in line


def test_frequency_page_shows_undamped_resonance_as_infinity():
    at = start({"m": "1", "k": "1", "c": "0", "omega": "1", "P0": "2"}, page=PAGES[1])
    assert not at.exception
    (line,) = [m.value for m in at.markdown if m.value.startswith("At ω")]
    assert "k|H| = ∞," in line and "P₀|H| = ∞." in line and "inf" not in line


@pytest.mark.parametrize(
    ("preset", "title"),
    [
        ("fig-7.1", "Frequency response"),
        ("beats", "Forced vibration"),
        ("fig-5.2", "Damping regimes"),
        ("fig-4.1.1", "Time response"),
    ],
)
def test_a_preset_link_to_the_root_opens_the_presets_page(preset, title):
    at = start({"preset": preset})
    assert_healthy(at)
    assert [element.value for element in at.title] == [title]
    assert at.session_state["preset"] == preset


def test_a_preset_link_to_a_page_stays_on_that_page():
    at = AppTest.from_file(APP, default_timeout=30)
    at.query_params["preset"] = "fig-7.1"
    at.switch_page("pages/energy_phase.py").run()
    assert_healthy(at)
    assert [element.value for element in at.title] == ["Energy and phase plane"]
    assert at.session_state["preset"] == "fig-7.1"


def test_the_root_page_shows_a_newcomer_where_to_start_until_the_guide_is_opened():
    at = start()
    [link] = [link for link in at.get("page_link") if "New here?" in link.proto.label]
    assert link.proto.page.endswith("guide")
    at.switch_page("pages/guide.py").run()
    at.switch_page("pages/time_response.py").run()
    assert_healthy(at)
    assert not any("New here?" in link.proto.label for link in at.get("page_link"))


def test_the_more_box_builds_its_controls_only_when_open_and_they_set_the_settings():
    at = start()
    [box] = [box for box in at.sidebar.expander if box.label.startswith("More")]
    assert not box.radio and not box.toggle
    opened = AppTest.from_file(APP, default_timeout=30)
    opened.session_state["more_controls"] = True
    opened.run()
    opened.toggle(key="parts_choice").set_value(True).run()
    opened.toggle(key="exact_values_choice").set_value(True).run()
    assert opened.session_state["parts"] is True and url(opened)["parts"] == "1"
    assert opened.number_input(key="k_exact").value == 8.0
