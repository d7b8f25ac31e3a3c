"""quatkit.interpolate.RigidSpline: pass-through keys, continuity and twists checked by
finite differences of the curve itself (central differences of the poses: an independent
check of the analytic twist and its derivative), and the closed form of a constant screw."""

from __future__ import annotations

import numpy as np
import pytest

from quatkit import RigidTransform, Rotation
from quatkit.interpolate import CatmullRom, MinimumAccelerationSpline, RigidSpline


def _keys(n=7, seed=0):
    rng = np.random.default_rng(seed)
    times = np.cumsum(rng.uniform(0.5, 1.5, n))
    rv = np.cumsum(rng.normal(size=(n, 3)) * 0.6, axis=0)
    tr = np.cumsum(rng.normal(size=(n, 3)), axis=0)
    return times, RigidTransform.from_components(tr, Rotation.from_rotvec(rv))


def _fd_twist(s, t, h, frame):
    """The twist from central differences of the poses (log of the relative motion)."""
    a, b = s(t - h), s(t + h)
    if frame == "body":
        return (a.inv() * b).as_exp_coords() / (2 * h)
    return (b * a.inv()).as_exp_coords() / (2 * h)


METHODS = [
    ("sclerp", {}),
    ("decoupled", {}),
    ("decoupled", {"rotation": MinimumAccelerationSpline}),
    ("bspline", {}),
]


@pytest.mark.parametrize(("method", "kw"), METHODS)
def test_keys_pass_through(method, kw):
    times, keys = _keys()
    s = RigidSpline(times, keys, method=method, **kw)
    idx = [0, len(times) - 1] if method == "bspline" else range(len(times))
    for i in idx:
        np.testing.assert_allclose(s(times[i]).as_matrix(), keys[i].as_matrix(), atol=1e-12)


@pytest.mark.parametrize(("method", "kw"), METHODS)
@pytest.mark.parametrize("frame", ["body", "world"])
def test_velocity_and_acceleration_against_finite_differences(method, kw, frame):
    times, keys = _keys()
    s = RigidSpline(times, keys, method=method, **kw)
    # inside segments (away from knots, where sclerp's twist jumps)
    rng = np.random.default_rng(1)
    knots = np.unique(s.knots) if method == "bspline" else times
    k = rng.integers(0, len(knots) - 1, 20)
    t = knots[k] + rng.uniform(0.2, 0.8, 20) * (knots[k + 1] - knots[k])
    h = 1e-5
    np.testing.assert_allclose(s.velocity(t, frame), _fd_twist(s, t, h, frame), atol=2e-8)
    fd_acc = (s.velocity(t + h, frame) - s.velocity(t - h, frame)) / (2 * h)
    np.testing.assert_allclose(s.acceleration(t, frame), fd_acc, atol=2e-6)


@pytest.mark.parametrize(("method", "order"), [("bspline", 2), ("decoupled", 1), ("sclerp", 0)])
def test_continuity_at_knots(method, order):
    """C2 (bspline): pose, twist and its derivative continuous across the knots;
    decoupled (Catmull-Rom, C1): pose and twist; sclerp: the pose."""
    times, keys = _keys()
    s = RigidSpline(times, keys, method=method)
    knots = np.unique(s.knots)[1:-1] if method == "bspline" else times[1:-1]
    d = 1e-9
    lo, hi = s(knots - d), s(knots + d)
    np.testing.assert_allclose((lo.inv() * hi).as_exp_coords(), 0, atol=1e-7)
    if order >= 1:
        np.testing.assert_allclose(s.velocity(knots - d), s.velocity(knots + d), atol=1e-6)
    if order >= 2:
        np.testing.assert_allclose(s.acceleration(knots - d), s.acceleration(knots + d), atol=1e-6)
    if method == "sclerp":
        # the twist does jump (C0): the finite differences would see it
        jump = np.abs(s.velocity(knots - d) - s.velocity(knots + d)).max()
        assert jump > 1e-3


def test_sclerp_spline_constant_screw_closed_form():
    """Keys on one screw (1 rad/s about z through (1, 0, 0), 0.5 m/s along z): the curve is
    that screw, body twist constant (0, 0, 1, v) with v from the closed form, zero acceleration."""
    xi = np.array([0, 0, 1.0, 0, 0, 0.5])
    xi[3:] = np.cross([1.0, 0, 0], xi[:3]) + xi[3:]  # v = -ω × q + h·ω with q = (1, 0, 0)
    times = np.array([0.0, 0.7, 2.0, 2.5])
    keys = RigidTransform.from_exp_coords(times[:, None] * xi)
    s = RigidSpline(times, keys)
    t = np.linspace(0, 2.5, 11)
    np.testing.assert_allclose(
        s(t).as_matrix(), RigidTransform.from_exp_coords(t[:, None] * xi).as_matrix(), atol=1e-14
    )
    np.testing.assert_allclose(s.velocity(t), np.broadcast_to(xi, (11, 6)), atol=1e-14)
    np.testing.assert_allclose(s.acceleration(t), 0, atol=1e-15)
    # the point on the axis moves only along it
    np.testing.assert_allclose(
        s(t).apply([1.0, 0, 0]), np.c_[np.ones(11), np.zeros(11), 0.5 * t], atol=1e-14
    )


def test_decoupled_translation_is_a_natural_c2_cubic():
    from scipy.interpolate import CubicSpline

    times, keys = _keys(seed=3)
    s = RigidSpline(times, keys, method="decoupled", rotation=CatmullRom)
    t = np.linspace(times[0], times[-1], 57)
    ref = CubicSpline(times, keys.translation, bc_type="natural")
    np.testing.assert_allclose(s(t).translation, ref(t), atol=1e-12)
    np.testing.assert_allclose(
        s(t).rotation.as_quat(), CatmullRom(times, keys.rotation)(t).as_quat(), atol=1e-15
    )


def test_bad_input():
    times, keys = _keys()
    with pytest.raises(ValueError, match="`method`"):
        RigidSpline(times, keys, method="cubic")
    with pytest.raises(ValueError, match="strictly increasing; not at index 3"):
        bad = times.copy()
        bad[3] = bad[2]
        RigidSpline(bad, keys)
    with pytest.raises(ValueError, match="one length"):
        RigidSpline(times[:-1], keys)
    with pytest.raises(TypeError, match="RigidTransform"):
        RigidSpline(times, keys.rotation)
    s = RigidSpline(times, keys)
    with pytest.raises(ValueError, match="non-finite.*`t`"):
        s(np.nan)
    with pytest.raises(ValueError, match="`frame`"):
        s.velocity(1.0, frame="space")
    keep = times.copy()
    RigidSpline(times, keys, method="bspline")(times)
    np.testing.assert_array_equal(times, keep)


def _gentle_keys(n=8, seed=0):
    rng = np.random.default_rng(seed)
    times = np.cumsum(rng.uniform(0.6, 1.4, n))
    rv = np.cumsum(rng.normal(size=(n, 3)) * 0.2, axis=0)
    tr = np.cumsum(rng.normal(size=(n, 3)) * 0.3, axis=0)
    return times, RigidTransform.from_components(tr, Rotation.from_rotvec(rv))


@pytest.mark.parametrize("seed", [0, 1, 2, 3, 4])
def test_interpolating_bspline_passes_every_key_and_stays_c2(seed):
    times, keys = _gentle_keys(seed=seed)
    s = RigidSpline(times, keys, method="bspline", interpolating=True)
    assert s.interpolating
    np.testing.assert_allclose(s(times).as_matrix(), keys.as_matrix(), atol=1e-12)
    knots = np.unique(s.knots)[1:-1]
    d = 1e-9
    np.testing.assert_allclose(s.velocity(knots - d), s.velocity(knots + d), atol=1e-6)
    np.testing.assert_allclose(s.acceleration(knots - d), s.acceleration(knots + d), atol=1e-6)
    t = times[:-1] + 0.37 * np.diff(times)
    np.testing.assert_allclose(s.velocity(t), _fd_twist(s, t, 1e-5, "body"), atol=2e-8)


def test_interpolating_bspline_through_far_apart_uneven_keys():
    """1-2 rad and ~1.7 m between keys at uneven times (the first-order solver gave up)."""
    times, keys = _keys(seed=0)
    s = RigidSpline(times, keys, method="bspline", interpolating=True)
    np.testing.assert_allclose(s(times).as_matrix(), keys.as_matrix(), atol=1e-12)


def test_interpolating_bspline_that_cannot_converge_says_so():
    rng = np.random.default_rng(0)  # ~4 rad and ~5 m between keys: no curve through them
    times = np.cumsum(rng.uniform(0.5, 1.5, 8))
    rv = np.cumsum(rng.normal(size=(8, 3)) * 2.5, axis=0)
    tr = np.cumsum(rng.normal(size=(8, 3)) * 3, axis=0)
    keys = RigidTransform.from_components(tr, Rotation.from_rotvec(rv))
    with pytest.raises(ValueError, match="did not converge"):
        RigidSpline(times, keys, method="bspline", interpolating=True)


@pytest.mark.parametrize("n", [2, 3, 4, 6])
def test_bspline_knots_follow_the_key_times_and_few_keys_lower_the_degree(n):
    """Pure translations: the SE(3) B-spline is scipy's BSpline of the key translations on
    the clamped knots over the key times (degree min(3, n - 1), de Boor's averaged interior
    knots); its twist is that spline's derivative."""
    from scipy.interpolate import BSpline

    rng = np.random.default_rng(n)
    times = np.cumsum(rng.uniform(0.2, 2.0, n))
    tr = rng.normal(size=(n, 3))
    p = min(3, n - 1)
    inner = [times[j : j + p].mean() for j in range(1, n - p)]
    knots = np.r_[[times[0]] * (p + 1), inner, [times[-1]] * (p + 1)]
    s = RigidSpline(times, RigidTransform.from_translation(tr), method="bspline")
    np.testing.assert_allclose(s.knots, knots, rtol=1e-15)
    t = np.linspace(times[0], times[-1], 29)
    ref = BSpline(knots, tr, p)
    np.testing.assert_allclose(s(t).translation, ref(t), atol=1e-12)
    np.testing.assert_allclose(s.velocity(t, "world")[:, 3:], ref.derivative()(t), atol=1e-11)
    if p > 1:
        ddref = ref.derivative(2)(t)
        np.testing.assert_allclose(s.acceleration(t, "world")[:, 3:], ddref, atol=1e-10)
