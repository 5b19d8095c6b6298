"""Animation: the drawn mass-spring-damper moving with x(t), played in the browser."""

import numpy as np
import streamlit as st

from sdofweb import energy
from sdofweb.app import mechanism, parameters, ui
from sdofweb.app.charts import teaching as charts_teaching
from sdofweb.app.content import captions
from sdofweb.app.ui import shell

shell.ensure()

config = ui.current_config()
osc = config.oscillator
P0, omega = (config.P0, config.omega) if config.forced else (0.0, 0.0)
ui.page_header("Animation", page="animation", preset=parameters.matching_preset(config))

frames = mechanism.animation_times(config.duration, max(osc.omega_n, omega))
kwargs = {"x0": config.x0, "v0": config.v0, "P0": P0, "omega": omega}
response = energy.motion(osc, t=frames, **kwargs)
curve = energy.motion(osc, t=np.linspace(0.0, frames[-1], 1001), **kwargs)
force = np.sin(omega * frames) if P0 else np.zeros_like(frames)
figure = charts_teaching.animation_figure(response, force_fraction=force, curve=curve)
caption = captions.animation(curve.x, osc.omega_n, float(frames[-1]))
ui.chart(figure, key="animation_chart", caption=caption)
if frames[-1] < config.duration:
    st.caption(
        f"The animation covers the first {frames[-1]:.4g} s of the {config.duration:.4g} s "
        f"so that each period gets {mechanism.FRAMES_PER_PERIOD} frames or more."
    )
st.caption(
    "The block's displacement is drawn to scale in metres; the parts' sizes are scaled to the "
    "largest |x|. The arrow is the force P(t). Play, slow down, pause or drag the time slider."
)
