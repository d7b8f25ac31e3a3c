"""The animated viewer: one self-contained HTML page (no network access; the data and the
drawing code are inlined) that plays a track's motion with each interpolation method.

For one track the page draws the object (a box with body axes) turning — and, for a track
with translations (a rigid track), moving along its path, which is traced with the keys'
positions as dots — the keyframes as a strip, the angular speed of every method over time
(the current one highlighted, a cursor at the current time) and the path of the body's z
axis on the sphere. For a
:class:`~quatkit.tracks.Skeleton` it draws the figure instead (bones, joints, a ground
grid, a camera framing the whole motion that the mouse orbits), computing forward
kinematics in the page from the joints' local poses, and the panels show the selected
joint's rotation. A menu switches the method, a slider scrubs time. Drawing is plain
canvas 2D, so the page needs no library.

Skeleton data stays compact: each joint's local rotation at the key times as float32
quaternions (the ``slerp`` curve, which the page slerps between keys exactly as
:meth:`Skeleton.joint_positions` does), and for every other method only its difference
from slerp at the midpoints (at the keys too where the method leaves them), as rotation
vectors quantized to int16 per joint; translations and scales as float32. The 2752-frame,
31-joint CMU walk with four methods is a 3.9 MB page.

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

import base64
import html
import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any, Optional, Sequence

import numpy as np

from .io import atomic_output
from .rotation import Rotation
from .skeleton import Skeleton
from .tracks import (
    Track,
    curve,
    evaluate,
    is_pose_method,
    method_names,
    pose_curve,
    sample_times,
)

if TYPE_CHECKING:
    from .interpolate import Spline

#: Methods shown when none are named.
DEFAULT_METHODS = ("slerp", "catmull-rom", "squad", "min-accel")


def _speed(c: Spline, t: np.ndarray) -> np.ndarray:
    # numpy's stubs type norm with ``axis`` as Any: one float speed per time here.
    speed: np.ndarray = np.linalg.norm(c.angular_velocity(t), axis=-1)
    return speed


def page_data(
    track: Track, methods: Sequence[str], fps: float = 60.0, duration: float = 0.0
) -> dict[str, Any]:
    """The JSON the page embeds: keys, and per method dense samples and angular speed.

    Parameters
    ----------
    track : Track
        The keys.
    methods : sequence of str
        Methods to sample.
    fps : float, optional
        Samples per unit time. Default 60.
    duration : float, optional
        Playback length in seconds (0: the track's own).

    Returns
    -------
    dict
        JSON-ready data.

    Examples
    --------
    >>> from quatkit import Rotation
    >>> from quatkit.tracks import Track
    >>> keys = Track("box", [0, 1, 2], Rotation.from_rotvec([[0, 0, 0], [0, 0, 1.5], [1, 0, 1]]))
    >>> from quatkit.viewer import page_data
    >>> data = page_data(keys, ["slerp", "squad"], fps=10)
    >>> sorted(data["methods"])
    ['slerp', 'squad']
    """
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
    moving = track.translations is not None
    for name in methods:
        if is_pose_method(name):
            # the pose curve: rotation and position together; |ω| of the body twist
            c = pose_curve(track.times, track.rotations, track.translations, name)
            tf = c(t)
            q = tf.rotation.as_quat()
            pos: np.ndarray | None = np.array(tf.translation)
            speed = np.linalg.norm(c.velocity(t)[:, :3], axis=-1)
        else:
            spline = curve(track.times, track.rotations, name)
            q, speed = spline(t).as_quat(), _speed(spline, t)
            pos = evaluate(track, t, name).translations if moving else None
        # Neighbouring samples in one hemisphere so the page's nlerp takes the short way.
        flip = np.cumsum(np.einsum("ij,ij->i", q[1:], q[:-1]) < 0) % 2
        q[1:][flip == 1] *= -1
        data[name] = {
            "times": np.round(t, 6).tolist(),
            "quats": np.round(q, 6).tolist(),
            "speed": np.round(speed, 5).tolist(),
        }
        if moving:
            assert pos is not None
            data[name]["positions"] = np.round(pos, 6).tolist()
    playback = (t1 - t0) / duration if duration > 0 else 1.0
    keys = {"times": track.times.tolist(), "quats": track.rotations.as_quat().tolist()}
    if moving:
        # a rigid track: the page moves the box along its path, drawn round the centre of
        # the keys and scaled by their extent (``radius``, at least 1e-9)
        assert track.translations is not None  # moving: the track has translations
        keys["positions"] = track.translations.tolist()
        every = np.concatenate([track.translations] + [d["positions"] for d in data.values()])
        centre = (every.min(axis=0) + every.max(axis=0)) / 2
        keys["centre"] = centre.tolist()
        keys["radius"] = max(float(np.linalg.norm(every - centre, axis=1).max()), 1e-9)
    return {"t0": t0, "t1": t1, "playback": playback, "keys": keys, "methods": data}


#: Most key times a skeleton page stores; beyond it the poses are sampled evenly.
MAX_SKELETON_KEYS = 8000


def _b64(array: np.ndarray, dtype: str) -> str:
    return base64.b64encode(np.ascontiguousarray(array, dtype=dtype).tobytes()).decode("ascii")


def _continuous(q: np.ndarray) -> np.ndarray:
    """Quaternions (frames, joints, 4) with each joint's neighbours in one hemisphere."""
    dots = np.einsum("nji,nji->nj", q[1:], q[:-1])
    flip = np.cumsum(dots < 0, axis=0) % 2
    out = q.copy()
    out[1:][flip == 1] *= -1
    return out


def skeleton_page_data(
    skeleton: Skeleton,
    methods: Sequence[str],
    joint: Optional[str] = None,
    duration: float = 0.0,
    **_ignored: object,
) -> dict[str, Any]:
    """The JSON a skeleton page embeds (see the module docstring for the layout): the
    hierarchy, rest poses, the slerp local poses at the key times, each other method's
    quantized difference from slerp, the box the motion spans and the selected joint.

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton.
    methods : sequence of str
        Methods of the menu.
    joint : str, optional
        The joint whose panels show first (default: the root).
    duration : float, optional
        Playback length in seconds (0: the motion's own).
    **_ignored
        Options of :func:`page_data` that a skeleton page has no use for.

    Returns
    -------
    dict
        JSON-ready data.

    Examples
    --------
    >>> from quatkit.skeleton import Keys, Skeleton
    >>> from quatkit.viewer import skeleton_page_data
    >>> arm = Skeleton(["a", "b"], [-1, 0], rest_translations=[[0, 1, 0], [0, 1, 0]],
    ...                translations=[Keys([0, 1], [[0, 1, 0], [2, 1, 0]]), None])
    >>> data = skeleton_page_data(arm, ["slerp"])
    >>> data["t0"], data["t1"], sorted(data["methods"])
    (0.0, 1.0, ['slerp'])

    """
    if not methods:
        raise ValueError("name at least one method")
    for name in methods:
        skeleton._check_method(name)
    grid = skeleton.key_times
    if len(grid) < 2:
        raise ValueError(f"{skeleton.name}: one key time; the viewer needs at least 2")
    exact = len(grid) <= MAX_SKELETON_KEYS
    if not exact:
        grid = np.linspace(grid[0], grid[-1], MAX_SKELETON_KEYS)
    mids = (grid[1:] + grid[:-1]) / 2
    both = np.empty(2 * len(grid) - 1)
    both[0::2], both[1::2] = grid, mids
    rot_j = [j for j, k in enumerate(skeleton.rotations) if k is not None]
    tr_j = [j for j, k in enumerate(skeleton.translations) if k is not None]
    sc_j = [j for j, k in enumerate(skeleton.scales) if k is not None]

    def local(t: np.ndarray, method: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        lin, trans, q = skeleton._local(t, method)
        scale = (
            np.stack(
                [
                    skeleton._vector(skeleton.scales, skeleton.rest_scales, j, t, method)
                    for j in sc_j
                ],
                axis=1,
            )
            if sc_j
            else np.zeros((len(t), 0, 3))
        )
        return q[:, rot_j], trans[:, tr_j], scale

    base_q, base_t, base_s = local(grid, "slerp")
    base_q = _continuous(base_q)
    tips, tip_offsets = _tips(skeleton)
    lin, p = skeleton._world(grid, "slerp")
    tip_pos = np.einsum("nkij,kj->nki", lin[:, tips], tip_offsets) + p[:, tips]
    # The box the camera frames: what is drawn (bones, end sites, tips), not every scene
    # node (a glTF camera or light node far away would shrink the figure to a dot).
    drawn = sorted({j for bone in skeleton.bones for j in bone} | set(tips)) or [0]
    drawn = sorted(set(drawn) | set(skeleton.end_site_parents.tolist()))
    positions = np.concatenate([p[:, drawn], skeleton.end_site_positions(grid), tip_pos], axis=1)
    low, high = positions.min(axis=(0, 1)), positions.max(axis=(0, 1))
    size = float(np.linalg.norm(high - low)) or 1.0
    per_method: dict[str, Any] = {}
    for name in methods:
        if name == "slerp":
            per_method[name] = {}
            continue
        q, t, s = local(both, name)
        ref_q = np.empty_like(q)
        ref_q[0::2] = base_q
        half = (
            base_q[:-1]
            + np.where(np.einsum("nji,nji->nj", base_q[:-1], base_q[1:])[..., None] < 0, -1, 1)
            * base_q[1:]
        )
        ref_q[1::2] = half / np.linalg.norm(half, axis=-1, keepdims=True)
        # q = exp(delta) * slerp: the rotation kernels, not a second quaternion algebra here
        delta = (Rotation.from_quat(q) * Rotation.from_quat(ref_q).inv()).as_rotvec()
        ref_t = np.empty_like(t)
        ref_t[0::2], ref_t[1::2] = base_t, (base_t[:-1] + base_t[1:]) / 2
        ref_s = np.empty_like(s)
        ref_s[0::2], ref_s[1::2] = base_s, (base_s[:-1] + base_s[1:]) / 2
        at_keys = bool(
            (delta[0::2].size and np.abs(delta[0::2]).max() > 1e-9)
            or (t.size and np.abs(t[0::2] - ref_t[0::2]).max() > 1e-9 * size)
            or (s.size and np.abs(s[0::2] - ref_s[0::2]).max() > 1e-9)
        )
        keep = slice(None) if at_keys else slice(1, None, 2)
        delta, t, s = delta[keep], t[keep], s[keep]
        # one int16 step per joint: its largest difference / 32767 (1e-9 rad for a 120 fps
        # walk); a joint where the method equals slerp costs zeros
        scale = np.abs(delta).max(axis=(0, 2)) if delta.size else np.zeros(len(rot_j))
        step = np.where(scale > 0, scale / 32767, 1.0)
        quant = np.round(delta / step[None, :, None]).astype("<i2")
        per_method[name] = {
            "atKeys": at_keys,
            "rot": _b64(quant, "<i2"),
            "rotStep": step.tolist(),
            "trans": _b64(t, "<f4"),
            "scale": _b64(s, "<f4"),
        }
    names = skeleton.joint_names
    selected = 0
    if rot_j:  # the joint that turns the most (the root of a walk barely does)
        dots = np.abs(np.einsum("nji,nji->nj", base_q[1:], base_q[:-1]))
        travel = np.sum(2 * np.arccos(np.clip(dots, 0, 1)), axis=0)
        selected = rot_j[int(np.argmax(travel))]
    if joint is not None:
        if joint not in names:
            shown = ", ".join(repr(n) for n in names[:12])
            raise ValueError(f"{skeleton.name}: no joint {joint!r}; the file has {shown}")
        selected = names.index(joint)
    t0, t1 = float(grid[0]), float(grid[-1])
    return {
        "t0": t0,
        "t1": t1,
        "playback": (t1 - t0) / duration if duration > 0 else 1.0,
        "skeleton": {
            "names": names,
            "parents": skeleton.parents.tolist(),
            "bones": skeleton.bones,
            "ends": {
                "parents": skeleton.end_site_parents.tolist(),
                "offsets": skeleton.end_site_offsets.tolist(),
            },
            "tips": {"parents": tips, "offsets": tip_offsets.tolist()},
            "grid": grid.tolist(),
            "exact": exact,
            "rest": {
                "t": skeleton.rest_translations.tolist(),
                "q": skeleton.rest_rotations.tolist(),
                "s": skeleton.rest_scales.tolist(),
                "m": {str(j): m.reshape(-1).tolist() for j, m in skeleton.rest_matrices.items()},
            },
            "rotJoints": rot_j,
            "transJoints": tr_j,
            "scaleJoints": sc_j,
            "rot": _b64(base_q, "<f4"),
            "trans": _b64(base_t, "<f4"),
            "scale": _b64(base_s, "<f4"),
            "methods": per_method,
            "low": low.tolist(),
            "high": high.tolist(),
            "size": size,
            "joint": selected,
        },
        "methods": {name: {} for name in methods},
    }


def _tips(skeleton: Skeleton) -> tuple[list[int], np.ndarray]:
    """Short stubs along the local +y axis (the bone direction of Blender and most skin
    exporters) for the last joints of a glTF skin's chains, which, unlike BVH End Sites,
    have no point to draw a bone to: a turning hand joint would otherwise not show. Their
    length is half the mean bone length (a fifth of the rest figure's size when every bone
    has zero length, as in the glTF tutorial's simple skin)."""
    if len(skeleton.end_site_parents) or skeleton.name.lower().endswith(".bvh"):
        return [], np.zeros((0, 3))
    parents_of_bones = {p for p, _ in skeleton.bones}
    leaves = [c for _, c in skeleton.bones if c not in parents_of_bones]
    if not leaves:
        return [], np.zeros((0, 3))
    t0 = skeleton.span[0]
    pos = skeleton.joint_positions(t0)
    lengths = [np.linalg.norm(pos[c] - pos[p]) for p, c in skeleton.bones]
    lengths = [x for x in lengths if x > 0]
    if lengths:
        length = 0.5 * float(np.mean(lengths))
    else:
        extent = float(np.linalg.norm(np.ptp(pos, axis=0)))
        length = 0.2 * extent if extent > 0 else 1.0
    world = skeleton.world_matrices(t0)
    offsets = []
    for j in leaves:  # the stub's length in the joint's (possibly scaled) frame
        scale = float(np.linalg.norm(world[j, :3, 1])) or 1.0
        offsets.append([0.0, length / scale, 0.0])
    return leaves, np.array(offsets)


def is_figure(skeleton: Skeleton) -> bool:
    """Whether a skeleton is worth drawing as a figure: at least one bone and something
    animated (a file with one animated node keeps the turning object).

    Parameters
    ----------
    skeleton : Skeleton
        The skeleton read from a file.

    Returns
    -------
    bool

    Examples
    --------
    >>> from quatkit.skeleton import Skeleton
    >>> from quatkit.viewer import is_figure
    >>> is_figure(Skeleton(["root"], [-1]))
    False
    """
    return bool(skeleton.bones) and skeleton.joint_count > 1


def page(
    track: Track | Skeleton,
    methods: Optional[Sequence[str]] = None,
    title: Optional[str] = None,
    **kw: Any,
) -> str:
    """The HTML text of the viewer for ``track`` — a :class:`~quatkit.tracks.Track`, or a
    :class:`~quatkit.tracks.Skeleton` drawn as a figure (``joint=`` picks the joint whose
    panels show first) — with ``methods`` (default :data:`DEFAULT_METHODS`; ``kw`` as for
    :func:`page_data` / :func:`skeleton_page_data`).

    Parameters
    ----------
    track : Track or Skeleton
        What to show.
    methods : sequence of str, optional
        Interpolation methods of the menu.
    title : str, optional
        The page title (default names the track).
    **kw
        Passed to :func:`page_data` or :func:`skeleton_page_data`.

    Returns
    -------
    str
        A complete HTML document.

    Raises
    ------
    ValueError
        For an unknown method.

    Examples
    --------
    >>> from quatkit import Rotation
    >>> from quatkit.tracks import Track
    >>> keys = Track("box", [0, 1, 2], Rotation.from_rotvec([[0, 0, 0], [0, 0, 1.5], [1, 0, 1]]))
    >>> from quatkit.viewer import page
    >>> html = page(keys, ["slerp"], title="box")
    >>> html.startswith("<!DOCTYPE html>"), "<title>box — quatkit viewer</title>" in html
    (True, True)

    """
    methods = list(methods or DEFAULT_METHODS)
    if isinstance(track, Skeleton):
        payload = skeleton_page_data(track, methods, **kw)
        name = track.name
    else:
        for m in methods:
            if m not in method_names():
                raise ValueError(f"unknown method {m!r}; choose from {', '.join(method_names())}")
        payload = page_data(track, methods, **kw)
        name = track.name
    data = json.dumps(payload, separators=(",", ":"))
    # "</" cannot end the script element early once escaped.
    data = data.replace("</", "<\\/")
    template = (Path(__file__).parent / "viewer_template.html").read_text(encoding="utf-8")
    name = html.escape(title or f"quatkit viewer: {name}")
    return template.replace("__TITLE__", name).replace("__DATA__", data)


def write_page(
    path: str | os.PathLike[str],
    track: Track | Skeleton,
    methods: Optional[Sequence[str]] = None,
    **kw: Any,
) -> Path:
    """Write the viewer page to ``path`` (atomically) and return the path.

    Parameters
    ----------
    path : str or os.PathLike
        The HTML file to write.
    track : Track or Skeleton
        What to show.
    methods : sequence of str, optional
        Interpolation methods of the menu.
    **kw
        Passed to :func:`page`.

    Returns
    -------
    pathlib.Path

    Examples
    --------
    >>> from quatkit import Rotation
    >>> from quatkit.tracks import Track
    >>> keys = Track("box", [0, 1, 2], Rotation.from_rotvec([[0, 0, 0], [0, 0, 1.5], [1, 0, 1]]))
    >>> import pathlib, tempfile
    >>> from quatkit.viewer import write_page
    >>> out = write_page(pathlib.Path(tempfile.mkdtemp()) / "box.html", keys)
    >>> out.suffix
    '.html'
    """
    text = page(track, methods, **kw)
    with atomic_output(path) as handle:
        handle.write(text)
    return Path(path)
