"""How often identification refuses, warns or accepts: records of noise against free decays.

Run: ``python bench/noise_or_decay.py [records per population]`` (100 by default, about two
minutes). Each population is seeded. A noise record "accepted" (a ζ with no warning) is a false
accept; a free decay refused is a false refusal. The table also gives, for accepted decays, the
95th percentile of |ζ − ζ_true| / standard error (about 2 if the standard errors are right).

Noise: low-pass-filtered normal noise (a 5-, 20- or 80-point moving mean, 2 ms steps; the
20-point one with the issue's seeds 1000 to 1099), white noise, two undamped tones (frequency
ratio 1.03 to 1.4, 1 to 5 beats, 10 to 60 samples a cycle), a random walk, and random vibration
(an oscillator driven by white noise: it oscillates but does not decay).

Free decays: ζ 0.002 to 0.2, 8 to 200 samples a cycle, 3 to 60 cycles (to 0.3 to 1.5 times
the time the envelope takes to fall to 1 %), amplitude 1e-3 to 1e3 with an offset, and noise
1/20 to 1/2000 of the amplitude: white, or coloured by a 3-point moving sum (a sensor's filter);
then the same with noise 1/5 to 1/20 of the amplitude, where refusals begin.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable

import numpy as np

from sdofweb.identification import identify_free_decay

DT = 0.002


def filtered_noise(rng: np.random.Generator, length: int) -> tuple[np.ndarray, np.ndarray]:
    x = np.convolve(rng.standard_normal(2000 + length), np.ones(length) / length, "valid")
    return np.arange(x.size) * DT, x


def white_noise(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    return np.arange(2000) * DT, rng.standard_normal(2000)


def two_tones(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    low = rng.uniform(10, 100)
    ratio = rng.uniform(1.03, 1.4)
    dt = 2 * math.pi / low / rng.uniform(10, 60)
    beat = 2 * math.pi / (low * (ratio - 1))
    n = min(max(int(rng.uniform(1.0, 5.0) * beat / dt), 200), 20_000)
    t = np.arange(n) * dt
    y = np.cos(low * t + rng.uniform(0, 6)) + rng.uniform(0.3, 1.0) * np.cos(
        ratio * low * t + rng.uniform(0, 6)
    )
    return t, y + rng.normal(0, 1e-3, n)


def random_walk(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    return np.arange(2000) * DT, np.cumsum(rng.standard_normal(2000))


def random_vibration(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    zeta, omega_n = rng.uniform(0.01, 0.1), rng.uniform(20, 100)
    radius = math.exp(-zeta * omega_n * DT)
    angle = omega_n * math.sqrt(1 - zeta**2) * DT
    drive = rng.standard_normal(6000)
    y = np.zeros(6000)
    for i in range(2, 6000):  # the exact discrete oscillator driven by white noise
        y[i] = 2 * radius * math.cos(angle) * y[i - 1] - radius**2 * y[i - 2] + drive[i]
    return np.arange(4000) * DT, y[2000:]


def free_decay(rng: np.random.Generator, snr: tuple[float, float], coloured: bool):
    zeta = math.exp(rng.uniform(math.log(0.002), math.log(0.2)))
    per_cycle = math.exp(rng.uniform(math.log(8), math.log(200)))
    omega_n = rng.uniform(5, 200)
    omega_d = omega_n * math.sqrt(1 - zeta**2)
    to_one_percent = math.log(100) / (zeta * omega_n) * omega_d / (2 * math.pi)
    cycles = min(max(3.0, to_one_percent * rng.uniform(0.3, 1.5)), 60.0)
    dt = 2 * math.pi / omega_d / per_cycle
    t = np.arange(max(40, int(cycles * per_cycle))) * dt
    amplitude = math.exp(rng.uniform(math.log(1e-3), math.log(1e3)))
    y = amplitude * np.exp(-zeta * omega_n * t) * np.cos(omega_d * t - rng.uniform(-3, 3))
    y += rng.normal(0, 3 * amplitude)
    ratio = math.exp(rng.uniform(*np.log(snr)))
    noise = rng.standard_normal(t.size + 2)
    noise = np.convolve(noise, np.ones(3) / math.sqrt(3), "valid") if coloured else noise[:-2]
    return t, y + amplitude / ratio * noise, zeta


NOISE: dict[str, Callable] = {
    "filtered noise, 5-point mean": lambda rng: filtered_noise(rng, 5),
    "filtered noise, 20-point (issue)": lambda rng: filtered_noise(rng, 20),
    "filtered noise, 80-point mean": lambda rng: filtered_noise(rng, 80),
    "white noise": white_noise,
    "two undamped tones": two_tones,
    "random walk": random_walk,
    "random vibration": random_vibration,
}
DECAYS: dict[str, Callable] = {
    "decays, white noise SNR 20-2000": lambda rng: free_decay(rng, (20, 2000), False),
    "decays, coloured noise SNR 20-2000": lambda rng: free_decay(rng, (20, 2000), True),
    "decays, white noise SNR 5-20": lambda rng: free_decay(rng, (5, 20), False),
}


def verdict(t: np.ndarray, y: np.ndarray):
    """("refused" | "warned" | "accepted", the identification or None)."""
    try:
        result = identify_free_decay(t, y)
    except ValueError:
        return "refused", None
    return ("warned" if result.warnings else "accepted"), result


def main() -> None:
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    with open("/proc/loadavg") as handle:
        print(f"{count} records per population, load average {handle.read().split()[0]}")
    print(f"{'population':36} {'refused':>8} {'warned':>7} {'accepted':>9}  {'p95 |err|/se':>12}")
    for name, make in {**NOISE, **DECAYS}.items():
        tally = {"refused": 0, "warned": 0, "accepted": 0}
        errors = []
        for seed in range(count):
            # The filtered noise: np.random.default_rng(1000 + i), the others by name.
            first = 1000 if "issue" in name else sum(map(ord, name))
            record = make(np.random.default_rng(first + seed))
            outcome, result = verdict(*record[:2])
            tally[outcome] += 1
            if name in DECAYS and result is not None:
                errors.append(abs(result.fit.zeta - record[2]) / result.fit.zeta_se)
        spread = f"{np.percentile(errors, 95):.2f}" if errors else "—"
        shares = [f"{100 * tally[k] / count:.0f} %" for k in ("refused", "warned", "accepted")]
        print(f"{name:36} {shares[0]:>8} {shares[1]:>7} {shares[2]:>9}  {spread:>12}")


if __name__ == "__main__":
    main()
