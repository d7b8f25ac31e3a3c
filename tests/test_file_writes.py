"""Output files: permissions like a plain open(), symlinks written through, no temporary file
left after an error or a signal (issue 12, item 6), and writers that store sign-continuous
quaternion tracks (item 10)."""

from __future__ import annotations

import json
import os
import signal
import stat
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from quatkit import Rotation
from quatkit.continuity import sign_continuous
from quatkit.io import atomic_output, keyframes_csv, read_tracks, write_tracks
from quatkit.tracks import Track


def _track(n=5):
    rng = np.random.default_rng(1)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    return Track("t", np.arange(n, dtype=float), Rotation.from_quat(q))


def _mode(path) -> int:
    return stat.S_IMODE(os.lstat(path).st_mode)


@pytest.fixture
def umask():
    old = os.umask(0o022)
    yield lambda m: os.umask(m)
    os.umask(old)


@pytest.mark.parametrize("mask, expected", [(0o022, 0o644), (0o002, 0o664), (0o077, 0o600)])
@pytest.mark.parametrize("suffix", [".json", ".csv", ".gltf"])
def test_new_output_gets_the_umask_mode(tmp_path, umask, mask, expected, suffix):
    umask(mask)
    path = tmp_path / f"out{suffix}"
    write_tracks(path, [_track()])
    assert _mode(path) == expected
    # the reference: what open() itself gives under the same umask
    plain = tmp_path / "plain"
    plain.write_text("x")
    assert _mode(plain) == expected


@pytest.mark.parametrize("command", ["plot", "view"])
def test_pictures_and_pages_get_the_same_modes(tmp_path, umask, command):
    from quatkit.cli import main

    src = tmp_path / "k.json"
    write_tracks(src, [_track()])
    umask(0o027)
    new = tmp_path / ("new.png" if command == "plot" else "new.html")
    assert main([command, str(src), "--methods", "slerp", "-o", str(new)]) == 0
    assert _mode(new) == 0o640
    old = tmp_path / ("old.png" if command == "plot" else "old.html")
    old.write_text("x")
    os.chmod(old, 0o664)
    assert main([command, str(src), "--methods", "slerp", "-o", str(old)]) == 0
    assert _mode(old) == 0o664 and old.stat().st_size > 100
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".part")]


@pytest.mark.parametrize("mode", [0o664, 0o640, 0o600, 0o755])
def test_existing_output_keeps_its_mode(tmp_path, umask, mode):
    umask(0o077)
    path = tmp_path / "out.csv"
    path.write_text("old")
    os.chmod(path, mode)
    write_tracks(path, [_track()])
    assert _mode(path) == mode
    assert path.read_text().startswith("time,")


def test_symlinked_output_is_written_through(tmp_path):
    real = tmp_path / "real.json"
    real.write_text("{}")
    os.chmod(real, 0o664)
    link = tmp_path / "link.json"
    link.symlink_to(real)
    write_tracks(link, [_track()])
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert json.loads(real.read_text())["format"] == "quatkit-keyframes"
    assert _mode(real) == 0o664
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.json", "real.json"]


def test_dangling_symlink_creates_its_target(tmp_path, umask):
    umask(0o022)
    link = tmp_path / "link.csv"
    link.symlink_to(tmp_path / "new.csv")
    write_tracks(link, [_track()])
    assert link.is_symlink() and (tmp_path / "new.csv").is_file()
    assert _mode(tmp_path / "new.csv") == 0o644


def test_failed_write_leaves_nothing(tmp_path):
    path = tmp_path / "out.txt"
    with pytest.raises(RuntimeError):
        with atomic_output(path) as handle:
            handle.write("partial")
            raise RuntimeError("boom")
    assert list(tmp_path.iterdir()) == []


def test_failed_write_keeps_the_old_file(tmp_path):
    path = tmp_path / "out.txt"
    path.write_text("old")
    with pytest.raises(KeyboardInterrupt):
        with atomic_output(path) as handle:
            handle.write("new")
            raise KeyboardInterrupt
    assert path.read_text() == "old" and len(list(tmp_path.iterdir())) == 1


def test_directory_as_output_is_an_error(tmp_path):
    with pytest.raises(OSError, match="is a directory"):
        with atomic_output(tmp_path):
            pass


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_signal_during_write_removes_the_temporary_file(tmp_path, sig):
    """A child process blocks inside atomic_output; the signal must leave the folder empty."""
    out = tmp_path / "out.csv"
    ready = tmp_path.parent / f"ready-{tmp_path.name}"
    code = textwrap.dedent(
        f"""
        import pathlib, time
        from quatkit.io import atomic_output
        with atomic_output({str(out)!r}) as h:
            h.write("partial")
            h.flush()
            pathlib.Path({str(ready)!r}).write_text("1")
            time.sleep(30)
        """
    )
    child = subprocess.Popen([sys.executable, "-c", code], stderr=subprocess.PIPE)
    try:
        for _ in range(300):
            if ready.exists():
                break
            time.sleep(0.05)
        assert ready.exists(), "child never reached the write"
        assert len(list(tmp_path.iterdir())) == 1  # the temporary file exists meanwhile
        child.send_signal(sig)
        _, err = child.communicate(timeout=20)
    finally:
        if child.poll() is None:
            child.kill()
            child.communicate()
    assert child.returncode != 0, err
    assert list(tmp_path.iterdir()) == []


# --- sign continuity (item 10) ---


def test_sign_continuous_closed_form():
    """Alternating signs of a slow rotation about z: the closed form is the rotation with
    w = cos(theta/2) > 0 for every key (all within 90 degrees of the first)."""
    theta = np.linspace(0, 1.5, 7)
    q = np.stack([0 * theta, 0 * theta, np.sin(theta / 2), np.cos(theta / 2)], axis=1)
    flipped = q * np.array([1, -1, 1, -1, -1, 1, -1])[:, None]
    before = flipped.copy()
    out = sign_continuous(flipped)
    np.testing.assert_array_equal(out, q)
    np.testing.assert_array_equal(flipped, before)  # input untouched


def test_sign_continuous_full_turn_keeps_going():
    """Past 180 degrees the continuous representative leaves the w > 0 hemisphere: the
    closed form is (0, 0, sin(theta/2), cos(theta/2)) for theta in [0, 4 pi)."""
    theta = np.linspace(0, 4 * np.pi, 41)[:-1]
    q = np.stack([0 * theta, 0 * theta, np.sin(theta / 2), np.cos(theta / 2)], axis=1)
    canonical = np.where(q[:, 3:] < 0, -q, q)
    np.testing.assert_allclose(sign_continuous(canonical), q, atol=1e-15)


def _flipping_track():
    theta = np.linspace(0, 3.0, 12)
    q = np.stack([np.sin(theta / 2), 0 * theta, 0 * theta, np.cos(theta / 2)], axis=1)
    q[1::2] *= -1  # a written-as-given file would have q . q_next close to -1
    return Track("arm", theta, Rotation.from_quat(q))


@pytest.mark.parametrize("rotation", ["quat", "quat-wxyz"])
@pytest.mark.parametrize("suffix", [".json", ".csv"])
def test_writers_store_sign_continuous_tracks(tmp_path, suffix, rotation):
    track = _flipping_track()
    path = tmp_path / f"k{suffix}"
    write_tracks(path, [track], rotation=rotation)
    # An independent look at the stored numbers, not through read_tracks.
    if suffix == ".json":
        stored = np.array(json.loads(path.read_text())["tracks"][0]["rotation"]["values"])
    else:
        rows = [line.split(",") for line in path.read_text().splitlines()]
        stored = np.array([[float(x) for x in r[1:5]] for r in rows[1:]])
    dots = np.einsum("ij,ij->i", stored[1:], stored[:-1])
    assert dots.min() >= 0
    back = read_tracks(path)[0].rotations
    assert np.allclose((back.inv() * track.rotations).magnitude(), 0, atol=1e-12)


def test_csv_header_with_many_columns_is_linear(tmp_path):
    """100 000 extra columns read in well under the 60 s the quadratic lookup took (the test
    only checks the result; the speed is what the timeout of the suite guards)."""
    extra = [f"c{k}" for k in range(100_000)]
    header = ",".join(["time", "qx", "qy", "qz", "qw", *extra])
    row = ",".join(["0", "0", "0", "0", "1", *(["0"] * len(extra))])
    tracks = keyframes_csv.loads(header + "\n" + row + "\n", "wide.csv")
    assert len(tracks) == 1 and len(tracks[0]) == 1


def test_unwritable_folder_names_the_output(tmp_path):
    # /proc/self takes no new files, even for root (a chmod-0500 folder would not stop root)
    with pytest.raises(OSError, match=r"out\.csv: cannot write in /proc/self"):
        write_tracks("/proc/self/out.csv", [_track()])


def test_csv_errors_count_physical_lines():
    """A quoted track name spanning two lines, and blank lines before the header: the error
    names the line the bad row starts on (counted by hand here)."""
    text = '\n\ntime,qx,qy,qz,qw,track\n0,0,0,0,1,"a\nb"\n1,0,0,0,x,"a\nb"\n'
    with pytest.raises(ValueError, match=r"f\.csv, line 6, column 'qw'"):
        keyframes_csv.loads(text, "f.csv")
    with pytest.raises(ValueError, match=r"f\.csv, line 3: no rotation columns"):
        keyframes_csv.loads("\n\ntime,a\n0,1\n", "f.csv")
