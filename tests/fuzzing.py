"""The fuzzing harness: strategies and checks for hostile input to every public function.

The functions are found by walking the modules (every module of ``sdofweb`` but the chart
builders and the Streamlit layer), so a function added later is fuzzed the day it appears:
``tests/core/test_fuzz_core.py`` fuzzes the core's modules, ``tests/app/test_fuzz_app.py`` the
app's numpy layers (the app is imported only by the strategies that draw its objects, so the
core's fuzzing runs without Streamlit). Each argument is drawn by its parameter name: floats from
zero, subnormals, 1e-300, 1e300, NaN, ±inf and negatives; arrays holding such values;
oscillators, beams and forcings built from them.
Half the draws instead take every argument from the function's valid range (``IN_RANGE_BY_NAME``,
``IN_RANGE_CALLS``), and each target must return a value in at least ``MIN_RETURNED_SHARE`` of its
calls: a target whose every draw is refused would pass without its results ever being checked.
The contract: a call returns finite numbers (no NaN or infinity anywhere in the result, except
where the docstring promises an infinity: ``ALLOWED_INFINITIES``; a NaN never) or raises
ValueError. numpy warnings are errors (``error::RuntimeWarning`` in pyproject.toml), so a silent
overflow fails.

A wider search than CI's: ``SDOFWEB_FUZZ_SCALE=30`` multiplies every example count by 30, and
``SDOFWEB_FUZZ_SEED=N`` draws from seed N instead of the derandomised default (the profile in
conftest.py), for example::

    SDOFWEB_FUZZ_SCALE=30 SDOFWEB_FUZZ_SEED=7 python -m pytest tests/core/test_fuzz_core.py -x
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
import inspect
import math
import os
import pkgutil
import resource
import signal
from collections.abc import Callable, Mapping

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, assume, given, seed, settings
from hypothesis import strategies as st

import sdofweb
from sdofweb import _checks
from sdofweb.oscillator import Oscillator

# The core is every module outside sdofweb.app (pyproject.toml's import contracts hold that
# boundary); the app's numpy layers below its charts and ui are fuzzed too. The Plotly and
# Streamlit layers, the charts' text alternatives (sentences about result objects the core
# made) and the class store (whose calls write to a database) are tested elsewhere.
NOT_FUZZED = (
    "sdofweb.app.charts",
    "sdofweb.app.ui",
    "sdofweb.app.content.captions",
    "sdofweb.app.content.lab",  # text from the lab's results, read on the Identify page's tests
    "sdofweb.app.classroom",  # a database store: its own tests hold it on SQLite and PostgreSQL
)


def _modules(path: list[str], prefix: str) -> list[str]:
    """Public modules and packages under ``path``, recursively, without importing them, and the
    app's private ones (its internals take the URL's and the forms' values too)."""
    found = []
    for info in pkgutil.iter_modules(path, prefix):
        core_private = info.name.rpartition(".")[2].startswith("_") and ".app." not in info.name
        if core_private or info.name.startswith(NOT_FUZZED):
            continue
        found.append(info.name)
        if info.ispkg:
            folder = os.path.join(path[0], info.name.rpartition(".")[2])
            found += _modules([folder], info.name + ".")
    return found


FUZZED_MODULES = sorted(_modules(list(sdofweb.__path__), "sdofweb."))
CORE_MODULES = [name for name in FUZZED_MODULES if not name.startswith("sdofweb.app")]
APP_MODULES = [name for name in FUZZED_MODULES if name.startswith("sdofweb.app")]

EXTREMES = [
    0.0,
    -0.0,
    5e-324,  # the smallest subnormal
    2.2250738585072014e-308 / 3,  # a subnormal
    2.2250738585072014e-308,  # the smallest normal
    1e-300,
    1e-12,
    1.0,
    2.5,
    1e12,
    1e300,
    1.7976931348623157e308,
    -1e-300,
    -1.0,
    -1e300,
    math.nan,
    math.inf,
    -math.inf,
]
extreme_floats = st.one_of(
    st.sampled_from(EXTREMES), st.floats(allow_nan=True, allow_infinity=True, width=64)
)
positive_extremes = st.sampled_from([x for x in EXTREMES if x > 0 and math.isfinite(x)])
# The edges of the stated input range (sdofweb._checks): where overflow would show first. Mixed
# into the physical parameters so that not nearly every drawn system is refused.
range_edges = st.sampled_from([_checks.MIN_POSITIVE, 1e-12, 1.0, 1e12, _checks.MAX_MAGNITUDE])
physical_positives = st.one_of(positive_extremes, range_edges)
physical_floats = st.one_of(extreme_floats, range_edges, range_edges.map(lambda x: -x))
small_ints = st.one_of(
    st.sampled_from([-(2**63), -1, 0, 1, 2, 3, 7, 10**9, 2**63]), st.integers(-5, 50)
)


def float_arrays(max_size: int = 12) -> st.SearchStrategy:
    """Short arrays of extreme floats, sorted or not."""
    return st.lists(extreme_floats, min_size=0, max_size=max_size).flatmap(
        lambda values: st.sampled_from([np.array(values), np.sort(np.array(values))])
    )


times = st.one_of(
    st.builds(
        lambda end, n: np.linspace(0.0, end, n),
        st.sampled_from([0.0, 5e-324, 1e-300, 1e-6, 1.0, 30.0, 1e6, 1e300]),
        st.sampled_from([0, 1, 2, 50]),
    ),
    float_arrays(),
)
scalar_or_array = st.one_of(extreme_floats, float_arrays())


# No shrinking: the derandomised first failing example is reported as found (shrinking every
# known failure would take minutes), and it reproduces.
FAST = [Phase.explicit, Phase.generate]
FUZZ_SCALE = int(os.environ.get("SDOFWEB_FUZZ_SCALE", "1"))
FUZZ_SEED = os.environ.get("SDOFWEB_FUZZ_SEED")


def fuzz(max_examples: int) -> Callable:
    """Hypothesis settings for a fuzz test: ``max_examples`` times SDOFWEB_FUZZ_SCALE (and the
    loaded profile's share of the default's examples), no shrinking, no database, and the seed
    SDOFWEB_FUZZ_SEED where it is set."""

    def decorate(test: Callable) -> Callable:
        default = settings.get_profile("sdofweb").max_examples  # conftest.py's profiles
        share = settings.default.max_examples / default  # the loaded profile's share
        test = settings(
            max_examples=max(1, round(max_examples * FUZZ_SCALE * share)),
            phases=FAST,
            database=None,
            # refused builds are discarded by assume(): on some seeds most draws are
            suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
        )(test)
        return test if FUZZ_SEED is None else seed(int(FUZZ_SEED))(test)

    return decorate


MEMORY_HEADROOM = 2 * 1024**3  # bytes of address space a fuzzed call may add


@pytest.fixture(autouse=True)
def bounded_memory():
    """Cap the address space during each test, so a call that would allocate gigabytes raises
    MemoryError (a failure: it should have been a ValueError) instead of exhausting the machine."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    with open("/proc/self/statm") as statm:
        in_use = int(statm.read().split()[0]) * resource.getpagesize()
    resource.setrlimit(resource.RLIMIT_AS, (in_use + MEMORY_HEADROOM, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


def _oscillator(m: float, c: float, k: float) -> Oscillator:
    try:
        return Oscillator(m=m, c=c, k=k)
    except ValueError:
        assume(False)


oscillators = st.builds(
    _oscillator, physical_positives, st.one_of(st.just(0.0), physical_positives), physical_positives
)


def _built(function: Callable, **strategies) -> st.SearchStrategy:
    """Objects made by a core function from extreme arguments (discarding refused ones)."""

    def build(kwargs):
        try:
            return function(**kwargs)
        except ValueError:
            assume(False)

    return st.fixed_dictionaries(strategies).map(build)


def _lazy(module: str, name: str) -> Callable:
    return lambda **kwargs: getattr(importlib.import_module(f"sdofweb.{module}"), name)(**kwargs)


def _config(**kwargs):
    from sdofweb.app.parameters import Config

    return Config(**kwargs)


def _exercises_module():
    return importlib.import_module("sdofweb.app.content.exercises")


@functools.cache
def _some_exercises() -> list:
    """One exercise of each kind (seed 1): the app layer, imported at the first draw only, so
    that the core's fuzzing runs without Streamlit installed."""
    exercises = _exercises_module()
    return [exercises.make_exercise(kind, 1) for kind in exercises.KINDS]


exercise_kinds = st.deferred(lambda: st.sampled_from(list(_exercises_module().KINDS)))
some_exercises = st.deferred(lambda: st.sampled_from(_some_exercises()))


# Arguments by parameter name. A parameter not listed here makes test_every_parameter_has_a_
# strategy fail with its name, so that a new function cannot slip through unfuzzed.
BY_NAME: dict[str, st.SearchStrategy] = {
    "osc": oscillators,
    "t": times,
    "omega": scalar_or_array,
    "x": float_arrays(),
    "y": float_arrays(),
    "beta": scalar_or_array,
    "zeta": scalar_or_array,
    "force_fraction": float_arrays(),
    "tip_mass": scalar_or_array,
    "stiffnesses": st.lists(extreme_floats, max_size=5),
    "zetas": st.lists(extreme_floats, min_size=1, max_size=3).map(tuple),
    "n": small_ints,
    "n_modes": small_ints,
    "points": small_ints,
    "samples": small_ints,
    "harmonics": small_ints,
    "cycles": small_ints,
    "segment": small_ints,
    "derivative": small_ints,
    "seed": small_ints,
    "digits": small_ints,
    "n_cycles": st.one_of(st.none(), small_ints),
    "t_start": st.one_of(st.none(), extreme_floats),
    "t_end": st.one_of(st.none(), extreme_floats),
    "static_friction": st.one_of(st.none(), extreme_floats),
    "c_max": st.one_of(st.none(), extreme_floats),
    "ends": st.sampled_from(["clamped-free", "pinned-pinned", "free-free", "clamped", "", "x"]),
    "element": st.sampled_from(["cantilever", "axial rod", "spring", "", "cantilever "]),
    "detrend": st.sampled_from(["none", "mean", "linear", "quadratic", ""]),
    "text": st.text(max_size=20),
    "what": st.text(max_size=20),  # what an array holds, for a message
    # A few wrong names, not st.text: the catalogue holds three names, and an unbounded hostile
    # draw would crowd them out.
    "name": st.sampled_from(
        [*importlib.import_module("sdofweb.examples").example_names(), "", "x", "rig ", "RIG"]
    ),
    "data": st.one_of(st.text(max_size=200), st.binary(max_size=200)),
    "time_column": st.one_of(small_ints, st.text(max_size=5)),
    "value_column": st.one_of(small_ints, st.text(max_size=5)),
    "time_unit": st.sampled_from(["s", "ms", "min", "", "parsec"]),
    "value_unit": st.one_of(st.none(), st.sampled_from(["m", "mm", "g", "m/s^2", "", "furlong"])),
    "params": st.dictionaries(st.text(max_size=8), st.text(max_size=12), max_size=6),
    "layout": st.nothing(),  # only measurement.suggested_read_options has one: see BY_FUNCTION
    "values": float_arrays(),
    "hung": st.booleans(),
    "deflection": st.one_of(st.none(), extreme_floats),
    "g": st.one_of(st.none(), extreme_floats),
    "beam": _built(
        _lazy("beams", "Beam"),
        EI=physical_positives,
        mass_per_length=physical_positives,
        length=physical_positives,
    ),
    "forcing": _built(
        _lazy("excitation", "step_force"),
        t=times,
        amplitude=extreme_floats,
        start=extreme_floats,
    ),
    "series": _built(
        _lazy("excitation", "square_wave_series"),
        amplitude=physical_floats,
        period=physical_floats,
        harmonics=st.integers(1, 20),
    ),
    "config": _built(
        _config,
        m=physical_positives,
        k=physical_positives,
        c=extreme_floats,
        x0=extreme_floats,
        v0=extreme_floats,
        P0=extreme_floats,
        omega=extreme_floats,
        duration=extreme_floats,
    ),
}
BY_NAME.update(
    {
        "massless_beam": st.booleans(),
        "active_coils": st.one_of(st.none(), extreme_floats),
        "coil_diameter": st.one_of(st.none(), extreme_floats),
        "wire_diameter": st.one_of(st.none(), extreme_floats),
        "length": st.one_of(st.none(), extreme_floats),
        "material": st.sampled_from(
            list(importlib.import_module("sdofweb.elements").MATERIALS.values())
        ),
        "section": st.one_of(
            st.none(),
            _built(_lazy("elements", "circular_section"), diameter=extreme_floats),
        ),
        "response": _built(
            lambda osc, t: importlib.import_module("sdofweb.response").free_response(
                osc, x0=1.0, v0=0.0, t=t
            ),
            osc=oscillators,
            t=times,
        ),
        "kind": st.one_of(
            exercise_kinds,
            st.text(max_size=10),
        ),
    }
)
BY_NAME.update(  # the exercises, their feedback and the shared link
    {
        "kinds": st.lists(exercise_kinds | st.text(max_size=5), max_size=2),
        "seeds": st.lists(st.integers(-2, 3), max_size=2),
        "base_url": st.sampled_from(["http://192.168.1.20:8501", ""]) | st.text(max_size=20),
        "exercise": some_exercises,
        "answer": st.deferred(
            lambda: st.sampled_from([answer for e in _some_exercises() for answer in e.answers])
        ),
        "given": extreme_floats | st.sampled_from(["underdamped", "overdamped"]) | st.text(),
        "revealed": st.booleans(),
        "typed": st.lists(st.none() | st.text(max_size=12), max_size=4),
        "unit": st.sampled_from(["rad/s", "s", "m", "mm", "N/m", "N·s/m", "°", "", "furlong"]),
        "host": st.none() | st.sampled_from(["localhost", "127.0.0.1", "[::1]"]) | st.text(),
        "headers": st.dictionaries(
            st.sampled_from(["Host", "X-Forwarded-Proto", "X-Forwarded-Host", "x"]),
            st.text(max_size=15),
            max_size=4,
        ),
        "page_path": st.text(max_size=10),
        "page_title": st.text(max_size=20),
        "address": st.text(max_size=20),
        "port": st.none() | small_ints,
        "page_url": st.sampled_from(["http://127.0.0.1:8501/x", "https://a.b/c?d=1"]) | st.text(),
        "public_address": st.none() | st.text(max_size=20),
        "query": st.dictionaries(st.text(max_size=5), st.text(max_size=8), max_size=3),
        "oscillator": oscillators,
        "damping_mode": st.sampled_from(["c", "zeta", "", "C"]),
        "duration_follows": st.booleans(),
        "parts": st.booleans(),
        "number": small_ints,  # a mystery system's number
        "motion": _built(
            _lazy("friction", "coulomb_free_response"),
            osc=oscillators,
            friction=extreme_floats,
            x0=extreme_floats,
            v0=extreme_floats,
            t=times,
        ),
        "centre": st.none() | extreme_floats,
        "page": st.sampled_from(["time_response", "forced_vibration", "identify"]) | st.text(),
        "chart": st.none() | st.sampled_from(["time_chart", "lag_chart"]) | st.text(max_size=12),
        "uses": st.frozensets(st.sampled_from(["m", "k", "damping", "x0", "v0", "P0", "omega"])),
        "link": st.sampled_from(["http://192.168.1.20:8501/time_response?m=2", ""]) | st.text(),
        "latex": st.sampled_from([r"\omega_n", r"P_0\lvert H\rvert", "c_c"]) | st.text(max_size=12),
    }
)
COLUMN_NAMES = st.one_of(
    st.sampled_from(["t", "time", "time ms", "t (s)", "x mm", "acc g", "vel mm/s", "disp", "a"]),
    st.text(alphabet="abcdefghijklmnopqrstuvwxyz _/^()", min_size=1, max_size=10),
)


def _csv(names: list[str], rows: list[list[float]]) -> str:
    return "\n".join([",".join(names), *(",".join(repr(v) for v in row) for row in rows)])


# CSV tables with named columns: random bytes are nearly all refused by table_layout.
csv_tables = st.integers(2, 4).flatmap(
    lambda columns: st.builds(
        _csv,
        st.lists(COLUMN_NAMES, min_size=columns, max_size=columns),
        st.lists(
            st.lists(st.floats(-1e6, 1e6, allow_nan=False), min_size=columns, max_size=columns),
            min_size=2,
            max_size=8,
        ),
    )
)

# The same parameter name meaning another thing in one function.
BY_FUNCTION: dict[str, dict[str, st.SearchStrategy]] = {
    "coulomb_local_zeta": {"amplitude": float_arrays()},
    "identify_record": {"mode": st.one_of(st.none(), extreme_floats)},
    "suggested_read_options": {
        "layout": _built(
            _lazy("measurement", "table_layout"), data=st.one_of(BY_NAME["data"], csv_tables)
        )
    },
}
QUANTITY_NAMES = {"quantity"}  # a parameters.Quantity, or a label string in measurement


def _quantity_strategy(function: Callable) -> st.SearchStrategy:
    if function.__module__.endswith("measurement"):
        return st.sampled_from(["displacement", "velocity", "acceleration", "", "mood"])
    if function.__module__.endswith(".lab"):  # what a record measures (lab.UNITS), or nonsense
        return st.sampled_from(["displacement", "angle", "angular rate", "voltage", "", "mood"])
    from sdofweb.app.parameters import QUANTITIES

    return st.sampled_from(list(QUANTITIES.values()))


def _strategy(function: Callable, parameter: inspect.Parameter) -> st.SearchStrategy:
    if parameter.name in QUANTITY_NAMES:
        return _quantity_strategy(function)
    if parameter.name in BY_FUNCTION.get(function.__name__, {}):
        return BY_FUNCTION[function.__name__][parameter.name]
    return BY_NAME.get(parameter.name, extreme_floats)


# -- in range: half the draws take every argument from its function's valid range ------------
# Hostile draws alone are nearly all refused for a function of several parameters (each one must
# be valid for the call to return), so a NaN in a result could never be seen there.

moderate = st.floats(0.1, 10.0)  # a valid value of nearly every physical parameter
moderate_arrays = st.lists(moderate, min_size=1, max_size=12).map(np.array)
moderate_times = st.builds(
    lambda end, n: np.linspace(0.0, end, n), st.floats(0.1, 30.0), st.integers(1, 50)
)
moderate_oscillators = st.builds(
    Oscillator.from_zeta,
    m=moderate,
    k=moderate,
    zeta=st.one_of(st.sampled_from([0.0, 1.0]), st.floats(0.0, 3.0)),
)
moderate_beams = st.builds(
    _lazy("beams", "Beam"),
    EI=moderate,
    mass_per_length=moderate,
    length=moderate,
    ends=st.sampled_from(["clamped-free", "pinned-pinned", "free-free"]),
)
small_counts = st.integers(1, 10)


def _decay(zeta: float, periods: float, n: int, offset: float) -> tuple[np.ndarray, np.ndarray]:
    """A sampled free decay: ``periods`` damped periods of ζ in ``n`` samples about ``offset``."""
    t = np.linspace(0.0, periods * 2.0 * math.pi, n)
    return t, offset + np.exp(-zeta * t) * np.cos(math.sqrt(1.0 - zeta * zeta) * t)


decays = st.builds(
    _decay, st.floats(0.0, 0.2), st.floats(3.0, 20.0), st.integers(60, 400), st.floats(-1.0, 1.0)
)


def _decay_csv(record: tuple[np.ndarray, np.ndarray], time_unit: str, value_unit: str) -> dict:
    t, y = record
    scale = 1e3 if time_unit == "ms" else 1.0
    rows = (f"{float(ti) * scale!r},{float(yi)!r}" for ti, yi in zip(t, y, strict=True))
    data = "\n".join(["t,y", *rows])
    return {"data": data, "time_unit": time_unit, "value_unit": value_unit}


def _record_arguments(quantity: str) -> st.SearchStrategy:
    units = list(importlib.import_module("sdofweb.measurement").QUANTITY_UNITS[quantity])
    return st.builds(_decay_csv, decays, st.sampled_from(["s", "ms"]), st.sampled_from(units)).map(
        lambda kwargs: {**kwargs, "quantity": quantity}
    )


def _on_beam(ends: str) -> st.SearchStrategy:
    """A beam with these ends and positions on it, as fractions of its length times it."""
    return st.builds(
        lambda beam, fractions: (beam, beam.length * np.array(fractions)),
        moderate_beams.map(lambda beam: dataclasses.replace(beam, ends=ends)),
        st.lists(st.floats(0.0, 1.0), min_size=1, max_size=12),
    )


any_ends = st.sampled_from(["clamped-free", "pinned-pinned", "free-free"])


def _identified(record):
    try:
        return importlib.import_module("sdofweb.identification").identify_free_decay(
            record.t, record.y
        )
    except ValueError:
        assume(False)


def _sampled_channel(dataset):
    return st.sampled_from(dataset.channels)


def _decay_file(record: tuple[np.ndarray, np.ndarray]) -> bytes:
    t, y = record
    rows = (f"{float(ti)!r},{float(yi)!r}" for ti, yi in zip(t, y, strict=True))
    return "\n".join(["time (s),x (m)", *rows]).encode()


# The lab's files: free decays written as a student's CSV, and what the readers make of them or
# of anything else (hostile data is nearly always refused, so decays are half of the draws).
decay_files = decays.map(_decay_file)
lab_data = st.one_of(BY_NAME["data"], csv_tables, decay_files)
datasets = _built(_lazy("readers", "read_dataset"), data=decay_files)
channels = datasets.flatmap(_sampled_channel)
lab_records = _built(_lazy("lab", "channel_record"), channel=channels)
BY_NAME["dataset"] = _built(_lazy("readers", "read_dataset"), data=lab_data)
BY_NAME["channel"] = BY_NAME["dataset"].flatmap(_sampled_channel)
BY_NAME["record"] = _built(_lazy("lab", "channel_record"), channel=BY_NAME["channel"])
BY_NAME["result"] = BY_NAME["record"].map(_identified)
BY_NAME["column"] = st.one_of(st.none(), small_ints, st.text(max_size=5))
BY_NAME["file_name"] = st.one_of(st.none(), st.sampled_from(["", "a.csv", "run.mat", "x.zip"]))
LAB_CALLS: dict[str, st.SearchStrategy] = {
    "readers.read_dataset": decay_files.map(lambda data: {"data": data}),
    "lab.identify_file": decay_files.map(lambda data: {"source": data}),
    "lab.free_decay_segment": decays.map(lambda record: dict(zip("ty", record, strict=True))),
    "lab.spectral_lines": decays.map(lambda record: dict(zip("ty", record, strict=True))),
    "lab.channel_record": channels.map(lambda channel: {"channel": channel}),
    "lab.choose_channel": datasets.map(lambda dataset: {"dataset": dataset}),
    "lab.identify_record": lab_records.map(lambda record: {"record": record}),
    "lab.damping_models": lab_records.map(_identified).map(lambda result: {"result": result}),
}


# Scalars for a parameter annotated float; IN_RANGE_BY_NAME also holds arrays where one is taken.
IN_RANGE_SCALARS: dict[str, st.SearchStrategy] = {
    "zeta": st.floats(0.0, 0.9),
    "omega": moderate,
    "beta": st.floats(0.0, 5.0),
    "tip_mass": st.floats(0.0, 10.0),
}
IN_RANGE_BY_NAME: dict[str, st.SearchStrategy] = {
    "osc": moderate_oscillators,
    "number": st.deferred(
        lambda: st.integers(1, len(importlib.import_module("sdofweb.app.inquiry").MYSTERIES))
    ),
    "motion": st.builds(
        lambda osc, t, share: importlib.import_module("sdofweb.friction").coulomb_free_response(
            osc, friction=share * osc.k, x0=1.0, v0=0.0, t=t
        ),
        moderate_oscillators,
        moderate_times,
        st.floats(0.01, 0.3),
    ),
    "t": moderate_times,
    "omega": st.one_of(moderate, moderate_arrays),
    "x": moderate_arrays,
    "y": moderate_arrays,
    "beta": st.one_of(st.floats(0.0, 5.0), st.lists(st.floats(0.0, 5.0), max_size=8).map(np.array)),
    "zeta": st.one_of(st.floats(0.0, 2.0), st.lists(st.floats(0.0, 2.0), max_size=8).map(np.array)),
    "force_fraction": st.lists(st.floats(-1.0, 1.0), min_size=1, max_size=12).map(np.array),
    "tip_mass": st.one_of(st.floats(0.0, 10.0), moderate_arrays),
    "stiffnesses": st.lists(moderate, min_size=1, max_size=5),
    "zetas": st.lists(st.floats(0.0, 3.0), min_size=1, max_size=3).map(tuple),
    "n": small_counts,
    "n_modes": small_counts,
    "points": st.integers(2, 100),
    "samples": st.integers(3, 100),
    "harmonics": st.integers(1, 20),
    "cycles": small_counts,
    "segment": st.integers(8, 64),
    "derivative": st.integers(0, 3),
    "seed": st.integers(0, 1000),
    "digits": st.integers(1, 10),
    "fraction": st.floats(0.01, 0.99),
    "band": st.floats(0.01, 0.5),
    "tolerance": st.floats(1e-6, 0.5),
    "mass_ratio": st.floats(0.0, 1e6),
    "static_friction": st.none(),
    "c_max": st.one_of(st.none(), moderate),
    "text": st.floats(-1e6, 1e6).map(repr),
    "name": st.sampled_from(importlib.import_module("sdofweb.examples").example_names()),
    "data": csv_tables,
    "layout": st.builds(_lazy("app._mechanism", "Layout"), amplitude=moderate),
    "beam": moderate_beams,
    "forcing": st.builds(
        _lazy("excitation", "step_force"), t=moderate_times, amplitude=moderate, start=moderate
    ),
    "series": st.builds(
        _lazy("excitation", "square_wave_series"),
        amplitude=moderate,
        period=moderate,
        harmonics=st.integers(1, 20),
    ),
    "config": st.builds(
        _config,
        m=moderate,
        k=moderate,
        c=moderate,
        x0=moderate,
        v0=moderate,
        P0=moderate,
        omega=moderate,
        duration=st.floats(1.0, 30.0),
    ),
    "response": st.builds(
        lambda osc, t: importlib.import_module("sdofweb.response").free_response(
            osc, x0=1.0, v0=0.0, t=t
        ),
        moderate_oscillators,
        moderate_times,
    ),
    "kind": exercise_kinds,
}


def _coil(wire: float, index: float, coils: float) -> dict[str, float]:
    """A coil spring's geometry: coil diameter ``index`` times the wire's, > 1."""
    return {"wire_diameter": wire, "coil_diameter": wire * index, "active_coils": coils}


coils = st.builds(_coil, st.floats(1e-4, 1e-2), st.floats(1.5, 20.0), st.floats(1.0, 30.0))
elements_module = importlib.import_module("sdofweb.elements")
element_models = st.one_of(
    coils.map(lambda geometry: {"element": "coil spring", **geometry}),
    st.fixed_dictionaries(
        {
            "element": st.sampled_from(
                ["axial rod", "cantilever", "simply supported", "fixed-fixed", "torsional shaft"]
            ),
            "section": st.builds(elements_module.circular_section, st.floats(1e-3, 0.1)),
            "length": moderate,
        }
    ),
).flatmap(
    lambda kwargs: st.sampled_from(list(elements_module.MATERIALS.values())).map(
        lambda material: {**kwargs, "material": material}
    )
)


def _random_forcing(t: np.ndarray, rms: float, band_fraction: float, seed: int) -> dict:
    """random_force's arguments on ``t``, the bandwidth from one frequency line (0) to Nyquist
    (1)."""
    step = float(t[1] - t[0])
    resolution, nyquist = 1.0 / (t.size * step), 0.5 / step
    bandwidth = resolution + band_fraction * (nyquist - resolution)
    return {"t": t, "rms": rms, "bandwidth": bandwidth, "seed": seed}


random_times = st.builds(np.linspace, st.just(0.0), st.floats(1.0, 30.0), st.integers(16, 200))
random_forcings = st.builds(
    _random_forcing, random_times, moderate, st.floats(0.0, 1.0), st.integers(0, 1000)
)


def _random_response(osc: Oscillator, forcing_arguments: dict, segment: int) -> dict:
    excitation = importlib.import_module("sdofweb.excitation")
    forcing = excitation.random_force(**forcing_arguments)
    response = excitation.excitation_response(osc, forcing)
    return {"osc": osc, "forcing": forcing, "response": response, "segment": segment}


undamped_oscillators = st.builds(Oscillator, m=moderate, c=st.just(0.0), k=moderate)
# Parameters whose valid range is narrower in one function, by label.
IN_RANGE_BY_FUNCTION: dict[str, dict[str, st.SearchStrategy]] = {
    "validation.finite": {"value": st.floats(-1e30, 1e30)},
    "validation.positive": {"value": st.floats(1e-300, 1e30)},
    "validation.non_negative": {"value": st.floats(0.0, 1e30)},
    "lab.coulomb_local_zeta": {
        "amplitude": moderate_arrays,
        "drop_per_cycle": st.floats(0.0, 0.19),  # below twice the smallest amplitude, 0.1
    },
    "app.content.answer_sheet.parse_seeds": {
        "text": st.lists(
            st.tuples(st.integers(0, 900), st.integers(0, 99)), min_size=1, max_size=4
        ).map(lambda ranges: ",".join(f"{low}-{low + span}" for low, span in ranges))
    },
    "phenomena.beat_period": {"osc": undamped_oscillators},
    "phenomena.beat_envelope": {"osc": undamped_oscillators},
}


# Functions whose valid arguments depend on one another: whole keyword sets.
IN_RANGE_CALLS: dict[str, st.SearchStrategy] = {
    "beams.mode_shapes": st.builds(
        lambda on_beam, n, derivative: {
            "beam": on_beam[0],
            "x": on_beam[1],
            "n": n,
            "derivative": derivative,
        },
        any_ends.flatmap(_on_beam),
        small_counts,
        st.integers(0, 3),
    ),
    "beams.rigid_body_modes": _on_beam("free-free").map(
        lambda on_beam: {"beam": on_beam[0], "x": on_beam[1]}
    ),
    "beams.receptance": st.builds(
        lambda on_beam, omega, zeta, n_modes: {
            "beam": on_beam[0],
            "omega": omega,
            "x_out": float(on_beam[1][0]),
            "x_in": float(on_beam[1][-1]),
            "zeta": zeta,
            "n_modes": n_modes,
        },
        any_ends.flatmap(_on_beam),
        IN_RANGE_BY_NAME["omega"],
        st.floats(0.0, 0.9),
        small_counts,
    ),
    "beams.tip_mass_study": st.fixed_dictionaries(
        {
            "beam": moderate_beams.map(lambda beam: dataclasses.replace(beam, ends="clamped-free")),
            "tip_mass": IN_RANGE_BY_NAME["tip_mass"],
        }
    ),
    "app.content.feedback.assess": some_exercises.flatmap(
        lambda exercise: st.fixed_dictionaries(
            {
                "exercise": st.just(exercise),
                "typed": st.lists(
                    st.none() | st.text(max_size=12) | st.floats(-1e6, 1e6).map(repr),
                    min_size=len(exercise.answers),
                    max_size=len(exercise.answers),
                ),
                "revealed": st.booleans(),
            }
        )
    ),
    "friction.coulomb_decay_comparison": st.builds(
        # equivalent damping ratio 2F/(π k x0) below 1: F below π k x0 / 2
        lambda m, k, x0, share, cycles: {
            "m": m,
            "k": k,
            "x0": x0,
            "friction": share * k * x0,
            "cycles": cycles,
        },
        moderate,
        moderate,
        moderate,
        st.floats(0.01, 1.5),
        small_counts,
    ),
    "identification.added_mass_method": st.builds(
        lambda f1, fraction, delta_m: {"f1": f1, "f2": f1 * fraction, "delta_m": delta_m},
        moderate,
        st.floats(0.1, 0.99),
        moderate,
    ),
    "elements.coil_spring_stiffness": st.builds(
        lambda modulus, geometry: {"shear_modulus": modulus, **geometry}, moderate, coils
    ),
    "elements.coil_spring_mass": st.builds(
        lambda density, geometry: {"density": density, **geometry}, moderate, coils
    ),
    "elements.element_model": element_models,
    "excitation.forcing.random_force": random_forcings,
    "excitation.random_vibration.random_response_spectra": st.builds(
        _random_response, moderate_oscillators, random_forcings, st.integers(8, 64)
    ),
    "measurement.suggested_read_options": csv_tables.map(
        lambda data: {"layout": importlib.import_module("sdofweb.measurement").table_layout(data)}
    ),
    "elements.tube_section": st.builds(
        lambda outer, fraction: {"outer_diameter": outer, "inner_diameter": outer * fraction},
        moderate,
        st.floats(0.0, 0.99),
    ),
    "identification.identify_free_decay": decays.map(
        lambda record: dict(zip("ty", record, strict=True))
    ),
    "measurement.read_record": st.sampled_from(
        list(importlib.import_module("sdofweb.measurement").QUANTITY_UNITS)
    ).flatmap(_record_arguments),
    **LAB_CALLS,
}

# A target whose calls returned a value less often than this fails: its drawn arguments were
# nearly all refused, so the contract went untested.
MIN_RETURNED_SHARE = 0.2


FLOAT_ANNOTATIONS = {"float", "float | None"}


def _in_range_strategy(
    label: str, parameter: inspect.Parameter, hostile: st.SearchStrategy
) -> st.SearchStrategy:
    """The valid range of a parameter: by function and name, by name, else moderate floats for a
    float, else (data of a fixed type) the hostile strategy."""
    if parameter.name in IN_RANGE_BY_FUNCTION.get(label, {}):
        return IN_RANGE_BY_FUNCTION[label][parameter.name]
    scalar = str(parameter.annotation) in FLOAT_ANNOTATIONS
    if scalar and parameter.name in IN_RANGE_SCALARS:
        return IN_RANGE_SCALARS[parameter.name]
    if parameter.name in IN_RANGE_BY_NAME:
        return IN_RANGE_BY_NAME[parameter.name]
    if scalar:
        return moderate
    return hostile


def assert_enough_returned(label: str, returned: list[bool]) -> None:
    share = sum(returned) / max(len(returned), 1)
    assert share >= MIN_RETURNED_SHARE, (
        f"{label}: only {sum(returned)} of {len(returned)} calls returned a value "
        f"({share:.0%} < {MIN_RETURNED_SHARE:.0%}); draw more of its valid range (IN_RANGE_BY_NAME)"
    )


# Infinities a docstring promises (the physics has them), by function and field name. A NaN is
# never allowed.
ALLOWED_INFINITIES: dict[str, set[str]] = {
    "frequency.frequency_response": {"result"},  # complex inf at exact undamped resonance
    "frequency.amplification": {"result"},
    "frequency.amplification_peak": {"result"},  # (ωn, inf) undamped
    # Q when c = 0; P0|H| and k|H| at undamped resonance
    "app.derived.derived_quantities": {"value"},
    "transmissibility.transmissibility": {"result"},  # inf at ζ = 0, β = 1
    "transmissibility.unbalance_ratio": {"result"},
    "beams.tip_mass_study": {"omega_massless_beam"},  # √(k/M), infinite at M = 0
    "app.content._answers.relative_error": {"result"},  # inf for a key of 0
    "phenomena.return_to_rest": {"result"},  # settling time inf when c = 0
    "phenomena.score_return": {"settling_time"},
    "phenomena.steady_resonant_amplitude": {"result"},  # P0/(c ωn): inf when c = 0
    "phenomena.buildup_time": {"result"},  # −ln(1 − fraction)/σ: inf when c = 0
    "response.velocity_zero_time": {"result"},  # inf when ζ >= 1 and v keeps its sign
    "friction.coulomb_free_response": {"rest_time"},  # inf when it creeps to rest (ζ >= 1)
    # inf: c = 0 with f_n in the band
    "excitation.random_vibration.random_response_spectra": {"rms_theory"},
    "Oscillator.quality_factor": {"result"},
    "Oscillator.period_d": {"result"},
    "Oscillator.log_decrement": {"result"},
}

# Parameters that are not numbers to fuzz but data of a fixed type.
_FLOAT_NAMES = {None}


def _validates(cls: type) -> bool:
    """True for a class that checks its arguments; result records hold what they are given."""
    check = getattr(cls, "__post_init__", None)
    if check is None:
        return False
    source = inspect.getsource(check)
    return "_checks." in source or "ValueError" in source


def _public(module) -> list[tuple[str, Callable]]:
    names = getattr(module, "__all__", None) or [n for n in vars(module) if not n.startswith("_")]
    found = []
    for name in names:
        value = getattr(module, name)
        if getattr(value, "__module__", None) != module.__name__:
            continue
        if inspect.isfunction(value) or (inspect.isclass(value) and _validates(value)):
            found.append((f"{module.__name__.removeprefix('sdofweb.')}.{name}", value))
    return found


def targets(modules: list[str]) -> list[tuple[str, Callable]]:
    """(label, function) for every public function and validating class of ``modules``."""
    targets = []
    for module_name in modules:
        targets += _public(importlib.import_module(module_name))
    return targets


def _fuzzable_parameters(function: Callable) -> list[inspect.Parameter]:
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):
        return []
    return [
        p
        for p in signature.parameters.values()
        if p.name != "self" and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    ]


def _non_finite_fields(value, path: str = "result", *, nan_only: bool = False) -> list[str]:
    """Paths of every NaN or infinity (only NaN with ``nan_only``) inside a result (numbers,
    arrays, dataclasses, mappings, tuples)."""

    def fields(item, where: str) -> list[str]:
        return _non_finite_fields(item, where, nan_only=nan_only)

    if isinstance(value, (bool, np.bool_, str, bytes, type(None))):
        return []
    if isinstance(value, (int, np.integer)):
        return []
    if isinstance(value, (float, complex, np.floating, np.complexfloating)):
        value = np.asarray(value)
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "fc":
            bad = np.isnan(value) if nan_only else ~np.isfinite(value)
            return [path] if np.any(bad) else []
        if value.dtype.kind == "O":
            return [p for v in value.flat for p in fields(v, path)]
        return []
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return [
            p for f in dataclasses.fields(value) for p in fields(getattr(value, f.name), f.name)
        ]
    if isinstance(value, Mapping):
        return [p for k, v in value.items() for p in fields(v, str(k))]
    if isinstance(value, (tuple, list)):
        return [p for v in value for p in fields(v, path)]
    return []


CALL_TIME_LIMIT_S = 2.0  # a call on a handful of samples that takes longer is hanging


class CallTooSlow(Exception):
    """A fuzzed call ran past CALL_TIME_LIMIT_S."""


def _too_slow(signum, frame):
    raise CallTooSlow(f"no answer within {CALL_TIME_LIMIT_S} s")


def check_outcome(label: str, call: Callable[[], object]) -> bool:
    """Call, and check the result; True when it returned one, False for a ValueError."""
    previous = signal.signal(signal.SIGALRM, _too_slow)
    signal.setitimer(signal.ITIMER_REAL, CALL_TIME_LIMIT_S)
    try:
        result = call()
    except ValueError:
        return False
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    nan = _non_finite_fields(result, nan_only=True)
    assert not nan, f"{label} returned NaN in {sorted(set(nan))}"  # never promised
    bad = set(_non_finite_fields(result)) - ALLOWED_INFINITIES.get(label, set())
    assert not bad, f"{label} returned an infinity in {sorted(bad)}"
    return True


def _draw_kwargs(data, label: str, function: Callable) -> dict:
    """Arguments for one call: every one hostile, or (half the draws) every one in range."""
    in_range = data.draw(st.booleans(), label="in range")
    if in_range and label in IN_RANGE_CALLS:
        return data.draw(IN_RANGE_CALLS[label], label="arguments")
    kwargs = {}
    for parameter in _fuzzable_parameters(function):
        if parameter.default is not parameter.empty and data.draw(st.booleans()):
            continue  # leave the default
        strategy = _strategy(function, parameter)
        if in_range:
            strategy = _in_range_strategy(label, parameter, strategy)
        kwargs[parameter.name] = data.draw(strategy, label=parameter.name)
    return kwargs


def fuzz_function(label: str, function: Callable) -> None:
    """Call ``function`` with drawn arguments (hostile, or half the time in range): each call
    returns finite numbers or raises ValueError, and enough of them return a value."""
    returned = []  # per call: True for a result, False for a ValueError

    @fuzz(max_examples=40)
    @given(data=st.data())
    def call_with_drawn_arguments(data):
        kwargs = _draw_kwargs(data, label, function)
        returned.append(check_outcome(label, lambda: function(**kwargs)))

    call_with_drawn_arguments()
    assert_enough_returned(label, returned)


def assert_each_returned_enough(returned: dict[str, list[bool]]) -> None:
    """Every label's calls returned a value at least MIN_RETURNED_SHARE of the time."""
    for label, outcomes in returned.items():
        assert_enough_returned(label, outcomes)


def parameters_without_strategy(targets: list[tuple[str, Callable]]) -> set[str]:
    """Parameters of ``targets`` that would get bare floats although they are not floats."""
    unknown = set()
    for label, function in targets:
        for parameter in _fuzzable_parameters(function):
            annotation = str(parameter.annotation)
            if parameter.name in BY_NAME or parameter.name in QUANTITY_NAMES:
                continue
            if parameter.name in BY_FUNCTION.get(function.__name__, {}):
                continue
            if annotation not in ("float", "'float'", "object"):
                unknown.add(f"{label}({parameter.name}: {annotation})")
    return unknown


def stale_table_keys(targets: list[tuple[str, Callable]], *, app: bool) -> set[str]:
    """Keys of the per-function tables (of the app layer's functions, or of the core's) that
    name no fuzzed function: a key left behind by a renamed function silently stops applying."""
    labels = {label for label, _ in targets}

    def exists(key: str) -> bool:  # a fuzzed function, or a property of an exported class
        owner, _, attribute = key.partition(".")
        return key in labels or hasattr(getattr(sdofweb, owner, None), attribute)

    keys = {
        key
        for table in (IN_RANGE_CALLS, IN_RANGE_BY_FUNCTION, ALLOWED_INFINITIES)
        for key in table
        if key.startswith("app.") == app
    }
    return {key for key in keys if not exists(key)}
