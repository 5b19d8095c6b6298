"""The equation of motion and its exact solution as LaTeX, with a configuration's numbers in.

Only numbers this module formats itself go into the strings (never text typed by a user), so the
output is safe to hand to a LaTeX renderer.

>>> from sdofweb.app.parameters import Config
>>> equation_of_motion(Config())
'2\\\\,\\\\ddot{x} + 1\\\\,\\\\dot{x} + 8\\\\,x = 0'
>>> symbol_html(r"P_0\\lvert H\\rvert")
'P<sub>0</sub>&#124;H&#124;'
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from sdofweb.app.parameters import Config
from sdofweb.frequency import frequency_response, phase_lag
from sdofweb.oscillator import Oscillator
from sdofweb.response import forced_response, free_response

__all__ = [
    "DIGITS",
    "FORM_TOLERANCE",
    "equation_of_motion",
    "number",
    "solution",
    "symbol_html",
]

#: Significant digits of every number in the formulas.
DIGITS = 4

#: Largest miss of a printed free motion, evaluated as printed, on the chart's times, as a
#: fraction of the motion's largest |x|: a form that misses more is replaced by one that does
#: not. 4 significant digits round each number by 5e-4 of itself at most.
FORM_TOLERANCE = 2e-3

#: LaTeX commands of the symbols the app shows as text, and their characters.
_SYMBOL_CHARACTERS = {
    r"\omega": "ω",
    r"\zeta": "ζ",
    r"\delta": "δ",
    r"\varphi": "φ",
    r"\psi": "ψ",
    r"\sigma": "σ",
    r"\lvert": "&#124;",  # a literal | would end a Markdown table's cell
    r"\rvert": "&#124;",
}


def symbol_html(latex: str) -> str:
    r"""A simple LaTeX symbol as HTML, e.g. ``\omega_n`` as ``ω<sub>n</sub>``.

    For a table of many symbols: HTML costs the browser nothing to draw, where each LaTeX
    formula is laid out by KaTeX again on every rerun that changes the table. Handles Greek
    letters, single-character subscripts and |·|, which is all :mod:`sdofweb.app.derived` uses.

    Parameters
    ----------
    latex : str
        The symbol in LaTeX: ``\omega``, ``\zeta``, ``\delta``, ``\varphi``, ``\psi``,
        ``\sigma``, ``\lvert`` and ``\rvert`` among plain characters, each ``_`` followed by a
        one-character subscript.

    Returns
    -------
    str
        The symbol in HTML: Greek characters, ``<sub>`` subscripts, ``&#124;`` for each bar (a
        literal ``|`` would end a Markdown table's cell), spaces removed.
    """
    text = latex
    for command, character in _SYMBOL_CHARACTERS.items():
        text = text.replace(command, character)
    return re.sub(r"_(\w)", r"<sub>\1</sub>", text).replace(" ", "")


def number(value: float, digits: int = DIGITS) -> str:
    r"""``value`` in LaTeX to ``digits`` significant digits (``1.5e-05``: ``1.5\times10^{-5}``).

    Parameters
    ----------
    value : float
        The number, in whatever unit the formula uses.
    digits : int
        Significant digits, at most (format ``g``: no trailing zeros).

    Returns
    -------
    str
        The number as ``g`` formats it, its exponent, if any, written ``\times10^{n}``.
    """
    text = f"{value:.{digits}g}"
    if "e" not in text:
        return text
    mantissa, exponent = text.split("e")
    return rf"{mantissa}\times10^{{{int(exponent)}}}"


def _sum(terms: list[tuple[float, str]]) -> str:
    """Coefficient·factor terms joined with proper signs; zero terms dropped; ``"0"`` if none."""
    parts: list[str] = []
    for coefficient, factor in terms:
        if coefficient == 0.0:
            continue
        magnitude = number(abs(coefficient))
        body = f"{magnitude}\\,{factor}" if factor else magnitude
        if not parts:
            parts.append(f"-{body}" if coefficient < 0 else body)
        else:
            parts.append(f"- {body}" if coefficient < 0 else f"+ {body}")
    return " ".join(parts) if parts else "0"


def _shifted(rate: float, phase: float) -> str:
    """``rate t − phase`` in LaTeX, the phase in rad."""
    if phase == 0.0:
        return f"{number(rate)}\\,t"
    sign = "-" if phase > 0 else "+"
    return f"{number(rate)}\\,t {sign} {number(abs(phase))}"


def equation_of_motion(config: Config) -> str:
    """m ẍ + c ẋ + k x = P0 sin(ωt) with the numbers in: m in kg, c in N·s/m, k in N/m, P0 in N.

    Parameters
    ----------
    config : Config
        The configuration; c is its oscillator's (derived from ζ in ``"zeta"`` damping mode).

    Returns
    -------
    str
        The equation in LaTeX, numbers to :data:`DIGITS` significant digits, ω in rad/s and t in
        s; a zero term is left out, and the right-hand side is ``0`` when no force acts.
    """
    osc = config.oscillator
    left = _sum([(osc.m, r"\ddot{x}"), (osc.c, r"\dot{x}"), (osc.k, "x")])
    right = f"{number(config.P0)}\\,\\sin({number(config.omega)}\\,t)" if config.forced else "0"
    return f"{left} = {right}"


@dataclass(frozen=True)
class _Term:
    """One printed term, coefficient · t^power · e^{−decay t} · wave(rate t − phase).

    Every number is held as it is printed (rounded to :data:`DIGITS` significant digits), so
    :meth:`value` is the term evaluated as the page shows it.
    """

    coefficient: float
    wave: str = ""  # "", "cos", "sin", "cosh" or "sinh"
    rate: float = 0.0  # in rad/s (1/s for cosh, sinh)
    phase: float = 0.0  # in rad, subtracted
    power: int = 0  # 0, or 1 for a factor t
    decay: float = 0.0  # in 1/s; 0 for no factor e^{−decay t}

    def factor(self) -> str:
        """The term's factor in LaTeX, its coefficient left out."""
        parts = ["t"] if self.power else []
        if self.decay:
            space = "\\," if parts else ""  # t e^{−σt}, not te^{−σt}
            parts.append(f"{space}e^{{-{number(self.decay)}\\,t}}")
        if self.wave:
            parts.append(f"\\{self.wave}({_shifted(self.rate, self.phase)})")
        return "".join(parts)

    def value(self, t: np.ndarray, decay: float) -> np.ndarray:
        """The term at times ``t`` in s, times e^{−decay t} (a factor common to its sum)."""
        decay += self.decay
        scale = self.coefficient * t**self.power
        if self.wave in ("cosh", "sinh"):  # as exponentials: e^{−σt} cosh(ω̂t) never overflows
            sign = 1.0 if self.wave == "cosh" else -1.0
            slow, fast = np.exp((self.rate - decay) * t), np.exp(-(self.rate + decay) * t)
            return scale * 0.5 * (slow + sign * fast)
        waves: dict[str, Callable[[np.ndarray], np.ndarray]] = {
            "": np.ones_like,
            "cos": np.cos,
            "sin": np.sin,
        }
        return scale * np.exp(-decay * t) * waves[self.wave](self.rate * t - self.phase)


@dataclass(frozen=True)
class _Form:
    """A printed free motion: its general form and the sum of its terms, times e^{−decay t}."""

    general: str
    terms: tuple[_Term, ...]
    decay: float = 0.0  # in 1/s, a factor common to the terms; 0 for none

    def numbers(self) -> str:
        """The form with its numbers in LaTeX, ``"0"`` when every coefficient prints as 0."""
        total = _sum([(term.coefficient, term.factor()) for term in self.terms])
        if not self.decay or total == "0":
            return total
        shown = [term for term in self.terms if term.coefficient]
        if len(shown) == 1:  # X e^{−σt} cos(…), not (X cos(…)) e^{−σt}
            alone = replace(shown[0], decay=self.decay)
            return _sum([(alone.coefficient, alone.factor())])
        return f"({total})\\,e^{{-{number(self.decay)}\\,t}}"

    def value(self, t: np.ndarray) -> np.ndarray:
        """x(t) in m as printed, at times ``t`` in s."""
        total = np.zeros_like(t)
        for term in self.terms:
            if term.coefficient:
                total = total + term.value(t, self.decay)
        return total


def _printed(value: float) -> float:
    """``value`` rounded as :func:`number` prints it."""
    return float(f"{value:.{DIGITS}g}")


def _term(
    coefficient: float,
    *,
    wave: str = "",
    rate: float = 0.0,
    phase: float = 0.0,
    power: int = 0,
    decay: float = 0.0,
) -> _Term:
    """A term with every number rounded as printed (the fields of :class:`_Term`)."""
    return _Term(
        _printed(coefficient), wave, _printed(rate), _printed(phase), power, _printed(decay)
    )


def _free_forms(osc: Oscillator, x_start: float, v_start: float) -> list[_Form]:
    """The printed forms of the free motion from x_start (m), v_start (m/s), preferred first."""
    sigma = osc.sigma
    if osc.regime in ("undamped", "underdamped"):
        omega_d = osc.omega_d
        amplitude_phase = osc.free_amplitude_phase(x_start, v_start)
        assert amplitude_phase is not None  # None only when ζ >= 1
        amplitude, phase = amplitude_phase
        quadrature = (v_start + sigma * x_start) / omega_d
        if osc.regime == "undamped":
            phased = _Form(
                r"X\cos(\omega_n t - \varphi)",
                (_term(amplitude, wave="cos", rate=omega_d, phase=phase),),
            )
            split = _Form(
                r"A\cos\omega_n t + B\sin\omega_n t",
                (
                    _term(x_start, wave="cos", rate=omega_d),
                    _term(quadrature, wave="sin", rate=omega_d),
                ),
            )
            return [phased, split]
        decay = _printed(sigma)
        phased = _Form(
            r"X e^{-\sigma t}\cos(\omega_d t - \varphi)",
            (_term(amplitude, wave="cos", rate=omega_d, phase=phase),),
            decay,
        )
        split = _Form(
            r"(A\cos\omega_d t + B\sin\omega_d t)\,e^{-\sigma t}",
            (_term(x_start, wave="cos", rate=omega_d), _term(quadrature, wave="sin", rate=omega_d)),
            decay,
        )
        return [phased, split]
    if osc.regime == "critically damped":
        rate = osc.omega_n
        terms = (_term(x_start), _term(v_start + rate * x_start, power=1))
        return [_Form(r"(A + B t)\,e^{-\omega_n t}", terms, _printed(rate))]
    slow, fast = (root.real for root in osc.roots)
    slow_weight = (v_start - fast * x_start) / (slow - fast)
    fast_weight = x_start - slow_weight
    exponentials = _Form(
        r"C_1 e^{s_1 t} + C_2 e^{s_2 t}",
        (_term(slow_weight, decay=-slow), _term(fast_weight, decay=-fast)),
    )
    spread = 0.5 * (slow - fast)  # ω̂ = ωn √(ζ² − 1), from roots computed without cancellation
    hyperbolic = _Form(
        r"(A\cosh(\omega_n\sqrt{\zeta^2 - 1}\,t) + B\sinh(\omega_n\sqrt{\zeta^2 - 1}\,t))"
        r"\,e^{-\sigma t}",
        (
            _term(x_start, wave="cosh", rate=spread),
            _term((v_start + sigma * x_start) / spread, wave="sinh", rate=spread),
        ),
        _printed(sigma),
    )
    return [exponentials, hyperbolic]


def _free_motion(config: Config, x_start: float, v_start: float) -> tuple[str, str]:
    """General form and numbers of the free motion from x_start (m), v_start (m/s): the
    preferred form, unless its numbers, evaluated as printed, miss the motion on the chart's
    times by more than :data:`FORM_TOLERANCE` of its size and another form's do not.

    The amplitude-phase form needs a phase φ near π/2 printed to more digits than it has when
    ωd is small beside σ (at ζ = 1 − 1e-9, 1.789e4 cos(4.472e-5 t − 1.571) starts at −3.6 m
    for x0 = 0.3 m), and the two exponentials cancel near ζ = 1⁺ (8944 e^{−t} − 8944 e^{−t});
    A cos + B sin and A cosh + B sinh are then exact to the printed digits.
    """
    if x_start == 0.0 and v_start == 0.0:
        return _free_forms(config.oscillator, 1.0, 0.0)[0].general, "0"
    osc = config.oscillator
    t = config.times()
    exact = free_response(osc, x0=x_start, v0=v_start, t=t).x
    size = float(np.max(np.abs(exact)))
    forms = _free_forms(osc, x_start, v_start)
    misses = [float(np.max(np.abs(form.value(t) - exact))) / size for form in forms]
    chosen = next(
        (form for form, miss in zip(forms, misses, strict=True) if miss <= FORM_TOLERANCE),
        forms[int(np.argmin(misses))],
    )
    return chosen.general, chosen.numbers()


def solution(config: Config) -> tuple[str, str]:
    """The exact x(t) in m for ``config``: its general form, and the same with numbers substituted.

    Parameters
    ----------
    config : Config
        The configuration: its oscillator, start x0 (m), v0 (m/s) and, when a force acts, P0 (N)
        and ω (rad/s).

    Returns
    -------
    tuple of str
        ``(general, numeric)``, both starting ``x(t) =``. Forced responses are written
        complementary + particular, the particular part P0|H| sin(ωt − ψ), or at undamped
        resonance −(P0 t / 2mω) cos(ωt); t in s, angles in rad.
    """
    osc = config.oscillator
    if not config.forced:
        general, numbers = _free_motion(config, config.x0, config.v0)
        return f"x(t) = {general}", f"x(t) = {numbers}"
    start = forced_response(
        osc, P0=config.P0, omega=config.omega, t=np.zeros(1), x0=config.x0, v0=config.v0
    ).transient
    general, numbers = _free_motion(config, float(start.x[0]), float(start.v[0]))
    receptance = abs(complex(frequency_response(osc, config.omega)))
    if math.isfinite(receptance):
        lag = float(phase_lag(osc, config.omega))
        general += r" + X_s\sin(\omega t - \psi)"
        particular = _sum([(config.P0 * receptance, f"\\sin({_shifted(config.omega, lag)})")])
    else:
        general += r" - \frac{P_0 t}{2 m \omega}\cos(\omega t)"
        growth = config.P0 / (2.0 * osc.m * config.omega)
        particular = _sum([(-growth, f"t\\cos({number(config.omega)}\\,t)")])
    if numbers == "0":
        return f"x(t) = {general}", f"x(t) = {particular}"
    joined = f"- {particular[1:]}" if particular.startswith("-") else f"+ {particular}"
    return f"x(t) = {general}", f"x(t) = {numbers} {joined}"
