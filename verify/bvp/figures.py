"""Data behind the paper's numerical figures, from the full hinged problem (Figs. 4 and 5).

Every function returns plain dicts of NumPy arrays, lists and floats (no
solver objects), for the figure scenes and the audit.  Lengths are in units
of lambda = 2 pi where a key says ``_over_lambda``, else in the toolkit's
units lambda/(2 pi); P in units of (B rho g)^(1/2).

Branches and how they are computed
----------------------------------
* The periodic branch of mode n (the P-minimising mode at onset: n = N for
  L = N pi) has the symmetry class of its profile: h even for n odd, odd for
  n even.  Its singular points at fixed Delta are located on the exact
  periodic state of Sec. III (:func:`asymptotics.wrinkle.periodic_state`
  sampled on the grid), as roots in Delta of a bordered test function of
  two blocks of the collocation Jacobian: the block of the class (its roots
  are where the symmetric fold bifurcates, "the even point" for n odd) and
  the complementary block (symmetry-breaking, lopsided modes, "the odd
  point"); :func:`periodic_singular_points`.  This is 1e-12 accurate, where
  locating the class's own branch point along a continuation is limited to
  ~1e-9 (the corrector there is singular too; see
  :mod:`.continuation`).
* The symmetric fold branches leave the even point, inside the class, in
  both directions: one with the largest deflection at the centre (the
  paper's fold), one with folds at both edges.
* The lopsided branches leave the odd point in the full space (no symmetry
  imposed), in both directions (mirror images).

Every point carries E, P (the multiplier, = dE/dDelta), the index of the
second variation at fixed Delta in the full space (:mod:`.stability`), with
its split by parity, E - E_periodic at the same Delta, the position of the
largest deflection and the gap of the sheet to itself (self-contact ends a
branch: the model has no contact forces, so beyond it the solution is
unphysical).

The transition criterion of Fig. 5
----------------------------------
The paper reads its numerical transition "from the relative height of the
extrema" of the numerical solution.  On the symmetric branch the solution
leaves the periodic family exactly at the even point (the extrema of the
periodic state all have the same height, for any L), so the even point is
the criterion's limit; :func:`fig5_data` also gives, on request, the Delta
where the relative spread of the extrema on the central fold branch first
exceeds a threshold (1 % by default), which is what a finite-resolution
reading of the extrema gives, and the odd point, where the stable solution
leaves the periodic family.
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.optimize import brentq

from asymptotics._validate import check_interval
from asymptotics.wrinkle import periodic_state, primary_mode

from . import continuation as C
from .collocation import (
    Factor,
    Problem,
    Solution,
    energy,
    grid_for,
    interpolate,
    newton,
    periodic_guess,
    profile_xy,
    validate,
)
from .stability import eigenvalues as stability_eigenvalues
from .stability import index as stability_index

__all__ = [
    "LAMBDA",
    "periodic_mode",
    "periodic_singular_points",
    "contact_gap",
    "refine_contact",
    "resolution",
    "extrema_spread",
    "branch_table",
    "fig4_data",
    "fig5_data",
    "follow_branches",
    "long_sheet_accuracy",
    "near_singular",
    "timings",
]

LAMBDA = 2 * math.pi
# the ratio of the wrinkle-to-fold threshold to its first odd precursor in the envelope
# theory (verify.claims.sec_stability): the odd point sits near Delta_F/4
_ODD_FRACTION = 0.25
# an eigenvalue of the second variation counts as resolved above this (see branch_table)
_EIG_RESOLVED = 1e-8


def _check_L_over_lambda(L_over_lambda, lo=1.0):
    validate(L=L_over_lambda)
    check_interval("L_over_lambda", L_over_lambda, lo, 200.0)
    return float(L_over_lambda)


def periodic_mode(L: float) -> tuple[int, str]:
    """(n, symmetry class) of the periodic branch born at onset for length L.

    n = :func:`asymptotics.wrinkle.primary_mode` (the P-minimising mode at
    vanishing amplitude, n = N for L = N pi); the class is 'even'
    (symmetric profile) for n odd, 'odd' for n even.
    """
    validate(L=L)
    n = primary_mode(L)
    return n, ("even" if n % 2 else "odd")


def _grid(L, cls, points_per_wavelength):
    return grid_for(L, points_per_wavelength=points_per_wavelength, symmetry=cls)


# --------------------------------------------------------------------------- diagnostics
def _segments_cross(P1, P2, P3, P4):
    """Whether segments P1P2 and P3P4 (arrays of points, row-wise) properly intersect."""
    def orient(a, b, c):
        return np.sign((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))

    return (orient(P1, P2, P3) * orient(P1, P2, P4) < 0) & (orient(P3, P4, P1) * orient(P3, P4, P2) < 0)


def contact_gap(sol: Solution, per_unit: float = 16.0, min_separation: float = 2.0) -> float:
    """Smallest distance between points of the sheet more than ``min_separation`` apart in arclength; 0 if it crosses itself.

    The sheet (x(s), h(s)) is sampled at ``per_unit`` points per unit length
    (lambda/(2 pi)); pairs of samples closer than 0.3 and far apart along the
    sheet are candidates, and their segments are tested for a proper
    crossing (the model has no contact forces, so a solution may pass
    through itself: that is the end of the physical branch).  inf when no
    candidate pair exists.  The distance's sampling error is below
    (1/per_unit)^2/8 times the curvature.
    """
    from scipy.spatial import cKDTree

    s, x, h = profile_xy(sol, per_unit)
    pts = np.c_[x, h]
    tree = cKDTree(pts)
    pairs = tree.query_pairs(0.3, output_type="ndarray")
    if len(pairs) == 0:
        return math.inf
    pairs = pairs[np.abs(s[pairs[:, 0]] - s[pairs[:, 1]]) > min_separation]
    if len(pairs) == 0:
        return math.inf
    i, j = pairs[:, 0], pairs[:, 1]
    ok = (i + 1 < len(s)) & (j + 1 < len(s))
    if np.any(_segments_cross(pts[i[ok]], pts[i[ok] + 1], pts[j[ok]], pts[j[ok] + 1])):
        return 0.0
    return float(np.min(np.hypot(x[i] - x[j], h[i] - h[j])))


def resolution(sol: Solution) -> float:
    """Relative size of the last two Chebyshev coefficients of phi, element by element (max).

    Below ~1e-10 the grid resolves the solution to the collocation's
    round-off; a growing value flags a fold too sharp for the grid.
    """
    g = sol.g
    p = g.p
    worst = 0.0
    phi = sol.phi
    scale = max(np.max(np.abs(phi)), 1e-300)
    for e in range(g.elements):
        f = phi[e * (p + 1): (e + 1) * (p + 1)][::-1]  # increasing s: Chebyshev order
        c = np.polynomial.chebyshev.chebfit(np.cos(np.pi * np.arange(p, -1, -1) / p), f, p)
        worst = max(worst, float((abs(c[-1]) + abs(c[-2])) / scale))
    return worst


def extrema_spread(sol: Solution, per_unit: float = 16.0) -> float:
    """(max - min)/max of |h| at its interior local extrema (0 for any periodic state)."""
    g = sol.g
    s = np.linspace(-0.5 * g.L, 0.5 * g.L, int(per_unit * g.L) + 1)
    h = interpolate(g, sol.h, s)
    a = np.abs(h)
    i = np.flatnonzero((a[1:-1] >= a[:-2]) & (a[1:-1] >= a[2:])) + 1
    if len(i) < 2:
        return 0.0
    # refine each extremum by a parabola through its three samples
    y0, y1, y2 = a[i - 1], a[i], a[i + 1]
    den = y0 - 2 * y1 + y2
    with np.errstate(divide="ignore", invalid="ignore"):
        peak = np.where(den != 0, y1 - 0.125 * (y2 - y0) ** 2 / den, y1)
    return float((peak.max() - peak.min()) / peak.max())


def _s_of_max(sol: Solution, per_unit: float = 16.0):
    g = sol.g
    s = np.linspace(-0.5 * g.L, 0.5 * g.L, int(per_unit * g.L) + 1)
    h = np.abs(interpolate(g, sol.h, s))
    j = int(np.argmax(h))
    return float(s[j]), float(h[j])


# --------------------------------------------------------------------------- periodic branch
def _exact_state(g, D, n):
    return periodic_guess(g, D, n)


def periodic_singular_points(L: float, *, n: int | None = None, g=None, Delta_max: float | None = None,
                             samples: int = 28, points_per_wavelength: int = 32) -> list[dict]:
    """The singular points of the periodic branch of mode n for 0 < Delta <= Delta_max, from the exact state.

    Each dict: Delta, Delta_over_lambda, P (exact, Eq. p-periodic), parity
    (of the kernel's h), breaks_symmetry (True: found on the complementary
    block), residual (max residual of the sampled exact state there).
    ``Delta_max`` defaults to 1.3 lambda^2/L.  Roots are bracketed by the
    sign of det on ``samples`` points, then refined by Brent's method on
    the bordered test function to 1e-15 relative in Delta.
    """
    validate(L=L)
    n = periodic_mode(L)[0] if n is None else int(n)
    cls = "even" if n % 2 else "odd"
    if g is None:
        g = _grid(L, cls, points_per_wavelength)
    DF = LAMBDA**2 / L
    Delta_max = 1.3 * DF if Delta_max is None else float(Delta_max)
    validate(L=L, Delta=Delta_max)
    pc, pa = Problem(g, cls), Problem(g, cls, part="anti")
    blocks = {
        False: lambda x, **kw: pc.matrix(pc.restrict(x), **kw),
        True: lambda x, **kw: pa.matrix(x_full=x, **kw),
    }
    Ds = np.linspace(0.02 * DF, Delta_max, samples)
    states = [_exact_state(g, D, n) for D in Ds]
    out = []
    for anti, blk in blocks.items():
        signs = [Factor(blk(x)).detsign() for x in states]
        for i in range(len(Ds) - 1):
            if signs[i] == signs[i + 1]:
                continue
            a, b = Ds[i], Ds[i + 1]
            v, u = C._near_kernels(lambda blk=blk, x=states[i + 1], **kw: blk(x, **kw))

            def gfun(D, blk=blk, u=u, v=v):
                return C._bordered(lambda **kw: blk(_exact_state(g, D, n), **kw), u, v)[0]

            Dstar = brentq(gfun, a, b, xtol=1e-15 * b, rtol=4 * np.finfo(float).eps)
            x = _exact_state(g, Dstar, n)
            _, w = C._bordered(lambda blk=blk, x=x, **kw: blk(x, **kw), u, v)
            wfull = (pa if anti else pc).lift(w)
            out.append({
                "Delta": float(Dstar),
                "Delta_over_lambda": float(Dstar / LAMBDA),
                "P": float(periodic_state(Dstar, L, n).P),
                "parity": C.kernel_parity(g, wfull),
                "breaks_symmetry": bool(anti),
                "residual": float(np.max(np.abs(pc.residual(pc.restrict(x), Dstar)))),
            })
    out.sort(key=lambda d: d["Delta"])
    return out


def _singular_point_object(g, cls, n, sp_dict):
    """A :class:`.continuation.SingularPoint` at a located point of the periodic branch, for switching."""
    D = sp_dict["Delta"]
    pr = Problem(g, cls)
    pa = Problem(g, cls, part="anti")
    x = _exact_state(g, D, n)
    if sp_dict["breaks_symmetry"]:
        A = lambda **kw: pa.matrix(x_full=x, **kw)
        lift = pa.lift
    else:
        A = lambda **kw: pr.matrix(pr.restrict(x), **kw)
        lift = pr.lift
    v, u = C._near_kernels(A)
    _, w = C._bordered(A, u, v)
    w = lift(w)
    # tangent of the periodic branch: d x/d Delta by a centred difference of the exact state
    h = 1e-6 * D
    dx = (_exact_state(g, D + h, n) - _exact_state(g, D - h, n)) / (2 * h)
    t = np.concatenate([dx, [1.0]])
    return C.SingularPoint(np.concatenate([x, [D]]), D, sp_dict["P"], w / np.max(np.abs(w)), t,
                           sp_dict["parity"], "branch", 0.0, cls, sp_dict["breaks_symmetry"])


def branch_table(points, n: int, *, with_index: bool = True, with_gap: bool = True, stride: int = 1) -> dict:
    """Per-point data of a branch (a list of continuation points) as arrays.

    Keys: Delta, Delta_over_lambda, Delta_over_L, P, E, E_minus_periodic
    (E of the exact periodic state of mode n at the same Delta), P_periodic,
    index, index_even, index_odd, smallest_abs_eigenvalue, index_reliable
    (False where an eigenvalue is below 1e-8: its sign, and so the index,
    is not resolved), s_of_max_deflection_over_lambda,
    max_deflection_over_lambda, gap_over_lambda, extrema_spread.
    """
    pts = list(points)[::stride]
    g = pts[0].g
    L = g.L
    keys = ["Delta", "P", "E", "E_periodic", "P_periodic", "index", "index_even", "index_odd", "eig_min_abs", "s_max",
            "h_max", "gap", "spread"]
    out = {k: [] for k in keys}
    for p in pts:
        so = p.solution()
        D = float(p.Delta)
        out["Delta"].append(D)
        out["P"].append(so.P)
        out["E"].append(so.energy)
        if 0 <= D < L:
            out["E_periodic"].append(energy(g, _exact_state(g, D, n)))
            out["P_periodic"].append(periodic_state(D, L, n).P)
        else:
            out["E_periodic"].append(math.nan)
            out["P_periodic"].append(math.nan)
        if with_index:
            ip = stability_index(so, by_parity=True)
            out["index"].append(sum(ip.values()))
            out["index_even"].append(ip["even"])
            out["index_odd"].append(ip["odd"])
            out["eig_min_abs"].append(float(np.min(np.abs(stability_eigenvalues(so, count=3)))))
        sm, hm = _s_of_max(so)
        out["s_max"].append(sm)
        out["h_max"].append(hm)
        out["gap"].append(contact_gap(so) if with_gap else math.nan)
        out["spread"].append(extrema_spread(so))
    a = {k: np.asarray(v, dtype=float) for k, v in out.items()}
    return {
        "Delta": a["Delta"],
        "Delta_over_lambda": a["Delta"] / LAMBDA,
        "Delta_over_L": a["Delta"] / L,
        "P": a["P"],
        "E": a["E"],
        "E_minus_periodic": a["E"] - a["E_periodic"],
        "P_periodic": a["P_periodic"],
        "index": a["index"] if with_index else None,
        "index_even": a["index_even"] if with_index else None,
        "index_odd": a["index_odd"] if with_index else None,
        # the sign of an eigenvalue below 1e-8 is not resolved (the translation mode of a localized fold
        # is exponentially small; on the periodic branch the eigenvalues agree across grids to 1e-11)
        "smallest_abs_eigenvalue": a["eig_min_abs"] if with_index else None,
        "index_reliable": (a["eig_min_abs"] > _EIG_RESOLVED) if with_index else None,
        "s_of_max_deflection_over_lambda": a["s_max"] / LAMBDA,
        "max_deflection_over_lambda": a["h_max"] / LAMBDA,
        "gap_over_lambda": a["gap"] / LAMBDA,
        "extrema_spread": a["spread"],
    }


def _contact_stop(tail=1e-6):
    """Stop rule: the sheet crosses itself (:func:`contact_gap` = 0), or a Chebyshev tail above ``tail``.

    A tail of 1e-6 means phi is resolved to about that; the singular points
    and P along the branch are then still good to ~1e-6, beyond that the grid
    must be refined (``points_per_wavelength``).
    """

    def stop(sol):
        if contact_gap(sol) == 0.0:
            return f"self-contact: the sheet crosses itself at Delta/L = {sol.Delta / sol.g.L:.4f}"
        r = resolution(sol)
        if r > tail:
            return f"under-resolved: Chebyshev tail {r:.1e} at Delta/L = {sol.Delta / sol.g.L:.4f} (raise points_per_wavelength)"
        return None

    return stop


def refine_contact(points, steps: int = 30) -> dict:
    """Bisect the last step of a branch stopped by self-contact for the Delta where the sheet first touches itself.

    Along the secant of the last two points (the first crossed, the one
    before not), each trial point is a converged solution (pseudo-arclength
    corrector), its gap measured by :func:`contact_gap`.  Returns
    {Delta, Delta_over_L, Delta_over_lambda, P, bracket_over_L}.
    """
    a_pt, b_pt = points[-2], points[-1]
    g, sym = b_pt.g, b_pt.symmetry
    pr = Problem(g, sym)
    om = np.concatenate([pr.weights(), [1.0]])
    ya = np.concatenate([pr.restrict(a_pt.y[:-1]), [a_pt.y[-1]]])
    yb = np.concatenate([pr.restrict(b_pt.y[:-1]), [b_pt.y[-1]]])
    d = yb - ya
    total = float(np.sqrt(np.sum(om * d * d)))
    d /= total
    lo, hi = 0.0, total
    y_lo, y_hi = ya, yb
    for _ in range(steps):
        c = 0.5 * (lo + hi)
        yc, _ = C.corrector(g, ya + c * d, ya, d, c, problem=pr)
        if yc is None:
            break
        sol = Solution(g, pr.lift(yc[:-1]), float(yc[-1]), 0, [], sym)
        if contact_gap(sol) == 0.0:
            hi, y_hi = c, yc
        else:
            lo, y_lo = c, yc
    D = 0.5 * (y_lo[-1] + y_hi[-1])
    L = g.L
    return {"Delta": float(D), "Delta_over_L": float(D / L), "Delta_over_lambda": float(D / LAMBDA),
            "P": float(0.5 * (pr.lift(y_lo[:-1])[-1] + pr.lift(y_hi[:-1])[-1])),
            "bracket_over_L": (float(y_lo[-1] / L), float(y_hi[-1] / L))}


def _branch_entry(name, pts, sings, n, **kw):
    tab = branch_table(pts, n, **kw)
    tab.update({
        "name": name,
        "stopped": getattr(pts, "stopped", ""),
        "symmetry": pts[0].symmetry,
        "singular_points": [{"Delta_over_lambda": s.Delta / LAMBDA, "P": s.P, "parity": s.parity, "kind": s.kind,
                             "breaks_symmetry": s.breaks_symmetry} for s in sings],
    })
    tab["contact"] = refine_contact(pts) if str(getattr(pts, "stopped", "")).startswith("self-contact") else None
    return tab


# --------------------------------------------------------------------------- Fig. 4
def fig4_data(L_over_lambda: float = 10.5, *, Delta_max_over_lambda: float = 0.4, points_per_wavelength: int = 32,
              ds_max: float = 0.3, periodic_points: int = 24, with_index: bool = True, lopsided: bool = True,
              progress: bool = False) -> dict:
    """P(Delta) of Fig. 4: the periodic branch, the symmetric fold branches, the lopsided branches, the theories.

    Returns a dict with

    * ``singular_points``: of the periodic branch (:func:`periodic_singular_points`);
    * ``periodic``: the BVP along the periodic branch (Newton in the class at
      ``periodic_points`` values of Delta up to the even point), per-point
      data of :func:`branch_table` and ``P_error`` (BVP - exact periodic);
    * ``fold_centre``, ``fold_edges``: the symmetric branches from the even
      point (largest deflection at the centre / at the edges), with
      ``P_fold_theory`` (Eqs. pressure-fold, Deltafold, parametric in m, at the
      BVP's Delta; NaN below the theory's Delta_F = 4 pi^2/L), ``P_infinite``
      (Eq. p-infinite) and the errors ``P_error_fold``, ``P_error_infinite``;
    * ``lopsided_plus``, ``lopsided_minus``: from the odd point, no symmetry imposed;
    * ``theory``: the curves themselves (periodic exact, fold multiple-scale,
      infinite sheet) on fine grids;
    * ``errors``: max |P error| of each theory against the BVP on its branch,
      over Delta/lambda <= ``Delta_max_over_lambda``;
    * ``timing_seconds``.
    """
    from asymptotics._generated.fold_f64 import (
        fold_delta_of_m,
        fold_m_m1_of_delta,
        fold_P_of_m,
    )
    from asymptotics._generated.limits_f64 import infinite_sheet_P_of_delta

    t0 = time.perf_counter()
    Lol = _check_L_over_lambda(L_over_lambda)
    check_interval("Delta_max_over_lambda", Delta_max_over_lambda, 0.0, Lol, lo_open=True, hi_open=True)
    L = Lol * LAMBDA
    n, cls = periodic_mode(L)
    g = _grid(L, cls, points_per_wavelength)
    Dmax = Delta_max_over_lambda * LAMBDA
    sps_ = periodic_singular_points(L, n=n, g=g, Delta_max=min(1.3 * LAMBDA**2 / L, 0.99 * Dmax))
    even = next((s for s in sps_ if not s["breaks_symmetry"]), None)
    odd = next((s for s in sps_ if s["breaks_symmetry"]), None)
    out = {"L_over_lambda": Lol, "mode_n": n, "symmetry": cls, "nodes": g.N + 1, "elements": g.elements,
           "singular_points": sps_}

    # the periodic branch by the BVP (Newton in the class from a perturbed start, so it is a solve, not a copy)
    D_end = even["Delta"] if even else Dmax
    Ds = np.linspace(0.02, 0.98, periodic_points) * D_end
    per_pts = []
    for D in Ds:
        so = newton(g, periodic_guess(g, 1.02 * D, n), D, symmetry=cls)
        y = np.concatenate([so.x, [D]])
        per_pts.append(C.Point(y, D, so.P, 0.0, g, cls))
    per = branch_table(per_pts, n, with_index=with_index, with_gap=False)
    per["name"] = "periodic"
    per["P_error"] = per["P"] - per["P_periodic"]
    out["periodic"] = per

    stop = _contact_stop()
    kw = dict(ds=0.02, ds_max=ds_max, max_steps=400, stop=stop, progress=progress)
    if even:
        spo = _singular_point_object(g, cls, n, even)
        for sign in (1, -1):
            pts, sg = C.follow_crossing(g, spo, sign, Dmax, **kw)
            tab = _branch_entry("fold", pts, sg, n, with_index=with_index)
            centre = abs(tab["s_of_max_deflection_over_lambda"][-1]) < 0.25 * Lol
            name = "fold_centre" if centre else "fold_edges"
            if name in out:  # both directions alike (not seen so far): keep both
                name += "_2"
            tab["name"] = name
            DD = tab["Delta"]
            ok = DD >= 4 * math.pi**2 / L
            Pth = np.full_like(DD, np.nan)
            if ok.any():
                m, m1 = fold_m_m1_of_delta(DD[ok], L)
                Pth[ok] = fold_P_of_m(m, L, m1=m1)
            tab["P_fold_theory"] = Pth
            tab["P_infinite"] = infinite_sheet_P_of_delta(DD)
            tab["P_error_fold"] = tab["P"] - Pth
            tab["P_error_infinite"] = tab["P"] - tab["P_infinite"]
            out[name] = tab
    if odd and lopsided:
        spo = _singular_point_object(g, cls, n, odd)
        for sign, name in ((1, "lopsided_plus"), (-1, "lopsided_minus")):
            pts, sg = C.follow_crossing(g, spo, sign, Dmax, **kw)
            out[name] = _branch_entry(name, pts, sg, n, with_index=with_index)

    # theory curves
    Dp = np.linspace(0.0, Dmax, 200)
    Pp = np.array([periodic_state(D, L, n).P for D in Dp])
    # m log-spaced near 0 (the weakly localized onset) and m1 = 1 - m log-spaced near 1 (strong localization)
    m1s = np.concatenate([1 - np.concatenate([[0.0], np.geomspace(1e-6, 0.5, 150)]), np.geomspace(0.5, 1e-14, 250)[1:]])
    mm = 1 - m1s
    Df = fold_delta_of_m(mm, L, m1=m1s)
    Pf = fold_P_of_m(mm, L, m1=m1s)
    sel = Df <= Dmax
    out["theory"] = {
        "periodic": {"Delta_over_lambda": Dp / LAMBDA, "P": Pp},
        "fold_multiple_scale": {"Delta_over_lambda": Df[sel] / LAMBDA, "P": Pf[sel], "m": mm[sel]},
        "infinite_sheet": {"Delta_over_lambda": Dp / LAMBDA, "P": infinite_sheet_P_of_delta(Dp)},
        "Delta_F_over_lambda": 1.0 / Lol,
        "P_F": 2 - 2 / Lol**2,
    }
    errs = {"periodic_exact_vs_bvp": float(np.max(np.abs(per["P_error"])))}
    for name in ("fold_centre", "fold_edges"):
        if name in out:
            t = out[name]
            within = t["Delta_over_lambda"] <= Delta_max_over_lambda
            ef = t["P_error_fold"][within]
            errs[f"fold_theory_vs_{name}"] = float(np.nanmax(np.abs(ef))) if np.isfinite(ef).any() else math.nan
            errs[f"infinite_sheet_vs_{name}"] = float(np.max(np.abs(t["P_error_infinite"][within])))
    out["errors"] = errs
    out["timing_seconds"] = time.perf_counter() - t0
    return out


# --------------------------------------------------------------------------- Fig. 5
def _fig5_one(args):
    """One length of Fig. 5 (module level: picklable for executors)."""
    Lol, ppw, with_spread, threshold = args
    L = Lol * LAMBDA
    n, cls = periodic_mode(L)
    g = _grid(L, cls, ppw)
    t0 = time.perf_counter()
    sps_ = periodic_singular_points(L, n=n, g=g)
    even = next((s for s in sps_ if not s["breaks_symmetry"]), None)
    odd = next((s for s in sps_ if s["breaks_symmetry"]), None)
    # digits: agreement with a grid of 5/4 the density (as python -m verify transitions does)
    sps2 = periodic_singular_points(L, n=n, points_per_wavelength=round(1.25 * ppw))

    def digits(a, key):
        b = next((s for s in sps2 if s["breaks_symmetry"] == key), None)
        if a is None or b is None:
            return math.nan
        rel = abs(a["Delta"] - b["Delta"]) / a["Delta"]
        return 15.0 if rel == 0 else float(min(15.0, -math.log10(rel)))

    commensurate = abs(2 * Lol - round(2 * Lol)) < 1e-9
    row = {
        "L_over_lambda": Lol,
        "commensurate": bool(commensurate),
        "mode_n": n,
        "symmetry": cls,
        "nodes": g.N + 1,
        "even_Delta_over_lambda": even["Delta_over_lambda"] if even else math.nan,
        "even_P": even["P"] if even else math.nan,
        "odd_Delta_over_lambda": odd["Delta_over_lambda"] if odd else math.nan,
        "odd_P": odd["P"] if odd else math.nan,
        "even_digits": digits(even, False),
        "odd_digits": digits(odd, True),
        "offset_half_waves": float(n - 2 * Lol),  # n - L/(lambda/2): 0 when commensurate
        "P_onset": float(periodic_state(0.0, L, n).P),
        "theory_Delta_over_lambda": 1.0 / Lol,
        "theory_P": 2 - 2 / Lol**2,
    }
    if with_spread and even:
        spo = _singular_point_object(g, cls, n, even)
        best = None

        def stop(sol):
            return "spread reached" if extrema_spread(sol) > 2 * threshold else None

        for sign in (1, -1):
            pts, _ = C.follow_crossing(g, spo, sign, 2.0 * even["Delta"], ds=1e-3, ds_max=0.02, max_steps=200,
                                       anti=False, stop=stop)
            # the spread is 0 at the even point itself (the periodic state), then grows along the branch
            sp = np.concatenate([[0.0], [extrema_spread(p.solution()) for p in pts]])
            Dd = np.concatenate([[even["Delta"]], [p.Delta for p in pts]])
            k = np.flatnonzero(sp > threshold)
            if len(k):
                j = k[0]
                Dthr = Dd[j - 1] + (threshold - sp[j - 1]) * (Dd[j] - Dd[j - 1]) / (sp[j] - sp[j - 1])
                best = Dthr if best is None else min(best, Dthr)
        row["spread_Delta_over_lambda"] = best / LAMBDA if best is not None else math.nan
    row["seconds"] = time.perf_counter() - t0
    return row


def fig5_data(L_over_lambda_values, executor=None, *, points_per_wavelength: int = 40, with_spread: bool = False,
              spread_threshold: float = 1e-2, progress: bool = True) -> dict:
    """The numerical phase boundaries of Fig. 5 against lambda^2/L and 2 - 2 lambda^2/L^2.

    For each L/lambda (commensurate: integer or half-integer; else
    incommensurate) the periodic branch's even point (the symmetric fold
    bifurcation: where the symmetric numerical solution stops being periodic)
    and odd point (where the periodic solution stops being stable at fixed
    Delta), in the Delta-L and P-L planes; with ``with_spread`` also the
    Delta where the extrema of the symmetric solution first differ by
    ``spread_threshold``.  Runs on ``executor`` through
    :func:`verify.sweeps.sweep`.

    Returns a dict of arrays (one entry per length, in input order) plus
    the relative discrepancies ``rel_Delta`` = Delta_even L/lambda^2 - 1 and
    ``rel_two_minus_P`` = (2 - P_even)/(2 lambda^2/L^2) - 1.
    """
    from verify.sweeps import sweep

    vals = [_check_L_over_lambda(v, lo=1.0) for v in np.atleast_1d(L_over_lambda_values)]
    check_interval("spread_threshold", spread_threshold, 0.0, 1.0, lo_open=True, hi_open=True)
    rows = sweep(_fig5_one, [(v, points_per_wavelength, with_spread, spread_threshold) for v in vals], executor,
                 desc="Fig. 5 lengths", progress=progress)
    keys = rows[0].keys()
    out = {k: np.array([r[k] for r in rows]) for k in keys}
    Lol = out["L_over_lambda"]
    out["rel_Delta"] = out["even_Delta_over_lambda"] * Lol - 1.0
    out["rel_two_minus_P"] = (2 - out["even_P"]) / (2 / Lol**2) - 1.0
    out["rel_odd_Delta_vs_quarter"] = out["odd_Delta_over_lambda"] * Lol / _ODD_FRACTION - 1.0
    out["criterion"] = ("even point: first Delta where the symmetric solution leaves the periodic family (the limit "
                        "of 'the relative height of its extrema' as the threshold goes to 0); odd point: where the "
                        "periodic solution loses stability at fixed Delta")
    return out


# --------------------------------------------------------------------------- item 5: longer branches
def follow_branches(L_over_lambda: float = 10.5, *, Delta_max_over_L: float = 0.3, points_per_wavelength: int = 32,
                    ds_max: float = 0.5, max_steps: int = 600, stride: int = 1, progress: bool = False) -> dict:
    """The periodic, symmetric fold and lopsided branches followed to Delta/L = ``Delta_max_over_L`` or their end.

    Each branch reports why it stopped (``stopped``: self-contact, loss of
    resolution, corrector failure, or the Delta range) and, for
    self-contact, the extrapolated Delta/L of contact.  The periodic branch
    is continued too (in its class) to show that it reaches
    Delta/L = 0.3 without self-contact.
    """
    Lol = _check_L_over_lambda(L_over_lambda)
    check_interval("Delta_max_over_L", Delta_max_over_L, 0.0, 0.95, lo_open=True)
    L = Lol * LAMBDA
    n, cls = periodic_mode(L)
    g = _grid(L, cls, points_per_wavelength)
    Dmax = Delta_max_over_L * L
    sps_ = periodic_singular_points(L, n=n, g=g)
    even = next((s for s in sps_ if not s["breaks_symmetry"]), None)
    odd = next((s for s in sps_ if s["breaks_symmetry"]), None)
    stop = _contact_stop()
    kw = dict(ds=0.02, ds_max=ds_max, max_steps=max_steps, stop=stop, progress=progress)
    out = {"L_over_lambda": Lol, "mode_n": n, "symmetry": cls, "Delta_max_over_L": Delta_max_over_L,
           "singular_points": sps_}
    D0 = 0.02 * LAMBDA**2 / L
    start = newton(g, periodic_guess(g, D0, n), D0, symmetry=cls)
    pts, sg = C.continue_branch(start, Dmax, **kw)
    out["periodic"] = _branch_entry("periodic", pts, sg, n, stride=stride)
    for name, sp_d, signs in (("fold", even, (1, -1)), ("lopsided", odd, (1,))):
        if sp_d is None:
            continue
        spo = _singular_point_object(g, cls, n, sp_d)
        for sign in signs:
            pts, sg = C.follow_crossing(g, spo, sign, Dmax, **kw)
            tab = _branch_entry(name, pts, sg, n, stride=stride)
            if name == "fold":
                tab["name"] = "fold_centre" if abs(tab["s_of_max_deflection_over_lambda"][-1]) < 0.25 * Lol else "fold_edges"
            if tab["name"] in out:
                tab["name"] += "_2"
            out[tab["name"]] = tab
    return out


# --------------------------------------------------------------------------- hard cases
def long_sheet_accuracy(L_over_lambda: float = 50.0, *, fractions=(0.1, 0.3, 0.6, 0.9),
                        configurations=((1.0, 24), (1.0, 32), (0.5, 16), (0.5, 20)), n: int | None = None) -> list[dict]:
    """Errors of the BVP against the exact periodic branch below the first singular point.

    ``configurations``: (element length in wavelengths, degree per element).
    Delta = fraction * (the odd point ~ lambda^2/(4 L)).  Each row: the
    grid, the Delta, the relative errors of P, of h and phi (max over the
    nodes, relative to the amplitude) and the time of the Newton solve from
    the exact state at 1.05 Delta.
    """
    Lol = _check_L_over_lambda(L_over_lambda)
    L = Lol * LAMBDA
    n = periodic_mode(L)[0] if n is None else n
    from .collocation import grid

    rows = []
    for ew, p in configurations:
        M = max(2, 2 * int(round(Lol / ew / 2)))
        g = grid(L, int(p), M)
        nn = g.N + 1
        for f in fractions:
            D = f * _ODD_FRACTION * LAMBDA**2 / L
            st = periodic_state(D, L, n)
            ex = periodic_guess(g, D, n)
            t = time.perf_counter()
            so = newton(g, periodic_guess(g, 1.05 * D, n), D)
            dt = time.perf_counter() - t
            rows.append({
                "element_wavelengths": float(L / M / LAMBDA), "degree": int(p), "elements": M, "nodes": nn,
                "Delta_over_lambda": D / LAMBDA,
                "rel_err_P": abs(so.P - st.P) / abs(st.P),
                "rel_err_h": float(np.max(np.abs(so.h - ex[nn: 2 * nn])) / st.amplitude),
                "rel_err_phi": float(np.max(np.abs(so.phi - ex[:nn])) / np.max(np.abs(ex[:nn]))),
                "newton_iterations": so.iterations,
                "seconds": dt,
            })
    return rows


def near_singular(L_over_lambda: float = 3.5, *, offsets=(0.0, 1e-8, 1e-6, 1e-4), points_per_wavelength: int = 32) -> list[dict]:
    """Newton at fixed Delta at and next to the odd (symmetry-breaking) singular point of the periodic branch.

    Three routes from the exact state at Delta (1 + 1e-3): plain Newton in
    the full space, Newton in the symmetry class (regular there), and the
    bordered Newton of :func:`.collocation.newton_bordered` (regular even
    at the point, in the full space).  Each row: offset, route, converged,
    iterations, |P - P_exact|, and the error message if it failed.
    """
    from .collocation import newton_bordered

    Lol = _check_L_over_lambda(L_over_lambda)
    L = Lol * LAMBDA
    n, cls = periodic_mode(L)
    g = _grid(L, cls, points_per_wavelength)
    odd = next(s for s in periodic_singular_points(L, n=n, g=g) if s["breaks_symmetry"])
    spo = _singular_point_object(g, cls, n, odd)
    pf = Problem(g)
    v = spo.kernel.copy()
    lu = Factor(pf.matrix(_exact_state(g, odd["Delta"], n)))
    rng = np.random.default_rng(1)
    u = rng.standard_normal(pf.size)
    for _ in range(2):
        u = lu.solve(u, trans=True)
        u /= np.linalg.norm(u)
    vz = v  # the kernel of the class's anti block, lifted to the full unknowns
    rows = []
    for off in offsets:
        D = odd["Delta"] * (1 + off)
        Pex = periodic_state(D, L, n).P
        x0 = _exact_state(g, D * (1 + 1e-3), n)
        for route in ("full", "class", "bordered"):
            row = {"offset": off, "route": route}
            try:
                if route == "full":
                    so = newton(g, x0, D)
                elif route == "class":
                    so = newton(g, x0, D, symmetry=cls)
                else:
                    so, xi = newton_bordered(g, x0, D, u, vz)
                    row["xi"] = xi
                row.update(converged=True, iterations=so.iterations, P_error=abs(so.P - Pex),
                           asymmetry=float(np.max(np.abs(so.h - so.h[::-1] * (1 if cls == "even" else -1)))))
            except RuntimeError as exc:
                row.update(converged=False, error=str(exc)[:160])
            rows.append(row)
    return rows


def timings(L_over_lambda_values=(3.5, 5.5, 10.5, 20.5, 50.0), *, steps: int = 12, points_per_wavelength: int = 32,
            printed: bool = True, max_single_nodes: int = 800) -> list[dict]:
    """Time per Newton solve and per continuation step against L/lambda (one run; ratios only are meaningful).

    Newton: from the exact state at 1.05 Delta to convergence, Delta = 0.1
    lambda^2/L, full space.  Continuation: ``steps`` steps of the periodic
    branch (full space and in the symmetry class) from Delta = 0.05
    lambda^2/L, singular-point location off, averaged; also on one dense
    Chebyshev domain of the same density (the original solver) up to
    ``max_single_nodes``.  Printed as a table when ``printed``.
    """
    import os

    rows = []
    for Lol in L_over_lambda_values:
        Lol = _check_L_over_lambda(Lol)
        L = Lol * LAMBDA
        n, cls = periodic_mode(L)
        g = _grid(L, cls, points_per_wavelength)
        D = 0.1 * LAMBDA**2 / L
        x0 = periodic_guess(g, 1.05 * D, n)
        t = time.perf_counter()
        so = newton(g, x0, D)
        t_newton = time.perf_counter() - t
        row = {"L_over_lambda": Lol, "nodes": g.N + 1, "elements": g.elements, "unknowns": 3 * (g.N + 1) + 1,
               "newton_s": t_newton, "newton_iterations": so.iterations}
        for sym in (None, cls):
            start = newton(g, periodic_guess(g, 0.05 * LAMBDA**2 / L, n), 0.05 * LAMBDA**2 / L, symmetry=sym)
            t = time.perf_counter()
            pts, _ = C.continue_branch(start, 10 * L, max_steps=steps, locate=False, ds_max=0.05)
            dt = (time.perf_counter() - t) / max(1, len(pts) - 1)
            row["step_full_s" if sym is None else "step_class_s"] = dt
        # the single dense domain of the same density, for comparison (skipped beyond 800 nodes: its
        # dense LU grows like L^3 and its D^2 round-off floor like L^2)
        N1 = int(np.ceil(points_per_wavelength * Lol))
        row["single_nodes"] = N1 + 1
        row["step_single_s"] = math.nan
        if N1 + 1 <= max_single_nodes:
            from .collocation import grid

            g1 = grid(L, N1)
            start = newton(g1, periodic_guess(g1, 0.05 * LAMBDA**2 / L, n), 0.05 * LAMBDA**2 / L)
            t = time.perf_counter()
            pts, _ = C.continue_branch(start, 10 * L, max_steps=steps, locate=False, ds_max=0.05)
            row["step_single_s"] = (time.perf_counter() - t) / max(1, len(pts) - 1)
        rows.append(row)
    base = rows[0]
    for r in rows:
        r["newton_ratio"] = r["newton_s"] / base["newton_s"]
        r["step_full_ratio"] = r["step_full_s"] / base["step_full_s"]
    if printed:
        thr = os.environ.get("OPENBLAS_NUM_THREADS") or os.environ.get("OMP_NUM_THREADS") or "default"
        print(f"BLAS threads: {thr}; one run on this machine, times in seconds (ratios to the first row in brackets)")
        print(f"{'L/lambda':>8} {'nodes':>6} {'elem':>4} {'Newton':>16} {'step (full)':>18} {'step (class)':>12}"
              f" {'step (one dense domain)':>24}")
        for r in rows:
            print(f"{r['L_over_lambda']:8.1f} {r['nodes']:6d} {r['elements']:4d} {r['newton_s']:8.4f} ({r['newton_ratio']:5.2f})"
                  f" {r['step_full_s']:9.4f} ({r['step_full_ratio']:5.2f}) {r['step_class_s']:12.4f}"
                  f" {r['step_single_s']:16.4f} ({r['single_nodes']} nodes)")
    return rows


def main(argv=None) -> int:
    """``python -m verify.bvp.figures {fig4,fig5,branches,accuracy,near,timings} [--json]``: the full computations."""
    import argparse
    import json

    ap = argparse.ArgumentParser(prog="python -m verify.bvp.figures", description=main.__doc__)
    ap.add_argument("what", choices=["fig4", "fig5", "branches", "accuracy", "near", "timings"])
    ap.add_argument("--L-over-lambda", type=float, default=None)
    ap.add_argument("--workers", type=int, default=0, help="processes for the Fig. 5 sweep (0: this process)")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)

    def conv(o):
        if isinstance(o, np.ndarray):
            return o.tolist()
        if isinstance(o, (np.floating, np.integer, np.bool_)):
            return o.item()
        raise TypeError(type(o))

    if a.what == "fig4":
        res = fig4_data(a.L_over_lambda or 10.5, progress=True)
    elif a.what == "fig5":
        Ls = [2, 2.5, 3, 3.5, 4, 5, 5.5, 7, 8, 10.5, 15, 20.5, 2.2, 2.7, 3.3, 4.3, 6.2, 7.7, 12.3, 17.8]
        ex = None
        if a.workers:
            import concurrent.futures as cf

            ex = cf.ProcessPoolExecutor(a.workers)
        try:
            res = fig5_data(Ls, ex, with_spread=True)
        finally:
            if ex is not None:
                ex.shutdown()
    elif a.what == "branches":
        res = follow_branches(a.L_over_lambda or 10.5, progress=True)
    elif a.what == "accuracy":
        res = long_sheet_accuracy(a.L_over_lambda or 50.0)
    elif a.what == "near":
        res = near_singular(a.L_over_lambda or 3.5)
    else:
        res = timings(printed=not a.json)
    if a.json or a.what != "timings":
        print(json.dumps(res, default=conv, indent=1))
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
