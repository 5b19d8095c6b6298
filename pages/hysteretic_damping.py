"""Hysteretic damping: complex stiffness k(1 + iη) beside viscous damping, c_eq and the loop."""

import math

import numpy as np
import streamlit as st

from sdofweb import hysteretic
from sdofweb.app import ui
from sdofweb.app.charts import models as charts_models
from sdofweb.app.ui import shell
from sdofweb.frequency import frequency_response
from sdofweb.oscillator import Oscillator

shell.ensure()

MATCHES = ("same peak: c = ηk/ωₙ, so ζ = η/2", "the sidebar's viscous damping")

config = ui.current_config()
m, k, omega, sidebar = config.m, config.k, config.omega, config.oscillator
ui.page_header(
    "Hysteretic (structural) damping",
    page="hysteretic_damping",
    badges=r"$m\ddot x + k(1 + i\eta)\,x = P_0 e^{i\omega t}$",
)
left, right = st.columns([0.35, 0.65], vertical_alignment="bottom")
eta = left.number_input("loss factor η (–)", 0.0, 10.0, 0.5, step=0.01, format="%g", key="hy_eta")
match = right.radio("Viscous damping drawn beside it", MATCHES, horizontal=True, key="hy_match")
try:
    omega_n = Oscillator(m=m, c=0.0, k=k).omega_n
    c = float(hysteretic.hysteretic_equivalent_damping(k=k, eta=eta, omega=omega_n))
    viscous = Oscillator(m=m, c=c, k=k) if match == MATCHES[0] else sidebar
    grid = np.linspace(0.0, max(3.0 * omega_n, 1.2 * omega), 800)
    grid = np.unique(np.concatenate((grid, [omega_n, omega])))
    structural = hysteretic.hysteretic_receptance(m=m, k=k, eta=eta, omega=grid)
except ValueError as error:
    st.warning(f"No frequency response for these values: {error}.")
    st.stop()
explanation = (  # under the chart, which stands first on one screen
    "Same height at resonance: this damper loses as much per cycle at ω = ωₙ as the "
    "hysteretic element, so "
    "both give k|H| = 1/η there (the viscous maximum, 1/(η√(1 − η²/4)), is a little higher and "
    "a little lower in ω). Away from resonance they part: a damper's loss per cycle πcωX² grows "
    "with ω, the hysteretic πηkX² does not, so the hysteretic lag tends to atan η, not 0, as "
    f"ω → 0. The sidebar's damping: ζ = {sidebar.zeta:.3g} as set there (η = 2ζ = "
    f"{2 * sidebar.zeta:.3g} would match it at resonance)."
)
label = f"viscous c = {viscous.c:.3g} N·s/m (ζ = {viscous.zeta:.3g})"
figure = charts_models.hysteretic_frequency_figure(
    grid,
    k=k,
    hysteretic=structural,
    viscous=frequency_response(viscous, grid),
    viscous_label=label,
    omega_now=omega if omega > 0.0 else None,
    omega_n=omega_n,
)
resonant = f"{1 / eta:.4g}" if eta else "unbounded"
caption = (
    f"k|H| and ψ against ω for hysteretic η = {eta:g} and {label}; at ωn = {omega_n:.4g} rad/s "
    f"the hysteretic k|H| = 1/η = {resonant}, its lag 90°."
)
ui.chart(figure, key="hysteretic_chart", caption=caption)
st.caption(explanation)

st.subheader("At the forcing frequency")
if omega == 0.0:
    st.info("Set a forcing frequency ω > 0 in the sidebar to see c_eq and the hysteresis loop.")
    st.stop()
P0 = config.P0 if config.P0 > 0.0 else 1.0
at_omega = complex(hysteretic.hysteretic_receptance(m=m, k=k, eta=eta, omega=omega))
c_eq = float(hysteretic.hysteretic_equivalent_damping(k=k, eta=eta, omega=omega))
columns = st.columns(4)
columns[0].metric("c_eq = ηk/ω", f"{c_eq:.4g} N·s/m")
columns[1].metric("ζ_eq = c_eq/c_c", f"{c_eq / sidebar.c_critical:.4g}")
columns[2].metric("amplitude X = P₀|H|", f"{P0 * abs(at_omega):.4g} m")
columns[3].metric("phase lag ψ", f"{math.degrees(-np.angle(at_omega)):.4g}°")
try:
    loops = [
        (
            f"hysteretic, η = {eta:g}",
            hysteretic.damping_loop(k=k, amplitude=P0 * abs(at_omega), omega=omega, eta=eta),
        ),
        (
            label,
            hysteretic.damping_loop(
                k=k,
                amplitude=P0 * abs(complex(frequency_response(viscous, omega))),
                omega=omega,
                c=viscous.c,
            ),
        ),
    ]
except ValueError as error:
    st.warning(f"No steady state at this frequency: {error}.")
    st.stop()
structural_loop, viscous_loop = loops[0][1], loops[1][1]
caption = (
    f"Element force against x over one steady cycle, X = {P0 * abs(at_omega):.4g} m: loop areas "
    f"{structural_loop.energy_per_cycle:.4g} J hysteretic, {viscous_loop.energy_per_cycle:.4g} J "
    "viscous."
)
ui.chart(charts_models.loops_figure(loops), key="loop_chart", caption=caption)
force_note = "" if config.P0 > 0.0 else " (P₀ = 0 in the sidebar, so drawn for P₀ = 1 N)"
st.markdown(
    f"Steady motion under P₀ sin ωt{force_note}, ω = {omega:.4g} rad/s. Each loop's area is the "
    f"energy lost per cycle: hysteretic πηkX² = π × {eta:g} × {k:.4g} × "
    f"{P0 * abs(at_omega):.4g}² = **{structural_loop.energy_per_cycle:.4g} J** (at a given X "
    "the same at every ω); "
    f"viscous πcωX² = **{viscous_loop.energy_per_cycle:.4g} J**. A damper c_eq = "
    f"{c_eq:.4g} N·s/m would give the hysteretic loop exactly, at this ω only."
)
