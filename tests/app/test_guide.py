"""The guide, the notices and the glossary: links open existing pages in a state the app accepts,
every page in app.py has a notice, and the app shows them (AppTest)."""

from __future__ import annotations

import re
from pathlib import Path
from urllib.parse import parse_qsl, urlsplit

import numpy as np
import pytest
from scipy.optimize import brentq
from streamlit.testing.v1 import AppTest

from sdofweb.app import _query, parameters
from sdofweb.app.content import guide
from sdofweb.app.ui import _chrome, shell
from sdofweb.oscillator import Oscillator
from sdofweb.response import free_response

ROOT = Path(__file__).resolve().parents[2]
APP = ROOT / "app.py"
APP_PAGES = [entry.url_path for entry in shell.PAGES]
LINKS = [link for step in guide.STEPS for link in step.links]
#: Pages other engineers are adding now: their notices are written already.
COMING_PAGES = (
    "stiffness_elements",
    "dry_friction",
    "hysteretic_damping",
    "any_excitation",
    "identify",
    "beams",
)


def test_the_steps_follow_the_papers_sequence():
    assert [step.title for step in guide.STEPS] == [
        "Periodic motion",
        "The elements: spring, mass, damper",
        "Free vibration without damping",
        "Free vibration with damping",
        "The three damping regimes",
        "Forced vibration without damping",
        "Forced vibration with damping and the frequency response",
        "The lab: measure k, ωn and ζ",
    ]


@pytest.mark.parametrize("step", guide.STEPS, ids=lambda step: step.title)
def test_each_step_has_two_or_three_sentences_an_equation_and_a_link(step):
    sentences = re.findall(r"[.!?](?:\s|$)", step.text.replace("Fig. ", "Fig "))
    assert 2 <= len(sentences) <= 3, step.text
    assert step.equation.count("{") == step.equation.count("}")
    assert "=" in step.equation
    assert step.links


@pytest.mark.parametrize("link", LINKS, ids=lambda link: link.url)
def test_every_link_opens_an_existing_page_with_a_query_parsed_in_full(link):
    assert (ROOT / link.path).is_file()
    assert link.page in APP_PAGES
    parsed = _query.parse_query(link.query)
    assert parsed.ignored == ()
    url = urlsplit(link.url)
    assert url.path == f"/{link.page}"
    assert dict(parse_qsl(url.query)) == link.query
    if "preset" in link.query:
        preset = parameters.PRESETS_BY_KEY[link.query["preset"]]
        assert parsed.config == preset.config


def test_the_undamped_links_give_an_undamped_system():
    undamped = [link for link in LINKS if link.query.get("c") == "0"]
    assert len(undamped) == 3
    for link in undamped:
        assert _query.parse_query(link.query).config.oscillator.regime == "undamped"


def test_the_links_reach_every_paper_preset():
    presets = {link.query.get("preset") for link in LINKS}
    assert {"fig-4.1.1", "fig-5.2", "fig-6.1.2", "fig-7.1"} <= presets


@pytest.mark.parametrize("page", sorted({*APP_PAGES, *COMING_PAGES}))
def test_every_page_has_one_or_two_things_to_notice(page):
    notices = guide.NOTICES[page]
    assert 1 <= len(notices) <= 2
    assert all(20 <= len(text) <= 260 and text.endswith(".") for text in notices)


@pytest.mark.parametrize(
    ("zeta", "x0", "v0"), [(0.05, 0.3, 0.0), (0.125, 0.3, 0.5), (0.6, 0.0, 1.0)]
)
def test_the_time_notice_puts_the_touch_after_the_crest_where_it_is(zeta, x0, v0):
    """x = X e^(−σt) cos(ωd t − φ) touches the envelope where x e^(σt) is extremal (v + σx = 0),
    not at its crest (v = 0): measured on the core's motion, the touch comes arcsin(ζ)/ωd after
    the crest, which is what the notice says."""
    osc = Oscillator.from_zeta(m=2.0, k=8.0, zeta=zeta)
    sigma, omega_d = osc.sigma, osc.omega_d
    amplitude, _ = osc.free_amplitude_phase(x0, v0)

    def motion(t: float):
        return free_response(osc, x0=x0, v0=v0, t=np.array([t]))

    period = 2.0 * np.pi / omega_d
    grid = np.linspace(0.01 * period, 1.5 * period, 3001)
    v = free_response(osc, x0=x0, v0=v0, t=grid).v
    first = np.flatnonzero(np.sign(v[:-1]) != np.sign(v[1:]))[0]
    crest = brentq(lambda t: motion(t).v[0], grid[first], grid[first + 1], xtol=1e-15)
    touch = brentq(
        lambda t: (motion(t).v + sigma * motion(t).x)[0], crest, crest + 0.25 * period, xtol=1e-15
    )
    assert touch - crest == pytest.approx(np.arcsin(zeta) / omega_d, rel=1e-9, abs=0.0)
    envelope = amplitude * np.exp(-sigma * np.array([crest, touch]))
    assert abs(motion(touch).x[0]) == pytest.approx(envelope[1], rel=1e-12, abs=0.0)
    inside = np.sqrt(1.0 - zeta**2) * envelope[0]  # the crest: cos(ωd t − φ) = ±ωd/ωn
    assert abs(motion(crest).x[0]) == pytest.approx(inside, rel=1e-9, abs=0.0)
    (notice,) = [text for text in guide.NOTICES["time_response"] if "envelope" in text]
    assert "touches the dashed envelope ±X e^(−σt) a time arcsin(ζ)/ωd after each crest" in notice
    assert "crests touch" not in notice


def test_notices_are_only_for_real_or_coming_pages():
    assert set(guide.NOTICES) <= {*APP_PAGES, *COMING_PAGES}


def test_the_glossary_has_every_symbol_of_the_issue_with_a_unit():
    symbols = {item.symbol for item in guide.GLOSSARY}
    wanted = {"m", "c", "k", "ωn", "ωd", "ζ", "β", "δ", "Q", "ψ", "φ", "c_c", "σ", "X", "P₀", "ω"}
    assert wanted <= symbols
    assert all(item.unit and item.meaning for item in guide.GLOSSARY)
    assert guide.GLOSSARY_BY_NAME["omega_n"].unit == "rad/s"
    assert guide.GLOSSARY_BY_NAME["c"].unit == "N·s/m"


def test_the_glossary_table_has_three_cells_in_every_row():
    rows = guide.glossary_markdown().splitlines()
    assert len(rows) == 2 + len(guide.GLOSSARY)
    assert all(row.count("|") == 4 for row in rows), rows


def test_the_sidebar_offers_each_pages_notice_and_the_glossary_built_when_opened():
    at = AppTest.from_file(str(APP), default_timeout=60).run()
    for page in APP_PAGES:
        at.switch_page(f"pages/{page}.py").run()
        assert not at.exception, (page, [e.value for e in at.exception])
        boxes = {expander.label: expander for expander in at.sidebar.expander}
        assert {"What to notice on this page", "Glossary of symbols"} <= set(boxes), page
        assert not any(box.markdown for box in boxes.values()), "built only when opened"
        assert guide.NOTICES[page][0] in _chrome.notice_markdown(page)


def test_the_guide_page_shows_every_step_with_its_equation_and_links():
    at = AppTest.from_file(str(APP), default_timeout=60).run()
    at.switch_page("pages/guide.py").run()
    assert not at.exception
    shown = [element.value for element in at.main.markdown if "\\displaystyle" in element.value]
    assert len(shown) == len(guide.STEPS)
    for text, step in zip(shown, guide.STEPS, strict=True):
        for part in step.equation.split(r"\qquad"):
            assert f"$\\displaystyle {part.strip()}$" in text
    links = at.get("page_link")
    assert [link.proto.label for link in links] == [link.label for link in LINKS]
    assert [dict(parse_qsl(link.proto.query_string)) for link in links] == [
        link.query for link in LINKS
    ]


def test_a_preset_link_followed_within_a_session_loads_the_preset():
    at = AppTest.from_file(str(APP), default_timeout=60).run()
    at.session_state["exact_values"] = True
    at.run()
    at.number_input(key="k_exact").set_value(50.0).run()
    assert at.session_state["k"] == 50.0
    at.query_params.clear()  # following a Guide link replaces the whole query string
    at.query_params["preset"] = "fig-5.2"
    at.switch_page("pages/damping_regimes.py").run()
    assert not at.exception
    assert (at.session_state["m"], at.session_state["k"], at.session_state["c"]) == (
        2.0,
        288.0,
        48.0,
    )
    assert "preset" not in at.query_params  # the sidebar writes its own values back
    assert at.query_params["k"] == "288"
    at.number_input(key="k_exact").set_value(300.0).run()
    assert at.session_state["k"] == 300.0  # and a later change is kept


def test_a_link_without_preset_followed_within_a_session_loads_its_values():
    at = AppTest.from_file(str(APP), default_timeout=60).run()
    at.session_state["exact_values"] = True
    at.run()
    at.number_input(key="c_exact").set_value(3.0).run()
    at.query_params.clear()
    for name, value in guide.STEPS[0].links[0].query.items():
        at.query_params[name] = value
    at.run()
    assert not at.exception
    assert at.session_state["c"] == 0.0
    at.number_input(key="m_exact").set_value(4.0).run()  # a widget change is not undone
    assert (at.session_state["m"], at.session_state["c"]) == (4.0, 0.0)
