"""Accuracy of the core against a 60-digit mpmath reference, and limits derived by hand.

The reference (tests/reference.py) writes the textbook closed forms in high precision; it shares
no code with sdofweb. Errors are normwise: max|err| / max|ref| over the time window, for each of
x, v and a.
The worst case is printed (``pytest -s``) and shown in the terminal summary.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mpmath
import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from reference import DIGITS, System, condition, normwise_error, receptance, reference, solution

from sdofweb import (
    Oscillator,
    amplification,
    forced_response,
    free_response,
    frequency_response,
    phase_lag,
)
from sdofweb.frequency import RESONANCE_ULPS

EPS = np.finfo(np.float64).eps
TOLERANCE = 1e-12  # worst normwise relative error allowed against the reference, in any case
# Each case is also held to what float64 achieves on it: sin, cos and exp of a rounded phase Ωt
# err by about ε Ωt (the floor of float64 itself), so the floor of a response y is
# ε max_t (1 + Ωt)|y(t)| / max_t |y(t)| normwise, Ω = max(ωn, ω) (phase_floor). Measured here
# (2 cores, numpy 2.4.6): worst error / floor 1.9 total, 2.2 steady, 2.6 transient, 0.83 in the
# near-resonance branch (ζ <= 1e-10, β within 1e-9 of 1), with medians 0.2 to 0.5. PHASE_ROUNDINGS
# holds every case to 10 times its floor: 4x the worst, 12x near resonance, where a 50x loss fails.
PHASE_ROUNDINGS = 10.0

ZETAS = (0.0, 1e-10, 0.3, 1.0 - 1e-12, 1.0, 1.0 + 1e-12, 2.0, 10.0)
BETAS = (0.001, 0.5, 1.0 - 1e-9, 1.0, 1.0 + 1e-9, 3.0, 10.0)
# (m, k): unit values; an irrational ωn with c² ≠ 4mk in exact arithmetic at "ζ = 1";
# a stiff light system where ωn = 200, c_critical = 25 and k = mωn² are exact in float64.
SYSTEMS = ((1.0, 1.0), (3.0, 7.0), (0.0625, 2500.0))
NATURAL_PERIODS = 20.5


def sample_times(end: float, scattered: int = 40) -> tuple[float, ...]:
    """t = 0, five early times, ``scattered`` pseudo-random times in (0, end), and ``end`` (s)."""
    inside = np.random.default_rng(20261213).uniform(0.0, end, scattered)
    early = end * np.geomspace(1e-6, 1e-2, 5)
    return tuple(np.unique(np.concatenate(([0.0], early, inside, [end]))).tolist())


@dataclass(frozen=True)
class Case:
    """One accuracy case: a system, its sample times, and whether it is driven."""

    label: str
    system: System
    times: tuple[float, ...]

    @property
    def forced(self) -> bool:
        return self.system.P0 != 0.0

    def oscillator(self) -> Oscillator:
        return Oscillator(m=self.system.m, c=self.system.c, k=self.system.k)

    def computed(self):
        """The core's response at the case's times."""
        s, t = self.system, np.array(self.times)
        if self.forced:
            return forced_response(self.oscillator(), P0=s.P0, omega=s.omega, t=t, x0=s.x0, v0=s.v0)
        return free_response(self.oscillator(), x0=s.x0, v0=s.v0, t=t)


def make_case(m: float, k: float, zeta: float, beta: float | None, window: str = "long") -> Case:
    """x0 = 0.3 m, v0 = −0.7 ωn m/s, P0 = 0.8 k N; the window in s is one of WINDOWS."""
    omega_n = math.sqrt(k / m)
    c = 2.0 * zeta * math.sqrt(k * m)
    x0, v0 = 0.3, -0.7 * omega_n
    if beta is None:
        system = System(m=m, c=c, k=k, x0=x0, v0=v0)
        label = f"m={m:g} k={k:g} zeta={zeta!r} free"
    else:
        system = System(m=m, c=c, k=k, x0=x0, v0=v0, P0=0.8 * k, omega=beta * omega_n)
        label = f"m={m:g} k={k:g} zeta={zeta!r} beta={beta!r}"
    fastest = max(omega_n * (zeta + math.sqrt(max(zeta * zeta - 1.0, 0.0))), system.omega, omega_n)
    end = {
        "long": NATURAL_PERIODS * 2.0 * math.pi / omega_n,
        "short": 0.99 / fastest,  # every root and iω times t stays below 1
        "two periods": 4.0 * math.pi / omega_n,
    }[window]
    if window != "long":
        label += f" window={window}"
    return Case(label, system, sample_times(end, 40 if window == "long" else 20))


CASES = [
    make_case(m, k, zeta, beta) for m, k in SYSTEMS for zeta in ZETAS for beta in (None, *BETAS)
]
# Short windows take other branches of the core (series, cancelling parts): not required, but cheap.
CASES += [
    make_case(3.0, 7.0, zeta, beta, window)
    for window in ("short", "two periods")
    for zeta in ZETAS
    for beta in (None, *BETAS)
]


def well_conditioned(case: Case) -> bool:
    """Whether the steady state itself is well conditioned: (k + mω² + cω)|H| <= 1e4."""
    s = case.system
    return condition(s.m, s.c, s.k, s.omega) <= 1e4


# Next to undamped resonance (ζ <= 1e-10, |β − 1| <= 1e-9) H changes by O(1) under one rounding
# of ω, so no float64 steady state can be accurate there; the total response still is.
STEADY_CASES = [case for case in CASES if case.forced and well_conditioned(case)]


def phase_floor(case: Case, parts: list[np.ndarray], scale: float) -> float:
    """ε max_t (1 + Ωt) Σ|part(t)| / scale: the error of evaluating ``parts`` at phases Ωt that
    were each rounded once, relative to ``scale``; Ω = max(ωn, ω) in rad/s."""
    s = case.system
    weight = 1.0 + max(math.sqrt(s.k / s.m), s.omega) * np.array(case.times)
    size = np.max(weight * np.sum(np.abs(parts), axis=0))
    return float(EPS * size / scale) if scale > 0.0 else 0.0


def beyond_floor(errors: dict[str, float], floors: dict[str, float]) -> dict[str, float]:
    """The quantities whose error exceeds min(TOLERANCE, PHASE_ROUNDINGS × floor), with it."""
    return {
        q: error
        for q, error in errors.items()
        if not error <= min(TOLERANCE, PHASE_ROUNDINGS * floors[q])
    }


@pytest.fixture(scope="module")
def worst(accuracy_report):
    """Collects the worst error per check and prints it when the module ends."""
    found: dict[str, tuple[float, str]] = {}
    yield found
    for check, (error, where) in sorted(found.items()):
        line = f"{check}: worst {error:.2e} at {where}"
        print(line)
        accuracy_report.append(line)


def record(worst: dict, check: str, errors: dict[str, float], label: str) -> float:
    quantity = max(errors, key=errors.get)
    error = errors[quantity]
    if check not in worst or error > worst[check][0]:
        worst[check] = (error, f"{label}, quantity {quantity}")
    return error


# --- the reference itself -------------------------------------------------------------------


REFERENCE_CHECKS = [
    System(m=1.0, c=0.0, k=1.0, x0=0.3, v0=-0.7, P0=0.8, omega=1.0),  # undamped resonance
    System(m=1.0, c=2.0, k=1.0, x0=0.3, v0=-0.7, P0=0.8, omega=0.5),  # exactly critical
    System(m=3.0, c=0.6 * math.sqrt(21.0), k=7.0, x0=0.3, v0=-0.7, P0=5.6, omega=4.0),
    System(m=3.0, c=4.0 * math.sqrt(21.0), k=7.0, x0=0.3, v0=-0.7, P0=5.6, omega=0.01),
    System(m=0.0625, c=25.0 * (1 + 1e-12), k=2500.0, x0=0.3, v0=-140.0, P0=2000.0, omega=200.0),
    System(m=3.0, c=0.0, k=7.0, x0=0.3, v0=-0.7),
]


@pytest.mark.parametrize("system", REFERENCE_CHECKS)
def test_reference_derivatives_agree_with_mpmath_diff(system):
    """The hand-differentiated v and a of the reference equal mpmath.diff of its x(t)."""
    with mpmath.workdps(DIGITS):
        at = solution(system)
        for t in (0.0, 0.7, 5.3, 40.0):
            (x, v, a), (x_s, v_s, a_s) = at(t)
            dx = mpmath.diffs(lambda s: at(s)[0][0], mpmath.mpf(t), 2)
            dx_s = mpmath.diffs(lambda s: at(s)[1][0], mpmath.mpf(t), 2)
            scale = 1 + abs(x) + abs(v) + abs(a) + abs(x_s) + abs(v_s) + abs(a_s)
            for hand, numeric in zip((x, v, a, x_s, v_s, a_s), (*dx, *dx_s), strict=True):
                assert abs(hand - numeric) <= mpmath.mpf(10) ** -40 * scale


@pytest.mark.parametrize("system", REFERENCE_CHECKS)
def test_reference_solves_the_initial_value_problem(system):
    """x(0) = x0, x'(0) = v0 and m x'' + c x' + k x = P0 sin(ωt) hold to 45 digits."""
    with mpmath.workdps(DIGITS):
        at = solution(system)
        m, c, k = (mpmath.mpf(value) for value in (system.m, system.c, system.k))
        P0, omega = mpmath.mpf(system.P0), mpmath.mpf(system.omega)
        tiny = mpmath.mpf(10) ** -45
        (x, v, _), _ = at(0.0)
        assert abs(x - system.x0) <= tiny and abs(v - system.v0) <= tiny * (1 + abs(v))
        for t in (0.0, 1.1, 9.7, 60.0):
            (x, v, a), (x_s, v_s, a_s) = at(t)
            force = P0 * mpmath.sin(omega * t)
            scale = abs(m * a) + abs(c * v) + abs(k * x) + abs(P0)
            assert abs(m * a + c * v + k * x - force) <= tiny * scale
            steady_scale = abs(m * a_s) + abs(c * v_s) + abs(k * x_s) + abs(P0)
            assert abs(m * a_s + c * v_s + k * x_s - force) <= tiny * steady_scale


# --- the core against the reference ---------------------------------------------------------


@pytest.mark.parametrize("case", CASES, ids=[case.label for case in CASES])
def test_response_matches_reference(case, worst):
    """x, v, a within 10 phase floors (and 1e-12) normwise of the exact response, free and
    forced, x0, v0 nonzero."""
    exact = reference(case.system, case.times)
    response = case.computed()
    errors = {q: normwise_error(getattr(response, q), getattr(exact, q)) for q in "xva"}
    floors = {}
    for q in "xva":
        y = getattr(exact, q)
        floors[q] = phase_floor(case, [y], float(np.max(np.abs(y))))
    record(worst, "total x, v, a (normwise)", errors, case.label)
    record(worst, "total / phase floor", {q: errors[q] / floors[q] for q in "xva"}, case.label)
    assert not beyond_floor(errors, floors), (case.label, errors, floors)


def test_steady_cases_leave_out_only_the_neighbourhood_of_undamped_resonance():
    left_out = {" ".join(case.label.split()[2:4]) for case in CASES if case.forced} - {
        " ".join(case.label.split()[2:4]) for case in STEADY_CASES
    }
    assert left_out == {
        f"zeta={zeta!r} beta={beta!r}"
        for zeta in (0.0, 1e-10)
        for beta in (1 - 1e-9, 1.0, 1 + 1e-9)
    }


@pytest.mark.parametrize("case", STEADY_CASES, ids=[case.label for case in STEADY_CASES])
def test_steady_and_transient_match_reference(case, worst):
    """.steady is the exact steady state and .transient the exact total minus it.

    Checked where the steady state is well conditioned (see STEADY_CASES). The transient is
    scaled by the parts' size: it is what is left when the steady state is taken from the total.
    """
    exact = reference(case.system, case.times)
    response = case.computed()
    steady, transient, steady_floors, transient_floors = {}, {}, {}, {}
    for q in "xva":
        exact_steady = getattr(exact, q + "_s")
        exact_transient = getattr(exact, q) - exact_steady
        steady[q] = normwise_error(getattr(response.steady, q), exact_steady)
        steady_floors[q] = phase_floor(case, [exact_steady], float(np.max(np.abs(exact_steady))))
        scale = max(np.max(np.abs(exact_transient)), np.max(np.abs(exact_steady)))
        error = np.max(np.abs(getattr(response.transient, q) - exact_transient))
        transient[q] = float(error / scale)
        transient_floors[q] = phase_floor(case, [exact_transient, exact_steady], scale)
    record(worst, "steady x, v, a (normwise)", steady, case.label)
    record(worst, "transient x, v, a (normwise, scaled by the parts)", transient, case.label)
    record(
        worst, "steady / phase floor", {q: steady[q] / steady_floors[q] for q in "xva"}, case.label
    )
    record(
        worst,
        "transient / phase floor",
        {q: transient[q] / transient_floors[q] for q in "xva"},
        case.label,
    )
    assert not beyond_floor(steady, steady_floors), (case.label, steady, steady_floors)
    assert not beyond_floor(transient, transient_floors), (case.label, transient)


def tuned_receptance(m: float, c: float, k: float, omega: float) -> tuple[mpmath.mpc, float]:
    """Exact H (m/N) and its condition number, a detuning within the rounding of the inputs
    (RESONANCE_ULPS ulps of k, as at ω = ωn rounded) taken as resonance, k = mω²."""
    with mpmath.workdps(DIGITS):
        detuning = mpmath.mpf(k) - mpmath.mpf(m) * mpmath.mpf(omega) ** 2
        if abs(detuning) > RESONANCE_ULPS * EPS * k:
            return receptance(m, c, k, omega), condition(m, c, k, omega)
        damping = mpmath.mpf(c) * mpmath.mpf(omega)
        if damping == 0:
            return mpmath.mpc(mpmath.inf, 0), math.inf
        size = mpmath.mpf(k) + mpmath.mpf(m) * mpmath.mpf(omega) ** 2 + damping
        return 1 / mpmath.mpc(0, damping), float(size / damping)


@pytest.mark.parametrize("m, k", SYSTEMS)
def test_frequency_response_matches_reference(m, k, worst):
    """H, k|H| and ψ = −arg H within a few roundings times the condition number of H.

    At β = 1 for m = 3, k = 7, ω = ωn rounded detunes by 0.52 ulps of k: resonance.
    """
    omega_n = math.sqrt(k / m)
    for zeta in ZETAS:
        osc = Oscillator(m=m, c=2.0 * zeta * math.sqrt(k * m), k=k)
        omega = np.array([0.0, *(beta * omega_n for beta in BETAS)])
        H = frequency_response(osc, omega)
        gain, lag = amplification(osc, omega), phase_lag(osc, omega)
        for i, w in enumerate(omega.tolist()):
            exact, kappa = tuned_receptance(m, osc.c, k, w)
            if math.isinf(kappa):  # undamped resonance: H is complex infinity, lag a quarter period
                assert math.isinf(abs(H[i])) and math.isinf(gain[i])
                assert lag[i] == pytest.approx(math.pi / 2, abs=1e-15)
                continue
            bound = 4.0 * kappa * EPS
            with mpmath.workdps(DIGITS):
                relative = float(abs(mpmath.mpc(complex(H[i])) - exact) / abs(exact))
                gain_error = float(abs(gain[i] - k * abs(exact)) / (k * abs(exact)))
                lag_error = float(abs(lag[i] - abs(mpmath.arg(exact))))  # Im H <= 0
            label = f"m={m:g} k={k:g} zeta={zeta!r} omega={w!r}"
            record(
                worst,
                "receptance H (relative error / condition number)",
                {"H": relative / kappa},
                label,
            )
            assert relative <= bound, (label, relative, kappa)
            assert gain_error <= bound, (label, gain_error, kappa)
            assert lag_error <= bound, (label, lag_error, kappa)


def test_free_amplitude_phase_rebuilds_the_free_response():
    """X e^{−σt} cos(ωd t − φ) with the returned (X, φ) is the exact free response."""
    for zeta in (0.0, 1e-10, 0.3, 0.9):
        case = make_case(3.0, 7.0, zeta, None)
        osc = case.oscillator()
        X, phi = osc.free_amplitude_phase(case.system.x0, case.system.v0)
        t = np.array(case.times)
        rebuilt = X * np.exp(-osc.sigma * t) * np.cos(osc.omega_d * t - phi)
        exact = reference(case.system, case.times)
        assert X >= 0.0 and -math.pi < phi <= math.pi
        assert normwise_error(rebuilt, exact.x) <= TOLERANCE
    assert Oscillator.from_zeta(m=3.0, k=7.0, zeta=1.0).free_amplitude_phase(0.3, 0.1) is None


# --- resonance as a student reaches it: omega=osc.omega_n ---------------------------------------

INTEGER_SYSTEMS = [(m, k) for m in range(1, 41) for k in range(1, 51)]


def test_omega_n_is_undamped_resonance_for_every_integer_system():
    """ω = ωn rounded, or 2π f_n, is resonance: H infinite, lag π/2 (k − mω² == 0 failed for ωn
    in 993 of these 2,000 systems, giving |H| about 1e11 to 1e16 and a lag of 0 or π)."""
    missed = []
    for m, k in INTEGER_SYSTEMS:
        osc = Oscillator(m=float(m), c=0.0, k=float(k))
        for omega in (osc.omega_n, 2.0 * math.pi * osc.f_n):
            H, lag = complex(frequency_response(osc, omega)), float(phase_lag(osc, omega))
            if not (
                math.isinf(abs(H)) and lag == math.pi / 2 and amplification(osc, omega) > 1e308
            ):
                missed.append((m, k, omega, H, lag))
    assert not missed, f"{len(missed)} of {2 * len(INTEGER_SYSTEMS)} missed, first {missed[:3]}"


def test_resonant_steady_part_at_omega_n_is_the_growing_particular_solution():
    """m = 10, k = 100, ω = ωn rounded: steady = −(P0 t / 2mω) cos ωt (hand), not 1.4e12 m."""
    osc = Oscillator(m=10.0, c=0.0, k=100.0)
    omega = osc.omega_n
    assert 100.0 - 10.0 * omega * omega != 0.0  # detuned by rounding alone
    t = np.linspace(0.0, 2.0, 201)
    r = forced_response(osc, P0=3.0, omega=omega, t=t, x0=0.1, v0=0.2)
    growth = -3.0 / (2.0 * 10.0 * omega)
    envelope = abs(growth) * t[-1]
    assert_allclose(r.steady.x, growth * t * np.cos(omega * t), rtol=0, atol=4 * EPS * envelope)
    assert_allclose(r.steady.x + r.transient.x, r.x, rtol=0, atol=1e-15)
    with mpmath.workdps(DIGITS):  # the total at t = 2 s, for the exact ωn = √10
        w = mpmath.sqrt(10)
        exact = (3 / (2 * 100)) * (mpmath.sin(2 * w) - 2 * w * mpmath.cos(2 * w))
        exact += 0.1 * mpmath.cos(2 * w) + 0.2 / w * mpmath.sin(2 * w)
    assert r.x[-1] == pytest.approx(float(exact), rel=1e-14, abs=0)


NEAR_RESONANCE = [
    (m, k, zeta) for m, k in ((3.0, 7.0), (10.0, 100.0), (0.37, 4.1e3)) for zeta in (0.0, 1e-15)
]


@pytest.mark.parametrize(("m", "k", "zeta"), NEAR_RESONANCE)
def test_receptance_beside_resonance_is_exact_to_rounding(m, k, zeta):
    """ω = ωn (1 + jε), j = −60 ... 60: H within 4 roundings of the exact H of these float
    inputs (mpmath), a detuning within RESONANCE_ULPS of k taken as resonance, where |H| = 1/(cω).

    The detuning k − mω² is as small as the roundings of mω² (up to 0.5 ulp of k each): computed
    directly, H was off by up to 36 % here at ζ = 1e-15, and finite at ζ = 0, β = 1."""
    osc = Oscillator.from_zeta(m=m, k=k, zeta=zeta)
    omega = osc.omega_n * (1.0 + EPS * np.arange(-60, 61))
    H, lag = frequency_response(osc, omega), phase_lag(osc, omega)
    worst_H = worst_lag = 0.0
    for i, w in enumerate(omega.tolist()):
        exact, _ = tuned_receptance(m, osc.c, k, w)
        with mpmath.workdps(DIGITS):
            if mpmath.isinf(exact.real):
                assert math.isinf(abs(H[i])) and lag[i] == math.pi / 2
                continue
            worst_H = max(worst_H, float(abs(mpmath.mpc(complex(H[i])) - exact) / abs(exact)))
            worst_lag = max(worst_lag, float(abs(lag[i] - abs(mpmath.arg(exact)))))
    assert worst_H <= 4 * EPS and worst_lag <= 4 * EPS, (worst_H, worst_lag)


# --- limits derived by hand -----------------------------------------------------------------


EXACT_RESONANCE = ((1.0, 1.0), (4.0, 36.0), (0.0625, 2500.0))  # k = m ωn² exactly in float64


@pytest.mark.parametrize("m, k", EXACT_RESONANCE)
def test_undamped_resonance_envelope_grows_with_slope_P0_over_2m_omega_n(m, k):
    """From rest, x = (P0/2k)(sin ωn t − ωn t cos ωn t): |x(nπ/ωn)| = P0 t / (2 m ωn)."""
    omega_n, P0 = math.sqrt(k / m), 3.0
    assert k - m * omega_n * omega_n == 0.0  # the float64 forcing frequency is exactly resonant
    osc = Oscillator(m=m, c=0.0, k=k)
    n = np.arange(1, 201)
    t = n * math.pi / omega_n
    x = forced_response(osc, P0=P0, omega=omega_n, t=t).x
    slope = P0 / (2.0 * m * omega_n)
    assert_allclose(x, -((-1.0) ** n) * slope * t, rtol=1e-12)
    # With x0, v0 nonzero the free part repeats every natural period; the growth does not.
    x = forced_response(osc, P0=P0, omega=omega_n, t=t, x0=0.2, v0=-0.4 * omega_n).x
    growth = (x[2:] - x[:-2]) * -((-1.0) ** n[:-2])
    assert_allclose(growth, slope * 2.0 * math.pi / omega_n, rtol=1e-9)


@pytest.mark.parametrize("m, k", EXACT_RESONANCE)
def test_undamped_resonance_steady_is_the_growing_particular_solution(m, k):
    """At c = 0, ω = ωn: steady = −(P0 t / 2mωn) cos(ωn t), transient the free rest."""
    omega_n, P0, x0, v0 = math.sqrt(k / m), -2.0, 0.1, 0.3 * math.sqrt(k / m)
    osc = Oscillator(m=m, c=0.0, k=k)
    t = np.linspace(0.0, 40.0 * math.pi / omega_n, 301)
    r = forced_response(osc, P0=P0, omega=omega_n, t=t, x0=x0, v0=v0)
    growth = P0 / (2.0 * m * omega_n)
    assert_allclose(
        r.steady.x, -growth * t * np.cos(omega_n * t), rtol=0, atol=1e-13 * growth * t[-1]
    )
    # the transient meets x(0) = x0 and x'(0) = v0 − v_s(0) = v0 + P0 / (2 m ωn)
    v_rest = v0 + growth
    free = x0 * np.cos(omega_n * t) + v_rest / omega_n * np.sin(omega_n * t)
    assert_allclose(r.transient.x, free, rtol=0, atol=1e-13 * (abs(x0) + abs(v_rest) / omega_n))


@pytest.mark.parametrize("c", [1e-310, 5e-324])
def test_subnormal_damping_at_resonance_is_the_undamped_resonance(c):
    """c = 1e-310 N·s/m changes x by O(c t/m) ≈ 1e-307: x = (P0/2k)(sin ωn t − ωn t cos ωn t).

    Here H = 1/(icω) overflows float64 although the total response is finite and ordinary.
    """
    osc = Oscillator(m=1.0, c=c, k=1.0)
    t = np.linspace(0.0, 40.0 * math.pi, 201)
    r = forced_response(osc, P0=1.0, omega=1.0, t=t, x0=0.1)
    expected = 0.5 * (np.sin(t) - t * np.cos(t)) + 0.1 * np.cos(t)
    assert normwise_error(r.x, expected) <= TOLERANCE


def test_amplification_beyond_float64_near_resonance_is_infinite():
    """k|H(ωn)| = 1/(2ζ): with m = k = 1e12 and c = 7.4e-309, ζ = c/(2√(km)) = 3.7e-321 and the
    peak, 1.3e320, passes float64 (k·|H| overflowed with a RuntimeWarning); at c = 1e-290 it is
    1/(2ζ) = 1e302, and off resonance, at β = 2, 1/|1 − β²| = 1/3 (hand)."""
    tiny = Oscillator(m=1e12, c=7.41691286169067e-309, k=1e12)
    assert_array_equal(amplification(tiny, [1.0]), [math.inf])
    assert float(amplification(tiny, 2.0)) == pytest.approx(1.0 / 3.0, rel=1e-15, abs=0)
    small = Oscillator(m=1e12, c=1e-290, k=1e12)
    assert float(amplification(small, 1.0)) == pytest.approx(1e302, rel=1e-15, abs=0)


@pytest.mark.parametrize("zeta", [0.0, 0.3, 1.0, 4.0])
def test_zero_forcing_frequency_gives_the_free_response(zeta):
    """P0 sin(0·t) = 0: the forced response at ω = 0 is the free one and the steady part is zero."""
    osc = Oscillator.from_zeta(m=3.0, k=7.0, zeta=zeta)
    t = np.linspace(0.0, 30.0, 257)
    forced = forced_response(osc, P0=5.0, omega=0.0, t=t, x0=0.3, v0=-0.4)
    free = free_response(osc, x0=0.3, v0=-0.4, t=t)
    for q in "xva":
        assert_allclose(getattr(forced, q), getattr(free, q), rtol=0, atol=1e-15)
        assert_array_equal(getattr(forced.steady, q), 0.0)


def test_static_deflection_and_the_quasi_static_limit():
    """δst = P0/k, and as β → 0 the steady amplitude tends to it (within β² = 1e-12)."""
    osc = Oscillator(m=2.0, c=1.0, k=8.0)
    assert osc.static_deflection(4.0) == 0.5
    assert osc.static_deflection(-8.0) == -1.0
    assert amplification(osc, 0.0) == 1.0
    omega = 1e-6 * osc.omega_n
    t = np.linspace(0.0, 2.0 * math.pi / omega, 101)
    steady = forced_response(osc, P0=4.0, omega=omega, t=t).steady
    assert_allclose(np.hypot(steady.x, steady.v / omega), 0.5, rtol=1e-11)
    assert_allclose(steady.x, 0.5 * np.sin(omega * t), rtol=0, atol=1e-6)  # lag 2ζβ = 2.5e-7


def test_phase_lag_limits():
    """ψ → 0 as ω → 0, ψ = π/2 at ω = ωn, ψ → π as ω → ∞; undamped 0 / π/2 / π."""
    damped = Oscillator(m=2.0, c=1.0, k=8.0)  # ωn = 2, ζ = 1/8
    assert phase_lag(damped, 0.0) == 0.0
    assert phase_lag(damped, 1e-9) == pytest.approx(1e-9 * 1.0 / 8.0, rel=1e-9, abs=0)  # ≈ cω/k
    assert phase_lag(damped, 2.0) == pytest.approx(math.pi / 2, abs=1e-15)
    assert math.pi - phase_lag(damped, 1e9) == pytest.approx(
        1.0 / (2.0 * 1e9), rel=1e-6, abs=0
    )  # c/mω
    undamped = Oscillator(m=2.0, c=0.0, k=8.0)
    assert_array_equal(phase_lag(undamped, [0.0, 0.5, 1.999]), 0.0)
    assert_array_equal(phase_lag(undamped, [2.001, 10.0, 1e9]), math.pi)
    assert phase_lag(undamped, 2.0) == pytest.approx(math.pi / 2, abs=1e-15)


def test_regime_strings():
    assert Oscillator(m=1.0, c=0.0, k=1.0).regime == "undamped"
    assert Oscillator(m=1.0, c=1e-300, k=1.0).regime == "underdamped"
    assert Oscillator(m=1.0, c=2.0 - 2e-12, k=1.0).regime == "underdamped"
    assert Oscillator(m=1.0, c=2.0, k=1.0).regime == "critically damped"
    assert Oscillator.from_zeta(m=3.0, k=7.0, zeta=1.0).regime == "critically damped"
    assert Oscillator(m=1.0, c=2.0 + 4e-12, k=1.0).regime == "overdamped"
    assert Oscillator(m=2.0, c=288.0, k=288.0).regime == "overdamped"


def test_logarithmic_decrement_quality_factor_and_damped_frequency():
    """Fig. 4.1.1 (m=2, k=8, c=1): ζ = 1/8, so δ = 2π/√63, Q = 4, ωd = √63/4 by hand."""
    osc = Oscillator(m=2.0, c=1.0, k=8.0)
    assert osc.zeta == 0.125 and osc.omega_n == 2.0 and osc.c_critical == 8.0
    assert osc.log_decrement == pytest.approx(2.0 * math.pi / math.sqrt(63.0), rel=4 * EPS, abs=0)
    assert osc.quality_factor == pytest.approx(4.0, rel=4 * EPS, abs=0)
    assert osc.omega_d == pytest.approx(math.sqrt(63.0) / 4.0, rel=4 * EPS, abs=0)
    assert osc.period_d == pytest.approx(8.0 * math.pi / math.sqrt(63.0), rel=4 * EPS, abs=0)
    assert osc.period_n == pytest.approx(math.pi, rel=4 * EPS, abs=0)
    assert osc.f_n == pytest.approx(1.0 / math.pi, rel=4 * EPS, abs=0)
    assert osc.sigma == pytest.approx(0.25, rel=4 * EPS, abs=0)
    light = Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.3)
    assert light.log_decrement == pytest.approx(0.6 * math.pi / math.sqrt(0.91), rel=8 * EPS, abs=0)
    assert light.quality_factor == pytest.approx(1.0 / 0.6, rel=4 * EPS, abs=0)
    assert Oscillator(m=1.0, c=0.0, k=1.0).quality_factor == math.inf
    for zeta in (1.0, 1.0 + 1e-12, 2.0, 10.0):
        heavy = Oscillator.from_zeta(m=3.0, k=7.0, zeta=zeta)
        assert heavy.omega_d == 0.0
        assert heavy.period_d is None and heavy.log_decrement is None


@pytest.mark.parametrize("zeta", ZETAS)
def test_roots_solve_the_characteristic_equation(zeta):
    """m s² + c s + k = 0 for each root, and s1 + s2 = −c/m, s1 s2 = k/m (Vieta)."""
    m, k = 3.0, 7.0
    osc = Oscillator.from_zeta(m=m, k=k, zeta=zeta)
    s1, s2 = osc.roots
    for s in (s1, s2):
        size = m * abs(s) ** 2 + osc.c * abs(s) + k
        assert abs(m * s * s + osc.c * s + k) <= 8 * EPS * size
    assert abs(s1 + s2 + osc.c / m) <= 8 * EPS * (abs(s1) + abs(s2))
    assert abs(s1 * s2 - k / m) <= 8 * EPS * k / m


@pytest.mark.parametrize("m, k", [(1.0, 1.0), (3.0, 7.0), (2.0, 288.0)])
def test_critical_roots_are_exactly_the_double_root_minus_omega_n(m, k):
    osc = Oscillator.from_zeta(m=m, k=k, zeta=1.0)
    assert osc.zeta == 1.0
    assert osc.roots == (complex(-math.sqrt(k / m), 0.0), complex(-math.sqrt(k / m), 0.0))


@pytest.mark.parametrize(
    ("m", "k", "c"),
    [
        (1.0, 1.0, 2e3),  # ζ = 1e3
        (1.0, 1.0, 2e5),  # ζ = 1e5
        (0.01, 0.01, 1e5),  # ζ = 5e6, the sliders' corner
        (1.0, 1.0, 2e8),  # ζ = 1e8
    ],
)
def test_heavily_overdamped_late_motion_is_exact_to_rounding_in_x_v_and_a(m, k, c):
    """Once the fast mode has gone, x, v and a are each the slow mode's, exact to rounding
    pointwise (before: late relative error of a 1.8e-6 at ζ = 1e3, 1.9 at 1e5, 9e8 at 1e8,
    of v 1.2e-9 at ζ = 5e6: a difference of two columns each 2σ e^{p1 t})."""
    osc = Oscillator(m=m, c=c, k=k)
    slow, fast = (-root.real for root in osc.roots)
    times = (0.0, *(float(t) for t in np.geomspace(10.0 / fast, 4.6 / slow, 9)))
    exact = reference(System(m=m, c=c, k=k, x0=0.3, v0=0.5), times)
    computed = free_response(osc, x0=0.3, v0=0.5, t=np.array(times))
    for quantity in ("x", "v", "a"):
        late_exact = getattr(exact, quantity)[1:]
        error = np.abs(getattr(computed, quantity)[1:] - late_exact) / np.abs(late_exact)
        assert error.max() <= 1e-14, (quantity, error.max())
