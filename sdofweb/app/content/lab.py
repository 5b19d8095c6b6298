"""The lab pages' text: an estimate with its standard error, and the table of what a free decay
identified (Markdown with inline LaTeX, for the page to show). No Streamlit, no Plotly."""

from __future__ import annotations

import math
from collections.abc import Sequence

from sdofweb.elements import STANDARD_GRAVITY
from sdofweb.identification import Identification
from sdofweb.lab import DampingModels, Identified

__all__ = [
    "damping_verdict",
    "identification_rows",
    "identification_table",
    "processing_notes",
    "value_with_error",
]

#: How the lab's choices that changed the record before the fit begin (sdofweb.lab): a band-pass
#: around one spectral line, or hum, drift or noise taken out.
_PROCESSING = ("Band-pass", "Before the fit")

_TWO_PI = 2.0 * math.pi


def processing_notes(choices: Sequence[str]) -> list[str]:
    """The lab's choices that changed the record before the fit, which the page shows as notes
    (the column and the window it chose are shown on the record's chart instead).

    Parameters
    ----------
    choices : sequence of str
        What ``sdofweb.lab`` chose, in its words.

    Returns
    -------
    list of str
        The band-pass and the cleaning (hum, drift, noise) sentences, in their order.
    """
    return [choice for choice in choices if choice.startswith(_PROCESSING)]


def value_with_error(value: float, error: float) -> str:
    """``value ± error`` with the error to two significant digits and the value to match.

    Parameters
    ----------
    value, error : float
        An estimate and its standard error, in the same unit.

    Returns
    -------
    str
        E.g. ``"0.020002 ± 0.000018"``; six significant digits alone when the error is not a
        positive finite number.
    """
    if not (math.isfinite(error) and error > 0.0 and math.isfinite(value)):
        return f"{value:.6g}"
    decimals = 1 - math.floor(math.log10(error))
    if decimals > 0:
        decimals = min(decimals, 15)
        return f"{value:.{decimals}f} ± {error:.{decimals}f}"
    scale = 10.0 ** (-decimals)
    return f"{round(value / scale) * scale:.0f} ± {round(error / scale) * scale:.0f}"


def identification_rows(result: Identification) -> list[tuple[str, str, str]]:
    """The two estimates side by side: (quantity with unit, from the peaks, from the fit ± s.e.).

    Parameters
    ----------
    result : Identification
        From :func:`sdofweb.identification.identify_free_decay`.

    Returns
    -------
    list of tuple of str
        Rows for ζ, ωd, ωn, fₙ, σ and δ (names with inline LaTeX, for Markdown); "—" where an
        estimate does not give the quantity (all of the peaks' column without two clear peaks).
    """
    peaks, fit = result.decrement, result.fit
    if peaks is None:
        from_peaks = ["—"] * 6
    else:
        from_peaks = [
            f"{peaks.zeta:.5g}",
            f"{peaks.omega_d:.6g}",
            f"{peaks.omega_n:.6g}",
            f"{peaks.omega_n / _TWO_PI:.6g}",
            "—",
            f"{peaks.log_decrement:.5g}",
        ]
    span = "" if peaks is None else f" over n = {peaks.n_cycles} cycles"
    from_fit = [
        ("damping ratio $\\zeta$ (–)", value_with_error(fit.zeta, fit.zeta_se)),
        (
            "damped natural frequency $\\omega_d$ (rad/s)",
            value_with_error(fit.omega_d, fit.omega_d_se),
        ),
        ("natural frequency $\\omega_n$ (rad/s)", value_with_error(fit.omega_n, fit.omega_n_se)),
        ("natural frequency $f_n$ (Hz)", value_with_error(fit.f_n, fit.omega_n_se / _TWO_PI)),
        ("decay rate $\\sigma = \\zeta\\omega_n$ (1/s)", value_with_error(fit.sigma, fit.sigma_se)),
        (f"log decrement $\\delta${span} (–)", "—"),
    ]
    return [(name, peak, fitted) for (name, fitted), peak in zip(from_fit, from_peaks, strict=True)]


def identification_table(result: Identification) -> str:
    """:func:`identification_rows` as a Markdown table, the peaks beside the fit.

    Parameters
    ----------
    result : Identification
        From :func:`sdofweb.identification.identify_free_decay`.

    Returns
    -------
    str
        A header row and one row per quantity.
    """
    rows = ["| quantity | from the peaks | least-squares fit ± standard error |", "|---|---|---|"]
    rows += [
        f"| {name} | {peaks} | {fitted} |" for name, peaks, fitted in identification_rows(result)
    ]
    return "\n".join(rows)


def damping_verdict(
    damping: DampingModels, unit: str, identified: Identified, omega_n: float
) -> str:
    """Which damping explains the crests better, with the misfits, and what dry friction means.

    Parameters
    ----------
    damping : sdofweb.lab.DampingModels
        The crests against both envelopes.
    unit : str
        The record's unit.
    identified : sdofweb.lab.Identified
        What the record measures (a translation gives μ, a rotation F/k in rad).
    omega_n : float
        The identified natural frequency in rad/s.

    Returns
    -------
    str
        Two or three sentences, Markdown without user text.
    """
    said = (
        f"The crests above a tenth of the largest, fitted by least squares with two parameters "
        f"each: rms misfit {damping.viscous_rms:.3g} {unit} for an exponential envelope "
        f"(viscous damping, the same ζ at every amplitude) against {damping.coulomb_rms:.3g} "
        f"{unit} for a straight one (dry friction, the crests falling by the same amount "
        f"{damping.drop_per_cycle:.3g} {unit} a cycle). "
    )
    if damping.better == "viscous":
        return said + "Viscous damping explains the record better: the ζ above holds."
    said += "Dry (Coulomb) friction explains the record better: ζ grows as the amplitude falls. "
    friction = damping.friction_displacement
    if identified.motion == "translation" and friction is not None:
        mu = friction * omega_n**2 / STANDARD_GRAVITY
        said += (
            f"The crests fall by 4F/k a cycle, so F/k = {friction:.3g} m; for a body sliding on "
            f"a level surface (F = μ m g) μ = (F/k) ωn²/g = {mu:.3g}."
        )
    elif identified.motion == "rotation" and friction is not None:
        said += (
            f"The crests fall by 4T/κ a cycle, so the friction torque T over the torsional "
            f"stiffness κ is {friction:.3g} rad."
        )
    return said
