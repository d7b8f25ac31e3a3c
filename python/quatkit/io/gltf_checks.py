"""Structural validation of glTF 2.0 files: the specification's rules on buffers, buffer
views, accessors, nodes and animations that a writer can get wrong.

Checked: asset version; buffer byte lengths against their data; buffer views inside their
buffer; accessors inside their buffer view with a valid componentType, type, count and
component alignment, and min/max of the right length; node children that exist, with one
parent each and no cycles; scenes naming existing nodes; animation channels with existing
samplers and nodes, a known path, one channel per node and path; sampler inputs that are
float SCALAR accessors with min and max matching the data and strictly increasing times;
outputs with the count the interpolation needs (×3 for CUBICSPLINE) and the type the path
needs; unit rotation quaternions (to 5e-4, as a float32 writer achieves easily).

Returns a list of problems (empty: valid), each naming the object, e.g.
``"animations[0].samplers[1]: input times not strictly increasing at key 4"``.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path

import numpy as np

from ._common import FormatError
from .gltf import COMPONENTS, PATH_WIDTH, WIDTHS, _buffers, _pygltflib, accessor_array

UNIT_TOLERANCE = 5e-4


def _check_accessor(gltf, buffers, i: int, problems: list[str]) -> None:
    acc = gltf.accessors[i]
    where = f"accessors[{i}]"
    if acc.componentType not in (*COMPONENTS, 5125):
        problems.append(f"{where}: componentType {acc.componentType} not allowed")
        return
    if acc.type not in WIDTHS:
        problems.append(f"{where}: type {acc.type!r} not allowed")
        return
    if not isinstance(acc.count, int) or acc.count < 1:
        problems.append(f"{where}: count must be >= 1")
    width = WIDTHS[acc.type]
    for bound in ("min", "max"):
        value = getattr(acc, bound)
        if value and len(value) != width:
            problems.append(f"{where}: {bound} has {len(value)} entries, {acc.type} needs {width}")
    if acc.bufferView is not None:
        if not 0 <= acc.bufferView < len(gltf.bufferViews):
            problems.append(f"{where}: bufferView {acc.bufferView} does not exist")
            return
        try:
            accessor_array(gltf, buffers, i, "file")
        except FormatError as exc:
            message = str(exc).split(": ", 2)[-1]
            if "must be normalized" not in message:
                problems.append(f"{where}: {message}")


def _check_nodes(gltf, problems: list[str]) -> None:
    parent: dict[int, int] = {}
    n = len(gltf.nodes)
    for i, node in enumerate(gltf.nodes):
        for c in node.children or []:
            if not 0 <= c < n:
                problems.append(f"nodes[{i}]: child {c} does not exist")
            elif c in parent:
                problems.append(f"nodes[{c}]: has two parents ({parent[c]} and {i})")
            else:
                parent[c] = i
    for i in range(n):
        seen, j = set(), i
        while j in parent:
            if j in seen:
                problems.append(f"nodes[{i}]: the hierarchy has a cycle")
                break
            seen.add(j)
            j = parent[j]
    for s, scene in enumerate(gltf.scenes):
        for node in scene.nodes or []:
            if not 0 <= node < n:
                problems.append(f"scenes[{s}]: node {node} does not exist")
            elif node in parent:
                problems.append(f"scenes[{s}]: node {node} is not a root")


def _check_animation(gltf, buffers, a: int, problems: list[str]) -> None:
    anim = gltf.animations[a]
    where = f"animations[{a}]"
    if not anim.channels:
        problems.append(f"{where}: no channels")
    targets = set()
    for c, ch in enumerate(anim.channels):
        cw = f"{where}.channels[{c}]"
        if not isinstance(ch.sampler, int) or not 0 <= ch.sampler < len(anim.samplers):
            problems.append(f"{cw}: sampler {ch.sampler} does not exist")
            continue
        path = ch.target.path if ch.target else None
        node = ch.target.node if ch.target else None
        if path not in (*PATH_WIDTH, "weights"):
            problems.append(f"{cw}: target path {path!r} not allowed")
            continue
        if node is None or not 0 <= node < len(gltf.nodes):
            problems.append(f"{cw}: target node {node} does not exist")
            continue
        if (node, path) in targets:
            problems.append(f"{cw}: a second channel for node {node} {path}")
        targets.add((node, path))
        s = anim.samplers[ch.sampler]
        sw = f"{where}.samplers[{ch.sampler}]"
        interp = s.interpolation or "LINEAR"
        if interp not in ("STEP", "LINEAR", "CUBICSPLINE"):
            problems.append(f"{sw}: interpolation {interp!r} not allowed")
            continue
        n_acc = len(gltf.accessors)
        if not (0 <= s.input < n_acc and 0 <= s.output < n_acc):
            problems.append(f"{sw}: input or output accessor does not exist")
            continue
        inp = gltf.accessors[s.input]
        if inp.componentType != 5126 or inp.type != "SCALAR":
            problems.append(f"{sw}: input must be a float SCALAR accessor")
            continue
        if not inp.min or not inp.max:
            problems.append(f"{sw}: input accessor {s.input} lacks min and max")
        try:
            t = accessor_array(gltf, buffers, s.input, "file")[:, 0]
            v = accessor_array(gltf, buffers, s.output, "file")
        except FormatError as exc:
            problems.append(f"{sw}: {str(exc).split(': ', 2)[-1]}")
            continue
        if (
            inp.min
            and inp.max
            and (
                not np.isclose(inp.min[0], t.min(), rtol=1e-6, atol=0)
                or not np.isclose(inp.max[0], t.max(), rtol=1e-6, atol=0)
            )
        ):
            problems.append(f"{sw}: input min/max {inp.min}/{inp.max} do not match the times")
        bad = np.flatnonzero(np.diff(t) <= 0)
        if bad.size:
            problems.append(f"{sw}: input times not strictly increasing at key {bad[0] + 1}")
        if t.size and t.min() < 0:
            problems.append(f"{sw}: negative input time {t.min()}")
        per_key = 3 if interp == "CUBICSPLINE" else 1
        if path == "weights":
            if v.shape[0] % (len(t) * per_key):
                problems.append(f"{sw}: {v.shape[0]} weights do not fit {len(t)} keys")
            continue
        out_acc = gltf.accessors[s.output]
        if WIDTHS[out_acc.type] != PATH_WIDTH[path]:
            problems.append(f"{sw}: output type {out_acc.type} does not fit path {path!r}")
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


def validate(path: str | os.PathLike) -> list[str]:
    """Problems found in the glTF file at ``path`` (an empty list when it is valid)."""
    pygltflib = _pygltflib()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            gltf = pygltflib.GLTF2().load(str(path))
    except Exception as exc:  # a file pygltflib cannot parse
        return [f"cannot be parsed ({type(exc).__name__}: {exc})"]
    problems: list[str] = []
    if str(getattr(gltf.asset, "version", "")) != "2.0":
        problems.append(f"asset.version is {gltf.asset.version!r}, not '2.0'")
    try:
        buffers = _buffers(gltf, Path(path))
    except FormatError as exc:
        return problems + [str(exc).split(": ", 1)[-1]]
    for v, view in enumerate(gltf.bufferViews):
        b = view.buffer or 0
        if not 0 <= b < len(gltf.buffers):
            problems.append(f"bufferViews[{v}]: buffer {b} does not exist")
        elif (view.byteOffset or 0) + (view.byteLength or 0) > (gltf.buffers[b].byteLength or 0):
            problems.append(f"bufferViews[{v}]: runs past the end of buffers[{b}]")
        if view.byteStride is not None and not (
            4 <= view.byteStride <= 252 and view.byteStride % 4 == 0
        ):
            problems.append(f"bufferViews[{v}]: byteStride {view.byteStride} not allowed")
    for i in range(len(gltf.accessors)):
        _check_accessor(gltf, buffers, i, problems)
    _check_nodes(gltf, problems)
    for a in range(len(gltf.animations)):
        _check_animation(gltf, buffers, a, problems)
    return problems
