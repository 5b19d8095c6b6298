"""Frequency response: amplification k|H| and phase lag ψ against β, with the paper's family."""

import streamlit as st

from sdofweb.app import charts, parameters, ui
from sdofweb.app.content import captions
from sdofweb.app.ui import shell
from sdofweb.frequency import amplification_peak

shell.ensure()

config = ui.current_config()
osc = config.oscillator

ui.page_header(
    "Frequency response", page="frequency_response", preset=parameters.matching_preset(config)
)
ui.chart(
    ui.memo(
        "frequency_response",
        (osc, config.omega),
        lambda: charts.frequency_response_figure(
            osc, config.omega, swept=True, height=charts.FREQUENCY_HEIGHT
        ),
        across_sessions=True,
    ),
    key="frequency_chart",
    caption=captions.frequency_response(osc, config.omega, charts.FRF_FAMILY_ZETAS),
)
st.markdown(
    r"Steady response to $P_0\sin(\omega t)$: $x_p = \frac{P_0}{k}\,k|H|\,\sin(\omega t - \psi)$"
    r" with $k|H| = 1/\sqrt{(1-\beta^2)^2 + (2\zeta\beta)^2}$ and $\beta = \omega/\omega_n$."
)
ui.forcing_summary(config, amplification_peak(osc))
