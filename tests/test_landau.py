"""The Landau expansion of Sec. V A (asymptotics.landau) and the claims of Sec. V.

Closed forms are checked exactly against forms derived by hand (stated in
each test) and numerically against mpmath quadrature at 30 digits, which
shares nothing with the moment system; series are checked against
quadrature with the error falling at the first omitted order.
"""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp
from hypothesis import example, given, settings
from hypothesis import strategies as st

from asymptotics import landau as LD
from asymptotics import model as M
from asymptotics.jacobi import E, K
from asymptotics.landau import Density, m, tau

from tests.tolerances import tol

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

# Quadrature at 30 digits against closed forms evaluated at 30 digits: only rounding differs
# (the table's mpmath30 entry, 5 digits of margin).
RTOL_30 = tol("default", "default", "mpmath30")[0]

#: The order-eps^4 density with the prefactor the paper's G_W = L eps^4/4 implies
#: (and the engine derives); the printed Eq. (energy4) is half of it.
DENS = Density(sp.Integer(1), sp.Rational(1, 4), sp.Rational(1, 16))
PRINTED = Density(sp.Rational(1, 2), sp.Rational(1, 8), sp.Rational(1, 32))


def _mp(expr, **vals):
    subs = {sp.Symbol(k, positive=True): sp.Float(v, 40) for k, v in vals.items()}
    return mpmath.mpf(str(sp.N(expr.subs(subs), 35)))


def _quad_period(f, mv):
    """int_{-K}^{K} f(u) du by mpmath quadrature (even integrands: twice [0, K])."""
    Kv = mpmath.ellipk(mv)
    return 2 * mpmath.quad(f, [0, Kv / 2, Kv])


# --- period integrals -----------------------------------------------------------------
def test_moments_match_hand_derived_forms():
    # by hand: int sn^2 = 2(K - E)/m; int sn^4 = 2[(2 + m) K - 2 (1 + m) E]/(3 m^2) over [-K, K]
    M0, M1, M2 = LD.sn_moments(2)
    Kk, Ee = K(m), E(m)
    assert sp.simplify(M0 - 2 * Kk) == 0
    assert sp.simplify(M1 - 2 * (Kk - Ee) / m) == 0
    assert sp.simplify(M2 - 2 * ((2 + m) * Kk - 2 * (1 + m) * Ee) / (3 * m**2)) == 0


def test_envelope_integrals_match_hand_derived_forms():
    # by hand (Byrd & Friedman 314.02, 320.02 doubled): int dn^4 = (2/3)[2(2-m)E - (1-m)K],
    # int (dn')^2 = (2/3)[(2-m)E - 2(1-m)K]
    ei = LD.envelope_integrals()
    Kk, Ee = K(m), E(m)
    assert sp.simplify(ei["dn2"] - 2 * Ee) == 0
    assert sp.simplify(ei["dn4"] - sp.Rational(2, 3) * (2 * (2 - m) * Ee - (1 - m) * Kk)) == 0
    assert sp.simplify(ei["dnp2"] - sp.Rational(2, 3) * ((2 - m) * Ee - 2 * (1 - m) * Kk)) == 0


@settings(max_examples=30)
@given(st.sampled_from(["m", "m1"]), st.floats(min_value=-6.0, max_value=-0.05))
@example("m", -6.0)  # m = 1e-6: the 1/m^j of the moments cancel to leave O(1)
@example("m1", -6.0)  # m1 = 1e-6: K ~ 8, the logarithmic end
def test_envelope_integrals_against_quadrature(which, log10_x):
    # m or its complement m1 = 1 - m drawn log-uniformly in [1e-6, 0.9]
    with mpmath.workdps(30):
        xv = mpmath.mpf(10) ** log10_x
        mv = xv if which == "m" else 1 - xv
        ei = LD.envelope_integrals()
        refs = {
            "dn2": _quad_period(lambda t: mpmath.ellipfun("dn", t, m=mv) ** 2, mv),
            "dn4": _quad_period(lambda t: mpmath.ellipfun("dn", t, m=mv) ** 4, mv),
            "dnp2": _quad_period(lambda t: (mv * mpmath.ellipfun("sn", t, m=mv) * mpmath.ellipfun("cn", t, m=mv)) ** 2, mv),
        }
        for key, ref in refs.items():
            # sympy's evalf raises its working precision through the cancellation of the 1/m^j terms
            got = mpmath.mpf(str(sp.N(ei[key].subs(m, sp.Float(mpmath.nstr(mv, 40), 40)), 35)))
            assert abs(got - ref) <= RTOL_30 * abs(ref), (key, mv, got, ref)


def test_period_integral_rejects_odd_parts():
    with pytest.raises(NotImplementedError):
        LD.period_integral(LD.cn(LD.u, m))


# --- the Landau energy ----------------------------------------------------------------
def _landau_quad(mv, tv, dens, norm=32):
    a, b, c = (mpmath.mpf(sp.Rational(v).p) / sp.Rational(v).q for v in dens)
    Kv = mpmath.ellipk(mv)
    amp, kap = 2 / mpmath.sqrt(2 - mv), 2 * Kv / tv

    def g(Sv):
        sn_, cn_, dn_ = (mpmath.ellipfun(f, kap * Sv, m=mv) for f in ("sn", "cn", "dn"))
        return a * (amp * kap * mv * sn_ * cn_) ** 2 + b * (amp * dn_) ** 2 - c * (amp * dn_) ** 4

    gamma = 2 * mpmath.quad(g, [0, tv / 4, tv / 2])
    return norm * tv * (gamma - tv * b**2 / (4 * c))


def test_wrinkle_energy_from_constant_envelope():
    wr = LD.wrinkle_energy(DENS)
    assert wr["H_W"] == sp.sqrt(2)
    assert sp.simplify(wr["G_W"] - M.L * LD.eps**4 / 4) == 0
    # the printed prefactor 1/2 of Eq. (energy4) gives half of the paper's G_W
    assert sp.simplify(LD.wrinkle_energy(PRINTED)["G_W"] - M.L * LD.eps**4 / 8) == 0


def test_landau_energy_closed_form_against_quadrature():
    closed = LD.landau_energy(DENS)
    with mpmath.workdps(30):
        for mv, tv in (("0.03", "8.9"), ("0.3", "10.0"), ("0.85", "15.0")):
            ref = _landau_quad(mpmath.mpf(mv), mpmath.mpf(tv), DENS)
            got = _mp(closed, m=mv, tau=tv)
            assert abs(got - ref) <= RTOL_30 * max(1, abs(ref)), (mv, tv, got, ref)


# Coefficients of Delta G = 32 L (G - G_W)/eps^2 in m (pi^2 = tau_F^2/8), from this derivation.
PINNED = {
    0: 0,
    1: 0,
    2: 8 * sp.pi**2 - tau**2,
    3: 8 * sp.pi**2 - tau**2,
    4: sp.Rational(3, 128) * (280 * sp.pi**2 - 33 * tau**2),
    5: (328 * sp.pi**2 - 35 * tau**2) / 64,
    6: (16316 * sp.pi**2 - 1533 * tau**2) / 4096,
}


def test_landau_coefficients_pinned():
    co = LD.landau_series(6, DENS)
    for j, want in PINNED.items():
        assert sp.simplify(co[j] - want) == 0, (j, co[j], want)


def test_landau_scales_with_the_density_prefactor():
    # (the comparison with the printed Eq. (Landau) is the audit's job: verify.claims.sec_transition)
    co = LD.landau_series(4, DENS)
    # with Eq. (energy4) as printed, everything is halved
    half = LD.landau_series(4, PRINTED)
    assert all(sp.simplify(half[j] - co[j] / 2) == 0 for j in range(5))


def test_landau_general_density():
    # linear in (a, b, c); the m^0 term vanishes iff b = 4c, the m^2 term at tau^2 = 2 pi^2 a/b
    a, b, c = sp.symbols("a b c", positive=True)
    co = LD.landau_series(3, LD.density_symbols())
    assert sp.simplify(co[0] + 8 * tau**2 * (b - 4 * c) ** 2 / c) == 0
    assert co[1] == 0
    assert sp.simplify(co[2] - 4 * (2 * sp.pi**2 * a - b * tau**2)) == 0
    assert sp.simplify(co[3] - co[2]) == 0


def test_landau_series_error_falls_at_first_omitted_order():
    co = LD.landau_series(7, DENS)
    tv = mpmath.mpf("9.7")
    with mpmath.workdps(30):
        c7 = _mp(co[7], tau="9.7")
        ratios = []
        for mv in ("0.02", "0.01", "0.005"):
            mm = mpmath.mpf(mv)
            s6 = sum(_mp(co[j], tau="9.7") * mm**j for j in range(7))
            ratios.append((_landau_quad(mm, tv, DENS) - s6) / mm**7)
    # (Delta G - series to m^6)/m^7 = c7 + c8 m + ...: the gap to c7 halves with m
    gaps = [abs(r - c7) for r in ratios]
    assert all(0.4 < g2 / g1 < 0.6 for g1, g2 in zip(gaps, gaps[1:])), (ratios, c7)


def test_landau_stationary_on_bcm_exact_and_numeric():
    closed = LD.landau_energy(DENS)
    assert sp.simplify(sp.diff(closed, m).subs(tau, LD.bcm_tau())) == 0
    with mpmath.workdps(30):
        mv = mpmath.mpf("0.3")
        tv = 4 * mpmath.sqrt(2 - mv) * mpmath.ellipk(mv)
        d = mpmath.diff(lambda z: _landau_quad(z, tv, DENS), mv)
        assert abs(d) < 1e-20


# --- Eq. (bcm), the threshold and the order parameter ---------------------------------------
def test_tau_F_and_monotonicity_certificate():
    assert sp.simplify(LD.tau_critical() - 2 * sp.sqrt(2) * sp.pi) == 0
    mono = LD.bcm_monotonicity()
    assert mono["D_at_0"] == 0
    assert sp.simplify(mono["D_prime"] - sp.Rational(3, 2) * (K(m) - E(m))) == 0
    # by hand: D = 3 pi m^2/16 + O(m^3)
    assert sp.simplify(mono["D_series"].coeff(m, 2) - 3 * sp.pi / 16) == 0
    with mpmath.workdps(30):
        f = [4 * mpmath.sqrt(2 - mpmath.mpf(j) / 500) * mpmath.ellipk(mpmath.mpf(j) / 500) for j in range(500)]
        assert all(b > a for a, b in zip(f, f[1:]))


def _bcm_root(tv):
    f = lambda mm: 4 * mpmath.sqrt(2 - mm) * mpmath.ellipk(mm) - tv  # noqa: E731
    return mpmath.findroot(f, (mpmath.mpf(0), mpmath.mpf("0.999")), solver="illinois")


def test_m_of_tau_series_pinned_and_against_bcm_root():
    r = sp.Symbol("r", positive=True)
    ser = LD.m_of_tau_series(3)
    # by hand from tau/tau_F = 1 + 3 m^2/64 + ...: mu_1 = 8/sqrt(3)
    want = 8 * sp.sqrt(3) / 3 * r - sp.Rational(32, 3) * r**2 + 31 * sp.sqrt(3) / 3 * r**3
    assert sp.simplify(ser - want) == 0
    errs = []
    with mpmath.workdps(30):
        tF = 2 * mpmath.sqrt(2) * mpmath.pi
        for xv in ("1e-4", "1e-6"):
            xx = mpmath.mpf(xv)
            got = _bcm_root(tF * (1 + xx))
            rv = mpmath.sqrt(xx)
            approx = mpmath.mpf(str(sp.N(ser.subs(r, sp.Float(str(rv), 35)), 35)))
            errs.append(abs(got - approx) / rv**4)
    # the error is O(r^4): its ratio to r^4 stays bounded (and changes little between the two points)
    assert errs[1] < 2 * errs[0] + 1


def test_landau_minimiser_reproduces_bcm():
    r = sp.Symbol("r", positive=True)
    lead = LD.landau_minimiser_series(DENS, 4, 2)
    assert sp.simplify(lead.coeff(r, 1) - 8 / sp.sqrt(3)) == 0
    # the m^4 truncation misses the r^2 coefficient (it needs the m^5 term) ...
    assert sp.simplify(lead.coeff(r, 2) - 16) == 0
    # ... the m^6 truncation reproduces Eq. (bcm) through r^3
    assert sp.simplify(LD.landau_minimiser_series(DENS, 6, 3) - LD.m_of_tau_series(3)) == 0


def test_critical_values_and_slopes():
    L = M.L
    cv = LD.critical_values()
    assert sp.simplify(cv["P_F"] - (2 - 8 * sp.pi**2 / L**2)) == 0
    assert sp.simplify(cv["Delta_F"] - 4 * sp.pi**2 / L) == 0
    assert sp.simplify(cv["P_fold_m0"] - cv["P_F"]) == 0
    assert sp.simplify(cv["Delta_fold_m0"] - cv["Delta_F"]) == 0
    sl = LD.transition_slopes(DENS)
    assert sp.simplify(sl["slope_wrinkle"] + 2 / L) == 0
    assert sp.simplify(sl["slope_fold"] + 6 / L) == 0
    # the fold branch against mpmath at m = 0.01, L = 21 pi: Delta = 16 K E/L
    fb = LD.fold_branch()
    with mpmath.workdps(30):
        Lv = 21 * mpmath.pi
        mv = mpmath.mpf("0.01")
        ref = 16 * mpmath.ellipk(mv) * mpmath.ellipe(mv) / Lv
        got = mpmath.mpf(str(sp.N(fb["Delta"].subs({m: sp.Float("0.01", 40), L: 21 * sp.pi}), 35)))
        assert abs(got - ref) <= RTOL_30 * ref


def test_envelope_density_has_the_expected_form():
    # DENS = (1, 1/4, 1/16): the engine's g_4, checked against quadrature in tests/test_multiscale.py
    assert LD.envelope_density() == DENS


# --- the claims (run when verify/claims/__init__.py imports sec_transition) ------------------
def _registered(cid):
    from verify.claims import REGISTRY

    c = REGISTRY[cid]
    if c.check is None:
        pytest.fail(f"{cid} has no check: verify.claims.sec_transition must be imported by verify.claims")
    return c


@pytest.mark.parametrize(
    "cid, verdict",
    [
        ("control-parameter", "holds"),
        ("text:bcm-no-solution", "holds"),
        ("H1star", "holds"),
        ("Landau", "holds"),
        ("mtau", "holds-at-leading-order"),
        ("Pcc", "holds"),
        ("Deltacc", "holds"),
        ("text:DeltaF-39.5", "holds"),
        # corrected by the odd-envelope instability at Delta_F/4 (verify.claims.sec_stability)
        ("text:second-order-transition", "holds-with-correction"),
    ],
)
def test_claim_verdicts(cid, verdict):
    from verify.claims.context import Context

    c = _registered(cid)
    assert c.check(Context()).verdict == verdict


def test_mutated_landau_and_mtau_are_detected(monkeypatch):
    _registered("Landau")
    from verify.claims import REGISTRY
    from verify.claims import sec_transition as T
    from verify.claims.context import Context

    tF = 2 ** sp.Rational(3, 2) * sp.pi
    monkeypatch.setattr(T, "paper_landau", lambda: (tF**2 - tau**2) * (m**2 + m**3) + sp.Rational(3, 128) * (35 * tF**2 - 34 * tau**2) * m**4)
    assert REGISTRY["Landau"].check(Context()).verdict == "wrong"
    monkeypatch.setattr(T, "paper_mtau", lambda: 9 * sp.sqrt((tau - tF) / (3 * tF)))
    assert REGISTRY["mtau"].check(Context()).verdict == "wrong"
    monkeypatch.setattr(T, "paper_Deltacc", lambda: (tF**2 / (2 * M.L), 5 * sp.pi**2 / M.L))
    assert REGISTRY["Deltacc"].check(Context()).verdict == "wrong"
