"""The paper's numerical figures judged by the full hinged problem: Fig. 4, Fig. 5, incommensurate sheets.

Route: the spectral collocation solver with continuation and branch
switching (:mod:`verify.bvp`), its singular points located on the exact
periodic state, and the index of the second variation at fixed Delta
(:mod:`verify.bvp.figures` assembles the data).  The theory curves it is
compared with are the toolkit's own derived formulas (the exact periodic
branch of Sec. III, the multiple-scale fold branch of Sec. IV and the
infinite-sheet limit, from :mod:`asymptotics._generated`), never numbers
typed in from the paper.

The audit uses small grids and few lengths (about 15 s); the full sweep is
``python -m verify.bvp.figures fig5`` (and ``fig4``, ``branches``).

A discrepancy on the paper's phase diagrams counts as "negligible" below
5 % in Delta (a plotting symbol on a diagram spanning a decade in Delta/lambda
is 2-3 % wide): stated here once, used by both Fig. 5 checks.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from .base import Outcome, claim, negate, perturb

SEC_FOLD = "sec_fold"
SEC_TRANSITION = "sec_transition"
_L = sp.Symbol("L", positive=True)
_LAM = 2 * sp.pi

# audit-size computations: Fig. 4 at L/lambda = 10.5 (the paper's), Fig. 5 at a few lengths
_FIG4_KW = dict(Delta_max_over_lambda=0.3, points_per_wavelength=24, periodic_points=8, ds_max=0.4)
_COMMENSURATE = (2.0, 3.5, 5.5, 10.5)
# incommensurate lengths at offsets n - 2L/lambda of +-0.4 and 0.1 half-waves
_INCOMMENSURATE = (2.2, 3.3, 5.55, 6.2, 12.3)
_NEGLIGIBLE = 0.05  # see the module docstring
_VISIBLE = 0.01  # 1 % of the plotted P range: the width of a curve or circle on Fig. 4


def _fig4(ctx):
    from ..bvp.figures import fig4_data

    return ctx.memo(("bvp-figures", "fig4"), lambda: fig4_data(10.5, **_FIG4_KW))


def _fig5(ctx):
    from ..bvp.figures import fig5_data

    return ctx.memo(("bvp-figures", "fig5"),
                    lambda: fig5_data(_COMMENSURATE + _INCOMMENSURATE, points_per_wavelength=32, progress=False))


# --------------------------------------------------------------------------- Fig. 4
def paper_fig04():
    """Fig. 4 (L/lambda = 10.5): the numerical P(Delta) follows the wrinkle curve, then the fold curve
    (the parametric equations give the correct P(Delta)), in a second-order transition the sheet undergoes."""
    return {"L_over_lambda": 10.5, "curves_match_numerics": True, "transition_on_stable_branch": True}


def corrected_fig04():
    """Corrected: the curves are right, but the branch they describe is unstable at fixed Delta past Delta_F/4."""
    return {"L_over_lambda": 10.5, "curves_match_numerics": True, "transition_on_stable_branch": False}


@claim("fig04", SEC_FOLD, "P(Delta) for L/lambda = 10.5: numerics follow the periodic then the fold branch; "
       "the parametric equations give the correct P(Delta)", kind="caption",
       paper=paper_fig04, corrected=corrected_fig04, mutation=negate(at="curves_match_numerics"))
def _fig04(ctx, paper):
    d = _fig4(ctx)
    per, fc = d["periodic"], d.get("fold_centre")
    lop = d.get("lopsided_plus")
    sps_ = {("odd" if s["breaks_symmetry"] else "even"): s for s in d["singular_points"]}
    P_range = 2.0 - min(np.min(fc["P"]), np.min(d["theory"]["fold_multiple_scale"]["P"])) if fc else math.nan
    err_per = d["errors"]["periodic_exact_vs_bvp"]
    err_fold = d["errors"].get("fold_theory_vs_fold_centre", math.nan)
    err_inf = d["errors"].get("infinite_sheet_vs_fold_centre", math.nan)
    curves_match = bool(err_per < 1e-9 and err_fold < _VISIBLE * P_range)
    # stability of the branch drawn: the periodic branch between its odd and even points, the central fold
    between = (per["Delta"] > sps_["odd"]["Delta"]) & (per["Delta"] < sps_["even"]["Delta"])
    idx_between = sorted(set(per["index"][between].astype(int).tolist()))
    # only where every eigenvalue is resolved (the translation mode of a well-localized fold is not)
    idx_fold = sorted(set(fc["index"][fc["index_reliable"]].astype(int).tolist())) if fc else []
    stable = bool(idx_between == [0] and idx_fold == [0])
    # the stable alternative: the lopsided branch, how far its P is from the periodic P at the even point
    dev = math.nan
    if lop is not None:
        k = int(np.argmin(np.abs(lop["Delta"] - sps_["even"]["Delta"])))
        dev = float(abs(lop["P"][k] - lop["P_periodic"][k]) / P_range)
    ev = {
        "route": "Chebyshev collocation + continuation (verify.bvp), singular points on the exact periodic state, "
                 "index of the second variation at fixed Delta; theory curves from asymptotics._generated",
        "grid": {"nodes": d["nodes"], "elements": d["elements"], "symmetry_class": d["symmetry"]},
        "singular_points_Delta_over_lambda": {k: v["Delta_over_lambda"] for k, v in sps_.items()},
        "theory_Delta_F_over_lambda": d["theory"]["Delta_F_over_lambda"],
        "max_abs_P_error": {"periodic (Eqs. delta-period-final, p-period-final)": err_per,
                            "fold, multiple scale (Eqs. pressure-fold, Deltafold)": err_fold,
                            "infinite sheet (Eq. p-infinite)": err_inf},
        "plotted_P_range": P_range,
        "index_periodic_between_odd_and_even_points": idx_between,
        "index_central_fold_branch": idx_fold,
        "index_lopsided_branch": sorted(set(lop["index"].astype(int).tolist())) if lop is not None else None,
        "lopsided_P_minus_periodic_P_at_even_point_over_P_range": dev,
        "numerics_followed": "the symmetric branch: periodic up to the even point, then the central fold; the "
                             "stable branch (lopsided, a fold at one end, index 0) leaves the wrinkle curve at the odd "
                             "point and is off it by the fraction above of the plotted P range at Delta_F",
        "paper": paper,
    }
    derived = {"L_over_lambda": paper["L_over_lambda"], "curves_match_numerics": curves_match,
               "transition_on_stable_branch": stable}
    ev["derived"] = derived
    if derived == paper:
        return Outcome("holds-at-leading-order",
                       f"periodic curve exact (error {err_per:.1e}), fold curve within {err_fold:.1e} of the BVP "
                       f"(leading order in the multiple-scale expansion), branch stable: {stable}", ev)
    if derived["curves_match_numerics"] == paper["curves_match_numerics"]:
        return Outcome(
            "holds-with-correction",
            f"the curves are right (periodic to {err_per:.1e}, fold to {err_fold:.1e}) but the branch they trace is "
            f"unstable at fixed Delta (index {idx_between} between Delta/lambda = {sps_['odd']['Delta_over_lambda']:.5f} "
            f"and {sps_['even']['Delta_over_lambda']:.5f}, {idx_fold} on the central fold)",
            ev,
            corrected=f"The parametric equations give the P(Delta) of the symmetric branch (periodic to "
                      f"{err_per:.0e}, fold to {err_fold:.0e} in P over Delta/lambda <= 0.3), which is what the "
                      f"paper's numerics followed; but that branch is unstable at fixed Delta from "
                      f"Delta/lambda = {sps_['odd']['Delta_over_lambda']:.4f} (~Delta_F/4) on: the stable state there "
                      "is a lopsided fold at one end, whose P leaves the wrinkle curve at that point.",
        )
    return Outcome("wrong", f"curves match: {curves_match}, stable: {stable}", ev,
                   corrected=f"curves_match_numerics={curves_match}, transition_on_stable_branch={stable}")


# --------------------------------------------------------------------------- Fig. 5
def paper_fig05():
    """Fig. 5: wrinkles for Delta < lambda^2/L, fold beyond; in P: wrinkles stable for 2 - 2 lambda^2/L^2 < P < 2;
    the wrinkle-fold line is a second-order transition."""
    return {"Delta_F": _LAM**2 / _L, "P_F": 2 - 2 * _LAM**2 / _L**2, "wrinkles_stable_above_P": 2 - 2 * _LAM**2 / _L**2,
            "order": 2}


def corrected_fig05():
    """Corrected: the fold boundary stands (at leading order), but wrinkles are stable at fixed Delta only above
    P = 2 - lambda^2/(2 L^2), i.e. for Delta < lambda^2/(4 L)."""
    return {"Delta_F": _LAM**2 / _L, "P_F": 2 - 2 * _LAM**2 / _L**2, "wrinkles_stable_above_P": 2 - _LAM**2 / (2 * _L**2),
            "order": 2}


# the relative corrections measured at the commensurate lengths 2 to 10.5 lambda: Delta_F -0.12 (lambda/L)^2,
# 2 - P_F -0.87 (lambda/L)^2 (verify.bvp.figures.fig5_data); an O(1) coefficient below 2 is "leading order"
_CORRECTION_BOUND = 2.0


def _leading_order_ok(Lol, rel):
    """The relative discrepancy is O((lambda/L)^2): |rel| (L/lambda)^2 < 2 and |rel| shrinking with L."""
    o = np.argsort(Lol)
    rel = np.abs(np.asarray(rel, dtype=float)[o])
    Lol = np.asarray(Lol, dtype=float)[o]
    return bool(np.all(rel * Lol**2 < _CORRECTION_BOUND) and np.all(np.diff(rel) <= 0))


def _slopes_at_even_point(d4):
    """dP/dDelta just below (exact periodic) and just above (central fold, first BVP points) the even point, times L."""
    from asymptotics.wrinkle import periodic_state

    L = d4["L_over_lambda"] * 2 * math.pi
    n = d4["mode_n"]
    De = next(s for s in d4["singular_points"] if not s["breaks_symmetry"])["Delta"]
    h = 1e-5 * De
    below = (periodic_state(De, L, n).P - periodic_state(De - h, L, n).P) / h
    fc = d4["fold_centre"]
    o = np.argsort(fc["Delta"])
    Dd, Pp = fc["Delta"][o], fc["P"][o]
    above = float(np.polyfit(Dd[:4] - De, Pp[:4], 2)[1])
    return below * L, above * L


@claim("fig05", SEC_TRANSITION, "phase diagrams: wrinkles stable for 2 - 2 lambda^2/L^2 < P < 2, fold stable below; "
       "the wrinkle-fold line is second order; the numerical transition agrees with theory", kind="caption",
       paper=paper_fig05, corrected=corrected_fig05, mutation=perturb(at="Delta_F"))
def _fig05(ctx, paper):
    d = _fig5(ctx)
    com = d["commensurate"].astype(bool)
    Lol = d["L_over_lambda"][com]
    Lv = Lol * 2 * math.pi
    f = {k: sp.lambdify(_L, paper[k], "numpy") for k in ("Delta_F", "P_F", "wrinkles_stable_above_P")}
    rel_D = d["even_Delta_over_lambda"][com] * 2 * math.pi / f["Delta_F"](Lv) - 1
    rel_P = (2 - d["even_P"][com]) / (2 - f["P_F"](Lv)) - 1
    rel_stab = (2 - d["odd_P"][com]) / (2 - f["wrinkles_stable_above_P"](Lv)) - 1
    d4 = _fig4(ctx)
    s_below, s_above = _slopes_at_even_point(d4)
    order = 2 if (abs(s_above - s_below) > 0.5 * abs(s_below)) else 1  # P continuous; a jump in dP/dDelta
    derived = {
        "Delta_F": _leading_order_ok(Lol, rel_D),
        "P_F": _leading_order_ok(Lol, rel_P),
        "wrinkles_stable_above_P": _leading_order_ok(Lol, rel_stab),
        "order": order == paper["order"],
    }
    ev = {
        "route": "periodic branch's singular points on the exact state (verify.bvp.figures.fig5_data): even point "
                 "= the fold boundary (the symmetric solution leaves the periodic family), odd point = the end of "
                 "stability at fixed Delta",
        "L_over_lambda": Lol.tolist(),
        "rel_Delta_even_vs_paper": rel_D.tolist(),
        "rel_2minusP_even_vs_paper": rel_P.tolist(),
        "rel_2minusP_odd_vs_paper_stability_bound": rel_stab.tolist(),
        "digits_even": d["even_digits"][com].tolist(),
        "L_dP/dDelta_below_above_even_point_L/lambda=10.5": (s_below, s_above),
        "criterion": f"leading order: |rel| (L/lambda)^2 < {_CORRECTION_BOUND} and |rel| decreasing with L, over the "
                     "commensurate lengths",
        "agrees": derived,
        "index_at_fixed_Delta_L/lambda=10.5": {
            name: sorted(set(d4[name]["index"].astype(int).tolist())) for name in ("fold_centre", "fold_edges", "lopsided_plus")
            if name in d4},
        "paper": {k: sp.sstr(v) if isinstance(v, sp.Basic) else v for k, v in paper.items()},
    }
    if all(derived.values()):
        return Outcome("holds-at-leading-order",
                       f"fold boundary Delta_F (1 + O(lambda^2/L^2)): rel {rel_D.round(4).tolist()}; "
                       f"slopes L dP/dDelta {s_below:.2f} -> {s_above:.2f} (second order)", ev)
    wrong = [k for k, v in derived.items() if not v]
    c2 = float(np.mean(rel_D * Lol**2))  # rel_D ~ c2 (lambda/L)^2
    ev["fit_rel_Delta_times_(L/lambda)^2"] = c2
    return Outcome(
        "wrong",
        f"disagrees on {wrong}: at the commensurate lengths {Lol.tolist()} the stability bound 2 - P is "
        f"{(1 + rel_stab).round(3).tolist()} times the printed one",
        ev,
        corrected=f"The numerical fold boundary is Delta_F = lambda^2/L (1 {c2:+.2f} (lambda/L)^2), P_F = 2 - 2 lambda^2/L^2 at "
                  "leading order, reached by a second-order transition; but the wrinkles are stable at fixed Delta "
                  "only up to Delta = lambda^2/(4 L), i.e. for 2 - lambda^2/(2 L^2) < P < 2, where a lopsided mode "
                  "takes over (the region of stable wrinkles is a quarter of the one drawn); the fold that is stable "
                  "beyond is that lopsided one, at an end of the sheet, while the central fold has index 1 "
                  "(evidence: index_at_fixed_Delta)",
    )


# --------------------------------------------------------------------------- incommensurate sheets
def paper_incommensurate():
    """Fig. 5 caption: for L >~ 2 lambda the discrepancy between commensurate sheets, incommensurate sheets and
    the theory is negligible."""
    return {"L_min_over_lambda": 2.0, "negligible_commensurate": True, "negligible_incommensurate": True}


def corrected_incommensurate():
    """Corrected: negligible for commensurate sheets, not for incommensurate ones."""
    return {"L_min_over_lambda": 2.0, "negligible_commensurate": True, "negligible_incommensurate": False}


@claim("text:incommensurate-negligible", SEC_TRANSITION,
       "incommensurability is negligible beyond L = 2 lambda (commensurate, incommensurate and theory agree)",
       kind="caption", paper=paper_incommensurate, corrected=corrected_incommensurate,
       mutation=negate(at="negligible_commensurate"))
def _incommensurate(ctx, paper):
    d = _fig5(ctx)
    Lol = d["L_over_lambda"]
    sel = Lol >= paper["L_min_over_lambda"]
    com = d["commensurate"].astype(bool)
    rel = d["rel_Delta"]
    rel_c = rel[sel & com]
    rel_i = rel[sel & ~com]
    derived = {
        "L_min_over_lambda": paper["L_min_over_lambda"],
        "negligible_commensurate": bool(len(rel_c) and np.max(np.abs(rel_c)) < _NEGLIGIBLE),
        "negligible_incommensurate": bool(len(rel_i) and np.max(np.abs(rel_i)) < _NEGLIGIBLE),
    }
    table = [
        {"L_over_lambda": float(Lol[i]), "commensurate": bool(com[i]), "offset_half_waves": float(d["offset_half_waves"][i]),
         "rel_Delta_even_vs_lambda^2/L": float(rel[i]), "rel_2minusP_even": float(d["rel_two_minus_P"][i]),
         "P_onset": float(d["P_onset"][i]), "rel_Delta_odd_vs_lambda^2/(4L)": float(d["rel_odd_Delta_vs_quarter"][i])}
        for i in range(len(Lol)) if sel[i]
    ]
    ev = {
        "route": "even (symmetric-fold) point of the periodic branch of the P-minimising mode n, on the exact state "
                 "(verify.bvp.figures.fig5_data); offset_half_waves = n - 2 L/lambda",
        "table": table,
        "max_abs_rel_commensurate": float(np.max(np.abs(rel_c))) if len(rel_c) else None,
        "max_abs_rel_incommensurate": float(np.max(np.abs(rel_i))) if len(rel_i) else None,
        "criterion": f"negligible: |Delta_even L/lambda^2 - 1| < {_NEGLIGIBLE} at every length >= L_min",
        "scaling": "commensurate: rel ~ c (lambda/L)^2 (c in the corrected statement); incommensurate: set by the offset, not by L (the "
                   "wrinkle of n half-waves has q = n pi/L != 1, a phase mismatch that in the envelope picture is "
                   "independent of L)",
        "paper": paper,
        "derived": derived,
    }
    odd_ratio = 1 + d["rel_odd_Delta_vs_quarter"][sel & ~com]
    ev["incommensurate_odd_point_over_lambda^2/(4L)"] = odd_ratio.tolist()
    c2 = float(np.mean(rel_c * Lol[sel & com] ** 2)) if len(rel_c) else math.nan
    if derived == paper:
        return Outcome("holds", "commensurate and incommensurate sheets agree with the theory within "
                                f"{_NEGLIGIBLE:.0%} for L >= {paper['L_min_over_lambda']} lambda", ev)
    return Outcome(
        "wrong",
        f"commensurate within {ev['max_abs_rel_commensurate']:.3f}, incommensurate off by up to "
        f"{ev['max_abs_rel_incommensurate']:.3f}",
        ev,
        corrected=f"Commensurate sheets agree with Delta_F = lambda^2/L to {ev['max_abs_rel_commensurate']:.1%} for "
                  f"L >= 2 lambda (discrepancy {c2:+.2f} (lambda/L)^2), but incommensurate ones do not: with L off a "
                  "multiple of lambda/2 by 0.2 lambda (0.4 half-waves) the symmetric fold appears up to "
                  f"{ev['max_abs_rel_incommensurate']:.0%} earlier, at any L (the discrepancy is set by the offset, "
                  "not by L), and the lopsided instability at "
                  f"{np.min(odd_ratio):.2f} (offset 0.2 lambda) to {np.max(odd_ratio):.2f} (offset 0.05 lambda) "
                  "times lambda^2/(4L)",
    )
