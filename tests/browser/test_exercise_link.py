"""A teacher's link to an exercise: a fresh browser opens the same exercise with the same system,
and the share dialog's QR code, read from a screenshot by ZXing, is that link."""

from __future__ import annotations

import io
from urllib.parse import parse_qsl, urlsplit

import zxingcpp
from PIL import Image
from playwright.sync_api import expect

from sdofweb.app.content.exercises import make_exercise

TIMEOUT_MS = 30_000


def _open(context, url: str):
    page = context.new_page()
    page.goto(url)
    expect(page.locator("[data-testid=stMain] h1").first).to_contain_text(
        "Exercises", timeout=TIMEOUT_MS
    )
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=TIMEOUT_MS
    )
    return page


def _query(url: str) -> dict[str, str]:
    return dict(parse_qsl(urlsplit(url).query))


def test_a_seeded_link_opens_the_same_system_in_a_fresh_browser(
    browser, app_url, watch_errors, artifacts_dir
):
    exercise = make_exercise("damped_vibration", 17)
    first = browser.new_context(viewport={"width": 1280, "height": 720})
    page = _open(first, f"{app_url}/exercises?exercise=damped_vibration&seed=17")
    errors = watch_errors(page)
    main = page.get_by_test_id("stMain")
    expect(main).to_contain_text(exercise.question, timeout=TIMEOUT_MS)
    expect(page.get_by_role("spinbutton", name="Seed (your own system)")).to_have_value("17")
    page.wait_for_function(
        "() => location.search.includes('m=') && location.search.includes('seed=17')",
        polling=10,
        timeout=TIMEOUT_MS,
    )
    shown = page.url
    assert _query(shown)["exercise"] == "damped_vibration"

    page.get_by_role("button", name="Share with the class").click()
    dialog = page.get_by_role("dialog")
    expect(dialog).to_be_visible(timeout=TIMEOUT_MS)
    link = dialog.get_by_test_id("stCode").locator("code").inner_text().strip()
    parts, browser_parts = urlsplit(link), urlsplit(shown)
    assert (parts.netloc, parts.path) == (browser_parts.netloc, browser_parts.path)
    assert _query(link) == _query(shown)  # the link is what the address bar shows
    picture = dialog.get_by_role("img").first
    expect(picture).to_be_visible(timeout=TIMEOUT_MS)
    page.screenshot(path=artifacts_dir / "share-dialog.png")
    screenshot = Image.open(io.BytesIO(picture.screenshot()))
    assert [result.text for result in zxingcpp.read_barcodes(screenshot)] == [link]
    assert not errors, errors
    first.close()

    second = browser.new_context(viewport={"width": 390, "height": 844}, is_mobile=True)
    phone = _open(second, link)  # the phone that scanned the code
    expect(phone.get_by_test_id("stMain")).to_contain_text(exercise.question, timeout=TIMEOUT_MS)
    second.close()
