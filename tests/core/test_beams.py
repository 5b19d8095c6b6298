"""Euler–Bernoulli beams against published roots, high-precision mpmath and hand-derived limits."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import quad

from sdofweb import beams
from sdofweb.beams import Beam

EPS = np.finfo(float).eps

# Published β_r L (Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1), 10 decimals.
PUBLISHED_ROOTS = {
    "clamped-free": [1.8751040687, 4.6940911330, 7.8547574382],
    "clamped-clamped": [4.7300407449, 7.8532046241],
    "free-free": [4.7300407449, 7.8532046241],
    "clamped-pinned": [3.9266023120],
}

# The frequency equations in mpmath, divided by cosh βL so that the residual test of findroot is
# meaningful at βL ~ 1000 (the roots are the same).
EQUATIONS = {
    "clamped-free": lambda x: mpmath.sech(x) + mpmath.cos(x),
    "clamped-clamped": lambda x: mpmath.sech(x) - mpmath.cos(x),
    "free-free": lambda x: mpmath.sech(x) - mpmath.cos(x),
    "clamped-pinned": lambda x: mpmath.sin(x) - mpmath.cos(x) * mpmath.tanh(x),
    "pinned-pinned": mpmath.sin,
}


# ... and the textbook mode shapes (cosh/cos/sinh/sin forms, unnormalised).
def _classical_shape(ends: str, lam: mpmath.mpf, xi: mpmath.mpf) -> mpmath.mpf:
    c, ch, s, sh = mpmath.cos, mpmath.cosh, mpmath.sin, mpmath.sinh
    if ends == "pinned-pinned":
        return s(xi)
    if ends == "clamped-free":
        sigma = (ch(lam) + c(lam)) / (sh(lam) + s(lam))
        return ch(xi) - c(xi) - sigma * (sh(xi) - s(xi))
    sigma = (ch(lam) - c(lam)) / (sh(lam) - s(lam))  # clamped-clamped, clamped-pinned, free-free
    if ends == "free-free":
        return ch(xi) + c(xi) - sigma * (sh(xi) + s(xi))
    return ch(xi) - c(xi) - sigma * (sh(xi) - s(xi))


def _mpmath_root(ends: str, guess: float) -> mpmath.mpf:
    with mpmath.workdps(40):
        return mpmath.findroot(EQUATIONS[ends], mpmath.mpf(guess))


@pytest.mark.parametrize("ends", sorted(PUBLISHED_ROOTS))
def test_roots_match_published_tables(ends):
    published = PUBLISHED_ROOTS[ends]
    roots = beams.beta_l_roots(ends, len(published))
    np.testing.assert_allclose(roots, published, rtol=0, atol=1e-10)


@pytest.mark.parametrize("ends", beams.END_CONDITIONS)
def test_roots_match_40_digit_mpmath_including_high_modes(ends):
    roots = beams.beta_l_roots(ends, 300)
    for r in [1, 2, 3, 4, 5, 10, 50, 299]:
        exact = _mpmath_root(ends, roots[r])
        assert abs(roots[r] - float(exact)) <= 2e-16 * float(exact), (ends, r)


def test_pinned_pinned_frequencies_are_n_pi_squared():
    beam = Beam(EI=2.5, mass_per_length=0.7, length=1.3, ends="pinned-pinned")
    n = np.arange(1, 21)
    expected = (n * math.pi) ** 2 * math.sqrt(2.5 / (0.7 * 1.3**4))
    np.testing.assert_allclose(beams.natural_frequencies(beam, 20), expected, rtol=1e-15)


def test_from_section_steel_strip():
    # A 300 mm steel ruler, 25 mm × 1 mm: EI = 0.41667 N·m², ρA = 0.19625 kg/m, so by hand
    # f1 = 1.8751² · √(EI/ρA) / (2π L²) = 3.51602 · 1.45709 / (2π · 0.09) = 9.0599 Hz.
    beam = Beam.from_section(
        E=200e9, I=0.025 * 0.001**3 / 12, rho=7850.0, A=0.025 * 0.001, length=0.3
    )
    assert beam.EI == pytest.approx(200e9 * 0.025e-9 / 12)
    assert beam.mass == pytest.approx(7850.0 * 0.025e-3 * 0.3)
    assert beams.natural_frequencies(beam, 1)[0] / (2 * math.pi) == pytest.approx(
        9.0599, rel=1e-4, abs=0
    )


def _gauss_legendre(length: float, nodes: int) -> tuple[np.ndarray, np.ndarray]:
    x, w = np.polynomial.legendre.leggauss(nodes)
    return (x + 1.0) * length / 2.0, w * length / 2.0


@pytest.mark.parametrize("ends", beams.END_CONDITIONS)
def test_modes_are_mass_orthonormal(ends):
    beam = Beam(EI=3.0, mass_per_length=1.7, length=2.0, ends=ends)
    x, w = _gauss_legendre(beam.length, 600)
    phi = beams.mode_shapes(beam, x, 60).phi
    gram = beam.mass_per_length * (phi * w) @ phi.T
    np.testing.assert_allclose(gram, np.eye(60), atol=1e-9)


def test_normalisation_by_adaptive_quadrature():
    beam = Beam(EI=1.0, mass_per_length=2.0, length=1.5, ends="clamped-free")
    for r, s in [(0, 0), (4, 4), (0, 1), (2, 5)]:

        def integrand(x, r=r, s=s):
            phi = beams.mode_shapes(beam, x, 6).phi
            return beam.mass_per_length * phi[r, 0] * phi[s, 0]

        value = quad(integrand, 0.0, beam.length, epsabs=1e-13, limit=200)[0]
        assert value == pytest.approx(1.0 if r == s else 0.0, abs=1e-9)


@given(EI=st.floats(1e-3, 1e6), rho_a=st.floats(1e-3, 1e3), length=st.floats(0.01, 100.0))
def test_normalisation_for_any_beam(EI, rho_a, length):
    beam = Beam(EI=EI, mass_per_length=rho_a, length=length, ends="free-free")
    x, w = _gauss_legendre(length, 80)
    phi = beams.mode_shapes(beam, x, 5).phi
    np.testing.assert_allclose(rho_a * (phi**2) @ w, 1.0, rtol=1e-11)
    rigid = beams.rigid_body_modes(beam, x)
    both = np.vstack([rigid, phi])
    np.testing.assert_allclose(rho_a * (both * w) @ both.T, np.eye(7), atol=1e-11)


@pytest.mark.parametrize("ends", beams.END_CONDITIONS)
@pytest.mark.parametrize("r", [1, 2, 5, 40])
def test_shapes_match_textbook_forms_in_high_precision(ends, r):
    beam = Beam(EI=1.0, mass_per_length=1.0, length=1.0, ends=ends)
    xs = [0.0, 0.123, 0.5, 0.77, 0.999, 1.0]
    shapes = beams.mode_shapes(beam, xs, r)
    lam_float = float(shapes.beta_l[r - 1])
    # cosh βx − cos βx cancels e^{βL}/2 down to one: carry enough digits to survive that. The
    # textbook forms have ∫₀ᴸ φ² dx = L (Blevins), sin βx has L/2; here L = ρA = 1.
    with mpmath.workdps(30 + int(lam_float / 2.3)):
        lam = mpmath.findroot(EQUATIONS[ends], mpmath.mpf(lam_float))
        norm = mpmath.sqrt(0.5) if ends == "pinned-pinned" else 1
        exact = [float(_classical_shape(ends, lam, lam * mpmath.mpf(x)) / norm) for x in xs]
    ours = shapes.phi[r - 1]
    sign = np.sign(ours @ exact)
    np.testing.assert_allclose(sign * ours, exact, atol=1e-11 * r)


LEFT_RIGHT_CONDITIONS = {"clamped": (0, 1), "pinned": (0, 2), "free": (2, 3)}


@pytest.mark.parametrize("ends", beams.END_CONDITIONS)
def test_boundary_conditions_hold(ends):
    beam = Beam(EI=1.0, mass_per_length=1.0, length=1.0, ends=ends)
    left, right = ends.split("-")
    for derivative in range(4):
        values = beams.mode_shapes(beam, [0.0, 1.0], 8, derivative=derivative)
        scale = values.beta_l**derivative  # a unit-size mode's derivative is about β^d
        if derivative in LEFT_RIGHT_CONDITIONS[left]:
            assert np.all(np.abs(values.phi[:, 0]) < 1e-11 * scale), (left, derivative)
        else:
            assert np.all(np.abs(values.phi[:, 0]) > 0.1 * scale), (left, derivative)
        if derivative in LEFT_RIGHT_CONDITIONS[right]:
            assert np.all(np.abs(values.phi[:, 1]) < 1e-11 * scale), (right, derivative)


@pytest.mark.parametrize("ends", beams.END_CONDITIONS)
def test_derivatives_agree_with_finite_differences(ends):
    beam = Beam(EI=1.0, mass_per_length=1.0, length=1.0, ends=ends)
    x = np.array([0.2, 0.45, 0.8])
    h = 1e-5
    for derivative in range(1, 4):
        lower = beams.mode_shapes(beam, x, 3, derivative=derivative - 1).phi
        upper_x = beams.mode_shapes(beam, x + h, 3, derivative=derivative - 1).phi
        lower_x = beams.mode_shapes(beam, x - h, 3, derivative=derivative - 1).phi
        exact = beams.mode_shapes(beam, x, 3, derivative=derivative).phi
        scale = np.abs(lower).max() * 8.0**derivative
        np.testing.assert_allclose((upper_x - lower_x) / (2 * h), exact, atol=1e-7 * scale)


def test_tip_mass_zero_gives_the_bare_cantilever():
    assert beams.tip_mass_beta_l(0.0) == pytest.approx(1.8751040687, abs=1e-10)
    assert beams.tip_mass_beta_l(1e-12) == pytest.approx(1.8751040687, abs=1e-10)
    beam = Beam(EI=4.0, mass_per_length=0.5, length=0.8)
    study = beams.tip_mass_study(beam, [0.0])
    expected = 1.8751040687**2 * math.sqrt(4.0 / (0.5 * 0.8**4))
    assert study.omega_exact[0] == pytest.approx(expected, rel=1e-10, abs=0)
    assert study.omega_massless_beam[0] == math.inf


@pytest.mark.parametrize("mass_ratio", [0.01, 0.3, 1.0, 10.0, 1e4])
def test_tip_mass_root_matches_mpmath(mass_ratio):
    def equation(x):
        c, ch, s, sh = mpmath.cos(x), mpmath.cosh(x), mpmath.sin(x), mpmath.sinh(x)
        return (1 + c * ch) + mass_ratio * x * (c * sh - s * ch)

    ours = beams.tip_mass_beta_l(mass_ratio)
    with mpmath.workdps(40):
        exact = float(mpmath.findroot(equation, mpmath.mpf(ours)))
    assert ours == pytest.approx(exact, rel=1e-14, abs=0)


def _tip_mass_root_by_mpmath(mass_ratio: float, guess: float) -> mpmath.mpf:
    with mpmath.workdps(80):
        mu = mpmath.mpf(mass_ratio)

        def equation(x):
            c, ch, s, sh = mpmath.cos(x), mpmath.cosh(x), mpmath.sin(x), mpmath.sinh(x)
            return (1 + c * ch) + mu * x * (c * sh - s * ch)

        return mpmath.findroot(equation, mpmath.mpf(guess))


@pytest.mark.parametrize("mass_ratio", [5e-324, 1e-300, 1e-20, 3.7e-17, 3.8e-17, 1e-16])
def test_a_vanishing_tip_mass_gives_the_bare_root(mass_ratio):
    # Below M/m_beam = 3.8e-17 brentq refused: "f(a) and f(b) must have different signs".
    ours = beams.tip_mass_beta_l(mass_ratio)
    exact = _tip_mass_root_by_mpmath(mass_ratio, 1.875)
    assert ours == pytest.approx(float(exact), rel=2 * EPS, abs=0)
    study = beams.tip_mass_study(Beam(EI=4.0, mass_per_length=0.5, length=0.8), [1e-20])
    assert study.omega_exact[0] == beams.tip_mass_study(Beam(4.0, 0.5, 0.8), [0.0]).omega_exact[0]


@pytest.mark.parametrize("mass_ratio", [0.0, 1e-3, 1.0, 10.0, 1e3, 1e6, 1e9, 1e12, 1e20])
def test_sdof_relative_error_matches_mpmath(mass_ratio):
    # √(3/(μ + 33/140)) / (β₁L)² − 1 with the root to 80 digits. It falls as 8e-4/μ²; as a
    # difference of the two frequencies it was rounding noise from μ = 1e6 on (−1.2e-16 at 1e9).
    beam = Beam(EI=1.0, mass_per_length=1.0, length=1.0)  # m_beam = 1 kg
    ours = float(beams.tip_mass_study(beam, [mass_ratio]).relative_error[0])
    root = _tip_mass_root_by_mpmath(mass_ratio, beams.tip_mass_beta_l(mass_ratio))
    with mpmath.workdps(80):
        exact = mpmath.sqrt(3 / (mpmath.mpf(mass_ratio) + mpmath.mpf(33) / 140)) / root**2 - 1
    assert ours == pytest.approx(float(exact), rel=8 * EPS, abs=0)


@pytest.mark.parametrize("tolerance", [1e-6, 1e-16, 1e-20])
def test_sdof_valid_from_a_tiny_tolerance(tolerance):
    # Judged by the frequencies' difference, 1e-16 gave M/m_beam = 7.0e6 (the error there is
    # 1.6e-17) and 1e-20 gave 7.1e6 (1.6e-17 again): rounding noise, not the estimate's error.
    ratio = beams.sdof_valid_from(tolerance)
    root = _tip_mass_root_by_mpmath(ratio, beams.tip_mass_beta_l(ratio))
    with mpmath.workdps(80):
        exact = mpmath.sqrt(3 / (mpmath.mpf(ratio) + mpmath.mpf(33) / 140)) / root**2 - 1
    assert float(exact) == pytest.approx(tolerance, rel=1e-9, abs=0)


def test_tip_mass_published_value():
    # Blevins table 8-8 (cantilever with tip mass): M/m_beam = 1 gives β1 L = 1.24792.
    assert beams.tip_mass_beta_l(1.0) == pytest.approx(1.24792, abs=1e-5)


def test_heavy_tip_mass_approaches_the_sdof_estimate():
    beam = Beam(EI=2.0, mass_per_length=0.3, length=1.1)
    ratios = np.array([1.0, 10.0, 100.0, 1e3, 1e5, 1e8])
    study = beams.tip_mass_study(beam, ratios * beam.mass)
    errors = np.abs(study.relative_error)
    assert np.all(np.diff(errors) < 0)
    assert errors[-1] < 1e-12
    # By hand: ω² → 3EI / (L³ (M + 33/140 m_beam)) as M / m_beam → ∞.
    heavy = ratios[-1] * beam.mass
    assert study.omega_exact[-1] == pytest.approx(
        math.sqrt(3 * 2.0 / (1.1**3 * (heavy + 33 / 140 * beam.mass))), rel=1e-12, abs=0
    )
    # And ignoring the beam's mass errs by about (33/140)/(2 M/m_beam) when M ≫ m_beam.
    massless_error = study.omega_massless_beam / study.omega_exact - 1.0
    assert massless_error[3] == pytest.approx(33 / 140 / 2 / 1e3, rel=1e-2, abs=0)


def test_sdof_estimate_is_rayleighs_at_zero_tip_mass():
    # Rayleigh's quotient with the static deflection shape: ω²ρA L⁴/EI = 3·140/33, above 1.8751⁴.
    study = beams.tip_mass_study(Beam(EI=1.0, mass_per_length=1.0, length=1.0), [0.0])
    assert study.relative_error[0] == pytest.approx(
        math.sqrt(3 * 140 / 33) / 1.8751040687**2 - 1, rel=1e-9, abs=0
    )
    assert 0.0146 < study.relative_error[0] < 0.0147


@pytest.mark.parametrize(
    ("ends", "x_out", "x_in", "flexibility"),
    [
        ("clamped-free", 1.0, 1.0, 1 / 3),  # L³/(3EI)
        ("clamped-free", 0.5, 1.0, 5 / 48),  # x²(3L − x)/(6EI) at x = L/2
        ("pinned-pinned", 0.5, 0.5, 1 / 48),  # L³/(48EI)
        ("clamped-clamped", 0.5, 0.5, 1 / 192),  # L³/(192EI)
    ],
)
def test_receptance_at_zero_frequency_is_the_static_flexibility(ends, x_out, x_in, flexibility):
    L, EI = 1.2, 3.0
    beam = Beam(EI=EI, mass_per_length=0.9, length=L, ends=ends)
    alpha = beams.receptance(beam, 0.0, x_out=x_out * L, x_in=x_in * L, zeta=0.02, n_modes=400)
    # The modal sum's tail beyond n modes is about 4 / (3π⁴ n³) · L³/EI: 2e-10 L³/EI at n = 400.
    assert alpha.real == pytest.approx(flexibility * L**3 / EI, abs=3e-10 * L**3 / EI)
    assert alpha.imag == 0.0


def test_receptance_at_first_resonance_is_the_first_mode():
    beam = Beam(EI=1.0, mass_per_length=1.0, length=1.0, ends="clamped-free")
    zeta = 1e-3
    omega_1 = beams.natural_frequencies(beam, 1)[0]
    alpha = beams.receptance(beam, omega_1, x_out=1.0, x_in=1.0, zeta=zeta, n_modes=50)
    # Tip φ1(L)² = 4/m for a cantilever; at resonance the first term is 4 / (2iζ ω1²).
    assert alpha == pytest.approx(4.0 / (2j * zeta * omega_1**2), rel=2e-3, abs=0)


def test_free_free_receptance_is_a_mass_line_at_low_frequency():
    beam = Beam(EI=1.0, mass_per_length=2.0, length=1.0, ends="free-free")
    omega = 1e-3 * beams.natural_frequencies(beam, 1)[0]
    alpha = beams.receptance(beam, omega, x_out=0.5, x_in=0.5, zeta=0.01, n_modes=20)
    assert alpha.real == pytest.approx(-1.0 / (beam.mass * omega**2), rel=1e-5, abs=0)


def test_undamped_receptance_is_infinite_exactly_at_resonance():
    beam = Beam(EI=1.0, mass_per_length=1.0, length=1.0, ends="pinned-pinned")
    omega = beams.natural_frequencies(beam, 2)
    alpha = beams.receptance(beam, omega, x_out=0.3, x_in=0.3, zeta=0.0, n_modes=5)
    assert np.all(np.isinf(alpha))


@pytest.mark.parametrize(
    ("call", "fragment"),
    [
        (lambda: beams.beta_l_roots("clamped-sliding", 3), "ends must be one of"),
        (lambda: beams.beta_l_roots("clamped-free", 0), "n must be between 1"),
        (lambda: beams.beta_l_roots("clamped-free", 2.5), "whole number"),
        (lambda: Beam(EI=-1.0, mass_per_length=1.0, length=1.0), "EI must be > 0"),
        (lambda: beams.mode_shapes(Beam(1, 1, 1), [1.5], 2), "x must lie in [0, 1.0] m"),
        (lambda: beams.mode_shapes(Beam(1, 1, 1), [0.5], 2, derivative=4), "derivative must be"),
        (lambda: beams.rigid_body_modes(Beam(1, 1, 1), [0.5]), "only a free-free beam"),
        (
            lambda: beams.receptance(Beam(1, 1, 1), 1.0, x_out=0.5, x_in=0.5, zeta=-0.1),
            "zeta must be >= 0",
        ),
        (
            lambda: beams.receptance(Beam(1, 1, 1), -1.0, x_out=0.5, x_in=0.5, zeta=0.1),
            "omega must be >= 0, got omega = -1.0",
        ),
        (
            lambda: beams.receptance(Beam(1, 1, 1, "free-free"), 0.0, x_out=0, x_in=0, zeta=0.1),
            "omega must be >= 1e-30 rad/s for a free-free beam",
        ),
        (lambda: beams.tip_mass_study(Beam(1, 1, 1, "pinned-pinned"), [1.0]), "clamped-free"),
        (lambda: beams.tip_mass_study(Beam(1, 1, 1), [-1.0]), "tip_mass must be finite and >= 0"),
    ],
)
def test_bad_input_names_what_to_fix(call, fragment):
    with pytest.raises(ValueError, match=None) as error:
        call()
    assert fragment in str(error.value)


def test_a_frequency_beyond_the_input_range_is_refused_by_name():
    # ω = 6.4e196 rad/s overflowed ω² in the modal denominators (a RuntimeWarning)
    beam = Beam(EI=1e-12, mass_per_length=1.0, length=1.0)
    with pytest.raises(ValueError, match=r"omega must be within ±1e\+30"):
        beams.receptance(beam, 6.360349966847885e196, x_out=5e-324, x_in=-0.0, zeta=-0.0)


def test_receptance_at_the_top_of_the_frequency_range_is_the_mass_line_of_its_modes():
    # ω ≫ every ω_r: each mode is a mass line −φ_r(L)²/ω², and a cantilever's mass-normalised
    # modes all have φ_r(L)² = 4/(ρA L) at the free end, so five modes give −20/(ρA L ω²).
    beam = Beam(EI=1.0, mass_per_length=2.0, length=0.5)
    alpha = beams.receptance(beam, 1e30, x_out=0.5, x_in=0.5, zeta=0.1, n_modes=5)
    assert complex(alpha).real == pytest.approx(-20.0 / (2.0 * 0.5 * 1e60), rel=1e-12, abs=0)


def test_a_free_free_frequency_whose_square_underflows_is_refused_by_name():
    # ω = 5e-324 rad/s: the rigid-body terms −φφ/ω² divided by zero
    beam = Beam(EI=1.0, mass_per_length=1.0, length=1.0, ends="free-free")
    with pytest.raises(ValueError, match="omega must be >= 1e-30 rad/s for a free-free beam"):
        beams.receptance(beam, 5e-324, x_out=0.0, x_in=1.0, zeta=0.0)
