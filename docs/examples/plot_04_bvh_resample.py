"""
A motion-capture clip resampled
===============================

A real BVH file from the test data: CMU motion-capture subject 01, trial 01 (2752 frames
at 120 frames per second, 31 joints; courtesy of the CMU Graphics Lab, as packaged by
Debian's ``assimp-testmodels``). :func:`quatkit.io.bvh.loads` reads it strictly,
:meth:`quatkit.io.bvh.Clip.resample` brings every joint to 24 frames per second with
slerp and with Catmull-Rom, and :class:`quatkit.skeleton.Skeleton` computes where the
joints are (forward kinematics) to draw the figure.
"""

import lzma
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from quatkit.io import bvh
from quatkit.skeleton import Skeleton
from quatkit.tracks import evaluate

# sphinx-gallery runs each example in its own folder, without __file__
here = (
    Path(globals().get("__file__", "plot_04_bvh_resample.py")).resolve().parent
)
source = here.parents[1] / "tests" / "data" / "bvh" / "cmu_01_01.bvh.xz"
clip = bvh.loads(
    lzma.decompress(source.read_bytes()).decode("ascii"), source=source.name
)
print(
    f"{clip.frame_count} frames, {1 / clip.frame_time:.0f} fps, {clip.duration:.2f} s, "
    f"{len(clip.joints)} joints"
)

resampled = {
    method: clip.resample(24, method=method)
    for method in ("slerp", "catmull-rom")
}
for method, out in resampled.items():
    print(
        f"{method:12} {out.frame_count} frames at {1 / out.frame_time:.0f} fps"
    )

# %%
# One joint over time
# -------------------
#
# The left forearm's rotation relative to the upper arm (the elbow), as its rotation angle,
# over two seconds: the 24 fps curves follow the 120 fps original; slerp has a corner at
# every frame, Catmull-Rom turns smoothly through them.

joint = [track.name for track in clip.tracks()].index("LeftForeArm")
window = (4.0, 6.0)
fig, ax = plt.subplots(figsize=(10, 4), layout="constrained")
original = clip.tracks()[joint]
keep = (original.times >= window[0]) & (original.times <= window[1])
ax.plot(
    original.times[keep],
    np.degrees(original.rotations[keep].magnitude()),
    "k.",
    markersize=3,
    label="120 fps (the file)",
)
for method, out in resampled.items():
    track = out.tracks()[joint]
    dense = np.linspace(*window, 1000)
    ax.plot(
        dense,
        np.degrees(evaluate(track, dense, method).rotations.magnitude()),
        label=f"24 fps, then {method}",
        linewidth=1.4,
    )
ax.set(xlabel="time (s)", ylabel="elbow rotation angle (degrees)", xlim=window)
ax.legend(frameon=False)
plt.show()

# %%
# The figure, by forward kinematics
# ---------------------------------
#
# Joint positions at six times of the resampled clip (Catmull-Rom), seen from the side; the
# bones join each joint to its parent.

skeleton = Skeleton.from_bvh(resampled["catmull-rom"])
times = np.linspace(0.0, 20.0, 6)
positions = skeleton.joint_positions(times, method="catmull-rom")
fig, ax = plt.subplots(figsize=(11, 3.6), layout="constrained")
for k, frame in enumerate(positions):
    x = (
        frame[:, 0] - frame[0, 0] + 40.0 * k
    )  # each pose placed beside the previous one
    y = frame[:, 1]
    for child, parent in enumerate(skeleton.parents):
        if parent >= 0:
            ax.plot(
                [x[parent], x[child]],
                [y[parent], y[child]],
                color="C0",
                linewidth=2,
            )
    ax.plot(x, y, "o", color="C1", markersize=3)
    ax.text(
        40.0 * k, y.min() - 4, f"t = {times[k]:.0f} s", ha="center", fontsize=9
    )
ax.set(aspect="equal")
ax.axis("off")
plt.show()
