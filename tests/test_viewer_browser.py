"""The viewer page in a real headless browser (Debian's chromium through chromedriver):
it loads with no console errors, the animation advances, switching the method changes the
drawn frames, scrubbing moves time; a screenshot is saved to tests/artifacts/.

Skipped, with the reason shown, where chromium, chromedriver or selenium is missing
(``make test`` installs them where it can)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from quatkit.demo import demo_track
from quatkit.viewer import write_page

from headless_browser import require_browser, start_chromium, wait_for

ARTIFACTS = Path(__file__).parent / "artifacts"
webdriver = require_browser()


@pytest.fixture(scope="module")
def browser():
    driver = start_chromium(webdriver)
    yield driver
    driver.quit()


def _wait(predicate, polls=200):
    return wait_for(predicate, polls)


def _pixels(driver, canvas):
    """The canvas as a PNG data URL (what is drawn on it, byte for byte)."""
    return driver.execute_script(
        "return document.getElementById(arguments[0]).toDataURL();", canvas
    )


def test_viewer_plays_switches_methods_and_scrubs(browser, tmp_path):
    page = write_page(tmp_path / "viewer.html", demo_track(), ["slerp", "squad", "min-accel"])
    browser.get(page.resolve().as_uri())
    state = _wait(
        lambda: browser.execute_script(
            "return window.quatkitViewer && window.quatkitViewer.ready && window.quatkitViewer"
        )
    )
    t0, frames0 = state["time"], state["framesDrawn"]
    later = _wait(
        lambda: (
            (s := browser.execute_script("return window.quatkitViewer"))["framesDrawn"]
            > frames0 + 10
            and s
        )
    )
    assert later["time"] > t0  # the animation advances

    # pause, scrub to a time between keys, compare the drawn frames of two methods
    browser.find_element("id", "play").click()
    browser.execute_script(
        "const s = document.getElementById('time'); s.value = '190';"
        "s.dispatchEvent(new Event('input'));"
    )
    state = browser.execute_script("return window.quatkitViewer")
    assert state["playing"] is False and abs(state["time"] - 0.19 * 9.0) < 1e-9
    slerp_q, slerp_px = state["quat"], _pixels(browser, "scene")
    from selenium.webdriver.support.ui import Select

    Select(browser.find_element("id", "method")).select_by_value("squad")
    state = browser.execute_script("return window.quatkitViewer")
    assert state["method"] == "squad"
    squad_px = _pixels(browser, "scene")
    assert np.linalg.norm(np.subtract(state["quat"], slerp_q)) > 1e-3
    assert slerp_px != squad_px and len(squad_px) > 5000

    # the page's quaternion agrees with quatkit's own squad at that time
    from quatkit.tracks import curve

    track = demo_track()
    ref = curve(track.times, track.rotations, "squad")(state["time"]).as_quat()
    assert abs(abs(float(np.dot(ref, state["quat"]))) - 1) < 1e-5

    errors = [e for e in browser.get_log("browser") if e["level"] in ("SEVERE", "WARNING")]
    assert errors == []
    ARTIFACTS.mkdir(exist_ok=True)
    shot = ARTIFACTS / "viewer.png"
    assert browser.save_screenshot(str(shot)) and shot.stat().st_size > 10_000


def test_viewer_moves_the_frame_of_a_rigid_track(browser, tmp_path):
    """A track with translations: the box travels its path. With sclerp a quarter turn
    about z through the origin carries the box from (2, 0, 0) round the circle of radius 2
    (the closed form), and the drawn box sits elsewhere than at the start."""
    from quatkit import Rotation
    from quatkit.tracks import Track

    r = Rotation.from_euler("z", [[0], [90], [180]], degrees=True)
    track = Track("door", [0, 1, 2], r, translations=[[2, 0, 0], [0, 2, 0], [-2, 0, 0]])
    page = write_page(tmp_path / "rigid.html", track, ["sclerp", "slerp"])
    browser.get(page.resolve().as_uri())
    _wait(lambda: browser.execute_script("return window.quatkitViewer.ready"))
    browser.find_element("id", "play").click()
    start = browser.execute_script("return window.quatkitSeek(0.0)")
    p0, s0 = start["position"], start["screen"]
    state = browser.execute_script("return window.quatkitSeek(0.5)")
    a = np.pi / 4
    np.testing.assert_allclose(state["position"], [2 * np.cos(a), 2 * np.sin(a), 0], atol=1e-4)
    assert np.linalg.norm(np.subtract(state["screen"], s0)) > 20  # the box moved on screen
    np.testing.assert_allclose(p0, [2, 0, 0], atol=1e-6)
    from selenium.webdriver.support.ui import Select

    Select(browser.find_element("id", "method")).select_by_value("slerp")
    state = browser.execute_script("return window.quatkitSeek(0.5)")
    np.testing.assert_allclose(state["position"], [1, 1, 0], atol=1e-4)  # a straight line
    errors = [e for e in browser.get_log("browser") if e["level"] in ("SEVERE", "WARNING")]
    assert errors == []
    ARTIFACTS.mkdir(exist_ok=True)
    assert browser.save_screenshot(str(ARTIFACTS / "viewer_rigid.png"))
