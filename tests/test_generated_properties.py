"""Property tests of the generated code against independent, self-certified mpmath references.

The references evaluate the DEFINING formulas with mpmath's own ``ellipk``,
``ellipe``, ``ellipfun``, ``findroot`` and ``quad`` (never a lambdify of the
generated expressions): Delta/L = 2 (1 - E/K) (Eq. delta-period-final),
P = q^2 + (1 - 2 k^2)/q^2 with q = 2 n K/L (Eq. p-periodic), h = -(2k/q)
cn(q s + eps K) (Eq. profile-period), and on the fold branch P = 2 - 16
(2 - m) K^2/L^2, Delta = 16 E K/L, xi = L/(2 sqrt(m) K), h = (8K/L) cos(s)
dn(2 s K/L) (Eqs. pressure-fold, Deltafold, localization-length,
localized-profile); the inversions by ``findroot`` on those formulas; the
Landau energy Delta G = 32 tau (G - tau/4) by quadrature of the envelope
energy of Eq. (H1star) over one period (Eq. Landau), and for m down to 1e-150
and m1 down to 1e-300 by its hypergeometric form (``r_landau_hyp``, checked
against the quadrature), compared relative to the size |A| + tau^2 |B| of
its two parts (Delta G = A - tau^2 B vanishes at tau = tau_F(m)).  Each reference
certifies itself: it is computed at two precisions (``DPS`` and ``DPS +
20`` digits, :func:`verify.references.certify.certified`) and the test fails
if fewer digits agree than the comparison needs.

Magnitudes are drawn log-uniformly; the hard edges are pinned by @example:
Delta/L from 1e-16 to 1/9 on the periodic branch, m from 1e-12 to
1 - 1e-15 (through m1) on the fold branch, L/lambda from 2 to 1e4
(lambda = 2 pi).  Where a quantity is ill-conditioned the bound is the
tabulated multiple of eps times the condition number kappa computed here
(relative change of the output per relative change of the float64 inputs
and intermediates), stated in each test.
"""

from __future__ import annotations

import functools
import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from asymptotics._generated import fold_f64 as F
from asymptotics._generated import fold_mp as FM
from asymptotics._generated import limits_f64 as LIM
from asymptotics._generated import periodic_f64 as P
from asymptotics._generated import periodic_mp as PM
from asymptotics._generated import series_f64 as S
from tests.tolerances import EPS, report_bad, tol
from verify.references.certify import certified

DPS = 40  # references at 40 and 60 digits
TWO_PI = 2 * math.pi


def _mpf(x):
    return mpmath.mpf(float(x)) if not isinstance(x, mpmath.mpf) else x


def cert_abs(fn, *args, scale, digits=22, dps=DPS):
    """Like :func:`cert`, but the two precisions must agree to ``10**-digits * scale`` (values that cross zero)."""
    with mpmath.workdps(dps):
        lo = fn(*args)
    with mpmath.workdps(dps + 20):
        hi = fn(*args)
        if abs(hi - lo) > mpmath.mpf(10) ** -digits * abs(scale):
            raise AssertionError(f"reference not certified: {lo} at {dps} digits, {hi} at {dps + 20} (scale {scale})")
    return hi


def cert(fn, *args, digits=22, dps=DPS, extra=20, **kwargs):
    """``fn(*args)`` (computing at the ambient precision) certified at ``dps`` and ``dps + 20`` digits.

    ``digits = 22`` leaves five digits beyond what a float64 comparison needs;
    a reference that cancels more than ``dps - 22`` digits fails loudly here
    instead of passing a wrong value.
    """
    return certified(fn, *args, dps=dps, extra=extra, digits=digits, **kwargs).value


# --------------------------------------------------------------------------- references (ambient precision)
def r_delta_over_L(k):
    # 1 - E/K cancels log10(1/k^2) digits: computed with that many more
    with mpmath.extradps(int(max(0, -2 * math.log10(float(k)))) + 5):
        mm = _mpf(k) ** 2
        v = 2 * (1 - mpmath.ellipe(mm) / mpmath.ellipk(mm))
    return +v


def r_m_of_t(t):
    """m with 2 (1 - E/K)(m) = t, by mpmath.findroot (t exact as given)."""
    t = _mpf(t)
    if t == 0:
        return mpmath.mpf(0)
    return mpmath.findroot(lambda x: 2 * (1 - mpmath.ellipe(x) / mpmath.ellipk(x)) - t, t,
                           tol=mpmath.mpf(2) ** (-2 * mpmath.mp.prec))


def r_k_of_t(t):
    return mpmath.sqrt(r_m_of_t(t))


def r_P(k, L, n):
    k = _mpf(k)
    q = 2 * n * mpmath.ellipk(k**2) / _mpf(L)
    return q**2 + (1 - 2 * k**2) / q**2


def r_P_comm(k):
    """P for L = N pi, n = N: q = 2K/pi."""
    k = _mpf(k)
    x2 = (2 * mpmath.ellipk(k**2) / mpmath.pi) ** 2
    return x2 + (1 - 2 * k**2) / x2


def r_two_minus_P(k):
    # 2 - P cancels log10(1/k^2) digits: computed with that many more
    with mpmath.extradps(int(max(0, -2 * math.log10(float(k)))) + 5):
        return +(2 - r_P_comm(k))


def r_P_of_t(t):
    mm = r_m_of_t(t)
    x2 = (2 * mpmath.ellipk(mm) / mpmath.pi) ** 2
    return x2 + (1 - 2 * mm) / x2


def r_profile_periodic(s, k, L, n):
    k, s, L = _mpf(k), _mpf(s), _mpf(L)
    Kv = mpmath.ellipk(k**2)
    q = 2 * n * Kv / L
    u = q * s + (Kv if n % 2 == 0 else 0)
    return -(2 * k / q) * mpmath.ellipfun("cn", u, m=k**2)


def _fold_m(m=None, m1=None):
    """The exact parameter (1 - m1 formed exactly: extra bits for a tiny m1)."""
    if m1 is not None:
        return 1 - _mpf(m1)
    return _mpf(m)


def _fold_prec(m1):
    return 0 if m1 is None else int(max(0, -math.log10(float(m1)))) + 5


def r_fold(which, m=None, m1=None, L=1.0):
    with mpmath.extradps(_fold_prec(m1)):
        mm = _fold_m(m, m1)
        Kv, L = mpmath.ellipk(mm), _mpf(L)
        if which == "P":
            v = 2 - 16 * (2 - mm) * Kv**2 / L**2
        elif which == "Delta":
            v = 16 * mpmath.ellipe(mm) * Kv / L
        elif which == "xi":
            v = L / (2 * mpmath.sqrt(mm) * Kv)
        else:
            v = Kv
    return +v


def r_fold_profile(s, m=None, m1=None, L=1.0):
    with mpmath.extradps(_fold_prec(m1)):
        mm = _fold_m(m, m1)
        Kv, s, L = mpmath.ellipk(mm), _mpf(s), _mpf(L)
        v = 8 * Kv / L * mpmath.cos(s) * mpmath.ellipfun("dn", 2 * s * Kv / L, m=mm)
    return +v


def _ek_of_y(y):
    mm = -mpmath.expm1(-y)  # m = 1 - exp(-y) without cancellation
    return mpmath.ellipe(mm) * mpmath.ellipk(mm)


def r_fold_y(tau):
    """y = -log(m1) with E K = tau (tau exact as given): bracketed, then polished by the secant method."""
    tau = _mpf(tau)
    # Bracketed (Illinois): E K - tau grows like y^2 at small y, where a secant start stalls.
    y = mpmath.findroot(lambda yy: _ek_of_y(yy) - tau, (mpmath.mpf(10) ** -40, 2 * tau + 2), solver="illinois",
                        tol=mpmath.mpf(2) ** (-2 * mpmath.mp.prec), verify=False)
    y = mpmath.findroot(lambda yy: _ek_of_y(yy) - tau, y, tol=mpmath.mpf(2) ** (-2 * mpmath.mp.prec), verify=False)
    # verify=False above: check the residual here, so that a stalled search cannot pass as a reference
    # (E K is evaluated at m = 1 - exp(-y) rounded, so its own accuracy is 2^-prec exp(y) relative)
    if not abs(_ek_of_y(y) - tau) <= mpmath.ldexp(tau, 20 - mpmath.mp.prec) * (1 + mpmath.exp(y)):
        raise ArithmeticError(f"r_fold_y did not converge at tau = {tau}: y = {y}")
    return y


def kappa_y(y):
    """d log y / d log tau at y (tau = E K): the condition number of the fold inversion in y."""
    with mpmath.workdps(20):
        return _ek_of_y(y) / (y * mpmath.diff(_ek_of_y, y))


def r_landau(m, tau):
    """Delta G = 32 tau (G_env - tau/4), G_env = int_{-tau/2}^{tau/2} [H'^2 + H^2/4 - H^4/16] dS, H = Eq. (H1star).

    With u = 2 K S/tau and (d dn/du)^2 = (1 - dn^2)(dn^2 - m1) (DLMF 22.13.3
    with sn^2 = (1 - dn^2)/m, cn^2 = (dn^2 - m1)/m), one period, even integrand.
    """
    mm, tau = _mpf(m), _mpf(tau)
    Kv, A2, m1 = mpmath.ellipk(mm), 4 / (2 - mm), 1 - mm

    def g(u):
        d2 = mpmath.ellipfun("dn", u, m=mm) ** 2
        return A2 * (2 * Kv / tau) ** 2 * (1 - d2) * (d2 - m1) + A2 * d2 / 4 - A2**2 * d2**2 / 16

    G = tau / Kv * mpmath.quad(g, [0, Kv])
    return 32 * tau * (G - tau / 4)


def _check(inputs, got, wanted, rtol, atol=0.0):
    got = np.atleast_1d(np.asarray(got, dtype=float))
    wanted = np.atleast_1d(np.asarray([float(w) for w in np.atleast_1d(wanted)]))
    ok = np.abs(got - wanted) <= atol + rtol * np.abs(wanted)
    assert ok.all(), report_bad(inputs, got, wanted, rtol, atol)


def _check_mp(inputs, got, wanted, rtol):
    with mpmath.workdps(DPS + 20):
        err = abs(mpmath.mpf(got) - wanted) / abs(wanted)
    assert err <= rtol, f"{inputs}: got {got}, wanted {wanted}, rel diff {mpmath.nstr(err, 3)} > {rtol:.3g}"


log_k = st.floats(-8.0, math.log10(0.999), allow_nan=False)
log_t = st.floats(-16.0, math.log10(1 / 9), allow_nan=False)
log_Lr = st.floats(math.log10(2.0), 4.0, allow_nan=False)  # log10(L/lambda)


# --------------------------------------------------------------------------- periodic branch
@given(log_k)
@example(-8.0)
@example(math.log10(0.999))
@example(math.log10(1 / 3))
def test_delta_over_L_of_k(lk):
    k = 10.0**lk
    rtol, atol = tol("Delta/L", "periodic", "generated")
    _check({"k": k}, P.periodic_delta_over_L_of_k(k), cert(r_delta_over_L, k), rtol, atol)
    L = 100.0
    _check({"k": k, "L": L}, P.periodic_delta_of_k(k, L), L * cert(r_delta_over_L, k), rtol + EPS, atol)


@given(log_t, log_Lr)
@example(-16.0, math.log10(2.0))
@example(math.log10(1 / 9), 4.0)
@example(-16.0, 4.0)
def test_k_of_delta(lt, lr):
    # kappa = d log k / d log t = t/(2 m dt/dm) -> 1/2 as t -> 0, <= 0.6 up to t = 1/9: well conditioned.
    L = TWO_PI * 10.0**lr
    Delta = 10.0**lt * L
    t = Delta / L  # the float64 t the generated code forms (one rounding, amplified by 1/2)
    rtol, atol = tol("k(Delta)", "periodic", "generated")
    _check({"Delta": Delta, "L": L}, P.periodic_k_of_delta(Delta, L), cert(r_k_of_t, t), rtol, atol)


@given(log_k, log_Lr, st.integers(1, 60))
@example(-8.0, math.log10(2.0), 1)
@example(math.log10(0.999), 4.0, 60)
@example(math.log10(math.sqrt(0.5)), 0.5, 3)  # 1 - 2 k^2 = 0
def test_P_of_k(lk, lr, n):
    k, L = 10.0**lk, TWO_PI * 10.0**lr
    want = cert(r_P, k, L, n)
    with mpmath.workdps(20):
        q = 2 * n * mpmath.ellipk(_mpf(k) ** 2) / _mpf(L)
        # kappa = (q^2 + |1 - 2k^2|/q^2 + 2k^2/q^2)/|P| (the terms' sizes over the sum)
        kappa = float((q**2 + abs(1 - 2 * _mpf(k) ** 2) / q**2 + 2 * _mpf(k) ** 2 / q**2) / abs(want))
    rtol, atol = tol("P", "periodic", "generated")
    _check({"k": k, "L": L, "n": n, "kappa": kappa}, P.periodic_P_of_k(k, L, n), want, rtol * kappa, atol)


@given(log_k, st.integers(4, 20000))
@example(-8.0, 4)
@example(math.log10(0.999), 20000)
def test_P_commensurate_and_two_minus_P(lk, N):
    k, L = 10.0**lk, N * math.pi
    rtol, atol = tol("P", "periodic", "generated")
    _check({"k": k}, P.periodic_P_commensurate_of_k(k, L), cert(r_P_comm, k), rtol, atol)
    two = cert(r_two_minus_P, k)
    with mpmath.workdps(30):
        x2 = (2 * mpmath.ellipk(_mpf(k) ** 2) / mpmath.pi) ** 2
        # 2 - P = (2 m - (x^2 - 1)^2)/x^2: kappa of the difference of the two terms.
        kappa2 = float((2 * _mpf(k) ** 2 + (x2 - 1) ** 2) / abs(2 * _mpf(k) ** 2 - (x2 - 1) ** 2))
    rtol2, atol2 = tol("2-P", "periodic", "generated")
    # 2 - P is well conditioned (kappa2 ~ 1) except where 2m = (x^2 - 1)^2, i.e. P = 2 again.
    _check({"k": k, "kappa": kappa2}, P.periodic_two_minus_P_commensurate_of_k(k, L), two, rtol2 * kappa2, atol2)


@given(log_t, st.integers(4, 20000))
@example(-16.0, 4)
@example(math.log10(1 / 9), 20000)
def test_P_of_delta_composed(lt, N):
    # P(Delta) = P_comm(k(Delta)): dlogP/dlogt = t P'(t)/P <= 0.25 for t <= 1/9 (P ~ 2 - 2t): well conditioned.
    L = N * math.pi
    Delta = 10.0**lt * L
    got = P.periodic_P_commensurate_of_k(P.periodic_k_of_delta(Delta, L), L)
    rtol, atol = tol("P(Delta)", "periodic", "generated")
    _check({"Delta": Delta, "L": L}, got, cert(r_P_of_t, Delta / L), rtol, atol)


@given(st.floats(-0.5, 0.5), log_k, log_Lr, st.integers(1, 20))
@example(0.5, -8.0, 4.0, 20)
@example(-0.5, math.log10(0.999), math.log10(2.0), 1)
def test_periodic_profile(frac, lk, lr, n):
    k, L = 10.0**lk, TWO_PI * 10.0**lr
    s = frac * L
    with mpmath.workdps(20):
        Kv = mpmath.ellipk(_mpf(k) ** 2)
        amp = float(k * L / (n * Kv))
        u = float(abs(2 * n * Kv * s / L) + Kv)
    want = cert_abs(r_profile_periodic, s, k, L, n, scale=amp)  # h crosses zero: absolute digits
    rtol, atol = tol("profile", "periodic", "generated")
    # cn(u) near its zeros: absolute error per unit amplitude grows with |u| (argument rounding eps*|u|).
    _check({"s": s, "k": k, "L": L, "n": n}, P.periodic_profile_of_k(s, k, L, n), want, rtol, atol * amp * (1 + u))


# --------------------------------------------------------------------------- fold branch
fold_param = st.one_of(
    st.tuples(st.just("m"), st.floats(-12.0, math.log10(0.5))),
    st.tuples(st.just("m1"), st.floats(-15.0, math.log10(0.5))),
)


def _fold_kw(which, lv):
    v = 10.0**lv
    return ({"m": v}, {"m": v}) if which == "m" else ({"m": None, "m1": v}, {"m1": v})


@given(fold_param, log_Lr)
@example(("m", -12.0), math.log10(2.0))
@example(("m1", -15.0), 4.0)
@example(("m1", -15.0), math.log10(2.0))
@example(("m", -12.0), 4.0)
def test_fold_P_Delta_xi(par, lr):
    which, lv = par
    L = TWO_PI * 10.0**lr
    kw, rk = _fold_kw(which, lv)
    inputs = {which: 10.0**lv, "L": L}
    m_arg = kw.pop("m")
    Pref = cert(r_fold, "P", L=L, **rk)
    with mpmath.workdps(20):
        # P = 2 - 16 (2 - m) K^2/L^2; kappa = (2 + 16 (2 - m) K^2/L^2)/|P| (large only where P crosses 0).
        kappa = float((4 - Pref) / abs(Pref))
    rtol, atol = tol("fold P", "fold", "generated")
    _check(inputs, F.fold_P_of_m(m_arg, L, **kw), Pref, rtol * kappa, atol)
    rtol, atol = tol("fold Delta", "fold", "generated")
    _check(inputs, F.fold_delta_of_m(m_arg, L, **kw), cert(r_fold, "Delta", L=L, **rk), rtol, atol)
    _check(inputs, F.fold_xi_of_m(m_arg, L, **kw), cert(r_fold, "xi", L=L, **rk), rtol, atol)


@given(st.floats(-0.5, 0.5), fold_param, log_Lr)
@example(0.5, ("m1", -15.0), 4.0)
@example(0.0, ("m", -12.0), math.log10(2.0))
def test_fold_profile(frac, par, lr):
    which, lv = par
    L = TWO_PI * 10.0**lr
    s = frac * L
    kw, rk = _fold_kw(which, lv)
    Kv = float(cert(r_fold, "K", L=L, **rk))
    want = cert_abs(functools.partial(r_fold_profile, L=L, **rk), s, scale=8 * Kv / L)  # h crosses zero
    m_arg = kw.pop("m")
    rtol, atol = tol("profile", "fold", "generated")
    # dn's argument 2 s K/L <= K is rounded: absolute error per unit amplitude A0 = 8K/L ~ eps (1 + K).
    _check({"s": s, which: 10.0**lv, "L": L}, F.fold_profile_of_m(s, m_arg, L, **kw), want, rtol,
           atol * (8 * Kv / L) * (1 + Kv))


@given(fold_param, log_Lr)
@example(("m", -6.0), math.log10(2.0))
@example(("m1", -15.0), 4.0)
@example(("m1", -15.0), math.log10(2.0))
def test_fold_inversion(par, lr):
    which, lv = par
    assume(not (which == "m" and lv < -6.0))  # Delta - Delta_F ~ m^2: below m = 1e-6 Delta rounds to Delta_F
    L = TWO_PI * 10.0**lr
    _, rk = _fold_kw(which, lv)
    with mpmath.workdps(30):
        Delta = float(r_fold("Delta", L=L, **rk))
    assume(4 * math.pi**2 / L < Delta < L)
    m, m1 = F.fold_m_m1_of_delta(Delta, L)
    tau = _mpf(Delta) * _mpf(L) / 16  # exact product of the floats; the generated code rounds it (1 eps)
    y = cert(r_fold_y, tau)
    with mpmath.workdps(DPS):
        m_ref, m1_ref = -mpmath.expm1(-y), mpmath.exp(-y)
        # relative condition numbers of m and m1 w.r.t. tau: dm/m = (m1 y/m) dy/y, dm1/m1 = -y dy/y
        ky = abs(kappa_y(y))
        kap_m, kap_m1 = float(ky * m1_ref * y / m_ref), float(ky * y)
    rtol, atol = tol("fold m(Delta)", "fold", "generated")
    if m_ref < 0.5:
        _check({"Delta": Delta, "L": L, "kappa": kap_m}, m, m_ref, rtol * (1 + kap_m), atol)
    else:
        _check({"Delta": Delta, "L": L, "kappa": kap_m1}, m1, m1_ref, rtol * (1 + kap_m1), atol)


def test_fold_inversion_array_mixing_every_range():
    # One array through all the kernel's ranges (Delta_F itself, the table below Delta L/16 = 12, the large-tau
    # expansion to 40, the closed form beyond, m1 underflowing beyond 372): each element as it is alone, shape kept.
    L = 100.0
    DF = 4 * math.pi**2 / L
    D = np.array([[DF, DF * (1 + 1e-12), 0.5, 1.2, 1.9199], [1.92, 2.5, 3.2, 3.21, 7.0], [20.0, 59.9, 60.0, 61.0, 99.0]])
    m, m1 = F.fold_m_m1_of_delta(D, L)
    assert m.shape == m1.shape == D.shape
    for i, j in np.ndindex(D.shape):
        mi, m1i = F.fold_m_m1_of_delta(float(D[i, j]), L)
        assert (m[i, j], m1[i, j]) == (mi, m1i), (D[i, j], m[i, j], mi)
    assert (m[0, 0], m1[0, 0]) == (0.0, 1.0) and m1[2, 4] == 0.0 and m[2, 4] == 1.0


@pytest.mark.parametrize("L", [4 * math.pi, 10.0, 7.3, 100.0, 1e4])
def test_fold_inversion_at_delta_F(L):
    # At Delta = Delta_F (the float64 4 pi^2/L) the fold has m = 0 in both backends (a bisection step from
    # y = 0 was once returned there, m = 0.969); just above it m follows m = sqrt(8 t) (Eq. weak-localization
    # series, leading term), t = L (Delta - Delta_F)/pi^2; below Delta_F by more than the rounding: an error.
    DF = 4 * math.pi**2 / L
    assert F.fold_m_m1_of_delta(DF, L) == (0.0, 1.0)
    assert FM.fold_m_m1_of_delta(DF, L)[0] == 0
    D = DF * (1 + 1e-9)
    t = L * (D - DF) / math.pi**2
    m, _ = F.fold_m_m1_of_delta(D, L)
    assert abs(m / math.sqrt(8 * t) - 1) < 4 * math.sqrt(t), (m, t)  # next term -4 s^2 (relative ~ sqrt(2 t))
    with pytest.raises(ValueError, match="Delta"):
        F.fold_m_m1_of_delta(DF * (1 - 1e-12), L)


# --------------------------------------------------------------------------- the mpmath modules (30 digits)
MP_DPS = 30


@given(log_k, log_Lr, st.integers(1, 20))
@example(-8.0, math.log10(2.0), 1)
@example(math.log10(0.999), 4.0, 20)
def test_mp_periodic(lk, lr, n):
    k, L = 10.0**lk, TWO_PI * 10.0**lr
    rtol = tol("forward", "any", "mp30")[0]
    with mpmath.workdps(MP_DPS):
        got_dl = PM.periodic_delta_over_L_of_k(k)
        got_P = PM.periodic_P_of_k(k, L, n)
        got_2P = PM.periodic_two_minus_P_commensurate_of_k(k, 7 * math.pi)
    _check_mp({"k": k}, got_dl, cert(r_delta_over_L, k, dps=50, digits=35), rtol)
    with mpmath.workdps(20):
        q = 2 * n * mpmath.ellipk(_mpf(k) ** 2) / _mpf(L)
        kappa = (q**2 + 1 / q**2) / abs(q**2 + (1 - 2 * _mpf(k) ** 2) / q**2)
    _check_mp({"k": k, "L": L, "n": n}, got_P, cert(r_P, k, L, n, dps=50, digits=35), rtol * float(1 + kappa))
    _check_mp({"k": k}, got_2P, cert(r_two_minus_P, k, dps=50, digits=35), rtol)


@given(log_t, log_Lr)
@example(-16.0, math.log10(2.0))
@example(math.log10(1 / 9), 4.0)
def test_mp_periodic_inversion(lt, lr):
    # well conditioned (kappa <= 0.6, see test_k_of_delta); Delta and L are the floats given.
    L = TWO_PI * 10.0**lr
    Delta = 10.0**lt * L
    with mpmath.workdps(MP_DPS):
        got = PM.periodic_k_of_delta(Delta, L)
    want = cert(lambda: r_k_of_t(_mpf(Delta) / _mpf(L)), dps=50, digits=35)
    _check_mp({"Delta": Delta, "L": L}, got, want, tol("k(Delta)", "periodic", "mp30")[0])


@given(fold_param, log_Lr)
@example(("m", -3.0), math.log10(2.0))
@example(("m1", -15.0), 4.0)
@example(("m", math.log10(0.5)), 1.0)
def test_mp_fold(par, lr):
    which, lv = par
    L = TWO_PI * 10.0**lr
    kw, rk = _fold_kw(which, lv)
    m_arg = kw.pop("m")
    rtol = tol("forward", "any", "mp30")[0]
    with mpmath.workdps(MP_DPS):
        gP, gD = FM.fold_P_of_m(m_arg, L, **kw), FM.fold_delta_of_m(m_arg, L, **kw)
    Pref = cert(r_fold, "P", L=L, dps=50, digits=35, **rk)
    kappa = float((4 - Pref) / abs(Pref))
    _check_mp({which: 10.0**lv, "L": L}, gP, Pref, rtol * (1 + kappa))
    _check_mp({which: 10.0**lv, "L": L}, gD, cert(r_fold, "Delta", L=L, dps=50, digits=35, **rk), rtol)
    # the inversion at 30 digits, from the 30-digit Delta it returns to a parameter (rounding of Delta: kappa)
    assume(which == "m1" or lv > -3.5)  # kappa_y ~ 1/m^2: at m < 3e-4 30 digits leave fewer than 20
    with mpmath.workdps(MP_DPS):
        Dmp = +gD
        assume(4 * mpmath.pi**2 / L < Dmp < L)
        m, m1 = FM.fold_m_m1_of_delta(Dmp, L)
    y = cert(lambda: r_fold_y(Dmp * _mpf(L) / 16), dps=60, digits=40)
    with mpmath.workdps(DPS):
        ky = abs(kappa_y(y))
        m_ref, m1_ref = -mpmath.expm1(-y), mpmath.exp(-y)
        kap = float(ky * y * (m1_ref / m_ref if m_ref < 0.5 else 1))
    rtol_inv = tol("fold m(Delta)", "fold", "mp30")[0]
    if m_ref < 0.5:
        _check_mp({"Delta": Dmp, "L": L, "kappa": kap}, m, m_ref, rtol_inv * (1 + kap))
    else:
        _check_mp({"Delta": Dmp, "L": L, "kappa": kap}, m1, m1_ref, rtol_inv * (1 + kap))


# --------------------------------------------------------------------------- limits, Landau, series
@given(st.floats(-15.0, -3.0), log_Lr)
@example(-15.0, 4.0)
def test_infinite_sheet_limit_order(lm1, lr):
    # (2 - P)/(Delta^2/16) = (2 - m)/E^2 = 1 + O(m1 log(1/m1)) (DLMF 19.12.2): the error falls at that order,
    # so |P_inf - P| <= 2 m1 (1 + log(1/m1)) (2 - P), plus the rounding of P_inf (4 eps |P|).
    m1, L = 10.0**lm1, TWO_PI * 10.0**lr
    D = float(cert(r_fold, "Delta", m1=m1, L=L))
    Pref = cert(r_fold, "P", m1=m1, L=L)
    bound = 2 * m1 * (1 + abs(math.log(m1))) * float(2 - Pref) + 4 * EPS * abs(float(Pref))
    _check({"m1": m1, "L": L}, LIM.infinite_sheet_P_of_delta(D), Pref, 0.0, bound)


@functools.lru_cache(maxsize=None)
def _landau_terms():
    """sum |terms| / |denominator| of the exact Delta G in K and R_D, as the generator writes it.

    Used only for the rounding bound of the float64 formula (the reference is the quadrature).
    """
    from asymptotics import codegen, landau
    from asymptotics.jacobi import K
    from asymptotics.rewrites import carlson_rd, to_carlson

    mm, tau = landau.m, landau.tau
    expr = to_carlson(landau.landau_energy(codegen._landau_density()), mm)
    num, den = sp.fraction(sp.together(expr))
    Ks, Rs = sp.symbols("K_ R_")
    num = sp.expand(num.subs({K(mm): Ks, carlson_rd(0, 1 - mm, 1): Rs}))
    den = den.subs({K(mm): Ks})
    return sp.lambdify((mm, tau, Ks, Rs), sum(abs(t) for t in num.as_ordered_terms()) / abs(den), "mpmath")


def kappa_landau(mv, tauv, value):
    """Rounding bound of the generated exact formula: sum of |terms| / |Delta G|.

    About 10.3/m at small m (nine O(1) terms sum to O(m)).
    """
    with mpmath.workdps(20):
        mm = _mpf(mv)
        s_abs = _landau_terms()(mm, _mpf(tauv), mpmath.ellipk(mm), mpmath.elliprd(0, 1 - mm, 1))
        return float(s_abs / abs(value))


def r_landau_hyp(m=None, tau=1.0, m1=None):
    """Delta G = 8 m^2/(2 - m)^2 [4 pi (2 - m) K F - tau^2 (1 - pi F/(4 K))], F = 2F1(1/2, 3/2; 3; m).

    From Delta G in K, E (:func:`asymptotics.landau.landau_energy`) with
    ``(2 - m) E - 2 m1 K = (3 pi/16) m^2 F`` (the series of
    ``int_0^{pi/2} 3 m^2 sin^2 cos^2/Delta``, DLMF 15.2.1 term by term); no
    cancellation at small m, so it reaches m = 1e-150 at 30 digits.  Checked
    against the quadrature :func:`r_landau` (``test_landau_hypergeometric_reference``).
    Returns the two parts ``(A, tau^2 B)`` with Delta G = A - tau^2 B.
    """
    with mpmath.extradps(_fold_prec(m1)):
        mm, tau = _fold_m(m, m1), _mpf(tau)
        Kv, F = mpmath.ellipk(mm), mpmath.hyp2f1(0.5, 1.5, 3, mm)
        pre = 8 * mm**2 / (2 - mm) ** 2
        A, B = pre * 4 * mpmath.pi * (2 - mm) * Kv * F, pre * tau**2 * (1 - mpmath.pi * F / (4 * Kv))
    return +A, +B


def cert_landau_hyp(m=None, tau=1.0, m1=None, digits=22):
    """The two parts of :func:`r_landau_hyp`, each certified at ``DPS`` and ``DPS + 20`` digits."""
    return tuple(cert(lambda i=i: r_landau_hyp(m, tau, m1)[i], digits=digits) for i in (0, 1))


def _check_landau(inputs, got, A, B):
    """|got - (A - B)| <= rtol (|A| + |B|): the generated Delta G against its reference parts."""
    rtol, _ = tol("Delta G", "landau-scale", "generated")
    with mpmath.workdps(DPS):
        want, scale = A - B, abs(A) + abs(B)
        err = abs(_mpf(float(got)) - want)
    assert err <= rtol * scale, (f"{inputs}: got {float(got)!r}, wanted {mpmath.nstr(want, 20)}, "
                                 f"error {float(err / scale) / EPS:.2f} eps of |A| + tau^2|B| > {rtol / EPS:.0f} eps")


@settings(max_examples=8)
@given(st.floats(-4.0, math.log10(0.999)), st.floats(0.0, math.log10(30.0)))
@example(math.log10(0.999), math.log10(math.sqrt(8) * math.pi))  # tau = tau_F
@example(-4.0, 1.0)
def test_landau_energy_exact(lm, ltau):
    # quadrature at 25 and 35 digits: the reference's own cancellation G - tau/4 costs up to 12 digits here;
    # Delta G is A - tau^2 B exactly (a polynomial in tau^2), so the two parts come from tau and 2 tau
    mv, tauv = 10.0**lm, 10.0**ltau
    g1 = cert(r_landau, mv, tauv, dps=25, extra=10, digits=10)
    g2 = cert(r_landau, mv, 2 * tauv, dps=25, extra=10, digits=10)
    B = (g1 - g2) / 3
    _check_landau({"m": mv, "tau": tauv}, LIM.landau_energy_of_m(mv, tauv), g1 + B, B)


def test_landau_hypergeometric_reference():
    # the hypergeometric reference equals the quadrature of the envelope energy (two independent routes)
    for mv, tauv in ((0.3, 2.0), (0.01, 9.0), (0.9, 20.0), (1e-3, 1.0)):
        A, B = cert_landau_hyp(mv, tauv, digits=25)
        q = cert(r_landau, mv, tauv, dps=30, digits=20)
        with mpmath.workdps(DPS):
            assert abs(q - (A - B)) <= mpmath.mpf(10) ** -19 * (abs(A) + abs(B)), (mv, tauv, q, A - B)


_SWITCH_M = 1 / 64  # asymptotics.codegen.LANDAU_SWITCH_M: the series below, the closed form from there
_NEAR_ONE = 1e-2  # asymptotics.kernels.LANDAU_W_NEAR_ONE: the E/K form of w below this m1


@given(st.floats(-150.0, math.log10(0.5)), st.floats(-1.0, math.log10(30.0)))
@example(-150.0, 1.0)  # Delta G ~ 1e-300: the smallest m whose Delta G is a normal float
@example(math.log10(np.nextafter(_SWITCH_M, 0)), 1.0)  # the last point of the series
@example(math.log10(_SWITCH_M), 1.0)  # the first of the closed form
@example(math.log10(_SWITCH_M), math.log10(math.sqrt(8.5) * math.pi))  # near the zero in tau
@example(-2.5, math.log10(30.0))
def test_landau_energy_small_m(lm, ltau):
    mv, tauv = 10.0**lm, 10.0**ltau
    A, B = cert_landau_hyp(mv, tauv)
    _check_landau({"m": mv, "tau": tauv}, LIM.landau_energy_of_m(mv, tauv), A, B)


@given(st.floats(-300.0, math.log10(0.5)), st.floats(-1.0, math.log10(30.0)))
@example(-300.0, 30.0)
@example(math.log10(np.nextafter(_NEAR_ONE, 0)), 1.0)  # the E/K form of w
@example(math.log10(_NEAR_ONE), 1.0)  # the AGM tail
@example(-15.0, math.log10(math.sqrt(8) * math.pi))
def test_landau_energy_near_one(lm1, ltau):
    m1, tauv = 10.0**lm1, 10.0**ltau
    A, B = cert_landau_hyp(None, tauv, m1)
    _check_landau({"m1": m1, "tau": tauv}, LIM.landau_energy_of_m(None, tauv, m1=m1), A, B)


def test_landau_energy_array_mixing_the_forms():
    # one array through the series, the AGM form and the E/K form equals its elements alone (shape kept)
    m1 = np.array([[1 - 1e-3, 1 - 0.5 / 64], [0.5, 1e-9]])
    tau = np.array([2.0, 11.0])
    got = LIM.landau_energy_of_m(None, tau, m1=m1)
    assert got.shape == (2, 2)
    for i in range(2):
        for j in range(2):
            assert got[i, j] == LIM.landau_energy_of_m(None, tau[j], m1=m1[i, j])


@settings(max_examples=8)
@given(st.floats(-4.0, math.log10(0.2)), st.floats(0.0, math.log10(30.0)), st.sampled_from([2, 3, 4]))
@example(math.log10(0.2), math.log10(math.sqrt(8) * math.pi), 4)
def test_landau_series_first_omitted_term(lm, ltau, order):
    # The truncation error of sum_{j<=o} c_j m^j is bounded by twice the next truncation's correction
    # (m <= 0.2: the coefficients c_j(tau) grow slower than 2^j, so the tail is dominated by its first term).
    mv, tauv = 10.0**lm, 10.0**ltau
    want = cert(r_landau, mv, tauv, dps=25, extra=10, digits=10)
    nxt = {2: 3, 3: 4, 4: 6}[order]
    lo = getattr(LIM, f"landau_energy_series_m{order}")(mv, tauv)
    hi = getattr(LIM, f"landau_energy_series_m{nxt}")(mv, tauv)
    coeff = sum(abs(float(getattr(LIM, f"landau_coefficient_{j}")(tauv))) * mv**j for j in range(5))
    _check({"m": mv, "tau": tauv, "order": order}, lo, want, 0.0, 2 * abs(float(hi - lo)) + 8 * EPS * coeff)


def test_landau_series_error_order():
    # Delta G - sum_{j<=4} c_j m^j = O(m^5): the ratio to m^5 tends to c_5 as m shrinks (reference by quadrature).
    tau_v = 12.0
    c5 = float(LIM.landau_coefficient_5(tau_v))
    ratios = []
    for mv in (4e-2, 1e-2):
        want = cert(r_landau, mv, tau_v, dps=30, digits=20)
        ratios.append(float((want - _mpf(LIM.landau_energy_series_m4(mv, tau_v))) / _mpf(mv) ** 5))
    assert abs(ratios[-1] / c5 - 1) < 0.1 and abs(ratios[-1] / c5 - 1) < abs(ratios[0] / c5 - 1), (ratios, c5)


@given(st.floats(-6.0, math.log10(0.3)), st.sampled_from([2, 4, 6, 8]))
@example(math.log10(0.3), 2)
def test_series_in_k_first_omitted_term(lk, order):
    k = 10.0**lk
    lo = getattr(S, f"periodic_delta_over_L_series_k{order}")(k)
    hi = getattr(S, f"periodic_delta_over_L_series_k{order + 2}")(k)
    # the truncation error is bounded by twice the first omitted term (next coefficient ratio < 1 for k <= 0.3)
    _check({"k": k, "order": order}, lo, cert(r_delta_over_L, k), 8 * EPS, 2 * abs(float(hi - lo)))
    loP = getattr(S, f"periodic_P_commensurate_series_k{order}")(k)
    hiP = getattr(S, f"periodic_P_commensurate_series_k{order + 2}")(k)
    _check({"k": k, "order": order}, loP, cert(r_P_comm, k), 8 * EPS, 2 * abs(float(hiP - loP)))


@given(st.floats(-16.0, math.log10(1 / 9)), st.integers(1, 7))
@example(math.log10(1 / 9), 7)
@example(math.log10(1 / 9), 1)
@example(-16.0, 1)
def test_series_in_delta_first_omitted_term(lt, order):
    # P(delta) through delta^o: error <= 2 x (next truncation - this) for delta <= 1/9 (coefficients fall
    # by more than 2 per order, see asymptotics.rewrites.periodic_series_in_delta), plus rounding.
    t = 10.0**lt
    lo = getattr(S, f"periodic_P_commensurate_series_delta{order}")(t)
    hi = getattr(S, f"periodic_P_commensurate_series_delta{order + 1}")(t)
    _check({"delta": t, "order": order}, lo, cert(r_P_of_t, t), 8 * EPS, 2 * abs(float(hi - lo)))


@given(st.floats(-8.0, math.log10(0.2)), log_Lr, st.sampled_from([2, 3, 4, 6]))
@example(math.log10(0.2), math.log10(2.0), 2)
@example(-8.0, 4.0, 6)
def test_fold_series_in_m_first_omitted_term(lm, lr, order):
    # Delta(m), P(m) through m^o: error <= 2 x (next truncation - this) for m <= 0.2 (the coefficients of
    # d(m), p(m) are below 1, so the tail is dominated by its first term), plus rounding.
    mv, L = 10.0**lm, TWO_PI * 10.0**lr
    nxt = {2: 3, 3: 4, 4: 6, 6: 8}[order]
    for q, name in (("Delta", "delta"), ("P", "P")):
        lo = getattr(S, f"fold_{name}_series_m{order}")(mv, L)
        hi = getattr(S, f"fold_{name}_series_m{nxt}")(mv, L)
        _check({"m": mv, "L": L, "order": order, "q": q}, lo, cert(r_fold, q, m=mv, L=L), 8 * EPS,
               2 * abs(float(hi - lo)))


@given(st.floats(-8.0, math.log10(0.05)), log_Lr, st.sampled_from([1, 2]))
@example(math.log10(0.05), math.log10(2.0), 1)
@example(-8.0, 4.0, 2)
def test_fold_P_of_delta_weak_series(lt, lr, order):
    # P near Delta_F in t = L (Delta - Delta_F)/pi^2: error <= 2 x (next truncation - this) for t <= 0.05,
    # plus rounding of P (~ 2) and of t (its absolute error eps Delta_F L/pi^2 = 4 eps, times dP/dt ~ 6 pi^2/L^2).
    L = TWO_PI * 10.0**lr
    Delta = 4 * math.pi**2 / L * (1 + 10.0**lt / 4)  # t = 10^lt
    assume(Delta < L)
    lo = getattr(S, f"fold_P_of_delta_series_t{order}")(Delta, L)
    hi = getattr(S, f"fold_P_of_delta_series_t{order + 1}")(Delta, L)

    def ref():
        y = r_fold_y(_mpf(Delta) * _mpf(L) / 16)
        mm = -mpmath.expm1(-y)
        return 2 - 16 * (2 - mm) * mpmath.ellipk(mm) ** 2 / _mpf(L) ** 2

    _check({"Delta": Delta, "L": L, "order": order}, lo, cert(ref), 8 * EPS,
           2 * abs(float(hi - lo)) + 64 * EPS * math.pi**2 / L**2)


@pytest.mark.parametrize("fn, args", [
    (P.periodic_delta_over_L_of_k, (float("nan"),)),
    (P.periodic_delta_over_L_of_k, (1.0,)),
    (P.periodic_P_of_k, (0.3, -1.0, 1)),
    (P.periodic_P_commensurate_of_k, (0.3, 10.0)),
    (P.periodic_k_of_delta, (10.0, 10.0)),
    (F.fold_P_of_m, (1.0, 10.0)),
    (F.fold_delta_of_m, (0.5, float("inf"))),
    (F.fold_m_m1_of_delta, (0.1, 10.0)),
    (S.periodic_P_commensurate_series_delta2, (1.5,)),
    (S.fold_P_series_m4, (1.0, 10.0)),
    (S.fold_P_of_delta_series_t2, (0.1, 10.0)),
    (LIM.landau_coefficient_2, (0.0,)),
    (LIM.landau_energy_series_m4, (-0.1, 8.0)),
    (PM.periodic_k_of_delta, (10.0, 10.0)),
    (FM.fold_m_m1_of_delta, (0.1, 10.0)),
])
def test_generated_functions_validate(fn, args):
    with pytest.raises(ValueError):
        fn(*args)


def test_kernels_equal_public_functions():
    # validate once: the public function is its kernel behind the checks (same floats, bit for bit)
    m1 = np.array([1e-15, 1e-3, 0.4])
    L = np.array([20.0, 200.0, 2000.0])
    assert np.array_equal(F.fold_delta_of_m(None, L, m1=m1), F._fold_delta_of_m(1.0 - m1, m1, L))
    assert np.array_equal(F.fold_P_of_m(None, L, m1=m1), F._fold_P_of_m(1.0 - m1, m1, L))
    k = np.array([1e-8, 0.5, 0.999])
    assert np.array_equal(P.periodic_delta_over_L_of_k(k), P._periodic_delta_over_L_of_k(k))
    assert np.shape(F.fold_P_of_m(0.3, 100.0)) == () and np.shape(LIM.landau_coefficient_0(np.ones(3))) == (3,)
