"""The figures: PNG files of the expected size with non-blank content (many distinct
colours, ink spread over the canvas), for every figure quatkit.plot makes."""

from __future__ import annotations

import numpy as np
import pytest

from quatkit import Rotation, plot
from quatkit.demo import SPLINE_KEY_ROTVECS, SPLINE_KEY_TIMES
from quatkit.tracks import curve

mpimg = pytest.importorskip("matplotlib.image")


@pytest.fixture(scope="module")
def curves():
    keys = Rotation.from_rotvec(SPLINE_KEY_ROTVECS)
    return keys, {m: curve(SPLINE_KEY_TIMES, keys, m) for m in ("slerp", "squad", "min-accel")}


def _check_png(path, width, height):
    img = mpimg.imread(path)
    assert img.shape[:2] == (height, width)
    rgb = img[..., :3]
    ink = np.any(rgb < 0.9, axis=-1)  # not white
    assert 0.02 < ink.mean() < 0.8, ink.mean()
    rows, cols = np.flatnonzero(ink.any(axis=1)), np.flatnonzero(ink.any(axis=0))
    assert np.ptp(rows) > 0.6 * height and np.ptp(cols) > 0.6 * width
    colours = np.unique((rgb[ink] * 15).round().astype(int), axis=0)
    assert len(colours) > 20


def test_track_figure(tmp_path, curves):
    keys, cs = curves
    out = plot.track_figure(cs, keys, SPLINE_KEY_TIMES, str(tmp_path / "t.png"), title="t")
    _check_png(out, 1400, 900)


def test_sphere_path_figure(tmp_path, curves):
    keys, cs = curves
    _check_png(plot.sphere_path_figure(cs, keys, str(tmp_path / "s.png")), 704, 660)


def test_euler_figure(tmp_path, curves):
    _, cs = curves
    _check_png(plot.euler_figure(cs, str(tmp_path / "e.png"), sequence="XYZ"), 990, 528)


def test_angular_speed_figure(tmp_path, curves):
    _, cs = curves
    _check_png(plot.angular_speed_figure(cs, SPLINE_KEY_TIMES, str(tmp_path / "a.png")), 990, 528)


def test_squares_figure(tmp_path):
    from quatkit.demo import shear_keys
    from quatkit.matrix import AffineInterpolator, interpolate_direct

    t = np.linspace(0, 1, 21)
    keys = shear_keys()
    methods = {
        "direct": interpolate_direct([0, 1], keys, t),
        "decomposed": AffineInterpolator([0, 1], keys)(t),
    }
    _check_png(plot.squares_figure(methods, t, str(tmp_path / "q.png")), 1100, 520)
