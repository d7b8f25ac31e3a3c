"""The readers' contract, shared by the atheris harness (fuzz_parsers.py) and the
regression test that replays fuzz/regressions/parsers/: any bytes give tracks with finite
numbers or a FormatError; any other exception is a bug. Reading never opens a file outside
the input's folder (glTF buffer and image URIs: absolute paths, ``../``, ``/dev/zero``), and
a BVH/CSV size field (``Frames:``, ``CHANNELS``, header width) never costs more memory than
the bytes present justify (the fuzzer runs under ``-rss_limit_mb``).

The first byte picks the format (0 JSON, 1 CSV, 2 BVH, 3 GLB, 4 glTF, 5 BVH read leniently),
the rest is the file.
"""

from __future__ import annotations

import os
import sys
import tempfile
import warnings

import numpy as np

from quatkit.io import FormatError, bvh, gltf, keyframes_csv, keyframes_json

TMP = os.path.realpath(tempfile.mkdtemp(prefix="quatkit-fuzz-"))

# Opens made while a reader runs; the audit hook stays installed (hooks cannot be removed)
# but records only while _WATCH holds a list.
_WATCH: list | None = None
_ALLOWED = tuple(
    os.path.realpath(p) + os.sep for p in {sys.prefix, sys.base_prefix, sys.exec_prefix}
) + ("/proc/", "/dev/null")


def _hook(event, args):
    if _WATCH is not None and event == "open" and args and isinstance(args[0], (str, bytes)):
        _WATCH.append(os.fsdecode(args[0]))


sys.addaudithook(_hook)


def _check_opens(opened: list) -> None:
    for p in opened:
        real = os.path.realpath(os.path.join(TMP, p))
        if real.startswith(TMP + os.sep) or real.startswith(_ALLOWED) or real == "/dev/null":
            continue
        raise AssertionError(f"a reader opened {p!r}, outside the input's folder")


def _check_tracks(tracks):
    for tr in tracks:
        assert np.all(np.isfinite(tr.times)) and np.all(np.diff(tr.times) > 0)
        q = tr.rotations.as_quat()
        assert np.all(np.isfinite(q)) and np.allclose(np.linalg.norm(q, axis=-1), 1)
        for extra in (tr.translations, tr.scales):
            assert extra is None or np.all(np.isfinite(extra))


def check_input(data: bytes) -> None:
    global _WATCH
    if not data:
        return
    kind, body = data[0] % 6, data[1:]
    _WATCH = []
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", bvh.LenientWarning)
            _check(kind, body)
    finally:
        opened, _WATCH = _WATCH, None
    _check_opens(opened)


def _check(kind: int, body: bytes) -> None:
    try:
        if kind == 0:
            _check_tracks(keyframes_json.loads(body.decode("utf-8", "replace"), "f.json"))
        elif kind == 1:
            _check_tracks(keyframes_csv.loads(body.decode("utf-8", "replace"), "f.csv"))
        elif kind in (2, 5):
            clip = bvh.loads(body.decode("utf-8", "replace"), "f.bvh", strict=kind == 2)
            # the declared count never outgrows the values present
            assert clip.frames.size <= len(body)
            assert np.all(np.isfinite(clip.frames))
            _check_tracks(clip.tracks(progress_bar=False))
        else:
            path = os.path.join(TMP, "f.glb" if kind == 3 else "f.gltf")
            with open(path, "wb") as handle:
                handle.write(body)
            doc = gltf.read(path)
            for anim in doc.animations:
                for ch in anim.channels:
                    assert np.all(np.isfinite(ch.values)) and np.all(np.isfinite(ch.times))
                    mid = (ch.times[:-1] + ch.times[1:]) / 2 if len(ch.times) > 1 else ch.times
                    assert np.all(np.isfinite(ch.evaluate(mid)))
            if doc.animations and any(c.path == "rotation" for c in doc.animations[0].channels):
                _check_tracks(doc.tracks())
    except FormatError:
        pass
