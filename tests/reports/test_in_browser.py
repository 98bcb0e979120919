"""The HTML report in a real headless Chromium: it renders, says nothing on the console, and
is not blank (Debian's chromium, installed by scripts/system-packages.sh)."""

from __future__ import annotations

import shutil

import pytest

from reports import render_html

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
FLAGS = [  # as on the workplace's machines: no sandbox as root, no background networking
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield browser
        browser.close()


def test_report_renders_without_console_errors_and_is_not_blank(browser, tmp_path, optimization):
    path = tmp_path / "report.html"
    path.write_text(render_html(optimization))
    page = browser.new_page(viewport={"width": 1200, "height": 900})
    messages, failures = [], []
    page.on("console", lambda message: messages.append(f"{message.type}: {message.text}"))
    page.on("pageerror", lambda error: messages.append(f"pageerror: {error}"))
    page.on("requestfailed", lambda request: failures.append(request.url))
    page.goto(path.as_uri(), wait_until="load")
    requested = page.evaluate("performance.getEntriesByType('resource').map(entry => entry.name)")
    assert messages == [] and failures == [] and requested == []  # no console, no fetch
    figures = page.locator("figure svg")
    assert figures.count() >= 8
    box = figures.first.bounding_box()
    assert box is not None and box["width"] > 300 and box["height"] > 200  # laid out
    shot = tmp_path / "report.png"
    page.screenshot(path=str(shot), full_page=True)
    from PIL import Image

    with Image.open(shot) as image:
        gray = image.convert("L")
        low, high = gray.getextrema()
        dark = sum(gray.histogram()[:128]) / (gray.width * gray.height)
    assert high - low > 200 and dark > 0.002  # ink on the page, not a blank sheet
    page.close()
