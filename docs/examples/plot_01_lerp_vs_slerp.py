"""
lerp, nlerp and slerp: angular speed
====================================

Two keyframes, the identity and a turn of 160° about the axis (1, 2, 2)/3, interpolated
three ways at 201 evenly spaced parameters ``t``. The angular speed between consecutive
samples shows the lecture's point: linear interpolation of the components (lerp, and nlerp,
which only normalizes lerp's result) speeds up in the middle, slerp moves at one constant
angular velocity. lerp also leaves the unit sphere.
"""

import matplotlib.pyplot as plt
import numpy as np

import quatkit
from quatkit import Rotation

axis = np.array([1.0, 2.0, 2.0]) / 3.0
q0 = Rotation.identity().as_quat()
q1 = Rotation.from_rotvec(np.deg2rad(160.0) * axis).as_quat()
t = np.linspace(0.0, 1.0, 201)

paths = {
    "lerp": quatkit.lerp(q0, q1, t),
    "nlerp": quatkit.nlerp(q0, q1, t),
    "slerp": quatkit.slerp(q0, q1, t),
}

# %%
# Angular speed: the angle between consecutive samples (read as the rotations they stand
# for, ``q/|q|``) over the step in ``t``.

mid = 0.5 * (t[1:] + t[:-1])
fig, (speed_ax, norm_ax) = plt.subplots(
    1, 2, figsize=(10, 4), layout="constrained"
)
for name, path in paths.items():
    rotations = Rotation.from_quat(path)
    speed = rotations[1:].angle_to(rotations[:-1]) / np.diff(t)
    speed_ax.plot(mid, speed, label=name, linewidth=2)
    norm_ax.plot(t, np.linalg.norm(path, axis=-1), label=name, linewidth=2)
    print(
        f"{name:5}  speed {speed.min():.4f} .. {speed.max():.4f} rad per unit t,"
        f"  max/min {speed.max() / speed.min():.3f}"
    )
speed_ax.set(
    xlabel="t", ylabel="angular speed (rad per unit t)", title="angular speed"
)
norm_ax.set(xlabel="t", ylabel="|q|", title="distance from the unit sphere")
speed_ax.legend()
norm_ax.legend()
plt.show()
