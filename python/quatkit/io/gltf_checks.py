"""Structural validation of glTF 2.0 files: what the official glTF validator reports as
errors for buffers, accessors, nodes and animations, and what a writer can get wrong.

Checked (the container and structure by :func:`quatkit.io.gltf.check_structure`, the rest
here): asset version; GLB header and chunk lengths; buffer byte lengths against their data
and safe buffer URIs; buffer views inside their buffer with a legal ``byteStride`` (4 to
252, a multiple of 4); accessors with a valid componentType, type, count, normalized flag,
component alignment and every element inside their buffer view, min/max of the right
length and, where present, equal to the data (exactly, as float32); node children that
exist, with one parent each and no cycles; scenes naming existing root nodes. Animations:
channels with existing samplers and nodes, a known path, one channel per node and path;
sampler inputs that are float SCALAR accessors, not normalized, with min and max present
and matching the times, non-negative and strictly increasing; outputs with the count the
interpolation needs (×3 for CUBICSPLINE, which needs two keys or more), the type the path
needs and a componentType the path allows (translation and scale float only; rotation and
weights float or normalized integers); weights counts that are a multiple of the morph
targets of the node's mesh; unit rotation quaternions (to 5e-4) at the keys.

Returns a list of problems (empty: valid), each naming the object, e.g.
``"animations[0].samplers[1]: input times not strictly increasing at key 4"``.

Examples
--------
>>> import tempfile, pathlib
>>> from quatkit import Rotation
>>> from quatkit.io import gltf
>>> from quatkit.io.gltf_checks import validate
>>> from quatkit.tracks import Track
>>> path = pathlib.Path(tempfile.mkdtemp()) / "ok.glb"
>>> gltf.write_tracks(path, [Track("a", [0, 1], Rotation.from_rotvec([[0, 0, 0], [1, 0, 0]]))])
>>> validate(path)
[]
>>> _ = path.write_bytes(path.read_bytes()[:-8])
>>> validate(path)[0].split(",")[0]
'not a readable glTF file (GLB header says 632 bytes'
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from ._common import FormatError
from .gltf import (
    PATH_COMPONENTS,
    PATH_WIDTH,
    WIDTHS,
    Buffers,
    check_structure,
    decode_accessor,
    load_document,
)

UNIT_TOLERANCE = 5e-4


def _check_bounds(doc: dict[str, Any], buffers: Buffers, i: int, problems: list[str]) -> None:
    """min/max of the right length and, where given, equal to the data as float32."""
    acc = doc["accessors"][i]
    where = f"accessors[{i}]"
    width = WIDTHS[acc["type"]]
    for bound in ("min", "max"):
        value = acc.get(bound)
        if value is not None and len(value) != width:
            problems.append(
                f"{where}: {bound} has {len(value)} entries, {acc['type']} needs {width}"
            )
            return
    if acc.get("min") is None or acc.get("max") is None or "sparse" in acc:
        return
    try:
        data = decode_accessor(doc, buffers, i, "file")
    except FormatError as exc:
        problems.append(f"{where}: {str(exc).split(': ', 2)[-1]}")
        return
    if acc["componentType"] == 5126:
        # The validator compares the stored float32 values with the declared bounds.
        lo = np.float32(acc["min"]).astype(np.float64)
        hi = np.float32(acc["max"]).astype(np.float64)
        if not np.array_equal(lo, data.min(axis=0)) or not np.array_equal(hi, data.max(axis=0)):
            problems.append(
                f"{where}: min/max {acc['min']}/{acc['max']} do not match the data "
                f"({data.min(axis=0).tolist()}/{data.max(axis=0).tolist()})"
            )


def _check_nodes(doc: dict[str, Any], problems: list[str]) -> None:
    """Scenes list root nodes only (one parent per node and no cycles are structural)."""
    children = {c for node in doc.get("nodes", []) for c in node.get("children", [])}
    for s, scene in enumerate(doc.get("scenes", [])):
        for node in scene.get("nodes", []):
            if node in children:
                problems.append(f"scenes[{s}]: node {node} is not a root")


def _morph_targets(doc: dict[str, Any], node: int) -> int:
    """Morph targets of the node's mesh (0: none or no mesh)."""
    mesh = doc["nodes"][node].get("mesh")
    meshes = doc.get("meshes", [])
    if not isinstance(mesh, int) or not 0 <= mesh < len(meshes):
        return 0
    prims = meshes[mesh].get("primitives") or [{}]
    return len(prims[0].get("targets") or [])


def _check_animation(doc: dict[str, Any], buffers: Buffers, a: int, problems: list[str]) -> None:
    anim = doc["animations"][a]
    accessors = doc.get("accessors", [])
    where = f"animations[{a}]"
    if not anim.get("channels"):
        problems.append(f"{where}: no channels")
    pointer_ok = "KHR_animation_pointer" in (doc.get("extensionsUsed") or [])
    targets = set()
    for c, ch in enumerate(anim.get("channels", [])):
        cw = f"{where}.channels[{c}]"
        path, node = ch["target"]["path"], ch["target"].get("node")
        if path == "pointer" and pointer_ok:
            continue
        if path not in PATH_COMPONENTS:
            problems.append(f"{cw}: target path {path!r} not allowed")
            continue
        if node is None:
            continue
        if (node, path) in targets:
            problems.append(f"{cw}: a second channel for node {node} {path}")
        targets.add((node, path))
        s = anim["samplers"][ch["sampler"]]
        sw = f"{where}.samplers[{ch['sampler']}]"
        interp = s.get("interpolation", "LINEAR")
        inp, out = accessors[s["input"]], accessors[s["output"]]
        if inp["componentType"] != 5126 or inp["type"] != "SCALAR" or inp.get("normalized"):
            problems.append(f"{sw}: input must be a float SCALAR accessor (not normalized)")
            continue
        if inp.get("min") is None or inp.get("max") is None:
            problems.append(f"{sw}: input accessor {s['input']} lacks min and max")
        kind = out["componentType"]
        if kind not in PATH_COMPONENTS[path] or (kind != 5126 and not out.get("normalized")):
            problems.append(f"{sw}: output componentType {kind} not allowed for path {path!r}")
            continue
        try:
            t = decode_accessor(doc, buffers, s["input"], "file")[:, 0]
            v = decode_accessor(doc, buffers, s["output"], "file")
        except FormatError as exc:
            problems.append(f"{sw}: {str(exc).split(': ', 2)[-1]}")
            continue
        if inp.get("min") is not None and inp.get("max") is not None:
            lo, hi = np.float32(inp["min"][0]), np.float32(inp["max"][0])
            if lo != np.float32(t.min()) or hi != np.float32(t.max()):
                problems.append(
                    f"{sw}: input min/max {inp['min']}/{inp['max']} do not match the times"
                )
        bad = np.flatnonzero(np.diff(t) <= 0)
        if bad.size:
            problems.append(f"{sw}: input times not strictly increasing at key {bad[0] + 1}")
        if t.min() < 0:
            problems.append(f"{sw}: negative input time {t.min()}")
        per_key = 3 if interp == "CUBICSPLINE" else 1
        if per_key == 3 and len(t) < 2:
            problems.append(f"{sw}: CUBICSPLINE needs at least 2 keys, has {len(t)}")
        if path == "weights":
            targets_n = _morph_targets(doc, node)
            if out["type"] != "SCALAR" or v.shape[0] % (len(t) * per_key):
                problems.append(f"{sw}: {v.shape[0]} weights do not fit {len(t)} keys")
            elif targets_n and v.shape[0] != len(t) * per_key * targets_n:
                problems.append(
                    f"{sw}: {v.shape[0]} weights, {len(t)} keys x {per_key} x {targets_n} "
                    "morph targets needed"
                )
            continue
        if WIDTHS[out["type"]] != PATH_WIDTH[path]:
            problems.append(f"{sw}: output type {out['type']} does not fit path {path!r}")
            continue
        if v.shape[0] != len(t) * per_key:
            problems.append(
                f"{sw}: output has {v.shape[0]} elements, {len(t)} keys with {interp} need "
                f"{len(t) * per_key}"
            )
            continue
        if path == "rotation":
            keys = v.reshape(len(t), per_key, 4)[:, per_key // 2]
            off = np.abs(np.linalg.norm(keys, axis=1) - 1)
            worst = int(np.argmax(off))
            if off[worst] > UNIT_TOLERANCE:
                problems.append(
                    f"{sw}: rotation key {worst} is not a unit quaternion (| |q| - 1 | = "
                    f"{off[worst]:.2e})"
                )


def validate(path: str | os.PathLike[str]) -> list[str]:
    """Problems found in the glTF file at ``path`` (an empty list when it is valid).

    Parameters
    ----------
    path : str or path-like
        A ``.gltf`` or ``.glb`` file.

    Returns
    -------
    list of str
        One line per problem, naming the object (``accessors[3]``,
        ``animations[0].samplers[1]``...); empty when the file is valid.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from quatkit.io.gltf_checks import validate
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "bad.gltf"
    >>> _ = path.write_text('{"asset": {"version": "2.0"}, "nodes": [{"children": [5]}]}')
    >>> validate(path)
    ['nodes[0]: child 5 does not exist']
    """
    try:
        doc, blob = load_document(path)
    except FormatError as exc:
        return [str(exc).split(": ", 1)[-1]]
    problems = check_structure(doc, None if blob is None else len(blob))
    if problems:
        return problems
    if doc["asset"]["version"] != "2.0":
        problems.append(f"asset.version is {doc['asset']['version']!r}, not '2.0'")
    buffers = Buffers(doc, Path(path).parent, str(path), blob)
    for b in range(len(buffers)):
        try:
            buffers[b]
        except FormatError as exc:
            problems.append(str(exc).split(": ", 1)[-1])
    if problems:
        return problems
    for i in range(len(doc.get("accessors", []))):
        _check_bounds(doc, buffers, i, problems)
    _check_nodes(doc, problems)
    for a in range(len(doc.get("animations", []))):
        _check_animation(doc, buffers, a, problems)
    return problems
