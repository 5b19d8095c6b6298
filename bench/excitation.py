"""Time the exact sampled response to a forcing: ms per call for 1e3 to 1e5 samples.

Run with ``python bench/excitation.py``. Prints the median of repeated calls and the fastest call
(the fastest shows the cost on an idle machine when other work shares the cores).
"""

from __future__ import annotations

import statistics
import time

import numpy as np

import sdofweb as sw
from sdofweb import excitation as ex


def timings(call, repeats: int = 31) -> tuple[float, float]:
    """Median and fastest wall time of ``call()`` over ``repeats`` runs, in ms."""
    call()  # warm up
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times), 1e3 * min(times)


def main() -> None:
    cases = {
        "underdamped": sw.Oscillator(m=2.0, c=1.0, k=8.0),
        "critical": sw.Oscillator.from_zeta(m=2.0, k=8.0, zeta=1.0),
        "overdamped": sw.Oscillator.from_zeta(m=2.0, k=8.0, zeta=3.0),
    }
    header = ("samples", "regime", "response median", "fastest", "random_force", "square_wave")
    print("{:>8} {:>12} {:>16} {:>8} {:>13} {:>12}   (ms)".format(*header))
    for samples in (1_000, 10_000, 100_000):
        t = np.linspace(0.0, 100.0, samples)
        bandwidth = 0.2 * (samples - 1) / 100.0
        noise = ex.random_force(t, rms=1.0, bandwidth=bandwidth, seed=1)
        make_noise, _ = timings(lambda t=t, b=bandwidth: ex.random_force(t, rms=1.0, bandwidth=b))
        make_square, _ = timings(lambda t=t: ex.square_wave(t, amplitude=1.0, period=5.0))
        for regime, osc in cases.items():
            median, fastest = timings(lambda o=osc, f=noise: ex.excitation_response(o, f))
            row = (samples, regime, median, fastest, make_noise, make_square)
            print("{:>8} {:>12} {:>16.3f} {:>8.3f} {:>13.3f} {:>12.3f}".format(*row))


if __name__ == "__main__":
    main()
