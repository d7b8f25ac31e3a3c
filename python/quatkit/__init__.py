"""quatkit: quaternions, rotations and rotation interpolation.

Notes
-----
The conventions, everywhere in the package:

- Quaternions are stored scalar-last, ``[x, y, z, w]`` (as scipy, glam, glTF, ROS);
  every function that takes or returns components has ``scalar_first=``.
- Hamilton product (``ij = k``); active rotations of column vectors; right-handed frames.
- Composition: ``q1 * q0`` applies ``q0`` first, then ``q1``.
- Radians everywhere, ``degrees=`` where angles cross the API.
- Matrices are numpy C-order ``(..., 3, 3)`` / ``(..., 4, 4)``; the OpenGL column-major
  layout is the explicit ``as_matrix4(opengl=True)``.
- Any batch shape ``(..., 4)`` with numpy broadcasting; a single rotation has shape ``()``.
- dtype is kept: float32 in, float32 out; float64 otherwise.
- Inputs are never mutated.

>>> import quatkit
>>> r = quatkit.Rotation.from_rotvec([0, 0, 1.0])
>>> float(r.magnitude())
1.0
"""

from . import interpolate, matrix
from ._simd import simd_level
from .continuity import sign_continuous
from .dual_quaternion import DualQuaternion
from .quaternion import Quaternion
from .rigid_transform import RigidTransform
from .rotation import Rotation
from .rotation2d import Rotation2D
from .rotation_splines import RotationSpline, Slerp
from .sclerp import sclerp
from .skinning import blend, skin
from .slerp import lerp, nlerp, slerp, slerp_nd

__all__ = [
    "DualQuaternion",
    "Quaternion",
    "RigidTransform",
    "Rotation",
    "Rotation2D",
    "RotationSpline",
    "Slerp",
    "lerp",
    "nlerp",
    "slerp",
    "slerp_nd",
    "sclerp",
    "blend",
    "skin",
    "sign_continuous",
    "interpolate",
    "matrix",
    "simd_level",
    "__version__",
]


def __getattr__(name: str) -> str:
    """``quatkit.__version__``: the installed distribution's version, read from its metadata
    on first use (so ``import quatkit`` does not pay for ``importlib.metadata``). It is the
    crate's version: pyproject.toml takes it from Cargo.toml. A source tree on ``sys.path``
    without an install falls back to the version compiled into the extension.

    >>> import importlib.metadata, quatkit
    >>> quatkit.__version__ == importlib.metadata.version("quatkit")
    True
    """
    if name != "__version__":
        raise AttributeError(f"module 'quatkit' has no attribute {name!r}")
    from importlib.metadata import PackageNotFoundError, version

    try:
        value = version("quatkit")
    except PackageNotFoundError:
        from ._core import __version__ as value
    globals()["__version__"] = value
    return value
