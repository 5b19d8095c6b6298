"""Downloads from the browser: the toolbar's PNG and CSV of a chart and the time page's CSV, each
named after the page and the system. The PNG reads as the chart does, with the system in its
title and the chart's caption, and without the chart's own slider; the chart's CSV holds the
plotted curves, checked against the textbook's |H| and ψ evaluated in mpmath, after the header
block that records the system."""

from __future__ import annotations

import csv as csv_module
import io
import struct
from urllib.parse import parse_qsl, urlsplit

import mpmath
import pandas as pd
import pytest
from browser_pages import open_drawn

from sdofweb.app import _exports as exports

#: A 1920×1080 screen: the time chart's legend fits one row, its last entry at the legend's edge.
WIDE = {"width": 1920, "height": 1080}
SYSTEM = "m=1&k=8&c=1&x0=0.3&v0=0.5"

#: The figure as the toolbar's PNG draws it: Plotly's SVG of the figure (``Plotly.toImage``).
EXPORT_SVG_JS = """async () => {
    const plot = document.querySelector('[data-testid=stPlotlyChart] .js-plotly-plot');
    const url = await Plotly.toImage(plot, {format: 'svg'});
    return decodeURIComponent(url.slice(url.indexOf(',') + 1));
}"""

#: In a page with no web font, as in an image: the legend entries cut at the legend's edge or by
#: the next entry of their row, every entry's text, and the vertices of each trace's line.
LAID_OUT_JS = """() => {
    const legend = document.querySelector('.legend');
    const edge = legend.querySelector('rect.bg').getBoundingClientRect().right;
    const entries = [...legend.querySelectorAll('g.traces')];
    const boxes = entries.map(entry => {
        const text = entry.querySelector('.legendtext').getBoundingClientRect();
        const name = entry.querySelector('.legendtext').textContent.replaceAll('\\u200b', '');
        return {name, left: text.left,
                right: text.right, top: text.top, start: entry.getBoundingClientRect().left};
    });
    const cut = boxes.filter((box, i) => {
        const next = boxes[i + 1];
        const sameRow = next && Math.abs(next.top - box.top) < 2;
        return box.right > edge + 0.5 || (sameRow && box.right > next.start + 0.5);
    }).map(box => box.name);
    const vertices = [...document.querySelectorAll('.scatterlayer .trace path.js-line')]
        .map(path => path.getAttribute('d').split(/[ML]/).length - 1);
    return {cut, vertices, names: boxes.map(box => box.name)};
}"""


#: What the toolbar's camera exports of the first chart (``chart_tools.js``): its size, title,
#: controls and traces.
EXPORTED_JS = """() => {
    const gd = document.querySelector('[data-testid=stPlotlyChart] .js-plotly-plot');
    const figure = window.sdofwebChartTools.exportFigure(gd);
    const heading = figure.layout.annotations.slice(-2).map(a => a.text);
    return {width: figure.width, height: figure.height, title: heading.join('<br>'),
            controls: figure.layout.sliders.length + figure.layout.updatemenus.length,
            names: figure.data.map(trace => trace.name),
            shown: gd.data.map(trace => trace.name)};
}"""


@pytest.fixture
def wide_page(new_page):
    return new_page(WIDE)


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])  # IHDR: width, height


def open_with_tools(page, url: str) -> None:
    """Open ``url`` and wait until the charts' tools have equipped every chart's toolbar."""
    open_drawn(page, url)
    page.wait_for_function(
        "() => [...document.querySelectorAll('[data-testid=stPlotlyChart] .modebar')]"
        ".every(bar => bar.querySelector('.sdof-csv'))",
        polling=20,
        timeout=30_000,
    )


def test_the_charts_png_is_named_after_the_system_and_reads_as_on_screen(
    wide_page, browser, app_url, artifacts_dir
):
    open_with_tools(wide_page, f"{app_url}/time_response?{SYSTEM}")
    chart = wide_page.locator("[data-testid=stPlotlyChart]").first
    chart.hover()
    with wide_page.expect_download() as download_info:
        chart.locator(".modebar-btn[data-title*='PNG' i]").click()
    download = download_info.value
    assert download.suggested_filename == "time-response_m=1_k=8_c=1_x0=0.3_v0=0.5.png"
    saved = artifacts_dir / "export-time-response.png"
    download.save_as(saved)
    box = chart.locator(".main-svg").first.bounding_box()
    exported = wide_page.evaluate(EXPORTED_JS)
    width, height = _png_size(saved.read_bytes())  # at twice the chart's size (within a px)
    assert abs(width - 2 * box["width"]) < 2
    assert abs(height - 2 * exported["height"]) < 2  # the chart, and its title above it
    assert exported["height"] > box["height"] + 40
    assert exported["title"].startswith(
        "<b>Time response: m = 1 kg, k = 8 N/m, c = 1 N·s/m, x₀ = 0.3 m, v₀ = 0.5 m/s</b>"
    )
    assert "x, v, a against t for m = 1 kg" in exported["title"]  # the caption under it

    svg = wide_page.evaluate(EXPORT_SVG_JS)
    samples = wide_page.evaluate(
        "() => document.querySelector('.js-plotly-plot')._fullData.map(t => t._length)"
    )
    image = browser.new_page(viewport=WIDE)  # no page font loaded: as the PNG draws the SVG
    try:
        image.set_content(svg)
        found = image.evaluate(LAID_OUT_JS)
    finally:
        image.close()
    assert "envelope ±X e−σt" in found["names"]
    assert found["cut"] == []  # was: "e−σt" cut to "e−c" at the legend's edge
    assert sorted(found["vertices"]) == sorted(samples)  # every sample drawn, none left out


def test_the_csv_is_named_after_the_system_and_records_it(wide_page, app_url):
    open_drawn(wide_page, f"{app_url}/time_response?{SYSTEM}")
    with wide_page.expect_download() as download_info:
        wide_page.get_by_role("button", name="Download t, x, v, a as CSV").click()
    download = download_info.value
    assert download.suggested_filename == "time-response_m=1_k=8_c=1_x0=0.3_v0=0.5.csv"
    text = open(download.path(), encoding="utf-8").read()
    table = pd.read_csv(io.StringIO(text), comment="#")
    assert list(table.columns) == ["t (s)", "x (m)", "v (m/s)", "a (m/s^2)"]
    assert table["x (m)"][0] == 0.3 and table["v (m/s)"][0] == 0.5
    header = dict(
        line[2:].split(" = ", 1) for line in text.splitlines() if " = " in line and line[0] == "#"
    )
    assert header["m"] == "1.0 kg" and header["k"] == "8.0 N/m" and header["c"] == "1.0 N s/m"
    (link,) = [line.removeprefix("# link: ") for line in text.splitlines() if "# link:" in line]
    shown = urlsplit(wide_page.url)
    assert urlsplit(link).path == shown.path
    assert dict(parse_qsl(urlsplit(link).query)) == dict(parse_qsl(shown.query))
    assert {"m": "1", "k": "8", "c": "1"}.items() <= dict(parse_qsl(urlsplit(link).query)).items()


def _amplification(beta: float, zeta: float) -> float:
    """k|H| = 1/√((1 − β²)² + (2ζβ)²), evaluated in mpmath at 30 digits."""
    with mpmath.workdps(30):
        b, z = mpmath.mpf(beta), mpmath.mpf(zeta)
        return float(1 / mpmath.sqrt((1 - b**2) ** 2 + (2 * z * b) ** 2))


def _lag_degrees(beta: float, zeta: float) -> float:
    """ψ = atan2(2ζβ, 1 − β²) in degrees, in mpmath."""
    with mpmath.workdps(30):
        b, z = mpmath.mpf(beta), mpmath.mpf(zeta)
        return float(mpmath.degrees(mpmath.atan2(2 * z * b, 1 - b**2)))


def test_the_frequency_charts_png_leaves_its_slider_out_and_its_csv_holds_the_curves(
    wide_page, app_url, artifacts_dir
):
    open_with_tools(wide_page, f"{app_url}/frequency_response")
    chart = wide_page.locator("[data-testid=stPlotlyChart]").first
    chart.hover()
    exported = wide_page.evaluate(EXPORTED_JS)
    assert exported["controls"] == 0  # the ζ slider stays on the page
    assert any(name.startswith("chart slider") for name in exported["shown"])
    assert not any(name.startswith("chart slider") for name in exported["names"])
    assert exported["title"].startswith(
        "<b>Frequency response: m = 2 kg, k = 8 N/m, c = 1 N·s/m</b>"
    )
    with wide_page.expect_download() as download_info:
        chart.locator(".modebar-btn[data-title*='PNG' i]").click()
    png = download_info.value
    assert png.suggested_filename == "frequency-response_m=2_k=8_c=1.png"
    png.save_as(artifacts_dir / "export-frequency-response.png")
    assert _png_size(open(png.path(), "rb").read()) == (
        2 * exported["width"],
        2 * exported["height"],
    )

    with wide_page.expect_download() as download_info:
        chart.locator(".modebar-btn.sdof-csv").click()
    csv = download_info.value
    assert csv.suggested_filename == "frequency-response_m=2_k=8_c=1.csv"
    text = open(csv.path(), encoding="utf-8").read()
    # The page's controls alone: the frequency response does not depend on x0 and v0.
    assert exports.header_values(text) == {"m": 2.0, "k": 8.0, "c": 1.0, "P0": 0.0, "omega": 1.5}
    assert "x0=" not in text and "v0=" not in text
    names, *rows = list(
        csv_module.reader(line for line in text.splitlines() if not line.startswith("#"))
    )
    assert not [name for name in names if "chart slider" in name], names
    assert "this system (sidebar), ζ = 0.125: k|H| (–)" in names, names
    beta = "frequency ratio β = ω/ωₙ"
    gain = names.index("this system (sidebar), ζ = 0.125: k|H| (–)")
    lag = names.index("this system (sidebar), ζ = 0.125: lag ψ (°)")
    family = [name for name in names if name.startswith("paper's family")]
    assert len(set(family)) == 20  # each curve of the family named by its ζ
    assert "paper's family ζ = 0.1 … 1.0 (ζ = 0.1): k|H| (–)" in family
    zeta = 1 / (2 * (2 * 8) ** 0.5)  # c / (2√(km)) = 0.125
    for column, exact in [(gain, _amplification), (lag, _lag_degrees)]:
        # a curve's x is the nearest column before it that holds an x
        x_column = max(i for i in range(column) if names[i] == beta)
        points = [(float(row[x_column]), float(row[column])) for row in rows if row[column]]
        assert len(points) > 200, names[column]
        for b, y in points:
            # the curves travel as float32: 2e-6 of the value covers β's and y's rounding
            assert y == pytest.approx(exact(b, zeta), rel=2e-6, abs=1e-9), (names[column], b)
