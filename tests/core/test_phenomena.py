"""Damping regimes, root locus, decrement, the return challenge, beats and resonance build-up."""

import math

import mpmath
import numpy as np
import pytest
from numpy.testing import assert_allclose

import sdofweb as sw
from sdofweb.phenomena import (
    beat_envelope,
    beat_period,
    buildup_time,
    damping_regimes,
    extrema,
    fastest_return_zeta,
    log_decrement_reading,
    resonance_envelope,
    return_to_rest,
    root_locus,
    score_return,
    steady_resonant_amplitude,
)

# --- regimes --------------------------------------------------------------------------------------


def test_fig_5_2_regimes_are_labelled_with_zeta():
    t = np.linspace(0.0, 1.4, 141)
    curves = damping_regimes(2.0, 288.0, x0=0.1, v0=0.0, t=t, zetas=(10 / 48, 1.0, 6.0))
    assert [c.oscillator.regime for c in curves] == [
        "underdamped",
        "critically damped",
        "overdamped",
    ]
    assert_allclose([c.oscillator.c for c in curves], [10.0, 48.0, 288.0], rtol=1e-15)
    assert "ζ = 0.208" in curves[0].label and "ζ = 1 " in curves[1].label
    assert "c = 288 N·s/m" in curves[2].label
    # Critical damping from rest: x = x0 (1 + ωn t) e^{−ωn t}, ωn = 12 rad/s (hand).
    assert_allclose(curves[1].response.x, 0.1 * (1 + 12 * t) * np.exp(-12 * t), rtol=1e-13)


# --- root locus -----------------------------------------------------------------------------------


def test_root_locus_hand_values():
    osc = sw.Oscillator(m=2.0, c=10.0, k=288.0)  # ωn = 12 rad/s, c_c = 48 N·s/m
    locus = root_locus(osc)
    assert locus.c[0] == 0.0 and locus.c[-1] == pytest.approx(4 * 48.0)
    assert locus.first[0] == 12j and locus.second[0] == -12j
    (at_critical,) = np.flatnonzero(locus.c == 48.0)
    assert locus.first[at_critical] == -12.0 and locus.second[at_critical] == -12.0
    circle = locus.c < 48.0
    assert_allclose(np.abs(locus.first[circle]), 12.0, rtol=1e-15)
    assert_allclose(np.abs(locus.second[circle]), 12.0, rtol=1e-15)
    real = locus.c > 48.0
    assert np.all(locus.first[real].imag == 0.0) and np.all(locus.second[real].imag == 0.0)
    # Vieta: s1 s2 = k/m and s1 + s2 = −c/m for every c.
    assert_allclose((locus.first * locus.second).real, 144.0, rtol=1e-13)
    assert_allclose((locus.first + locus.second).real, -locus.c / 2.0, rtol=1e-13, atol=1e-13)


def test_roots_at_zeta_two():
    s1, s2 = sw.Oscillator.from_zeta(m=2.0, k=288.0, zeta=2.0).roots
    assert s1 == pytest.approx(-12.0 * (2.0 - math.sqrt(3.0)), rel=1e-14, abs=0)
    assert s2 == pytest.approx(-12.0 * (2.0 + math.sqrt(3.0)), rel=1e-14, abs=0)


# --- extrema and the logarithmic decrement --------------------------------------------------------


@pytest.mark.parametrize(
    ("m", "c", "k", "x0", "v0"), [(2, 1, 8, 0.3, 0.5), (100, 25, 1000, 0.01, 0)]
)
def test_measured_decrement_equals_exact(m, c, k, x0, v0):
    osc = sw.Oscillator(m=m, c=c, k=k)
    t = np.linspace(0.0, 15 * osc.period_n, 901)
    reading = log_decrement_reading(osc, t=t, x0=x0, v0=v0)
    zeta = c / (2 * math.sqrt(k * m))
    assert reading.exact == pytest.approx(
        2 * math.pi * zeta / math.sqrt(1 - zeta**2), rel=1e-14, abs=0
    )
    assert reading.measured.size >= 12
    assert_allclose(reading.measured, reading.exact, rtol=1e-9)
    # Successive maxima are exactly one damped period apart.
    assert_allclose(np.diff(reading.peak_t), 2 * math.pi / osc.omega_d, rtol=1e-12)


def test_coarse_sampling_still_refines_peaks():
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    reading = log_decrement_reading(osc, t=np.linspace(0.0, 30.0, 61), x0=0.3, v0=0.5)
    assert_allclose(reading.measured, osc.log_decrement, rtol=1e-9)


def test_no_decrement_for_overdamped():
    osc = sw.Oscillator(m=2.0, c=288.0, k=288.0)
    reading = log_decrement_reading(osc, t=np.linspace(0.0, 1.4, 141), x0=0.1, v0=0.0)
    assert reading.exact is None and reading.measured.size == 0


# --- the return challenge -------------------------------------------------------------------------


def test_critical_settling_time_by_hand():
    # x/x0 = (1 + u) e^{−u} with u = ωn t; 2 % band: (1 + u) e^{−u} = 0.02, solved by mpmath.
    u = float(mpmath.findroot(lambda s: (1 + s) * mpmath.exp(-s) - mpmath.mpf("0.02"), 5.8))
    osc = sw.Oscillator.from_zeta(m=2.0, k=288.0, zeta=1.0)
    overshoot, settling = return_to_rest(osc, x0=0.1, v0=0.0)
    assert overshoot == 0.0
    assert settling == pytest.approx(u / 12.0, rel=1e-13, abs=0)


@pytest.mark.parametrize("zeta", [0.05, 0.3, 0.7, 0.9, 1.0, 1.5, 4.0])
@pytest.mark.parametrize("v0", [0.0, 0.4, -0.4])
def test_settling_time_against_dense_sampling(zeta, v0):
    osc = sw.Oscillator.from_zeta(m=1.0, k=1.0, zeta=zeta)
    _, settling = return_to_rest(osc, x0=0.1, v0=v0)
    t = np.linspace(0.0, 1.5 * settling + 1.0, 200_001)
    x = sw.free_response(osc, x0=0.1, v0=v0, t=t).x
    band = 0.02 * np.abs(x).max()
    last = t[np.flatnonzero(np.abs(x) > band)[-1]]
    assert last <= settling <= last + (t[1] - t[0]) * 1.000001


def test_critical_damping_scores_best_without_overshoot():
    scores = {
        z: score_return(sw.Oscillator.from_zeta(m=2.0, k=8.0, zeta=z), x0=0.3, v0=0.0)
        for z in (0.3, 0.8, 0.95, 0.999, 1.0, 1.001, 1.05, 1.5, 3.0)
    }
    for zeta, score in scores.items():
        assert score.overshoot == (zeta < 1.0)
    no_overshoot = {z: s.settling_time for z, s in scores.items() if not s.overshoot}
    assert min(no_overshoot, key=no_overshoot.get) == 1.0
    assert "On target: critical damping" in scores[1.0].feedback and scores[1.0].on_target
    assert "Increase c" in scores[0.8].feedback and "Decrease c" in scores[1.5].feedback


def test_where_critical_damping_overshoots_the_challenge_aims_above_it():
    # m = 2, k = 8 (ωn = 2), x0 = 0.3 m, v0 = −1 m/s: critically damped, x = (0.3 − 0.4 t) e^{−2t}
    # crosses 0 at t = 0.75 s. The slow mode drops out where v0 = p2 x0, p2 = −ωn(ζ + √(ζ² − 1)):
    # ζ + √(ζ² − 1) = 1/0.6, ζ* = (5/3 + 3/5)/2 = 17/15, c* = 17/15 · 8 = 9.067 N·s/m.
    def score(zeta):
        return score_return(sw.Oscillator.from_zeta(m=2.0, k=8.0, zeta=zeta), x0=0.3, v0=-1.0)

    osc = sw.Oscillator.from_zeta(m=2.0, k=8.0, zeta=1.0)
    assert fastest_return_zeta(osc, x0=0.3, v0=-1.0) == pytest.approx(17 / 15, rel=1e-15, abs=0)
    assert score(1.0).overshoot and not score(1.0).on_target
    for zeta in (1.0, 1.05, 1.1):  # "Decrease c towards c_c" at 1.05 and 1.1 before
        assert "Increase c towards 9.07 N·s/m" in score(zeta).feedback
    assert "Decrease c towards 9.07 N·s/m" in score(1.5).feedback
    assert score(17 / 15).on_target and "On target: ζ = 1.13" in score(17 / 15).feedback
    # ζ* is where the overshoot ends and the fastest return without it (sampled in ζ).
    grid = np.linspace(1.0, 2.0, 301)
    returns = [
        return_to_rest(sw.Oscillator.from_zeta(m=2.0, k=8.0, zeta=z), x0=0.3, v0=-1.0) for z in grid
    ]
    clean = [
        (settling, z) for z, (over, settling) in zip(grid, returns, strict=True) if over < 1e-12
    ]
    assert min(z for _, z in clean) == pytest.approx(17 / 15, abs=grid[1] - grid[0])
    assert min(clean)[1] == pytest.approx(17 / 15, abs=grid[1] - grid[0])


@pytest.mark.parametrize(("x0", "v0"), [(0.3, 0.0), (0.3, 0.5), (0.3, -0.6), (0.0, 1.0)])
def test_from_rest_or_slower_than_omega_n_x0_critical_damping_is_the_aim(x0, v0):
    osc = sw.Oscillator.from_zeta(m=2.0, k=8.0, zeta=1.0)
    assert fastest_return_zeta(osc, x0=x0, v0=v0) == 1.0


def test_overshoot_fraction_by_hand():
    # From rest, the first swing past equilibrium is e^{−πζ/√(1−ζ²)} of x0.
    zeta = 0.3
    overshoot, _ = return_to_rest(sw.Oscillator.from_zeta(m=1.0, k=4.0, zeta=zeta), x0=0.2, v0=0)
    assert overshoot == pytest.approx(
        math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2)), rel=1e-12, abs=0
    )


def test_undamped_never_settles_and_rest_is_refused():
    assert return_to_rest(sw.Oscillator(m=1.0, c=0.0, k=1.0), x0=0.1, v0=0.0) == (1.0, math.inf)
    with pytest.raises(ValueError, match="x0 and v0"):
        return_to_rest(sw.Oscillator(m=1.0, c=1.0, k=1.0), x0=0.0, v0=0.0)


@pytest.mark.parametrize(
    ("m", "c", "k", "x0", "v0"),
    [
        (1e30, 2.2250738585072014e-308, 1.0, -1.677063536426925, 2.2250738585072014e-308),
        (1.0, 5e-324, 1e12, -1e-300, 1e4),
    ],
)
def test_a_decay_rate_below_float64_is_the_undamped_limit(m, c, k, x0, v0):
    # c/2m underflows to 0 (was a ZeroDivisionError): the settling time of c -> 0 is infinite.
    osc = sw.Oscillator(m=m, c=c, k=k)
    assert return_to_rest(osc, x0=x0, v0=v0) == (1.0, math.inf)
    assert score_return(osc, x0=x0, v0=v0).settling_time == math.inf


@pytest.mark.parametrize(
    ("m", "c", "k", "x0", "v0"),
    [
        (1e12, 1e12, 1e-12, -0.0, -1.0),  # the sampled v lost the slow mode: no turn was found
        (1.0, 1e12, 1.0, 0.0, 5e-324),  # the turn underflowed to x = 0
    ],
)
def test_extreme_overdamping_creeps_back_on_the_slow_mode(m, c, k, x0, v0):
    # ζ = 5e11 (was a ZeroDivisionError). After the turn, x = A e^{p1 t} with the slow root
    # p1 = −k/c to 1e-24, and the turn is at |x| = |A| to 1e-22: the 2 % band is reached at
    # t = ln 50 · c/k (by hand). The result does not depend on the scale of (x0, v0).
    osc = sw.Oscillator(m=m, c=c, k=k)
    overshoot, settling = return_to_rest(osc, x0=x0, v0=v0)
    assert overshoot == 0.0
    assert settling == pytest.approx(math.log(50.0) * c / k, rel=1e-12, abs=0)
    assert score_return(osc, x0=x0, v0=v0).settling_time == settling


# --- beats ----------------------------------------------------------------------------------------


def test_beat_period_and_envelope_by_hand():
    osc = sw.Oscillator(m=1.0, c=0.0, k=1.0)
    assert beat_period(osc, 0.9) == pytest.approx(2 * math.pi / 0.1, rel=1e-13, abs=0)  # 62.83 s
    assert beat_period(sw.Oscillator(m=2.0, c=0.0, k=8.0), 1.8) == pytest.approx(10 * math.pi)
    # Envelope maximum 2 P0/(m(ωn² − ω²)) = 0.2/0.19 at half a beat period.
    env = beat_envelope(osc, P0=0.1, omega=0.9, t=np.array([0.0, 10 * math.pi]))
    assert_allclose(env, [0.0, 0.2 / 0.19], rtol=1e-14, atol=1e-17)
    with pytest.raises(ValueError, match="c = 0"):
        beat_period(sw.Oscillator(m=1.0, c=0.1, k=1.0), 0.9)
    with pytest.raises(ValueError, match="resonance"):
        beat_envelope(osc, P0=0.1, omega=1.0, t=np.array([0.0]))
    # ω = 2π f_n is ωn rounded twice (1 ulp off here): resonance too, not beats 2.8e16 s apart
    tuned = sw.Oscillator(m=1.0, c=0.0, k=3.0)
    assert 2 * math.pi * tuned.f_n != tuned.omega_n
    with pytest.raises(ValueError, match="resonance"):
        beat_period(tuned, 2 * math.pi * tuned.f_n)


def test_exact_response_beats_inside_the_envelope():
    osc = sw.Oscillator(m=1.0, c=0.0, k=1.0)
    period = beat_period(osc, 0.9)
    t = np.linspace(0.0, 3 * period, 30_001)
    found = extrema(osc, t=t, x0=0.0, v0=0.0, P0=0.1, omega=0.9)
    envelope = beat_envelope(osc, P0=0.1, omega=0.9, t=found.t)
    small = 0.1 / (
        1.0 * 1.0 * 1.9
    )  # the neglected term P0/(m ωn (ωn + ω)), derived in the docstring
    assert np.all(np.abs(np.abs(found.x) - envelope) <= small * (1 + 1e-12))
    # The largest swing in each beat falls at the envelope maxima (j + ½) · period, within one
    # carrier period 4π/(ωn + ω).
    carrier = 4 * math.pi / 1.9
    for j in range(3):
        inside = (found.t >= j * period) & (found.t < (j + 1) * period)
        t_max = found.t[inside][np.argmax(np.abs(found.x[inside]))]
        assert abs(t_max - (j + 0.5) * period) < carrier


# --- resonance ------------------------------------------------------------------------------------


def test_undamped_resonance_grows_at_the_hand_slope():
    osc = sw.Oscillator(m=1.0, c=0.0, k=1.0)
    found = extrema(osc, t=np.linspace(0.0, 200.0, 20_001), x0=0.0, v0=0.0, P0=0.1, omega=1.0)
    slope = np.diff(np.abs(found.x)) / np.diff(found.t)
    assert_allclose(slope, 0.1 / (2 * 1.0 * 1.0), rtol=1e-10)  # P0/(2 m ωn) = 0.05 m/s
    envelope = resonance_envelope(osc, P0=0.1, t=found.t)
    assert_allclose(np.abs(found.x), envelope, rtol=1e-10)


def test_light_damping_builds_up_to_the_steady_amplitude():
    osc = sw.Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.05)  # σ = 0.05 1/s, c = 0.1 N·s/m
    steady = steady_resonant_amplitude(osc, P0=0.1)
    assert steady == pytest.approx(0.1 / (0.1 * 1.0), rel=1e-14, abs=0)  # P0/(c ωn) = 1 m
    assert buildup_time(osc) == pytest.approx(math.log(20.0) / 0.05, rel=1e-14, abs=0)  # 59.9 s
    found = extrema(osc, t=np.linspace(0.0, 300.0, 30_001), x0=0.0, v0=0.0, P0=0.1, omega=1.0)
    peaks = np.abs(found.x)
    # The envelope P0|H|(1 − e^{−σt}) neglects terms of relative size ζ: checked to 0.2 % here.
    assert_allclose(peaks, resonance_envelope(osc, P0=0.1, t=found.t), atol=2e-3 * steady)
    # 95 % crossing read off the exact peaks (linear between the two bracketing peaks) agrees with
    # ln(20)/σ within a quarter of a damped period.
    i = np.argmax(peaks >= 0.95 * steady)
    crossing = np.interp(0.95 * steady, peaks[i - 1 : i + 1], found.t[i - 1 : i + 1])
    assert abs(crossing - buildup_time(osc)) < 0.25 * osc.period_d
    assert peaks[-1] == pytest.approx(steady, rel=1e-5, abs=0)


def test_resonance_envelope_joins_the_undamped_limit():
    t = np.array([0.0, 1.0, 10.0])
    tiny = sw.Oscillator(m=1.0, c=1e-14, k=1.0)
    undamped = sw.Oscillator(m=1.0, c=0.0, k=1.0)
    assert_allclose(
        resonance_envelope(tiny, P0=1.0, t=t), resonance_envelope(undamped, P0=1.0, t=t), rtol=1e-12
    )
    assert buildup_time(undamped) == math.inf


def test_no_force_has_no_steady_amplitude_even_undamped():
    # P0 = 0 with c = 0 gave 0 · inf = NaN; without a force nothing moves: 0 m.
    osc = sw.Oscillator(m=1.0, c=0.0, k=1e-30)
    assert steady_resonant_amplitude(osc, P0=-0.0) == 0.0
    assert steady_resonant_amplitude(osc, P0=2.0) == math.inf
