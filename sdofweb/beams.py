"""Euler–Bernoulli beams: natural frequencies, mass-normalised mode shapes, tip mass and receptance.

A uniform beam of bending stiffness EI, mass per length ρA and length L vibrates in modes
φ_r(x) at ω_r = (β_r L)² √(EI / (ρA L⁴)), where β_r L is the r-th root of the frequency equation of
its end conditions. Every root is solved to float64 precision with a bracketed ``brentq`` on a form
that cannot overflow (cosh divided out), never read from a rounded table.

Mode shapes are written in the bounded basis

    φ(x) = a cos βx + b sin βx + c e^{−βx} + d e^{−β(L−x)},

which replaces the textbook cosh βx − cos βx − σ(sinh βx − sin βx): for high modes that form
subtracts two numbers of size e^{βL}/2 and loses all its digits, while every term here is at most
one in size. The coefficients are the null vector of the 4 × 4 boundary-condition matrix, and the
normalisation ∫ρA φ² dx = 1 uses the exact Gram matrix of the basis.

Free-free beams also have two rigid-body modes at ω = 0 (translation and rotation). The root,
frequency and mode-shape functions return the elastic modes only; :func:`receptance` adds the two
rigid-body modes for a free-free beam, because without them its low-frequency response is wrong.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from sdofweb import _checks, elements

__all__ = [
    "END_CONDITIONS",
    "MAX_MODES",
    "Beam",
    "ModeShapes",
    "TipMassStudy",
    "beta_l_roots",
    "mode_shapes",
    "natural_frequencies",
    "receptance",
    "rigid_body_modes",
    "sdof_valid_from",
    "tip_mass_beta_l",
    "tip_mass_study",
]

_EPS = float(np.finfo(np.float64).eps)

#: The supported end conditions, written "left-right" (x = 0 first, x = L second).
END_CONDITIONS = ("clamped-free", "pinned-pinned", "clamped-clamped", "clamped-pinned", "free-free")

#: The largest number of modes one call computes.
MAX_MODES = 500

# Which derivatives vanish at an end: clamped φ = φ' = 0, pinned φ = φ'' = 0, free φ'' = φ''' = 0.
_VANISHING_DERIVATIVES = {"clamped": (0, 1), "pinned": (0, 2), "free": (2, 3)}


def _sech(x: float) -> float:
    """1 / cosh x without overflow, for x >= 0."""
    decay = math.exp(-x)
    return 2.0 * decay / (1.0 + decay * decay)


def _cantilever_equation(x: float) -> tuple[float, float]:
    # 1 + cos x cosh x = 0, divided by cosh x; and its x-derivative.
    sech = _sech(x)
    return math.cos(x) + sech, -math.sin(x) - sech * math.tanh(x)


def _clamped_clamped_equation(x: float) -> tuple[float, float]:
    # 1 − cos x cosh x = 0, divided by −cosh x; the same equation holds for free-free.
    sech = _sech(x)
    return math.cos(x) - sech, -math.sin(x) + sech * math.tanh(x)


def _clamped_pinned_equation(x: float) -> tuple[float, float]:
    # tan x = tanh x, written as sin x − cos x tanh x = 0.
    tanh = math.tanh(x)
    value = math.sin(x) - math.cos(x) * tanh
    return value, math.cos(x) * tanh * tanh + math.sin(x) * tanh


def _bracketed_root(equation, lower: float, upper: float) -> float:
    """A root of ``equation`` (value, slope) in [lower, upper], to the last bit.

    ``brentq`` stops within 4 ulp; one Newton step from there lands on the correctly rounded root
    whenever the slope is of order one, as it is for every equation here.
    """
    root = brentq(lambda x: equation(x)[0], lower, upper, xtol=1e-300, rtol=4 * _EPS)
    value, slope = equation(root)
    return root - value / slope


# π as the sum of a 25-bit head, a 23-bit tail (together math.pi) and the rounding error of math.pi.
_PI_HEAD = float.fromhex("0x1.921fb5p+1")
_PI_TAIL = math.pi - _PI_HEAD
_PI_ERROR = 1.2246467991473532e-16


def _multiples_of_pi(order: np.ndarray) -> np.ndarray:
    """r π correctly rounded, whole r < 2**26 (the plain product r · math.pi can miss by 1 ulp)."""
    head, tail = order * _PI_HEAD, order * _PI_TAIL  # both exact: at most 53 significant bits
    total = head + tail
    return total + (((head - total) + tail) + order * _PI_ERROR)


def _check_ends(ends: object) -> str:
    if ends not in END_CONDITIONS:
        raise ValueError(f"ends must be one of {', '.join(END_CONDITIONS)}; got {ends!r}")
    return str(ends)


def _check_count(name: str, n: object) -> int:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise ValueError(f"{name} must be a whole number of modes, got {n!r}")
    if not 1 <= n <= MAX_MODES:
        raise ValueError(f"{name} must be between 1 and {MAX_MODES}, got {n!r}")
    return int(n)


def beta_l_roots(ends: str, n: int) -> np.ndarray:
    """The first ``n`` roots β_r L of a beam's frequency equation (elastic modes only).

    Parameters
    ----------
    ends : str
        One of :data:`END_CONDITIONS`.
    n : int
        Number of roots, 1 to :data:`MAX_MODES`.

    Returns
    -------
    numpy.ndarray
        The dimensionless roots, increasing, shape (n,). Pinned-pinned: exactly rπ. Clamped-free:
        cos βL cosh βL = −1, the r-th root in ((r − 1)π, rπ). Clamped-clamped and free-free:
        cos βL cosh βL = 1, the r-th positive root in (rπ, (r + 1)π). Clamped-pinned:
        tan βL = tanh βL, the r-th positive root in (rπ, (r + ½)π). Free-free excludes the
        double root βL = 0 of the two rigid-body modes.

    Raises
    ------
    ValueError
        If ``ends`` is unknown or ``n`` is not a whole number in range.
    """
    ends = _check_ends(ends)
    n = _check_count("n", n)
    order = np.arange(1.0, n + 1.0)
    if ends == "pinned-pinned":
        return _multiples_of_pi(order)
    if ends == "clamped-free":
        equation, lower, upper = _cantilever_equation, order - 1.0, order
    elif ends == "clamped-pinned":
        equation, lower, upper = _clamped_pinned_equation, order, order + 0.5
    else:
        equation, lower, upper = _clamped_clamped_equation, order, order + 1.0
    return np.array(
        [
            _bracketed_root(equation, lo * math.pi, hi * math.pi)
            for lo, hi in zip(lower, upper, strict=True)
        ]
    )


@dataclass(frozen=True)
class Beam:
    """A uniform Euler–Bernoulli beam.

    Parameters
    ----------
    EI : float
        Bending stiffness E·I in N·m², > 0.
    mass_per_length : float
        ρA in kg/m, > 0.
    length : float
        L in m, > 0.
    ends : str
        End conditions at x = 0 and x = L, one of :data:`END_CONDITIONS`.

    Raises
    ------
    ValueError
        If a parameter is not finite and positive, or ``ends`` is unknown.
    """

    EI: float
    mass_per_length: float
    length: float
    ends: str = "clamped-free"

    def __post_init__(self) -> None:
        object.__setattr__(self, "EI", _checks.positive("EI", self.EI))
        object.__setattr__(
            self, "mass_per_length", _checks.positive("mass_per_length", self.mass_per_length)
        )
        object.__setattr__(self, "length", _checks.positive("length", self.length))
        object.__setattr__(self, "ends", _check_ends(self.ends))
        if not (math.isfinite(self.frequency_scale) and self.frequency_scale > 0.0):
            raise ValueError(
                f"EI = {self.EI!r}, mass_per_length = {self.mass_per_length!r} and "
                f"length = {self.length!r} give a frequency scale outside float64"
            )

    @classmethod
    def from_section(
        cls,
        *,
        E: float,
        I: float,  # noqa: E741 (I: second moment of area)
        rho: float,
        A: float,
        length: float,
        ends: str = "clamped-free",
    ) -> Beam:
        """Build a beam from its material and cross-section.

        Parameters
        ----------
        E : float
            Young's modulus in Pa, > 0.
        I : float
            Second moment of area of the section in m⁴, > 0.
        rho : float
            Density in kg/m³, > 0.
        A : float
            Cross-section area in m², > 0.
        length : float
            Length in m, > 0.
        ends : str
            One of :data:`END_CONDITIONS`.

        Returns
        -------
        Beam
            With EI = E·I in N·m² and mass_per_length = ρA in kg/m.
        """
        return cls(
            EI=_checks.positive("E", E) * _checks.positive("I", I),
            mass_per_length=_checks.positive("rho", rho) * _checks.positive("A", A),
            length=length,
            ends=ends,
        )

    @property
    def mass(self) -> float:
        """Total mass ρA L of the beam, in kg."""
        return self.mass_per_length * self.length

    @property
    def frequency_scale(self) -> float:
        """√(EI / (ρA L⁴)) in rad/s: ω_r is (β_r L)² times this."""
        return math.sqrt(self.EI / self.mass_per_length) / (self.length * self.length)


def natural_frequencies(beam: Beam, n: int) -> np.ndarray:
    """The first ``n`` elastic natural frequencies ω_r = (β_r L)² √(EI / (ρA L⁴)).

    Parameters
    ----------
    beam : Beam
        The beam.
    n : int
        Number of modes, 1 to :data:`MAX_MODES`.

    Returns
    -------
    numpy.ndarray
        Circular frequencies in rad/s, increasing, shape (n,); free-free beams exclude the two
        rigid-body modes at 0 rad/s.
    """
    return beta_l_roots(beam.ends, n) ** 2 * beam.frequency_scale


@dataclass(frozen=True)
class ModeShapes:
    """Mass-normalised mode shapes sampled along a beam.

    Attributes
    ----------
    x : numpy.ndarray
        Positions along the beam in m, shape (p,).
    beta_l : numpy.ndarray
        The dimensionless roots β_r L, shape (n,).
    omega : numpy.ndarray
        Natural frequencies in rad/s, shape (n,).
    phi : numpy.ndarray
        φ_r(x) in 1/√kg (or its ``derivative``-th x-derivative, in 1/(√kg · m^derivative)),
        shape (n, p), with ∫₀ᴸ ρA φ_r φ_s dx = δ_rs. Signs are fixed so that the first
        non-zero of φ(0), φ'(0), φ''(0), φ'''(0) is positive.
    derivative : int
        Which derivative ``phi`` holds: 0 (shape), 1 (slope), 2 (curvature, bending moment / EI)
        or 3 (shear force / EI).
    """

    x: np.ndarray
    beta_l: np.ndarray
    omega: np.ndarray
    phi: np.ndarray
    derivative: int

    def __post_init__(self) -> None:
        for name in ("x", "beta_l", "omega", "phi"):
            getattr(self, name).flags.writeable = False


def _basis(xi: np.ndarray, lam: float, derivative: int) -> np.ndarray:
    """Basis cos ξ, sin ξ, e^{−ξ}, e^{ξ−λ} and its ξ-derivative, shape (4,) + xi.shape."""
    # d-th derivatives: cos ξ → cos(ξ + dπ/2) and sin ξ → sin(ξ + dπ/2) cycle through these four.
    cycle = [np.cos(xi), -np.sin(xi), -np.cos(xi), np.sin(xi)]
    return np.stack(
        [
            cycle[derivative % 4],
            cycle[(derivative + 3) % 4],
            (-1.0) ** derivative * np.exp(-xi),
            np.exp(xi - lam),
        ]
    )


def _gram(lam: float) -> np.ndarray:
    """∫₀^λ u_i u_j dξ for the basis of :func:`_basis`, in closed form."""
    cos, sin, decay = math.cos(lam), math.sin(lam), math.exp(-lam)
    g = np.empty((4, 4))
    g[0, 0] = lam / 2.0 + math.sin(2.0 * lam) / 4.0
    g[1, 1] = lam / 2.0 - math.sin(2.0 * lam) / 4.0
    g[0, 1] = sin * sin / 2.0
    g[2, 2] = g[3, 3] = -math.expm1(-2.0 * lam) / 2.0
    g[2, 3] = lam * decay
    g[0, 2] = (decay * (sin - cos) + 1.0) / 2.0
    g[1, 2] = (1.0 - decay * (sin + cos)) / 2.0
    g[0, 3] = (cos + sin - decay) / 2.0
    g[1, 3] = (sin - cos + decay) / 2.0
    return np.triu(g) + np.triu(g, 1).T


def _mode_coefficients(ends: str, lam: float, mass: float) -> np.ndarray:
    """Coefficients (a, b, c, d) of one mass-normalised mode with β L = ``lam``."""
    left, right = ends.split("-")
    rows = [_basis(np.array(0.0), lam, order) for order in _VANISHING_DERIVATIVES[left]]
    rows += [_basis(np.array(lam), lam, order) for order in _VANISHING_DERIVATIVES[right]]
    coefficients = np.linalg.svd(np.array(rows))[2][-1]
    at_left_end = np.array([coefficients @ _basis(np.array(0.0), lam, order) for order in range(4)])
    leading = at_left_end[np.argmax(np.abs(at_left_end) > 1e-8 * np.abs(at_left_end).max())]
    coefficients = np.copysign(1.0, leading) * coefficients
    # ∫ρA φ² dx = ρA (L/λ) cᵀ G c = 1, with ρA L the beam mass.
    return coefficients / math.sqrt(mass / lam * (coefficients @ _gram(lam) @ coefficients))


def _positions(beam: Beam, x: ArrayLike) -> np.ndarray:
    try:
        array = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"x must be positions in m, got {type(x).__name__}") from None
    if array.size > _checks.MAX_VALUES:
        raise ValueError(f"x must have at most {_checks.MAX_VALUES} values, got {array.size}")
    if not np.all(np.isfinite(array)) or (
        array.size and (array.min() < 0.0 or array.max() > beam.length)
    ):
        raise ValueError(f"x must lie in [0, {beam.length!r}] m (on the beam), got values outside")
    return array


def mode_shapes(beam: Beam, x: ArrayLike, n: int, *, derivative: int = 0) -> ModeShapes:
    """The first ``n`` mass-normalised elastic mode shapes φ_r(x), or their x-derivatives.

    Parameters
    ----------
    beam : Beam
        The beam.
    x : array_like
        Positions in m within [0, L], any shape (flattened to one dimension).
    n : int
        Number of modes, 1 to :data:`MAX_MODES`.
    derivative : int
        0 for φ, 1 for φ', 2 for φ'', 3 for φ'''.

    Returns
    -------
    ModeShapes
        With ``phi`` of shape (n, x.size), ∫ρA φ_r² dx = 1 (φ in 1/√kg). Free-free beams exclude
        the rigid-body modes; see :func:`rigid_body_modes`.

    Raises
    ------
    ValueError
        If x leaves the beam, or ``n`` or ``derivative`` is out of range.
    """
    if derivative not in (0, 1, 2, 3):
        raise ValueError(f"derivative must be 0, 1, 2 or 3, got {derivative!r}")
    positions = _positions(beam, x).ravel()
    beta_l = beta_l_roots(beam.ends, n)
    phi = np.empty((beta_l.size, positions.size))
    for r, lam in enumerate(beta_l):
        beta = lam / beam.length
        coefficients = _mode_coefficients(beam.ends, float(lam), beam.mass)
        phi[r] = beta**derivative * (
            coefficients @ _basis(beta * positions, float(lam), derivative)
        )
    omega = beta_l**2 * beam.frequency_scale
    return ModeShapes(x=positions, beta_l=beta_l, omega=omega, phi=phi, derivative=derivative)


def rigid_body_modes(beam: Beam, x: ArrayLike) -> np.ndarray:
    """The two mass-normalised rigid-body modes of a free-free beam (both at ω = 0).

    Parameters
    ----------
    beam : Beam
        A free-free beam.
    x : array_like
        Positions in m within [0, L].

    Returns
    -------
    numpy.ndarray
        Shape (2, x.size) in 1/√kg: translation 1/√(ρA L) and rotation about the centre
        (x − L/2) √(12 / (ρA L³)); both satisfy ∫ρA φ² dx = 1 and are orthogonal to the
        elastic modes.

    Raises
    ------
    ValueError
        If the beam is not free-free or x leaves the beam.
    """
    if beam.ends != "free-free":
        raise ValueError(f"only a free-free beam has rigid-body modes; this beam is {beam.ends}")
    positions = _positions(beam, x).ravel()
    translation = np.full(positions.size, 1.0 / math.sqrt(beam.mass))
    rotation = (positions - beam.length / 2.0) * math.sqrt(12.0 / (beam.mass * beam.length**2))
    return np.stack([translation, rotation])


def receptance(
    beam: Beam,
    omega: ArrayLike,
    *,
    x_out: float,
    x_in: float,
    zeta: float,
    n_modes: int = 30,
) -> np.ndarray:
    """Receptance X(x_out)/F(x_in) of the beam by modal superposition, in m/N.

    α(ω) = Σ_r φ_r(x_out) φ_r(x_in) / (ω_r² − ω² + 2iζ ω_r ω), the same sign convention as
    :func:`sdofweb.frequency_response` (H = 1 / (k − mω² + icω)). A free-free beam adds its two
    rigid-body modes (ω_r = 0, terms −φ(x_out) φ(x_in) / ω²).

    Parameters
    ----------
    beam : Beam
        The beam.
    omega : array_like
        Circular frequencies in rad/s, 0 to 1e30 (``_checks.MAX_MAGNITUDE``); 1e-30 to 1e30
        for a free-free beam, whose rigid-body terms divide by ω². Any shape.
    x_out : float
        Where the displacement is read, in m within [0, L].
    x_in : float
        Where the harmonic force acts, in m within [0, L].
    zeta : float
        Modal damping ratio of every elastic mode (dimensionless), >= 0.
    n_modes : int
        Number of elastic modes in the sum, 1 to :data:`MAX_MODES`. The static flexibility
        converges like 1/n³, the response near the first resonances far faster.

    Returns
    -------
    numpy.ndarray
        Complex receptance in m/N, shaped like ``omega``. With ζ = 0, exactly at a natural
        frequency, it is complex infinity.

    Raises
    ------
    ValueError
        If a frequency is negative, beyond 1e30 rad/s or not finite (or below 1e-30 rad/s for a
        free-free beam), a position leaves the beam, ζ < 0, or ``n_modes`` is out of range.
    """
    zeta = _checks.non_negative("zeta", zeta)
    x_out = _checks.finite("x_out", x_out)
    x_in = _checks.finite("x_in", x_in)
    frequencies = _checks.frequency_array(omega)
    if beam.ends == "free-free" and frequencies.size and frequencies.min() < _checks.MIN_POSITIVE:
        raise ValueError(
            f"omega must be >= {_checks.MIN_POSITIVE:g} rad/s for a free-free beam (a free body "
            f"has no static stiffness), got omega = {float(frequencies.min())!r}"
        )
    shapes = mode_shapes(beam, [x_out, x_in], n_modes)
    numerators = shapes.phi[:, 0] * shapes.phi[:, 1]
    w = frequencies[..., np.newaxis]
    denominators = (shapes.omega**2 - w * w) + 2j * zeta * shapes.omega * w
    with np.errstate(divide="ignore", invalid="ignore"):
        terms = numerators / denominators
    terms = np.where(denominators == 0, complex(np.inf, 0.0), terms)
    result = terms.sum(axis=-1)
    if beam.ends == "free-free":
        rigid = rigid_body_modes(beam, [x_out, x_in])
        result = result - (rigid[:, 0] @ rigid[:, 1]) / (frequencies * frequencies)
    return result


def _cantilever_series(x: float) -> tuple[float, float]:
    """1 + cos x cosh x and cos x sinh x − sin x cosh x by their Taylor series, for 0 <= x <= 2.

    cos x cosh x = Σ (−4)^k x^{4k} / (4k)! and cos x sinh x − sin x cosh x =
    −4 Σ (−4)^k x^{4k+3} / (4k+3)!. Twelve terms reach float64 precision for x <= 2, and the
    series do not cancel at small x, where the second function is −(2/3)x³ and the direct form
    subtracts two numbers near x.
    """
    x4 = x**4
    plain, skew = 1.0, 0.0
    term_even, term_odd = 1.0, -2.0 * x**3 / 3.0
    for k in range(1, 13):
        plain += term_even
        skew += term_odd
        term_even *= -4.0 * x4 / ((4 * k - 3) * (4 * k - 2) * (4 * k - 1) * (4 * k))
        term_odd *= -4.0 * x4 / ((4 * k) * (4 * k + 1) * (4 * k + 2) * (4 * k + 3))
    return plain, skew


def tip_mass_beta_l(mass_ratio: float) -> float:
    """The first root β₁L of a cantilever carrying a point mass M at its free end.

    Solves (1 + cos βL cosh βL) + (M/m_beam) βL (cos βL sinh βL − sin βL cosh βL) = 0 on
    (0, 1.8751...], scaled by 1 + M/m_beam so that huge ratios stay in range. The tip mass is
    a point mass without rotary inertia.

    Parameters
    ----------
    mass_ratio : float
        M / m_beam, the tip mass over the beam mass ρA L (dimensionless), >= 0.

    Returns
    -------
    float
        β₁L (dimensionless); 1.8751040687... at M = 0, tending to (3 m_beam / M)^{1/4} as M grows.
    """
    mu = _checks.non_negative("mass_ratio", mass_ratio)
    bare = float(beta_l_roots("clamped-free", 1)[0])

    def equation(x: float) -> float:
        plain, skew = _cantilever_series(x)
        return plain / (1.0 + mu) + (mu / (1.0 + mu)) * x * skew

    # The equation is positive at 0 and, for M > 0, negative at the bare root; where it does not
    # come out negative there (M/m_beam below about 4e-17) the root is the bare one to rounding.
    if not equation(bare) < 0.0:
        return bare
    return brentq(equation, 0.0, bare, xtol=1e-300, rtol=4 * _EPS)


def _rayleigh_excess_coefficients(terms: int = 14) -> tuple[float, ...]:
    """Coefficients of y², y³, ... in N(y) = A(y) + (3 − (33/140) y) B(y), y = (βL)⁴.

    A = 1 + cos βL cosh βL = 2 + Σ_{k>=1} (−4)^k y^k/(4k)! and
    B = (cos βL sinh βL − sin βL cosh βL)/(βL)³ = Σ_{k>=0} (−4)^{k+1} y^k/(4k+3)!, in exact
    rationals: the coefficients of 1 and y vanish (Rayleigh's 33/140 is exact to first order in
    m_beam/M), so N's series starts at y².
    """
    a = [Fraction(2)] + [Fraction((-4) ** k, math.factorial(4 * k)) for k in range(1, terms)]
    b = [Fraction((-4) ** (k + 1), math.factorial(4 * k + 3)) for k in range(terms)]
    shifted = [Fraction(0), *b[:-1]]
    excess = [
        a_k + 3 * b_k - Fraction(33, 140) * s_k for a_k, b_k, s_k in zip(a, b, shifted, strict=True)
    ]
    return tuple(float(c) for c in excess[2:])


_RAYLEIGH_EXCESS = _rayleigh_excess_coefficients()


def _sdof_relative_error(beta_l: float) -> float:
    """√(k/m_eff)/ω_exact − 1 at the root βL of the tip-mass equation, without cancellation.

    With y = (βL)⁴ and A, B as in :func:`_rayleigh_excess_coefficients`, the root's mass ratio is
    μ = −A/(yB), so (ω_sdof/ω_exact)² = 3/((μ + 33/140) y) = 1 + N/D with D = (33/140) y B − A.
    N is summed from its exact series, so the error keeps its relative precision where the two
    frequencies agree to many digits (about 8e-4 (m_beam/M)² for a heavy tip mass).
    """
    y = beta_l**4
    plain, skew = _cantilever_series(beta_l)
    excess = 0.0
    for coefficient in reversed(_RAYLEIGH_EXCESS):
        excess = excess * y + coefficient
    ratio_minus_one = excess * y * y / ((33.0 / 140.0) * y * (skew / beta_l**3) - plain)
    return ratio_minus_one / (math.sqrt(1.0 + ratio_minus_one) + 1.0)


@dataclass(frozen=True)
class TipMassStudy:
    """The first natural frequency of a cantilever with a tip mass, exact and one-degree-of-freedom.

    Attributes
    ----------
    tip_mass : numpy.ndarray
        Tip masses M in kg.
    mass_ratio : numpy.ndarray
        M / m_beam (dimensionless).
    omega_exact : numpy.ndarray
        First natural frequency from the exact frequency equation, in rad/s.
    omega_sdof : numpy.ndarray
        √(k / m_eff) with k = 3EI/L³ and m_eff = M + (33/140) m_beam, in rad/s.
    omega_massless_beam : numpy.ndarray
        √(k / M), the estimate that ignores the beam's mass, in rad/s (infinite at M = 0).
    relative_error : numpy.ndarray
        (omega_sdof − omega_exact) / omega_exact (dimensionless): +1.46 % at M = 0, → 0 as M grows
        (about 8e-4 (m_beam/M)², computed to full relative precision, not as a difference).
    """

    tip_mass: np.ndarray
    mass_ratio: np.ndarray
    omega_exact: np.ndarray
    omega_sdof: np.ndarray
    omega_massless_beam: np.ndarray
    relative_error: np.ndarray

    def __post_init__(self) -> None:
        for name in self.__dataclass_fields__:
            getattr(self, name).flags.writeable = False


def tip_mass_study(beam: Beam, tip_mass: ArrayLike) -> TipMassStudy:
    """Compare the exact first frequency of a cantilever with a tip mass against the SDOF model.

    Parameters
    ----------
    beam : Beam
        A clamped-free beam.
    tip_mass : array_like
        Tip masses M in kg, >= 0, one-dimensional (a scalar gives one entry).

    Returns
    -------
    TipMassStudy
        Exact and estimated frequencies and the estimate's relative error for each M.

    Raises
    ------
    ValueError
        If the beam is not clamped-free or a tip mass is negative or not finite.
    """
    if beam.ends != "clamped-free":
        raise ValueError(f"a tip mass needs a clamped-free beam; this beam is {beam.ends}")
    masses = np.atleast_1d(_checks.finite_array("tip_mass", tip_mass, "numbers in kg")).ravel()
    if masses.size > _checks.MAX_COUNT:
        raise ValueError(
            f"tip_mass must have at most {_checks.MAX_COUNT} values, got {masses.size}"
        )
    if masses.size and masses.min() < 0.0:
        raise ValueError(f"tip_mass must be finite and >= 0 kg, got {float(masses.min())!r}")
    ratio = masses / beam.mass
    roots = [tip_mass_beta_l(float(mu)) for mu in ratio]
    exact = np.array(roots) ** 2 * beam.frequency_scale
    # E·I enters the static stiffness 3EI/L³ only as a product.
    k = elements.cantilever_stiffness(beam.EI, 1.0, beam.length)
    effective = [elements.effective_mass(float(mass), beam.mass, "cantilever") for mass in masses]
    sdof = np.sqrt(k / np.array(effective))
    with np.errstate(divide="ignore"):  # √k/√M, not √(k/M): k/M can pass float64 for tiny M
        massless = math.sqrt(k) / np.sqrt(masses)
    return TipMassStudy(
        tip_mass=masses,
        mass_ratio=ratio,
        omega_exact=exact,
        omega_sdof=sdof,
        omega_massless_beam=massless,
        relative_error=np.array([_sdof_relative_error(root) for root in roots]),
    )


def sdof_valid_from(tolerance: float, *, massless_beam: bool = False) -> float:
    """The tip-mass ratio M/m_beam from which a one-degree-of-freedom estimate is good enough.

    The relative error of :func:`tip_mass_study`'s estimates depends on M/m_beam alone (the beam's
    EI, ρA and L scale both frequencies alike) and falls as M grows, so beyond the ratio returned
    the estimate's error stays within ``tolerance``.

    Parameters
    ----------
    tolerance : float
        Largest acceptable relative error of the first frequency (dimensionless, e.g. 0.01), > 0.
    massless_beam : bool
        Judge √(k/M), which ignores the beam's mass, instead of √(k/m_eff) with
        m_eff = M + (33/140) m_beam.

    Returns
    -------
    float
        M/m_beam (dimensionless); 0.0 when the estimate is within ``tolerance`` even without a tip
        mass (√(k/m_eff) is +1.46 % off at M = 0).

    Raises
    ------
    ValueError
        If ``tolerance`` is not finite and > 0.
    """
    tolerance = _checks.positive("tolerance", tolerance)
    unit = Beam(EI=1.0, mass_per_length=1.0, length=1.0)  # m_beam = 1 kg, so M is M/m_beam

    def excess(log_ratio: float) -> float:
        study = tip_mass_study(unit, math.exp(log_ratio))
        if massless_beam:
            return float(study.omega_massless_beam[0] / study.omega_exact[0] - 1.0) - tolerance
        return float(study.relative_error[0]) - tolerance

    if not massless_beam and float(tip_mass_study(unit, 0.0).relative_error[0]) <= tolerance:
        return 0.0
    low, high = math.log(1e-12), 0.0
    while excess(high) > 0.0:
        low, high = high, high + 4.0
        if high > 700.0:
            raise ValueError(f"tolerance = {tolerance!r} is too small to reach in float64")
    if excess(low) <= 0.0:
        return 0.0
    return math.exp(brentq(excess, low, high, xtol=1e-13, rtol=4 * _EPS))
