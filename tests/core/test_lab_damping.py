"""Viscous or dry friction: records made by the core's exact responses are each told as what
they are, with the crest drop of an independent derivation.

Dry friction by hand: with m x'' + k x = −F sign(x'), each half cycle is a free oscillation about
the centre ∓F/k (the friction force a constant while the sliding direction holds), so a crest X
is followed half a period π/ωn later by −(X − 2F/k): the crests fall by 2F/k a half cycle and
4F/k = 4 μ g / ωn² a cycle for F = μ m g. Viscous by hand: crests a damped period apart have the
ratio e^{ζ ωn Td}, so ln(A_i / A_{i+2}) / 2π = ζ / √(1 − ζ²) at every amplitude.
"""

import math

import numpy as np
import pytest

from sdofweb import friction, lab
from sdofweb.measurement import Record
from sdofweb.oscillator import Oscillator

G = 9.80665
OMEGA_N = 2 * math.pi * 1.5
MU = 0.01
T = np.arange(0, 20, 0.005)


def _record(t, y, quantity="displacement", unit="m"):
    return Record(t=t, y=y, quantity=quantity, unit=unit, time_name="t", value_name="x", notes=())


def _coulomb():
    osc = Oscillator(m=1.0, k=OMEGA_N**2, c=0.0)
    return friction.coulomb_free_response(osc, friction=MU * 1.0 * G, x0=0.05, v0=0.0, t=T)


@pytest.mark.parametrize("noise", [0.0, 2e-4])
def test_a_dry_friction_decay_is_told_as_coulomb_with_the_hand_derived_drop(noise):
    response = _coulomb()
    y = response.x + noise * np.random.default_rng(0).standard_normal(T.size)
    found = lab.identify_record(_record(T, y))
    damping = found.damping
    assert damping.better == "Coulomb"
    assert damping.coulomb_rms < 0.2 * damping.viscous_rms
    drop = 4 * MU * G / OMEGA_N**2  # 4.416 mm, derived above
    assert damping.drop_per_cycle == pytest.approx(drop, rel=0.01, abs=0)
    assert damping.friction_displacement == pytest.approx(drop / 4, rel=0.01, abs=0)
    # ζ from crests a cycle apart grows as the amplitude falls.
    order = np.argsort(damping.local_amplitude)
    assert np.all(np.diff(damping.local_zeta[order][::2]) < 0)
    assert any("dry (Coulomb) friction explains the crests better" in w for w in found.warnings)


def test_the_velocity_of_a_dry_friction_decay_gives_the_same_f_over_k():
    # The velocity's crests are ωn (|X| − F/k): they fall by 4F/k·ωn a cycle.
    found = lab.identify_record(_record(T, _coulomb().v, "velocity", "m/s"))
    assert found.damping.better == "Coulomb"
    assert found.damping.friction_displacement == pytest.approx(
        MU * G / OMEGA_N**2, rel=0.02, abs=0
    )


@pytest.mark.parametrize("noise", [0.0, 2e-4])
def test_a_viscous_decay_is_told_as_viscous_with_the_same_zeta_at_every_amplitude(noise):
    zeta = 0.02
    omega_d = OMEGA_N * math.sqrt(1 - zeta**2)
    y = 0.05 * np.exp(-zeta * OMEGA_N * T) * np.cos(omega_d * T)
    y += noise * np.random.default_rng(1).standard_normal(T.size)
    found = lab.identify_record(_record(T, y))
    damping = found.damping
    assert damping.better == "viscous"
    assert damping.viscous_rms < 0.5 * damping.coulomb_rms
    expected = zeta / math.sqrt(1 - zeta**2)  # 0.020004, derived above
    if noise == 0:  # crests on a 5 ms grid: heights within 0.2 % of the true ones
        np.testing.assert_allclose(damping.local_zeta, expected, rtol=5e-3, atol=0)
    else:  # each pair is noisy at small amplitudes; their median is not
        assert np.median(damping.local_zeta) == pytest.approx(expected, rel=0.05, abs=0)
    assert not any("Coulomb" in w for w in found.warnings)


def test_coulomb_local_zeta_against_its_limits():
    drop = 0.004
    # Far above the drop: ln((A + D/2)/(A − D/2)) / 2π → D / (2π A).
    assert lab.coulomb_local_zeta(np.array([40.0]), drop)[0] == pytest.approx(
        drop / (2 * math.pi * 40.0), rel=1e-9, abs=0
    )
    # A pair 0.004 and 0.002 apart by hand: mean 0.003, ln(2) / 2π.
    assert lab.coulomb_local_zeta(np.array([0.003]), 0.002)[0] == pytest.approx(
        math.log(2) / (2 * math.pi), rel=1e-12, abs=0
    )
    with pytest.raises(ValueError, match="amplitude must be above half the drop"):
        lab.coulomb_local_zeta(np.array([0.001]), drop)  # 0.001 m is below D/2 = 0.002 m
    with pytest.raises(ValueError, match="drop_per_cycle"):
        lab.coulomb_local_zeta(np.array([1.0]), -0.1)
