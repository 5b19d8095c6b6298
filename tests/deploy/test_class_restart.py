"""Killing an app process while a class answers: no stored try is lost, and its students get
their work back on a reload.

K = 2 app processes behind nginx (deploy/serve.py) share one SQLite file. Four students join in
Chromium through nginx and answer; the process serving the first student is killed (SIGKILL);
every student reloads and finds their typed answer and their try count, answers again, and the
database holds every try. The oracle is what each student typed and how many times they sent it.
Needs Debian's nginx and chromium (skipped with a message without them).
"""

from __future__ import annotations

import concurrent.futures
import math
import os
import re
import shutil
import signal
import sys
import tempfile
from pathlib import Path

import pytest
import sqlalchemy as sa

from sdofweb.app import classroom
from sdofweb.app.classroom import ClassStore, _schema
from sdofweb.app.content.exercises import make_exercise

REPO = Path(__file__).resolve().parents[2]
sys.path[:0] = [str(REPO / "bench"), str(REPO / "deploy")]

import first_visit  # noqa: E402
import serve  # noqa: E402

UPSTREAM = "x-sdofweb-upstream"
KEY = "a key for the tests"
TIMEOUT_MS = 60_000
STUDENTS = 4

pytestmark = pytest.mark.browser


@pytest.fixture(scope="module")
def class_deployment():
    """Two app processes behind nginx on one class database; yields (deployment, its URL)."""
    if shutil.which("nginx") is None:
        if os.environ.get("SDOFWEB_REQUIRE_NGINX") == "1":
            pytest.fail("nginx is missing but SDOFWEB_REQUIRE_NGINX=1")
        pytest.skip("nginx not found: apt-get install -y nginx to run the deployment tests")
    if not Path(first_visit.CHROMIUM).exists():
        pytest.skip(f"{first_visit.CHROMIUM} not found: apt-get install chromium")
    data = Path(tempfile.mkdtemp(prefix="sdofweb-class-data-"))
    database = f"sqlite:///{data / 'classroom.sqlite3'}"
    settings = {classroom.DATABASE_ENV: database, classroom.TEACHER_KEY_ENV: KEY}
    saved = {name: os.environ.get(name) for name in settings}
    os.environ.update(settings)  # the app processes inherit supervisord's environment
    run = serve.Deployment(
        processes=2,
        port=serve.free_port(),
        expose_upstream=True,
        run_dir=Path(tempfile.mkdtemp(prefix="sdofweb-class-deploy-")),
    )
    try:
        run.start()
        yield run, database
    finally:
        run.stop()
        for name, value in saved.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value
        shutil.rmtree(run.run_dir, ignore_errors=True)
        shutil.rmtree(data, ignore_errors=True)


def _in_chromium(work):
    """``work(browser)`` in a thread of its own (no asyncio loop of pytest's in the way)."""

    def in_thread():
        from playwright.sync_api import sync_playwright

        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(
                executable_path=first_visit.CHROMIUM, args=first_visit.CHROMIUM_ARGS
            )
            try:
                return work(browser)
            finally:
                browser.close()

    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        return pool.submit(in_thread).result()


def _typed(number: int) -> tuple[str, str]:
    """Student ``number``'s answers: ωn off by a different amount each, the right period."""
    config = make_exercise("natural_frequency", 1).config
    omega = math.sqrt(config.k / config.m)
    return f"{omega * (1.5 + number):.4f}", f"{2 * math.pi / omega:.4f}"


def test_killing_an_app_process_loses_no_try(class_deployment):
    deployment, database = class_deployment
    store = ClassStore(database)
    started = store.start_session(KEY)
    question = store.push_exercise(started.code, started.token, "natural_frequency", 1)
    addresses = [f"127.0.0.1:{port}" for port in deployment.app_ports]

    def work(browser):
        from playwright.sync_api import expect

        def idle(page):
            expect(page.get_by_test_id("stApp")).to_have_attribute(
                "data-test-script-state", "notRunning", timeout=TIMEOUT_MS
            )

        def send(page, number: int, tries: int) -> None:
            omega, period = _typed(number)
            page.get_by_label("natural frequency ωn (rad/s)").fill(omega)
            page.get_by_label("period τ (s)").fill(period)
            page.get_by_role("button", name="Send my answer").click()
            word = "try" if tries == 1 else "tries"
            expect(page.get_by_text(f"{tries} {word} sent; every one is kept.")).to_be_visible(
                timeout=TIMEOUT_MS
            )

        def watch_websockets(page) -> list[str]:
            """The process that answered each websocket handshake of ``page``, in order."""
            answered: list[str] = []
            cdp = page.context.new_cdp_session(page)
            cdp.on(
                "Network.webSocketHandshakeResponseReceived",
                lambda event: answered.append(
                    {k.lower(): v for k, v in event["response"]["headers"].items()}[UPSTREAM]
                ),
            )
            cdp.send("Network.enable")
            return answered

        students = []
        websockets = []
        for number in range(STUDENTS):
            page = browser.new_context(viewport={"width": 1280, "height": 720}).new_page()
            websockets.append(watch_websockets(page))
            page.goto(f"{deployment.url}/classroom?code={started.code}")
            idle(page)
            page.get_by_role("button", name="Join the class").click()
            expect(page.get_by_role("button", name="Send my answer")).to_be_visible(
                timeout=TIMEOUT_MS
            )
            send(page, number, 1)
            # the process behind this browser's route cookie (the page itself is nginx's file)
            health = page.request.get(f"{deployment.url}/_stcore/health")
            students.append((page, health.headers[UPSTREAM].split(", ")[-1]))

        victim = students[0][1]
        os.kill(deployment.app_pids()[addresses.index(victim)], signal.SIGKILL)
        for number, (page, _) in enumerate(students):
            page.reload()  # on the survivor, or on the victim once supervisord restarted it
            expect(page.get_by_label("natural frequency ωn (rad/s)")).to_have_value(
                _typed(number)[0], timeout=TIMEOUT_MS
            )
            expect(page.get_by_text("1 try sent; every one is kept.")).to_be_visible()
            send(page, number, 2)
        # the killed process is back (and nginx asks it again): each browser's requests still
        # reach the process of its session, the one that took its last websocket
        serve.wait_healthy(f"http://{victim}", deployment.supervisor, timeout_s=30)
        page.wait_for_timeout((serve.UPSTREAM_FAIL_TIMEOUT_S + 1) * 1000)
        for number, (page, _) in enumerate(students):
            health = page.request.get(f"{deployment.url}/_stcore/health")
            assert health.headers[UPSTREAM].split(", ")[-1] == websockets[number][-1], number
        return [upstream for _, upstream in students], victim

    upstreams, victim = _in_chromium(work)
    assert upstreams.count(victim) >= 1  # at least the first student lost their process
    with store.engine.connect() as connection:
        rows = connection.execute(
            sa.select(_schema.answers.c.student_id, _schema.answers.c.typed)
            .where(_schema.answers.c.question_id == question)
            .order_by(_schema.answers.c.id)
        ).all()
    assert len(rows) == 2 * STUDENTS
    assert len({student for student, _ in rows}) == STUDENTS
    typed = sorted(re.findall(r'"([\d.]+)"', rows_text) for rows_text in (r.typed for r in rows))
    expected = sorted([list(_typed(n)) for n in range(STUDENTS)] * 2)
    assert typed == expected
    serve.wait_healthy(f"http://{victim}", deployment.supervisor, timeout_s=30)  # restarted
    store.engine.dispose()
