"""Shared test fixtures: hypothesis profiles, input sets, and the accuracy report.

Hypothesis profiles: ``default`` (fast, for CI) and ``thorough`` (many more cases), chosen
with ``HYPOTHESIS_PROFILE=thorough``.

Tests that measure accuracy against mpmath record their worst error with
``record_accuracy``; the table is printed at the end of the run.
"""

from __future__ import annotations

import os

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

settings.register_profile("default", max_examples=60, deadline=None)
settings.register_profile(
    "thorough", max_examples=5000, deadline=None, suppress_health_check=list(HealthCheck)
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))

ACCURACY: dict[str, tuple[float, str, float]] = {}


def record_accuracy(name: str, worst: float, unit: str, bound: float) -> None:
    """Remember the worst error of an accuracy test for the summary table."""
    ACCURACY[name] = (float(worst), unit, float(bound))


def pytest_terminal_summary(terminalreporter):
    if not ACCURACY:
        return
    terminalreporter.section("accuracy against mpmath (worst case over the test inputs)")
    terminalreporter.write_line(f"{'quantity':<58} {'max error':>12}  {'bound':>9}")
    for name in sorted(ACCURACY):
        worst, unit, bound = ACCURACY[name]
        terminalreporter.write_line(f"{name:<58} {worst:>9.3g} {unit:<3} {bound:>8.3g}")


def random_quats(n: int, seed: int = 0, dtype=np.float64) -> np.ndarray:
    """Uniform random unit quaternions (normalized Gaussians)."""
    q = np.random.default_rng(seed).normal(size=(n, 4))
    return (q / np.linalg.norm(q, axis=1, keepdims=True)).astype(dtype)


def edge_quats() -> np.ndarray:
    """Identity, half turns about axes with zero components, tiny angles, near-pi angles,
    and rotations at the branch boundaries of matrix -> quaternion (trace = -1, w = 1/2)."""
    h = 0.5
    r = 0.5**0.5
    out = [
        [0, 0, 0, 1],
        [1, 0, 0, 0],
        [0, 1, 0, 0],
        [0, 0, 1, 0],
        [r, r, 0, 0],
        [0, r, -r, 0],
        [r, 0, r, 0],
        [h, h, h, h],
        [h, -h, h, -h],
        [r, 0, 0, r],
        [0, 0, -r, r],
    ]
    for k in (4, 8, 12):
        a = 10.0**-k
        out.append([np.sin(a / 2), 0, 0, np.cos(a / 2)])
        out.append([0, np.cos(a / 2) * 0.6, np.cos(a / 2) * 0.8, np.sin(a / 2)])
    q = np.array(out, dtype=np.float64)
    return q / np.linalg.norm(q, axis=1, keepdims=True)


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
