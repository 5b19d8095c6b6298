"""Downloads from the browser: the toolbar's PNG of a chart and the time page's CSV, each named
after the page and the system; the PNG reads as the chart does, the CSV records the system."""

from __future__ import annotations

import io
import struct
from urllib.parse import parse_qsl, urlsplit

import pandas as pd
import pytest
from browser_pages import open_drawn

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


@pytest.fixture
def wide_page(browser):
    context = browser.new_context(viewport=WIDE, accept_downloads=True)
    yield context.new_page()
    context.close()


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])  # IHDR: width, height


def test_the_charts_png_is_named_after_the_system_and_reads_as_on_screen(
    wide_page, browser, app_url, artifacts_dir
):
    open_drawn(wide_page, f"{app_url}/time_response?{SYSTEM}")
    chart = wide_page.locator("[data-testid=stPlotlyChart]").first
    chart.hover()
    with wide_page.expect_download() as download_info:
        chart.locator(".modebar-btn[data-title*='PNG' i]").click()
    download = download_info.value
    assert download.suggested_filename == "time-response_m=1_k=8_c=1_x0=0.3_v0=0.5.png"
    saved = artifacts_dir / "export-time-response.png"
    download.save_as(saved)
    box = chart.locator(".main-svg").first.bounding_box()
    width, height = _png_size(saved.read_bytes())  # at twice the chart's size (within a px)
    assert abs(width - 2 * box["width"]) < 2 and abs(height - 2 * box["height"]) < 2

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
