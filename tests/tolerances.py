"""The one tolerance table of the test suite.

Keyed by (quantity, regime, backend); each entry is ``(rtol, atol, reason)``.
The float64 default scales with the dtype's epsilon (SciPy's FuncData uses
``rtol = 5*eps``).  A test asks ``tol(quantity, regime, backend)`` and never
writes a bare number.
"""

from __future__ import annotations

import numpy as np

EPS = float(np.finfo(np.float64).eps)

TOLERANCES: dict[tuple[str, str, str], tuple[float, float, str]] = {
    ("default", "default", "float64"): (5 * EPS, 0.0, "SciPy FuncData default: 5 eps"),
    # Symbolic identities checked numerically at 30 digits: the only error is
    # mpmath's own rounding (a few ulp at 30 digits), so 1e-25 leaves 5 digits of margin.
    ("default", "default", "mpmath30"): (1e-25, 1e-25, "30-digit evaluation, 5 digits margin"),
    # --- float64 numeric layer (asymptotics.numeric) entries go below this line ---
    # Boost.Math tables through asymptotics.numeric, rows with |u| <= 200: the target
    # stated for the layer (relative 1e-13, absolute where |value| < 1e-3); measured
    # worst is about 1e-15, so the bound flags a regression long before it matters.
    ("elliptic", "boost", "float64"): (1e-13, 1e-13, "layer target; measured worst ~1e-15"),
    # Property tests (tests/test_numeric_properties.py).  Measured worst values are from
    # 4000 log-uniform samples (m1 = 10^-j, j in [0, 300]; |u| up to 1e3), x86_64 with
    # 80-bit long double; each bound leaves a margin of 2 or more over them.
    # sn^2+cn^2-1, dn^2+m sn^2-1 (atol; measured 2 eps) and dn^2 = m1 + m cn^2
    # relative to dn^2 (rtol; measured 2.05 eps): a few roundings of squares.
    ("jacobi", "identity", "float64"): (8 * EPS, 4 * EPS, "measured 2.05 eps / 2 eps"),
    # f(u + 2K) = -+f(u): relative part for the two evaluations (each <= 2 eps), absolute
    # part per unit of |u| + |u2| + K, the long-double reduction (16 * 1.08e-19).
    ("jacobi", "periodicity", "float64"): (4 * EPS, 1.6e-18, "2 evaluations; 16 long-double eps per unit argument"),
    # Exact two-sided inequalities of the m->0 / m->1 limits: slack per unit (1 + u)
    # for the rounding of atan2 / asinh and of sn, cn (measured 1.0 eps).
    ("jacobi", "limit", "float64"): (0.0, 4 * EPS, "measured 1.0 eps per unit argument"),
    # Against mpmath at 40 digits: relative 4 eps (measured 0.9 eps for dn, whose value is
    # never near 0), plus 1.6e-18 per unit of |u| + K (times k' for cn) next to the zeros of
    # sn, cn (measured 2.1e-19: long-double K error times the number of periods).
    ("jacobi", "mpmath40", "float64"): (4 * EPS, 1.6e-18, "measured 0.9 eps; 2.1e-19 per unit argument"),
    # numeric.jacobi_quarter_kernel (argument t K, float64 ascent) against mpmath: relative
    # rtol + atol * K (the error grows like K near m = 1, where cn, dn ~ sech): measured
    # 3.1 eps at small m, 2.3 eps (1 + K) for m1 >= 1e-16, 5.5 eps (1 + K) down to m1 = 1e-300.
    ("jacobi quarter", "mpmath40", "float64"): (4 * EPS, 12 * EPS,
                                               "relative, atol per unit K; measured 5.5 eps (1 + K)"),
    # K, E, F(phi), E(phi) against mpmath at 40 digits, m1 in [1e-300, 1], |phi| <= 1e3:
    # measured 0.5 eps (K), 1.4 eps (E, by numeric.ellipe_kernel), 1.8 eps (F), 3.7 eps (E(phi)).
    ("ellint", "mpmath40", "float64"): (8 * EPS, 0.0, "measured <= 3.7 eps"),
    # Legendre relation, per unit of 1 + K + K' (its terms grow like K): measured 2.2 eps.
    ("ellint", "legendre", "float64"): (0.0, 8 * EPS, "measured 2.2 eps per unit K"),
    # F(am u) = u and quasi-periodicity, per unit of the argument: measured 0.67 eps.
    ("ellint", "inversion", "float64"): (0.0, 4 * EPS, "measured 0.67 eps per unit argument"),
    # --- the periodic branch in float64 (asymptotics.wrinkle) ---
    # Against mpmath's K, E at 40 digits over k in [1e-8, 0.95] (300 log-spaced points,
    # this machine): Delta/L measured 2.1 eps, k(Delta) 1.4 eps, P 1.4 eps.
    ("Delta/L", "periodic", "float64"): (5 * EPS, 0.0, "R_D form; measured 2.1 eps"),
    ("k(Delta)", "periodic", "float64"): (5 * EPS, 0.0, "Newton on m; measured 1.4 eps"),
    ("P", "periodic", "float64"): (5 * EPS, 0.0, "measured 1.4 eps"),
    # --- generated float64 code (asymptotics/_generated), tests/test_generated_properties.py ---
    # Against mpmath references certified at 40 and 60 digits, 2000 log-uniform samples per test
    # (HYPOTHESIS_PROFILE=long) plus the pinned edges (Delta/L 1e-16..1/9, m 1e-12..1-1e-15 via m1,
    # L/lambda 2..1e4); where a condition number kappa is stated in the test the bound is rtol * kappa
    # and the measured value is err/(eps kappa).
    # 2 - P: 6000 points, k in [0.6, 0.999] and log-uniform in [1e-8, 0.999]; the earlier positive-term form
    # (K - pi/2 by an AGM sum) measured 4.07 eps kappa on the same points (the error is K's rounding, ~1 ulp,
    # times a condition number ~3 kappa with respect to K).
    ("Delta/L", "periodic", "generated"): (5 * EPS, 0.0, "R_D form; measured 2.4 eps"),
    ("k(Delta)", "periodic", "generated"): (5 * EPS, 0.0, "Newton from the series; measured 1.52 eps"),
    ("P", "periodic", "generated"): (6 * EPS, 0.0, "times kappa; measured 3.59 eps kappa (q**4 as (q**2)**2)"),
    ("2-P", "periodic", "generated"): (6 * EPS, 0.0, "(2m - Y^2)/(1 + Y) form, times kappa; measured 3.96 eps kappa"),
    ("P(Delta)", "periodic", "generated"): (6 * EPS, 0.0, "k(Delta) then P; measured 1.5 eps"),
    ("profile", "periodic", "generated"): (4 * EPS, 4 * EPS, "atol per unit A (1 + |u|); measured 0.74 eps"),
    ("fold P", "fold", "generated"): (4 * EPS, 0.0, "times kappa; measured 2.2 eps kappa"),
    ("fold Delta", "fold", "generated"): (8 * EPS, 0.0, "Delta and xi; measured 1.7 eps (E by ellipe_kernel)"),
    ("profile", "fold", "generated"): (4 * EPS, 4 * EPS, "atol per unit A0 (1 + K); measured 0.68 eps"),
    ("fold m(Delta)", "fold", "generated"): (8 * EPS, 0.0, "times (1 + kappa); measured 1.65 eps (1 + kappa)"),
    # The fold inversion's y = -log(m1) as a function of tau (asymptotics.rewrites.fold_y_of_tau) against
    # mpmath findroot at 40 digits: the piecewise polynomial below tau = 12 (2000 points, t log-uniform in
    # [1e-14, 1] and uniform in [0, 15.45]: measured 1.49 eps, rounding of sqrt, Horner and the factor s),
    # the large-tau expansion from tau = 12 (700 points on [9, 40]: measured 0.58 eps from tau = 11).
    ("fold y(tau)", "table", "float64"): (2 * EPS, 0.0, "relative in y; measured 1.49 eps"),
    ("fold y(tau)", "large tau", "float64"): (EPS, 0.0, "relative in y; measured 0.58 eps"),
    # The generated mpmath modules at 30 digits against references certified at 50 and 70 digits:
    # forward quantities (times 1 + kappa where stated) and the two inversions.
    ("forward", "any", "mp30"): (1e-28, 0.0, "30-digit evaluation, 2 digits margin; measured 3.1e-31"),
    ("k(Delta)", "periodic", "mp30"): (1e-28, 0.0, "Newton to 2^-(prec+10); measured 1.3e-31"),
    # Fig. 4's lopsided fold (full problem, L/lambda = 10.5) against the half-fold law P = 2 - Delta^2/4 for
    # Delta/lambda >= 0.1: measured 1.4e-7 (quick scene, 348 nodes); what is left is the far tail of the fold,
    # ~exp(-L/xi), and the collocation's grid error.
    ("fold", "half-fold law", "bvp"): (1e-6, 0.0, "measured 1.4e-7 (quick scene)"),
    ("fold m(Delta)", "fold", "mp30"): (1e-28, 0.0, "times (1 + kappa); measured 1.4e-31 (1 + kappa)"),
    # The exact Landau energy in float64 (limits_f64.landau_energy_of_m) against quadrature of the
    # envelope energy: bound rtol * kappa, kappa = sum|terms|/|Delta G| of the formula (10.3/m at small m, tau = 5).
    ("Delta G", "landau", "generated"): (4 * EPS, 0.0, "times kappa; measured 0.67 eps kappa"),
    # The generated Delta G = m^2 (pi^2 a - tau^2 b) by itself (series below m = 1/64, the positive-term
    # K, w, q form above): relative to the scale |A| + tau^2 |B| of its two parts (A - tau^2 B vanishes at
    # tau = tau_F(m), an intrinsic zero: the rounding of tau^2 alone costs eps tau^2 |B| there).  Measured
    # worst 4.4 eps over 3000 log-uniform points, m from 1e-12 to m1 = 1e-300, against 40-digit mpmath.
    ("Delta G", "landau-scale", "generated"): (8 * EPS, 0.0, "relative to |A| + tau^2|B|; measured 4.4 eps"),
    # --- verify.Sheet (the API in lambda units) ---
    # The periodic energy in closed form (asymptotics.wrinkle.energy) against mpmath quadrature of
    # (1/2) int (phi'^2 + h^2 cos phi) at 20/35 digits: measured 1.95 eps (7 states, L/lambda 1.5-10.5).
    ("energy", "periodic", "float64"): (8 * EPS, 0.0, "closed form in K, R_D; measured 1.95 eps"),
    # x(s) of the periodic profile (ellipj + ellipeinc, reduced amplitude) against quadrature of cos(phi):
    # measured 2.2 eps relative; near x = 0 the error is absolute, the rounding of the terms of size ~ L in
    # s - (2/q)[(u - calE(u)) - (u_0 - calE(u_0))]: measured 0.3 eps per unit L/lambda.
    ("x", "periodic", "float64"): (8 * EPS, 4 * EPS, "measured 2.2 eps; atol per unit L/lambda, measured 0.3 eps"),
    # Sheet.solve on its grid (36 nodes per wavelength: 55 at L/lambda = 1.5) against the exact wrinkle,
    # Delta/lambda <= 0.3: P measured 5.6e-13, E 3.1e-13, max|h|/lambda 2.0e-11 (the grid's error grows with
    # the amplitude: 2.2e-9 in max|h| at Delta/lambda = 0.6); a factor 10 of margin.
    ("P", "sheet-solve", "float64"): (0.0, 5e-12, "measured 5.6e-13 (55 nodes)"),
    ("max|h|", "sheet-solve", "float64"): (0.0, 2e-10, "measured 2.0e-11 (55 nodes)"),
    # --- the solver generated from a model (verify.bvp.kernels, tests/test_bvp_kernels.py) ---
    # The discrete flat-state loads (one element, degree 80) against the characteristic determinant at
    # mpmath precision: measured 3.5e-14 on a foundation (L/lambda = 5.5), 2.1e-12 for the elastica (L = 1,
    # where D^2 ~ 1e7): a factor 10 of margin.
    ("P", "flat modes", "float64"): (2e-11, 0.0, "measured 2.1e-12 (elastica, degree 80)"),
    # The elastica's first branch (verify.bvp.primary's grid, L = 1) against sqrt(P) L = c K(k): the target
    # the model issue sets; measured worst 5.3e-13 (pinned), 2.8e-14 (clamped-clamped), 2.4e-13
    # (clamped-free) over Delta/L in {0.01, 0.1, 0.5, 0.9}.
    ("P", "elastica", "float64"): (1e-12, 0.0, "target 1e-12; measured 5.3e-13"),
    # The terms of f summed in the residual's order against f in SymPy's order: two or three roundings.
    ("f terms", "kernels", "float64"): (8 * EPS, 8 * EPS, "a few roundings of one sum"),
    # The generated Jacobian against central differences (step 1e-6, entries up to ~1e4 from D^2), relative
    # to the largest entry: truncation h^2 |F'''| ~ 1e-12, rounding eps / h ~ 1e-10 of it.
    ("jacobian", "finite differences", "float64"): (1e-9, 0.0, "rounding eps/h of the largest entry"),
    # The primary branch of a model (tests/test_primary_singular.py).  Small-amplitude slope dP/d(Delta/L) by
    # Richardson from Delta/L = 1e-3 and 5e-4: remainder O(Delta^2) ~ 1e-7 (measured 7.8e-8 fluid, 1.2e-7 Winkler).
    ("small-amplitude slope", "solver", "float64"): (1e-6, 0.0, "O(Delta^2) remainder; measured 1.2e-7"),
    # Singular points located by continuation (float64 solver) against the certified exact ones: the grid
    # (36 nodes per wavelength) and the location of a determinant's sign change; measured 8.5e-13, 1.0e-11,
    # 1.1e-10 in Delta for the three points up to Delta/L = 0.1 at L/lambda = 5.5 (grid-refinement digits 12, 11, 9).
    ("singular Delta", "solver", "float64"): (1e-8, 0.0, "grid and location; measured <= 1.1e-10"),
    # The exponent of the leading-order thresholds' relative error in l = lambda/L: 2 by the expansion (the next
    # term is eps^2 ~ l^2 smaller); the band allows the O(l^2) change of the prefactor between L/lambda = 5.5
    # and 10.5 (measured 1.99 odd, 1.93 even for the Winkler sheet).  (low, high), not (rtol, atol).
    ("threshold rate", "solver", "float64"): (1.75, 2.25, "exponent 2 expected; measured 1.93-1.99"),
    # The same for the next-order thresholds (asymptotics.multiscale.next_order on the Winkler sheet): exponent 4
    # (the omitted term is l^4 relative), up to the O(l^2) drift of its prefactor between the two lengths; the
    # band is the leading order's, doubled as the exponent is; measured 3.99 odd, 3.95 even against the certified
    # points (verify.references.singular_model).
    ("threshold rate", "solver", "next order"): (3.5, 4.5, "exponent 4 expected; measured 3.95-3.99"),
    # Singular points of a hinged model's periodic branch (verify.references.singular_model) at 20 digits,
    # certified against 30, against the exact Jacobi route at 30 and 45: measured 7.9e-30 in Delta, 2.2e-30 in P
    # (the values returned are the 30-digit ones); 1e-18 is the 20-digit run's own certification, 18 digits.
    ("singular points", "mpmath20", "mpmath"): (1e-18, 0.0, "18 certified digits; measured 7.9e-30"),
    # --- the full hinged problem by Chebyshev collocation (verify.bvp.collocation) ---
    # P, Delta and max|h| against the exact periodic branch (asymptotics.wrinkle), L = 7 pi,
    # N = 100 and L = 11 pi, N = 140, Delta below the first singular point: measured worst
    # 7.3e-14 (P) and 3.7e-13 (max|h|); the floor is the round-off of D^2 (~ eps N^4 (2/L)^2),
    # which grows to 2e-12 at N = 300.  5e-12 leaves a margin of 10 over the measured values.
    ("P", "collocation", "float64"): (0.0, 5e-12, "measured 7.3e-14; D^2 round-off floor"),
    ("max|h|", "collocation", "float64"): (0.0, 5e-12, "measured 3.7e-13; D^2 round-off floor"),
    # The first singular point against the independent shooting of verify.references.stability
    # (DOP853 at rtol 1e-12): Delta/lambda measured to agree to 1.7e-13 relative (N = 7).
    ("Delta_singular", "collocation", "float64"): (1e-9, 0.0, "shooting at rtol 1e-12; measured 1.7e-13"),
    # L/lambda = 50 on 50 elements of degree 24: h against the exact state, relative to the amplitude,
    # measured 1.5e-12 and 5.9e-12 (Delta = 0.3, 0.9 lambda^2/(4L)); the floor grows with the degree.
    ("h/A", "collocation-long", "float64"): (5e-11, 0.0, "measured 5.9e-12; D^2 round-off floor"),
    # A branch point of the continued class itself (the symmetric fold on the symmetric branch): the
    # corrector is singular there too and the points it accepts are off by ~1e-8, so the located Delta
    # is good to ~1e-9 (measured 9.2e-10 worst over five grids at L = 7 pi, 1e-12 on others).
    ("Delta_singular", "collocation-class-branch", "float64"): (5e-9, 0.0, "measured 9.2e-10 worst"),
    # Eigenvalues of the discretised second variation (verify.bvp.stability): Gauss quadrature exact
    # for the products and exact integration of dh, so spectral: against the flat state's sine modes
    # and across grids measured <= 2e-11 (L = 7 pi); 1e-9 leaves a margin of 50.
    ("eigenvalue", "second-variation", "float64"): (0.0, 1e-9, "measured 2e-11; spectral"),
    # The flat state's buckling loads as the zeros of the discretised second variation at fixed load (free ends
    # included: the left end's dh an unknown), against the characteristic determinant at mpmath precision
    # (verify.references.onset), L/lambda = 3.5, 36 nodes per wavelength.
    ("onset load", "second-variation", "float64"): (1e-10, 0.0, "measured 8.9e-12 worst (clamped-free, lowest)"),
    # The exact singular points (verify.references.singular, 30 certified digits) against the collocation
    # solver's own (float64): its continuation located them within 2.3e-11 .. 1.6e-9 (first points of
    # L/lambda = 4, 3.5, 3.25, from Delta ~ 0) and 6.3e-9 (the even point of 3.5); the tests interpolate
    # the zero of the solver's eigenvalue nearest 0 between Delta (1 -+ 3e-5) (N = 100).
    ("Delta_singular", "exact-vs-collocation", "float64"): (5e-8, 0.0, "solver's singular point; measured 6.3e-9"),
    # Against the fixed-load shooting of verify.references.stability (DOP853, rtol 1e-12, Brent xtol 1e-15):
    # the modulus k measured to agree to 3.2e-13 relative (N = 7, 11, odd and even modes).
    ("k_singular", "exact-vs-shooting", "float64"): (1e-10, 0.0, "DOP853 rtol 1e-12; measured 3.2e-13"),
    # Newton at fixed Delta started on the even singular point of the periodic branch (L = 7 pi, 32 nodes per
    # wavelength) and accepted on the residual floor (its update test cannot pass there): a singular point is
    # a double root, where the state is determined only to ~sqrt(eps) relative; P measured 1.8e-9 off the
    # exact periodic P.
    ("P", "newton-at-singular-point", "collocation"): (float(np.sqrt(EPS)), 0.0, "double root; measured 1.8e-9"),
}


def tol(quantity: str, regime: str = "default", backend: str = "float64") -> tuple[float, float]:
    """Return ``(rtol, atol)`` for the key, falling back to the backend default."""
    for key in ((quantity, regime, backend), (quantity, "default", backend), ("default", "default", backend)):
        if key in TOLERANCES:
            rtol, atol, _ = TOLERANCES[key]
            return rtol, atol
    raise KeyError(f"no tolerance for {(quantity, regime, backend)}")


def report_bad(inputs: dict, got, wanted, rtol: float, atol: float) -> str:
    """A failure message listing each bad point: inputs, got, wanted, relative difference."""
    got = np.atleast_1d(np.asarray(got, dtype=float))
    wanted = np.atleast_1d(np.asarray(wanted, dtype=float))
    diff = np.abs(got - wanted)
    bad = ~(diff <= atol + rtol * np.abs(wanted))
    lines = [f"{int(bad.sum())} of {bad.size} points outside rtol={rtol:.3g}, atol={atol:.3g}:"]
    for i in np.flatnonzero(bad)[:20]:
        ins = ", ".join(f"{k}={np.atleast_1d(v).ravel()[i] if np.size(v) > 1 else v!r}" for k, v in inputs.items())
        rel = diff[i] / abs(wanted[i]) if wanted[i] != 0 else float("inf")
        lines.append(f"  {ins}: got {got[i]!r}, wanted {wanted[i]!r}, rel diff {rel:.3g}")
    return "\n".join(lines)

