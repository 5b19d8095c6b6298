"""Pictures a phone (390×844) and a small laptop (1024×768) draw whole, measured in Chromium: the
animation's pause button, the Guide's equations, every legend entry, the resonance peak, and
log-axis labels that read 0.5 as 0.5."""

from __future__ import annotations

import itertools

import pytest
from browser_pages import open_drawn
from playwright.sync_api import expect

from sdofweb.app.charts.animation import NARROW_HEIGHT

#: The animation chart is drawn in its narrow layout (``arg``: its height in px) with its buttons.
NARROW_DRAWN_JS = """(height) => {
    const gd = document.querySelector('[data-testid=stPlotlyChart] .js-plotly-plot');
    return gd?._fullLayout?.height === height && document.querySelectorAll('.updatemenu-button')
        .length === 4;
}"""

#: Boxes (x, right, y, bottom in CSS px) of every legend entry's text and of its chart.
LEGENDS_JS = """() => [...document.querySelectorAll('[data-testid=stPlotlyChart]')].map(chart => {
    const frame = chart.getBoundingClientRect();
    return [...chart.querySelectorAll('.legendtext')].map(text => {
        const r = text.getBoundingClientRect();
        return {text: text.textContent, left: r.left, right: r.right,
                chartLeft: frame.left, chartRight: frame.right};
    });
}).flat()"""

#: The resonance-peak marker's box and the boxes of every text drawn in its chart.
PEAK_JS = """() => {
    const plot = document.querySelector('.st-key-frequency_chart .js-plotly-plot');
    const trace = [...plot.querySelectorAll('.scatterlayer .trace')]
        .find(g => (g.__data__?.[0]?.trace?.name || '').startsWith('peak'));
    const point = trace.querySelector('.point').getBoundingClientRect();
    const texts = [...plot.querySelectorAll('.legend, .annotation, .infolayer text, .gtitle')]
        .map(e => e.getBoundingClientRect())
        .map(r => ({left: r.left, right: r.right, top: r.top, bottom: r.bottom}));
    return {point: {left: point.left, right: point.right, top: point.top, bottom: point.bottom},
            texts};
}"""

#: The labels of a log axis, in the order of their positions, as drawn.
LOG_LABELS_JS = """([key, axis]) => {
    const plot = document.querySelector(`.st-key-${key} .js-plotly-plot`);
    return plot._fullLayout[axis]._vals.map(tick => tick.text);
}"""


def _number(label: str) -> float:
    """A tick label's value: ``"0.5"``, ``"−2"`` or a power ``"10<sup>−3</sup>"``."""
    label = label.replace("−", "-")
    if "<sup>" in label:
        base, exponent = label.removesuffix("</sup>").split("<sup>")
        return float(base) ** float(exponent)
    return float(label)


def test_the_animations_pause_button_is_on_a_phones_screen(phone_page, app_url, artifacts_dir):
    open_drawn(phone_page, f"{app_url}/animation")
    # The page draws the narrow layout once the script has measured the chart: wait for it.
    phone_page.wait_for_function(NARROW_DRAWN_JS, arg=NARROW_HEIGHT, polling=50, timeout=30_000)
    buttons = phone_page.locator(".updatemenu-button")
    expect(buttons).to_have_count(4)
    phone_page.screenshot(path=artifacts_dir / "phone-animation.png")
    for i in range(4):  # play, 0.25×, pause, ↺: each whole on the screen
        found = buttons.nth(i).bounding_box()
        assert found is not None, buttons.nth(i).text_content()
        assert 0 <= found["x"] and found["x"] + found["width"] <= 390, found
    assert "pause" in buttons.nth(2).text_content()


def test_no_equation_of_the_guide_is_cut_on_a_phone(phone_page, app_url, artifacts_dir):
    open_drawn(phone_page, f"{app_url}/guide")
    cut = phone_page.evaluate(
        """() => [...document.querySelectorAll('[data-testid=stMain] .katex')].filter(e => {
                const display = e.closest('.katex-display');
                return e.getBoundingClientRect().right > innerWidth
                    || (display && display.scrollWidth > display.clientWidth);
            }).map(e => e.textContent.slice(0, 40))"""
    )
    phone_page.screenshot(path=artifacts_dir / "phone-guide.png", full_page=True)
    assert cut == []
    assert phone_page.evaluate("() => document.scrollingElement.scrollWidth") <= 390


@pytest.mark.parametrize(
    "path", ["energy_phase", "time_response", "frequency_response", "damping_regimes"]
)
def test_no_legend_entry_is_cut_on_a_phone(phone_page, app_url, artifacts_dir, path):
    open_drawn(phone_page, f"{app_url}/{path}")
    phone_page.screenshot(path=artifacts_dir / f"phone-{path}.png", full_page=True)
    entries = phone_page.evaluate(LEGENDS_JS)
    assert entries
    cut = [e["text"] for e in entries if e["right"] > e["chartRight"] or e["left"] < e["chartLeft"]]
    assert cut == []


@pytest.mark.parametrize(
    "viewport", [{"width": 390, "height": 844}, {"width": 1024, "height": 768}], ids=str
)
def test_nothing_written_covers_the_resonance_peak(new_page, app_url, artifacts_dir, viewport):
    page = new_page(viewport)
    open_drawn(page, f"{app_url}/frequency_response?preset=fig-7.1")
    found = page.evaluate(PEAK_JS)
    point = found["point"]
    page.screenshot(path=artifacts_dir / f"peak-{viewport['width']}.png", full_page=True)
    for text in found["texts"]:
        apart = (
            text["right"] <= point["left"]
            or point["right"] <= text["left"]
            or text["bottom"] <= point["top"]
            or point["bottom"] <= text["top"]
        )
        assert apart, (text, point)


@pytest.mark.parametrize(
    ("path", "key", "axis"),
    [
        ("forced_vibration?preset=light-damping-resonance", "transmissibility_chart", "yaxis"),
        ("beams", "beam_receptance_chart", "xaxis"),
        ("frequency_response", "frequency_chart", "yaxis"),
    ],
)
def test_log_axes_read_in_full(page, app_url, path, key, axis):
    """Plotly's own log ticks label 0.2 and 0.5 as "2" and "5": labels out of order."""
    open_drawn(page, f"{app_url}/{path}")
    labels = page.evaluate(LOG_LABELS_JS, [key, axis])
    values = [_number(text) for text in labels if text]
    assert len(values) >= 3 and values == sorted(values), labels


def test_the_stiffness_bars_labels_read_whole_on_a_phone(phone_page, app_url, artifacts_dir):
    """Each bar's value and unit inside the chart, clear of the others' (in one line,
    "11000 N/m" ran past the chart's right edge and "3000 N/m" over "2000 N/m")."""
    open_drawn(phone_page, f"{app_url}/stiffness_elements")
    chart = phone_page.locator("[data-testid=stPlotlyChart]").first
    chart.scroll_into_view_if_needed()
    chart.screenshot(path=artifacts_dir / "phone-stiffness-bars.png")
    found = chart.evaluate(
        """chart => {
            const box = e => { const r = e.getBoundingClientRect();
                return {left: r.left, right: r.right, top: r.top, bottom: r.bottom}; };
            return {chart: box(chart), labels: [...chart.querySelectorAll('text.bartext')]
                .map(t => ({...box(t), text: t.textContent}))};
        }"""
    )
    labels, frame = found["labels"], found["chart"]
    assert [label["text"] for label in labels] == [
        "2000N/m",
        "3000N/m",
        "6000N/m",
        "1000N/m",
        "11000N/m",
    ], labels  # the default springs; the two lines' texts run together in textContent
    for label in labels:
        assert frame["left"] <= label["left"] and label["right"] <= frame["right"], label
    for one, other in itertools.pairwise(labels):
        apart = (
            one["right"] <= other["left"]
            or one["bottom"] <= other["top"]
            or other["bottom"] <= one["top"]
        )
        assert apart, (one, other)
