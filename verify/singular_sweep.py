r"""``python -m verify singular-sweep``: exact singular points over many lengths, fits in lambda/L.

For L = N pi, N = 5..41, and a few incommensurate lengths, the first
singular point of each envelope parity of the exact periodic branch
(:func:`verify.references.singular.singular_points`, certified to >= 20
digits), and every point up to Delta/L = 0.2 for a few N.  The first
even-envelope point (the symmetric-fold bifurcation, the paper's
wrinkle-to-fold transition) and the first odd-envelope point (the lopsided
mode) are fitted as series in y = lambda/L:

    Delta L/lambda^2 = c_0 + c_1 y^2 + c_2 y^4 + ...,
    (P - 2)/y^2      = d_0 + d_1 y^2 + ...    (P = 2 - 8 pi^2/L^2 + b pi^4/L^4 + ...: d_0 = -2, b = 16 d_1),

by least squares at 50 digits; each coefficient is quoted from the fit over
N >= 9 with 6 terms, and its uncertainty is the largest change over fits with
N_min in {5, 7, 9, 11, 13} and 5 to 8 terms.  The fits are compared with the
paper's Delta_F = lambda^2/L and P_F = 2 - 8 pi^2/L^2 (Eqs. Deltacc, Pcc), with
the next order of the multiple-scale engine
(:func:`asymptotics.multiscale.next_order`: Delta_F and P_F through L^-3 and
L^-4) and with Appendix B's error estimates delta_Delta, delta_P
(:func:`asymptotics.appendix_b.delta_series_in_y`) against the actual errors
e_Delta = (Delta_exact - Delta_F)/Delta_exact, e_P = (P_exact - P_F)/P_exact.

The sweep runs on any executor (:func:`verify.sweeps.sweep`): serially, on a
process pool (``--workers K``) or on a dask client.  Outputs in ``--out``:
``singular_points.csv`` (one row per point), ``singular_sweep.json`` (points,
fits, comparisons, timings) and ``singular_sweep.png``.
"""

from __future__ import annotations

import csv
import json
import math
import os
import threading
import time
from functools import lru_cache
from pathlib import Path

import mpmath

from asymptotics._cli import Option

from .references.singular import singular_points
from .sweeps import sweep

__all__ = [
    "COMMENSURATE",
    "INCOMMENSURATE",
    "FULL",
    "first_points",
    "all_points",
    "run_sweep",
    "fit_series",
    "fit_with_spread",
    "next_order_coefficients",
    "compare",
    "write_outputs",
    "add_parser",
    "main",
    "OPTIONS",
]

#: L/lambda = N/2, N = 5..41 (the issue's range).
COMMENSURATE = tuple(f"{N / 2:g}" for N in range(5, 42))
#: Incommensurate lengths of the issue (L/lambda).
INCOMMENSURATE = ("3.25", "5.25", "7.7", "10.25", "20.3")
#: Lengths whose every singular point up to Delta/L = 0.2 is listed.
FULL = ("3.5", "4", "5.5", "10.5")
DELTA_OVER_L_MAX = 0.2
FIT_NMIN = (5, 7, 9, 11, 13)
FIT_TERMS = (5, 6, 7, 8)
FIT_CENTRAL = (9, 6)
# mpmath's working precision is global to a process: threads of one process (a threaded dask
# worker) must take turns, or one thread's workdps changes another's arithmetic.
_MP_LOCK = threading.Lock()


# --------------------------------------------------------------------------- the points (picklable workers)
def _L_over_lambda(branch):
    """L/lambda as an mpf at the ambient precision (N/2 exactly for L = N pi)."""
    if branch.commensurate:
        return mpmath.mpf(int(branch.L_over_lambda.split("/")[0])) / 2
    return mpmath.mpf(branch.L_over_lambda)


def _rows(res):
    out = []
    for i, p in enumerate(res.points):
        with mpmath.workdps(40):
            DL = mpmath.nstr(mpmath.mpf(p.Delta_over_lambda) * _L_over_lambda(res.branch), 30)
        out.append({
            "L_over_lambda": res.branch.L_float / (2 * math.pi), "L_over_lambda_exact": res.branch.L_over_lambda,
            "n": res.branch.n, "commensurate": res.branch.commensurate, "rank": i,
            "envelope": p.envelope, "parity": p.parity, "k": p.k, "Delta_over_lambda": p.Delta_over_lambda,
            "Delta_over_L": p.Delta_over_L, "P": p.P, "digits": p.digits, "index_change": p.index_change,
            "Delta_L_over_lambda2": DL, "seconds": p.seconds, "cpu_seconds": p.cpu_seconds,
        })
    return out


def first_points(L_over_lambda) -> dict:
    """The first even- and odd-envelope singular points at one length (a sweep worker)."""
    t0, c0 = time.perf_counter(), time.process_time()
    with _MP_LOCK:
        res = singular_points(L_over_lambda, DELTA_OVER_L_MAX, first_only=True)
    return {"L_over_lambda": str(L_over_lambda), "rows": _rows(res), "scan": res.scan,
            "seconds": time.perf_counter() - t0, "cpu_seconds": time.process_time() - c0}


def all_points(L_over_lambda) -> dict:
    """Every singular point up to Delta/L = 0.2 and the index between them (a sweep worker)."""
    t0, c0 = time.perf_counter(), time.process_time()
    with _MP_LOCK:
        res = singular_points(L_over_lambda, DELTA_OVER_L_MAX)
    return {"L_over_lambda": str(L_over_lambda), "rows": _rows(res), "intervals": res.intervals, "scan": res.scan,
            "seconds": time.perf_counter() - t0, "cpu_seconds": time.process_time() - c0}


def run_sweep(lengths=COMMENSURATE + INCOMMENSURATE, full=FULL, executor=None, progress=True) -> dict:
    """First points at every length of ``lengths`` and all points at ``full``, on ``executor``."""
    t0 = time.perf_counter()
    firsts = sweep(first_points, list(lengths), executor, desc="first singular points", progress=progress)
    t1 = time.perf_counter()
    fulls = sweep(all_points, list(full), executor, desc="all singular points", progress=progress)
    return {"first": firsts, "full": fulls, "wall_seconds": {"first": t1 - t0, "full": time.perf_counter() - t1}}


# --------------------------------------------------------------------------- fits
def fit_series(ys, vals, terms: int):
    """Least-squares coefficients of sum_j c_j y^(2j), j < terms, at 50 digits (mpmath lists in, mpf out)."""
    with mpmath.workdps(50):
        ys = [mpmath.mpf(y) for y in ys]
        vals = [mpmath.mpf(v) for v in vals]
        A = mpmath.matrix([[y ** (2 * j) for j in range(terms)] for y in ys])
        c = mpmath.lu_solve(A.T * A, A.T * mpmath.matrix(vals))
        return [c[j] for j in range(terms)]


def _series_data(rows, envelope, quantity, parity_of_N=None):
    data = []
    for r in rows:
        if not r["commensurate"] or r["envelope"] != envelope or r["rank_in_envelope"] != 0:
            continue
        N = int(r["L_over_lambda_exact"].split("/")[0])
        if parity_of_N is not None and N % 2 != parity_of_N:
            continue
        with mpmath.workdps(50):
            y = mpmath.mpf(2) / N
            if quantity == "Delta":
                v = mpmath.mpf(r["Delta_L_over_lambda2"])
            else:
                v = (mpmath.mpf(r["P"]) - 2) / y**2
        data.append((N, y, v))
    return sorted(data)


def fit_with_spread(rows, envelope, quantity, parity_of_N=None, nmin=FIT_NMIN, terms=FIT_TERMS, central=FIT_CENTRAL):
    """Central coefficients and their spread over the fit ranges (floats), for one envelope and quantity."""
    data = _series_data(rows, envelope, quantity, parity_of_N)
    fits = {}
    for n0 in nmin:
        sub = [(y, v) for N, y, v in data if N >= n0]
        for t in terms:
            if len(sub) >= t + 3:
                fits[(n0, t)] = fit_series([y for y, _ in sub], [v for _, v in sub], t)
    if central not in fits:
        raise ValueError(f"not enough points for the central fit {central} ({len(data)} points)")
    cen = fits[central]
    spread = [0.0] * 3
    for c in fits.values():
        for j in range(3):
            spread[j] = max(spread[j], float(abs(c[j] - cen[j])))
    return {"coefficients": [float(x) for x in cen[:4]], "uncertainty": spread, "points": len(data),
            "N_range": [data[0][0], data[-1][0]] if data else None, "fits": len(fits)}


@lru_cache(maxsize=None)
def next_order_coefficients() -> dict:
    """Delta_F L/lambda^2 = 1 + a_1 y^2 and P_F = 2 - 2 y^2 + (b/16) y^4 from the engine's next order."""
    import sympy as sp

    from asymptotics import model as M
    from asymptotics import multiscale as MS

    no = MS.next_order()
    yy = sp.Symbol("y", positive=True)
    L = M.L
    lam = 2 * sp.pi
    D = sp.expand(sp.simplify(no.Delta_F.subs(L, lam / yy) / lam**2 * (lam / yy)))
    P = sp.expand(sp.simplify(no.P_F.subs(L, lam / yy)))
    return {
        "Delta_F_L_over_lambda2": [D.coeff(yy, 2 * j) for j in range(3)],
        "(P_F-2)/y^2": [sp.expand((P - 2) / yy**2).coeff(yy, 2 * j) for j in range(3)],
        "Delta_F": str(no.Delta_F), "P_F": str(no.P_F),
    }


def _errors(rows):
    """e_Delta = (Delta - Delta_F)/Delta and e_P = (P - P_F)/P at the first even-envelope points (L = N pi)."""
    out = []
    for N, y, v in _series_data(rows, "even", "Delta"):
        r = next(r for r in rows if r["commensurate"] and r["envelope"] == "even" and r["rank_in_envelope"] == 0
                 and int(r["L_over_lambda_exact"].split("/")[0]) == N)
        with mpmath.workdps(50):
            Lv = N * mpmath.pi
            D = mpmath.mpf(r["Delta_over_L"]) * Lv
            P = mpmath.mpf(r["P"])
            DF, PF = 4 * mpmath.pi**2 / Lv, 2 - 8 * mpmath.pi**2 / Lv**2
            out.append({"N": N, "y": float(y), "e_Delta": (D - DF) / D, "e_P": (P - PF) / P})
    return out


def local_exponents(errs, key):
    """-d ln|e|/d ln L between consecutive lengths (floats)."""
    out = []
    for a, b in zip(errs, errs[1:]):
        with mpmath.workdps(30):
            out.append((b["N"], float(-mpmath.log(abs(b[key] / a[key])) / mpmath.log(mpmath.mpf(b["N"]) / a["N"]))))
    return out


def compare(rows) -> dict:
    """Fits of both envelopes against the leading and next order and against Appendix B's estimates."""
    import sympy as sp

    from asymptotics import appendix_b as AB

    nxt = next_order_coefficients()
    res = {"fits": {}, "leading_order": {"even": {"Delta_L_over_lambda2": 1, "(P-2)/y^2": -2},
                                         "odd": {"Delta_L_over_lambda2": 0.25, "(P-2)/y^2": -0.5}},
           "next_order": {"Delta_F_L_over_lambda2": [float(c) for c in nxt["Delta_F_L_over_lambda2"]],
                          "(P_F-2)/y^2": [float(c) for c in nxt["(P_F-2)/y^2"]],
                          "Delta_F": nxt["Delta_F"], "P_F": nxt["P_F"]}}
    for env in ("even", "odd"):
        res["fits"][env] = {}
        for qty in ("Delta", "P"):
            key = "Delta_L_over_lambda2" if qty == "Delta" else "(P-2)/y^2"
            entry = {"all_N": fit_with_spread(rows, env, qty)}
            for name, par in (("odd_N", 1), ("even_N", 0)):
                try:
                    entry[name] = fit_with_spread(rows, env, qty, parity_of_N=par, nmin=(5, 9, 13), terms=(4, 5, 6),
                                                  central=(9, 5))
                except ValueError as exc:
                    entry[name] = {"error": str(exc)}
            res["fits"][env][key] = entry
    c = res["fits"]["even"]["(P-2)/y^2"]["all_N"]
    res["b_of_P"] = {"fit": 16 * c["coefficients"][1], "uncertainty": 16 * c["uncertainty"][1],
                     "next_order": 16 * float(nxt["(P_F-2)/y^2"][1])}
    errs = _errors(rows)
    ser = AB.delta_series_in_y(4)
    yy = AB.y
    dD = sp.lambdify(yy, ser["delta_Delta"], "mpmath")
    dP = sp.lambdify(yy, ser["delta_P"], "mpmath")
    tab = []
    for e in errs:
        with mpmath.workdps(30):
            yv = mpmath.mpf(2) / e["N"]
            tab.append({"N": e["N"], "L_over_lambda": e["N"] / 2, "e_Delta": float(e["e_Delta"]), "e_P": float(e["e_P"]),
                        "e_Delta/y^2": float(e["e_Delta"] / yv**2), "e_P/y^4": float(e["e_P"] / yv**4),
                        "delta_Delta (App. B)": float(dD(yv)), "delta_P (App. B)": float(dP(yv))})
    res["errors"] = tab
    res["local_exponents"] = {"e_Delta": local_exponents(errs, "e_Delta"), "e_P": local_exponents(errs, "e_P")}
    return res


# --------------------------------------------------------------------------- outputs
def _tag_ranks(rows):
    seen = {}
    for r in sorted(rows, key=lambda r: (r["L_over_lambda"], mpmath.mpf(r["k"]))):
        key = (r["L_over_lambda_exact"], r["envelope"])
        r["rank_in_envelope"] = seen.get(key, 0)
        seen[key] = seen.get(key, 0) + 1
    return rows


def _timing(result) -> dict:
    pts = [(r["L_over_lambda"], r["cpu_seconds"], r["seconds"]) for item in result["first"] + result["full"] for r in item["rows"]]
    by = {}
    for x, c, s in pts:
        by.setdefault(round(x, 4), []).append(c)
    small = [c for x, c, _ in pts if x <= 6]
    large = [c for x, c, _ in pts if x >= 15]
    return {"per_point_cpu_seconds_by_L_over_lambda": {str(k): sum(v) / len(v) for k, v in sorted(by.items())},
            "mean_cpu_per_point_L<=6": sum(small) / len(small) if small else None,
            "mean_cpu_per_point_L>=15": sum(large) / len(large) if large else None,
            "ratio_large_over_small": (sum(large) / len(large)) / (sum(small) / len(small)) if small and large else None,
            "sweep_wall_seconds": result["wall_seconds"]}


def _plot(rows, cmp, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for env, mk, lead in (("even", "o", 1.0), ("odd", "s", 0.25)):
        sel = [r for r in rows if r["envelope"] == env and r["rank_in_envelope"] == 0]
        xs = np.array([(1 / r["L_over_lambda"]) ** 2 for r in sel])
        vs = np.array([float(r["Delta_L_over_lambda2"]) for r in sel])
        cm = np.array([r["commensurate"] for r in sel])
        ax[0].plot(xs[cm], vs[cm], mk, mfc="none", label=f"{env} envelope, L = N pi (exact)")
        if (~cm).any():
            ax[0].plot(xs[~cm], vs[~cm], mk, color="k", ms=4, label=f"{env}, incommensurate")
        ax[0].axhline(lead, color="0.6", lw=0.8)
        c = cmp["fits"][env]["Delta_L_over_lambda2"]["all_N"]["coefficients"]
        yy = np.linspace(0, xs.max() * 1.05, 100)
        ax[0].plot(yy, sum(cj * yy**j for j, cj in enumerate(c)), "-", lw=0.8, label=f"fit ({env})")
    nx = cmp["next_order"]["Delta_F_L_over_lambda2"]
    yy = np.linspace(0, 0.17, 50)
    ax[0].plot(yy, nx[0] + nx[1] * yy, "--", color="C3", label=r"next order $1 - (\lambda/L)^2/8$")
    ax[0].set_xlabel(r"$(\lambda/L)^2$")
    ax[0].set_ylabel(r"$\Delta L/\lambda^2$ at the first singular point")
    ax[0].legend(fontsize=7)
    e = cmp["errors"]
    Ls = np.array([r["L_over_lambda"] for r in e])
    ax[1].loglog(Ls, np.abs([r["e_Delta"] for r in e]), "o", mfc="none", label=r"$|e_\Delta|$ exact")
    ax[1].loglog(Ls, np.abs([r["e_P"] for r in e]), "s", mfc="none", label=r"$|e_P|$ exact")
    ax[1].loglog(Ls, [r["delta_Delta (App. B)"] for r in e], "-", color="C0", label=r"$\delta_\Delta$ (App. B)")
    ax[1].loglog(Ls, [r["delta_P (App. B)"] for r in e], "-", color="C1", label=r"$\delta_P$ (App. B)")
    ax[1].set_xlabel(r"$L/\lambda$")
    ax[1].set_ylabel("relative error of the paper's value")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_outputs(result, out_dir) -> dict:
    """Write the CSV, JSON and plot; return the summary (fits, comparisons, timings)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rows = _tag_ranks([r for item in result["first"] for r in item["rows"]])
    full_rows = _tag_ranks([r for item in result["full"] for r in item["rows"]])
    cmp = compare(rows)
    summary = {"comparison": cmp, "timing": _timing(result),
               "full": [{"L_over_lambda": it["L_over_lambda"], "points": it["rows"], "intervals": it["intervals"]}
                        for it in result["full"]],
               "first": rows,
               "provenance": {"generator": "python -m verify singular-sweep", "mpmath": mpmath.__version__,
                              "dps": "30 certified against 45 (verify.references.singular)"}}
    cols = ["L_over_lambda", "L_over_lambda_exact", "n", "commensurate", "rank", "rank_in_envelope", "envelope", "parity",
            "k", "Delta_over_lambda", "Delta_over_L", "Delta_L_over_lambda2", "P", "digits", "index_change",
            "seconds", "cpu_seconds"]
    tmp = out / "singular_points.csv.new"
    with open(tmp, "w", newline="") as fh:
        fh.write("# exact singular points of the periodic branch at fixed Delta: python -m verify singular-sweep; "
                 f"mpmath {mpmath.__version__}; values at 45 digits, 'digits' agreeing with 30\n")
        w = csv.DictWriter(fh, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in rows + full_rows:
            w.writerow(r)
    os.replace(tmp, out / "singular_points.csv")
    tmp = out / "singular_sweep.json.new"
    tmp.write_text(json.dumps(summary, indent=1, default=str))
    os.replace(tmp, out / "singular_sweep.json")
    try:
        _plot(rows, cmp, out / "singular_sweep.png")
        summary["plot"] = str(out / "singular_sweep.png")
    except ImportError:  # matplotlib is an optional extra
        summary["plot"] = None
    return summary


# --------------------------------------------------------------------------- command line
#: The options with a range (:class:`asymptotics._cli.Option`): the ranges in ``--help``, their validation
#: and the option names in error messages.
OPTIONS = (Option("--workers", "workers", int, 1, help="worker processes of the pool, 1 for a serial run"),)


def add_parser(subparsers):
    """Register the ``singular-sweep`` subcommand."""
    p = subparsers.add_parser("singular-sweep", help="exact singular points over N = 5..41 and fits in lambda/L",
                              description="The exact singular points of the periodic branch for L = N pi, "
                                          "N = 5..41, and incommensurate lengths; fits of Delta L/lambda^2 and "
                                          "(P - 2)/(lambda/L)^2 as series in (lambda/L)^2. Units: lengths over "
                                          "lambda, P in units of (B rho g)^(1/2).")
    OPTIONS[0].add_to(p, 2)
    p.add_argument("--out", default="report/singular", help="output folder (default report/singular)")
    p.add_argument("--quick", action="store_true", help="N = 5..21 odd only, no incommensurate or full lists")
    p.add_argument("--json", action="store_true", help="print the summary JSON")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    return p


def main(args) -> int:
    """Run the subcommand; 0 on success."""
    import concurrent.futures as cf

    OPTIONS[0].check(args.workers)
    lengths = COMMENSURATE + INCOMMENSURATE
    full = FULL
    if args.quick:
        lengths, full = tuple(f"{N / 2:g}" for N in range(5, 42, 2)), ("3.5",)
    ex = cf.ProcessPoolExecutor(args.workers) if args.workers > 1 else None
    try:
        result = run_sweep(lengths, full, ex, progress=not args.quiet)
    finally:
        if ex is not None:
            ex.shutdown()
    summary = write_outputs(result, args.out)
    if args.json:
        print(json.dumps(summary, indent=1, default=str))
        return 0
    cmp = summary["comparison"]
    for env in ("even", "odd"):
        for key, f in cmp["fits"][env].items():
            a = f["all_N"]
            print(f"{env:4s} envelope  {key:22s} = " + " + ".join(
                f"({c:.6g} +- {u:.1g}) y^{2 * j}" for j, (c, u) in enumerate(zip(a["coefficients"], a["uncertainty"]))))
    print(f"b in P = 2 - 8 pi^2/L^2 + b pi^4/L^4: fit {cmp['b_of_P']['fit']:.6g} +- {cmp['b_of_P']['uncertainty']:.1g}, "
          f"next order {cmp['b_of_P']['next_order']:.6g}")
    print(f"outputs in {args.out}")
    return 0
