"""Generate the example free-decay records in sdofweb/data/ from known oscillators and seeded noise.

Run ``python bench/make_examples.py`` from the repository root to rewrite the CSV files and
``examples.json`` (their true parameters). The output is deterministic: the tests check that the
shipped files are exactly what this script writes.
"""

from __future__ import annotations

import io
import json
import zipfile
from pathlib import Path

import numpy as np

import sdofweb as sw
from sdofweb.elements import STANDARD_GRAVITY

DATA = Path(__file__).resolve().parent.parent / "sdofweb" / "data"

#: The example systems, how they are measured and how their files are written.
SPECS = [
    {
        "name": "rig-displacement",
        "title": "Lab rig: displacement of a lightly damped mass on springs",
        "description": "A 2.5 kg mass on springs, released from 4 mm; displacement laser, 500 Hz.",
        "file": "rig_displacement.csv",
        "m": 2.5,
        "k": 4000.0,
        "zeta": 0.02,
        "x0": 0.004,
        "v0": 0.0,
        "sample_rate": 500.0,
        "duration": 3.0,
        "seed": 20260601,
        "read_options": {
            "time_column": "time_s",
            "value_column": "displacement_mm",
            "quantity": "displacement",
            "time_unit": "s",
            "value_unit": "mm",
        },
        "noise_std": 0.02,  # mm
        "offset": 0.0,
    },
    {
        "name": "phone-accelerometer",
        "title": "Phone accelerometer on a sprung board, in g with gravity",
        "description": (
            "A phone on a 0.8 kg board on springs, lifted 10 mm and let go; the z axis reads 1 g "
            "of gravity on top of the motion. Semicolons and decimal commas, time in ms, 100 Hz."
        ),
        "file": "phone_accelerometer.csv",
        "m": 0.8,
        "k": 300.0,
        "zeta": 0.05,
        "x0": 0.01,
        "v0": 0.0,
        "sample_rate": 100.0,
        "duration": 5.0,
        "seed": 20260602,
        "read_options": {
            "time_column": "time_ms",
            "value_column": "az_g",
            "quantity": "acceleration",
            "time_unit": "ms",
            "value_unit": "g",
        },
        "noise_std": 0.004,  # g
        "offset": 1.0,  # g
    },
    {
        "name": "vibrometer-velocity",
        "title": "Laser vibrometer: velocity of a struck stiff mount",
        "description": (
            "A 0.2 kg mount struck to 0.2 m/s; vibrometer velocity in mm/s, 2 kHz, "
            "tab-separated, no header."
        ),
        "file": "vibrometer_velocity.csv",
        "m": 0.2,
        "k": 20000.0,
        "zeta": 0.01,
        "x0": 0.0,
        "v0": 0.2,
        "sample_rate": 2000.0,
        "duration": 0.6,
        "seed": 20260603,
        "read_options": {
            "time_column": 0,
            "value_column": 1,
            "quantity": "velocity",
            "time_unit": "s",
            "value_unit": "mm/s",
        },
        "noise_std": 1.0,  # mm/s
        "offset": 0.0,
    },
    {
        "name": "phone-pendulum-zip",
        "title": "phyphox zip: a phone swinging on a 0.5 m string",
        "description": (
            "A 0.2 kg phone hung on a 0.5 m string, held still for 3 s, then released from "
            "5 cm; phyphox's CSV (zip) export of Acceleration with g at 50 Hz: x along the "
            "swing, y along the string (gravity and the pull at twice the swing's frequency), "
            "z across."
        ),
        "file": "phone_pendulum.zip",
        "m": 0.2,
        "k": 0.2 * STANDARD_GRAVITY / 0.5,  # m g / L: the pendulum's stiffness
        "zeta": 0.01,
        "x0": 0.05,
        "v0": 0.0,
        "length": 0.5,
        "rest": 3.0,
        "sample_rate": 50.0,
        "duration": 36.0,
        "seed": 20260604,
        "read_options": {},
        "noise_std": 0.02,  # m/s²
        "offset": STANDARD_GRAVITY,
    },
    {
        "name": "pasco-two-runs",
        "title": "PASCO Capstone: two runs of a cart between springs",
        "description": (
            "A 0.5 kg cart between springs on a track, a motion sensor at 50 Hz, released twice "
            "(from 8 cm and 5 cm); Capstone's CSV export with both runs side by side, the second "
            "shorter: semicolons, decimal commas and a byte-order mark."
        ),
        "file": "pasco_two_runs.csv",
        "m": 0.5,
        "k": 20.0,
        "zeta": 0.03,
        "x0": 0.08,
        "v0": 0.0,
        "run_x0": [0.08, 0.05],
        "run_durations": [20.0, 12.0],
        "sample_rate": 50.0,
        "duration": 20.0,
        "seed": 20260605,
        "read_options": {"value_column": "Position (m) Run #1"},
        "noise_std": 0.0005,  # m
        "offset": 0.45,  # m: the cart's rest position from the sensor
    },
]


def _phyphox_zip(spec: dict) -> bytes:
    """phyphox's "CSV (zip)" export of a phone hung as a pendulum of length L: Raw Data.csv (x
    along the swing, y along the string: g plus the centripetal L θ'², twice a swing; z across),
    held still for the first seconds, then swinging down into the sensor's noise; a meta folder."""
    osc = sw.Oscillator.from_zeta(m=spec["m"], k=spec["k"], zeta=spec["zeta"])
    rate, rest = spec["sample_rate"], spec["rest"]
    t = np.arange(round(spec["duration"] * rate) + 1) / rate
    moving = np.clip(t - rest, 0.0, None)
    motion = sw.free_response(osc, x0=spec["x0"], v0=spec["v0"], t=moving)
    held = t < rest
    arc_a = np.where(held, 0.0, motion.a)
    theta_rate = np.where(held, 0.0, motion.v / spec["length"])
    rng = np.random.default_rng(spec["seed"])
    noise = spec["noise_std"]
    ax = -arc_a + rng.normal(0.0, noise, t.size)
    ay = STANDARD_GRAVITY + spec["length"] * theta_rate**2 + rng.normal(0.0, noise, t.size)
    az = rng.normal(0.0, noise, t.size)
    absolute = np.sqrt(ax**2 + ay**2 + az**2)
    header = (
        '"Time (s)","Acceleration x (m/s^2)","Acceleration y (m/s^2)",'
        '"Acceleration z (m/s^2)","Absolute acceleration (m/s^2)"'
    )
    rows = [
        ",".join(f"{value:.6E}" for value in row)
        for row in zip(t, ax, ay, az, absolute, strict=True)
    ]
    members = {
        "Raw Data.csv": header + "\n" + "\n".join(rows) + "\n",
        "meta/device.csv": '"property","value"\n"deviceModel","phone"\n',
        "meta/time.csv": '"event","experiment time"\n"START",0.000000000E0\n',
    }
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as out:
        for name, text in members.items():
            out.writestr(zipfile.ZipInfo(name, date_time=(2026, 6, 1, 12, 0, 0)), text)
    return archive.getvalue()


def _pasco_runs(spec: dict) -> bytes:
    """PASCO Capstone's CSV of two runs side by side: a byte-order mark, ";" and decimal commas,
    the second run shorter (its cells empty after it ends)."""
    osc = sw.Oscillator.from_zeta(m=spec["m"], k=spec["k"], zeta=spec["zeta"])
    rate = spec["sample_rate"]
    rng = np.random.default_rng(spec["seed"])
    runs = []
    for x0, duration in zip(spec["run_x0"], spec["run_durations"], strict=True):
        t = np.arange(round(duration * rate) + 1) / rate
        x = sw.free_response(osc, x0=x0, v0=0.0, t=t).x + spec["offset"]
        runs.append((t, x + rng.normal(0.0, spec["noise_std"], t.size)))
    names = []
    for number in range(1, len(runs) + 1):
        names += [f"Time (s) Run #{number}", f"Position (m) Run #{number}"]
    lines = [";".join(names)]
    for i in range(max(t.size for t, _ in runs)):
        cells = []
        for t, x in runs:
            cells += [f"{t[i]:.2f}", f"{x[i]:.4f}"] if i < t.size else ["", ""]
        lines.append(";".join(cells).replace(".", ","))
    return ("\ufeff" + "\r\n".join(lines) + "\r\n").encode("utf-8")


def _csv(spec: dict) -> str:
    osc = sw.Oscillator.from_zeta(m=spec["m"], k=spec["k"], zeta=spec["zeta"])
    t = np.arange(round(spec["duration"] * spec["sample_rate"]) + 1) / spec["sample_rate"]
    motion = sw.free_response(osc, x0=spec["x0"], v0=spec["v0"], t=t)
    rng = np.random.default_rng(spec["seed"])
    noise = spec["noise_std"]
    if spec["name"] == "rig-displacement":
        x = 1e3 * motion.x + rng.normal(0.0, noise, t.size)
        rows = [f"{ti:.3f},{xi:.5f}" for ti, xi in zip(t, x, strict=True)]
        return "time_s,displacement_mm\n" + "\n".join(rows) + "\n"
    if spec["name"] == "phone-accelerometer":
        az = motion.a / STANDARD_GRAVITY + spec["offset"] + rng.normal(0.0, noise, t.size)
        ax, ay = rng.normal(0.0, noise, (2, t.size))
        rows = [
            f"{1e3 * ti:.0f};{a:.4f};{b:.4f};{c:.4f}".replace(".", ",")
            for ti, a, b, c in zip(t, ax, ay, az, strict=True)
        ]
        return "time_ms;ax_g;ay_g;az_g\n" + "\n".join(rows) + "\n"
    v = 1e3 * motion.v + rng.normal(0.0, noise, t.size)
    return "\n".join(f"{ti:.4f}\t{vi:.3f}" for ti, vi in zip(t, v, strict=True)) + "\n"


#: The examples written as bytes (a zip, a file with a byte-order mark), by name.
BINARY = {"phone-pendulum-zip": _phyphox_zip, "pasco-two-runs": _pasco_runs}


def build() -> dict[str, str | bytes]:
    """The contents of every example file, keyed by file name (text, or bytes for the zip and the
    PASCO file, and examples.json)."""
    files: dict[str, str | bytes] = {
        spec["file"]: BINARY[spec["name"]](spec) if spec["name"] in BINARY else _csv(spec)
        for spec in SPECS
    }
    catalogue = []
    for spec in SPECS:
        osc = sw.Oscillator.from_zeta(m=spec["m"], k=spec["k"], zeta=spec["zeta"])
        entry = dict(spec)
        entry.update(c=osc.c, omega_n=osc.omega_n, omega_d=osc.omega_d, f_n=osc.f_n)
        catalogue.append(entry)
    files["examples.json"] = (
        json.dumps({"examples": catalogue}, indent=2, ensure_ascii=False) + "\n"
    )
    return files


def main() -> None:
    DATA.mkdir(exist_ok=True)
    for name, contents in build().items():
        raw = contents if isinstance(contents, bytes) else contents.encode("utf-8")
        (DATA / name).write_bytes(raw)
        print(f"wrote {DATA / name} ({len(raw) / 1e3:.1f} kB)")


if __name__ == "__main__":
    main()
