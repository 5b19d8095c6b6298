"""Settings for finding things out with the animation: another world's gravity, mystery systems.

**Gravity.** The hung mass can hang on the Earth, the Moon, Mars or Jupiter. Surface gravity in
m/s² from NASA's Planetary Fact Sheet (nssdc.gsfc.nasa.gov/planetary/factsheet): Moon 1.62,
Mars 3.71, Jupiter 24.79 (at the 1 bar level); the Earth's is the standard 9.80665. Gravity moves
the equilibrium down by Δ = mg/k and leaves the frequency alone, which is what a class can check.

**Mystery systems.** A numbered system whose mass or stiffness is hidden: the class times it with
the stopwatch and finds the hidden value from the period (ωd = 2π/Td, ωn = ωd/√(1 − ζ²) and
k = m ωn² or m = k/ωn²). The teacher names the number; every student gets the same system. Each
is lightly damped (ζ < 0.07), so that Td is within 0.25 % of Tn = 2π√(m/k).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sdofweb import elements
from sdofweb.oscillator import Oscillator

__all__ = ["BODIES", "COMPARED_ZETAS", "MYSTERIES", "Mystery", "compared", "mystery"]

#: Surface gravity in m/s² of the bodies a mass can hang on, in the order offered.
BODIES: dict[str, float] = {
    "Earth": elements.STANDARD_GRAVITY,
    "Moon": 1.62,
    "Mars": 3.71,
    "Jupiter": 24.79,
}


@dataclass(frozen=True)
class Mystery:
    """A system with one quantity hidden.

    Attributes
    ----------
    number : int
        Its number, from 1.
    hidden : str
        ``"m"`` or ``"k"``: the quantity the class finds.
    m, k, c : float
        Mass in kg, stiffness in N/m, damping coefficient in N·s/m.
    """

    number: int
    hidden: str
    m: float
    k: float
    c: float

    @property
    def oscillator(self) -> Oscillator:
        """The system as an :class:`~sdofweb.oscillator.Oscillator`."""
        return Oscillator(m=self.m, c=self.c, k=self.k)

    @property
    def hidden_value(self) -> float:
        """The hidden quantity's value, in kg or N/m."""
        return self.m if self.hidden == "m" else self.k

    @property
    def hidden_unit(self) -> str:
        """The hidden quantity's unit."""
        return "kg" if self.hidden == "m" else "N/m"

    def given(self) -> str:
        """What the class is told.

        Returns
        -------
        str
            The known values and the hidden one, e.g. ``"k = 8 N/m, c = 0.4 N·s/m; m = ? kg"``.
        """
        known = f"k = {self.k:g} N/m" if self.hidden == "m" else f"m = {self.m:g} kg"
        return f"{known}, c = {self.c:g} N·s/m; {self.hidden} = ? {self.hidden_unit}"

    def revealed(self) -> str:
        """The answer with the periods it gives, for checking a measurement.

        Returns
        -------
        str
            The hidden value with its unit, Tn and Td in s and ζ.
        """
        osc = self.oscillator
        periods = 2.0 * math.pi / osc.omega_n, 2.0 * math.pi / osc.omega_d
        return (
            f"{self.hidden} = {self.hidden_value:g} {self.hidden_unit}: Tn = 2π√(m/k) = "
            f"{periods[0]:.4g} s, Td = Tn/√(1 − ζ²) = {periods[1]:.4g} s (ζ = {osc.zeta:.3g})."
        )


#: The mystery systems, by number.
MYSTERIES: tuple[Mystery, ...] = (
    Mystery(1, "m", m=1.5, k=8.0, c=0.4),
    Mystery(2, "k", m=2.0, k=18.0, c=0.6),
    Mystery(3, "m", m=0.8, k=20.0, c=0.3),
    Mystery(4, "k", m=5.0, k=45.0, c=1.5),
    Mystery(5, "m", m=3.2, k=50.0, c=1.0),
    Mystery(6, "k", m=0.5, k=2.0, c=0.1),
)


def mystery(number: int) -> Mystery:
    """The mystery system ``number``.

    Parameters
    ----------
    number : int
        From 1 to ``len(MYSTERIES)``.

    Returns
    -------
    Mystery
        The system.

    Raises
    ------
    ValueError
        If there is no system of that number.
    """
    if isinstance(number, bool) or not isinstance(number, int) or not 1 <= number <= len(MYSTERIES):
        raise ValueError(
            f"number must be a whole number from 1 to {len(MYSTERIES)}, got {number!r}"
        )
    return MYSTERIES[number - 1]


#: Damping ratios offered for the second system animated beside the first.
COMPARED_ZETAS = (0.0, 0.02, 0.05, 0.125, 0.25, 0.5, 1.0, 2.0)


def compared(osc: Oscillator, zeta: float) -> Oscillator:
    """The system beside ``osc`` for comparing dampings: the same m and k, damping ratio ``zeta``.

    With the same ωn (and so the same keyframes), the two animations play in step.

    Parameters
    ----------
    osc : Oscillator
        The first system.
    zeta : float
        Damping ratio of the second, >= 0.

    Returns
    -------
    Oscillator
        m and k of ``osc``, c = 2 ζ √(km).
    """
    return Oscillator.from_zeta(m=osc.m, k=osc.k, zeta=zeta)
