"""What users install is what is tested: the built wheel in a fresh venv, no source tree.

Usage: ``python tools/wheel_smoke.py DIST_DIR`` (``make wheel-smoke`` builds dist/ first).

1. Checks dist/ holds one abi3 wheel and one sdist, and that the sdist carries what a build
   from source needs (both crates, the Python package, the lock file, the licences).
2. Creates a virtual environment in a temporary directory outside the source tree and
   installs the wheel with the extras the README's examples use (``all``, ``dask``) plus
   pytest, the run-time dependencies coming from the package index (pinned by
   constraints.txt).
3. Runs there, with the temporary directory as the working directory and no PYTHONPATH:
   the README's examples (a copy of README.md collected by pytest's ``--doctest-glob`` with
   the option flags of pyproject.toml, as ``make test`` collects it); ``quatkit --help`` and
   ``python -m quatkit --help``; ``quatkit resample`` on a BVH file copied from tests/data,
   its output read back and checked against the input's keys; and a short smoke script
   (version from the installed metadata equal to the crate's, the extension and the package
   imported from the venv's site-packages, a rotation against its closed form).

Exit status 0 when everything passed; on failure the failing command's output is printed.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
import deps  # noqa: E402  (tools/deps.py, beside this file)

# What a source build needs, relative to the sdist's top directory.
SDIST_MUST_HAVE = [
    "pyproject.toml",
    "Cargo.toml",
    "Cargo.lock",
    "README.md",
    "LICENSE-MIT",
    "LICENSE-APACHE",
    "crates/quatkit/Cargo.toml",
    "crates/quatkit/src/lib.rs",
    "crates/quatkit-py/Cargo.toml",
    "crates/quatkit-py/src/lib.rs",
    "python/quatkit/__init__.py",
    "python/quatkit/_core.pyi",
    "python/quatkit/py.typed",
]

SMOKE = """
import importlib.metadata, pathlib, sys, sysconfig
import numpy as np
import quatkit, quatkit._core
from quatkit import Rotation

site = pathlib.Path(sysconfig.get_paths()["purelib"]).resolve()
for mod in (quatkit, quatkit._core):
    where = pathlib.Path(mod.__file__).resolve()
    assert site in where.parents, f"{mod.__name__} imported from {where}, not {site}"
assert not any(p and pathlib.Path(p).resolve() == pathlib.Path(ROOT) for p in sys.path), sys.path

version = importlib.metadata.version("quatkit")
assert quatkit.__version__ == version == EXPECTED, (quatkit.__version__, version, EXPECTED)

# a rotation about z by theta: closed form [0, 0, sin(theta/2), cos(theta/2)]
theta = 0.3
q = Rotation.from_rotvec([0.0, 0.0, theta]).as_quat()
assert np.allclose(q, [0, 0, np.sin(theta / 2), np.cos(theta / 2)], atol=1e-15, rtol=0), q
m = Rotation.from_euler("z", theta).as_matrix()
c, s = np.cos(theta), np.sin(theta)
assert np.allclose(m, [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=1e-15, rtol=0), m
half = quatkit.slerp(Rotation.identity().as_quat(), q, 0.5)
assert np.allclose(half, [0, 0, np.sin(theta / 4), np.cos(theta / 4)], atol=1e-15, rtol=0)
try:
    Rotation.from_quat([0.0, 0.0, 0.0, float("nan")])
except ValueError:
    pass
else:
    raise AssertionError("NaN quaternion accepted")
import quatkit.interpolate, quatkit.io, quatkit.matrix, quatkit.tracks, quatkit.dask  # noqa
print("smoke: quatkit", version, "from", site)
"""

# bvh_anim_simple.bvh: 2 frames 1/30 s apart, every channel 0 then 1 (units / degrees), the
# rotations in Z X Y channel order (R = Rz Rx Ry). The reference for the half-way frame is
# computed here with numpy alone: the rotation of the second frame, its axis and angle from
# the matrix, and Rodrigues' formula at half the angle.
RESAMPLE_CHECK = """
import numpy as np
from quatkit.io import bvh

def elementary(axis, deg):
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    i, j = {"X": (1, 2), "Y": (2, 0), "Z": (0, 1)}[axis]
    m = np.eye(3)
    m[i, i] = m[j, j] = c
    m[i, j], m[j, i] = -s, s
    return m

def zxy(z, x, y):
    return elementary("Z", z) @ elementary("X", x) @ elementary("Y", y)

r1 = zxy(1.0, 1.0, 1.0)
angle = np.arccos((np.trace(r1) - 1) / 2)
axis = np.array([r1[2, 1] - r1[1, 2], r1[0, 2] - r1[2, 0], r1[1, 0] - r1[0, 1]])
axis /= np.linalg.norm(axis)
k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
half = np.eye(3) + np.sin(angle / 2) * k + (1 - np.cos(angle / 2)) * k @ k

src, out = bvh.read("in.bvh"), bvh.read("out.bvh")
assert abs(out.frame_time - 1 / 120) < 1e-9, out.frame_time
assert out.frame_count == 5, out.frame_count  # 0, 1/120, ..., 1/30: the last key kept
assert np.allclose(out.frames[0], src.frames[0], atol=1e-9), out.frames[0]
assert np.allclose(out.frames[-1], src.frames[-1], atol=1e-6), out.frames[-1]
mid = out.frames[2]  # t = 1/60, half-way
assert np.allclose(mid[:3], 0.5, atol=1e-9), mid[:3]  # positions: linear
for joint in (mid[3:6], mid[6:9]):  # rotations: slerp, the half-angle rotation
    err = np.abs(zxy(*joint) - half).max()
    assert err < 1e-6, (joint, err)
print("resample: 2 frames at 30 fps -> 5 at 120 fps; keys kept, half-way = half the angle")
"""


def run(cmd: list[str], cwd: Path, env: dict[str, str]) -> str:
    """Runs ``cmd``; on failure prints its output and exits."""
    print("+", " ".join(cmd), flush=True)
    out = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if out.returncode != 0:
        sys.stdout.write(out.stdout)
        sys.stderr.write(out.stderr)
        raise SystemExit(f"wheel smoke test failed: {' '.join(cmd)} (exit {out.returncode})")
    return out.stdout


def check_dist(dist: Path) -> Path:
    """The one abi3 wheel of ``dist``, after checking the sdist's contents."""
    wheels = sorted(dist.glob("quatkit-*.whl"))
    sdists = sorted(dist.glob("quatkit-*.tar.gz"))
    if len(wheels) != 1 or len(sdists) != 1:
        raise SystemExit(f"expected one wheel and one sdist in {dist}, found {wheels + sdists}")
    if "-abi3-" not in wheels[0].name:
        raise SystemExit(f"{wheels[0].name} is not an abi3 wheel")
    with tarfile.open(sdists[0]) as tar:
        names = {n.split("/", 1)[1] for n in tar.getnames() if "/" in n}
    missing = [n for n in SDIST_MUST_HAVE if n not in names]
    if missing:
        raise SystemExit(f"{sdists[0].name} lacks {missing}")
    print(f"dist: {wheels[0].name}, {sdists[0].name} ({len(names)} files)")
    return wheels[0]


def main(dist: Path) -> None:
    wheel = check_dist(dist.resolve())
    version = deps.load(ROOT / "Cargo.toml")["workspace"]["package"]["version"]
    pyproject = deps.load()
    tmp = Path(tempfile.mkdtemp(prefix="quatkit-wheel-smoke-"))
    try:
        env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
        venv = tmp / "venv"
        run([sys.executable, "-m", "venv", str(venv)], tmp, env)
        py = str(venv / "bin" / "python")
        pip = [py, "-m", "pip", "install", "--quiet", "--constraint", str(ROOT / "constraints.txt")]
        pytest_req = next(r for r in deps.requirements(pyproject, ["test"], False) if "pytest" in r)
        run([*pip, f"{wheel}[all,dask]", pytest_req], tmp, env)

        work = tmp / "work"
        work.mkdir()
        shutil.copy(ROOT / "README.md", work / "README.md")
        flags = pyproject["tool"]["pytest"]["ini_options"]["doctest_optionflags"]
        (work / "pytest.ini").write_text(
            f"[pytest]\ndoctest_optionflags = {flags}\nfilterwarnings = error\n"
        )
        doctest = [py, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--doctest-glob=README.md"]
        print(run([*doctest, "README.md"], work, env).strip().splitlines()[-1])

        run([str(venv / "bin" / "quatkit"), "--help"], work, env)
        run([py, "-m", "quatkit", "--help"], work, env)
        run([py, "-m", "quatkit", "resample", "--help"], work, env)
        shutil.copy(ROOT / "tests/data/bvh/bvh_anim_simple.bvh", work / "in.bvh")
        resample = ["resample", "in.bvh", "--fps", "120", "--method", "slerp", "-o", "out.bvh"]
        run([py, "-m", "quatkit", *resample], work, env)
        print(run([py, "-c", RESAMPLE_CHECK], work, env).strip())
        smoke = f"ROOT = {str(ROOT)!r}\nEXPECTED = {version!r}\n" + textwrap.dedent(SMOKE)
        print(run([py, "-c", smoke], work, env).strip())
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("wheel smoke test passed")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]))
