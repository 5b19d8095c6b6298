"""Shared test configuration: a marker per test folder, and a derandomised hypothesis profile so
that CI failures reproduce (``--hypothesis-profile=fast`` draws a tenth of the examples).

The folders follow the code: ``core`` (numpy/scipy only), ``app`` (the app layer, pages under
AppTest), ``browser`` (headless Chromium) and ``deploy`` (nginx, the load bench). Each test gets
its folder's marker, and each module's doctests that of its layer, so ``python -m pytest -m core``
runs the core alone. On an install of the core alone (numpy and scipy, with pytest, hypothesis and
mpmath: no Streamlit, no Plotly), the app's folders and the app layer's doctests are not
collected, so ``python -m pytest -m core`` runs there too.
"""

import importlib.util
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

TESTS = Path(__file__).resolve().parent
PACKAGE = TESTS.parent / "sdofweb"
FOLDERS = ("core", "app", "browser", "deploy")


def _folder(path: Path) -> str:
    """The marker of a test file, or of a module whose doctests run: its folder's name."""
    if path.is_relative_to(PACKAGE):
        return "app" if path.is_relative_to(PACKAGE / "app") else "core"
    folder = path.relative_to(TESTS).parts[0]
    if folder not in FOLDERS:
        raise pytest.UsageError(f"{path}: tests live in one of {FOLDERS}")
    return folder


APP_INSTALLED = all(importlib.util.find_spec(name) for name in ("streamlit", "plotly"))
NEEDS_THE_APP = (
    TESTS / "app",
    TESTS / "browser",
    TESTS / "deploy",
    TESTS / "databases.py",  # SQLAlchemy, for the class store's tests
    TESTS / "browser_pages.py",  # Playwright, for the browser tests' pages
    PACKAGE / "app",
)


class _WithoutTheApp:
    """Leaves out what needs the app extra when it is not installed. A plugin, not a conftest
    hook: a conftest's collection hooks apply to its own folder only, and the app layer's
    doctests are collected from ``sdofweb/app``."""

    @staticmethod
    def pytest_ignore_collect(collection_path: Path) -> bool | None:
        path = collection_path.resolve()
        if any(path.is_relative_to(folder) for folder in NEEDS_THE_APP):
            return True
        return None  # pytest decides


def pytest_configure(config: pytest.Config) -> None:
    """Without Streamlit and Plotly, collect the core's tests only. With them, name the type
    check's report file before any worker starts, so that every worker finds it."""
    if not APP_INSTALLED:
        config.pluginmanager.register(_WithoutTheApp(), "sdofweb-without-the-app")
    elif not hasattr(config, "workerinput"):
        import typecheck

        typecheck.report_path()


_TYPE_CHECK = pytest.StashKey[object]()


def _start_the_type_check(config: pytest.Config, ids) -> None:
    """Start mypy beside the tests once collection shows its test will run (see typecheck)."""
    import typecheck

    if _TYPE_CHECK not in config.stash and any(i == typecheck.TEST_ID for i in ids):
        config.stash[_TYPE_CHECK] = typecheck.start(typecheck.report_path())


def pytest_collection_finish(session: pytest.Session) -> None:
    """Without workers, the session's own collection decides."""
    if APP_INSTALLED and not hasattr(session.config, "workerinput"):
        _start_the_type_check(session.config, [item.nodeid for item in session.items])


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_node_collection_finished(node, ids) -> None:
    """With pytest-xdist, the first worker's collection decides, in the controller."""
    _start_the_type_check(node.config, ids)


def pytest_unconfigure(config: pytest.Config) -> None:
    """A check still running when the session ends (stopped early) is stopped with it, and the
    report's folder goes."""
    check = config.stash.get(_TYPE_CHECK, None)
    if check is not None and check.poll() is None:
        check.kill()
        check.wait()
    if APP_INSTALLED and not hasattr(config, "workerinput"):
        import typecheck

        typecheck.remove_report()


#: The order the folders run in: the slowest tests (a browser, a deployment) first, so that a
#: parallel run's workers finish together on the many short tests of the app and the core.
RUN_ORDER = ("browser", "deploy", "app", "core")


def pytest_collection_modifyitems(config, items):
    """Mark each test with its folder (doctests with their module's layer), and run the folders
    in :data:`RUN_ORDER` (each folder's tests keep their order)."""
    folders = {item: _folder(Path(item.path).resolve()) for item in items}
    for item, folder in folders.items():
        item.add_marker(folder)
    items.sort(key=lambda item: RUN_ORDER.index(folders[item]))


settings.register_profile(
    "sdofweb",
    derandomize=True,
    deadline=None,
    max_examples=200,  # the fuzz tests scale theirs by the loaded profile's share of it
    suppress_health_check=[HealthCheck.too_slow],
)
# A tenth of the examples, for a quick run while working: --hypothesis-profile=fast
settings.register_profile("fast", settings.get_profile("sdofweb"), max_examples=20)
settings.load_profile("sdofweb")

_ACCURACY_LINES = pytest.StashKey[list[str]]()


@pytest.fixture(scope="session")
def accuracy_report(request: pytest.FixtureRequest) -> list[str]:
    """Lines the accuracy tests add, printed in the terminal summary at the end of the run."""
    return request.config.stash.setdefault(_ACCURACY_LINES, [])


def pytest_terminal_summary(terminalreporter, exitstatus, config) -> None:
    """Print the worst normwise errors found against the high-precision reference."""
    lines = config.stash.get(_ACCURACY_LINES, [])
    if lines:
        terminalreporter.section("accuracy against the 60-digit mpmath reference")
        for line in lines:
            terminalreporter.write_line(line)


@pytest.fixture(scope="session")
def postgres_url():
    """The URL of a throwaway PostgreSQL server's ``postgres`` database, for the session
    (skipped without the server's binaries unless ``SDOFWEB_REQUIRE_POSTGRES=1``)."""
    import databases  # SQLAlchemy: the app extra's, not the core's

    with databases.postgres_server() as url:
        yield url


@pytest.fixture(params=["sqlite", "postgresql"])
def database_url(request, tmp_path):
    """A new empty database's URL: a SQLite file, then a PostgreSQL database."""
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path / 'classroom.sqlite3'}"
    import databases

    return databases.new_database(request.getfixturevalue("postgres_url"))
