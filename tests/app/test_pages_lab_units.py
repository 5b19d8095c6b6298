"""What the Identify page says is identified for each unit measured: ωn and ζ always, k and c
from a mass for a translation, κ and c from a moment of inertia for a rotation, and neither
(with why) for a voltage or counts."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from streamlit.testing.v1 import AppTest

import sdofweb
from sdofweb.app.content import lab as content_lab

ROOT = Path(__file__).resolve().parents[2]
ENTRY = str(ROOT / "app.py")
IDENTIFY = str(ROOT / "pages" / "identify.py")

F_TRUE, ZETA_TRUE = 1.5, 0.02  # Hz, –: the decay written into every file below
T = np.arange(1500) * 0.01
W_D = 2 * math.pi * F_TRUE * math.sqrt(1 - ZETA_TRUE**2)
SHAPE = np.exp(-ZETA_TRUE * 2 * math.pi * F_TRUE * T) * np.cos(W_D * T)


def _text(header: str, values: np.ndarray) -> str:
    return header + "\n" + "".join(f"{a:.2f},{b:.7g}\n" for a, b in zip(T, values, strict=True))


@pytest.fixture(scope="module")
def page() -> AppTest:
    at = AppTest.from_file(ENTRY, default_timeout=30).run()
    at.switch_page(IDENTIFY).run()
    at.radio(key="source").set_value("paste").run()
    return at


def _paste(at: AppTest, text: str) -> dict[str, str]:
    at.text_area(key="paste").input(text).run()
    assert not at.exception, [e.value for e in at.exception]
    assert not at.error
    return {metric.label: metric.value for metric in at.metric}


def _number(shown: str) -> float:
    return float(shown.split()[0])


def test_an_angle_gives_the_torsional_stiffness_from_a_moment_of_inertia(page):
    metrics = _paste(page, _text("time (s),angle (°)", 20.0 * SHAPE))
    assert "Torsional stiffness κ and damping c from a moment of inertia" in [
        h.value for h in page.subheader
    ]
    assert not any("N/m" in value for value in metrics.values())
    assert not [b for b in page.button if b.key == "load_sidebar"]
    page.number_input(key="known_J").set_value(0.02).run()
    metrics = {metric.label: metric.value for metric in page.metric}
    # By hand: κ = J ωn² and c = 2 ζ J ωn, with ωn = 2π·1.5 rad/s and ζ = 0.02 as written.
    omega_n = 2 * math.pi * F_TRUE
    kappa = metrics["torsional stiffness κ = J ωₙ²"]
    assert kappa.endswith(" N·m/rad")
    assert _number(kappa) == pytest.approx(0.02 * omega_n**2, rel=1e-3, abs=0)
    damping = metrics["damping c = 2ζ√(κJ)"]
    assert damping.endswith(" N·m·s/rad")
    assert _number(damping) == pytest.approx(2 * ZETA_TRUE * 0.02 * omega_n, rel=2e-2, abs=0)
    assert metrics["moment of inertia J"] == "0.02 kg·m²"
    assert any("not N/m and N·s/m" in c.value for c in page.caption)


@pytest.mark.parametrize(
    ("header", "scale", "said"),
    [
        ("time (s),U (V)", 0.8, "a voltage in V"),
        ("t (s),encoder (counts)", 400, "a signal in counts"),
    ],
    ids=["volts", "counts"],
)
def test_volts_and_counts_give_zeta_and_omega_n_but_no_k_or_c(page, header, scale, said):
    text = _text(header, scale * SHAPE + (1.2 if scale < 1 else 2000))
    metrics = _paste(page, text)
    assert metrics == {}
    assert "Stiffness and damping coefficient: not from this record" in [
        h.value for h in page.subheader
    ]
    (info,) = [i.value for i in page.info if "k and c are not shown" in i.value]
    assert said in info
    assert not [b for b in page.button if b.key == "load_sidebar"]
    fit = sdofweb.identify_file(text.encode()).result.identification.fit
    shown = "\n".join(m.value for m in page.markdown)
    assert content_lab.value_with_error(fit.zeta, fit.zeta_se) in shown
    assert fit.zeta == pytest.approx(ZETA_TRUE, rel=1e-3, abs=0)
    assert fit.f_n == pytest.approx(F_TRUE, rel=1e-4, abs=0)


def test_an_acceleration_with_g_gives_k_and_c_from_a_mass(page):
    # An accelerometer's reading with gravity: 1 g of offset beside the motion, in g.
    metrics = _paste(page, _text("time (s),a_z (g)", 1.0 + 0.3 * SHAPE))
    page.number_input(key="known_m").set_value(0.5).run()
    metrics = {metric.label: metric.value for metric in page.metric}
    omega_n = 2 * math.pi * F_TRUE
    assert _number(metrics["stiffness k = m ωₙ²"]) == pytest.approx(
        0.5 * omega_n**2, rel=1e-3, abs=0
    )
    assert metrics["stiffness k = m ωₙ²"].endswith(" N/m")
    assert [b for b in page.button if b.key == "load_sidebar"]


def test_a_long_record_is_decimated_and_the_page_says_so(page):
    t = np.arange(220_000) / 5000.0  # 44 s at 5 kHz of a 1.5 Hz decay: 3333 samples a cycle
    y = np.exp(-ZETA_TRUE * 2 * math.pi * F_TRUE * t) * np.cos(W_D * t)
    text = "time (s),x (mm)\n" + "".join(
        f"{a:.4f},{b:.6f}\n" for a, b in zip(t.tolist(), y.tolist(), strict=True)
    )
    _paste(page, text)
    (note,) = [i.value for i in page.info if "decimated by" in i.value]
    assert "220,000 samples" in note and "decimated by 2 to 110,000 samples" in note
    fit = sdofweb.identify_file(text.encode()).result.identification.fit
    shown = "\n".join(m.value for m in page.markdown)
    assert content_lab.value_with_error(fit.zeta, fit.zeta_se) in shown
    assert fit.zeta == pytest.approx(ZETA_TRUE, rel=1e-3, abs=0)
