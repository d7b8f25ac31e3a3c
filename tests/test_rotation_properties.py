"""Hypothesis properties of quatkit.Rotation (HYPOTHESIS_PROFILE=thorough for many more)."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation as SciRotation

from quatkit import Rotation

component = st.floats(-1, 1, allow_nan=False, allow_infinity=False)
quat = arrays(np.float64, (4,), elements=component).filter(lambda q: np.linalg.norm(q) > 1e-3)
vector = arrays(np.float64, (3,), elements=st.floats(-10, 10, allow_nan=False))
seq = st.sampled_from(
    [a + b + c for a in "xyz" for b in "xyz" for c in "xyz" if a != b and b != c]
).flatmap(lambda s: st.sampled_from([s, s.upper()]))


@given(quat, vector)
def test_q_and_minus_q_rotate_alike(q, v):
    assert np.allclose(Rotation.from_quat(q).apply(v), Rotation.from_quat(-q).apply(v), atol=1e-13)


@given(quat, vector)
def test_apply_agrees_with_scipy(q, v):
    assert np.allclose(
        Rotation.from_quat(q).apply(v), SciRotation.from_quat(q).apply(v), atol=1e-13
    )


@given(quat, seq)
def test_euler_round_trip(q, s):
    r = Rotation.from_quat(q)
    angles = r.as_euler(s, suppress_warnings=True)
    assert Rotation.from_euler(s, angles).angle_to(r) <= 2e-15


@given(quat)
def test_matrix_rotvec_mrp_round_trips(q):
    r = Rotation.from_quat(q)
    # two conversions, each rounding: matrix entries (2 eps) and Shepperd (2.6e-16 rad)
    assert Rotation.from_matrix(r.as_matrix()).angle_to(r) <= 8e-16
    # |r| up to pi carries eps*pi of absolute rounding, and each direction rounds it
    assert Rotation.from_rotvec(r.as_rotvec()).angle_to(r) <= 2 * np.pi * np.finfo(float).eps
    assert Rotation.from_mrp(r.as_mrp()).angle_to(r) <= 8e-16


@given(quat, quat, vector)
def test_composition_order(p, q, v):
    rp, rq = Rotation.from_quat(p), Rotation.from_quat(q)
    assert np.allclose((rp * rq).apply(v), rp.apply(rq.apply(v)), atol=1e-12)
    assert (rp * rp.inv()).magnitude() <= 1e-15
