"""A class session in the browser: a teacher and three students in separate browser contexts.

The teacher signs in with the server's key, starts a class and asks the natural-frequency
exercise with one seed; the students open the link the QR code holds (decoded from the
screenshot), join, and answer: one right, one with the usual mistake k/m (square root
forgotten), one nonsense. The oracle is the exercise's own printed numbers worked by hand
(ωn = √(k/m), τ = 2π/ωn), not the store. The dashboard's counts, a student's reload, the reveal
and "Follow me" are checked on the rendered pages. The class of four runs on both databases: a
SQLite file, the default, and a throwaway PostgreSQL server, the database of a class served by
several machines (skipped with a message without Debian's postgresql); a student's pages on a
SQLite file. Both databases run every test of the class store
(tests/app/test_classroom_store.py), and two app processes share one SQLite file through a
process killed mid-class (tests/deploy/test_class_restart.py).
"""

from __future__ import annotations

import io
import math
import re
from urllib.parse import parse_qsl, urlsplit

import databases
import pytest
import zxingcpp
from PIL import Image
from playwright.sync_api import expect

from sdofweb.app.classroom import ClassStore
from sdofweb.app.content.exercises import make_exercise
from sdofweb.app.parameters import QUANTITIES
from sdofweb.app.ui.classroom import WATCH_S

TIMEOUT_MS = 30_000
KEY = "a key for the tests"
NICKNAME = "Ada"


@pytest.fixture(params=["sqlite", "postgresql"])
def class_database(request, tmp_path):
    """A new class database: a SQLite file, or a PostgreSQL database (by the test's parameter)."""
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path / 'classroom.sqlite3'}"
    return databases.new_database(request.getfixturevalue("postgres_url"))


@pytest.fixture
def class_url(class_database, start_server):
    """An app server on :func:`class_database`, with the teacher key :data:`KEY`."""
    env = {"SDOFWEB_CLASS_DB": class_database, "SDOFWEB_TEACHER_KEY": KEY}
    with start_server(env) as base_url:
        yield base_url


def _idle(page) -> None:
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=TIMEOUT_MS
    )


def _metric(page, label: str):
    return page.get_by_test_id("stMetric").filter(has_text=label).get_by_test_id("stMetricValue")


def _by_hand() -> tuple[str, str, str]:
    """The exercise's ωn and τ from the numbers its question prints, and the mistake k/m."""
    question = make_exercise("natural_frequency", 1).question
    m = float(re.search(r"m = ([\d.]+) kg", question).group(1))
    k = float(re.search(r"k = ([\d.]+) N/m", question).group(1))
    omega = math.sqrt(k / m)
    return f"{omega:.4f}", f"{2 * math.pi / omega:.4f}", f"{k / m:.4f}"


def _join(browser, link: str, nickname: str, viewport: dict[str, int]):
    context = browser.new_context(viewport=viewport)
    page = context.new_page()
    page.goto(link)
    _idle(page)
    if nickname:
        page.get_by_label("Nickname (optional: the teacher may show it)").fill(nickname)
    page.get_by_role("button", name="Join the class").click()
    expect(page.get_by_role("button", name="Send my answer")).to_be_visible(timeout=TIMEOUT_MS)
    return context, page


def _answer(page, omega: str, period: str) -> None:
    page.get_by_label("natural frequency ωn (rad/s)").fill(omega)
    page.get_by_label("period τ (s)").fill(period)
    page.get_by_role("button", name="Send my answer").click()
    _idle(page)


#: The browser loads the sliders' code (a chunk of Streamlit's own) when a page first draws one.
SLIDER_CODE = re.compile(r"/static/js/Slider\.[^/]*\.js$")


def _sidebar_sliders(page) -> dict[str, str]:
    """The value each slider of the sidebar shows, by its label."""
    sliders = page.get_by_test_id("stSidebar").get_by_role("slider")
    return {
        slider.get_attribute("aria-label"): slider.get_attribute("aria-valuetext")
        for slider in sliders.all()
    }


@pytest.mark.parametrize("class_database", ["sqlite"], indirect=True)
def test_a_student_keeps_the_sidebar_through_the_class_pages_looks(
    browser, class_database, class_url
):
    """A student whose browser gets the sliders' code late (a slow phone, a busy laptop) joins,
    then the Class page looks at the class twice: the sidebar keeps the system it showed, and
    the link says it. (The sliders, drawn only once their code had arrived, took the values of
    the run after joining, which did not carry them, and fell to their minima; the next look
    sent those minima back to the server.)"""
    started = ClassStore(class_database).start_session(KEY)
    ClassStore(class_database).push_exercise(started.code, started.token, "natural_frequency", 1)
    context = browser.new_context(viewport={"width": 1280, "height": 720})
    page = context.new_page()
    held = []
    page.route(SLIDER_CODE, held.append)
    page.goto(f"{class_url}/classroom?code={started.code}")
    expect(page).to_have_url(re.compile(r"[?&]m="), timeout=TIMEOUT_MS)  # the sidebar's system
    _idle(page)
    shown = dict(parse_qsl(urlsplit(page.url).query))
    expected = {QUANTITIES[name].label: shown[name] for name in ("m", "k", "c", "x0", "v0", "P0")}
    page.get_by_role("button", name="Join the class").click()
    expect(page.get_by_role("button", name="Send my answer")).to_be_visible(timeout=TIMEOUT_MS)
    _idle(page)
    assert held, "the sliders' code was never asked for"
    for request in held:
        request.continue_()
    expect(page.get_by_test_id("stSidebar").get_by_role("slider")).to_have_count(8)
    page.wait_for_timeout(2.5 * WATCH_S * 1000)  # two looks at the class
    _idle(page)
    sliders = _sidebar_sliders(page)
    assert {label: sliders[label] for label in expected} == expected
    expect(page.get_by_role("switch", name="Duration follows m, k and c")).to_be_checked()
    after = dict(parse_qsl(urlsplit(page.url).query))
    assert {name: after[name] for name in ("m", "k", "c", "x0", "v0", "P0")} == {
        name: shown[name] for name in ("m", "k", "c", "x0", "v0", "P0")
    }
    assert "duration" not in after  # still following the system
    context.close()


def test_a_teacher_and_three_students(browser, class_url, watch_errors, artifacts_dir):
    omega, period, mistake = _by_hand()
    teacher_context = browser.new_context(viewport={"width": 1280, "height": 720})
    teacher = teacher_context.new_page()
    errors = watch_errors(teacher)
    teacher.goto(f"{class_url}/classroom")
    _idle(teacher)
    teacher.get_by_text("I am the teacher").click()
    teacher.get_by_label("Teacher key").fill("not the key")
    teacher.get_by_role("button", name="Sign in as the teacher").click()
    expect(teacher.get_by_text("That is not this server's teacher key.")).to_be_visible(
        timeout=TIMEOUT_MS
    )
    teacher.get_by_label("Teacher key").fill(KEY)
    teacher.get_by_role("button", name="Sign in as the teacher").click()
    teacher.get_by_role("button", name="Start a class").click()
    code_shown = _metric(teacher, "Class code")
    expect(code_shown).to_have_text(re.compile(r"^[A-Z2-9]{6}$"), timeout=TIMEOUT_MS)
    code = code_shown.inner_text().strip()

    teacher.get_by_role("button", name="QR code").click()
    dialog = teacher.get_by_role("dialog")
    picture = dialog.get_by_role("img").first
    expect(picture).to_be_visible(timeout=TIMEOUT_MS)
    link = zxingcpp.read_barcodes(Image.open(io.BytesIO(picture.screenshot())))[0].text
    assert dict(parse_qsl(urlsplit(link).query)) == {"code": code}
    assert link == dialog.get_by_test_id("stCode").locator("code").inner_text().strip()
    teacher.keyboard.press("Escape")
    expect(dialog).to_be_hidden(timeout=TIMEOUT_MS)

    expect(teacher.get_by_role("combobox", name="Exercise")).to_be_visible(timeout=TIMEOUT_MS)
    teacher.get_by_role("button", name="Ask the room").click()
    expect(teacher.get_by_text("Natural frequency and period (seed 1)")).to_be_visible(
        timeout=TIMEOUT_MS
    )

    phone = {"width": 390, "height": 844}
    right_context, right = _join(browser, link, NICKNAME, phone)
    mistaken_context, mistaken = _join(browser, link, "", {"width": 1280, "height": 720})
    nonsense_context, nonsense = _join(browser, link, "<b>Bob</b>", phone)
    for page in (right, mistaken, nonsense):
        expect(page.get_by_test_id("stMain")).to_contain_text(
            "A mass m = 30 kg hangs on a spring of stiffness k = 1600 N/m", timeout=TIMEOUT_MS
        )
    expect(nonsense.get_by_text("<b>Bob</b>", exact=False)).to_be_visible()  # shown as typed
    _answer(right, omega, period)
    expect(right.get_by_text("Right").first).to_be_visible(timeout=TIMEOUT_MS)
    _answer(mistaken, mistake, period)
    expect(mistaken.get_by_text("square root forgotten?")).to_be_visible(timeout=TIMEOUT_MS)
    _answer(nonsense, "banana", "a while")
    expect(nonsense.get_by_text("1 try sent; every one is kept.")).to_be_visible(timeout=TIMEOUT_MS)

    expect(_metric(teacher, "Joined")).to_have_text("3", timeout=TIMEOUT_MS)
    expect(_metric(teacher, "Answered")).to_have_text("3", timeout=TIMEOUT_MS)
    expect(_metric(teacher, "Right")).to_have_text("1", timeout=TIMEOUT_MS)
    main = teacher.get_by_test_id("stMain")
    expect(main).to_contain_text("Usual mistakes: 1 · square root forgotten", timeout=TIMEOUT_MS)
    expect(main).to_contain_text(
        "1 right, 1 a usual mistake, 0 another wrong value, 1 nothing readable"
    )
    expect(main).not_to_contain_text(NICKNAME)  # names hidden until the teacher shows them
    teacher.get_by_text("Names", exact=True).click()
    expect(teacher.get_by_test_id("stDataFrame")).to_be_visible(timeout=TIMEOUT_MS)
    teacher.screenshot(path=artifacts_dir / "class-teacher-1280x720.png")

    # joining and answering leave the sidebar's system alone (joining once reset it to minima)
    expect(mistaken.get_by_role("slider", name="Mass m (kg)")).to_have_attribute(
        "aria-valuetext", "2"
    )
    assert dict(parse_qsl(urlsplit(mistaken.url).query))["m"] == "2"
    mistaken.reload()  # a reload finds the student and the try in the database
    expect(mistaken.get_by_label("natural frequency ωn (rad/s)")).to_have_value(
        mistake, timeout=TIMEOUT_MS
    )
    expect(mistaken.get_by_text("1 try sent; every one is kept.")).to_be_visible()
    _answer(mistaken, omega, period)
    expect(_metric(teacher, "Right")).to_have_text("2", timeout=TIMEOUT_MS)

    teacher.get_by_role("button", name="Reveal the key").click()
    for page in (right, mistaken, nonsense):  # each screen looks every 2 s
        expect(page.get_by_role("heading", name="Worked solution")).to_be_visible(
            timeout=TIMEOUT_MS
        )
    expect(nonsense.get_by_test_id("stMain")).to_contain_text(f"{float(omega):.4g} rad/s")
    right.screenshot(path=artifacts_dir / "class-student-390x844.png", timeout=TIMEOUT_MS * 2)

    nonsense.get_by_text("Follow the teacher").first.click()  # this student leaves it
    _idle(nonsense)
    teacher.get_by_role("link", name="Time", exact=True).click()
    slider = teacher.get_by_role("slider", name="Mass m (kg)")
    slider.focus()
    slider.press("End")
    expect(slider).to_have_attribute("aria-valuetext", re.compile(r"^\d"), timeout=TIMEOUT_MS)
    _idle(teacher)
    mass = slider.get_attribute("aria-valuetext")
    teacher.get_by_role("button", name="Follow me").click()
    for page in (right, mistaken):
        # the Time page, at the root like the teacher's, with the teacher's mass
        page.wait_for_url(re.compile(rf"/(time_response)?\?.*\bm={mass}\b"), timeout=TIMEOUT_MS)
        expect(page.get_by_role("slider", name="Mass m (kg)")).to_have_attribute(
            "aria-valuetext", mass, timeout=TIMEOUT_MS
        )
    nonsense.wait_for_timeout(3000)  # longer than a look at the class
    assert urlsplit(nonsense.url).path == "/classroom"
    assert not errors, errors
    for context in (teacher_context, right_context, mistaken_context, nonsense_context):
        context.close()
