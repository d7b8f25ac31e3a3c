"""quatkit.Rotation against scipy.spatial.transform.Rotation (the oracle).

Every public method on random inputs and on the edge-case set; batch shapes; float32.
Quaternions are compared as rotations (q and -q are equal) unless scipy fixes the sign.
"""

from __future__ import annotations

import pickle
import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SciRotation

from quatkit import Quaternion, Rotation

from conftest import edge_quats, random_quats

ALL_SEQS = [a + b + c for a in "xyz" for b in "xyz" for c in "xyz" if a != b and b != c]
ALL_SEQS += [s.upper() for s in ALL_SEQS]


def quats():
    return np.concatenate([random_quats(200, seed=1), edge_quats()])


def same_rotation(qa, qb, atol=1e-14):
    """Rows of qa and qb are the same rotations (up to sign)."""
    d = np.abs(np.sum(np.asarray(qa) * np.asarray(qb), axis=-1))
    return np.all(np.abs(d - 1) <= atol)


def test_from_quat_as_quat_match_scipy():
    q = quats() * 3.0
    assert np.allclose(
        Rotation.from_quat(q).as_quat(), SciRotation.from_quat(q).as_quat(), atol=1e-15
    )
    assert np.allclose(
        Rotation.from_quat(q).as_quat(canonical=True),
        SciRotation.from_quat(q).as_quat(canonical=True),
        atol=1e-15,
    )
    assert np.allclose(
        Rotation.from_quat(q, scalar_first=True).as_quat(scalar_first=True),
        SciRotation.from_quat(q, scalar_first=True).as_quat(scalar_first=True),
        atol=1e-15,
    )


def test_as_matrix_matches_scipy():
    q = quats()
    assert np.allclose(
        Rotation.from_quat(q).as_matrix(), SciRotation.from_quat(q).as_matrix(), atol=4e-16
    )


def test_from_matrix_matches_scipy_including_branch_boundaries():
    m = SciRotation.from_quat(quats()).as_matrix()
    ours = Rotation.from_matrix(m).as_quat()
    theirs = SciRotation.from_matrix(m).as_quat()
    assert same_rotation(ours, theirs)
    assert np.allclose(ours, theirs, atol=1e-15)  # same sign choice as scipy


def test_from_matrix_non_orthogonal_matches_scipy_procrustes(rng):
    m = SciRotation.from_quat(random_quats(100, seed=2)).as_matrix() + 1e-3 * rng.normal(
        size=(100, 3, 3)
    )
    assert same_rotation(
        Rotation.from_matrix(m).as_quat(), SciRotation.from_matrix(m).as_quat(), atol=1e-13
    )


def test_from_matrix_assume_valid_matches_scipy():
    m = SciRotation.from_quat(quats()).as_matrix()
    assert same_rotation(
        Rotation.from_matrix(m, assume_valid=True).as_quat(),
        SciRotation.from_matrix(m, assume_valid=True).as_quat(),
    )


def test_rotvec_matches_scipy():
    q = quats()
    assert np.allclose(
        Rotation.from_quat(q).as_rotvec(), SciRotation.from_quat(q).as_rotvec(), atol=1e-14
    )
    assert np.allclose(
        Rotation.from_quat(q).as_rotvec(degrees=True),
        SciRotation.from_quat(q).as_rotvec(degrees=True),
        atol=1e-12,
    )
    rv = np.random.default_rng(3).normal(size=(50, 3))
    assert same_rotation(Rotation.from_rotvec(rv).as_quat(), SciRotation.from_rotvec(rv).as_quat())
    assert same_rotation(
        Rotation.from_rotvec(rv * 50, degrees=True).as_quat(),
        SciRotation.from_rotvec(rv * 50, degrees=True).as_quat(),
    )


def test_mrp_matches_scipy():
    q = quats()
    assert np.allclose(
        Rotation.from_quat(q).as_mrp(), SciRotation.from_quat(q).as_mrp(), atol=1e-14
    )
    p = np.random.default_rng(4).normal(size=(50, 3))
    assert same_rotation(Rotation.from_mrp(p).as_quat(), SciRotation.from_mrp(p).as_quat())


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_euler_matches_scipy_all_sequences(seq):
    q = random_quats(100, seed=5)
    ours = Rotation.from_quat(q).as_euler(seq)
    theirs = SciRotation.from_quat(q).as_euler(seq)
    diff = np.angle(np.exp(1j * (ours - theirs)))  # compare modulo 2 pi
    assert np.abs(diff).max() < 1e-13
    angles = np.random.default_rng(6).uniform(-np.pi, np.pi, size=(50, 3))
    assert same_rotation(
        Rotation.from_euler(seq, angles).as_quat(), SciRotation.from_euler(seq, angles).as_quat()
    )
    deg = np.rad2deg(angles)
    assert same_rotation(
        Rotation.from_euler(seq, deg, degrees=True).as_quat(),
        SciRotation.from_euler(seq, deg, degrees=True).as_quat(),
    )


@pytest.mark.parametrize("seq", ["x", "Y", "zx", "XY"])
def test_from_euler_short_sequences_match_scipy(seq):
    angles = np.random.default_rng(7).uniform(-3, 3, size=(10, len(seq)))
    assert same_rotation(
        Rotation.from_euler(seq, angles).as_quat(), SciRotation.from_euler(seq, angles).as_quat()
    )
    assert (
        Rotation.from_euler(seq, angles[0]).single == SciRotation.from_euler(seq, angles[0]).single
    )


def test_from_euler_scalar_angle_is_single():
    assert Rotation.from_euler("z", 0.3).single
    assert np.allclose(
        Rotation.from_euler("z", 0.3).as_quat(), SciRotation.from_euler("z", 0.3).as_quat()
    )


@pytest.mark.parametrize("seq", ["zxz", "XYX", "xyz", "ZYX"])
def test_as_euler_at_exact_gimbal_lock_warns_like_scipy(seq):
    symmetric = seq[0].lower() == seq[2].lower()
    for middle in (0.0, np.pi) if symmetric else (np.pi / 2, -np.pi / 2):
        r = Rotation.from_euler(seq, [0.4, middle, 0.3])
        s = SciRotation.from_quat(r.as_quat())
        with pytest.warns(UserWarning, match="Gimbal lock detected"):
            ours = r.as_euler(seq)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            theirs = s.as_euler(seq)
        assert ours[2] == 0  # scipy's convention: the third angle is zeroed
        assert Rotation.from_euler(seq, ours).approx_equal(r, atol=4 * np.finfo(float).eps)
        assert Rotation.from_euler(seq, theirs).approx_equal(r, atol=1e-7)


def test_as_euler_near_gimbal_lock_is_exact_where_scipy_is_not():
    # 1e-9 from the singularity scipy zeroes the third angle (error ~2e-9); we do not.
    r = Rotation.from_euler("zxz", [0.4, 1e-9, 0.3])
    angles = r.as_euler("zxz")
    assert Rotation.from_euler("zxz", angles).angle_to(r) < 1e-15
    with pytest.warns(UserWarning):
        s = SciRotation.from_quat(r.as_quat()).as_euler("zxz")
    assert Rotation.from_euler("zxz", s).angle_to(r) > 1e-10


def test_suppress_warnings_silences_gimbal_lock():
    r = Rotation.from_euler("zxz", [0.4, 0.0, 0.3])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r.as_euler("zxz", suppress_warnings=True)


def test_davenport_matches_scipy():
    rng = np.random.default_rng(8)
    q = random_quats(50, seed=9)
    a0 = rng.normal(size=3)
    a0 /= np.linalg.norm(a0)
    a1 = np.cross(a0, rng.normal(size=3))
    a1 /= np.linalg.norm(a1)
    a2 = np.cross(a1, rng.normal(size=3))
    axes = np.array([a0, a1, a2])
    for order in ("e", "i", "extrinsic", "intrinsic"):
        ours = Rotation.from_quat(q).as_davenport(axes, order)
        theirs = SciRotation.from_quat(q).as_davenport(axes, order)
        assert np.abs(np.angle(np.exp(1j * (ours - theirs)))).max() < 1e-12
        assert same_rotation(
            Rotation.from_davenport(axes, order, theirs).as_quat(),
            SciRotation.from_davenport(axes, order, theirs).as_quat(),
        )


def test_apply_matches_scipy_with_broadcasting(rng):
    q = random_quats(30, seed=10)
    v = rng.normal(size=(30, 3))
    r, s = Rotation.from_quat(q), SciRotation.from_quat(q)
    assert np.allclose(r.apply(v), s.apply(v), atol=1e-14)
    assert np.allclose(r.apply(v, inverse=True), s.apply(v, inverse=True), atol=1e-14)
    assert np.allclose(r.apply(v[0]), s.apply(v[0]), atol=1e-14)
    assert np.allclose(r[0].apply(v), s[0].apply(v), atol=1e-14)
    assert r[0].apply(v[0]).shape == s[0].apply(v[0]).shape == (3,)
    assert r[:1].apply(v[0]).shape == s[:1].apply(v[0]).shape == (1, 3)


def test_mul_pow_inv_match_scipy():
    q = quats()
    r, s = Rotation.from_quat(q), SciRotation.from_quat(q)
    assert same_rotation((r * r[::-1]).as_quat(), (s * s[::-1]).as_quat())
    assert same_rotation((r[0] * r).as_quat(), (s[0] * s).as_quat())
    assert np.allclose(r.inv().as_quat(), s.inv().as_quat())
    for n in (0, 1, -1, 2, 0.5, -2.5):
        assert same_rotation((r**n).as_quat(), (s**n).as_quat(), atol=1e-13), n
    assert (r[0] * r[1]).single


def test_magnitude_and_approx_equal_match_scipy():
    q = quats()
    r, s = Rotation.from_quat(q), SciRotation.from_quat(q)
    assert np.allclose(r.magnitude(), s.magnitude(), atol=1e-15)
    assert np.ndim(r[0].magnitude()) == np.ndim(s[0].magnitude()) == 0
    other = Rotation.from_rotvec(np.full((len(q), 3), 1e-9)) * r
    eq = r.approx_equal(other, atol=1e-8)
    eq_s = s.approx_equal(SciRotation.from_quat(other.as_quat()), atol=1e-8)
    assert np.array_equal(eq, eq_s)
    assert np.array_equal(
        r.approx_equal(other, atol=1e-6, degrees=True),
        s.approx_equal(SciRotation.from_quat(other.as_quat()), atol=1e-6, degrees=True),
    )


def test_mean_matches_scipy():
    q = random_quats(40, seed=11)
    base = Rotation.from_quat(q[:1])
    noisy = Rotation.from_rotvec(np.random.default_rng(12).normal(scale=0.1, size=(40, 3))) * base
    s = SciRotation.from_quat(noisy.as_quat())
    assert same_rotation(noisy.mean().as_quat(), s.mean().as_quat(), atol=1e-12)
    w = np.random.default_rng(13).uniform(0, 2, size=40)
    assert same_rotation(noisy.mean(weights=w).as_quat(), s.mean(weights=w).as_quat(), atol=1e-12)
    grid = Rotation.from_quat(random_quats(24, seed=14).reshape(2, 3, 4, 4))
    sgrid = SciRotation.from_quat(grid.as_quat())
    for axis in (None, 0, 1, -1, (0, 2)):
        m, ms = grid.mean(axis=axis), sgrid.mean(axis=axis)
        assert m.shape == ms.shape, axis
        assert same_rotation(m.as_quat(), ms.as_quat(), atol=1e-12), axis


def test_reduce_matches_scipy():
    group = Rotation.create_group("O")
    sgroup = SciRotation.from_quat(group.as_quat())
    q = random_quats(20, seed=15)
    r, s = Rotation.from_quat(q), SciRotation.from_quat(q)
    ours, li, ri = r.reduce(left=group, return_indices=True)
    theirs, sli, sri = s.reduce(left=sgroup, return_indices=True)
    assert same_rotation(ours.as_quat(), theirs.as_quat(), atol=1e-13)
    assert np.array_equal(li, sli) and ri is None and sri is None
    # With a group on both sides, l p r and l' p r' tie exactly in angle (conjugation keeps
    # the scalar part), so rounding picks among equals: compare the reduced angles.
    both = r.reduce(left=group, right=group)
    assert np.allclose(
        both.magnitude(), s.reduce(left=sgroup, right=sgroup).magnitude(), atol=1e-13
    )


def test_align_vectors_matches_scipy(rng):
    truth = Rotation.from_quat(random_quats(1, seed=16)[0])
    b = rng.normal(size=(10, 3))
    a = truth.apply(b) + 1e-3 * rng.normal(size=(10, 3))
    w = rng.uniform(0.5, 2, size=10)
    r, rssd, sens = Rotation.align_vectors(a, b, weights=w, return_sensitivity=True)
    sr, srssd, ssens = SciRotation.align_vectors(a, b, weights=w, return_sensitivity=True)
    assert same_rotation(r.as_quat(), sr.as_quat(), atol=1e-12)
    direct = np.sqrt(np.sum(w * np.sum((a - r.apply(b)) ** 2, axis=1)))
    assert abs(rssd - direct) <= 1e-15  # computed from residuals, no cancellation
    assert abs(rssd - srssd) < 1e-10  # scipy's sqrt(sum - 2 sigma) loses ~1e-12 here
    assert np.allclose(sens, ssens, rtol=1e-9, atol=1e-12)


def test_align_vectors_infinite_weight_and_single_pair_match_scipy(rng):
    a = rng.normal(size=(4, 3))
    b = rng.normal(size=(4, 3))
    w = np.array([1.0, np.inf, 2.0, 0.5])
    r, rssd = Rotation.align_vectors(a, b, weights=w)
    sr, srssd = SciRotation.align_vectors(a, b, weights=w)
    assert same_rotation(r.as_quat(), sr.as_quat(), atol=1e-12)
    assert abs(rssd - srssd) < 1e-12
    r1, _ = Rotation.align_vectors(a[0], b[0])
    sr1, _ = SciRotation.align_vectors(a[0], b[0])
    assert same_rotation(r1.as_quat(), sr1.as_quat(), atol=1e-12)


def test_identity_random_and_groups_match_scipy():
    assert np.array_equal(Rotation.identity(3).as_quat(), SciRotation.identity(3).as_quat())
    assert Rotation.identity().single and not Rotation.identity(1).single
    assert Rotation.identity(shape=(2, 3)).shape == SciRotation.identity(shape=(2, 3)).shape
    # same generator, same draws
    assert np.allclose(
        Rotation.random(5, rng=42).as_quat(), SciRotation.random(5, rng=42).as_quat(), atol=1e-15
    )
    assert np.allclose(
        Rotation.random(rng=7).as_quat(), SciRotation.random(rng=7).as_quat(), atol=1e-15
    )
    assert Rotation.random(shape=(2, 2), rng=1).shape == (2, 2)
    for group in ("I", "O", "T", "C1", "C4", "D2", "D6"):
        for axis in "xyzXYZ":
            ours = Rotation.create_group(group, axis).as_quat()
            theirs = SciRotation.create_group(group, axis).as_quat()
            assert len(ours) == len(theirs)
            d = np.abs(ours @ theirs.T)
            assert np.allclose(d.max(axis=0), 1) and np.allclose(d.max(axis=1), 1), (group, axis)


def test_random_is_uniform_over_so3():
    # The fraction of rotations with angle below 30 degrees is (theta - sin theta)/pi.
    angles = Rotation.random(200_000, rng=3).magnitude()
    expected = (np.pi / 6 - np.sin(np.pi / 6)) / np.pi
    assert abs(np.mean(angles < np.pi / 6) - expected) < 0.002


def test_container_protocol_matches_scipy():
    q = random_quats(6, seed=17)
    r, s = Rotation.from_quat(q), SciRotation.from_quat(q)
    assert len(r) == len(s) == 6
    assert np.allclose(r[2].as_quat(), s[2].as_quat())
    assert np.allclose(r[1:4].as_quat(), s[1:4].as_quat())
    assert np.allclose(r[[0, 5]].as_quat(), s[[0, 5]].as_quat())
    mask = np.array([True, False, True, False, False, True])
    assert np.allclose(r[mask].as_quat(), s[mask].as_quat())
    assert r[2].single and not r[2:3].single
    assert np.allclose([x.as_quat() for x in r], [x.as_quat() for x in s], atol=1e-15)
    r2 = Rotation.from_quat(q)
    r2[1] = Rotation.identity()
    assert np.array_equal(r2[1].as_quat(), [0, 0, 0, 1])
    assert np.array_equal(r[1].as_quat(), q[1]), "setitem on a copy must not touch the original"
    grid = Rotation.from_quat(random_quats(12, seed=18).reshape(3, 4, 4))
    assert grid.shape == (3, 4) and grid[1].shape == (4,) and grid[1, 2].single
    assert grid[..., 0].shape == (3,)
    assert bool(r) and r.shape == (6,) and r[0].shape == ()


def test_concatenate_and_pickle():
    a, b = Rotation.random(3, rng=1), Rotation.random(rng=2)
    c = Rotation.concatenate([a, b])
    assert len(c) == 4 and np.array_equal(c[3].as_quat(), b.as_quat())
    for obj in (a, b, Rotation.from_quat(np.float32([0, 0, 0, 1]))):
        back = pickle.loads(pickle.dumps(obj))
        assert back.single == obj.single and np.array_equal(back.as_quat(), obj.as_quat())
        assert back.as_quat().dtype == obj.as_quat().dtype


def test_repr_matches_scipy():
    q = random_quats(2, seed=19)
    assert repr(Rotation.from_quat(q)) == repr(SciRotation.from_quat(q))
    assert repr(Rotation.from_quat(q[0])) == repr(SciRotation.from_quat(q[0]))


def test_nd_batches_broadcast_like_scipy():
    q = random_quats(12, seed=20).reshape(3, 4, 4)
    r, s = Rotation.from_quat(q), SciRotation.from_quat(q)
    assert (r * r[0]).shape == (s * s[0]).shape == (3, 4)
    assert np.allclose((r * r[0]).as_matrix(), (s * s[0]).as_matrix(), atol=1e-15)
    v = np.random.default_rng(21).normal(size=(4, 3))
    assert np.allclose(r.apply(v), s.apply(v), atol=1e-14)
    assert r.as_euler("xyz").shape == s.as_euler("xyz").shape == (3, 4, 3)
    assert r.as_matrix().shape == (3, 4, 3, 3)
    m = s.as_matrix()
    assert same_rotation(Rotation.from_matrix(m).as_quat().reshape(-1, 4), q.reshape(-1, 4))


def test_float32_is_kept_and_accurate():
    q32 = random_quats(100, seed=22, dtype=np.float32)
    r = Rotation.from_quat(q32)
    assert r.as_quat().dtype == np.float32
    for out in (
        r.as_matrix(),
        r.as_rotvec(),
        r.as_euler("xyz"),
        r.as_mrp(),
        r.magnitude(),
        r.apply(np.float32([1, 2, 3])),
        (r * r).as_quat(),
        r.inv().as_quat(),
        (r**0.5).as_quat(),
        r.mean().as_quat(),
        r.as_matrix4(),
    ):
        assert out.dtype == np.float32
    s = SciRotation.from_quat(q32.astype(np.float64))
    assert np.allclose(r.as_matrix(), s.as_matrix(), atol=4e-7)
    assert Rotation.from_matrix(np.float32(s.as_matrix())).as_quat().dtype == np.float32
    assert r.apply(np.ones(3)).dtype == np.float64  # mixed precision promotes


def test_extras_matrix4_slerp_angle_to_as_quaternion():
    r = Rotation.from_quat(random_quats(5, seed=23))
    m4 = r.as_matrix4()
    assert np.allclose(m4[:, :3, :3], r.as_matrix()) and np.array_equal(
        m4[:, 3], np.tile([0, 0, 0, 1.0], (5, 1))
    )
    gl = r.as_matrix4(opengl=True)
    assert np.array_equal(gl.reshape(5, 4, 4).transpose(0, 2, 1), m4)
    a, b = r[0], r[1]
    mid = a.slerp(b, 0.5)
    assert np.isclose(a.angle_to(mid), a.angle_to(b) / 2, atol=1e-15)
    assert isinstance(r.as_quaternion(), Quaternion)
    assert np.allclose(np.asarray(r.as_quaternion()), r.as_quat())


def test_inputs_are_never_mutated(rng):
    q = random_quats(5, seed=24) * 2
    m = SciRotation.from_quat(q).as_matrix() * 1.0001
    v = rng.normal(size=(5, 3))
    copies = [x.copy() for x in (q, m, v)]
    Rotation.from_quat(q).apply(v)
    Rotation.from_matrix(m)
    Rotation.from_rotvec(v)
    Rotation.from_euler("xyz", v)
    for x, c in zip((q, m, v), copies):
        assert np.array_equal(x, c)


def test_non_contiguous_and_readonly_inputs_work():
    q = random_quats(10, seed=25)
    wide = np.zeros((10, 8))
    wide[:, ::2] = q
    view = wide[:, ::2]
    assert not view.flags.c_contiguous
    ro = q.copy()
    ro.flags.writeable = False
    assert np.allclose(Rotation.from_quat(view).as_quat(), Rotation.from_quat(ro).as_quat())
    assert np.allclose(
        Rotation.from_quat(q).apply(wide[:, :6:2]), SciRotation.from_quat(q).apply(wide[:, :6:2])
    )


@pytest.mark.parametrize("weighted", [False, True])
def test_mean_of_many_rotations_matches_scipy(weighted):
    # above the kernel's threading threshold and not a multiple of its four accumulators
    n = 200_003
    rng = np.random.default_rng(42)
    base = SciRotation.from_rotvec([0.3, -0.2, 0.5])
    spread = SciRotation.from_rotvec(rng.normal(scale=0.3, size=(n, 3)))
    q = (base * spread).as_quat()
    q[::3] *= -1  # the mean ignores signs
    w = rng.uniform(0.1, 2.0, size=n) if weighted else None
    ours = Rotation.from_quat(q).mean(weights=w)
    ref = SciRotation.from_quat(q).mean(weights=w)
    assert ours.angle_to(Rotation.from_quat(ref.as_quat())) < 1e-12
