"""The dispatcher never returns values outside the requested tolerance (property tests).

References evaluate the defining formulas with mpmath's own ellipk/ellipe
(Eqs. delta-period-final, p-period-final, pressure-fold, Deltafold) and
findroot for the inversion Delta/L -> m, certified at 40 and 60 digits; they
share no code with :mod:`verify.dispatch` or the generated modules.  The
Landau energy is the envelope energy of Eq. (H1star) integrated in closed
form with the textbook period integrals of dn^2, dn^4 (checked against
quadrature below); the fold load at a given Delta inverts Delta = 16 E K/L
with K, E from the arithmetic-geometric mean (DLMF 19.8.5-6), which keeps
the complement m1 exact at any Delta L.  Domains and tolerances are drawn
log-uniformly, across the switch points between the methods (series ->
float64 -> mpmath), with the hard edges pinned.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from scipy import special as sc

from asymptotics._generated import limits_f64 as LIM
from tests.tolerances import tol
from verify.dispatch import QUANTITIES, _landau_terms, dispatch
from verify.references.certify import certified

DPS = 40


def _cert(fn, *args):
    # the comparisons need rtol down to 1e-20 (mpmath results): 30 certified digits
    return certified(fn, *args, dps=DPS, extra=20, digits=30).value


def _ref_dl(k):
    with mpmath.extradps(int(max(0, -2 * math.log10(k))) + 5):  # 1 - E/K cancels log10(1/k^2) digits
        mm = mpmath.mpf(float(k)) ** 2
        v = 2 * (1 - mpmath.ellipe(mm) / mpmath.ellipk(mm))
    return +v


def _ref_P_of_t(t):
    t = mpmath.mpf(float(t))
    if t == 0:
        return mpmath.mpf(2)
    mv = mpmath.findroot(lambda x: 2 * (1 - mpmath.ellipe(x) / mpmath.ellipk(x)) - t, t,
                         tol=mpmath.mpf(2) ** (-2 * mpmath.mp.prec))
    x2 = (2 * mpmath.ellipk(mv) / mpmath.pi) ** 2
    return x2 + (1 - 2 * mv) / x2


def _ref_fold(which, x, L, given_m1):
    # m = 1 - m1 exact: log10(1/m1) more digits
    with mpmath.extradps(int(max(0, -math.log10(x))) + 5 if given_m1 else 0):
        mm = 1 - mpmath.mpf(float(x)) if given_m1 else mpmath.mpf(float(x))
        Kv, L = mpmath.ellipk(mm), mpmath.mpf(float(L))
        v = 2 - 16 * (2 - mm) * Kv**2 / L**2 if which == "P" else 16 * mpmath.ellipe(mm) * Kv / L
    return +v


def _ref_landau(x, tau, given_m1):
    """Delta G = 32 tau (G - tau/4), G = (tau/K) int_0^K g du, g the envelope density of Eq. (H1star).

    H = A dn(u), A^2 = 4/(2 - m), u = 2 K S/tau; with (d dn/du)^2 = (1 - dn^2)(dn^2 - m1) (DLMF 22.13.3)
    the period integrals are int_0^K dn^2 = E and int_0^K dn^4 = (2 (2 - m) E - m1 K)/3 (Byrd & Friedman
    314.02).  Delta G ~ m^2 cancels log10(1/m^2) digits (m^4 at tau^2 = 8 pi^2): 4 log10(1/m) more.
    """
    small = float(x) if not given_m1 else 1.0
    with mpmath.extradps(int(4 * max(0, -math.log10(small))) + (int(-math.log10(x)) if given_m1 else 0) + 10):
        mm = 1 - mpmath.mpf(float(x)) if given_m1 else mpmath.mpf(float(x))
        m1, tau = 1 - mm, mpmath.mpf(float(tau))
        Kv, Ev = mpmath.ellipk(mm), mpmath.ellipe(mm)
        i2, i4 = Ev, (2 * (2 - mm) * Ev - m1 * Kv) / 3
        ip = -i4 + (1 + m1) * i2 - m1 * Kv  # int_0^K (1 - dn^2)(dn^2 - m1)
        A2 = 4 / (2 - mm)
        G = tau / Kv * (A2 * (2 * Kv / tau) ** 2 * ip + A2 * i2 / 4 - A2**2 * i4 / 16)
        v = 32 * tau * (G - tau / 4)
    return +v


def _agm_K_E(m1):
    """K and E from the complement m1 by the AGM (DLMF 19.8.5, 19.8.6): no 1 - m1 is ever formed."""
    a, b = mpmath.mpf(1), mpmath.sqrt(m1)
    csum, w = (1 - m1) / 2, mpmath.mpf(1) / 2  # sum_n 2^(n-1) c_n^2, c_0^2 = m
    while abs(a - b) > a * mpmath.eps:
        c = (a - b) / 2
        a, b = (a + b) / 2, mpmath.sqrt(a * b)
        w *= 2
        csum += w * c**2
    Kv = mpmath.pi / (2 * a)
    return Kv, Kv * (1 - csum)


def _fold_P_at(D, L):
    """P at the fold branch's Delta (mpf), ambient precision; y = 0 where tau = Delta L/16 <= pi^2/4."""
    tau = D * L / 16
    if tau <= mpmath.pi**2 / 4:  # a Delta rounded below the exact Delta_F: m = 0, as the generated code does
        y = mpmath.mpf(0)
    else:
        # Illinois in q = y^2: E K - pi^2/4 ~ (pi^2/128) y^2 is linear in q near Delta_F (in y, a secant
        # stalls there); the bracket is [0, (2 tau + 2)^2] (E K > y/2), narrowed for large tau to
        # y = 2 (tau - log 4) -+ 1 (K = log 4 + y/2 + O(m1 y), E = 1 + O(m1 y), DLMF 19.12.1-2)
        def f(q):
            Kv, Ev = _agm_K_E(mpmath.exp(-mpmath.sqrt(q)))
            return Ev * Kv - tau

        lo, hi = mpmath.mpf(0), (2 * tau + 2) ** 2
        if tau > 10:
            y0 = 2 * (tau - mpmath.log(4))
            lo, hi = (y0 - 1) ** 2, (y0 + 1) ** 2
        assert f(lo) < 0 < f(hi), (D, L)
        # stop at a residual of rounding level, 16 eps tau (the precision carries the digits kappa_y costs)
        y = mpmath.sqrt(mpmath.findroot(f, (lo, hi), solver="illinois", tol=16 * mpmath.eps * tau, verify=False,
                                        maxsteps=400))
    Kv, _ = _agm_K_E(mpmath.exp(-y))
    return 2 - 16 * (1 + mpmath.exp(-y)) * Kv**2 / L**2  # 2 - m = 1 + m1


def _ref_fold_P_of_delta(D, L):
    """P = 2 - 16 (2 - m) K^2/L^2 on the fold branch at Delta: E K = Delta L/16 solved for y = -log(m1).

    tau - pi^2/4 ~ y^2 cancels log10(tau/(tau - pi^2/4)) digits near Delta_F, E = K (1 - sum) about
    log10(K) and the sum for P log10(|2 - P|/|P|) (read from a first pass): the precision is raised by all.
    """
    D, L = mpmath.mpf(float(D)), mpmath.mpf(float(L))
    with mpmath.workdps(mpmath.mp.dps):
        tau = D * L / 16
        gap = tau - mpmath.pi**2 / 4
        lost = int(mpmath.log10(tau)) + 2 + (max(0, int(mpmath.log10(tau / gap))) if gap > 0 else 0)
    with mpmath.workdps(20 + lost):
        Pa = _fold_P_at(D, L)
    lost += 2 + max(0, int(mpmath.log10(abs(2 - Pa) / abs(Pa)))) if Pa != 0 else 40
    with mpmath.extradps(lost + 5):
        v = _fold_P_at(D, L)
    return +v


def _assert_within(values, refs, rtol, method, inputs):
    for v, r, x in zip(values, refs, inputs):
        with mpmath.workdps(max(DPS, int(-math.log10(rtol)) + 20)):  # mpf(v) rounds v to this precision
            err = abs(mpmath.mpf(v) - r) / abs(r)
        assert err <= rtol, f"{method} at {x}: got {v}, wanted {r}, rel err {float(err):.3g} > rtol {rtol:.3g}"


log_tol = st.floats(-20.0, -2.0)


@given(st.lists(st.floats(-8.0, math.log10(0.95)), min_size=1, max_size=4), log_tol)
@example([-8.0], -15.0)
@example([math.log10(0.5)], -6.0)
@example([-3.0, -2.0], -2.0)
@example([math.log10(0.95)], -20.0)
def test_dispatch_delta_over_L(lks, lt):
    k = np.array([10.0**x for x in lks])
    rtol = 10.0**lt
    c = dispatch("periodic Delta/L(k)", {"k": k}, rtol)
    assert c.error_estimate <= rtol
    _assert_within(c.values, [_cert(_ref_dl, x) for x in k], rtol, c.method, k)


@given(st.lists(st.floats(-16.0, math.log10(1 / 9)), min_size=1, max_size=4), log_tol)
@example([-16.0], -15.0)
@example([math.log10(1 / 9)], -4.0)
@example([math.log10(1 / 9)], -12.0)
@example([-4.0], -9.0)
def test_dispatch_P_of_delta(lts, lt):
    # 10**log10(1/9) rounds one ulp above 1/9, the edge of the domain: clipped to it
    t = np.array([min(10.0**x, 1 / 9) for x in lts])
    rtol = 10.0**lt
    c = dispatch("periodic P(Delta/L)", {"delta": t}, rtol)
    assert c.error_estimate <= rtol
    _assert_within(c.values, [_cert(_ref_P_of_t, x) for x in t], rtol, c.method, t)


fold_param = st.one_of(
    st.tuples(st.just("m"), st.lists(st.floats(-12.0, math.log10(0.5)), min_size=1, max_size=3)),
    st.tuples(st.just("m1"), st.lists(st.floats(-15.0, math.log10(0.999)), min_size=1, max_size=3)),
)


@pytest.mark.parametrize("which", ["P", "Delta"])
@given(par=fold_param, lr=st.floats(math.log10(2), 4.0), lt=log_tol)
@example(par=("m1", [-15.0]), lr=4.0, lt=-15.0)
@example(par=("m1", [-15.0]), lr=math.log10(2), lt=-12.0)
@example(par=("m", [-12.0, -1.0]), lr=math.log10(2), lt=-14.0)
@example(par=("m", [-1.0]), lr=4.0, lt=-15.5)
@example(par=("m", [math.log10(0.5)]), lr=0.5, lt=-20.0)
def test_dispatch_fold(which, par, lr, lt):
    kind, lvs = par
    x = np.array([10.0**v for v in lvs])
    L = 2 * math.pi * 10.0**lr
    rtol = 10.0**lt
    c = dispatch(f"fold {which}(m)", {kind: x, "L": L}, rtol)
    assert c.error_estimate <= rtol
    _assert_within(c.values, [_cert(_ref_fold, which, v, L, kind == "m1") for v in x], rtol, c.method, x)


landau_param = st.one_of(
    st.tuples(st.just("m"), st.lists(st.floats(-12.0, math.log10(0.999)), min_size=1, max_size=3)),
    st.tuples(st.just("m1"), st.lists(st.floats(-15.0, math.log10(0.5)), min_size=1, max_size=3)),
)
LOG_TAU_F = math.log10(math.sqrt(8) * math.pi)  # c_2 = c_3 = 0 there: Delta G ~ m^4


@given(par=landau_param, ltau=st.floats(-1.0, math.log10(30.0)), lt=log_tol)
@example(par=("m", [-4.0]), ltau=LOG_TAU_F, lt=-6.0)
@example(par=("m", [-4.0]), ltau=LOG_TAU_F, lt=-15.0)
@example(par=("m", [-4.0, -1.0]), ltau=1.0, lt=-3.0)
@example(par=("m", [-12.0]), ltau=0.5, lt=-15.0)
@example(par=("m", [math.log10(0.2)]), ltau=1.4, lt=-8.0)
@example(par=("m", [math.log10(0.999)]), ltau=0.0, lt=-14.0)
@example(par=("m1", [-15.0]), ltau=math.log10(30.0), lt=-20.0)
@example(par=("m1", [math.log10(0.5)]), ltau=LOG_TAU_F, lt=-12.0)
def test_dispatch_landau(par, ltau, lt):
    kind, lvs = par
    x = np.array([10.0**v for v in lvs])
    tau = 10.0**ltau
    rtol = 10.0**lt
    c = dispatch("Landau Delta G(m, tau)", {kind: x, "tau": tau}, rtol)
    assert c.error_estimate <= rtol
    _assert_within(c.values, [_cert(_ref_landau, v, tau, kind == "m1") for v in x], rtol, c.method, x)


def _odd_length(lr):
    """L = N pi with N odd and L/lambda ~ 10^lr: the sheets the fold P(Delta) quantity takes."""
    return (2 * max(1, round(10.0**lr)) + 1) * math.pi


def _fold_deltas(kind, us, L):
    DF = 4 * math.pi**2 / L
    if kind == "near":  # Delta - Delta_F = Delta_F 10^u: t = 4 10^u
        return np.array([DF * (1 + 10.0**u) for u in us])
    # log-uniform over the branch [Delta_F, L), u in [0, 1)
    return np.array([min(DF * (L / DF) ** u, np.nextafter(L, 0.0)) for u in us])


fold_delta_param = st.one_of(
    st.tuples(st.just("near"), st.lists(st.floats(-14.0, -0.5), min_size=1, max_size=3)),
    st.tuples(st.just("far"), st.lists(st.floats(0.0, 1.0, exclude_max=True), min_size=1, max_size=3)),
)


@given(par=fold_delta_param, lr=st.floats(math.log10(2), 4.0), lt=log_tol)
@example(par=("near", [-14.0]), lr=math.log10(2), lt=-15.0)
@example(par=("near", [-14.0]), lr=4.0, lt=-20.0)
@example(par=("near", [-6.0, math.log10(0.0125)]), lr=1.0, lt=-8.0)
@example(par=("near", [-3.0]), lr=4.0, lt=-13.0)
@example(par=("far", [0.0]), lr=math.log10(2), lt=-15.5)
@example(par=("far", [0.999999]), lr=4.0, lt=-15.0)  # Delta L/16 ~ 2e8: m1 far below the float64 range
@example(par=("far", [0.5, 0.9]), lr=math.log10(2), lt=-20.0)
@example(par=("far", [0.0, 0.1875]), lr=3.0, lt=-6.0)  # Delta_F itself, float64 forced by the other point
def test_dispatch_fold_P_of_delta(par, lr, lt):
    kind, us = par
    L = _odd_length(lr)
    D = _fold_deltas(kind, us, L)
    rtol = 10.0**lt
    c = dispatch("fold P(Delta)", {"Delta": D, "L": L}, rtol)
    assert c.error_estimate <= rtol
    _assert_within(c.values, [_cert(_ref_fold_P_of_delta, v, L) for v in D], rtol, c.method, D)


@pytest.mark.parametrize("lr", [math.log10(2), 2.0, 4.0])
def test_dispatch_fold_P_at_delta_F(lr):
    # Delta = the float Delta_F itself, the lower edge of the domain (t = 0 up to its rounding)
    L = _odd_length(lr)
    for D in (np.array([4 * np.pi**2 / L]), np.array([4 * np.pi**2 / L, L / 2])):  # alone: series; with L/2: not
        for rtol in (1e-6, 1e-13, 1e-20):
            c = dispatch("fold P(Delta)", {"Delta": D, "L": L}, rtol)
            _assert_within(c.values, [_cert(_ref_fold_P_of_delta, v, L) for v in D], rtol, c.method, D)


@pytest.mark.parametrize("rtol, method, dps", [(1e-45, "mpmath 50 digits", 70), (1e-95, "mpmath 100 digits", 120)])
def test_dispatch_mpmath_digits(rtol, method, dps):
    # the 50- and 100-digit routes, against references certified to dps - 15 digits
    def cert(fn, *args):
        return certified(fn, *args, dps=dps, extra=20, digits=dps - 15).value

    q = "Landau Delta G(m, tau)"
    cases = [
        (q, {"m": np.array([1e-6, 0.15]), "tau": 7.0}, lambda x: cert(_ref_landau, x, 7.0, False)),
        (q, {"m1": np.array([1e-12]), "tau": 2.0}, lambda x: cert(_ref_landau, x, 2.0, True)),
    ]
    L = 61 * math.pi  # L/lambda = 30.5
    D = np.array([4 * math.pi**2 / L * (1 + 1e-9), 5.65, 150.0])  # near Delta_F, P ~ 5e-3, m1 ~ 1e-1500
    cases.append(("fold P(Delta)", {"Delta": D, "L": L}, lambda x: cert(_ref_fold_P_of_delta, x, L)))
    for q, dom, ref in cases:
        c = dispatch(q, dom, rtol)
        assert c.method == method and c.error_estimate <= rtol
        x = dom.get("m", dom.get("m1", dom.get("Delta")))
        _assert_within(c.values, [ref(v) for v in x], rtol, c.method, x)


def test_dispatch_landau_below_float64_range():
    # Delta G ~ m^2 underflows float64 below m ~ 1e-154: series and float64 give no relative accuracy, the
    # mpmath route raises its digits by the 1/m the formula cancels, and the values stay mpmath numbers
    m = np.array([1e-160, 1e-300])
    c = dispatch("Landau Delta G(m, tau)", {"m": m, "tau": 3.0}, 1e-10)
    assert c.method == "mpmath 20 digits" and c.values.dtype == object and c.error_estimate <= 1e-10
    _assert_within(c.values, [_cert(_ref_landau, v, 3.0, False) for v in m], 1e-10, c.method, m)


def test_landau_reference_is_the_envelope_integral():
    # the closed form of _ref_landau against quadrature of its definition, Delta G = 32 tau (G - tau/4)
    def quad(mv, tv):
        mm, tau = mpmath.mpf(mv), mpmath.mpf(tv)
        Kv, A2, m1 = mpmath.ellipk(mm), 4 / (2 - mm), 1 - mm

        def g(u):
            d2 = mpmath.ellipfun("dn", u, m=mm) ** 2
            return A2 * (2 * Kv / tau) ** 2 * (1 - d2) * (d2 - m1) + A2 * d2 / 4 - A2**2 * d2**2 / 16

        return 32 * tau * (tau / Kv * mpmath.quad(g, [0, Kv]) - tau / 4)

    for mv, tv in ((0.3, 5.0), (0.9, 20.0)):
        want = certified(quad, mv, tv, dps=30, extra=10, digits=20).value
        got = _cert(_ref_landau, mv, tv, False)
        with mpmath.workdps(DPS):
            assert abs(got - want) <= abs(want) * mpmath.mpf(10) ** -19, (mv, tv, got, want)


def test_landau_terms_are_the_generated_formula():
    # the condition number's terms sum to the generated float64 value (both rounded: 2 x 4 eps kappa,
    # tests/tolerances.py ("Delta G", "landau", "generated"))
    rtol = tol("Delta G", "landau", "generated")[0]
    for mv, tv in ((1e-6, 3.0), (0.1, 8.0), (0.5, 12.0), (0.99, 0.5)):
        val, size = _landau_terms(mv, tv, sc.ellipk(mv), sc.elliprd(0, 1 - mv, 1))
        gen = float(LIM.landau_energy_of_m(mv, tv))
        assert abs(val - gen) <= 2 * rtol * size, (mv, tv, val, gen, size)


def test_cheap_methods_are_chosen_when_enough():
    assert dispatch("periodic Delta/L(k)", {"k": [1e-6]}, 1e-12).method.startswith("series")
    assert dispatch("periodic Delta/L(k)", {"k": [0.9]}, 1e-12).method == "generated float64"
    assert dispatch("periodic Delta/L(k)", {"k": [0.9]}, 1e-30).method.startswith("mpmath")
    assert dispatch("periodic P(Delta/L)", {"delta": [1e-5]}, 1e-12).method.startswith("series")
    assert dispatch("fold Delta(m)", {"m": [1e-3], "L": 50.0}, 1e-9).method.startswith("series")
    assert dispatch("fold Delta(m)", {"m1": [1e-3], "L": 50.0}, 1e-9).method == "generated float64"
    assert set(QUANTITIES) == {"periodic Delta/L(k)", "periodic P(Delta/L)", "fold P(m)", "fold Delta(m)",
                               "Landau Delta G(m, tau)", "fold P(Delta)"}


def test_cheap_methods_are_chosen_for_landau():
    q = "Landau Delta G(m, tau)"
    # loose: the lowest order whose omitted terms (~ m^3 (8 pi^2 + tau^2)) are small enough
    assert dispatch(q, {"m": [1e-4], "tau": 5.0}, 1e-3).method == "series m^2"
    assert dispatch(q, {"m": [1e-4, 1e-3], "tau": 5.0}, 1e-9).method.startswith("series m^")
    # m near 1 (given as m1) has no series; float64 is good where kappa ~ 1/m is small
    assert dispatch(q, {"m1": [0.3], "tau": 5.0}, 1e-12).method == "generated float64"
    assert dispatch(q, {"m": [0.5], "tau": 20.0}, 1e-12).method == "generated float64"
    # at tau^2 = 8 pi^2 the formula cancels like 1/m^3: float64 cannot give 1e-10 at m = 1e-3
    assert dispatch(q, {"m": [1e-3], "tau": math.sqrt(8) * math.pi}, 1e-10).method.startswith("mpmath")
    assert dispatch(q, {"m1": [0.3], "tau": 5.0}, 1e-16).method == "mpmath 20 digits"
    assert dispatch(q, {"m1": [0.3], "tau": 5.0}, 1e-40).method == "mpmath 50 digits"


def test_cheap_methods_are_chosen_for_fold_P_of_delta():
    q, L = "fold P(Delta)", 15 * math.pi  # L/lambda = 7.5
    DF = 4 * math.pi**2 / L
    near = DF * (1 + 1e-4)  # t = 4e-4
    assert dispatch(q, {"Delta": [near], "L": L}, 1e-6).method == "series t^1"
    assert dispatch(q, {"Delta": [near], "L": L}, 1e-12).method == "series t^2"
    assert dispatch(q, {"Delta": [near, 20.0], "L": L}, 1e-12).method == "generated float64"
    assert dispatch(q, {"Delta": [20.0], "L": L}, 1e-3).method == "generated float64"  # t > 0.05: no series
    assert dispatch(q, {"Delta": [20.0], "L": L}, 1e-16).method == "mpmath 20 digits"
    c = dispatch(q, {"Delta": [49.0], "L": 20001 * math.pi}, 1e-25)  # Delta L/16 ~ 2e5
    assert c.method == "mpmath 30 digits" and c.values.dtype == object


def test_choice_reports_its_estimate():
    c = dispatch("fold P(m)", {"m": [1e-4], "L": 100.0}, 1e-8)
    assert c.method.startswith("series m^") and 0 < c.error_estimate <= 1e-8


def test_bad_request():
    with pytest.raises(ValueError, match="quantity"):
        dispatch("nope", {}, 1e-3)
    with pytest.raises(ValueError, match="rtol"):
        dispatch("fold P(m)", {"m": [0.1], "L": 10.0}, 0.0)
    with pytest.raises(ValueError, match="no method"):
        dispatch("fold P(m)", {"m": [0.1], "L": 10.0}, 1e-200)
    with pytest.raises(ValueError, match="m1"):
        dispatch("fold Delta(m)", {"m1": [1.5], "L": 10.0}, 1e-6)


@pytest.mark.parametrize("domain, match", [
    ({"m": [0.0], "tau": 5.0}, r"m must lie in \(0.0, 1.0\)"),
    ({"m": [1e-3, 1.0], "tau": 5.0}, r"m must lie in \(0.0, 1.0\)"),
    ({"m": [-0.1], "tau": 5.0}, r"m must lie in \(0.0, 1.0\)"),
    ({"m": [1.5], "tau": 5.0}, r"m must lie in \(0.0, 1.0\)"),
    ({"m": [float("nan")], "tau": 5.0}, r"m must be finite"),
    ({"m1": [0.0], "tau": 5.0}, r"m1 must lie in \(0.0, 1.0\)"),
    ({"m1": [1.0], "tau": 5.0}, r"m1 must lie in \(0.0, 1.0\)"),
    ({"m": [0.1], "tau": 0.0}, r"tau must lie in \(0.0, inf\)"),
    ({"m": [0.1]}, "tau"),
    ({"tau": 1.0}, "'m'"),
])
def test_bad_landau_request(domain, match):
    with pytest.raises(ValueError, match=match):
        dispatch("Landau Delta G(m, tau)", domain, 1e-6)


@pytest.mark.parametrize("domain, match", [
    ({"Delta": [4 * math.pi / 7 * (1 - 1e-12)], "L": 7 * math.pi}, r"Delta must lie in \[Delta_F, L\)"),
    ({"Delta": [1.0, 20.0], "L": 7 * math.pi}, r"Delta must lie in \[Delta_F, L\)"),
    ({"Delta": [3.0], "L": math.pi}, r"Delta must lie in \[Delta_F, L\)"),  # L < 2 pi: no fold branch
    ({"Delta": [float("inf")], "L": 7 * math.pi}, r"Delta must be finite"),
    ({"Delta": [3.0], "L": -1.0}, r"L must lie in \(0.0, inf\)"),
    # the multiple-scale fold holds on L = N pi with N odd only
    ({"Delta": [5.0], "L": 20.0}, r"L must be N pi with N odd .* got L = 20.0 \(L/pi = 6.366"),
    ({"Delta": [5.0], "L": 8 * math.pi}, r"L must be N pi with N odd .* \(L/pi = 8.0\)"),
])
def test_bad_fold_P_of_delta_request(domain, match):
    with pytest.raises(ValueError, match=match):
        dispatch("fold P(Delta)", domain, 1e-6)


@pytest.mark.parametrize("quantity, domain, match", [
    # outside the documented domains: the message names the key and the range
    ("periodic P(Delta/L)", {"delta": [0.5]}, r"^delta must lie in \[0.0, 0.1111111111111111\], got 0.5$"),
    ("periodic P(Delta/L)", {"delta": [-1e-3]}, r"^delta must lie in \[0.0, 0.111"),
    ("periodic P(Delta/L)", {"delta": [0.05], "L": 10.0}, r"^L must be commensurate.* got L = 10.0 "),
    ("periodic Delta/L(k)", {"k": [-0.1]}, r"^k must lie in \[0.0, 1.0\), got -0.1$"),
    ("periodic Delta/L(k)", {"k": ["0.3"]}, r"^k must be a real number in \[0.0, 1.0\), got \['0.3'\]$"),
    ("periodic Delta/L(k)", {"k": True}, r"^k must be a real number in \[0.0, 1.0\), got True$"),
    ("fold P(m)", {"m": [-0.1], "L": 10.0}, r"^m must lie in \[0.0, 1.0\), got -0.1$"),
    ("fold P(m)", {"m": [0.1], "L": float("nan")}, r"^L must be finite and lie in \(0.0, inf\), got nan$"),
    ("fold Delta(m)", {"m1": [0.0], "L": 10.0}, r"^m1 must lie in \(0.0, 1.0\], got 0.0$"),
    # keys: an unknown one, a missing one, both of m and m1, each naming the valid keys
    ("fold P(m)", {"x": [0.1], "L": 10.0}, r"domain key 'x' is not taken by 'fold P\(m\)': its keys are \['L', 'm', 'm1'\]"),
    ("periodic P(Delta/L)", {"Delta": [0.1]}, r"domain key 'Delta' .* its keys are \['delta', 'L'\]"),
    ("fold P(Delta)", {"Delta": [5.0]}, r"must hold 'Delta' and 'L', got keys \['Delta'\]"),
    ("fold P(m)", {"m": [0.1], "m1": [0.9], "L": 10.0}, r"one of \['m', 'm1'\]"),
])
def test_domain_errors_name_the_key_and_range(quantity, domain, match):
    with pytest.raises(ValueError, match=match):
        dispatch(quantity, domain, 1e-6)


@pytest.mark.parametrize("rtol", [True, "1e-6", None])
def test_rtol_must_be_a_number(rtol):
    with pytest.raises(ValueError, match="rtol must be a finite number > 0"):
        dispatch("fold P(m)", {"m": [0.1], "L": 10.0}, rtol)


def test_periodic_load_at_a_given_commensurate_length():
    # the commensurate load does not depend on N (Eq. p-period-final); against the mpmath reference at 7 pi
    for L in (3 * math.pi, 21 * math.pi, 101 * math.pi):
        c = dispatch("periodic P(Delta/L)", {"delta": [1e-3, 0.05], "L": L}, 1e-13)
        _assert_within(c.values, [_cert(_ref_P_of_t, x) for x in (1e-3, 0.05)], 1e-13, c.method, [1e-3, 0.05])


@pytest.mark.parametrize("quantity, domain", [
    ("Landau Delta G(m, tau)", {"m": [0.1], "tau": 5.0}),
    ("fold P(Delta)", {"Delta": [5.0], "L": 20.0}),
])
@pytest.mark.parametrize("rtol", [0.0, -1e-3, float("nan"), float("inf")])
def test_bad_rtol(quantity, domain, rtol):
    with pytest.raises(ValueError, match="rtol"):
        dispatch(quantity, domain, rtol)
