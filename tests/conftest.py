"""Shared test configuration: a derandomised hypothesis profile so that CI failures reproduce."""

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "sdofweb",
    derandomize=True,
    deadline=None,
    max_examples=200,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("sdofweb")

_ACCURACY_LINES = pytest.StashKey[list[str]]()


@pytest.fixture(scope="session")
def accuracy_report(request: pytest.FixtureRequest) -> list[str]:
    """Lines the accuracy tests add, printed in the terminal summary at the end of the run."""
    return request.config.stash.setdefault(_ACCURACY_LINES, [])


def pytest_terminal_summary(terminalreporter, exitstatus, config) -> None:
    """Print the worst normwise errors found against the high-precision reference."""
    lines = config.stash.get(_ACCURACY_LINES, [])
    if lines:
        terminalreporter.section("accuracy against the 60-digit mpmath reference")
        for line in lines:
            terminalreporter.write_line(line)
