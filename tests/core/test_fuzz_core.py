"""Hostile input to every public function of the core: finite numbers or a ValueError (the
harness, its strategies and its tables are in ``tests/fuzzing.py``). The size limit
``sdofweb._checks.MAX_VALUES`` is tested by lowering it, never by allocating it."""

from __future__ import annotations

from collections import defaultdict

import numpy as np
import pytest
from fuzzing import (  # bounded_memory: an autouse fixture, capping each test's memory
    BY_NAME,
    CORE_MODULES,
    IN_RANGE_BY_NAME,
    IN_RANGE_SCALARS,
    assert_each_returned_enough,
    assert_enough_returned,
    bounded_memory,  # noqa: F401
    check_outcome,
    extreme_floats,
    fuzz,
    fuzz_function,
    moderate,
    moderate_oscillators,
    moderate_times,
    oscillators,
    parameters_without_strategy,
    stale_table_keys,
    targets,
    times,
)
from hypothesis import given
from hypothesis import strategies as st

import sdofweb
from sdofweb import _checks, validation
from sdofweb.oscillator import Oscillator

TARGETS = targets(CORE_MODULES)


@pytest.mark.parametrize(("label", "function"), TARGETS, ids=[label for label, _ in TARGETS])
def test_public_function_returns_finite_numbers_or_raises_value_error(label, function):
    fuzz_function(label, function)


OSCILLATOR_PROPERTIES = sorted(
    name for name, value in vars(Oscillator).items() if isinstance(value, property)
)
hostile_or_moderate = st.one_of(extreme_floats, moderate)


def test_oscillator_properties_and_methods():
    returned = defaultdict(list)

    @fuzz(max_examples=100)
    @given(
        osc=st.one_of(oscillators, moderate_oscillators),
        P0=hostile_or_moderate,
        x0=hostile_or_moderate,
        v0=hostile_or_moderate,
    )
    def call_each(osc, P0, x0, v0):
        for name in OSCILLATOR_PROPERTIES:
            if name == "regime":
                assert osc.regime in sdofweb.REGIMES
                continue
            label = f"Oscillator.{name}"
            returned[label].append(check_outcome(label, lambda name=name: getattr(osc, name)))
        for label, call in [
            ("Oscillator.static_deflection", lambda: osc.static_deflection(P0)),
            ("Oscillator.free_amplitude_phase", lambda: osc.free_amplitude_phase(x0, v0)),
        ]:
            returned[label].append(check_outcome(label, call))

    call_each()
    assert_each_returned_enough(returned)


def test_oscillator_from_zeta():
    returned = []

    @fuzz(max_examples=100)
    @given(
        st.one_of(
            st.tuples(extreme_floats, extreme_floats, extreme_floats),
            st.tuples(moderate, moderate, IN_RANGE_SCALARS["zeta"]),
        )
    )
    def call(arguments):
        m, k, zeta = arguments
        label = "Oscillator.from_zeta"
        returned.append(check_outcome(label, lambda: Oscillator.from_zeta(m=m, k=k, zeta=zeta)))

    call()
    assert_enough_returned("Oscillator.from_zeta", returned)


def test_fourier_series_evaluate():
    returned = []

    @fuzz(max_examples=30)
    @given(
        series=st.one_of(BY_NAME["series"], IN_RANGE_BY_NAME["series"]),
        t=st.one_of(times, moderate_times),
    )
    def call(series, t):
        label = "FourierSeries.evaluate"
        returned.append(check_outcome(label, lambda: series.evaluate(t)))

    call()
    assert_enough_returned("FourierSeries.evaluate", returned)


def test_every_parameter_has_a_strategy():
    """A parameter name without a strategy gets bare floats; that must be a float parameter."""
    unknown = parameters_without_strategy(TARGETS)
    assert not unknown, f"add a strategy to BY_NAME for: {sorted(unknown)}"


def test_the_walk_found_the_core():
    labels = {label for label, _ in TARGETS}
    assert {"response.free_response", "frequency.frequency_response", "oscillator.Oscillator"} <= (
        labels
    )
    assert len(labels) > 50
    assert not any(label.startswith("app.") for label in labels)
    assert {"sdofweb.response", "sdofweb.beams", "sdofweb.identification"} <= set(CORE_MODULES)


def test_every_table_names_a_fuzzed_function():
    stale = stale_table_keys(TARGETS, app=False)
    assert not stale, f"not a fuzzed function: {sorted(stale)}"


# -- the size limit, without allocating it ------------------------------------------------


LIMITED = [
    ("free_response", lambda t: sdofweb.free_response(Oscillator(1, 0.1, 1), x0=1, v0=0, t=t)),
    (
        "forced_response",
        lambda t: sdofweb.forced_response(Oscillator(1, 0.1, 1), P0=1, omega=1, t=t),
    ),
    ("frequency_response", lambda w: sdofweb.frequency_response(Oscillator(1, 0.1, 1), w)),
    ("amplification", lambda w: sdofweb.amplification(Oscillator(1, 0.1, 1), w)),
    ("phase_lag", lambda w: sdofweb.phase_lag(Oscillator(1, 0.1, 1), w)),
]


@pytest.mark.parametrize(("name", "call"), LIMITED, ids=[name for name, _ in LIMITED])
def test_more_samples_than_the_limit_is_a_value_error(monkeypatch, name, call):
    monkeypatch.setattr(_checks, "MAX_VALUES", 1000)  # time arrays
    monkeypatch.setattr(validation, "MAX_VALUES", 1000)  # other arrays
    call(np.linspace(0.0, 1.0, 1000))  # at the limit: fine
    with pytest.raises(ValueError, match="at most 1000"):
        call(np.linspace(0.0, 1.0, 1001))
    with pytest.raises(ValueError, match="at most 1000"):  # a 0-byte view of 10^6 samples
        call(np.broadcast_to(np.float64(0.5), (10**6,)))


def test_a_huge_view_of_time_samples_is_refused_before_it_is_copied():
    huge = np.broadcast_to(np.float64(0.0), (10**12,))  # 8 TB if copied; 0 bytes as a view
    with pytest.raises(ValueError, match="at most"):
        sdofweb.free_response(Oscillator(1.0, 0.1, 1.0), x0=1.0, v0=0.0, t=huge)


def test_a_huge_view_of_frequencies_is_refused_without_a_copy():
    huge = np.broadcast_to(np.float64(1.0), (10**12,))
    with pytest.raises(ValueError, match="at most"):
        sdofweb.frequency_response(Oscillator(1.0, 0.1, 1.0), huge)
