"""Figures with matplotlib (an optional dependency, imported only when a figure is made).

This module provides :func:`angular_speed_figure`: angular speed over time for several
interpolations of the same keys, with the key times marked — the picture of the lecture's
point that lerp-like schemes speed up and slow down while slerp-based splines can be
smooth.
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


def angular_speed_figure(
    curves: dict[str, Any], key_times: np.ndarray, path: str, samples: int = 1200
) -> str:
    """Plot |angular velocity| over time for each curve and save a PNG at ``path``.

    ``curves`` maps a label to an object with ``angular_velocity(t)`` (the
    ``quatkit.interpolate`` curves). Returns ``path``.
    """
    plt = _pyplot()
    t = np.linspace(key_times[0], key_times[-1], samples)
    fig, ax = plt.subplots(figsize=(9, 4.8), dpi=110)
    for label, curve in curves.items():
        speed = np.linalg.norm(curve.angular_velocity(t), axis=-1)
        ax.plot(t, speed, label=label, linewidth=1.6)
    for k in key_times:
        ax.axvline(k, color="0.85", linewidth=0.8, zorder=0)
    ax.set_xlabel("time")
    ax.set_ylabel("angular speed (rad per unit time)")
    ax.set_title("Angular speed along each interpolation of the same keyframes (grey: keys)")
    ax.legend(ncol=2, fontsize=9, frameon=False)
    ax.set_xlim(t[0], t[-1])
    ax.set_ylim(bottom=0)
    fig.tight_layout()
    fig.savefig(path)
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
    fig.savefig(path)
    plt.close(fig)
    return path
