"""The URL's query string read into a configuration: every value checked against its quantity's
range, anything else dropped and named in a sentence that never quotes raw input.

>>> parse_query({"m": "3", "k": "<script>"}).ignored
(Ignored(name='k', reason='k is not a number'),)
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from sdofweb.app.parameters import (
    DAMPING_MODES,
    PRESETS_BY_KEY,
    QUANTITIES,
    Config,
    Quantity,
    format_number,
)


@dataclass(frozen=True)
class Ignored:
    """A URL parameter that was not used, and why (a sentence that never quotes raw input).

    Attributes
    ----------
    name : str
        The parameter's name, e.g. ``"k"``; ``"unknown"`` for all unknown names together.
    reason : str
        Why it was not used, e.g. ``"k is not a number"``.
    """

    name: str
    reason: str


@dataclass(frozen=True)
class ParsedQuery:
    """The result of :func:`parse_query`.

    Attributes
    ----------
    config : Config
        Defaults, then the preset if one was named, then every valid value from the URL.
    ignored : tuple of Ignored
        What was not used, one entry per parameter; unknown parameter names are counted in a
        single entry named ``"unknown"`` and are never repeated.
    """

    config: Config
    ignored: tuple[Ignored, ...]


#: URL parameters that a page reads for itself (the Exercises page's exercise and seed, the Class
#: page's class code and student id): the sidebar keeps them in the URL beside its own, and
#: :func:`parse_query` leaves them alone.
PAGE_PARAMETERS = ("exercise", "seed", "code", "student")

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?", re.ASCII)
_MAX_TEXT = 40


def parse_number(quantity: Quantity, text: str) -> float | Ignored:
    """Read one URL value for ``quantity``: a float within range, or the reason it is ignored.

    Parameters
    ----------
    quantity : Quantity
        The quantity the value is for.
    text : str
        The raw URL value.

    Returns
    -------
    float or Ignored
        The value in the quantity's unit, or an :class:`Ignored` whose reason quotes the value only
        when it is a well-formed number (so hostile text is never echoed).
    """
    name = quantity.name
    stripped = text.strip()
    if not stripped:
        return Ignored(name, f"{name} is empty")
    if len(stripped) > _MAX_TEXT or not _NUMBER.fullmatch(stripped):
        lowered = stripped.lower().lstrip("+-")
        if lowered in ("nan", "inf", "infinity"):
            return Ignored(name, f"{name} is not finite")
        return Ignored(name, f"{name} is not a number")
    value = float(stripped)
    if not math.isfinite(value):
        return Ignored(name, f"{name} is not finite")
    unit = f" {quantity.unit}" if quantity.unit else ""
    if value < quantity.minimum:
        return Ignored(
            name,
            f"{name} = {format_number(value)} is below the minimum "
            f"{format_number(quantity.minimum)}{unit}",
        )
    if value > quantity.maximum:
        return Ignored(
            name,
            f"{name} = {format_number(value)} is above the maximum "
            f"{format_number(quantity.maximum)}{unit}",
        )
    return value


def parse_query(params: Mapping[str, str]) -> ParsedQuery:
    """Turn URL query parameters into a :class:`Config` and a list of what was ignored.

    Parameters
    ----------
    params : Mapping of str to str
        Query parameters as Streamlit gives them (last value of each name). Any may be missing.
        ``preset`` names a preset to start from; ``damping_mode`` is ``"c"`` or ``"zeta"``; the
        numeric names are those of :data:`QUANTITIES`. If ``damping_mode`` is absent, damping is
        read from ``zeta`` when only ``zeta`` is given, otherwise from ``c``. The names in
        :data:`PAGE_PARAMETERS` belong to a page and are neither read nor counted as unknown.

    Returns
    -------
    ParsedQuery
        Never raises for any input strings.
    """
    ignored: list[Ignored] = []
    base = Config()
    preset_key = params.get("preset")
    if preset_key is not None:
        if preset_key in PRESETS_BY_KEY:
            base = PRESETS_BY_KEY[preset_key].config
        else:
            ignored.append(Ignored("preset", "preset is not one of the known presets"))
    values: dict[str, Any] = {}  # Config fields of several types, by name
    mode = params.get("damping_mode")
    if mode is None:
        if "zeta" in params and "c" not in params:
            values["damping_mode"] = "zeta"
        elif "c" in params:
            values["damping_mode"] = "c"
    elif mode in DAMPING_MODES:
        values["damping_mode"] = mode
    else:
        ignored.append(Ignored("damping_mode", "damping_mode is neither c nor zeta"))
    active_mode = values.get("damping_mode", base.damping_mode)
    for name, quantity in QUANTITIES.items():
        if name not in params:
            continue
        if name in ("c", "zeta") and name != active_mode:
            ignored.append(Ignored(name, f"{name} is unused: damping is given as {active_mode}"))
            continue
        parsed = parse_number(quantity, str(params[name]))
        if isinstance(parsed, Ignored):
            ignored.append(parsed)
        else:
            values[name] = parsed
            if name == "duration":  # a duration in the link wins over the following window
                values["duration_follows"] = False
    parts = params.get("parts")
    if parts is not None:
        if parts in ("0", "1"):
            values["parts"] = parts == "1"
        else:
            ignored.append(Ignored("parts", "parts is neither 0 nor 1"))
    known = {"preset", "damping_mode", "parts", *QUANTITIES, *PAGE_PARAMETERS}
    unknown = sum(1 for name in params if name not in known)
    if unknown:
        plural = "s" if unknown > 1 else ""
        ignored.append(Ignored("unknown", f"{unknown} unknown parameter{plural}"))
    values["damping_mode"] = active_mode  # the damping given, else the base's in that form
    values["damping"] = values.pop(active_mode, getattr(base, active_mode))
    return ParsedQuery(dataclasses.replace(base, **values), tuple(ignored))
