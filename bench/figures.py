"""What the charts' Figure construction costs: the app's plain figures against Plotly's objects.

Run: ``python bench/figures.py`` (about a minute). For the main chart of each page, with its
page's default system or preset, prints the median time in ms of

- ``build``: the chart builder's call, ending in :func:`sdofweb.app.charts._base.figure`;
- ``served``: that, then what ``st.plotly_chart`` does with the figure on every rerun
  (``to_dict()`` and ``plotly.io.to_json(..., validate=False)``);

for four ways of making the figure from the builder's plain dicts:

- ``plain``: :class:`sdofweb.app.charts._base.PlainFigure`, the dicts with their arrays encoded
  once and no Plotly objects built for them (what the app does; Plotly's public API only);
- ``unvalidated``: ``go.Figure(..., _validate=False)``, frames as unvalidated ``go.Frame`` objects
  put in ``_frame_objs`` (Plotly's private attributes; what the app did before);
- ``public``: ``go.Figure({"data": ..., "layout": ..., "frames": ...})``, every property validated
  (each frame's traces given their type, which the app's frames leave out);
- ``skip_invalid``: the same with ``skip_invalid=True`` (still validated, invalid ones dropped);

and the ratios unvalidated / plain and public / plain. Every way sends the same JSON (parsed).
"""

from __future__ import annotations

import dataclasses
import os
import statistics
import time
from collections.abc import Callable

import plotly.graph_objects as go
import plotly.io

from sdofweb import energy, phenomena
from sdofweb.app import _mechanism as mechanism
from sdofweb.app import charts, parameters
from sdofweb.app.charts import _base as base
from sdofweb.app.charts import animation as charts_animation
from sdofweb.app.charts import sweep, teaching


def _typed(frame: dict, traces: list[dict]) -> dict:
    """A frame whose traces name their type (Plotly's validation takes a typeless one for a
    scatter; the app's frames leave the type out, as plotly.js keeps the trace's own)."""
    indices = frame.get("traces", range(len(frame["data"])))
    data = [{"type": traces[i]["type"], **d} for i, d in zip(indices, frame["data"], strict=True)]
    return {**frame, "data": data}


def _public(traces, layout, frames=None, *, skip_invalid=False) -> go.Figure:
    spec = {"data": traces, "layout": layout}
    if frames:
        spec["frames"] = [_typed(frame, traces) for frame in frames]
    return go.Figure(spec, skip_invalid=skip_invalid)


def _unvalidated(traces, layout, frames=None) -> go.Figure:
    for trace in traces:
        if trace.get("type", "scatter") == "scatter" and "lines" in trace.get("mode", "lines"):
            trace["line"] = {**trace.get("line", {}), "simplify": False}
    built = go.Figure({"data": traces, "layout": layout}, _validate=False)
    if frames:
        built._frame_objs = tuple(go.Frame(frame, _validate=False) for frame in frames)
    return built


VARIANTS: dict[str, Callable[..., go.Figure]] = {
    "plain": base.figure,
    "unvalidated": _unvalidated,
    "public": _public,
    "skip_invalid": lambda traces, layout, frames=None: _public(
        traces, layout, frames, skip_invalid=True
    ),
}


def _time_chart() -> go.Figure:
    config = parameters.PRESETS_BY_KEY["fig-4.1.1"].config
    osc = config.oscillator
    amplitude, _ = osc.free_amplitude_phase(config.x0, config.v0)
    return charts.time_response_figure(config.response(), envelope=(amplitude, osc.sigma))


def _frequency_chart() -> go.Figure:
    config = parameters.PRESETS_BY_KEY["fig-7.1"].config
    return charts.frequency_response_figure(config.oscillator, config.omega, swept=True)


def _regimes_chart() -> go.Figure:
    config = parameters.PRESETS_BY_KEY["fig-5.2"].config
    t = dataclasses.replace(config, P0=0.0).times()
    kwargs = {"x0": config.x0, "v0": config.v0}
    curves = phenomena.damping_regimes(
        config.m, config.k, t=t, zetas=phenomena.REGIME_ZETAS, **kwargs
    )
    swept = phenomena.damping_regimes(
        config.m, config.k, t=sweep.sweep_times(t), zetas=teaching.REGIME_SWEEP_ZETAS, **kwargs
    )
    return teaching.regimes_figure(curves, swept=swept, zeta_now=config.oscillator.zeta)


def _forced_chart() -> go.Figure:
    config = parameters.PRESETS_BY_KEY["beats"].config
    osc, t = config.oscillator, config.times()
    kwargs = {"x0": config.x0, "v0": config.v0, "P0": config.P0}
    response = energy.motion(osc, t=t, omega=config.omega, **kwargs)
    swept_t = sweep.sweep_times(t, most=teaching.FORCED_SWEEP_SAMPLES)
    swept = [
        energy.motion(osc, t=swept_t, omega=beta * osc.omega_n, **kwargs)
        for beta in teaching.SWEEP_BETAS
    ]
    return teaching.forced_figure(
        response,
        P0=config.P0,
        omega=config.omega,
        swept=swept,
        beta_now=config.omega / osc.omega_n,
    )


def _energy_chart() -> go.Figure:
    config = parameters.Config()
    balance = energy.energy_balance(config.oscillator, t=config.times(), x0=config.x0, v0=config.v0)
    return teaching.energy_figure(balance)


def _animation_chart() -> go.Figure:
    config = parameters.Config()
    animation = mechanism.animate(
        config.oscillator, x0=config.x0, v0=config.v0, duration=config.duration
    )
    return charts_animation.animation_figure(animation)


CHARTS = {
    "time response (Fig. 4.1.1)": _time_chart,
    "frequency, swept (Fig. 7.1)": _frequency_chart,
    "damping regimes, swept (Fig. 5.2)": _regimes_chart,
    "forced, swept (beats)": _forced_chart,
    "energy (default)": _energy_chart,
    "animation (default)": _animation_chart,
}


def median_ms(call: Callable[[], object], repeats: int) -> float:
    """Median wall time of ``call()`` in ms over ``repeats`` runs, after one warm-up run."""
    call()
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        samples.append(time.perf_counter() - start)
    return 1e3 * statistics.median(samples)


def _served(build: Callable[[], go.Figure]) -> str:
    """The figure as ``st.plotly_chart`` sends it: ``to_dict()``, then JSON unvalidated."""
    return plotly.io.to_json(build().to_dict(), validate=False)


def main(repeats: int = 15) -> None:
    print(f"plotly {plotly.__version__}; median of {repeats} runs in ms; load {os.getloadavg()}")
    names = list(VARIANTS)
    header = "".join(f"{f'{n} build':>20}{f'{n} served':>20}" for n in names)
    print(f"{'chart':<36}{header}{'served: unvalidated, public / plain':>36}")
    for chart, build in CHARTS.items():
        cells = []
        for variant in VARIANTS.values():
            base.figure = variant  # every builder ends in base.figure(...)
            try:
                cells.append(median_ms(build, repeats))
                cells.append(median_ms(lambda build=build: _served(build), repeats))
            finally:
                base.figure = VARIANTS["plain"]
        ratios = ", ".join(f"{cells[i] / cells[1]:.1f}" for i in (3, 5))
        print(f"{chart:<36}" + "".join(f"{cell:>20.1f}" for cell in cells) + f"{ratios:>36}")


if __name__ == "__main__":
    main()
