"""Lab files for the tests: the real records of ``tests/data`` and files written from them in the
layouts the exporters document (phyphox, PASCO, Vernier, CASSY, Tracker, Arduino, MATLAB, WAV,
Excel), and an analysis independent of :mod:`sdofweb.identification` to check what is identified.

The independent analysis takes a hand-chosen window and gives:

* fd from the FFT peak of the Hann-windowed, zero-padded record (parabolic interpolation of the
  log magnitude around the peak bin);
* σ from a straight-line fit of the log of the Hilbert envelope (scipy.signal.hilbert, a period
  trimmed at both ends);
* δ, the logarithmic decrement, from the first and last crests found by scipy.signal.find_peaks:
  ζ = δ / √(4π² + δ²).
"""

from __future__ import annotations

import gzip
import io
import math
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from scipy import signal

DATA = Path(__file__).resolve().parent / "data"
#: A 1.47 m pendulum filmed in Tracker (x and y of the bob in m, 30 frames a second).
TRACKER = DATA / "tracker_pendulum_8047.txt"
#: A phone hung as a pendulum swinging in an ellipse (phyphox "Acceleration with g", Raw Data).
PHYPHOX = DATA / "phyphox_spherical_pendulum_raw.csv"
#: A LabVIEW Measurement file: two channels, decimal commas, times from X0 and Delta_X.
LVM = DATA / "labview_short.lvm"


def tracker_columns() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """t (s), x (m) and y (m) of the Tracker record."""
    table = np.loadtxt(TRACKER, skiprows=1)
    return table[:, 0], table[:, 1], table[:, 2]


@dataclass(frozen=True)
class Independent:
    """ζ and fn from the FFT peak, the Hilbert envelope and the log decrement."""

    f_d: float
    zeta_envelope: float
    zeta_decrement: float

    @property
    def f_n(self) -> float:
        return self.f_d / math.sqrt(1.0 - self.zeta_envelope**2)


def independent(t: np.ndarray, y: np.ndarray, t_start: float, t_end: float) -> Independent:
    """The independent estimates over [t_start, t_end]."""
    keep = (t >= t_start) & (t <= t_end)
    t, y = t[keep], y[keep] - np.mean(y[keep])
    step = float(np.median(np.diff(t)))
    grid = t[0] + step * np.arange(int((t[-1] - t[0]) / step) + 1)
    y = np.interp(grid, t, y)
    size = 2 ** math.ceil(math.log2(y.size)) * 16
    magnitude = np.abs(np.fft.rfft(y * np.hanning(y.size), size))
    frequencies = np.fft.rfftfreq(size, step)
    k = int(np.argmax(magnitude[1:])) + 1
    a, b, c = np.log(magnitude[k - 1 : k + 2])
    f_d = frequencies[k] + 0.5 * (a - c) / (a - 2 * b + c) * (frequencies[1] - frequencies[0])
    period = round(1.0 / (f_d * step))
    envelope = np.abs(signal.hilbert(y))[period:-period]
    slope = np.polyfit(grid[period:-period], np.log(envelope), 1)[0]
    sigma = -slope
    omega_d = 2 * math.pi * f_d
    zeta_envelope = sigma / math.hypot(sigma, omega_d)
    crests, _ = signal.find_peaks(y, distance=max(int(0.7 * period), 1))
    cycles = crests.size - 1
    delta = math.log(y[crests[0]] / y[crests[-1]]) / cycles
    zeta_decrement = delta / math.sqrt(4 * math.pi**2 + delta**2)
    return Independent(f_d, zeta_envelope, zeta_decrement)


# Files written in the exporters' documented layouts from the Tracker record -------------------


def _number(value: float, comma: bool, digits: int = 6) -> str:
    text = f"{value:.{digits}g}"
    return text.replace(".", ",") if comma else text


def pasco_runs(t: np.ndarray, x: np.ndarray, *, second_run_end: float = 100.0) -> bytes:
    """PASCO Capstone's CSV: a byte-order mark, ";" and decimal commas, two runs side by side,
    the second shorter (empty cells ";;" where it has ended). Run #2 is the first part of the
    record with the sign turned (the bob filmed from behind): the same ζ and fn."""
    short = t <= second_run_end
    lines = ["Time (s) Run #1;Position (m) Run #1;Time (s) Run #2;Position (m) Run #2"]
    for i in range(t.size):
        first = f"{_number(t[i], True)};{_number(x[i], True)}"
        second = f"{_number(t[i], True)};{_number(-x[i], True)}" if short[i] else ";"
        lines.append(f"{first};{second}")
    return ("\ufeff" + "\r\n".join(lines) + "\r\n").encode("utf-8")


def graphical_analysis(t: np.ndarray, x: np.ndarray) -> bytes:
    """Vernier Graphical Analysis' CSV: ``Latest: Time (s)``, ``Latest: Position (m)``."""
    lines = ['"Latest: Time (s)","Latest: Position (m)"']
    lines += [f"{a:.5f},{b:.6f}" for a, b in zip(t, x, strict=True)]
    return ("\n".join(lines) + "\n").encode()


def cmbl(t: np.ndarray, x: np.ndarray, *, compress: bool = False) -> bytes:
    """Logger Pro's .cmbl: XML of data sets, each column's cells one number a line."""

    def column(name: str, units: str, values: np.ndarray) -> str:
        cells = "\n".join(f"{v:.6g}" for v in values)
        return (
            f"<DataColumn><DataObjectName>{name}</DataObjectName><ColumnUnits>{units}"
            f"</ColumnUnits><ColumnCells>\n{cells}\n</ColumnCells></DataColumn>"
        )

    text = (
        '<?xml version="1.0" encoding="UTF-8"?>\n<Document><FileFormat>LoggerPro 3.16'
        "</FileFormat><DataSet><DataSetName>Run 1</DataSetName>"
        + column("Time", "s", t)
        + column("Position", "m", x)
        + "</DataSet></Document>\n"
    )
    raw = text.encode()
    return gzip.compress(raw) if compress else raw


def cassy(t: np.ndarray, x: np.ndarray) -> bytes:
    """CASSY Lab's text export: settings lines (``MIN=``, ``MAX=``), ``t / s`` names, tab, decimal
    comma."""
    lines = [
        "MIN=0",
        "MAX=150",
        "DEC=3",
        "t / s\ts_A1 / m",
    ]
    lines += [f"{_number(a, True)}\t{_number(b, True)}" for a, b in zip(t, x, strict=True)]
    return ("\r\n".join(lines) + "\r\n").encode("cp1252")


def tracker_marked(t: np.ndarray, x: np.ndarray, y: np.ndarray, *, comma: bool = False) -> bytes:
    """Tracker's table as exported: the ``mass_A`` line, ``t x y`` tab-separated, frames not
    marked left empty (``t<TAB><TAB>``) for 5 frames in the middle and 20 at the end."""
    lines = ["mass_A", "t\tx\ty"]
    for i in range(t.size):
        unmarked = 2000 <= i < 2005 or i >= t.size - 20
        cells = "\t" if unmarked else f"{_number(x[i], comma, 8)}\t{_number(y[i], comma, 8)}"
        lines.append(f"{_number(t[i], comma, 8)}\t{cells}")
    return ("\n".join(lines) + "\n").encode()


def arduino_millis(t: np.ndarray, x: np.ndarray, header: str | None = "millis,x") -> bytes:
    """An Arduino logger's serial output: integer ``millis()`` stamps and a reading."""
    lines = [header] if header else []
    lines += [f"{round(a * 1000)},{b:.5f}" for a, b in zip(t, x, strict=True)]
    return ("\n".join(lines) + "\n").encode()


def phyphox_layout(path: Path, delimiter: str, comma: bool) -> bytes:
    """The phyphox CSV rewritten in one of its export layouts (delimiter and decimal mark)."""
    rows = path.read_text().splitlines()
    out = [rows[0].replace(",", delimiter)]
    for row in rows[1:]:
        cells = row.split(",")
        out.append(delimiter.join(c.replace(".", ",") if comma else c for c in cells))
    return ("\n".join(out) + "\n").encode()


def phyphox_zip(path: Path = PHYPHOX, *, padded_buffer: bool = True) -> bytes:
    """phyphox's "CSV (zip)" export: one CSV per buffer and a ``meta/`` folder. With
    ``padded_buffer`` a second, shorter buffer is in its own file and the raw data's last rows are
    ``NaN``-padded, as phyphox writes buffers of unequal length."""
    raw = path.read_text()
    lines = raw.splitlines()
    header, rows = lines[0], lines[1:]
    if padded_buffer:
        rows = rows + [",".join(["NaN"] * 5)] * 7
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as out:
        out.writestr("Raw Data.csv", "\n".join([header, *rows]) + "\n")
        out.writestr(
            "meta/device.csv",
            '"property","value"\n"deviceModel","Pixel"\n"deviceBrand","google"\n',
        )
        out.writestr(
            "meta/time.csv",
            '"event","experiment time","system time","system time text"\n'
            '"START",0.000000000E0,1.645353925E9,"2022-02-20 12:05:25.000 UTC+01:00"\n',
        )
    return archive.getvalue()


def mat_struct(t: np.ndarray, x: np.ndarray) -> bytes:
    """A MATLAB .mat (v5) holding a struct ``run`` with fields ``t`` and ``x`` and a sample rate."""
    from scipy.io import savemat

    out = io.BytesIO()
    savemat(out, {"run": {"t": t, "x": x, "units": "m"}})
    return out.getvalue()


def wav(x: np.ndarray, rate: int) -> bytes:
    """A 16-bit WAV of ``x`` scaled to the card's range."""
    from scipy.io import wavfile

    out = io.BytesIO()
    wavfile.write(out, rate, np.round(x / np.max(np.abs(x)) * 30000).astype(np.int16))
    return out.getvalue()


def xlsx(t: np.ndarray, x: np.ndarray) -> bytes:
    """An Excel workbook (phyphox's default export is one), a header row and two columns
    (written with openpyxl, the app extra's: the test is skipped on an install of the core)."""
    openpyxl = pytest.importorskip("openpyxl", reason="writing an .xlsx needs openpyxl")

    book = openpyxl.Workbook()
    sheet = book.active
    sheet.append(["Time (s)", "Position (m)"])
    for a, b in zip(t, x, strict=True):
        sheet.append([float(a), float(b)])
    out = io.BytesIO()
    book.save(out)
    return out.getvalue()
