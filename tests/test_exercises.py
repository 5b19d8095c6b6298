"""Exercises: each answer key against an independent computation (hand formulas in mpmath or
exact fractions, from the numbers the student reads in the question), tolerance, seeds, parsing,
and the page (AppTest)."""

from __future__ import annotations

import math
import re
from fractions import Fraction
from pathlib import Path
from urllib.parse import parse_qsl

import mpmath as mp
import pytest
from streamlit.testing.v1 import AppTest

from sdofweb import exercises, parameters
from sdofweb.exercises import KINDS, make_exercise, parse_answer

ROOT = Path(__file__).resolve().parent.parent
APP = str(ROOT / "app.py")
SEEDS = range(12)
mp.mp.dps = 40


def read(question: str, name: str, unit: str) -> mp.mpf:
    """The number printed as ``name = <number> unit`` in the question."""
    found = re.search(rf"{re.escape(name)} = (-?[\d.]+(?:e[-+]?\d+)?) {re.escape(unit)}", question)
    assert found, (name, question)
    return mp.mpf(found.group(1))


def reference(exercise: exercises.Exercise) -> list:
    """The answers computed here from the printed numbers, by the textbook's hand formulas."""
    q = exercise.question
    if exercise.kind in ("natural_frequency", "critical_damping"):
        m, k = read(q, "m", "kg"), read(q, "k", "N/m")
        if exercise.kind == "critical_damping":
            return [2 * mp.sqrt(k * m)]
        return [mp.sqrt(k / m), 2 * mp.pi * mp.sqrt(m / k)]
    if exercise.kind == "undamped_amplitude":
        m, k = read(q, "m", "kg"), read(q, "k", "N/m")
        x0, v0 = read(q, "x₀", "m"), read(q, "v₀", "m/s")
        return [mp.sqrt(x0**2 + v0**2 * m / k)]
    if exercise.kind == "regime":
        m, k, c = (
            Fraction(str(read(q, *given))) for given in (("m", "kg"), ("k", "N/m"), ("c", "N·s/m"))
        )
        discriminant = (c / m) ** 2 - 4 * k / m  # the paper's three cases, in exact arithmetic
        if discriminant == 0:
            return ["critically damped"]
        return ["underdamped" if discriminant < 0 else "overdamped"]
    if exercise.kind == "decrement":
        cycles = int(re.search(r"(\d+) cycles later", q).group(1))
        first = mp.mpf(re.search(r"x₁ = ([\d.e-]+) m", q).group(1))
        later = mp.mpf(re.search(r"cycles later, a crest x\S+ = ([\d.e-]+) m", q).group(1))
        delta = mp.log(first / later) / cycles
        return [delta, delta / mp.sqrt(4 * mp.pi**2 + delta**2)]
    if exercise.kind == "steady_state":
        m, k, c = read(q, "m", "kg"), read(q, "k", "N/m"), read(q, "c", "N·s/m")
        P0, omega = (
            mp.mpf(v) for v in re.search(r"P = ([\d.e-]+) sin\(([\d.e-]+) t\)", q).groups()
        )
        receptance = 1 / (k - m * omega**2 + 1j * c * omega)  # H = X/P0, complex
        return [1000 * P0 * abs(receptance), mp.degrees(-mp.arg(receptance))]
    if exercise.kind == "beat_period":
        m, k = read(q, "m", "kg"), read(q, "k", "N/m")
        omega = mp.mpf(re.search(r"sin\(([\d.e-]+) t\)", q).group(1))
        return [2 * mp.pi / abs(mp.sqrt(k / m) - omega)]
    if exercise.kind == "cantilever":
        E = read(q, "E", "GPa") * mp.mpf(10) ** 9
        length = read(q, "l", "m")
        b, h = read(q, "b", "mm") / 1000, read(q, "h", "mm") / 1000
        M, g = read(q, "M", "kg"), mp.mpf("9.80665")
        k = 3 * E * (b * h**3 / 12) / length**3  # tip load P deflects P l³/3EI
        deflection = M * g / k
        return [k, 1000 * deflection, mp.sqrt(g / deflection)]
    raise AssertionError(exercise.kind)


#: Relative agreement expected: exact inputs except the decrement's peaks, printed to 5 digits.
AGREEMENT = {"decrement": 2e-4}


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("kind", KINDS)
def test_answer_key_against_an_independent_computation(kind, seed):
    exercise = make_exercise(kind, seed)
    expected = reference(exercise)
    assert len(expected) == len(exercise.answers)
    for answer, value in zip(exercise.answers, expected, strict=True):
        if answer.choices:
            assert answer.value == value
        else:
            assert float(value) == pytest.approx(
                answer.value, rel=AGREEMENT.get(kind, 1e-12), abs=0
            )


@pytest.mark.parametrize("seed", SEEDS)
def test_decrement_peaks_are_the_exact_crests_of_the_free_decay(seed):
    exercise = make_exercise("decrement", seed)
    zeta = mp.mpf(exercise.config.zeta)
    omega_n = mp.sqrt(mp.mpf(exercise.config.k) / mp.mpf(exercise.config.m))
    damped_period = 2 * mp.pi / (omega_n * mp.sqrt(1 - zeta**2))
    # From rest at x0 the crests are at j T_d with x = x0 e^(−j ζ ωn T_d).
    crests = re.findall(r"crest x\S* = ([\d.e-]+) m at t = ([\d.e-]+) s", exercise.question)
    cycles = int(re.search(r"(\d+) cycles later", exercise.question).group(1))
    for j, (x, t) in zip((1, 1 + cycles), crests, strict=True):
        assert float(x) == pytest.approx(
            float(0.1 * mp.exp(-j * zeta * omega_n * damped_period)), rel=1e-4, abs=0
        )
        assert float(t) == pytest.approx(float(j * damped_period), rel=1e-3, abs=0)


@pytest.mark.parametrize("kind", KINDS)
def test_right_is_called_right_and_five_percent_off_wrong(kind):
    for seed in SEEDS:
        for answer in make_exercise(kind, seed).answers:
            if answer.choices:
                assert answer.check(answer.value)
                assert not any(
                    answer.check(other) for other in answer.choices if other != answer.value
                )
                continue
            value = answer.value
            assert (
                answer.check(value) and answer.check(value * 1.009) and answer.check(value * 0.991)
            )
            off = max(0.05 * abs(value), 2.0 * answer.absolute_tolerance)
            assert not answer.check(value + off) and not answer.check(value - off)
            assert not answer.check(None) and not answer.check(math.nan)


def test_the_phase_lag_accepts_half_a_degree():
    answer = make_exercise("steady_state", 0).answers[1]
    assert answer.unit == "°" and answer.tolerance_text == "within 1 % or 0.5°"
    assert answer.check(answer.value + 0.49) and not answer.check(
        answer.value + 0.51 + 0.01 * answer.value
    )


@pytest.mark.parametrize("kind", KINDS)
def test_same_seed_same_system_different_seeds_different_systems(kind):
    assert make_exercise(kind, 5) == make_exercise(kind, 5)
    questions = {make_exercise(kind, seed).question for seed in range(20)}
    assert len(questions) >= 15, kind
    assert make_exercise(kind, 0).seed == 0


def test_every_regime_comes_up():
    assert {make_exercise("regime", seed).answers[0].value for seed in range(30)} == set(
        exercises.REGIME_CHOICES
    )


def test_six_to_ten_exercises_each_tied_to_a_section_of_the_paper():
    assert 6 <= len(KINDS) <= 10
    for kind in KINDS:
        exercise = make_exercise(kind, 1)
        assert exercise.section.startswith("§")
        assert exercise.chart in ("time", "frequency")
        assert exercise.solution and exercise.caption


@pytest.mark.parametrize(
    "text, value",
    [("0.125", 0.125), (" -3 ", -3.0), ("1.2e-3", 1.2e-3), ("−4.5", -4.5), (".5", 0.5)],
)
def test_parse_answer_reads_plain_numbers(text, value):
    assert parse_answer(text) == value


@pytest.mark.parametrize(
    "text", ["", "1,5", "2*3", "1e999", "nan", "inf", "__import__('os')", "3 m", "1" * 50]
)
def test_parse_answer_refuses_anything_else(text):
    assert parse_answer(text) is None


@pytest.mark.parametrize(
    "kind, seed",
    [("nope", 1), ("regime", -1), ("regime", 10**7), ("regime", 1.5), ("regime", True)],
)
def test_bad_kind_or_seed_is_a_value_error_naming_it(kind, seed):
    with pytest.raises(ValueError, match="kind" if kind == "nope" else "seed"):
        make_exercise(kind, seed)


def start_exercise(kind: str, seed: int) -> AppTest:
    at = AppTest.from_file(APP, default_timeout=60).run()
    at.switch_page("app_pages/exercises.py").run()
    at.selectbox(key="exercise_kind").set_value(kind).run()
    at.number_input(key="exercise_seed").set_value(seed).run()
    return at


def answer_with(at: AppTest, exercise: exercises.Exercise, values: list) -> None:
    stem = f"{exercise.kind}-{exercise.seed}"
    for index, (answer, value) in enumerate(zip(exercise.answers, values, strict=True)):
        key = f"answer-{stem}-{index}"
        if answer.choices:
            at.radio(key=key).set_value(value)
        else:
            at.text_input(key=key).input(value)
    at.button[0].click().run()


def wrong(answer: exercises.Answer):
    if answer.choices:
        return next(choice for choice in answer.choices if choice != answer.value)
    return repr(answer.value * 1.05 + 2.0 * answer.absolute_tolerance)


@pytest.mark.parametrize("kind", KINDS)
def test_page_says_right_then_wrong_and_reveals_chart_and_solution(kind):
    exercise = make_exercise(kind, 3)
    at = start_exercise(kind, 3)
    assert not at.exception
    assert exercise.question in [element.value for element in at.markdown]
    assert not at.get("plotly_chart") and not at.latex  # nothing revealed before answering
    answer_with(
        at, exercise, [a.value if a.choices else f"{a.value:.6g}" for a in exercise.answers]
    )
    assert not at.exception, [e.value for e in at.exception]
    assert len(at.success) == len(exercise.answers) and not at.error
    assert all(element.value.startswith("**Right**") for element in at.success)
    assert len(at.latex) == len(exercise.solution)
    assert len(at.get("plotly_chart")) == 1
    assert exercise.caption in [element.value for element in at.caption]
    answer_with(at, exercise, [wrong(a) for a in exercise.answers])
    assert not at.exception
    assert len(at.error) == len(exercise.answers) and not at.success
    assert all(element.value.startswith("**Not yet**") for element in at.error)


def test_page_reads_garbage_as_no_answer_without_an_exception():
    exercise = make_exercise("beat_period", 2)
    at = start_exercise("beat_period", 2)
    answer_with(at, exercise, ["<script>alert(1)</script>"])
    assert not at.exception
    assert len(at.warning) == 1 and "No answer read" in at.warning[0].value
    assert "<script>" not in at.warning[0].value


def test_page_links_to_the_exercise_system_with_a_query_the_app_accepts():
    exercise = make_exercise("natural_frequency", 4)
    at = start_exercise("natural_frequency", 4)
    answer_with(at, exercise, ["1", "1"])
    [link] = at.get("page_link")
    parsed = parameters.parse_query(dict(parse_qsl(link.proto.query_string)))
    assert parsed.ignored == () and parsed.config == exercise.config


@pytest.mark.parametrize("kind", KINDS)
def test_every_exercise_system_fits_the_sidebar(kind):
    for seed in SEEDS:
        config = make_exercise(kind, seed).config
        parsed = parameters.parse_query(config.to_query())
        assert parsed.ignored == (), (seed, parsed.ignored)
        assert parsed.config == config


def test_relative_error_by_hand_and_beyond_float64():
    assert exercises.relative_error(1.5, -2.0) == 1.75  # (1.5 + 2)/2
    assert exercises.relative_error(-3.0, 0.0) == math.inf
    assert exercises.relative_error(0.0, 0.0) == 0.0
    # 1e300 against 1e-30: about 1e330, beyond float64
    assert exercises.relative_error(1e300, 1e-30) == math.inf
    # −1.7e308 against 1.7e308 is −2 (the difference −3.4e308 overflows; it gave −inf)
    assert exercises.relative_error(-1.7e308, 1.7e308) == -2.0
    assert exercises.relative_error(1.7e308, -1.7e308) == 2.0
    assert exercises.relative_error(-1.7976931348623157e308, 1e308) == pytest.approx(
        -2.7976931348623157, rel=4e-16, abs=0
    )


@pytest.mark.parametrize(
    ("given", "key", "name"), [(-0.0, math.inf, "key"), (math.nan, 1.0, "given")]
)
def test_relative_error_of_a_non_finite_number_is_refused_by_name(given, key, name):
    # (−0 − inf)/inf was NaN
    with pytest.raises(ValueError, match=f"{name} must be finite"):
        exercises.relative_error(given, key)
