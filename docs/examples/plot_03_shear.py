"""
Interpolating a shear: direct versus decomposed
===============================================

The lecture's matrix-animation example (Shoemake & Duff 1992): from the identity to a turn
of 150° about z after a shear and an anisotropic scale. Interpolating the matrix entries
directly (:func:`quatkit.matrix.interpolate_direct`) collapses the unit square half way;
:class:`quatkit.matrix.AffineInterpolator` splits each key by polar decomposition
``M = Q·S`` (:func:`quatkit.matrix.polar`), slerps the rotation and interpolates the
stretch, so the square turns while its shape moves smoothly from one key's to the other's.
"""

import matplotlib.pyplot as plt
import numpy as np

from quatkit import Rotation
from quatkit.demo import shear_keys
from quatkit.matrix import AffineInterpolator, interpolate_direct, polar

# the two 4x4 keys of quatkit demo: the identity, and R_z(150 deg) @ shear
# (x += 0.8 y) @ diag(1.3, 0.8, 1)
keys = shear_keys()
key = keys[1]

Q, S = polar(key[:3, :3])
print(
    "rotation part: turn of",
    np.round(np.degrees(Rotation.from_matrix(Q).magnitude()), 3),
    "deg; stretch part symmetric:",
    np.allclose(S, S.T),
)

t = np.linspace(0.0, 1.0, 201)
decomposed = {
    "decomposed (polar), stretch linear": AffineInterpolator([0, 1], keys),
    "decomposed, stretch rotation slerped, scale log": AffineInterpolator(
        [0, 1], keys, stretch="decomposed", scale="log"
    ),
}
methods = {"direct (element-wise)": interpolate_direct([0, 1], keys, t)}
methods.update({name: curve(t) for name, curve in decomposed.items()})

# %%
# The unit square along each method
# ---------------------------------
#
# The square carried by the interpolated matrices at nine times, drawn on top
# of each other (colour: time, from dark at t = 0 to yellow at t = 1).

square = np.array([[0, 1, 1, 0, 0], [0, 0, 1, 1, 0]], dtype=float)
frames = np.linspace(0, len(t) - 1, 9).round().astype(int)
fig, axes = plt.subplots(
    1,
    len(methods),
    figsize=(11, 3.6),
    layout="constrained",
    sharex=True,
    sharey=True,
)
for ax, (name, matrices) in zip(axes, methods.items()):
    for i in frames:
        x, y = matrices[i, :2, :2] @ square
        color = plt.cm.viridis(t[i])
        ax.fill(x, y, color=color, alpha=0.15)
        ax.plot(x, y, color=color, linewidth=1.5)
    ax.set_title(name, fontsize=10)
    ax.set(aspect="equal")
plt.show()

# %%
# Area and anisotropy of the square
# ---------------------------------
#
# The determinant of the 2×2 block (area scale) and the ratio of its singular values: the
# keys have areas 1 and 1.04 and anisotropies 1 and 2.17; direct interpolation dips far
# below both.

fig, (area_ax, aniso_ax) = plt.subplots(
    1, 2, figsize=(10, 3.8), layout="constrained"
)
for name, matrices in methods.items():
    block = matrices[:, :2, :2]
    singular = np.linalg.svd(block, compute_uv=False)
    area_ax.plot(t, np.linalg.det(block), label=name)
    aniso_ax.plot(t, singular[:, 0] / singular[:, 1], label=name)
    print(f"{name:48} min area {np.linalg.det(block).min():.3f}")
area_ax.set(xlabel="t", ylabel="area scale (det)")
aniso_ax.set(xlabel="t", ylabel="anisotropy (σ1 / σ2)")
area_ax.legend(fontsize=8)
plt.show()
