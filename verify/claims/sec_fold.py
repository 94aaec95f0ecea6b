"""Claims of Sec. IV A (the multiple-scale construction of the fold) and the Conclusion's next order.

The paper's printed expressions are transcribed in the ``paper_*`` builders;
the checks compare them with what :mod:`asymptotics.multiscale` derives from
the model's density alone (exactly, and at random points through
:func:`verify.claims.compare.compare`), and with numbers computed by routes
that share nothing with the engine:

* :func:`full_G` - the full G = E - P Delta of an explicit profile by the
  trapezoidal rule over one period L = N pi (N odd) of the exact integrand
  (the density is L-periodic and analytic, so the rule converges
  geometrically; each value is certified by a second, finer rule);
* :func:`verify.references.stability.null_mode` - the wrinkle-to-fold threshold of the full
  problem: the load at which the second variation of G about the exact
  periodic wrinkle of Sec. III (h = -(2k/q) cn(q s), q = 2K/pi at L = N pi)
  acquires a null vector with hinged ends, by shooting the linearised
  Euler-Lagrange equation (Ostrogradsky form) with SciPy's DOP853.
"""

from __future__ import annotations

from functools import lru_cache

import mpmath
import numpy as np
import sympy as sp

from asymptotics import model as M
from asymptotics import multiscale as MS
from asymptotics.multiscale import S, eps, k_c

from .base import Outcome, claim, perturb, replace
from .compare import compare

SEC = "sec_fold"
_s = M.s
H1 = sp.Function("H_1", real=True)(S)


# --- transcriptions of the paper's printed statements -------------------------
def paper_multiplescale(J: int = 3):
    """Eq. (multiplescale): h = cos(k_c s) sum_{j=1}^{J} eps^j H_j(eps s)."""
    return sp.cos(k_c * _s) * sum(eps**j * sp.Function(f"H_{j}", real=True)(eps * _s) for j in range(1, J + 1))


def paper_def_eps():
    """Eq. (def-eps): eps = (P_W - P)^(1/2) with P_W = 2."""
    return sp.sqrt(2 - M.P)


def paper_energy4():
    """Eq. (energy4): the integrand of G_1 = 1/2 int (H_1'^2 - H_1^4/16 + H_1^2/4) ds."""
    return sp.Rational(1, 2) * (H1.diff(S) ** 2 - H1**4 / 16 + H1**2 / 4)


def paper_amplitude():
    """Eq. (amplitude): H_1'' + H_1^3/8 - H_1/4 = 0."""
    return H1.diff(S, 2) + H1**3 / 8 - H1 / 4


def paper_bcH():
    """Eq. (bcH): H_1'(S = +-eps L/2) = 0 (the expression that vanishes at the ends)."""
    return H1.diff(S)


def paper_G0_values():
    """Text below Eq. (energy4): P_W = 2 and k_c = 1, with no constraint on H_1."""
    return {"P_W": sp.Integer(2), "k_c": sp.Integer(1)}


# --- independent numeric references -----------------------------------------------
def _trig_jet(n, kind, s):
    """(f, f', f'') of cos(n s) or sin(n s)."""
    if kind == "cos":
        return mpmath.cos(n * s), -n * mpmath.sin(n * s), -(n**2) * mpmath.cos(n * s)
    return mpmath.sin(n * s), n * mpmath.cos(n * s), -(n**2) * mpmath.sin(n * s)


def full_G(e, N, terms, P, pts_per_pi=20, density="G"):
    """int_{-L/2}^{L/2} of the exact density for h = sum e^j F(e s) trig(n s), L = N pi.

    ``terms`` is a list of ``(j, n, kind, env)`` with ``env(S) -> (F, F', F'')``
    (S-derivatives).  The product rule for d/ds is written out here, apart
    from the engine.  ``density`` is ``"G"`` (E - P Delta) or ``"Delta"``.
    The trapezoidal rule with ``pts_per_pi * N`` points is exact for the fast
    harmonics below 2 pts_per_pi, and the envelopes used are L-periodic.
    Works at the ambient mpmath precision.
    """
    L = N * mpmath.pi
    n_pts = pts_per_pi * N
    ds = L / n_pts
    tot = mpmath.mpf(0)
    for i in range(n_pts):
        s = -L / 2 + i * ds
        h = hp = hpp = mpmath.mpf(0)
        for j, n, kind, env in terms:
            F, F1, F2 = env(e * s)
            c, c1, c2 = _trig_jet(n, kind, s)
            h += e**j * F * c
            hp += e**j * (F * c1 + e * F1 * c)
            hpp += e**j * (F * c2 + 2 * e * F1 * c1 + e**2 * F2 * c)
        w = 1 - hp**2
        if density == "G":
            tot += (hpp**2 / w + h**2 * mpmath.sqrt(w)) / 2 - P * (1 - mpmath.sqrt(w))
        else:
            tot += 1 - mpmath.sqrt(w)
    return tot * ds


def _certified_full_G(e, N, terms, P, digits=20):
    a = full_G(e, N, terms, P, 20)
    b = full_G(e, N, terms, P, 26)
    scale = max(abs(a), mpmath.mpf(10) ** (-mpmath.mp.dps))
    if abs(a - b) > scale * mpmath.mpf(10) ** (-digits):
        raise ArithmeticError(f"full_G not converged: {a} vs {b}")
    return b


def engine_G(expansion, e, tau, env_by_func, upto, n_pts=64):
    """sum_{n <= upto} e^(n-1) int g_n dS for explicit envelopes over S in [-tau/2, tau/2].

    ``env_by_func`` maps amplitudes to ``env(S) -> (F, F', F'')``; missing
    amplitudes are 0.  The trapezoidal rule over one envelope period is
    exact for the trigonometric polynomials g_n(S) of degree < ``n_pts``.
    Boundary terms are added (they vanish for the even envelopes used here).
    """
    funcs = expansion.functions
    jets = {}
    args = []
    for i, f in enumerate(funcs):
        for d in range(3):
            sym = sp.Symbol(f"_x{i}_{d}")
            jets[(f, d)] = sym
            args.append(sym)

    reps = {(f.diff(S, d) if d else f): sym for (f, d), sym in jets.items()}

    def frozen(expr):
        # xreplace swaps whole Derivative nodes before it would reach the bare f inside them
        return expr.xreplace(reps)

    def values(Sv):
        vals = []
        for f in funcs:
            vals += list(env_by_func[f](Sv)) if f in env_by_func else [0, 0, 0]
        return vals

    total = mpmath.mpf(0)
    for n in range(upto + 1):
        if expansion.g[n] != 0:
            fn = sp.lambdify(args, frozen(expansion.g[n]), "mpmath")
            acc = mpmath.fsum(fn(*values(-tau / 2 + i * tau / n_pts)) for i in range(n_pts))
            total += e ** (n - 1) * acc * tau / n_pts
        if expansion.boundary[n] != 0:
            fb = sp.lambdify(args, frozen(expansion.boundary[n]), "mpmath")
            total += e ** (n - 1) * (fb(*values(tau / 2)) - fb(*values(-tau / 2)))
    return total


def _cos_envelope(a, b, tau):
    w = 2 * mpmath.pi / tau
    return lambda x: (a + b * mpmath.cos(w * x), -b * w * mpmath.sin(w * x), -b * w**2 * mpmath.cos(w * x))


def density_at_point(h, hp, hpp, P):
    """The exact density of G at one point (mpmath), written out from Eq. (ener-h), (delta-h)."""
    w = 1 - hp**2
    return (hpp**2 / w + h**2 * mpmath.sqrt(w)) / 2 - P * (1 - mpmath.sqrt(w))


# --- checks -------------------------------------------------------------------------
def _num_ok(res):
    return res["exact"] and res["max_rel_diff"] < 1e-25


@claim("multiplescale", SEC, "h = cos(k_c s) sum_j eps^j H_j(eps s) ~ eps cos(k_c s) H_1(eps s)",
       paper=lambda: paper_multiplescale(3), mutation=perturb())
def _multiplescale(ctx, paper):
    derived = MS.Ansatz.default(3).h(_s, k_c)
    res = compare(derived, paper)
    no = MS.next_order()
    from asymptotics import periodic as PB

    exact = PB.series_in_delta(2)["P"]
    delta = sp.Symbol("delta", positive=True)
    ok_general = sp.expand(no.load_of_delta - exact.subs(PB.delta_ratio, delta)) == 0
    ok_default = sp.expand(no.default_load_of_delta - exact.subs(PB.delta_ratio, delta)) == 0
    ev = {
        "route": "the engine's default ansatz against the transcription; then the eps^6 order with harmonics",
        "ansatz_comparison": res,
        "forced_amplitudes": {str(f): f"first linear at eps^{n}" for f, (n, _) in no.forced.items()},
        "scalings_relative_to_H": {str(f): a for f, a in no.scaling.items()},
        "slaved_third_harmonic": sp.sstr(no.slaved),
        "phase_equation_beta": sp.sstr(no.phase_equation),
        "wrinkle_P_of_delta_general_ansatz": sp.sstr(no.load_of_delta),
        "wrinkle_P_of_delta_default_ansatz": sp.sstr(no.default_load_of_delta),
        "wrinkle_P_of_delta_exact_periodic": sp.sstr(exact),
        "general_matches_exact": ok_general,
        "default_matches_exact": ok_default,
    }
    if _num_ok(res) and ok_general and not ok_default:
        return Outcome(
            "holds-at-leading-order",
            sp.sstr(derived),
            ev | {"note": "consistent through eps^4; beyond it the ansatz must carry cos(3 k_c s) "
                  "(A_13 = eps^2 H^3/64) and, for a non-uniform envelope, sin(k_c s) at O(eps^2)"},
        )
    if _num_ok(res) and ok_general and ok_default:
        return Outcome("holds", sp.sstr(derived), ev)
    return Outcome("wrong", sp.sstr(derived), ev, corrected="see evidence")


@claim("def-eps", SEC, "eps = (P_W - P)^(1/2), P_W = 2", kind="definition", paper=paper_def_eps, mutation=perturb())
def _def_eps(ctx, paper):
    nc = MS.neutral_curve()
    e = sp.Symbol("e", positive=True)
    derived = sp.solve(sp.Eq(M.P, MS.load_series(nc["P_W"]).subs(eps, e)), e)[0]
    res = compare(derived, paper, ranges={sp.Symbol("P_0", real=True): (0.0, 1.9)})
    lo = MS.leading_order()
    g4 = sp.expand(lo.G1)
    balance = {
        "dispersion H'^2": sp.sstr(g4.coeff(H1.diff(S), 2)),
        "detuning H^2": sp.sstr(g4.coeff(H1, 2)),
        "nonlinear H^4": sp.sstr(g4.coeff(H1, 4)),
    }
    ok = _num_ok(res) and nc["P_W"] == 2 and all(v != "0" for v in balance.values())
    ev = {
        "route": "P_W from the engine's neutral curve; eps solved from P = P_W - eps^2",
        "comparison": res,
        "P_W_derived": sp.sstr(nc["P_W"]),
        "eps4_balance": balance,
        "note": "with this eps, S = eps s, h = O(eps): detuning, dispersion and nonlinearity all enter at eps^4",
    }
    return Outcome("holds" if ok else "wrong", sp.sstr(derived), ev, corrected=None if ok else "see evidence")


@claim(
    "text:G0-PW-kc", SEC,
    "leading order: P_W = 2 and k_c = 1 (lambda = 2 pi) without any constraint on H_1; G_0 = 0",
    kind="text", paper=paper_G0_values, mutation=perturb(at="P_W"),
)
def _g0(ctx, paper):
    nc = MS.neutral_curve()
    lo = MS.leading_order()
    # numeric: the quadratic energy per length of h = A cos(k s) by quadrature at small A
    with mpmath.workdps(30):
        A, kk, PP = mpmath.mpf("1e-8"), mpmath.mpf("1.3"), mpmath.mpf("1.7")
        L = 2 * mpmath.pi / kk * 7
        f = lambda s: density_at_point(A * mpmath.cos(kk * s), -A * kk * mpmath.sin(kk * s), -A * kk**2 * mpmath.cos(kk * s), PP)
        quad = mpmath.quad(f, mpmath.linspace(0, L, 15)) / L / A**2
    c1 = nc["c1"].subs({k_c: sp.Rational(13, 10), MS.P_W: sp.Rational(17, 10)})
    rel = float(abs(quad - mpmath.mpf(str(sp.N(c1, 30)))) / abs(quad))
    ok = (
        nc["P_W"] == paper["P_W"] and nc["k_c"] == paper["k_c"] and lo.G0 == 0
        and all(v > 0 for key, v in nc["coefficients_at_minimum"].items() if key[0] != 1)
        and nc["coefficients_at_minimum"][(1, "cos")] == 0 and rel < 1e-12
    )
    ev = {
        "route": "G_0 of the general ansatz at symbolic k_c, P_W; H_1 free iff its coefficient vanishes",
        "H1_coefficient": sp.sstr(nc["c1"]),
        "neutral_curve": f"P_W(k_c) = {sp.sstr(nc['P_W_of_k'])}",
        "minimum": {"k_c": sp.sstr(nc["k_c"]), "P_W": sp.sstr(nc["P_W"])},
        "G0_general_at_minimum": sp.sstr(nc["g2_at_minimum"]),
        "eps3_term_on_neutral_curve": sp.sstr(nc["g3_on_neutral_curve"]),
        "G0_default_ansatz": sp.sstr(lo.G0),
        "numeric_quadratic_coefficient": {"k": 1.3, "P": 1.7, "quadrature": float(quad), "engine": float(sp.N(c1)), "rel": rel},
        "note": "G_0 >= 0 with equality iff the non-resonant first-order harmonics vanish; the eps^3 "
                "coupling H_1 B_11' is proportional to dP_W/dk_c and vanishes at k_c = 1 as well",
    }
    return Outcome("holds" if ok else "wrong", "P_W = 2, k_c = 1, G_0 = 0", ev, corrected=None if ok else "see evidence")


@lru_cache(maxsize=None)
def _energy4_numerics():
    """Full-G quadratures against the engine's G_1 (independent of the transcription; cached)."""
    lo = MS.leading_order()
    rows = []
    with mpmath.workdps(30):
        sq2 = mpmath.sqrt(2)
        const = [(1, 1, "cos", lambda x: (sq2, 0, 0))]
        for N in (51, 101):
            e = mpmath.mpf(1) / N  # any small eps: a uniform envelope has no slow scale
            G = _certified_full_G(e, N, const, 2 - e**2)
            rows.append({"N": N, "eps": float(e), "G/(L eps^4)": float(G / (N * mpmath.pi) / e**4)})
        tau = mpmath.mpf(3)
        env = _cos_envelope(mpmath.mpf("1.2"), mpmath.mpf("0.5"), tau)
        terms = [(1, 1, "cos", env)]
        mod = []
        ex = lo.expansion
        for N in (25, 49, 97):
            e = tau / (N * mpmath.pi)
            G = _certified_full_G(e, N, terms, 2 - e**2)
            G1_derived = engine_G(ex, e, tau, {H1: env}, 4)
            mod.append({"N": N, "eps": e, "G_full / (eps^4 G_1 derived)": float(G / G1_derived), "_G_full": G})
        landau = _landau_consistency(lo.G1)
    return rows, mod, landau


@claim("energy4", SEC, "G_1 = 1/2 int (H_1'^2 - H_1^4/16 + H_1^2/4) ds", paper=paper_energy4, mutation=perturb(),
       corrected=lambda: 2 * paper_energy4())
def _energy4(ctx, paper):
    lo = MS.leading_order()
    derived = lo.G1
    res = compare(derived, paper, allow_factor=True)
    rows, mod, landau = _energy4_numerics()
    # the transcribed G_1 for the same envelope: eps^3 int g dS over one envelope period (trapezoid,
    # exact for the trigonometric polynomial g(S) of degree < 64)
    a_, b_ = sp.symbols("a_ b_")
    g_paper = sp.lambdify((a_, b_), sp.sympify(paper).subs(H1.diff(S), b_).subs(H1, a_), "mpmath")
    with mpmath.workdps(30):
        tau = mpmath.mpf(3)
        env = _cos_envelope(mpmath.mpf("1.2"), mpmath.mpf("0.5"), tau)
        n_pts = 64
        integral = mpmath.fsum(g_paper(env(-tau / 2 + i * tau / n_pts)[0], env(-tau / 2 + i * tau / n_pts)[1])
                               for i in range(n_pts)) * tau / n_pts
        mod = [{"N": row["N"], "eps": float(row["eps"]),
                "G_full / (eps^4 G_1 derived)": row["G_full / (eps^4 G_1 derived)"],
                "G_full / (eps^4 G_1 printed)": float(row["_G_full"] / (row["eps"] ** 3 * integral))} for row in mod]
    # the full G of the uniform wrinkle tends to the derived G_W/(L eps^4) (1e-3: the O(eps^2) remainder at N = 101)
    GW = float(lo.wrinkle_energy_per_length)
    limit_ok = abs(rows[-1]["G/(L eps^4)"] - GW) < 1e-3 and abs(mod[-1]["G_full / (eps^4 G_1 derived)"] - 1) < 1e-3
    printed_ok = abs(mod[-1]["G_full / (eps^4 G_1 printed)"] - 1) < 1e-3
    ev = {
        "route": "engine (expansion, fast average, integration by parts) vs transcription; full-G trapezoid quadrature",
        "comparison": res,
        "uniform_wrinkle_full_G": rows,
        "derived_G_W_per_L_eps4": sp.sstr(lo.wrinkle_energy_per_length),
        "printed_G_W_per_L_eps4": sp.sstr(sp.nsimplify(sp.sympify(paper).subs(H1, sp.sqrt(2)).doit())),
        "Sec_V_A_G_W": "G_W = L eps^4/4, consistent with the derived density, not with the printed one",
        "modulated_envelope_H=1.2+0.5cos(2piS/3)": mod,
        "boundary_term": sp.sstr(lo.boundary),
        "Sec_V_A_Landau": landau,
        "note": "the prefactor does not affect Eq. (amplitude); the boundary term -H_1 H_1'/2 vanishes under Eq. (bcH); "
                "Sec. V A (G_W and Eq. (Landau)) is computed with prefactor 1, so the 1/2 is confined to Eq. (energy4)",
    }
    if _num_ok(res) and res["factor"] is None and limit_ok and printed_ok:
        return Outcome("holds", sp.sstr(derived), ev)
    if res["exact"] and res["factor"] == "2" and limit_ok:
        return Outcome("holds-with-correction", sp.sstr(derived), ev,
                       corrected="G_1 = int (H_1'^2 - H_1^4/16 + H_1^2/4) ds (prefactor 1, not 1/2)")
    return Outcome("wrong", sp.sstr(derived), ev, corrected=f"G_1 = int ({sp.sstr(derived)}) ds")


def _landau_consistency(g4, tau="8", m="0.01"):
    """Delta G = 32 L (G - G_W)/eps^2 for H_1* of Eq. (H1star), by quadrature, against Eq. (Landau).

    With G = eps^3 int g dS over [-tau/2, tau/2] and G_W = L eps^4/4 this is
    32 tau (int g dS - tau/4), independent of eps.  Reported for the derived
    density and for the printed one (half of it, with G_W halved too).
    """
    a_, b_ = sp.symbols("a_ b_")
    g = sp.lambdify((a_, b_), g4.subs(H1.diff(S), b_).subs(H1, a_), "mpmath")
    tau, m = mpmath.mpf(tau), mpmath.mpf(m)
    K = mpmath.ellipk(m)
    amp, w = 2 / mpmath.sqrt(2 - m), 2 * K / tau

    def dens(x):
        sn, cn, dn = (mpmath.ellipfun(f, w * x, m=m) for f in ("sn", "cn", "dn"))
        return g(amp * dn, -amp * w * m * sn * cn)

    integral = mpmath.quad(dens, [-tau / 2, 0, tau / 2])
    dG = 32 * tau * (integral - tau / 4)
    tF2 = 8 * mpmath.pi**2
    printed = (tF2 - tau**2) * (m**2 + m**3) + mpmath.mpf(3) / 128 * (35 * tF2 - 33 * tau**2) * m**4
    return {"tau": float(tau), "m": float(m), "Delta_G derived G_1": float(dG),
            "Delta_G printed G_1 (half)": float(dG / 2), "Eq. (Landau)": float(printed),
            "ratio derived / Eq. (Landau)": float(dG / printed)}


@claim("amplitude", SEC, "H_1'' + H_1^3/8 - H_1/4 = 0", paper=paper_amplitude, mutation=perturb())
def _amplitude(ctx, paper):
    lo = MS.leading_order()
    derived = lo.amplitude_equation
    res = compare(derived, paper)
    raw = compare(lo.euler_lagrange, paper, allow_factor=True)
    # numeric: the variational derivative of int g_4 dS by a finite difference in a bump direction
    with mpmath.workdps(30):
        Hs = lambda x: mpmath.mpf("1.1") + mpmath.mpf("0.3") * mpmath.cos(x)
        bump = lambda x: mpmath.sin(x) ** 2  # vanishes with its derivative at 0, pi
        g4 = sp.lambdify((sp.Symbol("a"), sp.Symbol("b")), lo.G1.subs(H1.diff(S), sp.Symbol("b")).subs(H1, sp.Symbol("a")), "mpmath")

        def F(t):
            f = lambda x: g4(Hs(x) + t * bump(x), mpmath.diff(lambda y: Hs(y) + t * bump(y), x))
            return mpmath.quad(f, [0, mpmath.pi])

        dF = mpmath.diff(F, 0)
        H0, H2 = sp.Symbol("a"), sp.Symbol("c")
        el = sp.lambdify((H0, H2), lo.euler_lagrange.subs(H1.diff(S, 2), H2).subs(H1, H0), "mpmath")
        pred = mpmath.quad(lambda x: el(Hs(x), -mpmath.mpf("0.3") * mpmath.cos(x)) * bump(x), [0, mpmath.pi])
        rel = float(abs(dF - pred) / abs(pred))
    ok = _num_ok(res) and rel < 1e-15
    ev = {
        "route": "sympy.calculus.euler.euler_equations on the derived G_1, normalised; first variation by quadrature",
        "comparison": res,
        "raw_euler_lagrange": {"expr": sp.sstr(lo.euler_lagrange), **raw},
        "first_variation_check": {"finite_difference": float(dF), "euler_lagrange_weighted": float(pred), "rel": rel},
        "constant_solutions": [sp.sstr(v) for v in lo.constant_solutions],
    }
    return Outcome("holds" if ok else "wrong", sp.sstr(derived) + " = 0", ev, corrected=None if ok else f"{sp.sstr(derived)} = 0")


@claim("bcH", SEC, "h''(+-L/2) = 0 imposes H_1'(S = +-eps L/2) = 0", paper=paper_bcH,
       mutation=replace(H1, why="H_1(+-eps L/2) = 0 instead of H_1' (a factor would not change the condition)"))
def _bcH(ctx, paper):
    hc = MS.hinged_condition(1)
    Mi = hc["M"]
    out = {}
    ok = True
    for sign in (1, -1):
        hv, hpp = hc["ends"][sign]["h"], hc["ends"][sign]["h''"]
        # the transcribed condition at the end S = +-eps L/2 = +-eps (2M + 1) pi/2
        end_value = sp.sympify(paper).subs(S, sign * eps * (2 * Mi + 1) * sp.pi / 2)
        ratio = sp.simplify(hpp / end_value) if hpp != 0 else sp.S.Zero
        out[sign] = {"h": sp.sstr(hv), "h''": sp.sstr(hpp), "h''/H_1'(end)": sp.sstr(ratio)}
        ok = ok and hv == 0 and ratio != 0 and not sp.sympify(ratio).has(H1.func)
    # numeric: h'' by numerical differentiation at s = L/2 for an envelope with H_1'(tau/2) != 0
    with mpmath.workdps(30):
        e, N = mpmath.mpf("0.05"), 7
        Lv = N * mpmath.pi
        Hf = lambda x: 1 + mpmath.mpf("0.4") * mpmath.sin(x)
        h = lambda s: e * mpmath.cos(s) * Hf(e * s)
        num = mpmath.diff(h, Lv / 2, 2)
        # the derived end value at M = (N - 1)/2, with H_1'(eps L/2) = 0.4 cos(eps L/2)
        pred_expr = hc["ends"][1]["h''"].subs({Mi: (N - 1) // 2})
        dH_end = mpmath.mpf("0.4") * mpmath.cos(e * Lv / 2)
        pred_expr = pred_expr.replace(lambda x: isinstance(x, sp.Subs), lambda x: sp.Float(str(dH_end), 30))
        pred = mpmath.mpf(str(sp.N(pred_expr.subs(eps, sp.Float(str(e), 30)), 30)))
        rel = float(abs(num - pred) / abs(pred))
    ok = ok and rel < 1e-20
    ev = {
        "route": "h = eps cos(s) H_1(eps s) differentiated and evaluated at s = +-(2M+1) pi/2; mpmath differentiation",
        "ends": out,
        "numeric": {"eps": 0.05, "N": N, "h''(L/2) numerical": float(num), "derived end value": float(pred), "rel": rel},
        "derived_end_value_used": sp.sstr(pred_expr),
        "assumed": "L = N pi with N odd, k_c = 1; h(+-L/2) = 0 holds for any H_1 since cos(N pi/2) = 0",
    }
    derived = "h''(+-L/2) = -+2 (-1)^M eps^2 H_1'(+-eps L/2), so h'' = 0 iff H_1'(+-eps L/2) = 0"
    return Outcome("holds" if ok else "wrong", derived, ev, corrected=None if ok else "see evidence")


def paper_next_order():
    """Conclusion: the next order changes no conclusion and modifies Delta_F slightly, i.e. at relative O(lambda^2/L^2)."""
    return {"conclusions_unchanged": True, "Delta_F_correction_order_in_lambda/L": 2}


@claim(
    "text:next-order", "sec_discuss",
    "a higher-order theory (next order in eps) would not change the main conclusions; it would slightly "
    "modify quantitative predictions such as Delta_F",
    kind="text", paper=paper_next_order, mutation=replace(1, at="Delta_F_correction_order_in_lambda/L",
                                                          why="a correction of relative order lambda/L"),
)
def _next_order(ctx, paper):
    no = MS.next_order()
    from asymptotics import periodic as PB

    exact = PB.series_in_delta(2)["P"].subs(PB.delta_ratio, sp.Symbol("delta", positive=True))
    wr_ok = sp.expand(no.load_of_delta - exact) == 0
    t0 = no.tau_F.coeff(eps, 0)
    t2 = no.tau_F.coeff(eps, 2)
    rows = []
    from asymptotics.wrinkle import delta_over_L

    DF = sp.lambdify(M.L, no.Delta_F)
    for N in (21, 41):
        th = ctx.null_mode(N, "even")
        e = th["eps"]
        Lv = N * np.pi
        rows.append({**th, "(eps L/tau0 - 1)/eps^2": (th["tau"] / float(t0) - 1) / e**2,
                     "Delta_F exact branch": float(Lv * delta_over_L(th["k"])),
                     "Delta_F derived (next order)": float(DF(Lv)),
                     "Delta_F leading 4 pi^2/L": 4 * np.pi**2 / Lv})
    pred = float(t2 / t0)
    # the measured coefficient differs from the prediction by O(eps^2): allow 0.5 eps^2
    # (measured deviation 0.1 eps^2 at N = 41)
    thr_ok = all(abs(r["(eps L/tau0 - 1)/eps^2"] - pred) < 0.5 * r["eps"] ** 2 for r in rows)
    L = M.L
    rel_DF = sp.simplify((no.Delta_F - 4 * sp.pi**2 / L) / (4 * sp.pi**2 / L))
    ev = {
        "route": "engine at eps^6 with harmonics and a sin component; wrinkle branch vs the exact periodic branch; "
                 "threshold vs shooting the full linearised problem about the exact wrinkle",
        "slaved": sp.sstr(no.slaved),
        "scalings": {str(f): a for f, a in no.scaling.items()},
        "eps6_density": sp.sstr(no.g6),
        "H3_equation": sp.sstr(no.H3_equation) + " = 0",
        "k2_p4": "p_4 = 0 by Eq. (def-eps); k_2 = 0 by the hinged ends at L = N pi (a free carrier would take "
                 f"dG/dk_2 = {sp.sstr(no.k2_coefficient)} = 0, i.e. k_2 = -1/4 + H^2/32)",
        "wrinkle_P_of_delta": {"engine": sp.sstr(no.load_of_delta), "exact_periodic": sp.sstr(exact), "equal": wr_ok},
        "threshold_q2": sp.sstr(no.threshold_q2),
        "tau_F": sp.sstr(no.tau_F),
        "P_F": sp.sstr(no.P_F),
        "Delta_F": sp.sstr(no.Delta_F),
        "Delta_F_relative_correction": sp.sstr(rel_DF),
        "shooting": rows,
        "predicted_(eps L/tau0 - 1)/eps^2": pred,
        "note": "relative corrections are O(eps^2) = O(lambda^2/L^2) (e.g. -0.11 % in Delta_F at L = 10.5 lambda); "
                "the leading-order Landau coefficients are O(1), so an O(eps^2) change cannot alter the character of "
                "the transition for small eps; the next-order pair (P_F, Delta_F) lies on the exact wrinkle branch, which "
                "removes the leading-order mismatch delta_Delta = 3 lambda^2/(4 L^2) of Appendix B",
    }
    # the relative correction falls like (lambda/L)^p, p as transcribed: L^p times it tends to a nonzero constant
    p_order = paper["Delta_F_correction_order_in_lambda/L"]
    lead_coeff = sp.limit(rel_DF * L**p_order, L, sp.oo)
    ev["Delta_F_relative_correction_times_L^p"] = sp.sstr(lead_coeff)
    order_ok = bool(lead_coeff.is_finite and lead_coeff != 0)
    unchanged = wr_ok and thr_ok
    ok = unchanged == paper["conclusions_unchanged"] and order_ok and rel_DF.has(L)
    return Outcome(
        "holds" if ok else "wrong",
        f"Delta_F = {sp.sstr(no.Delta_F)}, P_F = {sp.sstr(no.P_F)}",
        ev,
        corrected=None if ok else "see evidence",
    )
