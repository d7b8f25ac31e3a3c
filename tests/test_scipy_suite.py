"""scipy's own rotation and rigid-transform tests, run against quatkit.

The test files shipped inside the installed scipy (``scipy/spatial/transform/tests``) are
copied into a temporary folder at test time, their imports of ``Rotation``, ``Slerp``,
``RotationSpline`` and ``RigidTransform`` rewritten to quatkit's, and run by pytest in a
subprocess. The project keeps no copy of scipy's test code: what runs is whatever the
installed scipy ships.

Left out (``EXCLUDED``) are only the tests of scipy's private helpers and of its backend
selection, which have no quatkit counterpart.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

scipy = pytest.importorskip("scipy")

FILES = (
    "test_rotation.py",
    "test_rotation_spline.py",
    "test_rotation_groups.py",
    "test_rigid_transform.py",
)

# node id -> why it is not run against quatkit
EXCLUDED = {
    "test_rotation.py::test_cython_backend_selection": (
        "checks which of scipy's two private backends (Cython or array API) a Rotation uses"
    ),
    "test_rotation_spline.py::test_angular_rate_to_rotvec_conversions": (
        "tests scipy's private _angular_rate_to_rotvec_dot_matrix helpers"
    ),
    "test_rotation_spline.py::test_angular_rate_nonlinear_term": (
        "tests scipy's private _angular_acceleration_nonlinear_term"
    ),
    "test_rotation_spline.py::test_create_block_3_diagonal_matrix": (
        "tests scipy's private _create_block_3_diagonal_matrix"
    ),
}

# node id (without parameters) -> why it fails today; the test below requires these to fail
# (so a fix is noticed) and everything else to pass.
KNOWN_FAILING: dict[str, str] = {
    # test_rotation.py::test_align_vectors_antiparallel passes since the Rust fix in
    # batch::align_vectors (Newton refinement after the q-method, corrected primary arc)
}

IMPORT = re.compile(r"^from scipy\.spatial\.transform import (?P<names>[\w, ]+)$", re.MULTILINE)
OURS = {"Rotation", "Slerp", "RotationSpline", "RigidTransform"}

PYTEST_INI = """\
[pytest]
addopts = -p no:cacheprovider
filterwarnings =
    error
    # scipy's files pass itertools iterators to parametrize, deprecated by newer pytest
    ignore::pytest.PytestRemovedIn10Warning
xfail_strict = true
"""


def _rewrite(source: str, name: str) -> str:
    def repl(m: re.Match) -> str:
        names = [n.strip() for n in m.group("names").split(",")]
        unknown = set(names) - OURS
        if unknown:
            raise AssertionError(f"{name}: scipy imports {sorted(unknown)}; add them to OURS")
        return f"from quatkit import {', '.join(names)}"

    out, count = IMPORT.subn(repl, source)
    assert count == 1, f"{name}: expected one `from scipy.spatial.transform import` line"
    return out


def _prepare(folder: Path) -> None:
    tests = Path(scipy.__file__).parent / "spatial" / "transform" / "tests"
    for name in FILES:
        source = (tests / name).read_text(encoding="utf-8")
        (folder / name).write_text(_rewrite(source, name), encoding="utf-8")
    here = Path(__file__).parent / "scipy_suite"
    shutil.copy(here / "conftest.py.in", folder / "conftest.py")
    (folder / "pytest.ini").write_text(PYTEST_INI, encoding="utf-8")


def test_rewrite_points_the_imports_at_quatkit():
    src = "import numpy as np\nfrom scipy.spatial.transform import Rotation, Slerp\n"
    assert _rewrite(src, "x.py") == "import numpy as np\nfrom quatkit import Rotation, Slerp\n"
    with pytest.raises(AssertionError, match="Frobnicator"):
        _rewrite("from scipy.spatial.transform import Rotation, Frobnicator\n", "x.py")
    # scipy's private helpers stay scipy's (the pattern matches the public import only)
    private = "from scipy.spatial.transform._rigid_transform import normalize_dual_quaternion\n"
    assert _rewrite(private + "from scipy.spatial.transform import RigidTransform\n", "x.py") == (
        private + "from quatkit import RigidTransform\n"
    )


def _outcomes(junit: Path) -> dict[str, str]:
    """``file::test[param]`` -> "passed" / "failed" / "skipped" from pytest's junit XML."""
    out = {}
    for case in ET.parse(junit).getroot().iter("testcase"):
        file = case.get("classname", "").split(".")[0] + ".py"
        node = f"{file}::{case.get('name')}"
        kinds = {child.tag for child in case}
        if kinds & {"failure", "error"}:
            out[node] = "failed"
        elif "skipped" in kinds:
            out[node] = "skipped"
        else:
            out[node] = "passed"
    return out


def test_scipy_suite_passes_against_quatkit(tmp_path):
    _prepare(tmp_path)
    for node in list(EXCLUDED) + list(KNOWN_FAILING):
        file, test = node.split("::")
        test = test.split("[")[0]
        assert re.search(rf"^def {test}\(", (tmp_path / file).read_text(), re.MULTILINE), (
            f"listed test {node} no longer exists in scipy {scipy.__version__}"
        )
    junit = tmp_path / "results.xml"
    args = [sys.executable, "-m", "pytest", "-q", "-rfE", "--tb=short", f"--junitxml={junit}"]
    args += [f"--deselect={node}" for node in EXCLUDED]
    args += list(FILES)
    env = {k: v for k, v in os.environ.items() if not k.startswith("SCIPY_ARRAY_API")}
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    proc = subprocess.run(
        args, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600, check=False
    )
    tail = proc.stdout[-20000:] + proc.stderr[-5000:]
    assert junit.exists(), f"scipy's suite did not run:\n{tail}"
    outcomes = _outcomes(junit)
    failed = {n for n, o in outcomes.items() if o == "failed"}
    passed = sum(o == "passed" for o in outcomes.values())
    known = {n for n in failed if n.split("[")[0] in KNOWN_FAILING}
    print(f"scipy {scipy.__version__} suite against quatkit: {passed} passed of {len(outcomes)}")
    print(f"known failures (need the Rust fix noted in KNOWN_FAILING): {sorted(known)}")
    assert failed == known, f"scipy's suite against quatkit:\n{tail}"
    fixed = [k for k in KNOWN_FAILING if not any(n.split("[")[0] == k for n in failed)]
    assert not fixed, f"{fixed} pass now: remove them from KNOWN_FAILING"
    assert passed > 500, tail


# -- the fixes behind the suite, tested against scipy and mpmath directly ---------------------

SEEDINGS = {
    "rng=int": lambda R: R.random(6, rng=12345),
    "rng=np.int64": lambda R: R.random(6, rng=np.int64(7)),
    "rng=Generator": lambda R: R.random(6, rng=np.random.default_rng(3)),
    "rng=RandomState": lambda R: R.random(6, rng=np.random.RandomState(3)),
    "rng=SeedSequence": lambda R: R.random(6, rng=np.random.SeedSequence(3)),
    "rng=PCG64": lambda R: R.random(6, rng=np.random.PCG64(3)),
    "positional int": lambda R: R.random(6, 12345),
    "positional RandomState": lambda R: R.random(6, np.random.RandomState(3)),
    "positional Generator": lambda R: R.random(6, np.random.default_rng(3)),
    "random_state=int": lambda R: R.random(6, random_state=5),
    "random_state=RandomState": lambda R: R.random(num=6, random_state=np.random.RandomState(5)),
    "single": lambda R: R.random(rng=9),
    "shape": lambda R: R.random(rng=9, shape=(2, 3)),
    "shape int": lambda R: R.random(rng=9, shape=4),
    "empty": lambda R: R.random(0, rng=9),
}


@pytest.mark.parametrize("name", sorted(SEEDINGS))
def test_random_draws_what_scipy_draws(name):
    from scipy.spatial.transform import Rotation as SciRotation

    from quatkit import Rotation

    ours, theirs = SEEDINGS[name](Rotation).as_quat(), SEEDINGS[name](SciRotation).as_quat()
    assert ours.shape == theirs.shape
    np.testing.assert_array_equal(ours, theirs)


def test_random_global_seed_like_scipy():
    from scipy.spatial.transform import Rotation as SciRotation

    from quatkit import Rotation

    # the legacy global generator is the point of this test
    state = np.random.get_state()  # noqa: NPY002
    try:
        np.random.seed(2024)  # noqa: NPY002
        theirs = SciRotation.random(4).as_quat()
        np.random.seed(2024)  # noqa: NPY002
        ours = Rotation.random(4).as_quat()
    finally:
        np.random.set_state(state)  # noqa: NPY002
    np.testing.assert_array_equal(ours, theirs)


@pytest.mark.parametrize(
    ("call", "error", "match"),
    [
        (lambda R: R.random(1, 2, 3), TypeError, "takes from 0 to 2 positional"),
        (lambda R: R.random(2, 1, rng=1), TypeError, "multiple values"),
        (lambda R: R.random(2, rng=1, random_state=1), TypeError, "multiple values"),
        (lambda R: R.random(2, seed=1), TypeError, "unexpected keyword argument 'seed'"),
        (lambda R: R.random(2, random_state="x"), ValueError, "cannot be used to seed"),
        (lambda R: R.random(rng=1, shape=2.5), ValueError, "`shape` must be an int or a tuple"),
        (lambda R: R.random(rng=1, shape=[2, 3]), ValueError, "`shape` must be an int or a"),
        (lambda R: R.identity(shape=2.5), ValueError, "`shape` must be an int or a tuple"),
        (lambda R: R.identity(shape=(2.5,)), TypeError, "integer"),
        (lambda R: R.create_group("C0"), ValueError, "Group order must be positive.*'C0'"),
        (lambda R: R.create_group("D0"), ValueError, "Group order must be positive.*'D0'"),
    ],
)
def test_random_identity_group_errors(call, error, match):
    from quatkit import Rotation

    with pytest.raises(error, match=match):
        call(Rotation)


def test_random_signature_is_scipys():
    import inspect

    from scipy.spatial.transform import Rotation as SciRotation

    from quatkit import Rotation

    ours = inspect.signature(Rotation.random).parameters
    theirs = inspect.signature(SciRotation.random).parameters
    assert [(p.name, p.kind, p.default) for p in ours.values()] == [
        (p.name, p.kind, p.default) for p in theirs.values()
    ]


def test_align_vectors_quaternion_equals_scipys():
    """Not only the same rotation: the same quaternion (sign included) as scipy."""
    from scipy.spatial.transform import Rotation as SciRotation

    from quatkit import Rotation

    rng = np.random.default_rng(5)
    for _ in range(200):
        b = rng.normal(size=(rng.integers(2, 8), 3))
        a = SciRotation.random(rng=rng).apply(b) + 1e-3 * rng.normal(size=b.shape)
        ours = Rotation.align_vectors(a, b)[0].as_quat()
        theirs = SciRotation.align_vectors(a, b)[0].as_quat()
        np.testing.assert_allclose(ours, theirs, atol=1e-12)


def _wahba_mp(a, b, w):
    """The optimal rotation matrix of Wahba's problem by mpmath's SVD at 60 digits."""
    mp = pytest.importorskip("mpmath")
    with mp.workdps(60):
        bm = mp.zeros(3, 3)
        for ai, bi, wi in zip(a, b, w):
            for r in range(3):
                for c in range(3):
                    bm[r, c] += mp.mpf(wi) * mp.mpf(ai[r]) * mp.mpf(bi[c])
        u, _, v = mp.svd_r(bm)
        m = u * mp.diag([1, 1, mp.det(u) * mp.det(v)]) * v
        return np.array(m.tolist(), dtype=float)


def _antiparallel_cases():
    from scipy.spatial.transform import Rotation as SciRotation

    # scipy's test_align_vectors_antiparallel: the primary pair 1e-4 rad from antiparallel
    small = SciRotation.from_rotvec(SciRotation.random(100, rng=0).as_rotvec() * 1e-4)
    b = np.array([[-1.0, 0, 0], [0, 1, 0]])
    return [(np.array([d.apply([1.0, 0, 0]), [0, 1, 0]]), b) for d in small]


def test_align_vectors_large_weight_ratio_against_mpmath():
    """scipy is right here (3.3e-16 from the 60-digit SVD); the bare q-method was 3e-6 off."""
    from quatkit import Rotation

    for a, b in _antiparallel_cases():
        ours = Rotation.align_vectors(a, b, weights=[1e10, 1])[0].as_matrix()
        np.testing.assert_allclose(ours, _wahba_mp(a, b, [1e10, 1]), atol=1e-13)


def test_align_vectors_infinite_weight_near_antiparallel_against_mpmath():
    """The limit of infinite weight (1e40 at 60 digits); scipy 8.9e-16, the bare arc 5e-12."""
    from quatkit import Rotation

    for a, b in _antiparallel_cases():
        ours = Rotation.align_vectors(a, b, weights=[np.inf, 1])[0].as_matrix()
        np.testing.assert_allclose(ours, _wahba_mp(a, b, [1e40, 1]), atol=1e-13)


def test_davenport_nd_axes_against_the_definition():
    """N-d axes: each element is the product of its own axis-angle rotations (extrinsic:
    the first axis applied first), built here from scipy's from_rotvec."""
    from scipy.spatial.transform import Rotation as SciRotation

    from quatkit import Rotation

    rng = np.random.default_rng(1)
    axes = SciRotation.random(6, rng=rng).as_matrix().reshape(2, 3, 1, 3, 3)  # orthogonal
    angles = rng.uniform(-np.pi, np.pi, size=(1, 4, 3))
    angles[..., 1] /= 2
    for order, extrinsic in (("e", True), ("i", False)):
        r = Rotation.from_davenport(axes, order, angles)
        assert r.shape == (2, 3, 4)
        ax = np.broadcast_to(axes, (2, 3, 4, 3, 3))
        an = np.broadcast_to(angles, (2, 3, 4, 3))
        parts = [SciRotation.from_rotvec(ax[..., k, :] * an[..., k, None]) for k in range(3)]
        expected = parts[2] * parts[1] * parts[0] if extrinsic else parts[0] * parts[1] * parts[2]
        np.testing.assert_allclose(r.as_matrix(), expected.as_matrix(), atol=1e-14)
        np.testing.assert_allclose(r.as_davenport(axes, order), an, atol=1e-12)
    with pytest.raises(ValueError, match=r"`angles`.*First at index \(1, 0\)"):
        bad = np.broadcast_to(angles, (2, 4, 3)).copy()
        bad[1, 0, 2] = np.nan
        Rotation.from_davenport(axes[:, :1, 0], "e", bad)
    with pytest.raises(ValueError, match="do not broadcast"):
        Rotation.from_davenport(axes, "e", np.zeros((4, 2, 3)))
