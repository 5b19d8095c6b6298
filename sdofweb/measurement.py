"""Measured records from CSV text: parse, check and convert to SI units, with one-line messages.

A lab file is read without pandas, entirely in memory (nothing is written to disk):

* text or bytes (UTF-8 with or without BOM, UTF-16 with BOM, else Latin-1), or a binary file
  object, at most :data:`MAX_BYTES`; the size is checked before anything is decoded or parsed,
  and a file object is read no further than one byte past the cap;
* the work is bounded before the text is split: at most :data:`MAX_LINES` lines (counted in C
  before splitting), each at most :data:`MAX_LINE_CHARS` characters, and at most
  :data:`MAX_COLUMNS` columns, so a hostile file costs no more than a valid one of the same size;
* blank lines and lines starting with ``#`` or ``%`` are skipped; leading lines without a single
  number are a header, whose last line names the columns when it has one name per column;
* the delimiter is found from the data: tab, semicolon, comma or runs of spaces. With a tab,
  semicolon or space delimiter a comma inside a number is a decimal comma ("1,5;2,25");
* the numbers are converted by :func:`numpy.loadtxt` (its C reader, about 0.1 s for 200,000
  rows), in blocks of :data:`_BLOCK_ROWS` lines; only a block numpy refuses is read again field
  by field, to name the line and column to fix;
* columns are chosen by index (0-based) or header name; time in s or ms, the value in the units
  of :data:`QUANTITY_UNITS`, converted to SI (m, m/s, m/s²; 1 g = 9.80665 m/s²).

Uneven sampling is the normal case for a phone's accelerometer. When the time steps spread by
more than :data:`UNEVEN_TOLERANCE` of their median, the record is resampled onto a uniform grid at
the median step by linear interpolation and :attr:`Record.notes` says so; a gap wider than
:data:`MAX_GAP_STEPS` median steps is rejected instead, since interpolation would invent the
missing motion. Every problem raises ``ValueError`` with one line saying what to fix; line and
column numbers in messages count from 1, as an editor or spreadsheet shows them.
"""

from __future__ import annotations

import csv
import itertools
import math
import operator
import re
from dataclasses import dataclass

import numpy as np

from sdofweb.elements import STANDARD_GRAVITY

__all__ = [
    "MAX_BYTES",
    "MAX_COLUMNS",
    "MAX_GAP_STEPS",
    "MAX_LINES",
    "MAX_LINE_CHARS",
    "MIN_SAMPLES",
    "QUANTITY_UNITS",
    "SI_UNITS",
    "TIME_UNITS",
    "UNEVEN_TOLERANCE",
    "Record",
    "TableLayout",
    "read_record",
    "suggested_read_options",
    "table_layout",
]

#: The largest file accepted, in bytes (characters for text): 20 MB, about a million rows.
MAX_BYTES = 20_000_000

#: The most lines a file may have (data, header, comments and blank lines): a million samples.
MAX_LINES = 1_000_000

#: The longest line accepted, in characters: a time and a few dozen values fit in a few hundred.
MAX_LINE_CHARS = 10_000

#: The most columns a file may have (a phone or a data logger writes a handful).
MAX_COLUMNS = 100

#: The fewest samples a record may have.
MIN_SAMPLES = 8

#: Time steps spreading by more than this fraction of the median step count as uneven sampling.
UNEVEN_TOLERANCE = 0.01

#: A time step longer than this many median steps is a gap, which is rejected, not interpolated.
MAX_GAP_STEPS = 5.0

#: Time units and their factors to seconds.
TIME_UNITS = {"s": 1.0, "ms": 1e-3}

#: For each measured quantity, its units and their factors to SI.
QUANTITY_UNITS = {
    "displacement": {"m": 1.0, "mm": 1e-3, "µm": 1e-6},
    "velocity": {"m/s": 1.0, "mm/s": 1e-3},
    "acceleration": {"m/s²": 1.0, "g": STANDARD_GRAVITY},
}

#: The SI unit each quantity is returned in.
SI_UNITS = {"displacement": "m", "velocity": "m/s", "acceleration": "m/s²"}

_UNIT_ALIASES = {"um": "µm", "μm": "µm", "m/s^2": "m/s²", "m/s2": "m/s²"}
#: First characters of a comment line; a blank line is skipped too ("" is in every string).
_SKIPPED_STARTS = "#%"
_DELIMITER_NAMES = {"\t": "tab", ";": "semicolon", ",": "comma", " ": "spaces"}
_SAMPLE_LINES = 50
#: What :meth:`str.splitlines` splits at.
_LINE_BREAKS = "\n\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"
#: Rows handed to numpy's reader at a time: a refused block is re-read in Python to name the line.
_BLOCK_ROWS = 65_536
_MISSING = ("", "na", "n/a", "-")


@dataclass(frozen=True)
class TableLayout:
    """How a CSV text is laid out, for choosing columns before reading a record.

    Attributes
    ----------
    names : tuple of str
        One name per column: the header's, or "column 1", "column 2", ... without a header.
    has_header : bool
        Whether the names come from a header line.
    delimiter : str
        ``"\\t"``, ``";"``, ``","`` or ``" "`` (any run of spaces or tabs).
    decimal_comma : bool
        Whether a comma inside a number is read as a decimal point.
    n_rows : int
        Number of data rows.
    """

    names: tuple[str, ...]
    has_header: bool
    delimiter: str
    decimal_comma: bool
    n_rows: int

    def describe(self) -> str:
        """One line for the page.

        Returns
        -------
        str
            E.g. ``"1200 rows, 4 columns, semicolon-delimited, no header"``.
        """
        parts = [f"{self.n_rows} rows", f"{len(self.names)} columns"]
        parts.append(f"{_DELIMITER_NAMES[self.delimiter]}-delimited")
        if self.decimal_comma:
            parts.append("decimal commas")
        parts.append("with a header" if self.has_header else "no header")
        return ", ".join(parts)


@dataclass(frozen=True)
class Record:
    """A measured record on a uniform time grid, in SI units.

    Attributes
    ----------
    t : numpy.ndarray
        Times in s, uniformly spaced (to :data:`UNEVEN_TOLERANCE` of the step), increasing.
    y : numpy.ndarray
        The measured quantity in SI units (see ``unit``), shaped like ``t``.
    quantity : str
        ``"displacement"``, ``"velocity"`` or ``"acceleration"``.
    unit : str
        The SI unit of ``y``: ``"m"``, ``"m/s"`` or ``"m/s²"``.
    time_name, value_name : str
        The names of the columns read.
    notes : tuple of str
        What was done to the data beyond unit conversion (e.g. resampling), one sentence each.
    """

    t: np.ndarray
    y: np.ndarray
    quantity: str
    unit: str
    time_name: str
    value_name: str
    notes: tuple[str, ...]

    def __post_init__(self) -> None:
        self.t.flags.writeable = False
        self.y.flags.writeable = False

    @property
    def dt(self) -> float:
        """Mean sampling step in s."""
        return float((self.t[-1] - self.t[0]) / (self.t.size - 1))

    @property
    def sample_rate(self) -> float:
        """Samples per second, in Hz."""
        return 1.0 / self.dt

    @property
    def resampled(self) -> bool:
        """Whether uneven sampling was interpolated onto a uniform grid."""
        return any(note.startswith("uneven sampling") for note in self.notes)


@dataclass(frozen=True)
class _Table:
    layout: TableLayout
    lines: list[str]  # the data lines, as in the file
    line_numbers: np.ndarray  # their line numbers in the file, counted from 1
    quoted: bool  # whether any data line holds a double quote


def _size_text(size: int) -> str:
    return f"{size / 1e6:.1f} MB"


def _too_large(size: int | None) -> ValueError:
    actual = f" is {_size_text(size)}," if size is not None else " is"
    return ValueError(
        f"the file{actual} over the {_size_text(MAX_BYTES)} limit; crop the record or record at a "
        "lower sample rate"
    )


def _read_text(data: object) -> str:
    """Decode ``data`` after checking its size, or raise ValueError."""
    if isinstance(data, str):
        if len(data) > MAX_BYTES:
            raise _too_large(len(data))
        text = data
    else:
        if isinstance(data, (bytes, bytearray, memoryview)):
            size = memoryview(data).nbytes
            if size > MAX_BYTES:
                raise _too_large(size)
            raw = bytes(data)
        elif callable(reader := getattr(data, "read", None)):
            declared = getattr(data, "size", None)
            if isinstance(declared, int) and declared > MAX_BYTES:
                raise _too_large(declared)
            try:
                raw = reader(MAX_BYTES + 1)
            except (OSError, ValueError) as error:
                raise ValueError(f"the file could not be read ({error}); upload it again") from None
            if isinstance(raw, str):
                raw = raw.encode("utf-8", errors="replace")
            if not isinstance(raw, bytes):
                raise ValueError("the file object must return bytes; pass the file's bytes instead")
            if len(raw) > MAX_BYTES:
                raise _too_large(None)
        else:
            raise ValueError(f"data must be CSV text or bytes, got {type(data).__name__}")
        text = _decode(raw)
    if "\x00" in text:
        raise ValueError("the file is binary (it contains NUL bytes), not text; export it as CSV")
    return text


def _decode(raw: bytes) -> str:
    if raw.startswith((b"\xff\xfe", b"\xfe\xff")):
        try:
            return raw.decode("utf-16")
        except UnicodeDecodeError:
            raise ValueError("the file's UTF-16 text is damaged; export it again as CSV") from None
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        return raw.decode("latin-1")


def _number(field: str, decimal_comma: bool) -> float | None:
    text = field.strip().strip('"').strip()
    if decimal_comma:
        text = text.replace(",", ".")
    try:
        return float(text)
    except ValueError:
        return None


def _fields(line: str, delimiter: str) -> list[str]:
    """One line's fields as the table reads them; a trailing delimiter adds no field."""
    if delimiter == " ":
        return line.split()
    fields = next(csv.reader([line], delimiter=delimiter), [])
    while fields and not fields[-1].strip():  # a trailing delimiter, as some exports write
        fields.pop()
    return fields


def _choose_delimiter(sample: list[str]) -> tuple[str, bool]:
    """The delimiter that splits ``sample`` into consistent columns, and whether a comma may be a
    decimal comma with it."""
    fallback = None
    for delimiter in ("\t", ";", ",", " "):
        if delimiter != " " and not any(delimiter in line for line in sample):
            continue
        comma_decimal = delimiter != ","
        rows = [_fields(line, delimiter) for line in sample]
        widths = {len(row) for row in rows}
        if len(widths) == 1 and widths.pop() >= 2:
            if all(_number(field, comma_decimal) is not None for row in rows for field in row):
                return delimiter, comma_decimal
            fallback = fallback or (delimiter, comma_decimal)
    if fallback is not None:
        return fallback
    for delimiter in ("\t", ";", ","):  # ragged rows: split by what is there, report the line
        if any(delimiter in line for line in sample):
            return delimiter, delimiter != ","
    return " ", True


def _check_line_count(text: str) -> None:
    """Refuse a text of more than :data:`MAX_LINES` lines (counted in C, nothing split)."""
    breaks = sum(text.count(mark) for mark in _LINE_BREAKS) - text.count("\r\n")
    count = breaks + (not text.endswith(tuple(_LINE_BREAKS)))
    if count > MAX_LINES:
        raise ValueError(
            f"the file has {count:,} lines, over the {MAX_LINES:,} limit; crop the record or "
            "record at a lower sample rate"
        )


def _split_lines(text: str) -> list[str]:
    """The text's lines, after checking in C that there are not too many or too long ones."""
    _check_line_count(text)
    lines = text.splitlines()
    if max(map(len, lines), default=0) > MAX_LINE_CHARS:
        number, line = next((i, x) for i, x in enumerate(lines, 1) if len(x) > MAX_LINE_CHARS)
        raise ValueError(
            f"line {number} is {len(line):,} characters long, over the {MAX_LINE_CHARS:,} limit; "
            "export the record with one sample (a time and its values) per line"
        )
    return lines


def _any_holds(lines: list[str], mark: str) -> bool:
    """Whether any line holds ``mark`` (a loop in C: no Python call per line)."""
    return any(map(operator.contains, lines, itertools.repeat(mark)))


def _check_quotes(lines: list[str], line_numbers: np.ndarray) -> None:
    odd = np.fromiter(map(str.count, lines, itertools.repeat('"')), np.intp, len(lines)) % 2
    if odd.any():
        number = line_numbers[int(np.argmax(odd))]
        raise ValueError(f'line {number} has an unmatched quote ("); fix or delete that line')


def _check_widths(lines: list[str], line_numbers: np.ndarray, delimiter: str, width: int) -> None:
    """Every line has ``width`` fields, or the first that does not is named."""
    if delimiter == " ":
        counted = np.fromiter(map(len, map(str.split, lines)), np.intp, len(lines))
    else:  # quoted fields may hold the delimiter: the lines counted otherwise are split below
        counted = np.fromiter(map(str.count, lines, itertools.repeat(delimiter)), np.intp) + 1
    for i in np.flatnonzero(counted != width):
        found = len(_fields(lines[i], delimiter))
        if found != width:
            raise ValueError(
                f"line {line_numbers[i]} has {found} columns but line {line_numbers[0]} has "
                f"{width}; fix or delete that line"
            )


def _parse_table(data: object) -> _Table:
    text = _read_text(data)
    lines = _split_lines(text)
    numbers = np.arange(1, len(lines) + 1)
    # Most files have no comment or blank line, which two loops in C show (20 ms for a million).
    if any(mark in text for mark in _SKIPPED_STARTS) or not all(map(str.strip, lines)):
        kept = [line.lstrip()[:1] not in _SKIPPED_STARTS for line in lines]
        numbers = numbers[kept]
        lines = list(itertools.compress(lines, kept))
    if not lines:
        raise ValueError("the file is empty; upload a CSV with a time column and a value column")
    delimiter, comma_decimal = _choose_delimiter(lines[-_SAMPLE_LINES:])
    first = next(
        (
            i
            for i, line in enumerate(lines)
            if any(_number(f, comma_decimal) is not None for f in _fields(line, delimiter))
        ),
        None,
    )
    if first is None:
        raise ValueError(
            "the file holds no numbers; upload the measured columns, not just a header"
        )
    data_lines, data_numbers = lines[first:], numbers[first:]
    width = len(_fields(data_lines[0], delimiter))
    if width < 2:
        raise ValueError(
            "the file has one column; it needs a time column and a value column separated by "
            "commas, semicolons, tabs or spaces"
        )
    if width > MAX_COLUMNS:
        raise ValueError(
            f"line {data_numbers[0]} has {width} columns, more than the {MAX_COLUMNS} read; "
            "export the time column and the measured column only"
        )
    quoted = _any_holds(data_lines, '"')
    if quoted:
        _check_quotes(data_lines, data_numbers)
    _check_widths(data_lines, data_numbers, delimiter, width)
    header = _fields(lines[first - 1], delimiter) if first > 0 else []
    has_header = len(header) == width
    if has_header:
        names = tuple(
            name.strip().strip('"').strip() or f"column {i + 1}" for i, name in enumerate(header)
        )
    else:
        names = tuple(f"column {i + 1}" for i in range(width))
    layout = TableLayout(
        names=names,
        has_header=has_header,
        delimiter=delimiter,
        decimal_comma=comma_decimal and _any_holds(data_lines, ","),
        n_rows=len(data_lines),
    )
    return _Table(layout=layout, lines=data_lines, line_numbers=data_numbers, quoted=quoted)


def table_layout(data: str | bytes) -> TableLayout:
    """How a CSV text is laid out: its column names, delimiter and number of rows.

    Parameters
    ----------
    data : str, bytes or binary file object
        The file's contents (an upload's bytes or pasted text), at most :data:`MAX_BYTES`.

    Returns
    -------
    TableLayout
        The column names to offer for the time and value columns.

    Raises
    ------
    ValueError
        With one line saying what to fix: too large, too many lines, a line too long, empty,
        binary, no numbers, one column or too many, an unmatched quote, or a line with a
        different number of columns.
    """
    return _parse_table(data).layout


_TIME_WORDS = ("t", "time", "timestamp", "zeit", "temps")
_QUANTITY_WORDS = {"acc": "acceleration", "vel": "velocity", "disp": "displacement"}


def _name_tokens(name: str) -> list[str]:
    return [token for token in re.split(r"[\s_()\[\],;:]+", name.casefold()) if token]


def suggested_read_options(layout: TableLayout) -> dict[str, int | str]:
    """Columns, quantity and units guessed from the column names, as a page's first choice.

    The time column is the first named "t" or "time" (in ms when its name has the token "ms"),
    else column 0; the value column is the first other column. Its quantity and unit come from a
    unit token in its name ("mm", "mm/s", "g", "m/s^2", ...), else from a word starting with
    "acc", "vel" or "disp"; a displacement in m when the name says nothing.

    Parameters
    ----------
    layout : TableLayout
        From :func:`table_layout`.

    Returns
    -------
    dict
        Keyword arguments for :func:`read_record`: ``time_column`` and ``value_column`` (0-based
        indices), ``quantity``, ``time_unit`` and ``value_unit``.
    """
    tokens = [_name_tokens(name) for name in layout.names]
    time_index = next((i for i, words in enumerate(tokens) if words and words[0] in _TIME_WORDS), 0)
    value_index = 1 if time_index == 0 else 0
    words = [_UNIT_ALIASES.get(word, word) for word in tokens[value_index]]
    quantity, unit = "displacement", "m"
    by_unit = {u: q for q, units in QUANTITY_UNITS.items() for u in units}
    by_word = (
        q for word in words for prefix, q in _QUANTITY_WORDS.items() if word.startswith(prefix)
    )
    if any(word in by_unit for word in words):
        unit = next(word for word in words if word in by_unit)
        quantity = by_unit[unit]
    elif (found := next(by_word, None)) is not None:
        quantity, unit = found, SI_UNITS[found]
    return {
        "time_column": time_index,
        "value_column": value_index,
        "quantity": quantity,
        "time_unit": "ms" if "ms" in tokens[time_index] else "s",
        "value_unit": unit,
    }


def _column_index(layout: TableLayout, column: object, role: str) -> int:
    names = layout.names
    if isinstance(column, (int, np.integer)) and not isinstance(column, bool):
        if 0 <= column < len(names):
            return int(column)
        raise ValueError(
            f"{role} {column} is out of range; the file has columns 0 to {len(names) - 1}"
        )
    if isinstance(column, str):
        for candidates in (names, [name.casefold() for name in names]):
            key = column.strip() if candidates is names else column.strip().casefold()
            if key in candidates:
                return candidates.index(key)
        raise ValueError(f"{role} {column!r} is not a column; choose one of: {', '.join(names)}")
    raise ValueError(f"{role} must be a column index or a header name, got {type(column).__name__}")


def _unit(unit: str, table: dict[str, float], role: str) -> float:
    key = _UNIT_ALIASES.get(unit, unit) if isinstance(unit, str) else unit
    if key not in table:
        raise ValueError(f"{role} must be one of {', '.join(table)}; got {unit!r}")
    return table[key]


def _field_error(table: _Table, row: int, index: int, role: str) -> ValueError:
    """The message for the field at data row ``row``, column ``index``: not a finite number."""
    fields = _fields(table.lines[row], table.layout.delimiter)
    field = fields[index] if index < len(fields) else ""
    value = _number(field, table.layout.decimal_comma)
    field = field.strip()
    where = f"line {table.line_numbers[row]}, column {index + 1} ({table.layout.names[index]})"
    if value is not None or field.casefold() in _MISSING:
        shown = repr(field) if field else "empty"
        return ValueError(
            f"{where} is {shown}, a missing {role} value; fill it in or delete the row"
        )
    return ValueError(f"{where}: {field!r} is not a number; fix or delete that row")


def _columns_in_python(
    table: _Table, rows: range, indices: tuple[int, ...], roles: tuple[str, ...]
) -> np.ndarray:
    """The columns of a block numpy refused, field by field: raises naming the first bad field."""
    values = np.empty((len(rows), len(indices)))
    for i, row in enumerate(rows):
        fields = _fields(table.lines[row], table.layout.delimiter)
        for j, (index, role) in enumerate(zip(indices, roles, strict=True)):
            # A row cut short (a shorter run beside a longer one) holds no field here.
            value = (
                _number(fields[index], table.layout.decimal_comma) if index < len(fields) else None
            )
            if value is None:
                raise _field_error(table, row, index, role)
            values[i, j] = value
    return values


def _columns(table: _Table, indices: tuple[int, ...], roles: tuple[str, ...]) -> np.ndarray:
    """The chosen columns as floats, one column each, read by numpy's C reader."""
    layout = table.layout
    values = np.empty((layout.n_rows, len(indices)))
    for start in range(0, layout.n_rows, _BLOCK_ROWS):
        rows = range(start, min(start + _BLOCK_ROWS, layout.n_rows))
        block = table.lines[rows.start : rows.stop]
        if layout.decimal_comma:
            block = "\n".join(block).replace(",", ".").split("\n")
        try:
            values[rows.start : rows.stop] = np.loadtxt(
                block,
                delimiter=None if layout.delimiter == " " else layout.delimiter,
                usecols=indices,
                quotechar='"' if table.quoted else None,
                comments=None,
                ndmin=2,
            )
        except ValueError:
            values[rows.start : rows.stop] = _columns_in_python(table, rows, indices, roles)
    for j, (index, role) in enumerate(zip(indices, roles, strict=True)):
        bad = np.flatnonzero(~np.isfinite(values[:, j]))
        if bad.size:
            raise _field_error(table, int(bad[0]), index, role)
    return values


def _check_time(table: _Table, t: np.ndarray, unit: str) -> None:
    steps = np.diff(t)
    bad = np.flatnonzero(~(steps > 0.0))
    if bad.size:
        i = int(bad[0])
        lines = table.line_numbers
        verb = "repeats" if steps[i] == 0.0 else "goes back"
        hint = "sort the rows or choose the time column"
        if table.layout.delimiter == ",":
            hint += "; if the file uses decimal commas, separate its columns with ';' or tabs"
        raise ValueError(
            f"time {verb} at line {lines[i + 1]} (t = {t[i + 1]:g} {unit} after {t[i]:g} {unit} "
            f"at line {lines[i]}); time must increase: {hint}"
        )


def _uniform(table: _Table, t: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, str]:
    """Put (t, y) on a uniform grid; return them and a note ("" when already uniform)."""
    steps = np.diff(t)
    step = float(np.median(steps))
    if np.max(np.abs(steps - step)) <= UNEVEN_TOLERANCE * step:
        return t, y, ""
    widest = int(np.argmax(steps))
    if steps[widest] > MAX_GAP_STEPS * step:
        lines = table.line_numbers
        raise ValueError(
            f"the record has a gap of {steps[widest]:g} s between lines {lines[widest]} and "
            f"{lines[widest + 1]} ({steps[widest] / step:.0f} sampling steps); crop the record "
            "to one side of the gap or record again"
        )
    count = math.floor((t[-1] - t[0]) / step * (1.0 + 1e-12)) + 1
    grid = t[0] + step * np.arange(count)
    note = (
        f"uneven sampling (steps from {steps.min() * 1e3:.4g} to {steps.max() * 1e3:.4g} ms): "
        f"resampled to a uniform {step * 1e3:.4g} ms step by linear interpolation"
    )
    return grid, np.interp(grid, t, y), note


def read_record(
    data: str | bytes,
    *,
    time_column: int | str = 0,
    value_column: int | str = 1,
    quantity: str = "displacement",
    time_unit: str = "s",
    value_unit: str | None = None,
) -> Record:
    """Read a measured free decay (time and one measured quantity) from CSV text.

    Parameters
    ----------
    data : str, bytes or binary file object
        The file's contents (an upload's bytes or pasted columns), at most :data:`MAX_BYTES`.
    time_column, value_column : int or str
        Column index counted from 0, or header name (exact, else ignoring case).
    quantity : str
        ``"displacement"``, ``"velocity"`` or ``"acceleration"``.
    time_unit : str
        ``"s"`` or ``"ms"``.
    value_unit : str, optional
        A unit of ``quantity`` from :data:`QUANTITY_UNITS` (``"um"`` and ``"m/s^2"`` are accepted
        too); the SI unit when omitted.

    Returns
    -------
    Record
        Times in s and values in SI units on a uniform grid; ``notes`` says if it was resampled.

    Raises
    ------
    ValueError
        With one line saying what to fix: any of :func:`table_layout`'s, text in a number or a
        missing value (naming its line and column), time not increasing, a gap in the sampling,
        fewer than :data:`MIN_SAMPLES` samples, an unknown column, quantity or unit. Whether the
        record holds enough cycles is for :func:`sdofweb.identification.identify_free_decay`.
    """
    if quantity not in QUANTITY_UNITS:
        raise ValueError(f"quantity must be one of {', '.join(QUANTITY_UNITS)}; got {quantity!r}")
    units = QUANTITY_UNITS[quantity]
    time_factor = _unit(time_unit, TIME_UNITS, "time_unit")
    value_factor = 1.0 if value_unit is None else _unit(value_unit, units, "value_unit")
    table = _parse_table(data)
    time_index = _column_index(table.layout, time_column, "time_column")
    value_index = _column_index(table.layout, value_column, "value_column")
    if time_index == value_index:
        raise ValueError("time_column and value_column are the same column; choose two different")
    t, y = _columns(table, (time_index, value_index), ("time", quantity)).T
    n = table.layout.n_rows
    if n < MIN_SAMPLES:
        raise ValueError(
            f"the record has only {n} samples; a free decay needs at least {MIN_SAMPLES} "
            "and two full cycles"
        )
    # Lab files can hold values near the float64 limits: check for overflow, do not warn.
    with np.errstate(all="ignore"):
        _check_time(table, t, time_unit)
        t = t * time_factor
        y = y * value_factor
        if not (np.all(np.isfinite(np.diff(t))) and np.all(np.isfinite(y))):
            raise ValueError("the values are too large for float64; check the columns and units")
        t, y, note = _uniform(table, t, y)
    names = table.layout.names
    return Record(
        t=t,
        y=y,
        quantity=quantity,
        unit=SI_UNITS[quantity],
        time_name=names[time_index],
        value_name=names[value_index],
        notes=(note,) if note else (),
    )
