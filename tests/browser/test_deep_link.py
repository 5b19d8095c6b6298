"""A link into a page, as the first request a new server process gets: the page with its sidebar,
and no "Page not found" dialog (Streamlit's pages-folder mode runs that request; see
:mod:`sdofweb.app.ui.shell`)."""

from __future__ import annotations

from urllib.parse import urlsplit

import pytest
from playwright.sync_api import expect


@pytest.mark.parametrize(
    ("path", "title"),
    [
        ("frequency_response?m=3", "Frequency response"),
        ("exercises", "Exercises"),
        ("time_response?m=3", "Time response"),  # the root's page, by its own name
    ],
)
def test_a_deep_link_to_a_fresh_server_opens_its_page_with_the_sidebar(
    browser, fresh_app_url, watch_errors, path, title
):
    context = browser.new_context(viewport={"width": 1280, "height": 720})
    page = context.new_page()
    errors = watch_errors(page)
    page.goto(f"{fresh_app_url}/{path}")
    expect(page.locator("[data-testid=stMain] h1").first).to_contain_text(title, timeout=30_000)
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=30_000
    )
    page.wait_for_timeout(500)  # a dialog sent with the first script run has arrived by now
    assert page.get_by_text("Page not found").count() == 0
    assert page.get_by_role("dialog").count() == 0
    mass = page.get_by_role("slider", name="Mass m (kg)")
    expect(mass).to_have_count(1)
    if "m=3" in path:
        expect(mass).to_have_attribute("aria-valuetext", "3")
    stem = path.partition("?")[0]
    assert urlsplit(page.url).path.strip("/") in (stem, "" if stem == "time_response" else stem)
    assert not errors, errors
    context.close()


def test_the_first_click_on_a_deep_linked_page_of_a_fresh_server_takes(
    browser, fresh_app_url, watch_errors
):
    """The widgets drawn for a fresh process's first request are the ones the next run finds: a
    choice made right away sticks, and so does a sidebar value."""
    context = browser.new_context(viewport={"width": 1280, "height": 720})
    page = context.new_page()
    errors = watch_errors(page)
    page.goto(f"{fresh_app_url}/identify?m=3")
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=30_000
    )
    page.get_by_text("Upload a file", exact=True).click()
    expect(page.get_by_test_id("stFileUploader")).to_have_count(1, timeout=20_000)
    expect(page.get_by_role("slider", name="Mass m (kg)")).to_have_attribute("aria-valuetext", "3")
    assert not errors, errors
    context.close()
