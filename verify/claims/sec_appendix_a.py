"""Claims of Appendix A: the exact localized solutions (section ``sec_exact_solution``).

The paper's printed formulas are transcribed in the ``paper_*`` builders
below.  Appendix A writes the Jacobi functions in the MODULUS k (Eq. jacobi);
the Jacobi layer takes the parameter m = k**2, so every transcription calls
it with ``k**2`` (``_kf``, ``_kg`` below are moduli).

Each check compares :mod:`asymptotics.appendix_a`'s derivation with the
transcription exactly, and numerically at 30 digits through references that
share no code with the derivation's numerics: mpmath's own ``ellipfun``
(which accepts any real parameter), ``mpmath.diff`` / ``mpmath.diffs`` for
derivatives and ``mpmath.quad`` for integrals.  The Fig. 8 numbers come from
the float64 evaluation of :mod:`asymptotics.appendix_a` and are checked at
30 digits at one length.
"""

from __future__ import annotations

import itertools
import math
from functools import cache

import mpmath
import numpy as np
import sympy as sp

from asymptotics import appendix_a as AA
from asymptotics.appendix_a import A, beta, x, y
from asymptotics.jacobi import cn, dn, jacobi_reduce, mpmath_ellipk, sn
from asymptotics.printing import lambdify

from .base import Outcome, claim, negate, perturb, relation_holds, scale
from .compare import sample_max_diff

SEC = "sec_exact_solution"
_kf, _kg = sp.symbols("k_f k_g", positive=True)  # the paper's moduli
_f, _g = sp.symbols("f g", real=True)
_RANGES = {A: (0.1, 2.0), beta: (0.1, 2.0)}
# Tolerance of the 30-digit numeric checks: mpmath.diff of order <= 4 at 30
# digits keeps ~25 digits (it raises the precision itself); 1e-20 leaves margin.
_TOL30 = 1e-20


# --- transcriptions of the paper ---------------------------------------------------
def paper_ansatz():
    Fs, Gt = sp.Function("F")(AA.s), sp.Function("G")(AA.t)
    return 4 * sp.atan(Fs / Gt)


def paper_f_and_g():
    return {AA.F: -AA.kappa * AA.F**4 + AA.mu * AA.F**2 + AA.lam,
            AA.G: AA.kappa * AA.G**4 + (AA.mu - 1) * AA.G**2 - AA.lam}


def paper_P_localized():
    return 2 - 4 * AA.mu


def paper_f_and_g2():
    k, mu_, lam_, om = AA.kappa, AA.mu, AA.lam, AA.omega
    return (beta**-2 * (-k * A**2 * _f**4 + mu_ * _f**2 + lam_ * A**-2),
            om**-2 * (-lam_ * _g**4 + (mu_ - 1) * _g**2 + k))


def paper_om_sym():
    return sp.sqrt(1 + (1 + A**2) * beta**2) / (1 + A**2)


def paper_om_asym():
    return sp.sqrt(2 / (1 + A**2) + beta**2 - 1)


def paper_kg_sym():
    return A * sp.sqrt((1 + A**2) / (1 + (1 + A**2) * beta**2) - 1)


def paper_kg_asym():
    return A * sp.sqrt((beta**2 + A**2 * (beta**2 - 1)) / (1 - A**4 + (1 + A**2) ** 2 * beta**2))


def paper_kf():
    return A / (1 + A**2) * sp.sqrt(1 + A**2 + beta**-2)


def paper_mu():
    return (2 * A**2 + (A**4 - 1) * beta**2) / (1 + A**2) ** 2


def paper_sol(parity):
    """Eqs. (sol-hinged-localized-sym/-asym), modulus k -> parameter k**2."""
    g = sn if parity == "sym" else cn
    om = AA.omega
    return 4 * sp.atan(A * cn(beta * AA.s, _kf**2) * g(om * AA.s, _kg**2))


def paper_beta_eq():
    """(lhs, rhs) of Eq. (beta-eq), moduli k_f, k_g+ -> parameters."""
    mf, mg = _kf**2, _kg**2
    lhs = dn(x, mf) * sn(x, mf) * sn(y, mg) / (cn(x, mf) * cn(y, mg) * dn(y, mg))
    return lhs, y / x


def paper_sol_both():
    """Eqs. (sol-hinged-localized): both families."""
    return {"sym": paper_sol("sym"), "asym": paper_sol("asym")}


def paper_parameters():
    """Eqs. (om-hinged)..(mu-hinged): the printed parameters of both families."""
    return {parity: dict(_printed(parity)) for parity in ("sym", "asym")}


def paper_bc_impossible():
    """Text of App. A: the first and third derivatives of phi never vanish together at L/2 (no doubly hinged solution)."""
    return {"doubly_hinged_solutions_exist": False, "generic_fold_root_doubly_hinged": False}


def corrected_bc_impossible():
    """Corrected: they vanish together at isolated amplitudes (node conditions), not at a generic root."""
    return {"doubly_hinged_solutions_exist": True, "generic_fold_root_doubly_hinged": False}


_r = sp.Symbol("r", positive=True)  # L/lambda


def paper_fig08():
    """Fig. 8: dots at Delta_F/lambda = lambda/L; h(+-L/2)/h(0) finite below Delta_F and decreasing as L grows."""
    return {"Delta_F/lambda": 1 / _r, "finite_below_Delta_F": True,
            "with_L": ("|h(L/2)/h(0)| of the longer sheet", "<", "of the shorter sheet")}


def paper_fig08_law():
    """Text on Fig. 8: h(+-L/2)/h(0) = 0.279 lambda/L at Delta_F (a positive ratio, for every L)."""
    return {"c": 0.279, "sign": sp.Integer(1)}


_N = sp.Symbol("N", positive=True, integer=True)  # L = N lambda/2


def corrected_fig08_law():
    """Corrected: |h(+-L/2)/h(0)| = 0.279 lambda/L, the ratio having the sign (-1)^((N-1)/2)."""
    return {"c": 0.279, "sign": (-1) ** ((_N - 1) / 2)}


_PRINTED_NAMES = {
    "sym": {"omega": "paper_om_sym", "k_g": "paper_kg_sym", "k_f": "paper_kf", "mu": "paper_mu"},
    "asym": {"omega": "paper_om_asym", "k_g": "paper_kg_asym", "k_f": "paper_kf", "mu": "paper_mu"},
}


def _printed(parity):
    """The printed parameter formulas, looked up at call time (so a test can alter one)."""
    g = globals()
    return tuple((key, g[name]()) for key, name in _PRINTED_NAMES[parity].items())


def _sf(v):
    """An mpf as a 40-digit SymPy Float."""
    return sp.Float(mpmath.nstr(v, 40), 40)


def _q(v):
    """A decimal or fraction string as an mpf at the working precision."""
    r = sp.Rational(v)
    return mpmath.mpf(int(r.p)) / int(r.q)


# --- independent numeric references (mpmath only) --------------------------------
def _mp(expr, subs, dps=40):
    v = sp.N(expr.subs(subs), dps)
    re, im = v.as_real_imag()
    if abs(im) > 10 ** (-dps + 5) * max(1, abs(re)):
        raise ValueError(f"{expr} is not real at {subs}: {v}")
    return mpmath.mpf(str(re))


def _printed_numbers(printed, Av, bv):
    """omega, m_f = k_f^2, m_g = k_g^2, mu from the PRINTED formulas at (A, beta)."""
    subs = {A: sp.Rational(Av), beta: sp.Rational(bv)}
    pr = dict(printed)
    return {"omega": _mp(pr["omega"], subs), "m_f": _mp(pr["k_f"] ** 2, subs),
            "m_g": _mp(pr["k_g"] ** 2, subs), "mu": _mp(pr["mu"], subs), "A": _q(Av), "beta": _q(bv)}


def _ref_phi(p, parity):
    """phi(s) = 4 atan[A cn(beta s|m_f) g(omega s|m_g)] with mpmath.ellipfun (any real m)."""
    g = "sn" if parity == "sym" else "cn"

    def phi(sv):
        f = mpmath.re(mpmath.ellipfun("cn", p["beta"] * sv, m=p["m_f"]))
        gg = mpmath.re(mpmath.ellipfun(g, p["omega"] * sv, m=p["m_g"]))
        return 4 * mpmath.atan(p["A"] * f * gg)

    return phi


def _main_residual(phi, sv, Pt):
    d = list(mpmath.diffs(phi, sv, 4))
    return d[4] + mpmath.mpf(3) / 2 * d[1] ** 2 * d[2] + Pt * d[2] + mpmath.sin(d[0]), d


# (A, beta) samples with real parameters.  Symmetric: the first two have
# beta^2 < A^2/(1 + A^2) (k_f > 1, k_g+ real), the third beta^2 above it
# (k_g+^2 < 0: the printed k_g+ is imaginary, sn(u | k^2 < 0) is real).
# Antisymmetric: omega-^2 > 0; the second has k_g-^2 < 0.
_POINTS = {"sym": [("9/10", "1/2"), ("1/2", "3/10"), ("3/10", "7/20")],
           "asym": [("3/5", "7/10"), ("2/5", "1/5"), ("6/5", "9/10")]}
_S = ("0.37", "1.9", "-2.6")


def _solution_residuals(parity, ptilde=None):
    return _solution_residuals_for(parity, _printed(parity), ptilde=ptilde)


def _phi_of_solution(solution, p):
    """The transcribed solution phi(s) at the numbers ``p`` (mpmath; parameters m = k^2, real part)."""
    mf_, mg_ = sp.symbols("mf_ mg_", real=True)
    expr = sp.sympify(solution).subs({_kf**2: mf_, _kg**2: mg_})
    f = lambdify((AA.s, A, beta, AA.omega, mf_, mg_), expr, "mpmath")
    return lambda sv: mpmath.re(f(sv, p["A"], p["beta"], p["omega"], p["m_f"], p["m_g"]))


@cache
def _solution_residuals_for(parity, printed, solution=None, ptilde=None):
    """Max |residual of Eq. (main-equation)| and max |Ptilde_num - Ptilde(mu)| over samples.

    ``solution`` is the transcribed phi (default Eqs. sol-hinged-localized), ``ptilde`` the
    transcribed Ptilde(mu) (default 2 - 4 mu, Eq. P-localized).
    """
    ptilde_of = sp.lambdify(AA.mu, 2 - 4 * AA.mu if ptilde is None else ptilde, "mpmath")
    worst_res, worst_pt, rows = 0.0, 0.0, []
    with mpmath.workdps(30):
        for Av, bv in _POINTS[parity]:
            p = _printed_numbers(printed, Av, bv)
            phi = _ref_phi(p, parity) if solution is None else _phi_of_solution(solution, p)
            Pt = ptilde_of(p["mu"])
            for sv in _S:
                res, d = _main_residual(phi, mpmath.mpf(sv), Pt)
                pt_num = -(d[4] + mpmath.mpf(3) / 2 * d[1] ** 2 * d[2] + mpmath.sin(d[0])) / d[2]
                worst_res = max(worst_res, float(abs(res)))
                worst_pt = max(worst_pt, float(abs(pt_num - Pt)))
            rows.append({"A": Av, "beta": bv, "m_f": float(p["m_f"]), "m_g": float(p["m_g"]), "omega": float(p["omega"])})
    return worst_res, worst_pt, rows


_SG_NUMERIC = {}


def _sine_gordon_numeric(ansatz=None):
    """phi(s, t) = the transcribed ansatz with F = A cn, G = 1/sn: both sign conventions (cached per ansatz)."""
    ansatz = paper_ansatz() if ansatz is None else sp.sympify(ansatz)
    key = sp.srepr(ansatz)
    if key not in _SG_NUMERIC:
        _SG_NUMERIC[key] = _sine_gordon_numeric_for(ansatz)
    return _SG_NUMERIC[key]


def _ansatz_in_FG(ansatz):
    """The transcribed ansatz as a function of the values of its two factors F(s), G(t)."""
    Fs, Gt = sp.Function("F")(AA.s), sp.Function("G")(AA.t)
    fv, gv = sp.symbols("F_v G_v")
    return sp.lambdify((fv, gv), sp.sympify(ansatz).subs({Fs: fv, Gt: gv}), "mpmath")


def _sine_gordon_numeric_for(ansatz):
    out = {"phi_ss - phi_tt - sin(phi)": 0.0, "phi_tt - phi_ss - sin(phi)": 0.0, "ode_F": 0.0, "ode_G": 0.0}
    phi_of = _ansatz_in_FG(ansatz)
    hp = AA.hinged_parameters("sym")
    with mpmath.workdps(30):
        for Av, bv in _POINTS["sym"]:
            subs = {A: sp.Rational(Av), beta: sp.Rational(bv)}
            kap, mu_, lam_ = (_mp(e, subs) for e in (hp.kappa, hp.mu, hp.lam))
            om, mf, mg = _mp(sp.sqrt(hp.omega2), subs), _mp(hp.kf2, subs), _mp(hp.kg2, subs)
            Am, bm = _q(Av), _q(bv)

            def Fn(sv, Am=Am, bm=bm, mf=mf):
                return Am * mpmath.re(mpmath.ellipfun("cn", bm * sv, m=mf))

            def Gn(tv, om=om, mg=mg):
                return 1 / mpmath.re(mpmath.ellipfun("sn", om * tv, m=mg))

            def phi2(sv, tv, Fn=Fn, Gn=Gn):
                return phi_of(Fn(sv), Gn(tv))

            for sv, tv in (("0.41", "1.3"), ("-1.7", "0.66"), ("2.2", "-2.9")):
                sv, tv = mpmath.mpf(sv), mpmath.mpf(tv)
                pss = mpmath.diff(phi2, (sv, tv), (2, 0))
                ptt = mpmath.diff(phi2, (sv, tv), (0, 2))
                sphi = mpmath.sin(phi2(sv, tv))
                out["phi_ss - phi_tt - sin(phi)"] = max(out["phi_ss - phi_tt - sin(phi)"], float(abs(pss - ptt - sphi)))
                out["phi_tt - phi_ss - sin(phi)"] = max(out["phi_tt - phi_ss - sin(phi)"], float(abs(ptt - pss - sphi)))
                Fv, Gv = Fn(sv), Gn(tv)
                out["ode_F"] = max(out["ode_F"], float(abs(mpmath.diff(Fn, sv) ** 2 - (-kap * Fv**4 + mu_ * Fv**2 + lam_))))
                out["ode_G"] = max(out["ode_G"], float(abs(mpmath.diff(Gn, tv) ** 2 - (kap * Gv**4 + (mu_ - 1) * Gv**2 - lam_))))
    return out


# --- Eqs. (ansatz), (f-and-g), (P-localized), (f-and-g2) ----------------------------
@claim("ansatz", SEC, "phi(s, t) = 4 atan(F(s)/G(t)) solves the sine-Gordon equation", paper=paper_ansatz,
       mutation=perturb())
def _ansatz(ctx, paper):
    d = AA.derive_ansatz()
    sg = {key: sp.sstr(v) for key, v in d.sine_gordon.items()}
    num = _sine_gordon_numeric(paper)
    # the transcription is the ansatz the derivation's residuals are for
    same = sp.simplify(sp.sympify(paper).subs({sp.Function("F")(AA.s): AA.F, sp.Function("G")(AA.t): AA.G}) - d.phi) == 0
    exact = same and d.sine_gordon["phi_ss - phi_tt - sin(phi)"] == 0 and d.sine_gordon["phi_tt - phi_ss - sin(phi)"] != 0
    numeric = num["phi_ss - phi_tt - sin(phi)"] < _TOL30 and num["phi_tt - phi_ss - sin(phi)"] > 1e-3
    ev = {"exact_residuals_normal_form": sg, "numeric_30dps_max_abs": num,
          "convention": "phi_ss - phi_tt = sin(phi) (Lamb's u_xx - u_tt = sin u); the paper does not print the "
                        "equation; with phi_tt - phi_ss = sin(phi) the residual is -2 sin(phi)",
          "route": "jet (F, G, F', G') with F'' = -2 kappa F^3 + mu F, G'' = 2 kappa G^3 + (mu - 1) G from d/ds of "
                   "Eq. (f-and-g), then F'^2, G'^2 by the quartics; numeric: F = A cn, G = 1/sn with the derived "
                   "parameters, partial derivatives by mpmath.diff"}
    ok = exact and numeric
    return Outcome("holds" if ok else "wrong", "phi_ss - phi_tt - sin(phi) reduces to 0", ev,
                   corrected=None if ok else "the ansatz does not solve sine-Gordon")


@claim("f-and-g", SEC, "F'^2 = -kappa F^4 + mu F^2 + lambda, G'^2 = kappa G^4 + (mu - 1) G^2 - lambda", paper=paper_f_and_g,
       mutation=perturb(at=AA.G))
def _f_and_g(ctx, paper):
    same = all(sp.expand(paper[v] - AA.hypothesis_quartics()[v]) == 0 for v in (AA.F, AA.G))
    d = AA.derive_ansatz()
    num = _sine_gordon_numeric()
    ok = same and d.sine_gordon["phi_ss - phi_tt - sin(phi)"] == 0 and num["ode_F"] < _TOL30 and num["ode_G"] < _TOL30
    ev = {"transcription_equals_hypothesis": same,
          "second_derivatives": {"F''": sp.sstr(AA._jet_rules()["ddF"]), "G''": sp.sstr(AA._jet_rules()["ddG"])},
          "numeric_30dps_ode_residuals": {"F": num["ode_F"], "G": num["ode_G"]},
          "note": "sufficient for the ansatz (claim ansatz); kappa, mu, lambda arbitrary"}
    return Outcome("holds" if ok else "wrong", "with these ODEs the sine-Gordon residual is identically 0", ev,
                   corrected=None if ok else "the ODEs do not make the ansatz a solution")


@claim("P-localized", SEC, "with t = s, phi solves Eq. (main-equation) iff Ptilde = 2 - 4 mu", paper=paper_P_localized,
       mutation=perturb())
def _P_localized(ctx, paper):
    d = AA.derive_ansatz()
    exact = sp.expand(d.Ptilde - paper) == 0
    comps = {str(key): sp.sstr(sp.factor(v)) for key, v in d.main_components.items()}
    _, ps, _ = _solution_residuals("sym", ptilde=paper)
    _, pa, _ = _solution_residuals("asym", ptilde=paper)
    numeric = max(ps, pa) < _TOL30
    ev = {"exact": exact, "residual_components_(F'^i G'^j)": comps,
          "numeric_max_abs_Ptilde_from_equation_minus_2-4mu": max(ps, pa),
          "route": "model's Eq. (main-equation) in the jet with t = s, reduced modulo Eq. (f-and-g): each of the two "
                   "nonzero components is (Ptilde + 4 mu - 2) times a polynomial; numeric: Ptilde = -(phi'''' + "
                   "3/2 phi'^2 phi'' + sin phi)/phi'' by mpmath.diffs on both families, 30 digits"}
    ok = exact and numeric
    return Outcome("holds" if ok else "wrong", f"Ptilde = {sp.sstr(d.Ptilde)}", ev,
                   corrected=None if ok else f"Ptilde = {d.Ptilde}")


@claim("f-and-g2", SEC, "f'^2 = beta^-2[-kappa A^2 f^4 + mu f^2 + lambda/A^2], g'^2 = omega^-2[-lambda g^4 + (mu-1) g^2 + kappa]",
       paper=paper_f_and_g2, mutation=perturb(at=0))
def _f_and_g2(ctx, paper):
    o = AA.derive_scaled_odes()
    pf, pg = paper
    derived_f = o.fprime2.subs(o.f, _f)
    derived_g = o.gprime2.subs(o.g, _g)
    exact = sp.simplify(derived_f - pf) == 0 and sp.simplify(derived_g - pg) == 0
    rng = {**_RANGES, AA.omega: (0.1, 2.0), AA.kappa: (-1, 1), AA.mu: (-1, 1), AA.lam: (-1, 1), _f: (-1, 1), _g: (-1, 1)}
    diff = max(sample_max_diff(derived_f, pf, ranges=rng), sample_max_diff(derived_g, pg, ranges=rng))
    # Numeric from a concrete solution: f(u) = F(u/beta)/A with F = A cn(beta s | k_f^2).
    worst = 0.0
    hp = AA.hinged_parameters("sym")
    with mpmath.workdps(30):
        subs = {A: sp.Rational(1, 2), beta: sp.Rational(3, 10)}
        vals = {name: _mp(getattr(hp, name), subs) for name in ("kappa", "mu", "lam", "kf2")}
        Am, bm = mpmath.mpf(1) / 2, mpmath.mpf(3) / 10

        def fn(u):  # f(u) = F(u/beta)/A with F(s) = A cn(beta s | k_f^2)
            return mpmath.re(mpmath.ellipfun("cn", u, m=vals["kf2"]))

        for u in ("0.3", "1.7", "-2.2"):
            u = mpmath.mpf(u)
            fv = fn(u)
            rhs = (-vals["kappa"] * Am**2 * fv**4 + vals["mu"] * fv**2 + vals["lam"] / Am**2) / bm**2
            worst = max(worst, float(abs(mpmath.diff(fn, u) ** 2 - rhs)))
    ok = exact and diff < 1e-25 and worst < _TOL30
    ev = {"exact": exact, "max_rel_diff_random_points_30dps": diff, "numeric_concrete_f_30dps": worst,
          "route": "chain rule F' = A beta f'(beta s), G' = -omega g'(omega s)/g^2 substituted in Eq. (f-and-g)"}
    return Outcome("holds" if ok else "wrong", f"f'^2 = {sp.sstr(derived_f)}; g'^2 = {sp.sstr(derived_g)}", ev,
                   corrected=None if ok else f"f'^2 = {derived_f}, g'^2 = {derived_g}")


# --- Eqs. (sol-hinged-localized) and the parameters ---------------------------------
def _exact_odes(parity, printed):
    """F = A cn(beta s|k_f^2), G = 1/g(omega s|k_g^2) satisfy Eq. (f-and-g) exactly?

    Each ODE involves one (u, m) pair, so the layer's normal form decides it.
    kappa and lambda (not printed) come from the derivation; omega, k_f,
    k_g, mu are the printed ones (modulus reading: m = k^2) if ``printed``.
    """
    hp = AA.hinged_parameters(parity)
    s = AA.s
    mf, mg, om = sp.symbols("m_f_ m_g_ om_", real=True)
    g = sn if parity == "sym" else cn
    Fx, Gx = A * cn(beta * s, mf), 1 / g(om * s, mg)
    Q = AA.hypothesis_quartics()
    pr = dict(printed)
    mu_v = pr["mu"]
    vals = {AA.kappa: hp.kappa, AA.lam: hp.lam, AA.mu: mu_v}
    e1 = jacobi_reduce(sp.expand(sp.diff(Fx, s) ** 2 - Q[AA.F].subs(AA.F, Fx)))
    e2 = jacobi_reduce(sp.diff(Gx, s) ** 2 - Q[AA.G].subs(AA.G, Gx))
    kf2, kg2, omv = pr["k_f"] ** 2, pr["k_g"] ** 2, pr["omega"]
    r1 = sp.simplify(e1.subs(vals).subs(mf, kf2))
    r2 = sp.simplify(e2.subs(vals).subs({mg: kg2, om: omv}))
    return r1, r2


def _sol_outcome_data(parity, printed=None, solution=None):
    return _sol_outcome_data_for(parity, _printed(parity) if printed is None else printed, solution)


@cache
def _sol_outcome_data_for(parity, printed, solution=None):
    r1, r2 = _exact_odes(parity, printed)
    res, pt, rows = _solution_residuals_for(parity, printed, solution)
    return r1, r2, res, pt, rows


def _sol_outcome(parity, solution=None):
    """Does the (transcribed) solution, with the printed parameters, solve Eq. (main-equation)?"""
    r1, r2, res, _, rows = _sol_outcome_data(parity, solution=solution)
    exact = r1 == 0 and r2 == 0
    ok = exact and res < _TOL30
    # Parity of phi: odd (sym, h even) or even (asym, h odd).
    with mpmath.workdps(30):
        p = _printed_numbers(_printed(parity), *_POINTS[parity][0])
        phi = _ref_phi(p, parity) if solution is None else _phi_of_solution(solution, p)
        sv = mpmath.mpf("1.234")
        parity_defect = float(abs(phi(-sv) + phi(sv))) if parity == "sym" else float(abs(phi(-sv) - phi(sv)))
    ev = {"exact_ode_residuals_with_printed_parameters": [sp.sstr(r1), sp.sstr(r2)],
          "max_abs_main_equation_residual_30dps": res, "samples": rows, "s_values": list(_S),
          "phi_parity": ("odd (h even: symmetric)" if parity == "sym" else "even (h odd: antisymmetric)"),
          "parity_defect": parity_defect,
          "route": "printed omega, k_f, k_g, mu with m = k^2, derived kappa, lambda: F = A cn, G = 1/g satisfy Eq. "
                   "(f-and-g) in the normal form, hence (claims ansatz, P-localized) phi solves Eq. (main-equation) "
                   "with Ptilde = 2 - 4 mu; numeric: mpmath.diffs of mpmath.ellipfun at 30 digits"}
    return ok and parity_defect < 1e-25, ev


@claim("sol-hinged-localized-sym", SEC, "phi = 4 atan[A cn(beta s, k_f) sn(omega+ s, k_g+)] solves Eq. (main-equation)",
       paper=lambda: paper_sol("sym"), mutation=perturb())
def _sol_sym(ctx, paper):
    ok, ev = _sol_outcome("sym", paper)
    return Outcome("holds" if ok else "wrong", "solves Eq. (main-equation) with Ptilde = 2 - 4 mu", ev,
                   corrected=None if ok else "does not solve Eq. (main-equation)")


@claim("sol-hinged-localized-asym", SEC, "phi = 4 atan[A cn(beta s, k_f) cn(omega- s, k_g-)] solves Eq. (main-equation)",
       paper=lambda: paper_sol("asym"), mutation=perturb())
def _sol_asym(ctx, paper):
    ok, ev = _sol_outcome("asym", paper)
    return Outcome("holds" if ok else "wrong", "solves Eq. (main-equation) with Ptilde = 2 - 4 mu", ev,
                   corrected=None if ok else "does not solve Eq. (main-equation)")


@claim("sol-hinged-localized", SEC, "the two families (sym/asym) are exact solutions, symmetric and antisymmetric",
       paper=paper_sol_both, mutation=perturb(at="asym"))
def _sol(ctx, paper):
    a, ea = _sol_outcome("sym", paper["sym"])
    b, eb = _sol_outcome("asym", paper["asym"])
    ok = a and b
    return Outcome("holds" if ok else "wrong", "both families solve Eq. (main-equation); phi odd / even",
                   {"sym": ea, "asym": eb}, corrected=None if ok else "see the parity claims")


def _param_outcome(name, parity, printed, derived, is_modulus):
    """Compare a printed parameter with the derived one (squares for roots)."""
    if is_modulus is None:  # mu: compared directly
        exact = sp.simplify(printed - derived) == 0
        diff = sample_max_diff(printed, derived, ranges=_RANGES)
        ok = exact and diff < 1e-25
        return ok, {"exact": exact, "max_rel_diff_30dps": diff}
    sq = sp.simplify(sp.expand(printed**2) - derived) == 0
    diff = sample_max_diff(sp.expand(printed**2), derived, ranges=_RANGES)
    ev = {"printed_squared_equals_derived_square": sq, "max_rel_diff_30dps": diff,
          "derived_square": sp.sstr(sp.factor(derived))}
    if is_modulus:
        # The other reading: printed k taken as the parameter m = k^2 itself.
        as_param = sp.simplify(printed - derived) == 0
        ev["printed_read_as_parameter_m_equals_derived"] = as_param
        ev["convention"] = "right as a MODULUS (the Jacobi functions take k^2), as Eq. (jacobi); " \
                           "read as the parameter m it is wrong"
    return sq and diff < 1e-25, ev


def _with_printed(parity, printed_name, value):
    """The printed parameters of ``parity`` with the one built by ``printed_name`` replaced by ``value``."""
    key = {name: k for k, name in _PRINTED_NAMES[parity].items()}[printed_name]
    return tuple((k, value if k == key else v) for k, v in _printed(parity))


def _param_claim(name, parity, printed_name, attr, is_modulus, paper):
    hp = AA.hinged_parameters(parity)
    derived = getattr(hp, attr)
    ok, ev = _param_outcome(name, parity, paper, derived, is_modulus)
    # the numeric residual confirms an exact agreement; after a disagreement it would decide nothing
    res = _sol_outcome_data(parity, _with_printed(parity, printed_name, paper))[2] if ok else float("nan")
    ev["numeric_main_equation_residual_with_printed_parameters_30dps"] = res
    ev["route"] = ("coefficient matching of Eq. (f-and-g2) with the quartics of cn and "
                   + hp.g_kind + " (solved from the Jacobi normal form), solved for kappa, mu, lambda, omega^2, "
                   "k_f^2, k_g^2; unique solution")
    ok = ok and res < _TOL30
    label = f"{name}^2 = {sp.sstr(sp.factor(derived))}" if is_modulus is not None else f"{name} = {sp.sstr(sp.factor(derived))}"
    return ok, label, ev


def _kg_reality_note(parity):
    hp = AA.hinged_parameters(parity)
    if parity == "sym":
        return ("k_g+^2 >= 0 iff beta^2 <= A^2/(1 + A^2), and then k_f >= 1 (k_f^2 - 1 = "
                f"{sp.sstr(sp.factor(hp.kf2 - 1))}); on the fold branch at Delta = Delta_F (L/lambda = 5.5), "
                f"1 - k_f^2 = {_at_delta('5.5')[1]:.4g} > 0, so k_g+ is imaginary there (the functions stay real: "
                "sn(u | m < 0) is real)")
    return "k_g-^2 changes sign at beta^2 = A^2/(1 + A^2) as well"


def _make_param_claim(cid, statement, name, parity, printed_name, attr, is_modulus):
    @claim(cid, SEC, statement, paper=lambda: globals()[printed_name](), mutation=perturb())
    def _check(ctx, paper):
        ok, label, ev = _param_claim(name, parity, printed_name, attr, is_modulus, paper)
        if attr == "kg2":
            ev["reality"] = _kg_reality_note(parity)
        if attr == "mu":
            other = "asym" if parity == "sym" else "sym"
            ev["same_for_both_parities"] = sp.simplify(AA.hinged_parameters(other).mu - AA.hinged_parameters(parity).mu) == 0
            ok = ok and ev["same_for_both_parities"]
        if attr == "kf2":
            ev["same_for_both_parities"] = sp.simplify(AA.hinged_parameters("asym").kf2 - AA.hinged_parameters("sym").kf2) == 0
            ok = ok and ev["same_for_both_parities"]
        return Outcome("holds" if ok else "wrong", label, ev,
                       corrected=None if ok else f"derived {label}")

    return _check


_make_param_claim("om-hinged-sym", "omega+ = [1 + (1 + A^2) beta^2]^(1/2)/(1 + A^2)", "omega+", "sym", "paper_om_sym", "omega2", False)
_make_param_claim("om-hinged-asym", "omega- = [2/(1 + A^2) + beta^2 - 1]^(1/2)", "omega-", "asym", "paper_om_asym", "omega2", False)
_make_param_claim("kg-hinged-sym", "k_g+ = A [(1 + A^2)/(1 + (1 + A^2) beta^2) - 1]^(1/2)", "k_g+", "sym", "paper_kg_sym", "kg2", True)
_make_param_claim("kg-hinged-asym", "k_g- = A [(beta^2 + A^2(beta^2 - 1))/(1 - A^4 + (1 + A^2)^2 beta^2)]^(1/2)", "k_g-", "asym",
                  "paper_kg_asym", "kg2", True)
_make_param_claim("kf-hinged", "k_f = A/(1 + A^2) (1 + A^2 + beta^-2)^(1/2)", "k_f", "sym", "paper_kf", "kf2", True)
_make_param_claim("mu-hinged", "mu = (2 A^2 + (A^4 - 1) beta^2)/(1 + A^2)^2", "mu", "sym", "paper_mu", "mu", None)


@claim("parameters-hinged", SEC, "matching fixes omega, k_g, k_f, mu (and kappa, lambda) as functions of A and beta",
       paper=paper_parameters, mutation=perturb(at=("asym", "k_g")))
def _parameters(ctx, paper):
    rows, ok = {}, True
    for parity in ("sym", "asym"):
        hp = AA.hinged_parameters(parity)
        pr = dict(paper[parity])
        checks = {
            "omega^2": sp.simplify(sp.expand(pr["omega"] ** 2) - hp.omega2) == 0,
            "k_g^2": sp.simplify(sp.expand(pr["k_g"] ** 2) - hp.kg2) == 0,
            "k_f^2": sp.simplify(sp.expand(pr["k_f"] ** 2) - hp.kf2) == 0,
            "mu": sp.simplify(pr["mu"] - hp.mu) == 0,
        }
        ok &= all(checks.values())
        rows[parity] = {"printed_vs_derived (modulus reading)": checks,
                        "kappa (not printed)": sp.sstr(hp.kappa), "lambda (not printed)": sp.sstr(hp.lam),
                        "Ptilde = 2 - 4 mu": sp.sstr(hp.Ptilde)}
    # the numeric residual confirms an exact agreement; after a disagreement it would decide nothing
    res = max(_sol_outcome_data(par, tuple(paper[par].items()))[2] for par in ("sym", "asym")) if ok else float("nan")
    ok = ok and res < _TOL30
    return Outcome("holds" if ok else "wrong", "six equations, unique solution; printed four agree (k as modulus)",
                   {"by_parity": rows, "numeric_main_equation_residual_30dps": res,
                    "note": "eight parameters A, beta, omega, k_f, k_g, kappa, mu, lambda; six coefficient equations"},
                   corrected=None if ok else "see the individual parameter claims")


# --- Eq. (beta-eq) and the boundary conditions --------------------------------------
# Fold-branch samples (A, L/lambda) for the slope condition and phi''' there.
_BC_SAMPLES = [("0.1", "5.5"), ("0.15", "5.5"), ("0.3", "3.5"), ("0.2", "10.5"), ("0.05", "10.5")]


def _bc_table(beta_eq=None):
    return _bc_table_for(_printed("sym"), paper_beta_eq() if beta_eq is None else tuple(beta_eq))


@cache
def _bc_table_for(printed, beta_eq):
    """At fold roots of phi'(L/2) = 0: the printed beta-eq defect, phi' and phi''' at L/2."""
    pr = dict(printed)
    mf_, mg_ = sp.symbols("mf_ mg_", real=True)
    defect_expr = (beta_eq[0] - beta_eq[1]).subs({_kf**2: mf_, _kg**2: mg_})
    rows = []
    with mpmath.workdps(30):
        for Av, Lr in _BC_SAMPLES:
            Lf = 2 * math.pi * float(Lr)
            guess = AA.fold_root(float(Av), Lf, "sym", "float64")
            Lm = 2 * mpmath.pi * _q(Lr)
            m1 = AA.refine_root(_q(Av), Lm, guess)
            st = AA.LocalizedSolution(_q(Av), m1, "sym", "mpmath")
            # The printed parameters at this (A, beta), evaluated afresh.
            subs = {A: _sf(st.A), beta: _sf(st.beta)}
            p = {"A": st.A, "beta": st.beta, "omega": _mp(pr["omega"], subs),
                 "m_f": _mp(pr["k_f"] ** 2, subs), "m_g": _mp(pr["k_g"] ** 2, subs)}
            xv, yv = p["beta"] * Lm / 2, p["omega"] * Lm / 2
            # The printed equation, evaluated through the Jacobi layer's evalf (mpmath inside).
            dval = sp.N(defect_expr.subs({x: _sf(xv), y: _sf(yv), mf_: _sf(p["m_f"]), mg_: _sf(p["m_g"])}), 30)
            phi = _ref_phi(p, "sym")
            d = list(mpmath.diffs(phi, Lm / 2, 3))
            rows.append({"A": Av, "L/lambda": Lr, "m1_f": mpmath.nstr(m1, 12), "beta": mpmath.nstr(st.beta, 15),
                         "beta_eq_defect": float(abs(complex(dval))), "phi'(L/2)": float(d[1]),
                         "phi'''(L/2)": float(d[3]), "phi'''_closed_form": float(st.dphi(Lm / 2, 3)),
                         "h(L/2)/h(0)": float(st.h_ratio(Lm))})
    return rows


@claim("beta-eq", SEC, "dn(x) sn(x) sn(y)/(cn(x) cn(y) dn(y)) = y/x, x = beta L/2, y = omega+ L/2 (phi'(L/2) = 0)",
       paper=paper_beta_eq, mutation=perturb(at=1))
def _beta_eq(ctx, paper):
    sc = AA.slope_condition("sym")
    lhs_p, rhs_p = paper
    lhs_p = lhs_p.subs({_kf**2: AA.m_f, _kg**2: AA.m_g})
    exact_lhs = jacobi_reduce(sc["lhs"] - lhs_p) == 0
    exact_rhs = sp.simplify(rhs_p - y / x) == 0
    # The printed equation times x cn(x) cn(y) dn(y) is minus L/2 r'(L/2)/A.
    prod = jacobi_reduce(sp.expand((lhs_p - rhs_p) * x * cn(x, AA.m_f) * cn(y, AA.m_g) * dn(y, AA.m_g)))
    ratio = sp.simplify(prod / jacobi_reduce(sc["at_end"]))
    rows = _bc_table(paper)
    worst_eq = max(r["beta_eq_defect"] for r in rows)
    worst_slope = max(abs(r["phi'(L/2)"]) for r in rows)
    asym = AA.slope_condition("asym")
    ok = exact_lhs and exact_rhs and ratio == -1 and worst_eq < _TOL30 and worst_slope < _TOL30
    ev = {"derived_condition": f"{sp.sstr(sc['at_end'])} = 0  (L/2 r'(L/2)/A)",
          "exact_equivalence_ratio": sp.sstr(ratio),
          "numeric_at_fold_roots_30dps": {"max_beta_eq_defect": worst_eq, "max_abs_phi'(L/2)_mpmath_diff": worst_slope},
          "antisymmetric_analogue (not printed)": f"{sp.sstr(asym['lhs'])} = y/x",
          "note": "no typo: phi' = 4 r'/(1 + r^2), r = A cn(beta s) sn(omega s); r' = A[-beta sn dn sn + omega cn cn dn]"}
    return Outcome("holds" if ok else "wrong", f"{sp.sstr(sc['lhs'])} = y/x", ev,
                   corrected=None if ok else f"{sc['lhs']} = y/x")


def _node_values_zero(parity):
    """phi'(L/2), phi'''(L/2) when both factors of r vanish at L/2 (exact)."""
    phi = AA.localized_phi(parity)
    d1, d3 = sp.diff(phi, AA.s), sp.diff(phi, AA.s, 3)
    out = []
    for sx in (1, -1):
        for cy in (1, -1):
            X, Y = AA.beta * AA.s, AA.omega * AA.s
            if parity == "sym":  # cn(x) = 0, sn(y) = 0
                rep = {cn(X, AA.m_f): 0, sn(X, AA.m_f): sx, dn(X, AA.m_f): sp.sqrt(1 - AA.m_f),
                       sn(Y, AA.m_g): 0, cn(Y, AA.m_g): cy, dn(Y, AA.m_g): 1}
            else:  # cn(x) = 0, cn(y) = 0
                rep = {cn(X, AA.m_f): 0, sn(X, AA.m_f): sx, dn(X, AA.m_f): sp.sqrt(1 - AA.m_f),
                       cn(Y, AA.m_g): 0, sn(Y, AA.m_g): cy, dn(Y, AA.m_g): sp.sqrt(1 - AA.m_g)}
            out.append((sp.simplify(d1.xreplace(rep)), sp.simplify(d3.xreplace(rep))))
    return all(a == 0 and b == 0 for a, b in out)


@cache
def _counterexample(Lr, parity="sym"):
    """A doubly hinged exact solution at L/lambda = Lr (30 digits), two routes.

    Route 1: Newton on (phi'(L/2), h(L/2)) = 0 in (A, m1_f).  Route 2: the
    node conditions beta L/2 = K(k_f), omega L/2 = 2j K(k_g) (sym; for asym
    (2j + 1) K(k_g)), for which r = A cn sn has a double zero at L/2.  Start:
    beta ~ A/sqrt(1 + A^2), omega ~ 1/sqrt(1 + A^2) = (N - 1)/N (L = N pi),
    1 - k_f^2 ~ 16 exp(-beta L).
    """
    with mpmath.workdps(30):
        Lm = 2 * mpmath.pi * mpmath.mpf(Lr)
        N = round(2 * float(Lr))
        a0 = mpmath.sqrt(mpmath.mpf(N) ** 2 / (N - 1) ** 2 - 1)
        b0 = a0 / mpmath.sqrt(1 + a0**2)
        m10 = 16 * mpmath.exp(-b0 * Lm)
        a1, m11 = AA.doubly_hinged(Lm, a0, m10, parity)
        j = N - 1  # omega L/2 = (N - 1) pi/2 = j K(k_g) with K -> pi/2

        def nodes(a, m1):
            st = AA.LocalizedSolution(a, m1, parity, "mpmath")
            return [st.beta * Lm / 2 - mpmath_ellipk(m1=m1) if m1 > 0 else mpmath.mpf(1),
                    st.omega * Lm / 2 - j * mpmath.ellipk(st.m_g)]

        a2, m12 = mpmath.findroot(nodes, (a0, m10))
        node_digits = -mpmath.log10(max(abs(a2 - a1) / a1, abs(m12 - m11) / m11) + mpmath.mpf(10) ** -40)
        st = AA.LocalizedSolution(a1, m11, parity, "mpmath")
        p = {"A": st.A, "beta": st.beta, "omega": st.omega, "m_f": st.m_f, "m_g": st.m_g}
        d = list(mpmath.diffs(_ref_phi(p, parity), Lm / 2, 3))
        h0 = st.h(0 * Lm)
        # h(L/2) - h(0) by quadrature of sin(phi): the level of h is that of Eq. (elastica-hydro).
        quad = mpmath.quad(lambda sv: mpmath.sin(4 * mpmath.atan(st.r(sv))), [0, Lm / 4, Lm / 2])
        out = {"A_12": mpmath.nstr(a1, 12), "beta_12": mpmath.nstr(st.beta, 12), "m1_f_12": mpmath.nstr(m11, 6),
               "L/lambda": Lr, "A": mpmath.nstr(a1, 20), "m1_f": mpmath.nstr(m11, 20), "beta": mpmath.nstr(st.beta, 20),
               "omega": mpmath.nstr(st.omega, 20), "Delta/lambda": mpmath.nstr(st.delta(Lm) / (2 * mpmath.pi), 12),
               "phi'(L/2)": float(d[1]), "phi'''(L/2)": float(d[3]), "phi(L/2)": float(d[0]),
               "h(0)": float(h0), "h(L/2)_closed_form": float(st.h(Lm / 2)),
               "h(0) + int_0^{L/2} sin(phi)": float(h0 + quad),
               "node_route_agrees_digits": float(node_digits)}
    return out


@claim("text:appA-bc-impossible", SEC,
       "phi'(L/2) and phi'''(L/2) cannot vanish simultaneously for the same beta: both hinged conditions cannot be met",
       kind="text", paper=paper_bc_impossible, corrected=corrected_bc_impossible,
       mutation=negate(at="generic_fold_root_doubly_hinged"))
def _bc_impossible(ctx, paper):
    rows = _bc_table()
    generic_nonzero = all(abs(r["phi'''(L/2)"]) > 1e-6 for r in rows)
    exact_nodes = _node_values_zero("sym") and _node_values_zero("asym")
    ce = [_counterexample("5.5")]
    ce_ok = all(abs(c["phi'(L/2)"]) < _TOL30 and abs(c["phi'''(L/2)"]) < _TOL30 and abs(c["h(0) + int_0^{L/2} sin(phi)"]) < _TOL30
                and c["node_route_agrees_digits"] > 25 for c in ce)
    ev = {"generic_fold_roots_30dps": rows,
          "exact_mechanism": "if cn(beta L/2 | k_f^2) = 0 and sn(omega+ L/2 | k_g^2) = 0 (asym: cn(omega- L/2) = 0), "
                             "r = A cn sn has a double zero at L/2 and phi' = phi''' = 0 there for any A, beta "
                             f"(verified in the normal form: {exact_nodes})",
          "counterexamples_30dps": ce,
          "first_zero_on_fold_branch_A_estimate": {
              Lr: round(math.sqrt(N**2 / (N - 1) ** 2 - 1), 4) for Lr, N in (("3.5", 7), ("5.5", 11), ("10.5", 21))},
          "estimate": "omega ~ 1/sqrt(1 + A^2) = (N - 1)/N for L = N lambda/2 (y = (N - 1) pi/2); tests converge "
                      "all three and an antisymmetric one"}
    derived = {"doubly_hinged_solutions_exist": bool(exact_nodes and ce_ok),
               "generic_fold_root_doubly_hinged": not generic_nonzero}
    ev["derived"], ev["printed"] = derived, dict(paper)
    if derived == dict(paper):
        return Outcome("holds", "the third derivative of phi is nonzero at the generic fold root; doubly hinged solutions "
                       + ("exist at isolated amplitudes" if derived["doubly_hinged_solutions_exist"] else "do not exist"), ev)
    if generic_nonzero and exact_nodes and ce_ok:
        c = ce[0]
        return Outcome("wrong", "phi''' != 0 at the beta of Eq. (beta-eq) for generic A, but both vanish on a discrete set of A",
                       ev,
                       corrected=("For given (A, L) the beta of Eq. (beta-eq) generically leaves phi'''(L/2) = -h(L/2) != 0, "
                                  "but both hinged conditions hold exactly whenever beta L/2 = (2p+1) K(k_f) and "
                                  "omega+ L/2 = 2j K(k_g+) (then phi = phi' = phi''' = 0 at +-L/2); on the fold branch this "
                                  f"happens at discrete amplitudes, e.g. L/lambda = 5.5: A = {c['A_12']}, beta = "
                                  f"{c['beta_12']}, 1 - k_f^2 = {c['m1_f_12']}, Delta/lambda = {c['Delta/lambda'][:8]}"))
    if generic_nonzero and not ce_ok:
        return Outcome("holds", "phi''' != 0 at every sampled root", ev)
    return Outcome("wrong", "phi''' vanishes at a sampled root", ev, corrected="see the table")


# --- Fig. 8 ---------------------------------------------------------------------------
# L/lambda = 3.5, 5.5, 10.5: the lengths of Figs. 2, 9 and 3-4 (odd N = 2L/lambda, symmetric).
_FIG_L = ("3.5", "5.5", "10.5")
# Longer sheets for the large-L behaviour of the 0.279 law.
_LAW_L = ("3.5", "5.5", "10.5", "20.5", "40.5")
# Amplitudes along the fold branch for the curves; beyond A ~ 0.5 the branch
# approaches its first doubly hinged zero (text:appA-bc-impossible).
# Geometric spacing: the curves vary fastest at small A (small Delta).
_FIG_A = tuple(float(a) for a in np.geomspace(0.006, 0.42, 18))


@cache
def _fig_curve(Lr):
    L = 2 * math.pi * float(Lr)
    pts = []
    for a in _FIG_A:
        m1 = AA.fold_root(a, L, "sym", "float64")
        st = AA.LocalizedSolution(a, m1, "sym", "float64")
        pts.append((a, st.delta(L) / (2 * math.pi), st.h_ratio(L)))
    return pts


@cache
def _at_delta(Lr, delta_over_lambda=None):
    """(A, m1_f, h(L/2)/h(0)) at Delta = Delta_F (default) or the given Delta/lambda (float64)."""
    L = 2 * math.pi * float(Lr)
    D = AA.delta_F(L) if delta_over_lambda is None else 2 * math.pi * float(delta_over_lambda)
    a, m1 = AA.fold_at_delta(L, D)
    return a, m1, AA.LocalizedSolution(a, m1, "sym", "float64").h_ratio(L)


@cache
def _certify_5p5():
    """The L/lambda = 5.5 point at Delta_F recomputed at 30 digits from the float64 A."""
    a, m1, hr = _at_delta("5.5")
    with mpmath.workdps(30):
        Lm = 2 * mpmath.pi * mpmath.mpf("5.5")
        m1m = AA.refine_root(a, Lm, m1)
        st = AA.LocalizedSolution(a, m1m, "sym", "mpmath")
        # Uniform panels of length ~pi (not the solution's own break points).
        n = int(mpmath.ceil(Lm / (2 * mpmath.pi)))
        D, err = mpmath.quad(lambda sv: 8 * st.r(sv) ** 2 / (1 + st.r(sv) ** 2) ** 2,
                             [Lm / 2 * j / n for j in range(n + 1)], error=True)
        D = 2 * D
        hr_m = st.h_ratio(Lm)
        h_quad = st.h(0 * Lm) + mpmath.quad(lambda sv: mpmath.sin(4 * mpmath.atan(st.r(sv))), [0, Lm / 4, Lm / 2])
        return {"A": a, "m1_f_float64": m1, "m1_f_30dps": mpmath.nstr(m1m, 20),
                "Delta_minus_Delta_F_30dps": float(D - 4 * mpmath.pi**2 / Lm), "quad_error": float(err),
                "h_ratio_float64": hr, "h_ratio_30dps": mpmath.nstr(hr_m, 20),
                "h(L/2)_closed_minus_quadrature": float(st.h(Lm / 2) - h_quad)}


def _plot_fig08(ctx, name="fig08_boundary_height.png"):
    plt = ctx.pyplot()
    if plt is None:
        return None
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for Lr in _FIG_L:
        pts = _fig_curve(Lr)
        ax.plot([p[1] for p in pts], [abs(p[2]) for p in pts], "-", label=f"L/lambda = {Lr}")
        hr = _at_delta(Lr)[2]
        ax.plot([1 / float(Lr)], [abs(hr)], "o", color="k")
    xs = np.linspace(0, 0.35, 10)
    ax.plot(xs, 0.279 * xs, "k:", label=r"$0.279\,\Delta_F/\lambda$ (paper)")
    ax.set_xlabel(r"$\Delta/\lambda$")
    ax.set_ylabel(r"$|h(\pm L/2)/h(0)|$")
    ax.set_title("exact symmetric solution, fold branch")
    ax.legend(fontsize=8)
    return ctx.save_figure(fig, name)


@claim("fig08", SEC, "h(+-L/2)/h(0) of the symmetric exact solution against Delta/lambda; dots at Delta_F/lambda", kind="caption",
       paper=paper_fig08, mutation=negate(at="with_L"))
def _fig08(ctx, paper):
    dots_at = sp.lambdify(_r, paper["Delta_F/lambda"])
    _, rel, _ = paper["with_L"]
    curves = {Lr: [{"A": round(a, 4), "Delta/lambda": round(d, 6), "h(L/2)/h(0)": float(f"{h:.6g}")} for a, d, h in _fig_curve(Lr)]
              for Lr in _FIG_L}
    # the dots: the solution at the transcribed Delta_F/lambda (the float64 solve at that displacement)
    dots = {}
    for Lr in _FIG_L:
        at = float(dots_at(float(Lr)))
        is_DF = abs(at - AA.delta_F(2 * math.pi * float(Lr)) / (2 * math.pi)) < 1e-12
        dots[Lr] = {"Delta_F/lambda": at, "h(L/2)/h(0)": _at_delta(Lr)[2] if is_DF else _at_delta(Lr, repr(at))[2],
                    "_is_Delta_F": is_DF}
    dots_are_DF = all(d.pop("_is_Delta_F") for d in dots.values())
    finite = all(abs(p["h(L/2)/h(0)"]) > 1e-4 for Lr in _FIG_L for p in curves[Lr]
                 if p["Delta/lambda"] <= dots[Lr]["Delta_F/lambda"]) == paper["finite_below_Delta_F"]
    # "h(+-L/2)/h(0) decreases as L increases": at the dots and at fixed Delta/lambda.
    # Delta/lambda = 0.08 lies below every Delta_F/lambda = lambda/L of the three lengths.
    fixed = {dl: {Lr: _at_delta(Lr, dl)[2] for Lr in _FIG_L} for dl in ("0.08",)}
    dec_dots = all(relation_holds(abs(dots[b]["h(L/2)/h(0)"]), rel, abs(dots[a]["h(L/2)/h(0)"]))
                   for a, b in itertools.pairwise(_FIG_L))
    dec_fixed = all(relation_holds(abs(v[b]), rel, abs(v[a])) for v in fixed.values() for a, b in itertools.pairwise(_FIG_L))
    cert = _certify_5p5()
    cert_ok = abs(cert["Delta_minus_Delta_F_30dps"]) < 1e-10 and abs(float(cert["h_ratio_30dps"]) - cert["h_ratio_float64"]) < 1e-10 \
        and abs(cert["h(L/2)_closed_minus_quadrature"]) < _TOL30
    ev = {"curves": curves, "dots": dots, "fixed_Delta": fixed, "certificate_L5.5_30dps": cert,
          "h_level": "h of Eq. (elastica-hydro), h = -(phi''' + (phi'^2/2 + Ptilde) phi'), the antiderivative of "
                     "sin(phi) for which Eqs. (elastica-hydro) and (eq-motion2) hold (checked: h(L/2) = h(0) + "
                     "int_0^{L/2} sin(phi)); Eq. (param-eq-h)'s h, which starts at 0 at -L/2, would give "
                     "h(L/2) = 0 by parity and no curve",
          "branch": "root of Eq. (beta-eq) nearest to k_f = 1 (single central fold); Delta(A) increases along it",
          "sign_of_h(L/2)/h(0)_at_dots": {Lr: int(np.sign(dots[Lr]["h(L/2)/h(0)"])) for Lr in _FIG_L},
          "note": "the image is not in the source (empty includegraphics): the caption's statements are checked; "
                  "the 0.279 law is the claim text:fig08-0.279"}
    plot = _plot_fig08(ctx)
    if plot:
        ev["plot"] = plot
    ok = dots_are_DF and finite and dec_dots and dec_fixed and cert_ok
    ev["finite_below_Delta_F"], ev["decreases_with_L_at_dots"], ev["decreases_with_L_at_fixed_Delta"] = finite, dec_dots, dec_fixed
    ev["dots_at_Delta_F"] = dots_are_DF
    return Outcome("holds" if ok else "wrong", "curves reproduced; finite boundary height, decreasing with L", ev,
                   corrected=None if ok else "see the curves")


@claim("text:fig08-0.279", SEC, "the wrinkle region is delimited by h(+-L/2)/h(0) = 0.279 Delta_F/lambda = 0.279 lambda/L",
       kind="caption", paper=paper_fig08_law, corrected=corrected_fig08_law, mutation=scale(0.05, at="c"))
def _fig08_law(ctx, paper):
    rows = {}
    for Lr in _LAW_L:
        a, m1, hr = _at_delta(Lr)
        rows[Lr] = {"A": a, "1-k_f^2": m1, "h(L/2)/h(0)": hr, "c = h(L/2)/h(0) L/lambda": hr * float(Lr)}
    cs = [abs(r["c = h(L/2)/h(0) L/lambda"]) for r in rows.values()]
    fig_cs = [abs(rows[Lr]["c = h(L/2)/h(0) L/lambda"]) for Lr in _FIG_L]
    dev = max(abs(c / paper["c"] - 1) for c in fig_cs)
    signs = {Lr: int(np.sign(rows[Lr]["h(L/2)/h(0)"])) for Lr in _LAW_L}
    pattern = all(signs[Lr] == (-1) ** ((round(2 * float(Lr)) - 1) // 2) for Lr in _LAW_L)
    cert = _certify_5p5()
    ev = {"by_length": rows, "max_rel_deviation_of_|c|_from_0.279_at_L/lambda=3.5,5.5,10.5": dev,
          "large_L": f"|c| = {cs[-2]:.5f} (20.5), {cs[-1]:.5f} (40.5)",
          "sign_pattern_(-1)^((N-1)/2)": pattern, "certificate_L5.5_30dps": cert,
          "route": "Delta(A) = Delta_F = 4 pi^2/L solved on the fold branch (float64 Brent on A, Gauss-Legendre "
                   "quadrature of 8 r^2/(1 + r^2)^2); L/lambda = 5.5 recomputed at 30 digits"}
    # 1 %: the law is read off a figure over three lengths; the deviation itself is reported
    mag_ok = dev < 0.01 and abs(float(cert["h_ratio_30dps"]) - cert["h_ratio_float64"]) < 1e-10
    sign_rule = sp.sympify(paper["sign"])
    as_printed = all(signs[Lr] == sp.sympify(sign_rule.subs(_N, round(2 * float(Lr)))) for Lr in _LAW_L)
    ev["printed_sign_rule"] = sp.sstr(sign_rule)
    if mag_ok and as_printed:
        return Outcome("holds", "h(+-L/2)/h(0) at Delta_F = c lambda/L with the transcribed sign, c = "
                       + ", ".join(f"{c:.4f}" for c in cs), ev)
    if mag_ok and pattern:
        return Outcome("holds-with-correction", "|h(+-L/2)/h(0)| at Delta_F = c lambda/L, c = "
                       + ", ".join(f"{c:.4f}" for c in cs) + " for L/lambda = " + ", ".join(_LAW_L), ev,
                       corrected=("|h(+-L/2)/h(0)| = c lambda/L at Delta = Delta_F, with c = "
                                  f"{fig_cs[0]:.4f}, {fig_cs[1]:.4f}, {fig_cs[2]:.4f} for L/lambda = 3.5, 5.5, 10.5 "
                                  f"(c -> {cs[-1]:.3f} as L grows): 0.279 is right to {100 * dev:.1f}% in magnitude; the "
                                  "ratio itself is negative for L/lambda = 3.5 and 5.5 (sign (-1)^((N-1)/2), L = N lambda/2)"))
    return Outcome("wrong", "c = " + ", ".join(f"{c:.4f}" for c in cs), ev,
                   corrected="|h(L/2)/h(0)| L/lambda at Delta_F = " + ", ".join(f"{c:.4f}" for c in cs))
