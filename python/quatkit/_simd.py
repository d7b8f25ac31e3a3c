"""The SIMD level of the compiled kernels, and how to lower it."""

from . import _core


def simd_level(detected: bool = False) -> str:
    """The SIMD instruction level quatkit's lane kernels run at.

    The compiled kernels are built three times, for AVX-512 (F, VL, DQ with FMA), for AVX2
    with FMA and for the portable baseline, and the best build the CPU supports runs. The
    environment variable ``QUATKIT_SIMD`` lowers the choice: ``avx2`` forces the AVX2 build
    on an AVX-512 machine, ``baseline`` the portable one, ``avx512`` or ``auto`` (or unset)
    leave the CPU's best. It is read once, the first time a kernel runs, so set it before
    the process starts (or before importing quatkit). A level above what the CPU supports
    falls back to the CPU's best. Any other value is a warning, not an error: one line on
    standard error (``quatkit: warning: QUATKIT_SIMD=... is not one of ...``) and the CPU's
    best level is used.

    Parameters
    ----------
    detected : bool, optional
        If True, return the best level the CPU supports, ignoring ``QUATKIT_SIMD``.

    Returns
    -------
    str
        ``"avx512"``, ``"avx2"`` or ``"baseline"``.

    Examples
    --------
    >>> import quatkit
    >>> quatkit.simd_level() in ("avx512", "avx2", "baseline")
    True
    >>> order = ["baseline", "avx2", "avx512"]
    >>> order.index(quatkit.simd_level()) <= order.index(quatkit.simd_level(detected=True))
    True
    """
    return _core.simd_detected() if detected else _core.simd_level()
