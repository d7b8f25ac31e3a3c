"""
The spline family on one set of keys
====================================

Seven keys with uneven durations (1, 3, 0.5, 1, 3, 0.5), interpolated by each curve of
:mod:`quatkit.interpolate` and by :class:`quatkit.RotationSpline`. The angular speed comes
from each curve's exact ``angular_velocity`` (automatic differentiation of the curve, no
finite differences): piecewise slerp jumps at every key (C0), Catmull-Rom, squad and
Kochanek-Bartels are C1, the B-spline, ``RotationSpline`` and the minimum-acceleration
spline are C2 — the last has the smallest integral of squared angular acceleration.
"""

import matplotlib.pyplot as plt
import numpy as np

import quatkit.interpolate as qi
from quatkit import Rotation, RotationSpline
from quatkit.demo import SPLINE_KEY_ROTVECS, SPLINE_KEY_TIMES

# the keys of quatkit demo: rotation vectors (rad) at uneven times
times = SPLINE_KEY_TIMES
keys = Rotation.from_rotvec(SPLINE_KEY_ROTVECS)
curves = {
    "slerp (piecewise)": qi.PiecewiseSlerp(times, keys),
    "Catmull-Rom": qi.CatmullRom(times, keys),
    "squad": qi.Squad(times, keys),
    "Kochanek-Bartels T=0.3": qi.KochanekBartels(times, keys, tension=0.3),
    "B-spline (interpolating)": qi.CumulativeBSpline(
        times, keys, interpolating=True
    ),
    "RotationSpline": RotationSpline(times, keys),
    "minimum acceleration": qi.MinimumAccelerationSpline(times, keys),
}
t = np.linspace(times[0], times[-1], 3001)

# %%
# Angular speed along each curve
# ------------------------------

fig, ax = plt.subplots(figsize=(10, 4.8), layout="constrained")
for k in times:
    ax.axvline(k, color="0.85", linewidth=0.8, zorder=0)
for name, curve in curves.items():
    ax.plot(
        t,
        np.linalg.norm(curve.angular_velocity(t), axis=-1),
        label=name,
        linewidth=1.6,
    )
ax.set(
    xlabel="time",
    ylabel="angular speed (rad per unit time)",
    xlim=(t[0], t[-1]),
)
ax.set_title(
    "Angular speed of each interpolation of the same keys (grey: key times)"
)
ax.legend(ncol=2, fontsize=9, frameon=False)
plt.show()

# %%
# Smoothness, measured
# --------------------
#
# The largest angular acceleration and its integrated square (what the
# minimum-acceleration spline minimizes over all C2 curves through the keys).

for name, curve in curves.items():
    alpha = np.linalg.norm(curve.angular_acceleration(t), axis=-1)
    integral = np.trapezoid(alpha**2, t)
    print(
        f"{name:24} max |alpha| {alpha.max():6.3f}   integral |alpha|^2 {integral:7.3f}"
    )

# %%
# The path on the sphere
# ----------------------
#
# Where the body's z axis points along each curve, seen from above (x, y of the rotated
# axis): the C2 curves take wider, rounder paths than the piecewise great circles.

fig, ax = plt.subplots(figsize=(6, 6), layout="constrained")
for name, curve in curves.items():
    z = curve(t).apply([0.0, 0.0, 1.0])
    ax.plot(z[:, 0], z[:, 1], label=name, linewidth=1.2)
zk = keys.apply([0.0, 0.0, 1.0])
ax.plot(zk[:, 0], zk[:, 1], "ko", label="keys")
ax.set(
    aspect="equal", xlabel="x", ylabel="y", title="body z axis, seen from +z"
)
ax.legend(fontsize=8, frameon=False)
plt.show()
