"""The lab pages under AppTest: examples recovered, every bad file a one-line warning, beams."""

from __future__ import annotations

import builtins
import html
import math
import re
import time
from pathlib import Path

import lab_files
import markdown_it
import mpmath
import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as hs
from plotly_spec import decode, figure
from streamlit.testing.v1 import AppTest

import sdofweb
from sdofweb import beams, examples, identification, lab, measurement, readers
from sdofweb.app.charts import lab as charts_lab
from sdofweb.app.content import lab as content_lab
from sdofweb.app.ui.lab import markdown_text
from sdofweb.measurement import MAX_BYTES

ROOT = Path(__file__).resolve().parents[2]
ENTRY = str(ROOT / "app.py")
IDENTIFY = str(ROOT / "pages" / "identify.py")
BEAMS = str(ROOT / "pages" / "beams.py")

T = np.arange(400) * 0.01  # s: 4 s at 100 Hz
X = 0.004 * np.exp(-0.2 * T) * np.cos(2 * np.pi * 2.0 * T)  # m: ζ ≈ 0.0159, 2 Hz


def _csv(delimiter=",", header="t,x", t=T, y=X, decimal_comma=False) -> str:
    lines = [header] if header else []
    for a, b in zip(t, y, strict=True):
        row = f"{a:.6g}{delimiter}{b:.6g}"
        lines.append(row.replace(".", ",") if decimal_comma else row)
    return "\n".join(lines) + "\n"


def start(page: str) -> AppTest:
    at = AppTest.from_file(ENTRY, default_timeout=30).run()
    at.switch_page(page).run()
    return at


def healthy(at: AppTest) -> None:
    assert not at.exception, [e.value for e in at.exception]
    assert not at.error


def charts(at: AppTest) -> dict[str, dict]:
    return {c.proto.id.split("-")[-1]: figure(c.proto.spec) for c in at.get("plotly_chart")}


def text(at: AppTest) -> str:
    kinds = ("markdown", "caption", "info", "warning", "metric")
    return "\n".join(str(getattr(e, "value", "")) for kind in kinds for e in getattr(at, kind))


def shown(markdown: str) -> str:
    """The text a Markdown body shows: backslash escapes resolved, invisible word joiners gone."""
    return re.sub(r"\\(.)", r"\1", markdown).replace("\u2060", "")


def core_message(data) -> str:
    """The message of the page's path, :func:`sdofweb.identify_file`."""
    with pytest.raises(ValueError) as error:
        sdofweb.identify_file(data.encode() if isinstance(data, str) else data)
    return str(error.value)


def page_fit(data, column=None, unit=None, **window):
    """What the page identifies: the core's path with the proposed (or a given) window."""
    found = sdofweb.identify_file(
        data.encode() if isinstance(data, str) else data, column=column, unit=unit
    )
    if window:
        return lab.identify_record(found.result.record, **window).identification
    return found.result.identification


def example_fit(name, **window):
    example = examples.load_example(name)
    column = example.read_options.get("value_column")
    # The page offers the example's unit when the file's header names none.
    named = readers.read_dataset(example.data).channels[0].unit
    unit = None if named else example.read_options.get("value_unit")
    return page_fit(example.data, column if isinstance(column, str) else None, unit, **window)


# Examples ---------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def identify_page() -> AppTest:
    return start(IDENTIFY)


@pytest.mark.parametrize("name", examples.example_names())
def test_examples_show_the_cores_identification(identify_page, name):
    at = identify_page
    at.selectbox(key="example").set_value(name).run()
    healthy(at)
    if name != "phone-pendulum-zip":  # its y (at twice the swing) and z (noise) are warned of
        assert not at.warning
    example = examples.load_example(name)
    result = example_fit(name)
    fit = result.fit
    shown = text(at)
    for value, error in ((fit.zeta, fit.zeta_se), (fit.omega_n, fit.omega_n_se)):
        assert content_lab.value_with_error(value, error) in shown
    # ... and within the core tests' tolerances of the true system.
    assert fit.omega_n == pytest.approx(example.truth["omega_n"], rel=5e-3, abs=0)
    assert fit.zeta == pytest.approx(example.truth["zeta"], rel=5e-2, abs=0)
    decay = charts(at)["decay_chart"]
    np.testing.assert_array_equal(decode(decay["data"][3]["x"]), result.decrement.peak_times)
    system = identification.oscillator_from_mass(example.truth["m"], fit.omega_n, fit.zeta)
    metrics = {m.label: m.value for m in at.metric}
    assert metrics["stiffness k = m ωₙ²"] == f"{system.k:.5g} N/m"
    assert result.advice in [i.value for i in at.info]  # which estimate to trust, and why
    (reveal,) = [box for box in at.expander if "Reveal the true system" in box.label]
    assert f"{example.truth['zeta']:.6g}" in reveal.markdown[0].value


def test_crop_detrend_and_cycles_reach_the_core(identify_page):
    at = identify_page
    at.selectbox(key="example").set_value("rig-displacement").run()
    at.slider(key="crop").set_value((0.5, 2.0)).run()
    at.radio(key="detrend").set_value("linear").run()
    at.number_input(key="n_cycles").set_value(5).run()
    healthy(at)
    result = example_fit("rig-displacement", t_start=0.5, t_end=2.0, detrend="linear", n_cycles=5)
    decay = charts(at)["decay_chart"]
    np.testing.assert_array_equal(decode(decay["data"][1]["x"]), result.t)
    assert "over n = 5 cycles" in text(at)
    assert f"{result.decrement.log_decrement:.5g}" in text(at)
    at.number_input(key="n_cycles").set_value(500).run()
    assert len(at.warning) == 1 and "choose n_cycles <=" in shown(at.warning[0].value)
    at.number_input(key="n_cycles").set_value(None).run()
    at.slider(key="crop").set_value((0.0, 3.0)).run()
    at.radio(key="detrend").set_value("equilibrium").run()


def test_load_into_sidebar_and_the_added_mass_method(identify_page):
    at = identify_page
    at.selectbox(key="example").set_value("vibrometer-velocity").run()
    at.button(key="load_sidebar").click().run()
    healthy(at)
    fit = example_fit("vibrometer-velocity").fit
    system = identification.oscillator_from_mass(0.2, fit.omega_n, fit.zeta)
    assert at.session_state["m"] == pytest.approx(system.m, rel=1e-12, abs=0)
    assert at.session_state["c"] == pytest.approx(system.c, rel=1e-12, abs=0)
    assert at.session_state["k"] == pytest.approx(system.k, rel=1e-12, abs=0)
    assert at.session_state["damping_mode"] == "c"
    at.radio(key="mass_method").set_value("added").run()
    assert any("measure f₂" in i.value for i in at.info)
    at.number_input(key="f2").set_value(45.0).run()
    at.number_input(key="delta_m").set_value(0.05).run()
    healthy(at)
    # By hand: m = Δm f₂² / (f₁² − f₂²) with f₁ the record's fₙ.
    f1 = fit.f_n
    m = 0.05 * 45.0**2 / (f1**2 - 45.0**2)
    metrics = {metric.label: metric.value for metric in at.metric}
    assert metrics["mass m"] == f"{m:.5g} kg"
    assert metrics["stiffness k = m ωₙ²"] == f"{m * (2 * math.pi * f1) ** 2:.5g} N/m"
    at.number_input(key="f2").set_value(60.0).run()  # above f₁: the core's message
    assert len(at.warning) == 1 and "adding mass lowers the frequency" in shown(at.warning[0].value)
    at.radio(key="mass_method").set_value("known").run()


def test_rerun_is_fast_and_parsing_is_not_repeated(identify_page, monkeypatch):
    at = identify_page
    at.selectbox(key="example").set_value("rig-displacement").run()
    calls = []
    original = measurement.read_record
    monkeypatch.setattr(
        measurement, "read_record", lambda *a, **k: calls.append(1) or original(*a, **k)
    )
    times = []
    for _ in range(5):
        begin = time.perf_counter()
        at.run()
        times.append(time.perf_counter() - begin)
    at.number_input(key="known_m").set_value(3.0).run()
    assert calls == []  # the session memo kept the record
    assert sorted(times)[2] < 1.0, times  # median rerun; about 0.1 s here


# Bad files: every one a one-line warning with the core's message, by upload and by paste ---------

GOOD = _csv()
BAD_FILES = {
    "empty": "",
    "one column": "x\n" + "\n".join(f"{v:.6g}" for v in X),
    "only a header": "time,displacement\n",
    "text in numbers": GOOD.replace(f"\n{T[7]:.6g},{X[7]:.6g}\n", f"\n{T[7]:.6g},0.0O3\n"),
    "decimal commas with comma delimiter": "t,x\n"
    + "".join(f"{a:.2f},{b:.5f}\n".replace(".", ",") for a, b in zip(T, X, strict=True)),
    "time not increasing": _csv(t=np.where(np.arange(T.size) == 50, T[48], T)),
    "a gap in the sampling": _csv(t=np.where(T > 2.0, T + 1.0, T)),
    "no oscillation": _csv(t=T[:60], y=np.exp(-T[:60])),
    "one cycle": _csv(t=T[:50], y=X[:50]),
    "filtered noise": _csv(
        t=np.arange(2001) * 0.002,
        y=np.convolve(np.random.default_rng(1095).standard_normal(2020), np.ones(20) / 20, "valid"),
    ),
    "ragged line": GOOD.replace(f"\n{T[9]:.6g},", f"\n{T[9]:.6g},1,"),
}


#: Read, not refused: a missing cell (phyphox pads buffers with NaN) drops its sample, said in a
#: note; two close tones beating are flagged, the window stopping where the amplitude grows again.
NAN_CELL = GOOD.replace(f"\n{T[5]:.6g},{X[5]:.6g}\n", f"\n{T[5]:.6g},NaN\n")
BEATS = _csv(t=T, y=np.cos(40 * T) + np.cos(44 * T))


@pytest.fixture(scope="module")
def upload_page() -> AppTest:
    at = start(IDENTIFY)
    at.radio(key="source").set_value("upload").run()
    return at


def _upload(at: AppTest, name: str, content: bytes) -> AppTest:
    at.file_uploader(key="upload").set_value((name, content, "text/csv")).run()
    return at


@pytest.mark.parametrize("case", list(BAD_FILES))
def test_bad_upload_gives_one_line_warning(upload_page, case):
    at = _upload(upload_page, f"{case}.csv", BAD_FILES[case].encode())
    healthy(at)
    assert len(at.warning) == 1, [w.value for w in at.warning]
    assert at.warning[0].value == markdown_text(core_message(BAD_FILES[case]))
    assert "\n" not in at.warning[0].value
    assert not at.get("plotly_chart")


LAB_UPLOADS = {
    "Raw Data.zip": lambda: lab_files.phyphox_zip(padded_buffer=False),
    "runs.csv": lambda: lab_files.pasco_runs(*lab_files.tracker_columns()[:2]),
    "pendulum.cmbl": lambda: lab_files.cmbl(*lab_files.tracker_columns()[:2]),
    "cassy.txt": lambda: lab_files.cassy(*lab_files.tracker_columns()[:2]),
    "tracker.txt": lambda: lab_files.tracker_marked(*lab_files.tracker_columns()),
    "logger.csv": lambda: lab_files.arduino_millis(*lab_files.tracker_columns()[:2]),
    "run.mat": lambda: lab_files.mat_struct(*lab_files.tracker_columns()[:2]),
    "sheet.xlsx": lambda: lab_files.xlsx(*lab_files.tracker_columns()[:2]),
    "short.lvm": lambda: lab_files.LVM.read_bytes(),
}


@pytest.mark.parametrize("name", list(LAB_UPLOADS))
def test_lab_files_are_read_on_the_page(upload_page, name):
    data = LAB_UPLOADS[name]()
    at = _upload(upload_page, name, data)
    healthy(at)
    try:
        found = sdofweb.identify_file(data)
    except ValueError as error:  # the LabVIEW file's 10 samples and the spherical pendulum
        assert [w.value for w in at.warning] == [markdown_text(str(error))]
        return
    fit = found.result.identification.fit
    assert content_lab.value_with_error(fit.zeta, fit.zeta_se) in text(at)
    assert names_shown(at) == list(found.dataset.names)
    assert at.selectbox(key="column").value == found.dataset.names.index(found.channel.name)
    segment = found.result.segment
    assert at.slider(key="crop").value == (segment.t_start, segment.t_end)
    assert f"Proposed window: {segment.reason}" in text(at)


def names_shown(at: AppTest) -> list[str]:
    return list(at.selectbox(key="column").options)


def test_the_window_and_the_column_can_be_moved(upload_page):
    data = lab_files.pasco_runs(*lab_files.tracker_columns()[:2])
    at = _upload(upload_page, "runs.csv", data)
    at.slider(key="crop").set_value((10.0, 60.0)).run()
    healthy(at)
    record = sdofweb.identify_file(data).result.record
    moved = lab.identify_record(record, t_start=10.0, t_end=60.0).identification
    assert content_lab.value_with_error(moved.fit.zeta, moved.fit.zeta_se) in text(at)
    decay = charts(at)["decay_chart"]
    drawn = charts_lab.thin(moved.t, moved.y)[0]  # the window, thinned to what is drawn
    np.testing.assert_array_equal(decode(decay["data"][1]["x"]), drawn)
    assert drawn[0] == moved.t[0] and drawn[-1] == moved.t[-1]
    other_run = 1 - at.selectbox(key="column").value
    at.selectbox(key="column").set_value(other_run).run()  # the other run: its own window
    healthy(at)
    other = sdofweb.identify_file(data, column=other_run)
    segment = other.result.segment
    assert at.slider(key="crop").value == (segment.t_start, segment.t_end)
    fit = other.result.identification.fit
    assert content_lab.value_with_error(fit.zeta, fit.zeta_se) in text(at)


def test_another_column_on_the_same_times_gets_its_own_window(upload_page):
    """The phone's three axes share their times (the slider's range stays): the window moved by
    hand on x goes back to the proposal when y is chosen."""
    data = examples.load_example("phone-pendulum-zip").data
    at = _upload(upload_page, "Raw Data.zip", data)
    at.slider(key="crop").set_value((5.0, 20.0)).run()
    at.selectbox(key="column").set_value(1).run()
    channel = readers.read_dataset(data).channels[1]
    record = lab.channel_record(channel)
    segment = lab.free_decay_segment(record.t, record.y)
    assert at.slider(key="crop").value == (segment.t_start, segment.t_end)
    assert (segment.t_start, segment.t_end) != (5.0, 20.0)


def test_a_missing_cell_drops_its_sample_and_says_so(upload_page):
    at = _upload(upload_page, "nan.csv", NAN_CELL.encode())
    healthy(at)
    assert not at.warning
    assert any("resampled to a uniform 10 ms step" in i.value for i in at.info)
    fit = page_fit(NAN_CELL).fit
    assert content_lab.value_with_error(fit.zeta, fit.zeta_se) in text(at)


def test_beats_are_flagged_not_taken_for_a_decay(upload_page):
    at = _upload(upload_page, "beats.csv", BEATS.encode())
    healthy(at)
    assert any("two close frequencies beating" in shown(w.value) for w in at.warning)


def test_markdown_in_a_bad_file_reaches_the_page_escaped(upload_page):
    # Issue 17: cell and header text was rendered as Markdown (an image fetched, a link).
    header = "t,![x](http://127.0.0.1:8699/hdr.png) [click me](http://e.org) *b* $x$"
    data = GOOD.replace("t,x", header, 1).replace(
        f"\n{T[7]:.6g},{X[7]:.6g}\n", f"\n{T[7]:.6g},<b>\n"
    )
    at = _upload(upload_page, "![x](http://127.0.0.1:8699/name.png).csv", data.encode())
    healthy(at)
    message = core_message(data)
    assert "![x](http://127.0.0.1:8699/hdr.png)" in message and "'<b>'" in message
    assert [w.value for w in at.warning] == [markdown_text(message)]
    assert shown(at.warning[0].value) == message


@given(hs.text(hs.characters(exclude_categories=("Cc", "Cs", "Zl", "Zp"))))
@example("![x](http://127.0.0.1:8699/hdr.png) [click me](http://e.org) <http://e.org>")
@example("*b* _i_ **s** `c` <b>h</b> &amp; &#42; \\* ~~s~~ [a]: http://e.org")
def test_escaped_text_renders_as_itself_in_commonmark(text):
    # markdown-it-py is CommonMark's reference parser in Python, independent of the helper.
    rendered = markdown_it.MarkdownIt("commonmark").render(f"a {markdown_text(text)} b")
    body = re.fullmatch(r"<p>([^<]*)</p>\n", rendered)
    assert body is not None, rendered  # one paragraph of text: no tag of any kind
    assert html.unescape(body.group(1)).replace("\u2060", "") == f"a {text} b"


@pytest.fixture(scope="module")
def paste_page() -> AppTest:
    at = start(IDENTIFY)
    at.radio(key="source").set_value("paste").run()
    return at


@pytest.mark.parametrize("case", [case for case in BAD_FILES if case != "empty"])
def test_bad_paste_gives_one_line_warning(paste_page, case):
    at = paste_page
    at.text_area(key="paste").input(BAD_FILES[case]).run()
    healthy(at)
    assert [w.value for w in at.warning] == [markdown_text(core_message(BAD_FILES[case]))]


def test_empty_paste_asks_for_columns(paste_page):
    paste_page.text_area(key="paste").input("  \n").run()
    healthy(paste_page)
    assert not paste_page.warning and "Paste a time column" in paste_page.info[0].value


def test_over_the_cap_is_refused_before_parsing(upload_page):
    huge = b"0.001,0.5\n" * (MAX_BYTES // 10 + 1)
    begin = time.perf_counter()
    at = _upload(upload_page, "huge.csv", huge)
    assert time.perf_counter() - begin < 5.0
    healthy(at)
    assert [w.value for w in at.warning] == [markdown_text(core_message(huge))]
    assert "over the 20.0 MB limit" in shown(at.warning[0].value)
    assert "at most 20 MB" in at.file_uploader(key="upload").label


@pytest.mark.parametrize(
    ("case", "data", "options"),
    [
        ("header", _csv(), {}),
        ("no header, semicolons, decimal commas", _csv(";", None, decimal_comma=True), {}),
        ("tabs, time in ms, mm", _csv("\t", "time_ms\tx_mm", t=T * 1e3, y=X * 1e3), {}),
    ],
)
def test_good_layouts_are_identified(upload_page, case, data, options):
    at = _upload(upload_page, "rig.csv", data.encode())
    healthy(at)
    assert not at.warning
    fit = page_fit(data).fit
    assert content_lab.value_with_error(fit.zeta, fit.zeta_se) in text(at)
    assert fit.omega_n == pytest.approx(math.hypot(0.2, 4 * math.pi), rel=1e-4, abs=0)


@pytest.mark.parametrize("scale", [1e-200, 1e154, 1e300])
def test_values_near_the_float64_limits_are_identified(upload_page, scale):
    # Issue 17: values at 1e154 or above gave an OverflowError box.
    data = _csv(y=X * scale)
    at = _upload(upload_page, "scaled.csv", data.encode())
    healthy(at)
    assert not at.warning
    fit = page_fit(data).fit
    assert fit.zeta_se > 0 and content_lab.value_with_error(fit.zeta, fit.zeta_se) in text(at)


def test_two_cycles_in_40_samples_show_the_fit(upload_page):
    # Issue 18: a 40-sample record of two cycles gave "fewer than two peaks" and no fit.
    t = np.arange(40) * 0.0125
    data = _csv(t=t, y=0.004 * np.exp(-0.4 * t) * np.cos(2 * np.pi * 4.0 * t))
    at = _upload(upload_page, "short.csv", data.encode())
    healthy(at)
    assert not at.warning
    fit = page_fit(data).fit
    assert content_lab.value_with_error(fit.zeta, fit.zeta_se) in text(at)
    assert any("needs two clear peaks" in i.value for i in at.info)
    assert at.get("plotly_chart")


def test_uneven_sampling_is_resampled_and_the_note_shown(upload_page):
    jitter = np.random.default_rng(3).uniform(-0.003, 0.003, T.size)  # ±30 % of the step
    jitter[[0, -1]] = 0.0
    t = T + jitter
    data = _csv(t=t, y=0.004 * np.exp(-0.2 * t) * np.cos(2 * np.pi * 2.0 * t))
    at = _upload(upload_page, "phone.csv", data.encode())
    healthy(at)
    note = sdofweb.identify_file(data.encode()).result.record.notes[0]
    assert at.info[0].value == f"Note: {note}."
    assert at.get("plotly_chart")


def test_nothing_is_written_to_disk(monkeypatch):
    writes = []
    real_open = builtins.open

    def watching_open(file, mode="r", *args, **kwargs):
        if any(flag in mode for flag in "wax+"):
            writes.append(str(file))
        return real_open(file, mode, *args, **kwargs)

    monkeypatch.setattr(builtins, "open", watching_open)
    at = start(IDENTIFY)
    at.radio(key="source").set_value("upload").run()
    _upload(at, "rig.csv", GOOD.encode())
    at.slider(key="crop").set_value((0.5, 3.5)).run()
    healthy(at)
    assert at.get("plotly_chart")
    assert writes == []


# Beams --------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def beams_page() -> AppTest:
    return start(BEAMS)


# The frequency equations (divided by cosh βL), solved here by mpmath rather than by the core.
FREQUENCY_EQUATIONS = {
    "clamped-free": lambda x: mpmath.sech(x) + mpmath.cos(x),
    "clamped-clamped": lambda x: mpmath.sech(x) - mpmath.cos(x),
    "free-free": lambda x: mpmath.sech(x) - mpmath.cos(x),
    "clamped-pinned": lambda x: mpmath.sin(x) - mpmath.cos(x) * mpmath.tanh(x),
    "pinned-pinned": mpmath.sin,
}
#: The first root of each, from a published table (Blevins, table 8-1), as the table rounds it.
FIRST_ROOT_SHOWN = {
    "clamped-free": "1.87510",
    "pinned-pinned": "3.14159",
    "clamped-clamped": "4.73004",
    "clamped-pinned": "3.92660",
    "free-free": "4.73004",
}


@pytest.mark.parametrize("ends", beams.END_CONDITIONS)
def test_beam_table_shows_six_significant_digits(beams_page, ends):
    at = beams_page
    at.selectbox(key="beam_ends").set_value(ends).run()
    healthy(at)
    table = next(m.value for m in at.markdown if m.value.startswith("| mode r"))
    rows = [line.strip("| ").split(" | ") for line in table.splitlines()[2:]]
    assert [row[0] for row in rows] == ["1", "2", "3", "4", "5"]
    assert rows[0][1] == FIRST_ROOT_SHOWN[ends]
    with mpmath.workdps(30):
        for row, guess in zip(rows, beams.beta_l_roots(ends, 5), strict=True):
            root = mpmath.findroot(FREQUENCY_EQUATIONS[ends], mpmath.mpf(float(guess)))
            assert row[1] == f"{float(root):#.6g}"
    for row in rows:  # every number to 6 significant digits, none to 17
        for cell in row[1:]:
            assert len(re.sub(r"[^0-9]", "", cell).lstrip("0")) == 6, (ends, cell)
    figures = charts(at)
    assert len(figures["beam_animation"]["frames"]) == 73
    assert len(figures["beam_shapes"]["data"]) == 6  # five modes and the supports


def test_default_cantilever_numbers_by_hand(beams_page):
    at = beams_page
    at.selectbox(key="beam_ends").set_value("clamped-free").run()
    # Steel 25 mm × 5 mm, 0.5 m, tip mass 0.5 kg.
    second_moment = 0.025 * 0.005**3 / 12
    k = 3 * 207e9 * second_moment / 0.5**3
    m_beam = 7800.0 * 0.025 * 0.005 * 0.5
    m_eff = 0.5 + 33 / 140 * m_beam
    metrics = {m.label: m.value for m in at.metric}
    assert metrics["f₁ one-DOF, √(k/m_eff)/2π"] == f"{math.sqrt(k / m_eff) / (2 * math.pi):.6g} Hz"
    at.button(key="beam_to_sidebar").click().run()
    healthy(at)
    assert at.session_state["k"] == pytest.approx(k, rel=1e-12, abs=0)
    assert at.session_state["m"] == pytest.approx(m_eff, rel=1e-12, abs=0)


def test_beam_response_marks_the_sidebar_forcing(beams_page):
    at = beams_page
    at.selectbox(key="beam_ends").set_value("clamped-free").run()
    at.session_state["exact_values"] = True
    at.run()
    at.number_input(key="omega_exact").set_value(600.0).run()
    healthy(at)
    response = charts(at)["beam_receptance_chart"]
    names = [trace["name"] for trace in response["data"]]
    assert any("one-DOF" in name for name in names)  # driven and read at the tip
    marker = response["data"][-1]
    beam = beams.Beam.from_section(
        E=207e9, I=0.025 * 0.005**3 / 12, rho=7800.0, A=0.025 * 0.005, length=0.5
    )
    expected = abs(beams.receptance(beam, 600.0, x_out=0.5, x_in=0.5, zeta=0.02))
    assert decode(marker["y"])[0] == pytest.approx(expected, rel=1e-12, abs=0)
    assert "forcing ω = 600 rad/s" in marker["name"]


@pytest.mark.parametrize("shape", ["circle", "tube"])
def test_sections_and_a_bad_tube(beams_page, shape):
    at = beams_page
    at.selectbox(key="beam_section").set_value(shape).run()
    healthy(at)
    if shape == "tube":
        at.number_input(key="beam_di").set_value(25.0).run()
        assert len(at.warning) == 1 and "inner_diameter must be < outer_diameter" in shown(
            at.warning[0].value
        )
        at.number_input(key="beam_di").set_value(16.0).run()
    at.selectbox(key="beam_section").set_value("rectangle").run()
    healthy(at)


def test_the_apps_own_csv_is_identified_with_the_mass_its_header_states():
    """The Time page's CSV of the default system m = 2 kg, k = 8 N/m, c = 1 N·s/m, pasted: the
    fit gives ωₙ = √(k/m) = 2 rad/s and ζ = 0.125, and with the header's m = 2 kg, k = m ωₙ² =
    8 N/m and c = 2ζ√(km) = 1 N·s/m (with 1 kg both came out halved)."""
    from sdofweb.app import _exports as exports
    from sdofweb.app.parameters import Config

    config = Config()
    assert (config.m, config.k, config.c) == (2.0, 8.0, 1.0)
    text_csv = exports.time_series_csv(config.response(), config, "http://host/time_response")
    at = start(IDENTIFY)
    at.radio(key="source").set_value("paste").run()
    at.text_area(key="paste").input(text_csv.decode()).run()
    healthy(at)
    assert at.number_input(key="known_m").value == 2.0
    assert any("the file's header block says so" in c.value for c in at.caption)
    metrics = {metric.label: metric.value for metric in at.metric}
    k = float(metrics["stiffness k = m ωₙ²"].removesuffix(" N/m"))
    c = float(metrics["damping c = 2ζ√(km)"].removesuffix(" N·s/m"))
    assert k == pytest.approx(8.0, rel=1e-3, abs=0)
    assert c == pytest.approx(1.0, rel=1e-3, abs=0)


def test_header_values_read_only_the_blocks_own_lines():
    from sdofweb.app import _exports as exports

    block = (
        "# m = 2.5 kg\n# k = 1e3 N/m\n# c = nan N s/m\n# x0 = 1 kg\n# P0 = 3 N\nt,x\n# m = 9 kg\n"
    )
    assert exports.header_values(block) == {"m": 2.5, "k": 1000.0, "P0": 3.0}
    assert exports.header_values(b"\xff\xfe# m = 2 kg") == {}
    assert exports.header_values("t,x\n0,1\n") == {}
