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
from quatkit.matrix import AffineInterpolator, interpolate_direct, polar

key = np.eye(4)
shear = np.array([[1.0, 0.8, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
turn = Rotation.from_euler("z", 150, degrees=True).as_matrix()
key[:3, :3] = turn @ shear @ np.diag([1.3, 0.8, 1.0])
keys = np.array([np.eye(4), key])

Q, S = polar(key[:3, :3])
print(
    "rotation part: turn of",
    np.round(np.degrees(Rotation.from_matrix(Q).magnitude()), 3),
    "deg; stretch part symmetric:",
    np.allclose(S, S.T),
)

t = np.linspace(0.0, 1.0, 201)
methods = {
    "direct (element-wise)": interpolate_direct([0, 1], keys, t),
    "decomposed (polar), stretch linear": AffineInterpolator([0, 1], keys)(t),
    "decomposed, stretch rotation slerped, scale log": AffineInterpolator(
        [0, 1], keys, stretch="decomposed", scale="log"
    )(t),
}

# %%
# The unit square along each method
# ---------------------------------

square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], dtype=float).T
frames = np.linspace(0, len(t) - 1, 9).round().astype(int)
colors = plt.cm.viridis(np.linspace(0, 1, len(frames)))
fig, axes = plt.subplots(
    len(methods), 1, figsize=(11, 7.5), layout="constrained"
)
for ax, (name, matrices) in zip(axes, methods.items()):
    for j, (i, color) in enumerate(zip(frames, colors)):
        corners = matrices[i, :2, :2] @ square + np.array([[3.2 * j], [0.0]])
        ax.fill(corners[0], corners[1], color=color, alpha=0.35)
        ax.plot(corners[0], corners[1], color=color, linewidth=1.2)
        ax.text(3.2 * j, -1.9, f"t={t[i]:.2f}", fontsize=8, ha="center")
    ax.set_title(name, fontsize=10, loc="left")
    ax.set(aspect="equal", xlim=(-2, 3.2 * len(frames) - 1), ylim=(-2.2, 1.8))
    ax.axis("off")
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
