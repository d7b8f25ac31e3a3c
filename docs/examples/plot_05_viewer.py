"""
The animated viewer
===================

:func:`quatkit.viewer.write_page` writes one self-contained HTML file (the data and the
drawing code inlined: no library, no network) that plays a track: the object turning, the
keys, the angular speed of each method with a cursor and the body axis's path on the
sphere; a menu switches the method and a slider scrubs time. A
:class:`quatkit.skeleton.Skeleton` is drawn as a figure instead. ``quatkit view`` on the
command line writes the same page.

The two pages below are written when this site is built.
"""

import lzma
from pathlib import Path

import numpy as np

from quatkit import Rotation
from quatkit.io import bvh
from quatkit.skeleton import Skeleton
from quatkit.tracks import Track
from quatkit.viewer import write_page

try:
    here = Path(__file__).resolve().parent
except (
    NameError
):  # sphinx-gallery runs each example in its own folder, without __file__
    here = Path.cwd()
out = here.parent / "_static" / "generated"
out.mkdir(parents=True, exist_ok=True)

# %%
# Keyframes of one object
# -----------------------
#
# The spline demo's seven keys, with five methods to switch between.

times = np.cumsum([0.0, 1.0, 3.0, 0.5, 1.0, 3.0, 0.5])
keys = Rotation.from_rotvec(
    [
        [0.0, 0.0, 0.0],
        [0.0, 0.0, 0.9],
        [0.7, 0.2, 1.4],
        [1.2, -0.3, 0.6],
        [0.9, -0.9, -0.2],
        [0.0, -0.6, -1.0],
        [-0.4, 0.1, -0.3],
    ]
)
page = write_page(
    out / "viewer-keys.html",
    Track("demo keys", times, keys),
    ["slerp", "catmull-rom", "squad", "min-accel", "bspline"],
    title="quatkit viewer: demo keys",
)
print(f"{page.name}: {page.stat().st_size / 1024:.0f} KiB")

# %%
# .. raw:: html
#
#    <iframe src="../_static/generated/viewer-keys.html" title="quatkit viewer: demo keys"
#            style="width: 100%; height: 720px; border: 1px solid #ccc"></iframe>
#
# `Open the page on its own <../_static/generated/viewer-keys.html>`_.

# %%
# A motion-capture figure
# -----------------------
#
# CMU subject 01, trial 01 (the BVH file of the test data, 23 seconds), resampled to 30
# frames per second and drawn by forward kinematics.

source = here.parents[1] / "tests" / "data" / "bvh" / "cmu_01_01.bvh.xz"
clip = bvh.loads(
    lzma.decompress(source.read_bytes()).decode("ascii"), source=source.name
)
skeleton = Skeleton.from_bvh(clip.resample(30, method="slerp"))
page = write_page(
    out / "viewer-mocap.html",
    skeleton,
    ["slerp", "catmull-rom"],
    title="quatkit viewer: CMU 01_01",
)
print(f"{page.name}: {page.stat().st_size / 1024:.0f} KiB")

# %%
# .. raw:: html
#
#    <iframe src="../_static/generated/viewer-mocap.html" title="quatkit viewer: CMU 01_01"
#            style="width: 100%; height: 720px; border: 1px solid #ccc"></iframe>
#
# `Open the page on its own <../_static/generated/viewer-mocap.html>`_.
