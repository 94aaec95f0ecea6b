r"""The paper's Figs. 2-10 as scenes: one builder per figure, and the built-in scenes.

Each builder computes only what its figure needs and labels every curve
with its model and a relative error estimate (see :mod:`._compute`).
Where the audit found the figure wrong or incomplete, the builder draws
the paper's version and the corrected one side by side:

* Fig. 2: the printed profile (profile-period-hinged) has the wrong sign;
  the periodic branch loses stability at fixed Delta to an odd (lopsided)
  mode near Delta_F/4, before the even point near Delta_F that the paper's
  numerics (which followed the symmetric branch) report;
* Figs. 4, 9: the same odd point and the lopsided branch of the full problem;
* Fig. 5: the odd (lopsided) boundary, and the boundaries P_F, Delta_F to
  the next order in lambda/L (:func:`asymptotics.multiscale.next_order`);
* Fig. 8: h(+-L/2)/h(0) at Delta_F carries the sign (-1)^((N-1)/2), and its
  coefficient c = |h(L/2)/h(0)| L/lambda depends on L.

Figs. 3, 6, 7 and 10 are drawn as the paper has them (Fig. 6 with the odd
points marked); Fig. 7's experimental points (Pocivavsek et al. 2008) are
not available and are not drawn.

Notation: lambda = 2 pi; ``r`` is L/lambda and L = N pi (N = 2 r odd).
"""

from __future__ import annotations

import math

import numpy as np

from . import _builtin_fields, figure
from . import _compute as C
from . import Curve, Panel, Result

LAMBDA = C.LAMBDA

# Transcribed from the paper (its printed values, drawn only as "the paper's version"):
# the caption of Fig. 2 (transition at Delta/lambda ~ 0.2825) and of Fig. 8 (0.279).
PAPER_FIG2_TRANSITION = 0.2825
PAPER_FIG8_SLOPE = 0.279

# colours of the curves of one figure, in order
_COL = ("C0", "C1", "C2", "C3", "C4", "C5")


class _Builder:
    def __init__(self, scene, quick):
        self.scene, self.quick = scene, quick
        self.curves, self.panels, self.notes = [], [], []
        self.tol = scene.tolerance

    def panel(self, key, title, xlabel, ylabel, **kw):
        p = Panel(key, title, xlabel, ylabel, **kw)
        self.panels.append(p)
        return p

    def curve(self, cid, panel, x, y, label, model, error, kind, xname, yname, offset=0.0, **style):
        c = Curve(cid, panel, np.asarray(x, dtype=float), np.asarray(y, dtype=float), label, model,
                  None if error is None else float(error), kind, xname, yname, style, offset)
        self.curves.append(c)
        return c

    def result(self, ncols=2):
        return Result(self.scene, self.panels, self.curves, self.notes, ncols)

    @property
    def npts(self):
        return min(self.scene.points, 40) if self.quick else self.scene.points

    @property
    def ppw(self):
        # Chebyshev nodes per wavelength: 36 is the default of `python -m verify transitions`; with 32 the
        # folds up to Delta/lambda ~ 0.3 stay resolved (Chebyshev tail < 1e-8; the grid error is measured
        # and reported either way), with 24 they are not
        return 32 if self.quick else 36


def _full(b, r, Dmax_over_lambda):
    """The full problem for L/lambda = r up to Dmax (rounded up so that scenes share the cache).

    Outside quick mode the grid is refined (x1.5 nodes, twice at most) until its measured error meets
    the tolerance.
    """
    Dm = math.ceil(Dmax_over_lambda * 20 + 1e-9) / 20
    ds = 0.15 if b.quick else 0.1
    ppw = b.ppw
    for _ in range(1 if b.quick else 3):
        fp = C.full_problem(float(r), Dm, ppw, ds)
        brs = [br for br in (fp.periodic, fp.lopsided, fp.fold) if br is not None]
        worst = max(br.error for br in brs)
        if worst <= b.tol and not any(br.stopped.startswith("under-resolved") for br in brs):
            break
        ppw = int(math.ceil(1.5 * ppw))
    for f in fp.failures:
        b.notes.append(f"full problem at L/lambda = {r}: {f}")
    for br in brs:
        if br.stopped and not br.stopped.startswith("Delta left"):
            b.notes.append(f"L/lambda = {r}: the {br.name} branch of the full problem stops: {br.stopped}"
                           + ("; beyond it the model (no contact forces) is unphysical" if "contact" in br.stopped else ""))
    if worst > b.tol:
        b.notes.append(f"the collocation's grid error {worst:.1e} at L/lambda = {r} ({fp.npts + 1} nodes) exceeds the "
                       f"tolerance {b.tol:g}" + (" (quick mode: low resolution)" if b.quick else ""))
    return fp


def _bvp_model(fp, br):
    idx = "" if br.index is None else f"; index {br.index} at fixed Delta"
    return (f"full hinged problem, Chebyshev collocation ({fp.npts + 1} nodes) + continuation{idx}",
            br.error, "grid refinement (5/4 the nodes) at the branch's last point: P and h (max over the sheet)")


def _odd_even_marks(b, panel, N, r, with_P=True, paper=False, yfun=None):
    """Markers at the odd and even singular points of the exact periodic branch."""
    sp = C.singular_points(N)
    out = {}
    for parity, mk, lab in (("odd", "s", "odd (lopsided) point: wrinkles unstable beyond"),
                            ("even", "D", "even point (symmetric fold)")):
        if paper and parity == "odd":
            continue
        D, P = sp[parity]
        y = P if yfun is None else yfun(D, P)
        b.curve(f"{panel}_{parity}_point", panel, [D / LAMBDA], [y], f"{lab}, Delta/lambda = {D / LAMBDA:.6f}",
                C.SINGULAR_MODEL, C.SINGULAR_ERROR, C.SINGULAR_KIND,
                "Delta/lambda", "P", ls="none", marker=mk, ms=7, mfc="none" if parity == "odd" else "k",
                mec="k", color="k", zorder=5)
        out[parity] = (D, P)
    return out


def _delta_domain(factor, lo_at_F=False):
    def dom(lengths):
        if not lengths:
            return 0.0, 0.0, "needs L_over_lambda"
        r = min(lengths)
        lo = 1 / max(lengths) if lo_at_F else 0.0
        what = "[Delta_F/lambda, " if lo_at_F else "[0, "
        return lo, factor / r, f"Delta/lambda in {what}{factor:g} Delta_F/lambda] with Delta_F/lambda = lambda/L"

    return dom


def _fold_model(b, r, numerics, even=None):
    """'ms' when the leading-order fold branch meets the tolerance at its onset, else 'bvp'.

    ``even``: the even singular point (Delta, P) if already known, else it is shot for.
    """
    oe = C.onset_error(r, even)
    err = max(oe["Delta"], oe["P"])
    if err <= b.tol:
        return "ms", oe
    if not numerics:
        raise ValueError(f"tolerance {b.tol:g} is below the leading-order fold branch's error {err:.1e} at "
                         f"L/lambda = {r} (against the full linearised problem): set numerics = true "
                         "(the full problem) or a tolerance >= that")
    return "bvp", oe


# =========================================================================== Fig. 2
@figure("fig02", caption="exact periodic solution and numerics for L/lambda = 3.5 at several Delta/lambda; "
                         "P = P_p below the transition at Delta/lambda ~ 0.2825",
        x="Delta/lambda", quantities=("h", "P"), x_domain=_delta_domain(1.5), max_lengths=1, snapshots=True,
        tolerance_floor=1e-9, floor_reason="the collocation's round-off (~1e-12) and grid error")
def _fig02(scene, quick=False, progress=False):
    return _profiles_scene(scene, quick, kind="periodic")


# =========================================================================== Fig. 9
@figure("fig09", caption="exact localized solution (App. A) and numerics for L/lambda = 5.5 at several "
                         "Delta/lambda; periodic below Delta_F/lambda = 0.182",
        x="Delta/lambda", quantities=("h", "P"), x_domain=_delta_domain(2.5), max_lengths=1, snapshots=True,
        tolerance_floor=1e-9, floor_reason="the collocation's round-off (~1e-12) and grid error")
def _fig09(scene, quick=False, progress=False):
    return _profiles_scene(scene, quick, kind="localized")


def _localized_profile(L, Delta, npts):
    """The exact symmetric localized solution of App. A at Delta (float64): s, x, h, P-tilde, A, m1_f."""
    from scipy.integrate import cumulative_simpson

    from asymptotics import appendix_a as AA

    a, m1 = AA.fold_at_delta(L, Delta)
    st = AA.LocalizedSolution(a, m1, "sym", "float64")
    s = np.linspace(-L / 2, L / 2, npts)
    phi = st.phi(s)
    x = cumulative_simpson(np.cos(phi), x=s, initial=0.0)
    x2 = cumulative_simpson(np.cos(phi[::2]), x=s[::2], initial=0.0)
    err = abs(x[-1] - x2[-1]) / L  # Simpson at h and 2h: the error of the finer is ~1/16 of this
    x = x - 0.5 * (x[0] + x[-1])
    return {"s": s, "x": x, "h": st.h(s), "A": a, "m1": m1, "error": err}


def _profiles_scene(scene, quick, kind):
    b = _Builder(scene, quick)
    r = scene.L_over_lambda[0]
    N = C.N_of(r)
    L = N * math.pi
    lo, hi = scene.x_range
    want_h, want_P = "h" in scene.quantities, "P" in scene.quantities
    fp = _full(b, r, hi) if scene.numerics else None
    sp = C.singular_points(N)
    D_odd, D_even = sp["odd"][0], sp["even"][0]
    nprof = 401 if quick else 1201
    snaps = list(scene.snapshots)
    spacing = 0.0
    if want_h:
        # stacking: profiles one above the other, the smallest Delta at the bottom
        hmax = 0.0
        profiles = []
        for dl in snaps:
            D = dl * LAMBDA
            if kind == "periodic":
                pr = C.periodic_profile(L, D, nprof)
            else:
                pr = _localized_profile(L, D, nprof)
            profiles.append((dl, D, pr))
            hmax = max(hmax, float(np.max(np.abs(pr["h"]))))
        stable = {}
        symmetric = {}
        if fp is not None:
            for dl, D, _ in profiles:
                if D <= D_odd:
                    sol_s = sol_y = C.solution_on(fp, fp.periodic, D)
                else:
                    sol_s = C.solution_on(fp, fp.lopsided, D)
                    sol_y = C.solution_on(fp, fp.periodic if D <= D_even else fp.fold, D)
                stable[dl], symmetric[dl] = sol_s, sol_y
                for so in (sol_s, sol_y):
                    if so is not None:
                        hmax = max(hmax, float(np.max(np.abs(so.h))))
        spacing = 2.3 * hmax / LAMBDA
        if scene.paper_version:
            b.panel("paper_h", ("paper's version: Eq. (profile-period-hinged) as printed, h = +(2k/q) cn; dashed: "
                                "numerics on the symmetric branch (as the paper's)") if kind == "periodic" else
                    ("paper's version: the exact solution of App. A (colour); dashed: numerics on the symmetric "
                     "branch (as the paper's)"),
                    r"$x/\lambda$", r"$h/\lambda$ (stacked, lowest $\Delta$ at the bottom)", legend=None)
        b.panel("corrected_h", ("toolkit: derived sign h = -(2k/q) cn (colour); dashed: numerics, the stable "
                                "solution at fixed Delta") if kind == "periodic" else
                ("toolkit: the exact solution of App. A (colour); dashed: numerics, the stable solution at fixed "
                 "Delta (lopsided beyond the odd point)"),
                r"$x/\lambda$", r"$h/\lambda$ (stacked)", legend=None)
        for j, (dl, D, pr) in enumerate(profiles):
            off = j * spacing
            col = _COL[j % len(_COL)]
            if kind == "periodic":
                model = "exact periodic branch (Sec. III), generated float64 + closed-form x(s)"
                err, ek = pr["error"], "4 eps (1 + |u|) per unit amplitude (tests/tolerances.py, profile/periodic)"
                head = rf"$\Delta/\lambda$ = {dl:.4g}: $P_p$ = {pr['P']:.5f}"
            else:
                model = (f"exact localized solution (App. A), float64, A = {pr['A']:.5f}, 1 - k_f^2 = {pr['m1']:.3e}; "
                         "Delta(A) by Gauss-Legendre, x(s) by Simpson")
                err, ek = pr["error"], "x(s): Simpson at h vs 2h (relative to L)"
                head = rf"$\Delta/\lambda$ = {dl:.4g}"
            lab = f"Delta/lambda = {dl:g}: exact"
            xl = float(pr["x"][0]) / LAMBDA
            if scene.paper_version:
                yp = -pr["h"] if kind == "periodic" else pr["h"]
                b.curve(f"paper_h_{j}", "paper_h", pr["x"] / LAMBDA, yp / LAMBDA, lab,
                        model + (" (printed sign)" if kind == "periodic" else ""), err, ek, "x/lambda", "h/lambda",
                        offset=off, color=col, lw=1.4)
            b.curve(f"corrected_h_{j}", "corrected_h", pr["x"] / LAMBDA, pr["h"] / LAMBDA, lab, model, err, ek,
                    "x/lambda", "h/lambda", offset=off, color=col, lw=1.4)
            texts = {"paper_h": head, "corrected_h": head}
            if fp is not None:
                for pkey, sol, what_b in (("paper_h", symmetric.get(dl), "symmetric branch"),
                                          ("corrected_h", stable.get(dl), "stable branch")):
                    if pkey == "paper_h" and not scene.paper_version:
                        continue
                    if sol is None:
                        b.notes.append(f"no {what_b} solution of the full problem at Delta/lambda = {dl:g}")
                        continue
                    fpf = C.fine_profile(sol, nprof)
                    br = fp.periodic if D <= D_odd else (fp.lopsided if pkey == "corrected_h" else
                                                         (fp.periodic if D <= D_even else fp.fold))
                    model, err, ek = _bvp_model(fp, br)
                    b.curve(f"{pkey}_bvp_{j}", pkey, fpf["x"] / LAMBDA, fpf["h"] / LAMBDA,
                            f"Delta/lambda = {dl:g}: numerics ({br.name} branch)", model, err, ek, "x/lambda",
                            "h/lambda", offset=off, color="k", ls="--", lw=0.9)
                    texts[pkey] += f"; numerics ({br.name}): P = {sol.P:.5f}"
            for pkey, txt in texts.items():
                if pkey == "paper_h" and not scene.paper_version:
                    continue
                panel = next(p for p in b.panels if p.key == pkey)
                top = max(float(np.max(c.y)) for c in b.curves if c.panel == pkey and c.offset == off)
                panel.labels.append((xl, off + top + 0.06 * spacing, txt, {"color": col}))
        for p in b.panels:
            if p.key in ("paper_h", "corrected_h"):
                p.ylim = (-0.6 * spacing, (len(profiles) - 0.2) * spacing)
    if want_P:
        b.panel("P", "P against Delta: the periodic branch, its odd and even points, the branches crossing there",
                r"$\Delta/\lambda$", r"$P$", legend="lower left")
        D = np.linspace(lo, hi, b.npts) * LAMBDA
        D = D[D < 0.95 * L]
        Pp, meth, err = C.periodic_load(L, D, b.tol)
        stable_part = D <= D_odd
        b.curve("P_periodic", "P", D[stable_part] / LAMBDA, Pp[stable_part],
                r"exact periodic $P_p$ (stable at fixed $\Delta$)", meth, err,
                "dispatch's estimate (relative)", "Delta/lambda", "P", color="g", lw=1.6)
        b.curve("P_periodic_unstable", "P", D[~stable_part] / LAMBDA, Pp[~stable_part],
                r"exact periodic $P_p$ beyond the odd point (unstable at fixed $\Delta$)", meth, err,
                "dispatch's estimate (relative)", "Delta/lambda", "P", color="g", lw=1.0, ls=":")
        if fp is not None:
            for br, st in ((fp.lopsided, dict(color="C3", lw=1.4, marker=".", ms=3)),
                           (fp.fold, dict(color="C1", lw=1.0, ls="-.", marker=".", ms=3))):
                if br is None:
                    continue
                model, err, ek = _bvp_model(fp, br)
                sel = (br.Delta >= lo * LAMBDA) & (br.Delta <= hi * LAMBDA)
                b.curve(f"P_{br.name.replace(' ', '_')}", "P", br.Delta[sel] / LAMBDA, br.P[sel],
                        f"full problem, {br.name} branch (index {br.index})", model, err, ek, "Delta/lambda", "P", **st)
            sel = (fp.periodic.Delta >= lo * LAMBDA) & (fp.periodic.Delta <= hi * LAMBDA)
            model, err, ek = _bvp_model(fp, fp.periodic)
            b.curve("P_periodic_numerics", "P", fp.periodic.Delta[sel] / LAMBDA, fp.periodic.P[sel],
                    "full problem on the periodic branch", model, err, ek, "Delta/lambda", "P",
                    ls="none", marker="o", mfc="none", ms=4, color="g")
        _odd_even_marks(b, "P", N, r)
        if kind == "periodic" and scene.paper_version:
            b.panels[-1].vlines.append((PAPER_FIG2_TRANSITION, dict(color="0.5", lw=0.8, ls="--")))
            b.panels[-1].texts.append((0.02, 0.04, f"dashed line: the paper's transition {PAPER_FIG2_TRANSITION}", {}))
    if want_h and fp is not None and kind == "periodic":
        on = [c for c in b.curves if c.id.startswith("corrected_h_bvp_")]
        below = [dl for dl in snaps if dl * LAMBDA <= D_odd]
        if on and below:
            err_on = max(c.error for c in on if c.error is not None)
            b.notes.append(f"Toolkit's profiles at Delta/lambda = {', '.join(f'{v:g}' for v in below)} (below the odd "
                           "point): the numerics (dashed) are the exact periodic solution drawn on top of it: they "
                           f"coincide to the collocation's error ({err_on:.1e}).")
    # the findings, in words, with the numbers from the code
    if kind == "periodic":
        b.notes.append("Eq. (profile-period-hinged) as printed, h = +(2k/q) cn(qs + eps K), is the mirror image h -> -h "
                       "of the profile of phi = 2 asin(k sn): h = int sin(phi) = -(2k/q) cn (audit: profile-period, "
                       "profile-period-hinged). Left: the printed sign; right: the derived one, which the full problem "
                       "reproduces.")
    b.notes.append(f"The periodic branch loses stability at fixed Delta first to an ODD (lopsided) mode at "
                   f"Delta/lambda = {D_odd / LAMBDA:.9f}, before the even point "
                   f"Delta/lambda = {D_even / LAMBDA:.9f} where the symmetric fold bifurcates"
                   + (f" (the paper's {PAPER_FIG2_TRANSITION})" if kind == "periodic" else
                      f" (the paper's Delta_F/lambda = lambda/L = {C.onset(L)[0] / LAMBDA:.4f})")
                   + ". Beyond the odd point the stable state (index 0) is lopsided: the fold moves to an end; the "
                   "paper's numerics followed the symmetric branch, which is already unstable there.")
    if fp is not None:
        pts = ", ".join(f"{s['parity']} {s['Delta'] / LAMBDA:.6f}" for s in fp.singular)
        b.notes.append(f"Collocation ({fp.npts + 1} nodes): singular points of the periodic branch at Delta/lambda = {pts}; "
                       f"index at fixed Delta: periodic {fp.periodic.index} (mid-branch), lopsided "
                       f"{None if fp.lopsided is None else fp.lopsided.index}, symmetric fold "
                       f"{None if fp.fold is None else fp.fold.index}.")
    if kind == "localized":
        b.notes.append("The exact localized solution of App. A meets phi'(+-L/2) = 0 but not h(+-L/2) = 0 (Fig. 8): "
                       "its ends float; the full problem's profiles are hinged.")
    return b.result(ncols=3 if (want_h and want_P and scene.paper_version) else 2)


# =========================================================================== Fig. 3
@figure("fig03", caption="localized height profiles for L/lambda = 10.5 at several Delta", x="Delta/lambda",
        quantities=("h",), x_domain=_delta_domain(3.0, lo_at_F=True), max_lengths=1, snapshots=True,
        tolerance_floor=1e-9, floor_reason="the collocation's round-off and grid error")
def _fig03(scene, quick=False, progress=False):
    b = _Builder(scene, quick)
    r = scene.L_over_lambda[0]
    N = C.N_of(r)
    L = N * math.pi
    model_kind, oe = _fold_model(b, r, scene.numerics)
    nprof = 401 if quick else 1201
    fp = _full(b, r, scene.x_range[1]) if scene.numerics else None
    profs = [(dl, C.fold_profile(L, dl * LAMBDA, nprof)) for dl in scene.snapshots]
    hmax = max(float(np.max(np.abs(p["h"]))) for _, p in profs)
    sols = {}
    if fp is not None:
        for dl, _ in profs:
            sols[dl] = {tag: C.solution_on(fp, br, dl * LAMBDA) for tag, br in (("sym", fp.fold), ("lop", fp.lopsided))}
            for so in sols[dl].values():
                if so is not None:
                    hmax = max(hmax, float(np.max(np.abs(so.h))))
    spacing = 2.2 * hmax / LAMBDA
    ms_model = "multiple scales, leading order, Eq. (localized-profile), generated float64"
    ms_kind = "at the onset, Delta_F and P_F against the full linearised problem's even point (grows with m)"
    if scene.paper_version or model_kind == "ms":
        pp = b.panel("paper", "paper's version: Eq. (localized-profile), multiple scales at leading order",
                     r"$s/\lambda$", r"$h/\lambda$ (stacked)", legend=None)
        for j, (dl, p) in enumerate(profs):
            col = _COL[j % len(_COL)]
            b.curve(f"paper_{j}", "paper", p["s"] / LAMBDA, p["h"] / LAMBDA, f"Delta/lambda = {dl:g}, m = {p['m']:.4f}",
                    ms_model, max(oe["Delta"], oe["P"]), ms_kind, "s/lambda", "h/lambda", offset=j * spacing,
                    color=col, lw=1.3)
            pp.labels.append((-r / 2, j * spacing + 0.47 * spacing, rf"$\Delta/\lambda$ = {dl:g}, m = {p['m']:.4f}",
                              {"color": col}))
        pp.ylim = (-0.6 * spacing, (len(profs) - 0.1) * spacing)
    if fp is not None:
        pf = b.panel("full", "toolkit: the full problem at the same Delta: symmetric fold (colour; index "
                             f"{fp.fold.index if fp.fold else '?'}) and lopsided fold (dashed; index "
                             f"{fp.lopsided.index if fp.lopsided else '?'}), drawn with the sign of the left panel "
                             "(h -> -h is a symmetry)", r"$s/\lambda$", r"$h/\lambda$ (stacked)", legend=None)
        worst = 0.0
        for j, (dl, p) in enumerate(profs):
            col = _COL[j % len(_COL)]
            txt = rf"$\Delta/\lambda$ = {dl:g}:"
            flip = 1.0
            for tag, br, st in (("sym", fp.fold, dict(color=col, lw=1.3)), ("lop", fp.lopsided, dict(color="k", lw=0.9, ls="--"))):
                so = sols[dl][tag]
                name = "symmetric fold" if tag == "sym" else "lopsided"
                if so is None:
                    b.notes.append(f"no {name} solution of the full problem at Delta/lambda = {dl:g}")
                    continue
                fpf = C.fine_profile(so, nprof)
                if tag == "sym":
                    # the sign of the multiple-scale profile at the centre
                    flip = float(np.sign(np.interp(0.0, fpf["s"], fpf["h"])) * np.sign(p["h"][len(p["h"]) // 2]))
                    hb = flip * np.interp(p["s"], fpf["s"], fpf["h"])
                    worst = max(worst, float(np.max(np.abs(p["h"] - hb)) / np.max(np.abs(hb))))
                model, err, ek = _bvp_model(fp, br)
                b.curve(f"full_{tag}_{j}", "full", fpf["s"] / LAMBDA, flip * fpf["h"] / LAMBDA,
                        f"Delta/lambda = {dl:g}: {name}, P = {so.P:.5f}", model, err, ek, "s/lambda", "h/lambda",
                        offset=j * spacing, **st)
                txt += f" {'symmetric' if tag == 'sym' else 'lopsided'} P = {so.P:.5f}"
            pf.labels.append((-r / 2, j * spacing + 0.47 * spacing, txt, {"color": col}))
        pf.ylim = (-0.6 * spacing, (len(profs) - 0.1) * spacing)
        if profs:
            b.notes.append(f"Eq. (localized-profile) against the full problem's symmetric fold at the same Delta: "
                           f"max |h_ms - h_full|/max|h_full| = {worst:.3f} over the profiles shown (the leading order's "
                           "model error: O(lambda^2/L^2) near onset, larger as the fold localizes).")
    if fp is not None and fp.fold is not None and fp.lopsided is not None:
        b.notes.append(f"At fixed Delta the symmetric folds of Sec. IV have index {fp.fold.index} and the lopsided fold "
                       f"index {fp.lopsided.index} (the number of unstable directions): the periodic branch has already "
                       f"lost stability at Delta/lambda = {C.singular_points(N)['odd'][0] / LAMBDA:.6f} to the lopsided "
                       "mode, whose branch (a fold at one end, dashed) is the one that holds the sheet here.")
    b.notes.append(f"Leading-order fold branch at onset: Delta_F off by {oe['Delta']:.1e}, P_F by {oe['P']:.1e} "
                   "(relative, against the full linearised problem's even point).")
    return b.result()


# =========================================================================== Fig. 4
def _spline_rel_diff(D_ref, P_ref, D, P):
    """max |P - P_ref(D)|/|P| with P_ref a cubic spline through (D_ref, P_ref), over D inside D_ref's range."""
    from scipy.interpolate import CubicSpline

    o = np.argsort(D_ref)
    Dr, Pr = np.asarray(D_ref)[o], np.asarray(P_ref)[o]
    keep = np.concatenate([[True], np.diff(Dr) > 1e-12 * max(1.0, Dr[-1])])
    Dr, Pr = Dr[keep], Pr[keep]
    D, P = np.asarray(D), np.asarray(P)
    sel = (D >= Dr[0]) & (D <= Dr[-1])
    if Dr.size < 4 or not sel.any():
        return float("nan")
    return float(np.max(np.abs(P[sel] - CubicSpline(Dr, Pr)(D[sel])) / np.abs(P[sel])))


@figure("fig04", caption="P against Delta for L/lambda = 10.5: wrinkles (exact), fold (multiple scales), "
                         "numerics (circles), infinite sheet (dashed)",
        x="Delta/lambda", quantities=("P",), x_domain=_delta_domain(4.0), max_lengths=1,
        tolerance_floor=1e-9, floor_reason="the collocation's round-off and grid error")
def _fig04(scene, quick=False, progress=False):
    """Fig. 4 on :func:`verify.bvp.figures.fig4_data` (the full problem's branches), checked by the scene's own
    continuation (:func:`._compute.full_problem`: stability index, grid error)."""
    from asymptotics._generated import limits_f64

    b = _Builder(scene, quick)
    r = scene.L_over_lambda[0]
    N = C.N_of(r)
    L = N * math.pi
    lo, hi = scene.x_range
    D = np.linspace(lo, hi, b.npts) * LAMBDA
    DF = C.onset(L)[0]
    d4 = fp = None
    if scene.numerics:
        from verify.bvp.figures import fig4_data

        d4 = fig4_data(r, Delta_max_over_lambda=min(hi, 0.95 * r), points_per_wavelength=32,
                       periodic_points=10 if quick else 24, with_index=False, progress=progress)
        sps = d4["singular_points"]
        odd = next((p for p in sps if p["breaks_symmetry"]), None)
        even = next((p for p in sps if not p["breaks_symmetry"]), None)
        pts = {"odd": (odd["Delta"], odd["P"]) if odd else None, "even": (even["Delta"], even["P"]) if even else None}
        pts_model = ("verify.bvp.figures.periodic_singular_points: bordered test function on the exact periodic "
                     "state sampled on the collocation grid")
        pts_err, pts_kind = C.SINGULAR_ERROR, C.SINGULAR_KIND
        # the scene's own continuation checks fig4_data's branches and gives their stability index
        fp = None if quick else _full(b, r, hi)
    else:
        sp = C.singular_points(N)
        pts = {"odd": sp["odd"], "even": sp["even"]}
        pts_model, pts_err, pts_kind = C.SINGULAR_MODEL, C.SINGULAR_ERROR, C.SINGULAR_KIND
    model_kind, oe = _fold_model(b, r, scene.numerics, even=pts["even"])
    Pp, meth, err = C.periodic_load(L, D, b.tol)
    Df = np.concatenate([[DF], D[D > DF]])
    fb = C.fold_branch(L, Df, b.tol) if Df.size > 1 else None
    Pinf = limits_f64.infinite_sheet_P_of_delta(D)
    ms_model = "multiple scales, leading order, Eqs. (Deltafold), (pressure-fold); P via dispatch: "
    ms_kind = "at the onset, Delta_F and P_F against the full problem's even point"
    D_odd = pts["odd"][0] if pts["odd"] else float("inf")
    # the full problem's branches (fig4_data), each with its check against the scene's own continuation
    bvp = {}
    if d4 is not None:
        mine = {} if fp is None else {"periodic": fp.periodic, "fold_centre": fp.fold, "lopsided_plus": fp.lopsided}
        for key in ("periodic", "fold_centre", "fold_edges", "lopsided_plus"):
            if key not in d4:
                continue
            t = d4[key]
            own = mine.get(key)
            if own is not None:
                cross = _spline_rel_diff(t["Delta"], t["P"], own.Delta, own.P)
                if not np.isfinite(cross):  # too few points on one side: compare the other way round
                    cross = _spline_rel_diff(own.Delta, own.P, t["Delta"], t["P"])
                e2 = max(cross, own.error) if np.isfinite(cross) else own.error
                ek = ("max of: the difference from the scene's own continuation (cubic spline in Delta) and that "
                      "continuation's grid refinement error")
                idx = own.index
            else:
                e2, idx = None, None
                ek = "not estimated (quick mode)" if quick else "not estimated (no second continuation of this branch)"
            if key == "periodic":
                e2 = max(e2 or 0.0, float(np.max(np.abs(t["P_error"]) / np.abs(t["P"]))))
                ek = "max of the difference from the exact periodic P and the check above"
            dE = t["E_minus_periodic"]
            bvp[key] = (t, e2, ek, idx, dE)
        b.notes.append(f"Numerics: verify.bvp.figures.fig4_data ({d4['nodes']} nodes, {d4['elements']} elements); "
                       + "; ".join(f"{k}: {len(v[0]['Delta'])} points to Delta/lambda = "
                                   f"{float(np.max(v[0]['Delta_over_lambda'])):.3f}"
                                   + (f" (stopped: {v[0]['stopped']})" if v[0].get("stopped") and
                                      not str(v[0]["stopped"]).startswith("Delta left") else "")
                                   for k, v in bvp.items()) + ".")
    panels = (("paper", "paper's version (Fig. 4): wrinkles, fold (multiple scales), numerics on the symmetric "
                        "branch, infinite sheet"),) if scene.paper_version else ()
    panels += (("corrected", "toolkit: the wrinkles' stability at fixed Delta, the lopsided branch"),)
    bmodel = (f"full hinged problem, verify.bvp.figures.fig4_data (collocation "
              f"{d4['nodes'] if d4 else 0} nodes, continuation)")
    for key, title in panels:
        b.panel(key, title, r"$\Delta/\lambda$", r"$P$", legend="lower left")
        if key == "paper":
            b.curve("paper_periodic", key, D / LAMBDA, Pp, "wrinkles: exact periodic, Eqs. (delta-period-final), "
                    "(p-period-final)", meth, err, "dispatch's estimate", "Delta/lambda", "P", color="g", lw=1.6)
        else:
            st = D <= D_odd
            b.curve("corrected_periodic", key, D[st] / LAMBDA, Pp[st], "wrinkles (exact), stable at fixed Delta",
                    meth, err, "dispatch's estimate", "Delta/lambda", "P", color="g", lw=1.6)
            b.curve("corrected_periodic_unstable", key, D[~st] / LAMBDA, Pp[~st], "wrinkles beyond the odd point "
                    "(unstable at fixed Delta)", meth, err, "dispatch's estimate", "Delta/lambda", "P", color="g",
                    lw=1.0, ls=":")
        if fb is not None and (key == "paper" or model_kind == "ms" or d4 is None):
            b.curve(f"{key}_fold_ms", key, Df / LAMBDA, fb["P"], "fold: multiple scales (leading order)",
                    ms_model + fb["method_P"], max(oe["Delta"], oe["P"], fb["numerical_error"]), ms_kind,
                    "Delta/lambda", "P", color="r", ls="-.", lw=1.4)
        b.curve(f"{key}_infinite", key, D / LAMBDA, Pinf, "infinite sheet, Eq. (p-infinite)" + (
                    "; the symmetric folds on it (right panel)" if key == "corrected" and bvp else ""),
                "P = 2 - Delta^2/16, generated float64", C.F64, "float64 rounding (exact relation)", "Delta/lambda", "P",
                color="k", ls="--", lw=1.0)
        if bvp:
            if key == "paper":
                # the paper's numerics: the symmetric branch (periodic up to the even point, then the central fold)
                for k2 in ("periodic", "fold_centre"):
                    if k2 not in bvp:
                        continue
                    t, e2, ek, idx, _ = bvp[k2]
                    sel = (t["Delta_over_lambda"] >= lo) & (t["Delta_over_lambda"] <= hi)
                    b.curve(f"paper_numerics_{k2}", key, t["Delta_over_lambda"][sel], t["P"][sel],
                            "numerics, symmetric branch" if k2 == "periodic" else "", bmodel, e2, ek, "Delta/lambda",
                            "P", ls="none", marker="o", mfc="none", ms=4, color="0.3", nolegend=k2 != "periodic")
            else:
                # the centre and the edge folds lie on one line (and on the infinite sheet's): circles on every
                # other point for the centre, crosses on the points between for the edges, so that both show
                for k2, lab, stl in (("lopsided_plus", "lopsided fold = half fold at one end (full problem)",
                                      dict(color="C3", lw=1.5)),
                                     ("fold_centre", "symmetric fold at the centre (full problem)",
                                      dict(color="C1", lw=1.0, ls="-", marker="o", mfc="none", ms=5,
                                           markevery=(0, 2))),
                                     ("fold_edges", "symmetric, folds at both edges (full problem)",
                                      dict(color="C4", ls="none", marker="x", ms=6, markevery=(1, 2)))):
                    if k2 not in bvp:
                        continue
                    t, e2, ek, idx, dE = bvp[k2]
                    sel = (t["Delta_over_lambda"] >= lo) & (t["Delta_over_lambda"] <= hi)
                    extra = "" if idx is None else f", index {idx}"
                    b.curve(f"corrected_{k2}", key, t["Delta_over_lambda"][sel], t["P"][sel], lab + extra, bmodel
                            + ("" if idx is None else f"; index at fixed Delta {idx} (the scene's own continuation)"),
                            e2, ek, "Delta/lambda", "P", **stl)
        for parity, mk in (("odd", "s"), ("even", "D")):
            if pts[parity] is None or (key == "paper" and parity == "odd"):
                continue
            Dp_, P_ = pts[parity]
            b.curve(f"{key}_{parity}_point", key, [Dp_ / LAMBDA], [P_],
                    (f"odd point: the wrinkles lose stability, Delta/lambda = {Dp_ / LAMBDA:.6f}" if parity == "odd"
                     else f"even point: the symmetric fold bifurcates, Delta/lambda = {Dp_ / LAMBDA:.6f}"),
                    pts_model, pts_err, pts_kind, "Delta/lambda", "P", ls="none", marker=mk, ms=7,
                    mfc="none" if parity == "odd" else "k", mec="k", color="k", zorder=5)
    if fb is not None and scene.paper_version:
        sel = Df >= 2 * DF
        if sel.any():
            dd = float(np.max(np.abs(fb["P"][sel] - limits_f64.infinite_sheet_P_of_delta(Df[sel]))))
            b.notes.append(f"Left panel: beyond Delta = 2 Delta_F the multiple-scale fold (dash-dot) lies within {dd:.1e} "
                           "in P of the infinite sheet's line (dashed), as do the numerics (circles): one line at the "
                           "drawn accuracy.")
    if bvp:
        _fig04_laws(b, bvp, lo, hi)
    b.notes.append(f"Fold branch in the toolkit's panel: {'multiple scales at leading order' if model_kind == 'ms' else 'the full problem'}"
                   f", the cheapest model meeting the tolerance {b.tol:g} (the leading order is off by {oe['Delta']:.1e} "
                   f"in Delta_F and {oe['P']:.1e} in P_F at its onset).")
    if pts["odd"] and pts["even"]:
        b.notes.append(f"At fixed Delta the wrinkles lose stability to an odd (lopsided) mode at Delta/lambda = "
                       f"{pts['odd'][0] / LAMBDA:.6f} (square), {pts['odd'][0] / DF:.3f} Delta_F, before the symmetric fold "
                       f"bifurcates at {pts['even'][0] / LAMBDA:.6f} (diamond; the paper's Delta_F/lambda = {DF / LAMBDA:.6f}).")
    if bvp:
        parts = []
        for k2 in ("lopsided_plus", "fold_centre", "fold_edges"):
            if k2 in bvp:
                dE = bvp[k2][4]
                ok = np.isfinite(dE)
                if ok.any():
                    parts.append(f"{k2}: E - E_periodic from {np.min(dE[ok]):.3g} to {np.max(dE[ok]):.3g}")
        b.notes.append("Energies at the same Delta relative to the wrinkles (fig4_data): " + "; ".join(parts) + ".")
    return b.result(ncols=3 if (bvp and scene.paper_version) else 2)


def _fig04_laws(b, bvp, lo, hi):
    """Fig. 4's third panel: how far the full problem's folds are from the infinite sheet's laws.

    A symmetric fold (at the centre, or two half folds at the edges) follows P = 2 - Delta^2/16, Eq.
    (p-infinite); the lopsided fold is half a fold at one end carrying the whole Delta, i.e. half of an
    infinite-sheet fold of displacement 2 Delta: P = 2 - (2 Delta)^2/16 = 2 - Delta^2/4.  Both laws are
    measured here against the branches, not assumed.
    """
    laws = {"fold_centre": 16.0, "fold_edges": 16.0, "lopsided_plus": 4.0}
    b.panel("laws", "distance of the folds from the infinite-sheet laws (log scale)", r"$\Delta/\lambda$",
            r"$|P - P_{\rm law}|$", logy=True, legend="upper right")
    meas = {}
    for k2, lab, stl in (("lopsided_plus", "lopsided fold against 2 - Delta^2/4 (half fold at an end)",
                          dict(color="C3", lw=1.5)),
                         ("fold_centre", "centre fold against 2 - Delta^2/16, Eq. (p-infinite)",
                          dict(color="C1", lw=1.0, marker="o", mfc="none", ms=5, markevery=(0, 2))),
                         ("fold_edges", "edge folds against 2 - Delta^2/16, Eq. (p-infinite)",
                          dict(color="C4", ls="none", marker="x", ms=6, markevery=(1, 2)))):
        if k2 not in bvp:
            continue
        t, e2, ek = bvp[k2][:3]
        sel = (t["Delta_over_lambda"] >= lo) & (t["Delta_over_lambda"] <= hi)
        x, P = t["Delta_over_lambda"][sel], t["P"][sel]
        d = np.abs(P - (2 - (x * LAMBDA) ** 2 / laws[k2]))
        meas[k2] = (x, P, d)
        b.curve(f"laws_{k2}", "laws", x, np.maximum(d, 1e-16), lab, "difference of the full problem's branch "
                "(verify.bvp.figures.fig4_data) from the law (exact arithmetic on its float64 points)", e2, ek,
                "Delta/lambda", "|P - P_law|", **stl)
    if "fold_centre" in meas and "fold_edges" in meas:
        (xc, Pc, dc), (xe, Pe, de) = meas["fold_centre"], meas["fold_edges"]
        o = np.argsort(xe)
        dce = np.abs(Pc - np.interp(xc, xe[o], Pe[o]))
        b.curve("laws_centre_minus_edges", "laws", xc, np.maximum(dce, 1e-16), "centre fold against the edge folds",
                "difference of two branches of verify.bvp.figures.fig4_data (edges interpolated linearly in Delta)",
                None, "", "Delta/lambda", "|P_centre - P_edges|", color="0.35", lw=1.0, ls=":")
        b.notes.append(
            f"The symmetric folds at the centre (circles) and at both edges (crosses) coincide with each other to "
            f"{np.max(dce):.1e} in P and with the infinite-sheet line P = 2 - Delta^2/16 (Eq. (p-infinite)) to "
            f"{max(np.max(dc), np.max(de)):.1e} (largest at their onset, Delta/lambda = {xc[np.argmax(dc)]:.3f}, falling "
            f"to {dc[np.argmax(xc)]:.1e} at Delta/lambda = {np.max(xc):.3f}): at the drawn accuracy the three are one "
            "line; the right panel tells them apart.")
    if "lopsided_plus" in meas:
        xl, Pl, dl = meas["lopsided_plus"]
        rel = dl / np.abs(Pl)
        o = np.argsort(xl)
        good = np.flatnonzero(np.maximum.accumulate(rel[o][::-1])[::-1] <= 1e-4)
        beyond = f"beyond Delta/lambda = {xl[o][good[0]]:.3f} to {np.max(rel[o][good]):.1e} (relative)" if good.size else \
            "nowhere on the drawn range to 1e-4"
        b.notes.append(
            f"The lopsided fold is half a fold at one end carrying the whole Delta, that is half of an infinite-sheet "
            f"fold of displacement 2 Delta: P = 2 - (2 Delta)^2/16 = 2 - Delta^2/4. Measured on the full problem's "
            f"branch it holds {beyond}; near the branch's onset it departs (relative {rel[o][0]:.1e} at "
            f"Delta/lambda = {xl[o][0]:.3f}, the wrinkles' odd point). That is why it falls to P = {np.min(Pl):.2f} at "
            f"Delta/lambda = {xl[np.argmin(Pl)]:.3f}, far below the symmetric folds.")
        xs = np.linspace(lo, hi, 120)
        xs = xs[xs >= np.min(xl)]
        b.curve("corrected_half_fold_law", "corrected", xs, 2 - (xs * LAMBDA) ** 2 / 4,
                "half fold at an end: 2 - Delta^2/4", "P = 2 - Delta^2/4 (Eq. (p-infinite) with 2 Delta), exact "
                "float64", C.F64, "float64 rounding (exact relation)", "Delta/lambda", "P", color="k", ls=":", lw=1.0)


# =========================================================================== Fig. 5
def _fig05_domain(lengths):
    return 2.0, 40.0, "L/lambda in [2, 40]"


# Incommensurate lengths for Fig. 5 (L/lambda neither an integer nor a half-integer), spread over the
# range; those of `python -m verify.bvp.figures fig5` plus a few beyond.
_INCOMMENSURATE = (2.2, 2.7, 3.3, 4.3, 6.2, 7.7, 9.3, 12.3, 17.8, 26.3, 37.7)


@figure("fig05", caption="phase diagrams: (a) Delta_F = lambda^2/L against L, (b) P_F = 2 - 2 lambda^2/L^2 against L, "
                         "with the numerical transition", x="L/lambda", quantities=("Delta_F", "P_F"),
        x_domain=_fig05_domain, lengths="none", tolerance_floor=1e-9,
        floor_reason="the singular points of the collocation (~1e-12) and the shooting (rtol 1e-12)")
def _fig05(scene, quick=False, progress=False):
    """Fig. 5 on :func:`verify.bvp.figures.fig5_data` (even and odd points of the periodic branch at each L),
    with the next-order boundaries of :func:`asymptotics.multiscale.next_order` and the odd line of the
    envelope theory (:func:`verify.claims.sec_stability.envelope_thresholds`)."""
    import sympy as sp

    from asymptotics import multiscale as MS
    from verify.bvp.figures import fig5_data

    from ..claims.sec_stability import envelope_thresholds

    b = _Builder(scene, quick)
    lo, hi = scene.x_range
    rr = np.linspace(lo, hi, b.npts)
    Lv = rr * LAMBDA
    if quick:
        comm = [v for v in (3.5, 5.5) if lo <= v <= hi] or [float(round(2 * lo) / 2)]
        incomm = [v for v in (4.3,) if lo <= v <= hi]
    else:
        halves = np.arange(math.ceil(2 * lo), math.floor(2 * hi) + 1) / 2
        comm = [float(v) for v in (halves if len(halves) <= 24 else np.unique(np.round(2 * np.geomspace(halves[0], halves[-1], 24)) / 2))]
        incomm = [v for v in _INCOMMENSURATE if lo <= v <= hi]
    d5 = fig5_data(comm + incomm, None, points_per_wavelength=32, progress=progress)
    Lol = d5["L_over_lambda"]
    isc = d5["commensurate"].astype(bool)
    if quick:  # the eps^6 derivation takes seconds of SymPy
        DF_next = PF_next = None
        b.notes.append("Quick mode: the next-order boundaries are not drawn.")
    else:
        no = MS.next_order()
        DF_next = sp.lambdify(next(s_ for s_ in no.Delta_F.free_symbols if s_.name == "L"), no.Delta_F, "numpy")
        PF_next = sp.lambdify(next(s_ for s_ in no.P_F.free_symbols if s_.name == "L"), no.P_F, "numpy")
    taus, _ = envelope_thresholds()
    tau_odd = float(taus[1])
    fig5_model = ("full hinged problem: singular points of the periodic branch on the collocation grid "
                  "(verify.bvp.figures.fig5_data, bordered test function)")
    fig5_err, fig5_kind = 1e-12, "Brent on the bordered test function to 1e-15 in Delta; the state's residual ~1e-10"
    # an independent check of the commensurate points: the shooting of the linearised problem at one odd N
    check = ""
    if not quick:
        Ns = [int(round(2 * v)) for v in Lol[isc] if int(round(2 * v)) % 2 == 1]
        if Ns:
            N0 = Ns[min(1, len(Ns) - 1)]
            shot = C.shooting_points(N0)
            k0 = int(np.flatnonzero(np.isclose(Lol, N0 / 2))[0])
            dev = max(abs(shot["even"][0] / LAMBDA - d5["even_Delta_over_lambda"][k0]) / shot["even"][0] * LAMBDA,
                      abs(shot["odd"][0] / LAMBDA - d5["odd_Delta_over_lambda"][k0]) / shot["odd"][0] * LAMBDA)
            fig5_err = max(fig5_err, dev)
            fig5_kind = (f"agreement with the shooting of the linearised problem at L/lambda = {N0 / 2} "
                         f"(relative, both points), and the collocation's own 1e-12")
            check = f"shooting at L/lambda = {N0 / 2} agrees to {dev:.1e}"

    from asymptotics import landau

    cv = landau.critical_values()  # Eqs. (Deltacc), (Pcc) as derived
    Ls = next(s_ for s_ in cv["Delta_F"].free_symbols if s_.name == "L")
    DF_lead, PF_lead = sp.lambdify(Ls, cv["Delta_F"], "numpy"), sp.lambdify(Ls, cv["P_F"], "numpy")
    # the odd threshold tau_1 = eps L of the envelope theory, in Delta and P by the wrinkle's leading-order
    # relations Delta = eps^2 L/2 and P = 2 - eps^2 (Eqs. pressure-wrinkle, def-eps)
    tau1 = taus[1]
    odd_D, odd_P = sp.simplify(tau1**2 / (2 * Ls)), sp.simplify(2 - tau1**2 / Ls**2)

    def theory(kind, q, L_):
        if kind == "lead":
            return DF_lead(L_) if q == "Delta_F" else PF_lead(L_)
        if kind == "next":
            return DF_next(L_) if q == "Delta_F" else PF_next(L_)
        return tau_odd**2 / (2 * L_) if q == "Delta_F" else 2 - tau_odd**2 / L_**2

    def tex(e):
        # inline fractions (sympy's \\frac is unreadable at legend size): 2 - 8 pi^2/L^2 + ...
        import re

        t = re.sub(r"\*\*(\d+)", r"^{\1}", sp.sstr(e)).replace("sqrt(2)", r"\sqrt{2}").replace("pi", r"\pi")
        return "$" + t.replace("*", r"\,") + "$"

    def exact(parity, q):
        v = d5[f"{parity}_Delta_over_lambda"] if q == "Delta_F" else d5[f"{parity}_P"]
        return np.asarray(v, dtype=float)

    def max_rel(kind, parity, q):
        y = exact(parity, q)[isc]
        x = Lol[isc]
        ok = np.isfinite(y)
        if not ok.any():
            return float("nan")
        th = theory(kind, q, x[ok] * LAMBDA)
        th = th / LAMBDA if q == "Delta_F" else th
        return float(np.max(np.abs(th - y[ok]) / np.abs(y[ok])))

    yl = {"Delta_F": r"$\Delta/\lambda$", "P_F": r"$P$"}
    ttl = {"Delta_F": "displacement-length plane", "P_F": "load-length plane"}
    ek = "max relative difference from the full problem's points at the commensurate lengths drawn"
    for q in scene.quantities:
        conv = (lambda v: v / LAMBDA) if q == "Delta_F" else (lambda v: v)
        yname = "Delta/lambda" if q == "Delta_F" else "P"
        e_lead, e_odd = max_rel("lead", "even", q), max_rel("odd_lead", "odd", q)
        e_next = max_rel("next", "even", q) if DF_next is not None else float("nan")
        for key in ([f"paper_{q}"] if scene.paper_version else []) + [f"corrected_{q}"]:
            paper = key.startswith("paper")
            b.panel(key, (f"paper's version: {ttl[q]}, Eq. ({'Deltacc' if q == 'Delta_F' else 'Pcc'}) and the "
                          "numerical transition (the even point, as the paper's symmetric numerics)" if paper else
                          f"toolkit: {ttl[q]}: wrinkles stable only below the odd (lopsided) line; next order"),
                    r"$L/\lambda$", yl[q], legend="upper right" if q == "Delta_F" else "lower right")
            b.curve(f"{key}_leading", key, rr, conv(theory("lead", q, Lv)),
                    "wrinkle-fold line " + tex(cv[q]), "leading order, Eqs. (Deltacc), (Pcc) (asymptotics.landau)",
                    e_lead, ek, "L/lambda", yname, color="C0", lw=1.4)
            for sel, mk, lab in ((isc, "o", "commensurate"), (~isc, "^", "incommensurate")):
                y = exact("even", q)[sel]
                ok = np.isfinite(y)
                if ok.any():
                    b.curve(f"{key}_even_{lab}", key, Lol[sel][ok], y[ok], f"numerical transition (even point), {lab}",
                            fig5_model, fig5_err, fig5_kind, "L/lambda", yname, ls="none", marker=mk, mfc="none",
                            color="C0", ms=5)
            if paper:
                continue
            if DF_next is not None:
                b.curve(f"{key}_next", key, rr, conv(theory("next", q, Lv)),
                        "next order " + tex(no.Delta_F if q == "Delta_F" else no.P_F) + " (on the leading line at large L/lambda)",
                        "multiple scales at eps^6 (asymptotics.multiscale.next_order)", e_next, ek, "L/lambda", yname,
                        color="C2", lw=1.2, ls="--")
            b.curve(f"{key}_odd_leading", key, rr, conv(theory("odd_lead", q, Lv)),
                    "odd (lopsided) line " + tex(odd_D if q == "Delta_F" else odd_P) + ", leading order",
                    "envelope theory with odd envelopes (verify.claims.sec_stability.envelope_thresholds)", e_odd,
                    "max relative difference from the full problem's odd points at the commensurate lengths",
                    "L/lambda", yname, color="C3", lw=1.2)
            for sel, mk, lab in ((isc, "s", "commensurate"), (~isc, "v", "incommensurate")):
                y = exact("odd", q)[sel]
                ok = np.isfinite(y)
                if ok.any():
                    b.curve(f"{key}_odd_{lab}", key, Lol[sel][ok], y[ok], f"odd point (stability lost), {lab}",
                            fig5_model, fig5_err, fig5_kind, "L/lambda", yname, ls="none", marker=mk, mfc="none",
                            color="C3", ms=5)
            p = b.panels[-1]
            if q == "Delta_F":
                p.ylim = (0, 1.15 * float(np.max(theory("lead", q, Lv))) / LAMBDA)
        best = ("leading order" if e_lead <= b.tol else
                ("next order" if e_next <= b.tol else "the full problem's points"))
        nxt_txt = f", the next order by {e_next:.1e}" if DF_next is not None else ""
        if DF_next is not None:
            yl_, yn_ = conv(theory("lead", q, Lv)), conv(theory("next", q, Lv))
            span = float(np.ptp(yl_))
            close = np.abs(yn_ - yl_) <= 0.01 * span  # 1 % of the axis: under the line at the drawn width
            beyond = next((float(rr[i]) for i in range(rr.size) if close[i:].all()), None)
            if beyond is not None:
                b.notes.append(f"{q}, toolkit's panel: the next-order line (dashed) lies on the leading-order line "
                               f"within 1% of the axis for L/lambda >= {beyond:.2g} (largest difference there "
                               f"{float(np.max(np.abs(yn_ - yl_)[rr >= beyond])):.1e}); it departs below.")
        b.notes.append(f"{q}: against the full problem's even points at the commensurate lengths "
                       f"(L/lambda = {Lol[isc].min():g}..{Lol[isc].max():g}) the leading order is off by up to "
                       f"{e_lead:.1e}{nxt_txt}: the cheapest model meeting the tolerance {b.tol:g} is {best}.")
    b.notes.append(f"Wrinkles are stable at fixed Delta only below the odd (lopsided) line: Delta = tau_1^2/(2L) = "
                   f"Delta_F/4 at leading order (tau_1 = {tau_odd:.6f}; it is off by up to {max_rel('odd_lead', 'odd', 'Delta_F'):.1e} "
                   "from the full problem's odd points); between it and the wrinkle-fold line the stable state is a "
                   "lopsided fold. The paper's diagram has the even line only.")
    if (~isc).any():
        rel = d5["rel_Delta"][~isc]
        ok = np.isfinite(rel)
        if ok.any():
            b.notes.append("Incommensurate sheets (triangles): the even point differs from lambda^2/L by "
                           + ", ".join(f"{100 * v:+.0f}% (L/lambda = {x:g})" for x, v in zip(Lol[~isc][ok], rel[ok]))
                           + " (fig5_data, on the periodic branch of the mode n that minimises P at onset; the exact "
                             "singular points of verify.references.singular agree, tests/test_bvp_figures.py); the "
                             "paper reports a negligible discrepancy for L >~ 2 lambda.")
    if check:
        b.notes.append("Check: " + check + ".")
    b.notes.append("The rectangle of the experimental thresholds (Pocivavsek et al. 2008) is not drawn: the data "
                   "are not available. In the legends' formulas L is in units of lambda/(2 pi).")
    return b.result()


# =========================================================================== Fig. 6
def _fig06_domain(lengths):
    return 0.0, 0.25, "Delta/L in [0, 0.25]"


@figure("fig06", caption="(a) P against Delta/L for several L, wrinkles and the fold bifurcations at "
                         "Delta_F/L = lambda^2/L^2; (b) amplitudes A/lambda, A0, A1 against Delta/L",
        x="Delta/L", quantities=("P", "A"), x_domain=_fig06_domain, max_lengths=6, tolerance_floor=1e-9,
        floor_reason="the collocation's round-off and grid error")
def _fig06(scene, quick=False, progress=False):
    """Fig. 6.  One legend scheme: colour = the sheet length L/lambda, line style and marker = what is drawn
    (the same in both panels).  The wrinkles' P and A depend on Delta/L alone for L = N pi, so the curves of
    every length are one curve: drawn once in black, the coincidence measured and said."""
    b = _Builder(scene, quick)
    lo, hi = scene.x_range
    lengths = scene.L_over_lambda[:2] if quick else scene.L_over_lambda
    panels = {}
    for q in scene.quantities:
        panels[q] = b.panel(q, ("(a) load against relative displacement" if q == "P" else
                                "(b) amplitudes against relative displacement"),
                            r"$\Delta/L$", r"$P$" if q == "P" else r"$A/\lambda$", legend="best", xlim=(lo, hi))
    spread = {"P": [], "A": []}
    wr_style = dict(color="k", lw=1.6, zorder=4)
    for j, r in enumerate(lengths):
        N = C.N_of(r)
        L = N * math.pi
        col = _COL[j % len(_COL)]
        t = np.linspace(lo, hi, b.npts)
        D = t * L
        DF, PF, AF = C.onset(L)
        model_kind, oe = _fold_model(b, r, scene.numerics)
        sp_ = C.singular_points(N)
        ms_err = max(oe["Delta"], oe["P"])
        ms_kind = "at the onset, against the full linearised problem's even point"
        Df = np.concatenate([[DF], D[D > DF]]) if DF < D[-1] else np.array([])
        fb = C.fold_branch(L, Df, b.tol) if Df.size > 1 else None
        fp = _full(b, r, hi * L / LAMBDA) if model_kind == "bvp" else None
        fold_route = "multiple scales" if model_kind == "ms" else "full problem"
        Lkey = f"L/lambda = {r}"
        for q in scene.quantities:
            if q == "P":
                Pp, meth, err = C.periodic_load(L, D, b.tol)
                spread["P"].append(Pp)
                b.curve(f"P_periodic_{r}", "P", t, Pp,
                        "wrinkles $P_p$, every L/lambda: one curve ($P$ depends on Delta/L alone)", meth, err,
                        "dispatch's estimate", "Delta/L", "P", nolegend=j > 0, **wr_style)
                if fb is not None and model_kind == "ms":
                    b.curve(f"P_fold_{r}", "P", Df / L, fb["P"], f"{Lkey}: fold (multiple scales)",
                            "multiple scales, leading order; P via dispatch: " + fb["method_P"],
                            max(ms_err, fb["numerical_error"]), ms_kind, "Delta/L", "P", color=col, ls="-.", lw=1.3,
                            key_colour=Lkey, key_style=f"fold ({fold_route})")
                elif fp is not None and fp.fold is not None:
                    model, e2, ek = _bvp_model(fp, fp.fold)
                    b.curve(f"P_fold_{r}", "P", fp.fold.Delta / L, fp.fold.P, f"{Lkey}: symmetric fold "
                            "(full problem)", model, e2, ek, "Delta/L", "P", color=col, ls="-.", lw=1.3,
                            key_colour=Lkey, key_style=f"fold ({fold_route})")
                b.curve(f"P_bif_{r}", "P", [DF / L], [PF], f"{Lkey}: fold bifurcation, Sec. V (paper)",
                        "Delta_F/L = lambda^2/L^2, P = 2 - 2 Delta_F/L (Sec. V)", oe["P"], ms_kind, "Delta/L", "P",
                        ls="none", marker="o", color=col, mec="k", ms=6, zorder=6, key_colour=Lkey,
                        key_style="fold bifurcation (paper, Sec. V)")
                b.curve(f"P_odd_{r}", "P", [sp_["odd"][0] / L], [sp_["odd"][1]],
                        f"{Lkey}: odd point: wrinkles unstable beyond (toolkit)", C.SINGULAR_MODEL,
                        C.SINGULAR_ERROR, C.SINGULAR_KIND, "Delta/L", "P", ls="none", marker="s", mfc="none",
                        mec=col, color=col, mew=1.5, ms=7, zorder=6, key_colour=Lkey,
                        key_style="odd point: wrinkles unstable beyond (toolkit)")
            else:
                A, ameth, aerr = C.periodic_amplitude(L, D)
                below = D <= DF
                spread["A"].append(np.where(below, A, np.nan))
                b.curve(f"A_periodic_{r}", "A", t[below], A[below] / LAMBDA,
                        "wrinkles A, every L/lambda: one curve (each ends at its Delta_F)", ameth, aerr,
                        "two generated evaluations", "Delta/L", "A/lambda", nolegend=j > 0, **wr_style)
                if fb is not None and model_kind == "ms":
                    for key, ls in (("A0", "--"), ("A1", ":")):
                        b.curve(f"{key}_fold_{r}", "A", Df / L, fb[key] / LAMBDA,
                                f"{Lkey}: {key} (multiple scales)",
                                "multiple scales, leading order, Eq. (localized-profile) at s = 0, pi",
                                ms_err, ms_kind, "Delta/L", f"{key}/lambda", color=col, ls=ls, lw=1.3,
                                key_colour=Lkey, key_style=(f"A0 = $|h(0)|$, fold ({fold_route})" if key == "A0" else
                                                            f"A1 = $|h(\\pi)|$, fold ({fold_route})"))
                elif fp is not None and fp.fold is not None:
                    a0, a1 = _bvp_amplitudes(fp, fp.fold)
                    model, e2, ek = _bvp_model(fp, fp.fold)
                    for key, arr, ls in (("A0", a0, "--"), ("A1", a1, ":")):
                        b.curve(f"{key}_fold_{r}", "A", fp.fold.Delta / L, arr / LAMBDA, f"{Lkey}: {key} "
                                "(full problem)", model, e2, ek, "Delta/L", f"{key}/lambda", color=col, ls=ls, lw=1.3,
                                key_colour=Lkey, key_style=(f"A0 = $|h(0)|$, fold ({fold_route})" if key == "A0" else
                                                            f"A1 = $|h(\\pi)|$, fold ({fold_route})"))
                b.curve(f"A_bif_{r}", "A", [DF / L], [AF / LAMBDA], f"{Lkey}: fold bifurcation, Sec. V (paper)",
                        "A/lambda = lambda/(L pi) at Delta_F (Sec. V)", oe["Delta"] / 2,
                        "half the onset error of Delta_F (A ~ Delta^(1/2))", "Delta/L", "A/lambda", ls="none",
                        marker="o", color=col, mec="k", ms=6, zorder=6, key_colour=Lkey,
                        key_style="fold bifurcation (paper, Sec. V)")
                Aodd = C.periodic_amplitude(L, np.array([sp_["odd"][0]]))[0][0]
                b.curve(f"A_odd_{r}", "A", [sp_["odd"][0] / L], [Aodd / LAMBDA],
                        f"{Lkey}: odd point: wrinkles unstable beyond (toolkit)", C.SINGULAR_MODEL,
                        C.SINGULAR_ERROR, C.SINGULAR_KIND, "Delta/L", "A/lambda", ls="none", marker="s",
                        mfc="none", mec=col, color=col, mew=1.5, ms=7, zorder=6, key_colour=Lkey,
                        key_style="odd point: wrinkles unstable beyond (toolkit)")
        b.notes.append(f"L/lambda = {r}: fold branch by {'multiple scales (leading order)' if model_kind == 'ms' else 'the full problem'}"
                       f"; the leading order is off by {oe['Delta']:.1e} in Delta_F and {oe['P']:.1e} in P_F at onset; "
                       f"odd point at Delta/L = {sp_['odd'][0] / L:.6f} = {sp_['odd'][0] / DF:.3f} Delta_F/L (square).")
    for q, what in (("P", "P"), ("A", "A/lambda")):
        arrs = spread[q]
        if q in panels and len(arrs) > 1:
            arr = np.array(arrs) / (1.0 if q == "P" else LAMBDA)
            with np.errstate(invalid="ignore"):
                fin = np.isfinite(arr)
                both = (fin.sum(axis=0) > 1) & (np.where(fin, np.abs(arr), 0.0).max(axis=0) > 0)
                sub = arr[:, both]
                rel = (np.nanmax(sub, axis=0) - np.nanmin(sub, axis=0)) / np.abs(np.nanmax(sub, axis=0))
            sp_max = float(np.max(rel)) if rel.size else 0.0
            b.notes.append(f"Panel ({'a' if q == 'P' else 'b'}): the wrinkles' {what} for the {len(arrs)} lengths "
                           f"L/lambda = {', '.join(f'{r:g}' for r in lengths)} coincide (for L = N pi it depends on "
                           f"Delta/L alone): their largest relative spread where two or more are drawn is "
                           f"{sp_max:.1e}; they are drawn as one black curve"
                           + (", each length's ending at its own Delta_F (circles)." if q == "A" else "."))
    b.notes.append("Colour: the sheet length; line style and marker: what is drawn, the same in both panels. "
                   "Open squares (toolkit): at fixed Delta the wrinkles lose stability to a lopsided mode, before the "
                   "fold bifurcations (filled circles) that the paper marks.")
    return b.result()


def _bvp_amplitudes(fp, br):
    """A0 = |h(0)| and A1 = the largest |h| in pi/2 < |s| < 3 pi/2 along a branch of the full problem."""
    from verify.bvp import continuation as Cn

    a0, a1 = [], []
    for y in br.ys:
        so = Cn.solution_of(fp.g, y)
        f = C.fine_profile(so, 801)
        s, h = f["s"], np.abs(f["h"])
        a0.append(float(np.interp(0.0, s, h)))
        sel = (np.abs(s) > math.pi / 2) & (np.abs(s) < 3 * math.pi / 2)
        a1.append(float(h[sel].max()))
    return np.array(a0), np.array(a1)


# =========================================================================== Fig. 7
def _fig07_domain(lengths):
    return 0.0, 1.2, "Delta/lambda in [0, 1.2] (the infinite sheet's exact fold needs Delta < 8)"


def _breather_amplitudes(Delta):
    """A0 = |h(0)|, A1 = |h(pi/k)| of the exact infinite-sheet fold (Diamant & Witten 2011), float64.

    phi = 4 atan(q sin(k s)/(k cosh(q s))), k = (1 - q^2)^(1/2), Delta = 8 q, P = 2 - 4 q^2; h from
    Eq. (elastica-hydro), h = -(phi''' + (phi'^2/2 + P) phi'), in closed form (SymPy, lambdified);
    the extrema of h sit at the zeros of phi, s = j pi/k.
    """
    fn = _breather_h()
    q = np.asarray(Delta, dtype=float) / 8
    k = np.sqrt((1 - q) * (1 + q))
    return np.abs(fn(0.0 * q, q)), np.abs(fn(np.pi / k, q))


_BREATHER = []


def _breather_h():
    if not _BREATHER:
        import sympy as sp

        s, q = sp.symbols("s q", positive=True)
        k = sp.sqrt(1 - q**2)
        phi = 4 * sp.atan(q * sp.sin(k * s) / (k * sp.cosh(q * s)))
        d1 = sp.diff(phi, s)
        h = -(sp.diff(phi, s, 3) + (d1**2 / 2 + 2 - 4 * q**2) * d1)
        _BREATHER.append(sp.lambdify((s, q), h, "numpy", cse=True))
    return _BREATHER[0]


@figure("fig07", caption="(a) A0, A1 of the localized state; (b) A0/lambda, A1/lambda against Delta/lambda from "
                         "Eq. (localized-profile), and the infinite sheet's exact fold (experiments not available)",
        x="Delta/lambda", quantities=("A0", "A1"), x_domain=_fig07_domain, max_lengths=6, tolerance_floor=1e-9,
        floor_reason="the collocation's round-off and grid error")
def _fig07(scene, quick=False, progress=False):
    b = _Builder(scene, quick)
    lo, hi = scene.x_range
    lengths = scene.L_over_lambda[:2] if quick else scene.L_over_lambda
    # (a): the definitions on one profile
    r0 = lengths[0]
    L0 = C.N_of(r0) * math.pi
    DF0 = C.onset(L0)[0]
    D0 = max(min(2.0 * DF0, 0.9 * hi * LAMBDA), 1.05 * DF0)
    pr = C.fold_profile(L0, D0, 801)
    b.panel("def", rf"(a) $A_0 = |h(0)|$, $A_1 = |h(\pi)|$ on Eq. (localized-profile), $L/\lambda$ = {r0}, "
                   rf"$\Delta/\lambda$ = {D0 / LAMBDA:.3f}", r"$s/\lambda$", r"$h/\lambda$", legend="lower right")
    oe0 = C.onset_error(r0)
    b.curve("def_profile", "def", pr["s"] / LAMBDA, pr["h"] / LAMBDA, "h(s), multiple scales",
            "multiple scales, leading order, Eq. (localized-profile)", max(oe0["Delta"], oe0["P"]),
            "at the onset, against the full linearised problem's even point", "s/lambda", "h/lambda", color="C0")
    h0 = float(np.interp(0.0, pr["s"], pr["h"]))
    h1 = float(np.interp(math.pi, pr["s"], pr["h"]))
    b.curve("def_A0", "def", [0.0, 0.0], [0.0, h0 / LAMBDA], r"$A_0$", "schematic", None, "", "s/lambda", "h/lambda",
            color="C3", lw=2)
    b.curve("def_A1", "def", [0.5, 0.5], [0.0, h1 / LAMBDA], r"$A_1$", "schematic", None, "", "s/lambda", "h/lambda",
            color="C2", lw=2)
    b.panel("amp", r"(b) $A_0$ (solid), $A_1$ (dashed) against $\Delta/\lambda$: thin below $\Delta_F$, the wrinkles; "
                   "black, the infinite sheet's exact fold (experimental points not available)", r"$\Delta/\lambda$",
            r"$A/\lambda$", legend="upper left")
    for j, r in enumerate(lengths):
        N = C.N_of(r)
        L = N * math.pi
        col = _COL[j % len(_COL)]
        DF = C.onset(L)[0]
        D = np.linspace(lo, hi, b.npts) * LAMBDA
        D = D[D < 0.95 * L]
        model_kind, oe = _fold_model(b, r, scene.numerics)
        below = D[D <= DF]
        if below.size:
            A, am, ae = C.periodic_amplitude(L, below)
            for q in scene.quantities:
                b.curve(f"{q}_wrinkle_{r}", "amp", below / LAMBDA, A / LAMBDA, f"L/lambda = {r}: wrinkles (A0 = A1 = A)",
                        am, ae, "two generated evaluations", "Delta/lambda", f"{q}/lambda", color=col, lw=0.8,
                        nolegend=True)
        Df = np.concatenate([[DF], D[D > DF]])
        if model_kind == "ms":
            fb = C.fold_branch(L, Df, b.tol)
            vals = {"A0": fb["A0"], "A1": fb["A1"]}
            xs = Df
            model, err, ek = ("multiple scales, leading order, Eq. (localized-profile) at s = 0, pi",
                              max(oe["Delta"], oe["P"]), "at the onset, against the full linearised problem's even point")
        else:
            fp = _full(b, r, hi)
            a0, a1 = _bvp_amplitudes(fp, fp.fold)
            vals, xs = {"A0": a0, "A1": a1}, fp.fold.Delta
            model, err, ek = _bvp_model(fp, fp.fold)
        for q in scene.quantities:
            b.curve(f"{q}_fold_{r}", "amp", xs / LAMBDA, vals[q] / LAMBDA, f"L/lambda = {r}" if q == scene.quantities[0]
                    else f"L/lambda = {r}: {q}", model, err, ek, "Delta/lambda", f"{q}/lambda", color=col,
                    ls="-" if q == "A0" else "--", lw=1.3, nolegend=q != scene.quantities[0])
    Dinf = np.linspace(max(lo, 1e-3), hi, b.npts) * LAMBDA
    Dinf = Dinf[Dinf < 7.9]
    a0, a1 = _breather_amplitudes(Dinf)
    for q, arr, ls in (("A0", a0, "-"), ("A1", a1, "--")):
        if q in scene.quantities:
            b.curve(f"{q}_infinite", "amp", Dinf / LAMBDA, arr / LAMBDA, f"infinite sheet, exact: {q}",
                    "exact infinite-sheet fold (Diamant & Witten 2011), closed-form h of Eq. (elastica-hydro)", 1e-13,
                    "float64 evaluation of the closed form (checked against mpmath quadrature in the tests)",
                    "Delta/lambda", f"{q}/lambda", color="k", ls=ls, lw=1.0)
    # where curves lie on one another, say so with the measured distance (relative, on the upper half of the range)
    mid = lo + 0.5 * (hi - lo)
    for q in scene.quantities:
        ref = next((c for c in b.curves if c.id == f"{q}_infinite"), None)
        folds = [c for c in b.curves if c.id.startswith(f"{q}_fold_")]
        if ref is None or not folds:
            continue
        dev, on_grid = [], []
        for c in folds:
            o = np.argsort(c.x)
            sel = (ref.x >= max(mid, float(np.min(c.x)))) & (ref.x <= float(np.max(c.x)))
            if sel.any():
                yi = np.interp(ref.x[sel], c.x[o], c.y[o])
                dev.append(float(np.max(np.abs(yi - ref.y[sel]) / ref.y[sel])))
                on_grid.append((sel, yi))
        if not dev:
            continue
        common = np.logical_and.reduce([g for g, _ in on_grid])
        spread = (max(float(np.max(np.ptp(np.array([yi[common[g]] for g, yi in on_grid]), axis=0)
                                      / np.abs(ref.y[common]))) if common.any() and len(on_grid) > 1 else 0.0, 0.0))
        one = max(dev) < 0.01
        b.notes.append(f"{q} (Delta/lambda >= {mid:g}): the folds of L/lambda = {', '.join(f'{r:g}' for r in lengths)} "
                       f"differ from one another by up to {spread:.1e} (relative)"
                       + (" and are drawn on top of one another (the last length's colour shows)" if spread < 0.01 else "")
                       + f"; from the infinite sheet's exact {q} (black) by up to {max(dev):.1e}"
                       + (": at the drawn accuracy they are one curve, the coloured under the black." if one else "."))
    b.notes.append("The experimental points of Fig. 7(b) (Pocivavsek et al. 2008) are not available and are not drawn.")
    b.notes.append("Below Delta_F the wrinkle amplitude A = 2k/q of the exact periodic branch is drawn (A0 = A1 = A); "
                   "above it the fold branch. A1 = |h(pi)| as in the paper (the extremum shifts from pi at higher order).")
    return b.result()


# =========================================================================== Fig. 8
def _fig08_domain(lengths):
    return 0.0, 0.5, "Delta/lambda in [0, 0.5] (the fold branch of App. A up to its first doubly hinged point)"


@figure("fig08", caption="h(+-L/2)/h(0) of the exact symmetric solution (App. A) against Delta/lambda; dots at "
                         "Delta_F/lambda; the wrinkle region delimited by h(+-L/2)/h(0) = 0.279 lambda/L",
        x="Delta/lambda", quantities=("h_ratio",), x_domain=_fig08_domain, max_lengths=6, tolerance_floor=1e-8,
        floor_reason="float64 root of Eq. (beta-eq) and Gauss-Legendre Delta, measured ~1e-10 against 30 digits")
def _fig08(scene, quick=False, progress=False):
    from tqdm import tqdm

    from asymptotics import appendix_a as AA

    b = _Builder(scene, quick)
    lo, hi = scene.x_range
    lengths = scene.L_over_lambda[:2] if quick else scene.L_over_lambda
    namp = 6 if quick else max(12, min(60, scene.points // 6))
    curves, dots = {}, {}
    model = ("exact symmetric solution of App. A, float64: root of Eq. (beta-eq) nearest k_f = 1 (Brent), "
             "Delta by Gauss-Legendre quadrature")
    for r in tqdm(lengths, desc="fig08", disable=not progress, leave=False):
        L = C.N_of(r) * math.pi
        pts = []
        for a in np.geomspace(0.004, 0.45, namp):
            m1 = AA.fold_root(float(a), L, "sym", "float64")
            st = AA.LocalizedSolution(float(a), m1, "sym", "float64")
            d = st.delta(L) / LAMBDA
            if lo <= d <= hi:
                pts.append((d, st.h_ratio(L)))
        a, m1 = AA.fold_at_delta(L, AA.delta_F(L))
        curves[r] = np.array(pts).reshape(-1, 2)
        dots[r] = AA.LocalizedSolution(a, m1, "sym", "float64").h_ratio(L)
    # the float64 route against 25 digits at one dot (mpmath: the root refined, the ratio recomputed)
    import mpmath

    r0 = lengths[0]
    L0 = C.N_of(r0) * math.pi
    a, m1 = AA.fold_at_delta(L0, AA.delta_F(L0))
    with mpmath.workdps(25):
        m1m = AA.refine_root(a, mpmath.mpf(C.N_of(r0)) * mpmath.pi, m1)
        hm = AA.LocalizedSolution(a, m1m, "sym", "mpmath").h_ratio(mpmath.mpf(C.N_of(r0)) * mpmath.pi)
    err = float(abs((dots[r0] - hm) / hm))
    ek = f"float64 against 25-digit mpmath at the Delta_F dot of L/lambda = {r0} (same amplitude)"
    cs = {r: abs(dots[r]) * r for r in lengths}
    signs = {r: int(np.sign(dots[r])) for r in lengths}
    xs = np.linspace(0, hi, 50)
    panels = ((("paper", r"paper's version: $|h(\pm L/2)/h(0)|$, the line $0.279\,\Delta/\lambda$"),)
              if scene.paper_version else ())
    panels += (("corrected", r"toolkit: the signed ratio; $c = |h(L/2)/h(0)|\,L/\lambda$ at the dots"),)
    for key, title in panels:
        p = b.panel(key, title, r"$\Delta/\lambda$", r"$|h(\pm L/2)/h(0)|$" if key == "paper" else r"$h(\pm L/2)/h(0)$",
                    legend="upper right", xlim=(lo, hi))
        for j, r in enumerate(lengths):
            col = _COL[j % len(_COL)]
            cv = curves[r]
            y = np.abs(cv[:, 1]) if key == "paper" else cv[:, 1]
            b.curve(f"{key}_{r}", key, cv[:, 0], y, f"L/lambda = {r}", model, err, ek, "Delta/lambda",
                    "|h(L/2)/h(0)|" if key == "paper" else "h(L/2)/h(0)", color=col, lw=1.3, marker=".", ms=3)
            yd = abs(dots[r]) if key == "paper" else dots[r]
            b.curve(f"{key}_dot_{r}", key, [C.onset(C.N_of(r) * math.pi)[0] / LAMBDA], [yd], "", model + "; Delta = Delta_F by Brent on A", err, ek,
                    "Delta/lambda", "h(L/2)/h(0)", ls="none", marker="o", color="k", ms=6, nolegend=True)
        if key == "paper":
            p.shade.append((xs, PAPER_FIG8_SLOPE * xs, np.full_like(xs, 1.0), dict(color="0.85", lw=0)))
            b.curve("paper_line", key, xs, PAPER_FIG8_SLOPE * xs, r"$0.279\,\Delta/\lambda$ (the paper's line)",
                    "transcribed from the caption", None, "", "Delta/lambda", "h_ratio", color="k", ls=":", lw=1.0)
            ymax = 1.3 * max(float(np.max(np.abs(c[:, 1]))) for c in curves.values() if c.size)
            p.ylim = (0, ymax)
        else:
            cmin, cmax = min(cs.values()), max(cs.values())
            for sg in sorted(set(signs.values())):
                p.shade.append((xs, sg * cmin * xs, np.full_like(xs, sg * 1.0), dict(color="0.85", lw=0)))
                b.curve(f"corrected_line_{'pos' if sg > 0 else 'neg'}", key, xs, sg * cmin * xs,
                        rf"$\pm c\,\Delta/\lambda$, c = {cmin:.4f}..{cmax:.4f} (these lengths)",
                        "c = |h(L/2)/h(0)| L/lambda at the dots", err, ek, "Delta/lambda", "h_ratio", color="k",
                        ls=":", lw=1.0, nolegend=sg != min(signs.values()))
            ymax = 1.3 * max(float(np.max(np.abs(c[:, 1]))) for c in curves.values() if c.size)
            p.ylim = (-ymax if min(signs.values()) < 0 else -0.1 * ymax, ymax if max(signs.values()) > 0 else 0.1 * ymax)
    b.notes.append("At Delta_F the boundary height is h(+-L/2)/h(0) = s_N c lambda/L with the sign "
                   "s_N = (-1)^((N-1)/2), L = N lambda/2: "
                   + ", ".join(f"L/lambda = {r}: sign {signs[r]:+d}, c = {cs[r]:.4f}" for r in lengths)
                   + f" (the paper: +{PAPER_FIG8_SLOPE} for all L). The grey region is the wrinkle state, above "
                   "(below) the line for positive (negative) ratios.")
    b.notes.append("h is the solution's own level of Eq. (elastica-hydro), h = -(phi''' + (phi'^2/2 + Ptilde) phi').")
    return b.result()


# =========================================================================== Fig. 10
def _fig10_domain(lengths):
    return 2.0, 1000.0, "L/lambda in [2, 1000] (P_F meets the periodic branch for L/lambda >= 1.81)"


def _deltas_float64(rs):
    """delta_Delta, delta_P of Eqs. (def-delta) from the generated float64 periodic branch; with error estimates."""
    from scipy.optimize import brentq

    from asymptotics._generated import periodic_f64

    rs = np.asarray(rs, dtype=float)
    Lc = math.pi  # P of Eq. (p-period-final) does not depend on N: any L = N pi will do for the check
    dD, dP, eD, eP = [], [], [], []
    for r in rs:
        L = r * LAMBDA
        # w = Delta_F/L = (lambda/L)^2 (Eq. Deltacc), and 2 - P_F = 2 Delta_F/L (Eq. Pcc), kept in this
        # form: 2 - P_F from P_F would lose the digits that delta_P ~ 3 w^2/4 needs
        w = C.onset(L)[0] / L
        # P(k_bar) = P_F: 2 - P(k) = 2 w on the decreasing part k < 1/sqrt(2) (the minimum of P is beyond)
        kb = brentq(lambda kk: float(periodic_f64.periodic_two_minus_P_commensurate_of_k(kk, Lc)) - 2 * w,
                    0.0, 2**-0.5, xtol=1e-300, rtol=4 * C.EPS, maxiter=500)
        Db = float(periodic_f64.periodic_delta_over_L_of_k(kb))
        kt = float(periodic_f64.periodic_k_of_delta(w * L, L))
        t = float(periodic_f64.periodic_two_minus_P_commensurate_of_k(kt, Lc))
        Pt = 2 - t
        dD.append(1 - w / Db)
        dP.append((2 * w - t) / Pt)
        # condition numbers of the two differences times the generated code's bound (and the root's)
        eD.append(3 * C.F64 * (w / Db) / abs(dD[-1]))
        eP.append(3 * C.F64 * (2 * w) / abs(2 * w - t))
    return np.array(dD), np.array(dP), np.array(eD), np.array(eP)


# The series of Appendix B are exact through this order in w = (lambda/L)^2 (one SymPy run, ~1 s).
_SERIES_ORDER = 13


def _series_coefficients():
    """Coefficients of delta_Delta and delta_P in w = (lambda/L)^2, exact rationals as floats."""
    import sympy as sp

    from asymptotics import appendix_b as AB

    ser = AB.delta_series(_SERIES_ORDER)
    return {key: [float(sp.Poly(ser[key], AB.w).coeff_monomial(AB.w**j)) for j in range(_SERIES_ORDER + 1)]
            for key in ("delta_Delta", "delta_P")}


def _deltas_series(rs, order, coeffs):
    """The series truncated after w^order, with an error estimate (relative).

    The estimate is |S_top - S_order| + 10 |t_top| (top = the last exact order): the terms oscillate
    (delta_P's change sign, and one can be accidentally tiny, so the first omitted term alone is no
    bound), and beyond the last order the tail is geometric with ratio w/w* <= 0.82 on L/lambda >= 2
    (w* = 0.3045, the radius of the delta_Delta series: the square-root branch point where k_bar meets
    the minimum of P(k), verify.claims.sec_appendix_b), so 10 |t_top| bounds it.
    """
    out = {}
    w = 1 / np.asarray(rs, dtype=float) ** 2
    for key, c in coeffs.items():
        terms = [c[j] * w**j for j in range(len(c))]
        lo = sum(terms[: order + 1])
        top = sum(terms)
        with np.errstate(divide="ignore", invalid="ignore"):
            est = np.where(lo != 0, (np.abs(top - lo) + 10 * np.abs(terms[-1])) / np.abs(lo), np.inf) + 4 * C.EPS
        out[key] = (lo, est)
    return out


@figure("fig10", caption="delta_Delta and delta_P against L/lambda from Eqs. (def-delta), and their asymptotics "
                         "(deltaDP-asymp)", x="L/lambda", quantities=("delta_Delta", "delta_P"),
        x_domain=_fig10_domain, lengths="none", tolerance_floor=1e-30,
        floor_reason="mpmath at 40 digits, certified at 50")
def _fig10(scene, quick=False, progress=False):
    b = _Builder(scene, quick)
    lo, hi = scene.x_range
    rs = np.geomspace(lo, hi, min(b.npts, 60) if not quick else 12)
    b.panel("deltas", "Appendix B: distance of (Delta_F, P_F) from the exact periodic branch", r"$L/\lambda$",
            r"$\delta$", logx=True, logy=True, legend="upper right")
    chosen = {}
    # the ladder: truncated series in w = (lambda/L)^2 (cheapest), float64 roots, mpmath roots (40 digits)
    coeffs = _series_coefficients()
    for order in range(1, _SERIES_ORDER):
        ser = _deltas_series(rs, order, coeffs)
        for key in scene.quantities:
            if key not in chosen and float(np.max(ser[key][1])) <= b.tol:
                chosen[key] = (ser[key][0], f"series in (lambda/L)^2 through order {order} (asymptotics.appendix_b)",
                               float(np.max(ser[key][1])),
                               f"the difference from the series through order {_SERIES_ORDER} plus 10 times its last term")
        if len(chosen) == len(scene.quantities):
            break
    if len(chosen) < len(scene.quantities):
        dD, dP, eD, eP = _deltas_float64(rs)
        for key, v, e in (("delta_Delta", dD, eD), ("delta_P", dP, eP)):
            if key in scene.quantities and key not in chosen and float(np.max(e)) <= b.tol:
                chosen[key] = (v, "roots of Eqs. (def-delta) on the generated float64 periodic branch (Brent, Newton)",
                               float(np.max(e)), "8 eps times the condition number of the difference")
    if len(chosen) < len(scene.quantities):
        from ..claims.sec_appendix_b import certified_deltas

        tab = [certified_deltas(float(r)) for r in rs]
        for key in scene.quantities:
            if key not in chosen:
                chosen[key] = (np.array([float(t[key]) for t in tab]),
                               "roots of Eqs. (def-delta), mpmath findroot at 40 digits (verify.claims.sec_appendix_b)",
                               1e-30, "certified: 40 and 50 digits agree to 35")
    import sympy as sp

    w = 1 / rs**2
    for j, key in enumerate(scene.quantities):
        v, model, err, ek = chosen[key]
        col = _COL[j]
        sym = r"$\delta_\Delta$" if key == "delta_Delta" else r"$\delta_P$"
        short = ("series in $(\\lambda/L)^2$" if model.startswith("series") else
                 "roots of Eqs. (def-delta), float64" if "float64" in model else
                 "roots of Eqs. (def-delta), mpmath")
        b.curve(key, "deltas", rs, v, f"{sym}: {short}", model, err, ek, "L/lambda", key,
                color=col, ls="none", marker="o", mfc="none", ms=4)
        deg = next(d for d, cd in enumerate(coeffs[key]) if cd != 0)
        c = coeffs[key][deg]
        asym = c * w**deg
        rel = float(np.max(np.abs(asym - v) / np.abs(v)))
        b.curve(f"{key}_asymptotic", "deltas", rs, asym,
                f"{sym} asymptotics, Eq. (deltaDP-asymp): ${sp.latex(sp.nsimplify(c))}\\,(\\lambda/L)^{{{2 * deg}}}$",
                "leading term of the series (asymptotics.appendix_b); equals the paper's Eq. (deltaDP-asymp)", rel,
                "max relative difference from the curve above over the range drawn", "L/lambda", key, color=col, lw=1.2)
        b.notes.append(f"{key}: {model}; error estimate {err:.1e}. The asymptotic line differs from it by up to "
                       f"{rel:.1%} (largest at small L/lambda, falling like (lambda/L)^2).")
    return b.result(ncols=1)


# =========================================================================== the built-in scenes
_builtin_fields("fig02", figure="fig02", quantities=["h", "P"], x_range=[0.0, 0.4], L_over_lambda=3.5,
                tolerance=1e-6, snapshots=[0.05, 0.15, 0.25, 0.35], budget_s=15,
                title="Fig. 2: exact periodic solution and numerics, L/lambda = 3.5")
_builtin_fields("fig03", figure="fig03", quantities=["h"], x_range=[1 / 10.5, 0.28], L_over_lambda=10.5,
                tolerance=1e-6, snapshots=[0.1, 0.14, 0.2, 0.28], budget_s=20,
                title="Fig. 3: localized profiles, L/lambda = 10.5")
_builtin_fields("fig04", figure="fig04", quantities=["P"], x_range=[0.0, 0.3], L_over_lambda=10.5, tolerance=1e-6,
                budget_s=30, title="Fig. 4: load against displacement, L/lambda = 10.5")
_builtin_fields("fig05", figure="fig05", quantities=["Delta_F", "P_F"], x_range=[2.0, 12.0], tolerance=1e-2,
                budget_s=60, title="Fig. 5: phase diagrams")
_builtin_fields("fig06", figure="fig06", quantities=["P", "A"], x_range=[0.0, 0.1],
                L_over_lambda=[3.5, 5.5, 7.5, 10.5], tolerance=2e-2, budget_s=10,
                title="Fig. 6: load and amplitudes against Delta/L")
_builtin_fields("fig07", figure="fig07", quantities=["A0", "A1"], x_range=[0.0, 1.0],
                L_over_lambda=[3.5, 5.5, 10.5], tolerance=2e-2, budget_s=10,
                title="Fig. 7: fold amplitudes against Delta/lambda")
_builtin_fields("fig08", figure="fig08", quantities=["h_ratio"], x_range=[0.0, 0.42], L_over_lambda=[3.5, 5.5, 10.5],
                tolerance=1e-8, budget_s=20, title="Fig. 8: boundary height of the exact localized solution")
_builtin_fields("fig09", figure="fig09", quantities=["h", "P"], x_range=[0.0, 0.45], L_over_lambda=5.5,
                tolerance=1e-6, snapshots=[0.1, 0.2, 0.3, 0.4], budget_s=30,
                title="Fig. 9: exact localized solution and numerics, L/lambda = 5.5")
_builtin_fields("fig10", figure="fig10", quantities=["delta_Delta", "delta_P"], x_range=[2.0, 100.0], tolerance=1e-6,
                budget_s=10, title="Fig. 10: accuracy of Delta_F and P_F (Appendix B)")
