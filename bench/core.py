"""Speed, memory and accuracy of the core's time responses, against a naive closed form and DOP853.

Run: ``python bench/core.py`` (about a minute). Prints three tables:

1. ms per call (median of repeats) of ``free_response`` and ``forced_response`` (x, v and a), of the
   naive textbook closed form for the same x, v and a, and of ``scipy.integrate.solve_ivp`` (DOP853,
   rtol 1e-10, atol 1e-12, ``t_eval`` at the N points), with the ratios measured in the same run;
2. the peak memory of one call at each N;
3. each method's worst normwise error against a 40-digit mpmath reference at 25 points, for the
   paper's Fig. 4.1.1 system and for two cases the textbook formulas are known to lose digits on.

The system timed is the paper's Fig. 4.1.1 oscillator (m = 2 kg, c = 1 N·s/m, k = 8 N/m, x0 = 0.3 m,
v0 = 0.5 m/s) driven by 10 N at 3 rad/s, over 0..30 s.
"""

from __future__ import annotations

import statistics
import time
import tracemalloc
from functools import partial

import mpmath
import numpy as np
from scipy.integrate import solve_ivp

import sdofweb as sw

M, C, K, X0, V0, P0, OMEGA, T_END = 2.0, 1.0, 8.0, 0.3, 0.5, 10.0, 3.0, 30.0


def naive_free(osc, x0, v0, t):
    """Textbook underdamped free response x, v, a (valid for 0 < ζ < 1 only)."""
    sigma, omega_d = osc.sigma, osc.omega_d
    decay, cosine, sine = np.exp(-sigma * t), np.cos(omega_d * t), np.sin(omega_d * t)
    a_cos, b_sin = x0, (v0 + sigma * x0) / omega_d
    x = decay * (a_cos * cosine + b_sin * sine)
    v = decay * (
        (omega_d * b_sin - sigma * a_cos) * cosine - (omega_d * a_cos + sigma * b_sin) * sine
    )
    a = -2.0 * sigma * v - omega_d**2 * x - sigma**2 * x
    return x, v, a


def naive_forced(osc, P0, omega, x0, v0, t):
    """Textbook transient + steady state, x_p = P0/k sin(ωt − ψ)/√((1 − β²)² + (2ζβ)²)."""
    beta, zeta, k = omega / osc.omega_n, osc.zeta, osc.k
    amplitude = P0 / k / np.sqrt((1 - beta**2) ** 2 + (2 * zeta * beta) ** 2)
    lag = np.arctan2(2 * zeta * beta, 1 - beta**2)
    x_free, v_free, a_free = naive_free(
        osc, x0 + amplitude * np.sin(lag), v0 - amplitude * omega * np.cos(lag), t
    )
    phase = omega * t - lag
    sine, cosine = np.sin(phase), np.cos(phase)
    return (
        x_free + amplitude * sine,
        v_free + amplitude * omega * cosine,
        a_free - amplitude * omega**2 * sine,
    )


def dop853_forced(osc, P0, omega, x0, v0, t):
    """The same forced response by numerical integration (DOP853, rtol 1e-10, atol 1e-12)."""

    def rhs(time_s, state):
        x, v = state
        return (v, (P0 * np.sin(omega * time_s) - osc.c * v - osc.k * x) / osc.m)

    solution = solve_ivp(
        rhs, (t[0], t[-1]), (x0, v0), method="DOP853", t_eval=t, rtol=1e-10, atol=1e-12
    )
    x, v = solution.y
    return x, v, (P0 * np.sin(omega * t) - osc.c * v - osc.k * x) / osc.m


def median_ms(function, n_points):
    """Median wall time of one call in ms, over enough repeats for about 0.3 s per method."""
    function()
    repeats = max(3, min(200, int(3e6 / n_points)))
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        samples.append(time.perf_counter() - start)
    return 1e3 * statistics.median(samples)


def peak_mb(function):
    """Peak traced memory of one call, in MB."""
    tracemalloc.start()
    function()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak / 1e6


def mp_reference(m, c, k, x0, v0, P0, omega, t):
    """x, v, a at the times t from the textbook forms in 40-digit arithmetic (distinct roots)."""
    mpmath.mp.dps = 40
    m, c, k, x0, v0, P0, omega = map(mpmath.mpf, (m, c, k, x0, v0, P0, omega))
    root = mpmath.sqrt(mpmath.mpc(c * c - 4 * m * k))
    s1, s2 = (-c + root) / (2 * m), (-c - root) / (2 * m)
    receptance = 1 / (k - m * omega**2 + 1j * c * omega)
    a_rest = x0 - P0 * receptance.imag
    b_rest = v0 - P0 * omega * receptance.real
    c1 = (b_rest - s2 * a_rest) / (s1 - s2)
    c2 = a_rest - c1
    rows = []
    for time_s in map(mpmath.mpf, t):
        e1, e2 = mpmath.exp(s1 * time_s), mpmath.exp(s2 * time_s)
        forcing = receptance * mpmath.exp(1j * omega * time_s)
        rows.append(
            (
                (c1 * e1 + c2 * e2).real + P0 * forcing.imag,
                (c1 * s1 * e1 + c2 * s2 * e2).real + P0 * omega * forcing.real,
                (c1 * s1**2 * e1 + c2 * s2**2 * e2).real - P0 * omega**2 * forcing.imag,
            )
        )
    return np.array(rows, dtype=float).T


def normwise_error(result, reference):
    """Worst over x, v, a of max|error| / max|reference|."""
    return max(
        float(np.max(np.abs(np.asarray(r) - ref)) / np.max(np.abs(ref)))
        for r, ref in zip(result, reference, strict=True)
    )


def main():
    osc = sw.Oscillator(m=M, c=C, k=K)
    print("Time per call, ms (median); ratios from the same run")
    header = (
        f"{'N':>8} {'free':>8} {'naive free':>10} {'forced':>8} {'naive forced':>12} "
        f"{'DOP853':>9} {'forced/naive':>12} {'DOP853/forced':>13}"
    )
    print(header)
    print("-" * len(header))
    memory = []
    for n_points in (1_000, 10_000, 100_000, 1_000_000):
        t = np.linspace(0.0, T_END, n_points)
        forced_call = partial(sw.forced_response, osc, P0=P0, omega=OMEGA, t=t, x0=X0, v0=V0)
        free = median_ms(partial(sw.free_response, osc, x0=X0, v0=V0, t=t), n_points)
        naive_f = median_ms(partial(naive_free, osc, X0, V0, t), n_points)
        forced = median_ms(forced_call, n_points)
        naive = median_ms(partial(naive_forced, osc, P0, OMEGA, X0, V0, t), n_points)
        dop = median_ms(partial(dop853_forced, osc, P0, OMEGA, X0, V0, t), 1e7)
        print(
            f"{n_points:>8} {free:>8.3f} {naive_f:>10.3f} {forced:>8.3f} {naive:>12.3f} "
            f"{dop:>9.2f} {forced / naive:>12.2f} {dop / forced:>13.1f}"
        )
        memory.append(
            (
                n_points,
                peak_mb(forced_call),
                peak_mb(partial(naive_forced, osc, P0, OMEGA, X0, V0, t)),
            )
        )

    print("\nPeak memory of one forced_response call (x, v, a, steady and transient: 9 outputs)")
    print(f"{'N':>8} {'forced MB':>10} {'naive MB':>9} {'outputs MB':>11}")
    for n_points, ours, naive in memory:
        print(f"{n_points:>8} {ours:>10.1f} {naive:>9.1f} {9 * 8 * n_points / 1e6:>11.1f}")

    print("\nWorst normwise error against mpmath (40 digits) at 25 points, worst of x, v, a")
    cases = (
        ("Fig. 4.1.1 driven, zeta=0.125, beta=1.5", 2.0, 1.0, 8.0, 3.0, 30.0),
        ("near critical, zeta=1-1e-12, beta=0.5", 2.0, 8.0 * (1 - 1e-12), 8.0, 1.0, 30.0),
        ("light-damping resonance, zeta=1e-9, beta=1", 2.0, 8e-9, 8.0, 2.0, 60.0),
    )
    print(f"{'case':<46} {'sdofweb':>9} {'naive':>9} {'DOP853':>9}")
    for label, m, c, k, omega, t_end in cases:
        case = sw.Oscillator(m=m, c=c, k=k)
        t = np.linspace(0.0, t_end, 25)
        reference = mp_reference(m, c, k, X0, V0, P0, omega, t)
        ours = sw.forced_response(case, P0=P0, omega=omega, t=t, x0=X0, v0=V0)
        errors = (
            normwise_error((ours.x, ours.v, ours.a), reference),
            normwise_error(naive_forced(case, P0, omega, X0, V0, t), reference),
            normwise_error(dop853_forced(case, P0, omega, X0, V0, t), reference),
        )
        print(f"{label:<46} " + " ".join(f"{e:>9.1e}" for e in errors))


if __name__ == "__main__":
    main()
