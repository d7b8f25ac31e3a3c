"""Checked types: the hand-written ``_core.pyi`` against the compiled module (mypy's stubtest).

stubtest imports ``quatkit._core`` and compares every name, signature (parameter names, kinds
and defaults), ``__all__``, class and method of the built extension with the stub, so a
kernel added, renamed or re-parameterized in ``crates/quatkit-py`` without its stub fails
here. There is no allowlist: every difference stubtest can see is fixed in the stub.
"""

from __future__ import annotations

import subprocess
import sys


def test_core_stub_matches_the_compiled_module():
    run = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "quatkit._core"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    assert "Success: no issues found in 1 module" in run.stdout
