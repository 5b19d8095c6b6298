"""Dry friction: the exact free response under Coulomb damping, its stops, linear decay."""

import math

import streamlit as st

from sdofweb import friction
from sdofweb.app import regimes, ui
from sdofweb.app.charts import models as charts_models
from sdofweb.app.ui import shell
from sdofweb.oscillator import Oscillator

shell.ensure()

MOST_HALF_CYCLES = 2000  # beyond this, a very small F on a stiff spring: refuse, it teaches nothing
LISTED_STOPS = 8

config = ui.current_config()
ui.page_header(
    "Dry friction (Coulomb damping)",
    page="dry_friction",
    badges=r"$m\ddot x + c\dot x + kx = -F\,\operatorname{sign}\dot x$",
)
left, middle, right = st.columns(3, vertical_alignment="bottom")
F = left.number_input("kinetic friction F (N)", 0.0, 1e6, 0.2, format="%g", key="fr_F")
F_s = middle.number_input("static friction F_s (N), ≥ F", 0.0, 1e6, 0.2, format="%g", key="fr_Fs")
viscous = right.toggle(f"add the sidebar's viscous c = {config.oscillator.c:.4g} N·s/m", key="fr_c")
osc = Oscillator(m=config.m, c=config.oscillator.c if viscous else 0.0, k=config.k)
x0, v0, k = config.x0, config.v0, config.k
explanation = (  # under the chart, which stands first on one screen
    f"m = {config.m:.4g} kg, k = {k:.4g} N/m, x₀ = {x0:.4g} m and v₀ = {v0:.4g} m/s from the "
    "sidebar. While the mass slides, friction −F sign v shifts the centre of the oscillation to "
    "∓F/k; at each stop (v = 0) it stays put if the spring force k|x| ≤ F_s."
)
reach = math.hypot(x0, v0 / osc.omega_n)  # the amplitude without friction, m
if F > 0.0 and reach * k / (2.0 * F) > MOST_HALF_CYCLES:
    st.warning(
        f"F = {F:g} N is tiny against k x = {k * reach:.4g} N: the mass would stop about "
        f"{reach * k / (2 * F):.3g} times. Raise F, or use the time response page (no friction)."
    )
    st.stop()
try:
    motion = friction.coulomb_free_response(
        osc, friction=F, static_friction=F_s, x0=x0, v0=v0, t=config.times()
    )
except ValueError as error:
    st.warning(f"No response for these values: {error}.")
    st.stop()

dead_band = F_s / k
stops = ", ".join(f"{time:.4g}" for time in motion.stop_times[:LISTED_STOPS])
more = f" … ({motion.stop_times.size} in all)" if motion.stop_times.size > LISTED_STOPS else ""
if motion.rest_time == 0.0:
    rest = f"It never moves: k|x₀| = {k * abs(x0):.4g} N ≤ F_s and v₀ = 0."
elif math.isinf(motion.rest_time):
    rest = (
        f"With ζ = {osc.zeta:.3g} ≥ 1 it creeps towards x = {motion.final_position:.5g} m "
        "without stopping in finite time."
    )
elif regimes.rests_at_equilibrium(motion, reach):
    rest = (
        f"It comes to rest at **x = 0 m** (to rounding) at **t = {motion.rest_time:.5g} s**, "
        f"the centre of the sticking band |x| ≤ F_s/k = {dead_band:.4g} m."
    )
else:
    rest = (
        f"It comes to rest at **x = {motion.final_position:.5g} m** at **t = "
        f"{motion.rest_time:.5g} s**, where k|x| = {k * abs(motion.final_position):.4g} N ≤ F_s"
        f" = {F_s:.4g} N holds it (|x| ≤ F_s/k = {dead_band:.4g} m): not at x = 0."
    )
    if motion.rest_time > config.duration:
        rest += " That is beyond the window drawn: lengthen the duration in the sidebar."
figure = charts_models.friction_figure(motion, dead_band=dead_band)
caption = f"x(t) under friction F = {F:g} N, sticking band |x| ≤ F_s/k = {dead_band:.4g} m. "
caption += f"Stops (v = 0) at t = {stops or 'none'}{more} s. {rest}"
ui.chart(figure, key="friction_chart", caption=caption)
st.caption(explanation)

st.subheader("Amplitude per cycle: dry friction against its equivalent viscous damping")
start, since = (abs(x0), "x₀") if v0 == 0.0 else (None, "the first stop")
if start is None and motion.stop_positions.size:
    start = abs(float(motion.stop_positions[0]))
if not start or k * start <= F_s:
    st.info("The mass does not swing from a stop here: give it a larger x₀ or v₀.")
    st.stop()
loss = 4.0 * F / k
cycles = min(30, math.ceil(start / loss) + 1)
try:
    decay = friction.coulomb_decay_comparison(m=config.m, k=k, friction=F, x0=start, cycles=cycles)
except ValueError as error:
    st.warning(f"No viscous equivalent: {error}.")
    st.stop()
figure = charts_models.decay_figure(decay, loss_per_cycle=loss)
caption = (
    f"Amplitude after n cycles from X₀ = {start:.4g} m: friction takes {loss:.4g} m off each; "
    f"the damper c_eq = {decay.c_equivalent:.4g} N·s/m the same fraction of each."
)
ui.chart(figure, key="decay_chart", caption=caption)
st.markdown(
    f"Released from rest at X₀ = {start:.4g} m ({since}), c = 0, F_s = F. A cycle of amplitude X "
    f"loses 4FX to friction and πcωX² to a damper, so c_eq = 4F/(πωₙX₀) = "
    f"**{decay.c_equivalent:.4g} N·s/m** (ζ_eq = {decay.zeta_equivalent:.3g}) loses as much in "
    f"the first cycle. Friction then takes the same **4F/k = {loss:.4g} m** off every cycle and "
    "stops the mass in a finite time; the damper takes the same fraction e^(−δ) and never does."
)
if viscous:
    st.caption("This comparison leaves the viscous c out: friction alone against its equivalent.")
