"""Read a typed answer as people type it: a decimal comma, digit groups, a unit after the number.

A reading never evaluates what was typed: the text must be one number (``7.3``, ``0,8604``,
``1.2e-3``, ``1,2·10⁻³``, ``−4.5``), optionally followed by a unit. A unit is converted to
the answer's unit only where it is unambiguous (``860 ms`` for a time in s, ``1.16 Hz`` for a
circular frequency in rad/s, ``0.77 rad`` for an angle in degrees, ``12 %`` for a ratio), and the
reading then says what it read. Text it cannot read gives a short request for a number, which
never quotes the typed text back and never mentions the key.

>>> read_answer("1,16 Hz", "rad/s").value == 1.16 * 2 * math.pi
True
>>> read_answer("860 ms", "s").note
'Read as 0.86 s (860 ms).'
>>> read_answer("1,234", "N/m").problem
'1,234 could be 1234 or 1.234: write it without the comma, or with a decimal point.'
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

__all__ = ["MAX_LENGTH", "UNITS", "Reading", "read_answer"]

#: Longest text read (characters); anything longer is not one number.
MAX_LENGTH = 60

#: The units a reading understands, by dimension: spelling (lower case, spaces and the product
#: dots · * . removed) → (the unit's canonical name, its size in the dimension's first unit).
UNITS: dict[str, dict[str, tuple[str, float]]] = {
    "circular frequency": {
        "rad/s": ("rad/s", 1.0),
        "hz": ("Hz", 2.0 * math.pi),
        "khz": ("kHz", 2000.0 * math.pi),
        "rpm": ("rpm", 2.0 * math.pi / 60.0),
        "1/s": ("1/s", math.nan),  # rad/s or Hz: the reading asks
        "/s": ("1/s", math.nan),
        "s^-1": ("1/s", math.nan),
        "s⁻¹": ("1/s", math.nan),
    },
    "time": {
        "s": ("s", 1.0),
        "sec": ("s", 1.0),
        "ms": ("ms", 1e-3),
        "µs": ("µs", 1e-6),
        "μs": ("µs", 1e-6),
        "us": ("µs", 1e-6),
        "min": ("min", 60.0),
    },
    "length": {
        "m": ("m", 1.0),
        "cm": ("cm", 1e-2),
        "mm": ("mm", 1e-3),
        "µm": ("µm", 1e-6),
        "μm": ("µm", 1e-6),
        "um": ("µm", 1e-6),
    },
    "stiffness": {
        "n/m": ("N/m", 1.0),
        "kn/m": ("kN/m", 1e3),
        "n/mm": ("N/mm", 1e3),
    },
    "damping coefficient": {
        "ns/m": ("N·s/m", 1.0),
        "kg/s": ("kg/s", 1.0),
        "kns/m": ("kN·s/m", 1e3),
    },
    "angle": {
        "°": ("°", 1.0),
        "deg": ("°", 1.0),
        "degree": ("°", 1.0),
        "degrees": ("°", 1.0),
        "rad": ("rad", 180.0 / math.pi),
    },
    "ratio": {
        "%": ("%", 0.01),
    },
}

#: The dimension of each unit an answer is asked in, and the answer unit's size in that
#: dimension's first unit (an answer in mm is 1e-3 of a metre).
_ANSWER_UNITS: dict[str, tuple[str, float]] = {
    "rad/s": ("circular frequency", 1.0),
    "s": ("time", 1.0),
    "m": ("length", 1.0),
    "mm": ("length", 1e-3),
    "N/m": ("stiffness", 1.0),
    "N·s/m": ("damping coefficient", 1.0),
    "°": ("angle", 1.0),
    "": ("ratio", 1.0),
}

#: What to type, by the answer's unit, in a request.
_EXAMPLE_UNITS = {
    "rad/s": "rad/s or Hz",
    "s": "s or ms",
    "m": "m or mm",
    "mm": "mm or m",
    "N/m": "N/m or kN/m",
    "N·s/m": "N·s/m",
    "°": "degrees or rad",
    "": "a plain number or a per cent",
}

_SUPERSCRIPTS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺", "0123456789-+")
_MINUS = str.maketrans({"−": "-", "–": "-", "‒": "-"})
_TEXT = re.compile(
    r"(?P<sign>[+-]?)\s*"
    r"(?P<digits>[0-9][0-9.,']*|[.,][0-9]+)"
    r"(?:\s*(?:[eE](?P<e>[+-]?[0-9]{1,3})|\s*[x×*·]\s*10\s*\^?\s*(?P<power>[+-]?[0-9]{1,3})))?"
    r"\s*(?P<unit>.*?)\s*"
)
_GROUPED = re.compile(r"[0-9]{1,3}(?:[,.'][0-9]{3})+")


@dataclass(frozen=True)
class Reading:
    """What was read from a typed answer.

    Attributes
    ----------
    value : float or None
        The number in the answer's unit, or None if nothing could be read.
    note : str
        What was read, when the text was not a plain number in the answer's unit, e.g.
        ``"Read as 7.288 rad/s (1.16 Hz)."``; ``""`` otherwise.
    problem : str
        When nothing was read: a short request for a number (never quoting the text); else ``""``.
    """

    value: float | None
    note: str = ""
    problem: str = ""


def _shown(value: float, digits: int) -> str:
    """``value`` to ``digits`` significant digits, but never fewer than 4 nor more than 10."""
    return f"{value:.{min(max(digits, 4), 10)}g}"


def _mantissa(digits: str) -> tuple[str | None, str]:
    """The digits with a decimal point only (``"1234.5"``), and how they were written (``""``,
    ``"comma"`` or ``"grouped"``); or (None, a request)."""
    commas, points = digits.count(","), digits.count(".")
    if "'" in digits or (commas and points) or commas > 1 or points > 1:
        if _GROUPED.fullmatch(digits) and len(set(re.sub(r"[0-9]", "", digits))) == 1:
            return re.sub(r"[,.']", "", digits), "grouped"  # 1,234,567 or 1.234.567
        last = max(digits.rfind(","), digits.rfind("."))
        whole, fraction = digits[:last], digits[last + 1 :]
        if _GROUPED.fullmatch(whole) and fraction.isdigit() and digits[last] not in whole:
            return re.sub(r"[,.']", "", whole) + "." + fraction, "grouped"
        return None, "Type one number, with one decimal point or comma."
    if commas:
        whole, fraction = digits.split(",")
        if len(fraction) == 3 and whole not in ("", "0"):
            return None, (
                f"{digits} could be {whole}{fraction} or {whole}.{fraction}: write it without the "
                "comma, or with a decimal point."
            )
        if not fraction:
            return None, "Type one number, with one decimal point or comma."
        return f"{whole or '0'}.{fraction}", "comma"
    return digits, ""


def _unit(typed: str, answer_unit: str) -> tuple[tuple[str, float] | None, str]:
    """The typed unit as (canonical name, factor to the answer's unit), or (None, a request)."""
    dimension, answer_size = _ANSWER_UNITS[answer_unit]
    spelling = re.sub(r"[\s·⋅*]|(?<=n)\.(?=s)", "", typed.lower())
    found = UNITS[dimension].get(spelling)
    if found is not None:
        name, size = found
        if math.isnan(size):
            return None, f"{name} could mean rad/s or Hz (cycles per second): write rad/s or Hz."
        return (name, size / answer_size), ""
    for other, units in UNITS.items():
        if spelling in units:
            name = units[spelling][0]
            what = f"in {answer_unit}" if answer_unit else "as a plain number"
            return None, f"{name} is a unit of {other}, not of this answer: give it {what}."
    return (
        None,
        f"The text after the number is not a unit here: type {_EXAMPLE_UNITS[answer_unit]}.",
    )


def read_answer(text: str, unit: str) -> Reading:
    """Read one typed answer for a quantity asked in ``unit``.

    Parameters
    ----------
    text : str
        What the student typed.
    unit : str
        The unit the answer is asked in: one of ``"rad/s"``, ``"s"``, ``"m"``, ``"mm"``,
        ``"N/m"``, ``"N·s/m"``, ``"°"`` or ``""`` (a ratio).

    Returns
    -------
    Reading
        The value in ``unit`` with a note on what was read, or a request for a number.

    Raises
    ------
    ValueError
        If ``unit`` is not one of the units above.
    """
    if unit not in _ANSWER_UNITS:
        raise ValueError(f"unit must be one of {sorted(_ANSWER_UNITS)}, got {unit!r}")
    if not isinstance(text, str):
        raise ValueError(f"text must be a string, got {type(text).__name__}")
    stripped = text.strip().translate(_MINUS)
    if not stripped:
        return Reading(None, problem="Type a number.")
    request = (
        f"Type one number, e.g. 0.125 or 0,125, optionally with a unit ({_EXAMPLE_UNITS[unit]})."
    )
    if len(stripped) > MAX_LENGTH:
        return Reading(None, problem=request)
    found = _TEXT.fullmatch(stripped.translate(_SUPERSCRIPTS))
    if found is None:
        return Reading(None, problem=request)
    mantissa, how = _mantissa(found["digits"])
    if mantissa is None:
        return Reading(None, problem=how)
    exponent = int(found["e"] or found["power"] or 0)
    number = float(f"{found['sign']}{mantissa}e{exponent}")  # rounded once, exactly as typed
    typed_unit = found["unit"]
    converted, name = number, unit
    if typed_unit:
        unit_found, problem = _unit(typed_unit, unit)
        if unit_found is None:
            return Reading(None, problem=problem)
        name, factor = unit_found
        converted = number * factor
    if not math.isfinite(converted) or (float(mantissa) != 0.0 and converted == 0.0):
        return Reading(None, problem=request)
    digits = sum(character.isdigit() for character in found["digits"].lstrip("0.,"))
    shown = _shown(converted, digits)
    if name != unit:
        note = f"Read as {shown}{_spaced(unit)} ({_shown(number, digits)}{_spaced(name)})."
    elif how or typed_unit or found["power"]:
        note = f"Read as {shown}{_spaced(unit)}."
    else:
        note = ""
    return Reading(converted, note=note)


def _spaced(unit: str) -> str:
    """The unit as written after a number: ``" mm"``, but ``"°"`` and ``"%"`` with no space."""
    return unit if unit in ("", "°", "%") else f" {unit}"
