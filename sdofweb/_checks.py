"""Input validation shared by the core: every failure is a ValueError naming the parameter."""

from __future__ import annotations

import math
from numbers import Real

import numpy as np

#: The largest number of time samples one call accepts; beyond this a call would exhaust memory.
MAX_SAMPLES = 50_000_000


def finite(name: str, value: object) -> float:
    """Return ``value`` as a float, or raise ValueError if it is not a finite real number."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(
        value, (Real, np.floating, np.integer)
    ):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{name} must be finite, got {number!r}")
    return number


def positive(name: str, value: object) -> float:
    """Return ``value`` as a float, or raise ValueError unless it is finite and > 0."""
    number = finite(name, value)
    if number <= 0.0:
        raise ValueError(f"{name} must be > 0, got {number!r}")
    return number


def non_negative(name: str, value: object) -> float:
    """Return ``value`` as a float, or raise ValueError unless it is finite and >= 0."""
    number = finite(name, value)
    if number < 0.0:
        raise ValueError(f"{name} must be >= 0, got {number!r}")
    return number


def time_array(t: object) -> np.ndarray:
    """Return a copy of ``t`` as a 1-D float64 array of finite times >= 0, or raise ValueError."""
    try:
        array = np.array(t, dtype=np.float64)  # a copy: results make it read-only
    except (TypeError, ValueError):
        raise ValueError(f"t must be a 1-D array of numbers, got {type(t).__name__}") from None
    if array.ndim != 1:
        raise ValueError(f"t must be one-dimensional, got an array of shape {array.shape}")
    if array.size > MAX_SAMPLES:
        raise ValueError(f"t must have at most {MAX_SAMPLES} samples, got {array.size}")
    if not np.all(np.isfinite(array)):
        raise ValueError("t must be finite, got NaN or infinity in t")
    if array.size and array.min() < 0.0:
        raise ValueError(f"t must be >= 0, got t = {float(array.min())!r}")
    return array


def frequency_array(omega: object) -> np.ndarray:
    """Return ``omega`` as a float64 array of any shape of finite frequencies >= 0, or raise."""
    try:
        array = np.asarray(omega, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"omega must be numbers in rad/s, got {type(omega).__name__}") from None
    if array.size > MAX_SAMPLES:
        raise ValueError(f"omega must have at most {MAX_SAMPLES} values, got {array.size}")
    if not np.all(np.isfinite(array)):
        raise ValueError("omega must be finite, got NaN or infinity in omega")
    if array.size and array.min() < 0.0:
        raise ValueError(f"omega must be >= 0, got omega = {float(array.min())!r}")
    return array
