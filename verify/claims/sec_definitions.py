"""Definitions of Sec. II and the scaling argument of Appendix C.

A definition cannot be false, but it can be inconsistent with the rest of the
paper; each check here tests that consistency by an independent numeric
route on the exact periodic branch (mpmath quadrature and numerical
differentiation, :mod:`verify.references.periodic`).  Appendix C's constants
are fitted from the toolkit's own leading-order energies.
"""

from __future__ import annotations

from functools import lru_cache

import mpmath
import sympy as sp

from asymptotics import periodic as PB

from ..references import periodic as R
from .base import Outcome, claim, perturb

SEC = "sec_system"
_phi = sp.Symbol("phi", real=True)  # the tangent angle at one point, for the transcribed integrands


# --- transcriptions ---------------------------------------------------------------
def paper_delta_phi():
    """Eq. (delta-phi): the integrand of Delta = int (1 - cos phi) ds."""
    return 1 - sp.cos(_phi)


def paper_x():
    """Eq. (param-eq-x): the integrand of x(s) = int cos(phi) ds'."""
    return sp.cos(_phi)


def paper_h():
    """Eq. (param-eq-h): the integrand of h(s) = int sin(phi) ds'."""
    return sp.sin(_phi)


def paper_xh():
    """Eq. (param-eq-xh): both integrands."""
    return {"x": paper_x(), "h": paper_h()}


_E, _D = sp.symbols("E Delta")


def paper_def_g():
    """The definition of G in Sec. II: G = E - P Delta."""
    from asymptotics.model import P

    return _E - P * _D


def paper_scaling_ratio():
    """Appendix C: the prefactor b/d of Delta_F = (b/d) lambda^2/L is 1."""
    return sp.Integer(1)


def _state(k, N=7):
    return R.PeriodicState(mpmath.mpf(k), N * mpmath.pi, N)


def _energy_and_delta(k, N=7, delta_integrand=None):
    """E and Delta of the periodic branch (L = N pi, n = N) by one ODE integration.

    h' = sin(phi), E' = (phi'^2 + h^2 cos phi)/2, Delta' = 2 sin^2(phi/2) from
    s = -L/2, with phi = 2 asin(k sn(q s | k^2)) from SciPy (accurate at these
    small k) and phi' by a fourth-order central difference (step 1e-3: truncation
    ~1e-12, rounding ~1e-13).  Nothing here comes from the symbolic side.
    """
    import numpy as np
    from scipy.integrate import solve_ivp
    from scipy.special import ellipj, ellipk

    L = N * np.pi
    q = 2 * N * ellipk(k * k) / L
    if delta_integrand is None:
        d_of = lambda p: 2 * np.sin(p / 2) ** 2  # noqa: E731  (1 - cos phi without cancellation)
    else:
        d_of = sp.lambdify(_phi, delta_integrand, "numpy")

    def phi(s):
        return 2 * np.arcsin(k * ellipj(q * s, k * k)[0])

    def dphi(s, d=1e-3):
        return (-phi(s + 2 * d) + 8 * phi(s + d) - 8 * phi(s - d) + phi(s - 2 * d)) / (12 * d)

    def rhs(s, y):
        p = phi(s)
        return [np.sin(p), (dphi(s) ** 2 + y[0] ** 2 * np.cos(p)) / 2, d_of(p)]

    sol = solve_ivp(rhs, (-L / 2, L / 2), [0.0, 0.0, 0.0], method="DOP853", rtol=1e-12, atol=1e-14)
    return sol.y[1, -1], sol.y[2, -1]


@lru_cache(maxsize=None)
def _energy_and_delta_cached(k, integrand_key):
    return _energy_and_delta(k, delta_integrand=sp.sympify(integrand_key))


@claim("delta-phi", SEC, "Delta = int (1 - cos phi) ds, related to the load by P = dE/dDelta", kind="definition",
       paper=paper_delta_phi, mutation=perturb())
def _delta_phi(ctx, paper):
    # P = dE/dDelta along the periodic branch: dE/dk / dDelta/dk by central differences
    # (step 1e-4: truncation ~1e-8 relative, the ODE's 1e-12 divided by the step ~1e-8),
    # against P from Eq. (P-hinged) with numerical derivatives at 20 digits.
    rows = {}
    for k in (0.15, 0.3):
        dk = 1e-4
        # the transcribed integrand, rewritten 2 sin^2(phi/2) where it is 1 - cos(phi) (no cancellation)
        key = sp.srepr(sp.sympify(paper).subs(1 - sp.cos(_phi), 2 * sp.sin(_phi / 2) ** 2))
        (E1, D1), (E2, D2) = _energy_and_delta_cached(k + dk, key), _energy_and_delta_cached(k - dk, key)
        with mpmath.workdps(20):
            P = float(R.load_hinged(_state(k)))
        ratio = (E1 - E2) / (D1 - D2)
        # Delta is the approach of the ends: L - (x(L/2) - x(-L/2)), x' = cos(phi) (mpmath quadrature);
        # without it a constant added to the integrand would pass, since P = dE/dDelta sees only dDelta
        with mpmath.workdps(20):
            st = _state(k)
            span = mpmath.quad(lambda t: mpmath.cos(st.phi(t)), [-st.L / 2 + j * st.L / st.n for j in range(st.n + 1)])
            approach = float(st.L - span)
        D0 = _energy_and_delta_cached(k, key)[1]
        rows[str(k)] = {"dE/dDelta": ratio, "P_hinged": P, "rel_diff": abs(ratio / P - 1),
                        "Delta": D0, "L - x-span": approach, "Delta_rel_diff": abs(D0 / approach - 1)}
    # 1e-9: the ODE's rtol 1e-12 and the fourth-order difference for phi' (~1e-12) leave 3 digits of margin
    ok = all(r["rel_diff"] < 1e-6 and r["Delta_rel_diff"] < 1e-9 for r in rows.values())
    return Outcome("holds" if ok else "wrong", "dE/dDelta = P on the periodic branch (L = 7 pi, n = 7); Delta = L - x-span",
                   {"by_k": rows, "route": "E and Delta by one ODE integration, central difference in k; P from Eq. (P-hinged); "
                                           "the span of x by mpmath quadrature of cos(phi)"},
                   corrected=None if ok else "dE/dDelta differs from P, or Delta is not the approach of the ends")


def _x_end_check(integrand):
    f = sp.lambdify(_phi, integrand, "mpmath")
    with mpmath.workdps(20):
        st = _state("0.3")
        nodes = [-st.L / 2 + j * st.L / st.n for j in range(st.n + 1)]
        x_span = mpmath.quad(lambda s: f(st.phi(s)), nodes)
        return float(abs(x_span - (st.L - R.delta_quadrature(st))))


@claim("param-eq-x", SEC, "x(s) = int_{-L/2}^s cos(phi) ds'", kind="definition", paper=paper_x, mutation=perturb())
def _param_x(ctx, paper):
    err = _x_end_check(paper)
    ok = err < 1e-15
    return Outcome("holds" if ok else "wrong", "x(L/2) - x(-L/2) = L - Delta", {"abs_diff": err, "at": "k = 0.3, L = 7 pi"},
                   corrected=None if ok else "inconsistent with Eq. (delta-phi)")


@claim("param-eq-h", SEC, "h(s) = int_{-L/2}^s sin(phi) ds'", kind="definition", paper=paper_h, mutation=perturb())
def _param_h(ctx, paper):
    b = ctx.periodic
    f = sp.lambdify(_phi, paper, "mpmath")
    with mpmath.workdps(20):
        st = _state("0.3")
        F = b.h_antiderivative
        sv = mpmath.mpf("2.2")
        val = lambda uu: mpmath.mpf(str(sp.N(F.subs({PB.k: sp.Float("0.3", 25), PB.q: sp.Float(str(st.q), 25), PB.u: sp.Float(str(uu), 25)}), 22)))  # noqa: E731
        closed = val(st.q * sv) - val(-st.q * st.L / 2)
        # the quadrature of Eq. (param-eq-h) with the transcribed integrand, split at the half periods
        pts = [xx for xx in [-st.L / 2 + j * st.L / st.n for j in range(st.n + 1)] if xx < sv] + [sv]
        err = float(abs(closed - mpmath.quad(lambda t: f(st.phi(t)), pts)))
    ok = err < 1e-15
    return Outcome("holds" if ok else "wrong", "h(s) by quadrature equals the derived antiderivative (Sec. III)",
                   {"abs_diff": err, "note": "with the sign of the derived profile; see profile-period"},
                   corrected=None if ok else "inconsistent")


@claim("param-eq-xh", SEC, "the sheet's shape (x(s), h(s)) from the tangent angle", kind="definition",
       paper=paper_xh, mutation=perturb(at="h"))
def _param_xh(ctx, paper):
    a, b = _param_x(ctx, paper["x"]), _param_h(ctx, paper["h"])
    ok = a.verdict == b.verdict == "holds"
    return Outcome("holds" if ok else "wrong", "see param-eq-x, param-eq-h", {"x": a.evidence, "h": b.evidence},
                   corrected=None if ok else "see parts")


@claim("def-g", SEC, "G = E - P Delta, minimised at given load P", kind="definition", paper=paper_def_g,
       mutation=perturb())
def _def_g(ctx, paper):
    # At fixed profile dG/dP = -Delta: with P = 2 - sigma eps^2 the multiple-scale
    # expansions must satisfy dG_n/dsigma = Delta_(n-2) order by order (exactly);
    # and the wrinkle threshold P_W = 2 is where G's quadratic part vanishes.  The
    # density of G is built from the transcription with the model's E and Delta densities.
    from asymptotics import model as M
    from asymptotics import multiscale as MS

    md = M.derive()
    dens = sp.sympify(paper).subs({_E: md.energy_h, _D: md.delta_h})
    sigma = sp.Symbol("sigma", positive=True)
    ansatz = MS.Ansatz.general(1, 3)
    ex_g = MS.expand(density=dens, ansatz=ansatz, order=6, load=2 - sigma * MS.eps**2)
    ex_d = MS.expand(density=MS.delta_density(), ansatz=ansatz, order=4)
    residual = {n: str(sp.expand(sp.diff(ex_g.raw[n], sigma) - ex_d.raw[n - 2])) for n in (2, 4, 6)}
    g2 = sp.expand(MS.expand(density=dens, ansatz=MS.Ansatz.default(1), order=2).g[2])
    ok = all(v == "0" for v in residual.values()) and g2 == 0
    return Outcome("holds" if ok else "wrong", "dG_n/dsigma = Delta_(n-2), n = 2, 4, 6, P = 2 - sigma eps^2",
                   {"residual_by_order": residual, "ansatz": "harmonics 0..3, first order in eps",
                    "G_0_of_eps_cos(s)_H_1_at_P_W=2": sp.sstr(g2)},
                   corrected=None if ok else "energy identity fails")


# --- Appendix C -----------------------------------------------------------------------------
@claim("text:scaling-prefactor", "scaling", "the scaling prefactor b/d of Delta_F = (b/d) lambda^2/L is exactly 1", kind="text",
       paper=paper_scaling_ratio, mutation=perturb(), corrected=12 / sp.pi**2)
def _scaling(ctx, paper):
    lam = 2 * sp.pi
    D, L = sp.symbols("Delta L", positive=True)
    # Wrinkle energy from the exact periodic branch: E = int P dDelta with P = 2 - 2 Delta/L + O(Delta^2/L^2)
    ser = PB.series_in_delta(2)["P"]
    P_w = ser.subs(PB.delta_ratio, D / L)
    E_w = sp.integrate(sp.expand(P_w), (D, 0, D))
    # Fold energy of the infinite sheet, E = int P dDelta with P = 2 - Delta^2/16 (the exact
    # infinite-sheet law, derived in the fold-branch checks as the m -> 1 limit, p-infinite)
    E_f = sp.integrate(2 - D**2 / 16, (D, 0, D))
    # Appendix C's forms: E_W = lam^3 [a D/lam - b (lam/L)(D/lam)^2], E_F = lam^3 [c D/lam - d (D/lam)^3]
    a = sp.expand(E_w).coeff(D, 1) / lam**2
    b = -sp.expand(E_w).coeff(D, 2) * L / lam**2
    c = sp.expand(E_f).coeff(D, 1) / lam**2
    d = -sp.expand(E_f).coeff(D, 3)
    ratio = sp.simplify(b / d)
    crossing = [r for r in sp.solve(sp.Eq(E_w.subs(D, D) - E_f, 0).subs(D, D), D) if r != 0]
    ev = {"a": str(a), "b": str(b), "c": str(c), "d": str(d), "a=c": sp.simplify(a - c) == 0,
          "b/d": str(ratio), "b/d_numeric": float(ratio),
          "energy_crossing_Delta": [str(sp.simplify(r)) for r in crossing],
          "note": "the crossing of the wrinkle energy with the infinite-sheet fold energy is the earlier 48/L estimate"}
    ev["printed_b/d"] = sp.sstr(paper)
    if sp.simplify(ratio - paper) == 0:
        return Outcome("holds", f"b/d = {ratio}", ev)
    return Outcome("wrong", f"b/d = {ratio} = {float(ratio):.4f}", ev,
                   corrected=f"With the toolkit's leading-order energies (wrinkles E = 2 Delta - Delta^2/L, infinite-sheet "
                             f"fold E = 2 Delta - Delta^3/48) the scaling argument gives a = c and b/d = {ratio} "
                             f"= {float(ratio):.3f}, i.e. Delta_F = 48/L, the earlier estimate the paper corrects; the exact "
                             "lambda^2/L comes from the weakly localized fold of the finite sheet, which the scaling "
                             "forms do not describe, so b/d = 1 is an identification, not a result")
