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
print(f"seeds in {out}")
