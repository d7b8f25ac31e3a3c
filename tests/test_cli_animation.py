"""--animation on every command that reads glTF (issue 12, item 5): a file whose first
animation moves a node without rotating it reads by default from the first animation with a
rotation channel, by index or by name on request, and a rotation-less choice is one line
saying the command needs rotations."""

from __future__ import annotations

import base64
import json
import struct

import numpy as np
import pytest

from quatkit.cli import main
from quatkit.io import read_tracks


def _two_animations(path):
    """Animation 0 'slide' (translation only), animation 1 'spin' (rotation about z by
    0, 90, 180 degrees at t = 0, 1, 2: closed form q = (0, 0, sin(a/2), cos(a/2)))."""
    times = [0.0, 1.0, 2.0]
    quats = [[0, 0, np.sin(a / 2), np.cos(a / 2)] for a in np.radians([0, 90, 180])]
    moves = [[0, 0, 0], [1, 0, 0], [2, 0, 0]]
    blob = struct.pack("<3f", *times)
    blob += struct.pack("<12f", *np.ravel(quats))
    blob += struct.pack("<9f", *np.ravel(moves))
    uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    views = [
        {"buffer": 0, "byteOffset": 0, "byteLength": 12},
        {"buffer": 0, "byteOffset": 12, "byteLength": 48},
        {"buffer": 0, "byteOffset": 60, "byteLength": 36},
    ]
    accessors = [
        {
            "bufferView": 0,
            "componentType": 5126,
            "count": 3,
            "type": "SCALAR",
            "min": [0.0],
            "max": [2.0],
        },
        {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC4"},
        {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"},
    ]

    def anim(name, output, target):
        return {
            "name": name,
            "samplers": [{"input": 0, "output": output, "interpolation": "LINEAR"}],
            "channels": [{"sampler": 0, "target": {"node": 0, "path": target}}],
        }

    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "lid"}],
        "buffers": [{"uri": uri, "byteLength": len(blob)}],
        "bufferViews": views,
        "accessors": accessors,
        "animations": [anim("slide", 2, "translation"), anim("spin", 1, "rotation")],
    }
    path.write_text(json.dumps(doc))
    return np.array(quats)


@pytest.fixture
def gltf_file(tmp_path):
    path = tmp_path / "two.gltf"
    quats = _two_animations(path)
    return path, quats


@pytest.mark.parametrize("choice", [None, "1", "spin"])
def test_convert_picks_the_rotation_animation(tmp_path, gltf_file, choice):
    path, quats = gltf_file
    out = tmp_path / "out.json"
    extra = [] if choice is None else ["--animation", choice]
    assert main(["convert", str(path), "--to", "quat", "-o", str(out), *extra]) == 0
    (track,) = read_tracks(out)
    q = track.rotations.as_quat()
    dots = np.abs(np.einsum("ij,ij->i", q, quats))
    np.testing.assert_allclose(dots, 1, atol=1e-7)  # float32 storage


@pytest.mark.parametrize("choice", ["0", "slide"])
@pytest.mark.parametrize("command", ["convert", "plot", "view", "interpolate"])
def test_rotationless_choice_says_rotations_are_needed(
    tmp_path, gltf_file, capsys, choice, command
):
    path, _ = gltf_file
    suffix = {"convert": "json", "plot": "png", "view": "html", "interpolate": "csv"}[command]
    out = tmp_path / f"out.{suffix}"
    argv = [command, str(path), "-o", str(out), "--animation", choice]
    argv += {"convert": ["--to", "quat"], "interpolate": ["--fps", "4"]}.get(command, [])
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(path) in err[0] and "rotation" in err[0] and "slide" in err[0]
    assert not out.exists()


def test_unknown_animation_names_the_choices(tmp_path, gltf_file, capsys):
    path, _ = gltf_file
    assert main(["view", str(path), "-o", str(tmp_path / "v.html"), "--animation", "jump"]) == 2
    err = capsys.readouterr().err
    assert "jump" in err and "spin" in err and "slide" in err


def test_plot_view_interpolate_with_animation(tmp_path, gltf_file):
    path, _ = gltf_file
    assert (
        main(
            [
                "plot",
                str(path),
                "--animation",
                "spin",
                "--methods",
                "slerp",
                "-o",
                str(tmp_path / "p.png"),
            ]
        )
        == 0
    )
    assert (
        main(
            [
                "view",
                str(path),
                "--animation",
                "1",
                "--methods",
                "slerp",
                "-o",
                str(tmp_path / "v.html"),
            ]
        )
        == 0
    )
    out = tmp_path / "dense.csv"
    assert (
        main(["interpolate", str(path), "--animation", "spin", "--fps", "4", "-o", str(out)]) == 0
    )
    (track,) = read_tracks(out)
    assert len(track) == 9 and track.times[-1] == 2.0
    # slerp about one axis: the angle is linear in time, 45 degrees per unit
    angle = np.degrees(
        2
        * np.arctan2(
            np.abs(track.rotations.as_quat()[:, 2]), np.abs(track.rotations.as_quat()[:, 3])
        )
    )
    np.testing.assert_allclose(angle, 90 * track.times, atol=1e-4)


def test_resample_with_animation(tmp_path, gltf_file):
    path, _ = gltf_file
    out = tmp_path / "r.json"
    assert main(["resample", str(path), "--fps", "2", "--animation", "spin", "-o", str(out)]) == 0
    (track,) = read_tracks(out)
    assert len(track) == 5
    # translation-only animations resample fine to glTF
    g = tmp_path / "r.gltf"
    assert main(["resample", str(path), "--fps", "2", "--animation", "slide", "-o", str(g)]) == 0
    assert len(read_tracks(g, animation="spin")[0]) == 3  # left as it was
