"""Writes valid seed inputs for fuzz_parsers.py (one per format, first byte = the format)."""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests"))

import pipeline_files as pf  # noqa: E402

out = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).parent / "seeds")
out.mkdir(parents=True, exist_ok=True)
(out / "json").write_bytes(b"\0" + pf.keys_json().encode())
csv = "track,time,qx,qy,qz,qw,tx,ty,tz\na,0,0,0,0,1,0,0,0\na,1,0,0,1,0,1,2,3\nb,0,0,1,0,0,0,0,0\n"
(out / "csv").write_bytes(b"\1" + csv.encode())
(out / "bvh").write_bytes(b"\2" + pf.bvh_text(4).encode())
tmp = Path(tempfile.mkdtemp())
pf.gltf_clip(tmp / "c.glb")
pf.gltf_clip(tmp / "c.gltf", "CUBICSPLINE", keys=3)
(out / "glb").write_bytes(b"\3" + (tmp / "c.glb").read_bytes())
(out / "gltf").write_bytes(b"\4" + (tmp / "c.gltf").read_bytes())

# Size fields: counts that disagree with the bytes present, wide headers, strides, offsets,
# URIs. The fuzzer mutates these numbers; the dictionary (parsers.dict) supplies the words.
hier = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\n"
(out / "bvh-frames-huge").write_bytes(
    b"\2" + (hier + "MOTION\nFrames: 100000000\nFrame Time: 0.0333333\n0 0 0\n").encode()
)
(out / "bvh-frames-short").write_bytes(
    b"\5" + (hier + "MOTION\nFrames: 3069\nFrame Time: 0.01\n0 0 0\n1 2 3\n").encode()
)
(out / "bvh-channels-zero").write_bytes(
    b"\2"
    + hier.replace("3 Zrotation Xrotation Yrotation", "0").encode()
    + b"MOTION\nFrames: 99999999\nFrame Time: 1e308\n"
)
wide = ",".join(f"c{k}" for k in range(2000))
(out / "csv-wide").write_bytes(
    b"\1" + f"time,qx,qy,qz,qw,{wide}\n0,0,0,0,1{',0' * 2000}\n".encode()
)
(out / "csv-rows").write_bytes(
    b"\1" + ("time,qw,qx,qy,qz\n" + "".join(f"{k},1,0,0,0\n" for k in range(50))).encode()
)


def _gltf_with(buffer: dict, view: dict, accessor: dict) -> bytes:
    import json

    doc = {
        "asset": {"version": "2.0"},
        "nodes": [{"name": "n"}],
        "buffers": [buffer],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48, **view}],
        "accessors": [
            {
                "bufferView": 0,
                "componentType": 5126,
                "count": 2,
                "type": "SCALAR",
                "min": [0],
                "max": [1],
            },
            {
                "bufferView": 0,
                "byteOffset": 8,
                "componentType": 5126,
                "count": 2,
                "type": "VEC4",
                **accessor,
            },
        ],
        "animations": [
            {
                "samplers": [{"input": 0, "output": 1, "interpolation": "LINEAR"}],
                "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}],
            }
        ],
    }
    return b"\4" + json.dumps(doc).encode()


import base64  # noqa: E402
import struct  # noqa: E402

blob = struct.pack("<12f", 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0)
data_uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
(out / "gltf-stride").write_bytes(
    _gltf_with({"uri": data_uri, "byteLength": 48}, {"byteStride": 16}, {})
)
(out / "gltf-offset").write_bytes(
    _gltf_with({"uri": data_uri, "byteLength": 48}, {}, {"byteOffset": -8, "count": 1000000000000})
)
(out / "gltf-uri-parent").write_bytes(
    _gltf_with({"uri": "../secret.bin", "byteLength": 48}, {}, {})
)
(out / "gltf-uri-absolute").write_bytes(_gltf_with({"uri": "/dev/zero", "byteLength": 48}, {}, {}))
(out / "gltf-uri-relative").write_bytes(_gltf_with({"uri": "buf.bin", "byteLength": 48}, {}, {}))
print(f"seeds in {out}")
