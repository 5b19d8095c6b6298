"""Records as students bring them: a free decay under white noise at 20–30 % of its amplitude,
a 50 Hz mains hum at 10–30 %, a slow linear or exponential drift. The oracle is the ζ and fn the
record was written with; each must be found within four of the stated standard errors (the
noise is white after the clean-up, so the errors mean what they say), with a note saying what
was taken out."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import sdofweb

#: (fn in Hz, ζ, sampling rate in Hz): 1–8 Hz, 0.01–0.05, 100–1000 Hz.
CASES = [(2.0, 0.02, 200.0), (5.0, 0.03, 1000.0), (1.0, 0.01, 100.0)]


def _decay(fn, zeta, rate, rng):
    """A free decay down to 5 % of its amplitude (1 m), with 1 % sensor noise."""
    duration = min(math.log(20) / (zeta * 2 * math.pi * fn), 30.0)
    t = np.arange(0.0, duration, 1.0 / rate)
    omega_n = 2 * math.pi * fn
    y = np.exp(-zeta * omega_n * t) * np.cos(omega_n * math.sqrt(1 - zeta**2) * t - 0.3)
    return t, y + rng.normal(0.0, 0.01, t.size)


def _file(t, y):
    rows = "".join(f"{a:.6f},{b:.6g}\n" for a, b in zip(t, y, strict=True))
    return ("time (s),x (m)\n" + rows).encode()


def _check(found, zeta, fn, said):
    fit = found.result.identification.fit
    f_n_se = fit.omega_n_se / (2 * math.pi)
    assert abs(fit.zeta - zeta) < 4 * fit.zeta_se, (fit.zeta, fit.zeta_se)
    assert abs(fit.f_n - fn) < 4 * f_n_se, (fit.f_n, f_n_se)
    assert fit.zeta_se < 0.15 * zeta  # a result, not a shrug
    assert found.result.band is None  # no band-pass: the noise stays white
    if said:
        assert any(said in choice for choice in found.choices), found.choices


NUISANCES = {
    # White noise near 20 % is sometimes fitted as it is (then without a note).
    "white noise 20 %": (lambda t, rng: rng.normal(0.0, 0.2, t.size), ""),
    "white noise 30 %": (lambda t, rng: rng.normal(0.0, 0.3, t.size), "noise averaged down"),
    "hum 30 %": (lambda t, rng: 0.3 * np.sin(2 * math.pi * 50.0 * t + 1.0), "mains hum"),
    "linear drift": (lambda t, rng: 0.5 * t / t[-1], "slow drift"),
    "exponential drift": (lambda t, rng: 0.5 * (1 - np.exp(-2 * t / t[-1])), "slow drift"),
}


@pytest.mark.parametrize("fn, zeta, rate", CASES)
@pytest.mark.parametrize("nuisance", list(NUISANCES))
def test_noise_hum_and_drift_are_taken_out(fn, zeta, rate, nuisance):
    if nuisance == "hum 30 %" and rate == 100.0:
        pytest.skip("50 Hz sampled at 100 Hz lies on the Nyquist frequency: see the next test")
    rng = np.random.default_rng(7)
    t, y = _decay(fn, zeta, rate, rng)
    add, said = NUISANCES[nuisance]
    # A plain fit of the raw record refuses most of these ("no free decay stands out",
    # "not one damped oscillation"): the decay is plain to the eye all the same.
    found = sdofweb.identify_file(_file(t, y + add(t, rng)))
    _check(found, zeta, fn, said)


@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), noise=st.floats(0.2, 0.3))
def test_white_noise_over_seeds(seed, noise):
    fn, zeta, rate = 2.0, 0.02, 200.0
    rng = np.random.default_rng(seed)
    t, y = _decay(fn, zeta, rate, rng)
    found = sdofweb.identify_file(_file(t, y + rng.normal(0.0, noise, t.size)))
    _check(found, zeta, fn, "")


def test_noise_that_hides_the_decay_is_refused_with_what_to_do():
    # 8 Hz, ζ = 0.05, at 500 Hz with noise at 40 % of the swing: ten cycles to 5 %, three of
    # them above the noise even averaged over three samples.
    rng = np.random.default_rng(3)
    t, y = _decay(8.0, 0.05, 500.0, rng)
    with pytest.raises(ValueError, match="no free decay stands out") as refused:
        sdofweb.identify_file(_file(t, y + rng.normal(0.0, 0.4, t.size)))
    assert "record a larger swing" in str(refused.value)
    assert "% of the first swing" in str(refused.value)
