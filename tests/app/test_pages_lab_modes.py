"""The Identify page fits a record of two modes around the strongest, says so, and offers the
other mode."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from streamlit.testing.v1 import AppTest

ROOT = Path(__file__).resolve().parents[2]
T = np.arange(0, 8, 1 / 1000)


def _mode(amplitude, f_n, zeta):
    omega = 2 * math.pi * f_n
    return amplitude * np.exp(-zeta * omega * T) * np.cos(omega * math.sqrt(1 - zeta**2) * T)


def test_two_modes_are_fitted_one_at_a_time():
    y = _mode(1.0, 5.0, 0.01) + _mode(0.6, 31.35, 0.004)
    text = "time (s),x (m)\n" + "".join(f"{a:.3f},{b:.7g}\n" for a, b in zip(T, y, strict=True))
    at = AppTest.from_file(str(ROOT / "app.py"), default_timeout=30).run()
    at.switch_page(str(ROOT / "pages" / "identify.py")).run()
    at.radio(key="source").set_value("paste").run()
    at.text_area(key="paste").input(text).run()
    assert not at.exception and not at.error
    (said,) = [i.value for i in at.info if i.value.startswith("Band-pass")]
    assert "holds 2 modes" in said and "mode at 5.005 Hz" in said
    chart_caption = next(
        c.value for c in at.caption if c.value.startswith("The record, the window")
    )
    # The mode written into the record: ζ = 0.01 and ωn = 2π·5 = 31.42 rad/s.
    assert "ζ = 0.0099" in chart_caption or "ζ = 0.01" in chart_caption
    assert "ωn = 31.42 rad/s" in chart_caption
    choice = at.selectbox(key="mode")
    assert choice.label == "The record holds 2 modes: fit which?"
    (other,) = [o for o in choice.options if "31.3" in o]
    choice.select(other).run()
    assert not at.exception and not at.error
    chart_caption = next(
        c.value for c in at.caption if c.value.startswith("The record, the window")
    )
    omega = float(chart_caption.split("ωn = ")[1].split(" rad/s")[0])
    zeta = float(chart_caption.split("ζ = ")[1].split(",")[0])
    assert omega == pytest.approx(2 * math.pi * 31.35, rel=1e-3, abs=0)
    assert zeta == pytest.approx(0.004, rel=0.02, abs=0)
    assert any("as asked" in i.value for i in at.info)


def test_hum_taken_out_before_the_fit_is_said_on_the_page():
    """A 2 Hz decay (ζ = 0.02, sampled at 200 Hz) under a 50 Hz hum of 30 % of its swing: the
    page fits it with the hum subtracted and says so (it showed only band-pass notes)."""
    omega = 2 * math.pi * 2.0
    t = np.arange(0.0, math.log(20) / (0.02 * omega), 1 / 200)  # down to 5 % of the swing
    y = np.exp(-0.02 * omega * t) * np.cos(omega * math.sqrt(1 - 0.02**2) * t - 0.3)
    y += np.random.default_rng(7).normal(0.0, 0.01, t.size)  # the sensor's own 1 %
    y += 0.3 * np.sin(2 * math.pi * 50.0 * t + 1.0)
    text = "time (s),x (m)\n" + "".join(f"{a:.3f},{b:.7g}\n" for a, b in zip(t, y, strict=True))
    at = AppTest.from_file(str(ROOT / "app.py"), default_timeout=30).run()
    at.switch_page(str(ROOT / "pages" / "identify.py")).run()
    at.radio(key="source").set_value("paste").run()
    at.text_area(key="paste").input(text).run()
    assert not at.exception and not at.error
    (said,) = [i.value for i in at.info if i.value.startswith("Before the fit")]
    assert "mains hum" in said
    chart_caption = next(
        c.value for c in at.caption if c.value.startswith("The record, the window")
    )
    zeta = float(chart_caption.split("ζ = ")[1].split(",")[0])
    assert zeta == pytest.approx(0.02, rel=0.05, abs=0)
