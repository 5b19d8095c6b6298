"""Reading measured records: every layout a lab produces, and every bad file with its message."""

from __future__ import annotations

import io
import sys
import time
import tracemalloc

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from sdofweb.measurement import (
    MAX_BYTES,
    MAX_COLUMNS,
    MAX_LINE_CHARS,
    MAX_LINES,
    read_record,
    table_layout,
)

T = np.arange(40) * 0.01  # s
Y = np.cos(2 * np.pi * 10 * T) * np.exp(-T)  # four cycles, decaying


def _csv(delimiter=",", header="t,x", decimal_comma=False, t=T, y=Y, newline="\n"):
    lines = [header] if header else []
    for a, b in zip(t, y, strict=True):
        row = f"{a:.6g}{delimiter}{b:.6g}"
        lines.append(row.replace(".", ",") if decimal_comma else row)
    return newline.join(lines) + newline


# Layouts that must be read ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "delimiter", "decimal_comma", "has_header"),
    [
        (_csv(","), ",", False, True),
        (_csv(";", "t;x", decimal_comma=True), ";", True, True),
        (_csv("\t", "t\tx"), "\t", False, True),
        (_csv("\t", "t\tx", decimal_comma=True), "\t", True, True),
        (_csv("   ", None), " ", False, False),
        (_csv(" ", None, decimal_comma=True), " ", True, False),
        (_csv(",", newline="\r\n"), ",", False, True),
        (_csv(";", None, decimal_comma=True).replace("\n", ";\n"), ";", True, False),
    ],
)
def test_layouts_are_detected_and_read(text, delimiter, decimal_comma, has_header):
    layout = table_layout(text)
    assert (layout.delimiter, layout.decimal_comma, layout.has_header) == (
        delimiter,
        decimal_comma,
        has_header,
    )
    assert layout.n_rows == T.size
    record = read_record(text)
    np.testing.assert_allclose(record.t, T, atol=1e-9)
    np.testing.assert_allclose(record.y, Y, atol=1e-6)
    assert record.notes == ()


def test_decimal_commas_with_semicolons():
    record = read_record("1,5;2,25\n" * 0 + _csv(";", "time;x", decimal_comma=True))
    assert record.time_name == "time"
    layout = table_layout("1,5;2,25\n2,5;3,75\n")
    assert layout.names == ("column 1", "column 2")
    assert layout.describe() == (
        "2 rows, 2 columns, semicolon-delimited, decimal commas, no header"
    )


def test_decimal_points_with_tabs_or_spaces_are_not_called_decimal_commas():
    # Issue 18: a tab-separated file with decimal points was described as "decimal commas".
    for delimiter, name in (("\t", "tab"), ("  ", "spaces")):
        layout = table_layout(_csv(delimiter, None))
        assert not layout.decimal_comma
        assert layout.describe() == f"40 rows, 2 columns, {name}-delimited, no header"
    assert table_layout(_csv("\t", None, decimal_comma=True)).decimal_comma


def test_columns_by_name_and_index_with_units():
    rows = [f"{1000 * a:.6g};0,01;{b:.6g};1" for a, b in zip(T, Y, strict=True)]
    text = "# phone export\nTime (ms);ax (g);az (g);flag\n" + "\n".join(
        row.replace(".", ",") for row in rows
    )
    record = read_record(
        text, time_column="time (ms)", value_column=2, quantity="acceleration",
        time_unit="ms", value_unit="g",
    )  # fmt: skip
    np.testing.assert_allclose(record.t, T, atol=1e-12)
    written = np.array([float(f"{b:.6g}") for b in Y])
    np.testing.assert_allclose(record.y, 9.80665 * written, rtol=1e-15)
    assert (record.value_name, record.unit) == ("az (g)", "m/s²")
    assert record.dt == pytest.approx(0.01)
    assert record.sample_rate == pytest.approx(100.0)


@pytest.mark.parametrize(
    ("quantity", "unit", "factor"),
    [
        ("displacement", "mm", 1e-3),
        ("displacement", "um", 1e-6),
        ("displacement", "µm", 1e-6),
        ("velocity", "mm/s", 1e-3),
        ("acceleration", "m/s^2", 1.0),
        ("acceleration", "g", 9.80665),
    ],
)
def test_units_convert_to_si(quantity, unit, factor):
    record = read_record(_csv(), quantity=quantity, value_unit=unit)
    np.testing.assert_allclose(record.y, factor * np.round(Y, 6), rtol=1e-5, atol=1e-12)


def test_encodings_quotes_and_comments():
    text = '% rig 3\n\n"t","x (µm)"\n' + "\n".join(
        f'"{a:.6g}","{b:.6g}"' for a, b in zip(T, Y, strict=True)
    )
    for data in (text, text.encode("utf-8-sig"), text.encode("utf-16"), text.encode("latin-1")):
        record = read_record(data, value_unit="µm")
        assert record.value_name == "x (µm)"
        np.testing.assert_allclose(record.y, 1e-6 * Y, atol=1e-11)
    assert read_record(io.BytesIO(text.encode())).value_name == "x (µm)"


def test_uneven_sampling_is_resampled_and_said():
    rng = np.random.default_rng(3)
    t = np.cumsum(rng.uniform(0.008, 0.012, 60))
    y = np.cos(2 * np.pi * 8 * t)
    record = read_record(_csv(t=t, y=y))
    assert record.resampled
    assert record.notes[0].startswith("uneven sampling (steps from 8.")
    assert "resampled to a uniform" in record.notes[0]
    steps = np.diff(record.t)
    np.testing.assert_allclose(steps, steps[0], rtol=1e-9)
    # Linear interpolation of the samples as written to the file, by numpy on the same grid.
    written_t, written_y = (np.array([float(f"{v:.6g}") for v in column]) for column in (t, y))
    np.testing.assert_allclose(record.y, np.interp(record.t, written_t, written_y), rtol=1e-12)
    assert abs(record.t[0] - written_t[0]) < 1e-15 and record.t[-1] <= written_t[-1]


def test_small_timestamp_jitter_is_kept_as_measured():
    t = T + np.where(np.arange(T.size) % 2, 5e-5, 0.0)  # 0.5 % of the step
    record = read_record(_csv(t=t))
    assert not record.resampled
    np.testing.assert_allclose(record.t, t, atol=1e-9)


# Bad files: one message each ----------------------------------------------------------------------


def _message(data, **options):
    with pytest.raises(ValueError) as error:
        read_record(data, **options)
    message = str(error.value)
    assert "\n" not in message
    return message


@pytest.mark.parametrize("data", ["", "   \n\n", "# only a comment\n", b""])
def test_empty(data):
    assert "the file is empty" in _message(data)


def test_one_column():
    assert "the file has one column" in _message("x\n" + "\n".join(f"{v:.4f}" for v in Y))


def test_header_without_numbers():
    assert "holds no numbers" in _message("time,displacement\n")


def test_nan():
    text = _csv().replace(f"\n{T[5]:.6g},{Y[5]:.6g}\n", f"\n{T[5]:.6g},NaN\n")
    assert "line 7, column 2 (x) is 'NaN', a missing displacement value" in _message(text)


def test_missing_value():
    text = _csv().replace(f"\n{T[3]:.6g},{Y[3]:.6g}\n", f"\n{T[3]:.6g},\n")
    text = text.replace("\n0.01,", "\n0.01,,")  # a ragged line is reported before values
    assert "line 3 has 3 columns but line 2 has 2" in _message(text)
    text = _csv(";", "t;x").replace(f"\n{T[3]:.6g};{Y[3]:.6g}\n", f"\n;{Y[3]:.6g}\n")
    assert "line 5, column 1 (t) is empty, a missing time value" in _message(text)


def test_text_in_numbers_names_row_and_column():
    text = _csv().replace(f"\n{T[2]:.6g},{Y[2]:.6g}\n", f"\n{T[2]:.6g},0.3O\n")
    assert "line 4, column 2 (x): '0.3O' is not a number" in _message(text)


def test_decimal_commas_with_comma_delimiter_are_reported():
    text = "t,x\n" + "".join(
        f"{a:.2f},{b:.3f}\n".replace(".", ",") for a, b in zip(T, Y, strict=True)
    )
    # "0,01,0,801" splits into four numbers; the time column then repeats, and the message says why.
    assert "if the file uses decimal commas, separate its columns with ';' or tabs" in _message(
        text
    )


def test_time_not_increasing():
    t = T.copy()
    t[[10, 11]] = t[[11, 10]]
    assert "time goes back at line 13 (t = 0.1 s after 0.11 s at line 12)" in _message(_csv(t=t))
    t = T.copy()
    t[11] = t[10]
    assert "time repeats at line 13" in _message(_csv(t=t))


def test_gap_in_sampling_is_rejected():
    t = np.concatenate([T, T[-1] + 0.2 + T])
    message = _message(_csv(t=t, y=np.cos(20 * t)))
    assert "the record has a gap of 0.2 s between lines 41 and 42 (20 sampling steps)" in message


def test_too_few_samples():
    assert "the record has only 5 samples" in _message(_csv(t=T[:5], y=Y[:5]))


def test_two_cycles_in_40_samples_are_read():
    # Issue 18: the reader refused this record ("fewer than two peaks"): an interior sample has
    # one peak only, but the record holds two cycles, which the least-squares fit needs.
    t = np.arange(40) * 0.05
    y = np.exp(-0.2 * t) * np.cos(np.pi * t)
    record = read_record(_csv(t=t, y=y))
    np.testing.assert_allclose(record.y, y, atol=1e-6)


def test_200_megabytes_is_rejected_before_parsing():
    huge = b"0.001,0.5\n" * 20_000_000  # 200 MB
    start = time.perf_counter()
    assert "the file is 200.0 MB, over the 20.0 MB limit" in _message(huge)
    assert "the file is 200.0 MB" in _message(memoryview(huge))
    assert time.perf_counter() - start < 1.0
    assert "over the 20.0 MB limit" in _message("0" * (MAX_BYTES + 1))


def test_a_large_file_object_is_not_read_past_the_cap():
    class EndlessFile:
        def __init__(self):
            self.delivered = 0

        def read(self, size=-1):
            assert size > 0, "the reader must ask for a bounded number of bytes"
            self.delivered += size
            return b"1" * size

    source = EndlessFile()
    assert "over the 20.0 MB limit" in _message(source)
    assert source.delivered == MAX_BYTES + 1


def test_a_line_of_millions_of_columns_is_refused_before_it_is_split():
    # Issue 17: one 10 MB line of 2.5 million columns cost 18 s of CPU and 650 MB of memory.
    line = (",".join(["1.5"] * 2_500_000) + "\n").encode()
    tracemalloc.start()
    try:
        message = _message(line)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert f"line 1 is 9,999,999 characters long, over the {MAX_LINE_CHARS:,} limit" in message
    assert peak < 4 * len(line), (
        f"{peak / 1e6:.0f} MB allocated for a {len(line) / 1e6:.0f} MB file"
    )


def test_more_columns_than_the_limit_are_refused():
    row = ",".join(["1.5"] * (MAX_COLUMNS + 1))
    message = _message("\n".join([row] * 40))
    assert f"line 1 has {MAX_COLUMNS + 1} columns, more than the {MAX_COLUMNS} read" in message
    assert table_layout("\n".join([",".join(["1"] * MAX_COLUMNS)] * 3)).names[-1] == "column 100"


def test_more_lines_than_the_limit_are_refused_before_they_are_split():
    data = "0.001,0.5\n" * (MAX_LINES + 1)
    assert f"the file has {MAX_LINES + 1:,} lines, over the {MAX_LINES:,} limit" in _message(data)
    assert "lines, over the" in _message("\r".join(["1,2"] * (MAX_LINES + 1)))


def _python_calls(function, *args):
    """How many Python-level function calls ``function(*args)`` makes (C calls not counted)."""
    calls = 0

    def count(frame, event, arg):
        nonlocal calls
        calls += event == "call"

    sys.setprofile(count)
    try:
        function(*args)
    finally:
        sys.setprofile(None)
    return calls


@pytest.mark.parametrize("delimiter", [",", ";", "\t", " "])
def test_parsing_work_in_python_does_not_grow_with_the_rows(delimiter):
    # Issue 15: a per-field Python loop took 0.83 s for 200,000 rows; the reader underneath is
    # numpy's, so the Python calls made are the same for 2,000 rows and for 20,000.
    def table(n):
        t = np.arange(n) * 1e-3
        return _csv(delimiter, None, t=t, y=np.cos(60 * t), decimal_comma=delimiter == ";")

    small, large = table(2_000), table(20_000)
    assert read_record(large).t.size == 20_000
    assert _python_calls(read_record, large) < _python_calls(read_record, small) + 200


@given(
    st.lists(st.floats(-1e300, 1e300, allow_nan=False), min_size=8, max_size=60),
    st.sampled_from([",", ";", "\t", " "]),
    st.booleans(),
)
def test_values_are_read_exactly_as_written(values, delimiter, quoted):
    t = np.arange(len(values)) * 0.25
    comma = delimiter in (";", "\t") and not quoted
    fields = [repr(v).replace(".", ",") if comma else repr(v) for v in values]
    if quoted:
        fields = [f'"{field}"' for field in fields]
    text = "t,y\n" if delimiter == "," else "t y\n".replace(" ", delimiter)
    text += "".join(f"{float(a)!r}{delimiter}{b}\n" for a, b in zip(t, fields, strict=True))
    record = read_record(text)
    np.testing.assert_array_equal(record.y, values)  # the floats themselves are the oracle
    np.testing.assert_array_equal(record.t, t)


def test_a_bad_field_far_down_is_named_by_its_line():
    t = np.arange(70_000) * 1e-3  # two blocks for numpy's reader
    text = _csv(t=t, y=np.cos(60 * t))
    lines = text.splitlines()
    lines[68_000] = lines[68_000].split(",")[0] + ",0.3O"
    assert "line 68001, column 2 (x): '0.3O' is not a number" in _message("\n".join(lines))
    lines[68_000] = lines[68_000].split(",")[0] + ",nan"
    assert "line 68001, column 2 (x) is 'nan', a missing displacement value" in _message(
        "\n".join(lines)
    )
    lines[68_000] = lines[68_000].split(",")[0] + ', " 0.5 "'  # numpy refuses, Python reads it
    assert read_record("\n".join(lines)).y[68_000 - 1] == 0.5


def test_unmatched_quote_names_its_line():
    # Issue 17: an unterminated quote gave "zip() argument 2 is longer than argument 1".
    text = _csv().replace(f"\n{T[4]:.6g},", f'\n{T[4]:.6g},"')
    assert 'line 6 has an unmatched quote ("); fix or delete that line' in _message(text)


def test_binary_file():
    assert "the file is binary" in _message(b"PK\x03\x04\x00\x00 zip archive")


@pytest.mark.parametrize(
    ("options", "fragment"),
    [
        ({"value_column": "speed"}, "value_column 'speed' is not a column; choose one of: t, x"),
        ({"time_column": 5}, "time_column 5 is out of range; the file has columns 0 to 1"),
        ({"time_column": 1}, "time_column and value_column are the same column"),
        ({"value_unit": "inch"}, "value_unit must be one of m, mm, µm; got 'inch'"),
        ({"time_unit": "min"}, "time_unit must be one of s, ms; got 'min'"),
        ({"quantity": "force"}, "quantity must be one of displacement, velocity, acceleration"),
    ],
)
def test_bad_choices(options, fragment):
    assert fragment in _message(_csv(), **options)


def test_not_text_at_all():
    assert "data must be CSV text or bytes" in _message(12345)


# Nothing but ValueError, whatever arrives ---------------------------------------------------------

_CSV_ALPHABET = st.sampled_from(list('0123456789.,;\t -+eE\nnaNif#"x\r'))


def _read_or_value_error(data):
    try:
        record = read_record(data)
    except ValueError as error:
        assert "\n" not in str(error)
    else:
        assert record.t.size == record.y.size >= 2
        assert np.all(np.diff(record.t) > 0) and np.all(np.isfinite(record.y))


@given(st.text())
def test_arbitrary_text_raises_only_value_error(text):
    _read_or_value_error(text)


@given(st.binary())
def test_arbitrary_bytes_raise_only_value_error(data):
    _read_or_value_error(data)


@given(st.lists(_CSV_ALPHABET, max_size=400).map("".join))
def test_csv_like_text_raises_only_value_error(text):
    _read_or_value_error(text)


@given(
    st.lists(
        st.tuples(
            st.floats(allow_nan=True, allow_infinity=True, width=64),
            st.floats(allow_nan=True, allow_infinity=True, width=64),
        ),
        min_size=0,
        max_size=40,
    ),
    st.sampled_from([",", ";", "\t", " "]),
)
def test_numeric_tables_raise_only_value_error(rows, delimiter):
    _read_or_value_error("\n".join(f"{a!r}{delimiter}{b!r}" for a, b in rows))
