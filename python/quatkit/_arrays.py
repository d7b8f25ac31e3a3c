"""Array handling shared by the Python layer: dtype policy, shapes, kernel calls.

The dtype policy: float32 stays float32; every other real input (float64, integers,
booleans, float16, longdouble) becomes float64. Complex and non-numeric input is a
``TypeError``. Arrays handed to a kernel are C-contiguous; a copy is made only when the
input is not already contiguous in the target dtype, and inputs are never written to.

Kernel errors (``_core.KernelError``) become ``ValueError`` through
:func:`quatkit._messages.kernel_error`, which words them from the one message table.
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np
from numpy.typing import DTypeLike

from . import _core
from ._messages import kernel_error, position

__all__ = [
    "as_float_array",
    "result_dtype",
    "contiguous",
    "kernel",
    "batch_index",
    "F32",
    "F64",
]


#: numpy's float32 and float64 descriptors; ``a.dtype is F64`` is the cheap exact test the
#: per-call fast paths use (a False for an equal but distinct descriptor only sends a call
#: the long way).
F32 = np.dtype(np.float32)
F64 = np.dtype(np.float64)


def result_dtype(*arrays: np.ndarray) -> np.dtype:
    """float32 if every array is float32, otherwise float64."""
    # (a plain loop: this runs on every call of the public API, generators cost ~0.4 µs)
    for a in arrays:
        if a.dtype != F32:
            return F64
    return F32 if arrays else F64


def as_float_array(value: Any, name: str, dtype: DTypeLike | None = None) -> np.ndarray:
    """``value`` as a float32/float64 ndarray (no copy if it already is one).

    Raises ``TypeError`` for complex, object or string data.
    """
    if type(value) is np.ndarray and dtype is None:
        d = value.dtype
        if d is F64 or d is F32:  # already a kernel dtype: the per-call fast path
            return value
    if isinstance(value, np.ndarray):
        arr = value
    elif dtype is not None and type(value) is list and _plain_numbers(value):
        if dtype != F32:
            return np.array(value, dtype)  # one conversion instead of two (times as a list)
        arr = np.array(value, np.float64)
    else:
        try:
            arr = np.asarray(value)
        except (ValueError, TypeError) as exc:  # ragged nested lists and the like
            raise ValueError(f"`{name}` could not be read as a numeric array: {exc}") from None
    kind = arr.dtype.kind
    if kind == "O":
        try:
            arr = arr.astype(np.float64)
        except OverflowError:  # an integer beyond the float range: scipy's non-finite sentence
            raise ValueError(f"Found non-finite (NaN or inf) values in `{name}`.") from None
        except (ValueError, TypeError):
            raise TypeError(f"`{name}` must contain real numbers, got dtype object") from None
    elif kind == "c":
        raise TypeError(f"`{name}` must be real, got complex dtype {arr.dtype}")
    elif kind not in "fiub":
        raise TypeError(f"`{name}` must contain real numbers, got dtype {arr.dtype}")
    target = dtype or (np.float32 if arr.dtype == np.float32 else np.float64)
    if arr.dtype != target:
        if target == F32 and arr.dtype.kind == "f" and arr.dtype.itemsize > 4:
            return _to_float32(arr, name)
        arr = arr.astype(target)
    return arr


def _to_float32(arr: np.ndarray, name: str) -> np.ndarray:
    """``arr`` cast to float32, refusing finite values beyond float32's range: cast, they
    would become infinities and be reported later as non-finite input the user never gave."""
    with np.errstate(over="ignore"):
        out = arr.astype(np.float32)
    over = np.isinf(out) & np.isfinite(arr)
    if over.any():
        first = int(np.flatnonzero(over.reshape(-1))[0])
        where = f" at index {position(first, arr.shape)}" if arr.ndim else ""
        raise ValueError(
            f"`{name}` holds {arr.reshape(-1)[first]}{where}, beyond the float32 range of the "
            "float32 data it is used with (convert that data to float64)."
        )
    return out


def _plain_numbers(values: list[Any]) -> bool:
    """Whether a short list holds only Python floats and ints (not bool or str)."""
    if len(values) > 16:
        return False
    for v in values:
        t = type(v)
        if t is not float and t is not int:
            return False
    return True


def contiguous(arr: np.ndarray) -> np.ndarray:
    """C-contiguous version of ``arr`` (a view when it already is)."""
    return arr if arr.flags.c_contiguous else np.ascontiguousarray(arr)


def batch_index(indexer: Any, batch_shape: tuple[int, ...]) -> Any:
    """``indexer`` extended to index the batch axes of a ``batch_shape + (4,)`` array, never
    the component axis (for ``Rotation[...]`` and ``Quaternion[...]``).

    The indexer is first applied to a zero-stride stand-in of the batch shape, so numpy
    itself rejects one with more indices than batch axes (``r[:, 0]`` on shape (3,)) with
    its ``IndexError``, and checks bounds and boolean-mask shapes against the batch axes.
    """
    t = type(indexer)
    if t is int or t is slice or (t is np.ndarray and indexer.dtype.kind in "iu"):
        # these index the first batch axis only (there is at least one): numpy checks the
        # bounds on the real array; no stand-in needed on the per-call path
        return (indexer, Ellipsis)
    try:
        np.ndarray(batch_shape, bool, _STAND_IN, 0, (0,) * len(batch_shape))[indexer]
    except IndexError as exc:
        raise IndexError(f"{exc} (indexing an array of shape {batch_shape})") from None
    if isinstance(indexer, tuple):
        if any(i is Ellipsis for i in indexer):
            return indexer + (slice(None),)
        return indexer + (Ellipsis,)
    if indexer is Ellipsis:
        return (Ellipsis, slice(None))
    return (indexer, Ellipsis)


_STAND_IN = np.zeros((), dtype=bool)


def kernel(
    fn: Callable[..., Any],
    *args: Any,
    batch_shape: tuple[int, ...] = (),
    subject: str | None = None,
    **fields: Any,
) -> Any:
    """Call a ``_core`` kernel, translating its errors into ``ValueError``.

    ``subject`` names the argument (or operation) for the message table
    (:func:`quatkit._messages.kernel_error`); the position of the offending element is
    appended for batches; ``fields`` fill the message template's other fields.
    """
    try:
        return fn(*args)
    except _core.KernelError as exc:
        raise kernel_error(exc, subject, batch_shape, **fields) from None
