"""Is the wrinkle stable up to Delta_F?  The claim behind Fig. 5 and Sec. V.

The paper restricts its envelope to even functions ("We have selected a
symmetric profile", Sec. IV A).  Without that restriction the engine's own
G_1 decides the stability of the uniform envelope H_1 = sqrt(2) under the
hinged conditions H_1'(+-tau/2) = 0: its second variation on the Neumann
modes cos(n pi (S + tau/2)/tau) is a (n pi/tau)^2 + (b - 6 c H_1^2), which
turns negative first for n = 1, an odd (lopsided, edge-ward) envelope, at
tau = tau_F/2, before the even mode n = 2 that the paper follows to tau_F.
The odd mode leaves Delta unchanged to first order (int H_1 dH = 0), so the
instability holds at fixed displacement too.

Independent evidence from the full problem: the null modes of the exact
linearised hinged problem about the exact wrinkle
(:mod:`verify.references.stability`), which share nothing with the envelope
theory, sit at eps L -> 2^(1/2) pi (odd) and 2^(3/2) pi (even).
"""

from __future__ import annotations

import math

import sympy as sp

from asymptotics import multiscale as MS

from .base import Outcome, claim, perturb

SEC = "sec_transition"
_L = sp.Symbol("L", positive=True)


def paper_wrinkles_stable():
    """Fig. 5 and Sec. V: extended wrinkles are the stable state for 0 < Delta < lambda^2/L (lambda = 2 pi)."""
    return {"stable_up_to": (2 * sp.pi) ** 2 / _L}


def corrected_wrinkles_stable():
    """Corrected: stable only up to Delta_F/4 = lambda^2/(4 L) = pi^2/L."""
    return {"stable_up_to": (2 * sp.pi) ** 2 / (4 * _L)}


def envelope_thresholds():
    """tau at which the Neumann mode n of the uniform envelope loses stability, n = 1, 2."""
    lo = MS.leading_order()
    H = sp.Function("H_1", real=True)(MS.S)
    G1 = lo.G1
    Hp = H.diff(MS.S)
    a = sp.diff(G1, Hp, 2) / 2
    H0 = sp.sqrt(2)
    x = sp.Symbol("x")
    pot = G1.subs(Hp, 0).subs(H, x)
    curv = sp.diff(pot, x, 2).subs(x, H0) / 2  # the coefficient of dH^2 in the second variation
    tau = sp.Symbol("tau", positive=True)
    out = {}
    for n in (1, 2):
        eig = a * (n * sp.pi / tau) ** 2 + curv
        out[n] = sp.solve(sp.Eq(eig, 0), tau)[0]
    return out, (a, curv)


@claim(
    "text:wrinkles-stable-below-DeltaF",
    SEC,
    "for 0 < Delta < lambda^2/L the sheet forms extended (stable) wrinkles; a fold forms beyond (Fig. 5, Sec. V)",
    kind="caption", paper=paper_wrinkles_stable, corrected=corrected_wrinkles_stable, mutation=perturb(at="stable_up_to"),
)
def _wrinkles_stable(ctx, paper):
    taus, (a, curv) = envelope_thresholds()
    L = _L
    # wrinkles: P = 2 - 2 Delta/L + ..., eps^2 = 2 - P, so Delta = tau^2/(2L) at leading order
    deltas = {n: sp.simplify(t**2 / (2 * L)) for n, t in taus.items()}
    full = {}
    for N in (21, 41):
        e_odd = ctx.null_mode(N, "odd")["eps"]
        e_even = ctx.null_mode(N, "even")["eps"]
        full[N] = {
            "epsL_odd/(2^(1/2) pi)": e_odd * N * math.pi / (math.sqrt(2) * math.pi),
            "epsL_even/(2^(3/2) pi)": e_even * N * math.pi / (2 * math.sqrt(2) * math.pi),
            "Delta_odd/Delta_even": (e_odd / e_even) ** 2,
        }
    from .sec_numerics import periodic_branch_summary

    sp7, idx7 = periodic_branch_summary(7)
    first_is_odd = (bool(taus[1] < taus[2]) and all(v["Delta_odd/Delta_even"] < 0.5 for v in full.values())
                    and list(idx7.values()) == [0, 1])
    ev = {
        "second_variation": f"{a} (n pi/tau)^2 + ({curv}) on cos(n pi (S + tau/2)/tau)",
        "tau_threshold": {f"n={n}": str(t) for n, t in taus.items()},
        "Delta_threshold": {f"n={n}": str(d) for n, d in deltas.items()},
        "full_linearised_problem": full,
        "fixed_Delta": "the odd mode has int H_1 dH dS = 0, so it is admissible at fixed Delta",
        "full_problem_index_L=3.5lambda": {"singular_points_Delta_over_lambda": sp7, "index_at_fixed_Delta": idx7},
        "bifurcating_branch": "python -m verify transitions --L-over-lambda 3.5: supercritical pitchfork, two mirror "
                              "branches of index 0 and lower energy, largest |h| near an end",
    }
    derived_limit = deltas[1] if first_is_odd else deltas[2]
    ev["stable_up_to"] = {"derived": sp.sstr(derived_limit), "printed": sp.sstr(paper["stable_up_to"])}
    if sp.simplify(derived_limit - paper["stable_up_to"]) == 0:
        return Outcome("holds-at-leading-order",
                       "the even mode is the first to go unstable" if not first_is_odd else
                       f"uniform wrinkles stable up to Delta = {deltas[1]}, where an odd envelope mode takes over", ev)
    if not first_is_odd:
        return Outcome("wrong", f"uniform wrinkles stable up to Delta = {derived_limit}", ev,
                       corrected=f"stable up to Delta = {derived_limit}")
    return Outcome(
        "wrong",
        f"uniform wrinkles lose stability at Delta = {deltas[1]} = Delta_F/4 to an odd envelope mode",
        ev,
        corrected="Within the paper's own multiple-scale theory, once envelopes of both parities are allowed, "
                  "the uniform wrinkle is unstable (at fixed load and at fixed displacement) for "
                  "Delta > pi^2/L = lambda^2/(4L) = Delta_F/4, to a lopsided envelope sin(pi S/tau) "
                  "(a fold drifting to one end); the symmetric fold of Sec. IV bifurcates only at Delta_F. "
                  "The exact periodic branch has the corresponding singular point (odd mode) at "
                  "eps L = 2^(1/2) pi (1 + O(eps^2)).",
    )
