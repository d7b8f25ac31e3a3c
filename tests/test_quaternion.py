"""quatkit.Quaternion: general quaternion arithmetic against closed forms and mpmath."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from quatkit import Quaternion, Rotation

import references as ref

finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)
quat_arrays = arrays(np.float64, (4,), elements=finite)


def test_hamilton_units():
    i, j, k, one = (Quaternion(np.eye(4)[n]) for n in range(4))
    assert i * j == k and j * k == i and k * i == j
    assert j * i == -k
    for u in (i, j, k):
        assert u * u == -one
    assert (i * j * k).to_array().tolist() == [0, 0, 0, -1]


@given(quat_arrays, quat_arrays)
def test_product_matches_mpmath(a, b):
    got = (Quaternion(a) * Quaternion(b)).to_array()
    exact = ref.qmul(ref.mpq(a), ref.mpq(b))
    scale = max(1.0, float(np.linalg.norm(a) * np.linalg.norm(b)))
    assert all(abs(float(got[k]) - float(exact[k])) <= 4e-16 * scale for k in range(4))


@given(quat_arrays)
def test_inverse_and_division(a):
    q = Quaternion(a)
    if np.linalg.norm(a) < 1e-3:
        return
    one = (q * q.inverse()).to_array()
    assert np.allclose(one, [0, 0, 0, 1], atol=1e-14)
    assert np.allclose((q / q).to_array(), [0, 0, 0, 1], atol=1e-14)


def test_add_sub_scale_and_scalars():
    p = Quaternion([1.0, 2, 3, 4])
    q = Quaternion([0.5, -1, 0, 2])
    assert (p + q).to_array().tolist() == [1.5, 1, 3, 6]
    assert (p - q).to_array().tolist() == [0.5, 3, 3, 2]
    assert (2 * p).to_array().tolist() == [2, 4, 6, 8]
    assert (p * 2).to_array().tolist() == [2, 4, 6, 8]
    assert (p / 2).to_array().tolist() == [0.5, 1, 1.5, 2]
    assert (p + 1).to_array().tolist() == [1, 2, 3, 5]  # a real scalar adds to w
    assert (1 - p).to_array().tolist() == [-1, -2, -3, -3]
    assert (-p).to_array().tolist() == [-1, -2, -3, -4]


def test_broadcasting_batches():
    a = Quaternion(np.random.default_rng(0).normal(size=(3, 1, 4)))
    b = Quaternion(np.random.default_rng(1).normal(size=(5, 4)))
    c = a * b
    assert c.shape == (3, 5)
    assert np.allclose(c[1, 2].to_array(), (a[1, 0] * b[2]).to_array())
    assert (a * np.arange(5.0)).shape == (3, 5)


def test_conj_norm_normalized_dot():
    q = Quaternion([1.0, 2, 2, 4])
    assert q.conj().to_array().tolist() == [-1, -2, -2, 4]
    assert q.norm() == 5.0
    assert np.allclose(q.normalized().to_array(), [0.2, 0.4, 0.4, 0.8])
    assert q.dot(Quaternion([1, 0, 0, 1])) == 5.0


def test_exp_log_round_trip_and_mpmath():
    rng = np.random.default_rng(2)
    q = Quaternion(rng.normal(size=(50, 4)))
    assert np.allclose(q.log().exp().to_array(), q.to_array(), atol=1e-14)
    v = rng.normal(size=4)
    exact = ref.qexp(ref.mpq(v))
    assert np.allclose(
        Quaternion(v).exp().to_array(), [float(c) for c in exact], rtol=1e-15, atol=1e-15
    )


def test_power_matches_repeated_product_and_rotation_scaling():
    q = Quaternion([0.3, -0.2, 0.5, 0.8])
    cube = (q * q * q).to_array()
    assert np.allclose((q**3).to_array(), cube, atol=1e-15)
    assert np.allclose((q**0.5 * q**0.5).to_array(), q.to_array(), atol=1e-15)
    assert (q ** np.array([1.0, 2.0, 3.0])).shape == (3,)
    r = Rotation.from_rotvec([0, 0, 1.2])
    half = r.as_quaternion() ** 0.5
    assert np.isclose(half.to_rotation().magnitude(), 0.6)


def test_indexing_iteration_and_numpy_interop():
    arr = np.arange(24.0).reshape(2, 3, 4)
    q = Quaternion(arr)
    assert q.shape == (2, 3) and len(q) == 2
    assert np.array_equal(np.asarray(q), arr)
    assert np.array_equal(np.asarray(q[1, 2]), arr[1, 2])
    assert [x.shape for x in q] == [(3,), (3,)]
    assert q.w.shape == (2, 3) and float(q[0, 0].w) == 3.0
    assert np.array_equal(q.vector, arr[..., :3])
    assert np.array_equal(Quaternion(arr[0, 0], scalar_first=True).to_array(), [1, 2, 3, 0])
    assert np.array_equal(Quaternion([1, 2, 3, 4]).to_array(scalar_first=True), [4, 1, 2, 3])
    assert Quaternion(np.float32([0, 0, 0, 1])).dtype == np.float32
    arr_copy = arr.copy()
    _ = q * q
    assert np.array_equal(arr, arr_copy), "inputs are never mutated"


def test_to_rotation_normalizes():
    r = Quaternion([0, 0, 0, 3.0]).to_rotation()
    assert np.array_equal(r.as_quat(), [0, 0, 0, 1])


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: Quaternion([0, 0, 0, 0]).inverse(), "Zero quaternion has no inverse"),
        (lambda: Quaternion([0, 0, 0, 0]).normalized(), "Zero quaternion cannot be normalized"),
        (lambda: Quaternion([0, 0, 0, 0]).log(), "Logarithm of a zero quaternion"),
        (
            lambda: Quaternion([0, 0, 0, 0]) ** -1.0,
            "Zero quaternion raised to a non-positive power",
        ),
        (lambda: Quaternion([1, 2, 3]), r"shape \(\.\.\., 4\)"),
        (
            lambda: Quaternion([[0, 0, 0, 1], [np.nan, 0, 0, 1]]),
            r"Non-finite quaternion \(NaN or inf\). First at index 1",
        ),
        (
            lambda: (
                Quaternion([0, 0, 0, 1]).to_rotation()
                if False
                else Quaternion([0, 0, 0, 0]).to_rotation()
            ),
            "Found zero norm quaternions",
        ),
    ],
)
def test_bad_input_raises_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_complex_input_is_a_type_error():
    with pytest.raises(TypeError, match="must be real"):
        Quaternion([1j, 0, 0, 1])
