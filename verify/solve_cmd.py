"""``python -m verify solve``: the state on the primary branch of a sheet at one displacement.

The primary branch is the branch born first from the flat state, followed by
continuation in Delta (:meth:`verify.sheet.Sheet.solve`).  Lengths are given
over lambda (``--L-over-lambda``, ``--Delta-over-lambda``) or in the model's
length unit (``--L``, ``--Delta``: lambda/(2 pi) for a sheet on a foundation).
"""

from __future__ import annotations

import json
import math

from asymptotics._cli import Option

__all__ = ["add_parser", "main", "solve", "OPTIONS"]

OPTIONS = (
    Option("--L-over-lambda", "L_over_lambda", float, 1.0, 25.0, unit="the wavelength lambda",
           help="sheet length L/lambda"),
    Option("--L", "L", float, 2 * math.pi, 50 * math.pi, unit="the model's length unit lambda/(2 pi)",
           help="sheet length L"),
    Option("--Delta-over-lambda", "Delta_over_lambda", float, 0.0, None, lo_open=True, unit="lambda",
           help="imposed displacement Delta/lambda (below the length)"),
    Option("--Delta", "Delta", float, 0.0, None, lo_open=True, unit="the model's length unit",
           help="imposed displacement Delta (below the length)"),
)


def solve(sheet, L_over_lambda: float, Delta_over_lambda: float) -> dict:
    """The command's result for one state (keys of the JSON output)."""
    from .models_cmd import describe
    from .sheet import Sheet

    st = Sheet(L_over_lambda, model=sheet).solve(Delta_over_lambda)
    return {
        "model": describe(sheet),
        "L_over_lambda": L_over_lambda,
        "Delta_over_lambda": Delta_over_lambda,
        "P": float(st.P),
        "energy": float(st.energy),
        "index": int(st.index),
        "max_abs_h": float(st.max_deflection_over_lambda),
        "s_of_max_deflection": float(st.s_of_max_deflection_over_lambda),
        "ends": {side: {"phi": float(v["phi"]), "h": float(v["h_over_lambda"])} for side, v in st.ends.items()},
        "mode_n": st.n,
        "nodes": st.nodes,
        "units": {"lengths": "over lambda (max_abs_h, s_of_max_deflection from the centre, ends.h)",
                  "P": "(B rho g)^(1/2)", "energy": "(B rho g)^(1/2) lambda (so that P = dE/dDelta)",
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
    X = args.L_over_lambda if args.L_over_lambda is not None else args.L / (2 * math.pi)
    D = args.Delta_over_lambda if args.Delta_over_lambda is not None else args.Delta / (2 * math.pi)
    res = solve(sheet, X, D)
    if args.json:
        print(json.dumps(res, indent=2))
        return 0
    print(f"model {sheet.name}, L/lambda = {X:g}, Delta/lambda = {D:g} (primary branch, mode n = {res['mode_n']}, "
          f"{res['nodes']} nodes)")
    print(f"  P = {res['P']:.12g}  (units of (B rho g)^(1/2))")
    print(f"  energy = {res['energy']:.12g}  ((B rho g)^(1/2) lambda)")
    print(f"  index at fixed Delta = {res['index']}  (0: stable)")
    print(f"  max |h|/lambda = {res['max_abs_h']:.6g} at s/lambda = {res['s_of_max_deflection']:+.4f}")
    return 0
