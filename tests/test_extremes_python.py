"""The numeric contract at the extremes, Python side (issue 13, section 3).

Indexing never reaches the quaternion axis; arrays handed out are the caller's own; every
``Rotation`` holds its own unit quaternions; float32 stays float32 where the README promises
it; messages name the user's argument and position in plain numbers. References are numpy
indexing of the raw components, the glTF specification's slerp written out here, and float64
numpy arithmetic. The hypothesis strategies include subnormals, 1e±300 and huge ``t``.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import quatkit
from quatkit import Quaternion, Rotation, lerp, nlerp, slerp
from quatkit import interpolate as qi
from quatkit.matrix import decompose_affine

# -- strategies with the extremes ------------------------------------------------------------

TINY = [5e-324, 1e-320, 2.2250738585072014e-308, 1e-300, 1e-200]
HUGE = [1e200, 1e300, 1.7976931348623157e308]
extreme_floats = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False),
    st.sampled_from(TINY + HUGE + [-x for x in TINY + HUGE] + [0.0, -0.0]),
)
huge_t = st.one_of(
    st.sampled_from([1e14, 1e16, 1e30, 3.5e38, 1e39, 1e200, 1e300, 1.7e308]).flatmap(
        lambda x: st.sampled_from([x, -x])
    ),
    st.floats(-1e6, 1e6, allow_nan=False),
)
unit_quat = (
    st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4)
    .filter(lambda q: np.linalg.norm(q) > 0.1)
    .map(lambda q: np.asarray(q) / np.linalg.norm(q))
)

BAD_TEXT = re.compile(r"^\(|'nonfinite'|'domain'|`kernel`|`input`|np\.int64|np\.float")


def assert_clean(exc: BaseException) -> None:
    """A message a user can read: no raw KernelError tuple, no internal names, plain ints."""
    text = str(exc)
    assert isinstance(exc, (ValueError, TypeError, IndexError)), repr(exc)
    assert not BAD_TEXT.search(text), text


def assert_unit(q: np.ndarray, dtype=np.float64, tol: float | None = None) -> None:
    assert q.dtype == dtype
    assert np.all(np.isfinite(q))
    if tol is None:
        tol = 1e-6 if dtype == np.float32 else 1e-14
    np.testing.assert_allclose(np.linalg.norm(q.astype(np.float64), axis=-1), 1.0, atol=tol)


# -- indexing ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("shape", "index"),
    [
        ((3,), (slice(None), 0)),
        ((3,), (0, 0)),
        ((3,), (Ellipsis, 0, 0)),
        ((2, 3), (slice(None), slice(None), 0)),
        ((2, 3), (0, 1, 2)),
        ((3,), 3),
        ((3,), np.array([True, False])),
        ((3,), np.array([0, 5])),
    ],
)
def test_indexing_never_reaches_the_quaternion_axis(shape, index):
    r = Rotation.random(shape=shape, rng=0)
    with pytest.raises(IndexError) as info:
        r[index]
    text = str(info.value)
    assert "indexing an array of shape" in text or "out of bounds for axis 0" in text
    with pytest.raises(IndexError):
        r[index] = r[(0,) * len(shape)]
    q = Quaternion(r.as_quat())
    with pytest.raises(IndexError):
        q[index]


@pytest.mark.parametrize(
    ("shape", "index"),
    [
        ((3,), slice(None)),
        ((3,), Ellipsis),
        ((3,), (Ellipsis, 1)),
        ((3,), np.array([0, 2])),
        ((3,), [2, 0, 2]),
        ((3,), np.array([True, False, True])),
        ((3,), (None, slice(1, None))),
        ((2, 3), (slice(None), 0)),
        ((2, 3), (Ellipsis, np.array([0, 2]))),
        ((2, 3), np.array([[True, False, True], [False, False, True]])),
        ((2, 3), (1,)),
        ((2, 3), (None, 0, Ellipsis)),
    ],
)
def test_indexing_batch_axes_like_numpy(shape, index):
    """The result is numpy's indexing of the batch axes of the raw component array."""
    r = Rotation.random(shape=shape, rng=1)
    quats = r.as_quat()
    ix = index if isinstance(index, tuple) else (index,)
    expected = (
        quats[ix + (slice(None),)] if any(i is Ellipsis for i in ix) else quats[ix + (Ellipsis,)]
    )
    got = r[index]
    np.testing.assert_array_equal(got.as_quat(), expected)
    assert not np.shares_memory(got.as_quat(), quats)
    qgot = np.array(Quaternion(quats)[index])
    np.testing.assert_array_equal(qgot, expected)


def test_rotation_setitem_with_mask():
    r = Rotation.identity(4)
    r[np.array([False, True, False, True])] = Rotation.from_rotvec([[0, 0, 1.0], [1.0, 0, 0]])
    np.testing.assert_allclose(
        r.as_rotvec(), [[0, 0, 0], [0, 0, 1.0], [0, 0, 0], [1.0, 0, 0]], atol=1e-15
    )


# -- arrays handed out are the caller's --------------------------------------------------------


def test_np_array_copy_true_copies_a_quaternion():
    q = Quaternion([[1.0, 2, 3, 4], [5, 6, 7, 8]])
    for a in (np.array(q, copy=True), np.array(q, dtype=np.float64, copy=True)):
        a[0, 0] = 99.0
        assert q.x[0] == 1.0
    a32 = np.array(q, dtype=np.float32)
    assert a32.dtype == np.float32
    with pytest.raises(ValueError, match="copy"):
        np.array(q, dtype=np.float32, copy=False)


def test_slerp_out_is_filled_but_not_shared():
    ra, rb = Rotation.random(2, rng=0), Rotation.random(2, rng=1)
    o = np.empty((2, 4))
    res = slerp(ra, rb, 0.3, out=o)
    assert isinstance(res, Rotation)
    np.testing.assert_array_equal(o, res.as_quat())
    before = res.as_quat().copy()
    o[:] = 0.0  # the caller's buffer is theirs
    np.testing.assert_array_equal(res.as_quat(), before)
    assert_unit(res.as_quat())


def test_lerp_of_rotations_is_the_quaternion_array():
    """lerp leaves the unit sphere, so it never makes a Rotation of non-unit quaternions."""
    ra, rb = Rotation.from_quat([0, 0, 0, 1.0]), Rotation.from_quat([0, 0, 1.0, 0])
    out = lerp(ra, rb, 0.5)
    assert isinstance(out, np.ndarray)
    np.testing.assert_allclose(out, [0, 0, 0.5, 0.5])


def _gltf_slerp(a, b, t):
    """The glTF 2.0 specification's slerp (Appendix: interpolation), on unit keys."""
    a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
    d = a @ b
    if d < 0:
        b, d = -b, -d
    theta = np.arccos(min(d, 1.0))
    if theta < 1e-12:
        return a
    return (np.sin((1 - t) * theta) * a + np.sin(t * theta) * b) / np.sin(theta)


@pytest.mark.parametrize("mode", ["LINEAR", "STEP"])
def test_gltf_sampler_of_non_unit_keys_gives_unit_rotations(mode):
    keys = np.array([[0, 0, 0, 2.0], [0, 0, 3.0, 0], [1.0, 1, 0.5, 0.25]])
    s = qi.GltfSampler([0, 1, 2], keys, mode)
    t = np.linspace(-0.5, 2.5, 31)
    got = s(t).as_quat()
    assert_unit(got)
    for ti, qi_ in zip(t, got):
        tc = min(max(ti, 0.0), 2.0)
        i = min(int(tc), 1)
        u = tc - i
        if mode == "STEP":
            ref = keys[2] if tc == 2.0 else keys[i]
            ref = ref / np.linalg.norm(ref)
        else:
            ref = _gltf_slerp(keys[i], keys[i + 1], u)
        assert abs(abs(qi_ @ ref) - 1) < 1e-13, (mode, ti)


def test_every_rotation_result_is_unit():
    ra, rb = Rotation.random(5, rng=2), Rotation.random(5, rng=3)
    for r in (slerp(ra, rb, 0.7), nlerp(ra, rb, 0.7), ra[1:3], ra * rb, ra**0.3):
        assert_unit(r.as_quat())


# -- arc length with extrapolate="error" -------------------------------------------------------


@pytest.mark.parametrize("t", [5.0, np.inf, -np.inf, -0.1, 3.0000001])
def test_arc_length_refuses_times_outside_with_error(t):
    keys = Rotation.random(4, rng=1)
    s = qi.reparameterize_by_arc_length(qi.CatmullRom([0, 1, 2, 3], keys, extrapolate="error"))
    for call in (s, s.angular_velocity, s.angular_acceleration):
        with pytest.raises(ValueError, match="outside the key range|non-finite") as info:
            call(t)
        assert_clean(info.value)
    with pytest.raises(ValueError, match=r"First at index \(1, 0\)"):
        s(np.array([[1.0, 2.0], [t if np.isfinite(t) else np.inf, 0.5]]))
    assert_unit(s(np.array([0.0, 1.5, 3.0])).as_quat())


def test_arc_length_refuses_non_finite_times_in_every_mode():
    s = qi.reparameterize_by_arc_length(qi.CatmullRom([0, 1, 2], Rotation.random(3, rng=4)))
    for t in (np.inf, np.nan):
        with pytest.raises(ValueError, match="non-finite"):
            s(t)
    assert_unit(s(np.array([-5.0, 9.0])).as_quat())  # clamp mode holds the ends


# -- float32 ----------------------------------------------------------------------------------


def test_float32_kept_with_python_number_t():
    a = Rotation.random(6, rng=5).as_quat()
    b = Rotation.random(6, rng=6).as_quat()
    a32, b32 = a.astype(np.float32), b.astype(np.float32)
    for fn in (slerp, nlerp, lerp):
        for t in (0.3, 1, -2.5):
            got = fn(a32, b32, t)
            assert got.dtype == np.float32, fn
            ref = fn(a32.astype(np.float64), b32.astype(np.float64), np.float32(t).item())
            np.testing.assert_allclose(got, ref, atol=2e-6)
    r32 = slerp(Rotation.from_quat(a32), Rotation.from_quat(b32), 0.25)
    assert r32.as_quat().dtype == np.float32
    assert slerp(a32, b32, np.float64(0.3)).dtype == np.float64  # a float64 array t promotes


def test_float32_quaternion_arithmetic_with_python_numbers():
    q = Quaternion(np.float32([[1, 2, 3, 4], [0.5, -1, 2, 0.25]]))
    ref = np.float64(np.array(q))
    cases = [
        (q * 2.0, ref * 2),
        (2.0 * q, ref * 2),
        (q / 4, ref / 4),
        (q + 1.5, ref + [0, 0, 0, 1.5]),
        (1 - q, [0, 0, 0, 1] - ref),
    ]
    for got, expected in cases:
        arr = np.array(got)
        assert arr.dtype == np.float32
        np.testing.assert_allclose(arr, expected, rtol=1e-7)
    assert np.array(q * np.float64(2)).dtype == np.float64


@pytest.mark.parametrize("cls", [qi.PiecewiseSlerp, qi.CatmullRom, qi.Squad, qi.KochanekBartels])
def test_float32_keys_make_a_float32_curve(cls):
    keys64 = Rotation.random(5, rng=7).as_quat()
    keys32 = keys64.astype(np.float32)
    times = [0.0, 0.5, 1.25, 2.0, 3.0]  # float64 (a list)
    s = cls(times, Rotation.from_quat(keys32))
    t = np.linspace(0, 3, 13)
    got = s(t).as_quat()
    assert got.dtype == np.float32 and s.dtype == np.float32
    ref = cls(times, keys32.astype(np.float64))(t).as_quat()
    assert np.all(np.abs(np.abs(np.sum(got * ref, axis=-1)) - 1) < 1e-5)
    # times float32 cannot hold (as with quatkit.Slerp): built in float64, results float32;
    # the reference is the float64 curve on times relative to the first key
    far = cls(1.7e9 + np.array(times), keys32)
    got = far(1.7e9 + t).as_quat()
    assert got.dtype == np.float32 and far.dtype == np.float32
    assert far.angular_velocity(1.7e9 + t).dtype == np.float32
    assert np.all(np.abs(np.abs(np.sum(got * ref, axis=-1)) - 1) < 1e-6)


# -- messages ---------------------------------------------------------------------------------


def _bad_calls():
    keys = Rotation.random(3, rng=0)
    r32 = Rotation.from_quat(np.float32([0, 0, 0.1, 1]))
    q32 = Quaternion(np.float32([0, 0, 0.1, 1]))
    nd_zero = np.zeros((2, 2, 4))
    nd_zero[..., 3] = 1
    nd_zero[1, 0] = 0
    nd_affine = np.tile(np.eye(4), (2, 2, 1, 1))
    nd_affine[1, 0, 0, 0] = np.nan
    return {
        "controls overflow": (
            lambda: qi.CatmullRom([0, 1e-320, 1e-300], keys),
            r"keys 0 and 1 \(times\[0\] = 0.0, times\[1\] = 1e-320\)",
        ),
        "times span": (lambda: qi.Squad([-1e308, 0, 1e308], keys), "`times` span more"),
        "rotation from_quat N-d": (lambda: Rotation.from_quat(nd_zero), r"\(1, 0\)"),
        "decompose_affine N-d": (lambda: decompose_affine(nd_affine), r"matrix \(1, 0\)"),
        "davenport N-d angles": (
            lambda: Rotation.from_davenport(
                np.tile(np.eye(3), (2, 1, 1)), "e", np.array([[0, 0, 0], [0, np.nan, 0.0]])
            ),
            r"`angles`. First at index 1",
        ),
        "quaternion operand": (lambda: q32 * 1e300, "operand 1e\\+300 is outside float32"),
        "quaternion exponent": (lambda: q32**1e300, "exponent 1e\\+300 is outside float32"),
        "quaternion nan": (lambda: Quaternion([1.0, 2, 3, 4]) * np.nan, "must be finite"),
        "quaternion overflow": (
            lambda: Quaternion([[1.0, 0, 0, 1], [1e300, 0, 0, 1]]) * 1e10,
            r"product overflows the float64 range. First at index 1",
        ),
        "quaternion product overflow": (
            lambda: Quaternion([1e300, 0, 0, 1.0]) * Quaternion([1e300, 0, 0, 1.0]),
            "product overflows",
        ),
        "quaternion division by zero": (lambda: Quaternion([1.0, 2, 3, 4]) / 0, "by zero"),
        "float32 lerp beyond range": (
            lambda: lerp(np.float32([0, 0, 0, 1]), np.float32([0, 0, 1, 0]), 1e300),
            "overflows float32",
        ),
        "rotation index": (lambda: Rotation.identity(3)[:, 0], "too many indices"),
        "float32 finite exponent": (lambda: r32**np.inf, "Exponent must be finite"),
    }


@pytest.mark.parametrize("name", sorted(_bad_calls()))
def test_messages_name_the_argument_and_position(name):
    call, pattern = _bad_calls()[name]
    with pytest.raises((ValueError, IndexError)) as info:
        call()
    assert re.search(pattern, str(info.value)), str(info.value)
    assert_clean(info.value)


def test_finite_huge_inputs_in_float32_give_float32_rotations():
    """A finite exponent or t beyond float32's range is not reported as non-finite: the
    result is computed in float64 and returned as float32 unit quaternions."""
    r32 = Rotation.from_quat(np.float32([0, 0, 0.1, 1]))
    for n in (1e39, 1e300):
        try:
            assert_unit((r32**n).as_quat(), np.float32)
        except ValueError as exc:  # refused as imprecise, not blamed on the exponent
            assert "loses all precision" in str(exc)
    a, b = np.float32([0, 0, 0, 1]), np.float32([0, 0, 1, 0])
    for fn in (slerp, nlerp):
        out = np.empty(4, np.float32)
        res = fn(a, b, 1e300, out=out)
        assert_unit(res, np.float32)
        np.testing.assert_array_equal(out, res)


# -- properties with the extremes --------------------------------------------------------------


@given(unit_quat, unit_quat, huge_t)
def test_slerp_nlerp_at_any_t_are_unit_or_refused(a, b, t):
    for fn in (slerp, nlerp):
        for dtype in (np.float64, np.float32):
            try:
                q = fn(a.astype(dtype), b.astype(dtype), t)
            except ValueError as exc:  # antiparallel ends, for instance
                assert_clean(exc)
                continue
            # float32 extrapolation far out: the Rust float32 slerp measured |q| - 1 up to
            # 1.5e-5 (128 ulp) at t = 1e14 between keys 6e-5 rad apart, 1.1e-6 at t = 23317
            assert_unit(q, dtype, tol=1e-4 if dtype == np.float32 else 1e-14)


def test_slerp_nlerp_of_almost_equal_ends_at_huge_t():
    """Found by the property above: slerp(a, a (1 + 2^-52), 1e14) had norm 1.0156 (the
    small-angle branch extrapolated the ends' norm difference, t * 1.1e-16); nlerp of ends
    3e-16 apart at t = 1e16 raised 'the result leaves the floating-point range'."""
    a = np.array([0.0, 0.0, 0.7071067811865476, 0.7071067811865476])
    b = np.array([0.0, 0.0, 0.7071067811865477, 0.7071067811865477])
    assert_unit(slerp(a, b, 1e14))
    c = np.array([0.0, 0.0, 0.7071067811865474, 0.7071067811865478])
    d = np.array([0.0, 0.0, 0.7071067811865472, 0.7071067811865477])
    assert_unit(nlerp(c, d, 1e16))


@given(unit_quat, extreme_floats)
def test_rotation_power_is_unit_or_refused(q, n):
    for dtype in (np.float64, np.float32):
        r = Rotation.from_quat(q.astype(dtype))
        try:
            p = r**n
        except ValueError as exc:
            assert_clean(exc)
            continue
        assert_unit(p.as_quat(), dtype)


@given(st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4), extreme_floats)
def test_quaternion_scalar_arithmetic_matches_float64_or_refuses(components, s):
    q = Quaternion(components)
    ref = np.array(components, dtype=np.float64)
    for op, expected in (
        (lambda: q * s, lambda: ref * s),
        (lambda: q + s, lambda: ref + [0, 0, 0, s]),
    ):
        with np.errstate(over="ignore", invalid="ignore"):
            exact = expected()
        try:
            got = np.array(op())
        except ValueError as exc:
            assert_clean(exc)
            assert not np.all(np.isfinite(exact))  # refused only when float64 overflows
            continue
        np.testing.assert_array_equal(got, exact)


@given(st.sampled_from(TINY + HUGE + [1.0]), huge_t)
def test_splines_at_any_time_are_unit_or_refused(scale, t):
    keys = Rotation.random(4, rng=8)
    with np.errstate(over="ignore"):  # times beyond the float range are refused below
        times = np.array([0.0, 1.0, 2.5, 3.0]) * scale
        at = np.array([t, t * scale])
    for cls in (qi.PiecewiseSlerp, qi.CatmullRom, qi.Squad):
        for mode in ("clamp", "extrapolate", "error"):
            try:
                s = cls(times, keys, extrapolate=mode)
                q = s(at).as_quat()
            except ValueError as exc:
                assert_clean(exc)
                continue
            assert_unit(q)


@given(st.sampled_from(TINY + HUGE).flatmap(lambda x: st.sampled_from([x, -x])))
def test_from_quat_of_extreme_components(x):
    q = np.array([x, x, x, x])
    np.testing.assert_allclose(Rotation.from_quat(q).as_quat(), np.sign(x) * 0.5, atol=1e-15)


def test_version_is_a_string():  # the package imports cleanly with every change above
    assert isinstance(quatkit.__version__, str)


# -- every raising cell of the bad-input audit, read for its wording ---------------------------


def _audit():
    import test_bad_input_audit as audit

    return audit


@pytest.mark.parametrize(
    "name,column",
    [c for c in _audit().CELLS if _audit()._expected(*c) in ("ValueError", "TypeError")],
    ids=lambda v: str(v),
)
def test_audit_messages_are_clean(name, column):
    audit = _audit()
    call, valid, width, _ = audit.ENTRY_POINTS[name]
    with pytest.raises((ValueError, TypeError)) as info:
        call(audit._bad(column, valid, width))
    assert_clean(info.value)


@pytest.mark.parametrize("name", sorted(_audit().ENTRY_POINTS))
def test_audit_nd_positions_are_plain_numbers(name):
    """N-d batches with one NaN at (1, 2): a position in the message is written (1, 2)."""
    audit = _audit()
    call, valid, width, _ = audit.ENTRY_POINTS[name]
    x = np.array(valid, dtype=np.float64)
    if width is None or x.ndim != 2:
        pytest.skip("1-d input (times)")
    nd = np.stack([x, x])
    nd[1, 2, 0] = np.nan
    try:
        call(nd)
    except (ValueError, TypeError) as exc:
        assert_clean(exc)
        text = str(exc)
        if "index" in text:
            assert re.search(r"index \(1, 2\)|index 8\b", text), text


def test_slerp_nd_messages_name_a_and_b():
    for call, pattern in (
        (lambda: quatkit.slerp_nd([1.0, np.nan], [0, 1.0], 0.5), "`a`, `b` or `t`"),
        (lambda: quatkit.slerp_nd([2.0, 0], [0, 1.0], 0.5), "`a` and `b` must hold unit"),
        (lambda: quatkit.slerp_nd([[1.0, 0]], [[0, 1.0, 0]], 0.5), "`b` to have shape"),
    ):
        with pytest.raises(ValueError, match=pattern):
            call()


@pytest.mark.parametrize("scale", [-1e300, -1.0, -5e-324])
def test_from_matrix_left_handed_at_any_scale_names_the_matrix(scale):
    """The position search takes det's sign on scaled matrices (det of -1e300 I overflowed,
    a RuntimeWarning, an error under the test configuration)."""
    with pytest.raises(ValueError, match="determinant.*rotation matrix 1") as info:
        Rotation.from_matrix(np.stack([np.eye(3), scale * np.eye(3)]))
    assert_clean(info.value)


@pytest.mark.parametrize("x", [1e300, 1.7e308, 5e-324, 1e-310])
def test_keys_with_extreme_components(x):
    """Zero keys are found without a norm (which overflows at 1e300); extreme but nonzero
    keys are the rotations of their direction (half way to a half turn about z)."""
    keys = np.array([[0, 0, 0, 1.0], [0, 0, x, 0]])
    for s in (qi.PiecewiseSlerp([0, 1], keys), qi.GltfSampler([0, 1], keys, "LINEAR")):
        q = s(np.array([0.5])).as_quat()
        assert abs(abs(q[0] @ [0, 0, np.sin(np.pi / 4), np.cos(np.pi / 4)]) - 1) < 1e-15
    with pytest.raises(ValueError, match="zero norm quaternion in keyframe rotation 1"):
        qi.PiecewiseSlerp([0, 1], [[0, 0, 0, 1.0], [0, 0, 0, 0]])


def test_finite_values_beyond_float32_are_named_not_called_non_finite():
    """Finite float64 inputs used with float32 data: cast, 1e300 became inf and was reported
    as non-finite input (with a RuntimeWarning); now refused by value and position, or (for
    a tolerance) compared in float64."""
    r = Rotation.from_quat(Rotation.random(4, rng=0).as_quat().astype(np.float32))
    cases = {
        r"`weights` holds 1e\+300 at index 3": lambda: r.mean(weights=[1, 1, 1, 1e300]),
        r"`times` holds 1e\+300 at index 3": lambda: qi.CatmullRom([0, 1, 2, 1e300], r),
        r"`t` holds 1e\+300 at index \(0, 1\)": lambda: qi.CatmullRom([0, 1, 2, 3], r)(
            np.array([[0.0, 1e300]])
        ),
    }
    for pattern, call in cases.items():
        with pytest.raises(ValueError, match=pattern) as info:
            call()
        assert_clean(info.value)
    assert np.all(r.approx_equal(r[::-1], atol=1e300))
