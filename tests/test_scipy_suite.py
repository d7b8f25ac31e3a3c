"""scipy's own rotation tests, run against quatkit.

The test files shipped inside the installed scipy (``scipy/spatial/transform/tests``) are
copied into a temporary folder at test time, their imports of ``Rotation``, ``Slerp`` and
``RotationSpline`` rewritten to quatkit's, and run by pytest in a subprocess. The project
keeps no copy of scipy's test code: what runs is whatever the installed scipy ships.

Left out (``EXCLUDED``) are only the tests of scipy's private helpers and of its backend
selection, which have no quatkit counterpart.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

scipy = pytest.importorskip("scipy")

FILES = ("test_rotation.py", "test_rotation_spline.py", "test_rotation_groups.py")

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

IMPORT = re.compile(r"^from scipy\.spatial\.transform import (?P<names>[\w, ]+)$", re.MULTILINE)
OURS = {"Rotation", "Slerp", "RotationSpline"}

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
    shutil.copy(here / "conftest_template.py", folder / "conftest.py")
    (folder / "pytest.ini").write_text(PYTEST_INI, encoding="utf-8")


def test_rewrite_points_the_imports_at_quatkit():
    src = "import numpy as np\nfrom scipy.spatial.transform import Rotation, Slerp\n"
    assert _rewrite(src, "x.py") == "import numpy as np\nfrom quatkit import Rotation, Slerp\n"
    with pytest.raises(AssertionError, match="RigidTransform"):
        _rewrite("from scipy.spatial.transform import Rotation, RigidTransform\n", "x.py")


def test_scipy_suite_passes_against_quatkit(tmp_path):
    _prepare(tmp_path)
    for node in EXCLUDED:
        file, test = node.split("::")
        assert re.search(rf"^def {test}\(", (tmp_path / file).read_text(), re.MULTILINE), (
            f"excluded test {node} no longer exists in scipy {scipy.__version__}"
        )
    args = [sys.executable, "-m", "pytest", "-q", "-rfE", "--tb=short"]
    args += [f"--deselect={node}" for node in EXCLUDED]
    args += list(FILES)
    env = {k: v for k, v in os.environ.items() if not k.startswith("SCIPY_ARRAY_API")}
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    proc = subprocess.run(
        args, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600, check=False
    )
    tail = proc.stdout[-20000:] + proc.stderr[-5000:]
    summary = proc.stdout.strip().splitlines()[-1] if proc.stdout.strip() else ""
    print(summary)
    assert proc.returncode == 0, f"scipy's suite against quatkit:\n{tail}"
    assert re.search(r"\d+ passed", summary) and "failed" not in summary, tail
