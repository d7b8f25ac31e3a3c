"""quatkit.DualQuaternion against dual-quaternion arithmetic written here in numpy (Hamilton
product, power series of exp), scipy's RigidTransform, and its own identities."""

from __future__ import annotations

import numpy as np
import pytest
from test_rigid_core import _dq_exp_series, _dqmul

from quatkit import DualQuaternion, RigidTransform, Rotation

IDENTITY = np.array([0, 0, 0, 1.0, 0, 0, 0, 0])


def test_product_broadcasts_and_matches_the_formula():
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(2, 1, 8)), rng.normal(size=(3, 8))
    got = np.asarray(DualQuaternion(a) * DualQuaternion(b))
    assert got.shape == (2, 3, 8)
    np.testing.assert_allclose(got, _dqmul(a, b), atol=1e-15)


def test_linear_operations_are_numpys():
    rng = np.random.default_rng(1)
    a, b = rng.normal(size=(4, 8)), rng.normal(size=(4, 8))
    da, db = DualQuaternion(a), DualQuaternion(b)
    np.testing.assert_array_equal(np.asarray(da + db), a + b)
    np.testing.assert_array_equal(np.asarray(da - db), a - b)
    np.testing.assert_array_equal(np.asarray(2.5 * da), 2.5 * a)
    np.testing.assert_array_equal(np.asarray(da * np.arange(4.0)), a * np.arange(4.0)[:, None])
    np.testing.assert_array_equal(np.asarray(-da), -a)


def test_conjugates_norm_inverse():
    rng = np.random.default_rng(2)
    x = rng.normal(size=(6, 8))
    d = DualQuaternion(x)
    c = np.asarray(d.conj())
    np.testing.assert_array_equal(c[:, [3, 7]], x[:, [3, 7]])
    np.testing.assert_array_equal(c[:, [0, 1, 2, 4, 5, 6]], -x[:, [0, 1, 2, 4, 5, 6]])
    np.testing.assert_array_equal(np.asarray(d.dual_conj())[:, 4:], -x[:, 4:])
    r, du = x[:, :4], x[:, 4:]
    n = np.linalg.norm(r, axis=1)
    np.testing.assert_allclose(d.norm(), np.stack([n, (r * du).sum(1) / n], 1), rtol=1e-14)
    np.testing.assert_allclose(np.asarray(d * d.inverse()), np.tile(IDENTITY, (6, 1)), atol=1e-14)
    u = d.normalized()
    np.testing.assert_allclose(u.norm(), np.tile([1.0, 0.0], (6, 1)), atol=1e-15)
    # a unit dual quaternion's conjugate is its inverse
    np.testing.assert_allclose(np.asarray(u * u.conj()), np.tile(IDENTITY, (6, 1)), atol=1e-15)


def test_exp_log_pow():
    rng = np.random.default_rng(3)
    x = rng.normal(size=(10, 8)) * 0.5
    d = DualQuaternion(x)
    np.testing.assert_allclose(np.asarray(d.exp()), _dq_exp_series(x), atol=1e-14)
    np.testing.assert_allclose(np.asarray(d.exp().log()), x, atol=1e-14)
    u = DualQuaternion.from_rigid_transform(
        RigidTransform.from_components(rng.normal(size=(10, 3)), Rotation.random(10, rng=rng))
    )
    half = u**0.5
    np.testing.assert_allclose(np.asarray(half * half), np.asarray(u), atol=1e-14)
    np.testing.assert_allclose(np.asarray(u**2), np.asarray(u * u), atol=1e-14)


def test_rigid_transform_round_trip_and_scipy():
    from scipy.spatial.transform import RigidTransform as SciRigid

    rng = np.random.default_rng(4)
    x = rng.normal(size=(7, 8))
    tf = DualQuaternion(x).to_rigid_transform()
    np.testing.assert_allclose(tf.as_matrix(), SciRigid.from_dual_quat(x).as_matrix(), atol=1e-14)
    back = DualQuaternion.from_rigid_transform(tf)
    np.testing.assert_allclose(back.to_rigid_transform().as_matrix(), tf.as_matrix(), atol=1e-15)
    sf = DualQuaternion(x[:, [3, 0, 1, 2, 7, 4, 5, 6]], scalar_first=True)
    np.testing.assert_array_equal(np.asarray(sf), x)
    np.testing.assert_array_equal(sf.as_array(scalar_first=True), x[:, [3, 0, 1, 2, 7, 4, 5, 6]])


def test_errors_and_inputs_untouched():
    x = np.tile(IDENTITY, (2, 3, 1))
    x[1, 2, :4] = 0
    keep = x.copy()
    d = DualQuaternion(x)
    for call in (d.normalized, d.inverse, d.log, d.to_rigid_transform):
        with pytest.raises(ValueError, match=r"zero real part.*\(1, 2\)"):
            call()
    with pytest.raises(ValueError, match="zero real part"):
        d**0.5
    with pytest.raises(ValueError, match=r"non-finite.*\(0, 1\)"):
        bad = keep.copy()
        bad[0, 1, 5] = np.nan
        DualQuaternion(bad)
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 8\)"):
        DualQuaternion(np.zeros(7))
    with pytest.raises(TypeError, match="RigidTransform"):
        DualQuaternion.from_rigid_transform(Rotation.identity())
    np.testing.assert_array_equal(x, keep)
