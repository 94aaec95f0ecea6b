"""The solver's pointwise functions, generated from a sheet model's Euler-Lagrange system.

The collocation solver (:mod:`verify.bvp.collocation`) and the second
variation (:mod:`verify.bvp.stability`) discretise one system for every
model, the first-order form of :func:`asymptotics.model.governing`:

    phi'' + f(phi, h, Q, P) = 0,    h' = sin phi,    Q' = g(phi, h),

which holds for every energy density e = phi'^2/2 + V(phi, h) (bending of
unit modulus plus any substrate): then f = -V_phi + P sin phi + Q cos phi
and g = V_h.  This module derives f, g, their partial derivatives (the
Jacobian's entries), e (the energy) and the second derivatives of V (the
second variation) from the model with SymPy, and prints them as NumPy
functions on first use (:func:`kernels`, cached by the model, whose hash is
that of its text form).  Nothing about a particular substrate is written
here.

Printing.  Each expression is collected in sin(phi) and cos(phi) before it
is printed, so that the paper's f = (P + h^2/2) sin phi + Q cos phi is
evaluated as two products and one sum: the rounding of every residual and
Jacobian entry is that of the solver's earlier hand-written form, bit for
bit (checked when this module replaced it; ``tests/test_bvp_kernels.py``
checks the expressions against the model and the entries against finite
differences).

A model whose bending term is not phi'^2/2 (a modulus that depends on phi
or h, or a term in phi' h) is outside this form: :func:`kernels` raises a
``ValueError`` that says so.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from asymptotics import model as M

__all__ = ["Kernels", "kernels", "END_ROWS"]

#: What the solver imposes at an end of each kind: (the phi-equation row, the h/Q-equation row).
#: ``dphi``: phi' = 0 (zero bending moment), ``phi``: phi = 0, ``h``: h = 0, ``Q``: Q = 0.
END_ROWS = {"hinged": ("dphi", "h"), "clamped": ("phi", "h"), "free": ("dphi", "Q")}


@dataclass(frozen=True)
class Kernels:
    """NumPy functions of one model (arrays in, arrays of the same shape out).

    ``f, f_phi, f_h, f_Q, f_P`` take (phi, S, C, h, Q, P); ``g, g_phi, g_h`` and
    ``V_phiphi, V_phih, V_hh`` take (phi, S, C, h); ``a`` (the coefficient of
    dphi^2 in the second variation, V_phiphi - P cos phi + Q sin phi) takes
    (phi, S, C, h, Q, P); ``e`` takes (phi, S, C, dphi, h), where
    S = sin phi and C = cos phi are computed once by the caller for all of them.
    ``f_terms`` are the terms of f, the sin(phi) term first, then the cos(phi)
    term, then the rest: the residual adds them to phi'' in that order.
    ``exprs`` holds the SymPy expressions (symbols of :data:`asymptotics.model.JET`
    and ``P``), ``ends`` the end kinds (left, right).
    """

    model: M.SheetModel
    exprs: dict
    ends: tuple
    f: object
    f_terms: tuple
    f_phi: object
    f_h: object
    f_Q: object
    f_P: object
    g: object
    g_phi: object
    g_h: object
    V_phiphi: object
    V_phih: object
    V_hh: object
    a: object
    e: object

    @property
    def reflection_symmetric(self) -> bool:
        """Whether s -> -s maps the problem to itself (same ends, V even in phi)."""
        J = M.JET
        V = self.exprs["V"]
        return self.ends[0] == self.ends[1] and sp.simplify(V - V.subs(J["phi"], -J["phi"])) == 0


def _broadcasting(fn, nargs):
    """fn with its result broadcast to the arguments' shape (a constant expression prints as a scalar)."""
    def wrapped(*args):
        out = fn(*args)
        if type(out) is np.ndarray:  # an expression in the field arrays (which share one shape)
            return out
        return np.broadcast_to(np.asarray(out, dtype=float), np.broadcast(*args[:nargs]).shape).copy()
    wrapped.__doc__ = fn.__doc__
    return wrapped


_S, _C = sp.symbols("S C", real=True)


def _collected(expr):
    J = M.JET
    return sp.collect(sp.expand(expr), [sp.sin(J["phi"]), sp.cos(J["phi"])])


def _ordered_terms(expr):
    """The terms of a collected sum: the sin(phi) term, the cos(phi) term, then the others (by their text)."""
    J = M.JET
    sin, cos = sp.sin(J["phi"]), sp.cos(J["phi"])
    terms = list(sp.Add.make_args(expr))
    rank = lambda t: (0 if t.has(sin) else 1 if t.has(cos) else 2, sp.sstr(t))  # noqa: E731
    return tuple(sorted(terms, key=rank))


def _printed(expr):
    """The collected expression with sin(phi), cos(phi) as the arguments S, C."""
    J = M.JET
    return expr.xreplace({sp.sin(J["phi"]): _S, sp.cos(J["phi"]): _C})


@lru_cache(maxsize=None)
def kernels(sheet: M.SheetModel | None = None) -> Kernels:
    """The solver's functions for ``sheet`` (default: the paper's), generated once per model."""
    sheet = M._sheet(sheet)
    gov = M.governing(sheet)
    J = M.JET
    phi, dphi, h, Q = J["phi"], J["dphi"], J["h"], J["Q"]
    e = gov.energy
    V = sp.expand(e - dphi**2 / 2)
    if V.has(dphi) or sp.simplify(gov.moment - dphi) != 0:
        raise ValueError(f"model {sheet.name!r}: the solver takes energies phi'^2/2 + V(phi, h) (unit bending "
                         f"modulus, no other phi' term); this model's density is {sp.sstr(sheet.bound_energy)}")
    for side in ("left", "right"):
        kind = getattr(sheet, side).kind
        if kind not in END_ROWS:
            raise ValueError(f"model {sheet.name!r}: the solver takes {', '.join(END_ROWS)} ends, not the "
                             f"{kind} {side} end")
    f = sp.expand(gov.F_phi - J["ddphi"])
    g = sp.expand(J["dQ"] - gov.F_Q)
    if f.has(J["ddphi"], dphi, J["dh"], J["dQ"]) or g.has(J["ddphi"], dphi, J["dh"], J["dQ"], Q):
        raise ValueError(f"model {sheet.name!r}: its Euler-Lagrange system is not of the solver's first-order form")
    exprs = {
        "f": f, "f_phi": sp.diff(f, phi), "f_h": sp.diff(f, h), "f_Q": sp.diff(f, Q), "f_P": sp.diff(f, M.P),
        "g": g, "g_phi": sp.diff(g, phi), "g_h": sp.diff(g, h),
        "V": V, "V_phiphi": sp.diff(V, phi, 2), "V_phih": sp.diff(V, phi, h), "V_hh": sp.diff(V, h, 2),
        "a": sp.diff(V, phi, 2) - M.P * sp.cos(phi) + Q * sp.sin(phi),
        "e": e,
    }
    exprs = {k: _collected(v) for k, v in exprs.items()}
    fns = {}
    for name in ("f", "f_phi", "f_h", "f_Q", "f_P", "a"):
        fns[name] = _broadcasting(sp.lambdify((phi, _S, _C, h, Q, M.P), _printed(exprs[name]), modules="numpy"), 5)
    for name in ("g", "g_phi", "g_h", "V_phiphi", "V_phih", "V_hh"):
        fns[name] = _broadcasting(sp.lambdify((phi, _S, _C, h), _printed(exprs[name]), modules="numpy"), 4)
    fns["f_terms"] = tuple(_broadcasting(sp.lambdify((phi, _S, _C, h, Q, M.P), _printed(t), modules="numpy"), 5)
                           for t in _ordered_terms(exprs["f"]))
    fns["e"] = _broadcasting(sp.lambdify((phi, _S, _C, dphi, h), _printed(exprs["e"]), modules="numpy"), 5)
    return Kernels(sheet, exprs, (sheet.left.kind, sheet.right.kind), **fns)
