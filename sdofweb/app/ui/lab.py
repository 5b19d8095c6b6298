"""Streamlit pieces of the lab pages: where a record comes from, how it is read, and the beam
page's entries.

Nothing a visitor uploads or pastes is written to disk or shared between sessions: the bytes stay
in the upload widget (Streamlit keeps them in memory for the session), and what is computed from
them is kept in the session (:func:`sdofweb.app.ui.memo` with ``across_sessions=False``).
"""

from __future__ import annotations

import hashlib
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import TypeVar

import streamlit as st

from sdofweb import beams, elements, examples, identification, lab
from sdofweb.app import _exports as exports
from sdofweb.app.ui._sidebar import send_to_sidebar
from sdofweb.examples import Example
from sdofweb.identification import DecayFit
from sdofweb.measurement import (
    MAX_BYTES,
)
from sdofweb.oscillator import Oscillator
from sdofweb.readers import Channel, Dataset

__all__ = [
    "DEFAULT_INERTIA",
    "SOURCES",
    "UNIT_CHOICES",
    "UPLOAD_TYPES",
    "Source",
    "T",
    "attempt",
    "beam_entries",
    "column_choice",
    "fingerprint",
    "markdown_text",
    "mode_choice",
    "mode_table",
    "proposed_channel",
    "receptance_entries",
    "record_source",
    "reset_on_change",
    "reveal_truth",
    "section_input",
    "stiffness_and_damping",
    "system_from_mass",
    "tip_mass_entries",
    "unit_choice",
]

T = TypeVar("T")

#: The file names the uploader takes (the format is then found from the contents).
UPLOAD_TYPES = (
    "csv",
    "txt",
    "tsv",
    "dat",
    "zip",
    "lvm",
    "cmbl",
    "mat",
    "wav",
    "xlsx",
    "xls",
)

#: Where the record comes from, by the value of the ``source`` widget.
SOURCES = {"example": "Try an example", "upload": "Upload a file", "paste": "Paste columns"}

_PASTE_PLACEHOLDER = "time_s,displacement_mm\n0.000,3.975\n0.002,3.987\n0.004,3.927\n…"
_ASCII_PUNCTUATION = re.compile(r"([!-/:-@\[-`{-~])")
#: Where text would become a link or a shortcode after parsing, whatever its escapes: the ":" of
#: "http:", "mailto:" or ":smile:", a "www." and an e-mail's "@" (GFM's autolink literals).
_LINK_MARKS = re.compile(r"(?i)(:|www(?=\.)|(?=@))")
_WORD_JOINER = "\u2060"  # invisible, zero width


@dataclass(frozen=True)
class Source:
    """A record's raw contents and what it is.

    Attributes
    ----------
    data : bytes or str
        The file's bytes or the pasted text, for :mod:`sdofweb.measurement`.
    identity : str
        Changes when another file or example is chosen (not when pasted text is edited).
    example : Example or None
        The shipped example, with its true parameters, when one is chosen.
    name : str or None
        The uploaded file's name (a MATLAB v4 file is known by it alone), else None.
    """

    data: bytes | str
    identity: str
    example: Example | None
    name: str | None = None


def markdown_text(text: str) -> str:
    """``text`` as Markdown that shows it as it is: the one way user text reaches the page.

    Cell and header text, file names and the messages quoting them are rendered by Streamlit as
    Markdown, where ``![x](url)`` makes every viewer's browser fetch ``url``. CommonMark lets any
    ASCII punctuation character be backslash-escaped; escaping all of them leaves no link, image,
    emphasis, code, math (``$``), colour directive (``:red[...]``) or HTML tag. A bare
    ``http://...``, ``www.`` or e-mail address is made a link after parsing (GitHub's autolink
    literals) and ``:smile:`` an emoji, escaped or not: an invisible word joiner (U+2060) after
    each ":", after the "www" of "www." and before each "@" keeps them text.

    Parameters
    ----------
    text : str
        Any text, e.g. an error message quoting a file's cells.

    Returns
    -------
    str
        ``text`` with a backslash before each ASCII punctuation character and the word joiners;
        it renders as ``text`` (with the invisible joiners).
    """
    joined = _LINK_MARKS.sub(lambda mark: mark.group(1) + _WORD_JOINER, text)
    return _ASCII_PUNCTUATION.sub(r"\\\1", joined)


def attempt(compute: Callable[[], T]) -> T:
    """``compute()``, or its ValueError's one-line message as a warning and the page stops there.

    The message can quote the file's cells and header, so it is shown through
    :func:`markdown_text`.

    Parameters
    ----------
    compute : callable
        Takes no arguments; a ValueError it raises is the message shown.

    Returns
    -------
    T
        What ``compute()`` returns; on a ValueError nothing returns (``st.stop()`` ends the run).
    """
    try:
        return compute()
    except ValueError as error:
        st.warning(markdown_text(str(error)), icon=":material/warning:")
        st.stop()


def fingerprint(data: bytes | str) -> str:
    """A digest of a record's contents, to key memos by (about 10 ms for 20 MB).

    Parameters
    ----------
    data : bytes or str
        The file's bytes or the pasted text (encoded as UTF-8, lone surrogates kept).

    Returns
    -------
    str
        The SHA-256 digest in hexadecimal, 64 characters.
    """
    raw = data.encode("utf-8", "surrogatepass") if isinstance(data, str) else bytes(data)
    return hashlib.sha256(raw).hexdigest()


def reset_on_change(tag: str, identity: object, defaults: dict[str, object]) -> None:
    """Put ``defaults`` into the widgets' state when ``identity`` differs from the last run's.

    Parameters
    ----------
    tag : str
        Names this group of widgets: its last identity is kept under ``"_lab_reset_<tag>"``.
    identity : object
        What the defaults belong to, e.g. the record's :attr:`Source.identity`; compared with
        ``!=`` to the last run's.
    defaults : dict of str to object
        Widget keys and the values they get.
    """
    marker = f"_lab_reset_{tag}"
    if st.session_state.get(marker) != identity:
        st.session_state[marker] = identity
        for key, value in defaults.items():
            st.session_state[key] = value


def record_source() -> Source | None:
    """The source picker and its input: an example, an uploaded file or pasted columns.

    Returns
    -------
    Source or None
        None (with a hint shown) while nothing has been uploaded or pasted.
    """
    choice = st.radio(
        "Data", list(SOURCES), format_func=SOURCES.__getitem__, key="source", horizontal=True
    )
    if choice == "example":
        titles = {name: examples.load_example(name).title for name in examples.example_names()}
        name = st.selectbox(
            "Example record", list(titles), format_func=titles.__getitem__, key="example"
        )
        example = examples.load_example(name or next(iter(titles)))  # index 0: never None
        st.caption(f"{example.description} The true system is shown after identification.")
        return Source(example.data, f"example:{example.name}", example)
    if choice == "upload":
        upload = st.file_uploader(
            "A record: CSV or text, a phyphox zip, PASCO, Vernier (.cmbl), CASSY, LabVIEW (.lvm), "
            f"Tracker, MATLAB (.mat), WAV or Excel (at most {MAX_BYTES / 1e6:g} MB)",
            type=list(UPLOAD_TYPES),
            key="upload",
        )
        st.caption(
            f"Uploads are capped at {MAX_BYTES / 1e6:g} MB (about a million rows). The file is "
            "kept in this browser session's memory only, never written to disk, and is gone when "
            "the session ends."
        )
        if upload is None and st.session_state.get("upload") is not None:
            # The browser still lists a file this server process does not hold (Streamlit's
            # DeletedFile): the process was restarted since the upload.
            st.warning(
                "The file in the picker is no longer on the server: the app was restarted, and "
                "uploads are kept in memory only, never on disk. Choose it again.",
                icon=":material/warning:",
            )
            return None
        if upload is None:
            st.info(
                "Choose a file as your app exports it: comma, semicolon, tab or space separated "
                "text, with or without a header, or one of the formats above."
            )
            return None
        return Source(upload.getvalue(), f"upload:{upload.file_id}", None, upload.name)
    text = st.text_area(
        "Paste columns (from a spreadsheet or a text file)",
        key="paste",
        height=180,
        placeholder=_PASTE_PLACEHOLDER,
    )
    if not text.strip():
        st.info("Paste a time column and a value column, one sample per line.")
        return None
    return Source(text, "paste", None)


def proposed_channel(dataset: Dataset, source: Source) -> tuple[int, tuple[str, ...]]:
    """The channel to start from and what was said in choosing it.

    An example's own column when it names one; else :func:`sdofweb.lab.choose_channel`'s.

    Parameters
    ----------
    dataset : Dataset
        The file as read.
    source : Source
        The record; an example's ``read_options["value_column"]`` is its column.

    Returns
    -------
    index : int
        Into ``dataset.channels``.
    remarks : tuple of str
        One line each: why this channel, other channels at other frequencies.

    Raises
    ------
    ValueError
        When no channel holds a free decay, with what is wrong with the first.
    """
    if source.example is not None:
        wanted = source.example.read_options.get("value_column")
        if isinstance(wanted, str) and wanted in dataset.names:
            return dataset.names.index(wanted), ()
    index, warnings = lab.choose_channel(dataset)
    reason = f"Proposed: {dataset.names[index]}, the column with the strongest free decay."
    return index, (reason, *warnings)


#: The units offered when a column's name gives none (``""``: a signal in its own units).
UNIT_CHOICES = (
    "",
    "m",
    "mm",
    "m/s",
    "mm/s",
    "m/s^2",
    "g",
    "rad",
    "°",
    "rad/s",
    "°/s",
    "V",
    "counts",
)


def unit_choice(channel: Channel, source: Source) -> str:
    """The unit of the measured column: the one its name gives, else the visitor's choice.

    Parameters
    ----------
    channel : Channel
        The chosen channel.
    source : Source
        The record: an example's ``read_options["value_unit"]`` is the unit offered first.

    Returns
    -------
    str
        A unit :func:`sdofweb.lab.quantity_of` knows, or ``""`` (a signal without a unit).
    """
    if channel.unit:
        # Not drawn, the entry loses its state: set it again when it is drawn next.
        reset_on_change("unit", None, {})
        return channel.unit
    wanted = source.example.read_options.get("value_unit") if source.example else None
    first = wanted if wanted in UNIT_CHOICES else ""
    reset_on_change("unit", (source.identity, channel.name), {"value_unit": first})
    names = {unit: f"{unit} ({lab.quantity_of(unit)[0]})" for unit in UNIT_CHOICES if unit}
    names[""] = "none (a signal in its own units)"
    return str(
        st.selectbox(
            f"Unit of {markdown_text(channel.name)}: the file names none (ωn and ζ do not depend "
            "on it; k and c do)",
            UNIT_CHOICES,
            format_func=names.__getitem__,
            key="value_unit",
        )
    )


def mode_choice(lines: tuple[float, ...], identity: object) -> float | None:
    """With several modes, which one to band-pass around; nothing is drawn for one mode.

    Parameters
    ----------
    lines : tuple of float
        The record's modes in Hz, strongest first (:func:`sdofweb.lab.spectral_lines`).
    identity : object
        The record and column: the choice goes back to automatic when they change.

    Returns
    -------
    float or None
        The line in Hz asked for, or None (the strongest, band-passed only when needed).
    """
    if len(lines) < 2:
        reset_on_change("mode", None, {})
        return None
    reset_on_change("mode", identity, {"mode": None})
    shown: dict[float | None, str] = {
        None: f"automatic: the strongest ({lines[0]:.4g} Hz), filtered when needed"
    }
    shown |= {line: f"the mode at {line:.4g} Hz (band-pass around it)" for line in lines}
    chosen = st.selectbox(
        f"The record holds {len(lines)} modes: fit which?",
        list(shown),
        format_func=shown.__getitem__,
        key="mode",
    )
    return None if chosen is None else float(chosen)


def column_choice(dataset: Dataset, source: Source, proposal: tuple[int, tuple[str, ...]]) -> int:
    """The measured-column picker, set to the proposed channel whenever the record changes.

    Parameters
    ----------
    dataset : Dataset
        The file as read: its channels' names are the choices.
    source : Source
        The record; its ``identity`` says when to reset the choice.
    proposal : tuple
        :func:`proposed_channel`'s index and remarks, shown under the picker.

    Returns
    -------
    int
        The chosen channel's index.
    """
    names = dataset.names
    index, remarks = proposal
    reset_on_change("column", (source.identity, names), {"column": index})
    chosen = st.selectbox(
        "Measured column", range(len(names)), format_func=names.__getitem__, key="column"
    )
    for remark in remarks:
        if remark.startswith("Proposed:"):
            st.caption(markdown_text(remark))
        else:
            st.warning(markdown_text(remark), icon=":material/warning:")
    return chosen


#: The moment of inertia J offered first for a rotation, in kg·m² (a disc of 0.1 kg and 0.14 m
#: radius, about a rotary sensor's torsion pendulum).
DEFAULT_INERTIA = 1e-3


def stiffness_and_damping(fit: DecayFit, source: Source, identified: lab.Identified) -> None:
    """What the record identifies beyond ωn and ζ: k and c from a mass for a translation, κ and
    c from a moment of inertia for a rotation, nothing (and why) for a voltage or counts.

    Parameters
    ----------
    fit : DecayFit
        The identified free decay.
    source : Source
        The record (an example's true system is revealed below a translation's k and c).
    identified : sdofweb.lab.Identified
        What the record's quantity identifies (:func:`sdofweb.lab.what_is_identified`).
    """
    # An entry not drawn loses its state: it is set again when it is drawn next.
    if identified.motion != "rotation":
        reset_on_change("inertia", None, {})
    if identified.motion != "translation":
        reset_on_change("mass", None, {})
    if not identified.motion:
        st.subheader("Stiffness and damping coefficient: not from this record")
        st.info(identified.sentence, icon=":material/info:")
        return
    if identified.motion == "rotation":
        st.subheader("Torsional stiffness κ and damping c from a moment of inertia")
        st.caption(identified.sentence)
        reset_on_change("inertia", source.identity, {"known_J": DEFAULT_INERTIA})
        inertia = st.number_input(
            "Moment of inertia J (kg·m²)", min_value=1e-9, format="%g", key="known_J"
        )
        system = attempt(
            lambda: identification.oscillator_from_mass(inertia, fit.omega_n, fit.zeta)
        )
        inertia_metric, stiffness_metric, damping_metric = st.columns(3)
        inertia_metric.metric("moment of inertia J", f"{system.m:.5g} kg·m²")
        stiffness_metric.metric("torsional stiffness κ = J ωₙ²", f"{system.k:.5g} N·m/rad")
        damping_metric.metric("damping c = 2ζ√(κJ)", f"{system.c:.5g} N·m·s/rad")
        st.caption(
            "The sidebar's model is a mass on a spring (kg, N/m, N·s/m): a rotation's J, κ and "
            "c are not loaded into it."
        )
        return
    st.subheader("Stiffness k and damping c from a mass")
    st.caption(identified.sentence)
    system = system_from_mass(fit, source)
    mass_metric, stiffness_metric, damping_metric = st.columns(3)
    mass_metric.metric("mass m", f"{system.m:.5g} kg")
    stiffness_metric.metric("stiffness k = m ωₙ²", f"{system.k:.5g} N/m")
    damping_metric.metric("damping c = 2ζ√(km)", f"{system.c:.5g} N·s/m")
    st.button(
        "Load m, c, k into the sidebar",
        key="load_sidebar",
        on_click=send_to_sidebar,
        kwargs={"m": system.m, "c": system.c, "k": system.k},
    )
    if source.example is not None:
        reveal_truth(source.example, fit, system)


def system_from_mass(fit: DecayFit, source: Source) -> Oscillator:
    """The mass entry (known m, or the added-mass method) and the oscillator it gives with the fit.

    Stops the page with a hint while the added-mass method still lacks f₂ or Δm.

    Parameters
    ----------
    fit : DecayFit
        The identified free decay: ζ, ωn in rad/s and fn in Hz (f₁ when none is typed).
    source : Source
        The record; an example's true m in kg is the known mass's default, else the m of the
        header block of a CSV the app saved (:func:`sdofweb.app._exports.header_values`), else
        1 kg; reset when another record is chosen.

    Returns
    -------
    Oscillator
        m in kg from the entry, with the fit's ζ and ωn (2π f₁ for the added-mass method): k in
        N/m and c in N·s/m follow. A ValueError is shown as a warning and stops the page.
    """
    example = source.example
    header_mass = exports.header_values(source.data).get("m") if example is None else None
    if header_mass is not None and header_mass < 1e-6:  # below the entry's smallest mass
        header_mass = None
    known = example.truth["m"] if example else header_mass or 1.0
    reset_on_change("mass", source.identity, {"known_m": known})
    method = st.radio(
        "Mass from",
        ["known", "added"],
        format_func={"known": "a known mass m", "added": "the added-mass method (f₁, f₂, Δm)"}.get,
        key="mass_method",
        horizontal=True,
    )
    if method == "known":
        m = st.number_input("Mass m (kg)", min_value=1e-6, format="%g", key="known_m")
        if header_mass is not None:
            st.caption(f"m = {header_mass:.6g} kg to begin with: the file's header block says so.")
        return attempt(lambda: identification.oscillator_from_mass(m, fit.omega_n, fit.zeta))
    f1_column, f2_column, mass_column = st.columns(3)
    f1 = f1_column.number_input(
        "f₁ as it is (Hz; empty: this record's)", value=None, format="%g", key="f1"
    )
    f1 = fit.f_n if f1 is None else f1
    f2 = f2_column.number_input("f₂ with Δm added (Hz)", value=None, format="%g", key="f2")
    delta_m = mass_column.number_input("Added mass Δm (kg)", value=None, format="%g", key="delta_m")
    if f2 is None or delta_m is None:
        st.info(f"Add a known mass Δm, measure f₂ again and enter both (f₁ = {f1:.5g} Hz).")
        st.stop()
    m = attempt(lambda: identification.added_mass_method(f1, f2, delta_m)).m
    return attempt(lambda: identification.oscillator_from_mass(m, 2.0 * math.pi * f1, fit.zeta))


def reveal_truth(example: Example, fit: DecayFit, system: Oscillator) -> None:
    """An expander with the example's true ζ, ωₙ, k and c beside the identified ones.

    Parameters
    ----------
    example : Example
        The shipped example, with its true parameters and the noise added.
    fit : DecayFit
        The identified ζ and ωₙ (rad/s).
    system : Oscillator
        The identified system: k in N/m and c in N·s/m.
    """
    with st.expander("Reveal the true system behind this example"):
        truth = example.truth
        lines = ["| quantity | true | identified | error |", "|---|---|---|---|"]
        for name, true, found in (
            ("ζ (–)", truth["zeta"], fit.zeta),
            ("ωₙ (rad/s)", truth["omega_n"], fit.omega_n),
            ("k (N/m)", truth["k"], system.k),
            ("c (N·s/m)", truth["c"], system.c),
        ):
            lines.append(
                f"| {name} | {true:.6g} | {found:.6g} | {100 * (found / true - 1):+.2g} % |"
            )
        st.markdown("\n".join(lines))
        st.caption(f"Noise added: standard deviation {truth['noise_std']:g} in the file's unit.")


def section_input(shape: str) -> elements.Section:
    """Entries for a ``"rectangle"``, ``"circle"`` or ``"tube"`` section in mm, and the section.

    Parameters
    ----------
    shape : str
        ``"rectangle"`` (width and depth), ``"circle"`` (diameter); anything else is a tube
        (outer and inner diameters).

    Returns
    -------
    Section
        The section in SI units (area in m², second moment in m⁴). A ValueError is shown as a
        warning and stops the page.
    """
    first, second = st.columns(2)
    if shape == "rectangle":
        width = first.number_input("Width b (mm)", 0.1, 1000.0, 25.0, format="%g", key="beam_b")
        depth = second.number_input(
            "Depth h (mm), in the bending direction", 0.1, 1000.0, 5.0, format="%g", key="beam_h"
        )
        return attempt(lambda: elements.rectangular_section(width / 1e3, depth / 1e3))
    if shape == "circle":
        diameter = first.number_input(
            "Diameter d (mm)", 0.1, 1000.0, 10.0, format="%g", key="beam_d"
        )
        return attempt(lambda: elements.circular_section(diameter / 1e3))
    outer = first.number_input(
        "Outer diameter D (mm)", 0.1, 1000.0, 20.0, format="%g", key="beam_D"
    )
    inner = second.number_input(
        "Inner diameter (mm)", 0.0, 1000.0, 16.0, format="%g", key="beam_di"
    )
    return attempt(lambda: elements.tube_section(outer / 1e3, inner / 1e3))


def beam_entries() -> beams.Beam:
    """Entries for a beam's ends, material, section and length, and the beam they make.

    Shows the material's note and the beam's EI, ρA and mass under the entries.

    Returns
    -------
    Beam
        The uniform Euler–Bernoulli beam entered.
    """
    ends_column, material_column, section_column, length_column = st.columns(4)
    ends = ends_column.selectbox("Ends at x = 0 and x = L", beams.END_CONDITIONS, key="beam_ends")
    material = elements.MATERIALS[
        material_column.selectbox("Material", list(elements.MATERIALS), key="beam_material")
    ]
    shape = section_column.selectbox("Section", ["rectangle", "circle", "tube"], key="beam_section")
    length = length_column.number_input(
        "Length L (m)", min_value=0.01, max_value=100.0, value=0.5, format="%g", key="beam_length"
    )
    section = section_input(shape)
    beam = beams.Beam.from_section(
        E=material.youngs_modulus,
        I=section.second_moment,
        rho=material.density,
        A=section.area,
        length=length,
        ends=ends,
    )
    st.caption(
        f"{material.note}. EI = {beam.EI:.5g} N·m², ρA = {beam.mass_per_length:.5g} kg/m, "
        f"beam mass m_beam = {beam.mass:.5g} kg."
    )
    return beam


def mode_table(shapes: beams.ModeShapes) -> str:
    """A Markdown table of the modes: β_r L, ω_r in rad/s and f_r in Hz, 6 significant digits
    each (what a person reads and types; the roots' full precision is in
    :func:`sdofweb.beams.beta_l_roots`).

    Parameters
    ----------
    shapes : ModeShapes
        The modes, in order.

    Returns
    -------
    str
        The table, one row per mode.
    """
    rows = ["| mode r | β_r L | ω_r (rad/s) | f_r (Hz) |", "|---|---|---|---|"]
    for r, (root, omega) in enumerate(zip(shapes.beta_l, shapes.omega, strict=True), start=1):
        rows.append(f"| {r} | {root:#.6g} | {omega:#.6g} | {omega / (2 * math.pi):#.6g} |")
    return "\n".join(rows)


def tip_mass_entries() -> tuple[float, float]:
    """The cantilever's tip mass and the error below which the one-DOF model is good enough.

    Returns
    -------
    tip_mass : float
        The tip mass M in kg.
    tolerance : float
        The relative error of the one-DOF f₁ accepted, as a fraction (0.01 is 1 %).
    """
    mass_column, tolerance_column = st.columns(2)
    tip_mass = mass_column.number_input(
        "Tip mass M (kg)", 0.0, 1e4, 0.5, format="%g", key="tip_mass"
    )
    tolerance = tolerance_column.select_slider(
        "Good enough when the error is below",
        [0.001, 0.002, 0.005, 0.01, 0.02, 0.05],
        value=0.01,
        format_func=lambda v: f"{100 * v:g} %",
        key="tolerance",
    )
    return tip_mass, tolerance


def receptance_entries(ends: str) -> tuple[float, float, float]:
    """Where the force acts and the response is read along the beam, and the modal damping.

    Both points go to the free end (x/L = 1) of a beam free at x = L, else to x/L = 0.37, each
    time the end conditions change.

    Parameters
    ----------
    ends : str
        The beam's end conditions, one of :data:`sdofweb.beams.END_CONDITIONS`.

    Returns
    -------
    x_in : float
        The force's position as a fraction x/L of the length.
    x_out : float
        The response's position as a fraction x/L of the length.
    zeta : float
        The modal damping ratio ζ, the same for every mode.
    """
    point = 1.0 if ends.endswith("free") else 0.37
    reset_on_change("beam_point", ends, {"x_in": point, "x_out": point})
    force_column, read_column, zeta_column = st.columns(3)
    x_in = force_column.slider("Force at x/L", 0.0, 1.0, step=0.01, key="x_in")
    x_out = read_column.slider("Response read at x/L", 0.0, 1.0, step=0.01, key="x_out")
    zeta = zeta_column.number_input(
        "Modal damping ratio ζ", 0.0, 0.5, 0.02, format="%g", key="beam_zeta"
    )
    return x_in, x_out, zeta
