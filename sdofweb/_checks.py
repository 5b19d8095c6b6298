"""Input validation shared by the core: every failure is a ValueError naming the parameter.

The range policy, one for the whole core: every physical input, in SI units, is limited to
``|value| <= MAX_MAGNITUDE`` (1e30, far beyond any physical system, and small enough that every
product the formulas form stays inside float64); a quantity that must be > 0 and is divided by
(m, k, lengths, EI, periods, ...) must also be ``>= MIN_POSITIVE`` (1e-30). Quantities that may be
0, damping c above all, have no lower bound: subnormal damping is the undamped oscillator.
Integer counts (harmonics, points, modes, n) are at most ``MAX_COUNT``; time and frequency arrays
at most ``MAX_VALUES`` values, checked before anything is copied.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from numbers import Integral

import numpy as np

from sdofweb.validation import (
    MAX_MAGNITUDE,
    MAX_VALUES,
    MIN_POSITIVE,
    finite,
    finite_array,
    non_negative,
    positive,
)
from sdofweb.validation import _number_array as _number_array

__all__ = [
    "MAX_COUNT",
    "MAX_MAGNITUDE",
    "MAX_VALUES",
    "MIN_POSITIVE",
    "count",
    "finite",
    "finite_array",
    "float64_range",
    "frequency_array",
    "in_float64",
    "non_negative",
    "non_negative_array",
    "positive",
    "time_array",
]

#: The largest integer count (harmonics, points, modes, cycles, n) one call accepts.
MAX_COUNT = 100_000


def count(name: str, value: object, minimum: int = 0, maximum: int = MAX_COUNT) -> int:
    """Return ``value`` as an int, or raise ValueError unless it is an integer in [min, max]."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (Integral, np.integer)):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    number = int(value)
    if number < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {number!r}")
    if number > maximum:
        raise ValueError(f"{name} must be <= {maximum}, got {number!r}")
    return number


def non_negative_array(name: str, values: object, what: str = "numbers") -> np.ndarray:
    """Return ``values`` as a float64 array, any shape, of numbers in [0, 1e30], or raise."""
    return _number_array(name, values, what)


def time_array(t: object) -> np.ndarray:
    """Return a copy of ``t`` as a 1-D float64 array of times in [0, MAX_MAGNITUDE], or raise.

    The size is checked before the copy, so a broadcast view of 10^12 samples is refused
    without allocating it.
    """
    if isinstance(t, np.ndarray) and t.size > MAX_VALUES:
        raise ValueError(f"t must have at most {MAX_VALUES} samples, got {t.size}")
    try:
        array = np.array(t, dtype=np.float64)  # a copy: results make it read-only
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"t must be a 1-D array of numbers, got {type(t).__name__}") from None
    if array.ndim != 1:
        raise ValueError(f"t must be one-dimensional, got an array of shape {array.shape}")
    if array.size > MAX_VALUES:
        raise ValueError(f"t must have at most {MAX_VALUES} samples, got {array.size}")
    if not np.all(np.isfinite(array)):
        raise ValueError("t must be finite, got NaN or infinity in t")
    if array.size and array.min() < 0.0:
        raise ValueError(f"t must be >= 0, got t = {float(array.min())!r}")
    if array.size and array.max() > MAX_MAGNITUDE:
        raise ValueError(f"t must be <= {MAX_MAGNITUDE:g} s, got t = {float(array.max())!r}")
    return array


def frequency_array(omega: object) -> np.ndarray:
    """Return ``omega`` as a float64 array, any shape, of frequencies in [0, 1e30] rad/s."""
    return non_negative_array("omega", omega, "numbers in rad/s")


def in_float64(what: str, *values: object) -> None:
    """Raise ValueError unless every number in ``values`` is finite.

    For results that can still leave float64 for inputs inside the stated range (a steady
    amplitude P0/(cω) with subnormal damping): ``what`` names the combination of inputs.
    """
    for value in values:
        if not np.all(np.isfinite(np.asarray(value))):
            raise ValueError(f"{what} give a result out of float64 range")


@contextmanager
def float64_range(what: str) -> Iterator[None]:
    """A block in which a float64 overflow raises ValueError saying ``what`` is out of range."""
    try:
        with np.errstate(over="raise", invalid="raise"):
            yield
    except FloatingPointError:
        raise ValueError(f"{what} give a result out of float64 range") from None
