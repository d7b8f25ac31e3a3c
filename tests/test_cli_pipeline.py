"""Every ``quatkit`` command run as a subprocess on generated files, its outputs checked
against closed forms or scipy; user mistakes exit 2 with one line and leave no file."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from pipeline_files import bvh_text, gltf_clip, keys_json
from scipy.spatial.transform import Rotation as SciRot

from quatkit.io import bvh, gltf, read_tracks
from quatkit.io.gltf_checks import validate


def quatkit(*args, cwd, ok=True):
    out = subprocess.run(
        [sys.executable, "-m", "quatkit", *map(str, args)], cwd=cwd, capture_output=True, text=True
    )
    if ok:
        assert out.returncode == 0, out.stderr
    return out


@pytest.fixture
def files(tmp_path):
    (tmp_path / "keys.json").write_text(keys_json())
    (tmp_path / "walk.bvh").write_text(bvh_text())
    gltf_clip(tmp_path / "clip.glb")
    return tmp_path


@pytest.mark.parametrize(
    "method",
    [
        "slerp",
        "catmull-rom",
        "squad",
        "kochanek-bartels",
        "bspline",
        "min-accel",
        "rotation-spline",
        "step",
    ],
)
@pytest.mark.parametrize("suffix", [".json", ".csv", ".glb"])
def test_interpolate_writes_dense_tracks_through_the_keys(files, method, suffix):
    out = files / f"dense{suffix}"
    res = quatkit("interpolate", "keys.json", "--method", method, "--fps", 4, "-o", out, cwd=files)
    assert "13 frames" in res.stdout
    (track,) = read_tracks(out)
    np.testing.assert_allclose(track.times, np.arange(13) / 4)
    keys = SciRot.from_euler(
        "ZYX", [[0, 0, 0], [90, 10, 0], [120, 30, 20], [60, 0, 45]], degrees=True
    )
    got = SciRot.from_quat(track.rotations.as_quat()[[0, 4, 10, 12]])
    tol = 3e-7 if suffix == ".glb" else 1e-12
    assert np.max((got.inv() * keys).magnitude()) < tol
    np.testing.assert_allclose(
        track.translations[[0, 4, 10, 12]], [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]], atol=1e-6
    )
    if suffix == ".glb":
        assert validate(out) == []


def test_convert_a_value_each_way(files):
    res = quatkit(
        "convert",
        "0",
        "0",
        "0.7071067811865476",
        "0.7071067811865476",
        "--to",
        "euler",
        "--seq",
        "ZYX",
        "--degrees",
        cwd=files,
    )
    np.testing.assert_allclose([float(x) for x in res.stdout.split()], [90, 0, 0], atol=1e-12)
    res = quatkit("convert", "90,0,0", "--from", "euler", "--degrees", "--to", "matrix", cwd=files)
    m = np.array([[float(x) for x in line.split()] for line in res.stdout.splitlines()])
    np.testing.assert_allclose(m, [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)
    res = quatkit(
        "convert", "0", "0", "3.141592653589793", "--from", "rotvec", "--to", "quat-wxyz", cwd=files
    )
    np.testing.assert_allclose([float(x) for x in res.stdout.split()], [0, 0, 0, 1], atol=1e-15)


def test_convert_a_file(files):
    quatkit("convert", "keys.json", "--to", "rotvec", "-o", "keys.csv", cwd=files)
    header = (files / "keys.csv").read_text().splitlines()[0]
    assert header == "time,rx,ry,rz,tx,ty,tz"
    a, b = read_tracks(files / "keys.json")[0], read_tracks(files / "keys.csv")[0]
    assert np.max(a.rotations.angle_to(b.rotations)) < 1e-15


def test_resample_bvh_to_bvh_and_gltf(files):
    quatkit("resample", "walk.bvh", "--fps", 60, "--method", "squad", "-o", "w60.bvh", cwd=files)
    clip, dense = bvh.read(files / "walk.bvh"), bvh.read(files / "w60.bvh")
    assert dense.frame_count == 61
    assert np.max(np.abs(dense.frames[::2] - clip.frames)) < 1e-8
    quatkit("resample", "walk.bvh", "--fps", 30, "-o", "w.glb", cwd=files)
    assert validate(files / "w.glb") == []
    doc = gltf.read(files / "w.glb")
    assert [doc.node_name(i) for i in range(3)] == ["Hips", "Spine", "Head"]
    assert doc.gltf.nodes[0].children == [1] and doc.gltf.nodes[1].children == [2]
    head = [t for t in doc.tracks() if t.name == "Head"][0]
    ref = SciRot.from_euler("Z", clip.frames[:, 9:10], degrees=True)
    assert np.max((SciRot.from_quat(head.rotations.as_quat()).inv() * ref).magnitude()) < 5e-7


def test_resample_gltf_native_and_to_json(files):
    res = quatkit("resample", "clip.glb", "--fps", 24, "-o", "c24.gltf", cwd=files)
    assert "25 frames" in res.stdout and validate(files / "c24.gltf") == []
    quatkit("resample", "clip.glb", "--fps", 16, "-o", "c16.json", cwd=files)
    (track,) = read_tracks(files / "c16.json")
    assert track.name == "lid" and len(track) == 17
    z = np.rad2deg(2 * np.arctan2(track.rotations.as_quat()[:, 2], track.rotations.as_quat()[:, 3]))
    np.testing.assert_allclose(z, 10 * np.arange(17), atol=3e-5)


def test_plot_and_view_write_their_files(files):
    res = quatkit(
        "plot", "walk.bvh", "--track", "Spine", "--methods", "slerp,squad", "-o", "w.png", cwd=files
    )
    assert "2 methods through 31 keys of 'Spine'" in res.stdout
    assert (files / "w.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    quatkit("view", "clip.glb", "-o", "v.html", cwd=files)
    page = (files / "v.html").read_text()
    assert "quatkit-data" in page and "http" not in page.split("<script")[1]


ERRORS = [
    (
        ["interpolate", "keys.json", "--method", "cubic", "--fps", "3", "-o", "o.json"],
        "unknown method 'cubic'",
    ),
    (["interpolate", "missing.json", "--fps", "3", "-o", "o.json"], "missing.json: no such file"),
    (
        ["interpolate", "keys.json", "--fps", "-1", "-o", "o.json"],
        "--fps must be a positive number",
    ),
    (["interpolate", "keys.json", "--fps", "3", "-o", "o.txt"], "unknown file type '.txt'"),
    (
        ["interpolate", "bad.csv", "--fps", "3", "-o", "o.json"],
        "bad.csv, line 3: time 0.0 does not increase",
    ),
    (
        ["resample", "broken.bvh", "--fps", "30", "-o", "o.bvh"],
        "broken.bvh, line 9: unknown channel",
    ),
    (
        ["resample", "clip.glb", "--fps", "30", "--method", "native", "-o", "o.bvh"],
        "glTF input resamples to",
    ),
    (
        ["resample", "walk.bvh", "--fps", "30", "--method", "native", "-o", "o.bvh"],
        "unknown method 'native'",
    ),
    (["resample", "junk.glb", "--fps", "30", "-o", "o.glb"], "junk.glb: not a readable glTF file"),
    (["convert", "1", "2", "--to", "euler"], "quat takes 4 numbers, got 2"),
    (["convert", "0", "0", "0", "0", "--to", "euler"], "zero norm"),
    (["convert", "1", "x", "3", "--to", "quat"], "'x' is not a number"),
    (["convert", "keys.json", "--to", "spin", "-o", "o.json"], "unknown representation 'spin'"),
    (["plot", "keys.json", "--track", "nope", "-o", "o.png"], "no track 'nope'"),
    (["view", "keys.json", "--methods", "slerp,,", "-o", "o.html", "--track", "lid"], None),
]


@pytest.mark.parametrize("argv,message", ERRORS)
def test_user_mistakes_exit_2_with_one_line_and_no_output(files, argv, message):
    (files / "bad.csv").write_text("time,qx,qy,qz,qw\n0,0,0,0,1\n0,0,0,1,0\n")
    (files / "broken.bvh").write_text(
        bvh_text(3).replace("Xrotation Zrotation", "Xrotation Wrotation")
    )
    (files / "junk.glb").write_bytes(b"glTF junk")
    before = set(files.iterdir())
    res = quatkit(*argv, cwd=files, ok=message is None)
    if message is None:
        return
    assert res.returncode == 2, res.stdout
    assert message in res.stderr, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr
    assert set(files.iterdir()) == before


@pytest.mark.parametrize("command", ["interpolate", "convert", "resample", "plot", "view", "demo"])
def test_every_command_has_help_with_an_example(command, tmp_path):
    res = quatkit(command, "--help", cwd=tmp_path)
    assert "example:" in res.stdout and f"quatkit {command}" in res.stdout


def test_demo_writes_the_report_and_prints_where(tmp_path):
    res = quatkit("demo", "--samples", 11, "--out-dir", "report", cwd=tmp_path)
    for name in ("viewer.html", "panels.png", "angular-speed.png", "shear.png"):
        path = tmp_path / "report" / name
        assert path.stat().st_size > 1000 and str(path) in res.stdout


def test_progress_bar_is_tqdm_on_long_jobs_and_absent_on_short_ones():
    from quatkit._progress import progress

    items = [1, 2, 3]
    assert progress(items, total=3, work=10, desc="x") is items
    tqdm = pytest.importorskip("tqdm")
    bar = progress(items, total=3, work=10**9, desc="joints", enabled=True)
    assert isinstance(bar, tqdm.tqdm) and list(bar) == items
