"""Real lab files read and identified: each format, the column and window chosen, and ζ and fn
against an analysis that shares nothing with :mod:`sdofweb.identification` (``lab_files``: FFT
peak, Hilbert envelope, logarithmic decrement)."""

from __future__ import annotations

import io
import math
import sys
import zipfile

import lab_files as files
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as hs

import sdofweb
from sdofweb import lab, measurement, readers

T, X, Y = files.tracker_columns()
#: The Tracker pendulum over its whole record by the independent analysis: fd = 0.41337 Hz,
#: ζ = 0.00229 (envelope) and 0.00232 (decrement).
TRACKER = files.independent(T, X, 0.0, 141.0)


def test_the_independent_analysis_of_the_tracker_pendulum():
    """The two independent ζ agree with each other within 2 %, and fn with √(g/L) for the
    1.47 m pendulum the record's author measured, within the large-angle and bob-size
    corrections (1 %)."""
    assert TRACKER.zeta_envelope == pytest.approx(TRACKER.zeta_decrement, rel=0.02, abs=0)
    assert TRACKER.f_n == pytest.approx(math.sqrt(9.81 / 1.47) / (2 * math.pi), rel=0.01, abs=0)


# Every format from the same real record: the same ζ and fn as the independent analysis ---------

FORMATS = {
    "pasco": ("PASCO / Graphical Analysis CSV", lambda: files.pasco_runs(T, X)),
    "graphical analysis": (
        "PASCO / Graphical Analysis CSV",
        lambda: files.graphical_analysis(T, X),
    ),
    "cmbl": ("Vernier .cmbl", lambda: files.cmbl(T, X)),
    "cmbl gzip": ("Vernier .cmbl", lambda: files.cmbl(T, X, compress=True)),
    "cassy": ("CASSY Lab text", lambda: files.cassy(T, X)),
    "tracker": ("Tracker table", lambda: files.tracker_marked(T, X, Y)),
    "tracker comma": ("Tracker table", lambda: files.tracker_marked(T, X, Y, comma=True)),
    "arduino millis": ("delimited text", lambda: files.arduino_millis(T, X)),
    "arduino no header": ("delimited text", lambda: files.arduino_millis(T, X, None)),
    "mat struct": ("MATLAB .mat", lambda: files.mat_struct(T, X)),
    "wav": ("WAV", lambda: files.wav(np.interp(np.arange(0, 140, 1 / 30), T, X), 30)),
    "xlsx": ("Excel .xlsx", lambda: files.xlsx(T, X)),
}


@pytest.mark.parametrize("name", FORMATS)
def test_each_format_gives_the_independent_zeta_and_fn(name):
    format_name, make = FORMATS[name]
    found = sdofweb.identify_file(make())
    assert found.dataset.format == format_name
    fit = found.result.identification.fit
    # The swing along x is chosen, never y (the bob's rise, at twice the frequency).
    assert fit.f_n == pytest.approx(TRACKER.f_n, rel=2e-3, abs=0)
    assert fit.zeta == pytest.approx(TRACKER.zeta_decrement, rel=0.1, abs=0)
    assert any(choice.startswith("Window: From ") for choice in found.choices)


def test_millis_are_converted_and_said_so():
    for data in (files.arduino_millis(T, X), files.arduino_millis(T, X, None)):
        dataset = readers.read_dataset(data)
        assert dataset.channels[0].t[1] == pytest.approx(0.033, rel=1e-12, abs=0)
        assert any("millis" in note and "converted to s" in note for note in dataset.notes)


def test_pasco_runs_of_unequal_length_are_each_read_and_chosen_by_name():
    dataset = readers.read_dataset(files.pasco_runs(T, X))
    assert dataset.names == ("Position (m) Run #1", "Position (m) Run #2")
    first, second = dataset.channels
    assert first.t.size == T.size and second.t.size == np.count_nonzero(T <= 100.0)
    written = [float(f"{-v:.6g}") for v in X[T <= 100.0]]  # as pasco_runs writes them
    np.testing.assert_array_equal(second.y, written)
    found = sdofweb.identify_file(files.pasco_runs(T, X), column="Run #1")
    assert found.channel.name == "Position (m) Run #1"
    with pytest.raises(ValueError, match="part of 2 names"):
        sdofweb.identify_file(files.pasco_runs(T, X), column="Position")


def test_pasco_short_run_reaches_measurement_as_a_message_not_an_index_error():
    """The old reader, given the shorter run's columns, said which cell is empty (it raised
    IndexError from _columns_in_python)."""
    with pytest.raises(ValueError, match="is empty, a missing time value"):
        measurement.read_record(files.pasco_runs(T, X), time_column=2, value_column=3)


def test_tracker_unmarked_frames_are_bridged_and_the_tail_dropped():
    dataset = readers.read_dataset(files.tracker_marked(T, X, Y))
    x = dataset.channel("x")
    assert x.t.size == T.size - 25
    record = lab.channel_record(x)
    assert any("bridged by straight lines" in note for note in record.notes)


def test_the_tracker_y_column_is_flagged_at_twice_the_frequency():
    found = sdofweb.identify_file(files.TRACKER)
    assert found.channel.name == "x"
    assert any(w.startswith("y oscillates at 0.82") and "twice" in w for w in found.warnings)


def test_a_gap_too_wide_to_bridge_is_refused_with_where_it_is():
    keep = (T < 50.0) | (T > 51.0)
    text = "t,x\n" + "".join(f"{a:.5f},{b:.6f}\n" for a, b in zip(T[keep], X[keep], strict=True))
    with pytest.raises(ValueError, match=r"gap of 1.0\d* s after t = 49.9"):
        sdofweb.identify_file(text.encode(), column="x")


# phyphox: its zip, its five CSV layouts, NaN padding; the spherical pendulum --------------------

PHYPHOX_LAYOUTS = [(",", False), ("\t", False), (";", False), (";", True), ("\t", True)]


@pytest.mark.parametrize(("delimiter", "comma"), PHYPHOX_LAYOUTS)
def test_phyphox_layouts_read_the_same_numbers(delimiter, comma):
    expected = np.loadtxt(files.PHYPHOX, delimiter=",", skiprows=1)
    dataset = readers.read_dataset(files.phyphox_layout(files.PHYPHOX, delimiter, comma))
    assert dataset.names[0] == "Acceleration x (m/s^2)" and len(dataset.names) == 4
    for j, channel in enumerate(dataset.channels, start=1):
        np.testing.assert_array_equal(channel.t, expected[:, 0])
        np.testing.assert_array_equal(channel.y, expected[:, j])
        assert channel.unit == "m/s^2"


def test_phyphox_zip_reads_raw_data_skips_meta_and_the_nan_padding():
    dataset = readers.read_dataset(files.phyphox_zip())
    assert dataset.format == "phyphox zip"
    assert dataset.names == (
        "Acceleration x (m/s^2)",
        "Acceleration y (m/s^2)",
        "Acceleration z (m/s^2)",
        "Absolute acceleration (m/s^2)",
    )
    assert dataset.channels[0].t.size == 3188  # every row, none of the padding
    assert dataset.notes == ()  # the padding is no lines "not read"


def test_the_spherical_pendulum_says_what_is_wrong():
    """The phone swings in an ellipse: y's amplitude falls and grows again, x's and z's fits do
    not stand out of their residuals; refused, naming the energy going back and forth."""
    with pytest.raises(
        ValueError,
        match=r"no column holds a free decay; Acceleration y .*: this "
        "is not one free decay: the amplitude falls and grows again 3 times",
    ):
        sdofweb.identify_file(files.phyphox_zip())
    with pytest.raises(ValueError, match="this is not one free decay: the amplitude falls and"):
        sdofweb.identify_file(files.phyphox_zip(), column="Acceleration y")


def test_phyphox_zip_without_csv_and_damaged():
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w") as out:
        out.writestr("meta/device.csv", "a,b\n")
    with pytest.raises(ValueError, match="holds no CSV"):
        readers.read_dataset(archive.getvalue())
    with pytest.raises(ValueError, match="damaged zip"):
        readers.read_dataset(files.phyphox_zip()[:500])


# LabVIEW, MATLAB, WAV, Excel ---------------------------------------------------------------------


def test_labview_lvm_times_from_the_header_and_units_from_y_unit_label():
    dataset = readers.read_dataset(files.LVM.read_bytes())
    assert dataset.format == "LabVIEW .lvm"
    excitation, response = dataset.channels
    assert (excitation.unit, response.unit) == ("N", "m/s^2")
    np.testing.assert_allclose(excitation.t, np.arange(10) * 3.90625e-5, rtol=0, atol=1e-15)
    assert excitation.y[0] == 0.914018 and response.y[-1] == 1.212775  # decimal commas


def test_mat_struct_fields_and_sample_rate():
    from scipy.io import savemat

    dataset = readers.read_dataset(files.mat_struct(T, X))
    np.testing.assert_array_equal(dataset.channel("run.x").t, T)
    out = io.BytesIO()
    savemat(out, {"fs": 30.0, "x": X})
    channel = readers.read_dataset(out.getvalue()).channel("x")
    np.testing.assert_allclose(channel.t, np.arange(X.size) / 30.0, rtol=0, atol=1e-12)
    out = io.BytesIO()
    savemat(out, {"x": X})
    with pytest.raises(ValueError, match="has no time"):
        readers.read_dataset(out.getvalue())


def test_excel_without_its_reader_says_what_to_do(monkeypatch):
    workbook = files.xlsx(T, X)
    monkeypatch.setitem(sys.modules, "openpyxl", None)
    with pytest.raises(ValueError, match=r"needs openpyxl \(pip install 'sdofweb\[app\]'\)"):
        readers.read_dataset(workbook)


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (b"%PDF-1.4 ...", "is a PDF"),
        (b"\x89PNG\r\n\x1a\n....", "PNG picture"),
        (b"\x89HDF\r\n\x1a\n", "v7.3"),
        (b"RIFF\x00\x00\x00\x00WAVEfmt ", "WAV file is damaged"),
        (b"\x1f\x8b\x08\x00", "damaged gzip"),
        (b"<?xml version='1.0'?><!DOCTYPE x [<!ENTITY a 'b'>]><Document/>", "entities"),
        (b"LabVIEW Measurement\t\nX_Value\ta\n", "no \\*\\*\\*End_of_Header"),
    ],
)
def test_what_is_not_a_record_is_said(data, message):
    with pytest.raises(ValueError, match=message):
        readers.read_dataset(data)


@given(hs.binary(max_size=400))
def test_any_bytes_give_a_dataset_or_a_value_error(data):
    try:
        readers.read_dataset(data)
    except ValueError:
        pass


@given(hs.text(alphabet="0123456789.,;\t\n -eE+NaN#", max_size=400))
def test_any_delimited_text_gives_a_dataset_or_a_value_error(text):
    try:
        sdofweb.identify_file(text.encode())
    except ValueError:
        pass


# The window: rest before the release and a noise tail after it --------------------------------


def test_release_and_noise_tail_are_cut_off():
    """Two seconds at rest, a release, a decay to 1 % and ten seconds of noise: the window runs
    from the release to where the envelope sinks into the noise, and the fit is the truth's."""
    rng = np.random.default_rng(24)
    rate, f_d, zeta = 200.0, 3.0, 0.02
    t = np.arange(0.0, 30.0, 1 / rate)
    omega_d = 2 * math.pi * f_d
    sigma = zeta * omega_d / math.sqrt(1 - zeta**2)
    moving = t >= 2.0
    y = np.where(moving, np.exp(-sigma * (t - 2.0)) * np.cos(omega_d * (t - 2.0)), 0.0)
    y += 0.003 * rng.standard_normal(t.size)
    text = "time (s),x (mm)\n" + "".join(f"{a:.4f},{b:.6f}\n" for a, b in zip(t, y, strict=True))
    found = sdofweb.identify_file(text.encode())
    segment = found.result.segment
    assert segment.t_start == pytest.approx(2.0, abs=0.5 / f_d)
    # The end is where the decay's amplitude meets the noise in the band around the line, f/1.5
    # to 1.5 f: white noise of rms 0.003 over 100 Hz has 0.003 √(2.5 / 100) there.
    in_band = 0.003 * math.sqrt((1.5 * f_d - f_d / 1.5) / (0.5 * rate))
    assert 0.5 < math.exp(-sigma * (segment.t_end - 2.0)) / in_band < 4.0
    fit = found.result.identification.fit
    assert fit.zeta == pytest.approx(zeta, rel=0.03, abs=0)
    assert fit.f_n == pytest.approx(f_d / math.sqrt(1 - zeta**2), rel=1e-3, abs=0)


def test_aliasing_is_refused_or_flagged():
    """A 4 Hz decay sampled at 5 Hz shows as 1 Hz: too few samples a cycle is flagged."""
    t = np.arange(0.0, 40.0, 0.2)
    y = np.exp(-0.05 * 2 * math.pi * 4 * t) * np.cos(2 * math.pi * 4 * t + 0.3)
    text = "t (s),x (m)\n" + "".join(f"{a:.3f},{b:.6f}\n" for a, b in zip(t, y, strict=True))
    try:
        found = sdofweb.identify_file(text.encode())
    except ValueError as error:
        assert "samples a cycle" in str(error)
    else:
        assert any(
            w.startswith("Only 5 samples a cycle") and "faster than half the sampling rate" in w
            for w in found.warnings
        )
