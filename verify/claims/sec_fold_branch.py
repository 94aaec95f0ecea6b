"""Claims of Sec. IV (the fold branch), Sec. V B (matching) and Sec. VI (experimental numbers).

Each check compares the derivation of :mod:`asymptotics.fold` with the paper's
statement (transcribed below) exactly, and numerically at 30 digits against
references that share no code with it:

* the **orbit quadrature** (:func:`_orbit`): the amplitude equation as printed,
  Eq. (amplitude), H'' = H/4 - H^3/8, has the first integral
  H'^2 = (gamma/2)(y_max - y)(y - y_min), y = H^2; with
  y = y_min + (y_max - y_min) sin^2(theta) the half period (maximum to
  minimum), int H^2 dS and int g dS over it are smooth quadratures in theta.
  No Jacobi function or elliptic integral enters;
* the **profile quadrature** (:func:`_profile_delta`): the displacement
  Delta = int (1 - sqrt(1 - h'^2)) ds and its leading part int h'^2/2 ds of the
  printed profile h = eps cos(s) H_1(eps s), with mpmath's Jacobi functions,
  over the fast oscillations of a sheet of length L = N pi (N odd);
* mpmath's own ``ellipk``/``ellipe``/``ellipfun`` for closed forms and
  ``mpmath.diff`` for derivatives;
* the infinite-sheet fold (Diamant & Witten 2011), phi = 4 atan[(q/k) sin(k s)/cosh(q s)]
  with k^2 + q^2 = 1, checked here to solve Eq. (main-equation) with
  Ptilde = 2 - 4 q^2 (:func:`_breather`).

"""

from __future__ import annotations

from functools import lru_cache

import mpmath
import sympy as sp

from asymptotics import fold as F
from asymptotics import periodic as PB
from asymptotics.fold import L, S, eps, kappa, m, r, s
from asymptotics.jacobi import E, K, dn, jacobi_epsilon
from asymptotics.printing import lambdify

from .base import Outcome, agrees_with_printed, claim, negate, perturb, printed, relation_holds, replace, scale
from .compare import compare

SEC = "sec_fold"
SEC_P = "sec_pressure_fold"
SEC_0 = "sec_limit_m0"
SEC_M = "sec_matching"
SEC_D = "sec_discuss"

lam = 2 * sp.pi  # lambda in units of lambda/(2 pi)
_x = sp.Symbol("x", positive=True)  # (Delta - Delta_F)/L
_RANGES = {m: (0.05, 0.95), L: (20.0, 200.0), s: (-3.0, 3.0), eps: (0.01, 0.3), kappa: (0.3, 0.7), S: (-3.0, 3.0)}

# Sheet lengths for the numeric checks: L/lambda = 10.5 (the paper's Figs. 3-4) and a
# longer sheet, both L = N pi with N odd; parameters m in the weak, middle, strong range.
_L_FIG = 21
_SAMPLES_M = ("0.05", "0.3", "0.8")


def _branch():
    return F.derive()


def _cmp(a, b, **kw):
    return compare(a, b, ranges=_RANGES, **kw)


# --------------------------------------------------------------------------- references
# Eq. (amplitude) as printed: H'' + H^3/8 - H/4 = 0, i.e. beta = 1/4, gamma = 1/8.
_BETA = mpmath.mpf(1) / 4
_GAMMA = mpmath.mpf(1) / 8


# The consistently scaled G_1 density (a, b, c) = (1, 1/4, 1/16): twice the printed Eq. (energy4)
# (the factor fixed by dG/dP = -Delta on the wrinkles, see asymptotics.fold.wrinkle_consistency).
_DENSITY = (mpmath.mpf(1), mpmath.mpf(1) / 4, mpmath.mpf(1) / 16)


def _orbit(Hmax, density=_DENSITY):
    """Half period T, int H^2 dS and int g dS from the maximum Hmax to the minimum of the orbit.

    ``density`` = (a, b, c) of g = a H'^2 + b H^2 - c H^4 (default: the
    consistently scaled one, twice the printed Eq. (energy4)).
    """
    a, b, c = density
    ymax = mpmath.mpf(Hmax) ** 2
    ymin = 2 * _BETA / _GAMMA - ymax
    if not 0 <= ymin < ymax:
        raise ValueError("not a dn-type orbit")
    w = mpmath.sqrt(_GAMMA / 2)

    def y(th):
        return ymin + (ymax - ymin) * mpmath.sin(th) ** 2

    T = mpmath.quad(lambda th: 1 / (w * mpmath.sqrt(y(th))), [0, mpmath.pi / 2])
    I2 = mpmath.quad(lambda th: mpmath.sqrt(y(th)) / w, [0, mpmath.pi / 2])

    def g(th):
        yy = y(th)
        hp2 = _GAMMA / 2 * (ymax - yy) * (yy - ymin)
        return (a * hp2 + b * yy - c * yy**2) / (w * mpmath.sqrt(yy))

    Ig = mpmath.quad(g, [0, mpmath.pi / 2])
    return T, I2, Ig


def _hmax(mv):
    """The envelope maximum H_1(0) = 4 kappa of Eq. (amplitudesolution), as printed."""
    return 2 / mpmath.sqrt(2 - mpmath.mpf(mv))


def _state(mv, Lv):
    """Load deficit eps, Delta (leading order) of the lowest mode from the orbit quadrature."""
    T, I2, Ig = _orbit(_hmax(mv))
    e = 2 * T / Lv  # eps L/2 = half period
    return {"eps": e, "P": 2 - e**2, "Delta": e * I2 / 2, "G": e**3 * 2 * Ig, "T": T}


def _profile(mv, Lv):
    """h(s) and h'(s) of Eq. (localized-profile-multiscale) with mpmath (kappa, eps as printed)."""
    mv = mpmath.mpf(mv)
    kap = 1 / (2 * mpmath.sqrt(2 - mv))
    e = 2 * mpmath.ellipk(mv) / (kap * Lv)

    def h(x):
        return 4 * kap * e * mpmath.ellipfun("dn", kap * e * x, m=mv) * mpmath.cos(x)

    def hp(x):
        u = kap * e * x
        sn_, cn_, dn_ = (mpmath.ellipfun(f, u, m=mv) for f in ("sn", "cn", "dn"))
        # d/dx dn(kappa eps x) = -m sn cn * kappa eps (DLMF 22.13.3)
        return 4 * kap * e * (-mv * sn_ * cn_ * kap * e * mpmath.cos(x) - dn_ * mpmath.sin(x))

    return h, hp, e, kap


@lru_cache(maxsize=None)
def _profile_delta(mv, N, dps=20):
    """(exact Delta, int h'^2/2, eps) by quadrature over L = N pi, one node per half wavelength.

    20 digits by default: the uses are differences of relative size eps^2 ~ 1e-2..1e-3.
    """
    with mpmath.workdps(dps):
        return _profile_delta_here(mv, N)


def _profile_delta_here(mv, N):
    Lv = N * mpmath.pi
    h, hp, e, _ = _profile(mv, Lv)
    nodes = mpmath.linspace(-Lv / 2, Lv / 2, N + 1)
    full = mpmath.quad(lambda x: 1 - mpmath.sqrt(1 - hp(x) ** 2), nodes)
    half = mpmath.quad(lambda x: hp(x) ** 2 / 2, nodes)
    return full, half, e


def _breather(q, quad_dps=None):
    """The infinite-sheet fold at the ambient precision (cached per precision); see :func:`_breather_at`."""
    return _breather_at(q, quad_dps, mpmath.mp.dps)


@lru_cache(maxsize=None)
def _breather_at(q, quad_dps, dps):
    """The infinite-sheet fold: phi, its residual in Eq. (main-equation), Delta, |h(0)|, Ptilde, h(s).

    Delta and h(0) are quadratures (nodes every pi up to where phi ~ exp(-q|s|) falls below the
    working precision); h(s) at a point is also given by Eq. (elastica-hydro) integrated once,
    h = -(phi''' + (phi'^2/2 + Ptilde) phi'), which holds with zero constant for decaying tails.
    ``quad_dps`` lowers the precision of the long quadratures (small q).
    """
    mpmath.mp.dps = dps  # the caller's precision (restored by its workdps)
    q = mpmath.mpf(q)
    k = mpmath.sqrt(1 - q**2)

    def phi(x):
        return 4 * mpmath.atan(q / k * mpmath.sin(k * x) / mpmath.cosh(q * x))

    Pt = 2 - 4 * q**2
    res = 0
    for x0 in ("0.7", "-2.3"):
        d = [mpmath.diff(phi, mpmath.mpf(x0), j) for j in range(5)]
        res = max(res, abs(d[4] + mpmath.mpf(3) / 2 * d[1] ** 2 * d[2] + Pt * d[2] + mpmath.sin(d[0])))

    def h_elastica(x):
        d = [mpmath.diff(phi, mpmath.mpf(x), j) for j in range(4)]
        return -(d[3] + (d[1] ** 2 / 2 + Pt) * d[1])

    with mpmath.workdps(quad_dps or mpmath.mp.dps):
        # phi ~ exp(-q |s|): cut where it is below 10^-(dps + 2)
        cut = (mpmath.mp.dps + 2) * mpmath.log(10) / q
        n_half = int(cut / mpmath.pi) + 1
        nodes = [mpmath.pi * j for j in range(-n_half, n_half + 1)]
        Delta = mpmath.quad(lambda x: 1 - mpmath.cos(phi(x)), nodes)
        h0 = mpmath.quad(lambda x: mpmath.sin(phi(x)), [n for n in nodes if n <= 0])
    return {"residual": res, "Delta": +Delta, "A0": abs(+h0), "Ptilde": Pt, "phi": phi, "h": h_elastica}


def _weak_closed(mv, Lv):
    """Delta(m), P(m) of Eqs. (Deltafold), (pressure-fold) with mpmath's K, E (used for series errors)."""
    Kv, Ev = mpmath.ellipk(mv), mpmath.ellipe(mv)
    return 16 * Kv * Ev / Lv, 2 - 16 * (2 - mv) * Kv**2 / Lv**2


# --------------------------------------------------------------------------- transcriptions
def _paper_kappa():
    return 1 / (2 * sp.sqrt(2 - m))


def _paper_H1():
    return 4 * kappa * dn(kappa * S, m)


def _paper_P():
    return 2 - 16 / L**2 * (2 - m) * K(m) ** 2


def _paper_Deltam():
    return 8 * kappa * eps * jacobi_epsilon(kappa * eps * L / 2, m)


def _paper_Deltafold():
    return 16 / L * K(m) * E(m)


def _paper_h_ms():
    return 4 * kappa * eps * dn(kappa * eps * s, m) * sp.cos(s)


def _paper_h():
    return 8 * K(m) / L * dn(2 * K(m) / L * s, m) * sp.cos(s)


def _paper_xi():
    return L / (2 * sp.sqrt(m) * K(m))


_n = sp.Symbol("n", positive=True, integer=True)
_hp = sp.Symbol("hp", real=True)  # h'(s) at one point
_D = sp.Symbol("Delta", positive=True)  # the displacement, for relations written in it
_DF = sp.Symbol("Delta_F", positive=True)


def paper_amplitudesolution():
    """Eq. (amplitudesolution): H_1 = 4 kappa dn(kappa S, m) and kappa(m)."""
    return {"H1": _paper_H1(), "kappa": _paper_kappa()}


def paper_twelve():
    """Footnote on the twelve Jacobi functions: which give a physical envelope, and which coincide with which."""
    return {"physical": ("dn",), "equivalent": {"dc": "dn"}}


def corrected_twelve():
    """The footnote corrected: three physical envelopes; dc, cd, nc coincide with dn, nd, cn (m -> 1 - m)."""
    return {"physical": ("cn", "dn", "nd"), "equivalent": {"dc": "dn", "cd": "nd", "nc": "cn"}}


def paper_higher_modes():
    """Footnote: the modes kappa eps L = 2 n K(m) with n > 1 have higher energy than n = 1."""
    return {"kappa eps L": 2 * _n * K(m), "assertion": ("energy of mode n > 1", ">", "energy of mode 1")}


def paper_bcm():
    """Eq. (bcm): kappa eps L = 2 K(m) (the right-hand side)."""
    return 2 * K(m)


def paper_delta_first_order():
    """Sec. IV B: Delta ~ (1/2) int h'^2 ds, the leading integrand in h'."""
    return _hp**2 / 2


def paper_critical_disp():
    """Eq. (critical-disp): Delta_F = Delta(m = 0) = 4 pi^2/L = lambda^2/L, and Delta(m) increases."""
    return {"Delta_F": 4 * sp.pi**2 / L, "Delta_F_lambda": lam**2 / L, "monotone": ("dDelta/dm", ">", 0)}


def paper_expansion_delta():
    """Eq. (expansion-delta-loc): (Delta through m^2, order of the remainder)."""
    return (4 * sp.pi**2 / L + sp.pi**2 * m**2 / (8 * L), 3)


def paper_expansion_p():
    """Eq. (expansion-p-loc): (P through m^2, order of the remainder)."""
    return (2 - 8 * sp.pi**2 / L**2 - 3 * sp.pi**2 * m**2 / (4 * L**2), 3)


def paper_p_delta_weak():
    """Sec. IV B: P ~ 2 - 2 Delta_F/L - 6 (Delta - Delta_F)/L, x = (Delta - Delta_F)/L."""
    return 2 - 2 * _DF / L - 6 * _x


def paper_profile_m0():
    """Sec. IV B: h = (4 pi/L) cos(s) at m = 0, the same as sqrt(2) eps cos(s)."""
    return {"h": 4 * sp.pi / L * sp.cos(s), "h_eps": sp.sqrt(2) * eps * sp.cos(s)}


def paper_a0a1_m():
    """Eqs. (A0-A1-m) (commented out): A0, A1 through O(m)."""
    return {"A0": 4 * sp.pi / L + sp.pi * m / L, "A1": 4 * sp.pi / L + sp.cos(2 * sp.pi**2 / L) * sp.pi * m / L}


def paper_a0a1_delta():
    """Eq. (A0-A1-delta): A0, A1 in x = (Delta - Delta_F)/L."""
    return {"A0": 4 * sp.pi / L + 2 * sp.sqrt(2) * sp.sqrt(_x),
            "A1": 4 * sp.pi / L + 2 * sp.sqrt(2) * sp.cos(2 * sp.pi**2 / L) * sp.sqrt(_x)}


def paper_strong():
    """Sec. IV B, m -> 1: Delta ~ (16/L) K(m), 2 - P ~ (16/L^2) K(m)^2."""
    return {"Delta": 16 * K(m) / L, "2-P": 16 * K(m) ** 2 / L**2}


def paper_p_infinite():
    """Eq. (p-infinite): P = 2 - Delta^2/16 = 2 - (pi^2/4)(Delta/lambda)^2."""
    return {"P": 2 - _D**2 / 16, "P_lambda": 2 - sp.pi**2 / 4 * (_D / lam) ** 2}


def paper_profile_infinite():
    """Sec. IV B, m -> 1: h = (Delta/2) cos(s)/cosh(s/xi), xi = 8/Delta."""
    xi_ = sp.Symbol("xi", positive=True)
    return {"h": (_D / 2) * sp.cos(s) / sp.cosh(s / xi_), "xi": 8 / _D, "_xi": xi_}


def paper_a0m1():
    """Eq. (A_0m1): A0 = Delta/2 as m -> 1."""
    return _D / 2


def paper_p_small():
    """Eq. (P-small-wrinkles): P = 2(1 - Delta/L), A0 = 2 (Delta/L)^(1/2), h = A0 cos(s)."""
    return {"P": 2 * (1 - PB.delta_ratio), "A0/sqrt(Delta/L)": sp.Integer(2), "shape": sp.cos(s)}


def paper_p_above():
    """Eq. (P-above-transition) with the values at the transition."""
    return {"P": 2 * (1 - _DF / L) - 6 * _x, "A0": 2 * lam / L + 2 * sp.sqrt(2) * sp.sqrt(_x),
            "h_F": 2 * lam / L * sp.cos(s), "Delta_F": lam**2 / L, "P_F": 2 - 2 * lam**2 / L**2}


def paper_slopes():
    """Sec. V B: dP/dDelta = -2/L at Delta_F^- and -6/L at Delta_F^+."""
    return (-2 / L, -6 / L)


def paper_m_exp():
    """Sec. VI: M_exp = (1/2) sin^2(lambda pi/(2L)) m + ..., whose leading term in 1/L is pi^2 lambda^2 m/(8 L^2)."""
    return {"coefficient_of_m": sp.Rational(1, 2) * sp.sin(lam * sp.pi / (2 * L)) ** 2,
            "leading_in_1/L": sp.pi**2 * lam**2 / (8 * L**2)}


def paper_m_exp_delta():
    """Sec. VI: M_exp = (pi^2/sqrt(2)) (lambda/L) x^(1/2), x = (Delta - Delta_F)/L."""
    return sp.pi**2 / sp.sqrt(2) * lam / L * sp.sqrt(_x)


def paper_amplitude_predictions():
    """Sec. VI: A/lambda below Delta_F (in delta = Delta/L), A0/lambda and A1/lambda above (in x)."""
    return {"A/lambda": 1 / sp.pi * sp.sqrt(PB.delta_ratio),
            "A0/lambda": lam / (sp.pi * L) + sp.sqrt(2) / sp.pi * sp.sqrt(_x),
            "A1/lambda": lam / (sp.pi * L) + sp.sqrt(2) / sp.pi * sp.cos(2 * sp.pi**2 / L) * sp.sqrt(_x)}


def paper_observed_critical():
    """The commented-out footnote of Sec. VI, as printed."""
    return {"kappa~^2": 4 * m * K(m) ** 2 / L**2, "observable_if": ("kappa~", "<=", "1/L"), "m*": printed("0.1"),
            "P_F": {"relation": ">=", "factors": (printed("1.001"), printed("1.011")), "power_of_L": 1},
            "Delta_F": {"relation": ">=", "factors": (printed("1.0035"), printed("1.0039"))}}


def corrected_observed_critical():
    """The footnote corrected: kappa~ >~ 1/L, P_F <~ ... 8 pi^2/L^2, lower Delta factor 1.00035."""
    out = paper_observed_critical()
    out["observable_if"] = ("kappa~", ">=", "1/L")
    out["P_F"] = {"relation": "<=", "factors": (printed("1.001"), printed("1.011")), "power_of_L": 2}
    out["Delta_F"] = {"relation": ">=", "factors": (printed("1.00035"), printed("1.0039"))}
    return out


# =========================================================================== Sec. IV A
@claim("amplitudesolution", SEC, "H_1(S) = 4 kappa dn(kappa S, m), kappa = 1/(2 sqrt(2 - m))",
       paper=paper_amplitudesolution, mutation=perturb(at="kappa"))
def _amplitudesolution(ctx, paper):
    b = _branch()
    k_ok = sp.simplify(b.kappa - paper["kappa"]) == 0
    # the printed H_1 with the derived kappa: the same function of S
    A_ok = sp.simplify(paper["H1"].subs(kappa, b.kappa) - b.H1) == 0
    # Numeric: residual of Eq. (amplitude) as printed, for the transcribed H_1 and kappa, by mpmath.diff.
    Hp = lambdify((S, m), paper["H1"].subs(kappa, paper["kappa"]), "mpmath")
    worst = 0.0
    with mpmath.workdps(30):
        for mv, Sv in (("0.05", "0.7"), ("0.3", "-2.2"), ("0.8", "4.1")):
            mv = mpmath.mpf(mv)
            H = lambda x, mv=mv: Hp(x, mv)  # noqa: E731
            x0 = mpmath.mpf(Sv)
            res = mpmath.diff(H, x0, 2) + H(x0) ** 3 / 8 - H(x0) / 4
            worst = max(worst, float(abs(res)))
    ok = k_ok and A_ok and b.solution.residual == 0 and worst < 1e-20
    ev = {"kappa": str(b.kappa), "A": str(b.A), "kappa^2(m), A^2(m) solved": (str(b.solution.kappa2), str(b.solution.A2)),
          "density": b.density.source, "max_abs_residual_30dps": worst,
          "route": "H = A dn(kappa S) in the Euler-Lagrange equation of G_1, Jacobi normal form, solved for kappa^2, A^2"}
    return Outcome("holds" if ok else "wrong", f"H_1 = {b.H1}", ev,
                   corrected=None if ok else f"H_1 = {b.H1}")


@claim("footnote:jacobi-twelve", SEC,
       "of the twelve Jacobi functions only dn gives a physical envelope; dc gives the same; cn's amplitude decreases "
       "with displacement; the nine others diverge with L and/or are odd", kind="footnote",
       paper=paper_twelve, corrected=corrected_twelve,
       mutation=replace(lambda fams: tuple(sorted(fams))[:-1], at="physical", why="one physical family fewer"))
def _twelve(ctx, paper):
    derived, ev, corrected, physical, ok = _twelve_derived()
    ev = dict(ev)
    if not ok:
        return Outcome("wrong", derived, ev, corrected="numeric cross-checks failed")
    # the imaginary transformation pairs each of dc, cd, nc with a real family (m -> 1 - m)
    pairs = {"dc": "dn", "cd": "nd", "nc": "cn"}
    same_physical = tuple(sorted(paper["physical"])) == tuple(physical)
    same_pairs = dict(paper["equivalent"]) == pairs
    ev["printed"] = {"physical": list(paper["physical"]), "equivalent": dict(paper["equivalent"])}
    if same_physical and same_pairs:
        return Outcome("holds", derived, ev)
    return Outcome("holds-with-correction", derived, ev, corrected=corrected)


@lru_cache(maxsize=None)
def _twelve_derived():
    """The twelve families and their numeric cross-checks (independent of the transcription; cached)."""
    tw = F.twelve()
    table = {}
    for name, row in tw.items():
        sol = row["solution"]
        tr = row["trend"] or {}
        table[name] = {
            "f''": f"({sol.p}) f + ({sol.q}) f^3",
            "kappa^2": str(sol.kappa2), "A^2": str(sol.A2),
            "real kappa, A for m in": str(sol.real_range),
            "with kappa imaginary": (f"= {sol.imaginary['factor']} {sol.imaginary['partner']}(kappa' S | 1-m), real for m in "
                                     f"{sol.imaginary['range']}" if sol.imaginary["real"] else "no real envelope"),
            "parity": {1: "even", -1: "odd", 0: "none"}[sol.parity],
            "real poles": "none" if sol.bounded else str(sorted(sol.poles)) + " (offset, step) in K",
            "hinged": sol.quantization,
            "physical (real, even, bounded, hinged)": row["physical"],
            "trend": {k2: v for k2, v in tr.items() if k2 not in ("samples",)},
        }
    # Numeric: each real family solves Eq. (amplitude) (mpmath.diff), and the imaginary transformation
    # identities behind dc -> dn, cd -> nd, nc -> cn hold (mpmath at complex argument).
    worst = 0.0
    with mpmath.workdps(30):
        for name in ("dn", "nd", "cn", "sd"):
            sol = tw[name]["solution"]
            mv = mpmath.mpf("0.7")
            kap = mpmath.sqrt(mpmath.mpf(str(sp.N(sol.kappa2.subs(m, sp.Rational(7, 10)), 40))))
            A = mpmath.sqrt(mpmath.mpf(str(sp.N(sol.A2.subs(m, sp.Rational(7, 10)), 40))))
            f = lambda x, name=name: mpmath.ellipfun(name, x, m=mv)  # noqa: E731
            H = lambda x, f=f: A * f(kap * x)  # noqa: E731
            x0 = mpmath.mpf("1.3")
            worst = max(worst, float(abs(mpmath.diff(H, x0, 2) + H(x0) ** 3 / 8 - H(x0) / 4)))
        ident = 0.0
        for a_, b_ in (("dn", "dc"), ("cn", "nc"), ("nd", "cd")):
            for x0 in ("0.4", "1.9"):
                lhs = mpmath.ellipfun(a_, 1j * mpmath.mpf(x0), m=mpmath.mpf("0.3"))
                rhs = mpmath.ellipfun(b_, mpmath.mpf(x0), m=mpmath.mpf("0.7"))
                ident = max(ident, float(abs(lhs - rhs)))
        # nd is dn translated by a half period: nd(u) = dn(u + K)/sqrt(1 - m) (DLMF 22.4.iii)
        mv = mpmath.mpf("0.3")
        shift = float(abs(mpmath.ellipfun("nd", mpmath.mpf("0.9"), m=mv)
                          - mpmath.ellipfun("dn", mpmath.mpf("0.9") + mpmath.ellipk(mv), m=mv) / mpmath.sqrt(1 - mv)))
    energies = {x: {n: (None if (e := F.family_energy(n, x)) is None else float(e["(G-G_W)/eps^3"]))
                    for n in ("dn", "nd", "cn")} for x in ("0.5", "1.5", "2.5")}
    physical = sorted(n for n, row in tw.items() if row["physical"])
    ev = {"table": table, "max_abs_residual_real_families_30dps": worst, "imaginary_transformation_max_diff": ident,
          "nd_equals_translated_dn": shift,
          "(G-G_W)/eps^3 at tau/tau_F (equal load)": energies,
          "physical": physical}
    derived = ("real envelopes: dn (0<=m<=1), nd (m<1), cn and sd (m>1/2); via imaginary kappa dc = dn(|1-m), "
               "cd = nd(|1-m), nc = cn(|1-m), sd = sd(|1-m); sn, sc, ns, ds, cs none. Even, bounded, hinged: "
               + ", ".join(physical))
    corrected = ("Real envelopes come only from dn, nd, cn and sd (dc, cd, nc give the same ones through an imaginary "
                 "argument kappa S, with m -> 1 - m: dc ~ dn, cd ~ nd, nc ~ cn); sn, sc, ns, ds, cs give none. "
                 "Besides dn, two are even, bounded and hinged: nd = dn translated by a half period K (the fold at "
                 "the sheet's ends, same m, P, Delta and energy: a degenerate copy, not a divergent function), and "
                 "cn (kappa eps L = 4nK, m > 1/2, nodes in the envelope), whose envelope coefficient H_1(0) = "
                 "2 sqrt(m/(2m-1)) decreases while the height |h(0)| = 16 sqrt(m) K/L and Delta increase; it lies "
                 "above the dn fold (and above the wrinkles for tau < 2.5 tau_F) at equal load. sd is odd.")
    ok = worst < 1e-20 and ident < 1e-25 and shift < 1e-25
    return derived, ev, corrected, tuple(physical), ok


@claim("footnote:higher-modes", SEC, "higher modes kappa eps L = 2 n K(m), n > 1, are valid solutions but with higher energy",
       kind="footnote", paper=paper_higher_modes, mutation=negate(at="assertion"))
def _higher_modes(ctx, paper):
    b = _branch()
    quant = b.solution.quantization
    # the printed modes: kappa eps L = 2 n K, i.e. the zeros of dn' at j K with j = n (hinged_j = 1, 2, ...)
    quant_ok = sp.simplify(paper["kappa eps L"] / (2 * K(m)) - _n) == 0 and b.solution.hinged_j[0] == 1
    _, rel, _ = paper["assertion"]
    near = F.mode_energies(n_max=2, tau_over_tauF=2.2, D_over_DF=4.5)
    far = F.mode_energies(n_max=3, tau_over_tauF=3.5, D_over_DF=10)
    # Numeric: mode energies from the orbit quadrature (mode n = n half-orbits on each side).
    ref = {}
    with mpmath.workdps(30):
        tauF = 2 * mpmath.sqrt(2) * mpmath.pi
        for n in (1, 2):
            if far["equal_load"][n] is None:
                continue
            mv = mpmath.mpf(far["equal_load"][n]["m"])
            T, I2, Ig = _orbit(_hmax(mv))
            tau = 2 * n * T  # eps L = 2 n T
            ref[n] = {"tau/tau_F": float(tau / tauF), "(G-G_W)/eps^3": float(2 * n * Ig - tau / 4)}

    def ordered(block, key):
        vals = [block[n][key] for n in sorted(k for k in block if isinstance(k, int)) if block[n] is not None]
        return all(a < b2 for a, b2 in zip(vals, vals[1:]))

    def versus_mode1(block, key):
        modes = [n for n in block if isinstance(n, int) and block[n] is not None]
        return all(relation_holds(block[n][key], rel, block[1][key]) for n in modes if n > 1)

    blocks = ((near["equal_load"], "(G-G_W)/eps^3"), (far["equal_load"], "(G-G_W)/eps^3"),
              (near["equal_displacement"], "(E-2Delta)L^3/D^2"), (far["equal_displacement"], "(E-2Delta)L^3/D^2"))
    ordered_all = all(ordered(bl, key) for bl, key in blocks)
    ok = quant_ok and all(versus_mode1(bl, key) for bl, key in blocks)
    ev = {"hinged_quantization": quant, "near_threshold": near, "far": far, "energies_increase_with_n": ordered_all,
          "orbit_quadrature_check_tau=3.5tau_F": ref,
          "note": "equal load compares G = E - P Delta (tau = eps L fixed); equal displacement compares E via "
                  "E - 2 Delta = G - eps^2 Delta (Delta L fixed); 'printed_scale' uses Eq. (energy4) as printed, whose "
                  "overall 1/2 changes these numbers (wrinkles -1.5 instead of -1 = -Delta^2/L, the value that "
                  "P = 2 - 2 Delta/L integrates to) but not the ordering"}
    return Outcome("holds" if ok else "wrong", f"{quant}; mode 1 lowest at equal load and at equal displacement", ev,
                   corrected=None if ok else "a higher mode has the lower energy (see evidence)")


@claim("bcm", SEC, "kappa eps L = 2 K(m)", paper=paper_bcm, mutation=perturb())
def _bcm(ctx, paper):
    b = _branch()
    sol = b.solution
    j0 = sol.hinged_j[0]
    derived = sp.simplify(b.kappa * b.eps * L)
    exact = sp.simplify(derived - paper) == 0 and j0 == 1
    rhs = lambdify(m, paper, "mpmath")
    # Numeric: the half period of the orbit of maximum 4 kappa equals K/kappa (eps L/2 = K/kappa).
    worst = 0.0
    with mpmath.workdps(30):
        for mv in _SAMPLES_M:
            mv = mpmath.mpf(mv)
            T, _, _ = _orbit(_hmax(mv))
            # eps L/2 = (kappa eps L)/(2 kappa), kappa = 1/(2 sqrt(2 - m)) from the orbit's maximum 4 kappa
            want = rhs(mv) / 2 * 2 * mpmath.sqrt(2 - mv)
            worst = max(worst, float(abs(T / want - 1)))
    ok = exact and worst < 1e-25
    return Outcome("holds" if ok else "wrong", f"kappa eps L = {derived} (zeros of dn' at j K: {sol.quantization})",
                   {"hinged_j": list(sol.hinged_j), "max_rel_diff_half_period_vs_K/kappa": worst,
                    "route": "H_1'(+-eps L/2) = 0 with dn' = -m sn cn: kappa eps L/2 = j K; numeric: quadrature of the "
                             "first integral of Eq. (amplitude) from the maximum to the minimum"},
                   corrected=None if ok else f"kappa eps L = {derived}")


@claim("localized-profile-multiscale", SEC, "h(s) = 4 kappa eps dn(kappa eps s, m) cos(s)", paper=_paper_h_ms,
       mutation=perturb())
def _profile_ms(ctx, paper):
    b = _branch()
    c = _cmp(b.h_multiscale, paper)
    ok = c["exact"] and c["max_rel_diff"] < 1e-25
    return Outcome("holds" if ok else "wrong", sp.sstr(b.h_multiscale), {"compare": c},
                   corrected=None if ok else f"h = {b.h_multiscale}")


@claim("localized-profile", SEC, "h(s) = (8K/L) dn(2K s/L, m) cos(s), L/lambda = N/2", paper=_paper_h,
       mutation=perturb())
def _profile_h(ctx, paper):
    b = _branch()
    c = _cmp(b.h, paper)
    # Numeric: the printed profile satisfies the hinged conditions h = h'' = 0 at s = +-L/2 (L = 21 pi).
    hf = lambdify((s, m, L), paper, "mpmath")
    with mpmath.workdps(30):
        Lv = _L_FIG * mpmath.pi
        worst = 0.0
        for mv in _SAMPLES_M:
            mv = mpmath.mpf(mv)
            hh = lambda x, mv=mv: hf(x, mv, Lv)  # noqa: E731
            for end in (Lv / 2, -Lv / 2):
                worst = max(worst, float(abs(hh(end))), float(abs(mpmath.diff(hh, end, 2))))
    ok = c["exact"] and c["max_rel_diff"] < 1e-25 and worst < 1e-20
    return Outcome("holds" if ok else "wrong", sp.sstr(b.h),
                   {"compare": c, "max_|h|,|h''|_at_ends_L=21pi": worst,
                    "note": "h'' = -2 eps^2 H_1'(eps L/2) sin(L/2) at the ends vanishes exactly by Eq. (bcm)"},
                   corrected=None if ok else f"h = {b.h}")


@claim("localization-length", SEC, "xi = |H_1(0)/(H_1)''(0)|^(1/2) = L/(2 sqrt(m) K(m)) (dots = d/ds)", paper=_paper_xi,
       mutation=perturb())
def _xi(ctx, paper):
    b = _branch()
    c = _cmp(b.xi, paper)
    xi_printed = lambdify((m, L), paper, "mpmath")
    slow = b.xi_slow
    with mpmath.workdps(30):
        # orbit: H''(0)/H(0) = beta - gamma H_max^2 (Eq. amplitude); in s, divide by eps^2.
        worst = 0.0
        for mv in _SAMPLES_M:
            mv = mpmath.mpf(mv)
            st = _state(mv, mpmath.mpf(1))
            xi_ref = 1 / (st["eps"] * mpmath.sqrt(_GAMMA * _hmax(mv) ** 2 - _BETA))
            worst = max(worst, float(abs(xi_ref / xi_printed(mv, 1) - 1)))
    ok = c["exact"] and worst < 1e-25
    ev = {"compare": c, "xi_with_d/dS_(units_of_S)": str(slow), "xi_with_d/ds": str(b.xi),
          "max_rel_diff_orbit_curvature_vs_printed": worst,
          "note": "H_1 is a function of S, but the printed result needs d/ds of H_1(eps s), as the dot says; with the "
                  "prime of Eq. (energy4) the ratio is eps^-2 times larger: xi_S = 2 sqrt(2-m)/sqrt(m) = eps xi"}
    return Outcome("holds" if ok else "wrong", f"xi = {b.xi}", ev, corrected=None if ok else f"xi = {b.xi}")


@claim("text:xi-L-m", SEC, "the crossover xi = L occurs at m ~ 0.096", kind="text", paper=lambda: printed("0.096"),
       mutation=scale(0.02))
def _xi_L(ctx, paper):
    got = F.xi_equals_L(30)
    # Independent: solve on the orbit, 1/(2 T sqrt(gamma H^2 - beta)) = 1 with H = H_max(m).
    with mpmath.workdps(30):
        def fun(mv):
            T, _, _ = _orbit(_hmax(mv))
            return 2 * T * mpmath.sqrt(_GAMMA * _hmax(mv) ** 2 - _BETA) - 1

        ref = mpmath.findroot(fun, mpmath.mpf("0.1"))
        diff = float(abs(ref - got["m"]))
    ok = diff < 1e-25 and agrees_with_printed(got["m"], paper)
    return Outcome("holds" if ok else "wrong", f"m = {mpmath.nstr(got['m'], 20)}",
                   {"m_fold": mpmath.nstr(got["m"], 25), "m_orbit_route": mpmath.nstr(ref, 25), "abs_diff": diff},
                   corrected=None if ok else f"m = {mpmath.nstr(got['m'], 6)}")


# =========================================================================== Sec. IV B
@claim("pressure-fold", SEC_P, "P(m) = 2 - (16/L^2)(2 - m) K(m)^2", paper=_paper_P, mutation=perturb())
def _pressure_fold(ctx, paper):
    b = _branch()
    c = _cmp(b.P, paper)
    Pp = lambdify((m, L), paper, "mpmath")
    worst = 0.0
    with mpmath.workdps(30):
        for N in (_L_FIG, 61):
            Lv = N * mpmath.pi
            for mv in _SAMPLES_M:
                mv = mpmath.mpf(mv)
                ref = _state(mv, Lv)["P"]
                got = Pp(mv, Lv)
                worst = max(worst, float(abs(got - ref)))
    ok = c["exact"] and worst < 1e-25
    ev = {"compare": c, "max_abs_diff_vs_orbit_quadrature": worst, "route": "eps = 2K/(kappa L), P = 2 - eps^2"}
    plot = _plot_fig4(ctx)
    if plot:
        ev["plot"] = plot
    return Outcome("holds" if ok else "wrong", sp.sstr(b.P), ev, corrected=None if ok else f"P = {b.P}")


@claim("delta-first-order", SEC_P, "Delta ~ (1/2) int h'^2 ds (leading order in eps)", paper=paper_delta_first_order,
       mutation=perturb())
def _delta_first(ctx, paper):
    dd = F.delta_density(4)
    # the transcribed integrand must be the leading term of the exact one, 1 - sqrt(1 - h'^2), in h'
    exact_series = sp.series(1 - sp.sqrt(1 - _hp**2), _hp, 0, 4).removeO()
    lead_ok = sp.expand(exact_series.coeff(_hp, 2) * _hp**2 - paper) == 0
    # Numeric: relative difference of the exact Delta and the transcribed int c h'^2 of the profile, over eps^2
    # (int h'^2/2 is one cached quadrature; a transcription that is not c h'^2 has already failed above).
    coef = sp.simplify(paper / _hp**2)
    rows = {}
    # 20 digits suffice: the check is the eps^2 scaling of a 1e-2 difference
    with mpmath.workdps(20):
        for N in (_L_FIG, 2 * _L_FIG + 1):
            full, half, e = _profile_delta("0.3", N)
            if coef.free_symbols:
                rows[N] = {"eps": float(e), "note": "transcription is not c h'^2"}
                continue
            half = 2 * mpmath.mpf(str(sp.N(coef, 25))) * half
            rows[N] = {"eps": float(e), "(Delta - int h'^2/2)/Delta": float((full - half) / full),
                       "ratio/eps^2": float((full - half) / full / e**2)}
    falls = all("ratio/eps^2" in r for r in rows.values()) and \
        abs(rows[_L_FIG]["ratio/eps^2"] / rows[2 * _L_FIG + 1]["ratio/eps^2"] - 1) < 0.05
    ok = lead_ok and dd[2] == F._jet_symbols()[0] ** 2 / 4 and 3 not in dd and falls
    ev = {"averaged_density_by_order": {str(k2): str(v) for k2, v in dd.items()}, "quadrature_m=0.3": rows,
          "note": "1 - sqrt(1 - h'^2) = h'^2/2 + h'^4/8 + ...; after the fast average eps^2 H^2/4 leads, the eps^3 "
                  "cross term vanishes, and eps^4 (H'^2/4 + 3 H^4/64) is the first correction (relative O(eps^2))"}
    return Outcome("holds-at-leading-order" if ok else "wrong", f"Delta = int [{dd[2]}] eps^2 ds + O(eps^4)", ev,
                   corrected=None if ok else "the leading term differs")


@claim("Deltam", SEC_P, "Delta = 8 kappa eps calE(kappa eps L/2, m)", paper=_paper_Deltam, mutation=perturb())
def _deltam(ctx, paper):
    b = _branch()
    c = _cmp(b.Delta_eps, paper)
    Dp = lambdify((kappa, eps, L, m), paper, "mpmath")
    # Numeric (30 digits): the fast-averaged integral int (eps^2/4) H_1(eps s)^2 ds at arbitrary eps (no Eq. bcm),
    # and the relative error of the printed formula against int h'^2/2 of the profile, which is O(eps^2).
    worst = 0.0
    with mpmath.workdps(30):
        for mv, ev_, N in (("0.3", "0.11", 21), ("0.8", "0.07", 61)):
            mv, e, Lv = mpmath.mpf(mv), mpmath.mpf(ev_), N * mpmath.pi
            kap = 1 / (2 * mpmath.sqrt(2 - mv))
            ref = mpmath.quad(lambda x: e**2 / 4 * (4 * kap * mpmath.ellipfun("dn", kap * e * x, m=mv)) ** 2,
                              mpmath.linspace(-Lv / 2, Lv / 2, 9))
            got = Dp(kap, e, Lv, mv)
            worst = max(worst, float(abs(got / ref - 1)))
    with mpmath.workdps(20):
        full, half, e = _profile_delta("0.3", _L_FIG)
        lead = 16 * mpmath.ellipk(mpmath.mpf("0.3")) * mpmath.ellipe(mpmath.mpf("0.3")) / (_L_FIG * mpmath.pi)
        rel = float((half - lead) / half)
    ok = c["exact"] and worst < 1e-25
    return Outcome("holds" if ok else "wrong", sp.sstr(b.Delta_eps),
                   {"compare": c, "max_rel_diff_vs_quadrature_of_averaged_integrand": worst,
                    "int_h'^2/2_of_profile_vs_formula_rel_diff_L=21pi_m=0.3": rel, "eps": float(e),
                    "note": "the averaged formula is exact for the averaged integrand; against the unaveraged "
                            "int h'^2/2 it differs by the eps^4 terms (eps^4 int H'^2/4 and the fast-average "
                            "remainder), small here because (H_1'/H_1)^2 ~ m kappa^2 is small too"},
                   corrected=None if ok else f"Delta = {b.Delta_eps}")


@claim("Deltafold", SEC_P, "Delta(m) = 8 kappa eps calE(K(m), m) = (16/L) K(m) E(m)", paper=_paper_Deltafold,
       mutation=perturb())
def _deltafold(ctx, paper):
    b = _branch()
    c = _cmp(b.Delta, paper)
    mid = sp.simplify((8 * kappa * eps * jacobi_epsilon(K(m), m)).subs(kappa, b.kappa).subs(eps, b.eps) - paper)
    Dp = lambdify((m, L), paper, "mpmath")
    worst = 0.0
    with mpmath.workdps(30):
        for N in (_L_FIG, 61):
            Lv = N * mpmath.pi
            for mv in _SAMPLES_M:
                mv = mpmath.mpf(mv)
                ref = _state(mv, Lv)["Delta"]
                worst = max(worst, float(abs(Dp(mv, Lv) / ref - 1)))
    ok = c["exact"] and mid == 0 and worst < 1e-25
    return Outcome("holds" if ok else "wrong", sp.sstr(b.Delta),
                   {"compare": c, "middle_form_minus_printed": str(mid), "max_rel_diff_vs_orbit_quadrature": worst},
                   corrected=None if ok else f"Delta = {b.Delta}")


# --------------------------------------------------------------------------- weak limit
@claim("critical-disp", SEC_0, "Delta_F = Delta(0) = 4 pi^2/L = lambda^2/L; Delta(m) increasing",
       paper=paper_critical_disp, mutation=perturb(at="Delta_F"))
def _critical(ctx, paper):
    b = _branch()
    exact = sp.simplify(b.Delta_F - paper["Delta_F"]) == 0 and sp.simplify(b.Delta_F - paper["Delta_F_lambda"]) == 0
    _, rel, zero = paper["monotone"]
    w = F.weak_series(8)["Delta"]
    pos = all(c2 > 0 for c2 in sp.Poly(w, m).coeffs())
    with mpmath.workdps(30):
        Lv = _L_FIG * mpmath.pi
        # m = 0: H = sqrt(2) constant, orbit degenerate; use the wrinkle relation Delta = eps^2 L/2 with
        # eps L = tau_F = 2 pi sqrt(2) from the small-oscillation period 2 pi/sqrt(2 beta) of Eq. (amplitude).
        period = 2 * mpmath.pi / mpmath.sqrt(2 * _BETA)  # linearised about sqrt(2): H'' = -2 beta dH
        e = period / 2 / Lv * 2  # eps L/2 = half period
        ref = e**2 * Lv / 2
        got = lambdify(L, paper["Delta_F"], "mpmath")(Lv)
        diff = float(abs(got / ref - 1))
        mono = all(relation_holds(_weak_closed(mpmath.mpf(b_), Lv)[0] - _weak_closed(mpmath.mpf(a_), Lv)[0], rel, zero)
                   for a_, b_ in (("0", "0.1"), ("0.1", "0.5"), ("0.5", "0.9"), ("0.9", "0.999")))
    ok = exact and pos and diff < 1e-25 and mono
    return Outcome("holds" if ok else "wrong", f"Delta_F = {b.Delta_F}",
                   {"exact": exact, "series_coefficients_all_positive_to_m^8": pos, "rel_diff_linearised_orbit": diff,
                    "monotone_on_grid": mono},
                   corrected=None if ok else f"Delta_F = {b.Delta_F}")


def _series_errors(fun, lead, order, ms=("1e-2", "1e-3", "1e-4")):
    """(exact - truncated)/m^order at decreasing m: should tend to the next coefficient."""
    out = {}
    with mpmath.workdps(40):
        for mv in ms:
            x = mpmath.mpf(mv)
            out[mv] = float((fun(x) - lead(x)) / x**order)
    return out


def _truncation_matches(w, printed_poly, rem):
    """Every power of m below ``rem`` agrees, and the series has a term at ``rem`` (the claimed remainder)."""
    return all(sp.simplify(w.coeff(m, j) - printed_poly.coeff(m, j)) == 0 for j in range(rem)) and w.coeff(m, rem) != 0


@claim("expansion-delta-loc", SEC_0, "Delta(m) = Delta_F + pi^2 m^2/(8L) + O(m^3)", paper=paper_expansion_delta,
       mutation=perturb(at=0))
def _exp_delta(ctx, paper):
    w = F.weak_series(8)["Delta"]
    expr, rem = paper
    tw = sp.expand(expr * L / sp.pi**2)  # in the units of the series: L Delta/pi^2
    ok = _truncation_matches(w, tw, rem)
    Lv = mpmath.mpf(_L_FIG) * mpmath.pi
    lead = lambdify((m, L), tw, "mpmath")
    errs = _series_errors(lambda x: _weak_closed(x, Lv)[0] * Lv / mpmath.pi**2, lambda x: lead(x, Lv), rem)
    nxt = float(w.coeff(m, rem))
    fall = all(abs(v / nxt - 1) < 0.02 for k2, v in errs.items() if k2 != "1e-2")
    ok = ok and fall
    return Outcome("holds" if ok else "wrong", f"Delta = (pi^2/L)({w} + O(m^9))",
                   {"series_L_Delta/pi^2": str(w), "(exact-trunc)/m^3_vs_next_coeff": errs, "next_coefficient": nxt,
                    "note": "the m^3 coefficient equals the m^2 one (1/8), so the O(m^3) term matters already at m ~ 0.1"},
                   corrected=None if ok else f"Delta = (pi^2/L)({w})")


@claim("expansion-p-loc", SEC_0, "P(m) = 2 - 8 pi^2/L^2 - 3 pi^2 m^2/(4 L^2) + O(m^3)", paper=paper_expansion_p,
       mutation=perturb(at=0))
def _exp_p(ctx, paper):
    w = F.weak_series(8)["P"]
    expr, rem = paper
    tw = sp.expand((2 - expr) * L**2 / sp.pi**2)  # in the units of the series: (2 - P) L^2/pi^2
    ok = _truncation_matches(w, tw, rem)
    Lv = mpmath.mpf(_L_FIG) * mpmath.pi
    lead = lambdify((m, L), tw, "mpmath")
    errs = _series_errors(lambda x: (2 - _weak_closed(x, Lv)[1]) * Lv**2 / mpmath.pi**2, lambda x: lead(x, Lv), rem)
    nxt = float(w.coeff(m, rem))
    fall = all(abs(v / nxt - 1) < 0.02 for k2, v in errs.items() if k2 != "1e-2")
    ok = ok and fall
    return Outcome("holds" if ok else "wrong", f"2 - P = (pi^2/L^2)({w} + O(m^9))",
                   {"series_(2-P)L^2/pi^2": str(w), "(exact-trunc)/m^3_vs_next_coeff": errs, "next_coefficient": nxt},
                   corrected=None if ok else f"2 - P = (pi^2/L^2)({w})")


@claim("text:P-Delta-weak", SEC_0, "eliminating m: P ~ 2 - 2 Delta_F/L - 6 (Delta - Delta_F)/L", kind="text",
       paper=paper_p_delta_weak, mutation=perturb())
def _p_delta_weak(ctx, paper):
    el = F.weak_elimination(6)
    p = el["p_of_t"]
    t = F.t
    b = _branch()
    # the transcription in the series' variables: p = (2 - P) L^2/pi^2, t = L (Delta - Delta_F)/pi^2 = L^2 x/pi^2
    tp = sp.expand((2 - sp.sympify(paper).subs({_DF: b.Delta_F, _x: sp.pi**2 * t / L**2})) * L**2 / sp.pi**2)
    c0, c1 = tp.coeff(t, 0), tp.coeff(t, 1)
    lead_ok = sp.simplify(p.coeff(t, 0) - c0) == 0 and sp.simplify(p.coeff(t, 1) - c1) == 0 and \
        sp.simplify(tp - c0 - c1 * t) == 0
    pf_ok = sp.simplify(b.P_F - sp.sympify(paper).subs({_DF: b.Delta_F, _x: 0})) == 0
    if not (lead_ok and pf_ok):
        return Outcome("wrong", f"(2 - P) L^2/pi^2 = {p} + ..., t = L (Delta - Delta_F)/pi^2",
                       {"p(t)": str(p), "printed_in_t": str(tp)}, corrected=f"p(t) = {p}")
    # Numeric: parametric (Delta(m), P(m)) with mpmath at small m against the eliminated series.
    rows = {}
    with mpmath.workdps(40):
        Lv = mpmath.mpf(_L_FIG) * mpmath.pi
        for mv in ("0.05", "0.02", "0.01"):
            D, P = _weak_closed(mpmath.mpf(mv), Lv)
            tv = Lv * (D - 4 * mpmath.pi**2 / Lv) / mpmath.pi**2
            pv = (2 - P) * Lv**2 / mpmath.pi**2
            c0m, c1m = (mpmath.mpf(str(sp.N(c, 40))) for c in (c0, c1))
            rows[mv] = {"t": float(tv), "(p - 8 - 6t)/t^2": float((pv - c0m - c1m * tv) / tv**2),
                        "(p - series through t^3)/t^4": float((pv - sum(mpmath.mpf(str(sp.N(p.coeff(t, j), 40))) * tv**j
                                                                       for j in range(4))) / tv**4)}
    c2 = float(p.coeff(t, 2))
    ok = lead_ok and pf_ok and abs(rows["0.01"]["(p - 8 - 6t)/t^2"] / c2 - 1) < 1e-3
    return Outcome("holds-at-leading-order" if ok else "wrong",
                   f"(2 - P) L^2/pi^2 = {p} + ..., t = L (Delta - Delta_F)/pi^2",
                   {"m(r), r = sqrt(t)": str(el["m_of_r"]), "p(t)": str(p), "numeric": rows,
                    "next_term": "P = 2 - 2 Delta_F/L - 6 (Delta - Delta_F)/L - (3/8) (Delta - Delta_F)^2/pi^2 - ...",
                    "note": "no half-integer powers of t appear: the m^3 terms of Delta and P cancel in the ratio"},
                   corrected=None if ok else f"p(t) = {p}")


@claim("text:profile-m0", SEC_0, "h(s) = (4 pi/L) cos(s) at m = 0 (= sqrt(2) eps cos(s))", kind="text",
       paper=paper_profile_m0, mutation=perturb(at="h"))
def _profile_m0(ctx, paper):
    b = _branch()
    h0 = sp.simplify(b.h.subs(m, 0))
    alt = sp.simplify(paper["h_eps"].subs(eps, b.eps.subs(m, 0)))
    ok = sp.simplify(h0 - paper["h"]) == 0 and sp.simplify(alt - h0) == 0
    A_printed = lambdify(L, paper["h"].subs(s, 0), "mpmath")
    with mpmath.workdps(30):
        Lv = _L_FIG * mpmath.pi
        # Periodic branch at Delta_F: its amplitude pi k/K(k) with 2 L (1 - E/K) = 4 pi^2/L (wrinkles continue into m = 0)
        kk = mpmath.findroot(lambda x: 2 * Lv * (1 - mpmath.ellipe(x**2) / mpmath.ellipk(x**2)) - 4 * mpmath.pi**2 / Lv,
                             mpmath.mpf("0.05"))
        A_per = mpmath.pi * kk / mpmath.ellipk(kk**2)
        rel = float(A_per / A_printed(Lv) - 1)
    return Outcome("holds" if ok else "wrong", f"h = {h0}",
                   {"sqrt(2) eps(0) cos s": str(alt), "periodic_amplitude_at_Delta_F_rel_diff_L=21pi": rel,
                    "note": "the exact periodic branch at Delta_F has amplitude 4 pi/L (1 + O(L^-2))"},
                   corrected=None if ok else f"h = {h0}")


@claim("A0-A1-m", SEC_0, "A0 = 4 pi/L + pi m/L + O(m^2), A1 = 4 pi/L + cos(2 pi^2/L) pi m/L + O(m^2)",
       kind="equation-commented", paper=paper_a0a1_m, mutation=perturb(at="A1"))
def _a0a1_m(ctx, paper):
    wa = F.weak_amplitudes(2)
    A0, A1 = wa["A0"], wa["A1"]
    p0, p1 = sp.expand(paper["A0"]), sp.expand(paper["A1"])
    ok0 = all(sp.simplify(A0.coeff(m, j) - p0.coeff(m, j)) == 0 for j in (0, 1)) and sp.simplify(p0.coeff(m, 2)) == 0
    ok1 = all(sp.simplify(A1.coeff(m, j) - p1.coeff(m, j)) == 0 for j in (0, 1)) and sp.simplify(p1.coeff(m, 2)) == 0
    lin_of = lambdify((m, L), paper["A1"], "mpmath")
    # Numeric: the true extremum next to the centre (root of h' near pi) against |h(pi)| and the series.
    rows = {}
    with mpmath.workdps(30):
        Lv = _L_FIG * mpmath.pi
        for mv in ("0.01", "0.001"):
            h, hp, e, _ = _profile(mv, Lv)
            s1 = mpmath.findroot(hp, mpmath.pi)
            A1_true = abs(h(s1))
            lin = lin_of(mpmath.mpf(mv), Lv)
            rows[mv] = {"shift_of_extremum": float(s1 - mpmath.pi), "(A1_true - |h(pi)|)/m^2": float((A1_true - abs(h(mpmath.pi))) / mpmath.mpf(mv) ** 2),
                        "(|h(pi)| - linear)/m^2": float((abs(h(mpmath.pi)) - lin) / mpmath.mpf(mv) ** 2)}
    ok = ok0 and ok1
    return Outcome("holds" if ok else "wrong", f"A0 = {A0} + O(m^3); A1 = {A1} + O(m^3)",
                   {"exact_A0": str(_branch().A0), "exact_A1=|h(pi)|": str(_branch().A1), "numeric_L=21pi": rows,
                    "note": "A0 = 8K/L and A1 = (8K/L) dn(2 pi K/L, m) exactly on the fold branch; the shift of the "
                            "extremum changes A1 only at O(m^2)"},
                   corrected=None if ok else f"A0 = {A0}, A1 = {A1}")


@claim("A0-A1-delta", SEC_0, "A0 ~ 4 pi/L + 2 sqrt2 ((Delta - Delta_F)/L)^(1/2); A1 the same with cos(2 pi^2/L)",
       paper=paper_a0a1_delta, mutation=perturb(at="A0"))
def _a0a1_delta(ctx, paper):
    wa = F.weak_amplitudes(2)
    # r = sqrt(t) = (L/pi) sqrt(x), x = (Delta - Delta_F)/L
    A0x = sp.expand(wa["A0_r"].subs(r, L / sp.pi * sp.sqrt(_x)))
    A1x = sp.expand(wa["A1_r"].subs(r, L / sp.pi * sp.sqrt(_x)))
    p0, p1 = paper["A0"], paper["A1"]
    ok = sp.simplify(A0x - p0) == 0 and sp.simplify(A1x - p1) == 0
    A0_printed = lambdify((_x, L), p0, "mpmath")
    with mpmath.workdps(30):
        Lv = _L_FIG * mpmath.pi
        rows = {}
        for mv in ("0.01", "0.001"):
            x = mpmath.mpf(mv)
            D, _ = _weak_closed(x, Lv)
            xx = (D - 4 * mpmath.pi**2 / Lv) / Lv
            A0 = 8 * mpmath.ellipk(x) / Lv
            rows[mv] = {"(A0 - printed)/m^2": float((A0 - A0_printed(xx, Lv)) / x**2)}
    return Outcome("holds-at-leading-order" if ok else "wrong", f"A0 = {A0x} + O(m^2); A1 = {A1x} + O(m^2)",
                   {"numeric_L=21pi": rows, "note": "the first omitted terms are O(m^2) = O(L (Delta - Delta_F))"},
                   corrected=None if ok else f"A0 = {A0x}, A1 = {A1x}")


# --------------------------------------------------------------------------- strong limit
@claim("text:strong-limit", SEC_P, "m -> 1: Delta ~ (16/L) K(m), P ~ 2 - (16/L^2) K(m)^2", kind="text",
       paper=paper_strong, mutation=perturb(at="Delta"))
def _strong(ctx, paper):
    st = F.strong_series(3)
    b = _branch()
    # derived over transcribed: must tend to 1 as m -> 1 (K(m) itself diverges there)
    rD = sp.simplify(b.Delta / paper["Delta"])
    rP = sp.simplify((2 - b.P) / paper["2-P"])
    ok = rD.subs(m, 1) == 1 and rP.subs(m, 1) == 1
    rows = {}
    with mpmath.workdps(40):
        from asymptotics.jacobi import mpmath_ellipe

        for m1v in ("1e-4", "1e-8"):
            x = mpmath.mpf(m1v)
            Ev = mpmath_ellipe(m1=x)
            lead = x / 4 * (mpmath.log(16 / x) - 1)
            rows[m1v] = {"E(m) - 1": float(Ev - 1), "(m1/4)(ln(16/m1) - 1)": float(lead)}
    return Outcome("holds-at-leading-order" if ok else "wrong",
                   "Delta = (16K/L) E(m), 2 - P = (16K^2/L^2)(2 - m) exactly",
                   {"Delta_relative_correction_series": str(st["Delta_over_16K/L_series"]),
                    "P_relative_correction": str(st["(2-P)_over_16K^2/L^2_series"]), "numeric": rows,
                    "orders": "Delta ~ 16K/L holds up to relative O(m1 log m1) = (m1/4)(ln(16/m1) - 1); "
                              "2 - P ~ 16K^2/L^2 up to relative m1 (exactly 1 + m1); with K ~ ln(4/sqrt(m1)) = Delta L/16, "
                              "m1 ~ 16 exp(-Delta L/8): both corrections are exponentially small in Delta L"},
                   corrected=None if ok else "limits differ")


@claim("p-infinite", SEC_P, "P = 2 - Delta^2/16 = 2 - (pi^2/4)(Delta/lambda)^2, the exact infinite-sheet relation",
       paper=paper_p_infinite, mutation=perturb(at="P"))
def _p_inf(ctx, paper):
    st = F.strong_series(3)
    b = _branch()
    # (2 - P)/(2 - P_printed(Delta)) on the fold branch: K(m) cancels only if the printed law is right
    ratio = sp.simplify((2 - b.P) / (2 - paper["P"]).subs(_D, b.Delta))
    exact_at_1 = sp.simplify(ratio.subs(m, 1)) == 1
    forms = sp.simplify(paper["P"] - paper["P_lambda"]) == 0
    P_printed = lambdify(_D, paper["P"], "mpmath")
    with mpmath.workdps(30):
        br = _breather("0.3")
        inf_rel = float(abs((2 - br["Ptilde"]) / (2 - P_printed(br["Delta"])) - 1))
    ok = exact_at_1 and forms and inf_rel < 1e-20 and br["residual"] < 1e-20
    return Outcome("holds-at-leading-order" if ok else "wrong", "2 - P = (Delta^2/16) (2 - m)/E(m)^2 exactly",
                   {"ratio_series_m1": str(st["(2-P)_over_Delta^2/16_series"]), "two_printed_forms_equal(lambda=2pi)": forms,
                    "infinite_sheet_breather": {"main_equation_residual": float(br["residual"]),
                                                "Delta": float(br["Delta"]), "rel_diff_(2-P)_vs_Delta^2/16": inf_rel},
                    "note": "the elimination gives P = 2 - Delta^2/16 at leading order, with relative correction "
                            "m1 (3/2 - 2 ln 2 + ln(m1)/2) + O(m1^2 ln^2 m1), exponentially small in Delta L; at m = 0 the "
                            "same identity gives 2 - P = Delta^2/(2 pi^2)"},
                   corrected=None if ok else "elimination differs")


@claim("text:profile-infinite", SEC_P, "m -> 1: h(s) = (Delta/2) cos(s)/cosh(s/xi), xi = 8/Delta", kind="text",
       paper=paper_profile_infinite, mutation=perturb(at="xi"))
def _profile_inf(ctx, paper):
    b = _branch()
    Kx0 = sp.Symbol("K_m", positive=True)  # K(m) diverges at m = 1: keep it as a symbol
    h1 = sp.simplify(b.h.subs(K(m), Kx0).subs(m, 1))
    # with Delta = 16 K E/L: 8K/L = Delta/(2E), 2K/L = Delta/(8E); at m = 1, E = 1
    D = sp.Symbol("Delta", positive=True)
    Kx = sp.Symbol("K", positive=True)
    h_form = (8 * Kx / L) * sp.sech(2 * Kx * s / L) * sp.cos(s)
    h_printed = paper["h"].subs(paper["_xi"], paper["xi"]).subs(_D, D)
    same = sp.simplify(h_form.subs(Kx, D * L / 16) - h_printed) == 0
    # xi of Eq. (localization-length) over the printed xi(Delta) on the fold branch, at m = 1
    xi_ok = sp.simplify(sp.simplify(b.xi / paper["xi"].subs(_D, b.Delta)).subs(m, 1)) == 1
    hp_of = lambdify((s, D), h_printed, "mpmath")
    with mpmath.workdps(30):
        # infinite sheet: h of the breather (Eq. elastica-hydro) against (Delta/2) cos(s)/cosh(Delta s/8), at
        # fixed s (the carrier phase k s - s = O(q^2 s) and the envelope differ at relative O(q^2))
        out = {}
        for qv in ("0.1", "0.05"):
            br = _breather(qv, quad_dps=15)
            Dv = br["Delta"]
            worst = 0
            for x0 in (2 * mpmath.pi, mpmath.mpf(7)):
                hp = hp_of(x0, Dv)
                worst = max(worst, abs(abs(br["h"](x0)) - abs(hp)) / (Dv / 2))
            out[qv] = float(worst)
    # the breather differs from the multiple-scale fold at relative O(Delta^2): the gap falls 4x when q halves
    falls = out["0.05"] < out["0.1"] / 3
    ok = same and xi_ok and falls
    return Outcome("holds-at-leading-order" if ok else "wrong", f"h(m=1) = {h1}; xi = 8 E(m)/(sqrt(m) Delta)",
                   {"xi*Delta/8 (Eq. localization-length)": str(F.strong_series(2)["xi_times_Delta/8"]),
                    "infinite_sheet_rel_diff_at_s=7": out,
                    "note": "the exact infinite-sheet fold differs from it at relative O(Delta^2) at fixed s (here "
                            "the gap falls by ~3 when Delta halves, the carrier-phase part growing like Delta^2 s)"},
                   corrected=None if ok else "profile differs")


@claim("A_0m1", SEC_P, "A0 = Delta/2 (m -> 1), identical to the exact infinite-sheet result", paper=paper_a0m1,
       mutation=perturb())
def _a0m1(ctx, paper):
    b = _branch()
    ratio = sp.simplify(b.A0 / paper.subs(_D, b.Delta))
    ok1 = sp.simplify(ratio.subs(m, 1)) == 1
    A0_printed = lambdify(_D, paper, "mpmath")
    with mpmath.workdps(30):
        br = _breather("0.3")
        rel = float(abs(br["A0"] / A0_printed(br["Delta"]) - 1))
        rel_el = float(abs(abs(br["h"](0)) / A0_printed(br["Delta"]) - 1))
    ok = ok1 and rel < 1e-20 and rel_el < 1e-20
    return Outcome("holds-at-leading-order" if ok else "wrong", "A0 = Delta/(2 E(m)) on the fold branch; -> Delta/2 at m = 1",
                   {"infinite_sheet_|h(0)|/(Delta/2)-1": rel, "same_with_h_from_Eq_elastica-hydro": rel_el,
                    "note": "on the whole branch A0 = Delta/(2E(m)), from Delta/pi at m = 0 to Delta/2 at m = 1"},
                   corrected=None if ok else "A0 differs")


# =========================================================================== Sec. V B
@claim("P-small-wrinkles", SEC_M, "below Delta_F: P = 2(1 - Delta/L), A0 = 2 sqrt(Delta/L), h = A0 cos(s)",
       paper=paper_p_small, mutation=perturb(at="P"))
def _p_small(ctx, paper):
    from .sec_wrinkle import _small_profile

    ser = PB.series_in_delta(3)
    dl = PB.delta_ratio
    okP = sp.expand(ser["P"].coeff(dl, 0) + ser["P"].coeff(dl, 1) * dl - paper["P"]) == 0
    okA = sp.simplify(ser["A_over_sqrt_delta"].coeff(dl, 0) - paper["A0/sqrt(Delta/L)"]) == 0
    # the shape h/A0 as k -> 0 (up to the mirror image h -> -h, itself a solution)
    okS = _small_profile(ctx, odd=True, want=paper["shape"].subs(s, PB.model.s)).verdict == "holds-at-leading-order"
    okP = okP and okS
    return Outcome("holds-at-leading-order" if okP and okA else "wrong",
                   f"P = {ser['P']} + O(delta^4); A/sqrt(delta) = {ser['A_over_sqrt_delta']} + O(delta^3)",
                   {"delta": "Delta/L, L = N pi", "profile": "h = -A cos(s) + O(k^2) (the printed sign is the mirror "
                                                              "image h -> -h, see sec_wrinkle)"},
                   corrected=None if okP and okA else "series differ")


@claim("P-above-transition", SEC_M,
       "above Delta_F: P = 2(1 - Delta_F/L) - 6 (Delta - Delta_F)/L; A0 = 2 lambda/L + 2 sqrt2 ((Delta - Delta_F)/L)^(1/2); "
       "h = (2 lambda/L) cos(s) at the transition; Delta_F = lambda^2/L, P_F = 2 - 2 lambda^2/L^2",
       paper=paper_p_above, mutation=perturb(at="A0"))
def _p_above(ctx, paper):
    b = _branch()
    el = F.weak_elimination(4)
    p = el["p_of_t"]
    P_x = sp.expand(2 - sp.pi**2 / L**2 * p.subs(F.t, L**2 * _x / sp.pi**2))
    printed = paper["P"].subs(_DF, b.Delta_F)
    lead = sp.simplify(P_x.coeff(_x, 0) + P_x.coeff(_x, 1) * _x - printed) == 0
    A0x = sp.expand(F.weak_amplitudes(2)["A0_r"].subs(r, L / sp.pi * sp.sqrt(_x)))
    okA = sp.simplify(A0x - paper["A0"]) == 0
    okh = sp.simplify(b.h.subs(m, 0) - paper["h_F"]) == 0
    okF = sp.simplify(b.Delta_F - paper["Delta_F"]) == 0 and sp.simplify(b.P_F - paper["P_F"]) == 0
    ok = lead and okA and okh and okF
    return Outcome("holds-at-leading-order" if ok else "wrong", f"P = {P_x} + O(x^4), x = (Delta - Delta_F)/L; A0 = {A0x} + O(m^2)",
                   {"continuity": "P_F = 2 - 2 Delta_F/L and A0(Delta_F) = 2 sqrt(Delta_F/L) = 4 pi/L: both branches meet "
                                  "at leading order"},
                   corrected=None if ok else "see derived")


@claim("text:slopes", SEC_M, "(dP/dDelta) = -2/L at Delta_F^- and -6/L at Delta_F^+", kind="text",
       paper=paper_slopes, mutation=perturb(at=1))
def _slopes(ctx, paper):
    sl = F.slopes(3)
    below_p, above_p = paper
    ok = sp.simplify(sl["below_leading"] - below_p) == 0 and sp.simplify(sl["above"] - above_p) == 0
    above_pred = float(sp.N(sp.sympify(above_p) * L, 30)) if not (sp.sympify(above_p) * L).free_symbols else None
    # Numeric: one-sided finite differences of the parametric branches at L = 21 pi, 40 digits.
    with mpmath.workdps(40):
        Lv = _L_FIG * mpmath.pi
        DF = 4 * mpmath.pi**2 / Lv

        def per(kk):
            Kv, Ev = mpmath.ellipk(kk**2), mpmath.ellipe(kk**2)
            return 2 * Lv * (1 - Ev / Kv), 4 * Kv**2 / mpmath.pi**2 + mpmath.pi**2 * (1 - 2 * kk**2) / (4 * Kv**2)

        kF = mpmath.findroot(lambda kk: per(kk)[0] - DF, mpmath.mpf("0.05"))
        hk = mpmath.mpf("1e-12")
        (D1, P1), (D2, P2) = per(kF - hk), per(kF + hk)
        below_num = (P2 - P1) / (D2 - D1) * Lv
        x = mpmath.mpf("1e-6")
        (Da, Pa), (Db, Pb) = _weak_closed(x, Lv), _weak_closed(2 * x, Lv)
        above_num = (Pb - Pa) / (Db - Da) * Lv
    below_pred = float(sp.N(sl["below"].subs(L, sp.Float(str(Lv), 40)) * sp.Float(str(Lv), 40), 30))
    ok = ok and abs(float(below_num) - below_pred) < 1e-5 and above_pred is not None and \
        abs(float(above_num) - above_pred) < 1e-9
    return Outcome("holds-at-leading-order" if ok else "wrong",
                   f"below: {sl['below']} + O(L^-7); above: {sl['above']}",
                   {"periodic_P(delta)": str(sl["periodic_P_of_delta"]), "L_dP/dDelta_below_numeric_L=21pi": float(below_num),
                    "L_dP/dDelta_below_series": below_pred, "L_dP/dDelta_above_numeric": float(above_num),
                    "P_periodic(Delta_F) - P_F": str(sl["P_periodic_at_Delta_F_minus_P_F"]),
                    "note": "-6/L is exact within the fold-branch formulas (m -> 0 limit); the periodic slope has "
                            "corrections 12 pi^2/L^3 + 15 pi^4/(2 L^5); the two branches meet only to O(L^-4) in P"},
                   corrected=None if ok else "slopes differ")


# =========================================================================== Sec. VI
@claim("text:M-exp", SEC_D,
       "M_exp = 1 - A1/A0 = (1/2) sin^2(lambda pi/(2L)) m + O(m^2) = pi^2 lambda^2 m/(8 L^2) + O(m^2, lambda^4/L^4)",
       kind="text", paper=paper_m_exp, mutation=perturb(at="coefficient_of_m"))
def _m_exp(ctx, paper):
    M = F.weak_amplitudes(2)["M_exp"]
    c1 = M.coeff(m, 1)
    f1 = paper["coefficient_of_m"]
    f2 = paper["leading_in_1/L"]
    f1_num = lambdify(L, f1, "mpmath")
    ok1 = sp.simplify(sp.expand_trig(c1 - f1).rewrite(sp.cos)) == 0 or sp.simplify(c1 - f1) == 0
    lead = sp.limit(c1 * L**2, L, sp.oo)
    ok2 = sp.simplify(lead - f2 * L**2) == 0
    with mpmath.workdps(30):
        Lv = _L_FIG * mpmath.pi
        mv = mpmath.mpf("1e-4")
        h, hp, e, _ = _profile(mv, Lv)
        Mnum = 1 - abs(h(mpmath.pi)) / abs(h(0))
        rel = float(Mnum / (mv * f1_num(Lv)) - 1)
    ok = ok1 and ok2 and abs(rel) < 1e-3
    return Outcome("holds" if ok else "wrong", f"M_exp = 1 - dn(2 pi K/L, m) = {M} + O(m^3)",
                   {"coefficient_of_m": str(c1), "L^2 * coefficient as L -> oo": str(lead),
                    "numeric_rel_diff_m=1e-4_L=21pi": rel},
                   corrected=None if ok else f"M_exp = {M}")


@claim("text:M-exp-Delta", SEC_D, "M_exp = (pi^2/sqrt2)(lambda/L) ((Delta - Delta_F)/L)^(1/2)", kind="text",
       paper=paper_m_exp_delta, mutation=perturb())
def _m_exp_delta(ctx, paper):
    Mr = F.weak_amplitudes(2)["M_exp_r"]
    Mx = sp.expand(Mr.subs(r, L / sp.pi * sp.sqrt(_x)))
    printed = paper
    lead = sp.limit(sp.simplify(Mx / sp.sqrt(_x)) * L, L, sp.oo)
    ok = sp.simplify(lead - printed / sp.sqrt(_x) * L) == 0
    return Outcome("holds-at-leading-order" if ok else "wrong", f"M_exp = {sp.simplify(Mx)} + O(x)",
                   {"exact_in_L_form": "sqrt(2) (L/pi) sin^2(pi^2/L) ((Delta - Delta_F)/L)^(1/2)",
                    "leading_in_1/L": str(lead / L)},
                   corrected=None if ok else f"M_exp = {Mx}")


@claim("text:amplitude-predictions", SEC_D,
       "A/lambda = (1/pi)(Delta/L)^(1/2) below Delta_F; A0/lambda = lambda/(pi L) + (sqrt2/pi) x^(1/2), "
       "A1/lambda = lambda/(pi L) + (sqrt2/pi) cos(2 pi^2/L) x^(1/2) above", kind="text",
       paper=paper_amplitude_predictions, mutation=perturb(at="A1/lambda"))
def _amp_pred(ctx, paper):
    ser = PB.series_in_delta(2)
    A_lead = ser["A_over_sqrt_delta"].coeff(PB.delta_ratio, 0)  # A = A_lead sqrt(Delta/L)
    ok_below = sp.simplify(A_lead / lam * sp.sqrt(PB.delta_ratio) - paper["A/lambda"]) == 0
    wa = F.weak_amplitudes(2)
    A0x = sp.expand(wa["A0_r"].subs(r, L / sp.pi * sp.sqrt(_x)) / lam)
    A1x = sp.expand(wa["A1_r"].subs(r, L / sp.pi * sp.sqrt(_x)) / lam)
    p0, p1 = paper["A0/lambda"], paper["A1/lambda"]
    ok = ok_below and sp.simplify(A0x - p0) == 0 and sp.simplify(A1x - p1) == 0
    return Outcome("holds-at-leading-order" if ok else "wrong", f"A/lambda = {A_lead / lam} sqrt(Delta/L); A0/lambda = {A0x}; A1/lambda = {A1x}",
                   {"note": "leading order in Delta/L below, in m ~ (L (Delta - Delta_F))^(1/2) above"},
                   corrected=None if ok else "amplitudes differ")


@claim("text:xi-L-excess", SEC_D, "the displacement at xi = L exceeds Delta_F by only 0.4%", kind="text",
       paper=lambda: printed("0.4"), corrected=lambda: printed("0.032"), mutation=scale(0.05))
def _xi_excess(ctx, paper):
    got = F.xi_equals_L(30)
    oc = F.observed_critical()
    with mpmath.workdps(30):
        Lv = mpmath.mpf(1)
        ref = _state(got["m"], Lv)["Delta"] / (4 * mpmath.pi**2 / Lv) - 1
    pct = float(got["excess"] * 100)
    ok_num = abs(float(ref - got["excess"])) < 1e-25
    ev = {"m_at_xi=L": mpmath.nstr(got["m"], 15), "excess": mpmath.nstr(got["excess"], 15), "excess_percent": pct,
          "orbit_quadrature_excess": mpmath.nstr(ref, 15), "m_giving_0.4%": mpmath.nstr(oc["m_at_0.4%"], 10),
          "note": "0.4% is the excess at m ~ 0.30 (the upper end of the footnote's range m* = 0.1..0.3), not at xi = L"}
    if not ok_num:
        return Outcome("wrong", f"excess {pct:.4f}%", ev, corrected="numeric routes disagree")
    ev["printed_percent"] = str(paper)
    if agrees_with_printed(pct, paper):
        return Outcome("holds", f"excess {pct:.4f}%", ev)
    return Outcome("wrong", f"Delta(xi = L)/Delta_F - 1 = {pct:.4f}%", ev,
                   corrected=f"at xi = L (m = {float(got['m']):.4f}) the displacement exceeds Delta_F by only "
                             f"{pct:.3f}% (about 0.03%); 0.4% is reached at m = {float(oc['m_at_0.4%']):.3f}")


@claim("footnote:observed-critical", SEC_D,
       "(commented-out) kappa~ = -[h''(0)/h(0)]^(1/2), kappa~^2 = 4 m K^2/L^2; observed when kappa~ <~ 1/L, so m* >~ 0.1; "
       "P_F(m* ~ 0.1..0.3) >~ 2 - (1.001..1.011) 8 pi^2/L; Delta_F(m* ~ 0.1..0.3) >~ (1.0035..1.0039) 4 pi^2/L",
       kind="footnote", paper=paper_observed_critical, corrected=corrected_observed_critical,
       mutation=negate(at="observable_if"))
def _observed(ctx, paper):
    b = _branch()
    kt2 = sp.simplify(1 / b.xi**2)
    ok_k = sp.simplify(kt2 - paper["kappa~^2"]) == 0
    oc = F.observed_critical()
    xm = F.xi_equals_L(30)["m"]
    with mpmath.workdps(30):
        # Independent: the orbit quadrature at the same m (P ratio = eps^2 L^2/(8 pi^2), Delta ratio = Delta L/(4 pi^2))
        ref = {}
        for mv in ("0.1", "0.3"):
            st = _state(mpmath.mpf(mv), mpmath.mpf(1))
            ref[mv] = {"P_ratio": st["eps"] ** 2 / (8 * mpmath.pi**2), "Delta_ratio": st["Delta"] / (4 * mpmath.pi**2)}
        agree = max(float(abs(ref[k2][q] - oc[k2][q])) for k2 in ref for q in ("P_ratio", "Delta_ratio"))
    vals = {k2: {q: mpmath.nstr(oc[k2][q], 10) for q in ("P_ratio", "Delta_ratio")} for k2 in ("0.1", "0.3")}
    ev = {"kappa~^2": str(kt2), "m*_from_kappa~=1/L": mpmath.nstr(xm, 10), "ratios": vals, "orbit_route_max_diff": agree}
    corrected = (f"kappa~ = 1/xi >~ 1/L (not <~) gives m* >~ {float(xm):.4f}; then, since P decreases with m, "
                 f"P_F(m* = 0.1..0.3) <~ 2 - ({float(oc['0.1']['P_ratio']):.4f}..{float(oc['0.3']['P_ratio']):.4f}) 8 pi^2/L^2 "
                 f"(L^2, not L), and Delta_F(m* = 0.1..0.3) >~ ({float(oc['0.1']['Delta_ratio']):.5f}.."
                 f"{float(oc['0.3']['Delta_ratio']):.4f}) 4 pi^2/L: the lower factor is 1.00035, not 1.0035")
    ok = ok_k and agree < 1e-25
    # The printed parts against the derived ones.  kappa~ = 1/xi and the transition is seen once xi <~ L
    # (Sec. VI), so kappa~ >~ 1/L; P falls and Delta grows with m on the branch, so at m >= m* the load is
    # below P(m*) and the displacement above Delta(m*); P_F = 2 - 8 pi^2/L^2 sets the power of L.
    P_falls = ref["0.3"]["P_ratio"] > ref["0.1"]["P_ratio"]  # P = 2 - ratio 8 pi^2/L^2
    D_grows = ref["0.3"]["Delta_ratio"] > ref["0.1"]["Delta_ratio"]
    power = next((p for p in (1, 2, 3) if not sp.simplify((2 - b.P_F) * L**p).has(L)), None)
    parts = {
        "observable_if": paper["observable_if"][1] == ">=",
        "m*": agrees_with_printed(xm, paper["m*"]),
        "P_F relation": paper["P_F"]["relation"] == ("<=" if P_falls else ">="),
        "P_F factors": all(agrees_with_printed(oc[k2]["P_ratio"], f) for k2, f in zip(("0.1", "0.3"), paper["P_F"]["factors"])),
        "P_F power of L": paper["P_F"]["power_of_L"] == power,
        "Delta_F relation": paper["Delta_F"]["relation"] == (">=" if D_grows else "<="),
        "Delta_F factors": all(agrees_with_printed(oc[k2]["Delta_ratio"], f)
                               for k2, f in zip(("0.1", "0.3"), paper["Delta_F"]["factors"])),
    }
    ev["printed_parts_agree"] = parts
    if ok and all(parts.values()):
        return Outcome("holds", f"kappa~^2 = {kt2}; ratios {vals}", ev)
    return Outcome("holds-with-correction" if ok else "wrong", f"kappa~^2 = {kt2}; ratios {vals}", ev, corrected=corrected)


# --------------------------------------------------------------------------- figure
def _plot_fig4(ctx, name="fold_P_Delta_L10.5.png"):
    """P(Delta) of the fold and periodic branches and of the infinite sheet, L/lambda = 10.5 (Fig. 4)."""
    plt = ctx.pyplot()
    if plt is None:
        return None
    import numpy as np

    from asymptotics import numeric as NUM
    from asymptotics import wrinkle as W

    Lv = _L_FIG * np.pi
    lamv = 2 * np.pi
    ks = np.linspace(0, 0.35, 300)
    Dp = W.delta_over_L(ks) * Lv
    Pp = W.load(ks, Lv, _L_FIG)
    m1s = np.logspace(0, -12, 400)
    ms = 1 - m1s
    Kv, Ev = NUM.ellipk(ms, m1=m1s), NUM.ellipe(ms, m1=m1s)
    Df = 16 * Kv * Ev / Lv
    Pf = 2 - 16 * (1 + m1s) * Kv**2 / Lv**2
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot(Dp / lamv, Pp, "-", color="g", label="periodic (exact), Eqs. (delta-period-final), (p-period-final)")
    ax.plot(Df / lamv, Pf, "-.", color="r", label="fold, Eqs. (Deltafold), (pressure-fold)")
    Dg = np.linspace(0, 0.45 * lamv, 100)
    ax.plot(Dg / lamv, 2 - Dg**2 / 16, "--", color="k", label="infinite sheet, Eq. (p-infinite)")
    ax.axvline(4 * np.pi**2 / Lv / lamv, color="0.6", lw=0.8)
    ax.set_xlim(0, 0.45)
    ax.set_ylim(1.6, 2.01)
    ax.set_xlabel(r"$\Delta/\lambda$")
    ax.set_ylabel("P")
    ax.set_title(r"$L/\lambda = 10.5$")
    ax.legend(fontsize=7)
    return ctx.save_figure(fig, name)
