"""What the class store answers with: its errors, the records of a session, a student, a
question, a try, a follow-me and the dashboard, and the cleaning of every text a visitor types."""

from __future__ import annotations

import hashlib
import json
import math
import unicodedata
from dataclasses import dataclass, field

import sqlalchemy as sa

from sdofweb.app.content import exercises
from sdofweb.app.content.exercises import Answer, Exercise, make_exercise
from sdofweb.app.content.feedback import Line
from sdofweb.app.parameters import Config

__all__ = [
    "CATEGORIES",
    "ClassError",
    "Follow",
    "KeptUpload",
    "NotTeacher",
    "Question",
    "RateLimited",
    "Started",
    "Student",
    "Summary",
    "Try",
    "clean_text",
    "escape_markdown",
]

#: A try's category: every box right; a usual mistake recognised (its name is kept too); a
#: readable wrong answer no usual mistake explains; nothing readable typed.
CATEGORIES = ("right", "mistake", "wrong", "unreadable")


class ClassError(ValueError):
    """What a student or teacher asked cannot be done; the message says why, for the page."""


class NotTeacher(ClassError):
    """The teacher token does not belong to the class code (or the session is gone)."""


class RateLimited(ClassError):
    """Tries came faster than the rate limit allows.

    Attributes
    ----------
    retry_after_s : float
        Seconds until the next try is accepted.
    """

    def __init__(self, retry_after_s: float) -> None:
        self.retry_after_s = retry_after_s
        super().__init__(f"too many tries at once: try again in {math.ceil(retry_after_s)} s")


@dataclass(frozen=True)
class Started:
    """A new class session.

    Attributes
    ----------
    code : str
        The class code the room joins with.
    token : str
        The teacher's token, which opens the dashboard.
    expires_at : float
        When the session expires, in seconds since the epoch (UTC).
    """

    code: str
    token: str
    expires_at: float


@dataclass(frozen=True)
class Student:
    """A student in a class.

    Attributes
    ----------
    id : str
        Random, the student's key to their own tries.
    code : str
        The class code.
    number : int
        The student's number in joining order, from 1.
    nickname : str
        Optional, ``""`` when none was given.
    """

    id: str
    code: str
    number: int
    nickname: str


@dataclass(frozen=True)
class Question:
    """A question pushed to a class.

    Attributes
    ----------
    id : int
        Its number in the store.
    kind : str
        A key of :data:`~sdofweb.app.content.exercises.KINDS`, or ``"prediction"``.
    seed : int or None
        The exercise's seed for everyone; None for one seed per student (see :meth:`seed_for`).
    prompt, unit, key : str
        A prediction's question, its unit (one the answer reader knows) and its key (a number's
        text or a choice); empty for an exercise.
    tolerance : float
        A prediction's relative tolerance (0.1 accepts 10 % off the key).
    choices : tuple of str
        A prediction's choices; empty for a number.
    revealed, closed : bool
        Whether the teacher showed the key and the worked solution; closed it to new tries.
    """

    id: int
    kind: str
    seed: int | None
    prompt: str
    unit: str
    key: str
    tolerance: float
    choices: tuple[str, ...]
    revealed: bool
    closed: bool

    def seed_for(self, student_id: str) -> int:
        """The seed of ``student_id``'s system: the question's own, or one drawn from the ids.

        Parameters
        ----------
        student_id : str
            The student's id.

        Returns
        -------
        int
            0 … :data:`~sdofweb.app.content.exercises.MAX_SEED`; the same for the same student
            and question in every process.
        """
        if self.seed is not None:
            return self.seed
        digest = hashlib.sha256(f"{self.id}:{student_id}".encode()).digest()
        return int.from_bytes(digest[:8], "big") % (exercises.MAX_SEED + 1)

    def exercise_for(self, student_id: str) -> Exercise:
        """The exercise ``student_id`` answers: the seeded exercise, or the prediction as one.

        Parameters
        ----------
        student_id : str
            The student's id.

        Returns
        -------
        Exercise
            For a prediction: one answer (the prompt, its unit, choices and tolerance), no
            worked solution, and the default system.
        """
        if self.kind != "prediction":
            return make_exercise(self.kind, self.seed_for(student_id))
        value: float | str = self.key if self.choices else float(self.key)
        tolerance = 0.0 if self.choices else self.tolerance  # relative, as the exercises'
        answer = Answer(
            label=self.prompt,
            symbol="",
            unit=self.unit,
            value=value,
            choices=self.choices,
            tolerance=tolerance,
            hint="Think it through with the chart in mind, then try again.",
        )
        return Exercise(
            "prediction", 0, "Prediction", "", self.prompt, (answer,), (), Config(), "time", ""
        )


@dataclass(frozen=True)
class Try:
    """One stored try and its feedback.

    Attributes
    ----------
    category : str
        One of :data:`CATEGORIES`.
    mistake : str
        The usual mistake's name, or ``""``.
    lines : tuple of Line
        The feedback lines the student reads.
    """

    category: str
    mistake: str
    lines: tuple[Line, ...]


@dataclass(frozen=True)
class Follow:
    """The teacher's latest "Follow me".

    Attributes
    ----------
    number : int
        How many times the teacher has pressed it in this class.
    page : str
        The page's URL path.
    query : dict of str to str
        The configuration's URL parameters (m, k, c, ...).
    """

    number: int
    page: str
    query: dict[str, str]


@dataclass(frozen=True)
class KeptUpload:
    """A student's upload as the class store keeps it.

    Attributes
    ----------
    name : str
        The file's name as uploaded (cleaned).
    data : bytes
        The file's bytes.
    stored_at : float
        When it was kept, s since the epoch (UTC).
    """

    name: str
    data: bytes
    stored_at: float


@dataclass(frozen=True)
class Summary:
    """The dashboard of the current question, for the teacher.

    Attributes
    ----------
    joined : int
        Students in the class.
    answered : int
        Students who sent at least one try to the question.
    latest : dict of str to int
        Students by the category of their latest try (keys of :data:`CATEGORIES`, all present).
    mistakes : dict of str to int
        For each usual mistake recognised: the students who made it at some try, most first.
    ratios : tuple of float
        For a number: each answering student's latest readable value over their key.
    choices : dict of str to int
        For a choice: students by their latest choice.
    tries : int
        Tries stored for the question.
    names : tuple of (str, str)
        (student's name, category of the latest try) for each answering student, in joining
        order; a student without a nickname is ``"student N"``.
    question : Question or None
        The question summed up; None before the first.
    """

    joined: int
    answered: int
    latest: dict[str, int]
    mistakes: dict[str, int]
    ratios: tuple[float, ...]
    choices: dict[str, int]
    tries: int
    names: tuple[tuple[str, str], ...] = ()
    question: Question | None = field(default=None)


def clean_text(text: object, limit: int) -> str:
    """``text`` as stored: a string of at most ``limit`` characters, without control characters,
    its runs of white space made single spaces.

    Parameters
    ----------
    text : object
        What was typed (anything else becomes ``""``).
    limit : int
        Most characters kept.

    Returns
    -------
    str
        Normalised to NFC, stripped.

    Examples
    --------
    >>> clean_text("  Ada\\x00  Lovelace\\n", 24)
    'Ada Lovelace'
    """
    if not isinstance(text, str):
        return ""
    text = unicodedata.normalize("NFC", text)
    kept = "".join(ch if unicodedata.category(ch)[0] != "C" else " " for ch in text)
    return " ".join(kept.split())[:limit].strip()


def escape_markdown(text: str) -> str:
    r"""``text`` shown literally by Streamlit's Markdown: every punctuation mark that Markdown or
    its extensions (``:emoji:``, ``$math$``, ``~~strike~~``) could read is backslash-escaped.

    Parameters
    ----------
    text : str
        A nickname or any other text a visitor typed.

    Returns
    -------
    str
        The text with a backslash before each ASCII punctuation mark (CommonMark removes it).

    Examples
    --------
    >>> escape_markdown("**Ada** <b>")
    '\\*\\*Ada\\*\\* \\<b\\>'
    """
    return "".join(f"\\{ch}" if ch in _MARKDOWN_PUNCTUATION else ch for ch in text)


_MARKDOWN_PUNCTUATION = frozenset("!\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~")


def _question(row: sa.Row) -> Question:
    return Question(
        id=row.id,
        kind=row.kind,
        seed=row.seed,
        prompt=row.prompt,
        unit=row.unit,
        key=row.key,
        tolerance=row.tolerance,
        choices=tuple(json.loads(row.choices)),
        revealed=bool(row.revealed),
        closed=bool(row.closed),
    )
