"""A long upload is read and fitted within a bounded memory: numpy's C parser a block at a time,
not Python strings for every line and cell, and a decimated fit beyond MAX_FIT_SAMPLES."""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

from sdofweb import lab, readers

# Measured on a 900,000-row, 15.6 MB record (load average 10 to 14 on two cores), peak RSS
# (VmHWM) above the process's once the bytes are read: 500 MB and 7.7 s of CPU for the read
# alone with the line-by-line reader, 77 MB and 0.9 s with the block reader; read, column,
# window and fit 517 MB and 16 s before, 124 to 170 MB and 2.6 s after.
PEAK_ABOVE_IMPORTS_MB = 260

_SCRIPT = textwrap.dedent(
    """
    import sys
    import sdofweb


    def peak_kb():
        for line in open("/proc/self/status"):
            if line.startswith("VmHWM"):
                return int(line.split()[1])


    data = open(sys.argv[1], "rb").read()
    base = peak_kb()
    found = sdofweb.identify_file(data, file_name="long.csv")
    fit = found.result.identification.fit
    print(peak_kb() - base, fit.zeta, fit.f_n, found.result.record.t.size)
    """
)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc/self/status")
def test_a_900k_row_upload_is_read_and_fitted_in_bounded_memory(tmp_path):
    t = np.arange(900_000) / 10_000.0
    w = 2 * np.pi * 7.843
    y = 3.0 * np.exp(-0.002 * w * t) * np.cos(w * t)
    y += 0.003 * np.random.default_rng(1).standard_normal(t.size)
    path = tmp_path / "long.csv"
    with path.open("w") as handle:
        handle.write("time (s),x (mm)\n")
        np.savetxt(handle, np.column_stack([t, y]), fmt=["%.4f", "%.6f"], delimiter=",")
    done = subprocess.run(
        [sys.executable, "-c", _SCRIPT, str(path)],
        capture_output=True,
        text=True,
        timeout=600,
        check=True,
    )
    grown_kb, zeta, f_n, samples = done.stdout.split()
    print("peak RSS above the bytes read (MB):", int(grown_kb) / 1024)
    assert int(grown_kb) / 1024 < PEAK_ABOVE_IMPORTS_MB
    assert float(zeta) == pytest.approx(0.002, rel=0.01, abs=0)
    # 7.843 Hz is the damped frequency; fn = fd / sqrt(1 - ζ²) is 4 ppm above it.
    assert float(f_n) == pytest.approx(7.843, rel=1e-4, abs=0)
    assert int(samples) <= lab.MAX_FIT_SAMPLES


def _slow(text, monkeypatch):
    monkeypatch.setattr(readers, "_fast_table", lambda _: None)
    try:
        return readers.read_dataset(text)
    finally:
        monkeypatch.undo()


def _layouts():
    t = np.arange(400) * 0.01
    y = np.exp(-0.3 * t) * np.cos(2 * np.pi * 1.3 * t)
    a = -y * 40.0
    comma = [f"{u:.3f},{v:.6f},{w:.5f}" for u, v, w in zip(t, y, a, strict=True)]
    padded = comma[:300] + [f"{u:.3f},{v:.6f},NaN" for u, v in zip(t[300:], y[300:], strict=True)]
    yield "comma", "Time (s),x (m),a (m/s^2)\n" + "\n".join(comma) + "\n"
    yield "crlf", "Time (s),x (m),a (m/s^2)\r\n" + "\r\n".join(comma)
    yield "nan padding", "Time (s),x (m),a (m/s^2)\n" + "\n".join(padded)
    yield (
        "semicolon decimal comma",
        "\ufeffZeit (s);x (m);a (m/s^2)\n"
        + "\n".join(line.replace(",", ";").replace(".", ",") for line in comma),
    )
    yield (
        "tab with header block",
        "# logger\nrate\t100 Hz\n\ntime (s)\tx (m)\ta (g)\n"
        + "\n".join(line.replace(",", "\t") for line in comma),
    )
    yield "phyphox quoted header", '"Time (s)","x (m)","a (m/s^2)"\n' + "\n".join(comma)
    yield "spaces, no header", "\n".join(line.replace(",", "   ") for line in comma)
    yield (
        "millis",
        "millis,angle (deg)\n"
        + "\n".join(f"{round(u * 1000)},{v * 30:.4f}" for u, v in zip(t, y, strict=True)),
    )


@pytest.mark.parametrize(("layout", "text"), list(_layouts()), ids=[n for n, _ in _layouts()])
def test_the_block_reader_reads_what_the_line_reader_reads(layout, text, monkeypatch):
    assert readers._fast_table(text) is not None, layout  # the fast path is taken
    fast = readers.read_dataset(text)
    slow = _slow(text, monkeypatch)
    assert fast.format == slow.format
    assert fast.notes == slow.notes
    assert [c.name for c in fast.channels] == [c.name for c in slow.channels]
    for mine, theirs in zip(fast.channels, slow.channels, strict=True):
        assert mine.unit == theirs.unit and mine.time_name == theirs.time_name
        np.testing.assert_array_equal(mine.t, theirs.t)
        np.testing.assert_array_equal(mine.y, theirs.y)


@pytest.mark.parametrize(
    "tail",
    ["\n1.000,abc,2", "\n1.000,,2", "\nend of record", '\n"1.0","2.0","3.0"'],
    ids=["text cell", "empty cell", "trailer", "quotes"],
)
def test_what_the_block_reader_cannot_read_goes_line_by_line(tail, monkeypatch):
    _, text = next(_layouts())
    text = text.rstrip("\n") + tail
    assert readers._fast_table(text) is None
    try:
        expected = _slow(text, monkeypatch)
    except ValueError as error:
        with pytest.raises(ValueError) as raised:
            readers.read_dataset(text)
        assert str(raised.value) == str(error)
    else:
        assert readers.read_dataset(text).notes == expected.notes


def test_a_long_record_is_decimated_and_said_so_with_the_same_zeta_and_fn():
    rate, f, zeta = 5000.0, 3.1, 0.004
    t = np.arange(600_000) / rate
    w = 2 * np.pi * f
    y = np.exp(-zeta * w * t) * np.cos(w * np.sqrt(1 - zeta**2) * t)
    y += 0.002 * np.random.default_rng(3).standard_normal(t.size)
    record = lab.channel_record(readers.Channel("x (mm)", t, y, "mm", "t (s)"))
    assert record.t.size <= lab.MAX_FIT_SAMPLES
    assert record.sample_rate / f >= lab.DECIMATED_SAMPLES_PER_CYCLE
    (note,) = record.notes
    assert "600,000 samples" in note and "decimated by 3" in note
    fit = lab.identify_record(record).identification.fit
    assert fit.zeta == pytest.approx(zeta, rel=0.01, abs=0)
    # fn = fd / sqrt(1 - ζ²), both set above.
    assert fit.f_n == pytest.approx(f, rel=1e-5, abs=0)


def test_a_long_record_with_few_samples_a_cycle_is_not_decimated():
    rate, f = 1000.0, 20.0  # 50 samples a cycle: halving would leave 25 < 40
    t = np.arange(250_000) / rate
    y = np.exp(-0.01 * t) * np.cos(2 * np.pi * f * t)
    record = lab.channel_record(readers.Channel("x (m)", t, y, "m", "t (s)"))
    assert record.t.size == t.size and record.notes == ()
