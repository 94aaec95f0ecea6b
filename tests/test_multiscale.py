"""The multiple-scale engine (asymptotics.multiscale), checked by routes that share none of its code.

* a direct SymPy route: h, h', h'' written out by hand for the default ansatz,
  the model's density expanded with ``sympy.series``, the fast mean taken as
  the z^0 coefficient in z = exp(i s) - compared with the engine's averaged
  densities exactly and at random points;
* the full G = E - P Delta of explicit profiles by the trapezoidal rule over
  one period L = N pi of the exact integrand (mpmath, 30 digits), compared
  with the engine's sum over orders: the error per unit length must fall as
  eps^(order + 2) (slopes fitted in log-log);
* the identity dG/dsigma = Delta_(n-2) for P = 2 - sigma eps^2 (G is linear in P);
* the exact periodic branch of Sec. III (asymptotics.periodic,
  asymptotics.wrinkle) for the next-order wrinkle, and a shooting solution of
  the full linearised problem about it for the next-order threshold.

Expected numbers are never the paper's: the leading-order coefficients are
pinned from the hand expansion written out in ``test_g4_pinned``, the rest
come from the independent routes above.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import example, given, settings
from hypothesis import strategies as st

from asymptotics import model as M
from asymptotics import multiscale as MS
from asymptotics.multiscale import S, eps
from verify.claims.compare import freeze, sample_max_diff
from verify.claims.sec_fold import engine_G, full_G
from verify.references.stability import null_mode_eps

from .tolerances import tol

H1 = sp.Function("H_1", real=True)(S)


# ----------------------------------------------------------------------------- references
def _cos_env(a, b, tau, harmonic=1):
    w = 2 * mpmath.pi * harmonic / tau
    return lambda x: (a + b * mpmath.cos(w * x), -b * w * mpmath.sin(w * x), -b * w**2 * mpmath.cos(w * x))


def _sin_env(b, tau):
    w = 2 * mpmath.pi / tau
    return lambda x: (b * mpmath.sin(w * x), b * w * mpmath.cos(w * x), -b * w**2 * mpmath.sin(w * x))


def _slope(rows):
    """Least-squares slope of log(err) against log(eps)."""
    x = np.log([float(e) for e, _ in rows])
    y = np.log([float(r) for _, r in rows])
    return float(np.polyfit(x, y, 1)[0])


def _direct_raw(order):
    """Fast-averaged density of the default ansatz h = eps cos(s) H(S), by a route of its own."""
    e, z = sp.symbols("e z")
    H0, H1s, H2 = sp.symbols("H0 H1 H2", real=True)
    C = (z + 1 / z) / 2
    Sn = (z - 1 / z) / (2 * sp.I)
    h = e * C * H0
    hp = e * (-Sn * H0 + e * C * H1s)
    hpp = e * (-C * H0 - 2 * e * Sn * H1s + e**2 * C * H2)
    y0, y1, y2 = sp.symbols("y0 y1 y2")
    g = MS.fold_density().subs(M.h.diff(M.s, 2), y2).subs(M.h.diff(M.s), y1).subs(M.h, y0).subs(M.P, 2 - e**2)
    ser = sp.series(g.subs({y0: h, y1: hp, y2: hpp}, simultaneous=True), e, 0, order + 1).removeO()
    out = {}
    ser = sp.expand(ser)
    for n in range(order + 1):
        # series leaves rational expressions in z; cancel to num / (c z^k), a Laurent polynomial
        num, den = sp.fraction(sp.cancel(sp.together(ser.coeff(e, n))))
        dpoly = sp.Poly(den, z)
        if len(dpoly.terms()) != 1:
            raise AssertionError(f"not a Laurent polynomial in z: {den}")
        ((kz,), c0), = dpoly.terms()
        out[n] = sp.expand(sp.Poly(num, z).coeff_monomial(z**kz) / c0) if num != 0 else sp.S.Zero
    return out, (H0, H1s, H2)


# ----------------------------------------------------------------------------- exact structure
def test_g4_pinned():
    """G_1's density, from the hand expansion of the quadratic and quartic parts.

    Quadratic part h''^2/2 + h^2/2 - P h'^2/2 with h = eps cos(s) H: means
    <h''^2> = eps^2 (H^2/2 + 2 eps^2 H'^2 - eps^2 H H''), <h^2> = eps^2 H^2/2,
    <h'^2> = eps^2 (H^2/2 + eps^2 H'^2/2); at P = 2 - eps^2 the eps^4 part is
    H'^2/2 - H H''/2 + H^2/4 -> H'^2 + H^2/4 after one integration by parts.
    Quartic part h''^2 h'^2/2 - h^2 h'^2/4 - 2 h'^4/8 with <c^2 s^2> = 1/8,
    <s^4> = 3/8: H^4 (1/16 - 1/32 - 3/32) = -H^4/16.
    """
    lo = MS.leading_order()
    g4 = sp.expand(lo.G1)
    assert g4.coeff(H1.diff(S), 2) == 1
    assert g4.coeff(H1, 2) == sp.Rational(1, 4)
    assert g4.coeff(H1, 4) == sp.Rational(-1, 16)
    assert sp.expand(g4 - (H1.diff(S) ** 2 + H1**2 / 4 - H1**4 / 16)) == 0
    assert sp.expand(lo.boundary + H1 * H1.diff(S) / 2) == 0
    assert lo.G0 == 0 and lo.odd[1] == 0 and lo.odd[3] == 0
    assert lo.wrinkle_energy_per_length == sp.Rational(1, 4)


@pytest.mark.parametrize("order", [4, 6])
def test_raw_densities_match_direct_route(order):
    direct, (H0, H1s, H2) = _direct_raw(order)
    ex = MS.expand(order=order)
    to_sym = lambda expr: expr.subs(H1.diff(S, 2), H2).subs(H1.diff(S), H1s).subs(H1, H0)
    for n in range(order + 1):
        mine = to_sym(ex.raw[n])
        assert sp.expand(mine - direct[n]) == 0, (n, mine, direct[n])
        rtol, _ = tol("default", "default", "mpmath30")
        assert sample_max_diff(mine, direct[n]) < rtol


def test_integration_by_parts_is_an_identity():
    ex = MS.expand(ansatz=MS.Ansatz.general(1, 3), order=6)
    funcs = ex.functions
    for n in range(7):
        # raw = g + dF/dS exactly, and raw - g is a null Lagrangian
        assert sp.expand(ex.raw[n] - ex.g[n] - ex.boundary[n].diff(S)) == 0
        assert MS.is_null_lagrangian(ex.raw[n] - ex.g[n], funcs)
        # reduced form: a monomial whose top derivative u^(d) is unique and linear keeps it
        # only next to a lower-ranked amplitude at order d - 1 (A_13' B_13'' stays, since
        # it has no first-order form; H H'' never stays)
        rank = {f.func.__name__: i for i, f in enumerate(funcs)}
        for term in sp.Add.make_args(freeze(ex.g[n])):
            orders = {}
            for x, e in term.as_powers_dict().items():
                if isinstance(x, sp.Symbol):
                    name, d = x.name.rsplit("_", 1)
                    orders[(name, int(d))] = int(e)
            if not orders:
                continue
            dmax = max(d for _, d in orders)
            tops = [(f, e) for (f, d), e in orders.items() if d == dmax]
            if dmax >= 1 and len(tops) == 1 and tops[0][1] == 1:
                u = tops[0][0]
                assert any(d == dmax - 1 and f != u and rank[f] < rank[u] for (f, d) in orders), term


def test_hinged_boundary_terms_vanish_at_leading_orders():
    ex = MS.expand(ansatz=MS.Ansatz.default(3), order=6)
    for n in range(6):
        assert MS.boundary_under_hinged(ex, n) == 0, (n, ex.boundary[n])
    # at eps^6 what survives H_j' = 0 is recorded (second derivatives at the ends)
    left = MS.boundary_under_hinged(ex, 6)
    assert not left.has(H1.diff(S)) or left == 0


@pytest.mark.parametrize("ansatz", [MS.Ansatz.default(3), MS.Ansatz.general(1, 2)], ids=["default3", "general1-2"])
def test_energy_identity_dG_dsigma_is_delta(ansatz):
    """G = E - P Delta with P = 2 - sigma eps^2: dG_n/dsigma = Delta_(n-2), order by order."""
    sigma = sp.Symbol("sigma", positive=True)
    exG = MS.expand(ansatz=ansatz, order=6, load=2 - sigma * eps**2)
    exD = MS.expand(MS.delta_density(), ansatz, 4)
    rtol, _ = tol("default", "default", "mpmath30")
    for n in range(7):
        lhs = sp.diff(exG.raw[n], sigma)
        rhs = exD.raw[n - 2] if n >= 2 else 0
        assert sp.expand(lhs - rhs) == 0, n
        assert sp.expand(sp.diff(exG.g[n], sigma) - (exD.g[n - 2] if n >= 2 else 0)) == 0, n
        assert sample_max_diff(lhs, rhs) < rtol
    # the unperturbed load is recovered at sigma = 1
    ex1 = MS.expand(ansatz=ansatz, order=6)
    for n in range(7):
        assert sp.expand(exG.g[n].subs(sigma, 1) - ex1.g[n]) == 0


def test_delta_expansion_against_quadrature():
    """The engine's Delta series against the quadrature of Eq. (delta-h), error at eps^6 per length."""
    exD = MS.expand(MS.delta_density(), MS.Ansatz.default(1), 4)
    rows = []
    with mpmath.workdps(30):
        tau = mpmath.mpf(3)
        env = _cos_env(mpmath.mpf("1.2"), mpmath.mpf("0.5"), tau)
        for N in (25, 49, 97):
            e = tau / (N * mpmath.pi)
            D = full_G(e, N, [(1, 1, "cos", env)], 0, density="Delta")
            De = engine_G(exD, e, tau, {H1: env}, 4)
            rows.append((e, abs(D - De) / (N * mpmath.pi)))
    assert abs(_slope(rows) - 6) < 0.05, rows


# ----------------------------------------------------------------------------- convergence of the full G
@pytest.mark.parametrize("order", [2, 4, 6])
def test_full_G_converges_at_the_claimed_order(order):
    """h = eps cos(s) (a + b cos(2 pi S/tau)), tau = eps L fixed, L = N pi, P = 2 - eps^2.

    The engine's sum through eps^order misses eps^(order + 2) per unit length
    (odd orders vanish), so the log-log slope of the error must be order + 2.
    """
    ex = MS.expand(order=order)
    rows = []
    with mpmath.workdps(30):
        tau = mpmath.mpf(3)
        env = _cos_env(mpmath.mpf("1.2"), mpmath.mpf("0.5"), tau)
        for N in (25, 49, 97):
            e = tau / (N * mpmath.pi)
            G = full_G(e, N, [(1, 1, "cos", env)], 2 - e**2)
            G_fine = full_G(e, N, [(1, 1, "cos", env)], 2 - e**2, pts_per_pi=26)
            # the reference certifies itself: two rules agree far below the error measured
            assert abs(G - G_fine) < mpmath.mpf(10) ** -28 * N
            rows.append((e, abs(G - engine_G(ex, e, tau, {H1: env}, order)) / (N * mpmath.pi)))
    slope = _slope(rows)
    # measured 4.00, 6.00, 8.00 (to 3e-3); 0.05 leaves room for the O(eps^2) drift of the prefactor
    assert abs(slope - (order + 2)) < 0.05, (slope, rows)


def test_full_G_with_harmonics_converges_at_eps7():
    """A profile with sin(s), cos(3s), sin(3s) parts - the general ansatz's odd harmonics.

    Only odd harmonics: then every term of the (even) density has an even fast
    harmonic, whose integral over L = N pi, N odd, the fast mean gets right; an
    odd fast harmonic (e.g. from a mean A_10 times H_1) would integrate to an
    O(1) end contribution instead (see the module docstring).
    """
    ans = MS.Ansatz.general(1, 3)
    ex = MS.expand(ansatz=ans, order=6)
    f = {m.func.func.__name__: m.func for m in ans.modes}
    rows = []
    with mpmath.workdps(30):
        tau = mpmath.mpf(3)
        envs = {
            f["H_1"]: _cos_env(mpmath.mpf("1.2"), mpmath.mpf("0.5"), tau),
            f["B_11"]: _sin_env(mpmath.mpf("0.3"), tau),
            f["A_13"]: _cos_env(mpmath.mpf("0.2"), mpmath.mpf("0.1"), tau),
            f["B_13"]: _sin_env(mpmath.mpf("0.15"), tau),
        }
        terms = [(1, 1, "cos", envs[f["H_1"]]), (1, 1, "sin", envs[f["B_11"]]),
                 (1, 3, "cos", envs[f["A_13"]]), (1, 3, "sin", envs[f["B_13"]])]
        for N in (25, 49, 97):
            e = tau / (N * mpmath.pi)
            G = full_G(e, N, terms, 2 - e**2)
            rows.append((e, abs(G - engine_G(ex, e, tau, envs, 6)) / (N * mpmath.pi)))
    # all amplitudes O(1) and odd orders present: the first omitted order is eps^7 per length
    slope = _slope(rows)
    assert abs(slope - 7) < 0.1, (slope, rows)


@pytest.mark.slow
def test_full_G_dn_envelope():
    """The fold envelope H = 4 kappa dn(kappa S, m), kappa tau = 2 K(m): slopes 6 and 8."""
    with mpmath.workdps(30):
        m = mpmath.mpf("0.5")
        kap = 1 / (2 * mpmath.sqrt(2 - m))
        tau = 2 * mpmath.ellipk(m) / kap

        def env(x):
            sn, cn, dn = (mpmath.ellipfun(w, kap * x, m=m) for w in ("sn", "cn", "dn"))
            return 4 * kap * dn, -4 * kap**2 * m * sn * cn, -4 * kap**3 * m * dn * (cn**2 - sn**2)

        for order in (4, 6):
            ex = MS.expand(order=order)
            rows = []
            for N in (25, 49, 97):
                e = tau / (N * mpmath.pi)
                G = full_G(e, N, [(1, 1, "cos", env)], 2 - e**2)
                rows.append((e, abs(G - engine_G(ex, e, tau, {H1: env}, order, n_pts=256)) / (N * mpmath.pi)))
            assert abs(_slope(rows) - (order + 2)) < 0.1, (order, rows)


# ----------------------------------------------------------------------------- leading order
@settings(max_examples=12)
@given(
    logk=st.floats(math.log(0.5), math.log(2.0)),
    P=st.floats(0.5, 3.0),
)
@example(logk=0.0, P=2.0)
@example(logk=1e-11, P=1.0)  # found by hypothesis: nsimplify(k) was 1
def test_neutral_curve_against_small_amplitude_quadrature(logk, P):
    """The engine's G_0 coefficient of H_1^2 is the quadratic energy per length of A cos(k s)."""
    nc = MS.neutral_curve()
    k = math.exp(logk)
    # the exact binary values: nsimplify rounded k = 1 + 1e-11 to 1, so the engine was evaluated at another k
    c1 = float(nc["c1"].subs({MS.k_c: sp.Rational(k), MS.P_W: sp.Rational(P)}))
    with mpmath.workdps(30):
        A, kk, PP = mpmath.mpf("1e-8"), mpmath.mpf(k), mpmath.mpf(P)
        L = 2 * mpmath.pi / kk
        w = lambda s: 1 - (A * kk * mpmath.sin(kk * s)) ** 2
        dens = lambda s: ((A * kk**2 * mpmath.cos(kk * s)) ** 2 / w(s) + (A * mpmath.cos(kk * s)) ** 2 * mpmath.sqrt(w(s))) / 2 - PP * (1 - mpmath.sqrt(w(s)))
        quad = mpmath.quad(dens, [0, L / 2, L]) / L / A**2
    # O(A^2) = 1e-16 remainder plus quadrature rounding at 30 digits
    assert abs(float(quad) - c1) < 1e-13, (k, P, float(quad), c1)


def test_neutral_curve_minimum():
    nc = MS.neutral_curve()
    assert sp.simplify(nc["P_W_of_k"] - (MS.k_c**2 + MS.k_c**-2)) == 0
    assert nc["k_c"] == 1 and nc["P_W"] == 2
    coeffs = nc["coefficients_at_minimum"]
    assert coeffs[(1, "cos")] == 0 and coeffs[(1, "sin")] == 0
    assert all(v > 0 for (n, _), v in coeffs.items() if n != 1)
    # the eps^3 coupling of H_1 and B_11 is proportional to dP_W/dk_c, zero at k_c = 1
    B11 = sp.Function("B_11", real=True)(S)
    coupling = sp.expand(nc["g3_on_neutral_curve"]).coeff(H1 * B11.diff(S))
    ratio = sp.simplify(coupling / sp.diff(nc["P_W_of_k"], MS.k_c))
    assert not ratio.has(H1, B11) and sp.simplify(ratio.subs(MS.k_c, 1)) != 0
    assert coupling.subs(MS.k_c, 1) == 0


def test_amplitude_equation_and_wrinkle():
    lo = MS.leading_order()
    amp = lo.amplitude_equation
    assert amp.coeff(H1.diff(S, 2)) == 1
    assert lo.constant_solutions == (-sp.sqrt(2), 0, sp.sqrt(2))
    # H_1 = sqrt(2): the full G per unit length over eps^4 tends to the engine's value
    rows = []
    with mpmath.workdps(30):
        sq2 = mpmath.sqrt(2)
        for N in (51, 101, 201):
            e = mpmath.mpf(1) / N
            G = full_G(e, N, [(1, 1, "cos", lambda x: (sq2, 0, 0))], 2 - e**2)
            rows.append((e, abs(G / (N * mpmath.pi) / e**4 - mpmath.mpf(1) / 4)))
    assert abs(_slope(rows) - 2) < 0.05, rows


def test_hinged_condition():
    hc = MS.hinged_condition(2)
    Mi = hc["M"]
    for sign in (1, -1):
        assert hc["ends"][sign]["h"] == 0
        hpp = hc["ends"][sign]["h''"]
        end = sign * eps * (2 * Mi + 1) * sp.pi / 2
        d1 = sp.Subs(sp.Derivative(sp.Function("H_1", real=True)(S), S), S, end)
        d2 = sp.Subs(sp.Derivative(sp.Function("H_2", real=True)(S), S), S, end)
        want = -sign * 2 * (-1) ** Mi * eps**2 * (d1 + eps * d2)
        assert sp.simplify((hpp - want).doit()) == 0
    # numeric: h'' at s = L/2 by mpmath differentiation, N = 9 (M = 4)
    with mpmath.workdps(30):
        e, N = mpmath.mpf("0.03"), 9
        Hf = lambda x: 1 + mpmath.mpf("0.4") * mpmath.sin(x)
        num = mpmath.diff(lambda s: e * mpmath.cos(s) * Hf(e * s), N * mpmath.pi / 2, 2)
        pred = -2 * e**2 * (-1) ** 4 * mpmath.mpf("0.4") * mpmath.cos(e * N * mpmath.pi / 2)
        assert abs(num - pred) < mpmath.mpf(10) ** -25


def test_latex_and_functional_forms():
    ex = MS.expand(order=4)
    tex = ex.latex(4)
    assert r"\epsilon^{4}" in tex and "H_{1}" in tex
    assert sp.expand(ex.functional("ds") - eps**4 * ex.g[4]) == 0
    assert sp.expand(ex.functional("dS") - eps**3 * ex.g[4]) == 0
    el = ex.euler_lagrange(4)
    assert len(el) == 1


# ----------------------------------------------------------------------------- next order
def test_next_order_wrinkle_branch_matches_exact_periodic():
    from asymptotics import periodic as PB

    no = MS.next_order()
    exact = PB.series_in_delta(2)
    delta = sp.Symbol("delta", positive=True)
    assert sp.expand(no.load_of_delta - exact["P"].subs(PB.delta_ratio, delta)) == 0
    # the default ansatz (no harmonics) gets the delta^2 term wrong
    assert sp.expand(no.default_load_of_delta - exact["P"].subs(PB.delta_ratio, delta)) != 0
    # amplitude h(0) = eps H_w + eps^3 A_13 against the exact A/sqrt(delta)
    H = H1
    A13 = no.slaved[sp.Function("A_13", real=True)(S)]
    h0 = eps * no.wrinkle_amplitude + eps * A13.subs(H, no.wrinkle_amplitude)
    e2 = sp.expand(2 - no.load_of_delta)  # eps^2 as a series in delta
    amp = sp.series((h0 / sp.sqrt(delta)).subs(eps, sp.sqrt(e2)), delta, 0, 2).removeO()
    want = exact["A_over_sqrt_delta"].subs(PB.delta_ratio, delta)
    assert sp.expand(sp.series(amp - want, delta, 0, 2).removeO()) == 0


def test_third_harmonic_against_exact_periodic_profile():
    """A_13/H_1 = eps^2 H^2/64 against the Fourier coefficients of h = -(2k/q) cn(q s)."""
    no = MS.next_order()
    A13 = no.slaved[sp.Function("A_13", real=True)(S)]
    ratio_expr = sp.simplify(A13 / H1).subs(H1, sp.sqrt(2))  # leading order: eps^2/32
    from asymptotics.wrinkle import load_commensurate

    devs = []
    with mpmath.workdps(30):
        for kk in ("0.08", "0.04", "0.02"):
            k = mpmath.mpf(kk)
            m = k**2
            q = 2 * mpmath.ellipk(m) / mpmath.pi
            def coef(n, q=q, m=m):
                return mpmath.quad(lambda s: mpmath.ellipfun("cn", q * s, m=m) * mpmath.cos(n * s), [0, mpmath.pi / 2, mpmath.pi])

            c1, c3 = coef(1), coef(3)
            e2 = 2 - mpmath.mpf(float(load_commensurate(float(k), 7 * math.pi)))
            pred = mpmath.mpf(str(sp.N(ratio_expr.subs(eps, sp.sqrt(sp.Float(str(e2), 30))), 30)))
            devs.append((mpmath.sqrt(e2), abs(c3 / c1 / pred - 1)))
    # the relative deviation is the next order, O(eps^2)
    assert abs(_slope(devs) - 2) < 0.1, devs


def test_next_order_structure_pinned():
    """Regression pins of the eps^6 reduction (derived by the engine; checked by the tests above and below)."""
    no = MS.next_order()
    assert no.slaved[sp.Function("A_13", real=True)(S)] == eps**2 * H1**3 / 64
    assert {str(f): a for f, a in no.scaling.items()} == {"B_11(S)": 1, "A_13(S)": 2, "B_13(S)": 3}
    assert no.wrinkle_amplitude == sp.sqrt(2)
    assert sp.expand(no.delta_per_length - (eps**2 / 2 + 3 * eps**4 / 16)) == 0
    assert sp.expand(no.threshold_q2 - (sp.Rational(1, 2) + sp.Rational(7, 32) * eps**2)) == 0
    L = M.L
    assert sp.expand(no.Delta_F - (4 * sp.pi**2 / L - 2 * sp.pi**4 / L**3)) == 0
    assert sp.expand(no.P_F - (2 - 8 * sp.pi**2 / L**2 + 28 * sp.pi**4 / L**4)) == 0
    # the phase equation is forced by H' only: beta = 0 solves it for a uniform envelope
    beta = sp.Function("beta", real=True)(S)
    assert sp.expand(no.phase_equation.subs(beta, 0).subs(H1, sp.sqrt(2)).doit()) == 0


def test_threshold_against_shooting():
    """eps L = tau_F (1 + c eps^2): the engine's c = -7/32 against the full linearised problem at N = 41."""
    no = MS.next_order()
    t0, t2 = (float(no.tau_F.coeff(eps, n)) for n in (0, 2))
    N = 41
    e = null_mode_eps(N)
    c = (e * N * math.pi / t0 - 1) / e**2
    # the remainder is O(eps^2); measured |c + 7/32| = 0.10 eps^2 at N = 41
    assert abs(c - t2 / t0) < 0.5 * e**2, (c, t2 / t0, e)


@pytest.mark.slow
def test_threshold_richardson_and_odd_mode():
    """Both envelope parities: (eps L/tau_0 - 1)/eps^2 -> -7/32, with tau_0 = 2^(3/2) pi (even), 2^(1/2) pi (odd)."""
    no = MS.next_order()
    pred = float(no.tau_F.coeff(eps, 2) / no.tau_F.coeff(eps, 0))
    for parity, tau0 in (("even", 2 * math.sqrt(2) * math.pi), ("odd", math.sqrt(2) * math.pi)):
        cs = []
        for N in (21, 41, 81):
            e = null_mode_eps(N, parity)
            cs.append((e, (e * N * math.pi / tau0 - 1) / e**2))
        # Richardson on c(eps) = c0 + c1 eps^2 from the two smallest eps
        (e1, c1), (e2, c2) = cs[-2], cs[-1]
        c0 = (c2 * e1**2 - c1 * e2**2) / (e1**2 - e2**2)
        assert abs(c0 - pred) < 2e-4, (parity, cs, c0)


def test_resonant_amplitudes_and_solvability():
    """Resonant = zero quadratic coefficient at their own order; their equations are the solvability ones."""
    ex = MS.expand(ansatz=MS.Ansatz.general(1, 3), order=6)
    names = {f.func.__name__ for f in ex.resonant()}
    assert names == {"H_1", "B_11"}
    exd = MS.expand(ansatz=MS.Ansatz.default(3), order=6)
    lo = MS.leading_order()
    sol4 = exd.solvability(4)
    assert set(sol4) == {H1} and sp.expand(sol4[H1] - lo.euler_lagrange) == 0
    # at eps^5 the variation in H_2 repeats Eq. (amplitude): g_5 is the first variation of G_1
    H2 = sp.Function("H_2", real=True)(S)
    assert sp.expand(exd.solvability(5)[H2] - lo.euler_lagrange) == 0
    t = sp.Symbol("t")
    first_var = sp.diff(lo.G1.subs(H1, H1 + t * H2).doit(), t).subs(t, 0)
    assert MS.is_null_lagrangian(sp.expand(exd.g[5] - first_var), [H1, H2])


# ----------------------------------------------------------------------------- the audit claims flip
def _sec_fold_or_skip():
    from verify.claims import REGISTRY

    if REGISTRY["energy4"].pending_issue is not None:
        pytest.fail("energy4 has no check: verify.claims.sec_fold must be imported by verify.claims")
    from verify.claims import sec_fold

    return sec_fold, REGISTRY


def test_energy4_check_flips_with_the_transcription(monkeypatch):
    sec_fold, REGISTRY = _sec_fold_or_skip()
    from verify.claims.context import Context

    run = lambda: REGISTRY["energy4"].check(Context()).verdict
    assert run() == "holds-with-correction"
    monkeypatch.setattr(sec_fold, "paper_energy4", lambda: H1.diff(S) ** 2 - H1**4 / 16 + H1**2 / 4)
    assert run() == "holds"
    monkeypatch.setattr(sec_fold, "paper_energy4", lambda: H1.diff(S) ** 2 - H1**4 / 8 + H1**2 / 4)
    assert run() == "wrong"


def test_amplitude_check_flips_with_the_transcription(monkeypatch):
    sec_fold, REGISTRY = _sec_fold_or_skip()
    from verify.claims.context import Context

    assert REGISTRY["amplitude"].check(Context()).verdict == "holds"
    monkeypatch.setattr(sec_fold, "paper_amplitude", lambda: H1.diff(S, 2) + H1**3 / 4 - H1 / 4)
    assert REGISTRY["amplitude"].check(Context()).verdict == "wrong"
