"""The figures whose content is a statement: Figs. 1, 3, 7 and 11.

The images are not in the source (empty ``includegraphics``); each caption,
with the text that refers to the figure, is what is checked.

* Fig. 1 (schematic): wrinkles of wavelength lambda appear at Delta_W = 0,
  grow, and give way to a fold beyond Delta_F.  Checked on the exact
  periodic branch (Sec. III), the neutral curve of the multiple-scale engine,
  the fold branch (Sec. IV), and the stability of the uniform envelope
  (:func:`verify.claims.sec_stability.envelope_thresholds`).
* Fig. 3 (localized profiles, L/lambda = 10.5): Eq. (localized-profile)
  against the full hinged problem solved by Chebyshev collocation
  (:func:`verify.bvp.collocation.solve`) at the same Delta, started from the
  derived fold profile; the error must fall at the first omitted order, eps,
  between L/lambda = 10.5 and 20.5.
* Fig. 7 (A0, A1 against experiment and the infinite sheet): the theory
  curves only (the experimental points of Pocivavsek et al. 2008 are not
  available): the amplitudes of Eq. (localized-profile) against the full
  problem at L/lambda = 10.5; the full problem's A0 against the infinite
  sheet's Delta/2 as Delta/lambda grows; and the deviation of the theory's A1
  at L/lambda = 3.5 as Delta/L grows (natural continuation in Delta).
* Fig. 11 (schematics of Appendix C): the scalings it depicts, curvature
  ~ A/lambda^2 for wrinkles, A ~ Delta and curvature ~ 1/ell for the fold, on
  the exact periodic branch and the exact infinite-sheet fold.

Units: lambda = 2 pi (lengths in units of lambda/(2 pi)), L = N pi.
"""

from __future__ import annotations

import itertools
import math

import mpmath
import numpy as np
import sympy as sp

from asymptotics import fold as F
from asymptotics import periodic as PB
from asymptotics.jacobi import K, dn
from asymptotics.printing import lambdify

from .base import Outcome, claim, perturb, relation_holds, replace

LAM = 2 * sp.pi
_s, _m, _L = F.s, F.m, F.L
_A, _D, _lam, _ell = sp.symbols("A Delta lambda ell", positive=True)
_r = sp.Symbol("r", positive=True)  # L/lambda


# --------------------------------------------------------------------------- transcriptions
def paper_fig01():
    """Fig. 1: wrinkles of wavelength lambda from Delta_W (= 0 for an incompressible sheet, Sec. I), growing,
    then a fold beyond Delta_F; the wrinkle state holds the intermediate range, i.e. up to Delta_F."""
    return {"Delta_W": sp.Integer(0), "onset_wavelength/lambda": sp.Integer(1),
            "wrinkle_amplitude": ("dA/dDelta on the wrinkles", ">", 0),
            "fold_from/Delta_F": sp.Integer(1), "wrinkles_up_to/Delta_F": sp.Integer(1)}


def corrected_fig01():
    """Fig. 1 corrected: the uniform wrinkles are stable only up to Delta_F/4 (lopsided envelope beyond)."""
    out = paper_fig01()
    out["wrinkles_up_to/Delta_F"] = sp.Rational(1, 4)
    return out


def paper_fig03():
    """Fig. 3: the profiles of Eq. (localized-profile) at L/lambda = 10.5."""
    return {"L/lambda": 10.5, "profile": 8 * K(_m) / _L * dn(2 * K(_m) / _L * _s, _m) * sp.cos(_s)}


def paper_fig07():
    """Fig. 7 and Sec. VI: A0 = |h(0)|, A1 = |h(pi)| of Eq. (localized-profile); the infinite sheet's A0 = Delta/2
    becomes accurate at large Delta/lambda; the theory's A1 deviates at large Delta/L for L/lambda = 3.5."""
    return {"profile": paper_fig03()["profile"], "A0_at": sp.Integer(0), "A1_at": sp.pi,
            "infinite_sheet_A0": _D / 2,
            "infinite_sheet": ("|A0/A0_infinite - 1| at larger Delta/lambda", "<", "at smaller"),
            "small_sheet_A1": ("|A1 theory/A1 - 1| at larger Delta/L, L/lambda = 3.5", ">", "at smaller")}


def paper_fig11():
    """Fig. 11 with App. C: wrinkles have curvature ~ A/lambda^2; a fold has A ~ Delta, curvature ~ 1/ell,
    width ell ~ lambda^2/Delta."""
    return {"wrinkle_curvature": _A / _lam**2, "fold_amplitude": _D, "fold_curvature": 1 / _ell,
            "fold_width": _lam**2 / _D}


# --------------------------------------------------------------------------- the full problem
# Chebyshev points per unit pi of length: 14 resolve the profiles to ~1e-10 (measured: N = 300 and
# 400 at L = 21 pi agree to 1e-10 in h); 16 for the strongly localized folds at L/lambda = 3.5.
_PTS_PER_PI = {21: 14, 41: 14, 7: 16}
# Fold-branch parameters m for the profiles (weak, middle, strong localization).
_M_PROFILES = (0.3, 0.6, 0.9)
# Two more towards the infinite-sheet regime (Delta/lambda = 0.145, 0.231 at L/lambda = 10.5).
_M_LARGE = (0.99, 0.9999)
# L/lambda = 3.5: Delta/lambda from the fold at m = 0.9 (0.330) in steps of 0.05 (natural continuation).
_SMALL_SHEET_STEPS = (0.33, 0.38, 0.43, 0.48, 0.53)


def _fold_numeric():
    b = F.derive()
    h = b.h
    hp = sp.diff(h, _s)
    phi = sp.asin(hp)
    return {"h": lambdify((_s, _m, _L), h, "scipy"), "phi": lambdify((_s, _m, _L), phi, "scipy"),
            "phi''": lambdify((_s, _m, _L), sp.diff(phi, _s, 2), "scipy"),
            "P": lambdify((_m, _L), b.P, "scipy"), "Delta": lambdify((_m, _L), b.Delta, "scipy"),
            "eps": lambdify((_m, _L), b.eps, "scipy")}


def _fold_guess(N_half, m, npts, fn):
    """[phi, h, Q, P] of the derived fold profile on the collocation points (Q from the phi equation)."""
    L = N_half * math.pi
    j = np.arange(npts + 1)
    s = 0.5 * L * np.sin(np.pi * (npts - 2 * j) / (2 * npts))  # s_j = (L/2) cos(pi j/N), verify.bvp.collocation
    h, phi, phipp, P = fn["h"](s, m, L), fn["phi"](s, m, L), fn["phi''"](s, m, L), float(fn["P"](m, L))
    Q = -(phipp + (0.5 * h * h + P) * np.sin(phi)) / np.cos(phi)
    return np.concatenate([phi, h, Q, [P]])


def _fold_solution(ctx, N_half, m):
    """The full problem's symmetric fold at Delta = Delta(m) of Eq. (Deltafold), L = N_half pi (cached in ctx)."""
    from ..bvp.collocation import solve

    def run():
        fn = ctx.memo("fig_fold_numeric", _fold_numeric)
        npts = _PTS_PER_PI[N_half] * N_half
        L = N_half * math.pi
        sol = solve(L, float(fn["Delta"](m, L)), N=npts, guess=_fold_guess(N_half, m, npts, fn))
        return sol, float(fn["eps"](m, L))

    return ctx.memo(("fig_fold", N_half, m), run)


def _small_sheet_branch(ctx):
    """L/lambda = 3.5: folds at the Delta/lambda of ``_SMALL_SHEET_STEPS``, each Newton started from the previous."""
    from ..bvp.collocation import solve

    def run():
        first, _ = _fold_solution(ctx, 7, 0.9)
        L, npts = 7 * math.pi, _PTS_PER_PI[7] * 7
        out, prev = [], first
        for dl in _SMALL_SHEET_STEPS:
            prev = solve(L, 2 * math.pi * dl, N=npts, guess=prev.x)
            out.append((dl, prev))
        return out

    return ctx.memo("fig_small_sheet", run)


def _amplitudes(sol):
    """A0 = |h(0)| and A1 = the extremum of |h| next to it (on [pi/2, 3 pi/2]), by barycentric interpolation."""
    from scipy.interpolate import BarycentricInterpolator

    f = BarycentricInterpolator(sol.g.s, sol.h)
    xs = np.linspace(np.pi / 2, 3 * np.pi / 2, 4001)  # spacing 2.5e-4: the maximum to ~1e-7 relative
    return float(abs(f(0.0))), float(np.max(np.abs(f(xs))))


def _m_of_delta(Delta, L):
    """m on the fold branch with Delta(m) = 16 K E/L = Delta (float64 bracketing in m1 = 1 - m)."""
    from scipy.optimize import brentq
    from scipy.special import ellipe, ellipk, ellipkm1

    def f(log_m1):
        m1 = math.exp(log_m1)
        return 16 * ellipkm1(m1) * ellipe(1 - m1) / L - Delta if m1 < 1e-3 else \
            16 * ellipk(1 - m1) * ellipe(1 - m1) / L - Delta

    return 1 - math.exp(brentq(f, math.log(1e-15), math.log(1 - 1e-12), xtol=1e-14))


# --------------------------------------------------------------------------- Fig. 1
@claim("fig01", "sec_system", "schematic: wrinkles emerge at Delta >~ Delta_W, fold beyond Delta_F", kind="caption",
       paper=paper_fig01, corrected=corrected_fig01, mutation=perturb(at="onset_wavelength/lambda"))
def _fig01(ctx, paper):
    from asymptotics import multiscale as MS

    from .sec_numerics import periodic_branch_summary
    from .sec_stability import envelope_thresholds

    b, k = ctx.periodic, PB.k
    # onset: the periodic branch leaves the flat sheet at k -> 0, where Delta -> 0 and P -> P_W = 2
    Delta_W = sp.limit(b.Delta, k, 0)
    P_W = sp.limit(b.P_commensurate, k, 0)
    nc = MS.neutral_curve()
    wavelength = sp.simplify(2 * sp.pi / nc["k_c"] / LAM)  # the wavelength at the minimum of the neutral curve
    # growth: A = pi k/K and Delta/L = 2 (1 - E/K) both increase along the branch up to Delta_F (L = 21 pi)
    _, rel, zero = paper["wrinkle_amplitude"]
    with mpmath.workdps(20):
        Lv = 21 * mpmath.pi
        ks = [mpmath.mpf(j) / 100 for j in range(1, 13)]  # Delta(0.12) ~ 0.95 L k^2 > Delta_F = 4 pi^2/L at L = 21 pi
        A = [mpmath.pi * kk / mpmath.ellipk(kk**2) for kk in ks]
        D = [2 * Lv * (1 - mpmath.ellipe(kk**2) / mpmath.ellipk(kk**2)) for kk in ks]
        slopes = [(A[i + 1] - A[i]) / (D[i + 1] - D[i]) for i in range(len(ks) - 1)]
        grows = all(relation_holds(v, rel, zero) for v in slopes)
        reaches = D[-1] > 4 * mpmath.pi**2 / Lv
        # the fold branch starts at Delta(m = 0) = Delta_F and Delta(m) increases (no fold below Delta_F)
        fold_D = [16 * mpmath.ellipk(mm) * mpmath.ellipe(mm) / Lv for mm in (0, mpmath.mpf("0.1"), mpmath.mpf("0.5"),
                                                                              mpmath.mpf("0.9"), mpmath.mpf("0.999"))]
        fold_increasing = all(a < c for a, c in itertools.pairwise(fold_D))
    fb = F.derive()
    fold_from = sp.simplify(fb.Delta.subs(_m, 0) / fb.Delta_F) if fold_increasing else None
    # stability of the uniform wrinkle: Delta = tau^2/(2L) at leading order, so the ratio is (tau_1/tau_F)^2
    taus, _ = envelope_thresholds()
    stable_ratio = sp.simplify((min(taus[1], taus[2]) / taus[2]) ** 2)
    sp7, idx7 = periodic_branch_summary(7)
    checks = {
        "Delta_W": sp.simplify(Delta_W - paper["Delta_W"]) == 0 and P_W == 2,
        "onset_wavelength/lambda": sp.simplify(wavelength - paper["onset_wavelength/lambda"]) == 0,
        "wrinkle_amplitude": bool(grows and reaches),
        "fold_from/Delta_F": fold_from is not None and sp.simplify(fold_from - paper["fold_from/Delta_F"]) == 0,
    }
    stable_ok = sp.simplify(stable_ratio - paper["wrinkles_up_to/Delta_F"]) == 0
    ev = {"Delta_W": sp.sstr(Delta_W), "P_W": sp.sstr(P_W), "k_c": sp.sstr(nc["k_c"]),
          "dA/dDelta_on_the_wrinkles_L=21pi": [float(v) for v in slopes], "fold_Delta(m)_L=21pi": [float(v) for v in fold_D],
          "wrinkles_stable_up_to/Delta_F": {"derived (envelope theory)": sp.sstr(stable_ratio),
                                            "printed": sp.sstr(paper["wrinkles_up_to/Delta_F"]),
                                            "full problem, L/lambda = 3.5": {"singular_points_Delta_over_lambda": sp7,
                                                                             "index_at_fixed_Delta": idx7,
                                                                             "Delta_F/lambda": 1 / 3.5}},
          "checks": checks,
          "route": "exact periodic branch (k -> 0 limits, A and Delta along the branch with mpmath's K, E), neutral curve "
                   "of the multiple-scale engine, Eq. (Deltafold) along m, second variation of the uniform envelope"}
    derived = (f"Delta_W = {Delta_W}, wavelength = {wavelength} lambda, A grows along the wrinkles, fold from "
               f"Delta_F; uniform wrinkles stable up to {stable_ratio} Delta_F")
    if not all(checks.values()):
        return Outcome("wrong", derived, ev, corrected=f"see checks: {checks}")
    if stable_ok:
        return Outcome("holds-at-leading-order", derived, ev)
    return Outcome("holds-with-correction", derived, ev,
                   corrected="Wrinkles of wavelength lambda appear at Delta_W = 0 and grow; the symmetric fold branch starts "
                             "at Delta_F = lambda^2/L, but the uniform wrinkles are the stable state only up to Delta_F/4: "
                             "beyond it a lopsided envelope (a fold drifting to one end) has lower energy "
                             "(text:wrinkles-stable-below-DeltaF; full problem at L/lambda = 3.5: index 0 -> 1 at "
                             f"Delta/lambda = {sp7['odd']:.5f})")


# --------------------------------------------------------------------------- Fig. 3
@claim("fig03", "sec_fold", "localized profiles for L/lambda = 10.5", kind="caption", paper=paper_fig03,
       mutation=perturb(at="profile"))
def _fig03(ctx, paper):
    N = round(2 * float(paper["L/lambda"]))  # L = N lambda/2 = N pi
    if N % 2 == 0 or N < 3:
        return Outcome("wrong", f"L/lambda = {paper['L/lambda']} is not a half-odd multiple", {},
                       corrected="Eq. (localized-profile) needs L/lambda = N/2, N odd")
    lengths = (N, 2 * N - 1)  # the printed length and one twice as long (eps about halves)
    prof = lambdify((_s, _m, _L), paper["profile"], "scipy")
    rows, ok = {}, True
    for m in _M_PROFILES:
        row = {}
        for Nh in lengths:
            sol, eps = _fold_solution(ctx, Nh, m)
            L = Nh * math.pi
            h_t = prof(sol.g.s, m, L)
            err = float(np.max(np.abs(sol.h - h_t)) / np.max(np.abs(sol.h)))
            A0, A1 = _amplitudes(sol)
            row[f"L/lambda={Nh / 2}"] = {"Delta/lambda": sol.Delta / (2 * math.pi), "eps": eps, "P_full": sol.P,
                                         "max|h - h_printed|/max|h|": err, "err/eps": err / eps,
                                         "even": float(np.max(np.abs(sol.h - sol.h[::-1]))), "A1/A0": A1 / A0}
        a, c = (row[f"L/lambda={Nh / 2}"] for Nh in lengths)
        # leading order: the error is of the first omitted order, eps (measured err/eps = 0.15-0.34 at 10.5)
        order = math.log(a["max|h - h_printed|/max|h|"] / c["max|h - h_printed|/max|h|"]) / math.log(a["eps"] / c["eps"])
        row["observed_order_in_eps"] = order
        ok &= 0.7 < order < 1.5 and a["err/eps"] < 1 and a["A1/A0"] < 1
        rows[str(m)] = row
    ev = {"by_m": rows, "route": "full hinged problem (Chebyshev collocation, Newton from the derived fold profile) at "
                                 "Delta = 16 K E/L, against the transcribed profile on the collocation points",
          "criterion": "relative max error below eps and falling like eps^p, p in (0.7, 1.5), from L/lambda = 10.5 to 20.5"}
    if ok:
        return Outcome("holds-at-leading-order", "the full problem's localized profiles agree with Eq. (localized-profile) "
                       "to O(eps) at L/lambda = 10.5", ev)
    return Outcome("wrong", "the profiles do not agree at the first omitted order", ev,
                   corrected="see by_m: the full problem's profiles against the transcription")


# --------------------------------------------------------------------------- Fig. 7
@claim("fig07", "sec_discuss", "A0, A1 against experiment (Pocivavsek 2008) and the infinite sheet", kind="caption",
       paper=paper_fig07, mutation=perturb(at="profile"))
def _fig07(ctx, paper):
    prof = lambdify((_s, _m, _L), paper["profile"], "scipy")
    at0, at1 = float(paper["A0_at"]), float(paper["A1_at"])
    inf_A0 = sp.lambdify(_D, paper["infinite_sheet_A0"])
    # (a) the theory curves against the full problem at L/lambda = 10.5 (the amplitudes are right to O(eps^2))
    theory = {}
    ok_theory = True
    for m in _M_PROFILES:
        sol, eps = _fold_solution(ctx, 21, m)
        A0, A1 = _amplitudes(sol)
        L = 21 * math.pi
        t0, t1 = abs(float(prof(at0, m, L))), abs(float(prof(at1, m, L)))
        theory[str(m)] = {"Delta/lambda": sol.Delta / (2 * math.pi), "A0_full": A0, "A0_theory": t0,
                          "A1_full": A1, "A1_theory": t1, "eps^2": eps**2,
                          "rel_A0": t0 / A0 - 1, "rel_A1": t1 / A1 - 1}
        ok_theory &= abs(t0 / A0 - 1) < eps**2 and abs(t1 / A1 - 1) < eps**2
    # (b) the full problem's A0 against the infinite sheet's as Delta/lambda grows (L/lambda = 10.5)
    _, rel_inf, _ = paper["infinite_sheet"]
    inf_rows = []
    for m in _M_PROFILES + _M_LARGE:
        sol, _ = _fold_solution(ctx, 21, m)
        A0, _ = _amplitudes(sol)
        inf_rows.append({"m": m, "Delta/lambda": sol.Delta / (2 * math.pi), "A0_full": A0,
                         "A0_infinite": float(inf_A0(sol.Delta)), "dev": abs(A0 / float(inf_A0(sol.Delta)) - 1)})
    devs = [r["dev"] for r in inf_rows]
    # 1 %: "accurate" for amplitudes read off a figure
    ok_inf = all(relation_holds(b_, rel_inf, a_) for a_, b_ in itertools.pairwise(devs)) and devs[-1] < 0.01
    # (c) L/lambda = 3.5: the theory's A1 against the full problem's as Delta/L grows
    _, rel_small, _ = paper["small_sheet_A1"]
    small = []
    L7 = 7 * math.pi
    for dl, sol in _small_sheet_branch(ctx):
        A0, A1 = _amplitudes(sol)
        m = _m_of_delta(sol.Delta, L7)
        t0, t1 = abs(float(prof(at0, m, L7))), abs(float(prof(at1, m, L7)))
        small.append({"Delta/lambda": dl, "Delta/L": sol.Delta / L7, "m": m, "A1_full": A1, "A1_theory": t1,
                      "dev_A1": abs(t1 / A1 - 1), "dev_A0": abs(t0 / A0 - 1)})
    dA1 = [r["dev_A1"] for r in small]
    ok_small = all(relation_holds(b_, rel_small, a_) for a_, b_ in itertools.pairwise(dA1))
    ev = {"theory_vs_full_L/lambda=10.5": theory, "full_vs_infinite_sheet_A0_L/lambda=10.5": inf_rows,
          "A1_deviation_L/lambda=3.5": small,
          "scope": "theory curves only: the experimental points (Pocivavsek et al. 2008) are not available here, so the "
                   "agreement with experiment (and the inferred Delta ~ 0.3 lambda) is not checked",
          "checks": {"theory_amplitudes": ok_theory, "infinite_sheet_limit": ok_inf, "small_sheet_A1": ok_small}}
    ok = ok_theory and ok_inf and ok_small
    if ok:
        return Outcome("holds-at-leading-order",
                       "A0, A1 of Eq. (localized-profile) agree with the full problem to O(eps^2) at L/lambda = 10.5; the full "
                       "A0 tends to the infinite sheet's Delta/2; at L/lambda = 3.5 the theory's A1 departs as Delta/L grows", ev)
    return Outcome("wrong", "see checks", ev, corrected=f"checks: {ev['checks']}")


# --------------------------------------------------------------------------- Fig. 11
def _scaling_constant(values):
    """max relative spread of a list of ratios (0 for an exact scaling)."""
    return float(max(values) / min(values) - 1)


@claim("fig11", "scaling", "schematics for wrinkles and fold", kind="caption", paper=paper_fig11,
       mutation=replace(lambda e: e * _D, at="fold_amplitude", why="A ~ Delta^2 (a prefactor would not change a scaling)"))
def _fig11(ctx, paper):
    from .sec_fold_branch import _breather

    # dimensions: a curvature is a 1/length, a width a length, an amplitude a length
    c = sp.Symbol("c", positive=True)

    def dim(expr):
        ratio = sp.simplify(sp.sympify(expr).subs({_A: c * _A, _lam: c * _lam, _ell: c * _ell, _D: c * _D},
                                                  simultaneous=True) / expr)
        return sp.simplify(sp.log(ratio) / sp.log(c))

    dims = {key: dim(v) for key, v in paper.items()}
    dims_ok = dims == {"wrinkle_curvature": -1, "fold_amplitude": 1, "fold_curvature": -1, "fold_width": 1}
    # wrinkles (exact periodic branch, L = N pi): max phi' = 2 k q at u = 0, A = 2k/q
    b, k = ctx.periodic, PB.k
    curv = 2 * k * 2 * K(k**2) / sp.pi
    wr = sp.limit(sp.simplify(curv / paper["wrinkle_curvature"].subs({_A: b.amplitude, _lam: LAM})), k, 0)
    wrinkle_ok = bool(wr.is_finite and wr.is_positive)
    # fold (exact infinite-sheet fold, Delta = 8 q): A0 = |h(0)|, curvature phi'(0), width 1/q of the envelope
    rows = []
    with mpmath.workdps(20):
        for qv in ("0.2", "0.35", "0.5"):
            br = _breather(qv, quad_dps=15)
            q = mpmath.mpf(qv)
            ell = 1 / q  # phi ~ 4 (q/k) sin(k s)/cosh(q s): the envelope decays over 1/q
            curv0 = mpmath.diff(br["phi"], 0)
            subs = {_D: br["Delta"], _ell: ell, _lam: 2 * mpmath.pi}
            rows.append({"q": float(q), "Delta": float(br["Delta"]), "A0": float(br["A0"]), "phi'(0)": float(curv0),
                         "A0/amplitude_law": float(br["A0"] / _ev(paper["fold_amplitude"], subs)),
                         "phi'(0)/curvature_law": float(curv0 / _ev(paper["fold_curvature"], subs)),
                         "ell/width_law": float(ell / _ev(paper["fold_width"], subs))})
    # 1e-6: the quadratures of A0 and Delta are at 15 digits; an exact scaling has a constant ratio
    spreads = {key: _scaling_constant([r[key] for r in rows])
               for key in ("A0/amplitude_law", "phi'(0)/curvature_law", "ell/width_law")}
    fold_ok = all(v < 1e-6 for v in spreads.values())
    ev = {"dimensions_of_the_laws": {key: sp.sstr(v) for key, v in dims.items()},
          "wrinkles_max_phi'/law_as_k->0": sp.sstr(wr), "infinite_sheet_fold": rows, "spread_of_ratios": spreads,
          "route": "exact periodic branch (max phi' = 2kq, A = 2k/q, L = N pi) as k -> 0; the exact infinite-sheet fold "
                   "(Diamant & Witten 2011) at q = 0.2, 0.35, 0.5, Delta and A0 by quadrature, phi'(0) by mpmath.diff",
          "note": "the drawing itself is not in the source; these are the scalings the text reads off it"}
    ok = dims_ok and wrinkle_ok and fold_ok
    if ok:
        return Outcome("holds", "wrinkles: max phi' = A (2 pi/lambda)^2; fold: A0 = Delta/2, phi'(0) = 4/ell, ell = 8/Delta", ev)
    return Outcome("wrong", "a depicted scaling fails", ev, corrected=f"dimensions {dims}, wrinkles {wr}, fold spreads {spreads}")


def _ev(expr, subs):
    """An expression of the laws at mpmath values."""
    syms = sorted(sp.sympify(expr).free_symbols, key=str)
    return sp.lambdify(syms, expr, "mpmath")(*[subs[x] for x in syms])
