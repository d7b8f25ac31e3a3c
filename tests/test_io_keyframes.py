"""JSON and CSV keyframe files: round trips in every representation, scipy as the oracle
for Euler keys, and one-line errors that name the file, line and column."""

from __future__ import annotations

import numpy as np
import pytest
from pipeline_files import keys_json
from scipy.spatial.transform import Rotation as SciRot

from quatkit import Rotation
from quatkit.io import FormatError, keyframes_csv, keyframes_json, read_tracks, write_tracks
from quatkit.tracks import Track

REPS = [
    ("quat", "", False),
    ("quat-wxyz", "", False),
    ("matrix", "", False),
    ("rotvec", "", False),
    ("euler", "ZYX", True),
    ("euler", "xzx", False),
]


def _tracks():
    rng = np.random.default_rng(4)
    q = rng.normal(size=(6, 4))
    a = Track(
        "a",
        np.cumsum(rng.uniform(0.1, 1, 6)),
        Rotation.from_quat(q),
        translations=rng.normal(size=(6, 3)),
        scales=rng.uniform(0.5, 2, (6, 3)),
    )
    b = Track("b", [0.0, 0.5, 2.0], Rotation.from_rotvec(rng.normal(size=(3, 3))))
    return [a, b]


def _same_rotations(r1, r2, tol=2e-15):
    assert np.max(r1.angle_to(r2)) < tol


@pytest.mark.parametrize("suffix", [".json", ".csv"])
@pytest.mark.parametrize("rep,seq,deg", REPS)
def test_round_trip_every_representation(tmp_path, suffix, rep, seq, deg):
    tracks = _tracks()
    if suffix == ".csv" and rep == "rotvec" and deg:
        pytest.skip("CSV rotation vectors are radians")
    path = tmp_path / f"keys{suffix}"
    write_tracks(path, tracks, rotation=rep, sequence=seq, degrees=deg)
    back = read_tracks(path)
    assert [t.name for t in back] == ["a", "b"]
    for t0, t1 in zip(tracks, back):
        np.testing.assert_array_equal(t0.times, t1.times)
        _same_rotations(t0.rotations, t1.rotations, tol=4e-15 if rep == "matrix" else 2e-15)
    np.testing.assert_array_equal(back[0].translations, tracks[0].translations)
    np.testing.assert_array_equal(back[0].scales, tracks[0].scales)
    assert not list(tmp_path.glob(".*.part"))


def test_json_euler_keys_match_scipy():
    (track,) = keyframes_json.loads(keys_json())
    euler = [[0, 0, 0], [90, 10, 0], [120, 30, 20], [60, 0, 45]]
    expect = SciRot.from_euler("ZYX", euler, degrees=True).as_quat()
    _same_rotations(track.rotations, Rotation.from_quat(expect))
    assert track.translations[2].tolist() == [1, 1, 0]


def test_csv_scalar_first_columns_and_tracks():
    text = "track,time,qw,qx,qy,qz\nA,0,1,0,0,0\nB,0,0,0,0,1\nA,1,0,0,0,1\nB,2,1,0,0,0\n"
    a, b = keyframes_csv.loads(text)
    assert (a.name, b.name) == ("A", "B")
    np.testing.assert_array_equal(a.rotations.as_quat(), [[0, 0, 0, 1], [0, 0, 1, 0]])
    np.testing.assert_array_equal(b.times, [0, 2])


def test_csv_euler_columns_in_degrees_match_scipy():
    text = "time,euler_XYZ_deg_1,euler_XYZ_deg_2,euler_XYZ_deg_3\n0,10,20,30\n1,-40,5,170\n"
    (track,) = keyframes_csv.loads(text)
    ref = SciRot.from_euler("XYZ", [[10, 20, 30], [-40, 5, 170]], degrees=True)
    _same_rotations(track.rotations, Rotation.from_quat(ref.as_quat()))


JSON_ERRORS = [
    ('{"times": [0, 1]', "line 1: invalid JSON"),
    ("[1, 2]", "top level must be a JSON object"),
    ('{"rotation": {"values": []}}', "missing 'times'"),
    (
        '{"times": [0, 1], "rotation": {"type": "spin", "values": [[0,0,0,1],[0,0,0,1]]}}',
        "rotation.type: 'spin'",
    ),
    ('{"times": [0, 1], "rotation": {"values": [[0,0,0,1]]}}', "expected 2 keys of 4 numbers"),
    (
        '{"times": [0, 0], "rotation": {"values": [[0,0,0,1],[0,0,0,1]]}}',
        "key 1 (t = 0.0) does not come after key 0",
    ),
    (
        '{"times": [0, 1], "rotation": {"values": [[0,0,0,1],[0,0,NaN,1]]}}',
        "rotation.values[1]: value is not finite",
    ),
    ('{"times": [0, 1], "rotation": {"values": [[0,0,0,1],[0,0,0,0]]}}', "zero norm"),
    ('{"times": [0, "a"], "rotation": {"values": [[0,0,0,1],[0,0,0,1]]}}', "list of numbers"),
    (
        '{"times": [0, 1], "rotation": {"type": "euler", "values": [[0,0,0],[0,0,1]]}}',
        "need a sequence",
    ),
    (
        '{"tracks": [{"times": [0, 1], "rotation": {"values": [[0,0,0,1],[0,0,0,1]]},'
        ' "translation": [[0,0,0]]}]}',
        "tracks[0].translation: expected 2 keys",
    ),
]


@pytest.mark.parametrize("text,message", JSON_ERRORS)
def test_json_errors_name_the_place(text, message):
    with pytest.raises(FormatError) as info:
        keyframes_json.loads(text, "k.json")
    assert str(info.value).startswith("k.json") and message in str(info.value)
    assert "\n" not in str(info.value)


CSV_ERRORS = [
    ("", "empty file"),
    ("t,qx,qy,qz,qw\n0,0,0,0,1\n", "no 'time' column"),
    ("time,a,b\n0,1,2\n", "no rotation columns"),
    ("time,qx,qy,qz,qw,rx,ry,rz\n0,0,0,0,1,0,0,0\n", "more than one rotation"),
    ("time,qx,qy,qz,qw\n0,0,0,0,1\n1,0,0,x,1\n", "line 3, column 'qz': 'x' is not a number"),
    ("time,qx,qy,qz,qw\n0,0,0,0,1\n1,0,0,1\n", "line 3: 4 fields, the header has 5"),
    ("time,qx,qy,qz,qw\n0,0,0,0,1\n0,0,0,1,0\n", "line 3: time 0.0 does not increase"),
    ("time,qx,qy,qz,qw\n0,0,0,0,1\n1,0,0,inf,0\n", "line 3, column 'qz': inf is not finite"),
    ("time,time,qx,qy,qz,qw\n", "duplicate column 'time'"),
    ("time,qx,qy,qz,qw,tx,ty\n0,0,0,0,1,0,0\n", "column 'tz' missing"),
    ("time,euler_ZYX_deg_1,euler_ZYX_deg_2\n0,1,2\n", "need _1, _2 and _3"),
    ("time,qx,qy,qz,qw\n", "header but no keys"),
    ("time,qx,qy,qz,qw\n0,0,0,0,0\n1,0,0,0,1\n", "zero norm"),
]


@pytest.mark.parametrize("text,message", CSV_ERRORS)
def test_csv_errors_name_the_line_and_column(text, message):
    with pytest.raises(FormatError) as info:
        keyframes_csv.loads(text, "k.csv")
    assert str(info.value).startswith("k.csv") and message in str(info.value)


def test_unreadable_paths_and_unknown_suffixes(tmp_path):
    with pytest.raises(FormatError, match="no such file"):
        read_tracks(tmp_path / "missing.json")
    with pytest.raises(FormatError, match="is a directory"):
        read_tracks(tmp_path / "d.json") if (tmp_path / "d.json").mkdir() is None else None
    (tmp_path / "bin.csv").write_bytes(b"\xff\xfe\x00")
    with pytest.raises(FormatError, match="not UTF-8"):
        read_tracks(tmp_path / "bin.csv")
    with pytest.raises(ValueError, match="unknown file type '.txt'"):
        read_tracks(tmp_path / "keys.txt")


def test_failed_write_leaves_no_file(tmp_path):
    out = tmp_path / "out.csv"
    with pytest.raises(ValueError, match="sequence"):
        write_tracks(out, _tracks(), rotation="euler", sequence="")
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(OSError, match="does not exist"):
        write_tracks(tmp_path / "nodir" / "x.json", _tracks())


def test_track_validation_names_the_key():
    r = Rotation.from_quat([[0, 0, 0, 1.0]] * 3)
    with pytest.raises(ValueError, match="key 2 .* does not come after key 1"):
        Track("x", [0, 1, 1], r)
    with pytest.raises(ValueError, match="3 times but 2 rotations"):
        Track("x", [0, 1, 2], r[:2])
    with pytest.raises(ValueError, match="translations of key 1 is not finite"):
        Track("x", [0, 1, 2], r, translations=[[0, 0, 0], [0, np.nan, 0], [0, 0, 0]])


def test_fuzz_regressions_replay_without_other_exceptions():
    """Inputs fuzz/python/fuzz_parsers.py found (each once raised something other than a
    FormatError) are replayed through the same contract check."""
    import pathlib
    import sys

    fuzz = pathlib.Path(__file__).resolve().parents[1] / "fuzz"
    sys.path.insert(0, str(fuzz / "python"))
    from parser_contract import check_input

    inputs = sorted((fuzz / "regressions" / "parsers").iterdir())
    assert inputs
    for path in inputs:
        check_input(path.read_bytes())
