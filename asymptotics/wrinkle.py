"""Float64 evaluation of the exact periodic (wrinkle) branch, Sec. III.

Convention: the MODULUS ``k`` of Sec. III (``k**2`` is the parameter of
:mod:`asymptotics.numeric`).  Lengths are in units of lambda/(2 pi).  All
functions broadcast over NumPy arrays and validate their input.

The closed forms are those derived in :mod:`asymptotics.periodic`,

* Delta/L = 2 (1 - E/K), Eq. (delta-period-final), evaluated without the
  cancellation of 1 - E/K at small k through Carlson's form
  K - E = (m/3) R_D(0, 1 - m, 1) (DLMF 19.25.1), so that Delta/L keeps full
  relative accuracy down to Delta/L ~ 1e-300;
* P = q^2 + (1 - 2 k^2)/q^2 with q = 2 n K/L, Eq. (p-periodic);
* the amplitude A = 2k/q of Eq. (profile-period-hinged);
* the inverse k(Delta/L), by Newton's method on m = k^2 with the analytic
  derivative d(Delta/L)/dm = (m m1 R_D^2/9 + E^2)/(m1 K^2), which is free of
  cancellation too, started from the small-m series and safeguarded by
  bisection.

The complementary parameter 1 - k^2 is formed as (1 - k)(1 + k), which is
exact to rounding even as k -> 1.

These are the float64 reference forms of the toolkit; they are checked in the
tests against mpmath quadrature of the defining integrals
(:mod:`verify.references.periodic`).
"""

from __future__ import annotations

import functools
import math

import numpy as np
from scipy import special as sc
from scipy.optimize import brentq

from ._validate import check_commensurate, check_interval, check_positive_int, checked, fmt
from .numeric import ellipe, ellipk

__all__ = [
    "delta_over_L",
    "k_from_delta",
    "load",
    "load_commensurate",
    "amplitude",
    "primary_mode",
    "optimal_mode",
    "energy",
    "self_contact_modulus",
    "self_contact_delta_over_L",
    "PeriodicState",
    "periodic_state",
]


def _m_m1(k):
    k = np.asarray(k, dtype=float)
    return k * k, (1.0 - k) * (1.0 + k)


def delta_over_L(k):
    """Relative confinement Delta/L = 2 (1 - E(k)/K(k)) of the periodic branch.

    Valid for 0 <= k < 1 (the same for every mode n, symmetric or not).

    Examples
    --------
    >>> round(float(delta_over_L(1e-8)) * 1e16, 12)  # ~ k^2 (1 + k^2/8)
    1.0

    Parameters
    ----------
    k : array_like
        Modulus, in [0, 1).

    References
    ----------
    Eq. (delta-period-final); DLMF 19.25.1 for K - E.
    """
    check_interval("k", k, 0.0, 1.0, hi_open=True)
    m, m1 = _m_m1(k)
    Kv = ellipk(m, m1=m1)
    return 2.0 * m * sc.elliprd(0.0, m1, 1.0) / (3.0 * Kv)


def _ddelta_dm(m, m1):
    Kv = ellipk(m, m1=m1)
    Ev = ellipe(m, m1=m1)
    rd = sc.elliprd(0.0, m1, 1.0)
    return (m * m1 * rd * rd / 9.0 + Ev * Ev) / (m1 * Kv * Kv)


def _delta_of_m(m, m1):
    return 2.0 * m * sc.elliprd(0.0, m1, 1.0) / (3.0 * ellipk(m, m1=m1))


def k_from_delta(Delta, L):
    """The modulus k of the periodic branch at confinement Delta for length L.

    Inverts Delta/L = 2 (1 - E/K) (the same relation for every mode n).

    Examples
    --------
    >>> k = k_from_delta(0.1, 7 * 3.141592653589793)
    >>> abs(float(delta_over_L(k)) - 0.1 / (7 * 3.141592653589793)) < 1e-17
    True

    Parameters
    ----------
    Delta : array_like
        Confinement, in [0, L).
    L : float or array_like
        Sheet length, > 0.
    """
    check_interval("L", L, 0.0, None, lo_open=True)
    Delta = np.asarray(Delta, dtype=float)
    L = np.asarray(L, dtype=float)
    check_interval("Delta", Delta, 0.0, None)
    if np.any(Delta >= L):
        bad = np.broadcast_to(Delta, np.broadcast(Delta, L).shape)[np.broadcast_to(Delta >= L, np.broadcast(Delta, L).shape)]
        raise ValueError(f"Delta must lie in [0, L), got Delta = {fmt(bad.ravel()[0])}")
    target = Delta / L
    return np.sqrt(_invert(target))


def _invert(t):
    """m with 2 (1 - E/K)(m) = t, for t in [0, 1); Newton on m with bisection."""
    t = np.asarray(t, dtype=float)
    # Series start: t = m + m^2/8 + ... (from the symbolic series), so m ~ t - t^2/8.
    m = np.clip(t - t * t / 8.0, 0.0, 0.999)
    lo = np.zeros_like(t)
    hi = np.ones_like(t)
    for _ in range(60):
        m1 = 1.0 - m  # m stays well below 1 here (t < 1 means m < 0.9), no cancellation
        f = _delta_of_m(m, m1) - t
        lo = np.where(f < 0, np.maximum(lo, m), lo)
        hi = np.where(f > 0, np.minimum(hi, m), hi)
        step = f / _ddelta_dm(m, m1)
        new = m - step
        outside = (new <= lo) | (new >= hi)
        new = np.where(outside, 0.5 * (lo + hi), new)
        done = np.abs(new - m) <= 2 * np.finfo(float).eps * np.abs(new)
        m = np.where(t == 0, 0.0, new)
        if np.all(done | (t == 0)):
            break
    return m


def load(k, L, n):
    """Load P = q^2 + (1 - 2k^2)/q^2, q = 2 n K(k)/L, Eq. (p-periodic).

    Parameters
    ----------
    k : array_like
        Modulus in [0, 1).
    L : float
        Sheet length > 0 (any, commensurate or not).
    n : int
        Number of half-waves of the pendulum solution, >= 1.
    """
    check_interval("k", k, 0.0, 1.0, hi_open=True)
    check_interval("L", L, 0.0, None, lo_open=True)
    n = check_positive_int("n", n)
    m, m1 = _m_m1(k)
    qv = 2.0 * n * ellipk(m, m1=m1) / np.asarray(L, dtype=float)
    return qv * qv + (m1 - m) / (qv * qv)


def load_commensurate(k, L):
    """P for L = N pi with n = N: 4K^2/pi^2 + pi^2 (1 - 2k^2)/(4 K^2), Eq. (p-period-final).

    Raises ``ValueError`` unless L is a multiple of pi.
    """
    check_commensurate(L)
    check_interval("k", k, 0.0, 1.0, hi_open=True)
    m, m1 = _m_m1(k)
    Kv = ellipk(m, m1=m1)
    return 4.0 * Kv * Kv / math.pi**2 + math.pi**2 * (m1 - m) / (4.0 * Kv * Kv)


def amplitude(k, L, n):
    """Amplitude A = 2k/q of the profile h = -(2k/q) cn(q s + eps K), q = 2 n K/L."""
    check_interval("k", k, 0.0, 1.0, hi_open=True)
    check_interval("L", L, 0.0, None, lo_open=True)
    n = check_positive_int("n", n)
    m, m1 = _m_m1(k)
    return np.asarray(k, dtype=float) * np.asarray(L, dtype=float) / (n * ellipk(m, m1=m1))


def primary_mode(L):
    """The mode n of the primary periodic branch: the one born first from the flat state.

    The rule of the toolkit, shared by :func:`periodic_state`,
    :mod:`verify.dispatch`, the scenes and :class:`verify.Sheet`.  At
    vanishing amplitude (k -> 0, K -> pi/2) the load of mode n is
    P_n = (n pi/L)^2 + (L/(n pi))^2 (Eq. p-periodic), so the flat sheet
    first buckles, as P rises, into the n >= 1 that minimises it: one of the
    two integers around x = L/pi, n + 1 rather than n exactly when
    x^2 > n (n + 1) (a tie goes to the smaller n).  A commensurate sheet
    L = N pi gets n = N.  The branch keeps its n as Delta grows (n counts
    the half-waves of the pendulum solution), so the mode depends on L
    alone; it changes only along an array of lengths.  (For the mode of
    least P at a given modulus, a different question, see
    :func:`optimal_mode`.)

    Examples
    --------
    >>> primary_mode(21 * 3.141592653589793)  # L/lambda = 10.5
    21
    >>> primary_mode([2.0, 5.0, 7.5]).tolist()
    [1, 2, 2]

    Parameters
    ----------
    L : float or array_like
        Sheet length (units lambda/(2 pi)), > 0.

    Returns
    -------
    int or ndarray of int
        An int for a scalar L, else an array of L's shape.
    """
    Lv = checked("L", L, 0.0, None, lo_open=True)
    x = Lv / math.pi
    n = np.maximum(np.floor(x), 1.0)
    # n (n + 1) is exact in float64 for every n below 2^26; x^2 rounds, which matters only at a tie
    n = n + (x * x > n * (n + 1.0))
    n = n.astype(np.int64)
    return int(n) if n.ndim == 0 else n


def optimal_mode(k, L) -> int:
    """The mode n >= 1 that minimises P at modulus k for length L (scalar k, L).

    P(q) = q^2 + (1 - 2k^2)/q^2 is convex in q^2 with its minimum at
    q^2 = sqrt(1 - 2k^2) (for k^2 < 1/2), so the best n is a neighbour of
    n* = q* L/(2K); both neighbours are compared.  This is NOT the mode of a
    branch followed from the flat state (that is :func:`primary_mode`, the
    default of :func:`periodic_state`): at L = 21 pi and Delta/L = 0.05 the
    mode of least P is 20, while the branch born at onset keeps n = 21.
    """
    check_interval("k", k, 0.0, 1.0, hi_open=True)
    check_interval("L", L, 0.0, None, lo_open=True)
    k, L = float(k), float(L)
    m, m1 = _m_m1(k)
    Kv = float(ellipk(m, m1=m1))
    qstar = max(m1 - m, 0.0) ** 0.25
    nstar = qstar * L / (2 * Kv)
    cands = {max(1, math.floor(nstar)), max(1, math.ceil(nstar))}
    return min(cands, key=lambda j: (float(load(k, L, j)), j))


def energy(k, L, n):
    """Energy E = (1/2) int (phi'^2 + h^2 cos phi) ds of the periodic state, in closed form.

    With phi' = 2 k q cn(u), h = -(2k/q) cn(u), cos phi = 1 - 2 k^2 sn^2(u),
    u = q s + eps K, and the integrals over a quarter period
    int_0^K cn^2 = K - R/3 and int_0^K cn^2 (1 - 2 m sn^2) = K/3 + (1 - 2m) R/9,
    R = R_D(0, 1 - m, 1) (DLMF 19.25.1, 22.14), summed over the 2n quarter
    periods of the sheet:

    E = 4 m (n/q) [q^2 (K - R/3) + (K/3 + (1 - 2m) R/9)/q^2],  q = 2 n K/L.

    Both brackets are sums of positive terms for m <= 1/2 and free of the
    cancellation of the textbook form in E(m) - (1 - m) K(m), so E keeps
    full relative accuracy as Delta -> 0 (where E ~ 2 Delta at L = N pi).

    Parameters
    ----------
    k : array_like
        Modulus, in [0, 1).
    L : array_like
        Sheet length, > 0.
    n : int or array_like of int
        Mode, >= 1.
    """
    kv = checked("k", k, 0.0, 1.0, hi_open=True)
    Lv = checked("L", L, 0.0, None, lo_open=True)
    return _energy(kv, Lv, _modes(n))


def _modes(n):
    """n as a validated int or int array (each >= 1)."""
    if np.ndim(n) == 0:
        return check_positive_int("n", n.item() if isinstance(n, np.ndarray) else n)
    arr = np.asarray(n)
    if arr.dtype.kind not in "iu" or arr.size == 0 or arr.min() < 1:
        bad = arr.ravel()[0] if arr.size else arr
        if arr.dtype.kind in "iu" and arr.size:
            bad = arr.ravel()[np.flatnonzero(arr.ravel() < 1)[0]]
        raise ValueError(f"n must be an integer >= 1 (or an array of them), got {fmt(bad)}")
    return arr.astype(np.int64)


def _energy(k, L, n):
    m, m1 = _m_m1(k)
    Kv = ellipk(m, m1=m1)
    R = sc.elliprd(0.0, m1, 1.0)
    q = 2.0 * n * Kv / L
    return 4.0 * m * (n / q) * (q * q * (Kv - R / 3.0) + (Kv / 3.0 + (1.0 - 2.0 * m) * R / 9.0) / (q * q))


@functools.lru_cache(maxsize=1)
def self_contact_modulus() -> float:
    """The modulus k_c beyond which the periodic state of n >= 3 half-waves touches itself.

    Two lobes of h of the same sign, centred at u and u + 4K, first touch
    at their points of vertical tangent (phi = +-pi/2, where
    k sn(u1) = 1/sqrt 2), which sit at the same height; with
    x(u) = (2 calE(u) - u)/q, calE(u) = E(am u | m) (DLMF 22.16.14), the
    lobe's width 2 x(u1) equals the period in x, (4/q)(2E - K), when

        2 E(phi_1 | m) - F(phi_1 | m) = 4 E(m) - 2 K(m),  sin(phi_1) = 1/(sqrt(2) k).

    Solved by Brent's method in float64 (k_c = 0.8550924077..., phi_max =
    117.54 deg, Delta/L = 0.84865...; the tests check it against mpmath
    and against a direct search for crossings of the sampled profile).
    With n <= 2 no two lobes have the same sign and the inflection points
    are ordered in x (2E > K on a hinged sheet), so the state never touches
    itself for k < 1.  The model has no contact forces: beyond k_c the
    formula's state passes through itself and is not a physical sheet.
    """
    def f(k):
        m = k * k
        ph = math.asin(1.0 / (math.sqrt(2.0) * k))
        return 2 * sc.ellipeinc(ph, m) - sc.ellipkinc(ph, m) - (4 * sc.ellipe(m) - 2 * sc.ellipk(m))

    return float(brentq(f, 0.75, 0.95, xtol=1e-16, rtol=4 * np.finfo(float).eps))


def self_contact_delta_over_L() -> float:
    """Delta/L at :func:`self_contact_modulus` (for n >= 3 half-waves; the same for every such n)."""
    return float(delta_over_L(self_contact_modulus()))


def _out(a):
    """A 0-d array as a Python number (int for integer dtype), anything else unchanged."""
    a = np.asarray(a)
    return a.item() if a.ndim == 0 else a


class PeriodicState:
    """The periodic branch at (Delta, L, n): modulus, frequency, load, amplitude, energy.

    Every attribute has the broadcast shape of the inputs (a Python number
    when they are scalars).  ``mode_changes`` is True when ``n`` is not the
    same over the array (the primary mode changes along an array of L);
    ``self_contact`` is True where the state passes through itself
    (:func:`self_contact_modulus`; the model has no contact forces, so
    there the numbers describe no physical sheet).
    """

    def __init__(self, k, L, n):
        k, L, n = np.broadcast_arrays(np.asarray(k, dtype=float), np.asarray(L, dtype=float),
                                      np.asarray(n, dtype=np.int64))
        m, m1 = _m_m1(k)
        K = ellipk(m, m1=m1)
        q = 2.0 * n * K / L
        self.k, self.L, self.n = _out(k), _out(L), _out(n)
        self.K = _out(K)
        self.q = _out(q)
        self.shift = _out(np.where(n % 2 == 0, K, 0.0))
        self.P = _out(q * q + (m1 - m) / (q * q))
        self.amplitude = _out(k * L / (n * K))
        self.Delta = _out(2.0 * m * sc.elliprd(0.0, m1, 1.0) / (3.0 * K) * L)
        self.energy = _out(_energy(k, L, n))
        self.mode_changes = bool(n.size and np.any(n != n.ravel()[0]))
        self.self_contact = _out((n >= 3) & (k >= self_contact_modulus()))

    def __repr__(self):
        return f"PeriodicState(k={self.k!r}, L={self.L!r}, n={self.n!r}, P={self.P!r}, Delta={self.Delta!r})"


def periodic_state(Delta, L, n=None) -> PeriodicState:
    """The periodic branch at confinement Delta for length L; broadcasts over Delta and L.

    ``n=None`` takes the mode of the primary branch, :func:`primary_mode` (the
    branch born first from the flat state, n = N for L = N pi); an int (or
    an int array) fixes it.

    Examples
    --------
    >>> st = periodic_state([0.1, 0.5], 7 * 3.141592653589793)
    >>> st.n.tolist(), st.P.shape, st.mode_changes
    ([7, 7], (2,), False)

    Parameters
    ----------
    Delta : array_like
        Confinement, in [0, L) (units lambda/(2 pi)).
    L : array_like
        Sheet length, > 0.
    n : int or array_like of int, optional
        Mode (number of half-waves), >= 1.

    Raises
    ------
    ValueError
        For a Delta outside [0, L), an L <= 0, NaN, a string, a bool, a
        non-integer n (each message names the parameter and its range).
    """
    Lv = checked("L", L, 0.0, None, lo_open=True)
    Dv = checked("Delta", Delta, 0.0, None)
    try:
        Dv, Lv = np.broadcast_arrays(Dv, Lv)
    except ValueError as exc:
        raise ValueError(f"Delta and L must broadcast together, got shapes {np.shape(Delta)} and {np.shape(L)}") from exc
    if np.any(Dv >= Lv):
        bad = np.flatnonzero((Dv >= Lv).ravel())[0]
        raise ValueError(f"Delta must lie in [0, L), got Delta = {fmt(Dv.ravel()[bad])} with L = {fmt(Lv.ravel()[bad])}")
    k = np.sqrt(_invert(Dv / Lv))
    nn = primary_mode(Lv) if n is None else _modes(n)
    return PeriodicState(k, Lv, nn)
