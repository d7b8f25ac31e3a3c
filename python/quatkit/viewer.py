"""The animated viewer: one self-contained HTML page (no network access; the data and the
drawing code are inlined) that plays a track's motion with each interpolation method.

The page draws the object (a box with body axes) turning, the keyframes as a strip, the
angular speed of every method over time (the current one highlighted, a cursor at the
current time) and the path of the body's z axis on the sphere. A menu switches the method,
a slider scrubs time. Drawing is plain canvas 2D, so the page needs no library.

Examples
--------
>>> import tempfile, pathlib
>>> from quatkit import Rotation
>>> from quatkit.tracks import Track
>>> from quatkit.viewer import write_page
>>> keys = Track("box", [0, 1, 2], Rotation.from_rotvec([[0, 0, 0], [0, 0, 1.5], [1, 0, 1]]))
>>> out = write_page(pathlib.Path(tempfile.mkdtemp()) / "box.html", keys, ["slerp", "squad"])
>>> "quatkit-data" in out.read_text()
True
"""

from __future__ import annotations

import html
import json
import os
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from .io._common import atomic_output
from .tracks import Track, curve, method_names, sample_times

#: Methods shown when none are named.
DEFAULT_METHODS = ("slerp", "catmull-rom", "squad", "min-accel")


def _speed(c, t: np.ndarray) -> np.ndarray:
    return np.linalg.norm(c.angular_velocity(t), axis=-1)


def page_data(track: Track, methods: Sequence[str], fps: float = 60.0, duration: float = 0.0):
    """The JSON the page embeds: keys, and per method dense samples and angular speed."""
    if len(track) < 2:
        raise ValueError(f"track {track.name!r} has one key; the viewer needs at least 2")
    if not methods:
        raise ValueError("name at least one method")
    t0, t1 = float(track.times[0]), float(track.times[-1])
    # ~2400 samples per method keep the page small (the page nlerps between them), but never
    # fewer than two per key interval up to 12 000, so a 2752-frame clip is not aliased.
    span = max(t1 - t0, 1e-9)
    budget = min(max(2400, 2 * (len(track) - 1)), 12_000)
    rate = min(max(fps, 2 * (len(track) - 1) / span), budget / span)
    t = sample_times(t0, t1, rate)
    data = {}
    for name in methods:
        c = curve(track.times, track.rotations, name)
        q = c(t).as_quat()
        # Neighbouring samples in one hemisphere so the page's nlerp takes the short way.
        flip = np.cumsum(np.einsum("ij,ij->i", q[1:], q[:-1]) < 0) % 2
        q[1:][flip == 1] *= -1
        data[name] = {
            "times": np.round(t, 6).tolist(),
            "quats": np.round(q, 6).tolist(),
            "speed": np.round(_speed(c, t), 5).tolist(),
        }
    playback = (t1 - t0) / duration if duration > 0 else 1.0
    return {
        "t0": t0,
        "t1": t1,
        "playback": playback,
        "keys": {"times": track.times.tolist(), "quats": track.rotations.as_quat().tolist()},
        "methods": data,
    }


def page(
    track: Track, methods: Optional[Sequence[str]] = None, title: Optional[str] = None, **kw
) -> str:
    """The HTML text of the viewer for ``track`` (methods default to :data:`DEFAULT_METHODS`;
    ``kw`` as for :func:`page_data`)."""
    methods = list(methods or DEFAULT_METHODS)
    for name in methods:
        if name not in method_names():
            raise ValueError(f"unknown method {name!r}; choose from {', '.join(method_names())}")
    data = json.dumps(page_data(track, methods, **kw), separators=(",", ":"))
    # "</" cannot end the script element early once escaped.
    data = data.replace("</", "<\\/")
    template = (Path(__file__).parent / "viewer_template.html").read_text(encoding="utf-8")
    name = html.escape(title or f"quatkit viewer: {track.name}")
    return template.replace("__TITLE__", name).replace("__DATA__", data)


def write_page(path: str | os.PathLike, track: Track, methods=None, **kw) -> Path:
    """Write the viewer page to ``path`` (atomically) and return the path."""
    text = page(track, methods, **kw)
    with atomic_output(path) as handle:
        handle.write(text)
    return Path(path)
