"""A record of several modes (a struck rod) is fitted band-passed around its strongest line,
with that mode's ζ and fn; noise and steady tones stay refused."""

import math

import numpy as np
import pytest

import sdofweb
from sdofweb import lab
from sdofweb.measurement import Record

RATE = 2000.0
T = np.arange(0, 8, 1 / RATE)


def _mode(amplitude, f_n, zeta):
    omega = 2 * math.pi * f_n
    return amplitude * np.exp(-zeta * omega * T) * np.cos(omega * math.sqrt(1 - zeta**2) * T)


def _record(y):
    return Record(
        t=T, y=y, quantity="displacement", unit="m", time_name="t", value_name="x", notes=()
    )


# A cantilever's second mode is 6.27 times its first (β₂L/β₁L)² = (4.694/1.875)²; 13 Hz is
# closer, 2.6 times; the second mode is the stronger in the last case.
CASES = [((1.0, 5.0, 0.01), (0.6, 31.35, 0.004)), ((1.0, 5.0, 0.01), (1.0, 13.0, 0.004))]


@pytest.mark.parametrize("noise", [0.0, 0.002])
@pytest.mark.parametrize(("first", "second"), CASES, ids=["6.27 times", "2.6 times"])
def test_two_modes_are_fitted_around_the_strongest_with_its_zeta_and_fn(first, second, noise):
    y = _mode(*first) + _mode(*second) + noise * np.random.default_rng(2).standard_normal(T.size)
    found = lab.identify_record(_record(y))
    fit = found.identification.fit
    # The mode written into the record: the first, whose spectral line is the stronger.
    assert fit.f_n == pytest.approx(first[1], rel=1e-4, abs=0)
    assert fit.zeta == pytest.approx(first[2], rel=0.01, abs=0)
    (said,) = [c for c in found.choices if c.startswith("Band-pass")]
    assert "holds 2 modes" in said and f"{first[1]:.4g}" in said
    assert found.band is not None and found.band[0] < first[1] < found.band[1] < second[1]
    assert not any(w.startswith("The fit leaves a residual") for w in found.identification.warnings)
    assert lab.spectral_lines(T, y) == pytest.approx([first[1], second[1]], rel=2e-3, abs=0)


def test_the_other_mode_can_be_asked_for():
    first, second = CASES[0]
    y = _mode(*first) + _mode(*second)
    found = lab.identify_record(_record(y), mode=31.35)
    fit = found.identification.fit
    assert fit.f_n == pytest.approx(second[1], rel=1e-4, abs=0)
    assert fit.zeta == pytest.approx(second[2], rel=0.01, abs=0)
    assert "around the line at 31.35 Hz, as asked" in found.choices[0]
    with pytest.raises(ValueError, match="mode = 5000"):
        lab.identify_record(_record(y), mode=5000.0)


@pytest.mark.parametrize(
    "y",
    [
        np.random.default_rng(5).standard_normal(T.size),
        np.cos(2 * np.pi * 5 * T)
        + 0.5 * np.cos(2 * np.pi * 31 * T)
        + 0.01 * np.random.default_rng(6).standard_normal(T.size),
    ],
    ids=["white noise", "two steady tones"],
)
def test_noise_and_steady_tones_stay_refused(y):
    with pytest.raises(ValueError):
        lab.identify_record(_record(y))


def test_a_struck_rod_file_is_identified_through_identify_file():
    first, second = CASES[0]
    y = _mode(*first) + _mode(*second)
    text = "time (s),a (m/s^2)\n" + "".join(f"{a:.4f},{b:.6f}\n" for a, b in zip(T, y, strict=True))
    fit = sdofweb.identify_file(text.encode()).result.identification.fit
    assert fit.f_n == pytest.approx(5.0, rel=1e-4, abs=0)
    assert fit.zeta == pytest.approx(0.01, rel=0.01, abs=0)
