"""The app's configuration: defaults, ranges, presets and the URL parser."""

from __future__ import annotations

import dataclasses
import itertools
import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from sdofweb.app import parameters
from sdofweb.app.parameters import PRESETS, QUANTITIES, Config, parse_number, parse_query

PAPER_PRESETS = ("fig-4.1.1", "fig-5.2", "fig-6.1.2", "fig-7.1")


def test_defaults_are_the_papers_fig_4_1_1_system():
    config = Config()
    # The paper's section 4.1 script: m=2; k=8; c1=1; u(1)=.3; udot(1)=.5; t = 0 .. 1499*0.02.
    assert (config.m, config.k, config.c, config.x0, config.v0) == (2.0, 8.0, 1.0, 0.3, 0.5)
    assert config.duration == pytest.approx(1499 * 0.02)
    assert config.P0 == 0.0 and not config.forced
    assert parameters.matching_preset(config).key == "fig-4.1.1"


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
)
def test_url_round_trip_reproduces_the_configuration(values, mode, parts):
    config = Config(damping_mode=mode, parts=parts, **values)
    parsed = parse_query(config.to_query())
    assert parsed.ignored == ()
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
    assert isinstance(result, parameters.Ignored)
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
    assert parsed.ignored == (parameters.Ignored("unknown", "2 unknown parameters"),)


def test_time_grid_resolves_the_fastest_motion():
    config = Config()  # ωn = 2 rad/s over 29.98 s: 9.5 periods
    t = config.times()
    assert t[0] == 0.0 and t[-1] == config.duration
    assert config.samples_per_period() >= parameters.SAMPLES_PER_PERIOD
    fast = dataclasses.replace(config, P0=1.0, omega=100.0)
    assert fast.sample_count() == parameters.MAX_SAMPLES
    assert fast.samples_per_period() == pytest.approx(2000 / (29.98 * 100 / (2 * math.pi)))
