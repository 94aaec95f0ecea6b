r"""The float64 kernels of the rewrites: the Newton and table inversions and K - pi/2.

The numeric half of stage 6 (:mod:`asymptotics.rewrites` holds the symbolic
half and re-exports these names).  It imports NumPy, SciPy and the float64
layer only, never SymPy, because every generated float64 module of
:mod:`asymptotics._generated` calls it: importing a generated module then costs
no SymPy import.  Each kernel takes validated float64 arrays (the generated
public functions validate) and states its accuracy.

Conventions: the PARAMETER ``m = k**2`` and its complement ``m1 = 1 - m``
(passed exactly, never formed as ``1 - m`` near m = 1); ``t = Delta/L`` on the
periodic branch; ``tau = E K = Delta L/16`` and ``y = -log(m1)`` on the fold
branch.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import special as sc

__all__ = [
    "ellipk_excess_f64",
    "newton_periodic_m",
    "newton_fold_y",
    "fold_y_of_tau",
    "fold_m_m1_of_tau",
    "PERIODIC_NEWTON_C",
    "FOLD_DPRIME_SERIES",
    "FOLD_NEWTON_C_REL",
    "FOLD_LARGE_TAU",
    "FOLD_INVERSE_S",
    "FOLD_INVERSE_PIECES",
    "FOLD_INVERSE_DEGREE",
    "landau_w_q",
    "LANDAU_W_NEAR_ONE",
]


def ellipk_excess_f64(m, m1=None):
    """K(m) - pi/2 in float64 by the positive-term AGM sum (see :class:`asymptotics.rewrites.ellipk_excess`).

    ``m1`` (the complement) takes precedence when given.  Relative accuracy a
    few ulp for all m in [0, 1).

    Examples
    --------
    >>> abs(float(ellipk_excess_f64(1e-20)) / (3.141592653589793 / 8 * 1e-20) - 1) < 1e-15
    True
    """
    m = np.asarray(m, dtype=float)
    m1 = (1.0 - m) if m1 is None else np.asarray(m1, dtype=float)
    kp = np.sqrt(m1)
    a = np.ones(np.broadcast(m, m1).shape)
    b = kp * a
    c = m / (2.0 * (1.0 + kp))  # (1 - k')/2 without the subtraction
    total = c.copy()
    # The c_j fall quadratically; 60 steps reach m1 = 5e-324 (log2 log(1/m1) + 6).
    for _ in range(60):
        a, b = 0.5 * (a + b), np.sqrt(a * b)
        c = c * c / (2.0 * (a + b))  # c_{j+1} = c_j^2/(2 (a_j + b_j)), from a_j^2 - b_j^2 = c_j^2
        total = total + c
        if np.all(c <= 1e-17 * total):
            break
    return (math.pi / 2) * total / a


_EPS = np.finfo(float).eps


def _periodic_t_dt(m, m1):
    """t = Delta/L = 2 m R_D/(3K) and dt/dm (:func:`asymptotics.rewrites.periodic_dtdm`), one R_D and one K per call.

    ``E = K - (m/3) R_D`` (DLMF 19.25.1) enters only the derivative, where
    the subtraction costs at most a factor 2 in relative accuracy (m <= 0.83
    on the periodic branch), which a Newton step does not feel.
    """
    Kv = sc.ellipkm1(m1)
    rd = sc.elliprd(0.0, m1, 1.0)
    Ev = Kv - m * rd / 3.0
    return 2.0 * m * rd / (3.0 * Kv), (m * m1 * rd * rd / 9.0 + Ev * Ev) / (m1 * Kv * Kv)


def newton_periodic_m(t, m0):
    """Solve 2 (1 - E/K)(m) = t for m by Newton's method from the start ``m0``.

    Parameters
    ----------
    t : ndarray
        Delta/L in [0, 1), where m stays below 0.83 (so m1 = 1 - m is exact
        enough: no cancellation).  Already validated (a kernel).
    m0 : ndarray
        Start, normally the series k^2(Delta/L) of
        :func:`asymptotics.rewrites.periodic_series_in_delta`; safeguarded by bisection on [0, 1).

    Returns
    -------
    ndarray
        m = k^2; the residual is R_D-form (relative accuracy kept as t -> 0)
        and the derivative :func:`asymptotics.rewrites.periodic_dtdm` has positive terms only.
    """
    t = np.asarray(t, dtype=float)
    m = np.clip(np.asarray(m0, dtype=float) + 0 * t, 0.0, 0.99)
    lo, hi = np.zeros_like(m), np.ones_like(m)
    for _ in range(80):
        tv, d = _periodic_t_dt(m, 1.0 - m)
        f = tv - t
        lo = np.where(f < 0, np.maximum(lo, m), lo)
        hi = np.where(f > 0, np.minimum(hi, m), hi)
        step = f / d
        new = m - step
        bisect = (new <= lo) | (new >= hi)
        new = np.where(bisect, 0.5 * (lo + hi), new)
        # converged: a Newton step whose successor would be below eps/8 (the error after a Newton step is
        # (t''/(2 t')) step^2, and |t''/(2 t')| <= PERIODIC_NEWTON_C), or the step or the residual is at
        # rounding level; the first saves the confirming evaluation when the series start is close.
        done = ((PERIODIC_NEWTON_C * step * step <= 0.125 * _EPS * np.abs(new)) & ~bisect) \
            | (np.abs(step) <= 2 * _EPS * np.abs(new)) | (np.abs(f) <= _EPS * t)
        m = np.where(t == 0, 0.0, new)
        if np.all(done | (t == 0)):
            break
    return m


#: Bound of |t''(m)/(2 t'(m))| for t = Delta/L = 2 (1 - E/K) on the periodic branch's range m in [0, 0.84]
#: (t < 1 needs m < 0.83): it grows with m, to 1.2598 at m = 0.84 (1/8 at m -> 0), by 30-digit
#: differentiation with mpmath, recomputed in tests/test_codegen.py; 3 leaves a factor 2.4.
PERIODIC_NEWTON_C = 3.0


#: d(Delta L/pi^2)/dm through m^3, from the series Delta L/pi^2 = 4 + m^2/8 + m^3/8 + 231 m^4/2048 + ...
#: of asymptotics.fold.weak_series (Eq. expansion-delta-loc; tested equal in tests/test_codegen.py)
FOLD_DPRIME_SERIES = (0.0, 1 / 4, 3 / 8, 231 / 512)


def _fold_tau_dtau(m, m1):
    """tau = E K and d tau/dy = m1 d(E K)/dm, y = -log(m1), with one K and one E (no R_D).

    ``d(E K)/dm = (E^2 - m1 K^2)/(2 m m1)`` (DLMF 19.4.1), so
    ``d tau/dy = (E^2 - m1 K^2)/(2m)``; the difference cancels like 16 eps/m^2
    relative (E^2 - m1 K^2 ~ pi^2 m^2/32), harmless for a Newton derivative
    down to m = 1e-3 (3.5e-9); below, ``m1 (pi^2/16) d'(m)`` from the small-m
    series :data:`FOLD_DPRIME_SERIES` (relative error ~ m^3).  The residual
    E K - tau is evaluated exactly as it stands, so the root is unaffected.
    """
    from .numeric import ellipe_kernel

    Kv = sc.ellipkm1(m1)
    Ev = ellipe_kernel(m, m1, Kv)
    c1, c2, c3 = FOLD_DPRIME_SERIES[1:]
    series = m1 * (math.pi**2 / 16) * (m * (c1 + m * (c2 + m * c3)))
    exact = (Ev * Ev - m1 * Kv * Kv) / (2.0 * np.maximum(m, 1e-3))
    return Ev * Kv, np.where(m < 1e-3, series, exact)


#: sup over y > 0 of y |tau''(y)| / (2 tau'(y)) for tau = E K, m1 = exp(-y): 1/2 as y -> 0 (0.47 at y = 1,
#: 0.30 at 3, 0.006 at 10), by 60-digit differentiation with mpmath, recomputed in tests/test_codegen.py;
#: 1 leaves a factor 2.  The error after a Newton step in y is (tau''/(2 tau')) step^2 <= FOLD_NEWTON_C_REL step^2 / y.
FOLD_NEWTON_C_REL = 1.0

#: From tau = 12 on, the large-tau expansion of :func:`fold_y_of_tau` is y to rounding: the terms it neglects
#: are O(m1^2 Lambda^2) with m1 = 16 exp(-2 tau) < 6e-10, i.e. below 1e-17 relative in y; measured against
#: mpmath (K, E from the exact complement) on 300 points of tau in [11, 14] and 400 in [9, 40]: within
#: 0.58 eps of the root for tau >= 11 (tests/test_codegen.py checks it).  Below tau = 12, the piecewise
#: polynomial of :func:`asymptotics.rewrites.fold_inverse_table`.
FOLD_LARGE_TAU = 12.0
#: The piecewise polynomial of the fold inversion covers s = sqrt(t) in [0, FOLD_INVERSE_S], t = 16 tau/pi^2 - 4
#: (s = 3.9306 at tau = FOLD_LARGE_TAU), in FOLD_INVERSE_PIECES equal pieces of FOLD_INVERSE_DEGREE.
FOLD_INVERSE_S = 3.94
FOLD_INVERSE_PIECES = 4
FOLD_INVERSE_DEGREE = 18


def _fold_table_eval(sv, table, S):
    """y = s p(u) from the piecewise polynomial ``table`` on s in [0, S] (Horner in place, one pass per piece)."""
    npieces = len(table)
    idx = (sv * (npieces / S)).astype(np.int32)  # sv <= 3.94 here; int32 casts 9x faster than intp
    np.minimum(idx, npieces - 1, out=idx)
    lo, hi = (int(idx.min()), int(idx.max())) if idx.size else (0, -1)
    y = np.empty_like(sv)
    for p in range(lo, hi + 1):
        coeffs = table[p]
        sel = slice(None) if lo == hi else np.flatnonzero(idx == p)
        u = sv[sel] * (2 * npieces / S)
        u -= 2 * p + 1
        acc = u * coeffs[-1]  # Horner, in place
        acc += coeffs[-2]
        for a in coeffs[-3::-1]:
            acc *= u
            acc += a
        y[sel] = acc
    y *= sv
    return y


def _fold_large_tau(tau):
    """y from two fixed-point passes of tau = Lambda + m1 g(Lambda) (see :func:`fold_y_of_tau`)."""
    lam = tau
    for _ in range(2):
        lam = tau - 16.0 * np.exp(-2.0 * lam) * ((lam - 1.0) / 4.0 + lam * (lam - 0.5) / 2.0)
    return 2.0 * (lam - math.log(4.0))


def fold_y_of_tau(tau, t, table, S=FOLD_INVERSE_S):
    """y = -log(m1) with E(m) K(m) = tau, to rounding, without iteration.

    Below ``tau = FOLD_LARGE_TAU``: the piecewise polynomial ``table``
    (:func:`asymptotics.rewrites.fold_inverse_table`) in ``s = sqrt(t)``, times s; ``y = 0``
    where ``t <= 0`` (Delta at Delta_F, or below it by rounding).  From
    there to tau = 40: ``tau = Lambda + m1 g(Lambda)``, ``Lambda =
    log(4/k')``, ``g = (Lambda - 1)/4 + Lambda (Lambda - 1/2)/2`` (K and E
    to first order in m1, DLMF 19.12.1), ``m1 = 16 exp(-2 Lambda)``, solved
    by two fixed-point passes from ``Lambda = tau``; ``y = 2 (Lambda - log
    4)``.  Above tau = 40, ``y = 2 (tau - log 4)``: E = 1 and K = log(4/k')
    to within m1 log(m1) ~ 1e-33, exact in float64 (this also covers m1
    below the underflow threshold, tau > 372).  Also a start for
    :func:`newton_fold_y`.

    Parameters
    ----------
    tau : ndarray
        Delta L/16.  Already validated (a kernel).
    t : ndarray
        ``16 tau/pi^2 - 4 = L (Delta - Delta_F)/pi^2``, computed from Delta
        (relative accuracy kept near Delta_F).
    table : tuple
        :func:`asymptotics.rewrites.fold_inverse_table` (the generated code passes it as a literal).
    """
    tau, t = np.asarray(tau, dtype=float), np.asarray(t, dtype=float)
    if tau.shape != t.shape:
        tau, t = np.broadcast_arrays(tau, t)
    shape, tau, t = tau.shape, tau.ravel(), t.ravel()
    near = tau < FOLD_LARGE_TAU
    if near.all():  # no gather and scatter when every element is in one range
        return _fold_table_eval(np.sqrt(np.maximum(t, 0.0)), table, S).reshape(shape)
    y = tau - math.log(4.0)
    y *= 2.0  # tau > 40; the other two ranges are overwritten
    inn = np.flatnonzero(near)
    if inn.size:
        y[inn] = _fold_table_eval(np.sqrt(np.maximum(t[inn], 0.0)), table, S)
    mid = np.flatnonzero(~near & (tau <= 40.0))
    if mid.size:
        y[mid] = _fold_large_tau(tau[mid])
    return y.reshape(shape)


def _fold_newton_core(ta, ya):
    """Newton in y on flat arrays with pi^2/4 < tau <= 40; returns y (see :func:`newton_fold_y`)."""
    out = np.empty_like(ya)
    act = np.arange(ya.size)
    lo, hi = np.zeros_like(ta), 2.0 * ta + 2.0
    ya = np.clip(ya, lo, hi)
    # Round 1, unguarded (for a close start): keep a Newton step that stays inside the
    # bracket, moves y by less than y itself and is predicted final, or whose residual is at rounding level;
    # every other element goes through the safeguarded rounds below from its start.
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        tv, d = _fold_tau_dtau(-np.expm1(-ya), np.exp(-ya))
        f = tv - ta
        step = f / d
        new = ya - step
        floor = np.abs(f) <= 2 * _EPS * ta  # residual at rounding level: y itself is the answer
        ok = floor | ((np.abs(step) < ya) & (new < hi) & (FOLD_NEWTON_C_REL * step * step <= 0.125 * _EPS * new * new))
    if np.all(ok):
        return np.where(floor, ya, new)
    out[ok] = np.where(floor, ya, new)[ok]
    keep = ~ok
    act, ta, ya, lo, hi = act[keep], ta[keep], ya[keep], lo[keep], hi[keep]
    for _ in range(100):
        if act.size == 0:
            break
        tv, d = _fold_tau_dtau(-np.expm1(-ya), np.exp(-ya))
        f = tv - ta
        lo = np.where(f < 0, np.maximum(lo, ya), lo)
        hi = np.where(f > 0, np.minimum(hi, ya), hi)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = f / d
            new = ya - step
        bad = ~np.isfinite(new) | (new <= lo) | (new >= hi)
        new = np.where(bad, 0.5 * (lo + hi), new)
        # converged: a Newton step with predicted successor below eps/8 relative, or the step or the bracket
        # is at rounding level, or the residual is (near Delta_F, where d tau/dy -> 0, the residual reaches
        # its rounding floor 2 eps tau long before the step does)
        floor = np.abs(f) <= 2 * _EPS * ta
        with np.errstate(invalid="ignore"):
            done = ((FOLD_NEWTON_C_REL * step * step <= 0.125 * _EPS * new * new) & ~bad) \
                | (np.abs(new - ya) <= 4 * _EPS * np.abs(new)) | (hi - lo <= 4 * _EPS * hi) | floor
        new = np.where(floor, ya, new)  # at the residual's floor keep y (a bisection from there would move it)
        out[act[done]] = new[done]
        keep = ~done
        act, ta, ya, lo, hi = act[keep], ta[keep], new[keep], lo[keep], hi[keep]
    out[act] = ya  # not reached in practice (100 rounds)
    return out


def _fold_split(tau):
    """``(y, act)``: y set where tau > 40 (2 (tau - log 4)) or tau <= pi^2/4 (0), ``act`` the other indices.

    ``act`` is ``slice(None)`` when every element is in (pi^2/4, 40] (no gather and scatter then).
    """
    # Above tau = 40, E = 1 and K = log(4/k') to within m1 log(m1) ~ 1e-33 (DLMF 19.12.1), so
    # y = 2 (tau - log 4) exactly in float64; this also covers m1 below the underflow threshold
    # (tau > 372), where K(1 - m1) cannot be evaluated.  E K >= pi^2/4 = E K at y = 0: at (a rounded)
    # Delta_F the root is y = 0 exactly.
    inside = (tau > math.pi**2 / 4) & (tau <= 40.0)
    if inside.all():
        return np.empty_like(tau), slice(None)
    return np.where(tau > 40.0, 2.0 * (tau - math.log(4.0)), 0.0), np.flatnonzero(inside)


def newton_fold_y(tau, y0):
    """Solve E(m) K(m) = tau for y = -log(1 - m) by safeguarded Newton from ``y0``.

    Works in y so that m1 = exp(-y) is exact when m is within 1e-300 of 1;
    m = -expm1(-y).  The bracket is [0, 2 tau + 2] (E K = pi^2/4 at y = 0 and
    E K > y/2 for large y).  Each element stops at the first Newton step
    whose successor is predicted below eps/8 (``FOLD_NEWTON_C_REL``), or
    when its step, bracket or residual reaches rounding level; only the
    elements still running are evaluated in the next round.  Returns
    ``(m, m1)``.

    Parameters
    ----------
    tau : ndarray
        Delta L/16 >= pi^2/4 (at pi^2/4 and below, m = 0).  Already validated (a kernel).
    y0 : ndarray
        Start (e.g. :func:`fold_y_of_tau`, then one step only polishes).

    Returns
    -------
    (m, m1) : tuple of ndarray
        m1 underflows to 0 for tau > 372 (m within 1e-323 of 1).
    """
    tau_in = np.asarray(tau, dtype=float)
    y_full = np.asarray(y0, dtype=float) + 0 * tau_in
    shape = y_full.shape
    tau_f = np.broadcast_to(tau_in, shape).ravel()
    y, act = _fold_split(tau_f)
    y[act] = _fold_newton_core(tau_f[act], y_full.ravel()[act])
    y = y.reshape(shape)
    return -np.expm1(-y), np.exp(-y)


def fold_m_m1_of_tau(tau, t, table, S=FOLD_INVERSE_S):
    """``(m, m1)`` with E K = tau, from :func:`fold_y_of_tau` (no Newton step).

    The kernel of the generated ``fold_m_m1_of_delta`` (``tau = Delta L/16``,
    ``t = L (Delta - Delta_F)/pi^2``, ``table`` from
    :func:`asymptotics.rewrites.fold_inverse_table`).  ``m1 = exp(-y)`` and ``m = -expm1(-y)``.
    """
    y = fold_y_of_tau(tau, t, table, S)
    neg = np.negative(y, out=y)
    m1 = np.exp(neg)
    m = np.expm1(neg, out=neg)
    np.negative(m, out=m)  # m = -expm1(-y): relative accuracy at every m (m = 0 exactly at y = 0)
    return m[()], m1[()]


#: Below this complement the AGM tail of :func:`landau_w_q` cancels like K/4 (4.7 at m1 = 1e-15, 86 at 1e-300);
#: from 1e-2 down, w = (2 - m) E/K - 2 m1 has no cancellation ((2 - m) E/K >= 100 x 2 m1 there).
LANDAU_W_NEAR_ONE = 1e-2


def landau_w_q(m, m1):
    r"""``(K, w, q)`` with ``w = ((2 - m) E - 2 m1 K)/K`` and ``q = 9 m^2 - 12 w``, each without cancellation.

    The two combinations of K and E in the Landau energy (Eq. Landau,
    :func:`asymptotics.codegen.landau_closed_form`); both are O(m^2) as
    m -> 0, where the terms they are made of are O(1).  With the AGM
    ``a_0 = 1, b_0 = k' = sqrt(m1)``, ``c_1 = m/(2 (1 + k'))`` and
    ``c_{n+1} = c_n^2/(2 (a_{n+1} + b_{n+1}))``, ``K = pi/(2 a_N)`` and
    ``K - E = K sum_{n>=0} 2^(n-1) c_n^2`` (DLMF 19.8.6), so with the tail
    ``S = sum_{n>=2} 2^(n-1) c_n^2`` (positive terms)

    ``w = m^2 (1 + 4 k' + k'^2)/(4 (1 + k')^2) - (2 - m) S``,
    ``q = 6 m^2 (1 + k' + k'^2)/(1 + k')^2 + 12 (2 - m) S``:

    q is a sum of positive terms, and w loses only ``S (2 - m)/w`` (S is
    O(m^4); the loss grows like K/4 as m -> 1).  For ``m1 <
    LANDAU_W_NEAR_ONE``: ``w = (2 - m) E/K - 2 m1`` (E by
    :func:`asymptotics.numeric.ellipe_kernel`, K by ``ellipkm1``), which no
    longer cancels there, and ``q = 9 m^2 - 12 w`` (``12 w <= 12/K < 9
    m^2/2``).  Measured against 40-digit mpmath: w and q within 3 eps for
    m from 1e-12 to m1 = 1e-15 (``tests/test_generated_properties.py``
    checks the energy built from them).

    Examples
    --------
    >>> import numpy as np
    >>> K, w, q = landau_w_q(np.array(1e-8), np.array(1 - 1e-8))
    >>> round(float(w / 1e-16), 12), round(float(q / 1e-16), 12)  # 3 m^2/8 and 9 m^2/2 as m -> 0
    (0.375, 4.5)

    Parameters
    ----------
    m, m1 : ndarray
        The PARAMETER and its complement (validated, broadcast together; the
        smaller of the two exact, :func:`asymptotics._validate.checked_parameter`).
    """
    m, m1 = np.broadcast_arrays(np.asarray(m, dtype=float), np.asarray(m1, dtype=float))
    kp = np.sqrt(m1)
    a, b = np.ones_like(kp), kp
    c = m / (2.0 * (1.0 + kp))  # c_1 = (1 - k')/2 without the subtraction
    tail = np.zeros_like(kp)
    weight = 1.0
    far = m1 >= LANDAU_W_NEAR_ONE
    # c_n falls quadratically: 5 steps take c_n below 1e-17 for m1 >= 1e-2.  The stop is on c itself, not on
    # the tail's last term: a_n differs from the AGM by c_{n+1}, and K = pi/(2 a_n) needs it below eps.
    for _ in range(60):
        a, b = 0.5 * (a + b), np.sqrt(a * b)
        c = c * c / (2.0 * (a + b))  # c_{n+1} = c_n^2/(4 a_{n+1}), beside a_n: a_n - a_inf < c_{n+1}
        weight *= 2.0
        tail = tail + weight * c * c
        if np.all((c <= 1e-17 * a) | ~far):
            break
    K = (math.pi / 2) / a
    opk2 = (1.0 + kp) * (1.0 + kp)
    w = m * m * (1.0 + 4.0 * kp + m1) / (4.0 * opk2) - (2.0 - m) * tail
    q = 6.0 * m * m * (1.0 + kp + m1) / opk2 + 12.0 * (2.0 - m) * tail
    near = m1 < LANDAU_W_NEAR_ONE
    if near.any():
        from .numeric import ellipe_kernel

        Kn = sc.ellipkm1(m1[near])
        wn = (2.0 - m[near]) * ellipe_kernel(m[near], m1[near], Kn) / Kn - 2.0 * m1[near]
        K, w, q = (np.array(x, dtype=float) for x in (K, w, q))  # 0-d input: arrays, not NumPy scalars
        K[near], w[near], q[near] = Kn, wn, 9.0 * m[near] ** 2 - 12.0 * wn
    return K, w, q
