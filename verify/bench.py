"""Speed against error: every evaluation method of each quantity, timed and checked.

``python -m verify bench [--json] [--out DIR] [--quick]``

For each quantity the methods are, where the toolkit has them: the truncated
series at each order, the generated float64 code and the generated mpmath
code (:mod:`asymptotics._generated`) at several precisions, the hand-written
float64 module :mod:`asymptotics.wrinkle`, a naive SciPy formula, mpmath
evaluating the defining formula at several precisions, python-flint Arb
(``acb.elliptic_k``/``elliptic_e``, the ball's midpoint), the boundary-value
solver :func:`verify.bvp.collocation.solve` at several resolutions, and the
asymptotic formula against the exact one.  Each method is timed on the fixed
sample (vectorized where the method is, on the sample repeated to about 2e4
points so that the Python call overhead does not dominate; scalar loops for
mpmath, Arb and the solver) with ``time.perf_counter``, repeated, minimum,
divided by the number of points; its error is the maximum relative error against a 50-digit mpmath
reference (mpmath's own ellipk/ellipe/ellipfun/findroot/quad evaluating the
defining formulas, with guard digits where they cancel) over the same
sample, which includes the hard edges (Delta/L = 1e-16 and 1/9, k = 1e-8 and
0.999, m = 1e-12, m1 = 1e-15, L/lambda = 2 and 1e4).  For the profiles,
which cross zero, the error is relative to the amplitude.

Also measured in the same run: the time of each generated float64 function
over the bare SciPy special-function calls its expression needs (the minimal
set of ``scipy.special`` calls of the same expression, on the same arrays;
where SciPy's minimal set is inaccurate, the accurate minimal set is given
too), with calls interleaved and the minimum over repeats taken, so that the
load of a shared machine cancels; and the generated float64 code's error at
each hard edge.

Each method's error is also split (keys ``max_rel_error_own_domain``,
``max_rel_error_hard_edges``): over its own domain without the hard edges
(the whole sample, except the series, which count only where the dispatcher
uses them, and the m -> 1 formulas, on m1 <= 1e-3), and at the hard edges
inside that domain, so that each method shows the error it has where it is
meant to be used.

Written to the output folder (default ``report/bench/``): ``bench.md`` (the
tables), ``bench.json``, ``pareto.png`` (log-log time against the error on
the own domain, one panel per family of quantities, each quantity's Pareto
front, the hard-edge errors as crosses, the float64 epsilon and the requested
tolerance as lines) and ``pareto.caption.md`` (what it draws, with the table
of its points).  ``--json`` prints the list of rows (:data:`KEYS`) to
standard output.
"""

from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path

import mpmath
import numpy as np
from scipy import special as sc

__all__ = ["add_parser", "main", "run", "KEYS"]

REF_DPS = 50
TWO_PI = 2 * math.pi
#: keys of every JSON row: ``max_rel_error`` over the whole sample (hard edges included, as before);
#: ``max_rel_error_own_domain`` over the method's own domain without the hard edges, and
#: ``max_rel_error_hard_edges`` over the hard edges inside that domain (None where there are none)
KEYS = ("quantity", "method", "seconds_per_eval", "max_rel_error", "n_points", "domain",
        "max_rel_error_own_domain", "n_points_own_domain", "max_rel_error_hard_edges", "n_hard_edges")
L_PERIODIC = 7 * math.pi  # L/lambda = 3.5, N = 7 (the paper's Fig. 2)


def add_parser(subparsers):
    """Register the ``bench`` subcommand on an argparse ``subparsers`` object."""
    b = subparsers.add_parser("bench", help="speed against error of every evaluation method",
                              description="Time per evaluation (seconds) against the largest relative error "
                                          f"(against mpmath at {REF_DPS} digits) of every evaluation method, on fixed "
                                          "samples; a table (bench.md, bench.json) and a Pareto plot in --out.")
    b.add_argument("--json", action="store_true", help="print the results as JSON to standard output")
    b.add_argument("--out", default="report/bench", help="output folder (default: report/bench/)")
    b.add_argument("--quick", action="store_true", help="small samples and few repeats (for tests)")
    return b


# --------------------------------------------------------------------------- samples
def _samples(n):
    """The fixed samples, hard edges included (each list ends with its edges)."""
    k = np.concatenate([np.logspace(-8, math.log10(0.999), n), [1e-8, 0.999, math.sqrt(0.5)]])
    t = np.concatenate([np.logspace(-16, math.log10(1 / 9), n), [1e-16, 1 / 9]])
    # fold branch: small m passed as m (1e-12 .. 0.5), m near 1 passed as m1 (1e-15 .. 0.5)
    ms = np.concatenate([np.logspace(-12, math.log10(0.5), n // 2), [1e-12]])
    m1b = np.concatenate([np.logspace(-15, math.log10(0.5), n // 2), [1e-15]])
    Lr = np.exp(np.linspace(math.log(2), math.log(1e4), ms.size + m1b.size))
    Lr[[0, -1, ms.size - 1]] = [2.0, 1e4, 2.0]
    L = TWO_PI * Lr
    # small-m samples for the series (m <= 0.1)
    msm = np.concatenate([np.logspace(-12, -1, n // 2), [1e-12, 0.1]])
    Lsm = TWO_PI * np.exp(np.linspace(math.log(2), math.log(1e4), msm.size))
    # near Delta_F: t = L (Delta - Delta_F)/pi^2 in [1e-8, 0.05]
    tw = np.concatenate([np.logspace(-8, math.log10(0.05), n // 2), [1e-8, 0.05]])
    Lw = TWO_PI * np.exp(np.linspace(math.log(2), math.log(1e4), tw.size))
    m1_K = np.concatenate([np.logspace(-15, -1, n), [1e-15]])
    # Landau: m in [1e-4, 0.999], tau in [1, 30] (tau_F = 8.886)
    nl = max(8, n // 8)
    ml = np.concatenate([np.logspace(-4, math.log10(0.999), nl), [0.999]])
    taul = np.exp(np.linspace(0.0, math.log(30.0), ml.size))
    # profiles: s across the sheet
    sp_ = np.linspace(-0.5, 0.5, n // 2)
    return {"k": k, "t": t, "ms": ms, "m1b": m1b, "Ls": L[: ms.size], "Lb": L[ms.size:], "msm": msm, "Lsm": Lsm,
            "tw": tw, "Lw": Lw, "m1_K": m1_K, "ml": ml, "taul": taul, "sfrac": sp_}


def _derived(S):
    """Add the point sets that need mpmath to build (once, before any tiling)."""
    S = dict(S)
    S["DL"] = np.array(_fold_delta_points(S))
    S["W"] = np.array(_weak_points(S))
    hp = _profile_points(S, "periodic")
    S["hp_s"], S["hp_k"] = np.array([x[0] for x in hp]), np.array([x[1] for x in hp])
    hf = _profile_points(S, "fold")
    S["hf_s"] = np.array([x[0] for x in hf])
    S["hf_v"] = np.array([x[1][1] for x in hf])
    S["hf_isM"] = np.array([x[1][0] == "m" for x in hf])
    S["hf_L"] = hf[0][2]
    return S


def _tiled(S, reps):
    """Every sample array repeated ``reps`` times (pairings kept), for timing the vectorized methods."""
    return {k: (np.tile(v, reps) if isinstance(v, np.ndarray) else v) for k, v in S.items()}


def _mp(x):
    return x if isinstance(x, mpmath.mpf) else mpmath.mpf(float(x))


def _fold_points(S):
    """(exact parameter m, L) of the fold sample: small m as given, then 1 - m1 (exact at the working precision)."""
    return [(_mp(x), _mp(L)) for x, L in zip(S["ms"], S["Ls"])] + [(1 - _mp(q), _mp(L)) for q, L in zip(S["m1b"], S["Lb"])]


def _mp_m_of_t(t):
    t = _mp(t)
    if t == 0:
        return mpmath.mpf(0)
    return mpmath.findroot(lambda x: 2 * (1 - mpmath.ellipe(x) / mpmath.ellipk(x)) - t, t)


def _mp_P_of_t(t):
    mv = _mp_m_of_t(t)
    x2 = (2 * mpmath.ellipk(mv) / mpmath.pi) ** 2
    return x2 + (1 - 2 * mv) / x2


def _mp_y_of_tau(tau):
    if tau <= mpmath.pi**2 / 4:  # at or below the threshold (a rounded Delta_F): m = 0
        return mpmath.mpf(0)

    def ek(y):
        return mpmath.ellipe(-mpmath.expm1(-y)) * mpmath.ellipk(-mpmath.expm1(-y))

    y = mpmath.findroot(lambda y: ek(y) - tau, (mpmath.mpf(10) ** -40, 2 * tau + 2), solver="illinois", verify=False)
    return mpmath.findroot(lambda y: ek(y) - tau, y, verify=False)


def _mp_landau(mm, tau):
    """Delta G = 32 tau (G_env - tau/4) by quadrature of the envelope energy of Eq. (H1star), one period."""
    mm, tau = _mp(mm), _mp(tau)
    Kv, A2, m1 = mpmath.ellipk(mm), 4 / (2 - mm), 1 - mm

    def g(u):
        d2 = mpmath.ellipfun("dn", u, m=mm) ** 2
        return A2 * (2 * Kv / tau) ** 2 * (1 - d2) * (d2 - m1) + A2 * d2 / 4 - A2**2 * d2**2 / 16

    return 32 * tau * (tau / Kv * mpmath.quad(g, [0, Kv]) - tau / 4)


def _fold_delta_points(S):
    """(Delta, L) floats of the fold sample: Delta rounded from the exact branch, at least the float Delta_F.

    Below m ~ 1e-8, Delta - Delta_F ~ Delta_F m^2/32 is lost in the rounding of Delta: those points sit at
    Delta_F (m = 0 in the inversion, whose condition number is 1/m^2 there).
    """
    out = []
    with mpmath.workdps(REF_DPS):
        for mm, L in _fold_points(S):
            D = float(16 * mpmath.ellipe(mm) * mpmath.ellipk(mm) / L)
            out.append((max(D, 4 * math.pi**2 / float(L)), float(L)))
    return out


def _weak_points(S):
    return [(4 * math.pi**2 / L * (1 + t / 4), L) for t, L in zip(S["tw"], S["Lw"])]


def _profile_points(S, which):
    if which == "periodic":
        ks = np.array([1e-8, 1e-3, 0.3, 0.9, 0.999])
        return [(f * L_PERIODIC, k) for k in ks for f in S["sfrac"]]
    pars = [("m", 1e-12), ("m", 0.3), ("m1", 0.3), ("m1", 1e-8), ("m1", 1e-15)]
    L = TWO_PI * 20.0
    return [(f * L, p, L) for p in pars for f in S["sfrac"]]


def _close(x, vals):
    x = np.asarray(x, dtype=float)
    return np.any([np.isclose(x, v, rtol=1e-9, atol=0.0) for v in vals], axis=0)


def _point_params(S):
    """For each reference key: the parameters of its points, and which points are hard edges.

    ``{ref: {"edge": bool array, name: array, ...}}`` in the order of the reference list; the hard
    edges are those of the module docstring (k = 1e-8 and 0.999, Delta/L = 1e-16 and 1/9, m = 1e-12,
    m1 = 1e-15, L/lambda = 2 and 1e4), and m = 0.999 for the Landau sample.
    """
    k, t = S["k"], S["t"]
    ms, m1b = S["ms"], S["m1b"]
    m = np.concatenate([ms, 1 - m1b])
    m1 = np.concatenate([1 - ms, m1b])
    Lr = np.concatenate([S["Ls"], S["Lb"]]) / TWO_PI
    fold_edge = (np.concatenate([_close(ms, [1e-12]), _close(m1b, [1e-15])]) | _close(Lr, [2.0, 1e4]))
    fold = {"edge": fold_edge, "m": m, "m1": m1, "L/lambda": Lr}
    Lsm, Lw = S["Lsm"] / TWO_PI, S["Lw"] / TWO_PI
    small = {"edge": _close(S["msm"], [1e-12]) | _close(Lsm, [2.0, 1e4]), "m": S["msm"], "L/lambda": Lsm}
    kp = S["hp_k"]
    hf_m = np.where(S["hf_isM"], S["hf_v"], 1 - S["hf_v"])
    hf_m1 = np.where(S["hf_isM"], 1 - S["hf_v"], S["hf_v"])
    return {
        "dl": {"edge": _close(k, [1e-8, 0.999]), "k": k},
        "pd": {"edge": _close(t, [1e-16, 1 / 9]), "Delta/L": t},
        "fp": fold, "fd": fold, "fpD": fold,
        "fps": small, "fds": small,
        "fpW": {"edge": _close(Lw, [2.0, 1e4]), "t": S["tw"], "L/lambda": Lw},
        "K1": {"edge": _close(S["m1_K"], [1e-15]), "m1": S["m1_K"]},
        "bvp": {"edge": np.zeros(len(_bvp_t()), dtype=bool), "Delta/L": np.array(_bvp_t())},
        "hp": {"edge": _close(kp, [1e-8, 0.999]), "k": kp},
        "hf": {"edge": (S["hf_isM"] & _close(S["hf_v"], [1e-12])) | (~S["hf_isM"] & _close(S["hf_v"], [1e-15])),
               "m": hf_m, "m1": hf_m1},
        "lg": {"edge": _close(S["ml"], [0.999]), "m": S["ml"], "tau": S["taul"]},
    }


# The own domain of a method where it is narrower than its quantity's sample: the dispatcher's stated
# domains for the series (verify.dispatch: k <= 1/2, Landau m <= 0.2), and m1 <= 1e-3 for the m -> 1
# formulas (K = log(4/sqrt(m1)) drops O(m1 log m1): 1e-4 relative there).  Everything else claims the
# whole sample.
def _domain(quantity, method):
    """(text, predicate on a point-parameter dict -> bool mask) of a method's own domain."""
    if method.startswith("series k^"):
        return "k <= 1/2", lambda p: p["k"] <= 0.5
    if method.startswith("Landau series m^"):
        return "m <= 0.2", lambda p: p["m"] <= 0.2
    if method.startswith("asymptotic ") or (method.startswith("infinite-sheet limit") and "near" not in quantity):
        return "m1 <= 1e-3", lambda p: p["m1"] <= 1e-3
    if method.startswith("infinite-sheet limit"):
        return "whole sample (outside the limit's m -> 1: the wrong model, drawn for scale)", None
    return "whole sample", None


def _rel_errors(got, ref):
    """Per-point relative errors against the references (relative to the amplitude for profiles); inf if not finite."""
    out = []
    with mpmath.workdps(REF_DPS):
        for g, r in zip(np.atleast_1d(np.asarray(got, dtype=object)), ref):
            scale = abs(r[1]) if isinstance(r, tuple) else abs(r)
            r = r[0] if isinstance(r, tuple) else r
            g = mpmath.mpf(g) if not isinstance(g, mpmath.mpf) else g
            e = abs(g - r) / scale if scale != 0 else abs(g)
            out.append(float(e) if mpmath.isfinite(e) else float("inf"))
    return np.array(out)


def _split_errors(errs, params, quantity, method):
    """The error keys of a row: own domain without the hard edges, and the hard edges inside it."""
    text, pred = _domain(quantity, method)
    n = errs.size
    inside = np.ones(n, dtype=bool) if pred is None else np.asarray(pred(params), dtype=bool)[:n]
    edge = np.asarray(params["edge"], dtype=bool)[:n]
    own, hard = inside & ~edge, inside & edge

    def mx(sel):
        return float(np.max(errs[sel])) if sel.any() else None

    return {"domain": text, "max_rel_error_own_domain": mx(own), "n_points_own_domain": int(own.sum()),
            "max_rel_error_hard_edges": mx(hard), "n_hard_edges": int(hard.sum())}


def _references(S, quick):
    R = {}
    with mpmath.workdps(REF_DPS):
        R["dl"] = []
        for k in S["k"]:
            with mpmath.extradps(int(-2 * math.log10(k)) + 5):  # 1 - E/K cancels log10(1/k^2) digits
                R["dl"].append(+(2 * (1 - mpmath.ellipe(_mp(k) ** 2) / mpmath.ellipk(_mp(k) ** 2))))
        with mpmath.extradps(20):
            R["pd"] = [+_mp_P_of_t(t) for t in S["t"]]
        fp, fd = [], []
        for mm, L in _fold_points(S):
            Kv, Ev = mpmath.ellipk(mm), mpmath.ellipe(mm)
            fp.append(2 - 16 * (2 - mm) * Kv**2 / L**2)
            fd.append(16 * Ev * Kv / L)
        R["fp"], R["fd"] = fp, fd
        R["fps"], R["fds"] = [], []
        for mm, L in zip(S["msm"], S["Lsm"]):
            mm, L = _mp(mm), _mp(L)
            Kv, Ev = mpmath.ellipk(mm), mpmath.ellipe(mm)
            R["fps"].append(2 - 16 * (2 - mm) * Kv**2 / L**2)
            R["fds"].append(16 * Ev * Kv / L)
        R["fpD"] = []
        with mpmath.extradps(20):
            for D, L in _fold_delta_points(S):
                mm = -mpmath.expm1(-_mp_y_of_tau(_mp(D) * _mp(L) / 16))
                R["fpD"].append(+(2 - 16 * (2 - mm) * mpmath.ellipk(mm) ** 2 / _mp(L) ** 2))
            R["fpW"] = []
            for D, L in _weak_points(S):
                mm = -mpmath.expm1(-_mp_y_of_tau(_mp(D) * _mp(L) / 16))
                R["fpW"].append(+(2 - 16 * (2 - mm) * mpmath.ellipk(mm) ** 2 / _mp(L) ** 2))
        R["K1"] = [mpmath.ellipk(1 - _mp(q)) for q in S["m1_K"]]
        R["bvp"] = [+_mp_P_of_t(t) for t in _bvp_t()]
        R["hp"] = [(-(2 * k / (2 * 7 * mpmath.ellipk(_mp(k) ** 2) / _mp(L_PERIODIC)))
                    * mpmath.ellipfun("cn", 2 * 7 * mpmath.ellipk(_mp(k) ** 2) / _mp(L_PERIODIC) * _mp(s), m=_mp(k) ** 2),
                    _mp(L_PERIODIC) * _mp(k) / (7 * mpmath.ellipk(_mp(k) ** 2)))
                   for s, k in _profile_points(S, "periodic")]
        hf = []
        for s, (which, v), L in _profile_points(S, "fold"):
            with mpmath.extradps(20):
                mm = _mp(v) if which == "m" else 1 - _mp(v)
                Kv = mpmath.ellipk(mm)
                amp = 8 * Kv / _mp(L)
                hf.append((+(amp * mpmath.cos(_mp(s)) * mpmath.ellipfun("dn", 2 * _mp(s) * Kv / _mp(L), m=mm)), +amp))
        R["hf"] = hf
    with mpmath.workdps(30 if quick else 40):  # quadrature; 40 digits are 20 more than any method compared
        R["lg"] = [+_mp_landau(mm, tau) for mm, tau in zip(S["ml"], S["taul"])]
    return R


def _bvp_t():
    # Delta/L on the periodic branch of L = 7 pi, away from its singular points (Delta/L = 0.0204, 0.0807)
    return [1e-4, 1e-3, 5e-3, 0.04, 0.11]


def _max_rel(got, ref):
    worst = 0.0
    with mpmath.workdps(REF_DPS):
        for g, r in zip(np.atleast_1d(np.asarray(got, dtype=object)), ref):
            scale = abs(r[1]) if isinstance(r, tuple) else abs(r)  # (value, amplitude) for profiles
            r = r[0] if isinstance(r, tuple) else r
            g = mpmath.mpf(g) if not isinstance(g, mpmath.mpf) else g
            e = abs(g - r) / scale if scale != 0 else abs(g)
            if not mpmath.isfinite(e):
                return float("inf")
            worst = max(worst, float(e))
    return worst


def _arb_mid(x):
    """The midpoint of an Arb ball as an mpmath number, converted at the reference precision."""
    with mpmath.workdps(REF_DPS):
        return mpmath.mpf(x.real.mid().str(REF_DPS, radius=False))


def _time(fn, repeats):
    """(minimum time over ``repeats`` calls, last output): the minimum is the least disturbed by a shared machine."""
    times = []
    out = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


class _flint_prec:
    """``with _flint_prec(bits):`` sets python-flint's working precision and restores it."""

    def __init__(self, bits):
        self.bits = bits

    def __enter__(self):
        import flint

        self.old = flint.ctx.prec
        flint.ctx.prec = self.bits

    def __exit__(self, *exc):
        import flint

        flint.ctx.prec = self.old


# --------------------------------------------------------------------------- the methods
def _methods(S, quick):
    from asymptotics import numeric, wrinkle
    from asymptotics._generated import fold_f64, fold_mp, limits_f64, periodic_f64, periodic_mp, series_f64

    k, t, m1K = S["k"], S["t"], S["m1_K"]
    ms, m1b, Ls, Lb = S["ms"], S["m1b"], S["Ls"], S["Lb"]
    m1 = np.concatenate([1 - ms, m1b])  # for the naive and asymptotic formulas only
    L = np.concatenate([Ls, Lb])
    with mpmath.workdps(REF_DPS):
        pts = _fold_points(S)
    Lc = L_PERIODIC
    digits = (15, 30) if quick else (15, 20, 30)
    bits = (53, 128)
    M = []

    def add(q, name, fn, ref, vec=True):
        M.append((q, name, fn, ref, vec))

    def both(f):
        return lambda: np.concatenate([f(ms, Ls, None), f(None, Lb, m1b)])

    # ---------------- periodic Delta/L(k)
    q = "periodic Delta/L(k)"
    for o in (2, 4, 6, 8, 10):
        add(q, f"series k^{o}", lambda o=o: getattr(series_f64, f"periodic_delta_over_L_series_k{o}")(k), "dl")
    add(q, "generated float64", lambda: periodic_f64.periodic_delta_over_L_of_k(k), "dl")
    add(q, "asymptotics.wrinkle", lambda: wrinkle.delta_over_L(k), "dl")
    add(q, "naive scipy 2(1-E/K)", lambda: 2 * (1 - sc.ellipe(k * k) / sc.ellipk(k * k)), "dl")
    for d in digits:
        def f(d=d):
            with mpmath.workdps(d):
                return [periodic_mp.periodic_delta_over_L_of_k(x) for x in k]
        add(q, f"generated mpmath {d} digits", f, "dl", False)

        def f(d=d):
            with mpmath.workdps(d):
                return [2 * (1 - mpmath.ellipe(_mp(x) ** 2) / mpmath.ellipk(_mp(x) ** 2)) for x in k]
        add(q, f"mpmath 2(1-E/K) {d} digits", f, "dl", False)
    for b in bits:
        def f(b=b):
            import flint

            with _flint_prec(b):
                out = []
                for x in k:
                    mm = flint.acb(flint.arb(float(x)) ** 2)
                    out.append(_arb_mid(2 * (1 - mm.elliptic_e() / mm.elliptic_k())))
                return out
        add(q, f"flint arb 2(1-E/K) {b} bits", f, "dl", False)

    # ---------------- periodic P(Delta/L), L = N pi
    q = "periodic P(Delta/L)"
    for o in (1, 2, 3, 4, 6, 8):
        add(q, f"series delta^{o}" + (" = Eq. (pressure-wrinkle)" if o == 1 else ""),
            lambda o=o: getattr(series_f64, f"periodic_P_commensurate_series_delta{o}")(t), "pd")
    add(q, "generated float64", lambda: periodic_f64.periodic_P_commensurate_of_k(periodic_f64.periodic_k_of_delta(t * Lc, Lc), Lc), "pd")
    add(q, "asymptotics.wrinkle", lambda: wrinkle.load_commensurate(wrinkle.k_from_delta(t * Lc, Lc), Lc), "pd")
    for d in digits[:2] if quick else (15, 30):
        def f(d=d):
            out = []
            with mpmath.workdps(d):
                for x in t:
                    kk = periodic_mp.periodic_k_of_delta(_mp(x) * Lc, Lc)
                    out.append(periodic_mp.periodic_P_commensurate_of_k(kk, Lc))
            return out
        add(q, f"generated mpmath {d} digits", f, "pd", False)

        def f(d=d):
            with mpmath.workdps(d):
                return [_mp_P_of_t(x) for x in t]
        add(q, f"mpmath findroot {d} digits", f, "pd", False)
    for N in ((24, 80) if quick else (24, 40, 80, 160)):
        def f(N=N):
            from verify.bvp import collocation

            return [collocation.solve(Lc, x * Lc, N=N, n=7).P for x in _bvp_t()]
        add(q, f"BVP collocation N={N}", f, "bvp", False)

    # ---------------- fold P(m), Delta(m)
    def _mp_fold(d, which):
        def f():
            out = []
            with mpmath.workdps(d):
                for mm, LL in pts:
                    mm = +mm  # rounded to the working precision, as a d-digit user would hold it
                    Kv = mpmath.ellipk(mm)
                    out.append(2 - 16 * (2 - mm) * Kv**2 / LL**2 if which == "P" else 16 * mpmath.ellipe(mm) * Kv / LL)
            return out
        return f

    def _gen_mp_fold(d, fn):
        def f():
            with mpmath.workdps(d):
                return [fn(x, LL) for x, LL in zip(ms, Ls)] + [fn(None, LL, m1=x) for x, LL in zip(m1b, Lb)]
        return f

    def _flint_fold(b, which):
        def f():
            import flint

            with _flint_prec(b):
                out = []
                for a, b_, LL in zip(np.concatenate([ms, 0 * m1b + 1]), np.concatenate([0 * ms, m1b]), L):
                    mm = flint.acb(flint.arb(float(a))) if b_ == 0 else flint.acb(1 - flint.arb(float(b_)))
                    Kv = mm.elliptic_k()
                    LL = flint.arb(float(LL))
                    v = 2 - 16 * (2 - mm) * Kv**2 / LL**2 if which == "P" else 16 * mm.elliptic_e() * Kv / LL
                    out.append(_arb_mid(v))
                return out
        return f

    add("fold P(m)", "generated float64", both(lambda a, LL, b_: fold_f64.fold_P_of_m(a, LL, m1=b_)), "fp")
    add("fold P(m)", "naive scipy ellipk(1 - m1)", lambda: 2 - 16 * (1 + m1) * sc.ellipk(1 - m1) ** 2 / L**2, "fp")
    add("fold P(m)", "asymptotic m->1: K = log(4/sqrt(m1))",
        lambda: 2 - 16 * (1 + m1) * np.log(4 / np.sqrt(m1)) ** 2 / L**2, "fp")
    add("fold Delta(m)", "generated float64", both(lambda a, LL, b_: fold_f64.fold_delta_of_m(a, LL, m1=b_)), "fd")
    add("fold Delta(m)", "naive scipy ellipe(1 - m1) ellipk(1 - m1)", lambda: 16 * sc.ellipe(1 - m1) * sc.ellipk(1 - m1) / L, "fd")
    add("fold Delta(m)", "scipy 2 elliprg(0, m1, 1) ellipkm1(m1)",
        lambda: 32 * sc.elliprg(0.0, m1, 1.0) * sc.ellipkm1(m1) / L, "fd")
    add("fold Delta(m)", "asymptotic m->1: 16 log(4/sqrt(m1))/L", lambda: 16 * np.log(4 / np.sqrt(m1)) / L, "fd")
    for d in digits[:2] if quick else (15, 30):
        add("fold P(m)", f"generated mpmath {d} digits", _gen_mp_fold(d, fold_mp.fold_P_of_m), "fp", False)
        add("fold Delta(m)", f"generated mpmath {d} digits", _gen_mp_fold(d, fold_mp.fold_delta_of_m), "fd", False)
        add("fold P(m)", f"mpmath defining formula {d} digits", _mp_fold(d, "P"), "fp", False)
        add("fold Delta(m)", f"mpmath defining formula {d} digits", _mp_fold(d, "D"), "fd", False)
    for b in bits:
        add("fold P(m)", f"flint arb {b} bits", _flint_fold(b, "P"), "fp", False)
        add("fold Delta(m)", f"flint arb {b} bits", _flint_fold(b, "D"), "fd", False)

    # small m: the weak-localization series against the exact branch
    msm, Lsm = S["msm"], S["Lsm"]
    for o in (2, 3, 4, 6, 8):
        add("fold P(m), m <= 0.1", f"series m^{o}" + (" = Eq. (expansion-p-loc)" if o == 2 else ""),
            lambda o=o: getattr(series_f64, f"fold_P_series_m{o}")(msm, Lsm), "fps")
        add("fold Delta(m), m <= 0.1", f"series m^{o}" + (" = Eq. (expansion-delta-loc)" if o == 2 else ""),
            lambda o=o: getattr(series_f64, f"fold_delta_series_m{o}")(msm, Lsm), "fds")
    add("fold P(m), m <= 0.1", "generated float64", lambda: fold_f64.fold_P_of_m(msm, Lsm), "fps")
    add("fold Delta(m), m <= 0.1", "generated float64", lambda: fold_f64.fold_delta_of_m(msm, Lsm), "fds")

    # ---------------- fold P(Delta): the inversion, against the infinite-sheet limit and the weak series
    D, LD = S["DL"][:, 0], S["DL"][:, 1]

    def fold_P_of_D():
        mv, mv1 = fold_f64.fold_m_m1_of_delta(D, LD)
        return np.where(mv < 0.5, fold_f64.fold_P_of_m(np.minimum(mv, 0.5), LD),
                        fold_f64.fold_P_of_m(None, LD, m1=np.minimum(mv1, 1.0)))

    add("fold P(Delta)", "generated float64 (m(Delta), then P)", fold_P_of_D, "fpD")
    add("fold P(Delta)", "infinite-sheet limit 2 - Delta^2/16, Eq. (p-infinite)", lambda: limits_f64.infinite_sheet_P_of_delta(D), "fpD")
    for d in (15, 30):
        def f(d=d):
            out = []
            with mpmath.workdps(d):
                for x, LL in zip(D, LD):
                    mv, mv1 = fold_mp.fold_m_m1_of_delta(x, LL)
                    out.append(fold_mp.fold_P_of_m(mv, LL) if mv < 0.5 else fold_mp.fold_P_of_m(None, LL, m1=mv1))
            return out
        add("fold P(Delta)", f"generated mpmath {d} digits", f, "fpD", False)
    DW, LW = S["W"][:, 0], S["W"][:, 1]
    qW = "fold P(Delta), Delta near Delta_F"
    for o in (1, 2, 3):
        add(qW, f"weak series t^{o}", lambda o=o: getattr(series_f64, f"fold_P_of_delta_series_t{o}")(DW, LW), "fpW")

    def fold_P_of_DW():
        mv, _ = fold_f64.fold_m_m1_of_delta(DW, LW)  # m < 0.1 near Delta_F: m itself is the accurate one
        return fold_f64.fold_P_of_m(mv, LW)

    add(qW, "generated float64 (m(Delta), then P)", fold_P_of_DW, "fpW")
    add(qW, "infinite-sheet limit 2 - Delta^2/16", lambda: limits_f64.infinite_sheet_P_of_delta(DW), "fpW")

    # ---------------- K near m = 1
    q = "K near m=1"
    add(q, "scipy ellipk(1 - m1)", lambda: sc.ellipk(1 - m1K), "K1")
    add(q, "scipy ellipkm1(m1)", lambda: sc.ellipkm1(m1K), "K1")
    add(q, "asymptotics.numeric ellipk(m1=)", lambda: numeric.ellipk(m1=m1K), "K1")
    add(q, "asymptotic log(4/sqrt(m1))", lambda: np.log(4 / np.sqrt(m1K)), "K1")
    for d in digits[:2]:
        def f(d=d):
            with mpmath.workdps(d):
                return [mpmath.ellipk(1 - _mp(x)) for x in m1K]
        add(q, f"mpmath {d} digits", f, "K1", False)
    for b in bits:
        def f(b=b):
            import flint

            with _flint_prec(b):
                return [_arb_mid(flint.acb(1 - flint.arb(float(x))).elliptic_k()) for x in m1K]
        add(q, f"flint arb {b} bits", f, "K1", False)

    # ---------------- the Landau energy
    ml, taul = S["ml"], S["taul"]
    q = "Landau Delta G(m, tau)"
    add(q, "generated float64 (series below m = 1/64, K, w, q by AGM above)", lambda: limits_f64.landau_energy_of_m(ml, taul), "lg")
    for o in (2, 3, 4, 6):
        add(q, f"Landau series m^{o}" + (" = Eq. (Landau)" if o == 4 else ""),
            lambda o=o: getattr(limits_f64, f"landau_energy_series_m{o}")(ml, taul), "lg")
    for d in (15, 20):
        def f(d=d):
            with mpmath.workdps(d):
                return [_mp_landau(x, y) for x, y in zip(ml, taul)]
        add(q, f"mpmath quadrature {d} digits", f, "lg", False)

    # ---------------- profiles (error relative to the amplitude)
    sP, kP = S["hp_s"], S["hp_k"]
    q = "periodic profile h(s), L = 7 pi"
    add(q, "generated float64", lambda: periodic_f64.periodic_profile_of_k(sP, kP, Lc, 7), "hp")

    def naive_hp():
        Kv = sc.ellipk(kP * kP)
        qq = 14 * Kv / Lc
        return -(2 * kP / qq) * sc.ellipj(qq * sP, kP * kP)[1]

    add(q, "naive scipy ellipj", naive_hp, "hp")
    for d in (15, 30):
        def f(d=d):
            with mpmath.workdps(d):
                return [periodic_mp.periodic_profile_of_k(x, y, Lc, 7) for x, y in zip(sP, kP)]
        add(q, f"generated mpmath {d} digits", f, "hp", False)
    sF, vF, isM, LF = S["hf_s"], S["hf_v"], S["hf_isM"], S["hf_L"]
    q = "fold profile h(s), L/lambda = 20"

    def gen_hf():
        out = np.empty(sF.size)
        out[isM] = fold_f64.fold_profile_of_m(sF[isM], vF[isM], LF)
        out[~isM] = fold_f64.fold_profile_of_m(sF[~isM], None, LF, m1=vF[~isM])
        return out

    add(q, "generated float64", gen_hf, "hf")

    def naive_hf():
        mm = np.where(isM, vF, 1 - vF)
        Kv = sc.ellipk(mm)
        return 8 * Kv / LF * np.cos(sF) * sc.ellipj(2 * sF * Kv / LF, mm)[2]

    add(q, "naive scipy ellipj", naive_hf, "hf")
    for d in (15, 30):
        def f(d=d):
            with mpmath.workdps(d):
                return [fold_mp.fold_profile_of_m(x, v, LF) if w else fold_mp.fold_profile_of_m(x, None, LF, m1=v)
                        for x, v, w in zip(sF, vF, isM)]
        add(q, f"generated mpmath {d} digits", f, "hf", False)
    return M


def _flint_available():
    try:
        import flint

        return hasattr(flint.acb, "elliptic_k")
    except ImportError:  # pragma: no cover
        return False


# --------------------------------------------------------------------------- generated code against bare SciPy
def _ratio_to_scipy(n_big, repeats):
    """Time of each generated float64 function over the bare SciPy calls of its expression, interleaved.

    Returns rows ``(quantity, calls, gen_s_per_eval, bare_s_per_eval)``; each
    time is the minimum over ``repeats`` rounds, and within a round the two
    are timed back to back, so that a shared machine's load affects both.
    """
    from asymptotics._generated import fold_f64, limits_f64, periodic_f64

    rng = np.random.default_rng(0)
    k = rng.uniform(1e-3, 0.99, n_big)
    m1 = 10.0 ** rng.uniform(-15, -0.3, n_big)
    mm = 1.0 - m1
    L = np.full(n_big, 100.0)
    s = rng.uniform(-50.0, 50.0, n_big)
    tau = rng.uniform(1.0, 30.0, n_big)
    Lc = L_PERIODIC
    kk, km1 = k * k, (1 - k) * (1 + k)
    t = rng.uniform(1e-6, 1 / 9, n_big)
    Dv = 4 * math.pi**2 / 100.0 * (1 + rng.uniform(1e-6, 30.0, n_big))
    yv = -np.log(m1)
    Dn = 4 * math.pi**2 / 100.0 * (1 + rng.uniform(1e-6, 2.0, n_big))  # t = 4 (Delta/Delta_F - 1) <= 8
    pairs = [
        ("periodic Delta/L(k)", "ellipk + elliprd (the R_D form)", lambda: periodic_f64.periodic_delta_over_L_of_k(k),
         lambda: (sc.ellipk(kk), sc.elliprd(0.0, km1, 1.0))),
        ("periodic Delta/L(k)", "ellipk + ellipe (naive, cancels)", lambda: periodic_f64.periodic_delta_over_L_of_k(k),
         lambda: (sc.ellipk(kk), sc.ellipe(kk))),
        ("periodic P(k)", "ellipkm1", lambda: periodic_f64.periodic_P_of_k(k, L, 30), lambda: sc.ellipkm1(km1)),
        ("periodic P_comm(k)", "ellipkm1", lambda: periodic_f64.periodic_P_commensurate_of_k(k, Lc), lambda: sc.ellipkm1(km1)),
        ("periodic 2 - P_comm(k)", "ellipkm1 (naive 2 - P cancels)",
         lambda: periodic_f64.periodic_two_minus_P_commensurate_of_k(k, Lc), lambda: sc.ellipkm1(km1)),
        ("periodic amplitude(k)", "ellipkm1", lambda: periodic_f64.periodic_amplitude_of_k(k, L, 30), lambda: sc.ellipkm1(km1)),
        ("periodic profile(s, k)", "ellipkm1 + ellipj", lambda: periodic_f64.periodic_profile_of_k(s, k, L, 30),
         lambda: (sc.ellipkm1(km1), sc.ellipj(s, kk))),
        ("fold P(m)", "ellipkm1", lambda: fold_f64.fold_P_of_m(None, L, m1=m1), lambda: sc.ellipkm1(m1)),
        ("fold Delta(m)", "ellipkm1 + ellipe", lambda: fold_f64.fold_delta_of_m(None, L, m1=m1),
         lambda: (sc.ellipkm1(m1), sc.ellipe(mm))),
        ("fold Delta(m)", "ellipkm1 + elliprg (E through m1)", lambda: fold_f64.fold_delta_of_m(None, L, m1=m1),
         lambda: (sc.ellipkm1(m1), sc.elliprg(0.0, m1, 1.0))),
        ("fold xi(m)", "ellipkm1", lambda: fold_f64.fold_xi_of_m(None, L, m1=m1), lambda: sc.ellipkm1(m1)),
        ("fold profile(s, m)", "ellipkm1 + ellipj", lambda: fold_f64.fold_profile_of_m(s, None, L, m1=m1),
         lambda: (sc.ellipkm1(m1), sc.ellipj(s, mm))),
        ("Landau Delta G(m, tau)", "ellipkm1 + elliprd", lambda: limits_f64.landau_energy_of_m(None, tau, m1=m1),
         lambda: (sc.ellipkm1(m1), sc.elliprd(0.0, m1, 1.0))),
        ("periodic k(Delta) [inversion]", "ellipkm1 + elliprd (one forward evaluation)",
         lambda: periodic_f64.periodic_k_of_delta(t * Lc, Lc), lambda: (sc.ellipkm1(km1), sc.elliprd(0.0, km1, 1.0))),
        ("fold m(Delta) [inversion]", "ellipkm1 + ellipe (one forward evaluation)",
         lambda: fold_f64.fold_m_m1_of_delta(Dv, L), lambda: (sc.ellipkm1(m1), sc.ellipe(mm))),
        ("fold m(Delta) [inversion]", "exp + expm1 + ellipkm1 + ellipe (one Newton step in y = -log m1)",
         lambda: fold_f64.fold_m_m1_of_delta(Dv, L), lambda: (sc.ellipkm1(np.exp(-yv)), sc.ellipe(-np.expm1(-yv)))),
        ("fold m(Delta) [inversion], t <= 8", "ellipkm1 + ellipe (one forward evaluation)",
         lambda: fold_f64.fold_m_m1_of_delta(Dn, L), lambda: (sc.ellipkm1(m1), sc.ellipe(mm))),
        ("fold m(Delta) [inversion], t <= 8", "exp + expm1 + ellipkm1 + ellipe (one Newton step in y = -log m1)",
         lambda: fold_f64.fold_m_m1_of_delta(Dn, L), lambda: (sc.ellipkm1(np.exp(-yv)), sc.ellipe(-np.expm1(-yv)))),
    ]
    rows = []
    for qn, calls, gen, bare in pairs:
        gen(), bare()  # warm up (imports, caches)
        tg, tb = [], []
        for _ in range(repeats):
            t0 = time.perf_counter()
            gen()
            t1 = time.perf_counter()
            bare()
            t2 = time.perf_counter()
            tg.append(t1 - t0)
            tb.append(t2 - t1)
        rows.append((qn, calls, min(tg) / n_big, min(tb) / n_big))
    return rows


def _hard_edges():
    """The generated float64 code's relative error at each hard edge (50-digit references)."""
    from asymptotics._generated import fold_f64, periodic_f64

    rows = []
    with mpmath.workdps(REF_DPS):
        for kv in (1e-8, 0.999):
            with mpmath.extradps(25):
                ref = 2 * (1 - mpmath.ellipe(_mp(kv) ** 2) / mpmath.ellipk(_mp(kv) ** 2))
            rows.append(("periodic Delta/L(k)", f"k = {kv:g}", _max_rel(periodic_f64.periodic_delta_over_L_of_k(kv), [ref])))
        for tv in (1e-16, 1 / 9):
            for Lr in (2.0, 1e4):
                Lv = TWO_PI * Lr
                Dv = tv * Lv
                with mpmath.extradps(20):
                    ref = mpmath.sqrt(_mp_m_of_t(_mp(Dv) / _mp(Lv)))
                rows.append(("periodic k(Delta)", f"Delta/L = {tv:.3g}, L/lambda = {Lr:g}",
                             _max_rel(periodic_f64.periodic_k_of_delta(Dv, Lv), [ref])))
        for tv in (1e-16, 1 / 9):
            with mpmath.extradps(20):
                ref = _mp_P_of_t(_mp(tv * L_PERIODIC) / _mp(L_PERIODIC))
            got = periodic_f64.periodic_P_commensurate_of_k(periodic_f64.periodic_k_of_delta(tv * L_PERIODIC, L_PERIODIC), L_PERIODIC)
            rows.append(("periodic P(Delta/L)", f"Delta/L = {tv:.3g}", _max_rel(got, [ref])))
        for which, v in (("m", 1e-12), ("m1", 1e-15)):
            for Lr in (2.0, 1e4):
                Lv = TWO_PI * Lr
                with mpmath.extradps(20):
                    mm = _mp(v) if which == "m" else 1 - _mp(v)
                    Kv, Ev = mpmath.ellipk(mm), mpmath.ellipe(mm)
                    refP, refD = 2 - 16 * (2 - mm) * Kv**2 / _mp(Lv) ** 2, 16 * Ev * Kv / _mp(Lv)
                    refxi = _mp(Lv) / (2 * mpmath.sqrt(mm) * Kv)
                kw = {"m": v} if which == "m" else {"m": None, "m1": v}
                lab = f"{which} = {v:g}, L/lambda = {Lr:g}"
                rows.append(("fold P(m)", lab, _max_rel(fold_f64.fold_P_of_m(L=Lv, **kw), [refP])))
                rows.append(("fold Delta(m)", lab, _max_rel(fold_f64.fold_delta_of_m(L=Lv, **kw), [refD])))
                rows.append(("fold xi(m)", lab, _max_rel(fold_f64.fold_xi_of_m(L=Lv, **kw), [refxi])))
                Df = float(refD)
                if 4 * math.pi**2 / Lv < Df < Lv and not (which == "m" and v < 1e-6):
                    with mpmath.extradps(20):
                        y = _mp_y_of_tau(_mp(Df) * _mp(Lv) / 16)
                        ref = mpmath.exp(-y) if which == "m1" else -mpmath.expm1(-y)
                    mv, mv1 = fold_f64.fold_m_m1_of_delta(Df, Lv)
                    rows.append(("fold m(Delta)", lab + f" ({which} compared)", _max_rel(mv1 if which == "m1" else mv, [ref])))
    return rows


def run(quick=False, progress=True):
    """Run the benchmark; returns ``(results, ratios, edges)``."""
    from tqdm import tqdm

    n = 24 if quick else 120
    repeats_vec = 5 if quick else 9
    S = _derived(_samples(n))
    R = _references(S, quick)
    methods = _methods(S, quick)
    # vectorized methods are timed on the sample repeated to about 2e4 points (so that the time per
    # evaluation is not the Python call overhead); their error is taken on the sample itself
    tile = max(1, (2000 if quick else 20000) // S["k"].size)
    timed = _methods(_tiled(S, tile), quick)
    if not _flint_available():  # pragma: no cover
        methods = [x for x in methods if not x[1].startswith("flint")]
        timed = [x for x in timed if not x[1].startswith("flint")]
    params = _point_params(S)
    results = []
    for (q, name, fn, ref, vec), (_, _, fn_t, _, _) in tqdm(list(zip(methods, timed)), desc="bench",
                                                           disable=not progress, file=sys.stderr):
        npts = len(R[ref])
        try:
            with np.errstate(all="ignore"):
                if vec:
                    out = fn()
                    t, _ = _time(fn_t, repeats_vec)
                    t /= tile
                else:
                    t, out = _time(fn, 1 if quick else 2)  # the first call of a scalar loop warms its caches
        except (ValueError, ArithmeticError, RuntimeError) as exc:  # outside its domain: reported, not fatal
            print(f"bench: {q} / {name} failed: {exc}", file=sys.stderr)
            t, err = float("nan"), float("nan")
            split = _split_errors(np.full(npts, np.nan), params[ref], q, name)
        else:
            errs = _rel_errors(out, R[ref])
            err = float(np.max(errs)) if errs.size else float("nan")
            split = _split_errors(errs, params[ref], q, name)
        results.append({"quantity": q, "method": name, "seconds_per_eval": t / npts,
                        "max_rel_error": err, "n_points": npts} | split)
    ratios = _ratio_to_scipy(20000 if quick else 100000, 5 if quick else 15)
    edges = _hard_edges()
    return results, ratios, edges


def _markdown(results, ratios, edges):
    lines = ["# Speed against error", "",
             f"Max relative error against a {REF_DPS}-digit mpmath reference over a fixed sample including the hard edges",
             "(profiles: error relative to the amplitude); time per evaluation is the minimum over repeats (vectorized",
             "methods on the sample repeated to about 2e4 points, scalar loops for mpmath, Arb and the boundary-value",
             "solver).", "",
             "The last three columns split the error: over the method's own domain without the hard edges (the",
             "series only where they are meant to be used), and at the hard edges inside that domain.", "",
             "| quantity | method | s/eval | max rel. error | points | own domain | error on own domain | "
             "error at hard edges |", "|---|---|---:|---:|---:|---|---:|---:|"]

    def fmt(e, none="not finite"):
        return none if e is None else format(e, ".3g")

    for r in results:
        lines.append(f"| {r['quantity']} | {r['method']} | {r['seconds_per_eval']:.3g} | "
                     f"{fmt(r['max_rel_error'])} | {r['n_points']} | {r.get('domain', '')} | "
                     f"{fmt(r.get('max_rel_error_own_domain'), '-')} ({r.get('n_points_own_domain', 0)} points) | "
                     f"{fmt(r.get('max_rel_error_hard_edges'), '-')} ({r.get('n_hard_edges', 0)} points) |")
    lines += ["", "## Generated float64 code against the bare SciPy calls of its expression (same run, interleaved)", "",
              "| quantity | bare SciPy calls | generated s/eval | SciPy s/eval | ratio |", "|---|---|---:|---:|---:|"]
    for q, calls, tg, ts in ratios:
        lines.append(f"| {q} | {calls} | {tg:.3g} | {ts:.3g} | {tg / ts:.2f} |")
    lines += ["", "## Generated float64 code at the hard edges", "", "| quantity | point | rel. error |", "|---|---|---:|"]
    for q, lab, e in edges:
        lines.append(f"| {q} | {lab} | {e:.3g} |")
    return "\n".join(lines) + "\n"


# The Pareto plot's panels: the quantities grouped by family (a quantity not listed gets a panel of its own).
FAMILIES = (
    ("periodic branch (forward)", ("periodic Delta/L(k)", "periodic profile h(s), L = 7 pi")),
    ("fold branch (forward)", ("fold P(m)", "fold Delta(m)", "fold profile h(s), L/lambda = 20")),
    ("fold branch, weak localization (m <= 0.1)", ("fold P(m), m <= 0.1", "fold Delta(m), m <= 0.1")),
    ("inversions (given Delta)", ("periodic P(Delta/L)", "fold P(Delta)", "fold P(Delta), Delta near Delta_F")),
    ("Landau expansion", ("Landau Delta G(m, tau)",)),
    ("special function", ("K near m=1",)),
)
#: the tolerance line of the Pareto plot when none is requested (the dispatcher's examples ask for 1e-12)
PLOT_TOLERANCE = 1e-12
EPS64 = float(np.finfo(float).eps)

# method kinds, by the start of the method's name: colour of the marker and the legend's text
_KINDS = (
    ("series", ("series", "weak series", "Landau series"), "C0", "truncated series"),
    ("gen64", ("generated float64",), "C3", "generated float64"),
    ("hand64", ("asymptotics.wrinkle", "asymptotics.numeric", "scipy ellipkm1", "scipy 2 elliprg"), "C1",
     "hand-written float64 / accurate SciPy"),
    ("naive", ("naive scipy", "scipy ellipk(1 - m1)"), "C7", "naive SciPy"),
    ("asym", ("asymptotic ", "infinite-sheet limit"), "C5", "asymptotic formula / limit"),
    ("genmp", ("generated mpmath",), "C2", "generated mpmath"),
    ("mp", ("mpmath",), "C4", "mpmath, defining formula"),
    ("arb", ("flint arb",), "C6", "python-flint Arb"),
    ("bvp", ("BVP collocation",), "C8", "boundary-value solver"),
)
_MARKERS = ("o", "s", "^", "D", "v")
_LINES = ("-", "--", ":", "-.", (0, (5, 1, 1, 1, 1, 1)))


def _kind(method):
    for key, starts, col, text in _KINDS:
        if method.startswith(starts):
            return key, col, text
    return "other", "k", "other"


def _tag(method):
    """The short parameter drawn beside a point: a series' order, digits, bits, nodes."""
    import re

    for pat in (r"\^(\d+)", r"(\d+) digits", r"(\d+) bits", r"N=(\d+)"):
        m = re.search(pat, method)
        if m:
            return m.group(1)
    return ""


def _front(points):
    """The Pareto front of (time, error) points: each point no other is both faster and more accurate than."""
    pts = sorted(points)
    front, best = [], float("inf")
    for t, e in pts:
        if e < best:
            front.append((t, e))
            best = e
    return front


def plot_data(results, floor=1e-40):
    """What the Pareto plot draws: ``{family: [{quantity, method, t, own, edges, kind, tag, front}, ...]}``.

    ``own`` is the error on the method's own domain without the hard edges, ``edges`` the error at the
    hard edges inside it (None where there are none); errors below ``floor`` (exact results) are drawn at
    ``floor``.  ``front`` says whether the point is on its quantity's Pareto front (by ``own``).
    """
    listed = {q for _, qs in FAMILIES for q in qs}
    fams = [(f, qs) for f, qs in FAMILIES] + [(q, (q,)) for q in dict.fromkeys(r["quantity"] for r in results)
                                              if q not in listed]
    out = {}
    for fam, qs in fams:
        rows = []
        for q in qs:
            pts = []
            for r in results:
                if r["quantity"] != q:
                    continue
                t = r["seconds_per_eval"]
                own = r.get("max_rel_error_own_domain", r["max_rel_error"])
                if t is None or own is None or not (math.isfinite(t) and math.isfinite(own)):
                    continue
                edges = r.get("max_rel_error_hard_edges")
                pts.append({"quantity": q, "method": r["method"], "t": t, "own": max(own, floor),
                            "edges": None if edges is None or not math.isfinite(edges) else max(edges, floor),
                            "kind": _kind(r["method"]), "tag": _tag(r["method"]), "domain": r.get("domain", "")})
            fr = set(_front([(p["t"], p["own"]) for p in pts]))
            for p in pts:
                p["front"] = (p["t"], p["own"]) in fr
            rows += pts
        if rows:
            out[fam] = rows
    return out


def _plot(results, path, tolerance=PLOT_TOLERANCE):
    """The Pareto plot: one panel per family, time per evaluation against the error on each method's own domain.

    Colour = the kind of method, marker = the quantity (with its Pareto front as a step line), the small
    number beside a point = its order, digits, bits or nodes; a cross above or below a point = the same
    method's error at the hard edges of its domain, where that differs by more than a factor 10.  The
    float64 epsilon and the requested tolerance are horizontal lines.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.ticker import NullFormatter

    from verify.scenes.render import label_text

    data = plot_data(results)
    fams = list(data)
    ncol = 3 if len(fams) > 4 else 2
    nrow = -(-len(fams) // ncol)
    with plt.rc_context({"font.size": 13, "axes.titlesize": 14, "axes.labelsize": 13, "legend.fontsize": 11}):
        fig, axes = plt.subplots(nrow, ncol, figsize=(7.2 * ncol, 6.6 * nrow), squeeze=False, layout="constrained")
        for ax in axes.ravel()[len(fams):]:
            ax.set_visible(False)
        kinds_used = {}
        for ax, fam in zip(axes.ravel(), fams):
            rows = data[fam]
            qs = list(dict.fromkeys(p["quantity"] for p in rows))
            qh = []
            for iq, q in enumerate(qs):
                mk, ls = _MARKERS[iq % len(_MARKERS)], _LINES[iq % len(_LINES)]
                pts = [p for p in rows if p["quantity"] == q]
                fr = sorted((p["t"], p["own"]) for p in pts if p["front"])
                if len(fr) > 1:
                    xs = [fr[0][0]] + [x for x, _ in fr[1:] for _ in (0, 1)]
                    ys = [y for _, y in fr[:-1] for _ in (0, 1)] + [fr[-1][1]]
                    ax.plot(xs, ys, color="0.25", ls=ls, lw=1.3, zorder=2)
                for p in pts:
                    key, col, text = p["kind"]
                    kinds_used[key] = (col, text)
                    ax.plot(p["t"], p["own"], marker=mk, ls="none", ms=9, color=col, mec="k", mew=0.6, zorder=4)
                    if p["edges"] is not None and (p["edges"] > 10 * p["own"] or p["edges"] < p["own"] / 10):
                        ax.plot([p["t"], p["t"]], [p["own"], p["edges"]], color=col, lw=0.8, ls=":", zorder=3)
                        ax.plot(p["t"], p["edges"], marker="x", ls="none", ms=8, mew=1.8, color=col, zorder=4)
                    if p["tag"]:
                        ax.annotate(p["tag"], (p["t"], p["own"]), xytext=(6, -3), textcoords="offset points",
                                    fontsize=10, color="0.15")
                qh.append(Line2D([], [], color="0.25", ls=ls, marker=mk, mfc="w", mec="k", ms=8,
                                 label=label_text(q) + " (front)"))
            ax.axhline(EPS64, color="k", lw=1.0, ls="--", zorder=1)
            ax.axhline(tolerance, color="C3", lw=1.2, ls="-.", zorder=1)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_title(label_text(fam), loc="left")
            ax.set_xlabel("seconds per evaluation")
            ax.set_ylabel("max relative error, own domain")
            ax.grid(True, lw=0.5, alpha=0.35)
            lo, hi = ax.get_ylim()
            ax.set_ylim(min(lo, EPS64 / 10, tolerance / 10), max(hi, 10.0))
            # at least two decades of time, so that the log axis has labelled decades and no crowded
            # minor-tick labels (a family whose methods all take a few ns would otherwise get them)
            xlo, xhi = ax.get_xlim()
            if xhi / xlo < 100:
                mid = math.sqrt(xlo * xhi)
                ax.set_xlim(mid / 10, mid * 10)
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.legend(handles=qh + [Line2D([], [], color="k", ls="--", label=f"float64 epsilon {EPS64:.1e}"),
                                    Line2D([], [], color="C3", ls="-.", label=f"requested tolerance {tolerance:g}")],
                      loc="upper left", bbox_to_anchor=(0.0, -0.13), frameon=False, fontsize=11)
        kh = [Line2D([], [], ls="none", marker="o", ms=9, color=c, mec="k", label=t) for c, t in kinds_used.values()]
        kh.append(Line2D([], [], ls="none", marker="x", ms=8, mew=1.8, color="0.3",
                         label="the same method at the hard edges (where 10x off)"))
        fig.legend(handles=kh, loc="outside upper center", ncol=min(5, len(kh)), frameon=False, fontsize=12)
        fig.savefig(path, dpi=90)
        plt.close(fig)


def _caption(results, tolerance=PLOT_TOLERANCE):
    """pareto.caption.md: what the plot draws, and the own-domain and hard-edge errors of every method."""
    lines = ["# Speed against error (pareto.png)", "",
             "Each panel is one family of quantities. A point is one method: its time per evaluation against its "
             "maximum relative error on its own domain (against a 50-digit mpmath reference), without the hard "
             "edges; a cross on a dotted stem is the same method's error at the hard edges of that domain, drawn "
             "where it differs by more than a factor 10. Colour: the kind of method; marker: the quantity, whose "
             "Pareto front (no method both faster and more accurate) is the step line; the number beside a point: "
             "its order, digits, bits or collocation nodes. Dashed: float64 epsilon "
             f"({EPS64:.2e}); dash-dot: the requested tolerance ({tolerance:g}). Errors below 1e-40 (exact) are "
             "drawn at 1e-40.", "",
             "| family | quantity | method | own domain | s/eval | error, own domain | error, hard edges | on front |",
             "|---|---|---|---|---:|---:|---:|---|"]
    for fam, rows in plot_data(results).items():
        for p in rows:
            e = "-" if p["edges"] is None else f"{p['edges']:.2e}"
            lines.append(f"| {fam} | {p['quantity']} | {p['method']} | {p['domain']} | {p['t']:.2e} | "
                         f"{p['own']:.2e} | {e} | {'yes' if p['front'] else ''} |")
    return "\n".join(lines) + "\n"


def _strict(results):
    """Strict JSON: a non-finite error (overflow, a failed method) is written as null."""
    return [{k: (r[k] if not isinstance(r[k], float) or math.isfinite(r[k]) else None) for k in KEYS} for r in results]


def main(args) -> int:
    """Entry point of ``python -m verify bench``; ``args`` from :func:`add_parser`'s parser."""
    results, ratios, edges = run(quick=getattr(args, "quick", False), progress=True)
    out = Path(getattr(args, "out", "report/bench"))
    out.mkdir(parents=True, exist_ok=True)
    results = _strict(results)
    md = _markdown(results, ratios, edges)
    (out / "bench.md").write_text(md)
    (out / "bench.json").write_text(json.dumps(results, indent=1))
    tolerance = getattr(args, "tolerance", None) or PLOT_TOLERANCE
    _plot(results, out / "pareto.png", tolerance)
    (out / "pareto.caption.md").write_text(_caption(results, tolerance))
    if getattr(args, "json", False):
        json.dump(results, sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        print(md)
    return 0


if __name__ == "__main__":  # pragma: no cover
    import argparse

    p = argparse.ArgumentParser(prog="python -m verify.bench")
    add_parser(p.add_subparsers(dest="command", required=True))
    sys.exit(main(p.parse_args(["bench"] + sys.argv[1:])))
