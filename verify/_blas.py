"""Run the boundary-value solver's linear algebra with one BLAS thread.

The solver factors many small dense matrices (collocation Jacobians of
100-1700 unknowns), in the audit, the scenes and the transitions command.  On a shared two-core machine a multithreaded OpenBLAS makes
these far slower, not faster: measured on this machine at load average 5.6,
LU of a 256 x 256 matrix took 0.25 s with the default threads and 1.3 ms with
one (760 x 760: 0.41 s against 22 ms).  :func:`single_blas_thread` sets the
thread count of every OpenBLAS loaded in the process (NumPy and SciPy each
bundle one) through its C API, as ``threadpoolctl`` does (used when it is
installed), and restores it afterwards.
"""

from __future__ import annotations

import ctypes
import os
from contextlib import contextmanager

__all__ = ["single_blas_thread"]

# (getter, setter) pairs of the OpenBLAS builds NumPy and SciPy ship, and of a plain OpenBLAS
_API = (("scipy_openblas_get_num_threads64_", "scipy_openblas_set_num_threads64_"),
        ("scipy_openblas_get_num_threads", "scipy_openblas_set_num_threads"),
        ("openblas_get_num_threads", "openblas_set_num_threads"))


def _openblas_handles():
    try:
        with open("/proc/self/maps") as fh:
            paths = sorted({ln.split()[-1] for ln in fh if "openblas" in ln.lower() and ln.split()[-1].startswith("/")})
    except OSError:
        return []
    out = []
    for p in paths:
        try:
            lib = ctypes.CDLL(p)
        except OSError:
            continue
        for get, set_ in _API:
            if hasattr(lib, get) and hasattr(lib, set_):
                g, s = getattr(lib, get), getattr(lib, set_)
                g.restype = ctypes.c_int
                s.argtypes = [ctypes.c_int]
                out.append((g, s))
                break
    return out


@contextmanager
def single_blas_thread():
    """Context manager: one BLAS thread inside, the previous counts restored on exit (no-op if none found)."""
    if os.environ.get("WF_BLAS_THREADS") == "default":  # an escape hatch for machines of one's own
        yield
        return
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        threadpool_limits = None
    if threadpool_limits is not None:
        with threadpool_limits(limits=1, user_api="blas"):
            yield
        return
    import numpy  # noqa: F401  (load the libraries before looking for them)
    import scipy.linalg  # noqa: F401

    handles = _openblas_handles()
    before = [g() for g, _ in handles]
    for _, s in handles:
        s(1)
    try:
        yield
    finally:
        for (_, s), n in zip(handles, before):
            s(n)
