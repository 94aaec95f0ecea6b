r"""The fold branch of Sec. IV, its limits, the matching of Sec. V B and the numbers of Sec. VI.

Conventions
-----------
As in the paper's Sec. IV, this module is written in the PARAMETER
``m = k**2`` (the convention of :mod:`asymptotics.jacobi`); Sec. III's modulus
``k`` appears only where the periodic branch is used (:func:`slopes`).
Lengths are in units of lambda/(2 pi), so lambda = 2 pi.  The slow variable is
``S = eps s``; a prime is d/dS, a dot d/ds.  The sheet is commensurate,
L = N pi with N odd (symmetric profiles, h = eps cos(s) H_1(eps s)).

The G_1 density is taken as input,

    G_1 = int g ds,   g = a H'^2 + b H^2 - c H^4,

so that everything below follows from whatever the multiple-scale engine
derives (:func:`asymptotics.multiscale.envelope_density` reads a, b, c from
:func:`asymptotics.multiscale.leading_order`; a failure there is an error,
never replaced by the paper's numbers).  The paper's printed Eq. (energy4) has
a, b, c = 1/2, 1/8, 1/32; the engine (and the consistency relation
dG/dP = -Delta on the wrinkle branch) give 1, 1/4, 1/16: the same amplitude
equation, energies twice as large.  Energies that are compared at equal load
do not depend on this factor; energies compared at equal displacement do
(:func:`mode_energies`).

What is derived here (nothing typed in from the paper):

================================  =============================================================
paper label / statement           derivation
================================  =============================================================
amplitude                         Euler-Lagrange equation of g (SymPy's euler_equations)
footnote:jacobi-twelve            H = A f(kappa S, m) for the twelve Glaisher functions f,
                                  reduced with :func:`asymptotics.jacobi.jacobi_reduce` and
                                  solved for kappa^2, A^2; parity, poles, zeros of f',
                                  Jacobi's imaginary transformation (:func:`twelve`)
amplitudesolution, bcm            the dn entry of the above; the zeros of dn' at j K
localized-profile(-multiscale)    h = eps cos(s) H_1(eps s) with eps from Eq. (bcm)
localization-length               |H_1(0)/H_1''(0)|^(1/2), with d/dS and with d/ds
delta-first-order, Deltam         fast average of 1 - sqrt(1 - h'^2) (:func:`delta_density`),
                                  integrated with the antiderivative of dn^2
Deltafold, pressure-fold          Eq. (bcm) substituted; Eq. (def-eps)
footnote:higher-modes             G_1 of the modes kappa eps L = 2 n K (:func:`mode_energies`)
expansion-delta-loc, -p-loc       :func:`weak_series` (any order)
text:P-Delta-weak                 elimination of m by series reversion (:func:`weak_elimination`)
A0-A1-m, A0-A1-delta, M_exp       :func:`weak_amplitudes`
text:strong-limit, p-infinite     :func:`strong_series` (logarithmic series at m -> 1) and
                                  the exact identity 2 - P = (2 - m) Delta^2/(16 E^2)
text:xi-L-m, text:xi-L-excess,    :func:`xi_equals_L`, :func:`observed_critical`
footnote:observed-critical
text:slopes                       :func:`slopes` (with :mod:`asymptotics.periodic`)
================================  =============================================================

Notation (paper -> code): m -> ``m``; kappa -> ``kappa`` (the symbol) and
``FoldBranch.kappa`` (its value); epsilon -> ``eps``; S -> ``S``; H_1 ->
``FoldBranch.H1``; xi -> ``FoldBranch.xi``; Delta_F -> ``FoldBranch.Delta_F``;
A_0, A_1 -> ``FoldBranch.A0``, ``FoldBranch.A1``; the Jacobi epsilon function
calligraphic E -> :class:`asymptotics.jacobi.jacobi_epsilon`.

References
----------
Oshri, Brau, Diamant, Secs. IV, V B, VI; DLMF 22.6.iv (imaginary
transformation), 22.13 (derivatives), 22.16.14 (epsilon), 19.5 and 19.12
(K, E at m -> 0 and m -> 1).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import mpmath
import sympy as sp
from sympy.calculus.euler import euler_equations

from . import model
from .multiscale import Density, envelope_density
from .jacobi import (
    E,
    K,
    cn,
    dn,
    jacobi_epsilon,
    jacobi_reduce,
    series_m0,
    series_m1,
    sn,
)

__all__ = [
    "m",
    "m1",
    "S",
    "u",
    "eps",
    "kappa",
    "L",
    "s",
    "t",
    "r",
    "Density",
    "PAPER_ENERGY4",
    "envelope_density",
    "amplitude_equation",
    "constant_solutions",
    "delta_density",
    "wrinkle_consistency",
    "GLAISHER",
    "glaisher",
    "imaginary_transformation",
    "JacobiSolution",
    "jacobi_solution",
    "twelve",
    "FoldBranch",
    "derive",
    "mode_energies",
    "family_energy",
    "weak_series",
    "weak_elimination",
    "weak_amplitudes",
    "strong_series",
    "xi_equals_L",
    "observed_critical",
    "slopes",
]

m = sp.Symbol("m", positive=True)  # the parameter, 0 < m < 1
m1 = sp.Symbol("m1", positive=True)  # its complement 1 - m, for m -> 1
S = sp.Symbol("S", real=True)  # slow variable eps s (same symbol as asymptotics.multiscale.S)
u = sp.Symbol("u", real=True)  # argument of the Jacobi functions, kappa S
eps = sp.Symbol("epsilon", positive=True)  # Eq. (def-eps); same symbol as multiscale.eps
kappa = sp.Symbol("kappa", positive=True)
#: L (Delta - Delta_F)/pi^2, the reduced excess displacement of the weak limit.
t = sp.Symbol("t", positive=True)
#: sqrt(t).
r = sp.Symbol("r", positive=True)
L = model.L
s = model.s

_H = sp.Function("H", real=True)


# =========================================================================== the G_1 density
#: Eq. (energy4) as printed: G_1 = 1/2 int (H'^2 - H^4/16 + H^2/4) ds.
PAPER_ENERGY4 = Density(sp.Rational(1, 2), sp.Rational(1, 8), sp.Rational(1, 32), "paper Eq. (energy4) as printed")


def amplitude_equation(density: Density):
    """H'' - beta H + gamma H^3 (= 0), from SymPy's Euler-Lagrange equations of ``density``.

    Normalised so that the coefficient of H'' is 1.

    Examples
    --------
    >>> from asymptotics.fold import amplitude_equation, PAPER_ENERGY4
    >>> amplitude_equation(PAPER_ENERGY4)
    H(S)**3/8 - H(S)/4 + Derivative(H(S), (S, 2))
    """
    H = _H(S)
    el = euler_equations(density.expr(H), [H], S)[0]
    expr = sp.expand(el.lhs - el.rhs)
    return sp.expand(expr / expr.coeff(sp.diff(H, S, 2)))


def constant_solutions(density: Density):
    """The constant solutions of the amplitude equation (0 and +- sqrt(beta/gamma))."""
    x = sp.Symbol("x", real=True)
    eq = amplitude_equation(density).subs(_H(S), x).doit()
    return tuple(sorted(sp.solve(eq, x), key=lambda v: float(v)))


@lru_cache(maxsize=None)
def delta_density(order: int = 4):
    """Fast average of the integrand of Eq. (delta-h) for h = eps cos(s) H(eps s), through eps**order.

    With theta = s and d/ds = d/dtheta + eps d/dS, the integrand
    1 - sqrt(1 - h'^2) is expanded in eps and averaged over theta.  Returns a
    dict ``{power of eps: density}`` in the jet symbols ``H``, ``H'`` of
    :func:`_jet_symbols`: the leading term is eps^2 H^2/4 (from h'^2/2 with
    <sin^2> = 1/2); the eps^3 cross term averages out; at eps^4 come
    H'^2/4 (from h'^2/2) and 3 H^4/64 (from h'^4/8).
    """
    th = sp.Symbol("theta", real=True)
    H0, H1_ = _jet_symbols()
    hp = -eps * sp.sin(th) * H0 + eps**2 * sp.cos(th) * H1_
    integrand = sp.series(1 - sp.sqrt(1 - hp**2), eps, 0, order + 1).removeO()
    avg = sp.integrate(sp.expand(integrand), (th, 0, 2 * sp.pi)) / (2 * sp.pi)
    avg = sp.expand(avg)
    return {p: sp.factor(avg.coeff(eps, p)) for p in range(order + 1) if avg.coeff(eps, p) != 0}


def _jet_symbols():
    return sp.Symbol("H", real=True), sp.Symbol("H'", real=True)


def wrinkle_consistency(density: Density) -> dict:
    """Check dG/dP = -Delta on the wrinkle branch H = sqrt(beta/gamma); return the ratio.

    On the constant envelope H_0, G = eps^4 L g(H_0) and, from
    :func:`delta_density`, Delta = eps^2 L H_0^2/4 at leading order.  With
    P = 2 - eps^2, dG/dP = -Delta reads 2 g(H_0) = H_0^2/4.  ``ratio`` is
    8 g(H_0)/H_0^2: 1 for a consistently scaled density, 1/2 for the printed
    Eq. (energy4).
    """
    H0sq = density.beta / density.gamma
    g0 = density.b * H0sq - density.c * H0sq**2
    d2 = delta_density(2)[2].subs(_jet_symbols()[0] ** 2, H0sq)
    ratio = sp.nsimplify(2 * g0 / d2)
    return {"H0^2": H0sq, "g(H0)": g0, "delta_density(H0)": d2, "ratio": ratio}


# =========================================================================== the twelve functions
#: Glaisher's notation pq = p/q with p, q in {s, c, d, n} (n stands for 1).
GLAISHER = ("sn", "cn", "dn", "cd", "sd", "nd", "dc", "nc", "sc", "ns", "ds", "cs")
_LETTER = {"s": sn, "c": cn, "d": dn}


def glaisher(name: str, arg, par):
    """The Jacobi function ``name`` (Glaisher's notation) written with sn, cn, dn.

    Examples
    --------
    >>> import sympy as sp
    >>> from asymptotics.fold import glaisher
    >>> x, m = sp.symbols('x m')
    >>> glaisher('cd', x, m), glaisher('ns', x, m)
    (cn(x, m)/dn(x, m), 1/sn(x, m))
    """
    p, q = name
    num = sp.S.One if p == "n" else _LETTER[p](arg, par)
    den = sp.S.One if q == "n" else _LETTER[q](arg, par)
    return num / den


@lru_cache(maxsize=None)
def imaginary_transformation() -> dict:
    """f(i u | m) = factor * partner(u | 1 - m) for each of the twelve, derived from three relations.

    Only Jacobi's imaginary transformation of sn, cn, dn is used,
    sn(iu|m) = i sc(u|m1), cn(iu|m) = nc(u|m1), dn(iu|m) = dc(u|m1)
    (DLMF 22.6.iv, Table 22.6.1); each quotient is matched against the
    twelve functions of parameter m1.
    """
    x, mm = sp.Symbol("x", real=True), sp.Symbol("mm", positive=True)
    base = {
        sn(x, mm): sp.I * sn(x, 1 - mm) / cn(x, 1 - mm),
        cn(x, mm): 1 / cn(x, 1 - mm),
        dn(x, mm): dn(x, 1 - mm) / cn(x, 1 - mm),
    }
    out = {}
    for name in GLAISHER:
        image = glaisher(name, x, mm).xreplace(base)
        for cand in GLAISHER:
            ratio = sp.simplify(image / glaisher(cand, x, 1 - mm))
            if not ratio.free_symbols:
                out[name] = (ratio, cand)
                break
        else:  # pragma: no cover - the table is closed under the transformation
            raise ArithmeticError(f"no partner for {name}")
    return out


def _zero_progression(factor, sd):
    """Real zeros of one factor of a polynomial in the dummies (s, c, d) as (offset, step) in K.

    ``sd = (s, c, d, mm)``.  sn vanishes at 2jK, cn at (2j+1)K, dn nowhere
    on the real line (m < 1); a factor in s alone is classified by its real
    roots in [-1, 1] at a sample parameter.
    """
    s_, c_, d_, mm = sd
    if factor == s_:
        return (0, 2)
    if factor == c_:
        return (1, 2)
    if factor == d_:
        return None
    if factor.free_symbols - {s_, mm}:
        raise NotImplementedError(f"factor {factor} mixes cn or dn with other terms")
    if not factor.has(s_):
        return None
    # m = 1/3: a generic interior parameter; sn takes each value in [-1, 1] on the real line.
    roots = [z for z in sp.Poly(factor.subs(mm, sp.Rational(1, 3)), s_).real_roots() if abs(z) <= 1]
    if not roots:
        return None
    if all(abs(z) == 1 for z in roots):
        return (1, 2)
    raise NotImplementedError(f"zeros of {factor} are not at multiples of K")


def _zero_sets(expr, arg, par):
    """Zeros and poles on the real line of a rational expression in sn, cn, dn of (arg, par).

    Even powers of cn and dn are first reduced with the Pythagorean
    identities, so that e.g. m cn^2 - dn^2 = -(1 - m) is recognised as a
    constant.  Returns ``(zeros, poles)``, sets of (offset, step) in units of K.
    """
    s_, c_, d_ = sp.symbols("s_ c_ d_")
    mm = sp.Symbol("mm", positive=True)
    e = expr.xreplace({sn(arg, par): s_, cn(arg, par): c_, dn(arg, par): d_}).subs(par, mm)
    num, den = sp.fraction(sp.together(e))

    def red(p):
        p = sp.expand(p)
        p = p.replace(lambda x: x.is_Pow and x.base == c_ and x.exp.is_Integer and x.exp >= 2,
                      lambda x: c_ ** (x.exp % 2) * (1 - s_**2) ** (x.exp // 2))
        p = p.replace(lambda x: x.is_Pow and x.base == d_ and x.exp.is_Integer and x.exp >= 2,
                      lambda x: d_ ** (x.exp % 2) * (1 - mm * s_**2) ** (x.exp // 2))
        return sp.expand(p)

    out = []
    for part in (red(num), red(den)):
        progs = set()
        for fac, _mult in sp.factor_list(part, s_, c_, d_)[1]:
            pr = _zero_progression(fac, (s_, c_, d_, mm))
            if pr is not None:
                progs.add(pr)
        out.append(progs)
    return out[0], out[1]


def _in_progressions(j, progs):
    return any((j - off) % step == 0 for off, step in progs)


@dataclass(frozen=True)
class JacobiSolution:
    """H = A f(kappa S, m) for one Glaisher function f; see :func:`jacobi_solution`."""

    name: str
    f: sp.Expr  # f(u, m) in sn, cn, dn
    p: sp.Expr  # f'' = p f + q f^3 (derived)
    q: sp.Expr
    kappa2: sp.Expr  # kappa^2 as a function of m
    A2: sp.Expr  # A^2 as a function of m
    parity: int  # +1 even, -1 odd
    poles: frozenset  # (offset, step) in K of the real poles of f
    fprime_zeros: frozenset  # (offset, step) in K of the real zeros of f'
    real_range: sp.Set  # m in [0, 1] with kappa^2 > 0 and A^2 > 0
    imaginary: dict  # route through kappa = i kappa': {"range", "partner", "factor", "real"}
    hinged_j: tuple  # j with kappa eps L/2 = j K admissible (f' = 0 there, no pole inside), j <= 8
    residual: sp.Expr  # reduced residual for (kappa2, A2) substituted: 0

    @property
    def bounded(self) -> bool:
        """True when f has no pole on the real line (m < 1)."""
        return not self.poles

    @property
    def quantization(self) -> str:
        if not self.hinged_j:
            return "none"
        js = self.hinged_j
        step = js[1] - js[0] if len(js) > 1 else 0
        first = 2 * js[0]
        return f"kappa eps L = {first} K" + (f" + {2 * step} n K, n = 0, 1, ..." if step else "")


def _interval_where_positive(expr):
    dom = sp.Interval(0, 1)
    return sp.solveset(sp.simplify(expr) > 0, m, dom)


@lru_cache(maxsize=None)
def jacobi_solution(name: str, density: Density | None = None, jmax: int = 8) -> JacobiSolution:
    """Substitute H = A f(kappa S, m) into the amplitude equation and solve for kappa^2, A^2.

    The residual A kappa^2 f'' - beta A f + gamma A^3 f^3 (divided by A) is
    brought to the Jacobi normal form; its coefficients in sn must vanish,
    which is linear in X = kappa^2 and Y = A^2.  The same reduction gives
    f'' = p f + q f^3, so X = beta/p and Y = -beta q/(gamma p).

    Parameters
    ----------
    name : str
        One of :data:`GLAISHER`.
    density : Density, optional
        Default: the engine's, :func:`asymptotics.multiscale.envelope_density`.
    jmax : int
        Largest j tried for the hinged condition kappa eps L/2 = j K.
    """
    density = envelope_density() if density is None else density
    beta, gamma = density.beta, density.gamma
    f = glaisher(name, u, m)
    X, Y, pp, qq = sp.symbols("X Y p q")
    fpp = sp.diff(f, u, 2)

    def solve_linear(expr, unknowns):
        red = jacobi_reduce(expr)
        sdum = sp.Dummy("s")
        num = sp.numer(sp.together(red))
        num = num.xreplace({sn(u, m): sdum, cn(u, m): sp.Dummy("c"), dn(u, m): sp.Dummy("d")})
        gens = sorted(num.free_symbols - set(unknowns) - {m}, key=str)
        eqs = sp.Poly(sp.expand(num), *gens).coeffs() if gens else [num]
        sol = sp.solve(eqs, unknowns, dict=True)
        if len(sol) != 1:
            raise ArithmeticError(f"{name}: no unique solution for {unknowns}: {sol}")
        return sol[0], red

    pq, _ = solve_linear(fpp - pp * f - qq * f**3, [pp, qq])
    p_, q_ = sp.factor(pq[pp]), sp.factor(pq[qq])
    sol, _ = solve_linear(X * fpp - beta * f + gamma * Y * f**3, [X, Y])
    X_, Y_ = sp.factor(sol[X]), sp.factor(sol[Y])
    res = jacobi_reduce(X_ * fpp - beta * f + gamma * Y_ * f**3)

    odd = sp.simplify(f.subs(u, -u) + f) == 0
    even = sp.simplify(f.subs(u, -u) - f) == 0
    parity = 1 if even else (-1 if odd else 0)

    _, poles = _zero_sets(f, u, m)
    zeros_fp, _ = _zero_sets(sp.diff(f, u), u, m)
    hinged = []
    for j in range(1, jmax + 1):
        if not _in_progressions(j, zeros_fp):
            continue
        if any(_in_progressions(i, poles) for i in range(j + 1)):
            continue  # a pole in [-jK, jK]: unbounded on the sheet (the ends jK included)
        hinged.append(j)

    real = _interval_where_positive(X_).intersect(_interval_where_positive(Y_))
    factor, partner = imaginary_transformation()[name]
    imag_range = _interval_where_positive(-X_)
    # kappa = i kappa': H = A factor partner(kappa' S | 1 - m); real iff A factor is real.
    a_real = _interval_where_positive(Y_).intersect(imag_range)
    a_imag = _interval_where_positive(-Y_).intersect(imag_range)
    real_via_imag = a_real if factor.is_real else a_imag
    imag = {"range": real_via_imag, "partner": partner, "factor": factor,
            "real": real_via_imag != sp.S.EmptySet}
    return JacobiSolution(name=name, f=f, p=p_, q=q_, kappa2=X_, A2=Y_, parity=parity, poles=frozenset(poles),
                          fprime_zeros=frozenset(zeros_fp), real_range=real, imaginary=imag,
                          hinged_j=tuple(hinged), residual=res)


def _family_trend(sol: JacobiSolution, samples=8, dps=15):
    """How the lowest hinged mode of a real family evolves with m (numerically, L = 1).

    Returns the signs of the changes of Delta, of the envelope amplitude
    |H(0)| = |A f(0)|, of the height at the centre |h(0)| = eps |A f(0)| and of
    the largest height eps max|A f| (over the extrema at multiples of K), and
    whether the amplitudes grow with Delta.  All lengths scale with L, so L = 1.
    """
    from .printing import lambdify

    rng = sol.real_range
    if rng == sp.S.EmptySet or not sol.hinged_j:
        return None
    lo, hi = float(rng.inf), float(rng.sup)
    j = sol.hinged_j[0]
    fnum = lambdify((u, m), sol.f, backend="mpmath")
    Xn = lambdify(m, sol.kappa2, backend="mpmath")
    Yn = lambdify(m, sol.A2, backend="mpmath")
    rows = []
    with mpmath.workdps(dps):
        for i in range(1, samples + 1):
            mv = mpmath.mpf(lo) + (mpmath.mpf(hi) - lo) * i / (samples + 1)
            Kv = mpmath.ellipk(mv)
            U = j * Kv
            kap, A = mpmath.sqrt(Xn(mv)), mpmath.sqrt(Yn(mv))
            epsL = 2 * U / kap
            D = epsL / 4 * A**2 / kap * mpmath.quad(lambda x: fnum(x, mv) ** 2, mpmath.linspace(-U, U, 2 * j + 1))
            env0 = abs(A * fnum(0, mv)) if sol.parity == 1 else mpmath.mpf(0)
            peak = max(abs(A * fnum(i2 * Kv, mv)) for i2 in range(j + 1))
            rows.append((mv, D, env0, epsL * env0, epsL * peak))

    def trend(col):
        diffs = [b[col] - a[col] for a, b in zip(rows, rows[1:])]
        if all(d > 0 for d in diffs):
            return "increasing"
        if all(d < 0 for d in diffs):
            return "decreasing"
        if all(d == 0 for d in diffs):
            return "constant"
        return "non-monotonic"

    return {
        "m_range": (lo, hi),
        "lowest_j": j,
        "Delta(m)": trend(1),
        "envelope_H(0)(m)": trend(2) if sol.parity == 1 else "n/a (odd)",
        "height_h(0)(m)": trend(3) if sol.parity == 1 else "n/a (odd)",
        "peak_height(m)": trend(4),
        "samples": [(float(a), float(b), float(c), float(d), float(e)) for a, b, c, d, e in rows],
    }


@lru_cache(maxsize=None)
def twelve(density: Density | None = None, with_trends: bool = True) -> dict:
    """All twelve Jacobi-function envelopes and their properties (see :func:`jacobi_solution`).

    Returns ``{name: {"solution": JacobiSolution, "trend": dict or None,
    "physical": bool}}``, where ``physical`` means: real kappa and A on some
    m-range, even, bounded on the sheet, and hinged for some j.
    """
    density = envelope_density() if density is None else density
    out = {}
    for name in GLAISHER:
        sol = jacobi_solution(name, density)
        phys = sol.real_range != sp.S.EmptySet and sol.parity == 1 and bool(sol.hinged_j)
        trend = _family_trend(sol) if (with_trends and sol.real_range != sp.S.EmptySet and sol.hinged_j) else None
        out[name] = {"solution": sol, "trend": trend, "physical": phys}
    return out


# =========================================================================== the dn branch
@dataclass(frozen=True)
class FoldBranch:
    """The fold branch, Eqs. (amplitudesolution)-(A_0m1), derived for a G_1 density."""

    density: Density
    amplitude_equation: sp.Expr
    solution: JacobiSolution  # the dn entry of :func:`twelve`
    kappa: sp.Expr  # kappa(m)
    A: sp.Expr  # amplitude of H_1 = A dn(kappa S, m)
    H1: sp.Expr  # of S
    hinged_j: tuple  # kappa eps L = 2 j K
    eps: sp.Expr  # eps(m, L) on the lowest mode, from Eq. (bcm)
    P: sp.Expr  # Eq. (pressure-fold)
    h_multiscale: sp.Expr  # Eq. (localized-profile-multiscale), of s, eps, m
    h: sp.Expr  # Eq. (localized-profile), of s, L, m
    xi_slow: sp.Expr  # |H_1(0)/H_1''(0)|^(1/2) with d/dS, in units of S
    xi: sp.Expr  # the same with d/ds, in units of s (Eq. localization-length)
    Delta_eps: sp.Expr  # Eq. (Deltam): Delta as a function of eps, kappa(m), L before Eq. (bcm)
    Delta: sp.Expr  # Eq. (Deltafold)
    Delta_F: sp.Expr  # Eq. (critical-disp)
    P_F: sp.Expr
    A0: sp.Expr  # |h(0)|
    A1: sp.Expr  # |h(pi)|
    G: sp.Expr  # eps^4 G_1 on the lowest mode, as a function of m and L
    thermodynamic_residual: sp.Expr  # dG/dm - Delta d(eps^2)/dm (0 iff dG/dP = -Delta)
    integrals: dict = field(default_factory=dict)  # antiderivatives used


def _on_unit_interval(expr):
    """Simplify using 0 < m < 1 (SymPy knows only m > 0): substitute m = 1 - m1, m1 > 0.

    Valid because every quantity here is evaluated for 0 < m < 1; roots such
    as sqrt(1/(2 - m)) and |m - 2| then simplify.
    """
    x = sp.Dummy("x", positive=True)
    e = sp.simplify(sp.sympify(expr).subs(m, 1 - x))
    return sp.simplify(e.subs(x, 1 - m))


def _antiderivative_sn(expr):
    """An antiderivative alpha u + beta E(u|m) + gamma sn cn dn of a polynomial in sn^2 (degree <= 2)."""
    al, be, ga = sp.symbols("alpha beta gamma")
    F = al * u + be * jacobi_epsilon(u, m) + ga * sn(u, m) * cn(u, m) * dn(u, m)
    red = jacobi_reduce(sp.diff(F, u) - expr)
    sd = sp.Dummy("s")
    num = sp.numer(sp.together(red)).xreplace({sn(u, m): sd})
    sol = sp.solve(sp.Poly(sp.expand(num), sd).coeffs(), [al, be, ga], dict=True)
    if len(sol) != 1:
        raise ArithmeticError(f"no antiderivative of the assumed form for {expr}")
    F = F.subs(sol[0])
    if jacobi_reduce(sp.diff(F, u) - expr) != 0:  # pragma: no cover - guarded by the solve
        raise ArithmeticError("antiderivative check failed")
    return F


@lru_cache(maxsize=None)
def derive(density: Density | None = None) -> FoldBranch:
    """Derive the fold branch from a G_1 density (default: the engine's, :func:`asymptotics.multiscale.envelope_density`); cached.

    Examples
    --------
    >>> import sympy as sp
    >>> from asymptotics.fold import derive, m, L
    >>> from asymptotics.jacobi import K, E
    >>> b = derive()
    >>> sp.simplify(b.Delta - 16 * K(m) * E(m) / L)
    0
    >>> sp.simplify(b.kappa - 1 / (2 * sp.sqrt(2 - m)))
    0
    """
    density = envelope_density() if density is None else density
    amp = amplitude_equation(density)
    sol = jacobi_solution("dn", density)
    kap = _on_unit_interval(sp.sqrt(sol.kappa2))
    A = _on_unit_interval(sp.sqrt(sol.A2))
    H1 = A * dn(kap * S, m)
    j0 = sol.hinged_j[0]
    # Eq. (bcm): kappa eps L/2 = j0 K on the lowest mode.
    eps_m = _on_unit_interval(2 * j0 * K(m) / (kap * L))
    P = sp.expand(2 - eps_m**2)  # Eq. (def-eps) with P_W = 2
    h_ms = eps * sp.cos(s) * H1.subs(S, eps * s)
    h = sp.simplify(h_ms.subs(eps, eps_m))

    # Localization length: the envelope's curvature at its maximum.
    xi_slow = _on_unit_interval(sp.sqrt(sp.Abs(H1.subs(S, 0) / sp.diff(H1, S, 2).subs(S, 0))))
    env_s = H1.subs(S, eps * s)
    xi = sp.sqrt(sp.Abs(env_s.subs(s, 0) / sp.diff(env_s, s, 2).subs(s, 0)))
    xi = _on_unit_interval(xi.subs(eps, eps_m))

    # Delta at leading order: int (eps^2/4) H^2 ds = (eps/4) int H^2 dS (delta_density).
    dd = delta_density(2)[2]
    Fdn2 = _antiderivative_sn(jacobi_reduce(dn(u, m) ** 2))  # = E(u|m)
    # (eps/4) int_{-eps L/2}^{eps L/2} A^2 dn(kappa S)^2 dS, u = kappa S
    coeff = sp.simplify(dd.subs(_jet_symbols()[0], 1))  # 1/4
    ratio = sp.simplify(A / kap)  # A = ratio * kappa (4 for Eq. (energy4))
    U = kappa * eps * L / 2
    # (eps/4) int A^2 dn(kappa S)^2 dS = eps coeff ratio^2 kappa [E(u|m)] over u in [-U, U]
    Delta_eps = sp.expand(eps * coeff * ratio**2 * kappa * (Fdn2.subs(u, U) - Fdn2.subs(u, -U)))
    Delta = sp.simplify(Delta_eps.subs(kappa, kap).subs(eps, eps_m))
    Delta_F = sp.simplify(Delta.subs(m, 0))
    P_F = sp.simplify(P.subs(m, 0))

    A0 = sp.simplify(h.subs(s, 0))
    A1 = sp.simplify(-h.subs(s, sp.pi))  # cos(pi) = -1 and dn > 0

    # G = eps^4 int g ds = eps^3 int g dS on the lowest mode.
    g = density.expr(H1)
    g_u = jacobi_reduce(sp.expand(g.doit().subs(S, u / kap)))
    Fg = _antiderivative_sn(g_u)
    Uj = j0 * K(m)
    G = sp.simplify(eps_m**3 / kap * (Fg.subs(u, Uj) - Fg.subs(u, -Uj)))
    thermo = sp.simplify(sp.diff(G, m) - Delta * sp.diff(eps_m**2, m))

    return FoldBranch(
        density=density,
        amplitude_equation=amp,
        solution=sol,
        kappa=kap,
        A=A,
        H1=H1,
        hinged_j=sol.hinged_j,
        eps=eps_m,
        P=P,
        h_multiscale=eps * sp.cos(s) * ratio * kappa * dn(kappa * eps * s, m),
        h=h,
        xi_slow=xi_slow,
        xi=xi,
        Delta_eps=Delta_eps,
        Delta=Delta,
        Delta_F=Delta_F,
        P_F=P_F,
        A0=A0,
        A1=A1,
        G=G,
        thermodynamic_residual=thermo,
        integrals={"int dn^2": Fdn2, "int g du": Fg},
    )


# =========================================================================== higher modes
def _solve_increasing_in_m(fun):
    """Root in (0, 1) of a function increasing in m, solved in y = -log(1 - m).

    Large displacements put m within exp(-Delta L/8) of 1, so the root is
    sought in y (bisection-like Illinois iterations on [1e-12, 100], i.e. 1 - m down to 4e-44) with 60
    guard digits, which keep 1 - m = exp(-y) exact enough for K(m).
    """
    with mpmath.workdps(mpmath.mp.dps + 60):
        g = lambda y: fun(1 - mpmath.exp(-y))  # noqa: E731
        y = mpmath.findroot(g, (mpmath.mpf("1e-12"), mpmath.mpf(100)), solver="illinois")
        mv = 1 - mpmath.exp(-y)
    return mv


def mode_energies(n_max: int = 3, tau_over_tauF=3.5, D_over_DF=10, density: Density | None = None, dps: int = 30) -> dict:
    """Energies of the modes kappa eps L = 2 n K(m), n = 1..n_max, at equal load and equal displacement.

    Mode n covers n periods 2K of dn.  With G = eps^3 int g dS and
    Delta = (eps/4) int H^2 dS:

    * equal load: eps and L fixed, tau = eps L = tau_over_tauF * tau_F;
      mode n has tau = 2 n K(m)/kappa(m) (exists for tau > n tau_F); at fixed
      load the potential is G = E - P Delta.  Returned: (G - G_W)/eps^3 for
      each mode, G_W = eps^4 L g(H_0) being the wrinkles' (0 for them).
    * equal displacement: Delta and L fixed, D = Delta L = D_over_DF * D_F
      (D_F = 4 pi^2); mode n has D = 16 n^2 K E (exists for D > n^2 D_F); at
      fixed displacement the potential is E = G + P Delta, and
      E - 2 Delta = G - eps^2 Delta (exact, P = 2 - eps^2) is returned as
      (E - 2 Delta) L^3/D^2, which is -1 for the wrinkles.

    The equal-load ordering does not depend on the overall scale of the
    density; the equal-displacement numbers do, so they are also returned for
    the printed Eq. (energy4) (``printed_scale``).
    """
    density = envelope_density() if density is None else density
    b = derive(density)
    sol = b.solution
    from .printing import lambdify

    kap = lambdify(m, b.kappa, backend="mpmath")
    Fg = b.integrals["int g du"]
    Fgn = lambdify(m, sp.simplify(Fg.subs(u, K(m)) - Fg.subs(u, -K(m))), backend="mpmath")
    Fd = lambdify(m, sp.simplify(b.A**2 * 2 * E(m)), backend="mpmath")  # int_{-K}^{K} H^2 du
    H0sq = density.beta / density.gamma
    g0 = float(density.b * H0sq - density.c * H0sq**2)
    scale_printed = float(PAPER_ENERGY4.a / density.a)
    out = {"tau_over_tauF": tau_over_tauF, "D_over_DF": D_over_DF, "equal_load": {}, "equal_displacement": {},
           "density": density.source, "quantization": sol.quantization}
    with mpmath.workdps(dps):
        tauF = mpmath.pi / kap(0)  # 2 K(0)/kappa(0), K(0) = pi/2
        tau = tauF * mpmath.mpf(tau_over_tauF)
        # wrinkles at equal load: (G_W)/eps^3 = tau g0
        out["equal_load"]["wrinkles"] = 0.0
        for n in range(1, n_max + 1):
            if tau <= n * tauF:
                out["equal_load"][n] = None
                continue
            mv = _solve_increasing_in_m(lambda x, n=n: 2 * n * mpmath.ellipk(x) / kap(x) - tau)
            # int g dS over the sheet = n * (1/kappa) int_{-K}^{K} g du
            G_over_eps3 = n * Fgn(mv) / kap(mv)
            out["equal_load"][n] = {"m": float(mv), "1-m": float(1 - mv), "(G-G_W)/eps^3": float(G_over_eps3 - tau * g0)}
        DF = 4 * mpmath.pi**2
        D = DF * mpmath.mpf(D_over_DF)
        # wrinkles: eps^2 = 2 Delta/L, G_W = eps^4 L g0, E - 2 Delta = G - eps^2 Delta
        out["equal_displacement"]["wrinkles"] = {"(E-2Delta)L^3/D^2": float(4 * g0 - 2),
                                                 "printed_scale": float(4 * g0 * scale_printed - 2)}
        for n in range(1, n_max + 1):
            if D <= n**2 * DF:
                out["equal_displacement"][n] = None
                continue
            # Delta L = (eps L/4) n int_{-K}^{K} H^2 du / kappa, eps L = 2 n K/kappa
            def DL(x, n=n):
                epsL = 2 * n * mpmath.ellipk(x) / kap(x)
                return epsL / 4 * n * Fd(x) / kap(x)

            mv = _solve_increasing_in_m(lambda x: DL(x) - D)
            epsL = 2 * n * mpmath.ellipk(mv) / kap(mv)
            GL3 = epsL**3 * n * Fgn(mv) / kap(mv)  # G L^3 = (eps L)^3 int g dS
            val = (GL3 - epsL**2 * D) / D**2
            valp = (GL3 * scale_printed - epsL**2 * D) / D**2
            out["equal_displacement"][n] = {"m": float(mv), "1-m": float(1 - mv), "(E-2Delta)L^3/D^2": float(val),
                                            "printed_scale": float(valp)}
    return out


def family_energy(name: str, tau_over_tauF, density: Density | None = None, dps: int = 20) -> dict:
    """(G - G_W)/eps^3 of the lowest hinged mode of a real Jacobi family at the load tau = eps L.

    tau_F = pi/kappa_dn(0) is the threshold of the dn family; ``tau_over_tauF``
    fixes the load.  The family's parameter m solves 2 j K(m)/kappa(m) = tau
    on its real range (searched as m = lo + (1 - lo)(1 - exp(-y))).  G/eps^3 =
    (1/kappa) int_{-jK}^{jK} [a A^2 kappa^2 f'^2 + b A^2 f^2 - c A^4 f^4] du, by
    quadrature.  Returns None when the family has no real hinged solution at
    this load.
    """
    from .printing import lambdify

    density = envelope_density() if density is None else density
    sol = jacobi_solution(name, density)
    if sol.real_range == sp.S.EmptySet or not sol.hinged_j:
        return None
    j = sol.hinged_j[0]
    f = lambdify((u, m), sol.f, backend="mpmath")
    fp = lambdify((u, m), sp.diff(sol.f, u), backend="mpmath")
    Xn = lambdify(m, sol.kappa2, backend="mpmath")
    Yn = lambdify(m, sol.A2, backend="mpmath")
    kd = lambdify(m, derive(density).kappa, backend="mpmath")
    a, b, c = (mpmath.mpf(sp.Rational(v).p) / sp.Rational(v).q for v in (density.a, density.b, density.c))
    H0sq = density.beta / density.gamma
    g0 = mpmath.mpf(sp.Rational(density.b * H0sq - density.c * H0sq**2).p) / sp.Rational(density.b * H0sq - density.c * H0sq**2).q
    with mpmath.workdps(dps):
        tau = mpmath.pi / kd(0) * mpmath.mpf(tau_over_tauF)
        lo = mpmath.mpf(sp.Rational(sol.real_range.inf).p) / sp.Rational(sol.real_range.inf).q
        with mpmath.workdps(dps + 40):
            def tau_of_y(y):
                mv = lo + (1 - lo) * (1 - mpmath.exp(-y))
                return 2 * j * mpmath.ellipk(mv) / mpmath.sqrt(Xn(mv))

            y_lo = mpmath.mpf("1e-12")
            if tau_of_y(y_lo) > tau:
                return None  # below the family's threshold load
            y = mpmath.findroot(lambda yy: tau_of_y(yy) - tau, (y_lo, mpmath.mpf(60)), solver="illinois")
            mv = lo + (1 - lo) * (1 - mpmath.exp(-y))
        kap, A = mpmath.sqrt(Xn(mv)), mpmath.sqrt(Yn(mv))
        Kv = mpmath.ellipk(mv)
        g = lambda x: a * A**2 * kap**2 * fp(x, mv) ** 2 + b * A**2 * f(x, mv) ** 2 - c * A**4 * f(x, mv) ** 4  # noqa: E731
        G = mpmath.quad(g, mpmath.linspace(-j * Kv, j * Kv, 2 * j + 1)) / kap
        return {"m": mv, "(G-G_W)/eps^3": G - tau * g0, "tau": tau}


# =========================================================================== weak localization
@lru_cache(maxsize=None)
def weak_series(order: int = 8, density: Density | None = None) -> dict:
    """Delta(m) and P(m) about m = 0 through m**order, as pi^2/L and pi^2/L^2 times rationals.

    Returns ``{"Delta": d(m), "P": p(m)}`` with Delta = (pi^2/L) d(m) and
    2 - P = (pi^2/L^2) p(m); both d and p are polynomials with rational
    coefficients.
    """
    b = derive(envelope_density() if density is None else density)
    d = sp.expand(series_m0(b.Delta * L / sp.pi**2, m, order + 1))
    p = sp.expand(series_m0((2 - b.P) * L**2 / sp.pi**2, m, order + 1))
    return {"Delta": d, "P": p}


def _revert_sqrt(t_of_m, order):
    """Invert t = t2 m^2 + t3 m^3 + ... as m = sum_j c_j r^j with r = sqrt(t), through r**order."""
    t2 = t_of_m.coeff(m, 2)
    cs = sp.symbols(f"c1:{order + 1}")
    mr = sum(c * r**j for j, c in enumerate(cs, start=1))
    expr = sp.expand(sp.series(t_of_m.subs(m, mr), r, 0, order + 2).removeO())
    sol = {cs[0]: 1 / sp.sqrt(t2)}
    for j in range(2, order + 1):
        cj = sp.solve(expr.coeff(r, j + 1).subs(sol), cs[j - 1])
        sol[cs[j - 1]] = sp.simplify(cj[0])
    return sp.expand(mr.subs(sol))


@lru_cache(maxsize=None)
def weak_elimination(order: int = 6, density: Density | None = None) -> dict:
    """P as a series in t = L (Delta - Delta_F)/pi^2 near Delta_F (m eliminated).

    Returns ``{"m_of_r": m(r) with r = sqrt(t), "p_of_t": (2 - P) L^2/pi^2 as a
    series in t (half-integer powers kept if any)}``.  Leading order:
    m = sqrt(8 t), p = 8 + 6 t, i.e. P = 2 - 2 Delta_F/L - 6 (Delta - Delta_F)/L.
    """
    ws = weak_series(order + 2, density)
    d, p = ws["Delta"], ws["P"]
    t_of_m = sp.expand(d - d.subs(m, 0))
    mr = _revert_sqrt(t_of_m, order)
    pr = sp.expand(sp.series(p.subs(m, mr), r, 0, order + 1).removeO())
    return {"m_of_r": mr, "p_of_r": pr, "p_of_t": sp.expand(pr.subs(r, sp.sqrt(t)))}


@lru_cache(maxsize=None)
def weak_amplitudes(order: int = 3, density: Density | None = None) -> dict:
    """A0 = |h(0)|, A1 = |h(pi)| and M_exp = 1 - A1/A0 about m = 0, and in terms of Delta.

    A0 = 8K/L and A1 = (8K/L) dn(2 pi K/L, m) exactly on the fold branch;
    dn(U, m) is expanded with the layer's exact m -> 0 series at fixed U, then
    U = 2 pi K(m)/L is substituted and re-expanded.  In terms of the
    displacement, m = m(r) from :func:`weak_elimination` with
    r = sqrt(L (Delta - Delta_F))/pi.
    """
    b = derive(envelope_density() if density is None else density)
    Uc = sp.Symbol("U", positive=True)
    A0 = sp.expand(series_m0(b.A0, m, order + 1))
    dnU = series_m0(dn(Uc, m), m, order + 1)
    Kser = series_m0(K(m), m, order + 1)
    pref = b.A0 / K(m)  # 8/L
    A1 = pref * Kser * dnU.subs(Uc, 2 * sp.pi * Kser / L)
    A1 = sp.expand(sp.series(A1, m, 0, order + 1).removeO())
    M = sp.expand(sp.series(1 - dnU.subs(Uc, 2 * sp.pi * Kser / L), m, 0, order + 1).removeO())
    mr = weak_elimination(max(order, 2), density)["m_of_r"]
    A0_r = sp.expand(sp.series(A0.subs(m, mr), r, 0, 2).removeO())
    A1_r = sp.expand(sp.series(A1.subs(m, mr), r, 0, 2).removeO())
    M_r = sp.expand(sp.series(M.subs(m, mr), r, 0, 2).removeO())
    return {"A0": A0, "A1": A1, "M_exp": M, "A0_r": A0_r, "A1_r": A1_r, "M_exp_r": M_r}


# =========================================================================== strong localization
@lru_cache(maxsize=None)
def strong_series(n: int = 3, density: Density | None = None) -> dict:
    """The m -> 1 limit: relative corrections of Delta ~ 16 K/L and P ~ 2 - 16 K^2/L^2.

    Returns the m1 = 1 - m series (log(m1) counts as order one) of
    ``Delta L/(16 K)`` (= E(m)), of ``(2 - P) L^2/(16 K^2)`` (= 2 - m), and of
    ``(2 - P)/(Delta^2/16)``, which is exactly (2 - m)/E(m)^2 on the fold branch.
    """
    b = derive(envelope_density() if density is None else density)
    rD = sp.simplify(b.Delta * L / (16 * K(m)))
    rP = sp.simplify((2 - b.P) * L**2 / (16 * K(m) ** 2))
    ratio = sp.simplify((2 - b.P) / (b.Delta**2 / 16))
    return {
        "Delta_over_16K/L": rD,
        "Delta_over_16K/L_series": series_m1(rD, m, m1, n),
        "(2-P)_over_16K^2/L^2": rP,
        "(2-P)_over_16K^2/L^2_series": sp.expand(rP.subs(m, 1 - m1)),
        "(2-P)_over_Delta^2/16": ratio,
        "(2-P)_over_Delta^2/16_series": series_m1(ratio, m, m1, n),
        "A0_over_Delta/2": sp.simplify(b.A0 / (b.Delta / 2)),
        "xi_times_Delta/8": _on_unit_interval(b.xi * b.Delta / 8),
    }


# =========================================================================== numbers of Secs. IV and VI
def xi_equals_L(dps: int = 30, density: Density | None = None):
    """The parameter m at which xi(m) = L (text of Sec. IV: m ~ 0.096), and Delta/Delta_F - 1 there.

    xi/L does not depend on L, so the root is solved for at L = 1 with
    mpmath.findroot at ``dps`` digits, certified by a second solve at
    ``dps + 10`` digits.
    """
    b = derive(envelope_density() if density is None else density)
    from .printing import lambdify

    ratio = lambdify(m, sp.simplify(b.xi / L), backend="mpmath")
    excess = lambdify(m, sp.simplify(b.Delta / b.Delta_F - 1), backend="mpmath")
    vals = []
    for d in (dps, dps + 10):
        with mpmath.workdps(d):
            root = mpmath.findroot(lambda x: ratio(x) - 1, mpmath.mpf("0.1"))
            vals.append((root, excess(root)))
    with mpmath.workdps(dps):
        if abs(vals[0][0] - vals[1][0]) > mpmath.mpf(10) ** (-dps + 3):  # pragma: no cover
            raise ArithmeticError("xi = L root not certified")
        return {"m": +vals[1][0], "excess": +vals[1][1]}


def observed_critical(ms=("0.1", "0.3"), dps: int = 30, density: Density | None = None) -> dict:
    """The numbers of the commented-out footnote of Sec. VI at m* = 0.1 and 0.3.

    For each m: (2 - P(m))/(8 pi^2/L^2) and Delta(m)/(4 pi^2/L) (both free of L),
    and the inverse question: the m at which Delta exceeds Delta_F by 0.4%.
    """
    b = derive(envelope_density() if density is None else density)
    from .printing import lambdify

    pr = lambdify(m, sp.simplify((2 - b.P) / (2 - b.P_F)), backend="mpmath")
    dr = lambdify(m, sp.simplify(b.Delta / b.Delta_F), backend="mpmath")
    out = {}
    with mpmath.workdps(dps):
        for mv in ms:
            x = mpmath.mpf(mv)
            out[mv] = {"P_ratio": pr(x), "Delta_ratio": dr(x)}
        out["m_at_0.4%"] = mpmath.findroot(lambda x: dr(x) - mpmath.mpf("1.004"), mpmath.mpf("0.3"))
    return out


# =========================================================================== matching, Sec. V B
@lru_cache(maxsize=None)
def slopes(order: int = 3, density: Density | None = None) -> dict:
    """One-sided slopes dP/dDelta at Delta_F: periodic branch (below) and fold branch (above).

    Periodic: P = 2 - 2 delta + c2 delta^2 + ... with delta = Delta/L for
    L = N pi (:func:`asymptotics.periodic.series_in_delta`), so
    L dP/dDelta = -2 + 2 c2 delta + 3 c3 delta^2 ..., at delta = Delta_F/L.
    Fold: (dP/dm)/(dDelta/dm) as m -> 0 (exact within the fold-branch formulas).
    Also P of the periodic branch at Delta = Delta_F, against P_F.
    """
    from . import periodic

    b = derive(envelope_density() if density is None else density)
    ser = periodic.series_in_delta(order)
    dl = periodic.delta_ratio
    Pp = ser["P"]
    slope_p = sp.expand(sp.diff(Pp, dl) / L)
    at = {dl: b.Delta_F / L}
    below = sp.expand(slope_p.subs(at))
    fold_ratio = sp.diff(b.P, m) / sp.diff(b.Delta, m)
    w = weak_series(4, density)
    # (dP/dm)/(dDelta/dm) from the series: both start at m^1.
    num = sp.expand(-sp.diff(w["P"], m) / L**2)
    den = sp.expand(sp.diff(w["Delta"], m) / L)
    above = sp.limit(num / den, m, 0)
    P_periodic_at_F = sp.expand(Pp.subs(at))
    return {
        "periodic_P_of_delta": Pp,
        "below": below,
        "below_leading": sp.expand(slope_p.subs(dl, 0)),
        "above": sp.simplify(above),
        "above_closed_form_ratio": fold_ratio,
        "P_periodic_at_Delta_F_minus_P_F": sp.expand(P_periodic_at_F - b.P_F),
    }
