"""glTF 2.0 files made by other tools (tests/data/gltf, see tests/data/PROVENANCE.md): the
reader and samplers against an independent reference written here from the specification
(accessors decoded element by element with ``struct``; STEP / LINEAR / CUBICSPLINE from
Appendix C), and every round trip and resample checked: stored times strictly increasing
as float32, first and last key kept, values at the stored times equal to the
specification's, mesh data kept byte for byte, no growth on rewriting, validator-level
structure of every written file."""

from __future__ import annotations

import base64
import json
import math
import os
import shutil
import struct
from pathlib import Path
from urllib.parse import unquote

import numpy as np
import pytest

from quatkit.io import gltf
from quatkit.io.gltf_checks import validate

from conftest import record_accuracy

CORPUS = Path(__file__).parent / "data" / "gltf"
FILES = sorted(CORPUS.glob("*/*.gltf")) + sorted(CORPUS.glob("*/*.glb"))
pytestmark = pytest.mark.skipif(not FILES, reason="tests/data/gltf holds no sample files")
IDS = [f.name for f in FILES]

# ------------------------------------------------------------------------------------
# The reference: a reader written from the specification, sharing nothing with quatkit.

FORMATS = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
NORMALIZE = {5120: lambda c: max(c / 127.0, -1.0), 5121: lambda c: c / 255.0,
             5122: lambda c: max(c / 32767.0, -1.0), 5123: lambda c: c / 65535.0}  # fmt: skip
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def ref_load(path: Path):
    """(JSON, list of buffer bytes) of a .gltf (external or data-URI buffers) or .glb."""
    raw = path.read_bytes()
    blob = None
    if raw[:4] == b"glTF":
        offset, chunks = 12, []
        while offset < len(raw):
            size, kind = struct.unpack_from("<II", raw, offset)
            chunks.append((kind, raw[offset + 8 : offset + 8 + size]))
            offset += 8 + size
        doc = json.loads(chunks[0][1])
        blob = chunks[1][1] if len(chunks) > 1 else None
    else:
        doc = json.loads(raw)
    buffers = []
    for buf in doc.get("buffers", []):
        uri = buf.get("uri")
        if uri is None:
            buffers.append(blob)
        elif uri.startswith("data:"):
            buffers.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            buffers.append((path.parent / uri).read_bytes())
    return doc, buffers


def ref_accessor(doc, buffers, index):
    """List of elements (tuples of floats), one struct.unpack per element."""
    acc = doc["accessors"][index]
    n = COMPONENTS[acc["type"]]
    fmt = "<" + FORMATS[acc["componentType"]] * n
    size = struct.calcsize(fmt)
    view = doc["bufferViews"][acc["bufferView"]]
    data = buffers[view.get("buffer", 0)]
    stride = view.get("byteStride", size)
    base = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    out = []
    for i in range(acc["count"]):
        element = struct.unpack_from(fmt, data, base + i * stride)
        if acc.get("normalized"):
            element = tuple(NORMALIZE[acc["componentType"]](c) for c in element)
        out.append(tuple(float(c) for c in element))
    return out


def ref_slerp(a, b, u):
    """Slerp as the specification defines it (Appendix C): the shorter arc. Its sample
    code's switch to a linear blend above a dot product of 0.9995 is an approximation
    (1e-6 rad), not the definition, so the 4-D angle comes from atan2 instead of acos."""
    # Stored keys are unit only to float32 precision; the definition is on unit ones.
    a = [x / math.sqrt(sum(y * y for y in a)) for x in a]
    b = [x / math.sqrt(sum(y * y for y in b)) for x in b]
    if sum(x * y for x, y in zip(a, b)) < 0:
        b = [-x for x in b]
    diff = math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))
    total = math.sqrt(sum((x + y) ** 2 for x, y in zip(a, b)))
    theta0 = 2 * math.atan2(diff, total)
    if theta0 == 0:
        return list(a)
    s0 = math.sin((1 - u) * theta0) / math.sin(theta0)
    s1 = math.sin(u * theta0) / math.sin(theta0)
    return [s0 * x + s1 * y for x, y in zip(a, b)]


def ref_sample(times, values, interpolation, path, t):
    """Value at time t by Appendix C. values: flat list of elements (3 per key for CUBIC)."""
    n = len(times)
    cubic = interpolation == "CUBICSPLINE"
    key = (lambda k: values[3 * k + 1]) if cubic else (lambda k: values[k])
    if t <= times[0]:
        return list(key(0))
    if t >= times[-1]:
        return list(key(n - 1))
    k = max(i for i in range(n) if times[i] <= t)
    td = times[k + 1] - times[k]
    u = (t - times[k]) / td
    if interpolation == "STEP":
        return list(key(k))
    if interpolation == "LINEAR":
        a, b = key(k), key(k + 1)
        if path == "rotation":
            return ref_slerp(a, b, u)
        return [x + u * (y - x) for x, y in zip(a, b)]
    vk, bk = values[3 * k + 1], values[3 * k + 2]
    vk1, ak1 = values[3 * (k + 1) + 1], values[3 * (k + 1)]
    h00, h10 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u
    h01, h11 = -2 * u**3 + 3 * u**2, u**3 - u**2
    p = [h00 * a + h10 * td * b + h01 * c + h11 * td * d for a, b, c, d in zip(vk, bk, vk1, ak1)]
    if path == "rotation":
        norm = math.sqrt(sum(x * x for x in p))
        p = [x / norm for x in p]
    return p


def ref_channels(path: Path):
    """Per animation, per channel: (node, path, interpolation, times, flat elements)."""
    doc, buffers = ref_load(path)
    out = []
    for anim in doc.get("animations", []):
        chans = []
        for ch in anim["channels"]:
            s = anim["samplers"][ch["sampler"]]
            times = [e[0] for e in ref_accessor(doc, buffers, s["input"])]
            values = ref_accessor(doc, buffers, s["output"])
            tgt = ch["target"]
            interp = s.get("interpolation", "LINEAR")
            if tgt["path"] == "weights":  # regroup the scalars per key (x3 for CUBICSPLINE)
                per = len(values) // (len(times) * (3 if interp == "CUBICSPLINE" else 1))
                flat = [v[0] for v in values]
                values = [tuple(flat[i : i + per]) for i in range(0, len(flat), per)]
            chans.append((tgt["node"], tgt["path"], interp, times, values))
        out.append(chans)
    return out


def _same_rotation(a, b):
    """Largest rotation angle (rad) between quaternion rows a and b, by the stable
    2·atan2(|a - b|, |a + b|) of the sign-aligned unit quaternions (NUMERICS.md)."""
    a = np.asarray(a) / np.linalg.norm(a, axis=-1, keepdims=True)
    b = np.asarray(b) / np.linalg.norm(b, axis=-1, keepdims=True)
    b = b * np.where(np.sum(a * b, axis=-1) < 0, -1.0, 1.0)[..., None]
    d, s = np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1)
    return float(np.max(4 * np.arctan2(d, s)))


WORST: dict[str, float] = {}


def _assert_values(path_name, got, expect, atol, what=""):
    """Rotations: the angle between them (rad); other paths: the component difference."""
    if path_name == "rotation":
        err = _same_rotation(got, expect)
    else:
        err = float(np.max(np.abs(np.asarray(got) - np.asarray(expect))))
    WORST[what] = max(WORST.get(what, 0.0), err)
    assert err <= atol, (what, err)


# ------------------------------------------------------------------------------------


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_sample_files_are_valid_and_read_as_the_reference_decodes_them(path):
    assert validate(path) == []
    doc = gltf.read(path)
    ref = ref_channels(path)
    assert len(doc.animations) == len(ref)
    for anim, chans in zip(doc.animations, ref):
        assert len(anim.channels) == len(chans)
        for ch, (node, p, interp, times, values) in zip(anim.channels, chans):
            assert (ch.node, ch.path, ch.interpolation) == (node, p, interp)
            np.testing.assert_array_equal(ch.times, times)
            np.testing.assert_array_equal(ch.values.reshape(len(values), -1), values)


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_sampling_follows_appendix_c(path):
    doc = gltf.read(path)
    rng = np.random.default_rng(12)
    for anim, chans in zip(doc.animations, ref_channels(path)):
        for ch, (_, p, interp, times, values) in zip(anim.channels, chans):
            t = np.concatenate(
                [times, rng.uniform(times[0] - 0.1, times[-1] + 0.1, 40), np.array(times) + 1e-4]
            )
            expect = np.array([ref_sample(times, values, interp, p, x) for x in t])
            _assert_values(
                p, ch.evaluate(t), expect, 1e-12 if p != "rotation" else 1e-9, f"sample {p}"
            )


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_rewriting_keeps_keys_and_mesh_bytes_and_does_not_grow(tmp_path, path):
    # The first output goes beside a copy of the sample's own files: oaktree names its
    # textures by relative URIs, which the first write re-targets at the output's folder and
    # the second write (reading the first) must find inside that folder.
    shutil.copytree(path.parent, tmp_path / "a")
    doc = gltf.read(tmp_path / "a" / path.name)
    first, second = tmp_path / "a" / "one.gltf", tmp_path / "b" / "two.glb"
    second.parent.mkdir()
    gltf.write(first, doc)
    assert validate(first) == []
    gltf.write(second, gltf.read(first))
    assert validate(second) == []
    src, src_buffers = ref_load(path)
    for out in (first, second):
        new, new_buffers = ref_load(out)
        # Every non-animation accessor decodes to the same elements (renumbered in order).
        old_mesh = [
            ref_accessor(src, src_buffers, a)
            for m in src.get("meshes", [])
            for pr in m["primitives"]
            for a in list(pr["attributes"].values()) + [pr.get("indices")]
            if a is not None
        ]
        new_mesh = [
            ref_accessor(new, new_buffers, a)
            for m in new.get("meshes", [])
            for pr in m["primitives"]
            for a in list(pr["attributes"].values()) + [pr.get("indices")]
            if a is not None
        ]
        assert old_mesh == new_mesh
        # Textures (oaktree's two) still open from where the output is.
        for image in new.get("images", []):
            if not image.get("uri", "data:").startswith("data:"):
                assert (out.parent / unquote(image["uri"])).is_file(), image
        assert len(new.get("images", [])) == len(src.get("images", []))
        for a, b in zip(ref_channels(path), ref_channels(out)):
            for (n0, p0, i0, t0, v0), (n1, p1, i1, t1, v1) in zip(a, b):
                assert (n0, p0, i0, t0) == (n1, p1, i1, t1)
                if p0 == "rotation" and i0 != "CUBICSPLINE":
                    assert _same_rotation(v0, v1) < 3e-7
                else:
                    np.testing.assert_allclose(v1, v0, rtol=0, atol=1e-7)
    # No growth: the second rewrite stores exactly what the first did.
    b1 = ref_load(first)[0]["buffers"][0]["byteLength"]
    b2 = json.loads(
        second.read_bytes()[20 : 20 + struct.unpack_from("<I", second.read_bytes(), 12)[0]]
    )
    assert b2["buffers"][0]["byteLength"] == b1
    assert b1 <= sum(len(b) for b in src_buffers) + 8 * len(src_buffers)


@pytest.mark.parametrize("fps", [24, 30, 60])
@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_resample_stores_increasing_float32_times_and_spec_values(tmp_path, path, fps):
    doc = gltf.read(path)
    out = tmp_path / "dense.glb"
    gltf.write(out, doc, gltf.resample(doc, fps))
    assert validate(out) == []
    ref = ref_channels(path)
    for a, chans in enumerate(ref_channels(out)):
        first = min(c[3][0] for c in ref[a])
        last = max(c[3][-1] for c in ref[a])
        for (node, p, interp, times, values), src in zip(chans, ref[a]):
            assert interp == "LINEAR" and node == src[0] and p == src[1]
            t32 = np.array(times, dtype=np.float32)
            assert np.all(np.diff(t32) > 0)
            assert times[0] == first and times[-1] == last
            assert len(times) in (math.floor((last - first) * fps + 1e-6) + 1,
                                  math.floor((last - first) * fps + 1e-6) + 2)  # fmt: skip
            # The stored values are the source's specification values at the stored times.
            expect = [ref_sample(src[3], src[4], src[2], p, t) for t in times]
            _assert_values(p, values, expect, 3e-7 if p == "rotation" else 1e-6, f"resample {p}")


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_output_in_another_folder_opens_there(tmp_path, path):
    """The sample's buffers are external .bin files: the output embeds them, so it opens
    from any folder (item 8); unreferenced buffers are not copied."""
    work = tmp_path / "in"
    shutil.copytree(path.parent, work)
    doc = gltf.read(work / path.name)
    (tmp_path / "elsewhere").mkdir()
    out = tmp_path / "elsewhere" / "x.gltf"
    gltf.write(out, doc)
    shutil.rmtree(work)  # the output must not depend on the input folder any more
    assert validate(out) == []
    assert len(gltf.read(out).animations) == len(doc.animations)


def test_interpolation_kinds_are_covered():
    """Real files cover LINEAR on every path (and morph weights, skins with animated
    joints), STEP on rotation, translation and scale (oaktree's "idle", one-key samplers) and
    CUBICSPLINE on rotation and scale (castle_world). Not covered by any real file found in a
    package (tests/data/PROVENANCE.md): STEP between two keys and CUBICSPLINE translation or
    weights; those are covered by the generated files of tests/test_gltf.py."""
    kinds = {
        (c.path, c.interpolation)
        for f in FILES
        for a in gltf.read(f).animations
        for c in a.channels
    }
    for path in ("rotation", "translation", "scale"):
        assert (path, "LINEAR") in kinds and (path, "STEP") in kinds, path
    assert ("weights", "LINEAR") in kinds
    assert {("rotation", "CUBICSPLINE"), ("scale", "CUBICSPLINE")} <= kinds
    assert ("translation", "CUBICSPLINE") not in kinds  # the docstring's gap, kept honest
    assert sum(1 for f in FILES if ref_load(f)[0].get("skins")) == 3


OAK = CORPUS / "oak_tree" / "oaktree.gltf"
WORLD = CORPUS / "castle_world" / "world.glb"


def test_step_holds_the_key_in_oaktree_idle():
    """Blender's exporter wrote the rest pose of "idle" as STEP samplers of one key (t =
    0.04 s) on translation, rotation and scale. The specification: before the first key the
    first value, after the last the last, and STEP holds the previous key — so the value is
    that key at, between and outside the key times, bit for bit as stored."""
    doc = gltf.read(OAK)
    (idle, spawn) = doc.animations
    assert (idle.name, spawn.name) == ("idle", "spawn")
    refs = {p: (i, t, v) for _, p, i, t, v in ref_channels(OAK)[0]}
    assert sorted(refs) == ["rotation", "scale", "translation"]
    for ch in idle.channels:
        interp, times, values = refs[ch.path]
        assert ch.interpolation == interp == "STEP" and len(times) == 1
        t = np.array([times[0], times[0] - 1.0, times[0] + 1e-6, times[0] + 0.3, 1e3, -1e3])
        got = np.asarray(ch.evaluate(t))
        expect = np.array([ref_sample(times, values, "STEP", ch.path, x) for x in t])
        np.testing.assert_array_equal(got, np.repeat([values[0]], len(t), axis=0))
        _assert_values(ch.path, got, expect, 0.0, f"STEP {ch.path}")


def test_step_between_keys_holds_the_previous_one_in_the_spawn_keys():
    """The same file's LINEAR "spawn" keys read as a STEP sampler (the channel re-made with
    STEP, as the generated tests cannot give real keys): just before key k+1 the value is
    key k, at key k+1 it is key k+1, as Appendix C says."""
    doc = gltf.read(OAK)
    for ch, (_, p, _, times, values) in zip(doc.animations[1].channels, ref_channels(OAK)[1]):
        step = gltf.Channel(ch.node, ch.path, ch.times, ch.values, "STEP")
        t = np.asarray(times)
        before_next = np.nextafter(t[1:], -np.inf)
        mids = 0.5 * (t[:-1] + t[1:])
        for x, k in [(before_next, np.arange(len(t) - 1)), (mids, np.arange(len(t) - 1)),
                     (t, np.arange(len(t)))]:  # fmt: skip
            got = np.asarray(step.evaluate(x))
            expect = [ref_sample(times, values, "STEP", p, float(y)) for y in x]
            np.testing.assert_array_equal(got, expect)
            np.testing.assert_array_equal(got, np.asarray(values)[k])


def _hermite_unscaled(times, values, t):
    """Appendix C's cubic without the key-interval factor on the tangents: the common
    mistake, only to show the test below tells the two apart."""
    k = max(i for i in range(len(times)) if times[i] <= t)
    u = (t - times[k]) / (times[k + 1] - times[k])
    vk, bk, vk1, ak1 = (values[3 * k + 1], values[3 * k + 2], values[3 * k + 4],
                        values[3 * k + 3])  # fmt: skip
    h = (2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2)
    return [h[0] * a + h[1] * b + h[2] * c + h[3] * d for a, b, c, d in zip(vk, bk, vk1, ak1)]


def test_cubicspline_in_castle_world_is_appendix_c_hermite():
    """world.glb's "gear_rotate" (rotation, 5 keys, 90 degrees apart) and "squeeze" (scale,
    3 keys, zero tangents), uneven key intervals of 0.21 to 0.42 s: quatkit's values at the
    keys, a quarter into each interval, at random times and outside the range equal Appendix C's
    Hermite form with tangents times the key interval (rotations normalized) — and differ
    from the LINEAR reading (both) and the unscaled-tangent one (gear_rotate), so the
    tangents and their scaling are really exercised."""
    doc = gltf.read(WORLD)
    assert [a.name for a in doc.animations] == ["gear_rotate", "squeeze"]
    rng = np.random.default_rng(7)
    for anim, ((_, p, interp, times, values),) in zip(doc.animations, ref_channels(WORLD)):
        (ch,) = anim.channels
        assert ch.interpolation == interp == "CUBICSPLINE" and ch.path == p
        assert ch.values.shape == (len(times), 3, 4 if p == "rotation" else 3)
        # gear_rotate: every used out-tangent non-zero (the last key's is zero and unused);
        # squeeze: all tangents zero (an ease in and out, still not LINEAR).
        used = np.any(np.asarray(values)[3 * np.arange(len(times) - 1) + 2] != 0, axis=1)
        assert np.all(used) if p == "rotation" else not np.any(used)
        t = np.asarray(times)
        # A quarter into each interval (at the midpoint zero tangents match LINEAR).
        mids = t[:-1] + 0.25 * (t[1:] - t[:-1])
        x = np.concatenate([t, mids, rng.uniform(t[0], t[-1], 50), [t[0] - 0.5, t[-1] + 0.5]])
        got = np.asarray(ch.evaluate(x))
        expect = np.array([ref_sample(times, values, interp, p, float(y)) for y in x])
        _assert_values(p, got, expect, 1e-9 if p == "rotation" else 1e-12, f"sample {p}")
        if p == "rotation":
            np.testing.assert_allclose(np.linalg.norm(got, axis=1), 1.0, rtol=0, atol=1e-12)
        unscaled = np.array([_hermite_unscaled(times, values, float(y)) for y in mids])
        linear = np.array([ref_sample(times, values[1::3], "LINEAR", p, float(y)) for y in mids])
        at_mids = got[len(t) : 2 * len(t) - 1]
        for other in (unscaled, linear) if p == "rotation" else (linear,):
            if p == "rotation":
                assert _same_rotation(at_mids, other) > 1e-2
            else:
                assert np.max(np.abs(at_mids - other)) > 1e-2


def test_a_file_without_rotation_names_what_it_animates():
    doc = gltf.read(CORPUS / "AnimatedMorphCube" / "AnimatedMorphCube.gltf")
    assert [a.paths for a in doc.animations] == [["weights"]]
    with pytest.raises(
        gltf.FormatError, match="no animation has a rotation channel; the file has 0 'Square'"
    ):
        doc.tracks()


def test_an_animation_picked_by_name_or_number_in_a_skin():
    """RiggedSimple animates each of its two joints in an animation of its own."""
    path = CORPUS / "RiggedSimple" / "RiggedSimple.gltf"
    doc = gltf.read(path)
    assert [a.name for a in doc.animations] == ["animation0", "animation1"]
    assert [{c[0] for c in chans} for chans in ref_channels(path)] == [{2}, {3}]
    (first,) = doc.tracks()
    (second,) = doc.tracks("animation1")
    assert first.meta["node"] == 2 and second.meta["node"] == 3
    assert doc.tracks(1)[0].name == second.name
    only = gltf.resample(doc, 30, animation="animation1")
    assert only[0] is doc.animations[0]
    assert len(only[1].channels[0].times) > len(doc.animations[1].channels[0].times)


INVALID = Path(__file__).parent / "data" / "gltf_invalid"


def test_a_real_file_that_breaks_the_specification_is_refused_in_one_line(tmp_path, capsys):
    """easy-gltf's box_sparse.glb gives accessor 2 a byteOffset and no bufferView, which the
    specification forbids (the Khronos validator reports UNSATISFIED_DEPENDENCY
    /accessors/2/byteOffset, see PROVENANCE.md): refused by name, nothing written."""
    from quatkit.cli import main

    src = INVALID / "box_sparse.glb"
    before = src.read_bytes()
    with pytest.raises(gltf.FormatError) as err:
        gltf.read(src)
    message = str(err.value)
    assert "\n" not in message and str(src) in message
    assert "accessors[2]: byteOffset without a bufferView" in message
    out = tmp_path / "x.glb"
    assert main(["resample", str(src), "--fps", "30", "-o", str(out)]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "accessors[2]" in lines[0] and not out.exists()
    assert src.read_bytes() == before


def test_report_worst_errors():
    """The worst errors the tests above measured, in the run's accuracy table."""
    for what, err in sorted(WORST.items()):
        unit = "rad" if what.endswith("rotation") else "abs"
        bound = {"sample": 1e-9 if unit == "rad" else 1e-12}.get(what.split()[0])
        bound = bound or (3e-7 if unit == "rad" else 1e-6)
        record_accuracy(f"glTF corpus vs Appendix C: {what}", err, unit, bound)


VALIDATOR = os.environ.get("GLTF_VALIDATOR")  # a folder holding the npm gltf-validator package
_VALIDATE_JS = r"""
const validator = require(process.argv[1]);
const fs = require('fs'), path = require('path');
(async () => {
  const out = {};
  for (const f of process.argv.slice(2)) {
    const r = await validator.validateBytes(new Uint8Array(fs.readFileSync(f)), {
      uri: f, externalResourceFunction: (uri) => Promise.resolve(
        new Uint8Array(fs.readFileSync(path.join(path.dirname(f), decodeURI(uri)))))});
    out[f] = r.issues.messages.filter(m => m.severity <= 1).map(m => m.code + ' ' + m.pointer);
  }
  console.log(JSON.stringify(out));
})();
"""


@pytest.mark.skipif(
    not (VALIDATOR and shutil.which("node")),
    reason="set GLTF_VALIDATOR to the npm gltf-validator package folder (and have node)",
)
def test_the_official_validator_accepts_every_written_file(tmp_path):
    """The Khronos validator (an oracle outside quatkit) on rewrites and resamples of the
    corpus: no error or warning that the source file does not have itself (the old sample
    skins carry mesh-level ones: RiggedFigure's WEIGHTS_0 sums, skinned meshes on non-root
    nodes, simple_skin's joints of zero weight; the rewrites keep meshes as they are). The
    invalid real file is reported where PROVENANCE.md says."""
    import subprocess

    written = {}
    for i, path in enumerate(FILES):
        doc = gltf.read(path)
        for fps, suffix in ((None, ".glb"), (24, ".gltf"), (60, ".glb")):
            out = tmp_path / f"{i}_{fps}{suffix}"
            gltf.write(out, doc, None if fps is None else gltf.resample(doc, fps))
            written[str(out)] = str(path)
    invalid = str(INVALID / "box_sparse.glb")
    res = subprocess.run(
        ["node", "-e", _VALIDATE_JS, VALIDATOR, *map(str, FILES), invalid, *written],
        capture_output=True,
        check=True,
    )
    found = json.loads(res.stdout)
    assert found[invalid] == ["UNSATISFIED_DEPENDENCY /accessors/2/byteOffset"]
    new = {f: set(found[f]) - set(found[src]) for f, src in written.items()}
    assert {f: m for f, m in new.items() if m} == {}
    assert any(found[str(f)] for f in FILES)  # the subtraction above is not vacuous
