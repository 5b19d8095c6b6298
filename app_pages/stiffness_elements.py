"""Stiffness elements: k from material and geometry, springs combined, Δ = mg/k, to the sidebar."""

import math
from fractions import Fraction

import streamlit as st

from sdofweb import elements as el
from sdofweb import ui
from sdofweb.charts import models as charts_models
from sdofweb.oscillator import Oscillator

MM = 1e-3  # m per mm
ELEMENTS = {
    "axial rod": "axial rod",
    "cantilever, tip load": "cantilever",
    "simply supported, load at mid-span": "simply supported",
    "fixed-fixed, load at mid-span": "fixed-fixed",
    "torsional shaft": "torsional shaft",
    "helical coil spring": "coil spring",
}
SECTIONS = {
    "rectangular": el.rectangular_section,
    "circular": el.circular_section,
    "tube": el.tube_section,
}
SENT = "_elements_sent"  # (attached mass, sidebar m, sidebar k) once the button was used


def number(label: str, value: float, key: str, column=st, scale: float = MM) -> float:
    return column.number_input(label, 0.0, 1e7, value, format="%g", key=key) * scale


def send(*, m: float, k: float, attached: float) -> None:
    ui.send_to_sidebar(m=m, k=k)
    st.session_state[SENT] = (attached, st.session_state["m"], st.session_state["k"])


config = ui.current_config()
st.title("Stiffness elements")
st.caption("Dimensions in mm, moduli in GPa, density in kg/m³; results in SI units.")
inputs, results = st.columns([0.42, 0.58], gap="large")
with inputs:
    name = ELEMENTS[st.selectbox("Element", list(ELEMENTS), index=1, key="el_element")]
    choice = st.selectbox("Material", [*el.MATERIALS, "custom"], key="el_material")
    if choice == "custom":
        left, middle, right = st.columns(3)
        E = number("E (GPa)", 200.0, "el_E", left, 1e9)
        G = number("G (GPa)", 80.0, "el_G", middle, 1e9)
        rho = number("ρ (kg/m³)", 7800.0, "el_rho", right, 1.0)
        material = el.Material("custom", E, G, rho, "your values")
    else:
        material = el.MATERIALS[choice]
        st.caption(material.note)
    if name == "coil spring":
        left, right = st.columns(2)
        geometry = {
            "wire_diameter": number("wire diameter d (mm)", 2.0, "el_wire", left),
            "coil_diameter": number("mean coil diameter D (mm)", 20.0, "el_coil", right),
            "active_coils": number("active turns n (–)", 10.0, "el_turns", left, 1.0),
        }
    else:
        shapes = list(SECTIONS)[1:] if name == "torsional shaft" else list(SECTIONS)
        shape = st.radio("Section", shapes, horizontal=True, key="el_shape")
        left, right = st.columns(2)
        if shape == "rectangular":
            size = (number("width b (mm)", 20.0, "el_b", left),)
            size += (number("depth h, bending direction (mm)", 5.0, "el_h", right),)
        elif shape == "circular":
            size = (number("diameter d (mm)", 10.0, "el_d", left),)
        else:
            size = (number("outer diameter D (mm)", 20.0, "el_D", left),)
            size += (number("inner diameter d (mm)", 16.0, "el_di", right),)
        length = number("length l (mm)", 300.0, "el_length")

model = None
with results:
    try:
        if name == "coil spring":
            model, section = el.element_model(name, material, **geometry), None
        else:
            section = SECTIONS[shape](*size)
            model = el.element_model(name, material, section=section, length=length)
        sent = st.session_state.get(SENT)
        attached = sent[0] if sent and sent[1:] == (config.m, config.k) else config.m
        model_mass = model.model_mass(attached)
    except ValueError as error:
        st.warning(f"These values do not make an element: {error}.")
        model = None
if model is not None:
    k, own, shaft = model.stiffness, model.own_mass, name == "torsional shaft"
    unit, mass_unit = ("N·m/rad", "kg·m²") if shaft else ("N/m", "kg")
    if section is not None:
        properties = (("area A", section.area, 2), ("second moment I", section.second_moment, 4))
        properties += (("torsion constant J", section.torsion_constant, 4),)
        for column, (label, value, power) in zip(results.columns(3), properties, strict=True):
            column.metric(label, f"{value / MM**power:.5g} mm{'²' if power == 2 else '⁴'}")
    columns = results.columns(2)
    columns[0].metric(f"stiffness {el.STIFFNESS_FORMULAS[name]}", f"{k:.5g} {unit}")
    columns[1].metric("polar inertia ρJl" if shaft else "own mass", f"{own:.4g} {mass_unit}")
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
        on_click=send,
        kwargs={"m": model_mass, "k": k, "attached": attached},
        type="primary",
    )
    meaning = " (here the disc's J and k_t: Jθ'' + k_tθ = 0 has the same form)" if shaft else ""
    results.caption(
        f"Sends k = {k:.5g} {unit} and m = {share}{meaning}; "
        "damping, start and forcing stay as they are."
    )

st.subheader("Springs in series and in parallel")
editor, chart = st.columns([0.3, 0.7], gap="large")
column = {"k (N/m)": st.column_config.NumberColumn("stiffness k (N/m)", format="%g")}
springs = {"k (N/m)": [2000.0, 3000.0, 6000.0]}
table = editor.data_editor(springs, num_rows="dynamic", key="el_springs", column_config=column)
values = [  # a new row is empty (None or NaN) until it is filled in
    value
    for value in table["k (N/m)"]
    if value is not None and not (isinstance(value, float) and math.isnan(value))
]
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
