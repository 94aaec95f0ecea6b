r"""The figure kind ``primary``: the primary branch of any sheet model, with its stability and singular points.

The paper's figures draw the paper's sheet (its exact wrinkle, its envelope
fold).  This figure draws what the full problem gives for any model on a
foundation (the scene's field ``model``, or ``python -m verify scene primary
--model M``): the branch born first from the flat state, followed by
continuation in Delta (:func:`verify.bvp.primary.primary_branch`, equations
generated from the model), with

* its stability at fixed Delta: each point's index
  (:func:`verify.bvp.stability.index`), drawn solid where the branch is
  stable (index 0) and dashed where it is not;
* its singular points, located by the solver on two grids
  (:func:`verify.bvp.primary.singular_points`: ``ppw`` and 5/4 of it nodes
  per wavelength), squares for odd kernels (lopsided) and circles for even
  ones, each with the digits on which the two grids agree;
* the envelope theory's thresholds at leading order in lambda/L
  (:func:`asymptotics.thresholds.thresholds`, the multiple-scale engine on
  this model), where they apply: hinged ends, L = N pi with N odd;
* the flat state's lowest onset load (the characteristic determinant at
  mpmath precision, :func:`verify.references.onset.onset_loads`) where the
  branch starts.

The branch's error estimate is the relative change of P at its last point
when that point is solved again on 5/4 the nodes per wavelength.
"""

from __future__ import annotations

import math

import numpy as np

from . import figure
from . import _compute as C
from .builtin import _COL, _Builder, _builtin_fields

LAMBDA = C.LAMBDA
#: the lengths the solver takes (as :data:`verify.sheet.SOLVER_RANGE`)
LENGTHS = (1.0, 25.0)


def _domain(lengths):
    top = 0.25 * min(lengths) if lengths else 0.25
    return 0.0, top, "Delta/lambda in [0, L/(4 lambda)] (Delta/L <= 0.25)"


def _runs(idx):
    """(start, stop) of the runs of equal index, each run extended by one point so that the curve is unbroken."""
    out, a = [], 0
    for j in range(1, len(idx) + 1):
        if j == len(idx) or idx[j] != idx[a]:
            out.append((a, min(j + 1, len(idx)), idx[a]))
            a = j
    return out


def _thresholds(sheet, r):
    """The envelope thresholds at L/lambda = r: [(name, parity, Delta/lambda, P)], or (None, why)."""
    import sympy as sp

    from asymptotics.thresholds import l, thresholds

    N = 2 * r
    if not (float(N).is_integer() and int(N) % 2 == 1):
        return None, f"L/lambda = {r:g} is not N/2 with N odd (the envelope's thresholds are derived for L = N pi)"
    try:
        rows = thresholds(sheet)
    except ValueError as exc:
        return None, str(exc)
    lv = 1 / sp.nsimplify(r)
    return [(b["name"], b["parity"], float(b["Delta_over_lambda"].subs(l, lv)), float(b["P"].subs(l, lv)))
            for b in rows], ""


@figure("primary", caption="the primary branch of a sheet model: P and max |h| against Delta/lambda, its stability "
                           "at fixed Delta, its singular points (the solver, two grids) and the envelope thresholds",
        x="Delta/lambda", quantities=("P", "A"), x_domain=_domain, lengths="any", max_lengths=3,
        tolerance_floor=1e-8, floor_reason="the solver's grid error at the branch's end", models=True)
def _primary(scene, quick=False, progress=False):
    from asymptotics.model import FLUID_HINGED
    from verify.bvp.collocation import newton
    from verify.bvp.primary import primary_branch, singular_points
    from verify.bvp.stability import index
    from verify.models_cmd import describe
    from verify.references.onset import onset_loads

    sheet = scene.model or FLUID_HINGED
    if not sheet.has_foundation:
        raise ValueError(f"field 'model': {sheet.name!r} has no foundation, hence no lambda; the figure 'primary' "
                         "is drawn in units of lambda")
    b = _Builder(scene, quick)
    lo, hi = scene.x_range
    for r in scene.L_over_lambda:
        if not LENGTHS[0] <= r <= LENGTHS[1]:
            raise ValueError(f"field 'L_over_lambda' for primary: each length must lie in [{LENGTHS[0]:g}, "
                             f"{LENGTHS[1]:g}] (the solver's range), got {r:g}")
    labels = {"P": (f"(a) {sheet.name}: load against displacement", r"$P$"),
              "A": (f"(b) {sheet.name}: largest deflection", r"$\max|h|/\lambda$")}
    for q in scene.quantities:
        b.panel(q, labels[q][0], r"$\Delta/\lambda$", labels[q][1], xlim=(lo, hi))
    desc = describe(sheet)
    b.notes.append(f"Model {sheet.name}: energy density {desc['energy']}; ends {desc['left']} (left), "
                   f"{desc['right']} (right).")
    for j, r in enumerate(scene.L_over_lambda):
        col = _COL[j % len(_COL)]
        Lkey = f"L/lambda = {r:g}"
        L = r * LAMBDA
        start, pts = primary_branch(sheet, L, hi * LAMBDA, b.ppw)
        sols = [p.solution() for p in pts]
        D = np.array([p.Delta for p in pts]) / LAMBDA
        P = np.array([p.P for p in pts])
        A = np.array([s.max_deflection[0] for s in sols]) / LAMBDA
        idx = [int(index(s)) for s in sols]
        ppw2 = int(math.ceil(b.ppw * 5 / 4))
        start2, pts2 = primary_branch(sheet, L, hi * LAMBDA, ppw2)
        D2 = np.array([p.Delta for p in pts2]) / LAMBDA
        # the last point both grids reach (a little inside, off where a branch may end in a fold), re-solved on
        # the finer grid
        k = int(np.flatnonzero(D <= min(D.max(), D2.max()) * (1 - 0.02))[-1])
        j2 = int(np.argmin(np.abs(D2 - D[k])))
        fine = newton(start2.g, pts2[j2].y[:-1], float(pts[k].Delta))
        err = abs(fine.P - P[k]) / abs(P[k])
        model = (f"full problem, primary branch of {sheet.name} (verify.bvp.primary.primary_branch: continuation "
                 f"in Delta, {b.ppw} nodes per wavelength, {sols[0].g.N + 1} nodes)")
        kind = f"P at Delta/lambda = {D[k]:.4g} against {ppw2} nodes per wavelength"
        if abs(D2.max() - D.max()) > 1e-3 * D.max() and min(D.max(), D2.max()) < hi:
            b.notes.append(f"{Lkey}: the branch stops at Delta/lambda = {D.max():.4g} on {b.ppw} nodes per wavelength "
                           f"({pts.stopped}) and at {D2.max():.4g} on {ppw2} ({pts2.stopped}): it is not resolved "
                           f"beyond {min(D.max(), D2.max()):.4g}, and the error is measured there.")
        for q in scene.quantities:
            y = P if q == "P" else A
            for a, z, i in _runs(idx):
                b.curve(f"{q}_primary_{r:g}_{a}", q, D[a:z], y[a:z], f"{Lkey}: primary branch, index {i}", model,
                        err, kind, "Delta/lambda", "P" if q == "P" else "max|h|/lambda", color=col,
                        ls="-" if i == 0 else "--", lw=1.8 if i == 0 else 1.3, key_colour=Lkey,
                        key_style="stable at fixed Delta (index 0)" if i == 0 else "unstable (index >= 1)")
        b.notes.append(f"{Lkey}: the branch reaches Delta/lambda = {D[-1]:.4g} ({pts.stopped}); its index along it: "
                       + ", ".join(f"{i} on [{D[a]:.4g}, {D[z - 1]:.4g}]" for a, z, i in _runs(idx)) + ".")
        on = onset_loads(sheet, L_over_lambda=repr(float(r)), count=1)[0]
        if "P" in scene.quantities:
            b.curve(f"P_onset_{r:g}", "P", [0.0], [float(on.P)], f"{Lkey}: flat state's onset load", "the "
                    f"characteristic determinant of the flat state at mpmath precision ({on.digits:.0f} digits)", None,
                    "exact", "Delta/lambda", "P", ls="none", marker="D", ms=6, color=col, mec="k", zorder=6,
                    key_colour=Lkey, key_style="onset of the flat state (exact)")
        sing = singular_points(sheet, L, hi * LAMBDA, b.ppw)
        for sp_ in sing["points"]:
            Ds, Ps = sp_["Delta"] / LAMBDA, sp_["P"]
            if not lo <= Ds <= hi:
                continue
            k = int(np.argmin(np.abs(D - Ds)))
            dig = sp_["digits"]
            for q in scene.quantities:
                yv = Ps if q == "P" else float(np.interp(Ds, D, A))
                b.curve(f"{q}_singular_{r:g}_{Ds:.6f}", q, [Ds], [yv], f"{Lkey}: {sp_['parity']} singular point",
                        f"solver's singular point (verify.bvp.primary.singular_points, {sp_['kind']}), "
                        f"{dig} grid digits", None if dig is None else 10.0 ** (-dig),
                        "two grids agree to this (relative, in Delta)", "Delta/lambda",
                        "P" if q == "P" else "max|h|/lambda", ls="none",
                        marker="s" if sp_["parity"] == "odd" else "o", mfc="none", mec=col, color=col, mew=1.5,
                        ms=8, zorder=7, key_colour=Lkey,
                        key_style=f"singular point, {'odd (lopsided)' if sp_['parity'] == 'odd' else 'even'} kernel")
            b.notes.append(f"{Lkey}: {sp_['parity']} singular point ({sp_['kind']}) at Delta/lambda = {Ds:.10g}, "
                           f"P = {Ps:.10g} ({dig} digits: two grids); index {idx[max(k - 1, 0)]} -> "
                           f"{idx[min(k + 1, len(idx) - 1)]} across it.")
        th, why = _thresholds(sheet, r)
        if th is None:
            b.notes.append(f"{Lkey}: no envelope thresholds drawn: {why}.")
            continue
        for name, parity, Dt, Pt in th:
            if not lo <= Dt <= hi or "P" not in scene.quantities:
                continue
            b.curve(f"P_threshold_{r:g}_{Dt:.6f}", "P", [Dt], [Pt], f"{Lkey}: envelope threshold, {name}",
                    "multiple scales, leading order in lambda/L (asymptotics.thresholds, this model's engine)",
                    None, "asymptotic: O((lambda/L)^2) relative", "Delta/lambda", "P", ls="none", marker="x",
                    ms=8, mew=1.8, color=col, zorder=8, key_colour=Lkey,
                    key_style="envelope threshold (multiple scales, leading order)")
    b.notes.append("Line style: stable (solid) or unstable (dashed) at fixed Delta; markers: open squares and circles "
                   "the solver's singular points (odd and even kernel), crosses the envelope theory's thresholds, "
                   "diamonds the flat state's onset load; colour: the sheet length.")
    return b.result()


_builtin_fields("primary", figure="primary", quantities=["P", "A"], x_range=[0.0, 0.55], L_over_lambda=5.5,
                tolerance=1e-6, budget_s=60, model="winkler-hinged",
                title="The primary branch of a sheet model, L/lambda = 5.5")
