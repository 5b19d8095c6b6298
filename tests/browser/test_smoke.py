"""The app loads in headless Chromium with no JavaScript error."""

from playwright.sync_api import expect


def test_app_loads_without_javascript_errors(page, app_url, console_errors, artifacts_dir):
    page.goto(app_url)
    expect(page.get_by_test_id("stApp")).to_be_visible(timeout=20_000)
    expect(page.locator("h1").first).to_be_visible(timeout=20_000)
    page.screenshot(path=artifacts_dir / "smoke.png")
    assert console_errors == []
