"""Real BVH files (tests/data/bvh, see tests/data/PROVENANCE.md) read by quatkit and by an
independent reader written here (tokens -> per-joint channel lists -> R as the product of
the per-channel axis rotations in channel order, with numpy), and the resample rules of
issue 12 (item 1: the output spans the input; item 9: strict by default, lenient on request).
"""

from __future__ import annotations

import functools
import lzma
import re
import warnings
from pathlib import Path

import numpy as np
import pytest

from quatkit.cli import main
from quatkit.io import FormatError, bvh, read_tracks
from quatkit.tracks import END_TOLERANCE, MAX_FRAMES, frame_count, sample_times

DATA = Path(__file__).parent / "data" / "bvh"

#: file -> (frames, frame time, the rotation orders in it)
FILES = {
    "freebvh.bvh": (69, 0.0333333, {"ZYX"}),
    "mocapbank.bvh": (455, 0.033333, {"ZXY"}),
    "cmu_01_01.bvh.xz": (2752, 0.0083333, {"ZYX"}),
    # XYZ and YXZ joints, 6 channels on inner joints too, 0.041667 (1/24 s rounded)
    "bvhtools_test3.bvh.xz": (3089, 0.041667, {"XYZ", "YXZ"}),
    "bvh_anim_simple.bvh": (2, 0.033333333, {"ZXY"}),  # two joints, two frames, ZXY
}


@functools.cache
def _text(name: str) -> str:
    path = DATA / name
    if name.endswith(".xz"):
        with lzma.open(path, "rt", encoding="utf-8", newline=None) as f:
            return f.read()
    return path.read_text(encoding="utf-8")


_CACHE: dict = {}


def _clip(name: str, strict: bool = True) -> bvh.Clip:
    key = (name, strict)
    if key not in _CACHE:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", bvh.LenientWarning)
            _CACHE[key] = bvh.loads(_text(name), name, strict=strict)
    return _CACHE[key]


# --- the independent reader ---


def _axis_matrix(axis: str, degrees: np.ndarray) -> np.ndarray:
    a = np.radians(degrees)
    c, s = np.cos(a), np.sin(a)
    one, zero = np.ones_like(a), np.zeros_like(a)
    if axis == "X":
        rows = [[one, zero, zero], [zero, c, -s], [zero, s, c]]
    elif axis == "Y":
        rows = [[c, zero, s], [zero, one, zero], [-s, zero, c]]
    else:
        rows = [[c, -s, zero], [s, c, zero], [zero, zero, one]]
    return np.moveaxis(np.array(rows), (0, 1), (-2, -1))


@functools.cache
def reference_read(text: str):
    """(joint names, per-joint channel names, frames array, frame time), by a flat scan:
    a joint starts at ROOT/JOINT, 'End Site' blocks carry no channels."""
    tokens = text.split()
    motion = tokens.index("MOTION")
    names, channels = [], []
    i = 0
    while i < motion:
        t = tokens[i]
        if t in ("ROOT", "JOINT"):
            names.append(tokens[i + 1])
            channels.append(None)
            i += 2
        elif t == "CHANNELS":
            n = int(tokens[i + 1])
            channels[-1] = tokens[i + 2 : i + 2 + n]
            i += 2 + n
        else:
            i += 1
    assert tokens[motion + 1] == "Frames:" and tokens[motion + 3 : motion + 5] == ["Frame", "Time:"]
    frame_time = float(tokens[motion + 5])
    body = text[text.index("Frame Time:") :].split("\n", 1)[1]
    rows = [line.split() for line in body.splitlines() if line.strip()]
    frames = np.array(rows, dtype=float)
    return names, channels, frames, frame_time


def reference_matrices(channels: list[str], values: np.ndarray) -> np.ndarray:
    """R = R_c1 . R_c2 . R_c3 for the rotation channels in the order listed."""
    r = np.broadcast_to(np.eye(3), (len(values), 3, 3)).copy()
    for k, ch in enumerate(channels):
        if ch.lower().endswith("rotation"):
            r = r @ _axis_matrix(ch[0].upper(), values[:, k])
    return r


@pytest.mark.parametrize("name", list(FILES))
def test_real_file_matches_the_independent_reader(name):
    frames_expected, dt, orders = FILES[name]
    clip = _clip(name)
    names, channels, frames, frame_time = reference_read(_text(name))
    assert clip.frame_count == frames_expected == len(frames)
    assert clip.frame_time == frame_time == dt
    assert [j.name for j in clip.joints] == names
    assert {j.sequence for j in clip.joints if j.sequence} == orders
    np.testing.assert_array_equal(clip.frames, frames)
    tracks = clip.tracks(progress_bar=False)
    at = 0
    worst = 0.0
    for tr, chans in zip(tracks, channels):
        values = frames[:, at : at + len(chans)]
        at += len(chans)
        ref = reference_matrices(chans, values)
        worst = max(worst, float(np.abs(tr.rotations.as_matrix() - ref).max()))
        for k, ch in enumerate(chans):
            if ch.lower().endswith("position"):
                np.testing.assert_array_equal(tr.translations[:, "XYZ".index(ch[0])], values[:, k])
    assert worst < 1e-13, worst


@pytest.mark.parametrize("name", list(FILES))
def test_real_file_text_round_trip(name):
    clip = _clip(name)
    again = bvh.loads(bvh.dumps(clip), "again.bvh")
    np.testing.assert_array_equal(again.frames, clip.frames)
    assert again.frame_time == clip.frame_time
    assert [j.channels for j in again.joints] == [j.channels for j in clip.joints]
    assert [j.parent for j in again.joints] == [j.parent for j in clip.joints]


def _max_angle_deg(r1: np.ndarray, r2: np.ndarray) -> float:
    """Largest rotation angle between matrix stacks: atan2 of the skew and symmetric parts of
    R1^T R2 (accurate near zero, unlike arccos of the trace)."""
    rel = np.einsum("...ji,...jk->...ik", r1, r2)
    skew = np.stack(
        [
            rel[..., 2, 1] - rel[..., 1, 2],
            rel[..., 0, 2] - rel[..., 2, 0],
            rel[..., 1, 0] - rel[..., 0, 1],
        ],
        axis=-1,
    )
    sin = np.linalg.norm(skew, axis=-1) / 2
    cos = (np.trace(rel, axis1=-2, axis2=-1) - 1) / 2
    return float(np.degrees(np.arctan2(sin, cos)).max())


@pytest.mark.parametrize(
    "name, fps, frames",
    [
        ("mocapbank.bvh", 60, 909),  # 454 steps of 0.033333 s: 908 output steps, last kept
        ("freebvh.bvh", 60, 137),  # 68 steps of 0.0333333 s
        ("mocapbank.bvh", 120, 1817),
        ("cmu_01_01.bvh.xz", 120, 2752),  # 2751 steps of 0.0083333: 1/120 s rounded
        ("cmu_01_01.bvh.xz", 30, 688),  # 687.75 steps: not whole, stops at the last whole
        ("bvhtools_test3.bvh.xz", 24, 3089),  # 3088 steps of 0.041667 s (1/24 s rounded)
        ("bvhtools_test3.bvh.xz", 60, 7721),  # the same span is 7720 steps of 1/60 s
        ("bvh_anim_simple.bvh", 60, 3),  # one step of 0.033333333 s is two of 1/60 s
    ],
)
def test_resample_spans_the_input(name, fps, frames):
    clip = _clip(name)
    dense = clip.resample(fps, progress_bar=False)
    assert dense.frame_count == frames
    assert dense.frame_time == 1 / fps
    _, channels, values, _ = reference_read(_text(name))
    out_values = dense.frames
    steps = (clip.frame_count - 1) * clip.frame_time * fps
    tol = min(max(END_TOLERANCE[0], END_TOLERANCE[1] * steps), END_TOLERANCE[2])
    keeps_last = abs(steps - round(steps)) <= tol
    at = 0
    for chans in channels:
        cols = slice(at, at + len(chans))
        at += len(chans)
        a = reference_matrices(chans, values[[0, -1], cols])
        b = reference_matrices(chans, out_values[[0, -1], cols])
        assert _max_angle_deg(a[:1], b[:1]) < 1e-6  # first key kept
        if keeps_last:
            assert _max_angle_deg(a[1:], b[1:]) < 1e-6  # last key kept


@pytest.mark.parametrize(
    "name", ["freebvh.bvh", "mocapbank.bvh", "bvhtools_test3.bvh.xz", "bvh_anim_simple.bvh"]
)
def test_resample_at_the_files_own_rate_reproduces_it(name):
    clip = _clip(name)
    same = clip.resample(1 / clip.frame_time, progress_bar=False)
    assert same.frame_count == clip.frame_count
    _, channels, values, _ = reference_read(_text(name))
    at = 0
    for chans in channels:
        cols = slice(at, at + len(chans))
        at += len(chans)
        a = reference_matrices(chans, values[:, cols])
        b = reference_matrices(chans, same.frames[:, cols])
        assert _max_angle_deg(a, b) < 1e-9  # measured 6e-13 deg
    # the file's own numbers come back, up to whole turns where the file itself jumps by more
    # than half a turn between frames (quatkit writes continuous channels)
    diff = same.frames - clip.frames
    assert np.abs((diff + 180) % 360 - 180).max() < 1e-4
    assert np.abs(np.diff(same.frames, axis=0)).max() <= 180


def test_boxing_toes_strict_says_how_to_proceed():
    with pytest.raises(
        FormatError, match=r"'Frames: 3069' but the file has 3070 frame lines.*--lenient"
    ):
        bvh.loads(_text("Boxing_Toes.bvh.xz"), "Boxing_Toes.bvh")


def test_boxing_toes_lenient_reads_every_line_and_reports_it():
    text = _text("Boxing_Toes.bvh.xz")
    with pytest.warns(bvh.LenientWarning, match="'Frames: 3069' but 3070 frame lines"):
        clip = bvh.loads(text, "Boxing_Toes.bvh", strict=False)
    names, channels, frames, frame_time = reference_read(text)
    assert clip.frame_count == 3070 == len(frames)
    assert len(clip.fixes) == 1
    np.testing.assert_array_equal(clip.frames, frames)
    assert {j.sequence for j in clip.joints} == {"ZXY"}
    tr = clip.tracks(progress_bar=False)[3]
    ref = reference_matrices(channels[3], frames[:, sum(map(len, channels[:3])) :][:, :3])
    assert np.abs(tr.rotations.as_matrix() - ref).max() < 1e-13


def test_lenient_drops_a_cut_short_last_line():
    text = _text("freebvh.bvh").rstrip("\n")
    cut = text[: text.rstrip().rfind(" ")]  # the last value of the last frame removed
    with pytest.raises(FormatError, match="frame 68 has"):
        bvh.loads(cut, "cut.bvh")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        clip = bvh.loads(cut, "cut.bvh", strict=False)
    assert clip.frame_count == 68
    messages = [str(w.message) for w in caught]
    assert messages == clip.fixes and len(messages) == 2
    assert "last frame line has 167 of 168 values; dropped" in messages[0]
    assert "'Frames: 69' but 68 frame lines" in messages[1]


def test_cli_lenient_flag(tmp_path, capsys):
    src = tmp_path / "Boxing_Toes.bvh"
    src.write_text(_text("Boxing_Toes.bvh.xz"))
    out = tmp_path / "b.json"
    assert main(["resample", str(src), "--fps", "10", "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--lenient" in err[0] and str(src) in err[0]
    assert not out.exists()
    assert main(["resample", str(src), "--fps", "10", "--lenient", "-o", str(out)]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "warning:" in err[0] and "3070" in err[0]
    tracks = read_tracks(out)
    assert len(tracks[0]) == 307  # 30.69 s at 10 fps: whole frames 0..306
    assert tracks[0].times[-1] == pytest.approx(30.6)
    with pytest.warns(bvh.LenientWarning):
        assert len(read_tracks(src, strict=False)[0]) == 3070


def test_bvh_to_json_round_trip_of_a_real_file(tmp_path):
    src = tmp_path / "m.bvh"
    src.write_text(_text("mocapbank.bvh"))
    out = tmp_path / "m.json"
    assert main(["interpolate", str(src), "--fps", "60", "-o", str(out)]) == 0
    dense = read_tracks(out)
    clip = _clip("mocapbank.bvh")
    assert all(len(t) == 909 for t in dense)
    assert dense[0].times[-1] == clip.duration  # last key time kept exactly
    names, channels, values, _ = reference_read(_text("mocapbank.bvh"))
    for k in (0, 5, 18):
        at = sum(len(c) for c in channels[:k])
        ref = reference_matrices(channels[k], values[:, at : at + len(channels[k])])
        got = dense[k].rotations.as_matrix()
        assert _max_angle_deg(got[[0, -1]], ref[[0, -1]]) < 1e-6  # first and last key kept


# --- sample_times, the rule glTF and BVH share ---


@pytest.mark.parametrize(
    "span, fps, n, last",
    [
        (454 * 0.033333, 60, 909, 454 * 0.033333),
        (454 * 0.0333333, 60, 909, 454 * 0.0333333),
        (68 * 0.0333333, 60, 137, 68 * 0.0333333),
        (2.0, 4, 9, 2.0),
        (1.1, 4, 6, 1.1),  # not whole: t1 appended after 1.0
        (1e-9, 30, 2, 1e-9),  # far below one frame: both ends
    ],
)
def test_sample_times_closed_form(span, fps, n, last):
    t = sample_times(0.0, span, fps)
    assert len(t) == n and t[0] == 0.0 and t[-1] == last
    assert np.all(np.diff(t) > 0)
    np.testing.assert_allclose(t[1:-1], np.arange(1, n - 1) / fps, rtol=0, atol=1e-15)


def test_sample_times_whole_means_whole_for_long_outputs():
    """1e-4 of 1e5 frames would be 10 frames; the quarter-frame cap keeps a span of 99 999.5
    frames from being called whole (closed form: floor, then t1 appended)."""
    t = sample_times(0.0, 99_999.5, 1.0, max_frames=200_000)
    assert len(t) == 100_001 and t[-2] == 99_999.0 and t[-1] == 99_999.5
    t = sample_times(0.0, 99_999.9, 1.0, max_frames=200_000)  # 0.1 frame off: whole
    assert len(t) == 100_001 and t[-1] == 99_999.9 and t[-2] == 99_999.0


def test_sample_times_uniform_stops_at_the_last_whole_frame():
    assert sample_times(0.0, 1.1, 4, uniform=True).tolist() == [0, 0.25, 0.5, 0.75, 1.0]


@pytest.mark.parametrize("fps", [0, -1, float("nan"), float("inf")])
def test_sample_times_rejects_bad_fps(fps):
    with pytest.raises(ValueError, match="--fps must be a positive number"):
        sample_times(0.0, 1.0, fps)


@pytest.mark.parametrize("fps", [1e10, 1e308])
def test_sample_times_bounds_the_output(fps):
    with pytest.raises(ValueError, match=r"more than the limit of 1000000.*--max-frames"):
        sample_times(0.0, 2.0, fps)
    assert frame_count(2.0, 1e6, max_frames=2_000_001) == (2_000_000, True)
    assert MAX_FRAMES == 1_000_000


def test_cli_max_frames_raises_the_bound(tmp_path, capsys):
    src = tmp_path / "f.bvh"
    src.write_text(
        "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\n"
        "MOTION\nFrames: 3\nFrame Time: 1\n0 0 0\n10 0 0\n20 0 0\n"
    )
    out = tmp_path / "f.json"
    argv = ["interpolate", str(src), "--fps", "3000", "-o", str(out)]
    assert main([*argv, "--max-frames", "5000"]) == 2
    err = capsys.readouterr().err
    assert "more than the limit of 5000" in err and "--max-frames" in err and not out.exists()
    assert main([*argv, "--max-frames", "7000"]) == 0
    assert len(read_tracks(out)[0]) == 6001


def test_real_file_names_are_recorded_in_provenance():
    text = (Path(__file__).parent / "data" / "PROVENANCE.md").read_text()
    for name in [*FILES, "Boxing_Toes.bvh.xz"]:
        assert re.search(rf"\|\s*bvh/{re.escape(name)}\s*\|", text), name


def test_mixed_per_joint_orders_on_real_motion():
    """The mocapbank motion rewritten with each joint in another of the six orders (angles
    from scipy, an outside reference), positions first or last: quatkit must read the same
    matrices, per joint in its own order."""
    spt = pytest.importorskip("scipy.spatial.transform")
    text = _text("mocapbank.bvh")
    names, channels, values, frame_time = reference_read(text)
    orders = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
    lines, cols, refs, at = ["HIERARCHY"], [], [], 0
    # a flat chain keeps the rewrite simple; the hierarchy is not what is tested here
    for k, (name, chans) in enumerate(zip(names, channels)):
        ref = reference_matrices(chans, values[:, at : at + len(chans)])
        refs.append(ref)
        pos = [values[:, at + i] for i, c in enumerate(chans) if c.endswith("position")]
        at += len(chans)
        seq = orders[k % 6]
        angles = spt.Rotation.from_matrix(ref).as_euler(seq, degrees=True)
        rot_names = [f"{a}rotation" for a in seq]
        pos_names = ["Xposition", "Yposition", "Zposition"][: len(pos)]
        if k % 2:
            names_k, data_k = rot_names + pos_names, [*angles.T, *pos]
        else:
            names_k, data_k = pos_names + rot_names, [*pos, *angles.T]
        cols.extend(data_k)
        lines += [f"{'ROOT' if k == 0 else 'JOINT'} {name}", "{", "OFFSET 0 1 0"]
        lines.append(f"CHANNELS {len(names_k)} {' '.join(names_k)}")
    lines += ["}"] * len(names)
    lines += ["MOTION", f"Frames: {len(values)}", f"Frame Time: {frame_time}"]
    table = np.column_stack(cols)
    lines += [" ".join(repr(float(x)) for x in row) for row in table]
    clip = bvh.loads("\n".join(lines) + "\n", "mixed.bvh")
    assert {j.sequence for j in clip.joints} == set(orders)
    worst = max(
        float(np.abs(tr.rotations.as_matrix() - ref).max())
        for tr, ref in zip(clip.tracks(progress_bar=False), refs)
    )
    assert worst < 1e-12, worst


@pytest.mark.parametrize("name", ["freebvh.bvh", "mocapbank.bvh"])
def test_crlf_files_read_from_disk_as_the_reference_decodes_their_bytes(name):
    """Both ship with CRLF line ends (bvhtoolbox's sdist): read from the path, the bytes'
    own line ends reach the parser, not the newline translation of _text."""
    raw = (DATA / name).read_bytes()
    assert raw.count(b"\r\n") == raw.count(b"\n") > 0
    names, channels, frames, frame_time = reference_read(raw.decode("ascii"))
    clip = bvh.read(DATA / name)
    assert [j.name for j in clip.joints] == names
    assert [list(j.channels) for j in clip.joints] == [c or [] for c in channels]
    assert clip.frame_time == frame_time
    np.testing.assert_array_equal(clip.frames, frames)
