"""What the file formats share: the error type, rotation representations, atomic writes."""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator, Optional

import numpy as np

from ..rotation import Rotation


class FormatError(ValueError):
    """A malformed input file; the message starts with the file (and line or accessor)."""


#: Rotation representations a keyframe file or the ``convert`` command can use.
REPRESENTATIONS = ("quat", "quat-wxyz", "matrix", "euler", "rotvec")

#: Numbers per key of each representation.
WIDTH = {"quat": 4, "quat-wxyz": 4, "matrix": 9, "euler": 3, "rotvec": 3}


def to_rotation(
    values: np.ndarray, kind: str, sequence: Optional[str] = None, degrees: bool = False
) -> Rotation:
    """Rotations from an ``(n, WIDTH[kind])`` array in representation ``kind``."""
    v = np.asarray(values, dtype=np.float64)
    if kind == "quat":
        return Rotation.from_quat(v)
    if kind == "quat-wxyz":
        return Rotation.from_quat(v, scalar_first=True)
    if kind == "matrix":
        return Rotation.from_matrix(v.reshape(v.shape[:-1] + (3, 3)))
    if kind == "euler":
        if not sequence:
            raise ValueError("Euler angles need a sequence such as 'ZYX' or 'xyz'")
        return Rotation.from_euler(sequence, v, degrees=degrees)
    if kind == "rotvec":
        return Rotation.from_rotvec(v, degrees=degrees)
    raise ValueError(f"unknown rotation representation {kind!r}; use one of {REPRESENTATIONS}")


def from_rotation(
    rotations: Rotation, kind: str, sequence: Optional[str] = None, degrees: bool = False
) -> np.ndarray:
    """The ``(n, WIDTH[kind])`` array of ``rotations`` in representation ``kind``."""
    if kind == "quat":
        return rotations.as_quat()
    if kind == "quat-wxyz":
        return rotations.as_quat(scalar_first=True)
    if kind == "matrix":
        m = rotations.as_matrix()
        return m.reshape(m.shape[:-2] + (9,))
    if kind == "euler":
        if not sequence:
            raise ValueError("Euler angles need a sequence such as 'ZYX' or 'xyz'")
        return unwrap_degrees(rotations.as_euler(sequence, degrees=degrees), degrees)
    if kind == "rotvec":
        return rotations.as_rotvec(degrees=degrees)
    raise ValueError(f"unknown rotation representation {kind!r}; use one of {REPRESENTATIONS}")


def unwrap_degrees(angles: np.ndarray, degrees: bool, start: Optional[np.ndarray] = None):
    """Euler angle curves without 360° jumps: each frame moved by whole turns to lie within
    half a turn of the frame before (and the first one near ``start`` when given), so the
    channels of an animation stay continuous."""
    a = np.array(angles, dtype=np.float64)
    if a.ndim != 2 or len(a) == 0:
        return a
    turn = 360.0 if degrees else 2 * np.pi
    if start is not None:
        a[0] += turn * np.round((np.asarray(start) - a[0]) / turn)
    steps = np.diff(a, axis=0)
    a[1:] -= turn * np.cumsum(np.round(steps / turn), axis=0)
    return a


@contextmanager
def atomic_output(path: str | os.PathLike, mode: str = "w") -> Iterator:
    """Open a temporary file beside ``path`` and rename it over ``path`` only when the block
    ends without an exception, so a failed write never leaves a partial file."""
    target = Path(path)
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise OSError(f"{target}: directory {directory} does not exist")
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".part", dir=directory)
    try:
        newline = "" if "b" not in mode else None
        with os.fdopen(fd, mode, newline=newline) as handle:
            yield handle
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def read_text(path: str | os.PathLike) -> str:
    """A text file's contents; unreadable paths and bad encodings become one-line errors."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise FormatError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise FormatError(f"{path}: is a directory, not a file") from None
    except UnicodeDecodeError as exc:
        raise FormatError(f"{path}: not UTF-8 text (byte {exc.start})") from None
    except OSError as exc:
        raise FormatError(f"{path}: cannot read ({exc.strerror})") from None
