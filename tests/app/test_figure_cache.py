"""The figures shared between sessions (sdofweb.app._store and ui.memo): a figure
asked for twice is kept and then shared, one asked for once is not kept, any other input builds
its own figure, the bounds hold under any sequence of requests and threads, Streamlit leaves a
shared figure as it was, and in the running app the sessions after the second with the same
values build no chart while sessions with other values each see their own (the first point of
the displacement trace is the session's x0, by definition)."""

from __future__ import annotations

import copy
import dataclasses
import math
import sys
import threading
from pathlib import Path

import numpy as np
import plotly.graph_objects as go
import plotly.io
import plotly.tools
import pytest
from hypothesis import given
from hypothesis import strategies as st
from plotly_spec import figure as spec_figure
from plotly_spec import trace_xy
from streamlit.testing.v1 import AppTest

from sdofweb.app import charts, parameters
from sdofweb.app._store import SharedStore
from sdofweb.app.charts import _base as base
from sdofweb.app.ui import _memo
from sdofweb.app.ui._memo import held_bytes

ROOT = Path(__file__).resolve().parents[2]
APP = str(ROOT / "app.py")


def FigureCache(*, max_entries: int, max_bytes: int) -> SharedStore:
    """A shared store as the app's (:data:`_memo.SHARED`): a figure counted by its arrays' text."""
    return SharedStore(max_entries=max_entries, max_bytes=max_bytes, size=held_bytes)


def marked(label: object, points: int = 10) -> go.Figure:
    """A figure that says which key it was built for (its title) and holds ``points`` float64s."""
    return base.figure([{"type": "scatter", "y": np.zeros(points)}], {"title": repr(label)})


def text_bytes(points: int) -> int:
    """Characters of the base64 text of ``points`` float64 values: 4 for every 3 bytes begun."""
    return 4 * math.ceil(8 * points / 3)


def label(figure: go.Figure) -> str:
    return figure.layout.title.text


class Builds:
    """A build function that counts its calls."""

    def __init__(self, points: int = 10) -> None:
        self.calls: list[object] = []
        self.points = points

    def __call__(self, key: object):
        def build() -> go.Figure:
            self.calls.append(key)
            return marked(key, self.points)

        return build


# -- the store --------------------------------------------------------------------------------


def keep(cache: FigureCache, key: object, builds: Builds) -> go.Figure:
    """Ask for ``key`` twice, so that the cache keeps its figure; the figure kept."""
    cache.get(key, builds(key))
    return cache.get(key, builds(key))


def test_a_figure_asked_for_again_is_kept_and_then_shared():
    cache, builds = FigureCache(max_entries=4, max_bytes=10**6), Builds()
    key = ("time_response", parameters.Config())
    first = cache.get(key, builds(key))
    assert cache.stats().entries == 0  # asked once
    second = cache.get(("time_response", parameters.Config()), builds(key))  # equal, not same
    third = cache.get(key, builds(key))
    assert third is second is not first and builds.calls == [key, key]
    assert cache.stats() == dataclasses.replace(cache.stats(), entries=1, hits=1, misses=2)


def test_a_figure_asked_for_once_is_not_kept():
    """A class dragging sliders anywhere: no figure is asked for twice, none is kept."""
    cache, builds = FigureCache(max_entries=4, max_bytes=10**6), Builds()
    for key in range(100):
        cache.get(key, builds(key))
    assert cache.stats().entries == 0 and builds.calls == list(range(100))
    cache.get(7, builds(7))  # 7 was asked for too long ago (more than 4 * 4 keys since)
    assert cache.stats().entries == 0
    cache.get(99, builds(99))  # 99 was among the last 16 asked for
    assert cache.stats().entries == 1 and builds.calls[-2:] == [7, 99]


_FIELDS = [field.name for field in dataclasses.fields(parameters.Config)]


def _changed(config: parameters.Config, name: str) -> parameters.Config:
    """``config`` with the field ``name`` changed as little as it can be."""
    value = getattr(config, name)
    if name == "damping_mode":
        return dataclasses.replace(config, damping_mode="zeta" if value == "c" else "c")
    if isinstance(value, bool):
        changed = dataclasses.replace(config, **{name: not value})
        if name == "duration_follows":  # replacing duration_follows alone keeps the duration
            changed = dataclasses.replace(changed, duration=config.duration)
        return changed
    step = math.nextafter(value, math.inf)  # the next float: the smallest change there is
    extra = {"duration_follows": False} if name == "duration" else {}
    return dataclasses.replace(config, **{name: step}, **extra)


@given(
    x0=st.floats(-1.0, 1.0),
    v0=st.floats(-10.0, 10.0),
    name=st.sampled_from(_FIELDS),
)
def test_a_change_of_any_config_value_builds_a_figure_of_its_own(x0, v0, name):
    cache, builds = FigureCache(max_entries=8, max_bytes=10**6), Builds()
    config = parameters.Config(x0=x0, v0=v0)
    other = _changed(config, name)
    assert getattr(other, name) != getattr(config, name)
    for _ in range(3):
        for each in (config, other):
            assert label(cache.get(("time_response", each), builds(each))) == repr(each)
    assert builds.calls == [config, other] * 2 and cache.stats().entries == 2
    # the same values under another figure's name are another figure
    assert label(keep(cache, ("frequency_response", config), Builds())) == repr(
        ("frequency_response", config)
    )


def test_the_least_recently_used_figure_goes_first():
    cache, builds = FigureCache(max_entries=3, max_bytes=10**6), Builds()
    for key in "abc":
        keep(cache, key, builds)
    cache.get("a", builds("a"))  # a is now the most recently used
    keep(cache, "d", builds)  # full: b goes
    builds.calls.clear()
    for key in "acd":
        cache.get(key, builds(key))
    assert builds.calls == []
    keep(cache, "b", builds)  # built again (and a, the least recent now, goes)
    assert builds.calls == ["b", "b"] and cache.stats().entries == 3
    cache.get("a", builds("a"))
    assert builds.calls[-1] == "a"


def test_the_byte_bound_holds_and_a_figure_above_it_is_served_but_not_kept():
    points = 1000  # 8000 bytes of float64 each: 10,668 characters of base64
    cache, builds = FigureCache(max_entries=100, max_bytes=25_000), Builds(points)
    for key in range(5):
        keep(cache, key, builds)
    assert cache.stats().entries == 2 and cache.stats().nbytes == 2 * 10_668
    huge = FigureCache(max_entries=100, max_bytes=10_667)
    for _ in range(4):
        assert label(huge.get("big", builds("big"))) == repr("big")
    assert huge.stats().entries == 0 and builds.calls[-4:] == ["big"] * 4


@given(
    max_entries=st.integers(1, 5),
    max_bytes=st.integers(1000, 5000),
    requests=st.lists(st.tuples(st.integers(0, 7), st.integers(1, 300)), max_size=60),
)
def test_the_store_behaves_as_a_plain_list_model(max_entries, max_bytes, requests):
    """Against an independent model: a list of (key, bytes) held, most recent last, trimmed from
    the front, and a list of the keys asked for and not held, of which the last 4 * max_entries
    count; the sizes are chosen per key (the first request's)."""
    cache = FigureCache(max_entries=max_entries, max_bytes=max_bytes)
    model: list[tuple[int, int]] = []
    asked: list[int] = []
    points_of: dict[int, int] = {}
    for key, points in requests:
        points = points_of.setdefault(key, points)
        builds = Builds(points)
        figure = cache.get(key, builds(key))
        assert label(figure) == repr(key)
        held = [k for k, _ in model]
        assert bool(builds.calls) == (key not in held)
        if key in held:
            model.append(model.pop(held.index(key)))
        elif key not in asked[-4 * max_entries :]:
            asked.append(key)
        else:
            asked = [k for k in asked[-4 * max_entries :] if k != key]
            if text_bytes(points) <= max_bytes:
                model.append((key, text_bytes(points)))
                while len(model) > max_entries or sum(size for _, size in model) > max_bytes:
                    model.pop(0)
        stats = cache.stats()
        assert stats.entries == len(model) <= max_entries
        assert stats.nbytes == sum(size for _, size in model) <= max_bytes


@pytest.fixture
def eager_thread_switches():
    """Threads switch as often as the interpreter lets them, so that races show."""
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    yield
    sys.setswitchinterval(interval)


def test_threads_each_get_the_figure_of_their_own_key(eager_thread_switches):
    cache = FigureCache(max_entries=5, max_bytes=10**6)
    figures = {key: marked(key) for key in range(20)}  # built beforehand: the threads race
    built: list[int] = []
    wrong: list[tuple[int, str]] = []
    start = threading.Barrier(8)

    def session(number: int) -> None:
        start.wait()
        for step in range(300):
            key = (number * 7 + step) % 20
            shown = label(cache.get(key, lambda key=key: built.append(key) or figures[key]))
            if shown != repr(key):
                wrong.append((key, shown))

    threads = [threading.Thread(target=session, args=(n,)) for n in range(8)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    stats = cache.stats()
    assert wrong == []
    assert stats.hits + stats.misses == 8 * 300 and stats.misses == len(built)
    assert stats.entries == 5 and stats.nbytes == 5 * text_bytes(10)


def test_nbytes_adds_up_the_base64_text_of_the_arrays_of_traces_and_frames():
    figure = base.figure(
        [
            {"type": "scatter", "x": np.arange(50, dtype=np.int32), "y": np.ones(100)},
            {"type": "scatter", "y": np.ones(3, dtype=np.float32), "name": "a name"},
        ],
        {},
        [{"data": [{"y": np.ones(25)}]}],
    )
    # base64: 4 characters for every 3 bytes begun; arrays of 200, 800, 12 and 200 bytes
    assert figure.nbytes == 4 * (67 + 267 + 4 + 67)
    assert held_bytes(figure) == figure.nbytes and held_bytes((np.ones(3), [np.ones(2)])) == 40
    # A figure kept with the motion it draws (the Forced page's) counts as both.
    assert held_bytes((np.ones(3), figure, ("a fact",))) == 24 + figure.nbytes


def test_a_shared_figure_is_drawn_as_the_figure_it_was_built_as():
    """Its dict is that of an identical figure built apart, frames included (that it is Plotly's
    own: tests/app/test_plain_figure.py), and every call gives containers of its own."""
    config = parameters.Config(omega=2.5)

    def build() -> go.Figure:
        return charts.frequency_response_figure(config.oscillator, config.omega, swept=True)

    shared = build()
    expected = build().to_dict()
    assert expected["frames"] and shared.to_dict() == expected
    assert plotly.io.to_json(shared) == plotly.io.to_json(build())
    drawn = shared.to_dict()
    drawn["layout"]["height"] = 1
    drawn["data"][0].clear()
    drawn["frames"].pop()
    assert shared.to_dict() == expected
    assert shared.layout.height == expected["layout"]["height"]  # the figure is still whole
    assert len(shared.frames) == len(expected["frames"])


def test_bounds_below_one_are_refused_with_their_value():
    with pytest.raises(ValueError, match="max_entries must be at least 1, got 0"):
        FigureCache(max_entries=0, max_bytes=10)
    with pytest.raises(ValueError, match="max_bytes must be at least 1, got -5"):
        FigureCache(max_entries=1, max_bytes=-5)


def test_streamlit_reads_a_shared_figure_and_leaves_it_as_it_was():
    """What st.plotly_chart does with a figure (Streamlit 1.68, elements/plotly_chart.py): the
    figure's dict via plotly.tools, then its JSON. The held figure must come out unchanged."""
    config = parameters.Config()
    figure = charts.time_response_figure(config.response(), envelope=(0.3, 0.25))
    before = copy.deepcopy(figure.to_dict())
    arrays_before = [np.array(trace.y, copy=True) for trace in figure.data]
    specs = set()
    for _ in range(2):
        drawn = plotly.tools.return_figure_from_figure_or_data(figure, validate_figure=True)
        specs.add(plotly.io.to_json(drawn, validate=False))
    assert len(specs) == 1
    assert figure.to_dict() == before
    for trace, array in zip(figure.data, arrays_before, strict=True):
        assert isinstance(trace.y, np.ndarray) and np.array_equal(trace.y, array)


# -- in the app ---------------------------------------------------------------------------------


@pytest.fixture
def empty_cache():
    _memo.SHARED.clear()
    yield _memo.SHARED
    _memo.SHARED.clear()


def visit(query: dict[str, str] | None = None) -> AppTest:
    """A new session on the time page (the root), with ``query`` in its link."""
    at = AppTest.from_file(APP, default_timeout=30)
    for name, value in (query or {}).items():
        at.query_params[name] = value
    at.run()
    assert not at.exception, [e.value for e in at.exception]
    return at


def first_displacement(at: AppTest) -> float:
    """x at t = 0 of the time chart: the session's x0 (its initial displacement)."""
    _, x = trace_xy(spec_figure(at.get("plotly_chart")[0].proto.spec)["data"][0])
    return float(x[0])


def test_sessions_after_the_second_with_the_same_values_build_no_chart(empty_cache, monkeypatch):
    built = []
    original = charts.time_response_figure
    monkeypatch.setattr(
        charts, "time_response_figure", lambda *a, **k: built.append(1) or original(*a, **k)
    )
    first, second, third, fourth = visit(), visit(), visit(), visit()
    assert len(built) == 2  # the first session's figure is not kept, the second's is
    spec = first.get("plotly_chart")[0].proto.spec
    for later in (second, third, fourth):
        assert later.get("plotly_chart")[0].proto.spec == spec
    assert empty_cache.stats().hits >= 2


def test_sessions_with_other_values_each_see_their_own_time_chart(empty_cache):
    teacher = visit()
    student = visit({"x0": "0.5"})
    assert first_displacement(teacher) == 0.3 and first_displacement(student) == 0.5
    student.slider(key="x0").set_value(-0.25).run()
    teacher.run()
    assert first_displacement(student) == -0.25 and first_displacement(teacher) == 0.3
    late = visit({"x0": "-0.25"})  # the student's values: the student's figure
    assert late.get("plotly_chart")[0].proto.spec == student.get("plotly_chart")[0].proto.spec


def test_the_frequency_page_shares_its_chart_only_for_the_same_system_and_omega(
    empty_cache, monkeypatch
):
    built = []
    original = charts.frequency_response_figure
    monkeypatch.setattr(
        charts, "frequency_response_figure", lambda *a, **k: built.append(a) or original(*a, **k)
    )

    def frequency_page(query: dict[str, str]) -> str:
        at = visit(query)
        at.switch_page("pages/frequency_response.py").run()
        assert not at.exception, [e.value for e in at.exception]
        return at.get("plotly_chart")[0].proto.spec

    def direct(omega: float) -> str:  # the figure built for these inputs alone, uncached
        osc = parameters.Config(omega=omega).oscillator
        built_before = len(built)
        figure = original(osc, omega, swept=True, height=charts.FREQUENCY_HEIGHT)
        spec = plotly.io.to_json(figure, validate=False)
        assert len(built) == built_before
        return spec

    omegas = ("1.5", "1.5", "2.5", "1.5", "2.5", "2.5")
    slow, again, fast, third, faster, fastest = (frequency_page({"omega": w}) for w in omegas)
    assert [args[1] for args in built] == [1.5, 1.5, 2.5, 2.5]  # each kept when asked again
    assert slow == again == third == direct(1.5)
    assert fast == faster == fastest == direct(2.5) != slow
