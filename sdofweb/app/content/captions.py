"""Text alternatives of the charts: one sentence per chart with its key numbers and units.

Each function returns the caption drawn under a chart, for readers who cannot see the chart (a
screen reader reads it out) and for everyone who wants the numbers. Numbers have 4 significant
digits. The quantities come from the core modules that own them; nothing is computed twice.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from sdofweb import elements, energy, frequency, phenomena, transmissibility
from sdofweb.app import _mechanism as mechanism
from sdofweb.app import regimes
from sdofweb.app.parameters import Config, format_number
from sdofweb.frequency import amplification_peak
from sdofweb.oscillator import Oscillator

__all__ = [
    "animation",
    "animation_notes",
    "base_excitation",
    "damping_regimes",
    "decrement",
    "energy_balance",
    "forced",
    "frequency_response",
    "hanging",
    "hanging_hidden",
    "no_force_parts",
    "phase_lag",
    "phase_portrait",
    "roots",
    "time_response",
    "transmissibility_family",
]


def _n(value: float | None) -> str:
    """``value`` to 4 significant digits, with a true minus sign; ∞ for an unbounded value, —
    where there is none."""
    if value is None:
        return "—"
    if math.isinf(value):
        return "∞" if value > 0 else "−∞"
    return format_number(value + 0.0, 4).replace("-", "−")  # + 0.0 turns −0.0 into 0.0


def _system(osc: Oscillator) -> str:
    return (
        f"m = {_n(osc.m)} kg, k = {_n(osc.k)} N/m, c = {_n(osc.c)} N·s/m ({osc.regime}); "
        f"ωn = {_n(osc.omega_n)} rad/s, ζ = {_n(osc.zeta)}"
    )


def _steady(osc: Oscillator, P0: float, omega: float) -> str:
    """The steady state under P0 sin(ωt); without damping the forced part, which is no steady
    state beside a free part that never dies out, or its growth at resonance."""
    if frequency.undamped_resonance(osc, omega):
        return (
            f"at ω = ωn there is no steady state: the amplitude grows at P₀/(2mωn) = "
            f"{_n(P0 / (2.0 * osc.m * osc.omega_n))} m/s"
        )
    amplitude, lag = energy.steady_amplitude_phase(osc, P0=P0, omega=omega)
    motion = f"{_n(amplitude)} m lagging the force by {_n(math.degrees(lag))}°"
    if osc.c > 0.0:
        return f"steady amplitude {motion}"
    return f"forced part x_p of amplitude {motion}, beside a free part that never dies out"


def time_response(config: Config, comparison_c: Sequence[float] = ()) -> str:
    """Caption of the time page's x, v, a chart.

    Parameters
    ----------
    config : Config
        The configuration drawn.
    comparison_c : sequence of float, optional
        Damping coefficients in N·s/m of the further displacements drawn dashed.

    Returns
    -------
    str
        The system, ωn, ζ, and how the motion goes: the decay envelope ±X e^(−σt) in m of a free
        underdamped motion, the constant amplitude of an undamped one, the steady amplitude in m
        and lag in degrees of a forced one.
    """
    osc = config.oscillator
    text = f"x, v, a against t for {_system(osc)}; "
    if config.forced:
        text += f"driven by P₀ sin ωt with P₀ = {_n(config.P0)} N, ω = {_n(config.omega)} rad/s: "
        text += _steady(osc, config.P0, config.omega)
    elif config.x0 == 0.0 and config.v0 == 0.0:
        text += "x₀ = 0 m and v₀ = 0 m/s, so the mass stays at rest"
    else:
        amplitude_phase = osc.free_amplitude_phase(config.x0, config.v0)
        if amplitude_phase is None:
            text += f"from x₀ = {_n(config.x0)} m it returns to rest without oscillating"
        elif osc.c == 0.0:
            text += f"it oscillates with constant amplitude {_n(amplitude_phase[0])} m"
        elif regimes.free_envelope(config) is None:  # its envelope never meets it in the window
            text += (
                f"it swings so slowly beside its decay (ωd = {_n(osc.omega_d)} rad/s against "
                f"σ = {_n(osc.sigma)} 1/s) that it returns to rest almost as a critically "
                "damped motion does"
            )
        else:
            text += f"the crests decay inside ±{_n(amplitude_phase[0])} e^(−{_n(osc.sigma)}t) m"
    if comparison_c:
        text += "; dashed for comparison: c = " + ", ".join(_n(c) for c in comparison_c)
        text += " N·s/m"
    return text + "."


def frequency_response(osc: Oscillator, omega: float, family: Sequence[float]) -> str:
    """Caption of the frequency page's k|H| and ψ chart.

    Parameters
    ----------
    osc : Oscillator
        The current system.
    omega : float
        Forcing frequency in rad/s, marked on the chart.
    family : sequence of float
        The damping ratios of the grey family (dimensionless).

    Returns
    -------
    str
        ζ, the family, k|H| and ψ in degrees at ω, and the resonance peak.
    """
    beta = omega / osc.omega_n
    omega_peak, height = amplification_peak(osc)
    if math.isinf(height):
        peak = "unbounded at β = 1 (no damping)"
    elif omega_peak == 0.0:
        peak = "none: k|H| falls from 1 at β = 0 (ζ ≥ 1/√2)"
    else:
        peak = (
            f"k|H| = {_n(height)} at β = {_n(omega_peak / osc.omega_n)} "
            f"(ω = {_n(omega_peak)} rad/s)"
        )
    gain = float(frequency.amplification(osc, omega))
    lag = math.degrees(float(frequency.phase_lag(osc, omega)))
    return (
        f"k|H| and ψ against β = ω/ωn for ζ = {_n(osc.zeta)} over the ζ = {_n(family[0])}…"
        f"{_n(family[-1])} family; at ω = {_n(omega)} rad/s (β = {_n(beta)}), "
        f"k|H| = {_n(gain)}, ψ = {_n(lag)}°; peak {peak}."
    )


def damping_regimes(curves: Sequence[phenomena.RegimeCurve]) -> str:
    """Caption of the chart of one motion under several dampings.

    Parameters
    ----------
    curves : sequence of RegimeCurve
        The curves drawn.

    Returns
    -------
    str
        Each ζ with its regime and how many times its x(t) crosses zero.
    """
    parts = []
    for curve in curves:
        x = curve.response.x
        crossings = int(np.count_nonzero(np.signbit(x[1:]) != np.signbit(x[:-1])))
        times = {0: "never", 1: "once"}.get(crossings, f"{crossings} times")
        parts.append(f"ζ = {_n(curve.oscillator.zeta)} ({curve.oscillator.regime}) {times}")
    start = curves[0].response
    return (
        f"x(t) from x₀ = {_n(start.x[0])} m, v₀ = {_n(start.v[0])} m/s; x crosses zero: "
        + ", ".join(parts)
        + ". Only an underdamped curve oscillates about x = 0."
    )


def roots(osc: Oscillator) -> str:
    """Caption of the s-plane chart: the roots of m s² + c s + k = 0 in 1/s.

    Parameters
    ----------
    osc : Oscillator
        The system.

    Returns
    -------
    str
        The two roots, and where they move as c grows.
    """
    s1, s2 = osc.roots
    if s1.imag:
        where = (
            f"s = {_n(s1.real)} ± {_n(abs(s1.imag))}i 1/s, on the circle |s| = ωn = "
            f"{_n(osc.omega_n)} rad/s"
        )
    else:
        where = f"s = {_n(s1.real)} and {_n(s2.real)} 1/s, both on the real axis"
    return (
        f"Roots for c = {_n(osc.c)} N·s/m: {where}. As c grows they meet at s = −ωn when "
        f"c = c_c = {_n(osc.c_critical)} N·s/m, then split along the real axis."
    )


def decrement(reading: phenomena.DecrementReading) -> str:
    """Caption of the logarithmic decrement chart.

    Parameters
    ----------
    reading : DecrementReading
        The crests found and δ.

    Returns
    -------
    str
        δ measured from the first two crests in m, beside the exact δ.
    """
    exact = f"exact 2πζ/√(1 − ζ²) = {_n(reading.exact)}"
    if not reading.measured.size:
        return f"x(t) with fewer than two crests in the window; δ {exact}."
    x1, x2 = reading.peak_x[:2]
    return (
        f"x(t) with its crests marked: δ = ln(x₁/x₂) = {_n(reading.measured[0])} from crests "
        f"{_n(x1)} m and {_n(x2)} m ({exact})."
    )


def forced(osc: Oscillator, *, P0: float, omega: float, beat_period: float | None) -> str:
    """Caption of the chart of total, steady and transient x under P0 sin(ωt).

    Parameters
    ----------
    osc : Oscillator
        The system.
    P0 : float
        Force amplitude in N.
    omega : float
        Forcing frequency in rad/s.
    beat_period : float or None
        Beat period in s when the system is undamped and detuned, else None.

    Returns
    -------
    str
        The parts drawn, the forcing, the steady amplitude in m and lag in degrees (at undamped
        resonance the growth rate in m/s instead), and the beat period.
    """
    parts = "Total, steady and transient x"
    if frequency.undamped_resonance(osc, omega):
        parts = "Total x, the resonant term x_p growing as t, and the free part"
    elif not osc.c > 0.0:
        parts = "Total x, the forced part x_p and the free part, neither dying out without damping"
    text = (
        f"{parts} for P₀ = {_n(P0)} N at ω = {_n(omega)} rad/s "
        f"(ωn = {_n(osc.omega_n)} rad/s, ζ = {_n(osc.zeta)}); {_steady(osc, P0, omega)}"
    )
    if beat_period is not None:
        text += f"; beat period {_n(beat_period)} s"
    return text + "."


def no_force_parts(osc: Oscillator) -> str:
    """What the parts of an unforced motion are (the time page, parts asked for, P₀ = 0).

    Parameters
    ----------
    osc : Oscillator
        The system.

    Returns
    -------
    str
        With damping the motion is all transient; without, it is a free vibration that never
        dies out, neither transient nor steady.
    """
    if osc.c > 0.0:
        return "No force acts (P₀ = 0): the motion is all transient, there is no steady part."
    return (
        "No force acts (P₀ = 0): the motion is all free vibration, and without damping it never "
        "dies out: neither a transient nor a steady part."
    )


def phase_lag(amplitude: float, lag: float, omega: float) -> str:
    """Caption of the chart of P/P0 and x_p/X over two forcing periods.

    Parameters
    ----------
    amplitude : float
        Steady amplitude X in m.
    lag : float
        Phase lag ψ in rad.
    omega : float
        Forcing frequency in rad/s, > 0.

    Returns
    -------
    str
        The two periods in s, X in m, ψ in degrees and the time lag ψ/ω in s.
    """
    return (
        f"P/P₀ and x_p/X over two periods 4π/ω = {_n(4.0 * math.pi / omega)} s; X = "
        f"{_n(amplitude)} m; each crest of x comes ψ/ω = {_n(lag / omega)} s after the force's "
        f"(ψ = {_n(math.degrees(lag))}°)."
    )


def base_excitation(osc: Oscillator, *, Y: float, omega: float, x0: float, v0: float) -> str:
    """Caption of the chart of the motion under a base moving as Y sin(ωt).

    Parameters
    ----------
    osc : Oscillator
        The system, its spring and damper attached to the base.
    Y : float
        Base amplitude in m.
    omega : float
        Base frequency in rad/s, > 0.
    x0, v0 : float
        The mass's initial displacement (m) and velocity (m/s).

    Returns
    -------
    str
        The base motion, the start, and the steady amplitudes of x and z = x − y in m (or that
        there is none, at undamped resonance).
    """
    beta = omega / osc.omega_n
    text = (
        f"Base motion y = Y sin ωt with Y = P₀/k = {_n(Y)} m at ω = {_n(omega)} rad/s "
        f"(β = {_n(beta)}), the mass's absolute motion x and its motion relative to the base "
        f"z = x − y, from x₀ = {_n(x0)} m, v₀ = {_n(v0)} m/s; "
    )
    if frequency.undamped_resonance(osc, omega):
        return text + "at ω = ωn without damping there is no steady state: x and z grow as t."
    ratio = float(transmissibility.transmissibility(osc.zeta, beta))
    relative = float(transmissibility.unbalance_ratio(osc.zeta, beta))
    return text + (
        f"steady amplitudes |X| = |X/Y| Y = {_n(ratio)} × {_n(Y)} m = {_n(ratio * Y)} m and "
        f"|Z| = |Z/Y| Y = {_n(relative * Y)} m."
    )


def transmissibility_family(zetas: Sequence[float], osc: Oscillator, omega: float) -> str:
    """Caption of the transmissibility and rotating-unbalance chart.

    Parameters
    ----------
    zetas : sequence of float
        The family's damping ratios (dimensionless).
    osc : Oscillator
        The current system.
    omega : float
        The forcing frequency in rad/s.

    Returns
    -------
    str
        Both ratios at the current β = ω/ωn and ζ, and the isolation threshold β = √2.
    """
    beta = omega / osc.omega_n
    ratio = float(transmissibility.transmissibility(osc.zeta, beta))
    unbalance = float(transmissibility.unbalance_ratio(osc.zeta, beta))
    return (
        f"|X/Y| (top) and m X/(m₀ e) (bottom) against β for ζ = {_n(zetas[0])}…{_n(zetas[-1])}; "
        f"at ω = {_n(omega)} rad/s (β = {_n(beta)}) with ζ = {_n(osc.zeta)}: |X/Y| = "
        f"{_n(ratio)}, m X/(m₀ e) = {_n(unbalance)}. Every curve has |X/Y| = 1 at β = √2 and "
        f"isolates beyond, from ω = {_n(math.sqrt(2.0) * osc.omega_n)} rad/s."
    )


def energy_balance(balance: energy.EnergyBalance) -> str:
    """Caption of the energy chart.

    Parameters
    ----------
    balance : EnergyBalance
        The energies drawn, in J.

    Returns
    -------
    str
        E0, the energy dissipated and the work put in by the end, and the largest residual, in J.
    """
    work = balance.input_work[-1]
    text = (
        f"KE, PE, dissipated energy and their balance against t: E₀ = {_n(balance.initial)} J; "
        f"dissipated {_n(balance.dissipated[-1])} J by t = {_n(balance.t[-1])} s"
    )
    if work:
        text += f"; work done by the force {_n(work)} J"
    residual = float(np.abs(balance.residual).max(initial=0.0))
    return text + f"; balance residual at most {residual:.2g} J."


def phase_portrait(x0: float, v0: float, osc: Oscillator, *, forced: bool) -> str:
    """Caption of the phase portrait.

    Parameters
    ----------
    x0, v0 : float
        Start in m and m/s.
    osc : Oscillator
        The system.
    forced : bool
        Whether a harmonic force drives it.

    Returns
    -------
    str
        The start and what the trajectory does.
    """
    start = f"v against x from (x₀, v₀) = ({_n(x0)} m, {_n(v0)} m/s)"
    if forced and osc.c > 0.0:
        shape = "winding onto the steady ellipse"
    elif forced:
        shape = "never settling: without damping the free part does not die out"
    elif x0 == 0.0 and v0 == 0.0:
        shape = "a point at the origin: the mass stays at rest"
    elif osc.c > 0.0:
        shape = "spiralling to the origin" if osc.zeta < 1.0 else "falling to the origin"
    else:
        amplitude = math.hypot(x0, v0 / osc.omega_n)
        shape = (
            f"a closed ellipse, ±{_n(amplitude)} m by ±{_n(osc.omega_n * amplitude)} m/s "
            "(constant energy)"
        )
    return f"{start}, {shape}."


def animation(animation: mechanism.Animation, omega_n: float | None) -> str:
    """Caption of the animated mass-spring-damper.

    Parameters
    ----------
    animation : Animation
        From :func:`sdofweb.app.animate`.
    omega_n : float or None
        Natural frequency in rad/s; None leaves it out (a mystery system's, which the class is
        to measure).

    Returns
    -------
    str
        The range of the motion in m, ωn, the time span and speed, and the energies at the end.
    """
    x, plan, balance = animation.curve.x, animation.playback, animation.balance
    speed = "real time" if plan.speed == 1.0 else f"{_n(plan.speed)}× real time (slow motion)"
    frequency = "" if omega_n is None else f", natural frequency ωn = {_n(omega_n)} rad/s"
    return (
        f"The mass moving between {_n(float(np.min(x)))} m and {_n(float(np.max(x)))} m over "
        f"0 to {_n(plan.end)} s{frequency}, played at {speed}. "
        f"At the end: kinetic {_n(float(balance.kinetic[-1]))} J, potential "
        f"{_n(float(balance.potential[-1]))} J, dissipated {_n(float(balance.dissipated[-1]))} J, "
        f"put in by the force {_n(float(balance.input_work[-1]))} J (E₀ = {_n(balance.initial)} J)."
    )


def animation_notes(animation: mechanism.Animation, duration: float) -> str:
    """What the animation's drawing shows, how it is timed, and how to set x₀ by pointing.

    Parameters
    ----------
    animation : Animation
        From :func:`sdofweb.app.animate`.
    duration : float
        The duration asked for in the sidebar, in s.

    Returns
    -------
    str
        The scale, the arrows' scales, the keyframe step and speed, and whether the window is cut.
    """
    plan, keys = animation.playback, animation.keyframes
    drawing = animation.drawing
    force = float(np.max(np.abs(animation.force), initial=0.0))
    arrows = (
        f"The arrows on the mass are v (longest at |v| = {_n(float(np.max(np.abs(keys.v))))} m/s)"
    )
    arrows += f" and the force P (longest at {_n(force)} N)." if force else "."
    cut = (
        f" Only the first {_n(plan.end)} s of the {_n(duration)} s are animated, to keep "
        f"{mechanism.KEYFRAMES_PER_PERIOD} keyframes per period."
        if plan.end + plan.step <= duration
        else ""
    )
    if drawing.hung and not drawing.deflection_to_scale:
        cut += (
            f" The static deflection Δ = {_n(drawing.deflection)} m is drawn shorter than to "
            "scale (the dashed Δ)."
        )
    return (
        f"Drawn to scale along the motion: the ruler spans ±{_n(drawing.scale)} m about the "
        f"equilibrium; drag the mass and let go to start it there from rest (x₀ on the "
        f"slider's step, v₀ = 0), or click a tick to start there. The stopwatch runs on the "
        f"animation's clock, and the dashed reference line, dragged by its label along the "
        f"motion, reads on the ruler's scale. {arrows} The bars "
        f"are the kinetic and potential energy, the energy the damper has dissipated and the work "
        f"the force has put in, all from the exact solution. Keyframes every {_n(plan.step)} s, "
        f"blended smoothly in between.{cut}"
    )


def hanging(osc: Oscillator, g: float) -> str:
    """The hung mass: its static deflection, and that gravity leaves the frequency alone.

    Parameters
    ----------
    osc : Oscillator
        The system.
    g : float
        Acceleration of gravity in m/s².

    Returns
    -------
    str
        Δ = mg/k with numbers, and ωn = √(g/Δ) = √(k/m).
    """
    deflection = elements.static_deflection(osc.m, osc.k, g)
    omega_n = elements.natural_frequency_from_deflection(deflection, g)
    return (
        f"Hung under gravity, the mass rests Δ = mg/k = {_n(osc.m)} · {_n(g)} / {_n(osc.k)} = "
        f"{_n(deflection)} m below the unstretched spring's end, and x is measured (upward) from "
        f"there. Gravity shifts the equilibrium but not the frequency: the spring's extra pull "
        f"kΔ cancels the weight mg, so m x″ + c x′ + k x = P(t) as before, and "
        f"ωn = √(g/Δ) = √(k/m) = {_n(omega_n)} rad/s."
    )


def hanging_hidden(g: float) -> str:
    """The hung mass of a system whose m or k is hidden: what gravity gives to measure.

    Parameters
    ----------
    g : float
        Acceleration of gravity in m/s².

    Returns
    -------
    str
        That the mass rests Δ = mg/k lower, and how Δ and g give ωn, without their numbers.
    """
    return (
        f"Hung under gravity g = {_n(g)} m/s², the mass rests Δ = mg/k below the unstretched "
        "spring's end (the dashed Δ), and x is measured (upward) from there. Gravity shifts the "
        "equilibrium but not the frequency: measure Δ and the period, and check ωn = √(g/Δ) = "
        "2π/Tn on another world."
    )
