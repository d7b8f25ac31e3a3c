"""slerp / nlerp / lerp / slerp_nd and Rotation2D: closed forms, constant speed, edges."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SciRotation
from scipy.spatial.transform import Slerp as SciSlerp

import quatkit
from quatkit import Rotation, Rotation2D, lerp, nlerp, slerp, slerp_nd

from conftest import random_quats


def test_slerp_matches_scipy_slerp():
    q = random_quats(2, seed=40)
    t = np.linspace(0, 1, 11)
    ours = slerp(q[0], q[1], t)
    theirs = SciSlerp([0, 1], SciRotation.from_quat(q))(t).as_quat()
    assert np.allclose(np.abs(np.sum(ours * theirs, axis=1)), 1, atol=1e-15)


def test_slerp_moves_at_constant_angular_speed():
    q = random_quats(2, seed=41)
    t = np.linspace(0, 1, 101)
    r = Rotation.from_quat(slerp(q[0], q[1], t))
    steps = r[1:].angle_to(r[:-1])
    assert np.ptp(steps) < 1e-14
    assert np.allclose(np.linalg.norm(slerp(q[0], q[1], t), axis=1), 1, atol=2e-16)


def test_slerp_ends_identical_inputs_and_extrapolation():
    q = random_quats(2, seed=42)
    assert np.array_equal(slerp(q[0], q[1], 0.0), q[0])
    q1 = q[1] if q[0] @ q[1] >= 0 else -q[1]
    assert np.array_equal(slerp(q[0], q[1], 1.0), q1)
    assert np.array_equal(slerp(q[0], q[0], 0.37), q[0])
    a, b = Rotation.identity(), Rotation.from_rotvec([0, 0, 0.5])
    assert np.isclose(a.slerp(b, 3.0).magnitude(), 1.5)
    assert np.isclose(a.slerp(b, -1.0).angle_to(Rotation.from_rotvec([0, 0, -0.5])), 0, atol=1e-15)


def test_slerp_shortest_and_long_arc():
    a = np.array([0, 0, 0, 1.0])
    b = -Rotation.from_rotvec([0, 0, 0.4]).as_quat()  # same rotation, far hemisphere
    short = Rotation.from_quat(slerp(a, b, 0.5))
    assert np.isclose(short.magnitude(), 0.2)
    long = Rotation.from_quat(slerp(a, b, 0.5, shortest=False))
    assert np.isclose(long.magnitude(), np.pi - 0.2)


def test_slerp_broadcasts_and_accepts_out():
    q0 = random_quats(5, seed=43)
    q1 = random_quats(1, seed=44)[0]
    t = np.linspace(0, 1, 5)
    out = np.empty((5, 4))
    res = slerp(q0, q1, t, out=out)
    assert res is out
    assert np.allclose(out[2], slerp(q0[2], q1, t[2]))
    grid = slerp(q0[:, None], q1, np.linspace(0, 1, 3))
    assert grid.shape == (5, 3, 4)
    with pytest.raises(ValueError, match="`out` must be"):
        slerp(q0, q1, t, out=np.empty((4, 4)))


def test_slerp_keeps_float32():
    q = random_quats(2, seed=45, dtype=np.float32)
    assert slerp(q[0], q[1], np.float32(0.5)).dtype == np.float32


def test_nlerp_and_lerp_do_what_the_lecture_says():
    a = np.array([0, 0, 0, 1.0])
    b = Rotation.from_rotvec([0, 0, 2.5]).as_quat()
    t = np.linspace(0, 1, 51)
    raw = lerp(a, b, t)
    # the chord's midpoint is cos(phi/2) from the origin, phi = 1.25 the 4D angle
    assert np.isclose(np.min(np.linalg.norm(raw, axis=1)), np.cos(1.25 / 2)), (
        "lerp leaves the sphere"
    )
    n = nlerp(a, b, t)
    assert np.allclose(np.linalg.norm(n, axis=1), 1, atol=2e-16)
    speeds = Rotation.from_quat(n)[1:].angle_to(Rotation.from_quat(n)[:-1])
    assert speeds.max() / speeds.min() > 1.4, "nlerp is not uniform in angle"
    assert np.allclose(lerp(a, b, 0.25), 0.75 * a + 0.25 * b)


def test_slerp_rejects_bad_input():
    a = np.array([0, 0, 0, 1.0])
    with pytest.raises(ValueError, match="must hold unit quaternions.*First at index 1"):
        slerp(np.stack([a, 2 * a]), a, 0.5)
    with pytest.raises(ValueError, match=r"non-finite .* `t`"):
        slerp(a, a, np.nan)
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\)"):
        slerp(a[:3], a[:3], 0.5)
    with pytest.raises(ValueError, match="Cannot broadcast"):
        slerp(random_quats(3), random_quats(2), 0.5)
    with pytest.raises(ValueError, match="non-finite"):
        slerp([np.nan, 0, 0, 1], a, 0.5)


def test_slerp_nd_on_circle_sphere_and_beyond():
    c = slerp_nd([1.0, 0.0], [0.0, 1.0], np.linspace(0, 1, 7))
    assert np.allclose(np.arctan2(c[:, 1], c[:, 0]), np.linspace(0, np.pi / 2, 7), atol=1e-15)
    a = np.array([1.0, 0, 0])
    b = np.array([0.0, 0.6, 0.8])
    s = slerp_nd(a, b, 0.5)
    assert np.isclose(np.linalg.norm(s), 1) and np.isclose(s @ a, s @ b)
    v = np.random.default_rng(46).normal(size=(2, 7))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    mid = slerp_nd(v[0], v[1], 0.3)
    angle = np.arccos(np.clip(v[0] @ v[1], -1, 1))
    assert np.isclose(np.arccos(np.clip(mid @ v[0], -1, 1)), 0.3 * angle)
    with pytest.raises(ValueError, match="Antiparallel"):
        slerp_nd(a, -a, 0.5)


def test_rotation2d_is_the_complex_plane_warm_up():
    a = Rotation2D.from_angle(0.3)
    b = Rotation2D.from_angle(1.0)
    assert np.isclose((a * b).angle(), 1.3)
    assert np.isclose((a * a.inv()).angle(), 0)
    assert np.allclose(
        Rotation2D.from_angle(90, degrees=True).apply([[1, 0], [0, 1]]), [[0, 1], [-1, 0]]
    )
    t = np.linspace(0, 1, 5)
    path = a.slerp(b, t).angle()
    assert np.allclose(np.diff(path), 0.7 / 4)
    wrap = Rotation2D.from_angle(3.0).slerp(Rotation2D.from_angle(-3.0), 0.5)
    assert np.isclose(abs(wrap.angle()), np.pi), "shorter arc goes through pi"
    m = Rotation2D.from_angle(0.5).as_matrix()
    assert np.allclose(m @ m.T, np.eye(2)) and np.isclose(np.linalg.det(m), 1)
    with pytest.raises(ValueError, match="zero complex"):
        Rotation2D([0j])
    with pytest.raises(ValueError, match="non-finite"):
        Rotation2D.from_angle(np.inf)
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 2\)"):
        a.apply([1, 2, 3])


def test_public_namespace():
    for name in quatkit.__all__:
        assert getattr(quatkit, name) is not None
