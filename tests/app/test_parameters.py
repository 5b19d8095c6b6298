"""The app's configuration: defaults, ranges, presets and the URL parser."""

from __future__ import annotations

import dataclasses
import itertools
import math

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from sdofweb.app import parameters
from sdofweb.app._query import Ignored, parse_number, parse_query
from sdofweb.app.parameters import PRESETS, QUANTITIES, Config
from sdofweb.oscillator import Oscillator

PAPER_PRESETS = ("fig-4.1.1", "fig-5.2", "fig-6.1.2", "fig-7.1")


def test_defaults_are_the_papers_fig_4_1_1_system():
    config = Config()
    # The paper's section 4.1 script: m=2; k=8; c1=1; u(1)=.3; udot(1)=.5.
    assert (config.m, config.k, config.c, config.x0, config.v0) == (2.0, 8.0, 1.0, 0.3, 0.5)
    # Its window t = 0 .. 29.98 s is not a number a person reads: the window follows the system,
    # σ = c/2m = 0.25 1/s, so the envelope is at 1 % after ln(100)/0.25 = 18.4 s: 20 s.
    assert config.duration_follows and config.duration == 20.0
    assert config.P0 == 0.0 and not config.forced
    assert parameters.matching_preset(config).key == "fig-4.1.1"


@pytest.mark.parametrize(
    ("m", "k", "c", "window"),
    [
        # Stiff: ωn = √(500/1.2) = 20.41 rad/s, ζ = 30/(2√600) = 0.612, σ = 12.5 1/s; the envelope
        # is at 1 % after 4.605/12.5 = 0.368 s (under one damped period, 0.389 s: the overshoot
        # of e^{−πζ/√(1 − ζ²)} = 8.8 % at 0.19 s is in), rounded up to the grid: 0.4 s.
        (1.2, 500.0, 30.0, 0.4),
        # Near critical damping, m = k = 1: ln(100)/σ = 4.652 s at ζ = 0.99 and 4.605 s at
        # ζ = 1 − 1e-9, 1 and 1 + 1e-9 (|s₁| = 1 − 4.5e-5): all 5 s (they were 100 s, 10,000 s,
        # 5 s and 5 s: the damped period 2π/ωd, 44 s and 1.4e5 s, stretched the window).
        (1.0, 1.0, 1.98, 5.0),
        (1.0, 1.0, 2.0 * (1.0 - 1e-9), 5.0),
        (1.0, 1.0, 2.0, 5.0),
        (1.0, 1.0, 2.0 * (1.0 + 1e-9), 5.0),
        # Soft and heavy: ωn = 0.1 rad/s, ζ = 1/(2·10) = 0.05, σ = 0.005 1/s: 921 s (14.6 damped
        # periods of 62.9 s): 1000 s (the old fixed 29.98 s showed half a period).
        (100.0, 1.0, 1.0, 1000.0),
        # Soft, heavy and undamped: nothing decays, so the most periods, 15 · 2π/0.1 = 942 s.
        (100.0, 1.0, 0.0, 1000.0),
        # Overdamped, the paper's c = 288 of Fig. 5.2: ζ = 6, slow root
        # −ωn(ζ − √(ζ² − 1)) = −12(6 − √35) = −1.0069 1/s: 4.574 s, rounded up: 5 s.
        (2.0, 288.0, 288.0, 5.0),
        # Critically damped, ωn = 12 rad/s: ln(100)/12 = 0.384 s: 0.4 s.
        (2.0, 288.0, 48.0, 0.4),
        # Very lightly damped (ζ = 0.001): at most 15 periods of 2π/ωd, ωd = 2√(1 − 1e-6): 47.1 s.
        (2.0, 8.0, 0.008, 50.0),
    ],
)
def test_the_window_follows_the_system(m, k, c, window):
    osc = Oscillator(m=m, c=c, k=k)
    assert parameters.following_duration(osc) == window
    assert Config(m=m, k=k, c=c).duration == window
    assert window in parameters.slider_grid(QUANTITIES["duration"])  # a round number


@settings(max_examples=200, deadline=None)
@example(zeta=0.99, nudge=0.0101, k=1.0)  # 100 s against 5 s beyond ζ = 1 before
@example(zeta=1.0 - 1e-9, nudge=2e-9, k=1.0)  # 10,000 s against 5 s
@given(
    zeta=st.floats(min_value=0.3, max_value=3.0),
    nudge=st.floats(min_value=1e-12, max_value=1e-2),
    k=st.sampled_from([0.01, 1.0, 288.0, 1e5]),
)
def test_the_window_is_continuous_in_zeta(zeta, nudge, k):
    """ζ and ζ(1 + nudge), nudge up to 1 %: windows one grid step apart at most (the grid's
    widest step is ×4/3, 3 to 4 s and 6 to 8 s), through ζ = 1 too."""
    near, far = (Oscillator.from_zeta(m=1.0, k=k, zeta=z) for z in (zeta, zeta * (1 + nudge)))
    ratio = parameters.following_duration(near) / parameters.following_duration(far)
    assert 3.0 / 4.0 <= ratio <= 4.0 / 3.0


def test_the_window_stays_within_the_duration_range():
    # ωn = √(0.01/1000) = 0.00316 rad/s: 15 periods are 29,800 s, beyond the 10,000 s maximum.
    assert Config(m=1000.0, k=0.01, c=0.0).duration == QUANTITIES["duration"].maximum
    # ωn = √(1e5/0.01) = 3162 rad/s, critically damped: ln(100)/ωn = 1.5 ms, below the 0.01 s
    # minimum.
    stiff = Config(m=0.01, k=100_000.0, damping_mode="zeta", zeta=1.0)
    assert stiff.duration == QUANTITIES["duration"].minimum


def test_a_set_duration_wins_and_a_following_one_moves_with_the_system():
    manual = Config(duration=7.0)
    assert not manual.duration_follows and manual.duration == 7.0
    assert dataclasses.replace(manual, m=100.0).duration == 7.0
    following = dataclasses.replace(Config(), m=100.0, k=1.0)  # stays following
    assert following.duration_follows and following.duration == 1000.0
    assert "duration" not in Config().to_query()
    assert parse_query({"m": "100", "k": "1"}).config.duration == 1000.0
    linked = parse_query({"m": "100", "k": "1", "duration": "3"}).config
    assert (linked.duration, linked.duration_follows) == (3.0, False)


@pytest.mark.parametrize("preset", PRESETS, ids=lambda p: p.key)
def test_every_preset_lies_within_the_sidebar_ranges(preset):
    for name, quantity in QUANTITIES.items():
        assert quantity.contains(getattr(preset.config, name)), name
    assert preset.config.damping_mode in parameters.DAMPING_MODES
    assert parameters.matching_preset(preset.config) is preset
    assert preset.note.endswith(".")
    assert (preset.paper_error is not None) == (preset.key in PAPER_PRESETS)


def test_paper_presets_have_the_papers_numbers():
    by_key = parameters.PRESETS_BY_KEY
    fig52 = by_key["fig-5.2"].config
    # 2*sqrt(k m) = 2*sqrt(288*2) = 48: the script's b(2), critical damping.
    assert fig52.oscillator.regime == "critically damped"
    assert by_key["fig-5.2"].comparison_c == (288.0, 10.0)
    fig612 = by_key["fig-6.1.2"].config
    assert fig612.oscillator.zeta == pytest.approx(0.0395, abs=5e-5)  # the script's z = 0.0395
    assert fig612.duration / fig612.oscillator.period_n == pytest.approx(15.0)
    fig71 = by_key["fig-7.1"].config
    assert (fig71.m, fig71.k, fig71.oscillator.zeta) == (1.0, 1.0, pytest.approx(0.1))


def test_classroom_presets_sit_where_they_claim():
    by_key = parameters.PRESETS_BY_KEY
    beats, resonance = by_key["beats"].config, by_key["resonance"].config
    assert beats.oscillator.c == 0.0 and beats.omega != beats.oscillator.omega_n
    assert resonance.oscillator.c == 0.0 and resonance.omega == resonance.oscillator.omega_n
    light = by_key["light-damping-resonance"].config.oscillator
    assert light.quality_factor == pytest.approx(10.0)
    assert by_key["critical-damping"].config.oscillator.regime == "critically damped"


@pytest.mark.parametrize("quantity", [q for q in QUANTITIES.values() if q.log_scale], ids=str)
def test_log_grid_is_increasing_within_range_and_holds_1_2_5(quantity):
    grid = parameters.slider_grid(quantity)
    assert all(a < b for a, b in itertools.pairwise(grid))
    assert grid[0] >= quantity.minimum and grid[-1] <= quantity.maximum
    assert (grid[0] == 0.0) == (quantity.minimum == 0.0)
    for value in (1.0, 2.0, 5.0, 10.0):
        if quantity.minimum <= value <= quantity.maximum:
            assert value in grid
    positive = [g for g in grid if g > 0]
    ratios = [b / a for a, b in itertools.pairwise(positive)]
    assert max(ratios) <= 1.34  # log-like: no step wider than 4 to 3


def test_a_slider_offers_the_grid_near_its_value_and_decades_beyond():
    k = QUANTITIES["k"]
    options = parameters.slider_options(k, 8.0)
    # Within 0.8 decade of 8 N/m (1.27 to 50.5) every grid value; beyond, powers of ten and the
    # range's ends: 23 options instead of the grid's 71.
    fine = (1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0)
    assert options == (0.01, 0.1, 1.0, *fine, 100.0, 1e3, 1e4, 1e5)
    # A 60 px drag on the sidebar's 187 px track spans 60/187 · 22 = 7.1 steps: within the fine
    # zone either way (7 and 8 fine values from 8 N/m), so k moves by a factor of 5 at most
    # (over the whole grid it reached 500 N/m).
    steps = round(60 / 187 * (len(options) - 1))
    start = options.index(8.0)
    assert options[start + steps] / 8.0 <= 5.0 and 8.0 / options[start - steps] <= 5.4
    # 0 (no damping) has a fine zone about 1 N·s/m.
    assert {0.0, 0.2, 0.5, 1.0, 2.0, 5.0} <= set(parameters.slider_options(QUANTITIES["c"], 0.0))


def test_slider_options_insert_an_exact_value_in_order():
    quantity = QUANTITIES["k"]
    options = parameters.slider_options(quantity, 288.0)
    assert 288.0 in options and list(options) == sorted(options)
    labels = [parameters.format_number(v) for v in options]
    assert len(set(labels)) == len(labels)
    assert parameters.slider_options(quantity, 300.0).count(300.0) == 1


finite_in_range = {
    name: st.floats(q.minimum, q.maximum, allow_nan=False, allow_infinity=False)
    for name, q in QUANTITIES.items()
}


@given(
    values=st.fixed_dictionaries(finite_in_range),
    mode=st.sampled_from(parameters.DAMPING_MODES),
    parts=st.booleans(),
    follows=st.booleans(),
)
def test_url_round_trip_reproduces_the_configuration(values, mode, parts, follows):
    if follows:
        values = {**values, "duration": None}
    config = Config(damping_mode=mode, parts=parts, **values)
    parsed = parse_query(config.to_query())
    assert parsed.ignored == ()
    assert parsed.config.duration_follows == follows
    inactive = "c" if mode == "zeta" else "zeta"
    for name in QUANTITIES:
        if name != inactive:
            assert getattr(parsed.config, name) == getattr(config, name), name
    assert (parsed.config.damping_mode, parsed.config.parts) == (mode, parts)


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("", "m is empty"),
        ("   ", "m is empty"),
        ("nan", "m is not finite"),
        ("-inf", "m is not finite"),
        ("1e400", "m is not finite"),
        ("abc", "m is not a number"),
        ("0x10", "m is not a number"),
        ("３", "m is not a number"),  # a full-width digit, which float() would accept
        ("<script>alert(1)</script>", "m is not a number"),
        ("-3", "m = -3 is below the minimum 0.01 kg"),
        ("1e9", "m = 1e+09 is above the maximum 1000 kg"),
        ("1" * 60, "m is not a number"),
    ],
)
def test_bad_values_are_ignored_with_a_reason_that_never_echoes_text(text, reason):
    result = parse_number(QUANTITIES["m"], text)
    assert isinstance(result, Ignored)
    assert result.reason == reason


@pytest.mark.parametrize(
    ("text", "value"), [("2", 2.0), (" 3.5 ", 3.5), ("1e2", 100.0), (".5", 0.5)]
)
def test_good_values_are_read(text, value):
    assert parse_number(QUANTITIES["m"], text) == value


_HOSTILE = st.sampled_from(
    [
        "",
        "nan",
        "NaN",
        "inf",
        "-Infinity",
        "1e999",
        "-1",
        "0",
        "1e6",
        "<script>alert(1)</script>",
        "<img src=x onerror=alert(1)>",
        "ζ",
        "🙂",
        "**bold**",
        "$x$",
        "1;2",
        "javascript:alert(1)",
    ]
)
_KEYS = st.sampled_from([*QUANTITIES, "damping_mode", "preset", "parts", "<b>", "utm_source"])


@given(st.dictionaries(_KEYS, st.one_of(_HOSTILE, st.text(max_size=30)), max_size=12))
def test_garbage_never_raises_and_reasons_name_only_known_parameters(params):
    parsed = parse_query(params)
    for name, quantity in QUANTITIES.items():
        assert quantity.contains(getattr(parsed.config, name))
    known = {*QUANTITIES, "damping_mode", "preset", "parts", "unknown"}
    for item in parsed.ignored:
        assert item.name in known
        assert "<" not in item.reason and ">" not in item.reason
        assert item.reason.startswith(item.name) or item.name == "unknown"
    parsed.config.oscillator  # noqa: B018 (a valid system can always be built)


def test_preset_in_the_url_then_overrides():
    parsed = parse_query({"preset": "fig-5.2", "c": "10"})
    assert parsed.ignored == ()
    assert (parsed.config.k, parsed.config.c, parsed.config.duration) == (288.0, 10.0, 1.4)
    assert parse_query({"preset": "nope"}).ignored[0].name == "preset"


def test_damping_mode_decides_which_damping_is_read():
    assert parse_query({"zeta": "0.5"}).config.damping_mode == "zeta"
    both = parse_query({"zeta": "0.5", "c": "3"})
    assert both.config.damping_mode == "c" and both.config.c == 3.0
    assert [i.name for i in both.ignored] == ["zeta"]
    switched = parse_query({"preset": "fig-7.1", "damping_mode": "c"}).config
    assert switched.oscillator.c == pytest.approx(0.2)  # ζ = 0.1 of c_c = 2 N·s/m, kept
    assert parse_query({"damping_mode": "x"}).ignored[0].name == "damping_mode"


def test_unknown_parameters_are_counted_not_named():
    parsed = parse_query({"<script>": "1", "utm_source": "x"})
    assert parsed.ignored == (Ignored("unknown", "2 unknown parameters"),)


def test_time_grid_resolves_the_fastest_motion():
    config = Config()  # ωn = 2 rad/s over 20 s: 6.4 periods
    t = config.times()
    assert t[0] == 0.0 and t[-1] == config.duration
    assert config.samples_per_period() >= parameters.SAMPLES_PER_PERIOD
    fast = dataclasses.replace(config, P0=1.0, omega=100.0)
    assert fast.sample_count() == parameters.CHART_MAX_SAMPLES
    expected = 2000 / (20.0 * 100 / (2 * math.pi))
    assert fast.samples_per_period() == pytest.approx(expected, rel=1e-12, abs=0.0)


def test_the_damping_is_held_once_in_the_form_it_is_given():
    """c and ζ derived by hand: c = ζ · 2√(km), with 2√(km) = 4 N·s/m for m = 1 kg, k = 4 N/m."""
    by_ratio = Config(m=1.0, k=4.0, damping_mode="zeta", zeta=0.1)
    assert (by_ratio.damping, by_ratio.zeta) == (0.1, 0.1)
    assert by_ratio.c == pytest.approx(0.4, rel=1e-15, abs=0.0)
    stiffer = dataclasses.replace(by_ratio, k=16.0)  # ζ kept, c = 0.1 · 2√16 = 0.8 N·s/m
    assert stiffer.zeta == 0.1 and stiffer.c == pytest.approx(0.8, rel=1e-15, abs=0.0)
    by_coefficient = Config(m=1.0, k=4.0, c=3.0)
    assert (by_coefficient.damping_mode, by_coefficient.c) == ("c", 3.0)
    assert by_coefficient.zeta == pytest.approx(0.75, rel=1e-15, abs=0.0)
    assert dataclasses.replace(by_coefficient, k=16.0).c == 3.0  # c kept, ζ = 3/8
    # the form not given is not held: it cannot tell two configurations apart
    assert Config(damping_mode="zeta", zeta=0.1, c=5.0) == Config(damping_mode="zeta", zeta=0.1)
    assert by_ratio.oscillator is by_ratio.oscillator  # built once


def test_damping_given_twice_or_in_an_unknown_form_is_refused():
    with pytest.raises(TypeError, match="give the damping once"):
        Config(damping=1.0, c=2.0)
    with pytest.raises(TypeError, match="give the damping once"):
        dataclasses.replace(Config(), c=2.0)  # replace passes the damping held as well
    with pytest.raises(ValueError, match="damping_mode must be one of c, zeta, got 'eta'"):
        Config(damping_mode="eta")


def test_a_subnormal_c_in_a_link_gets_a_slider():
    """c = 1e-320 from a link: its slider centres on the grid's floor (it raised before)."""
    from sdofweb.app.parameters import slider_centre, slider_options

    c = QUANTITIES["c"]
    assert slider_centre(c, 1e-320) == c.grid_floor
    options = slider_options(c, 1e-320)
    assert 1e-320 in options and options == tuple(sorted(options))


def test_a_subnormal_forcing_frequency_is_a_static_load():
    """ω = 1e-320 from a link is a static load (ω = 0); 1e-30, the core's floor, is kept."""
    from sdofweb.app._query import parse_number
    from sdofweb.app.parameters import Config

    assert parse_number(QUANTITIES["omega"], "1e-320") == 1e-320
    assert Config(P0=1.0, omega=1e-320).omega == 0.0
    assert Config(P0=1.0, omega=1e-30).omega == 1e-30
    assert Config(c=1e-320).c == 1e-320  # the core takes a subnormal c: H stays exact


@pytest.mark.parametrize(
    ("values", "named"),
    [({"damping_mode": "x"}, "damping_mode"), ({"v0": math.nan}, "v0"), ({"m": math.inf}, "m")],
)
def test_a_config_refuses_what_no_page_can_draw(values, named):
    with pytest.raises(ValueError, match=named):
        Config(**values)
