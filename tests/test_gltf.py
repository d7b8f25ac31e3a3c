"""glTF 2.0: channels read from .glb and .gltf (files built here with pygltflib), samplers
evaluated as the specification says (closed forms: a z rotation of 20° per key), resampling
and writing back, and the structural validator on good and broken files."""

from __future__ import annotations

import base64
import json

import numpy as np
import pytest
from pipeline_files import gltf_clip

from quatkit.io import FormatError, gltf
from quatkit.io.gltf_checks import validate


def _z_angle(q):
    return np.rad2deg(2 * np.arctan2(q[:, 2], q[:, 3]))


@pytest.fixture(params=[".glb", ".gltf"])
def linear(tmp_path, request):
    path = tmp_path / f"clip{request.param}"
    gltf_clip(path)
    return path


def test_reads_channels_nodes_and_keys(linear):
    doc = gltf.read(linear)
    (anim,) = doc.animations
    assert anim.name == "open" and [c.path for c in anim.channels] == [
        "rotation",
        "translation",
        "scale",
    ]
    rot = anim.channels[0]
    assert doc.node_name(rot.node) == "lid" and rot.interpolation == "LINEAR"
    np.testing.assert_allclose(rot.times, np.arange(9) / 8, rtol=0, atol=0)
    np.testing.assert_allclose(_z_angle(rot.values), 20 * np.arange(9), atol=2e-5)
    assert validate(linear) == []


def test_linear_rotation_is_slerp_and_translation_is_lerp(linear):
    anim = gltf.read(linear).animations[0]
    t = (np.arange(8) + 0.25) / 8  # a quarter into every interval
    np.testing.assert_allclose(
        _z_angle(anim.channels[0].evaluate(t)), 20 * (np.arange(8) + 0.25), atol=3e-5
    )
    tr = anim.channels[1].evaluate(t)
    k = np.arange(8) / 8
    expect_y = 0.75 * k**2 + 0.25 * (k + 1 / 8) ** 2  # lerp of the keys' t^2
    np.testing.assert_allclose(tr[:, 1], expect_y, atol=1e-7)


def test_step_holds_each_key(tmp_path):
    path = tmp_path / "step.glb"
    gltf_clip(path, "STEP")
    ch = gltf.read(path).animations[0].channels[0]
    t = np.array([0.0, 0.1, 0.124, 0.125, 0.99])
    np.testing.assert_allclose(_z_angle(ch.evaluate(t)), [0, 0, 0, 20, 140], atol=3e-5)


def test_cubicspline_follows_the_specification_formula(tmp_path):
    path = tmp_path / "cubic.gltf"
    gltf_clip(path, "CUBICSPLINE")
    anim = gltf.read(path).animations[0]
    rot, trans = anim.channels[0], anim.channels[1]
    assert rot.values.shape == (9, 3, 4)
    t = np.array([0.03, 0.5, 0.9])
    # The spec's Hermite form, written out here: p(s) = (2s^3-3s^2+1) v_k + (s^3-2s^2+s) td b_k
    # + (-2s^3+3s^2) v_k+1 + (s^3-s^2) td a_k+1, td the key interval; rotations normalized.
    k = np.floor(t * 8).astype(int)
    s = (t * 8 - k)[:, None]
    td = 1 / 8
    v = rot.values
    p = (
        (2 * s**3 - 3 * s**2 + 1) * v[k, 1]
        + (s**3 - 2 * s**2 + s) * td * v[k, 2]
        + (-2 * s**3 + 3 * s**2) * v[k + 1, 1]
        + (s**3 - s**2) * td * v[k + 1, 0]
    )
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    got = rot.evaluate(t)
    assert np.max(np.abs(np.abs(np.sum(got * p, axis=1)) - 1)) < 1e-12
    # With the analytic tangents the cubic follows the true z rotation closely.
    np.testing.assert_allclose(_z_angle(got), 160 * t, atol=0.02)
    # zero tangents on translation: the value at mid-interval is the keys' mean
    mid = trans.evaluate(np.array([1.5 / 8]))
    keys = trans.values[:, 1]
    np.testing.assert_allclose(mid[0], (keys[1] + keys[2]) / 2, atol=1e-12)
    assert validate(path) == []


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_resample_own_rate_reproduces_and_higher_rate_passes_through_keys(tmp_path, linear, suffix):
    doc = gltf.read(linear)
    same = gltf.resample(doc, 8)
    for a, b in zip(doc.animations[0].channels, same[0].channels):
        np.testing.assert_array_equal(a.times, b.times)
        np.testing.assert_allclose(a.values, b.values, atol=1e-12)
    out = tmp_path / f"dense{suffix}"
    gltf.write(out, doc, gltf.resample(doc, 24))
    assert validate(out) == []
    back = gltf.read(out)
    assert [back.node_name(i) for i in range(2)] == ["base", "lid"]
    assert back.gltf.nodes[0].children == [1]
    rot = back.animations[0].channels[0]
    assert len(rot.times) == 25
    np.testing.assert_allclose(_z_angle(rot.values[::3]), 20 * np.arange(9), atol=3e-5)
    np.testing.assert_allclose(_z_angle(rot.values[1:3]), [20 / 3, 40 / 3], atol=3e-5)


@pytest.mark.parametrize("method", ["step", "squad", "min-accel", "bspline"])
def test_resample_with_other_methods_writes_valid_files(tmp_path, linear, method):
    doc = gltf.read(linear)
    out = tmp_path / "m.glb"
    gltf.write(out, doc, gltf.resample(doc, 30, method))
    assert validate(out) == []
    ch = gltf.read(out).animations[0].channels[0]
    assert ch.interpolation == ("STEP" if method == "step" else "LINEAR")
    # every method passes through the keys (frames 0, 15, 30 ... lie on keys 0, 4, 8)
    np.testing.assert_allclose(_z_angle(ch.values[[0, 15, 30]]), [0, 80, 160], atol=5e-5)


def test_tracks_round_trip_through_a_new_document(tmp_path):
    from quatkit import Rotation
    from quatkit.tracks import Track

    rng = np.random.default_rng(2)
    tracks = [
        Track(
            "a",
            [0, 0.5, 1.5],
            Rotation.from_quat(rng.normal(size=(3, 4))),
            translations=rng.normal(size=(3, 3)),
        ),
        Track(
            "b", [0, 1], Rotation.from_rotvec([[0, 0, 0], [0, 1, 0]]), scales=[[1, 1, 1], [2, 2, 2]]
        ),
    ]
    out = tmp_path / "t.gltf"
    gltf.write_tracks(out, tracks, parents=[-1, 0])
    assert validate(out) == []
    doc = gltf.read(out)
    back = doc.tracks()
    assert [t.name for t in back] == ["a", "b"]
    assert doc.gltf.nodes[0].children == [1] and doc.gltf.scenes[0].nodes == [0]
    for t0, t1 in zip(tracks, back):
        assert np.max(t0.rotations.angle_to(t1.rotations)) < 3e-7  # float32 storage
    np.testing.assert_allclose(back[0].translations, tracks[0].translations, rtol=1e-6)
    np.testing.assert_allclose(back[1].scales, [[1, 1, 1], [2, 2, 2]])


def _edit(path, change):
    """Apply ``change`` to the JSON of a .gltf file (data URI buffer) in place."""
    doc = json.loads(path.read_text())
    change(doc)
    path.write_text(json.dumps(doc))


def _set_floats(doc, accessor, values):
    """Overwrite the floats of ``accessor`` in the data-URI buffer."""
    uri = doc["buffers"][0]["uri"]
    head, data = uri.split(",", 1)
    blob = bytearray(base64.b64decode(data))
    acc = doc["accessors"][accessor]
    start = doc["bufferViews"][acc["bufferView"]].get("byteOffset", 0)
    raw = np.asarray(values, "<f4").tobytes()
    blob[start : start + len(raw)] = raw
    doc["buffers"][0]["uri"] = head + "," + base64.b64encode(bytes(blob)).decode()


BROKEN = [
    (
        lambda d: _set_floats(d, 0, [0, 0.125, 0.125]),
        "input times not strictly increasing at key 2",
        "does not increase",
    ),
    (lambda d: _set_floats(d, 1, [0, 0, 0, 2]), "rotation key 0 is not a unit quaternion", None),
    (
        lambda d: d["accessors"][1].update(count=8),
        "output has 8 elements, 9 keys with LINEAR need 9",
        "needs 9 x 4",
    ),
    (lambda d: d["accessors"][0].pop("min"), "lacks min and max", None),
    (lambda d: d["accessors"][1].update(count=90), "does not fit bufferViews[1]", "does not fit"),
    (
        lambda d: d["animations"][0]["channels"][0]["target"].update(node=7),
        "target node 7 does not exist",
        "target node 7 does not exist",
    ),
    (
        lambda d: d["animations"][0]["samplers"][0].update(interpolation="CUBIC"),
        "unknown interpolation 'CUBIC'",
        "unknown interpolation 'CUBIC'",
    ),
    (lambda d: d["nodes"][1].update(children=[0]), "the hierarchy has a cycle", None),
    (lambda d: d["asset"].update(version="1.0"), "asset.version 1.0", "version 1.0 is not 2.x"),
]


@pytest.mark.parametrize("change,problem,read_error", BROKEN)
def test_validator_and_reader_catch_broken_files(tmp_path, change, problem, read_error):
    path = tmp_path / "broken.gltf"
    gltf_clip(path)
    _edit(path, change)
    problems = validate(path)
    assert any(problem in p for p in problems), problems
    if read_error:
        with pytest.raises(FormatError) as info:
            gltf.read(path)
        assert str(info.value).startswith(str(path)) and read_error in str(info.value)


def test_normalized_short_rotations_are_decoded(tmp_path):
    path = tmp_path / "short.gltf"
    gltf_clip(path)

    def to_short(d):
        q = np.array([[0, 0, 0, 1], [0, 0, 1, 0]] + [[0, 0, 0, 1]] * 7, float)
        shorts = np.round(q * 32767).astype("<i2").tobytes()
        head, data = d["buffers"][0]["uri"].split(",", 1)
        blob = bytearray(base64.b64decode(data))
        view = d["bufferViews"][d["accessors"][1]["bufferView"]]
        blob[view["byteOffset"] : view["byteOffset"] + len(shorts)] = shorts
        d["buffers"][0]["uri"] = head + "," + base64.b64encode(bytes(blob)).decode()
        d["accessors"][1].update(componentType=5122, normalized=True)

    _edit(path, to_short)
    ch = gltf.read(path).animations[0].channels[0]
    np.testing.assert_array_equal(ch.values[:2], [[0, 0, 0, 1], [0, 0, 1, 0]])


def test_unreadable_files(tmp_path):
    with pytest.raises(FormatError, match="no such file"):
        gltf.read(tmp_path / "none.glb")
    (tmp_path / "junk.glb").write_bytes(b"glTF\x02\x00\x00\x00garbage")
    with pytest.raises(FormatError, match="junk.glb: not a readable glTF file"):
        gltf.read(tmp_path / "junk.glb")
    (tmp_path / "junk.gltf").write_text("{not json")
    with pytest.raises(FormatError, match="junk.gltf: not a readable glTF file"):
        gltf.read(tmp_path / "junk.gltf")
