"""Claims of Sec. III (the exact periodic solution).

Each check compares the symbolic derivation of :mod:`asymptotics.periodic`
with the paper's printed statement exactly, and numerically against the
independent mpmath references of :mod:`verify.references.periodic`
(quadrature and numerical differentiation of the pendulum solution).
"""

from __future__ import annotations

from functools import lru_cache

import mpmath
import sympy as sp

from asymptotics import model as M
from asymptotics import periodic as PB
from asymptotics.jacobi import E, K, cn, dn, jacobi_epsilon, jacobi_reduce, sn
from asymptotics.periodic import derive as derive_periodic
from asymptotics.periodic import k, q, u
from asymptotics.printing import lambdify

from ..references import periodic as R
from .base import Outcome, claim, perturb

SEC = "sec_wrinkle"
SEC_P = "sec_pressure_period"
_m = k**2
L = M.L

# Sample points (modulus, mode, length) for the numeric checks: a symmetric and
# an antisymmetric mode, a commensurate and an incommensurate length.
_SAMPLES = [("0.15", 7, "7*pi"), ("0.31", 8, "8*pi"), ("0.2", 5, "17.3")]


def _samples():
    out = []
    for kk, n, LL in _SAMPLES:
        Lv = mpmath.mpf(7) * mpmath.pi if LL == "7*pi" else (mpmath.mpf(8) * mpmath.pi if LL == "8*pi" else mpmath.mpf(LL))
        out.append((mpmath.mpf(kk), n, Lv))
    return out


def _num(expr, subs, dps=30):
    return mpmath.mpf(str(sp.N(expr.subs(subs), dps)))


def _exact_zero(expr):
    return sp.simplify(jacobi_reduce(sp.expand(expr))) == 0


# --- transcriptions ------------------------------------------------------------------
# The tangent angle and its s-derivatives at one point, for transcribed equations in phi.
_ph, _ph1, _ph2 = sp.symbols("phi phi_1 phi_2", real=True)
_s, _eps, _p, _n = M.s, sp.Symbol("epsilon"), sp.Symbol("p", integer=True), sp.Symbol("n", positive=True, integer=True)


def paper_energy():
    """Eq. (energy): phi'^2/2 + q^2 (1 - cos phi) - U_p, U_p = 2 k^2 q^2 (the expression that vanishes)."""
    return _ph1**2 / 2 + q**2 * (1 - sp.cos(_ph)) - 2 * k**2 * q**2


def paper_pendule():
    """Eq. (pendule): phi'' + q^2 sin(phi)."""
    return _ph2 + q**2 * sp.sin(_ph)


def paper_sol_pendule():
    """Eq. (sol-pendule): phi = 2 asin[k sn(u, k)], u = q(s + s0) (modulus k -> parameter k^2)."""
    return 2 * sp.asin(k * sn(u, _m))


def _paper_ptilde():
    return q**2 * (1 - 2 * k**2) + q**-2


def paper_profile():
    """Eq. (profile-period): the u-dependent part (2k/q) cn(u, k) of h (the constant makes h(-L/2) = 0)."""
    return 2 * k / q * cn(u, _m)


def paper_ypp():
    """Eq. (ypp-period): h'' = 2 k q cn(u, k) (2 dn^2(u, k) - 1)."""
    return 2 * k * q * cn(u, _m) * (2 * dn(u, _m) ** 2 - 1)


def paper_dn_factor():
    """Text below Eq. (ypp-period): dn in [sqrt(1 - k^2), 1], so 2 dn^2 - 1 keeps its sign for k below 1/sqrt(2)."""
    return {"dn_range": (sp.sqrt(1 - k**2), sp.Integer(1)), "k_max": 1 / sp.sqrt(2)}


def paper_q_s0():
    """Eq. (q-s0): the two families q(p) with their shifts q s0, and the smallest p of each."""
    return {"odd": {"q": 2 * (2 * _p + 1) * K(_m) / L, "q_s0": sp.Integer(0), "p_min": 1},
            "even": {"q": 2 * (2 * _p) * K(_m) / L, "q_s0": K(_m), "p_min": 1}}


def corrected_q_s0():
    """Eq. (q-s0) with p >= 0 for the symmetric family (p = 0 is the mode n = 1)."""
    out = paper_q_s0()
    out["odd"]["p_min"] = 0
    return out


def paper_def_q():
    """Eq. (def-q): q = 2 n K(k)/L, shift q s0 = eps K with eps = (1 + (-1)^n)/2."""
    return {"q": 2 * _n * K(_m) / L, "eps": (1 + (-1) ** _n) / 2}


def paper_phi_hinged():
    """Eq. (phi-profile-period-hinged): phi = 2 asin[k sn(q s + eps K, k)]."""
    return 2 * sp.asin(k * sn(q * _s + _eps * K(_m), _m))


def paper_profile_hinged():
    """Eq. (profile-period-hinged): h = (2k/q) cn(u, k), u = q s + eps K."""
    return 2 * k / q * cn(u, _m)


def paper_nodes():
    """Text: the number of nodes, ends included, is n + 1."""
    return _n + 1


def paper_end_values():
    """Text of Sec. III B: end values at s = L/2 (upper signs; the lower ones go with the other parity)."""
    kp = sp.sqrt(1 - k**2)
    return {"cos_phi": 1 - 2 * k**2, "phi_dd": -2 * k * q**2 * kp, "sin_phi": 2 * k * kp}


def _paper_P():
    return q**2 + (1 - 2 * k**2) / q**2


def paper_delta_period():
    """Eq. (delta-period): 1 - cos phi = 2 k^2 sn^2(u) and its antiderivative 2 s - (2/q) calE(q s)."""
    return {"integrand": 2 * k**2 * sn(u, _m) ** 2, "antiderivative": 2 * _s - 2 / q * jacobi_epsilon(q * _s, _m)}


def _paper_delta():
    return 2 * L * (1 - E(_m) / K(_m))


def _paper_P_final():
    Kk = K(_m)
    return 4 / sp.pi**2 * Kk**2 + sp.pi**2 * (1 - 2 * k**2) / (4 * Kk**2)


def paper_small_k():
    """Text of Sec. III B: (leading terms, order of the remainder) of Delta/L and P in k."""
    return {"Delta/L": (k**2, 4), "P": (2 - 2 * k**2, 4)}


def paper_pressure_wrinkle():
    """Eq. (pressure-wrinkle): P ~ 2 (1 - Delta/L), delta = Delta/L."""
    return 2 * (1 - PB.delta_ratio)


def paper_amplitude():
    """Text of Sec. III B: A = pi k/K(k), and A ~ 2 (Delta/L)^(1/2) (the coefficient 2)."""
    return {"A": sp.pi * k / K(_m), "A/sqrt(Delta/L)": sp.Integer(2)}


def _on_branch(expr, b):
    """A transcribed expression in (phi, phi', phi'') on the pendulum solution, reduced (u = q s)."""
    cos_phi = 1 - b.one_minus_cos_phi
    out = sp.sympify(expr).subs({_ph1: b.phi_derivatives[0], _ph2: b.phi_derivatives[1]})
    out = out.subs({sp.sin(_ph): b.sin_phi, sp.cos(_ph): cos_phi})
    if out.has(_ph):
        return None  # phi left where it is not a sine or cosine: not an equation of this form
    return jacobi_reduce(sp.expand(out))


# --- Eqs. (energy), (pendule), (membrane-eq), (eq-p0), (sol-pendule) ---------------
@claim("energy", SEC, "U_p = 2 k^2 q^2 = phi'^2/2 + q^2 (1 - cos phi)", paper=paper_energy, mutation=perturb())
def _energy(ctx, paper):
    b = ctx.periodic
    res = _on_branch(paper, b)
    ok = res is not None and sp.simplify(res) == 0 and b.energy_residual == 0
    return Outcome("holds" if ok else "wrong", f"residual for phi = 2 asin(k sn): {res}",
                   {"route": "Jacobi normal form of the transcription on phi = 2 asin(k sn(q s)); the derivation's own "
                             f"residual of phi'^2/2 + q^2(1 - cos phi) - 2 k^2 q^2: {b.energy_residual}"},
                   corrected=None if ok else "energy residual nonzero")


@claim("pendule", SEC, "phi'' + q^2 sin(phi) = 0", paper=paper_pendule, mutation=perturb())
def _pendule(ctx, paper):
    b = ctx.periodic
    res = _on_branch(paper, b)
    ok = res is not None and sp.simplify(res) == 0
    return Outcome("holds" if ok else "wrong", f"residual: {res}",
                   {"route": "Jacobi normal form of the transcription on phi = 2 asin(k sn(q s))"},
                   corrected=None if ok else "nonzero")


@claim("sol-pendule", SEC, "phi(s) = 2 asin[k sn(q(s + s0), k)] solves Eq. (pendule), 0 <= k < 1",
       paper=paper_sol_pendule, mutation=perturb())
def _sol_pendule(ctx, paper):
    phi_u = sp.sympify(paper)
    d1 = jacobi_reduce(sp.expand_trig(q * sp.diff(phi_u, u)))
    d2 = jacobi_reduce(sp.expand_trig(q * sp.diff(d1, u)))
    exact = jacobi_reduce(sp.expand(sp.expand_trig(d2 + q**2 * sp.sin(phi_u))))
    exact_ok = sp.simplify(exact) == 0
    worst = 0.0
    f = lambdify((k, u), phi_u, "mpmath")
    with mpmath.workdps(30):
        for kk, n, Lv in _samples():
            st = R.PeriodicState(kk, Lv, n)
            for frac in ("0.137", "0.61", "0.93"):
                sv = -Lv / 2 + Lv * mpmath.mpf(frac)
                phi_s = lambda t, kk=kk, st=st: f(kk, st.q * t + st.shift)  # noqa: E731
                res = mpmath.diff(phi_s, sv, 2) + st.q**2 * mpmath.sin(phi_s(sv))
                worst = max(worst, float(abs(res)))
    ok = exact_ok and worst < 1e-20
    return Outcome("holds" if ok else "wrong", f"phi'' + q^2 sin(phi) reduces to {exact}",
                   {"exact": exact_ok, "max_abs_residual_numeric_30dps": worst,
                    "route": "the transcribed phi(u) differentiated in the Jacobi normal form; numerically by mpmath.diff"},
                   corrected=None if ok else "does not solve")


@claim("eq-p0", SEC, "Ptilde = q^2 (1 - 2k^2) + q^-2", paper=_paper_ptilde, mutation=perturb())
def _eq_p0(ctx, paper):
    b = ctx.periodic
    exact = sp.simplify(b.Ptilde - paper) == 0
    # Numeric: Ptilde read off the governing equation at an interior point by
    # numerical differentiation of the mpmath solution, against the transcription.
    worst = 0.0
    with mpmath.workdps(30):
        for kk, n, Lv in _samples():
            st = R.PeriodicState(kk, Lv, n)
            ref = R.ptilde_from_equation(st)
            got = _num(paper, {k: sp.Float(str(kk), 30), q: sp.Float(str(st.q), 30)})
            worst = max(worst, float(abs(got - ref) / abs(ref)))
    ok = exact and worst < 1e-20
    return Outcome("holds" if ok else "wrong", sp.sstr(b.Ptilde),
                   {"exact": exact, "max_rel_diff_vs_numeric_Ptilde": worst,
                    "route": "solved from the reduced residual of Eq. (main-equation); numerically from mpmath.diff"},
                   corrected=None if ok else f"Ptilde = {b.Ptilde}")


@claim("membrane-eq", SEC, "any solution of Eq. (pendule) solves Eq. (main-equation) with Ptilde of Eq. (eq-p0)",
       paper=_paper_ptilde, mutation=perturb())
def _membrane(ctx, paper):
    b = ctx.periodic
    res = sp.simplify(b.main_residual.subs(M.Ptilde, paper))
    worst = 0.0
    with mpmath.workdps(30):
        for kk, n, Lv in _samples():
            st = R.PeriodicState(kk, Lv, n)
            Pt = _num(paper, {k: sp.Float(str(kk), 30), q: sp.Float(str(st.q), 30)})
            for frac in ("0.21", "0.55", "0.87"):
                worst = max(worst, float(abs(R.main_equation_residual(st, -Lv / 2 + Lv * mpmath.mpf(frac), Pt))))
    ok = res == 0 and worst < 1e-18
    return Outcome("holds" if ok else "wrong", f"reduced residual: {res}",
                   {"exact_residual": str(res), "max_abs_residual_numeric_30dps": worst,
                    "note": "shown directly for phi = 2 asin(k sn(q s)); the paper's route through Eq. (energy) is not needed"},
                   corrected=None if ok else "residual nonzero")


# --- profile and its second derivative ---------------------------------------------
def _sign_outcome(name, derived, paper, ev, corrected_text):
    """holds if derived = paper, holds-with-correction if derived = -paper (a sign), wrong otherwise."""
    ratio = sp.simplify(derived / paper)
    ev["ratio_derived_over_paper"] = str(ratio)
    if ratio == 1:
        return Outcome("holds", sp.sstr(derived), ev)
    if ratio == -1:
        return Outcome("holds-with-correction", f"{name} = {sp.sstr(derived)}", ev, corrected=corrected_text)
    return Outcome("wrong", f"{name} = {sp.sstr(derived)}", ev, corrected=f"{name} = {sp.sstr(derived)}")


@claim("profile-period", SEC, "h(s) = (2k/q)[cn(q(s + s0), k) - cn(q(-L/2 + s0), k)]", paper=paper_profile,
       mutation=perturb(), corrected=lambda: -paper_profile())
def _profile(ctx, paper):
    b = ctx.periodic
    F = b.h_antiderivative
    # Numeric: h by quadrature of sin(phi) against the transcribed formula (s0 = 0, n odd).
    f = lambdify((k, q, u), paper, "mpmath")
    with mpmath.workdps(30):
        kk, n, Lv = _samples()[0]
        st = R.PeriodicState(kk, Lv, n)
        sv = mpmath.mpf("1.1")
        ref = R.h_quadrature(st, sv)
        printed = f(kk, st.q, st.q * sv) - f(kk, st.q, -st.q * Lv / 2)
    ev = {"derived_antiderivative": sp.sstr(F), "h_quadrature": float(ref), "paper_formula": float(printed),
          "at": "k=0.15, L=7 pi, n=7, s=1.1"}
    return _sign_outcome("h(s)", F, paper, ev,
                         "h(s) = -(2k/q)[cn(q(s+s0),k) - cn(q(-L/2+s0),k)]: with phi = 2 asin(k sn), "
                         "sin(phi) = 2k sn dn and d cn/du = -sn dn, so the printed sign is reversed "
                         "(the printed h is the mirror image h -> -h, i.e. the solution with k -> -k)")


@claim("ypp-period", SEC, "h''(s) = 2kq cn(q(s+s0),k)(2 dn^2(q(s+s0),k) - 1)", paper=paper_ypp, mutation=perturb())
def _ypp(ctx, paper):
    b = ctx.periodic
    same = _exact_zero(b.h_second_derivative - paper)
    opposite = _exact_zero(b.h_second_derivative + paper)
    ev = {"derived": sp.sstr(b.h_second_derivative), "equals_paper": same, "equals_minus_paper": opposite}
    if same:
        return Outcome("holds", sp.sstr(b.h_second_derivative), ev)
    if opposite:
        return Outcome("holds-with-correction", sp.sstr(b.h_second_derivative), ev,
                       corrected="h'' = -2kq cn(2 dn^2 - 1): consistent with the printed (sign-reversed) h of "
                                 "Eq. (profile-period), opposite to h = int sin(phi); the zeros, which are what "
                                 "the hinged conditions use, are unaffected")
    return Outcome("wrong", sp.sstr(b.h_second_derivative), ev, corrected=f"h'' = {b.h_second_derivative}")


@claim("text:dn-factor", SEC, "dn varies between (1-k^2)^(1/2) and 1, so 2 dn^2 - 1 does not vanish for k < 1/sqrt(2)", kind="text",
       paper=paper_dn_factor, mutation=perturb(at="k_max"))
def _dn_factor(ctx, paper):
    # dn^2 = 1 - k^2 sn^2 with sn^2 in [0, 1]: the range of dn at its extremes sn = 0, 1
    lo, hi = paper["dn_range"]
    range_ok = _exact_zero(sp.sqrt(1 - k**2 * sn(K(_m), _m) ** 2) - lo) and _exact_zero(dn(0, _m) - hi)
    # 2 dn^2 - 1 >= 2 (1 - k^2) - 1 = 1 - 2k^2, zero at the critical modulus
    lower = sp.expand(2 * (1 - k**2) - 1)
    crit = sp.solve(sp.Eq(lower, 0), k)
    k_max = sp.sympify(paper["k_max"])
    # sharp: just below the transcribed k_max the factor keeps its sign on [0, K], just above it changes sign
    with mpmath.workdps(20):
        mins = {}
        for side, fac in (("below", "0.99"), ("above", "1.01")):
            kk = mpmath.mpf(str(sp.N(k_max, 25))) * mpmath.mpf(fac)
            if not 0 < kk < 1:
                mins[side] = None
                continue
            K_ = mpmath.ellipk(kk**2)
            mins[side] = float(min(2 * mpmath.ellipfun("dn", K_ * j / 200, m=kk**2) ** 2 - 1 for j in range(201)))
    sharp = mins["below"] is not None and mins["below"] > 0 and mins["above"] is not None and mins["above"] < 0
    ok = range_ok and crit == [k_max] and sharp
    return Outcome("holds" if ok else "wrong", f"2 dn^2 - 1 >= {lower}, zero at k = {crit}",
                   {"dn_range_matches": range_ok, "min_on_[0,K]_at_0.99_k_max": mins["below"],
                    "min_on_[0,K]_at_1.01_k_max": mins["above"]},
                   corrected=None if ok else f"2 dn^2 - 1 keeps its sign for k < {crit}")


# --- hinged conditions and the quantization -----------------------------------------
def _hinged_table(nmax=8):
    table = {}
    for nv in range(1, nmax + 1):
        hc = PB.hinged_check(nv)
        table[nv] = {key: str(val) for key, val in hc.items()}
    return table


@lru_cache(maxsize=None)
def _hinged_at(qL_over_2K, shift):
    """h(+L/2) - h(-L/2) and h''(+-L/2) for q = (qL_over_2K) 2K/L and q s0 = shift (SymPy, exact)."""
    b = derive_periodic()
    F, Fpp = b.h_antiderivative, b.h_second_derivative
    ends = {e: e * qL_over_2K * K(_m) + shift for e in (1, -1)}
    vals = {"h(+L/2)": sp.simplify(F.subs(u, ends[1]) - F.subs(u, ends[-1])),
            "h''(+L/2)": sp.simplify(Fpp.subs(u, ends[1])), "h''(-L/2)": sp.simplify(Fpp.subs(u, ends[-1]))}
    return {key: str(v) for key, v in vals.items()}


def _family_ok(qp, shift, p_value):
    n_of_p = sp.simplify(qp.subs(_p, p_value) * L / (2 * K(_m)))
    if not (n_of_p.is_integer and n_of_p >= 1):
        return n_of_p, None
    row = _hinged_at(n_of_p, sp.sympify(shift))
    return n_of_p, all(v == "0" for v in row.values())


@claim("q-s0", SEC, "q = 2(2p+1)K/L with s0 = 0; q = 2(2p)K/L with q s0 = K; p strictly positive",
       paper=paper_q_s0, mutation=perturb(at=("odd", "q")), corrected=corrected_q_s0)
def _q_s0(ctx, paper):
    rows, ok_families, derived_min = {}, True, {}
    for fam in ("odd", "even"):
        spec = paper[fam]
        found = {}
        for pv in range(0, 5):
            n_of_p, hinged = _family_ok(spec["q"], spec["q_s0"], pv)
            found[pv] = {"n": str(n_of_p), "hinged": hinged}
        valid = [pv for pv, r in found.items() if r["hinged"]]
        derived_min[fam] = min(valid) if valid else None
        # from the smallest valid p on, every p must be a mode (no gaps)
        ok_families &= bool(valid) and valid == list(range(valid[0], 5))
        rows[fam] = found
    covered = sorted(int(sp.sympify(r["n"])) for fam in rows for r in rows[fam].values() if r["hinged"])
    ok_families &= covered[:8] == list(range(1, 9))
    ev = {"by_family_and_p": rows, "smallest_p_derived": derived_min,
          "smallest_p_printed": {fam: paper[fam]["p_min"] for fam in ("odd", "even")},
          "note": "the conditions hold for n = 1 (p = 0) too, which Eq. (def-q) includes; "
                  "'p strictly positive' must read p >= 0 for the symmetric family"}
    if not ok_families:
        return Outcome("wrong", "hinged conditions fail for a family", ev, corrected="see by_family_and_p")
    if all(paper[fam]["p_min"] == derived_min[fam] for fam in ("odd", "even")):
        return Outcome("holds", "both families hinged from their smallest p on", ev)
    return Outcome("holds-with-correction", "h(+-L/2) = h''(+-L/2) = 0 for q = 2nK/L, shift eps K, n = 1..8", ev,
                   corrected="q = 2(2p+1)K/L with s0 = 0 for p >= 0 (p = 0 is the mode n = 1 of Eq. (def-q)), "
                             "q = 2(2p)K/L with q s0 = K for p >= 1")


@claim("def-q", SEC, "q = 2 n K(k)/L, n = 1, 2, 3, ...; eps = (1 + (-1)^n)/2", paper=paper_def_q, mutation=perturb(at="q"))
def _def_q(ctx, paper):
    table = {}
    for nv in range(1, 9):
        n_of = sp.simplify(paper["q"].subs(_n, nv) * L / (2 * K(_m)))
        shift = sp.simplify(paper["eps"].subs(_n, nv)) * K(_m)
        table[nv] = _hinged_at(n_of, shift) if n_of.is_integer else {"q L/(2K)": str(n_of)}
    ok = all(row.get("h(+L/2)") == "0" and row.get("h''(+L/2)") == "0" and row.get("h''(-L/2)") == "0"
             for row in table.values())
    return Outcome("holds" if ok else "wrong", "hinged conditions verified for n = 1..8 with the layer's quarter-period values",
                   {"hinged_values_by_n": table}, corrected=None if ok else "fails")


@claim("phi-profile-period-hinged", SEC, "phi(s) = 2 asin[k sn(q s + eps K, k)]", paper=paper_phi_hinged, mutation=perturb())
def _phi_hinged(ctx, paper):
    # The transcribed phi with q = 2 n K/L: it must solve Eq. (pendule) and have phi' = 0 at s = +-L/2
    # (zero bending moment; then h'' = cos(phi) phi' = 0 at the ends).
    rows, ok = {}, True
    for nv in range(1, 9):
        eps_v = (1 + (-1) ** nv) // 2
        qv = 2 * nv * K(_m) / L
        ph = sp.sympify(paper).subs({_eps: eps_v, q: qv})
        d1 = sp.diff(ph, _s)
        res = jacobi_reduce(sp.expand(sp.expand_trig(sp.diff(d1, _s) + qv**2 * sp.sin(ph))))
        ends = [sp.simplify(jacobi_reduce(sp.expand_trig(d1)).subs(_s, e * L / 2)) for e in (1, -1)]
        good = sp.simplify(res) == 0 and all(e == 0 for e in ends)
        rows[nv] = {"pendulum_residual": sp.sstr(sp.simplify(res)), "phi'(+-L/2)": [sp.sstr(e) for e in ends]}
        ok &= good
        if not good:
            break
    return Outcome("holds" if ok else "wrong", "2 asin(k sn(q s + eps K | k^2)) with hinged ends",
                   {"by_n": rows, "derived_table": _hinged_table()}, corrected=None if ok else "fails")


@claim("profile-period-hinged", SEC, "h(s) = (2k/q) cn(q s + eps K, k)", paper=paper_profile_hinged, mutation=perturb(),
       corrected=lambda: -paper_profile_hinged())
def _profile_hinged(ctx, paper):
    b = ctx.periodic
    F = b.h_antiderivative
    consts = {nv: PB.hinged_check(nv)["F(-L/2)"] for nv in range(1, 7)}
    ev = {"derived": f"{F} (u = q s + eps K), h(-L/2) constant = {consts}"}
    return _sign_outcome("h(s)", F, paper, ev, "h(s) = -(2k/q) cn(q s + eps K, k) (sign, as in Eq. profile-period)")


@lru_cache(maxsize=None)
def _node_counts():
    counts = {}
    with mpmath.workdps(20):
        for nv in range(1, 9):
            kk = mpmath.mpf("0.3")
            Lv = nv * mpmath.pi
            st = R.PeriodicState(kk, Lv, nv)
            # zeros of h = c cn(q s + eps K): count sign changes on a fine grid plus the two ends
            N = 400 * nv
            vals = [mpmath.ellipfun("cn", st.q * (-Lv / 2 + Lv * (j + mpmath.mpf(1) / 2) / N) + st.shift, m=kk**2) for j in range(N)]
            interior = sum(1 for a, c in zip(vals, vals[1:]) if a * c < 0)
            counts[nv] = interior + 2
    return counts


@claim("text:nodes", SEC, "the number of nodes of the solution is n + 1 (counting the two ends)", kind="text",
       paper=paper_nodes, mutation=perturb())
def _nodes(ctx, paper):
    counts = _node_counts()
    ok = all(sp.sympify(paper).subs(_n, nv) == c for nv, c in counts.items())
    return Outcome("holds" if ok else "wrong", f"nodes by n: {counts}", {"route": "sign changes of cn on a grid, k = 0.3"},
                   corrected=None if ok else f"nodes: {counts}")


# --- Sec. III.B: end values, load, displacement ---------------------------------------
@claim("text:hinged-end-values", SEC_P, "cos phi(L/2) = 1 - 2k^2, phi''(L/2) = -+ 2kq^2 sqrt(1-k^2), sin phi(L/2) = +- 2k sqrt(1-k^2)", kind="text",
       paper=paper_end_values, mutation=perturb(at="cos_phi"))
def _end_values(ctx, paper):
    rows = {}
    ok = True
    for nv in (1, 2, 3, 4):
        ev = PB.end_values(n_value=nv)
        c_ok = sp.simplify(ev["cos_phi"] - paper["cos_phi"]) == 0
        sgn = sp.simplify(ev["sin_phi"] / paper["sin_phi"])
        d_ok = sp.simplify(ev["phi_dd"] - sgn * paper["phi_dd"]) == 0
        ok &= c_ok and d_ok and sgn in (1, -1)
        rows[nv] = {key: str(val) for key, val in ev.items() if key != "P"}
    return Outcome("holds" if ok else "wrong", "end values for n = 1..4", {"by_n": rows},
                   corrected=None if ok else "end values differ")


@claim("p-periodic", SEC_P, "P = q^2 + (1 - 2k^2) q^-2", paper=_paper_P, mutation=perturb())
def _p_periodic(ctx, paper):
    b = ctx.periodic
    exact = sp.simplify(b.P - paper) == 0
    per_n = {nv: str(sp.simplify(PB.end_values(n_value=nv)["P"].subs(M.Ptilde, b.Ptilde) - b.P)) for nv in (1, 2, 3, 4)}
    worst = 0.0
    with mpmath.workdps(30):
        for kk, n, Lv in _samples():
            st = R.PeriodicState(kk, Lv, n)
            ref = R.load_hinged(st)
            got = _num(paper, {k: sp.Float(str(kk), 30), q: sp.Float(str(st.q), 30)})
            worst = max(worst, float(abs(got - ref) / abs(ref)))
    ok = exact and worst < 1e-18 and all(v == "0" for v in per_n.values())
    return Outcome("holds" if ok else "wrong", sp.sstr(b.P),
                   {"exact": exact, "same_at_both_parities": per_n, "max_rel_diff_vs_numeric_P_hinged": worst,
                    "route": "model's Eq. (P-hinged) at the end with derived Ptilde; numeric: mpmath.diff of phi at s = L/2"},
                   corrected=None if ok else f"P = {b.P}")


@claim("delta-period", SEC, "Delta = 2k^2 int sn^2 ds = 2L - (2/q){E(q(s+s0),k)} between the ends",
       paper=paper_delta_period, mutation=perturb(at="integrand"))
def _delta_period(ctx, paper):
    b = ctx.periodic
    a = _exact_zero(b.one_minus_cos_phi - paper["integrand"])
    c = _exact_zero(b.one_minus_cos_phi - 2 * (1 - dn(u, _m) ** 2))
    # d/ds of the transcribed antiderivative is the integrand (u = q s)
    anti = _exact_zero(sp.diff(paper["antiderivative"], _s).subs(_s, u / q) - paper["integrand"])
    ok = a and c and anti
    return Outcome("holds" if ok else "wrong", "1 - cos(phi) = 2 k^2 sn^2 = 2 (1 - dn^2); int dn^2 = Jacobi epsilon",
                   {"1-cos=2k^2sn^2": a, "1-cos=2(1-dn^2)": c, "antiderivative_differentiates_to_integrand": anti},
                   corrected=None if ok else "integrand differs")


@claim("delta-period-final", SEC_P, "Delta = 2L (1 - E(k)/K(k)) for both parities", paper=_paper_delta, mutation=perturb())
def _delta_final(ctx, paper):
    b = ctx.periodic
    exact = sp.simplify(b.Delta - paper) == 0
    worst = 0.0
    with mpmath.workdps(30):
        for kk, n, Lv in _samples():
            st = R.PeriodicState(kk, Lv, n)
            ref = R.delta_quadrature(st)
            got = _num(paper, {k: sp.Float(str(kk), 30), L: sp.Float(str(Lv), 30)})
            worst = max(worst, float(abs(got - ref) / abs(ref)))
    ok = exact and worst < 1e-20
    ev = {"exact": exact, "max_rel_diff_vs_quadrature": worst,
          "route": "Jacobi epsilon at (n + eps)K and (eps - n)K for n = 1..4; quadrature of 1 - cos(phi)"}
    plot = _plot_branch(ctx)
    if plot:
        ev["plot"] = plot
    return Outcome("holds" if ok else "wrong", sp.sstr(b.Delta), ev, corrected=None if ok else f"Delta = {b.Delta}")


@claim("p-period-final", SEC_P, "P = (4/pi^2) K^2 + pi^2 (1 - 2k^2)/(4 K^2) for L = N pi", paper=_paper_P_final, mutation=perturb())
def _p_final(ctx, paper):
    b = ctx.periodic
    exact = sp.simplify(b.P_commensurate - paper) == 0
    return Outcome("holds" if exact else "wrong", sp.sstr(b.P_commensurate), {"exact": exact, "route": "p-periodic at q = 2K/pi"},
                   corrected=None if exact else f"P = {b.P_commensurate}")


# --- small-k series -----------------------------------------------------------------
@claim("text:small-k-series", SEC_P, "Delta = L k^2 + O(k^4), P = 2 - 2k^2 + O(k^4)", kind="text",
       paper=paper_small_k, mutation=perturb(at=("P", 0)))
def _small_k(ctx, paper):
    b = ctx.periodic
    d = PB.series_in_k(b.Delta / L, 6)
    p = PB.series_in_k(b.P_commensurate, 6)
    checks = {}
    for name, ser in (("Delta/L", d), ("P", p)):
        lead, rem = paper[name]
        # every term below the remainder's order must match, and the remainder must start at that order
        trunc = sum(ser.coeff(k, j) * k**j for j in range(rem))
        checks[name] = sp.expand(trunc - lead) == 0 and ser.coeff(k, rem) != 0
    ok = all(checks.values())
    return Outcome("holds" if ok else "wrong", f"Delta/L = {d} + O(k^8); P = {p} + O(k^8)",
                   {"Delta_over_L_series": str(d), "P_series": str(p), "matches": checks},
                   corrected=None if ok else "series differ")


@claim("pressure-wrinkle", SEC_P, "P ~ 2 (1 - Delta/L)", paper=paper_pressure_wrinkle, mutation=perturb())
def _pressure_wrinkle(ctx, paper):
    s = PB.series_in_delta(3)
    P3 = s["P"]
    lead_ok = sp.expand(P3.coeff(PB.delta_ratio, 0) + P3.coeff(PB.delta_ratio, 1) * PB.delta_ratio - paper) == 0
    nxt = P3.coeff(PB.delta_ratio, 2)
    return Outcome("holds-at-leading-order" if lead_ok else "wrong", f"P = {P3} + O(delta^4), delta = Delta/L (L = N pi)",
                   {"next_coefficient": str(nxt)}, corrected=None if lead_ok else f"P = {P3}")


@claim("text:amplitude-periodic", SEC_P, "A = pi k/K(k) ~ 2 sqrt(Delta/L) for L = N pi", kind="text",
       paper=paper_amplitude, mutation=perturb(at="A"))
def _amp(ctx, paper):
    b = ctx.periodic
    exact = sp.simplify(b.amplitude - paper["A"]) == 0
    s = PB.series_in_delta(3)["A_over_sqrt_delta"]
    lead = s.coeff(PB.delta_ratio, 0)
    ok = exact and sp.simplify(lead - paper["A/sqrt(Delta/L)"]) == 0
    return Outcome("holds-at-leading-order" if ok else "wrong", f"A = {b.amplitude}; A/sqrt(delta) = {s} + O(delta^3)",
                   {"exact_closed_form": exact, "series": str(s)}, corrected=None if ok else "amplitude differs")


@claim("small-wrinkle-sym", SEC_P, "h(s) = A cos(s), symmetric profile (small confinement)",
       paper=lambda: sp.cos(M.s), mutation=perturb())
def _small_sym(ctx, paper):
    return _small_profile(ctx, odd=True, want=paper)


@claim("small-wrinkle-asym", SEC_P, "h(s) = A sin(s), antisymmetric profile (small confinement)",
       paper=lambda: sp.sin(M.s), mutation=perturb())
def _small_asym(ctx, paper):
    return _small_profile(ctx, odd=False, want=paper)


def _small_profile(ctx, odd, want):
    b = ctx.periodic
    # h = F(q s + eps K) with q = 2K/pi (L = N pi); at k -> 0, q -> 1, K -> pi/2.
    F = b.h_antiderivative
    A = 2 * k / q
    shift = 0 if odd else K(_m)
    ssym = M.s
    shape = sp.simplify((F / A).subs(u, q * ssym + shift))
    # h/A = -cn(...) exactly, so k -> 0 is a substitution (cn(u, 0) = cos u).
    lim = sp.simplify(shape.subs(q, 2 * K(_m) / sp.pi).subs(k, 0))
    if sp.simplify(lim - want) == 0:
        return Outcome("holds-at-leading-order", f"h/A -> {lim} as k -> 0", {"limit": str(lim)})
    if sp.simplify(lim + want) == 0:
        return Outcome("holds-at-leading-order", f"h/A -> {lim} as k -> 0",
                       {"limit": str(lim), "note": "opposite sign to the printed profile: the printed one is its mirror "
                                                   "image h -> -h (phi -> -phi), itself a solution; see profile-period"})
    return Outcome("wrong", f"h/A -> {lim}", {"limit": str(lim)}, corrected=f"h/A -> {lim}")


# --- figure: the periodic branch P(Delta), closed form against the references --------
def _plot_branch(ctx, name="periodic_P_Delta.png"):
    """P(Delta) for L = 7 pi (L/lambda = 3.5), modes n = 6, 7, 8; circles from references."""
    plt = ctx.pyplot()
    if plt is None:
        return None
    import numpy as np

    from asymptotics import wrinkle as W

    Lv = 7 * np.pi
    ks = np.linspace(0, 0.5, 200)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    lam = 2 * np.pi
    for nv, style in ((6, "--"), (7, "-"), (8, ":")):
        ax.plot(W.delta_over_L(ks) * Lv / lam, W.load(ks, Lv, nv), style, label=f"closed form, n = {nv}")
    pts = []
    with mpmath.workdps(20):
        for kk in (0.1, 0.2, 0.3, 0.4):
            st = R.PeriodicState(mpmath.mpf(kk), mpmath.mpf(Lv), 7)
            pts.append((float(R.delta_quadrature(st)) / lam, float(R.load_hinged(st))))
    ax.plot(*zip(*pts), "o", mfc="none", color="k", label="quadrature + Eq. (P-hinged), n = 7")
    ax.set_xlabel(r"$\Delta/\lambda$")
    ax.set_ylabel("P")
    ax.set_title(r"periodic branch, $L/\lambda = 3.5$")
    ax.legend(fontsize=8)
    return ctx.save_figure(fig, name)
