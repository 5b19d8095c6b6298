"""The Identify page says which damping explains the record, and draws ζ against amplitude."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from plotly_spec import decode, figure
from streamlit.testing.v1 import AppTest

from sdofweb import friction
from sdofweb.oscillator import Oscillator

ROOT = Path(__file__).resolve().parents[2]
G = 9.80665
OMEGA_N = 2 * math.pi * 1.5
T = np.arange(0, 20, 0.005)


def _text(y: np.ndarray) -> str:
    return "time (s),x (m)\n" + "".join(f"{a:.3f},{b:.8g}\n" for a, b in zip(T, y, strict=True))


@pytest.fixture(scope="module")
def page() -> AppTest:
    at = AppTest.from_file(str(ROOT / "app.py"), default_timeout=30).run()
    at.switch_page(str(ROOT / "pages" / "identify.py")).run()
    at.radio(key="source").set_value("paste").run()
    return at


def _damping(at: AppTest) -> tuple[dict, str]:
    assert not at.exception, [e.value for e in at.exception]
    (chart,) = [c for c in at.get("plotly_chart") if c.proto.id.endswith("damping_chart")]
    spec = figure(chart.proto.spec)
    verdict = next(c.value for c in at.caption if c.value.startswith("The crests above a tenth"))
    return spec, verdict


def test_dry_friction_is_said_with_mu_and_zeta_grows_on_the_chart(page):
    mu = 0.01
    osc = Oscillator(m=1.0, k=OMEGA_N**2, c=0.0)
    response = friction.coulomb_free_response(osc, friction=mu * G, x0=0.05, v0=0.0, t=T)
    page.text_area(key="paste").input(_text(response.x)).run()
    spec, verdict = _damping(page)
    assert "Dry (Coulomb) friction explains the record better" in verdict
    # By hand: crests fall by 4F/k = 4 μ g / ωn² a cycle, so μ comes back from the drop.
    shown_mu = float(re.search(r"μ = \(F/k\) ωn²/g = ([0-9.e-]+)\.", verdict).group(1))
    assert shown_mu == pytest.approx(mu, rel=0.01, abs=0)
    points = spec["data"][0]
    amplitude, zeta = decode(points["x"]), decode(points["y"])
    order = np.argsort(amplitude)
    assert zeta[order][0] > 3 * zeta[order][-1]  # ζ at the smallest amplitude ≫ at the largest
    assert spec["layout"]["xaxis"]["title"]["text"] == "amplitude of the crests (m)"
    assert spec["layout"]["yaxis"]["title"]["text"] == "damping ratio ζ (–)"


def test_viscous_damping_is_said_for_an_exponential_decay(page):
    zeta = 0.02
    y = 0.05 * np.exp(-zeta * OMEGA_N * T) * np.cos(OMEGA_N * math.sqrt(1 - zeta**2) * T)
    page.text_area(key="paste").input(_text(y)).run()
    spec, verdict = _damping(page)
    assert "Viscous damping explains the record better" in verdict
    assert "μ" not in verdict
    flat = decode(spec["data"][1]["y"])
    # ζ / √(1 − ζ²) from crests a cycle apart, by hand; the flat line is the fit's ζ.
    assert flat[0] == pytest.approx(zeta, rel=2e-3, abs=0)
    assert np.median(decode(spec["data"][0]["y"])) == pytest.approx(
        zeta / math.sqrt(1 - zeta**2), rel=5e-3, abs=0
    )
