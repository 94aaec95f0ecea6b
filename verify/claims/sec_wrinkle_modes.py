"""Claims of Sec. III B on the choice of mode n and the range of the periodic branch.

The threshold k* at which the modes n = N and n = N - 1 have equal load is
solved at 40 digits with mpmath's own K (independent of the float64 code);
its leading-order asymptotics is derived symbolically from the derived load
P = q^2 + (1 - 2k^2)/q^2 of :mod:`asymptotics.periodic`.  The transition
Delta_F used for comparisons is the paper's own theoretical value 4 pi^2/L
(the exact transition of the full problem belongs to the boundary-value
solver).
"""

from __future__ import annotations

import mpmath
import sympy as sp

from asymptotics import periodic as PB
from asymptotics.jacobi import K

from .base import Outcome, claim, negate, perturb, relation_holds, scale

SEC = "sec_pressure_period"
_k = PB.k
_L = sp.Symbol("L", positive=True)


# --- transcriptions ---------------------------------------------------------------
def paper_kstar():
    """Text of Sec. III B: Delta(k*)/L ~ (k*)^2 = 2 pi/(3 L)."""
    return 2 * sp.pi / (3 * _L)


def paper_n_equals_N():
    """Text of Sec. III B: for L >= 3 lambda, Delta(k*) >= Delta_F (so n = N up to the transition)."""
    return {"L/lambda_from": 3, "assertion": ("Delta(k*)", ">=", "Delta_F")}


def paper_k_below():
    """Text of Sec. III B: for L >= 3 lambda the relevant k are below 1/3."""
    return {"L/lambda_from": 3, "assertion": ("k at Delta_F", "<", sp.Rational(1, 3))}


def paper_delta_below():
    """Text of Sec. III B: Delta/L <= 1/9 ~ 0.11 on the periodic branch (L >= 3 lambda)."""
    return {"bound": sp.Rational(1, 9), "decimal": 0.11}


def paper_deltaF_35():
    """Text of Sec. III: Delta_F/lambda = 0.2857 at L/lambda = 3.5."""
    return {"L/lambda": 3.5, "Delta_F/lambda": 0.2857}


def _load_mp(k, L, n):
    q = 2 * n * mpmath.ellipk(k**2) / L
    return q**2 + (1 - 2 * k**2) / q**2


def _delta_over_L_mp(k):
    m = k**2
    return 2 * (1 - mpmath.ellipe(m) / mpmath.ellipk(m))


def kstar(N: int):
    """k* with P_N(k*) = P_{N-1}(k*) for L = N pi, at the ambient mpmath precision."""
    L = N * mpmath.pi
    f = lambda k: _load_mp(k, L, N) - _load_mp(k, L, N - 1)  # noqa: E731
    guess = mpmath.sqrt(mpmath.mpf(2) / (3 * N))
    return mpmath.findroot(f, guess)


def kstar_leading_order():
    """Leading order of k*^2 in 1/N, derived from the symbolic load (L = N pi)."""
    b = PB.derive()
    N, x = sp.symbols("N x", positive=True)  # x = k^2
    qN = 2 * K(_k**2) / sp.pi  # q for n = N, L = N pi
    P_n = lambda qq: b.P.subs(PB.q, qq)  # noqa: E731
    diff = P_n(qN) - P_n(qN * (N - 1) / N)
    # k*^2 = c / N + O(1/N^2): substitute x = c/N and expand in 1/N.
    c, eps = sp.symbols("c epsilon", positive=True)
    expr = diff.subs(_k, sp.sqrt(c * eps)).subs(N, 1 / eps)
    lead = sp.series(expr, eps, 0, 3).removeO()
    coeff = sp.expand(lead).coeff(eps, 2)
    sols = [s for s in sp.solve(sp.Eq(coeff, 0), c) if s.is_positive]
    return sols[0]


@claim("text:kstar", SEC, "Delta(k*)/L ~ (k*)^2 = 2 pi/(3L) = lambda/(3L)", kind="text", paper=paper_kstar,
       mutation=perturb())
def _kstar(ctx, paper):
    c = kstar_leading_order()  # k*^2 ~ c/N = c pi / L
    printed = sp.lambdify(_L, paper, "mpmath")
    rows = {}
    with mpmath.workdps(40):
        for N in (7, 11, 21, 41, 101):
            ks = kstar(N)
            L = N * mpmath.pi
            rows[N] = {
                "k*^2": float(ks**2),
                "Delta(k*)/L": float(_delta_over_L_mp(ks)),
                "printed": float(printed(L)),
                "rel_diff": float(_delta_over_L_mp(ks) / printed(L) - 1),
            }
    ok = sp.simplify(c * sp.pi / _L - paper) == 0
    rel = [abs(r["rel_diff"]) for r in rows.values()]
    shrinking = all(a > b for a, b in zip(rel, rel[1:]))
    return Outcome(
        "holds-at-leading-order" if ok and shrinking else "wrong",
        f"k*^2 = ({c})/N + O(1/N^2) = ({c}) pi/L + ..., L = N pi",
        {"leading_coefficient": str(c), "by_N_40_digits": rows, "relative_error_falls_with_N": shrinking},
        corrected=None if ok and shrinking else f"k*^2 ~ {c}/N",
    )


@claim("text:n-equals-N", SEC, "for L >= 3 lambda the optimal n is always N (L = N pi), i.e. Delta(k*) >= Delta_F", kind="text",
       paper=paper_n_equals_N, mutation=negate(at="assertion"))
def _n_equals_N(ctx, paper):
    _, rel, _ = paper["assertion"]
    rows = {}
    with mpmath.workdps(30):
        for N in range(4, 15):
            L = N * mpmath.pi
            ks = kstar(N)
            D_star = _delta_over_L_mp(ks) * L
            D_F = 4 * mpmath.pi**2 / L
            rows[N] = {"L/lambda": N / 2, "Delta(k*)": float(D_star), "Delta_F": float(D_F),
                       "n=N up to Delta_F": bool(relation_holds(D_star, rel, D_F))}
    holding = [N for N, r in rows.items() if all(rows[M]["n=N up to Delta_F"] for M in rows if M >= N)]
    first = min(holding) if holding else None
    ok = first is not None and first / 2 <= paper["L/lambda_from"]
    return Outcome(
        "holds" if ok else "wrong",
        f"Delta(k*) {rel} Delta_F = 4 pi^2/L for every L/lambda >= {None if first is None else first / 2} among N = 4..14",
        {"by_N": rows, "note": "Delta_F is the theory's 4 pi^2/L; the exact transition needs the boundary-value solver"},
        corrected=None if ok else f"n = N holds only for L/lambda >= {None if first is None else first / 2}",
    )


@claim("text:k-below-1/3", SEC, "for L >= 3 lambda the relevant k are below 1/3", kind="text",
       paper=paper_k_below, mutation=negate(at="assertion"))
def _k_below(ctx, paper):
    _, rel, bound = paper["assertion"]
    with mpmath.workdps(30):
        # At the shortest length the periodic branch reaches furthest: Delta_F/L = (lambda/L)^2.
        target = 1 / mpmath.mpf(paper["L/lambda_from"]) ** 2
        m = mpmath.findroot(lambda m: _delta_over_L_mp(mpmath.sqrt(m)) - target, target)
        k_end = mpmath.sqrt(m)
        bound_mp = mpmath.mpf(sp.Rational(bound).p) / sp.Rational(bound).q
    ok = bool(relation_holds(k_end, rel, bound_mp))
    return Outcome("holds" if ok else "wrong", f"k at Delta/L = {mpmath.nstr(target, 6)}: {mpmath.nstr(k_end, 12)}",
                   {"k_end": float(k_end), "margin_below_bound": float(bound_mp - k_end)},
                   corrected=None if ok else f"k reaches {k_end}")


@claim("text:DeltaL-below-1/9", SEC, "the maximum relative compression on the periodic branch is Delta/L <= 1/9 ~ 0.11", kind="text",
       paper=paper_delta_below, mutation=perturb(at="bound"))
def _delta_below(ctx, paper):
    lam, L = sp.symbols("lambda L", positive=True)
    worst = (lam**2 / L**2).subs(L, 3 * lam)
    # 0.11 is 1/9 to two decimals: it must round to it
    ok = worst == paper["bound"] and abs(float(worst) - paper["decimal"]) < 0.005
    return Outcome("holds" if ok else "wrong", f"Delta_F/L = lambda^2/L^2 <= {worst} for L >= 3 lambda",
                   {"value": float(worst)}, corrected=None if ok else str(worst))


@claim("text:DeltaF-L3.5", "sec_wrinkle", "Delta_F/lambda = 0.2857 for L/lambda = 3.5 (from Delta_F = lambda^2/L)", kind="text",
       paper=paper_deltaF_35, mutation=scale(1e-2, at="Delta_F/lambda"))
def _deltaF_35(ctx, paper):
    v = 1 / sp.nsimplify(paper["L/lambda"])  # Delta_F/lambda = lambda/L
    # printed to four decimals: it must round to the exact value
    ok = abs(float(v) - paper["Delta_F/lambda"]) < 5e-5
    return Outcome("holds" if ok else "wrong", f"lambda/L = {v} = {float(v):.6f}",
                   {"note": "arithmetic of Delta_F = lambda^2/L; whether the full problem's transition is there is "
                            "text:numerics-periodic-0.2825 (boundary-value solver)"},
                   corrected=None if ok else f"{float(v)}")
