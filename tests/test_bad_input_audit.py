"""The bad-input audit: every public entry point against NaN, inf, zero norm, wrong shape,
wrong dtype, empty, non-contiguous and read-only arrays — one test per cell of the table in
docs/BAD_INPUT.md, which is generated from the same table (``python
tests/test_bad_input_audit.py`` rewrites it; a test checks it is current).

Cell meanings: ``ValueError`` / ``TypeError`` — raised, with a message naming the problem;
``ok`` — accepted with the documented result (non-contiguous and read-only inputs give the
same result as a contiguous writable copy, and are not modified); ``empty`` — an empty
result of the right shape; ``n/a`` — the input is times, where zero is an ordinary value.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

import quatkit
from quatkit import DualQuaternion, Quaternion, RigidTransform, Rotation
from quatkit import interpolate as qi
from quatkit import matrix as qm
from quatkit.tracks import Track

RNG = np.random.default_rng(5)
Q = RNG.normal(size=(6, 4))
Q /= np.linalg.norm(Q, axis=1, keepdims=True)
V = RNG.normal(size=(6, 3))
U = V / np.linalg.norm(V, axis=1, keepdims=True)
M = Rotation.from_quat(Q).as_matrix()
T = np.array([0.0, 0.5, 1.25, 2.0, 3.0, 4.5])
R6 = Rotation.from_quat(Q)
CURVE = qi.CatmullRom(T, R6)
TF6 = RigidTransform.from_components(V, R6)
M4 = TF6.as_matrix()
DQ = TF6.as_dual_quat()
XI = TF6.as_exp_coords()
TF_B = RigidTransform.from_components(V[::-1], R6[::-1])


def _result(x):
    """Comparable numbers from whatever an entry point returns."""
    if isinstance(x, Rotation):
        return x.as_quat()
    if isinstance(x, Quaternion):
        return x.to_array()
    if isinstance(x, RigidTransform):
        return x.as_matrix()
    if isinstance(x, DualQuaternion):
        return np.asarray(x)
    if hasattr(x, "Q") and hasattr(x, "S"):  # matrix.PolarResult
        return np.concatenate([np.ravel(x.Q), np.ravel(x.S)])
    if isinstance(x, Track):
        return np.concatenate([x.times, x.rotations.as_quat().ravel()])
    if isinstance(x, (tuple, list)):
        return np.concatenate([np.ravel(_result(y)).astype(float) for y in x])
    if isinstance(x, (qi.Spline,)):
        return x(np.linspace(T[0], T[-1], 7)).as_quat()
    return np.asarray(x)


# name -> (call taking the audited array, a valid value of it, row width (last axis), or
#          None for 1-D inputs, whether zero norm applies)
ENTRY_POINTS = {
    "Rotation.from_quat(quat)": (Rotation.from_quat, Q, 4, True),
    "Rotation.from_matrix(matrix)": (Rotation.from_matrix, M, 3, True),
    "Rotation.from_rotvec(rotvec)": (Rotation.from_rotvec, V, 3, False),
    "Rotation.from_mrp(mrp)": (Rotation.from_mrp, V * 0.3, 3, False),
    "Rotation.from_euler('xyz', angles)": (lambda a: Rotation.from_euler("xyz", a), V, 3, False),
    "Rotation.apply(vectors)": (R6.apply, V, 3, False),
    "Rotation.align_vectors(a, b)": (lambda a: Rotation.align_vectors(a, V)[0], V, 3, True),
    "Quaternion(components)": (Quaternion, Q, 4, False),
    "slerp(q0, q1, t)": (lambda q: quatkit.slerp(q, Q, 0.3), Q, 4, True),
    "nlerp(q0, q1, t)": (lambda q: quatkit.nlerp(q, Q, 0.3), Q, 4, True),
    "slerp(q0, q1, t) — t": (lambda t: quatkit.slerp(Q[0], Q[1], t), T / 5, None, False),
    "slerp_nd(a, b, t)": (lambda a: quatkit.slerp_nd(a, U, 0.3), U, 3, True),
    "Slerp(times, rotations) — times": (lambda t: quatkit.Slerp(t, R6), T, None, False),
    "RotationSpline(times, rotations) — times": (
        lambda t: quatkit.RotationSpline(t, R6),
        T,
        None,
        False,
    ),
    "CatmullRom(times, keys) — keys": (lambda k: qi.CatmullRom(T, k), Q, 4, True),
    "Squad(times, keys) — times": (lambda t: qi.Squad(t, R6), T, None, False),
    "MinimumAccelerationSpline(times, keys) — keys": (
        lambda k: qi.MinimumAccelerationSpline(T, k),
        Q,
        4,
        True,
    ),
    "spline(t) (evaluation)": (CURVE, T / 2, None, False),
    "spline.angular_velocity(t)": (CURVE.angular_velocity, T / 2, None, False),
    "bezier(control_points, t)": (lambda c: qi.bezier(c, 0.4), Q[:4], 4, True),
    "matrix.polar(m)": (qm.polar, M, 3, False),
    "matrix.nearest_rotation(m)": (qm.nearest_rotation, M, 3, True),
    "Track(name, times, rotations) — times": (lambda t: Track("x", t, R6), T, None, False),
    "RigidTransform.from_matrix(matrix)": (RigidTransform.from_matrix, M4, 4, True),
    "RigidTransform.from_components(translation, rotation) — translation": (
        lambda t: RigidTransform.from_components(t, R6),
        V,
        3,
        False,
    ),
    "RigidTransform.from_dual_quat(dual_quat)": (RigidTransform.from_dual_quat, DQ, 8, True),
    "RigidTransform.from_exp_coords(exp_coords)": (RigidTransform.from_exp_coords, XI, 6, False),
    "RigidTransform.apply(vector)": (TF6.apply, V, 3, False),
    "DualQuaternion(components)": (DualQuaternion, DQ, 8, False),
    "sclerp(a, b, t) — t": (lambda t: quatkit.sclerp(TF6, TF_B, t), T / 5, None, False),
}

COLUMNS = [
    "NaN",
    "inf",
    "zero norm",
    "wrong shape",
    "wrong dtype",
    "empty",
    "non-contiguous",
    "read-only",
]

# Expected behaviour where it is not the default of the column (see _expected).
EXCEPTIONS = {
    ("Rotation.apply(vectors)", "empty"): "ValueError",  # scipy: one or N vectors
    ("Rotation.align_vectors(a, b)", "empty"): "ValueError",
    ("Slerp(times, rotations) — times", "empty"): "ValueError",
    ("RotationSpline(times, rotations) — times", "empty"): "ValueError",
    ("CatmullRom(times, keys) — keys", "empty"): "ValueError",
    ("Squad(times, keys) — times", "empty"): "ValueError",
    ("MinimumAccelerationSpline(times, keys) — keys", "empty"): "ValueError",
    ("bezier(control_points, t)", "empty"): "ValueError",
    ("Track(name, times, rotations) — times", "empty"): "ValueError",
    ("Rotation.from_matrix(matrix)", "zero norm"): "ValueError",  # the zero matrix
    ("matrix.polar(m)", "zero norm"): "ok",  # Q = I, S = 0 is a valid decomposition
    ("Rotation.align_vectors(a, b)", "zero norm"): "ok",  # a zero vector carries no weight
    ("slerp(q0, q1, t)", "empty"): "ValueError",  # (0,) does not broadcast with (6,)
    ("nlerp(q0, q1, t)", "empty"): "ValueError",
    ("slerp_nd(a, b, t)", "empty"): "ValueError",
    ("slerp(q0, q1, t) — t", "wrong shape"): "ok",  # t of any shape broadcasts
    ("spline(t) (evaluation)", "wrong shape"): "ok",  # any shape of times is a batch
    ("spline.angular_velocity(t)", "wrong shape"): "ok",
    # six rotations against zero translations/vectors/times do not broadcast (scipy: ValueError)
    ("RigidTransform.from_components(translation, rotation) — translation", "empty"): "ValueError",
    ("RigidTransform.apply(vector)", "empty"): "ValueError",
    ("sclerp(a, b, t) — t", "empty"): "ValueError",
    # scipy reads a zero real part as the identity (its own tests assert it)
    ("RigidTransform.from_dual_quat(dual_quat)", "zero norm"): "ok",
}


def _expected(name: str, column: str) -> str:
    if (name, column) in EXCEPTIONS:
        return EXCEPTIONS[(name, column)]
    _, _, width, zero_applies = ENTRY_POINTS[name]
    if column in ("NaN", "inf", "wrong shape"):
        return "ValueError"
    if column == "zero norm":
        if width is None:
            return "n/a"  # times, not vectors: zero is an ordinary time
        return "ValueError" if zero_applies else "ok"
    if column == "wrong dtype":
        return "TypeError"
    if column == "empty":
        return "empty"
    return "ok"


def _bad(column: str, valid: np.ndarray, width):
    x = np.array(valid, dtype=np.float64)
    if column in ("NaN", "inf"):
        x.flat[len(x.flat) // 2] = np.nan if column == "NaN" else -np.inf
        return x
    if column == "zero norm":
        x[1] = 0.0
        return x
    if column == "wrong shape":
        if width is None:
            return np.zeros((len(x), 2))
        return np.zeros(x.shape[:-1] + (width + 1,))
    if column == "wrong dtype":
        return x.astype(np.complex128) + 1j
    if column == "empty":
        return np.zeros((0,) + x.shape[1:])
    raise AssertionError(column)


CELLS = [(n, c) for n in ENTRY_POINTS for c in COLUMNS if _expected(n, c) != "n/a"]


@pytest.mark.parametrize("name,column", CELLS, ids=[f"{n} | {c}" for n, c in CELLS])
def test_cell(name, column):
    call, valid, width, _ = ENTRY_POINTS[name]
    expected = _expected(name, column)
    if column in ("non-contiguous", "read-only"):
        base = np.array(valid, dtype=np.float64)
        if column == "non-contiguous":
            wide = (
                np.zeros(base.shape[:-1] + (2 * base.shape[-1],))
                if base.ndim > 1
                else np.zeros(2 * len(base))
            )
            x = wide[..., ::2]
            x[...] = base
            assert not x.flags.c_contiguous
        else:
            x = base.copy()
            x.setflags(write=False)
        before = x.copy()
        got = _result(call(x))
        want = _result(call(base.copy()))
        np.testing.assert_equal(got, want)
        np.testing.assert_array_equal(x, before)  # never mutated
        return
    x = _bad(column, valid, width)
    if expected in ("ValueError", "TypeError"):
        with pytest.raises(ValueError if expected == "ValueError" else TypeError) as info:
            call(x)
        assert len(str(info.value)) > 10
        return
    out = _result(call(x))
    if expected == "empty":
        assert np.size(out) == 0
    else:  # accepted: finite results
        assert expected == "ok" and np.size(out) > 0 and np.all(np.isfinite(out))


def table() -> str:
    lines = [
        "# Bad input: what every public entry point does",
        "",
        "Generated from tests/test_bad_input_audit.py (one test per cell). `ValueError` /",
        "`TypeError`: raised with a one-line message naming the problem (and, for batches, the",
        "index). `ok`: accepted; non-contiguous and read-only arrays give the same result as a",
        "contiguous copy and are never modified. `empty`: an empty result of the right shape.",
        "`n/a`: the input is times, where zero is an ordinary value. Zero norm `ok`: zero is a",
        "valid value there (a zero rotation vector is the identity).",
        "Wrong dtype means complex input; strings and objects are also a `TypeError`.",
        "",
        "| entry point | " + " | ".join(COLUMNS) + " |",
        "|---|" + "---|" * len(COLUMNS),
    ]
    for name in ENTRY_POINTS:
        cells = " | ".join(_expected(name, c) for c in COLUMNS)
        lines.append(f"| `{name}` | {cells} |")
    from hostile.formats_doc import section  # the file formats, backed by the hostile corpus

    return "\n".join(lines) + "\n" + section()


DOC = Path(__file__).resolve().parents[1] / "docs" / "BAD_INPUT.md"


def test_docs_table_is_current():
    assert DOC.read_text() == table(), "run: python tests/test_bad_input_audit.py"


if __name__ == "__main__":
    DOC.parent.mkdir(exist_ok=True)
    DOC.write_text(table())
    print(f"wrote {DOC}", file=sys.stderr)
