"""Predict-then-check exercises: a system made from a seed, the answer key, the worked solution.

Every exercise follows a section of the paper. Its numbers come from a numpy ``Generator`` seeded by
the exercise and an integer seed, so a teacher can hand each student a seed and later regenerate the
same system; its answers come from the core (:class:`~sdofweb.oscillator.Oscillator`,
:func:`~sdofweb.frequency.frequency_response`, :func:`~sdofweb.phenomena.beat_period`,
:mod:`~sdofweb.elements`...). No Streamlit here.

>>> exercise = make_exercise("natural_frequency", seed=7)
>>> exercise == make_exercise("natural_frequency", seed=7)
True
>>> answer = exercise.answers[0]
>>> answer.check(answer.value), answer.check(1.05 * answer.value)
(True, False)
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from sdofweb import elements, latex, phenomena
from sdofweb.frequency import frequency_response, phase_lag
from sdofweb.oscillator import Oscillator
from sdofweb.parameters import Config, format_number

#: Relative tolerance of a numeric answer (1 %).
RELATIVE_TOLERANCE = 0.01
#: Absolute tolerance of a phase lag in degrees: 1 % of a small angle is too tight to read off.
PHASE_TOLERANCE_DEG = 0.5
#: Range in m of the cantilever exercise's static deflection (drawn again until inside).
MIN_DEFLECTION, MAX_DEFLECTION = 0.5e-3, 30e-3
#: The regimes a student chooses from.
REGIME_CHOICES = ("underdamped", "critically damped", "overdamped")


def _spaced(unit: str) -> str:
    """The unit as written after a number: ``" mm"``, but ``"°"`` with no space."""
    return unit if unit in ("", "°") else f" {unit}"


@dataclass(frozen=True)
class Answer:
    """One quantity the student predicts.

    Attributes
    ----------
    label : str
        What to type, with symbol and unit, e.g. ``"natural frequency ωn (rad/s)"``.
    symbol : str
        The symbol in LaTeX, e.g. ``r"\\omega_n"``.
    unit : str
        Unit in plain text; ``""`` for a ratio or a choice.
    value : float or str
        The key: a number in ``unit``, or one of ``choices``.
    choices : tuple of str
        The options of a multiple-choice answer; empty for a number.
    absolute_tolerance : float
        Accepted error in ``unit`` besides the relative one (0 unless stated).
    """

    label: str
    symbol: str
    unit: str
    value: float | str
    choices: tuple[str, ...] = ()
    absolute_tolerance: float = 0.0

    def with_unit(self, value: float) -> str:
        """``value`` to 4 significant digits with the unit, e.g. ``"14 mm"`` or ``"6.599°"``."""
        return f"{value:.4g}{_spaced(self.unit)}"

    @property
    def tolerance_text(self) -> str:
        """The tolerance as the student reads it, e.g. ``"within 1 %"``."""
        if self.choices:
            return "one choice"
        text = f"within {RELATIVE_TOLERANCE:.0%}".replace("%", " %")
        if self.absolute_tolerance:
            text += f" or {format_number(self.absolute_tolerance)}{_spaced(self.unit)}"
        return text

    def check(self, given: float | str | None) -> bool:
        """True when ``given`` is the key: the same choice, or a number within the tolerance.

        Parameters
        ----------
        given : float, str or None
            The student's answer in ``unit`` (None when nothing readable was typed).

        Returns
        -------
        bool
            For a number: |given − key| <= max(1 % of |key|, ``absolute_tolerance``).
        """
        if given is None:
            return False
        if self.choices:
            return given == self.value
        if isinstance(given, str) or not math.isfinite(given):
            return False
        allowed = max(RELATIVE_TOLERANCE * abs(self.value), self.absolute_tolerance)
        return abs(given - self.value) <= allowed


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


def _natural_frequency(rng: np.random.Generator, seed: int) -> Exercise:
    m = _nice(rng, 0.5, 50.0)
    k = _nice(rng, m * 4.0, m * 400.0)
    osc = Oscillator(m=m, c=0.0, k=k)
    config = Config(m=m, k=k, c=0.0, x0=0.1, v0=0.0, duration=_periods(osc, 4.0))
    return Exercise(
        "natural_frequency",
        seed,
        "Natural frequency and period",
        "§2 Periodic motion, §4 Free vibration without damping",
        f"A mass m = {_n(m)} kg hangs on a spring of stiffness k = {_n(k)} N/m, without damping. "
        "Predict its natural circular frequency ωn and the period τ of its free vibration.",
        (
            Answer("natural frequency ωn (rad/s)", r"\omega_n", "rad/s", osc.omega_n),
            Answer("period τ (s)", r"\tau", "s", osc.period_n),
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
    amplitude, _ = osc.free_amplitude_phase(x0, v0)
    config = Config(m=m, k=k, c=0.0, x0=x0, v0=v0, duration=_periods(osc, 3.0))
    return Exercise(
        "undamped_amplitude",
        seed,
        "Amplitude of a free vibration",
        "§4 Free vibration without damping",
        f"An undamped system with m = {_n(m)} kg and k = {_n(k)} N/m starts from "
        f"x₀ = {_n(x0)} m with v₀ = {_n(v0)} m/s (a pull and a blow at once). "
        "Predict the amplitude X of the motion x = X cos(ωn t − φ).",
        (Answer("amplitude X (m)", "X", "m", amplitude),),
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
        (Answer("regime", r"\text{regime}", "", osc.regime, REGIME_CHOICES),),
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
    return Exercise(
        "critical_damping",
        seed,
        "Critical damping",
        "§5 Free vibration with damping",
        f"For m = {_n(m)} kg and k = {_n(k)} N/m, what damping coefficient c makes the system "
        "critically damped (the fastest return to rest without overshoot)?",
        (Answer("critical damping c_c (N·s/m)", "c_c", "N·s/m", critical),),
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


def _decrement(rng: np.random.Generator, seed: int) -> Exercise:
    m = _nice(rng, 0.5, 20.0)
    k = _nice(rng, m * 4.0, m * 400.0)
    zeta = _nice(rng, 0.01, 0.15)
    cycles = int(rng.integers(2, 6))
    osc = Oscillator.from_zeta(m=m, k=k, zeta=zeta)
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
            Answer("logarithmic decrement δ (per cycle)", r"\delta", "", delta),
            Answer("damping ratio ζ", r"\zeta", "", osc.zeta),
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
    lag = math.degrees(float(phase_lag(osc, omega)))
    ratio = omega / osc.omega_n
    config = Config(m=m, k=k, c=c, x0=0.0, v0=0.0, P0=P0, omega=omega, duration=60.0)
    return Exercise(
        "steady_state",
        seed,
        "Steady amplitude and phase lag",
        "§7 Forced vibration with damping",
        f"A system with m = {_n(m)} kg, k = {_n(k)} N/m and c = {_n(c)} N·s/m is driven by "
        f"P = {_n(P0)} sin({_n(omega)} t) N. Predict the amplitude X of the steady motion "
        "x_p = X sin(ωt − ψ), in millimetres, and its phase lag ψ behind the force, in degrees.",
        (
            Answer("steady amplitude X (mm)", "X", "mm", amplitude_mm),
            Answer("phase lag ψ (°)", r"\psi", "°", lag, absolute_tolerance=PHASE_TOLERANCE_DEG),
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
        (Answer("beat period T_b (s)", "T_b", "s", period),),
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
            Answer("stiffness k (N/m)", "k", "N/m", k),
            Answer("static deflection Δ (mm)", r"\Delta", "mm", 1000.0 * deflection),
            Answer("natural frequency ωn (rad/s)", r"\omega_n", "rad/s", omega_n),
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
    "decrement": ("Damping from two peaks", _decrement),
    "beat_period": ("Beat period", _beat_period),
    "steady_state": ("Steady amplitude and phase lag", _steady_state),
}

#: Largest seed accepted (seeds are 0 … MAX_SEED).
MAX_SEED = 999_999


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
        Its numbers drawn from ``numpy.random.default_rng((index of kind, seed))``.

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
    rng = np.random.default_rng((list(KINDS).index(kind), int(seed)))
    return KINDS[kind][1](rng, int(seed))


_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")


def parse_answer(text: str) -> float | None:
    """Read a typed number: ``"0.125"``, ``"-3"``, ``"1.2e-3"``, ``"−4.5"`` (Unicode minus).

    Parameters
    ----------
    text : str
        What the student typed.

    Returns
    -------
    float or None
        The number, or None if the text is not one plain finite number (a comma, a unit or an
        expression is not read, so nothing typed is ever evaluated).
    """
    stripped = text.strip().replace("−", "-")
    if len(stripped) > 40 or not _NUMBER.fullmatch(stripped):
        return None
    value = float(stripped)
    return value if math.isfinite(value) else None


def relative_error(given: float, key: float) -> float:
    """Relative error of an answer against its key.

    Parameters
    ----------
    given : float
        The answer, finite, in the key's unit.
    key : float
        The right value, finite.

    Returns
    -------
    float
        (given − key) / |key|, dimensionless; ``inf`` if the key is 0 and given is not, and ±inf
        where the error passes float64 (an answer of 1e300 against a key of 1e-30).

    Raises
    ------
    ValueError
        If ``given`` or ``key`` is NaN or infinite.
    """
    given, key = float(given), float(key)
    for name, value in (("given", given), ("key", key)):
        if not math.isfinite(value):
            raise ValueError(f"{name} must be finite, got {value!r}")
    if key == 0.0:
        return 0.0 if given == 0.0 else math.inf
    difference = given - key
    if math.isinf(difference):  # opposite signs, both beyond about 9e307: the ratios are finite
        return given / abs(key) - math.copysign(1.0, key)
    return difference / abs(key)
