"""Bad input raises a ValueError naming the parameter and its value; odd valid input just works."""

from __future__ import annotations

import dataclasses
import math
import re
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_array_equal

from sdofweb import (
    Oscillator,
    amplification,
    forced_response,
    free_response,
    frequency_response,
    phase_lag,
)

OSC = Oscillator(m=2.0, c=1.0, k=8.0)
T = np.linspace(0.0, 5.0, 11)
NOT_NUMBERS = ["1.0", None, 1j, [1.0], True]
NOT_FINITE = [math.nan, math.inf, -math.inf]


def raises_naming(name: str, value: object):
    """pytest.raises(ValueError) with a message that starts with ``name`` and shows ``value``."""
    return pytest.raises(ValueError, match=rf"^{re.escape(name)}\b.*{re.escape(repr(value))}")


# --- the oscillator -------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["m", "k"])
@pytest.mark.parametrize("value", [0.0, -1.0, -1e-300])
def test_mass_and_stiffness_must_be_positive(name, value):
    params = {"m": 2.0, "c": 1.0, "k": 8.0, name: value}
    with raises_naming(name, value):
        Oscillator(**params)


def test_damping_must_not_be_negative():
    with raises_naming("c", -0.5):
        Oscillator(m=2.0, c=-0.5, k=8.0)
    with raises_naming("zeta", -0.1):
        Oscillator.from_zeta(m=2.0, k=8.0, zeta=-0.1)


@pytest.mark.parametrize("name", ["m", "c", "k"])
@pytest.mark.parametrize("value", NOT_FINITE + NOT_NUMBERS)
def test_oscillator_rejects_non_finite_and_non_numbers(name, value):
    params = {"m": 2.0, "c": 1.0, "k": 8.0, name: value}
    with raises_naming(name, value):
        Oscillator(**params)


@pytest.mark.parametrize("name", ["m", "k", "zeta"])
@pytest.mark.parametrize("value", NOT_FINITE + NOT_NUMBERS)
def test_from_zeta_rejects_non_finite_and_non_numbers(name, value):
    params = {"m": 2.0, "k": 8.0, "zeta": 0.1, name: value}
    with raises_naming(name, value):
        Oscillator.from_zeta(**params)


@pytest.mark.parametrize(
    "m, k, message",
    [
        (1e-300, 1e300, r"m must be >= 1e-30 \(SI units\), got 1e-300"),
        (1e300, 1e300, r"m must be within ±1e\+30 \(SI units\), got 1e\+300"),
        (1.0, 1e31, r"k must be within ±1e\+30 \(SI units\), got 1e\+31"),
        (1.0, 1e-31, r"k must be >= 1e-30 \(SI units\), got 1e-31"),
    ],
)
def test_oscillator_rejects_parameters_outside_the_stated_range(m, k, message):
    # Beyond |value| <= 1e30 and m, k >= 1e-30 the natural frequency could leave float64.
    with pytest.raises(ValueError, match=message):
        Oscillator(m=m, c=0.0, k=k)


def test_the_range_edges_are_accepted_and_subnormal_damping_too():
    for m, k in [(1e-30, 1e30), (1e30, 1e-30), (1e30, 1e30), (1e-30, 1e-30)]:
        osc = Oscillator(m=m, c=5e-324, k=k)
        assert osc.regime == "underdamped"
        assert math.isclose(osc.omega_n, math.sqrt(k) / math.sqrt(m))


def test_oscillator_accepts_numpy_scalars_and_integers_and_is_frozen():
    osc = Oscillator(m=np.float64(2.0), c=np.int64(1), k=8)
    assert (osc.m, osc.c, osc.k) == (2.0, 1.0, 8.0)
    assert all(type(value) is float for value in (osc.m, osc.c, osc.k))
    with pytest.raises(dataclasses.FrozenInstanceError):
        osc.m = 3.0


@pytest.mark.parametrize("value", NOT_FINITE + NOT_NUMBERS)
def test_methods_reject_bad_scalars(value):
    with raises_naming("P0", value):
        OSC.static_deflection(value)
    with raises_naming("x0", value):
        OSC.free_amplitude_phase(value, 0.0)
    with raises_naming("v0", value):
        OSC.free_amplitude_phase(0.0, value)


# --- responses ------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["x0", "v0"])
@pytest.mark.parametrize("value", NOT_FINITE + NOT_NUMBERS)
def test_free_response_rejects_bad_initial_conditions(name, value):
    kwargs = {"x0": 0.1, "v0": 0.0, name: value}
    with raises_naming(name, value):
        free_response(OSC, t=T, **kwargs)


@pytest.mark.parametrize("name", ["P0", "omega", "x0", "v0"])
@pytest.mark.parametrize("value", NOT_FINITE + NOT_NUMBERS)
def test_forced_response_rejects_bad_scalars(name, value):
    kwargs = {"P0": 1.0, "omega": 2.0, "x0": 0.1, "v0": 0.0, name: value}
    with raises_naming(name, value):
        forced_response(OSC, t=T, **kwargs)


def test_forcing_frequency_must_not_be_negative():
    with raises_naming("omega", -1.0):
        forced_response(OSC, P0=1.0, omega=-1.0, t=T)
    for function in (frequency_response, amplification, phase_lag):
        with pytest.raises(ValueError, match=r"^omega must be >= 0.*-1\.0"):
            function(OSC, [1.0, -1.0])
        with pytest.raises(ValueError, match=r"^omega must be finite"):
            function(OSC, [1.0, math.nan])
        with pytest.raises(ValueError, match=r"^omega must be"):
            function(OSC, "fast")


BAD_TIMES = [
    ([[0.0, 1.0], [2.0, 3.0]], r"^t must be one-dimensional.*\(2, 2\)"),
    (1.0, r"^t must be one-dimensional"),
    (None, r"^t must be"),
    ("0 1 2", r"^t must be"),
    ([0.0, math.nan], r"^t must be finite"),
    ([0.0, math.inf], r"^t must be finite"),
    ([0.0, 1.0, -0.5], r"^t must be >= 0.*-0\.5"),
    ([0.0, 1j], r"^t must be"),
]


@pytest.mark.parametrize("t, message", BAD_TIMES)
def test_times_must_be_a_finite_non_negative_1d_array(t, message):
    with pytest.raises(ValueError, match=message):
        free_response(OSC, x0=0.1, v0=0.0, t=t)
    with pytest.raises(ValueError, match=message):
        forced_response(OSC, P0=1.0, omega=2.0, t=t)


# --- odd but valid input --------------------------------------------------------------------


def responses(t):
    """The free and the forced response, each with its steady and transient parts."""
    forced = forced_response(OSC, P0=3.0, omega=1.5, t=t, x0=0.1, v0=-0.2)
    return [free_response(OSC, x0=0.1, v0=-0.2, t=t), forced, forced.steady, forced.transient]


@pytest.mark.parametrize("t", [[], [0.0], [2.5], [0.0, 0.0, 1.0], T.tolist(), T[::-1].copy()])
def test_any_length_and_order_of_times_gives_arrays_shaped_like_t(t):
    expected = np.asarray(t, dtype=float)
    for r in responses(t):
        assert_array_equal(r.t, expected)
        for q in "xva":
            array = getattr(r, q)
            assert array.shape == expected.shape and array.dtype == np.float64
            assert np.all(np.isfinite(array))


def test_a_single_time_gives_the_value_of_the_whole_window():
    whole = free_response(OSC, x0=0.1, v0=-0.2, t=T)
    for i in (0, 3, len(T) - 1):
        alone = free_response(OSC, x0=0.1, v0=-0.2, t=[T[i]])
        for q in "xva":
            assert getattr(alone, q)[0] == pytest.approx(getattr(whole, q)[i], rel=1e-14, abs=1e-15)
    at_zero = free_response(OSC, x0=0.1, v0=-0.2, t=[0.0])
    assert (at_zero.x[0], at_zero.v[0]) == (0.1, -0.2)
    assert at_zero.a[0] == pytest.approx((-1.0 * -0.2 - 8.0 * 0.1) / 2.0, rel=1e-15, abs=0)


def test_results_are_read_only_and_the_callers_array_is_not():
    t = T.copy()
    results = responses(t)
    for r in results:
        for q in "txva":
            array = getattr(r, q)
            assert not array.flags.writeable
            with pytest.raises(ValueError, match="read-only"):
                array[0] = 1.0
    assert t.flags.writeable
    t[0] = 0.5  # the caller keeps a writable array, and the results do not follow its changes
    assert all(r.t[0] == 0.0 for r in results)


def test_frequency_response_keeps_the_shape_of_omega():
    assert frequency_response(OSC, 2.0).shape == ()
    assert frequency_response(OSC, []).shape == (0,)
    grid = np.linspace(0.0, 10.0, 12).reshape(3, 4)
    for function in (frequency_response, amplification, phase_lag):
        assert function(OSC, grid).shape == (3, 4)
    assert frequency_response(OSC, grid).dtype == np.complex128


@pytest.mark.parametrize("zeta", [0.0, 1e-10, 0.3, 1.0, 1.0 + 1e-12, 10.0])
@pytest.mark.parametrize("periods", [1e-300, 1e-8, 1e3, 1e6])
def test_extreme_windows_stay_finite_without_warnings(zeta, periods):
    """Tiny and very long windows, light and stiff systems: finite results, no RuntimeWarning."""
    for m, k in [(1e-2, 1e3), (1e2, 1e-2)]:
        osc = Oscillator.from_zeta(m=m, k=k, zeta=zeta)
        t = np.linspace(0.0, periods / osc.omega_n, 50)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            for beta in (0.0, 1e-3, 1.0, 10.0):
                r = forced_response(osc, P0=k, omega=beta * osc.omega_n, t=t, x0=1.0, v0=-1.0)
                for part in (r, r.steady, r.transient):
                    assert all(np.all(np.isfinite(getattr(part, q))) for q in "xva")


# --- the public checks (sdofweb.validation), for code built on the core ----------------------


def test_the_public_checks_accept_the_stated_range_edges_exactly():
    from sdofweb import validation

    # the bounds written out by hand (the module docstring's 1e-30 and 1e30), not its constants
    assert validation.positive("m", 1e-30) == 1e-30
    assert validation.positive("m", 1e30) == 1e30
    assert validation.non_negative("c", 5e-324) == 5e-324  # subnormal damping is accepted
    assert validation.non_negative("c", 0.0) == 0.0
    assert validation.finite("x0", -1e30) == -1e30
    three = validation.finite("n", np.int64(3))
    assert three == 3.0 and type(three) is float


@pytest.mark.parametrize(
    ("check", "value", "shown"),
    [
        ("positive", 0.0, "0.0"),
        ("positive", 9.9e-31, "9.9e-31"),
        ("positive", 1.0000000000000002e30, "1.0000000000000002e+30"),
        ("positive", math.nan, "nan"),
        ("non_negative", -5e-324, "-5e-324"),
        ("non_negative", math.inf, "inf"),
        ("finite", True, "True"),
        ("finite", "1.0", "'1.0'"),
        ("finite", 10**400, "1" + "0" * 400),
    ],
)
def test_the_public_checks_refuse_naming_the_parameter_and_the_value(check, value, shown):
    from sdofweb import validation

    with pytest.raises(ValueError, match=rf"^k\b.*{re.escape(shown)}"):
        getattr(validation, check)("k", value)


def test_the_public_array_check_keeps_the_shape_and_refuses_what_is_out_of_range():
    from sdofweb import validation

    array = validation.finite_array("x", [[1, -2], [3, 4]])
    assert array.dtype == np.float64 and array.shape == (2, 2)
    assert_array_equal(array, [[1.0, -2.0], [3.0, 4.0]])
    with pytest.raises(ValueError, match=r"^x must be finite"):
        validation.finite_array("x", [1.0, math.nan])
    with pytest.raises(ValueError, match=r"^x must be within ±1e\+30.*-2e\+30"):
        validation.finite_array("x", [1.0, -2e30])
    with pytest.raises(ValueError, match=r"^x must be displacements in m, got dict"):
        validation.finite_array("x", {"a": 1}, "displacements in m")


@given(
    st.one_of(
        st.floats(allow_nan=False, allow_infinity=True),
        st.floats(min_value=1e-32, max_value=1e-28),  # about the lower bound
        st.floats(min_value=1e28, max_value=1e32),  # about the upper bound
    )
)
def test_positive_accepts_exactly_the_values_from_1e_minus_30_to_1e30(value):
    from sdofweb import validation

    if 1e-30 <= value <= 1e30:
        assert validation.positive("m", value) == value
    else:
        with pytest.raises(ValueError, match=r"^m must"):
            validation.positive("m", value)
