"""Screw linear interpolation (ScLERP) of rigid transforms.

``sclerp(a, b, t)`` is ``a * (a.inv() * b) ** t``: the motion along the screw axis of the
relative transform with constant angular and linear velocity, the shorter way (rotation
angle at most π). It is exact for pure translations (a straight line at constant speed),
identical poses (constant) and half turns (either way, both of angle π).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _core
from ._arrays import F64, as_float_array
from .rigid_transform import RigidTransform

__all__ = ["sclerp"]


def sclerp(a: RigidTransform, b: RigidTransform, t: Any) -> RigidTransform:
    """Element-wise screw interpolation between transforms ``a`` and ``b`` at ``t``.

    ``a``, ``b`` and ``t`` broadcast against each other (numpy rules, ``t`` a scalar or an
    array over the batch shape).

    Parameters
    ----------
    a, b : RigidTransform
        The poses at ``t = 0`` and ``t = 1``.
    t : float or array_like
        Interpolation parameters; values outside [0, 1] extrapolate along the screw.

    Returns
    -------
    RigidTransform
        Shape ``broadcast(a.shape, b.shape, t.shape)``.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit import RigidTransform, Rotation, sclerp
    >>> a = RigidTransform.identity()
    >>> b = RigidTransform.from_components([0, 0, 2], Rotation.from_rotvec([0, 0, np.pi / 2]))
    >>> mid = sclerp(a, b, 0.5)
    >>> mid.translation.round(12), mid.rotation.as_rotvec().round(12)
    (array([0., 0., 1.]), array([0.        , 0.        , 0.78539816]))
    """
    if not isinstance(a, RigidTransform) or not isinstance(b, RigidTransform):
        raise TypeError("`a` and `b` must be RigidTransform objects")
    pa, pb = a._pose, b._pose
    dtype = pa.dtype if pa.dtype == pb.dtype else F64
    tt = as_float_array(t, "t").astype(dtype, copy=False)
    if not np.isfinite(tt).all():
        raise ValueError("Found non-finite (NaN or inf) values in `t`.")
    try:
        shape = np.broadcast_shapes(pa.shape[:-1], pb.shape[:-1], tt.shape)
    except ValueError:
        raise ValueError(
            f"Cannot broadcast transforms of shapes {pa.shape[:-1]} and {pb.shape[:-1]} "
            f"with `t` of shape {tt.shape}."
        ) from None

    def operand(x: np.ndarray, tail: tuple[int, ...]) -> np.ndarray:
        x = x.astype(dtype, copy=False)
        if x.shape[: x.ndim - len(tail)] in ((), shape) and x.flags.c_contiguous:
            return x  # one element (broadcast inside the kernel) or the full shape
        return np.ascontiguousarray(np.broadcast_to(x, shape + tail))

    a2, b2 = operand(pa, (7,)), operand(pb, (7,))
    t2 = tt.reshape(-1) if tt.ndim == 0 or tt.shape == shape else None
    if t2 is None:
        t2 = np.ascontiguousarray(np.broadcast_to(tt, shape)).reshape(-1)
    out = np.empty(shape + (7,), dtype)
    _core.pose_sclerp(a2, b2, np.ascontiguousarray(t2), out)
    return RigidTransform._from_pose(out)
