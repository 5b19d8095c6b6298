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

import numpy as np

from sdofweb.app.parameters import Config
from sdofweb.frequency import frequency_response, phase_lag
from sdofweb.response import forced_response

__all__ = [
    "DIGITS",
    "equation_of_motion",
    "number",
    "solution",
    "symbol_html",
]

#: Significant digits of every number in the formulas.
DIGITS = 4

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


def _complementary(config: Config, x_start: float, v_start: float) -> tuple[str, str]:
    """General form and numbers of the free motion starting from x_start (m), v_start (m/s)."""
    general, numbers = _free_motion(config, x_start, v_start)
    return general, "0" if x_start == 0.0 and v_start == 0.0 else numbers


def _free_motion(config: Config, x_start: float, v_start: float) -> tuple[str, str]:
    osc = config.oscillator
    amplitude_phase = osc.free_amplitude_phase(x_start, v_start)  # None unless it oscillates
    if amplitude_phase is not None:
        amplitude, phase = amplitude_phase
        if osc.c == 0.0:
            general = r"X\cos(\omega_n t - \varphi)"
            numbers = f"{number(amplitude)}\\cos({_shifted(osc.omega_n, phase)})"
        else:
            general = r"X e^{-\sigma t}\cos(\omega_d t - \varphi)"
            numbers = (
                f"{number(amplitude)}\\,e^{{-{number(osc.sigma)}\\,t}}"
                f"\\cos({_shifted(osc.omega_d, phase)})"
            )
        return general, numbers
    if osc.regime == "critically damped":
        rate = osc.omega_n
        inner = _sum([(x_start, ""), (v_start + rate * x_start, "t")])
        return r"(A + B t)\,e^{-\omega_n t}", f"({inner})\\,e^{{-{number(rate)}\\,t}}"
    slow, fast = (root.real for root in osc.roots)
    slow_weight = (v_start - fast * x_start) / (slow - fast)
    fast_weight = x_start - slow_weight
    numbers = _sum(
        [
            (slow_weight, f"e^{{-{number(-slow)}\\,t}}"),
            (fast_weight, f"e^{{-{number(-fast)}\\,t}}"),
        ]
    )
    return r"C_1 e^{s_1 t} + C_2 e^{s_2 t}", numbers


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
        general, numbers = _complementary(config, config.x0, config.v0)
        return f"x(t) = {general}", f"x(t) = {numbers}"
    start = forced_response(
        osc, P0=config.P0, omega=config.omega, t=np.zeros(1), x0=config.x0, v0=config.v0
    ).transient
    general, numbers = _complementary(config, float(start.x[0]), float(start.v[0]))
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
