"""Accuracy against mpmath at 120 bits (see references.py), reported at the end of the run.

Each test computes the worst error over random and edge-case inputs, records it for the
summary table and asserts a bound a few ulps above what we measured, so a regression fails.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np
import pytest

from quatkit import Quaternion, Rotation, slerp

import references as ref
from conftest import edge_quats, random_quats, record_accuracy

EPS = np.finfo(np.float64).eps
EPS32 = float(np.finfo(np.float32).eps)


def tiny_angle_quats() -> np.ndarray:
    axes = np.random.default_rng(30).normal(size=(18, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.repeat(10.0 ** -np.arange(4, 13, 2), 4)[:18]
    return Rotation.from_rotvec(axes * angles[:, None]).as_quat()


def near_pi_quats() -> np.ndarray:
    axes = np.random.default_rng(31).normal(size=(12, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.pi - np.repeat(10.0 ** -np.arange(3, 15, 3), 3)
    return Rotation.from_rotvec(axes * angles[:, None]).as_quat()


def inputs() -> np.ndarray:
    return np.concatenate(
        [random_quats(300, seed=32), edge_quats(), tiny_angle_quats(), near_pi_quats()]
    )


def test_magnitude_accuracy_in_ulps():
    worst = 0.0
    for q in inputs():
        got = Rotation.from_quat(q).magnitude()
        exact = ref.rotation_angle(ref.normalize(ref.mpq(q)))
        worst = max(worst, ref.ulps(got, exact))
    record_accuracy("Rotation.magnitude (f64, incl. 1e-12 and pi-1e-12)", worst, "ulp", 4)
    assert worst <= 4


def test_angle_to_accuracy_down_to_tiny_angles():
    worst = 0.0
    base = random_quats(20, seed=33)
    for q0 in base:
        for k in range(4, 13):
            r0 = Rotation.from_quat(q0)
            r1 = Rotation.from_rotvec(np.array([0.6, 0.0, 0.8]) * 10.0**-k) * r0
            exact = ref.angle_between(ref.mpq(r0.as_quat()), ref.mpq(r1.as_quat()))
            got = r0.angle_to(r1)
            worst = max(worst, float(abs(mp.mpf(got) - exact) / exact))
    record_accuracy("angle_to, relative error, angles 1e-4..1e-12", worst / EPS, "eps", 4)
    assert worst <= 4 * EPS


def test_from_matrix_accuracy_in_radians():
    worst = 0.0
    for q in inputs():
        exact_q = ref.normalize(ref.mpq(q))
        m = np.array([[float(v) for v in row] for row in ref.matrix(exact_q)])
        got = Rotation.from_matrix(m).as_quat()
        worst = max(worst, float(ref.angle_between(exact_q, ref.mpq(got))))
    record_accuracy("from_matrix angle error (f64, trace ~ -1, 180 deg)", worst, "rad", 3e-16)
    assert worst <= 3e-16


def test_from_matrix_float32_accuracy():
    worst = 0.0
    for q in inputs()[:150]:
        exact_q = ref.normalize(ref.mpq(q))
        m = np.array([[float(v) for v in row] for row in ref.matrix(exact_q)], dtype=np.float32)
        got = Rotation.from_matrix(m).as_quat()
        exact_m_q = ref.normalize(ref.mpq(q))
        worst = max(worst, float(ref.angle_between(exact_m_q, ref.mpq(got.astype(np.float64)))))
    record_accuracy("from_matrix angle error (f32)", worst, "rad", 2.5e-7)
    assert worst <= 2.5e-7


def test_as_matrix_accuracy_in_ulps_of_one():
    worst = 0.0
    for q in inputs()[:200]:
        exact = ref.matrix(ref.normalize(ref.mpq(q)))
        got = Rotation.from_quat(q).as_matrix()
        worst = max(
            worst,
            max(float(abs(mp.mpf(got[i, j]) - exact[i][j])) for i in range(3) for j in range(3)),
        )
    record_accuracy("as_matrix max entry error", worst / EPS, "eps", 4)
    assert worst <= 4 * EPS


def test_rotvec_round_trip_accuracy():
    worst = 0.0
    for q in inputs():
        exact_q = ref.normalize(ref.mpq(q))
        rv = Rotation.from_quat(q).as_rotvec()
        v = ref.qlog(exact_q if exact_q[3] >= 0 else [-c for c in exact_q])
        norm = mp.sqrt(sum((2 * c) ** 2 for c in v[:3]))
        if norm == 0:
            assert np.all(rv == 0)
            continue
        worst = max(worst, max(float(abs(mp.mpf(rv[k]) - 2 * v[k]) / norm) for k in range(3)))
    record_accuracy(
        "as_rotvec error relative to |rotvec| (incl. tiny, near pi)", worst / EPS, "eps", 8
    )
    assert worst <= 8 * EPS


@pytest.mark.parametrize("dtype, bound", [(np.float64, 8 * EPS), (np.float32, 8 * EPS32)])
def test_slerp_accuracy_against_the_sine_formula(dtype, bound):
    rng = np.random.default_rng(34)
    q0 = random_quats(60, seed=35)
    near = (
        Rotation.from_rotvec(rng.normal(size=(60, 3)) * 1e-6) * Rotation.from_quat(q0)
    ).as_quat()
    q1 = np.concatenate([random_quats(60, seed=36), near])
    q0 = np.concatenate([q0, q0])
    q0, q1 = q0.astype(dtype), q1.astype(dtype)
    worst = 0.0
    for t in (0.0, 0.1, 0.5, 0.77, 1.0, 1.5, -0.25):
        got = slerp(q0, q1, dtype(t))
        for a, b, g in zip(q0, q1, got):
            exact = ref.slerp(ref.mpq(a), ref.mpq(b), mp.mpf(float(dtype(t))))
            worst = max(worst, max(float(abs(mp.mpf(float(g[k])) - exact[k])) for k in range(4)))
    name = f"slerp max component error ({np.dtype(dtype).name}, t in [-0.25, 1.5])"
    record_accuracy(name, worst / np.finfo(dtype).eps, "eps", bound / np.finfo(dtype).eps)
    assert worst <= bound


def test_quaternion_log_exp_accuracy():
    rng = np.random.default_rng(37)
    q = np.concatenate(
        [random_quats(100, seed=38) * rng.uniform(0.1, 10, size=(100, 1)), tiny_angle_quats()]
    )
    worst_log = worst_scalar = worst_exp = 0.0
    logs = Quaternion(q).log().to_array()
    for a, g in zip(q, logs):
        exact = ref.qlog(ref.mpq(a))
        vnorm = mp.sqrt(sum(c * c for c in exact[:3]))
        worst_log = max(
            worst_log, max(float(abs(mp.mpf(g[k]) - exact[k]) / vnorm) for k in range(3))
        )
        # ln|q|: absolute error (for |q| = 1 to rounding it is itself ~1e-16)
        worst_scalar = max(
            worst_scalar, float(abs(mp.mpf(g[3]) - exact[3]) / max(1, abs(exact[3])))
        )
    p = rng.normal(size=(100, 4))
    p[:20, :3] *= 1e-9
    exps = Quaternion(p).exp().to_array()
    for a, g in zip(p, exps):
        exact = ref.qexp(ref.mpq(a))
        scale = max(abs(c) for c in exact)
        worst_exp = max(
            worst_exp, max(float(abs(mp.mpf(g[k]) - exact[k]) / scale) for k in range(4))
        )
    record_accuracy(
        "Quaternion.log vector part, relative (angles to 1e-12)", worst_log / EPS, "eps", 4
    )
    record_accuracy(
        "Quaternion.log scalar part ln|q|, abs or relative", worst_scalar / EPS, "eps", 4
    )
    record_accuracy("Quaternion.exp error relative to |exp q|", worst_exp / EPS, "eps", 4)
    assert worst_log <= 4 * EPS
    assert worst_scalar <= 4 * EPS
    assert worst_exp <= 4 * EPS


def test_as_euler_accuracy_against_closed_form():
    worst = 0.0
    q = np.concatenate([random_quats(200, seed=39)])
    angles = Rotation.from_quat(q).as_euler("xyz")
    for a, g in zip(q, angles):
        exact = ref.euler_from_matrix_xyz_extrinsic(ref.matrix(ref.mpq(a)))
        worst = max(worst, max(float(abs(mp.mpf(g[k]) - exact[k])) for k in range(3)))
    record_accuracy("as_euler('xyz') absolute angle error", worst / EPS, "eps", 8)
    assert worst <= 8 * EPS


@pytest.mark.parametrize("seq", ["xyz", "ZXZ", "yzy", "XZY"])
def test_euler_round_trip_near_gimbal_lock(seq):
    symmetric = seq[0].lower() == seq[2].lower()
    worst = 0.0
    for k in range(1, 16):
        for sign in (1, -1):
            mid = (0.0 if symmetric else np.pi / 2) + sign * 10.0**-k
            if symmetric and mid < 0:
                mid = np.pi - 10.0**-k
            r = Rotation.from_euler(seq, [0.7, mid, -0.4])
            angles = r.as_euler(seq, suppress_warnings=True)
            back = ref.from_euler(seq, angles)
            worst = max(worst, float(ref.angle_between(ref.mpq(r.as_quat()), back)))
    record_accuracy(f"Euler round trip '{seq}', 1e-1..1e-15 from gimbal lock", worst, "rad", 1e-15)
    assert worst <= 1e-15
