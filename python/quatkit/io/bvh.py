"""BVH motion capture: a strict reader and a writer.

A BVH file has a ``HIERARCHY`` of joints (``ROOT``/``JOINT`` with an ``OFFSET``, a
``CHANNELS`` list and children, ``End Site`` leaves) and a ``MOTION`` block of frames, one
line per frame with every joint's channel values in hierarchy order.

Rotation channels are Euler angles in degrees, applied in the order listed: ``Zrotation
Xrotation Yrotation`` means ``R = Rz · Rx · Ry`` — intrinsic ``"ZXY"`` in
:meth:`Rotation.from_euler` terms. Each joint may list its channels in any order; the
sequence is read per joint and used both ways.

No well-kept BVH parser on the package index covers arbitrary channel orders with error
positions (the small ones there read only what they need and fail with an ``IndexError`` on
a short line), so this one is written here: errors name the file, line and token.

Examples
--------
>>> from quatkit.io.bvh import loads
>>> clip = loads('''HIERARCHY
... ROOT hip
... {
...   OFFSET 0 0 0
...   CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
...   End Site
...   {
...     OFFSET 0 1 0
...   }
... }
... MOTION
... Frames: 2
... Frame Time: 0.5
... 0 0 0 0 0 0
... 1 0 0 90 0 0
... ''')
>>> clip.joints[0].sequence, clip.frame_count, clip.duration
('ZXY', 2, 0.5)
>>> track = clip.tracks()[0]
>>> [round(float(a)) for a in track.rotations[1].as_euler("ZXY", degrees=True)]
[90, 0, 0]
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from .._progress import progress
from ..rotation import Rotation
from ..tracks import (
    MAX_FRAMES,
    Track,
    check_method,
    evaluate,
    is_pose_method,
    sample_times,
    vector_curve,
)
from ._common import FormatError, atomic_output, read_text, unwrap_degrees

CHANNELS = ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation")
_CANONICAL = {c.lower(): c for c in CHANNELS}


@dataclass
class Joint:
    """One joint: its name, offset from the parent, channels, parent index (-1 for the
    root) and the offset of its ``End Site`` if it has one.

    Parameters
    ----------
    name : str
        The joint's name.
    offset : numpy.ndarray, shape (3,)
        Offset from the parent joint.
    channels : list of str
        Channel names such as ``"Zrotation"``, in file order.
    parent : int
        Index of the parent joint in the clip, -1 for the root.
    end_site : numpy.ndarray, shape (3,), optional
        Offset of the joint's ``End Site``.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit.io.bvh import Joint
    >>> j = Joint("hip", np.zeros(3), ["Xposition", "Zrotation", "Xrotation"], -1)
    >>> j.sequence, j.rotation_channels, j.position_channels
    ('ZX', [1, 2], [0])
    """

    name: str
    offset: np.ndarray
    channels: list[str]
    parent: int
    end_site: Optional[np.ndarray] = None

    @property
    def sequence(self) -> str:
        """The intrinsic Euler sequence of the rotation channels, e.g. ``"ZXY"``."""
        return "".join(c[0] for c in self.channels if c.endswith("rotation"))

    @property
    def rotation_channels(self) -> list[int]:
        """Indices into ``channels`` of the rotation channels, in file order."""
        return [i for i, c in enumerate(self.channels) if c.endswith("rotation")]

    @property
    def position_channels(self) -> list[int]:
        """Indices into ``channels`` of the position channels, in file order."""
        return [i for i, c in enumerate(self.channels) if c.endswith("position")]


@dataclass
class Clip:
    """A BVH file in memory: joints in file order, the frame time and the frame values
    (``(frames, channels)``, in joints' order).

    Parameters
    ----------
    joints : list of Joint
        The hierarchy, parents before children.
    frame_time : float
        Seconds between frames.
    frames : numpy.ndarray, shape (frames, channels)
        Channel values, in the joints' order.
    source : str, optional
        Where the clip came from, for messages.
    fixes : list of str, optional
        What lenient reading fixed.

    Examples
    --------
    >>> from quatkit.io.bvh import loads
    >>> clip = loads("HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 2 Xposition Zrotation } "
    ...              "MOTION\\nFrames: 2\\nFrame Time: 0.5\\n0 0\\n2 90\\n")
    >>> clip.frame_count, clip.duration, clip.times.tolist()
    (2, 0.5, [0.0, 0.5])
    """

    joints: list[Joint]
    frame_time: float
    frames: np.ndarray
    source: str = field(default="<memory>", repr=False)
    #: What lenient reading fixed (see :func:`loads`); empty for a file read as it is.
    fixes: list[str] = field(default_factory=list, repr=False)

    @property
    def frame_count(self) -> int:
        """The number of frames."""
        return len(self.frames)

    @property
    def duration(self) -> float:
        """Time from the first frame to the last: ``(frame_count - 1) * frame_time``."""
        return (self.frame_count - 1) * self.frame_time

    @property
    def times(self) -> np.ndarray:
        """The frame times ``0, frame_time, 2 * frame_time, ...``."""
        return np.arange(self.frame_count) * self.frame_time

    def channel_slices(self) -> list[slice]:
        """The columns of ``frames`` that belong to each joint.

        Returns
        -------
        list of slice
            One per joint.

        Examples
        --------
        >>> from quatkit.io.bvh import loads
        >>> clip = loads("HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 2 Xposition Zrotation } "
        ...              "MOTION\\nFrames: 2\\nFrame Time: 0.5\\n0 0\\n2 90\\n")
        >>> clip.channel_slices()
        [slice(0, 2, None)]
        """
        out, at = [], 0
        for j in self.joints:
            out.append(slice(at, at + len(j.channels)))
            at += len(j.channels)
        return out

    def tracks(self, progress_bar: Optional[bool] = None) -> list[Track]:
        """One :class:`Track` per joint: rotations from the Euler channels (identity when a
        joint has none), translations from the position channels (else the offset).

        Parameters
        ----------
        progress_bar : bool, optional
            Show a progress bar (None: only for large clips on a terminal).

        Returns
        -------
        list of Track
            Tracks at the frame times, with ``meta`` holding the joint's Euler sequence and
            parent index.

        Examples
        --------
        >>> from quatkit.io.bvh import loads
        >>> clip = loads("HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 2 Xposition Zrotation } "
        ...              "MOTION\\nFrames: 2\\nFrame Time: 0.5\\n0 0\\n2 90\\n")
        >>> track = clip.tracks()[0]
        >>> track.translations[1].tolist()
        [2.0, 0.0, 0.0]
        >>> track.rotations[1].as_euler("ZYX", degrees=True).round(9)
        array([90.,  0.,  0.])
        """
        out = []
        n = self.frame_count
        for joint, cols in progress(
            list(zip(self.joints, self.channel_slices())),
            total=len(self.joints),
            work=self.frames.size,
            desc="joints",
            enabled=progress_bar,
        ):
            values = self.frames[:, cols]
            seq = joint.sequence
            if seq:
                rot = Rotation.from_euler(seq, values[:, joint.rotation_channels], degrees=True)
            else:
                rot = Rotation.from_quat(np.tile([0.0, 0.0, 0.0, 1.0], (n, 1)))
            translation = np.tile(joint.offset, (n, 1))
            for i in joint.position_channels:
                axis = "XYZ".index(joint.channels[i][0])
                translation[:, axis] = values[:, i]
            meta = {"sequence": seq, "parent": joint.parent}
            out.append(Track(joint.name, self.times, rot, translation, meta=meta))
        return out

    def resample(
        self,
        fps: float,
        method: str = "slerp",
        progress_bar: Optional[bool] = None,
        max_frames: int = MAX_FRAMES,
    ) -> Clip:
        """The clip at ``fps`` frames per second over its whole duration, every joint's
        rotations interpolated with ``method`` and written back in the joint's own Euler
        sequence (angles kept continuous from frame to frame); position channels
        interpolated to match.

        BVH frames are evenly spaced, so the output has the whole frames that fit; when the
        duration is a whole number of output frames up to the rounding of the file's
        printed frame time (``0.0333333`` for 1/30 s), the last output frame is the last
        input frame (:func:`quatkit.tracks.sample_times`), so 30 -> 60 fps of 455 frames
        gives 909 and resampling at the file's own rate gives the file back.

        Parameters
        ----------
        fps : float
            Output frames per second.
        method : str, optional
            A method of :data:`quatkit.tracks.METHODS`. Default "slerp".
        progress_bar : bool, optional
            Show a progress bar (None: only for large clips on a terminal).
        max_frames : int, optional
            Refuse to produce more frames than this.

        Returns
        -------
        Clip
            The same joints at frame time ``1 / fps``.

        Raises
        ------
        ValueError
            For an unknown method, a bad ``fps`` or too many frames.

        Examples
        --------
        >>> from quatkit.io.bvh import loads
        >>> clip = loads("HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 2 Xposition Zrotation } "
        ...              "MOTION\\nFrames: 2\\nFrame Time: 0.5\\n0 0\\n2 90\\n")
        >>> clip.resample(4).frames.tolist()
        [[0.0, 0.0], [1.0, 45.0], [2.0, 90.0]]
        """
        check_method(method)
        if is_pose_method(method):
            return self._resample_poses(fps, method, progress_bar, max_frames)
        t = sample_times(0.0, self.duration, fps, max_frames=max_frames, uniform=True)
        frames = np.empty((len(t), self.frames.shape[1]))
        items = list(zip(self.joints, self.channel_slices()))
        for joint, cols in progress(
            items, total=len(items), work=self.frames.size, desc="joints", enabled=progress_bar
        ):
            values = self.frames[:, cols]
            out = np.empty((len(t), len(joint.channels)))
            rc, pc = joint.rotation_channels, joint.position_channels
            if rc:
                rot = Rotation.from_euler(joint.sequence, values[:, rc], degrees=True)
                track = Track(joint.name, self.times, rot)
                dense = evaluate(track, t, method).rotations
                angles = euler_channels(dense, joint.sequence)
                out[:, rc] = unwrap_degrees(angles, True, start=values[0, rc])
            if pc:
                if self.frame_count > 1:
                    out[:, pc] = vector_curve(self.times, values[:, pc], method, t)
                else:
                    out[:, pc] = values[:, pc]
            frames[:, cols] = out
        return Clip(self.joints, 1.0 / fps, frames, self.source)

    def _resample_poses(
        self, fps: float, method: str, progress_bar: Optional[bool], max_frames: int
    ) -> Clip:
        """:meth:`resample` with a pose method: each joint's (rotation, translation) keys,
        as :meth:`tracks` reads them (root motion from the position channels, the offset
        elsewhere), interpolated together as poses. A constant translation leaves the
        rotation exactly the rotation-only curve of the same family."""
        t = sample_times(0.0, self.duration, fps, max_frames=max_frames, uniform=True)
        frames = np.empty((len(t), self.frames.shape[1]))
        items = list(zip(self.joints, self.channel_slices(), self.tracks(progress_bar=False)))
        for joint, cols, track in progress(
            items, total=len(items), work=self.frames.size, desc="joints", enabled=progress_bar
        ):
            values = self.frames[:, cols]
            out = np.empty((len(t), len(joint.channels)))
            rc, pc = joint.rotation_channels, joint.position_channels
            dense = evaluate(track, t, method)
            if rc:
                angles = euler_channels(dense.rotations, joint.sequence)
                out[:, rc] = unwrap_degrees(angles, True, start=values[0, rc])
            assert dense.translations is not None  # pose methods keep translations
            for i in pc:
                out[:, i] = dense.translations[:, "XYZ".index(joint.channels[i][0])]
            frames[:, cols] = out
        return Clip(self.joints, 1.0 / fps, frames, self.source)


def euler_channels(rotations: Rotation, sequence: str) -> np.ndarray:
    """Euler angles (degrees) of ``rotations`` for a joint's 1 to 3 rotation channels.

    Fewer than 3 channels: the sequence is completed with the unused axes and the first
    angles kept — exact when the rotations stay in the channels' span (as interpolating
    between such keys with slerp does); otherwise the dropped angles are what is lost.

    Parameters
    ----------
    rotations : Rotation
        1-D rotations.
    sequence : str
        The joint's intrinsic sequence (1 to 3 of ``XYZ``).

    Returns
    -------
    numpy.ndarray, shape (n, len(sequence))

    Examples
    --------
    >>> from quatkit import Rotation
    >>> from quatkit.io.bvh import euler_channels
    >>> euler_channels(Rotation.from_euler("Z", [[30]], degrees=True), "Z").round(9)
    array([[30.]])
    """
    full = sequence + "".join(a for a in "XYZ" if a not in sequence)[: 3 - len(sequence)]
    return rotations.as_euler(full, degrees=True)[:, : len(sequence)]


def _short(token: str) -> str:
    """A token for an error message: quoted, and cut at 40 characters (a file can hold one
    megabyte-long 'word', which would make the message that long)."""
    if len(token) <= 40:
        return repr(token)
    return f"{token[:40]!r}... ({len(token)} characters)"


class _Tokens:
    """The file as (line, token) pairs with a cursor, for error messages with positions."""

    def __init__(self, text: str, source: str) -> None:
        self.source = source
        self.items = [
            (n, tok) for n, line in enumerate(text.splitlines(), 1) for tok in line.split()
        ]
        self.i = 0
        self.last_line = text.count("\n") + 1

    def error(self, message: str, line: Optional[int] = None) -> FormatError:
        if line is None:
            line = self.items[self.i][0] if self.i < len(self.items) else self.last_line
        return FormatError(f"{self.source}, line {line}: {message}")

    def next(self, what: str) -> tuple[int, str]:
        if self.i >= len(self.items):
            raise self.error(f"unexpected end of file, expected {what}")
        item = self.items[self.i]
        self.i += 1
        return item

    def expect(self, word: str) -> int:
        line, tok = self.next(repr(word))
        if tok != word:
            raise self.error(f"expected {word!r}, got {_short(tok)}", line)
        return line

    def number(self, what: str) -> float:
        line, tok = self.next(what)
        try:
            x = float(tok)
        except ValueError:
            raise self.error(f"expected a number for {what}, got {_short(tok)}", line) from None
        if not np.isfinite(x):
            raise self.error(f"{what} is not finite ({tok})", line)
        return x

    def peek(self) -> Optional[str]:
        return self.items[self.i][1] if self.i < len(self.items) else None


def _offset(tok: _Tokens, what: str) -> np.ndarray:
    tok.expect("OFFSET")
    return np.array([tok.number(f"{what} OFFSET {axis}") for axis in "xyz"])


#: Deepest joint nesting read (real skeletons are a few dozen deep); deeper files are an
#: error instead of a RecursionError in the recursive descent.
MAX_DEPTH = 200


def _joint(tok: _Tokens, name: str, parent: int, joints: list[Joint], depth: int = 0) -> None:
    if depth > MAX_DEPTH:
        raise tok.error(f"joint {_short(name)} is nested more than {MAX_DEPTH} levels deep")
    tok.expect("{")
    offset = _offset(tok, name)
    line, word = tok.next("CHANNELS")
    if word != "CHANNELS":
        raise tok.error(f"expected 'CHANNELS' for joint {_short(name)}, got {_short(word)}", line)
    cline, count = tok.next("the channel count")
    # isdigit() alone accepts '²' and other non-ASCII digits that int() then rejects; one
    # digit is all 0..6 needs (int() of 5000 digits would itself raise).
    if not (len(count) == 1 and count.isascii() and count.isdigit()) or int(count) > len(CHANNELS):
        raise tok.error(
            f"channel count of joint {_short(name)} must be an integer from 0 to {len(CHANNELS)}, "
            f"got {_short(count)}",
            cline,
        )
    channels = []
    for _ in range(int(count)):
        line, ch = tok.next(f"a channel name for joint {name!r}")
        canonical = _CANONICAL.get(ch.lower())
        if canonical is None:
            raise tok.error(f"unknown channel {_short(ch)} of joint {_short(name)}", line)
        if canonical in channels:
            raise tok.error(f"channel {_short(ch)} repeated in joint {_short(name)}", line)
        channels.append(canonical)
    me = len(joints)
    joints.append(Joint(name, offset, channels, parent))
    while True:
        line, word = tok.next(f"'JOINT', 'End' or '}}' in joint {name!r}")
        if word == "}":
            return
        if word == "JOINT":
            _, child = tok.next("a joint name")
            _joint(tok, child, me, joints, depth + 1)
        elif word == "End":
            tok.expect("Site")
            tok.expect("{")
            joints[me].end_site = _offset(tok, f"End Site of {name!r}")
            tok.expect("}")
        else:
            raise tok.error(
                f"expected 'JOINT', 'End Site' or '}}' in joint {_short(name)}, got {_short(word)}",
                line,
            )


def _lines(n: int) -> str:
    return f"{n} frame line" + ("" if n == 1 else "s")


class LenientWarning(UserWarning):
    """What lenient reading (``strict=False``) fixed in a file, one warning per fix.

    Examples
    --------
    See :func:`loads`.

    >>> from quatkit.io.bvh import LenientWarning
    >>> issubclass(LenientWarning, UserWarning)
    True
    """


def loads(text: str, source: str = "<string>", strict: bool = True) -> Clip:
    """A :class:`Clip` from BVH text; malformed input raises :class:`FormatError` naming
    ``source``, the line and the token.

    ``strict=False`` reads what is there where the file contradicts itself in ways real
    exporters produce: a ``Frames:`` count that differs from the frame lines present
    (assimp's ``Boxing_Toes.bvh`` says 3069 and has 3070) and an incomplete last frame line
    (dropped). Each fix is reported as a :class:`LenientWarning` and listed in
    ``clip.fixes``; everything else is still an error.

    Parameters
    ----------
    text : str
        The file's contents.
    source : str, optional
        The name used in error messages.
    strict : bool, optional
        Refuse the self-contradictions described above (default True).

    Returns
    -------
    Clip

    Raises
    ------
    FormatError
        For malformed text, with file, line and token.
    TypeError
        If ``text`` is not a str.

    Examples
    --------
    >>> import warnings
    >>> from quatkit.io.bvh import LenientWarning, loads
    >>> text = ("HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 1 Zrotation } "
    ...         "MOTION\\nFrames: 1\\nFrame Time: 0.1\\n0\\n90\\n")
    >>> try:
    ...     loads(text, "a.bvh")
    ... except ValueError as exc:
    ...     print(str(exc).split(";")[0])
    a.bvh, line 2: 'Frames: 1' but the file has 2 frame lines
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore", LenientWarning)
    ...     clip = loads(text, "a.bvh", strict=False)
    >>> clip.frame_count, clip.fixes
    (2, ["a.bvh, line 2: 'Frames: 1' but 2 frame lines; read all 2"])
    """
    if not isinstance(text, str):
        raise TypeError(f"{source}: BVH text must be a str, got {type(text).__name__}")
    tok = _Tokens(text, source)
    tok.expect("HIERARCHY")
    joints: list[Joint] = []
    tok.expect("ROOT")
    _, root = tok.next("the root joint's name")
    _joint(tok, root, -1, joints)
    while tok.peek() == "ROOT":
        raise tok.error("more than one ROOT; quatkit reads one skeleton per file")
    tok.expect("MOTION")
    tok.expect("Frames:")
    fline, count = tok.next("the frame count")
    if not (count.isascii() and count.isdigit()):
        raise tok.error(f"frame count must be a non-negative integer, got {_short(count)}", fline)
    tok.expect("Frame")
    tok.expect("Time:")
    frame_time = tok.number("Frame Time")
    if frame_time <= 0:
        raise tok.error(f"Frame Time must be positive, got {frame_time}")
    width = sum(len(j.channels) for j in joints)
    if width == 0:
        raise tok.error("the hierarchy has no channels, so the frames carry no motion", fline)
    # The declared count is only compared with the values present, never used to allocate:
    # a 90-byte file claiming 'Frames: 100000000' must not cost memory.
    # More digits than any real count: compare as "too many" without int() (which refuses
    # strings of more than 4300 digits).
    n = int(count) if len(count) <= 18 else 10**18
    shown = count if len(count) <= 24 else f"{count[:12]}...({len(count)} digits)"
    rest = tok.items[tok.i :]
    fixes: list[str] = []
    per_line: dict[int, int] = {}
    for ln, _ in rest:
        per_line[ln] = per_line.get(ln, 0) + 1
    lines = list(per_line)
    for k, ln in enumerate(lines):
        if per_line[ln] != width:
            if not strict and k == len(lines) - 1 and per_line[ln] < width:
                fixes.append(
                    f"{source}, line {ln}: last frame line has {per_line[ln]} of {width} "
                    "values; dropped"
                )
                rest = rest[: len(rest) - per_line[ln]]
                lines = lines[:-1]
                break
            raise tok.error(
                f"frame {k} has {per_line[ln]} values, the hierarchy has {width} channels", ln
            )
    if len(lines) != n:
        if strict:
            raise tok.error(
                f"'Frames: {shown}' but the file has {_lines(len(lines))}; correct the count, "
                f"or read it leniently (--lenient, strict=False) to take the {_lines(len(lines))} "
                "present",
                fline,
            )
        fixes.append(
            f"{source}, line {fline}: 'Frames: {shown}' but {_lines(len(lines))}; "
            f"read all {len(lines)}"
        )
        n = len(lines)
    if n == 0:
        raise tok.error("the file has no frames", fline)
    if not np.isfinite(frame_time * (n - 1)):
        raise tok.error(
            f"Frame Time {frame_time:g} times {n - 1} frames is not a finite duration",
            fline + 1,
        )
    values = np.empty(n * width, dtype=np.float64)
    for k, (ln, t) in enumerate(rest):
        try:
            values[k] = float(t)
        except ValueError:
            raise tok.error(f"frame value {_short(t)} is not a number", ln) from None
    frames = values.reshape(n, width)
    bad = np.argwhere(~np.isfinite(frames))
    if bad.size:
        ln = rest[bad[0][0] * width + bad[0][1]][0]
        raise tok.error("frame value is not finite", ln)
    for message in fixes:
        warnings.warn(message, LenientWarning, stacklevel=2)
    clip = Clip(joints, frame_time, frames, source)
    clip.fixes = fixes
    return clip


def read(path: str | os.PathLike[str], strict: bool = True) -> Clip:
    """A :class:`Clip` from a BVH file (``strict=False``: see :func:`loads`).

    Parameters
    ----------
    path : str or os.PathLike
        The BVH file.
    strict : bool, optional
        See :func:`loads`. Default True.

    Returns
    -------
    Clip

    Raises
    ------
    FormatError
        For a malformed file.
    OSError
        If the file cannot be read.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from quatkit.io.bvh import read
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "a.bvh"
    >>> _ = path.write_text("HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 1 Zrotation } "
    ...                     "MOTION\\nFrames: 1\\nFrame Time: 0.1\\n45\\n")
    >>> read(path).frames.tolist()
    [[45.0]]
    """
    return loads(read_text(path), str(path), strict=strict)


def _fmt(x: float) -> str:
    return repr(float(x)) if x != int(x) or abs(x) >= 1e15 else str(int(x))


def dumps(clip: Clip) -> str:
    """BVH text for ``clip`` (tabs for indentation, values written exactly).

    Parameters
    ----------
    clip : Clip
        The clip to write.

    Returns
    -------
    str

    Examples
    --------
    >>> from quatkit.io.bvh import loads
    >>> clip = loads("HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 2 Xposition Zrotation } "
    ...              "MOTION\\nFrames: 2\\nFrame Time: 0.5\\n0 0\\n2 90\\n")
    >>> print(dumps(clip).replace("\\t", "  "), end="")
    HIERARCHY
    ROOT a
    {
      OFFSET 0 0 0
      CHANNELS 2 Xposition Zrotation
    }
    MOTION
    Frames: 2
    Frame Time: 0.5
    0 0
    2 90
    """
    lines = ["HIERARCHY"]
    children: dict[int, list[int]] = {}
    for i, j in enumerate(clip.joints):
        children.setdefault(j.parent, []).append(i)

    def emit(i: int, depth: int) -> None:
        j, pad = clip.joints[i], "\t" * depth
        lines.append(f"{pad}{'ROOT' if j.parent < 0 else 'JOINT'} {j.name}")
        lines.append(pad + "{")
        lines.append(f"{pad}\tOFFSET {' '.join(_fmt(x) for x in j.offset)}")
        lines.append(f"{pad}\tCHANNELS {len(j.channels)} {' '.join(j.channels)}".rstrip())
        for c in children.get(i, []):
            emit(c, depth + 1)
        if j.end_site is not None:
            lines.extend([f"{pad}\tEnd Site", pad + "\t{"])
            lines.append(f"{pad}\t\tOFFSET {' '.join(_fmt(x) for x in j.end_site)}")
            lines.append(pad + "\t}")
        lines.append(pad + "}")

    emit(0, 0)
    lines += ["MOTION", f"Frames: {clip.frame_count}", f"Frame Time: {clip.frame_time!r}"]
    lines += [" ".join(_fmt(x) for x in row) for row in clip.frames]
    return "\n".join(lines) + "\n"


def write(path: str | os.PathLike[str], clip: Clip) -> None:
    """Write ``clip`` as BVH (atomically).

    Parameters
    ----------
    path : str or os.PathLike
        The file to write; written to a temporary file and renamed.
    clip : Clip
        The clip.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from quatkit.io.bvh import loads, read, write
    >>> clip = loads("HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 2 Xposition Zrotation } "
    ...              "MOTION\\nFrames: 2\\nFrame Time: 0.5\\n0 0\\n2 90\\n")
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "out.bvh"
    >>> write(path, clip)
    >>> read(path).frames.tolist()
    [[0.0, 0.0], [2.0, 90.0]]
    """
    text = dumps(clip)
    with atomic_output(path) as handle:
        handle.write(text)
