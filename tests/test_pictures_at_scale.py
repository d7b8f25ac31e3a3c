"""Pictures of long real files (issue 12, item 11): with thousands of keys the key marks must
not fill the angular-speed panel, a constant speed must not sit on the top border, the
sphere's key dots must not hide the path, and the viewer's y label must not overlap its
tick labels. The 2752-frame CMU file (tests/data/bvh) is the long real case."""

from __future__ import annotations

import lzma
import shutil
import time
from pathlib import Path

import numpy as np
import pytest

from quatkit import Rotation
from quatkit.io import bvh
from quatkit.tracks import Track, curve

plt = pytest.importorskip("matplotlib.pyplot")
from quatkit import plot as qplot  # noqa: E402

DATA = Path(__file__).parent / "data" / "bvh"


@pytest.fixture(scope="module")
def long_track() -> Track:
    with lzma.open(DATA / "cmu_01_01.bvh.xz", "rt") as f:
        clip = bvh.loads(f.read(), "cmu_01_01.bvh")
    return next(t for t in clip.tracks(progress_bar=False) if t.name == "LeftUpLeg")


def _constant_track(speed=2.51, n=5) -> Track:
    t = np.arange(n, dtype=float)
    return Track("spin", t, Rotation.from_rotvec(np.outer(t * speed, [0, 0, 1])))


def _vertical_lines(ax) -> int:
    return sum(1 for ln in ax.lines if np.ptp(ln.get_xdata()) == 0 and len(ln.get_xdata()) == 2)


def test_speed_panel_with_thousands_of_keys_draws_ticks_not_lines(long_track):
    assert len(long_track) == 2752
    fig, ax = plt.subplots()
    t = np.linspace(long_track.times[0], long_track.times[-1], 4000)
    curves = {"slerp": curve(long_track.times, long_track.rotations, "slerp")}
    qplot._speed_panel(ax, curves, long_track.times, t)
    assert _vertical_lines(ax) == 0
    ticks = [ln for ln in ax.lines if ln.get_marker() == "|"]
    assert len(ticks) == 1 and len(ticks[0].get_xdata()) <= qplot.KEY_TICKS_MAX
    assert "2752 in all" in ax.get_title(loc="left")
    plt.close(fig)


def test_speed_panel_with_few_keys_keeps_full_lines():
    track = _constant_track()
    fig, ax = plt.subplots()
    curves = {"slerp": curve(track.times, track.rotations, "slerp")}
    qplot._speed_panel(ax, curves, track.times, np.linspace(0, 4, 100))
    assert _vertical_lines(ax) == len(track)
    plt.close(fig)


def test_constant_speed_has_headroom():
    """2.51 rad/s everywhere (closed form: the rotation vector grows at 2.51 per unit time):
    the curve must be below the top of the axes, not on it."""
    track = _constant_track(2.51)
    fig, ax = plt.subplots()
    c = curve(track.times, track.rotations, "slerp")
    t = np.linspace(0, 4, 200)
    speed = np.linalg.norm(c.angular_velocity(t), axis=-1)
    np.testing.assert_allclose(speed, 2.51, rtol=1e-9)
    qplot._speed_panel(ax, {"slerp": c}, track.times, t)
    bottom, top = ax.get_ylim()
    assert bottom == 0 and top >= 2.51 * 1.05
    plt.close(fig)


def test_plot_samples_keep_up_with_dense_keys(long_track):
    assert qplot._samples(long_track.times, 1200) >= 4 * (len(long_track) - 1)
    assert qplot._samples(np.arange(5.0), 1200) == 1200


def test_sphere_key_dots_shrink_with_many_keys(long_track):
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    curves = {"slerp": curve(long_track.times, long_track.rotations, "slerp")}
    t = np.linspace(long_track.times[0], long_track.times[-1], 600)
    qplot._sphere_panel(ax, curves, long_track.rotations, t, np.array([0.0, 0, 1]))
    sizes = ax.collections[-1].get_sizes()
    assert sizes.max() <= 2
    plt.close(fig)


def test_track_figure_of_the_long_file(tmp_path, long_track):
    curves = {m: curve(long_track.times, long_track.rotations, m) for m in ("slerp", "squad")}
    out = qplot.track_figure(
        curves, long_track.rotations, long_track.times, str(tmp_path / "long.png")
    )
    assert Path(out).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# --- the viewer in a browser (skipped without chromium) ---

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")


@pytest.fixture(scope="module")
def browser():
    webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed")
    if not (CHROMIUM and DRIVER):
        pytest.skip("chromium and chromedriver are not installed (apt: chromium chromium-driver)")
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1300,900"):
        options.add_argument(arg)
    driver = webdriver.Chrome(service=Service(DRIVER), options=options)
    yield driver
    driver.quit()


#: Ink runs (columns with any drawn pixel) of the speed canvas left of the plot area.
_INK_COLUMNS = """
const c = document.getElementById("speed"), g = c.getContext("2d");
const img = g.getImageData(0, 0, 90, c.height).data, cols = [];
for (let x = 0; x < 90; x++) {
  let ink = false;
  for (let y = 0; y < c.height - 20 && !ink; y++) ink = img[4 * (y * 90 + x) + 3] > 0;
  cols.push(ink);
}
return cols;
"""


def _runs(cols):
    runs, start = [], None
    for x, ink in enumerate([*cols, False]):
        if ink and start is None:
            start = x
        elif not ink and start is not None:
            runs.append((start, x))
            start = None
    return runs


@pytest.mark.parametrize("speed", [2.51, 25.1, 2510.0])
def test_viewer_label_clear_of_tick_labels(browser, tmp_path, speed):
    from quatkit.viewer import write_page

    track = _constant_track(speed / 100) if speed > 1000 else _constant_track(speed)
    if speed > 1000:  # a fast spin: speeds in the thousands, wide tick labels
        track = Track("fast", track.times / 1000, track.rotations)
    page = write_page(tmp_path / "v.html", track, ["slerp"])
    browser.get(page.resolve().as_uri())
    for _ in range(200):
        if browser.execute_script("return document.getElementById('readout').textContent"):
            break
        time.sleep(0.05)
    runs = _runs(browser.execute_script(_INK_COLUMNS))
    # first the rotated axis label (11 px type), then a gap, then the tick labels
    assert len(runs) >= 2, runs
    label, ticks = runs[0], runs[1]
    assert label[1] - label[0] <= 14, runs
    assert ticks[0] - label[1] >= 2, runs


def test_viewer_of_the_long_file_shows_a_few_key_boxes(browser, tmp_path, long_track):
    from quatkit.viewer import write_page

    page = write_page(tmp_path / "long.html", long_track, ["slerp"])
    browser.get(page.resolve().as_uri())
    note = ""
    for _ in range(200):
        note = browser.execute_script("return document.getElementById('keynote').textContent")
        if note:
            break
        time.sleep(0.05)
    assert note == "12 of 2752 keys shown, evenly spaced"


def test_viewer_samples_keep_up_with_dense_keys(long_track):
    from quatkit.viewer import page_data

    data = page_data(long_track, ["slerp"])
    assert len(data["methods"]["slerp"]["times"]) >= 2 * (len(long_track) - 1)
    few = page_data(_constant_track(), ["slerp"])
    assert len(few["methods"]["slerp"]["times"]) == 241  # 4 s at 60 fps, both ends
