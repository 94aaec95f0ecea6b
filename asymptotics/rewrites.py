r"""Accuracy-preserving rewrites of the derived formulas, and the Newton kernels of the inversions.

Stage 6 of the pipeline (see the package docstring): input, the derived
expressions of :mod:`asymptotics.periodic` and :mod:`asymptotics.fold`;
output, algebraically equal expressions whose float64 evaluation does not
cancel, plus two special functions that carry the cancellation-free forms to
the printers, and the Newton kernels called by the generated inversions
(:mod:`asymptotics.codegen`); the float64 ones live in the SymPy-free
:mod:`asymptotics.kernels` and are re-exported here.

Conventions: functions of the periodic branch take the MODULUS ``k`` (Sec.
III), those of the fold branch the PARAMETER ``m = k**2`` (Sec. IV); the
complementary parameter is ``m1 = 1 - m``, passed exactly, never formed as
``1 - m`` near m = 1.

The rewrites (each has an exact inverse, tested by rewriting back):

* ``1 - E/K`` at small m: ``K - E = (m/3) R_D(0, 1 - m, 1)`` (DLMF 19.25.1),
  with Carlson's R_D as the SymPy function :class:`carlson_rd`
  (:func:`to_carlson`; back with ``expr.rewrite(K)``);
* ``2 - P`` near the threshold of the periodic branch:
  ``2 - P = (2 m - Y^2)/(1 + Y)``, ``Y = x^2 - 1 = (4 K^2 - pi^2)/pi^2``,
  ``x = 2K/pi`` (:func:`two_minus_P_in_Y`, the generated form): Y enters
  squared or beside 1, so its absolute accuracy (one ``ellipkm1``) is
  enough for relative accuracy as m -> 0; and the positive-term form with
  ``K = pi/2 + X``, ``X = K - pi/2`` the SymPy function
  :class:`ellipk_excess` evaluated by an AGM sum
  (:func:`two_minus_P_periodic`: as accurate, five times slower);
* K, E and the Jacobi functions near m = 1 through the complement: every
  parameter ``m`` written ``1 - m1`` (:func:`to_complement`), which the
  printers turn into ``ellipkm1(m1)`` / ``ellipk(.., m1=m1)``;
* Jacobi functions whose argument is a multiple of the quarter period,
  ``cn(t K(m), m)``, written :class:`cn_K` ``(t, m)`` (and :class:`sn_K`,
  :class:`dn_K`; :func:`to_quarter_periods`, back with
  :func:`from_quarter_periods`): the float64 kernel reduces ``t`` exactly
  instead of ``u = t K``, so no error of K times the number of periods
  enters (:func:`asymptotics.numeric.jacobi_quarter_kernel`);
* the inversions Delta -> k (periodic) and Delta -> m (fold): Newton's method
  with the analytic derivative, started from the series
  (:func:`newton_periodic_m`, :func:`newton_fold_y` in float64;
  :func:`newton_periodic_m_mp`, :func:`newton_fold_y_mp` with mpmath); the
  generated float64 fold inversion needs no iteration: y = -log(m1) is a
  piecewise polynomial in sqrt(Delta - Delta_F) interpolated in mpmath
  (:func:`fold_inverse_table`, :func:`fold_y_of_tau`), then the large-m
  expansion of K and E;
* the truncated series of the inversions: series reversion by Lagrange
  inversion on exact fractions (:func:`revert_power_series`,
  :func:`periodic_series_in_delta`), to any order in milliseconds.

References
----------
DLMF 19.25.1 (K - E by R_D), 19.8.1 (the AGM), 19.4.1 (dK/dm, dE/dm);
Oshri, Brau, Diamant, Eqs. (delta-period-final), (p-period-final),
(Deltafold).
"""

from __future__ import annotations

from functools import lru_cache

import mpmath
import sympy as sp

from .jacobi import E, K

# The float64 kernels live in a SymPy-free module (the generated float64 modules import them); they are
# part of this stage and re-exported here.
from .kernels import (  # noqa: F401
    _EPS,
    FOLD_DPRIME_SERIES,
    FOLD_INVERSE_DEGREE,
    FOLD_INVERSE_PIECES,
    FOLD_INVERSE_S,
    FOLD_LARGE_TAU,
    FOLD_NEWTON_C_REL,
    PERIODIC_NEWTON_C,
    _fold_large_tau,
    _fold_newton_core,
    _fold_split,
    _fold_table_eval,
    _fold_tau_dtau,
    _periodic_t_dt,
    ellipk_excess_f64,
    fold_m_m1_of_tau,
    fold_y_of_tau,
    newton_fold_y,
    newton_periodic_m,
)
from .printing import _complement

__all__ = [
    "carlson_rd",
    "ellipk_excess",
    "ellipk_excess_f64",
    "ellipk_excess_mp",
    "to_carlson",
    "to_complement",
    "from_complement",
    "sn_K",
    "cn_K",
    "dn_K",
    "to_quarter_periods",
    "from_quarter_periods",
    "two_minus_P_periodic",
    "two_minus_P_in_Y",
    "periodic_dtdm",
    "fold_dtau_dm",
    "newton_periodic_m",
    "newton_fold_y",
    "fold_y_of_tau",
    "fold_m_m1_of_tau",
    "fold_inverse_table",
    "newton_periodic_m_mp",
    "newton_fold_y_mp",
    "power_series_coefficients",
    "revert_power_series",
    "compose_power_series",
    "series_polynomial",
    "periodic_series_in_delta",
]


class carlson_rd(sp.Function):
    r"""Carlson's symmetric integral R_D(x, y, z) (DLMF 19.16.5).

    ``R_D(0, 1 - m, 1) = 3 (K(m) - E(m))/m`` (DLMF 19.25.1): this special case
    rewrites back to K, E with ``expr.rewrite(K)``.  Prints to
    ``scipy.special.elliprd`` (SciPy and float64 back ends) and
    ``mpmath.elliprd``.

    Examples
    --------
    >>> import sympy as sp
    >>> from asymptotics.rewrites import carlson_rd
    >>> from asymptotics.jacobi import K
    >>> m = sp.Symbol('m', positive=True)
    >>> carlson_rd(0, 1 - m, 1).rewrite(K)
    (-3*E(m) + 3*K(m))/m
    >>> carlson_rd(0, 1, 1)
    3*pi/4
    """

    nargs = 3

    @classmethod
    def eval(cls, x, y, z):
        # R_D(0, 1, 1) = 3 pi/4: the m -> 0 limit of 3 (K - E)/m (K - E ~ pi m/4).
        if x == 0 and y == 1 and z == 1:
            return 3 * sp.pi / 4
        return None

    def _eval_evalf(self, prec):
        x, y, z = (a._to_mpmath(prec) for a in (a.evalf(prec) for a in self.args))
        with mpmath.workprec(prec):
            return sp.Float(mpmath.elliprd(x, y, z), precision=prec)

    def _rewrite_K_E(self, x, y, z, **kwargs):
        if x == 0 and z == 1:
            mm = 1 - y
            return 3 * (K(mm) - E(mm)) / mm
        return None

    _eval_rewrite_as_K = _eval_rewrite_as_E = _rewrite_K_E
    _eval_rewrite_as_elliptic_k = _eval_rewrite_as_elliptic_e = _rewrite_K_E

    def _numpycode(self, printer, **kwargs):
        return "%s(%s)" % (printer._module_format("scipy.special.elliprd"), ", ".join(map(printer._print, self.args)))

    _asymptotics_numeric_code = _numpycode

    def _mpmathcode(self, printer, **kwargs):
        return "%s(%s)" % (printer._module_format("mpmath.elliprd"), ", ".join(map(printer._print, self.args)))


class ellipk_excess(sp.Function):
    r"""X(m) = K(m) - pi/2, evaluated without the subtraction.

    With the AGM a_0 = 1, b_0 = sqrt(m1), c_1 = m/(2 (1 + sqrt(m1))) and
    c_{j+1} = c_j^2/(4 a_{j+1}), ``1 - AGM = sum c_j`` is a sum of positive
    terms, and ``X = (pi/2)(1 - AGM)/AGM`` (DLMF 19.8.1).  A parameter
    written ``1 - x`` is passed as the complement ``m1 = x``.

    Examples
    --------
    >>> import sympy as sp
    >>> from asymptotics.rewrites import ellipk_excess
    >>> from asymptotics.jacobi import K
    >>> m = sp.Symbol('m', positive=True)
    >>> ellipk_excess(m).rewrite(K)
    K(m) - pi/2
    """

    nargs = 1

    @classmethod
    def eval(cls, mm):
        if mm == 0:
            return sp.S.Zero
        return None

    def _eval_rewrite_as_K(self, mm, **kwargs):
        return K(mm) - sp.pi / 2

    _eval_rewrite_as_elliptic_k = _eval_rewrite_as_K

    def _eval_evalf(self, prec):
        with mpmath.workprec(prec):
            v = ellipk_excess_mp(self.args[0].evalf(prec)._to_mpmath(prec))
        return sp.Float(v, precision=prec)

    def _args_code(self, printer):
        mm = self.args[0]
        x = _complement(mm)
        if x is None:
            return printer._print(mm)
        return "%s, m1=%s" % (printer._print(mm), printer._print(x))

    def _numpycode(self, printer, **kwargs):
        return "%s(%s)" % (printer._module_format("asymptotics.kernels.ellipk_excess_f64"), self._args_code(printer))

    _asymptotics_numeric_code = _numpycode

    def _mpmathcode(self, printer, **kwargs):
        return "%s(%s)" % (printer._module_format("asymptotics.rewrites.ellipk_excess_mp"), self._args_code(printer))


def ellipk_excess_mp(m=None, m1=None):
    """K(m) - pi/2 with mpmath at the ambient precision plus the digits the subtraction cancels."""
    from .jacobi import mpmath_ellipk

    if m1 is not None:
        m1 = mpmath.mpf(m1)
        if m1 < mpmath.mpf("0.5"):  # K is large, nothing cancels; K(1 - m1) with the complement exact
            return mpmath_ellipk(m1=m1) - mpmath.pi / 2
        m = 1 - m1
    m = mpmath.mpf(m)
    if m == 0:
        return mpmath.mpf(0)
    extra = int(max(0, -mpmath.log10(m))) + 10  # K - pi/2 ~ pi m/8 cancels log10(1/m) digits
    with mpmath.workdps(mpmath.mp.dps + extra):
        v = mpmath.ellipk(m) - mpmath.pi / 2
    return +v


def to_carlson(expr, mm):
    """Replace E(mm) by K(mm) - (mm/3) R_D(0, 1 - mm, 1) and cancel, so 1 - E/K has no subtraction.

    Examples
    --------
    >>> import sympy as sp
    >>> from asymptotics.jacobi import K, E
    >>> from asymptotics.rewrites import to_carlson
    >>> m = sp.Symbol('m', positive=True)
    >>> to_carlson(1 - E(m) / K(m), m)
    m*carlson_rd(0, 1 - m, 1)/(3*K(m))
    """
    rd = carlson_rd(0, 1 - mm, 1)
    return sp.factor(sp.cancel(sp.expand(sp.sympify(expr).subs(E(mm), K(mm) - mm * rd / 3))))


def to_complement(expr, mm, m1):
    """Write every K(mm), E(mm) and Jacobi parameter mm as a function of ``1 - m1``.

    Only the arguments of the elliptic functions change (``mm`` elsewhere in
    the expression is kept), so the printers pass the complement ``m1``
    exactly: ``K(1 - m1) -> ellipkm1(m1)`` / ``ellipk(1 - m1, m1=m1)``.
    """
    from .jacobi import cn, dn, sn

    expr = sp.sympify(expr)
    # Complete integrals first (they may sit inside a Jacobi argument), then the Jacobi functions.
    rep = {}
    for f in expr.atoms(K, E, carlson_rd, ellipk_excess):
        if isinstance(f, carlson_rd):
            x, y, z = f.args
            rep[f] = carlson_rd(x, sp.expand(y.subs(mm, 1 - m1)), z)
        elif f.args[0] == mm:
            rep[f] = f.func(1 - m1)
    expr = expr.xreplace(rep)
    rep = {f: f.func(f.args[0], 1 - m1) for f in expr.atoms(sn, cn, dn) if f.args[-1] == mm}
    return expr.xreplace(rep)


def from_complement(expr, mm, m1):
    """The inverse of :func:`to_complement`: m1 -> 1 - mm."""
    return sp.sympify(expr).subs(m1, 1 - mm)


class _JacobiInK(sp.Function):
    r"""``f(t K(m), m)`` for a Jacobi function f, the argument given in units of the quarter period K(m).

    Prints, in float64, to :func:`asymptotics.numeric.jacobi_quarter_kernel`
    (a parameter written ``1 - x`` is passed as the complement ``x``; the
    printer's ``jacobi_m_code``, when set, names an accurate ``m`` as well);
    in mpmath, as the Jacobi function of ``t K(m)`` itself.  Rewrite back
    with :func:`from_quarter_periods`.
    """

    nargs = 2
    _index = None

    def back(self):
        from . import jacobi

        t, mm = self.args
        return getattr(jacobi, self._kind)(t * K(mm), mm)

    def _eval_evalf(self, prec):
        return self.back().evalf(prec)

    def _numpycode(self, printer, **kwargs):
        t, mm = self.args
        x = _complement(mm)
        comp = printer._print(x) if x is not None else printer._print(1 - mm)
        mcode = getattr(printer, "jacobi_m_code", None)
        extra = f", {mcode}" if mcode else ""
        return "%s(%s, %s%s)[%d]" % (printer._module_format("asymptotics.numeric.jacobi_quarter_kernel"),
                                     printer._print(t), comp, extra, self._index)

    _asymptotics_numeric_code = _numpycode

    def _mpmathcode(self, printer, **kwargs):
        return printer._print(self.back())


class sn_K(_JacobiInK):
    """``sn(t K(m), m)``; see :class:`_JacobiInK`."""

    _kind, _index = "sn", 0


class cn_K(_JacobiInK):
    """``cn(t K(m), m)``; see :class:`_JacobiInK`."""

    _kind, _index = "cn", 1


class dn_K(_JacobiInK):
    """``dn(t K(m), m)``; see :class:`_JacobiInK`."""

    _kind, _index = "dn", 2


def to_quarter_periods(expr, lets=()):
    """Write each sn, cn, dn whose argument is ``t K(m)`` with t free of K as :class:`sn_K` etc. of ``(t, m)``.

    ``lets``: ``(symbol, value)`` pairs substituted into the arguments first
    (an argument ``q s + eps K`` with ``q = 2 n K/L`` is ``K (2 n s/L +
    eps)``).  Arguments that are not such multiples are left alone.

    Examples
    --------
    >>> import sympy as sp
    >>> from asymptotics.jacobi import K, cn
    >>> s, L, m1 = sp.symbols('s L m1', positive=True)
    >>> to_quarter_periods(cn(2*s*K(1 - m1)/L, 1 - m1))
    cn_K(2*s/L, 1 - m1)
    """
    from .jacobi import cn, dn, sn

    expr = sp.sympify(expr)
    rep = {}
    for f in expr.atoms(sn, cn, dn):
        u, mm = f.args
        for sym, val in reversed(tuple(lets)):
            u = u.subs(sym, val)
        t = sp.expand(u / K(mm))
        if t.has(K):
            t = sp.simplify(t)
        if not t.has(K):
            rep[f] = {"sn": sn_K, "cn": cn_K, "dn": dn_K}[f._kind](t, mm)
    return expr.xreplace(rep)


def from_quarter_periods(expr):
    """The inverse of :func:`to_quarter_periods`."""
    return sp.sympify(expr).replace(lambda e: isinstance(e, _JacobiInK), lambda e: e.back())


def two_minus_P_periodic(P_expr, mm):
    """2 - P with K(mm) = pi/2 + X, X = :class:`ellipk_excess`, for P built from K(mm).

    For the commensurate load Eq. (p-period-final) the result is
    (2 m - (x^2 - 1)^2)/x^2 with x = 2K/pi and x^2 - 1 expanded in X: no
    term of size 1 is subtracted as m -> 0, where 2 - P ~ 2 m.
    """
    X = sp.Symbol("X", positive=True)
    e = sp.cancel(sp.expand(2 - sp.sympify(P_expr).subs(K(mm), sp.pi / 2 + X)))
    num, den = sp.fraction(e)
    num = sp.collect(sp.expand(num), X)
    return (num / den).subs(X, ellipk_excess(mm))


def two_minus_P_in_Y(P_expr, mm):
    """2 - P as a rational function of Y = x^2 - 1 = (4 K^2 - pi^2)/pi^2, x = 2K/pi; returns ``(expr, Y, Y_value)``.

    For the commensurate load Eq. (p-period-final) this is
    ``(2 m - Y^2)/(1 + Y)``: ``2 m`` is exact and ``Y`` enters only squared
    (``Y^2 ~ m^2/4``, a relative correction of order m) and through the
    denominator ``1 + Y = x^2``, so the absolute error of ``Y`` (a few eps:
    ``4 K^2 - pi^2`` with K rounded cancels at small m) costs only a few
    eps *relative* in ``2 - P``, with one ``ellipkm1`` and no AGM.  This is
    the form the float64 code is generated from (measured 3.96 eps times the
    condition number of the difference on 6000 points, against 4.07 for the
    positive-term :func:`two_minus_P_periodic` with its AGM sum, which is
    five times slower).  ``Y`` is returned as a symbol with its value, to be assigned
    first (a let of :mod:`asymptotics.codegen`).
    """
    Y = sp.Symbol("Y")
    e = sp.factor(sp.cancel(sp.expand(2 - sp.sympify(P_expr).subs(K(mm), sp.pi / 2 * sp.sqrt(1 + Y)))))
    if e.has(K) or e.has(sp.sqrt(1 + Y)):
        raise ValueError("P must depend on K only through K^2 (the load of Eq. p-period-final does)")
    return e, Y, (4 * K(mm) ** 2 - sp.pi**2) / sp.pi**2


def periodic_dtdm(mm, m1):
    """d(Delta/L)/dm = (m m1 R_D^2/9 + E^2)/(m1 K^2), t = Delta/L = 2 (1 - E/K): a sum of positive terms.

    From dK/dm = (E - m1 K)/(2 m m1), dE/dm = (E - K)/(2 m) (DLMF 19.4.1)
    and K - E = (m/3) R_D; returned as a SymPy expression in ``mm``, ``m1``.
    """
    rd = carlson_rd(0, m1, 1)
    return (mm * m1 * rd**2 / 9 + E(1 - m1) ** 2) / (m1 * K(1 - m1) ** 2)


def fold_dtau_dm(mm, m1):
    """d(E K)/dm = E (K - R_D/3)/(2 m1) - K R_D/6 (DLMF 19.4.1 with K - E = (m/3) R_D)."""
    rd = carlson_rd(0, m1, 1)
    return E(1 - m1) * (K(1 - m1) - rd / 3) / (2 * m1) - K(1 - m1) * rd / 6


# --------------------------------------------------------------------------- float64 Newton kernels
@lru_cache(maxsize=None)
def fold_inverse_table(pieces: int = FOLD_INVERSE_PIECES, degree: int = FOLD_INVERSE_DEGREE,
                       S: float = FOLD_INVERSE_S) -> tuple:
    """The fold inversion y(s)/s, y = -log(m1), E K = tau, as ``pieces`` polynomials on [0, S], s = sqrt(t).

    Piece ``p`` covers ``s`` in ``[p S/pieces, (p + 1) S/pieces]``; its
    entry is the tuple of monomial coefficients ``(a_0, ..., a_degree)`` in
    ``u = 2 s pieces/S - (2 p + 1)`` in [-1, 1].  Each is the interpolant
    at the ``degree + 1`` Chebyshev points of the first kind, computed in
    mpmath at 30 digits (y by :func:`newton_fold_y_mp`, Chebyshev
    coefficients by the discrete orthogonality of T_j there, then converted
    exactly to the monomial basis) and rounded to float64: deterministic, no
    floating-point fit.  ``y/s`` is analytic at ``s = 0`` (``m = 2 sqrt(2)
    s - 4 s^2 + ...``, the weak-localization series).

    Measured at the defaults (4 pieces of degree 18): interpolation error
    0.004 eps relative (mpmath, unrounded coefficients, 15 points per
    piece); with the float64 coefficients, Horner's rule and the factor s
    in float64: 1.49 eps of y at most over 2000 points (against mpmath
    findroot; tests/test_codegen.py checks 20 of them, piece ends included).
    ``sum |a_j| <= 1.13 |a_0|``: the monomial form does not amplify
    rounding.  Degree 15 gives 0.85 eps, 16 0.22 eps (4 pieces); one piece
    needs degree 44.
    """
    n = degree + 1
    table = []
    with mpmath.workdps(30):
        S = mpmath.mpf(S)
        xs = [mpmath.cos(mpmath.pi * (k + mpmath.mpf(1) / 2) / n) for k in range(n)]
        # T_j(x) as monomial coefficients, by T_{j+1} = 2 x T_j - T_{j-1} (exact integers)
        cheb = [[1], [0, 1]]
        while len(cheb) < n:
            a, b = cheb[-1], cheb[-2]
            cheb.append([(2 * a[i - 1] if i else 0) - (b[i] if i < len(b) else 0) for i in range(len(a) + 1)])
        for p in range(pieces):
            lo, hi = S * p / pieces, S * (p + 1) / pieces
            fs = []
            for x in xs:
                sv = (x + 1) * (hi - lo) / 2 + lo
                tau = mpmath.pi**2 * (sv**2 + 4) / 16
                _, m1 = newton_fold_y_mp(tau, max(2 * (tau - mpmath.log(4)), mpmath.mpf("0.1")))
                fs.append(-mpmath.log(m1) / sv)
            mono = [mpmath.mpf(0)] * n
            for j in range(n):
                c = sum(f * mpmath.chebyt(j, x) for f, x in zip(fs, xs)) * 2 / n
                c = c / 2 if j == 0 else c
                for i, v in enumerate(cheb[j]):
                    mono[i] += c * v
            table.append(tuple(float(a) for a in mono))
    return tuple(table)


# --------------------------------------------------------------------------- mpmath Newton kernels
_GUARD_BITS = 20


def newton_periodic_m_mp(t, m0):
    """Solve 2 (1 - E/K)(m) = t for m with mpmath, at the ambient precision.

    The same iteration as :func:`newton_periodic_m` (R_D-form residual,
    positive-term derivative), run with ``_GUARD_BITS`` extra bits until the
    step falls below ``2**-(prec + 10)`` relative; bisection on [0, 1) keeps
    it in the bracket.  ``m0`` is the series start.  Returns an ``mpf``
    rounded to the ambient precision.
    """
    prec = mpmath.mp.prec
    with mpmath.workprec(prec + _GUARD_BITS):
        t = mpmath.mpf(t)
        if t == 0:
            return mpmath.mpf(0)
        m = mpmath.mpf(m0)
        lo, hi = mpmath.mpf(0), mpmath.mpf(1)
        if not lo < m < hi:
            m = min(t, mpmath.mpf("0.5"))
        tol = mpmath.ldexp(1, -(prec + 10))
        for _ in range(200):
            m1 = 1 - m
            Kv = mpmath.ellipk(m)
            rd = mpmath.elliprd(0, m1, 1)
            Ev = Kv - m * rd / 3
            f = 2 * m * rd / (3 * Kv) - t
            if f < 0:
                lo = max(lo, m)
            elif f > 0:
                hi = min(hi, m)
            else:
                break
            new = m - f / ((m * m1 * rd**2 / 9 + Ev**2) / (m1 * Kv**2))
            if not lo < new < hi:
                new = (lo + hi) / 2
            step = abs(new - m)
            m = new
            if step <= tol * abs(m):
                break
    return +m


def newton_fold_y_mp(tau, y0):
    """Solve E(m) K(m) = tau for y = -log(1 - m) with mpmath; returns ``(m, m1)`` at the ambient precision.

    The iteration of :func:`newton_fold_y` with ``_GUARD_BITS`` extra bits
    and the bracket [0, 2 tau + 2]; no large-tau shortcut (mpmath has the
    exponent range for any m1).  K and E are evaluated from the exact
    complement ``m1 = exp(-y)`` (:func:`asymptotics.jacobi.mpmath_ellipk`).
    """
    from .jacobi import mpmath_ellipe, mpmath_ellipk

    prec = mpmath.mp.prec
    with mpmath.workprec(prec + _GUARD_BITS):
        tau = mpmath.mpf(tau)
        if tau <= mpmath.pi**2 / 4:  # E K >= pi^2/4: at (a rounded) Delta_F the root is y = 0
            return mpmath.mpf(0), mpmath.mpf(1)
        lo, hi = mpmath.mpf(0), 2 * tau + 2
        y = mpmath.mpf(y0)
        if not lo < y < hi:
            y = (lo + hi) / 2
        tol = mpmath.ldexp(1, -(prec + 10))
        for _ in range(400):
            m1 = mpmath.exp(-y)
            Kv, Ev = mpmath_ellipk(m1=m1), mpmath_ellipe(m1=m1)
            f = Ev * Kv - tau
            if f < 0:
                lo = max(lo, y)
            elif f > 0:
                hi = min(hi, y)
            else:
                break
            rd = mpmath.elliprd(0, m1, 1)
            d = Ev * (Kv - rd / 3) / 2 - m1 * Kv * rd / 6
            new = y - f / d if d > 0 else (lo + hi) / 2
            if not lo < new < hi:
                new = (lo + hi) / 2
            step = abs(new - y)
            y = new
            if step <= tol * abs(y) or hi - lo <= tol * hi:
                break
        m, m1 = -mpmath.expm1(-y), mpmath.exp(-y)
    return +m, +m1


# --------------------------------------------------------------------------- truncated power series
def power_series_coefficients(expr, x, order):
    """The Taylor coefficients ``[c_0, ..., c_order]`` of ``expr`` about ``x = 0``, as exact fractions.

    Raises ``ArithmeticError`` if a coefficient is not rational (the series
    of the periodic and fold branches in k^2 and m have rational
    coefficients: the pi/2 of K and E cancels).
    """
    from fractions import Fraction

    ser = sp.expand(sp.series(expr, x, 0, order + 1).removeO())
    out = []
    for j in range(order + 1):
        c = sp.nsimplify(ser.coeff(x, j)) if j else sp.nsimplify(ser.subs(x, 0))
        if not c.is_Rational:
            raise ArithmeticError(f"coefficient {j} of the series is not rational: {c}")
        out.append(Fraction(int(c.p), int(c.q)))
    return out


def _ps_mul(a, b, n):
    """Product of two coefficient lists, truncated after degree ``n``."""
    out = [0] * (n + 1)
    for i, ai in enumerate(a[: n + 1]):
        if ai:
            for j, bj in enumerate(b[: n + 1 - i]):
                out[i + j] += ai * bj
    return out


def _ps_inverse(a, n):
    """1/a(x) through x^n (requires a[0] != 0), by the recurrence of the Cauchy product."""
    inv = [0] * (n + 1)
    inv[0] = 1 / a[0]
    for k in range(1, n + 1):
        inv[k] = -sum(a[j] * inv[k - j] for j in range(1, min(k, len(a) - 1) + 1)) / a[0]
    return inv


def revert_power_series(a, n):
    """Series reversion: for ``t = a_1 x + a_2 x^2 + ...`` the coefficients of ``x = b_1 t + b_2 t^2 + ...``.

    Lagrange inversion with exact fractions: ``b_k = [z^(k-1)] phi(z)^k / k``
    with ``phi = z/t(z) = 1/(a_1 + a_2 z + ...)`` (DLMF 1.10.13-14),
    O(n^3) rational operations (through order 12 in milliseconds; the
    order-by-order ``sympy.solve`` of :func:`asymptotics.periodic.series_in_delta`
    takes a minute at order 5).  Returns ``[0, b_1, ..., b_n]``.

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> revert_power_series([0, F(1), F(1)], 3)   # t = x + x^2  ->  x = t - t^2 + 2 t^3
    [0, Fraction(1, 1), Fraction(-1, 1), Fraction(2, 1)]
    """
    if a[0] != 0 or a[1] == 0:
        raise ValueError("revert_power_series needs a_0 = 0 and a_1 != 0")
    phi = _ps_inverse(list(a[1:]) + [0] * (n + 1), n)
    out, power = [0], [1] + [0] * n
    for k in range(1, n + 1):
        power = _ps_mul(power, phi, n)
        out.append(power[k - 1] / k)
    return out


def compose_power_series(p, b, n):
    """``p(b(t))`` through t^n for ``b_0 = 0`` (Horner in truncated arithmetic)."""
    if b[0] != 0:
        raise ValueError("compose_power_series needs b_0 = 0")
    out = [0] * (n + 1)
    for c in reversed(p[: n + 1]):
        out = _ps_mul(out, b, n)
        out[0] += c
    return out


def series_polynomial(coeffs, x):
    """The SymPy polynomial ``sum c_j x^j`` of a coefficient list (fractions -> Rationals)."""
    return sum(sp.Rational(c.numerator, c.denominator) * x**j if hasattr(c, "numerator") else sp.sympify(c) * x**j
               for j, c in enumerate(coeffs))


@lru_cache(maxsize=None)
def periodic_series_in_delta(order: int) -> dict:
    """k^2 and P (L = N pi) as series in delta = Delta/L through delta**order, by fast reversion.

    The same content as :func:`asymptotics.periodic.series_in_delta` (equal
    coefficient by coefficient, tested), but by :func:`revert_power_series`
    and :func:`compose_power_series` on exact fractions: the series of
    Delta/L and P in x = k^2 come from SymPy (``series`` of the derived
    expressions, Eqs. delta-period-final and p-period-final), everything
    after is rational arithmetic.  Returns ``{"k2": ..., "P": ...}`` as
    polynomials in :data:`asymptotics.periodic.delta_ratio`.
    """
    from . import model, periodic

    b = periodic.derive()
    x = sp.Symbol("x", positive=True)
    t_x = power_series_coefficients((b.Delta / model.L).subs(periodic.k, sp.sqrt(x)), x, order)
    P_x = power_series_coefficients(b.P_commensurate.subs(periodic.k, sp.sqrt(x)), x, order)
    x_t = revert_power_series(t_x, order)
    P_t = compose_power_series(P_x, x_t, order)
    d = periodic.delta_ratio
    return {"k2": series_polynomial(x_t, d), "P": series_polynomial(P_t, d)}
