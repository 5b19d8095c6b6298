"""The sidebar and the page's own controls on a lecture hall's screen, in Chromium: the controls a
page does not use greyed out, a drag of k that stays on the grid, preset names shown whole, the
links a newcomer follows, the Stiffness page's values shown whole at 1280×720 and 1366×768.
(What every page shows on one screen is measured in ``test_every_screen.py``.)

Bounding boxes are CSS px, relative to the window.
"""

from __future__ import annotations

import pytest
from browser_pages import DRAWN_JS, TIMEOUT_MS, open_drawn
from playwright.sync_api import expect

from sdofweb.app.parameters import PRESET_NAME_LENGTH, PRESETS

SIZES = [(1280, 720), (1366, 768)]


def box(locator) -> dict[str, float]:
    found = locator.bounding_box()
    assert found is not None, locator
    return {key: round(value, 1) for key, value in found.items()}


def assert_in_view(name: str, found: dict[str, float], width: int, height: int) -> None:
    right, bottom = found["x"] + found["width"], found["y"] + found["height"]
    assert found["x"] >= 0 and found["y"] >= 0, (name, found)
    assert right <= width and bottom <= height, (name, found, (width, height))


def test_the_sidebar_greys_out_the_controls_a_page_does_not_use(page, app_url):
    page.set_viewport_size({"width": 1280, "height": 720})
    open_drawn(page, f"{app_url}/frequency_response")
    for label, greyed in [
        ("Mass m (kg)", False),
        ("Initial displacement x₀ (m)", True),
        ("Initial velocity v₀ (m/s)", True),
        ("Forcing frequency ω (rad/s)", False),
        ("Duration (s)", True),
    ]:
        slider = page.get_by_role("slider", name=label)
        (expect(slider).to_be_disabled if greyed else expect(slider).to_be_enabled)()
    note = page.get_by_test_id("stSidebar").get_by_text("change nothing on this page")
    expect(note).to_contain_text("x₀, v₀, the duration")
    page.get_by_test_id("stTopNavLink").filter(has_text="Identify").click()
    expect(page.locator("[data-testid=stMain] h1").first).to_contain_text("identify")
    expect(page.get_by_role("slider", name="Mass m (kg)")).to_be_disabled()
    expect(page.get_by_text("This page does not use the system below")).to_be_visible()


def test_a_60_px_drag_moves_k_by_a_factor_of_5_at_most(page, app_url):
    """The whole 7-decade log grid over the slider moved k from 8 to 500 N/m in 60 px."""
    page.set_viewport_size({"width": 1280, "height": 720})
    open_drawn(page, app_url)
    slider = page.get_by_role("slider", name="Stiffness k (N/m)")  # a hidden input
    expect(slider).to_have_attribute("aria-valuetext", "8")
    start = box(slider.locator("xpath=../.."))  # the round thumb drawn around it
    x, y = start["x"] + start["width"] / 2, start["y"] + start["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    for step in range(1, 7):
        page.mouse.move(x + 10 * step, y)
    page.mouse.up()
    page.wait_for_function(
        "() => location.search.includes('k=') && !location.search.includes('k=8&')",
        polling=10,
        timeout=TIMEOUT_MS,
    )
    page.wait_for_function(DRAWN_JS, polling=10, timeout=TIMEOUT_MS)
    moved = float(slider.get_attribute("aria-valuetext"))
    assert 8.0 < moved <= 40.0, moved


#: For each name, its width in the preset picker against the picker's own width (px): the name
#: set as the input's value, as the picker shows the chosen preset, then the first one back.
PICKER_WIDTHS_JS = """(names) => {
    const input = document.querySelector('[data-testid=stSidebar] input[aria-label=Preset]');
    const shown = input.value;
    const widths = names.map(name => { input.value = name;
        return [name, input.scrollWidth, input.clientWidth]; });
    input.value = shown;
    return widths;
}"""


def test_preset_names_show_whole_in_the_picker(page, app_url):
    page.set_viewport_size({"width": 1280, "height": 720})
    open_drawn(page, f"{app_url}/{PRESETS[0].page}?preset={PRESETS[0].key}")
    expect(page.get_by_role("combobox", name="Preset")).to_have_value(PRESETS[0].name)
    assert all(len(preset.name) <= PRESET_NAME_LENGTH for preset in PRESETS)
    widths = page.evaluate(PICKER_WIDTHS_JS, [preset.name for preset in PRESETS])
    assert len(widths) == len(PRESETS)
    assert [w for w in widths if w[1] > w[2]] == [], widths


def test_the_link_to_a_presets_page_looks_like_a_link(page, app_url):
    page.set_viewport_size({"width": 1280, "height": 720})
    open_drawn(page, f"{app_url}/energy_phase?preset=fig-7.1")
    link = page.get_by_role("link", name="Open the page this preset is for")
    expect(link).to_be_visible()
    decoration = link.evaluate("e => getComputedStyle(e.querySelector('p')).textDecorationLine")
    assert decoration == "underline"
    link.click()
    expect(page.locator("[data-testid=stMain] h1").first).to_have_text("Frequency response")


def test_a_preset_link_to_the_root_lands_on_the_presets_page(page, app_url):
    page.set_viewport_size({"width": 1280, "height": 720})
    open_drawn(page, f"{app_url}/?preset=fig-7.1")
    expect(page.locator("[data-testid=stMain] h1").first).to_have_text("Frequency response")
    page.wait_for_function("() => location.pathname.endsWith('/frequency_response')", polling=10)


def test_the_root_tells_a_newcomer_where_to_start(page, app_url):
    page.set_viewport_size({"width": 1280, "height": 720})
    open_drawn(page, app_url)
    start = page.get_by_role("link", name="New here? Start with the Guide's first step")
    assert_in_view("start link", box(start), 1280, 720)
    start.click()
    expect(page.locator("[data-testid=stMain] h1").first).to_contain_text("Guide")
    expect(page.get_by_role("heading", name="1. Periodic motion")).to_be_in_viewport()


def test_damping_regimes_draws_this_systems_curve(page, app_url):
    open_drawn(page, f"{app_url}/damping_regimes?m=2&k=8&c=3&x0=0.3&v0=0")
    names = page.evaluate(
        "() => document.querySelector('.st-key-regimes_chart .js-plotly-plot')._fullData"
        ".map(trace => trace.name)"
    )
    # ζ = 3/(2√16) = 0.375, among the three regimes ζ = 0.2, 1 and 2.
    assert "this system:<br>underdamped, ζ = 0.375 (c = 3 N·s/m)" in names
    assert len(names) == 5 and names[-1].startswith("chart slider's ζ")  # 3 regimes, it, slider


#: The truncated text in each metric value of the page: every element of a value whose text is
#: wider than its box (Streamlit cuts such a value to "208.33 …" and hides its unit).
CUT_METRICS_JS = """() => [...document.querySelectorAll('[data-testid=stMetricValue]')]
    .filter(value => [value, ...value.querySelectorAll('*')]
        .some(part => part.scrollWidth > part.clientWidth))
    .map(value => value.innerText)"""


def _choose(page, label: str, option: str) -> None:
    page.get_by_test_id("stSelectbox").filter(has_text=label).click()
    page.get_by_role("option", name=option, exact=True).click()
    page.wait_for_function(DRAWN_JS, polling=10, timeout=TIMEOUT_MS)


@pytest.mark.parametrize(("width", "height"), SIZES, ids=[f"{w}x{h}" for w, h in SIZES])
def test_stiffness_metrics_show_their_whole_values_and_units(new_page, app_url, width, height):
    page = new_page({"width": width, "height": height})
    open_drawn(page, f"{app_url}/stiffness_elements")
    values = page.get_by_test_id("stMetricValue")
    expect(values.first).to_be_visible()
    shown = {"cantilever": values.all_inner_texts()}
    assert page.evaluate(CUT_METRICS_JS) == [], shown
    assert "208.3 mm⁴" in shown["cantilever"]  # I = 20 · 5³/12 mm⁴, to 4 digits
    page.get_by_test_id("stRadio").get_by_text("tube", exact=True).click()
    page.wait_for_function(DRAWN_JS, polling=10, timeout=TIMEOUT_MS)
    shown["tube"] = values.all_inner_texts()
    assert page.evaluate(CUT_METRICS_JS) == [], shown
    _choose(page, "Element", "torsional shaft")
    expect(page.get_by_text("stiffness k_t = GJ/l")).to_be_visible()
    shown["shaft"] = values.all_inner_texts()
    assert page.evaluate(CUT_METRICS_JS) == [], shown
    assert any(text.endswith("N·m/rad") for text in shown["shaft"]), shown
