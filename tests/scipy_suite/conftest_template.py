"""conftest.py of the temporary folder where tests/test_scipy_suite.py runs scipy's own
rotation tests against quatkit (copied there by the harness; never collected in place).

scipy's ``conftest`` supplies the ``xp`` fixture (numpy only: SCIPY_ARRAY_API is unset) and
the ``skip_xp_backends``/``xfail_xp_backends`` markers. The test files build their marks with
``make_xp_pytest_marks(Rotation.as_quat, ...)``, which looks each function up in scipy's
capability table keyed by scipy's own functions; after the import rewrite those are
quatkit's functions, so each quatkit function gets the entry of the scipy function with the
same qualified name.
"""

from __future__ import annotations

import inspect

from scipy._lib._array_api import xp_capabilities_table
from scipy.conftest import *  # noqa: F403  (fixtures, markers, hypothesis profiles)
from scipy.spatial import transform as _scipy_transform

import quatkit

_CLASSES = ("Rotation", "Slerp", "RotationSpline")


def _register() -> None:
    for func, caps in list(xp_capabilities_table.items()):
        parts = getattr(func, "__qualname__", "").split(".")
        if len(parts) != 2 or parts[0] not in _CLASSES:
            continue
        cls = getattr(quatkit, parts[0])
        ours = inspect.getattr_static(cls, parts[1], None)
        if ours is None:
            continue
        # The tests pass `Rotation.from_quat` (a bound classmethod or a plain function from a
        # staticmethod) and `Rotation.as_quat` (a function): register what attribute access
        # gives, and the underlying function too.
        xp_capabilities_table[getattr(cls, parts[1])] = caps
        inner = getattr(ours, "__func__", ours)
        if callable(inner):
            xp_capabilities_table[inner] = caps
    for name in _CLASSES:
        scipy_cls = getattr(_scipy_transform, name)
        if scipy_cls in xp_capabilities_table:
            xp_capabilities_table[getattr(quatkit, name)] = xp_capabilities_table[scipy_cls]


_register()
