"""Stiffness elements: k from material and geometry, springs combined, Δ = mg/k, to the sidebar."""

from fractions import Fraction

import streamlit as st

from sdofweb import elements as el
from sdofweb.app import ui
from sdofweb.app.charts import models as charts_models
from sdofweb.app.ui import models as ui_models
from sdofweb.app.ui import shell
from sdofweb.oscillator import Oscillator

shell.ensure()

config = ui.current_config()
st.title("Stiffness elements")
# The springs first: their chart on the first screen (1280×720); the element, whose entries
# fill a screen of their own, below.
st.subheader("Springs in series and in parallel")
editor, chart = st.columns([0.3, 0.7], gap="large")
values = ui_models.spring_stiffnesses(editor)
try:
    series, parallel = el.springs_in_series(values), el.springs_in_parallel(values)
except ValueError as error:
    editor.warning(f"Each spring needs a stiffness > 0 N/m (empty rows are skipped): {error}.")
else:
    editor.markdown(
        f"Series (the same force through each): 1/k = Σ 1/kᵢ, **k = {series:.5g} N/m**.  \n"
        f"Parallel (the same deflection of each): k = Σ kᵢ = **{parallel:.5g} N/m**."
    )
    figure = charts_models.springs_figure(values, series=series, parallel=parallel)
    with chart:
        ui.chart(
            figure,
            key="springs_chart",
            caption=f"Bars: the springs k = {', '.join(f'{value:.5g}' for value in values)} N/m, "
            f"in series {series:.5g} N/m, in parallel {parallel:.5g} N/m.",
        )

st.subheader("An element from its material and geometry")
st.caption("Dimensions in mm, moduli in GPa, density in kg/m³; results in SI units.")
inputs, results = st.columns([0.42, 0.58], gap="large")
with inputs:
    entries = ui_models.element_entries()
name = entries.name
model: el.ElementModel | None
with results:
    try:
        model, section = entries.build()
        attached = ui_models.attached_mass(config)
        model_mass = model.model_mass(attached)
    except ValueError as error:
        st.warning(f"These values do not make an element: {error}.")
        model = None
if model is not None:
    k, own, shaft = model.stiffness, model.own_mass, name == "torsional shaft"
    unit, mass_unit = ("N·m/rad", "kg·m²") if shaft else ("N/m", "kg")
    # Each metric as wide as its value and unit: in equal columns "208.33 mm⁴" was cut to "208.33 …"
    row = results.container(horizontal=True, gap="medium")
    if section is not None:
        ui_models.section_metrics(row, section)
    row.metric(f"stiffness {el.STIFFNESS_FORMULAS[name]}", f"{k:.5g} {unit}", width="content")
    row.metric(
        "polar inertia ρJl" if shaft else "own mass", f"{own:.4g} {mass_unit}", width="content"
    )
    factor = Fraction(model.mass_factor).limit_denominator(1000)
    share = f"{attached:.4g} + {factor} × {own:.4g} = {model_mass:.5g} {mass_unit}"
    with_share = Oscillator(m=model_mass, c=0.0, k=k).omega_n
    if shaft:
        results.markdown(
            f"The sidebar's m is read as the disc's inertia J_disc = {attached:.4g} kg·m². With "
            f"{factor} of the shaft's, J = {share}: ωn = √(k_t/J) = **{with_share:.5g} rad/s**."
        )
    else:
        delta = el.static_deflection(attached, k)
        note = " before this page added the element's share" if attached != config.m else ""
        results.markdown(
            f"A mass M = {attached:.4g} kg (the sidebar's{note}) hangs on it. Static deflection "
            f"Δ = Mg/k = **{delta * 1e3:.5g} mm**, so ωn = √(g/Δ) = "
            f"**{el.natural_frequency_from_deflection(delta):.5g} rad/s**, the same as "
            f"√(k/M) = {Oscillator(m=attached, c=0.0, k=k).omega_n:.5g} rad/s. With {factor} of "
            f"the element's own mass, m = {share} and √(k/m) = **{with_share:.5g} rad/s**."
        )
    results.button(
        "Use this k (and effective mass) in the sidebar",
        key="el_send",
        on_click=ui_models.send_element,
        kwargs={"m": model_mass, "k": k, "attached": attached},
        type="primary",
    )
    meaning = " (here the disc's J and k_t: Jθ'' + k_tθ = 0 has the same form)" if shaft else ""
    results.caption(
        f"Sends k = {k:.5g} {unit} and m = {share}{meaning}; "
        "damping, start and forcing stay as they are."
    )
