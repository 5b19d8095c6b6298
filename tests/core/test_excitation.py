"""Responses to any excitation against closed forms, Fourier series and a tight ODE solver."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp
from scipy.linalg import expm

import sdofweb as sw
from sdofweb import excitation as ex
from sdofweb.excitation import random_vibration

REGIMES = [0.0, 0.05, 1.0, 1.0 - 1e-12, 1.0 + 1e-12, 3.0]


def normwise(actual, expected):
    return float(np.max(np.abs(actual - expected)) / np.max(np.abs(expected)))


def two_root_forms(osc, t):
    """e^{r1 t}, e^{r2 t}, r1, r2 evaluated with 40 digits (for ζ within 1e-6 of 1, not equal)."""
    mpmath.mp.dps = 40
    m, c, k = (mpmath.mpf(value) for value in (osc.m, osc.c, osc.k))
    root = mpmath.sqrt(mpmath.mpc(c * c - 4 * m * k))
    r1, r2 = (-c + root) / (2 * m), (-c - root) / (2 * m)
    e1 = [mpmath.exp(r1 * mpmath.mpf(time)) for time in t]
    e2 = [mpmath.exp(r2 * mpmath.mpf(time)) for time in t]
    return e1, e2, r1, r2


def to_float(values):
    return np.array([float(mpmath.re(value)) for value in values])


def step_closed_form(m, k, zeta, force, t, osc=None):
    """x, v, a of m x'' + c x' + k x = F·1(t) from rest, written out per regime."""
    wn = math.sqrt(k / m)
    s = zeta * wn
    static = force / k
    if osc is not None and 0 < abs(osc.zeta - 1.0) < 1e-6:
        # (F/k)(1 + (r2 e^{r1 t} − r1 e^{r2 t})/(r1 − r2)) and its derivatives, in 40 digits
        e1, e2, r1, r2 = two_root_forms(osc, t)
        g = mpmath.mpf(static) / (r1 - r2)
        x = to_float(
            [mpmath.mpf(static) + g * (r2 * a - r1 * b) for a, b in zip(e1, e2, strict=True)]
        )
        v = to_float([g * r1 * r2 * (a - b) for a, b in zip(e1, e2, strict=True)])
        a = to_float([g * r1 * r2 * (r1 * a - r2 * b) for a, b in zip(e1, e2, strict=True)])
    elif zeta < 1.0:
        wd = wn * math.sqrt(1 - zeta**2)
        e, c, si = np.exp(-s * t), np.cos(wd * t), np.sin(wd * t)
        x = static * (1 - e * (c + s / wd * si))
        v = static * e * (wn**2 / wd) * si
        a = static * wn**2 * e * (c - s / wd * si)
    elif zeta == 1.0:  # critical: (F/k)(1 − (1 + ωn t) e^{−ωn t})
        e = np.exp(-wn * t)
        x = static * (1 - (1 + wn * t) * e)
        v = static * wn**2 * t * e
        a = static * wn**2 * (1 - wn * t) * e
    else:
        q = wn * math.sqrt(zeta**2 - 1)
        r1, r2 = -s + q, -s - q
        e1, e2 = np.exp(r1 * t), np.exp(r2 * t)
        x = static * (1 + (r2 * e1 - r1 * e2) / (r1 - r2))
        v = static * r1 * r2 * (e1 - e2) / (r1 - r2)
        a = static * r1 * r2 * (r1 * e1 - r2 * e2) / (r1 - r2)
    return x, v, a


@pytest.mark.parametrize("zeta", REGIMES)
def test_step_response_matches_closed_form(zeta):
    m, k, force = 2.0, 8.0, 3.0
    osc = sw.Oscillator.from_zeta(m=m, k=k, zeta=zeta)
    t = np.linspace(0.0, 30.0, 3001)
    r = ex.excitation_response(osc, ex.step_force(t, amplitude=force))
    x, v, a = step_closed_form(m, k, zeta, force, t, osc)
    assert normwise(r.x, x) < 1e-12
    assert normwise(r.v, v) < 1e-12
    assert normwise(r.a, a) < 1e-12


@given(
    st.floats(0.0, 5.0),
    st.floats(1e-3, 1.0),
    st.floats(0.1, 100.0),
    st.integers(2, 3000),
)
def test_step_response_is_static_deflection_less_the_free_response(zeta, omega_dt, k, samples):
    # x(t) = (F/k)(1 − x_free(t)), x_free from x0 = 1, v0 = 0: the project's exact free response
    osc = sw.Oscillator.from_zeta(m=1.0, k=k, zeta=zeta)
    t = np.arange(samples) * (omega_dt / osc.omega_n)
    r = ex.excitation_response(osc, ex.step_force(t, amplitude=2.0))
    free = sw.free_response(osc, x0=1.0, v0=0.0, t=t)
    scale = 2.0 / k
    assert np.max(np.abs(r.x - scale * (1 - free.x))) < 1e-12 * scale
    assert np.max(np.abs(r.v + scale * free.v)) < 1e-12 * scale * osc.omega_n


def test_delayed_step_is_the_shifted_step():
    osc = sw.Oscillator(m=1.0, c=0.4, k=4.0)
    t = np.linspace(0.0, 20.0, 2001)
    r = ex.excitation_response(osc, ex.step_force(t, amplitude=-2.0, start=5.0))
    x, _, _ = step_closed_form(1.0, 4.0, osc.zeta, -2.0, np.clip(t - 5.0, 0.0, None))
    assert normwise(r.x, x) < 1e-12


@pytest.mark.parametrize("zeta", REGIMES)
def test_exact_impulse_gives_the_impulse_response(zeta):
    m, k, area = 0.5, 2.0, 0.7
    osc = sw.Oscillator.from_zeta(m=m, k=k, zeta=zeta)
    t = np.linspace(0.0, 25.0, 2501)
    r = ex.excitation_response(osc, ex.impulse_force(t, area=area))
    wn = math.sqrt(k / m)
    s = zeta * wn
    if 0 < abs(osc.zeta - 1) < 1e-6:  # (I/m)(e^{r1 t} − e^{r2 t})/(r1 − r2), in 40 digits
        e1, e2, r1, r2 = two_root_forms(osc, t)
        g = mpmath.mpf(area) / m / (r1 - r2)
        x = to_float([g * (a - b) for a, b in zip(e1, e2, strict=True)])
        v = to_float([g * (r1 * a - r2 * b) for a, b in zip(e1, e2, strict=True)])
    elif zeta < 1:  # (I / m ωd) e^{−σt} sin ωd t
        wd = wn * math.sqrt(1 - zeta**2)
        x = area / (m * wd) * np.exp(-s * t) * np.sin(wd * t)
        v = area / m * np.exp(-s * t) * (np.cos(wd * t) - s / wd * np.sin(wd * t))
    elif zeta == 1:  # (I/m) t e^{−ωn t}
        x = area / m * t * np.exp(-wn * t)
        v = area / m * (1 - wn * t) * np.exp(-wn * t)
    else:
        q = wn * math.sqrt(zeta**2 - 1)
        r1, r2 = -s + q, -s - q
        x = area / m * (np.exp(r1 * t) - np.exp(r2 * t)) / (r1 - r2)
        v = area / m * (r1 * np.exp(r1 * t) - r2 * np.exp(r2 * t)) / (r1 - r2)
    assert normwise(r.x, x) < 1e-12
    assert normwise(r.v, v) < 1e-12


def test_short_pulse_tends_to_the_impulse_response():
    osc = sw.Oscillator(m=1.0, c=0.2, k=1.0)
    t = np.linspace(0.0, 20.0, 20001)
    exact = ex.excitation_response(osc, ex.impulse_force(t, area=1.0))
    errors = []
    for width in (0.1, 0.05):
        pulse = ex.excitation_response(osc, ex.impulse_force(t, area=1.0, width=width))
        late = t > 1.0
        errors.append(normwise(pulse.x[late], exact.x[late]))
    # a pulse of width w acts like an impulse at w/2: the error is first order in w
    assert 1.8 < errors[0] / errors[1] < 2.2
    assert errors[0] < 0.06


def ramp_closed_form(osc, slope, t):
    """(s/k)(t − 2ζ/ωn + e^{−σt}((2ζ/ωn) cos ωd t + ((2ζ² − 1)/ωd) sin ωd t)), derived by hand."""
    wn, z = osc.omega_n, osc.zeta
    wd, s = osc.omega_d, osc.sigma
    t = np.clip(t, 0.0, None)
    e = np.exp(-s * t)
    return (
        slope
        / osc.k
        * (
            t
            - 2 * z / wn
            + e * (2 * z / wn * np.cos(wd * t) + (2 * z * z - 1) / wd * np.sin(wd * t))
        )
    )


@pytest.mark.parametrize("zeta", [0.0, 0.1, 0.7])
def test_ramp_is_exact(zeta):
    osc = sw.Oscillator.from_zeta(m=3.0, k=12.0, zeta=zeta)
    t = np.linspace(0.0, 40.0, 801)
    r = ex.excitation_response(osc, ex.ramp_force(t, slope=0.5))
    assert normwise(r.x, ramp_closed_form(osc, 0.5, t)) < 1e-12
    # a ramp held after 7 s: the difference of two ramps, one starting 7 s later
    held = ex.excitation_response(osc, ex.ramp_force(t, slope=0.5, start=2.0, duration=7.0))
    expected = ramp_closed_form(osc, 0.5, t - 2.0) - ramp_closed_form(osc, 0.5, t - 9.0)
    assert normwise(held.x, expected) < 1e-12


@pytest.mark.parametrize(
    ("wave", "series"),
    [(ex.square_wave, ex.square_wave_series), (ex.sawtooth_wave, ex.sawtooth_series)],
)
def test_periodic_wave_matches_its_fourier_series_steady_state(wave, series):
    # ωn = 2π, ζ = 0.2, T = 3 s; after 27 s the transient has decayed by e^{−σt} = 3e-15.
    osc = sw.Oscillator.from_zeta(m=1.0, k=(2 * math.pi) ** 2, zeta=0.2)
    t = np.linspace(0.0, 30.0, 6001)  # T/2 = 300 samples: the jumps fall on sample instants
    r = ex.excitation_response(osc, wave(t, amplitude=2.0, period=3.0))
    last = t >= 27.0
    harmonics = 20000  # tail below F/(π m ω² J²) ≈ 4e-10 m, against a response of about 5e-2 m
    steady = ex.periodic_steady_response(
        osc, series(amplitude=2.0, period=3.0, harmonics=harmonics), t[last]
    )
    assert normwise(r.x[last], steady.x) < 1e-10  # measured 1.5e-11 and 1.9e-11


def test_fourier_series_of_the_waves_converge_to_the_waves():
    t = np.linspace(0.0, 2.0, 401)
    for wave, series in (
        (ex.square_wave, ex.square_wave_series),
        (ex.sawtooth_wave, ex.sawtooth_series),
    ):
        sampled = wave(t, amplitude=1.5, period=1.0)
        away = np.abs(sampled.after - sampled.before) == 0  # away from the jumps
        partial = series(amplitude=1.5, period=1.0, harmonics=4000).evaluate(t)
        assert np.max(np.abs(partial[away] - sampled.after[away])) < 0.01
    square = ex.square_wave_series(amplitude=1.0, period=1.0, harmonics=6)
    assert_allclose(
        square.amplitudes, 4 / math.pi * np.array([1, 0, 1 / 3, 0, 1 / 5, 0]), atol=1e-15
    )


def test_single_harmonic_series_is_the_closed_form_steady_state():
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    series = ex.FourierSeries(1.7, np.array([1]), 0.25, np.array([0.0]), np.array([10.0]))
    t = np.linspace(0.0, 20.0, 401)
    steady = ex.periodic_steady_response(osc, series, t)
    reference = sw.forced_response(osc, P0=10.0, omega=1.7, t=t).steady
    assert_allclose(steady.x, reference.x + 0.25 / 8.0, rtol=0, atol=1e-14)
    assert_allclose(steady.v, reference.v, rtol=0, atol=1e-14)
    assert_allclose(steady.phase_lags, sw.phase_lag(osc, [1.7]), rtol=1e-15)


def test_harmonic_force_is_second_order_accurate():
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    errors = []
    for n in (501, 1001):
        t = np.linspace(0.0, 25.0, n)
        r = ex.excitation_response(osc, ex.harmonic_force(t, amplitude=10.0, omega=3.0))
        errors.append(normwise(r.x, sw.forced_response(osc, P0=10.0, omega=3.0, t=t).x))
    assert 3.8 < errors[0] / errors[1] < 4.2


def test_discretisation_against_expm_and_the_zero_order_hold():
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    step = 0.05
    hold = ex.discretise(osc, step)
    system = np.array([[0.0, 1.0], [-4.0, -0.5]])
    assert_allclose(hold.transition, expm(system * step), rtol=1e-14)
    # a constant force: Γ0 + Γ1 = A⁻¹ (Φ − I) B, the zero-order hold
    zoh = np.linalg.solve(system, (expm(system * step) - np.eye(2)) @ np.array([0.0, 0.5]))
    assert_allclose(hold.start_gain + hold.end_gain, zoh, rtol=1e-10)


def test_random_run_against_solve_ivp():
    osc = sw.Oscillator(m=1.5, c=0.3, k=20.0)
    t = np.linspace(0.0, 40.0, 4001)
    forcing = ex.random_force(t, rms=5.0, bandwidth=10.0, seed=42)
    r = ex.excitation_response(osc, forcing, x0=0.01, v0=-0.2)

    def rhs(time, state):
        force = np.interp(time, t, forcing.after)
        return [state[1], (force - osc.c * state[1] - osc.k * state[0]) / osc.m]

    ref = solve_ivp(
        rhs,
        (0.0, 40.0),
        [0.01, -0.2],
        method="DOP853",
        t_eval=t,
        rtol=1e-10,
        atol=1e-13,
        max_step=t[1],
    )
    assert ref.success
    assert normwise(r.x, ref.y[0]) < 1e-8
    assert normwise(r.v, ref.y[1]) < 1e-8


def test_random_force_is_reproducible_band_limited_and_scaled():
    t = np.linspace(0.0, 100.0, 10001)
    first = ex.random_force(t, rms=2.0, bandwidth=5.0, seed=7)
    again = ex.random_force(t, rms=2.0, bandwidth=5.0, seed=7)
    other = ex.random_force(t, rms=2.0, bandwidth=5.0, seed=8)
    assert np.array_equal(first.after, again.after)
    assert not np.allclose(first.after, other.after)
    assert_allclose(np.sqrt(np.mean(first.after**2)), 2.0, rtol=1e-14)
    assert abs(np.mean(first.after)) < 1e-14
    spectrum = np.abs(np.fft.rfft(first.after))
    frequencies = np.fft.rfftfreq(t.size, t[1])
    assert np.max(spectrum[frequencies > 5.0 + 1e-9]) < 1e-10 * np.max(spectrum)
    assert_allclose(first.psd_level, 4.0 / 5.0, rtol=1e-15)


def test_random_response_spectra_match_theory_on_a_long_run():
    # ωn = 2π (1 Hz), ζ = 0.1, flat force band to 5 Hz, 2¹⁷ samples over 2621 s
    osc = sw.Oscillator.from_zeta(m=1.0, k=(2 * math.pi) ** 2, zeta=0.1)
    t = np.arange(2**17) * 0.02
    forcing = ex.random_force(t, rms=1.0, bandwidth=5.0, seed=2024)
    r = ex.excitation_response(osc, forcing)
    spectra = ex.random_response_spectra(osc, forcing, r, segment=4096)
    # the record holds about B T = 2ζ f_n T ≈ 500 independent half-power bandwidths: the RMS of
    # one realisation scatters by about 1/(2√500) ≈ 2 %, so 6 % is three standard deviations
    assert abs(spectra.rms_error) < 0.06
    # the same realisation drives both Welch estimates, so their ratio scatters far less than each
    assert spectra.psd_error < 0.005  # measured 0.0011 to 0.0014 decades over six seeds
    assert spectra.rms == pytest.approx(np.sqrt(np.mean(r.x**2)))


@pytest.mark.parametrize("zeta", [1e-4, 0.01, 0.1, 1.0, 5.0])
def test_band_variance_tends_to_white_noise_closed_form(zeta):
    # ∫_0^∞ |H(2πf)|² S df = S / (4 k c) for one-sided white noise S in N²/Hz
    osc = sw.Oscillator.from_zeta(m=1.0, k=3.0, zeta=zeta)
    # the tail beyond 1e6 Hz is below 1e-17
    variance = random_vibration._band_variance(osc, 2.0, 1e6, 1e-12)
    assert_allclose(variance, 2.0 / (4 * osc.k * osc.c), rtol=1e-10)


def test_single_sample_and_empty_grids():
    osc = sw.Oscillator(m=1.0, c=0.1, k=1.0)
    one = ex.excitation_response(osc, ex.step_force([0.0], amplitude=2.0), x0=0.5, v0=1.0)
    assert one.x.tolist() == [0.5] and one.v.tolist() == [1.0]
    assert_allclose(one.a, [2.0 - 0.1 - 0.5])
    empty = ex.excitation_response(osc, ex.step_force(np.array([]), amplitude=1.0))
    assert empty.x.size == 0


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: ex.step_force([0.0, 1.0, 3.0], amplitude=1.0), "uniformly"),
        (lambda: ex.step_force([[0.0, 1.0]], amplitude=1.0), "t must be one-dimensional"),
        (lambda: ex.step_force([2.0, 1.0, 0.0], amplitude=1.0), "t must increase"),
        (lambda: ex.step_force([0.0, 1.0], amplitude=math.nan), "amplitude"),
        (lambda: ex.step_force([0.0, 1.0], amplitude=1.0, start=math.inf), "start"),
        (
            lambda: ex.rectangular_pulse([0.0, 1.0], amplitude=1.0, start=0.0, duration=0.0),
            "duration",
        ),
        (lambda: ex.impulse_force([0.0, 1.0], area=1.0, time=5.0), "time"),
        (lambda: ex.impulse_force([0.0, 1.0], area=1.0, width=-1.0), "width"),
        (lambda: ex.impulse_force([0.0, 1.0], area="1"), "area"),
        (lambda: ex.ramp_force([0.0, 1.0], slope=1.0, duration=0.0), "duration"),
        (lambda: ex.ramp_force([0.0, 1.0], slope=math.inf), "slope"),
        (lambda: ex.square_wave([0.0, 1.0], amplitude=1.0, period=0.0), "period"),
        (lambda: ex.sawtooth_wave([0.0, 1.0], amplitude=1.0, period=-1.0), "period"),
        (lambda: ex.harmonic_force([0.0, 1.0], amplitude=1.0, omega=-1.0), "omega"),
        (lambda: ex.random_force([0.0, 1.0], rms=-1.0, bandwidth=0.5), "rms"),
        (lambda: ex.random_force([0.0, 1.0], rms=1.0, bandwidth=2.0), "bandwidth"),
        (lambda: ex.random_force([0.0, 1.0], rms=1.0, bandwidth=0.5, seed=-1), "seed"),
        (lambda: ex.random_force([0.0, 1.0], rms=1.0, bandwidth=0.5, seed=1.5), "seed"),
        (lambda: ex.random_force([0.0], rms=1.0, bandwidth=0.5), "at least 2"),
        (lambda: ex.discretise(sw.Oscillator(m=1, c=0, k=1), 0.0), "step"),
        (lambda: ex.excitation_response(sw.Oscillator(m=1, c=0, k=1), [1.0, 2.0]), "forcing"),
        (
            lambda: ex.excitation_response(
                sw.Oscillator(m=1, c=0, k=1), ex.step_force([0.0, 1.0], amplitude=1.0), x0=math.nan
            ),
            "x0",
        ),
        (lambda: ex.square_wave_series(amplitude=1.0, period=1.0, harmonics=0), "harmonics"),
        (lambda: ex.sawtooth_series(amplitude=1.0, period=math.nan, harmonics=3), "period"),
        (
            lambda: ex.periodic_steady_response(
                sw.Oscillator(m=1.0, c=0.0, k=(6 * math.pi) ** 2),
                ex.square_wave_series(amplitude=1.0, period=1.0, harmonics=5),
                [0.0],
            ),
            "harmonic 3",
        ),
        (
            lambda: ex.random_response_spectra(
                sw.Oscillator(m=1, c=1, k=1),
                ex.step_force([0.0, 1.0], amplitude=1.0),
                sw.free_response(sw.Oscillator(m=1, c=1, k=1), x0=1, v0=0, t=[0.0, 1.0]),
            ),
            "RandomForcing",
        ),
        (  # Welch lines 12.5 Hz apart: none in a 0.5 Hz band (a mean of nothing before)
            lambda: ex.random_response_spectra(
                sw.Oscillator(m=1, c=1, k=1),
                noise := ex.random_force(np.linspace(0.0, 10.0, 1001), rms=1.0, bandwidth=0.5),
                ex.excitation_response(sw.Oscillator(m=1, c=1, k=1), noise),
                segment=8,
            ),
            "segment = 8",
        ),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()


@pytest.mark.parametrize(
    ("osc", "step", "name"),
    [
        (sw.Oscillator(m=1e-30, c=0.0, k=1e30), 2.5, "ωn"),  # ωnΔt = 2.5e30: was NaN
        (sw.Oscillator(m=1.0, c=0.0, k=1.0), 1.0000001e6, "ωn"),
        (sw.Oscillator(m=1e-30, c=1e30, k=1e-30), 1.0, "c/m"),  # cΔt/m = 1e60: was NaN
    ],
)
def test_a_step_beyond_the_exponential_s_range_is_refused(osc, step, name):
    with pytest.raises(ValueError, match=f"step must be at most .*{name}"):
        ex.discretise(osc, step)


def test_discretisation_at_the_largest_step_phase():
    """ωnΔt = 1e6 rad, undamped, m = k = 1: Φ is the rotation by 1e6 rad and a unit constant
    force leaves x = 1 − cos ωnΔt, v = sin ωnΔt (by hand), the angle taken from mpmath."""
    hold = ex.discretise(sw.Oscillator(m=1.0, c=0.0, k=1.0), ex.MAX_STEP_PHASE)
    cos, sin = float(mpmath.cos(10**6)), float(mpmath.sin(10**6))
    assert_allclose(hold.transition, [[cos, sin], [-sin, cos]], rtol=0, atol=1e-7)
    assert_allclose(hold.start_gain + hold.end_gain, [1.0 - cos, sin], rtol=0, atol=1e-7)
