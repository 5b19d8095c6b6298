"""Exercises: each answer key and each usual mistake against an independent computation (hand
formulas in mpmath or exact fractions, from the numbers the student reads in the question),
tolerance, seeds, the feedback, the tries, the URL and the answer sheet; the page under AppTest."""

from __future__ import annotations

import csv
import io
import math
import re
import subprocess
import sys
from fractions import Fraction
from pathlib import Path
from urllib.parse import parse_qsl, urlsplit

import mpmath as mp
import pytest
from hypothesis import given
from hypothesis import strategies as st
from streamlit.testing.v1 import AppTest

from sdofweb.app import _query
from sdofweb.app.content import _answers as answers
from sdofweb.app.content import answer_sheet, exercises, feedback
from sdofweb.app.content._answers import judge
from sdofweb.app.content.exercises import KINDS, make_exercise

ROOT = Path(__file__).resolve().parents[2]
APP = str(ROOT / "app.py")
SEEDS = range(12)
mp.mp.dps = 40


def read(question: str, name: str, unit: str) -> mp.mpf:
    """The number printed as ``name = <number> unit`` in the question."""
    found = re.search(rf"{re.escape(name)} = (-?[\d.]+(?:e[-+]?\d+)?) {re.escape(unit)}", question)
    assert found, (name, question)
    return mp.mpf(found.group(1))


def _decrement_reading(q: str) -> tuple[int, mp.mpf, mp.mpf]:
    cycles = int(re.search(r"(\d+) cycles later", q).group(1))
    first = mp.mpf(re.search(r"x₁ = ([\d.e-]+) m", q).group(1))
    later = mp.mpf(re.search(r"cycles later, a crest x\S+ = ([\d.e-]+) m", q).group(1))
    return cycles, first, later


def _forcing(q: str) -> tuple[mp.mpf, mp.mpf]:
    return tuple(mp.mpf(v) for v in re.search(r"P = ([\d.e-]+) sin\(([\d.e-]+) t\)", q).groups())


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
    if exercise.kind == "damped_vibration":
        m, k, c = read(q, "m", "kg"), read(q, "k", "N/m"), read(q, "c", "N·s/m")
        # the roots of m s² + c s + k = 0 are −σ ± iωd; |root| = ωn
        root = (-c + mp.sqrt(c**2 - 4 * m * k)) / (2 * m)
        return [abs(root), -root.real / abs(root), root.imag]
    if exercise.kind == "decrement":
        cycles, first, later = _decrement_reading(q)
        delta = mp.log(first / later) / cycles
        return [delta, delta / mp.sqrt(4 * mp.pi**2 + delta**2)]
    if exercise.kind == "steady_state":
        m, k, c = read(q, "m", "kg"), read(q, "k", "N/m"), read(q, "c", "N·s/m")
        P0, omega = _forcing(q)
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


def mistaken(exercise: exercises.Exercise) -> list[tuple[int, str, mp.mpf]]:
    """The usual mistakes as (answer index, name, the value it gives), from the printed numbers.

    Each is the wrong step done by hand: the formula the student misremembers, in mpmath.
    """
    q, kind, two_pi = exercise.question, exercise.kind, 2 * mp.pi
    if kind == "natural_frequency":
        m, k = read(q, "m", "kg"), read(q, "k", "N/m")
        omega_n = mp.sqrt(k / m)
        return [
            (0, "square root forgotten", k / m),
            (0, "hertz for rad/s", omega_n / two_pi),
            (0, "a factor 2π too many", two_pi * omega_n),
            (0, "period for frequency", two_pi / omega_n),
            (0, "m and k swapped", mp.sqrt(m / k)),
            (1, "2π forgotten", 1 / omega_n),
            (1, "frequency for period", omega_n),
            (1, "frequency for period", omega_n / two_pi),
            (1, "square root forgotten", two_pi * m / k),
        ]
    if kind == "cantilever":
        E = read(q, "E", "GPa") * mp.mpf(10) ** 9
        length = read(q, "l", "m")
        b, h = read(q, "b", "mm") / 1000, read(q, "h", "mm") / 1000
        M, g = read(q, "M", "kg"), mp.mpf("9.80665")
        k = 3 * E * (b * h**3 / 12) / length**3
        return [
            (0, "b and h swapped", 3 * E * (h * b**3 / 12) / length**3),
            (0, "factor 3 forgotten", E * (b * h**3 / 12) / length**3),
            (1, "mass for weight", 1000 * M / k),
            (1, "metres for millimetres", M * g / k),
            (2, "square root forgotten", k / M),
            (2, "hertz for rad/s", mp.sqrt(k / M) / two_pi),
            (2, "Δ in mm under the root", mp.sqrt(g / (1000 * M * g / k))),
        ]
    if kind == "undamped_amplitude":
        m, k = read(q, "m", "kg"), read(q, "k", "N/m")
        x0, v0 = read(q, "x₀", "m"), read(q, "v₀", "m/s")
        omega_n = mp.sqrt(k / m)
        return [
            (0, "v₀ left out", abs(x0)),
            (0, "x₀ left out", abs(v0) / omega_n),
            (0, "added, not combined", abs(x0) + abs(v0) / omega_n),
            (0, "v₀ not divided by ωn", mp.sqrt(x0**2 + v0**2)),
            (0, "millimetres for metres", 1000 * mp.sqrt(x0**2 + (v0 / omega_n) ** 2)),
        ]
    if kind == "critical_damping":
        m, k = read(q, "m", "kg"), read(q, "k", "N/m")
        return [
            (0, "factor 2 forgotten", mp.sqrt(k * m)),
            (0, "square root forgotten", 2 * k * m),
            (0, "m forgotten", 2 * mp.sqrt(k / m)),
        ]
    if kind == "damped_vibration":
        m, k, c = read(q, "m", "kg"), read(q, "k", "N/m"), read(q, "c", "N·s/m")
        omega_n, zeta = mp.sqrt(k / m), c / (2 * mp.sqrt(k * m))
        omega_d = mp.sqrt(k / m - (c / (2 * m)) ** 2)
        return [
            (0, "square root forgotten", k / m),
            (0, "hertz for rad/s", omega_n / two_pi),
            (0, "damped for natural frequency", omega_d),
            (0, "period for frequency", two_pi / omega_n),
            (1, "c for ζ", c),
            (1, "factor 2 forgotten", c / mp.sqrt(k * m)),
            (1, "σ for ζ", c / (2 * m)),
            (1, "per cent without the % sign", 100 * zeta),
            (2, "natural for damped frequency", omega_n),
            (2, "square root forgotten", omega_n * (1 - zeta**2)),
            (2, "hertz for rad/s", omega_d / two_pi),
            (2, "period for frequency", two_pi / omega_d),
        ]
    if kind == "decrement":
        cycles, first, later = _decrement_reading(q)
        delta = mp.log(first / later) / cycles
        return [
            (0, "not divided by the cycles", mp.log(first / later)),
            (0, "crests counted, not cycles", mp.log(first / later) / (cycles + 1)),
            (0, "log10 for ln", mp.log10(first / later) / cycles),
            (1, "δ for ζ", delta),
            (1, "per cent without the % sign", 100 * delta / mp.sqrt(4 * mp.pi**2 + delta**2)),
        ]
    if kind == "steady_state":
        m, k, c = read(q, "m", "kg"), read(q, "k", "N/m"), read(q, "c", "N·s/m")
        P0, omega = _forcing(q)
        omega_n, zeta = mp.sqrt(k / m), c / (2 * mp.sqrt(k * m))
        # β = ω/ωd for ω/ωn is not a listed mistake: it moves β by about ζ²/2, inside the
        # rounding of 3-figure work for most damping ratios drawn
        beta = omega / omega_n

        def amplitude_mm(ratio, damping):
            return 1000 * P0 / k / mp.sqrt((1 - ratio**2) ** 2 + (2 * damping * ratio) ** 2)

        def lag_deg(ratio, damping):
            return mp.degrees(mp.atan2(2 * damping * ratio, 1 - ratio**2))

        return [
            (0, "static deflection only", 1000 * P0 / k),
            (0, "metres for millimetres", amplitude_mm(beta, zeta) / 1000),
            (0, "c for ζ", amplitude_mm(beta, c)),
            (0, "damping left out", 1000 * P0 / k / abs(1 - beta**2)),
            (1, "radians for degrees", mp.atan2(2 * zeta * beta, 1 - beta**2)),
            (1, "c for ζ", lag_deg(beta, c)),
            # atan is atan2 below resonance: a mistake only above it
            *[(1, "atan for atan2", mp.degrees(mp.atan(2 * zeta * beta / (1 - beta**2))))][
                : int(beta > 1)
            ],
        ]
    if kind == "beat_period":
        m, k = read(q, "m", "kg"), read(q, "k", "N/m")
        omega = mp.mpf(re.search(r"sin\(([\d.e-]+) t\)", q).group(1))
        omega_n = mp.sqrt(k / m)
        return [
            (0, "envelope period", 4 * mp.pi / abs(omega_n - omega)),
            (0, "2π forgotten", 1 / abs(omega_n - omega)),
            (0, "sum for difference", two_pi / (omega_n + omega)),
            (0, "one oscillation's period", two_pi / omega_n),
            (0, "square root forgotten", two_pi / abs(k / m - omega)),
        ]
    return []  # the regime is a choice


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
def test_right_within_the_tolerance_and_wrong_just_outside_it(kind):
    for seed in SEEDS:
        for answer in make_exercise(kind, seed).answers:
            if answer.choices:
                assert answer.check(answer.value)
                assert not any(
                    answer.check(other) for other in answer.choices if other != answer.value
                )
                continue
            value, tolerance = float(answer.value), answer.tolerance
            assert 0.0 < tolerance <= exercises.MAX_TOLERANCE
            inside, outside = value * 0.999 * tolerance, value * 1.001 * tolerance
            assert answer.check(value) and answer.check(value + inside)
            assert answer.check(value - inside)
            assert not answer.check(value + outside) and not answer.check(value - outside)
            assert not answer.check(None) and not answer.check(math.nan)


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


#: Each exercise's numbers for seed 40, as drawn before exercises were added and reordered: a
#: seed handed out keeps its system (random streams fixed per exercise).
SEED_40 = {
    "natural_frequency": {"m": 9.4, "k": 570.0},
    "cantilever": {"m": 0.97, "x0": 0.023603543158562456},
    "undamped_amplitude": {"m": 8.3, "k": 160.0, "x0": 0.075, "v0": 0.67},
    "regime": {"m": 25.0, "k": 16.0, "c": 26.0},
    "critical_damping": {"m": 5.1, "k": 390.0},
    "decrement": {"m": 0.67, "k": 16.0, "zeta": 0.038},
    "beat_period": {"m": 1.0, "k": 55.0, "P0": 0.91, "omega": 6.1},
    # drawn again since: its first draw left the damping out within the rounding of 3 figures
    "steady_state": {"m": 0.85, "k": 4.3, "c": 1.3, "P0": 0.13, "omega": 4.48},
}


@pytest.mark.parametrize("kind", SEED_40)
def test_a_seed_handed_out_keeps_its_system(kind):
    config = make_exercise(kind, 40).config
    assert {name: getattr(config, name) for name in SEED_40[kind]} == SEED_40[kind]


def test_random_streams_are_distinct_and_cover_every_exercise():
    assert set(exercises.RANDOM_STREAMS) == set(KINDS)
    assert len(set(exercises.RANDOM_STREAMS.values())) == len(KINDS)


@pytest.mark.parametrize(
    "kind, seed",
    [("nope", 1), ("regime", -1), ("regime", 10**7), ("regime", 1.5), ("regime", True)],
)
def test_bad_kind_or_seed_is_a_value_error_naming_it(kind, seed):
    with pytest.raises(ValueError, match="kind" if kind == "nope" else "seed"):
        make_exercise(kind, seed)


MISTAKE_SEEDS = range(30)


def _distinct_mistakes(exercise: exercises.Exercise):
    """(answer, name, value) of each mistake whose value is neither right nor another mistake's."""
    found = mistaken(exercise)
    for index, name, value in found:
        answer, value = exercise.answers[index], float(value)
        others = [float(v) for i, n, v in found if i == index and n != name] + [
            -float(answer.value)
        ]
        if answer.check(value) or any(abs(value - other) <= 0.02 * abs(other) for other in others):
            continue  # the slip gives the key, or looks like another slip, for this seed
        yield answer, name, value


@pytest.mark.parametrize("kind", [kind for kind in KINDS if kind != "regime"])
def test_each_usual_mistake_is_named_without_giving_the_key(kind):
    named, listed = set(), set()
    for seed in MISTAKE_SEEDS:
        exercise = make_exercise(kind, seed)
        listed |= {name for _, name, _ in mistaken(exercise)}
        for answer, name, value in _distinct_mistakes(exercise):
            verdict = judge(answer, value)
            assert not verdict.right and verdict.mistake == name, (seed, name, verdict)
            assert f"{float(answer.value):.4g}" not in verdict.message
            assert "key" not in verdict.message and "%" not in verdict.message.replace("% s", "")
            named.add(name)
    assert named == listed  # each one tried


def test_a_wrong_sign_is_named():
    answer = make_exercise("undamped_amplitude", 3).answers[0]
    assert judge(answer, -float(answer.value)).mistake == "wrong sign"


def test_an_unrecognised_wrong_answer_gets_the_direction_and_the_hint_only():
    answer = make_exercise("beat_period", 5).answers[0]
    verdict = judge(answer, 1.37 * float(answer.value))
    assert not verdict.right and verdict.mistake == ""
    assert "too large" in verdict.message and answer.hint in verdict.message
    assert f"{float(answer.value):.4g}" not in verdict.message


def test_after_the_solution_a_wrong_answer_gets_the_key_and_a_rounded_deviation():
    answer = make_exercise("beat_period", 5).answers[0]
    message = judge(answer, 7.3 * float(answer.value), revealed=True).message
    assert f"{float(answer.value):.4g} s" in message and "630 % above the key" in message


@pytest.mark.parametrize(
    ("given", "key", "text"),
    [
        (1.0000001, 1.0, "within 0.01 % of the key"),
        (0.9999999, 1.0, "within 0.01 % of the key"),  # "-0.00 %" before
        (0.9958, 1.0, "0.42 % below the key"),
        (1.0042, 1.0, "0.42 % above the key"),
        (7.3, 1.0, "630 % above the key"),
        (-1.0, 2.0, "150 % below the key"),
    ],
)
def test_deviation_reads_as_a_person_would_write_it(given, key, text):
    assert answers.deviation_text(given, key) == text


@given(
    key=st.floats(1e-6, 1e6) | st.floats(-1e6, -1e-6),
    error=st.floats(-0.01, 0.01),
)
def test_deviation_of_a_right_answer_never_reads_minus_zero(key, error):
    text = answers.deviation_text(key * (1.0 + error), key)
    assert "-" not in text and "0.00" not in text
    number = re.match(r"[\d.]+", text.removeprefix("within "))
    assert number and len(number.group().replace(".", "").lstrip("0")) <= 2


def start_exercise(kind: str, seed: int, query: dict[str, str] | None = None) -> AppTest:
    at = AppTest.from_file(APP, default_timeout=60)
    for name, value in (query or {}).items():
        at.query_params[name] = value
    at.run()
    at.switch_page("pages/exercises.py").run()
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
    at.button(key=f"check-{stem}").click().run()


def wrong(answer: answers.Answer):
    if answer.choices:
        return next(choice for choice in answer.choices if choice != answer.value)
    return repr(answer.value * (1.0 + 2.0 * answer.tolerance + 0.05))


def shown_text(at: AppTest) -> str:
    """Everything the page shows as text (messages, markdown, captions, LaTeX)."""
    parts = [
        e.value
        for kind in ("markdown", "caption", "warning", "error", "success", "info")
        for e in getattr(at, kind)
    ]
    return "\n".join(parts + [e.value for e in at.latex])


@pytest.mark.parametrize("kind", KINDS)
def test_page_says_right_and_opens_the_solution_at_once(kind):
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
    assert "-0.00" not in shown_text(at)
    assert len(at.latex) == len(exercise.solution)
    assert len(at.get("plotly_chart")) == 1
    assert exercise.caption in [element.value for element in at.caption]
    answer_with(at, exercise, [wrong(a) for a in exercise.answers])
    assert not at.exception
    assert len(at.error) == len(exercise.answers) and not at.success
    assert all(element.value.startswith("**Not yet**") for element in at.error)
    assert len(at.latex) == len(exercise.solution)  # the solution stays open


def _keys_as_shown(exercise: exercises.Exercise) -> list[str]:
    return [str(a.value) if a.choices else f"{float(a.value):.4g}" for a in exercise.answers]


def test_empty_or_unreadable_boxes_get_a_request_and_nothing_else():
    exercise = make_exercise("cantilever", 2)
    at = start_exercise("cantilever", 2)
    answer_with(at, exercise, ["", "<script>alert(1)</script>", "1,234"])
    assert not at.exception
    assert len(at.warning) == 3 and not at.error and not at.success
    requests = [w.value for w in at.warning]
    assert "Type a number." in requests[0]
    assert "<script>" not in requests[1] and "could be 1234 or 1.234" in requests[2]
    text = shown_text(at)
    assert not any(key in text for key in _keys_as_shown(exercise))
    assert " % " not in "\n".join(requests) and "key" not in "\n".join(requests)
    assert not at.latex and not at.get("plotly_chart")  # no solution
    assert not [b for b in at.button if b.key and b.key.startswith("solution-")]  # not a try


def test_typed_units_and_commas_are_read_converted_and_said():
    exercise = make_exercise("natural_frequency", 5)
    omega_n, period = (float(v) for v in reference(exercise))
    at = start_exercise("natural_frequency", 5)
    hertz = f"{omega_n / (2 * math.pi):.5g}".replace(".", ",") + " Hz"  # 1,1058: no digit groups
    milliseconds = f"{1000 * period:.4g} ms"
    answer_with(at, exercise, [hertz, milliseconds])
    assert not at.exception
    assert len(at.success) == 2, [e.value for e in at.error]
    captions = [c.value for c in at.caption]
    assert any("rad/s (" in c and "Hz)" in c for c in captions)
    assert any(c.startswith("Read as") and "ms)" in c for c in captions)
    assert len(at.latex) == len(exercise.solution)


#: The mistakes the issue names, each typed on the page: (exercise, seed, answer, name).
NAMED_MISTAKES = [
    ("natural_frequency", 2, 0, "square root forgotten"),
    ("natural_frequency", 3, 0, "hertz for rad/s"),
    ("natural_frequency", 4, 0, "period for frequency"),
    ("steady_state", 2, 1, "radians for degrees"),
    ("damped_vibration", 2, 1, "c for ζ"),
    ("damped_vibration", 3, 0, "damped for natural frequency"),
]


@pytest.mark.parametrize(("kind", "seed", "index", "name"), NAMED_MISTAKES)
def test_page_names_the_usual_mistake_and_keeps_the_key(kind, seed, index, name):
    exercise = make_exercise(kind, seed)
    [value] = [float(v) for i, n, v in mistaken(exercise) if i == index and n == name]
    assert [n for a, n, _ in _distinct_mistakes(exercise) if a is exercise.answers[index]].count(
        name
    )  # this seed tells it apart
    at = start_exercise(kind, seed)
    typed = [""] * len(exercise.answers)
    typed[index] = f"{value:.5g}"
    answer_with(at, exercise, typed)
    assert not at.exception
    [message] = [e.value for e in at.error]
    assert message.startswith("**Not yet**") and f"{name}?" in message
    assert not any(key in shown_text(at) for key in _keys_as_shown(exercise))
    assert not at.latex


def test_solution_after_three_tries_or_when_asked_after_one():
    exercise = make_exercise("beat_period", 6)
    key = float(exercise.answers[0].value)
    at = start_exercise("beat_period", 6)
    assert not [b for b in at.button if b.key == "solution-beat_period-6"]  # no try yet
    answer_with(at, exercise, [repr(1.3 * key)])
    answer_with(at, exercise, [repr(1.3 * key)])  # the same answer again: still one try
    assert any("Try 1 of 3" in c.value for c in at.caption) and not at.latex
    answer_with(at, exercise, [repr(0.7 * key)])
    assert any("Try 2 of 3" in c.value for c in at.caption) and not at.latex
    answer_with(at, exercise, [repr(1.6 * key)])
    assert len(at.latex) == len(exercise.solution)
    assert any("After 3 tries" in c.value for c in at.caption)

    other = make_exercise("beat_period", 7)
    at.number_input(key="exercise_seed").set_value(7).run()
    answer_with(at, other, [repr(1.3 * float(other.answers[0].value))])
    assert not at.latex
    at.button(key="solution-beat_period-7").click().run()
    assert len(at.latex) == len(other.solution)


def test_tries_are_kept_per_exercise_and_seed():
    exercise = make_exercise("beat_period", 8)
    at = start_exercise("beat_period", 8)
    typed = repr(1.3 * float(exercise.answers[0].value))
    answer_with(at, exercise, [typed])
    at.number_input(key="exercise_seed").set_value(9).run()
    assert not any("Try" in c.value for c in at.caption)  # a fresh seed: no tries
    at.number_input(key="exercise_seed").set_value(8).run()
    assert any("Try 1 of 3" in c.value for c in at.caption)
    assert at.text_input(key="answer-beat_period-8-0").value == typed


def test_page_links_to_the_exercise_system_with_a_query_the_app_accepts():
    exercise = make_exercise("natural_frequency", 4)
    at = start_exercise("natural_frequency", 4)
    answer_with(at, exercise, [f"{float(a.value):.6g}" for a in exercise.answers])
    [link] = at.get("page_link")
    parsed = _query.parse_query(dict(parse_qsl(link.proto.query_string)))
    assert parsed.ignored == () and parsed.config == exercise.config


def test_a_link_opens_the_same_exercise_and_seed_beside_the_sidebars_values():
    exercise = make_exercise("steady_state", 12)
    at = AppTest.from_file(APP, default_timeout=60)
    for name, value in {"exercise": "steady_state", "seed": "12", "m": "3"}.items():
        at.query_params[name] = value
    at.run()
    at.switch_page("pages/exercises.py").run()
    assert not at.exception and not at.warning  # nothing ignored: exercise and seed are known
    assert at.selectbox(key="exercise_kind").value == "steady_state"
    assert at.number_input(key="exercise_seed").value == 12
    assert exercise.question in [element.value for element in at.markdown]
    assert at.session_state["m"] == 3.0  # the sidebar's own value still works
    url = {name: str(value) for name, value in at.query_params.items()}
    assert url["exercise"] == "steady_state" and url["seed"] == "12"
    at.number_input(key="exercise_seed").set_value(13).run()
    url = {name: str(value) for name, value in at.query_params.items()}
    assert url["seed"] == "13" and url["m"] == "3" and url["exercise"] == "steady_state"


def test_a_bad_exercise_or_seed_in_a_link_is_named_and_the_defaults_used():
    at = AppTest.from_file(APP, default_timeout=60)
    at.query_params["exercise"] = "<b>nope</b>"
    at.query_params["seed"] = "-3"
    at.run()
    at.switch_page("pages/exercises.py").run()
    assert not at.exception
    [warning] = [w.value for w in at.warning]
    assert "exercise is not one of the exercises" in warning and "seed is not a whole number" in (
        warning
    )
    assert "<b>" not in warning
    assert at.selectbox(key="exercise_kind").value == next(iter(KINDS))
    assert at.number_input(key="exercise_seed").value == answer_sheet.DEFAULT_SEED


@pytest.mark.parametrize(
    ("params", "kind", "seed", "ignored"),
    [
        ({"exercise": "regime", "seed": "3"}, "regime", 3, ()),
        ({}, "natural_frequency", 1, ()),
        ({"exercise": "regime", "seed": "1e3"}, "regime", 1, ("seed",)),
        (
            {"exercise": "x", "seed": str(exercises.MAX_SEED + 1)},
            "natural_frequency",
            1,
            ("exercise", "seed"),
        ),
        ({"seed": "٣"}, "natural_frequency", 1, ("seed",)),  # an Arabic-Indic digit
    ],
)
def test_exercise_from_query(params, kind, seed, ignored):
    parsed = answer_sheet.exercise_from_query(params)
    assert (parsed.kind, parsed.seed) == (kind, seed)
    assert tuple(item.name for item in parsed.ignored) == ignored


def test_answer_sheet_prints_links_and_keys_that_open_and_match():
    command = [
        sys.executable,
        "-m",
        "sdofweb.app.content.answer_sheet",
        "--seeds",
        "1-3,7",
        "--url",
        "http://192.0.2.7:8501/",
    ]
    result = subprocess.run(
        command,
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=True,
        env={"PYTHONPATH": str(ROOT), "PATH": ""},
    )
    rows = list(csv.reader(io.StringIO(result.stdout)))
    assert rows[0] == ["exercise", "seed", "link", "answer", "key", "unit", "accepted"]
    expected = sum(len(make_exercise(k, s).answers) for k in KINDS for s in (1, 2, 3, 7))
    assert len(rows) == 1 + expected
    for kind, seed, link, label, key, unit, accepted in rows[1:]:
        parts = urlsplit(link)
        assert (parts.scheme, parts.netloc, parts.path) == ("http", "192.0.2.7:8501", "/exercises")
        opened = answer_sheet.exercise_from_query(dict(parse_qsl(parts.query)))
        assert (opened.kind, opened.seed, opened.ignored) == (kind, int(seed), ())
        exercise = make_exercise(kind, int(seed))
        index = [a.label for a in exercise.answers].index(label)
        assert unit == exercise.answers[index].unit
        assert accepted == exercise.answers[index].tolerance_text
        value = reference(exercise)[index]
        if isinstance(value, str):
            assert key == value
        else:
            assert float(key) == pytest.approx(float(value), rel=AGREEMENT.get(kind, 1e-5), abs=0)


def test_answer_sheet_refuses_bad_seeds_with_a_message():
    result = subprocess.run(
        [sys.executable, "-m", "sdofweb.app.content.answer_sheet", "--seeds", "5-1"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env={"PYTHONPATH": str(ROOT), "PATH": ""},
    )
    assert result.returncode == 2 and "seeds must run upwards" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize(
    ("text", "seeds"), [("1-3", [1, 2, 3]), ("4", [4]), ("1-2, 9", [1, 2, 9]), ("0-0", [0])]
)
def test_parse_seeds(text, seeds):
    assert answer_sheet.parse_seeds(text) == seeds


@pytest.mark.parametrize("text", ["", "a", "3-1", "-1", "1-", "1e3", str(exercises.MAX_SEED + 1)])
def test_parse_seeds_refuses_with_a_value_error(text):
    with pytest.raises(ValueError, match="seeds"):
        answer_sheet.parse_seeds(text)


@pytest.mark.parametrize("kind", KINDS)
def test_every_exercise_system_fits_the_sidebar(kind):
    for seed in SEEDS:
        config = make_exercise(kind, seed).config
        parsed = _query.parse_query(config.to_query())
        assert parsed.ignored == (), (seed, parsed.ignored)
        assert parsed.config == config


def test_relative_error_by_hand_and_beyond_float64():
    assert answers.relative_error(1.5, -2.0) == 1.75  # (1.5 + 2)/2
    assert answers.relative_error(-3.0, 0.0) == math.inf
    assert answers.relative_error(0.0, 0.0) == 0.0
    # 1e300 against 1e-30: about 1e330, beyond float64
    assert answers.relative_error(1e300, 1e-30) == math.inf
    # −1.7e308 against 1.7e308 is −2 (the difference −3.4e308 overflows; it gave −inf)
    assert answers.relative_error(-1.7e308, 1.7e308) == -2.0
    assert answers.relative_error(1.7e308, -1.7e308) == 2.0
    assert answers.relative_error(-1.7976931348623157e308, 1e308) == pytest.approx(
        -2.7976931348623157, rel=4e-16, abs=0
    )


@pytest.mark.parametrize(
    ("given", "key", "name"), [(-0.0, math.inf, "key"), (math.nan, 1.0, "given")]
)
def test_relative_error_of_a_non_finite_number_is_refused_by_name(given, key, name):
    # (−0 − inf)/inf was NaN
    with pytest.raises(ValueError, match=f"{name} must be finite"):
        answers.relative_error(given, key)


# Marking fairly, over a few hundred seeds of every exercise.

#: Seeds on which the marking properties are held.
FAIR_SEEDS = range(300)
NUMERIC_KINDS = [kind for kind in KINDS if kind != "regime"]


@pytest.mark.parametrize("kind", NUMERIC_KINDS)
def test_no_usual_mistake_is_marked_right_and_each_is_named_as_itself(kind):
    """Each usual mistake, computed here from the printed numbers by the wrong formula, is wrong
    and recognised as itself, not as another mistake, on every seed."""
    for seed in FAIR_SEEDS:
        exercise = make_exercise(kind, seed)
        for index, name, value in mistaken(exercise):
            answer = exercise.answers[index]
            verdict = judge(answer, float(value))
            assert not verdict.right, (seed, name, float(value), answer.value)
            assert verdict.mistake == name, (seed, name, verdict.mistake)


def three_figures(value) -> float:
    """``value`` rounded to 3 significant figures, as a student writes each step."""
    return float(f"{float(value):.3g}")


def honest_work(exercise: exercises.Exercise) -> list[list[float]]:
    """Each answer worked from the printed numbers by the textbook's routes, every intermediate
    (2π, g and 4π² too) rounded to 3 significant figures: the answers by each route."""
    r, q, kind = three_figures, exercise.question, exercise.kind
    two_pi = r(2 * math.pi)

    def num(name: str, unit: str) -> float:
        return float(read(q, name, unit))

    if kind == "natural_frequency":
        m, k = num("m", "kg"), num("k", "N/m")
        omega_n = r(math.sqrt(r(k / m)))
        return [[omega_n], [r(two_pi / omega_n), r(two_pi * r(math.sqrt(r(m / k))))]]
    if kind == "critical_damping":
        m, k = num("m", "kg"), num("k", "N/m")
        omega_n = r(math.sqrt(r(k / m)))
        return [[r(2 * r(math.sqrt(r(k * m)))), r(r(2 * m) * omega_n)]]
    if kind == "undamped_amplitude":
        m, k, x0, v0 = num("m", "kg"), num("k", "N/m"), num("x₀", "m"), num("v₀", "m/s")
        from_blow = r(v0 / r(math.sqrt(r(k / m))))
        return [[r(math.sqrt(r(r(x0**2) + r(from_blow**2))))]]
    if kind == "damped_vibration":
        m, k, c = num("m", "kg"), num("k", "N/m"), num("c", "N·s/m")
        omega_n = r(math.sqrt(r(k / m)))
        sigma = r(c / r(2 * m))
        zetas = [r(c / r(2 * r(math.sqrt(r(k * m))))), r(sigma / omega_n)]
        omega_d = [r(omega_n * r(math.sqrt(r(1 - r(zetas[0] ** 2)))))]
        omega_d.append(r(math.sqrt(r(r(k / m) - r(sigma**2)))))
        return [[omega_n], zetas, omega_d]
    if kind == "decrement":
        cycles, first, later = _decrement_reading(q)
        delta = r(r(math.log(r(float(first) / float(later)))) / cycles)
        exact = r(delta / r(math.sqrt(r(r(4 * math.pi**2) + r(delta**2)))))
        return [[delta], [exact, r(delta / two_pi)]]  # ζ ≈ δ/2π for small damping
    if kind == "steady_state":
        m, k, c = num("m", "kg"), num("k", "N/m"), num("c", "N·s/m")
        P0, omega = (float(v) for v in _forcing(q))
        beta = r(omega / r(math.sqrt(r(k / m))))
        zeta = r(c / r(2 * r(math.sqrt(r(k * m)))))
        below, across = r(1 - r(beta**2)), r(r(2 * zeta) * beta)
        amplitude = 1000 * r(r(P0 / k) / r(math.sqrt(r(r(below**2) + r(across**2)))))
        lag = r(math.degrees(math.atan2(across, below)))  # a calculator in degrees
        by_tangent = r(math.degrees(math.atan(r(across / below))))
        if below < 0:
            by_tangent = r(by_tangent + 180)
        return [[amplitude], [lag, by_tangent]]
    if kind == "beat_period":
        m, k = num("m", "kg"), num("k", "N/m")
        omega = float(re.search(r"sin\(([\d.e-]+) t\)", q).group(1))
        return [[r(two_pi / r(abs(r(math.sqrt(r(k / m))) - omega)))]]
    if kind == "cantilever":
        E = num("E", "GPa") * 1e9
        length, M = num("l", "m"), num("M", "kg")
        b, h = num("b", "mm") / 1000, num("h", "mm") / 1000
        second_moment = r(r(b * r(h**3)) / 12)
        k = r(r(3 * r(E * second_moment)) / r(length**3))
        deflection = r(r(M * r(9.80665)) / k)
        return [
            [k],
            [1000 * deflection],
            [r(math.sqrt(r(r(9.80665) / deflection))), r(math.sqrt(r(k / M)))],
        ]
    raise AssertionError(kind)


@pytest.mark.parametrize("kind", NUMERIC_KINDS)
def test_honest_three_figure_work_is_accepted(kind):
    for seed in FAIR_SEEDS:
        exercise = make_exercise(kind, seed)
        for answer, routes in zip(exercise.answers, honest_work(exercise), strict=True):
            for worked in routes:
                assert answer.check(worked), (seed, answer.label, worked, answer.value)


def test_the_phase_lag_tolerance_is_relative():
    """0.5° either side was ±14 % at ψ = 3.58°: the window is a share of the lag, so 0.5° off
    is refused wherever that share is smaller (56 of the 300 seeds), and never 6 % wide."""
    lags = [make_exercise("steady_state", seed).answers[1] for seed in FAIR_SEEDS]
    for seed, lag in zip(FAIR_SEEDS, lags, strict=True):
        value = float(lag.value)
        assert not lag.check(1.06 * value) and not lag.check(0.94 * value), (seed, value)
    refused = 0
    for seed, lag in zip(FAIR_SEEDS, lags, strict=True):
        value = float(lag.value)
        half_degree_accepted = lag.check(value + 0.5) and lag.check(value - 0.5)
        assert half_degree_accepted == (0.5 <= lag.tolerance * value), (seed, value)
        refused += not half_degree_accepted
    assert refused >= 30


@pytest.mark.parametrize("kind", NUMERIC_KINDS)
def test_a_placeholder_shows_the_form_never_a_number(kind):
    for seed in range(40):
        for answer in make_exercise(kind, seed).answers:
            assert answer.placeholder and not re.search(r"\d", answer.placeholder), answer


@pytest.mark.parametrize("query", [{}, {"exercise": "bogus", "seed": "-3"}])
def test_the_default_exercise_gives_nothing_away_in_its_boxes(query):
    at = AppTest.from_file(APP, default_timeout=60)
    for name, value in query.items():
        at.query_params[name] = value
    at.run()
    at.switch_page("pages/exercises.py").run()
    assert not at.exception
    exercise = make_exercise(next(iter(KINDS)), answer_sheet.DEFAULT_SEED)
    placeholders = [box.proto.placeholder for box in at.text_input if box.key.startswith("answer")]
    assert len(placeholders) == len(exercise.answers)
    for answer, placeholder in zip(exercise.answers, placeholders, strict=True):
        assert answer.unit in placeholder and not re.search(r"\d", placeholder), placeholder


def test_an_unreadable_box_never_costs_a_try():
    exercise = make_exercise("natural_frequency", 1)
    progress = feedback.Progress()
    wrong_period = repr(1.3 * float(exercise.answers[1].value))
    for typed in (["7,303 rad/s", wrong_period], ["", wrong_period], ["7,303", "0.5"]):
        progress.check(exercise, typed)
    assert progress.tries == 0 and not progress.solution_open
    progress.check(exercise, ["7.303", wrong_period])
    assert progress.tries == 1


def test_the_page_says_how_precisely_to_work_and_an_unreadable_box_is_not_a_try():
    exercise = make_exercise("natural_frequency", 1)
    at = start_exercise("natural_frequency", 1)
    helps = "\n".join(box.help for box in at.text_input)  # each entry's help says how to work
    assert f"{exercises.WORKING_FIGURES} significant figures" in helps
    for answer in exercise.answers:
        assert answer.tolerance_text in helps
    wrong_period = repr(1.3 * float(exercise.answers[1].value))
    for _ in range(feedback.TRIES_BEFORE_SOLUTION + 1):
        answer_with(at, exercise, ["7,303 rad/s", wrong_period])
        assert not at.exception and not at.latex  # no solution opened
    assert not any("Try" in caption.value for caption in at.caption)
    assert any("Not counted as a try" in caption.value for caption in at.caption)
