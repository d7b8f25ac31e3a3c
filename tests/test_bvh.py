"""BVH: the strict reader (hierarchy, per-joint channel orders, errors with line and
token), the writer, and resampling (own rate reproduces the clip, a higher rate passes
through the original frames). scipy's from_euler is the oracle for channel conversion."""

from __future__ import annotations

import numpy as np
import pytest
from pipeline_files import bvh_frames, bvh_text
from scipy.spatial.transform import Rotation as SciRot

from quatkit.io import FormatError, bvh


@pytest.fixture
def clip():
    return bvh.loads(bvh_text(), "walk.bvh")


def test_hierarchy_and_channel_orders(clip):
    assert [j.name for j in clip.joints] == ["Hips", "Spine", "Head"]
    assert [j.parent for j in clip.joints] == [-1, 0, 1]
    assert [j.sequence for j in clip.joints] == ["ZXY", "YXZ", "Z"]
    np.testing.assert_array_equal(clip.joints[2].offset, [0, 8, 1])
    np.testing.assert_array_equal(clip.joints[2].end_site, [0, 3, 0])
    assert clip.frame_count == 31 and np.isclose(clip.frame_time, 1 / 30)


def test_channels_become_quaternions_in_each_joints_sequence(clip):
    hips, spine, head = clip.tracks()
    f = bvh_frames()
    # Rotation channels apply in the listed order: Zrot Xrot Yrot means Rz Rx Ry = "ZXY".
    for track, cols, seq in ((hips, [3, 4, 5], "ZXY"), (spine, [6, 7, 8], "YXZ"), (head, [9], "Z")):
        ref = SciRot.from_euler(seq, f[:, cols], degrees=True)
        # two float64 implementations, each within ~1.5 eps of exact: 1e-15 apart at most
        assert np.max(np.abs(track.rotations.as_matrix() - ref.as_matrix())) < 1e-15
    np.testing.assert_array_equal(hips.translations, f[:, :3])
    np.testing.assert_array_equal(head.translations, np.tile([0, 8, 1], (31, 1)))
    # Order matters: Rz Rx Ry is not Rx Ry Rz.
    other = SciRot.from_euler("XYZ", f[:, [4, 5, 3]], degrees=True)
    assert np.max(np.abs(hips.rotations.as_matrix() - other.as_matrix())) > 1e-2


def test_write_then_read_is_exact(clip, tmp_path):
    bvh.write(tmp_path / "w.bvh", clip)
    back = bvh.read(tmp_path / "w.bvh")
    np.testing.assert_array_equal(back.frames, clip.frames)
    assert [(j.name, j.parent, j.channels) for j in back.joints] == [
        (j.name, j.parent, j.channels) for j in clip.joints
    ]
    assert back.frame_time == clip.frame_time


@pytest.mark.parametrize("method", ["slerp", "catmull-rom", "squad", "min-accel"])
def test_resample_at_own_rate_reproduces_the_clip(clip, method):
    same = clip.resample(30, method)
    assert same.frame_count == clip.frame_count
    assert np.max(np.abs(same.frames - clip.frames)) < 1e-9


@pytest.mark.parametrize("method", ["slerp", "squad", "bspline"])
def test_resample_higher_rate_passes_through_the_frames(clip, method):
    dense = clip.resample(90, method)
    assert dense.frame_count == 91
    assert np.max(np.abs(dense.frames[::3] - clip.frames)) < 1e-8
    # in between: a single-axis joint stays about its axis, angles are continuous
    head = dense.frames[:, 9]
    assert np.max(np.abs(np.diff(head))) < 2.0


def test_resample_slerp_between_frames_is_the_geodesic_midpoint(clip):
    dense = clip.resample(60, "slerp")
    f = bvh_frames()
    a = SciRot.from_euler("ZXY", f[0, 3:6], degrees=True)
    b = SciRot.from_euler("ZXY", f[1, 3:6], degrees=True)
    mid = a * SciRot.from_rotvec((a.inv() * b).as_rotvec() / 2)
    got = SciRot.from_euler("ZXY", dense.frames[1, 3:6], degrees=True)
    assert (got.inv() * mid).magnitude() < 1e-14
    assert np.isclose(dense.frames[1, 0], (f[0, 0] + f[1, 0]) / 2)


def _broken(old: str, new: str) -> str:
    text = bvh_text(3)
    assert old in text
    return text.replace(old, new, 1)


BVH_ERRORS = [
    (("HIERARCHY", "HIERARCH"), "line 1: expected 'HIERARCHY', got 'HIERARCH'"),
    (("JOINT Spine\n\t{", "JOINT Spine\n"), "line 8: expected '{', got 'OFFSET'"),
    (
        ("Yrotation Xrotation Zrotation", "Yrotation Xrotation Wrotation"),
        "line 9: unknown channel 'Wrotation' of joint 'Spine'",
    ),
    (
        ("OFFSET 0 10 0", "OFFSET 0 ten 0"),
        "line 8: expected a number for Spine OFFSET y, got 'ten'",
    ),
    (("CHANNELS 1 Zrotation", "CHANNELS one Zrotation"), "channel count of joint 'Head'"),
    (("Frames: 3", "Frames: 4"), "'Frames: 4' but the file has 3 frame lines"),
    (("Frame Time: 0.03333333333333333", "Frame Time: 0"), "Frame Time must be positive"),
    (("Frames: 3", "Frames: x"), "frame count must be a non-negative integer"),
    (("CHANNELS 1 Zrotation", "CHANNELS 2 Zrotation Zrotation"), "repeated in joint 'Head'"),
]


@pytest.mark.parametrize("edit,message", BVH_ERRORS)
def test_malformed_bvh_names_line_and_token(edit, message):
    with pytest.raises(FormatError) as info:
        bvh.loads(_broken(*edit), "bad.bvh")
    assert str(info.value).startswith("bad.bvh, line ") and message in str(info.value)


def test_short_frame_line_and_bad_values_are_named():
    lines = bvh_text(3).splitlines()
    lines[-2] = " ".join(lines[-2].split()[:-1])
    with pytest.raises(FormatError, match=r"line 25: frame 1 has 9 values, the hierarchy has 10"):
        bvh.loads("\n".join(lines), "bad.bvh")
    lines = bvh_text(3).splitlines()
    lines[-1] = lines[-1].replace(lines[-1].split()[2], "nan", 1)
    with pytest.raises(FormatError, match="line 26: frame value is not finite"):
        bvh.loads("\n".join(lines), "bad.bvh")
    lines[-1] = lines[-1].replace("nan", "1e", 1)
    with pytest.raises(FormatError, match="line 26: frame value '1e' is not a number"):
        bvh.loads("\n".join(lines), "bad.bvh")
    with pytest.raises(FormatError, match="line 1: unexpected end of file"):
        bvh.loads("", "empty.bvh")
    with pytest.raises(FormatError, match="unexpected end of file, expected 'JOINT', 'End'"):
        bvh.loads(bvh_text(3).split("MOTION")[0][:-4], "cut.bvh")


def test_resample_rejects_bad_rates_and_methods(clip):
    with pytest.raises(ValueError, match="positive"):
        clip.resample(0)
    with pytest.raises(ValueError, match="unknown method 'cubic'"):
        clip.resample(60, "cubic")
