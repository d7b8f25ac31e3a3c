"""Figures with matplotlib (an optional dependency, imported only when a figure is made).

- :func:`angular_speed_figure`: angular speed over time for several interpolations of the
  same keys, key times marked — the lecture's point that lerp-like schemes speed up and slow
  down while slerp-based splines can be smooth;
- :func:`sphere_path_figure`: the path a body axis traces on the unit sphere per method,
  keys marked;
- :func:`euler_figure`: Euler angle curves of each method (unwrapped, degrees);
- :func:`track_figure`: the three above as panels of one figure, for ``quatkit plot``;
- :func:`squares_figure`: the matrix-interpolation comparison (the unit square carried by
  interpolated matrices).
"""

from __future__ import annotations

from typing import Any

import numpy as np


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:  # pragma: no cover - exercised when matplotlib is absent
        raise ImportError("quatkit.plot needs matplotlib: pip install 'quatkit[plot]'") from exc
    return plt


def _save(fig, path) -> None:
    """Save through a temporary file renamed into place (as every quatkit output is): a
    failed or interrupted save leaves no partial image, and the mode is what open() gives."""
    from pathlib import Path

    from .io._common import atomic_output

    fmt = Path(path).suffix[1:].lower() or "png"
    try:
        with atomic_output(path, "wb") as handle:
            fig.savefig(handle, format=fmt)
    except ValueError as exc:  # an image format matplotlib does not write
        raise ValueError(f"{path}: unknown image file type ({str(exc).splitlines()[0]})") from None


def angular_speed_figure(
    curves: dict[str, Any], key_times: np.ndarray, path: str, samples: int = 1200
) -> str:
    """Plot |angular velocity| over time for each curve and save a PNG at ``path``.

    ``curves`` maps a label to an object with ``angular_velocity(t)`` (the
    ``quatkit.interpolate`` curves). Returns ``path``.
    """
    plt = _pyplot()
    t = np.linspace(key_times[0], key_times[-1], _samples(key_times, samples))
    fig, ax = plt.subplots(figsize=(9, 4.8), dpi=110)
    top = 0.0
    for label, curve in curves.items():
        speed = np.linalg.norm(curve.angular_velocity(t), axis=-1)
        top = max(top, float(np.max(speed)))
        ax.plot(t, speed, label=label, linewidth=1.6)
    keys = _mark_keys(ax, key_times)
    ax.set_xlabel("time")
    ax.set_ylabel("angular speed (rad per unit time)")
    ax.set_title(f"Angular speed along each interpolation of the same keyframes ({keys})")
    ax.legend(ncol=2, fontsize=9, frameon=False)
    ax.set_xlim(t[0], t[-1])
    _headroom(ax, top)
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)
    return path


def squares_figure(
    methods: dict[str, np.ndarray], t: np.ndarray, path: str, frames: int = 9
) -> str:
    """The unit square carried by each method's interpolated matrices (xy block), drawn at
    ``frames`` times side by side per method (one row each). Returns ``path``."""
    plt = _pyplot()
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], dtype=float).T
    picks = np.linspace(0, len(t) - 1, frames).round().astype(int)
    fig, axes = plt.subplots(len(methods), 1, figsize=(11, 2.6 * len(methods)), dpi=100)
    axes = np.atleast_1d(axes)
    colors = plt.cm.viridis(np.linspace(0, 1, frames))
    for ax, (name, mats) in zip(axes, methods.items()):
        for j, (i, color) in enumerate(zip(picks, colors)):
            p = mats[i, :2, :2] @ square + np.array([[3.2 * j], [0.0]])
            ax.fill(p[0], p[1], color=color, alpha=0.35)
            ax.plot(p[0], p[1], color=color, linewidth=1.2)
            ax.text(3.2 * j, -1.9, f"t={t[i]:.2f}", fontsize=8, ha="center")
        ax.set_title(name, fontsize=10, loc="left")
        ax.set_aspect("equal")
        ax.set_xlim(-2, 3.2 * frames - 1)
        ax.set_ylim(-2.2, 1.8)
        ax.axis("off")
    fig.suptitle("Interpolating a shear: the unit square along each method", fontsize=11)
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)
    return path


#: Above this many keys in a panel, full-height key lines would merge into a grey fill (a
#: 2752-frame BVH covered the whole panel); keys become short ticks along the bottom instead.
KEY_LINES_MAX = 60

#: At most this many key ticks are drawn (every k-th key beyond it), ~2 px apart at the
#: default figure width.
KEY_TICKS_MAX = 400


def _mark_keys(ax, key_times) -> str:
    """Key times as grey lines (few keys) or bottom ticks (many); returns the legend phrase."""
    n = len(key_times)
    if n <= KEY_LINES_MAX:
        for k in key_times:
            ax.axvline(k, color="0.85", linewidth=0.8, zorder=0)
        return "grey: keys"
    step = int(np.ceil(n / KEY_TICKS_MAX))
    shown = np.asarray(key_times)[::step]
    ax.plot(
        shown,
        np.zeros_like(shown),
        linestyle="none",
        marker="|",
        markersize=6,
        color="0.55",
        transform=ax.get_xaxis_transform(),
        clip_on=False,
        zorder=3,
    )
    return "ticks: keys" if step == 1 else f"ticks: one per {step} keys, {n} in all"


def _headroom(ax, top: float) -> None:
    """y from 0 with 8 % room above the highest value, so a constant speed does not sit on
    the frame (2.51 rad/s did)."""
    top = float(top) if np.isfinite(top) and top > 0 else 1.0
    ax.set_ylim(0, top * 1.08)


def _samples(key_times, samples: int) -> int:
    """At least 4 samples per key interval (up to 20 000), so dense keys are not aliased."""
    return int(min(max(samples, 4 * (len(key_times) - 1) + 1), 20_000))


def _speed_panel(ax, curves, key_times, t):
    top = 0.0
    for label, curve in curves.items():
        speed = np.linalg.norm(curve.angular_velocity(t), axis=-1)
        top = max(top, float(np.max(speed)))
        ax.plot(t, speed, label=label, linewidth=1.5 if len(key_times) <= KEY_LINES_MAX else 1.0)
    keys = _mark_keys(ax, key_times)
    ax.set_xlabel("time")
    ax.set_ylabel("angular speed (rad / unit time)")
    ax.set_xlim(t[0], t[-1])
    _headroom(ax, top)
    ax.set_title(f"Angular speed ({keys})", fontsize=10, loc="left")


def _sphere_panel(ax, curves, keys, t, axis):
    u, v = np.mgrid[0 : 2 * np.pi : 37j, 0 : np.pi : 19j]
    ax.plot_wireframe(
        np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v), color="0.88", linewidth=0.5
    )
    for label, curve in curves.items():
        p = curve(t).apply(axis)
        ax.plot(p[:, 0], p[:, 1], p[:, 2], label=label, linewidth=1.5)
    k = keys.apply(axis)
    # Thousands of 18-point dots hid the path; many keys get small, light dots.
    size, alpha = (18, 1.0) if len(k) <= KEY_LINES_MAX else (2, 0.5)
    ax.scatter(
        k[:, 0], k[:, 1], k[:, 2], color="k", s=size, alpha=alpha, depthshade=False, label="keys"
    )
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_zlim(-1, 1)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    name = "xyz"[int(np.argmax(np.abs(axis)))] if np.count_nonzero(axis) == 1 else str(axis)
    ax.set_title(f"Path of the body {name} axis", fontsize=10, loc="left")


def _euler_panel(ax, curves, t, sequence):
    from .io._common import unwrap_degrees

    styles = ["-", "--", ":"]
    for i, (label, curve) in enumerate(curves.items()):
        angles = unwrap_degrees(curve(t).as_euler(sequence, degrees=True), True)
        color = f"C{i % 10}"
        for j in range(3):
            ax.plot(
                t,
                angles[:, j],
                styles[j],
                color=color,
                linewidth=1.2,
                label=label if j == 0 else None,
            )
    ax.set_xlabel("time")
    ax.set_ylabel("degrees")
    ax.set_xlim(t[0], t[-1])
    ax.set_title(
        f"Euler angles {sequence} (solid: {sequence[0]}, dashed: {sequence[1]}, dotted: "
        f"{sequence[2]})",
        fontsize=10,
        loc="left",
    )


def sphere_path_figure(curves, keys, path: str, axis=(0.0, 0.0, 1.0), samples: int = 800) -> str:
    """The path of body ``axis`` on the unit sphere per curve, the keys as dots. ``keys`` is
    a :class:`~quatkit.Rotation` of the key orientations; curves need ``times``."""
    plt = _pyplot()
    first = next(iter(curves.values()))
    t = np.linspace(first.times[0], first.times[-1], samples)
    fig = plt.figure(figsize=(6.4, 6), dpi=110)
    ax = fig.add_subplot(projection="3d")
    _sphere_panel(ax, curves, keys, t, np.asarray(axis, dtype=float))
    ax.legend(fontsize=8, frameon=False, loc="upper left")
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)
    return path


def euler_figure(curves, path: str, sequence: str = "ZYX", samples: int = 1200) -> str:
    """Euler angle curves (degrees, unwrapped) over time per curve."""
    plt = _pyplot()
    first = next(iter(curves.values()))
    t = np.linspace(first.times[0], first.times[-1], samples)
    fig, ax = plt.subplots(figsize=(9, 4.8), dpi=110)
    _euler_panel(ax, curves, t, sequence)
    ax.legend(ncol=2, fontsize=9, frameon=False)
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)
    return path


def track_figure(
    curves,
    keys,
    key_times,
    path: str,
    *,
    title: str = "",
    sequence: str = "ZYX",
    axis=(0.0, 0.0, 1.0),
    samples: int = 1200,
) -> str:
    """One figure with angular speed, the sphere path of a body axis and Euler curves of
    every curve through the same keys (what ``quatkit plot`` draws). Returns ``path``."""
    plt = _pyplot()
    samples = _samples(key_times, samples)
    t = np.linspace(key_times[0], key_times[-1], samples)
    fig = plt.figure(figsize=(14, 9), dpi=100)
    grid = fig.add_gridspec(2, 2, width_ratios=(1.5, 1))
    _speed_panel(fig.add_subplot(grid[0, 0]), curves, key_times, t)
    _euler_panel(fig.add_subplot(grid[1, 0]), curves, t, sequence)
    sphere = fig.add_subplot(grid[:, 1], projection="3d")
    _sphere_panel(sphere, curves, keys, t[:: max(1, samples // 600)], np.asarray(axis, float))
    handles, labels = sphere.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower right", ncol=2, fontsize=9, frameon=False)
    fig.suptitle(title or "Interpolations of the same keyframes", fontsize=12)
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)
    return path
