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
    # what the official validator checks beyond the reader: exact float32 bounds, component
    # types per path, normalized inputs
    (lambda d: d["accessors"][0].update(max=[1.0000001]), "input min/max [0.0]/[1.0000001]", None),
    (
        lambda d: d["accessors"][2].update(componentType=5122, normalized=True, count=18),
        "output componentType 5122 not allowed for path 'translation'",
        "componentType 5122 is not allowed for translation",
    ),
    (
        lambda d: d["accessors"][1].update(componentType=5122, count=18),
        "output componentType 5122 not allowed for path 'rotation'",
        "componentType 5122 (not normalized) is not allowed for rotation",
    ),
    (lambda d: d["accessors"][0].update(min=[0, 0]), "min has 2 entries, SCALAR needs 1", None),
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


# --- issue 12 ----------------------------------------------------------------------------


def _spec_linear_rotation(times, quats, t):
    """The specification's LINEAR rotation sampler, written out: shortest-arc slerp."""
    k = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
    u = np.clip((t - times[k]) / (times[k + 1] - times[k]), 0, 1)[:, None]
    quats = quats / np.linalg.norm(quats, axis=1, keepdims=True)  # unit only to float32
    a, b = quats[k], quats[k + 1]
    b = b * np.where(np.sum(a * b, axis=1) < 0, -1.0, 1.0)[:, None]
    theta = 2 * np.arctan2(np.linalg.norm(a - b, axis=1), np.linalg.norm(a + b, axis=1))[:, None]
    s = np.sin(theta)
    safe = np.where(s == 0, 1.0, s)
    w0 = np.where(s == 0, 1 - u, np.sin((1 - u) * theta) / safe)
    w1 = np.where(s == 0, u, np.sin(u * theta) / safe)
    return w0 * a + w1 * b


def _angle(a, b):
    """Rotation angle between quaternion rows (rad), stable: 4 atan2(|a - b|, |a + b|)."""
    a = a / np.linalg.norm(a, axis=-1, keepdims=True)
    b = b / np.linalg.norm(b, axis=-1, keepdims=True)
    b = b * np.where(np.sum(a * b, axis=-1) < 0, -1.0, 1.0)[..., None]
    return 4 * np.arctan2(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))


def _z_track(name, times, degrees):
    from quatkit import Rotation
    from quatkit.tracks import Track

    return Track(name, times, Rotation.from_euler("z", np.asarray(degrees)[:, None], degrees=True))


def test_resample_times_are_strictly_increasing_float32_and_values_at_stored_times(tmp_path):
    # A 35 s clip whose last key (float32) is not on the 24 fps grid's float32 rounding, and
    # InterpolationTest's span 1.7083333730697632 s: the float64 grid's last two frames
    # collapse to one float32 value there.
    for end in (35.0 + 1 / 48, float(np.float32(1.7083333730697632))):
        src = tmp_path / "src.glb"
        times = np.linspace(0, end, 6).astype(np.float32).astype(np.float64)
        gltf.write_tracks(src, [_z_track("a", times, [0, 50, 100, 150, 200, 250])], "STEP")
        doc = gltf.read(src)
        out = tmp_path / "out.glb"
        gltf.write(out, doc, gltf.resample(doc, 24))
        assert validate(out) == []
        ch = gltf.read(out).animations[0].channels[0]
        assert np.all(np.diff(ch.times.astype(np.float32)) > 0)
        assert ch.times[0] == times[0] and ch.times[-1] == times[-1]
        # STEP, by the specification, at the stored times: the last key from the last time on
        src_ch = doc.animations[0].channels[0]
        k = np.searchsorted(src_ch.times, ch.times, side="right") - 1
        assert np.max(_angle(ch.values, src_ch.values[k])) < 3e-7
    # LINEAR on a long clip: stored pairs agree with the spec at the stored times.
    times = np.array([0.0, 11.3, 23.9, 35.0])
    gltf.write_tracks(src, [_z_track("a", times, [0, 170, 10, 300])])
    doc = gltf.read(src)
    (anim,) = gltf.resample(doc, 30)
    keys = doc.animations[0].channels[0]
    t32 = anim.channels[0].times.astype(np.float32).astype(np.float64)
    np.testing.assert_array_equal(anim.channels[0].times, t32)
    spec = _spec_linear_rotation(keys.times, keys.values, t32)
    assert np.max(_angle(anim.channels[0].values, spec)) < 1e-12


def test_cubicspline_rotation_tangents_are_written_as_given(tmp_path):
    from quatkit.io.gltf import Animation, Channel

    path = tmp_path / "cubic.gltf"
    gltf_clip(path, "CUBICSPLINE")
    doc = gltf.read(path)
    rot = doc.animations[0].channels[0]
    values = rot.values.copy()
    values[0, :] = values[0, :] * [[0], [1], [0]]  # zero tangents at the first key
    values[4, [0, 2]] *= 0.5  # half-length tangents in the middle
    edited = Channel(rot.node, "rotation", rot.times, values, "CUBICSPLINE")
    before = values.copy()
    out = tmp_path / "out.glb"
    gltf.write(out, doc, [Animation("open", [edited] + doc.animations[0].channels[1:])])
    np.testing.assert_array_equal(values, before)  # the input is not modified
    assert validate(out) == []
    back = gltf.read(out).animations[0].channels[0]
    assert np.all(np.isfinite(back.values))
    np.testing.assert_allclose(back.values[:, [0, 2]], values[:, [0, 2]], rtol=1e-7, atol=0)
    # the curve is the spec's with those tangents (the halved ones bend it by ~0.04 rad)
    t = np.linspace(0, 1, 33)
    assert np.max(_angle(back.evaluate(t), edited.evaluate(t))) < 1e-6


@pytest.mark.parametrize("method", ["catmull-rom", "slerp", "squad", "min-accel"])
def test_write_tracks_cubicspline_has_the_splines_tangents(tmp_path, method):
    from quatkit import Rotation
    from quatkit.tracks import Track, curve

    rng = np.random.default_rng(5)
    times = np.cumsum(rng.uniform(0.2, 0.6, 7)) - 0.2
    keys = Rotation.from_rotvec(np.cumsum(rng.normal(scale=0.6, size=(7, 3)), axis=0))
    trans = rng.normal(size=(7, 3))
    path = tmp_path / "c.gltf"
    gltf.write_tracks(
        path, [Track("a", times, keys, translations=trans)], "CUBICSPLINE", method=method
    )
    assert validate(path) == []
    rot, tr = gltf.read(path).animations[0].channels
    assert rot.values.shape == (7, 3, 4) and tr.values.shape == (7, 3, 3)
    # Through the keys, and with the spline's angular velocity just inside each segment.
    assert np.max(_angle(rot.evaluate(rot.times), keys.as_quat())) < 3e-7
    spline = curve(times, keys, method)
    h = 1e-5
    inside = np.concatenate([times[:-1] + 2 * h, times[1:] - 2 * h])
    q0, q1 = rot.evaluate(inside - h), rot.evaluate(inside + h)
    # world angular velocity from the file's curve by central differences: 2 (dq/dt) q*
    dq = (q1 - q0) / (2 * h)
    q = (q0 + q1) / 2
    w = 2 * (q[:, 3:] * dq[:, :3] - dq[:, 3:] * q[:, :3] + np.cross(q[:, :3], dq[:, :3]))
    expect = spline.angular_velocity(inside, frame="world")
    assert np.max(np.linalg.norm(w - expect, axis=1)) < 1e-3  # measured 1.4e-6 .. 4.8e-5
    np.testing.assert_allclose(tr.evaluate(times), trans, atol=1e-6)


def test_write_tracks_rejects_unknown_interpolation_and_step_cubic(tmp_path):
    tr = _z_track("a", [0, 1], [0, 10])
    for bad in ("CUBIC", "linear-ish", 3):
        with pytest.raises(ValueError, match="is not one of STEP, LINEAR, CUBICSPLINE"):
            gltf.write_tracks(tmp_path / "x.gltf", [tr], interpolation=bad)
    with pytest.raises(ValueError, match="CUBICSPLINE cannot represent the step method"):
        gltf.write_tracks(tmp_path / "x.gltf", [tr], interpolation="CUBICSPLINE", method="step")
    with pytest.raises(ValueError, match="unknown method 'nope'"):
        gltf.write_tracks(tmp_path / "x.gltf", [tr], interpolation="CUBICSPLINE", method="nope")
    assert not list(tmp_path.iterdir())


def test_written_rotation_tracks_are_sign_continuous(tmp_path):
    from quatkit import Rotation
    from quatkit.tracks import Track

    q = Rotation.from_euler("z", [[0], [40], [80], [120]], degrees=True).as_quat()
    q[1::2] *= -1  # the same rotations, alternate signs
    path = tmp_path / "s.glb"
    gltf.write_tracks(path, [Track("a", [0, 1, 2, 3], Rotation.from_quat(q))])
    stored = gltf.read(path).animations[0].channels[0].values
    assert np.all(np.sum(stored[1:] * stored[:-1], axis=1) > 0)
    # and a resample of a file stored with flips comes out continuous too
    doc = gltf.read(path)
    doc.animations[0].channels[0].values[1::2] *= -1
    out = tmp_path / "r.glb"
    gltf.write(out, doc, gltf.resample(doc, 7))
    stored = gltf.read(out).animations[0].channels[0].values
    assert np.all(np.sum(stored[1:] * stored[:-1], axis=1) > 0)


def test_animation_choice_by_default_index_and_name(tmp_path):
    """The first animation has no rotation channel (as in InterpolationTest)."""
    src = tmp_path / "two.gltf"
    gltf_clip(src)
    doc = json.loads(src.read_text())
    anim = doc["animations"][0]
    scale_only = {"name": "grow", "samplers": [anim["samplers"][2]],
                  "channels": [dict(anim["channels"][2], sampler=0)]}  # fmt: skip
    doc["animations"].insert(0, scale_only)
    src.write_text(json.dumps(doc))
    d = gltf.read(src)
    assert [t.name for t in d.tracks()] == ["lid"]
    assert d.tracks()[0].meta["animation"] == "open" and d.tracks("open")[0].name == "lid"
    assert d.tracks(1)[0].name == d.tracks("1")[0].name == "lid"
    with pytest.raises(FormatError, match=r"animation 0 \('grow'\) animates scale, not rotations"):
        d.tracks(0)
    with pytest.raises(
        FormatError, match="no animation named 'x'; the file has 0 'grow' .scale., 1 'open'"
    ):
        d.tracks("x")
    with pytest.raises(FormatError, match="no animation 5"):
        d.tracks(5)
    with pytest.raises(TypeError, match="animation must be None, an index or a name"):
        d.tracks(1.5)
    # scale-only animations resample; animation= resamples just that one
    dense = gltf.resample(d, 24, animation="grow")
    assert len(dense[0].channels[0].times) == 25 and dense[1] is d.animations[1]
    out = tmp_path / "out.glb"
    gltf.write(out, d, gltf.resample(d, 24))
    assert validate(out) == [] and len(gltf.read(out).animations) == 2


def test_rewriting_drops_replaced_animation_data(tmp_path):
    src = tmp_path / "clip.glb"
    gltf_clip(src, keys=200)
    doc = gltf.read(src)
    size = src.stat().st_size
    out = tmp_path / "same.glb"
    gltf.write(out, doc)
    assert validate(out) == []
    assert out.stat().st_size <= size + 200  # JSON differences only, not a second copy
    few = tmp_path / "few.glb"
    gltf.write(few, doc, gltf.resample(doc, 2))
    # exactly the new data: one shared input (times) and three outputs, 4 bytes a number
    (ch,) = {len(c.times) for c in gltf.read(few).animations[0].channels}
    assert _glb_json(few)["buffers"][0]["byteLength"] == ch * (1 + 4 + 3 + 3) * 4
    again = tmp_path / "again.glb"
    gltf.write(again, gltf.read(out))
    assert again.stat().st_size == out.stat().st_size
    assert validate(few) == [] and validate(again) == []


def _glb_json(path):
    raw = path.read_bytes()
    return json.loads(raw[20 : 20 + int.from_bytes(raw[12:16], "little")])


def test_image_uris_follow_the_output_or_are_embedded(tmp_path):
    src_dir = tmp_path / "in"
    (src_dir / "tex").mkdir(parents=True)
    png = b"\x89PNG\r\n\x1a\n" + bytes(range(40))
    (src_dir / "tex" / "a b.png").write_bytes(png)
    src = src_dir / "clip.gltf"
    gltf_clip(src)
    _edit(
        src,
        lambda d: d.update(images=[{"uri": "tex/a%20b.png"}, {"uri": "https://x.invalid/b.png"}]),
    )
    doc = gltf.read(src)
    out_dir = tmp_path / "out" / "deep"
    out_dir.mkdir(parents=True)
    gltf.write(out_dir / "o.gltf", doc)
    assert validate(out_dir / "o.gltf") == []
    images = json.loads((out_dir / "o.gltf").read_text())["images"]
    assert images[0]["uri"] == "../../in/tex/a%20b.png" and images[1]["uri"].startswith("https:")
    assert (out_dir / "../../in/tex/a b.png").read_bytes() == png
    gltf.write(out_dir / "e.glb", doc, embed_images=True)
    assert validate(out_dir / "e.glb") == []
    # the GLB's JSON chunk holds the image as a data URI
    meta = _glb_json(out_dir / "e.glb")
    assert meta["images"][0]["uri"] == "data:image/png;base64," + base64.b64encode(png).decode()
    _edit(src, lambda d: d.update(images=[{"uri": "../outside.png"}]))
    with pytest.raises(FormatError, match=r"images\[0\]: uri '../outside.png' leads outside"):
        gltf.write(tmp_path / "x.gltf", gltf.read(src))
    assert not (tmp_path / "x.gltf").exists()


def test_unreferenced_buffers_are_never_opened_nor_copied(tmp_path):
    """A second buffer no buffer view uses, naming a file outside the folder that does not
    exist: reading would fail if it were opened; the output holds only the used bytes."""
    src = tmp_path / "in" / "clip.gltf"
    src.parent.mkdir()
    gltf_clip(src)
    _edit(src, lambda d: d["buffers"].append({"uri": "../missing.bin", "byteLength": 64}))
    doc = gltf.read(src)
    out = tmp_path / "in" / "out.gltf"
    gltf.write(out, doc)
    written = json.loads(out.read_text())
    assert len(written["buffers"]) == 1 and validate(out) == []


@pytest.mark.parametrize(
    "change,message",
    [
        (lambda d: d["bufferViews"][1].update(byteStride=-(2**40)), "byteStride -1099511627776"),
        (lambda d: d["accessors"][1].update(byteOffset=-16), "byteOffset -16 is out of range"),
        (lambda d: d["buffers"][0].update(uri="../secret.bin"), "leads outside the input's"),
        (lambda d: d.update(extras=json.loads("[" * 200 + "]" * 200)), "nests deeper than 100"),
    ],
)
def test_hostile_fields_are_one_line_errors_before_any_decoding(tmp_path, change, message):
    (tmp_path / "secret.bin").write_bytes(b"\1" * 200)
    path = tmp_path / "case" / "bad.gltf"
    path.parent.mkdir()
    gltf_clip(path)
    _edit(path, change)
    with pytest.raises(FormatError, match=message) as info:
        gltf.read(path)
    assert str(info.value).startswith(str(path)) and "\n" not in str(info.value)
    assert validate(path) and message.split()[0] in validate(path)[0]


def test_validator_wants_two_cubicspline_keys(tmp_path):
    path = tmp_path / "one.gltf"
    gltf_clip(path, "CUBICSPLINE", keys=1)
    assert "CUBICSPLINE needs at least 2 keys, has 1" in validate(path)[0]
    assert gltf.read(path).animations[0].channels[0].evaluate([0.3]).shape == (1, 4)


def test_write_tracks_single_keys_and_negative_times(tmp_path):
    path = tmp_path / "one.gltf"
    gltf.write_tracks(path, [_z_track("a", [0.5], [30])], interpolation="CUBICSPLINE")
    assert validate(path) == []
    assert gltf.read(path).animations[0].channels[0].interpolation == "LINEAR"
    with pytest.raises(ValueError, match="glTF times must not be negative, the first is -1.0"):
        gltf.write_tracks(tmp_path / "neg.gltf", [_z_track("a", [-1, 0], [0, 30])])
    with pytest.raises(ValueError, match="not strictly increasing once stored as float32"):
        gltf.write_tracks(tmp_path / "dup.gltf", [_z_track("a", [0, 1, 1 + 1e-9], [0, 1, 2])])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["one.gltf"]


def test_large_accessors_without_buffer_view_outside_animations_are_not_decoded(tmp_path):
    """Zeros (or Draco-compressed data) by the specification: a mesh's 2e7 positions
    without a bufferView neither fail the read nor get allocated; an animation's do fail."""
    path = tmp_path / "draco.gltf"
    gltf_clip(path)

    def add_mesh(d):
        d["accessors"].append({"componentType": 5126, "count": 20_000_000, "type": "VEC3"})
        d["meshes"] = [{"primitives": [{"attributes": {"POSITION": len(d["accessors"]) - 1}}]}]

    _edit(path, add_mesh)
    doc = gltf.read(path)
    out = tmp_path / "out.glb"
    gltf.write(out, doc)
    assert _glb_json(out)["accessors"][0]["count"] == 20_000_000
    _edit(path, lambda d: d["animations"][0]["samplers"][1].update(output=len(d["accessors"]) - 1))
    with pytest.raises(FormatError, match="has 20000000 x VEC3, translation with LINEAR"):
        gltf.read(path)


def _field_paths(obj, prefix=()):
    """Every (path, value) of a JSON document, containers included."""
    yield prefix, obj
    items = (
        obj.items() if isinstance(obj, dict) else enumerate(obj) if isinstance(obj, list) else []
    )
    for key, value in items:
        yield from _field_paths(value, prefix + (key,))


@pytest.fixture(scope="module")
def fuzz_base(tmp_path_factory):
    from hostile.gltf_cases import base_json

    folder = tmp_path_factory.mktemp("fuzz")
    doc = base_json()
    return folder, doc, [p for p, _ in _field_paths(doc) if p and p[-1] != "uri"]


def test_fuzzed_fields_read_or_fail_with_format_error(fuzz_base):
    """Any field of a valid file replaced by a hostile value (negative, huge, wrong type,
    containers): the reader returns or raises FormatError, nothing else; the writer then
    produces a valid file (checked with the validator)."""
    import copy as copy_

    from hypothesis import given
    from hypothesis import strategies as st

    folder, base, paths = fuzz_base
    values = st.one_of(
        st.integers(-(2**64), 2**64),
        st.sampled_from([0, 1, 2, 3, 4, 5120, 5126, 252, 256, -1, 2**31, 2**53 + 1]),
        st.floats(allow_nan=False),
        st.text(max_size=8),
        st.sampled_from(["STEP", "CUBICSPLINE", "rotation", "weights", "VEC3", "MAT4", None]),
        st.booleans(),
        st.lists(st.integers(-2, 3), max_size=3),
        st.dictionaries(st.sampled_from(["node", "path", "x"]), st.integers(-1, 2), max_size=2),
    )

    @given(st.sampled_from(paths), values)
    def check(path, value):
        doc = copy_.deepcopy(base)
        target = doc
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value
        file = folder / "f.gltf"
        file.write_text(json.dumps(doc))
        try:
            d = gltf.read(file)
        except FormatError as exc:
            assert "\n" not in str(exc) and str(exc).startswith(str(file))
            return
        try:
            gltf.write(folder / "o.glb", d, gltf.resample(d, 10))
        except (FormatError, ValueError) as exc:  # e.g. negative times, weights only
            assert "\n" not in str(exc)
            return
        assert validate(folder / "o.glb") == []

    check()


def test_fuzzed_glb_bytes_read_or_fail_with_format_error(fuzz_base):
    """Byte-level damage to a GLB (overwritten 32-bit words, truncation): a read or a
    one-line FormatError, never another exception."""
    from hostile.gltf_cases import base_json, glb_bytes
    from hypothesis import given
    from hypothesis import strategies as st

    folder = fuzz_base[0]
    doc = base_json(None)
    good = glb_bytes(doc)

    @given(
        st.lists(st.tuples(st.integers(0, len(good) - 4), st.integers(0, 2**32 - 1)), max_size=3),
        st.integers(8, len(good)),
    )
    def check(words, cut):
        data = bytearray(good[:cut])
        for at, value in words:
            if at + 4 <= len(data):
                data[at : at + 4] = value.to_bytes(4, "little")
        file = folder / "f.glb"
        file.write_bytes(bytes(data))
        try:
            gltf.read(file)
        except FormatError as exc:
            assert "\n" not in str(exc) and str(exc).startswith(str(file))

    check()


def test_unknown_extensions_keep_every_accessor_and_pointer_channels_are_not_lost(tmp_path):
    path = tmp_path / "ext.gltf"
    gltf_clip(path)
    _edit(path, lambda d: d.update(extensionsUsed=["EXT_made_up"]))
    doc = gltf.read(path)
    out = tmp_path / "out.gltf"
    gltf.write(out, doc, gltf.resample(doc, 16))
    written = json.loads(out.read_text())
    # the 4 old accessors stay (an unknown extension could name them), the new ones follow
    assert written["accessors"][:4] == json.loads(path.read_text())["accessors"]
    assert validate(out) == []

    def add_pointer(d):
        d["extensionsUsed"] = ["KHR_animation_pointer"]
        d["animations"][0]["channels"].append(
            {
                "sampler": 0,
                "target": {
                    "path": "pointer",
                    "extensions": {"KHR_animation_pointer": {"pointer": "/nodes/1/rotation"}},
                },
            }  # fmt: skip
        )

    _edit(path, add_pointer)
    doc = gltf.read(path)
    assert [c.path for c in doc.animations[0].channels] == ["rotation", "translation", "scale"]
    with pytest.raises(FormatError, match=r"animations\[0\].channels\[3\] animates a KHR_anim"):
        gltf.write(tmp_path / "p.gltf", doc)
    assert not (tmp_path / "p.gltf").exists()


def test_rewrite_keeps_embedded_images_and_mesh_data_aligned(tmp_path):
    """A GLB whose image lives in a buffer view of odd length before the mesh data: the
    rewrite keeps the image bytes and every accessor 4-byte aligned (the validator checks
    alignment), and drops only the old animation's views."""
    from hostile.gltf_cases import BLOB, base_json, glb_bytes

    png = b"\x89PNG\r\n\x1a\n" + bytes(range(33))  # 41 bytes
    positions = np.arange(9, dtype="<f4").tobytes()
    blob = png + b"\0" * 3 + positions + BLOB
    doc = base_json(None)
    doc["buffers"][0]["byteLength"] = len(blob)
    shift = len(png) + 3 + len(positions)
    for view in doc["bufferViews"]:
        view["byteOffset"] += shift
    doc["bufferViews"] += [
        {"buffer": 0, "byteOffset": 0, "byteLength": len(png)},
        {"buffer": 0, "byteOffset": len(png) + 3, "byteLength": len(positions)},
    ]
    doc["accessors"].append({"bufferView": 4, "componentType": 5126, "count": 3, "type": "VEC3",
                             "min": [0, 1, 2], "max": [6, 7, 8]})  # fmt: skip
    doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": 3}}]}]
    doc["nodes"][1]["mesh"] = 0
    doc["images"] = [{"bufferView": 3, "mimeType": "image/png"}]
    src = tmp_path / "img.glb"
    src.write_bytes(glb_bytes(doc, blob))
    assert validate(src) == []
    d = gltf.read(src)
    out = tmp_path / "out.glb"
    gltf.write(out, d, gltf.resample(d, 8))
    assert validate(out) == []
    meta = _glb_json(out)
    raw = out.read_bytes()
    bin_start = 20 + int.from_bytes(raw[12:16], "little") + 8
    image_view = meta["bufferViews"][meta["images"][0]["bufferView"]]
    start = bin_start + image_view.get("byteOffset", 0)
    assert raw[start : start + image_view["byteLength"]] == png
    pos = meta["accessors"][meta["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]
    pos_view = meta["bufferViews"][pos["bufferView"]]
    start = bin_start + pos_view["byteOffset"]
    assert raw[start : start + 36] == positions
    assert len(meta["bufferViews"]) == 2 + 3  # image, positions; new times, rotations, moves
