"""``python -m verify transitions``: singular points and stability of the periodic branch.

For one length L/lambda:

* the singular points of the exact periodic branch (Sec. III) at fixed
  Delta up to ``Delta_over_L_max``, from the exact linearisation at mpmath
  precision (:mod:`verify.references.singular`): Delta/lambda, P, the parity
  of the kernel mode (that of dh about s = 0), the digits on which two
  precisions agree, and the index of the periodic branch at fixed Delta on
  each interval between them;
* for the first ``n_branches`` points, the crossing branches, from the
  float64 boundary-value solver (:mod:`verify.bvp`): the periodic line is
  continued in Delta just past those points, the solver's own singular
  points are matched to the exact ones (their Delta is reported as a
  cross-check, ``bvp_Delta_over_lambda``), and the branch is switched there;
  each crossing branch is reported with its energy relative to the periodic
  branch at the same Delta, its index and where the largest deflection sits.
  The solver's index on the intervals it reaches is reported beside the
  exact one (``bvp_index``).

The mode n of the branch is :func:`verify.references.singular.mode_number`
(N for L = N pi, else the P-minimising mode at the start), passed to the
solver too, so that both routes follow the same branch.

Output: lengths over lambda (Delta/lambda, s/lambda from the centre), P in
units of (B rho g)^(1/2), energies per unit width in units of
(B^3 rho g)^(1/4) (:data:`UNITS`).  The text output (:func:`format_text`)
states them with a legend of its columns (:data:`LEGEND`); the JSON carries
``units`` and ``legend`` entries, and the solver's fields (``solver``,
``branches``, ``bvp_*``) only when the solver ran (``--branches`` >= 1).
``paper_estimate`` is the paper's Delta_F = lambda^2/L, printed beside the
exact points for comparison.  The options and their ranges are
:data:`OPTIONS`, one table for ``--help``, the validation of
:func:`transitions` and the option names in error messages.
"""

from __future__ import annotations

import json
import math
import textwrap
import time

from asymptotics._cli import Option

from .references.singular import DELTA_OVER_L_MAX


__all__ = ["add_parser", "main", "transitions", "format_text", "L_OVER_LAMBDA_RANGE", "OPTIONS", "UNITS", "LEGEND"]

LAMBDA = 2 * math.pi
#: Lengths the command accepts: the collocation grid has 36 points per wavelength (dense
#: Jacobians of size ~ 108 L/lambda), so beyond 25 wavelengths a run takes many minutes.
L_OVER_LAMBDA_RANGE = (1.0, 25.0)

#: The options of the command and the parameters of :func:`transitions` they feed: one table for
#: the validation of both, the ranges in ``--help`` and the option names in error messages.
OPTIONS = (
    Option("--L-over-lambda", "L_over_lambda", float, *L_OVER_LAMBDA_RANGE,
           unit="the wrinkle wavelength lambda = 2 pi (B/(rho g))^(1/4)", help="sheet length L/lambda"),
    Option("--Delta-over-L-max", "Delta_over_L_max", float, 0.0, DELTA_OVER_L_MAX, lo_open=True,
           unit="the sheet length L", help="end of the exact scan in the confinement Delta/L"),
    Option("--branches", "n_branches", int, 0,
           help="number of singular points, from the first, at which the solver switches to the crossing branch"),
    Option("--branch-steps", "branch_steps", int, 1, help="continuation steps along each crossing branch"),
)

#: Units of every number of the output (lengths in units of lambda/(2 pi) inside the toolkit).
UNITS = {
    "lengths": "Delta, s and deflections over lambda = 2 pi (B/(rho g))^(1/4), the wrinkle wavelength",
    "Delta_over_L": "Delta over the sheet length L",
    "P": "(B rho g)^(1/2)",
    "energy": "per unit width of the sheet, in units of (B^3 rho g)^(1/4)",
    "s": "arclength over lambda, measured from the centre of the sheet",
    "k": "the modulus of Sec. III (dimensionless)",
}

#: The meaning of the columns of the text output and of the JSON fields.
LEGEND = {
    "n": "mode number of the periodic branch: its number of half-wavelengths "
         "(N for L = N pi, else the mode minimising P at small Delta)",
    "parity": "parity of the kernel mode dh about the centre s = 0",
    "envelope": "parity of its envelope: even = the wrinkle's own symmetry (symmetric fold), odd = lopsided",
    "digits": "digits on which the two precisions (dps and dps + extra digits) agree",
    "index": "stability index at fixed Delta: the number of negative eigenvalues of the second variation "
             "(0: stable)",
    "Delta_F": "the paper's estimate Delta_F = lambda^2/L (Eq. Deltacc) of the wrinkle-to-fold transition, "
               "not one of the exact points",
}

_JSON_LEGEND = {
    "mode_n": LEGEND["n"],
    "paper_estimate": LEGEND["Delta_F"],
    "model": "the sheet model: its energy density, ends, length unit (python -m verify models)",
    "onset": "the lowest loads P at which the flat state buckles (the characteristic determinant of the "
             "linearised problem with the model's ends, certified at two precisions: digits), the parity of "
             "the buckling mode's h, and the displacement Delta_over_lambda at which the flat state reaches "
             "it (0 for an incompressible sheet)",
    "singular_points": "the exact singular points of the periodic branch at fixed Delta (Sec. III), "
                       "in increasing Delta: Delta_over_lambda, P (float) and Delta_over_lambda_exact, P_exact "
                       "(decimal strings at dps + extra digits), k the modulus, kind 'branch' (a branch point: "
                       "Delta is monotonic through it), index_change (+1: an eigenvalue turns negative as Delta "
                       "grows, -1: one turns positive), bvp_Delta_over_lambda (the solver's own location of the "
                       "point) and bvp_rel_diff (its relative distance) where the solver reached it",
    "singular_points.parity": LEGEND["parity"],
    "singular_points.envelope": LEGEND["envelope"],
    "singular_points.digits": LEGEND["digits"],
    "periodic_index": "the index of the periodic branch on each interval of Delta/lambda between the points "
                      "(from, to: to is the end of the scan for the last one, null if not scanned beyond the last "
                      "point); bvp_index: the solver's index at the middle of the interval, where it reached",
    "periodic_index.index": LEGEND["index"],
    "branches": "sampled points of the crossing branches: from_point (index into singular_points), direction "
                "(+1 or -1, the two ways of leaving it), Delta_over_lambda, P, energy_minus_periodic (energy "
                "minus that of the periodic branch at the same Delta), index, s_of_max_deflection and "
                "max_deflection_over_lambda (where the largest deflection |h| sits, and its size); "
                "error where a branch could not be followed",
    "solver": "the float64 boundary-value solver (verify.bvp): chebyshev_degree of the collocation, "
              "continued_to_Delta_over_lambda (the periodic line is continued up to there)",
    "exact": "the exact route (verify.references.singular): dps and dps + extra, the two certification "
             "precisions in decimal digits; scan: the determinant scan in k (evaluations, k_max, seconds, "
             "scan_phase, dps_scan); small_delta: the flat-state spectrum as Delta -> 0, which starts the "
             "index at 0 (lowest: eigenvalues sigma of the modes dh = sin(j pi (s + L/2)/L), j != n)",
}


def _validate(L_over_lambda, Delta_over_L_max, n_branches, branch_steps):
    values = {"L_over_lambda": L_over_lambda, "Delta_over_L_max": Delta_over_L_max,
              "n_branches": n_branches, "branch_steps": branch_steps}
    for o in OPTIONS:
        if not (o.param == "Delta_over_L_max" and Delta_over_L_max is None):  # None: the default end
            o.check(values[o.param])


def transitions(
    L_over_lambda: float,
    Delta_over_L_max: float | None = None,
    *,
    npts: int | None = None,
    n_branches: int = 2,
    branch_steps: int = 30,
    dps: int = 30,
    sheet=None,
) -> dict:
    """The singular points, index intervals and crossing branches of the periodic branch.

    ``sheet``: the model (default the paper's, ``fluid-hinged``).  The exact
    route needs the model's exact periodic family and the fluid foundation's
    linearisation about it: another model takes :func:`solver_route` (the
    solver's singular points, not certified).  The flat state's buckling
    loads (``onset``) come from :func:`verify.references.onset.onset_loads`,
    for the model's own ends.

    Parameters
    ----------
    L_over_lambda : float
        Sheet length in wavelengths, in :data:`L_OVER_LAMBDA_RANGE`.
    Delta_over_L_max : float, optional
        End of the exact scan, in (0, 0.5]; default 0.2 for L/lambda <= 6,
        else 1.4 (lambda/L)^2 (1.4 Delta_F/L), which keeps long sheets fast.
    npts : int, optional
        Chebyshev degree of the solver (default 36 per wavelength, at least 100).
    n_branches : int
        Number of singular points (from the first) at which to switch branch.
    branch_steps : int
        Continuation steps along each crossing branch.
    dps : int
        Precision of the exact points (certified against dps + 15).
    """
    from .bvp import continuation as C
    from .bvp.collocation import solve
    from .bvp.stability import index
    from .references.singular import singular_points

    from asymptotics import model as M
    from asymptotics import periodic as PB

    from .models_cmd import describe
    from .references.onset import onset_loads

    sheet = M.FLUID_HINGED if sheet is None else sheet
    _validate(L_over_lambda, Delta_over_L_max, n_branches, branch_steps)
    if sheet != M.FLUID_HINGED:
        return solver_route(sheet, L_over_lambda, Delta_over_L_max)
    PB.derive(sheet)  # the exact periodic family: declared by the model and proved for it
    if Delta_over_L_max is None:
        Delta_over_L_max = 0.2 if L_over_lambda <= 6 else min(0.2, 1.4 / L_over_lambda**2)
    L = L_over_lambda * LAMBDA
    if npts is None:
        npts = max(100, int(math.ceil(36 * L_over_lambda)))
    t0, c0 = time.perf_counter(), time.process_time()
    exact = singular_points(L_over_lambda, Delta_over_L_max, dps=dps)
    t1, c1 = time.perf_counter(), time.process_time()
    n = exact.branch.n
    points = []
    for p in exact.points:
        points.append({"Delta_over_lambda": float(p.Delta_over_lambda), "P": float(p.P), "parity": p.parity,
                       "digits": p.digits, "envelope": p.envelope, "kind": "branch", "k": p.k,
                       "Delta_over_lambda_exact": p.Delta_over_lambda, "P_exact": p.P,
                       "index_change": p.index_change})

    def periodic(D):
        return solve(L, D, N=npts, n=n)

    targets = exact.points[:n_branches]
    bvp_sings, g, Delta_bvp = [], None, 0.0
    if targets:
        # continue just past the last point wanted (the solver's grid follows the same n)
        D_last = float(targets[-1].Delta_over_L) * L
        nxt = exact.points[len(targets)] if len(exact.points) > len(targets) else None
        Delta_bvp = D_last * 1.1 if nxt is None else 0.5 * (D_last + float(nxt.Delta_over_L) * L)
        Delta_bvp = min(Delta_bvp, D_last * 1.2)
        # start below the first exact point (for incommensurate L it can sit below 0.02 pi^2/L)
        D0 = min(0.02 * math.pi**2 / L, 0.5 * float(exact.points[0].Delta_over_L) * L)
        start = solve(L, D0, N=npts, n=n)
        g = start.g
        _, bvp_sings = C.continue_branch(start, Delta_bvp)

    matched = []
    for j, p in enumerate(targets):
        cands = [s for s in bvp_sings if s.parity == p.parity]
        De = float(p.Delta_over_L) * L
        best = min(cands, key=lambda s: abs(s.Delta - De), default=None)
        if best is not None and abs(best.Delta - De) <= 1e-3 * De:
            points[j]["bvp_Delta_over_lambda"] = best.Delta / LAMBDA
            points[j]["bvp_rel_diff"] = abs(best.Delta - De) / De
            matched.append((j, best))
        else:
            matched.append((j, None))

    intervals = []
    for iv in exact.intervals:
        row = dict(iv)
        a, b = iv["from"] * LAMBDA, iv["to"] * LAMBDA
        mid = 0.5 * (a + b)
        if g is not None and mid < Delta_bvp:
            row["bvp_index"] = index(periodic(mid))
        intervals.append(row)

    branches = []
    for j, sp in matched:
        if sp is None:
            branches.append({"from_point": j, "error": "the solver found no singular point within 1e-3 of the exact one"})
            continue
        for sign in (1, -1):
            try:
                y, d = C.switch_branch(g, sp, ds=0.02, sign=sign)
                pts, _ = C.continue_branch(C.solution_of(g, y), 1.4 * Delta_bvp, direction=d, max_steps=branch_steps,
                                           locate=False)
            except RuntimeError as exc:  # a failed branch is reported, not fatal
                branches.append({"from_point": j, "direction": sign, "error": str(exc)})
                continue
            for p in pts[1:: max(1, len(pts) // 4)]:
                if not (0 < p.Delta < 1.4 * Delta_bvp):
                    continue
                so = C.solution_of(g, p.y)
                hmax, smax = so.max_deflection
                branches.append(
                    {
                        "from_point": j,
                        "direction": sign,
                        "Delta_over_lambda": p.Delta / LAMBDA,
                        "P": so.P,
                        "energy_minus_periodic": so.energy - periodic(p.Delta).energy,
                        "index": index(so),
                        "s_of_max_deflection": smax / LAMBDA,
                        "max_deflection_over_lambda": hmax / LAMBDA,
                    }
                )
    t2, c2 = time.perf_counter(), time.process_time()
    onset = [dict(o.as_dict(), Delta_over_lambda=0.0)  # incompressible: the flat state buckles at Delta = 0
             for o in onset_loads(sheet, L_over_lambda=str(L_over_lambda), count=3)]
    t3 = time.perf_counter()
    small = dict(exact.small_delta)
    small["lowest"] = [{"j": j, "sigma": sig} for j, sig in small["lowest"]]
    res = {
        "model": describe(sheet),
        "L_over_lambda": L_over_lambda,
        "onset": onset,
        "mode_n": n,
        "commensurate": exact.branch.commensurate,
        "Delta_over_L_max": Delta_over_L_max,
        "paper_estimate": {"Delta_F_over_lambda": 1.0 / L_over_lambda, "formula": "Delta_F = lambda^2/L (Eq. Deltacc)"},
        "singular_points": points,
        "periodic_index": intervals,
    }
    timing = {"exact_wall_seconds": t1 - t0, "exact_cpu_seconds": c1 - c0, "onset_wall_seconds": t3 - t2}
    if g is not None:  # the solver ran (at least one branch point asked for)
        res["branches"] = branches
        res["solver"] = {"chebyshev_degree": npts, "continued_to_Delta_over_lambda": Delta_bvp / LAMBDA}
        timing.update(solver_wall_seconds=t2 - t1, solver_cpu_seconds=c2 - c1)
    res["exact"] = {"dps": exact.dps, "extra": exact.extra, "scan": exact.scan, "small_delta": small}
    res["timing"] = timing
    res["units"] = dict(UNITS)
    res["legend"] = dict(_JSON_LEGEND)
    return res


def solver_route(sheet, L_over_lambda: float, Delta_over_L_max: float | None = None, dps: int = 30) -> dict:
    """The transitions of a model other than the paper's: certified where a high-precision route applies, else the solver's.

    For hinged ends and V(phi, h) even in phi and h the primary branch is
    periodic, and its singular points come from
    :func:`verify.references.singular_model.singular_points` (the base state
    integrated at mpmath precision over one period, certified at ``dps`` and
    ``dps + 15`` digits; route ``periodic``); for clamped ends and V even in
    phi, from :func:`verify.references.singular_model.clamped_singular_points`
    (shooting to the centre, route ``clamped``); the solver's own location of
    each beside it (``bvp_Delta_over_lambda``).  Otherwise they are the solver's (:func:`verify.bvp.primary.singular_points`: float64
    continuation in the branch's symmetry class, digits from a grid
    refinement, not certified; route ``solver``).  The index of the primary
    branch on each interval comes from the solver's states at the intervals'
    midpoints (:func:`verify.bvp.stability.index`).  The onset loads are exact
    (two mpmath precisions); for hinged ends, each envelope threshold of
    :func:`asymptotics.thresholds.thresholds` (leading order, L = N pi with N
    odd) is set beside the first point of its parity.
    """
    import sympy as sp

    from asymptotics.thresholds import thresholds

    from .bvp.primary import primary_state, singular_points
    from .bvp.stability import index
    from .models_cmd import describe
    from .references import singular_model as SM
    from .references.onset import onset_loads

    if Delta_over_L_max is None:
        Delta_over_L_max = 0.1  # the range over which the model issue asks for every singular point
    L = L_over_lambda * LAMBDA
    t0 = time.perf_counter()
    sing = singular_points(sheet, L, Delta_over_L_max * L)
    t1 = time.perf_counter()
    solver_pts = [{"Delta_over_lambda": p["Delta"] / LAMBDA, "P": p["P"], "parity": p["parity"], "kind": p["kind"],
                   "grid_digits": p["digits"]} for p in sing["points"]]
    route, why = None, []
    for name, make, find in (("periodic", SM.branch, SM.singular_points),
                             ("clamped", SM.clamped_branch, SM.clamped_singular_points)):
        try:
            make(sheet, repr(float(L_over_lambda)))
        except ValueError as exc:
            why.append(str(exc))
            continue
        route = name
        break
    periodic = route is not None
    if periodic:
        certified = find(sheet, repr(float(L_over_lambda)), Delta_over_L_max, dps=dps)
        points = []
        for p in certified:
            row = {"Delta_over_lambda": float(p.Delta_over_lambda), "P": float(p.P), "parity": p.parity,
                   "kind": "branch", "digits": p.digits, "Delta_over_lambda_exact": p.Delta_over_lambda,
                   "P_exact": p.P, ("end_angle" if route == "periodic" else "end_curvature"): p.a}
            near = [q for q in solver_pts if q["parity"] == p.parity]
            best = min(near, key=lambda q: abs(q["Delta_over_lambda"] - row["Delta_over_lambda"]), default=None)
            if best is not None and abs(best["Delta_over_lambda"] / row["Delta_over_lambda"] - 1) < 1e-3:
                row["bvp_Delta_over_lambda"] = best["Delta_over_lambda"]
                row["bvp_rel_diff"] = abs(best["Delta_over_lambda"] / row["Delta_over_lambda"] - 1)
            points.append(row)
        # the certified scan takes equal steps, so two zeros of one determinant within a step would be missed:
        # the solver's points, found independently, are the check of the count, parity by parity
        count = {par: {"certified": sum(p["parity"] == par for p in points),
                       "solver": sum(q["parity"] == par for q in solver_pts
                                     if q["Delta_over_lambda"] <= Delta_over_L_max * L_over_lambda)}
                 for par in ("odd", "even")}
        count_check = {"by_parity": count, "agree": all(c["certified"] == c["solver"] for c in count.values())}
    else:
        route = "solver"
        points = solver_pts
    t2 = time.perf_counter()
    edges = [0.0] + [p["Delta_over_lambda"] for p in points] + [Delta_over_L_max * L_over_lambda]
    intervals = []
    for a, b in zip(edges, edges[1:]):
        mid = 0.5 * (a + b) if a > 0 else 0.5 * b
        try:
            intervals.append({"from": a, "to": b, "index": int(index(primary_state(sheet, L, mid * LAMBDA)))})
        except ValueError as exc:  # beyond the solver's branch, or ends the second variation does not take
            intervals.append({"from": a, "to": b, "index": None, "why": str(exc)})
    onset = [dict(o.as_dict(), Delta_over_lambda=0.0) for o in onset_loads(sheet, L_over_lambda=str(L_over_lambda),
                                                                             count=3)]
    envelope = []
    N = 2 * L_over_lambda
    if sheet.left.kind == sheet.right.kind == "hinged" and float(N).is_integer() and int(N) % 2 == 1:
        l_value = 1 / sp.nsimplify(L_over_lambda)

        def at(expr):  # the series in l = lambda/L (whatever the symbol's assumptions) at this length
            e = sp.sympify(expr)
            return float(e.subs({x: l_value for x in e.free_symbols if x.name == "l"}))

        for order in (1, 2):  # the leading order, and the next (the engine's eps^6 functional for the model)
            unmatched = list(points)  # each threshold takes the first point of its parity not yet taken
            for b in thresholds(sheet, order=order):
                D_th, P_th = at(b["Delta_over_lambda"]), at(b["P"])
                first = next((p for p in unmatched if p["parity"] == b["parity"]), None)
                row = {"name": b["name"], "parity": b["parity"], "Delta_over_lambda": D_th, "P": P_th,
                       "order": b["order"]}
                if first is not None:
                    row["solver_rel_diff"] = first["Delta_over_lambda"] / D_th - 1
                envelope.append(row)
                unmatched = [p for p in unmatched if p is not first]
    return {
        "model": describe(sheet),
        "L_over_lambda": L_over_lambda,
        "route": route,
        **({"count_check": count_check} if periodic else {"why_not_certified": "; ".join(why)}),
        "onset": onset,
        "Delta_over_L_max": Delta_over_L_max,
        "branch_class": sing["class"],
        "singular_points": points,
        "primary_index": intervals,
        "thresholds": envelope,
        "solver": {"nodes": sing["nodes"], "stopped": sing["stopped"]},
        "timing": {"solver_wall_seconds": t1 - t0, "periodic_wall_seconds": t2 - t1},
        "units": dict(UNITS),
        "legend": {
            "route": "periodic: the branch is periodic (hinged ends, V even in phi and h) and its singular points "
                     "are computed at mpmath precision about a base state integrated by Taylor series over one "
                     "period, certified at two precisions (digits; verify.references.singular_model); clamped: "
                     "the same by shooting from a clamped end to the centre (V even in phi); the solver's location "
                     "beside (bvp_Delta_over_lambda); solver: the float64 solver's points "
                     "(verify.bvp.primary.singular_points), not certified (grid_digits: two grids agree)",
            "count_check": "the number of certified points of each parity against the solver's, found "
                           "independently (the certified scan takes equal steps and could miss two zeros within "
                           "one): agree is false where they differ",
            "primary_index": "stability index at fixed Delta of the primary branch on each interval between "
                             "the singular points (the solver's state at the midpoint; None, with why, where it "
                             "cannot be computed)",
            "onset": _JSON_LEGEND["onset"],
            "branch_class": "the symmetry class (parity of h) of the primary branch, followed in it",
            "singular_points": "singular points of the primary branch at fixed Delta, in increasing Delta: parity "
                               "of the kernel mode dh, kind 'branch' or 'fold'; digits (route periodic): the digits "
                               "certified at two precisions, Delta_over_lambda_exact and P_exact the decimal "
                               "strings, end_angle phi(-L/2); grid_digits (route solver): the digits of Delta on "
                               "which the grid and 5/4 of it agree",
            "thresholds": "the envelope theory's thresholds (order 1: leading order in l = lambda/L; order 2: "
                          "with the next-order corrections) and the relative difference of the first singular "
                          "point of the same parity (solver_rel_diff: point/threshold - 1)",
        },
    }


def _format_solver_route(res: dict) -> str:
    periodic = res["route"] in ("periodic", "clamped")
    out = [f"model {res['model']['name']}: {res['model']['description']}",
           f"L/lambda = {res['L_over_lambda']}; primary branch in the class of {res['branch_class']} h",
           _wrap("units: Delta/lambda, with lambda = 2 pi (B/K)^(1/4) the wavelength of the foundation of stiffness "
                 "K (rho g for a liquid); P in units of (B K)^(1/2)", "       "),
           "",
           "onset: the flat state buckles at the loads",
           "  " + ", ".join(f"P = {o['P'][:16]} ({o['parity']} h, {o['digits']:.0f} digits)" for o in res["onset"]),
           ""]
    if periodic:
        how = "over one period" if res["route"] == "periodic" else "from a clamped end to the centre"
        out.append(_wrap(f"singular points of the primary ({res['route']}) branch at fixed Delta, Delta/L <= "
                         f"{res['Delta_over_L_max']:.4g}: base state integrated at mpmath precision {how}, digits "
                         "certified at two precisions; the solver's own location beside:", "  "))
        out.append(f"  {'':5s}{'Delta/lambda':24s}  {'P':24s}  parity  digits  solver Delta/lambda")
        for i, p in enumerate(res["singular_points"]):
            bvp = f"{p['bvp_Delta_over_lambda']:.10f}" if "bvp_Delta_over_lambda" in p else "(not found)"
            out.append(f"  {f'[{i}]':5s}{p['Delta_over_lambda_exact'][:24]:24s}  {p['P_exact'][:24]:24s}  "
                       f"{p['parity']:6s}  {p['digits']:6.0f}  {bvp}")
        cc = res["count_check"]
        counts = ", ".join(f"{par} {c['certified']} certified / {c['solver']} solver" for par, c in cc["by_parity"].items())
        out.append(f"  count check against the solver: {counts}: "
                   + ("agree" if cc["agree"] else "DISAGREE (a zero may be missed by the scan, or the solver's)"))
    else:
        out.append(_wrap(f"singular points of the primary branch at fixed Delta, Delta/L <= "
                         f"{res['Delta_over_L_max']:.4g}, from the solver (float64, not certified: "
                         f"{res.get('why_not_certified', '')}; grid digits: the agreement of two grids):",
                         "  "))
        out.append(f"  {'':5s}{'Delta/lambda':16s}  {'P':16s}  parity  kind    grid digits")
        for i, p in enumerate(res["singular_points"]):
            d = "-" if p["grid_digits"] is None else f"{p['grid_digits']}"
            out.append(f"  {f'[{i}]':5s}{p['Delta_over_lambda']:<16.10f}  {p['P']:<16.10f}  {p['parity']:6s}  "
                       f"{p['kind']:6s}  {d}")
    out.append("")
    out.append("index of the primary branch at fixed Delta (the solver's, at each interval's midpoint):")
    for iv in res["primary_index"]:
        idx = f"(not computed: {iv['why']})" if iv["index"] is None else f"{iv['index']}"
        out.append(f"  {iv['from']:.6f} .. {iv['to']:.6f}  {idx}")
    if res["thresholds"]:
        out.append("")
        out.append("envelope thresholds (order 1: leading order in lambda/L; 2: the next) against the first point "
                   "of their parity:")
        for t in res["thresholds"]:
            diff = f"{t['solver_rel_diff']:+.3e}" if "solver_rel_diff" in t else "(no point)"
            out.append(f"  {t['name']:48s} order {t['order']}  Delta/lambda = {t['Delta_over_lambda']:.6f}  "
                       f"point/threshold - 1: {diff}")
    return "\n".join(out)


def _wrap(text: str, indent: str) -> str:
    return textwrap.fill(text, width=100, subsequent_indent=indent, break_on_hyphens=False)


def format_text(res: dict) -> str:
    """The text output of the command for a result of :func:`transitions`."""
    if "route" in res:  # a model other than the paper's (solver_route)
        return _format_solver_route(res)
    out = []
    L_over = res["L_over_lambda"]
    L_text = f"L = {2 * L_over:g} pi, commensurate" if res["commensurate"] else "incommensurate: L/pi not an integer"
    out.append(f"model {res['model']['name']}: {res['model']['description']}")
    out.append(f"L/lambda = {L_over} ({L_text}); periodic branch of mode n = {res['mode_n']}")
    out.append(_wrap("units: Delta/lambda, s/lambda (from the centre), with lambda = 2 pi (B/(rho g))^(1/4) the "
                     "wrinkle wavelength; P in units of (B rho g)^(1/2); E per unit width in units of "
                     "(B^3 rho g)^(1/4)", "       "))
    out.append("columns:")
    dig = LEGEND["digits"].replace("dps and dps + extra", f"{res['exact']['dps']} and "
                                   f"{res['exact']['dps'] + res['exact']['extra']}")
    for key, text in (("n", LEGEND["n"]), ("parity", LEGEND["parity"]), ("envelope", LEGEND["envelope"]),
                      ("digits", dig), ("index", LEGEND["index"])):
        out.append(_wrap(f"  {key:9s} {text}", " " * 12))
    out.append("")
    out.append("onset: the flat state buckles (at Delta = 0, the sheet being incompressible) at the loads")
    out.append("  " + ", ".join(f"P = {o['P'][:16]} ({o['parity']} h, {o['digits']:.0f} digits)" for o in res["onset"]))
    out.append("")
    out.append(f"singular points of the periodic branch at fixed Delta, exact (Sec. III), "
               f"Delta/L <= {res['Delta_over_L_max']:.4g}:")
    solver = "solver" in res
    out.append(f"  {'':5s}{'Delta/lambda':24s}  {'P':24s}  parity  envelope  digits"
               + ("  solver Delta/lambda" if solver else ""))
    for i, sp in enumerate(res["singular_points"]):
        bvp = ""
        if solver:
            bvp = f"  {sp['bvp_Delta_over_lambda']:.10f}" if "bvp_Delta_over_lambda" in sp else "  (not reached)"
        out.append(f"  {f'[{i}]':5s}{sp['Delta_over_lambda_exact'][:24]:24s}  {sp['P_exact'][:24]:24s}  "
                   f"{sp['parity']:6s}  {sp['envelope']:8s}  {sp['digits']:6.0f}{bvp}")
    pe = res["paper_estimate"]
    out.append(f"  Delta_F/lambda = {pe['Delta_F_over_lambda']:.6f}, printed beside them, is the paper's estimate "
               f"{pe['formula']},")
    out.append("    not an exact point")
    out.append("")
    out.append("index of the periodic branch at fixed Delta, on each interval of Delta/lambda:")
    out.append(f"  {'from .. to':24s}  index" + ("  solver index" if solver else ""))
    for iv in res["periodic_index"]:
        to = "..." if iv["to"] is None else f"{iv['to']:.6f}"
        bvp = ""
        if solver:
            bvp = f"  {iv['bvp_index']:12d}" if "bvp_index" in iv else "  (not reached)"
        out.append(f"  {iv['from']:.6f} .. {to:12s}  {iv['index']:5d}{bvp}")
    out.append("")
    if not solver:
        out.append("crossing branches: none computed (the solver runs with --branches >= 1 when the scan has "
                   "a singular point)")
        return "\n".join(out)
    out.append(f"crossing branches, from the solver (Chebyshev degree {res['solver']['chebyshev_degree']}), "
               "sampled along each:")
    out.append(_wrap("  (from: the singular point left; dir: +1 or -1, the two ways of leaving it; E - E_p: energy "
                     "minus the periodic branch's at the same Delta; s_max: where the largest deflection sits)",
                     "   "))
    out.append(f"  {'from':5s} {'dir':>3s}  {'Delta/lambda':12s}  {'E - E_p':11s}  index  s_max/lambda")
    for b in res["branches"]:
        frm = f"[{b['from_point']}]"
        if "error" in b:
            d = f"{b['direction']:+3d}" if "direction" in b else "   "
            out.append(f"  {frm:5s} {d}  failed: {b['error']}")
            continue
        out.append(f"  {frm:5s} {b['direction']:+3d}  {b['Delta_over_lambda']:<12.5f}  "
                   f"{b['energy_minus_periodic']:+.4e}  {b['index']:5d}  {b['s_of_max_deflection']:+.3f}")
    return "\n".join(out)


def add_parser(subparsers):
    """Register the ``transitions`` subcommand."""
    p = subparsers.add_parser("transitions", help="singular points and stability of the periodic branch",
                              description="The exact singular points of the periodic branch at fixed Delta, its "
                                          "stability index between them and the crossing branches from the solver. "
                                          "Units: lengths over lambda, P in units of (B rho g)^(1/2).")
    L, D, nb, steps = OPTIONS
    L.add_to(p, 3.5)
    D.add_to(p, None, default_text="0.2 up to L/lambda = 6, else 1.4 (lambda/L)^2; 0.1 for a model without the "
                                   "exact route")
    nb.add_to(p, 2)
    steps.add_to(p, 30)
    p.add_argument("--model", default="fluid-hinged",
                   help="the sheet model: a built-in name (python -m verify models) or a .toml file "
                        "(default fluid-hinged; the exact route needs the paper's model, another gets the solver's "
                        "singular points, not certified)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="set a model parameter (repeatable)")
    p.add_argument("--json", action="store_true", help="print JSON (self-describing: units and legend included)")
    return p


def main(args) -> int:
    """Run the subcommand; 0 on success."""
    from asymptotics import model_text

    from ._blas import single_blas_thread

    sheet = model_text.resolve(args.model, model_text.parse_params(args.param))
    with single_blas_thread():  # the branch following factors many small matrices
        res = transitions(args.L_over_lambda, args.Delta_over_L_max, n_branches=args.n_branches,
                          branch_steps=args.branch_steps, sheet=sheet)
    print(json.dumps(res, indent=2) if args.json else format_text(res))
    return 0
