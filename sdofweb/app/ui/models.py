"""Streamlit pieces of the model pages: an element's entries, the springs table, excitation results.

The stiffness-elements page reads an element from :func:`element_entries` and remembers, through
:func:`send_element` and :func:`attached_mass`, which mass was attached before it loaded a model
mass into the sidebar. The any-excitation page shows its periodic and random results with
:func:`show_harmonics` and :func:`show_spectra`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import streamlit as st

from sdofweb import elements
from sdofweb.app import ui
from sdofweb.app.charts import models as charts_models
from sdofweb.app.parameters import Config
from sdofweb.excitation import HarmonicResponse, RandomForcing, RandomResponseSpectra
from sdofweb.oscillator import Oscillator

__all__ = [
    "ELEMENTS",
    "FOURIER_COEFFICIENTS",
    "MM",
    "SECTIONS",
    "ElementEntries",
    "attached_mass",
    "element_entries",
    "section_metrics",
    "send_element",
    "show_harmonics",
    "show_spectra",
    "spring_stiffnesses",
]

MM = 1e-3  # m per mm

#: Element choices as shown, and the names :func:`sdofweb.elements.element_model` knows them by.
ELEMENTS = {
    "axial rod": "axial rod",
    "cantilever, tip load": "cantilever",
    "simply supported, load at mid-span": "simply supported",
    "fixed-fixed, load at mid-span": "fixed-fixed",
    "torsional shaft": "torsional shaft",
    "helical coil spring": "coil spring",
}

#: Cross-sections by the value of the ``el_shape`` radio.
SECTIONS: dict[str, Callable[..., elements.Section]] = {
    "rectangular": elements.rectangular_section,
    "circular": elements.circular_section,
    "tube": elements.tube_section,
}

#: How each periodic forcing's Fourier coefficients are made, by the value of ``ex_kind``.
FOURIER_COEFFICIENTS = {
    "square wave": "b_j = 4F₀/(jπ) for odd j, 0 for even j",
    "sawtooth": "b_j = −2F₀/(jπ) for every j",
    "harmonic": "the one harmonic b₁ = F₀",
}

_SENT = "_elements_sent"  # (attached mass, sidebar m, sidebar k) once the button was used
_SPRINGS_COLUMN = "k (N/m)"


@dataclass(frozen=True)
class ElementEntries:
    """An element as entered, in SI units, not yet checked.

    Attributes
    ----------
    name : str
        The element's name for :func:`sdofweb.elements.element_model`.
    material : Material
        The chosen or custom material.
    coil : dict of str to float
        For a coil spring: wire and mean coil diameters in m and the active turns; else empty.
    shape : str or None
        A key of :data:`SECTIONS` for a rod, beam or shaft; None for a coil spring.
    size : tuple of float
        The section's dimensions in m, in the order its function of :data:`SECTIONS` takes them.
    length : float or None
        Length or span l in m of a rod, beam or shaft; None for a coil spring.
    """

    name: str
    material: elements.Material
    coil: dict[str, float] = field(default_factory=dict)
    shape: str | None = None
    size: tuple[float, ...] = ()
    length: float | None = None

    def build(self) -> tuple[elements.ElementModel, elements.Section | None]:
        """The element's model and its cross-section.

        Returns
        -------
        ElementModel
            Stiffness and own mass of the element.
        Section or None
            The cross-section, None for a coil spring.

        Raises
        ------
        ValueError
            If the entries do not make a section or an element (the message names the value).
        """
        if self.shape is None:
            coil = self.coil
            model = elements.element_model(
                self.name,
                self.material,
                wire_diameter=coil.get("wire_diameter"),
                coil_diameter=coil.get("coil_diameter"),
                active_coils=coil.get("active_coils"),
            )
            return model, None
        section = SECTIONS[self.shape](*self.size)
        model = elements.element_model(
            self.name, self.material, section=section, length=self.length
        )
        return model, section


def _entry(label: str, value: float, key: str, column=st, scale: float = MM) -> float:
    """A number entry from 0 to 1e7 in the unit shown, returned times ``scale`` (to SI)."""
    return column.number_input(label, 0.0, 1e7, value, format="%g", key=key) * scale


def _material_entries() -> elements.Material:
    """The material picker: a listed material (its note shown) or custom E, G and ρ."""
    choice = st.selectbox("Material", [*elements.MATERIALS, "custom"], key="el_material")
    if choice != "custom":
        material = elements.MATERIALS[choice]
        st.caption(material.note)
        return material
    left, middle, right = st.columns(3)
    youngs_modulus = _entry("E (GPa)", 200.0, "el_E", left, 1e9)
    shear_modulus = _entry("G (GPa)", 80.0, "el_G", middle, 1e9)
    density = _entry("ρ (kg/m³)", 7800.0, "el_rho", right, 1.0)
    return elements.Material("custom", youngs_modulus, shear_modulus, density, "your values")


def element_entries() -> ElementEntries:
    """Entries for an element, its material and its geometry (dimensions in mm, moduli in GPa).

    Returns
    -------
    ElementEntries
        What was entered, in SI units; :meth:`ElementEntries.build` checks it.
    """
    name = ELEMENTS[st.selectbox("Element", list(ELEMENTS), index=1, key="el_element")]
    material = _material_entries()
    if name == "coil spring":
        left, right = st.columns(2)
        coil = {
            "wire_diameter": _entry("wire diameter d (mm)", 2.0, "el_wire", left),
            "coil_diameter": _entry("mean coil diameter D (mm)", 20.0, "el_coil", right),
            "active_coils": _entry("active turns n (–)", 10.0, "el_turns", left, 1.0),
        }
        return ElementEntries(name, material, coil=coil)
    shapes = list(SECTIONS)[1:] if name == "torsional shaft" else list(SECTIONS)
    shape = st.radio("Section", shapes, horizontal=True, key="el_shape")
    left, right = st.columns(2)
    if shape == "rectangular":
        size: tuple[float, ...] = (_entry("width b (mm)", 20.0, "el_b", left),)
        size += (_entry("depth h, bending direction (mm)", 5.0, "el_h", right),)
    elif shape == "circular":
        size = (_entry("diameter d (mm)", 10.0, "el_d", left),)
    else:
        size = (_entry("outer diameter D (mm)", 20.0, "el_D", left),)
        size += (_entry("inner diameter d (mm)", 16.0, "el_di", right),)
    length = _entry("length l (mm)", 300.0, "el_length")
    return ElementEntries(name, material, shape=shape, size=size, length=length)


def attached_mass(config: Config) -> float:
    """The mass attached to the element in kg (kg·m² for a shaft's disc).

    The sidebar's m, unless it still holds what :func:`send_element` loaded into it: then the mass
    attached before, so that the element's share is not added twice.

    Parameters
    ----------
    config : Config
        The sidebar's configuration.

    Returns
    -------
    float
        The attached mass M.
    """
    sent = st.session_state.get(_SENT)
    return sent[0] if sent and sent[1:] == (config.m, config.k) else config.m


def send_element(*, m: float, k: float, attached: float) -> None:
    """Button callback: load the model's m and k into the sidebar and remember ``attached``.

    Parameters
    ----------
    m : float
        The model mass in kg: the attached mass plus the element's share of its own.
    k : float
        The element's stiffness in N/m.
    attached : float
        The attached mass in kg that ``m`` was made from, for :func:`attached_mass`.
    """
    ui.send_to_sidebar(m=m, k=k)
    st.session_state[_SENT] = (attached, st.session_state["m"], st.session_state["k"])


def section_metrics(container, section: elements.Section) -> None:
    """A section's area, second moment and torsion constant in mm² and mm⁴ (4 significant
    digits), each as wide as its value and unit: in a wrapping row, the next goes on a new line
    rather than being cut.

    Parameters
    ----------
    container : DeltaGenerator
        Where the three metrics go: a horizontal container (``st.container(horizontal=True)``)
        wraps them onto more rows where they do not fit side by side.
    section : Section
        The cross-section (SI units).
    """
    properties: tuple[tuple[str, float, int], ...] = (
        ("area A", section.area, 2),
        ("second moment I", section.second_moment, 4),
    )
    properties += (("torsion constant J", section.torsion_constant, 4),)
    for label, value, power in properties:
        unit = "mm²" if power == 2 else "mm⁴"
        container.metric(label, f"{value / MM**power:.4g} {unit}", width="content")


def spring_stiffnesses(container) -> list[float]:
    """The springs table (rows can be added and removed) and the stiffnesses filled in, in N/m.

    Parameters
    ----------
    container : DeltaGenerator
        Where the table goes.

    Returns
    -------
    list of float
        The entries in order, empty rows skipped (not checked: see
        :func:`sdofweb.elements.springs_in_series`).
    """
    column = {_SPRINGS_COLUMN: st.column_config.NumberColumn("stiffness k (N/m)", format="%g")}
    springs = {_SPRINGS_COLUMN: [2000.0, 3000.0, 6000.0]}
    table = container.data_editor(
        springs, num_rows="dynamic", key="el_springs", column_config=column
    )
    return [  # a new row is empty (None or NaN) until it is filled in
        value
        for value in table[_SPRINGS_COLUMN]
        if value is not None and not (isinstance(value, float) and math.isnan(value))
    ]


def show_harmonics(steady: HarmonicResponse, kind: str, osc: Oscillator) -> None:
    """The harmonic-by-harmonic chart of a periodic forcing's steady response, and its reading.

    Parameters
    ----------
    steady : HarmonicResponse
        The steady response, harmonic by harmonic.
    kind : str
        The forcing, a key of :data:`FOURIER_COEFFICIENTS`.
    osc : Oscillator
        The oscillator driven.
    """
    st.subheader("Harmonic by harmonic")
    figure = charts_models.harmonics_figure(steady, omega_n=osc.omega_n)
    top = int(np.argmax(steady.amplitudes))
    caption = (
        f"Force and response amplitude of each harmonic j against jω: the largest X_j = "
        f"{steady.amplitudes[top]:.4g} m at jω = {steady.omegas[top]:.4g} rad/s (ωₙ = "
        f"{osc.omega_n:.4g} rad/s)."
    )
    ui.chart(figure, key="harmonics_chart", caption=caption)
    st.markdown(
        f"Fourier series f(t) = Σ b_j sin(jωt), ω = 2π/T = {steady.omegas[0]:.4g} rad/s, "
        f"{FOURIER_COEFFICIENTS[kind]}. Each harmonic is answered at its own frequency: X_j = "
        f"|H(jω)| F_j, lagging by ψ_j. The largest is harmonic **j = {steady.orders[top]}** (jω = "
        f"{steady.omegas[top]:.4g} rad/s against ωₙ = {osc.omega_n:.4g} rad/s): X_j = "
        f"{steady.amplitudes[top]:.4g} m from F_j = {steady.force_amplitudes[top]:.4g} N. The "
        "dashed curve above is their sum, which the exact response approaches once the transient "
        "has decayed."
    )


def show_spectra(spectra: RandomResponseSpectra, forcing: RandomForcing, osc: Oscillator) -> None:
    """The measured and predicted PSD of the response to random forcing, RMS and their reading.

    Parameters
    ----------
    spectra : RandomResponseSpectra
        The response's Welch PSD and RMS against |H|²S_f and its RMS.
    forcing : RandomForcing
        The band-limited white noise applied.
    osc : Oscillator
        The oscillator driven.
    """
    st.subheader("Spectra: measured against predicted")
    step = forcing.step
    record = forcing.t[-1] + step
    figure = charts_models.random_psd_figure(spectra, f_n=osc.f_n, bandwidth=forcing.bandwidth)
    caption = (
        f"PSD of x, measured (Welch) and |H|²S_f predicted, for 0 < f ≤ {forcing.bandwidth:.4g} "
        f"Hz, fₙ = {osc.f_n:.4g} Hz: RMS x {spectra.rms:.4g} m against {spectra.rms_theory:.4g} m."
    )
    ui.chart(figure, key="psd_chart", caption=caption)
    columns = st.columns(3)
    columns[0].metric("RMS x, this record", f"{spectra.rms:.4g} m")
    columns[1].metric("RMS x, theory √∫|H|²S_f df", f"{spectra.rms_theory:.4g} m")
    columns[2].metric("difference", f"{100 * spectra.rms_error:+.2f} %")
    if osc.c == 0.0:
        st.warning("Without damping the response to noise covering fₙ grows without bound.")
    elif record * osc.sigma < 20.0:
        st.warning(
            f"The record spans only {record * osc.sigma:.2g} decay times 1/(ζωₙ): the start from "
            "rest still weighs on it, so expect the RMS below theory. Add damping in the sidebar."
        )
    st.markdown(
        f"Band-limited white noise 0 < f ≤ {forcing.bandwidth:.4g} Hz, RMS {forcing.rms:g} N, seed "
        f"{forcing.seed} (the same seed gives the same realisation). Record: {forcing.t.size} "
        f"samples, Δt = {step:.3g} s, {record:.4g} s = {record * osc.sigma:.3g} decay times "
        f"1/(ζωₙ); the first {min(forcing.t.size, charts_models.MAX_POINTS)} samples are drawn "
        f"above. The RMS differs from theory by {100 * abs(spectra.rms_error):.2g} %; over the "
        f"band the Welch PSD is within a typical factor {10**spectra.psd_error:.3g} of |H|²S_f "
        "(the scatter of one finite record: change the seed to see another)."
    )
