"""Time response: x, v and a against t, the regime, the derived quantities and the solution."""

import dataclasses

import streamlit as st

from sdofweb.app import charts, derived, parameters, regimes, ui
from sdofweb.app.content import captions, latex
from sdofweb.app.ui import shell
from sdofweb.frequency import undamped_resonance

shell.ensure()

config = ui.current_config()
osc = config.oscillator
preset = parameters.matching_preset(config)
response = config.response()
resonant = config.forced and undamped_resonance(osc, config.omega)

ui.page_header(
    "Time response",
    page="time_response",
    preset=preset,
    badges=ui.regime_badges(osc.regime, forced=config.forced, resonant=resonant),
    start_here=True,
)
envelope = regimes.free_envelope(config)
comparison_c = preset.comparison_c if preset else ()
others = [dataclasses.replace(config, c=c, duration_follows=False) for c in comparison_c]
comparisons = [
    (f"x, c = {other.c:g} N·s/m ({other.oscillator.regime})", other.response()) for other in others
]
name = f"x, c = {osc.c:.4g} N·s/m ({osc.regime})" if comparisons else "displacement x"
chart_column, side_column = st.columns([0.7, 0.3])
with chart_column:
    figure = ui.shared_figure(  # all of it follows from config
        "time_response",
        config,
        lambda: charts.time_response_figure(
            response,
            envelope=envelope,
            parts=config.parts,
            resonant=resonant,
            damped=osc.c > 0.0,
            comparisons=comparisons,
            name=name,
        ),
    )
    caption = captions.time_response(config, [other.c for other in others])
    ui.chart(figure, key="time_chart", caption=caption)
    if config.parts and not config.forced:
        st.caption(captions.no_force_parts(osc))
    if config.samples_per_period() < 10:
        st.warning(
            "More periods than the chart can draw faithfully: shorten the duration to see the "
            "wave form."
        )
    ui.csv_download(response)
with side_column:  # after the chart, which the browser then draws first
    equations = ui.equations_markdown(latex.equation_of_motion(config), *latex.solution(config))
    ui.derived_table(derived.derived_quantities(config), above=equations)
