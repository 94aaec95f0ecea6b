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
"""

from __future__ import annotations

import json
import math
import time


__all__ = ["add_parser", "main", "transitions", "L_OVER_LAMBDA_RANGE"]

LAMBDA = 2 * math.pi
#: Lengths the command accepts: the collocation grid has 36 points per wavelength (dense
#: Jacobians of size ~ 108 L/lambda), so beyond 25 wavelengths a run takes many minutes.
L_OVER_LAMBDA_RANGE = (1.0, 25.0)


def _validate(L_over_lambda, Delta_over_L_max, n_branches, branch_steps):
    from asymptotics._validate import check_finite, check_interval

    from .references.singular import DELTA_OVER_L_MAX

    check_finite("L_over_lambda", L_over_lambda)
    lo, hi = L_OVER_LAMBDA_RANGE
    check_interval("L_over_lambda", L_over_lambda, lo, hi)
    if Delta_over_L_max is not None:
        check_finite("Delta_over_L_max", Delta_over_L_max)
        check_interval("Delta_over_L_max", Delta_over_L_max, 0.0, DELTA_OVER_L_MAX, lo_open=True)
    if isinstance(n_branches, bool) or not isinstance(n_branches, int) or n_branches < 0:
        raise ValueError(f"n_branches must be an integer >= 0, got {n_branches!r}")
    if isinstance(branch_steps, bool) or not isinstance(branch_steps, int) or branch_steps < 1:
        raise ValueError(f"branch_steps must be an integer >= 1, got {branch_steps!r}")


def transitions(
    L_over_lambda: float,
    Delta_over_L_max: float | None = None,
    *,
    npts: int | None = None,
    n_branches: int = 2,
    branch_steps: int = 30,
    dps: int = 30,
) -> dict:
    """The singular points, index intervals and crossing branches of the periodic branch.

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

    _validate(L_over_lambda, Delta_over_L_max, n_branches, branch_steps)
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
    return {
        "L_over_lambda": L_over_lambda,
        "mode_n": n,
        "commensurate": exact.branch.commensurate,
        "chebyshev_degree": npts,
        "Delta_F_over_lambda": 1.0 / L_over_lambda,
        "Delta_over_L_max": Delta_over_L_max,
        "singular_points": points,
        "periodic_index": intervals,
        "branches": branches,
        "exact": {"dps": exact.dps, "extra": exact.extra, "scan": exact.scan, "small_delta": exact.small_delta},
        "timing": {"exact_wall_seconds": t1 - t0, "exact_cpu_seconds": c1 - c0,
                   "solver_wall_seconds": time.perf_counter() - t1, "solver_cpu_seconds": time.process_time() - c1},
        "units": "lengths over lambda; P in units of (B K^3)^(1/2); s measured from the centre",
    }


def add_parser(subparsers):
    """Register the ``transitions`` subcommand."""
    p = subparsers.add_parser("transitions", help="singular points and stability of the periodic branch")
    p.add_argument("--L-over-lambda", type=float, default=3.5, help="sheet length in wavelengths (default 3.5)")
    p.add_argument("--Delta-over-L-max", type=float, default=None,
                   help="end of the exact scan (default 0.2 up to L/lambda = 6, else 1.4 (lambda/L)^2)")
    p.add_argument("--branches", type=int, default=2, help="singular points at which to switch branch (default 2)")
    p.add_argument("--branch-steps", type=int, default=30, help="continuation steps along each crossing branch (default 30)")
    p.add_argument("--json", action="store_true", help="print JSON")
    return p


def main(args) -> int:
    """Run the subcommand; 0 on success."""
    from ._blas import single_blas_thread

    with single_blas_thread():  # the branch following factors many small matrices
        res = transitions(args.L_over_lambda, getattr(args, "Delta_over_L_max", None),
                          n_branches=getattr(args, "branches", 2), branch_steps=getattr(args, "branch_steps", 30))
    if args.json:
        print(json.dumps(res, indent=2))
        return 0
    print(f"L/lambda = {res['L_over_lambda']}, n = {res['mode_n']}, Delta_F/lambda = {res['Delta_F_over_lambda']:.6f}")
    print(f"singular points of the periodic branch (fixed Delta, Delta/L <= {res['Delta_over_L_max']:.4g}):")
    for i, sp in enumerate(res["singular_points"]):
        bvp = f"  (solver {sp['bvp_Delta_over_lambda']:.10f})" if "bvp_Delta_over_lambda" in sp else ""
        print(f"  [{i}] Delta/lambda = {sp['Delta_over_lambda_exact'][:24]}  P = {sp['P_exact'][:24]}  {sp['parity']:4s}"
              f"  digits {sp['digits']:.0f}{bvp}")
    print("index of the periodic branch at fixed Delta:")
    for iv in res["periodic_index"]:
        to = "..." if iv["to"] is None else f"{iv['to']:.6f}"
        bvp = f"  (solver {iv['bvp_index']})" if "bvp_index" in iv else ""
        print(f"  {iv['from']:.6f} .. {to}: {iv['index']}{bvp}")
    print("crossing branches:")
    for b in res["branches"]:
        if "error" in b:
            print(f"  from [{b['from_point']}] dir {b.get('direction', 0):+d}: {b['error']}")
            continue
        print(
            f"  from [{b['from_point']}] dir {b['direction']:+d}: Delta/lambda = {b['Delta_over_lambda']:.5f}"
            f"  E - E_p = {b['energy_minus_periodic']:+.4e}  index {b['index']}  s_max/lambda = {b['s_of_max_deflection']:+.3f}"
        )
    return 0
