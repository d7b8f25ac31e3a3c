"""DualQuaternion: general dual-quaternion arrays ``r + ε·d`` (``ε² = 0``).

What :class:`quatkit.Quaternion` is to :class:`quatkit.Rotation`, ``DualQuaternion`` is to
:class:`quatkit.RigidTransform`: any dual quaternion (not only unit ones), numpy
broadcasting, and the algebra. The layout is scipy's: 8 numbers, the real part then the
dual part, each ``[x, y, z, w]`` (``scalar_first=True`` reads and writes ``[w, x, y, z]``).
The unit dual quaternion of the motion ``x ↦ R·x + t`` is ``r + ε·½·(t, 0)·r``.

``+``, ``-`` and scalar multiples are numpy's element-wise arithmetic; products, norms,
inverses, exp, log and powers are ``_core.dq_*`` kernels.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Callable, Optional, TypeVar

import numpy as np
import numpy.typing as npt

from . import _core
from ._arrays import F32, F64, as_float_array, batch_index, contiguous
from ._messages import kernel_error
from ._typing import FloatArray

if TYPE_CHECKING:
    from .rigid_transform import RigidTransform

__all__ = ["DualQuaternion"]

_SWAP_IN = [1, 2, 3, 0, 5, 6, 7, 4]
_SWAP_OUT = [3, 0, 1, 2, 7, 4, 5, 6]


_T = TypeVar("_T")


def _run(fn: Callable[..., _T], shape: tuple[int, ...], *args: np.ndarray) -> _T:
    try:
        return fn(*args)
    except _core.KernelError as exc:
        raise kernel_error(exc, "dual_quat", shape) from None


class DualQuaternion:
    """Arrays of dual quaternions, shape ``(..., 8)`` in scipy's layout.

    Parameters
    ----------
    dual_quat : array_like, shape (..., 8)
        Real part then dual part, each ``[x, y, z, w]`` (copied).
    scalar_first : bool, optional
        Whether each part has its scalar first. Default False.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit import DualQuaternion, RigidTransform
    >>> tf = RigidTransform.from_translation([2.0, 0, 0])
    >>> dq = DualQuaternion.from_rigid_transform(tf)
    >>> np.asarray(dq)
    array([0., 0., 0., 1., 1., 0., 0., 0.])
    >>> (dq * dq).to_rigid_transform().translation
    array([4., 0., 0.])
    >>> dq.norm()
    array([1., 0.])
    """

    __slots__ = ("_d",)
    _d: FloatArray
    __array_priority__ = 20  # `2.0 * dq` and `array * dq` come to us, not to numpy

    def __init__(self, dual_quat: Any, *, scalar_first: bool = False):
        d = as_float_array(dual_quat, "dual_quat")
        if d.ndim == 0 or d.shape[-1] != 8:
            raise ValueError(f"Expected `dual_quat` to have shape (..., 8), got {d.shape}.")
        if not np.isfinite(d).all():
            bad = np.flatnonzero(~np.isfinite(d).all(axis=-1).reshape(-1))[0]
            where = np.unravel_index(bad, d.shape[:-1]) if d.ndim > 1 else ()
            raise ValueError(
                f"Found non-finite (NaN or inf) values in `dual_quat`. First at index "
                f"{tuple(int(i) for i in where)}."
            )
        d = d[..., _SWAP_IN] if scalar_first else np.array(d, copy=True)
        self._d = np.ascontiguousarray(d)

    @classmethod
    def _raw(cls, d: np.ndarray) -> DualQuaternion:
        out = cls.__new__(cls)
        out._d = d
        return out

    @staticmethod
    def from_rigid_transform(tf: RigidTransform) -> DualQuaternion:
        """The unit dual quaternions of rigid transforms.

        Parameters
        ----------
        tf : RigidTransform
            Poses of any batch shape.

        Returns
        -------
        DualQuaternion
            Unit dual quaternions, batch shape ``tf.shape``.

        Examples
        --------
        >>> from quatkit import DualQuaternion, RigidTransform
        >>> DualQuaternion.from_rigid_transform(RigidTransform.identity(2)).shape
        (2,)
        """
        from .rigid_transform import RigidTransform

        if not isinstance(tf, RigidTransform):
            raise TypeError(f"Expected a RigidTransform, got {type(tf)}.")
        return DualQuaternion._raw(tf.as_dual_quat())

    def to_rigid_transform(self) -> RigidTransform:
        """The rigid transforms of these dual quaternions, normalized first (unit real
        part, dual part orthogonal to it); a zero real part is an error.

        Returns
        -------
        RigidTransform

        Raises
        ------
        ValueError
            For a zero real part.

        Examples
        --------
        >>> from quatkit import DualQuaternion
        >>> DualQuaternion([0, 0, 0, 2.0, 1, 0, 0, 0]).to_rigid_transform().translation
        array([1., 0., 0.])
        """
        from .rigid_transform import RigidTransform

        p = _run(_core.pose_from_dual_quat, self.shape, self._d)
        return RigidTransform._from_pose(p)

    def as_array(self, *, scalar_first: bool = False) -> np.ndarray:
        """A copy of the (..., 8) array.

        Parameters
        ----------
        scalar_first : bool, optional
            Put each part's scalar first. Default False.

        Returns
        -------
        numpy.ndarray, shape (..., 8)

        Examples
        --------
        >>> from quatkit import DualQuaternion, RigidTransform, Rotation
        >>> tf = RigidTransform.from_components([1, 2, 3], Rotation.from_rotvec([0, 0, 1.0]))
        >>> d = DualQuaternion.from_rigid_transform(tf)
        >>> DualQuaternion([0, 0, 0, 1, 0, 0, 0, 0]).as_array(scalar_first=True)
        array([1., 0., 0., 0., 0., 0., 0., 0.])
        """
        return self._d[..., _SWAP_OUT] if scalar_first else self._d.copy()

    def __array__(
        self, dtype: Optional[npt.DTypeLike] = None, copy: Optional[bool] = None
    ) -> np.ndarray:
        if copy is False:
            raise ValueError("DualQuaternion cannot be viewed as an array without a copy")
        return self._d.astype(dtype) if dtype is not None else self._d.copy()

    @property
    def real(self) -> np.ndarray:
        """The real parts, shape (..., 4)."""
        return self._d[..., :4].copy()

    @property
    def dual(self) -> np.ndarray:
        """The dual parts, shape (..., 4)."""
        return self._d[..., 4:].copy()

    @property
    def shape(self) -> tuple[int, ...]:
        """The batch shape."""
        return self._d.shape[:-1]

    def __len__(self) -> int:
        if self._d.ndim == 1:
            raise TypeError("Single dual quaternion has no len")
        return int(self._d.shape[0])

    def __getitem__(self, indexer: Any) -> DualQuaternion:
        if self._d.ndim == 1:
            raise TypeError("Single dual quaternion is not subscriptable.")
        return DualQuaternion._raw(np.ascontiguousarray(self._d[batch_index(indexer, self.shape)]))

    def __repr__(self) -> str:
        return f"DualQuaternion({self._d!r})"

    # -- arithmetic ----------------------------------------------------------------------

    def _pair(self, other: DualQuaternion) -> tuple[np.ndarray, np.ndarray]:
        a, b = self._d, other._d
        if a.dtype != b.dtype:
            a, b = a.astype(F64), b.astype(F64)
        if a.shape != b.shape:
            shape = np.broadcast_shapes(a.shape[:-1], b.shape[:-1])
            a = np.ascontiguousarray(np.broadcast_to(a, shape + (8,)))
            b = np.ascontiguousarray(np.broadcast_to(b, shape + (8,)))
        return a, b

    def __mul__(self, other: Any) -> DualQuaternion:
        """Product ``a·b`` (``b`` applied first, for unit ones), or a scalar multiple."""
        if isinstance(other, DualQuaternion):
            a, b = self._pair(other)
            return DualQuaternion._raw(_core.dq_mul(a, b))
        s = np.asarray(other)
        if s.dtype.kind not in "fiub":
            return NotImplemented
        return DualQuaternion._raw(self._scaled(s))

    def _scaled(self, s: np.ndarray) -> np.ndarray:
        dtype = self._d.dtype if s.dtype != F64 or self._d.dtype == F64 else F64
        return np.ascontiguousarray(self._d * s.astype(dtype)[..., None])

    def __rmul__(self, other: Any) -> DualQuaternion:
        s = np.asarray(other)
        if s.dtype.kind not in "fiub":
            return NotImplemented
        return DualQuaternion._raw(self._scaled(s))

    def __truediv__(self, other: Any) -> DualQuaternion:
        s = np.asarray(other)
        if s.dtype.kind not in "fiub":
            return NotImplemented
        return DualQuaternion._raw(np.ascontiguousarray(self._d / s[..., None]))

    def __add__(self, other: Any) -> DualQuaternion:
        if not isinstance(other, DualQuaternion):
            return NotImplemented
        a, b = self._pair(other)
        return DualQuaternion._raw(a + b)

    def __sub__(self, other: Any) -> DualQuaternion:
        if not isinstance(other, DualQuaternion):
            return NotImplemented
        a, b = self._pair(other)
        return DualQuaternion._raw(a - b)

    def __neg__(self) -> DualQuaternion:
        return DualQuaternion._raw(-self._d)

    def __pow__(self, t: Any) -> DualQuaternion:
        """``exp(t·log(self))`` (``t`` a scalar or an array over the batch shape)."""
        tt = as_float_array(t, "t").astype(self._d.dtype, copy=False)
        if not np.isfinite(tt).all():
            raise ValueError("Found non-finite (NaN or inf) values in the exponent.")
        shape = np.broadcast_shapes(self.shape, tt.shape)
        d = self._d if self.shape in ((), shape) else np.broadcast_to(self._d, shape + (8,))
        t2 = tt.reshape(-1) if tt.ndim == 0 or tt.shape == shape else np.broadcast_to(tt, shape)
        out = np.empty(shape + (8,), self._d.dtype)
        try:
            _core.dq_pow(contiguous(np.asarray(d)), np.ascontiguousarray(t2).reshape(-1), out)
        except _core.KernelError as exc:
            raise kernel_error(exc, "dual_quat", shape) from None
        return DualQuaternion._raw(out)

    def conj(self) -> DualQuaternion:
        """Quaternion conjugate of both parts ``r* + ε·d*`` (the inverse of a unit one).

        Returns
        -------
        DualQuaternion

        Examples
        --------
        >>> from quatkit import DualQuaternion, RigidTransform, Rotation
        >>> tf = RigidTransform.from_components([1, 2, 3], Rotation.from_rotvec([0, 0, 1.0]))
        >>> d = DualQuaternion.from_rigid_transform(tf)
        >>> (d * d.conj()).normalized().as_array().round(12)
        array([0., 0., 0., 1., 0., 0., 0., 0.])
        """
        d = self._d.copy()
        d[..., [0, 1, 2, 4, 5, 6]] *= -1
        return DualQuaternion._raw(d)

    def dual_conj(self) -> DualQuaternion:
        """Dual conjugate ``r − ε·d``.

        Returns
        -------
        DualQuaternion

        Examples
        --------
        >>> from quatkit import DualQuaternion, RigidTransform, Rotation
        >>> tf = RigidTransform.from_components([1, 2, 3], Rotation.from_rotvec([0, 0, 1.0]))
        >>> d = DualQuaternion.from_rigid_transform(tf)
        >>> DualQuaternion([0, 0, 0, 1, 1, 0, 0, 0]).dual_conj().as_array()
        array([ 0.,  0.,  0.,  1., -1., -0., -0., -0.])
        """
        d = self._d.copy()
        d[..., 4:] *= -1
        return DualQuaternion._raw(d)

    def norm(self) -> np.ndarray:
        """The norm as the dual number ``|r| + ε·(r·d)/|r|``, shape (..., 2).

        Returns
        -------
        numpy.ndarray, shape (..., 2)
            Real and dual parts of the norm.

        Examples
        --------
        >>> from quatkit import DualQuaternion, RigidTransform, Rotation
        >>> tf = RigidTransform.from_components([1, 2, 3], Rotation.from_rotvec([0, 0, 1.0]))
        >>> d = DualQuaternion.from_rigid_transform(tf)
        >>> d.norm().round(12)
        array([1., 0.])
        """
        return _core.dq_norm(self._d)

    def normalized(self) -> DualQuaternion:
        """Unit dual quaternions of the same motions (error on a zero real part).

        Returns
        -------
        DualQuaternion

        Examples
        --------
        >>> from quatkit import DualQuaternion, RigidTransform, Rotation
        >>> tf = RigidTransform.from_components([1, 2, 3], Rotation.from_rotvec([0, 0, 1.0]))
        >>> d = DualQuaternion.from_rigid_transform(tf)
        >>> DualQuaternion(2 * d.as_array()).normalized().norm().round(12)
        array([1., 0.])
        """
        return DualQuaternion._raw(_run(_core.dq_normalize, self.shape, self._d))

    def inverse(self) -> DualQuaternion:
        """``r⁻¹ − ε·r⁻¹·d·r⁻¹`` (error on a zero real part).

        Returns
        -------
        DualQuaternion

        Examples
        --------
        >>> from quatkit import DualQuaternion, RigidTransform, Rotation
        >>> tf = RigidTransform.from_components([1, 2, 3], Rotation.from_rotvec([0, 0, 1.0]))
        >>> d = DualQuaternion.from_rigid_transform(tf)
        >>> (d * d.inverse()).as_array().round(12) + 0.0
        array([0., 0., 0., 1., 0., 0., 0., 0.])
        """
        return DualQuaternion._raw(_run(_core.dq_inverse, self.shape, self._d))

    def exp(self) -> DualQuaternion:
        """The exponential (of a pure one ``½(ω + ε·v)``: the screw motion ``(ω, v)``).

        Returns
        -------
        DualQuaternion

        Examples
        --------
        >>> import numpy as np
        >>> from quatkit import DualQuaternion, RigidTransform, Rotation
        >>> tf = RigidTransform.from_components([1, 2, 3], Rotation.from_rotvec([0, 0, 1.0]))
        >>> d = DualQuaternion.from_rigid_transform(tf)
        >>> bool(np.allclose(d.log().exp().as_array(), d.as_array()))
        True
        """
        try:
            return DualQuaternion._raw(_core.dq_exp(self._d))
        except _core.KernelError as exc:
            raise kernel_error(exc, None, self.shape) from None

    def log(self) -> DualQuaternion:
        """The principal logarithm (error on a zero real part).

        Returns
        -------
        DualQuaternion

        Examples
        --------
        >>> from quatkit import DualQuaternion, RigidTransform, Rotation
        >>> tf = RigidTransform.from_components([1, 2, 3], Rotation.from_rotvec([0, 0, 1.0]))
        >>> d = DualQuaternion.from_rigid_transform(tf)
        >>> d.log().as_array()[:4].round(12)       # half the rotation vector, real part 0
        array([0. , 0. , 0.5, 0. ])
        """
        return DualQuaternion._raw(_run(_core.dq_ln, self.shape, self._d))

    @property
    def dtype(self) -> np.dtype:
        """float32 or float64."""
        return F32 if self._d.dtype == F32 else F64
