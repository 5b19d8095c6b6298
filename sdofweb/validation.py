"""The core's checks of a physical input, for code built on the core.

Every function of the core checks its inputs this way; a caller that builds its own objects from
numbers (a configuration read from a form, a drawing scaled to a motion) can hold them to the
same range with the same message. Each check returns the value as a float (or a float64 array)
and raises :class:`ValueError` naming the parameter and the value otherwise.

The range, one for the whole core: every physical input, in SI units, is limited to
``|value| <= MAX_MAGNITUDE`` (1e30, far beyond any physical system, and small enough that every
product the core's formulas form stays inside float64); a quantity that must be > 0 and is
divided by (m, k, lengths, EI, periods …) must also be ``>= MIN_POSITIVE`` (1e-30). Quantities
that may be 0, damping c above all, have no lower bound: subnormal damping is the undamped
oscillator. Arrays hold at most ``MAX_VALUES`` values, checked before anything is copied.

>>> from sdofweb import validation
>>> validation.positive("m", 2)
2.0
>>> validation.positive("m", -1.0)
Traceback (most recent call last):
    ...
ValueError: m must be > 0, got -1.0
"""

from __future__ import annotations

import math
from numbers import Real

import numpy as np

__all__ = [
    "MAX_MAGNITUDE",
    "MAX_VALUES",
    "MIN_POSITIVE",
    "finite",
    "finite_array",
    "non_negative",
    "positive",
]

#: The largest number of values one array may hold; beyond this a call would exhaust memory.
MAX_VALUES = 50_000_000

#: The largest magnitude of any physical input, in SI units (s, m, kg, N, rad/s, Pa, ...).
MAX_MAGNITUDE = 1e30

#: The smallest value of a quantity that must be > 0 and is divided by (m, k, lengths, EI, ...).
MIN_POSITIVE = 1e-30


def _in_range(name: str, number: float) -> float:
    if not math.isfinite(number):
        raise ValueError(f"{name} must be finite, got {number!r}")
    if abs(number) > MAX_MAGNITUDE:
        raise ValueError(f"{name} must be within ±{MAX_MAGNITUDE:g} (SI units), got {number!r}")
    return number


def finite(name: str, value: object) -> float:
    """``value`` as a float, if it is a real number within ±:data:`MAX_MAGNITUDE`.

    Parameters
    ----------
    name : str
        The parameter's name, the first word of the message.
    value : object
        The value to check: a Python or numpy real number (not a bool, not a string).

    Returns
    -------
    float
        ``value`` as a float, unchanged.

    Raises
    ------
    ValueError
        If ``value`` is not a real number, is NaN or infinite, or exceeds 1e30 in magnitude.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(
        value, (Real, np.floating, np.integer)
    ):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    try:
        number = float(value)
    except OverflowError:  # an integer beyond float64
        raise ValueError(f"{name} must be finite, got {value!r}") from None
    return _in_range(name, number)


def positive(name: str, value: object) -> float:
    """``value`` as a float, if :data:`MIN_POSITIVE` <= value <= :data:`MAX_MAGNITUDE`.

    For a quantity that is divided by (m, k, a length, a period …), in SI units.

    Parameters
    ----------
    name : str
        The parameter's name, the first word of the message.
    value : object
        The value to check: a Python or numpy real number.

    Returns
    -------
    float
        ``value`` as a float, unchanged.

    Raises
    ------
    ValueError
        If ``value`` is not a real number in [1e-30, 1e30].
    """
    number = finite(name, value)
    if number <= 0.0:
        raise ValueError(f"{name} must be > 0, got {number!r}")
    if number < MIN_POSITIVE:
        raise ValueError(f"{name} must be >= {MIN_POSITIVE:g} (SI units), got {number!r}")
    return number


def non_negative(name: str, value: object) -> float:
    """``value`` as a float, if 0 <= value <= :data:`MAX_MAGNITUDE`.

    No lower bound beyond 0: a subnormal value (damping 1e-310 N·s/m) is accepted.

    Parameters
    ----------
    name : str
        The parameter's name, the first word of the message.
    value : object
        The value to check: a Python or numpy real number.

    Returns
    -------
    float
        ``value`` as a float, unchanged.

    Raises
    ------
    ValueError
        If ``value`` is not a real number in [0, 1e30].
    """
    number = finite(name, value)
    if number < 0.0:
        raise ValueError(f"{name} must be >= 0, got {number!r}")
    return number


def _number_array(name: str, values: object, what: str, *, signed: bool = False) -> np.ndarray:
    """``values`` as a float64 array in range (>= 0 unless ``signed``), its size checked first."""
    if isinstance(values, np.ndarray) and values.size > MAX_VALUES:
        raise ValueError(f"{name} must have at most {MAX_VALUES} values, got {values.size}")
    try:
        array = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{name} must be {what}, got {type(values).__name__}") from None
    if array.size > MAX_VALUES:
        raise ValueError(f"{name} must have at most {MAX_VALUES} values, got {array.size}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite, got NaN or infinity in {name}")
    if array.size and float(np.max(np.abs(array))) > MAX_MAGNITUDE:
        raise ValueError(
            f"{name} must be within ±{MAX_MAGNITUDE:g} (SI units), "
            f"got {name} = {float(array.flat[np.argmax(np.abs(array))])!r}"
        )
    if not signed and array.size and array.min() < 0.0:
        raise ValueError(f"{name} must be >= 0, got {name} = {float(array.min())!r}")
    return array


def finite_array(name: str, values: object, what: str = "numbers") -> np.ndarray:
    """``values`` as a float64 array of any shape, if every value is within ±1e30.

    Parameters
    ----------
    name : str
        The parameter's name, the first word of the message.
    values : object
        Anything numpy reads as an array of numbers, at most :data:`MAX_VALUES` of them.
    what : str, optional
        What the values are, for the message when they are not numbers, e.g.
        ``"displacements in m"``.

    Returns
    -------
    numpy.ndarray
        The values as float64, the same shape (the caller's array itself when it already is one).

    Raises
    ------
    ValueError
        If ``values`` is not numbers, holds NaN, infinity or a value beyond 1e30 in magnitude, or
        holds more than :data:`MAX_VALUES` values.
    """
    return _number_array(name, values, what, signed=True)
