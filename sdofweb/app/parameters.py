"""The classroom app's configuration: every sidebar quantity, its limits, the presets, the URL form.

This module is the single source of truth for defaults, ranges and presets; the sidebar, the URL
parser (:mod:`sdofweb.app._query`) and the tests all read it. It imports neither Streamlit nor
Plotly.

>>> config = Config()
>>> config.m, config.k, config.c, config.oscillator.regime
(2.0, 8.0, 1.0, 'underdamped')
"""

from __future__ import annotations

import functools
import math
from collections.abc import Set
from dataclasses import dataclass

import numpy as np

from sdofweb import validation
from sdofweb.oscillator import Oscillator
from sdofweb.response import ForcedResponse, Response, forced_response, free_response

__all__ = [
    "CONTROLS",
    "DAMPING_MODES",
    "DRIVE_BETA",
    "DRIVE_DEFLECTION",
    "FINE_DECADES",
    "GRID_MANTISSAS",
    "PRESETS",
    "PRESETS_BY_KEY",
    "PRESET_NAME_LENGTH",
    "QUANTITIES",
    "SAMPLES_PER_PERIOD",
    "WINDOW_DECAY",
    "WINDOW_MOST_PERIODS",
    "Config",
    "Preset",
    "Quantity",
    "control_of",
    "drive",
    "following_duration",
    "format_number",
    "in_fine_zone",
    "matching_preset",
    "slider_centre",
    "slider_grid",
    "slider_options",
]


@dataclass(frozen=True)
class Quantity:
    """One sidebar quantity: its URL name (also the widget key), label, unit, default and range.

    Attributes
    ----------
    name : str
        URL parameter name and Streamlit widget key, e.g. ``"m"``.
    label : str
        Human label with symbol and unit, e.g. ``"Mass m (kg)"``.
    unit : str
        Unit in plain text, e.g. ``"kg"``; ``""`` for a ratio.
    default : float or None
        Value on first load (the paper's Fig. 4.1.1 system); None for the duration, which then
        follows the system (:func:`following_duration`).
    minimum, maximum : float
        Inclusive range accepted by the slider, the exact entry and the URL.
    step : float
        Slider step for a linear quantity; step of the exact entry's +/− buttons.
    log_scale : bool
        True when the quantity spans decades: its slider steps over :func:`slider_grid`.
    grid_floor : float
        Smallest positive value of the logarithmic slider grid (0 itself is also offered when
        ``minimum`` is 0).
    """

    name: str
    label: str
    unit: str
    default: float | None
    minimum: float
    maximum: float
    step: float
    log_scale: bool = False
    grid_floor: float = 0.0

    @property
    def start(self) -> float:
        """The default as a number (every quantity but the duration has one), in its unit."""
        if self.default is None:
            raise ValueError(f"{self.name} has no fixed default (it follows the system)")
        return self.default

    def contains(self, value: float) -> bool:
        """True when ``value`` is finite and within [minimum, maximum].

        Parameters
        ----------
        value : float
            A value in the quantity's unit.

        Returns
        -------
        bool
            Whether the slider, the exact entry and the URL accept ``value``.
        """
        return math.isfinite(value) and self.minimum <= value <= self.maximum

    def on_step(self, value: float) -> float:
        """``value`` moved onto the control's own grid, as a slider set by hand would give it.

        A value set by pointing (a drag, a ruler tick at ``-0.5 + 0.05 · 14``) lands between the
        slider's steps, or a float's width beside one (0.20000000000000007); this returns the
        nearest multiple of :attr:`step` within [minimum, maximum], written as its decimal
        (0.2). A logarithmic quantity keeps its value, clipped to the range: its slider offers
        any value of the exact entry.

        Parameters
        ----------
        value : float
            A finite value in the quantity's unit.

        Returns
        -------
        float
            The nearest multiple of ``step``, clipped to [minimum, maximum], rounded to the
            decimals of ``step``.

        Raises
        ------
        ValueError
            If ``value`` is not a finite number.
        """
        value = validation.finite(self.name, value)
        kept = min(max(value, self.minimum), self.maximum)
        if self.log_scale:
            return kept
        decimals = next(d for d in range(16) if round(self.step, d) == self.step)
        stepped = round(round(kept / self.step) * self.step, decimals)
        return min(max(stepped, self.minimum), self.maximum)


#: Every numeric sidebar quantity, by URL name, in sidebar order.
QUANTITIES: dict[str, Quantity] = {
    q.name: q
    for q in (
        Quantity("m", "Mass m (kg)", "kg", 2.0, 0.01, 1000.0, 0.01, True, 0.01),
        Quantity("k", "Stiffness k (N/m)", "N/m", 8.0, 0.01, 100_000.0, 0.01, True, 0.01),
        Quantity("c", "Damping c (N·s/m)", "N·s/m", 1.0, 0.0, 100_000.0, 0.01, True, 0.01),
        Quantity("zeta", "Damping ratio ζ (–)", "", 0.125, 0.0, 10.0, 0.001, True, 0.001),
        Quantity("x0", "Initial displacement x₀ (m)", "m", 0.3, -1.0, 1.0, 0.001),
        Quantity("v0", "Initial velocity v₀ (m/s)", "m/s", 0.5, -10.0, 10.0, 0.01),
        Quantity("P0", "Force amplitude P₀ (N)", "N", 0.0, 0.0, 100_000.0, 0.01, True, 0.01),
        Quantity(
            "omega", "Forcing frequency ω (rad/s)", "rad/s", 1.5, 0.0, 10_000.0, 0.01, True, 0.01
        ),
        Quantity("duration", "Duration (s)", "s", None, 0.01, 10_000.0, 0.01, True, 0.01),
    )
}

#: How damping is entered: as the coefficient c or as the ratio ζ (the other one is derived).
DAMPING_MODES = ("c", "zeta")

#: The sidebar's controls, by the name a page lists them under (see ``PageEntry.controls`` in
#: :mod:`sdofweb.app.ui.shell`), with how the sidebar names each one in a sentence.
CONTROLS: dict[str, str] = {
    "m": "m",
    "k": "k",
    "damping": "the damping",
    "x0": "x₀",
    "v0": "v₀",
    "P0": "P₀",
    "omega": "ω",
    "duration": "the duration",
    "parts": "the steady and transient parts",
}


def control_of(name: str) -> str:
    """The control of :data:`CONTROLS` that sets the quantity ``name`` (c and ζ: ``"damping"``).

    Parameters
    ----------
    name : str
        A quantity's name, a key of :data:`QUANTITIES`.

    Returns
    -------
    str
        ``"damping"`` for ``"c"`` and ``"zeta"``, otherwise ``name`` itself.
    """
    return "damping" if name in DAMPING_MODES else name


#: Mantissas of the logarithmic slider grid: ten nice numbers per decade.
GRID_MANTISSAS = (1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0)

#: Samples per period of the fastest motion shown, and the bounds on the number of samples.
SAMPLES_PER_PERIOD = 60
CHART_MIN_SAMPLES, CHART_MAX_SAMPLES = 501, 2001


@functools.cache  # a few quantities, each asked for on every rerun
def slider_grid(quantity: Quantity) -> tuple[float, ...]:
    """The values a logarithmic slider steps over: 0 (if allowed), then 1-1.2-1.5-2-…-8 per decade.

    Parameters
    ----------
    quantity : Quantity
        A quantity with ``log_scale`` set.

    Returns
    -------
    tuple of float
        Increasing values within the quantity's range, in its unit.
    """
    values = [0.0] if quantity.minimum == 0.0 else []
    low = quantity.grid_floor if quantity.minimum == 0.0 else quantity.minimum
    for exponent in range(math.floor(math.log10(low)), math.ceil(math.log10(quantity.maximum)) + 1):
        for mantissa in GRID_MANTISSAS:
            value = float(f"{mantissa}e{exponent}")
            if low <= value <= quantity.maximum:
                values.append(value)
    return tuple(values)


#: Decades on each side of a logarithmic slider's value where it offers every grid value; farther
#: out it offers the powers of ten only, so that a short drag never jumps by decades. On the
#: sidebar's 187 px track each side of the zone is about 65 px long.
FINE_DECADES = 0.8


def in_fine_zone(value: float, centre: float) -> bool:
    """True when ``value`` lies within :data:`FINE_DECADES` decades of ``centre`` (both > 0).

    Parameters
    ----------
    value : float
        A slider value, > 0, in the quantity's unit.
    centre : float
        Centre of the fine zone, > 0, in the same unit.

    Returns
    -------
    bool
        |log₁₀ value − log₁₀ centre| <= :data:`FINE_DECADES` (1e-9 allowed for rounding).

    Raises
    ------
    ValueError
        If ``value`` or ``centre`` is not a positive number within 1e-30 … 1e30.
    """
    value = validation.positive("value", value)
    centre = validation.positive("centre", centre)
    return _within_fine_zone(math.log10(value), math.log10(centre))


def _within_fine_zone(log_value: float, log_centre: float) -> bool:
    """:func:`in_fine_zone` on the decimal logarithms of the value and of the centre."""
    return abs(log_value - log_centre) <= FINE_DECADES + 1e-9


@functools.cache
def _grid_logs(quantity: Quantity) -> tuple[tuple[float, float], ...]:
    """Each value of :func:`slider_grid` with its decimal logarithm (-inf for 0), computed once:
    a slider's options are asked for on every move."""
    return tuple((g, math.log10(g) if g > 0.0 else -math.inf) for g in slider_grid(quantity))


def slider_centre(quantity: Quantity, value: float) -> float:
    """Where a logarithmic slider centres its fine grid (see :func:`slider_options`).

    Parameters
    ----------
    quantity : Quantity
        A quantity with ``log_scale`` set.
    value : float
        The current value, in the quantity's unit.

    Returns
    -------
    float
        ``value`` when it is at least the grid's floor; for 0, the floor times 100 (1 N·s/m
        for c, 0.1 for ζ); for a value between (a link's c = 1e-320), the floor itself.

    Raises
    ------
    ValueError
        If ``value`` is not a real number within ±1e30.
    """
    value = validation.finite(quantity.name, value)
    if value <= 0.0:
        return 100.0 * quantity.grid_floor
    return max(value, quantity.grid_floor)


def slider_options(
    quantity: Quantity, value: float, centre: float | None = None
) -> tuple[float, ...]:
    """What a logarithmic slider offers: the grid near ``centre``, powers of ten farther out.

    Every value of :func:`slider_grid` within :data:`FINE_DECADES` decades of ``centre``, then,
    outside that zone, only the powers of ten, the range's ends and 0 (when allowed). The whole
    range stays one drag away, and a 60 px drag on the sidebar moves k from 8 N/m by a factor
    of 5 at most (over the full grid, k's seven decades, it reached 500 N/m). Centred on the
    value, the options move with it: after each change the slider's thumb sits near the middle
    again, ready to go either way. ``value`` is inserted in order, so the slider can show an
    exact value; grid points that print like it (with :func:`format_number`) are replaced by it.

    Parameters
    ----------
    quantity : Quantity
        A quantity with ``log_scale`` set.
    value : float
        The current value, in the quantity's unit.
    centre : float, optional
        Centre of the fine zone (> 0); by default :func:`slider_centre` of ``value``.

    Returns
    -------
    tuple of float
        Increasing values within the quantity's range.
    """
    value = validation.finite(quantity.name, value)
    centre = (
        slider_centre(quantity, value) if centre is None else validation.positive("centre", centre)
    )
    label = format_number(value)
    always = _always_offered(quantity)
    log_centre = math.log10(centre)
    offered = [
        g
        for g, log_g in _grid_logs(quantity)
        if (g in always or _within_fine_zone(log_g, log_centre))
        and not (math.isclose(g, value, rel_tol=1e-5) and format_number(g) == label)
    ]
    return tuple(sorted([*offered, float(value)]))


@functools.cache
def _always_offered(quantity: Quantity) -> frozenset[float]:
    """The grid values a logarithmic slider offers wherever it is: 0, the ends, powers of ten."""
    ends = {quantity.minimum, quantity.maximum}
    return frozenset(
        g
        for g in slider_grid(quantity)
        if g in ends or g == 0.0 or g == float(f"1e{round(math.log10(g))}")
    )


def format_number(value: float, digits: int = 6) -> str:
    """``value`` to at most ``digits`` significant digits, no trailing zeros, e.g. ``"29.98"``.

    Parameters
    ----------
    value : float
        The number, in any unit.
    digits : int
        Most significant digits.

    Returns
    -------
    str
        The number as format ``g`` writes it (``"1e-05"`` for 0.00001); no unit.
    """
    return f"{value:.{digits}g}"


#: The time window that follows the system lasts until the slowest mode's envelope has decayed
#: to this fraction of its start (about 1 %) ...
WINDOW_DECAY = 0.01
#: ... but, when the motion oscillates, at most this many damped periods (an undamped motion,
#: which never decays, gets that many).
WINDOW_MOST_PERIODS = 15.0


def following_duration(oscillator: Oscillator) -> float:
    """The time window that follows the system, in s: the duration while none is set.

    The slowest mode's envelope e^{Re(s₁) t} decays to :data:`WINDOW_DECAY`: after ln(100)/σ when
    underdamped, ln(100)/|s₁| for the slow root s₁ when overdamped, ln(100)/ωₙ when critically
    damped, so the window is continuous in ζ through 1 (σ and |s₁| both tend to ωₙ). When the
    motion oscillates the window holds :data:`WINDOW_MOST_PERIODS` damped periods at most (an
    undamped motion, which never decays, gets that many); it is not stretched to hold a number
    of periods, which near ζ = 1 (a damped period of 2π/ωd → ∞) would draw the motion in its
    first sample. The result is rounded up to the duration slider's grid (1, 1.2, 1.5, 2, 2.5,
    3, 4, 5, 6, 8 × 10ⁿ s), a number a person reads, and kept within the slider's range.

    Parameters
    ----------
    oscillator : Oscillator
        The system; only m, k and c matter (not the start or the force).

    Returns
    -------
    float
        The window's length in s.

    Examples
    --------
    >>> following_duration(Oscillator(m=2.0, c=1.0, k=8.0))  # ln(100)/0.25 = 18.4 s
    20.0
    >>> following_duration(Oscillator(m=1.2, c=30.0, k=500.0))  # ln(100)/12.5 = 0.368 s
    0.4
    """
    decay_rate = -oscillator.roots[0].real  # of the slowest mode, 1/s; 0 when undamped
    window = math.log(1.0 / WINDOW_DECAY) / decay_rate if decay_rate > 0.0 else math.inf
    period = oscillator.period_d
    if period is not None:
        window = min(window, WINDOW_MOST_PERIODS * period)
    quantity = QUANTITIES["duration"]
    return next((g for g in slider_grid(quantity) if g >= window), quantity.maximum)


@dataclass(frozen=True, init=False)
class Config:
    """One configuration of the app: the oscillator, initial conditions, forcing and duration.

    The damping is held once, as the sidebar takes it: a coefficient c or a ratio ζ, as
    ``damping_mode`` says; the other one is derived (:attr:`c`, :attr:`zeta`). Every argument
    is a keyword, and a left-out one takes the sidebar's default (:data:`QUANTITIES`).

    Parameters
    ----------
    m : float
        Mass in kg.
    k : float
        Stiffness in N/m.
    damping_mode : str, optional
        ``"c"`` or ``"zeta"``. Left out: ``"zeta"`` when only ``zeta`` is given, else ``"c"``.
    damping : float, optional
        The damping in the mode's unit: c in N·s/m or ζ (dimensionless). Left out, the mode's
        own keyword below, or its default.
    c, zeta : float, optional
        The damping as a coefficient in N·s/m or as a ratio, read only when ``damping`` is left
        out (the one of the mode; given both, ``damping_mode`` chooses).
    x0 : float
        Initial displacement in m.
    v0 : float
        Initial velocity in m/s.
    P0 : float
        Force amplitude in N of P(t) = P0 sin(ωt); 0 for free vibration.
    omega : float
        Forcing circular frequency ω in rad/s; one below 1e-30 rad/s (a period beyond 6e30 s,
        past what the core divides by) is 0, a static load: a link's ``omega=1e-320`` gives 0.
    duration : float, optional
        Simulated time span in s, starting at t = 0. Left out, the window follows the system:
        :func:`following_duration` of m, k and c.
    duration_follows : bool, optional
        True when the duration follows the system. Left out, it is True exactly when no
        duration is given. It sticks through :func:`dataclasses.replace`: replacing m, k or the
        damping of a following configuration moves its window too, and setting a duration by
        ``replace`` needs ``duration_follows=False`` as well.
    parts : bool
        Whether the time page also draws the steady and transient parts of a forced response.

    Raises
    ------
    TypeError
        If ``damping`` is given together with ``c`` or ``zeta`` (the damping is given once).
    ValueError
        If m, k or a given duration is not positive, the damping or ω is negative, any number
        is not finite, or ``damping_mode`` is neither ``"c"`` nor ``"zeta"``.
    """

    m: float
    k: float
    damping_mode: str
    damping: float
    x0: float
    v0: float
    P0: float
    omega: float
    duration: float
    duration_follows: bool
    parts: bool

    def __init__(
        self,
        *,
        m: float = QUANTITIES["m"].start,
        k: float = QUANTITIES["k"].start,
        damping_mode: str | None = None,
        damping: float | None = None,
        c: float | None = None,
        zeta: float | None = None,
        x0: float = QUANTITIES["x0"].start,
        v0: float = QUANTITIES["v0"].start,
        P0: float = QUANTITIES["P0"].start,
        omega: float = QUANTITIES["omega"].start,
        duration: float | None = None,
        duration_follows: bool | None = None,
        parts: bool = False,
    ) -> None:
        if damping is not None and (c is not None or zeta is not None):
            raise TypeError("give the damping once: as damping (in damping_mode's unit), c or zeta")
        if damping_mode is None:
            damping_mode = "zeta" if zeta is not None and c is None else "c"
        if damping_mode not in DAMPING_MODES:
            raise ValueError(
                f"damping_mode must be one of {', '.join(DAMPING_MODES)}, got {damping_mode!r}"
            )
        if damping is None:
            given = c if damping_mode == "c" else zeta
            damping = QUANTITIES[damping_mode].start if given is None else given
        omega = validation.non_negative("omega", omega)
        follows = duration is None if duration_follows is None else duration_follows
        values = {
            "m": validation.positive("m", m),
            "k": validation.positive("k", k),
            "damping_mode": damping_mode,
            "damping": validation.non_negative(damping_mode, damping),
            "x0": validation.finite("x0", x0),
            "v0": validation.finite("v0", v0),
            "P0": validation.finite("P0", P0),
            "omega": 0.0 if omega < validation.MIN_POSITIVE else omega,
            "duration": None if duration is None else validation.positive("duration", duration),
            "duration_follows": bool(follows),
            "parts": parts,
        }
        for name, value in values.items():
            object.__setattr__(self, name, value)
        if follows:
            object.__setattr__(self, "duration", following_duration(self.oscillator))

    @functools.cached_property
    def oscillator(self) -> Oscillator:
        """The :class:`~sdofweb.oscillator.Oscillator` of m, k and the damping (built once)."""
        if self.damping_mode == "zeta":
            return Oscillator.from_zeta(m=self.m, k=self.k, zeta=self.damping)
        return Oscillator(m=self.m, c=self.damping, k=self.k)

    @property
    def c(self) -> float:
        """The damping coefficient in N·s/m: as given, or ζ c_c when damping is given as ζ."""
        return self.damping if self.damping_mode == "c" else self.oscillator.c

    @property
    def zeta(self) -> float:
        """The damping ratio (dimensionless): as given, or c / c_c when damping is given as c."""
        return self.damping if self.damping_mode == "zeta" else self.oscillator.zeta

    @property
    def forced(self) -> bool:
        """True when a force acts: P0 ≠ 0 and ω > 0 (P0 sin(ωt) with ω = 0 is no force at all)."""
        return self.P0 != 0.0 and self.omega > 0.0

    def times(self) -> np.ndarray:
        """Evenly spaced times in s from 0 to ``duration``, enough to draw the fastest motion.

        Returns
        -------
        numpy.ndarray
            About :data:`SAMPLES_PER_PERIOD` samples per period of max(ωn, ω), at least
            :data:`CHART_MIN_SAMPLES` and at most :data:`CHART_MAX_SAMPLES` points.
        """
        return np.linspace(0.0, self.duration, self.sample_count())

    def _span(self) -> tuple[float, float]:
        """The duration in s and the fastest circular frequency in rad/s, both range-checked."""
        duration = validation.positive("duration", self.duration)
        omega = validation.non_negative("omega", self.omega) if self.forced else 0.0
        return duration, max(self.oscillator.omega_n, omega)

    def sample_count(self) -> int:
        """Number of time samples drawn (see :meth:`times`).

        Returns
        -------
        int
            ceil(:data:`SAMPLES_PER_PERIOD` × duration × max(ωn, ω) / 2π) + 1, within
            :data:`CHART_MIN_SAMPLES` … :data:`CHART_MAX_SAMPLES` (duration in s, ωn and ω in
            rad/s; ω only when a force acts).

        Raises
        ------
        ValueError
            If the duration, ω or the oscillator's parameters are out of range.
        """
        duration, fastest = self._span()
        periods = duration * fastest / (2.0 * math.pi)
        return int(
            np.clip(
                math.ceil(SAMPLES_PER_PERIOD * periods) + 1, CHART_MIN_SAMPLES, CHART_MAX_SAMPLES
            )
        )

    def samples_per_period(self) -> float:
        """Samples per period of the fastest oscillation drawn; below about 10 the curve aliases.

        Returns
        -------
        float
            (:meth:`sample_count` − 1) divided by the number of periods of max(ωd, ω) in the
            duration (ωd in rad/s when the motion oscillates, ω only when a force acts; ωd,
            not ωn: near ζ = 1⁻ the damped period 2π/ωd is far longer than the window); inf
            when nothing oscillates (a free motion critically damped or overdamped).

        Raises
        ------
        ValueError
            If the duration, ω or the oscillator's parameters are out of range.
        """
        duration, _ = self._span()
        fastest = max(self.oscillator.omega_d, self.omega if self.forced else 0.0)
        if fastest == 0.0:
            return math.inf
        return (self.sample_count() - 1) / (duration * fastest / (2.0 * math.pi))

    def response(self) -> Response | ForcedResponse:
        """The exact response over :meth:`times`: forced when a force acts (:attr:`forced`), else
        free.

        Returns
        -------
        Response or ForcedResponse
            x in m, v in m/s, a in m/s²; a ForcedResponse (with steady and transient parts)
            when a force acts.
        """
        t = self.times()
        if self.forced:
            return forced_response(
                self.oscillator, P0=self.P0, omega=self.omega, t=t, x0=self.x0, v0=self.v0
            )
        return free_response(self.oscillator, x0=self.x0, v0=self.v0, t=t)

    def to_query(self, controls: Set[str] | None = None) -> dict[str, str]:
        """The URL query parameters that reproduce this configuration (shortest exact floats).

        A duration that follows the system is left out, so the link's window follows it too.

        Parameters
        ----------
        controls : set of str, optional
            Only the values of these controls of :data:`CONTROLS` (a page's, for a link to what
            it shows); every control when None.

        Returns
        -------
        dict of str to str
            ``damping_mode``, then each quantity of :data:`QUANTITIES` in its unit (``"2"`` for
            2.0) but the unused one of c and ζ and a following duration, then ``parts=1`` when the
            parts are drawn; :func:`sdofweb.app._query.parse_query` reads it back.

        Examples
        --------
        >>> Config().to_query({"m", "k"})
        {'m': '2', 'k': '8'}
        """
        chosen = CONTROLS.keys() if controls is None else controls
        inactive = "c" if self.damping_mode == "zeta" else "zeta"
        query = {"damping_mode": self.damping_mode} if "damping" in chosen else {}
        for name in QUANTITIES:
            if (
                name != inactive
                and control_of(name) in chosen
                and not (name == "duration" and self.duration_follows)
            ):
                query[name] = _exact_text(getattr(self, name))
        if self.parts and "parts" in chosen:
            query["parts"] = "1"
        return query

    def same_system(self, other: Config) -> bool:
        """True when both describe the same motion (damping compared as c, to 1e-9 relative).

        Parameters
        ----------
        other : Config
            The configuration to compare with.

        Returns
        -------
        bool
            Whether m, k, x0, v0, P0, ω and the duration agree to 1e-9 relative, and the
            oscillators' c to 1e-9 relative or 1e-12 N·s/m; the damping mode, whether the
            duration follows and ``parts`` are not compared.
        """
        for name in ("m", "k", "x0", "v0", "P0", "omega", "duration"):
            if not math.isclose(getattr(self, name), getattr(other, name), rel_tol=1e-9):
                return False
        return math.isclose(self.oscillator.c, other.oscillator.c, rel_tol=1e-9, abs_tol=1e-12)


def _exact_text(value: float) -> str:
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


@dataclass(frozen=True)
class Preset:
    """A named configuration from the paper or the classroom.

    Attributes
    ----------
    key : str
        Identifier, usable in the URL as ``?preset=<key>``.
    title : str
        Full name, shown on the preset's page.
    config : Config
        The values the preset puts in the sidebar.
    note : str
        One sentence on what the preset shows.
    paper_error : str or None
        One sentence on what the paper's printed script gets wrong, if anything.
    comparison_c : tuple of float
        Further damping coefficients in N·s/m whose displacement the time page draws alongside.
    page : str
        File name (without ``.py``) of the page that shows what the note describes.
    name : str
        Short name shown in the sidebar's preset picker: at most :data:`PRESET_NAME_LENGTH`
        characters, so that the picker shows it whole.
    """

    key: str
    title: str
    config: Config
    note: str
    paper_error: str | None = None
    comparison_c: tuple[float, ...] = ()
    page: str = "time_response"
    name: str = ""


#: Longest preset name the sidebar's picker shows whole.
PRESET_NAME_LENGTH = 24

_FIG_612_PERIOD = 2.0 * math.pi / math.sqrt(1000.0 / 100.0)

#: The presets, in picker order. The first is the default configuration.
PRESETS: tuple[Preset, ...] = (
    Preset(
        "fig-4.1.1",
        "Paper Fig. 4.1.1: lightly damped free vibration",
        Config(),
        "m = 2 kg, k = 8 N/m, c = 1 N·s/m released from x₀ = 0.3 m with v₀ = 0.5 m/s: the "
        "displacement decays inside the envelope ±X e^(−σt); velocity and acceleration decay at "
        "the same rate σ, inside envelopes of their own.",
        "The paper titles this section free vibration without damping, but its script uses "
        "c = 1 N·s/m (ζ = 0.125), so the motion it plots decays.",
        name="Fig. 4.1.1: free decay",
    ),
    Preset(
        "fig-5.2",
        "Paper Fig. 5.2: over-, critically and underdamped",
        Config(m=2.0, k=288.0, c=48.0, x0=0.1, v0=0.0, duration=1.4),
        "m = 2 kg, k = 288 N/m from x₀ = 0.1 m: the sidebar holds the critical damping "
        "c = 48 N·s/m, and the chart also draws the paper's c = 288 (overdamped) and "
        "c = 10 N·s/m (underdamped).",
        "The paper's script does not run as printed: its plotting loop has an else without an if "
        "and uses a label3 it never defines.",
        comparison_c=(288.0, 10.0),
        page="damping_regimes",
        name="Fig. 5.2: three regimes",
    ),
    Preset(
        "fig-6.1.2",
        "Paper Fig. 6.1.2: slowly decaying free vibration",
        Config(m=100.0, k=1000.0, c=25.0, x0=0.01, v0=0.0, duration=15.0 * _FIG_612_PERIOD),
        "m = 100 kg, k = 1000 N/m, c = 25 N·s/m (ζ = 0.0395) from x₀ = 0.01 m over 15 natural "
        "periods: the amplitude shrinks by e^(−δ) = 0.78 each cycle.",
        "The paper titles this forced undamped vibration, but its script computes a free damped "
        "response with exp(+ζωn t), which grows instead of decaying.",
        name="Fig. 6.1.2: slow decay",
    ),
    Preset(
        "fig-7.1",
        "Paper Fig. 7.1: frequency response, ζ = 0.1",
        Config(
            m=1.0,
            k=1.0,
            damping_mode="zeta",
            zeta=0.1,
            x0=0.0,
            v0=0.0,
            P0=1.0,
            omega=1.0,
        ),
        "m = 1 kg, k = 1 N/m, ζ = 0.1 driven at resonance ω = ωn = 1 rad/s: the frequency page "
        "shows this system over the paper's family ζ = 0.1 … 1.0.",
        "The paper's script labels the phase plot's axis 'magnitude'. (It plots arg H, from 0 "
        "down to −180°: not an error but the other sign convention, the lag ψ = −arg H shown "
        "here.)",
        page="frequency_response",
        name="Fig. 7.1: FRF, ζ = 0.1",
    ),
    Preset(
        "beats",
        "Classic: beats (undamped, ω near ωn)",
        Config(m=1.0, k=1.0, c=0.0, x0=0.0, v0=0.0, P0=0.1, omega=0.9, duration=140.0),
        "No damping and ω = 0.9 ωn: the free and forced parts drift in and out of phase, so the "
        "amplitude swells and fades with the beat period 2π/|ωn − ω| = 62.8 s.",
        page="forced_vibration",
        name="Beats: ω near ωn",
    ),
    Preset(
        "resonance",
        "Classic: undamped resonance (ω = ωn)",
        Config(m=1.0, k=1.0, c=0.0, x0=0.0, v0=0.0, P0=0.1, omega=1.0, duration=60.0),
        "No damping and ω = ωn exactly: there is no steady state, and the amplitude grows "
        "linearly as P₀t/(2mωn).",
        page="forced_vibration",
        name="Undamped resonance",
    ),
    Preset(
        "light-damping-resonance",
        "Classic: lightly damped resonance (ζ = 0.05)",
        Config(
            m=1.0,
            k=1.0,
            damping_mode="zeta",
            zeta=0.05,
            x0=0.0,
            v0=0.0,
            P0=0.1,
            omega=1.0,
        ),
        "ζ = 0.05 driven at ω = ωn: the amplitude builds up over a few 1/σ = 20 s to "
        "Q = 10 times the static deflection, lagging the force by 90°.",
        page="forced_vibration",
        name="Resonance, ζ = 0.05",
    ),
    Preset(
        "critical-damping",
        "Classic: critical damping (ζ = 1)",
        Config(m=1.0, k=1.0, damping_mode="zeta", zeta=1.0, x0=0.1, v0=0.0, duration=10.0),
        "ζ = 1 exactly, released from rest: the fastest return to rest without overshoot.",
        name="Critical damping, ζ = 1",
    ),
)

PRESETS_BY_KEY: dict[str, Preset] = {preset.key: preset for preset in PRESETS}


#: Static deflection P0/k in m of the force :func:`drive` gives a system starting at x0 = 0 (from
#: any other x0 it is |x0|/2, so that the forced motion compares in size with the free one) ...
DRIVE_DEFLECTION = 0.05
#: ... and its frequency ratio ω/ωn when the sidebar's ω is 0: near resonance, not at it.
DRIVE_BETA = 0.9


def drive(config: Config) -> dict[str, float]:
    """The force P0 sin(ωt) that the forced-vibration page drives a configuration with.

    Parameters
    ----------
    config : Config
        The sidebar's configuration, usually free (P0 = 0) or with ω = 0.

    Returns
    -------
    dict of str to float
        ``{"P0": ..., "omega": ...}`` in N and rad/s: the configuration's P0 if it is not 0,
        otherwise k times a static deflection of |x0|/2 (:data:`DRIVE_DEFLECTION` when x0 = 0);
        the configuration's ω if it is above 0, otherwise :data:`DRIVE_BETA` times ωn. A force
        or frequency made here stays within its slider's range.

    Raises
    ------
    ValueError
        If the configuration's P0 or ω is not a finite number.
    """
    P0 = validation.finite("P0", config.P0)
    omega = validation.finite("omega", config.omega)
    deflection = 0.5 * abs(config.x0) or DRIVE_DEFLECTION
    omega_n = config.oscillator.omega_n
    return {
        "P0": P0 or min(config.k * deflection, QUANTITIES["P0"].maximum),
        "omega": omega if omega > 0.0 else min(DRIVE_BETA * omega_n, QUANTITIES["omega"].maximum),
    }


def matching_preset(config: Config) -> Preset | None:
    """The first preset describing the same motion as ``config``, or None.

    Parameters
    ----------
    config : Config
        The configuration to look up.

    Returns
    -------
    Preset or None
        The first of :data:`PRESETS` whose configuration is :meth:`Config.same_system` as
        ``config``; None when there is none.
    """
    return next((p for p in PRESETS if p.config.same_system(config)), None)
