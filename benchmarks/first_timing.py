"""First side-by-side timing of quatkit and scipy (the foundation issue's closing figures).

Median wall time of several runs for N = 1 and N = 1e6 float64 rotations:
``Rotation.from_quat(q).as_matrix()``, ``r1 * r2``, ``r.apply(v)`` and slerp (quatkit's
element-wise ``slerp`` against scipy's ``Slerp`` over two keys, the nearest scipy has).
The full peer harness (numpy-quaternion, quaternionic, float32, ratios to the copy limit)
is ``benchmarks/run.py`` (performance issue). Run: ``.venv/bin/python benchmarks/first_timing.py``.
"""

from __future__ import annotations

import platform
import timeit

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import Slerp as SSlerp

import quatkit
from quatkit import Rotation as QR


def median_time(fn, number: int, repeat: int = 7) -> float:
    return float(np.median(timeit.repeat(fn, number=number, repeat=repeat)) / number)


def cases(n: int):
    rng = np.random.default_rng(0)
    q1 = rng.normal(size=(n, 4)) if n > 1 else rng.normal(size=4)
    q2 = rng.normal(size=q1.shape)
    v = rng.normal(size=(n, 3)) if n > 1 else rng.normal(size=3)
    t = rng.uniform(size=n) if n > 1 else 0.3
    qa, qb = QR.from_quat(q1), QR.from_quat(q2)
    sa, sb = SR.from_quat(q1), SR.from_quat(q2)
    qa_arr, qb_arr = qa.as_quat(), qb.as_quat()
    key_q = QR.from_quat(np.stack([q1.reshape(-1, 4)[0], q2.reshape(-1, 4)[0]]))
    slerp_s = SSlerp([0, 1], SR.from_quat(key_q.as_quat()))
    return {
        "from_quat(q).as_matrix()": (
            lambda: QR.from_quat(q1).as_matrix(),
            lambda: SR.from_quat(q1).as_matrix(),
        ),
        "r1 * r2": (lambda: qa * qb, lambda: sa * sb),
        "r.apply(v)": (lambda: qa.apply(v), lambda: sa.apply(v)),
        "slerp (per-element t)": (
            lambda: quatkit.slerp(qa_arr, qb_arr, t),
            lambda: slerp_s(t),
        ),
    }


def main() -> None:
    print(
        f"# quatkit vs scipy, float64 ({platform.processor() or platform.machine()}, "
        f"numpy {np.__version__}, scipy {scipy.__version__}, quatkit {quatkit.__version__})\n"
    )
    print("| operation | N | quatkit | scipy | scipy / quatkit |")
    print("|---|---|---|---|---|")
    for n, number in ((1, 2000), (1_000_000, 3)):
        for name, (ours, theirs) in cases(n).items():
            a, b = median_time(ours, number), median_time(theirs, number)
            unit, scale = ("µs", 1e6) if n == 1 else ("ms", 1e3)
            ours, theirs = f"{a * scale:.2f} {unit}", f"{b * scale:.2f} {unit}"
            print(f"| {name} | {n:.0e} | {ours} | {theirs} | {b / a:.1f}× |")


if __name__ == "__main__":
    main()
