"""Damping regimes: three dampings side by side, the s-plane, δ from the peaks, a challenge."""

import dataclasses

import streamlit as st

from sdofweb import energy, phenomena
from sdofweb.app import parameters, ui
from sdofweb.app.charts import sweep
from sdofweb.app.charts import teaching as charts_teaching
from sdofweb.app.content import captions
from sdofweb.app.ui import shell

shell.ensure()

config = ui.current_config()
osc = config.oscillator
preset = parameters.matching_preset(config)
t = dataclasses.replace(config, P0=0.0).times()  # free vibration: ω leaves the window alone

ui.page_header(
    "Damping regimes",
    page="damping_regimes",
    preset=preset,
    badges=ui.regime_badges(osc.regime, forced=False),
)

others = [c / osc.c_critical for c in preset.comparison_c] if preset else []
zetas = sorted({osc.zeta, *(others or phenomena.REGIME_ZETAS)})
regimes_column, plane_column = st.columns(2)
with regimes_column:
    st.subheader("This system among the three regimes")
    if config.x0 == 0.0 and config.v0 == 0.0:
        st.info("With x₀ = v₀ = 0 the mass stays at rest: set an initial condition.")
    curves = phenomena.damping_regimes(
        config.m, config.k, x0=config.x0, v0=config.v0, t=t, zetas=zetas
    )
    swept = phenomena.damping_regimes(
        config.m,
        config.k,
        x0=config.x0,
        v0=config.v0,
        t=sweep.sweep_times(t),
        zetas=sweep.steps_with(charts_teaching.REGIME_SWEEP_ZETAS, osc.zeta)[0],
    )
    figure = charts_teaching.regimes_figure(curves, swept=swept, zeta_now=osc.zeta)
    ui.chart(figure, key="regimes_chart", caption=captions.damping_regimes(curves))
with plane_column:
    st.subheader("Roots of m s² + c s + k = 0")
    locus = phenomena.root_locus(osc)
    figure = charts_teaching.root_locus_figure(locus, osc)
    ui.chart(figure, key="locus_chart", caption=captions.roots(osc))

st.subheader("Logarithmic decrement read off the peaks")
if osc.regime == "underdamped" and (config.x0 or config.v0):
    reading = phenomena.log_decrement_reading(osc, t=t, x0=config.x0, v0=config.v0)
    free = energy.motion(osc, t=t, x0=config.x0, v0=config.v0)
    figure = charts_teaching.decrement_figure(free, reading)
    ui.chart(figure, key="decrement_chart", caption=captions.decrement(reading))
    measured, exact = st.columns(2)
    if reading.measured.size:
        measured.metric("δ measured, ln(x₁/x₂)", f"{reading.measured[0]:.6g}")
    else:
        measured.info("Fewer than two peaks in the window: lengthen the duration.")
    exact.metric("δ exact, 2πζ/√(1 − ζ²)", f"{reading.exact:.6g}")
else:
    st.caption("No oscillation to read: δ is defined for underdamped systems (0 < ζ < 1).")

st.subheader("Challenge: set c so the mass returns fastest without overshoot")
if config.x0 == 0.0 and config.v0 == 0.0:
    st.info("Give the mass an initial displacement x₀ first.")
else:
    score = phenomena.score_return(osc, x0=config.x0, v0=config.v0)
    (st.success if score.on_target else st.warning)(score.feedback)
    st.caption(
        "Settling time: the last time |x| exceeds 2 % of the largest excursion |x| reached "
        "(|x₀| when v₀ = 0); overshoot: the mass passes equilibrium to the other side."
    )
