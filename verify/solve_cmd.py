"""``python -m verify solve``: the state on the primary branch of a sheet at one displacement.

The primary branch is the branch born first from the flat state, followed by
continuation in Delta (:mod:`verify.bvp.primary`; on a foundation through
:meth:`verify.sheet.Sheet.solve`, in the paper's units).  Any model the solver takes
(energy phi'^2/2 + V(phi, h); hinged, clamped or free ends): its equations
are generated from the model (:mod:`verify.bvp.kernels`).
Lengths are given over lambda (``--L-over-lambda``, ``--Delta-over-lambda``)
or in the model's length unit (``--L``, ``--Delta``: lambda/(2 pi) for a sheet
on a foundation; a sheet without one, the elastica, has no lambda: give
``--L`` and ``--Delta``, whose unit is then arbitrary, P in B per unit squared).
"""

from __future__ import annotations

import json
import math

from asymptotics._cli import Option

__all__ = ["add_parser", "main", "solve", "OPTIONS"]

OPTIONS = (
    Option("--L-over-lambda", "L_over_lambda", float, 1.0, 25.0, unit="the wavelength lambda",
           help="sheet length L/lambda"),
    Option("--L", "L", float, 0.0, None, lo_open=True,
           unit="the model's length unit: lambda/(2 pi) on a foundation (then in [2 pi, 50 pi]), any without one",
           help="sheet length L"),
    Option("--Delta-over-lambda", "Delta_over_lambda", float, 0.0, None, lo_open=True, unit="lambda",
           help="imposed displacement Delta/lambda (below the length)"),
    Option("--Delta", "Delta", float, 0.0, None, lo_open=True, unit="the model's length unit",
           help="imposed displacement Delta (below the length)"),
)
#: --L on a foundation: the range of --L-over-lambda in the model's unit lambda/(2 pi)
L_ON_FOUNDATION = Option("--L", "L", float, 2 * math.pi, 50 * math.pi)


def solve(sheet, L_over_lambda: float, Delta_over_lambda: float) -> dict:
    """The command's result for one state of a sheet on a foundation (keys of the JSON output).

    Through :meth:`verify.sheet.Sheet.solve`, for every model on a foundation.
    """
    from .models_cmd import describe
    from .sheet import Sheet

    st = Sheet(L_over_lambda, model=sheet).solve(Delta_over_lambda)
    out = {
        "model": describe(sheet),
        "L_over_lambda": L_over_lambda,
        "Delta_over_lambda": Delta_over_lambda,
        "P": float(st.P),
        "energy": float(st.energy),
        "index": int(st.index),
        "max_abs_h": float(st.max_deflection_over_lambda),
        "s_of_max_deflection": float(st.s_of_max_deflection_over_lambda),
        "ends": {side: {"phi": float(v["phi"]), "h": float(v["h_over_lambda"])} for side, v in st.ends.items()},
        "branch": st.branch,
        **({"mode_n": st.n} if st.n is not None else {}),
        "nodes": st.nodes,
        "units": {"lengths": "over lambda (max_abs_h, s_of_max_deflection from the centre, ends.h)",
                  "P": "(B rho g)^(1/2)", "energy": "(B rho g)^(1/2) lambda (so that P = dE/dDelta)",
                  "index": "negative eigenvalues of the second variation at fixed Delta (0: stable)"},
    }
    return out


def solve_in_units(sheet, L: float, Delta: float) -> dict:
    """The command's result for a model without a foundation (the elastica): L and Delta in one unit of length."""
    from verify.bvp.primary import primary_state
    from verify.bvp.stability import index

    from .models_cmd import describe

    if sheet.has_foundation:
        raise ValueError(f"model {sheet.name!r} has a foundation: give its lengths over lambda (solve)")
    sol = primary_state(sheet, L, Delta)
    hmax, s_at = sol.max_deflection
    return {
        "model": describe(sheet),
        "L": L,
        "Delta": Delta,
        "P": float(sol.P),
        "energy": float(sol.energy),
        "index": int(index(sol)),
        "max_abs_h": float(hmax),
        "s_of_max_deflection": float(s_at),
        # the grid runs from s = +L/2 (first node) down to s = -L/2 (last node)
        "ends": {side: {"phi": float(sol.phi[j]), "h": float(sol.h[j])} for side, j in (("left", -1), ("right", 0))},
        "branch": "primary",
        "nodes": int(sol.g.N + 1),
        "units": {"lengths": "the unit of --L (max_abs_h, s_of_max_deflection from the centre, ends.h)",
                  "P": "B / unit^2", "energy": "B / unit (so that P = dE/dDelta)",
                  "index": "negative eigenvalues of the second variation at fixed Delta (0: stable)"},
    }


def add_parser(sub):
    p = sub.add_parser("solve", help="the state on the primary branch at one displacement (the solver)",
                       description=__doc__)
    p.add_argument("--model", default="fluid-hinged", help="a built-in model or a .toml file (default fluid-hinged)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE", help="set a model parameter")
    Lg = p.add_mutually_exclusive_group(required=True)
    Dg = p.add_mutually_exclusive_group(required=True)
    for o, grp in zip(OPTIONS, (Lg, Lg, Dg, Dg)):
        o.add_to(grp, None, default_text="none")
    p.add_argument("--json", action="store_true", help="print JSON")
    return p


def main(args) -> int:
    from asymptotics import model_text

    sheet = model_text.resolve(args.model, model_text.parse_params(args.param))
    if not sheet.has_foundation:
        if args.L_over_lambda is not None or args.Delta_over_lambda is not None:
            raise ValueError(f"model {sheet.name!r} has no foundation, hence no lambda: give --L and --Delta "
                             "(in any one unit of length)")
        res = solve_in_units(sheet, args.L, args.Delta)
        if args.json:
            print(json.dumps(res, indent=2))
            return 0
        print(f"model {sheet.name}, L = {args.L:g}, Delta = {args.Delta:g} (primary branch, {res['nodes']} nodes)")
        print(f"  P = {res['P']:.12g}  (units of B / L-unit^2)")
        print(f"  energy = {res['energy']:.12g}  (B / L-unit)")
        print(f"  index at fixed Delta = {res['index']}  (0: stable)")
        print(f"  max |h| = {res['max_abs_h']:.6g} at s = {res['s_of_max_deflection']:+.4f}")
        return 0
    if args.L is not None:
        L_ON_FOUNDATION.check(args.L, "--L")
    X = args.L_over_lambda if args.L_over_lambda is not None else args.L / (2 * math.pi)
    D = args.Delta_over_lambda if args.Delta_over_lambda is not None else args.Delta / (2 * math.pi)
    res = solve(sheet, X, D)
    if args.json:
        print(json.dumps(res, indent=2))
        return 0
    mode = f"mode n = {res['mode_n']}, " if "mode_n" in res else ""
    print(f"model {sheet.name}, L/lambda = {X:g}, Delta/lambda = {D:g} (primary branch, {mode}"
          f"{res['nodes']} nodes)")
    print(f"  P = {res['P']:.12g}  (units of (B rho g)^(1/2))")
    print(f"  energy = {res['energy']:.12g}  ((B rho g)^(1/2) lambda)")
    print(f"  index at fixed Delta = {res['index']}  (0: stable)")
    print(f"  max |h|/lambda = {res['max_abs_h']:.6g} at s/lambda = {res['s_of_max_deflection']:+.4f}")
    return 0
