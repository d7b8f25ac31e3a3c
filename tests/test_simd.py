"""QUATKIT_SIMD: the level is reported, honoured, and every build stays within its bounds.

Each level runs in a fresh interpreter (the variable is read once per process). In each, the
lane kernels (slerp, rotation vectors, Euler angles, products, rotation of vectors, matrices,
piecewise slerp and the cubic curves) are compared with scipy on the same inputs; the cubic
curves, which scipy lacks, are checked to pass through their keys and to agree across levels.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import quatkit

ORDER = ["baseline", "avx2", "avx512"]
LEVELS = "import quatkit; print(quatkit.simd_level(), quatkit.simd_level(detected=True))"

SCRIPT = r"""
import json, sys
import numpy as np
from scipy.spatial.transform import Rotation as SR, Slerp as SSlerp
import quatkit
from quatkit import Rotation as QR, interpolate as qi

rng = np.random.default_rng(3)
n = 3000
q = rng.normal(size=(n, 4)); q /= np.linalg.norm(q, axis=1, keepdims=True)
p = rng.normal(size=(n, 4)); p /= np.linalg.norm(p, axis=1, keepdims=True)
p[np.sum(p * q, axis=1) < 0] *= -1
t = rng.uniform(0, 1, n)
v = rng.normal(size=(n, 3))
rv = rng.normal(size=(n, 3)) * rng.choice([1e-9, 0.3, 3.0], size=(n, 1))
err = {}
def worst(a, b):
    return float(np.max(np.abs(np.asarray(a, float) - np.asarray(b, float))))
def same_rot(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.minimum(np.abs(a - b), np.abs(a + b)).max(axis=-1)))

# element-wise slerp against scipy's Slerp of each pair (same shorter arc)
ref = np.stack([SSlerp([0, 1], SR.from_quat([q[i], p[i]]))(t[i]).as_quat() for i in range(200)])
err["slerp"] = same_rot(quatkit.slerp(q[:200], p[:200], t[:200]), ref)
err["from_rotvec"] = same_rot(QR.from_rotvec(rv).as_quat(), SR.from_rotvec(rv).as_quat())
err["as_euler"] = worst(QR.from_quat(q).as_euler("xyz"), SR.from_quat(q).as_euler("xyz"))
err["compose"] = same_rot(
    (QR.from_quat(q) * QR.from_quat(p)).as_quat(), (SR.from_quat(q) * SR.from_quat(p)).as_quat()
)
err["apply"] = worst(QR.from_quat(q).apply(v), SR.from_quat(q).apply(v))
err["as_matrix"] = worst(QR.from_quat(q).as_matrix(), SR.from_quat(q).as_matrix())

# curves on 200 random-walk keys, uneven times
k = 200
steps = rng.normal(size=(k, 3)) * 0.4
keys = SR.from_rotvec(steps[0])
keys = [keys]
for s in steps[1:]:
    keys.append(SR.from_rotvec(s) * keys[-1])
keys = SR.concatenate(keys)
times = np.cumsum(rng.uniform(0.2, 1.0, k))
te = rng.uniform(times[0], times[-1], 5000)
ours = qi.PiecewiseSlerp(times, QR.from_quat(keys.as_quat()))(te).as_quat()
err["piecewise_slerp"] = same_rot(ours, SSlerp(times, keys)(te).as_quat())
curves = {}
through = {}
for name in ["CatmullRom", "Squad", "KochanekBartels", "CumulativeBSpline"]:
    cls = getattr(qi, name)
    c = cls(times, QR.from_quat(keys.as_quat()))
    curves[name] = c(te).as_quat().tolist()
    curves[name + ".w"] = c.angular_velocity(te).tolist()
    if name != "CumulativeBSpline":
        through[name] = same_rot(c(times).as_quat(), keys.as_quat())
level, best = quatkit.simd_level(), quatkit.simd_level(detected=True)
out = {"level": level, "detected": best, "err": err, "through": through, "curves": curves}
print(json.dumps(out))
"""


def run_at(value: str | None, script: str = SCRIPT) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env.pop("QUATKIT_SIMD", None)
    if value is not None:
        env["QUATKIT_SIMD"] = value
    return subprocess.run(
        [sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=300
    )


def test_simd_level_is_a_known_level_not_above_the_cpu():
    level, best = quatkit.simd_level(), quatkit.simd_level(detected=True)
    assert level in ORDER and best in ORDER
    assert ORDER.index(level) <= ORDER.index(best)


@pytest.mark.parametrize("value", ["avx512", "AVX2", " baseline ", "auto", ""])
def test_the_variable_is_honoured(value):
    r = run_at(value, LEVELS)
    assert r.returncode == 0, r.stderr
    level, best = r.stdout.split()
    asked = value.strip().lower()
    want = best if asked in ("", "auto") else ORDER[min(ORDER.index(asked), ORDER.index(best))]
    assert level == want
    assert "warning" not in r.stderr


def test_an_invalid_value_warns_once_and_keeps_the_cpus_level():
    r = run_at("sse9", LEVELS)
    assert r.returncode == 0, r.stderr
    level, best = r.stdout.split()
    assert level == best
    warning = 'quatkit: warning: QUATKIT_SIMD="sse9" is not one of avx512, avx2, baseline'
    assert r.stderr.count(warning) == 1


@pytest.fixture(scope="module")
def levels():
    out = {}
    for value in ORDER:
        r = run_at(value)
        assert r.returncode == 0, r.stderr
        out[value] = json.loads(r.stdout)
    return out


# bounds in eps = 2.2e-16: quatkit's error (ACCURACY.md: slerp <= 1.5 eps, from_rotvec 1.7,
# as_euler 4.7 per component) plus scipy's own (its slerp up to 3.8 eps), for components of
# unit quaternions and matrices, radians for Euler angles, and vectors of norm up to ~4
EPS = float(np.finfo(np.float64).eps)
BOUNDS = {
    "slerp": 8 * EPS,
    "from_rotvec": 4 * EPS,
    "as_euler": 16 * EPS,
    "compose": 4 * EPS,
    "apply": 16 * EPS,
    "as_matrix": 6 * EPS,
    "piecewise_slerp": 8 * EPS,
}


@pytest.mark.parametrize("value", ORDER)
def test_every_level_agrees_with_scipy_within_the_bounds(levels, value):
    got = levels[value]
    assert got["level"] == ORDER[min(ORDER.index(value), ORDER.index(got["detected"]))]
    for name, bound in BOUNDS.items():
        assert got["err"][name] <= bound, (value, name, got["err"][name])
    for name, e in got["through"].items():
        assert e <= 4 * EPS, (value, name, e)


def test_the_curves_agree_across_levels(levels):
    base = levels["baseline"]["curves"]
    for value in ("avx2", "avx512"):
        for name, a in levels[value]["curves"].items():
            a, b = np.asarray(a), np.asarray(base[name])
            # quaternion components ~1; angular velocities up to a few rad/s
            tol = 4e-15 if not name.endswith(".w") else 4e-14 * max(1.0, float(np.max(np.abs(b))))
            assert np.max(np.abs(a - b)) <= tol, (value, name)
