r"""SymPy -> stamped NumPy/SciPy (float64) and mpmath modules in :mod:`asymptotics._generated`.

Stage 7 of the pipeline (see the package docstring).  Input: the derived
expressions of :mod:`asymptotics.periodic`, :mod:`asymptotics.fold`,
:mod:`asymptotics.landau`, after the rewrites of :mod:`asymptotics.rewrites`
(Carlson R_D for 1 - E/K, the complement m1 for every elliptic parameter, the
excess K - pi/2 for 2 - P, the fast series reversion).  Output: Python
modules, one per branch and backend, written to ``asymptotics/_generated/``:

==========================  ====================================================
``periodic_f64.py``         periodic branch (MODULUS k), float64
``periodic_mp.py``          the same with mpmath (ambient precision), inversion included
``fold_f64.py``             fold branch (PARAMETER m, or its complement m1)
``fold_mp.py``              the same with mpmath, inversion included
``limits_f64.py``           the infinite-sheet limit, the Landau expansion
``series_f64.py``           truncated series: small k, small Delta/L, small m,
                            Delta near Delta_F
==========================  ====================================================

Every file is stamped with the generator, the SymPy version and the SHA-256
of the ``sympy.sstr`` of its source expressions, says "do not edit", and is
written atomically (``*.new`` then ``os.replace``).  The output depends only
on the expressions and the SymPy version (no dates), so regeneration is
reproducible; ``tests/test_codegen.py`` regenerates into a temporary folder
and diffs.  Regenerate with::

    python -m asymptotics.codegen

Validate once.  Each float64 public function validates its input once (with
:func:`asymptotics._validate.checked`, two reductions per array) and calls
its kernel ``_<name>``, which takes validated float64 arrays and calls the
bare special functions: ``scipy.special.ellipkm1(m1)`` for ``K(1 - m1)``,
``scipy.special.elliprd`` for R_D, :func:`asymptotics.numeric.ellipe_kernel`
(one ``scipy.special.ellipe`` call corrected for the rounding of
``m = 1 - m1``) for E, :func:`asymptotics.numeric.jacobi_quarter_kernel`
for a Jacobi function of a multiple of the quarter period, ``f(t K, m)``
(both profiles: the argument is reduced in units of K, exactly;
:func:`asymptotics.rewrites.to_quarter_periods`), and
:func:`asymptotics.numeric.ellipj_kernel` for any other Jacobi argument.
Each special-function call is evaluated once
(:func:`_hoist_special`), and the arithmetic around it is the cheapest of a
few algebraically equal forms (:func:`cheap_form`, checked equal by
``simplify`` at generation time).  Each public function says in its name
whether it takes ``k`` (``..._of_k``) or ``m`` (``..._of_m``, with the
complement ``m1=``).

Switches between forms are generated too, each where both forms are at
rounding: the fold inversion (piecewise polynomial, large-tau expansion) and
the Landau energy ``landau_energy_of_m``: below ``LANDAU_SWITCH_M = 1/64``
the series ``m^2 (pi^2 a(m) - tau^2 b(m))`` through ``m^10``
(:func:`landau_split_series`; positive coefficients, truncation below
1.1e-17 relative to each part, :func:`landau_series_tail_bound`, checked
when generating), from there the closed form in K, w, q
(:func:`landau_closed_form`, whose w, q are evaluated by the positive-term
AGM of :func:`asymptotics.kernels.landau_w_q`; the form in K and R_D loses
``eps/m`` as m -> 0).  The generated float64 modules import the kernels from
:mod:`asymptotics.kernels` and never SymPy.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import sympy as sp

from . import model
from .jacobi import E, K, cn, dn, sn
from .printing import JacobiMpmathPrinter, JacobiNumericPrinter, _complement
from .rewrites import (
    FOLD_INVERSE_DEGREE,
    FOLD_INVERSE_PIECES,
    FOLD_INVERSE_S,
    FOLD_LARGE_TAU,
    fold_inverse_table,
    periodic_series_in_delta,
    to_carlson,
    to_complement,
    to_quarter_periods,
    two_minus_P_in_Y,
)

__all__ = ["Spec", "modules", "model_modules", "model_module", "cache_dir", "render", "generate", "main", "OUT_DIR", "cheap_form", "fold_weak_series",
           "SERIES_ORDERS", "landau_closed_form", "landau_split_series", "landau_series_tail_bound",
           "LANDAU_SWITCH_M", "LANDAU_SERIES_ORDER"]

OUT_DIR = Path(__file__).resolve().parent / "_generated"
GENERATOR = "asymptotics.codegen"

# symbols of the generated code
k = sp.Symbol("k", positive=True)
m = sp.Symbol("m", positive=True)
m1 = sp.Symbol("m1", positive=True)
n = sp.Symbol("n", positive=True, integer=True)
s = sp.Symbol("s", real=True)
L = model.L
Delta = sp.Symbol("Delta", positive=True)
delta = sp.Symbol("delta", positive=True)
tau = sp.Symbol("tau", positive=True)

#: Truncation orders of the generated series (any order can be generated; these are written).
SERIES_ORDERS = {
    "k": (2, 4, 6, 8, 10),  # periodic, in k^2
    "delta": (1, 2, 3, 4, 5, 6, 7, 8),  # periodic P(Delta/L)
    "m": (2, 3, 4, 6, 8),  # fold, small m
    "weak": (1, 2, 3),  # fold P(Delta) near Delta_F, in t = L (Delta - Delta_F)/pi^2
    "landau": (2, 3, 4, 6),  # Landau energy in m
}


@dataclass
class Spec:
    """One generated function: ``name(args)`` returning ``expr`` (or a hand-written ``body``).

    ``checks`` name the validations (keys of :data:`_CHECK_F64` / :data:`_CHECK_MP`),
    in order; ``param`` is ``"k"`` (modulus), ``"m"`` (parameter in [0, 1)),
    ``"m+"`` (parameter in (0, 1)) or ``""``.  The float64 kernel ``_<name>``
    takes the validated arrays: ``m, m1`` first for a parameter, then the
    other arguments.
    """

    name: str
    args: str  # the public signature, e.g. "m, L, m1=None"
    doc: str
    checks: list = field(default_factory=list)
    param: str = ""
    expr: sp.Expr | None = None
    body: list = field(default_factory=list)  # lines using {NAME} placeholders (printed from ``sub``)
    sub: dict = field(default_factory=dict)  # NAME -> Expr printed into the body
    backends: tuple = ("f64", "mp")
    #: intermediate names ``[(symbol, expr), ...]`` assigned before ``expr`` (e.g. q = 2 n K/L, Eq. def-q)
    lets: list = field(default_factory=list)
    #: the derived expression before the rewrites (``expr`` rewrites back to it; tested)
    origin: sp.Expr | None = None
    #: the substitution that undoes :func:`asymptotics.rewrites.to_complement` (m1 -> 1 - m or 1 - k^2)
    back: dict = field(default_factory=dict)


# --------------------------------------------------------------------------- validation snippets
_CHECK_F64 = {
    "k": ['k = checked("k", k, 0.0, 1.0, hi_open=True)'],
    "L": ['L = checked("L", L, 0.0, None, lo_open=True)'],
    "n": ['n = check_positive_int("n", n)'],
    "s": ['s = checked("s", s)'],
    "Lcomm": ["check_commensurate(L)", 'L = checked("L", L, 0.0, None, lo_open=True)'],
    "tau": ['tau = checked("tau", tau, 0.0, None, lo_open=True)'],
    "Delta_inf": ['Delta = checked("Delta", Delta, 0.0, None)'],
    "delta": ['delta = checked("delta", delta, 0.0, 1.0, hi_open=True)'],
    "Delta<L": ["check_delta_below_L(Delta, L)", 'Delta = checked("Delta", Delta)'],
    "Delta_fold": ["check_delta_fold(Delta, L, {DF})", 'Delta = checked("Delta", Delta)'],
    "m": ["m, m1 = checked_parameter(m, m1)"],
    "m+": ["m, m1 = checked_parameter(m, m1, open_zero=True)"],
}
_MPF = "{a} = mpmath.mpf({a})"
_CHECK_MP = {
    "k": ['check_interval("k", k, 0.0, 1.0, hi_open=True)', "k = mpmath.mpf(k)"],
    "L": ['check_interval("L", L, 0.0, None, lo_open=True)', "L = mpmath.mpf(L)"],
    "n": ['n = check_positive_int("n", n)'],
    "s": ['check_finite("s", s)', "s = mpmath.mpf(s)"],
    "Lcomm": ["check_commensurate(L)", "L = mpmath.mpf(L)"],
    "tau": ['check_interval("tau", tau, 0.0, None, lo_open=True)', "tau = mpmath.mpf(tau)"],
    "Delta_inf": ['check_interval("Delta", Delta, 0.0, None)', "Delta = mpmath.mpf(Delta)"],
    "delta": ['check_interval("delta", delta, 0.0, 1.0, hi_open=True)', "delta = mpmath.mpf(delta)"],
    "Delta<L": ["check_delta_below_L(Delta, L)", "Delta = mpmath.mpf(Delta)"],
    "Delta_fold": ["check_delta_fold(Delta, L, {DF})", "Delta = mpmath.mpf(Delta)"],
    "m": [
        "if m1 is None:",
        '    check_interval("m", m, 0.0, 1.0, hi_open=True)',
        "    m = mpmath.mpf(m)",
        "    m1 = 1 - m",
        "else:",
        '    check_interval("m1", m1, 0.0, 1.0, lo_open=True)',
        "    m1 = mpmath.mpf(m1)",
        "    m = 1 - m1",
    ],
    "m+": [
        "if m1 is None:",
        '    check_interval("m", m, 0.0, 1.0, lo_open=True, hi_open=True)',
        "    m = mpmath.mpf(m)",
        "    m1 = 1 - m",
        "else:",
        '    check_interval("m1", m1, 0.0, 1.0, lo_open=True, hi_open=True)',
        "    m1 = mpmath.mpf(m1)",
        "    m = 1 - m1",
    ],
}
_PARAM_PRE = {
    ("k", "f64"): "m1 = (1.0 - k) * (1.0 + k)  # exact to rounding as k -> 1",
    ("k", "mp"): "m1 = (1 - k) * (1 + k)",
}


# --------------------------------------------------------------------------- cheaper equal forms
def _ops(e):
    return sp.count_ops(e, visual=False)


@lru_cache(maxsize=None)
def cheap_form(expr):
    """The cheapest to evaluate of a few algebraically equal forms of ``expr``.

    Candidates: ``expr`` itself, ``factor(expr)``, and ``c + factor(expr - c)``
    with ``c`` the constant term (e.g. the load ``2 + 16 m K^2/L^2 - 32
    K^2/L^2`` becomes ``2 + 16 (m - 2) K^2/L^2``: seven operations instead of
    ten, and no new cancellation, since the factored terms had one sign).
    Special-function calls are atoms for ``factor``, so their arguments (the
    complement ``1 - m1``) are kept.  Raises ``ArithmeticError`` unless the
    choice simplifies back to ``expr`` (the rewrite-back check).
    """
    expr = sp.sympify(expr)
    cands = [expr]
    try:
        cands.append(sp.factor(expr))
        c, rest = expr.as_coeff_Add()
        if c != 0 and rest != 0:
            cands.append(c + sp.factor(rest))
    except sp.PolynomialError:  # pragma: no cover - non-polynomial structure: keep the input
        pass
    best = min(cands, key=_ops)
    if best is not expr and sp.simplify(best - expr) != 0:
        raise ArithmeticError(f"cheap_form changed the value of {expr}: {best}")
    return best


# --------------------------------------------------------------------------- the source expressions
def _periodic_specs():
    from . import periodic

    b = periodic.derive()
    mm = k**2
    qv = 2 * n * K(mm) / L
    eps_shift = (1 + (-1) ** n) / 2

    def comp(e):
        return cheap_form(to_complement(e, mm, m1))

    q = periodic.q
    qlet = [(q, comp(qv))]
    P = comp(b.P)  # in q, Eq. (p-periodic); q = 2 n K/L is a let (Eq. def-q)
    dl = comp(to_carlson(b.Delta / L, mm))
    amp = comp(sp.simplify(-b.h_antiderivative / cn(periodic.u, mm)).subs(periodic.q, qv))
    prof = comp(b.h_antiderivative.subs(periodic.u, q * s + eps_shift * K(mm)))
    tmp, Ysym, Yval = two_minus_P_in_Y(b.P_commensurate, mm)  # (2 m - Y^2)/(1 + Y), Y = (4 K^2 - pi^2)/pi^2
    # Newton start: the series k^2(Delta/L) through (Delta/L)^6 (its error ~ t^7 is ~5e-8 at t = 1/9)
    k2 = periodic_series_in_delta(6)["k2"].subs(periodic.delta_ratio, sp.Symbol("t"))
    kdoc = "Takes the MODULUS k in [0, 1)."
    origins = {
        "periodic_P_of_k": b.P.subs(periodic.q, qv),
        "periodic_P_commensurate_of_k": b.P_commensurate,
        "periodic_two_minus_P_commensurate_of_k": 2 - b.P_commensurate,
        "periodic_delta_over_L_of_k": b.Delta / L,
        "periodic_delta_of_k": b.Delta,
        "periodic_amplitude_of_k": sp.simplify(-b.h_antiderivative / cn(periodic.u, mm)).subs(periodic.q, qv),
        "periodic_profile_of_k": b.h_antiderivative.subs(periodic.u, periodic.q * s + eps_shift * K(mm)).subs(periodic.q, qv),
    }
    return _with_origins(origins, {m1: 1 - mm}, [
        Spec("periodic_P_of_k", "k, L, n", f"Load P = q^2 + (1 - 2k^2)/q^2, q = 2 n K/L, Eq. (p-periodic). {kdoc}",
             ["k", "L", "n"], "k", P, lets=qlet),
        Spec("periodic_P_commensurate_of_k", "k, L",
             f"Load for L = N pi, n = N, Eq. (p-period-final); L must be commensurate. {kdoc}",
             ["k", "Lcomm"], "k", P, lets=[(q, comp(2 * K(mm) / sp.pi))]),
        Spec("periodic_two_minus_P_commensurate_of_k", "k, L",
             f"2 - P for L = N pi as (2 k^2 - Y^2)/(1 + Y), Y = (2K/pi)^2 - 1 (no cancellation near threshold). {kdoc}",
             ["k", "Lcomm"], "k", tmp, lets=[(Ysym, comp(Yval))]),
        Spec("periodic_delta_over_L_of_k", "k", f"Delta/L = 2 (1 - E/K) in the R_D form, Eq. (delta-period-final). {kdoc}",
             ["k"], "k", dl),
        Spec("periodic_delta_of_k", "k, L", f"Delta = 2 L (1 - E/K), Eq. (delta-period-final). {kdoc}",
             ["k", "L"], "k", comp(to_carlson(b.Delta, mm))),
        Spec("periodic_amplitude_of_k", "k, L, n", f"Amplitude A = 2k/q of h = -(2k/q) cn(q s + eps K), q = 2nK/L. {kdoc}",
             ["k", "L", "n"], "k", amp),
        Spec("periodic_profile_of_k", "s, k, L, n",
             f"Profile h(s) = -(2k/q) cn(q s + eps K), eps = (1 + (-1)^n)/2, Eq. (profile-period). {kdoc}",
             ["s", "k", "L", "n"], "k", prof, lets=qlet),
        Spec("periodic_k_of_delta", "Delta, L",
             "The MODULUS k at confinement Delta in [0, L): Newton on m = k^2 (asymptotics.rewrites."
             "newton_periodic_m, or newton_periodic_m_mp) from the series k^2(Delta/L) through (Delta/L)^6.",
             ["L", "Delta<L"], "",
             body={"f64": ["t = Delta / L", "m0 = {start}", "return numpy.sqrt(newton_periodic_m(t, m0))"],
                   "mp": ["t = Delta / L", "m0 = {start}", "return mpmath.sqrt(newton_periodic_m_mp(t, m0))"]},
             sub={"start": sp.horner(k2)}),
    ])


def _with_origins(origins, back, specs):
    for spc in specs:
        if spc.name in origins:
            spc.origin, spc.back = origins[spc.name], back
    return specs


def _fold_table_lines():
    """The literal ``table = (...)`` of :func:`asymptotics.rewrites.fold_inverse_table`, four numbers a line."""
    lines = [f"# y/s on {FOLD_INVERSE_PIECES} pieces of s = sqrt(t) in [0, {FOLD_INVERSE_S}], monomials of degree "
             f"{FOLD_INVERSE_DEGREE} in u = 2 s pieces/S - (2 p + 1)",
             "# (asymptotics.rewrites.fold_inverse_table: interpolated at 30 digits, rounded)",
             "table = ("]
    for coeffs in fold_inverse_table():
        rows = [", ".join(repr(a) for a in coeffs[i:i + 4]) for i in range(0, len(coeffs), 4)]
        lines += ["    (" + rows[0] + ","] + ["     " + r + "," for r in rows[1:-1]] + ["     " + rows[-1] + "),"]
    return lines + [")"]


def _fold_branch(sheet):
    """The fold branch of a model's envelope (:func:`asymptotics.fold.derive` of its engine density), checked.

    The paper's through ``fold.derive()``; another model's from its own envelope density.  The fold
    branch's load P = 2 - eps^2 and the hinged envelope ends assume P_W = 2, k_c = 1 and Neumann envelope
    ends: anything else is a ``ValueError`` that says which.
    """
    from . import fold, multiscale

    if sheet is None or sheet == model.FLUID_HINGED:
        return fold.derive(), True
    lo = multiscale.leading_order(sheet)
    if lo.P_W != 2 or lo.k_c != 1:
        raise ValueError(f"model {sheet.name!r}: its neutral curve has P_W = {lo.P_W}, k_c = {lo.k_c}; the fold "
                         "branch's code is derived for P_W = 2, k_c = 1 (P = 2 - eps^2, the carrier cos s)")
    kind = multiscale.envelope_end_conditions(sheet)["kind"]
    if kind != "neumann":
        raise ValueError(f"model {sheet.name!r}: its envelope ends are {kind}, not H' = 0; the fold branch "
                         "(the dn solution with the hinged quantisation, Eq. (bcm)) does not apply")
    return fold.derive(multiscale.envelope_density(sheet)), False


def _fold_specs(sheet=None):
    from . import fold

    b, paper = _fold_branch(sheet)
    fm = fold.m

    def comp(e):
        return cheap_form(to_complement(e.subs(fm, m).subs(fold.L, L), m, m1))

    mdoc = "Takes the PARAMETER m in [0, 1), or its complement m1 = 1 - m in (0, 1] (then m is ignored)."
    h = b.h.subs({x: s for x in b.h.free_symbols if x.name == "s"})
    scale = sp.simplify(b.Delta / (E(fm) * K(fm)))
    if scale.has(fm):
        raise ArithmeticError(f"Delta is not (E K) times a function of L: {b.Delta}")
    t = sp.Symbol("tn")
    r = sp.Symbol("r", positive=True)
    # m(tau), tau = Delta/scale = E K, is the same for every model (E K = pi^2/4 at m = 0): the inversion's
    # variable t = L (Delta - Delta_F)/pi^2 of the paper's sheet is t = 16 tau/pi^2 - 4 in general
    DF = b.Delta_F.subs(fold.L, L)
    if sp.simplify(DF / scale.subs(fold.L, L) - sp.pi**2 / 4) != 0:
        raise ArithmeticError(f"Delta_F = {DF} is not (pi^2/4) times the scale {scale} of Delta = scale E K")
    tscale = sp.simplify(16 / (sp.pi**2 * scale.subs(fold.L, L)))
    t_paper = sp.simplify(tscale - L / sp.pi**2) == 0
    m_start = sp.horner(fold_weak_series(3)["m_of_r"], wrt=r).subs(r, sp.sqrt(t))
    sub = {"scale": scale.subs(fold.L, L), "DF": DF, "start": m_start}
    if not t_paper:
        sub["tscale"] = tscale
    t_f64 = ("t = L * (Delta - ({DF})) / numpy.pi**2" if t_paper else "t = ({tscale}) * (Delta - ({DF}))")
    t_mp = ("tn = max(L * (Delta - ({DF})) / mpmath.pi**2, 0)  # < 0 by rounding at Delta_F" if t_paper
            else "tn = max(({tscale}) * (Delta - ({DF})), 0)  # < 0 by rounding at Delta_F")
    # the mpmath inversion starts from the float64 one of the same model's module
    f64_import = ("from asymptotics._generated.fold_f64 import _fold_m_m1_of_delta" if paper
                  else "from .fold_f64 import _fold_m_m1_of_delta")
    if paper:
        doc = {"P": "Load on the fold branch, Eq. (pressure-fold).",
               "delta": "Displacement Delta = 16 E K/L, Eq. (Deltafold).",
               "xi": "Localization length xi, Eq. (localization-length).",
               "profile": "Profile h(s) on the fold branch, Eq. (localized-profile).",
               "DF": "Delta_F = 4 pi^2/L", "t": "t = L (Delta - Delta_F)/pi^2", "tau": "Delta L/16"}
    else:
        of = f"of model {sheet.name} (the fold branch of its envelope, asymptotics.fold.derive)"
        doc = {"P": f"Load on the fold branch {of}: P = {sp.sstr(b.P)}.",
               "delta": f"Displacement on the fold branch {of}: Delta = {sp.sstr(b.Delta)}.",
               "xi": f"Localization length xi {of}.",
               "profile": f"Profile h(s) on the fold branch {of}.",
               "DF": f"Delta_F = {sp.sstr(b.Delta_F)}",
               "t": f"t = 16 tau/pi^2 - 4 = ({sp.sstr(tscale)}) (Delta - Delta_F)",
               "tau": f"tau = Delta/({sp.sstr(sub['scale'])}) = E K"}
    origins = {f"fold_{name}_of_m": e.subs(fm, m).subs(fold.L, L)
               for name, e in (("P", b.P), ("delta", b.Delta), ("xi", b.xi), ("profile", h))}
    return _with_origins(origins, {m1: 1 - m}, [
        Spec("fold_P_of_m", "m, L, m1=None", f"{doc['P']} {mdoc}",
             ["m", "L"], "m", comp(b.P)),
        Spec("fold_delta_of_m", "m, L, m1=None", f"{doc['delta']} {mdoc}",
             ["m", "L"], "m", comp(b.Delta)),
        Spec("fold_xi_of_m", "m, L, m1=None",
             f"{doc['xi']} Takes the PARAMETER m in (0, 1), or m1 in (0, 1).",
             ["m+", "L"], "m+", comp(b.xi)),
        Spec("fold_profile_of_m", "s, m, L, m1=None", f"{doc['profile']} {mdoc}",
             ["s", "m", "L"], "m", comp(h)),
        Spec("fold_m_m1_of_delta", "Delta, L",
             f"The PARAMETER m and its complement m1 at displacement Delta in [Delta_F, L), {doc['DF']}: "
             f"float64: y = -log(m1) from a piecewise polynomial in sqrt(t), {doc['t']}, "
             f"for {doc['tau']} < {FOLD_LARGE_TAU:g}, and from the large-tau expansion of K and E beyond "
             "(asymptotics.rewrites.fold_m_m1_of_tau; no iteration); mpmath: Newton in y (newton_fold_y_mp) from "
             "the float64 value (this function of fold_f64), or from the weak-localization series "
             "m = sqrt(8 t) + ... for t < 1e-5: 1.5 to 2.6 steps on average at 15 to 60 digits. "
             "Returns (m, m1).",
             ["L", "Delta_fold"], "",
             body={"f64": ["tau = Delta / ({scale})",
                           t_f64,
                           *_fold_table_lines(),
                           f"return fold_m_m1_of_tau(tau, t, table, {FOLD_INVERSE_S!r})"],
                   "mp": ["tau = Delta / ({scale})",
                          t_mp,
                          "# start: the weak-localization series for t < 1e-5 (error ~ t^(5/2); the float64 t has a",
                          "# relative error ~ eps/t there), beyond tau = 40 y = 2 (tau - log 4) (to 1e-33), else the",
                          "# float64 inversion (y to rounding)",
                          "if tn < 1e-5:",
                          "    y0 = -mpmath.log1p(-min(max({start}, 0), mpmath.mpf(1) / 2))",
                          "elif tau > 40:",
                          "    y0 = 2 * (tau - mpmath.log(4))",
                          "else:",
                          "    " + f64_import,
                          "    m0, m10 = (float(v) for v in _fold_m_m1_of_delta(float(Delta), float(L)))",
                          "    y0 = -mpmath.log1p(-m0) if m0 < 0.5 else -mpmath.log(m10)",
                          "return newton_fold_y_mp(tau, y0)"]},
             sub=sub),
    ])


def _limit_specs():
    from . import fold, landau

    ss = fold.strong_series(2)
    ratio1 = ss["(2-P)_over_Delta^2/16"].subs(fold.m, 1)
    P_inf = 2 - Delta**2 / 16 * ratio1
    dens = _landau_density()
    dG0 = landau.landau_energy(dens).subs(landau.m, m).subs(landau.tau, tau)
    coeffs = landau.landau_series(max(SERIES_ORDERS["landau"]), dens)
    closed = landau_closed_form(dG0)
    a, b = landau_split_series(LANDAU_SERIES_ORDER, dG0)
    for j in range(max(SERIES_ORDERS["landau"]) + 1):  # the fast series is the derived one, term by term
        if sp.expand(coeffs[j].subs(landau.tau, tau) - (sp.pi**2 * a[j] - tau**2 * b[j])) != 0:
            raise ArithmeticError(f"coefficient {j} of the Landau series: {coeffs[j]} vs pi^2 {a[j]} - tau^2 {b[j]}")
    bound = landau_series_tail_bound(LANDAU_SERIES_ORDER, LANDAU_SWITCH_M, dG0)
    if not bound < 2.0**-54:
        raise ArithmeticError(f"Landau series through m^{LANDAU_SERIES_ORDER} at m = {LANDAU_SWITCH_M}: "
                              f"truncation bound {bound:.3g} is not below eps/4")
    series = m**2 * (sp.pi**2 * sp.horner(sum(c * m**j for j, c in enumerate(a[2:])), wrt=m)
                     - tau**2 * sp.horner(sum(c * m**j for j, c in enumerate(b[2:])), wrt=m))
    Ks = sp.Symbol("K")  # the name of the kernel variable K(m) in the printed closed form
    specs = [
        Spec("infinite_sheet_P_of_delta", "Delta",
             "Infinite-sheet limit of the fold branch (m -> 1): P = 2 - Delta^2/16 (from (2 - P)/(Delta^2/16) = (2 - m)/E^2).",
             ["Delta_inf"], "", P_inf, backends=("f64",)),
        Spec("landau_energy_of_m", "m, tau, m1=None",
             "Landau energy Delta G(m, tau) of Eq. (Landau), exact in K, E. Takes the PARAMETER m in (0, 1) or m1. "
             f"Below m = {LANDAU_SWITCH_M:g}: the series m^2 (pi^2 a(m) - tau^2 b(m)) through m^{LANDAU_SERIES_ORDER} "
             f"(positive coefficients; truncation below {bound:.1e} relative to each of a, b); from there the closed "
             "form in K, w = ((2 - m) E - 2 m1 K)/K and q = 9 m^2 - 12 w, evaluated without cancellation "
             "(asymptotics.kernels.landau_w_q; the K, E form cancels like eps/m as m -> 0).",
             ["m+", "tau"], "m+", backends=("f64",),
             body={"f64": [f"small = m < {LANDAU_SWITCH_M!r}",
                           "if small.all():",
                           "    return {series}",
                           "K, w, q = landau_w_q(m, m1)",
                           "closed = {closed}",
                           "if not small.any():",
                           "    return closed",
                           "return numpy.where(small, {series}, closed)"]},
             sub={"series": series, "closed": closed.subs({sp.Symbol("K_"): Ks})}),
    ]
    for j in range(max(SERIES_ORDERS["landau"]) + 1):
        specs.append(Spec(f"landau_coefficient_{j}", "tau", f"Coefficient of m^{j} of the Landau energy Delta G, a polynomial in tau^2.",
                          ["tau"], "", coeffs[j].subs(landau.tau, tau), backends=("f64",)))
    for o in SERIES_ORDERS["landau"]:
        ser = sum(coeffs[j].subs(landau.tau, tau) * m**j for j in range(o + 1))
        specs.append(Spec(f"landau_energy_series_m{o}", "m, tau",
                          f"The Landau expansion Delta G = sum_j c_j(tau) m^j through m^{o}, Eq. (Landau). "
                          "Takes the PARAMETER m in [0, 1).",
                          ["mser", "tau"], "", sp.horner(sp.expand(ser), wrt=m), backends=("f64",)))
    return specs


#: The generated Landau energy takes its series below this m (a speed path: the closed form of
#: :func:`landau_closed_form` is at rounding on the whole range), through m^LANDAU_SERIES_ORDER.
LANDAU_SWITCH_M = 1 / 64
LANDAU_SERIES_ORDER = 10


def landau_closed_form(dG0):
    """Delta G = (8/9) (192 K^2 w/(2 - m) - tau^2 q/(2 - m)^2) in the symbols K, w, q (``K_``, ``w``, ``q``).

    ``w = ((2 - m) E - 2 m1 K)/K`` and ``q = 9 m^2 - 12 w`` are the two
    combinations of K and E in Delta G that vanish like m^2; the float64 code
    evaluates them without cancellation (:func:`asymptotics.kernels.landau_w_q`).
    Raises ``ArithmeticError`` unless the form equals the derived ``dG0``
    (``simplify`` of the difference, at generation time).
    """
    Ks, ws, qs = sp.symbols("K_ w q")
    closed = sp.Rational(8, 9) * (192 * Ks**2 * ws / (2 - m) - tau**2 * qs / (2 - m) ** 2)
    w_def = ((2 - m) * E(m) - 2 * (1 - m) * K(m)) / K(m)
    back = closed.subs(qs, 9 * m**2 - 12 * ws).subs(ws, w_def).subs(Ks, K(m))
    if sp.simplify(back - dG0) != 0:
        raise ArithmeticError(f"the K, w, q form of Delta G differs from the derivation: {back} vs {dG0}")
    return closed


@lru_cache(maxsize=None)
def _landau_split(order, dG0):
    from fractions import Fraction

    from .rewrites import _ps_inverse, _ps_mul

    n = order
    ks, es = sp.symbols("k_ e_")
    num, den = sp.fraction(sp.together(dG0.subs({K(m): sp.pi / 2 * ks, E(m): sp.pi / 2 * es})))
    # K/(pi/2) = sum ((1/2)_j/j!)^2 m^j, E/(pi/2) = sum ((1/2)_j/j!)^2 m^j/(1 - 2j)  (DLMF 19.5.1, 19.5.2)
    c, kser, eser = Fraction(1), [], []
    for j in range(n + 1):
        kser.append(c * c)
        eser.append(c * c / (1 - 2 * j))
        c *= Fraction(2 * j + 1, 2 * j + 2)

    def series(poly):
        out = {}
        for (pk, pe, pm, pt, ppi), coef in sp.Poly(sp.expand(poly), ks, es, m, tau, sp.pi).terms():
            s = [Fraction(1)] + [Fraction(0)] * n
            for _ in range(pk):
                s = _ps_mul(s, kser, n)
            for _ in range(pe):
                s = _ps_mul(s, eser, n)
            s = [Fraction(0)] * pm + s[: n + 1 - pm]
            acc = out.setdefault((ppi, pt), [Fraction(0)] * (n + 1))
            cf = sp.Rational(coef)
            for i, v in enumerate(s):
                acc[i] += Fraction(int(cf.p), int(cf.q)) * v
        return out

    dens = series(den)
    if len(dens) != 1:
        raise ArithmeticError(f"the denominator of Delta G is not one power of pi and tau: {den}")
    (dpi, dtau), dser = next(iter(dens.items()))
    inv = _ps_inverse(dser, n)
    parts = {(ppi - dpi, pt - dtau): _ps_mul(s, inv, n) for (ppi, pt), s in series(num).items() if any(s)}
    if set(parts) != {(2, 0), (0, 2)}:
        raise ArithmeticError(f"Delta G is not pi^2 a(m) - tau^2 b(m): powers {sorted(parts)}")
    a, b = parts[(2, 0)], [-x for x in parts[(0, 2)]]
    if a[0] or a[1] or b[0] or b[1]:
        raise ArithmeticError("Delta G does not start at m^2")
    return tuple(a), tuple(b)


def landau_split_series(order: int, dG0=None) -> tuple:
    """``(a, b)``: Delta G = m^2 ... = sum_j (pi^2 a_j - tau^2 b_j) m^j through m^order, exact fractions.

    From the closed form of :func:`asymptotics.landau.landau_energy` and the
    hypergeometric series of K and E, by rational arithmetic (order 40 in
    seconds; ``landau.landau_series`` by ``sympy.series`` takes 26 s at
    order 16).  Equal to ``landau.landau_series`` term by term (checked when
    generating and in ``tests/test_codegen.py``).  All ``a_j, b_j`` with
    j >= 2 are positive, so each sum is evaluated without cancellation.
    """
    from . import landau

    if dG0 is None:
        dG0 = landau.landau_energy(_landau_density()).subs(landau.m, m).subs(landau.tau, tau)
    a, b = _landau_split(order, dG0)
    return [sp.Rational(x.numerator, x.denominator) for x in a], [sp.Rational(x.numerator, x.denominator) for x in b]


def landau_series_tail_bound(order: int, m_switch: float, dG0=None, check_to: int = 4) -> float:
    """Bound of the relative truncation error of a(m), b(m) through m^order at m = m_switch.

    For j > order the coefficients fall monotonically (``a_{j+1} <= a_j``,
    checked through ``check_to`` times the order; the ratio rises towards 1,
    the radius of convergence), so the tail of ``a`` is at most
    ``a_{order+1} m^(order+1)/(1 - m)`` and ``a(m) >= a_2 m^2``: the bound is
    ``max over (a, b) of c_{order+1} m^(order-1)/(c_2 (1 - m))``.
    """
    a, b = landau_split_series(check_to * order, dG0)
    out = 0.0
    for c in (a, b):
        if any(c[j + 1] > c[j] for j in range(order + 1, len(c) - 1)) or any(x <= 0 for x in c[2:]):
            raise ArithmeticError("the Landau series coefficients are not positive and falling beyond the order")
        out = max(out, float(c[order + 1] / c[2]) * m_switch ** (order - 1) / (1 - m_switch))
    return out


def _landau_density():
    """The engine's order-eps^4 density of the paper's model (an engine failure is an error)."""
    from .multiscale import envelope_density

    return envelope_density()


def fold_weak_series(order: int) -> dict:
    """The fold branch near Delta_F: m(r) with r = sqrt(t) and (2 - P) L^2/pi^2 as a series in t.

    ``t = L (Delta - Delta_F)/pi^2``.  The content of
    :func:`asymptotics.fold.weak_elimination` (equal term by term, tested),
    by fast rational arithmetic: from the small-m series Delta = (pi^2/L)
    d(m), 2 - P = (pi^2/L^2) p(m) of :func:`asymptotics.fold.weak_series`,
    ``t = d(m) - d(0) = m^2 g(m)`` and ``rho = r sqrt(8) = m sqrt(8 g(m))``
    is a power series with rational coefficients (``8 g(0) = 1``), reverted
    to ``m(rho)`` and composed into ``p``, which comes out even in ``rho``,
    i.e. a power series in ``t = rho^2/8``.
    """
    from fractions import Fraction

    from . import fold
    from .rewrites import compose_power_series, revert_power_series, series_polynomial

    ws = fold.weak_series(order + 2)
    d = [Fraction(int(c.p), int(c.q)) for c in (sp.Rational(sp.Poly(ws["Delta"], fold.m).coeff_monomial(fold.m**j))
                                                for j in range(order + 3))]
    p = [Fraction(int(c.p), int(c.q)) for c in (sp.Rational(sp.Poly(ws["P"], fold.m).coeff_monomial(fold.m**j))
                                                for j in range(order + 3))]
    if d[1] != 0 or 8 * d[2] != 1:
        raise ArithmeticError(f"unexpected weak series of Delta: {ws['Delta']}")
    g8 = [8 * c for c in d[2:]] + [Fraction(0)] * 2  # 8 g(m) = 1 + ...
    N = order + 1
    rt = _ps_sqrt(g8[: N + 1], N)
    rho_of_m = [Fraction(0)] + rt[:N]  # rho = m sqrt(8 g)
    m_of_rho = revert_power_series(rho_of_m, N)
    p_rho = compose_power_series(p, m_of_rho, N)
    if any(p_rho[j] for j in range(1, N + 1, 2)):
        raise ArithmeticError("p(rho) is not even in rho")
    r = sp.Symbol("r", positive=True)
    tt = sp.Symbol("t", positive=True)
    m_r = sum(sp.Rational(c.numerator, c.denominator) * (sp.sqrt(8) * r) ** j for j, c in enumerate(m_of_rho))
    p_t = series_polynomial([p_rho[2 * j] * 8**j for j in range(N // 2 + 1)], tt)
    return {"m_of_r": sp.expand(m_r), "p_of_t": p_t}


def _ps_sqrt(a, n):
    """sqrt(a(x)) through x^n for a[0] = 1 (the recurrence of b^2 = a)."""
    b = [a[0] ** 0] + [0] * n
    for j in range(1, n + 1):
        aj = a[j] if j < len(a) else 0
        b[j] = (aj - sum(b[i] * b[j - i] for i in range(1, j))) / 2
    return b


def _series_specs():
    from . import fold, periodic

    b = periodic.derive()
    specs = []
    for order in SERIES_ORDERS["k"]:
        specs.append(Spec(f"periodic_delta_over_L_series_k{order}", "k",
                          f"Small-k series of Delta/L through k^{order}. Takes the MODULUS k in [0, 1).",
                          ["k"], "", sp.horner(periodic.series_in_k(b.Delta / L, order).subs(periodic.k, k), wrt=k)))
        specs.append(Spec(f"periodic_P_commensurate_series_k{order}", "k",
                          f"Small-k series of P (L = N pi) through k^{order}. Takes the MODULUS k in [0, 1).",
                          ["k"], "", sp.horner(periodic.series_in_k(b.P_commensurate, order).subs(periodic.k, k), wrt=k)))
    ser = periodic_series_in_delta(max(SERIES_ORDERS["delta"]))["P"]
    for order in SERIES_ORDERS["delta"]:
        trunc = sum(ser.coeff(periodic.delta_ratio, j) * delta**j for j in range(order + 1))
        specs.append(Spec(f"periodic_P_commensurate_series_delta{order}", "delta",
                          f"Small-Delta/L series of P (L = N pi) through delta^{order}, delta = Delta/L in [0, 1).",
                          ["delta"], "", sp.horner(trunc, wrt=delta)))
    ws = fold.weak_series(max(SERIES_ORDERS["m"]))
    for order in SERIES_ORDERS["m"]:
        d = sum(ws["Delta"].coeff(fold.m, j) * m**j for j in range(1, order + 1)) + ws["Delta"].subs(fold.m, 0)
        p = sum(ws["P"].coeff(fold.m, j) * m**j for j in range(1, order + 1)) + ws["P"].subs(fold.m, 0)
        specs.append(Spec(f"fold_delta_series_m{order}", "m, L",
                          f"Small-m series of Delta = (pi^2/L) d(m) through m^{order}, Eq. (expansion-delta-loc). "
                          "Takes the PARAMETER m in [0, 1).",
                          ["mser", "L"], "", sp.pi**2 / L * sp.horner(d, wrt=m)))
        specs.append(Spec(f"fold_P_series_m{order}", "m, L",
                          f"Small-m series of P = 2 - (pi^2/L^2) p(m) through m^{order}, Eq. (expansion-p-loc). "
                          "Takes the PARAMETER m in [0, 1).",
                          ["mser", "L"], "", 2 - sp.pi**2 / L**2 * sp.horner(p, wrt=m)))
    fw = fold_weak_series(2 * max(SERIES_ORDERS["weak"]))["p_of_t"]
    tt = sp.Symbol("t", positive=True)
    DF = fold.derive().Delta_F.subs(fold.L, L)
    for order in SERIES_ORDERS["weak"]:
        p = sum(fw.coeff(tt, j) * tt**j for j in range(1, order + 1)) + fw.subs(tt, 0)
        expr = 2 - sp.pi**2 / L**2 * sp.horner(p, wrt=tt).subs(tt, L * (Delta - DF) / sp.pi**2)
        specs.append(Spec(f"fold_P_of_delta_series_t{order}", "Delta, L",
                          f"P on the fold branch near Delta_F = 4 pi^2/L, through t^{order}, t = L (Delta - Delta_F)/pi^2 "
                          "(m eliminated; P = 2 - 2 Delta_F/L - 6 (Delta - Delta_F)/L + ...). Delta in [Delta_F, L).",
                          ["L", "Delta_fold"], "", expr, sub={"DF": DF}))
    return specs


# --------------------------------------------------------------------------- printing
class _KernelPrinter(JacobiNumericPrinter):
    """The float64 printer of the kernels: bare SciPy calls, no validation inside.

    ``K(1 - x) -> scipy.special.ellipkm1(x)``, ``K(m) -> scipy.special.ellipk(m)``,
    Jacobi functions -> :func:`asymptotics.numeric.ellipj_kernel` (those of
    ``t K`` are :class:`asymptotics.rewrites.cn_K` etc. by then and print
    themselves); E is hoisted by :func:`_hoist_special` (it needs K) and
    never printed here.
    """

    def _print_elliptic(self, expr, **kwargs):
        fmt, pr = self._module_format, self._print
        par = expr.args[-1]
        x = _complement(par)
        if isinstance(expr, K):
            return "%s(%s)" % (fmt("scipy.special.ellipkm1"), pr(x)) if x is not None else \
                "%s(%s)" % (fmt("scipy.special.ellipk"), pr(par))
        if isinstance(expr, (sn, cn, dn)):
            idx = {"sn": 0, "cn": 1, "dn": 2}[expr._kind]
            comp = pr(x) if x is not None else pr(1 - par)
            return "%s(%s, %s)[%d]" % (fmt("asymptotics.numeric.ellipj_kernel"), pr(expr.args[0]), comp, idx)
        raise TypeError(f"{expr} must be hoisted (E) or has no float64 kernel")

    def _print_Pow(self, expr, rational=False):
        """Integer powers 3..8 (and their reciprocals) as products of squares.

        NumPy computes ``x**2`` as a multiplication but ``x**3``, ``x**4`` with
        ``pow`` (2.2 ns against 0.4 ns per element here), so ``q**4`` is
        printed ``(q**2)**2`` and ``x**3`` as ``x**2*x``; each extra rounding
        is 0.5 eps relative.
        """
        b, e = expr.as_base_exp()
        if e.is_Integer and 3 <= abs(int(e)) <= 8 and not b.is_number:
            n, base = abs(int(e)), self.parenthesize(b, sp.printing.precedence.PRECEDENCE["Pow"])
            factors, sq = [], base
            while n:
                if n & 1:
                    factors.append(sq)
                n >>= 1
                if n:
                    sq = f"({sq})**2" if sq != base else f"{base}**2"
            code = "*".join(factors)
            return f"(1/({code}))" if e < 0 else (f"({code})" if len(factors) > 1 else code)
        return super()._print_Pow(expr, rational=rational)

    _print_sn = _print_cn = _print_dn = _print_am = _print_jacobi_epsilon = _print_elliptic
    _print_K = _print_E = _print_elliptic
    _print_elliptic_k = _print_elliptic_e = _print_elliptic_f = _print_elliptic


def _printer(backend):
    settings = {"fully_qualified_modules": True, "inline": True, "allow_unknown_functions": False}
    return _KernelPrinter(settings) if backend == "f64" else JacobiMpmathPrinter(settings)


_ELEMENTARY = (sp.exp, sp.log, sp.sin, sp.cos, sp.tan, sp.sinh, sp.cosh, sp.tanh, sp.asin, sp.atan, sp.Abs)


def _hoist_special(expr, printer, backend, have_m):
    """Evaluate each distinct special-function call once: ``(["_f0 = ...", ...], expr')``.

    A restricted common-subexpression elimination: only whole calls of K, E,
    R_D, K - pi/2 and the Jacobi functions are hoisted, each printed with its
    own argument intact, so that a parameter of the form 1 - m1 still
    reaches the special function as the complement m1 (a general CSE would
    name 1 - m1 first and lose it).  In float64, ``E(p)`` becomes
    ``ellipe_kernel(m, m1, K(p))`` with ``K(p)`` hoisted too.
    """
    calls = {f for f in expr.atoms(sp.Function) if not isinstance(f, _ELEMENTARY)}
    if backend == "f64":
        calls = {f for f in calls if expr.count(f) > 1 or isinstance(f, E)} | {K(f.args[0]) for f in calls if isinstance(f, E)}
    else:
        calls = {f for f in calls if expr.count(f) > 1}
    # innermost first (an outer call can reuse an inner name); K before E
    calls = sorted(calls, key=lambda f: (sp.count_ops(f), isinstance(f, E), sp.default_sort_key(f)))
    names = sp.numbered_symbols("_f")
    assigns, reps = [], {}
    for f in calls:
        name = next(names)
        if backend == "f64" and isinstance(f, E):
            par = f.args[0]
            x = _complement(par)
            mcode = "m" if (x == m1 and have_m) else printer.doprint(par)
            xcode = printer.doprint(x if x is not None else 1 - par)
            code = "%s(%s, %s, %s)" % (printer._module_format("asymptotics.numeric.ellipe_kernel"), mcode, xcode,
                                       reps[K(par)])
        else:
            code = printer.doprint(f.xreplace(reps))
        assigns.append(f"{name} = {code}")
        reps[f] = name
    return assigns, expr.xreplace(reps)


def _full_expr(spec):
    """``expr`` with the lets substituted (for the free symbols and the rewrite-back test)."""
    e = spec.expr
    for sym, val in reversed(spec.lets):
        e = e.subs(sym, val)
    return e


def _kernel_lines(spec, printer, backend, have_m):
    """Assignments (hoisted special calls, then the lets) and the returned expression's code."""
    # float64: Jacobi functions of t K(m) get their argument in units of K (exact reduction)
    expr = to_quarter_periods(spec.expr, spec.lets) if backend == "f64" else spec.expr
    if not spec.lets:
        assigns, reduced = _hoist_special(expr, printer, backend, have_m)
        return assigns, printer.doprint(reduced)
    # hoist the calls of the lets and of expr together (K appears in both), then assign the lets
    pack = sp.Tuple(*[v for _, v in spec.lets], expr)
    names = [sym for sym, _ in spec.lets]
    if any(f.has(*names) and (pack.count(f) > 1 or isinstance(f, E)) for f in pack.atoms(sp.Function)):
        raise NotImplementedError(f"{spec.name}: a hoisted call would depend on a let")
    assigns, reduced = _hoist_special(pack, printer, backend, have_m)
    assigns += [f"{sym.name} = {printer.doprint(v)}" for (sym, _), v in zip(spec.lets, reduced[:-1])]
    return assigns, printer.doprint(reduced[-1])


def _arg_names(spec):
    return [a.strip().split("=")[0] for a in spec.args.split(",")]


def _kernel_args(spec):
    names = [a for a in _arg_names(spec) if a != "m1"]
    if spec.param in ("m", "m+"):
        names = ["m", "m1"] + [a for a in names if a != "m"]
    return names


def _short(spec):
    e = spec.expr if spec.expr is not None else spec.sub
    txt = "".join(f"{sym} = {sp.sstr(v)}; " for sym, v in spec.lets) + sp.sstr(e)
    return txt if len(txt) <= 300 else txt[:297] + "..."


def _check_lines(spec, backend, printer):
    table = _CHECK_F64 if backend == "f64" else _CHECK_MP
    subs = {kk: printer.doprint(v) for kk, v in spec.sub.items()}
    out = []
    for c in spec.checks:
        if c == "mser":  # the PARAMETER m of a series: [0, 1), no complement
            out += ['m = checked("m", m, 0.0, 1.0, hi_open=True)'] if backend == "f64" else \
                ['check_interval("m", m, 0.0, 1.0, hi_open=True)', "m = mpmath.mpf(m)"]
            continue
        out += [line.format(**subs) for line in table[c]]
    return out


def _broadcast_terms(spec, expr_syms):
    """``+ 0.0 * a`` for the array arguments the expression does not contain (so the result has their shape)."""
    used = {x.name for x in expr_syms}
    if spec.param in ("m", "m+") and ("m" in used or "m1" in used):
        used |= {"m", "m1"}
    if spec.param == "k" and "m1" in used:
        used.add("k")
    scalar = {"n"} | ({"L"} if "Lcomm" in spec.checks else set())  # n and a commensurate L are scalars
    return "".join(f" + 0.0 * {a}" for a in _kernel_args(spec) if a not in scalar and a not in used)


def _render_f64(spec, printer):
    kname = "_" + spec.name
    kargs = _kernel_args(spec)
    lines = [f"def {spec.name}({spec.args}):", f'    """{spec.doc}', "", f"    Generated from: ``{_short(spec)}``.", '    """']
    lines += ["    " + c for c in _check_lines(spec, "f64", printer)]
    lines.append(f"    return {kname}({', '.join(kargs)})")
    kern = ["", "", f"def {kname}({', '.join(kargs)}):",
            f'    """Kernel of :func:`{spec.name}` on validated float64 arrays (no checks)."""']
    if spec.expr is not None:
        # an accurate m for the Jacobi kernels: the argument m, or k**2 beside m1 = (1 - k)(1 + k)
        printer.jacobi_m_code = "m" if "m" in kargs else ("k**2" if spec.param == "k" else None)
        assigns, code = _kernel_lines(spec, printer, "f64", have_m="m" in kargs)
        if spec.param == "k" and any("m1" in x for x in assigns + [code]):
            kern.append("    " + _PARAM_PRE[("k", "f64")])
        kern += ["    " + a for a in assigns]
        kern.append(f"    return {code}{_broadcast_terms(spec, _full_expr(spec).free_symbols)}")
    else:
        subs = {kk: printer.doprint(v) for kk, v in spec.sub.items()}
        kern += ["    " + b.format(**subs) for b in spec.body["f64"]]
    return "\n".join(lines + kern) + "\n"


def _render_mp(spec, printer):
    lines = [f"def {spec.name}({spec.args}):", f'    """{spec.doc}', "", f"    Generated from: ``{_short(spec)}``.", '    """']
    lines += ["    " + c for c in _check_lines(spec, "mp", printer)]
    if spec.expr is not None:
        if spec.param == "k":
            lines.append("    " + _PARAM_PRE[("k", "mp")])
        assigns, code = _kernel_lines(spec, printer, "mp", have_m=True)
        lines += ["    " + a for a in assigns]
        lines.append(f"    return {code}")
    else:
        subs = {kk: printer.doprint(v) for kk, v in spec.sub.items()}
        lines += ["    " + b.format(**subs) for b in spec.body["mp"]]
    return "\n".join(lines) + "\n"


def modules(sheet=None) -> dict:
    """``{filename: (backend, [Spec, ...], description)}`` of everything generated for a model.

    The paper's model (the default): every module.  Another model: the
    modules its derivations give (:func:`model_modules`).
    """
    if sheet is not None and sheet != model.FLUID_HINGED:
        return model_modules(sheet)[0]
    per, fo = _periodic_specs(), _fold_specs()
    return {
        "periodic_f64.py": ("f64", per, "The periodic branch of Sec. III (MODULUS k), float64."),
        "periodic_mp.py": ("mp", per, "The periodic branch of Sec. III (MODULUS k), mpmath."),
        "fold_f64.py": ("f64", fo, "The fold branch of Sec. IV (PARAMETER m, complement m1), float64."),
        "fold_mp.py": ("mp", fo, "The fold branch of Sec. IV (PARAMETER m, complement m1), mpmath."),
        "limits_f64.py": ("f64", _limit_specs(), "The infinite-sheet limit and the Landau expansion of Sec. V, float64."),
        "series_f64.py": ("f64", _series_specs(),
                          "Truncated series: the periodic branch in k and Delta/L, the fold branch in m and near Delta_F, float64."),
    }


@lru_cache(maxsize=8)
def model_modules(sheet) -> tuple:
    """(modules, skipped) for a model other than the paper's.

    ``modules`` as :func:`modules`: the fold branch of the model's envelope
    (``fold_f64.py``, ``fold_mp.py``) where it applies; ``skipped``
    ``{filename: reason}`` for the rest: the periodic branch needs an exact
    periodic family declared by the model and proved for it
    (:func:`asymptotics.periodic.derive`), and the limits and series modules
    are derived for the paper's sheet only.  Cached by the model: the
    folder's modules, its README and the command's report share one derivation.
    """
    from . import periodic

    out, skipped = {}, {}
    name = sheet.name
    try:
        periodic.derive(sheet)
    except ValueError as exc:
        for f in ("periodic_f64.py", "periodic_mp.py"):
            skipped[f] = str(exc)
    else:
        for f in ("periodic_f64.py", "periodic_mp.py"):
            skipped[f] = f"model {name!r}: the periodic branch's code is generated for the paper's family only"
    try:
        fo = _fold_specs(sheet)
    except ValueError as exc:
        skipped["fold_f64.py"] = skipped["fold_mp.py"] = str(exc)
    else:
        out["fold_f64.py"] = ("f64", fo, f"The fold branch of the envelope of model {name} (PARAMETER m, "
                                         "complement m1), float64.")
        out["fold_mp.py"] = ("mp", fo, f"The fold branch of the envelope of model {name} (PARAMETER m, "
                                       "complement m1), mpmath.")
    for f in ("limits_f64.py", "series_f64.py"):
        skipped[f] = f"model {name!r}: the infinite-sheet limit, the Landau energy and the series are generated " \
                     "for the paper's sheet only"
    if not out:
        raise ValueError(f"model {name!r}: nothing to generate: " + "; ".join(sorted(set(skipped.values()))))
    return out, skipped


def _source_hash(specs) -> str:
    text = "\n".join(f"{sp_.name}({sp_.args}) = {sp.sstr(sp_.lets)} {sp.sstr(sp_.expr) if sp_.expr is not None else sp.sstr(sp_.sub)}"
                     for sp_ in specs)
    return hashlib.sha256(text.encode()).hexdigest()


_VALIDATE_IMPORT = ("from asymptotics._validate import (  # noqa: F401\n"
                    "    check_commensurate, check_delta_below_L, check_delta_fold, check_finite, check_interval,\n"
                    "    check_positive_int, checked, checked_parameter,\n)")


def render(sheet=None) -> dict:
    """``{filename: text}`` of every generated file of a model (default the paper's; deterministic)."""
    out = {}
    names = []
    paper = sheet is None or sheet == model.FLUID_HINGED
    for fname, (backend, specs, desc) in modules(sheet).items():
        specs = [x for x in specs if backend in x.backends]
        printer = _printer(backend)
        render_one = _render_f64 if backend == "f64" else _render_mp
        body = [render_one(spc, printer) for spc in specs]
        imports = sorted(set(printer.module_imports) | ({"numpy"} if backend == "f64" else {"mpmath"}))
        head = _stamp(desc, _source_hash(specs), None if paper else sheet)
        lines = [head, "from __future__ import annotations", ""]
        lines += [f"import {mod}" for mod in imports]
        lines += ["", _VALIDATE_IMPORT]
        if backend == "f64":
            # the SymPy-free kernels: importing a float64 module imports no SymPy
            lines += ["from asymptotics.kernels import fold_m_m1_of_tau, landau_w_q, newton_periodic_m  # noqa: F401"]
        else:
            lines += ["from asymptotics.rewrites import newton_fold_y_mp, newton_periodic_m_mp  # noqa: F401"]
        lines += ["", f"__all__ = {[spc.name for spc in specs]!r}"]
        text = "\n".join(lines) + "\n" + "\n\n" + "\n\n".join(body)
        out[fname] = text
        names.append(fname)
    out["__init__.py"] = _stamp("Generated numeric modules; see README.md.", hashlib.sha256(
        "\n".join(sorted(out[f] for f in names)).encode()).hexdigest(), None if paper else sheet) + (
        "\n__all__ = %r\n" % sorted(f[:-3] for f in names))
    out["README.md"] = README if paper else _model_readme(sheet)
    return out


def _stamp(desc, digest, sheet=None):
    how = "python -m asymptotics.codegen" if sheet is None else \
        f"python -m asymptotics.codegen --model {sheet.name} --out DIR, the name or the model's .toml file"
    return (
        f'"""{desc}\n\n'
        f"Generated by {GENERATOR} (regenerate: {how}) -- DO NOT EDIT.\n"
        f"SymPy version: {sp.__version__}\n"
        + ("" if sheet is None else f"Model: {sheet.name}, key {sheet.key}\n")
        + f"Source expressions SHA-256: {digest}\n"
        '"""\n'
    )


def _model_readme(sheet) -> str:
    """The README of a model's generated folder: what was generated, and why the rest was not."""
    mods, skipped = model_modules(sheet)
    lines = [f"# Generated code of the sheet model {sheet.name} -- do not edit", "",
             f"Written by `asymptotics/codegen.py` (`python -m asymptotics.codegen --model ...`) from the "
             f"derivations of the model (key {sheet.key}); each `.py` file carries the same stamp as the paper's "
             "modules. The folder is a package: import its modules as `FOLDER.fold_f64` with its parent on "
             "`sys.path`.", "", "## The model", "", "```toml", sheet.text().rstrip(), "```", "",
             "## Generated", ""]
    lines += [f"- `{f}`: {d}" for f, (_, _, d) in mods.items()]
    lines += ["", "## Not generated", ""]
    lines += [f"- `{f}`: {why}" for f, why in skipped.items()]
    return "\n".join(lines) + "\n"


README = """# asymptotics/_generated -- generated code, do not edit

Every `.py` file here is written by `asymptotics/codegen.py` from the derived
SymPy expressions (after the rewrites of `asymptotics/rewrites.py`).  Each file
carries a stamp: the generator, the SymPy version and the SHA-256 of the
`sympy.sstr` of its source expressions.

Regenerate everything (from the project root):

    python -m asymptotics.codegen

`tests/test_codegen.py` regenerates into a temporary folder and fails if the
result differs from what is committed here; it prints the command above.
Change the derivations or `codegen.py`, never these files.

In the float64 modules each public function validates its input once and
calls its kernel `_<name>` (validated float64 arrays, bare SciPy calls).
"""


def _write_atomic(path: Path, text: str):
    tmp = path.with_name(path.name + ".new")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def generate(out_dir: Path | str = OUT_DIR, sheet=None) -> list:
    """Write every generated file of a model (default the paper's) into ``out_dir`` (atomically); return the paths.

    Another model's code never goes to the package's own folder (:data:`OUT_DIR`, the paper's).
    """
    out_dir = Path(out_dir)
    if sheet is not None and sheet != model.FLUID_HINGED and out_dir.resolve() == OUT_DIR.resolve():
        raise ValueError(f"--out: {OUT_DIR} holds the paper's generated modules; write model {sheet.name!r}'s "
                         "elsewhere")
    text_of = render(sheet)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for fname, text in text_of.items():
        p = out_dir / fname
        _write_atomic(p, text)
        paths.append(p)
    return paths


def cache_dir() -> Path:
    """Where :func:`model_module` keeps the generated modules of models other than the paper's.

    ``$WRINKLES_FOLDS_CACHE`` if set, else ``~/.cache/wrinkles-folds``.
    """
    env = os.environ.get("WRINKLES_FOLDS_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "wrinkles-folds"


def model_module(sheet, name: str):
    """The generated module ``name`` (e.g. ``"fold_f64"``) of a model, generated on first use and cached.

    The paper's model: :mod:`asymptotics._generated`.  Another model: its
    modules are generated (:func:`generate`) into a folder of
    :func:`cache_dir` named by the model's key and the SymPy version (the
    generated text depends on nothing else), written to a temporary folder
    and renamed into place, then imported as a package.  A module the model
    does not have is a ``ValueError`` with the reason (:func:`model_modules`).
    """
    import importlib.util

    if sheet is None or sheet == model.FLUID_HINGED:
        return importlib.import_module(f"asymptotics._generated.{name}")
    fname = name + ".py"
    pkg = f"_wf_gen_{sheet.key}_{sp.__version__.replace('.', '_')}"
    folder = cache_dir() / pkg
    if not (folder / fname).is_file():
        mods, skipped = model_modules(sheet)
        if fname not in mods:
            raise ValueError(skipped.get(fname, f"model {sheet.name!r}: no generated module {name!r}"))
        import tempfile

        cache_dir().mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=pkg + ".", dir=cache_dir()))
        generate(tmp, sheet)
        try:
            os.replace(tmp, folder)
        except OSError:  # another process put it there first: use theirs
            import shutil

            shutil.rmtree(tmp, ignore_errors=True)
    full = f"{pkg}.{name}"
    if full in sys.modules:
        return sys.modules[full]
    if pkg not in sys.modules:
        spec = importlib.util.spec_from_file_location(pkg, folder / "__init__.py",
                                                      submodule_search_locations=[str(folder)])
        mod = importlib.util.module_from_spec(spec)
        sys.modules[pkg] = mod
        spec.loader.exec_module(mod)
    return importlib.import_module(full)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m asymptotics.codegen",
                                 description="Regenerate asymptotics/_generated/ (the paper's model), or write the "
                                             "generated modules of another sheet model to a folder of its own.")
    ap.add_argument("--out", default=None, help="output folder (default: asymptotics/_generated, the paper's; "
                                                "required with another --model)")
    ap.add_argument("--model", default="fluid-hinged", help="a built-in model or a .toml file (default fluid-hinged)")
    ap.add_argument("--param", action="append", default=[], metavar="NAME=VALUE", help="set a model parameter")
    args = ap.parse_args(argv)
    from .model_text import parse_params, resolve

    try:
        sheet = resolve(args.model, parse_params(args.param))
        if sheet != model.FLUID_HINGED and args.out is None:
            raise ValueError(f"--out is required with --model {sheet.name} (asymptotics/_generated is the paper's)")
        paths = generate(OUT_DIR if args.out is None else args.out, sheet)
    except ValueError as exc:
        print(f"python -m asymptotics.codegen: {exc}", file=sys.stderr)
        return 2
    for p in paths:
        print(p)
    if sheet != model.FLUID_HINGED:
        for f, why in model_modules(sheet)[1].items():
            print(f"not generated: {f}: {why}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
