"""Derived quantities of a configuration, as the time page lists them."""

from __future__ import annotations

import math
from dataclasses import dataclass

from sdofweb.app.parameters import Config
from sdofweb.frequency import amplification, frequency_response, phase_lag

__all__ = [
    "Derived",
    "derived_quantities",
]


@dataclass(frozen=True)
class Derived:
    """One derived quantity for display.

    Attributes
    ----------
    symbol : str
        LaTeX symbol, e.g. ``r"\\omega_n"``.
    name : str
        Plain-text name, e.g. ``"natural frequency"``.
    value : float or None
        Value in ``unit``; None when it does not apply (e.g. ωd of an overdamped system).
    unit : str
        Unit in plain text; ``""`` when dimensionless.
    """

    symbol: str
    name: str
    value: float | None
    unit: str


def derived_quantities(config: Config) -> tuple[Derived, ...]:
    """The quantities the time page lists for ``config``, in display order.

    Parameters
    ----------
    config : Config
        The configuration: its oscillator, start x0 (m), v0 (m/s), force amplitude P0 (N) and
        forcing frequency ω (rad/s).

    Returns
    -------
    tuple of Derived
        ωn, fn, ζ, ωd, c_c, δ, Q, the free amplitude X and phase φ of x0 e^{−σt}…, the static
        deflection P0/k, the steady amplitude P0|H|, the amplification k|H| and the phase lag ψ
        at the current forcing frequency. Three values can be ``math.inf``, never NaN: Q when
        c = 0 (or ζ underflows), and P0|H| and k|H| at undamped resonance, where there is no
        steady state (and near it where c is so small that |H| or P0|H| passes float64; see
        :func:`~sdofweb.frequency.frequency_response`).
    """
    osc = config.oscillator
    amplitude_phase = osc.free_amplitude_phase(config.x0, config.v0)
    free_amplitude, free_phase = amplitude_phase if amplitude_phase else (None, None)
    gain = float(amplification(osc, config.omega))
    receptance = abs(complex(frequency_response(osc, config.omega)))
    steady = config.P0 * receptance if math.isfinite(receptance) else math.inf
    return (
        Derived(r"\omega_n", "natural frequency", osc.omega_n, "rad/s"),
        Derived(r"f_n", "natural frequency", osc.f_n, "Hz"),
        Derived(r"\zeta", "damping ratio", osc.zeta, ""),
        Derived(r"\omega_d", "damped frequency", osc.omega_d or None, "rad/s"),
        Derived(r"c_c", "critical damping", osc.c_critical, "N·s/m"),
        Derived(r"\delta", "log decrement", osc.log_decrement, ""),
        Derived(r"Q", "quality factor", osc.quality_factor, ""),
        Derived(r"X", "free amplitude", free_amplitude, "m"),
        Derived(
            r"\varphi", "free phase", None if free_phase is None else math.degrees(free_phase), "°"
        ),
        Derived(r"P_0/k", "static deflection", osc.static_deflection(config.P0), "m"),
        Derived(r"P_0\lvert H\rvert", "steady amplitude", steady if config.forced else 0.0, "m"),
        Derived(r"k\lvert H\rvert", "amplification at ω", gain, ""),
        Derived(r"\psi", "phase lag at ω", math.degrees(float(phase_lag(osc, config.omega))), "°"),
    )
