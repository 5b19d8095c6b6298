"""Decode Plotly 7 figure JSON, whose numpy arrays arrive as {"dtype": ..., "bdata": base64}."""

from __future__ import annotations

import base64
import json

import numpy as np


def decode(value: object) -> np.ndarray:
    """A trace property as a numpy array: base64 ``bdata`` decoded, plain lists converted."""
    if isinstance(value, dict) and "bdata" in value:
        array = np.frombuffer(base64.b64decode(value["bdata"]), dtype=value["dtype"])
        return array.reshape(value["shape"]) if "shape" in value else array
    return np.asarray(value, dtype=float)


def trace_xy(trace: dict) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) of a scatter trace; x rebuilt from ``x0`` and ``dx`` when no x array is sent."""
    y = decode(trace["y"])
    if "x" in trace:
        return decode(trace["x"]), y
    return trace.get("x0", 0.0) + trace.get("dx", 1.0) * np.arange(y.size), y


def figure(spec: str) -> dict:
    """The figure dict of a JSON spec (``st.plotly_chart``'s or ``fig.to_json()``)."""
    return json.loads(spec)
