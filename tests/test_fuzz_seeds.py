"""The parser fuzzer's seeds (fuzz/python/make_seeds.py: size fields of BVH and CSV, buffer,
URI and stride fields of glTF) all keep the contract of fuzz/python/parser_contract.py, and
the contract's own checks fire when they should."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

FUZZ = Path(__file__).resolve().parents[1] / "fuzz" / "python"
sys.path.insert(0, str(FUZZ))

import parser_contract  # noqa: E402


@pytest.fixture(scope="module")
def seeds(tmp_path_factory):
    out = tmp_path_factory.mktemp("seeds")
    subprocess.run(
        [sys.executable, str(FUZZ / "make_seeds.py"), str(out)], check=True, capture_output=True
    )
    return sorted(out.iterdir())


def test_seeds_cover_the_size_and_path_fields(seeds):
    names = {p.name for p in seeds}
    for expected in (
        "bvh-frames-huge",
        "bvh-frames-short",
        "bvh-channels-zero",
        "csv-wide",
        "gltf-stride",
        "gltf-offset",
        "gltf-uri-parent",
        "gltf-uri-absolute",
    ):
        assert expected in names


def test_every_seed_keeps_the_contract(seeds):
    for path in seeds:
        parser_contract.check_input(path.read_bytes())  # raises on a broken contract


def test_contract_flags_an_open_outside_the_folder():
    with pytest.raises(AssertionError, match="outside the input's folder"):
        parser_contract._check_opens(["/etc/passwd"])
    with pytest.raises(AssertionError, match="outside"):
        parser_contract._check_opens(["../secret.bin"])
    parser_contract._check_opens([str(Path(parser_contract.TMP) / "f.gltf"), "buf.bin"])


def test_contract_flags_frames_beyond_the_bytes(monkeypatch):
    """A reader that allocated from the declared count would break the frames-vs-bytes check."""
    import numpy as np

    from quatkit.io import bvh

    real = bvh.loads

    def inflated(text, source, strict=True):
        clip = real(text, source, strict=strict)
        clip.frames = np.zeros((10_000, clip.frames.shape[1]))
        return clip

    monkeypatch.setattr(bvh, "loads", inflated)
    text = "HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 1 Zrotation } MOTION Frames: 1 Frame Time: 1 0"
    with pytest.raises(AssertionError):
        parser_contract.check_input(b"\x02" + text.encode())
