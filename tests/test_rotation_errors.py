"""Bad input to quatkit.Rotation: the same exception type as scipy, a message that starts
with scipy's sentence, and (beyond scipy) errors for NaN/inf and the batch position."""

from __future__ import annotations

import re

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SciRotation

from quatkit import Rotation

# (name, callable taking the Rotation class) for inputs both libraries reject.
SHARED_ERRORS = {
    "quat_shape": lambda R: R.from_quat([1, 2, 3]),
    "quat_shape_2d": lambda R: R.from_quat(np.zeros((2, 5))),
    "quat_zero_norm": lambda R: R.from_quat([[0, 0, 0, 1], [0, 0, 0, 0]]),
    "matrix_shape": lambda R: R.from_matrix(np.eye(4)),
    "matrix_flat": lambda R: R.from_matrix(np.zeros(9)),
    "matrix_reflection": lambda R: R.from_matrix([np.eye(3), -np.eye(3)]),
    "matrix_singular": lambda R: R.from_matrix(np.zeros((3, 3))),
    "rotvec_shape": lambda R: R.from_rotvec([1, 2]),
    "rotvec_nd_shape": lambda R: R.from_rotvec(np.zeros((2, 2, 4))),
    "mrp_shape": lambda R: R.from_mrp([1, 2]),
    "euler_bad_axis": lambda R: R.from_euler("xyw", [1, 2, 3]),
    "euler_too_long": lambda R: R.from_euler("xyzx", [1, 2, 3, 4]),
    "euler_mixed_case": lambda R: R.from_euler("xYz", [1, 2, 3]),
    "euler_repeated_axis": lambda R: R.from_euler("xxz", [1, 2, 3]),
    "euler_angle_count": lambda R: R.from_euler("xyz", [1, 2]),
    "euler_angle_count_short": lambda R: R.from_euler("x", [1, 2]),
    "as_euler_two_axes": lambda R: R.identity().as_euler("xy"),
    "as_euler_bad_axis": lambda R: R.identity().as_euler("xyw"),
    "as_euler_repeated": lambda R: R.identity().as_euler("xxy"),
    "apply_shape": lambda R: R.identity().apply([1, 2]),
    "apply_broadcast": lambda R: R.random(3, rng=0).apply(np.zeros((2, 3))),
    "mul_broadcast": lambda R: R.random(3, rng=0) * R.random(2, rng=0),
    "mul_type": lambda R: R.random(3, rng=0) * 3,
    "pow_modulus": lambda R: pow(R.random(3, rng=0), 2, 3),
    "pow_array": lambda R: R.random(3, rng=0) ** np.array([1, 2]),
    "getitem_single": lambda R: R.identity()[0],
    "setitem_single": lambda R: R.identity().__setitem__(0, R.identity()),
    "setitem_type": lambda R: R.random(3, rng=0).__setitem__(0, 3),
    "len_single": lambda R: len(R.identity()),
    "iter_single": lambda R: next(iter(R.identity())),
    "getitem_out_of_range": lambda R: R.random(3, rng=0)[5],
    "identity_num_and_shape": lambda R: R.identity(3, shape=(3,)),
    "random_num_and_shape": lambda R: R.random(3, shape=(3,)),
    "mean_empty": lambda R: R.random(0, rng=0).mean(),
    "mean_negative_weights": lambda R: R.random(3, rng=0).mean(weights=[1, -1, 1]),
    "mean_weights_shape": lambda R: R.random(3, rng=0).mean(weights=[1, 1]),
    "mean_axis_range": lambda R: R.random(3, rng=0).mean(axis=2),
    "mean_axis_type": lambda R: R.random(3, rng=0).mean(axis=1.5),
    "approx_equal_broadcast": lambda R: R.random(3, rng=0).approx_equal(R.random(2, rng=0)),
    "concatenate_type": lambda R: R.concatenate([R.identity(), 3]),
    "align_shape": lambda R: R.align_vectors([1, 2], [1, 2]),
    "align_different_shapes": lambda R: R.align_vectors(np.zeros((2, 3)), np.zeros((3, 3))),
    "align_weight_count": lambda R: R.align_vectors(np.eye(3), np.eye(3), weights=[1, 1]),
    "align_weight_ndim": lambda R: R.align_vectors(np.eye(3), np.eye(3), weights=[[1, 1, 1]]),
    "align_negative_weight": lambda R: R.align_vectors(np.eye(3), np.eye(3), weights=[1, -1, 1]),
    "align_two_infinite": lambda R: R.align_vectors(
        np.eye(3), np.eye(3), weights=[np.inf, np.inf, 1]
    ),
    "align_sensitivity_inf": lambda R: R.align_vectors(
        np.eye(3), np.eye(3), weights=[np.inf, 1, 1], return_sensitivity=True
    ),
    "align_zero_primary": lambda R: R.align_vectors([0, 0, 0], [1, 0, 0]),
    "davenport_order": lambda R: R.from_davenport(np.eye(3), "q", [1, 2, 3]),
    "davenport_not_orthogonal": lambda R: R.from_davenport(np.ones((3, 3)), "e", [1, 2, 3]),
    "davenport_axis_length": lambda R: R.from_davenport(np.ones((3, 2)), "e", [1, 2, 3]),
    "davenport_angle_count": lambda R: R.from_davenport(np.eye(3), "e", [1, 2]),
    "as_davenport_two_axes": lambda R: R.identity().as_davenport(np.eye(3)[:2], "e"),
    "as_davenport_not_orthogonal": lambda R: R.identity().as_davenport(np.ones((3, 3)), "e"),
    "as_davenport_order": lambda R: R.identity().as_davenport(np.eye(3), "x"),
    "group_name": lambda R: R.create_group("Q"),
    "group_axis": lambda R: R.create_group("C3", axis="W"),
}


def _raise(fn, cls):
    with pytest.raises(Exception) as info:
        fn(cls)
    return info.value


@pytest.mark.parametrize("name", sorted(SHARED_ERRORS))
def test_errors_have_scipys_type_and_wording(name):
    fn = SHARED_ERRORS[name]
    theirs = _raise(fn, SciRotation)
    ours = _raise(fn, Rotation)
    assert type(ours) is type(theirs), (type(ours), type(theirs))
    # scipy users match on scipy's sentence: it must be found in ours.
    assert re.search(re.escape(str(theirs).split("\n")[0][:60]), str(ours)), (
        str(ours),
        str(theirs),
    )


def test_from_quat_zero_norm_names_the_index():
    q = np.ones((2, 3, 4))
    q[1, 2] = 0
    with pytest.raises(
        ValueError, match=r"Found zero norm quaternions in `quat`\. First at index \(1, 2\)"
    ):
        Rotation.from_quat(q)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_from_quat_rejects_non_finite(bad):
    q = np.array([[0, 0, 0, 1.0], [bad, 0, 0, 1]])
    with pytest.raises(
        ValueError, match=r"non-finite \(NaN or inf\) values in `quat`\. First at index 1"
    ):
        Rotation.from_quat(q)


def test_from_matrix_rejects_nan_where_scipy_crashes_in_svd():
    with pytest.raises(ValueError, match=r"non-finite \(NaN or inf\) values in `matrix`"):
        Rotation.from_matrix(np.full((3, 3), np.nan))


def test_from_matrix_reflection_message_names_matrix_and_index():
    m = np.stack([np.eye(3), np.diag([1.0, 1.0, -1.0])])
    with pytest.raises(
        ValueError, match=r"Non-positive determinant .* in rotation matrix 1: \[\[ ?1\."
    ):
        Rotation.from_matrix(m)


@pytest.mark.parametrize(
    "call, what",
    [
        (lambda: Rotation.from_rotvec([np.nan, 0, 0]), "rotvec"),
        (lambda: Rotation.from_mrp([0, np.inf, 0]), "mrp"),
        (lambda: Rotation.from_euler("xyz", [0, np.nan, 0]), "angles"),
        (lambda: Rotation.identity().apply([np.nan, 0, 0]), "vectors"),
    ],
)
def test_non_finite_inputs_are_rejected(call, what):
    with pytest.raises(ValueError, match=rf"non-finite \(NaN or inf\) values in `{what}`"):
        call()


@pytest.mark.parametrize(
    "value, error",
    [
        ([1 + 2j, 0, 0, 1], TypeError),
        (["a", "b", "c", "d"], TypeError),
        ([[1, 2, 3, 4], [1, 2]], ValueError),
        (np.zeros((0, 4)), None),
    ],
)
def test_from_quat_dtypes(value, error):
    if error is None:
        assert Rotation.from_quat(value).shape == (0,)
    else:
        with pytest.raises(error):
            Rotation.from_quat(value)


def test_integer_and_bool_input_become_float64():
    assert Rotation.from_quat([0, 0, 0, 1]).as_quat().dtype == np.float64
    assert Rotation.from_rotvec(np.array([True, False, False])).as_quat().dtype == np.float64


def test_pow_rejects_non_finite_exponent():
    with pytest.raises(ValueError, match="Exponent must be finite"):
        Rotation.identity() ** np.nan


def test_mean_rejects_zero_total_weight():
    with pytest.raises(ValueError, match="Weights sum to zero"):
        Rotation.random(3, rng=0).mean(weights=[0, 0, 0])


def test_no_panic_reaches_python_on_hostile_input():
    import quatkit._core as core

    hostile = [np.zeros(5), np.zeros((3, 4)) + np.nan, np.full((2, 4), 1e308), np.zeros(0)]
    for arr in hostile:
        for fn in (core.normalize, core.to_matrix, core.magnitude, core.to_rotvec):
            width = {core.normalize: 4, core.to_matrix: 9, core.magnitude: 1, core.to_rotvec: 3}[fn]
            out = np.empty((max(arr.size // 4, 1), width))
            try:
                fn(np.ascontiguousarray(arr, dtype=float), out)
            except ValueError:
                pass  # a clear error is fine; a PanicException (BaseException) is not
    with pytest.raises(TypeError):
        core.compose(np.zeros(4, np.int64), np.zeros(4), np.zeros(4))
    with pytest.raises(ValueError):
        core.compose(np.zeros(4), np.zeros(8)[::2], np.zeros(4))
