"""Generate the example free-decay records in sdofweb/data/ from known oscillators and seeded noise.

Run ``python bench/make_examples.py`` from the repository root to rewrite the CSV files and
``examples.json`` (their true parameters). The output is deterministic: the tests check that the
shipped files are exactly what this script writes.
"""

from __future__ import annotations

import json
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
]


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


def build() -> dict[str, str]:
    """The contents of every example file, keyed by file name (CSV files and examples.json)."""
    files = {spec["file"]: _csv(spec) for spec in SPECS}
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
    for name, text in build().items():
        (DATA / name).write_text(text, encoding="utf-8", newline="\n")
        print(f"wrote {DATA / name} ({len(text.encode()) / 1e3:.1f} kB)")


if __name__ == "__main__":
    main()
