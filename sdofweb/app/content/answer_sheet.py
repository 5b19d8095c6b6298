"""Links to an exercise and the teacher's answer sheet.

A link opens the Exercises page on one exercise and seed (``?exercise=regime&seed=3``); the URL's
parameters are read back by :func:`exercise_from_query`, with defaults for anything missing or
invalid. The answer sheet for a class (links and keys as CSV) is printed by
``python -m sdofweb.app.content.answer_sheet --seeds 1-40`` (see :func:`main`); it is not in the
app, where every student could open it.
"""

from __future__ import annotations

import argparse
import csv
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from sdofweb.app._query import Ignored
from sdofweb.app.content.exercises import KINDS, MAX_SEED, make_exercise
from sdofweb.app.parameters import format_number

__all__ = [
    "DEFAULT_SEED",
    "PAGE_PATH",
    "ExerciseQuery",
    "answer_sheet",
    "exercise_from_query",
    "exercise_link",
    "exercise_query",
    "main",
    "parse_seeds",
]

#: The Exercises page's URL path, and its own URL parameters (``?exercise=regime&seed=3``).
PAGE_PATH = "exercises"
DEFAULT_SEED = 1


@dataclass(frozen=True)
class ExerciseQuery:
    """The exercise a URL asks for (see :func:`exercise_from_query`).

    Attributes
    ----------
    kind : str
        A key of :data:`KINDS`.
    seed : int
        0 … :data:`MAX_SEED`.
    ignored : tuple of Ignored
        The parameters that were not used, with reasons that never quote the raw text.
    """

    kind: str
    seed: int
    ignored: tuple[Ignored, ...] = ()


def exercise_from_query(params: Mapping[str, str]) -> ExerciseQuery:
    """The exercise and seed in URL query parameters; defaults for what is missing or invalid.

    Parameters
    ----------
    params : Mapping of str to str
        Query parameters; only ``exercise`` (a key of :data:`KINDS`) and ``seed`` (a whole number
        from 0 to :data:`MAX_SEED`) are read.

    Returns
    -------
    ExerciseQuery
        Never raises for any input strings.
    """
    kind, seed, ignored = next(iter(KINDS)), DEFAULT_SEED, []
    if "exercise" in params:
        if params["exercise"] in KINDS:
            kind = params["exercise"]
        else:
            ignored.append(Ignored("exercise", "exercise is not one of the exercises"))
    if "seed" in params:
        text = str(params["seed"]).strip()
        if text.isascii() and text.isdigit() and int(text) <= MAX_SEED:
            seed = int(text)
        else:
            ignored.append(Ignored("seed", f"seed is not a whole number from 0 to {MAX_SEED}"))
    return ExerciseQuery(kind, seed, tuple(ignored))


def exercise_query(kind: str, seed: int) -> dict[str, str]:
    """The URL parameters of an exercise, e.g. ``{"exercise": "regime", "seed": "3"}``.

    Parameters
    ----------
    kind : str
        A key of :data:`KINDS`.
    seed : int
        0 … :data:`MAX_SEED`.

    Returns
    -------
    dict of str to str
        ``exercise`` and ``seed``, as :func:`exercise_from_query` reads them back.
    """
    return {"exercise": kind, "seed": str(int(seed))}


def exercise_link(base_url: str, kind: str, seed: int) -> str:
    """The link that opens exercise ``kind`` with ``seed``, under the app at ``base_url``.

    Parameters
    ----------
    base_url : str
        Where the students open the app, e.g. ``"http://192.168.1.20:8501"`` (a trailing ``/``
        is dropped).
    kind : str
        A key of :data:`KINDS`.
    seed : int
        0 … :data:`MAX_SEED`.

    Returns
    -------
    str
        The Exercises page's URL (:data:`PAGE_PATH`) with the :func:`exercise_query` parameters.

    Examples
    --------
    >>> exercise_link("http://192.168.1.20:8501/", "regime", 3)
    'http://192.168.1.20:8501/exercises?exercise=regime&seed=3'
    """
    query = "&".join(f"{name}={value}" for name, value in exercise_query(kind, seed).items())
    return f"{base_url.rstrip('/')}/{PAGE_PATH}?{query}"


def parse_seeds(text: str) -> list[int]:
    """Seeds written as a teacher would: ``"1-40"``, ``"3,5,8"``, ``"1-5,9"``.

    Parameters
    ----------
    text : str
        Whole numbers and ranges ``low-high`` (both ends included), separated by commas.

    Returns
    -------
    list of int
        The seeds in the order written, each range expanded; repeats are kept.

    Raises
    ------
    ValueError
        If a part is not a whole number or range from 0 to :data:`MAX_SEED`.
    """
    seeds: list[int] = []
    for part in str(text).split(","):
        first, dash, last = part.strip().partition("-")
        bounds = (first, last if dash else first)
        if not all(b.strip().isascii() and b.strip().isdigit() for b in bounds):
            raise ValueError(f"seeds must be numbers or ranges such as 1-40, got {text!r}")
        low, high = (int(b) for b in bounds)
        if not 0 <= low <= high <= MAX_SEED:
            raise ValueError(f"seeds must run upwards from 0 to {MAX_SEED}, got {text!r}")
        seeds.extend(range(low, high + 1))
    return seeds


def answer_sheet(kinds: Sequence[str], seeds: Sequence[int], base_url: str) -> list[list[str]]:
    """The teacher's answer sheet: one row per answer, with the link that opens its exercise.

    Parameters
    ----------
    kinds : sequence of str
        Keys of :data:`KINDS`.
    seeds : sequence of int
        The seeds handed out.
    base_url : str
        Where the students open the app, e.g. ``"http://192.168.1.20:8501"``.

    Returns
    -------
    list of list of str
        A header row, then ``exercise, seed, link, answer, key, unit, accepted`` per answer; keys
        to 6 significant digits.
    """
    rows = [["exercise", "seed", "link", "answer", "key", "unit", "accepted"]]
    for kind in kinds:
        for seed in seeds:
            exercise = make_exercise(kind, seed)
            link = exercise_link(base_url, kind, seed)
            for answer in exercise.answers:
                key = str(answer.value) if answer.choices else format_number(float(answer.value))
                rows.append(
                    [kind, str(seed), link, answer.label, key, answer.unit, answer.tolerance_text]
                )
    return rows


def main(argv: Sequence[str] | None = None) -> int:
    """Print the answer sheet as CSV: ``python -m sdofweb.app.content.answer_sheet --seeds 1-40``.

    Parameters
    ----------
    argv : sequence of str or None
        The command-line arguments: ``--seeds`` (default ``1-40``), ``--exercise`` (repeated for
        several; default all) and ``--url`` (default ``http://localhost:8501``); ``sys.argv[1:]``
        if None.

    Returns
    -------
    int
        0, the exit status, after the sheet (:func:`answer_sheet`) is written to standard output.
        Bad arguments or seeds exit with argparse's usage message and status 2 instead.
    """
    parser = argparse.ArgumentParser(
        prog="sdofweb-answers",
        description="Print the links and answer keys of the exercises as CSV, for the teacher.",
    )
    parser.add_argument("--seeds", default="1-40", help="seeds to print, e.g. 1-40 or 1-5,9")
    parser.add_argument(
        "--exercise",
        action="append",
        choices=list(KINDS),
        help="an exercise to print (repeat for several; default: all)",
    )
    parser.add_argument(
        "--url",
        default="http://localhost:8501",
        help="the address students open the app at (default: %(default)s)",
    )
    args = parser.parse_args(argv)
    try:
        seeds = parse_seeds(args.seeds)
    except ValueError as error:
        parser.error(str(error))
    csv.writer(sys.stdout, lineterminator="\n").writerows(
        answer_sheet(args.exercise or list(KINDS), seeds, args.url)
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
