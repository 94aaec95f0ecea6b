"""The primary branch of any model: born from the flat state's lowest buckling mode, followed in Delta.

The primary branch is the branch born first from the flat state.  For the
paper's sheet it is the exact periodic wrinkle of mode
:func:`asymptotics.wrinkle.primary_mode`, sampled on the grid
(:func:`verify.bvp.collocation.periodic_guess`); for any other model it
starts from the lowest flat-state mode of the discrete problem
(:func:`verify.bvp.collocation.onset_guess`, whose load agrees with the
characteristic determinant of :mod:`verify.references.onset`).  Newton's
solution at the small displacement ``Delta0`` is then followed by
pseudo-arclength continuation (:func:`verify.bvp.continuation.continue_branch`)
up to ``Delta_max``, stopping at self-contact or where the grid no longer
resolves the state.

Lengths in the model's unit (lambda/(2 pi) on a foundation, the sheet's
length without one).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from . import collocation as C

__all__ = ["primary_branch", "primary_state", "start_displacement"]


def start_displacement(model, L: float) -> float:
    """Where the continuation starts: 0.02 pi^2/L on a foundation (transitions' and the scenes' start), 1e-4 L without."""
    return 0.02 * math.pi**2 / L if model.has_foundation else 1e-4 * L


def _grid(model, L, ppw):
    from asymptotics.model import FLUID_HINGED

    if model == FLUID_HINGED:
        # the scenes' grid of the full problem: one element up to 300 nodes, elements of one wavelength from
        # L/lambda = 4 on, in the symmetric class
        return C.grid_for(L, ppw, symmetry="even" if L / (2 * math.pi) >= 4 else None)
    if not model.has_foundation:
        # one element of degree 40 per half-wave of the lowest flat-state mode (sqrt(P_1) L / pi of them,
        # from a coarse grid), at most 64.  Measured on the elastica's first branches against the closed forms
        # in K and E up to Delta = 0.9 L (tests/test_bvp_kernels.py): P to <= 5.3e-13 with pinned ends
        # (degree 40; 1.7e-10 at degree 32), 2.8e-14 clamped-clamped (two half-waves, degree 64), 2.4e-13
        # clamped-free (degree 40); beyond 64 the round-off floor of D^2 (~ eps p^4) passes 1e-12.
        P1 = C.flat_modes(C.grid(float(L), 24, 1, model), 1)[0][0]
        halfwaves = math.sqrt(max(P1, 0.0)) * L / math.pi
        return C.grid(float(L), int(min(64, 40 * max(1, math.ceil(halfwaves - 1e-6)))), 1, model)
    return C.grid_for(L, ppw, model=model)


@lru_cache(maxsize=8)
def primary_branch(model, L: float, Delta_max: float, ppw: int = 36):
    """(start, points): the first solution and the continued branch (a :class:`verify.bvp.continuation.Branch`)."""
    from asymptotics import wrinkle as W
    from asymptotics.model import FLUID_HINGED
    from verify.scenes._compute import _stop

    from .continuation import continue_branch

    model = C.model_of(model)
    C.validate(L=L)
    g = _grid(model, L, ppw)
    D0 = start_displacement(model, L)
    if model == FLUID_HINGED:  # as the scenes and transitions start it (the mode by primary_mode)
        start = C.solve(L, D0, N=g.p, n=W.primary_mode(L), elements=g.elements)
    else:
        start = C.newton(g, _start_guess(model, g, D0), D0)
    stop = _stop if model.has_foundation else None
    pts, _ = continue_branch(start, Delta_max, ds_max=0.1 if model.has_foundation else 0.02 * L, locate=False,
                             anti=False, stop=stop)
    return start, pts


def primary_state(model, L: float, Delta: float, ppw: int = 36):
    """The solution on the primary branch at ``Delta``: Newton at fixed Delta from the branch's nearest point.

    ``ValueError`` if Delta lies beyond the branch's reach (it says where and why the branch stopped).
    """
    model = C.model_of(model)
    C.validate(L=L, Delta=Delta)
    if not Delta > 0:
        raise ValueError(f"Delta must be > 0 on the primary branch, got {Delta!r}")
    Dmax = math.ceil(Delta / L * 200 + 1e-9) / 200 * L
    start, pts = primary_branch(model, float(L), float(Dmax), ppw)
    reach = max(p.Delta for p in pts)
    if Delta > reach * (1 + 1e-12):
        raise ValueError(f"Delta must lie in (0, {reach:.6g}] on the primary branch of model {model.name!r} at "
                         f"L = {L:.6g} (the continuation stops there: {pts.stopped}), got {Delta!r}")
    Ds = np.array([p.Delta for p in pts])
    j = int(np.argmin(np.abs(Ds - Delta)))
    return C.newton(start.g, pts[j].y[:-1], float(Delta))


def _start_guess(model, g, D0):
    """The start of the primary branch on grid g: the exact wrinkle for the paper's model, else the flat mode."""
    from asymptotics.model import FLUID_HINGED

    return C.periodic_guess(g, D0) if model == FLUID_HINGED else C.onset_guess(g, D0)


def _located(model, L, Delta_max, ppw, symmetry):
    from .continuation import continue_branch

    g = C.grid_for(L, ppw, symmetry=symmetry, model=model)
    D0 = start_displacement(model, L)
    start = C.newton(g, _start_guess(model, g, D0), D0, symmetry=symmetry)
    pts, sings = continue_branch(start, Delta_max, ds_max=0.1, locate=True, anti=True)
    return [(sp.Delta, sp.P, sp.parity, sp.kind) for sp in sings], pts.stopped, g.N + 1


def singular_points(model, L: float, Delta_max: float, ppw: int = 36) -> dict:
    """The singular points of the primary branch at fixed Delta, located by the solver, with their grid digits.

    The branch is followed in its own symmetry class (that of the lowest
    flat-state mode, :func:`verify.references.onset.onset_loads`) with the
    symmetry-breaking points located as well
    (:func:`verify.bvp.continuation.continue_branch`), on the grid of
    ``ppw`` nodes per wavelength and again on 5/4 of it; ``digits`` is the
    number of digits of Delta on which the two agree.  These are float64
    solver values (about 1e-9 at best), not certified: the certified route
    (two mpmath precisions) exists for the paper's model only
    (:mod:`verify.references.singular`).  Models on a foundation with
    reflection-symmetric ends; lengths in the model's unit.

    Returns ``{"points": [{"Delta", "P", "parity", "kind", "digits"}], "stopped", "nodes"}``.
    """
    from verify.references.onset import onset_loads

    model = C.model_of(model)
    C.validate(L=L)
    if not model.has_foundation:
        raise ValueError(f"model {model.name!r}: singular points of the primary branch are computed on a foundation "
                         "(elements of one wavelength)")
    if not C.kernels(model).reflection_symmetric:
        raise ValueError(f"model {model.name!r}: its ends or energy are not mirror-symmetric, so the branch has no "
                         "symmetry class to follow")
    parity = onset_loads(model, L=L, count=1)[0].parity
    if parity not in ("even", "odd"):
        raise ValueError(f"model {model.name!r}: its flat-state mode has no parity ({parity!r}), so the branch has "
                         "no symmetry class to follow")
    coarse, stopped, nodes = _located(model, L, Delta_max, ppw, parity)
    fine, _, _ = _located(model, L, Delta_max, int(math.ceil(ppw * 5 / 4)), parity)
    out = []
    for D, P, par, kind in coarse:
        digits = None
        # its partner on the finer grid: the nearest point of the same parity (a point one grid misses must not
        # shift the pairing of the others)
        near = [f for f in fine if f[2] == par]
        if near:
            Df = min(near, key=lambda f: abs(f[0] - D))[0]
            diff = abs(Df - D) / abs(D)
            digits = int(math.floor(-math.log10(diff))) if diff > 0 else 16
        out.append({"Delta": D, "P": P, "parity": par, "kind": kind, "digits": digits})
    return {"points": out, "stopped": stopped, "nodes": nodes, "class": parity}
