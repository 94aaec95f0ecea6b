"""Property tests of the float64 elliptic layer ``asymptotics.numeric``.

Magnitudes are drawn log-uniformly: the parameter is ``10**-j`` with ``j`` a
float in ``[0, 300]``, given either as ``m1`` (``m`` close to 1, where no
float ``m`` could express it) or as ``m`` (``m`` tiny); arguments are
``+-10**t``, ``t`` in ``[-3, 3]``, or ``n K +- 10**-t`` (close to the zeros
of sn and cn and to the extrema).  Hard edges are pinned with ``@example``.

Independent references: mpmath's theta-function ``ellipfun`` at 40 digits
plus enough bits to hold ``m = 1 - m1`` exactly (``m1 = 1e-300`` needs about
1000 bits), and exact inequalities (no mpmath) for the two limits
``m -> 0`` and ``m -> 1``.

Tolerances come from ``tests/tolerances.py``.  Where a value can sit close
to a zero (sn near ``2nK``, cn near ``(2n+1)K``) the bound has an absolute
part ``atol * (|u| + K)`` (times ``k'`` for cn, whose slope there is
``k'``): the error of K times the number of periods, see the accuracy notes
in the module docstring.  The accuracy bounds assume the 80-bit long double
of x86_64 (``numeric.EXTENDED_PRECISION``); elsewhere those tests skip,
because the documented error there grows like ``|u| * 2.2e-16``.
"""

from __future__ import annotations

import functools
import math

import mpmath
import numpy as np
import pytest
import scipy.special as sc
from hypothesis import assume, example, given
from hypothesis import strategies as st

from asymptotics import numeric as nm
from tests.tolerances import report_bad, tol

needs_extended = pytest.mark.skipif(
    not nm.EXTENDED_PRECISION,
    reason="accuracy bounds are for 80-bit long double; without it the error grows like |u|*eps (documented)",
)

# --- strategies ---------------------------------------------------------------
exponent = st.floats(0.0, 300.0)  # parameter = 10**-j
kinds = st.sampled_from(["m1", "m"])
log_u = st.builds(lambda t, s: s * 10.0**t, st.floats(-3.0, 3.0), st.sampled_from([-1.0, 1.0]))

# Hard edges: m = 1 - 10^-j through m1 for j = 1..16 and beyond; m tiny.
EDGE_M1 = [float(j) for j in range(1, 17)] + [20.0, 30.0, 100.0, 300.0]
EDGE_M = [8.0, 16.0, 30.0, 100.0, 300.0]


def with_edges(test):
    """Pin the hard edges on a test taking (u, j, kind)."""
    for j in EDGE_M1:
        test = example(u=30.0, j=j, kind="m1")(test)
        test = example(u=200.0, j=j, kind="m1")(test)
    for j in (12.0, 16.0, 20.0, 30.0, 300.0):
        test = example(u=1000.0, j=j, kind="m1")(test)
        test = example(u=-1000.0, j=j, kind="m1")(test)
    for j in EDGE_M:
        test = example(u=1000.0, j=j, kind="m")(test)
        test = example(u=0.5, j=j, kind="m")(test)
    return test


def param(j, kind):
    """(kwargs for the layer, m, m1) for parameter 10**-j given as kind."""
    p = 10.0**-j
    if kind == "m1":
        return {"m1": p}, 1.0 - p, p
    return {"m": p}, p, 1.0 - p


def exact_m1(kwargs):
    """m1 as an exact mpmath number: the float given, or 1 - m exactly."""
    with mpmath.workprec(2000):
        if "m1" in kwargs:
            return mpmath.mpf(kwargs["m1"])
        return 1 - mpmath.mpf(kwargs["m"])


def _bits(m1_exact) -> int:
    """Working precision: 40 digits plus the bits needed to hold 1 - m1 exactly."""
    lost = 0 if m1_exact == 0 else max(0, int(-mpmath.log(m1_exact, 2)) + 2)
    return int(40 * 3.33) + 64 + lost


@functools.lru_cache(maxsize=4096)
def ref_jacobi(u: float, key: tuple):
    """mpmath sn, cn, dn, K at 40 digits from the exact parameter (key = kwargs items)."""
    kwargs = dict(key)
    if "m" in kwargs:
        # m tiny: m itself is exact and small, no extra bits needed.
        with mpmath.workprec(int(40 * 3.33) + 64):
            m = mpmath.mpf(kwargs["m"])
            return tuple(mpmath.ellipfun(f, mpmath.mpf(u), m=m) for f in ("sn", "cn", "dn")) + (mpmath.ellipk(m),)
    m1 = mpmath.mpf(kwargs["m1"])
    with mpmath.workprec(_bits(m1)):
        m = 1 - m1
        vals = tuple(mpmath.ellipfun(f, mpmath.mpf(u), m=m) for f in ("sn", "cn", "dn"))
        return vals + (mpmath.ellipk(m),)


def _err(got, want):
    with mpmath.workprec(200):
        return float(abs(mpmath.mpf(float(got)) - want))


# --- identities and bounds ----------------------------------------------------
@with_edges
@given(u=log_u, j=exponent, kind=kinds)
def test_identities(u, j, kind):
    """sn^2 + cn^2 = 1, dn^2 + m sn^2 = 1, and dn^2 = m1 + m cn^2 RELATIVE to dn^2.

    The last form is a sum of positive terms, so it is meaningful even where
    cn and dn are tiny (m close to 1), where the first two say nothing.
    """
    kw, m, m1 = param(j, kind)
    sn, cn, dn = nm.ellipj(u, **kw)
    rtol, atol = tol("jacobi", "identity")
    assert abs(sn * sn + cn * cn - 1.0) <= atol, (u, kw, sn, cn)
    assert abs(dn * dn + m * sn * sn - 1.0) <= atol, (u, kw, sn, dn)
    assert abs(dn * dn - (m1 + m * cn * cn)) <= rtol * dn * dn, (u, kw, cn, dn)


@with_edges
@given(u=log_u, j=exponent, kind=kinds)
def test_bounds(u, j, kind):
    """|sn| <= 1, |cn| <= 1, sqrt(m1) <= dn <= 1 (lower bound up to one rounding of sqrt)."""
    kw, m, m1 = param(j, kind)
    sn, cn, dn = nm.ellipj(u, **kw)
    assert abs(sn) <= 1.0 and abs(cn) <= 1.0 and dn <= 1.0, (u, kw, sn, cn, dn)
    # dn >= k' = sqrt(m1); sqrt(m1) itself is correctly rounded, dn is a rounded
    # long-double quotient: allow one ulp.
    assert dn >= np.nextafter(math.sqrt(m1), 0.0), (u, kw, dn, math.sqrt(m1))


@with_edges
@given(u=log_u, j=exponent, kind=kinds)
def test_parity(u, j, kind):
    """sn odd, cn and dn even: exactly (the reduction works on |u|)."""
    kw, _, _ = param(j, kind)
    sp, cp, dp = nm.ellipj(u, **kw)
    sm, cm, dm = nm.ellipj(-u, **kw)
    assert (sm, cm, dm) == (-sp, cp, dp)


def test_m1_zero_and_m_zero_exact_edges():
    u = np.array([-800.0, -3.0, 0.0, 0.7, 40.0, 800.0])
    sn, cn, dn = nm.ellipj(u, m1=0.0)
    with np.errstate(over="ignore"):
        sech = 1.0 / np.cosh(u)
    rtol, atol = tol("jacobi", "edges")  # the float64 default (5 eps): a few roundings
    np.testing.assert_allclose(sn, np.tanh(u), rtol=rtol, atol=atol)
    np.testing.assert_allclose(cn, sech, rtol=rtol, atol=atol)
    np.testing.assert_array_equal(cn, dn)
    sn, cn, dn = nm.ellipj(u, 0.0)
    np.testing.assert_array_equal(sn, np.sin(u))
    np.testing.assert_array_equal(cn, np.cos(u))
    np.testing.assert_array_equal(dn, 1.0)
    assert nm.ellipk(m1=0.0) == np.inf and nm.ellipe(m1=0.0) == 1.0


@given(u=st.floats(-50.0, 50.0), m=st.floats(0.5, 1.0))
def test_m_and_m1_paths_agree(u, m):
    """For m >= 1/2, 1 - m is exact, so the two spellings are bitwise identical."""
    assert nm.ellipj(u, m) == nm.ellipj(u, m1=1.0 - m)


# --- periodicity --------------------------------------------------------------
@needs_extended
@with_edges
@given(u=log_u, j=exponent, kind=kinds)
def test_periodicity(u, j, kind):
    """sn, cn change sign under u -> u + 2K, dn does not; all are 4K-periodic.

    The shifted argument ``u2 = fl(u + 2K)`` misses the true shift by
    ``delta = (u2 - u) - 2K`` (exact, from mpmath); the functions are
    1-Lipschitz (|sn'| = |cn dn|, |cn'| = |sn dn|, |dn'| = m |sn cn| <= 1), so
    the bound is ``|delta|`` plus the error at the two points (relative part
    ``rtol``, reduction part ``atol * (|u| + |u2| + K)``).
    """
    kw, _, _ = param(j, kind)
    K = float(nm.ellipk(**kw))
    assume(math.isfinite(K))  # m = 1 exactly: not periodic
    if abs(u) > 200.0:
        u = math.copysign(200.0, u)
    rtol, atol = tol("jacobi", "periodicity")
    Kref = ref_jacobi(0.0, tuple(kw.items()))[3]
    base = nm.ellipj(u, **kw)
    for shift, signs in ((2 * K, (-1, -1, 1)), (4 * K, (1, 1, 1)), (-2 * K, (-1, -1, 1))):
        u2 = u + shift
        with mpmath.workprec(4000):
            periods = round(shift / (2 * K))
            delta = float(abs((mpmath.mpf(u2) - mpmath.mpf(u)) - periods * 2 * Kref))
        got = nm.ellipj(u2, **kw)
        for name, g, b, s in zip(("sn", "cn", "dn"), got, base, signs):
            bound = delta + rtol * (abs(g) + abs(b)) + atol * (abs(u) + abs(u2) + K)
            assert abs(g - s * b) <= bound, (name, u, u2, kw, g, s * b, bound)


# --- the two limits, as exact inequalities --------------------------------------
def _unwrapped_amplitude(sn, cn, near):
    """am(u) from sn, cn: atan2 plus the multiple of 2 pi closest to ``near``."""
    phi0 = math.atan2(sn, cn)
    n = round((near - phi0) / (2 * math.pi))
    return phi0 + 2 * math.pi * n


@example(u=1000.0, j=6.0)
@example(u=1000.0, j=300.0)
@example(u=0.001, j=6.0)
@example(u=math.pi / 2, j=8.0)
@example(u=1000.0, j=10.0)
@given(u=st.builds(lambda t: 10.0**t, st.floats(-3.0, 3.0)), j=st.floats(6.0, 300.0))
def test_trigonometric_limit(u, j):
    """m -> 0 (DLMF 22.10.4-6 / the amplitude form am(u) = u - (m/4)(u - sin u cos u) + O(m^2)).

    With phi = am(u), u = F(phi|m), and 1 <= 1/sqrt(1 - x) <= 1 + x / (2 (1 - m)^(3/2))
    for 0 <= x <= m (mean-value theorem), integrating x = m sin^2 gives the exact
    two-sided bound   T <= u - phi <= T / (1 - m)^(3/2),   T = (m/4)(phi - sin phi cos phi):
    the deviation from the trigonometric limit is bounded by the first omitted
    term of the expansion.  Allowance: rounding of phi (atan2, the 2 pi n) and
    of sn, cn, proportional to 1 + u.
    """
    m = 10.0**-j
    sn, cn, dn = nm.ellipj(u, m)
    phi = _unwrapped_amplitude(sn, cn, u)
    T = (m / 4.0) * (phi - math.sin(phi) * math.cos(phi))
    _, atol = tol("jacobi", "limit")
    slack = atol * (1.0 + u)
    dev = u - phi
    assert T - slack <= dev <= T / (1.0 - m) ** 1.5 + slack, (u, m, dev, T, slack)
    # dn: 1 - dn = m sn^2 / (1 + dn), between (m/2) sn^2 and m sn^2 / (1 + sqrt(1 - m));
    # allowance: the rounding of 1 - dn and of dn.
    assert (m / 2.0) * sn * sn - atol <= 1.0 - dn <= m * sn * sn / (1.0 + math.sqrt(1.0 - m)) + atol


@example(t=0.5, j=300.0)
@example(t=0.999, j=300.0)
@example(t=0.999, j=16.0)
@example(t=0.25, j=20.0)
@example(t=0.9, j=6.0)
@given(t=st.floats(0.0, 0.999), j=st.floats(6.0, 300.0))
def test_hyperbolic_limit(t, j):
    """m -> 1 (DLMF 22.10.7-9), exact form: with phi = am(u) and v = gd^{-1}(phi),

    u = F(phi|m) = int_0^phi dt / sqrt(cos^2 + m1 sin^2) <= int_0^phi dt / cos = v, and
    by the tangent line of the convex y^(-1/2),  v - u <= (m1/2) int_0^phi sin^2/cos^3
    = (m1/4)(sinh v cosh v - v)   (the 22.10.7 first-order term).  From our
    outputs: sinh v = sn/cn, cosh v = 1/cn, v = asinh(sn/cn), for u = t K < K.
    So  0 <= v - u <= (m1/4)(sn/cn^2 - v); cn must be relatively accurate for
    this to hold when it is tiny.  Allowance proportional to 1 + v (asinh rounding).
    """
    m1 = 10.0**-j
    K = float(nm.ellipk(m1=m1))
    u = t * K
    sn, cn, dn = nm.ellipj(u, m1=m1)
    v = math.asinh(sn / cn)
    first = (m1 / 4.0) * ((sn / cn) * (1.0 / cn) - v)
    _, atol = tol("jacobi", "limit")
    slack = atol * (1.0 + v)
    assert -slack <= v - u <= first + slack, (u, m1, v - u, first, slack)
    # dn^2 = cn^2 + m1 sn^2: dn between cn and cn + k' (sum of positives, so this
    # holds relative to cn even where cn and dn are tiny).
    rtol, _ = tol("jacobi", "identity")
    assert cn * (1 - rtol) <= dn <= (cn + math.sqrt(m1)) * (1 + rtol)


# --- agreement with mpmath at 40 digits ------------------------------------------
def _check_against_mpmath(u, kw):
    """Bounds, and agreement within rtol |ref| + atol (|u| + K) scale, where the
    scale is 1 for sn (slope 1 at its zeros), k' for cn (slope k' at its zeros)
    and 0 for dn (never below k', so relative throughout)."""
    sn, cn, dn = nm.ellipj(u, **kw)
    assert abs(sn) <= 1.0 and abs(cn) <= 1.0 and 0.0 < dn <= 1.0, (u, kw, sn, cn, dn)
    rs, rc, rd, K = ref_jacobi(float(u), tuple(kw.items()))
    rtol, atol = tol("jacobi", "mpmath40")
    with mpmath.workprec(200):
        kp = float(mpmath.sqrt(exact_m1(kw)))
    reach = abs(u) + (float(K) if mpmath.isfinite(K) else 0.0)  # m = 1: no periods
    for name, g, r, scale in (("sn", sn, rs, 1.0), ("cn", cn, rc, kp), ("dn", dn, rd, 0.0)):
        bound = rtol * abs(float(r)) + atol * reach * scale
        err = _err(g, r)
        assert err <= bound, report_bad({"u": u, **kw, "f": name}, g, float(r), rtol, atol * reach * scale)


@needs_extended
@with_edges
@example(u=30.0, j=12.0, kind="m1")  # SciPy issue 8480
@given(u=log_u, j=exponent, kind=kinds)
def test_agrees_with_mpmath(u, j, kind):
    kw, _, _ = param(j, kind)
    _check_against_mpmath(u, kw)


@example(t=-0.35056485419649086, j=14.894481273107164, kind="m1")  # cn = 0.003 in the sech regime
@example(t=1.982040263834116, j=146.45, kind="m1")
@example(t=50.0, j=300.0, kind="m1")
@example(t=-49.5, j=12.0, kind="m")
@example(t=0.5, j=0.0, kind="m1")  # m = 0: sin, cos of pi/4
@example(t=1.0, j=16.0, kind="m1")  # cn(K) = 0, exactly a quarter period
@example(t=3.0, j=8.0, kind="m1")
@given(t=st.floats(-50.0, 50.0), j=exponent, kind=kinds)
def test_quarter_kernel_against_mpmath(t, j, kind):
    """jacobi_quarter_kernel(t, m1, m) = sn, cn, dn of t K(m), against mpmath (t K formed exactly there)."""
    assume(not (kind == "m" and 10.0**-j == 1.0))  # m = 1: K = inf, outside the kernel's m1 in (0, 1]
    kw, m, m1 = param(j, kind)
    sn, cn, dn = nm.jacobi_quarter_kernel(t, m1, m if kind == "m" else None)
    m1x = exact_m1(kw)
    with mpmath.workprec(_bits(m1x)):
        mx = 1 - m1x
        K = mpmath.ellipk(mx)
        u = mpmath.mpf(t) * K
        ref = [mpmath.ellipfun(f, u, m=mx) for f in ("sn", "cn", "dn")]
    rtol, atol = tol("jacobi quarter", "mpmath40")
    for name, g, r in zip(("sn", "cn", "dn"), (sn, cn, dn), ref):
        if (name, t % 2) in (("sn", 0.0), ("cn", 1.0)):  # sn(2 j K) = cn((2 j + 1) K) = 0 (mpmath: ~1e-297)
            assert g == 0.0, (name, t, kw, g)  # the exact reduction hits the zero exactly
            continue
        bound = (rtol + atol * float(K)) * abs(float(r)) + 1e-320  # subnormal t: each step rounds at 5e-324
        assert _err(g, r) <= bound, report_bad({"t": t, **kw, "f": name}, g, float(r), rtol + atol * float(K), 0.0)


@needs_extended
@example(n=1, t=16.0, s=1.0, j=300.0, kind="m1")
@example(n=1, t=10.0, s=-1.0, j=12.0, kind="m1")
@example(n=2, t=16.0, s=-1.0, j=20.0, kind="m1")
@example(n=3, t=8.0, s=1.0, j=1.0, kind="m1")
@example(n=4, t=12.0, s=1.0, j=30.0, kind="m")
@given(n=st.integers(-8, 8), t=st.floats(0.0, 16.0), s=st.sampled_from([-1.0, 1.0]), j=exponent, kind=kinds)
def test_agrees_with_mpmath_near_multiples_of_K(n, t, s, j, kind):
    """u = n K +- 10^-t: next to the zeros of sn (even n) and cn (odd n)."""
    kw, _, _ = param(j, kind)
    K = float(nm.ellipk(**kw))
    assume(math.isfinite(K))
    u = n * K + s * 10.0**-t * max(1.0, K)
    _check_against_mpmath(u, kw)


@needs_extended
@pytest.mark.parametrize("u, m1", [(30.0, 1e-12), (30.0, 1e-16), (30.0, 1e-20), (30.0, 1e-30),
                                   (30.0, 1e-300), (200.0, 1e-16), (1000.0, 1e-100)])
def test_near_one_pinned(u, m1):
    """The SciPy-8480 regime: |cn| <= 1 and agreement with mpmath, tiny cn relative."""
    sn, cn, dn = nm.ellipj(u, m1=m1)
    assert abs(sn) <= 1 and abs(cn) <= 1 and abs(dn) <= 1
    _check_against_mpmath(u, {"m1": m1})


def test_scipy_ellipj_fails_near_m_equal_1():
    """Why this layer exists: scipy.special.ellipj(30, 1 - 1e-12) is wrong (|cn| > 1).

    Skips (does not fail) if SciPy has been fixed; the reason then is only that
    SciPy cannot take m1 for parameters closer to 1 than a float m can say.
    """
    u, m = 30.0, 1.0 - 1e-12
    kw = {"m1": 1.0 - m}  # exact: the same parameter as the float m
    ref = ref_jacobi(u, tuple(kw.items()))
    scipy_vals = sc.ellipj(u, m)[:3]
    ours = nm.ellipj(u, **kw)
    scipy_err = max(_err(g, r) / abs(float(r)) for g, r in zip(scipy_vals, ref[:3]))
    ours_err = max(_err(g, r) / abs(float(r)) for g, r in zip(ours, ref[:3]))
    target, _ = tol("elliptic", "boost")  # the layer's accuracy target, 1e-13
    if scipy_err <= target:
        pytest.skip(f"scipy.special.ellipj is accurate here now (rel err {scipy_err:.1e}): SciPy issue "
                    "8480 fixed; this layer is still needed for m1 closer to 0 than a float m can say")
    rtol, _ = tol("jacobi", "mpmath40")
    print(f"\nscipy.special.ellipj(30, 1 - 1e-12) = {tuple(map(float, scipy_vals))}: rel err {scipy_err:.2e}; "
          f"asymptotics.numeric: rel err {ours_err:.2e}")
    assert ours_err <= rtol, ours_err
    # SciPy is off by orders of magnitude (SciPy 1.17: sn = 1.00000000000025 > 1,
    # cn = -1.336, relative error 1.6).
    assert scipy_err > 1e6 * ours_err, (scipy_err, ours_err)


# --- modulus wrappers ---------------------------------------------------------------
@needs_extended
@example(u=4.0, k=1.0 + 2.0**-21)
@example(u=-3.5, k=1.06)
@example(u=0.75, k=1.655740737915039)
@example(u=100.0, k=7.0)
@example(u=30.0, k=1.0 - 2.0**-40)
@example(u=30.0, k=1.0)
@example(u=30.0, k=0.0)
@given(u=st.floats(-100.0, 100.0), k=st.one_of(st.floats(0.0, 10.0), st.floats(0.999, 1.001)))
def test_modulus_against_mpmath(u, k):
    """ellipj_modulus for k <= 1 (m1 = (1-k)(1+k)) and k > 1 (reciprocal-modulus
    transformation) against mpmath ellipfun(m = k^2), which takes m > 1 too."""
    got = nm.ellipj_modulus(u, k)
    with mpmath.workprec(300):
        m = mpmath.mpf(k) ** 2
        ref = [mpmath.re(mpmath.ellipfun(f, mpmath.mpf(u), m=m)) for f in ("sn", "cn", "dn")]
        # quarter period of the functions actually evaluated (of 1/k in k u when k > 1)
        Kq = mpmath.ellipk(1 / m) if k > 1 else (mpmath.ellipk(m) if k < 1 else mpmath.mpf(0))
    rtol, atol = tol("jacobi", "mpmath40")
    reach = max(k, 1.0) * abs(u) + float(Kq)
    for name, g, r in zip(("sn", "cn", "dn"), got, ref):
        bound = rtol * abs(float(r)) + atol * reach
        assert _err(g, r) <= bound, (name, u, k, g, float(r))


@given(k=st.floats(-1.0, 1.0), phi=st.floats(-50.0, 50.0))
def test_modulus_integrals_even_in_k(k, phi):
    assert nm.ellipk_modulus(k) == nm.ellipk_modulus(-k)
    assert nm.ellipe_modulus(k) == nm.ellipe_modulus(-k)
    assert nm.ellipkinc_modulus(phi, k) == nm.ellipkinc_modulus(phi, -k)
    assert nm.ellipeinc_modulus(phi, k) == nm.ellipeinc_modulus(phi, -k)


# --- complete and incomplete integrals -------------------------------------------
def _rel(got, want):
    with mpmath.workprec(200):
        return float(abs(mpmath.mpf(float(got)) - want) / abs(want))


@needs_extended
@example(j=0.0, kind="m1")
@example(j=300.0, kind="m1")
@example(j=16.0, kind="m1")
@example(j=300.0, kind="m")
@example(j=1e-9, kind="m")
@given(j=exponent, kind=kinds)
def test_complete_integrals_against_mpmath(j, kind):
    kw, _, _ = param(j, kind)
    m1 = exact_m1(kw)
    with mpmath.workprec(_bits(m1)):
        m = 1 - m1
        K, E = mpmath.ellipk(m), mpmath.ellipe(m)
    rtol, _ = tol("ellint", "mpmath40")
    if m1 == 0:
        assert nm.ellipk(**kw) == np.inf and nm.ellipe(**kw) == 1.0
        return
    assert _rel(nm.ellipk(**kw), K) <= rtol, (kw, nm.ellipk(**kw), K)
    assert _rel(nm.ellipe(**kw), E) <= rtol, (kw, nm.ellipe(**kw), E)


@given(j=exponent, kind=kinds)
def test_legendre_relation(j, kind):
    """E K' + E' K - K K' = pi/2 (DLMF 19.7.1), where K' = K(m1): the same value
    passed once as m1 and once as m.  The terms grow like K, so the allowance is
    atol * (1 + K + K')."""
    p = 10.0**-j
    other = "m" if kind == "m1" else "m1"
    K, E = nm.ellipk(**{kind: p}), nm.ellipe(**{kind: p})
    Kp, Ep = nm.ellipk(**{other: p}), nm.ellipe(**{other: p})
    assume(math.isfinite(K) and math.isfinite(Kp))  # p = 1: K or K' is K(1) = inf
    _, atol = tol("ellint", "legendre")
    lhs = E * Kp + Ep * K - K * Kp
    assert abs(lhs - math.pi / 2) <= atol * (1 + K + Kp), (kind, p, lhs)


@needs_extended
@example(phi=1000.0, j=300.0, kind="m1")
@example(phi=-1000.0, j=16.0, kind="m1")
@example(phi=math.pi / 2, j=20.0, kind="m1")
@example(phi=1.5, j=300.0, kind="m")
@example(phi=1e-3, j=0.0, kind="m1")
@example(phi=201 * math.pi / 2, j=300.0, kind="m1")  # next to an odd multiple of pi/2,
@example(phi=201 * math.pi / 2 - 1e-8, j=300.0, kind="m1")  # where F has slope ~1/cos
@example(phi=3 * math.pi / 2 + 1e-12, j=20.0, kind="m1")
@given(phi=st.one_of(log_u, st.builds(lambda n, t, s: (n + 0.5) * math.pi + s * 10.0**-t,
                                      st.integers(-300, 300), st.floats(1.0, 15.0),
                                      st.sampled_from([-1.0, 1.0]))),
       j=exponent, kind=kinds)
def test_incomplete_integrals_against_mpmath(phi, j, kind):
    """F(phi|m), E(phi|m) against mpmath; phi log-uniform, or within 10^-t of
    (n + 1/2) pi, where F is steep (slope 1/Delta, Delta ~ |cos phi| for tiny m1)."""
    kw, _, _ = param(j, kind)
    m1 = exact_m1(kw)
    with mpmath.workprec(_bits(m1)):
        m = 1 - m1
        F, E = mpmath.ellipf(mpmath.mpf(phi), m), mpmath.ellipe(mpmath.mpf(phi), m)
    rtol, _ = tol("ellint", "mpmath40")
    if m1 == 0:
        # m = 1: F = atanh(sin phi) for |phi| < pi/2, +-inf beyond (odd in phi;
        # mpmath 1.3 returns +inf for negative phi there), E = 2q + sin(psi).
        if abs(phi) < math.pi / 2:
            with mpmath.workprec(200):
                F = mpmath.atanh(mpmath.sin(phi))
            assert _rel(nm.ellipkinc(phi, **kw), F) <= rtol, (phi, nm.ellipkinc(phi, **kw), F)
        else:
            assert nm.ellipkinc(phi, **kw) == math.copysign(math.inf, phi)
        assert _rel(nm.ellipeinc(phi, **kw), E) <= rtol, (phi, kw, nm.ellipeinc(phi, **kw), E)
        return
    assert _rel(nm.ellipkinc(phi, **kw), F) <= rtol, (phi, kw, nm.ellipkinc(phi, **kw), F)
    assert _rel(nm.ellipeinc(phi, **kw), E) <= rtol, (phi, kw, nm.ellipeinc(phi, **kw), E)


@given(t=st.floats(0.0, 0.999), j=exponent, kind=kinds)
def test_incomplete_integral_inverts_ellipj(t, j, kind):
    """F(am(u)|m) = u for 0 <= u < K, with am(u) = atan2(sn, cn).

    atan2 rounds phi by about eps * phi, which dF/dphi = 1/dn turns into
    eps * phi / dn; the rest (errors of sn, cn, F) is relative to u.  Bound:
    atol * (1 + u + phi / dn)."""
    kw, _, _ = param(j, kind)
    K = float(nm.ellipk(**kw))
    assume(math.isfinite(K))
    u = t * K
    sn, cn, dn = nm.ellipj(u, **kw)
    phi = math.atan2(sn, cn)
    _, atol = tol("ellint", "inversion")
    assert abs(nm.ellipkinc(phi, **kw) - u) <= atol * (1.0 + u + phi / dn), (u, kw)


@given(phi=st.floats(-20.0, 20.0), n=st.integers(-50, 50), j=exponent)
def test_quasi_periodicity(phi, n, j):
    """F(phi + n pi) = F(phi) + 2 n K and E likewise (DLMF 19.2.10), up to the
    rounding of phi + n pi (slope 1/dn <= 1/k' for F, <= 1 for E)."""
    m1 = 10.0**-j
    phi2 = phi + n * math.pi
    with mpmath.workprec(400):
        delta = float(abs(mpmath.mpf(phi2) - mpmath.mpf(phi) - n * mpmath.pi))
    K, E = nm.ellipk(m1=m1), nm.ellipe(m1=m1)
    _, atol = tol("ellint", "inversion")
    F1, F2 = nm.ellipkinc(phi, m1=m1), nm.ellipkinc(phi2, m1=m1)
    E1, E2 = nm.ellipeinc(phi, m1=m1), nm.ellipeinc(phi2, m1=m1)
    kp = math.sqrt(m1)
    assert abs(F2 - (F1 + 2 * n * K)) <= delta / kp + atol * (abs(F2) + abs(F1) + 1), (phi, n, m1)
    assert abs(E2 - (E1 + 2 * n * E)) <= delta + atol * (abs(E2) + abs(E1) + 1), (phi, n, m1)
