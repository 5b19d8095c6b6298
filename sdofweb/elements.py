"""Stiffness elements: materials, cross-sections, element stiffness, spring combinations.

The stiffness k of a continuous elastic element (rod, beam, shaft, coil spring) follows from its
static deflection under a load at the point where the mass is attached, k = load / deflection.
Its own mass enters the single-degree-of-freedom model through Rayleigh's method: with the static
deflection shape y(s) normalised to 1 at the load point, the kinetic energy of the element moving as
y(s) q'(t) is (1/2) μ q'² with μ = (m_element / l) ∫ y² ds, so the effective mass is
M_attached + factor · m_element, with the factors of :data:`EFFECTIVE_MASS_FACTORS`.

Every stiffness here is in N/m (N·m/rad for the torsional shaft); inputs in SI units.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

from scipy import constants

from sdofweb import _checks

__all__ = [
    "EFFECTIVE_MASS_FACTORS",
    "MATERIALS",
    "STANDARD_GRAVITY",
    "STIFFNESS_FORMULAS",
    "ElementModel",
    "Material",
    "Section",
    "axial_rod_stiffness",
    "cantilever_stiffness",
    "circular_section",
    "coil_spring_mass",
    "coil_spring_stiffness",
    "effective_mass",
    "element_model",
    "fixed_fixed_stiffness",
    "natural_frequency_from_deflection",
    "prismatic_mass",
    "rectangular_section",
    "shaft_polar_inertia",
    "simply_supported_stiffness",
    "springs_in_parallel",
    "springs_in_series",
    "static_deflection",
    "torsional_shaft_stiffness",
    "tube_section",
]

#: Standard acceleration of gravity, in m/s² (scipy.constants.g: the CGPM 1901 value, exact).
STANDARD_GRAVITY: float = constants.g

#: Σ 1/n⁵ over odd n = (31/32) ζ(5), dimensionless (ζ(5) = 1.036927755143369926...).
_ODD_ZETA_5 = 31.0 / 32.0 * 1.0369277551433699263


@dataclass(frozen=True)
class Material:
    """An isotropic linear-elastic material.

    Attributes
    ----------
    name : str
        Name shown to the user.
    youngs_modulus : float
        Young's modulus E in Pa.
    shear_modulus : float
        Shear modulus G in Pa.
    density : float
        Density ρ in kg/m³.
    note : str
        What the values stand for and where they come from.
    """

    name: str
    youngs_modulus: float
    shear_modulus: float
    density: float
    note: str


#: Typical room-temperature values. Metals and wood: the table of physical constants of materials
#: in Shigley's Mechanical Engineering Design (Table A-5), density = unit weight / g, rounded.
#: Rubber: a soft natural rubber; its modulus varies by a factor of ten with the compound.
MATERIALS: dict[str, Material] = {
    "steel": Material(
        "steel", 207e9, 79.3e9, 7800.0, "carbon steel: E 207 GPa, G 79.3 GPa, ρ 7800 kg/m³"
    ),
    "aluminium": Material(
        "aluminium", 71.7e9, 26.9e9, 2710.0, "aluminium alloy: E 71.7 GPa, G 26.9 GPa, ρ 2710 kg/m³"
    ),
    "brass": Material("brass", 106e9, 40.1e9, 8550.0, "brass: E 106 GPa, G 40.1 GPa, ρ 8550 kg/m³"),
    "wood": Material(
        "wood",
        11.0e9,
        4.1e9,
        440.0,
        "Douglas fir along the grain: E 11.0 GPa, G 4.1 GPa, ρ 440 kg/m³ (anisotropic, varies)",
    ),
    "rubber": Material(
        "rubber",
        3.0e6,
        1.0e6,
        1100.0,
        "soft natural rubber: E about 3 MPa (1 to 10 MPa by compound), nearly incompressible so "
        "G ≈ E/3, ρ 1100 kg/m³",
    ),
}


@dataclass(frozen=True)
class Section:
    """Properties of a cross-section.

    Attributes
    ----------
    area : float
        Area A in m².
    second_moment : float
        Second moment of area I about the bending axis, in m⁴.
    torsion_constant : float
        Saint-Venant torsion constant J in m⁴ (the polar moment for circles and tubes), so that a
        shaft's torsional stiffness is G J / l.
    """

    area: float
    second_moment: float
    torsion_constant: float


def rectangular_section(width: float, depth: float) -> Section:
    """Solid rectangle ``width`` × ``depth``, bending in the direction of the depth.

    Parameters
    ----------
    width : float
        Width b in m, > 0 (parallel to the bending axis).
    depth : float
        Depth h in m, > 0 (in the direction of the deflection).

    Returns
    -------
    Section
        A = b h in m², I = b h³ / 12 in m⁴, and J in m⁴ from the exact series of the Saint-Venant
        torsion of a rectangle with long side a and short side s:
        J = (a s³ / 3) [1 − (192 / π⁵)(s / a) Σ_{n odd} tanh(nπa / 2s) / n⁵]
        (J = 0.1406 a⁴ for a square, → a s³ / 3 for a thin strip).

    Raises
    ------
    ValueError
        If ``width`` or ``depth`` is not finite and > 0.
    """
    width = _checks.positive("width", width)
    depth = _checks.positive("depth", depth)
    long_side, short_side = max(width, depth), min(width, depth)
    aspect = long_side / short_side
    # Σ tanh(x_n)/n⁵ = Σ 1/n⁵ − Σ (1 − tanh x_n)/n⁵, and 1 − tanh x = 2/(e^{2x} + 1) decays so fast
    # (x_n >= nπ/2) that the odd terms up to n = 25 reach full precision.
    deficit = math.fsum(
        2.0 / (math.exp(n * math.pi * aspect) + 1.0) / n**5
        for n in range(1, 26, 2)
        if n * math.pi * aspect < 700.0  # beyond, the term is below 1e-300
    )
    series = _ODD_ZETA_5 - deficit
    torsion = long_side * short_side**3 / 3.0 * (1.0 - 192.0 / math.pi**5 / aspect * series)
    return Section(width * depth, width * depth**3 / 12.0, torsion)


def circular_section(diameter: float) -> Section:
    """Solid circle of the given diameter.

    Parameters
    ----------
    diameter : float
        Diameter d in m, > 0.

    Returns
    -------
    Section
        A = π d² / 4 in m², I = π d⁴ / 64 in m⁴, J = π d⁴ / 32 in m⁴.

    Raises
    ------
    ValueError
        If ``diameter`` is not finite and > 0.
    """
    return tube_section(_checks.positive("diameter", diameter), 0.0)


def tube_section(outer_diameter: float, inner_diameter: float) -> Section:
    """Circular tube (a solid circle when ``inner_diameter`` is 0).

    Parameters
    ----------
    outer_diameter : float
        Outer diameter D in m, > 0.
    inner_diameter : float
        Inner diameter d in m, 0 <= d < D.

    Returns
    -------
    Section
        A = π (D² − d²) / 4 in m², I = π (D⁴ − d⁴) / 64 in m⁴, J = π (D⁴ − d⁴) / 32 in m⁴.

    Raises
    ------
    ValueError
        If D is not finite and > 0, or d is not finite with 0 <= d < D.
    """
    outer = _checks.positive("outer_diameter", outer_diameter)
    inner = _checks.non_negative("inner_diameter", inner_diameter)
    if inner >= outer:
        raise ValueError(
            f"inner_diameter must be < outer_diameter = {outer!r}, got {inner_diameter!r}"
        )
    # Factored differences: no cancellation for a thin wall.
    squares = (outer - inner) * (outer + inner)
    fourths = squares * (outer * outer + inner * inner)
    return Section(math.pi * squares / 4.0, math.pi * fourths / 64.0, math.pi * fourths / 32.0)


def axial_rod_stiffness(youngs_modulus: float, area: float, length: float) -> float:
    """Axial stiffness E A / l of a rod loaded along its axis, in N/m.

    Parameters
    ----------
    youngs_modulus : float
        E in Pa, > 0.
    area : float
        Cross-section area A in m², > 0.
    length : float
        Length l in m, > 0.

    Returns
    -------
    float
        k = E A / l in N/m.

    Raises
    ------
    ValueError
        If a parameter is not finite and > 0.
    """
    return _modulus_section_length("axial rod", 1.0, youngs_modulus, area, length, power=1)


def cantilever_stiffness(youngs_modulus: float, second_moment: float, length: float) -> float:
    """Transverse stiffness 3 E I / l³ of a cantilever at its free end, in N/m.

    Parameters
    ----------
    youngs_modulus : float
        E in Pa, > 0.
    second_moment : float
        Second moment of area I in m⁴, > 0.
    length : float
        Length l in m, > 0.

    Returns
    -------
    float
        k = 3 E I / l³ in N/m (tip deflection P l³ / 3EI under a tip load P).

    Raises
    ------
    ValueError
        If a parameter is not finite and > 0.
    """
    return _modulus_section_length("cantilever", 3.0, youngs_modulus, second_moment, length)


def simply_supported_stiffness(youngs_modulus: float, second_moment: float, length: float) -> float:
    """Transverse stiffness 48 E I / l³ of a simply supported beam at mid-span, in N/m.

    Parameters
    ----------
    youngs_modulus : float
        E in Pa, > 0.
    second_moment : float
        Second moment of area I in m⁴, > 0.
    length : float
        Span l in m, > 0.

    Returns
    -------
    float
        k = 48 E I / l³ in N/m (mid-span deflection P l³ / 48EI under a mid-span load P).

    Raises
    ------
    ValueError
        If a parameter is not finite and > 0.
    """
    return _modulus_section_length("simply supported", 48.0, youngs_modulus, second_moment, length)


def fixed_fixed_stiffness(youngs_modulus: float, second_moment: float, length: float) -> float:
    """Transverse stiffness 192 E I / l³ of a beam clamped at both ends, at mid-span, in N/m.

    Parameters
    ----------
    youngs_modulus : float
        E in Pa, > 0.
    second_moment : float
        Second moment of area I in m⁴, > 0.
    length : float
        Span l in m, > 0.

    Returns
    -------
    float
        k = 192 E I / l³ in N/m (mid-span deflection P l³ / 192EI under a mid-span load P).

    Raises
    ------
    ValueError
        If a parameter is not finite and > 0.
    """
    return _modulus_section_length("fixed-fixed", 192.0, youngs_modulus, second_moment, length)


def torsional_shaft_stiffness(
    shear_modulus: float, torsion_constant: float, length: float
) -> float:
    """Torsional stiffness G J / l of a shaft, in N·m/rad.

    Parameters
    ----------
    shear_modulus : float
        G in Pa, > 0.
    torsion_constant : float
        Torsion constant J in m⁴ (π d⁴ / 32 for a solid circle), > 0.
    length : float
        Length l in m, > 0.

    Returns
    -------
    float
        k_t = G J / l in N·m/rad.

    Raises
    ------
    ValueError
        If a parameter is not finite and > 0.
    """
    modulus = _checks.positive("shear_modulus", shear_modulus)
    constant = _checks.positive("torsion_constant", torsion_constant)
    return _finite_stiffness(modulus * constant / _checks.positive("length", length))


def coil_spring_stiffness(
    shear_modulus: float, wire_diameter: float, coil_diameter: float, active_coils: float
) -> float:
    """Axial stiffness G d⁴ / (8 D³ n) of a close-coiled helical spring, in N/m.

    Parameters
    ----------
    shear_modulus : float
        G of the wire in Pa, > 0.
    wire_diameter : float
        Wire diameter d in m, > 0.
    coil_diameter : float
        Mean coil diameter D in m, > d.
    active_coils : float
        Number of active turns n, > 0 (need not be whole).

    Returns
    -------
    float
        k = G d⁴ / (8 D³ n) in N/m (torsion of the wire only; the direct-shear and curvature
        corrections of order (d / D)² are left out).

    Raises
    ------
    ValueError
        If a parameter is not finite and > 0, or D <= d.
    """
    modulus = _checks.positive("shear_modulus", shear_modulus)
    wire = _checks.positive("wire_diameter", wire_diameter)
    coil = _checks.positive("coil_diameter", coil_diameter)
    turns = _checks.positive("active_coils", active_coils)
    if coil <= wire:
        raise ValueError(f"coil_diameter must be > wire_diameter = {wire!r}, got {coil_diameter!r}")
    return _finite_stiffness(modulus * wire**4 / (8.0 * coil**3 * turns))


def springs_in_series(stiffnesses: Iterable[float]) -> float:
    """Equivalent stiffness 1 / Σ(1/k_i) of springs in series (the same force through each), in N/m.

    Parameters
    ----------
    stiffnesses : iterable of float
        At least one stiffness, each finite and > 0, in N/m.

    Returns
    -------
    float
        k_eq in N/m, never more than the softest spring.

    Raises
    ------
    ValueError
        If there is no stiffness or one is not finite and > 0.
    """
    values = _stiffness_list(stiffnesses)
    softest = min(values)  # scale by the softest spring so no reciprocal over- or underflows
    return softest / math.fsum(softest / value for value in values)


def springs_in_parallel(stiffnesses: Iterable[float]) -> float:
    """Equivalent stiffness Σ k_i of springs in parallel (the same deflection of each), in N/m.

    Parameters
    ----------
    stiffnesses : iterable of float
        At least one stiffness, each finite and > 0, in N/m.

    Returns
    -------
    float
        k_eq in N/m, correctly rounded.

    Raises
    ------
    ValueError
        If there is no stiffness, one is not finite and > 0, or the sum overflows.
    """
    values = _stiffness_list(stiffnesses)
    try:
        return _finite_stiffness(math.fsum(values))
    except OverflowError:
        raise ValueError(f"the sum of stiffnesses {values!r} overflows float64") from None


def static_deflection(m: float, k: float, g: float = STANDARD_GRAVITY) -> float:
    """Static deflection Δ = m g / k of a mass hanging on a spring, in m.

    Parameters
    ----------
    m : float
        Mass in kg, > 0.
    k : float
        Stiffness in N/m, > 0.
    g : float, optional
        Acceleration of gravity in m/s², >= 0 (default :data:`STANDARD_GRAVITY`; 0 without
        gravity).

    Returns
    -------
    float
        Δ in m.

    Raises
    ------
    ValueError
        If m or k is not finite and > 0, or g is negative or not finite.
    """
    m = _checks.positive("m", m)
    k = _checks.positive("k", k)
    return m * _checks.non_negative("g", g) / k


def natural_frequency_from_deflection(deflection: float, g: float = STANDARD_GRAVITY) -> float:
    """Natural circular frequency ωn = √(g / Δ) from the static deflection, in rad/s.

    Parameters
    ----------
    deflection : float
        Static deflection Δ in m, > 0.
    g : float, optional
        Acceleration of gravity in m/s², > 0 (default :data:`STANDARD_GRAVITY`).

    Returns
    -------
    float
        ωn in rad/s; equals √(k/m) when Δ = m g / k.

    Raises
    ------
    ValueError
        If a parameter is not finite and > 0.
    """
    deflection = _checks.positive("deflection", deflection)
    return math.sqrt(_checks.positive("g", g) / deflection)


#: Fraction of an element's own mass that moves with the attached mass, by Rayleigh's method with
#: the static deflection shape y(u), u = s / l, normalised to 1 at the load point (∫ y² du):
#: cantilever y = (3u² − u³)/2 → 33/140;
#: simply supported, mid-span, y = 3u − 4u³ on u <= 1/2 (symmetric) → 17/35;
#: fixed-fixed, mid-span, y = 12u² − 16u³ on u <= 1/2 (symmetric) → 13/35;
#: axial rod and coil spring, y = u → 1/3;
#: torsional shaft, twist proportional to u → 1/3 of the shaft's polar mass moment of inertia.
EFFECTIVE_MASS_FACTORS: dict[str, float] = {
    "axial rod": 1.0 / 3.0,
    "cantilever": 33.0 / 140.0,
    "simply supported": 17.0 / 35.0,
    "fixed-fixed": 13.0 / 35.0,
    "torsional shaft": 1.0 / 3.0,
    "coil spring": 1.0 / 3.0,
}


def effective_mass(attached_mass: float, element_mass: float, element: str = "cantilever") -> float:
    """Mass of the single-degree-of-freedom model: attached mass plus a share of the element's mass.

    Parameters
    ----------
    attached_mass : float
        Mass at the load point in kg (kg·m² for a shaft's disc), >= 0.
    element_mass : float
        The element's own mass in kg (its polar mass moment of inertia in kg·m² for a shaft), >= 0.
    element : str, optional
        One of the keys of :data:`EFFECTIVE_MASS_FACTORS` (default ``"cantilever"``).

    Returns
    -------
    float
        M_attached + factor · m_element in kg (kg·m² for a shaft), e.g. M + (33/140) m for a
        cantilever. Must be > 0 for an oscillator.

    Raises
    ------
    ValueError
        If a mass is not finite and >= 0, both are 0, or ``element`` is unknown.
    """
    attached = _checks.non_negative("attached_mass", attached_mass)
    own = _checks.non_negative("element_mass", element_mass)
    if element not in EFFECTIVE_MASS_FACTORS:
        raise ValueError(
            f"element must be one of {sorted(EFFECTIVE_MASS_FACTORS)}, got {element!r}"
        )
    total = attached + EFFECTIVE_MASS_FACTORS[element] * own
    if total == 0.0:
        raise ValueError("attached_mass and element_mass are both 0: the model has no mass")
    return total


def prismatic_mass(density: float, area: float, length: float) -> float:
    """Mass ρ A l of a straight prismatic element (rod, beam, shaft), in kg.

    Parameters
    ----------
    density : float
        ρ in kg/m³, > 0.
    area : float
        Cross-section area A in m², > 0.
    length : float
        Length l in m, > 0.

    Returns
    -------
    float
        ρ A l in kg.

    Raises
    ------
    ValueError
        If a parameter is not finite and > 0.
    """
    density = _checks.positive("density", density)
    area = _checks.positive("area", area)
    return density * area * _checks.positive("length", length)


def shaft_polar_inertia(density: float, polar_moment: float, length: float) -> float:
    """Polar mass moment of inertia ρ J l of a round shaft about its axis, in kg·m².

    Parameters
    ----------
    density : float
        ρ in kg/m³, > 0.
    polar_moment : float
        Polar second moment of area J in m⁴ (π d⁴ / 32 for a solid circle), > 0. For a circle or
        a tube it equals the torsion constant of :func:`circular_section` and :func:`tube_section`;
        for a rectangle it does not (use I_x + I_y there).
    length : float
        Length l in m, > 0.

    Returns
    -------
    float
        ρ J l in kg·m² (m d² / 8 for a solid shaft of mass m and diameter d).

    Raises
    ------
    ValueError
        If a parameter is not finite and > 0.
    """
    density = _checks.positive("density", density)
    polar_moment = _checks.positive("polar_moment", polar_moment)
    return density * polar_moment * _checks.positive("length", length)


def coil_spring_mass(
    density: float, wire_diameter: float, coil_diameter: float, active_coils: float
) -> float:
    """Mass of the active turns of a helical spring, ρ (π d² / 4)(π D n), in kg.

    Parameters
    ----------
    density : float
        ρ of the wire in kg/m³, > 0.
    wire_diameter : float
        Wire diameter d in m, > 0.
    coil_diameter : float
        Mean coil diameter D in m, > 0.
    active_coils : float
        Number of active turns n, > 0.

    Returns
    -------
    float
        ρ × wire area π d² / 4 × wire length π D n, in kg (the helix angle is neglected).

    Raises
    ------
    ValueError
        If a parameter is not finite and > 0.
    """
    density = _checks.positive("density", density)
    wire = _checks.positive("wire_diameter", wire_diameter)
    coil = _checks.positive("coil_diameter", coil_diameter)
    turns = _checks.positive("active_coils", active_coils)
    return density * (math.pi * wire * wire / 4.0) * (math.pi * coil * turns)


#: The stiffness of each element of :data:`EFFECTIVE_MASS_FACTORS` as a formula to show.
STIFFNESS_FORMULAS: dict[str, str] = {
    "axial rod": "k = EA/l",
    "cantilever": "k = 3EI/l³",
    "simply supported": "k = 48EI/l³",
    "fixed-fixed": "k = 192EI/l³",
    "torsional shaft": "k_t = GJ/l",
    "coil spring": "k = Gd⁴/(8D³n)",
}


@dataclass(frozen=True)
class ElementModel:
    """An element reduced to the single-degree-of-freedom model: its stiffness and its own mass.

    Attributes
    ----------
    element : str
        A key of :data:`EFFECTIVE_MASS_FACTORS`.
    stiffness : float
        k in N/m (k_t in N·m/rad for the torsional shaft).
    own_mass : float
        The element's mass in kg (its polar mass moment of inertia in kg·m² for the shaft).
    """

    element: str
    stiffness: float
    own_mass: float

    @property
    def mass_factor(self) -> float:
        """Share of the own mass that moves with the attached mass (Rayleigh), dimensionless."""
        return EFFECTIVE_MASS_FACTORS[self.element]

    def model_mass(self, attached_mass: float) -> float:
        """Mass of the model: the attached mass plus this element's share of its own mass.

        Parameters
        ----------
        attached_mass : float
            Mass at the load point in kg (a disc's inertia in kg·m² for the shaft), >= 0.

        Returns
        -------
        float
            :func:`effective_mass` in kg (kg·m² for the shaft).
        """
        return effective_mass(attached_mass, self.own_mass, self.element)


def element_model(
    element: str,
    material: Material,
    *,
    section: Section | None = None,
    length: float | None = None,
    wire_diameter: float | None = None,
    coil_diameter: float | None = None,
    active_coils: float | None = None,
) -> ElementModel:
    """Stiffness and own mass of an element of the given material and geometry.

    Parameters
    ----------
    element : str
        A key of :data:`EFFECTIVE_MASS_FACTORS`.
    material : Material
        E (rod and beams), G (shaft and coil spring) and ρ.
    section : Section, optional
        The cross-section of a rod, beam or shaft (for the shaft a circle or a tube, whose
        torsion constant is also its polar moment).
    length : float, optional
        Length or span l in m, > 0, of a rod, beam or shaft.
    wire_diameter : float, optional
        Wire diameter d in m of a coil spring (see :func:`coil_spring_stiffness`).
    coil_diameter : float, optional
        Mean coil diameter D in m of a coil spring.
    active_coils : float, optional
        n of a coil spring.

    Returns
    -------
    ElementModel
        k from the element's formula in :data:`STIFFNESS_FORMULAS`; own mass ρ A l
        (:func:`prismatic_mass`), ρ J l (:func:`shaft_polar_inertia`) or
        :func:`coil_spring_mass`.

    Raises
    ------
    ValueError
        If ``element`` is unknown, the geometry it needs is missing, or a value is out of range.
    """
    if element not in EFFECTIVE_MASS_FACTORS:
        raise ValueError(
            f"element must be one of {sorted(EFFECTIVE_MASS_FACTORS)}, got {element!r}"
        )
    if element == "coil spring":
        if wire_diameter is None or coil_diameter is None or active_coils is None:
            raise ValueError("a coil spring needs wire_diameter, coil_diameter and active_coils")
        geometry = (wire_diameter, coil_diameter, active_coils)
        stiffness = coil_spring_stiffness(material.shear_modulus, *geometry)
        return ElementModel(element, stiffness, coil_spring_mass(material.density, *geometry))
    if section is None or length is None:
        raise ValueError(f"a {element} needs a section and a length")
    if element == "torsional shaft":
        stiffness = torsional_shaft_stiffness(
            material.shear_modulus, section.torsion_constant, length
        )
        inertia = shaft_polar_inertia(material.density, section.torsion_constant, length)
        return ElementModel(element, stiffness, inertia)
    beams = {
        "cantilever": cantilever_stiffness,
        "simply supported": simply_supported_stiffness,
        "fixed-fixed": fixed_fixed_stiffness,
    }
    if element == "axial rod":
        stiffness = axial_rod_stiffness(material.youngs_modulus, section.area, length)
    else:
        stiffness = beams[element](material.youngs_modulus, section.second_moment, length)
    return ElementModel(element, stiffness, prismatic_mass(material.density, section.area, length))


def _modulus_section_length(
    element: str,
    factor: float,
    modulus: float,
    section_property: float,
    length: float,
    power: int = 3,
) -> float:
    modulus = _checks.positive("youngs_modulus", modulus)
    section_name = "area" if element == "axial rod" else "second_moment"
    section_property = _checks.positive(section_name, section_property)
    length = _checks.positive("length", length)
    value = factor * modulus * section_property
    for _ in range(power):  # repeated division: l³ could underflow to 0 where k is still finite
        value /= length
    return _finite_stiffness(value)


def _finite_stiffness(value: float) -> float:
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"the parameters give a stiffness of {value!r} N/m, outside float64")
    return value


def _stiffness_list(stiffnesses: Iterable[float]) -> list[float]:
    try:
        raw = list(stiffnesses)
    except TypeError:
        raise ValueError(
            f"stiffnesses must be an iterable of numbers, got {type(stiffnesses).__name__}"
        ) from None
    if not raw:
        raise ValueError("stiffnesses must hold at least one stiffness, got none")
    return [_checks.positive(f"stiffnesses[{i}]", value) for i, value in enumerate(raw)]
