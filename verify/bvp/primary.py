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
    if model == FLUID_HINGED:
        start = C.solve(L, D0, N=g.p, n=W.primary_mode(L), elements=g.elements)
    else:
        start = C.newton(g, C.onset_guess(g, D0), D0)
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
