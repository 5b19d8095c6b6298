"""Beams: natural frequencies, mode shapes, the tip-mass study and a beam's frequency response."""

import dataclasses

import numpy as np
import streamlit as st

from sdofweb import beams, elements
from sdofweb.app import ui
from sdofweb.app.charts import lab as charts_lab
from sdofweb.app.ui import lab as ui_lab
from sdofweb.app.ui import shell
from sdofweb.frequency import frequency_response
from sdofweb.oscillator import Oscillator

shell.ensure()

config = ui.current_config()


def sdof_valid_from(tolerance: float, *, massless_beam: bool = False) -> float:
    return ui.memo(  # parameters only (nothing a visitor uploads): shared between sessions
        "sdof_valid_from",
        (tolerance, massless_beam),
        lambda: beams.sdof_valid_from(tolerance, massless_beam=massless_beam),
        across_sessions=True,
    )


st.title("Beams: natural frequencies and mode shapes")
# The beam's entries fill a row of their own; folded, they leave the animation on the first
# screen (1280×720) beside the text, the modes and their table.
with st.expander("The beam: its ends, material, section and length"):
    beam = ui_lab.beam_entries()
ends, length = beam.ends, beam.length

table_column, animation_column = st.columns([0.4, 0.6])
with table_column:
    st.markdown(
        "A uniform Euler–Bernoulli beam vibrates in modes φ_r(x) at "
        "ω_r = (β_r L)² √(EI/(ρA L⁴)), β_r L the roots of its frequency equation. Each mode is "
        "an oscillator of its own; one mass on one spring is the first of them."
    )
    count = st.slider("Modes shown", 1, 8, 5, key="beam_modes")
    mode = st.radio("Animate mode", range(1, count + 1), horizontal=True, key="beam_animate")
shapes = beams.mode_shapes(beam, np.linspace(0.0, length, 201), count)
table_column.markdown(ui_lab.mode_table(shapes))
if ends == "free-free":
    table_column.caption(
        "Free-free beams also move as rigid bodies (two modes at 0 Hz), not listed."
    )
with animation_column:
    ui.chart(
        charts_lab.mode_animation_figure(shapes, mode, ends),
        key="beam_animation",
        caption=f"Mode {mode} of the {ends} beam, L = {length:g} m, vibrating at f = "
        f"{shapes.omega[mode - 1] / (2 * np.pi):.4g} Hz.",
    )
frequencies = ", ".join(f"{omega / (2 * np.pi):.4g}" for omega in shapes.omega)
caption = f"Mode shapes φ_r along x (m) of the first {count} modes: f = {frequencies} Hz."
ui.chart(charts_lab.mode_shapes_figure(shapes, ends), key="beam_shapes", caption=caption)

st.subheader("Cantilever with a tip mass M: the beam as one spring and one mass")
cantilever = dataclasses.replace(beam, ends="clamped-free")
if ends != "clamped-free":
    st.caption("This study uses the same beam clamped at x = 0 and free at x = L.")
tip, tolerance = ui_lab.tip_mass_entries()
study = ui.memo(
    "tip_mass_study",
    cantilever,
    lambda: beams.tip_mass_study(cantilever, np.geomspace(1e-3, 1e3, 121) * cantilever.mass),
    across_sessions=True,
)
now = beams.tip_mass_study(cantilever, tip)
k = elements.cantilever_stiffness(cantilever.EI, 1.0, length)
m_eff = elements.effective_mass(tip, cantilever.mass, "cantilever")
exact_metric, sdof_metric, error_metric = st.columns(3)
exact_metric.metric("f₁ exact", f"{now.omega_exact[0] / (2 * np.pi):.6g} Hz")
sdof_metric.metric("f₁ one-DOF, √(k/m_eff)/2π", f"{now.omega_sdof[0] / (2 * np.pi):.6g} Hz")
error_metric.metric("error of the one-DOF f₁", f"{100 * now.relative_error[0]:+.4f} %")
figure = charts_lab.tip_mass_figure(
    study,
    tolerance=tolerance,
    valid_from=sdof_valid_from(tolerance),
    massless_valid_from=sdof_valid_from(tolerance, massless_beam=True),
    current_ratio=float(now.mass_ratio[0]),
)
caption = (
    f"f₁ exact and one-DOF, and the one-DOF error, against M/m_beam (m_beam = "
    f"{cantilever.mass:.4g} kg): at M = {tip:g} kg the error is {100 * now.relative_error[0]:+.4g} "
    f"%; below {100 * tolerance:g} % from M/m_beam = {sdof_valid_from(tolerance):.4g}."
)
ui.chart(figure, key="tip_mass_chart", caption=caption)
st.button(
    f"Load k = 3EI/L³ = {k:.5g} N/m and m_eff = {m_eff:.5g} kg into the sidebar",
    key="beam_to_sidebar",
    on_click=ui.send_to_sidebar,
    kwargs={"m": m_eff, "k": k},
)

st.subheader("The beam's frequency response at a point")
st.markdown(
    "The paper's conclusion: *at resonance the amplitude of the beam is largest and failure "
    "follows*. A beam has a resonance at every ω_r, not only the one a one-DOF model knows."
)
x_in, x_out, zeta = ui_lab.receptance_entries(ends)
natural = beams.natural_frequencies(beam, 30)
low = min(natural[0] / 10.0, config.omega / 2.0) if config.omega > 0 else natural[0] / 10.0
high = max(1.3 * natural[count - 1], 2.0 * config.omega)
natural = natural[natural <= high]
omega = charts_lab.resonance_grid(natural, zeta, low, high)
x_out_m, x_in_m = x_out * length, x_in * length  # m along the beam
response = ui.memo(  # the grid follows from the beam, its modes, ζ, and the sidebar's ω
    "beam_receptance",
    (beam, count, config.omega, x_out_m, x_in_m, zeta),
    lambda: beams.receptance(beam, omega, x_out=x_out_m, x_in=x_in_m, zeta=zeta),
    across_sessions=True,
)
at_omega = beams.receptance(beam, config.omega, x_out=x_out_m, x_in=x_in_m, zeta=zeta)
forcing = (config.omega, complex(at_omega))
sdof = None
if ends == "clamped-free" and x_in == x_out == 1.0:
    single = Oscillator.from_zeta(m=elements.effective_mass(0.0, beam.mass), k=k, zeta=zeta)
    sdof = frequency_response(single, omega)
label = f"beam: modal sum of 30 modes, ζ = {zeta:g}"
nearest = int(np.argmin(np.abs(natural / config.omega - 1.0))) if config.omega > 0 else 0
ui.chart(
    charts_lab.beam_receptance_figure(
        omega, response, natural=natural, forcing=forcing, label=label, sdof=sdof
    ),
    key="beam_receptance_chart",
    caption=f"Receptance |α| against ω with a resonance at each ω_r. Sidebar forcing ω = "
    f"{config.omega:.4g} rad/s: |α| = {abs(forcing[1]):.4g} m/N; the nearest resonance is mode "
    f"{nearest + 1} at ω = {natural[nearest]:.5g} rad/s.",
)
