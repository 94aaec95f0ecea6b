"""Pick the cheapest evaluation method that meets a requested relative tolerance.

For a quantity and a domain (arrays of inputs) the candidate methods are
tried from the cheapest up (the order measured by ``python -m verify bench``:
truncated series < generated float64 code < generated mpmath code), and the
first whose error estimate over the whole domain is within the tolerance is
used:

* a truncated series, only inside its stated domain; its error estimate is
  the first omitted term (the next truncation minus this one) times a safety
  factor that bounds the tail of a series whose terms fall at least
  geometrically, ``2/(1 - x)`` with ``x`` the ratio of successive terms'
  bound (``k^2`` for the small-k series, ``m`` for the small-m series), 4 for
  the small-Delta/L series on ``Delta/L <= 1/9``, 2 for the weak-localization
  series on ``t <= 0.05``, plus the float64 rounding of the sum.  The Landau
  coefficients ``c_j(tau) = beta_j pi^2 - alpha_j tau^2`` change sign at
  different tau (c_2 = c_3 = 0 at tau^2 = 8 pi^2), so there the omitted terms
  are bounded by ``(|beta_j| pi^2 + |alpha_j| tau^2) m^j``, which fall by m
  (``|beta_j|``, ``|alpha_j|`` do not increase with j, checked through j = 21);
  the last order, m^6, has no next truncation and bounds its first omitted
  term by ``(|beta_6| pi^2 + |alpha_6| tau^2) m^7``;
* the generated float64 code of :mod:`asymptotics._generated`, whose
  estimate is the tolerance-table bound (8 eps, 4 eps for Delta G) times the
  condition number of the quantity, computed from the float64 value itself
  (for the fold load kappa = |4 - P|/|P|, the size of its two terms over
  their sum; for Delta G the size of the generated formula's terms over
  their sum, ~ 1/m; for P(Delta) ``kappa_P + |d log P/d log x| +
  |d log P/d log Delta|``, the inversion's error carried through P);
* the generated mpmath code at ``dps`` digits, ``dps`` raised by the digits
  the condition number costs, estimate ``10^(3 - dps)`` (times the condition
  number where the raised digits fall short of it).

Quantities (each says whether it takes the modulus k or the parameter m):

==============================  =============================================
``"periodic Delta/L(k)"``        domain ``{"k": ...}``, modulus k in [0, 1)
``"periodic P(Delta/L)"``        domain ``{"delta": ...}`` (and optionally
                                 ``"L"``), delta = Delta/L in [0, 1/9], L = N
                                 pi (the commensurate load, which does not
                                 depend on N; the mode is
                                 :func:`asymptotics.wrinkle.primary_mode`,
                                 n = N, the branch born at onset)
``"fold P(m)"``                  domain ``{"m": ..., "L": ...}``, parameter m
                                 in [0, 1) (or ``"m1"`` instead of ``"m"``)
``"fold Delta(m)"``              the same domain, Delta = 16 E K/L
``"Landau Delta G(m, tau)"``     domain ``{"m": ..., "tau": ...}``, parameter
                                 m in (0, 1) (or ``"m1"`` in (0, 1) instead of
                                 ``"m"``), tau > 0; Eq. (Landau).  Series
                                 ``landau_energy_series_m{2,3,4,6}`` for m <=
                                 0.2 given as m; float64
                                 ``landau_energy_of_m``; mpmath: the same
                                 closed form in K, R_D
``"fold P(Delta)"``              domain ``{"Delta": ..., "L": ...}``, Delta in
                                 [Delta_F, L), Delta_F = 4 pi^2/L, L = N pi
                                 with N odd (where the multiple-scale fold
                                 branch of Sec. IV holds).  Series
                                 ``fold_P_of_delta_series_t{1,2}`` for t =
                                 L (Delta - Delta_F)/pi^2 <= 0.05; float64 and
                                 mpmath ``fold_m_m1_of_delta`` then
                                 ``fold_P_of_m`` (2 - Delta^2/16 where m1 is
                                 below the float64 range or the working
                                 precision)
==============================  =============================================

Examples
--------
>>> c = dispatch("fold P(m)", {"m": [1e-6, 1e-4], "L": 100.0}, 1e-12)
>>> c.method
'series m^2'
>>> dispatch("fold P(m)", {"m1": [1e-9], "L": 100.0}, 1e-12).method
'generated float64'
>>> dispatch("Landau Delta G(m, tau)", {"m": [1e-4], "tau": 5.0}, 1e-3).method
'series m^2'
>>> dispatch("fold P(Delta)", {"Delta": [20.0], "L": 15 * math.pi}, 1e-12).method
'generated float64'

Input outside a quantity's domain is a ``ValueError`` naming the key and
its range; so is a key the quantity does not take:

>>> dispatch("periodic P(Delta/L)", {"delta": [0.5]}, 1e-12)
Traceback (most recent call last):
...
ValueError: delta must lie in [0.0, 0.1111111111111111], got 0.5
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mpmath
import numpy as np
import scipy.special

from asymptotics._generated import fold_f64, fold_mp, limits_f64, periodic_f64, periodic_mp, series_f64
from asymptotics._validate import check_commensurate, check_delta_fold, checked, checked_parameter, fmt
from asymptotics.jacobi import mpmath_ellipk
from asymptotics.wrinkle import primary_mode

__all__ = ["Choice", "DOMAIN_KEYS", "QUANTITIES", "check_fold_length", "dispatch"]

EPS = float(np.finfo(float).eps)
# Generated float64 code: the tolerance table's bounds are 5-8 eps (tests/tolerances.py, "generated").
F64_REL = 8 * EPS


@dataclass
class Choice:
    """The values, the method that produced them and its relative error estimate."""

    values: np.ndarray
    method: str
    error_estimate: float


# the widest range of each domain key (lo, hi, lo_open, hi_open); a quantity may narrow it
_RANGES = {"k": (0.0, 1.0, False, True), "delta": (0.0, 1 / 9, False, False), "m": (0.0, 1.0, False, True),
           "m1": (0.0, 1.0, True, False), "L": (0.0, None, True, False), "tau": (0.0, None, True, False),
           "Delta": (0.0, None, False, False)}


def _as(domain, name, rng=None):
    """The domain's array ``name`` as float64, at least 1-d; a string, a bool, NaN, inf or a value outside
    the key's range (``rng``, default :data:`_RANGES`) is a ``ValueError`` naming the key and the range."""
    lo, hi, lo_open, hi_open = rng or _RANGES.get(name, (None, None, False, False))
    return np.atleast_1d(checked(name, domain[name], lo, hi, lo_open=lo_open, hi_open=hi_open))


def _rel_step(lo, hi, factor):
    """factor * |hi - lo| / |lo|, the first omitted term's bound, plus the rounding of the sum."""
    den = np.where(lo == 0, 1.0, np.abs(lo))
    return float(np.max(factor * np.abs(hi - lo) / den)) + 4 * EPS


# --------------------------------------------------------------------------- periodic Delta/L(k)
def _dl_series(order):
    def run(dom):
        k = checked("k", _as(dom, "k"), 0.0, 1.0, hi_open=True)
        if np.max(k) > 0.5:  # the series in k^2 is used for k <= 1/2 only (its terms fall by k^2 <= 1/4)
            return None
        lo = getattr(series_f64, f"periodic_delta_over_L_series_k{order}")(k)
        hi = getattr(series_f64, f"periodic_delta_over_L_series_k{order + 2}")(k)
        return lo, _rel_step(lo, hi, 2.0 / (1 - np.max(k) ** 2))

    return run


def _dl_f64(dom):
    return periodic_f64.periodic_delta_over_L_of_k(_as(dom, "k")), F64_REL


def _dl_mp(dps):
    def run(dom):
        with mpmath.workdps(dps):
            vals = [periodic_mp.periodic_delta_over_L_of_k(x) for x in _as(dom, "k")]
        return np.array(vals, dtype=object), 10.0 ** (3 - dps)

    return run


# --------------------------------------------------------------------------- periodic P(Delta/L)
L_COMM = 7 * math.pi  # P_commensurate does not depend on N; any L = N pi


_DELTA_MAX = 1 / 9  # the domain of the quantity: where the series' terms fall by 4 and P has no cancellation


def _pd_args(dom):
    """``(delta, L)``: delta in [0, 1/9] (float64 array), L = N pi (default 7 pi) on its primary mode n = N."""
    t = checked("delta", _as(dom, "delta"), 0.0, _DELTA_MAX)
    if "L" not in dom:
        return t, L_COMM
    L = dom["L"]
    if np.ndim(L) != 0:
        raise ValueError(f"L must be one number (L = N pi, N >= 1), got an array of shape {np.shape(L)}")
    N = check_commensurate(checked("L", L, 0.0, None, lo_open=True)[()])
    n = primary_mode(float(L))
    if n != N:  # the commensurate load is that of mode N: it must be the branch born at onset
        raise ArithmeticError(f"the primary mode at L = {fmt(L)} is {n}, not N = {N}")
    return t, float(L)


def _pd_series(order):
    def run(dom):
        t, _ = _pd_args(dom)
        if np.max(t) > 1 / 9:
            return None
        lo = getattr(series_f64, f"periodic_P_commensurate_series_delta{order}")(t)
        hi = getattr(series_f64, f"periodic_P_commensurate_series_delta{order + 1}")(t)
        # the coefficients of P(delta) fall (2, -2, 3/2, 5/32, 95/1024, ...): on delta <= 1/9 each term is
        # below a quarter of the previous one, so the tail is below 4/3 of its first term; 4 leaves margin
        return lo, _rel_step(lo, hi, 4.0)

    return run


def _pd_f64(dom):
    t, Lc = _pd_args(dom)
    k = periodic_f64.periodic_k_of_delta(t * Lc, Lc)
    return periodic_f64.periodic_P_commensurate_of_k(k, Lc), F64_REL


def _pd_mp(dps):
    def run(dom):
        out = []
        ts, _ = _pd_args(dom)
        with mpmath.workdps(dps):
            Lc = 7 * mpmath.pi
            for t in ts:
                k = periodic_mp.periodic_k_of_delta(mpmath.mpf(t) * Lc, Lc)
                out.append(periodic_mp.periodic_P_commensurate_of_k(k, Lc))
        return np.array(out, dtype=object), 10.0 ** (3 - dps)

    return run


# --------------------------------------------------------------------------- fold P(m), Delta(m)
def _fold_args(dom):
    L = checked("L", _as(dom, "L"), 0.0, None, lo_open=True)
    if "m1" in dom:
        return {"m": None, "L": L, "m1": checked("m1", _as(dom, "m1"), 0.0, 1.0, lo_open=True)}
    return {"m": checked("m", _as(dom, "m"), 0.0, 1.0, hi_open=True), "L": L}


def _fold_series(order, which):
    nxt = {2: 3, 3: 4, 4: 6, 6: 8}[order]

    def run(dom):
        a = _fold_args(dom)
        if a["m"] is None or np.max(a["m"]) > 0.1:  # small m given as m, m <= 0.1 (terms fall by m)
            return None
        name = "P" if which == "P" else "delta"
        lo = getattr(series_f64, f"fold_{name}_series_m{order}")(a["m"], a["L"])
        hi = getattr(series_f64, f"fold_{name}_series_m{nxt}")(a["m"], a["L"])
        est = _rel_step(lo, hi, 2.0 / (1 - np.max(a["m"])))
        if which == "P":  # the sum 2 - (pi^2/L^2) p rounds at the size of its terms
            est += 4 * EPS * float(np.max(np.abs(4 - lo) / np.abs(lo)))
        return lo, est

    return run


def _fold_f64(which):
    def run(dom):
        a = _fold_args(dom)
        if which == "P":
            v = fold_f64.fold_P_of_m(a["m"], a["L"], m1=a.get("m1"))
            return v, float(F64_REL * np.max(np.abs(4 - v) / np.abs(v)))  # (2 + |2 - P|)/|P|
        return fold_f64.fold_delta_of_m(a["m"], a["L"], m1=a.get("m1")), F64_REL

    return run


def _fold_mp(dps, which):
    fn = fold_mp.fold_P_of_m if which == "P" else fold_mp.fold_delta_of_m

    def run(dom):
        a = _fold_args(dom)
        extra = 0
        if which == "P":
            P64 = fold_f64.fold_P_of_m(a["m"], a["L"], m1=a.get("m1"))
            extra = int(math.ceil(math.log10(max(float(np.max(np.abs(4 - P64) / np.abs(P64))), 1.0))))
        par = a["m1"] if a["m"] is None else a["m"]
        par, Ls = np.broadcast_arrays(par, a["L"])
        with mpmath.workdps(dps + extra):
            if a["m"] is None:
                vals = [fn(None, mpmath.mpf(L), m1=mpmath.mpf(x)) for x, L in zip(par.ravel(), Ls.ravel())]
            else:
                vals = [fn(mpmath.mpf(x), mpmath.mpf(L)) for x, L in zip(par.ravel(), Ls.ravel())]
        return np.array(vals, dtype=object), 10.0 ** (3 - dps)

    return run


# --------------------------------------------------------------------------- Landau Delta G(m, tau)
def _landau_args(dom):
    """``(m, m1, tau)`` as broadcast float64 arrays; ``m`` is None when the complement ``m1`` is given."""
    if "tau" not in dom:
        raise ValueError("the domain of 'Landau Delta G(m, tau)' must hold 'tau' (tau > 0)")
    tau = checked("tau", _as(dom, "tau"), 0.0, None, lo_open=True)
    open01 = (0.0, 1.0, True, True)
    if "m1" in dom:
        m1, tau = np.broadcast_arrays(_as(dom, "m1", open01), tau)
        return None, m1, tau
    if "m" not in dom:
        raise ValueError("the domain of 'Landau Delta G(m, tau)' must hold the parameter 'm' in (0, 1) "
                         "or its complement 'm1' in (0, 1)")
    m, tau = np.broadcast_arrays(_as(dom, "m", open01), tau)
    return m, None, tau


def _landau_terms(m, tau, K, R):
    """Delta G and the size of its terms, ``(8/9) m sum_i |t_i| / (K (m - 2)^2)``, by the generated formula.

    The formula of :func:`asymptotics._generated.limits_f64.landau_energy_of_m`
    (generated from :func:`asymptotics.landau.landau_energy` with
    ``E = K - (m/3) R_D(0, 1 - m, 1)``, DLMF 19.25.1):
    ``Delta G = -(8/9) m (t_1 + ... + t_9) / (K (m - 2)^2)`` with the nine
    terms below, ``K = K(m)``, ``R = R_D(0, 1 - m, 1)``.  Their sum cancels
    to ``O(m)`` (``Delta G ~ (8 pi^2 - tau^2) m^2``), so the ratio of the
    second output to ``|Delta G|`` is the condition number kappa ~ 1/m of the
    formula.  Plain arithmetic: works on float64 arrays and on mpmath numbers.
    """
    K2, t2 = K * K, tau * tau
    terms = (64 * R * K2 * m * m, -256 * R * K2 * m, 256 * R * K2, -4 * R * m * t2, 8 * R * t2,
             192 * K2 * K * m, -384 * K2 * K, 9 * K * m * t2, -12 * K * t2)
    pre = 8 * m / (9 * K * (m - 2) ** 2)
    return -pre * sum(terms), pre * sum(abs(t) for t in terms)


def _landau_parts(j):
    """``(|beta_j| pi^2, |alpha_j|)`` of the coefficient ``c_j(tau) = beta_j pi^2 - alpha_j tau^2``.

    Read from the generated ``limits_f64.landau_coefficient_j`` at tau = 1, 2
    and checked at tau = 3 (the coefficients are linear in tau^2 for this
    density; anything else raises ``ArithmeticError``).
    """
    c1, c2, c3 = (float(getattr(limits_f64, f"landau_coefficient_{j}")(t)) for t in (1.0, 2.0, 3.0))
    alpha = (c1 - c2) / 3
    beta = c1 + alpha
    if abs(beta - 9 * alpha - c3) > 64 * EPS * (abs(beta) + 9 * abs(alpha)):
        raise ArithmeticError(f"landau_coefficient_{j} is not linear in tau^2")
    return abs(beta), abs(alpha)


_LANDAU_ORDERS = (2, 3, 4, 6)
_LANDAU_PARTS = [_landau_parts(j) for j in range(max(_LANDAU_ORDERS) + 1)]
_LANDAU_M_MAX = 0.2
# below this a float64 Delta G ~ m^2 is subnormal or zero: no relative accuracy left
_TINY = float(np.finfo(float).tiny) / EPS


def _rel_of_abs(v, bound):
    """Max relative error of ``v`` given ``|v - exact| <= bound``: ``bound/(|v| - bound)`` (inf if |v| <= bound)."""
    a = np.abs(v)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where((a > bound) & (a > _TINY), bound / (a - bound), np.inf)
    return float(np.max(rel))


def _landau_bound(m, tau, lo, hi):
    """sum_{lo < j <= hi} (|beta_j| pi^2 + |alpha_j| tau^2) m^j: the omitted terms with their parts' sizes."""
    return sum((b + a * tau**2) * m**j for j, (b, a) in enumerate(_LANDAU_PARTS) if lo < j <= hi)


def _landau_series(order):
    nxt = {2: 3, 3: 4, 4: 6}.get(order)

    def run(dom):
        m, _, tau = _landau_args(dom)
        if m is None or np.max(m) > _LANDAU_M_MAX:  # small m given as m, m <= 0.2 (terms fall by m)
            return None
        lo = getattr(limits_f64, f"landau_energy_series_m{order}")(m, tau)
        if nxt is not None:  # the next truncation minus this one, each coefficient's two parts in modulus
            omitted = _landau_bound(m, tau, order, nxt)
        else:  # no next truncation: the first omitted term is bounded by the last kept one's parts, times m
            b, a = _LANDAU_PARTS[order]
            omitted = (b + a * tau**2) * m ** (order + 1)
        rounding = 16 * EPS * _landau_bound(m, tau, -1, order)  # Horner and the tau^2 in each coefficient
        return lo, _rel_of_abs(lo, 2.0 / (1 - m) * omitted + rounding)

    return run


def _landau_f64(dom):
    m, m1, tau = _landau_args(dom)
    v = limits_f64.landau_energy_of_m(m, tau, m1=m1)
    mm, mm1 = checked_parameter(m, m1, open_zero=True)
    _, size = _landau_terms(mm, tau, scipy.special.ellipkm1(mm1), scipy.special.elliprd(0, mm1, 1))
    # |error| <= 4 eps size (tests/tolerances.py ("Delta G", "landau", "generated"): 4 eps kappa; with this
    # kappa measured 1.27 eps kappa at worst over 6000 log-uniform samples, m or m1 down to 1e-8, 1e-15), so
    # relative to |Delta G| >= |v| - 4 eps size: 4 eps kappa / (1 - 4 eps kappa), kappa = size/|v|
    return v, _rel_of_abs(v, 4 * EPS * size)


def _landau_mp_point(m, m1, tau):
    """Delta G at the ambient precision by the generated formula (:func:`_landau_terms`), mpmath K and R_D."""
    tau = mpmath.mpf(tau)
    if m1 is None:
        m = mpmath.mpf(m)
        m1 = 1 - m  # rounded: K(m) and R_D(0, m1, 1) are well conditioned in m1 near 1
        K = mpmath.ellipk(m)
    else:
        m1 = mpmath.mpf(m1)
        m = 1 - m1
        K = mpmath_ellipk(m1=m1)  # from the exact complement
    return _landau_terms(m, tau, K, mpmath.elliprd(0, m1, 1))


def _extra_digits(kappa):
    """Decimal digits a condition number costs (0 when it is unknown)."""
    return math.ceil(math.log10(kappa)) if math.isfinite(kappa) and kappa > 1 else 0


def _mp_conditioned(points, fn, dps, kappa0):
    """Evaluate ``fn(*point) -> (value, size)`` at ``dps`` digits plus those the condition number costs.

    kappa = size/|value| is the condition number of the evaluation; the digits
    start from the float64 estimate ``kappa0`` and are raised while the
    mpmath value shows a larger one (a value lost to cancellation is rounding
    noise, whose kappa is ~ 10^digits: the digits at least double each time).
    Error model: a few ulp of the working precision times kappa, estimated as
    ``10^(3 - digits) kappa``; inf where 2000 more digits do not settle it.
    """
    vals, worst = [], 0.0
    for pt, k0 in zip(points, kappa0):
        extra, est = _extra_digits(float(k0)), math.inf
        while True:
            with mpmath.workdps(dps + extra):
                v, size = fn(*pt)
                kap = float(size / abs(v)) if v != 0 else math.inf
            need = _extra_digits(kap)
            if not math.isfinite(kap):
                break
            if need <= extra:
                est = 10.0 ** (3 - dps - extra + math.log10(max(kap, 1.0)))  # in one power: 10^-extra underflows
                break
            if need > 2000:
                break
            extra = max(need, 2 * extra)
        vals.append(v)
        worst = max(worst, est)
    return np.array(vals, dtype=object), worst


def _landau_mp(dps):
    def run(dom):
        m, m1, tau = _landau_args(dom)
        with np.errstate(all="ignore"):
            v = limits_f64.landau_energy_of_m(m, tau, m1=m1)
            mm, mm1 = checked_parameter(m, m1, open_zero=True)
            size = _landau_terms(mm, tau, scipy.special.ellipkm1(mm1), scipy.special.elliprd(0, mm1, 1))[1]
            kappa0 = np.where(np.abs(v) > 0, size / np.abs(v), np.inf)
        par = (m1 if m is None else m).ravel()
        pts = [(None, x, t) if m is None else (x, None, t) for x, t in zip(par, tau.ravel())]
        return _mp_conditioned(pts, _landau_mp_point, dps, kappa0.ravel())

    return run


# --------------------------------------------------------------------------- fold P(Delta)
_WEAK_T_MAX = 0.05


def check_fold_length(L, name="L", scale=1.0):
    """Raise ``ValueError`` unless every ``L`` is N pi with N odd: the sheets the multiple-scale fold holds for.

    The fold branch of Sec. IV (asymptotics.fold) is built on h = eps cos(s)
    H_1(eps s) with a symmetric envelope, on a commensurate sheet L = N pi
    with N odd.  ``name`` and ``scale`` let a caller name its own argument
    (``L_over_lambda``, ``scale = 2 pi``: L_over_lambda = N/2).  Relative
    tolerance 1e-12 on L/pi, as :func:`asymptotics._validate.check_commensurate`.
    """
    x = np.atleast_1d(np.asarray(L, dtype=float)) * scale / math.pi
    N = np.round(x)
    bad = (N < 1) | (np.abs(x - N) > 1e-12 * np.maximum(1.0, x)) | (N % 2 == 0)
    if np.any(bad):
        v = np.atleast_1d(np.asarray(L, dtype=float)).ravel()[np.flatnonzero(bad.ravel())[0]]
        what = "N/2 with N odd (L = N pi" if scale != 1.0 else "N pi with N odd (a commensurate sheet"
        raise ValueError(f"{name} must be {what}, N >= 1: the multiple-scale fold branch holds there), "
                         f"got {name} = {fmt(v)}" + (f" (L/pi = {fmt(v / math.pi)})" if scale == 1.0 else ""))


def _fold_delta_args(dom):
    """``(Delta, L)`` as broadcast float64 arrays, Delta in [Delta_F, L), Delta_F = 4 pi^2/L, L = N pi, N odd."""
    L = checked("L", _as(dom, "L"), 0.0, None, lo_open=True)
    check_fold_length(L)
    D, L = np.broadcast_arrays(checked("Delta", _as(dom, "Delta")), L)
    check_delta_fold(D, L, 4 * np.pi**2 / L)
    return D, L


def _weak_series(order):
    def run(dom):
        D, L = _fold_delta_args(dom)
        t = L * (D - 4 * np.pi**2 / L) / np.pi**2
        if np.max(t) > _WEAK_T_MAX:
            return None
        lo = getattr(series_f64, f"fold_P_of_delta_series_t{order}")(D, L)
        hi = getattr(series_f64, f"fold_P_of_delta_series_t{order + 1}")(D, L)
        # p(t) = 8 + 6 t + (3/8) t^2 + (3/128) t^3 + 0 t^4 - (9/65536) t^5 ..., |c_j| < 0.15^j beyond
        # (radius ~ 7): on t <= 0.05 the tail is below 1.01 of its first term, 2 leaves margin.  Measured
        # against the mpmath inversion (400 points, t in [1e-8, 0.05], L/lambda in [2, 1e4]): the error is at
        # most 1.0031 (t^1), 1.0003 (t^2) times the next truncation minus this one.  Rounding: 8 eps of P and
        # the absolute error of t (4 eps) times dP/dt = 6 pi^2/L^2 (64 eps pi^2/L^2 with margin).
        est = _rel_step(lo, hi, 2.0) + 8 * EPS + float(np.max(64 * EPS * np.pi**2 / L**2 / np.abs(lo)))
        return lo, est

    return run


def _fold_P_delta_cond(D, L, m, m1, P):
    """kappa_P + |d log P/d log x| + |d log P/d log Delta| on the fold branch (float64, per point).

    ``kappa_P = (2 + |2 - P|)/|P|`` is the condition number of the formula
    ``P = 2 + 16 (m - 2) K^2/L^2``; ``x`` is the accurate one of ``m`` (below
    1/2) and ``m1``.  With ``dK/dm = R_D(0, 1, m1)/6`` and
    ``dE/dm = -R_D(0, m1, 1)/6`` (DLMF 19.4.1, 19.25.1):
    ``dP/dm = (16 K/L^2)(K - (2 - m) R_D(0, 1, m1)/3)`` and
    ``dDelta/dm = (8/(3 L))(E R_D(0, 1, m1) - K R_D(0, m1, 1))``; both vanish
    at m = 0, where (m < 1e-3) ``dP/dDelta = -(6 + (3/4) t + ...)/L`` of the
    weak series is bounded by ``-(6 + t)/L``.  Where m1 underflows (m1 <
    1e-290, Delta L/16 > 330) ``P = 2 - Delta^2/16`` to within m1 log(1/m1)
    (DLMF 19.12.1-2) and ``dP/dDelta = -Delta/8``.
    """
    D, L, m, m1, P = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (D, L, m, m1, P)))
    big = m1 < 1e-290
    ms, m1s = np.where(big, 0.5, m), np.where(big, 0.5, m1)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        aP = np.abs(P)
        kP = (2 + np.abs(2 - P)) / aP
        K = scipy.special.ellipkm1(m1s)
        rd1, rd2 = scipy.special.elliprd(0, m1s, 1), scipy.special.elliprd(0, 1, m1s)
        E = K - ms * rd1 / 3
        dPdm = 16 * K / L**2 * (K - (2 - ms) * rd2 / 3)
        dDdm = 8 / (3 * L) * (E * rd2 - K * rd1)
        t = np.abs(L * (D - 4 * np.pi**2 / L) / np.pi**2)
        dPdD = np.where(ms < 1e-3, -(6 + t) / L, dPdm / dDdm)
        cx = np.abs(np.where(ms < 0.5, ms, m1s) * dPdm) / aP
        cD = np.abs(D * dPdD) / aP
        cx = np.where(big, 0.0, cx)
        cD = np.where(big, D**2 / 8 / aP, cD)
        out = kP + cx + cD
    return np.where(np.isfinite(out), out, np.inf)


def _fold_P_delta_f64(D, L):
    """P(Delta) in float64: fold_m_m1_of_delta then fold_P_of_m; 2 - Delta^2/16 where m1 underflows."""
    m, m1 = fold_f64.fold_m_m1_of_delta(D, L)  # m = 0 at (a rounded) Delta_F
    big = m1 < 1e-290  # Delta L/16 > 330: m1 log(1/m1) below 1e-287 (DLMF 19.12.1-2)
    P = fold_f64.fold_P_of_m(m, L, m1=np.where(big, 0.5, m1))
    return np.where(big, 2 - D**2 / 16, P), m, m1


def _weak_f64(dom):
    D, L = _fold_delta_args(dom)
    P, m, m1 = _fold_P_delta_f64(D, L)
    # inversion: x (m or m1) within 8 eps (1 + kappa_x) (tests/tolerances.py ("fold m(Delta)", ...)), kappa_x =
    # |d log x/d log Delta|; the formula for P: 4 eps kappa_P (("fold P", ...)).  Propagated, with
    # |d log P/d log x| kappa_x = |d log P/d log Delta|: 8 eps (kappa_P + |d log P/d log x| + |d log P/d log Delta|)
    # (measured: at most 0.98 eps times the bracket, 1500 points over the branch, L/lambda in [2, 1e4])
    return P, float(F64_REL * np.max(_fold_P_delta_cond(D, L, m, m1, P)))


def _weak_mp_point(D, L):
    """P(Delta) at the ambient precision with its condition (as ``(P, cond |P|)`` for :func:`_mp_conditioned`)."""
    Dm, Lm = mpmath.mpf(D), mpmath.mpf(L)
    tau = Dm * Lm / 16
    if tau > 40:
        # E K = tau with m1 ~ 16 exp(-2 tau): (2 - P)/(Delta^2/16) = (2 - m)/E^2 = 1 + O(m1 log(4/k')), below
        # 20 exp(-2 tau) (tau + 3) (DLMF 19.12.1-2); used where that (times 2/|P|) is below the working
        # precision (fold_mp's K(1 - m1) would need log2(1/m1) ~ 2.9 tau more bits)
        P = 2 - Dm**2 / 16
        if P != 0 and 20 * mpmath.exp(-2 * tau) * (tau + 3) * (2 + abs(2 - P)) / abs(P) < mpmath.eps / 1000:
            return P, float(_fold_P_delta_cond(D, L, 1.0, 0.0, float(P))[()]) * abs(P)
    m, m1 = fold_mp.fold_m_m1_of_delta(Dm, Lm)  # m = 0 at (a rounded) Delta_F
    P = fold_mp.fold_P_of_m(m, Lm) if m < 0.5 else fold_mp.fold_P_of_m(None, Lm, m1=m1)
    cond = _fold_P_delta_cond(D, L, float(m), float(m1), float(P))[()]
    return P, float(cond) * abs(P)


def _weak_mp(dps):
    def run(dom):
        D, L = _fold_delta_args(dom)
        P, m, m1 = _fold_P_delta_f64(D, L)
        kappa0 = _fold_P_delta_cond(D, L, m, m1, P)
        return _mp_conditioned(list(zip(D.ravel(), L.ravel())), _weak_mp_point, dps, kappa0.ravel())

    return run


_MP_DIGITS = (20, 30, 50, 100)

QUANTITIES = {
    "periodic Delta/L(k)": [(f"series k^{o}", _dl_series(o)) for o in (2, 4, 6, 8)]
    + [("generated float64", _dl_f64)] + [(f"mpmath {d} digits", _dl_mp(d)) for d in _MP_DIGITS],
    "periodic P(Delta/L)": [(f"series delta^{o}", _pd_series(o)) for o in (1, 2, 3, 4, 5, 6, 7)]
    + [("generated float64", _pd_f64)] + [(f"mpmath {d} digits", _pd_mp(d)) for d in _MP_DIGITS],
    "fold P(m)": [(f"series m^{o}", _fold_series(o, "P")) for o in (2, 3, 4, 6)]
    + [("generated float64", _fold_f64("P"))] + [(f"mpmath {d} digits", _fold_mp(d, "P")) for d in _MP_DIGITS],
    "fold Delta(m)": [(f"series m^{o}", _fold_series(o, "Delta")) for o in (2, 3, 4, 6)]
    + [("generated float64", _fold_f64("Delta"))] + [(f"mpmath {d} digits", _fold_mp(d, "Delta")) for d in _MP_DIGITS],
    "Landau Delta G(m, tau)": [(f"series m^{o}", _landau_series(o)) for o in _LANDAU_ORDERS]
    + [("generated float64", _landau_f64)] + [(f"mpmath {d} digits", _landau_mp(d)) for d in _MP_DIGITS],
    "fold P(Delta)": [(f"series t^{o}", _weak_series(o)) for o in (1, 2)]
    + [("generated float64", _weak_f64)] + [(f"mpmath {d} digits", _weak_mp(d)) for d in _MP_DIGITS],
}


#: The keys each quantity's domain takes: (required, one of, optional).
DOMAIN_KEYS = {
    "periodic Delta/L(k)": (("k",), (), ()),
    "periodic P(Delta/L)": (("delta",), (), ("L",)),
    "fold P(m)": (("L",), ("m", "m1"), ()),
    "fold Delta(m)": (("L",), ("m", "m1"), ()),
    "Landau Delta G(m, tau)": (("tau",), ("m", "m1"), ()),
    "fold P(Delta)": (("Delta", "L"), (), ()),
}


def _check_domain(quantity, domain):
    if not isinstance(domain, dict):
        raise ValueError(f"domain must be a dict of arrays keyed by the quantity's arguments, got {type(domain).__name__}")
    req, one_of, opt = DOMAIN_KEYS[quantity]
    valid = list(req) + list(one_of) + list(opt)
    desc = " and ".join(f"{k!r}" for k in req) + (f" and one of {list(one_of)}" if one_of else "") + (
        f" (optional {list(opt)})" if opt else "")
    for key in domain:
        if key not in valid:
            raise ValueError(f"domain key {key!r} is not taken by {quantity!r}: its keys are {valid} ({desc})")
    missing = [k for k in req if k not in domain]
    if missing or (one_of and sum(k in domain for k in one_of) != 1):
        raise ValueError(f"the domain of {quantity!r} must hold {desc}, got keys {sorted(domain)}")


def dispatch(quantity: str, domain: dict, rtol: float) -> Choice:
    """Evaluate ``quantity`` on ``domain`` with the cheapest method whose error estimate is <= ``rtol``.

    Parameters
    ----------
    quantity : str
        A key of :data:`QUANTITIES`.
    domain : dict
        Arrays of inputs, keyed by the quantity's argument names.
    rtol : float
        Requested relative tolerance, > 0.

    Returns
    -------
    Choice
        ``values`` (float64 array, or an object array of mpmath numbers when
        the tolerance is below what float64 can hold or a value lies outside
        the normal float64 range), ``method`` and its ``error_estimate``
        (relative, max over the domain).

    Raises
    ------
    ValueError
        For an unknown quantity, a tolerance that is not a finite number > 0,
        input outside the quantity's domain (naming the parameter and its
        range), or a tolerance no method reaches.

    Examples
    --------
    >>> c = dispatch("periodic Delta/L(k)", {"k": [1e-4, 1e-3]}, 1e-10)
    >>> c.method
    'series k^4'
    """
    if not isinstance(quantity, str) or quantity not in QUANTITIES:
        raise ValueError(f"quantity must be one of {sorted(QUANTITIES)}, got {quantity!r}")
    if isinstance(rtol, (bool, np.bool_)) or not isinstance(rtol, (int, float, np.integer, np.floating)) or not (
            rtol > 0 and math.isfinite(rtol)):
        raise ValueError(f"rtol must be a finite number > 0, got {fmt(rtol)}")
    _check_domain(quantity, domain)
    for name, method in QUANTITIES[quantity]:
        res = method(domain)
        if res is None:
            continue
        vals, est = res
        if est <= rtol:
            if vals.dtype == object and rtol >= 4 * EPS:
                f = np.array([float(v) for v in vals])
                # kept as mpmath numbers where float64 would overflow or lose digits to underflow
                if all(math.isfinite(x) and (x == 0) == (v == 0) and (x == 0 or abs(x) >= _TINY * EPS)
                       for x, v in zip(f, vals)):
                    vals = f
            return Choice(vals, name, est)
    raise ValueError(f"no method reaches rtol = {fmt(rtol)} for {quantity!r}")
