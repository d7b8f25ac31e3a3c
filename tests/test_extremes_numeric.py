"""The numeric contract at the extremes (issue 13, section 3, the Rust-side items).

Each test reproduces one reported case and checks it against a reference from outside the
code under test: mpmath (120 bits, tests/references.py), closed forms, scipy, or the same
curve at another time unit (a curve is invariant to the unit of time; its angular rates
scale by 1/s). The contract is an error or a finite result, unit where promised.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import RotationSpline as SRS
from scipy.spatial.transform import Slerp as SSlerp

import quatkit
from quatkit import Rotation, RotationSpline, Slerp, lerp, nlerp, slerp, slerp_nd
from quatkit import interpolate as qi
from quatkit.matrix import AffineInterpolator, interpolate_direct

import references as ref

EPS = np.finfo(np.float64).eps


def unit_error(q, dtype=np.float64) -> float:
    """| |q| - 1 | in eps of dtype, the norm taken in mpmath."""
    n = mp.sqrt(sum(mp.mpf(float(c)) ** 2 for c in np.ravel(q)))
    return float(abs(n - 1)) / float(np.finfo(dtype).eps)


# -- normalization of subnormal and huge quaternions ----------------------------------------


@pytest.mark.parametrize(
    "q",
    [
        [5e-324] * 4,
        [1e308] * 4,
        [1e-320, 0, 0, 1e-320],
        [1.7e308, -1.7e308, 1e-300, 5e-324],
        [3e-310, 1e-315, -2e-312, 7e-320],
        [1e154, 1e154, 0, 0],
    ],
)
def test_from_quat_of_extreme_components_is_the_mpmath_normalization(q):
    got = Rotation.from_quat(q).as_quat()
    want = ref.normalize(ref.mpq(q))
    # correctly rounded to 1 ulp per component (scaling by a power of two is exact)
    for g, w in zip(got, want):
        assert abs(mp.mpf(float(g)) - w) <= EPS * max(abs(w), mp.mpf(2) ** -1022)
    assert unit_error(got) <= 2


def test_the_reported_normalizations():
    np.testing.assert_array_equal(Rotation.from_quat([5e-324] * 4).as_quat(), [0.5] * 4)
    np.testing.assert_array_equal(Rotation.from_quat([1e308] * 4).as_quat(), [0.5] * 4)
    h = float(mp.sqrt(2) / 2)
    np.testing.assert_array_equal(
        Rotation.from_quat([1e-320, 0, 0, 1e-320]).as_quat(), [h, 0, 0, h]
    )


def test_float32_extreme_components():
    for q in ([1e-45] * 4, [3e38] * 4, [1e-40, 0, 0, 1e-40]):
        got = Rotation.from_quat(np.float32(q)).as_quat()
        assert got.dtype == np.float32
        want = [float(c) for c in ref.normalize(ref.mpq(np.float32(q)))]
        np.testing.assert_allclose(got, want, rtol=2**-23, atol=0)


# -- matrices far from unit scale ---------------------------------------------------------


@pytest.mark.parametrize("scale", [1e200, 1e300, 1.7e308 / 3, 1e-200, 1e-300, 2.0**-1020])
def test_from_matrix_of_a_scaled_rotation_is_the_rotation(scale):
    m = SR.from_euler("zyx", [0.3, -1.2, 2.5]).as_matrix()
    got = Rotation.from_matrix(scale * m)
    want = SR.from_matrix(m)  # scipy: c*M has M's rotation
    assert (SR.from_quat(got.as_quat()).inv() * want).magnitude() < 4 * EPS


def test_from_matrix_of_scaled_batches():
    m = SR.random(5, rng=3).as_matrix()
    scales = np.array([1e200, 1, 1e-200, 3e-300, 1e300])[:, None, None]
    got = Rotation.from_matrix(scales * m)
    assert np.all((SR.from_quat(got.as_quat()).inv() * SR.from_matrix(m)).magnitude() < 4 * EPS)


# -- slerp, nlerp, lerp at huge t -----------------------------------------------------------


def _slerp_case(seed: int):
    rng = np.random.default_rng(seed)
    q0 = SR.random(rng=rng).as_quat()
    q1 = (SR.from_quat(q0) * SR.from_rotvec(rng.normal(size=3) * 0.4)).as_quat()
    return q0, q1


@pytest.mark.parametrize("t", [17.0, -40.0, 1e3, 1e6, 1e10, 1e13, -1e13])
def test_slerp_far_out_matches_mpmath(t):
    """The far form reduces t*theta modulo 2 pi exactly; what remains is the rounding of
    theta itself, |t| * theta * eps (the inputs are only known to that)."""
    worst = 0.0
    for seed in range(20):
        q0, q1 = _slerp_case(seed)
        got = slerp(q0, q1, t)
        want = ref.slerp(ref.mpq(q0), ref.mpq(q1), mp.mpf(t))
        theta = float(ref.angle_between(ref.mpq(q0), ref.mpq(q1))) / 2
        err = max(float(abs(mp.mpf(float(g)) - w)) for g, w in zip(got, want))
        worst = max(worst, err / (EPS * (4 + abs(t) * theta)))
        assert unit_error(got) <= 4
    assert worst <= 4, worst


@pytest.mark.parametrize("t", [1e14, 1e16, -1e16, 1e100, 1e300, 1.7e308, -1.7e308])
def test_slerp_at_huge_t_is_unit_and_on_the_great_circle(t):
    for seed in range(10):
        q0, q1 = _slerp_case(seed)
        for dtype in (np.float64, np.float32):
            # float32 t at most 1e38 (float32 cannot hold more)
            tt = t if dtype == np.float64 else float(np.clip(t, -1e38, 1e38))
            got = slerp(q0.astype(dtype), q1.astype(dtype), tt)
            assert np.all(np.isfinite(got)) and got.dtype == dtype
            assert unit_error(got, dtype) <= 4
            if dtype == np.float64:
                # on the circle through q0 and q1: no component outside their plane
                basis, _ = np.linalg.qr(np.stack([q0, q1]).T)
                assert np.linalg.norm(got - basis @ (basis.T @ got)) < 8 * EPS


def test_the_reported_slerp_cases():
    q0, q1 = _slerp_case(0)
    assert unit_error(slerp(q0, q1, 1e16)) <= 4  # was norm 0.27
    # a batch of t mixing near and far: the lane kernel and the far form agree on the join
    t = np.array([0.5, 15.9, 16.1, 1e16, -1e300, 0.25, 1e5, 2.0, 3.0])
    got = slerp(q0, q1, t)
    for g, ti in zip(got, t):
        assert unit_error(g) <= 4
        if abs(ti) < 1e6:
            want = ref.slerp(ref.mpq(q0), ref.mpq(q1), mp.mpf(ti))
            assert max(float(abs(mp.mpf(float(c)) - w)) for c, w in zip(g, want)) < 1e-10


def test_slerp_of_ends_equal_up_to_rounding_at_huge_t():
    """Ends a few ulp apart in norm, the same direction: slerp stays at that direction."""
    a = np.array([0.0, 0.0, 0.7071067811865476, 0.7071067811865476])
    b = np.array([0.0, 0.0, 0.7071067811865477, 0.7071067811865477])
    for t in (1e14, 1e16, 1e300):
        got = slerp(a, b, t)
        assert unit_error(got) <= 4
        assert float(ref.angle_between(ref.mpq(got), ref.mpq(a))) < 4 * EPS


def test_nlerp_at_huge_t_is_the_direction_of_the_lerp():
    q0, q1 = _slerp_case(1)
    for t in (1e200, -1e200, 1e300, 1.7e308):
        got = nlerp(q0, q1, t)
        a, b = ref.mpq(q0), ref.mpq(q1)
        want = ref.normalize([x + mp.mpf(t) * (y - x) for x, y in zip(a, b)])
        assert max(float(abs(mp.mpf(float(g)) - w)) for g, w in zip(got, want)) < 4 * EPS
    c = np.array([0.0, 0.0, 0.7071067811865474, 0.7071067811865478])
    d = np.array([0.0, 0.0, 0.7071067811865472, 0.7071067811865477])
    got = nlerp(c, d, 1e16)  # was "leaves the floating-point range"
    want = ref.normalize([x + mp.mpf(1e16) * (y - x) for x, y in zip(ref.mpq(c), ref.mpq(d))])
    assert max(float(abs(mp.mpf(float(g)) - w)) for g, w in zip(got, want)) < 1e-6


def test_lerp_at_huge_t():
    np.testing.assert_array_equal(lerp([0, 0, 0, 10.0], [0, 0, 0, 10.0], -1e308), [0, 0, 0, 10.0])
    # beyond the float range: an error, never inf or NaN
    with pytest.raises(ValueError, match="floating-point range"):
        lerp([0, 0, 0, -1e308], [0, 0, 0, 1e308], 10.0)


def test_slerp_nd_and_bezier_at_huge_t():
    a, b = np.array([1.0, 0, 0, 0, 0]), np.array([0, 0.6, 0.8, 0, 0])
    for t in (1.7e308, -1.7e308, 1e300, 1e16):
        got = slerp_nd(a, b, t)
        assert np.all(np.isfinite(got)) and unit_error(got) <= 4
    got = slerp_nd(a, b, 1e6)
    want = [
        mp.cos(mp.mpf(1e6) * mp.pi / 2) * x + mp.sin(mp.mpf(1e6) * mp.pi / 2) * y
        for x, y in zip(a, b)
    ]
    assert max(float(abs(mp.mpf(float(g)) - w)) for g, w in zip(got, want)) < 4 * EPS * 1e6
    keys = Rotation.from_rotvec([[0, 0, 0], [0, 0.3, 0], [0.2, 0.3, 0.1], [0.5, 0, 0]])
    for t in (1.7e308, -1.7e308, 1e20):
        q = quatkit.interpolate.bezier(keys, [t]).as_quat()
        assert np.all(np.isfinite(q)) and unit_error(q) <= 16


# -- time units ---------------------------------------------------------------------------


def _c2_keys():
    rng = np.random.default_rng(11)
    times = np.cumsum(rng.uniform(0.3, 1.7, size=12))
    keys = SR.from_rotvec(rng.normal(size=(12, 3)) * 0.8)
    te = np.linspace(times[0], times[-1], 301)
    return times, keys, te


@pytest.mark.parametrize("scale", [2.0**-40, 1e-200, 1e-100, 1e12, 1e20, 1e150, 1e300 / 30])
def test_rotation_spline_is_invariant_to_the_time_unit(scale):
    times, keys, te = _c2_keys()
    base = RotationSpline(times, Rotation.from_quat(keys.as_quat()))
    scaled = RotationSpline(times * scale, Rotation.from_quat(keys.as_quat()))
    d = (
        base(te).inv() * scaled(np.clip(te * scale, times[0] * scale, times[-1] * scale))
    ).magnitude()
    assert d.max() < 1e-14, d.max()  # was 3.5e-3 rad at 1e20, "Singular C2 system" at 1e150
    rate = scaled(te[1:-1] * scale, 1) * scale
    np.testing.assert_allclose(rate, base(te[1:-1], 1), rtol=1e-12, atol=1e-12)
    # and the curve is scipy's (at scale 1, scipy's iteration converges here)
    s = SRS(times, keys)
    assert (SR.from_quat(base(te).as_quat()).inv() * s(te)).magnitude().max() < 1e-9


@given(
    st.integers(-830, 830).map(lambda e: 2.0**e),
    st.integers(0, 2**32 - 1),
    st.sampled_from(["RotationSpline", "MinimumAccelerationSpline"]),
)
def test_c2_curves_at_any_time_unit(scale, seed, cls):
    """Property: huge and tiny time units (2^-830..2^830) leave the C2 curves unchanged.
    Powers of two keep the scaled times exact, so the curves agree to rounding (decimal
    scales perturb the times by an ulp, which short segments between far keys amplify to
    ~1e-13 rad: the conditioning of the curve, not an error of the method)."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 9))
    times = np.cumsum(rng.uniform(0.05, 2.0, size=n))
    q = SR.from_rotvec(rng.normal(size=(n, 3)) * rng.uniform(0.1, 1.0)).as_quat()
    te = np.linspace(times[0], times[-1], 41)
    if cls == "RotationSpline":
        a, b = (
            RotationSpline(times, Rotation.from_quat(q)),
            RotationSpline(times * scale, Rotation.from_quat(q)),
        )
    else:
        a, b = (
            qi.MinimumAccelerationSpline(times, q),
            qi.MinimumAccelerationSpline(times * scale, q),
        )
    te_s = np.clip(te * scale, times[0] * scale, times[-1] * scale)
    assert (a(te).inv() * b(te_s)).magnitude().max() < 4 * EPS


@pytest.mark.parametrize("scale", [1e-200, 1e20, 1e150])
def test_minimum_acceleration_spline_is_invariant_to_the_time_unit(scale):
    times, keys, te = _c2_keys()
    q = keys.as_quat()
    base = qi.MinimumAccelerationSpline(times, q)
    scaled = qi.MinimumAccelerationSpline(times * scale, q)
    te_s = np.clip(te * scale, times[0] * scale, times[-1] * scale)
    assert (base(te).inv() * scaled(te_s)).magnitude().max() < 1e-14


def test_rotation_spline_on_uneven_random_walk_keys_is_c2():
    """The slow-Newton case of the issue (1e3 keys here): random-walk keys 0.5 rad apart at
    exponentially distributed spacings. The build converges, and the angular acceleration
    is continuous at the keys (the definition of the spline), to rounding of its size."""
    rng = np.random.default_rng(3)
    n = 1000
    steps = rng.normal(size=(n, 3))
    steps *= 0.5 / np.linalg.norm(steps, axis=1, keepdims=True)
    keys = [SR.identity()]
    for s in steps[1:]:
        keys.append(keys[-1] * SR.from_rotvec(s))
    q = SR.concatenate(keys).as_quat()
    times = np.cumsum(rng.exponential(1.0, n) + 1e-3)
    spline = RotationSpline(times, Rotation.from_quat(q))
    assert (spline(times).inv() * Rotation.from_quat(q)).magnitude().max() < 1e-12
    k = times[1:-1]
    h = 1e-7 * np.minimum(np.diff(times)[:-1], np.diff(times)[1:])
    left, right = spline(k - h, 2), spline(k + h, 2)
    size = np.maximum(np.linalg.norm(left, axis=1), 1)
    # a jump would be O(size); the slope over 2h is bounded by the jerk (checked loosely)
    assert np.all(np.linalg.norm(left - right, axis=1) / size < 1e-4)


# -- float64 times with float32 keys ------------------------------------------------------


def test_slerp_and_rotation_spline_keep_float64_times_for_float32_keys():
    q32 = SR.random(4, rng=5).as_quat().astype(np.float32)
    times = 1.7e9 + np.arange(4.0)  # equal once cast to float32
    te = 1.7e9 + np.array([0.25, 1.5, 2.75])
    r32 = Rotation.from_quat(q32)
    s = Slerp(times, r32)
    ref_s = SSlerp(times, SR.from_quat(q32))
    out = s(te)
    assert out.as_quat().dtype == np.float32
    assert (SR.from_quat(out.as_quat()).inv() * ref_s(te)).magnitude().max() < 1e-6
    assert s(float(te[0])).as_quat().dtype == np.float32
    rs = RotationSpline(times, r32)
    out = rs(te)
    assert out.as_quat().dtype == np.float32
    assert (
        SR.from_quat(out.as_quat()).inv() * SRS(times, SR.from_quat(q32))(te)
    ).magnitude().max() < 1e-6
    assert rs(te, 1).dtype == np.float32
    # times float32 can hold exactly: unchanged, a float32 curve
    assert Slerp([0, 1, 2, 3], r32).dtype == np.float32


def test_affine_interpolator_keeps_float64_times_for_float32_keys():
    rng = np.random.default_rng(2)
    m = np.zeros((3, 4, 4))
    m[:, :3, :3] = SR.random(3, rng=rng).as_matrix() * rng.uniform(0.5, 2, size=(3, 1, 3))
    m[:, :3, 3] = rng.normal(size=(3, 3))
    m[:, 3, 3] = 1
    times = 1.7e9 + np.arange(3.0)
    a32 = AffineInterpolator(times, m.astype(np.float32))
    a64 = AffineInterpolator(times, m.astype(np.float32).astype(np.float64))
    te = 1.7e9 + np.array([0.3, 1.6])
    out = a32(te)
    assert out.dtype == np.float32
    np.testing.assert_allclose(out, a64(te), atol=1e-5)


# -- allocation failure ----------------------------------------------------------------------


@pytest.mark.skipif(sys.platform != "linux", reason="address-space limit via setrlimit")
def test_allocation_failure_is_a_memory_error():
    """Under an address-space limit the kernel-allocated outputs raise MemoryError (was
    pyo3_runtime.PanicException: PyObject pointer is null, which `except Exception`
    misses)."""
    code = textwrap.dedent(
        """
        import resource, numpy as np, quatkit
        r = quatkit.Rotation.from_quat(np.tile([0, 0, 0, 1.0], (2_000_000, 1)))
        v = np.ones((2_000_000, 3))
        q3 = np.tile(r.as_quat(), (3, 1))
        vm = int(next(l for l in open("/proc/self/status") if l.startswith("VmSize")).split()[1])
        limit = (vm + 40_000) * 1024  # 40 MB more: the inputs fit, no 9 x 2e6 output does
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        results = []
        for name, f in [("as_matrix", r.as_matrix), ("apply", lambda: r.apply(v)),
                        ("as_rotvec", r.as_rotvec), ("inv", lambda: r.inv().as_quat()),
                        ("from_quat", lambda: quatkit.Rotation.from_quat(q3))]:
            try:
                f()
                results.append(name + ":ok")
            except MemoryError:
                results.append(name + ":MemoryError")
        print(" ".join(results))
        """
    )
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "PanicException" not in p.stderr
    out = p.stdout.split()
    assert "as_matrix:MemoryError" in out, p.stdout
    assert all(o.endswith((":ok", ":MemoryError")) for o in out)


# -- align_vectors and interpolate_direct ---------------------------------------------------


@pytest.mark.parametrize("scale", [1e154, 1e200, 1e300, 1e-200])
def test_align_vectors_of_huge_vectors(scale):
    rng = np.random.default_rng(4)
    b = rng.normal(size=(6, 3))
    a = SR.random(rng=rng).apply(b) + 1e-3 * rng.normal(size=(6, 3))
    r1, rssd1 = Rotation.align_vectors(a, b)
    r2, rssd2 = Rotation.align_vectors(a * scale, b * scale)
    assert np.isfinite(rssd2)
    assert rssd2 == pytest.approx(rssd1 * scale, rel=1e-12)  # was inf from 1e154 on
    assert (r1.inv() * r2).magnitude() < 4 * EPS


def test_interpolate_direct_rejects_non_finite_times():
    m = [np.eye(3), 2 * np.eye(3)]
    for times in ([0, np.nan], [np.nan, 1], [0, np.inf]):
        with pytest.raises(ValueError, match="non-finite values in `times`"):
            interpolate_direct(times, m, 0.5)
    with pytest.raises(ValueError, match="non-finite values in `t`. First at index \\(1,\\)"):
        interpolate_direct([0, 1], m, [0.5, np.nan])
    with pytest.raises(ValueError, match="non-finite values in `matrices`"):
        interpolate_direct([0, 1], [np.eye(3), np.full((3, 3), np.nan)], 0.5)
