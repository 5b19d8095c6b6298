"""Forced vibration: transient, steady, total; beats, resonance build-up, lag, transmissibility."""

import math

import streamlit as st

from sdofweb import energy, phenomena, transmissibility
from sdofweb.app import charts, parameters, regimes, ui
from sdofweb.app.charts import sweep
from sdofweb.app.charts import teaching as charts_teaching
from sdofweb.app.content import captions
from sdofweb.app.ui import shell
from sdofweb.response import Response, forced_response


def _forced_chart(
    config: parameters.Config,
) -> tuple[Response, charts.PlainFigure, tuple[str, ...], float | None]:
    """The motion, its chart, the facts said under it and the beat period (or None)."""
    osc, omega, P0 = config.oscillator, config.omega, config.P0
    t = config.times()
    response = forced_response(osc, P0=P0, omega=omega, t=t, x0=config.x0, v0=config.v0)
    story = regimes.forced_story(osc, omega)
    envelope, events, facts, period = None, [], [], None
    if story == "undamped resonance":
        envelope = (phenomena.resonance_envelope(osc, P0=P0, t=t), "linear growth P₀t/(2mωn)")
        facts.append(
            f"Undamped resonance: no steady state; the amplitude grows at P₀/(2mωn) = "
            f"{P0 / (2 * osc.m * osc.omega_n):.4g} m/s."
        )
    elif story == "beats":
        period = phenomena.beat_period(osc, omega)
        envelope = (phenomena.beat_envelope(osc, P0=P0, omega=omega, t=t), "beat envelope")
        events = [((j + 0.5) * period, "amplitude max") for j in range(int(t[-1] / period + 0.5))]
        facts.append(
            f"Beat period 2π/|ωn − ω| = {period:.4g} s, the time between amplitude maxima."
        )
    elif story == "build-up":
        envelope = (phenomena.resonance_envelope(osc, P0=P0, t=t), "build-up P₀|H|(1 − e^(−σt))")
        t95 = phenomena.buildup_time(osc)
        events = [(t95, "95 %")] if t95 <= t[-1] else []
        facts.append(
            f"Build-up to P₀|H| = {phenomena.steady_resonant_amplitude(osc, P0=P0):.4g} m; "
            f"95 % of it after ln 20/σ = {t95:.4g} s."
        )
    if envelope is not None and (config.x0 or config.v0):
        envelope = None
        facts.append("The envelope drawn assumes a start from rest: set x₀ = v₀ = 0 to see it.")
    swept_times = sweep.sweep_times(t, most=charts_teaching.FORCED_SWEEP_SAMPLES)
    kwargs = {"x0": config.x0, "v0": config.v0, "P0": P0}
    round_steps = ui.memo(  # the same for every ω: the round steps' frequencies are β ωn
        "forced_sweep",
        (osc, config.x0, config.v0, P0, swept_times[-1], swept_times.size),
        lambda: tuple(
            energy.motion(osc, t=swept_times, omega=beta * osc.omega_n, **kwargs)
            for beta in charts_teaching.SWEEP_BETAS
        ),
        across_sessions=True,
    )
    at_step = dict(zip(charts_teaching.SWEEP_BETAS, round_steps, strict=True))
    betas, _ = sweep.steps_with(charts_teaching.SWEEP_BETAS, omega / osc.omega_n)
    swept = [  # and the sidebar's own β, when it is not a round step
        at_step[beta]
        if beta in at_step
        else energy.motion(osc, t=swept_times, omega=beta * osc.omega_n, **kwargs)
        for beta in betas
    ]
    figure = charts_teaching.forced_figure(
        response,
        P0=P0,
        omega=omega,
        envelope=envelope,
        events=events,
        swept=swept,
        betas=betas,
        beta_now=omega / osc.omega_n,
        resonant=story == "undamped resonance",
        damped=osc.c > 0.0,
    )
    return response, figure, tuple(facts), period


def _base_figure(config: parameters.Config) -> charts.PlainFigure:
    """The motion on a base moving with Y = P₀/k sin ωt, and its steady amplitude if any."""
    osc, omega = config.oscillator, config.omega
    Y = config.P0 / osc.k  # m
    moved = transmissibility.base_excitation_response(
        osc, Y=Y, omega=omega, t=config.times(), x0=config.x0, v0=config.v0
    )
    beta = omega / osc.omega_n
    ratio = float(transmissibility.transmissibility(osc.zeta, beta))  # inf at undamped resonance
    steady = ratio * Y if regimes.has_steady_state(osc, omega) else None
    return charts_teaching.base_excitation_figure(moved, Y=Y, omega=omega, steady_amplitude=steady)


shell.ensure()

config = ui.current_config()
osc = config.oscillator
omega, P0 = config.omega, config.P0
ui.page_header(
    "Forced vibration", page="forced_vibration", preset=parameters.matching_preset(config)
)
if not config.forced:  # P₀ or ω set to 0 here (the page opens driven)
    st.info(
        "No force acts: set P₀ > 0 and ω > 0 in the sidebar, pick a preset, or drive this system."
    )
    drive = parameters.drive(config)
    st.button(
        f"Drive it: P₀ = k · {drive['P0'] / osc.k:.3g} m = {drive['P0']:.4g} N at "
        f"ω = {drive['omega']:.4g} rad/s",
        on_click=ui.send_to_sidebar,
        kwargs=drive,
        key="drive",
    )
    st.stop()

response, figure, facts, period = ui.memo(  # all of it follows from config
    "forced_vibration", config, lambda: _forced_chart(config), across_sessions=True
)
caption = captions.forced(osc, P0=P0, omega=omega, beat_period=period)
ui.chart(figure, key="forced_chart", caption=caption)
ui.csv_download(response)
for fact in facts:
    st.markdown(fact)

if regimes.has_steady_state(osc, omega):
    amplitude, lag = energy.steady_amplitude_phase(osc, P0=P0, omega=omega)
    columns = st.columns(3)
    columns[0].metric("steady amplitude X = P₀|H|", f"{amplitude:.4g} m")
    columns[1].metric("phase lag ψ", f"{math.degrees(lag):.4g}°")
    columns[2].metric("time lag ψ/ω", f"{lag / omega:.4g} s")
    lag_figure = charts_teaching.phase_lag_figure(amplitude=amplitude, lag=lag, omega=omega, P0=P0)
    ui.chart(lag_figure, key="lag_chart", caption=captions.phase_lag(amplitude, lag, omega))

st.subheader("Base excitation, force transmitted, rotating unbalance")
st.caption(
    "Top: |X/Y| for a base moving as Y sin ωt, equal to the ratio of the force passed to the base "
    "to P₀. Bottom: a rotating unbalance m₀ at radius e drives with m₀eω²: m X/(m₀ e) = "
    "β²/|1 − β² + 2iζβ| (the motion relative to a moving base has the same curve). Then the "
    "motion itself, from the sidebar's x₀ and v₀, on a base moving with Y = P₀/k (the static "
    "deflection the force gives): the steady x has the amplitude |X/Y| Y read at the dashed β."
)
beta = omega / osc.omega_n
family = ui.memo(  # of ζ and β alone
    "transmissibility_family",
    (osc.zeta, beta),
    lambda: charts_teaching.transmissibility_figure(
        transmissibility.FAMILY_ZETAS,
        zeta_now=osc.zeta,
        beta_now=beta,
        beta_range=(0.05, max(5.0, 1.2 * beta)),
    ),
    across_sessions=True,
)
caption = captions.transmissibility_family(transmissibility.FAMILY_ZETAS, osc, omega)
ui.chart(family, key="transmissibility_chart", caption=caption)

Y = P0 / osc.k  # m
ui.chart(
    ui.memo("base_excitation", config, lambda: _base_figure(config), across_sessions=True),
    key="base_chart",
    caption=captions.base_excitation(osc, Y=Y, omega=omega, x0=config.x0, v0=config.v0),
)
