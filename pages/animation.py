"""Animation: the drawn mass-spring-damper moving with x(t), played in the browser, to be handled
and measured: drag the mass, time it, compare two, hang it on another world, find a mystery."""

import streamlit as st

from sdofweb.app import animate, inquiry, parameters, ui
from sdofweb.app.charts import animation as charts_animation
from sdofweb.app.content import captions
from sdofweb.app.ui import apparatus, shell

shell.ensure()

config = ui.current_config()
P0, omega = (config.P0, config.omega) if config.forced else (0.0, 0.0)
ui.page_header("Animation", page="animation", preset=parameters.matching_preset(config))

with st.container(horizontal=True, vertical_alignment="center", gap="small"):
    hung = st.toggle("Hang it from a ceiling, under gravity", key="hung")
    body = (
        st.segmented_control(
            "Gravity of",
            list(inquiry.BODIES),
            default="Earth",
            key="body",
            format_func=lambda name: f"{name} {inquiry.BODIES[name]:g} m/s²",
            label_visibility="collapsed",
        )
        if hung
        else None
    )
    with st.popover("Compare · mystery system"):
        compare = st.toggle("A second system beside it, damping ratio ζ₂:", key="compare")
        zeta2 = st.select_slider(
            "Damping ratio ζ₂ of the second system (–)",
            options=inquiry.COMPARED_ZETAS,
            value=0.5,
            key="zeta2",
            disabled=not compare,
        )
        number = st.selectbox(
            "Mystery system (m or k hidden)",
            [None, *range(1, len(inquiry.MYSTERIES) + 1)],
            format_func=lambda n: "none: the sidebar's system" if n is None else f"mystery {n}",
            key="mystery",
        )
        reveal = st.toggle("Reveal the hidden value", key="reveal", disabled=number is None)
    narrow = apparatus.apparatus(config.x0)

g = inquiry.BODIES[body or "Earth"] if hung else None
mystery = None if number is None else inquiry.mystery(number)
first = config.oscillator if mystery is None else mystery.oscillator
duration = config.duration if mystery is None else parameters.following_duration(first)
systems = [first, inquiry.compared(first, zeta2)] if compare else [first]
if mystery is not None:
    st.info(
        f"**Mystery system {mystery.number}** (not the sidebar's m, k, c): {mystery.given()}. "
        "Time a few periods with the stopwatch and find it."
        + (f" **{mystery.revealed()}**" if reveal else "")
    )
columns = st.columns(len(systems)) if compare else [st.container()]
for index, (osc, column) in enumerate(zip(systems, columns, strict=True)):
    animation = animate(osc, x0=config.x0, v0=config.v0, P0=P0, omega=omega, duration=duration, g=g)
    key = "animation_chart" if index == 0 else f"animation_chart_{index + 1}"
    with column:
        if compare:
            st.markdown(f"**ζ = {osc.zeta:.3g}**")
        ui.chart(
            charts_animation.animation_figure(animation, narrow=narrow and not compare),
            key=key,
            caption=captions.animation(animation, None if mystery else osc.omega_n),
            on_select=ui.clicked_start(key),
        )
if g is not None:
    st.markdown(captions.hanging(first, g) if mystery is None else captions.hanging_hidden(g))
st.caption(captions.animation_notes(animation, duration))
