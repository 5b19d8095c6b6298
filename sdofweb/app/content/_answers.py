"""An answer a student types, its tolerance and usual mistakes, and the verdict on a try.

An :class:`Answer` holds the key, the unit, the tolerance and the usual mistakes, each a
:class:`Mistake` computed by its own wrong formula; :func:`judge` reads what was typed (a
decimal comma and a unit after the number included) and says whether it is right, which mistake
it matches, or how far it is off. The exercises that make answers are in
:mod:`sdofweb.app.content.exercises`. No Streamlit here.

>>> from sdofweb.app.content.exercises import make_exercise
>>> answer = make_exercise("natural_frequency", seed=7).answers[0]
>>> judge(answer, answer.value).right
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sdofweb.app.parameters import format_number

__all__ = [
    "Answer",
    "Mistake",
    "Verdict",
    "deviation_text",
    "judge",
    "relative_error",
]


def _spaced(unit: str) -> str:
    """The unit as written after a number: ``" mm"``, but ``"°"`` with no space."""
    return unit if unit in ("", "°") else f" {unit}"


#: The grey text of an empty box, by the answer's unit: the form, never a number.
_PLACEHOLDERS = {
    "rad/s": "a number in rad/s, or with Hz after it",
    "s": "a number in s, or with ms after it",
    "m": "a number in m, or with mm after it",
    "mm": "a number in mm, or with m after it",
    "N/m": "a number in N/m, or with kN/m after it",
    "N·s/m": "a number in N·s/m",
    "°": "a number in degrees, or with rad after it",
    "": "a plain number, or a per cent with %",
}


@dataclass(frozen=True)
class Mistake:
    """A usual wrong answer, recognised by the value it gives for this exercise's numbers.

    Attributes
    ----------
    name : str
        The mistake in a few words, e.g. ``"square root forgotten"``.
    explanation : str
        What the value is and what to do instead, without the key, e.g. ``"that is k/m; ωn is
        its square root."``.
    value : float
        The value the mistake gives, in the answer's unit.
    """

    name: str
    explanation: str
    value: float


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
    tolerance : float
        Accepted relative error of a number (0.012 for 1.2 %): what rounding every intermediate
        of the textbook method to :data:`WORKING_FIGURES` significant figures can bring, times
        :data:`ROUTE_MARGIN`, rounded up to 2 digits; 0 for a choice.
    hint : str
        Where to look when the answer is wrong and no usual mistake explains it; never the key.
    mistakes : tuple of Mistake
        The usual wrong answers, in the order they are looked for.
    """

    label: str
    symbol: str
    unit: str
    value: float | str
    choices: tuple[str, ...] = ()
    tolerance: float = 0.0
    hint: str = ""
    mistakes: tuple[Mistake, ...] = ()

    def with_unit(self, value: float) -> str:
        """``value`` to 4 significant digits with the unit, e.g. ``"14 mm"`` or ``"6.599°"``.

        Parameters
        ----------
        value : float
            A number in this answer's ``unit``.

        Returns
        -------
        str
            The number and the unit, a space between them except before ``"°"``; the number alone
            when the unit is ``""``.
        """
        return f"{value:.4g}{_spaced(self.unit)}"

    @property
    def tolerance_text(self) -> str:
        """The tolerance as the student reads it, e.g. ``"within 1.2 %"``."""
        if self.choices:
            return "one choice"
        return f"within {format_number(100.0 * self.tolerance, 2)} %"

    @property
    def placeholder(self) -> str:
        """The grey text of the empty box: the form of an answer and the units it may carry,
        never a number (a number there could be near this or another seed's key)."""
        if self.choices:
            return ""
        return _PLACEHOLDERS.get(self.unit, "a number")

    def _matches(self, given: float, target: float) -> bool:
        return abs(given - target) <= self.tolerance * abs(target)

    def check(self, given: float | str | None) -> bool:
        """True when ``given`` is the key: the same choice, or a number within the tolerance.

        Parameters
        ----------
        given : float, str or None
            The student's answer in ``unit`` (None when nothing readable was typed).

        Returns
        -------
        bool
            For a number: |given − key| <= ``tolerance`` × |key|.
        """
        if given is None:
            return False
        if self.choices:
            return given == self.value
        if isinstance(given, str) or not math.isfinite(given):
            return False
        return self._matches(given, float(self.value))

    def mistake(self, given: float) -> Mistake | None:
        """The first usual mistake whose value ``given`` matches (within the tolerance), if any.

        Parameters
        ----------
        given : float
            The student's number in ``unit``.

        Returns
        -------
        Mistake or None
            The first of ``mistakes`` whose value ``given`` matches; else, for a nonzero key, a
            ``"wrong sign"`` mistake if ``given`` matches the key with its sign changed (a wrong
            sign counts as a mistake too, after the listed ones). None for a choice, a non-finite
            number, a right answer or an unexplained wrong one.
        """
        if self.choices or not math.isfinite(given) or self.check(given):
            return None
        for mistake in self.mistakes:
            if self._matches(given, mistake.value):
                return mistake
        if self.value and self._matches(given, -float(self.value)):
            return Mistake("wrong sign", "the right size with the wrong sign.", -float(self.value))
        return None


@dataclass(frozen=True)
class Verdict:
    """The feedback on one answer.

    Attributes
    ----------
    right : bool
        Whether the answer is the key (within the tolerance).
    message : str
        What the student reads after :attr:`headline`: for a wrong answer a hint that does not
        give the key away (unless ``revealed``).
    mistake : str
        The name of the usual mistake recognised, or ``""``.
    """

    right: bool
    message: str
    mistake: str = ""

    @property
    def headline(self) -> str:
        """``"Right"`` or ``"Not yet"``."""
        return "Right" if self.right else "Not yet"


def deviation_text(given: float, key: float) -> str:
    """How far ``given`` is from ``key``, rounded for a person: ``"0.42 % below the key"``.

    Parameters
    ----------
    given, key : float
        Finite numbers in the same unit.

    Returns
    -------
    str
        ``"within 0.01 % of the key"`` below that, else the per cent to 2 significant digits (whole
        per cent from 10 % up), never ``"-0.00 %"``.
    """
    error = relative_error(given, key)
    if math.isinf(error):
        return "not 0, which the key is"
    percent = abs(error) * 100.0
    if percent < 0.01:
        return "within 0.01 % of the key"
    text = f"{percent:.0f}" if percent >= 10.0 else f"{percent:.2g}"
    return f"{text} % {'above' if error > 0 else 'below'} the key"


def judge(answer: Answer, given: float | str, *, revealed: bool = False) -> Verdict:
    """Feedback on one readable answer: right, a usual mistake named, or where to look.

    Parameters
    ----------
    answer : Answer
        The quantity asked.
    given : float or str
        A number in ``answer.unit``, or one of ``answer.choices``.
    revealed : bool
        Whether the worked solution (so the key) is shown already: then a wrong answer also gets
        the key and how far off it is.

    Returns
    -------
    Verdict
        Before the solution is shown, a wrong answer's message holds neither the key nor a per cent.

    Raises
    ------
    ValueError
        If ``given`` is not one of the choices of a choice, or not a finite number otherwise.
    """
    if answer.choices:
        if given not in answer.choices:
            raise ValueError(f"given must be one of {answer.choices}, got {given!r}")
        if answer.check(given):
            return Verdict(True, f"{given}.")
        key = f" The key is {answer.value}." if revealed else ""
        return Verdict(False, f"not {given}. {answer.hint}{key}")
    if isinstance(given, str) or not math.isfinite(given):
        raise ValueError(f"given must be a finite number, got {given!r}")
    given = float(given)
    if answer.check(given):
        closeness = deviation_text(given, float(answer.value))
        return Verdict(
            True, f"{answer.with_unit(given)} is {closeness} (accepted {answer.tolerance_text})."
        )
    mistake = answer.mistake(given)
    if mistake is not None:
        message = f"{mistake.name}? Your value matches {mistake.explanation}"
    else:
        size = "too large" if given > float(answer.value) else "too small"
        message = f"{answer.with_unit(given)} is {size}. {answer.hint}"
    if revealed:
        right = float(answer.value)
        message += (
            f" The key is {answer.with_unit(right)}: yours is {deviation_text(given, right)}."
        )
    return Verdict(False, message, mistake.name if mistake else "")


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
