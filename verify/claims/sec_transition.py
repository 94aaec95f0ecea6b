"""Claims of Sec. V (the wrinkle-to-fold transition) and Sec. V A (the Landau expansion).

The paper's printed statements are transcribed in the ``paper_*`` builders;
the checks compare them with :mod:`asymptotics.landau`, exactly (coefficient
by coefficient, or ``simplify`` of the difference), and with numbers from
routes that share nothing with the closed forms:

* :func:`landau_quadrature` - Delta G by mpmath quadrature of the order-eps^4
  density over the envelope Eq. (H1star), with mpmath's own ``ellipfun`` and
  ``ellipk`` (at 30 digits);
* :func:`bcm_root` - the root m of Eq. (bcm) by ``mpmath.findroot``;
* numerical differentiation (``mpmath.diff``) for the amplitude equation.

The order-eps^4 density is the engine's
(:func:`asymptotics.multiscale.envelope_density`); if the engine cannot
derive it, the checks fail with its error (no printed coefficients stand in).
"""

from __future__ import annotations

from functools import lru_cache

import mpmath
import sympy as sp

from asymptotics import landau as LD
from asymptotics import model as M
from asymptotics import periodic as PB
from asymptotics.jacobi import E, K, dn, jacobi_reduce
from asymptotics.landau import Density, S, m, tau

from .base import Outcome, agrees_with_printed, claim, perturb, printed, scale

SEC_T = "sec_transition"
SEC_L = "sec_landau"
L = M.L
_r = sp.Symbol("r", positive=True)  # x^(1/2), the symbol of asymptotics.landau's series

#: Eq. (energy4) as printed: G_1 = 1/2 int (H'^2 - H^4/16 + H^2/4) ds.
PRINTED_DENSITY = Density(sp.Rational(1, 2), sp.Rational(1, 8), sp.Rational(1, 32))


# --- transcriptions of the paper's printed statements -------------------------
def paper_tau_F():
    """Eq. (control-parameter): tau_F = eps_F L = 2^(3/2) pi."""
    return 2 ** sp.Rational(3, 2) * sp.pi


def paper_H1star():
    """Eq. (H1star): H_1^* = 2/sqrt(2 - m) dn(2 K(m) S/tau, m)."""
    return 2 / sp.sqrt(2 - m) * dn(2 * K(m) * S / tau, m)


def paper_landau():
    """Eq. (Landau): (tau_F^2 - tau^2)(m^2 + m^3) + (3/128)(35 tau_F^2 - 33 tau^2) m^4."""
    tF = paper_tau_F()
    return (tF**2 - tau**2) * (m**2 + m**3) + sp.Rational(3, 128) * (35 * tF**2 - 33 * tau**2) * m**4


def paper_landau_norm():
    """The normalisation printed under Eq. (Landau): Delta G = 32 L (G - G_W)/eps^2."""
    return 32


def paper_G_W():
    """G_W = L eps^4/4 (text under Eq. Landau)."""
    return L * LD.eps**4 / 4


def paper_mtau():
    """Eq. (mtau): m ~ 8 [(tau - tau_F)/(3 tau_F)]^(1/2)."""
    tF = paper_tau_F()
    return 8 * sp.sqrt((tau - tF) / (3 * tF))


def paper_Pcc():
    """Eq. (Pcc): P_F = P_W - tau_F^2/L^2 = 2 - 8 pi^2/L^2 (both printed forms)."""
    return (2 - paper_tau_F() ** 2 / L**2, 2 - 8 * sp.pi**2 / L**2)


def paper_Deltacc():
    """Eq. (Deltacc): Delta_F = tau_F^2/(2L) = 4 pi^2/L (both printed forms)."""
    return (paper_tau_F() ** 2 / (2 * L), 4 * sp.pi**2 / L)


def paper_DeltaF_decimal():
    """Text under Eq. (Deltacc): Delta_F ~ 39.5/L, correcting an earlier 48/L."""
    return (printed("39.5"), 48)


def paper_slopes():
    """Sec. V B: dP/dDelta = -2/L below and -6/L above Delta_F."""
    return (-2 / L, -6 / L)


def paper_landau_claim():
    """Eq. (Landau) with its normalisation and G_W, as printed under it."""
    return {"Delta_G": paper_landau(), "norm": paper_landau_norm(), "G_W": paper_G_W()}


def paper_bcm_no_solution():
    """Text of Sec. V: Eq. (bcm) has no root m below eps L = 2^(3/2) pi, m = 0 at it, one root m > 0 above."""
    return {"threshold": 2 ** sp.Rational(3, 2) * sp.pi, "roots_below": 0, "roots_above": 1}


def paper_second_order():
    """Sec. V: P continuous, slopes -2/L and -6/L, and the wrinkles are the stable state up to Delta_F (ratio 1)."""
    return {"slopes": paper_slopes(), "P_continuous": True, "wrinkles_stable_up_to/Delta_F": sp.Integer(1)}


def corrected_second_order():
    """The same, with the wrinkles stable only up to Delta_F/4 once envelopes of both parities are allowed."""
    return {"slopes": paper_slopes(), "P_continuous": True, "wrinkles_stable_up_to/Delta_F": sp.Rational(1, 4)}


# --- the density and the numeric references ------------------------------------
def density():
    """(Density, source) for the Landau checks: the engine's (an engine failure fails the check)."""
    d = LD.envelope_density()
    return d, d.source


def landau_quadrature(mv, tv, dens: Density, norm=32, dps=30):
    """Delta G = norm tau (G/eps^3 - G_W/eps^3) by quadrature of the density over Eq. (H1star).

    Uses mpmath's ``ellipfun`` and ``ellipk`` and d dn/du = -m sn cn
    (DLMF 22.13.3); the wrinkle energy from the constant envelope
    H^2 = b/(2c).
    """
    a, b, c = (mpmath.mpf(sp.Rational(v).p) / sp.Rational(v).q for v in dens)
    with mpmath.workdps(dps + 10):
        mv, tv = mpmath.mpf(mv), mpmath.mpf(tv)
        Kv = mpmath.ellipk(mv)
        amp = 2 / mpmath.sqrt(2 - mv)
        kap = 2 * Kv / tv

        def g(Sv):
            sn_, cn_, dn_ = (mpmath.ellipfun(f, kap * Sv, m=mv) for f in ("sn", "cn", "dn"))
            H = amp * dn_
            dH = -amp * kap * mv * sn_ * cn_
            return a * dH**2 + b * H**2 - c * H**4

        gamma = 2 * mpmath.quad(g, [0, tv / 4, tv / 2])  # the integrand is even in S
        gamma_W = tv * b**2 / (4 * c)
        out = norm * tv * (gamma - gamma_W)
    return +out


def bcm_root(tv, dps=30):
    """The root m in (0, 1) of Eq. (bcm) 4 sqrt(2 - m) K(m) = tau, for tau > tau_F (mpmath.findroot).

    Bracketed on (0, 1 - 10^-20): f(0) = tau_F - tau < 0 and f grows like
    -2 log(1 - m) at m -> 1, so the bracket holds for tau up to about 100.
    """
    with mpmath.workdps(dps + 10):
        tv = mpmath.mpf(tv)
        f = lambda mm: 4 * mpmath.sqrt(2 - mm) * mpmath.ellipk(mm) - tv  # noqa: E731
        root = mpmath.findroot(f, (mpmath.mpf(0), 1 - mpmath.mpf(10) ** -20), solver="illinois")
    return +root


def _in_tau_F(expr):
    """Write alpha pi^2 + beta tau^2 as 'alpha/8 tau_F^2 + beta tau^2' (tau_F^2 = 8 pi^2)."""
    ex = sp.expand(expr)
    al, be = ex.coeff(sp.pi, 2) / 8, ex.coeff(tau, 2)
    if sp.simplify(ex - al * 8 * sp.pi**2 - be * tau**2) != 0:
        return sp.sstr(expr)
    return f"({sp.sstr(al)}) tau_F^2 + ({sp.sstr(be)}) tau^2"


def _num(expr, subs, dps=30):
    return mpmath.mpf(str(sp.N(sp.sympify(expr).subs(subs), dps)))


@lru_cache(maxsize=None)
def _series(order, dens, norm):
    return LD.landau_series(order, dens, norm)


# --- Eq. (control-parameter) and the threshold ----------------------------------
@claim("control-parameter", SEC_T, "tau = eps L, tau_F = eps_F L = 2^(3/2) pi", paper=paper_tau_F, mutation=perturb())
def _control_parameter(ctx, paper):
    tF = LD.tau_critical()
    exact = sp.simplify(tF - paper) == 0
    with mpmath.workdps(30):
        num = 4 * mpmath.sqrt(2) * mpmath.ellipk(0)  # Eq. (bcm) at m = 0 with mpmath's K
        printed_v = mpmath.mpf(str(sp.N(paper, 40)))
        rel = float(abs(num - printed_v) / printed_v)
    ok = exact and rel < 1e-28
    ev = {
        "derived_tau_F": sp.sstr(tF),
        "route": "Eq. (bcm) kappa tau = 2 K(m) solved for tau, tau(m) = 4 sqrt(2 - m) K(m), at m = 0",
        "tau_F_30_digits": mpmath.nstr(num, 30),
        "rel_diff_numeric": rel,
        "S_interval": "s in [-L/2, L/2] -> S = eps s in [-tau/2, tau/2]: tau = eps L is the slow length of the sheet",
    }
    return Outcome("holds" if ok else "wrong", f"tau = eps L; tau_F = tau(m = 0) = {sp.sstr(tF)}", ev,
                   corrected=None if ok else f"tau_F = {sp.sstr(tF)}")


@claim("text:bcm-no-solution", SEC_T,
       "below eps L = 2^(3/2) pi Eq. (bcm) has no solution for m; at it m = 0 is the unique solution; above, a unique m > 0",
       kind="text", paper=paper_bcm_no_solution, mutation=perturb(at="threshold"))
def _bcm_no_solution(ctx, paper):
    mono = LD.bcm_monotonicity()
    ratio = mono["f_prime_over_D"]
    Dp_ok = sp.simplify(mono["D_prime"] - sp.Rational(3, 2) * (K(m) - E(m))) == 0
    D0_ok = mono["D_at_0"] == 0
    # the factor f'/D = 2/(m sqrt(2 - m) (1 - m)) is positive on (0, 1)
    factor_ok = sp.simplify(ratio - 2 / (m * sp.sqrt(2 - m) * (1 - m))) == 0
    # numbers: f on a fine grid, strictly increasing; K > E; the threshold
    with mpmath.workdps(30):
        grid = [mpmath.mpf(j) / 2000 for j in range(0, 2000)]
        f = [4 * mpmath.sqrt(2 - mm) * mpmath.ellipk(mm) for mm in grid]
        incr = all(b > a for a, b in zip(f, f[1:]))
        Dmin = min((2 - mm) * mpmath.ellipe(mm) - 2 * (1 - mm) * mpmath.ellipk(mm) for mm in grid[1:])
        tF = 2 * mpmath.sqrt(2) * mpmath.pi
        f_minus = [4 * mpmath.sqrt(2 - mm) * mpmath.ellipk(mm) for mm in (mpmath.mpf("-0.1"), mpmath.mpf("-0.01"))]
        below = all(v > tF for v in f_minus)
        roots = {str(t): mpmath.nstr(bcm_root(tF * (1 + mpmath.mpf(t))), 12) for t in ("1e-6", "0.01", "0.5")}
    # f(0) = 4 sqrt(2) K(0) is the threshold; f increasing: no root below it, exactly one above
    thr_ok = sp.simplify(4 * sp.sqrt(2) * K(0) - paper["threshold"]) == 0
    mono_ok = Dp_ok and D0_ok and factor_ok and incr and Dmin > 0
    counts_ok = mono_ok and paper["roots_below"] == 0 and paper["roots_above"] == 1
    ok = thr_ok and counts_ok
    ev = {
        "threshold_f(0)_equals_printed": thr_ok,
        "proof": "f(m) = 4 sqrt(2-m) K(m); f'(m) = 2 D(m)/(m sqrt(2-m)(1-m)) with D = (2-m)E - 2(1-m)K; "
                 "D(0) = 0 and D'(m) = 3(K - E)/2 > 0 on (0,1), so D > 0 and f increases from f(0) = tau_F to "
                 "infinity (K -> infinity as m -> 1)",
        "D_prime_is_3(K-E)/2": Dp_ok,
        "D_at_0": sp.sstr(mono["D_at_0"]),
        "f_prime_over_D": sp.sstr(ratio),
        "D_series": sp.sstr(mono["D_series"]),
        "grid_2000_points_f_strictly_increasing": incr,
        "min_D_on_grid": float(Dmin),
        "roots_m_at_tau=tau_F(1+t)": roots,
        "m_negative": "f also exceeds tau_F for m < 0 (D' < 0 there, so D > 0 and f' < 0): no solution below tau_F "
                      "even off [0, 1]; above tau_F a second, non-physical root with m < 0 exists",
        "f(-0.1), f(-0.01) > tau_F": below,
    }
    return Outcome("holds" if ok else "wrong",
                   "tau(m) = 4 sqrt(2-m) K(m) strictly increasing on [0,1) from tau_F = 2^(3/2) pi to infinity", ev,
                   corrected=None if ok else "monotonicity fails; see evidence")


# --- Sec. V A ----------------------------------------------------------------------
@claim("H1star", SEC_L, "H_1^* = 2/sqrt(2-m) dn(2K(m) S/tau, m)", paper=paper_H1star, mutation=perturb())
def _H1star(ctx, paper):
    dens, src = density()
    # built from Eq. (amplitudesolution) with kappa in the argument replaced from Eq. (bcm)
    kap_sym = sp.Symbol("kappa", positive=True)
    kap_arg = sp.solve(sp.Eq(kap_sym * tau, 2 * K(m)), kap_sym)[0]
    built = 4 * LD.kappa() * dn(kap_arg * S, m)
    same = sp.simplify(built - paper) == 0
    H = paper
    dH = sp.diff(H, S)
    ends = [sp.simplify(dH.subs(S, e * tau / 2)) for e in (1, -1)]
    # Euler-Lagrange residual of the density a H'^2 + b H^2 - c H^4: 2a H'' - 2b H + 4c H^3
    a, b, c = dens
    res = 2 * a * sp.diff(H, S, 2) - 2 * b * H + 4 * c * H**3
    u = LD.u
    res_u = jacobi_reduce(sp.expand(res.subs(S, tau * u / (2 * K(m)))))
    res_bcm = sp.simplify(jacobi_reduce(sp.expand(res_u.subs(tau, LD.bcm_tau()))))
    solves_off_bcm = sp.simplify(res_u) == 0
    equals_amplitudesolution = sp.simplify(H.subs(tau, LD.bcm_tau()) - 4 * LD.kappa() * dn(LD.kappa() * S, m)) == 0
    # numbers: H*'(tau/2) and the residual by mpmath.diff at tau = tau(m) and at tau(m) * 1.1
    with mpmath.workdps(30):
        mv = mpmath.mpf("0.37")
        tb = 4 * mpmath.sqrt(2 - mv) * mpmath.ellipk(mv)
        av, bv, cv = (mpmath.mpf(sp.Rational(v).p) / sp.Rational(v).q for v in dens)

        def Hn(Sv, tv):
            return 2 / mpmath.sqrt(2 - mv) * mpmath.ellipfun("dn", 2 * mpmath.ellipk(mv) * Sv / tv, m=mv)

        def resid(Sv, tv):
            return 2 * av * mpmath.diff(lambda z: Hn(z, tv), Sv, 2) - 2 * bv * Hn(Sv, tv) + 4 * cv * Hn(Sv, tv) ** 3

        slope_end = abs(mpmath.diff(lambda z: Hn(z, tb), tb / 2))
        r_on = max(abs(resid(mpmath.mpf(sv), tb)) for sv in ("0.3", "1.7", "4.1"))
        r_off = max(abs(resid(mpmath.mpf(sv), tb * mpmath.mpf("1.1"))) for sv in ("0.3", "1.7", "4.1"))
    ok = same and all(e == 0 for e in ends) and res_bcm == 0 and not solves_off_bcm and equals_amplitudesolution
    ok = ok and slope_end < 1e-20 and r_on < 1e-20 and r_off > 1e-3
    ev = {
        "built_from": "4 kappa dn(kappa S, m) with kappa in the argument from Eq. (bcm), kappa = 2K/tau; amplitude kept",
        "equals_printed": same,
        "H'(+-tau/2)": [sp.sstr(e) for e in ends],
        "S_interval": "S in [-tau/2, tau/2] -> u = 2 K S/tau in [-K, K]: one period of dn, no node",
        "euler_lagrange_residual_at_tau(m)": sp.sstr(res_bcm),
        "solves_EL_for_tau_not_tau(m)": solves_off_bcm,
        "equals_amplitudesolution_at_tau(m)": equals_amplitudesolution,
        "numeric_30dps_m=0.37": {"|H'(tau/2)|": float(slope_end), "max|EL residual| at tau(m)": float(r_on),
                                 "max|EL residual| at 1.1 tau(m)": float(r_off)},
        "density": f"{dens.as_tuple()} from {src}",
    }
    return Outcome("holds" if ok else "wrong", sp.sstr(built), ev, corrected=None if ok else f"H1* = {sp.sstr(built)}")


def _coefficients_of(poly_expr, order):
    ex = sp.expand(poly_expr)
    return {j: sp.simplify(ex.coeff(m, j)) for j in range(order + 1)}


@claim("Landau", SEC_L,
       "Delta G ~ (tau_F^2 - tau^2)(m^2 + m^3) + (3/128)(35 tau_F^2 - 33 tau^2) m^4, Delta G = 32 L (G - G_W)/eps^2, G_W = L eps^4/4",
       paper=paper_landau_claim, mutation=perturb(at="Delta_G"))
def _landau(ctx, paper):
    dens, src = density()
    norm = paper["norm"]
    derived = _series(6, dens, norm)
    printed = _coefficients_of(paper["Delta_G"], 4)
    diffs = {j: sp.simplify(derived[j] - printed[j]) for j in range(5)}
    matches = all(v == 0 for v in diffs.values())
    ratios = {j: sp.simplify(derived[j] / printed[j]) for j in range(2, 5) if printed[j] != 0}
    const_ratio = len(set(ratios.values())) == 1 and all(r.free_symbols == set() for r in ratios.values())
    if not (matches or const_ratio):  # no numbers can rescue a different polynomial
        return Outcome("wrong", " + ".join(f"({sp.sstr(derived[j])}) m^{j}" for j in range(5)),
                       {"coefficient_differences_vs_printed": {j: sp.sstr(v) for j, v in diffs.items()},
                        "density": f"{dens.as_tuple()} from {src}"},
                       corrected=f"Delta G = {sp.sstr(sum(derived[j] * m**j for j in range(5)))} + O(m^5)")
    G_W = LD.wrinkle_energy(dens)["G_W"]
    GW_ok = sp.simplify(G_W - paper["G_W"]) == 0
    general = LD.landau_series(4, LD.density_symbols(), norm)
    printed_density = _series(4, PRINTED_DENSITY, norm)
    higher = {j: _in_tau_F(derived[j]) for j in (5, 6)}
    # numbers: quadrature against the closed form, and the truncation error at the first omitted order
    closed = LD.landau_energy(dens, norm)
    rows, worst = [], 0.0
    with mpmath.workdps(30):
        for mv, tv in (("0.05", "9.3"), ("0.2", "8.0"), ("0.6", "12.5")):
            q = landau_quadrature(mpmath.mpf(mv), mpmath.mpf(tv), dens, norm)
            cf = _num(closed, {m: sp.Float(mv, 40), tau: sp.Float(tv, 40)})
            worst = max(worst, float(abs(q - cf) / abs(q)))
            rows.append({"m": mv, "tau": tv, "quadrature": mpmath.nstr(q, 20), "closed_form": mpmath.nstr(cf, 20)})
        trunc = []
        tv = mpmath.mpf("9.3")
        for mv in ("0.02", "0.01", "0.005"):
            q = landau_quadrature(mpmath.mpf(mv), tv, dens, norm)
            s4 = sum(_num(derived[j], {tau: sp.Float("9.3", 40)}) * mpmath.mpf(mv) ** j for j in range(5))
            c5 = _num(derived[5], {tau: sp.Float("9.3", 40)})
            trunc.append({"m": mv, "(quad - series_m4)/m^5": mpmath.nstr((q - s4) / mpmath.mpf(mv) ** 5, 10),
                          "c5(tau)": mpmath.nstr(c5, 10)})
    # exact stationarity: d(Delta G)/dm vanishes on Eq. (bcm), for any tau(m)
    stat = sp.simplify(sp.diff(closed, m).subs(tau, LD.bcm_tau()))
    # the truncation error over m^5 tends to c5 linearly in m: halving m halves the gap
    gaps = [abs(mpmath.mpf(t["(quad - series_m4)/m^5"]) - mpmath.mpf(t["c5(tau)"])) for t in trunc]
    falls = all(0.4 < float(b / a) < 0.6 for a, b in zip(gaps, gaps[1:]))
    numeric_ok = worst < 1e-25 and falls
    ev = {
        "density": f"a H'^2 + b H^2 - c H^4 (int ds), (a, b, c) = {dens.as_tuple()} from {src}",
        "derived_coefficients_m0..m6": {j: sp.sstr(v) for j, v in derived.items()},
        "coefficient_differences_vs_printed": {j: sp.sstr(v) for j, v in diffs.items()},
        "m3_term": "exactly (tau_F^2 - tau^2) m^3: it vanishes with the m^2 term at tau_F",
        "higher_orders_in_tau_F^2": higher,
        "general_density_m0..m4": {j: sp.sstr(v) for j, v in general.items()},
        "with_energy4_as_printed(1/2,1/8,1/32)": {j: sp.sstr(v) for j, v in printed_density.items()},
        "normalisation": "Delta G = 32 L (G - G_W)/eps^2 with G = eps^4 int ds (...) = eps^3 int dS (...): "
                         "an L-independent function of (m, tau); with the printed 1/2 of Eq. (energy4) the same "
                         "form needs 64 L (G - G_W)/eps^2 and G_W = L eps^4/8; read with int dS over [-tau/2, tau/2] "
                         "(G = eps^4 int dS (...)) it needs 32 L (G - G_W)/eps^3 and G_W would be L eps^5/4",
        "G_W_derived": sp.sstr(G_W),
        "G_W_matches_printed": GW_ok,
        "tau_F_from_m2_coefficient": sp.sstr(sp.solve(derived[2], tau)),
        "stationarity_on_bcm": f"d(Delta G)/dm at tau = 4 sqrt(2-m) K(m): {sp.sstr(stat)}",
        "quadrature_vs_closed_form_30dps": rows,
        "max_rel_diff": worst,
        "truncation_error_at_m^5": trunc,
        "truncation_gap_halves_with_m": falls,
    }
    if matches and GW_ok and numeric_ok and stat == 0:
        return Outcome("holds", "Delta G = " + " + ".join(f"({sp.sstr(derived[j])}) m^{j}" for j in range(2, 7)) + " + O(m^7)", ev)
    if const_ratio and numeric_ok:
        fac = list(ratios.values())[0]
        return Outcome("holds-with-correction", f"Delta G = {fac} x printed", ev,
                       corrected=f"Delta G = {sp.sstr(fac)} [(tau_F^2 - tau^2)(m^2 + m^3) + (3/128)(35 tau_F^2 - 33 tau^2) m^4] "
                                 f"with Delta G = 32 L (G - G_W)/eps^2 and G_W = {sp.sstr(G_W)}")
    return Outcome("wrong", " + ".join(f"({sp.sstr(derived[j])}) m^{j}" for j in range(5)), ev,
                   corrected=f"Delta G = {sp.sstr(sum(derived[j] * m**j for j in range(5)))} + O(m^5)")


@claim("mtau", SEC_L, "m ~ 8 [(tau - tau_F)/(3 tau_F)]^(1/2)", paper=paper_mtau, mutation=perturb())
def _mtau(ctx, paper):
    dens, src = density()
    tF = LD.tau_critical()
    from_bcm = LD.m_of_tau_series(3)
    from_landau4 = LD.landau_minimiser_series(dens, 4, 2)
    from_landau6 = LD.landau_minimiser_series(dens, 6, 3)
    printed = sp.expand(sp.simplify(paper.subs(tau, tF * (1 + _r**2))))
    pr_of_x = sp.lambdify(_r, sp.simplify(printed), "mpmath")
    lead = from_bcm.coeff(_r, 1)
    lead_ok = sp.simplify(lead - printed.coeff(_r, 1)) == 0 and sp.simplify(from_landau4.coeff(_r, 1) - lead) == 0
    nxt_bcm = from_bcm.coeff(_r, 2)
    nxt_l4 = from_landau4.coeff(_r, 2)
    agree6 = sp.simplify(from_landau6 - from_bcm) == 0
    rows = []
    with mpmath.workdps(30):
        tFn = 2 * mpmath.sqrt(2) * mpmath.pi
        for xv in ("1e-2", "1e-4", "1e-6", "1e-8"):
            xx = mpmath.mpf(xv)
            root = bcm_root(tFn * (1 + xx))
            pr = pr_of_x(mpmath.sqrt(xx))
            rows.append({"x": xv, "m_bcm": mpmath.nstr(root, 15), "printed": mpmath.nstr(pr, 15),
                         "(m - printed)/(printed sqrt(x))": mpmath.nstr((root - pr) / (pr * mpmath.sqrt(xx)), 8)})
    # the relative error of the printed form / sqrt(x) tends to mu_2/mu_1 (a constant): leading order only
    want = float(sp.N(nxt_bcm / lead, 20))
    conv = abs(float(rows[-1]["(m - printed)/(printed sqrt(x))"]) - want) < 1e-3
    ev = {
        "x": "(tau - tau_F)/tau_F, r = x^(1/2)",
        "from_Eq_bcm_inverted": sp.sstr(from_bcm) + " + O(r^4)",
        "from_Landau_truncated_at_m^4": sp.sstr(from_landau4) + " + O(r^3)",
        "from_Landau_truncated_at_m^6": sp.sstr(from_landau6) + " + O(r^4)",
        "m^6_truncation_equals_bcm_to_r^3": agree6,
        "note": "the leading coefficient 8/sqrt(3) needs only a2 ~ -2 tau_F (tau - tau_F) and a4(tau_F) = 3 tau_F^2/64 "
                "(m^2 = -a2/(2 a4)); the m^3 term (prefactor a3 = a2, zero at tau_F) first shifts m at the next order, "
                "r^2, where the m^5 term enters too: Eq. (Landau) as truncated at m^4 gives "
                f"{sp.sstr(nxt_l4)} r^2 (all from the m^3 term), the exact value is {sp.sstr(nxt_bcm)} r^2; "
                "the printed '/3 tau_F' is read as /(3 tau_F)",
        "numeric_bcm_roots_30dps": rows,
        "limit_of_rel_error_over_r": want,
        "density": f"{dens.as_tuple()} from {src}",
    }
    ok = lead_ok and conv and agree6
    return Outcome("holds-at-leading-order" if ok else "wrong",
                   f"m = {sp.sstr(from_bcm)} + O(r^4), r = ((tau - tau_F)/tau_F)^(1/2)", ev,
                   corrected=None if ok else f"m = {sp.sstr(from_bcm)}")


@claim("Pcc", SEC_L, "P_F = P_W - tau_F^2/L^2 = 2 - 8 pi^2/L^2", paper=paper_Pcc, mutation=perturb(at=1))
def _pcc(ctx, paper):
    cv = LD.critical_values()
    forms = paper
    exact = all(sp.simplify(cv["P_F"] - f) == 0 for f in forms) and sp.simplify(cv["P_fold_m0"] - cv["P_F"]) == 0
    with mpmath.workdps(30):
        Lv = 21 * mpmath.pi  # L/lambda = 10.5 (Fig. 4)
        fold = 2 - 16 * 2 * mpmath.ellipk(0) ** 2 / Lv**2  # Eq. (pressure-fold) at m = 0, mpmath's K
        printed = sp.lambdify(L, forms[1], "mpmath")(Lv)
        rel = float(abs(fold - printed) / printed)
    ok = exact and rel < 1e-28
    ev = {"route_paper": "tau_F in Eq. (def-eps): P_F = 2 - (tau_F/L)^2",
          "route_fold_branch": f"P(m = 0) = {sp.sstr(cv['P_fold_m0'])}",
          "numeric_L=21pi": {"fold_m0": mpmath.nstr(fold, 25), "printed": mpmath.nstr(printed, 25), "rel_diff": rel}}
    return Outcome("holds" if ok else "wrong", f"P_F = {sp.sstr(cv['P_F'])}", ev, corrected=None if ok else f"P_F = {cv['P_F']}")


@claim("Deltacc", SEC_L, "Delta_F = tau_F^2/(2L) = 4 pi^2/L", paper=paper_Deltacc, mutation=perturb(at=1))
def _deltacc(ctx, paper):
    cv = LD.critical_values()
    forms = paper
    exact = all(sp.simplify(cv["Delta_F"] - f) == 0 for f in forms) and sp.simplify(cv["Delta_fold_m0"] - cv["Delta_F"]) == 0
    with mpmath.workdps(30):
        Lv = 21 * mpmath.pi
        fold = 16 * mpmath.ellipk(0) * mpmath.ellipe(0) / Lv  # Eq. (Deltafold) at m = 0
        printed = sp.lambdify(L, forms[1], "mpmath")(Lv)
        rel = float(abs(fold - printed) / printed)
    ok = exact and rel < 1e-28
    ev = {"route_paper": "P_F in Eq. (pressure-wrinkle) P = 2(1 - Delta/L), solved for Delta",
          "route_fold_branch": f"Delta(m = 0) = 16 K E/L at m = 0 = {sp.sstr(cv['Delta_fold_m0'])}",
          "caveat": "Eq. (pressure-wrinkle) is the leading order of the exact periodic branch; on the exact branch "
                    "P = P_F corresponds to Delta(k_bar) = Delta_F/(1 - delta_Delta), see Appendix B",
          "numeric_L=21pi": {"fold_m0": mpmath.nstr(fold, 25), "printed": mpmath.nstr(printed, 25), "rel_diff": rel}}
    return Outcome("holds" if ok else "wrong", f"Delta_F = {sp.sstr(cv['Delta_F'])}", ev,
                   corrected=None if ok else f"Delta_F = {cv['Delta_F']}")


@claim("text:DeltaF-39.5", SEC_L, "Delta_F ~ 39.5/L corrects an earlier, higher estimate Delta_F = 48/L", kind="text",
       paper=paper_DeltaF_decimal, mutation=scale(1e-2, at=0))
def _deltaF_decimal(ctx, paper):
    cv = LD.critical_values()
    coeff = sp.simplify(cv["Delta_F"] * L)
    shown, older = paper
    with mpmath.workdps(30):
        val = mpmath.mpf(str(sp.N(coeff, 40)))
    rounds = agrees_with_printed(val, shown)  # 39.5 is given to 3 figures
    higher = older > val
    ok = rounds and higher
    ev = {"L_Delta_F": sp.sstr(coeff), "value_30_digits": mpmath.nstr(val, 30), "rounds_to_39.5": rounds,
          "older_estimate_48_is_higher": higher, "ratio_48/(4 pi^2)": mpmath.nstr(48 / val, 6),
          "older_estimate": "48/L is a statement about Ref. [arxiv10] (an ansatz that is not an energy minimiser); "
                            "not checkable here beyond the arithmetic"}
    return Outcome("holds" if ok else "wrong", f"Delta_F L = {sp.sstr(coeff)} = {mpmath.nstr(val, 8)}", ev,
                   corrected=None if ok else f"Delta_F = {mpmath.nstr(val, 6)}/L")


@claim("text:second-order-transition", SEC_T,
       "wrinkles give way to a fold through a continuous, second-order transition at Delta_F = lambda^2/L", kind="text",
       paper=paper_second_order, corrected=corrected_second_order,
       mutation=perturb(at="wrinkles_stable_up_to/Delta_F"))
def _second_order(ctx, paper):
    dens, src = density()
    sl = LD.transition_slopes(dens)
    below, above = paper["slopes"]
    cont = (sp.simplify(sl["P_wrinkle_at_DeltaF"] - sl["P_fold_at_m0"]) == 0) == paper["P_continuous"]
    slopes_ok = sp.simplify(sl["slope_wrinkle"] - below) == 0 and sp.simplify(sl["slope_fold"] - above) == 0
    jump = sp.simplify(sl["slope_fold"] - sl["slope_wrinkle"])
    # E(Delta) = int P dDelta: P continuous, dP/dDelta jumps -> second derivative of E jumps
    # the exact periodic branch's slope at Delta_F, from Sec. III's series P(delta)
    sd = PB.series_in_delta(3)["P"]
    dl = PB.delta_ratio
    slope_exact = sp.expand(sp.diff(sd, dl).subs(dl, 4 * sp.pi**2 / L**2) / L)
    # numbers: the two fold-branch slopes by finite differences of the closed forms at 30 digits (mpmath's K, E)
    with mpmath.workdps(30):
        Lv = 21 * mpmath.pi
        Pf = lambda mm: 2 - 16 * (2 - mm) * mpmath.ellipk(mm) ** 2 / Lv**2  # noqa: E731
        Df = lambda mm: 16 * mpmath.ellipk(mm) * mpmath.ellipe(mm) / Lv  # noqa: E731
        sl_num = {}
        for mv in ("1e-3", "1e-5"):
            mm = mpmath.mpf(mv)
            sl_num[mv] = mpmath.nstr((Pf(mm) - Pf(0)) / (Df(mm) - Df(0)) * Lv, 12)
        gap = Pf(mpmath.mpf("1e-2")) - (2 - 2 * Df(mpmath.mpf("1e-2")) / Lv)
    lower = gap < 0
    ok = cont and slopes_ok and lower
    ev = {
        "P_wrinkle(Delta)": sp.sstr(sl["P_wrinkle"]),
        "continuity_at_Delta_F": cont,
        "slope_below": sp.sstr(sl["slope_wrinkle"]),
        "slope_above (m -> 0+)": sp.sstr(sl["slope_fold"]),
        "jump": sp.sstr(jump),
        "fold_series": {"P": sp.sstr(sl["fold_P_series"]), "Delta": sp.sstr(sl["fold_Delta_series"])},
        "L*slope_fold_numeric_L=21pi": sl_num,
        "P_fold - P_wrinkle at m = 0.01 (L = 21 pi)": float(gap),
        "order": "P = dE/dDelta is continuous and its derivative jumps by -4/L: E'' is discontinuous, second order; "
                 "for Delta > Delta_F the fold has the lower P, hence E_fold - E_wrinkle = -2 (Delta - Delta_F)^2/L < 0",
        "exact_periodic_slope_at_Delta_F": sp.sstr(slope_exact) + " + O(L^-7) (Sec. III series, L = N pi)",
        "scope": "shown within the multiple-scale theory (leading order); confirming it for the full problem "
                 "(Eq. main-equation) needs the boundary-value solver of issue 4",
        "density": f"{dens.as_tuple()} from {src}",
    }
    derived = f"dP/dDelta = {sp.sstr(sl['slope_wrinkle'])} below, {sp.sstr(sl['slope_fold'])} above; P continuous"
    if not ok:
        return Outcome("wrong", derived, ev, corrected="see evidence")
    # The symmetric transition is second order; whether the wrinkles survive up to it is
    # decided by the odd envelope mode (verify.claims.sec_stability).
    from .sec_stability import envelope_thresholds

    taus, _ = envelope_thresholds()
    # Delta = tau^2/(2L) at leading order: the first instability over Delta_F is (tau_first/tau_F)^2
    stable_ratio = sp.simplify((min(taus[1], taus[2]) / taus[2]) ** 2)
    ev["wrinkles_stable_up_to/Delta_F"] = {"derived": sp.sstr(stable_ratio),
                                           "printed": sp.sstr(paper["wrinkles_stable_up_to/Delta_F"])}
    if sp.simplify(stable_ratio - paper["wrinkles_stable_up_to/Delta_F"]) != 0:
        ev["odd_mode"] = (f"the uniform envelope loses stability to an odd mode at tau = {taus[1]} < tau_F = {taus[2]}, "
                          "i.e. Delta = Delta_F/4: see text:wrinkles-stable-below-DeltaF")
        return Outcome("holds-with-correction", derived, ev,
                       corrected="Within the symmetric (even-envelope) sector the wrinkle-to-fold transition at "
                                 "Delta_F = lambda^2/L is continuous and second order (slopes -2/L and -6/L, at "
                                 "leading order); but the wrinkles reach it only if the symmetry is imposed: without "
                                 "it they lose stability first, at Delta_F/4, to a lopsided envelope")
    return Outcome("holds-at-leading-order", derived, ev)
