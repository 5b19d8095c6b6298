"""Every chart of the heavier pages sends under 150 kB of JSON, on the defaults and every preset.

A chart's JSON is what ``st.plotly_chart`` sends to the browser (``fig.to_json()``); above about
150 kB a phone on a slow link waits visibly for each rerun.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from streamlit.testing.v1 import AppTest

from sdofweb.app.parameters import PRESETS
from sdofweb.examples import example_names

ROOT = Path(__file__).resolve().parents[2]
LIMIT = 150_000  # characters of JSON per chart
SIDEBAR_PAGES = (
    "forced_vibration",
    "beams",
    "hysteretic_damping",
    "energy_phase",
    "animation",
    "damping_regimes",
    "frequency_response",
)


def _start(page: str) -> AppTest:
    at = AppTest.from_file(str(ROOT / "app.py"), default_timeout=60).run()
    at.switch_page(str(ROOT / "pages" / f"{page}.py")).run()
    return at


def _sizes(at: AppTest) -> dict[str, int]:
    assert not at.exception, [e.value for e in at.exception]
    return {
        chart.proto.id.split("-")[-1]: len(chart.proto.spec) for chart in at.get("plotly_chart")
    }


@pytest.mark.parametrize("page", SIDEBAR_PAGES)
def test_charts_stay_small_on_the_defaults_and_every_preset(page):
    at = _start(page)
    sizes = {"defaults": _sizes(at)}
    for preset in PRESETS:
        at.selectbox(key="preset").set_value(preset.key).run()
        sizes[preset.key] = _sizes(at)
    assert any(sizes.values())  # the charts were drawn
    too_big = {
        (setting, key): size
        for setting, charts in sizes.items()
        for key, size in charts.items()
        if size >= LIMIT
    }
    assert not too_big


def test_decay_chart_stays_small_for_every_example_record():
    at = _start("identify")
    sizes = {}
    for name in example_names():
        at.selectbox(key="example").set_value(name).run()
        sizes[name] = _sizes(at)["decay_chart"]
    assert not {name: size for name, size in sizes.items() if size >= LIMIT}, sizes
