"""Animation: the drawn mass-spring-damper moving with x(t), played in the browser."""

import streamlit as st

from sdofweb import elements
from sdofweb.app import mechanism, parameters, ui
from sdofweb.app.charts import animation as charts_animation
from sdofweb.app.content import captions
from sdofweb.app.ui import shell

shell.ensure()

config = ui.current_config()
osc = config.oscillator
P0, omega = (config.P0, config.omega) if config.forced else (0.0, 0.0)
ui.page_header("Animation", page="animation", preset=parameters.matching_preset(config))

hung = st.toggle(
    f"Hang it from a ceiling, under gravity g = {elements.STANDARD_GRAVITY:g} m/s²", key="hung"
)
g = elements.STANDARD_GRAVITY if hung else None
animation = mechanism.animate(
    osc, x0=config.x0, v0=config.v0, P0=P0, omega=omega, duration=config.duration, g=g
)
ui.chart(
    charts_animation.animation_figure(animation),
    key="animation_chart",
    caption=captions.animation(animation, osc.omega_n),
    on_select=ui.clicked_start("animation_chart"),
)
if g is not None:
    st.markdown(captions.hanging(osc, g))
st.caption(captions.animation_notes(animation, config.duration))
