"""Share with the class: the link (the browser's address, a public address for a loopback one,
the proxy's headers when the browser has not said) and its QR code, decoded by ZXing (the
zxing-cpp decoder, independent of the segno encoder) from the SVG the dialog shows."""

from __future__ import annotations

import base64
import re
from pathlib import Path
from urllib.parse import parse_qsl, urlsplit

import numpy as np
import pytest
import zxingcpp
from streamlit.testing.v1 import AppTest

from sdofweb.app import _sharing as sharing
from sdofweb.app.content.exercises import make_exercise
from sdofweb.app.ui import shell

ROOT = Path(__file__).resolve().parents[2]
APP = str(ROOT / "app.py")
PIXELS_PER_MODULE = 6


def svg_to_image(svg: str) -> np.ndarray:
    """Rasterise segno's SVG (a viewBox, one path of 1-unit strokes drawn with M, m and h)."""
    size = int(re.search(r'viewBox="0 0 (\d+) \d+"', svg).group(1))
    path = re.search(r'<path class="qrline"[^>]* d="([^"]+)"', svg).group(1)
    modules = np.zeros((size, size), dtype=bool)
    x = y = 0.0
    for command, first, second in re.findall(r"([Mmh])(-?[\d.]+)(?: (-?[\d.]+))?", path):
        a, b = float(first), float(second or 0)
        if command == "M":
            x, y = a, b
        elif command == "m":
            x, y = x + a, y + b
        else:
            modules[int(y), int(x) : int(x + a)] = True
            x += a
    light = np.where(modules, 0, 255).astype(np.uint8)
    return np.kron(light, np.ones((PIXELS_PER_MODULE, PIXELS_PER_MODULE), dtype=np.uint8))


def decoded(svg: str) -> list[str]:
    return [result.text for result in zxingcpp.read_barcodes(svg_to_image(svg))]


@pytest.mark.parametrize(
    "link",
    [
        "http://192.168.1.20:8501/exercises?exercise=regime&seed=3",
        "https://sdof.example.org/lab/time_response?damping_mode=c&m=2&k=8&c=1&x0=0.3&v0=0.5"
        "&P0=0&omega=1.5&duration=29.98",
        "http://10.0.0.5:8080/exercises?" + "&".join(f"p{i}=0.123456789" for i in range(25)),
    ],
)
def test_the_qr_code_decodes_to_the_link(link):
    assert decoded(sharing.qr_svg(link)) == [link]


@pytest.mark.parametrize("text", ["", "x" * 5000])
def test_qr_svg_refuses_empty_or_too_long_text(text):
    with pytest.raises(ValueError, match="text"):
        sharing.qr_svg(text)


@pytest.mark.parametrize(
    ("host", "local"),
    [
        ("localhost", True),
        ("127.0.0.1", True),
        ("127.3.2.1", True),
        ("[::1]", True),
        ("0.0.0.0", True),
        (None, True),
        ("app.localhost", True),
        ("192.168.1.20", False),
        ("sdof.example.org", False),
        ("10.0.0.1", False),
    ],
)
def test_is_local_host(host, local):
    assert sharing.is_local_host(host) is local


@pytest.mark.parametrize(
    ("address", "port", "base"),
    [
        ("192.168.1.20", 8501, "http://192.168.1.20:8501"),
        ("sdof.example.org", 80, "http://sdof.example.org"),
        ("https://sdof.example.org/lab/", 443, "https://sdof.example.org/lab"),
        ("192.168.1.20:8080", 8501, "http://192.168.1.20:8080"),
    ],
)
def test_public_base(address, port, base):
    assert sharing.public_base(address, port) == base


def test_behind_nginx_the_forwarded_headers_give_the_public_address():
    headers = {"Host": "10.1.2.3:8080", "X-Forwarded-Proto": "https, http", "Cookie": "x=1"}
    assert sharing.page_url_from_headers(headers, "exercises") == "https://10.1.2.3:8080/exercises"
    headers["X-Forwarded-Host"] = "sdof.example.org"
    headers["X-Forwarded-Prefix"] = "/lab/"
    assert sharing.page_url_from_headers(headers, "") == "https://sdof.example.org/lab"
    assert sharing.page_url_from_headers({}, "exercises") is None


def test_a_loopback_link_takes_the_public_address_and_keeps_page_and_query():
    query = {"m": "3", "exercise": "regime", "seed": "3"}
    link = sharing.shared_link(
        "http://127.0.0.1:8501/exercises?old=1", query, public_address="http://192.168.1.20:8501"
    )
    parts = urlsplit(link.url)
    assert (parts.scheme, parts.netloc, parts.path) == ("http", "192.168.1.20:8501", "/exercises")
    assert dict(parse_qsl(parts.query)) == query and not link.local_only
    kept = sharing.shared_link("https://sdof.example.org/x", {}, public_address="http://a:1")
    assert kept.url == "https://sdof.example.org/x" and not kept.local_only  # not loopback
    alone = sharing.shared_link("http://localhost:8501/", {"m": "3"})
    assert alone.url == "http://localhost:8501/?m=3" and alone.local_only


def _dialog_link_and_code(at: AppTest) -> tuple[str, str]:
    at.button(key="share").click().run()
    assert not at.exception
    [code] = [element.value for element in at.get("code")]
    [image] = at.get("image")
    url = image.proto.imgs[0].url
    assert url.startswith("data:image/svg+xml;base64,")
    return code, base64.b64decode(url.partition(",")[2]).decode()


def test_the_share_dialog_shows_the_exercise_link_and_a_code_that_decodes_to_it():
    exercise = make_exercise("steady_state", 12)
    at = AppTest.from_file(APP, default_timeout=60)
    at.query_params.update({"exercise": "steady_state", "seed": "12", "m": "3"})
    at.run()
    at.switch_page("pages/exercises.py").run()
    link, svg = _dialog_link_and_code(at)
    assert decoded(svg) == [link]
    parts = urlsplit(link)
    assert parts.path == "/exercises"
    query = dict(parse_qsl(parts.query))
    assert (query["exercise"], query["seed"], query["m"]) == ("steady_state", "12", "3")
    assert exercise.question in [element.value for element in at.markdown]  # the page stays
    # AppTest has no browser address, so the link names no host and the dialog says it is local
    assert any("cannot open it" in w.value for w in at.warning)


@pytest.mark.parametrize("entry", shell.PAGES, ids=lambda entry: entry.url_path)
def test_every_page_has_the_share_control(entry):
    at = AppTest.from_file(APP, default_timeout=60).run()
    at.switch_page(entry.path).run()
    assert not at.exception
    assert [button.label for button in at.button if button.key == "share"] == [
        "Share with the class"
    ]
