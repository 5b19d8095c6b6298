"""The Class page under AppTest: a teacher and students as separate sessions on one database.

Each session is its own AppTest (as two browser tabs are two Streamlit sessions); the database is
a SQLite file per test (``SDOFWEB_CLASS_DB``), the teacher key is set (``SDOFWEB_TEACHER_KEY``).
The oracles are the exercise's printed numbers worked by hand and what a student typed.
"""

from __future__ import annotations

import math
import os
import re
from pathlib import Path

import pytest
import sqlalchemy as sa
from streamlit.testing.v1 import AppTest

from sdofweb.app import classroom
from sdofweb.app.classroom import _schema, _sessions
from sdofweb.app.content.exercises import make_exercise

APP = Path(__file__).resolve().parents[2] / "app.py"
PAGE = "pages/classroom.py"
KEY = "a key for the tests"


@pytest.fixture(autouse=True)
def class_database(tmp_path, monkeypatch):
    url = f"sqlite:///{tmp_path / 'classroom.sqlite3'}"
    monkeypatch.setenv(classroom.DATABASE_ENV, url)
    monkeypatch.setenv(classroom.TEACHER_KEY_ENV, KEY)
    return url


def _open(query: dict[str, str] | None = None) -> AppTest:
    at = AppTest.from_file(str(APP), default_timeout=60)
    at.run()
    at.switch_page(PAGE)
    for name, value in (query or {}).items():
        at.query_params[name] = value
    return at.run()


def _button(at: AppTest, label: str):
    return next(button for button in at.button if button.label == label)


def _texts(at: AppTest) -> str:
    return "\n".join(element.value for element in at.markdown)


def _teacher() -> tuple[AppTest, str]:
    at = _open()
    at.text_input(key="teacher_key_typed").input(KEY)
    _button(at, "Sign in as the teacher").click().run()
    _button(at, "Start a class").click().run()
    code = next(metric.value for metric in at.metric if metric.label == "Class code")
    return at, code


def test_a_wrong_key_starts_nothing():
    at = _open()
    at.text_input(key="teacher_key_typed").input("a guess")
    _button(at, "Sign in as the teacher").click().run()
    assert [error.value for error in at.error] == ["That is not this server's teacher key."]
    assert not any(button.label == "Start a class" for button in at.button)
    assert not at.exception


def test_a_student_joins_answers_and_finds_the_try_after_a_reload():
    teacher, code = _teacher()
    assert re.fullmatch(f"[{_sessions.CODE_ALPHABET}]{{6}}", code)
    _button(teacher, "Ask the room").click().run()  # natural frequency, seed 1
    config = make_exercise("natural_frequency", 1).config
    omega = math.sqrt(config.k / config.m)  # by hand from the exercise's m and k

    student = _open({"code": code})
    assert student.text_input(key="join_code").value == code  # the student link fills it in
    student.text_input(key="join_nickname").input("**Ada** :red[x]")
    _button(student, "Join the class").click().run()
    student_id = student.query_params["student"]
    assert re.fullmatch("[0-9a-f]{32}", student_id)
    shown = _texts(student)
    assert "you are \\*\\*Ada\\*\\* \\:red\\[x\\]" in shown  # escaped: shown as typed
    boxes = [box for box in student.text_input if box.key.startswith("class-")]
    boxes[0].input(f"{omega * omega:.5g}")  # k/m: the square root forgotten
    boxes[1].input(f"{2 * math.pi / omega:.5g}")
    _button(student, "Send my answer").click().run()
    assert any("square root forgotten?" in error.value for error in student.error)
    assert "1 try sent; every one is kept." in [c.value for c in student.caption]

    teacher.run()
    metrics = {metric.label: metric.value for metric in teacher.metric}
    assert (metrics["Joined"], metrics["Answered"], metrics["Right"]) == ("1", "1", "0")
    assert "**Usual mistakes:** 1 · square root forgotten" in _texts(teacher)
    assert "Ada" not in _texts(teacher)  # names hidden by default

    again = _open({"student": student_id})  # a reload: a new session, the id in the URL
    boxes = [box for box in again.text_input if box.key.startswith("class-")]
    assert boxes[0].value == f"{omega * omega:.5g}"
    assert "1 try sent; every one is kept." in [c.value for c in again.caption]
    assert not again.exception and not teacher.exception


def test_an_unknown_student_link_asks_to_join_again():
    at = _open({"student": "<script>alert(1)</script>"})
    assert not at.exception
    assert [w.value for w in at.warning][-1].startswith("This student link's class has ended")
    assert "student" not in at.query_params
    assert any(button.label == "Join the class" for button in at.button)


def test_a_wrong_code_is_refused_with_a_message():
    at = _open()
    at.text_input(key="join_code").input("ZZZZZZ")
    _button(at, "Join the class").click().run()
    assert [e.value for e in at.error] == [
        "no open class has this code: check it with your teacher."
    ]


def test_the_command_prints_the_key_the_page_asks_for(class_database, monkeypatch, capsys):
    monkeypatch.delenv(classroom.TEACHER_KEY_ENV)
    assert classroom.main([]) == 0
    printed = capsys.readouterr().out.strip()
    assert printed == classroom.ClassStore(class_database).teacher_key()  # kept in the database
    at = _open()
    at.text_input(key="teacher_key_typed").input(printed)
    _button(at, "Sign in as the teacher").click().run()
    assert any(button.label == "Start a class" for button in at.button)


# ---- sign-in with the institution's account (st.login, configured in the secrets) -----------

#: Streamlit's own ``[auth]`` section for one OpenID Connect provider (never contacted here).
AUTH = {
    "redirect_uri": "http://localhost:8501/oauth2callback",
    "cookie_secret": "a cookie secret for the tests",
    "client_id": "sdofweb",
    "client_secret": "a client secret for the tests",
    "server_metadata_url": "https://id.uni.example/.well-known/openid-configuration",
}
TEACHERS = ["ada@uni.example", "grace@uni.example"]


def _open_as(user: dict[str, object], secrets: dict[str, object] | None = None) -> AppTest:
    """The Class page's teacher part, for a visitor ``user`` (``st.user``) under ``secrets``."""
    at = AppTest.from_file(str(APP), default_timeout=60)
    for name, value in {"auth": AUTH, "teacher_emails": TEACHERS, **(secrets or {})}.items():
        at.secrets[name] = value
    at.user = user
    at.run()
    at.switch_page(PAGE)
    return at.run()


def _labels(at: AppTest) -> list[str]:
    return [button.label for button in at.button]


def test_without_sign_in_configured_only_the_key_recognises_a_teacher():
    at = _open_as({"is_logged_in": True, "email": TEACHERS[0]}, {"auth": {}})
    assert "Start a class" not in _labels(at)
    assert "Sign in with your institution's account" not in _labels(at)
    assert any(button.label == "Sign in as the teacher" for button in at.get("button"))


def test_a_visitor_not_signed_in_is_offered_the_sign_in_and_the_key():
    at = _open_as({"is_logged_in": False})
    assert "Sign in with your institution's account" in _labels(at)
    assert "Start a class" not in _labels(at)
    assert at.text_input(key="teacher_key_typed") is not None


def test_a_signed_in_address_not_listed_starts_nothing():
    at = _open_as({"is_logged_in": True, "email": "mallory@uni.example"})
    assert "Start a class" not in _labels(at)
    assert any("not one of this server's teachers" in w.value for w in at.warning)
    assert "Sign out" in _labels(at)


def test_a_listed_teacher_signed_in_starts_a_class_that_is_theirs_alone():
    ada = _open_as({"is_logged_in": True, "email": "Ada@Uni.example"})  # the provider's case
    _button(ada, "Start a class").click().run()
    code = next(metric.value for metric in ada.metric if metric.label == "Class code")
    again = _open_as({"is_logged_in": True, "email": "ada@uni.example"})  # a reload, signed in
    assert f"Class {code}" in _labels(again)
    grace = _open_as({"is_logged_in": True, "email": "grace@uni.example"})
    assert "Start a class" in _labels(grace)
    assert f"Class {code}" not in _labels(grace)
    keyed = _open()  # the server's key opens its own classes, not a signed-in teacher's
    keyed.text_input(key="teacher_key_typed").input(KEY)
    _button(keyed, "Sign in as the teacher").click().run()
    assert f"Class {code}" not in _labels(keyed)
    _button(again, f"Class {code}").click().run()
    assert next(metric.value for metric in again.metric if metric.label == "Joined") == "0"


# ---- a student's upload on the Identify page ------------------------------------------------

IDENTIFY = "pages/identify.py"


def _decay_csv() -> bytes:
    """A free decay of σ = 0.2 1/s and ωd = 4π rad/s sampled at 100 Hz for 4 s, as text."""
    rows = ["t,x"]
    for index in range(400):
        t = index * 0.01
        rows.append(f"{t:.6g},{0.004 * math.exp(-0.2 * t) * math.cos(4 * math.pi * t):.6g}")
    return ("\n".join(rows) + "\n").encode()


def _identify_text(at: AppTest) -> str:
    """The page's texts as shown: Markdown's backslash escapes resolved."""
    kinds = ("markdown", "caption", "info", "metric")
    texts = "\n".join(str(getattr(e, "value", "")) for kind in kinds for e in getattr(at, kind))
    return re.sub(r"\\(.)", r"\1", texts)


def _zeta_shown(at: AppTest) -> str:
    """The ζ the Identify page prints for the decay (the text of its fit's ζ ± se)."""
    from sdofweb import identify_file
    from sdofweb.app.content import lab as content_lab

    fit = identify_file(_decay_csv()).result.identification.fit
    # by hand: ζ = σ / √(σ² + ωd²) for the record's σ and ωd
    assert fit.zeta == pytest.approx(0.2 / math.hypot(0.2, 4 * math.pi), rel=0.02, abs=0.0)
    return content_lab.value_with_error(fit.zeta, fit.zeta_se)


def test_a_students_upload_is_identified_again_after_a_reload_or_a_restart():
    _, code = _teacher()
    student = _open({"code": code})
    _button(student, "Join the class").click().run()
    student_id = student.query_params["student"]
    student.switch_page(IDENTIFY)
    student.query_params.clear()  # the navigation opens the page without the Class page's query
    student.run()
    assert student.query_params["student"] == student_id  # the Identify page's URL carries it
    student.radio(key="source").set_value("upload").run()
    assert "In class " + code in _identify_text(student)
    student.file_uploader(key="upload").set_value(("decay.csv", _decay_csv(), "text/csv")).run()
    assert not student.exception and not student.error
    zeta = _zeta_shown(student)
    assert zeta in _identify_text(student)

    # A reload, or another app process after a restart: a new session with the page's URL.
    again = AppTest.from_file(str(APP), default_timeout=60)
    again.query_params["student"] = student_id
    again.run()
    again.switch_page(IDENTIFY).run()
    again.radio(key="source").set_value("upload").run()
    assert not again.exception and not again.error
    shown = _identify_text(again)
    assert "Your file decay.csv" in shown and f"kept for class {code}" in shown
    assert zeta in shown  # the kept file, identified again

    _button(again, "Forget this file").click().run()
    assert "Your file decay.csv" not in _identify_text(again)
    assert classroom.ClassStore(os.environ[classroom.DATABASE_ENV]).kept_upload(student_id) is None


def test_a_visitor_outside_a_class_keeps_nothing(class_database):
    at = _open()
    at.switch_page(IDENTIFY).run()
    at.radio(key="source").set_value("upload").run()
    at.file_uploader(key="upload").set_value(("decay.csv", _decay_csv(), "text/csv")).run()
    assert not at.exception and not at.error
    assert "never written to disk" in _identify_text(at)
    assert "student" not in at.query_params
    engine = _schema.make_engine(class_database)
    with engine.connect() as connection:
        assert _schema.uploads.name not in sa.inspect(connection).get_table_names() or (
            connection.execute(sa.select(sa.func.count()).select_from(_schema.uploads)).scalar()
            == 0
        )
    engine.dispose()
