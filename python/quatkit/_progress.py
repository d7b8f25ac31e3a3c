"""Progress bars for long jobs: tqdm when it is installed and the job is big, else nothing."""

from __future__ import annotations

import sys
from typing import Iterable, Optional, TypeVar

T = TypeVar("T")

#: Work (values processed) above which a bar is shown.
THRESHOLD = 2_000_000


def progress(
    items: Iterable[T], *, total: int, work: int, desc: str, enabled: Optional[bool] = None
) -> Iterable[T]:
    """``items`` wrapped in a tqdm bar on stderr when ``enabled`` (default: when ``work`` is
    above :data:`THRESHOLD` and stderr is a terminal), tqdm is importable; else ``items``."""
    if enabled is None:
        enabled = work > THRESHOLD and sys.stderr.isatty()
    if not enabled:
        return items
    try:
        from tqdm import tqdm
    except ImportError:
        return items
    # tqdm ships no type information: its bar yields the items it wraps.
    bar: Iterable[T] = tqdm(
        items, total=total, desc=desc, unit="joint", leave=False, file=sys.stderr
    )
    return bar
