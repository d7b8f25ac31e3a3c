"""
Candy-wrapper skinning: linear versus dual-quaternion blending
==============================================================

A tube along x is bound to two bones: the left half follows bone 0 (held still), the right
half bone 1 (twisted 150° about the tube's axis), and the weights cross over in the middle.
Linear blend skinning averages the bones' matrices, which is not a rotation: the tube
collapses to a thin neck where the twist happens (the "candy wrapper"). Dual-quaternion
linear blending (:func:`quatkit.skin` with ``method="dlb"``, Kavan et al. 2008) blends
rigid transforms into a rigid transform, so each ring keeps its radius.
"""

import matplotlib.pyplot as plt
import numpy as np

from quatkit import RigidTransform, Rotation, skin

x = np.linspace(0.0, 4.0, 81)
phi = np.linspace(0.0, 2.0 * np.pi, 48, endpoint=False)
X, PHI = np.meshgrid(x, phi, indexing="ij")
rest = np.stack([X, np.cos(PHI), np.sin(PHI)], axis=-1).reshape(
    -1, 3
)  # radius 1

# bone 1's share rises smoothly from 0 to 1 between x = 1 and x = 3
s = np.clip((rest[:, 0] - 1.0) / 2.0, 0.0, 1.0)
w1 = s * s * (3.0 - 2.0 * s)
weights = np.stack([1.0 - w1, w1], axis=1)

bones = RigidTransform.from_rotation(
    Rotation.from_rotvec([[0.0, 0.0, 0.0], [np.radians(150), 0.0, 0.0]])
)
labels = {"linear": "linear blend skinning", "dlb": "dual-quaternion blending"}
posed = {m: skin(rest, bones, weights, method=m) for m in labels}

# %%
# Radius of the tube along its axis
# ---------------------------------

fig, ax = plt.subplots(figsize=(8, 3.6), layout="constrained")
for method, points in posed.items():
    radius = np.hypot(points[:, 1], points[:, 2]).reshape(X.shape).mean(axis=1)
    ax.plot(x, radius, label=labels[method], linewidth=2)
    print(f"{method:6}  smallest ring radius {radius.min():.3f} (rest: 1)")
ax.set(xlabel="x along the tube", ylabel="mean ring radius", ylim=(0, 1.15))
ax.legend(frameon=False)
plt.show()

# %%
# The skinned tube
# ----------------
#
# Rings of the skinned surface seen along y; colour follows the angle around the tube at
# rest, so the twist shows as a turning colour band.

fig, axes = plt.subplots(
    1, 2, figsize=(11, 3.4), layout="constrained", sharey=True
)
for ax, (method, points) in zip(axes, posed.items()):
    grid = points.reshape(*X.shape, 3)
    for j in range(0, len(phi), 3):
        color = plt.cm.twilight(j / len(phi))
        ax.plot(grid[:, j, 0], grid[:, j, 2], color=color, linewidth=1)
    ax.set(aspect="equal", xlabel="x", title=labels[method])
axes[0].set_ylabel("z")
plt.show()
