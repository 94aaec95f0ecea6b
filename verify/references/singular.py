r"""Exact singular points of the periodic branch at fixed Delta, at mpmath precision.

The periodic branch of Sec. III is known in closed form, so its singular
points at fixed Delta -- the confinements at which the second variation of
E on the manifold {Delta = const, h(+-L/2) = 0} has a kernel -- can be found
to any precision.  This module finds every one of them up to a given
Delta/L, with the symmetry of the kernel mode, certifies each at two
precisions, and counts the index (number of negative eigenvalues) of the
periodic branch on each interval between them.

Conventions
-----------
MODULUS ``k`` as in Sec. III (mpmath's ``ellipk``/``ellipe`` take the
parameter ``m = k**2``; the conversion is made where they are called).
Lengths in units of lambda/(2 pi), so lambda = 2 pi.  ``n`` is the number of
half-waves of the branch, q = 2 n K(k)/L, u = q s + eps K with eps = 1 for
even n (antisymmetric wrinkle) and 0 for odd n (symmetric).  ``parity`` is
that of the perturbation dh(s) about the centre s = 0 (as in
:func:`verify.bvp.continuation.kernel_parity`); ``envelope`` is the parity of
the envelope perturbation, "even" when the mode has the symmetry of the
wrinkle itself (the symmetric-fold mode of Sec. IV), "odd" for the lopsided
mode of :mod:`verify.claims.sec_stability`.

The linear problem
------------------
On the exact branch h = -phi'/q^2 and Q = -sin(phi)/q^2 (the multiplier of
h' = sin phi), and h^2/2 + P = q^2 + cos(phi)/q^2 (all three follow from
P = q^2 + (1 - 2k^2)/q^2, Eq. p-periodic).  The Euler-Lagrange equations of the
constrained second variation (the same form as :mod:`verify.bvp.stability`,
eigenvalue sigma with mass int dphi^2) are then

    dphi'' + (q^2 cos phi + q^-2 + sigma) dphi + h sin phi dh + cos phi dQ + sin phi dP = 0,
    dh' = cos phi dphi,     dQ' = cos phi dh - h sin phi dphi,     I' = sin phi dphi,

with dphi'(+-L/2) = 0, dh(+-L/2) = 0 and int sin(phi) dphi = 0 (dP is the
Lagrange multiplier of the Delta constraint, I its running integral).  With
cos phi = 1 - 2k^2 sn^2, sin phi = 2k sn dn and h sin phi = -(4k^2/q) sn cn dn
every coefficient is a polynomial in sn, cn, dn of u; cos phi and h sin phi
have period 2K in u (L/n in s), sin phi is anti-periodic (it flips the sign
of the dP forcing and of the I integrand on every other period).

Method
------
* The half-period map A = Phi(K <- 0) of the 6 x 6 system for
  z = (dphi, dphi', dh, dQ, dP, I) is integrated by a Taylor-series method
  (sn, cn, dn integrated alongside through sn' = cn dn, cn' = -sn dn,
  dn' = -k^2 sn cn), in MPFR arithmetic (gmpy2) at the working precision.
  Step and order come from the radius of convergence K'(k) (the poles of sn
  at i K'); the last Taylor terms are checked a posteriori, and
  sn(K) = 1, cn(K) = 0 are checked too.  The map across [K, 2K] follows by
  reflection, B = R A^-1 R (:func:`half_period_maps`).
* From the centre to s = L/2 are n half-periods, a product of A, B and
  their sign-flipped forms taken as (4K map)^(n // 4) times at most three
  maps: the cost does not grow with L (Floquet).  By the reflection
  symmetry about s = 0 the problem splits into dh even (dphi(0) = dQ(0) = 0)
  and dh odd (dphi'(0) = dh(0) = 0); the class with the wrinkle's symmetry
  carries dP and the constraint (a bordered 3 x 3 determinant), the other
  has int sin(phi) dphi = 0 identically and dP = 0 (2 x 2).  The unsplit
  problem from s = -L/2 is kept to check this (:func:`full_determinant`,
  :func:`full_kernel`).
* The scan in k follows the Floquet phase theta of the period map (its pair
  of multipliers other than -1, -1 of the homogeneous 4 x 4 block,
  cos theta = -(tr M_4 + 2)/2): the determinants oscillate with n theta, so
  the step keeps the change of n theta below ``scan_phase`` (default pi/4;
  the zeros of one class are about 2 pi apart in n theta).  Sign changes
  are refined by the Illinois method at the scan precision, then by the
  secant method at ``dps`` and at ``dps + extra``; the agreement of the two
  is the number of certified digits (the Taylor order and step differ
  between the two runs too).
* Index: 0 at small Delta (flat-state spectrum, :func:`small_delta_spectrum`),
  then at each singular point the sign of d sigma/dk = -D_k/D_sigma of the
  eigenvalue that crosses 0 gives +1 or -1.

Fixed Delta and fixed load
--------------------------
The bordered determinant of the symmetric class vanishes where the
unbordered (fixed-load) one does, and only there.  Along the branch the
tangent t = d/dk of the exact solution solves the linear problem with the
forcing dP = dP/dk, so by self-adjointness a fixed-load kernel w has
(dP/dk) int sin(phi) w = 0: it meets the constraint with dP = 0.  Hence
det(bordered) = det(fixed load) (dDelta/dk)/(dP/dk) up to a factor that does
not vanish while dP/dk < 0 < dDelta/dk (for L = N pi up to k_min = 0.9,
Appendix B's minimum of P; for the lengths scanned here, checked).  The
periodic branch has the same singular points at fixed Delta and at fixed
load, and its kernels carry dP = 0; what the multiplier changes is the
spectrum, hence possibly the index, not the points.  The tests check both
statements.

References
----------
Oshri, Brau, Diamant, Sec. III, Eqs. (sol-pendule)-(p-period-final);
DLMF 22.13.1-3 (derivatives of sn, cn, dn), 22.19 (periods), 19.2.8 (K').
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field

import gmpy2
import mpmath
import numpy as np

from asymptotics._validate import check_finite, check_interval, check_positive_int

from .certify import CertificationError, agreeing_digits

__all__ = [
    "LAMBDA",
    "DELTA_OVER_L_MAX",
    "Branch",
    "branch",
    "mode_number",
    "half_period_maps",
    "end_matrix",
    "determinant",
    "full_determinant",
    "full_kernel",
    "floquet_phase",
    "small_delta_spectrum",
    "SingularPoint",
    "SingularPoints",
    "singular_points",
]

LAMBDA = 2 * math.pi
#: Largest Delta/L accepted: below Delta/L(k = 1/sqrt 2) = 0.5431 (mpmath) cos phi > 0 everywhere
#: (the sheet never turns vertical), the range of Sec. III (k < 1/sqrt 2, paragraph after Eq. ypp-period).
DELTA_OVER_L_MAX = 0.5
_LN10 = math.log(10)


# --------------------------------------------------------------------------- the branch
@dataclass(frozen=True)
class Branch:
    """The exact hinged periodic branch for one length: L (as a decimal string or N pi) and n."""

    L_over_lambda: str  # exact decimal, or "N/2" for L = N pi
    n: int
    commensurate: bool

    def L(self):
        """L at the ambient mpmath precision."""
        if self.commensurate:
            return int(self.L_over_lambda.split("/")[0]) * mpmath.pi
        return 2 * mpmath.pi * mpmath.mpf(self.L_over_lambda)

    @property
    def L_float(self) -> float:
        with mpmath.workdps(20):
            return float(self.L())

    @property
    def bordered(self) -> dict:
        """parity of dh -> whether that class carries dP and the constraint (the wrinkle's own symmetry)."""
        return {"even": self.n % 2 == 1, "odd": self.n % 2 == 0}


def _as_decimal(L_over_lambda) -> str:
    try:
        x = float(L_over_lambda)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"L_over_lambda must be a real number in (0.0, 1000.0], got {L_over_lambda!r}") from exc
    check_finite("L_over_lambda", x)
    # 1000 wavelengths: the scan needs ~ L/lambda determinants per parity
    check_interval("L_over_lambda", x, 0.0, 1000.0, lo_open=True)
    return L_over_lambda if isinstance(L_over_lambda, str) else repr(float(L_over_lambda))


def _load(k, q):
    return q * q + (1 - 2 * k * k) / (q * q)


def mode_number(L_over_lambda) -> int:
    """The mode n followed by ``python -m verify transitions``: N for L = N pi, else the P-minimising n at the start.

    For an incommensurate length the branch is started at Delta = 0.02 pi^2/L
    (as :mod:`verify.transitions` does) with the n that minimises
    P = q^2 + (1 - 2k^2)/q^2 there (both neighbours of n* = q* L/(2K),
    q*^4 = 1 - 2k^2, compared), and keeps that n (a continuous branch cannot
    change its number of half-waves).

    Examples
    --------
    >>> mode_number(3.5), mode_number(4), mode_number(3.25)
    (7, 8, 7)
    """
    b = branch(L_over_lambda)
    return b.n


def branch(L_over_lambda, n=None) -> Branch:
    """The :class:`Branch` for ``L_over_lambda`` (> 0, finite); ``n`` defaults to :func:`mode_number`'s rule."""
    s = _as_decimal(L_over_lambda)
    x = float(s)
    N2 = round(2 * x)
    commensurate = N2 >= 1 and abs(2 * x - N2) <= 1e-12 * max(1.0, x)
    if commensurate:
        Ls = f"{N2}/2"
    else:
        Ls = s
    if n is not None:
        return Branch(Ls, check_positive_int("n", n), commensurate)
    if commensurate:
        return Branch(Ls, N2, True)
    with mpmath.workdps(30):
        Lv = 2 * mpmath.pi * mpmath.mpf(s)
        D0 = mpmath.mpf("0.02") * mpmath.pi**2 / Lv  # the start of transitions' continuation
        m = mpmath.findroot(lambda mm: 2 * (1 - mpmath.ellipe(mm) / mpmath.ellipk(mm)) - D0 / Lv,
                            (mpmath.mpf(0), mpmath.mpf("0.5")), solver="anderson")
        kk = mpmath.sqrt(m)
        Kv = mpmath.ellipk(m)
        qstar = (1 - 2 * m) ** mpmath.mpf(0.25)
        nstar = qstar * Lv / (2 * Kv)
        cands = sorted({max(1, int(mpmath.floor(nstar))), max(1, int(mpmath.ceil(nstar)))})
        best = min(cands, key=lambda j: (_load(kk, 2 * j * Kv / Lv), j))
    return Branch(Ls, best, False)


# --------------------------------------------------------------------------- MPFR helpers
def _bits(dps: int) -> int:
    return int(dps * 3.3219280948873626) + 24


def _to_mpfr(x):
    # exact: mpmath's raw (sign, mantissa, exponent); ``man_exp`` drops the sign
    sign, man, exp, _ = mpmath.mpf(x)._mpf_
    v = gmpy2.mpfr(man) * gmpy2.exp2(exp)
    return -v if sign else v


def _to_mpf(y):
    man, exp = y.as_mantissa_exp()
    return mpmath.mpf((int(man), int(exp)))


def _obj(shape):
    return np.empty(shape, dtype=object)


def _eye(n):
    z = gmpy2.mpfr(0)
    o = gmpy2.mpfr(1)
    out = _obj((n, n))
    for i in range(n):
        for j in range(n):
            out[i, j] = o if i == j else z
    return out


def _matpow(M, e):
    R = _eye(M.shape[0])
    B = M
    while e:
        if e & 1:
            R = R.dot(B)
        e >>= 1
        if e:
            B = B.dot(B)
    return R


# --------------------------------------------------------------------------- Taylor integrator
def _plan(k, dps):
    """(steps per half-period, Taylor order, step h) for modulus k at dps digits."""
    m = k * k
    K = mpmath.ellipk(m)
    R = mpmath.ellipk(1 - m)  # distance from the real axis to the poles of sn, cn, dn (DLMF 22.19)
    # h = R/e^2 minimises (order^2)/(step) at a fixed tolerance (order ~ digits/ln(R/h))
    steps = int(mpmath.ceil(K * mpmath.e**2 / R))
    h = K / steps
    p = int(math.ceil((dps + 12) * _LN10 / float(mpmath.log(R / h)))) + 4
    return steps, p, K, h


def _taylor_step(Phi, S0, C0, D0, k2, tk, c2f, q2, g2s, g, h, p):
    """One Taylor step of length h for Phi' = g A(u) Phi and (sn, cn, dn); returns the values at u + h.

    ``k2 = k^2``, ``tk = 2k``, ``c2f = -4k^2/q``, ``q2 = q^2``, ``g2s = q^-2 + sigma``,
    ``g = 1/q``.  Returns (Phi, S, C, D, tail) with ``tail`` the size of the last
    two terms relative to the largest entry (the truncation estimate).
    """
    S = [S0]
    C = [C0]
    D = [D0]
    for j in range(p):
        sd = sum(S[i] * D[j - i] for i in range(j + 1))
        cd = sum(C[i] * D[j - i] for i in range(j + 1))
        sc = sum(S[i] * C[j - i] for i in range(j + 1))
        r = gmpy2.mpfr(1) / (j + 1)
        S.append(cd * r)
        C.append(-sd * r)
        D.append(-k2 * sc * r)
    Sa = np.array(S, dtype=object)
    Ca = np.array(C, dtype=object)
    Da = np.array(D, dtype=object)
    S2 = np.convolve(Sa, Sa)[: p + 1]
    SD = np.convolve(Sa, Da)[: p + 1]
    SCD = np.convolve(Sa, np.convolve(Ca, Da)[: p + 1])[: p + 1]
    cphi = -2 * k2 * S2
    cphi[0] += 1
    sphi = tk * SD
    c2 = c2f * SCD
    c1 = q2 * cphi
    c1[0] += g2s
    X = _obj((p + 1, 6, 6))
    X[0] = Phi
    zero = np.array([gmpy2.mpfr(0)] * 6, dtype=object)
    for j in range(p):
        rj = g / (j + 1)
        x0 = X[: j + 1, 0, :]
        x2 = X[: j + 1, 2, :]
        c1r, c2r, cpr, spr = c1[j::-1], c2[j::-1], cphi[j::-1], sphi[j::-1]
        X[j + 1, 0] = X[j, 1] * rj
        X[j + 1, 1] = -(c1r.dot(x0) + c2r.dot(x2) + cpr.dot(X[: j + 1, 3, :]) + sphi[j] * X[0, 4]) * rj
        X[j + 1, 2] = cpr.dot(x0) * rj
        X[j + 1, 3] = (cpr.dot(x2) - c2r.dot(x0)) * rj
        X[j + 1, 4] = zero
        X[j + 1, 5] = spr.dot(x0) * rj
    acc = X[p]
    for j in range(p - 1, -1, -1):
        acc = acc * h + X[j]
    scale = max(abs(v) for v in acc.ravel())
    tail = max(abs(v) for v in (X[p] * h**p + X[p - 1] * h ** (p - 1)).ravel()) / scale
    sv = cv = dv = gmpy2.mpfr(0)
    for j in range(p, -1, -1):
        sv = sv * h + S[j]
        cv = cv * h + C[j]
        dv = dv * h + D[j]
    return acc, sv, cv, dv, tail


_R = (1, -1, -1, 1, 1, -1)  # the reflection u -> 2K - u: R A(2K - u) R = -A(u) with c2 -> -c2 (see half_period_maps)


def _inverse(M):
    """Inverse of a 6 x 6 MPFR array (mpmath LU at the matching precision)."""
    dps = int(gmpy2.get_context().precision / 3.3219280948873626)
    with mpmath.workdps(dps):
        Mi = mpmath.inverse(mpmath.matrix([[_to_mpf(x) for x in row] for row in M]))
        out = _obj(M.shape)
        for i in range(M.shape[0]):
            for j in range(M.shape[1]):
                out[i, j] = _to_mpfr(Mi[i, j])
    return out


def half_period_maps(k, L, n, dps: int = 30, sigma=0, reflect: bool = True):
    """The half-period maps A = Phi(K <- 0), B = Phi(2K <- K) of the 6 x 6 linear system (MPFR arrays).

    On [K, 2K] the coefficients are those of [0, K] reflected, u -> 2K - u,
    with h sin(phi) (odd about K) changing sign; with R = diag(1, -1, -1, 1, 1, -1)
    this gives B = R A^-1 R, so only A is integrated (``reflect=False``
    integrates B too, as a check).

    Parameters
    ----------
    k : mpmath.mpf or float
        Modulus, in (0, 1).
    L : mpmath.mpf
        Sheet length.
    n : int
        Number of half-waves (q = 2 n K/L).
    dps : int
        Working precision in decimal digits.
    sigma : mpmath.mpf
        Spectral parameter (0 for the singular points).
    reflect : bool
        Get B from A by the reflection (default) or integrate it.

    Raises
    ------
    ArithmeticError
        If the a posteriori truncation estimate or the check sn(K) = 1,
        cn(K) = 0 fails at the requested precision.
    """
    with mpmath.workdps(dps + 10):
        k = mpmath.mpf(k)
        steps, p, K, h = _plan(k, dps)
        q = 2 * n * K / L
        vals = dict(k2=k * k, tk=2 * k, c2f=-4 * k * k / q, q2=q * q, g2s=1 / (q * q) + mpmath.mpf(sigma), g=1 / q)
        kp = mpmath.sqrt((1 - k) * (1 + k))
        with gmpy2.context(gmpy2.get_context(), precision=_bits(dps)):
            v = {key: _to_mpfr(x) for key, x in vals.items()}
            hh = _to_mpfr(h)
            tol = gmpy2.mpfr(10) ** (-(dps + 6))
            maps = []
            starts = [(gmpy2.mpfr(0), gmpy2.mpfr(1), gmpy2.mpfr(1))]
            if not reflect:
                starts.append((gmpy2.mpfr(1), gmpy2.mpfr(0), _to_mpfr(kp)))
            for S0, C0, D0 in starts:
                Phi = _eye(6)
                S, C, D = S0, C0, D0
                for _ in range(steps):
                    Phi, S, C, D, tail = _taylor_step(Phi, S, C, D, v["k2"], v["tk"], v["c2f"], v["q2"], v["g2s"], v["g"], hh, p)
                    if tail > tol:
                        raise ArithmeticError(f"Taylor tail {float(tail):.1e} above 1e-{dps + 6} at k = {float(k)}")
                maps.append(Phi)
                if S0 == 0:
                    # the end of the first half-period is u = K: sn = 1, cn = 0 (DLMF 22.5.1)
                    if abs(S - 1) > 100 * tol or abs(C) > 100 * tol:
                        raise ArithmeticError(f"sn(K), cn(K) = {float(S)}, {float(C)}: integrator off at k = {float(k)}")
            if reflect:
                Ai = _inverse(maps[0])
                Bm = _obj((6, 6))
                for i in range(6):
                    for j in range(6):
                        Bm[i, j] = Ai[i, j] if _R[i] == _R[j] else -Ai[i, j]
                maps.append(Bm)
    return maps[0], maps[1]


# --------------------------------------------------------------------------- end conditions
_START = {"even": (1, 2), "odd": (0, 3)}  # free data at s = 0: dh even (dphi', dh), dh odd (dphi, dQ)


def _half_map(A, B, i):
    """The map across u in [iK, (i+1)K]: A or B, with dP and I flipped when sin(phi) has changed sign.

    cos(phi) and h sin(phi) have period 2K in u, but sin(phi) = 2k sn dn is
    anti-periodic (sn(u + 2K) = -sn u), so on every other period the forcing
    by dP and the integrand of I change sign: the map there is T A T (or
    T B T) with T = diag(1, 1, 1, 1, -1, -1).
    """
    H = A if i % 2 == 0 else B
    if (i // 2) % 2 == 0:
        return H
    H = H.copy()
    H[:4, 4] = -H[:4, 4]
    H[5, :4] = -H[5, :4]
    return H


def _product(A, B, i0, count):
    """Phi across ``count`` half-periods from u = i0 K: the first r = count mod 4 maps times the 4K map to a power."""
    i0 %= 4
    M4 = _eye(6)
    for i in range(i0, i0 + 4):
        M4 = _half_map(A, B, i).dot(M4)
    R = _eye(6)
    for i in range(i0, i0 + count % 4):
        R = _half_map(A, B, i).dot(R)
    return R.dot(_matpow(M4, count // 4))


def _propagator(A, B, n):
    """From the centre to s = L/2: n half-periods from u = 0 (n odd) or u = K (n even)."""
    return _product(A, B, 0 if n % 2 else 1, n)


def end_matrix(A, B, n, parity, fixed: str = "Delta"):
    """The end-condition matrix of one parity class (rows dphi', dh[, I] at L/2; MPFR array).

    ``fixed="Delta"``: the class with the wrinkle's symmetry carries dP and the
    constraint (3 x 3); ``fixed="load"`` drops both (2 x 2, the problem of
    :func:`verify.references.stability.null_mode`).
    """
    if parity not in _START:
        raise ValueError(f"parity must be 'even' or 'odd', got {parity!r}")
    if fixed not in ("Delta", "load"):
        raise ValueError(f"fixed must be 'Delta' or 'load', got {fixed!r}")
    bordered = fixed == "Delta" and (parity == "even") == (n % 2 == 1)
    Pm = _propagator(A, B, n)
    cols = list(_START[parity]) + ([4] if bordered else [])
    rows = [1, 2] + ([5] if bordered else [])
    return Pm[np.ix_(rows, cols)]


def _det(M):
    if M.shape == (2, 2):
        return M[0, 0] * M[1, 1] - M[0, 1] * M[1, 0]
    return (M[0, 0] * (M[1, 1] * M[2, 2] - M[1, 2] * M[2, 1]) - M[0, 1] * (M[1, 0] * M[2, 2] - M[1, 2] * M[2, 0])
            + M[0, 2] * (M[1, 0] * M[2, 1] - M[1, 1] * M[2, 0]))


def _norm_det(M):
    """det M divided by the product of its column norms: a scale-free test function."""
    d = _det(M)
    for j in range(M.shape[1]):
        d = d / gmpy2.sqrt(sum(M[i, j] ** 2 for i in range(M.shape[0])))
    return d


def _maps_and_dets(br: Branch, k, dps, sigma=0, fixed="Delta"):
    with mpmath.workdps(dps + 10):
        A, B = half_period_maps(k, br.L(), br.n, dps, sigma)
    with gmpy2.context(gmpy2.get_context(), precision=_bits(dps)):
        dets = {par: _to_mpf(_norm_det(end_matrix(A, B, br.n, par, fixed))) for par in ("even", "odd")}
        M4 = A.dot(B)[:4, :4]
        tr = _to_mpf(sum(M4[i, i] for i in range(4)))
    return A, B, dets, tr


def determinant(L_over_lambda, k, parity, dps: int = 30, n=None, sigma=0, fixed: str = "Delta"):
    """The normalised end determinant of one parity class at modulus ``k`` (mpmath mpf).

    It vanishes exactly at the singular points of that class; ``sigma`` shifts
    the spectral parameter (its zeros in sigma are the eigenvalues);
    ``fixed`` as in :func:`end_matrix`.  Computes at ``dps`` digits whatever
    the ambient precision.
    """
    br = branch(L_over_lambda, n)
    _check_k(k)
    if parity not in _START:
        raise ValueError(f"parity must be 'even' or 'odd', got {parity!r}")
    with mpmath.workdps(dps + 10):
        return _maps_and_dets(br, mpmath.mpf(k), dps, sigma, fixed)[2][parity]


def floquet_phase(tr4) -> float:
    """theta from the trace of the 4 x 4 homogeneous block of AB: cos theta = -(tr + 2)/2 (nan if hyperbolic)."""
    c = -(float(tr4) + 2) / 2
    return math.acos(c) if abs(c) <= 1 else float("nan")


def _start_index(n):
    """u(-L/2)/K = -n + eps (eps = 1 for even n): the half-period index of the end s = -L/2."""
    return -n + (1 if n % 2 == 0 else 0)


def full_determinant(L_over_lambda, k, dps: int = 30, n=None):
    """The unsplit bordered determinant from s = -L/2 (free dphi, dQ, dP; rows dphi', dh, int sin(phi) dphi at L/2).

    Its zeros are the union of those of both parity classes; it checks the
    symmetry reduction (and that the class without the constraint needs no dP).
    """
    br = branch(L_over_lambda, n)
    _check_k(k)
    with mpmath.workdps(dps + 10):
        A, B = half_period_maps(k, br.L(), br.n, dps)
        with gmpy2.context(gmpy2.get_context(), precision=_bits(dps)):
            M = _product(A, B, _start_index(br.n), 2 * br.n)[np.ix_([1, 2, 5], [0, 3, 4])]
            return _to_mpf(_norm_det(M))


def full_kernel(L_over_lambda, k, dps: int = 30, n=None) -> dict:
    """Kernel of the unsplit problem at a singular point: its dP share and the parity of dh.

    Returns ``{"dP_share": |dP| / |(dphi0, dQ0, dP)|, "parity_defect_even": ...,
    "parity_defect_odd": ...}``: the defects are max |dh(s) -+ dh(-s)| / max |dh|
    over the half-period grid s = -L/2 + j L/(2n).
    """
    br = branch(L_over_lambda, n)
    with mpmath.workdps(dps + 10):
        return _full_kernel(br, k, dps)


def _full_kernel(br, k, dps):
    A, B = half_period_maps(k, br.L(), br.n, dps)
    with gmpy2.context(gmpy2.get_context(), precision=_bits(dps)):
        Pm = _product(A, B, _start_index(br.n), 2 * br.n)
        M = mpmath.matrix([[_to_mpf(Pm[i, j]) for j in (0, 3, 4)] for i in (1, 2, 5)])
    with mpmath.workdps(dps):
        # the kernel from the cofactors of the row with the largest minors (M has rank 2)
        best = None
        for drop in range(3):
            r = [i for i in range(3) if i != drop]
            cof = [M[r[0], 1] * M[r[1], 2] - M[r[0], 2] * M[r[1], 1],
                   -(M[r[0], 0] * M[r[1], 2] - M[r[0], 2] * M[r[1], 0]),
                   M[r[0], 0] * M[r[1], 1] - M[r[0], 1] * M[r[1], 0]]
            nrm = mpmath.sqrt(sum(c * c for c in cof))
            if best is None or nrm > best[0]:
                best = (nrm, [c / nrm for c in cof])
        v = best[1]
    with gmpy2.context(gmpy2.get_context(), precision=_bits(dps)):
        z = np.array([gmpy2.mpfr(0)] * 6, dtype=object)
        z[0], z[3], z[4] = _to_mpfr(v[0]), _to_mpfr(v[1]), _to_mpfr(v[2])
        dh = [z[2]]
        i0 = _start_index(br.n)
        for j in range(2 * br.n):
            z = _half_map(A, B, (i0 + j) % 4).dot(z)
            dh.append(z[2])
        top = max(abs(x) for x in dh)
        ev = float(max(abs(a - b) for a, b in zip(dh, dh[::-1])) / top)
        od = float(max(abs(a + b) for a, b in zip(dh, dh[::-1])) / top)
    return {"dP_share": float(abs(v[2])), "parity_defect_even": ev, "parity_defect_odd": od}


# --------------------------------------------------------------------------- small Delta
def small_delta_spectrum(L_over_lambda, n=None, count: int = 6) -> dict:
    """The spectrum of the constrained second variation as Delta -> 0 (the flat state), and why the index is 0 there.

    At k = 0 the form is int (dh''^2 + dh^2 - P dh'^2) with P = q0^2 + q0^-2,
    q0 = n pi/L, on dh = sin(j pi (s + L/2)/L); with the mass int dphi^2 =
    int dh'^2 its eigenvalues are sigma_j = f(j pi/L) - f(q0), f(x) = x^2 + x^-2.
    The constraint normal sin(phi) ~ 2k sin(q0 (s + L/2)) tends to the mode
    j = n itself, which it removes; every other sigma_j > 0 because n
    minimises f(j pi/L) over j (L = N pi: x = 1 is the minimum of f; otherwise
    the P-minimising rule of :func:`mode_number`).  Eigenvalues depend
    continuously on k, so the index is 0 below the first zero of the
    determinants.  Returns the lowest ``count`` sigma_j (j != n) and the
    verdict.
    """
    br = branch(L_over_lambda, n)

    def f(x):
        return x * x + 1 / (x * x)

    with mpmath.workdps(30):
        L = br.L()
        q0 = br.n * mpmath.pi / L
        sig = sorted((f(j * mpmath.pi / L) - f(q0), j) for j in range(1, 4 * br.n + 4) if j != br.n)
        low = [(j, float(s)) for s, j in sig[:count]]
    return {"n": br.n, "lowest": low, "all_positive": all(s > 0 for _, s in low), "min_gap": low[0][1]}


# --------------------------------------------------------------------------- the points
@dataclass
class SingularPoint:
    """One certified singular point of the periodic branch at fixed Delta."""

    parity: str  # of dh about s = 0
    envelope: str  # "even": the wrinkle's own symmetry (bordered, symmetric fold); "odd": lopsided
    k: str  # modulus, at the higher precision (decimal string)
    Delta_over_lambda: str
    Delta_over_L: str
    P: str
    digits: float  # agreeing digits of k, Delta and P between dps and dps + extra (minimum)
    index_change: int  # +1: an eigenvalue goes negative as Delta grows; -1: one comes back
    dsigma_dk: float
    seconds: float  # wall time of the certification (both precisions, the direction)
    cpu_seconds: float  # the same in process time (what a shared machine does not distort)

    def as_floats(self) -> dict:
        d = asdict(self)
        for key in ("k", "Delta_over_lambda", "Delta_over_L", "P"):
            d[key] = float(d[key])
        return d


@dataclass
class SingularPoints:
    """All singular points up to ``Delta_over_L_max`` and the index between them."""

    branch: Branch
    Delta_over_L_max: float
    points: list = field(default_factory=list)
    intervals: list = field(default_factory=list)  # {"from", "to" (Delta/lambda), "index"}
    scan: dict = field(default_factory=dict)
    small_delta: dict = field(default_factory=dict)
    dps: int = 30
    extra: int = 15
    complete: bool = True  # False when stopped after the first points (``first_only``)

    def first(self, envelope: str):
        """The first point with the given envelope parity, or None."""
        for p in self.points:
            if p.envelope == envelope:
                return p
        return None

    def as_dict(self) -> dict:
        return {
            "L_over_lambda": self.branch.L_over_lambda, "n": self.branch.n, "commensurate": self.branch.commensurate,
            "Delta_over_L_max": self.Delta_over_L_max, "dps": self.dps, "extra": self.extra, "complete": self.complete,
            "points": [asdict(p) for p in self.points], "intervals": self.intervals, "scan": self.scan,
            "small_delta": self.small_delta,
        }


def _check_k(k):
    check_interval("k", float(k), 0.0, 1.0, lo_open=True, hi_open=True)


def _delta_over_L(k):
    m = k * k
    return 2 * (1 - mpmath.ellipe(m) / mpmath.ellipk(m))


def _k_of(Delta_over_L):
    return mpmath.sqrt(mpmath.findroot(lambda m: 2 * (1 - mpmath.ellipe(m) / mpmath.ellipk(m)) - Delta_over_L,
                                       (mpmath.mpf(0), mpmath.mpf("0.75")), solver="anderson"))


def _illinois(f, a, b, fa, fb, rtol, maxiter=80):
    side = 0
    c, fc = a, fa
    for _ in range(maxiter):
        c = (a * fb - b * fa) / (fb - fa)
        fc = f(c)
        if fc == 0 or abs(b - a) < rtol * abs(c):
            break
        if (fc > 0) == (fb > 0):
            b, fb = c, fc
            if side == -1:
                fa /= 2
            side = -1
        else:
            a, fa = c, fc
            if side == 1:
                fb /= 2
            side = 1
    return c, abs(b - a)


def _secant(f, x0, x1, rtol, maxiter=12):
    f0, f1 = f(x0), f(x1)
    slope = None
    for _ in range(maxiter):
        if f1 == f0:
            break
        slope = (f1 - f0) / (x1 - x0)
        x2 = x1 - f1 / slope
        x0, f0 = x1, f1
        x1 = x2
        if abs(x1 - x0) < rtol * abs(x1):
            break
        f1 = f(x1)
    return x1, slope


def _certify(br, parity, a, b, fa, fb, dps_scan, dps, extra):
    t0, c0 = time.perf_counter(), time.process_time()

    def f_at(d):
        return lambda kk: _maps_and_dets(br, kk, d)[2][parity]

    with mpmath.workdps(dps_scan + 10):
        # 12 digits here: the secant at dps then needs about two more steps (order 1.6)
        k0, _ = _illinois(f_at(dps_scan), mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf(fa), mpmath.mpf(fb),
                          mpmath.mpf(10) ** -12)
    roots = {}
    slope = None
    for d in (dps, dps + extra):
        with mpmath.workdps(d + 10):
            start = roots.get(dps, k0)
            step = mpmath.mpf(10) ** (-10 if d == dps else -(dps - 4))
            kr, sl = _secant(f_at(d), start, start * (1 + step), mpmath.mpf(10) ** (2 - d))
            roots[d] = kr
            if d == dps:
                slope = sl
    lo, hi = roots[dps], roots[dps + extra]
    with mpmath.workdps(dps + extra + 10):
        L = br.L()
        vals = {}
        for d, kk in ((dps, lo), (dps + extra, hi)):
            Dl = _delta_over_L(kk)
            q = 2 * br.n * mpmath.ellipk(kk * kk) / L
            vals[d] = (kk, Dl * L / (2 * mpmath.pi), Dl, _load(kk, q))
        digits = min(agreeing_digits(x, y) for x, y in zip(vals[dps], vals[dps + extra]))
    need = 20
    if digits < need:
        raise CertificationError(f"singular point ({parity}) at k ~ {float(hi):.12g}: only {digits:.1f} digits agree "
                                 f"at {dps} and {dps + extra} digits (need {need})")
    # direction of the crossing: the eigenvalue sigma(k) through 0, d sigma/dk = -D_k/D_sigma
    with mpmath.workdps(dps + 10):
        ds = mpmath.mpf(10) ** (-(dps // 3))
        Dp = _maps_and_dets(br, lo, dps, ds)[2][parity]
        Dm = _maps_and_dets(br, lo, dps, -ds)[2][parity]
        if (Dp > 0) == (Dm > 0):
            raise ArithmeticError(f"no simple eigenvalue crossing at k = {float(lo)} ({parity}): D(sigma = +-{ds}) "
                                  "have one sign")
        D_sigma = (Dp - Dm) / (2 * ds)
        dsig = -slope / D_sigma
    kk, Dlam, Dl, P = vals[dps + extra]
    with mpmath.workdps(dps + extra):
        strs = [mpmath.nstr(v, dps + 2, strip_zeros=False) for v in (kk, Dlam, Dl, P)]
    env = "even" if br.bordered[parity] else "odd"
    return SingularPoint(parity, env, *strs, digits=float(min(digits, dps)), index_change=1 if dsig < 0 else -1,
                         dsigma_dk=float(dsig), seconds=time.perf_counter() - t0, cpu_seconds=time.process_time() - c0)


def singular_points(
    L_over_lambda,
    Delta_over_L_max: float = 0.2,
    *,
    n=None,
    dps: int = 30,
    extra: int = 15,
    dps_scan: int = 20,
    scan_phase: float = math.pi / 4,
    first_only: bool = False,
    envelopes: tuple = ("even", "odd"),
    progress: bool = False,
) -> SingularPoints:
    """Every singular point of the periodic branch at fixed Delta with Delta/L <= ``Delta_over_L_max``.

    Explanation
    -----------
    Scans k from small values (where the index is 0, see
    :func:`small_delta_spectrum`) to k(Delta_over_L_max), following the
    Floquet phase, brackets each sign change of the two class determinants,
    and certifies each root at ``dps`` and ``dps + extra`` digits (raises
    :class:`~verify.references.certify.CertificationError` below 20 agreeing
    digits).  The index on each interval is the running sum of the
    crossing directions; a negative running index (a missed crossing) raises.

    Examples
    --------
    >>> r = singular_points(3.5, 0.1)                         # doctest: +SKIP
    >>> [(p.parity, round(float(p.Delta_over_lambda), 6)) for p in r.points]  # doctest: +SKIP
    [('odd', 0.071247), ('even', 0.282859)]

    Parameters
    ----------
    L_over_lambda : float or str
        Sheet length in wavelengths, in (0, 1000]; L = N pi when 2 L/lambda is an integer.
    Delta_over_L_max : float
        End of the scan, in (0, 0.5] (:data:`DELTA_OVER_L_MAX`).
    n : int, optional
        Mode of the branch (default :func:`mode_number`).
    dps, extra : int
        The two certification precisions are ``dps`` and ``dps + extra`` (dps >= 25).
    dps_scan : int
        Precision of the scan and of the first refinement.
    scan_phase : float
        Largest change of n theta between scan points, in (0, pi/2].
    first_only : bool
        Stop once the first point of each envelope parity in ``envelopes`` is certified.
    envelopes : tuple
        Envelope parities to certify ("even", "odd"); with only one, the
        other class is not refined and no index intervals are returned.
    progress : bool
        Show a progress bar over k.

    References
    ----------
    Sec. III of the paper; :mod:`verify.bvp` for the same points by collocation (float64).
    """
    from tqdm.auto import tqdm

    br = branch(L_over_lambda, n)
    check_finite("Delta_over_L_max", Delta_over_L_max)
    check_interval("Delta_over_L_max", Delta_over_L_max, 0.0, DELTA_OVER_L_MAX, lo_open=True)
    dps = check_positive_int("dps", dps)
    if dps < 25:
        raise ValueError(f"dps must be an integer >= 25 (20 certified digits need 5 of margin), got {dps!r}")
    extra = check_positive_int("extra", extra)
    check_interval("scan_phase", scan_phase, 0.0, math.pi / 2, lo_open=True)
    envelopes = tuple(envelopes)
    if not envelopes or any(e not in ("even", "odd") for e in envelopes):
        raise ValueError(f"envelopes must be a non-empty subset of ('even', 'odd'), got {envelopes!r}")
    want = {par for par, b in br.bordered.items() if ("even" if b else "odd") in envelopes}
    t_start = time.perf_counter()
    with mpmath.workdps(30):
        L = br.L()
        k_max = float(_k_of(mpmath.mpf(Delta_over_L_max)))
        Lf = float(L)
    small = small_delta_spectrum(L_over_lambda, n=br.n)
    if not small["all_positive"]:
        raise ValueError(f"mode n = {br.n} does not minimise the flat-state load for L/lambda = {L_over_lambda}: "
                         "the index at small Delta is not 0")
    # log-spaced approach from k = pi/(64 L), then steps set by the Floquet phase
    k_lin = min(0.25 * math.pi / Lf, 0.25 * k_max)
    ks = [k_lin / 4**i for i in range(3, 0, -1)]
    found = []
    evals = 0
    bar = tqdm(total=k_max, desc=f"L/lambda={br.L_over_lambda}", disable=not progress, leave=False, unit="k")
    prev = None  # (k, dets, theta)
    k = ks.pop(0)
    dk = k_lin / 2
    try:
        while True:
            with mpmath.workdps(dps_scan + 10):
                _, _, dets, tr = _maps_and_dets(br, mpmath.mpf(k), dps_scan)
            evals += 1
            th = floquet_phase(tr)
            if prev is not None:
                for par in sorted(want):
                    if (prev[1][par] > 0) != (dets[par] > 0):
                        found.append(_certify(br, par, prev[0], k, prev[1][par], dets[par], dps_scan, dps, extra))
                if first_only and {p.envelope for p in found} >= set(envelopes):
                    break
            if k >= k_max:
                break
            if ks:
                k_next = ks.pop(0)
            else:
                if k < k_lin:
                    k_next = k_lin
                else:
                    if prev is not None and not math.isnan(th) and not math.isnan(prev[2]) and k > prev[0]:
                        rate = abs(th - prev[2]) / (k - prev[0]) * br.n
                        if rate > 0:
                            dk = min(2 * dk, max(0.25 * dk, scan_phase / rate))
                    dk = min(dk, 0.1 * k_max)
                    k_next = min(k + dk, k_max)
            bar.update(k_next - k)
            prev = (k, dets, th)
            k = k_next
    finally:
        bar.close()
    found.sort(key=lambda p: mpmath.mpf(p.k))
    if len(want) < 2:
        return SingularPoints(br, float(Delta_over_L_max), found, [],
                              {"evaluations": evals, "k_max": k_max, "seconds": time.perf_counter() - t_start,
                               "scan_phase": scan_phase, "dps_scan": dps_scan, "envelopes": envelopes},
                              small, dps, extra, complete=False)
    edges = [0.0] + [float(p.Delta_over_lambda) for p in found] + [Delta_over_L_max * Lf / LAMBDA]
    running = 0
    intervals = []
    for i, (a, b) in enumerate(zip(edges, edges[1:])):
        if i > 0:
            running += found[i - 1].index_change
        if running < 0:
            raise ArithmeticError(f"negative index after Delta/lambda = {a}: a crossing was missed (scan finer)")
        intervals.append({"from": a, "to": b, "index": running})
    if first_only and intervals:
        intervals[-1]["to"] = None  # not scanned beyond the last point
    res = SingularPoints(br, float(Delta_over_L_max), found, intervals,
                         {"evaluations": evals, "k_max": k_max, "seconds": time.perf_counter() - t_start,
                          "scan_phase": scan_phase, "dps_scan": dps_scan},
                         small, dps, extra, complete=not first_only)
    return res
