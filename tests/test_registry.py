"""The method registry (Rust ``quatkit::spline::registry``, as ``quatkit.interpolate.METHODS``)
drives the method lists: the tracks' methods, the CLI's ``--method`` names, the README's
table, and the test lists here. Each entry's claims are checked against the curve it names:
reaching the keys or not (against the keys themselves), the fewest keys, the choices.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from quatkit import Rotation, interpolate
from quatkit._messages import check_option
from quatkit.tracks import METHODS as TRACK_METHODS
from quatkit.tracks import POSE_METHODS, method_names

ROOT = Path(__file__).resolve().parents[1]
REGISTRY = {m["name"]: m for m in interpolate.METHODS}
KEYS_ONLY = [
    name
    for name, m in REGISTRY.items()
    if name != "gltf" and all(p["default"] != "required" for p in m["params"])
]


def test_the_registry_is_not_empty_and_names_are_unique():
    names = [m["name"] for m in interpolate.METHODS]
    assert len(names) >= 8 and len(set(names)) == len(names)
    assert {"slerp", "catmull-rom", "squad", "bspline"} <= set(names)


def test_readme_method_table_is_the_generated_one():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    found = re.search(
        r"<!-- method table: generated.*?-->\n(.*?)\n<!-- end of the method table -->", text, re.S
    )
    assert found, "README.md lacks the generated method table's markers"
    assert found.group(1) == interpolate.method_table(), (
        "README.md's method table differs from quatkit.interpolate.method_table(): paste it"
    )


def test_tracks_offer_the_registry_methods_that_need_only_keys_in_its_order():
    rotation_methods = [n for n in method_names() if n not in POSE_METHODS]
    assert rotation_methods == KEYS_ONLY


def test_cli_method_help_lists_every_track_method():
    out = subprocess.run(
        [sys.executable, "-m", "quatkit", "interpolate", "--help"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    flat = re.sub(r"-\s+", "-", " ".join(out.split()))  # argparse wraps at hyphens
    for name in method_names():
        assert name in flat, name


# Uneven times and keys up to ~1 rad apart: an interpolating curve reaches every key to
# rounding, an approximating one misses the inner ones by far more.
_TIMES = np.array([0.0, 0.7, 1.5, 3.0, 3.4, 5.0])
_KEYS = Rotation.from_rotvec(
    [[0, 0, 0], [0.5, 0.1, 0], [0.9, -0.4, 0.3], [0.2, 0.8, -0.5], [-0.3, 0.6, 0.2], [0, 0, 1.0]]
)


@pytest.mark.parametrize("name", KEYS_ONLY)
def test_reaching_the_keys_is_as_the_registry_says(name):
    curve = TRACK_METHODS[name](_TIMES, _KEYS)
    miss = curve(_TIMES).angle_to(_KEYS)
    through = REGISTRY[name]["through_keys"]
    # tracks build the B-spline with interpolating=True, the flag that makes it reach them
    reaches = through == "yes" or (through == "interpolating" and name == "bspline")
    if reaches:
        assert np.max(miss) < 1e-9, (name, miss)
    else:
        assert np.max(miss[1:-1]) > 1e-4, (name, miss)


@pytest.mark.parametrize("name", KEYS_ONLY)
def test_fewer_keys_than_the_registry_says_are_refused(name):
    n = REGISTRY[name]["min_keys"]
    TRACK_METHODS[name](_TIMES[:n], _KEYS[:n])  # the fewest accepted
    with pytest.raises(ValueError):
        TRACK_METHODS[name](_TIMES[: n - 1], _KEYS[: n - 1])


_CHOICES = [
    (p["name"], tuple(p["choices"]))
    for m in interpolate.METHODS
    for p in m["params"]
    if p["kind"] == "choice"
] + [("extrapolate", ("clamp", "extrapolate", "error")), ("frame", ("body", "world"))]


@pytest.mark.parametrize(("argument", "choices"), sorted(set(_CHOICES)))
def test_choices_are_the_registry_lists(argument, choices):
    for c in choices:
        assert check_option(argument, c) == c
    with pytest.raises(ValueError) as err:
        check_option(argument, "no-such-" + argument)
    assert str(err.value) == f"`{argument}` must be one of {choices}, got 'no-such-{argument}'."
