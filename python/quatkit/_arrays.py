"""Array handling shared by the Python layer: dtype policy, shapes, kernel calls.

The dtype policy: float32 stays float32; every other real input (float64, integers,
booleans, float16, longdouble) becomes float64. Complex and non-numeric input is a
``TypeError``. Arrays handed to a kernel are C-contiguous; a copy is made only when the
input is not already contiguous in the target dtype, and inputs are never written to.

Kernel errors (``_core.KernelError``, carrying ``(message, kind, flat_index)``) are turned
into ``ValueError`` messages that say what was wrong and, for batches, the N-D position.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Callable

import numpy as np

from . import _core

__all__ = [
    "as_float_array",
    "result_dtype",
    "contiguous",
    "kernel",
    "position",
]


_F32 = np.dtype(np.float32)
_F64 = np.dtype(np.float64)


def result_dtype(*arrays: np.ndarray) -> np.dtype:
    """float32 if every array is float32, otherwise float64."""
    # (a plain loop: this runs on every call of the public API, generators cost ~0.4 µs)
    for a in arrays:
        if a.dtype != _F32:
            return _F64
    return _F32 if arrays else _F64


def as_float_array(value: Any, name: str, dtype: np.dtype | None = None) -> np.ndarray:
    """``value`` as a float32/float64 ndarray (no copy if it already is one).

    Raises ``TypeError`` for complex, object or string data.
    """
    if isinstance(value, np.ndarray):
        arr = value
    else:
        try:
            arr = np.asarray(value)
        except (ValueError, TypeError) as exc:  # ragged nested lists and the like
            raise ValueError(f"`{name}` could not be read as a numeric array: {exc}") from None
    kind = arr.dtype.kind
    if kind == "O":
        try:
            arr = arr.astype(np.float64)
        except (ValueError, TypeError):
            raise TypeError(f"`{name}` must contain real numbers, got dtype object") from None
    elif kind == "c":
        raise TypeError(f"`{name}` must be real, got complex dtype {arr.dtype}")
    elif kind not in "fiub":
        raise TypeError(f"`{name}` must contain real numbers, got dtype {arr.dtype}")
    target = dtype or (np.float32 if arr.dtype == np.float32 else np.float64)
    if arr.dtype != target:
        arr = arr.astype(target)
    return arr


def contiguous(arr: np.ndarray) -> np.ndarray:
    """C-contiguous version of ``arr`` (a view when it already is)."""
    return arr if arr.flags.c_contiguous else np.ascontiguousarray(arr)


def position(index: int, batch_shape: tuple[int, ...]) -> Any:
    """The batch position of flat element ``index``: an int for 1-D, a tuple for N-D."""
    if len(batch_shape) <= 1:
        return int(index)
    return tuple(int(i) for i in np.unravel_index(index, batch_shape))


def kernel(
    fn: Callable[..., Any],
    *args: Any,
    batch_shape: tuple[int, ...] = (),
    messages: Mapping[str, str] | None = None,
) -> Any:
    """Call a ``_core`` kernel, translating its errors into ``ValueError``.

    ``messages`` maps an error kind (``"zeronorm"``, ``"nonfinite"``, ``"determinant"``,
    ...) to the sentence to use (scipy's wording where scipy has one); the position of the
    offending element is appended for batches.
    """
    try:
        return fn(*args)
    except _core.KernelError as exc:
        message, kind, index = exc.args
        # The Rust message names the flat index; the N-D position is appended below instead.
        default = message.split(" at index ")[0]
        text = (messages or {}).get(kind, default[0].upper() + default[1:] + ".")
        if index is not None and batch_shape:
            text = f"{text} First at index {position(index, batch_shape)}."
        raise ValueError(text) from None
