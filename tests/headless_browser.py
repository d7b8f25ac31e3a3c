"""Headless chromium for the page tests (Debian's chromium through chromedriver, driven by
selenium, which downloads nothing): one place for the skip rule, the browser options and
the polling wait, shared by the viewer tests."""

from __future__ import annotations

import shutil
import time

import pytest

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")


def require_browser():
    """selenium's ``webdriver`` module, or skip the calling test module with the reason."""
    webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed")
    if not (CHROMIUM and DRIVER):
        pytest.skip(
            "chromium and chromedriver are not installed (apt: chromium chromium-driver)",
            allow_module_level=True,
        )
    return webdriver


def start_chromium(webdriver):
    """A headless chromium at 1280×900 that keeps the page's console log."""
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in (
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--window-size=1280,900",
        "--disable-dev-shm-usage",
    ):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(DRIVER), options=options)


def wait_for(predicate, polls=200):
    """Poll until ``predicate()`` holds: up to ``polls`` tries 50 ms apart (the browser's
    own clock drives the page; the test reads no clock, it only waits)."""
    for _ in range(polls):
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError("the page did not reach the expected state")
