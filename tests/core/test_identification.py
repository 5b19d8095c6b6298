"""Identification from free decays: the shipped examples, exact records, noise statistics, errors.

Stated tolerances for the shipped examples (noise as in the files): the least-squares fit recovers
ωn within 0.5 % and ζ within 5 %, each within 3 of its standard errors, and k = m ωn², c = 2ζ√(km)
with the known mass within 1 % and 5 %. The two-peak decrement estimate is looser: ωn within 1 %,
ζ within 5 % (over its default span, to the last peak ten noise levels high).
"""

from __future__ import annotations

import importlib.util
import inspect
import math
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import sdofweb
import sdofweb as sw
from sdofweb import examples, identification, measurement
from sdofweb.identification import added_mass_method, identify_free_decay

ROOT = Path(__file__).resolve().parents[2]


def _decay(omega_n=10.0, zeta=0.03, amplitude=1.0, phase=0.4, offset=0.0, dt=0.005, duration=8.0):
    """A damped sinusoid written out by hand, independent of the fitted model's code."""
    t = np.arange(round(duration / dt) + 1) * dt
    sigma = zeta * omega_n
    omega_d = omega_n * math.sqrt(1 - zeta**2)
    return t, amplitude * np.exp(-sigma * t) * np.cos(omega_d * t - phase) + offset


# The shipped examples -----------------------------------------------------------------------------


def _example_record(example):
    """The example's record as the Identify page reads it (its column, else the one chosen)."""
    column = example.read_options.get("value_column")
    found = sdofweb.identify_file(example.data, column=column if isinstance(column, str) else None)
    return found.result.record


@pytest.mark.parametrize("name", examples.example_names())
def test_examples_recover_their_true_parameters(name):
    example = examples.load_example(name)
    truth = example.truth
    record = _example_record(example)
    start = 3.0 if name == "phone-pendulum-zip" else None  # held still before the release
    fit = identify_free_decay(record.t, record.y, t_start=start).fit
    assert fit.omega_n == pytest.approx(truth["omega_n"], rel=5e-3, abs=0)
    assert fit.zeta == pytest.approx(truth["zeta"], rel=5e-2, abs=0)
    assert abs(fit.omega_n - truth["omega_n"]) < 3 * fit.omega_n_se
    assert abs(fit.zeta - truth["zeta"]) < 3 * fit.zeta_se
    osc = identification.oscillator_from_mass(truth["m"], fit.omega_n, fit.zeta)
    assert osc.k == pytest.approx(truth["k"], rel=1e-2, abs=0)
    assert osc.c == pytest.approx(truth["c"], rel=5e-2, abs=0)


@pytest.mark.parametrize("name", examples.example_names())
def test_examples_decrement_estimate(name):
    example = examples.load_example(name)
    record = _example_record(example)
    start = 3.0 if name == "phone-pendulum-zip" else None
    decrement = identify_free_decay(record.t, record.y, t_start=start).decrement
    assert decrement.omega_n == pytest.approx(example.truth["omega_n"], rel=1e-2, abs=0)
    assert decrement.zeta == pytest.approx(example.truth["zeta"], rel=0.05, abs=0)
    assert decrement.n_cycles >= 5


def test_phone_example_offset_is_gravity():
    example = examples.load_example("phone-accelerometer")
    record = measurement.read_record(example.data, **example.read_options)
    result = identify_free_decay(record.t, record.y, detrend="none")
    assert result.fit.offset == pytest.approx(9.80665, abs=3 * result.fit.offset_se + 1e-3)


def test_shipped_files_are_what_the_generator_writes():
    spec = importlib.util.spec_from_file_location("make_examples", ROOT / "bench/make_examples.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for file, contents in module.build().items():
        shipped = (ROOT / "sdofweb" / "data" / file).read_bytes()
        assert shipped == (contents if isinstance(contents, bytes) else contents.encode()), file
        # The phone's zip holds five columns of noisy numbers, which deflate little.
        assert len(shipped) < (130_000 if file.endswith(".zip") else 60_000)


def test_unknown_example():
    with pytest.raises(ValueError, match="name must be one of rig-displacement"):
        examples.load_example("nope")


# Exact records ------------------------------------------------------------------------------------


def test_noise_free_decay_is_fitted_exactly():
    t, y = _decay(omega_n=12.0, zeta=0.04, amplitude=2.0, phase=-1.1, offset=0.3)
    result = identify_free_decay(t, y, detrend="none")
    fit = result.fit
    assert fit.omega_n == pytest.approx(12.0, rel=1e-10, abs=0)
    assert fit.zeta == pytest.approx(0.04, rel=1e-9, abs=0)
    assert fit.amplitude == pytest.approx(2.0, rel=1e-9, abs=0)
    assert fit.phase == pytest.approx(-1.1, abs=1e-9)
    assert fit.offset == pytest.approx(0.3, abs=1e-10)
    assert np.max(np.abs(result.residuals)) < 1e-9
    np.testing.assert_allclose(result.fitted, y, atol=1e-9)


def test_two_cycles_in_40_samples_are_fitted_without_peaks():
    # Issue 18: "fewer than two peaks" and no fit at all, though the fit needs no peaks.
    t, y = _decay(
        omega_n=4 * math.pi, zeta=0.05, amplitude=0.7, phase=0.0, dt=0.025, duration=0.975
    )
    assert t.size == 40
    result = identify_free_decay(t, y, detrend="none")
    assert result.decrement is None  # one interior crest: no decrement over a cycle
    fit = result.fit
    assert fit.zeta == pytest.approx(0.05, rel=1e-9, abs=0)
    assert fit.omega_n == pytest.approx(4 * math.pi, rel=1e-10, abs=0)
    assert fit.amplitude == pytest.approx(0.7, rel=1e-9, abs=0)
    with pytest.raises(ValueError, match="no clear peak 1 cycles after the first"):
        identify_free_decay(t, y, n_cycles=1)


@pytest.mark.parametrize("zeta", [0.0, 0.01, 0.1, 0.3, 0.6])
@pytest.mark.parametrize("cycles", [1.6, 2.0, 5.0, 40.0])
def test_exact_decays_are_fitted_from_any_start(zeta, cycles):
    # Starting values come from the spectrum and a grid of decay rates, not from the peaks.
    omega_n = 7.0
    omega_d = omega_n * math.sqrt(1 - zeta**2)
    duration = cycles * 2 * math.pi / omega_d
    t, y = _decay(omega_n=omega_n, zeta=zeta, phase=1.0, dt=duration / 400, duration=duration)
    fit = identify_free_decay(t, y).fit
    assert fit.zeta == pytest.approx(zeta, rel=1e-8, abs=1e-10)
    assert fit.omega_n == pytest.approx(omega_n, rel=1e-9, abs=0)


def test_decrement_of_a_finely_sampled_exact_decay():
    t, y = _decay(omega_n=10.0, zeta=0.03, dt=0.0005)
    decrement = identify_free_decay(t, y, detrend="none").decrement
    # δ = 2πζ/√(1 − ζ²) for a damped sinusoid, exact for peaks one damped period apart.
    assert decrement.log_decrement == pytest.approx(
        2 * math.pi * 0.03 / math.sqrt(1 - 0.03**2), rel=1e-5, abs=0
    )
    assert decrement.omega_d == pytest.approx(10.0 * math.sqrt(1 - 0.03**2), rel=1e-6, abs=0)
    assert decrement.zeta == pytest.approx(0.03, rel=1e-5, abs=0)
    assert decrement.omega_n == pytest.approx(10.0, rel=1e-6, abs=0)
    # The first crest, 0.04 s in, is nearer the start than a tenth of a period: not used.
    assert decrement.n_cycles == decrement.peak_times.size - 1 == 11


def test_the_default_baseline_is_right_for_a_free_decay():
    # Issue 18: the default "remove the mean" biased the peak estimate on perfect data
    # (ζ = 0.050323 where "nothing" gave 0.05): a decay's mean is not its equilibrium.
    # δ = 2πζ/√(1 − ζ²) exactly for peaks a damped period apart.
    exact = 0.05
    for offset in (0.0, 0.3, -2.0):
        t, y = _decay(omega_n=10.0, zeta=exact, offset=offset, dt=0.0005, duration=6.0)
        default = identify_free_decay(t, y).decrement
        assert default.zeta == pytest.approx(exact, rel=1e-5, abs=0), offset
        mean = identify_free_decay(t, y, detrend="mean").decrement
        assert abs(mean.zeta / exact - 1) > 2e-3  # biased by 0.2 % or more
    t, y = _decay(omega_n=10.0, zeta=exact, offset=0.0, dt=0.0005, duration=6.0)
    none = identify_free_decay(t, y, detrend="none").decrement
    assert identify_free_decay(t, y).decrement.zeta == pytest.approx(none.zeta, rel=1e-9, abs=0)
    assert inspect.signature(identify_free_decay).parameters["detrend"].default == "equilibrium"


def test_the_default_span_stops_above_the_noise():
    # Peaks riding on noise are raised by it: δ to the last clear peak of a noisy decay is
    # biased low (the phone example gave 0.0422 for a true 0.05 that way).
    t, clean = _decay(omega_n=20.0, zeta=0.03, dt=0.002, duration=6.0)
    spans, estimates = [], []
    for seed in range(20):
        noisy = clean + np.random.default_rng(seed).normal(0.0, 0.02, t.size)
        result = identify_free_decay(t, noisy)
        decrement = result.decrement
        last = decrement.peak_heights[-1]
        assert last >= identification.SPAN_NOISE_RATIO * result.fit.rms_residual
        spans.append(decrement.n_cycles)
        estimates.append(decrement.zeta)
    assert abs(np.mean(estimates) / 0.03 - 1) < 0.02, np.mean(estimates)
    # By hand: crests at about 0.02 + 0.3143 k s; the first (k = 0) lies within a tenth of a
    # period of the start, and the envelope e^{−0.6 t} falls to 10 × 0.02 = 0.2 at
    # t = ln 5 / 0.6 = 2.68 s, between k = 8 (0.219) and k = 9 (0.181): 7 cycles, ± 1 by noise.
    assert set(spans) <= {6, 7, 8}, spans


def test_n_cycles_chooses_the_span():
    t, y = _decay()
    decrement = identify_free_decay(t, y, n_cycles=5).decrement
    assert decrement.n_cycles == 5 and decrement.peak_times.size == 6
    with pytest.raises(ValueError, match="no clear peak 40 cycles after the first"):
        identify_free_decay(t, y, n_cycles=40)


def test_displacement_velocity_and_acceleration_give_the_same_system():
    osc = sw.Oscillator(m=1.5, c=0.9, k=600.0)
    t = np.arange(4001) * 0.001
    response = sw.free_response(osc, x0=0.01, v0=-0.3, t=t)
    for y in (response.x, response.v, response.a):
        fit = identify_free_decay(t, y).fit
        assert fit.omega_n == pytest.approx(osc.omega_n, rel=1e-9, abs=0)
        assert fit.zeta == pytest.approx(osc.zeta, rel=1e-8, abs=0)


def test_linear_drift_is_removed():
    t, y = _decay(offset=0.0)
    drifting = y + 0.5 + 0.05 * t
    with pytest.raises(ValueError, match="try a straight-line baseline"):
        identify_free_decay(t, drifting, detrend="mean")  # the drift is a misfit the fit leaves
    detrended = identify_free_decay(t, drifting, detrend="linear").fit
    assert detrended.zeta == pytest.approx(0.03, rel=2e-2, abs=0)
    assert detrended.omega_n == pytest.approx(10.0, rel=1e-3, abs=0)


def test_crop_to_the_free_decay_after_release():
    t, y = _decay(duration=6.0)
    rest = np.full(400, y[0])  # held still for 2 s before release
    t_all = np.concatenate([t[:400], t + 2.0])
    y_all = np.concatenate([rest, y])
    result = identify_free_decay(t_all, y_all, t_start=2.0, t_end=7.0)
    assert result.t[0] == pytest.approx(2.0) and result.t[-1] <= 7.0
    assert result.fit.omega_n == pytest.approx(10.0, rel=1e-9, abs=0)
    assert result.fit.phase == pytest.approx(0.4, abs=1e-8)  # t is measured from the window start


def test_a_long_record_fitted_coarse_first_reaches_the_same_optimum(monkeypatch):
    t, y = _decay(omega_n=40.0, zeta=0.01, dt=2e-5, duration=6.0)  # 300,001 samples
    y = y + np.random.default_rng(5).normal(0.0, 0.01, t.size)
    two_stage = identify_free_decay(t, y).fit
    monkeypatch.setattr(identification, "_COARSE_FIT_SAMPLES", 10**9)
    direct = identify_free_decay(t, y).fit
    for name in ("zeta", "omega_n", "amplitude", "zeta_se"):
        assert getattr(two_stage, name) == pytest.approx(getattr(direct, name), rel=1e-7, abs=0)


# Any units: the answer scales with the record ----------------------------------------------------


@pytest.mark.parametrize("scale", [1e-300, 1e-160, 1e153, 1e154, 1e300])
def test_huge_and_tiny_values_are_identified_with_their_standard_errors(scale):
    # Issue 17: values at 1e154 gave an OverflowError (amplitude**2); at 1e153 the standard
    # errors were silently 0. The fit of a scaled record is the fit of the record, scaled.
    t, y = _decay(omega_n=12.0, zeta=0.04, amplitude=2.0, offset=0.3)
    noise = np.random.default_rng(7).normal(0.0, 0.01, t.size)
    reference = identify_free_decay(t, y + noise).fit
    fit = identify_free_decay(t, scale * (y + noise)).fit
    assert fit.zeta == pytest.approx(reference.zeta, rel=1e-9, abs=0)
    assert fit.zeta_se == pytest.approx(reference.zeta_se, rel=1e-6, abs=0)
    assert fit.omega_n == pytest.approx(reference.omega_n, rel=1e-12, abs=0)
    assert fit.amplitude == pytest.approx(scale * reference.amplitude, rel=1e-9, abs=0)
    assert fit.amplitude_se == pytest.approx(scale * reference.amplitude_se, rel=1e-6, abs=0)
    assert fit.offset == pytest.approx(scale * reference.offset, rel=1e-9, abs=0)
    assert fit.rms_residual == pytest.approx(scale * reference.rms_residual, rel=1e-6, abs=0)


@given(st.integers(-290, 290), st.integers(-290, 290))
def test_identification_is_equivariant_under_units(time_exponent, value_exponent):
    # Changing the units of t and y by powers of two is exact in floating point: the answer
    # must change by the same factors and nothing else.
    t, y = _decay(omega_n=30.0, zeta=0.02, amplitude=1.5, duration=3.0)
    y = y + 0.02 * np.sin(1e4 * t)  # a deterministic "noise" for non-zero standard errors
    time_scale, value_scale = 2.0**time_exponent, 2.0**value_exponent
    reference = identify_free_decay(t, y).fit
    fit = identify_free_decay(t * time_scale, y * value_scale).fit
    assert fit.zeta == pytest.approx(reference.zeta, rel=1e-9, abs=0)
    assert fit.omega_n * time_scale == pytest.approx(reference.omega_n, rel=1e-9, abs=0)
    assert fit.zeta_se == pytest.approx(reference.zeta_se, rel=1e-6, abs=0)
    assert fit.amplitude / value_scale == pytest.approx(reference.amplitude, rel=1e-9, abs=0)


def test_time_steps_too_small_for_float64_frequencies_say_so():
    # Issue 17: time steps of 1e-310 s gave "SVD did not converge".
    t, y = _decay()
    with pytest.raises(ValueError) as error:
        identify_free_decay(t * 2e-308, y)
    message = str(error.value)
    assert "the time step of 1e-310 s is too small" in message and "\n" not in message


# Noise: the standard errors mean what they say ----------------------------------------------------


NOISE_DRAWS = 300  # 5 ms a fit


def test_standard_errors_match_the_scatter_over_noise_realisations():
    # Over N draws the sample standard deviation of a normal estimate has relative standard
    # deviation 1/sqrt(2(N - 1)) = 0.041 for N = 300 (the reported errors themselves vary by 2 %
    # between draws, which adds 0.1 % to their mean's). The band of ±3.5 of those, 0.857 to
    # 1.143, passes correct standard errors but for 5e-4 of seeds, and fails errors 1.3x too large
    # or too small but for 3e-4; the 40 draws and band 0.7 to 1.4 before passed both.
    t, clean = _decay(omega_n=20.0, zeta=0.02, dt=0.005, duration=5.0)
    estimates, errors = [], []
    for seed in range(NOISE_DRAWS):
        noisy = clean + np.random.default_rng(seed).normal(0.0, 0.02, t.size)
        fit = identify_free_decay(t, noisy).fit
        estimates.append((fit.omega_n, fit.zeta))
        errors.append((fit.omega_n_se, fit.zeta_se))
    estimates, errors = np.array(estimates), np.array(errors)
    scatter = estimates.std(axis=0, ddof=1)
    ratio = errors.mean(axis=0) / scatter
    band = 3.5 / math.sqrt(2 * (NOISE_DRAWS - 1))
    assert np.all(np.abs(ratio - 1.0) < band), (ratio, band)
    # within 2 standard errors: 95.4 %, binomial standard deviation 1.2 % over 300 draws
    covered = np.abs(estimates - [20.0, 0.02]) < 2 * errors
    assert covered.mean(axis=0).min() >= 0.954 - 3.5 * math.sqrt(0.954 * 0.046 / NOISE_DRAWS)


# Judging the fit: noise is refused, free decays are identified -----------------------------------


#: The two ways a record that is no free decay is refused.
REFUSED = "no free decay stands out|the record is not one damped oscillation"


def _moving_average_noise(seed, length=20, dt=0.002):
    """Low-pass-filtered noise as the issue made it: 2020 normal samples, a 20-point mean."""
    noise = np.random.default_rng(seed).standard_normal(2000 + length)
    x = np.convolve(noise, np.ones(length) / length, "valid")
    return np.arange(x.size) * dt, x


def _verdict(t, y):
    """ "refused", "warned" or "accepted" (no warning), as the page would show the record."""
    try:
        result = identify_free_decay(t, y)
    except ValueError as error:
        assert "\n" not in str(error)
        return "refused"
    return "warned" if result.warnings else "accepted"


def test_the_worst_filtered_noise_of_the_issue_is_refused():
    # Issue 17: this gave ζ = 0.122 ± 0.013, a confident answer from noise.
    t, y = _moving_average_noise(1095)
    with pytest.raises(ValueError, match=REFUSED):
        identify_free_decay(t, y)


def test_two_undamped_tones_are_refused():
    # Issue 17: cos 40t + cos 44t gave ζ = 0.0012 ± 0.0004. Beats are not a free decay.
    t = np.arange(2001) * 0.005
    with pytest.raises(ValueError, match=REFUSED):
        identify_free_decay(t, np.cos(40 * t) + np.cos(44 * t))


def test_white_noise_is_called_noise_not_a_growing_record():
    # Issue 17: white noise was reported as "the record grows".
    for seed in range(5):
        t = np.arange(2000) * 0.002
        with pytest.raises(ValueError, match="no free decay stands out"):
            identify_free_decay(t, np.random.default_rng(seed).standard_normal(t.size))


@pytest.mark.parametrize(
    ("population", "make"),
    [
        ("filtered noise, the issue's", lambda seed: _moving_average_noise(1000 + seed)),
        ("filtered noise, 5 points", lambda seed: _moving_average_noise(seed, 5)),
        ("filtered noise, 80 points", lambda seed: _moving_average_noise(seed, 80)),
        (
            "white noise",
            lambda seed: (np.arange(2000) * 0.002, np.random.default_rng(seed).normal(size=2000)),
        ),
        (
            "random walk",
            lambda seed: (
                np.arange(2000) * 0.002,
                np.cumsum(np.random.default_rng(seed).normal(size=2000)),
            ),
        ),
    ],
)
def test_no_noise_record_is_accepted_without_a_warning(population, make):
    # 48 of the issue's 100 filtered-noise records gave a ζ, 18 of them within 25 %.
    verdicts = [_verdict(*make(seed)) for seed in range(100)]
    assert verdicts.count("accepted") == 0, (population, verdicts.count("accepted"))


def test_the_phone_example_says_which_estimate_to_trust():
    # Issue 18: the peaks gave 0.0446 for a true 0.05 with no remark while the fit gave 0.0499.
    example = examples.load_example("phone-accelerometer")
    record = measurement.read_record(example.data, **example.read_options)
    result = identify_free_decay(record.t, record.y)
    peaks, fit = result.decrement, result.fit
    assert result.warnings == ()
    assert result.advice.startswith("The two estimates agree within their standard errors.")
    assert f"Trust the least-squares fit, ζ = {fit.zeta:.4g} ± {fit.zeta_se:.2g}" in result.advice
    assert f"the peaks give ζ = {peaks.zeta:.4g} ± {peaks.zeta_se:.2g}" in result.advice
    # Each estimate is within three of its own standard errors of the truth, the fit's 7x smaller.
    for estimate, error in ((fit.zeta, fit.zeta_se), (peaks.zeta, peaks.zeta_se)):
        assert abs(estimate - example.truth["zeta"]) < 3 * error
    assert peaks.zeta_se > 5 * fit.zeta_se
    # Measured from zero, the crests include gravity's 9.8 m/s²: the estimates then disagree,
    # and the fit, which has its own offset, is still the one to trust.
    from_zero = identify_free_decay(record.t, record.y, detrend="none")
    pattern = r"The two estimates of ζ are \d+ standard errors apart\. Trust the least-squares"
    assert re.match(pattern, from_zero.advice), from_zero.advice


def test_a_decay_that_is_not_viscous_is_warned_about():
    # Dry friction: the envelope falls on a straight line, which e^{−σt} cannot follow.
    t = np.arange(3000) * 0.002
    noise = np.random.default_rng(1).normal(0, 0.005, t.size)
    result = identify_free_decay(t, np.maximum(1 - 0.15 * t, 0) * np.cos(30 * t) + noise)
    assert len(result.warnings) == 1 and "damping that is not viscous" in result.warnings[0]
    assert "trust neither until the window holds one free decay" in result.advice


@given(
    st.integers(0, 2**32 - 1),
    st.integers(2, 200),
    st.integers(300, 5000),
    st.floats(1e-4, 1.0),
    st.booleans(),
)
@settings(max_examples=60)
def test_filtered_noise_of_any_kind_is_never_accepted_without_a_warning(
    seed, length, size, step, twice
):
    noise = np.random.default_rng(seed).standard_normal(size + 2 * length)
    smooth = np.convolve(noise, np.ones(length) / length, "valid")
    if twice:
        smooth = np.convolve(smooth, np.ones(length) / length, "valid")
    assert _verdict(np.arange(smooth.size) * step, smooth) != "accepted"


@given(st.integers(0, 2**32 - 1))
@settings(max_examples=40)
def test_realistic_free_decays_of_any_seed_are_identified(seed):
    t, y, zeta = _realistic_decay(np.random.default_rng(seed))
    fit = identify_free_decay(t, y).fit  # never refused
    assert abs(fit.zeta - zeta) < 5 * fit.zeta_se


def _realistic_decay(rng):
    """A free decay as a lab records it: ζ 0.002 to 0.2, 8 to 200 samples a cycle, 3 to 60
    cycles (up to the noise floor), white noise 1/20 to 1/2000 of the amplitude, any offset."""
    zeta = math.exp(rng.uniform(math.log(0.002), math.log(0.2)))
    per_cycle = math.exp(rng.uniform(math.log(8), math.log(200)))
    omega_n = rng.uniform(5, 200)
    omega_d = omega_n * math.sqrt(1 - zeta**2)
    to_one_percent = math.log(100) / (zeta * omega_n) * omega_d / (2 * math.pi)
    cycles = min(max(3.0, to_one_percent * rng.uniform(0.3, 1.5)), 60.0)
    amplitude = math.exp(rng.uniform(math.log(1e-3), math.log(1e3)))
    t, y = _decay(
        omega_n=omega_n,
        zeta=zeta,
        amplitude=amplitude,
        phase=rng.uniform(-math.pi, math.pi),
        offset=rng.normal(0, 3 * amplitude),
        dt=2 * math.pi / omega_d / per_cycle,
        duration=cycles * 2 * math.pi / omega_d,
    )
    snr = math.exp(rng.uniform(math.log(20), math.log(2000)))
    return t, y + rng.normal(0.0, amplitude / snr, t.size), zeta


def test_realistic_free_decays_are_identified_without_warnings():
    rng = np.random.default_rng(2026)
    verdicts, errors = [], []
    for _ in range(150):
        t, y, zeta = _realistic_decay(rng)
        verdicts.append(_verdict(t, y))
        fit = identify_free_decay(t, y).fit
        errors.append(abs(fit.zeta - zeta) / fit.zeta_se)
    assert verdicts.count("refused") == 0
    assert verdicts.count("warned") <= 2, verdicts.count("warned")
    assert np.percentile(errors, 95) < 2.5  # the standard errors mean what they say


# Known mass and the added-mass method -------------------------------------------------------------


def test_oscillator_from_mass():
    osc = identification.oscillator_from_mass(2.0, 10.0, 0.05)
    assert (osc.k, osc.c) == pytest.approx((200.0, 2.0))  # k = 2·10², c = 2·0.05·√(200·2)


def test_added_mass_method_by_hand():
    # m = 2 kg, k = 800 N/m: f1 = 20/2π Hz; with Δm = 0.5 kg, f2 = √320/2π Hz.
    found = added_mass_method(20 / (2 * math.pi), math.sqrt(320) / (2 * math.pi), 0.5)
    assert (found.m, found.k) == pytest.approx((2.0, 800.0), rel=1e-14, abs=0)
    # m = 1 kg, f1 = 1 Hz; adding 3 kg quarters ωn², so f2 = 0.5 Hz: k = 4π² N/m.
    found = added_mass_method(1.0, 0.5, 3.0)
    assert (found.m, found.k) == pytest.approx((1.0, 4 * math.pi**2), rel=1e-14, abs=0)


# Errors -------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "fragment"),
    [
        (lambda t, y: identify_free_decay(t, y, t_end=0.55), "the window holds 0.87 cycles"),
        (lambda t, y: identify_free_decay(t, y, t_end=0.02), "holds 5 samples; widen it"),
        (lambda t, y: identify_free_decay(t, y, detrend="cubic"), "detrend must be one of"),
        (lambda t, y: identify_free_decay(t, y, n_cycles=0), "n_cycles must be a whole number"),
        (lambda t, y: identify_free_decay(t, y[:-1]), "must be 1-D and the same length"),
        (lambda t, y: identify_free_decay(t[::-1], y), "t must increase strictly"),
        (lambda t, y: identify_free_decay(t, np.where(t > 1, np.nan, y)), "must be finite"),
        (lambda t, y: identify_free_decay(t, np.ones_like(y)), "does not oscillate"),
        (lambda t, y: identify_free_decay(t, y[::-1]), "grows instead of decaying"),
        (lambda t, y: added_mass_method(2.0, 3.0, 0.1), "f2 = 3.0 Hz must be below f1 = 2.0 Hz"),
        (lambda t, y: added_mass_method(2.0, 1.0, 0.0), "delta_m must be > 0"),
        (lambda t, y: identification.oscillator_from_mass(0.0, 1.0, 0.1), "m must be > 0"),
    ],
)
def test_bad_input_says_what_to_fix(call, fragment):
    t, y = _decay()
    with pytest.raises(ValueError) as error:
        call(t, y)
    assert fragment in str(error.value)
    assert "\n" not in str(error.value)


@given(st.lists(st.floats(-1e6, 1e6), min_size=0, max_size=120))
def test_any_values_raise_only_value_error(values):
    t = np.arange(len(values)) * 0.01
    try:
        result = identify_free_decay(t, values)
    except ValueError as error:
        assert "\n" not in str(error)
    else:
        assert math.isfinite(result.fit.omega_n) and result.fit.zeta >= -1e-9


def test_an_exact_record_does_not_count_standard_errors_of_rounding():
    # m = 2, c = 1, k = 8: ζ = 1/(2√16) = 0.125 exactly, 2001 exact samples over 20 s. The fit
    # finds ζ to rounding; its and the peaks' standard errors are rounding (no noise), so the
    # peaks' 7e-7 gap was "8594095223 standard errors apart".
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    t = np.linspace(0.0, 20.0, 2001)
    result = identify_free_decay(t, sw.free_response(osc, x0=0.3, v0=0.5, t=t).x)
    assert result.fit.zeta == pytest.approx(0.125, rel=1e-14, abs=0.0)
    assert "standard errors apart" not in result.advice
    gap = abs(result.decrement.zeta - result.fit.zeta)
    assert 1e-8 < gap < 1e-5
    assert "The record holds no noise" in result.advice and f"differ by {gap:.2g}" in result.advice
    assert f"the peaks give ζ = {result.decrement.zeta:.4g} from two crests" in result.advice
