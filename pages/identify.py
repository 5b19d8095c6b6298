"""Lab: identify ζ, ωd and ωn from a measured free decay, then k and c from a mass."""

import streamlit as st

from sdofweb import identification, measurement
from sdofweb.app import ui
from sdofweb.app.charts import lab as charts_lab
from sdofweb.app.ui import lab as ui_lab
from sdofweb.app.ui import shell

shell.ensure()

st.title("Lab: identify from a free decay")
st.markdown(
    "Record a free decay (displacement, velocity or acceleration). A least-squares fit of "
    r"$A e^{-\sigma t}\cos(\omega_d t - \varphi) + y_{off}$ to every sample gives ζ, $\omega_d$ "
    r"and $\omega_n$ with standard errors; the peaks give the classroom estimate, the logarithmic "
    r"decrement $\delta = \frac{1}{n}\ln(x_0/x_n)$ over n cycles. The same ζ and ωₙ come out of "
    "any of the three quantities. Noise, beats or a forced vibration are refused, not fitted."
)
source = ui_lab.record_source()
if source is None:
    st.stop()
digest = ui_lab.fingerprint(source.data)
layout = ui_lab.attempt(  # what a visitor uploads stays in the session
    lambda: ui.memo(
        "lab_layout",
        digest,
        lambda: measurement.table_layout(source.data),
        across_sessions=False,
    )
)
st.caption(f"Read as: {layout.describe()}.")
options = ui_lab.read_controls(layout, source)
record = ui_lab.attempt(
    lambda: ui.memo(
        "lab_record",
        (digest, tuple(options.items())),
        lambda: measurement.read_record(source.data, **options),
        across_sessions=False,
    )
)
for note in record.notes:
    st.info(f"Note: {note}.", icon=":material/info:")

bounds = (float(record.t[0]), float(record.t[-1]))
ui_lab.reset_on_change("crop", (source.identity, bounds), {"crop": bounds})
crop_column, detrend_column, cycles_column = st.columns([0.5, 0.3, 0.2])
window = crop_column.slider(
    "Time window analysed (s): crop off the release and the noise at the end",
    min_value=bounds[0],
    max_value=bounds[1],
    step=record.dt,
    format="%.4g",
    key="crop",
)
detrend = detrend_column.radio(
    "Peaks measured from",
    identification.DETRENDS,
    format_func={
        "equilibrium": "the fitted equilibrium",
        "none": "zero",
        "mean": "the mean",
        "linear": "a straight line",
    }.get,
    key="detrend",
    horizontal=True,
)
n_cycles = cycles_column.number_input(
    "Cycles n for δ (empty: all)", min_value=1, value=None, step=1, key="n_cycles"
)
result = ui_lab.attempt(
    lambda: ui.memo(
        "lab_identification",
        (digest, tuple(options.items()), window, detrend, n_cycles),
        lambda: identification.identify_free_decay(
            record.t,
            record.y,
            t_start=window[0],
            t_end=window[1],
            detrend=detrend,
            n_cycles=n_cycles,
        ),
        across_sessions=False,
    )
)
fit = result.fit
for remark in result.warnings:
    st.warning(remark, icon=":material/warning:")
caption = (
    f"The record, the window analysed and the fit: ζ = {fit.zeta:.4g}, ωn = {fit.omega_n:.4g} "
    f"rad/s, ωd = {fit.omega_d:.4g} rad/s; residual rms {fit.rms_residual:.3g} {record.unit}."
)
ui.chart(charts_lab.decay_figure(record, result), key="decay_chart", caption=caption)
rows = ["| quantity | from the peaks | least-squares fit ± standard error |", "|---|---|---|"]
rows += [
    f"| {name} | {peaks} | {fitted} |"
    for name, peaks, fitted in charts_lab.identification_rows(result)
]
st.markdown("\n".join(rows))
st.info(result.advice, icon=":material/info:")
st.caption(
    f"{result.t.size} samples at {record.sample_rate:.5g} Hz from {window[0]:.4g} s to "
    f"{window[1]:.4g} s; the standard errors assume white noise (rms residual "
    f"{fit.rms_residual:.3g} {record.unit})."
)

st.subheader("Stiffness k and damping c from a mass")
example = source.example
system = ui_lab.system_from_mass(fit, source)
mass_metric, stiffness_metric, damping_metric = st.columns(3)
mass_metric.metric("mass m", f"{system.m:.5g} kg")
stiffness_metric.metric("stiffness k = m ωₙ²", f"{system.k:.5g} N/m")
damping_metric.metric("damping c = 2ζ√(km)", f"{system.c:.5g} N·s/m")
st.button(
    "Load m, c, k into the sidebar",
    key="load_sidebar",
    on_click=ui.send_to_sidebar,
    kwargs={"m": system.m, "c": system.c, "k": system.k},
)
if example is not None:
    ui_lab.reveal_truth(example, fit, system)
