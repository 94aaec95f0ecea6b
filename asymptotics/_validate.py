"""Input validation shared by every public numeric function.

Each check raises ``ValueError`` whose message names the parameter and its
valid range, so that bad input never turns into a silent NaN or a wrong
number.  The checks accept Python scalars, NumPy arrays and mpmath numbers
(``mpf``); arrays are checked element-wise and the message reports the first
offending value.
"""

from __future__ import annotations

import math
import sys

import numpy as np

__all__ = [
    "check_delta_below_L",
    "check_delta_fold",
    "check_finite",
    "check_interval",
    "check_positive_int",
    "check_commensurate",
    "fmt",
    "checked",
    "checked_parameter",
]


def _is_mpf(value):
    # mpmath is not imported for float64 input: a value can be an mpf only once mpmath is loaded
    mp = sys.modules.get("mpmath")
    return mp is not None and isinstance(value, mp.mpf)


def fmt(value):
    """A number as a user reads it: ``1.5``, ``3``, never ``np.float64(1.5)``; anything else by ``repr``.

    Examples
    --------
    >>> fmt(np.float64(1.5)), fmt(np.int64(3)), fmt("0.3")
    ('1.5', '3', "'0.3'")
    """
    if isinstance(value, (bool, np.bool_)):
        return repr(bool(value))
    if isinstance(value, (np.integer, int)):
        return str(int(value))
    if isinstance(value, (np.floating, float)):
        return repr(float(value))
    if _is_mpf(value):
        return sys.modules["mpmath"].nstr(value, 17)
    if isinstance(value, np.ndarray) and value.ndim == 0:
        return fmt(value.item())
    return repr(value)


def _as_float_array(name, value, rng=None):
    where = f" in {rng}" if rng else ""
    # a string ('0.3') or a bool would convert silently; text is data, never a number
    if isinstance(value, (str, bytes, bool, np.bool_)):
        raise ValueError(f"{name} must be a real number{where}, got {fmt(value)}")
    try:
        raw = np.asarray(value)
        if raw.dtype.kind in "USbcV":
            raise TypeError(raw.dtype)
        arr = np.asarray(raw, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a real number{where}, got {fmt(value)}") from exc
    return arr


def _first_bad(arr, bad):
    idx = np.flatnonzero(bad)
    return arr.ravel()[idx[0]].item() if idx.size else None


def check_finite(name, value):
    """Raise ``ValueError`` if ``value`` (scalar or array) holds NaN or +-inf."""
    arr = _as_float_array(name, value)
    bad = ~np.isfinite(arr)
    if np.any(bad):
        raise ValueError(f"{name} must be finite (no NaN or inf), got {fmt(_first_bad(arr, bad))}")
    return value


def _range_str(lo, hi, lo_open, hi_open):
    left = "(" if (lo_open or lo is None) else "["
    right = ")" if (hi_open or hi is None) else "]"
    lo_s = "-inf" if lo is None else repr(float(lo))
    hi_s = "inf" if hi is None else repr(float(hi))
    return f"{left}{lo_s}, {hi_s}{right}"


def _in_range(lo_v, hi_v, lo, hi, lo_open, hi_open):
    """Whether the extremes ``lo_v <= hi_v`` of the data lie in the interval (False for NaN)."""
    if lo is not None and not ((lo_v > lo) if lo_open else (lo_v >= lo)):
        return False
    if hi is not None and not ((hi_v < hi) if hi_open else (hi_v <= hi)):
        return False
    return True


def _interval_failure(name, arr, lo, hi, lo_open, hi_open, rng):
    """The ``ValueError`` for the first offending element of ``arr`` (the slow path, on failure only)."""
    nonfinite = ~np.isfinite(arr)
    if np.any(nonfinite):
        return ValueError(f"{name} must be finite and lie in {rng}, got {fmt(_first_bad(arr, nonfinite))}")
    bad = np.zeros(arr.shape, dtype=bool)
    if lo is not None:
        bad |= (arr <= lo) if lo_open else (arr < lo)
    if hi is not None:
        bad |= (arr >= hi) if hi_open else (arr > hi)
    return ValueError(f"{name} must lie in {rng}, got {fmt(_first_bad(arr, bad))}")


def checked(name, value, lo=None, hi=None, *, lo_open=False, hi_open=False, shown=None):
    """Validate ``value`` like :func:`check_interval` and return it as a float64 array.

    The pass over the data is two reductions (``min`` and ``max``, which
    propagate NaN), so that validating costs a small fraction of one
    elliptic-integral call per element; the element-wise search for the
    offending value runs only when the check fails.  0-d input gives a 0-d
    array (NumPy arithmetic on it returns NumPy scalars).  ``shown`` replaces
    the range in the messages, for a caller whose true range is narrower
    than ``[lo, hi]`` and is checked next (e.g. ``[0, L)`` with ``L`` an array).

    Examples
    --------
    >>> checked("L", [1.0, 2.0], 0.0, None, lo_open=True)
    array([1., 2.])
    >>> checked("m", 1.5, 0.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: m must lie in [0.0, 1.0], got 1.5
    """
    arr = value if type(value) is np.ndarray and value.dtype == np.float64 else None
    if arr is None:
        arr = _as_float_array(name, value, shown or _range_str(lo, hi, lo_open, hi_open))
    if arr.size:
        lo_v, hi_v = arr.min(), arr.max()
        # min/max propagate NaN; an infinite element is one of the two extremes
        if not (math.isfinite(lo_v) and math.isfinite(hi_v) and _in_range(lo_v, hi_v, lo, hi, lo_open, hi_open)):
            raise _interval_failure(name, arr, lo, hi, lo_open, hi_open, shown or _range_str(lo, hi, lo_open, hi_open))
    return arr


def check_interval(name, value, lo, hi, *, lo_open=False, hi_open=False):
    """Raise ``ValueError`` unless every element of ``value`` lies in the interval.

    ``lo`` or ``hi`` may be ``None`` for an unbounded side.  NaN and inf are
    rejected too; every message names the parameter and its valid range.
    An mpmath number is compared at its own precision (so ``m1 = mpf('1e-400')``
    is not mistaken for 0); returns ``value`` unchanged.
    """
    if _is_mpf(value):
        if not (sys.modules["mpmath"].isfinite(value) and _in_range(value, value, lo, hi, lo_open, hi_open)):
            rng = _range_str(lo, hi, lo_open, hi_open)
            what = "must be finite and lie in" if not sys.modules["mpmath"].isfinite(value) else "must lie in"
            raise ValueError(f"{name} {what} {rng}, got {fmt(value)}")
        return value
    checked(name, value, lo, hi, lo_open=lo_open, hi_open=hi_open)
    return value


def checked_parameter(m, m1, *, open_zero=False):
    """Validate the PARAMETER ``m`` or its complement ``m1`` and return both as float64 arrays.

    ``m1`` takes precedence when given.  The range is ``m in [0, 1)``
    (``m1 in (0, 1]``), or ``m in (0, 1)`` (``m1 in (0, 1)``) when
    ``open_zero``.  The one given is exact; the other is formed as ``1 - x``,
    which is exact whenever it is the smaller of the two (Sterbenz), so the
    smaller of ``(m, m1)`` always carries full relative accuracy: the
    contract of the kernels of :mod:`asymptotics._generated`.

    Examples
    --------
    >>> m, m1 = checked_parameter(None, 1e-20)
    >>> float(m), float(m1)
    (1.0, 1e-20)
    """
    if m1 is not None:
        q = checked("m1", m1, 0.0, 1.0, lo_open=True, hi_open=open_zero)
        return 1.0 - q, q
    if m is None:
        raise ValueError("give the parameter m (m in [0.0, 1.0)) or its complement m1 = 1 - m (m1 in (0.0, 1.0])")
    p = checked("m", m, 0.0, 1.0, lo_open=open_zero, hi_open=True)
    return p, 1.0 - p


def check_positive_int(name, value):
    """Raise ``ValueError`` unless ``value`` is an integer >= 1 (mode numbers n, N)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        if isinstance(value, float) and math.isfinite(value) and value.is_integer():
            value = int(value)
        else:
            raise ValueError(f"{name} must be an integer >= 1, got {fmt(value)}")
    if value < 1:
        raise ValueError(f"{name} must be an integer >= 1, got {fmt(value)}")
    return int(value)


def check_commensurate(L, *, rtol=1e-12):
    """Return N for a commensurate length L = N*pi, else raise ``ValueError``.

    Formulas written for L = N pi (Eqs. p-period-final, localized-profile) need
    this; ``rtol`` is relative to L because L itself carries a rounding error
    of order eps*L when it was computed as N*pi in floating point.
    """
    check_interval("L", L, 0.0, None, lo_open=True)
    x = float(L) / math.pi
    N = round(x)
    if N < 1 or abs(x - N) > rtol * max(1.0, x):
        raise ValueError(
            f"L must be commensurate, L = N*pi with integer N >= 1, for this formula; "
            f"got L = {fmt(L)} (L/pi = {fmt(x)})"
        )
    return N


def check_delta_below_L(Delta, L):
    """Raise ``ValueError`` unless 0 <= Delta < L element-wise (L already checked)."""
    check_interval("Delta", Delta, 0.0, None)
    d, ll = np.broadcast_arrays(np.asarray(Delta, dtype=float), np.asarray(L, dtype=float))
    if np.any(d >= ll):
        raise ValueError(f"Delta must lie in [0, L), got Delta = {fmt(d[d >= ll].ravel()[0])}")
    return Delta


def check_delta_fold(Delta, L, Delta_F):
    """Raise ``ValueError`` unless Delta_F <= Delta < L: the fold branch exists only there.

    A ``Delta`` within 4 float64 ulps below ``Delta_F`` is accepted as
    ``Delta_F`` (the rounding of ``Delta_F``, 4 pi^2/L for the paper's
    sheet, differs by an ulp between float64 and a correctly rounded mpmath
    value).
    """
    d, ll, df = np.broadcast_arrays(np.asarray(Delta, dtype=float), np.asarray(L, dtype=float),
                                    np.asarray(Delta_F, dtype=float))
    nonfinite = ~np.isfinite(d)
    if np.any(nonfinite):
        raise ValueError(f"Delta must be finite and lie in [Delta_F, L) (Delta_F = {fmt(df.ravel()[0])}, the fold "
                         f"threshold), got {fmt(d[nonfinite].ravel()[0])}")
    # Delta_F itself is rounded (4 pi^2/L in float64, or an mpmath value rounded to float): a Delta up to
    # 4 float64 ulps below it is Delta_F (the kernels then return m = 0).
    bad = (d < df * (1.0 - 8.9e-16)) | (d >= ll)
    if np.any(bad):
        raise ValueError(f"Delta must lie in [Delta_F, L) (the fold threshold Delta_F), got Delta = {fmt(d[bad].ravel()[0])} "
                         f"(Delta_F = {fmt(df[bad].ravel()[0])}, L = {fmt(ll[bad].ravel()[0])})")
    return Delta
