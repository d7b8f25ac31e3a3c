"""Keyframe tracks as JSON.

Schema (``"format": "quatkit-keyframes"``, ``"version": 1``)::

    {
      "format": "quatkit-keyframes", "version": 1,
      "tracks": [
        {
          "name": "lid",
          "times": [0.0, 1.0, 2.5],
          "rotation": {"type": "quat", "values": [[0, 0, 0, 1], ...]},
          "translation": [[0, 0, 0], ...],      (optional)
          "scale": [[1, 1, 1], ...]             (optional)
        }
      ]
    }

``rotation.type`` is one of ``quat`` (``[x, y, z, w]``), ``quat-wxyz``, ``matrix`` (3×3
nested lists, or 9 numbers row by row), ``euler`` (with ``"sequence": "ZYX"`` — upper case
intrinsic, lower case extrinsic, as in :meth:`Rotation.from_euler` — and ``"degrees"``) or
``rotvec`` (radians, or ``"degrees": true``). A file holding one track may put the track's
keys at the top level instead of in ``tracks``.
"""

from __future__ import annotations

import json
import math
import os
from typing import Any

import numpy as np

from ..tracks import Track
from ._common import (
    REPRESENTATIONS,
    WIDTH,
    FormatError,
    atomic_output,
    from_rotation,
    read_text,
    to_rotation,
)

FORMAT = "quatkit-keyframes"


def _array(value: Any, where: str, width: int, n: int) -> np.ndarray:
    try:
        a = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise FormatError(f"{where}: expected a list of numbers per key") from None
    if width == 9 and a.ndim == 3 and a.shape[1:] == (3, 3):
        a = a.reshape(len(a), 9)
    if a.ndim != 2 or a.shape != (n, width):
        raise FormatError(f"{where}: expected {n} keys of {width} numbers, got shape {a.shape}")
    bad = np.argwhere(~np.isfinite(a))
    if bad.size:
        raise FormatError(f"{where}[{bad[0][0]}]: value is not finite")
    return a


def _track(entry: Any, where: str) -> Track:
    if not isinstance(entry, dict):
        raise FormatError(f"{where}: a track must be a JSON object")
    for key in ("times", "rotation"):
        if key not in entry:
            raise FormatError(f"{where}: missing {key!r}")
    name = str(entry.get("name", "track"))
    times = entry["times"]
    if not isinstance(times, list) or not all(
        isinstance(x, (int, float)) and not isinstance(x, bool) for x in times
    ):
        raise FormatError(f"{where}.times: expected a list of numbers")
    if not times:
        raise FormatError(f"{where}.times: no keys")
    n = len(times)
    rot = entry["rotation"]
    if not isinstance(rot, dict) or "values" not in rot:
        raise FormatError(f"{where}.rotation: expected an object with 'type' and 'values'")
    kind = rot.get("type", "quat")
    if kind not in REPRESENTATIONS:
        raise FormatError(
            f"{where}.rotation.type: {kind!r} is not one of {', '.join(REPRESENTATIONS)}"
        )
    values = _array(rot["values"], f"{where}.rotation.values", WIDTH[kind], n)
    try:
        rotations = to_rotation(values, kind, rot.get("sequence"), bool(rot.get("degrees")))
        extra = {
            attr: _array(entry[key], f"{where}.{key}", 3, n)
            for attr, key in (("translations", "translation"), ("scales", "scale"))
            if entry.get(key) is not None
        }
        return Track(name, np.array(times, dtype=np.float64), rotations, **extra)
    except FormatError:
        raise
    except ValueError as exc:
        raise FormatError(f"{where}: {exc}") from None


def loads(text: str, source: str = "<string>") -> list[Track]:
    """Tracks from JSON text; errors name ``source`` and the JSON path of the bad value."""
    try:
        doc = json.loads(text, parse_constant=lambda c: math.nan)
    except json.JSONDecodeError as exc:
        raise FormatError(f"{source}, line {exc.lineno}: invalid JSON ({exc.msg})") from None
    if not isinstance(doc, dict):
        raise FormatError(f"{source}: the top level must be a JSON object")
    if "tracks" in doc:
        entries = doc["tracks"]
        if not isinstance(entries, list) or not entries:
            raise FormatError(f"{source}: 'tracks' must be a non-empty list")
        return [_track(e, f"{source}: tracks[{i}]") for i, e in enumerate(entries)]
    return [_track(doc, source)]


def read(path: str | os.PathLike) -> list[Track]:
    """Tracks from a JSON keyframe file (schema in the module docstring)."""
    return loads(read_text(path), str(path))


def dumps(tracks: list[Track], rotation: str = "quat", sequence: str = "", degrees=False) -> str:
    """JSON text for ``tracks`` with rotations written as ``rotation``."""
    out = []
    for tr in tracks:
        spec: dict[str, Any] = {"type": rotation}
        if rotation == "euler":
            spec["sequence"] = sequence
        if rotation in ("euler", "rotvec"):
            spec["degrees"] = bool(degrees)
        values = from_rotation(tr.rotations, rotation, sequence, degrees)
        if rotation == "matrix":
            values = values.reshape(-1, 3, 3)
        spec["values"] = values.tolist()
        entry: dict[str, Any] = {"name": tr.name, "times": tr.times.tolist(), "rotation": spec}
        if tr.translations is not None:
            entry["translation"] = tr.translations.tolist()
        if tr.scales is not None:
            entry["scale"] = tr.scales.tolist()
        out.append(entry)
    return _pretty({"format": FORMAT, "version": 1, "tracks": out}) + "\n"


def _pretty(obj: Any, indent: str = "") -> str:
    """JSON with one key per line: objects and lists of lists are spread out, lists of
    numbers stay on one line (so a file reads as a table of keys)."""
    inner = indent + "  "
    if isinstance(obj, dict):
        items = [f"{inner}{json.dumps(k)}: {_pretty(v, inner)}" for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    if isinstance(obj, list) and obj and isinstance(obj[0], (list, dict)):
        return "[\n" + ",\n".join(inner + _pretty(v, inner) for v in obj) + "\n" + indent + "]"
    return json.dumps(obj)


def write(path: str | os.PathLike, tracks: list[Track], **options) -> None:
    """Write ``tracks`` as JSON (atomically); ``options`` as for :func:`dumps`."""
    text = dumps(tracks, **options)
    with atomic_output(path) as handle:
        handle.write(text)
