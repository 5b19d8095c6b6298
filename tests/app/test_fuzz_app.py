"""Hostile input to every public function of the app's numpy layers (parameters, derived
quantities, the teaching content, the exercises and their feedback, the shared link): finite
numbers or a ValueError, as for the core (the harness is in ``tests/fuzzing.py``). The chart
builders and the Streamlit layer are tested by the pages' own tests."""

from __future__ import annotations

from collections import defaultdict

import pytest
from fuzzing import (  # bounded_memory: an autouse fixture, capping each test's memory
    APP_MODULES,
    BY_NAME,
    IN_RANGE_BY_NAME,
    assert_each_returned_enough,
    bounded_memory,  # noqa: F401
    check_outcome,
    fuzz,
    fuzz_function,
    parameters_without_strategy,
    stale_table_keys,
    targets,
)
from hypothesis import given
from hypothesis import strategies as st

#: Not fuzzed: the answer sheet's console entry reads sys.argv and prints.
NOT_FUZZED = ("app.content.answer_sheet.main",)
TARGETS = [(label, f) for label, f in targets(APP_MODULES) if label not in NOT_FUZZED]


@pytest.mark.parametrize(("label", "function"), TARGETS, ids=[label for label, _ in TARGETS])
def test_public_function_returns_finite_numbers_or_raises_value_error(label, function):
    fuzz_function(label, function)


def test_config_methods():
    returned = defaultdict(list)

    @fuzz(max_examples=30)
    @given(config=st.one_of(BY_NAME["config"], IN_RANGE_BY_NAME["config"]))
    def call_each(config):
        for name in ("times", "sample_count", "samples_per_period", "response", "to_query"):
            label = f"Config.{name}"
            returned[label].append(check_outcome(label, getattr(config, name)))

    call_each()
    assert_each_returned_enough(returned)


def test_every_parameter_has_a_strategy():
    """A parameter name without a strategy gets bare floats; that must be a float parameter."""
    unknown = parameters_without_strategy(TARGETS)
    assert not unknown, f"add a strategy to BY_NAME for: {sorted(unknown)}"


def test_the_walk_found_the_app_layers_below_the_ui():
    labels = {label for label, _ in TARGETS}
    assert {"app.parameters.drive", "app.content.feedback.assess"} <= labels
    assert not any(label.startswith(("app.charts", "app.ui")) for label in labels)


def test_every_table_names_a_fuzzed_function():
    stale = stale_table_keys(TARGETS, app=True)
    assert not stale, f"not a fuzzed function: {sorted(stale)}"
