r"""The multiple-scale expansion of G = E - P Delta, paper Sec. IV A (any order, any ansatz).

The engine takes the density g(h, h', h'') of a functional int g ds (by default
the model's G = E - P Delta, Eqs. (ener-h), (delta-h), (def-g)), an ansatz for h
in a fast phase theta = k_c s and the slow variable S = eps s, and returns the
functional order by order in eps, averaged over the fast period and reduced by
integration by parts in S.

Conventions (stated once)
-------------------------
* ``eps`` is the small parameter of Eq. (def-eps); the load is a polynomial in
  eps, by default P = P_W - eps^2 with P_W = 2, optionally with further
  corrections P = P_W - eps^2 + p_4 eps^4 + ...; the carrier wavenumber is
  k_c = k_0 + k_2 eps^2 + ... (k_0 = 1 by default).  Unknown corrections are
  plain SymPy symbols (:func:`load_series`, :func:`wavenumber_series`).
* Ansatz: h = sum_j eps^j sum_{n=0..N} [A_jn(S) cos(n theta) + B_jn(S) sin(n theta)].
  The resonant amplitude A_j1 is called ``H_j`` as in Eq. (multiplescale);
  the others ``A_jn`` (cos) and ``B_jn`` (sin), indices written one after
  the other.  :meth:`Ansatz.default` is Eq. (multiplescale) itself,
  h = cos(k_c s) sum_j eps^j H_j(S).
* Derivatives: d/ds = k_c d/dtheta + eps d/dS.
* Since h' = O(eps), the density is replaced by its Taylor polynomial in the
  jet (h, h', h'') about 0 (square roots and 1/(1 - h'^2) expand), of total
  degree ``order``; the load enters through its polynomial coefficients.
* Fast average: the product of cos/sin harmonics is expanded exactly into
  harmonics and the constant term is kept; this is the mean over one fast
  period 2 pi/k_c at frozen S.
* Normalisation: the result is returned as densities of ``int ds``,
      G = sum_n eps^n int g_n(S) ds,
  which is the paper's G = G_0 eps^2 + G_1 eps^4 + ... with G_0 = int g_2 ds
  and G_1 = int g_4 ds.  Since ds = dS/eps, the same series is
      G = sum_n eps^(n-1) int g_n(S) dS,  S in [-eps L/2, eps L/2]
  (:meth:`Expansion.functional` gives both forms).
* Integration by parts: the averaged density ``raw[n]`` is written as
  ``g[n] + d/dS boundary[n]`` with ``g[n]`` in a reduced form: a monomial
  whose highest S-derivative u^(d) is unique and linear is integrated by
  parts (H H'' -> -H'^2), moving first derivatives onto the higher-ranked
  amplitude (the ansatz order).  The boundary terms ``boundary[n]`` are kept
  exactly; what they contribute is
  boundary[n](eps L/2) - boundary[n](-eps L/2).  At the leading orders they
  are multiples of H H', which vanish under the hinged conditions
  H_j'(+-eps L/2) = 0 of Eq. (bcH) (:func:`boundary_under_hinged`).
* Fast-average remainder (what "average over the fast period" assumes): for
  L = N pi with N odd and k_c = 1, int cos(2 n theta) F(S) ds and
  int sin(2 n theta) F(S) ds over the sheet are series of end values of
  S-derivatives of F (odd ones for cos, even-order differences for sin),
  which vanish for the hinged, even envelopes of the paper to the orders
  kept, and for L-periodic test envelopes to all orders.  An ODD fast
  harmonic, however, integrates to an O(1) end contribution (half a period
  is left over).  The fast mean is therefore the right integral when every
  term of the density carries an even harmonic, which holds when h has odd
  harmonics only - the class selected by the symmetry h -> -h,
  theta -> theta + pi of the density, and the one the solutions live in
  (the even harmonics A_j0, A_j2, ... are unforced and vanish).  For
  k_c != 1 at the same L the ends are not at nodes of the carrier: the
  engine is then a formal expansion and says so.

Pipeline: ansatz -> jets of h (series in eps, harmonics in theta, coefficients
in a polynomial ring of amplitude jets) -> Taylor polynomial of g -> averaged
series -> integration by parts -> SymPy densities, Euler-Lagrange equations
(``sympy.calculus.euler.euler_equations``) and LaTeX.  Everything expensive
is cached (:func:`expand` is memoised on its arguments).

Paper-level derivations built on the engine: :func:`neutral_curve`
(P_W(k_c) from G_0), :func:`leading_order` (G_1, Eq. (amplitude), the wrinkle
H_1 = sqrt(2)), :func:`hinged_condition` (Eq. (bcH)), :func:`next_order`
(the eps^6 functional, the slaved harmonics, the wrinkle branch to next order
and the corrected wrinkle-to-fold threshold).

What comes out (P = 2 - eps^2, k_c = 1): g_0 = ... = g_3 = 0 and
g_4 = H_1'^2 + H_1^2/4 - H_1^4/16 (boundary term -H_1 H_1'/2), i.e.
G_1 = int (H_1'^2 - H_1^4/16 + H_1^2/4) ds without the prefactor 1/2 printed
in Eq. (energy4); its Euler-Lagrange equation is Eq. (amplitude).  At eps^6
the ansatz needs cos(3 theta), slaved as A_13 = eps^2 H^3/64, and, for a
non-uniform envelope, a sin(theta) part eps^2 beta driven by H'; with them
the wrinkle branch is P = 2 - 2 delta + (3/2) delta^2 (delta = Delta/L), as on
the exact periodic branch, and the threshold moves to
tau_F = 2^(3/2) pi (1 - 7 eps^2/32).

Notation (paper -> code): epsilon -> ``eps``; S -> ``S``; k_c -> ``k_c`` (or a
number); P_W -> ``P_W``; H_j -> ``Function('H_j')(S)``; G_0, G_1 ->
``Expansion.g[2]``, ``Expansion.g[4]`` (densities of int ds).

References
----------
Oshri, Brau, Diamant, Sec. IV A, Eqs. (multiplescale), (def-eps), (energy4),
(amplitude), (bcH); Sec. V A (G_W = L eps^4/4); the paper's Ref. [audo11]
(infinite sheet) for the method.
"""

from __future__ import annotations

import time
from collections import defaultdict
from dataclasses import dataclass, field
from functools import cache

import sympy as sp
from sympy.calculus.euler import euler_equations

from . import model

__all__ = [
    "P_W",
    "Ansatz",
    "Density",
    "density_coefficients",
    "envelope_density",
    "envelope_end_conditions",
    "Expansion",
    "LeadingOrder",
    "Mode",
    "NextOrder",
    "S",
    "boundary_under_hinged",
    "delta_density",
    "eps",
    "expand",
    "fold_density",
    "hinged_condition",
    "is_null_lagrangian",
    "k_c",
    "leading_order",
    "load_series",
    "neutral_curve",
    "next_order",
    "timings",
    "wavenumber_series",
]

eps = sp.Symbol("epsilon", positive=True)
S = sp.Symbol("S", real=True)
k_c = sp.Symbol("k_c", positive=True)
P_W = sp.Symbol("P_W", positive=True)

_QQ = sp.QQ
_HALF = _QQ(1, 2)


# --------------------------------------------------------------------------- ansatz
@dataclass(frozen=True)
class Mode:
    """One term eps^j f(S) cos(n theta) (kind 'cos') or sin(n theta) (kind 'sin')."""

    j: int
    n: int
    kind: str
    func: sp.Expr  # an applied undefined function f(S)

    def __post_init__(self):
        if self.kind not in ("cos", "sin"):
            raise ValueError("kind must be 'cos' or 'sin'")
        if self.kind == "sin" and self.n == 0:
            raise ValueError("sin(0 theta) = 0 is not a mode")
        if self.j < 1 or self.n < 0:
            raise ValueError("need j >= 1 and n >= 0")


def _amplitude(j: int, n: int, kind: str) -> sp.Expr:
    if kind == "cos" and n == 1:
        name = f"H_{j}"
    else:
        name = f"{'A' if kind == 'cos' else 'B'}_{j}{n}"
    return sp.Function(name, real=True)(S)


@dataclass(frozen=True)
class Ansatz:
    """h = sum over modes of eps^j f(S) cos/sin(n k_c s).

    Examples
    --------
    >>> from asymptotics.multiscale import Ansatz
    >>> Ansatz.default(2).h()
    (epsilon**2*H_2(epsilon*s) + epsilon*H_1(epsilon*s))*cos(k_c*s)
    """

    modes: tuple
    name: str = "custom"

    @classmethod
    def default(cls, J: int = 1) -> Ansatz:
        """Eq. (multiplescale): h = cos(k_c s) sum_{j=1..J} eps^j H_j(S)."""
        return cls(tuple(Mode(j, 1, "cos", _amplitude(j, 1, "cos")) for j in range(1, J + 1)), f"default(J={J})")

    @classmethod
    def general(cls, J: int = 1, N: int = 3, sine: bool = True) -> Ansatz:
        """All harmonics n = 0..N (cos, and sin when ``sine``) at each order j = 1..J."""
        modes = []
        for j in range(1, J + 1):
            for n in range(N + 1):
                modes.append(Mode(j, n, "cos", _amplitude(j, n, "cos")))
                if sine and n > 0:
                    modes.append(Mode(j, n, "sin", _amplitude(j, n, "sin")))
        return cls(tuple(modes), f"general(J={J}, N={N}, sine={sine})")

    @property
    def functions(self) -> list:
        return [m.func for m in self.modes]

    def h(self, s=model.s, wavenumber=k_c):
        """The ansatz as a SymPy expression of the arclength (S -> eps s)."""
        terms = defaultdict(lambda: sp.S.Zero)
        for m in self.modes:
            trig = sp.cos if m.kind == "cos" else sp.sin
            terms[trig(m.n * wavenumber * s)] += eps**m.j * m.func.subs(S, eps * s)
        return sp.Add(*[c * t for t, c in terms.items()])

    def mode_of(self, func) -> Mode:
        for m in self.modes:
            if m.func == func:
                return m
        raise KeyError(func)


def load_series(P0=2, corrections=()) -> sp.Expr:
    """P = P0 - eps^2 + c_1 eps^4 + c_2 eps^6 + ... for ``corrections = (c_1, c_2, ...)``.

    The eps^2 term is Eq. (def-eps) (eps^2 = P_W - P); ``P0`` may be a symbol
    (``P_W``) for the onset analysis.
    """
    return sp.sympify(P0) - eps**2 + sum(c * eps ** (2 * i + 4) for i, c in enumerate(corrections))


def wavenumber_series(k0=1, corrections=()) -> sp.Expr:
    """k_c = k0 + c_1 eps^2 + c_2 eps^4 + ... for ``corrections = (c_1, c_2, ...)``.

    ``k0`` may be the symbol ``k_c`` (onset analysis, :func:`neutral_curve`).
    """
    return sp.sympify(k0) + sum(c * eps ** (2 * i + 2) for i, c in enumerate(corrections))


def fold_density(sheet: model.SheetModel | None = None) -> sp.Expr:
    """The density of G = E - P Delta of a model (default the paper's), Eqs. (ener-h), (delta-h).

    The model's energy density e(phi, phi', h) is written in h with
    phi = asin(h') and phi' = h''/sqrt(1 - h'^2) (the branch |phi| < pi/2).
    """
    sheet = model.FLUID_HINGED if sheet is None else sheet
    if sheet == model.FLUID_HINGED:
        # the Sec. II chain (Eqs. (ener-h), (delta-h)), whose simplified form the audit quotes
        m = model.derive(sheet)
        return m.energy_h - model.P * m.delta_h
    return _density_in_h(sheet) - model.P * delta_density()


def _density_in_h(sheet):
    e = sheet.bound_energy
    hs, s = model.h, model.s
    sym = model.ENERGY_SYMBOLS
    dh, ddh = hs.diff(s), hs.diff(s, 2)
    return sp.simplify(e.xreplace({sym["dphi"]: ddh / sp.sqrt(1 - dh**2), sym["phi"]: sp.asin(dh), sym["h"]: hs}))


def delta_density() -> sp.Expr:
    """The density of Delta, Eq. (delta-h), from the model."""
    return model.derive().delta_h


# --------------------------------------------------------------------------- series arithmetic
# A "fast series" is a dict {(p, n, t): c}: c * eps^p * (cos(n theta) if t == 0
# else sin(n theta)), with c in a polynomial ring over QQ whose generators are
# the jets f^(d)(S) of the amplitudes and the free parameters.  Products of
# harmonics are expanded exactly, so the fast mean is the (p, 0, 0) part.


class _Jets:
    """The polynomial ring of amplitude jets and parameters, with d/dS as a derivation."""

    def __init__(self, funcs, max_order, params):
        self.funcs = list(funcs)
        self.max_order = max_order
        self.params = list(params)
        self.jet_syms = {}
        names = []
        for i, f in enumerate(self.funcs):
            for d in range(max_order + 1):
                sym = sp.Symbol(f"_j{i}_{d}")
                self.jet_syms[(i, d)] = sym
                names.append(sym)
        self.syms = names + self.params
        self.R, *gens = sp.ring(self.syms, _QQ)
        self.gens = gens
        self.index = {(i, d): k for k, ((i, d), _) in enumerate(self.jet_syms.items())}
        self.jet_of_index = {k: key for key, k in self.index.items()}
        self.njets = len(self.jet_syms)

    def jet(self, i, d=0):
        return self.gens[self.index[(i, d)]]

    def dS(self, p):
        """Total S-derivative of a ring element (parameters are constants)."""
        acc = defaultdict(lambda: _QQ(0))
        for monom, c in p.items():
            for g in range(self.njets):
                e = monom[g]
                if e == 0:
                    continue
                i, d = self.jet_of_index[g]
                if d >= self.max_order:
                    raise ValueError("jet order exceeded; raise max_order")
                g2 = self.index[(i, d + 1)]
                m2 = list(monom)
                m2[g] -= 1
                m2[g2] += 1
                acc[tuple(m2)] += c * e
        return self.R.from_dict({m: c for m, c in acc.items() if c != 0})

    def to_expr(self, p):
        reps = {}
        for (i, d), sym in self.jet_syms.items():
            f = self.funcs[i]
            reps[sym] = f if d == 0 else sp.Derivative(f, (S, d))
        return p.as_expr().xreplace(reps)


def _fs_add(a, b, sign=1):
    out = dict(a)
    for k, c in b.items():
        v = out.get(k)
        v = c * sign if v is None else v + c * sign
        if v:
            out[k] = v
        else:
            out.pop(k, None)
    return out


def _fs_mul(a, b, pmax, R):
    acc = defaultdict(lambda: R.zero)
    for (p1, n1, t1), c1 in a.items():
        for (p2, n2, t2), c2 in b.items():
            p = p1 + p2
            if p > pmax:
                continue
            c = c1 * c2
            nd, ns = abs(n1 - n2), n1 + n2
            if t1 == 0 and t2 == 0:
                acc[(p, nd, 0)] += c
                acc[(p, ns, 0)] += c
            elif t1 == 1 and t2 == 1:
                acc[(p, nd, 0)] += c
                acc[(p, ns, 0)] -= c
            else:
                # sin a cos b = [sin(a+b) + sin(a-b)]/2; cos a sin b = [sin(a+b) - sin(a-b)]/2
                acc[(p, ns, 1)] += c
                diff = n1 - n2 if t1 == 1 else n2 - n1  # argument of the +sin(.) term
                if diff > 0:
                    acc[(p, diff, 1)] += c
                elif diff < 0:
                    acc[(p, -diff, 1)] -= c
    return {k: v.mul_ground(_HALF) for k, v in acc.items() if v}


def _fs_mean_mul(a, b, pmax, R):
    """Fast mean of a*b: {p: c}."""
    idx = defaultdict(list)
    for (p, n, t), c in b.items():
        idx[(n, t)].append((p, c))
    acc = defaultdict(lambda: R.zero)
    for (p1, n1, t1), c1 in a.items():
        for p2, c2 in idx.get((n1, t1), ()):
            p = p1 + p2
            if p > pmax:
                continue
            acc[p] += c1 * c2 if n1 == 0 else (c1 * c2).mul_ground(_HALF)
    return {p: v for p, v in acc.items() if v}


def _fs_mean(a):
    return {p: c for (p, n, t), c in a.items() if n == 0 and t == 0}


def _fs_dtheta(a):
    out = {}
    for (p, n, t), c in a.items():
        if n == 0:
            continue
        if t == 0:
            out[(p, n, 1)] = c.mul_ground(_QQ(-n))
        else:
            out[(p, n, 0)] = c.mul_ground(_QQ(n))
    return out


def _fs_dds(a, kc, jets, pmax):
    """d/ds = k_c d/dtheta + eps d/dS, truncated at eps^pmax."""
    out = _fs_mul(_fs_dtheta(a), kc, pmax, jets.R) if kc else {}
    slow = {}
    for (p, n, t), c in a.items():
        if p + 1 <= pmax:
            dc = jets.dS(c)
            if dc:
                slow[(p + 1, n, t)] = dc
    return _fs_add(out, slow)


def _series_of(expr, jets, pmax):
    """A polynomial in eps (no fast dependence) as a fast series."""
    poly = sp.Poly(sp.expand(expr), eps)
    out = {}
    for (p,), c in poly.terms():
        if p <= pmax and c != 0:
            out[(p, 0, 0)] = jets.R.from_expr(c) if c.free_symbols else jets.R(_QQ.from_sympy(sp.sympify(c)))
    return out


def _mean_mul_series(a, b, pmax, R):
    """Product of two harmonic-free series {p: c}."""
    acc = defaultdict(lambda: R.zero)
    for p1, c1 in a.items():
        for p2, c2 in b.items():
            if p1 + p2 <= pmax:
                acc[p1 + p2] += c1 * c2
    return {p: v for p, v in acc.items() if v}


# --------------------------------------------------------------------------- Taylor of the density
def _frozen_jet(density):
    """Replace h(s) and its s-derivatives by symbols y_0, y_1, ...; return (expr, ys)."""
    h, s = model.h, model.s
    derivs = [d for d in density.atoms(sp.Derivative) if d.expr == h]
    r = max([d.derivative_count for d in derivs], default=0)
    ys = sp.symbols(f"y_0:{r + 1}", real=True)
    out = density
    # highest derivative first: substituting h first would also hit h inside h'
    for d in range(r, 0, -1):
        out = out.subs(h.diff(s, d), ys[d])
    out = out.subs(h, ys[0])
    if out.has(h) or out.has(s):
        raise ValueError("density must depend on s only through h and its derivatives")
    return out, ys


@cache
def _taylor(density, order):
    """Taylor polynomial of the density in the jet (total degree <= order), as a Poly in (y, P)."""
    g, ys = _frozen_jet(density)
    t = sp.Symbol("t_taylor")
    ser = sp.series(g.subs({y: t * y for y in ys}, simultaneous=True), t, 0, order + 1).removeO()
    poly = sp.Poly(sp.expand(ser.subs(t, 1)), *ys)
    return poly, ys


# --------------------------------------------------------------------------- integration by parts
def _ibp_reduce(p, jets):
    """Write p = reduced + d/dS(boundary); return (reduced, boundary) as ring elements.

    A monomial c N u_(d-1)^k u_d (u_d the unique factor of highest order d,
    exponent 1, N free of u_(d-1), u_d) is replaced by -c D(N) u_(d-1)^(k+1)/(k+1),
    with c N u_(d-1)^(k+1)/(k+1) added to the boundary term, provided every
    other amplitude appearing in N at order d-1 ranks above u (ansatz order).
    Each step lowers the highest order or ends on a monomial whose top factor
    ranks above every lower-order companion, so the loop terminates.
    """
    R = jets.R
    njets = jets.njets
    pending = defaultdict(lambda: _QQ(0))
    for m, c in p.items():
        pending[m] += c
    reduced = defaultdict(lambda: _QQ(0))
    boundary = defaultdict(lambda: _QQ(0))

    def analyse(monom):
        orders = [(jets.jet_of_index[g], monom[g]) for g in range(njets) if monom[g]]
        if not orders:
            return None
        dmax = max(d for (i, d), e in orders)
        if dmax == 0:
            return None
        top = [(i, e) for (i, d), e in orders if d == dmax]
        if len(top) != 1 or top[0][1] != 1:
            return None
        u = top[0][0]
        for (i, d), e in orders:
            if d == dmax - 1 and i != u and i < u:
                return None
        return u, dmax

    while pending:
        monom, c = pending.popitem()
        if c == 0:
            continue
        res = analyse(monom)
        if res is None:
            reduced[monom] += c
            continue
        u, d = res
        gu, gl = jets.index[(u, d)], jets.index[(u, d - 1)]
        k = monom[gl]
        m_N = list(monom)
        m_N[gu] = 0
        m_N[gl] = 0
        N = R.from_dict({tuple(m_N): _QQ(1)})
        lower_pow = R.from_dict({tuple((k + 1) if g == gl else 0 for g in range(len(monom))): _QQ(1)})
        coef = c / (k + 1)
        for m, v in (N * lower_pow).items():
            boundary[m] += coef * v
        for m, v in (jets.dS(N) * lower_pow).items():
            pending[m] -= coef * v
    red = R.from_dict({m: v for m, v in reduced.items() if v != 0})
    bnd = R.from_dict({m: v for m, v in boundary.items() if v != 0})
    return red, bnd


# --------------------------------------------------------------------------- the expansion
@dataclass(frozen=True)
class Expansion:
    """The functional order by order: G = sum_n eps^n int g[n] ds.

    Attributes
    ----------
    order : int
        Highest power of eps kept.
    ansatz : Ansatz
    load, wavenumber : sympy.Expr
        P and k_c as polynomials in ``eps``.
    raw : dict
        n -> fast-averaged density before integration by parts.
    g : dict
        n -> reduced density (raw[n] = g[n] + d/dS boundary[n]).
    boundary : dict
        n -> boundary term F_n(S); it contributes F_n(eps L/2) - F_n(-eps L/2)
        to int raw[n] dS.
    seconds : float
        Wall time of the expansion (not of cache hits).
    """

    order: int
    ansatz: Ansatz
    load: sp.Expr
    wavenumber: sp.Expr
    raw: dict
    g: dict
    boundary: dict
    seconds: float = field(default=0.0, compare=False)

    @property
    def functions(self):
        return self.ansatz.functions

    def functional(self, measure: str = "ds", upto: int | None = None) -> sp.Expr:
        """Sum over orders: sum eps^n g_n (``ds``) or sum eps^(n-1) g_n (``dS``) - the integrand."""
        upto = self.order if upto is None else upto
        shift = 0 if measure == "ds" else -1
        return sp.Add(*[eps ** (n + shift) * self.g[n] for n in sorted(self.g) if n <= upto])

    def euler_lagrange(self, n: int, funcs=None):
        """Euler-Lagrange equations of int g[n] dS with respect to the amplitudes."""
        funcs = list(self.functions if funcs is None else funcs)
        dens = self.g.get(n, sp.S.Zero)
        present = [f for f in funcs if dens.has(f)]
        if not present:
            return []
        return euler_equations(dens, present, S)

    def quadratic_coefficient(self, func) -> sp.Expr:
        """Coefficient of f^2 (no derivatives, other amplitudes 0) at its own order eps^(2 j).

        A zero coefficient means f is resonant (neutral): its equations are
        solvability conditions (ODEs or conditions on the parameters); a
        nonzero one means f is slaved algebraically at leading order.
        """
        j = self.ansatz.mode_of(func).j
        others = {g: 0 for g in self.functions if g != func}
        dens = sp.expand(self.g.get(2 * j, sp.S.Zero).subs(others).doit())
        return sp.expand(dens.subs({func.diff(S, d): 0 for d in (2, 1)}).coeff(func, 2))

    def resonant(self) -> list:
        """Amplitudes with a vanishing :meth:`quadratic_coefficient`."""
        return [f for f in self.functions if 2 * self.ansatz.mode_of(f).j <= self.order
                and self.quadratic_coefficient(f) == 0]

    def solvability(self, n: int) -> dict:
        """{f: Euler-Lagrange expression of g_n} for the resonant amplitudes f (nonzero ones only).

        For Eq. (multiplescale) this is Eq. (amplitude) at n = 4 (for H_1), the
        linearised amplitude equation for H_2 at n = 5 (variation in H_1) and
        the equation for H_3 at n = 6 - without the harmonics that
        :func:`next_order` shows are needed there.
        """
        out = {}
        for f in self.resonant():
            if self.g.get(n, sp.S.Zero).has(f):
                e = euler_equations(self.g[n], [f], S)[0]
                expr = sp.expand(e.lhs - e.rhs)
                if expr != 0:
                    out[f] = expr
        return out

    def latex(self, n: int) -> str:
        """The order-eps^n term ``eps^n int (g_n) ds`` in LaTeX (``sympy.latex`` of g_n).

        The paper counts G = G_0 eps^2 + G_1 eps^4 + ..., so its G_k is n = 2k + 2.
        """
        body = sp.latex(self.g.get(n, sp.S.Zero))
        return rf"\epsilon^{{{n}}}\int \left({body}\right) ds"

    def latex_all(self) -> dict:
        """{n: LaTeX} for every order with a nonzero density, plus the boundary terms."""
        out = {n: self.latex(n) for n in sorted(self.g) if self.g[n] != 0}
        out.update({f"boundary_{n}": sp.latex(self.boundary[n]) for n in sorted(self.boundary) if self.boundary[n] != 0})
        return out

    def subs(self, mapping: dict, upto: int | None = None) -> dict:
        """Densities g[n] with amplitudes replaced (``doit`` applied to derivatives)."""
        upto = self.order if upto is None else upto
        return {n: sp.expand(self.g[n].subs(mapping).doit()) for n in self.g if n <= upto}


def expand(density=None, ansatz: Ansatz | None = None, order: int = 4, load=None, wavenumber=None) -> Expansion:
    """Expand ``int density ds`` for the ``ansatz`` through eps^order (memoised).

    Examples
    --------
    >>> from asymptotics.multiscale import expand, S
    >>> import sympy as sp
    >>> ex = expand(order=4)
    >>> H = sp.Function('H_1', real=True)(S)
    >>> sp.expand(ex.g[4] - (H.diff(S)**2 + H**2/4 - H**4/16))
    0

    Parameters
    ----------
    density : sympy.Expr, optional
        Function of ``model.h`` and its s-derivatives (and ``model.P``);
        default :func:`fold_density`.
    ansatz : Ansatz, optional
        Default :meth:`Ansatz.default` with J = 1.
    order : int
        Highest power of eps.
    load, wavenumber : sympy.Expr, optional
        P and k_c as polynomials in ``eps``; default P = 2 - eps^2, k_c = 1.

    References
    ----------
    Paper Sec. IV A; the normalisation is G = sum_n eps^n int g_n ds.
    """
    density = fold_density() if density is None else sp.sympify(density)
    ansatz = Ansatz.default(1) if ansatz is None else ansatz
    load = sp.sympify(load_series() if load is None else load)
    wavenumber = sp.sympify(wavenumber_series() if wavenumber is None else wavenumber)
    return _expand(density, ansatz, int(order), load, wavenumber)


@cache
def _expand(density, ansatz, order, load, wavenumber):
    t0 = time.perf_counter()
    poly, ys = _taylor(density, order)
    r = len(ys) - 1
    params = sorted(
        (set().union(*[sp.sympify(c).free_symbols for c in poly.coeffs()], load.free_symbols, wavenumber.free_symbols)
         - {eps, model.P}),
        key=str,
    )
    jets = _Jets(ansatz.functions, max(r, 1), params)
    kc = _series_of(wavenumber, jets, order)
    Pser = _series_of(load, jets, order)
    jmin = min(m.j for m in ansatz.modes)

    hser = {}
    for i, m in enumerate(ansatz.modes):
        if m.j <= order:
            key = (m.j, m.n, 0 if m.kind == "cos" else 1)
            hser = _fs_add(hser, {key: jets.jet(i, 0)})
    ders = [hser]
    for _ in range(r):
        ders.append(_fs_dds(ders[-1], kc, jets, order))

    power_cache = {}

    def power(i, a, pmax):
        key = (i, a, pmax)
        if key not in power_cache:
            if a == 0:
                power_cache[key] = {(0, 0, 0): jets.R.one}
            elif a == 1:
                power_cache[key] = {k: v for k, v in ders[i].items() if k[0] <= pmax}
            else:
                power_cache[key] = _fs_mul(power(i, a - 1, pmax - jmin), ders[i], pmax, jets.R)
        return power_cache[key]

    P_powers = {0: {0: jets.R.one}}

    def P_power(b):
        if b not in P_powers:
            P_powers[b] = _mean_mul_series(P_power(b - 1), _fs_mean(Pser), order, jets.R)
        return P_powers[b]

    total = defaultdict(lambda: jets.R.zero)
    for monom, coeff in poly.terms():
        deg = sum(monom)
        if deg * jmin > order:
            continue
        coeff = sp.expand(coeff)
        # split the coefficient into powers of P (the load series) and the rest
        cpoly = sp.Poly(coeff, model.P) if coeff.has(model.P) else None
        cterms = cpoly.terms() if cpoly is not None else [((0,), coeff)]
        # the jet product, factor by factor, the last one through the mean
        nz = [(i, a) for i, a in enumerate(monom) if a]
        if not nz:
            mean = {0: jets.R.one}
        else:
            acc = {(0, 0, 0): jets.R.one}
            used = 0
            for idx, (i, a) in enumerate(nz):
                rest = sum(aa for _, aa in nz[idx + 1:]) * jmin
                if idx == len(nz) - 1:
                    mean = _fs_mean_mul(acc, power(i, a, order - used), order, jets.R)
                else:
                    acc = _fs_mul(acc, power(i, a, order - used - rest), order - rest, jets.R)
                    used += a * jmin
        for (b,), c in cterms:
            cring = jets.R.from_expr(c) if sp.sympify(c).free_symbols else jets.R(_QQ.from_sympy(sp.sympify(c)))
            for p, v in _mean_mul_series(mean, P_power(b), order, jets.R).items():
                total[p] += v * cring

    raw, red, bnd = {}, {}, {}
    for n in range(order + 1):
        p = total.get(n, jets.R.zero)
        rp, bp = _ibp_reduce(p, jets)
        if jets.dS(bp) + rp != p:
            raise AssertionError("integration by parts is not an identity")
        raw[n] = sp.expand(jets.to_expr(p))
        red[n] = sp.expand(jets.to_expr(rp))
        bnd[n] = sp.expand(jets.to_expr(bp))
    return Expansion(order, ansatz, load, wavenumber, raw, red, bnd, time.perf_counter() - t0)


def is_null_lagrangian(density, funcs) -> bool:
    """True when every Euler-Lagrange expression of ``density`` vanishes identically.

    On an interval this is the statement that ``density`` is a total
    S-derivative, i.e. two densities with a null difference define the same
    functional up to boundary terms.
    """
    funcs = [f for f in funcs if sp.sympify(density).has(f)]
    if not funcs:
        return sp.simplify(density) == 0 or not sp.sympify(density).has(S)
    return all(sp.expand(e.lhs - e.rhs) == 0 for e in euler_equations(density, funcs, S))


def boundary_under_hinged(expansion: Expansion, n: int, funcs=None) -> sp.Expr:
    """The boundary term F_n with every first derivative H_j' set to 0 (Eq. (bcH)).

    Only the first derivatives of the resonant amplitudes are constrained by
    the hinged ends (:func:`hinged_condition`); what survives here is what
    the hinged conditions alone do not remove.
    """
    funcs = [m.func for m in expansion.ansatz.modes if m.kind == "cos" and m.n == 1] if funcs is None else funcs
    F = expansion.boundary.get(n, sp.S.Zero)
    return sp.expand(F.subs({f.diff(S): 0 for f in funcs}))


# --------------------------------------------------------------------------- leading order (paper Sec. IV A)
def neutral_curve(N: int = 3, sheet: model.SheetModel | None = None) -> dict:
    """P_W(k_c) from G_0 = 0, its minimum, and the eps^3 term that selects k_c.

    With P = P_W - eps^2 and a symbolic carrier k_c, G_0 = int g_2 ds is the
    quadratic form sum_n c_n (A_1n^2 + B_1n^2).  H_1 is unconstrained iff its
    coefficient c_1 vanishes, which defines the neutral curve P_W(k_c); the
    flat sheet first becomes unstable at its minimum.  At that minimum every
    other c_n is positive, so G_0 >= 0 with equality iff A_1n = B_1n = 0,
    n != 1.  The eps^3 term couples H_1 and B_11 through H_1 B_11' - H_1' B_11
    with a coefficient proportional to dP_W/dk_c: it vanishes at the same k_c.

    A model whose neutral curve has no minimum at a finite k_c > 0 (the
    elastica without foundation: P_W = k^2) has no wrinkle: ``ValueError``.
    """
    ans = Ansatz.general(1, N, sine=True)
    ex = expand(fold_density(sheet), ans, 3, load_series(P_W), k_c)
    g2 = ex.g[2]
    H1 = _amplitude(1, 1, "cos")
    c1 = sp.expand(g2).coeff(H1, 2)
    name = (sheet or model.FLUID_HINGED).name
    sols = sp.solve(sp.Eq(c1, 0), P_W)
    if len(sols) != 1:
        raise ValueError(f"model {name!r}: the neutral curve is not one load P_W(k_c): {sols}")
    PW_of_k = sols[0]
    crit = [r for r in sp.solve(sp.diff(PW_of_k, k_c), k_c)
            if r.is_positive and sp.diff(PW_of_k, k_c, 2).subs(k_c, r).is_positive]
    if len(crit) != 1:
        raise ValueError(f"model {name!r} has no wrinkle: its neutral curve P_W(k_c) = {sp.simplify(PW_of_k)} "
                         f"has {'no' if not crit else 'more than one'} minimum at a finite k_c > 0")
    k_star = crit[0]
    PW_star = sp.simplify(PW_of_k.subs(k_c, k_star))
    coeffs = {}
    for m in ans.modes:
        if m.j == 1:
            coeffs[(m.n, m.kind)] = sp.factor(sp.expand(g2).coeff(m.func, 2).subs({P_W: PW_star, k_c: k_star}))
    g3_on_curve = sp.factor(sp.expand(ex.g[3].subs(P_W, PW_of_k)))
    return {
        "expansion": ex,
        "c1": sp.factor(c1),
        "P_W_of_k": sp.simplify(PW_of_k),
        "k_c": k_star,
        "P_W": PW_star,
        "coefficients_at_minimum": coeffs,
        "g3_on_neutral_curve": g3_on_curve,
        "g2_at_minimum": sp.expand(g2.subs({P_W: PW_star, k_c: k_star})),
    }


@dataclass(frozen=True)
class LeadingOrder:
    """The paper's leading order, rederived (densities of int ds)."""

    expansion: Expansion
    G0: sp.Expr  # g_2: 0 identically at P_W = 2, k_c = 1
    odd: dict  # g_1, g_3 (vanish)
    G1: sp.Expr  # g_4, Eq. (energy4) as derived
    amplitude_equation: sp.Expr  # normalised so that the coefficient of H_1'' is 1
    euler_lagrange: sp.Expr  # the raw Euler-Lagrange expression of g_4
    constant_solutions: tuple
    wrinkle_energy_per_length: sp.Expr  # g_4 at H_1 = sqrt(2): G_W = this * L eps^4
    boundary: sp.Expr  # boundary term of g_4 (a multiple of H_1 H_1')
    wrinkle_amplitude: sp.Expr = None  # the positive constant solution (sqrt(2) for the paper's sheet)
    P_W: sp.Expr = None  # the threshold load of the neutral curve
    k_c: sp.Expr = None  # the carrier wavenumber
    sheet: object = None  # the model


@dataclass(frozen=True)
class Density:
    """The order-eps^4 envelope density g = a H'^2 + b H^2 - c H^4 (a density of ``int ds``).

    ``beta = b/a`` and ``gamma = 2 c/a`` are the coefficients of the
    amplitude equation H'' = beta H - gamma H^3.  The one density type of
    the toolkit: :mod:`asymptotics.fold` and :mod:`asymptotics.landau` take
    it; :func:`envelope_density` derives it for a model.

    Examples
    --------
    >>> from asymptotics.multiscale import Density
    >>> import sympy as sp
    >>> d = Density(sp.Rational(1, 2), sp.Rational(1, 8), sp.Rational(1, 32), "printed")
    >>> d.beta, d.gamma
    (1/4, 1/8)
    """

    a: sp.Expr
    b: sp.Expr
    c: sp.Expr
    source: str = field(default="", compare=False)

    def __post_init__(self):
        for name in ("a", "b", "c"):
            object.__setattr__(self, name, sp.sympify(getattr(self, name)))

    def expr(self, H=None):
        """a H'^2 + b H^2 - c H^4 for the applied function ``H`` (default H(S))."""
        H = sp.Function("H", real=True)(S) if H is None else H
        return self.a * sp.diff(H, S) ** 2 + self.b * H**2 - self.c * H**4

    def __iter__(self):
        return iter((self.a, self.b, self.c))

    def as_tuple(self):
        return (self.a, self.b, self.c)

    @property
    def beta(self):
        return sp.nsimplify(self.b / self.a)

    @property
    def gamma(self):
        return sp.nsimplify(2 * self.c / self.a)

    def scaled(self, factor, source=None):
        """The same density times ``factor`` (an overall prefactor)."""
        f = sp.nsimplify(factor)
        return Density(self.a * f, self.b * f, self.c * f, source or f"{self.source} x {f}")


def density_coefficients(g, H) -> tuple:
    """(a, b, c) of a density a H'^2 + b H^2 - c H^4 in the applied function H(S); ValueError otherwise."""
    X, Y = sp.symbols("X Y")
    frozen = sp.expand(g.subs(sp.diff(H, S), X).subs(H, Y))
    if frozen.has(sp.Derivative) or frozen.free_symbols - {X, Y}:
        raise ValueError(f"the envelope density is not a polynomial in H and H' alone: {g}")
    poly = sp.Poly(frozen, X, Y)
    extra = [mon for mon in poly.monoms() if mon not in {(2, 0), (0, 2), (0, 4)}]
    if extra:
        raise ValueError(f"the envelope density has terms beyond a H'^2 + b H^2 - c H^4: {g}")
    return poly.coeff_monomial(X**2), poly.coeff_monomial(Y**2), -poly.coeff_monomial(Y**4)


def envelope_density(sheet: model.SheetModel | None = None) -> Density:
    """The engine's order-eps^4 density of a model, as a :class:`Density` (errors are raised, never replaced).

    Examples
    --------
    >>> from asymptotics.multiscale import envelope_density
    >>> envelope_density().as_tuple()
    (1, 1/4, 1/16)
    """
    lo = leading_order(sheet)
    H = _amplitude(1, 1, "cos")
    a, b, c = density_coefficients(lo.G1, H)
    arg = "" if lo.sheet == model.FLUID_HINGED else lo.sheet.name
    return Density(a, b, c, f"asymptotics.multiscale.leading_order({arg}).G1")


def leading_order(sheet: model.SheetModel | None = None) -> LeadingOrder:
    """G_0, G_1, the amplitude equation and the uniform wrinkle of a model (cached per model).

    The load and the carrier come from the model's neutral curve,
    P = P_W - eps^2 and k_c (:func:`neutral_curve`): P_W = 2, k_c = 1 for the
    paper's sheet.

    Examples
    --------
    >>> from asymptotics.multiscale import leading_order
    >>> leading_order().wrinkle_energy_per_length
    1/4
    """
    return _leading_order(model.FLUID_HINGED if sheet is None else sheet)


@cache
def _leading_order(sheet) -> LeadingOrder:
    nc = neutral_curve(3, sheet)
    ex = expand(fold_density(sheet), Ansatz.default(1), 4, load_series(nc["P_W"]), wavenumber_series(nc["k_c"]))
    H = _amplitude(1, 1, "cos")
    el = ex.euler_lagrange(4, [H])[0]
    expr = sp.expand(el.lhs - el.rhs)
    lead = expr.coeff(H.diff(S, 2))
    amp = sp.expand(expr / lead)
    x = sp.Symbol("x", real=True)
    sols = tuple(sorted(sp.solve(amp.subs(H, x).doit(), x), key=lambda v: float(v)))
    positive = [v for v in sols if v.is_positive]
    if len(positive) != 1:
        raise ValueError(f"model {sheet.name!r}: the amplitude equation has {len(positive)} positive uniform "
                         f"solutions {positive}, not one wrinkle (a subcritical or absent wrinkle)")
    return LeadingOrder(
        expansion=ex,
        G0=ex.g[2],
        odd={1: ex.g[1], 3: ex.g[3]},
        G1=ex.g[4],
        amplitude_equation=amp,
        euler_lagrange=expr,
        constant_solutions=sols,
        wrinkle_energy_per_length=sp.nsimplify(ex.g[4].subs(H, positive[0]).doit()),
        boundary=ex.boundary[4],
        wrinkle_amplitude=positive[0],
        P_W=nc["P_W"],
        k_c=nc["k_c"],
        sheet=sheet,
    )


def hinged_condition(J: int = 3) -> dict:
    """h and h'' at s = +-L/2, L = N pi with N = 2 M + 1 odd, for h = cos(s) sum_j eps^j H_j(eps s).

    Returns the end values and the condition on the envelopes: h vanishes for
    any H_j (cos(N pi/2) = 0) and h''(+-L/2) = -+ 2 (-1)^M eps sum_j eps^j H_j'(+-eps L/2),
    so h'' = 0 at both ends iff sum_j eps^j H_j'(+-eps L/2) = 0 - at each
    order H_j'(+-eps L/2) = 0, Eq. (bcH).
    """
    s = model.s
    M = sp.Symbol("M", integer=True, nonnegative=True)
    ans = Ansatz.default(J)
    h = ans.h(s, 1)
    out = {}
    for sign in (1, -1):
        end = sign * (2 * M + 1) * sp.pi / 2
        hv = sp.simplify(h.subs(s, end))
        hpp = sp.simplify(h.diff(s, 2).doit().subs(s, end))
        out[sign] = {"h": hv, "h''": hpp}
    return {"ends": out, "M": M, "ansatz": ans}


def envelope_end_conditions(sheet: model.SheetModel | None = None, J: int = 2) -> dict:
    """The envelope's end conditions, derived from the model's own end conditions.

    Each end condition of the model (:func:`asymptotics.model.end_conditions`,
    in phi, phi' and h) is written in h (phi = asin h', phi' = h''/sqrt(1 - h'^2)),
    the ansatz h = cos(s) sum_j eps^j H_j(eps s) is put in at s = +-L/2 with
    L = N pi, N = 2 M + 1 odd, and the result is expanded in eps: the
    lowest non-vanishing order is the envelope's condition there.  For hinged
    ends h vanishes identically and phi' = 0 gives H_1'(+-eps L/2) = 0, Eq. (bcH);
    for clamped ends phi = 0 gives H_1(+-eps L/2) = 0.

    Returns
    -------
    dict
        ``{"left": [...], "right": [...]}``: per end, for each model condition,
        ``{"condition": model expression, "order": eps power, "envelope": expression in
        H_1(S_end), H_1'(S_end)}`` (``envelope`` None where the condition holds to every
        order kept); ``"kind"``: ``"neumann"`` (H_1' = 0 at both ends), ``"dirichlet"``
        (H_1 = 0 at both ends) or ``"mixed"``; ``"S_end"`` the symbols.

    Examples
    --------
    >>> from asymptotics.multiscale import envelope_end_conditions
    >>> envelope_end_conditions()["kind"]
    'neumann'
    """
    sheet = model.FLUID_HINGED if sheet is None else sheet
    lo = leading_order(sheet)
    if lo.k_c != 1:
        raise ValueError(f"model {sheet.name!r}: the envelope's end conditions are derived for a carrier k_c = 1 "
                         f"(ends at the nodes of cos(s) for L = N pi), got k_c = {lo.k_c}")
    M = sp.Symbol("M", integer=True, nonnegative=True)
    sym = model.END_SYMBOLS
    # the jet of h at an end, with the envelopes' values frozen there: a[j][d] = H_j^(d)(S_end)
    # (an O(1) value, not to be expanded in eps); d/ds H_j(eps s) = eps H_j'.
    a = {j: sp.symbols(f"H{j}_0:3", real=True) for j in range(1, J + 1)}
    X0, X1 = a[1][0], a[1][1]
    out = {"S_end": {}, "kind": None}
    kinds = []
    for side, sign in (("left", -1), ("right", 1)):
        end = sign * (2 * M + 1) * sp.pi / 2
        c, sn = sp.cos(end), sp.sin(end)  # 0 and sign (-1)^M
        h = c * sum(eps**j * a[j][0] for j in a)
        hp = -sn * sum(eps**j * a[j][0] for j in a) + c * sum(eps ** (j + 1) * a[j][1] for j in a)
        hpp = (-c * sum(eps**j * a[j][0] for j in a) - 2 * sn * sum(eps ** (j + 1) * a[j][1] for j in a)
               + c * sum(eps ** (j + 2) * a[j][2] for j in a))
        out["S_end"][side] = eps * end
        rows = []
        for cond in model.end_conditions(sheet, side):
            if cond.has(sym["Q"]):
                raise ValueError(f"model {sheet.name!r}, {side} end: the condition {cond} involves Q, which the "
                                 "multiple-scale ansatz for h does not carry (free ends are not derived)")
            expr = cond.xreplace({sym["dphi"]: hpp / sp.sqrt(1 - hp**2), sym["phi"]: sp.asin(hp), sym["h"]: h})
            ser = sp.expand(sp.series(expr, eps, 0, J + 2).removeO())
            row = {"condition": cond, "order": None, "envelope": None}
            for p in range(0, J + 2):
                coef = sp.factor(sp.simplify(ser.coeff(eps, p)))
                if coef != 0:
                    row.update(order=p, envelope=coef)
                    break
            rows.append(row)
        out[side] = rows
        active = [r["envelope"] for r in rows if r["envelope"] is not None]
        if len(active) != 1:
            raise ValueError(f"model {sheet.name!r}, {side} end: {len(active)} envelope conditions at leading order, "
                             f"expected one: {active}")
        free = active[0].free_symbols & {X0, X1}
        kinds.append("neumann" if free == {X1} else "dirichlet" if free == {X0} else "mixed")
        out[side + "_condition"] = active[0]
    out["kind"] = kinds[0] if kinds[0] == kinds[1] else "mixed"
    out["symbols"] = {"H": X0, "dH": X1, "M": M}
    return out


# --------------------------------------------------------------------------- next order
@dataclass(frozen=True)
class NextOrder:
    """What the eps^6 order gives (see :func:`next_order`)."""

    expansion: Expansion  # general ansatz, one order of amplitudes, through eps^6
    forced: dict  # amplitude -> (order n, part of g_n linear in it) at its first forcing
    scaling: dict  # amplitude -> its order relative to H (eps power)
    slaved: dict  # algebraically slaved amplitudes: A_13 = eps^2 H^3/64 (leading order)
    phase_equation: sp.Expr  # Euler-Lagrange expression for beta (sin(theta) amplitude / eps)
    g6: sp.Expr  # effective eps^6 density in (H, beta) after slaving A_13 (k_2, p_4 kept)
    g6_uniform: sp.Expr  # eps^6 density at constant H = x, beta = 0
    k2_coefficient: sp.Expr  # d g6_uniform / d k_2
    p4_coefficient: sp.Expr  # d g6_uniform / d p_4
    H3_equation: sp.Expr  # linear equation for H_3 (H = H_1 + eps^2 H_3), k_2 = p_4 = 0
    wrinkle_amplitude: sp.Expr  # H_w through eps^2 (k_2 = p_4 = 0)
    delta_per_length: sp.Expr  # Delta/L on the wrinkle, through eps^4
    load_of_delta: sp.Expr  # P(delta), delta = Delta/L, on the wrinkle through delta^2
    default_g6: sp.Expr  # eps^6 density of the default ansatz (H_1 only): no harmonics
    default_load_of_delta: sp.Expr  # P(delta) the default ansatz would give
    threshold_q2: sp.Expr  # envelope wavenumber^2 at which H_w loses stability, through eps^2
    tau_F: sp.Expr  # 2 pi/q at threshold through eps^2 (symmetric mode, Eq. (bcm) at m = 0)
    P_F: sp.Expr  # through L^-4
    Delta_F: sp.Expr  # through L^-3


def _linear_part(expr, f):
    """Part of a density that is linear in f and its derivatives."""
    t = sp.Symbol("t_lin")
    fs = [f] + [f.diff(S, d) for d in range(1, 5)]
    e = sp.expand(expr.subs({g: t * g for g in reversed(fs)}, simultaneous=True))
    return sp.expand(e.coeff(t, 1))


def _uniform_branch(g4_u, g6_u, d_u, x, H0=sp.sqrt(2), P_W=2):
    """Constant-envelope branch: H_w, Delta/L and P(Delta/L) through next order.

    ``g4_u, g6_u`` are the eps^4, eps^6 densities and ``d_u`` the Delta
    density (all orders, with eps) at constant H = x; ``H0`` the leading
    wrinkle amplitude and ``P_W`` the onset load of the model
    (:func:`leading_order`; sqrt 2 and 2 for the paper's sheet).
    """
    h3 = sp.Symbol("h_3")
    xw = H0 + eps**2 * h3
    stat = sp.series(sp.diff(g4_u + eps**2 * g6_u, x).subs(x, xw), eps, 0, 3).removeO()
    lead = sp.simplify(sp.expand(stat).coeff(eps, 0))
    if lead != 0:
        raise AssertionError(f"{H0} is not the leading wrinkle amplitude")
    h3_val = sp.solve(sp.expand(stat).coeff(eps, 2), h3)[0]
    Hw = H0 + eps**2 * sp.nsimplify(h3_val)
    dl = sp.expand(sp.series(d_u.subs(x, Hw), eps, 0, 5).removeO())
    delta = sp.Symbol("delta", positive=True)
    e2 = sp.Symbol("e2", positive=True)
    dl_e2 = sp.expand(dl.subs(eps, sp.sqrt(e2)))
    c1, c2 = sp.symbols("c1 c2")
    eqs = sp.expand(sp.series(dl_e2.subs(e2, c1 * delta + c2 * delta**2) - delta, delta, 0, 3).removeO())
    s1 = sp.solve(eqs.coeff(delta, 1), c1)[0]
    s2 = sp.solve(eqs.coeff(delta, 2).subs(c1, s1), c2)[0]
    # P = P_W - eps^2 exactly, Eq. (def-eps)
    return Hw, dl, sp.expand(P_W - (s1 * delta + s2 * delta**2))


def next_order(N: int = 3, sheet: model.SheetModel | None = None) -> NextOrder:
    """The eps^6 functional with higher harmonics and a sin component, and what it implies (cached per model).

    ``sheet``: the model (default the paper's).  Its load and carrier come
    from its neutral curve (P = P_W - eps^2 + p_4 eps^4, k_c), its leading
    wrinkle amplitude from :func:`leading_order`; the commensurate hinged
    sheet L = N pi with N odd needs k_c = 1 (``ValueError`` otherwise).
    """
    return _next_order(int(N), model.FLUID_HINGED if sheet is None else sheet)


@cache
def _next_order(N: int, sheet) -> NextOrder:
    """The eps^6 functional with higher harmonics and a sin component, and what it implies.

    Method: the general ansatz with one order of amplitudes,
    h = eps sum_n [A_1n cos(n theta) + B_1n sin(n theta)], is expanded through
    eps^6 with P = 2 - eps^2 + p_4 eps^4 and k_c = 1 + k_2 eps^2 (this carries
    the same information as amplitudes A_jn of every order j: an amplitude
    of order eps^a relative to H is an A_1n of size eps^a).  The order of each
    amplitude follows from where it is first forced (appears linearly, not as
    a total derivative) against where its quadratic term sits: A_13
    (cos 3 theta) is forced by H^3 at eps^4 with 16 A_13^2 at eps^2, hence
    A_13 = O(eps^2) and it contributes at eps^6; B_11 (sin theta) is forced at
    eps^5 by H' with its quadratic form at eps^4, hence B_11 = eps beta; every
    other amplitude is unforced through eps^6 and is set to 0 (checked).
    A_13 is slaved algebraically; beta obeys a linear ODE driven by H',
    which vanishes on the uniform wrinkle but not on a fold.

    Consequences: the wrinkle branch (constant H) to next order - to be
    compared with the exact periodic branch of Sec. III - and the threshold
    at which the uniform wrinkle becomes unstable to an envelope mode
    cos(q S) (with its beta response b sin(q S)), giving tau_F, P_F and
    Delta_F with their first corrections.  ``p_4 = 0`` by Eq. (def-eps)
    (eps^2 = 2 - P exactly) and ``k_2 = 0`` because the hinged ends at
    L = N pi, N odd, need cos(k_c L/2) = 0, i.e. k_c = 1 (the next allowed
    values differ by 2/N = O(eps)).
    """
    lo = leading_order(sheet)
    if lo.k_c != 1:
        raise ValueError(f"model {sheet.name!r}: its carrier k_c = {lo.k_c}, not 1; the next order is built on "
                         "the commensurate hinged sheet L = N pi (N odd), whose carrier is cos(s)")
    P_W, H0 = lo.P_W, lo.wrinkle_amplitude
    density = fold_density(sheet)
    k2, p4 = sp.symbols("k_2 p_4", real=True)
    ans = Ansatz.general(1, N, sine=True)
    load, wave = load_series(P_W, (p4,)), wavenumber_series(1, (k2,))
    ex = expand(density, ansatz=ans, order=6, load=load, wavenumber=wave)
    H = _amplitude(1, 1, "cos")
    others = [m.func for m in ans.modes if m.func != H]
    zero_others = {f: 0 for f in others}

    forced, quad, scaling = {}, {}, {}
    for f in others:
        rest = {g: 0 for g in others if g != f}
        for n in range(2, 7):
            lin = _linear_part(ex.g[n].subs(rest).doit(), f)
            if lin != 0 and not is_null_lagrangian(lin, [f, H]):
                forced[f] = (n, lin)
                break
        for n in range(2, 7):
            c = sp.expand(ex.g[n].subs(rest).doit()).coeff(f, 2).subs(H, 0)
            if c != 0:
                quad[f] = n
                break
    for f, (n, _) in forced.items():
        # an amplitude of size eps^a balances eps^quad a^2 against eps^n a
        scaling[f] = n - quad[f]

    A13 = _amplitude(1, 3, "cos")
    B11 = _amplitude(1, 1, "sin")
    beta = sp.Function("beta", real=True)(S)
    alpha = sp.Function("alpha", real=True)(S)
    if scaling.get(A13) != 2 or scaling.get(B11) != 1:
        raise AssertionError(f"unexpected scalings {scaling}")
    for f, a in scaling.items():
        # contribution of a slaved amplitude to the energy: eps^(n + a)
        if f not in (A13, B11) and forced[f][0] + a <= 6:
            raise AssertionError(f"{f} contributes at eps^6; extend the reduction")

    sub = {A13: eps**2 * alpha, B11: eps * beta}
    sub.update({f: 0 for f in others if f not in (A13, B11)})
    total = sp.expand(sum(eps**n * ex.g[n] for n in ex.g).subs(sub).doit())
    g4, g5, g6 = (total.coeff(eps, n) for n in (4, 5, 6))
    g4_H = ex.g[4].subs(zero_others).doit()
    if sp.expand(g4 - g4_H) != 0:
        raise AssertionError("the eps^4 functional changed under the scalings")
    if g5 != 0 and not is_null_lagrangian(g5, [H, alpha, beta]):
        raise AssertionError("an eps^5 term survives the scalings")

    el_alpha = euler_equations(g6, [alpha], S)[0]
    alpha_sol = sp.solve(el_alpha.lhs - el_alpha.rhs, alpha)[0]
    g6_eff = sp.expand(g6.subs(alpha, alpha_sol).doit())
    el_beta = euler_equations(g6_eff, [beta], S)[0]
    phase_eq = sp.expand(el_beta.lhs - el_beta.rhs)

    # the equation for H_3: linearise EL_H(g4) about H_1 and add EL_H(g6) at H_1
    H1 = _amplitude(1, 1, "cos")
    H3 = _amplitude(3, 1, "cos")
    t = sp.Symbol("t_lin")
    el4 = euler_equations(g4_H, [H], S)[0]
    el4 = el4.lhs - el4.rhs
    lin4 = sp.expand(sp.diff(el4.subs(H, H1 + t * H3).doit(), t).subs(t, 0))
    el6 = euler_equations(g6_eff.subs({k2: 0, p4: 0}), [H], S)[0]
    H3_eq = sp.expand((lin4 + (el6.lhs - el6.rhs)) / -2)

    x = sp.Symbol("x", positive=True)
    to_u = lambda e: sp.expand(e.subs(beta, 0).doit().subs(H, x).doit())
    g6_u = to_u(g6_eff)
    g4_u = to_u(g4_H)
    if to_u(phase_eq) != 0:
        raise AssertionError("beta = 0 does not solve the phase equation on the wrinkle")
    k2_coef = sp.expand(sp.diff(g6_u, k2))
    p4_coef = sp.expand(sp.diff(g6_u, p4))

    exd = expand(delta_density(), ans, 6, load, wave)
    dtot = sp.expand(sum(eps**n * exd.g[n] for n in exd.g).subs(sub).doit())
    d_u = to_u(dtot.subs(alpha, alpha_sol).doit().subs({k2: 0, p4: 0}))
    Hw, dl, load_delta = _uniform_branch(g4_u, g6_u.subs({k2: 0, p4: 0}), d_u, x, H0, P_W)

    # the default ansatz, Eq. (multiplescale) with H_1 only, at the same order
    load0 = load_series(P_W)
    exD = expand(density, ansatz=Ansatz.default(1), order=6, load=load0)
    exDd = expand(delta_density(), Ansatz.default(1), 6, load0)
    dD_u = sp.expand(sum(eps**n * exDd.g[n] for n in exDd.g).subs(H, x).doit())
    _, _, load_delta_D = _uniform_branch(
        sp.expand(exD.g[4].subs(H, x).doit()), sp.expand(exD.g[6].subs(H, x).doit()), dD_u, x, H0, P_W
    )

    # Stability of the wrinkle to H = H_w + d cos(q S), beta = d b sin(q S): the second
    # variation per unit length is a0 + a1 b + a2 b^2; b follows d (Schur complement).
    q = sp.Symbol("q", positive=True)
    dd, b = sp.symbols("d b", real=True)
    pert = {H: Hw + dd * sp.cos(q * S), beta: dd * b * sp.sin(q * S)}
    dens = (g4_H + eps**2 * g6_eff.subs({k2: 0, p4: 0})).subs(pert).doit()
    second = sp.expand(sp.diff(dens, dd, 2).subs(dd, 0) / 2)
    second = sp.expand(sp.integrate(second, (S, 0, 2 * sp.pi / q)) * q / (2 * sp.pi))
    second = sp.expand(sp.series(second, eps, 0, 3).removeO())
    a0, a1, a2 = (second.coeff(b, i) for i in range(3))
    # a1 and a2 are O(eps^2), so a1^2/(4 a2) is O(eps^2) too and must be kept
    form = sp.expand(sp.series(a0 - a1**2 / (4 * a2), eps, 0, 3).removeO())
    Q2 = sp.Symbol("Q2", positive=True)
    form_q2 = sp.expand(form.subs(q, sp.sqrt(Q2)))
    q20 = sp.solve(form_q2.coeff(eps, 0), Q2)[0]
    q22 = sp.Symbol("q22")
    ser = sp.expand(sp.series(form_q2.subs(Q2, q20 + eps**2 * q22), eps, 0, 3).removeO())
    q2_thr = q20 + eps**2 * sp.solve(ser.coeff(eps, 2), q22)[0]
    tau = sp.expand(sp.series(2 * sp.pi / sp.sqrt(q2_thr), eps, 0, 3).removeO())
    # eps_F L = t0 + t2 eps_F^2  =>  eps_F = t0/L + t2 t0^2/L^3 + O(L^-5)
    Lsym = model.L
    t0, t2 = tau.coeff(eps, 0), tau.coeff(eps, 2)
    eF = t0 / Lsym + t2 * t0**2 / Lsym**3
    P_F = sp.expand(sp.series(P_W - eF**2, Lsym, sp.oo, 5).removeO())
    Delta_F = sp.expand(sp.series(Lsym * dl.subs(eps, eF), Lsym, sp.oo, 4).removeO())
    return NextOrder(
        expansion=ex,
        forced=forced,
        scaling=scaling,
        slaved={A13: sp.factor(eps**2 * alpha_sol)},
        phase_equation=phase_eq,
        g6=g6_eff,
        g6_uniform=g6_u,
        k2_coefficient=k2_coef,
        p4_coefficient=p4_coef,
        H3_equation=H3_eq,
        wrinkle_amplitude=Hw,
        delta_per_length=dl,
        load_of_delta=load_delta,
        default_g6=exD.g[6],
        default_load_of_delta=load_delta_D,
        threshold_q2=q2_thr,
        tau_F=tau,
        P_F=P_F,
        Delta_F=Delta_F,
    )


def timings(orders=(4, 6), N: int = 3) -> dict:
    """Wall time (s) of fresh (uncached) expansions of the fold density.

    Keys ``("general", n)`` (general ansatz J = 1, harmonics 0..N, sin parts)
    and ``("default", n)`` (Eq. (multiplescale) with J = 3).  The Taylor
    polynomial of the density is cached and not timed.
    """
    out = {}
    density, load, wave = fold_density(), sp.sympify(load_series()), sp.sympify(wavenumber_series())
    for n in orders:
        _taylor(density, n)
        for label, ans in (("general", Ansatz.general(1, N)), ("default", Ansatz.default(3))):
            t = time.perf_counter()
            _expand.__wrapped__(density, ans, n, load, wave)
            out[(label, n)] = time.perf_counter() - t
    return out
