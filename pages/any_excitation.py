"""Any excitation: pulses, ramps, periodic and random forcing, and the exact sampled response."""

import numpy as np
import streamlit as st

from sdofweb import excitation as ex
from sdofweb.app import ui
from sdofweb.app.charts import models as charts_models
from sdofweb.app.ui import models as ui_models
from sdofweb.app.ui import shell
from sdofweb.excitation import FourierSeries
from sdofweb.oscillator import Oscillator

shell.ensure()

KINDS = (
    *("step", "impulse", "rectangular pulse", "ramp", "square wave", "sawtooth", "harmonic"),
    "random",
)
RANDOM_SAMPLES = 2**14  # record length; 2.5 samples per cycle of the band edge, ≥ 20 per period
SERIES = {"square wave": ex.square_wave_series, "sawtooth": ex.sawtooth_series}
LABELS = {"impulse": "impulse I (N·s)", "ramp": "slope (N/s)"}
WAVES = {"square wave": ex.square_wave, "sawtooth": ex.sawtooth_wave}


def number(column, label: str, value: float, key: str, low: float = -1e6) -> float:
    return column.number_input(label, low, 1e6, value, format="%g", key=key)


@st.cache_data(max_entries=16, show_spinner=False)
def random_record(m: float, c: float, k: float, rms: float, band: float, seed: int):
    osc = Oscillator(m=m, c=c, k=k)
    t = np.arange(RANDOM_SAMPLES) / (2.5 * max(band, 8.0) * osc.f_n)
    forcing = ex.random_force(t, rms=rms, bandwidth=band * osc.f_n, seed=seed)
    response = ex.excitation_response(osc, forcing)
    return forcing, response, ex.random_response_spectra(osc, forcing, response)


config = ui.current_config()
osc = config.oscillator
ui.page_header("Any excitation", page="any_excitation", badges=r"$m\ddot x + c\dot x + kx = f(t)$")
choice, left, middle, right, last = st.columns(5, vertical_alignment="bottom")
kind = choice.selectbox("Forcing", KINDS, key="ex_kind")
series = steady = spectra = None
try:
    if kind == "random":
        rms = number(left, "RMS force (N)", 1.0, "ex_rms", 0.0)
        band = middle.number_input("band edge f_max/fₙ (–)", 0.01, 100.0, 4.0, key="ex_band")
        seed = int(right.number_input("seed", 0, 2**31, 0, key="ex_seed"))
        forcing, response, spectra = random_record(osc.m, osc.c, osc.k, rms, band, seed)
    else:
        t = config.times()
        amplitude = number(left, LABELS.get(kind, "F₀ (N)"), 1.0, "ex_F")
        start = 1.0 if kind in ("step", "impulse", "rectangular pulse", "ramp") else 0.0
        if start:
            start = number(middle, "starts at t₀ (s)", 1.0, "ex_start", 0.0)
        if kind == "step":
            forcing = ex.step_force(t, amplitude=amplitude, start=start)
        elif kind == "impulse":
            forcing = ex.impulse_force(t, area=amplitude, time=start)
        elif kind == "rectangular pulse":
            width = number(right, "lasting (s)", 2.0, "ex_width", 0.0)
            forcing = ex.rectangular_pulse(t, amplitude=amplitude, start=start, duration=width)
        elif kind == "ramp":
            rise = number(right, "rising for (s)", 4.0, "ex_rise", 0.0)
            forcing = ex.ramp_force(t, slope=amplitude, start=start, duration=rise)
        elif kind == "harmonic":
            forcing = ex.harmonic_force(t, amplitude=amplitude, omega=config.omega)
            if config.omega <= 0.0:
                raise ValueError("a harmonic force needs a frequency ω > 0 (set it in the sidebar)")
            one = np.ones(1)
            series = FourierSeries(config.omega, one.astype(int), 0.0, 0 * one, amplitude * one)
        else:
            period = number(middle, "period T (s)", 9.0, "ex_period", 0.0)
            count = int(right.number_input("harmonics (–)", 1, 500, 15, key="ex_harmonics"))
            forcing = WAVES[kind](t, amplitude=amplitude, period=period)
            series = SERIES[kind](amplitude=amplitude, period=period, harmonics=count)
        from_rest = last.toggle("start from rest", value=True, key="ex_rest")
        x0, v0 = (0.0, 0.0) if from_rest else (config.x0, config.v0)
        response = ex.excitation_response(osc, forcing, x0=x0, v0=v0)
        if series is not None:
            steady = ex.periodic_steady_response(osc, series, t)
except ValueError as error:
    st.warning(f"No response for these values: {error}.")
    st.stop()

figure = charts_models.excitation_figure(forcing, response, steady=steady)
step, peak = forcing.step, int(np.argmax(np.abs(response.x)))
if kind == "impulse":
    scale = f"the impulse is a velocity jump I/m = {amplitude / osc.m:.4g} m/s"
elif spectra is None:
    scale = f"the static deflection max|f|/k = {np.max(np.abs(forcing.after)) / osc.k:.4g} m"
else:
    scale = f"RMS force {forcing.rms:g} N, RMS x {spectra.rms:.4g} m"
ui.chart(
    figure,
    key="excitation_chart",
    caption=f"The force f(t) and the exact x(t), for a force linear between samples Δt = "
    f"{step:.3g} s apart (a jump between two samples is spread over that interval). Largest "
    f"|x| = {abs(response.x[peak]):.4g} m at t = {response.t[peak]:.4g} s; {scale}.",
)
if steady is not None:
    ui_models.show_harmonics(steady, kind, osc)
if spectra is not None:
    ui_models.show_spectra(spectra, forcing, osc)
