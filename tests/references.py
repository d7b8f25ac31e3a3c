"""High-precision references computed with mpmath (120 bits), independent of quatkit.

Inputs are the exact binary values of float arrays; results are returned as mpf lists so
tests can measure errors in ulps of the float dtype.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np

mp.mp.prec = 120


def mpq(q) -> list:
    """An array of 4 floats as exact mpf values."""
    return [mp.mpf(float(c)) for c in q]


def normalize(q: list) -> list:
    n = mp.sqrt(sum(c * c for c in q))
    return [c / n for c in q]


def qmul(p: list, q: list) -> list:
    """Hamilton product, scalar last."""
    px, py, pz, pw = p
    qx, qy, qz, qw = q
    return [
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy + py * qw + pz * qx - px * qz,
        pw * qz + pz * qw + px * qy - py * qx,
        pw * qw - px * qx - py * qy - pz * qz,
    ]


def conj(q: list) -> list:
    return [-q[0], -q[1], -q[2], q[3]]


def rotation_angle(q: list) -> mp.mpf:
    """Rotation angle in [0, pi] of a (not necessarily unit) quaternion."""
    v = mp.sqrt(q[0] ** 2 + q[1] ** 2 + q[2] ** 2)
    return 2 * mp.atan2(v, abs(q[3]))


def angle_between(a: list, b: list) -> mp.mpf:
    """Angle of the rotation between two quaternions (normalized first)."""
    return rotation_angle(qmul(conj(normalize(a)), normalize(b)))


def matrix(q: list) -> list:
    """Rotation matrix (rows) of q/|q|."""
    x, y, z, w = normalize(q)
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]


def slerp(q0: list, q1: list, t: mp.mpf) -> list:
    """Shortest-arc slerp of the normalized inputs, the lecture's sine formula."""
    a, b = normalize(q0), normalize(q1)
    d = sum(x * y for x, y in zip(a, b))
    if d < 0:
        b, d = [-c for c in b], -d
    theta = mp.acos(min(d, mp.mpf(1)))
    if theta == 0:
        return a
    s = mp.sin(theta)
    return [(x * mp.sin((1 - t) * theta) + y * mp.sin(t * theta)) / s for x, y in zip(a, b)]


def rotvec(q: list) -> list:
    """Rotation vector of the mpf quaternion ``q`` as given, normalized first (angle
    2·atan2(|v|, w): the caller picks the sign of ``q``, w >= 0 for angles up to pi)."""
    x, y, z, w = normalize(q)
    v = mp.sqrt(x * x + y * y + z * z)
    if v == 0:
        return [mp.mpf(0)] * 3
    k = 2 * mp.atan2(v, w) / v
    return [x * k, y * k, z * k]


def from_rotvec(r) -> list:
    """Unit quaternion of a rotation vector given as floats."""
    r = [mp.mpf(float(c)) for c in r]
    a = mp.sqrt(sum(c * c for c in r))
    if a == 0:
        return [mp.mpf(0)] * 3 + [mp.mpf(1)]
    s = mp.sin(a / 2) / a
    return [c * s for c in r] + [mp.cos(a / 2)]


def qlog(q: list) -> list:
    v = mp.sqrt(q[0] ** 2 + q[1] ** 2 + q[2] ** 2)
    n = mp.sqrt(v * v + q[3] ** 2)
    if v == 0:
        return [mp.mpf(0), mp.mpf(0), mp.mpf(0), mp.log(n)]
    k = mp.atan2(v, q[3]) / v
    return [q[0] * k, q[1] * k, q[2] * k, mp.log(n)]


def qexp(q: list) -> list:
    v = mp.sqrt(q[0] ** 2 + q[1] ** 2 + q[2] ** 2)
    e = mp.exp(q[3])
    k = e * mp.sin(v) / v if v != 0 else e
    return [q[0] * k, q[1] * k, q[2] * k, e * mp.cos(v)]


def euler_from_matrix_xyz_extrinsic(m: list) -> list:
    """Extrinsic x-y-z angles (R = Rz(c) Ry(b) Rx(a)) by the textbook closed form."""
    a = mp.atan2(m[2][1], m[2][2])
    b = mp.asin(-m[2][0])
    c = mp.atan2(m[1][0], m[0][0])
    return [a, b, c]


def elementary(axis: int, angle: mp.mpf) -> list:
    q = [mp.mpf(0)] * 4
    q[axis] = mp.sin(angle / 2)
    q[3] = mp.cos(angle / 2)
    return q


def from_euler(seq: str, angles) -> list:
    """Quaternion of Euler angles: intrinsic q0*q1*q2, extrinsic q2*q1*q0."""
    qs = [elementary("xyz".index(c.lower()), mp.mpf(float(a))) for c, a in zip(seq, angles)]
    if seq.islower():
        qs = qs[::-1]
    out = qs[0]
    for q in qs[1:]:
        out = qmul(out, q)
    return out


def ulps(value: float, reference, dtype=np.float64) -> float:
    """|value - reference| in units of the dtype's spacing at the reference."""
    ref = float(reference)
    spacing = float(np.spacing(dtype(abs(ref)))) if ref != 0 else float(np.finfo(dtype).tiny)
    return float(abs(mp.mpf(float(value)) - reference) / spacing)
