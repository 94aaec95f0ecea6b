"""The paper's numerical statements about the full problem (Figs. 2 and 9).

Two independent routes: the singular points of the exact periodic branch
from the shooting of the linearised hinged problem
(:func:`verify.references.stability.null_mode`), and the stability index at
fixed Delta of the spectral collocation solution (:mod:`verify.bvp`) on
each side of them.  The paper says its numerical solution stays periodic up
to the wrinkle-to-fold transition; which singular point that is, and whether
the periodic branch is still stable there, is what is checked.
"""

from __future__ import annotations

import math
from functools import lru_cache

import sympy

from asymptotics.wrinkle import delta_over_L

from ..references.stability import null_mode
from .base import Outcome, claim, perturb, replace, scale

LAMBDA = 2 * math.pi
_A = sympy.Symbol("A", positive=True)  # the wrinkle amplitude of Eq. (amp-wrinkle)


def _singular_points(N):
    out = {}
    for parity in ("odd", "even"):
        nm = null_mode(N, parity)
        out[parity] = float(delta_over_L(nm["k"])) * N * math.pi / LAMBDA
    return out


def _index_at(N, Delta_over_lambda):
    from ..bvp.collocation import solve
    from ..bvp.stability import index

    L = N * math.pi
    sol = solve(L, Delta_over_lambda * LAMBDA, N=18 * N, n=N)
    return index(sol, fixed="Delta")


@lru_cache(maxsize=None)  # shared by the checks of one audit (Figs. 2, 9 and the stability claim)
def periodic_branch_summary(N):
    """Singular points (Delta/lambda by parity) and the index below and between them."""
    sp = _singular_points(N)
    lo, hi = sorted(sp.values())
    idx = {
        f"below {lo:.6f}": _index_at(N, 0.5 * lo),
        f"between {lo:.6f} and {hi:.6f}": _index_at(N, 0.5 * (lo + hi)),
    }
    return sp, idx


def _numerics_claim(N, paper):
    """The paper: its numerical solution stays periodic (and, being the solution found, stable) up to a printed value.

    ``paper`` = {"periodic_up_to": Delta/lambda where the periodic branch meets the fold,
    "stable_up_to": Delta/lambda up to which that periodic solution is the stable one}.
    """
    sp, idx = periodic_branch_summary(N)
    first = min(sp, key=sp.get)
    values = list(idx.values())
    # where the index at fixed Delta first leaves 0 (the upper singular point if it never does below it)
    stable_end = sp[first] if values[0] == 0 and values[1] >= 1 else max(sp.values())
    ev = {
        "singular_points_Delta_over_lambda": sp,
        "index_at_fixed_Delta": idx,
        "printed": paper,
        "stable_up_to_derived": stable_end,
        "route": "shooting of the linearised hinged problem (singular points); spectral collocation + "
                 "constrained second variation (index)",
    }
    # the printed values have 3-4 digits and, for Fig. 9, are the theory's lambda/L: 1 % decides
    # which singular point the paper's numerics saw; the difference itself is reported.
    rel = abs(sp["even"] - paper["periodic_up_to"]) / paper["periodic_up_to"]
    rel_stable = abs(stable_end - paper["stable_up_to"]) / paper["stable_up_to"]
    ev["even_point_vs_printed_rel_diff"] = rel
    ev["stable_end_vs_printed_rel_diff"] = rel_stable
    matches_even = rel < 1e-2
    matches_stable = rel_stable < 1e-2
    if matches_even and matches_stable and values[0] == 0:
        return Outcome("holds", f"periodic up to {sp['even']:.6f}, stable at fixed Delta up to {stable_end:.6f}", ev)
    if first == "odd" and values[0] == 0 and values[1] >= 1 and matches_even:
        return Outcome(
            "holds-with-correction",
            f"even (symmetric-fold) bifurcation at Delta/lambda = {sp['even']:.6f}; odd one at {sp['odd']:.6f}",
            ev,
            corrected=f"The periodic branch reaches its symmetric-fold bifurcation at Delta/lambda = {sp['even']:.5f} "
                      f"(the printed {paper['periodic_up_to']}), but it is unstable at fixed Delta beyond Delta/lambda = "
                      f"{sp['odd']:.5f}, where an odd mode bifurcates (index {values[0]} -> {values[1]}): a solver "
                      "that stays periodic up to the printed value follows the symmetric, already unstable, branch",
        )
    return Outcome("wrong", f"singular points {sp}", ev, corrected=f"singular points {sp}, indices {idx}")


def _printed(v):
    return {"periodic_up_to": v, "stable_up_to": v}


# The corrected statements keep the printed periodic range and add the range of stability
# at fixed Delta: up to the odd singular point, as this check finds it (evidence
# "singular_points_Delta_over_lambda": 0.0712473 for L/lambda = 3.5, 0.0454077 for 5.5),
# written to four figures like the paper's 0.2825.
_CORRECTED_35 = {"periodic_up_to": 0.2825, "stable_up_to": 0.07125}
_CORRECTED_55 = {"periodic_up_to": 0.182, "stable_up_to": 0.04541}
# 5 %: outside the 1 % within which a printed 3-4 figure value counts as matching
_MUTATION = scale(0.05, at="periodic_up_to")


@claim("text:numerics-periodic-0.2825", "sec_wrinkle", "for L/lambda = 3.5 the numerical solution is periodic up to Delta/lambda ~ 0.2825", kind="text",
       paper=lambda: _printed(0.2825), mutation=_MUTATION, corrected=_CORRECTED_35)
def _periodic_35(ctx, paper):
    return _numerics_claim(7, paper)


@claim("fig02", "sec_wrinkle", "L/lambda = 3.5: P = P_p for Delta/lambda <= 0.2825; transition at ~0.2825", kind="caption",
       paper=lambda: _printed(0.2825), mutation=_MUTATION, corrected=_CORRECTED_35)
def _fig02(ctx, paper):
    return _numerics_claim(7, paper)


@claim("text:numerics-periodic-0.182", "sec_exact_solution", "for L/lambda = 5.5 the numerical solution is periodic up to Delta/lambda = 0.182", kind="caption",
       paper=lambda: _printed(0.182), mutation=_MUTATION, corrected=_CORRECTED_55)
def _periodic_55(ctx, paper):
    return _numerics_claim(11, paper)


@claim("fig09", "sec_exact_solution", "L/lambda = 5.5: the numerical solution is periodic below Delta_F/lambda = 0.182 and coincides with Sec. III's", kind="caption",
       paper=lambda: _printed(0.182), mutation=_MUTATION, corrected=_CORRECTED_55)
def _fig09(ctx, paper):
    return _numerics_claim(11, paper)


def paper_fig06():
    """Fig. 6: the bifurcation at Delta_F/L = lambda^2/L^2, P_F = 2 - 2 Delta_F/L, A/lambda = lambda/(L pi) there."""
    import sympy as sp

    from asymptotics import fold as F

    lam, L, DF = 2 * sp.pi, F.L, sp.Symbol("Delta_F", positive=True)
    return {"Delta_F/L": lam**2 / L**2, "P_F": 2 - 2 * DF / L, "A/lambda": lam / (L * sp.pi), "_Delta_F": DF}


@claim("fig06", "sec_transition", "bifurcations at Delta/L = lambda^2/L^2 and P = 2 - 2 Delta_F/L, where A/lambda = lambda/(L pi)", kind="caption",
       paper=paper_fig06, mutation=perturb(at="A/lambda"))
def _fig06(ctx, paper):
    import sympy as sp

    from asymptotics import fold as F

    b = F.derive()
    m, L = F.m, F.L
    lam = 2 * sp.pi
    A_at = sp.simplify(b.A0.subs(m, 0))
    checks = {
        "Delta_F/L = lambda^2/L^2": sp.simplify(b.Delta_F / L - paper["Delta_F/L"]) == 0,
        "P_F = 2 - 2 Delta_F/L": sp.simplify(b.P_F - paper["P_F"].subs(paper["_Delta_F"], b.Delta_F)) == 0,
        "A/lambda = lambda/(L pi)": sp.simplify(A_at / lam - paper["A/lambda"]) == 0,
    }
    ok = all(checks.values())
    return Outcome("holds-at-leading-order" if ok else "wrong",
                   f"Delta_F = {b.Delta_F}, P_F = {b.P_F}, A0(m = 0) = {A_at}",
                   {"checks": checks, "scope": "the multiple-scale fold branch at m = 0; the full problem's symmetric "
                                               "bifurcation sits at Delta_F (1 + O(lambda^2/L^2)), see text:next-order"},
                   corrected=None if ok else str(checks))


def paper_amp_wrinkle():
    """Eq. (amp-wrinkle): Delta ~ L (A/lambda)^2, a scaling (prefactor free)."""
    import sympy as sp

    from asymptotics import periodic as PB

    return PB.model.L * (_A / (2 * sp.pi)) ** 2


@claim("amp-wrinkle", "scaling", "Delta ~ int phi^2 ~ int h'^2 ~ L (A/lambda)^2 for small wrinkles", paper=paper_amp_wrinkle,
       mutation=replace(lambda e: e * _A, why="one more power of A (a prefactor would not change a scaling)"))
def _amp_wrinkle(ctx, paper):
    import sympy as sp

    from asymptotics import periodic as PB

    b = ctx.periodic
    k = PB.k
    A = b.amplitude  # L = N pi
    ratio = sp.limit(sp.simplify((b.Delta / paper.subs(_A, A))), k, 0)
    # a scaling holds when the ratio tends to a positive constant, free of L
    ok = bool(ratio.is_positive and ratio.is_finite and PB.model.L not in ratio.free_symbols)
    return Outcome("holds" if ok else "wrong", f"Delta / (transcribed scaling) -> {ratio} as k -> 0",
                   {"prefactor": str(ratio), "route": "exact periodic branch, A = pi k/K, Delta/L = 2(1 - E/K), k -> 0"},
                   corrected=None if ok else f"ratio {ratio}")
