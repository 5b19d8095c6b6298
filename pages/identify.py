"""Lab: identify ζ, ωd and ωn from a measured free decay, then k and c from a mass or κ and c
from a moment of inertia, when the record's unit says which."""

import dataclasses
from typing import cast

import streamlit as st

from sdofweb import identification, lab, readers
from sdofweb.app import ui
from sdofweb.app.charts import lab as charts_lab
from sdofweb.app.content import lab as content_lab
from sdofweb.app.ui import lab as ui_lab
from sdofweb.app.ui import shell

shell.ensure()

#: The record's chart in px: beside the controls, below the title, within 720 px.
DECAY_CHART_HEIGHT = 470

st.title("Lab: identify from a free decay")
# The controls on the left and the record's chart on the right: the chart stands on the first
# screen of a projector (1280×720), whatever the controls above it would take.
controls, drawing = st.columns([0.38, 0.62], gap="medium")
with controls:
    # Folded, like the file's reading below: the record's chart stands on the first screen.
    st.expander(
        "The method: a least-squares fit, and δ from the peaks", icon=":material/help:"
    ).markdown(
        "Record a free decay (a displacement, velocity or acceleration, an angle or angular "
        "rate, a voltage or counts). A least-squares fit of "
        r"$A e^{-\sigma t}\cos(\omega_d t - \varphi) + y_{off}$ to every sample gives ζ, "
        r"$\omega_d$ and $\omega_n$ with standard errors; the peaks give the classroom estimate, "
        r"the logarithmic decrement $\delta = \frac{1}{n}\ln(x_0/x_n)$ over n cycles. The same ζ "
        "and ωₙ come out of any of the three quantities. The file is read as your app exports it "
        "(phyphox, PASCO, Vernier, CASSY, LabVIEW, Tracker, Arduino, MATLAB, WAV, Excel); the "
        "column with the strongest free decay and the window from the release to where the "
        "motion ends are proposed, and you can change both. Noise and a forced vibration are "
        "refused; beats and aliasing are flagged; a record of several modes is fitted one mode "
        "at a time."
    )
    source = ui_lab.record_source() or st.stop()  # nothing chosen yet: nothing more to show
    digest = ui_lab.fingerprint(source.data)
    dataset = ui_lab.attempt(  # what a visitor uploads stays in the session
        lambda: ui.memo(
            "lab_dataset",
            digest,
            lambda: readers.read_dataset(source.data, file_name=source.name),
            across_sessions=False,
        )
    )
    count = len(dataset.channels)
    st.caption(f"Read as {dataset.format}: {count} measured column{'s' if count > 1 else ''}.")
    for note in dataset.notes:
        st.info(f"Note: {ui_lab.markdown_text(note)}.", icon=":material/info:")
    proposal = ui_lab.attempt(
        lambda: ui.memo(
            "lab_proposal",
            (digest, source.identity),
            lambda: ui_lab.proposed_channel(dataset, source),
            across_sessions=False,
        )
    )
    column = ui_lab.column_choice(dataset, source, proposal)
    unit = ui_lab.unit_choice(dataset.channels[column], source)
    record = ui_lab.attempt(
        lambda: ui.memo(
            "lab_record",
            (digest, column, unit),
            lambda: lab.channel_record(dataclasses.replace(dataset.channels[column], unit=unit)),
            across_sessions=False,
        )
    )
    for note in record.notes:
        st.info(f"Note: {note}.", icon=":material/info:")
    lines = ui_lab.attempt(
        lambda: ui.memo(
            "lab_lines",
            (digest, column, unit),
            lambda: lab.spectral_lines(record.t, record.y),
            across_sessions=False,
        )
    )
    mode = ui_lab.mode_choice(lines, (source.identity, column))
    segment = ui_lab.attempt(
        lambda: ui.memo(
            "lab_segment",
            (digest, column, unit, mode),
            lambda: (
                lab.identify_record(record, mode=mode).segment
                if mode is not None
                else lab.free_decay_segment(record.t, record.y)
            ),
            across_sessions=False,
        )
    )
    proposed = (segment.t_start, segment.t_end)
    # Back to the proposed window when the record changes (another file, column or mode, or
    # pasted text of another time span); editing values in pasted text keeps a moved window.
    span = (float(record.t[0]), float(record.t[-1]))
    ui_lab.reset_on_change("crop", (source.identity, column, mode, span), {"crop": proposed})
    # A range slider: its value, the (start, end) pair set in the session above.
    window = cast(
        tuple[float, float],
        st.slider(
            "Time window analysed (s): proposed from the release to where the motion ends; move it",
            min_value=float(record.t[0]),
            max_value=float(record.t[-1]),
            step=record.dt,
            format="%.4g",
            key="crop",
        ),
    )
    st.caption(f"Proposed window: {segment.reason}")
    detrend_column, cycles_column = st.columns([0.6, 0.4])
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
    # The proposed window is passed as "none given", so the record's own checks (energy going back
    # and forth between axes) apply to it; a window moved by hand is fitted as it is.
    asked = (None, None) if tuple(window) == proposed else tuple(window)
    found = ui_lab.attempt(
        lambda: ui.memo(
            "lab_identification",
            (digest, column, unit, mode, asked, detrend, n_cycles),
            lambda: lab.identify_record(
                record,
                t_start=asked[0],
                t_end=asked[1],
                detrend=detrend,
                n_cycles=n_cycles,
                mode=mode,
            ),
            across_sessions=False,
        )
    )
    result = found.identification
    for note in content_lab.processing_notes(found.choices):
        st.info(note, icon=":material/info:")
    for remark in (*found.warnings, *result.warnings):
        st.warning(remark, icon=":material/warning:")
fit = result.fit
caption = (
    f"The record, the window analysed and the fit: ζ = {fit.zeta:.4g}, ωn = {fit.omega_n:.4g} "
    f"rad/s, ωd = {fit.omega_d:.4g} rad/s; residual rms {fit.rms_residual:.3g} {record.unit}."
)
with drawing:
    ui.chart(
        charts_lab.decay_figure(record, result, height=DECAY_CHART_HEIGHT),
        key="decay_chart",
        caption=caption,
    )
st.markdown(content_lab.identification_table(result))
st.info(result.advice, icon=":material/info:")
st.caption(
    f"{result.t.size} samples at {record.sample_rate:.5g} Hz from {result.t[0]:.4g} s to "
    f"{result.t[-1]:.4g} s; the standard errors assume white noise (rms residual "
    f"{fit.rms_residual:.3g} {record.unit})."
)
if found.damping is not None:
    st.subheader("Viscous damping or dry friction?")
    ui.chart(
        charts_lab.damping_figure(found.damping, fit.zeta, record.unit),
        key="damping_chart",
        caption=content_lab.damping_verdict(
            found.damping, record.unit, found.identified, fit.omega_n
        ),
    )

ui_lab.stiffness_and_damping(fit, source, found.identified)
