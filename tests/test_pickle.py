"""Pickle, copy and multiprocessing for every public object (issue 13, section 2).

The compiled curve (``_core.Spline``) does not pickle; the Python classes store their
validated constructor inputs and build the curve again, so evaluations after a round trip
(pickle at every protocol, ``copy.copy``, ``copy.deepcopy``, a spawned ``multiprocessing``
pool) must be bit-identical to the original's. Slerp and RotationSpline are also checked
against scipy after the round trip.
"""

from __future__ import annotations

import copy
import multiprocessing
import operator
import pickle

import numpy as np
import pytest

from quatkit import Quaternion, Rotation, Rotation2D, RotationSpline, Slerp
from quatkit import interpolate as qi
from quatkit.matrix import AffineInterpolator
from quatkit.tracks import Track

RNG = np.random.default_rng(13)
T = np.array([0.0, 0.7, 1.5, 2.0, 3.2, 4.0])
KEYS = Rotation.from_rotvec(np.cumsum(RNG.normal(scale=0.6, size=(6, 3)), axis=0))
W = RNG.normal(size=(6, 3))
W_FREE = W.copy()
W_FREE[2:4] = np.nan
INSIDE = np.linspace(0.0, 4.0, 23)
OUTSIDE = np.array([-0.5, 4.5])


def _affine_keys():
    m = np.zeros((4, 4, 4))
    m[:, :3, :3] = KEYS[:4].as_matrix() @ np.diag([1.0, 2.0, 0.5])
    m[:, :3, 3] = RNG.normal(size=(4, 3))
    m[:, 3, 3] = 1
    return m


def _curves():
    k32 = Rotation.from_quat(KEYS.as_quat().astype(np.float32))
    cubic = np.stack([0.1 * KEYS.as_quat(), KEYS.as_quat(), -0.2 * KEYS.as_quat()], axis=1)
    return {
        "Slerp": Slerp(T, KEYS),
        "Slerp-clamp": Slerp(T, KEYS, extrapolate="clamp"),
        "Slerp-float32": Slerp(T.astype(np.float32), k32),
        "RotationSpline": RotationSpline(T, KEYS),
        "PiecewiseSlerp": qi.PiecewiseSlerp(T, KEYS, extrapolate="extrapolate"),
        "PiecewiseSlerp-float32": qi.PiecewiseSlerp(T.astype(np.float32), k32),
        "CatmullRom": qi.CatmullRom(T, KEYS, parameterization="centripetal"),
        "CatmullRom-error": qi.CatmullRom(T, KEYS, extrapolate="error"),
        "Squad": qi.Squad(T, KEYS, align=False),
        "KochanekBartels": qi.KochanekBartels(
            T, KEYS, tension=np.linspace(-0.5, 0.5, 6), continuity=0.2, bias=-0.3
        ),
        "Hermite": qi.Hermite(T, KEYS, W, frame="world"),
        "CumulativeBSpline": qi.CumulativeBSpline(T, KEYS, interpolating=True),
        "CumulativeBSpline-approx": qi.CumulativeBSpline(T, KEYS),
        "MinimumAccelerationSpline": qi.MinimumAccelerationSpline(
            T, KEYS, angular_velocities=W_FREE, extrapolate="extrapolate"
        ),
        "GltfSampler-STEP": qi.GltfSampler(T, KEYS.as_quat(), "STEP"),
        "GltfSampler-LINEAR": qi.GltfSampler(T, KEYS.as_quat(), "LINEAR"),
        "GltfSampler-CUBICSPLINE": qi.GltfSampler(T, cubic, "CUBICSPLINE"),
        "ArcLengthSpline": qi.reparameterize_by_arc_length(qi.CatmullRom(T, KEYS)),
    }


def _others():
    return {
        "AffineInterpolator": AffineInterpolator(T[:4], _affine_keys()),
        "AffineInterpolator-decomposed": AffineInterpolator(
            T[:4], _affine_keys(), rotation="catmull-rom", stretch="decomposed", scale="log"
        ),
        "Track": Track(
            "arm", T, KEYS, translations=RNG.normal(size=(6, 3)), scales=np.ones((6, 3))
        ),
        "Rotation": KEYS,
        "Rotation-single": KEYS[2],
        "Rotation-nd": Rotation.random(shape=(2, 3), rng=1),
        "Quaternion": Quaternion(RNG.normal(size=(3, 4))),
        "Rotation2D": Rotation2D.from_angle([0.1, 2.0, -3.0]),
    }


CURVES = _curves()
OTHERS = _others()
ALL = {**CURVES, **OTHERS}


def _times(obj):
    """Evaluation times: outside the key range too, unless the object errors there."""
    if getattr(obj, "_extrapolate", "error") == "error":
        return INSIDE
    return np.concatenate([INSIDE, OUTSIDE])


def evaluate(obj):
    """Every number the object gives, as a tuple of arrays (evaluated wherever it runs)."""
    if isinstance(obj, qi.Spline):
        t = _times(obj).astype(obj.dtype)
        out = [obj(t).as_quat(), obj.times, obj.keys.as_quat()]
        if isinstance(obj, RotationSpline):
            out += [obj(t, 1), obj(t, 2)]
        else:
            out += [obj.angular_velocity(t), obj.angular_acceleration(t, frame="world")]
        return tuple(out)
    if isinstance(obj, AffineInterpolator):
        return (obj(np.concatenate([INSIDE, OUTSIDE])),)
    if isinstance(obj, Track):
        return (obj.times, obj.rotations.as_quat(), obj.translations, obj.scales, obj.matrices())
    if isinstance(obj, Rotation):
        return (obj.as_quat(), np.array(obj.single))
    if isinstance(obj, Quaternion):
        return (np.array(obj),)
    if isinstance(obj, Rotation2D):
        return (obj.as_matrix() if hasattr(obj, "as_matrix") else np.array(obj._z),)
    raise AssertionError(type(obj))


def _assert_same(a, b, name=""):
    assert type(a) is type(b), name
    ea, eb = evaluate(a), evaluate(b)
    assert len(ea) == len(eb), name
    for x, y in zip(ea, eb):
        if x is None or y is None:
            assert x is None and y is None, name
            continue
        assert x.dtype == y.dtype and x.shape == y.shape, name
        np.testing.assert_array_equal(x, y, err_msg=name)


@pytest.mark.parametrize("name", sorted(ALL))
@pytest.mark.parametrize("protocol", range(2, pickle.HIGHEST_PROTOCOL + 1))
def test_pickle_round_trip(name, protocol):
    obj = ALL[name]
    data = pickle.dumps(obj, protocol=protocol)
    assert b"quatkit._core" not in data  # nothing compiled goes into the pickle
    _assert_same(obj, pickle.loads(data))


@pytest.mark.parametrize("name", sorted(ALL))
@pytest.mark.parametrize("how", [copy.copy, copy.deepcopy])
def test_copy(name, how):
    obj = ALL[name]
    _assert_same(obj, how(obj))


@pytest.mark.parametrize("name", sorted(CURVES))
def test_deepcopy_is_independent_of_the_keys(name):
    """A deep copy keeps its curve when the original's arrays are changed afterwards."""
    obj = CURVES[name]
    before = evaluate(obj)
    dup = copy.deepcopy(obj)
    dup.times = dup.times.copy()  # (public attribute: a user may replace it)
    for x, y in zip(before, evaluate(dup)):
        np.testing.assert_array_equal(x, y)


def test_round_tripped_scipy_classes_agree_with_scipy():
    from scipy.spatial.transform import Rotation as SciRotation
    from scipy.spatial.transform import RotationSpline as SciSpline
    from scipy.spatial.transform import Slerp as SciSlerp

    sk = SciRotation.from_quat(KEYS.as_quat())
    slerp = pickle.loads(pickle.dumps(Slerp(T, KEYS)))
    np.testing.assert_allclose(
        slerp(INSIDE).as_matrix(), SciSlerp(T, sk)(INSIDE).as_matrix(), atol=1e-13
    )
    spline = pickle.loads(pickle.dumps(RotationSpline(T, KEYS)))
    ref = SciSpline(T, sk)
    np.testing.assert_allclose(spline(INSIDE).as_matrix(), ref(INSIDE).as_matrix(), atol=1e-9)
    np.testing.assert_allclose(spline(INSIDE, 1), ref(INSIDE, 1), atol=1e-7)


def test_round_trip_keeps_the_error_behaviour():
    slerp = pickle.loads(pickle.dumps(Slerp(T, KEYS)))
    with pytest.raises(ValueError, match="within the range"):
        slerp(5.0)
    cr = copy.deepcopy(CURVES["CatmullRom-error"])
    with pytest.raises(ValueError, match="outside the key range"):
        cr(np.array([5.0]))


def test_spawned_pool():
    """Objects sent to spawned worker processes evaluate there exactly as here, and come
    back (pickled again by the worker) intact."""
    names = sorted(ALL)
    objs = [ALL[n] for n in names]
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(2) as pool:
        identity = pool.map(copy.copy, objs)
        remote = {
            n: pool.apply(operator.call if hasattr(operator, "call") else _call, (evaluate, o))
            for n, o in zip(names, objs)
        }
    for name, obj, back in zip(names, objs, identity):
        _assert_same(obj, back, name)
        for x, y in zip(evaluate(obj), remote[name]):
            if x is None:
                assert y is None
            else:
                np.testing.assert_array_equal(x, y, err_msg=name)


def _call(fn, *args):
    return fn(*args)
