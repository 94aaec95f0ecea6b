"""Claims decided by the exact singular points of the periodic branch (Appendix B's rates).

The paper's Delta_F = 4 pi^2/L and P_F = 2 - 8 pi^2/L^2 (Eqs. Deltacc, Pcc)
approximate the symmetric-fold bifurcation of the periodic branch.  That
point is known here exactly: the first even-envelope singular point at fixed
Delta of the exact wrinkle (:func:`verify.references.singular.singular_points`,
mpmath at 30 digits certified against 45).  Appendix B estimates the error of
Delta_F and P_F by delta_Delta, delta_P (distances of (Delta_F, P_F) from the
branch) and concludes that they converge as L^-2 and L^-4; the exact points
decide the rates directly, from the actual relative errors
e_Delta = (Delta_exact - Delta_F)/Delta_exact and e_P = (P_exact - P_F)/P_exact.
"""

from __future__ import annotations

from functools import lru_cache

import mpmath

from ..references.singular import singular_points
from .base import Outcome, claim, scale

SEC = "sec_acc_df_pf"
#: Lengths L = N pi used by the audit: spread over the sweep's N = 5..41, few enough for ~10 s.
AUDIT_N = (9, 17, 25, 33, 41)


@lru_cache(maxsize=None)
def exact_fold_point(N: int) -> dict:
    """The first even-envelope singular point for L = N pi: k, Delta, P (mpf strings) and its digits."""
    res = singular_points(N / 2, 0.2, first_only=True, envelopes=("even",))
    p = res.first("even")
    if p is None:
        raise ArithmeticError(f"no even-envelope singular point below Delta/L = 0.2 for N = {N}")
    return {"k": p.k, "Delta_over_L": p.Delta_over_L, "P": p.P, "digits": p.digits, "parity": p.parity}


def relative_errors(N: int) -> dict:
    """e_Delta, e_P of the paper's Delta_F, P_F at L = N pi (mpf, 40 digits)."""
    pt = exact_fold_point(N)
    with mpmath.workdps(40):
        L = N * mpmath.pi
        D = mpmath.mpf(pt["Delta_over_L"]) * L
        P = mpmath.mpf(pt["P"])
        DF, PF = 4 * mpmath.pi**2 / L, 2 - 8 * mpmath.pi**2 / L**2
        return {"e_Delta": (D - DF) / D, "e_P": (P - PF) / P}


def _exponents(Ns, key):
    errs = {N: relative_errors(N)[key] for N in Ns}
    with mpmath.workdps(30):
        return [(b, float(-mpmath.log(abs(errs[b] / errs[a])) / mpmath.log(mpmath.mpf(b) / a))) for a, b in zip(Ns, Ns[1:])], errs


def paper_appB_rates():
    """The printed rates: Delta_F converges as L^-2, P_F as L^-4 (exponents of the relative errors)."""
    return {"rate_Delta": 2, "rate_P": 4}


@claim("text:appB-rates", SEC, "Delta_F and P_F converge to the exact values as L^-2 and L^-4", kind="text",
       paper=paper_appB_rates, mutation=scale(0.25, at="rate_P"))
def _appB_rates(ctx, paper):
    from asymptotics import appendix_b as AB

    exD, errD = _exponents(AUDIT_N, "e_Delta")
    exP, errP = _exponents(AUDIT_N, "e_P")
    rows = {}
    with mpmath.workdps(30):
        for N in AUDIT_N:
            y = mpmath.mpf(2) / N  # lambda/L
            rows[f"L/lambda={N / 2:g}"] = {
                "e_Delta": mpmath.nstr(errD[N], 12), "e_P": mpmath.nstr(errP[N], 12),
                "e_Delta/(lambda/L)^2": float(errD[N] / y**2), "e_P/(lambda/L)^4": float(errP[N] / y**4),
                "digits_of_exact_point": exact_fold_point(N)["digits"],
            }
    lead = AB.delta_series_in_y(2)
    # the local exponents approach the rate with an O((lambda/L)^2) correction: at N = 33 -> 41 (y ~ 0.05)
    # that is ~ 1e-2 (measured 7e-4 for Delta, 5e-3 for P); 0.05 separates rate 2 from 1.9 or 2.1 clearly
    last_D, last_P = exD[-1][1], exP[-1][1]
    rD, rP = paper["rate_Delta"], paper["rate_P"]
    approach = abs(exD[-1][1] - rD) < abs(exD[0][1] - rD) and abs(exP[-1][1] - rP) < abs(exP[0][1] - rP)
    ok = abs(last_D - rD) < 0.05 and abs(last_P - rP) < 0.05 and approach
    cD = rows[f"L/lambda={AUDIT_N[-1] / 2:g}"]["e_Delta/(lambda/L)^2"]
    cP = rows[f"L/lambda={AUDIT_N[-1] / 2:g}"]["e_P/(lambda/L)^4"]
    ev = {
        "route": "exact singular points of the periodic branch at fixed Delta (the symmetric-fold, even-envelope mode), "
                 "mpmath 30 digits certified against 45; relative errors of Eqs. (Deltacc), (Pcc) against them",
        "errors": rows,
        "local_exponents_-dln|e|/dlnL": {"e_Delta": exD, "e_P": exP},
        "approaching_the_rate": approach,
        "Appendix_B_estimates": {"delta_Delta": str(lead["delta_Delta"]), "delta_P": str(lead["delta_P"])},
        "coefficients_vs_estimates": (
            f"e_Delta ~ {cD:.4f} (lambda/L)^2 against delta_Delta = 3/4 (lambda/L)^2: the rate holds but the estimate "
            f"is {abs(0.75 / cD):.1f} times too large and of the opposite sign (the exact point lies below Delta_F); "
            f"e_P ~ {cP:.4f} (lambda/L)^4 against delta_P = 3/4 (lambda/L)^4"),
        "next_order": "the exact points fit Delta L/lambda^2 = 1 - (lambda/L)^2/8 + (lambda/L)^4/32 + ... and "
                      "P = 2 - 8 pi^2/L^2 + 28 pi^4/L^4 + ..., the engine's next order (python -m verify singular-sweep)",
        "scope": "'exact values' read as the symmetric-fold bifurcation the paper follows; the first instability of "
                 "the periodic branch at fixed Delta is the odd-envelope point at Delta_F/4 (1 + O(lambda^2/L^2)), "
                 "to which Delta_F does not converge at all (text:wrinkles-stable-below-DeltaF)",
    }
    if ok:
        return Outcome("holds", f"local exponents {last_D:.4f} (Delta_F) and {last_P:.4f} (P_F) at L/lambda = "
                                f"{AUDIT_N[-2] / 2:g}..{AUDIT_N[-1] / 2:g}", ev)
    return Outcome("wrong", f"local exponents {last_D:.4f} and {last_P:.4f}", ev,
                   corrected=f"Delta_F and P_F converge as L^-{last_D:.2f} and L^-{last_P:.2f}")


def paper_appB_deltas_measure_error():
    """Appendix B: "delta_Delta and delta_P are thus a measure of the error introduced" — read as the leading
    coefficients of the relative errors of Delta_F and P_F in (lambda/L)^2 and (lambda/L)^4, which Eq.
    (deltaDP-asymp) gives as 3/4 and 3/4."""
    return {"e_Delta_coeff": 0.75, "e_P_coeff": 0.75}


def corrected_appB_deltas_measure_error():
    """Corrected: the relative errors against the exact symmetric-fold point are -(1/8)(lambda/L)^2 and
    +(7/8)(lambda/L)^4 (the rates of delta_Delta, delta_P, but not their coefficients)."""
    return {"e_Delta_coeff": -0.125, "e_P_coeff": 0.875}


def _error_coefficients(Ns=AUDIT_N[-2:]):
    """Leading coefficients of e_Delta/y^2 and e_P/y^4, Richardson-extrapolated in y^2 from two lengths."""
    a, b = Ns
    ya, yb = 2.0 / a, 2.0 / b  # y = lambda/L for L = N pi
    ea, eb = relative_errors(a), relative_errors(b)
    out = {}
    for key, p in (("e_Delta", 2), ("e_P", 4)):
        ca, cb = float(ea[key]) / ya**p, float(eb[key]) / yb**p
        # c(y) = c0 + c1 y^2 + ...: eliminate c1
        out[key + "_coeff"] = (cb * ya**2 - ca * yb**2) / (ya**2 - yb**2)
        out[key + "_raw"] = {f"N={a}": ca, f"N={b}": cb}
    return out


@claim("text:appB-deltas-measure-error", SEC,
       "delta_Delta and delta_P (Eq. deltaDP-asymp: 3 lambda^2/(4 L^2), 3 lambda^4/(4 L^4)) are a measure of the "
       "error of Delta_F and P_F", kind="text", paper=paper_appB_deltas_measure_error,
       corrected=corrected_appB_deltas_measure_error, mutation=scale(0.25, at="e_P_coeff"))
def _appB_deltas(ctx, paper):
    c = _error_coefficients()
    # the extrapolated coefficients carry an O(y^4) ~ 6e-6 remainder at N = 33, 41: 2 % separates 7/8 from 3/4
    # (and -1/8 from 3/4) by far while no rounding of a printed coefficient can miss it
    match = {k: abs(c[k] - paper[k]) <= 0.02 * abs(paper[k]) for k in ("e_Delta_coeff", "e_P_coeff")}
    ev = {"route": "relative errors of Eqs. (Deltacc), (Pcc) against the exact symmetric-fold singular point "
                   "(text:appB-rates), divided by (lambda/L)^2 and (lambda/L)^4 and extrapolated in (lambda/L)^2 "
                   f"from N = {AUDIT_N[-2]}, {AUDIT_N[-1]}",
          "derived": {k: c[k] for k in ("e_Delta_coeff", "e_P_coeff")},
          "raw": {k: c[k] for k in ("e_Delta_raw", "e_P_raw")}, "paper": paper, "match": match,
          "reading": "delta_Delta, delta_P are distances of (Delta_F, P_F) from the periodic branch; they share the "
                     "errors' rates (text:appB-rates) but not their size or sign"}
    derived = f"e_Delta = {c['e_Delta_coeff']:+.6f} (lambda/L)^2, e_P = {c['e_P_coeff']:+.6f} (lambda/L)^4"
    if all(match.values()):
        return Outcome("holds", derived, ev)
    return Outcome("holds-with-correction", derived, ev,
                   corrected="delta_Delta and delta_P measure the rates of convergence (L^-2, L^-4) but not the errors: "
                             f"the relative errors are {c['e_Delta_coeff']:+.4f} (lambda/L)^2 (not +3/4: six times "
                             f"smaller and of the opposite sign) and {c['e_P_coeff']:+.4f} (lambda/L)^4 (not 3/4)")
