"""Matrix animation: polar decomposition and the interpolation of general matrices.

A keyframe matrix that scales or shears cannot be slerped, and interpolating its entries
distorts (the lecture's "direct shear interpolation": the shape collapses and the volume
dips between the keys). Shoemake & Duff (1992) split ``M = Q S`` into a rotation (with a
possible reflection) and a symmetric stretch, and interpolate them separately.

- :func:`polar` — ``M = Q S`` for any batch of 3x3 matrices (scaled Newton, SVD for singular);
- :func:`nearest_rotation` — the closest rotation (orthogonal Procrustes), for drifted matrices;
- :func:`decompose_affine` / :func:`compose_affine` — ``A = T F R U K U^T``;
- :class:`AffineInterpolator` — decomposed interpolation of 4x4 (or 3x4) affine keyframes;
- :func:`interpolate_direct` — element-wise interpolation, for comparison.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _core
from ._arrays import as_float_array, contiguous, kernel
from ._messages import position
from .rotation import Rotation

__all__ = [
    "PolarResult",
    "polar",
    "nearest_rotation",
    "AffineParts",
    "decompose_affine",
    "compose_affine",
    "AffineInterpolator",
    "interpolate_direct",
]


def _matrices3(m: Any, name: str = "M") -> np.ndarray:
    a = as_float_array(m, name)
    if a.ndim < 2 or a.shape[-2:] != (3, 3):
        raise ValueError(f"Expected `{name}` of shape (..., 3, 3), got {a.shape}.")
    return a


@dataclass(frozen=True)
class PolarResult:
    """``M = Q @ S``: ``Q`` orthogonal (a rotation with ``rotation_only``), ``S`` symmetric;
    ``iterations`` counts the scaled Newton steps per matrix (0 where the SVD path for
    singular or extremely ill-conditioned matrices was used).

    Parameters
    ----------
    Q : numpy.ndarray, shape (..., 3, 3)
        The orthogonal factor.
    S : numpy.ndarray, shape (..., 3, 3)
        The symmetric factor.
    iterations : numpy.ndarray of int
        Newton steps per matrix.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit.matrix import polar
    >>> Q, S = polar(np.diag([1.0, 2.0, 3.0]))
    >>> np.diag(S)
    array([1., 2., 3.])
    """

    Q: np.ndarray
    S: np.ndarray
    iterations: np.ndarray

    def __iter__(self) -> Iterator[np.ndarray]:
        return iter((self.Q, self.S))


def polar(M: Any, *, rotation_only: bool = False, method: str = "svd") -> PolarResult:
    """Polar decomposition ``M = Q S`` of 3x3 matrices (any batch shape).

    ``method="svd"`` (default): a one-sided Jacobi SVD ``M = U Sigma V^T``, ``Q = U V^T``,
    ``S = V Sigma V^T`` — backward stable, ``|Q S - M| / |M|`` at a few eps for every
    condition number, and natural for singular matrices (rank 2, 1, 0; then ``Q`` is one
    valid choice, not unique). ``method="newton"``: the lecture's iteration
    ``Q <- (Q + Q^-T)/2`` with Higham's (1986) scaling; ``iterations`` then counts its steps
    (at most 8 up to condition number 1e12) — fast to converge, but its reconstruction error
    grows with the condition number (worst of 200 random matrices: 1.8, 2.3, 54 eps at
    1, 1e3, 1e6 and 6.5e4 to 2.8e7 eps at 1e12; the SVD: at most 9.3 eps).

    Reflections: with ``det M < 0``, ``Q`` carries the reflection (``det Q = -1``) and ``S``
    is positive semidefinite — the true polar decomposition. ``rotation_only=True`` instead
    returns the nearest proper rotation ``R = Q (I - 2 v v^T)`` (``v`` the eigenvector of
    ``S``'s smallest eigenvalue) and ``S' = R^T M``, which is symmetric with that eigenvalue
    negated: ``M = R S'`` still holds.

    Parameters
    ----------
    M : array_like, shape (..., 3, 3)
        Finite matrices.
    rotation_only : bool, optional
        Make ``Q`` a proper rotation (det +1) also for matrices with a reflection.
        Default False.
    method : {"svd", "newton"}, optional

    Returns
    -------
    PolarResult
        Fields ``Q``, ``S`` (shape of ``M``) and ``iterations``; unpacks as ``Q, S``.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit.matrix import polar
    >>> M = np.array([[2.0, 1, 0], [0, 1, 0], [0, 0, 3]])
    >>> Q, S = polar(M)
    >>> bool(np.allclose(Q @ S, M) and np.allclose(Q.T @ Q, np.eye(3)))
    True
    """
    if method not in ("svd", "newton"):
        raise ValueError(f"`method` must be 'svd' or 'newton', got {method!r}")
    m = _matrices3(M)
    batch = m.shape[:-2]
    q = np.empty(m.shape, m.dtype)
    s = np.empty(m.shape, m.dtype)
    it = np.empty(batch, np.uintp)
    kernel(
        _core.polar,
        contiguous(m).reshape(-1, 9),
        bool(rotation_only),
        method == "newton",
        q.reshape(-1, 9),
        s.reshape(-1, 9),
        it.reshape(-1),
        batch_shape=batch,
        subject="M",
    )
    return PolarResult(q, s, it.astype(np.intp))


def nearest_rotation(M: Any) -> np.ndarray:
    """The rotation matrices closest to ``M`` in the Frobenius norm (orthogonal Procrustes:
    ``U diag(1, 1, det(U V^T)) V^T``), for orthonormalizing drifted matrices.

    Works for any finite non-zero matrix, including reflections (then the result is the
    nearest proper rotation). Computed as the top eigenvector of Bar-Itzhack's symmetric 4x4
    matrix.

    Parameters
    ----------
    M : array_like, shape (..., 3, 3)
        Finite, non-zero matrices.

    Returns
    -------
    numpy.ndarray, shape (..., 3, 3)
        Rotation matrices in the dtype of ``M``.

    Raises
    ------
    ValueError
        For non-finite entries or a zero matrix.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit.matrix import nearest_rotation
    >>> R = nearest_rotation(np.eye(3) + 1e-3 * np.arange(9.0).reshape(3, 3))
    >>> bool(np.allclose(R @ R.T, np.eye(3)) and np.isclose(np.linalg.det(R), 1))
    True
    """
    m = _matrices3(M)
    out = np.empty(m.shape, m.dtype)
    kernel(
        _core.nearest_rotation,
        contiguous(m).reshape(-1, 9),
        out.reshape(-1, 9),
        batch_shape=m.shape[:-2],
        subject="M",
    )
    return out


@dataclass(frozen=True)
class AffineParts:
    """``A = T F R U K U^T`` for a batch of shape ``shape``: translations ``t`` (..., 3),
    signs ``f`` (...,) (-1 for a reflection), rotations ``r`` and stretch rotations ``u`` as
    quaternions (..., 4) scalar last, scale factors ``k`` (..., 3).

    Parameters
    ----------
    t : numpy.ndarray, shape (..., 3)
        Translations.
    f : numpy.ndarray, shape (...,)
        ``+1``, or ``-1`` for a reflection.
    r : numpy.ndarray, shape (..., 4)
        Rotations as quaternions, scalar last.
    u : numpy.ndarray, shape (..., 4)
        Stretch rotations as quaternions, scalar last.
    k : numpy.ndarray, shape (..., 3)
        Scale factors along the stretch axes.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit.matrix import decompose_affine
    >>> parts = decompose_affine(np.diag([2.0, 3.0, 4.0, 1.0]))
    >>> parts.k, parts.f
    (array([2., 3., 4.]), array(1.))
    """

    t: np.ndarray
    f: np.ndarray
    r: np.ndarray
    u: np.ndarray
    k: np.ndarray

    @property
    def rotation(self) -> Rotation:
        """``R`` as a Rotation."""
        return Rotation.from_quat(self.r)

    @property
    def stretch(self) -> np.ndarray:
        """``S = U diag(K) U^T``, shape (..., 3, 3)."""
        u = Rotation.from_quat(self.u).as_matrix()
        # numpy's stubs type einsum's result as Any; here it is the float array of ``u``.
        s: np.ndarray = np.einsum("...ij,...j,...kj->...ik", u, self.k, u)
        return s


def _affine_input(A: Any) -> tuple[np.ndarray, np.ndarray, tuple[int, ...]]:
    a = as_float_array(A, "A")
    if a.ndim < 2 or a.shape[-1] != 4 or a.shape[-2] not in (3, 4):
        raise ValueError(
            f"Expected affine matrices of shape (..., 4, 4) or (..., 3, 4), got {a.shape}."
        )
    batch = a.shape[:-2]
    if not np.all(np.isfinite(a)):
        bad = np.argwhere(~np.all(np.isfinite(a.reshape(-1, a.shape[-2] * 4)), axis=1))[0, 0]
        pos = position(bad, batch)
        raise ValueError(f"Found non-finite (NaN or inf) values in affine matrix {pos}.")
    if a.shape[-2] == 4:
        last = a[..., 3, :].reshape(-1, 4)
        expected = np.array([0, 0, 0, 1], a.dtype)
        tol = 64 * np.finfo(a.dtype).eps
        bad = np.flatnonzero(np.max(np.abs(last - expected), axis=1) > tol)
        if bad.size:
            pos = position(bad[0], batch)
            raise ValueError(
                f"Affine matrix {pos} has a perspective (non-affine) last row "
                f"{last[bad[0]].tolist()}; expected [0, 0, 0, 1]."
            )
    m = contiguous(a[..., :3, :3]).reshape(-1, 9)
    t = contiguous(a[..., :3, 3]).reshape(-1, 3)
    return m, t, batch


def decompose_affine(A: Any) -> AffineParts:
    """Decompose affine matrices ``A = T F R U K U^T`` (Shoemake & Duff 1992).

    ``T`` translation, ``F = +-1`` the sign that carries a reflection, ``R`` rotation, ``U``
    stretch rotation and ``K`` scale factors. For a sequence (leading axis), each ``U`` is
    "snuggled" towards the previous key's: of the 24 equivalent choices (axis permutations
    and sign flips, with ``K`` permuted to match) the closest is taken, so interpolating
    consecutive stretches does not spin when their axes swap order.

    Parameters
    ----------
    A : array_like, shape (..., 4, 4) or (..., 3, 4)
        Affine matrices (a 4x4 last row must be ``[0, 0, 0, 1]``).

    Returns
    -------
    AffineParts
        The parts, batch shape ``A.shape[:-2]``.

    See Also
    --------
    compose_affine : The matrices of given parts.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit.matrix import compose_affine, decompose_affine
    >>> A = np.array([[0, -2, 0, 1], [1, 0, 0, 2], [0, 0, 3, 3], [0, 0, 0, 1.0]])
    >>> parts = decompose_affine(A)
    >>> np.sort(parts.k).round(12)
    array([1., 2., 3.])
    >>> bool(np.allclose(compose_affine(parts), A))
    True
    """
    m, t, batch = _affine_input(A)
    n = m.shape[0]
    dtype = m.dtype
    outs = (
        np.empty((n, 3), dtype),
        np.empty(n, dtype),
        np.empty((n, 4), dtype),
        np.empty((n, 4), dtype),
        np.empty((n, 3), dtype),
    )
    kernel(
        _core.decompose_affine,
        m,
        t,
        outs,
        batch_shape=batch or (1,),
        subject="A",
    )
    tt, f, r, u, k = outs
    return AffineParts(
        tt.reshape(batch + (3,)),
        f.reshape(batch),
        r.reshape(batch + (4,)),
        u.reshape(batch + (4,)),
        k.reshape(batch + (3,)),
    )


def compose_affine(parts: AffineParts) -> np.ndarray:
    """4x4 affine matrices ``T F R U K U^T`` from their parts (inverse of decompose_affine).

    Parameters
    ----------
    parts : AffineParts
        Parts of one batch shape (``r`` and ``u`` are normalized).

    Returns
    -------
    numpy.ndarray, shape (..., 4, 4)

    See Also
    --------
    decompose_affine : The parts of given matrices.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit.matrix import compose_affine, decompose_affine
    >>> A = np.array([[0, -2, 0, 1], [1, 0, 0, 2], [0, 0, 3, 3], [0, 0, 0, 1.0]])
    >>> bool(np.allclose(compose_affine(decompose_affine(A)), A))
    True
    """
    t = as_float_array(parts.t, "t")
    dtype = t.dtype
    batch = t.shape[:-1]
    arrays = [
        contiguous(np.broadcast_to(as_float_array(x, n, dtype=dtype), batch + s)).reshape((-1,) + s)
        for x, n, s in (
            (parts.t, "t", (3,)),
            (parts.f, "f", ()),
            (parts.r, "r", (4,)),
            (parts.u, "u", (4,)),
            (parts.k, "k", (3,)),
        )
    ]
    out = np.empty(batch + (4, 4), dtype)
    kernel(
        _core.compose_affine,
        tuple(arrays),
        out.reshape(-1, 16),
        batch_shape=batch or (1,),
        subject="affine parts",
    )
    return out


def _lerp_keys(times: np.ndarray, values: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Piecewise-linear interpolation of ``values`` (n, ...) at ``t`` (clamped at the ends)."""
    flat = values.reshape(len(times), -1)
    i = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
    u = np.clip((t - times[i]) / (times[i + 1] - times[i]), 0, 1)[..., None]
    # Indexing with the integer array ``i`` is typed Any by numpy's stubs: a float array here.
    out: np.ndarray = flat[i] * (1 - u) + flat[i + 1] * u
    return out.reshape(t.shape + values.shape[1:])


_ROTATION_METHODS = {
    "slerp": "PiecewiseSlerp",
    "catmull-rom": "CatmullRom",
    "squad": "Squad",
    "kochanek-bartels": "KochanekBartels",
    "min-accel": "MinimumAccelerationSpline",
    "bspline": "CumulativeBSpline",
}


class AffineInterpolator:
    """Decomposed interpolation of affine keyframes (Shoemake & Duff 1992).

    Each key is split into ``T F R U K U^T`` (with snuggling along the sequence). Then ``T``
    is interpolated linearly, ``R`` with slerp or any spline of :mod:`quatkit.interpolate`,
    and the stretch either linearly as the symmetric matrix ``S`` (``stretch="linear"``) or
    through its parts (``stretch="decomposed"``: ``U`` by slerp, ``K`` linearly or, with
    ``scale="log"``, log-linearly). Results are 4x4 matrices.

    Parameters
    ----------
    times : array_like, shape (n,)
        Strictly increasing key times.
    matrices : array_like, shape (n, 4, 4) or (n, 3, 4)
        The affine keys.
    rotation : str, optional
        ``"slerp"`` (default), ``"catmull-rom"``, ``"squad"``, ``"kochanek-bartels"``,
        ``"min-accel"`` or ``"bspline"``.
    stretch : {"linear", "decomposed"}, optional
        Interpolate the symmetric stretch matrix linearly (default) or through its parts.
    scale : {"linear", "log"}, optional
        How ``K`` is interpolated with ``stretch="decomposed"``.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit.matrix import AffineInterpolator
    >>> A0 = np.eye(4)
    >>> A1 = np.array([[0, -1, 0, 0], [2, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    >>> mid = AffineInterpolator([0, 1], [A0, A1])(0.5)
    >>> bool(np.linalg.det(mid[:3, :3]) > 0)
    True
    """

    def __init__(
        self,
        times: Any,
        matrices: Any,
        *,
        rotation: str = "slerp",
        stretch: str = "linear",
        scale: str = "linear",
    ):
        from . import interpolate
        from .rotation_splines import key_times

        if rotation not in _ROTATION_METHODS:
            raise ValueError(
                f"`rotation` must be one of {sorted(_ROTATION_METHODS)}, got {rotation!r}"
            )
        if stretch not in ("linear", "decomposed"):
            raise ValueError(f"`stretch` must be 'linear' or 'decomposed', got {stretch!r}")
        if scale not in ("linear", "log"):
            raise ValueError(f"`scale` must be 'linear' or 'log', got {scale!r}")
        a = as_float_array(matrices, "matrices")
        if a.ndim != 3:
            raise ValueError(f"Expected matrices of shape (n, 4, 4) or (n, 3, 4), got {a.shape}.")
        # float32 keys with times float32 cannot hold (1.7e9 + arange): all in float64, the
        # result float32 (as Slerp and RotationSpline do)
        t, wide = key_times(times, a.dtype)
        self._out_dtype = a.dtype
        if wide:
            a = a.astype(np.float64)
        parts = decompose_affine(a)
        if t.ndim != 1 or len(t) != len(a):
            raise ValueError(f"Expected {len(a)} times for {len(a)} matrices, got shape {t.shape}.")
        flips = np.flatnonzero(parts.f[1:] != parts.f[:-1])
        if flips.size:
            i = flips[0]
            raise ValueError(
                f"The reflection sign changes between keys {i} and {i + 1} (det changes sign): "
                "such keys cannot be interpolated continuously."
            )
        if scale == "log" and np.any(parts.k <= 0):
            raise ValueError(
                "scale='log' needs positive scale factors (a singular key has a zero one)."
            )
        cls = getattr(interpolate, _ROTATION_METHODS[rotation])
        self.times = t
        self.parts = parts
        self._rotation = cls(t, Rotation.from_quat(parts.r))
        self._u = interpolate.PiecewiseSlerp(t, Rotation.from_quat(parts.u))
        self._stretch_mode, self._scale_mode = stretch, scale
        self._s = parts.stretch

    def __call__(self, t: Any) -> np.ndarray:
        """Interpolated 4x4 matrices at times ``t`` (any shape), clamped at the ends.

        Parameters
        ----------
        t : float or array_like
            Times.

        Returns
        -------
        numpy.ndarray, shape (..., 4, 4)

        Raises
        ------
        ValueError
            For non-finite times.

        Examples
        --------
        >>> import numpy as np
        >>> from quatkit.matrix import AffineInterpolator
        >>> A1 = np.diag([2.0, 2.0, 2.0, 1.0])
        >>> AffineInterpolator([0, 1], [np.eye(4), A1])([0.5, 3.0])[:, 0, 0]
        array([1.5, 2. ])
        """
        tt = as_float_array(t, "t", dtype=self.times.dtype)
        if not np.all(np.isfinite(tt)):
            raise ValueError("Found non-finite values in `t`.")
        trans = _lerp_keys(self.times, self.parts.t, tt)
        rot = self._rotation(tt).as_matrix()
        if self._stretch_mode == "linear":
            s = _lerp_keys(self.times, self._s, tt)
        else:
            u = self._u(tt).as_matrix()
            k = self.parts.k
            k = (
                np.exp(_lerp_keys(self.times, np.log(k), tt))
                if self._scale_mode == "log"
                else _lerp_keys(self.times, k, tt)
            )
            s = np.einsum("...ij,...j,...kj->...ik", u, k, u)
        out = np.zeros(tt.shape + (4, 4), getattr(self, "_out_dtype", self.times.dtype))
        out[..., :3, :3] = self.parts.f[0] * rot @ s
        out[..., :3, 3] = trans
        out[..., 3, 3] = 1
        return out


def interpolate_direct(times: Any, matrices: Any, t: Any) -> np.ndarray:
    """Element-wise piecewise-linear interpolation of matrices: the naive method the
    decomposed interpolation is compared with (it distorts shape and volume in between).

    Parameters
    ----------
    times : array_like, shape (n,)
        Strictly increasing key times, ``n >= 2``.
    matrices : array_like, shape (n, ...)
        One matrix (any shape) per key.
    t : float or array_like
        Times; clamped to the key range.

    Returns
    -------
    numpy.ndarray
        Shape ``numpy.shape(t) + matrices.shape[1:]``.

    Raises
    ------
    ValueError
        For fewer than 2 keys, non-finite values or times not increasing.

    Examples
    --------
    >>> import numpy as np
    >>> from quatkit.matrix import interpolate_direct
    >>> R90 = np.array([[0, -1.0], [1, 0]])
    >>> interpolate_direct([0, 1], [np.eye(2), R90], 0.5)   # not a rotation any more
    array([[ 0.5, -0.5],
           [ 0.5,  0.5]])
    """
    m = as_float_array(matrices, "matrices")
    tk = as_float_array(times, "times", dtype=m.dtype)
    if tk.ndim != 1 or len(tk) != len(m) or len(tk) < 2:
        raise ValueError("Expected at least 2 matrices and one time per matrix.")
    # NaN times compared false in the order check and gave NaN matrices
    for name, v in (("times", tk), ("matrices", m)):
        bad = np.flatnonzero(~np.isfinite(v.reshape(len(v), -1)).all(axis=1))
        if bad.size:
            raise ValueError(f"Found non-finite values in `{name}`. First at index {int(bad[0])}.")
    if np.any(np.diff(tk) <= 0):
        raise ValueError("Times must be in strictly increasing order.")
    tt = as_float_array(t, "t", dtype=m.dtype)
    bad = np.flatnonzero(~np.isfinite(tt.reshape(-1)))
    if bad.size:
        pos = np.unravel_index(int(bad[0]), tt.shape) if tt.ndim else ()
        where = f" First at index {tuple(int(i) for i in pos)}." if tt.ndim else ""
        raise ValueError(f"Found non-finite values in `t`.{where}")
    return _lerp_keys(tk, m, tt)
