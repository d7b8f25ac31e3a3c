"""Element-wise interpolation between pairs of orientations: slerp, nlerp, lerp, and slerp
of unit vectors of any dimension.

All take arrays (or ``Rotation`` objects) with numpy broadcasting between the two ends and
``t``. ``slerp`` moves at constant angular velocity along the shorter arc (``shortest=False``
keeps the arc as given); ``nlerp`` normalizes the straight line (cheaper, but its angular
speed varies); ``lerp`` is the lecture's raw straight line, off the unit sphere between the
ends.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from . import _core
from ._arrays import F32, F64, as_float_array, contiguous, kernel, result_dtype
from ._messages import kernel_error
from .rotation import Rotation

__all__ = ["slerp", "nlerp", "lerp", "slerp_nd"]

_F32_MAX = float(np.finfo(np.float32).max)


def _flatten(arrays, trailing, shape):
    """Contiguous 2-D (or 1-D for ``t``) operands; single elements stay single."""
    flat = []
    for x, tr in zip(arrays, trailing):
        batch = x.shape[: x.ndim - len(tr)]
        if batch != shape and math.prod(batch) != 1:
            x = np.broadcast_to(x, shape + tr)
        flat.append(contiguous(x))  # kernels read flat slices: no reshape needed
    return flat


# the `_core` kernel at one Python-number `t`, for each array kernel
_AT = {
    _core.slerp: _core.slerp_at,
    _core.slerp_long: _core.slerp_long_at,
    _core.slerp_approx: _core.slerp_approx_at,
    _core.nlerp: _core.nlerp_at,
    _core.lerp: _core.lerp_at,
}


def _single(fn_at, q0, q1, t):
    """The per-call fast path: two float64 arrays of shape (4,) and a Python number, the
    common single-interpolation call (``fn_at``, the kernel at one number ``t``, allocates
    the result); ``None`` when the call is anything else."""
    if (
        type(q0) is np.ndarray
        and type(q1) is np.ndarray
        and (type(t) is float or type(t) is int)
        and q0.dtype is F64
        and q1.dtype is F64
        and q0.shape == (4,) == q1.shape
    ):
        try:
            return fn_at(q0, q1, t)
        except _core.KernelError as exc:
            raise kernel_error(exc, "slerp quaternions") from None
        except ValueError:  # a strided view: the general path copies it
            return None
    return None


def _run(fn, q0, q1, t, width, out):
    if out is None and width == 4:
        fast = _single(_AT[fn], q0, q1, t)
        if fast is not None:
            return fast
    rotations = isinstance(q0, Rotation) and isinstance(q1, Rotation)
    n0, n1 = ("q0", "q1") if width else ("a", "b")  # the caller's argument names
    a = q0._quat if isinstance(q0, Rotation) else as_float_array(q0, n0)
    b = q1._quat if isinstance(q1, Rotation) else as_float_array(q1, n1)
    tt = as_float_array(t, "t")
    # A Python number `t` is "weak" (as in numpy's NEP 50): float32 ends stay float32.
    weak = type(t) is float or type(t) is int
    dtype = result_dtype(a, b) if rotations or weak else result_dtype(a, b, tt)
    if dtype == F32 and weak and not abs(t) <= _F32_MAX and np.isfinite(t):
        # a finite t beyond float32's range would become inf: interpolate in float64 and
        # return the ends' float32
        a64 = Rotation._from_raw(a.astype(F64)) if rotations else a.astype(F64)
        b64 = Rotation._from_raw(b.astype(F64)) if rotations else b.astype(F64)
        res = _run(fn, a64, b64, float(t), width, None)
        if isinstance(res, Rotation):
            res = Rotation._from_raw(res._quat.astype(F32))
        else:
            if not np.all(np.abs(res) <= _F32_MAX):  # lerp: the line leaves float32's range
                raise ValueError(f"The result at `t` = {t} overflows float32 (the ends' dtype).")
            res = res.astype(F32)
        if out is not None:
            np.copyto(out, res._quat if isinstance(res, Rotation) else res)
        return res
    if a.dtype != dtype:
        a = a.astype(dtype)
    if b.dtype != dtype:
        b = b.astype(dtype)
    if tt.dtype != dtype:
        tt = tt.astype(dtype)
    w = a.shape[-1] if a.ndim else 0
    if width is not None and w != width:
        raise ValueError(f"Expected `{n0}` to have shape (..., {width}), got {a.shape}.")
    if b.ndim == 0 or b.shape[-1] != w or w == 0:
        raise ValueError(
            f"Expected `{n1}` to have shape (..., {w or width}) like `{n0}`, got {b.shape}."
        )
    sa, sb = a.shape[:-1], b.shape[:-1]
    if out is None and width == 4 and sa == sb and (tt.ndim == 0 or tt.shape == sa):
        # no broadcasting beyond one t for all: the kernel allocates the result
        try:
            q = fn(contiguous(a), contiguous(b), contiguous(tt))
        except _core.KernelError as exc:
            raise kernel_error(exc, "slerp quaternions", sa) from None
        return Rotation._from_raw(q) if rotations and fn is not _core.lerp else q
    if sa == sb and (tt.ndim == 0 or tt.shape == sa):
        shape = sa
    else:
        try:
            shape = np.broadcast_shapes(sa, sb, tt.shape)
        except ValueError:
            raise ValueError(
                f"Cannot broadcast shapes {sa}, {sb} and {tt.shape} of `{n0}`, `{n1}` and `t`."
            ) from None
    if sa == sb == tt.shape:  # nothing to broadcast
        a2, b2, t2 = contiguous(a), contiguous(b), contiguous(tt)
    else:
        a2, b2, t2 = _flatten((a, b, tt), ((w,), (w,), ()), shape)
    out_is_ours = out is None
    if out is None:
        out = np.empty(shape + (w,), dtype)
    elif out.shape != shape + (w,) or out.dtype != dtype or not out.flags.c_contiguous:
        raise ValueError(
            f"`out` must be a C-contiguous {dtype} array of shape {shape + (w,)}, got "
            f"{out.dtype} {out.shape}."
        )
    extra = () if width else (w,)
    subject = "slerp quaternions" if width else "slerp vectors"
    kernel(fn, a2, b2, t2, *extra, out, batch_shape=shape, subject=subject)
    if rotations and fn is not _core.lerp:
        # a Rotation owns its quaternions: not the caller's `out`, which stays theirs
        return Rotation._from_raw(out if out_is_ours else out.copy())
    return out


def slerp(
    q0: Any, q1: Any, t: Any, *, shortest: bool = True, approximate: bool = False, out: Any = None
):
    """Spherical linear interpolation between unit quaternions.

    ``q(t) = q0 (q0^-1 q1)^t``: constant angular velocity along a great circle of the unit
    3-sphere, exact at ``t = 0`` and ``t = 1``; ``t`` outside [0, 1] extrapolates. The
    weights ``(1-t) sinc((1-t)θ)/sinc θ`` and ``t sinc(tθ)/sinc θ`` with
    ``θ = 2 atan2(|q1 - q0|, |q1 + q0|)`` are stable for every angle, with no threshold.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4), or Rotation
        Unit quaternions (scalar last). Two ``Rotation`` objects give a ``Rotation``.
    t : float or array_like
        Broadcasts against the batch shapes of ``q0`` and ``q1``.
    shortest : bool, optional
        Take the shorter arc (``q1`` negated when ``q0 · q1 < 0``). Default True.
    approximate : bool, optional
        Use Eberly's (2011) trigonometry-free series (16 terms) instead of the exact
        weights: shorter arc only, exact at t = 0 and 1; measured max component error
        8.8e-7 and angle error 7.4e-7 rad over 4D angles up to pi/2 and t in [0, 1]
        (exact slerp: 2 eps). Default False.
    out : ndarray, optional
        Where to write the result (C-contiguous, right shape and dtype).

    Returns
    -------
    ndarray, shape (..., 4), or Rotation

    Examples
    --------
    >>> import numpy as np, quatkit
    >>> q0 = np.array([0.0, 0.0, 0.0, 1.0])
    >>> q1 = np.array([0.0, 0.0, 1.0, 0.0])      # 180 degrees about z
    >>> quatkit.slerp(q0, q1, 0.5).round(12)
    array([0.        , 0.        , 0.70710678, 0.70710678])
    """
    if approximate and not shortest:
        raise ValueError("approximate slerp takes the shorter arc only")
    fn = _core.slerp_approx if approximate else _core.slerp if shortest else _core.slerp_long
    return _run(fn, q0, q1, t, 4, out)


def nlerp(q0: Any, q1: Any, t: Any, *, out: Any = None):
    """Normalized linear interpolation along the shorter arc.

    Same path as :func:`slerp` but not at constant angular velocity.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4), or Rotation
        Quaternions (scalar last) at ``t = 0`` and ``t = 1``.
    t : float or array_like
        Broadcasts against the batch shapes of ``q0`` and ``q1``.
    out : numpy.ndarray, optional
        Where to write the result (C-contiguous, right shape and dtype).

    Returns
    -------
    numpy.ndarray, shape (..., 4), or Rotation
        Unit quaternions; a ``Rotation`` for two ``Rotation`` ends.

    See Also
    --------
    slerp : Constant angular velocity along the same arc.

    Examples
    --------
    >>> import numpy as np, quatkit
    >>> q = quatkit.nlerp([0, 0, 0, 1.0], [0, 0, 1.0, 0], 0.25)
    >>> float(np.linalg.norm(q))
    1.0
    """
    return _run(_core.nlerp, q0, q1, t, 4, out)


def lerp(q0: Any, q1: Any, t: Any, *, out: Any = None):
    """Component-wise ``(1 - t) q0 + t q1`` (not normalized, no hemisphere flip).

    The result leaves the unit sphere, so it is always the quaternion array, also for two
    ``Rotation`` ends (a ``Rotation`` holds unit quaternions only).

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4), or Rotation
        Quaternions (scalar last) at ``t = 0`` and ``t = 1``.
    t : float or array_like
        Broadcasts against the batch shapes of ``q0`` and ``q1``.
    out : numpy.ndarray, optional
        Where to write the result (C-contiguous, right shape and dtype).

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        Quaternions, not of unit norm between the ends.

    See Also
    --------
    nlerp : The same, normalized and along the shorter arc.

    Examples
    --------
    >>> import quatkit
    >>> quatkit.lerp([0, 0, 0, 1.0], [0, 0, 1.0, 0], 0.5)
    array([0. , 0. , 0.5, 0.5])
    """
    return _run(_core.lerp, q0, q1, t, 4, out)


def slerp_nd(a: Any, b: Any, t: Any, *, out: Any = None) -> np.ndarray:
    """Slerp of unit vectors of any dimension (the circle, directions on S^2, S^3, ...).

    There is no sign flip (a direction and its negative differ); antiparallel pairs have
    no unique arc and raise ``ValueError``.

    Parameters
    ----------
    a, b : array_like, shape (..., d)
        Unit vectors.
    t : float or array_like
        Broadcasts against the batch shapes of ``a`` and ``b``.
    out : numpy.ndarray, optional
        Where to write the result (C-contiguous, right shape and dtype).

    Returns
    -------
    numpy.ndarray, shape (..., d)

    Raises
    ------
    ValueError
        For antiparallel pairs, non-unit or non-finite vectors, or shapes that do not
        broadcast.

    See Also
    --------
    slerp : The same for quaternions, with the sign flip to the shorter arc.

    Examples
    --------
    >>> import quatkit
    >>> quatkit.slerp_nd([1.0, 0.0], [0.0, 1.0], 0.5).round(12)
    array([0.70710678, 0.70710678])
    """
    return _run(_core.slerp_nd, a, b, t, None, out)
