"""The edge-case corpus (crates/quatkit/tests/data/edge_cases.txt, exact answers from
mpmath): every case through the public Python API. The Rust tests read the same file
(tests/corpus.rs there)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import quatkit
from quatkit import Rotation

# In the Rust crate, so that the published crate carries it for its own corpus test.
CORPUS = Path(__file__).parents[1] / "crates" / "quatkit" / "tests" / "data" / "edge_cases.txt"
EPS = np.finfo(np.float64).eps


def cases():
    for n, line in enumerate(CORPUS.read_text().splitlines(), 1):
        if line.startswith("#") or not line.strip():
            continue
        op, inputs, expected, tol = (part.strip() for part in line.split("|"))
        yield pytest.param(
            op,
            np.array(inputs.split(), float),
            np.array(expected.split(), float),
            float(tol),
            id=f"line{n}-{op}",
        )


def run(op: str, x: np.ndarray) -> np.ndarray:
    if op == "to_matrix":
        return Rotation.from_quat(x).as_matrix().ravel()
    if op == "from_matrix":
        return Rotation.from_matrix(x.reshape(3, 3)).as_quat()
    if op == "to_rotvec":
        return Rotation.from_quat(x).as_rotvec()
    if op == "magnitude":
        return np.array([Rotation.from_quat(x).magnitude()])
    if op == "from_rotvec":
        return Rotation.from_rotvec(x).as_quat()
    if op == "slerp":
        return quatkit.slerp(x[:4], x[4:8], x[8])
    if op.startswith("from_euler:"):
        return Rotation.from_euler(op.split(":")[1], x).as_quat()
    raise AssertionError(op)


@pytest.mark.parametrize("op,x,want,tol", list(cases()))
def test_corpus_case(op, x, want, tol):
    got = np.asarray(run(op, x), float)
    scale = tol * EPS * max(np.max(np.abs(want)), np.finfo(float).tiny)
    err = np.max(np.abs(got - want))
    if got.shape == (4,) and op != "slerp":
        err = min(err, np.max(np.abs(got + want)))  # q and -q are one rotation
    if op == "to_rotvec" and np.isclose(np.linalg.norm(want), np.pi, rtol=0, atol=1e-15):
        err = min(err, np.max(np.abs(got + want)))  # a half turn about a or -a
    assert err <= scale, f"{op}: error {err / EPS / max(np.max(np.abs(want)), 1e-300):.2f} eps"


def test_corpus_states_its_mpmath_version_and_has_every_kind_of_case():
    head = CORPUS.read_text().splitlines()[0]
    assert "mpmath" in head and "bits" in head
    ops = {c.values[0].split(":")[0] for c in cases()}
    assert ops == {
        "to_matrix",
        "from_matrix",
        "to_rotvec",
        "magnitude",
        "from_rotvec",
        "slerp",
        "from_euler",
    }
