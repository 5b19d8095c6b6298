"""Shared test configuration: a derandomised hypothesis profile so that CI failures reproduce."""

from hypothesis import HealthCheck, settings

settings.register_profile(
    "sdofweb",
    derandomize=True,
    deadline=None,
    max_examples=200,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("sdofweb")
