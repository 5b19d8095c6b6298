"""Dry friction against hand-derived half cycles, energy balances and an event-driven ODE solver."""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.integrate import simpson, solve_ivp

import sdofweb as sw
from sdofweb import friction as fr
from sdofweb.response import velocity_zero_time

EPS = np.finfo(float).eps


def test_hand_derived_rest_position_and_stops():
    # m = 1 kg, k = 100 N/m (ωn = 10 rad/s), F = 3 N (F/k = 0.03 m), released from 0.5 m.
    # Each half cycle ends 2F/k = 0.06 m closer to the centre, on the other side:
    # 0.5 → −0.44 → 0.38 → −0.32 → 0.26 → −0.20 → 0.14 → −0.08 → 0.02, where k|x| = 2 N <= 3 N.
    # Eight half cycles of π/ωn each: at rest at x = 0.02 m from t = 8π/10 s.
    osc = sw.Oscillator(m=1.0, c=0.0, k=100.0)
    r = fr.coulomb_free_response(osc, friction=3.0, x0=0.5, v0=0.0, t=np.linspace(0, 5, 501))
    hand = [-0.44, 0.38, -0.32, 0.26, -0.20, 0.14, -0.08, 0.02]
    assert_allclose(r.stop_positions, hand, rtol=0, atol=1e-15)
    assert_allclose(r.stop_times, np.arange(1, 9) * math.pi / 10, rtol=1e-15)
    assert r.final_position == pytest.approx(0.02, abs=1e-15)
    assert r.rest_time == pytest.approx(0.8 * math.pi, rel=1e-15, abs=0)
    at_rest = r.t >= r.rest_time
    assert np.all(r.x[at_rest] == r.final_position) and np.all(r.v[at_rest] == 0)
    # With static friction 10 N the mass already sticks at −0.08 m (k|x| = 8 N <= 10 N).
    sticky = fr.coulomb_free_response(
        osc, friction=3.0, x0=0.5, v0=0.0, t=[0.0], static_friction=10.0
    )
    assert sticky.stop_positions.size == 7
    assert sticky.final_position == pytest.approx(-0.08, abs=1e-15)


def _half_cycles(k, friction, x0) -> int:
    """The least n >= 0 with k|x0| − 2nF <= F, in exact rational arithmetic on the inputs.

    Each half cycle from rest at x_i ends at −(|x_i| − 2F/k) sign(x_i); it starts only if
    k|x_i| > F.
    """
    k, friction, x0 = Fraction(k), Fraction(friction), abs(Fraction(x0))
    return max(0, math.ceil((k * x0 - friction) / (2 * friction)))


@given(
    st.floats(0.1, 10.0),
    st.floats(1.0, 1e4),
    st.floats(1e-3, 10.0),
    st.floats(-1.0, 1.0).filter(lambda x: abs(x) > 1e-6),
)
def test_half_cycle_count_and_rest_position_without_viscous_damping(m, k, friction, x0):
    n = _half_cycles(k, friction, x0)
    assume(n < 5000)
    osc = sw.Oscillator(m=m, c=0.0, k=k)
    r = fr.coulomb_free_response(osc, friction=friction, x0=x0, v0=0.0, t=[0.0])
    assert r.stop_times.size == n
    expected = (-1) ** n * math.copysign(1.0, x0) * (abs(x0) - 2 * n * friction / k)
    assert r.final_position == pytest.approx(expected, abs=1e-12 * (abs(x0) + n * friction / k))
    assert abs(k * r.final_position) <= friction * (1 + 1e-12)
    if n:
        # amplitude loss exactly 2F/k per half cycle, 4F/k per cycle; stops at multiples of π/ωn
        magnitudes = np.abs(np.concatenate(([x0], r.stop_positions)))
        assert_allclose(-np.diff(magnitudes[:n]), 2 * friction / k, rtol=1e-9, atol=1e-15)
        assert_allclose(r.stop_times, np.arange(1, n + 1) * math.pi / osc.omega_n, rtol=1e-13)


def test_released_where_the_last_half_cycle_ends_on_the_boundary_it_sticks_there():
    # m = k = 1, F = 0.2, x0 = 1: 1 → −0.6 → 0.2 = F/k, where k|x| = F: it sticks at 2π s (float
    # rounding put it at 0.2000000000000001 and sent it on a third half cycle, to rest at 3π).
    osc = sw.Oscillator(m=1.0, c=0.0, k=1.0)
    r = fr.coulomb_free_response(osc, friction=0.2, x0=1.0, v0=0.0, t=[0.0])
    assert_allclose(r.stop_positions, [-0.6, 0.2], rtol=0, atol=4e-16)
    assert r.rest_time == pytest.approx(2 * math.pi, rel=1e-15, abs=0)
    # m = k = F = 1, x0 = 3: 3 → −1, where k|x| = F exactly: it rests there after one stop.
    r = fr.coulomb_free_response(osc, friction=1.0, x0=3.0, v0=0.0, t=[0.0])
    assert list(r.stop_positions) == [-1.0] and r.final_position == -1.0
    assert r.rest_time == math.pi


BOUNDARY_CASES = [
    (friction, k, n)
    for friction in ("0.1", "0.2", "0.3", "0.7")
    for k in ("1", "3", "10")
    for n in range(22)
]


@pytest.mark.parametrize(("friction", "k", "n"), BOUNDARY_CASES)
def test_released_from_an_odd_multiple_of_f_over_k_it_sticks_after_that_many_half_cycles(
    friction, k, n
):
    # x0 = (2n+1)F/k: in exact arithmetic on the decimal inputs, after n half cycles |x| = F/k and
    # k|x| = F, so it sticks there. The float inputs round these values: the stick test allows
    # for that rounding (before, 106 of these 264 cases took a different number of half cycles).
    exact_f, exact_k = Fraction(friction), Fraction(k)
    x0 = float((2 * n + 1) * exact_f / exact_k)
    osc = sw.Oscillator(m=1.0, c=0.0, k=float(exact_k))
    r = fr.coulomb_free_response(osc, friction=float(exact_f), x0=x0, v0=0.0, t=[0.0])
    assert r.stop_times.size == n
    edge = float(exact_f / exact_k)
    assert r.final_position == pytest.approx((-1) ** n * edge, rel=8 * (2 * n + 1) * EPS, abs=0)
    # 1e-9 of x0 off the boundary, either way, is far beyond rounding: exact arithmetic on the
    # float inputs (_half_cycles) decides.
    for off in (x0 * (1 - 1e-9), x0 * (1 + 1e-9)):
        r = fr.coulomb_free_response(osc, friction=float(exact_f), x0=off, v0=0.0, t=[0.0])
        assert r.stop_times.size == _half_cycles(float(exact_k), float(exact_f), off)


def test_energy_lost_per_half_cycle_is_friction_times_distance():
    osc = sw.Oscillator(m=2.0, c=0.0, k=50.0)
    r = fr.coulomb_free_response(osc, friction=1.3, x0=-0.4, v0=0.0, t=[0.0])
    positions = np.concatenate(([-0.4], r.stop_positions))
    potential = 0.5 * osc.k * positions**2
    assert_allclose(-np.diff(potential), 1.3 * np.abs(np.diff(positions)), rtol=1e-13)


def test_energy_balance_with_viscous_damping_too():
    # ½k x_i² − ½k x_{i+1}² = F |x_{i+1} − x_i| + ∫ c v² dt over each half cycle
    osc = sw.Oscillator(m=1.0, c=0.6, k=40.0)
    motion = fr.coulomb_free_response(osc, friction=0.8, x0=0.3, v0=0.0, t=[0.0])
    starts = np.concatenate(([0.0], motion.stop_times))
    positions = np.concatenate(([0.3], motion.stop_positions))
    for i in range(3):
        t = np.linspace(starts[i], starts[i + 1], 4001)
        half = fr.coulomb_free_response(osc, friction=0.8, x0=0.3, v0=0.0, t=t)
        viscous = simpson(osc.c * half.v[1:-1] ** 2, x=t[1:-1])
        viscous += simpson(osc.c * half.v[[0, 1]] ** 2, x=t[[0, 1]])  # the edge samples
        lost = 0.5 * osc.k * (positions[i] ** 2 - positions[i + 1] ** 2)
        assert_allclose(lost, 0.8 * abs(positions[i + 1] - positions[i]) + viscous, rtol=2e-6)


def reference_by_solve_ivp(osc, friction, static, x0, v0, t_end):
    """Event-driven integration at rtol 1e-12: slide until v = 0, then stick or slide back."""
    time, state = 0.0, np.array([x0, v0])
    stops, pieces = [], []
    while time < t_end:
        if state[1] == 0.0:
            if osc.k * abs(state[0]) <= static:
                break
            direction = -np.sign(state[0])
        else:
            direction = np.sign(state[1])

        def rhs(_, y, s=direction):
            return [y[1], (-s * friction - osc.c * y[1] - osc.k * y[0]) / osc.m]

        def halt(_, y):
            return y[1]

        halt.terminal = True
        halt.direction = -direction
        sol = solve_ivp(
            rhs,
            (time, t_end),
            state,
            method="DOP853",
            events=halt,
            rtol=1e-12,
            atol=1e-15,
            dense_output=True,
        )
        pieces.append((time, sol.t[-1], sol.sol))
        if sol.status != 1:
            break
        time = sol.t_events[0][0]
        state = np.array([sol.y_events[0][0][0], 0.0])
        stops.append((time, state[0]))
    return np.array(stops), pieces, state[0]


@pytest.mark.parametrize(
    ("zeta", "x0", "v0", "static"),
    [(0.05, 0.5, 0.0, 1.0), (0.05, -0.2, 3.0, 1.0), (0.2, 0.5, -1.0, 1.6), (0.0, 0.45, 0.7, 1.0)],
)
def test_against_event_driven_solve_ivp(zeta, x0, v0, static):
    osc = sw.Oscillator.from_zeta(m=1.0, k=100.0, zeta=zeta)
    friction = 1.0
    stops, pieces, final = reference_by_solve_ivp(osc, friction, static, x0, v0, 20.0)
    t = np.linspace(0.0, 3.0, 601)
    r = fr.coulomb_free_response(osc, friction=friction, x0=x0, v0=v0, t=t, static_friction=static)
    assert r.stop_times.size == len(stops)
    # measured: stop times within 8e-14 relative, positions within 7e-13 m, x within 1.1e-12 m
    assert_allclose(r.stop_times, stops[:, 0], rtol=1e-11)
    assert_allclose(r.stop_positions, stops[:, 1], rtol=0, atol=1e-11)
    assert r.final_position == pytest.approx(final, abs=1e-11)
    for start, end, dense in pieces:
        inside = (t > start) & (t < end)
        if not inside.any():
            continue
        assert_allclose(r.x[inside], dense(t[inside])[0], rtol=0, atol=1e-11)
        assert_allclose(r.v[inside], dense(t[inside])[1], rtol=0, atol=1e-10)


def test_overdamped_stops_once_then_creeps_to_the_friction_offset():
    osc = sw.Oscillator.from_zeta(m=1.0, k=100.0, zeta=2.0)
    stops, _, _ = reference_by_solve_ivp(osc, 3.0, 3.0, 0.5, 20.0, 0.5)
    r = fr.coulomb_free_response(osc, friction=3.0, x0=0.5, v0=20.0, t=[0.0, 0.1])
    assert_allclose(r.stop_times, stops[:, 0], rtol=1e-9)
    assert_allclose(r.stop_positions, stops[:, 1], rtol=1e-9)
    # after the stop it slides back (k x = 88 N > 3 N) towards the centre +F/k, never reaching it
    assert r.final_position == pytest.approx(0.03) and r.rest_time == math.inf


def test_motion_is_continuous_through_the_stops():
    osc = sw.Oscillator(m=1.0, c=0.3, k=25.0)
    first = fr.coulomb_free_response(osc, friction=0.5, x0=0.4, v0=0.0, t=[0.0]).stop_times[0]
    t = first + np.array([-1e-9, 0.0, 1e-9])
    r = fr.coulomb_free_response(osc, friction=0.5, x0=0.4, v0=0.0, t=t)
    assert np.ptp(r.x) < 1e-15 + 1e-9 * 1e-7
    assert np.max(np.abs(r.v)) < 1e-8
    # sliding left the friction pushes right, (F − k x)/m; sliding back it pushes left, −(F + k x)/m
    assert abs((r.a[2] - r.a[0]) + 2 * 0.5 / osc.m) < 1e-6


def test_sticks_at_once_when_the_spring_cannot_beat_static_friction():
    osc = sw.Oscillator(m=1.0, c=0.0, k=10.0)
    r = fr.coulomb_free_response(
        osc, friction=1.0, x0=0.15, v0=0.0, t=[0.0, 1.0], static_friction=2.0
    )
    assert r.rest_time == 0.0 and r.stop_times.size == 0
    assert r.x.tolist() == [0.15, 0.15] and r.v.tolist() == [0.0, 0.0]


def test_equivalent_damping_by_hand_and_decay_comparison():
    # F = 1 N, ωn = 10 rad/s, X = 0.5 m: c_eq = 4 / (π · 10 · 0.5) = 0.254648 N·s/m
    assert_allclose(fr.coulomb_equivalent_damping(1.0, 10.0, 0.5), 0.8 / math.pi, rtol=1e-15)
    decay = fr.coulomb_decay_comparison(m=1.0, k=100.0, friction=1.0, x0=0.5, cycles=20)
    # linear: 4F/k = 0.04 m per cycle until the mass sticks within F/k = 0.01 m
    assert_allclose(np.diff(decay.coulomb[:12]), -0.04, rtol=1e-12)
    assert decay.coulomb[-1] <= 0.01
    # exponential: compare with the exact viscous free response with c_eq after whole cycles
    viscous = sw.Oscillator(m=1.0, c=decay.c_equivalent, k=100.0)
    t = np.arange(21) * viscous.period_d
    peaks = sw.free_response(viscous, x0=0.5, v0=0.0, t=t).x
    assert_allclose(decay.viscous, peaks, rtol=1e-12)
    # c_eq matches the loss of a cycle at constant amplitude; over a real first cycle the losses
    # differ at first order in u = F/(k x0): 4F x0 (1 − 2u) by friction, 4F x0 (1 − 4u + ...)
    # viscous. So the mismatch falls by half when F does.
    mismatch = []
    for friction in (1.0, 0.5):
        d = fr.coulomb_decay_comparison(m=1.0, k=100.0, friction=friction, x0=0.5, cycles=1)
        coulomb_loss = 0.5 * 100 * (0.5**2 - d.coulomb[1] ** 2)
        viscous_loss = 0.5 * 100 * (0.5**2 - d.viscous[1] ** 2)
        mismatch.append(1 - viscous_loss / coulomb_loss)
    assert 0.035 < mismatch[0] < 0.04  # 2u = 0.04 less second-order terms
    assert 1.9 < mismatch[0] / mismatch[1] < 2.1


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda o: fr.coulomb_free_response(o, friction=0.0, x0=1, v0=0, t=[0.0]), "friction"),
        (lambda o: fr.coulomb_free_response(o, friction=math.nan, x0=1, v0=0, t=[0.0]), "friction"),
        (
            lambda o: fr.coulomb_free_response(
                o, friction=1.0, x0=1, v0=0, t=[0.0], static_friction=0.5
            ),
            "static_friction",
        ),
        (lambda o: fr.coulomb_free_response(o, friction=1.0, x0=math.inf, v0=0, t=[0.0]), "x0"),
        (lambda o: fr.coulomb_free_response(o, friction=1.0, x0=1, v0="0", t=[0.0]), "v0"),
        (lambda o: fr.coulomb_free_response(o, friction=1.0, x0=1, v0=0, t=[-1.0]), "t"),
        (lambda o: fr.coulomb_free_response(o, friction=1e-9, x0=1e3, v0=0, t=[0.0]), "friction"),
        (lambda o: fr.coulomb_equivalent_damping(-1.0, 1.0, 1.0), "friction"),
        (lambda o: fr.coulomb_equivalent_damping(1.0, 0.0, 1.0), "omega"),
        (lambda o: fr.coulomb_equivalent_damping(1.0, 1.0, 0.0), "amplitude"),
        (lambda o: fr.coulomb_decay_comparison(m=1, k=1, friction=1, x0=-1, cycles=3), "x0"),
        (lambda o: fr.coulomb_decay_comparison(m=1, k=1, friction=1, x0=1, cycles=0), "cycles"),
        (lambda o: fr.coulomb_decay_comparison(m=0, k=1, friction=1, x0=1, cycles=3), "m"),
        (lambda o: fr.coulomb_decay_comparison(m=1, k=1, friction=5, x0=1, cycles=3), "friction"),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call(sw.Oscillator(m=1.0, c=0.0, k=1.0))


def _velocity_zero_by_mpmath(m, c, k, y0, v0, guess):
    """The zero of v = A p1 e^{p1 t} + B p2 e^{p2 t} (overdamped free motion), at 120 digits
    (c² − 4mk spans 70 decades for ζ = 4e20)."""
    with mpmath.workdps(120):
        m, c, k, y0, v0 = (mpmath.mpf(value) for value in (m, c, k, y0, v0))
        root = mpmath.sqrt(c * c - 4 * m * k)
        p1, p2 = (-c + root) / (2 * m), (-c - root) / (2 * m)
        a, b = (v0 - p2 * y0) / (p1 - p2), (p1 * y0 - v0) / (p1 - p2)
        velocity = lambda t: a * p1 * mpmath.exp(p1 * t) + b * p2 * mpmath.exp(p2 * t)  # noqa: E731
        low, high = mpmath.mpf(guess) / 2, mpmath.mpf(guess) * 2  # v changes sign inside
        assert velocity(low) * velocity(high) < 0
        for _ in range(200):  # bisection, to 2^-200 of the bracket
            middle = (low + high) / 2
            low, high = (middle, high) if velocity(low) * velocity(middle) > 0 else (low, middle)
        return float(low)


def test_extreme_overdamping_stops_at_the_closed_form_time():
    # ζ = 4e20: the root finder on the sampled velocity did not converge (RuntimeError).
    osc = sw.Oscillator(m=1e-12, c=1e30, k=2.5)
    friction = 2.511409860360152e16
    r = fr.coulomb_free_response(
        osc, friction=friction, x0=0.5, v0=0.1, t=np.linspace(0.0, 1e6, 50)
    )
    expected = _velocity_zero_by_mpmath(1e-12, 1e30, 2.5, 0.5 + friction / 2.5, 0.1, 2.9e-41)
    assert r.stop_times == pytest.approx([expected], rel=1e-12, abs=0)
    assert r.rest_time == r.stop_times[0]  # k |x| <= F there: it sticks
    assert np.all(np.isfinite(r.x)) and np.all(np.isfinite(r.v))


def test_velocity_zero_of_the_slow_mode_at_zeta_5e11():
    # v = 0 at 55 s, where the sampled velocity had lost the slow mode (1e-24 of v0).
    osc = sw.Oscillator(m=1e12, c=1e12, k=1e-12)
    expected = _velocity_zero_by_mpmath(1e12, 1e12, 1e-12, 0.0, -1.0, 55.0)
    assert velocity_zero_time(osc, x0=-0.0, v0=-1.0) == pytest.approx(expected, rel=1e-13, abs=0)
    assert velocity_zero_time(osc, x0=1.0, v0=0.0) == math.inf  # creeps from rest


def test_a_faint_push_against_the_spring_turns_at_once():
    # ζ = 5e38, v0 = 1e-250 m/s from y0 = 7e4 m: the ratio of the modes is 1 + 1e-237, which the
    # difference of logs lost (inf). The turn comes at t |p2| ≈ 1e-237, where v is still linear:
    # v = v0 + a0 t with a0 = −(c v0 + k y0)/m, so t = m v0/(c v0 + k y0) (hand).
    osc = sw.Oscillator(m=1e-30, c=1e30, k=1e12)
    expected = 1e-30 * 1e-250 / (1e30 * 1e-250 + 1e12 * 7e4)
    assert velocity_zero_time(osc, x0=7e4, v0=1e-250) == pytest.approx(expected, rel=1e-14, abs=0)


def test_a_turn_sooner_than_float64_resolves_is_a_stop_at_zero():
    # The fuzz's case: the turn at m v0/(k F/k) ≈ 1.4e-347 s rounds to 0; the mass sticks at once
    # where it started (k |x0| = 0 <= F). rest_time was inf.
    osc = sw.Oscillator(m=1e-30, c=1e30, k=1e12)
    r = fr.coulomb_free_response(
        osc, friction=7.002517927378231e16, x0=0.0, v0=1e-300, t=np.linspace(0.0, 1.0, 5)
    )
    assert r.rest_time == 0.0 and list(r.stop_times) == [0.0]
    assert r.stop_positions == pytest.approx([0.0], abs=1e-300)
    assert np.all(r.x == r.stop_positions[0]) and np.all(r.v == 0.0)


def test_overdamped_after_its_first_stop_creeps_for_ever():
    # ζ = 5e29: v0 = 1e-12 m/s turns at ln(1 + v0 c/(k y0))/(c/m) = ln(1 + 1e6)/1e42 s (hand,
    # slow root −k/c, fast −c/m), where k |x| = 1e12 N > F; from rest it creeps towards the
    # edge of the stick band x = F/k = 1e-24 m and never reaches it: rest_time is inf, as
    # FrictionResponse says.
    osc = sw.Oscillator(m=1e-12, c=1e30, k=1e12)
    r = fr.coulomb_free_response(osc, friction=1e-12, x0=1.0, v0=1e-12, t=np.array([]))
    assert r.stop_times == pytest.approx([math.log1p(1e6) / 1e42], rel=1e-14, abs=0)
    assert r.stop_positions == pytest.approx([1.0], rel=1e-15, abs=0)
    assert r.final_position == pytest.approx(1e-24, rel=1e-15, abs=0)
    assert r.rest_time == math.inf


def test_a_cycle_count_beyond_the_limit_is_refused_by_name():
    # 2^63 cycles gave an IndexError (np.arange of a float)
    with pytest.raises(ValueError, match="cycles must be <= 100000"):
        fr.coulomb_decay_comparison(m=2710.0, k=2710.0, friction=2710.0, x0=2710.0, cycles=2**63)
