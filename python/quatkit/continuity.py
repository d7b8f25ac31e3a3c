"""Sign continuity of quaternion sequences.

``q`` and ``-q`` are the same rotation, but code that blends stored components (nlerp,
glTF LINEAR in engines that do not flip, averaging) takes the long way round between
neighbours whose dot product is negative. Exporters therefore store every track so that
consecutive keys lie in the same hemisphere; :func:`sign_continuous` does that for any
sequence of quaternions.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["sign_continuous"]


def sign_continuous(quat: Any, axis: int = 0) -> Any:
    """Flip signs along ``axis`` so that each quaternion has a non-negative dot product
    with the one before it.

    The first element keeps its sign; each later one is negated where the product with its
    (already corrected) predecessor is negative. The rotations are unchanged, only their
    representatives.

    Parameters
    ----------
    quat : array_like, shape (..., 4), or Rotation or Quaternion
        Quaternions in any component order (the dot product does not depend on it).
    axis : int, optional
        The sequence axis among the batch axes (default 0, the first). Must not be the
        component axis.

    Returns
    -------
    same type as ``quat``
        A new array (dtype kept; float64 for integer input), ``Rotation`` or
        ``Quaternion``; the input is not modified.

    Raises
    ------
    ValueError
        If the last axis does not have length 4, ``axis`` names the component axis or is
        out of range, or a component is not finite.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit.continuity import sign_continuous
    >>> q = np.array([[0, 0, 0, 1.0], [0, 0, 0.1, -0.995], [0, 0, -0.2, 0.98]])
    >>> sign_continuous(q)
    array([[ 0.   ,  0.   ,  0.   ,  1.   ],
           [-0.   , -0.   , -0.1  ,  0.995],
           [ 0.   ,  0.   , -0.2  ,  0.98 ]])
    """
    from .quaternion import Quaternion
    from .rotation import Rotation

    if isinstance(quat, Rotation):
        flipped = sign_continuous(quat.as_quat(canonical=False), axis=axis)
        return Rotation.from_quat(flipped)
    if isinstance(quat, Quaternion):
        return Quaternion(sign_continuous(np.asarray(quat), axis=axis))
    q = np.asarray(quat)
    if q.dtype.kind in "biu":
        q = q.astype(np.float64)
    elif q.dtype not in (np.float32, np.float64):
        raise TypeError(f"quaternions must be real numbers, got dtype {q.dtype}")
    if q.ndim < 2 or q.shape[-1] != 4:
        raise ValueError(f"expected quaternions of shape (..., N, 4), got shape {q.shape}")
    batch_axes = q.ndim - 1
    if not -batch_axes <= axis < batch_axes:
        raise ValueError(f"axis {axis} is not a batch axis of an array of shape {q.shape}")
    if not np.isfinite(q).all():
        bad = np.argwhere(~np.isfinite(q))[0]
        raise ValueError(f"non-finite quaternion component at index {tuple(int(i) for i in bad)}")
    q = np.moveaxis(q, axis % batch_axes, 0)
    out = q.copy()
    if len(q) > 1:
        # The sign of element k is the product of the signs of the pairwise dots up to k:
        # a cumulative product, so the correction is one vectorized pass.
        dots = np.einsum("k...i,k...i->k...", q[1:], q[:-1])
        signs = np.cumprod(np.where(dots < 0, -1.0, 1.0), axis=0).astype(q.dtype)
        out[1:] *= signs[..., None]
    return np.moveaxis(out, 0, axis % batch_axes)
