"""Claims of Appendix B (accuracy of Delta_F and P_F): Eqs. (def-delta)-(deltaDP-asymp) and Fig. 10.

The series come from :mod:`asymptotics.appendix_b` (the periodic branch of
Sec. III expanded in k^2 and reverted in exact rational arithmetic).  The
numbers come from a route that shares nothing with them: the defining
equations P(k_bar) = P_F and Delta(k_tilde) = Delta_F are solved with
``mpmath.findroot`` on the closed forms of Eqs. (delta-period-final),
(p-period-final) written with mpmath's ``ellipk``/``ellipe`` (parameter
m = k^2), at 40 digits, and each value is certified by a second solve at 50
digits (:func:`certified_deltas`).

``text:appB-rates`` (the convergence rates of Delta_F and P_F to the exact
transition point) is deliberately not registered here: it needs the exact
transition from the boundary-value problem and stays pending.
"""

from __future__ import annotations

from functools import lru_cache

import mpmath
import sympy as sp

from asymptotics import appendix_b as AB

from .base import Outcome, claim, perturb

SEC = "sec_acc_df_pf"
_y = AB.y
_w = AB.w

# Fig. 10 spans L/lambda = 2..100; these are commensurate lengths L = N pi (L/lambda = N/2).
LENGTHS = (2, 2.5, 3, 3.5, 4, 5, 6, 7, 8, 10, 12, 15, 20, 25, 30, 40, 50, 60, 70, 80, 100)


# --- transcriptions -------------------------------------------------------------
def paper_deltaDP_asymp():
    """Eq. (deltaDP-asymp): (leading term, order of the remainder) for delta_Delta and delta_P, in y = lambda/L."""
    return {"delta_Delta": (sp.Rational(3, 4) * _y**2, 4), "delta_P": (sp.Rational(3, 4) * _y**4, 6)}


_Dbar, _DF, _Pt, _PF = sp.symbols("Delta_bar Delta_F P_tilde P_F", positive=True)


def paper_def_deltaD():
    """Eq. (def-deltaD): delta_Delta = (Delta(k_bar) - Delta_F)/Delta(k_bar)."""
    return (_Dbar - _DF) / _Dbar


def paper_def_deltaP():
    """Eq. (def-deltaP): delta_P = (P(k_tilde) - P_F)/P(k_tilde)."""
    return (_Pt - _PF) / _Pt


def paper_def_delta():
    """Eqs. (def-delta): both definitions."""
    return {"delta_Delta": paper_def_deltaD(), "delta_P": paper_def_deltaP()}


def paper_fig10():
    """Fig. 10: the leading terms of Eq. (deltaDP-asymp) agree with the numbers for L/lambda >= 2."""
    return {"delta_Delta": sp.Rational(3, 4) * _y**2, "delta_P": sp.Rational(3, 4) * _y**4}


def paper_critical_values(Lv):
    """Eqs. (Pcc), (Deltacc) at length ``Lv`` (mpmath): P_F = 2 - 8 pi^2/L^2, Delta_F = 4 pi^2/L."""
    return 2 - 8 * mpmath.pi**2 / Lv**2, 4 * mpmath.pi**2 / Lv


# --- the numeric reference ----------------------------------------------------------
def periodic_P(mm):
    """Eq. (p-period-final) at parameter m = k^2 (mpmath, current precision)."""
    Kv = mpmath.ellipk(mm)
    return 4 / mpmath.pi**2 * Kv**2 + mpmath.pi**2 * (1 - 2 * mm) / (4 * Kv**2)


def periodic_Delta(mm, Lv):
    """Eq. (delta-period-final) at parameter m = k^2 (mpmath, current precision)."""
    return 2 * Lv * (1 - mpmath.ellipe(mm) / mpmath.ellipk(mm))


def _dP_dm(mm):
    # dK/dm = (E - (1 - m) K)/(2 m (1 - m)) (DLMF 19.4.1)
    Kv, Ev = mpmath.ellipk(mm), mpmath.ellipe(mm)
    dK = (Ev - (1 - mm) * Kv) / (2 * mm * (1 - mm))
    return 8 / mpmath.pi**2 * Kv * dK + mpmath.pi**2 * (-2 / (4 * Kv**2) - (1 - 2 * mm) * dK / (2 * Kv**3))


def m_min(dps=40):
    """The minimum of P(m) on (0, 1): the end of the branch on which P_F has its root k_bar."""
    with mpmath.workdps(dps + 10):
        # dP/dm changes sign between m = 0.3 (P = 1.527, falling) and 0.8 (P = 1.774, rising), mpmath
        r = mpmath.findroot(_dP_dm, (mpmath.mpf("0.3"), mpmath.mpf("0.8")), solver="illinois")
        out = (r, periodic_P(r))
    return tuple(+v for v in out)


def solve_deltas(L_over_lambda, dps=40):
    """k_bar^2, k_tilde^2, delta_Delta and delta_P at L = 2 pi L_over_lambda, from the defining equations.

    k_bar is the root of P = P_F on (0, m_min) (the branch through k = 0),
    k_tilde the root of Delta = Delta_F on (0, 1); both by bracketing
    (Illinois) so that the branch is certain.  Also the second root of
    P = P_F on (m_min, 1), which the definition has to exclude.
    """
    with mpmath.workdps(dps + 10):
        Lv = 2 * mpmath.pi * mpmath.mpf(L_over_lambda)
        PF, DF = paper_critical_values(Lv)
        mlo, Pmin = m_min(dps)
        if PF < Pmin:
            raise ValueError(f"P_F = {PF} below min P = {Pmin}: no k_bar at L/lambda = {L_over_lambda}")
        top = 1 - mpmath.mpf(10) ** -20
        mb = mpmath.findroot(lambda mm: periodic_P(mm) - PF, (mpmath.mpf(0), mlo), solver="illinois")
        mb2 = mpmath.findroot(lambda mm: periodic_P(mm) - PF, (mlo, top), solver="illinois")
        mt = mpmath.findroot(lambda mm: periodic_Delta(mm, Lv) - DF, (mpmath.mpf(0), top), solver="illinois")
        Db = periodic_Delta(mb, Lv)
        Pt = periodic_P(mt)
        out = {"m_bar": mb, "m_bar_second": mb2, "m_tilde": mt,
               "delta_Delta": (Db - DF) / Db, "delta_P": (Pt - PF) / Pt}
    return {key: +v for key, v in out.items()}


@lru_cache(maxsize=None)
def certified_deltas(L_over_lambda, dps=40):
    """:func:`solve_deltas` at ``dps`` and ``dps + 10``; raises unless they agree to ``dps - 5`` digits."""
    with mpmath.workdps(dps):
        a = solve_deltas(L_over_lambda, dps)
        b = solve_deltas(L_over_lambda, dps + 10)
        for key in a:
            rel = abs(a[key] - b[key]) / abs(b[key])
            if rel > mpmath.mpf(10) ** (5 - dps):
                raise ArithmeticError(f"{key} at L/lambda = {L_over_lambda} not certified: rel diff {rel}")
    return a



SERIES_ORDER = 12  # delta series through w^12 = (lambda/L)^24: exact, 0.5 s


# --- Eqs. (def-delta), (def-deltaD), (def-deltaP) --------------------------------------
def _deltaD_wellposed():
    with mpmath.workdps(30):
        mlo, Pmin = m_min(30)
        Lstar = mpmath.sqrt(2 / (2 - Pmin))  # P_F = 2 - 2 (lambda/L)^2 = P_min
        grid = [mlo * j / 2000 for j in range(1, 2001)]
        decreasing = all(_dP_dm(mm) < 0 for mm in grid[:-1])
        grid_up = [mlo + (1 - mlo) * j / 2000 for j in range(1, 2000)]
        increasing = all(_dP_dm(mm) > 0 for mm in grid_up)
    rows = {}
    for r in (2, 3, 10, 100):
        d = certified_deltas(r)
        rows[r] = {"k_bar": mpmath.nstr(mpmath.sqrt(d["m_bar"]), 12),
                   "second_root_k": mpmath.nstr(mpmath.sqrt(d["m_bar_second"]), 12)}
    return {
        "k_min": mpmath.nstr(mpmath.sqrt(mlo), 15), "P_min": mpmath.nstr(Pmin, 15),
        "L_star_over_lambda": mpmath.nstr(Lstar, 15), "k_min > 1/sqrt(2)": bool(mpmath.sqrt(mlo) > 1 / mpmath.sqrt(2)),
        "dP/dm < 0 on (0, m_min) (2000 points)": decreasing, "dP/dm > 0 on (m_min, 1) (2000 points)": increasing,
        "roots": rows, "_ok": decreasing and increasing and Lstar < 2,
    }


@lru_cache(maxsize=None)
def _on_branch_point():
    """A point put on the branch (k^2 = 0.09, L = 7 pi): (Delta_bar, Delta_F, P_tilde, P_F) at 40 digits."""
    with mpmath.workdps(40):
        mc = mpmath.mpf("0.09")
        Lv = 7 * mpmath.pi
        PF, DF = periodic_P(mc), periodic_Delta(mc, Lv)
        mlo, _ = m_min(40)
        mb = mpmath.findroot(lambda mm: periodic_P(mm) - PF, (mpmath.mpf(0), mlo), solver="illinois")
        mt = mpmath.findroot(lambda mm: periodic_Delta(mm, Lv) - DF, (mpmath.mpf(0), mpmath.mpf("0.99")), solver="illinois")
        return periodic_Delta(mb, Lv), DF, periodic_P(mt), PF


def _definition_values(expr, L_over_lambda):
    """The transcribed definition at the branch point (must vanish) and at L/lambda (from the certified roots)."""
    f = sp.lambdify((_Dbar, _DF, _Pt, _PF), expr, "mpmath")
    with mpmath.workdps(40):
        on = f(*_on_branch_point())
        d = certified_deltas(L_over_lambda)
        Lv = 2 * mpmath.pi * mpmath.mpf(L_over_lambda)
        PF, DF = paper_critical_values(Lv)
        at = f(periodic_Delta(d["m_bar"], Lv), DF, periodic_P(d["m_tilde"]), PF)
    return on, at


def _definition_consistent(expr, key):
    """The definition vanishes on the branch and, at L/lambda = 100, gives the leading term 3 w/4 or 3 w^2/4 of the series."""
    on, at = _definition_values(expr, 100)
    lead = sp.Poly(AB.delta_series_in_y(4)[key], _y)
    deg = min(mon[0] for mon in lead.monoms())
    asym = float(lead.coeff_monomial(_y**deg)) / 100.0**deg
    # at L/lambda = 100 the next term is (lambda/L)^2 smaller: 1e-3 relative leaves a margin of 10
    rel = abs(float(at) / asym - 1)
    return abs(on) < 1e-30 and rel < 1e-3, {"on_branch": float(on), "at_L/lambda=100": float(at),
                                             "leading_term_at_100": asym, "rel_diff": rel}


@claim("def-deltaD", SEC, "delta_Delta = (Delta(k_bar) - Delta_F)/Delta(k_bar) with P(k_bar) = P_F", kind="definition",
       paper=paper_def_deltaD, mutation=perturb())
def _def_deltaD(ctx, paper):
    ev = _deltaD_wellposed()
    ok = ev.pop("_ok")
    consistent, ev["transcribed_definition"] = _definition_consistent(paper, "delta_Delta")
    ok = ok and consistent
    ev["statement"] = ("P(k) decreases from P(0) = 2 to P_min at k_min, then increases to infinity; P_F = 2 - 2 (lambda/L)^2 "
                       "has a root iff L/lambda >= L*/lambda, exactly one on [0, k_min) (k_bar, the branch through k = 0, "
                       "and the only one with k < 1/sqrt(2)), and a second one on (k_min, 1) that the definition must exclude")
    ev["series_root"] = f"k_bar^2 = {sp.sstr(AB.delta_series(4)['x_bar'])} + O(w^5), w = (lambda/L)^2"
    return Outcome("holds" if ok else "wrong",
                   f"well-posed for L/lambda >= {ev['L_star_over_lambda']} with k_bar on [0, k_min = {ev['k_min']})", ev,
                   corrected=None if ok else "k_bar not unique on the decreasing branch")


def _deltaP_wellposed():
    ident = AB.delta_derivative_identity()
    with mpmath.workdps(30):
        grid = [mpmath.mpf(j) / 2000 for j in range(1, 2000)]
        D = [2 * (1 - mpmath.ellipe(mm) / mpmath.ellipk(mm)) for mm in grid]
        incr = all(b > a for a, b in zip(D, D[1:]))
    rows = {r: mpmath.nstr(mpmath.sqrt(certified_deltas(r)["m_tilde"]), 12) for r in (2, 3, 10, 100)}
    return {
        "dDelta/L/dm": sp.sstr(ident["derivative"]),
        "positive_form": sp.sstr(ident["positive_form"]),
        "identity_difference": sp.sstr(ident["difference"]),
        "Delta/L ranges over [0, 2) as k goes over [0, 1); Delta_F/L = (lambda/L)^2 <= 1/4 for L >= 2 lambda": True,
        "grid_2000_points_increasing": incr,
        "k_tilde": rows,
        "series_root": f"k_tilde^2 = {sp.sstr(AB.delta_series(4)['x_tilde'])} + O(w^5)",
        "_ok": ident["difference"] == 0 and incr,
    }


@claim("def-deltaP", SEC, "delta_P = (P(k_tilde) - P_F)/P(k_tilde) with Delta(k_tilde) = Delta_F", kind="definition",
       paper=paper_def_deltaP, mutation=perturb())
def _def_deltaP(ctx, paper):
    ev = _deltaP_wellposed()
    ok = ev.pop("_ok")
    consistent, ev["transcribed_definition"] = _definition_consistent(paper, "delta_P")
    ok = ok and consistent
    return Outcome("holds" if ok else "wrong", "k_tilde exists and is unique for L > lambda/sqrt(2) (Delta/L strictly increasing)",
                   ev, corrected=None if ok else "Delta(k) not monotone")


@claim("def-delta", SEC, "delta_Delta, delta_P from the periodic branch at P = P_F and Delta = Delta_F; both vanish for the exact values",
       kind="definition", paper=paper_def_delta, mutation=perturb(at="delta_P"))
def _def_delta(ctx, paper):
    evD = _deltaD_wellposed()
    evP = _deltaP_wellposed()
    okD, okP = evD.pop("_ok"), evP.pop("_ok")
    # if (Delta_F, P_F) were a point of the branch, uniqueness would force k_bar = k_tilde and both deltas to 0
    dD, _ = _definition_values(paper["delta_Delta"], 100)
    dP, _ = _definition_values(paper["delta_P"], 100)
    zero = abs(dD) < 1e-35 and abs(dP) < 1e-35
    okD = okD and _definition_consistent(paper["delta_Delta"], "delta_Delta")[0]
    okP = okP and _definition_consistent(paper["delta_P"], "delta_P")[0]
    ok = okD and okP and zero
    ev = {"def-deltaD": evD, "def-deltaP": evP,
          "on-branch_point_k^2=0.09_L=7pi": {"delta_Delta": float(dD), "delta_P": float(dP)},
          "reading": "delta_Delta, delta_P measure how far (Delta_F, P_F) lies from the exact periodic branch, along "
                     "Delta at fixed P and along P at fixed Delta; they vanish for any point of the branch"}
    return Outcome("holds" if ok else "wrong", "both deltas well-posed for L >= 2 lambda; zero iff (Delta_F, P_F) is on the branch",
                   ev, corrected=None if ok else "see evidence")


# --- Eq. (deltaDP-asymp) ---------------------------------------------------------------
def _truncation_table(key, series_y, rs=(10, 20, 50, 100), orders=(1, 2, 3, 4, 5)):
    """(numeric - series through y^(2n)) / y^(2n+2) against the next coefficient, for each n."""
    coeffs = sp.Poly(series_y, _y)
    out = {}
    for n in orders:
        part = sum(coeffs.coeff_monomial(_y ** (2 * j)) * _y ** (2 * j) for j in range(n + 1))
        nxt = coeffs.coeff_monomial(_y ** (2 * n + 2))
        row = {}
        for r in rs:
            num = certified_deltas(r)[key]
            with mpmath.workdps(40):
                yv = 1 / mpmath.mpf(r)
                tr = mpmath.mpf(str(sp.N(part.subs(_y, sp.Rational(1, r)), 50)))
                row[r] = (num - tr) / yv ** (2 * n + 2)
        out[n] = {"next_coefficient": float(nxt), "scaled_error_by_L/lambda": {r: float(v) for r, v in row.items()},
                  "_rel_dev_at_largest": float(abs(row[rs[-1]] / nxt - 1))}
    return out


@claim("deltaDP-asymp", SEC, "delta_Delta = 3 lambda^2/(4 L^2) + O(lambda^4/L^4); delta_P = 3 lambda^4/(4 L^4) + O(lambda^6/L^6)",
       paper=paper_deltaDP_asymp, mutation=perturb(at=("delta_Delta", 0)))
def _deltaDP_asymp(ctx, paper):
    ser = AB.delta_series_in_y(SERIES_ORDER)
    printed = paper
    ev = {"series_in_w=(lambda/L)^2": {k: sp.sstr(AB.delta_series(SERIES_ORDER)[k]) + f" + O(w^{SERIES_ORDER + 1})"
                                       for k in ("delta_Delta", "delta_P")}}
    ok = True
    for key in ("delta_Delta", "delta_P"):
        lead, rem = printed[key]
        s = sp.Poly(ser[key], _y)
        p_lead = sp.Poly(lead, _y)
        deg = p_lead.degree()
        lower_zero = all(s.coeff_monomial(_y**j) == 0 for j in range(deg))
        lead_ok = s.coeff_monomial(_y**deg) == p_lead.coeff_monomial(_y**deg)
        # the remainder is O(y^rem): every term between the leading one and y^rem vanishes
        gap_ok = all(s.coeff_monomial(_y**j) == 0 for j in range(deg + 1, rem))
        ok &= lower_zero and lead_ok and gap_ok and s.coeff_monomial(_y**rem) != 0
        tab = _truncation_table(key, ser[key])
        falls = all(row.pop("_rel_dev_at_largest") < 0.05 for row in tab.values())
        ok &= falls
        ev[key] = {"derived_leading": sp.sstr(s.coeff_monomial(_y**deg) * _y**deg),
                   "first_omitted": sp.sstr(s.coeff_monomial(_y**rem) * _y**rem),
                   "leading_matches": lead_ok, "no_terms_below_claimed_order": lower_zero and gap_ok,
                   "truncation_error/y^(2n+2)_vs_next_coefficient": tab, "error_falls_at_each_order": falls}
    ev["convergence"] = ("the delta_Delta series has radius w* = (2 - P_min)/2 = 0.3045 (L/lambda = 1.812), the square-root "
                         "branch point where k_bar meets the minimum of P(k): its coefficient ratio is 3.12 at order 29 "
                         "and tends to 1/w* = 3.28, so at L/lambda = 2 it converges slowly; the delta_P series has "
                         "|c_n|^(1/n) ~ 0.9 at n ~ 25 (radius near 1 in w)")
    with mpmath.workdps(30):
        ev["numeric_40dps"] = {r: {k: mpmath.nstr(certified_deltas(r)[k], 20) for k in ("delta_Delta", "delta_P")}
                               for r in (2, 3, 5, 10, 100)}
    d = AB.delta_series(3)
    return Outcome("holds" if ok else "wrong",
                   f"delta_Delta = {sp.sstr(d['delta_Delta'])} + O(w^4); delta_P = {sp.sstr(d['delta_P'])} + O(w^4); w = (lambda/L)^2",
                   ev, corrected=None if ok else f"delta_Delta = {sp.sstr(d['delta_Delta'])}, delta_P = {sp.sstr(d['delta_P'])}")


# --- Fig. 10 -------------------------------------------------------------------------------
def _plot_fig10(ctx, table, name="fig10_deltas.png"):
    plt = ctx.pyplot()
    if plt is None:
        return None
    import numpy as np

    rs = np.array(LENGTHS, dtype=float)
    dD = np.array([float(table[r]["delta_Delta"]) for r in LENGTHS])
    dP = np.array([float(table[r]["delta_P"]) for r in LENGTHS])
    fine = np.geomspace(2, 100, 200)
    ser = AB.delta_series(6)
    fD = sp.lambdify(_w, ser["delta_Delta"])  # plotting only: the numbers above come from findroot
    fP = sp.lambdify(_w, ser["delta_P"])
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.loglog(rs, dD, "o", mfc="none", label=r"$\delta_\Delta$ (findroot, 40 digits)")
    ax.loglog(rs, dP, "s", mfc="none", label=r"$\delta_P$ (findroot, 40 digits)")
    ax.loglog(fine, 0.75 / fine**2, "-", color="C0", label=r"$3\lambda^2/4L^2$")
    ax.loglog(fine, 0.75 / fine**4, "-", color="C1", label=r"$3\lambda^4/4L^4$")
    ax.loglog(fine, fD(1 / fine**2), ":", color="C0", label=r"series to $(\lambda/L)^{12}$")
    ax.loglog(fine, fP(1 / fine**2), ":", color="C1")
    ax.set_xlabel(r"$L/\lambda$")
    ax.set_ylabel(r"$\delta$")
    ax.set_title("Appendix B, Fig. 10")
    ax.legend(fontsize=8)
    return ctx.save_figure(fig, name)


@claim("fig10", SEC, "delta_Delta and delta_P against L/lambda (numerical, from Eqs. def-delta) agree well with Eq. (deltaDP-asymp) "
       "even when L/lambda is not so large", kind="caption", paper=paper_fig10, mutation=perturb(at="delta_P"))
def _fig10(ctx, paper):
    table = {r: certified_deltas(r) for r in LENGTHS}
    fD = sp.lambdify(_y, paper["delta_Delta"], "mpmath")
    fP = sp.lambdify(_y, paper["delta_P"], "mpmath")

    def ratios(r):
        yv = 1 / mpmath.mpf(r)
        return float(fD(yv) / table[r]["delta_Delta"]), float(fP(yv) / table[r]["delta_P"])

    rows = {}
    for r in (2, 3, 5, 10, 100):
        a, b = ratios(r)
        rows[r] = {"asymptotic/numeric delta_Delta": a, "asymptotic/numeric delta_P": b}
    worst_small = max(abs(1 - v) for r in (2, 3) for v in rows[r].values())
    worst_5 = max(abs(1 - v) for r in LENGTHS if r >= 5 for v in ratios(r))
    ev = {"ratios_asymptotic_over_numeric": rows,
          "max_|1 - ratio|_for_L/lambda_in_{2,3}": worst_small,
          "max_|1 - ratio|_for_L/lambda>=5": worst_5,
          "reading": (f"on the log-log axes of Fig. 10 (8 decades) the leading terms sit within a factor "
                      f"{1 / min(rows[2].values()):.2f} of the numbers at L/lambda = 2 and within {100 * worst_5:.1f}% from "
                      "L/lambda = 5 on; the offset falls like (lambda/L)^2 (next terms 41/64 w^2 and 53/64 w^3)")}
    plot = _plot_fig10(ctx, table)
    if plot:
        ev["plot"] = plot
    ok = worst_small < 0.5 and worst_5 < 0.05
    return Outcome("holds" if ok else "wrong",
                   f"asymptotic/numeric = {rows[2]['asymptotic/numeric delta_Delta']:.3f}, {rows[2]['asymptotic/numeric delta_P']:.3f} "
                   f"at L/lambda = 2; within {100 * worst_5:.1f}% for L/lambda >= 5", ev,
                   corrected=None if ok else "the asymptotics do not agree with the numbers at moderate L/lambda")
