r"""Float64 Jacobi elliptic functions and elliptic integrals, accurate up to m = 1.

This is the numeric layer used wherever the sheet profiles (Jacobi elliptic
functions) are evaluated in floating point.  It exists because
``scipy.special.ellipj`` is wrong for parameters within about 1e-9 of 1 once
the argument exceeds a quarter period (SciPy issue 8480:
``scipy.special.ellipj(30, 1 - 1e-12)`` returns ``|cn| > 1``) and because
SciPy cannot be told the complementary parameter ``m1 = 1 - m`` directly.

Conventions
-----------
Stated once for the whole module:

``m``
    the *parameter*, ``m = k**2``, in ``[0, 1]`` (as in SciPy, mpmath and
    DLMF 22.1).  Taken by :func:`ellipj`, :func:`ellipk`, :func:`ellipe`,
    :func:`ellipkinc`, :func:`ellipeinc`.
``m1``
    the *complementary parameter*, ``m1 = 1 - m``, in ``[0, 1]``.  Every
    function that takes ``m`` also takes ``m1=``; when ``m1`` is given it
    takes precedence and ``m`` is ignored, and the code never forms ``1 - m``
    in floating point, so ``m1=1e-300`` means a parameter far closer to 1
    than any float ``m`` can express.  ``m1 = 0`` is ``m = 1`` exactly.
``k``
    the *modulus* (Boost.Math's and DLMF's ``k``), taken only by the
    ``*_modulus`` functions: :func:`ellipj_modulus` (any ``k >= 0``, also
    ``k > 1`` through the reciprocal-modulus transformation) and
    :func:`ellipk_modulus`, :func:`ellipe_modulus`,
    :func:`ellipkinc_modulus`, :func:`ellipeinc_modulus` (``-1 <= k <= 1``;
    these are even in ``k``).  They pass ``m = k**2`` together with
    ``m1 = (1 - |k|)(1 + |k|)``, which has full relative accuracy near
    ``|k| = 1``.
``phi``
    the amplitude (radians) of the incomplete integrals
    ``F(phi|m) = int_0^phi dt / sqrt(1 - m sin^2 t)`` and
    ``E(phi|m) = int_0^phi sqrt(1 - m sin^2 t) dt``, any finite real.

All functions broadcast their arguments like NumPy ufuncs, compute in
float64 (internally in 80-bit ``np.longdouble`` where it matters, see below) and
return NumPy float64 scalars for scalar input.  Bad input (NaN, inf, a
parameter outside its range) raises ``ValueError`` naming the parameter and
its valid range.  At the singular edge ``m = 1`` the complete integral
``K(1) = inf`` is returned as ``inf`` (mathematically right, documented, not
an error); ``E(1) = 1``.

Algorithm
---------
Jacobi functions, :func:`ellipj`:

1. *AGM / Landen parameters, in long double* (80-bit x87 on x86_64).  The
   arithmetic-geometric mean ``a_0 = 1, b_0 = sqrt(m1), c_0 = sqrt(m)``,
   ``a_{n+1} = (a_n + b_n)/2, b_{n+1} = sqrt(a_n b_n),
   c_{n+1} = c_n^2 / (4 a_{n+1})`` is run until ``c_N <= eps_ld a_N``
   (``eps_ld = 1.1e-19``; 5 steps for ``m = 1/2``, 9 for ``m1 = 1e-20``,
   13 for ``m1 = 1e-300``; the step count is the maximum over the array).  It gives
   ``K = pi / (2 a_N)`` to a few long-double ulp and, without any
   cancellation, the descending-Landen moduli ``k_n = c_n / a_n`` and
   ``1 - k_n = b_{n-1} / a_n`` (DLMF 22.7.1: ``k_{n} = (1 - k'_{n-1}) /
   (1 + k'_{n-1})`` with ``k'_n = b_n / a_n``).
2. *Argument reduction, in long double.*  ``x = fmod(|u|, 4K)`` (exact), then
   ``sn(u + 2K) = -sn u, cn(u + 2K) = -cn u``; ``sn(2K - x) = sn x,
   cn(2K - x) = -cn x`` bring ``x`` into ``[0, K]`` (each subtraction is exact
   by Sterbenz' lemma), and for ``x > K/2`` the quarter-period relations
   (DLMF 22.4.3 and Table 22.4.3 with ``w = K - x``)
   ``sn(K - w) = cn w / dn w, cn(K - w) = k' sn w / dn w,
   dn(K - w) = k' / dn w`` are used, so that the evaluation point is
   ``w in [0, K/2]`` and cn, dn keep *relative* accuracy near their small
   values ``cn(K) = 0``, ``dn(K) = k'``.  The only reduction error is the
   error of ``K`` times the number of periods: about ``1e-19 |u|``.
3. *Descending Landen (Gauss) transformation, DLMF 22.7.2-4, in long
   double.*  Since ``1 + k_n = a_{n-1} / a_n``, ``prod_n (1 + k_n) = 1 / a_N``
   and the bottom argument is ``z_N = w a_N``; the bottom modulus satisfies
   ``k_N^2 < 1e-38``, so ``sn = sin z_N, cn = cos z_N, dn = 1`` there, far
   below float64 rounding.  The ascent, with ``s, c, d`` the values at level
   ``n`` and ``k = k_n``,

   ``sn = (1 + k) s / (1 + k s^2)``, ``cn = c d / (1 + k s^2)``,
   ``dn = ((1 - k) + k c^2) / (1 + k s^2)``

   (22.7.2, 22.7.3, and 22.7.4 rewritten with ``dn_n^2 = 1 - k^2 s^2`` as
   ``dn = (1 - k s^2)/(1 + k s^2)``, then with ``1 - k s^2 = (1 - k) + k c^2``
   so that only sums of positive numbers occur).  On ``w <= K/2`` all of
   ``s, c, d`` are positive, so every step is a product or quotient of
   positive numbers and tiny cn, dn keep relative accuracy.  The ascent is
   done in long double, not float64, for a measured reason: when ``m1`` is
   tiny and ``w`` is small compared with ``K``, ``z_N`` is small and
   ``c = cos z_N`` is close to 1, so its rounding error is an *absolute*
   perturbation of ``z_N`` of size eps; the levels with ``k_n`` close to 1
   (about ``log2 log(1/m1)`` of them) double it each, i.e. an error of about
   ``eps * 2K/pi`` in ``w``.  In float64 that gave relative errors up to
   1e-13 in cn for ``m1 = 1e-266``; in long double it is ~1e-16.  The results
   are rounded to float64 only at the end.
4. Exact edges: ``m1 == 0`` gives ``tanh u, sech u, sech u`` (sech written
   as ``2 e / (1 + e^2)``, ``e = exp(-|u|)``, which cannot overflow);
   ``m == 0`` gives ``sin u, cos u, 1`` (with the library's exact reduction).

Complete integrals: ``K`` from ``scipy.special.ellipkm1(m1)``, which takes the
complement itself (the long-double AGM above gives the same to half an ulp, at
a hundred times the cost; it is what :func:`ellipj` and the incomplete
integrals use); ``E`` from ``scipy.special.ellipe(m)`` with a first-order
correction for the rounding of ``m = 1 - m1`` (:func:`ellipe_kernel`:
``E(1 - m1) = E(m) + (E - K)/(2m) ((1 - m) - m1)``, exact to ``m1 eps^2``),
so that ``m1`` is honoured down to ``m1 -> 0`` (``E(1) = 1`` exactly).

Incomplete integrals: ``phi`` is reduced in long double to the nearest
multiple of pi/2 (Cody-Waite, three-part pi/2), giving ``phi = q pi + psi``
with ``|psi| <= pi/2`` and ``s = sin psi``, ``c = cos psi`` each with full
relative accuracy (also ``c`` next to an odd multiple of pi/2, where ``F`` is
steep), and ``F(phi) = 2 q K + F(psi)``, ``E(phi) = 2 q E + E(psi)``
(DLMF 19.2.10).  With ``Delta^2 = c^2 + m1 s^2`` (the
complementary parameter enters directly, no ``1 - m sin^2`` is formed):
``F(psi) = s R_F(c^2, Delta^2, 1)`` (DLMF 19.25.5) and
``E(psi) = m1 s R_F(c^2, Delta^2, 1) + (m m1/3) s^3 R_D(c^2, 1, Delta^2)
+ m s c / Delta`` (DLMF 19.25.10 scaled by homogeneity; all terms have the
sign of ``s``), using ``scipy.special.elliprf`` and ``elliprd``.  At
``m = 1``: ``F(phi|1) = atanh(sin phi)`` for ``|phi| < pi/2`` and ``+-inf``
beyond; ``E(phi|1) = 2 q + sin psi``.

Jacobi functions of modulus ``k > 1`` (DLMF 22.17.2-4):
``sn(u, k) = sn(k u, 1/k) / k``, ``cn(u, k) = dn(k u, 1/k)``,
``dn(u, k) = cn(k u, 1/k)``; the product ``k u`` is formed in long double and
the complementary parameter of ``1/k`` as ``(k - 1)(k + 1) / k^2`` (``k - 1``
is exact near 1), never as ``1 - 1/k^2``.

Accuracy
--------
Measured against the Boost.Math tables and against mpmath at 40 digits
(``tests/test_numeric_*.py``; x86_64, 80-bit long double): on the Boost rows
(``|u|`` up to 200) the worst error per table is 1e-16 to 4e-16 (relative;
absolute where the value is below 1e-3), except ``jacobi_large_phi``: 2.5e-15
relative on ``cn = -4.1e-3`` at ``u = 197``, i.e. 1e-17 absolute next to a
zero of cn;
against mpmath for ``m1`` from 1 down to 1e-300 and ``|u| <= 1e3``,
relative error below 1e-15 for sn, cn and dn, with cn and dn accurate
*relative* to their own (possibly tiny) size.  Near a zero of sn or cn
(``u`` close to a multiple of ``K``) the error is absolute, of order
``1e-19 |u|`` (times ``k'`` for cn): the error of ``K`` times the number of
periods, i.e. the conditioning of the reduction.  That error grows like
``eps_ld * |u|``: worst relative errors measured on random points are
~3e-15 at ``|u| = 1e3``, ~3e-14 at ``1e4``, ~3e-12 at ``1e6`` (all at points
near a zero).  The complete and incomplete integrals: relative error below
1e-15 (worst measured 6e-16) for all ``m1`` in ``[0, 1]``, ``|phi|`` up to
1e3.  On platforms where ``np.longdouble`` is just float64 (MSVC, macOS on
arm64; see ``EXTENDED_PRECISION``) the code runs unchanged with everything
in float64: then the errors are ~1e-14 for ``|u| <= 10`` and grow like
``|u| * 2.2e-16`` (some 1e-12 near zeros at ``|u| = 200``), which misses the
1e-13 target for large ``|u|``.

References
----------
DLMF, https://dlmf.nist.gov: 19.2.10 (quasi-periodicity), 19.25.1, 19.25.5,
19.25.9-10 (Carlson forms), 22.4 (periods, quarter-period shifts),
22.7.i (Landen), 22.10 (limiting forms), 22.17.2-4 (reciprocal modulus),
22.20.ii (AGM).  B. C. Carlson, "Numerical computation of real or complex
elliptic integrals", Numer. Algorithms 10 (1995) 13-26.  L. M. Milne-Thomson
in Abramowitz & Stegun 16.4 and 17.6 (AGM and Landen scale).  SciPy issue
8480 (``ellipj`` near ``m = 1``).
"""

from __future__ import annotations

import numpy as np
import scipy.special as _sc

from ._validate import check_interval

__all__ = [
    "ellipj",
    "ellipk",
    "ellipe",
    "ellipkinc",
    "ellipeinc",
    "ellipj_modulus",
    "ellipk_modulus",
    "ellipe_modulus",
    "ellipkinc_modulus",
    "ellipeinc_modulus",
    "EXTENDED_PRECISION",
    "ellipe_kernel",
    "ellipj_kernel",
    "jacobi_quarter_kernel",
]

_LD = np.longdouble
_F64 = np.float64
#: True when ``np.longdouble`` is wider than float64 (80-bit x87 on x86_64 Linux).
EXTENDED_PRECISION: bool = bool(np.finfo(_LD).eps < np.finfo(_F64).eps)
_EPS_LD = _LD(np.finfo(_LD).eps)
_FLUSH = _EPS_LD * _EPS_LD
# pi to long-double precision, portably: float64 pi plus its float64 remainder.
_PI = _LD(np.pi) + _LD(1.2246467991473532e-16)
# pi/2 = P1 + P2 + P3 (32, 32 and 53 significant bits) for the reduction of phi,
# and 2/pi; remainder below 1e-37.
_HALF_PI_1 = _LD(float.fromhex("0x1.921fb54400000p+0"))
_HALF_PI_2 = _LD(float.fromhex("0x1.0b4611a600000p-34"))
_HALF_PI_3 = _LD(float.fromhex("0x1.3198a2e037073p-69"))
_TWO_OVER_PI = _LD(float.fromhex("0x1.45f306dc9c883p-1"))
# The AGM converges quadratically once b/a is O(1); from the smallest float64
# m1 (5e-324) it needs 13 steps.  64 is never reached.
_MAX_STEPS = 64


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------
def _out(x):
    """float64 array, or a float64 scalar for 0-d input (SciPy style)."""
    x = np.asarray(x, dtype=_F64)
    return x[()] if x.ndim == 0 else x


def _check(name, value, lo=None, hi=None):
    """Validate ``value`` (finite, and in ``[lo, hi]``); return it as float64."""
    check_interval(name, value, lo, hi)
    return np.asarray(value, dtype=_F64)


def _as_f64(name, value):
    return _check(name, value)


def _parameter(m, m1):
    """Validated ``(m, m1)`` as long-double arrays; ``m1`` takes precedence.

    When ``m1`` is given, ``m = 1 - m1`` is formed in long double (exact for
    ``m1 >= 2**-11``, relative error ``2**-64`` otherwise); ``1 - m`` is
    formed only when ``m`` alone is given (exact for ``m >= 2**-11``).
    """
    if m1 is not None:
        _check("m1", m1, 0.0, 1.0)
        q = np.asarray(m1, dtype=_F64).astype(_LD)
        return _LD(1) - q, q
    if m is None:
        raise ValueError(
            "give the parameter m (m in [0.0, 1.0]) or the complementary parameter "
            "m1 = 1 - m (m1 in [0.0, 1.0])"
        )
    _check("m", m, 0.0, 1.0)
    p = np.asarray(m, dtype=_F64).astype(_LD)
    return p, _LD(1) - p


def _parameter64(m, m1):
    """Validated ``(m, m1)`` as float64 arrays (for K and E, which need no long double)."""
    if m1 is not None:
        q = _check("m1", m1, 0.0, 1.0)
        return 1.0 - q, q
    if m is None:
        _parameter(m, m1)  # raises with the message naming both parameters
    p = _check("m", m, 0.0, 1.0)
    return p, 1.0 - p


def _modulus_parameter(k):
    """Validated ``|k| <= 1`` as ``(m, m1) = (k^2, (1 - |k|)(1 + |k|))`` in long double."""
    _check("k", k, -1.0, 1.0)
    a = np.abs(np.asarray(k, dtype=_F64)).astype(_LD)
    return a * a, (_LD(1) - a) * (_LD(1) + a)


def _agm(m, m1):
    """Arithmetic-geometric mean of ``(1, sqrt(m1))`` with the Landen moduli.

    ``m``, ``m1``: long-double arrays, ``m1 > 0`` everywhere (the caller
    replaces ``m1 == 0`` by a dummy).  Returns ``(ks, omks, a)``: lists of
    long-double arrays ``k_n`` and ``1 - k_n`` for ``n = 1..N`` and the
    long-double array ``a_N``, so that ``K = pi / (2 a_N)``.
    """
    a = np.ones_like(m1)
    b = np.sqrt(m1)
    c = np.sqrt(m)
    ks, omks = [], []
    for _ in range(_MAX_STEPS):
        if not np.any(c > _EPS_LD * a):
            break
        a_next = (a + b) * _LD(0.5)
        c = c * c / (4 * a_next)  # = (a_n - b_n)/2 without the cancellation
        # Flush moduli far below rounding to zero: where one element converged
        # long ago its c keeps squaring and would underflow into subnormals,
        # which the x87 unit handles ~50x slower (and k < eps^2 is invisible).
        c = np.where(c < _FLUSH * a_next, _LD(0), c)
        omks.append(b / a_next)  # 1 - k_{n+1} = 2 b_n / (a_n + b_n)
        b = np.sqrt(a * b)
        a = a_next
        ks.append(c / a)
    return ks, omks, a


def _complete_k_ld(m, m1):
    """``K(m)`` in long double from the AGM; ``inf`` where ``m1 == 0``."""
    zero = m1 == 0
    m1s = np.where(zero, _LD(0.5), m1)
    ms = np.where(zero, _LD(0.5), m)
    _, _, a = _agm(ms, m1s)
    return np.where(zero, _LD(np.inf), _PI / (2 * a))


def ellipe_kernel(m, m1, K):
    """``E(m)`` from ``scipy.special.ellipe`` plus the first-order correction for the rounding of ``m``.

    The kernel of :func:`ellipe` and of the generated float64 code, on
    float64 arrays that are already validated: ``m, m1 in [0, 1]``,
    ``m1 > 0``, ``m + m1 = 1`` with the smaller of the two exact (see
    :func:`asymptotics._validate.checked_parameter`), and ``K = K(m)`` (from
    ``scipy.special.ellipkm1(m1)``).  SciPy's ``ellipe`` takes only ``m``;
    where ``m1`` is the exact one, ``m = fl(1 - m1)`` differs from
    ``1 - m1`` by ``delta = (1 - m) - m1`` (computed exactly: both
    subtractions are exact by Sterbenz' lemma when ``m >= 1/2``, and
    ``delta = 0`` exactly when ``m < 1/2``), and
    ``E(1 - m1) = E(m) + E'(m) delta`` with ``E' = (E - K)/(2m)``
    (DLMF 19.4.1); the neglected ``E'' delta^2/2`` is below ``m1 eps^2``
    relative.  Where ``m`` rounds to 1 (``m1 < 2**-54``) this gives
    ``1 + (K - 1) m1/2`` (true: ``1 + (K - 1/2) m1/2 + ...``, DLMF 19.12.2).
    ``np.maximum(m, 0.25)`` only avoids ``0/0`` at ``m = 0``, where
    ``delta = 0``.  One SciPy call and seven array operations, against two
    Carlson integrals (``R_F + R_D``, thirty times slower) for the
    positive-term form; measured 1.4 eps worst against 40-digit mpmath for
    ``m1`` in ``[2**-60, 1]`` (``scipy.special.ellipe(1 - m1)`` alone:
    2.7 eps).
    """
    e = _sc.ellipe(m)
    return e + (e - K) * ((1.0 - m) - m1) / (2.0 * np.maximum(m, 0.25))


def _complete_e(m, m1):
    """``E(m)`` in float64 by :func:`ellipe_kernel`; ``1`` where ``m1 == 0``."""
    m = np.asarray(m, dtype=_F64)
    m1 = np.asarray(m1, dtype=_F64)
    zero = m1 == 0
    m1s = np.where(zero, 0.5, m1)
    ms = np.where(zero, 0.5, m)
    return np.where(zero, 1.0, ellipe_kernel(ms, m1s, _sc.ellipkm1(m1s)))


def ellipj_kernel(u, m1):
    """sn, cn, dn of float64 ``u`` and complementary parameter ``m1`` (float64), without validation.

    The kernel of :func:`ellipj` for the generated float64 code: ``u``
    finite, ``m1`` in ``[0, 1]``, both already validated; ``m = 1 - m1`` is
    formed in long double.
    """
    q = np.asarray(m1, dtype=_F64).astype(_LD)
    return _jacobi(np.asarray(u, dtype=_F64), _LD(1) - q, q)


def _landen64(m1, m):
    """Float64 descending-Landen moduli ``(k_n, 1 - k_n)``, ``n = 1..N``, from the AGM of ``(1, sqrt(m1))``.

    ``c_{n+1} = c_n^2 / (4 a_{n+1})`` with ``c_0^2 = m`` (no subtraction
    ``a_n - b_n``), ``k_n = c_n / a_n`` and ``1 - k_n = b_{n-1} / a_n``.  Stops
    at the first level with every ``k_N <= 1e-9``: the bottom level's Jacobi
    functions are then ``sin, cos, 1`` to ``k_N^2/4 < 2.5e-19``.  ``c`` below
    1e-200 is flushed to zero (an element that converged long ago would
    otherwise square itself into subnormals).
    """
    a = np.ones_like(m1)
    b = np.sqrt(m1)
    csq = m
    ks, omks = [], []
    for _ in range(_MAX_STEPS):
        a_next = 0.5 * (a + b)
        c = csq / (4.0 * a_next)
        c = np.where(c < 1e-200, 0.0, c)
        k = c / a_next
        ks.append(k)
        omks.append(b / a_next)
        b = np.sqrt(a * b)
        a = a_next
        csq = c * c
        if not np.any(k > 1e-9):
            break
    return ks, omks


def jacobi_quarter_kernel(t, m1, m=None):
    r"""sn, cn, dn of ``u = t K(m)``: the argument in units of the quarter period, float64, no validation.

    The kernel of the generated profiles, whose Jacobi arguments are exact
    multiples of ``K`` (``q s + eps K = K (2 n s/L + eps)`` on the periodic
    branch, ``2 s K/L`` on the fold): reducing ``t`` instead of ``u`` makes
    the reduction exact (``fmod(|t|, 4)`` and the reflections ``2 - r``,
    ``1 - r`` are exact by Sterbenz' lemma), whatever the number of periods,
    and ``K`` never enters the argument.  Then, as in :func:`ellipj`
    (step 3 there), the descending Landen ascent from the bottom argument
    ``z_N = x a_N K = x pi/2`` (``x in [0, 1/2]``), with the
    quarter-period relations for the other half of ``[0, K]`` so that tiny
    cn, dn keep their relative accuracy; all in float64, with one change
    that makes float64 enough: the numerator of ``dn`` at each level is
    ``1 - k s^2`` where ``s^2 < 1/2`` and ``(1 - k) + k c^2`` otherwise, so
    that ``c`` never stands in for ``sqrt(1 - s^2)`` where it is close to 1
    (the absolute rounding of ``c ~ 1`` is what the long-double ascent of
    :func:`ellipj` was needed for).

    Parameters
    ----------
    t : array_like
        Finite float64, the argument over ``K``.
    m1 : array_like
        Complementary parameter in ``(0, 1]`` (validated by the caller).
    m : array_like, optional
        The parameter ``1 - m1`` when the caller has it with full relative
        accuracy (small m); by default ``1 - m1``, whose absolute error
        ``eps/2`` moves sn, cn, dn by at most ``eps |u| / 8``.

    Returns
    -------
    (sn, cn, dn) : tuple of ndarray

    Notes
    -----
    Accuracy (measured against mpmath at 40 digits plus the bits of ``m1``,
    3000 random points, ``|t| <= 50``, ``m1 = 10^-j``, ``j in [0, 300]``;
    ``tests/test_numeric_properties.py``): relative error <= 3.1 eps for small
    or moderate m; near ``m = 1`` it grows like ``K`` (worst 2.3 eps (1 + K)
    for ``m1 >= 1e-16``, 5.5 eps (1 + K) down to ``m1 = 1e-300``), because
    there cn, dn ~ sech(x K) and each Landen level with ``k_n ~ 1`` roughly
    triples the relative error of ``c`` from the levels below (``d ~ c^2``):
    the float64 roundings are amplified like an error in the argument, whose
    condition number ``|u tanh u|`` is of the same order (an error ``eps/2``
    in ``t`` alone costs as much).  The long-double :func:`ellipj` stays the
    general-purpose function (cn, dn relative to 1e-16 for any ``m1``);
    this kernel serves the profiles, whose error is absolute per unit
    amplitude.  Cost: one AGM on ``m1`` (free
    when ``m1`` is a scalar) and about 15 float64 array operations per Landen
    level (4 levels at ``m1 = 1/2``, 7 at ``m1 = 1e-15``), against SciPy's
    ``ellipj``, which runs its AGM and an ``arcsin`` per level for every
    element.
    """
    t = np.asarray(t, dtype=_F64)
    m1 = np.asarray(m1, dtype=_F64)
    m = 1.0 - m1 if m is None else np.asarray(m, dtype=_F64)
    neg = np.signbit(t)
    r = np.fmod(np.abs(t), 4.0)
    half = r >= 2.0
    r = np.where(half, r - 2.0, r)
    refl = r > 1.0
    r = np.where(refl, 2.0 - r, r)
    quarter = r > 0.5
    z = np.where(quarter, 1.0 - r, r) * (np.pi / 2)
    s, c = np.sin(z), np.cos(z)
    d = np.ones(np.broadcast_shapes(s.shape, m1.shape))
    ks, omks = _landen64(m1, m)
    for k, omk in zip(reversed(ks), reversed(omks)):
        ss = s * s
        den = 1.0 + k * ss
        num = np.where(ss < 0.5, 1.0 - k * ss, omk + k * (c * c))
        s, c, d = (1.0 + k) * s / den, c * d / den, num / den
    kp = np.sqrt(m1)
    sn = np.where(quarter, c / d, s)
    cn = np.where(quarter, kp * s / d, c)
    dn = np.where(quarter, kp / d, d)
    sn = np.where(neg ^ half, -sn, sn)
    cn = np.where(half ^ refl, -cn, cn)
    return _out(sn), _out(cn), _out(dn)


def _sech(u):
    e = np.exp(-np.abs(u))
    return 2.0 * e / (1.0 + e * e)


def _jacobi(u, m, m1):
    """sn, cn, dn (float64) of argument ``u`` (float64 or long double) and
    long-double parameter arrays ``m``, ``m1`` (``m + m1 = 1``)."""
    u = np.asarray(u)
    shape = np.broadcast_shapes(u.shape, np.shape(m), np.shape(m1))
    m1_zero = m1 == 0
    m_zero = m == 0
    m1s = np.where(m1_zero, _LD(0.5), m1)
    ms = np.where(m1_zero, _LD(0.5), m)
    ks, omks, a = _agm(ms, m1s)
    K = _PI / (2 * a)

    # --- reduction to w in [0, K/2], in long double --------------------------
    ul = np.broadcast_to(u, shape).astype(_LD)
    neg = np.signbit(ul)
    x = np.fmod(np.abs(ul), 4 * K)
    half = x >= 2 * K
    x = np.where(half, x - 2 * K, x)
    refl = x > K
    x = np.where(refl, 2 * K - x, x)
    quarter = x > K * _LD(0.5)
    w = np.where(quarter, K - x, x)

    # --- descending Landen: bottom level and ascent, in long double ---------
    z = w * a
    s = np.sin(z)
    c = np.cos(z)
    d = np.ones(shape, dtype=_LD)
    for k, omk in zip(reversed(ks), reversed(omks)):
        den = 1 + k * (s * s)
        s, c, d = (1 + k) * s / den, c * d / den, (omk + k * (c * c)) / den

    kp = np.sqrt(m1s)
    sn = np.where(quarter, c / d, s).astype(_F64)
    cn = np.where(quarter, kp * s / d, c).astype(_F64)
    dn = np.where(quarter, kp / d, d).astype(_F64)
    sn = np.where(neg ^ half, -sn, sn)
    cn = np.where(half ^ refl, -cn, cn)

    # --- exact edges -----------------------------------------------------------
    if np.any(m1_zero):
        mask = np.broadcast_to(m1_zero, shape)
        uf = ul.astype(_F64)
        sech = _sech(uf)
        sn = np.where(mask, np.tanh(uf), sn)
        cn = np.where(mask, sech, cn)
        dn = np.where(mask, sech, dn)
    if np.any(m_zero):
        mask = np.broadcast_to(m_zero, shape)
        sn = np.where(mask, np.sin(ul).astype(_F64), sn)
        cn = np.where(mask, np.cos(ul).astype(_F64), cn)
        dn = np.where(mask, 1.0, dn)
    return _out(sn), _out(cn), _out(dn)


def _reduce_phi(phi):
    """``phi = sign * (q pi + psi)`` with ``|psi| <= pi/2``; returns ``(sign, q, s, c)``.

    ``q`` is a long-double integer array and ``s = sin psi``, ``c = cos psi >= 0``
    float64 arrays.  The reduction is to the nearest multiple of pi/2,
    ``|phi| = j pi/2 + r``, ``|r| <= pi/4``, with a three-part pi/2 (Cody-Waite:
    ``j * P1`` and ``j * P2`` are exact in long double for ``j < 2**32``) so that
    ``r`` has full relative accuracy; then ``s, c`` are ``+-sin r, +-cos r`` by
    quadrant.  That keeps ``c`` relatively accurate where it is tiny (``phi``
    next to an odd multiple of pi/2), which matters because ``F`` has slope
    ``1 / sqrt(c^2 + m1 s^2)`` there: forming ``psi`` and then ``cos psi``
    would turn the rounding of ``psi`` into an error ``eps / c`` in ``F``.
    """
    p = np.asarray(phi, dtype=_F64).astype(_LD)
    sign = np.where(np.signbit(p), -1.0, 1.0)
    pa = np.abs(p)
    j = np.rint(pa * _TWO_OVER_PI)
    r = ((pa - j * _HALF_PI_1) - j * _HALF_PI_2) - j * _HALF_PI_3
    sr, cr = np.sin(r), np.cos(r)
    odd = np.fmod(j, 2) == 1
    pos = r > 0
    # j even: psi = r, q = j/2.  j odd, r <= 0: psi = pi/2 + r, q = (j-1)/2.
    # j odd, r > 0: psi = r - pi/2, q = (j+1)/2.
    q = np.where(odd, np.where(pos, (j + 1) * _LD(0.5), (j - 1) * _LD(0.5)), j * _LD(0.5))
    s = np.where(odd, np.where(pos, -cr, cr), sr)
    c = np.where(odd, np.abs(sr), cr)
    return sign, q, s.astype(_F64), c.astype(_F64)


def _incomplete(phi, m, m1, kind):
    """F (kind 'F') or E (kind 'E') of amplitude ``phi``; ``m``, ``m1`` long double."""
    phi = np.asarray(phi, dtype=_F64)
    shape = np.broadcast_shapes(phi.shape, np.shape(m), np.shape(m1))
    sign, q, s, c = _reduce_phi(np.broadcast_to(phi, shape))
    m1_zero = np.broadcast_to(m1 == 0, shape)
    mf = np.broadcast_to(np.asarray(m, dtype=_F64), shape)
    m1f = np.broadcast_to(np.asarray(m1, dtype=_F64), shape)
    m1s = np.where(m1_zero, 1.0, m1f)  # dummy where m = 1 (handled below)

    x = c * c
    y = x + m1s * (s * s)
    rf = _sc.elliprf(x, y, 1.0)
    with_q = q != 0
    if kind == "F":
        part = s * rf
        # m = 1: F(psi|1) = atanh(sin psi) = s R_F(c^2, c^2, 1); c > 0 because
        # no float phi is an odd multiple of pi/2, so this is finite.
        part = np.where(m1_zero, s * _sc.elliprf(x, x, 1.0), part)
        full = _complete_k_ld(np.asarray(m, dtype=_LD), np.asarray(m1, dtype=_LD))
        full = np.broadcast_to(full, shape)
        fulls = np.where(m1_zero, _LD(0), full)
        total = 2 * q * fulls + part
        total = np.where(m1_zero & with_q, _LD(np.inf), total)
    else:
        rd = _sc.elliprd(x, 1.0, y)
        part = m1s * s * rf + (mf * m1s / 3.0) * (s * s * s) * rd + mf * s * c / np.sqrt(y)
        part = np.where(m1_zero, s, part)
        full = np.broadcast_to(_complete_e(m, m1), shape)
        total = 2 * q * full.astype(_LD) + part
    return _out(sign * total.astype(_F64))


# --------------------------------------------------------------------------
# public API: parameter m / complementary parameter m1
# --------------------------------------------------------------------------
def ellipj(u, m=None, m1=None):
    r"""Jacobi elliptic functions sn, cn, dn of parameter ``m`` (or ``m1 = 1 - m``).

    Parameters
    ----------
    u : array_like
        Argument, finite real.
    m : array_like, optional
        Parameter ``m = k**2`` in ``[0, 1]``.  Ignored when ``m1`` is given.
    m1 : array_like, optional
        Complementary parameter ``1 - m`` in ``[0, 1]``; takes precedence over
        ``m`` and is used without ever forming ``1 - m`` (so ``m1=1e-300``
        is a parameter that no float ``m`` can express).  ``m1 = 0`` gives
        ``tanh u, sech u, sech u``.

    Returns
    -------
    sn, cn, dn : ndarray or float
        Broadcast over ``u`` and the parameter; float64.

    Raises
    ------
    ValueError
        If ``u`` is NaN or infinite, or ``m`` / ``m1`` is NaN, infinite or
        outside ``[0, 1]``, or neither ``m`` nor ``m1`` is given.

    Notes
    -----
    AGM, argument reduction and descending Landen transformation in long
    double, with the quarter-period reflection to ``[0, K/2]`` (see the
    module docstring).  Relative error below 1e-15 for ``|u| <= 200``,
    including tiny ``cn``, ``dn`` close to ``m = 1``, except next to the zeros
    of sn and cn, where the error is absolute, about ``1e-19 |u|`` (a few
    1e-15 relative at ``|u| = 1e3``); ``|sn|, |cn| <= 1`` and
    ``sqrt(m1) <= dn <= 1`` up to rounding.  Unlike ``scipy.special.ellipj``
    it stays correct for ``m`` within 1e-9 of 1 and ``u > K`` (SciPy issue
    8480).

    Examples
    --------
    >>> from asymptotics.numeric import ellipj
    >>> sn, cn, dn = ellipj(0.5, 0.3)
    >>> print(f"{sn:.13f} {cn:.13f} {dn:.13f}")
    0.4742156227118 0.8804087364265 0.9656789647460
    >>> sn, cn, dn = ellipj(30.0, m1=1e-12)     # SciPy gives |cn| > 1 here
    >>> print(f"{sn:.13f} {cn:.13f} {dn:.13f}")
    0.3830334358888 -0.9237344786199 0.9237344786200
    >>> print(" ".join(f"{v:.7e}" for v in ellipj(30.0, m1=1e-300)))
    1.0000000e+00 1.8715246e-13 1.8715246e-13
    """
    mp_, m1_ = _parameter(m, m1)
    return _jacobi(_as_f64("u", u), mp_, m1_)


def ellipk(m=None, m1=None):
    r"""Complete elliptic integral of the first kind ``K(m)``.

    Parameters
    ----------
    m : array_like, optional
        Parameter in ``[0, 1]``.  Ignored when ``m1`` is given.
    m1 : array_like, optional
        Complementary parameter ``1 - m`` in ``[0, 1]`` (takes precedence).

    Returns
    -------
    ndarray or float
        ``K = pi / (2 AGM(1, sqrt(m1)))``; ``K(m=1) = inf`` (returned, not an
        error: the integral diverges logarithmically,
        ``K ~ log(4 / sqrt(m1))``).

    Raises
    ------
    ValueError
        For NaN, infinite or out-of-range ``m`` / ``m1``.

    Notes
    -----
    The AGM is run in long double, so the result is the float64 rounding of
    a value good to a few 1e-19: error within about half an ulp, also near
    ``m = 1`` through ``m1`` (where ``scipy.special.ellipk(m)`` cannot be
    given ``m1``; ``scipy.special.ellipkm1`` can, and agrees).

    Examples
    --------
    >>> from asymptotics.numeric import ellipk
    >>> print(f"{ellipk(0.5):.13f}")
    1.8540746773014
    >>> print(f"{ellipk(m1=1e-300):.11f}")     # about log(4e150)
    346.77405831023
    >>> float(ellipk(1.0))
    inf
    """
    mp_, m1_ = _parameter64(m, m1)
    # SciPy's ellipkm1 takes the complement itself and is accurate to ~1 ulp over
    # (0, 1] (measured 2.3e-16 worst for m1 down to 1e-15 against 50-digit mpmath),
    # at a hundredth of the cost of the long-double AGM that ellipj needs for its
    # argument reduction; ellipkm1(0) = inf is K(1).
    return _out(_sc.ellipkm1(m1_))


def ellipe(m=None, m1=None):
    r"""Complete elliptic integral of the second kind ``E(m)``.

    Parameters
    ----------
    m : array_like, optional
        Parameter in ``[0, 1]``.  Ignored when ``m1`` is given.
    m1 : array_like, optional
        Complementary parameter ``1 - m`` in ``[0, 1]`` (takes precedence).

    Returns
    -------
    ndarray or float
        ``E(m)``; ``E(1) = 1``.

    Raises
    ------
    ValueError
        For NaN, infinite or out-of-range ``m`` / ``m1``.

    Notes
    -----
    ``scipy.special.ellipe(m)`` at ``m = fl(1 - m1)``, corrected to first
    order for the rounding of ``m`` by ``E' = (E - K)/(2m)`` (DLMF 19.4.1;
    :func:`ellipe_kernel`), so that a tiny ``m1`` is honoured; no
    cancellation (the textbook ``R_F(0, m1, 1) - (m/3) R_D(0, m1, 1)``
    subtracts two numbers of size ``log(1/m1)``).

    Examples
    --------
    >>> from asymptotics.numeric import ellipe
    >>> print(f"{ellipe(0.5):.13f}")
    1.3506438810477
    >>> print(f"{ellipe(m1=1e-6):.13f}")
    1.0000038970262
    """
    mp_, m1_ = _parameter64(m, m1)
    return _out(_complete_e(mp_, m1_))


def ellipkinc(phi, m=None, m1=None):
    r"""Incomplete elliptic integral of the first kind ``F(phi|m)``.

    Parameters
    ----------
    phi : array_like
        Amplitude in radians, finite real of any size.
    m : array_like, optional
        Parameter in ``[0, 1]``.  Ignored when ``m1`` is given.
    m1 : array_like, optional
        Complementary parameter ``1 - m`` in ``[0, 1]`` (takes precedence).

    Returns
    -------
    ndarray or float
        ``F(phi|m) = int_0^phi dt / sqrt(1 - m sin^2 t)``, odd in ``phi``,
        ``F(phi + n pi) = F(phi) + 2 n K``.  At ``m = 1``: ``atanh(sin phi)``
        for ``|phi| < pi/2`` and ``+-inf`` beyond.

    Raises
    ------
    ValueError
        For NaN / infinite ``phi`` or bad ``m`` / ``m1``.

    Notes
    -----
    ``phi`` is reduced to ``|psi| <= pi/2`` in long double and
    ``F(psi) = sin psi R_F(cos^2 psi, cos^2 psi + m1 sin^2 psi, 1)``.

    Examples
    --------
    >>> import numpy as np
    >>> from asymptotics.numeric import ellipkinc, ellipk
    >>> print(f"{ellipkinc(1.0, 0.5):.13f}")
    1.0832167728452
    >>> bool(np.isclose(ellipkinc(10 * np.pi, 0.5), 20 * ellipk(0.5), rtol=1e-15))
    True
    """
    mp_, m1_ = _parameter(m, m1)
    return _incomplete(_as_f64("phi", phi), mp_, m1_, "F")


def ellipeinc(phi, m=None, m1=None):
    r"""Incomplete elliptic integral of the second kind ``E(phi|m)``.

    Parameters
    ----------
    phi : array_like
        Amplitude in radians, finite real of any size.
    m : array_like, optional
        Parameter in ``[0, 1]``.  Ignored when ``m1`` is given.
    m1 : array_like, optional
        Complementary parameter ``1 - m`` in ``[0, 1]`` (takes precedence).

    Returns
    -------
    ndarray or float
        ``E(phi|m) = int_0^phi sqrt(1 - m sin^2 t) dt``, odd in ``phi``,
        ``E(phi + n pi) = E(phi) + 2 n E(m)``.

    Raises
    ------
    ValueError
        For NaN / infinite ``phi`` or bad ``m`` / ``m1``.

    Notes
    -----
    DLMF 19.25.10 in the homogeneous scaling: with ``s = sin psi``,
    ``c = cos psi``, ``D^2 = c^2 + m1 s^2``,
    ``E = m1 s R_F(c^2, D^2, 1) + (m m1 / 3) s^3 R_D(c^2, 1, D^2) + m s c / D``
    (all terms of one sign).

    Examples
    --------
    >>> from asymptotics.numeric import ellipeinc
    >>> print(f"{ellipeinc(1.0, 0.5):.13f}")
    0.9273298836244
    >>> print(f"{ellipeinc(1.0, m1=0.0):.13f}")     # sin(1)
    0.8414709848079
    """
    mp_, m1_ = _parameter(m, m1)
    return _incomplete(_as_f64("phi", phi), mp_, m1_, "E")


# --------------------------------------------------------------------------
# public API: modulus k (Boost.Math's convention)
# --------------------------------------------------------------------------
def ellipj_modulus(u, k):
    r"""Jacobi elliptic functions sn, cn, dn of *modulus* ``k >= 0`` (also ``k > 1``).

    Parameters
    ----------
    u : array_like
        Argument, finite real.
    k : array_like
        Modulus, finite, ``k >= 0``; ``m = k**2``.

    Returns
    -------
    sn, cn, dn : ndarray or float

    Raises
    ------
    ValueError
        For NaN / infinite ``u`` or ``k``, or ``k < 0``.

    Notes
    -----
    For ``k <= 1`` this is ``ellipj`` with ``m = k^2`` and
    ``m1 = (1 - k)(1 + k)``.  For ``k > 1`` the reciprocal-modulus
    transformation (DLMF 22.17.2-4) ``sn(u, k) = sn(k u, 1/k) / k``,
    ``cn(u, k) = dn(k u, 1/k)``, ``dn(u, k) = cn(k u, 1/k)`` is used, with
    ``k u`` in long double and the complementary parameter of ``1/k`` as
    ``(k - 1)(k + 1) / k^2``.  For ``k > 1``, ``dn`` changes sign and
    ``|sn| <= 1/k``.

    Examples
    --------
    >>> from asymptotics.numeric import ellipj_modulus
    >>> sn, cn, dn = ellipj_modulus(0.5, 0.5)
    >>> print(f"{sn:.13f} {cn:.13f} {dn:.13f}")
    0.4750829360285 0.8799410229638 0.9713773988382
    >>> sn, cn, dn = ellipj_modulus(2.0, 1.05)     # modulus above 1
    >>> print(f"{sn:.13f} {cn:.13f} {dn:.13f}")
    0.9398352975415 0.3416278874669 0.1617787034142
    """
    u = _as_f64("u", u)
    _check("k", k, 0.0, None)
    kf = np.asarray(k, dtype=_F64)
    kl = kf.astype(_LD)
    big = kf > 1.0
    # parameter pair for k <= 1, and for 1/k when k > 1
    kb = np.where(big, kl, _LD(2))  # k where k > 1, a harmless 2 elsewhere
    kr = np.where(big, _LD(1) / kb, kl)
    m = kr * kr
    m1 = np.where(big, (kb - 1) * (kb + 1) / (kb * kb), (_LD(1) - kl) * (_LD(1) + kl))
    arg = np.where(big, kl * u.astype(_LD), u.astype(_LD))
    sn, cn, dn = _jacobi(arg, m, m1)
    if not np.any(big):
        return sn, cn, dn
    bigb = np.broadcast_to(big, np.shape(sn))
    kb = np.broadcast_to(kf, np.shape(sn))
    sn2 = np.where(bigb, sn / np.where(bigb, kb, 1.0), sn)
    cn2 = np.where(bigb, dn, cn)
    dn2 = np.where(bigb, cn, dn)
    return _out(sn2), _out(cn2), _out(dn2)


def ellipk_modulus(k):
    r"""Complete integral ``K`` of modulus ``k``, ``-1 <= k <= 1`` (even in ``k``).

    Parameters
    ----------
    k : array_like
        Modulus in ``[-1, 1]``; ``K(+-1) = inf``.

    Returns
    -------
    ndarray or float

    Raises
    ------
    ValueError
        For NaN / infinite ``k`` or ``|k| > 1``.

    Examples
    --------
    >>> from asymptotics.numeric import ellipk_modulus
    >>> print(f"{ellipk_modulus(-0.5):.13f}")
    1.6857503548126
    """
    m, m1 = _modulus_parameter(k)
    return _out(_complete_k_ld(m, m1).astype(_F64))


def ellipe_modulus(k):
    r"""Complete integral ``E`` of modulus ``k``, ``-1 <= k <= 1`` (even in ``k``).

    Parameters
    ----------
    k : array_like
        Modulus in ``[-1, 1]``; ``E(+-1) = 1``.

    Returns
    -------
    ndarray or float

    Raises
    ------
    ValueError
        For NaN / infinite ``k`` or ``|k| > 1``.

    Examples
    --------
    >>> from asymptotics.numeric import ellipe_modulus
    >>> print(f"{ellipe_modulus(0.5):.13f}")
    1.4674622093394
    """
    m, m1 = _modulus_parameter(k)
    return _out(_complete_e(m, m1))


def ellipkinc_modulus(phi, k):
    r"""Incomplete integral ``F(phi, k)`` of modulus ``k``, ``-1 <= k <= 1``.

    Parameters
    ----------
    phi : array_like
        Amplitude in radians, finite real.
    k : array_like
        Modulus in ``[-1, 1]`` (``F`` is even in ``k``).

    Returns
    -------
    ndarray or float

    Raises
    ------
    ValueError
        For NaN / infinite input or ``|k| > 1``.

    Examples
    --------
    >>> from asymptotics.numeric import ellipkinc_modulus
    >>> print(f"{ellipkinc_modulus(1.0, 0.5):.13f}")
    1.0373561200022
    """
    phi = _as_f64("phi", phi)
    m, m1 = _modulus_parameter(k)
    return _incomplete(phi, m, m1, "F")


def ellipeinc_modulus(phi, k):
    r"""Incomplete integral ``E(phi, k)`` of modulus ``k``, ``-1 <= k <= 1``.

    Parameters
    ----------
    phi : array_like
        Amplitude in radians, finite real.
    k : array_like
        Modulus in ``[-1, 1]`` (``E`` is even in ``k``).

    Returns
    -------
    ndarray or float

    Raises
    ------
    ValueError
        For NaN / infinite input or ``|k| > 1``.

    Examples
    --------
    >>> from asymptotics.numeric import ellipeinc_modulus
    >>> print(f"{ellipeinc_modulus(1.0, 0.5):.13f}")
    0.9648764542686
    """
    phi = _as_f64("phi", phi)
    m, m1 = _modulus_parameter(k)
    return _incomplete(phi, m, m1, "E")
