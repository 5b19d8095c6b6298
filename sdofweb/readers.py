"""Read what students export: the files of phones, data loggers, video analysis and MATLAB.

:func:`read_dataset` takes a file's bytes (or text, or a binary file object) and finds its format
from the contents, not from the name:

* **phyphox**: a ``.zip`` of one CSV per buffer (``Raw Data.csv`` first; the ``meta/`` folder is
  skipped), or one of its CSVs alone, in any of its five layouts (comma, tab or semicolon; decimal
  point or comma) with ``NaN`` padding where buffers are of unequal length;
* **PASCO Capstone / SPARKvue** CSV: ``;`` and decimal commas, a byte-order mark, several runs
  side by side (``Time (s) Run #1``, ``Angle (rad) Run #1``, ...) of unequal length;
* **Vernier** Logger Pro ``.cmbl`` (XML of data sets, possibly gzip-compressed) and Graphical
  Analysis CSV (``Latest: Time (s)``, ``Run 1: Position (m)``);
* **CASSY Lab** text (``MIN=``/``MAX=`` settings above the table, ``t / s`` names, tab, decimal
  comma), **LabVIEW** ``.lvm`` (key/value header blocks closed by ``***End_of_Header***``, the time
  column or ``X0`` and ``Delta_X``), **Tracker** tables (a ``mass_A`` first line, unmarked frames
  ``t<TAB><TAB>``, decimal commas), **Arduino** logs (integer ``millis()`` time stamps, converted
  to s and said so), any other delimited text;
* **MATLAB** ``.mat`` (v4 to v7, through :func:`scipy.io.loadmat`; structs of channels walked),
  **WAV** (:func:`scipy.io.wavfile.read`; values in counts of the sound card),
* **Excel** ``.xlsx`` and ``.xls``, through openpyxl and xlrd when installed (the app's extra);
  without them a ValueError says to export CSV or install ``sdofweb[app]``.

Every column becomes a :class:`Channel` of its own: a time base and the values, without the
missing cells (empty, ``NaN``), so a short run beside a long one is read as it is. Units are read
from the column names (``(rad)``, ``[m/s^2]``, ``/ V``, ``_mm``). Every problem raises
``ValueError`` with one line saying what to do; nothing a file holds can raise anything else, run
code or allocate beyond the limits of :mod:`sdofweb.measurement` (20 MB, a million lines).
"""

from __future__ import annotations

import csv
import gzip
import io
import itertools
import math
import re
import zipfile
from dataclasses import dataclass

import numpy as np

from sdofweb import measurement

__all__ = [
    "FORMATS",
    "MAX_ARCHIVE_FILES",
    "Channel",
    "Dataset",
    "read_dataset",
    "unit_of",
]

#: The formats read, as :attr:`Dataset.format` names them.
FORMATS = (
    "phyphox zip",
    "delimited text",
    "PASCO / Graphical Analysis CSV",
    "Tracker table",
    "CASSY Lab text",
    "LabVIEW .lvm",
    "Vernier .cmbl",
    "MATLAB .mat",
    "WAV",
    "Excel .xlsx",
    "Excel .xls",
)

#: The most files a zip archive may hold (phyphox writes a CSV per buffer and a meta folder).
MAX_ARCHIVE_FILES = 64

_MISSING = {"", "nan", "-nan", "na", "n/a", "-", "--", "null", "none", "#n/a", "inf", "-inf"}
_TIME_WORDS = {"t", "time", "timestamp", "zeit", "temps", "tiempo", "millis", "micros"}
_RUN = re.compile(r"(?i)(?:run\s*#?\s*(\d+)|^\s*(latest|run\s*\d+)\s*:)")
_UNIT = re.compile(r"\(([^()]*)\)\s*$|\[([^\[\]]*)\]\s*$|\s/\s*(\S+)\s*$")
_BRACKETED = re.compile(r"\(([^()]*)\)|\[([^\[\]]*)\]")


@dataclass(frozen=True)
class Channel:
    """One measured column with its own time base, as the file holds it.

    Attributes
    ----------
    name : str
        The column's name with its run, e.g. ``"Angle (rad) Run #2"`` or ``"Raw Data: Acceleration
        y (m/s^2)"``.
    t : numpy.ndarray
        Times in s, strictly increasing (not necessarily uniform), without missing cells.
    y : numpy.ndarray
        The values, in ``unit``, shaped like ``t``.
    unit : str
        The unit the name gives (``"rad"``, ``"m/s^2"``, ``"V"``), ``""`` when it gives none.
    time_name : str
        The name of the time column, or how the times were made (``"sample rate 44100 Hz"``).
    """

    name: str
    t: np.ndarray
    y: np.ndarray
    unit: str
    time_name: str

    def __post_init__(self) -> None:
        self.t.flags.writeable = False
        self.y.flags.writeable = False


@dataclass(frozen=True)
class Dataset:
    """What a file holds: its format, its channels and what was done to read them.

    Attributes
    ----------
    format : str
        One of :data:`FORMATS`.
    channels : tuple of Channel
        Every column with at least :data:`sdofweb.measurement.MIN_SAMPLES` samples.
    notes : tuple of str
        What was done beyond reading (milliseconds converted, rows or columns skipped), one
        sentence each.
    """

    format: str
    channels: tuple[Channel, ...]
    notes: tuple[str, ...]

    @property
    def names(self) -> tuple[str, ...]:
        """The channels' names, in the file's order."""
        return tuple(channel.name for channel in self.channels)

    def channel(self, column: int | str) -> Channel:
        """The channel chosen by index, by name, or by a part of its name.

        Parameters
        ----------
        column : int or str
            An index counted from 0, a name (exact, else ignoring case) or a part of one that
            only one channel's name holds (``"Run #2"`` with one column a run).

        Returns
        -------
        Channel
            The channel.

        Raises
        ------
        ValueError
            When no channel, or more than one, matches.
        """
        names = self.names
        if isinstance(column, (int, np.integer)) and not isinstance(column, bool):
            if 0 <= column < len(names):
                return self.channels[int(column)]
            raise ValueError(
                f"column {column} is out of range; the file has channels 0 to {len(names) - 1}"
            )
        if not isinstance(column, str):
            raise ValueError(f"column must be a name or an index, got {type(column).__name__}")
        key = column.strip()
        for candidates in (names, tuple(name.casefold() for name in names)):
            wanted = key if candidates is names else key.casefold()
            if wanted in candidates:
                return self.channels[candidates.index(wanted)]
        holding = [i for i, name in enumerate(names) if key.casefold() in name.casefold()]
        if len(holding) == 1:
            return self.channels[holding[0]]
        shown = ", ".join(names[:12]) + (", ..." if len(names) > 12 else "")
        if holding:
            raise ValueError(
                f"column {column!r} is part of {len(holding)} names; give more of it: {shown}"
            )
        raise ValueError(f"column {column!r} is not in the file; choose one of: {shown}")


# --- bytes in ----------------------------------------------------------------------------------


def _raw(data: object) -> tuple[bytes | None, str | None]:
    """The file as bytes (or as text when text was given), within the size limit."""
    if isinstance(data, str):
        return None, measurement._read_text(data)
    if isinstance(data, (bytes, bytearray, memoryview)):
        raw = bytes(data)
        if len(raw) > measurement.MAX_BYTES:
            raise measurement._too_large(len(raw))
        return raw, None
    reader = getattr(data, "read", None)
    if not callable(reader):
        raise ValueError(f"data must be a file's bytes or text, got {type(data).__name__}")
    try:
        raw = reader(measurement.MAX_BYTES + 1)
    except (OSError, ValueError) as error:
        raise ValueError(f"the file could not be read ({error}); upload it again") from None
    if isinstance(raw, str):
        return None, measurement._read_text(raw)
    if not isinstance(raw, bytes):
        raise ValueError("the file object must return bytes; pass the file's bytes instead")
    if len(raw) > measurement.MAX_BYTES:
        raise measurement._too_large(None)
    return raw, None


def read_dataset(data: object, *, file_name: str | None = None) -> Dataset:
    """Read any of the :data:`FORMATS` into channels, finding the format from the contents.

    Parameters
    ----------
    data : str, bytes or binary file object
        The file's contents, at most :data:`sdofweb.measurement.MAX_BYTES`.
    file_name : str, optional
        The file's name, used only for messages and for a MATLAB v4 file (which has no
        signature to be known by).

    Returns
    -------
    Dataset
        The channels, each with its own time base in s.

    Raises
    ------
    ValueError
        With one line saying what to do: too large, empty, a format not read (a picture, a
        PDF, an Excel file without its reader installed), no time column, no column of numbers.
    """
    raw, text = _raw(data)
    name = file_name if isinstance(file_name, str) else ""
    if raw is not None:
        if raw[:2] == b"\x1f\x8b":
            raw = _gunzip(raw)
        kind = _binary_kind(raw, name)
        if kind is not None:
            return kind(raw)
        text = measurement._read_text(raw)
    assert text is not None
    head = text.lstrip("\ufeff \t\r\n")[:400]
    if head.startswith("<?xml") or head.startswith("<Document"):
        return _cmbl(text)
    if head.startswith("LabVIEW Measurement"):
        return _lvm(text)
    return _delimited(text)


def _gunzip(raw: bytes) -> bytes:
    try:
        with gzip.GzipFile(fileobj=io.BytesIO(raw)) as unzipped:
            inflated = unzipped.read(measurement.MAX_BYTES + 1)
    except (OSError, EOFError, ValueError):
        raise ValueError("the file is a damaged gzip archive; export it again") from None
    if len(inflated) > measurement.MAX_BYTES:
        raise measurement._too_large(None)
    return inflated


def _binary_kind(raw: bytes, name: str):
    """The reader of a binary format known by its signature, or None for text."""
    if raw.startswith(b"PK\x03\x04") or raw.startswith(b"PK\x05\x06"):
        return _zip
    if raw.startswith(b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1"):
        return _xls
    if raw[:4] == b"RIFF" and raw[8:12] == b"WAVE":
        return _wav
    if raw.startswith(b"\x89HDF"):
        raise ValueError(
            "the file is a MATLAB v7.3 (HDF5) file; save it in MATLAB with "
            "save(name, '-v7') and upload that"
        )
    if raw.startswith(b"MATLAB") or name.casefold().endswith(".mat"):
        return _mat
    signatures = {
        b"%PDF": "a PDF",
        b"\x89PNG": "a PNG picture",
        b"\xff\xd8\xff": "a JPEG picture",
        b"GIF8": "a GIF picture",
        b"\x00\x00\x00": "a video or binary file",
    }
    for signature, what in signatures.items():
        if raw.startswith(signature):
            raise ValueError(
                f"the file is {what}, not a record; export the data as CSV, a phyphox zip, "
                ".mat or .wav"
            )
    return None


# --- tables of cells ---------------------------------------------------------------------------


#: Data lines on the far side of a bad line that make it a table cut in two, not a header.
_INTERRUPTED_ROWS = 3


def _bad_row(
    line_number: int, fields: list[str], decimal_comma: bool, header: list[str]
) -> ValueError:
    """The message for a line inside the table that is not numbers, naming its column by the
    header's name when the file has a header."""
    for j, field in enumerate(fields):
        if _cell(field, decimal_comma) is None:
            name = f" ({header[j].strip().strip(chr(34))})" if j < len(header) else ""
            return ValueError(
                f"line {line_number}, column {j + 1}{name}: {field.strip()!r} is not a number; "
                "fix or delete that row"
            )
    return ValueError(f"line {line_number} is not a row of numbers; fix or delete it")


def _cell(text: str, decimal_comma: bool) -> float | None:
    """A cell's number, NaN for a missing cell, None for text."""
    field = text.strip().strip('"').strip()
    if field.casefold() in _MISSING:
        return math.nan
    if decimal_comma:
        field = field.replace(",", ".")
    try:
        value = float(field)
    except ValueError:
        return None
    return value if math.isfinite(value) else math.nan


def _split(line: str, delimiter: str) -> list[str]:
    if delimiter == " ":
        return line.split()
    if '"' in line:
        return next(csv.reader([line], delimiter=delimiter), [])
    return line.split(delimiter)


def _is_data(fields: list[str], decimal_comma: bool) -> bool:
    """A row of numbers and missing cells; a row of missing cells only (phyphox pads a shorter
    buffer with ``NaN``) when it has a delimiter's worth of them."""
    cells = [_cell(field, decimal_comma) for field in fields]
    values = [v for v in cells if v is not None]
    if len(values) < len(cells):
        return False
    return any(not math.isnan(v) for v in values) or (
        len(values) >= 2 and any(field.strip().strip('"') for field in fields)
    )


def _choose_delimiter(lines: list[str]) -> tuple[str, bool]:
    """The delimiter that gives most sample lines two or more cells of numbers (all of them
    numbers or missing), and whether a comma inside a number is a decimal comma with it."""
    best, best_score = (" ", True), -1
    for delimiter in ("\t", ";", ",", " "):
        if delimiter != " " and not any(delimiter in line for line in lines):
            continue
        comma = delimiter != ","
        rows = [_split(line, delimiter) for line in lines]
        score = sum(len(row) >= 2 and _is_data(row, comma) for row in rows)
        if score > best_score:
            best, best_score = (delimiter, comma), score
    return best


def _sample_lines(lines: list[str]) -> list[str]:
    """Up to 60 lines with a digit, from the middle and the end of the file."""
    digits = [line for line in lines[-400:] if any(c.isdigit() for c in line)]
    middle = len(lines) // 2
    digits += [line for line in lines[middle : middle + 30] if any(c.isdigit() for c in line)]
    return digits[-60:]


@dataclass(frozen=True)
class _Table:
    names: list[str]
    values: np.ndarray  # rows × columns, NaN where a cell is missing
    first_line: int  # line number of the first data row, from 1
    notes: list[str]


#: Characters the fast reader hands numpy's C parser at a time (about 30,000 lines of a
#: two-column record): what is held as Python strings at once, whatever the file's size.
_BLOCK_CHARS = 1 << 21
#: Lines looked at for the header, and characters at the end and in the middle for the sample
#: the delimiter is chosen from (as :func:`_sample_lines` takes them from a list of every line).
_HEAD_LINES = 200
_TAIL_CHARS = 60_000
_MIDDLE_CHARS = 6_000


def _plain(line: str) -> bool:
    """A line that counts: not blank, not a comment."""
    return bool(line.strip()) and line.lstrip()[:1] not in "#%"


def _fast_table(text: str) -> _Table | None:
    """A clean table (a header, then rows of numbers of one width to the end, no quoted or
    empty cell) read by numpy's C parser a block at a time, without a Python string for every
    line and cell; None when the file is not one, and the line-by-line reader then reads it and
    names what is wrong.

    A 900,000-row record is held as its text and the float table only: the Python lists of
    every line and cell the line-by-line reader builds cost about 0.5 GB for it.
    """
    others = (mark for mark in measurement._LINE_BREAKS if mark not in ("\n", "\r\n", "\r"))
    if text.count("\r") != text.count("\r\n") or any(map(text.__contains__, others)):
        return None  # lines not ended by \n: the line-by-line reader's case
    measurement._check_line_count(text)
    head_end = 0
    for _ in range(_HEAD_LINES):
        found = text.find("\n", head_end)
        if found < 0:
            return None  # a short file: the line-by-line reader is as quick
        head_end = found + 1
    head = text[:head_end].splitlines()
    middle = len(text) // 2
    sample = [
        line
        for line in (
            text[-_TAIL_CHARS:].splitlines()[1:]
            + text[middle : middle + _MIDDLE_CHARS].splitlines()[1:-1]
        )
        if _plain(line)
    ]
    delimiter, comma = _choose_delimiter(_sample_lines(sample))
    plain = [(number, line) for number, line in enumerate(head, 1) if _plain(line)]
    data = [
        len(fields) >= 2 and _is_data(fields, comma)
        for fields in (_split(line, delimiter) for _, line in plain)
    ]
    if not data or not data[-1]:
        return None
    start = len(data) - data[::-1].index(False) if False in data else 0
    if any(data[:start]) or len(data) - start < _HEAD_LINES // 2:
        return None  # numbers in the header, or a table cut by a bad line
    header_line = plain[start - 1][1] if start else ""
    first_line = plain[start][0]
    data_start = 0
    for _ in range(first_line - 1):
        data_start = text.find("\n", data_start) + 1
    if text.find('"', data_start) >= 0:
        return None  # quoted cells: the line-by-line reader's case (a quoted header is read)
    blocks = []
    position = data_start
    width = None
    while position < len(text):
        if position + _BLOCK_CHARS >= len(text):
            stop = len(text)
        else:
            stop = text.rfind("\n", position, position + _BLOCK_CHARS) + 1
            if stop <= position:
                return None  # a line longer than a block: refused line by line
        lines = text[position:stop].splitlines()
        position = stop
        if max(map(len, lines), default=0) > measurement.MAX_LINE_CHARS:
            return None
        if any(map(str.__contains__, lines, itertools.repeat("#"))) or any(
            map(str.__contains__, lines, itertools.repeat("%"))
        ):
            lines = [line for line in lines if _plain(line)]
        if comma:
            lines = [line.replace(",", ".") for line in lines]
        try:
            block = np.loadtxt(
                lines,
                delimiter=None if delimiter == " " else delimiter,
                ndmin=2,
                comments=None,
                encoding=None,
            )
        except ValueError:
            return None
        if block.size == 0:
            continue
        if width is None:
            width = block.shape[1]
        if block.shape[1] != width:
            return None
        blocks.append(block)
    if width is None or width > measurement.MAX_COLUMNS:
        return None
    values = np.concatenate(blocks) if len(blocks) > 1 else blocks[0]
    del blocks
    values[~np.isfinite(values)] = np.nan
    names = [f"column {j + 1}" for j in range(width)]
    if header_line:
        header = [field.strip().strip('"').strip() for field in _split(header_line, delimiter)]
        while header and not header[-1]:
            header.pop()
        if 0 < len(header) <= width:
            names[: len(header)] = [name or names[j] for j, name in enumerate(header)]
    return _Table(names, values, first_line, [])


def _text_table(text: str) -> _Table:
    fast = _fast_table(text)
    if fast is not None:
        return fast
    lines = measurement._split_lines(text)
    numbered = [
        (i + 1, line)
        for i, line in enumerate(lines)
        if line.strip() and line.lstrip()[:1] not in "#%"
    ]
    if not numbered:
        raise ValueError("the file is empty; upload a record with a time column and a value column")
    kept = [line for _, line in numbered]
    delimiter, comma = _choose_delimiter(_sample_lines(kept))
    rows = [_split(line, delimiter) for line in kept]
    data = [len(row) >= 2 and _is_data(row, comma) for row in rows]
    # The table is the longest run of data lines; what comes before it is its header.
    start, length, best = 0, 0, (0, 0)
    for i, is_data in enumerate([*data, False]):
        if is_data:
            length += 1
            continue
        if length > best[1]:
            best = (i - length, length)
        length = 0
    start, length = best
    if length == 0:
        raise ValueError(
            "the file holds no table of numbers: it needs a time column and a value column "
            "separated by commas, semicolons, tabs or spaces"
        )
    # A table cut in two by a bad cell: numbers before its header line, or after its end.
    sides = (
        (range(0, max(start - 1, 0)), start - 1),
        (range(start + length, len(rows)), start + length),
    )
    header = rows[0] if not data[0] else []
    for side, bad in sides:
        if sum(data[i] for i in side) >= _INTERRUPTED_ROWS:
            raise _bad_row(numbered[bad][0], rows[bad], comma, header)
    block = rows[start : start + length]
    # A line wider than the table (a stray delimiter) would shift its cells into other columns.
    usual = max(set(map(len, block)), key=[len(row) for row in block].count)
    header_width = len(rows[start - 1]) if start > 0 else usual
    for i, row in enumerate(block):
        if len(row) > max(usual, header_width):
            raise ValueError(
                f"line {numbered[start + i][0]} has {len(row)} columns but line "
                f"{numbered[start][0]} has {len(block[0])}; fix or delete that line"
            )
    width = max(map(len, block))
    if width > measurement.MAX_COLUMNS:
        raise ValueError(
            f"the table has {width} columns, more than the {measurement.MAX_COLUMNS} read; "
            "export fewer columns"
        )
    values = np.full((length, width), np.nan)
    for i, row in enumerate(block):
        values[i, : len(row)] = [_cell(field, comma) for field in row]
    names = [f"column {j + 1}" for j in range(width)]
    if start > 0:
        header = [field.strip().strip('"').strip() for field in rows[start - 1]]
        while header and not header[-1]:
            header.pop()
        if 0 < len(header) <= width:
            names[: len(header)] = [name or names[j] for j, name in enumerate(header)]
    notes = []
    after = len(rows) - start - length
    if after:
        first_after = numbered[start + length][0]
        notes.append(f"{after} lines after the table (from line {first_after}) were not read")
    return _Table(names, values, numbered[start][0], notes)


def _tokens(name: str) -> list[str]:
    bare = _RUN.sub(" ", name)
    return [token for token in re.split(r"[\s_()\[\],;:/]+", bare.casefold()) if token]


def _is_time(name: str) -> bool:
    if name.strip().casefold().startswith("x_value"):  # LabVIEW's time column
        return True
    tokens = _tokens(name)
    return bool(tokens) and tokens[0] in _TIME_WORDS


def _run_of(name: str) -> str:
    found = _RUN.search(name)
    if found is None:
        return ""
    return (found.group(1) or found.group(2) or "").casefold().replace(" ", "")


def unit_of(name: str) -> str:
    """The unit a column's name gives: in brackets at its end, after " / ", or after "_".

    Parameters
    ----------
    name : str
        A column's name, e.g. ``"Angle (rad) Run #1"``, ``"U_A1 / V"`` or ``"x_mm"``.

    Returns
    -------
    str
        The unit as written (``"rad"``, ``"V"``, ``"mm"``), ``""`` when the name gives none.
    """
    bare = _RUN.sub(" ", name).strip()
    found = _UNIT.search(bare)
    if found:
        return next(group for group in found.groups() if group is not None).strip()
    inside = _BRACKETED.findall(bare)
    if inside:
        return next(group for group in inside[-1] if group).strip()
    if "_" in bare:
        suffix = bare.rsplit("_", 1)[1].strip()
        if suffix.casefold() in _UNIT_WORDS:  # "x_mm", "time_ms"; not "m_1" or "Raw_Data"
            return suffix
    return ""


#: Units a name may give after its last "_" (``x_mm``, ``az_g``, ``time_ms``).
_UNIT_WORDS = {
    "s",
    "ms",
    "us",
    "µs",
    "min",
    "millis",
    "micros",
    "m",
    "cm",
    "mm",
    "um",
    "µm",
    "rad",
    "deg",
    "v",
    "mv",
    "g",
    "n",
    "hz",
    "ms2",
    "mps",
    "mps2",
    "rads",
    "degs",
}

_TIME_FACTORS = {"s": 1.0, "sec": 1.0, "ms": 1e-3, "millis": 1e-3, "µs": 1e-6, "us": 1e-6}


def _time_factor(name: str, t: np.ndarray, notes: list[str]) -> float:
    tokens = _tokens(name)
    unit = unit_of(name).casefold()
    if "millis" in tokens or unit in ("ms", "millis"):
        if "millis" in tokens or unit == "millis":
            notes.append(
                f"the time column {name!r} holds an Arduino's millis(): read as milliseconds, "
                "converted to s"
            )
        return 1e-3
    if "micros" in tokens or unit in ("µs", "us", "micros"):
        return 1e-6
    if unit in _TIME_FACTORS:
        return _TIME_FACTORS[unit]
    if unit == "min":
        return 60.0
    steps = np.diff(t)
    integers = bool(np.all(t == np.round(t))) and t.size > 1
    if integers and steps.size and float(np.median(steps)) >= 1.0:
        notes.append(
            f"the time column {name!r} holds whole numbers a step of "
            f"{float(np.median(steps)):g} apart and names no unit: read as milliseconds "
            "(an Arduino's millis()), converted to s"
        )
        return 1e-3
    return 1.0


def _channels(table: _Table, notes: list[str], label: str = "") -> list[Channel]:
    """Pair each value column with its time column (same run, else the nearest to its left)."""
    names, values = table.names, table.values
    times = [j for j, name in enumerate(names) if _is_time(name)]
    if not times:
        first = values[:, 0]
        finite = first[np.isfinite(first)]
        if finite.size >= 2 and np.all(np.diff(finite) > 0):
            times = [0]
        else:
            raise ValueError(
                "no time column found: name one 'time' or 't' (with its unit, e.g. 'time (s)') "
                "or put the time first"
            )
    found = []
    for j, name in enumerate(names):
        if j in times:
            continue
        run = _run_of(name)
        same = [i for i in times if _run_of(names[i]) == run and run]
        left = [i for i in times if i < j]
        time_index = same[0] if same else (left[-1] if left else times[0])
        t, y = values[:, time_index], values[:, j]
        keep = np.isfinite(t) & np.isfinite(y)
        if np.count_nonzero(keep) < measurement.MIN_SAMPLES:
            continue
        t, y = t[keep], y[keep]
        steps = np.diff(t)
        if not np.all(steps > 0):
            bad = int(np.flatnonzero(~(steps > 0))[0])
            notes.append(
                f"column {name!r} skipped: its time {names[time_index]!r} does not increase "
                f"after {t[bad]:g}"
            )
            continue
        factor = _time_factor(names[time_index], t, notes)
        with np.errstate(all="ignore"):
            t = t * factor
            if not (np.all(np.isfinite(t)) and np.all(np.isfinite(np.diff(t)))):
                continue
        shown = f"{label}: {name}" if label else name
        found.append(Channel(shown, t, y.astype(float), unit_of(name), names[time_index]))
    return found


def _dataset(format_name: str, channels: list[Channel], notes: list[str]) -> Dataset:
    if not channels:
        skipped = next((note for note in notes if "does not increase" in note), None)
        if skipped is not None:
            raise ValueError(
                f"{skipped}; time must increase: sort the rows or choose the time column; if the "
                "file uses decimal commas, separate the columns with semicolons or tabs"
            )
        raise ValueError(
            f"the {format_name} file holds no column of at least {measurement.MIN_SAMPLES} "
            "numbers beside a time column; export the measured columns with their time"
        )
    # One note each: the same millisecond note for every column of a run says nothing more.
    return Dataset(format_name, tuple(channels), tuple(dict.fromkeys(notes)))


def _delimited(text: str) -> Dataset:
    table = _text_table(text)
    notes = list(table.notes)
    lines = text.lstrip("\ufeff")[: 41 * measurement.MAX_LINE_CHARS].splitlines()[:40]
    first = lines[0].strip() if lines else ""
    if any(re.match(r"(?i)^(min|max)\s*=", line.strip()) for line in lines[:40]):
        kind = "CASSY Lab text"
    elif re.fullmatch(r"mass_\w+", first) or first.startswith("mass_"):
        kind = "Tracker table"
    elif any(_RUN.search(name) for name in table.names):
        kind = "PASCO / Graphical Analysis CSV"
    else:
        kind = "delimited text"
    return _dataset(kind, _channels(table, notes), notes)


# --- archives and binary formats ---------------------------------------------------------------


def _zip(raw: bytes) -> Dataset:
    try:
        archive = zipfile.ZipFile(io.BytesIO(raw))
        members = archive.infolist()
    except (zipfile.BadZipFile, OSError, ValueError, EOFError, NotImplementedError):
        raise ValueError("the file is a damaged zip archive; export it again") from None
    names = {member.filename for member in members}
    if "[Content_Types].xml" in names or any(n.startswith("xl/") for n in names):
        return _xlsx(raw)
    if len(members) > MAX_ARCHIVE_FILES:
        raise ValueError(
            f"the zip holds {len(members)} files, more than {MAX_ARCHIVE_FILES}; "
            "upload the phyphox export as it is"
        )
    if sum(member.file_size for member in members) > measurement.MAX_BYTES:
        raise measurement._too_large(None)
    tables = [
        member
        for member in members
        if member.filename.casefold().endswith((".csv", ".txt"))
        and not member.filename.startswith(("meta/", "__MACOSX"))
        and not member.is_dir()
    ]
    tables.sort(key=lambda member: member.filename != "Raw Data.csv")
    if not tables:
        raise ValueError(
            "the zip holds no CSV file; export from phyphox as 'CSV (zip)' or upload the CSV"
        )
    channels: list[Channel] = []
    notes: list[str] = []
    for member in tables:
        try:
            inner = archive.read(member)
        except (zipfile.BadZipFile, OSError, ValueError, EOFError, NotImplementedError):
            raise ValueError(f"{member.filename!r} in the zip is damaged; export again") from None
        if len(inner) > measurement.MAX_BYTES:
            raise measurement._too_large(len(inner))
        label = member.filename.rsplit("/", 1)[-1].removesuffix(".csv").removesuffix(".txt")
        try:
            table = _text_table(measurement._read_text(inner))
            notes += table.notes
            channels += _channels(table, notes, label if len(tables) > 1 else "")
        except ValueError as error:
            notes.append(f"{member.filename!r} in the zip was not read: {error}")
    return _dataset("phyphox zip", channels, notes)


def _rows_table(rows: list[list[object]]) -> _Table:
    """A table from a spreadsheet's rows of cells (numbers, text or None)."""

    def number(cell: object) -> float | None:
        if cell is None:
            return math.nan
        if isinstance(cell, bool):
            return None
        if isinstance(cell, (int, float)):
            return float(cell) if math.isfinite(cell) else math.nan
        return _cell(str(cell), True)

    parsed = [[number(cell) for cell in row] for row in rows]
    data = [
        any(v is not None and not math.isnan(v) for v in row) and all(v is not None for v in row)
        for row in parsed
    ]
    start = next((i for i, flag in enumerate(data) if flag), None)
    if start is None:
        raise ValueError("the sheet holds no table of numbers; put time and values in columns")
    stop = next((i for i in range(start, len(data)) if not data[i]), len(data))
    block = parsed[start:stop]
    width = max(map(len, block))
    if width > measurement.MAX_COLUMNS:
        raise ValueError(f"the sheet has {width} columns, more than {measurement.MAX_COLUMNS}")
    values = np.full((len(block), width), np.nan)
    for i, row in enumerate(block):
        values[i, : len(row)] = row
    names = [f"column {j + 1}" for j in range(width)]
    if start > 0:
        header = ["" if cell is None else str(cell).strip() for cell in rows[start - 1]]
        for j, name in enumerate(header[:width]):
            names[j] = name or names[j]
    return _Table(names, values, start + 1, [])


def _spreadsheet_rows(rows, limit: int) -> list[list[object]]:
    found = []
    for i, row in enumerate(rows):
        if i >= limit:
            raise ValueError(
                f"the sheet has more than {limit:,} rows; crop the record or export CSV"
            )
        found.append(list(row)[: measurement.MAX_COLUMNS + 1])
    return found


def _xlsx(raw: bytes) -> Dataset:
    try:
        import openpyxl
    except ImportError:
        raise ValueError(
            "reading Excel .xlsx needs openpyxl (pip install 'sdofweb[app]'); or export the "
            "sheet as CSV"
        ) from None
    try:
        book = openpyxl.load_workbook(io.BytesIO(raw), read_only=True, data_only=True)
        sheet = book.worksheets[0]
        rows = _spreadsheet_rows(sheet.iter_rows(values_only=True), measurement.MAX_LINES)
    except ValueError:
        raise
    except Exception:  # openpyxl raises many kinds on a damaged file
        raise ValueError("the Excel file could not be read; save it again or export CSV") from None
    table = _rows_table(rows)
    notes: list[str] = []
    return _dataset("Excel .xlsx", _channels(table, notes), notes)


def _xls(raw: bytes) -> Dataset:
    try:
        import xlrd
    except ImportError:
        raise ValueError(
            "reading old Excel .xls needs xlrd (pip install 'sdofweb[app]'); or export the "
            "sheet as CSV"
        ) from None
    try:
        book = xlrd.open_workbook(file_contents=raw, on_demand=True)
        sheet = book.sheet_by_index(0)
        if sheet.nrows > measurement.MAX_LINES:
            raise ValueError(f"the sheet has {sheet.nrows:,} rows; crop it or export CSV")
        rows = [sheet.row_values(i)[: measurement.MAX_COLUMNS + 1] for i in range(sheet.nrows)]
    except ValueError:
        raise
    except Exception:  # xlrd raises many kinds on a damaged file
        raise ValueError("the Excel file could not be read; save it again or export CSV") from None
    rows = [[None if cell == "" else cell for cell in row] for row in rows]
    table = _rows_table(rows)
    notes: list[str] = []
    return _dataset("Excel .xls", _channels(table, notes), notes)


def _wav(raw: bytes) -> Dataset:
    from scipy.io import wavfile

    try:
        rate, samples = wavfile.read(io.BytesIO(raw))
    except Exception:  # scipy raises ValueError, struct.error, EOFError, ... on damaged files
        raise ValueError("the WAV file is damaged or of a kind not read; export it again") from None
    samples = np.asarray(samples)
    if samples.ndim == 1:
        samples = samples[:, None]
    if samples.ndim != 2 or samples.shape[0] < measurement.MIN_SAMPLES or not rate or rate < 0:
        raise ValueError("the WAV file holds too few samples for a record")
    if samples.shape[1] > measurement.MAX_COLUMNS:
        raise ValueError(f"the WAV file has {samples.shape[1]} channels, too many")
    t = np.arange(samples.shape[0]) / float(rate)
    source = f"sample rate {rate} Hz"
    channels = [
        Channel(f"channel {j + 1}", t.copy(), samples[:, j].astype(float), "", source)
        for j in range(samples.shape[1])
    ]
    kind = "counts" if samples.dtype.kind in "iu" else "full-scale units"
    note = f"WAV at {rate} Hz; the values are the sound card's {kind}, without a physical unit"
    return _dataset("WAV", channels, [note])


def _mat(raw: bytes) -> Dataset:
    from scipy.io import loadmat

    try:
        contents = loadmat(io.BytesIO(raw), squeeze_me=True, simplify_cells=True)
    except Exception:  # scipy raises many kinds on a damaged file
        raise ValueError(
            "the .mat file could not be read; save it in MATLAB with save(name, '-v7')"
        ) from None
    vectors: dict[str, np.ndarray] = {}
    rates: dict[str, float] = {}
    _walk(contents, "", vectors, rates, depth=0)
    notes: list[str] = []
    by_length: dict[int, str] = {}
    for name, vector in vectors.items():
        if _is_time(name.rsplit(".", 1)[-1]) and np.all(np.diff(vector) > 0):
            by_length.setdefault(vector.size, name)
    rate = next(iter(rates.values()), None)
    channels = []
    for name, vector in vectors.items():
        if name in by_length.values():
            continue
        if vector.size in by_length:
            time_name = by_length[vector.size]
            leaf = time_name.rsplit(".", 1)[-1]
            t = vectors[time_name] * _time_factor(leaf, vectors[time_name], notes)
        elif rate is not None:
            time_name = f"sample rate {rate:g} Hz"
            t = np.arange(vector.size) / rate
        else:
            continue
        keep = np.isfinite(vector) & np.isfinite(t)
        if np.count_nonzero(keep) >= measurement.MIN_SAMPLES:
            channels.append(Channel(name, t[keep], vector[keep], unit_of(name), time_name))
    if not channels and vectors:
        raise ValueError(
            "the .mat file has no time: save a vector named t or time beside the data, "
            "or a sample rate named fs"
        )
    return _dataset("MATLAB .mat", channels[: measurement.MAX_COLUMNS], notes)


_RATE_NAMES = {"fs", "samplerate", "sample_rate", "samplingrate", "rate", "srate", "sr"}


def _walk(
    item: object, name: str, vectors: dict[str, np.ndarray], rates: dict[str, float], depth: int
) -> None:
    """Collect the numeric vectors (columns of matrices too) and sample rates of a .mat's
    variables and structs (as dicts), by dotted names."""
    if depth > 6 or len(vectors) > measurement.MAX_COLUMNS:
        return
    if isinstance(item, dict):
        for key, value in item.items():
            if isinstance(key, str) and not key.startswith("__"):
                _walk(value, f"{name}.{key}" if name else key, vectors, rates, depth + 1)
        return
    if isinstance(item, (int, float)) and not isinstance(item, bool):
        item = np.asarray(item)
    if not isinstance(item, np.ndarray) or item.dtype.kind not in "iuf":
        return
    if item.ndim == 0:
        value = float(item)
        leaf = name.rsplit(".", 1)[-1].casefold()
        if leaf in _RATE_NAMES and math.isfinite(value) and value > 0:
            rates[name] = value
        elif leaf == "dt" and math.isfinite(value) and value > 0:
            rates[name] = 1.0 / value
        return
    array = item.astype(float)
    if array.ndim == 1 and array.size >= measurement.MIN_SAMPLES:
        vectors[name] = array
    elif array.ndim == 2 and min(array.shape) <= measurement.MAX_COLUMNS:
        columns = array if array.shape[0] >= array.shape[1] else array.T
        if columns.shape[0] < measurement.MIN_SAMPLES:
            return
        first = columns[:, 0]
        if columns.shape[1] > 1 and np.all(np.diff(first) > 0):
            vectors[f"{name}.t"] = first
            start = 1
        else:
            start = 0
        for j in range(start, columns.shape[1]):
            vectors[f"{name}[:, {j + 1}]"] = columns[:, j]


def _xml_text(text: str):
    import xml.etree.ElementTree as ElementTree

    if "<!DOCTYPE" in text or "<!ENTITY" in text:
        raise ValueError("the XML file declares entities, which are not read; export it again")
    try:
        return ElementTree.fromstring(text)
    except ElementTree.ParseError:
        raise ValueError("the XML file is damaged; save it again from Logger Pro") from None


def _cmbl(text: str) -> Dataset:
    root = _xml_text(text)
    notes: list[str] = []
    channels: list[Channel] = []
    sets = root.iter("DataSet")
    for number, data_set in enumerate(sets, 1):
        set_name = (data_set.findtext("DataSetName") or f"Run {number}").strip()
        columns = []
        for column in data_set.iter("DataColumn"):
            name = (column.findtext("DataObjectName") or "").strip()
            units = (column.findtext("ColumnUnits") or "").strip()
            cells = (column.findtext("ColumnCells") or "").split()
            values = np.array(
                [math.nan if (v := _cell(cell, False)) is None else v for cell in cells]
            )
            columns.append((name, units, values))
        times = [c for c in columns if _is_time(c[0])]
        if not times:
            continue
        time_name, time_units, t_all = times[0]
        factor = _TIME_FACTORS.get(time_units.casefold(), 1.0)
        for name, units, values in columns:
            if _is_time(name):
                continue
            count = min(values.size, t_all.size)
            t, y = t_all[:count] * factor, values[:count]
            keep = np.isfinite(t) & np.isfinite(y)
            t, y = t[keep], y[keep]
            if t.size < measurement.MIN_SAMPLES or not np.all(np.diff(t) > 0):
                continue
            shown = f"{name} ({units}) {set_name}" if units else f"{name} {set_name}"
            channels.append(Channel(shown, t, y, units, f"{time_name} {set_name}"))
    return _dataset("Vernier .cmbl", channels, notes)


def _lvm(text: str) -> Dataset:
    lines = measurement._split_lines(text)
    ends = [i for i, line in enumerate(lines) if line.strip().startswith("***End_of_Header***")]
    if not ends:
        raise ValueError("the .lvm file has no ***End_of_Header*** line; export it again")
    header = {}
    for line in lines[: ends[-1]]:
        fields = line.split("\t")
        if len(fields) >= 2:
            header[fields[0].strip()] = [field.strip() for field in fields[1:]]
    comma = header.get("Decimal_Separator", ["."])[0] == ","
    body = lines[ends[-1] + 1 :]
    names_index = next((i for i, line in enumerate(body) if line.startswith("X_Value")), None)
    if names_index is None:
        raise ValueError("the .lvm file has no X_Value line naming its columns; export it again")
    names = [name.strip() for name in body[names_index].split("\t")]
    rows = [line.split("\t") for line in body[names_index + 1 :] if line.strip()]
    width = len(names)
    if width > measurement.MAX_COLUMNS + 1:
        raise ValueError(f"the .lvm file has {width} columns, more than {measurement.MAX_COLUMNS}")
    values = np.full((len(rows), width), np.nan)
    for i, row in enumerate(rows):
        cells = [_cell(field, comma) for field in row[:width]]
        values[i, : len(cells)] = [math.nan if cell is None else cell for cell in cells]
    notes: list[str] = []
    if names and names[-1].casefold() == "comment":
        names, values = names[:-1], values[:, :-1]
    if values.shape[0] and np.all(np.isnan(values[:, 0])):
        try:
            start = float(header.get("X0", ["0"])[0].replace(",", "."))
            step = float(header.get("Delta_X", ["nan"])[0].replace(",", "."))
        except ValueError:
            start, step = math.nan, math.nan
        if not (math.isfinite(start) and math.isfinite(step) and step > 0):
            raise ValueError("the .lvm file has no times and no Delta_X; export with X values")
        values[:, 0] = start + step * np.arange(values.shape[0])
        notes.append(f"times from the header's X0 = {start:g} s and Delta_X = {step:g} s")
    names[0] = "X_Value (s)"
    table = _Table(names, values, names_index + ends[-1] + 2, [])
    channels = _channels(table, notes)
    # The header gives each channel's unit (Y_Unit_Label, one per value column, in order).
    labels = [label for label in header.get("Y_Unit_Label", []) if label]
    value_names = [name for name in names if not _is_time(name)]
    units = dict(zip(value_names, labels, strict=False))  # a label may be missing
    channels = [
        Channel(
            channel.name,
            channel.t,
            channel.y,
            _LVM_UNITS.get(units[channel.name], units[channel.name])
            if channel.name in units
            else channel.unit,
            channel.time_name,
        )
        for channel in channels
    ]
    return _dataset("LabVIEW .lvm", channels, notes)


#: LabVIEW's Y_Unit_Label words for the units read by symbol.
_LVM_UNITS = {"Volts": "V", "Newtons": "N", "Meters": "m", "Radians": "rad", "Degrees": "°"}
