"""From a student's file to an identified free decay: the column, the window and the damping.

The steps the Identify page takes, and :func:`identify_file` takes in one call:

1. :func:`sdofweb.readers.read_dataset` reads the file into channels;
2. :func:`channel_record` puts a channel on a uniform grid in SI units (:data:`UNITS`: a
   displacement, a velocity, an acceleration, an angle, an angular rate, a voltage, or a signal
   without a unit);
3. :func:`free_decay_segment` proposes the window: the release is the largest crest after which
   the envelope decays (the Hilbert envelope of the record band-passed around its strongest
   spectral line, smoothed over a period), and the end is where the envelope sinks into the
   noise (twice its floor) or grows again (a push, a hand, energy coming back from another axis);
4. :func:`identify_record` fits the window (:func:`sdofweb.identification.identify_free_decay`)
   and, when the fit leaves structure (a second mode, hum, drift), fits the record band-passed
   around the strongest line too and keeps the closer fit, saying so (a record refused as it is
   stays refused: a filter rings, and filtered noise would look like a decay); it flags a
   window with fewer than :data:`ALIAS_SAMPLES_PER_CYCLE` samples a cycle (an alias of a faster
   motion looks the same) and compares viscous with dry-friction (Coulomb) damping on the crests
   (:func:`damping_models`);
5. :func:`choose_channel` proposes the column with the strongest free decay, and warns when
   another oscillates at another frequency (a phone pendulum's radial a_x at twice the swing's).
"""

from __future__ import annotations

import dataclasses
import math
import os
from dataclasses import dataclass

import numpy as np
from scipy import interpolate, optimize, signal

from sdofweb import identification, measurement, readers
from sdofweb.elements import STANDARD_GRAVITY
from sdofweb.identification import Identification
from sdofweb.measurement import Record
from sdofweb.readers import Channel, Dataset

__all__ = [
    "ALIAS_SAMPLES_PER_CYCLE",
    "ANGULAR_QUANTITIES",
    "DECIMATED_SAMPLES_PER_CYCLE",
    "LINEAR_QUANTITIES",
    "MAX_BRIDGED_STEPS",
    "MAX_FIT_SAMPLES",
    "MAX_MODES",
    "MAX_SCORED_CHANNELS",
    "MIN_SAMPLES_PER_CYCLE",
    "MODE_LINE_SHARE",
    "UNITS",
    "DampingModels",
    "FileIdentification",
    "Identified",
    "RecordIdentification",
    "Segment",
    "channel_record",
    "choose_channel",
    "coulomb_local_zeta",
    "damping_models",
    "free_decay_segment",
    "identify_file",
    "identify_record",
    "quantity_of",
    "spectral_lines",
    "what_is_identified",
]

#: Units read from a column's name: (quantity, SI unit, factor to it). A name without a known
#: unit is a "signal" in its own units (counts, pixels, arbitrary units).
UNITS: dict[str, tuple[str, str, float]] = {
    "m": ("displacement", "m", 1.0),
    "cm": ("displacement", "m", 1e-2),
    "mm": ("displacement", "m", 1e-3),
    "µm": ("displacement", "m", 1e-6),
    "um": ("displacement", "m", 1e-6),
    "m/s": ("velocity", "m/s", 1.0),
    "cm/s": ("velocity", "m/s", 1e-2),
    "mm/s": ("velocity", "m/s", 1e-3),
    "m/s^2": ("acceleration", "m/s²", 1.0),
    "m/s²": ("acceleration", "m/s²", 1.0),
    "m/s2": ("acceleration", "m/s²", 1.0),
    "cm/s^2": ("acceleration", "m/s²", 1e-2),
    "g": ("acceleration", "m/s²", STANDARD_GRAVITY),
    "rad": ("angle", "rad", 1.0),
    "°": ("angle", "rad", math.pi / 180.0),
    "deg": ("angle", "rad", math.pi / 180.0),
    "rad/s": ("angular rate", "rad/s", 1.0),
    "°/s": ("angular rate", "rad/s", math.pi / 180.0),
    "deg/s": ("angular rate", "rad/s", math.pi / 180.0),
    "rpm": ("angular rate", "rad/s", math.pi / 30.0),
    "rad/s^2": ("angular acceleration", "rad/s²", 1.0),
    "rad/s²": ("angular acceleration", "rad/s²", 1.0),
    "°/s^2": ("angular acceleration", "rad/s²", math.pi / 180.0),
    "deg/s^2": ("angular acceleration", "rad/s²", math.pi / 180.0),
    "v": ("voltage", "V", 1.0),
    "mv": ("voltage", "V", 1e-3),
    "counts": ("signal", "counts", 1.0),
    "count": ("signal", "counts", 1.0),
    "cts": ("signal", "counts", 1.0),
}

#: The quantities of a translation (a mass on a spring) and of a rotation (a torsion pendulum,
#: a rotary sensor's angle): what k and c mean for each (:func:`what_is_identified`).
LINEAR_QUANTITIES = ("displacement", "velocity", "acceleration")
ANGULAR_QUANTITIES = ("angle", "angular rate", "angular acceleration")

#: Fewer samples than this a cycle are refused: the frequency cannot be told from its aliases.
MIN_SAMPLES_PER_CYCLE = 2.5

#: Fewer samples than this a cycle are flagged: a motion faster than half the sampling rate
#: would show as this slower one (4 Hz sampled at 5 Hz looks like 1 Hz), with another ζ.
ALIAS_SAMPLES_PER_CYCLE = 10.0

#: Gaps up to this many sampling steps (a few unmarked video frames) are bridged by straight
#: lines; a wider one is refused (a pause: choose a window on one side of it).
MAX_BRIDGED_STEPS = 12.0

#: A record longer than this is decimated before the fit (:func:`channel_record`): a million
#: samples cost a fit about 0.4 GB and several seconds, and tell no more about ζ and fn.
MAX_FIT_SAMPLES = 200_000

#: Decimation keeps at least this many samples a cycle of the record's strongest line.
DECIMATED_SAMPLES_PER_CYCLE = 40.0

#: The most channels :func:`choose_channel` fits to choose one (a PASCO file can hold 50).
MAX_SCORED_CHANNELS = 60

_TWO_PI = 2.0 * math.pi
#: The envelope ends in the noise below this many times its floor.
_NOISE_FLOOR_RATIO = 2.0
#: The envelope grows again when it rises this many times above its lowest since the release,
#: and by this fraction of the release's amplitude.
_REGROWTH_RATIO = 1.3
_REGROWTH_SHARE = 0.1
#: Growing again this many times above the lowest (and by twice that share) is energy coming back.
_STRONG_REGROWTH = 1.5
#: An envelope that ends below this share of its value a quarter of the record before is still
#: falling: the record ends before the motion sinks into the noise.
_STILL_FALLING = 0.7
#: A floor above this share of the release amplitude is no noise floor: the motion goes on.
_FLOOR_SHARE = 0.25
#: A spectral line this high against the strongest is another mode (:func:`spectral_lines`).
MODE_LINE_SHARE = 0.1

#: The most modes :func:`spectral_lines` reports.
MAX_MODES = 4

#: Crests below this share of the largest are not used to tell viscous from dry friction.
_CREST_SHARE = 0.1
#: Band-pass around the strongest line: from f0 / _BAND to f0 * _BAND.
_BAND = 1.5
#: Two channels' frequencies differ when their ratio is further than this from 1.
_OTHER_FREQUENCY = 0.05
#: A column whose amplitude grows again is reported beside the chosen one when its standard
#: deviation is above this share of the chosen one's (the other axis of a swing, not its noise).
_SWAPPING_SHARE = 0.2
#: Samples a channel is scored on at most (every k-th of a longer record).
_SCORE_SAMPLES = 20_000


@dataclass(frozen=True)
class Segment:
    """A proposed free-decay window and why.

    Attributes
    ----------
    t_start, t_end : float
        The window in s.
    frequency : float
        The strongest spectral line the envelope was taken around, in Hz.
    regrowths : int
        How many times the envelope grows again after falling (a spherical pendulum swapping
        energy between its axes, beats, pushes): 0 for a clean free decay.
    reason : str
        One sentence: what the start and the end are.
    """

    t_start: float
    t_end: float
    frequency: float
    regrowths: int
    reason: str


@dataclass(frozen=True)
class Identified:
    """What a record of a quantity identifies: ωn and ζ always, k and c only for a known motion.

    ζ and ωn come from the shape of the decay, whatever the unit measured (a scale factor, an
    offset such as gravity in an accelerometer's reading, a derivative: all decay alike). The
    stiffness and the damping coefficient need the inertia of the coordinate the record is a
    measure of: a mass in kg for a translation, a moment of inertia in kg·m² for a rotation.

    Attributes
    ----------
    motion : str
        ``"translation"``, ``"rotation"`` or ``""`` when the quantity does not tell (a voltage,
        counts, a signal without a unit).
    inertia, inertia_symbol, inertia_unit : str
        ``"mass"``, ``"m"``, ``"kg"``, or ``"moment of inertia"``, ``"J"``, ``"kg·m²"``;
        empty without a motion.
    stiffness_unit, damping_unit : str
        ``"N/m"`` and ``"N·s/m"``, or ``"N·m/rad"`` and ``"N·m·s/rad"``; empty without a motion.
    sentence : str
        What is identified and why, one or two sentences for the page.
    """

    motion: str
    inertia: str
    inertia_symbol: str
    inertia_unit: str
    stiffness_unit: str
    damping_unit: str
    sentence: str


def what_is_identified(quantity: str, unit: str = "") -> Identified:
    """What a record of ``quantity`` identifies: ωn and ζ, and k and c in which units.

    Parameters
    ----------
    quantity : str
        As :func:`quantity_of` gives it (``"displacement"``, ``"angle"``, ``"voltage"``, ...).
    unit : str
        The record's unit, quoted in the sentence (``"V"``, ``"counts"``).

    Returns
    -------
    Identified
        Translation for a displacement, velocity or acceleration (k in N/m, c in N·s/m from a
        mass in kg), rotation for an angle, angular rate or angular acceleration (κ in N·m/rad,
        c in N·m·s/rad from a moment of inertia in kg·m²), neither for anything else.
    """
    article = "An" if quantity[:1] in ("a", "e", "i", "o", "u") else "A"
    if quantity in LINEAR_QUANTITIES:
        return Identified(
            "translation",
            "mass",
            "m",
            "kg",
            "N/m",
            "N·s/m",
            f"{article} {quantity} record identifies ωn and ζ; with the mass m in kg it gives the "
            "stiffness k = m ωn² in N/m and the damping coefficient c = 2ζ√(km) in N·s/m.",
        )
    if quantity in ANGULAR_QUANTITIES:
        return Identified(
            "rotation",
            "moment of inertia",
            "J",
            "kg·m²",
            "N·m/rad",
            "N·m·s/rad",
            f"{article} {quantity} record (a rotation: a torsion pendulum, a rotary sensor) "
            "identifies "
            "ωn and ζ; with the moment of inertia J in kg·m² it gives the torsional stiffness "
            "κ = J ωn² in N·m/rad and the damping coefficient c = 2ζ√(κJ) in N·m·s/rad, not "
            "N/m and N·s/m.",
        )
    measured = (
        f"{article.lower()} {quantity} in {unit}"
        if unit
        else f"{article.lower()} {quantity} without a unit"
    )
    return Identified(
        "",
        "",
        "",
        "",
        "",
        "",
        f"The record is {measured}: ωn and ζ are identified (they do not depend on the unit "
        "measured), but k and c are not shown, since the record does not say whether it "
        "measures a translation (k in N/m from a mass) or a rotation (κ in N·m/rad from a "
        "moment of inertia); name the column's unit (m, m/s², g, rad, °) to get them.",
    )


@dataclass(frozen=True)
class DampingModels:
    """Viscous against dry-friction damping, judged on the crests of the window.

    Attributes
    ----------
    crest_times : numpy.ndarray
        Times of the crests (both signs), in s.
    crest_amplitudes : numpy.ndarray
        Their heights above the baseline, in the record's unit.
    viscous_rms, coulomb_rms : float
        The rms misfit of the crests to an exponential envelope A e^{−σt} and to a straight
        one A − r t (dry friction), in the record's unit.
    better : str
        ``"viscous"`` or ``"Coulomb"``: the model whose misfit is smaller.
    drop_per_cycle : float
        The straight envelope's fall per cycle, in the record's unit: 4 F/k for dry friction.
    local_zeta : numpy.ndarray
        ζ from each pair of crests a cycle apart, ln(A_i / A_{i+2}) / 2π; constant for viscous
        damping, growing as the amplitude falls for dry friction.
    local_amplitude : numpy.ndarray
        The mean amplitude of each pair, in the record's unit.
    friction_displacement : float or None
        F/k for dry friction: the drop per cycle over 4 ωn^p, with p = 0, 1, 2 for a position,
        a rate and an acceleration (their crests fall by 4F/k, 4F/k·ωn and 4F/k·ωn² a cycle),
        in m for a translation and rad for a rotation; None for a voltage or counts.
    """

    crest_times: np.ndarray
    crest_amplitudes: np.ndarray
    viscous_rms: float
    coulomb_rms: float
    better: str
    drop_per_cycle: float
    local_zeta: np.ndarray
    local_amplitude: np.ndarray
    friction_displacement: float | None


#: The power p of ωn between a quantity's crest drop and F/k (4F/k·ωn^p a cycle).
_DERIVATIVE_ORDER = {
    "displacement": 0,
    "angle": 0,
    "velocity": 1,
    "angular rate": 1,
    "acceleration": 2,
    "angular acceleration": 2,
}


def coulomb_local_zeta(amplitude: np.ndarray, drop_per_cycle: float) -> np.ndarray:
    """The ζ that crests a cycle apart show under dry friction, at their mean amplitude.

    The crests fall by D = 4F/k a cycle, so a pair of mean amplitude A is A + D/2 and
    A − D/2, and ln((A + D/2) / (A − D/2)) / 2π ≈ D / (2πA) grows as the amplitude falls
    (a viscous damper gives the same ζ at every amplitude).

    Parameters
    ----------
    amplitude : numpy.ndarray
        Mean amplitudes, in the unit of ``drop_per_cycle``, > D/2.
    drop_per_cycle : float
        D, the fall of the crests per cycle, >= 0.

    Returns
    -------
    numpy.ndarray
        ζ (dimensionless), one for each amplitude.

    Raises
    ------
    ValueError
        If ``drop_per_cycle`` is negative or not finite, or an amplitude is not above D/2.
    """
    drop = float(drop_per_cycle)
    if not (math.isfinite(drop) and drop >= 0.0):
        raise ValueError(f"drop_per_cycle must be finite and >= 0, got {drop_per_cycle!r}")
    amplitude = _finite_values("amplitude", amplitude)
    half = 0.5 * drop
    if amplitude.size and float(np.min(amplitude)) <= half:
        raise ValueError(
            f"amplitude must be above half the drop per cycle ({half:g}), "
            f"got amplitude = {float(np.min(amplitude))!r}"
        )
    with np.errstate(over="ignore", divide="ignore"):
        zeta = np.log1p(2.0 * half / (amplitude - half)) / _TWO_PI
    if not np.all(np.isfinite(zeta)):
        raise ValueError(
            f"amplitude must be above half the drop per cycle ({half:g}) by more than rounding, "
            f"got amplitude = {float(np.min(amplitude))!r}"
        )
    return zeta


@dataclass(frozen=True)
class RecordIdentification:
    """A record's identification with what was chosen on the way.

    Attributes
    ----------
    record : Record
        The whole record, uniform, in SI units (``quantity`` and ``unit`` from :data:`UNITS`).
    segment : Segment
        The window proposed (the window used is ``identification.t[0]`` to ``[-1]``).
    identification : Identification
        The fit of the window (of the band-passed record when ``band`` is set).
    band : tuple of float or None
        The band-pass in Hz applied before the fit, or None.
    damping : DampingModels or None
        Viscous against Coulomb, None with fewer than four crests.
    choices : tuple of str
        What was chosen, one sentence each (window, band).
    warnings : tuple of str
        What makes the result doubtful beyond the fit's own warnings (aliasing, regrowth,
        dry friction).
    identified : Identified
        What the record's quantity identifies: ωn and ζ, and k and c in which units, if any.
    """

    record: Record
    segment: Segment
    identification: Identification
    band: tuple[float, float] | None
    damping: DampingModels | None
    choices: tuple[str, ...]
    warnings: tuple[str, ...]
    identified: Identified


@dataclass(frozen=True)
class FileIdentification:
    """What :func:`identify_file` found: the file's channels, the one chosen and its fit.

    Attributes
    ----------
    dataset : Dataset
        The file as read.
    channel : Channel
        The channel identified.
    result : RecordIdentification
        Its identification, the window and what was chosen.
    choices : tuple of str
        Every choice made (format, column, window, band), one sentence each.
    warnings : tuple of str
        Every warning (other columns at other frequencies, aliasing, the fit's), one line each.
    """

    dataset: Dataset
    channel: Channel
    result: RecordIdentification
    choices: tuple[str, ...]
    warnings: tuple[str, ...]


def quantity_of(unit: str) -> tuple[str, str, float]:
    """The quantity a unit measures, its SI unit and the factor to it.

    Parameters
    ----------
    unit : str
        As a column's name gives it (``"m/s^2"``, ``"°"``, ``"mV"``, ``""``).

    Returns
    -------
    tuple
        (quantity, SI unit, factor): e.g. ``("angle", "rad", π/180)`` for ``"°"``, and
        ``("signal", unit, 1.0)`` for a unit not in :data:`UNITS` (counts, pixels, none).
    """
    key = unit.strip() if isinstance(unit, str) else ""
    found = UNITS.get(key) or UNITS.get(key.casefold())
    if found is None:
        return ("signal", key, 1.0)
    return found


def channel_record(channel: Channel) -> Record:
    """A channel on a uniform time grid, in the SI unit of its quantity.

    Parameters
    ----------
    channel : Channel
        From :func:`sdofweb.readers.read_dataset`.

    Returns
    -------
    Record
        ``quantity`` and ``unit`` from :func:`quantity_of`; ``notes`` say when uneven sampling
        was interpolated, gaps were bridged, or a record of more than :data:`MAX_FIT_SAMPLES`
        samples was decimated.

    Raises
    ------
    ValueError
        When the channel holds a gap wider than :data:`MAX_BRIDGED_STEPS` steps
        (an unmarked stretch of video frames, a logger that paused) or too few samples.
    """
    quantity, unit, factor = quantity_of(channel.unit)
    t, y = np.asarray(channel.t, float), np.asarray(channel.y, float) * factor
    if t.size < measurement.MIN_SAMPLES:
        raise ValueError(f"{channel.name!r} holds only {t.size} samples")
    steps = np.diff(t)
    step = float(np.median(steps))
    notes = []
    if not (step > 0.0 and math.isfinite(step)):
        raise ValueError(f"the time of {channel.name!r} does not increase")
    if np.max(np.abs(steps - step)) > measurement.UNEVEN_TOLERANCE * step:
        widest = int(np.argmax(steps))
        if steps[widest] > MAX_BRIDGED_STEPS * step:
            raise ValueError(
                f"{channel.name!r} has a gap of {steps[widest]:.3g} s after t = {t[widest]:.4g} s "
                f"({steps[widest] / step:.0f} sampling steps: unmarked frames or a pause); "
                "choose a window on one side of it or mark the missing frames"
            )
        count = math.floor((t[-1] - t[0]) / step * (1.0 + 1e-12)) + 1
        grid = t[0] + step * np.arange(count)
        y = np.interp(grid, t, y)
        gaps = np.flatnonzero(steps > measurement.MAX_GAP_STEPS * step)
        bridged = (
            f"; {gaps.size} gaps of up to {steps[widest] / step:.0f} steps (unmarked frames, "
            f"the first after t = {t[gaps[0]]:.4g} s) bridged by straight lines"
            if gaps.size
            else ""
        )
        notes.append(
            f"uneven sampling (steps {steps.min() * 1e3:.4g} to {steps.max() * 1e3:.4g} ms): "
            f"resampled to a uniform {step * 1e3:.4g} ms step by linear interpolation{bridged}"
        )
        t = grid
    if t.size > MAX_FIT_SAMPLES:
        t, y, note = _decimated(t, y)
        if note:
            notes.append(note)
    return Record(
        t=t,
        y=y,
        quantity=quantity,
        unit=unit,
        time_name=channel.time_name,
        value_name=channel.name,
        notes=tuple(notes),
    )


def _decimated(t: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, str]:
    """A long record brought to at most :data:`MAX_FIT_SAMPLES` samples by an anti-aliased,
    zero-phase decimation (:func:`scipy.signal.decimate`, FIR), keeping at least
    :data:`DECIMATED_SAMPLES_PER_CYCLE` samples a cycle of its strongest line; unchanged (and no
    note) when that leaves no whole factor of 2 or more."""
    rate = (t.size - 1) / (t[-1] - t[0])
    frequency = _strongest_line(t, y, padding=1)
    factor = min(
        math.ceil(t.size / MAX_FIT_SAMPLES),
        math.floor(rate / (DECIMATED_SAMPLES_PER_CYCLE * frequency)),
    )
    if factor < 2:
        return t, y, ""
    scale = _unit_scale(y)
    kept = signal.decimate(y / scale, factor, ftype="fir", zero_phase=True) * scale
    times = t[::factor][: kept.size]
    note = (
        f"{t.size:,} samples at {rate:.5g} Hz, {rate / frequency:.0f} a cycle of the strongest "
        f"line ({frequency:.4g} Hz): decimated by {factor} to {kept.size:,} samples at "
        f"{rate / factor:.5g} Hz (low-pass against aliasing, zero phase) before the fit and the "
        f"plot; beyond {MAX_FIT_SAMPLES:,} samples a record costs the server memory and time, and "
        f"{rate / factor / frequency:.0f} samples a cycle tell as much about ζ and fn"
    )
    return times, kept, note


def _strongest_line(t: np.ndarray, y: np.ndarray, *, padding: int = 4) -> float:
    """The strongest spectral line in Hz, above three cycles over the record (drift excluded),
    from an FFT zero-padded to ``padding`` times the record's length (up to a power of 2)."""
    step = (t[-1] - t[0]) / (t.size - 1)
    detrended = signal.detrend(y / _unit_scale(y))
    size = max(2 ** math.ceil(math.log2(t.size)) * padding, 256)
    spectrum = np.abs(np.fft.rfft(detrended * np.hanning(t.size), size))
    frequencies = np.fft.rfftfreq(size, step)
    spectrum[frequencies < 3.0 / (t[-1] - t[0])] = 0.0
    line = int(np.argmax(spectrum))
    if spectrum[line] <= 0.0:
        raise ValueError("the record does not oscillate: choose the column of the free decay")
    return float(frequencies[line])


def spectral_lines(t: np.ndarray, y: np.ndarray) -> tuple[float, ...]:
    """The record's separate spectral lines in Hz, strongest first: its modes.

    A line counts when its peak in the Hann-windowed spectrum is at least
    :data:`MODE_LINE_SHARE` of the strongest and it lies outside the band-pass
    (:func:`identify_record`) of every stronger line; drift (below three cycles over the
    record) is left out.

    Parameters
    ----------
    t, y : numpy.ndarray
        A uniform record: times in s and values.

    Returns
    -------
    tuple of float
        At most :data:`MAX_MODES` frequencies in Hz; one for a single free decay.

    Raises
    ------
    ValueError
        If ``t`` and ``y`` are not finite, of one size of at least 4 samples, with ``t``
        increasing.
    """
    t, y = _finite_values("t", t), _finite_values("y", y)
    if t.size != y.size or t.size < 4:
        raise ValueError(f"t and y must hold the same 4 or more samples, got {t.size} and {y.size}")
    span = float(t[-1]) - float(t[0])  # Python floats: an overflow gives inf, not a warning
    if not (span > 0.0 and math.isfinite(span * 4 * t.size)):
        raise ValueError(f"t must increase over a finite span, got t from {t[0]!r} to {t[-1]!r}")
    step = span / (t.size - 1)
    peak = float(np.max(np.abs(y)))
    detrended = signal.detrend(y / peak if peak > 0.0 else y)
    size = max(2 ** math.ceil(math.log2(t.size)) * 2, 256)
    spectrum = np.abs(np.fft.rfft(detrended * np.hanning(t.size), size))
    frequencies = np.fft.rfftfreq(size, step)
    spectrum[frequencies < 3.0 / span] = 0.0
    peaks, _ = signal.find_peaks(spectrum, height=MODE_LINE_SHARE * float(np.max(spectrum)))
    lines: list[float] = []
    for peak in peaks[np.argsort(spectrum[peaks])[::-1]]:
        frequency = float(frequencies[peak])
        if all(not (line / _BAND < frequency < line * _BAND) for line in lines):
            lines.append(frequency)
        if len(lines) == MAX_MODES:
            break
    return tuple(lines)


def _finite_values(name: str, values: object) -> np.ndarray:
    """``values`` as a flat float64 array of finite numbers of any size (a record may hold
    1e300: no magnitude bound here), or a ValueError naming ``name``."""
    try:
        array = np.asarray(values, dtype=np.float64).ravel()
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{name} must be numbers, got {type(values).__name__}") from None
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite, got NaN or infinity in {name}")
    return array


def _band(frequency: float, rate: float) -> tuple[float, float]:
    nyquist = 0.5 * rate
    return frequency / _BAND, min(frequency * _BAND, 0.95 * nyquist)


def _unit_scale(y: np.ndarray) -> float:
    """A scale bringing y to about 1, so that filters and FFTs neither overflow (1e300) nor
    underflow (1e-300); every decision here is the same for y and for a multiple of it."""
    spread = float(np.max(np.abs(y - np.median(y)))) if y.size else 0.0
    return spread if spread > 0.0 and math.isfinite(spread) else 1.0


def _band_passed(y: np.ndarray, rate: float, band: tuple[float, float]) -> np.ndarray:
    low, high = band
    nyquist = 0.5 * rate
    scale = _unit_scale(y)
    centred = y / scale - np.mean(y / scale)
    if not 0.0 < low < high < nyquist:
        return centred * scale
    sos = signal.butter(2, [low / nyquist, high / nyquist], btype="bandpass", output="sos")
    padding = min(3 * (2 * sos.shape[0] + 1) * 3, y.size - 1)
    return signal.sosfiltfilt(sos, centred, padlen=padding) * scale


def _envelope(t: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, float]:
    """The smoothed Hilbert envelope of y around its strongest line, and that line in Hz."""
    rate = (t.size - 1) / (t[-1] - t[0])
    frequency = _strongest_line(t, y)
    passed = _band_passed(y, rate, _band(frequency, rate))
    envelope = np.abs(signal.hilbert(passed))
    period = max(round(rate / frequency), 1)
    if period > 1 and period < envelope.size:
        kernel = np.ones(period) / period
        envelope = np.convolve(np.pad(envelope, period, mode="edge"), kernel, mode="same")
        envelope = envelope[period:-period]
    return envelope, frequency


def free_decay_segment(t: np.ndarray, y: np.ndarray) -> Segment:
    """Propose the free-decay window of a record: from the release to where it sinks into noise.

    Parameters
    ----------
    t : numpy.ndarray
        Uniform times in s (as :func:`channel_record` gives them).
    y : numpy.ndarray
        The values, shaped like ``t``.

    Returns
    -------
    Segment
        The window, the line it was found around and how often the envelope grew again.

    Raises
    ------
    ValueError
        When the record is too short or does not oscillate.
    """
    times, values = identification._signal(t, y)
    values = values / _unit_scale(values)  # the window does not depend on the scale
    envelope, frequency = _envelope(times, values)
    rate = (times.size - 1) / (times[-1] - times[0])
    period = max(round(rate / frequency), 1)
    top = _release_top(envelope, period)
    # The release: the largest crest of the oscillation within a period of the envelope's top.
    low, high = max(top - 2 * period, 0), min(top + period + 1, values.size)
    centre = float(np.median(values[top:]))
    release = low + int(np.argmax(np.abs(values[low:high] - centre)))
    peak = float(envelope[top])
    after = envelope[release:]
    floor = float(np.percentile(after, 5))
    end = values.size - 1
    reason_end = "the end of the record"
    # Noise is flat: an envelope still falling over the record's last quarter (past the
    # transform's edge) has not reached it, and its lowest values are the decay's, not a floor.
    quarter = after[: max(after.size - period, 1)]
    quarter = quarter[-max(quarter.size // 4, 1) :]
    still_falling = quarter[-1] < _STILL_FALLING * quarter[0]
    if floor < _FLOOR_SHARE * peak and not still_falling:
        below = np.flatnonzero(after < _NOISE_FLOOR_RATIO * floor)
        if below.size:
            end = release + int(below[0])
            reason_end = "where the motion sinks into the noise"
    # The envelope's first and last period are the filter's and the Hilbert transform's edges.
    inner = after.copy()
    inner[: min(period, inner.size)] = inner[min(period, inner.size - 1)]
    lowest = np.minimum.accumulate(inner)
    growing = (inner > _REGROWTH_RATIO * lowest) & (inner - lowest > _REGROWTH_SHARE * peak)
    growing[max(growing.size - period, 0) :] = False
    strong = (inner > _STRONG_REGROWTH * lowest) & (inner - lowest > 2 * _REGROWTH_SHARE * peak)
    strong[max(strong.size - period, 0) :] = False
    regrowths = _count_regrowths(strong)
    first_growth = np.flatnonzero(growing[: end - release + 1])
    if first_growth.size:
        grows_at = release + int(first_growth[0])
        end = release + int(np.argmin(after[: grows_at - release + 1]))
        reason_end = "where the amplitude starts to grow again"
    # At least three periods when the record has them.
    end = min(max(end, release + 3 * period), values.size - 1)
    start_time = float(times[release])
    reason_start = (
        "the start of the record"
        if release == 0
        else "the release (the largest crest after which the amplitude falls)"
    )
    reason = (
        f"From {start_time:.4g} s, {reason_start}, to {times[end]:.4g} s, {reason_end}, "
        f"around the strongest line at {frequency:.4g} Hz."
    )
    return Segment(start_time, float(times[end]), frequency, regrowths, reason)


def _release_top(envelope: np.ndarray, period: int) -> int:
    """The envelope's highest point among those it stays below for ten periods (or to the
    record's end): a crest at the end (a catch, a hand) is no release."""
    edge = min(period, envelope.size // 4)
    inner = envelope[edge : envelope.size - edge] if edge else envelope
    tops, _ = signal.find_peaks(inner)
    tops = np.concatenate(([0], tops)) if tops.size == 0 or tops[0] != 0 else tops
    best, best_score = 0, -1.0
    for top in tops:
        higher = np.flatnonzero(inner[top + 1 :] > inner[top])
        lasting = higher[0] + 1 if higher.size else inner.size - top
        score = float(inner[top]) * min(lasting / (10.0 * period), 1.0)
        if score > best_score:
            best, best_score = int(top), score
    return best + edge


def _count_regrowths(growing: np.ndarray) -> int:
    """Separate stretches where the envelope grows again."""
    if not growing.any():
        return 0
    rises = np.flatnonzero(np.diff(growing.astype(np.int8)) == 1)
    return int(rises.size + (1 if growing[0] else 0))


def damping_models(result: Identification, quantity: str = "displacement") -> DampingModels | None:
    """Viscous or dry friction? The crests of the window against an exponential and a straight
    envelope.

    Viscous damping makes the amplitude fall by the same factor each cycle, dry (Coulomb)
    friction by the same amount, 4F/k a cycle (:mod:`sdofweb.friction`). Each envelope is fitted
    to the crests above a tenth of the largest by least squares, with two parameters; the one
    with the smaller rms misfit explains the record better.

    Parameters
    ----------
    result : Identification
        A fitted window.
    quantity : str
        What the record measures (:data:`UNITS`), for F/k.

    Returns
    -------
    DampingModels or None
        None when the window holds fewer than four crests.
    """
    period = _TWO_PI / result.fit.omega_d
    step = (result.t[-1] - result.t[0]) / (result.t.size - 1)
    height = result.y - result.baseline
    distance = max(int(0.35 * period / step), 1)
    crests = []
    for sign in (1.0, -1.0):
        found, _ = signal.find_peaks(sign * height, distance=distance)
        crests += [(int(i), float(height[i])) for i in found if sign * height[i] > 0]
    crests.sort()
    # Keep alternating crests only (a noisy crest can be found twice).
    kept: list[tuple[int, float]] = []
    for index, value in crests:
        if kept and (kept[-1][1] > 0) == (value > 0):
            if abs(value) > abs(kept[-1][1]):
                kept[-1] = (index, value)
            continue
        kept.append((index, value))
    # Crests below a tenth of the largest are left out: there noise, and the stick at the end
    # (a dry-friction oscillator stops anywhere within F_s/k of its centre), would weigh as much
    # as the decay itself.
    tallest = max(abs(value) for _, value in kept)
    kept = [(index, value) for index, value in kept if abs(value) >= _CREST_SHARE * tallest]
    if len(kept) < 4:
        return None
    times = result.t[[i for i, _ in kept]]
    amplitudes = np.abs([value for _, value in kept])
    if np.any(amplitudes <= 0.0):
        return None
    scale = float(np.max(amplitudes))  # fitted at about 1: no overflow at 1e300
    scaled = amplitudes / scale
    # Both envelopes are fitted to the crests by least squares in the record's unit, so their
    # rms misfits compare: the exponential through its logarithm weighted by the amplitude
    # (δ ln A = δA / A), the straight line directly; two parameters each.
    log_fit = np.polyfit(times, np.log(scaled), 1, w=scaled)
    viscous = np.exp(np.polyval(log_fit, times))
    line_fit = np.polyfit(times, scaled, 1) * scale
    straight = np.polyval(line_fit / scale, times)
    viscous_rms = float(np.sqrt(np.mean((scaled - viscous) ** 2))) * scale
    coulomb_rms = float(np.sqrt(np.mean((scaled - straight) ** 2))) * scale
    pairs = amplitudes[:-2], amplitudes[2:]
    with np.errstate(divide="ignore", invalid="ignore"):
        local = np.log(pairs[0] / pairs[1]) / _TWO_PI
    return DampingModels(
        crest_times=times,
        crest_amplitudes=amplitudes,
        viscous_rms=viscous_rms,
        coulomb_rms=coulomb_rms,
        better="Coulomb" if coulomb_rms < viscous_rms else "viscous",
        drop_per_cycle=float(-line_fit[0] * period),
        local_zeta=local,
        local_amplitude=0.5 * (pairs[0] + pairs[1]),
        friction_displacement=(
            float(-line_fit[0] * period) / (4.0 * result.fit.omega_n ** _DERIVATIVE_ORDER[quantity])
            if quantity in _DERIVATIVE_ORDER
            else None
        ),
    )


def _alias_check(result: Identification) -> str | None:
    rate = (result.t.size - 1) / (result.t[-1] - result.t[0])
    frequency = result.fit.omega_d / _TWO_PI
    per_cycle = rate / frequency
    if per_cycle < MIN_SAMPLES_PER_CYCLE:
        raise ValueError(
            f"the record holds only {per_cycle:.2g} samples a cycle of the {frequency:.3g} Hz "
            "found: that frequency cannot be told from its aliases; record at ten samples a "
            "cycle or more"
        )
    if per_cycle < ALIAS_SAMPLES_PER_CYCLE:
        return (
            f"Only {per_cycle:.2g} samples a cycle of the {frequency:.3g} Hz found: a motion "
            f"faster than half the sampling rate ({0.5 * rate:.3g} Hz) would show here as this "
            f"slower one (for instance {rate - frequency:.3g} Hz as {frequency:.3g} Hz), with "
            "another ζ; trust neither ζ nor fn until a record at ten samples a cycle or more "
            "agrees."
        )
    return None


#: A band-passed record is a free decay only when its amplitude falls below this share of
#: where it starts, within the window: a steady vibration filtered is one steady tone.
_DECAYED_SHARE = 0.5

#: A band-passed record's first and last cycles, and those after the release, are the
#: filter's transients (zero phase spreads them both ways): left out of a proposed window.
_SETTLING_CYCLES = 3


def _settled(
    record: Record,
    frequency: float,
    start: float,
    end: float,
    t_start: float | None,
    t_end: float | None,
) -> dict[str, float]:
    """The window without the band-pass filter's transients (unless set by hand)."""
    settle = _SETTLING_CYCLES / frequency
    if t_start is None:
        start = min(start + settle, end)
    if t_end is None:
        end = max(min(end, record.t[-1] - settle), start)
    return {"t_start": float(start), "t_end": float(end)}


def _without_noise_check(result: Identification) -> Identification:
    """A band-passed fit without the residual-to-noise remark: the filter removes the noise
    that remark measures the residual against, so it would always fire."""
    kept = tuple(w for w in result.warnings if not w.startswith("The fit leaves a residual"))
    return dataclasses.replace(result, warnings=kept)


#: Mains frequencies in Hz: a hum is a steady line at one of them or a harmonic (or its alias).
_MAINS_FREQUENCIES = (50.0, 60.0)
#: Harmonics of the mains looked for (a rectifier's hum holds the second and third).
_MAINS_HARMONICS = 3
#: Mains frequency wanders by up to this much in Hz; the hum's line is looked for within it.
_MAINS_WANDER = 0.5
#: A hum line is removed when its amplitude is this many standard errors (of a tone fitted to
#: the record's own spread) high.
_HUM_SIGNIFICANCE = 6.0
#: Drift is taken out by a high-pass filter at the strongest line over this factor.
_DRIFT_CUTOFF = 3.0
#: A drift (what the high-pass takes out) whose range is above this share of the decay's
#: amplitude is removed.
_DRIFT_SHARE = 0.02
#: Noisy records with more samples a cycle than twice this are averaged down to about this many.
_AVERAGED_SAMPLES_PER_CYCLE = 20


def _mains_hum(t: np.ndarray, y: np.ndarray, frequency: float) -> tuple[np.ndarray, list[float]]:
    """The record without its mains hum, and the hum lines removed (in Hz, as sampled).

    Each mains frequency and harmonic (:data:`_MAINS_FREQUENCIES`), folded into the sampled band
    (50 Hz sampled at 100 Hz is a line at the Nyquist frequency), away from the decay's band, is
    found within :data:`_MAINS_WANDER` Hz on a zero-padded spectrum, refined, and subtracted as
    a steady tone fitted by least squares when it stands out. Subtracting a fitted tone leaves
    white noise white (a filter would colour it, and the fit's standard errors assume white).
    """
    rate = (t.size - 1) / (t[-1] - t[0])
    duration = float(t[-1] - t[0])
    tau = t - t[0]
    removed: list[float] = []
    low, high = _band(frequency, rate)
    cleaned = y - np.mean(y)
    for base in _MAINS_FREQUENCIES:
        for harmonic in range(1, _MAINS_HARMONICS + 1):
            line = harmonic * base
            line = abs(line - rate * round(line / rate))  # the alias sampled
            near_decay = low / _BAND < line < high * _BAND and abs(line - frequency) > 1.0
            if not (3.0 / duration < line <= 0.5 * rate) or near_decay:
                continue
            if any(abs(line - found) < _MAINS_WANDER for found in removed):
                continue
            found = _tone_frequency(tau, cleaned, line, rate)
            design = np.column_stack([np.cos(_TWO_PI * found * tau), np.sin(_TWO_PI * found * tau)])
            coefficients = np.linalg.lstsq(design, cleaned, rcond=None)[0]
            amplitude = math.hypot(*coefficients)
            error = float(np.std(cleaned)) * math.sqrt(2.0 / t.size)
            if amplitude > _HUM_SIGNIFICANCE * error and _steady(design, cleaned):
                cleaned = cleaned - design @ coefficients
                removed.append(found)
    return cleaned + np.mean(y), removed


def _steady(design: np.ndarray, y: np.ndarray) -> bool:
    """Whether the tone of ``design`` has about the same amplitude (within a third) in each half
    of the record: a hum does, a decay (even at 50 Hz) does not."""
    half = y.size // 2
    first = math.hypot(*np.linalg.lstsq(design[:half], y[:half], rcond=None)[0])
    second = math.hypot(*np.linalg.lstsq(design[half:], y[half:], rcond=None)[0])
    return abs(first - second) < max(first, second) / 3.0


def _tone_frequency(tau: np.ndarray, y: np.ndarray, near: float, rate: float) -> float:
    """The strongest line within :data:`_MAINS_WANDER` Hz of ``near``, in Hz: the peak of an
    8-times zero-padded spectrum, refined by the bounded maximum of the periodogram."""
    size = 2 ** math.ceil(math.log2(tau.size)) * 8
    spectrum = np.abs(np.fft.rfft(y, size))
    frequencies = np.fft.rfftfreq(size, 1.0 / rate)
    inside = np.flatnonzero(np.abs(frequencies - near) <= _MAINS_WANDER)
    if not inside.size:
        return near
    peak = float(frequencies[inside[np.argmax(spectrum[inside])]])
    step = float(frequencies[1])

    def power(f: float) -> float:
        return -(abs(np.sum(y * np.exp(-2j * math.pi * f * tau))) ** 2)

    nyquist = 0.5 * rate
    found = optimize.minimize_scalar(
        power,
        bounds=(max(peak - step, 0.0), min(peak + step, nyquist)),
        method="bounded",
        options={"xatol": 1e-4 * step},
    )
    return float(found.x)


def _cleaned_fit(
    record: Record,
    segment: Segment,
    start: float,
    end: float,
    t_start: float | None,
    t_end: float | None,
    detrend: str,
    n_cycles: int | None,
) -> tuple[Identification, list[str]] | None:
    """The fit of the record with its mains hum, slow drift and white noise taken out, and what
    was done (one sentence); None when there is nothing to take out or the fit is still refused
    or still leaves structure.

    Unlike a band-pass, none of these makes noise look like a free decay or colours it, so the
    fit's checks (a decay standing out of its residual, a residual that is only noise) and its
    standard errors still hold: the hum is subtracted as fitted steady tones
    (:func:`_mains_hum`); the white noise is averaged down in blocks of q samples (means of
    independent samples stay independent, with q times less variance), keeping
    :data:`_AVERAGED_SAMPLES_PER_CYCLE` samples a cycle, and the fit is kept only when it leaves
    white noise in the record before averaging too (:func:`_white_at_full_rate`); a drift is
    taken out by a zero-phase high-pass at the strongest line over :data:`_DRIFT_CUTOFF`, whose
    transients (its first cycles after the release and at the ends) are left out of the window.
    """
    frequency = segment.frequency
    t, y = record.t, record.y
    scale = _unit_scale(y)
    y = y / scale
    notes = []
    y, hum = _mains_hum(t, y, frequency)
    if hum:
        lines = ", ".join(f"{line:.4g}" for line in hum)
        notes.append(f"mains hum subtracted (steady tones at {lines} Hz fitted by least squares)")
        # The hum can be the strongest line: the window is proposed again without it.
        segment = free_decay_segment(t, y)
        frequency = segment.frequency
        start = segment.t_start if t_start is None else start
        end = segment.t_end if t_end is None else end
    rate = (t.size - 1) / (t[-1] - t[0])
    nyquist = 0.5 * rate
    cutoff = frequency / _DRIFT_CUTOFF
    window = dict(t_start=start, t_end=end)
    if cutoff < nyquist:
        sos = signal.butter(2, cutoff / nyquist, btype="highpass", output="sos")
        padding = min(3 * (2 * sos.shape[0] + 1) * 3, y.size - 1)
        passed = signal.sosfiltfilt(sos, y - np.mean(y), padlen=padding)
        drift = (y - np.mean(y)) - passed
        settled = _settled(record, frequency, start, end, t_start, t_end)
        inside = (t >= settled["t_start"]) & (t <= settled["t_end"])
        amplitude = float(np.max(np.abs(passed[inside]))) if inside.any() else 0.0
        # Low-passed white noise wanders too, by about its rms times √(2 cutoff / rate).
        noise = _spread(np.diff(y, 2)) / math.sqrt(6.0) * math.sqrt(2.0 * cutoff / rate)
        wander = float(np.ptp(drift[inside])) if inside.any() else 0.0
        if wander > max(_DRIFT_SHARE * amplitude, 8.0 * noise):
            y = passed
            window = settled
            notes.append(
                f"a slow drift of {wander * scale:.3g} {record.unit} taken out by "
                f"a high-pass at {cutoff:.3g} Hz (zero phase), its transients "
                f"({_SETTLING_CYCLES} cycles after the release and at the ends) left out of the "
                "window"
            )
    full_t, full_y = t, y
    per_cycle = rate / frequency
    block = math.floor(per_cycle / _AVERAGED_SAMPLES_PER_CYCLE)
    averaged = block >= 2 and t.size // block >= 4 * identification.MIN_WINDOW_SAMPLES
    if averaged:
        count = t.size // block
        t = t[: count * block].reshape(count, block).mean(axis=1)
        y = y[: count * block].reshape(count, block).mean(axis=1)
        notes.append(
            f"the noise averaged down: means of {block} samples each ({rate:.4g} Hz to "
            f"{rate / block:.4g} Hz, {per_cycle / block:.0f} a cycle), which keeps white noise "
            f"white with {math.sqrt(block):.2g} times less spread"
        )
    if not notes:
        return None
    try:
        result = identification.identify_free_decay(
            t, y * scale, detrend=detrend, n_cycles=n_cycles, **window
        )
    except ValueError:
        return None
    if any(remark.startswith("The fit leaves a residual") for remark in result.warnings):
        return None
    if averaged and not _white_at_full_rate(result, full_t, full_y * scale):
        return None
    sentence = "; ".join(notes)
    return result, [f"Before the fit, {sentence}: the decay is plain, but not in the raw record."]


def _white_at_full_rate(result: Identification, t: np.ndarray, y: np.ndarray) -> bool:
    """Whether a fit made on block means leaves only white noise in the record before averaging.

    Averaging brings any other line (a second mode) near the new Nyquist frequency, where the
    fit's white-noise check (second differences) cannot tell it from noise; at the full rate it
    can. The fitted curve is carried to the full rate by a cubic spline.
    """
    inside = (t >= result.t[0]) & (t <= result.t[-1])
    curve = interpolate.CubicSpline(result.t, result.fitted)(t[inside])
    residual = y[inside] - curve
    noise = _spread(np.diff(residual, 2)) / math.sqrt(6.0)
    rms = math.sqrt(float(np.mean(residual**2)))
    return rms <= identification.MAX_RESIDUAL_TO_NOISE * noise


def _noise_refusal(refusal: ValueError, record: Record, segment: Segment) -> ValueError:
    """The refusal, with what to do when white noise hides the decay."""
    message = str(refusal)
    if not message.startswith("no free decay stands out"):
        return refusal
    inside = (record.t >= segment.t_start) & (record.t <= segment.t_end)
    y = record.y[inside]
    noise = _spread(np.diff(y, 2)) / math.sqrt(6.0)
    swing = 0.5 * float(np.ptp(y[: max(int(record.sample_rate / segment.frequency), 2)]))
    share = f"{100 * noise / swing:.0f} % of the first swing" if swing > 0 else "all of it"
    return ValueError(
        f"{message}. The record's noise (rms {noise:.3g} {record.unit}, {share}) hides the decay "
        f"even with {record.sample_rate / segment.frequency:.0f} samples a cycle averaged: "
        "record a larger swing, hold the sensor firmer or closer to the motion, or sample faster"
    )


def _regrowth_message(segment: Segment) -> str:
    return (
        f"the amplitude falls and grows again {segment.regrowths} times: energy goes back and "
        "forth (a pendulum swinging in an ellipse or a circle, a spherical pendulum, two modes "
        "beating, or pushes), which no single free decay does; release it in one plane, or "
        "choose the column along the swing"
    )


def identify_record(
    record: Record,
    *,
    t_start: float | None = None,
    t_end: float | None = None,
    detrend: str = "equilibrium",
    n_cycles: int | None = None,
    mode: float | None = None,
) -> RecordIdentification:
    """Identify a record's free decay in the proposed (or a given) window, as the page does.

    A record of several modes (:func:`spectral_lines`: a struck rod, a beam) that is refused as
    it is, is fitted band-passed around its strongest line (zero phase), and ``choices`` says
    so; ``mode`` asks for another of its lines.

    Parameters
    ----------
    record : Record
        A uniform record (:func:`channel_record`).
    t_start, t_end : float, optional
        The window in s; by default :func:`free_decay_segment`'s.
    detrend : str
        As :func:`sdofweb.identification.identify_free_decay` takes it.
    n_cycles : int, optional
        Cycles for the log decrement, as :func:`sdofweb.identification.identify_free_decay`.
    mode : float, optional
        A line in Hz (one of :func:`spectral_lines`) to band-pass the record around before the
        window is proposed and the fit made; by default none unless needed as said above.

    Returns
    -------
    RecordIdentification
        The fit with the window, the band (if any), the damping models and what was chosen.

    Raises
    ------
    ValueError
        With one line saying what is wrong with the record: no oscillation, energy going back
        and forth between axes, too few samples a cycle, no free decay standing out.
    """
    rate = record.sample_rate
    values = record.y
    choices = []
    if mode is not None:
        if not (isinstance(mode, (int, float)) and 0.0 < mode < 0.5 * rate):
            raise ValueError(
                f"mode = {mode!r} Hz is no line of this record: choose one between 0 and half "
                f"the sampling rate ({0.5 * rate:.4g} Hz)"
            )
        asked = _band(float(mode), rate)
        values = _band_passed(record.y, rate, asked)
        choices.append(
            f"Band-pass {asked[0]:.4g} to {asked[1]:.4g} Hz around the line at {mode:.4g} Hz, "
            "as asked (zero phase: a Butterworth filter run forwards and backwards): ζ and fn "
            "are that mode's."
        )
    segment = free_decay_segment(record.t, values)
    start = segment.t_start if t_start is None else t_start
    end = segment.t_end if t_end is None else t_end
    if mode is not None:
        start, end = _settled(record, float(mode), start, end, t_start, t_end).values()
    if t_start is None or t_end is None:
        choices.append(f"Window: {segment.reason}")
    warnings = []
    if segment.regrowths >= 2 and t_start is None and t_end is None:
        raise ValueError(f"this is not one free decay: {_regrowth_message(segment)}")
    band = asked if mode is not None else None
    refusal: ValueError | None = None
    cleaned: tuple[Identification, list[str]] | None = None
    try:
        result = identification.identify_free_decay(
            record.t, values, t_start=start, t_end=end, detrend=detrend, n_cycles=n_cycles
        )
        structured = mode is None and any(
            remark.startswith("The fit leaves a residual") for remark in result.warnings
        )
    except ValueError as error:
        # Refused as it is, a record is first fitted with its hum, drift and noise taken out
        # (:func:`_cleaned_fit`: nothing that makes noise look like a decay); then band-passed
        # only when it holds several separate lines (modes): a filter rings at its band's
        # centre, so filtered noise would come out as a confident free decay.
        if segment.regrowths >= 2:
            raise ValueError(f"this is not one free decay: {_regrowth_message(segment)}") from None
        refusal = error
        if mode is None and not segment.regrowths:
            cleaned = _cleaned_fit(record, segment, start, end, t_start, t_end, detrend, n_cycles)
        if cleaned is not None:
            result, notes = cleaned
            choices += notes
            structured = False
    if cleaned is None and refusal is not None:
        lines = spectral_lines(record.t, record.y) if mode is None else ()
        if len(lines) < 2 or segment.regrowths:
            # One line, or an amplitude that grows again around the strongest (energy coming
            # back from another axis or mode): no free decay in a band either.
            raise _noise_refusal(refusal, record, segment)
        band = _band(segment.frequency, rate)
        try:
            result = identification.identify_free_decay(
                record.t,
                _band_passed(record.y, rate, band),
                detrend=detrend,
                n_cycles=n_cycles,
                **_settled(record, segment.frequency, start, end, t_start, t_end),
            )
        except ValueError:
            raise _noise_refusal(refusal, record, segment) from None
        span = float(result.t[-1] - result.t[0])
        if math.exp(-result.fit.sigma * span) > _DECAYED_SHARE:
            # Filtered, a steady vibration (forced, or several tones) is one steady tone.
            raise _noise_refusal(refusal, record, segment) from None
        shown = ", ".join(f"{line:.4g}" for line in sorted(lines))
        choices.append(
            f"Band-pass {band[0]:.4g} to {band[1]:.4g} Hz around the strongest line "
            f"({segment.frequency:.4g} Hz) before the fit, zero phase (a Butterworth filter run "
            f"forwards and backwards): the record holds {len(lines)} modes (lines at {shown} "
            f"Hz) and is no single free decay as it is ({refusal}); ζ and fn are those of the "
            f"mode at {segment.frequency:.4g} Hz; the filter's transients, "
            f"{_SETTLING_CYCLES} cycles at each end of the record and after the release, are "
            "left out of the window."
        )
        structured = False
    if structured and not segment.regrowths:
        cleaned = _cleaned_fit(record, segment, start, end, t_start, t_end, detrend, n_cycles)
        if cleaned is not None:
            result, notes = cleaned
            choices += notes
            structured = False
    if structured:
        band = _band(segment.frequency, rate)
        passed = _band_passed(record.y, rate, band)
        try:
            filtered = identification.identify_free_decay(
                record.t, passed, t_start=start, t_end=end, detrend=detrend, n_cycles=n_cycles
            )
        except ValueError:
            band = None
        else:
            if filtered.fit.rms_residual < result.fit.rms_residual:
                result = filtered
                choices.append(
                    f"Band-pass {band[0]:.4g} to {band[1]:.4g} Hz around the strongest line "
                    f"({segment.frequency:.4g} Hz) before the fit: the record holds more than "
                    "one free decay (another mode, hum or drift)."
                )
            else:
                band = None
    if band is not None:
        result = _without_noise_check(result)
    if segment.regrowths == 1 and t_start is None and t_end is None:
        warnings.append(
            f"The amplitude grows again after {segment.t_end:.4g} s, and the window stops there: "
            "a push or a hand, or two close frequencies beating (then the fall is half a beat, "
            "not a free decay, and ζ is meaningless)."
        )
    alias = _alias_check(result)
    if alias:
        warnings.append(alias)
    damping = damping_models(result, record.quantity)
    if (
        damping is not None
        and damping.better == "Coulomb"
        and (damping.coulomb_rms < 0.5 * damping.viscous_rms)
    ):
        warnings.append(
            "The amplitude falls in a straight line, by "
            f"{damping.drop_per_cycle:.3g} {record.unit} a cycle, not by a constant factor: dry "
            f"(Coulomb) friction explains the crests better (misfit {damping.coulomb_rms:.3g} "
            f"against {damping.viscous_rms:.3g} {record.unit} for viscous damping), so ζ grows as "
            "the amplitude falls and a viscous ζ describes this record only on average."
        )
    return RecordIdentification(
        record=record,
        segment=segment,
        identification=result,
        band=band,
        damping=damping,
        choices=tuple(choices),
        warnings=tuple(warnings),
        identified=what_is_identified(record.quantity, record.unit),
    )


def _score(record: Record) -> tuple[float, float] | ValueError:
    """(strength of the free decay, its frequency in Hz), or why it holds none."""
    if record.t.size > _SCORE_SAMPLES:
        every = -(-record.t.size // _SCORE_SAMPLES)
        rate = record.sample_rate / every
        if rate < 20.0 * _strongest_line(record.t, record.y):
            every = 1
        record = Record(
            record.t[::every],
            record.y[::every],
            record.quantity,
            record.unit,
            record.time_name,
            record.value_name,
            record.notes,
        )
    try:
        found = identify_record(record)
    except ValueError as error:
        return error
    fit = found.identification.fit
    if fit.rms_residual <= 0.0:
        strength = math.inf
    else:
        strength = fit.amplitude / fit.rms_residual
    if found.warnings or found.identification.warnings:
        strength *= 0.5
    return strength, fit.f_n


_MAGNITUDE_WORDS = ("absolute", "abs", "magnitude", "norm", "total", "resultant")


def choose_channel(dataset: Dataset) -> tuple[int, tuple[str, ...]]:
    """The channel with the strongest free decay, and warnings about the others.

    Each channel (at most :data:`MAX_SCORED_CHANNELS`) is identified in its proposed window;
    its strength is the fitted amplitude over the rms residual, halved when the fit carries a
    warning. A magnitude (``Absolute acceleration``) and a channel at about twice the frequency
    of another free decay (a pendulum's radial acceleration) are passed over for the
    fundamental.

    Parameters
    ----------
    dataset : Dataset
        From :func:`sdofweb.readers.read_dataset`.

    Returns
    -------
    index : int
        The chosen channel's index in ``dataset.channels``.
    warnings : tuple of str
        One line for each other channel that oscillates at another frequency.

    Raises
    ------
    ValueError
        When no channel holds a free decay, with what the first one's fit said.
    """
    scores: dict[int, tuple[float, float]] = {}
    refused: list[str] = []
    swapping: list[tuple[int, float, str]] = []  # channels whose amplitude grows again
    spread: dict[int, float] = {}  # each scored channel's standard deviation
    lines: dict[int, float] = {}  # each refused channel's strongest line in Hz
    for index, channel in enumerate(dataset.channels[:MAX_SCORED_CHANNELS]):
        if _is_time_like(channel):
            continue
        try:
            record = channel_record(channel)
            found = _score(record)
        except ValueError:
            refused.append(channel.name)
            continue
        if isinstance(found, ValueError):
            refused.append(channel.name)
            try:
                lines[index] = _strongest_line(record.t, record.y)
            except ValueError:
                pass
            if str(found).startswith("this is not one free decay"):
                swapping.append((index, _spread(record.y), f"{channel.name}: {found}"))
        else:
            scores[index] = found
            spread[index] = _spread(record.y)
    if not scores:
        if swapping:  # what is wrong is energy going back and forth: say that
            raise ValueError(f"no column holds a free decay; {swapping[0][2]}")
        first = next(
            (channel for channel in dataset.channels if not _is_time_like(channel)),
            dataset.channels[0],
        )
        try:  # say what is wrong with the first channel
            identify_record(channel_record(first))
        except ValueError as error:
            if len(dataset.channels) == 1:
                raise
            raise ValueError(f"no column holds a free decay; {first.name}: {error}") from None
        raise ValueError("no column holds a free decay; choose the column and crop the window")

    def rank(index: int) -> float:
        strength, frequency = scores[index]
        if _is_magnitude(dataset.channels[index].name):
            strength *= 0.25
        if any(
            abs(frequency / other - 2.0) < 2.0 * _OTHER_FREQUENCY
            for j, (_, other) in scores.items()
            if j != index
        ):
            strength *= 0.1
        return strength

    chosen = max(scores, key=rank)
    frequency = scores[chosen][1]
    warnings = []
    for index, (_, other) in scores.items():
        if index == chosen or abs(other / frequency - 1.0) <= _OTHER_FREQUENCY:
            continue
        ratio = other / frequency
        hint = (
            " (twice the frequency: a pendulum's radial acceleration, or a magnitude, "
            "oscillates twice a swing)"
            if abs(ratio - 2.0) < 2.0 * _OTHER_FREQUENCY
            else ""
        )
        warnings.append(
            f"{dataset.channels[index].name} oscillates at {other:.4g} Hz, {ratio:.3g} times "
            f"the {frequency:.4g} Hz of the column chosen{hint}."
        )
    # A column refused but oscillating at twice the chosen frequency is the swing's radial
    # motion (the bob rising twice a swing): said, as for a fitted one.
    named = set()
    for index, other in lines.items():
        if abs(other / frequency - 2.0) < 2.0 * _OTHER_FREQUENCY:
            named.add(dataset.channels[index].name)
            warnings.append(
                f"{dataset.channels[index].name} oscillates at {other:.4g} Hz, "
                f"{other / frequency:.3g} times the {frequency:.4g} Hz of the column chosen "
                "(twice the frequency: a pendulum's radial motion or acceleration, or a "
                "magnitude, oscillates twice a swing); no free decay was fitted to it."
            )
    refused = [name for name in refused if name not in named]  # each column said once
    if refused:
        shown = ", ".join(refused[:6]) + (", ..." if len(refused) > 6 else "")
        warnings.append(f"No free decay was found in {shown}.")
    # Energy going back and forth in another column of the same unit, moving about as much as
    # the chosen one (not a magnitude, not the noise of an axis at rest), makes it doubtful too.
    unit = dataset.channels[chosen].unit
    warnings += [
        f"{message[0].upper()}{message[1:]}."
        for index, deviation, message in swapping
        if dataset.channels[index].unit == unit
        and deviation > _SWAPPING_SHARE * spread[chosen]
        and not _is_magnitude(dataset.channels[index].name)
    ][:3]
    return chosen, tuple(warnings)


def _spread(y: np.ndarray) -> float:
    """The standard deviation of y, computed at unit scale (no overflow at 1e300)."""
    scale = _unit_scale(y)
    return float(np.std(y / scale)) * scale


def _is_magnitude(name: str) -> bool:
    """A magnitude (``Absolute acceleration``) oscillates at twice a swing and never below 0."""
    words = name.casefold()
    return any(word in words.split() or words.startswith(word) for word in _MAGNITUDE_WORDS)


def _is_time_like(channel: Channel) -> bool:
    """A second time column (a run's own time beside another's) is no measured quantity."""
    return readers._is_time(channel.name.split(": ", 1)[-1])


def _source_bytes(source: object) -> tuple[object, str | None]:
    """A path's bytes and name, or the source itself."""
    if isinstance(source, os.PathLike) or (
        isinstance(source, str)
        and "\n" not in source
        and len(source) < 4096
        and os.path.isfile(source)
    ):
        path = os.fspath(source)
        try:
            size = os.path.getsize(path)
            if size > measurement.MAX_BYTES:
                raise measurement._too_large(size)
            with open(path, "rb") as handle:
                return handle.read(), os.path.basename(path)
        except OSError as error:
            raise ValueError(f"the file {path!r} could not be read ({error})") from None
    return source, getattr(source, "name", None) if not isinstance(source, str) else None


def identify_file(
    source: object,
    *,
    column: int | str | None = None,
    unit: str | None = None,
    t_start: float | None = None,
    t_end: float | None = None,
    detrend: str = "equilibrium",
    file_name: str | None = None,
) -> FileIdentification:
    """Read any lab file, choose its column and free-decay window, and identify ζ and ωn.

    The same path as the Identify page: :func:`sdofweb.readers.read_dataset`,
    :func:`choose_channel` (unless ``column`` is given), :func:`channel_record` and
    :func:`identify_record`.

    Parameters
    ----------
    source : path, bytes, str or binary file object
        The file: a path to it, its bytes, its text, or an open binary file.
    column : int or str, optional
        The channel: an index, a name or a part of a name (``"Run #2"``, ``"y"``); by default
        the one with the strongest free decay.
    unit : str, optional
        The column's unit when its name gives none (or gives a wrong one): ``"mm/s"``, ``"°"``,
        ``"V"``, as :func:`quantity_of` reads it; it decides what is identified beyond ωn and ζ
        (:func:`what_is_identified`).
    t_start, t_end : float, optional
        The window in s; by default the proposed one (release to noise).
    detrend : str
        As :func:`sdofweb.identification.identify_free_decay` takes it.
    file_name : str, optional
        The file's name when ``source`` is bytes (for a MATLAB v4 file and messages).

    Returns
    -------
    FileIdentification
        The dataset, the channel, its identification and every choice made.

    Raises
    ------
    ValueError
        With one line a student can act on.

    Examples
    --------
    >>> import numpy as np, sdofweb
    >>> t = np.arange(0, 20, 0.01)
    >>> y = np.exp(-0.05 * 2 * np.pi * t) * np.cos(2 * np.pi * t)
    >>> text = "time (s),x (m)\\n" + "".join(f"{a:.2f},{b:.6f}\\n" for a, b in zip(t, y))
    >>> found = sdofweb.identify_file(text.encode())
    >>> round(float(found.result.identification.fit.zeta), 3), found.channel.name
    (0.05, 'x (m)')
    """
    data, name = _source_bytes(source)
    dataset = readers.read_dataset(data, file_name=file_name or name)
    count = len(dataset.channels)
    choices = [f"Read as {dataset.format}: {count} column{'s' if count > 1 else ''}."]
    warnings: list[str] = []
    if column is None:
        index, others = choose_channel(dataset)
        channel = dataset.channels[index]
        choices.append(f"Column: {channel.name}, the strongest free decay.")
        warnings += others
    else:
        channel = dataset.channel(column)
        choices.append(f"Column: {channel.name}, as asked.")
    if unit is not None:
        channel = dataclasses.replace(channel, unit=unit)
        choices.append(f"Unit: {unit}, as asked.")
    record = channel_record(channel)
    result = identify_record(record, t_start=t_start, t_end=t_end, detrend=detrend)
    return FileIdentification(
        dataset=dataset,
        channel=channel,
        result=result,
        choices=(*choices, *dataset.notes, *record.notes, *result.choices),
        warnings=(*warnings, *result.warnings, *result.identification.warnings),
    )
