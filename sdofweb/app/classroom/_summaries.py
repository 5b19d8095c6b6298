"""The teacher's view of a session: the dashboard of the current question and every try as CSV."""

from __future__ import annotations

import csv
import io
import json
import time
from collections import Counter

import sqlalchemy as sa

from sdofweb.app.classroom._base import _Connected
from sdofweb.app.classroom._records import CATEGORIES, Summary, _question
from sdofweb.app.classroom._schema import answers, questions, students

__all__ = []


def _spreadsheet_safe(text: str) -> str:
    """A text cell a spreadsheet shows as text: a leading ``= + - @`` would start a formula."""
    return f"'{text}" if text[:1] in ("=", "+", "-", "@", "\t", "\r") else text


class _Summaries(_Connected):
    """The teacher's dashboard and the session's results as CSV (part of :class:`ClassStore`)."""

    def dashboard_stamp(self, code: str) -> tuple[object, ...]:
        """What the dashboard depends on, in one small read: the current question, whether it
        is revealed or closed, the students joined and the newest try; the dashboard polls it
        every second and reads the :meth:`summary` only when it changed.

        Parameters
        ----------
        code : str
            The class code.

        Returns
        -------
        tuple
            A value that changes whenever :meth:`summary` would (``(None,)`` for a class that
            ended).
        """
        with self._reading() as connection:
            session_id = self._session_id(connection, code)
            if session_id is None:
                return (None,)
            question = connection.execute(
                sa.select(questions.c.id, questions.c.revealed, questions.c.closed)
                .where(questions.c.session_id == session_id)
                .order_by(questions.c.id.desc())
                .limit(1)
            ).first()
            joined = connection.execute(
                sa.select(sa.func.count()).where(students.c.session_id == session_id)
            ).scalar_one()
            newest = None
            if question is not None:
                newest = connection.execute(
                    sa.select(sa.func.max(answers.c.id)).where(answers.c.question_id == question.id)
                ).scalar()
        shown = (
            None
            if question is None
            else (question.id, bool(question.revealed), bool(question.closed))
        )
        return (shown, joined, newest)

    def summary(self, code: str, token: str) -> Summary:
        """The dashboard of the current question (see :class:`Summary`).

        Parameters
        ----------
        code : str
            The class code.
        token : str
            The teacher token the class was started with.

        Returns
        -------
        Summary
            The counts, the distribution against the key and the usual mistakes.

        Raises
        ------
        NotTeacher
            Unless ``token`` is the class's teacher token.
        """
        with self._reading() as connection:
            session_id = self._teachers(connection, code, token)
            roster = {
                row.id: row.nickname or f"student {row.number}"
                for row in connection.execute(
                    sa.select(students.c.id, students.c.number, students.c.nickname)
                    .where(students.c.session_id == session_id)
                    .order_by(students.c.number)
                )
            }
            row = connection.execute(
                sa.select(questions)
                .where(questions.c.session_id == session_id)
                .order_by(questions.c.id.desc())
                .limit(1)
            ).first()
            tries = (
                []
                if row is None
                else connection.execute(
                    sa.select(
                        answers.c.student_id,
                        answers.c.category,
                        answers.c.mistake,
                        answers.c.ratio,
                        answers.c.choice,
                    )
                    .where(answers.c.question_id == row.id)
                    .order_by(answers.c.id)
                ).all()
            )
        latest: dict[str, sa.Row] = {}
        made: dict[str, set[str]] = {}
        readable: dict[str, sa.Row] = {}
        for attempt in tries:
            latest[attempt.student_id] = attempt
            if attempt.mistake:
                made.setdefault(attempt.mistake, set()).add(attempt.student_id)
            if attempt.category != "unreadable":
                readable[attempt.student_id] = attempt
        categories = Counter(attempt.category for attempt in latest.values())
        mistakes = sorted(made.items(), key=lambda item: (-len(item[1]), item[0]))
        return Summary(
            joined=len(roster),
            answered=len(latest),
            latest={name: categories.get(name, 0) for name in CATEGORIES},
            mistakes={name: len(who) for name, who in mistakes},
            ratios=tuple(a.ratio for a in readable.values() if a.ratio is not None),
            choices=dict(Counter(a.choice for a in readable.values() if a.choice is not None)),
            tries=len(tries),
            names=tuple(
                (name, latest[student].category)
                for student, name in roster.items()
                if student in latest
            ),
            question=None if row is None else _question(row),
        )

    def results_csv(self, code: str, token: str) -> str:
        """Every try of the session as CSV, one row per try, for the teacher.

        Columns: ``question, exercise, seed, student, nickname, try, typed, category, mistake,
        time`` (UTC, ISO 8601); text cells that a spreadsheet would read as a formula start with
        an apostrophe.

        Parameters
        ----------
        code : str
            The class code.
        token : str
            The teacher token the class was started with.

        Returns
        -------
        str
            The CSV text, with a header row.

        Raises
        ------
        NotTeacher
            Unless ``token`` is the class's teacher token.
        """
        with self._reading() as connection:
            session_id = self._teachers(connection, code, token)
            rows = connection.execute(
                sa.select(
                    questions.c.id.label("question"),
                    questions.c.kind,
                    questions.c.prompt,
                    answers.c.seed,
                    students.c.id.label("student"),
                    students.c.number,
                    students.c.nickname,
                    answers.c.typed,
                    answers.c.category,
                    answers.c.mistake,
                    answers.c.at,
                )
                .join(answers, answers.c.question_id == questions.c.id)
                .join(students, students.c.id == answers.c.student_id)
                .where(questions.c.session_id == session_id)
                .order_by(answers.c.id)
            ).all()
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(
            [
                "question",
                "exercise",
                "seed",
                "student",
                "nickname",
                "try",
                "typed",
                "category",
                "mistake",
                "time",
            ]
        )
        numbers = {q: i for i, q in enumerate(dict.fromkeys(r.question for r in rows), start=1)}
        count: Counter[tuple[int, str]] = Counter()
        for r in rows:
            count[(r.question, r.student)] += 1
            writer.writerow(
                [
                    numbers[r.question],
                    _spreadsheet_safe(r.prompt) if r.kind == "prediction" else r.kind,
                    r.seed,
                    r.number,
                    _spreadsheet_safe(r.nickname),
                    count[(r.question, r.student)],
                    _spreadsheet_safe(" | ".join(json.loads(r.typed))),
                    r.category,
                    r.mistake,
                    time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(r.at)),
                ]
            )
        return out.getvalue()
