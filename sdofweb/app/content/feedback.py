"""Feedback on a student's answers to an exercise: what was read, the verdicts, the tries, and when
the worked solution opens.

The rules, for each exercise and seed:

- an empty or unreadable box gets a short request for a number, and nothing else;
- a check counts as a try when every box was read and the answers differ from the last try
  counted (pressing the button twice on the same answers is one try): an empty or unreadable box
  never costs a try, whatever the other boxes hold;
- the worked solution opens when every answer is right, when the student asks for it after a try,
  or after :data:`TRIES_BEFORE_SOLUTION` tries; it then stays open.

>>> from sdofweb.app.content.exercises import make_exercise
>>> exercise = make_exercise("beat_period", 2)
>>> progress = Progress()
>>> progress.check(exercise, [""])
>>> progress.tries, assess(exercise, progress.typed)[0].kind
(0, 'request')
>>> progress.check(exercise, ["1"])
>>> progress.tries, progress.solution_open
(1, False)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from sdofweb.app.content._answers import judge
from sdofweb.app.content._reading import read_answer
from sdofweb.app.content.exercises import Exercise

__all__ = ["TRIES_BEFORE_SOLUTION", "Line", "Progress", "assess"]

#: Tries after which the worked solution opens by itself.
TRIES_BEFORE_SOLUTION = 3


@dataclass(frozen=True)
class Line:
    """The feedback on one box.

    Attributes
    ----------
    kind : str
        ``"right"``, ``"wrong"``, or ``"request"`` (nothing readable was typed).
    text : str
        What the student reads, in Markdown, starting with the answer's label.
    note : str
        What was read, when the typed text was not a plain number in the answer's unit.
    mistake : str
        The name of the usual mistake recognised, or ``""``.
    """

    kind: str
    text: str
    note: str = ""
    mistake: str = ""


def _values(exercise: Exercise, typed: Sequence[str | None]) -> tuple[float | str | None, ...]:
    """The readable answers: a number in the answer's unit or a choice, None where unreadable."""
    values: list[float | str | None] = []
    for answer, text in zip(exercise.answers, typed, strict=True):
        if answer.choices:
            values.append(text if text in answer.choices else None)
        else:
            values.append(read_answer(text or "", answer.unit).value)
    return tuple(values)


def assess(
    exercise: Exercise, typed: Sequence[str | None], *, revealed: bool = False
) -> tuple[Line, ...]:
    """The feedback on each box of ``exercise``.

    Parameters
    ----------
    exercise : Exercise
        The exercise answered.
    typed : sequence of str or None
        What is in each box, in the order of ``exercise.answers``: the text typed, or the choice
        made (None when none was made).
    revealed : bool
        Whether the worked solution is open: wrong answers then also get the key.

    Returns
    -------
    tuple of Line
        One per answer. A request never holds the key, a per cent or the typed text.

    Raises
    ------
    ValueError
        If ``typed`` does not hold one entry per answer.
    """
    if len(typed) != len(exercise.answers):
        raise ValueError(f"typed must hold {len(exercise.answers)} answers, got {len(typed)}")
    lines = []
    for answer, text in zip(exercise.answers, typed, strict=True):
        note = ""
        if answer.choices:
            value: float | str | None = text if text in answer.choices else None
            problem = "choose one."
        else:
            reading = read_answer(text or "", answer.unit)
            value, note, problem = reading.value, reading.note, reading.problem
        if value is None:
            lines.append(Line("request", f"**{answer.label}**: {problem}"))
            continue
        verdict = judge(answer, value, revealed=revealed)
        lines.append(
            Line(
                "right" if verdict.right else "wrong",
                f"**{verdict.headline}** — {answer.label}: {verdict.message}",
                note,
                verdict.mistake,
            )
        )
    return tuple(lines)


@dataclass
class Progress:
    """One student's work on one exercise and seed, for the session.

    Attributes
    ----------
    tries : int
        Checks that counted as tries.
    typed : tuple of (str or None), or None
        What the boxes held at the last check; None before the first.
    solved : bool
        Whether every answer was right at some check.
    asked : bool
        Whether the student asked for the worked solution.
    """

    tries: int = 0
    typed: tuple[str | None, ...] | None = None
    solved: bool = False
    asked: bool = False
    _last_try: tuple[float | str | None, ...] | None = None

    def check(self, exercise: Exercise, typed: Sequence[str | None]) -> None:
        """Record a press of "Check my answer" with ``typed`` in the boxes.

        It counts as a try when every box was read and the answers differ from the last try
        counted; ``solved`` is set when every answer is right.

        Parameters
        ----------
        exercise : Exercise
            The exercise answered.
        typed : sequence of str or None
            What is in each box, in the order of ``exercise.answers``: the text typed, or the
            choice made (None when none was made).

        Raises
        ------
        ValueError
            If ``typed`` does not hold one entry per answer.
        """
        if len(typed) != len(exercise.answers):
            raise ValueError(f"typed must hold {len(exercise.answers)} answers, got {len(typed)}")
        self.typed = tuple(typed)
        values = _values(exercise, typed)
        if all(value is not None for value in values) and values != self._last_try:
            self.tries += 1
            self._last_try = values
        if all(answer.check(value) for answer, value in zip(exercise.answers, values, strict=True)):
            self.solved = True

    def ask_for_solution(self) -> None:
        """The student asks for the worked solution: granted after a try."""
        if self.tries:
            self.asked = True

    @property
    def solution_open(self) -> bool:
        """Whether the worked solution (and the chart) is shown."""
        return self.solved or self.asked or self.tries >= TRIES_BEFORE_SOLUTION
