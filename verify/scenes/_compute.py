"""Numerical helpers of the scenes: each returns values together with the model that made them and an error estimate.

Models, from the cheapest up:

* the exact periodic branch of Sec. III: :func:`verify.dispatch.dispatch`
  where it covers the quantity (P(Delta/L), Delta/L(k), fold P(m)), else
  the generated float64 code of :mod:`asymptotics._generated`, whose bound
  is 8 eps (the ``generated`` rows of ``tests/tolerances.py``);
* the multiple-scale fold branch at leading order (Sec. IV), generated
  float64; its *model* error is O(lambda^2/L^2) and is measured at the onset
  against the even null mode of the full linearised problem
  (:func:`onset_error`);
* the full hinged problem: Chebyshev collocation and pseudo-arclength
  continuation (:mod:`verify.bvp`), its error measured by re-solving on a
  grid with 5/4 as many nodes (:func:`grid_error`); singular points of the
  exact periodic branch from the collocation Jacobian on the exact state
  (:func:`verify.bvp.figures.periodic_singular_points`), checked against
  the shooting of the linearised problem
  (:func:`verify.references.stability.null_mode`).

Lengths are in units of lambda/(2 pi) (lambda = 2 pi).
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

# asymptotics.numeric (SciPy) and the generated modules (SymPy through asymptotics.rewrites) take ~1.3 s to
# import: each helper imports what it uses, so that importing the scenes (the registry, --help, validation)
# stays cheap.

LAMBDA = 2 * math.pi
EPS = float(np.finfo(float).eps)
# The generated float64 code meets 5-8 eps against 40-digit references (tests/tolerances.py, "generated" rows).
F64 = 8 * EPS


def N_of(L_over_lambda) -> int:
    """N with L = N pi (L/lambda = N/2): the scenes' commensurate length (the mode is :func:`primary_mode`)."""
    return int(round(2 * L_over_lambda))


# --------------------------------------------------------------------------- periodic branch (Sec. III)
def periodic_load(L, Delta, tol):
    """P on the exact periodic branch (n = primary_mode(L) = N) at the confinements ``Delta``: (P, method, error).

    Through :func:`verify.dispatch.dispatch` ("periodic P(Delta/L)", which
    picks a series, the generated code or mpmath) where Delta/L <= 1/9, its
    domain; beyond it, the generated code directly.
    """
    from asymptotics import numeric as NUM
    from asymptotics._generated import periodic_f64
    from verify.dispatch import dispatch

    delta = np.asarray(Delta, dtype=float) / L
    if delta.max() <= 1 / 9:
        c = dispatch("periodic P(Delta/L)", {"delta": delta, "L": L}, tol)
        return np.array([float(v) for v in c.values]), f"exact periodic branch, Eq. (p-period-final), via dispatch: {c.method}", c.error_estimate
    k = periodic_f64.periodic_k_of_delta(np.asarray(Delta, dtype=float), L)
    P = periodic_f64.periodic_P_commensurate_of_k(k, L)
    kappa = float(np.max((4 / np.pi**2 * NUM.ellipk(k * k) ** 2 + 1.0) / np.abs(P)))
    return P, "exact periodic branch, Eq. (p-period-final), generated float64", F64 * kappa


def periodic_amplitude(L, Delta):
    """A = 2k/q of the exact periodic branch at the confinements ``Delta`` (n = primary_mode(L)): (A, method, error)."""
    from asymptotics._generated import periodic_f64
    from asymptotics.wrinkle import primary_mode

    N = primary_mode(L)
    k = periodic_f64.periodic_k_of_delta(np.asarray(Delta, dtype=float), L)
    A = periodic_f64.periodic_amplitude_of_k(k, L, N)
    # k(Delta) then L k/(n K): two generated evaluations, each within 8 eps
    return A, "exact periodic branch, A = 2k/q, generated float64", 2 * F64


def periodic_profile(L, Delta, npts=801):
    """The exact periodic profile at ``Delta`` (n = primary_mode(L)): s, x(s), h(s) (derived sign) and phi(s).

    h is the generated ``periodic_profile_of_k``, h = -(2k/q) cn(q s + eps K);
    x(s) = s + L/2 - int_{-L/2}^s (1 - cos phi) in closed form,
    int (1 - cos phi) ds = (2/q)[u - calE(u)], calE(u) = E(am u | m) (DLMF 22.16.14).
    """
    from asymptotics import numeric as NUM
    from asymptotics._generated import periodic_f64
    from asymptotics.wrinkle import primary_mode

    N = primary_mode(L)
    k = float(periodic_f64.periodic_k_of_delta(Delta, L))
    s = np.linspace(-L / 2, L / 2, npts)
    h = periodic_f64.periodic_profile_of_k(s, k, L, N)
    m, m1 = k * k, (1 - k) * (1 + k)
    K = float(NUM.ellipk(m, m1=m1))
    q = 2 * N * K / L
    shift = K if N % 2 == 0 else 0.0
    u = q * s + shift
    sn, cn, _ = NUM.ellipj(u, m1=m1)
    am = np.unwrap(np.arctan2(sn, cn))
    calE = NUM.ellipeinc(am, m1=m1)
    excess = (2 / q) * ((u - calE) - (u[0] - calE[0]))
    x = s - excess
    x = x - 0.5 * (x[0] + x[-1])  # centred, as the collocation shapes
    phi = 2 * np.arcsin(k * sn)
    return {"s": s, "x": x, "h": h, "phi": phi, "k": k, "q": q,
            "P": float(periodic_f64.periodic_P_commensurate_of_k(k, L)), "error": 4 * EPS * (1 + float(np.max(np.abs(u))))}


# --------------------------------------------------------------------------- fold branch, multiple scales (Sec. IV)
def onset(L):
    """(Delta_F, P_F, A_F): the leading-order fold branch at m = 0 (generated code of Eqs. Deltafold,
    pressure-fold, localized-profile), the paper's Eqs. (Deltacc), (Pcc)."""
    from asymptotics._generated import fold_f64

    return (float(fold_f64.fold_delta_of_m(0.0, L)), float(fold_f64.fold_P_of_m(0.0, L)),
            float(fold_f64.fold_profile_of_m(0.0, 0.0, L)))


def fold_branch(L, Delta, tol):
    """The leading-order fold branch at confinements ``Delta`` >= Delta_F: m, m1, P (dispatch), A0, A1.

    Returns a dict with the arrays and ``method_P``, ``numerical_error``
    (the float64 evaluation; the *model* error is :func:`onset_error`).
    """
    from asymptotics._generated import fold_f64
    from verify.dispatch import dispatch

    D = np.asarray(Delta, dtype=float)
    m, m1 = fold_f64.fold_m_m1_of_delta(D, L)
    c = dispatch("fold P(m)", {"m1": m1, "L": L}, tol)
    P = np.array([float(v) for v in c.values])
    A0 = np.abs(fold_f64.fold_profile_of_m(0.0, None, L, m1=m1))
    # A_1 = |h(pi)|: the paper's reading (the shift of the extremum from pi is of higher order)
    A1 = np.abs(fold_f64.fold_profile_of_m(math.pi, None, L, m1=m1))
    return {"m": m, "m1": m1, "P": P, "A0": A0, "A1": A1, "method_P": c.method,
            "numerical_error": max(c.error_estimate, F64 * 4)}


def fold_profile(L, Delta, npts=801):
    """h(s) of Eq. (localized-profile) at ``Delta`` >= Delta_F (generated float64)."""
    from asymptotics._generated import fold_f64

    m, m1 = fold_f64.fold_m_m1_of_delta(float(Delta), L)
    s = np.linspace(-L / 2, L / 2, npts)
    return {"s": s, "h": fold_f64.fold_profile_of_m(s, None, L, m1=float(m1)), "m": float(m), "m1": float(m1)}


# --------------------------------------------------------------------------- singular points of the exact wrinkle
@lru_cache(maxsize=64)
def singular_points(N: int) -> dict:
    """The first odd and even singular points of the periodic branch for L = N pi (N odd), at fixed Delta.

    From :func:`verify.bvp.figures.periodic_singular_points` (the bordered
    test function of the collocation Jacobian on the exact periodic state,
    1e-15 in Delta, the state's residual ~1e-10).  Returns
    ``{"odd": (Delta, P), "even": (Delta, P)}``: odd = the symmetry-breaking
    (lopsided) point, even = the symmetric-fold point.
    """
    from verify.bvp.figures import periodic_singular_points

    pts = periodic_singular_points(N * math.pi)
    odd = next(p for p in pts if p["breaks_symmetry"])
    even = next(p for p in pts if not p["breaks_symmetry"])
    return {"odd": (odd["Delta"], odd["P"]), "even": (even["Delta"], even["P"])}


# The collocation's singular points (32 nodes per wavelength) differ from the shooting of the linearised
# problem (rtol 1e-12) by 2.9e-9 relative at L/lambda = 3.5 (measured by the fig05 scene's check).
SINGULAR_ERROR = 5e-9
SINGULAR_MODEL = ("full problem: singular point of the periodic branch (verify.bvp.figures.periodic_singular_points, "
                  "bordered test function on the exact state)")
SINGULAR_KIND = "agreement with the shooting of the linearised problem (2.9e-9 at L/lambda = 3.5)"


@lru_cache(maxsize=64)
def shooting_points(N: int) -> dict:
    """The same points by shooting the linearised problem about the exact wrinkle (a second, independent route).

    :func:`verify.references.stability.null_mode` (DOP853 at rtol 1e-12) at fixed load; the root in k
    is converted to Delta = L Delta/L(k).  Slow (seconds): used as a check.
    """
    from asymptotics.wrinkle import delta_over_L
    from verify.references.stability import null_mode

    L = N * math.pi
    out = {}
    for parity in ("odd", "even"):
        nm = null_mode(N, parity)
        out[parity] = (float(delta_over_L(nm["k"])) * L, nm["P"])
    return out


def onset_error(L_over_lambda, even=None) -> dict:
    """The leading-order fold branch's error at its onset, against the full linearised problem.

    Delta_F = 4 pi^2/L and P_F = 2 - 8 pi^2/L^2 against the even singular
    point of the exact periodic branch (the symmetric-fold bifurcation of
    the full problem): the relative differences in Delta and in P.
    ``even`` = (Delta, P) of that point if known; else :func:`singular_points`.
    """
    N = N_of(L_over_lambda)
    L = N * math.pi
    D_ex, P_ex = singular_points(N)["even"] if even is None else even
    DF, PF, _ = onset(L)
    return {"Delta": abs(DF - D_ex) / D_ex, "P": abs(PF - P_ex) / abs(P_ex), "Delta_exact": D_ex, "P_exact": P_ex}


# --------------------------------------------------------------------------- the full problem (collocation)
class CurveError(RuntimeError):
    """A curve of a scene could not be computed (and the scene does not allow missing curves).

    ``missing`` lists ``(curve, reason)``: which curve, in words (branch, length, Delta), and why.
    """

    def __init__(self, missing):
        self.missing = list(missing)
        super().__init__("; ".join(f"{what}: {why}" for what, why in self.missing))


class Missing:
    """The curves a scene run could not compute, collected by the helpers below while :func:`collecting` is active.

    A continuation in :func:`full_problem` may be repeated on a finer grid (the builders refine it until its
    grid error meets the tolerance); only the failures of the last call for each (L/lambda, Delta_max,
    ds_max) count, as the builder draws that one.  Failures of :func:`solution_on` are kept as they come.
    """

    def __init__(self):
        self._by_problem: dict = {}
        self._other: list = []

    def problem(self, key, failures):
        self._by_problem[key] = list(failures)

    def add(self, what, why):
        self._other.append((what, why))

    @property
    def items(self) -> list:
        out = [f for fs in self._by_problem.values() for f in fs] + self._other
        seen, uniq = set(), []
        for f in out:
            if f not in seen:
                seen.add(f)
                uniq.append(f)
        return uniq


_MISSING: ContextVar = ContextVar("scene_missing_curves", default=None)


@contextmanager
def collecting():
    """Collect the curves that could not be computed (a :class:`Missing`), for :func:`verify.scenes.run`."""
    m = Missing()
    token = _MISSING.set(m)
    try:
        yield m
    finally:
        _MISSING.reset(token)


def fine_profile(sol, npts=801):
    """s, x(s), h(s), phi(s) of a collocation solution on a uniform grid.

    The fields are interpolated element by element (``verify.bvp.collocation.interpolate``);
    x(s) = int_{-L/2}^s cos(phi) by cumulative Simpson, centred like the exact shapes.
    """
    from scipy.integrate import cumulative_simpson

    from verify.bvp.collocation import interpolate

    g = sol.g
    s = np.linspace(-g.L / 2, g.L / 2, npts)
    phi = interpolate(g, sol.phi, s)
    x = cumulative_simpson(np.cos(phi), x=s, initial=0.0)
    x = x - 0.5 * (x[0] + x[-1])
    return {"s": s, "x": x, "h": interpolate(g, sol.h, s), "phi": phi}


def grid_error(sol, ppw) -> float:
    """Relative change of P and of h (max over the sheet, relative to max|h|) when ``sol`` is re-solved with 5/4 as
    many nodes per wavelength (Newton from its interpolant)."""
    from verify.bvp.collocation import grid_for, interpolate, newton

    g = sol.g
    g2 = grid_for(g.L, int(math.ceil(1.25 * ppw)), symmetry="even" if g.elements > 1 else None)
    x0 = np.concatenate([interpolate(g, sol.phi, g2.s), interpolate(g, sol.h, g2.s), interpolate(g, sol.Q, g2.s),
                         [sol.P]])
    s2 = newton(g2, x0, sol.Delta)
    dP = abs(s2.P - sol.P) / abs(s2.P)
    # h compared on common points (nodal maxima sit at different s on the two grids)
    sc = np.linspace(-g.L / 2, g.L / 2, 401)
    h1, h2 = interpolate(g, sol.h, sc), interpolate(g2, s2.h, sc)
    return float(max(dP, np.max(np.abs(h1 - h2)) / np.max(np.abs(h2))))


@dataclass
class Branch:
    """A branch of the full problem: its points (Delta, P), states y, grid error, stability index, why it stopped."""

    name: str
    Delta: np.ndarray
    P: np.ndarray
    ys: list = field(repr=False)
    error: float = float("nan")
    index: int | None = None
    stopped: str = ""


# Where a branch is stopped, as in verify.bvp.figures: a gap of the sheet to itself below 0.005 lambda
# (self-contact: the model has no contact forces) or a Chebyshev tail above 1e-8 (under-resolved).
CONTACT_GAP = 0.005 * LAMBDA
RESOLUTION = 1e-8


def _stop(sol):
    from verify.bvp.figures import contact_gap, resolution

    gap = contact_gap(sol)
    if gap < CONTACT_GAP:
        return f"self-contact at Delta/lambda = {sol.Delta / LAMBDA:.4f} (gap {gap / LAMBDA:.2g} lambda)"
    r = resolution(sol)
    if r > RESOLUTION:
        return f"under-resolved at Delta/lambda = {sol.Delta / LAMBDA:.4f} (Chebyshev tail {r:.1e})"
    return None


@dataclass
class FullProblem:
    """The periodic branch of the full hinged problem, its singular points and the branches crossing there."""

    L_over_lambda: float
    npts: int
    g: object = field(repr=False)
    periodic: Branch
    singular: list  # dicts: Delta, P, parity, kind
    lopsided: Branch | None
    fold: Branch | None
    failures: list  # texts for the notes
    ppw: int = 36
    missing: list = field(default_factory=list)  # (branch, reason) of the branches that could not be computed


def _branch_points(g, pts, name, Delta_max, ppw, index_at=None):
    from verify.bvp import continuation as Cn
    from verify.bvp.stability import index

    keep = [p for p in pts if 0 < p.Delta <= Delta_max * 1.0001]
    if not keep:
        keep = pts[:1]
    br = Branch(name, np.array([p.Delta for p in keep]), np.array([p.P for p in keep]), [p.y for p in keep],
                stopped=str(getattr(pts, "stopped", "")))
    br.error = grid_error(Cn.solution_of(g, keep[-1].y), ppw)
    # the index where the branch is one thing (for the periodic branch: below its first singular point)
    j = len(keep) // 2 if index_at is None else int(np.argmin(np.abs(br.Delta - index_at)))
    br.index = index(Cn.solution_of(g, keep[j].y))
    return br


def _with_start(sp, pts):
    """The singular point followed by the branch's points (keeps the branch's ``stopped``)."""
    from verify.bvp import continuation as C

    out = C.Branch([C.Point(sp.y, sp.Delta, sp.P, 0.0)] + list(pts))
    out.stopped = getattr(pts, "stopped", "")
    return out


def full_problem(L_over_lambda: float, Delta_max_over_lambda: float, ppw: int = 36, ds_max: float = 0.05) -> FullProblem:
    """Continue the periodic branch of the full problem to Delta_max, and switch at its first odd and even points.

    A branch that cannot be computed (branch switching or Newton fails, or the
    continuation's step falls below its minimum) is ``None`` or cut short, and
    ``failures`` says which and why; inside a scene run (:func:`collecting`)
    these are also reported as missing curves.  Cached (the builders share
    continuations).

    Parameters
    ----------
    L_over_lambda : float
        Sheet length in wavelengths, N/2 with N odd.
    Delta_max_over_lambda : float
        Where to stop every branch.
    ppw : int
        Chebyshev nodes per wavelength (36: the default of ``python -m verify transitions``); the grid is
        ``verify.bvp.collocation.grid_for`` (one element up to 300 nodes, else elements of one wavelength).
    ds_max : float
        Largest continuation step (smaller: denser points along the curves).
    """
    fp = _full_problem(float(L_over_lambda), float(Delta_max_over_lambda), int(ppw), float(ds_max))
    m = _MISSING.get()
    if m is not None:
        r = fp.L_over_lambda
        found = [(f"the {name} of the full problem at L/lambda = {r:g}", why) for name, why in fp.missing]
        for br in (fp.periodic, fp.lopsided, fp.fold):
            # a continuation that gave up (the corrector failing at the smallest step) has cut the curve short;
            # self-contact and loss of resolution are the model's and the grid's limits, reported by the builders
            if br is not None and br.stopped.startswith("step below ds_min"):
                found.append((f"the {br.name} branch of the full problem at L/lambda = {r:g} beyond Delta/lambda = "
                              f"{br.Delta.max() / LAMBDA:.4f}", br.stopped))
        m.problem((r, float(Delta_max_over_lambda), float(ds_max)), found)
    return fp


@lru_cache(maxsize=16)
def _full_problem(L_over_lambda: float, Delta_max_over_lambda: float, ppw: int, ds_max: float) -> FullProblem:
    from asymptotics.wrinkle import primary_mode
    from verify.bvp import continuation as C
    from verify.bvp.collocation import grid_for, solve

    N = N_of(L_over_lambda)
    L = N * math.pi
    # elements of about one wavelength from L/lambda = 4 on: sparse factorisations, cheaper than one dense
    # block already at a few hundred nodes
    g = grid_for(L, ppw, symmetry="even" if L_over_lambda >= 4 else None)
    npts = g.N
    Dmax = Delta_max_over_lambda * LAMBDA
    start = solve(L, 0.02 * math.pi**2 / L, N=g.p, n=primary_mode(L), elements=g.elements)
    g = start.g
    pts, sings = C.continue_branch(start, Dmax, ds_max=ds_max, stop=_stop)
    first = sings[0].Delta if sings else Dmax
    periodic = _branch_points(g, pts, "periodic", Dmax, ppw, index_at=0.5 * first)
    singular = [{"Delta": s.Delta, "P": s.P, "parity": s.parity, "kind": s.kind} for s in sings]
    lop = fold = None
    failures, missing = [], []
    odd = next((s for s in sings if s.parity == "odd"), None)
    even = next((s for s in sings if s.parity == "even"), None)
    if odd is not None:
        try:
            y, d = C.switch_branch(g, odd, ds=0.02, sign=1)
            bp, _ = C.continue_branch(C.solution_of(g, y), Dmax, direction=d, max_steps=400, locate=False, ds_max=ds_max,
                                      stop=_stop)
            lop = _branch_points(g, _with_start(odd, bp), "lopsided", Dmax, ppw)
        except RuntimeError as exc:
            failures.append(f"lopsided branch: {exc}")
            missing.append(("lopsided branch", str(exc)))
    if even is not None:
        best = None
        tried = []
        for sign in (1, -1):
            try:
                y, d = C.switch_branch(g, even, ds=0.02, sign=sign)
                so = C.solution_of(g, y)
            except RuntimeError as exc:
                failures.append(f"fold branch, direction {sign:+d}: {exc}")
                tried.append(f"direction {sign:+d}: {exc}")
                continue
            # the symmetric fold: largest deflection at the centre (the other direction grows at the ends)
            _, smax = so.max_deflection
            if abs(smax) < LAMBDA / 2:
                best = (so, d)
                break
            tried.append(f"direction {sign:+d}: the largest deflection at s/lambda = {smax / LAMBDA:.3f}, "
                         "not at the centre")
        if best is None:
            why = "branch switching at the even point gave no fold at the centre (" + "; ".join(tried) + ")"
            if not any(f.startswith("fold branch") for f in failures):
                failures.append(f"fold branch: {why}")
            missing.append(("symmetric fold branch", why))
        else:
            try:
                bp, _ = C.continue_branch(best[0], Dmax, direction=best[1], max_steps=400, locate=False, ds_max=ds_max,
                                          stop=_stop)
                fold = _branch_points(g, _with_start(even, bp), "symmetric fold", Dmax, ppw)
            except RuntimeError as exc:
                failures.append(f"fold branch: {exc}")
                missing.append(("symmetric fold branch", str(exc)))
    return FullProblem(L_over_lambda, npts, g, periodic, singular, lop, fold, failures, ppw, missing)


def solution_on(fp: FullProblem, branch: Branch, Delta):
    """The collocation solution on ``branch`` at ``Delta`` (Newton at fixed Delta from the nearest point), or None.

    None outside the branch's range (the branch ends there: self-contact, the end of the range) or if Newton
    fails; a failure is reported as a missing curve inside a scene run (:func:`collecting`).
    """
    from verify.bvp.collocation import newton

    if branch is None or not (branch.Delta.min() <= Delta <= branch.Delta.max()):
        return None
    j = int(np.argmin(np.abs(branch.Delta - Delta)))
    try:
        return newton(fp.g, branch.ys[j][:-1], float(Delta))
    except RuntimeError as exc:
        m = _MISSING.get()
        if m is not None:
            m.add(f"the {branch.name} solution of the full problem at L/lambda = {fp.L_over_lambda:g}, "
                  f"Delta/lambda = {Delta / LAMBDA:.4g}", str(exc))
        return None
