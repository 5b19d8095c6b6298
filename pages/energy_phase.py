"""Energy and the phase plane: KE, PE, dissipated and input energy, the balance, x against v."""

import streamlit as st

from sdofweb import energy
from sdofweb.app import parameters, regimes, ui
from sdofweb.app.charts import teaching as charts_teaching
from sdofweb.app.content import captions
from sdofweb.app.ui import shell

shell.ensure()

config = ui.current_config()
osc = config.oscillator
P0, omega = (config.P0, config.omega) if config.forced else (0.0, 0.0)
t = config.times()
ui.page_header(
    "Energy and phase plane", page="energy_phase", preset=parameters.matching_preset(config)
)

try:
    balance = energy.energy_balance(osc, t=t, x0=config.x0, v0=config.v0, P0=P0, omega=omega)
except ValueError as problem:
    st.warning(f"The energy balance is not drawn: {problem}. Shorten the duration.")
    st.stop()
chart_column, side_column = st.columns([0.74, 0.26])
with side_column:
    end = f"{t[-1]:.4g} s"
    st.metric("initial energy E₀", f"{balance.initial:.5g} J")
    if P0 and omega:
        st.metric(f"work of the force W = ∫Pv dt by {end}", f"{balance.input_work[-1]:.5g} J")
    st.metric(f"dissipated D = ∫cv²dt by {end}", f"{balance.dissipated[-1]:.5g} J")
    st.metric(f"KE + PE at {end}", f"{balance.mechanical[-1]:.5g} J")
    st.metric("balance residual / largest energy", f"{balance.relative_residual:.1e}")
    st.caption(
        "KE + PE = E₀ + W − D holds exactly: D = ∫cv²dt and W = ∫P v dt are integrated from "
        "the exact velocity (Gauss–Legendre), separately from KE and PE, so the residual shows "
        "rounding only."
    )
with chart_column:
    figure = charts_teaching.energy_figure(balance)
    ui.chart(figure, key="energy_chart", caption=captions.energy_balance(balance))

st.subheader("Phase portrait")
response = energy.motion(osc, t=t, x0=config.x0, v0=config.v0, P0=P0, omega=omega)
ellipse = None
if config.forced and omega > 0.0 and regimes.has_steady_state(osc, omega):
    ellipse = energy.steady_ellipse(osc, P0=P0, omega=omega)
figure = charts_teaching.phase_portrait_figure(response, ellipse=ellipse)
caption = captions.phase_portrait(config.x0, config.v0, osc, forced=config.forced and omega > 0)
ui.chart(figure, key="phase_chart", caption=caption)
ui.csv_download(response)
