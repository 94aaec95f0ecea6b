"""The flat state's buckling loads for any model: the characteristic determinant at mpmath precision.

About the flat state phi = h = Q = 0 the model's first-order system
(:func:`asymptotics.model.governing`) is linear with constant coefficients
in y = (phi, phi', h, Q):  y' = A(P) y.  Its solutions are y(s) = exp(A (s + L/2)) y(-L/2),
and the model's end conditions, linearised, are two rows B_left y(-L/2) = 0
and two rows B_right y(L/2) = 0.  A load P at which

    D(P) = det [ B_left ; B_right exp(A L) ]

vanishes has a non-trivial flat-state mode: the flat state buckles there.
The roots are bracketed by a scan of the sign of D and refined by the
Illinois method at ``dps`` and at ``dps + extra`` digits; the digits on
which the two agree are reported (the reference certifies itself).  Long
sheets lose about L max|Re r| / ln 10 digits to the growing exponentials of
exp(A L) (r the eigenvalues of A): the working precision is raised by that
much.  The parity is that of the mode's h about s = 0 (for symmetric ends):
each class is solved on its own, on half the sheet.

Units: the model's (lambda/(2 pi) with a foundation, the sheet's length
without one).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath
import numpy as np
import scipy.linalg as sla
import sympy as sp

from asymptotics import model as M

__all__ = ["OnsetLoad", "linear_system", "determinant", "onset_loads"]


@dataclass(frozen=True)
class OnsetLoad:
    """One buckling load of the flat state."""

    P: str  # decimal string at the higher precision
    parity: str  # "even" (symmetric h) or "odd" (antisymmetric h); "none" without a reflection symmetry
    digits: float  # agreeing digits between the two precisions

    def as_dict(self) -> dict:
        return {"P": self.P, "parity": self.parity, "digits": self.digits}


def linear_system(sheet: M.SheetModel):
    """(A(P), B_left, B_right) as SymPy matrices: y' = A y about the flat state, y = (phi, phi', h, Q).

    Raises ``ValueError`` if the system is not linear at the flat state (it
    always is for energies smooth at phi = h = phi' = 0) or has no flat state.
    """
    g = M.governing(sheet)
    J = M.JET
    y = [J["phi"], J["dphi"], J["h"], J["Q"]]
    zero = {J[k]: 0 for k in J}
    for F, name in ((g.F_phi, "phi"), (g.F_h, "h"), (g.F_Q, "Q")):
        if sp.simplify(F.subs(zero)) != 0:
            raise ValueError(f"model {sheet.name!r}: the flat state is not a solution (F_{name} = {F.subs(zero)})")

    def lin(F):
        return {v: sp.diff(F, v).subs(zero) for v in J.values()}

    lphi, lh, lQ = lin(g.F_phi), lin(g.F_h), lin(g.F_Q)
    # F_phi = a ddphi + (terms in y): solve for ddphi; F_h = dh - ...; F_Q = dQ - ...
    a = lphi[J["ddphi"]]
    if a == 0:
        raise ValueError(f"model {sheet.name!r}: the phi equation has no phi'' at the flat state")
    if lphi[J["dh"]] != 0 or lphi[J["dQ"]] != 0 or lh[J["dQ"]] != 0 or lQ[J["dh"]] != 0:
        raise ValueError(f"model {sheet.name!r}: the linearised system couples the derivatives of h and Q")
    row = lambda L_, lead: [-L_[v] / lead for v in y]  # noqa: E731
    A = sp.Matrix([
        [0, 1, 0, 0],
        row(lphi, a),
        row(lh, lh[J["dh"]]),
        row(lQ, lQ[J["dQ"]]),
    ])
    to_y = {M.END_SYMBOLS["phi"]: J["phi"], M.END_SYMBOLS["dphi"]: J["dphi"], M.END_SYMBOLS["h"]: J["h"],
            M.END_SYMBOLS["Q"]: J["Q"]}
    B = {}
    for side in ("left", "right"):
        rows = []
        for c in M.end_conditions(sheet, side):
            c = sp.sympify(c).xreplace(to_y)
            if sp.simplify(c.subs(zero)) != 0:
                raise ValueError(f"model {sheet.name!r}: the {side} end condition {c} does not hold at the flat state")
            rows.append([sp.diff(c, v).subs(zero) for v in y])
        B[side] = sp.Matrix(rows)
    return A, B["left"], B["right"]


@lru_cache(maxsize=None)
def _numeric(sheet):
    A, Bl, Br = linear_system(sheet)
    return sp.lambdify(M.P, A, modules="mpmath"), mpmath.matrix(Bl.tolist()), mpmath.matrix(Br.tolist())


@lru_cache(maxsize=None)
def dispersion_minimum(sheet: M.SheetModel) -> float:
    """min over q > 0 of the load P(q) at which the infinite flat sheet has a mode exp(i q s).

    From det(A(P) - i q) = 0 solved for P (SymPy), minimised over q on (0, 20]
    (a grid and a bracketing refinement); the finite sheet's loads accumulate there.
    """
    A, _, _ = linear_system(sheet)
    q = sp.Symbol("q", positive=True)
    det = sp.expand((A - sp.I * q * sp.eye(4)).det())
    branches = [b for b in sp.solve(det, M.P) if not b.has(sp.I) or sp.simplify(sp.im(b)) == 0]
    if not branches:
        raise ValueError(f"model {sheet.name!r}: no real load P(q) for a flat-state mode exp(i q s)")
    best = None
    for b in branches:
        f = sp.lambdify(q, sp.re(b), "mpmath")
        grid = [mpmath.mpf(j) / 100 for j in range(1, 2001)]
        vals = [f(x) for x in grid]
        j = min(range(len(vals)), key=lambda i: vals[i])
        lo, hi = grid[max(j - 1, 0)], grid[min(j + 1, len(grid) - 1)]
        x = mpmath.findroot(lambda t: mpmath.diff(f, t), (lo + hi) / 2) if 0 < j < len(grid) - 1 else grid[j]
        v = f(x) if lo <= x <= hi else vals[j]
        best = v if best is None else min(best, v)
    return float(max(best, 0))


def _reflection_symmetric(sheet) -> bool:
    """Whether s -> -s maps solutions to solutions in both parity classes (e even in phi, and in (dphi, h))."""
    e = sheet.bound_energy
    S = M.ENERGY_SYMBOLS
    even_phi = sp.simplify(e - e.xreplace({S["phi"]: -S["phi"]})) == 0
    even_dh = sp.simplify(e - e.xreplace({S["dphi"]: -S["dphi"], S["h"]: -S["h"]})) == 0
    return even_phi and even_dh and sheet.left == sheet.right


def _growth(Af, P):
    """max |Re r| over the eigenvalues r of A(P) (mpmath's eig copes with the elastica's double root 0)."""
    return max(abs(mpmath.re(x)) for x in mpmath.eig(mpmath.matrix(Af(P)))[0])


def _length(sheet, L=None, L_over_lambda=None):
    """The length in the model's unit at the working precision (L = 2 pi L/lambda with a foundation)."""
    if (L is None) == (L_over_lambda is None):
        raise ValueError("give exactly one of L and L_over_lambda")
    if L_over_lambda is not None:
        if not sheet.has_foundation:
            raise ValueError(f"model {sheet.name!r} has no foundation (no lambda): give L (in units of the sheet's "
                             "length, so L = 1)")
        return 2 * mpmath.pi * mpmath.mpf(str(L_over_lambda))
    return mpmath.mpf(str(L))


#: Conditions at the centre s = 0 for each parity class of h, in y = (phi, phi', h, Q):
#: even h has phi and Q odd (phi(0) = Q(0) = 0); odd h has phi' and h odd (phi'(0) = h(0) = 0).
_CENTRE = {"even": [[1, 0, 0, 0], [0, 0, 0, 1]], "odd": [[0, 1, 0, 0], [0, 0, 1, 0]]}


def _end_matrix(sheet, P, length, dps, parity=None):
    Af, Bl, Br = _numeric(sheet)
    if parity is not None:
        # half the sheet, [0, L/2], with the class's conditions at the centre
        Bl = mpmath.matrix(_CENTRE[parity])
        half = length
        length = lambda: half() / 2  # noqa: E731
    with mpmath.workdps(dps):
        L, P = length(), mpmath.mpf(P)
        g = _growth(Af, P)
        lost = int(L * g / mpmath.log(10)) + 5
    with mpmath.workdps(dps + lost):
        L = length()
        A = mpmath.matrix(Af(mpmath.mpf(P)))
        R = Br * mpmath.expm(A * L)
        Mx = mpmath.matrix(4, 4)
        for j in range(4):
            Mx[0, j], Mx[1, j] = Bl[0, j], Bl[1, j]
            Mx[2, j], Mx[3, j] = R[0, j], R[1, j]
    return Mx, A, L, g, lost


def _det4(Mx):
    """The 4 x 4 determinant by Laplace expansion: no pivoting, so an exactly singular matrix gives 0
    (mpmath's LU stops with an error there); the working precision covers its cancellation."""
    from itertools import permutations

    total = mpmath.mpf(0)
    for perm in permutations(range(4)):
        inv = sum(1 for i in range(4) for j in range(i + 1, 4) if perm[i] > perm[j])
        term = Mx[0, perm[0]] * Mx[1, perm[1]] * Mx[2, perm[2]] * Mx[3, perm[3]]
        total += -term if inv % 2 else term
    return total


@lru_cache(maxsize=None)
def _numeric_f64(sheet):
    A, Bl, Br = linear_system(sheet)
    return (sp.lambdify(M.P, A, modules="numpy"), np.array(Bl.tolist(), dtype=float),
            np.array(Br.tolist(), dtype=float))


#: Below this growth exp(g L) of the propagator the float64 determinant keeps its sign (a scan needs no
#: more): the cancellation costs g L / ln 10 of float64's 16 digits.
_F64_GROWTH = 20.0


def _scan_determinant(sheet, P, Lv, parity):
    """D(P) in float64 where the propagator's growth allows (the sign scan), else at 20 digits."""
    Af, Bl, Br = _numeric_f64(sheet)
    A = np.array(Af(float(P)), dtype=float)
    L = float(Lv) / (2 if parity is not None else 1)
    g = float(np.max(np.abs(np.linalg.eigvals(A).real)))
    if g * L > _F64_GROWTH:
        return None
    if parity is not None:
        Bl = np.array(_CENTRE[parity], dtype=float)
    Mx = np.vstack([Bl, Br @ sla.expm(A * L)])
    return float(np.linalg.det(Mx) / np.exp(g * L))


def determinant(sheet: M.SheetModel, P, dps: int = 30, *, L=None, L_over_lambda=None, parity=None):
    """D(P) of the module docstring at ``dps`` digits (the precision is raised for long sheets).

    With ``parity`` ('even' or 'odd' h), the determinant of that class alone, on
    half the sheet with the class's conditions at the centre (symmetric models only).
    """
    length = lambda: _length(sheet, L, L_over_lambda)  # noqa: E731
    Mx, _, Lv, g, lost = _end_matrix(sheet, P, length, dps, parity)
    with mpmath.workdps(dps + lost):
        # normalised by the growth so that D is O(1) across P
        return _det4(Mx) / mpmath.exp(Lv * g)


def _illinois(f, a, b, fa, fb, rtol, maxiter=400):
    """The root of f in [a, b] (f(a) f(b) < 0) by the Illinois variant of regula falsi."""
    for _ in range(maxiter):
        c = b - fb * (b - a) / (fb - fa)
        fc = f(c)
        if fc == 0:
            return c
        if fc * fb < 0:
            a, fa = b, fb
        else:
            fa = fa / 2  # the retained end's value is halved: no one-sided stagnation
        b, fb = c, fc
        if abs(b - a) <= rtol * abs(b):
            return b
    raise ArithmeticError(f"onset load: no convergence in {maxiter} steps on [{a}, {b}]")


def _h_fixed_at_both_ends(sheet) -> bool:
    return all(getattr(sheet, side).kind in ("hinged", "clamped") for side in ("left", "right"))


def onset_loads(sheet: M.SheetModel, *, L=None, L_over_lambda=None, count: int = 3, P_max=None, dps: int = 30,
                extra: int = 15, samples: int = 120) -> list:
    """The ``count`` lowest loads at which the flat state buckles, certified at two precisions.

    Parameters
    ----------
    sheet : SheetModel
    L, L_over_lambda : float or str
        The length: ``L`` in the model's unit (lambda/(2 pi) with a foundation; the
        sheet's length, so 1, without one), or ``L_over_lambda`` (foundation models;
        exact decimal: L = 2 pi L/lambda at each working precision).
    count : int
        How many loads, lowest first.
    P_max : float, optional
        End of the scan in P (default: 6 with a foundation, 400/L^2 without one).
    dps, extra : int
        The two precisions, ``dps`` and ``dps + extra``.
    samples : int
        Points of the sign scan of D(P) on [P_lo, P_max], P_lo the infinite
        sheet's minimum load (:func:`dispersion_minimum`), clustered
        quadratically at P_lo, when h = 0 at both ends (hinged or clamped:
        then no load lies below P_lo, since with u = dh, u u' = 0 at the ends,
        int u'^2 = -int u u'' and int u''^2 + int u^2 >= 2 int u'^2); with an
        end where h is free, edge modes lie below P_lo (a free end on a
        Winkler foundation: P = 1), and ``samples - 1`` more points scan
        (0, P_lo) evenly first.  Around a local minimum of |D| without a sign
        change (two close roots) the scan is refined 10-fold, three times.
        For a reflection-symmetric model with equal ends each parity class of
        h is scanned alone (half the sheet, the class's conditions at the
        centre), which separates the close pairs of opposite parity.

    Returns
    -------
    list of OnsetLoad
    """
    length = lambda: _length(sheet, L, L_over_lambda)  # noqa: E731
    classes = ("even", "odd") if _reflection_symmetric(sheet) else (None,)
    P_lo = mpmath.mpf(dispersion_minimum(sheet))
    with mpmath.workdps(20):
        Lv = length()
        if not Lv > 0:
            raise ValueError(f"L must be > 0, got {Lv}")
        P_max = mpmath.mpf(6 if sheet.has_foundation else 400 / Lv**2) if P_max is None else mpmath.mpf(P_max)
        # clustered quadratically at the infinite sheet's minimum load, where the finite
        # sheet's loads accumulate (a spacing of (P_max - P_lo)/samples^2 there)
        width = P_max - P_lo
        pts = [P_lo + width * (mpmath.mpf(j) / samples) ** 2 for j in range(samples + 1)]
        # one cell below P_lo: a load at P_lo itself (L = N pi, hinged) lies inside the scan
        pts[0] = P_lo - width / samples**2
        if not _h_fixed_at_both_ends(sheet) and P_lo > 0:
            # an end where h is free has edge modes below the infinite sheet's minimum load (a free end on a
            # Winkler foundation buckles at P = 1, half the bulk load 2): the scan starts at P = 0
            pts = [P_lo * mpmath.mpf(j) / samples for j in range(1, samples)] + pts
        found = []
        for cls in classes:
            def D(P, cls=cls):
                v = _scan_determinant(sheet, P, Lv, cls)
                return mpmath.mpf(v) if v is not None else \
                    determinant(sheet, P, 20, L=L, L_over_lambda=L_over_lambda, parity=cls)
            stack = [(pts, [D(P) for P in pts], 0)]
            while stack:
                xs, fs, depth = stack.pop()
                for i in range(len(xs) - 1):
                    if fs[i] == 0 and 0 < i:
                        # a root on the grid point itself: bracket it by its neighbours
                        found.append((xs[i - 1], xs[i + 1], cls))
                    elif fs[i] * fs[i + 1] < 0:
                        found.append((xs[i], xs[i + 1], cls))
                if depth >= 3:
                    continue
                for i in range(1, len(xs) - 1):
                    # |D| has a local minimum at x_i without a sign change on either side: an even
                    # number of roots may sit on [x_(i-1), x_(i+1)]; look closer
                    if fs[i] != 0 and abs(fs[i]) <= abs(fs[i - 1]) and abs(fs[i]) <= abs(fs[i + 1]) \
                            and fs[i - 1] * fs[i] > 0 and fs[i] * fs[i + 1] > 0:
                        sub = [xs[i - 1] + (xs[i + 1] - xs[i - 1]) * j / 20 for j in range(21)]
                        stack.append((sub, [fs[i - 1]] + [D(x) for x in sub[1:-1]] + [fs[i + 1]], depth + 1))
    # the scan's sign changes, confirmed at 20 digits (a float64 sign can be rounding next to a pair of
    # roots): a bracket without one there is searched again, in 20 parts, at 20 digits
    confirmed = []
    for a, b, cls in sorted(set(found), key=lambda t: t[0]):
        with mpmath.workdps(20):
            D = lambda P, cls=cls: determinant(sheet, P, 20, L=L, L_over_lambda=L_over_lambda, parity=cls)  # noqa: E731
            xs = [a, b]
            fs = [D(a), D(b)]
            if fs[0] * fs[1] >= 0:
                xs = [a + (b - a) * j / 20 for j in range(21)]
                fs = [fs[0]] + [D(x) for x in xs[1:-1]] + [fs[1]]
            confirmed += [(xs[i], xs[i + 1], cls) for i in range(len(xs) - 1) if fs[i] * fs[i + 1] < 0]
    out = []
    for a, b, cls in confirmed:
        if len(out) >= count and a > sorted(mpmath.mpf(o.P) for o in out)[count - 1]:
            break  # every later bracket lies above the count lowest roots
        roots = []
        for d in (dps, dps + extra):
            with mpmath.workdps(d):
                f = lambda x, d=d: determinant(sheet, x, d, L=L, L_over_lambda=L_over_lambda, parity=cls)  # noqa: E731
                fa, fb = f(mpmath.mpf(a)), f(mpmath.mpf(b))
                if fa * fb >= 0:
                    raise ArithmeticError(f"onset load in [{a}, {b}]: no sign change of D at {d} digits")
                roots.append(_illinois(f, mpmath.mpf(a), mpmath.mpf(b), fa, fb, mpmath.mpf(10) ** (3 - d)))
        with mpmath.workdps(dps + extra):
            diff = abs(roots[1] - roots[0])
            digits = float(min(dps, -mpmath.log10(diff / abs(roots[1])))) if diff else float(dps)
            text = mpmath.nstr(roots[1], dps, min_fixed=-mpmath.inf, max_fixed=mpmath.inf)
        out.append(OnsetLoad(text, cls or "none", round(digits, 1)))
    out = sorted(out, key=lambda o: mpmath.mpf(o.P))[:count]
    if len(out) < count:
        raise ArithmeticError(f"model {sheet.name!r}: found {len(out)} onset loads below P = {P_max}, "
                              f"wanted {count}; raise P_max")
    return out
