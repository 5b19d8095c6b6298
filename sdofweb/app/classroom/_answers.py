"""Students: joining a class, and every try judged as the Exercises page judges it, limited in
number and rate, and stored with its category."""

from __future__ import annotations

import json
import math
import secrets
from collections.abc import Sequence

import sqlalchemy as sa
from sqlalchemy.engine import Connection

from sdofweb.app.classroom._base import _Connected
from sdofweb.app.classroom._records import (
    ClassError,
    RateLimited,
    Student,
    Try,
    _question,
    clean_text,
)
from sdofweb.app.classroom._schema import (
    NICKNAME_LENGTH,
    TYPED_LENGTH,
    _json,
    answers,
    class_sessions,
    questions,
    students,
)
from sdofweb.app.content import read_answer
from sdofweb.app.content.exercises import Exercise
from sdofweb.app.content.feedback import Line, assess

__all__ = [
    "BURST",
    "MAX_STUDENTS",
    "MAX_TRIES",
    "TRIES_PER_S",
]

MAX_STUDENTS = 1000
MAX_TRIES = 50
#: The rate limit: a student may send BURST tries at once, then TRIES_PER_S per second.
BURST = 5
TRIES_PER_S = 0.5


def _category(lines: Sequence[Line]) -> tuple[str, str]:
    """A try's category and mistake from its feedback lines."""
    if all(line.kind == "right" for line in lines):
        return "right", ""
    if all(line.kind == "request" for line in lines):
        return "unreadable", ""
    mistake = next((line.mistake for line in lines if line.mistake), "")
    return ("mistake", mistake) if mistake else ("wrong", "")


def _first_box(exercise: Exercise, typed: Sequence[str]) -> tuple[float | None, str | None]:
    """The first box's number over its key, or its choice (None where not readable)."""
    answer = exercise.answers[0]
    if answer.choices:
        return None, typed[0] if typed[0] in answer.choices else None
    value = read_answer(typed[0], answer.unit).value
    key = float(answer.value)
    if value is None or key == 0.0 or not math.isfinite(value / key):
        return None, None
    return value / key, None


class _Answers(_Connected):
    """Students joining, and their tries judged, rate limited and stored (part of
    :class:`ClassStore`)."""

    def join(self, code: str, nickname: str = "") -> Student:
        """A new student in class ``code``.

        Parameters
        ----------
        code : str
            The class code (case and surrounding spaces ignored).
        nickname : str
            Optional; cut to :data:`NICKNAME_LENGTH` characters (see :func:`clean_text`).

        Returns
        -------
        Student
            With a new random id.

        Raises
        ------
        ClassError
            If no open class has that code, or the class is full.
        """
        name = clean_text(nickname, NICKNAME_LENGTH)
        now = self.clock()
        with self.engine.begin() as connection:
            session_id = self._session_id(connection, code)
            if session_id is None:
                raise ClassError("no open class has this code: check it with your teacher")
            count = connection.execute(
                sa.select(sa.func.count()).where(students.c.session_id == session_id)
            ).scalar_one()
            if count >= MAX_STUDENTS:
                raise ClassError(f"this class is full ({MAX_STUDENTS} students)")
            student_id = secrets.token_hex(16)
            connection.execute(
                students.insert().values(
                    id=student_id,
                    session_id=session_id,
                    number=count + 1,
                    nickname=name,
                    joined_at=now,
                    allowance=float(BURST),
                    checked_at=now,
                )
            )
        return Student(student_id, str(code).strip().upper(), count + 1, name)

    def student(self, student_id: str) -> Student | None:
        """The student with this id, if their class is still open (a reload finds them).

        Parameters
        ----------
        student_id : str
            The student's id (from :meth:`join`).

        Returns
        -------
        Student or None
            The student, or None when the id is unknown or the class has expired.
        """
        query = (
            sa.select(students.c.number, students.c.nickname, class_sessions.c.code)
            .join(class_sessions, students.c.session_id == class_sessions.c.id)
            .where(students.c.id == str(student_id)[:32])
            .where(class_sessions.c.expires_at > self.clock())
        )
        with self._reading() as connection:
            row = connection.execute(query).first()
        return None if row is None else Student(str(student_id), row.code, row.number, row.nickname)

    def answer(self, student_id: str, question_id: int, typed: Sequence[str | None]) -> Try:
        """Judge and store one try of a student at a question.

        Parameters
        ----------
        student_id : str
            The student's id.
        question_id : int
            The question (it must be their class's, open).
        typed : sequence of str or None
            What is in each box (a text or a choice; None when no choice was made), cut to
            :data:`TYPED_LENGTH` characters.

        Returns
        -------
        Try
            The category, the mistake's name and the feedback lines.

        Raises
        ------
        ClassError
            If the student or the question is unknown, the question is not the class's or is
            closed, the number of boxes is wrong or the student has :data:`MAX_TRIES` tries.
        RateLimited
            When the student's tries come faster than the rate limit.
        """
        now = self.clock()
        with self.engine.begin() as connection:
            row = connection.execute(
                sa.select(questions, students.c.id.label("student"))
                .join(students, students.c.session_id == questions.c.session_id)
                .join(class_sessions, class_sessions.c.id == questions.c.session_id)
                .where(questions.c.id == int(question_id), students.c.id == str(student_id)[:32])
                .where(class_sessions.c.expires_at > now)
            ).first()
            if row is None:
                raise ClassError("this question is not your class's, or the class ended")
            question = _question(row)
            if question.closed:
                raise ClassError("the teacher closed this question")
            exercise = question.exercise_for(row.student)
            texts = [clean_text(text, TYPED_LENGTH) if text is not None else "" for text in typed]
            if len(texts) != len(exercise.answers):
                raise ClassError(f"expected {len(exercise.answers)} answers, got {len(texts)}")
            earlier = connection.execute(
                sa.select(sa.func.count()).where(
                    answers.c.question_id == question.id, answers.c.student_id == row.student
                )
            ).scalar_one()
            if earlier >= MAX_TRIES:
                raise ClassError(f"{MAX_TRIES} tries is the most a question takes")
            self._spend(connection, row.student, now)
            boxes = [
                None if answer.choices and not text else text
                for text, answer in zip(texts, exercise.answers, strict=True)
            ]
            lines = assess(exercise, boxes)
            category, mistake = _category(lines)
            ratio, choice = _first_box(exercise, texts)
            connection.execute(
                answers.insert().values(
                    question_id=question.id,
                    student_id=row.student,
                    seed=question.seed_for(row.student) if question.kind != "prediction" else 0,
                    typed=_json(texts),
                    category=category,
                    mistake=mistake,
                    ratio=ratio,
                    choice=choice,
                    at=now,
                )
            )
        return Try(category, mistake, lines)

    def _spend(self, connection: Connection, student_id: str, now: float) -> None:
        """Take one try from the student's bucket in one conditional UPDATE, or refuse."""
        filled = students.c.allowance + (now - students.c.checked_at) * TRIES_PER_S
        capped = sa.case((filled > BURST, float(BURST)), else_=filled)
        spent = connection.execute(
            students.update()
            .where(students.c.id == student_id, capped >= 1.0)
            .values(allowance=capped - 1.0, checked_at=now)
        )
        if spent.rowcount == 1:
            return
        allowance = connection.execute(
            sa.select(capped).where(students.c.id == student_id)
        ).scalar_one()
        raise RateLimited((1.0 - float(allowance)) / TRIES_PER_S)

    def tries(self, student_id: str, question_id: int) -> list[tuple[str, ...]]:
        """What the student typed at each try of the question, oldest first (their own only).

        Parameters
        ----------
        student_id : str
            The student's id (from :meth:`join`).
        question_id : int
            The question's id.

        Returns
        -------
        list of tuple of str
            The boxes as typed, one tuple per try.
        """
        query = (
            sa.select(answers.c.typed)
            .where(answers.c.student_id == str(student_id)[:32])
            .where(answers.c.question_id == int(question_id))
            .order_by(answers.c.id)
        )
        with self._reading() as connection:
            return [tuple(json.loads(typed)) for typed in connection.execute(query).scalars()]
