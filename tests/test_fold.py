"""Tests of the fold branch (asymptotics.fold): exact coefficients and independent numerics.

Independent routes used here (none shares code with asymptotics.fold):

* the orbit quadrature of the amplitude equation H'' = H/4 - H^3/8 (its first
  integral, integrated in an angle variable that removes the turning-point
  singularities; no elliptic function enters);
* the hypergeometric series of K and E with exact fractions (DLMF 19.5.1-2);
* mpmath's ellipfun / ellipk / ellipe, mpmath.diff and mpmath.quad.
"""

from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from asymptotics import fold as F
from asymptotics.fold import L, S, m, m1, s, t
from asymptotics.jacobi import E, K, cn, dn

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

# 30-digit evaluations: agreement to 1e-25 leaves 5 digits for rounding (tests/tolerances.py,
# key ("default", "default", "mpmath30")).
TOL30 = 1e-25


# --------------------------------------------------------------------------- references
def orbit(Hmax):
    """Half period T, int H^2 dS, int g dS (g = H'^2 + H^2/4 - H^4/16) from max to min of the dn orbit."""
    beta, gamma = mpmath.mpf(1) / 4, mpmath.mpf(1) / 8
    ymax = mpmath.mpf(Hmax) ** 2
    ymin = 2 * beta / gamma - ymax
    w = mpmath.sqrt(gamma / 2)
    y = lambda th: ymin + (ymax - ymin) * mpmath.sin(th) ** 2  # noqa: E731
    T = mpmath.quad(lambda th: 1 / (w * mpmath.sqrt(y(th))), [0, mpmath.pi / 2])
    I2 = mpmath.quad(lambda th: mpmath.sqrt(y(th)) / w, [0, mpmath.pi / 2])

    def g(th):
        yy = y(th)
        return (gamma / 2 * (ymax - yy) * (yy - ymin) + yy / 4 - yy**2 / 16) / (w * mpmath.sqrt(yy))

    return T, I2, mpmath.quad(g, [0, mpmath.pi / 2])


def hmax(mv):
    # the maximum of the printed envelope 4 kappa, kappa = 1/(2 sqrt(2 - m))
    return 2 / mpmath.sqrt(2 - mpmath.mpf(mv))


def hyp_series(n):
    """Exact coefficients of K/(pi/2) and E/(pi/2) in m (DLMF 19.5.1, 19.5.2), n terms."""
    a, b = [], []
    c = Fraction(1)
    for j in range(n):
        if j:
            c *= Fraction(2 * j - 1, 2 * j)
        a.append(c * c)
        b.append(-c * c / (2 * j - 1))
    return a, b


def mul(p, q, n):
    return [sum(p[i] * q[j - i] for i in range(j + 1)) for j in range(n)]


def num(expr, subs, dps=30):
    return mpmath.mpf(str(sp.N(expr.subs(subs), dps)))


@pytest.fixture(scope="module")
def branch():
    return F.derive()


# --------------------------------------------------------------------------- the density
def test_density_scale_and_amplitude_equation():
    d = F.envelope_density()
    assert (d.a, d.b, d.c) == (1, sp.Rational(1, 4), sp.Rational(1, 16))
    assert F.wrinkle_consistency(d)["ratio"] == 1
    assert F.wrinkle_consistency(F.PAPER_ENERGY4)["ratio"] == sp.Rational(1, 2)
    H = sp.Function("H", real=True)(S)
    for dens in (d, F.PAPER_ENERGY4):
        assert sp.expand(F.amplitude_equation(dens) - (H.diff(S, 2) + H**3 / 8 - H / 4)) == 0
    assert F.constant_solutions(d) == (-sp.sqrt(2), 0, sp.sqrt(2))


def test_delta_density_against_quadrature():
    dd = F.delta_density(4)
    Hs, Hp = F._jet_symbols()
    assert sp.expand(dd[2] - Hs**2 / 4) == 0 and 3 not in dd
    assert sp.expand(dd[4] - (Hp**2 / 4 + 3 * Hs**4 / 64)) == 0
    # the fast average of 1 - sqrt(1 - h'^2) at frozen (H, H'): error of the eps^4 truncation falls as eps^6
    with mpmath.workdps(30):
        Hv, Hpv = mpmath.mpf("1.3"), mpmath.mpf("-0.4")
        errs = []
        for e in (mpmath.mpf("0.02"), mpmath.mpf("0.01")):
            hp = lambda th: -e * mpmath.sin(th) * Hv + e**2 * mpmath.cos(th) * Hpv  # noqa: E731
            avg = mpmath.quad(lambda th: 1 - mpmath.sqrt(1 - hp(th) ** 2), [0, mpmath.pi, 2 * mpmath.pi]) / (2 * mpmath.pi)
            ser = e**2 * Hv**2 / 4 + e**4 * (Hpv**2 / 4 + 3 * Hv**4 / 64)
            errs.append(abs(avg - ser) / e**6)
        assert 0.5 < errs[0] / errs[1] < 2


# --------------------------------------------------------------------------- the twelve functions
@pytest.fixture(scope="module")
def twelve():
    return F.twelve()


def test_glaisher_second_derivatives_against_mpmath(twelve):
    with mpmath.workdps(30):
        for name, row in twelve.items():
            sol = row["solution"]
            for mv, x in (("0.3", "0.41"), ("0.8", "1.27")):
                mv_, x_ = mpmath.mpf(mv), mpmath.mpf(x)
                f = lambda u, name=name, mv_=mv_: mpmath.ellipfun(name, u, m=mv_)  # noqa: E731
                p = num(sol.p, {m: sp.Rational(mv)})
                q = num(sol.q, {m: sp.Rational(mv)})
                got = mpmath.diff(f, x_, 2)
                want = p * f(x_) + q * f(x_) ** 3
                assert abs(got - want) < 1e-20 * max(1, abs(want)), (name, mv, got, want)


def test_twelve_classification(twelve):
    real = {n for n, r in twelve.items() if r["solution"].real_range != sp.S.EmptySet}
    assert real == {"dn", "nd", "cn", "sd"}
    via_imag = {n: r["solution"].imaginary["partner"] for n, r in twelve.items() if r["solution"].imaginary["real"]}
    assert via_imag == {"dc": "dn", "cd": "nd", "nc": "cn", "sd": "sd"}
    assert {n for n, r in twelve.items() if r["physical"]} == {"dn", "nd", "cn"}
    odd = {n for n, r in twelve.items() if r["solution"].parity == -1}
    assert odd == {"sn", "sd", "sc", "ns", "ds", "cs"}
    unbounded = {n for n, r in twelve.items() if not r["solution"].bounded}
    assert unbounded == {"dc", "nc", "sc", "ns", "ds", "cs"}
    assert twelve["dn"]["solution"].hinged_j == tuple(range(1, 9))
    assert twelve["cn"]["solution"].hinged_j == (2, 4, 6, 8)
    assert twelve["cn"]["solution"].real_range == sp.Interval.Lopen(sp.Rational(1, 2), 1)
    tr = twelve["cn"]["trend"]
    assert tr["envelope_H(0)(m)"] == "decreasing" and tr["height_h(0)(m)"] == "increasing"
    assert tr["Delta(m)"] == "increasing"
    assert twelve["dn"]["trend"]["height_h(0)(m)"] == "increasing"


def test_real_families_solve_the_equation_and_poles_zeros(twelve):
    with mpmath.workdps(30):
        mv = mpmath.mpf("0.7")
        Kv = mpmath.ellipk(mv)
        for name in ("dn", "nd", "cn", "sd"):
            sol = twelve[name]["solution"]
            kap = mpmath.sqrt(num(sol.kappa2, {m: sp.Rational(7, 10)}))
            A = mpmath.sqrt(num(sol.A2, {m: sp.Rational(7, 10)}))
            H = lambda x, name=name, kap=kap, A=A: A * mpmath.ellipfun(name, kap * x, m=mv)  # noqa: E731
            x0 = mpmath.mpf("0.93")
            assert abs(mpmath.diff(H, x0, 2) + H(x0) ** 3 / 8 - H(x0) / 4) < 1e-20
        for name, row in twelve.items():
            sol = row["solution"]
            f = lambda u, name=name: mpmath.ellipfun(name, u, m=mv)  # noqa: E731
            for j in range(5):
                is_zero = any((j - o) % st_ == 0 for o, st_ in sol.fprime_zeros)
                is_pole = any((j - o) % st_ == 0 for o, st_ in sol.poles)
                if is_pole:
                    assert abs(f(j * Kv + mpmath.mpf("1e-12"))) > 1e10, (name, j)
                    continue
                d = abs(mpmath.diff(f, j * Kv))
                assert (d < 1e-20) == is_zero, (name, j, d)


def test_imaginary_transformation_numerically():
    tab = F.imaginary_transformation()
    with mpmath.workdps(30):
        mv = mpmath.mpf("0.35")
        for name, (factor, partner) in tab.items():
            x = mpmath.mpf("0.61")
            lhs = mpmath.ellipfun(name, 1j * x, m=mv)
            rhs = complex(factor) * mpmath.ellipfun(partner, x, m=1 - mv)
            assert abs(lhs - rhs) < 1e-25 * max(1, abs(rhs)), name


def test_nd_is_degenerate_with_dn():
    a, b = F.family_energy("dn", "1.7"), F.family_energy("nd", "1.7")
    c = F.family_energy("cn", "1.7")
    assert abs(a["(G-G_W)/eps^3"] - b["(G-G_W)/eps^3"]) < 1e-15
    assert c["(G-G_W)/eps^3"] > a["(G-G_W)/eps^3"]
    assert F.family_energy("dn", "0.9") is None  # below tau_F


# --------------------------------------------------------------------------- the dn branch, exactly
def test_branch_exact(branch):
    b = branch
    assert sp.simplify(b.kappa - 1 / (2 * sp.sqrt(2 - m))) == 0
    assert sp.simplify(b.A - 4 * b.kappa) == 0
    assert b.hinged_j[0] == 1
    assert sp.simplify(b.kappa * b.eps * L - 2 * K(m)) == 0
    assert sp.simplify(b.P - (2 - 16 * (2 - m) * K(m) ** 2 / L**2)) == 0
    assert sp.simplify(b.Delta - 16 * K(m) * E(m) / L) == 0
    assert b.Delta_F == 4 * sp.pi**2 / L and b.P_F == 2 - 8 * sp.pi**2 / L**2
    assert sp.simplify(b.xi - L / (2 * sp.sqrt(m) * K(m))) == 0
    assert sp.simplify(b.xi_slow - 2 * sp.sqrt(2 - m) / sp.sqrt(m)) == 0
    assert sp.simplify(b.A0 - 8 * K(m) / L) == 0
    assert sp.simplify(b.h.subs(m, 0) - 4 * sp.pi / L * sp.cos(s)) == 0
    # wrinkle energy at m = 0: G_W = eps^4 L/4 with eps^2 = 8 pi^2/L^2
    assert sp.simplify(b.G.subs(m, 0) - 16 * sp.pi**4 / L**3) == 0
    assert b.thermodynamic_residual == 0
    assert F.derive(F.PAPER_ENERGY4).thermodynamic_residual != 0


@settings(max_examples=15)
@given(mv=st.floats(min_value=0.01, max_value=0.97), N=st.sampled_from([5, 21, 61]))
def test_branch_against_orbit_quadrature(branch, mv, N):
    b = branch
    mq = sp.Rational(mv).limit_denominator(10**6)
    with mpmath.workdps(30):
        mm = mpmath.mpf(mq.p) / mq.q
        Lv = N * mpmath.pi
        T, I2, Ig = orbit(hmax(mm))
        e = 2 * T / Lv
        sub = {m: mq, L: N * sp.pi}
        for got, want in ((num(b.P, sub), 2 - e**2), (num(b.Delta, sub), e * I2 / 2), (num(b.G, sub), 2 * e**3 * Ig),
                          (num(b.eps, sub), e), (num(b.xi, sub), 1 / (e * mpmath.sqrt(hmax(mm) ** 2 / 8 - mpmath.mpf(1) / 4)))):
            assert abs(got - want) <= TOL30 * abs(want), (mv, N, got, want)


def test_profile_hinged_and_delta_quadrature(branch):
    b = branch
    with mpmath.workdps(20):
        mv = mpmath.mpf("0.4")
        out = []
        for N in (21, 43):
            Lv = N * mpmath.pi
            Kv = mpmath.ellipk(mv)
            h = lambda x: 8 * Kv / Lv * mpmath.ellipfun("dn", 2 * Kv * x / Lv, m=mv) * mpmath.cos(x)  # noqa: E731
            assert abs(h(Lv / 2)) < 1e-15 and abs(mpmath.diff(h, Lv / 2, 2)) < 1e-15
            nodes = mpmath.linspace(-Lv / 2, Lv / 2, N + 1)
            D = mpmath.quad(lambda x: 1 - mpmath.sqrt(1 - mpmath.diff(h, x) ** 2), nodes)
            want = num(b.Delta, {m: sp.Rational(2, 5), L: N * sp.pi}, 20)
            e = num(b.eps, {m: sp.Rational(2, 5), L: N * sp.pi}, 20)
            out.append(abs(D / want - 1) / e**2)
        # relative error O(eps^2): the scaled error is the same at both lengths
        assert 0.8 < out[0] / out[1] < 1.25


# --------------------------------------------------------------------------- weak localization
def test_weak_series_exact_coefficients():
    n = 9
    a, bb = hyp_series(n)
    d_ref = [4 * c for c in mul(a, bb, n)]  # 16 K E/pi^2
    K2 = mul(a, a, n)
    p_ref = [4 * (2 * K2[j] - (K2[j - 1] if j else 0)) for j in range(n)]  # 16 (2 - m) K^2/pi^2
    w = F.weak_series(8)
    for j in range(n):
        assert w["Delta"].coeff(m, j) == sp.Rational(d_ref[j].numerator, d_ref[j].denominator)
        assert w["P"].coeff(m, j) == sp.Rational(p_ref[j].numerator, p_ref[j].denominator)
    assert w["Delta"].coeff(m, 2) == sp.Rational(1, 8) and w["P"].coeff(m, 2) == sp.Rational(3, 4)


@pytest.mark.parametrize("which", ["Delta", "P"])
def test_weak_series_error_falls_at_order(which):
    w = F.weak_series(8)[which]
    with mpmath.workdps(40):
        for order in (2, 5, 8):  # truncations through m^order: error / m^(order+1) -> next coefficient
            nxt = num(w.coeff(m, order + 1), {}, 40) if order < 8 else None
            vals = []
            for mv in ("1e-3", "1e-4"):
                x = mpmath.mpf(mv)
                Kv, Ev = mpmath.ellipk(x), mpmath.ellipe(x)
                exact = 16 * Kv * Ev / mpmath.pi**2 if which == "Delta" else 16 * (2 - x) * Kv**2 / mpmath.pi**2
                trunc = sum(num(w.coeff(m, j), {}, 40) * x**j for j in range(order + 1))
                vals.append((exact - trunc) / x ** (order + 1))
            if nxt is not None:
                assert abs(vals[1] / nxt - 1) < 2e-3
            else:
                assert abs(vals[0] / vals[1] - 1) < 2e-3  # converged: the error is O(m^9)


def test_weak_elimination():
    el = F.weak_elimination(6)
    p = el["p_of_t"]
    assert [p.coeff(t, j) for j in range(4)] == [8, 6, sp.Rational(3, 8), sp.Rational(3, 128)]
    # independent elimination: ansatz p = sum c_j t^(j/2) matched in powers of m with exact series
    n = 9
    a, bb = hyp_series(n)
    d = [4 * c for c in mul(a, bb, n)]
    K2 = mul(a, a, n)
    pp = [4 * (2 * K2[j] - (K2[j - 1] if j else 0)) for j in range(n)]
    tm = sum(sp.Rational(d[j].numerator, d[j].denominator) * m**j for j in range(2, n))
    pm = sum(sp.Rational(pp[j].numerator, pp[j].denominator) * m**j for j in range(n))
    cs = sp.symbols("c0:4")
    ans = sum(c * tm**j for j, c in enumerate(cs))  # integer powers suffice (no odd powers of r appear)
    eqs = sp.Poly(sp.expand(ans - pm), m).all_coeffs()[::-1][:8]
    sol = sp.solve(eqs, cs, dict=True)
    assert sol and [sol[0][c] for c in cs] == [8, 6, sp.Rational(3, 8), sp.Rational(3, 128)]
    # m(r) starts as sqrt(8 t)
    assert el["m_of_r"].coeff(F.r, 1) == 2 * sp.sqrt(2)


def test_weak_amplitudes_and_M_exp():
    wa = F.weak_amplitudes(2)
    assert sp.simplify(wa["A0"] - (4 * sp.pi / L + sp.pi * m / L + 9 * sp.pi * m**2 / (16 * L))) == 0
    c1 = wa["A1"].coeff(m, 1)
    assert sp.simplify(c1 - sp.pi * sp.cos(2 * sp.pi**2 / L) / L) == 0
    assert sp.simplify(wa["M_exp"].coeff(m, 1) - sp.sin(sp.pi**2 / L) ** 2 / 2) == 0
    with mpmath.workdps(30):
        Lv = 21 * mpmath.pi
        errs = []
        for mv in ("1e-3", "1e-4"):
            x = mpmath.mpf(mv)
            Kv = mpmath.ellipk(x)
            A1 = 8 * Kv / Lv * mpmath.ellipfun("dn", 2 * mpmath.pi * Kv / Lv, m=x)
            trunc = num(wa["A1"], {m: sp.Rational(mv), L: 21 * sp.pi})
            errs.append(abs(A1 - trunc) / x**3)
        assert 0.5 < errs[0] / errs[1] < 2  # the error of the O(m^2) truncation is O(m^3)


# --------------------------------------------------------------------------- strong localization
def test_strong_limit():
    stg = F.strong_series(3)
    assert sp.simplify(stg["Delta_over_16K/L"] - E(m)) == 0
    assert sp.simplify(stg["(2-P)_over_16K^2/L^2"] - (2 - m)) == 0
    assert sp.simplify(stg["(2-P)_over_Delta^2/16"] - (2 - m) / E(m) ** 2) == 0
    assert sp.simplify(stg["A0_over_Delta/2"] - 1 / E(m)) == 0
    assert sp.simplify(stg["xi_times_Delta/8"] - E(m) / sp.sqrt(m)) == 0
    ser = stg["(2-P)_over_Delta^2/16_series"]
    lin = sp.expand(ser).coeff(m1, 1)
    assert sp.simplify(lin - (sp.log(m1) / 2 + sp.Rational(3, 2) - 2 * sp.log(2))) == 0
    from asymptotics.jacobi import mpmath_ellipe

    with mpmath.workdps(40):
        errs = []
        for m1v in ("1e-6", "1e-9"):
            x = mpmath.mpf(m1v)
            exact = (1 + x) / mpmath_ellipe(m1=x) ** 2
            trunc = num(ser, {m1: sp.Rational(m1v)}, 40)
            errs.append(abs(exact - trunc) / (x**3 * mpmath.log(x) ** 3))
        assert 0.2 < errs[0] / errs[1] < 5  # O(m1^3 log^3 m1) after the m1^2 terms


# --------------------------------------------------------------------------- numbers of Secs. IV and VI
def test_xi_equals_L_and_excess():
    got = F.xi_equals_L(30)
    with mpmath.workdps(40):
        ref = mpmath.findroot(lambda x: 2 * mpmath.sqrt(x) * mpmath.ellipk(x) - 1, mpmath.mpf("0.1"))
        T, I2, _ = orbit(hmax(ref))
        exc = T * I2 / (4 * mpmath.pi**2) - 1
        assert abs(got["m"] - ref) < 1e-28
        assert abs(got["excess"] / exc - 1) < 1e-25
    assert 3.2e-4 < float(got["excess"]) < 3.21e-4  # 0.032 %, not 0.4 %


def test_observed_critical_against_orbit():
    oc = F.observed_critical()
    with mpmath.workdps(30):
        for mv in ("0.1", "0.3"):
            T, I2, _ = orbit(hmax(mpmath.mpf(mv)))
            assert abs(oc[mv]["P_ratio"] - T**2 / (2 * mpmath.pi**2)) < TOL30
            assert abs(oc[mv]["Delta_ratio"] - T * I2 / (4 * mpmath.pi**2)) < TOL30
        T, I2, _ = orbit(hmax(oc["m_at_0.4%"]))
        assert abs(T * I2 / (4 * mpmath.pi**2) - mpmath.mpf("1.004")) < TOL30


# --------------------------------------------------------------------------- matching and modes
def test_slopes():
    sl = F.slopes(3)
    assert sp.simplify(sl["below"] - (-2 / L + 12 * sp.pi**2 / L**3 + 15 * sp.pi**4 / (2 * L**5))) == 0
    assert sl["above"] == -6 / L
    assert sp.simplify(sl["P_periodic_at_Delta_F_minus_P_F"] - (24 * sp.pi**4 / L**4 + 10 * sp.pi**6 / L**6)) == 0
    with mpmath.workdps(40):
        Lv = 41 * mpmath.pi

        def per(k):
            Kv, Ev = mpmath.ellipk(k**2), mpmath.ellipe(k**2)
            return 2 * Lv * (1 - Ev / Kv), 4 * Kv**2 / mpmath.pi**2 + mpmath.pi**2 * (1 - 2 * k**2) / (4 * Kv**2)

        kF = mpmath.findroot(lambda k: per(k)[0] - 4 * mpmath.pi**2 / Lv, mpmath.mpf("0.03"))
        (D1, P1), (D2, P2) = per(kF - mpmath.mpf("1e-15")), per(kF + mpmath.mpf("1e-15"))
        num_below = (P2 - P1) / (D2 - D1)
        series = num(sl["below"], {L: 41 * sp.pi}, 40)
        # the series is through L^-5: the remainder is O(L^-7) ~ 1e-8 relative here
        assert abs(num_below / series - 1) < 1e-7


def test_higher_modes_have_higher_energy():
    me = F.mode_energies(n_max=3, tau_over_tauF=3.5, D_over_DF=10)
    load = [me["equal_load"][n]["(G-G_W)/eps^3"] for n in (1, 2, 3)]
    disp = [me["equal_displacement"][n]["(E-2Delta)L^3/D^2"] for n in (1, 2, 3)]
    assert load[0] < load[1] < load[2] < 0
    assert disp[0] < disp[1] < disp[2] < me["equal_displacement"]["wrinkles"]["(E-2Delta)L^3/D^2"] == -1.0
    with mpmath.workdps(30):
        mv = mpmath.mpf(me["equal_load"][2]["m"])
        T, _, Ig = orbit(hmax(mv))
        tau = 4 * T
        assert abs(tau / (2 * mpmath.sqrt(2) * mpmath.pi) / mpmath.mpf("3.5") - 1) < 1e-12
        assert abs(4 * Ig - tau / 4 - me["equal_load"][2]["(G-G_W)/eps^3"]) < 1e-10


def test_twelve_uses_cn_dn_only_through_the_layer():
    # cn at m = 1 reduces to the dn fold (both sech): the two families meet there
    c = F.jacobi_solution("cn")
    d = F.jacobi_solution("dn")
    assert sp.simplify(c.kappa2.subs(m, 1) - d.kappa2.subs(m, 1)) == 0
    assert sp.simplify(c.A2.subs(m, 1) - d.A2.subs(m, 1)) == 0
    assert cn(S, 1) == dn(S, 1)


# --------------------------------------------------------------------------- the audit checks can fail
def test_mutated_statements_are_detected(monkeypatch):
    from verify.claims import REGISTRY, sec_fold_branch as C
    from verify.claims.context import Context

    ctx = Context()
    assert REGISTRY["pressure-fold"].check(ctx).verdict == "holds"
    monkeypatch.setattr(C, "_paper_P", lambda: 2 - 16 / L**2 * (2 + m) * K(m) ** 2)
    assert REGISTRY["pressure-fold"].check(ctx).verdict == "wrong"
    monkeypatch.setattr(C, "_paper_kappa", lambda: 1 / (2 * sp.sqrt(2 + m)))
    assert REGISTRY["amplitudesolution"].check(ctx).verdict == "wrong"
    monkeypatch.setattr(C, "_paper_Deltafold", lambda: 16 / L * K(m) ** 2)
    assert REGISTRY["Deltafold"].check(ctx).verdict == "wrong"
