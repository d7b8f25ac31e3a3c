"""The main job for now: the lecture's lerp-versus-slerp experiment on two keyframes.

Two built-in keyframe orientations are interpolated with lerp, nlerp and slerp. For each
method the table gives the angular speed along the path (min, max and their ratio: the
lecture's "lerp motion does not have uniform angular velocity") and how far the samples
stray from the unit sphere (slerp stays on it). The slerp samples are then converted to
rotation matrices, the last step of the lecture's cookbook: store keys as quaternions,
interpolate, convert to matrices to draw.
"""

from __future__ import annotations

import numpy as np

from .rotation import Rotation
from .slerp import lerp, nlerp, slerp

#: The two keyframes: the identity, and 160 degrees about the axis (1, 2, 2)/3.
KEY_AXIS = np.array([1.0, 2.0, 2.0]) / 3.0
KEY_ANGLE_DEG = 160.0


def keyframes() -> tuple[np.ndarray, np.ndarray]:
    """The demo's two keyframe quaternions (scalar last)."""
    q0 = Rotation.identity().as_quat()
    q1 = Rotation.from_rotvec(KEY_AXIS * np.deg2rad(KEY_ANGLE_DEG)).as_quat()
    return q0, q1


def angular_speeds(samples: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Angular speed (rad per unit t) between consecutive samples of a path.

    Samples off the unit sphere (lerp) are read as the rotations they stand for, q/|q|.
    """
    rot = Rotation.from_quat(samples)
    return rot[1:].angle_to(rot[:-1]) / np.diff(t)


def run(samples: int = 101, echo=print) -> dict[str, dict[str, float]]:
    """Interpolate the keyframes with each method, print the table, return the figures."""
    q0, q1 = keyframes()
    t = np.linspace(0.0, 1.0, samples)
    paths = {"lerp": lerp(q0, q1, t), "nlerp": nlerp(q0, q1, t), "slerp": slerp(q0, q1, t)}
    total = Rotation.from_quat(q0).angle_to(Rotation.from_quat(q1))
    echo(f"Keyframes: identity -> {KEY_ANGLE_DEG:g} deg about {np.round(KEY_AXIS, 4)}")
    echo(f"{samples} samples, t in [0, 1]; uniform speed would be {total:.6f} rad per unit t\n")
    header = f"{'method':<7} {'min speed':>10} {'max speed':>10} {'max/min':>9} {'max ||q|-1|':>12}"
    echo(header)
    echo("-" * len(header))
    figures = {}
    for name, path in paths.items():
        speed = angular_speeds(path, t)
        off_sphere = float(np.max(np.abs(np.linalg.norm(path, axis=-1) - 1.0)))
        figures[name] = {
            "min": float(speed.min()),
            "max": float(speed.max()),
            "ratio": float(speed.max() / speed.min()),
            "off_sphere": off_sphere,
        }
        f = figures[name]
        echo(
            f"{name:<7} {f['min']:>10.6f} {f['max']:>10.6f} {f['ratio']:>9.4f} {off_sphere:>12.3e}"
        )
    echo("\nlerp leaves the unit sphere and, like nlerp, speeds up in the middle;")
    echo("slerp keeps |q| = 1 and moves at constant angular velocity.\n")

    matrices = Rotation.from_quat(paths["slerp"]).as_matrix()
    gram = np.einsum("...ji,...jk->...ik", matrices, matrices) - np.eye(3)
    echo("Cookbook: slerp samples -> rotation matrices (to draw with)")
    for k in (0, samples // 2, samples - 1):
        rows = np.array2string(matrices[k], precision=6, suppress_small=True, prefix=" " * 13)
        echo(f"  t = {t[k]:.2f}:  {rows}")
    echo(f"  max |R^T R - I| over all samples: {np.abs(gram).max():.2e}")
    figures["matrices"] = {"orthogonality": float(np.abs(gram).max())}
    return figures
