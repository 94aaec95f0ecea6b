r"""Singular points of any hinged model's periodic branch, at mpmath precision, certified at two precisions.

:mod:`verify.references.singular` finds them for the paper's sheet about its
exact Jacobi branch.  A model without an exact family (the Winkler sheet)
needs its base state computed: this module integrates it at high precision,
alongside its linearisation, by a Taylor-series method whose right-hand side
is generated from the model (the solver's functions of
:mod:`verify.bvp.kernels`: f, g and their derivatives, as SymPy expressions).

The branch
----------
For an energy phi'^2/2 + V(phi, h) with V even in phi and in h, and hinged
ends, the system

    phi' = psi,  psi' = -f(phi, h, Q, P),  h' = sin phi,  Q' = g(phi, h)

is reversible under (s -> -s, h -> -h): a solution through two points with
h = 0 = psi (hinged ends) is periodic, of period 2T with T the distance
between them.  The periodic branch of n half-waves on a sheet of length L
has T = L/n.  It is parametrised by its end angle a = phi(-L/2); at fixed a
the load P and the end value Q0 = Q(-L/2) solve psi(T) = h(T) = 0
(Newton, with the derivatives from the linearised system), and
Delta = n int_0^T (1 - cos phi) ds.

The singular points
-------------------
The linearisation about the base state (the constrained second variation at
sigma = 0, as in :mod:`verify.references.singular`),

    dphi' = dpsi,  dpsi' = -(f_phi dphi + f_h dh + f_Q dQ + f_P dP),
    dh' = cos phi dphi,  dQ' = g_phi dphi + g_h dh,  dP' = 0,  I' = sin phi dphi,

has a 2T-periodic coefficient matrix, so its map across the sheet is
Phi(L) = M^(n // 2), times the half-period map A when n is odd (Floquet: the
cost does not grow with L).  Hinged ends and the Delta constraint give the
3 x 3 determinant D(a) = det Phi(L)[(dpsi, dh, I), (dphi, dQ, dP)] of the
fixed-Delta problem; its zeros along the branch are the singular points.  The
parity of the kernel mode is read at the centre (dh(0) = 0: odd).

Method
------
Taylor series of order ~1.3 dps + 12, generated online (each coefficient of
every node of the right-hand side from the lower ones: sums, Cauchy products
and the sin/cos recurrence), step chosen from the last coefficients so that
the truncation is below 10^-(dps + 4), MPFR arithmetic (gmpy2).  The scan in
a is at ``dps_scan`` digits; each sign change is refined by the Illinois
method at that precision and then, from its bracket, at ``dps`` and at
``dps + extra`` digits, and the agreement of the two gives
the certified digits (the order and the steps differ between them).

Units: the model's (lambda/(2 pi) on a foundation).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import gmpy2
import mpmath
import numpy as np
import sympy as sp

from asymptotics import model as M

from .singular import _bits, _illinois, _matpow

__all__ = ["ModelBranch", "branch", "determinant", "singular_points"]



# --------------------------------------------------------------------------- the right-hand side as a program
class _Program:
    """Online Taylor coefficients of a few polynomials in the series of (phi, S, C, h, Q, P).

    Built from SymPy expressions (``cse`` shares their subexpressions): nodes
    are variables, constants, sums and binary products; a positive integer
    power is a chain of products.  Anything else (a function other than
    sin(phi), cos(phi), a negative or fractional power) is a ``ValueError``.
    """

    VARS = ("phi", "S", "C", "h", "Q", "P")

    def __init__(self, exprs: dict, name: str):
        J = M.JET
        S, C = sp.symbols("S C", real=True)
        syms = {J["phi"]: "phi", S: "S", C: "C", J["h"]: "h", J["Q"]: "Q", M.P: "P"}
        rep = {sp.sin(J["phi"]): S, sp.cos(J["phi"]): C}
        keys = list(exprs)
        flat = [sp.expand(exprs[k]).xreplace(rep) for k in keys]
        subs, reduced = sp.cse(flat)
        self.nodes = []  # (kind, payload)
        self.index = {}
        for v in self.VARS:
            self.index[v] = self._add(("var", v))
        cache = {}

        def build(e):
            if e in cache:
                return cache[e]
            if e in syms:
                out = self.index[syms[e]]
            elif e in named:
                out = named[e]
            elif e.is_Number:
                out = self._add(("const", e))
            elif e.is_Add:
                out = self._add(("add", tuple(build(a) for a in e.args)))
            elif e.is_Mul:
                args = [build(a) for a in e.args]
                out = args[0]
                for a in args[1:]:
                    out = self._add(("mul", (out, a)))
            elif e.is_Pow and e.exp.is_Integer and e.exp > 0:
                base = build(e.base)
                out = base
                for _ in range(int(e.exp) - 1):
                    out = self._add(("mul", (out, base)))
            else:
                raise ValueError(f"model {name!r}: {e} is not a polynomial in phi, sin(phi), cos(phi), h, Q and P; "
                                 "the Taylor integrator of the singular points takes polynomials only")
            cache[e] = out
            return out

        named = {}
        for sym, e in subs:
            named[sym] = build(e)
        self.outputs = {k: build(r) for k, r in zip(keys, reduced)}

    def _add(self, node):
        self.nodes.append(node)
        return len(self.nodes) - 1

    def start(self, values: dict):
        """Coefficient lists of every node, with the variables' order-0 values (and the constants' at this precision)."""
        co = [[] for _ in self.nodes]
        for v in self.VARS:
            co[self.index[v]].append(values[v])
        prec = gmpy2.get_context().precision
        if getattr(self, "_const_prec", None) != prec:
            self._consts = {i: gmpy2.mpfr(sp.Rational(pay).p) / gmpy2.mpfr(sp.Rational(pay).q)
                            if pay.is_Rational else gmpy2.mpfr(str(sp.N(pay, int(prec / 3.3) + 10)))
                            for i, (kind, pay) in enumerate(self.nodes) if kind == "const"}
            self._const_prec = prec
        return co

    def step(self, co, j):
        """Append coefficient j of every non-variable node (the variables' coefficient j already there)."""
        zero = gmpy2.mpfr(0)
        for i, (kind, pay) in enumerate(self.nodes):
            if kind == "var":
                continue
            if kind == "const":
                co[i].append(self._consts[i] if j == 0 else zero)
            elif kind == "add":
                co[i].append(sum((co[c][j] for c in pay), zero))
            else:
                a, b = co[pay[0]], co[pay[1]]
                co[i].append(sum((a[t] * b[j - t] for t in range(j + 1)), zero))


# --------------------------------------------------------------------------- the branch
@dataclass(frozen=True)
class ModelBranch:
    """A hinged model's periodic branch of n half-waves on a sheet of length L (the model's unit)."""

    sheet: object
    L_over_lambda: str  # decimal text: L is formed at each working precision
    n: int
    program: _Program

    @property
    def L(self):
        """L at the ambient mpmath precision."""
        return mpmath.mpf(self.L_over_lambda) * 2 * mpmath.pi

    def T(self):
        """The half period L/n at the ambient gmpy2 precision."""
        return gmpy2.mpfr(self.L_over_lambda) * 2 * gmpy2.const_pi() / self.n


def _mode_number(sheet, L):
    from verify.bvp import collocation as C

    g = C.grid(float(L), max(40, int(math.ceil(8 * float(L)))), 1, sheet)
    _, (phi, h, Q) = C.flat_modes(g, 1)[0]
    inner = h[1:-1]
    inner = inner[np.abs(inner) > 1e-8 * np.max(np.abs(inner))]
    return int(np.count_nonzero(np.diff(np.sign(inner)) != 0)) + 1


def branch(sheet, L_over_lambda, n: int | None = None) -> ModelBranch:
    """The periodic branch of ``sheet`` (hinged ends, V even in phi and h) of n half-waves (default: the primary)."""
    from verify.bvp.kernels import kernels

    sheet = M._sheet(sheet)
    if (sheet.left.kind, sheet.right.kind) != ("hinged", "hinged"):
        raise ValueError(f"model {sheet.name!r}: the periodic route takes hinged ends, not "
                         f"{sheet.left.kind}/{sheet.right.kind}")
    k = kernels(sheet)
    J = M.JET
    V = k.exprs["V"]
    for var in (J["phi"], J["h"]):
        if sp.simplify(V - V.subs(var, -var)) != 0:
            raise ValueError(f"model {sheet.name!r}: V must be even in {var} for the branch to be periodic")
    text = str(L_over_lambda)
    if n is None:
        n = _mode_number(sheet, float(text) * 2 * math.pi)
    exprs = {name: k.exprs[name] for name in ("f", "g", "f_phi", "f_h", "f_Q", "f_P", "g_phi", "g_h")}
    return ModelBranch(sheet, text, int(n), _Program(exprs, sheet.name))


def _integrate(br, y0, Z0, targets, dps):
    """Base state y = (phi, psi, h, Q, Jd) and columns Z (6 x c) from s = 0 to each target; [(y, Z), ...]."""
    prog = br.program
    p = int(math.ceil(1.3 * dps)) + 12
    tol = gmpy2.mpfr(10) ** (-(dps + 4))
    y = list(y0)
    Z = Z0
    s = gmpy2.mpfr(0)
    out = []
    P = y0[5]
    one = gmpy2.mpfr(1)
    for target in targets:
        while s < target:
            phi, psi, h, Q, Jd = ([v] for v in y[:5])
            S, C = [gmpy2.sin(y[0])], [gmpy2.cos(y[0])]
            co = prog.start({"phi": y[0], "S": S[0], "C": C[0], "h": y[2], "Q": y[3], "P": P})
            iv = prog.index
            X = np.empty((p + 1,) + Z.shape, dtype=object)
            X[0] = Z
            o = prog.outputs
            for j in range(p):
                if j > 0:
                    S.append(sum(t * phi[t] * C[j - t] for t in range(1, j + 1)) / j)
                    C.append(-sum(t * phi[t] * S[j - t] for t in range(1, j + 1)) / j)
                    co[iv["phi"]].append(phi[j])
                    co[iv["S"]].append(S[j])
                    co[iv["C"]].append(C[j])
                    co[iv["h"]].append(h[j])
                    co[iv["Q"]].append(Q[j])
                    co[iv["P"]].append(gmpy2.mpfr(0))
                prog.step(co, j)
                r = one / (j + 1)
                phi.append(psi[j] * r)
                psi.append(-co[o["f"]][j] * r)
                h.append(S[j] * r)
                Q.append(co[o["g"]][j] * r)
                Jd.append(((one if j == 0 else 0) - C[j]) * r)
                rev = slice(j, None, -1)
                fphi = np.array(co[o["f_phi"]][rev], dtype=object)
                fh = np.array(co[o["f_h"]][rev], dtype=object)
                fQ = np.array(co[o["f_Q"]][rev], dtype=object)
                fP = np.array(co[o["f_P"]][rev], dtype=object)
                gphi = np.array(co[o["g_phi"]][rev], dtype=object)
                gh = np.array(co[o["g_h"]][rev], dtype=object)
                Cr = np.array(C[rev], dtype=object)
                Sr = np.array(S[rev], dtype=object)
                x0, x2, x3, x4 = X[: j + 1, 0], X[: j + 1, 2], X[: j + 1, 3], X[: j + 1, 4]
                X[j + 1, 0] = X[j, 1] * r
                X[j + 1, 1] = -(fphi.dot(x0) + fh.dot(x2) + fQ.dot(x3) + fP.dot(x4)) * r
                X[j + 1, 2] = Cr.dot(x0) * r
                X[j + 1, 3] = (gphi.dot(x0) + gh.dot(x2)) * r
                X[j + 1, 4] = X[0, 4] * 0
                X[j + 1, 5] = Sr.dot(x0) * r
            # step: the last two terms of the base series below tol (relative to 1 + |y|)
            # and those of the linearised columns (relative to their size): the flat state has no base series
            # to measure, and the columns can need shorter steps than the base
            big = max(abs(c[p]) + abs(c[p - 1]) for c in (phi, psi, h, Q))
            scale = 1 + max(abs(v) for v in y[:4])
            hstep = (tol * scale / big) ** (one / (p - 1)) if big > 0 else target - s
            bigZ = max(abs(u) + abs(v) for u, v in zip(X[p].ravel(), X[p - 1].ravel()))
            scaleZ = max(abs(v) for v in Z.ravel())
            if bigZ > 0:
                hstep = min(hstep, (tol * scaleZ / bigZ) ** (one / (p - 1)))
            hstep = min(hstep, target - s)
            ys = []
            for c in (phi, psi, h, Q, Jd):
                acc = c[p]
                for j in range(p - 1, -1, -1):
                    acc = acc * hstep + c[j]
                ys.append(acc)
            acc = X[p]
            for j in range(p - 1, -1, -1):
                acc = acc * hstep + X[j]
            y = ys + [P]
            Z = acc
            s = s + hstep
            if target - s < tol:
                s = target
        out.append((list(y), Z))
    return out


def _solve_base(br, a, guess, dps):
    """(Q0, P, Delta) of the branch state of end angle a, by Newton from ``guess`` = (Q0, P)."""
    T = br.T()
    Q0, P = gmpy2.mpfr(str(guess[0])), gmpy2.mpfr(str(guess[1]))
    a = gmpy2.mpfr(str(a))
    z = gmpy2.mpfr(0)
    Z0 = np.array([[z, z], [z, z], [z, z], [gmpy2.mpfr(1), z], [z, gmpy2.mpfr(1)], [z, z]], dtype=object)
    tol = gmpy2.mpfr(10) ** (-(dps - 4))
    for _ in range(30):
        (y, Z), = _integrate(br, [a, z, z, Q0, z, P], Z0, [T], dps)
        r0, r1 = y[1], y[2]
        a11, a12, a21, a22 = Z[1, 0], Z[1, 1], Z[2, 0], Z[2, 1]
        det = a11 * a22 - a12 * a21
        dQ = (r0 * a22 - a12 * r1) / det
        dP = (a11 * r1 - a21 * r0) / det
        Q0, P = Q0 - dQ, P - dP
        if abs(dQ) + abs(dP) < tol * (1 + abs(P)):
            (y, _), = _integrate(br, [a, z, z, Q0, z, P], Z0, [T], dps)
            return Q0, P, y[4] * br.n
    raise RuntimeError(f"Newton on the base state did not converge at a = {a}")


def _maps(br, a, Q0, P, dps):
    """The maps Phi(T/2), Phi(T), Phi(3T/2), Phi(2T) of the linearised system (6 x 6)."""
    T = br.T()
    z = gmpy2.mpfr(0)
    I6 = np.array([[gmpy2.mpfr(1) if i == j else z for j in range(6)] for i in range(6)], dtype=object)
    res = _integrate(br, [gmpy2.mpfr(str(a)), z, z, Q0, z, P], I6, [T / 2, T, 3 * T / 2, 2 * T], dps)
    return [Z for _, Z in res]


def _det3(B):
    return (B[0, 0] * (B[1, 1] * B[2, 2] - B[1, 2] * B[2, 1]) - B[0, 1] * (B[1, 0] * B[2, 2] - B[1, 2] * B[2, 0])
            + B[0, 2] * (B[1, 0] * B[2, 1] - B[1, 1] * B[2, 0]))


ROWS, COLS = [1, 2, 5], [0, 3, 4]  # dpsi, dh, I at s = L; dphi, dQ, dP free at s = 0


def _end_and_centre(br, maps):
    half, A, three_half, Mp = maps
    n = br.n
    q, odd = divmod(n, 2)
    Mq = _matpow(Mp, q)
    end = A.dot(Mq) if odd else Mq
    # the centre L/2 = n T/2 = j T + T/2 (n odd, j = (n-1)/2) or (n/2) T
    if odd:
        j = (n - 1) // 2
        centre = (half if j % 2 == 0 else three_half).dot(_matpow(Mp, j // 2))
    else:
        j = n // 2
        centre = (A.dot(_matpow(Mp, j // 2)) if j % 2 else _matpow(Mp, j // 2))
    return end, centre


def _cross(r0, r1):
    return np.array([r0[1] * r1[2] - r0[2] * r1[1], r0[2] * r1[0] - r0[0] * r1[2], r0[0] * r1[1] - r0[1] * r1[0]],
                    dtype=object)


def _null_vector(B):
    """The null vector of a 3 x 3 matrix of rank 2: the largest cross product of two of its rows."""
    cands = [_cross(B[0], B[1]), _cross(B[0], B[2]), _cross(B[1], B[2])]
    return max(cands, key=lambda w: max(abs(v) for v in w))


def determinant(br, a, guess, dps):
    """(D, Q0, P, Delta, parity) at end angle a: the fixed-Delta determinant, normalised by its columns' scale."""
    with gmpy2.context(gmpy2.get_context(), precision=_bits(dps)):
        Q0, P, Delta = _solve_base(br, a, guess, dps)
        end, centre = _end_and_centre(br, _maps(br, a, Q0, P, dps))
        B = end[np.ix_(ROWS, COLS)]
        scale = max(abs(v) for v in B.ravel())
        D = _det3(B / scale)
        w = _null_vector(B)
        z0 = np.array([gmpy2.mpfr(0)] * 6, dtype=object)
        z0[COLS] = w
        zc = centre.dot(z0)
        # dh odd about the centre: dh(0) = dpsi(0) = 0 there; dh even: dphi(0) = dQ(0) = 0
        norm = max(abs(v) for v in zc[:4])
        e_odd, e_even = abs(zc[2]) + abs(zc[1]), abs(zc[0]) + abs(zc[3])
        parity = "odd" if e_odd < e_even else "even"
        if min(e_odd, e_even) > norm * gmpy2.mpfr(10) ** -6:
            parity = "mixed"
        return (mpmath.mpf(str(D)), mpmath.mpf(str(Q0)), mpmath.mpf(str(P)), mpmath.mpf(str(Delta)), parity)


def _flat_kernel_ratio(br, P, free, row, length, dps):
    """-Z[row, free[0]] / Z[row, free[1]]: the ratio of the two free end values of the flat state's mode at load P.

    The flat state's linearised system is shot from s = 0 with unit columns in the two ``free`` components; at the
    load of a flat-state mode the 2 x 2 block of the end (or centre) conditions is singular, so one ``row`` of it
    gives the mode's ratio (second free value per unit first).
    """
    with gmpy2.context(gmpy2.get_context(), precision=_bits(dps)):
        z, one = gmpy2.mpfr(0), gmpy2.mpfr(1)
        Z0 = np.array([[z, z] for _ in range(6)], dtype=object)
        Z0[free[0], 0] = one
        Z0[free[1], 1] = one
        (_, Z), = _integrate(br, [z, z, z, z, z, gmpy2.mpfr(str(P))], Z0, [length], dps)
        return -Z[row, 0] / Z[row, 1]


def _start(br, a, dps):
    """(Q0, P, Delta) at small end angle a: the lowest onset load and its flat mode's Q0/phi0, then Newton.

    The branch's n half-waves were counted on the lowest flat-state mode (:func:`_mode_number`), so its load is
    the lowest onset load; a failure to converge from it is an error, not a cue to try another mode.
    """
    from verify.references.onset import onset_loads

    L = float(br.L_over_lambda) * 2 * math.pi
    P = mpmath.mpf(onset_loads(br.sheet, L=L, count=1)[0].P)
    with gmpy2.context(gmpy2.get_context(), precision=_bits(dps)):
        ratio = _flat_kernel_ratio(br, P, (0, 3), 1, br.T(), dps)  # dphi0, dQ0 free; psi(T) = 0
        return _solve_base(br, a, (mpmath.mpf(str(ratio)) * a, P), dps)


@dataclass(frozen=True)
class ModelSingularPoint:
    """One singular point of the periodic branch: end angle a, Delta, P (decimal strings), parity, digits."""

    parity: str
    a: str
    Delta_over_lambda: str
    P: str
    digits: float


def _certify(make_f, x0, x1, dps_scan, dps, extra):
    """A root of D in [x0, x1] (a sign change at ``dps_scan`` digits), at ``dps`` and at ``dps + extra`` digits.

    ``make_f(d)`` returns D at d digits (a closure that follows the branch,
    its Newton guess updated at each call).  The Illinois method first
    brackets the root at ``dps_scan`` digits to its rounding level; each
    higher precision then starts from that bracket, widened until D changes
    sign across it (the root moves by the lower precision's rounding only), so
    it needs a few evaluations, not a bisection from the scan's bracket.
    Returns [root at dps, root at dps + extra].
    """
    with mpmath.workdps(dps_scan):
        f = make_f(dps_scan)
        x0, x1 = mpmath.mpf(x0), mpmath.mpf(x1)
        root, width = _illinois(f, x0, x1, f(x0), f(x1), mpmath.mpf(10) ** (-dps_scan + 3))
    found = []
    for d in (dps, dps + extra):
        with mpmath.workdps(d):
            f = make_f(d)
            w = max(mpmath.mpf(width), abs(root) * mpmath.mpf(10) ** (-dps_scan + 6))
            for _ in range(8):
                lo, hi = max(root - w, x0), min(root + w, x1)
                flo, fhi = f(lo), f(hi)
                if mpmath.sign(flo) != mpmath.sign(fhi):
                    break
                w *= 100
            else:
                raise RuntimeError(f"the sign change of D near {mpmath.nstr(root, 12)} found at {dps_scan} digits "
                                   f"is not seen at {d} digits")
            found.append(_illinois(f, lo, hi, flo, fhi, mpmath.mpf(10) ** (-d + 3))[0])
    return found


def singular_points(sheet, L_over_lambda, Delta_over_L_max: float = 0.1, *, dps: int = 30, extra: int = 15,
                    dps_scan: int = 20, scan: int = 48) -> list:
    """Every singular point of the periodic branch with Delta/L <= ``Delta_over_L_max``, certified at two precisions.

    Returns a list of :class:`ModelSingularPoint` in increasing Delta.  The
    scan takes ``scan`` end angles up to the one of Delta_over_L_max (at
    ``dps_scan`` digits); two zeros of D closer than one scan step would be
    missed (the solver's route, :func:`verify.bvp.primary.singular_points`,
    is the independent count).
    """
    lam = 2 * mpmath.pi
    L = mpmath.mpf(str(L_over_lambda)) * lam
    br = branch(sheet, L_over_lambda)
    # the end angle of Delta_max: Delta/L ~ a^2/4 at small a; found along the scan
    a_lo = mpmath.mpf("0.02")
    Q0, P, _ = _start(br, float(a_lo), dps_scan)
    guess = (Q0, P)
    rows = []
    a = a_lo
    da = 2 * mpmath.sqrt(Delta_over_L_max) * 1.3 / scan
    prev = None
    while True:
        with mpmath.workdps(dps_scan):
            D, Q0, P, Delta, par = determinant(br, a, guess, dps_scan)
        rows.append((a, D, Q0, P, Delta, par))
        if prev is not None:  # extrapolate the next guess
            guess = (2 * Q0 - prev[2], 2 * P - prev[3])
        else:
            guess = (Q0, P)
        prev = rows[-1]
        if Delta / L > Delta_over_L_max:
            break
        a += da
    points = []
    for (a0, D0, Qa, Pa, _, _), (a1, D1, _, _, _, _) in zip(rows, rows[1:]):
        if mpmath.sign(D0) == mpmath.sign(D1):
            continue
        g = [(Qa, Pa)]

        def make_f(d, g=g):
            def f(x):
                D, Q, P, _, _ = determinant(br, x, g[0], d)
                g[0] = (Q, P)
                return D
            return f

        found = []
        for d, root in zip((dps, dps + extra), _certify(make_f, a0, a1, dps_scan, dps, extra)):
            with mpmath.workdps(d):
                D, Q, P, Dl, par = determinant(br, root, g[0], d)
                found.append((root, Dl, P, par))
        (r1, Dl1, P1, par1), (r2, Dl2, P2, par2) = found
        with mpmath.workdps(dps + extra):
            lam = 2 * mpmath.pi
            digits = min(float(-mpmath.log10(abs(u / v - 1))) if u != v else dps + extra
                         for u, v in ((r1, r2), (Dl1, Dl2), (P1, P2)))
            if Dl2 / L <= Delta_over_L_max:
                points.append(ModelSingularPoint(par2, mpmath.nstr(r2, dps + extra), mpmath.nstr(Dl2 / lam, dps + extra),
                                                 mpmath.nstr(P2, dps + extra), min(digits, dps)))
    return points




# --------------------------------------------------------------------------- clamped ends: shooting to the centre
def clamped_branch(sheet, L_over_lambda) -> ModelBranch:
    """The symmetric primary branch of a clamped-clamped model with V even in phi (shooting to the centre).

    With both ends clamped the branch is not periodic, but it is symmetric
    about the centre (s -> -s, phi -> -phi, Q -> -Q, h -> h, a symmetry when
    V is even in phi): from the left end (phi = h = 0, unknown phi' = b,
    Q0 and P) the base state reaches phi = Q = 0 at s = L/2.  The branch is
    parametrised by b; ``n`` is 0 (not a count of half-waves).
    """
    from verify.bvp.kernels import kernels

    sheet = M._sheet(sheet)
    if (sheet.left.kind, sheet.right.kind) != ("clamped", "clamped"):
        raise ValueError(f"model {sheet.name!r}: the clamped route takes clamped ends, not "
                         f"{sheet.left.kind}/{sheet.right.kind}")
    k = kernels(sheet)
    V = k.exprs["V"]
    phi = M.JET["phi"]
    if sp.simplify(V - V.subs(phi, -phi)) != 0:
        raise ValueError(f"model {sheet.name!r}: V must be even in phi for the branch to be symmetric")
    exprs = {name: k.exprs[name] for name in ("f", "g", "f_phi", "f_h", "f_Q", "f_P", "g_phi", "g_h")}
    return ModelBranch(sheet, str(L_over_lambda), 0, _Program(exprs, sheet.name))


def _half(br):
    return gmpy2.mpfr(br.L_over_lambda) * gmpy2.const_pi()  # L/2 = (L/lambda) pi


def _solve_clamped(br, Delta, guess, dps):
    """(b, Q0, P) of the symmetric clamped state of displacement Delta, by Newton from ``guess`` = (b, Q0, P).

    Conditions phi(L/2) = Q(L/2) = 0 and 2 int_0^(L/2) (1 - cos phi) = Delta; the derivatives are the
    linearised system's columns dpsi0, dQ0, dP (the constraint's is twice its running integral I).  The
    displacement, not the end curvature b, is the parameter: b is not monotonic along the branch.
    """
    z, one = gmpy2.mpfr(0), gmpy2.mpfr(1)
    b, Q0, P = (gmpy2.mpfr(str(v)) for v in guess)
    Delta = gmpy2.mpfr(str(Delta))
    Z0 = np.array([[z, z, z], [one, z, z], [z, z, z], [z, one, z], [z, z, one], [z, z, z]], dtype=object)
    tol = gmpy2.mpfr(10) ** (-(dps - 4))
    start = (b, Q0, P)
    for _ in range(30):
        if max(abs(u - v) for u, v in zip((b, Q0, P), start)) > 1 + abs(start[2]):
            # the shot grows like exp(L/4): a guess off the branch's basin runs away, and the Taylor steps with it
            raise RuntimeError(f"Newton on the clamped base state left the neighbourhood of its guess at Delta = "
                               f"{mpmath.nstr(mpmath.mpf(str(Delta)), 10)} (b, Q0, P) = "
                               f"{tuple(float(v) for v in start)}: the guess is off the branch")
        (y, Z), = _integrate(br, [z, b, z, Q0, z, P], Z0, [_half(br)], dps)
        r = np.array([y[0], y[3], 2 * y[4] - Delta], dtype=object)
        A = np.array([Z[0], Z[3], 2 * Z[5]], dtype=object)
        det = _det3(A)
        if det == 0:
            break
        step = []
        for c in range(3):  # Cramer's rule
            Ac = A.copy()
            Ac[:, c] = r
            step.append(_det3(Ac) / det)
        b, Q0, P = b - step[0], Q0 - step[1], P - step[2]
        if sum(abs(v) for v in step) < tol * (1 + abs(P)):
            return b, Q0, P
    raise RuntimeError(f"Newton on the clamped base state did not converge at Delta = {Delta}")


# the class with the branch's symmetry (dh even: dphi = dQ = 0 and half the constraint at the centre) carries dP;
# the other (dh odd: dh = dpsi = 0 at the centre) has dP = 0.  Free at the clamped end: dpsi, dQ (and dP).
_CLAMPED = {"even": ([0, 3, 5], [1, 3, 4]), "odd": ([2, 1], [1, 3])}


def clamped_determinants(br, Delta, guess, dps):
    """({parity: D}, (b, Q0, P)) at displacement Delta; each D normalised by its matrix's largest entry."""
    with gmpy2.context(gmpy2.get_context(), precision=_bits(dps)):
        b, Q0, P = _solve_clamped(br, Delta, guess, dps)
        z = gmpy2.mpfr(0)
        I6 = np.array([[gmpy2.mpfr(1) if i == j else z for j in range(6)] for i in range(6)], dtype=object)
        (_, Phi), = _integrate(br, [z, gmpy2.mpfr(str(b)), z, Q0, z, P], I6, [_half(br)], dps)
        out = {}
        for parity, (rows, cols) in _CLAMPED.items():
            B = Phi[np.ix_(rows, cols)]
            B = B / max(abs(v) for v in B.ravel())
            out[parity] = mpmath.mpf(str(_det3(B) if len(rows) == 3 else B[0, 0] * B[1, 1] - B[0, 1] * B[1, 0]))
        return out, tuple(mpmath.mpf(str(v)) for v in (b, Q0, P))


def _solver_seeds(sheet, L_over_lambda, Delta_max):
    """(Delta) -> (b, Q0, P) of the solver's primary branch (float64), and the Delta it reaches.

    The clamped branch is followed by shooting over L/2, whose linearisation
    grows like exp(L/4): at L/lambda = 10.5 an extrapolated guess falls out of
    Newton's basin once the fold localises.  The solver's state at the same
    Delta (Newton on the collocation grid from the nearest continuation point)
    is within its grid error of the branch, well inside the basin.
    """
    from verify.bvp import collocation as C
    from verify.bvp.primary import primary_branch

    L = float(L_over_lambda) * 2 * math.pi
    start, pts = primary_branch(sheet, L, float(Delta_max), 36)
    Ds = np.array([p.Delta for p in pts])
    first = float(Ds.min())

    def seed(Delta):
        j = int(np.argmin(np.abs(Ds - float(Delta))))
        sol = C.newton(start.g, pts[j].y[:-1], float(Delta))
        # the grid runs from s = +L/2 (node 0) to s = -L/2 (the last node), the shot from s = -L/2
        b = float((start.g.D @ sol.phi)[-1])
        return b, float(sol.Q[-1]), float(sol.P)

    return seed, float(Ds.max()), pts.stopped, first


def clamped_singular_points(sheet, L_over_lambda, Delta_over_L_max: float = 0.1, *, dps: int = 30, extra: int = 15,
                            dps_scan: int = 20, scan: int = 48, reach: list | None = None, min_digits: float = 20) -> list:
    """The singular points of a clamped model's symmetric primary branch, certified at two precisions.

    Each parity class has its own determinant (:data:`_CLAMPED`), so the
    parity of each point is that of the determinant that vanishes.  The scan
    is in Delta, ``scan`` equal steps up to ``Delta_over_L_max`` L; at each
    step Newton in (b, Q0, P) starts from the solver's state at that Delta
    (:func:`_solver_seeds`), so the scan ends where the solver's branch does
    (``reach``, if given a list, receives (Delta_over_lambda reached, why)),
    after a geometric lead-in from the solver's first state.  The shot's
    condition grows like exp(L/4): a point whose two precisions agree to
    fewer than ``min_digits`` digits is certified again ``extra`` digits
    higher, up to three times.  ``a`` of each point is its end curvature b.
    """
    L_lam = mpmath.mpf(str(L_over_lambda))
    br = clamped_branch(sheet, L_over_lambda)
    with mpmath.workdps(dps_scan):
        L = 2 * mpmath.pi * L_lam
        Ds_grid = [L * Delta_over_L_max * mpmath.mpf(i) / scan for i in range(1, scan + 1)]
    seed, top, stopped, first = _solver_seeds(sheet, L_over_lambda, Delta_over_L_max * float(L))
    if reach is not None:
        reach.append((top / (2 * math.pi), "" if top >= float(Ds_grid[-1]) * (1 - 1e-9) else stopped))
    # below the first equal step, a geometric lead-in from where the solver's branch starts: on a long sheet the
    # first point (Delta ~ lambda^2/L) can lie below one step
    with mpmath.workdps(dps_scan):
        lead, x = [], mpmath.mpf(first)
        while x < Ds_grid[0] / 1.5:
            lead.append(x)
            x *= 2
    Ds_grid = [Dl for Dl in lead + Ds_grid if float(Dl) <= top]
    rows = []
    for Dl in Ds_grid:
        with mpmath.workdps(dps_scan):
            dets, state = clamped_determinants(br, Dl, seed(Dl), dps_scan)
        rows.append((Dl, dets, state))
    points = []
    for (D0, d0, st0), (D1, d1, _) in zip(rows, rows[1:]):
        for parity in ("odd", "even"):
            if mpmath.sign(d0[parity]) == mpmath.sign(d1[parity]):
                continue
            g = [st0]

            def make_f(d, g=g, parity=parity):
                def f(x):
                    try:  # from the last state: one or two Newton steps once the bracket is tight
                        dets, st = clamped_determinants(br, x, g[0], d)
                    except RuntimeError:  # a whole scan step away on a steep branch: from the solver's state
                        dets, st = clamped_determinants(br, x, seed(x), d)
                    g[0] = st
                    return dets[parity]
                return f

            # the shot's conditioning grows with L: where the two precisions agree to fewer than ``min_digits``
            # digits, both are raised by ``extra`` (at most three times)
            d_lo = dps
            for _ in range(4):
                found = []
                for d, root in zip((d_lo, d_lo + extra), _certify(make_f, D0, D1, dps_scan, d_lo, extra)):
                    with mpmath.workdps(d):
                        _, st = clamped_determinants(br, root, g[0], d)
                        found.append((root, st[0], st[2]))
                (r1, b1, P1), (r2, b2, P2) = found
                with mpmath.workdps(d_lo + extra):
                    # Delta and P (the end curvature b passes through 0 along a clamped branch: no relative digits)
                    digits = min(float(-mpmath.log10(abs(u / v - 1))) if u != v else d_lo + extra
                                 for u, v in ((r1, r2), (P1, P2)))
                if digits >= min_digits:
                    break
                d_lo += extra
            with mpmath.workdps(d_lo + extra):
                lam = 2 * mpmath.pi
                points.append(ModelSingularPoint(parity, mpmath.nstr(b2, d_lo + extra), mpmath.nstr(r2 / lam, d_lo + extra),
                                                 mpmath.nstr(P2, d_lo + extra), min(digits, d_lo)))
    points.sort(key=lambda p: mpmath.mpf(p.Delta_over_lambda))
    return points
