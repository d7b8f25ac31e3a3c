"""Input files for the pipeline tests, generated here (nothing is downloaded or checked in):
a BVH skeleton with mixed channel orders and a glTF animation built with pygltflib, whose
expected values are known in closed form."""

from __future__ import annotations

from pathlib import Path

import numpy as np

#: A three-joint skeleton: the root with six channels in ZXY rotation order, a joint with
#: YXZ order and one with only a Z rotation; one End Site.
BVH_HIERARCHY = """HIERARCHY
ROOT Hips
{
\tOFFSET 0 0 0
\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
\tJOINT Spine
\t{
\t\tOFFSET 0 10 0
\t\tCHANNELS 3 Yrotation Xrotation Zrotation
\t\tJOINT Head
\t\t{
\t\t\tOFFSET 0 8 1
\t\t\tCHANNELS 1 Zrotation
\t\t\tEnd Site
\t\t\t{
\t\t\t\tOFFSET 0 3 0
\t\t\t}
\t\t}
\t}
}
"""


def bvh_frames(n: int = 31, frame_time: float = 1 / 30) -> np.ndarray:
    """Smooth motion: every channel a different sinusoid, angles well inside (-180, 180)
    and away from gimbal lock."""
    t = np.arange(n) * frame_time
    cols = [
        5 * np.sin(t),
        90 + np.sin(2 * t),
        2 * t,
        40 * np.sin(1.3 * t),
        25 * np.cos(0.7 * t),
        60 * np.sin(0.9 * t + 0.3),
        30 * np.sin(1.1 * t),
        -20 * np.cos(t),
        15 * np.sin(2.1 * t),
        50 * np.sin(1.7 * t),
    ]
    return np.stack(cols, axis=1)


def bvh_text(n: int = 31, frame_time: float = 1 / 30) -> str:
    frames = bvh_frames(n, frame_time)
    rows = "\n".join(" ".join(repr(float(x)) for x in row) for row in frames)
    return f"{BVH_HIERARCHY}MOTION\nFrames: {n}\nFrame Time: {frame_time!r}\n{rows}\n"


def gltf_clip(path, interpolation: str = "LINEAR", keys: int = 9, fps: float = 8.0):
    """A glTF file with two nodes (a parent with a mesh-less child): the child's rotation
    about z by 20 degrees per key (a closed form to check against), the parent's translation
    and scale. Returns ``(times, angles_deg)`` of the rotation keys."""
    import pygltflib as g

    times = np.arange(keys) / fps
    angles = 20.0 * np.arange(keys)
    half = np.deg2rad(angles) / 2
    quats = np.stack([0 * half, 0 * half, np.sin(half), np.cos(half)], axis=1)
    translation = np.stack([times, times**2, 0 * times], axis=1)
    scale = np.stack([1 + times, np.ones(keys), np.ones(keys)], axis=1)
    if interpolation == "CUBICSPLINE":
        # Tangents: the analytic derivative of the z rotation (per unit time).
        rate = np.deg2rad(20.0) * fps / 2
        dq = np.stack([0 * half, 0 * half, rate * np.cos(half), -rate * np.sin(half)], axis=1)
        quats = np.stack([dq, quats, dq], axis=1).reshape(-1, 4)
        translation = np.stack(
            [np.zeros_like(translation), translation, np.zeros_like(translation)], 1
        ).reshape(-1, 3)
        scale = np.stack([np.zeros_like(scale), scale, np.zeros_like(scale)], 1).reshape(-1, 3)
    blob = bytearray()
    gltf = g.GLTF2(asset=g.Asset(version="2.0"))

    def add(values, type_, bounds=False):
        data = np.ascontiguousarray(values, dtype="<f4")
        offset = len(blob)
        blob.extend(data.tobytes())
        gltf.bufferViews.append(g.BufferView(buffer=0, byteOffset=offset, byteLength=data.nbytes))
        acc = g.Accessor(
            bufferView=len(gltf.bufferViews) - 1, componentType=5126, count=len(data), type=type_
        )
        if bounds:
            acc.min, acc.max = [float(data.min())], [float(data.max())]
        gltf.accessors.append(acc)
        return len(gltf.accessors) - 1

    t_acc = add(times[:, None], "SCALAR", bounds=True)
    r_acc, tr_acc, s_acc = add(quats, "VEC4"), add(translation, "VEC3"), add(scale, "VEC3")
    gltf.nodes = [g.Node(name="base", children=[1]), g.Node(name="lid")]
    gltf.scenes = [g.Scene(nodes=[0])]
    gltf.scene = 0
    samplers = [
        g.AnimationSampler(input=t_acc, output=a, interpolation=interpolation)
        for a in (r_acc, tr_acc, s_acc)
    ]
    channels = [
        g.AnimationChannel(sampler=0, target=g.AnimationChannelTarget(node=1, path="rotation")),
        g.AnimationChannel(sampler=1, target=g.AnimationChannelTarget(node=0, path="translation")),
        g.AnimationChannel(sampler=2, target=g.AnimationChannelTarget(node=0, path="scale")),
    ]
    gltf.animations = [g.Animation(name="open", samplers=samplers, channels=channels)]
    gltf.buffers = [g.Buffer(byteLength=len(blob))]
    gltf.set_binary_blob(bytes(blob))
    if str(path).endswith(".gltf"):
        import base64

        gltf.buffers[0].uri = (
            "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()
        )
        gltf.set_binary_blob(None)
        Path(path).write_text(gltf.gltf_to_json())
    else:
        Path(path).write_bytes(b"".join(gltf.save_to_bytes()))
    return times, angles


def keys_json() -> str:
    return """{"format": "quatkit-keyframes", "version": 1, "tracks": [
 {"name": "lid", "times": [0, 1, 2.5, 3],
  "rotation": {"type": "euler", "sequence": "ZYX", "degrees": true,
               "values": [[0, 0, 0], [90, 10, 0], [120, 30, 20], [60, 0, 45]]},
  "translation": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]]}]}
"""
