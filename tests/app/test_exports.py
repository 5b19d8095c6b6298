"""Downloads say what system they come from: the CSV's header block, read back by pandas and numpy,
and the names of the CSV and of every chart's PNG (AppTest)."""

from __future__ import annotations

import io
import json
import re
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

import numpy as np
import pandas as pd
import pytest
from streamlit.testing.v1 import AppTest

from sdofweb.app import _exports as exports
from sdofweb.app import _query, charts, parameters
from sdofweb.app.charts import _base as base
from sdofweb.app.parameters import Config
from sdofweb.app.ui import shell

ROOT = Path(__file__).resolve().parents[2]
APP = str(ROOT / "app.py")
LINK = "http://192.168.1.20:8501/time_response?damping_mode=zeta&m=0.5&zeta=0.02&x0=-0.1&P0=3"
#: A system with no value a default could stand in for (ζ given, so c is derived).
CONFIG = Config(
    damping_mode="zeta", m=0.5, k=1234.5, zeta=0.02, x0=-0.1, v0=0.25, P0=3.0, omega=7.0
)
UNITS = {"m": "kg", "k": "N/m", "c": "N s/m", "x0": "m", "v0": "m/s", "P0": "N", "omega": "rad/s"}


@pytest.fixture(scope="module")
def csv_text() -> str:
    return exports.time_series_csv(CONFIG.response(), CONFIG, LINK).decode()


def test_pandas_reads_the_csv_with_its_columns_and_every_float_exact(csv_text):
    response = CONFIG.response()
    table = pd.read_csv(io.StringIO(csv_text), comment="#")
    assert list(table.columns) == ["t (s)", "x (m)", "v (m/s)", "a (m/s^2)"]
    for column, name in zip(table.columns, "txva", strict=True):
        np.testing.assert_array_equal(table[column].to_numpy(), getattr(response, name))


def test_numpy_reads_the_csv_with_the_skiprows_it_states(csv_text):
    (stated,) = re.findall(r'numpy\.loadtxt\(path, delimiter=",", skiprows=(\d+)\)', csv_text)
    table = np.loadtxt(io.StringIO(csv_text), delimiter=",", skiprows=int(stated))
    response = CONFIG.response()
    assert table.shape == (response.t.size, 4)
    for column, name in enumerate("txva"):
        np.testing.assert_array_equal(table[:, column], getattr(response, name))


def test_the_header_block_records_the_system_with_units_and_the_link(csv_text):
    header = [line for line in csv_text.splitlines() if line.startswith("#")]
    recorded = {}
    for line in header:
        found = re.fullmatch(r"# (\w+) = (\S+) (.+)", line)
        if found:
            recorded[found[1]] = (float(found[2]), found[3])
    oscillator = CONFIG.oscillator
    expected = {
        "m": 0.5,
        "k": 1234.5,
        "c": 0.02 * 2.0 * np.sqrt(1234.5 * 0.5),  # ζ c_c, c_c = 2√(km)
        "x0": -0.1,
        "v0": 0.25,
        "P0": 3.0,
        "omega": 7.0,
    }
    assert set(recorded) == set(expected)
    for name, value in expected.items():
        assert recorded[name][0] == pytest.approx(value, rel=1e-15, abs=0.0), name
        assert recorded[name][1] == UNITS[name], name
    assert recorded["c"][0] == oscillator.c  # the exact value, not a rounded one
    assert f"# link: {LINK}" in header
    assert all(line.isascii() for line in header if not line.startswith("# link"))


def test_file_names_follow_the_page_the_chart_and_the_system():
    free, forced = Config(m=1.0, k=8.0, c=1.0), Config(m=1.0, k=1.0, c=0.0, P0=0.1, omega=0.9)
    stem = exports.file_stem
    assert stem("time_response", "time_chart", free, exports.FORCED) == "time-response_m=1_k=8_c=1"
    assert stem("time_response", None, free, exports.FORCED) == "time-response_m=1_k=8_c=1"
    assert (
        stem("forced_vibration", "lag_chart", forced, exports.FORCED)
        == "forced-vibration_lag_m=1_k=1_c=0_P0=0.1_omega=0.9"
    )
    assert (  # a page without P0 and ω does not name them
        stem("damping_regimes", "locus_chart", forced, exports.SYSTEM)
        == "damping-regimes_locus_m=1_k=1_c=0"
    )
    assert stem("identify", "decay_chart", forced, frozenset()) == "identify_decay"
    assert (  # where the start is drawn, x0 and v0 name the file too
        stem(
            "energy_phase", "energy_chart", Config(x0=-0.25, v0=0.0), exports.FORCED | {"x0", "v0"}
        )
        == "energy-phase_m=2_k=8_c=1_x0=-0.25_v0=0"
    )
    assert stem("stiffness_elements", "springs_chart", free, {"m"}) == "stiffness-elements_springs"
    assert stem("time_response", "time_chart", Config(m=1 / 3), exports.SYSTEM).startswith(
        "time-response_m=0.3333_"
    )
    assert (  # ζ given: c is the oscillator's
        stem("time_response", None, Config(damping_mode="zeta", m=2, k=8, zeta=0.5), exports.SYSTEM)
        == "time-response_m=2_k=8_c=4"
    )


def _image_options(at: AppTest) -> list[dict]:
    return [
        json.loads(chart.proto.config)["toImageButtonOptions"] for chart in at.get("plotly_chart")
    ]


@pytest.mark.parametrize(
    ("query", "page", "names"),
    [
        ({"m": "1"}, None, ["time-response_m=1_k=8_c=1_x0=0.3_v0=0.5"]),
        (
            {"preset": "beats"},
            "pages/forced_vibration.py",
            [
                "forced-vibration_m=1_k=1_c=0_x0=0_v0=0_P0=0.1_omega=0.9",
                "forced-vibration_lag_m=1_k=1_c=0_x0=0_v0=0_P0=0.1_omega=0.9",
                "forced-vibration_transmissibility_m=1_k=1_c=0_x0=0_v0=0_P0=0.1_omega=0.9",
                "forced-vibration_base_m=1_k=1_c=0_x0=0_v0=0_P0=0.1_omega=0.9",
            ],
        ),
        ({}, "pages/identify.py", ["identify_decay", "identify_damping"]),
    ],
)
def test_every_charts_png_is_named_after_its_page_and_system(query, page, names):
    at = AppTest.from_file(APP, default_timeout=30)
    for name, value in query.items():
        at.query_params[name] = value
    at.run()
    if page is not None:
        at.switch_page(page).run()
    assert not at.exception
    options = _image_options(at)
    assert [option["filename"] for option in options] == names
    assert all(option["scale"] == 2 for option in options)


def test_the_presets_system_names_the_files_of_the_page_it_is_for():
    """The preset's values reach the name exactly as the sidebar holds them."""
    preset = parameters.PRESETS_BY_KEY["fig-5.2"]
    stem = exports.file_stem("damping_regimes", "regimes_chart", preset.config, exports.SYSTEM)
    assert stem == "damping-regimes_m=2_k=288_c=48"


def test_figures_name_local_fonts_only_and_draw_every_sample():
    """The toolbar's PNG draws the figure's SVG as an image, where the page's web font (Source
    Sans) never loads; and Plotly's line simplification shows as corners at the PNG's scale 2.
    tests/browser/test_exports.py looks at the exported image itself."""
    config = Config(P0=1.0, omega=3.0)
    spec = charts.time_response_figure(config.response(), parts=True).to_dict()
    fonts = {spec["layout"]["font"]["family"], spec["layout"]["hoverlabel"]["font"]["family"]}
    assert fonts == {base.FONT_FAMILY} and "Source Sans" not in json.dumps(spec)
    assert base.FONT_FAMILY.endswith(", sans-serif")
    assert len(spec["data"]) == 5 and all(
        trace["line"]["simplify"] is False for trace in spec["data"]
    )


@pytest.mark.parametrize(
    "page", ["pages/time_response.py", "pages/forced_vibration.py", "pages/energy_phase.py"]
)
def test_every_page_of_the_sidebars_motion_offers_its_csv(page):
    """The pages that draw x(t) of the sidebar's system: the same button, the same header block
    (:func:`exports.time_series_csv`), the file named after the page and the system."""
    at = AppTest.from_file(APP, default_timeout=30).run()
    at.switch_page(str(ROOT / page)).run()
    assert not at.exception
    buttons = [
        b for b in at.get("download_button") if b.proto.label == "Download t, x, v, a as CSV"
    ]
    assert len(buttons) == 1


def test_every_chart_gives_its_exports_a_title_a_caption_and_the_header_block():
    """What the browser writes into a chart's PNG and CSV (``chart_tools.js``), on every page:
    the page's title with the system where the page shows it, the chart's own caption, and the
    CSV's header block, whose system :func:`exports.header_values` reads back."""
    at = AppTest.from_file(APP, default_timeout=60).run()
    seen, driven = 0, False
    for entry in shell.PAGES:  # in the navigation's order, in one session
        at.switch_page(entry.path).run()
        assert not at.exception, entry.path
        driven = driven or entry.url_path == "forced_vibration"  # it loads P0 = 1.2 N
        shows_system = exports.SYSTEM <= set(entry.controls)
        captions = [caption.value for caption in at.caption]
        heading = at.title[0].value if at.title else entry.title
        for options in _image_options(at):
            seen += 1
            told = options["sdofweb"]
            assert told["caption"] in captions, (entry.path, told["caption"])
            header = told["header"]
            assert header[0] == f"# sdofweb chart data: {told['title']}"
            link = re.fullmatch(r"# link: (\S*/" + entry.url_path + r"(\?\S+)?)", header[-1])
            assert link, header[-1]
            # The link and the block hold the page's controls alone: one it greys out changes
            # nothing it shows (tests/app/test_page_controls.py).
            linked = {parameters.control_of(name) for name in parse_qs(urlsplit(link[1]).query)}
            pages_own = {"damping_mode", *_query.PAGE_PARAMETERS}
            assert linked - pages_own <= set(entry.controls), entry.path
            if shows_system:  # the default system, named and recorded
                assert told["title"] == f"{heading}: " + ", ".join(
                    ["m = 2 kg", "k = 8 N/m", "c = 1 N·s/m"]
                    + ["x₀ = 0.3 m", "v₀ = 0.5 m/s"] * ("x0" in entry.controls)
                    + ["P₀ = 1.2 N", "ω = 1.5 rad/s"] * (driven and "P0" in entry.controls)
                ), entry.path
                system = {"m": 2.0, "k": 8.0, "c": 1.0, "x0": 0.3, "v0": 0.5, "omega": 1.5}
                system["P0"] = 1.2 if driven else 0.0
                shown = {
                    q: v for q, v in system.items() if parameters.control_of(q) in entry.controls
                }
                assert exports.header_values("\n".join(header)) == shown, entry.path
            else:  # the sidebar's system is not what these charts show: none is named
                assert told["title"] in (entry.title, heading)
                assert exports.header_values("\n".join(header)) == {}
    assert seen >= 20  # charts on 12 pages
