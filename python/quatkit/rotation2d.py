"""``quatkit.Rotation2D``: rotations of the plane as unit complex numbers.

The lecture's warm-up: an orientation in 2D is a point ``e^{iφ}`` on the unit circle;
composition is complex multiplication and slerp slides the point along the circle at
constant speed. numpy's complex dtype is exactly this number system, so the class is a thin
layer over a complex array (no kernel is needed for one complex multiply).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ._arrays import as_float_array
from ._typing import ComplexArray, FloatArray

__all__ = ["Rotation2D"]


class Rotation2D:
    """An array of 2D rotations, stored as unit complex numbers ``cos φ + i sin φ``.

    Parameters
    ----------
    z : array_like of complex
        Non-zero complex numbers (or reals); each is divided by its modulus. complex64 and
        float32 give complex64, everything else complex128.

    Raises
    ------
    TypeError
        For input that is not numeric.
    ValueError
        For non-finite or zero numbers.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit import Rotation2D
    >>> r = Rotation2D.from_angle(np.pi / 2)
    >>> r.apply([1.0, 0.0]).round(12)
    array([0., 1.])
    >>> float((r * r).angle().round(12))
    3.14159265359
    """

    __slots__ = ("_z",)
    _z: ComplexArray

    def __init__(self, z: npt.ArrayLike) -> None:
        arr = np.asarray(z)
        if arr.dtype.kind not in "fiuc":
            raise TypeError(f"Expected complex numbers, got dtype {arr.dtype}")
        arr = arr.astype(np.complex64 if arr.dtype in (np.complex64, np.float32) else np.complex128)
        mag = np.abs(arr)
        if not np.all(np.isfinite(arr)):
            raise ValueError("Found non-finite values in the complex numbers.")
        if np.any(mag == 0):
            raise ValueError("Found zero complex numbers: they have no angle.")
        self._z = arr / mag

    @classmethod
    def from_angle(cls, angle: npt.ArrayLike, degrees: bool = False) -> Rotation2D:
        """Counter-clockwise rotation by ``angle`` (radians unless ``degrees``).

        Parameters
        ----------
        angle : float or array_like
            Angles; any shape (the batch shape).
        degrees : bool, optional
            Whether the angles are in degrees. Default False.

        Returns
        -------
        Rotation2D

        Raises
        ------
        ValueError
            For non-finite angles.

        Examples
        --------
        >>> import numpy as np
        >>> from quatkit import Rotation2D
        >>> Rotation2D.from_angle([90, 180], degrees=True).as_complex().round(12)
        array([ 0.+1.j, -1.+0.j])
        """
        a = as_float_array(angle, "angle")
        if not np.all(np.isfinite(a)):
            raise ValueError("Found non-finite values in `angle`.")
        a = np.deg2rad(a) if degrees else a
        return cls(np.cos(a) + 1j * np.sin(a))

    @classmethod
    def identity(cls, shape: int | tuple[int, ...] = ()) -> Rotation2D:
        """Identity rotations of the given batch shape.

        Parameters
        ----------
        shape : int or tuple of ints, optional
            Batch shape. Default ``()``: a single rotation.

        Returns
        -------
        Rotation2D

        Examples
        --------
        >>> import numpy as np
        >>> from quatkit import Rotation2D
        >>> Rotation2D.identity(3).angle()
        array([0., 0., 0.])
        """
        return cls(np.ones(shape, dtype=np.complex128))

    @property
    def shape(self) -> tuple[int, ...]:
        """Batch shape."""
        return self._z.shape

    def angle(self, degrees: bool = False) -> FloatArray:
        """Angles in ``(-pi, pi]``.

        Parameters
        ----------
        degrees : bool, optional
            Return degrees. Default False.

        Returns
        -------
        numpy.ndarray
            Shape ``self.shape``.

        Examples
        --------
        >>> import numpy as np
        >>> from quatkit import Rotation2D
        >>> float(Rotation2D(1j).angle(degrees=True))
        90.0
        """
        a = np.angle(self._z)
        return np.rad2deg(a) if degrees else a

    def as_complex(self) -> ComplexArray:
        """The unit complex numbers.

        Returns
        -------
        numpy.ndarray of complex
            A copy, shape ``self.shape``.

        Examples
        --------
        >>> import numpy as np
        >>> from quatkit import Rotation2D
        >>> Rotation2D([2.0, -3j]).as_complex()
        array([ 1.+0.j, -0.-1.j])
        """
        return self._z.copy()

    def as_matrix(self) -> FloatArray:
        """2x2 rotation matrices, shape (..., 2, 2).

        Returns
        -------
        numpy.ndarray, shape (..., 2, 2)

        Examples
        --------
        >>> import numpy as np
        >>> from quatkit import Rotation2D
        >>> Rotation2D(1j).as_matrix().round(12)
        array([[ 0., -1.],
               [ 1.,  0.]])
        """
        c, s = self._z.real, self._z.imag
        return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)

    def inv(self) -> Rotation2D:
        """Inverse rotations (complex conjugates).

        Returns
        -------
        Rotation2D

        Examples
        --------
        >>> import numpy as np
        >>> from quatkit import Rotation2D
        >>> float(Rotation2D.from_angle(0.3).inv().angle())
        -0.3
        """
        return Rotation2D(np.conj(self._z))

    def __mul__(self, other: Rotation2D) -> Rotation2D:
        """Composition: angles add."""
        if not isinstance(other, Rotation2D):
            return NotImplemented
        return Rotation2D(self._z * other._z)

    def apply(self, vectors: npt.ArrayLike) -> FloatArray:
        """Rotate 2D vectors, shape (..., 2).

        Parameters
        ----------
        vectors : array_like, shape (..., 2)
            Vectors; they broadcast against the rotations.

        Returns
        -------
        numpy.ndarray, shape (..., 2)
            In the dtype of ``vectors``.

        Raises
        ------
        ValueError
            For a trailing dimension other than 2 or non-finite vectors.

        Examples
        --------
        >>> import numpy as np
        >>> from quatkit import Rotation2D
        >>> Rotation2D(1j).apply([[1.0, 0.0], [0.0, 1.0]]).round(12)
        array([[ 0.,  1.],
               [-1.,  0.]])
        """
        v = as_float_array(vectors, "vectors")
        if v.ndim == 0 or v.shape[-1] != 2:
            raise ValueError(f"Expected vectors of shape (..., 2), got {v.shape}.")
        if not np.all(np.isfinite(v)):
            raise ValueError("Found non-finite values in `vectors`.")
        w = self._z * (v[..., 0] + 1j * v[..., 1])
        return np.stack([w.real, w.imag], -1).astype(v.dtype, copy=False)

    def slerp(self, other: Rotation2D, t: npt.ArrayLike) -> Rotation2D:
        """Constant-speed interpolation along the shorter arc of the circle.

        ``z0 * (z1 / z0)^t``, with the angle difference from ``np.angle`` in ``(-pi, pi]``.

        Parameters
        ----------
        other : Rotation2D
            Rotations at ``t = 1``.
        t : float or array_like
            Interpolation parameters; they broadcast against the rotations.

        Returns
        -------
        Rotation2D

        Raises
        ------
        ValueError
            For non-finite ``t``.

        Examples
        --------
        >>> from quatkit import Rotation2D
        >>> a, b = Rotation2D.from_angle(0.2), Rotation2D.from_angle(1.0)
        >>> float(a.slerp(b, 0.5).angle().round(12))
        0.6
        """
        tt = as_float_array(t, "t")
        if not np.all(np.isfinite(tt)):
            raise ValueError("Found non-finite values in `t`.")
        delta = np.angle(other._z * np.conj(self._z))
        return Rotation2D(self._z * np.exp(1j * tt * delta))

    def __repr__(self) -> str:
        return f"Rotation2D.from_angle({np.array2string(self.angle(), separator=', ')})"
