"""Predict-then-check exercises: a system made from a seed, the answer key, the worked solution.

Every exercise follows a section of the paper. Its numbers come from a numpy ``Generator`` seeded by
the exercise and an integer seed, so a teacher can hand each student a seed and later regenerate the
same system; its answers come from the core (:class:`~sdofweb.oscillator.Oscillator`,
:func:`~sdofweb.frequency.frequency_response`, :func:`~sdofweb.phenomena.beat_period`,
:mod:`~sdofweb.elements`...), each with the tolerance that honest work to
:data:`WORKING_FIGURES` significant figures needs and the usual mistakes
(:mod:`sdofweb.app.content._answers`). Links to an exercise and the teacher's answer sheet are in
:mod:`sdofweb.app.content.answer_sheet`. No Streamlit here.

>>> exercise = make_exercise("natural_frequency", seed=7)
>>> exercise == make_exercise("natural_frequency", seed=7)
True
>>> answer = exercise.answers[0]
>>> answer.check(answer.value), answer.check(1.05 * answer.value)
(True, False)
>>> answer.mistake(exercise.config.k / exercise.config.m).name
'square root forgotten'
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from sdofweb import elements, phenomena
from sdofweb.app.content import latex
from sdofweb.app.content._answers import Answer, Mistake
from sdofweb.app.parameters import Config, format_number
from sdofweb.frequency import frequency_response, phase_lag
from sdofweb.oscillator import Oscillator

__all__ = [
    "KINDS",
    "MAX_SEED",
    "MAX_TOLERANCE",
    "RANDOM_STREAMS",
    "REGIME_CHOICES",
    "ROUTE_MARGIN",
    "SEPARATION",
    "TWO_PI",
    "WORKING_FIGURES",
    "Exercise",
    "make_exercise",
    "precision_text",
]

#: Significant figures a student keeps in every intermediate step of the textbook method; each
#: answer's tolerance is the error that rounding to them can bring (see :func:`Answer.tolerance`).
WORKING_FIGURES = 3
#: Factor on the propagated rounding bound of the worked solution's route, for a student whose
#: route rounds other intermediates (k/m or √k and √m, σ/ωn or c/c_c).
ROUTE_MARGIN = 1.25
#: Largest relative tolerance a seed's system is drawn with: givens for which 3-figure work
#: could be further off than this are drawn again.
MAX_TOLERANCE = 0.05
#: How far apart the key and the usual mistakes must lie: their acceptance windows, each widened
#: by this factor, do not overlap (givens for which they would are drawn again).
SEPARATION = 1.2
#: Draws of an exercise's givens before the last one is kept with its indistinguishable mistakes
#: left out.
_MAX_DRAWS = 400
#: Range in m of the cantilever exercise's static deflection (drawn again until inside).
MIN_DEFLECTION, MAX_DEFLECTION = 0.5e-3, 30e-3
#: The regimes a student chooses from.
REGIME_CHOICES = ("underdamped", "critically damped", "overdamped")


def _half_unit(value: float, figures: int = WORKING_FIGURES) -> float:
    """The most that rounding ``value`` to ``figures`` significant figures can move it."""
    if value == 0.0:
        return 0.0
    return 0.5 * 10.0 ** (math.floor(math.log10(abs(value))) - figures + 1)


@dataclass(frozen=True)
class _Worked:
    """A number as a student works it by hand: its exact value and a bound of the error that
    rounding every step to :data:`WORKING_FIGURES` significant figures brings (first order).

    Each operation rounds its result; a given printed exactly has no error; a constant such as
    2π is rounded too (6.28). Hand-written rather than a library's: ``uncertainties`` adds
    standard deviations in quadrature, and a mark needs the worst case.
    """

    value: float
    error: float = 0.0

    @staticmethod
    def rounded(value: float, error: float = 0.0) -> _Worked:
        return _Worked(value, error + _half_unit(value))

    @staticmethod
    def _of(other: _Worked | float) -> _Worked:
        return other if isinstance(other, _Worked) else _Worked(float(other))

    def __add__(self, other: _Worked | float) -> _Worked:
        o = self._of(other)
        return _Worked.rounded(self.value + o.value, self.error + o.error)

    def __sub__(self, other: _Worked | float) -> _Worked:
        o = self._of(other)
        return _Worked.rounded(self.value - o.value, self.error + o.error)

    def __rsub__(self, other: float) -> _Worked:
        return self._of(other) - self

    def __mul__(self, other: _Worked | float) -> _Worked:
        o = self._of(other)
        error = abs(o.value) * self.error + abs(self.value) * o.error
        return _Worked.rounded(self.value * o.value, error)

    def __rmul__(self, other: float) -> _Worked:
        return self * other

    def __truediv__(self, other: _Worked | float) -> _Worked:
        o = self._of(other)
        error = self.error / abs(o.value) + abs(self.value) * o.error / o.value**2
        return _Worked.rounded(self.value / o.value, error)

    def __rtruediv__(self, other: _Worked | float) -> _Worked:
        return self._of(other) / self

    def __pow__(self, power: int) -> _Worked:
        error = abs(power * self.value ** (power - 1)) * self.error
        return _Worked.rounded(self.value**power, error)

    def __abs__(self) -> _Worked:
        return _Worked(abs(self.value), self.error)

    def sqrt(self) -> _Worked:
        root = math.sqrt(self.value)
        return _Worked.rounded(root, self.error / (2.0 * root))

    def log(self) -> _Worked:
        return _Worked.rounded(math.log(self.value), self.error / self.value)

    def scaled(self, factor: float) -> _Worked:
        """A change of unit (m to mm): exact, not rounded again."""
        return _Worked(self.value * factor, self.error * abs(factor))

    @property
    def relative(self) -> float:
        return self.error / abs(self.value)


def _angle(y: _Worked, x: _Worked) -> _Worked:
    """atan2(y, x) in degrees as worked by hand: the angle in radians, then in degrees, rounded."""
    radians = _Worked.rounded(
        math.atan2(y.value, x.value),
        (abs(x.value) * y.error + abs(y.value) * x.error) / (x.value**2 + y.value**2),
    )
    return radians * (180.0 / math.pi)


_TWO_PI_WORKED = _Worked.rounded(2.0 * math.pi)
_G_WORKED = _Worked.rounded(elements.STANDARD_GRAVITY)
_FOUR_PI_SQUARED_WORKED = _Worked.rounded(4.0 * math.pi**2)


def _tolerance(*routes: _Worked, extra: float = 0.0) -> float:
    """The relative tolerance of an answer worked by ``routes``: :data:`ROUTE_MARGIN` times the
    largest propagated bound, plus ``extra`` (an approximation's own error), rounded up to 2
    significant digits."""
    tolerance = ROUTE_MARGIN * max(route.relative for route in routes) + extra
    step = 10.0 ** (math.floor(math.log10(tolerance)) - 1)
    return float(format_number(math.ceil(tolerance / step - 1e-9) * step, 2))


@dataclass(frozen=True)
class Exercise:
    """One generated exercise.

    Attributes
    ----------
    kind : str
        Key of :data:`KINDS`, e.g. ``"beat_period"``.
    seed : int
        The seed it was generated from.
    title : str
        Short title.
    section : str
        The paper's section it follows, e.g. ``"§6 Forced vibration without damping"``.
    question : str
        The task with the system's numbers, in Markdown.
    answers : tuple of Answer
        What the student types, in order.
    solution : tuple of str
        The worked solution with the system's numbers, one LaTeX line each.
    config : Config
        The system (and start, force, duration) that the revealed chart draws.
    chart : str
        ``"time"`` (x, v, a against t) or ``"frequency"`` (k|H| and ψ against β).
    caption : str
        Text alternative of the chart, with its key numbers.
    """

    kind: str
    seed: int
    title: str
    section: str
    question: str
    answers: tuple[Answer, ...]
    solution: tuple[str, ...]
    config: Config
    chart: str
    caption: str


def _nice(rng: np.random.Generator, low: float, high: float, digits: int = 2) -> float:
    """A log-uniform number in [low, high] rounded to ``digits`` significant digits."""
    value = 10.0 ** rng.uniform(math.log10(low), math.log10(high))
    return float(f"{value:.{digits}g}")


def _n(value: float, digits: int = 4) -> str:
    """A number for the question text, e.g. ``"0.0125"``."""
    return format_number(value, digits)


def _tex(value: float, digits: int = 4) -> str:
    """A number for a LaTeX line."""
    return latex.number(value, digits)


def _subscript(number: int) -> str:
    """``number`` in Unicode subscript digits, e.g. ``"₅"``."""
    return str(number).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


def _periods(osc: Oscillator, count: float) -> float:
    """``count`` natural periods in s, to 3 significant digits."""
    return float(f"{count * osc.period_n:.3g}")


TWO_PI = 2.0 * math.pi


def _root_forgotten(value: float, under: str, symbol: str) -> Mistake:
    return Mistake("square root forgotten", f"{under}; {symbol} is its square root.", value)


def _hertz(omega: float, symbol: str) -> Mistake:
    return Mistake(
        "hertz for rad/s",
        f"{symbol}/2π, the frequency in Hz (cycles per second); in rad/s it is 2π times that.",
        omega / TWO_PI,
    )


def _period_for_frequency(omega: float, symbol: str, period_symbol: str) -> Mistake:
    return Mistake(
        "period for frequency",
        f"the period {period_symbol} = 2π/{symbol}, a time; {symbol} is a rate, in rad/s.",
        TWO_PI / omega,
    )


def _per_cent(ratio: float) -> Mistake:
    return Mistake(
        "per cent without the % sign",
        "the ratio in per cent; type it as a plain ratio, or add the % sign.",
        100.0 * ratio,
    )


def _natural_frequency(rng: np.random.Generator, seed: int) -> Exercise:
    m = _nice(rng, 0.5, 50.0)
    k = _nice(rng, m * 4.0, m * 400.0)
    osc = Oscillator(m=m, c=0.0, k=k)
    config = Config(m=m, k=k, c=0.0, x0=0.1, v0=0.0, duration=_periods(osc, 4.0))
    omega_n_worked = (_Worked(k) / m).sqrt()
    period_worked = _TWO_PI_WORKED / omega_n_worked
    period_by_root = _TWO_PI_WORKED * (_Worked(m) / k).sqrt()
    return Exercise(
        "natural_frequency",
        seed,
        "Natural frequency and period",
        "§2 Periodic motion, §4 Free vibration without damping",
        f"A mass m = {_n(m)} kg hangs on a spring of stiffness k = {_n(k)} N/m, without damping. "
        "Predict its natural circular frequency ωn and the period τ of its free vibration.",
        (
            Answer(
                "natural frequency ωn (rad/s)",
                r"\omega_n",
                "rad/s",
                osc.omega_n,
                tolerance=_tolerance(omega_n_worked),
                hint="ωn follows from k and m alone.",
                mistakes=(
                    _root_forgotten(k / m, "k/m", "ωn"),
                    _hertz(osc.omega_n, "ωn"),
                    Mistake(
                        "a factor 2π too many",
                        "2π ωn; ωn in rad/s already counts 2π per cycle.",
                        TWO_PI * osc.omega_n,
                    ),
                    _period_for_frequency(osc.omega_n, "ωn", "τ"),
                    Mistake(
                        "m and k swapped", "√(m/k); ωn is stiffness over mass.", (m / k) ** 0.5
                    ),
                ),
            ),
            Answer(
                "period τ (s)",
                r"\tau",
                "s",
                osc.period_n,
                tolerance=_tolerance(period_worked, period_by_root),
                hint="One period is one cycle of the motion, 2π radians of ωn t.",
                mistakes=(
                    Mistake("2π forgotten", "1/ωn; one cycle is 2π radians.", 1.0 / osc.omega_n),
                    Mistake("frequency for period", "ωn, a rate; τ is a time.", osc.omega_n),
                    Mistake("frequency for period", "fn = ωn/2π, in Hz; τ is a time.", osc.f_n),
                    Mistake("square root forgotten", "2π m/k; τ = 2π/ωn.", TWO_PI * m / k),
                ),
            ),
        ),
        (
            rf"\omega_n = \sqrt{{k/m}} = \sqrt{{{_tex(k)}/{_tex(m)}}} = {_tex(osc.omega_n)}"
            r"\ \mathrm{rad/s}",
            rf"\tau = 2\pi/\omega_n = 2\pi/{_tex(osc.omega_n)} = {_tex(osc.period_n)}\ \mathrm{{s}}"
            rf"\quad (f_n = 1/\tau = {_tex(osc.f_n)}\ \mathrm{{Hz}})",
        ),
        config,
        "time",
        f"Free undamped vibration from x₀ = 0.1 m: a cosine whose crests are τ = "
        f"{_n(osc.period_n)} s apart (ωn = {_n(osc.omega_n)} rad/s), four periods shown.",
    )


def _undamped_amplitude(rng: np.random.Generator, seed: int) -> Exercise:
    m = _nice(rng, 0.5, 20.0)
    k = _nice(rng, m * 4.0, m * 100.0)
    x0 = _nice(rng, 0.01, 0.2) * rng.choice((-1.0, 1.0))
    v0 = _nice(rng, 0.1, 2.0) * rng.choice((-1.0, 1.0))
    osc = Oscillator(m=m, c=0.0, k=k)
    amplitude_phase = osc.free_amplitude_phase(x0, v0)
    assert amplitude_phase is not None  # undamped: it oscillates
    amplitude, _ = amplitude_phase
    config = Config(m=m, k=k, c=0.0, x0=x0, v0=v0, duration=_periods(osc, 3.0))
    from_blow = _Worked(v0) / (_Worked(k) / m).sqrt()
    amplitude_worked = (_Worked(x0) ** 2 + from_blow**2).sqrt()
    return Exercise(
        "undamped_amplitude",
        seed,
        "Amplitude of a free vibration",
        "§4 Free vibration without damping",
        f"An undamped system with m = {_n(m)} kg and k = {_n(k)} N/m starts from "
        f"x₀ = {_n(x0)} m with v₀ = {_n(v0)} m/s (a pull and a blow at once). "
        "Predict the amplitude X of the motion x = X cos(ωn t − φ).",
        (
            Answer(
                "amplitude X (m)",
                "X",
                "m",
                amplitude,
                tolerance=_tolerance(amplitude_worked),
                hint="Both the start displacement and the start velocity set the amplitude.",
                mistakes=(
                    Mistake("v₀ left out", "|x₀| alone; the blow v₀ adds to the swing.", abs(x0)),
                    Mistake(
                        "x₀ left out",
                        "|v₀|/ωn alone; the pull x₀ adds to the swing.",
                        abs(v0) / osc.omega_n,
                    ),
                    Mistake(
                        "added, not combined",
                        "|x₀| + |v₀|/ωn; the two parts are a quarter period apart, so they add "
                        "like the sides of a right triangle.",
                        abs(x0) + abs(v0) / osc.omega_n,
                    ),
                    Mistake(
                        "v₀ not divided by ωn",
                        "√(x₀² + v₀²), which adds m to m/s; v₀/ωn is a length.",
                        math.hypot(x0, v0),
                    ),
                    Mistake(
                        "millimetres for metres",
                        "X in mm; it is asked in m.",
                        1000.0 * math.hypot(x0, v0 / osc.omega_n),
                    ),
                ),
            ),
        ),
        (
            rf"\omega_n = \sqrt{{k/m}} = \sqrt{{{_tex(k)}/{_tex(m)}}} = {_tex(osc.omega_n)}"
            r"\ \mathrm{rad/s}",
            r"x = \frac{v_0}{\omega_n}\sin\omega_n t + x_0\cos\omega_n t"
            r"\ \Rightarrow\ X = \sqrt{x_0^2 + (v_0/\omega_n)^2}",
            rf"X = \sqrt{{({_tex(x0)})^2 + ({_tex(v0)}/{_tex(osc.omega_n)})^2}}"
            rf" = {_tex(amplitude)}\ \mathrm{{m}}",
        ),
        config,
        "time",
        f"Free undamped vibration from x₀ = {_n(x0)} m, v₀ = {_n(v0)} m/s: the displacement "
        f"swings between ±X = ±{_n(amplitude)} m, first reached after the start.",
    )


def _regime(rng: np.random.Generator, seed: int) -> Exercise:
    root_m, root_k = int(rng.integers(1, 6)), int(rng.integers(2, 21))
    m, k = float(root_m**2), float(root_k**2)
    critical = 2.0 * root_m * root_k
    regime = str(rng.choice(REGIME_CHOICES))
    if regime == "critically damped":
        c = critical
    elif regime == "underdamped":
        c = float(f"{critical * rng.uniform(0.05, 0.7):.2g}")
    else:
        c = float(f"{critical * rng.uniform(1.4, 4.0):.2g}")
    osc = Oscillator(m=m, c=c, k=k)
    config = Config(m=m, k=k, c=c, x0=0.1, v0=0.0, duration=_periods(osc, 2.0))
    comparison = "<" if c < critical else ("=" if c == critical else ">")
    return Exercise(
        "regime",
        seed,
        "Which damping regime?",
        "§5 Free vibration with damping",
        f"A system has m = {_n(m)} kg, k = {_n(k)} N/m and c = {_n(c)} N·s/m. Released from "
        "x₀ = 0.1 m at rest, does it oscillate, return as fast as possible without overshoot, "
        "or creep back? Name its regime.",
        (
            Answer(
                "regime",
                r"\text{regime}",
                "",
                osc.regime,
                REGIME_CHOICES,
                hint="Compare c with the critical damping c_c = 2√(km): below, at or above it?",
            ),
        ),
        (
            rf"c_c = 2\sqrt{{km}} = 2\sqrt{{{_tex(k)}\times{_tex(m)}}} = {_tex(critical)}"
            r"\ \mathrm{N\,s/m}",
            rf"\zeta = c/c_c = {_tex(c)}/{_tex(critical)} = {_tex(osc.zeta)}",
            rf"c {comparison} c_c\ \Rightarrow\ \text{{{osc.regime}}}",
        ),
        config,
        "time",
        f"Free response from x₀ = 0.1 m with ζ = {_n(osc.zeta)}: "
        + {
            "underdamped": "the mass overshoots and oscillates inside a decaying envelope.",
            "critically damped": "the mass returns to rest without crossing zero, fastest.",
            "overdamped": "the mass creeps back to rest without crossing zero, slowly.",
        }[osc.regime],
    )


def _critical_damping(rng: np.random.Generator, seed: int) -> Exercise:
    m = _nice(rng, 0.5, 50.0)
    k = _nice(rng, m * 4.0, m * 400.0)
    osc = Oscillator(m=m, c=0.0, k=k)
    critical = osc.c_critical
    config = Config(m=m, k=k, c=critical, x0=0.1, v0=0.0, duration=_periods(osc, 2.0))
    critical_worked = 2.0 * (_Worked(k) * m).sqrt()
    critical_by_omega = (2.0 * _Worked(m)) * (_Worked(k) / m).sqrt()
    return Exercise(
        "critical_damping",
        seed,
        "Critical damping",
        "§5 Free vibration with damping",
        f"For m = {_n(m)} kg and k = {_n(k)} N/m, what damping coefficient c makes the system "
        "critically damped (released from rest, the fastest return without overshoot)?",
        (
            Answer(
                "critical damping c_c (N·s/m)",
                "c_c",
                "N·s/m",
                critical,
                tolerance=_tolerance(critical_worked, critical_by_omega),
                hint="Critical damping makes the two roots of m s² + c s + k = 0 equal.",
                mistakes=(
                    Mistake("factor 2 forgotten", "√(km); c_c is twice that.", math.sqrt(k * m)),
                    Mistake("square root forgotten", "2km; c_c = 2√(km).", 2.0 * k * m),
                    Mistake("m forgotten", "2ωn = 2√(k/m); c_c = 2mωn.", 2.0 * osc.omega_n),
                ),
            ),
        ),
        (
            r"(c/m)^2 = 4k/m\ \Rightarrow\ c_c = 2\sqrt{km}",
            rf"c_c = 2\sqrt{{{_tex(k)}\times{_tex(m)}}} = {_tex(critical)}\ \mathrm{{N\,s/m}}",
            rf"\text{{equivalently }} c_c = 2m\omega_n = 2\times{_tex(m)}\times{_tex(osc.omega_n)}",
        ),
        config,
        "time",
        f"Critically damped free response (c = {_n(critical)} N·s/m) from x₀ = 0.1 m: the "
        "displacement decays to zero without crossing it.",
    )


def _damped_vibration(rng: np.random.Generator, seed: int) -> Exercise:
    m = _nice(rng, 0.5, 20.0)
    k = _nice(rng, m * 4.0, m * 400.0)
    c = float(f"{rng.uniform(0.25, 0.7) * 2.0 * math.sqrt(k * m):.2g}")
    osc = Oscillator(m=m, c=c, k=k)
    config = Config(m=m, k=k, c=c, x0=0.1, v0=0.0, duration=_periods(osc, 4.0))
    omega_n, zeta, omega_d = osc.omega_n, osc.zeta, osc.omega_d
    omega_n_worked = (_Worked(k) / m).sqrt()
    zeta_worked = c / (2.0 * (_Worked(k) * m).sqrt())
    decay_rate = _Worked(c) / (2.0 * m)
    zeta_by_decay_rate = decay_rate / omega_n_worked
    omega_d_worked = omega_n_worked * (1.0 - zeta_worked**2).sqrt()
    omega_d_by_roots = (_Worked(k) / m - decay_rate**2).sqrt()
    return Exercise(
        "damped_vibration",
        seed,
        "Damped free vibration",
        "§5 Free vibration with damping",
        f"A system has m = {_n(m)} kg, k = {_n(k)} N/m and c = {_n(c)} N·s/m. Released from "
        "x₀ = 0.1 m at rest, it oscillates inside a decaying envelope. Predict its natural "
        "frequency ωn, its damping ratio ζ and the frequency ωd at which it actually oscillates.",
        (
            Answer(
                "natural frequency ωn (rad/s)",
                r"\omega_n",
                "rad/s",
                omega_n,
                tolerance=_tolerance(omega_n_worked),
                hint="ωn is the frequency without damping: it follows from k and m alone.",
                mistakes=(
                    _root_forgotten(k / m, "k/m", "ωn"),
                    _hertz(omega_n, "ωn"),
                    Mistake(
                        "damped for natural frequency",
                        "ωd, the damped frequency; ωn is the one without damping.",
                        omega_d,
                    ),
                    _period_for_frequency(omega_n, "ωn", "τ"),
                ),
            ),
            Answer(
                "damping ratio ζ",
                r"\zeta",
                "",
                zeta,
                tolerance=_tolerance(zeta_worked, zeta_by_decay_rate),
                hint="ζ compares c with the critical damping c_c = 2√(km).",
                mistakes=(
                    Mistake("c for ζ", "c itself; ζ = c/c_c is a ratio without unit.", c),
                    Mistake("factor 2 forgotten", "c/√(km); c_c = 2√(km).", c / math.sqrt(k * m)),
                    Mistake("σ for ζ", "σ = c/2m, the decay rate in 1/s; ζ = σ/ωn.", c / (2.0 * m)),
                    _per_cent(zeta),
                ),
            ),
            Answer(
                "damped frequency ωd (rad/s)",
                r"\omega_d",
                "rad/s",
                omega_d,
                tolerance=_tolerance(omega_d_worked, omega_d_by_roots),
                hint="Damping slows the oscillation: ωd is a little below ωn.",
                mistakes=(
                    Mistake(
                        "natural for damped frequency",
                        "ωn, the frequency without damping; ωd = ωn√(1 − ζ²).",
                        omega_n,
                    ),
                    Mistake(
                        "square root forgotten",
                        "ωn(1 − ζ²); ωd = ωn√(1 − ζ²).",
                        omega_n * (1.0 - zeta**2),
                    ),
                    _hertz(omega_d, "ωd"),
                    _period_for_frequency(omega_d, "ωd", "T_d"),
                ),
            ),
        ),
        (
            rf"\omega_n = \sqrt{{k/m}} = \sqrt{{{_tex(k)}/{_tex(m)}}} = {_tex(omega_n)}"
            r"\ \mathrm{rad/s}",
            rf"\zeta = \frac{{c}}{{2\sqrt{{km}}}} = \frac{{{_tex(c)}}}{{2\sqrt{{{_tex(k)}\times"
            rf"{_tex(m)}}}}} = {_tex(zeta)}",
            rf"\omega_d = \omega_n\sqrt{{1-\zeta^2}} = {_tex(omega_n)}\sqrt{{1-{_tex(zeta)}^2}}"
            rf" = {_tex(omega_d)}\ \mathrm{{rad/s}}",
        ),
        config,
        "time",
        f"Free decay from x₀ = 0.1 m with ζ = {_n(zeta)}: the crests are T_d = 2π/ωd = "
        f"{_n(TWO_PI / omega_d)} s apart (ωd = {_n(omega_d)} rad/s, ωn = {_n(omega_n)} rad/s), "
        "four natural periods shown.",
    )


def _decrement(rng: np.random.Generator, seed: int) -> Exercise:
    m = _nice(rng, 0.5, 20.0)
    k = _nice(rng, m * 4.0, m * 400.0)
    zeta = _nice(rng, 0.01, 0.15)
    cycles = int(rng.integers(2, 6))
    osc = Oscillator.from_zeta(m=m, k=k, zeta=zeta)
    assert osc.period_d is not None  # ζ ≤ 0.15: it oscillates
    duration = round((cycles + 1.5) * osc.period_d, 2)
    t = np.linspace(0.0, duration, 60 * (cycles + 2) + 1)
    peaks = phenomena.log_decrement_reading(osc, t=t, x0=0.1, v0=0.0)
    (t1, x1), (tn, xn) = (
        (peaks.peak_t[0], peaks.peak_x[0]),
        (
            peaks.peak_t[cycles],
            peaks.peak_x[cycles],
        ),
    )
    config = Config(m=m, k=k, damping_mode="zeta", zeta=zeta, x0=0.1, v0=0.0, duration=duration)
    delta = osc.log_decrement
    assert delta is not None  # ζ ≤ 0.15: underdamped
    # the crests as printed (5 digits), each off the exact crest x0 e^(−jδ) by its printing
    first, later = (
        _Worked(0.1 * math.exp(-j * delta), abs(float(_n(x, 5)) - 0.1 * math.exp(-j * delta)))
        for j, x in ((1, x1), (1 + cycles, xn))
    )
    delta_worked = (first / later).log() / cycles
    zeta_worked = delta_worked / (_FOUR_PI_SQUARED_WORKED + delta_worked**2).sqrt()
    zeta_small_damping = delta_worked / _TWO_PI_WORKED  # ζ ≈ δ/2π, off by about δ²/8π²
    approximation = abs(delta / TWO_PI - osc.zeta) / osc.zeta
    crest_ratio = float(_n(x1, 5)) / float(_n(xn, 5))  # as the student reads the crests
    return Exercise(
        "decrement",
        seed,
        "Damping from two peaks",
        "§5 Free vibration with damping; the lab",
        f"A free decay released from x₀ = 0.1 m shows a crest x₁ = {_n(x1, 5)} m at "
        f"t = {_n(t1)} s and, {cycles} cycles later, a crest x{_subscript(cycles + 1)} = "
        f"{_n(xn, 5)} m at "
        f"t = {_n(tn)} s. Predict the logarithmic decrement δ per cycle and the damping ratio ζ.",
        (
            Answer(
                "logarithmic decrement δ (per cycle)",
                r"\delta",
                "",
                delta,
                tolerance=_tolerance(delta_worked),
                hint="δ is the natural logarithm of the ratio of two crests one cycle apart.",
                mistakes=(
                    Mistake(
                        "not divided by the cycles",
                        f"ln(x₁/x{_subscript(cycles + 1)}) over all {cycles} cycles; δ is per "
                        "cycle.",
                        math.log(crest_ratio),
                    ),
                    Mistake(
                        "crests counted, not cycles",
                        f"the logarithm divided by {cycles + 1}; from x₁ to "
                        f"x{_subscript(cycles + 1)} there are {cycles} cycles.",
                        math.log(crest_ratio) / (cycles + 1),
                    ),
                    Mistake(
                        "log10 for ln",
                        "a decimal logarithm; δ uses the natural one, ln.",
                        math.log10(crest_ratio) / cycles,
                    ),
                ),
            ),
            Answer(
                "damping ratio ζ",
                r"\zeta",
                "",
                osc.zeta,
                tolerance=_tolerance(zeta_worked, zeta_small_damping, extra=approximation),
                hint="ζ follows from δ alone.",
                mistakes=(
                    Mistake(
                        "δ for ζ",
                        "the decrement δ itself; ζ is smaller.",
                        math.log(crest_ratio) / cycles,
                    ),
                    _per_cent(osc.zeta),
                ),
            ),
        ),
        (
            rf"\delta = \frac1n\ln\frac{{x_1}}{{x_{{1+n}}}} = \frac1{{{cycles}}}"
            rf"\ln\frac{{{_tex(x1, 5)}}}{{{_tex(xn, 5)}}} = {_tex(delta)}",
            rf"\zeta = \frac{{\delta}}{{\sqrt{{4\pi^2 + \delta^2}}}} = "
            rf"\frac{{{_tex(delta)}}}{{\sqrt{{4\pi^2 + {_tex(delta)}^2}}}} = {_tex(osc.zeta)}",
            rf"\text{{check: }} T_d = ({_tex(tn)} - {_tex(t1)})/{cycles} = {_tex(osc.period_d)}"
            r"\ \mathrm{s}",
        ),
        config,
        "time",
        f"Free decay with ζ = {_n(osc.zeta)}: each crest is e^(−δ) = {_n(math.exp(-delta))} "
        f"times the one before, one damped period T_d = {_n(osc.period_d)} s later.",
    )


def _steady_state(rng: np.random.Generator, seed: int) -> Exercise:
    m = _nice(rng, 0.5, 20.0)
    k = _nice(rng, m * 4.0, m * 400.0)
    zeta = _nice(rng, 0.05, 0.5)
    c = float(f"{zeta * 2.0 * math.sqrt(k * m):.2g}")
    osc = Oscillator(m=m, c=c, k=k)
    beta = rng.uniform(0.3, 0.85) if rng.uniform() < 0.5 else rng.uniform(1.2, 2.5)
    omega = float(f"{beta * osc.omega_n:.3g}")
    P0 = _nice(rng, 0.002 * k, 0.05 * k)
    receptance = complex(frequency_response(osc, omega))
    amplitude_mm = 1000.0 * P0 * abs(receptance)
    lag_rad = float(phase_lag(osc, omega))
    lag = math.degrees(lag_rad)
    ratio = omega / osc.omega_n
    config = Config(m=m, k=k, c=c, x0=0.0, v0=0.0, P0=P0, omega=omega, duration=60.0)

    def amplitude_mm_and_lag(beta: float, damping: float) -> tuple[float, float]:
        """X in mm and ψ in degrees by the textbook formulas, for a mistaken β or ζ."""
        size = math.hypot(1.0 - beta**2, 2.0 * damping * beta)
        return 1000.0 * P0 / k / size, math.degrees(math.atan2(2.0 * damping * beta, 1.0 - beta**2))

    beta_worked = omega / (_Worked(k) / m).sqrt()
    zeta_worked = c / (2.0 * (_Worked(k) * m).sqrt())
    below = 1.0 - beta_worked**2
    across = (2.0 * zeta_worked) * beta_worked
    amplitude_worked = (_Worked(P0) / k / (below**2 + across**2).sqrt()).scaled(1000.0)
    lag_worked = _angle(across, below)
    with_c = amplitude_mm_and_lag(ratio, c)
    c_for_zeta = "with c in place of ζ; ζ = c/(2√(km)) is a ratio, c a coefficient in N·s/m."
    # β = ω/ωd for ω/ωn is not looked for: it moves β by about ζ²/2, within the rounding of
    # 3-figure work for most damping ratios here (the damped vibration exercise asks ωn and ωd).
    return Exercise(
        "steady_state",
        seed,
        "Steady amplitude and phase lag",
        "§7 Forced vibration with damping",
        f"A system with m = {_n(m)} kg, k = {_n(k)} N/m and c = {_n(c)} N·s/m is driven by "
        f"P = {_n(P0)} sin({_n(omega)} t) N. Predict the amplitude X of the steady motion "
        "x_p = X sin(ωt − ψ), in millimetres, and its phase lag ψ behind the force, in degrees.",
        (
            Answer(
                "steady amplitude X (mm)",
                "X",
                "mm",
                amplitude_mm,
                tolerance=_tolerance(amplitude_worked),
                hint="X is the static deflection P₀/k times the amplification at β = ω/ωn.",
                mistakes=(
                    Mistake(
                        "static deflection only",
                        "P₀/k; the amplification at β multiplies it.",
                        1000.0 * P0 / k,
                    ),
                    Mistake(
                        "metres for millimetres", "X in m; it is asked in mm.", P0 * abs(receptance)
                    ),
                    Mistake("c for ζ", f"the amplitude {c_for_zeta}", with_c[0]),
                    Mistake(
                        "damping left out",
                        "the undamped amplitude; the term (2ζβ)² belongs under the root.",
                        1000.0 * P0 / k / abs(1.0 - ratio**2),
                    ),
                ),
            ),
            Answer(
                "phase lag ψ (°)",
                r"\psi",
                "°",
                lag,
                tolerance=_tolerance(lag_worked),
                hint="The lag is below 90° under resonance and above 90° over it.",
                mistakes=(
                    Mistake(
                        "radians for degrees", "ψ in radians; it is asked in degrees.", lag_rad
                    ),
                    Mistake("c for ζ", f"the lag {c_for_zeta}", with_c[1]),
                    *(  # below resonance atan is atan2
                        Mistake(
                            "atan for atan2",
                            "atan(2ζβ/(1 − β²)), 180° off above resonance; the lag lies between "
                            "0 and 180°.",
                            math.degrees(math.atan(2.0 * osc.zeta * ratio / (1.0 - ratio**2))),
                        ),
                    )[: ratio > 1.0],
                ),
            ),
        ),
        (
            rf"\omega_n = \sqrt{{k/m}} = {_tex(osc.omega_n)}\ \mathrm{{rad/s}},\quad "
            rf"\beta = \omega/\omega_n = {_tex(ratio)},\quad \zeta = c/2\sqrt{{km}} = "
            rf"{_tex(osc.zeta)}",
            rf"X = \frac{{P_0/k}}{{\sqrt{{(1-\beta^2)^2 + (2\zeta\beta)^2}}}} = "
            rf"\frac{{{_tex(P0)}/{_tex(k)}}}{{\sqrt{{({_tex(1 - ratio**2)})^2 + "
            rf"({_tex(2 * osc.zeta * ratio)})^2}}}} = {_tex(amplitude_mm / 1000.0)}\ \mathrm{{m}}"
            rf" = {_tex(amplitude_mm)}\ \mathrm{{mm}}",
            rf"\psi = \operatorname{{atan2}}(2\zeta\beta,\ 1-\beta^2) = "
            rf"\operatorname{{atan2}}({_tex(2 * osc.zeta * ratio)},\ {_tex(1 - ratio**2)}) = "
            rf"{_tex(lag)}^\circ",
        ),
        config,
        "frequency",
        f"Amplification k|H| and phase lag ψ against β for ζ = {_n(osc.zeta)}: at "
        f"β = {_n(ratio)}, k|H| = {_n(k * abs(receptance))} and ψ = {_n(lag)}°.",
    )


def _beat_period(rng: np.random.Generator, seed: int) -> Exercise:
    m = _nice(rng, 0.5, 20.0)
    k = _nice(rng, m * 4.0, m * 100.0)
    osc = Oscillator(m=m, c=0.0, k=k)
    detuning = rng.uniform(0.05, 0.2) * rng.choice((-1.0, 1.0))
    omega = float(f"{osc.omega_n * (1.0 + detuning):.3g}")
    P0 = _nice(rng, 0.01 * k, 0.1 * k)
    period = phenomena.beat_period(osc, omega)
    period_worked = _TWO_PI_WORKED / abs((_Worked(k) / m).sqrt() - omega)
    config = Config(
        m=m, k=k, c=0.0, x0=0.0, v0=0.0, P0=P0, omega=omega, duration=round(2.5 * period, 2)
    )
    return Exercise(
        "beat_period",
        seed,
        "Beat period",
        "§6 Forced vibration without damping",
        f"An undamped system with m = {_n(m)} kg and k = {_n(k)} N/m, at rest, is driven by "
        f"P = {_n(P0)} sin({_n(omega)} t) N, close to its natural frequency. The amplitude swells "
        "and fades: predict the beat period, the time between two amplitude maxima.",
        (
            Answer(
                "beat period T_b (s)",
                "T_b",
                "s",
                period,
                tolerance=_tolerance(period_worked),
                hint="The beats come from how fast the force drifts out of step with the free "
                "motion: the difference of ωn and ω.",
                mistakes=(
                    Mistake(
                        "envelope period",
                        "4π/|ωn − ω|, the period of sin((ωn − ω)t/2); its size |sin| peaks "
                        "twice in it.",
                        2.0 * TWO_PI / abs(osc.omega_n - omega),
                    ),
                    Mistake(
                        "2π forgotten",
                        "1/|ωn − ω|; a period is 2π over a rate.",
                        1.0 / abs(osc.omega_n - omega),
                    ),
                    Mistake(
                        "sum for difference",
                        "2π/(ωn + ω), the carrier's time scale; the beats come from the "
                        "difference.",
                        TWO_PI / (osc.omega_n + omega),
                    ),
                    Mistake(
                        "one oscillation's period",
                        "2π/ωn, one swing; the beats are many swings long.",
                        osc.period_n,
                    ),
                    Mistake(
                        "square root forgotten",
                        "2π/|k/m − ω|; ωn is √(k/m).",
                        TWO_PI / abs(k / m - omega),
                    ),
                ),
            ),
        ),
        (
            rf"\omega_n = \sqrt{{k/m}} = \sqrt{{{_tex(k)}/{_tex(m)}}} = {_tex(osc.omega_n)}"
            r"\ \mathrm{rad/s}",
            r"\sin\omega t - \sin\omega_n t = -2\sin\frac{(\omega_n-\omega)t}{2}"
            r"\cos\frac{(\omega_n+\omega)t}{2}",
            rf"T_b = \frac{{2\pi}}{{|\omega_n - \omega|}} = \frac{{2\pi}}{{|{_tex(osc.omega_n)} - "
            rf"{_tex(omega)}|}} = {_tex(period)}\ \mathrm{{s}}",
        ),
        config,
        "time",
        f"Beats from rest: the displacement swells and fades with maxima T_b = {_n(period)} s "
        f"apart, at the carrier frequency close to ωn = {_n(osc.omega_n)} rad/s.",
    )


def _cantilever(rng: np.random.Generator, seed: int) -> Exercise:
    steel = elements.MATERIALS["steel"]
    deflection = math.inf
    while not MIN_DEFLECTION <= deflection <= MAX_DEFLECTION:  # a small, linear deflection
        length = _nice(rng, 0.2, 1.0)
        width_mm, depth_mm = _nice(rng, 20.0, 60.0), _nice(rng, 3.0, 10.0)
        mass = _nice(rng, 0.5, 5.0)
        section = elements.rectangular_section(width_mm / 1000.0, depth_mm / 1000.0)
        k = elements.cantilever_stiffness(steel.youngs_modulus, section.second_moment, length)
        deflection = elements.static_deflection(mass, k)
    omega_n = elements.natural_frequency_from_deflection(deflection)
    osc = Oscillator(m=mass, c=0.0, k=k)
    depth = _Worked(depth_mm / 1000.0)
    second_moment = _Worked(width_mm / 1000.0) * depth**3 / 12.0
    length_cubed = _Worked(length) ** 3
    k_worked = 3.0 * (second_moment * steel.youngs_modulus) / length_cubed
    deflection_worked = _G_WORKED * mass / k_worked
    omega_n_worked = (_G_WORKED / deflection_worked).sqrt()
    omega_n_by_stiffness = (k_worked / mass).sqrt()
    config = Config(m=mass, k=k, c=0.0, x0=deflection, v0=0.0, duration=_periods(osc, 4.0))
    E_gpa = steel.youngs_modulus / 1e9
    return Exercise(
        "cantilever",
        seed,
        "Static deflection of a cantilever",
        "§3.1 Stiffness elements",
        f"A steel cantilever (E = {_n(E_gpa)} GPa) of length l = {_n(length)} m and rectangular "
        f"section b = {_n(width_mm)} mm wide, h = {_n(depth_mm)} mm deep carries a mass "
        f"M = {_n(mass)} kg at its free end (neglect the beam's own mass; g = 9.80665 m/s²). "
        "Predict its stiffness k, the static deflection Δ under the weight, and ωn.",
        (
            Answer(
                "stiffness k (N/m)",
                "k",
                "N/m",
                k,
                tolerance=_tolerance(k_worked),
                hint="A tip load P deflects a cantilever by P l³/(3EI).",
                mistakes=(
                    Mistake(
                        "b and h swapped",
                        "the stiffness with I = hb³/12; h, the depth, is the side that bends.",
                        elements.cantilever_stiffness(
                            steel.youngs_modulus,
                            elements.rectangular_section(
                                depth_mm / 1000.0, width_mm / 1000.0
                            ).second_moment,
                            length,
                        ),
                    ),
                    Mistake(
                        "factor 3 forgotten",
                        "EI/l³; the tip stiffness is 3EI/l³.",
                        steel.youngs_modulus * section.second_moment / length**3,
                    ),
                ),
            ),
            Answer(
                "static deflection Δ (mm)",
                r"\Delta",
                "mm",
                1000.0 * deflection,
                tolerance=_tolerance(deflection_worked),
                hint="The weight Mg deflects the spring k.",
                mistakes=(
                    Mistake(
                        "mass for weight", "M/k; the load is the weight Mg.", 1000.0 * mass / k
                    ),
                    Mistake("metres for millimetres", "Δ in m; it is asked in mm.", deflection),
                ),
            ),
            Answer(
                "natural frequency ωn (rad/s)",
                r"\omega_n",
                "rad/s",
                omega_n,
                tolerance=_tolerance(omega_n_worked, omega_n_by_stiffness),
                hint="ωn follows from g and Δ, or from k and M.",
                mistakes=(
                    _root_forgotten(k / mass, "k/M", "ωn"),
                    _hertz(omega_n, "ωn"),
                    Mistake(
                        "Δ in mm under the root",
                        "√(g/Δ) with Δ in mm; g is in m/s², so Δ goes in m.",
                        math.sqrt(elements.STANDARD_GRAVITY / (1000.0 * deflection)),
                    ),
                ),
            ),
        ),
        (
            rf"I = \frac{{bh^3}}{{12}} = \frac{{{_tex(width_mm / 1000)}\times"
            rf"{_tex(depth_mm / 1000)}^3}}{{12}} = {_tex(section.second_moment)}\ \mathrm{{m^4}}",
            rf"k = \frac{{3EI}}{{l^3}} = \frac{{3\times{_tex(steel.youngs_modulus)}\times"
            rf"{_tex(section.second_moment)}}}{{{_tex(length)}^3}} = {_tex(k)}\ \mathrm{{N/m}}",
            rf"\Delta = \frac{{Mg}}{{k}} = \frac{{{_tex(mass)}\times 9.807}}{{{_tex(k)}}} = "
            rf"{_tex(1000.0 * deflection)}\ \mathrm{{mm}}",
            rf"\omega_n = \sqrt{{g/\Delta}} = \sqrt{{k/M}} = {_tex(omega_n)}\ \mathrm{{rad/s}}",
        ),
        config,
        "time",
        f"The tip mass released from the static deflection Δ = {_n(1000.0 * deflection)} mm "
        f"oscillates at ωn = {_n(omega_n)} rad/s (period {_n(osc.period_n)} s), four periods "
        "shown.",
    )


#: The exercises in the paper's order: key → (title, builder).
KINDS: dict[str, tuple[str, Callable[[np.random.Generator, int], Exercise]]] = {
    "natural_frequency": ("Natural frequency and period", _natural_frequency),
    "cantilever": ("Static deflection of a cantilever", _cantilever),
    "undamped_amplitude": ("Amplitude of a free vibration", _undamped_amplitude),
    "regime": ("Which damping regime?", _regime),
    "critical_damping": ("Critical damping", _critical_damping),
    "damped_vibration": ("Damped free vibration", _damped_vibration),
    "decrement": ("Damping from two peaks", _decrement),
    "beat_period": ("Beat period", _beat_period),
    "steady_state": ("Steady amplitude and phase lag", _steady_state),
}

#: The random stream of each exercise, fixed for good: a seed handed out keeps its system when
#: exercises are added or reordered. A new exercise takes the next free number.
RANDOM_STREAMS: dict[str, int] = {
    "natural_frequency": 0,
    "cantilever": 1,
    "undamped_amplitude": 2,
    "regime": 3,
    "critical_damping": 4,
    "decrement": 5,
    "beat_period": 6,
    "steady_state": 7,
    "damped_vibration": 8,
}

#: Largest seed accepted (seeds are 0 … MAX_SEED).
MAX_SEED = 999_999


def _crowded(answer: Answer) -> list[int]:
    """The indices of ``answer``'s mistakes that cannot be told apart: whose acceptance window,
    widened by :data:`SEPARATION` like every other's, overlaps the key's, the key's with its sign
    changed, or another mistake's."""
    key = float(answer.value)
    points = [key, -key, *(mistake.value for mistake in answer.mistakes)]

    def apart(a: float, b: float) -> bool:
        return abs(a - b) > SEPARATION * answer.tolerance * (abs(a) + abs(b))

    return [
        index
        for index, mistake in enumerate(answer.mistakes)
        if not all(apart(mistake.value, other) for j, other in enumerate(points) if j != index + 2)
    ]


def _fair(exercise: Exercise) -> bool:
    """Whether 3-figure work is marked within :data:`MAX_TOLERANCE` and every usual mistake can
    be told apart from the key and from the others."""
    return all(
        answer.choices or (answer.tolerance <= MAX_TOLERANCE and not _crowded(answer))
        for answer in exercise.answers
    )


def _told_apart(exercise: Exercise) -> Exercise:
    """``exercise`` without the mistakes that cannot be told apart (see :func:`_crowded`)."""
    answers = tuple(
        replace(
            answer,
            mistakes=tuple(
                mistake
                for index, mistake in enumerate(answer.mistakes)
                if index not in _crowded(answer)
            ),
        )
        for answer in exercise.answers
    )
    return replace(exercise, answers=answers)


def precision_text(exercise: Exercise) -> str:
    """How precisely to work, and how close each number must be, for the page.

    Parameters
    ----------
    exercise : Exercise
        The exercise answered.

    Returns
    -------
    str
        E.g. ``"Keep 3 significant figures or more in every step: each number is accepted within
        what that rounding can bring (natural frequency ωn within 0.34 %, period τ within
        0.86 %). A decimal comma and a unit after the number are read."``
    """
    numbers = [answer for answer in exercise.answers if not answer.choices]
    if not numbers:
        return "Choose one answer."
    each = ", ".join(
        f"{answer.label.rsplit(' (', 1)[0]} {answer.tolerance_text}" for answer in numbers
    )
    return (
        f"Keep {WORKING_FIGURES} significant figures or more in every step: each number is "
        f"accepted within what that rounding can bring ({each}). A decimal comma and a unit "
        "after the number are read."
    )


def make_exercise(kind: str, seed: int) -> Exercise:
    """Generate the exercise ``kind`` for ``seed``: the same pair always gives the same system.

    Parameters
    ----------
    kind : str
        A key of :data:`KINDS`.
    seed : int
        0 … :data:`MAX_SEED`.

    Returns
    -------
    Exercise
        Its numbers drawn from ``numpy.random.default_rng((RANDOM_STREAMS[kind], seed))``, drawn
        again from the same generator until honest 3-figure work is marked within
        :data:`MAX_TOLERANCE` and every usual mistake lies apart from the key and from the other
        mistakes (:data:`SEPARATION`); after :data:`_MAX_DRAWS` draws the last is kept without
        the mistakes it cannot tell apart.

    Raises
    ------
    ValueError
        If ``kind`` is unknown or ``seed`` is not an integer in range.
    """
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {sorted(KINDS)}, got {kind!r}")
    if (
        isinstance(seed, bool)
        or not isinstance(seed, int | np.integer)
        or not 0 <= seed <= MAX_SEED
    ):
        raise ValueError(f"seed must be an integer from 0 to {MAX_SEED}, got {seed!r}")
    rng = np.random.default_rng((RANDOM_STREAMS[kind], int(seed)))
    for _ in range(_MAX_DRAWS):
        exercise = KINDS[kind][1](rng, int(seed))
        if _fair(exercise):
            return exercise
    return _told_apart(exercise)
