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
  the small-Delta/L series on ``Delta/L <= 1/9``, plus the float64 rounding
  of the sum;
* the generated float64 code of :mod:`asymptotics._generated`, whose
  estimate is the tolerance-table bound (8 eps) times the condition number
  of the quantity, computed from the float64 value itself (for the fold load
  kappa = |4 - P|/|P|, the size of its two terms over their sum);
* the generated mpmath code at ``dps`` digits, ``dps`` raised by the digits
  the condition number costs, estimate ``10^(3 - dps)``.

Quantities (each says whether it takes the modulus k or the parameter m):

==============================  =============================================
``"periodic Delta/L(k)"``        domain ``{"k": ...}``, modulus k in [0, 1)
``"periodic P(Delta/L)"``        domain ``{"delta": ...}``, delta = Delta/L in
                                 [0, 1/9], L = N pi (the commensurate load)
``"fold P(m)"``                  domain ``{"m": ..., "L": ...}``, parameter m
                                 in [0, 1) (or ``"m1"`` instead of ``"m"``)
``"fold Delta(m)"``              the same domain, Delta = 16 E K/L
==============================  =============================================

Examples
--------
>>> c = dispatch("fold P(m)", {"m": [1e-6, 1e-4], "L": 100.0}, 1e-12)
>>> c.method
'series m^2'
>>> dispatch("fold P(m)", {"m1": [1e-9], "L": 100.0}, 1e-12).method
'generated float64'
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mpmath
import numpy as np

from asymptotics._generated import fold_f64, fold_mp, periodic_f64, periodic_mp, series_f64

__all__ = ["Choice", "QUANTITIES", "dispatch"]

EPS = float(np.finfo(float).eps)
# Generated float64 code: the tolerance table's bounds are 5-8 eps (tests/tolerances.py, "generated").
F64_REL = 8 * EPS


@dataclass
class Choice:
    """The values, the method that produced them and its relative error estimate."""

    values: np.ndarray
    method: str
    error_estimate: float


def _as(domain, name):
    return np.atleast_1d(np.asarray(domain[name], dtype=float))


def _rel_step(lo, hi, factor):
    """factor * |hi - lo| / |lo|, the first omitted term's bound, plus the rounding of the sum."""
    den = np.where(lo == 0, 1.0, np.abs(lo))
    return float(np.max(factor * np.abs(hi - lo) / den)) + 4 * EPS


# --------------------------------------------------------------------------- periodic Delta/L(k)
def _dl_series(order):
    def run(dom):
        k = _as(dom, "k")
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


def _pd_series(order):
    def run(dom):
        t = _as(dom, "delta")
        if np.max(t) > 1 / 9:
            return None
        lo = getattr(series_f64, f"periodic_P_commensurate_series_delta{order}")(t)
        hi = getattr(series_f64, f"periodic_P_commensurate_series_delta{order + 1}")(t)
        # the coefficients of P(delta) fall (2, -2, 3/2, 5/32, 95/1024, ...): on delta <= 1/9 each term is
        # below a quarter of the previous one, so the tail is below 4/3 of its first term; 4 leaves margin
        return lo, _rel_step(lo, hi, 4.0)

    return run


def _pd_f64(dom):
    t = _as(dom, "delta")
    k = periodic_f64.periodic_k_of_delta(t * L_COMM, L_COMM)
    return periodic_f64.periodic_P_commensurate_of_k(k, L_COMM), F64_REL


def _pd_mp(dps):
    def run(dom):
        out = []
        with mpmath.workdps(dps):
            Lc = 7 * mpmath.pi
            for t in _as(dom, "delta"):
                k = periodic_mp.periodic_k_of_delta(mpmath.mpf(t) * Lc, Lc)
                out.append(periodic_mp.periodic_P_commensurate_of_k(k, Lc))
        return np.array(out, dtype=object), 10.0 ** (3 - dps)

    return run


# --------------------------------------------------------------------------- fold P(m), Delta(m)
def _fold_args(dom):
    L = _as(dom, "L")
    if "m1" in dom:
        return {"m": None, "L": L, "m1": _as(dom, "m1")}
    return {"m": _as(dom, "m"), "L": L}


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
}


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
        the tolerance is below what float64 can hold), ``method`` and its
        ``error_estimate`` (relative, max over the domain).

    Raises
    ------
    ValueError
        For an unknown quantity, a tolerance that is not a finite number > 0,
        input outside the quantity's domain (from the generated code), or a
        tolerance no method reaches.

    Examples
    --------
    >>> c = dispatch("periodic Delta/L(k)", {"k": [1e-4, 1e-3]}, 1e-10)
    >>> c.method
    'series k^4'
    """
    if quantity not in QUANTITIES:
        raise ValueError(f"quantity must be one of {sorted(QUANTITIES)}, got {quantity!r}")
    if not (rtol > 0 and math.isfinite(rtol)):
        raise ValueError(f"rtol must be a finite number > 0, got {rtol!r}")
    for name, method in QUANTITIES[quantity]:
        res = method(domain)
        if res is None:
            continue
        vals, est = res
        if est <= rtol:
            if vals.dtype == object and rtol >= 4 * EPS:
                vals = np.array([float(v) for v in vals])
            return Choice(vals, name, est)
    raise ValueError(f"no method reaches rtol = {rtol!r} for {quantity!r}")
