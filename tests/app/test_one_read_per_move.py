"""A sidebar slider move reads the configuration once and builds the system once; the Forced page
keeps its swept motions, the same for every ω; a force of frequency 0 is no force, on every page
that says so."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest
from streamlit.testing.v1 import AppTest

from sdofweb import energy, oscillator
from sdofweb.app import parameters
from sdofweb.app.charts import sweep
from sdofweb.app.charts import teaching as charts_teaching
from sdofweb.app.ui import _memo

ROOT = Path(__file__).resolve().parents[2]
APP = str(ROOT / "app.py")


def visit(page: str | None = None, query: dict[str, str] | None = None) -> AppTest:
    at = AppTest.from_file(APP, default_timeout=30)
    for name, value in (query or {}).items():
        at.query_params[name] = value
    at.run()
    if page is not None:
        at.switch_page(page).run()
    assert not at.exception, [e.value for e in at.exception]
    return at


@pytest.fixture
def built(monkeypatch) -> Counter:
    """Counts the Config and Oscillator objects made (by each class's __init__ or __post_init__)."""
    counts: Counter = Counter()
    for cls, method in ((parameters.Config, "__init__"), (oscillator.Oscillator, "__post_init__")):
        original = getattr(cls, method)

        def counting(self, *args, _original=original, _name=cls.__name__, **kwargs):
            counts[_name] += 1
            return _original(self, *args, **kwargs)

        monkeypatch.setattr(cls, method, counting)
    return counts


@pytest.mark.parametrize(
    ("name", "page"), [("c", None), ("x0", None), ("k", "pages/energy_phase.py")]
)
def test_a_slider_move_builds_one_configuration_and_one_system(built, name, page):
    """The sidebar's callback reads the configuration, and the fragments it reruns (the slider,
    the damping line, the duration, the page) share it, its oscillator built once."""
    at = visit(page)
    log_scale = parameters.QUANTITIES[name].log_scale
    for value in (2.0, 2.5) if log_scale else (0.25, 0.3):
        built.clear()
        slider = at.select_slider(key=name) if log_scale else at.slider(key=name)
        slider.set_value(value).run()
        assert not at.exception, [e.value for e in at.exception]
        assert at.session_state[name] == value
        assert built == Counter(Config=1, Oscillator=1), (name, value, built)


def test_the_forced_page_keeps_its_swept_motions_for_every_omega(monkeypatch):
    _memo.SHARED.clear()
    at = visit("pages/forced_vibration.py", {"P0": "1", "omega": "1.5"})
    calls: list[int] = []
    original = energy.motion
    monkeypatch.setattr(
        energy, "motion", lambda *a, **k: calls.append(k["t"].size) or original(*a, **k)
    )
    for omega in (1.2, 2.0, 2.5, 3.0, 4.0):
        at.select_slider(key="omega").set_value(omega).run()
        assert not at.exception, [e.value for e in at.exception]
    swept = sum(1 for size in calls if size == 401)  # the sweep's 401 samples
    # the page's first run computed the 18 round steps' motions (kept from a second request
    # on), the first move computes and keeps them, the other four find them; each move computes
    # the sidebar's own β beside them when it is not a round step
    omega_n = parameters.Config().oscillator.omega_n
    own = sum(
        1
        for omega in (1.2, 2.0, 2.5, 3.0, 4.0)
        if not any(sweep.reads_the_same(b, omega / omega_n) for b in charts_teaching.SWEEP_BETAS)
    )
    assert swept == 18 + own, calls
    _memo.SHARED.clear()


def test_a_force_at_zero_frequency_is_no_force():
    """P0 sin(0 t) = 0: the response is the free one, and the pages say no force acts."""
    config = parameters.Config(P0=5.0, omega=0.0)
    assert not config.forced
    free = parameters.Config(P0=0.0, omega=0.0).response()
    assert (config.response().x == free.x).all()
    assert parameters.Config(P0=5.0, omega=1e-9).forced
    assert not parameters.Config(P0=0.0, omega=3.0).forced
    at = visit(None, {"P0": "2", "omega": "0"})
    at.switch_page("pages/forced_vibration.py").run()
    # the page opens driven, so the sidebar gets a frequency and the notice says ω was 0
    assert any("ω was 0" in info.value for info in at.info), [i.value for i in at.info]
    at.session_state["omega"] = at.session_state["omega_exact"] = 0.0  # set back to 0 here
    at.run()
    assert any("No force acts" in info.value for info in at.info), [i.value for i in at.info]
    energy_page = visit("pages/energy_phase.py", {"P0": "2", "omega": "0"})
    labels = [metric.label for metric in energy_page.metric]
    assert "initial energy E₀" in labels
    assert not any(label.startswith("work of the force") for label in labels), labels
