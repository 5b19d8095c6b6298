"""The time window follows the system in the running app, until a duration is set by hand or by a
link; every expected window is worked out by hand in the comments."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from plotly_spec import figure, trace_xy
from streamlit.testing.v1 import AppTest

ROOT = Path(__file__).resolve().parents[2]
APP = str(ROOT / "app.py")


def start(query: dict[str, str] | None = None) -> AppTest:
    """The time page with the exact-value entries shown."""
    at = AppTest.from_file(APP, default_timeout=30)
    for name, value in (query or {}).items():
        at.query_params[name] = value
    at.run()
    at.session_state["exact_values"] = True
    at.run()
    assert not at.exception, [e.value for e in at.exception]
    return at


def type_in(at: AppTest, **values: float) -> None:
    """Type each value into its exact entry, as a visitor would, one rerun each."""
    for name, value in values.items():
        at.number_input(key=f"{name}_exact").set_value(value).run()
        assert not at.exception, [e.value for e in at.exception]


def drawn_until(at: AppTest) -> float:
    """The last time of the time page's displacement trace, in s."""
    t, _ = trace_xy(figure(at.get("plotly_chart")[0].proto.spec)["data"][0])
    return float(t[-1])


def window(at: AppTest) -> float:
    return at.session_state["duration"]


def test_the_default_window_is_a_round_20_s():
    at = start()
    # Fig. 4.1.1: σ = c/2m = 0.25 1/s, ln(100)/σ = 18.4 s, 5.8 damped periods: rounded up to 20 s.
    assert window(at) == 20.0 and drawn_until(at) == pytest.approx(20.0, abs=1e-12)
    assert at.session_state["duration_follows"] is True
    assert "duration" not in at.query_params


def test_a_stiff_system_gets_a_short_window():
    at = start()
    type_in(at, m=1.2, k=500.0, c=30.0)
    # ωn = 20.41 rad/s, ζ = 0.612, σ = 12.5 1/s: 1 % after 0.368 s, under one damped period
    # of 0.389 s: rounded up to 0.4 s (it was a spike in 29.98 s).
    assert window(at) == 0.4 and drawn_until(at) == pytest.approx(0.4, abs=1e-12)


def test_a_soft_heavy_system_gets_a_long_window():
    at = start()
    type_in(at, m=100.0, k=1.0)
    # ωn = 0.1 rad/s, ζ = 1/(2·10) = 0.05, σ = 0.005 1/s: 921 s, 14.6 damped periods of 62.9 s:
    # rounded up to 1000 s (29.98 s showed half a period).
    assert window(at) == 1000.0 and drawn_until(at) == pytest.approx(1000.0, abs=1e-9)


def test_an_overdamped_system_gets_the_slow_modes_decay():
    at = start({"m": "2", "k": "288", "c": "288", "x0": "0.1", "v0": "0"})
    # ζ = 288/48 = 6: slow root −12(6 − √35) = −1.0069 1/s, e^{−1.0069 t} = 1 % at 4.57 s: 5 s.
    assert window(at) == 5.0 and drawn_until(at) == pytest.approx(5.0, abs=1e-12)
    type_in(at, c=48.0)  # critical: ln(100)/ωn = 4.605/12 = 0.384 s: 0.4 s
    assert window(at) == 0.4


def test_a_duration_set_by_hand_stays_until_the_window_follows_again():
    at = start()
    type_in(at, duration=7.0)
    assert at.session_state["duration_follows"] is False
    type_in(at, m=100.0, k=1.0)
    assert window(at) == 7.0 and drawn_until(at) == pytest.approx(7.0, abs=1e-12)
    assert at.query_params["duration"] in ("7", ["7"])
    at.toggle(key="duration_follows").set_value(True).run()
    assert window(at) == 1000.0 and "duration" not in at.query_params


def test_a_duration_in_a_link_wins():
    at = start({"m": "100", "k": "1", "duration": "3"})
    assert window(at) == 3.0 and at.session_state["duration_follows"] is False
    type_in(at, k=4.0)
    assert window(at) == 3.0


def test_use_this_k_on_stiffness_elements_moves_the_window_too():
    at = start()
    at.switch_page(str(ROOT / "pages" / "stiffness_elements.py")).run()
    at.button(key="el_send").click().run()
    assert not at.exception, [e.value for e in at.exception]
    # The default steel cantilever: k = 3EI/l³ = 14375/3 N/m, m = 2 + 33/140 · 0.234 kg; with
    # c = 1 N·s/m, ωn = √(4791.7/2.0552) = 48.29 rad/s and ζ = 0.0050: 1 % only after 18.9 s,
    # so 15 damped periods, 15 · 0.1301 s = 1.95 s, rounded up to 2 s (29.98 s was 230 periods).
    assert at.session_state["k"] == pytest.approx(14375 / 3, rel=1e-12, abs=0.0)
    assert window(at) == 2.0
    at.switch_page(str(ROOT / "pages" / "time_response.py")).run()
    assert drawn_until(at) == pytest.approx(2.0, abs=1e-12)


def _displacement_axis_extent(at: AppTest) -> tuple[float, float]:
    """The largest |x| the displacement panel's axis holds and the largest |x| of the motion."""
    spec = figure(at.get("plotly_chart")[0].proto.spec)
    motion = float(np.max(np.abs(trace_xy(spec["data"][0])[1])))
    axis = spec["layout"]["yaxis"]
    if "range" in axis:
        return max(abs(value) for value in axis["range"]), motion
    on_axis = [trace for trace in spec["data"] if trace.get("yaxis", "y") == "y"]
    return max(float(np.max(np.abs(trace_xy(trace)[1]))) for trace in on_axis), motion


NEAR_CRITICAL = {"0.99": 0.99, "1 - 1e-9": 1.0 - 1e-9, "1": 1.0, "1 + 1e-9": 1.0 + 1e-9}


@pytest.mark.parametrize("zeta", NEAR_CRITICAL.values(), ids=NEAR_CRITICAL.keys())
def test_near_critical_damping_the_window_holds_the_motion(zeta):
    """m = k = 1, x0 = 0.3 m, v0 = 0.5 m/s: the window was 100 s at ζ = 0.99 and 10,000 s at
    1 − 1e-9 (the motion in the first of 2001 samples, "More periods than the chart can draw"
    for a motion that does not oscillate, the envelope ±1.8e4 e^{−t} setting the axis at 4.1e4
    times the motion), 5 s at 1. ln(100)/σ = 4.65 s at 0.99, 4.61 s at the others: 5 s."""
    at = start({"damping_mode": "zeta", "m": "1", "k": "1", "zeta": repr(zeta), "x0": "0.3"})
    assert window(at) == 5.0
    assert not [w.value for w in at.warning if "More periods" in w.value]
    # No crest of the motion meets the envelope in the window ("the crests decay inside
    # ±1.789e+04 e^(−1t) m" at 1 − 1e-9).
    assert not [c.value for c in at.caption if "crests decay inside" in c.value]
    axis, motion = _displacement_axis_extent(at)
    # Critically damped, (0.3 + 0.8 t) e^{−t} peaks at t = 0.625 s at 0.8 e^{−0.625} = 0.4282 m.
    assert motion == pytest.approx(0.4282, rel=5e-3, abs=0.0)
    assert axis <= 1.2 * motion


def test_a_heavily_overdamped_motion_draws_no_aliasing_warning():
    # ζ = 1000: slow root −1/(1000 + √(1e6 − 1)) = −5.0e-4 1/s, 1 % after 9210 s: 10,000 s,
    # 2001 samples and no oscillation at all.
    at = start({"m": "1", "k": "1", "c": "2000"})
    assert window(at) == 10000.0
    assert not [w.value for w in at.warning if "More periods" in w.value]


def test_a_fast_force_over_a_long_window_still_warns():
    # ω = 1e4 rad/s over 10,000 s: 1.6e7 periods in 2001 samples.
    at = start({"P0": "1", "omega": "10000", "duration": "10000"})
    assert [w.value for w in at.warning if "More periods" in w.value]
