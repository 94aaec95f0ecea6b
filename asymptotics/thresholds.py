"""``python -m asymptotics thresholds``: the branches that bifurcate from the uniform wrinkle, in lambda/L.

For a model whose envelope ends are Neumann (hinged ends,
:func:`asymptotics.multiscale.envelope_end_conditions`) at a commensurate
length L = N pi, the amplitude equation's Neumann modes
H = H_W + d cos(n pi (S + tau/2)/tau), n = 1, 2, 3, ..., lose stability at
tau_n (:func:`asymptotics.landau.envelope_modes`): n odd is an odd envelope
(lopsided), n even an even one (n = 2 is the symmetric fold of Eq. (bcm)).
Each threshold is reported in the paper's units as a series in
``l = lambda/L``: Delta/lambda and P.

Order 1 is the leading order (the engine's G_1).  Order 2 adds the
next-order corrections: the engine's eps^6 functional gives the wrinkle's
stability threshold q^2(eps) to an envelope wavenumber q
(:func:`asymptotics.multiscale.next_order`, with its slaved harmonics and
phase mode), so that tau_n(eps) = n pi/q(eps), and the wrinkle's Delta/L(eps)
through eps^4; eps_n L = tau_n(eps_n) is solved by iteration in 1/L.

Lengths: L = 2 pi/l in the toolkit's unit lambda/(2 pi); Delta/lambda = Delta/(2 pi).
"""

from __future__ import annotations

import argparse
import json
import sys
from functools import lru_cache

import sympy as sp

from . import model
from ._cli import Option

__all__ = ["l", "thresholds", "ORDERS", "OPTIONS", "add_parser", "main"]

#: lambda/L, the small parameter of the series.
l = sp.Symbol("l", positive=True)
#: The orders the command derives: 1 (leading), 2 (with the next-order corrections).
ORDERS = (1, 2)
#: The command's ranged options (``--help``, validation, the names in error messages).
OPTIONS = (Option("--branches", "n_max", int, 3, unit="envelope modes", help="number of envelope modes n = 1..N"),)
_NAMES = {1: "lopsided (odd envelope, n = 1)", 2: "symmetric fold (even envelope, n = 2, Eq. (bcm))"}


def _name(n, parity):
    return _NAMES.get(n, f"{parity} envelope, n = {n}")


@lru_cache(maxsize=None)
def thresholds(sheet: model.SheetModel | None = None, order: int = 1, n_max: int = 3) -> list:
    """The thresholds of the Neumann envelope modes n = 1..n_max, lowest first.

    Parameters
    ----------
    sheet : SheetModel, optional
        The model (default the paper's); its envelope ends must be Neumann.
    order : int
        1 (leading order) or 2 (with the next-order corrections: the eps^6
        functional the engine expands for the model, :func:`asymptotics.multiscale.next_order`).
    n_max : int
        Highest mode number, at least 3 (the odd envelope, the symmetric fold and the next).

    Returns
    -------
    list of dict
        ``name``, ``n``, ``envelope`` (SymPy expression), ``parity``,
        ``Delta_over_lambda`` and ``P`` (series in :data:`l`), ``order``.

    Examples
    --------
    >>> from asymptotics.thresholds import thresholds
    >>> [(t["parity"], t["Delta_over_lambda"], t["P"]) for t in thresholds()][:2]
    [('odd', l/4, 2 - l**2/2), ('even', l, 2 - 2*l**2)]
    """
    from . import landau, multiscale

    sheet = model.FLUID_HINGED if sheet is None else sheet
    if order not in ORDERS:
        raise ValueError(f"order must be one of {ORDERS}, got {order!r}")
    OPTIONS[0].check(n_max)
    modes = landau.envelope_modes(n_max, sheet)
    Lsym = model.L
    L_of_l = 2 * sp.pi / l
    PW = modes["P_W"]
    if order == 2:
        no = multiscale.next_order(sheet=sheet)
        eps = multiscale.eps
        q2 = no.threshold_q2
    out = []
    for n, md in sorted(modes["modes"].items()):
        if order == 1:
            Delta = md["Delta_n"]
            P = PW - (md["tau_n"] / Lsym) ** 2
        else:
            tau_n = sp.expand(sp.series(n * sp.pi / sp.sqrt(q2), eps, 0, 3).removeO())
            t0, t2 = tau_n.coeff(eps, 0), tau_n.coeff(eps, 2)
            if sp.simplify(t0 - md["tau_n"]) != 0:
                raise ArithmeticError(f"mode {n}: next order's leading tau {t0} differs from the envelope's {md['tau_n']}")
            e_n = t0 / Lsym + t2 * t0**2 / Lsym**3
            P = sp.expand(sp.series(PW - e_n**2, Lsym, sp.oo, 5).removeO())
            Delta = sp.expand(sp.series(Lsym * no.delta_per_length.subs(eps, e_n), Lsym, sp.oo, 4).removeO())
        D_l = sp.expand(sp.simplify((Delta / (2 * sp.pi)).subs(Lsym, L_of_l)))
        P_l = sp.expand(sp.simplify(P.subs(Lsym, L_of_l)))
        out.append({
            "name": _name(n, md["parity"]),
            "n": n,
            "envelope": sp.sympify(modes["H_W"]) + sp.Symbol("d") * md["mode"],
            "parity": md["parity"],
            "Delta_over_lambda": D_l,
            "P": P_l,
            "order": order,
        })
    out.sort(key=lambda t: float(t["Delta_over_lambda"].subs(l, sp.Rational(1, 100))))
    return out


def to_json(rows, sheet) -> dict:
    """The command's JSON: every SymPy value as a string."""
    return {
        "model": sheet.name,
        "units": {"Delta_over_lambda": "Delta/lambda", "P": "P in units of (B rho g)^(1/2)", "l": "lambda/L",
                  "envelope": "H(S), S = eps s, tau = eps L; d the mode's amplitude"},
        "length": "L = N pi (N odd), i.e. L/lambda = N/2",
        "branches": [{k: (str(v) if isinstance(v, sp.Basic) else v) for k, v in r.items()} for r in rows],
    }


def add_parser(sub):
    """Register ``thresholds`` on an argparse subparsers object."""
    p = sub.add_parser("thresholds", help="thresholds of the branches bifurcating from the wrinkles, in lambda/L",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    return _arguments(p)


def _arguments(p):
    p.add_argument("--order", type=int, default=1, choices=ORDERS,
                   help="1: leading order; 2: with the next-order corrections (default 1)")
    p.add_argument("--model", default="fluid-hinged",
                   help="a built-in model (fluid-hinged, winkler-hinged; hinged ends) or a model file .toml "
                        "(default fluid-hinged)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="set a model parameter (repeatable)")
    OPTIONS[0].add_to(p, 3)
    p.add_argument("--json", action="store_true", help="print JSON")
    return p


def main(args) -> int:
    from . import model_text

    sheet = model_text.resolve(args.model, model_text.parse_params(args.param))
    rows = thresholds(sheet, args.order, args.n_max)
    data = to_json(rows, sheet)
    if args.json:
        print(json.dumps(data, indent=2))
        return 0
    print(f"model {sheet.name}: branches bifurcating from the uniform wrinkle at L = N pi "
          f"(l = lambda/L, Delta in units of lambda, P of (B rho g)^(1/2); order {args.order})")
    for r in data["branches"]:
        print(f"  {r['name']}: Delta/lambda = {r['Delta_over_lambda']},  P = {r['P']}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    from ._cli import run

    parser = _arguments(argparse.ArgumentParser(prog="python -m asymptotics.thresholds", description=__doc__,
                                                formatter_class=argparse.RawDescriptionHelpFormatter))
    sys.exit(run(parser.prog, main, parser.parse_args(), OPTIONS))
