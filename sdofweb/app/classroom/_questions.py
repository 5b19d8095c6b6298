"""What the teacher sends the room: an exercise or a prediction, reveal and close, and the
teacher's page and system ("Follow me"); and the stamp a student's screen watches."""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence

import sqlalchemy as sa

from sdofweb.app.classroom._base import _Connected
from sdofweb.app.classroom._records import ClassError, Follow, Question, _question, clean_text
from sdofweb.app.classroom._schema import PROMPT_LENGTH, _json, follows, questions
from sdofweb.app.content import answer_sheet, read_answer
from sdofweb.app.content.exercises import make_exercise

__all__ = [
    "MAX_CHOICES",
]

MAX_CHOICES = 6


class _Questions(_Connected):
    """Questions pushed to the room, reveal and close, and "Follow me" (part of
    :class:`ClassStore`)."""

    def _push(self, code: str, token: str, **values: object) -> int:
        with self.engine.begin() as connection:
            session_id = self._teachers(connection, code, token)
            connection.execute(
                questions.update().where(questions.c.session_id == session_id).values(closed=True)
            )
            result = connection.execute(
                questions.insert().values(
                    session_id=session_id,
                    opened_at=self.clock(),
                    revealed=False,
                    closed=False,
                    **values,
                )
            )
            return int(result.inserted_primary_key[0])  # type: ignore[index]  # an INSERT's key

    def push_exercise(self, code: str, token: str, kind: str, seed: int | None) -> int:
        """Push an exercise to the class (closing the question before it).

        Parameters
        ----------
        code, token : str
            The class and its teacher token.
        kind : str
            A key of :data:`~sdofweb.app.content.exercises.KINDS`.
        seed : int or None
            One seed for everyone, or None for a seed per student.

        Returns
        -------
        int
            The question's id.

        Raises
        ------
        ValueError
            If ``kind`` or ``seed`` is not an exercise's (from
            :func:`~sdofweb.app.content.exercises.make_exercise`).
        """
        make_exercise(kind, answer_sheet.DEFAULT_SEED if seed is None else seed)  # validates
        return self._push(
            code,
            token,
            kind=kind,
            seed=seed,
            prompt="",
            unit="",
            key="",
            tolerance=0.0,
            choices="[]",
        )

    def push_prediction(
        self,
        code: str,
        token: str,
        prompt: str,
        key: float | str,
        *,
        unit: str = "",
        tolerance: float = 0.1,
        choices: Sequence[str] = (),
    ) -> int:
        """Push a quick prediction: a number (within ``tolerance`` of ``key``) or a choice.

        Parameters
        ----------
        code, token : str
            The class and its teacher token.
        prompt : str
            The question, e.g. "ζ doubles: by what factor does the peak amplitude change?".
        key : float or str
            The right number (in ``unit``) or the right one of ``choices``.
        unit : str
            A unit the answer reader knows (``""`` for a ratio).
        tolerance : float
            Relative tolerance of a number, > 0 (0.1 accepts 10 % off the key).
        choices : sequence of str
            2 to :data:`MAX_CHOICES` choices; empty for a number.

        Returns
        -------
        int
            The question's id.

        Raises
        ------
        ClassError
            Naming what is wrong: an empty prompt, a key not finite or not among the choices,
            a tolerance not in (0, 1], too few or too many choices, an unknown unit.
        """
        text = clean_text(prompt, PROMPT_LENGTH)
        options = tuple(dict.fromkeys(clean_text(c, 80) for c in choices if clean_text(c, 80)))
        if not text:
            raise ClassError("the prediction needs a question")
        try:
            read_answer("1", unit)
        except ValueError as error:
            raise ClassError(str(error)) from None
        if options:
            if not 2 <= len(options) <= MAX_CHOICES:
                raise ClassError(f"a choice needs 2 to {MAX_CHOICES} options, got {len(options)}")
            key_text = clean_text(key, 80)
            if key_text not in options:
                raise ClassError("the key must be one of the choices")
        else:
            number = float(key) if not isinstance(key, str) else read_answer(key, unit).value
            if number is None or not math.isfinite(number):
                raise ClassError(f"the key must be a finite number, got {key!r}")
            if not (math.isfinite(tolerance) and 0.0 < tolerance <= 1.0):
                raise ClassError(f"tolerance must be in (0, 1], got {tolerance!r}")
            key_text = repr(float(number))
        return self._push(
            code,
            token,
            kind="prediction",
            seed=0,
            prompt=text,
            unit=unit,
            key=key_text,
            tolerance=float(tolerance) if not options else 0.0,
            choices=_json(list(options)),
        )

    def current_question(self, code: str) -> Question | None:
        """The latest question pushed to class ``code`` (closed or not), or None.

        Parameters
        ----------
        code : str
            The class code.

        Returns
        -------
        Question or None
            The latest question, or None before the first.
        """
        with self._reading() as connection:
            session_id = self._session_id(connection, code)
            if session_id is None:
                return None
            row = connection.execute(
                sa.select(questions)
                .where(questions.c.session_id == session_id)
                .order_by(questions.c.id.desc())
                .limit(1)
            ).first()
        return None if row is None else _question(row)

    def _set_flag(self, code: str, token: str, **flags: bool) -> None:
        with self.engine.begin() as connection:
            session_id = self._teachers(connection, code, token)
            latest = (
                sa.select(sa.func.max(questions.c.id))
                .where(questions.c.session_id == session_id)
                .scalar_subquery()
            )
            connection.execute(questions.update().where(questions.c.id == latest).values(**flags))

    def reveal(self, code: str, token: str) -> None:
        """Show the key and the worked solution of the current question to everyone.

        Parameters
        ----------
        code : str
            The class code.
        token : str
            The teacher token the class was started with.
        """
        self._set_flag(code, token, revealed=True)

    def close(self, code: str, token: str) -> None:
        """Close the current question to new tries.

        Parameters
        ----------
        code : str
            The class code.
        token : str
            The teacher token the class was started with.
        """
        self._set_flag(code, token, closed=True)

    def stamp(self, code: str) -> tuple[object, ...]:
        """What a student's screen depends on: the current question, whether it is revealed or
        closed, and the follow-me count; changes when the screen must be drawn again (one
        small read, for a watcher polling every few seconds).

        Parameters
        ----------
        code : str
            The class code.

        Returns
        -------
        tuple
            A value that changes exactly when a student's screen must be drawn again.
        """
        with self._reading() as connection:
            session_id = self._session_id(connection, code)
            if session_id is None:
                return (None, None)
            question = connection.execute(
                sa.select(questions.c.id, questions.c.revealed, questions.c.closed)
                .where(questions.c.session_id == session_id)
                .order_by(questions.c.id.desc())
                .limit(1)
            ).first()
            follow = connection.execute(
                sa.select(follows.c.number).where(follows.c.session_id == session_id)
            ).scalar()
        shown = (
            None
            if question is None
            else (question.id, bool(question.revealed), bool(question.closed))
        )
        return (shown, follow)

    # ---- follow me -----------------------------------------------------------------------

    def follow(self, code: str, token: str, page: str, query: Mapping[str, str]) -> int:
        """Send the teacher's page and configuration to the class ("Follow me").

        Parameters
        ----------
        code, token : str
            The class and its teacher token.
        page : str
            The page's URL path, e.g. ``"time_response"``.
        query : Mapping of str to str
            The configuration's URL parameters (``Config.to_query()``).

        Returns
        -------
        int
            The number of this press (1 for the first).
        """
        values = {str(k)[:20]: str(v)[:40] for k, v in list(query.items())[:40]}
        with self.engine.begin() as connection:
            session_id = self._teachers(connection, code, token)
            number = connection.execute(
                sa.select(follows.c.number).where(follows.c.session_id == session_id)
            ).scalar()
            row = {"page": str(page)[:60], "query": _json(values), "sent_at": self.clock()}
            if number is None:
                number = 1
                connection.execute(follows.insert().values(session_id=session_id, number=1, **row))
            else:
                number += 1
                connection.execute(
                    follows.update()
                    .where(follows.c.session_id == session_id)
                    .values(number=number, **row)
                )
        return int(number)

    def following(self, code: str) -> Follow | None:
        """The teacher's latest "Follow me" in class ``code``, or None.

        Parameters
        ----------
        code : str
            The class code.

        Returns
        -------
        Follow or None
            The teacher's system and page, or None when the teacher has not pressed it.
        """
        with self._reading() as connection:
            session_id = self._session_id(connection, code)
            if session_id is None:
                return None
            row = connection.execute(
                sa.select(follows).where(follows.c.session_id == session_id)
            ).first()
        return None if row is None else Follow(row.number, row.page, json.loads(row.query))
