"""glTF 2.0 animations (``.gltf`` and ``.glb``) through pygltflib (extra ``gltf``).

Reading gives a :class:`Document`: the pygltflib object plus every animation's channels as
arrays (:class:`Channel`: the target node and path, the sampler's times, values and
interpolation). :meth:`Channel.evaluate` samples a channel exactly as the specification
says (STEP holds, LINEAR slerps rotations and lerps the rest, CUBICSPLINE evaluates the
Hermite form with tangents scaled by the key interval and normalizes rotations).

:func:`resample` rebuilds every animation at a new frame rate — with the file's own
samplers (``method="native"``) or by re-splining the keys with a :data:`quatkit.tracks.METHODS`
method — and :func:`write` stores the document with the new animations, keeping the
nodes, meshes and everything else (buffers are merged into one). :func:`from_tracks` makes
a new document, one node per track. Written files pass :func:`quatkit.io.gltf_checks.validate`.
"""

from __future__ import annotations

import base64
import copy
import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np

from .._progress import progress
from ..interpolate import GltfSampler
from ..rotation import Rotation
from ..tracks import Track, _vector_curve, check_method, curve, sample_times
from ._common import FormatError, atomic_output

#: componentType -> (numpy dtype, divisor of the normalized form)
COMPONENTS = {
    5120: (np.int8, 127.0),
    5121: (np.uint8, 255.0),
    5122: (np.int16, 32767.0),
    5123: (np.uint16, 65535.0),
    5126: (np.float32, None),
}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
PATH_WIDTH = {"rotation": 4, "translation": 3, "scale": 3}


def _pygltflib():
    try:
        import pygltflib
    except ImportError as exc:  # pragma: no cover - exercised without the extra
        raise ImportError("glTF support needs pygltflib: pip install 'quatkit[gltf]'") from exc
    return pygltflib


@dataclass
class Channel:
    """One animated property: node ``node``'s ``path`` over ``times``.

    ``values`` has shape ``(n, width)``; for CUBICSPLINE ``(n, 3, width)`` holding
    (in-tangent, value, out-tangent) per key as glTF stores them.
    """

    node: int
    path: str
    times: np.ndarray
    values: np.ndarray
    interpolation: str = "LINEAR"

    @property
    def key_values(self) -> np.ndarray:
        """The values at the keys (the middle element of CUBICSPLINE triples)."""
        return self.values[:, 1] if self.interpolation == "CUBICSPLINE" else self.values

    def evaluate(self, t: np.ndarray) -> np.ndarray:
        """Values at times ``t`` (clamped to the key range) by the specification's rules."""
        t = np.clip(np.asarray(t, dtype=np.float64), self.times[0], self.times[-1])
        if len(self.times) == 1:
            return np.repeat(self.key_values, len(t), axis=0)
        if self.path == "rotation":
            return GltfSampler(self.times, self.values, self.interpolation)(t).as_quat()
        if self.interpolation != "CUBICSPLINE":
            # STEP holds, LINEAR lerps: the "step" and "slerp" rules of the vector curve.
            rule = "step" if self.interpolation == "STEP" else "slerp"
            return _vector_curve(self.times, self.values, rule, t)
        k = np.clip(np.searchsorted(self.times, t, side="right") - 1, 0, len(self.times) - 2)
        h = (self.times[k + 1] - self.times[k])[:, None]
        u = (t - self.times[k])[:, None] / h
        u2, u3 = u * u, u * u * u
        v = self.values
        return (
            (2 * u3 - 3 * u2 + 1) * v[k, 1]
            + (u3 - 2 * u2 + u) * h * v[k, 2]
            + (-2 * u3 + 3 * u2) * v[k + 1, 1]
            + (u3 - u2) * h * v[k + 1, 0]
        )

    def resample(self, t: np.ndarray, method: str = "native") -> Channel:
        """This channel sampled at times ``t``: by its own sampler (``"native"``) or by
        re-interpolating its keys with ``method``; the result is LINEAR (STEP for ``step``)."""
        if method == "native":
            values = self.evaluate(t)
        elif self.path == "rotation" and len(self.times) > 1:
            keys = Rotation.from_quat(self.key_values)
            values = curve(self.times, keys, method)(np.clip(t, *self.times[[0, -1]])).as_quat()
        elif len(self.times) > 1:
            check_method(method)
            values = _vector_curve(self.times, self.key_values, method, t)
        else:
            values = np.repeat(self.key_values, len(t), axis=0)
        interpolation = "STEP" if method == "step" else "LINEAR"
        return Channel(self.node, self.path, np.asarray(t, dtype=np.float64), values, interpolation)


@dataclass
class Animation:
    """A named set of channels (one glTF animation)."""

    name: str
    channels: list[Channel] = field(default_factory=list)

    @property
    def span(self) -> tuple[float, float]:
        return (
            min(float(c.times[0]) for c in self.channels),
            max(float(c.times[-1]) for c in self.channels),
        )


@dataclass
class Document:
    """A glTF file: the pygltflib object, the source path and the decoded animations."""

    gltf: object
    path: str
    animations: list[Animation]

    def node_name(self, index: int) -> str:
        name = self.gltf.nodes[index].name
        return name if name else f"node{index}"

    def tracks(self, animation: int = 0) -> list[Track]:
        """One :class:`Track` per rotation channel of ``animation``: the key rotations, plus
        the node's translation and scale channels when they share the rotation's times."""
        if not self.animations:
            raise FormatError(f"{self.path}: the file has no animations")
        if not 0 <= animation < len(self.animations):
            raise FormatError(f"{self.path}: no animation {animation}")
        anim = self.animations[animation]
        out = []
        for ch in anim.channels:
            if ch.path != "rotation":
                continue
            extra = {}
            for other in anim.channels:
                if other.node == ch.node and other.path in ("translation", "scale"):
                    if other.times.shape == ch.times.shape and np.allclose(other.times, ch.times):
                        extra[other.path + "s"] = other.key_values
            meta = {"node": ch.node, "interpolation": ch.interpolation}
            rot = Rotation.from_quat(ch.key_values)
            out.append(Track(self.node_name(ch.node), ch.times, rot, meta=meta, **extra))
        if not out:
            raise FormatError(f"{self.path}: animation {animation} has no rotation channel")
        return out


def _buffers(gltf, path: Path) -> list[bytes]:
    """The bytes of every buffer: the GLB chunk, a data URI or a file beside ``path``."""
    out = []
    for i, buf in enumerate(gltf.buffers):
        where = f"{path}: buffers[{i}]"
        if buf.uri is None:
            blob = gltf.binary_blob()
            if blob is None:
                raise FormatError(f"{where} has no uri and the file has no binary chunk")
            data = bytes(blob)
        elif buf.uri.startswith("data:"):
            try:
                data = base64.b64decode(buf.uri.split(",", 1)[1], validate=True)
            except (IndexError, ValueError):
                raise FormatError(f"{where}: malformed data URI") from None
        else:
            file = path.parent / buf.uri
            try:
                data = file.read_bytes()
            except OSError:
                raise FormatError(f"{where}: cannot read {file}") from None
        if buf.byteLength is None or len(data) < buf.byteLength:
            raise FormatError(f"{where}: holds {len(data)} bytes, byteLength says {buf.byteLength}")
        out.append(data)
    return out


def accessor_array(gltf, buffers: list[bytes], index: int, source: str) -> np.ndarray:
    """Accessor ``index`` as a float64 array ``(count, width)``, bounds-checked; normalized
    integers are mapped to [-1, 1] / [0, 1] as the specification says."""
    where = f"{source}: accessors[{index}]"
    if not isinstance(index, int) or not 0 <= index < len(gltf.accessors):
        raise FormatError(f"{source}: accessor {index} does not exist")
    acc = gltf.accessors[index]
    if acc.componentType not in COMPONENTS:
        raise FormatError(f"{where}: componentType {acc.componentType} is not allowed here")
    if acc.type not in WIDTHS:
        raise FormatError(f"{where}: unknown type {acc.type!r}")
    if acc.sparse is not None:
        raise FormatError(f"{where}: sparse accessors are not supported in animations")
    dtype, divisor = COMPONENTS[acc.componentType]
    width, count = WIDTHS[acc.type], acc.count
    if not isinstance(count, int) or count < 1:
        raise FormatError(f"{where}: count must be a positive integer, got {count}")
    if acc.bufferView is None:
        return np.zeros((count, width))
    if not 0 <= acc.bufferView < len(gltf.bufferViews):
        raise FormatError(f"{where}: bufferView {acc.bufferView} does not exist")
    view = gltf.bufferViews[acc.bufferView]
    if not 0 <= (view.buffer or 0) < len(buffers):
        raise FormatError(
            f"{where}: bufferViews[{acc.bufferView}] names missing buffer {view.buffer}"
        )
    data = buffers[view.buffer or 0]
    item = np.dtype(dtype).itemsize
    element = item * width
    stride = view.byteStride or element
    start = (view.byteOffset or 0) + (acc.byteOffset or 0)
    end = start + stride * (count - 1) + element
    view_end = (view.byteOffset or 0) + (view.byteLength or 0)
    if end > view_end or view_end > len(data) or start % item:
        raise FormatError(
            f"{where}: {count} x {acc.type} at byte {start} (stride {stride}) does not fit "
            f"bufferViews[{acc.bufferView}] (bytes {view.byteOffset or 0}..{view_end})"
        )
    raw = np.frombuffer(data, dtype=np.uint8, count=end - start, offset=start)
    rows = np.lib.stride_tricks.as_strided(raw, shape=(count, element), strides=(stride, 1))
    values = (
        np.ascontiguousarray(rows).view(np.dtype(dtype).newbyteorder("<")).reshape(count, width)
    )
    out = values.astype(np.float64)
    if divisor is not None:
        if not acc.normalized:
            raise FormatError(f"{where}: integer animation data must be normalized")
        out = np.maximum(out / divisor, -1.0)
    if not np.all(np.isfinite(out)):
        raise FormatError(f"{where}: holds non-finite values")
    return out


def _channels(gltf, buffers, anim, a: int, source: str) -> list[Channel]:
    out = []
    for c, ch in enumerate(anim.channels):
        where = f"{source}: animations[{a}].channels[{c}]"
        target = ch.target
        if target is None or target.path not in ("rotation", "translation", "scale", "weights"):
            raise FormatError(
                f"{where}: target path must be rotation, translation, scale or weights"
            )
        if target.node is None or not 0 <= target.node < len(gltf.nodes):
            raise FormatError(f"{where}: target node {target.node} does not exist")
        if not isinstance(ch.sampler, int) or not 0 <= ch.sampler < len(anim.samplers):
            raise FormatError(f"{where}: sampler {ch.sampler} does not exist")
        sampler = anim.samplers[ch.sampler]
        interp = sampler.interpolation or "LINEAR"
        if interp not in ("STEP", "LINEAR", "CUBICSPLINE"):
            raise FormatError(f"{where}: unknown interpolation {interp!r}")
        times = accessor_array(gltf, buffers, sampler.input, source)
        if gltf.accessors[sampler.input].componentType != 5126:
            raise FormatError(f"{source}: accessors[{sampler.input}] (sampler input) must be float")
        if times.shape[1] != 1:
            raise FormatError(
                f"{source}: accessors[{sampler.input}] (sampler input) must be SCALAR"
            )
        times = times[:, 0]
        bad = np.flatnonzero(np.diff(times) <= 0)
        if bad.size:
            raise FormatError(
                f"{source}: accessors[{sampler.input}] (sampler input of {where}): time "
                f"{bad[0] + 1} ({times[bad[0] + 1]}) does not increase"
            )
        values = accessor_array(gltf, buffers, sampler.output, source)
        n, per_key = len(times), 3 if interp == "CUBICSPLINE" else 1
        if target.path == "weights":
            if len(values) % (n * per_key):
                raise FormatError(
                    f"{source}: accessors[{sampler.output}] holds {len(values)} weights, not a "
                    f"multiple of {n * per_key} ({n} keys)"
                )
            values = values.reshape(n * per_key, -1)
        elif values.shape != (n * per_key, PATH_WIDTH[target.path]):
            raise FormatError(
                f"{source}: accessors[{sampler.output}] (output of {where}) has "
                f"{values.shape[0]} x {values.shape[1]} values, {target.path} with {interp} "
                f"needs {n * per_key} x {PATH_WIDTH[target.path]}"
            )
        if per_key == 3:
            values = values.reshape(n, 3, -1)
        if target.path == "rotation":
            norms = np.linalg.norm(values if per_key == 1 else values[:, 1], axis=-1)
            bad = np.flatnonzero(norms == 0)
            if bad.size:
                raise FormatError(f"{where}: rotation key {bad[0]} is a zero quaternion")
        out.append(Channel(target.node, target.path, times, values, interp))
    return out


def read(path: str | os.PathLike) -> Document:
    """A :class:`Document` from a ``.gltf`` or ``.glb`` file; malformed files raise
    :class:`FormatError` naming the file and the accessor or channel."""
    pygltflib = _pygltflib()
    p = Path(path)
    if not p.is_file():
        raise FormatError(f"{path}: no such file")
    try:
        with warnings.catch_warnings():
            # pygltflib warns (instead of failing) on unknown GLB chunks; the checks below
            # decide what is readable.
            warnings.simplefilter("ignore")
            gltf = pygltflib.GLTF2().load(str(p))
    except Exception as exc:  # pygltflib raises bare exceptions of many kinds on bad files
        raise FormatError(
            f"{path}: not a readable glTF file ({type(exc).__name__}: {exc})"
        ) from None
    if gltf is None:
        raise FormatError(f"{path}: not a readable glTF file")
    version = getattr(gltf.asset, "version", None)
    if version is not None and not str(version).startswith("2."):
        raise FormatError(f"{path}: glTF version {version} is not 2.x")
    buffers = _buffers(gltf, p)
    animations = [
        Animation(anim.name or f"animation{a}", _channels(gltf, buffers, anim, a, str(path)))
        for a, anim in enumerate(gltf.animations)
    ]
    return Document(gltf, str(path), animations)


class _Packer:
    """Appends arrays to one binary buffer with bufferViews and accessors."""

    def __init__(self, gltf, blob: bytearray):
        self.gltf, self.blob = gltf, blob
        self.pygltflib = _pygltflib()

    def add(self, values: np.ndarray, type_: str, with_bounds: bool = False) -> int:
        g = self.pygltflib
        data = np.ascontiguousarray(values, dtype="<f4")
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        offset = len(self.blob)
        self.blob.extend(data.tobytes())
        self.gltf.bufferViews.append(
            g.BufferView(buffer=0, byteOffset=offset, byteLength=data.nbytes)
        )
        count = data.shape[0]
        acc = g.Accessor(
            bufferView=len(self.gltf.bufferViews) - 1,
            componentType=5126,
            count=count,
            type=type_,
        )
        if with_bounds:
            flat = data.reshape(count, -1).astype(np.float64)
            acc.min = flat.min(axis=0).tolist()
            acc.max = flat.max(axis=0).tolist()
        self.gltf.accessors.append(acc)
        return len(self.gltf.accessors) - 1


def _pack(gltf, packer: _Packer, animations: list[Animation]) -> None:
    g = packer.pygltflib
    gltf.animations = []
    for anim in animations:
        out = g.Animation(name=anim.name)
        for ch in anim.channels:
            values = np.asarray(ch.values, dtype=np.float64)
            if ch.path == "rotation":
                values = values / np.linalg.norm(values, axis=-1, keepdims=True)
            width = values.shape[-1]
            type_ = {1: "SCALAR", 3: "VEC3", 4: "VEC4"}[width] if ch.path != "weights" else "SCALAR"
            flat = values.reshape(-1, width) if ch.path != "weights" else values.reshape(-1, 1)
            inp = packer.add(np.asarray(ch.times)[:, None], "SCALAR", with_bounds=True)
            outp = packer.add(flat, type_)
            out.samplers.append(
                g.AnimationSampler(input=inp, output=outp, interpolation=ch.interpolation)
            )
            target = g.AnimationChannelTarget(node=ch.node, path=ch.path)
            out.channels.append(g.AnimationChannel(sampler=len(out.samplers) - 1, target=target))
        gltf.animations.append(out)


def _merged(doc: Document) -> tuple[object, bytearray]:
    """A deep copy of the document's glTF with all buffers merged into one blob."""
    gltf = copy.deepcopy(doc.gltf)
    buffers = _buffers(doc.gltf, Path(doc.path))
    blob, starts = bytearray(), []
    for data in buffers:
        blob.extend(b"\0" * (-len(blob) % 8))
        starts.append(len(blob))
        blob.extend(data)
    for view in gltf.bufferViews:
        view.byteOffset = (view.byteOffset or 0) + starts[view.buffer or 0]
        view.buffer = 0
    return gltf, blob


def _save(gltf, blob: bytearray, path: str | os.PathLike) -> None:
    g = _pygltflib()
    blob.extend(b"\0" * (-len(blob) % 4))
    gltf.asset = g.Asset(version="2.0", generator="quatkit")
    is_glb = Path(path).suffix.lower() == ".glb"
    if is_glb:
        gltf.buffers = [g.Buffer(byteLength=len(blob))]
        gltf.set_binary_blob(bytes(blob))
        payload = b"".join(gltf.save_to_bytes())
    else:
        uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()
        gltf.buffers = [g.Buffer(uri=uri, byteLength=len(blob))]
        payload = gltf.gltf_to_json().encode("utf-8")
    with atomic_output(path, "wb") as handle:
        handle.write(payload)


def resample(
    doc: Document, fps: float, method: str = "native", progress_bar=None
) -> list[Animation]:
    """Every animation of ``doc`` at ``fps`` frames per second over its own time span."""
    out = []
    for anim in doc.animations:
        t = sample_times(*anim.span, fps)
        channels = list(
            progress(
                (ch.resample(t, method) for ch in anim.channels),
                total=len(anim.channels),
                work=len(t) * len(anim.channels) * 4,
                desc=f"channels of {anim.name}",
                enabled=progress_bar,
            )
        )
        out.append(Animation(anim.name, channels))
    return out


def write(path: str | os.PathLike, doc: Document, animations: Optional[list[Animation]] = None):
    """Write ``doc`` with ``animations`` (default: its own) to ``.glb`` or ``.gltf`` (buffer
    embedded as a data URI), atomically. Old animation data stays in the buffer unreferenced."""
    gltf, blob = _merged(doc)
    _pack(gltf, _Packer(gltf, blob), doc.animations if animations is None else animations)
    _save(gltf, blob, path)


def from_tracks(
    tracks: list[Track],
    name: str = "quatkit",
    interpolation: str = "LINEAR",
    parents: Optional[list[int]] = None,
) -> Document:
    """A new document: one node per track (named after it) in one scene, and one animation
    with each track's rotation (and translation and scale, where present) channels.

    ``parents`` (index of each track's parent, -1 for a root; parents before children)
    makes a node hierarchy, as a BVH skeleton has; by default every node is a root."""
    g = _pygltflib()
    gltf = g.GLTF2(asset=g.Asset(version="2.0", generator="quatkit"))
    gltf.nodes = [g.Node(name=tr.name) for tr in tracks]
    parents = [-1] * len(tracks) if parents is None else list(parents)
    for i, p in enumerate(parents):
        if p >= 0:
            gltf.nodes[p].children.append(i)
    gltf.scenes = [g.Scene(nodes=[i for i, p in enumerate(parents) if p < 0])]
    gltf.scene = 0
    channels = []
    for i, tr in enumerate(tracks):
        channels.append(Channel(i, "rotation", tr.times, tr.rotations.as_quat(), interpolation))
        if tr.translations is not None:
            channels.append(Channel(i, "translation", tr.times, tr.translations, interpolation))
        if tr.scales is not None:
            channels.append(Channel(i, "scale", tr.times, tr.scales, interpolation))
    return Document(gltf, "<new>", [Animation(name, channels)])


def write_tracks(
    path: str | os.PathLike, tracks: list[Track], interpolation="LINEAR", parents=None
) -> None:
    """Write ``tracks`` as a new glTF document (see :func:`from_tracks`)."""
    doc = from_tracks(tracks, interpolation=interpolation, parents=parents)
    blob = bytearray()
    _pack(doc.gltf, _Packer(doc.gltf, blob), doc.animations)
    if not blob:
        raise ValueError("nothing to write: no tracks")
    _save(doc.gltf, blob, path)
