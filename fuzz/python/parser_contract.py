"""The readers' contract, shared by the atheris harness (fuzz_parsers.py) and the
regression test that replays fuzz/regressions/parsers/: any bytes give tracks with finite
numbers or a FormatError; any other exception is a bug.

The first byte picks the format (0 JSON, 1 CSV, 2 BVH, 3 GLB, 4 glTF), the rest is the file.
"""

from __future__ import annotations

import os
import tempfile

import numpy as np

from quatkit.io import FormatError, bvh, gltf, keyframes_csv, keyframes_json

TMP = tempfile.mkdtemp(prefix="quatkit-fuzz-")


def _check_tracks(tracks):
    for tr in tracks:
        assert np.all(np.isfinite(tr.times)) and np.all(np.diff(tr.times) > 0)
        q = tr.rotations.as_quat()
        assert np.all(np.isfinite(q)) and np.allclose(np.linalg.norm(q, axis=-1), 1)
        for extra in (tr.translations, tr.scales):
            assert extra is None or np.all(np.isfinite(extra))


def check_input(data: bytes) -> None:
    if not data:
        return
    kind, body = data[0] % 5, data[1:]
    try:
        if kind == 0:
            _check_tracks(keyframes_json.loads(body.decode("utf-8", "replace"), "f.json"))
        elif kind == 1:
            _check_tracks(keyframes_csv.loads(body.decode("utf-8", "replace"), "f.csv"))
        elif kind == 2:
            clip = bvh.loads(body.decode("utf-8", "replace"), "f.bvh")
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
